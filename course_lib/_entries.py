"""A 3x3 matrix as nine entries, each a float or an array over the batch.

The same formula code then serves one rotation (Python floats and the ``math`` module: the fast
path for classroom loops) and a batch of rotations (NumPy arrays). This module is private.
"""

import math
from types import SimpleNamespace

import numpy as np

from ._validate import ORTHONORMALITY_TOL, as_float_array, check_rotation_matrix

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


#: Batches are processed in chunks of this many rotations, so that every temporary array stays
#: in the CPU cache (NumPy then runs at several times the speed of whole-array passes).
CHUNK = 8192


def _scalar_rotation(R, tol):
    """Entries of one float64 (3, 3) rotation as Python floats, or None if it fails the check."""
    E = R.tolist()
    (a, b, c), (d, e, f), (g, h, i) = E
    if not all(map(math.isfinite, (a, b, c, d, e, f, g, h, i))):
        return None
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
        return E
    return None


def _chunk_is_rotation(E, tol):
    """True if every matrix of a chunk (entries as arrays) passes the rotation check."""
    (a, b, c), (d, e, f), (g, h, i) = E
    det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
    err = np.maximum.reduce(
        [
            np.abs(a * a + d * d + g * g - 1.0),
            np.abs(b * b + e * e + h * h - 1.0),
            np.abs(c * c + f * f + i * i - 1.0),
            np.abs(a * b + d * e + g * h),
            np.abs(a * c + d * f + g * i),
            np.abs(b * c + e * f + h * i),
            np.abs(det - 1.0),
        ]
    )
    return bool(err.max(initial=0.0) <= tol)  # NaN compares False -> rejected


def map_rotations(R, kernel, tail, name="R", tol=ORTHONORMALITY_TOL):
    """Validate rotation matrices and apply ``kernel`` to their entries.

    ``kernel(E, ops)`` receives ``E[i][j]`` (floats with ``ops = SCALAR`` for a single matrix,
    arrays over a chunk with ``ops = ARRAY``) and returns the output components as a flat list in
    C order of ``tail``. Returns an array of shape ``batch + tail``. Invalid input raises the
    ValueError of :func:`course_lib._validate.check_rotation_matrix`.
    """
    if type(R) is np.ndarray and R.shape == (3, 3) and R.dtype == np.float64:
        E = _scalar_rotation(R, tol)
        if E is not None:
            return np.array(kernel(E, SCALAR), dtype=float).reshape(tail)
    R = as_float_array(R, name, (3, 3))
    if R.shape == (3, 3):
        E = _scalar_rotation(R, tol)
        if E is None:
            check_rotation_matrix(R, name, tol)  # raises with the measured deviation
        return np.array(kernel(E, SCALAR), dtype=float).reshape(tail)
    batch = R.shape[:-2]
    flat = R.reshape(-1, 3, 3)
    size = int(np.prod(tail))
    out = np.empty((flat.shape[0], size))
    for c0 in range(0, flat.shape[0], CHUNK):
        block = flat[c0 : c0 + CHUNK]
        E = [[block[:, i, j] for j in range(3)] for i in range(3)]
        if not _chunk_is_rotation(E, tol):
            check_rotation_matrix(R, name, tol)  # raises with the measured deviation
        for n, v in enumerate(kernel(E, ARRAY)):
            out[c0 : c0 + CHUNK, n] = v
    return out.reshape(tuple(batch) + tuple(tail))


def map_vectors(x, width, kernel, tail, check=None):
    """Apply ``kernel(components, ops)`` to vectors of length ``width`` (already validated).

    ``x`` is a float array of shape (..., width); the kernel gets a list of ``width`` components
    (floats for a single vector, arrays over a chunk otherwise) and returns the output components
    flat in C order of ``tail``. ``check(components, ops)``, if given, may raise on a chunk.
    """
    if x.shape == (width,):
        comps = x.tolist()
        if check is not None:
            check(comps, SCALAR)
        values = kernel(comps, SCALAR)
        if tail == (3, 3):  # one rotation matrix: skip the reshape (classroom loops)
            return np.array([values[0:3], values[3:6], values[6:9]])
        return np.array(values, dtype=float).reshape(tail)
    batch = x.shape[:-1]
    flat = x.reshape(-1, width)
    size = int(np.prod(tail))
    out = np.empty((flat.shape[0], size))
    for c0 in range(0, flat.shape[0], CHUNK):
        block = flat[c0 : c0 + CHUNK]
        comps = [block[:, n] for n in range(width)]
        if check is not None:
            check(comps, ARRAY)
        for n, v in enumerate(kernel(comps, ARRAY)):
            out[c0 : c0 + CHUNK, n] = v
    return out.reshape(tuple(batch) + tuple(tail))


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
    a0, a1, a2 = E[n1]
    b0, b1, b2 = E[n2]
    out[n1] = [c * a0 - s * b0, c * a1 - s * b1, c * a2 - s * b2]
    out[n2] = [s * a0 + c * b0, s * a1 + c * b1, s * a2 + c * b2]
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
