"""Exercise checks of notebook 06 (Euler angles): the instructor's solutions pass, typical wrong
answers fail with a helpful message, and an unanswered exercise is an error, not a pass."""

import re

import numpy as np
import pytest

from course_lib import euler_from_matrix, matrix_from_axis_angle, matrix_from_euler
from course_lib.exercises import get, run_test

# ---- the instructor's solutions (the same code as in notebooks/06_euler_angles.ipynb) --------


def xyz_matrix(t1, t2, t3):
    c1, s1 = np.cos(t1), np.sin(t1)
    c2, s2 = np.cos(t2), np.sin(t2)
    c3, s3 = np.cos(t3), np.sin(t3)
    return np.array(
        [
            [c2 * c3, -c2 * s3, s2],
            [s1 * s2 * c3 + c1 * s3, -s1 * s2 * s3 + c1 * c3, -s1 * c2],
            [-c1 * s2 * c3 + s1 * s3, c1 * s2 * s3 + s1 * c3, c1 * c2],
        ]
    )


def xyz_inverse(R):
    R = np.asarray(R, dtype=float)
    t2 = np.arctan2(R[0, 2], np.sqrt(R[0, 0] ** 2 + R[0, 1] ** 2))
    c2 = np.cos(t2)
    t1 = np.arctan2(-R[1, 2] / c2, R[2, 2] / c2)
    t3 = np.arctan2(-R[0, 1] / c2, R[0, 0] / c2)
    return np.array([t1, t2, t3])


EXAMPLE2 = matrix_from_axis_angle((-1, -1, 2), np.pi / 2)
theta2_deg = np.degrees(euler_from_matrix(EXAMPLE2, "XYZ")[1])


def zyz_inverse(R):
    R = np.asarray(R, dtype=float)
    t2 = np.arctan2(np.sqrt(R[2, 0] ** 2 + R[2, 1] ** 2), R[2, 2])
    s2 = np.sin(t2)
    t1 = np.arctan2(R[1, 2] / s2, R[0, 2] / s2)
    t3 = np.arctan2(R[2, 1] / s2, -R[2, 0] / s2)
    return np.array([t1, t2, t3])


def not_answered(*args):
    raise NotImplementedError()


SOLUTIONS = {
    "06-1": xyz_matrix,
    "06-2": xyz_inverse,
    "06-4": theta2_deg,
    "06-3": zyz_inverse,
}


def result(ex_id, answer):
    return run_test(get(ex_id), answer)


# ---- the solutions pass --------------------------------------------------------------------


@pytest.mark.parametrize("ex_id", sorted(SOLUTIONS))
def test_instructor_solution_passes(ex_id):
    res = result(ex_id, SOLUTIONS[ex_id])
    assert res.status == "passed", res.feedback
    assert res.points == res.max_points > 0


def test_registry_names_match_the_notebook_names():
    names = {ex_id: get(ex_id).name for ex_id in SOLUTIONS}
    assert names == {
        "06-1": "xyz_matrix",
        "06-2": "xyz_inverse",
        "06-4": "theta2_deg",
        "06-3": "zyz_inverse",
    }


def test_theta2_is_the_lecture_number():
    assert f"{theta2_deg:.4f}" == "-47.8663"
    assert result("06-4", -47.8663).passed


# ---- unanswered is an error ------------------------------------------------------------------


@pytest.mark.parametrize("ex_id", ["06-1", "06-2", "06-3"])
def test_not_implemented_is_an_error_not_a_pass(ex_id):
    res = result(ex_id, not_answered)
    assert res.status == "error"
    assert res.points == 0
    assert "not answered yet" in res.feedback


# ---- typical wrong answers fail with a hint ------------------------------------------------


def _space_order(t1, t2, t3):
    return matrix_from_euler([t1, t2, t3], "XYZ", "space")


def _transposed(t1, t2, t3):
    return xyz_matrix(t1, t2, t3).T


def _degrees_inside(t1, t2, t3):
    return xyz_matrix(*np.radians([t1, t2, t3]))


def _wrong_r21(t1, t2, t3):
    R = xyz_matrix(t1, t2, t3)
    R[1, 0] = np.sin(t1) * np.sin(t2) * np.cos(t3) - np.cos(t1) * np.sin(t3)
    return R


@pytest.mark.parametrize(
    ("wrong", "message"),
    [
        (_space_order, "space-fixed X-Y-Z matrix"),
        (_transposed, "transpose"),
        (_degrees_inside, "already in radians"),
        (_wrong_r21, r"entry \(1, 0\).*r21 is s1 s2 c3 \+ c1 s3"),
        (lambda t1, t2, t3: None, "return"),
    ],
)
def test_xyz_matrix_wrong_answers(wrong, message):
    res = result("06-1", wrong)
    assert res.status == "failed"
    assert res.points == 0
    assert re.search(message, res.feedback), res.feedback


@pytest.mark.parametrize(
    ("wrong", "message"),
    [
        (lambda R: euler_from_matrix(R, "XYZ", both=True)[1], "second solution"),
        (lambda R: np.degrees(xyz_inverse(R)), "degrees"),
        (lambda R: xyz_inverse(R) * [-1, 1, 1], "E15"),
        (lambda R: xyz_inverse(R) * [1, 1, -1], "theta3 has the wrong sign"),
        (lambda R: xyz_inverse(R)[::-1], "swapped"),
        (lambda R: xyz_inverse(R)[:2], "shape"),
    ],
)
def test_xyz_inverse_wrong_answers(wrong, message):
    res = result("06-2", wrong)
    assert res.status == "failed", res.feedback
    assert message in res.feedback


def test_xyz_inverse_accepts_angles_shifted_by_two_pi():
    res = result("06-2", lambda R: xyz_inverse(R) + [2 * np.pi, 0, -2 * np.pi])
    assert res.passed, res.feedback


@pytest.mark.parametrize(
    ("value", "message"),
    [
        (47.8663, "wrong sign"),
        (-132.1337, "second solution"),
        (np.radians(-47.8663), "radians"),
        (-47.8679, "4-decimal"),
        (48.1897, "Z-Y-Z"),
        ("-47.8663", "string"),
        (None, "None"),
    ],
)
def test_theta2_wrong_values(value, message):
    res = result("06-4", value)
    assert res.status == "failed"
    assert message in res.feedback


@pytest.mark.parametrize(
    ("wrong", "message"),
    [
        (lambda R: euler_from_matrix(R, "ZXZ"), "Z-X-Z"),
        (lambda R: euler_from_matrix(R, "ZYZ", both=True)[1], "second solution"),
        (lambda R: zyz_inverse(R) * [1, 1, -1], "minus sign on r31"),
        (lambda R: np.degrees(zyz_inverse(R)), "degrees"),
        (lambda R: xyz_inverse(R), "should be"),
    ],
)
def test_zyz_inverse_wrong_answers(wrong, message):
    res = result("06-3", wrong)
    assert res.status == "failed", res.feedback
    assert message in res.feedback


def test_student_exception_is_reported_as_error():
    res = result("06-3", lambda R: 1 / 0)
    assert res.status == "error"
    assert "ZeroDivisionError" in res.feedback
