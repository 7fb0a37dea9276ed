r"""Updaters: objects that own a few artists and move them in place when the orientation changes.

Lecture topics: the dice (T3), the matrix :math:`{}^A_B[R]` (T4, T6), the videos of T24.

* :class:`DiceArtist` — the numbered cube;
* :class:`FrameArtist` — three labelled arrows for the axes of a frame;
* :class:`AxisArtist` — a rotation axis through the die;
* :class:`PointArtist` — points and a polyline (Q, Q' and the arc between them);
* :class:`MatrixReadout` — the nine entries of :math:`{}^A_B[R]` to 4 decimals, one row or
  column highlighted;
* :class:`DiceScene` — the cube with {A} (thin, grey) and {B} (X red, Y green, Z blue).

They draw into an axes set up by :func:`course_lib.scene.dice_axes`; an update never creates a
figure, an axes or an artist. :mod:`course_lib.plotting` re-exports every name here.

Example
-------
>>> from course_lib import rot_z
>>> from course_lib.artists import DiceScene
>>> scene = DiceScene()
>>> scene.update(rot_z(0.5))
"""

import numpy as np
from matplotlib.colors import to_rgba
from matplotlib.patches import Rectangle
from mpl_toolkits.mplot3d import art3d

from . import _fast3d
from . import dice as _dice
from ._fast3d import checked_rotation
from .formatting import format_matrix
from .scene import (
    _HIDDEN_ALPHA,
    _PIECES,
    _Z_DICE,
    _Z_LABEL,
    AXIS_COLOURS,
    BODY_LENGTH,
    FIXED_COLOUR,
    FIXED_LENGTH,
    _arrow_pieces,
    _dice_orientation,
    _FaceLabel,
    _frame_arrows,
    _hidden,
    _PixelText3D,
    _Strokes,
    _view_of,
    dice_axes,
)

__all__ = ["DiceArtist", "FrameArtist", "AxisArtist", "PointArtist", "MatrixReadout", "DiceScene"]

_COL_RIGHT = (2.25, 3.55, 4.85)  # right edges of the matrix columns in MatrixReadout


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
        R = checked_rotation(R)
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
                t = _PixelText3D(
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
        R = checked_rotation(R)
        self.R = R
        dice_R = _dice_orientation(dice_R, self.dice)
        view = _view_of(self.ax)
        pieces, colours, widths, tips = _frame_arrows(self, R, view)  # {A}: computed once
        self.strokes.set(pieces, colours, widths, dice_R)
        if self.labels:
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
        self.label = _PixelText3D(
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
            m.__class__ = _fast3d.Line3D  # the same marker, projected faster
            t = _PixelText3D(0, 0, 0, name, zdir=None, fontsize=fontsize, color=c, zorder=_Z_LABEL)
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
        R = checked_rotation(R)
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
