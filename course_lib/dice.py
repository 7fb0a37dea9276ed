r"""The numbered dice of the lecture: geometry only (numpy, no plotting).

Lecture topic: *why orientation is needed* (T3). Fixing one point of a die does not fix the die:
turning it about a line through that point shows other faces. The course draws the die with
:mod:`course_lib.plotting`; this module holds what those pictures (and the tests) need to know
about it: the corners, the faces, their outward normals, numbers and colours, and which faces a
camera sees.

The die is the cube :math:`[-\tfrac12, \tfrac12]^3` in its own frame {B}, centred on the origin
shared with {A}. A rotation :math:`{}^A_B[R]` moves a body point :math:`{}^B\mathbf p` to
:math:`{}^A\mathbf p = R\,{}^B\mathbf p`, and a face normal :math:`{}^B\hat n` to
:math:`R\,{}^B\hat n`.

Face layout (opposite faces sum to 7)::

    +Z: 1   -Z: 6
    +Y: 2   -Y: 5
    +X: 3   -X: 4

Default camera: MATLAB's default 3-D view (``view(-37.5, 30)``), in which the lecture's pictures
were made. In matplotlib's convention (azimuth measured from +X) this is ``elev=30``,
``azim=-127.5``. With this layout and camera the die shows the faces 1, 4 and 5 at the start, and
1, 2 and 4 after :math:`R(X, 60^\circ)`, as the lecture narrates.

Example
-------
>>> from course_lib import rot_x
>>> from course_lib.dice import visible_faces
>>> sorted(visible_faces(rot_x(0.0)))
[1, 4, 5]
>>> import math
>>> sorted(visible_faces(rot_x(math.radians(60))))
[1, 2, 4]
"""

import math
from typing import NamedTuple

import numpy as np

from ._validate import check_rotation_matrix

__all__ = [
    "HALF_SIDE",
    "VERTICES",
    "FACES",
    "FACE_NORMALS",
    "FACE_NUMBERS",
    "FACE_COLOURS",
    "FACE_CENTRES",
    "View",
    "DEFAULT_VIEW",
    "camera_direction",
    "face_polygons",
    "face_centres",
    "face_normals",
    "visible_faces",
    "VISIBILITY_TOL",
    "CLEARLY_VISIBLE_TOL",
    "hidden_by_dice",
    "face_number",
]

#: Half the side of the die (the cube is ``[-HALF_SIDE, HALF_SIDE]^3`` in {B}).
HALF_SIDE = 0.5

#: The 8 corners in {B}, shape (8, 3); corner ``i`` has the signs of the bits of ``i``
#: (bit 0 -> x, bit 1 -> y, bit 2 -> z; 0 means negative).
VERTICES = HALF_SIDE * np.array(
    [[(1 if i & 1 else -1), (1 if i & 2 else -1), (1 if i & 4 else -1)] for i in range(8)],
    dtype=float,
)
VERTICES.setflags(write=False)

#: Outward normals of the six faces in {B}, shape (6, 3), in the order of :data:`FACES`.
FACE_NORMALS = np.array(
    [[0, 0, 1], [0, 1, 0], [1, 0, 0], [-1, 0, 0], [0, -1, 0], [0, 0, -1]], dtype=float
)
FACE_NORMALS.setflags(write=False)

#: Number written on each face (order of :data:`FACE_NORMALS`): +Z 1, +Y 2, +X 3, -X 4, -Y 5,
#: -Z 6. Opposite faces sum to 7.
FACE_NUMBERS = np.array([1, 2, 3, 4, 5, 6])
FACE_NUMBERS.setflags(write=False)

#: One colour per face (order of :data:`FACE_NUMBERS`), light enough for a black numeral and
#: distinct from the red/green/blue of the frame arrows.
FACE_COLOURS = (
    "#f4d35e",  # 1  yellow
    "#8ecae6",  # 2  sky blue
    "#f4a261",  # 3  orange
    "#cdb4db",  # 4  lilac
    "#95d5b2",  # 5  mint
    "#f7a1c4",  # 6  pink
)


def _face_corner_indices():
    """Corner indices of each face, counter-clockwise seen from outside (right-hand rule)."""
    faces = []
    for n in FACE_NORMALS:
        on_face = [i for i in range(8) if np.dot(VERTICES[i], n) > 0]
        centre = VERTICES[on_face].mean(axis=0)
        # order the 4 corners by angle about the outward normal
        u = VERTICES[on_face[0]] - centre
        v = np.cross(n, u)
        ang = [
            math.atan2(np.dot(VERTICES[i] - centre, v), np.dot(VERTICES[i] - centre, u))
            for i in on_face
        ]
        faces.append([on_face[j] for j in np.argsort(ang)])
    return np.array(faces)


#: Corner indices of each face, shape (6, 4), counter-clockwise seen from outside.
FACES = _face_corner_indices()
FACES.setflags(write=False)

#: Centre of each face in {B}, shape (6, 3).
FACE_CENTRES = HALF_SIDE * FACE_NORMALS
FACE_CENTRES.setflags(write=False)


class View(NamedTuple):
    """A camera direction in matplotlib's convention, in degrees.

    ``elev`` is the elevation above the X-Y plane of {A}; ``azim`` is the azimuth about Z_A,
    measured from +X_A. (MATLAB measures its azimuth from -Y instead: MATLAB ``az`` equals
    matplotlib ``azim + 90``.)
    """

    elev: float
    azim: float


#: The camera used by every picture of the course: MATLAB's default ``view(-37.5, 30)``.
DEFAULT_VIEW = View(elev=30.0, azim=-127.5)


def camera_direction(view=DEFAULT_VIEW):
    r"""Unit vector in {A} pointing from the scene towards the camera.

    .. math:: \hat d = (\cos e\cos a,\ \cos e\sin a,\ \sin e)

    with elevation :math:`e` and azimuth :math:`a` (matplotlib's mplot3d convention).

    Parameters
    ----------
    view : View or (elev, azim) in degrees

    Returns
    -------
    d : ndarray, shape (3,)

    Example
    -------
    >>> camera_direction(View(elev=90.0, azim=0.0)).round(12)
    array([0., 0., 1.])
    """
    elev, azim = _check_view(view)
    e, a = math.radians(elev), math.radians(azim)
    return np.array([math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)])


def _check_view(view):
    try:
        elev, azim = (float(x) for x in view)
    except (TypeError, ValueError):
        raise ValueError(
            f"view must be a View or a pair (elev, azim) in degrees, got {view!r}"
        ) from None
    if not (math.isfinite(elev) and math.isfinite(azim)):
        raise ValueError(f"view must be finite, got elev={elev!r}, azim={azim!r}")
    return elev, azim


def face_polygons(R=None):
    r"""Corners of the six faces in {A}, shape (6, 4, 3): :math:`R\,{}^B\mathbf p`.

    Parameters
    ----------
    R : array_like, shape (3, 3), optional
        :math:`{}^A_B[R]`; the identity when omitted.

    Example
    -------
    >>> face_polygons().shape
    (6, 4, 3)
    """
    corners = VERTICES if R is None else VERTICES @ check_rotation_matrix(R).T
    return corners[FACES]


def face_centres(R=None):
    r"""Centres of the six faces in {A}, shape (6, 3), in the order of :data:`FACE_NUMBERS`."""
    return FACE_CENTRES if R is None else FACE_CENTRES @ check_rotation_matrix(R).T


def face_normals(R=None):
    r"""Outward unit normals of the six faces in {A}, shape (6, 3): :math:`R\,{}^B\hat n`."""
    return FACE_NORMALS if R is None else FACE_NORMALS @ check_rotation_matrix(R).T


#: A face counts as visible when :math:`\hat n\cdot\hat d` exceeds this (edge-on faces are not).
VISIBILITY_TOL = 1e-9
#: For naming faces in picture titles: a face turned more than about 87 degrees away from the
#: camera shows only as a sliver and is not named.
CLEARLY_VISIBLE_TOL = 0.05


def visible_faces(R=None, view=DEFAULT_VIEW, tol=VISIBILITY_TOL):
    r"""Numbers of the faces the camera sees when the die has orientation :math:`{}^A_B[R]`.

    Lecture topic: the dice (T3): the same die shows different faces after a rotation.

    A face of a convex body is seen by a distant (orthographic) camera when its outward normal
    points towards the camera:

    .. math:: (R\,{}^B\hat n)\cdot\hat d > 0,

    where :math:`\hat d` is :func:`camera_direction` of ``view``. Faces seen edge-on do not count.

    Parameters
    ----------
    R : array_like, shape (3, 3), optional
        Orientation of the die, :math:`{}^A_B[R]`; the identity when omitted.
    view : View or (elev, azim), optional
        The camera, :data:`DEFAULT_VIEW` by default (the one every picture of the course uses).
    tol : float, optional
        A face counts when :math:`(R\,{}^B\hat n)\cdot\hat d` exceeds this. The default only
        drops faces seen exactly edge-on; picture titles use :data:`CLEARLY_VISIBLE_TOL` so that
        a face seen at a grazing angle (a sliver) is not named.

    Returns
    -------
    set of int
        The face numbers in view (1 to 3 of them).

    Example
    -------
    >>> from course_lib import rot_x
    >>> import math
    >>> sorted(visible_faces(rot_x(math.radians(60))))
    [1, 2, 4]
    """
    d = camera_direction(view)
    facing = face_normals(R) @ d
    return {int(n) for n, f in zip(FACE_NUMBERS, facing, strict=True) if f > tol}


def hidden_by_dice(points, R=None, view=DEFAULT_VIEW):
    r"""True for each point that is inside the die or hidden behind it from the camera.

    A point :math:`\mathbf p` (in {A}) is hidden when the ray :math:`\mathbf p + \tau\hat d`,
    :math:`\tau \ge 0`, towards the camera meets the cube. In the die's own frame the cube is
    the box :math:`|x_i| \le h`, so the test is the slab test on :math:`R^T\mathbf p` and
    :math:`R^T\hat d`. The pictures use it to draw the part of an arrow behind the die under
    the die's faces.

    Parameters
    ----------
    points : array_like, shape (..., 3)
    R : array_like, shape (3, 3), optional
        Orientation of the die; the identity when omitted.
    view : View or (elev, azim), optional

    Returns
    -------
    ndarray of bool, shape (...)

    Example
    -------
    >>> hidden_by_dice([[0, 0, 0], [0, 0, 2], [1.0, 1.4, -1.0]]).tolist()
    [True, False, True]
    """
    p = np.asarray(points, dtype=float)
    if p.shape[-1:] != (3,) or not np.isfinite(p).all():
        raise ValueError(f"points must be a finite array of shape (..., 3), got shape {p.shape}")
    R = np.eye(3) if R is None else check_rotation_matrix(R)
    return _hidden(p, R, camera_direction(view))


def _hidden(p, R, d):
    """:func:`hidden_by_dice` without input checks (p (..., 3), R validated, d unit)."""
    p = p @ R  # rows R^T p: the points in the die's frame
    d = d @ R
    h = HALF_SIDE
    if min(abs(c) for c in d.tolist()) >= 1e-15:  # the usual case: no slab parallel to the ray
        t0 = (-h - p) / d
        t1 = (h - p) / d
        lo = np.minimum(t0, t1)
        hi = np.maximum(t0, t1)
    else:
        with np.errstate(divide="ignore", invalid="ignore"):
            t0 = (-h - p) / d
            t1 = (h - p) / d
        lo = np.minimum(t0, t1)
        hi = np.maximum(t0, t1)
        # an axis the ray is parallel to: inside the slab for every tau, or never
        parallel = np.abs(d) < 1e-15
        inside_slab = np.abs(p) <= h
        lo = np.where(parallel, np.where(inside_slab, -np.inf, np.inf), lo)
        hi = np.where(parallel, np.where(inside_slab, np.inf, -np.inf), hi)
    enter = lo.max(axis=-1)
    leave = hi.min(axis=-1)
    return (enter <= leave) & (leave >= 0.0)


def face_number(normal):
    """Number on the face whose outward normal in {B} is closest to ``normal``.

    Example
    -------
    >>> face_number((0, 0, -1))
    6
    """
    n = np.asarray(normal, dtype=float)
    if n.shape != (3,) or not np.isfinite(n).all() or not np.any(n):
        raise ValueError(f"normal must be a finite non-zero 3-vector, got {normal!r}")
    return int(FACE_NUMBERS[int(np.argmax(FACE_NORMALS @ n))])
