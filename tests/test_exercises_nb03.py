"""Exercises of notebook 03: the instructor's solutions pass, typical mistakes fail with a hint,
and an unanswered exercise (NotImplementedError) is an error, not a pass."""

import re

import numpy as np
import pytest

from course_lib.exercises import get, run_test


def run(ex_id, answer):
    return run_test(get(ex_id), answer)


# the instructor's solutions, as in notebooks/03_eigen_analysis.ipynb


def rotation_angle(R):
    c = (R[0, 0] + R[1, 1] + R[2, 2] - 1.0) / 2.0
    return np.arccos(np.clip(c, -1.0, 1.0))


phi_example2_deg = 90.0


def axis_from_matrix(R):
    phi = rotation_angle(R)
    w = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return w / (2.0 * np.sin(phi))


def not_answered(*args):
    raise NotImplementedError()


# ---- 03-1 -------------------------------------------------------------------------------


def test_rotation_angle_solution_passes():
    r = run("03-1", rotation_angle)
    assert r.status == "passed", r.feedback
    assert r.points == r.max_points == 2


@pytest.mark.filterwarnings("ignore:invalid value encountered in arccos:RuntimeWarning")
@pytest.mark.parametrize(
    "wrong, message",
    [
        (lambda R: np.degrees(rotation_angle(R)), "degrees"),
        (lambda R: np.arccos(np.clip(np.trace(R) / 2, -1, 1)), "forgot the '- 1'"),
        (lambda R: np.arccos(np.clip(np.trace(R) - 1, -1, 1)), "forgot to divide by 2"),
        (lambda R: np.arccos((np.trace(R) - 1) / 2), "NaN.*clip"),
        (lambda R: None, "return"),
    ],
)
def test_rotation_angle_wrong_answers_fail_with_a_hint(wrong, message):
    r = run("03-1", wrong)
    assert r.status == "failed"
    assert r.points == 0
    assert re.search(message, r.feedback), r.feedback


def test_rotation_angle_not_answered_is_an_error():
    r = run("03-1", not_answered)
    assert r.status == "error"
    assert "NotImplementedError" in r.feedback


# ---- 03-2 -------------------------------------------------------------------------------


@pytest.mark.parametrize("value", [90.0, 89.9971, np.degrees(np.arccos(0.00005))])
def test_example2_angle_accepts_the_exact_and_the_slide_value(value):
    r = run("03-2", value)
    assert r.status == "passed", r.feedback


@pytest.mark.parametrize(
    "wrong, message",
    [
        (np.pi / 2, "radians where degrees"),
        (107.2, "E14"),
        (45.0, "trace"),
        ("90", "string"),
    ],
)
def test_example2_angle_wrong_values_fail_with_a_hint(wrong, message):
    r = run("03-2", wrong)
    assert r.status == "failed"
    assert re.search(message, r.feedback), r.feedback


# ---- 03-3 -------------------------------------------------------------------------------


def test_axis_from_matrix_solution_passes():
    r = run("03-3", axis_from_matrix)
    assert r.status == "passed", r.feedback


@pytest.mark.parametrize(
    "wrong, message",
    [
        (lambda R: -axis_from_matrix(R), "opposite order"),
        (lambda R: 2 * np.sin(rotation_angle(R)) * axis_from_matrix(R), "length"),
        (lambda R: -2 * np.sin(rotation_angle(R)) * axis_from_matrix(R), "wrong sign and length"),
        (lambda R: axis_from_matrix(R.T), "opposite order"),
        (lambda R: axis_from_matrix(R)[:, None], "shape"),
    ],
)
def test_axis_from_matrix_wrong_answers_fail_with_a_hint(wrong, message):
    r = run("03-3", wrong)
    assert r.status == "failed"
    assert re.search(message, r.feedback), r.feedback


def test_axis_from_matrix_not_answered_is_an_error():
    r = run("03-3", not_answered)
    assert r.status == "error"
    assert "not answered yet" in r.feedback
