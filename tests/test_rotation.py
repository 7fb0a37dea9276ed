"""Tests for course_lib.rotation: direction cosines (T4), properties of R (T7), simple rotations
(T12), successive rotations and their non-commutativity (T13), Example 1 (T5)."""

import numpy as np
import pytest

from course_lib import (
    ORTHONORMALITY_TOL,
    check_rotation_matrix,
    direction_cosines,
    is_rotation_matrix,
    rot_axis,
    rot_x,
    rot_y,
    rot_z,
)

ROT = {"X": rot_x, "Y": rot_y, "Z": rot_z}

#: The slide's Example 2 matrix, printed to 4 decimals (orthonormal only to 8.1e-5).
EXAMPLE2_SLIDE = np.array(
    [[0.1667, -0.6498, -0.7416], [0.9832, 0.1667, 0.0749], [0.0749, -0.7416, 0.6667]]
)


def _written_out(axis, phi):
    """The lecture's simple rotations, entry by entry (T12)."""
    c, s = np.cos(phi), np.sin(phi)
    return {
        "X": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]),
        "Y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
        "Z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]),
    }[axis]


# ---------------------------------------------------------------- simple rotations (T12)


@pytest.mark.parametrize("axis", "XYZ")
@pytest.mark.parametrize("phi", [0.0, 0.3, -1.2, np.pi / 2, np.pi, 2.5, -np.pi + 1e-3])
def test_simple_rotation_matches_the_lecture_entries(axis, phi):
    np.testing.assert_allclose(ROT[axis](phi), _written_out(axis, phi), rtol=0, atol=1e-16)


@pytest.mark.parametrize("axis", "XYZ")
def test_simple_rotation_matches_scipy(axis, scipy_rotation):
    phi = 0.7
    expected = scipy_rotation.from_euler(axis.lower(), phi).as_matrix()
    np.testing.assert_allclose(ROT[axis](phi), expected, rtol=0, atol=1e-15)


def test_rot_y_has_plus_sine_at_entry_1_3():
    R = rot_y(0.5)
    assert R[0, 2] == pytest.approx(np.sin(0.5))
    assert R[2, 0] == pytest.approx(-np.sin(0.5))


@pytest.mark.parametrize("axis", "XYZ")
@pytest.mark.parametrize(
    "phi",
    [0.4, 3, np.float64(0.4), np.float32(0.4), np.array(0.4), [0.4]],
    ids=["float", "int", "float64", "float32", "0d", "list"],
)
def test_simple_rotation_accepts_every_scalar_type_with_the_same_result(axis, phi):
    R = ROT[axis](phi)
    expected = _written_out(axis, float(np.ravel(phi)[0]))
    assert R.shape == np.shape(phi) + (3, 3)
    assert R.dtype == np.float64
    np.testing.assert_allclose(R.reshape(3, 3), expected, rtol=0, atol=1e-7)


@pytest.mark.parametrize("axis", "XYZ")
def test_simple_rotation_accepts_batch_dimensions(axis, rng):
    phi = rng.uniform(-np.pi, np.pi, size=(2, 5))
    R = ROT[axis](phi)
    assert R.shape == (2, 5, 3, 3)
    for i in range(2):
        for j in range(5):
            np.testing.assert_allclose(R[i, j], _written_out(axis, phi[i, j]), atol=1e-16)


@pytest.mark.parametrize("axis", "XYZ")
@pytest.mark.parametrize("bad", [np.nan, np.inf, np.array([0.1, np.nan])])
def test_simple_rotation_rejects_nan_and_inf(axis, bad):
    with pytest.raises(ValueError, match="phi must be finite"):
        ROT[axis](bad)


@pytest.mark.parametrize(("name", "index"), [("X", 0), ("Y", 1), ("Z", 2)])
def test_rot_axis_by_letter_or_index(name, index):
    np.testing.assert_array_equal(rot_axis(name, 0.3), ROT[name](0.3))
    np.testing.assert_array_equal(rot_axis(index, 0.3), ROT[name](0.3))


@pytest.mark.parametrize("bad", ["x", "W", 3, -1])
def test_rot_axis_rejects_an_unknown_axis(bad):
    with pytest.raises(ValueError, match="axis must be 'X', 'Y', 'Z'"):
        rot_axis(bad, 0.3)


@pytest.mark.parametrize("axis", "XYZ")
def test_simple_rotation_inverse_is_minus_angle_and_transpose(axis):
    R = ROT[axis](0.9)
    np.testing.assert_allclose(ROT[axis](-0.9), R.T, atol=1e-16)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-15)


# ---------------------------------------------------------------- Example 1 (T5)


def test_example_1_is_45_degrees_about_z():
    h = 1 / np.sqrt(2)
    expected = np.array([[h, -h, 0], [h, h, 0], [0, 0, 1]])
    np.testing.assert_allclose(rot_z(np.radians(45)), expected, atol=1e-16)
    np.testing.assert_allclose(rot_z(np.radians(45)).round(4), expected.round(4))


# ---------------------------------------------------------------- direction cosines (T4)


def test_direction_cosines_of_a_frame_with_respect_to_the_identity_is_its_axes(rng, scipy_rotation):
    B = scipy_rotation.random(rng=rng).as_matrix()
    np.testing.assert_allclose(direction_cosines(np.eye(3), B), B, atol=1e-15)


def test_direction_cosines_entry_ij_is_axis_i_of_a_dot_axis_j_of_b(rng, scipy_rotation):
    A, B = scipy_rotation.random(2, rng=rng).as_matrix()
    R = direction_cosines(A, B)
    for i in range(3):
        for j in range(3):
            assert R[i, j] == pytest.approx(A[:, i] @ B[:, j], abs=1e-15)
    # and it maps B-coordinates to A-coordinates: ^A r = R ^B r
    rb = np.array([0.3, -1.0, 2.0])
    world = B @ rb
    np.testing.assert_allclose(A.T @ world, R @ rb, atol=1e-14)


def test_direction_cosines_mnemonic_on_example_2_erratum_e11():
    """E11: r21 = X_B . Y_A (0.9832), not Y_B . X_A (which is r12 = -0.6498)."""
    R = check_rotation_matrix(EXAMPLE2_SLIDE)
    XA, YA = np.eye(3)[:, 0], np.eye(3)[:, 1]
    XB, YB, ZB = R[:, 0], R[:, 1], R[:, 2]
    assert XB @ YA == pytest.approx(0.9832)
    assert YB @ XA == pytest.approx(-0.6498)
    assert ZB @ XA == pytest.approx(R[0, 2])  # E12: r13 = X_A . Z_B
    np.testing.assert_allclose(direction_cosines(np.eye(3), R), R, atol=1e-15)


def test_direction_cosines_accepts_batch_dimensions(scipy_rotation, rng):
    A = scipy_rotation.random(10, rng=rng).as_matrix().reshape(2, 5, 3, 3)
    B = scipy_rotation.random(10, rng=rng).as_matrix().reshape(2, 5, 3, 3)
    R = direction_cosines(A, B)
    assert R.shape == (2, 5, 3, 3)
    np.testing.assert_allclose(R[1, 2], A[1, 2].T @ B[1, 2], atol=1e-15)


def test_direction_cosines_names_the_bad_argument():
    with pytest.raises(ValueError, match="b_axes is a reflection"):
        direction_cosines(np.eye(3), np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match="a_axes must have shape"):
        direction_cosines(np.eye(2), np.eye(3))


# ---------------------------------------------------------------- properties of R (T7)


def test_random_rotations_are_orthonormal_with_det_one(random_rotations):
    R = random_rotations[:1000]
    np.testing.assert_allclose(
        R @ np.swapaxes(R, -1, -2), np.broadcast_to(np.eye(3), R.shape), atol=1e-15
    )
    assert np.all(is_rotation_matrix(R))
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=1e-14)


def test_is_rotation_matrix_accepts_the_4_decimal_example_2_slide_matrix():
    assert ORTHONORMALITY_TOL == 1e-3
    assert is_rotation_matrix(EXAMPLE2_SLIDE) is True
    np.testing.assert_array_equal(check_rotation_matrix(EXAMPLE2_SLIDE), EXAMPLE2_SLIDE)


def test_is_rotation_matrix_det_one_alone_is_not_enough():
    """T7 / E13: diag(2, 1/2, 1) has det 1 but is not orthogonal."""
    D = np.diag([2.0, 0.5, 1.0])
    assert np.linalg.det(D) == pytest.approx(1.0)
    assert is_rotation_matrix(D) is False


def test_is_rotation_matrix_rejects_a_reflection():
    assert is_rotation_matrix(np.diag([1.0, 1.0, -1.0])) is False
    assert is_rotation_matrix(-rot_z(0.3)) is False


def test_is_rotation_matrix_rejects_an_error_of_0_05():
    R = rot_x(0.4).copy()
    R[1, 2] += 0.05
    assert is_rotation_matrix(R) is False
    assert is_rotation_matrix(R, tol=0.2) is True


def test_is_rotation_matrix_tolerance_is_respected_on_both_sides():
    R = np.diag([1.0 + 4e-4, 1.0, 1.0])  # |R^T R - U| = 8e-4, det off by 4e-4
    assert is_rotation_matrix(R) is True
    assert is_rotation_matrix(R, tol=1e-4) is False


def test_is_rotation_matrix_returns_a_bool_array_for_a_batch(random_rotations):
    R = np.array(random_rotations[:10]).reshape(2, 5, 3, 3)
    R[1, 3] = np.diag([2.0, 0.5, 1.0])
    ok = is_rotation_matrix(R)
    assert ok.shape == (2, 5)
    assert ok.dtype == bool
    assert ok.sum() == 9
    assert not ok[1, 3]


def test_check_rotation_matrix_returns_a_float_array():
    R = check_rotation_matrix([[1, 0, 0], [0, 0, -1], [0, 1, 0]])
    assert isinstance(R, np.ndarray)
    assert R.dtype == np.float64
    np.testing.assert_array_equal(R, rot_x(np.pi / 2).round(12) + 0.0)


def test_check_rotation_matrix_accepts_batch_dimensions(random_rotations):
    R = random_rotations[:10].reshape(2, 5, 3, 3)
    np.testing.assert_array_equal(check_rotation_matrix(R), R)


def test_check_rotation_matrix_reports_the_batch_index_of_a_bad_matrix(random_rotations):
    R = np.array(random_rotations[:10]).reshape(2, 5, 3, 3)
    R[1, 3] = np.diag([2.0, 0.5, 1.0])
    with pytest.raises(ValueError, match=r"\(1, 3\)"):
        check_rotation_matrix(R)


def test_check_rotation_matrix_uses_the_given_name_and_tolerance():
    R = np.diag([1.0 + 4e-4, 1.0, 1.0])
    with pytest.raises(ValueError, match="^frame_B is not a rotation matrix"):
        check_rotation_matrix(R, name="frame_B", tol=1e-4)
    check_rotation_matrix(R, name="frame_B")  # default tolerance 1e-3 accepts it


# ---------------------------------------------------------------- successive rotations (T13)


def test_non_commutativity_example_largest_difference_is_0_6124():
    A = rot_x(np.radians(60)) @ rot_y(np.radians(45))
    B = rot_y(np.radians(45)) @ rot_x(np.radians(60))
    assert np.max(np.abs(A - B)) == pytest.approx(0.6124, abs=5e-5)
    assert np.max(np.abs(A - B)) == pytest.approx(np.sqrt(6) / 4, abs=1e-15)


@pytest.mark.parametrize("axis", "XYZ")
def test_post_multiplying_keeps_column_j_pre_multiplying_keeps_row_j(axis, rng, scipy_rotation):
    """T4 remark: rotating about X_B keeps column 1; rotating about Y_A keeps row 2."""
    j = "XYZ".index(axis)
    R = scipy_rotation.random(rng=rng).as_matrix()
    post = R @ ROT[axis](0.8)
    pre = ROT[axis](0.8) @ R
    np.testing.assert_allclose(post[:, j], R[:, j], atol=1e-15)
    np.testing.assert_allclose(pre[j, :], R[j, :], atol=1e-15)
    others = [i for i in range(3) if i != j]
    assert np.max(np.abs(post[:, others] - R[:, others])) > 1e-3
    assert np.max(np.abs(pre[others, :] - R[others, :])) > 1e-3


@pytest.mark.parametrize("axis", "XYZ")
def test_rotation_about_a_moved_axis_is_post_multiplication(axis, rng, scipy_rotation):
    """T13: R(R1 e_j, t) R1 = R1 R_j(t)."""
    j = "XYZ".index(axis)
    R1 = scipy_rotation.random(rng=rng).as_matrix()
    moved_axis = R1[:, j]
    about_moved = scipy_rotation.from_rotvec(moved_axis * 0.6).as_matrix()
    np.testing.assert_allclose(about_moved @ R1, R1 @ ROT[axis](0.6), atol=1e-14)
