r"""Pictures of the dice and of frames for notebook cells (matplotlib only; no widgets).

Lecture topics: the dice (T3), direction cosines and the matrix :math:`{}^A_B[R]` (T4, T6),
successive rotations and the "count the lines" figure (T13, T23), the videos of the numerical
examples (T24).

The plot functions here make a picture for a notebook cell: :func:`plot_dice`,
:func:`plot_dice_views`, :func:`plot_frames`, :func:`plot_matrix`,
:func:`plot_successive_frames`, :func:`plot_rodrigues`, :func:`plot_two_readings`. They are
built from three rooms, whose names this module re-exports so that
``course_lib.plotting.<name>`` keeps working:

* :mod:`course_lib.scene` — the camera, view box, drawing order and occlusion shared by every
  3-D picture (:func:`dice_axes`, :func:`new_figure`, :func:`light_axes`, :data:`LIMIT`);
* :mod:`course_lib.artists` — the updaters that move a few artists in place
  (:class:`DiceArtist`, :class:`FrameArtist`, :class:`AxisArtist`, :class:`PointArtist`,
  :class:`MatrixReadout`, :class:`DiceScene`);
* :mod:`course_lib.successive` (numpy only) — the running matrices of successive rotations and
  the line counts (:func:`running_matrices`, :func:`parse_steps`, :func:`count_lines`), and
  :mod:`course_lib.formatting` (numpy only) — numbers as text (:func:`format_entry`,
  :func:`format_matrix`).

Example
-------
>>> import math
>>> from course_lib import rot_x
>>> from course_lib.plotting import plot_dice
>>> ax = plot_dice(rot_x(math.radians(60)))
"""

import math
from collections.abc import Mapping

import numpy as np

from . import dice as _dice
from ._validate import check_rotation_matrix
from .artists import (
    AxisArtist,
    DiceArtist,
    DiceScene,
    FrameArtist,
    MatrixReadout,
    PointArtist,
)
from .figures import plot_rodrigues, plot_two_readings
from .formatting import format_entry, format_matrix
from .scene import (
    AXIS_COLOURS,
    BODY_LENGTH,
    FIXED_COLOUR,
    FIXED_LENGTH,
    LIMIT,
    THREE_VIEWS,
    clearest_view,
    dice_axes,
    light_axes,
    new_figure,
)
from .successive import (
    constant_lines,
    count_lines,
    distinct_lines,
    lines_kept_by_each_angle,
    parse_steps,
    running_matrices,
    stage_constant_lines,
)

__all__ = [
    "AXIS_COLOURS",
    "FIXED_COLOUR",
    "FIXED_LENGTH",
    "BODY_LENGTH",
    "LIMIT",
    "THREE_VIEWS",
    "clearest_view",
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
    "merge_coincident_labels",
    "light_axes",
    "plot_successive_frames",
    "plot_rodrigues",
    "plot_two_readings",
    "running_matrices",
    "parse_steps",
    "count_lines",
    "distinct_lines",
    "constant_lines",
    "stage_constant_lines",
    "lines_kept_by_each_angle",
    "format_entry",
    "format_matrix",
]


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
    _merge_overlapping_labels(ax, list(artists.values()))
    if title:
        ax.set_title(title, fontsize=10)
    return ax


def _merge_overlapping_labels(ax, frames):
    """Keep the frames' axis labels readable where they would fall on top of each other.

    In the "count the lines" pictures axes of different frames lie on the same line (that is
    the point of the picture), so their labels coincide: those are written as one label,
    ``X_A = X_{B_1}``, in the colour of the most recent frame. Each label is then put just
    beyond its arrow's tip and moved outwards along its own axis, in small steps, until it
    clears every arrow's tip and the labels placed before it. Uses the picture as it is now; a
    later ``update`` of the frames keeps it.
    """
    from mpl_toolkits.mplot3d import proj3d

    items = []  # (label, unit direction, arrow length)
    for f in frames:
        for j, t in enumerate(f.labels):
            items.append((t, f.R[:, j], f.length))
    if len(items) < 2:
        return
    # 1. the same line, the same way: one label names them all
    kept = []
    for t, u, length in items:
        same = next((k for k in kept if float(k[1] @ u) > 1.0 - 1e-6), None)
        if same is None:
            kept.append([t, u, length, [t]])
        else:
            same[3].append(t)
            same[2] = max(same[2], length)
    for t, u, length, group in kept:
        if len(group) > 1:
            t.set_text(" = ".join(g.get_text() for g in group))
            t.set_color(group[-1].get_color())
            t.set_position_3d(u * (length + 0.13))
            for g in group[1:]:
                g.set_visible(False)
    # 2. different lines whose labels overlap on the screen: move the later one outwards
    ax.apply_aspect()  # the position the axes will have when drawn (its box aspect)
    M = ax.get_proj()
    dpi = ax.figure.dpi

    def box(t):
        x, y, z = t.get_position_3d()
        px, py, _ = proj3d.proj_transform(x, y, z, M)
        cx, cy = ax.transData.transform((px, py))
        size = t.get_fontsize() * dpi / 72.0
        chars = len(
            t.get_text().replace("$", "").replace("{", "").replace("}", "").replace("_", "")
        )
        return cx, cy, 0.55 * size * chars, 1.3 * size

    def overlap(a, b):
        return abs(a[0] - b[0]) < 0.5 * (a[2] + b[2]) and abs(a[1] - b[1]) < 0.5 * (a[3] + b[3])

    def tip_box(u, length):  # a small box around the arrow's tip, which the label must clear
        px, py, _ = proj3d.proj_transform(*(u * length), M)
        cx, cy = ax.transData.transform((px, py))
        return cx, cy, 6.0, 6.0

    tips = [tip_box(u, length) for _, u, length in items]
    placed = []
    for t, u, length, _ in kept:
        # start just beyond the tip and step outwards in small steps until the label clears
        # every arrow's tip and every label placed before it
        r = length + 0.03
        for _ in range(16):
            t.set_position_3d(u * r)
            here = box(t)
            if not any(overlap(here, b) for b in tips) and not any(
                overlap(here, box(o)) for o in placed
            ):
                break
            r += 0.04
        placed.append(t)


def merge_coincident_labels(scene):
    """After ``scene.update(R)`` (a :class:`DiceScene`): where an axis of {B} lies on an axis
    of {A} (a quarter turn, the lecture's Example 2), their labels would fall on each other, so
    {B}'s is written as one, :math:`Z_A = X_B`, at {A}'s (further out) and {A}'s is hidden, as
    in the static pictures (:func:`plot_frames`); all others as ``update`` left them. The
    explorers call it after every move.

    >>> scene = DiceScene(R=rot_axis("X", math.pi / 2))  # Y_B on Z_A
    >>> merge_coincident_labels(scene)
    >>> scene.body.labels[1].get_text(), scene.fixed.labels[2].get_visible()
    ('$Z_{A} = Y_{B}$', False)
    """
    if scene.fixed is None or not scene.fixed.labels or not scene.body.labels:
        return
    texts = getattr(scene, "_body_texts", None)  # {B}'s own labels, kept from the first call
    if texts is None:
        texts = scene._body_texts = [t.get_text() for t in scene.body.labels]
    for t in scene.fixed.labels:
        t.set_visible(True)
    R = scene.R
    for j, t in enumerate(scene.body.labels):
        i = int(np.argmax(R[:, j]))
        if R[i, j] > 1.0 - 1e-6:  # the same line, the same way (as _merge_overlapping_labels)
            a = scene.fixed.labels[i]
            t.set_text(f"{a.get_text()[:-1]} = {texts[j][1:]}")
            t.set_position_3d(a.get_position_3d())
            t.set_alpha(a.get_alpha())
            a.set_visible(False)
        elif t.get_text() != texts[j]:
            t.set_text(texts[j])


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
    view : View or (elev, azim) or "clearest"
        The camera; ``"clearest"`` picks the one from which the distinct lines are easiest to
        tell apart (:func:`course_lib.scene.clearest_view`), so that they can be counted from the
        drawing.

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
    if isinstance(view, str):
        if view != "clearest":
            raise ValueError(f"view must be a View, (elev, azim) or 'clearest', got {view!r}")
        n = len(Rs) - 1
        lengths = [FIXED_LENGTH] + [BODY_LENGTH - 0.13 * (n - 1 - k) for k in range(n)]
        arrows = [R[:, j] * L for R, L in zip(Rs, lengths) for j in range(3)]
        names = [f"{a}_{{{f}}}" for f in ["A", *(f"B{k}" for k in range(1, n)), "B"] for a in "XYZ"]
        view = clearest_view(arrows, names)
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
