"""Every bad input gives a ValueError that names the argument, what is wrong and by how much;
every function accepts leading batch dimensions (here (2, 5, ...))."""

import re

import numpy as np
import pytest

import course_lib
from course_lib import (
    ORTHONORMALITY_TOL,
    UNIT_NORM_TOL,
    axis_angle_from_euler_parameters,
    axis_angle_from_matrix,
    axis_angle_from_matrix_lecture,
    check_rotation_matrix,
    direction_cosines,
    euler_from_matrix,
    euler_from_matrix_lecture,
    euler_parameters_from_axis_angle,
    euler_parameters_from_matrix,
    euler_parameters_from_matrix_lecture,
    is_gimbal_lock,
    is_rotation_matrix,
    matrix_from_axis_angle,
    matrix_from_euler,
    matrix_from_euler_parameters,
    quaternion_conjugate,
    quaternion_multiply,
    quaternion_norm,
    quaternion_rotate,
    rotate_vector,
    rotation_angle_from_trace,
    slerp,
)

pytestmark = pytest.mark.filterwarnings("ignore::course_lib.GimbalLockWarning")

EXAMPLE2_SLIDE = np.array(
    [[0.1667, -0.6498, -0.7416], [0.9832, 0.1667, 0.0749], [0.0749, -0.7416, 0.6667]]
)

#: Every public function that validates a rotation matrix argument named R.
VALIDATING = {
    "check_rotation_matrix": check_rotation_matrix,
    "axis_angle_from_matrix": axis_angle_from_matrix,
    "euler_from_matrix": euler_from_matrix,
    "euler_from_matrix_ZYZ_space": lambda R: euler_from_matrix(R, "ZYZ", "space"),
    "euler_from_matrix_both": lambda R: euler_from_matrix(R, both=True),
    "is_gimbal_lock": is_gimbal_lock,
    "euler_parameters_from_matrix": euler_parameters_from_matrix,
}
#: Functions that take R but only check its shape and finiteness (the lecture's formulas).
SHAPE_ONLY = {
    "is_rotation_matrix": is_rotation_matrix,
    "rotation_angle_from_trace": rotation_angle_from_trace,
    "axis_angle_from_matrix_lecture": axis_angle_from_matrix_lecture,
    "euler_from_matrix_lecture": euler_from_matrix_lecture,
    "euler_parameters_from_matrix_lecture": euler_parameters_from_matrix_lecture,
}
TAKES_R = {**VALIDATING, **SHAPE_ONLY}

SEQUENCE_USERS = {
    "matrix_from_euler": lambda seq, frame="body": matrix_from_euler([0.1, 0.2, 0.3], seq, frame),
    "euler_from_matrix": lambda seq, frame="body": euler_from_matrix(np.eye(3), seq, frame),
    "is_gimbal_lock": lambda seq, frame="body": is_gimbal_lock(np.eye(3), seq, frame),
}


def test_tolerances():
    assert ORTHONORMALITY_TOL == 1e-3
    assert 0 < UNIT_NORM_TOL <= 1e-3


# ---------------------------------------------------------------- rotation matrices


@pytest.mark.parametrize("shape", [(3, 4), (2, 2), (3,), (9,), (4, 3, 2)])
@pytest.mark.parametrize("func", TAKES_R.values(), ids=TAKES_R.keys())
def test_wrong_shape_of_r_is_rejected_with_the_shape_in_the_message(func, shape):
    expected = re.escape(f"got shape {shape}")
    with pytest.raises(ValueError, match=r"R must have shape \(\.\.\., 3, 3\), " + expected):
        func(np.ones(shape))


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("func", TAKES_R.values(), ids=TAKES_R.keys())
def test_nan_or_inf_in_r_is_rejected(func, bad):
    R = np.eye(3)
    R[1, 2] = bad
    with pytest.raises(ValueError, match="R contains 1 NaN or infinite entry"):
        func(R)


@pytest.mark.parametrize("func", TAKES_R.values(), ids=TAKES_R.keys())
def test_non_numeric_r_is_rejected(func):
    with pytest.raises(ValueError, match="R must be numeric"):
        func([["a", "b", "c"]] * 3)


@pytest.mark.parametrize("func", VALIDATING.values(), ids=VALIDATING.keys())
def test_reflection_is_rejected_with_its_determinant(func):
    with pytest.raises(ValueError, match=r"R is a reflection.*det = -1 < 0"):
        func(np.diag([1.0, 1.0, -1.0]))


@pytest.mark.parametrize("func", VALIDATING.values(), ids=VALIDATING.keys())
def test_non_orthonormal_by_0_05_is_rejected_with_the_measured_error(func):
    R = np.eye(3)
    R[0, 1] = 0.05
    with pytest.raises(
        ValueError, match=r"R is not a rotation matrix.*max\|R\^T R - U\| = 0\.05 .*0\.001"
    ):
        func(R)


def _off_by(err):
    """A rotation whose first two columns are err away from orthogonal (max|R^T R - U| = err)."""
    R = np.eye(3)
    R[0, 1] = err
    return R


@pytest.mark.parametrize("batch", [False, True], ids=["single", "batch"])
@pytest.mark.parametrize("func", VALIDATING.values(), ids=VALIDATING.keys())
def test_orthonormality_tolerance_boundary_is_1e_3(func, batch):
    """Just beyond ORTHONORMALITY_TOL is rejected, just within is accepted (single matrices
    and batches take different code paths)."""
    good, bad = _off_by(0.5 * ORTHONORMALITY_TOL), _off_by(2 * ORTHONORMALITY_TOL)
    if batch:
        good, bad = np.stack([np.eye(3), good]), np.stack([np.eye(3), bad])
    func(good)
    with pytest.raises(ValueError, match=r"max\|R\^T R - U\| = 0\.002"):
        func(bad)


@pytest.mark.parametrize("func", VALIDATING.values(), ids=VALIDATING.keys())
def test_det_one_but_not_orthogonal_is_rejected(func):
    with pytest.raises(ValueError, match="not orthonormal"):
        func(np.diag([2.0, 0.5, 1.0]))


@pytest.mark.parametrize("func", TAKES_R.values(), ids=TAKES_R.keys())
def test_the_slide_example_2_matrix_is_accepted(func):
    func(EXAMPLE2_SLIDE)


@pytest.mark.parametrize("func", VALIDATING.values(), ids=VALIDATING.keys())
def test_a_bad_matrix_in_a_batch_is_reported_with_its_index(func, random_rotations):
    R = np.array(random_rotations[:10]).reshape(2, 5, 3, 3)
    R[0, 4] = np.diag([1.0, -1.0, 1.0])
    with pytest.raises(ValueError, match=r"batch index \(0, 4\)"):
        func(R)


@pytest.mark.parametrize("name", ["a_axes", "b_axes"])
def test_direction_cosines_names_the_argument(name):
    good, bad = np.eye(3), np.eye(3) * 1.1
    args = (bad, good) if name == "a_axes" else (good, bad)
    with pytest.raises(ValueError, match=f"^{name} is not a rotation matrix"):
        direction_cosines(*args)


# ---------------------------------------------------------------- batches of matrices


def _as_tuple(out):
    return out if isinstance(out, tuple) else (out,)


@pytest.mark.parametrize("func", TAKES_R.values(), ids=TAKES_R.keys())
def test_functions_of_r_accept_batch_dimensions_2_5_3_3(func, random_rotations):
    R = np.array(random_rotations[:10]).reshape(2, 5, 3, 3)
    batched = _as_tuple(func(R))
    for i in range(2):
        for j in range(5):
            single = _as_tuple(func(R[i, j]))
            for b, s in zip(batched, single, strict=True):
                assert np.shape(b)[:2] == (2, 5)
                np.testing.assert_allclose(b[i, j], s, rtol=0, atol=1e-15)


# ---------------------------------------------------------------- angles, axes, sequences


@pytest.mark.parametrize("bad", [[0.1, 0.2], [[0.1, 0.2, 0.3, 0.4]], 0.3])
def test_euler_angles_of_a_wrong_shape_are_rejected(bad):
    with pytest.raises(ValueError, match=r"angles must have shape \(\.\.\., 3\), got shape"):
        matrix_from_euler(bad, "XYZ")


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_euler_angles_with_nan_or_inf_are_rejected(bad):
    with pytest.raises(ValueError, match="angles contains 1 NaN or infinite entry"):
        matrix_from_euler([0.1, bad, 0.3], "XYZ")
    with pytest.raises(ValueError, match="NaN or infinite"):
        matrix_from_euler(np.array([[0.1, 0.2, 0.3], [0.1, bad, 0.3]]), "XYZ")


@pytest.mark.parametrize(
    ("seq", "message"),
    [
        ("XXY", "rotates twice in a row about the same axis"),
        ("XYY", "rotates twice in a row about the same axis"),
        ("XY", "three of the letters X, Y, Z"),
        ("XYZX", "three of the letters X, Y, Z"),
        ("ABC", "three of the letters X, Y, Z"),
        ("", "three of the letters X, Y, Z"),
        ("xyz", r"capitals.*frame='body' or frame='space'"),
        ("z-y-z", r"capitals.*frame='body' or frame='space'"),
        (123, "sequence must be a string"),
        (None, "sequence must be a string"),
    ],
)
@pytest.mark.parametrize("func", SEQUENCE_USERS.values(), ids=SEQUENCE_USERS.keys())
def test_unknown_sequence_is_rejected_with_a_hint(func, seq, message):
    with pytest.raises(ValueError, match=message):
        func(seq)


def test_the_consecutive_axes_message_lists_the_12_valid_sequences():
    with pytest.raises(ValueError) as info:
        matrix_from_euler([0, 0, 0], "ZZX")
    for seq in course_lib.SEQUENCES:
        assert seq in str(info.value)


@pytest.mark.parametrize("frame", ["world", "Body", "fixed", "", None, 1])
@pytest.mark.parametrize("func", SEQUENCE_USERS.values(), ids=SEQUENCE_USERS.keys())
def test_unknown_frame_is_rejected(func, frame):
    with pytest.raises(ValueError, match=r"frame must be 'body' .* or 'space'"):
        func("XYZ", frame)


def test_symbolic_matrix_from_euler_validates_sequence_and_frame():
    from course_lib import symbolic

    t = symbolic.euler_symbols()
    with pytest.raises(ValueError, match="capitals"):
        symbolic.matrix_from_euler(t, "xyz")
    with pytest.raises(ValueError, match="frame must be"):
        symbolic.matrix_from_euler(t, "XYZ", "world")


AXIS_USERS = {
    "matrix_from_axis_angle": lambda k: matrix_from_axis_angle(k, 0.3),
    "rotate_vector": lambda k: rotate_vector([1.0, 0, 0], k, 0.3),
    "euler_parameters_from_axis_angle": lambda k: euler_parameters_from_axis_angle(k, 0.3),
}


@pytest.mark.parametrize("func", AXIS_USERS.values(), ids=AXIS_USERS.keys())
def test_zero_length_axis_is_rejected(func):
    with pytest.raises(ValueError, match=r"k has zero length \(\|k\| = 0\)"):
        func([0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="k has zero length"):
        func([[1.0, 0, 0], [0, 0, 0]])


@pytest.mark.parametrize("func", AXIS_USERS.values(), ids=AXIS_USERS.keys())
def test_axis_of_a_wrong_shape_or_nan_is_rejected(func):
    with pytest.raises(ValueError, match=r"k must have shape \(\.\.\., 3\), got shape \(2,\)"):
        func([1.0, 0.0])
    with pytest.raises(ValueError, match="k contains 1 NaN"):
        func([1.0, np.nan, 0.0])


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_angle_nan_or_inf_is_rejected(bad):
    with pytest.raises(ValueError, match="phi must be finite"):
        matrix_from_axis_angle([0, 0, 1], bad)
    with pytest.raises(ValueError, match="phi must be finite"):
        rotate_vector([1.0, 0, 0], [0, 0, 1], bad)
    with pytest.raises(ValueError, match="phi must be finite"):
        euler_parameters_from_axis_angle([0, 0, 1], bad)


def test_vector_of_a_wrong_shape_is_rejected():
    with pytest.raises(ValueError, match=r"v must have shape \(\.\.\., 3\), got shape \(4,\)"):
        rotate_vector([1.0, 0, 0, 0], [0, 0, 1], 0.3)
    with pytest.raises(ValueError, match=r"v must have shape \(\.\.\., 3\)"):
        quaternion_rotate([1.0, 0, 0, 0], [1.0, 0])


# ---------------------------------------------------------------- quaternions


UNIT_USERS = {
    "matrix_from_euler_parameters": (matrix_from_euler_parameters, "eps"),
    "axis_angle_from_euler_parameters": (axis_angle_from_euler_parameters, "eps"),
    "quaternion_rotate": (lambda q: quaternion_rotate(q, [1.0, 0, 0]), "q"),
    "slerp_q0": (lambda q: slerp(q, [1.0, 0, 0, 0], 0.5), "q0"),
    "slerp_q1": (lambda q: slerp([1.0, 0, 0, 0], q, 0.5), "q1"),
}


@pytest.mark.parametrize(("func", "name"), UNIT_USERS.values(), ids=UNIT_USERS.keys())
def test_zero_quaternion_is_rejected(func, name):
    with pytest.raises(ValueError, match=f"{name} is the zero quaternion"):
        func([0.0, 0.0, 0.0, 0.0])


@pytest.mark.parametrize(("func", "name"), UNIT_USERS.values(), ids=UNIT_USERS.keys())
def test_non_unit_euler_parameters_are_rejected_with_the_norm(func, name):
    with pytest.raises(
        ValueError, match=rf"{name} is not a unit quaternion: \|{name}\| = 1\.41421, off by 0\.414"
    ):
        func([1.0, 1.0, 0.0, 0.0])


@pytest.mark.parametrize(("func", "name"), UNIT_USERS.values(), ids=UNIT_USERS.keys())
def test_nearly_unit_euler_parameters_are_accepted(func, name):
    func(np.array([1.0, 1.0, 0.0, 0.0]) / np.sqrt(2) * (1 + 0.5 * UNIT_NORM_TOL))


def test_non_unit_euler_parameters_in_a_batch_are_reported_with_their_index():
    q = np.tile([1.0, 0, 0, 0], (2, 5, 1))
    q[1, 1] = [0.5, 0, 0, 0]
    with pytest.raises(ValueError, match=r"batch index \(1, 1\)"):
        matrix_from_euler_parameters(q)


QUATERNION_USERS = {
    "quaternion_multiply_p": (lambda q: quaternion_multiply(q, [1.0, 0, 0, 0]), "p"),
    "quaternion_multiply_q": (lambda q: quaternion_multiply([1.0, 0, 0, 0], q), "q"),
    "quaternion_conjugate": (quaternion_conjugate, "q"),
    "quaternion_norm": (quaternion_norm, "q"),
    **UNIT_USERS,
}


@pytest.mark.parametrize(("func", "name"), QUATERNION_USERS.values(), ids=QUATERNION_USERS.keys())
def test_quaternion_of_a_wrong_shape_is_rejected(func, name):
    with pytest.raises(
        ValueError, match=rf"{name} must have shape \(\.\.\., 4\), got shape \(3,\)"
    ):
        func([1.0, 0.0, 0.0])


@pytest.mark.parametrize(("func", "name"), QUATERNION_USERS.values(), ids=QUATERNION_USERS.keys())
def test_quaternion_with_nan_is_rejected(func, name):
    with pytest.raises(ValueError, match=f"{name} contains 1 NaN or infinite entry"):
        func([1.0, 0.0, np.nan, 0.0])


def test_slerp_rejects_a_nan_parameter():
    with pytest.raises(ValueError, match="t must be"):
        slerp([1.0, 0, 0, 0], [0, 1.0, 0, 0], np.nan)
