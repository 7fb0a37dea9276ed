"""Exercises of notebook 10 (summary): the instructor's solutions pass, typical wrong answers
fail with a helpful message, and an unanswered exercise is an error, not a pass."""

import math

import numpy as np
import pytest

from course_lib import (
    euler_from_matrix,
    euler_parameters_from_matrix,
    matrix_from_euler,
    matrix_from_euler_parameters,
)
from course_lib.exercises import get, run_test

# ---- the instructor's solutions (the same code as in notebooks/10_summary.ipynb) ----


def count_parameters(representation, n_bodies):
    per_body = {
        "matrix": (9, 6),
        "axis-angle": (4, 1),
        "euler-angles": (3, 0),
        "euler-parameters": (4, 1),
        "quaternion": (4, 1),
    }
    p, c = per_body[representation]
    return n_bodies * p, n_bodies * c


EPS2 = np.array([1 / np.sqrt(2), -1 / (2 * np.sqrt(3)), -1 / (2 * np.sqrt(3)), 1 / np.sqrt(3)])


def _zyz_deg():
    R = matrix_from_euler_parameters(EPS2)
    return np.degrees(euler_from_matrix(R, "ZYZ", "body"))


def eps_from_zyz(angles):
    t1, t2, t3 = angles
    c, s = np.cos(t2 / 2), np.sin(t2 / 2)
    eps = np.array(
        [
            c * np.cos((t1 + t3) / 2),
            -s * np.sin((t1 - t3) / 2),
            s * np.cos((t1 - t3) / 2),
            c * np.sin((t1 + t3) / 2),
        ]
    )
    return -eps if eps[0] < 0 else eps


BEST = {"a": "matrix", "b": "quaternion", "c": "euler-angles", "d": "axis-angle", "e": "quaternion"}

SOLUTIONS = {
    "10-1": count_parameters,
    "10-2": _zyz_deg(),
    "10-3": eps_from_zyz,
    "10-4": BEST,
}


def status(ex_id, answer):
    return run_test(get(ex_id), answer)


@pytest.mark.parametrize("ex_id", sorted(SOLUTIONS))
def test_instructor_solution_passes(ex_id):
    result = status(ex_id, SOLUTIONS[ex_id])
    assert result.status == "passed", result.feedback


@pytest.mark.parametrize("ex_id", ["10-1", "10-3"])
def test_not_implemented_is_an_error_not_a_pass(ex_id):
    def placeholder(*args):
        raise NotImplementedError()

    result = status(ex_id, placeholder)
    assert result.status == "error"
    assert "not answered yet" in result.feedback


def test_registry_names():
    assert [get(i).name for i in sorted(SOLUTIONS)] == [
        "count_parameters",
        "zyz_deg",
        "eps_from_zyz",
        "best",
    ]


def test_lecture_counts_for_five_bodies():
    assert count_parameters("matrix", 5) == (45, 30)
    assert count_parameters("euler-angles", 5) == (15, 0)
    assert count_parameters("euler-parameters", 5) == (20, 5)


# ---- 10-1 ----


@pytest.mark.parametrize(
    "wrong, match",
    [
        (lambda name, n: count_parameters(name, 1), "that is for one body"),
        (lambda name, n: count_parameters(name, n)[::-1], "swapped"),
        (lambda name, n: count_parameters(name, n)[0], "return a pair"),
        (
            lambda name, n: (9 * n, 3 * n) if name == "matrix" else count_parameters(name, n),
            "6 orthonormality constraints",
        ),
    ],
)
def test_count_parameters_wrong_answers(wrong, match):
    result = status("10-1", wrong)
    assert result.status == "failed"
    assert match in result.feedback


def test_count_parameters_mentions_the_lecture_for_five_matrices():
    def wrong(name, n):
        return (9 * n, 5 * n) if name == "matrix" else count_parameters(name, n)

    def only_five_wrong(name, n):
        return (45, 25) if (name, n) == ("matrix", 5) else count_parameters(name, n)

    assert "per body" in status("10-1", wrong).feedback
    assert "45 r_ij and 30 constraints" in status("10-1", only_five_wrong).feedback


# ---- 10-2 ----


def test_zyz_deg_values():
    assert np.allclose(_zyz_deg(), [174.2315, 48.1897, -95.7685], atol=1e-4)


@pytest.mark.parametrize(
    "wrong, match",
    [
        (np.array([-5.7685, -48.1897, 84.2315]), "other solution"),
        (np.radians([174.2315, 48.1897, -95.7685]), "radians"),
        (np.array([-6.4116, -47.8663, 75.6150]), "X-Y-Z"),
        (np.array([-95.7685, 48.1897, 174.2315]), "space-fixed"),
        (np.degrees(euler_from_matrix(matrix_from_euler_parameters(EPS2).T, "ZYZ")), "transpose"),
        ("174, 48, -96", "string"),
    ],
)
def test_zyz_deg_wrong_values(wrong, match):
    result = status("10-2", wrong)
    assert result.status == "failed"
    assert match in result.feedback


# ---- 10-3 ----


def test_eps_from_zyz_matches_the_lecture_example():
    eps = eps_from_zyz(np.radians([30, 60, 90]))
    s3 = math.sqrt(3)
    assert np.allclose(eps, [s3 / 4, 1 / 4, s3 / 4, 3 / 4])
    R = matrix_from_euler(np.radians([30, 60, 90]), "ZYZ")
    assert np.allclose(eps, euler_parameters_from_matrix(R))


@pytest.mark.parametrize(
    "wrong, match",
    [
        (lambda t: -eps_from_zyz(t), "eps0 >= 0"),
        (lambda t: eps_from_zyz(t) * [1, -1, 1, 1], "eps1 has the wrong sign"),
        (lambda t: eps_from_zyz(2 * np.asarray(t)), "half angles"),
    ],
)
def test_eps_from_zyz_wrong_answers(wrong, match):
    result = status("10-3", wrong)
    assert result.status == "failed"
    assert match in result.feedback


# ---- 10-4 ----


@pytest.mark.parametrize(
    "wrong, match",
    [
        ({**BEST, "b": "euler-angles"}, "slerp"),
        ({**BEST, "a": "quaternion"}, "ideal for analysis"),
        ({**BEST, "d": "matrix"}, "screws"),
        ({**BEST, "c": "rodrigues"}, "choose one of"),
        ({k: v for k, v in BEST.items() if k != "e"}, "no answer for task(s) e"),
        (["matrix"], "should be a dict"),
    ],
)
def test_best_wrong_answers(wrong, match):
    result = status("10-4", wrong)
    assert result.status == "failed"
    assert match in result.feedback


def test_best_accepts_euler_parameters_for_quaternion():
    assert status("10-4", {**BEST, "e": "Euler-parameters"}).status == "passed"
