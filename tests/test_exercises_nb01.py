"""Exercises of notebook 01: the instructor's solutions pass, typical mistakes fail with a hint."""

import numpy as np
import pytest

import course_lib
from course_lib.dice import VERTICES
from course_lib.exercises import get, run_test


def result(ex_id, answer):
    return run_test(get(ex_id), answer)


def not_implemented(*args, **kwargs):
    raise NotImplementedError()


# ---- the instructor's solutions (the same code as in the notebook) -----------------------------


def spherical(p):
    x, y, z = p
    r = np.sqrt(x**2 + y**2 + z**2)
    theta = np.arctan2(np.sqrt(x**2 + y**2), z)
    phi = np.arctan2(y, x)
    return np.array([r, theta, phi])


def distances_unchanged(points, R):
    before = course_lib.pairwise_distances(points)
    after = course_lib.pairwise_distances(points @ np.asarray(R).T)
    return bool(np.allclose(before, after))


def d_06_solution():
    R = course_lib.matrix_from_axis_angle([1.0, -1.0, 1.0], np.radians(120.0))
    p0, p6 = R @ VERTICES[0], R @ VERTICES[6]
    return float(np.linalg.norm(p6 - p0))


SOLUTIONS = {
    "01-1": distances_unchanged,
    "01-2": spherical,
    "01-3": d_06_solution(),
    "01-4": {2, 4, 6},
}


@pytest.mark.parametrize("ex_id", sorted(SOLUTIONS))
def test_instructor_solution_passes(ex_id):
    res = result(ex_id, SOLUTIONS[ex_id])
    assert res.status == "passed", res.feedback
    assert res.points == get(ex_id).points


@pytest.mark.parametrize("ex_id", ["01-1", "01-2"])
def test_not_implemented_is_an_error_not_a_pass(ex_id):
    res = result(ex_id, not_implemented)
    assert res.status == "error"
    assert "not answered yet" in res.feedback
    assert res.points == 0


@pytest.mark.parametrize("ex_id", ["01-3", "01-4"])
def test_missing_value_fails(ex_id):
    res = result(ex_id, None)
    assert res.status == "failed"
    assert "None" in res.feedback


# ---- 01-2 ---------------------------------------------------------------------------------------


def spherical_elevation(p):
    x, y, z = p
    return np.array([np.linalg.norm(p), np.arctan2(z, np.hypot(x, y)), np.arctan2(y, x)])


def spherical_arctan(p):
    x, y, z = p
    return np.array([np.linalg.norm(p), np.arctan2(np.hypot(x, y), z), np.arctan(y / x)])


def spherical_degrees(p):
    return np.concatenate([spherical(p)[:1], np.degrees(spherical(p)[1:])])


def spherical_swapped(p):
    r, t, f = spherical(p)
    return np.array([r, f, t])


@pytest.mark.parametrize(
    "answer, match",
    [
        (spherical_elevation, "polar angle measured from \\+Z"),
        (spherical_arctan, "arctan2"),
        (spherical_degrees, "degrees"),
        (spherical_swapped, "order is \\(r, theta, phi\\)"),
        (lambda p: None, "forget the `return`"),
    ],
)
def test_spherical_mistakes_fail_with_a_hint(answer, match):
    res = result("01-2", answer)
    assert res.status == "failed"
    assert res.points == 0
    import re

    assert re.search(match, res.feedback), res.feedback


# ---- 01-1 ---------------------------------------------------------------------------------------


def distances_exact(points, R):
    before = course_lib.pairwise_distances(points)
    after = course_lib.pairwise_distances(points @ np.asarray(R).T)
    return bool(np.all(before == after))


def distances_by_det(points, R):
    return bool(np.isclose(np.linalg.det(R), 1.0))


def distances_by_rotation_test(points, R):
    return bool(course_lib.is_rotation_matrix(R))


def distances_elementwise(points, R):
    before = course_lib.pairwise_distances(points)
    after = course_lib.pairwise_distances(points @ np.asarray(R).T)
    return np.isclose(before, after)


@pytest.mark.parametrize(
    "answer, match",
    [
        (distances_exact, "np.allclose, not with =="),
        (distances_by_det, "det is 1, but det says nothing about distances"),
        (distances_by_rotation_test, "a mirror keeps all distances"),
        (distances_elementwise, "single True or False"),
        (lambda points, R: "yes", "should be True or False"),
    ],
)
def test_distances_mistakes_fail_with_a_hint(answer, match):
    res = result("01-1", answer)
    assert res.status == "failed"
    assert match in res.feedback, res.feedback


def test_distances_with_matrix_times_points_is_reported_as_an_error():
    res = result("01-1", lambda points, R: course_lib.pairwise_distances(R @ points))
    assert res.status == "error"
    assert "ValueError" in res.feedback or "matmul" in res.feedback


# ---- 01-3 ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "value, match",
    [
        (1.0, "length of an edge"),
        (np.sqrt(3.0), "body diagonal"),
        (2.0, "squared distance"),
        (0.5, "np.linalg.norm"),
        ("1.4142", "should be a number"),
    ],
)
def test_corner_distance_mistakes_fail_with_a_hint(value, match):
    res = result("01-3", value)
    assert res.status == "failed"
    assert match in res.feedback, res.feedback


def test_corner_distance_accepts_four_decimals():
    assert result("01-3", 1.4142).status == "passed"


# ---- 01-4 ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("value", [{2, 4, 6}, [6, 2, 4], (4, 6, 2), np.array([2, 4, 6])])
def test_hidden_faces_accepts_any_collection_in_any_order(value):
    assert result("01-4", value).status == "passed"


@pytest.mark.parametrize(
    "value, match",
    [
        ({1, 5, 3}, "which the lecture's die shows"),
        ({2, 4}, "three different faces"),
        ({2, 4, 7}, "from 1 to 6"),
        (6, "set \\(or list\\)"),
        ("246", "set \\(or list\\)"),
        ({2, 4, 5}, "7 - n"),
    ],
)
def test_hidden_faces_mistakes_fail_with_a_hint(value, match):
    import re

    res = result("01-4", value)
    assert res.status == "failed"
    assert re.search(match, res.feedback), res.feedback
