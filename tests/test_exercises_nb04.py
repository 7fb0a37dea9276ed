"""Exercises of notebook 04: the instructor's solutions pass, typical mistakes fail with a hint,
and an unanswered exercise (NotImplementedError) is an error, not a pass."""

import re

import numpy as np
import pytest

from course_lib.exercises import get, run_test


def run(ex_id, answer):
    return run_test(get(ex_id), answer)


# the instructor's solutions, as in notebooks/04_rodrigues_axis_angle.ipynb


def rodrigues(q, k, phi):
    q, k = np.asarray(q, dtype=float), np.asarray(k, dtype=float)
    c, s = np.cos(phi), np.sin(phi)
    return q * c + np.cross(k, q) * s + (1 - c) * np.dot(k, q) * k


def kphi_matrix(k, phi):
    kx, ky, kz = k
    c, s = np.cos(phi), np.sin(phi)
    v = 1 - c
    return np.array(
        [
            [kx * kx * v + c, kx * ky * v - kz * s, kx * kz * v + ky * s],
            [kx * ky * v + kz * s, ky * ky * v + c, ky * kz * v - kx * s],
            [kx * kz * v - ky * s, ky * kz * v + kx * s, kz * kz * v + c],
        ]
    )


phi_example1_deg = 45.0


def axis_at_pi(R):
    S = (np.asarray(R) + np.eye(3)) / 2
    j = int(np.argmax(np.diag(S)))
    return S[:, j] / np.linalg.norm(S[:, j])


def not_answered(*args):
    raise NotImplementedError()


# ---- 04-1 -------------------------------------------------------------------------------


def test_rodrigues_solution_passes():
    r = run("04-1", rodrigues)
    assert r.status == "passed", r.feedback
    assert r.points == 2


def _cos_instead_of_one_minus_cos(q, k, phi):
    c, s = np.cos(phi), np.sin(phi)
    return q * c + np.cross(k, q) * s + np.dot(k, q) * k


def _along_q(q, k, phi):
    c, s = np.cos(phi), np.sin(phi)
    return q * c + np.cross(k, q) * s + (1 - c) * np.dot(k, q) * q


@pytest.mark.parametrize(
    "wrong, message",
    [
        (lambda q, k, phi: rodrigues(q, k, -phi), "not Q x k"),
        (_cos_instead_of_one_minus_cos, r"factor \(1 - cos\(phi\)\)"),
        (_along_q, "multiple of k, not of Q"),
        (lambda q, k, phi: rodrigues(q, k, np.radians(phi)), "radians"),
        (lambda q, k, phi: list(rodrigues(q, k, phi))[:2], "shape"),
    ],
)
def test_rodrigues_wrong_answers_fail_with_a_hint(wrong, message):
    r = run("04-1", wrong)
    assert r.status == "failed"
    assert re.search(message, r.feedback), r.feedback


def test_rodrigues_not_answered_is_an_error():
    r = run("04-1", not_answered)
    assert r.status == "error"
    assert "not answered yet" in r.feedback


# ---- 04-2 -------------------------------------------------------------------------------


def test_kphi_matrix_solution_passes():
    r = run("04-2", kphi_matrix)
    assert r.status == "passed", r.feedback


def _wrong_r12_sign(k, phi):
    R = kphi_matrix(k, phi)
    R[0, 1] = k[0] * k[1] * (1 - np.cos(phi)) + k[2] * np.sin(phi)
    return R


def _wrong_diagonal(k, phi):
    R = kphi_matrix(k, phi)
    R[1, 1] = k[1] ** 2 * np.cos(phi) + (1 - np.cos(phi))
    return R


@pytest.mark.parametrize(
    "wrong, message",
    [
        (lambda k, phi: kphi_matrix(k, phi).T, "transpose"),
        (_wrong_r12_sign, r"entry \(0, 1\).*sign pattern"),
        (_wrong_diagonal, r"entry \(1, 1\).*diagonal entry"),
        (lambda k, phi: None, "return"),
    ],
)
def test_kphi_matrix_wrong_answers_fail_with_a_hint(wrong, message):
    r = run("04-2", wrong)
    assert r.status == "failed"
    assert re.search(message, r.feedback), r.feedback


def test_kphi_matrix_not_answered_is_an_error():
    assert run("04-2", not_answered).status == "error"


# ---- 04-3 -------------------------------------------------------------------------------


@pytest.mark.parametrize("value", [45.0, np.degrees(np.pi / 4), 45])
def test_example1_angle_passes(value):
    r = run("04-3", value)
    assert r.status == "passed", r.feedback


@pytest.mark.parametrize(
    "wrong, message", [(np.pi / 4, "radians where degrees"), (90.0, "trace"), (None, "None")]
)
def test_example1_angle_wrong_values_fail(wrong, message):
    r = run("04-3", wrong)
    assert r.status == "failed"
    assert re.search(message, r.feedback), r.feedback


# ---- 04-4 -------------------------------------------------------------------------------


def test_axis_at_pi_solution_passes():
    r = run("04-4", axis_at_pi)
    assert r.status == "passed", r.feedback


def test_axis_at_pi_accepts_either_sign():
    r = run("04-4", lambda R: -axis_at_pi(R))
    assert r.status == "passed", r.feedback


def _first_column(R):
    S = (np.asarray(R) + np.eye(3)) / 2
    with np.errstate(invalid="ignore"):
        return S[:, 0] / np.linalg.norm(S[:, 0])


@pytest.mark.parametrize(
    "wrong, message",
    [
        (lambda R: ((np.asarray(R) + np.eye(3)) / 2)[:, int(np.argmax(np.diag(R)))], "length"),
        (_first_column, "largest diagonal entry"),
        (lambda R: np.diag((np.asarray(R) + np.eye(3)) / 2), "k k\\^T"),
    ],
)
def test_axis_at_pi_wrong_answers_fail_with_a_hint(wrong, message):
    r = run("04-4", wrong)
    assert r.status == "failed"
    assert re.search(message, r.feedback), r.feedback


def test_axis_at_pi_not_answered_is_an_error():
    assert run("04-4", not_answered).status == "error"
