"""Exercises of notebook 01 (rigid body and position).

* ``01-1``: write ``distances_unchanged(points, R)``: does the map p -> R p keep every distance
  between the points (a rigid motion) or not?
* ``01-2``: write ``spherical(p)``, the spherical coordinates (r, theta, phi) of a point, with
  theta the polar angle from +Z and phi the azimuth from +X (radians).
* ``01-3``: the value ``d_06``, the distance between the corners 0 and 6 of the die after it has
  been turned (a face diagonal, sqrt 2: the same as before).
* ``01-4``: the value ``hidden_faces``: the lecture's die shows the faces 1, 5 and 3; which faces
  are hidden? (Opposite faces sum to 7.)
"""

import numpy as np

import course_lib

from . import (
    Failed,
    call_with,
    describe_call,
    exercise,
    expect_close,
    random_rotations,
    rng,
)

# --------------------------------------------------------------------------------------------
# 01-2 spherical coordinates

#: Fixed test points: every octant sign of x and y, the +Z and -Z axes, a point in the X-Y plane.
_POINTS = (
    (1.0, 1.0, 1.0),
    (-1.0, 2.0, -2.0),
    (-3.0, -4.0, 12.0),
    (2.0, -1.0, 0.5),
    (3.0, -4.0, 0.0),
    (0.0, 0.0, 2.0),
    (0.0, 0.0, -1.5),
)


def _spherical_hint(p):
    def hint(index, got, expected):
        r, th, ph = expected
        g = np.asarray(got, dtype=float)
        if np.allclose(g, [r, ph, th], atol=1e-7):
            return "the order is (r, theta, phi): the polar angle theta comes second"
        if np.allclose(g[1:], np.degrees([th, ph]), atol=1e-6):
            return "the angles look like degrees; return them in radians"
        if np.isclose(g[0], r) and np.isclose(g[1], np.pi / 2 - th, atol=1e-7):
            return (
                "theta looks like the elevation above the X-Y plane; here theta is the polar "
                "angle measured from +Z: theta = atan2(sqrt(x^2 + y^2), z)"
            )
        if index == (2,) and np.isclose(abs(g[2] - ph), np.pi, atol=1e-7):
            return (
                "phi is off by 180 degrees: np.arctan(y / x) cannot tell (x, y) from (-x, -y); "
                "use np.arctan2(y, x)"
            )
        if index == (0,):
            return "r is the distance from the origin, sqrt(x^2 + y^2 + z^2)"
        return None

    return hint


@exercise("01-2", "spherical", points=2, title="spherical coordinates (r, theta, phi) of a point")
def check_spherical(answer):
    g = rng()
    points = [np.array(p) for p in _POINTS] + list(g.normal(scale=2.0, size=(5, 3)))
    for p in points:
        got = call_with(answer, p)
        expected = course_lib.spherical_from_cartesian(p)
        expect_close(
            got, expected, describe_call("spherical", p), atol=1e-9, hint_fn=_spherical_hint(p)
        )
    return "spherical(p) gives (r, theta, phi) with theta from +Z and phi from +X"


# --------------------------------------------------------------------------------------------
# 01-1 distances unchanged


def _as_bool(got, what):
    if isinstance(got, (bool, np.bool_)):
        return bool(got)
    if got is None:
        raise Failed(f"{what} is None - did you forget the `return`?")
    if isinstance(got, np.ndarray) and got.size != 1:
        raise Failed(
            f"{what} should be a single True or False, got an array of shape {got.shape} - "
            "np.allclose(...) gives one bool; (a == b) gives one bool per entry"
        )
    raise Failed(f"{what} should be True or False, got {type(got).__name__} {got!r}")


def _points(n=5):
    return rng().normal(size=(n, 3))


# (matrix, expected answer, hint if the answer is wrong)
def _distance_cases():
    rot = random_rotations(3)
    return [
        (course_lib.rot_z(np.pi / 4), True, "rot_z(45 deg) is a rotation"),
        (rot[0], True, "a random rotation"),
        (rot[1], True, "a random rotation"),
        (
            np.diag([2.0, 0.5, 1.0]),
            False,
            "diag(2, 0.5, 1) stretches X and squeezes Y (its det is 1, but det says nothing "
            "about distances)",
        ),
        (
            np.array([[1.0, 0.4, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]),
            False,
            "a shear deforms the body",
        ),
        (1.01 * rot[2], False, "1.01 R stretches every distance by 1 %"),
        (
            np.diag([1.0, 1.0, -1.0]),
            True,
            "a mirror keeps every distance too (it is not a motion, but that is another test: "
            "det = -1)",
        ),
    ]


@exercise("01-1", "distances_unchanged", points=2, title="does p -> R p keep all distances?")
def check_distances_unchanged(answer):
    for M, expected, why in _distance_cases():
        pts = _points()
        what = describe_call("distances_unchanged", pts, M)
        got = _as_bool(call_with(answer, pts, M), what)
        if got == expected:
            continue
        if expected:
            hint = (
                "the distances agree only up to rounding errors (about 1e-16): compare with "
                "np.allclose, not with =="
            )
            if np.allclose(M.T @ M, np.eye(3)) and np.linalg.det(M) < 0:
                hint = (
                    "a mirror keeps all distances, so the answer is True; do not test det(R) here"
                )
        else:
            hint = (
                "compare the pairwise distances (course_lib.pairwise_distances) of the points "
                "before and after the map, p_after = R p (for points as rows: points @ R.T)"
            )
        raise Failed(f"{what} returned {got}, expected {expected}: {why} - {hint}")
    return "distances_unchanged tells rigid motions from deformations"


# --------------------------------------------------------------------------------------------
# 01-3 distance between two corners after a rotation


@exercise("01-3", "d_06", points=1, title="distance between two corners of the turned die")
def check_d_06(answer):
    expected = float(np.sqrt(2.0))
    others = {1.0: "an edge", float(np.sqrt(3.0)): "the body diagonal"}

    def hint(index, got, exp):
        g = float(got)
        for value, name in others.items():
            if np.isclose(g, value, atol=1e-3):
                return (
                    f"{value:.4f} is the length of {name}; corners 0 = VERTICES[0] and "
                    "6 = VERTICES[6] lie on one face, across its diagonal"
                )
        if np.isclose(g, 2.0, atol=1e-3):
            return "that is the squared distance; take the square root (np.linalg.norm)"
        return "turn both corners with R (R @ p), then take np.linalg.norm of the difference"

    expect_close(answer, expected, "d_06", atol=1e-4, hint_fn=hint)
    return "d_06 = sqrt(2) = 1.4142, the same as before the rotation"


# --------------------------------------------------------------------------------------------
# 01-4 hidden faces of the lecture's die


@exercise("01-4", "hidden_faces", points=1, title="the faces hidden in the lecture's first view")
def check_hidden_faces(answer):
    what = "hidden_faces"
    if answer is None:
        raise Failed(f"{what} is None - assign the three face numbers, e.g. {{1, 2, 3}}")
    if isinstance(answer, (str, bytes)) or not hasattr(answer, "__iter__"):
        raise Failed(
            f"{what} should be a set (or list) of three face numbers, got "
            f"{type(answer).__name__} {answer!r}"
        )
    try:
        faces = sorted(int(x) for x in answer)
        exact = all(float(x) == int(x) for x in answer)
    except (TypeError, ValueError):
        raise Failed(f"{what} should contain whole numbers 1 to 6, got {answer!r}") from None
    if not exact or any(f < 1 or f > 6 for f in faces):
        raise Failed(f"{what} should contain face numbers from 1 to 6, got {answer!r}")
    if len(faces) != 3 or len(set(faces)) != 3:
        raise Failed(
            f"{what} should hold three different faces (a cube seen from one side hides three), "
            f"got {answer!r}"
        )
    if faces == [2, 4, 6]:
        return "hidden: 6 under 1, 2 opposite 5, 4 opposite 3 (opposite faces sum to 7)"
    if set(faces) & {1, 3, 5}:
        seen = sorted(set(faces) & {1, 3, 5})
        raise Failed(
            f"{what} = {answer!r} contains {seen}, which the lecture's die shows; the hidden face "
            "opposite a face n is 7 - n"
        )
    raise Failed(f"{what} = {answer!r} is not right - the face opposite n is 7 - n")
