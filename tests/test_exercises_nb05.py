"""Exercises of notebook 05: the instructor's solutions pass, typical mistakes fail with a hint,
and an unanswered exercise (NotImplementedError) is an error, not a pass."""

import re

import numpy as np
import pytest

from course_lib.exercises import get, run_test


def run(ex_id, answer):
    return run_test(get(ex_id), answer)


# the instructor's solutions, as in notebooks/05_simple_and_successive_rotations.ipynb


def rot_y(phi):
    c, s = np.cos(phi), np.sin(phi)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def successive(R1, R2):
    return R1 @ R2


def _simple(axis, t):
    c, s = np.cos(t), np.sin(t)
    return {
        "X": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]),
        "Y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
        "Z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]),
    }[axis]


def compose(steps):
    R = np.eye(3)
    for axis, angle in steps:
        R = R @ _simple(axis, angle)
    return R


max_entry_difference = float(
    np.abs(
        _simple("X", np.radians(60)) @ _simple("Y", np.radians(45))
        - _simple("Y", np.radians(45)) @ _simple("X", np.radians(60))
    ).max()
)


def not_answered(*args):
    raise NotImplementedError()


# ---- 05-1 -------------------------------------------------------------------------------


def test_rot_y_solution_passes():
    r = run("05-1", rot_y)
    assert r.status == "passed", r.feedback
    assert r.points == 2


def _sin_signs_swapped(phi):
    c, s = np.cos(phi), np.sin(phi)
    return np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]])


def _y_row_wrong(phi):
    R = rot_y(phi)
    R[1, 1] = np.cos(phi)
    return R


@pytest.mark.parametrize(
    "wrong, message",
    [
        (_sin_signs_swapped, r"transpose.*\+sin\(phi\) sits"),
        (lambda phi: rot_y(np.radians(phi)), "entry"),
        (_y_row_wrong, "leaves the Y axis alone"),
        (lambda phi: rot_y(phi).tolist(), None),
    ],
)
def test_rot_y_wrong_answers_fail_with_a_hint(wrong, message):
    r = run("05-1", wrong)
    if message is None:  # a nested list with the right numbers is accepted
        assert r.status == "passed", r.feedback
        return
    assert r.status == "failed"
    assert re.search(message, r.feedback), r.feedback


def test_rot_y_not_answered_is_an_error():
    r = run("05-1", not_answered)
    assert r.status == "error"
    assert "not answered yet" in r.feedback


# ---- 05-2 -------------------------------------------------------------------------------


def test_successive_solution_passes():
    r = run("05-2", successive)
    assert r.status == "passed", r.feedback


@pytest.mark.parametrize(
    "wrong, message",
    [
        (lambda R1, R2: R2 @ R1, "returned R2 @ R1.*post-multiplied"),
        (lambda R1, R2: R1 * R2, "entry"),
        (lambda R1, R2: None, "return"),
    ],
)
def test_successive_wrong_answers_fail_with_a_hint(wrong, message):
    r = run("05-2", wrong)
    assert r.status == "failed"
    assert re.search(message, r.feedback), r.feedback


def test_successive_not_answered_is_an_error():
    assert run("05-2", not_answered).status == "error"


# ---- 05-3 -------------------------------------------------------------------------------


@pytest.mark.parametrize("value", [max_entry_difference, 0.6124, np.sqrt(6) / 4])
def test_max_entry_difference_passes(value):
    r = run("05-3", value)
    assert r.status == "passed", r.feedback


@pytest.mark.parametrize(
    "wrong, message",
    [(0.0, "not equal"), (0.61, "largest absolute entry"), ("0.6124", "string")],
)
def test_max_entry_difference_wrong_values_fail(wrong, message):
    r = run("05-3", wrong)
    assert r.status == "failed"
    assert re.search(message, r.feedback), r.feedback


# ---- 05-4 -------------------------------------------------------------------------------


def test_compose_solution_passes():
    r = run("05-4", compose)
    assert r.status == "passed", r.feedback


def _compose_space(steps):
    R = np.eye(3)
    for axis, angle in steps:
        R = _simple(axis, angle) @ R
    return R


def _compose_degrees(steps):
    return compose([(a, np.radians(t)) for a, t in steps])


@pytest.mark.parametrize(
    "wrong, message",
    [
        (_compose_space, "reverse order"),
        (_compose_degrees, "entry"),
        (lambda steps: compose(steps[:2]), "entry"),
    ],
)
def test_compose_wrong_answers_fail_with_a_hint(wrong, message):
    r = run("05-4", wrong)
    assert r.status == "failed"
    assert re.search(message, r.feedback), r.feedback


def test_compose_not_answered_is_an_error():
    assert run("05-4", not_answered).status == "error"
