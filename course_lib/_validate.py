"""Input checks shared by every module.

Each ``check_*`` helper returns a clean float array or raises a :class:`ValueError` whose message
names the argument, says what is wrong and by how much. Nothing is silently repaired except what
the docstrings promise (for example, a rotation axis is normalised).
"""

import numpy as np

#: Largest accepted deviation of a rotation matrix from orthonormality, ``max|R^T R - U|``, and of
#: its determinant from +1. It accepts the lecture's 4-decimal Example 2 matrix (8.1e-5 off) and
#: rejects anything visibly wrong (0.05 off).
ORTHONORMALITY_TOL = 1e-3

#: Largest accepted deviation of an Euler-parameter vector (unit quaternion) from unit length.
UNIT_NORM_TOL = 1e-3

#: An axis shorter than this cannot give a direction.
ZERO_LENGTH_TOL = 1e-12

_AXES = "XYZ"


def as_float_array(x, name, last_shape):
    """Return ``x`` as a float array whose trailing dimensions are ``last_shape``.

    Raises ValueError for a wrong shape or for NaN/inf entries.
    """
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be numeric, got {type(x).__name__}: {exc}") from None
    n = len(last_shape)
    if a.ndim < n or a.shape[a.ndim - n :] != tuple(last_shape):
        want = "(..., " + ", ".join(str(s) for s in last_shape) + ")"
        raise ValueError(f"{name} must have shape {want}, got shape {a.shape}")
    if not np.isfinite(a).all():
        bad = int(np.size(a) - np.count_nonzero(np.isfinite(a)))
        raise ValueError(f"{name} contains {bad} NaN or infinite entr{'y' if bad == 1 else 'ies'}")
    return a


def as_angle(phi, name="phi"):
    """Return an angle (scalar or array, radians) as a float array; NaN/inf are rejected."""
    try:
        a = np.asarray(phi, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a number (radians), got {phi!r}: {exc}") from None
    if not np.isfinite(a).all():
        raise ValueError(f"{name} must be finite, got {phi!r}")
    return a


def orthonormality_error(R):
    """Return ``max|R^T R - U|`` over the last two axes (shape ``R.shape[:-2]``)."""
    c0, c1, c2 = R[..., :, 0], R[..., :, 1], R[..., :, 2]
    errs = (
        np.abs((c0 * c0).sum(-1) - 1.0),
        np.abs((c1 * c1).sum(-1) - 1.0),
        np.abs((c2 * c2).sum(-1) - 1.0),
        np.abs((c0 * c1).sum(-1)),
        np.abs((c0 * c2).sum(-1)),
        np.abs((c1 * c2).sum(-1)),
    )
    return np.maximum.reduce(errs)


def determinant(R):
    """Determinant of (..., 3, 3) matrices by the triple product (no LAPACK call)."""
    c0, c1, c2 = R[..., :, 0], R[..., :, 1], R[..., :, 2]
    return (
        c0[..., 0] * (c1[..., 1] * c2[..., 2] - c1[..., 2] * c2[..., 1])
        - c0[..., 1] * (c1[..., 0] * c2[..., 2] - c1[..., 2] * c2[..., 0])
        + c0[..., 2] * (c1[..., 0] * c2[..., 1] - c1[..., 1] * c2[..., 0])
    )


def _where(err_mask, noun="matrices"):
    """Describe the first offending batch index, for error messages."""
    if err_mask.ndim == 0:
        return ""
    idx = tuple(int(i) for i in np.argwhere(err_mask)[0])
    n = int(np.count_nonzero(err_mask))
    return f" (at batch index {idx}; {n} of {err_mask.size} {noun})"


def check_rotation_matrix(R, name="R", tol=ORTHONORMALITY_TOL):
    """Validate rotation matrices and return them as a float array of shape (..., 3, 3).

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Candidate rotation matrices ^A_B[R].
    name : str
        Name of the argument, used in error messages.
    tol : float
        Largest accepted ``max|R^T R - U|`` and ``|det R - 1|``.

    Raises
    ------
    ValueError
        Wrong shape, NaN/inf, a reflection (det < 0), or columns that are not orthonormal beyond
        ``tol``; the message gives the measured deviation.
    """
    R = as_float_array(R, name, (3, 3))
    det = determinant(R)
    neg = det < 0
    if np.any(neg):
        d = float(det[neg].flat[0]) if det.ndim else float(det)
        raise ValueError(
            f"{name} is a reflection, not a rotation: det = {d:.6g} < 0{_where(neg)}; "
            "a rotation matrix has det = +1 (right-handed frames)"
        )
    err = orthonormality_error(R)
    bad = (err > tol) | (np.abs(det - 1.0) > tol)
    if np.any(bad):
        e = float(np.max(err))
        d = float(det[bad].flat[0]) if det.ndim else float(det)
        raise ValueError(
            f"{name} is not a rotation matrix: its columns are not orthonormal, "
            f"max|R^T R - U| = {e:.3g} (det = {d:.6g}) exceeds the tolerance {tol:g}{_where(bad)}"
        )
    return R


def check_axis(k, name="k"):
    """Validate rotation axes (..., 3) and return them normalised to unit length."""
    k = as_float_array(k, name, (3,))
    n = np.sqrt((k * k).sum(-1))
    small = n < ZERO_LENGTH_TOL
    if np.any(small):
        raise ValueError(
            f"{name} has zero length (|{name}| = {float(np.min(n)):.3g}){_where(small, 'axes')}; "
            "a rotation axis needs a direction"
        )
    return k / n[..., None]


def check_quaternion(q, name="q"):
    """Validate quaternions (..., 4): shape, finite, not zero. Returns a float array."""
    q = as_float_array(q, name, (4,))
    n = np.sqrt((q * q).sum(-1))
    small = n < ZERO_LENGTH_TOL
    if np.any(small):
        raise ValueError(
            f"{name} is the zero quaternion (|{name}| = {float(np.min(n)):.3g})"
            f"{_where(small, 'quaternions')}; it has no inverse and describes no rotation"
        )
    return q


def check_unit_quaternion(q, name="eps", tol=UNIT_NORM_TOL):
    """Validate unit quaternions / Euler parameters (..., 4) and return them renormalised.

    The constraint of the lecture, e0^2 + e1^2 + e2^2 + e3^2 = 1, must hold within ``tol``.
    """
    q = check_quaternion(q, name)
    n = np.sqrt((q * q).sum(-1))
    bad = np.abs(n - 1.0) > tol
    if np.any(bad):
        v = float(n[bad].flat[0]) if n.ndim else float(n)
        raise ValueError(
            f"{name} is not a unit quaternion: |{name}| = {v:.6g}, off by {abs(v - 1):.3g} "
            f"(tolerance {tol:g}){_where(bad, 'quaternions')}; Euler parameters satisfy "
            "sum(eps**2) = 1, "
            f"divide by the norm first"
        )
    return q / n[..., None]


def check_sequence(sequence):
    """Validate an Euler-angle sequence and return it as a tuple of axis indices (0, 1, 2).

    Accepts three capital letters from X, Y, Z with no two consecutive equal, with or without
    dashes ("XYZ", "X-Y-Z").
    """
    if not isinstance(sequence, str):
        raise ValueError(f"sequence must be a string such as 'XYZ', got {sequence!r}")
    s = sequence.replace("-", "")
    if len(s) == 3 and s.islower() and set(s) <= set("xyz"):
        raise ValueError(
            f"sequence must be written in capitals, got {sequence!r}; choose body- or space-fixed "
            f"rotations with frame='body' or frame='space' (lower case means 'extrinsic' in scipy)"
        )
    if len(s) != 3 or not set(s) <= set(_AXES):
        raise ValueError(
            f"sequence must be three of the letters X, Y, Z (e.g. 'XYZ'), got {sequence!r}"
        )
    if s[0] == s[1] or s[1] == s[2]:
        raise ValueError(
            f"sequence {sequence!r} rotates twice in a row about the same axis; two consecutive "
            "axes must differ (the 12 valid sequences are XYZ XZY YZX YXZ ZXY ZYX XYX XZX YXY YZY "
            "ZXZ ZYZ)"
        )
    return tuple(_AXES.index(c) for c in s)


def check_frame(frame):
    """Validate ``frame``: 'body' (moving axes) or 'space' (fixed axes of {A})."""
    if frame not in ("body", "space"):
        raise ValueError(
            f"frame must be 'body' (rotations about the moving axes) or 'space' (about the fixed "
            f"axes of {{A}}), got {frame!r}"
        )
    return frame
