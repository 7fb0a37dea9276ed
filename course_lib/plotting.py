r"""Pictures of the dice and of frames (matplotlib only; no widgets).

Lecture topics: the dice (T3), direction cosines and the matrix :math:`{}^A_B[R]` (T4, T6),
successive rotations and the "count the lines" figure (T13, T23), the videos of the numerical
examples (T24).

Two kinds of objects live here:

* **plot functions** that make a picture for a notebook cell: :func:`plot_dice`,
  :func:`plot_dice_views`, :func:`plot_frames`, :func:`plot_matrix`,
  :func:`plot_successive_frames`;
* **updaters** that own a few artists and move them in place when the orientation changes:
  :class:`DiceArtist` (the numbered cube), :class:`FrameArtist` (three labelled arrows),
  :class:`MatrixReadout` (the nine entries of :math:`{}^A_B[R]` to 4 decimals, one row or column
  highlighted) and :class:`DiceScene` (the cube with {A} and {B}). The explorers of
  :mod:`course_lib.widgets` and the animations of :mod:`course_lib.animation` are built from
  them; an update never creates a figure, an axes or an artist.

Every 3-D picture uses the same camera (:data:`course_lib.dice.DEFAULT_VIEW`, MATLAB's default
view), orthographic projection, the same fixed limits and an equal aspect ratio, so that
pictures in different cells can be compared. {A} is drawn thin and grey, {B} with X red,
Y green, Z blue.

matplotlib has no depth buffer. To keep the die opaque, every arrow is cut into short pieces and
each piece is drawn either above the die (it is in front of it) or below it (it is inside the die
or behind it, :func:`course_lib.dice.hidden_by_dice`).

Example
-------
>>> import math
>>> from course_lib import rot_x
>>> from course_lib.plotting import plot_dice
>>> ax = plot_dice(rot_x(math.radians(60)))
"""

import math
from collections.abc import Mapping

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import to_rgba
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle
from mpl_toolkits.mplot3d import art3d

from . import dice as _dice
from ._validate import check_frame, check_rotation_matrix
from .rotation import rot_axis

__all__ = [
    "AXIS_COLOURS",
    "FIXED_COLOUR",
    "LIMIT",
    "THREE_VIEWS",
    "DiceArtist",
    "FrameArtist",
    "AxisArtist",
    "PointArtist",
    "MatrixReadout",
    "DiceScene",
    "dice_axes",
    "new_figure",
    "plot_dice",
    "plot_dice_views",
    "plot_frames",
    "plot_matrix",
    "light_axes",
    "plot_successive_frames",
    "running_matrices",
    "parse_steps",
    "count_lines",
    "format_entry",
    "format_matrix",
]

#: Colours of the X, Y, Z arrows of a body frame.
AXIS_COLOURS = ("#d62728", "#2ca02c", "#1f3fbf")
#: Colour of the fixed frame {A}.
FIXED_COLOUR = "#6e6e6e"
#: Axis limits of every 3-D picture: ``[-LIMIT, LIMIT]`` on X_A, Y_A and Z_A.
LIMIT = 1.15
#: Length of the arrows of {A} and of {B}.
FIXED_LENGTH = 1.1
BODY_LENGTH = 0.95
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
_COL_RIGHT = (2.25, 3.55, 4.85)  # right edges of the matrix columns in MatrixReadout


# --------------------------------------------------------------------------------------------
# numbers as text


def format_entry(x):
    """Format one matrix entry to 4 decimals, writing ``-0.0000`` as ``0.0000``.

    Example
    -------
    >>> format_entry(-1e-17), format_entry(0.70710678)
    ('0.0000', '0.7071')
    """
    s = f"{float(x):.4f}"
    return "0.0000" if s == "-0.0000" else s


def format_matrix(R):
    """The nine entries of a 3x3 matrix as 4-decimal strings (list of 3 rows).

    Example
    -------
    >>> format_matrix(np.eye(3))[0]
    ['1.0000', '0.0000', '0.0000']
    """
    R = np.asarray(R, dtype=float)
    if R.shape != (3, 3):
        raise ValueError(f"R must have shape (3, 3), got shape {R.shape}")
    return [[format_entry(R[i, j]) for j in range(3)] for i in range(3)]


# --------------------------------------------------------------------------------------------
# successive rotations


def parse_steps(steps):
    r"""Validate a list of simple rotations ``[("X", angle), ...]`` (angles in radians).

    Returns a list of ``(axis_letter, angle)`` with capital letters and float angles.

    Example
    -------
    >>> parse_steps([("x", math.pi / 3), ("Y", 0.5)])
    [('X', 1.0471975511965976), ('Y', 0.5)]
    """
    try:
        items = list(steps)
    except TypeError:
        raise ValueError(f"steps must be a list of (axis, angle) pairs, got {steps!r}") from None
    if not items:
        raise ValueError("steps must contain at least one (axis, angle) pair, got none")
    out = []
    for n, item in enumerate(items):
        try:
            axis, angle = item
        except (TypeError, ValueError):
            raise ValueError(
                f"steps[{n}] must be an (axis, angle) pair such as ('X', 1.05), got {item!r}"
            ) from None
        letter = str(axis).strip().upper()
        if letter not in ("X", "Y", "Z"):
            raise ValueError(f"steps[{n}] has axis {axis!r}; it must be 'X', 'Y' or 'Z'")
        try:
            angle = float(angle)
        except (TypeError, ValueError):
            raise ValueError(f"steps[{n}] has angle {angle!r}; it must be a number") from None
        if not math.isfinite(angle):
            raise ValueError(f"steps[{n}] has angle {angle!r}; it must be finite (radians)")
        out.append((letter, angle))
    return out


def running_matrices(steps, frame="body"):
    r"""The matrices :math:`U, {}^A_{B_1}R, {}^A_{B_2}R, \dots, {}^A_BR` of successive rotations.

    Lecture topic: successive rotations (T13) and space-fixed rotations (T21). Body-fixed
    rotations (about the moving axes) post-multiply, space-fixed ones (about the axes of {A})
    pre-multiply:

    .. math:: {}^A_{B_k}R = {}^A_{B_{k-1}}R\,R_{a_k}(\theta_k) \quad\text{(body)},\qquad
       {}^A_{B_k}R = R_{a_k}(\theta_k)\,{}^A_{B_{k-1}}R \quad\text{(space)}.

    Parameters
    ----------
    steps : list of (axis, angle)
        For example ``[("X", math.radians(60)), ("Y", math.radians(45))]``.
    frame : {"body", "space"}

    Returns
    -------
    list of ndarray, shape (3, 3)
        ``len(steps) + 1`` matrices, the identity first.

    Example
    -------
    >>> Rs = running_matrices([("X", 0.3), ("Y", 0.2)])
    >>> np.allclose(Rs[-1], rot_axis("X", 0.3) @ rot_axis("Y", 0.2))
    True
    """
    steps = parse_steps(steps)
    check_frame(frame)
    out = [np.eye(3)]
    for axis, angle in steps:
        S = rot_axis(axis, angle)
        out.append(out[-1] @ S if frame == "body" else S @ out[-1])
    return out


def count_lines(matrices, tol=1e-6):
    """For each axis letter, the number of distinct lines among the frames' axes of that letter.

    Lecture topic: the "count the lines" figure (T23). The axes of all frames pass through the
    common origin, so two axes are the same line when they are parallel or anti-parallel
    (:math:`|\\hat u\\cdot\\hat v| > 1 - \\text{tol}`).

    Parameters
    ----------
    matrices : sequence of array_like, shape (3, 3)
        The frames, e.g. :func:`running_matrices` of three steps (A, B1, B2, B).

    Returns
    -------
    dict
        ``{"X": n_x, "Y": n_y, "Z": n_z}``.

    Example
    -------
    >>> Rs = running_matrices([("X", 1.0), ("Y", 0.7), ("Z", -1.3)], "body")
    >>> count_lines(Rs)
    {'X': 3, 'Y': 3, 'Z': 3}
    """
    Rs = [check_rotation_matrix(R, f"matrices[{n}]") for n, R in enumerate(matrices)]
    counts = {}
    for j, letter in enumerate("XYZ"):
        lines = []
        for R in Rs:
            u = R[:, j]
            if not any(abs(float(u @ v)) > 1.0 - tol for v in lines):
                lines.append(u)
        counts[letter] = len(lines)
    return counts


# --------------------------------------------------------------------------------------------
# axes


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
    """An Agg canvas whose ``draw_idle`` does nothing.

    Agg's inherited ``draw_idle`` draws at once; for figures drawn on purpose (an explorer's
    PNG, an animation's frames) that would be a second, wasted draw per change.
    """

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
                t = art3d.Text3D(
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


# --------------------------------------------------------------------------------------------
# updaters


class _FaceLabel(art3d.Text3D):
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


class DiceArtist:
    r"""The numbered die in an existing 3-D axes, moved in place by :meth:`update`.

    Lecture topic: the dice (T3). One opaque, coloured ``Poly3DCollection`` for the six faces and
    one numeral per face (drawn only while the face is in view).

    Parameters
    ----------
    ax : Axes3D
        Set up by :func:`dice_axes`.
    R : array_like, shape (3, 3), optional
        Initial orientation :math:`{}^A_B[R]`; the identity when omitted.
    numbers : bool
        Write the face numbers.
    fontsize : float

    Example
    -------
    >>> ax = dice_axes()
    >>> die = DiceArtist(ax)
    >>> die.update(rot_axis("X", math.radians(60)))
    >>> sorted(die.visible_faces())
    [1, 2, 4]
    """

    def __init__(self, ax, R=None, numbers=True, fontsize=22, alpha=1.0):
        self.ax = ax
        self.R = np.eye(3)
        colours = [to_rgba(c, alpha) for c in _dice.FACE_COLOURS]
        self.faces = art3d.Poly3DCollection(
            list(_dice.face_polygons()),
            facecolors=colours,
            edgecolors="#222222",
            linewidths=1.2,
            zorder=_Z_DICE,
        )
        ax.add_collection3d(self.faces, autolim=False)
        self.labels = []
        if numbers:
            for n in _dice.FACE_NUMBERS:
                t = _FaceLabel(
                    0,
                    0,
                    0,
                    str(int(n)),
                    zdir=None,
                    ha="center",
                    va="center",
                    fontsize=fontsize,
                    fontweight="bold",
                    color="#111111",
                    zorder=_Z_DICE + 0.01,
                )
                ax.add_artist(t)
                self.labels.append(t)
        self.update(np.eye(3) if R is None else R)

    def update(self, R):
        """Move the die to orientation ``R`` (no new artists)."""
        R = check_rotation_matrix(R)
        self.R = R
        self.polygons = (_dice.VERTICES @ R.T)[_dice.FACES]
        self.faces.set_verts(list(self.polygons))
        if self.labels:
            normals = _dice.FACE_NORMALS @ R.T
            centres = (1.02 * _dice.HALF_SIDE) * normals
            for t, c, n in zip(self.labels, centres, normals, strict=True):
                t.set_position_3d(c)
                t.normal = n

    def visible_faces(self):
        """The face numbers in view from the axes' current camera."""
        return _dice.visible_faces(self.R, _view_of(self.ax))

    @property
    def artists(self):
        return [self.faces, *self.labels]


class _Strokes:
    """Line pieces split into two collections: in view, and hidden by the die.

    Hidden pieces (inside the die or behind it) are drawn over the die as faint dashes, the
    drafting convention for hidden lines, so that an arrow behind the die can still be followed.
    Holds per-piece colours and widths; :meth:`set` replaces all pieces in place.
    """

    def __init__(self, ax):
        self.ax = ax
        self.visible = art3d.Line3DCollection([], zorder=_Z_VISIBLE)
        self.hidden = art3d.Line3DCollection([], zorder=_Z_HIDDEN, linestyle=(0, (2.0, 1.6)))
        self.visible.set_capstyle("butt")  # pieces meet end to end: no darker beads at joints
        ax.add_collection3d(self.visible, autolim=False)
        ax.add_collection3d(self.hidden, autolim=False)

    def set(self, pieces, colours, widths, dice_R):
        """pieces (n, 2, 3), colours (n, 4), widths (n,); dice_R: orientation of the die or None."""
        if dice_R is None:
            hidden = np.zeros(len(pieces), dtype=bool)
        else:
            hidden = _hidden(pieces.mean(axis=1), dice_R, self.ax)
        self.pieces = pieces
        self.hidden_mask = hidden
        self.visible.set_segments(pieces[~hidden])
        self.visible.set_color(colours[~hidden])
        self.visible.set_linewidth(widths[~hidden])
        faint = colours[hidden].copy()
        faint[:, 3] *= _HIDDEN_ALPHA
        self.hidden.set_segments(pieces[hidden])
        self.hidden.set_color(faint)
        self.hidden.set_linewidth(0.7 * widths[hidden])
        return hidden

    @property
    def artists(self):
        return [self.visible, self.hidden]


def _arrow_pieces(origin, directions, lengths, view, head=0.12, pieces=_PIECES):
    """Shaft pieces and two head barbs for each arrow; returns (pieces, arrow index).

    Arrow a runs from ``origin`` along the unit vector ``directions[a]`` for ``lengths[a]``;
    the barbs lie in the plane of the screen (perpendicular to the camera direction).
    """
    u = np.asarray(directions, float).reshape(-1, 3)
    L = np.asarray(lengths, float).reshape(-1)
    n = len(u)
    d = _dice.camera_direction(view)
    s = np.linspace(0.0, 1.0, pieces + 1)
    # shafts: (n, pieces + 1, 3) points, stopping short of the tip so the head stays sharp
    pts = origin + (s[None, :, None] * (L - 0.5 * head)[:, None, None]) * u[:, None, :]
    shafts = np.stack([pts[:, :-1], pts[:, 1:]], axis=2).reshape(-1, 2, 3)
    w = np.cross(u, d)
    nw = np.linalg.norm(w, axis=1)
    facing = nw < 1e-6  # pointing at the camera: any perpendicular will do
    if facing.any():
        alt = np.where(np.abs(u[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
        w = np.where(facing[:, None], np.cross(u, alt), w)
        nw = np.linalg.norm(w, axis=1)
    w = w / nw[:, None]
    tip = origin + L[:, None] * u
    base = tip - head * u
    barbs = np.stack(
        [np.stack([tip, base + 0.45 * head * w], 1), np.stack([tip, base - 0.45 * head * w], 1)],
        axis=1,
    ).reshape(-1, 2, 3)
    owner = np.concatenate([np.repeat(np.arange(n), pieces), np.repeat(np.arange(n), 2)])
    return np.concatenate([shafts, barbs]), owner


class FrameArtist:
    r"""Three labelled arrows for the axes of a frame, moved in place by :meth:`update`.

    The arrows are the columns of :math:`{}^A_{F}[R]` (the frame's axes written in {A}), drawn
    from the common origin, labelled :math:`X_F, Y_F, Z_F`.

    Parameters
    ----------
    ax : Axes3D
    R : array_like, shape (3, 3), optional
        Orientation of the frame; the identity when omitted.
    name : str
        Subscript of the labels: ``"A"`` gives :math:`X_A`, ``"B1"`` gives :math:`X_{B_1}`.
    colours : colour or sequence of 3 colours
        One colour for all three arrows, or one per arrow (default X red, Y green, Z blue).
    length, linewidth, alpha : float
    dice : DiceArtist, optional
        The die whose faces may hide parts of the arrows.
    labels : bool

    Example
    -------
    >>> ax = dice_axes()
    >>> A = FrameArtist(ax, name="A", colours=FIXED_COLOUR, linewidth=1.0, length=1.25)
    >>> B = FrameArtist(ax, rot_axis("Z", 0.5), name="B")
    >>> B.update(rot_axis("Z", 0.7))
    """

    def __init__(
        self,
        ax,
        R=None,
        name="B",
        colours=AXIS_COLOURS,
        length=BODY_LENGTH,
        linewidth=2.6,
        alpha=1.0,
        dice=None,
        labels=True,
        fontsize=12,
    ):
        self.ax = ax
        self.name = name
        self.dice = dice
        if (
            isinstance(colours, str)
            or np.ndim(colours) == 1
            and len(colours) in (3, 4)
            and not (isinstance(colours[0], str))
        ):
            colours = [colours] * 3
        self.colours = np.array([to_rgba(c, alpha) for c in colours])
        self.length = float(length)
        self.linewidth = float(linewidth)
        self.strokes = _Strokes(ax)
        self.labels = []
        if labels:
            sub = name
            for j, letter in enumerate("XYZ"):
                t = art3d.Text3D(
                    0,
                    0,
                    0,
                    f"${letter}_{{{sub}}}$",
                    zdir=None,
                    ha="center",
                    va="center",
                    fontsize=fontsize,
                    color=self.colours[j],
                    zorder=_Z_LABEL,
                )
                ax.add_artist(t)
                self.labels.append(t)
        self.R = np.eye(3)
        self.update(np.eye(3) if R is None else R)

    def update(self, R, dice_R=None):
        """Turn the arrows to the frame ``R`` (no new artists).

        ``dice_R`` is the die's orientation for the occlusion test (default: the die's current
        orientation if a die was given).
        """
        R = check_rotation_matrix(R)
        self.R = R
        dice_R = _dice_orientation(dice_R, self.dice)
        view = _view_of(self.ax)
        pieces, owner = _arrow_pieces(np.zeros(3), R.T, [self.length] * 3, view)
        widths = np.full(len(pieces), self.linewidth)
        self.strokes.set(pieces, self.colours[owner], widths, dice_R)
        if self.labels:
            tips = R.T * (self.length + 0.13)
            hidden = np.zeros(3, bool) if dice_R is None else _hidden(tips, dice_R, self.ax)
            for t, p, h in zip(self.labels, tips, hidden, strict=True):
                t.set_position_3d(p)
                t.set_alpha(_HIDDEN_ALPHA if h else None)

    @property
    def artists(self):
        return [*self.strokes.artists, *self.labels]


class AxisArtist:
    r"""A rotation axis drawn as a line through the die, with an arrow head at :math:`+\hat k`.

    Parameters
    ----------
    ax : Axes3D
    k : array_like, shape (3,), optional
        Direction (normalised); +Z when omitted.
    length : float
        Half-length of the line.
    label : str
        Text at the arrow head (mathtext allowed).
    dice : DiceArtist, optional
        The die whose faces may hide parts of the line.

    Example
    -------
    >>> ax = dice_axes()
    >>> axis = AxisArtist(ax, (1.0, 1.0, 0.0))
    >>> axis.update((0.0, 1.0, 1.0))
    """

    def __init__(
        self,
        ax,
        k=None,
        length=1.35,
        label=r"$\hat k$",
        colour="#000000",
        linewidth=1.8,
        dice=None,
        fontsize=13,
    ):
        self.ax = ax
        self.dice = dice
        self.length = float(length)
        self.linewidth = float(linewidth)
        self.colour = np.array(to_rgba(colour))
        self.strokes = _Strokes(ax)
        self.label = art3d.Text3D(
            0, 0, 0, label, zdir=None, fontsize=fontsize, color=colour, zorder=_Z_LABEL
        )
        ax.add_artist(self.label)
        self.k = np.array([0.0, 0.0, 1.0])
        self.update((0.0, 0.0, 1.0) if k is None else k)

    def update(self, k, dice_R=None):
        """Point the axis along ``k`` (no new artists)."""
        k = np.asarray(k, dtype=float)
        n = float(np.linalg.norm(k)) if k.shape == (3,) else 0.0
        if not n > 1e-12 or not np.isfinite(k).all():
            raise ValueError(f"k must be a finite non-zero 3-vector, got {k!r}")
        k = k / n
        self.k = k
        dice_R = _dice_orientation(dice_R, self.dice)
        view = _view_of(self.ax)
        L = self.length
        pieces, _ = _arrow_pieces(-L * k, [k], [2 * L], view, pieces=2 * _PIECES)
        colours = np.tile(self.colour, (len(pieces), 1))
        self.strokes.set(pieces, colours, np.full(len(pieces), self.linewidth), dice_R)
        tip = (L + 0.12) * k
        hidden = False if dice_R is None else bool(_hidden(tip, dice_R, self.ax))
        self.label.set_position_3d(tip)
        self.label.set_alpha(_HIDDEN_ALPHA if hidden else None)

    @property
    def artists(self):
        return [*self.strokes.artists, self.label]


class PointArtist:
    """Points and a polyline in 3-D (for Q, Q' and the arc between them), moved in place.

    Each point is a marker with a text label; the polyline is split like the arrows so that the
    die hides what is behind it.
    """

    def __init__(self, ax, names, colours, dice=None, fontsize=12, markersize=7):
        self.ax = ax
        self.dice = dice
        self.colours = [to_rgba(c) for c in colours]
        self.markers = []
        self.labels = []
        for name, c in zip(names, self.colours, strict=True):
            (m,) = ax.plot([0], [0], [0], "o", color=c, markersize=markersize, zorder=_Z_LABEL)
            t = art3d.Text3D(0, 0, 0, name, zdir=None, fontsize=fontsize, color=c, zorder=_Z_LABEL)
            ax.add_artist(t)
            self.markers.append(m)
            self.labels.append(t)
        self.path = _Strokes(ax)

    def update(self, points, path=None, path_colour="#555555", dice_R=None):
        """Move the points (n, 3) and redraw the polyline ``path`` (m, 3) in place."""
        points = np.asarray(points, float).reshape(-1, 3)
        dice_R = _dice_orientation(dice_R, self.dice)
        hidden = np.zeros(len(points), bool) if dice_R is None else _hidden(points, dice_R, self.ax)
        for m, t, p, h in zip(self.markers, self.labels, points, hidden, strict=True):
            m.set_data_3d([p[0]], [p[1]], [p[2]])
            m.set_alpha(_HIDDEN_ALPHA if h else None)
            t.set_position_3d(p * 1.08 + np.array([0.0, 0.0, 0.05]))
            t.set_alpha(_HIDDEN_ALPHA if h else None)
        if path is not None:
            path = np.asarray(path, float)
            pieces = np.stack([path[:-1], path[1:]], axis=1)
            colours = np.tile(to_rgba(path_colour), (len(pieces), 1))
            self.path.set(pieces, colours, np.full(len(pieces), 1.8), dice_R)

    @property
    def artists(self):
        return [*self.markers, *self.labels, *self.path.artists]


class MatrixReadout:
    r"""The nine entries of :math:`{}^A_B[R]` to 4 decimals in a 2-D axes, updated in place.

    Rows are labelled :math:`X_A, Y_A, Z_A` and columns :math:`X_B, Y_B, Z_B` (the lecture's
    mnemonic table, T4). :meth:`update` can highlight one row or one column, e.g. the column
    that a body-fixed rotation keeps constant (T24).

    Parameters
    ----------
    ax : Axes
        A plain 2-D axes (its frame and ticks are switched off).
    R : array_like, shape (3, 3), optional
    title : str, optional
    highlight : None or ("row", i) or ("col", j)
        0-based index.
    fontsize : float

    Example
    -------
    >>> fig = new_figure((3, 2))
    >>> m = MatrixReadout(fig.add_subplot(), np.eye(3), highlight=("col", 0))
    >>> m.texts[0][0].get_text()
    '1.0000'
    """

    def __init__(self, ax, R=None, title=r"${}^A_B[R]$", highlight=None, fontsize=12):
        self.ax = ax
        ax.set_xlim(0, 5.1)
        ax.set_ylim(-0.1, 4)
        ax.set_axis_off()
        self.box = Rectangle(
            (0, 0), 1, 1, facecolor="#ffe08a", edgecolor="#d9a400", linewidth=1.0, visible=False
        )
        ax.add_patch(self.box)
        self.texts = []
        for i in range(3):
            row = []
            for j in range(3):
                row.append(
                    ax.text(
                        _COL_RIGHT[j],
                        2.5 - i,
                        "",
                        ha="right",
                        va="center",
                        fontsize=fontsize,
                        family="monospace",
                    )
                )
            self.texts.append(row)
        for k, letter in enumerate("XYZ"):
            ax.text(
                _COL_RIGHT[k] - 0.45,
                3.4,
                f"${letter}_B$",
                ha="center",
                va="center",
                fontsize=fontsize,
            )
            ax.text(0.5, 2.5 - k, f"${letter}_A$", ha="center", va="center", fontsize=fontsize)
        # brackets
        ax.plot([1.1, 1.0, 1.0, 1.1], [3.0, 3.0, 0.0, 0.0], color="black", lw=1.2)
        ax.plot([4.9, 5.0, 5.0, 4.9], [3.0, 3.0, 0.0, 0.0], color="black", lw=1.2)
        self.title = ax.set_title(title or "", fontsize=fontsize)
        self.highlight = None
        self.update(np.eye(3) if R is None else R, highlight)

    def update(self, R, highlight=None):
        """Show matrix ``R`` and highlight ``("row", i)`` / ``("col", j)`` / nothing."""
        R = np.asarray(R, dtype=float)
        strings = format_matrix(R)
        for i in range(3):
            for j in range(3):
                self.texts[i][j].set_text(strings[i][j])
        if highlight is None:
            self.box.set_visible(False)
        else:
            kind, k = highlight
            if kind not in ("row", "col") or int(k) not in (0, 1, 2):
                raise ValueError(
                    f"highlight must be None, ('row', i) or ('col', j) with 0 <= i, j <= 2, "
                    f"got {highlight!r}"
                )
            k = int(k)
            if kind == "row":
                self.box.set_bounds(1.05, 2.05 - k, 3.9, 0.9)
            else:
                self.box.set_bounds(1.05 + 1.3 * k, 0.05, 1.3, 2.9)
            self.box.set_visible(True)
        self.highlight = highlight
        self.R = R


class DiceScene:
    """The die with the fixed frame {A} (thin, grey) and the body frame {B}; see :meth:`update`.

    The building block of :func:`plot_dice` and of every explorer.

    Parameters
    ----------
    ax : Axes3D, optional
        Created with :func:`dice_axes` when omitted.
    R : array_like, shape (3, 3), optional
    frames : bool
        Draw {A} and {B}.
    numbers : bool

    Example
    -------
    >>> scene = DiceScene()
    >>> scene.update(rot_axis("Y", 0.4))
    >>> len(scene.artists) > 0
    True
    """

    def __init__(self, ax=None, R=None, frames=True, numbers=True, fontsize=22):
        self.ax = dice_axes() if ax is None else ax
        self.dice = DiceArtist(self.ax, numbers=numbers, fontsize=fontsize)
        self.fixed = None
        self.body = None
        if frames:
            self.fixed = FrameArtist(
                self.ax,
                name="A",
                colours=FIXED_COLOUR,
                length=FIXED_LENGTH,
                linewidth=1.1,
                dice=self.dice,
                fontsize=10,
            )
            self.body = FrameArtist(self.ax, name="B", dice=self.dice)
        self.update(np.eye(3) if R is None else R)

    def update(self, R):
        """Turn the die and {B} to ``R`` in place."""
        R = check_rotation_matrix(R)
        self.R = R
        self.dice.update(R)
        if self.fixed is not None:
            self.fixed.update(np.eye(3))
            self.body.update(R)

    @property
    def artists(self):
        out = list(self.dice.artists)
        for f in (self.fixed, self.body):
            if f is not None:
                out += f.artists
        return out


# --------------------------------------------------------------------------------------------
# plot functions


def plot_dice(R=None, ax=None, *, frames=True, numbers=True, view=_dice.DEFAULT_VIEW, title=None):
    r"""Draw the numbered die in orientation :math:`{}^A_B[R]`, with {A} and {B}.

    Lecture topic: the dice (T3). The default camera is :data:`course_lib.dice.DEFAULT_VIEW`
    (the same in every picture), so the faces in view are
    :func:`course_lib.dice.visible_faces` of R.

    Parameters
    ----------
    R : array_like, shape (3, 3), optional
        Orientation of the die; the identity when omitted.
    ax : Axes3D, optional
        Draw into this axes (it is set up with :func:`dice_axes`); a new figure otherwise.
    frames : bool
        Draw {A} (thin, grey) and {B} (X red, Y green, Z blue).
    numbers : bool
        Write the face numbers.
    view : View or (elev, azim)
    title : str, optional

    Returns
    -------
    Axes3D
        The axes; the :class:`DiceScene` is in ``ax.dice_scene``.

    Example
    -------
    >>> ax = plot_dice(rot_axis("X", math.radians(60)), title="after R(X, 60°)")
    """
    ax = dice_axes(ax, view=view)
    scene = DiceScene(ax, R, frames=frames, numbers=numbers)
    ax.dice_scene = scene
    if title:
        ax.set_title(title)
    return ax


def plot_dice_views(R=None, views=THREE_VIEWS, *, frames=True, figsize=(11, 4)):
    r"""Three views of the die in orientation R, so that all six faces can be seen.

    Like the lecture's three views of the cube (T6). Each panel is titled with the faces it
    clearly shows (:func:`course_lib.dice.visible_faces` with ``CLEARLY_VISIBLE_TOL``, so a face
    seen edge-on is not named). The first panel uses the default camera.

    Returns
    -------
    Figure
        Its axes are ``fig.axes``.

    Example
    -------
    >>> fig = plot_dice_views(rot_axis("Z", 0.3))
    >>> len(fig.axes)
    3
    """
    R = np.eye(3) if R is None else check_rotation_matrix(R)
    fig = new_figure(figsize)
    n = len(views)
    names = ("default view", "from behind, above", "from behind, below")
    for k, view in enumerate(views):
        ax = dice_axes(fig=fig, rect=(1, n, k + 1), view=view)
        plot_dice(R, ax, frames=frames, view=view)
        shown = _dice.visible_faces(R, view, tol=_dice.CLEARLY_VISIBLE_TOL)
        faces = ", ".join(str(f) for f in sorted(shown))
        name = names[k] if views is THREE_VIEWS else f"elev {view[0]:g}°, azim {view[1]:g}°"
        ax.set_title(f"{name}: faces {faces}", fontsize=10)
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.02, top=0.92, wspace=0.05)
    return fig


def plot_frames(frames, ax=None, *, fixed=True, dice=None, view=_dice.DEFAULT_VIEW, title=None):
    r"""Draw several frames from the common origin, e.g. {B1}, {B2} and {B}.

    Lecture topic: successive rotations (T13, T23). Every frame is drawn with X red, Y green,
    Z blue; earlier frames are thinner and paler than later ones, the last one is bold.

    Parameters
    ----------
    frames : mapping {name: R} or sequence of R
        A sequence of n matrices is named B1, ..., B(n-1), B.
    ax : Axes3D, optional
    fixed : bool
        Also draw {A} (thin, grey).
    dice : array_like, shape (3, 3), optional
        Also draw the die in this orientation (it hides what is behind it).
    view : View or (elev, azim)
    title : str, optional

    Returns
    -------
    Axes3D
        With the :class:`FrameArtist` objects in ``ax.frame_artists`` (by name).

    Example
    -------
    >>> ax = plot_frames({"B1": rot_axis("X", 1.0), "B": rot_axis("X", 1.0) @ rot_axis("Y", 0.7)})
    """
    if isinstance(frames, Mapping):
        items = list(frames.items())
    else:
        mats = list(frames)
        names = [f"B{k + 1}" for k in range(len(mats) - 1)] + ["B"]
        items = list(zip(names, mats, strict=True))
    if not items:
        raise ValueError("frames must contain at least one rotation matrix, got none")
    ax = dice_axes(ax, view=view)
    die = None
    if dice is not None:
        die = DiceArtist(ax, dice, fontsize=16, alpha=1.0)
    artists = {}
    if fixed:
        artists["A"] = FrameArtist(
            ax,
            name="A",
            colours=FIXED_COLOUR,
            length=FIXED_LENGTH,
            linewidth=1.1,
            dice=die,
            fontsize=10,
        )
    n = len(items)
    for k, (name, R) in enumerate(items):
        last = k == n - 1
        frac = 1.0 if n == 1 else k / (n - 1)
        artists[name] = FrameArtist(
            ax,
            check_rotation_matrix(R, f"frames[{name!r}]"),
            name=name,
            alpha=1.0 if last else 0.45 + 0.3 * frac,
            linewidth=2.8 if last else 1.4 + 0.5 * frac,
            length=BODY_LENGTH - 0.13 * (n - 1 - k),
            dice=die,
            fontsize=11 if last else 9,
        )
    ax.frame_artists = artists
    if title:
        ax.set_title(title, fontsize=10)
    return ax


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


def plot_matrix(R, ax=None, *, highlight=None, title=r"${}^A_B[R]$", fontsize=12):
    r"""The matrix :math:`{}^A_B[R]` to 4 decimals as a picture, with an optional highlight.

    Parameters
    ----------
    R : array_like, shape (3, 3)
    ax : Axes, optional
    highlight : None or ("row", i) or ("col", j)
        0-based.

    Returns
    -------
    MatrixReadout

    Example
    -------
    >>> readout = plot_matrix(rot_axis("X", 0.5), highlight=("col", 0))
    """
    if ax is None:
        ax = new_figure((3.4, 2.2)).add_subplot()
    return MatrixReadout(ax, R, title=title, highlight=highlight, fontsize=fontsize)


def plot_successive_frames(steps, frame="body", ax=None, *, dice=False, view=_dice.DEFAULT_VIEW):
    r"""The lecture's "count the lines" figure: frames A, B1, B2, B of successive rotations.

    Lecture topic: T23. For each axis letter, count the distinct lines among the four frames:
    body X-Y-Z gives 3, 3, 3 (:math:`X_A = X_{B_1}`, :math:`Y_{B_1} = Y_{B_2}`,
    :math:`Z_{B_2} = Z_B`), body Z-Y-Z gives X 4, Y 3, Z 2, space X-Y-Z gives X 3, Y 4, Z 4.
    The counts are in the title (:func:`count_lines`). Use generic angles: special ones can make
    different axes parallel.

    Parameters
    ----------
    steps : list of (axis, angle)
        Angles in radians, e.g. ``[("X", math.radians(60)), ("Y", math.radians(45)),
        ("Z", math.radians(-75))]``.
    frame : {"body", "space"}
    ax : Axes3D, optional
    dice : bool
        Also draw the die in the final orientation.

    Returns
    -------
    Axes3D

    Example
    -------
    >>> ax = plot_successive_frames([("X", 1.0), ("Y", 0.8), ("Z", -1.3)], "body")
    >>> "X 3" in ax.get_title()
    True
    """
    steps = parse_steps(steps)
    Rs = running_matrices(steps, frame)
    if ax is None:
        fig = new_figure((5.0, 5.3))
        fig.subplots_adjust(left=0.0, right=1.0, bottom=0.0, top=0.9)
        ax = dice_axes(fig=fig, view=view)
    names = [f"B{k}" for k in range(1, len(steps))] + ["B"]
    ax = plot_frames(
        dict(zip(names, Rs[1:], strict=True)), ax, dice=Rs[-1] if dice else None, view=view
    )
    counts = count_lines(Rs)
    seq = "-".join(a for a, _ in steps)
    angles = ", ".join(f"{math.degrees(t):.0f}°" for _, t in steps)
    ax.set_title(
        f"{frame}-fixed {seq} ({angles})\nlines: X {counts['X']}, Y {counts['Y']}, Z {counts['Z']}",
        fontsize=10,
    )
    return ax
