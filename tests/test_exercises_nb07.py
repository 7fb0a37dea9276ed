"""Exercise checks of notebook 07 (space-fixed rotations): the instructor's solutions pass,
typical wrong answers fail with a helpful message, and an unanswered exercise is an error."""

import numpy as np
import pytest

from course_lib import matrix_from_axis_angle, matrix_from_euler, rot_x, rot_y
from course_lib.exercises import get, run_test

# ---- the instructor's solutions (the same code as in notebooks/07_space_fixed_rotations.ipynb)


def space_xyz(t1, t2, t3):
    c1, s1 = np.cos(t1), np.sin(t1)
    c2, s2 = np.cos(t2), np.sin(t2)
    c3, s3 = np.cos(t3), np.sin(t3)
    return np.array(
        [
            [c2 * c3, s1 * s2 * c3 - c1 * s3, c1 * s2 * c3 + s1 * s3],
            [c2 * s3, s1 * s2 * s3 + c1 * c3, c1 * s2 * s3 - s1 * c3],
            [-s2, s1 * c2, c1 * c2],
        ]
    )


_angles = np.radians([60, 45, -75])
_A_B2 = rot_y(_angles[1]) @ rot_x(_angles[0])
r21_value = matrix_from_axis_angle(_A_B2.T @ [0, 0, 1], _angles[2])[1, 0]


def space_to_body(sequence, angles):
    body_sequence = sequence.replace("-", "")[::-1]
    body_angles = np.asarray(angles, dtype=float)[::-1]
    return body_sequence, body_angles


def not_answered(*args):
    raise NotImplementedError()


SOLUTIONS = {"07-1": r21_value, "07-2": space_xyz, "07-3": space_to_body}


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
    assert names == {"07-1": "r21_value", "07-2": "space_xyz", "07-3": "space_to_body"}


def test_r21_is_the_corrected_lecture_number():
    assert f"{r21_value:.4f}" == "-0.6624"
    assert result("07-1", -0.6624).passed


def test_space_xyz_gives_the_lecture_matrix():
    expected = [[0.1830, 0.6415, -0.7450], [-0.6830, -0.4621, -0.5657], [-0.7071, 0.6124, 0.3536]]
    assert np.allclose(space_xyz(*_angles), expected, atol=6e-5)


# ---- unanswered is an error ------------------------------------------------------------------


@pytest.mark.parametrize("ex_id", ["07-2", "07-3"])
def test_not_implemented_is_an_error_not_a_pass(ex_id):
    res = result(ex_id, not_answered)
    assert res.status == "error"
    assert res.points == 0
    assert "not answered yet" in res.feedback


# ---- typical wrong answers fail with a hint ------------------------------------------------


@pytest.mark.parametrize(
    ("wrong", "message"),
    [
        (lambda t1, t2, t3: matrix_from_euler([t1, t2, t3], "XYZ", "body"), "body-fixed"),
        (lambda t1, t2, t3: space_xyz(t3, t2, t1), "swapped"),
        (lambda t1, t2, t3: space_xyz(t1, t2, t3).T, "transpose"),
        (lambda t1, t2, t3: space_xyz(*np.radians([t1, t2, t3])), "already in radians"),
        (lambda t1, t2, t3: space_xyz(t1, t2, t3)[:2], "shape"),
    ],
)
def test_space_xyz_wrong_answers(wrong, message):
    res = result("07-2", wrong)
    assert res.status == "failed", res.feedback
    assert res.points == 0
    assert message in res.feedback


@pytest.mark.parametrize(
    ("value", "message"),
    [
        (-0.0206, "E4"),
        (0.6624, "wrong sign"),
        (0.0206, "r12"),
        (-0.6830, "final matrix"),
        (0.5, "take row 2, column 1"),
        (None, "None"),
    ],
)
def test_r21_wrong_values(value, message):
    res = result("07-1", value)
    assert res.status == "failed"
    assert message in res.feedback


@pytest.mark.parametrize(
    ("wrong", "message"),
    [
        (lambda seq, a: (seq, np.asarray(a)[::-1]), "read it backwards"),
        (lambda seq, a: (seq[::-1], a), "angles must be reversed"),
        (lambda seq, a: seq[::-1], "pair"),
        (lambda seq, a: (list(seq[::-1]), a[::-1]), "string"),
        (lambda seq, a: ("XXY", a[::-1]), "not one of the 12"),
    ],
)
def test_space_to_body_wrong_answers(wrong, message):
    res = result("07-3", wrong)
    assert res.status == "failed", res.feedback
    assert message in res.feedback


def test_space_to_body_hint_for_classical_sequences():
    """ZYZ reads the same backwards: the hint says the angles must still swap."""

    def keeps_classical_angles(seq, a):
        rev = seq[::-1]
        return (rev, a) if seq == rev else (rev, np.asarray(a)[::-1])

    res = result("07-3", keeps_classical_angles)
    assert res.status == "failed"
    assert "reads the same backwards" in res.feedback


def test_space_to_body_accepts_dashes_and_lists():
    res = result("07-3", lambda seq, a: ("-".join(seq[::-1]), list(a)[::-1]))
    assert res.passed, res.feedback
