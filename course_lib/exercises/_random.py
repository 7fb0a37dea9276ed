"""Seeded random inputs for exercise tests: the same numbers on every run, so feedback is
reproducible (a student who re-runs a check sees the same failing case).

Inside a test (while :func:`course_lib.exercises.run_test` runs it) the helpers draw from one
generator per exercise, seeded from the exercise id: two calls give different numbers, and the
sequence is the same on every run and machine. Outside a test they draw from a generator seeded
with 0. Pass ``seed=`` to get an independent generator.

Private module; the public names are re-exported by :mod:`course_lib.exercises`.
"""

from __future__ import annotations

import numpy as np

from ._registry import current_rng

_FALLBACK = np.random.default_rng(0)


def rng(seed: int | None = None) -> np.random.Generator:
    """The generator of the running test (or a new one seeded with ``seed``)."""
    if seed is not None:
        return np.random.default_rng(seed)
    return current_rng() or _FALLBACK


def random_angles(n=None, low: float = -np.pi, high: float = np.pi, seed: int | None = None):
    """Angles in radians, uniform in ``[low, high)``: a float (``n=None``) or an array ``(n,)``.

    Values closer than 0.05 rad to 0 are avoided, so a sign error always shows.
    """
    g = rng(seed)
    size = 1 if n is None else n
    a = g.uniform(low, high, size)
    tiny = np.abs(a) < 0.05
    a[tiny] = np.copysign(0.05, a[tiny]) + a[tiny]
    return float(a[0]) if n is None else a


def random_unit_vectors(n=None, seed: int | None = None) -> np.ndarray:
    """Unit vectors, uniform on the sphere: shape ``(3,)`` (``n=None``) or ``(n, 3)``."""
    g = rng(seed)
    v = g.normal(size=(1 if n is None else n, 3))
    v /= np.linalg.norm(v, axis=-1, keepdims=True)
    return v[0] if n is None else v


def random_rotations(n=None, seed: int | None = None) -> np.ndarray:
    """Rotation matrices, uniform over all orientations: ``(3, 3)`` or ``(n, 3, 3)``.

    Random unit quaternions (normal samples, normalised) turned into matrices by
    :func:`course_lib.matrix_from_euler_parameters`.
    """
    from course_lib import matrix_from_euler_parameters

    g = rng(seed)
    q = g.normal(size=(1 if n is None else n, 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    R = matrix_from_euler_parameters(q)
    return R[0] if n is None else R


__all__ = ["rng", "random_angles", "random_unit_vectors", "random_rotations"]
