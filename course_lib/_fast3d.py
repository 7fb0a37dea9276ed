"""Shortcuts for the moving artists of the 3-D pictures (drawing layer, private).

An explorer redraws its moving artists on every slider move. matplotlib's 3-D artists project
their points with numpy calls on small arrays (scale checks, masked arrays, padding with ones)
on every draw, which for a label or a few line pieces cost more than the drawing itself. The
shortcuts here give the same numbers with fewer calls:

* :func:`anchor_pixels` projects a label's anchor in Python floats, with the projection matrix
  and the data transform cached per draw;
* :class:`Lines3D` keeps its points padded for one matrix product per draw;
* :class:`Line3D` (the markers of points) skips the masked arrays;
* :func:`label_key` converts a label's colour once, :func:`checked_rotation` validates a
  matrix once per move.

Anything unusual (non-linear axes, masked points, clipping to the view limits, perspective)
takes matplotlib's own code, and so does everything when :data:`ENABLED` is False: the tests
draw the explorers both ways and compare the pictures pixel for pixel.
"""

import numpy as np
from matplotlib.artist import allow_rasterization
from matplotlib.colors import to_rgba
from matplotlib.lines import Line2D
from matplotlib.path import Path
from matplotlib.transforms import Affine2DBase
from mpl_toolkits.mplot3d import art3d
from mpl_toolkits.mplot3d import proj3d as _proj3d

from ._validate import check_rotation_matrix

#: False sends every projection here through matplotlib's own code (for the tests that compare
#: the pictures drawn both ways).
ENABLED = True


def anchor_pixels(text):
    """The anchor's position on the canvas (pixels): projected by the axes' matrix ``M``,
    then through the data transform. With linear axes and the axes' data transform (always,
    in this course) this is a few multiplications in Python with the matrices cached per
    draw, instead of numpy calls on one-element arrays; otherwise matplotlib's own path."""
    ax = text.axes
    transform = text.get_transform()
    rows = _projection_rows(ax) if transform is ax.transData else None
    frozen = transform.frozen() if rows is not None else None
    if isinstance(frozen, Affine2DBase):
        m0, m1, _, m3 = rows
        a0, a1, _ = _affine_rows(frozen)
        x, y, z = float(text._x), float(text._y), float(text._z)
        w = m3[0] * x + m3[1] * y + m3[2] * z + m3[3]
        px = (m0[0] * x + m0[1] * y + m0[2] * z + m0[3]) / w
        py = (m1[0] * x + m1[1] * y + m1[2] * z + m1[3]) / w
        return a0[0] * px + a0[1] * py + a0[2], a1[0] * px + a1[1] * py + a1[2]
    proj = _proj3d._scale_proj_transform(
        np.array([text._x], float),
        np.array([text._y], float),
        np.array([text._z], float),
        ax,
    )
    x, y = transform.transform((float(proj[0][0]), float(proj[1][0])))
    return float(x), float(y)


def label_key(text, dpi):
    """Everything a label's cached image depends on (string, colour, font, alignment, ...).
    The colour is converted to RGBA once per colour object and alpha, not on every draw."""
    color, alpha = text.get_color(), text.get_alpha()
    memo = getattr(text, "_course_rgba", None)
    if memo is None or memo[0] is not color or memo[1] != alpha:
        memo = (color, alpha, tuple(to_rgba(color, alpha)))
        text._course_rgba = memo
    return (
        text.get_text(),
        memo[2],
        hash(text.get_fontproperties()),
        text.get_horizontalalignment(),
        text.get_verticalalignment(),
        text._multialignment,
        text.get_linespacing(),
        text.get_antialiased(),
        text.get_usetex(),
        text.get_parse_math(),
        dpi,
    )


def checked_rotation(R):
    """``check_rotation_matrix(R)``, skipped for a repeat of the last matrix it accepted: one
    slider move checks the same matrix in the scene, the die and {B} (about 40 us each)."""
    if type(R) is np.ndarray and R.dtype == np.float64 and R.shape == (3, 3):
        if R.tobytes() == _CHECKED.get("last"):
            return R  # what check_rotation_matrix returns for a valid float64 (3, 3) array
        R = check_rotation_matrix(R)
        _CHECKED["last"] = R.tobytes()
        return R
    return check_rotation_matrix(R)


_CHECKED = {}


def _projection_rows(ax):
    """The 3-D axes' projection matrix ``ax.M`` as nested Python floats, or None when an axis
    scale is not linear (then matplotlib's projection applies the scale first). Cached for the
    matrix object: matplotlib makes a new one whenever the camera, limits or size change."""
    if not ENABLED:
        return None
    M = getattr(ax, "M", None)
    cache = getattr(ax, "_course_rows", None)
    if cache is not None and cache[0] is M:
        return cache[1]
    linear = all(s == "linear" for s in (ax.get_xscale(), ax.get_yscale(), ax.get_zscale()))
    rows = M.tolist() if (M is not None and linear) else None
    ax._course_rows = (M, rows)
    return rows


_AFFINE_ROWS = {}


def _affine_rows(affine):
    """An affine transform's 3x3 matrix as nested Python floats (cached for the last one: during
    an explorer's update every label shares one frozen data transform)."""
    hit = _AFFINE_ROWS.get("last")
    if hit is not None and hit[0] is affine:
        return hit[1]
    rows = affine.get_matrix().tolist()
    _AFFINE_ROWS["last"] = (affine, rows)
    return rows


class Lines3D(art3d.Line3DCollection):
    """A ``Line3DCollection`` that projects all its points with one matrix product.

    matplotlib's ``do_3d_projection`` concatenates the polylines, checks the axis scales and
    masks, pads the points with ones and splits the result again on every draw; here the padded
    points and the split positions are kept from :meth:`set_segments` (the pieces change only
    when the artist is updated), so a draw is one ``M @ points`` and the 2-D paths. The numbers
    are those of matplotlib's own projection (the same product); masked points, clipping to the
    view limits and non-linear axes take matplotlib's path.
    """

    def set_segments(self, segments):
        super().set_segments(segments)
        self._fast = None
        if segments is None or any(np.ma.isMA(seg) for seg in segments):
            return
        lines = [np.asarray(seg, float).reshape(-1, 3) for seg in segments]
        if lines:
            ends = np.cumsum([len(line) for line in lines]).tolist()
            self._keep(np.concatenate(lines), list(zip([0, *ends[:-1]], ends, strict=True)))

    def set_polylines(self, points, bounds):
        """Set the polylines as their points one after the other, (m, 3), and the (start, stop)
        of each in them: what :meth:`set_segments` would keep, without splitting and joining."""
        art3d.Line3DCollection.set_segments(self, [points[a:b] for a, b in bounds])
        self._fast = None
        if bounds:
            self._keep(points, bounds)

    def _keep(self, points, bounds):
        """Keep the points padded with ones, (4, m), and the polylines' (start, stop) in them."""
        padded = np.ones((4, len(points)))
        padded[:3] = points.T
        self._fast = (padded, bounds)

    def do_3d_projection(self):
        fast = getattr(self, "_fast", None)
        rows = _projection_rows(self.axes) if fast is not None else None
        if rows is None or self._axlim_clip:
            return super().do_3d_projection()
        padded, bounds = fast
        product = np.dot(self.axes.M, padded)
        xyz = (product[:3] / product[3]).T
        xy = xyz[:, :2]
        self._paths = [Path(xy[a:b]) for a, b in bounds]
        self.stale = True
        return min(float(xyz[:, 2].min()), 1e9)


class Line3D(art3d.Line3D):
    """A ``Line3D`` (the markers of points Q, Q') projected with the same matrix product as
    matplotlib's, without the masked arrays that its orthographic projection builds and the
    line then unpacks again. Masked points, clipping and perspective take matplotlib's path."""

    @allow_rasterization
    def draw(self, renderer):
        ax = self.axes
        xs, ys, zs = self._verts3d
        if (
            _projection_rows(ax) is None
            or self._axlim_clip
            or not np.isinf(ax._focal_length)
            or any(np.ma.isMA(v) for v in (xs, ys, zs))
        ):
            return super().draw(renderer)
        vec = np.array([xs, ys, zs, np.ones_like(xs)], dtype=float)
        product = np.dot(ax.M, vec)
        self.set_data(product[0] / product[3], product[1] / product[3])
        Line2D.draw(self, renderer)
        self.stale = False
