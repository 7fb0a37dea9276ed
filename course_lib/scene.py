r"""The 3-D stage every picture shares: camera, view box, drawing order and occlusion.

Lecture topic: the dice (T3). Every 3-D picture of the course uses the same camera
(:data:`course_lib.dice.DEFAULT_VIEW`, MATLAB's default view), orthographic projection, the same
fixed limits (:data:`LIMIT`) and an equal aspect ratio, so that pictures in different cells can
be compared. :func:`dice_axes` sets such an axes up; :func:`new_figure` makes the figure.
{A} is drawn thin and grey (:data:`FIXED_COLOUR`), {B} with X red, Y green, Z blue
(:data:`AXIS_COLOURS`).

matplotlib has no depth buffer. To keep the die opaque, every line is cut into short pieces
(:func:`_arrow_pieces`) and each piece is drawn either above the die (it is in front of it) or
below it as a faint dash (it is inside the die or behind it,
:func:`course_lib.dice.hidden_by_dice`); :class:`_Strokes` holds the two collections. Face numbers
(:class:`_FaceLabel`) are drawn only while their face turns towards the camera. The updaters of
:mod:`course_lib.artists` are built on these pieces.

Example
-------
>>> from course_lib.scene import dice_axes
>>> ax = dice_axes()
>>> ax.name, ax.get_xlim() == (-LIMIT, LIMIT)
('3d', True)
"""

import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg, RendererAgg
from matplotlib.cbook import _setattr_cm
from matplotlib.figure import Figure
from mpl_toolkits.mplot3d import art3d

from . import _fast3d
from . import dice as _dice
from ._validate import check_rotation_matrix
from .camera import clearest_view

__all__ = [
    "AXIS_COLOURS",
    "FIXED_COLOUR",
    "FIXED_LENGTH",
    "BODY_LENGTH",
    "LIMIT",
    "THREE_VIEWS",
    "clearest_view",
    "new_figure",
    "dice_axes",
    "light_axes",
]

#: Colours of the X, Y, Z arrows of a body frame.
AXIS_COLOURS = ("#d62728", "#2ca02c", "#1f3fbf")
#: Colour of the fixed frame {A}.
FIXED_COLOUR = "#6e6e6e"
#: Length of the arrows of {A} and of {B}.
FIXED_LENGTH = 1.1
BODY_LENGTH = 0.95
#: Axis limits of every 3-D picture: ``[-LIMIT, LIMIT]`` on X_A, Y_A and Z_A.
LIMIT = 1.15
#: Three cameras that together show all six faces: the default one, the one opposite to it
#: (from behind and below), and one from behind and above.
THREE_VIEWS = (
    _dice.DEFAULT_VIEW,
    _dice.View(elev=_dice.DEFAULT_VIEW.elev, azim=_dice.DEFAULT_VIEW.azim + 180.0),
    _dice.View(elev=-_dice.DEFAULT_VIEW.elev, azim=_dice.DEFAULT_VIEW.azim + 180.0),
)

# Drawing order with computed_zorder off: die, hidden pieces (faint), visible pieces, labels.
_Z_DICE = 1.0
_Z_HIDDEN = 1.5
_Z_VISIBLE = 2.0
_Z_LABEL = 3.0
_HIDDEN_ALPHA = 0.45  # opacity of what the die hides
_PIECES = 12  # pieces per arrow shaft for the occlusion test


def new_figure(figsize=(4.8, 4.8), dpi=100, pyplot=True):
    """A new figure: managed by pyplot (shown by the notebook) or a bare one (not shown).

    The explorers and animations draw into bare figures, so that the inline backend does not
    show them a second time at the end of the cell.
    """
    if pyplot:
        return plt.figure(figsize=figsize, dpi=dpi)
    fig = Figure(figsize=figsize, dpi=dpi)
    _QuietAggCanvas(fig)
    return fig


class _QuietAggCanvas(FigureCanvasAgg):
    """An Agg canvas whose ``draw_idle`` does nothing: Agg's own draws at once, which for figures
    drawn on purpose (an explorer's PNG, an animation's frames) is a second, wasted draw."""

    def draw_idle(self, *args, **kwargs):
        pass


def dice_axes(
    ax=None, fig=None, rect=111, view=_dice.DEFAULT_VIEW, limit=LIMIT, labels=True, zoom=1.0
):
    """Set up (or create) a 3-D axes with the course's camera, limits and aspect.

    Orthographic projection, :data:`LIMIT` on every axis, ``set_box_aspect((1, 1, 1))``, the
    camera ``view`` (:data:`course_lib.dice.DEFAULT_VIEW` by default) and axis labels
    :math:`X_A, Y_A, Z_A`. Drawing order is fixed by z-order (``computed_zorder=False``).

    Parameters
    ----------
    ax : Axes3D, optional
        An existing 3-D axes to configure; otherwise one is added to ``fig`` (a new pyplot figure
        when ``fig`` is None) at subplot position ``rect``.
    """
    if ax is None:
        if fig is None:
            fig = new_figure()
            fig.subplots_adjust(left=0.0, right=1.0, bottom=0.0, top=0.94)
        if isinstance(rect, tuple) and len(rect) == 4:
            ax = fig.add_axes(rect, projection="3d")
        elif isinstance(rect, tuple):
            ax = fig.add_subplot(*rect, projection="3d")
        else:
            ax = fig.add_subplot(rect, projection="3d")
    elif getattr(ax, "name", "") != "3d":
        raise ValueError(f"ax must be a 3-D axes (projection='3d'), got {type(ax).__name__}")
    elev, azim = _dice._check_view(view)
    ax.set_proj_type("ortho")
    ax.view_init(elev=elev, azim=azim)
    ax.set_xlim(-limit, limit)
    ax.set_ylim(-limit, limit)
    ax.set_zlim(-limit, limit)
    ax.set_box_aspect((1, 1, 1), zoom=zoom)
    ax.computed_zorder = False
    # matplotlib's own 3-D axis (panes, ticks, grid, labels) is replaced by one collection for
    # the three far panes and three labels: the same picture at a third of the redraw cost.
    ax.set_axis_off()
    ax.course_box = _Box(ax, limit, labels)
    return ax


class _Box(art3d.Poly3DCollection):
    """The three far panes of the view box and the labels X_A, Y_A, Z_A.

    The far panes and the label positions are chosen from the axes' current camera at every
    draw, so they stay right when the user turns the picture with the mouse.
    """

    def __init__(self, ax, limit, labels):
        super().__init__(
            [],
            facecolors=(0.955, 0.955, 0.955, 1.0),
            edgecolors="#b0b0b0",
            linewidths=0.8,
            zorder=0.1,
        )
        self.limit = float(limit)
        ax.add_collection3d(self, autolim=False)
        self.labels = []
        if labels:
            for name in ("$X_A$", "$Y_A$", "$Z_A$"):
                t = _PixelText3D(
                    0,
                    0,
                    0,
                    name,
                    zdir=None,
                    ha="center",
                    va="center",
                    fontsize=11,
                    color="#333333",
                    zorder=0.2,
                )
                ax.add_artist(t)
                self.labels.append(t)
        self._placed_for = None
        self._place()

    def _place(self):
        view = (float(self.axes.elev), float(self.axes.azim))
        if view == self._placed_for:
            return
        self._placed_for = view
        L = self.limit
        d = _dice.camera_direction(view)
        sx, sy, sz = (1.0 if c >= 0 else -1.0 for c in d)  # the camera's side of each axis
        fx, fy, fz = -sx * L, -sy * L, -sz * L  # far pane coordinates
        panes = [
            [(fx, -L, -L), (fx, L, -L), (fx, L, L), (fx, -L, L)],
            [(-L, fy, -L), (L, fy, -L), (L, fy, L), (-L, fy, L)],
            [(-L, -L, fz), (L, -L, fz), (L, L, fz), (-L, L, fz)],
        ]
        self.set_verts(panes)
        if self.labels:
            # labels along the near edges of the floor, and along the left vertical edge
            right = np.cross([0.0, 0.0, 1.0], d)
            k = 1.22 * L
            self.labels[0].set_position_3d((0.0, sy * k, fz))
            self.labels[1].set_position_3d((sx * k, 0.0, fz))
            corners = [(cx, cy) for cx in (-L, L) for cy in (-L, L)]
            cx, cy = min(corners, key=lambda c: right[0] * c[0] + right[1] * c[1])
            self.labels[2].set_position_3d((1.12 * cx, 1.12 * cy, 0.0))

    def do_3d_projection(self):
        self._place()
        return super().do_3d_projection()


def _view_of(ax):
    return _dice.View(elev=float(ax.elev), azim=float(ax.azim))


def _hidden(points, dice_R, ax):
    """Which points the die (orientation ``dice_R``, validated) hides from the axes' camera."""
    return _dice._hidden(np.asarray(points, float), dice_R, _dice.camera_direction(_view_of(ax)))


def _dice_orientation(dice_R, dice):
    """The die's orientation for an occlusion test: given (validated here), the die's, or None."""
    if dice_R is not None:
        return check_rotation_matrix(dice_R, "dice_R")
    return None if dice is None else dice.R


def light_axes(ax, xlim, ylim, xticks=(), yticks=(), xlabel=None, title=None, fontsize=8):
    """Give a 2-D axes a frame, grid and tick numbers made of a few static artists.

    matplotlib's tick machinery (locators, formatters, one Text per tick) costs more than the
    curves themselves at every redraw of an explorer; this draws the same information with one
    line collection and one text per number. The axes itself is switched off.

    Returns the axes.
    """
    from matplotlib.collections import LineCollection

    (x0, x1), (y0, y1) = xlim, ylim
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_axis_off()
    grid = [[(x, y0), (x, y1)] for x in xticks] + [[(x0, y), (x1, y)] for y in yticks]
    ax.add_collection(LineCollection(grid, colors="#e4e4e4", linewidths=0.6, zorder=0.5))
    box = [[(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)]]
    ax.add_collection(LineCollection(box, colors="#444444", linewidths=0.8, zorder=0.6))
    dx, dy = 0.012 * (x1 - x0), 0.02 * (y1 - y0)
    for x in xticks:
        ax.text(x, y0 - dy, f"{x:g}", ha="center", va="top", fontsize=fontsize)
    for y in yticks:
        ax.text(
            x0 - dx, y, f"{y:g}".replace("-", "\u2212"), ha="right", va="center", fontsize=fontsize
        )
    if xlabel:
        ax.text(0.5 * (x0 + x1), y0 - 4 * dy, xlabel, ha="center", va="top", fontsize=fontsize + 1)
    if title:
        ax.text(0.5 * (x0 + x1), y1 + dy, title, ha="center", va="bottom", fontsize=fontsize + 2)
    return ax


# --------------------------------------------------------------------------------------------
# occlusion


class _PixelText3D(art3d.Text3D):
    """A 3-D label drawn from a cached image of its text, at a whole-pixel position.

    matplotlib lays a text out and renders its glyphs on every draw (about 1 ms for a label like
    :math:`X_B`), which made the labels the largest part of an explorer's update. This label
    renders each look (string, font, colour, alignment, dpi) once into a small transparent image
    and then only projects its anchor and pastes that image, rounded to whole pixels. Every draw
    (screen, blitted update, ``savefig``) goes through the same path, so the pictures agree; the
    label sits at most half a pixel from where ``Text3D`` would put it. Only ``zdir=None`` labels
    (never rotated) on a raster (Agg) canvas are cached; others, and vector output (PDF, SVG),
    are drawn by ``Text3D``.
    """

    def draw(self, renderer):
        if not self.get_visible() or self.get_text() == "":
            self.stale = False
            return
        if (
            any(self._dir_vec.tolist())
            or self._bbox_patch is not None
            or not isinstance(renderer, RendererAgg)  # PDF, SVG: keep the text as text
        ):
            super().draw(renderer)
            return
        x, y = _fast3d.anchor_pixels(self)
        if not (math.isfinite(x) and math.isfinite(y)):
            self.stale = False
            return
        image, dx, dy = self._look(renderer)
        if image is not None:
            gc = renderer.new_gc()
            self._set_gc_clip(gc)
            renderer.draw_image(gc, int(round(x)) + dx, int(round(y)) + dy, image)
            gc.restore()
        self.stale = False

    def _look(self, renderer):
        """(RGBA image, offset of its lower left corner from the anchor) of the current look."""
        dpi = float(renderer.dpi)
        key = _fast3d.label_key(self, dpi)
        cache = _PixelText3D._cache
        hit = cache.get(key)
        if hit is None:
            hit = _render_label(self, dpi)
            if len(cache) > 512:
                cache.clear()
            cache[key] = hit
        return hit


_PixelText3D._cache = {}


def _render_label(text, dpi):
    """Render ``text`` (a Text3D) alone at an integer anchor into a small RGBA image."""
    from matplotlib import text as mtext
    from matplotlib.transforms import IdentityTransform

    probe = RendererAgg(8, 8, dpi)
    with _setattr_cm(text, _x=0.0, _y=0.0, _rotation=0.0, _transform=IdentityTransform()):
        ext = mtext.Text.get_window_extent(text, probe, dpi=dpi)
    pad = 3
    cx, cy = pad - math.floor(ext.x0), pad - math.floor(ext.y0)
    w = int(math.ceil(ext.x1)) + cx + pad
    h = int(math.ceil(ext.y1)) + cy + pad
    off = RendererAgg(w, h, dpi)
    with _setattr_cm(
        text,
        _x=float(cx),
        _y=float(cy),
        _rotation=0.0,
        _transform=IdentityTransform(),
        _clipon=False,
    ):
        mtext.Text.draw(text, off)
    px = np.asarray(off.buffer_rgba())
    rows = np.flatnonzero(px[:, :, 3].any(axis=1))
    cols = np.flatnonzero(px[:, :, 3].any(axis=0))
    if rows.size == 0:
        return None, 0, 0
    r0, r1, c0, c1 = rows[0], rows[-1] + 1, cols[0], cols[-1] + 1
    image = np.ascontiguousarray(px[r0:r1, c0:c1][::-1])
    return image, int(c0 - cx), int((h - r1) - cy)


class _FaceLabel(_PixelText3D):
    """A face number that is drawn only while its face turns towards the camera.

    The test runs at draw time with the axes' current camera, so the numbers stay right when the
    user turns the picture with the mouse.
    """

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.normal = np.zeros(3)
        self.full_size = self.get_fontsize()

    def draw(self, renderer):
        d = _dice.camera_direction((self.axes.elev, self.axes.azim))
        facing = float(self.normal @ d)
        if facing > _dice.VISIBILITY_TOL:  # exactly the faces of visible_faces()
            # a face seen nearly edge-on gets a smaller numeral
            scale = min(1.0, 0.3 + 1.2 * facing)
            size = round(self.full_size * scale / 2.0) * 2.0  # a few sizes only: layout cached
            if size != self.get_fontsize():
                self.set_fontsize(size)
            super().draw(renderer)
        self.stale = False


class _Strokes:
    """Line pieces split into two collections: in view, and hidden by the die.

    Hidden pieces (inside the die or behind it) are drawn over the die as faint dashes, the
    drafting convention for hidden lines, so that an arrow behind the die can still be followed.
    Holds per-piece colours and widths; :meth:`set` replaces all pieces in place.
    """

    def __init__(self, ax):
        self.ax = ax
        self.visible = _fast3d.Lines3D([], zorder=_Z_VISIBLE)
        self.hidden = _fast3d.Lines3D([], zorder=_Z_HIDDEN, linestyle=(0, (2.0, 1.6)))
        self.visible.set_capstyle("butt")  # pieces meet end to end: no darker beads at joints
        ax.add_collection3d(self.visible, autolim=False)
        ax.add_collection3d(self.hidden, autolim=False)

    def set(self, pieces, colours, widths, dice_R):
        """pieces (n, 2, 3), colours (n, 4), widths (n,); dice_R: orientation of the die or None."""
        if dice_R is None:
            hidden = np.zeros(len(pieces), dtype=bool)
        else:
            hidden = _hidden(0.5 * (pieces[:, 0] + pieces[:, 1]), dice_R, self.ax)
        self.pieces = pieces
        self.hidden_mask = hidden
        key = (pieces.tobytes(), hidden.tobytes(), colours.tobytes(), widths.tobytes())
        if key == getattr(self, "_key", None):
            return hidden  # as drawn last time (say, {A} while the die hides the same pieces)
        self._key = key
        for artist, mask, fade in ((self.visible, ~hidden, 1.0), (self.hidden, hidden, None)):
            w = widths[mask]
            points, bounds, first = _runs(pieces[mask], colours[mask], w)
            c = colours[mask][first]  # a copy (fancy indexing)
            if fade is None:
                c[:, 3] *= _HIDDEN_ALPHA
            artist.set_polylines(points, bounds)
            lw = w[first] * (0.7 if fade is None else 1.0)
            style = (c.tobytes(), lw.tobytes())
            if style != getattr(artist, "_course_style", None):  # often the same runs' colours
                artist._course_style = style
                artist.set_color(c)
                artist.set_linewidth(lw)
        return hidden

    @property
    def artists(self):
        return [self.visible, self.hidden]


def _runs(pieces, colours, widths):
    """Pieces that continue one another (same colour and width) joined into polylines: the
    collection's cost grows with its number of paths, not points. Returns (the polylines'
    points one after the other, (start, stop) of each polyline in them, index of each
    polyline's first piece)."""
    n = len(pieces)
    if n == 0:
        return np.zeros((0, 3)), [], np.zeros(0, dtype=int)
    starts, stops = pieces[:, 0], pieces[:, 1]
    joins = (starts[1:] == stops[:-1]).all(axis=1)
    joins &= (colours[1:] == colours[:-1]).all(axis=1)
    joins &= widths[1:] == widths[:-1]
    first = np.flatnonzero(np.concatenate(([True], ~joins)))
    ends = np.append(first[1:], n)
    k = np.arange(len(first))
    # polyline k: the start points of its pieces, then (at ends + k) its last piece's end point
    last = ends + k
    points = np.empty((n + len(first), 3))
    keep = np.ones(len(points), dtype=bool)
    keep[last] = False
    points[keep] = starts
    points[last] = stops[ends - 1]
    return points, list(zip((first + k).tolist(), (last + 1).tolist(), strict=True)), first


def _frame_arrows(frame, R, view):
    """(pieces, colours, widths, label anchors) of a FrameArtist's arrows at ``R``, kept while
    the frame, camera and style stay the same: a fixed frame ({A}) computes them once."""
    key = (R.tobytes(), view, frame.length, frame.linewidth, frame.colours.tobytes())
    hit = getattr(frame, "_arrows", None)
    if hit is None or hit[0] != key:
        pieces, owner = _arrow_pieces(np.zeros(3), R.T, [frame.length] * 3, view)
        widths, tips = np.full(len(pieces), frame.linewidth), R.T * (frame.length + 0.13)
        hit = (key, (pieces, frame.colours[owner], widths, tips))
        frame._arrows = hit
    return hit[1]


def _arrow_pieces(origin, directions, lengths, view, head=0.12, pieces=_PIECES):
    """Shaft pieces and two head barbs for each arrow; returns (pieces, arrow index).

    Arrow a runs from ``origin`` along the unit vector ``directions[a]`` for ``lengths[a]``;
    the barbs lie in the plane of the screen (perpendicular to the camera direction).
    """
    u = np.asarray(directions, float).reshape(-1, 3)
    L = np.asarray(lengths, float).reshape(-1)
    n = len(u)
    d = _dice.camera_direction(view)
    s, owner = _piece_layout(n, pieces)
    # shafts: (n, pieces + 1, 3) points, stopping short of the tip so the head stays sharp
    pts = origin + (s[None, :, None] * (L - 0.5 * head)[:, None, None]) * u[:, None, :]
    out = np.empty((n * (pieces + 2), 2, 3))
    shafts = out[: n * pieces].reshape(n, pieces, 2, 3)
    shafts[:, :, 0] = pts[:, :-1]
    shafts[:, :, 1] = pts[:, 1:]
    w = np.empty_like(u)  # np.cross(u, d), the same products
    w[:, 0] = u[:, 1] * d[2] - u[:, 2] * d[1]
    w[:, 1] = u[:, 2] * d[0] - u[:, 0] * d[2]
    w[:, 2] = u[:, 0] * d[1] - u[:, 1] * d[0]
    nw = np.linalg.norm(w, axis=1)
    facing = nw < 1e-6  # pointing at the camera: any perpendicular will do
    if facing.any():
        alt = np.where(np.abs(u[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
        w = np.where(facing[:, None], np.cross(u, alt), w)
        nw = np.linalg.norm(w, axis=1)
    w = w / nw[:, None]
    tip = origin + L[:, None] * u
    base = tip - head * u
    barbs = out[n * pieces :].reshape(n, 2, 2, 3)
    barbs[:, :, 0] = tip[:, None]
    barbs[:, 0, 1] = base + 0.45 * head * w
    barbs[:, 1, 1] = base - 0.45 * head * w
    return out, owner


def _piece_layout(n, pieces, cache={}):  # noqa: B006 (a cache)
    """The fractions along a shaft and the arrow index of each piece (read-only, cached)."""
    if (n, pieces) not in cache:
        owner = np.concatenate([np.repeat(np.arange(n), pieces), np.repeat(np.arange(n), 2)])
        cache[(n, pieces)] = (np.linspace(0.0, 1.0, pieces + 1), owner)
        owner.setflags(write=False)
    return cache[(n, pieces)]
