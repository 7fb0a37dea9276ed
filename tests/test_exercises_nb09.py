"""Exercises of notebook 09 (quaternions): the instructor's solutions pass, typical wrong answers
fail with a helpful message, and an unanswered exercise is an error, not a pass."""

import math

import numpy as np
import pytest

from course_lib import euler_parameters_from_axis_angle, quaternion_multiply
from course_lib.exercises import get, run_test

# ---- the instructor's solutions (the same code as in notebooks/09_quaternions.ipynb) ----


def qmul(p, q):
    p0, pv = p[0], np.asarray(p[1:], dtype=float)
    q0, qv = q[0], np.asarray(q[1:], dtype=float)
    scalar = p0 * q0 - np.dot(pv, qv)
    vector = p0 * qv + q0 * pv + np.cross(pv, qv)
    return np.concatenate([[scalar], vector])


def rotate(q, v):
    q = np.asarray(q, dtype=float)
    q_bar = q * np.array([1, -1, -1, -1])
    p = np.concatenate([[0.0], v])
    return quaternion_multiply(quaternion_multiply(q, p), q_bar)[1:]


EXAMPLE2_Q = np.array([0.70711, -0.28868, -0.28868, 0.57735])


def _q_zyz():
    qz30 = euler_parameters_from_axis_angle([0, 0, 1], np.radians(30))
    qy60 = euler_parameters_from_axis_angle([0, 1, 0], np.radians(60))
    qz90 = euler_parameters_from_axis_angle([0, 0, 1], np.radians(90))
    return quaternion_multiply(quaternion_multiply(qz30, qy60), qz90)


SOLUTIONS = {
    "09-1": qmul,
    "09-2": rotate,
    "09-3": float(np.degrees(2 * np.arccos(EXAMPLE2_Q[0]))),
    "09-4": _q_zyz(),
}


def status(ex_id, answer):
    return run_test(get(ex_id), answer)


@pytest.mark.parametrize("ex_id", sorted(SOLUTIONS))
def test_instructor_solution_passes(ex_id):
    result = status(ex_id, SOLUTIONS[ex_id])
    assert result.status == "passed", result.feedback


@pytest.mark.parametrize("ex_id", ["09-1", "09-2"])
def test_not_implemented_is_an_error_not_a_pass(ex_id):
    def placeholder(*args):
        raise NotImplementedError()

    result = status(ex_id, placeholder)
    assert result.status == "error"
    assert "not answered yet" in result.feedback


def test_registry_names():
    assert [get(i).name for i in sorted(SOLUTIONS)] == ["qmul", "rotate", "angle_deg", "q_zyz"]


# ---- 09-1 ----


def _flipped_cross(p, q):
    return qmul(q, p)


def _plus_dot(p, q):
    out = qmul(p, q)
    out[0] += 2 * np.dot(p[1:], q[1:])
    return out


def _no_cross(p, q):
    out = qmul(p, q)
    out[1:] -= np.cross(p[1:], q[1:])
    return out


@pytest.mark.parametrize(
    "wrong, match",
    [
        (_flipped_cross, "cross product has the wrong sign"),
        (_plus_dot, "p0 q0 - p.q"),
        (_no_cross, "misses the cross product"),
        (lambda p, q: np.asarray(p) * np.asarray(q), "qmul(i, j)"),
    ],
)
def test_qmul_wrong_answers(wrong, match):
    result = status("09-1", wrong)
    assert result.status == "failed"
    assert match in result.feedback


# ---- 09-2 ----


def _whole_quaternion(q, v):
    q = np.asarray(q, dtype=float)
    return quaternion_multiply(
        quaternion_multiply(q, np.concatenate([[0.0], v])), q * [1, -1, -1, -1]
    )


@pytest.mark.parametrize(
    "wrong, match",
    [
        (_whole_quaternion, "only the vector part"),
        (lambda q, v: np.asarray(v, dtype=float), "E22"),
        (lambda q, v: rotate(np.asarray(q) * [1, -1, -1, -1], v), "inverse rotation"),
        (lambda q, v: None, "return"),
    ],
)
def test_rotate_wrong_answers(wrong, match):
    result = status("09-2", wrong)
    assert result.status == "failed"
    assert match in result.feedback


# ---- 09-3 ----


@pytest.mark.parametrize(
    "wrong, match",
    [(45.0, "E23"), (math.pi / 2, "radians"), (180.0, "2 acos"), (60.0, "angle_deg")],
)
def test_angle_deg_wrong_values(wrong, match):
    result = status("09-3", wrong)
    assert result.status == "failed"
    assert match in result.feedback


def test_angle_deg_accepts_the_round_number():
    assert status("09-3", 90).status == "passed"


# ---- 09-4 ----


def test_q_zyz_exact_value_passes():
    s3 = math.sqrt(3)
    assert status("09-4", np.array([s3 / 4, 1 / 4, s3 / 4, 3 / 4])).status == "passed"


def test_q_zyz_wrong_order_and_sign_and_full_angle():
    qz30 = euler_parameters_from_axis_angle([0, 0, 1], np.radians(30))
    qy60 = euler_parameters_from_axis_angle([0, 1, 0], np.radians(60))
    qz90 = euler_parameters_from_axis_angle([0, 0, 1], np.radians(90))
    reverse = quaternion_multiply(quaternion_multiply(qz90, qy60), qz30)
    assert "space-fixed order" in status("09-4", reverse).feedback
    assert "q0 >= 0" in status("09-4", -_q_zyz()).feedback

    def full(k, deg):
        t = np.radians(deg)
        return np.concatenate([[np.cos(t)], np.asarray(k, dtype=float) * np.sin(t)])

    wrong = quaternion_multiply(
        quaternion_multiply(full([0, 0, 1], 30), full([0, 1, 0], 60)), full([0, 0, 1], 90)
    )
    assert "half angle" in status("09-4", wrong).feedback
