"""Exercises of notebook 02: the instructor's solutions pass, typical mistakes fail with a hint."""

import re

import numpy as np
import pytest

from course_lib.exercises import get, run_test

EXAMPLE2 = np.array(
    [[0.1667, -0.6498, -0.7416], [0.9832, 0.1667, 0.0749], [0.0749, -0.7416, 0.6667]]
)


def result(ex_id, answer):
    return run_test(get(ex_id), answer)


def not_implemented(*args, **kwargs):
    raise NotImplementedError()


# ---- the instructor's solutions (the same code as in the notebook) -----------------------------


def dcm(a_axes, b_axes):
    R = np.zeros((3, 3))
    for i in range(3):
        for j in range(3):
            R[i, j] = np.dot(a_axes[:, i], b_axes[:, j])
    return R


def to_frame_a(R, r_b):
    return R @ r_b


def is_rotation(R, tol=1e-3):
    R = np.asarray(R, dtype=float)
    orthonormal = np.max(np.abs(R.T @ R - np.eye(3))) <= tol
    right_handed = abs(np.linalg.det(R) - 1.0) <= tol
    return bool(orthonormal and right_handed)


def phi2_deg_solution():
    v = np.array([1.0, -1.0, 0.0]) / np.sqrt(2.0)
    return float(np.degrees(np.arccos(v @ EXAMPLE2 @ v)))


SOLUTIONS = {
    "02-1": dcm,
    "02-2": to_frame_a,
    "02-3": EXAMPLE2[1, 0],
    "02-4": phi2_deg_solution(),
    "02-5": is_rotation,
}


@pytest.mark.parametrize("ex_id", sorted(SOLUTIONS))
def test_instructor_solution_passes(ex_id):
    res = result(ex_id, SOLUTIONS[ex_id])
    assert res.status == "passed", res.feedback
    assert res.points == get(ex_id).points


@pytest.mark.parametrize("ex_id", ["02-1", "02-2", "02-5"])
def test_not_implemented_is_an_error_not_a_pass(ex_id):
    res = result(ex_id, not_implemented)
    assert res.status == "error"
    assert "not answered yet" in res.feedback
    assert res.points == 0


@pytest.mark.parametrize("ex_id", ["02-3", "02-4"])
def test_missing_value_fails(ex_id):
    res = result(ex_id, None)
    assert res.status == "failed"
    assert "None" in res.feedback


def test_dcm_with_numpy_one_liner_passes():
    assert result("02-1", lambda a, b: a.T @ b).status == "passed"


# ---- 02-1 ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "answer, match",
    [
        (lambda a, b: b.T @ a, "you returned the transpose"),
        (lambda a, b: a @ b.T, "you returned the transpose"),
        (lambda a, b: a @ b, "not the table of dot products"),
        (lambda a, b: (a.T @ b)[:2], "shape"),
    ],
)
def test_dcm_mistakes_fail_with_a_hint(answer, match):
    res = result("02-1", answer)
    assert res.status == "failed"
    assert match in res.feedback, res.feedback


# ---- 02-3 ---------------------------------------------------------------------------------------


def test_r21_accepts_the_exact_value():
    assert result("02-3", (1 + 2 * np.sqrt(6)) / 6).status == "passed"


@pytest.mark.parametrize(
    "value, match",
    [
        (-0.6498, "erratum E11"),
        (0.0749, "r23 or r31"),
        (0.1667, "r11 or r22"),
        (0.5, "row 2, column 1"),
    ],
)
def test_r21_mistakes_fail_with_a_hint(value, match):
    res = result("02-3", value)
    assert res.status == "failed"
    assert match in res.feedback, res.feedback


# ---- 02-2 ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "answer, match",
    [
        (lambda R, r_b: R.T @ r_b, "you used R\\^T"),
        (lambda R, r_b: r_b @ R, "you used R\\^T"),
        (lambda R, r_b: R * r_b, "shape"),
        (lambda R, r_b: -R @ r_b, "wrong sign"),
    ],
)
def test_to_frame_a_mistakes_fail_with_a_hint(answer, match):
    res = result("02-2", answer)
    assert res.status == "failed"
    assert re.search(match, res.feedback), res.feedback


# ---- 02-5 ---------------------------------------------------------------------------------------


def det_only(R, tol=1e-3):
    return bool(abs(np.linalg.det(R) - 1.0) <= tol)


def exact_only(R, tol=1e-3):
    return bool(np.array_equal(R.T @ R, np.eye(3))) and np.linalg.det(R) > 0


def orthonormal_only(R, tol=1e-3):
    return bool(np.max(np.abs(R.T @ R - np.eye(3))) <= tol)


def ignores_tol(R, tol=1e-3):
    return is_rotation(R, 1e-3)


def unit_columns_only(R, tol=1e-3):
    return bool(np.allclose(np.linalg.norm(R, axis=0), 1.0, atol=tol) and np.linalg.det(R) > 0)


def elementwise(R, tol=1e-3):
    return np.abs(R.T @ R - np.eye(3)) <= tol


@pytest.mark.parametrize(
    "answer, match",
    [
        (det_only, "erratum E13"),
        (exact_only, "not exactly"),
        (orthonormal_only, "det = -1"),
        (ignores_tol, "use the argument tol"),
        (unit_columns_only, "mutually perpendicular"),
        (elementwise, "single True or False"),
        (lambda R, tol=1e-3: "yes", "should be True or False"),
    ],
)
def test_is_rotation_mistakes_fail_with_a_hint(answer, match):
    res = result("02-5", answer)
    assert res.status == "failed"
    assert match in res.feedback, res.feedback


def test_is_rotation_with_another_argument_name_is_an_error():
    res = result("02-5", lambda R, tolerance=1e-3: True)
    assert res.status == "error"
    assert "tol" in res.feedback


# ---- 02-4 ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "value, match",
    [
        (np.pi / 2, "radians"),
        (0.0, "arccos"),
        (120.0, "perpendicular to k"),
        (-90.0, "sign"),
    ],
)
def test_phi2_mistakes_fail_with_a_hint(value, match):
    res = result("02-4", value)
    assert res.status == "failed"
    assert match in res.feedback, res.feedback
