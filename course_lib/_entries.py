"""A 3x3 matrix as nine entries, each a float or an array over the batch.

The same formula code then serves one rotation (Python floats and the ``math`` module: the fast
path for classroom loops) and a batch of rotations (NumPy arrays). This module is private.
"""

import math
from types import SimpleNamespace

import numpy as np

from ._validate import ORTHONORMALITY_TOL, check_rotation_matrix

#: Math functions for one rotation (floats).
SCALAR = SimpleNamespace(
    atan2=math.atan2,
    hypot=math.hypot,
    sqrt=math.sqrt,
    cos=math.cos,
    sin=math.sin,
    where=lambda mask, a, b: a if mask else b,
    any=bool,
)

#: Math functions for a batch of rotations (arrays).
ARRAY = SimpleNamespace(
    atan2=np.arctan2,
    hypot=np.hypot,
    sqrt=np.sqrt,
    cos=np.cos,
    sin=np.sin,
    where=np.where,
    any=np.any,
)

#: The plane of a rotation about axis i: R_i(t) e_n1 = c e_n1 + s e_n2 with (n1, n2) below.
PLANE = ((1, 2), (2, 0), (0, 1))


def rotation_entries(R, name="R", tol=ORTHONORMALITY_TOL):
    """Validate rotation matrices and return ``(E, ops, batch_shape)``.

    ``E[i][j]`` is entry (i, j): a float for a single (3, 3) matrix (fast path, checked in pure
    Python), or a strided view ``R[..., i, j]`` for a batch. Errors come from
    :func:`course_lib._validate.check_rotation_matrix`, so their messages are the same.
    """
    if type(R) is np.ndarray and R.shape == (3, 3) and R.dtype == np.float64:
        E = R.tolist()
        (a, b, c), (d, e, f), (g, h, i) = E
        if all(map(math.isfinite, (a, b, c, d, e, f, g, h, i))):
            det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
            err = max(
                abs(a * a + d * d + g * g - 1.0),
                abs(b * b + e * e + h * h - 1.0),
                abs(c * c + f * f + i * i - 1.0),
                abs(a * b + d * e + g * h),
                abs(a * c + d * f + g * i),
                abs(b * c + e * f + h * i),
            )
            if det > 0 and err <= tol and abs(det - 1.0) <= tol:
                return E, SCALAR, None
    R = check_rotation_matrix(R, name, tol)
    if R.shape == (3, 3):
        return R.tolist(), SCALAR, None
    return [[R[..., i, j] for j in range(3)] for i in range(3)], ARRAY, R.shape[:-2]


def assemble(E, batch_shape):
    """Turn nine entries back into an ndarray of shape batch_shape + (3, 3)."""
    if batch_shape is None:
        return np.array(E, dtype=float)
    out = np.empty(tuple(batch_shape) + (3, 3))
    for i in range(3):
        for j in range(3):
            out[..., i, j] = E[i][j]
    return out


def simple(axis, c, s, one=1.0, zero=0.0):
    """Entries of the simple rotation R_axis given c = cos, s = sin (floats or arrays)."""
    E = [[zero, zero, zero], [zero, zero, zero], [zero, zero, zero]]
    n1, n2 = PLANE[axis]
    E[axis][axis] = one
    E[n1][n1] = c
    E[n2][n2] = c
    E[n2][n1] = s
    E[n1][n2] = -s
    return E


def premultiply(axis, c, s, E):
    """Entries of R_axis(t) @ E, where c = cos t, s = sin t (mixes rows n1, n2)."""
    n1, n2 = PLANE[axis]
    out = list(E)
    r1, r2 = E[n1], E[n2]
    out[n1] = [c * a - s * b for a, b in zip(r1, r2)]
    out[n2] = [s * a + c * b for a, b in zip(r1, r2)]
    return out


def premultiply_transpose(axis, c, s, E):
    """Entries of R_axis(t)^T @ E (mixes rows n1, n2 the other way)."""
    return premultiply(axis, c, -s, E)


def postmultiply_transpose(axis, c, s, E):
    """Entries of E @ R_axis(t)^T (mixes columns n1, n2)."""
    n1, n2 = PLANE[axis]
    out = [list(row) for row in E]
    for row_in, row in zip(E, out):
        a, b = row_in[n1], row_in[n2]
        row[n1] = c * a - s * b
        row[n2] = s * a + c * b
    return out


def angle_about(axis, E):
    """Angle t of a matrix that is (close to) R_axis(t), from the four entries of its plane."""
    n1, n2 = PLANE[axis]
    return E[n2][n1] - E[n1][n2], E[n1][n1] + E[n2][n2]
