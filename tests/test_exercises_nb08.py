"""Exercises of notebook 08 (Euler parameters): the instructor's solutions pass, typical wrong
answers fail with a helpful message, and an unanswered exercise is an error, not a pass."""

import math

import numpy as np
import pytest

from course_lib.exercises import get, run_test

# ---- the instructor's solutions (the same code as in notebooks/08_euler_parameters.ipynb) ----


def eps_from_axis_angle(k, phi):
    k = np.asarray(k, dtype=float)
    return np.concatenate([[np.cos(phi / 2)], k * np.sin(phi / 2)])


def eps_to_matrix(eps):
    e0, e1, e2, e3 = eps
    return np.array(
        [
            [e0**2 + e1**2 - e2**2 - e3**2, 2 * (e1 * e2 - e0 * e3), 2 * (e0 * e2 + e1 * e3)],
            [2 * (e0 * e3 + e1 * e2), e0**2 - e1**2 + e2**2 - e3**2, 2 * (e2 * e3 - e0 * e1)],
            [2 * (e1 * e3 - e0 * e2), 2 * (e0 * e1 + e2 * e3), e0**2 - e1**2 - e2**2 + e3**2],
        ]
    )


def _eps0_xyz():
    from course_lib import matrix_from_euler

    R = matrix_from_euler(np.radians([60, 45, -75]), "XYZ", "body")
    return 0.5 * np.sqrt(1 + np.trace(R))


def eps_from_matrix(R):
    R = np.asarray(R, dtype=float)
    tr = np.trace(R)
    K = np.array(
        [
            [1 + tr, R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]],
            [R[2, 1] - R[1, 2], 1 + 2 * R[0, 0] - tr, R[0, 1] + R[1, 0], R[0, 2] + R[2, 0]],
            [R[0, 2] - R[2, 0], R[0, 1] + R[1, 0], 1 + 2 * R[1, 1] - tr, R[1, 2] + R[2, 1]],
            [R[1, 0] - R[0, 1], R[0, 2] + R[2, 0], R[1, 2] + R[2, 1], 1 + 2 * R[2, 2] - tr],
        ]
    )  # K = 4 eps eps^T
    m = int(np.argmax(np.diag(K)))
    eps = K[m] / np.linalg.norm(K[m])
    return -eps if eps[0] < 0 else eps


SOLUTIONS = {
    "08-1": eps_from_axis_angle,
    "08-2": eps_to_matrix,
    "08-3": eps_from_matrix,
    "08-4": _eps0_xyz(),
}


def status(ex_id, answer):
    return run_test(get(ex_id), answer)


@pytest.mark.parametrize("ex_id", sorted(SOLUTIONS))
def test_instructor_solution_passes(ex_id):
    result = status(ex_id, SOLUTIONS[ex_id])
    assert result.status == "passed", result.feedback


@pytest.mark.parametrize("ex_id", ["08-1", "08-2", "08-3"])
def test_not_implemented_is_an_error_not_a_pass(ex_id):
    def placeholder(*args):
        raise NotImplementedError()

    result = status(ex_id, placeholder)
    assert result.status == "error"
    assert "not answered yet" in result.feedback


def test_registry_names_and_points():
    assert [get(i).name for i in sorted(SOLUTIONS)] == [
        "eps_from_axis_angle",
        "eps_to_matrix",
        "eps_from_matrix",
        "eps0_xyz",
    ]
    assert all(get(i).points > 0 for i in SOLUTIONS)


# ---- 08-1 ----


@pytest.mark.parametrize(
    "wrong, match",
    [
        (lambda k, phi: np.concatenate([[np.cos(phi)], np.asarray(k) * np.sin(phi)]), "half angle"),
        (
            lambda k, phi: np.concatenate([np.asarray(k) * np.sin(phi / 2), [np.cos(phi / 2)]]),
            "scalar part is last",
        ),
        (
            lambda k, phi: np.concatenate([[np.sin(phi / 2)], np.asarray(k) * np.cos(phi / 2)]),
            "swapped",
        ),
        (lambda k, phi: np.asarray(k) * np.sin(phi / 2), "4: the scalar"),
        (lambda k, phi: None, "return"),
    ],
)
def test_eps_from_axis_angle_wrong_answers(wrong, match):
    result = status("08-1", wrong)
    assert result.status == "failed"
    assert match in result.feedback


# ---- 08-2 ----


def test_eps_to_matrix_sign_of_e0_term_is_reported():
    def wrong(eps):
        R = eps_to_matrix(eps)
        e0, e1, e2, e3 = eps
        R[0, 1] = 2 * (e1 * e2 + e0 * e3)  # sign of the e0 term flipped
        return R

    result = status("08-2", wrong)
    assert result.status == "failed"
    assert "entry (0, 1)" in result.feedback
    assert "r12 = 2(e1 e2 - e0 e3)" in result.feedback


def test_eps_to_matrix_transpose_is_reported():
    result = status("08-2", lambda eps: eps_to_matrix(eps).T)
    assert result.status == "failed"
    assert "transpose" in result.feedback


def test_eps_to_matrix_diagonal_hint():
    def wrong(eps):
        R = eps_to_matrix(eps)
        e0, e1, e2, e3 = eps
        R[2, 2] = e0**2 + e1**2 - e2**2 - e3**2
        return R

    result = status("08-2", wrong)
    assert result.status == "failed"
    assert "r33 = e0^2 - e1^2 - e2^2 + e3^2" in result.feedback


# ---- 08-3 ----


def _lecture_inverse(R):
    R = np.asarray(R, dtype=float)
    e0 = 0.5 * np.sqrt(max(1 + np.trace(R), 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.array(
            [
                e0,
                (R[2, 1] - R[1, 2]) / (4 * e0),
                (R[0, 2] - R[2, 0]) / (4 * e0),
                (R[1, 0] - R[0, 1]) / (4 * e0),
            ]
        )


def test_slides_inverse_fails_at_pi_with_a_hint():
    result = status("08-3", _lecture_inverse)
    assert result.status == "failed"
    assert "eps0 = 0" in result.feedback
    assert "largest" in result.feedback


def test_inverse_that_is_only_inaccurate_near_pi_fails():
    def almost(R):
        # the slide's formula, with a guard against the exact division by zero
        R = np.asarray(R, dtype=float)
        if 1 + np.trace(R) < 1e-30:
            return eps_from_matrix(R)
        return _lecture_inverse(R)

    result = status("08-3", almost)
    assert result.status == "failed"
    assert "near or at phi = pi" in result.feedback


def test_minus_eps_is_reported():
    result = status("08-3", lambda R: -eps_from_matrix(R))
    assert result.status == "failed"
    assert "eps0 >= 0" in result.feedback


def test_sign_at_exactly_pi_is_free():
    from course_lib.exercises.nb08 import HALF_TURN_AXIS

    def other_sign_at_pi(R):
        e = eps_from_matrix(R)
        return -e if abs(e[0]) < 1e-12 else e

    assert status("08-3", other_sign_at_pi).status == "passed"
    assert HALF_TURN_AXIS.shape == (3,)


def test_half_turn_values_of_erratum_e2():
    from course_lib import matrix_from_axis_angle

    R = matrix_from_axis_angle([2, -1, 2], math.pi)
    eps = eps_from_matrix(R)
    assert np.allclose(eps**2, [0, 4 / 9, 1 / 9, 4 / 9])


# ---- 08-4 ----


def test_eps0_lecture_value_to_four_decimals_passes():
    assert status("08-4", 0.7512).status == "passed"
    assert status("08-4", 0.75125).status == "passed"


@pytest.mark.parametrize(
    "wrong, match",
    [
        (0.5183, "space-fixed"),
        (-0.75125, "eps0 >= 0"),
        (0.75125**2, "square root"),
        (2 * 0.75125, "factor 1/2"),
        (0.3, "eps0_xyz"),
        ("0.7512", "string"),
    ],
)
def test_eps0_wrong_values(wrong, match):
    result = status("08-4", wrong)
    assert result.status == "failed"
    assert match in result.feedback
