r"""Slider explorers for the notebooks: Euler angles, axis-angle, Euler parameters / quaternions.

Lecture topics: Euler angles and gimbal lock (T14-T20), the rotation axis, its eigenvalues and
Rodrigues' formula (T8-T11), Euler parameters, quaternions and their interpolation (T25, T26).

Each factory returns an explorer object that displays itself in Jupyter and exposes

* ``.sliders``: the angle sliders (degrees; ``explorer.sliders[0].value = 30`` works in a
  notebook cell or a test),
* ``.figure``: its matplotlib figure (created once, never re-created),
* ``.matrix``: the current :math:`{}^A_B[R]` as an ndarray,
* ``.update()``: re-render from the current slider values, and ``.widget``: the root box.

This module is a thin layer over :mod:`course_lib.plotting`: a slider change computes the
orientation with the library, moves the existing artists in place and redraws. The redraw is
blitted: a full draw keeps the static background (the view box's panes and X_A, Y_A, Z_A
labels, fixed curves), and an update draws only the moving artists over it (the die, the
frames, axes, points and markers). Adding an artist, turning the camera with the mouse or a
new size makes the next redraw a full one. The 3-D labels paste a cached image of their text
(:class:`course_lib.scene._PixelText3D`) instead of laying it out and rendering its glyphs on
every draw.

How the picture reaches the screen
----------------------------------
* By default (``render="canvas"``, wherever widgets are shown) the explorer renders its figure
  with Agg in the kernel and sends each new picture, a complete PNG, **together with the
  readouts' HTML in one message** to the course's own small picture widget
  (:mod:`course_lib._picture`, run in the browser by anywidget). The browser draws the picture
  and puts the readouts in place in the same task, so they change in the same frame. A picture
  cannot be torn (each one is complete; one still being decoded is replaced by the newest), and
  a slider move costs two messages: the picture with its readouts, and the slider's exact value
  beside it. Slider events do not pile up, because the ipywidgets frontend waits for the
  kernel's reply before it sends the next value, and the sliders do not echo the browser's value
  back (ipywidgets 8 would). The picture is encoded as a PNG with fast compression (about 1 ms
  with ISA-L, :func:`_png_fast`), rendered at the browser's device pixel ratio, and can be
  turned with the mouse: a drag on it is handed to matplotlib as mouse events.

  This replaced ipympl's canvas for the explorers: its browser side copies every picture to a
  second canvas and encodes it as a data URL, and each readout was a message of its own. In the
  browser tests on this project's 2-core machine a key press took 65-110 ms to reach the screen
  in notebooks 01 and 10 with ipympl's canvas, 38-76 ms with this widget.
* ``render="ipympl"`` (with ``%matplotlib widget``) puts ipympl's canvas in the layout instead,
  redrawn with ``canvas.draw()`` at once (``draw_idle()`` would first ask the browser for the
  redraw, a round trip of 30-50 ms). Every picture sent is a **complete** image
  (:func:`_setup_ipympl_canvas`): ipympl 0.10 normally sends the difference to the previous
  picture, but its browser side keeps one ``Image`` object, so a burst of pictures could lose
  the full picture and paint differences onto an empty canvas (torn pictures with ghosts of old
  labels). The canvas also starts with its size and a first picture as a data URL, with the
  ``data:image/png;base64,`` prefix that ipympl 0.10 leaves out before its browser side has
  started (the browser then requested the bare base64 as a URL).
* ``render="image"`` (the default when anywidget is not installed in the kernel) renders the
  same persistent figure to PNG into an ``ipywidgets.Image`` on every change. Which picture
  the browser can show depends on the JupyterLab extensions of the *server*
  (``course_lib.setup_check`` looks for them): ``canvas`` needs anywidget's, ``ipympl``
  ipympl's, ``image`` only the widget manager.
* Under the grader (``course_lib._cells.grading()``) no widget is created at all: the explorer
  shows one static picture, and ``.sliders`` are plain objects whose ``.value`` still updates
  ``.matrix`` when set.

Sliders hold exactly the value set in the kernel (:func:`_exact_slider_class`): the browser's
slider can only hold values on its step grid, and it sends back its rounded value when given an
off-grid one (``174.2315`` -> ``174``, or ``48`` -> ``47.99999999999997`` after a range change);
that echo could arrive after a later cell had set other values and undo them. The browser's
slider is therefore an integer slider counting steps, sent the nearest whole count; the kernel
keeps the exact value, and the explorer shows it in its own readout next to the slider. Every
slider has the same description width and track length (:data:`SLIDER_TRACK_PX`).

Layout: the readouts are a column of fixed width (:data:`READOUT_PX`) beside the picture
where the notebook is wide enough, below it otherwise (the picture widget lays them out itself);
the gimbal-lock mark and note keep their space when hidden, so the layout does not move when
they toggle.

An error inside a slider callback is shown, with its traceback, in the explorer's error area
(HTML with the CSS class ``course-error``) instead of vanishing into the kernel log.

DOM hooks (CSS classes, for browser tests): the picture is the canvas
``.course-picture-canvas`` (``.jupyter-matplotlib-canvas-div canvas`` with ipympl); the root
box has ``course-explorer`` and
``course-<kind>-explorer`` (kind = euler, axis-angle, quaternion); the angle sliders have
``course-slider`` and ``course-slider-<i>``; the matrix readout is the element with class
``course-matrix`` holding a table whose nine ``<td>`` carry ``data-row`` and ``data-col``; the
Euler explorer's gimbal-lock mark has class ``course-gimbal-lock``; slider i's exact value is in
``.course-slider-value-<i> [data-value]`` (with ``data-min``, ``data-max``, ``data-step``).

Example
-------
>>> from course_lib.widgets import euler_explorer
>>> ex = euler_explorer("XYZ", "body")
>>> ex.sliders[0].value = 60
>>> ex.matrix.round(4)[1]
array([ 0.   ,  0.5  , -0.866])
"""

import base64
import html
import io
import math
import struct
import traceback
import warnings
import weakref
import zlib

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import LineCollection

from . import _cells, lecture
from . import plotting as _plot
from ._validate import check_frame, check_sequence
from .axis_angle import matrix_from_axis_angle, rotate_vector
from .euler import (
    SEQUENCES,
    GimbalLockWarning,
    euler_from_matrix,
    is_gimbal_lock,
    matrix_from_euler,
)
from .formatting import format_number
from .position import cartesian_from_spherical, spherical_from_cartesian
from .quaternion import euler_parameters_from_matrix, matrix_from_euler_parameters, slerp

__all__ = [
    "euler_explorer",
    "axis_angle_explorer",
    "quaternion_explorer",
    "EulerExplorer",
    "AxisAngleExplorer",
    "QuaternionExplorer",
    "PlainControl",
    "matrix_html",
    "ipympl_active",
    "EXAMPLE2_QUATERNION",
]

#: The lecture's Example 2 orientation as Euler parameters: 90 degrees about (-1, -1, 2)/sqrt 6.
EXAMPLE2_QUATERNION = lecture.EXAMPLE2_EPS

#: Width of every slider's description and length of its track, in CSS pixels.
SLIDER_DESCRIPTION_PX = 210
SLIDER_TRACK_PX = 300
#: Width of the readout column beside (or below) the picture, in CSS pixels.
READOUT_PX = 340

_CLASSICAL_MIDDLE = (0.0, 180.0)
_TAIT_BRYAN_MIDDLE = (-90.0, 90.0)


def ipympl_active():
    """True when the matplotlib backend is ipympl (``%matplotlib widget`` / ``ipympl``)."""
    backend = str(matplotlib.get_backend()).lower()
    return "ipympl" in backend or backend in ("widget", "module://ipympl.backend_nbagg")


def matrix_html(R, highlight=None):
    """The matrix readout: an HTML table of the nine entries to 4 decimals.

    Each ``<td>`` carries ``data-row`` and ``data-col`` (0-based); ``-0.0000`` is written
    ``0.0000``. ``highlight`` is None, ``("row", i)`` or ``("col", j)``.

    Example
    -------
    >>> 'data-row="2" data-col="2">1.0000<' in matrix_html(np.eye(3))
    True
    """
    rows = _plot.format_matrix(R)
    head = "".join(
        f'<th style="padding:1px 8px;font-weight:normal">{a}<sub>B</sub></th>' for a in "XYZ"
    )
    body = []
    for i in range(3):
        cells = []
        for j in range(3):
            lit = highlight == ("row", i) or highlight == ("col", j)
            bg = "background:#ffe08a;" if lit else ""
            cells.append(
                f'<td style="{bg}padding:1px 8px;text-align:right" '
                f'data-row="{i}" data-col="{j}">{rows[i][j]}</td>'
            )
        body.append(
            f'<tr><th style="padding:1px 6px;font-weight:normal">{"XYZ"[i]}<sub>A</sub></th>'
            + "".join(cells)
            + "</tr>"
        )
    return (
        '<div style="font-family:monospace">'
        "<div><sup>A</sup><sub>B</sub>[R] =</div>"
        '<table class="course-matrix-table" style="border-collapse:collapse;'
        'border-left:2px solid #333;border-right:2px solid #333">'
        f"<tr><th></th>{head}</tr>" + "".join(body) + "</table></div>"
    )


# --------------------------------------------------------------------------------------------
# pictures for ipympl


def _constant(value):
    return lambda: value


def _fast_deflate():
    """The fastest zlib-stream compressor at hand: ISA-L's level 1 (``isal``, about 0.4 ms for an
    explorer's 640x480 picture) if installed, else the standard library's ``zlib`` level 1
    (about 3-4 ms). Both produce the standard zlib stream that PNG needs."""
    global _DEFLATE
    if _DEFLATE is None:
        try:
            from isal import isal_zlib

            def _DEFLATE(data):
                return isal_zlib.compress(data, 1)

            _DEFLATE.library = "isal"
        except ImportError:

            def _DEFLATE(data):
                return zlib.compress(data, 1)

            _DEFLATE.library = "zlib"
    return _DEFLATE


_DEFLATE = None


def _png_fast(rgba):
    """A PNG (RGBA, no filter, fast compression) of an RGBA pixel buffer (h, w, 4).

    The rows are copied whole (one contiguous copy; dropping alpha would need a strided one that
    costs as much as the compression), then compressed by :func:`_fast_deflate`: about 1 ms in
    all for an explorer's 640x480 picture (40-50 kB) with ``isal``, 4 ms with ``zlib``, against
    20 ms or more for PIL's default.
    """
    px = np.ascontiguousarray(rgba, dtype=np.uint8)
    h, w = px.shape[:2]
    raw = np.empty((h, 1 + 4 * w), np.uint8)
    raw[:, 0] = 0  # filter type "none" for every row
    raw[:, 1:] = px.reshape(h, 4 * w)

    def chunk(kind, data):
        crc = zlib.crc32(kind + data) & 0xFFFFFFFF
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", crc)

    header = struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", header)
        + chunk(b"IDAT", _fast_deflate()(raw))
        + chunk(b"IEND", b"")
    )


def _data_url(png):
    return "data:image/png;base64," + base64.b64encode(png).decode("ascii")


def _setup_ipympl_canvas(canvas):
    """Make ipympl send complete pictures only, with a valid data URL (see the module notes).

    Replaces, on this canvas only, ipympl's ``get_diff_image`` (a difference image after the
    first) by a complete RGB picture, and ``send_binary`` by one that stores the data URL with
    its ``data:image/png;base64,`` prefix while the browser side has not started.
    """

    def get_diff_image():
        if not canvas._png_is_old:
            return None
        canvas.set_image_mode("full")  # sent to the browser only when it changes
        canvas._png_is_old = False
        canvas._force_full = False
        return _png_fast(canvas.get_renderer().buffer_rgba())

    def send_binary(data):
        if getattr(canvas, "syncing_data_url", False):
            canvas._data_url = _data_url(data)
        canvas.send({"data": '{"type": "binary"}'}, buffers=[data])

    canvas.get_diff_image = get_diff_image
    canvas.send_binary = send_binary
    canvas.set_image_mode("full")


def _start_picture(canvas):
    """The canvas' size (CSS pixels) and first picture, as ipympl's own display would set."""
    fig = canvas.figure
    canvas.draw()  # while no browser is listening this only stores the data URL
    if not canvas._data_url:
        canvas._data_url = _data_url(_png_fast(canvas.get_renderer().buffer_rgba()))
    ratio = getattr(canvas, "device_pixel_ratio", 1.0) or 1.0
    w, h = (float(v) * fig.dpi / ratio for v in fig.get_size_inches())
    canvas._size = (w, h)


def _picture_class():
    """The canvas picture widget class (:mod:`course_lib._picture`), None without anywidget."""
    try:
        from ._picture import picture_class

        return picture_class()
    except ImportError:
        return None


def _default_render():
    """The explorers' picture: the course's canvas (needs anywidget), else ipympl's canvas
    under ``%matplotlib widget``, else a PNG in an ``ipywidgets.Image``."""
    if _picture_class() is not None:
        return "canvas"
    return "ipympl" if ipympl_active() else "image"


# --------------------------------------------------------------------------------------------
# sliders that keep the kernel's exact value

_EXACT_SLIDER = None


def _exact_slider_class():
    """The explorers' slider class (built lazily: ``import course_lib`` stays light)."""
    global _EXACT_SLIDER
    if _EXACT_SLIDER is not None:
        return _EXACT_SLIDER
    import ipywidgets
    from traitlets import CFloat

    def counts(x, widget):
        return int(round(float(x) / widget.unit))

    def from_counts(k, widget):
        return round(int(k) * widget.unit, 12)

    class ExactSlider(ipywidgets.IntSlider):
        r"""A slider whose value in the kernel is exact; the browser shows it in whole steps.

        In the kernel ``value``, ``min``, ``max`` and ``step`` are floats in the explorer's
        unit (degrees, or t), and ``value`` is exactly what was set (35.26438968 for Example
        2's axis with a 1-degree step). The browser's slider is an integer slider counting
        ``unit``\ s: it is sent the nearest whole count, which it keeps as it is.

        A browser slider holding a float value (FloatSlider) snaps any value it is given to its
        step grid, with float round-off (48 became 47.99999999999997 when its range changed),
        and sends the result back as if the student had moved it. That echo arrived after the
        next cells had set other values and undid them (notebook 10 showed 174, 48, -96 after
        a cell had set 60, 45, -75). An integer slider's grid is exact, and the kernel never
        sends it an off-grid value, so it has nothing to send back.
        """

        unit = 1.0
        # echo_update=False: ipywidgets 8 answers every value the browser sends with an
        # "echo_update" message carrying the same value back, before the explorer's callback
        # runs. Echoes keep a second browser window on the same kernel in step (its slider
        # handle; the picture and readouts reach every window anyway) and let a window drop
        # stale values; the window that moved the slider needs none, and each message costs
        # the kernel up to about 0.5 ms. Values set in the kernel are sent as usual.
        value = CFloat(0.0).tag(sync=True, to_json=counts, from_json=from_counts, echo_update=False)
        min = CFloat(0.0).tag(sync=True, to_json=counts, from_json=from_counts)
        max = CFloat(100.0).tag(sync=True, to_json=counts, from_json=from_counts)
        step = CFloat(1.0).tag(sync=True, to_json=counts, from_json=from_counts)

        def __init__(self, unit=1.0, **kwargs):
            self.unit = float(unit)
            super().__init__(**kwargs)

    _EXACT_SLIDER = ExactSlider
    return ExactSlider


def _value_text(value, digits=4):
    """A slider value with up to ``digits`` decimals, trailing zeros dropped: 35.2644, 90."""
    s = f"{float(value):.{digits}f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


_fmt = format_number  # the course's one number formatter (4 decimals, no -0)


class PlainControl:
    """A stand-in for an ipywidgets control, used under the grader (no widgets at all).

    It has ``.value`` (clipped to ``[min, max]`` or checked against ``options`` like the real
    widget), ``.min``, ``.max``, ``.step``, ``.options``, ``.description`` and
    ``.observe(handler, names="value")``; setting ``.value`` calls the handlers with a change
    dict, as traitlets does.

    Example
    -------
    >>> s = PlainControl(0.0, min=-180.0, max=180.0)
    >>> s.value = 500
    >>> s.value
    180.0
    """

    def __init__(self, value, min=None, max=None, step=None, options=None, description=""):
        self._handlers = []
        self.min = min
        self.max = max
        self.step = step
        self.options = tuple(options) if options is not None else None
        self.description = description
        self._value = self._check(value)

    def _check(self, value):
        if self.options is not None:
            if value not in self.options:
                raise ValueError(f"value must be one of {self.options}, got {value!r}")
            return value
        value = float(value)
        if not math.isfinite(value):
            raise ValueError(f"value must be finite, got {value!r}")
        if self.min is not None:
            value = max(value, float(self.min))
        if self.max is not None:
            value = min(value, float(self.max))
        return value

    @property
    def value(self):
        return self._value

    @value.setter
    def value(self, value):
        new = self._check(value)
        old = self._value
        self._value = new
        if new != old:
            change = {"name": "value", "old": old, "new": new, "owner": self, "type": "change"}
            for h in list(self._handlers):
                h(change)

    def observe(self, handler, names="value"):
        if names not in ("value", ["value"], ("value",)):
            raise ValueError(f"PlainControl only reports 'value' changes, got names={names!r}")
        self._handlers.append(handler)

    def __repr__(self):
        return f"PlainControl(description={self.description!r}, value={self._value!r})"


class _Readout:
    """A readout of the canvas picture widget: its CSS classes and HTML (not a widget itself:
    the picture widget shows every readout, and sends them with the picture)."""

    __slots__ = ("classes", "value")

    def __init__(self, classes, value=""):
        self.classes = classes
        self.value = value

    def __repr__(self):
        return f"_Readout({self.classes!r}, {self.value[:40]!r})"


#: The explorers with a widget, by the model id of their root box (for the browser tests).
_BY_MODEL_ID = weakref.WeakValueDictionary()


def _reference_png(model_id):
    """A complete render of the explorer whose root box has ``model_id``, base64 PNG.

    Used by the browser tests to compare what the browser shows with what the kernel would draw
    from scratch for the same state (``savefig``, independent of the path that sends pictures).
    """
    ex = _BY_MODEL_ID[model_id]
    buf = io.BytesIO()
    ex.figure.savefig(buf, format="png", dpi=ex.figure.dpi, facecolor="white")
    return base64.b64encode(buf.getvalue()).decode("ascii")


class _Explorer:
    """Shared machinery: figure, rendering, slider wiring, error area, display."""

    kind = ""
    figsize = (4.8, 4.8)

    def __init__(self, render=None):
        self.static = _cells.grading()
        if render is None:
            render = _default_render() if not self.static else "none"
        if render not in ("canvas", "ipympl", "image", "none"):
            raise ValueError(
                f"render must be None, 'canvas', 'ipympl', 'image' or 'none', got {render!r}"
            )
        if render == "canvas" and _picture_class() is None:
            raise ValueError("render='canvas' needs the anywidget package (pip install anywidget)")
        if render == "ipympl" and not ipympl_active():
            raise ValueError("render='ipympl' needs the ipympl backend (%matplotlib widget)")
        self.render = "none" if self.static else render
        self._holding = False
        self._held = None  # HTML readouts held back during update() (sent after the picture)
        self.error = None
        self._error = None
        self._image = None
        self._picture = None
        self.widget = None
        if self.static:
            self._w = None
        else:
            import ipywidgets

            self._w = ipywidgets
        if self.render == "ipympl":
            with plt.ioff():
                self.figure = plt.figure(figsize=self.figsize)
            canvas = self.figure.canvas
            canvas.header_visible = False
            canvas.footer_visible = False
            canvas.resizable = False
            canvas.toolbar_position = "right"  # on hover, beside the picture, not over Z_A
            _setup_ipympl_canvas(canvas)
        else:
            self.figure = _plot.new_figure(self.figsize, pyplot=False)
        self._dpi = self.figure.dpi  # per CSS pixel; the canvas renders ratio times as many
        self.sliders = []
        self._value_labels = []

    # ---- controls -----------------------------------------------------------------------
    def _slider(self, i, value, vmin, vmax, step, description, readout_format=".0f"):
        if self._w is None:
            s = PlainControl(value, min=vmin, max=vmax, step=step, description=description)
        else:
            # The same description width and track length in every explorer: a drag of one
            # pixel is the same angle everywhere (360 degrees over 300 px: 1.2 degrees/px).
            s = _exact_slider_class()(
                unit=step,
                value=value,
                min=vmin,
                max=vmax,
                step=step,
                description=description,
                continuous_update=True,
                readout=False,
                style={"description_width": f"{SLIDER_DESCRIPTION_PX}px"},
                layout=self._w.Layout(width=f"{SLIDER_DESCRIPTION_PX + SLIDER_TRACK_PX}px"),
            )
            s.add_class("course-slider")
            s.add_class(f"course-slider-{i}")
            label = self._w.HTML(layout=self._w.Layout(width="90px"))
            label.add_class("course-slider-value")
            label.add_class(f"course-slider-value-{i}")
            self._value_labels.append(label)
        s.observe(self._on_change, names="value")
        return s

    def _show_values(self):
        """The sliders' exact values in their readouts (the browser's own one would round)."""
        unit = getattr(self, "_unit", "°")
        for s, label in zip(self.sliders, self._value_labels, strict=False):
            attrs = " ".join(
                f'data-{k}="{float(getattr(s, k))!r}"' for k in ("value", "min", "max", "step")
            )
            self._set_html(label, f"<span {attrs}>{_value_text(s.value)}{unit}</span>")

    def _html(self, css_class, value=""):
        """A readout: with the canvas picture a :class:`_Readout` that the picture widget shows
        (sent with the picture, in one message), else an ``ipywidgets.HTML``."""
        if self._w is None:
            return None
        if self.render == "canvas":
            return _Readout(css_class, value)
        h = self._w.HTML(value=value)
        h.add_class(css_class)
        return h

    def _set_html(self, widget, value):
        if widget is None:
            return
        if isinstance(widget, _Readout):
            if widget.value != value:
                widget.value = value
                if self._held is None:  # outside update(): show it now
                    self._publish(picture=False)
            return
        held = getattr(self, "_held", None)
        if held is not None:  # during update(): sent after the picture
            if widget.value != value or widget in held:
                held[widget] = value
        elif widget.value != value:
            widget.value = value

    # ---- updating -----------------------------------------------------------------------
    def _on_change(self, change=None):
        if not self._holding:
            self._guarded(self.update)

    def _guarded(self, action):
        """Run a callback; show its traceback in the error area instead of losing it."""
        if self.static:  # no widgets: a notebook cell set the value, let errors surface there
            action()
            return
        try:
            action()
        except Exception:
            self._show_error(traceback.format_exc())

    def _show_error(self, text):
        self.error = text
        if self._error is not None:
            self._error.value = (
                '<pre style="color:#b00020;white-space:pre-wrap;font-size:11px">'
                f"Error in the explorer's update:\n{html.escape(text)}</pre>"
            )

    def _clear_error(self):
        self.error = None
        if self._error is not None and self._error.value:
            self._error.value = ""

    def update(self):
        """Recompute from the current slider values, move the artists, redraw.

        With the canvas picture, the picture and its readouts go out in one message; otherwise
        the new picture is sent before the new readouts (the browser handles the kernel's
        messages one after the other, so the readouts' HTML would hold the picture back). The
        sliders' value labels follow.
        """
        self._held = {}
        try:
            self._compute_and_move()
            self._show_values()
            self._clear_error()
            self._draw()
        finally:
            held, self._held = self._held, None
            if self.render == "canvas":  # readouts already sent with the picture are not resent
                self._publish(picture=False)
            for widget, value in held.items():
                if widget.value != value:
                    widget.value = value

    def _compute_and_move(self):
        raise NotImplementedError

    def _draw(self):
        """Redraw: only the moving artists over the saved background when that is still valid
        (:meth:`_blit`), else the whole figure; then send the picture (True if a new picture went
        to a canvas or Image widget)."""
        if self.render == "none":
            return
        canvas = self.figure.canvas
        blitted = self._blit(canvas)
        if self.render == "ipympl":
            if blitted:
                canvas._png_is_old = True
                canvas.manager.refresh_all()  # sends the complete picture (see above)
            else:
                # At once: draw_idle() would cost a round trip to the browser. Before the
                # browser side has started this stores the picture as the canvas' data URL.
                canvas.draw()
        else:
            if not blitted:
                canvas.draw()
            return self._publish()

    def _publish(self, picture=True):
        """Send the canvas' current pixels as a complete PNG (unless ``picture`` is False) and,
        with the canvas picture, the readouts' HTML in the same message. True if a new picture
        was sent."""
        if self.render == "canvas":
            if self._picture is None:
                return False
            sent = False
            with self._picture.hold_sync():  # one message for picture and readouts
                if picture:
                    png = _png_fast(self.figure.canvas.buffer_rgba())
                    if png != self._picture.png:
                        self._picture.png = png
                        sent = True
                self._picture.readouts = [r.value for r in self._readouts]
            return sent
        if not picture or self._image is None:
            return False
        png = _png_fast(self.figure.canvas.buffer_rgba())
        if self._image.value == png:
            return False
        self._image.value = png
        return True

    # ---- the canvas picture: the browser's pixel ratio, the mouse -------------------------
    def _on_ratio(self, change):
        """Render at the browser's device pixel ratio (sharp on HiDPI screens)."""
        ratio = float(change["new"])
        if not (math.isfinite(ratio) and 0.25 <= ratio <= 8):
            return
        self._guarded(lambda: self._redraw_at(self._dpi * ratio))

    def _redraw_at(self, dpi):
        if self.figure.dpi != dpi:
            self.figure.set_dpi(dpi)
            self._draw()  # a new size: a full draw

    def _on_pointer(self, kind, x, y):
        """A pointer event on the picture, handed to matplotlib (a 3-D axes turns with it);
        True if a new picture was sent."""
        from ._picture import mouse_event

        try:
            mouse_event(self.figure, kind, x, y, self._picture.width)
            if self._blit_key() == self._background_key:
                return False  # the camera did not move (a press, a click outside the axes)
            self._clear_error()
            return bool(self._draw())  # a new camera: a full draw saves its background
        except Exception:
            self._show_error(traceback.format_exc())
            return False

    # ---- blitting: a saved background, the moving artists drawn over it ------------------
    def _moving_artists(self):
        """The artists an update moves: in a dice axes everything but the view box (panes and
        X_A, Y_A, Z_A labels), in a 2-D axes the ones the explorer lists in ``_moving_2d``."""
        out = []
        listed = getattr(self, "_moving_2d", ())
        for ax in self.figure.axes:
            children = getattr(ax, "_children", None)
            if children is None:
                children = [*ax.collections, *ax.lines, *ax.texts, *ax.patches]
            box = getattr(ax, "course_box", None)
            if box is not None:
                fixed = {id(box), *(id(t) for t in box.labels)}
                out += [a for a in children if id(a) not in fixed]
            else:
                out += [a for a in listed if a.axes is ax]
        return out

    def _blit_key(self):
        """What the saved background depends on; also marks new moving artists animated."""
        moving = self._moving_artists()
        for a in moving:
            if not a.get_animated():
                a.set_animated(True)  # left out of a full draw; drawn by _draw_moving
        cameras = tuple(
            (float(ax.elev), float(ax.azim), float(getattr(ax, "roll", 0.0)))
            for ax in self.figure.axes
            if hasattr(ax, "elev")
        )
        size = tuple(self.figure.get_size_inches()) + (self.figure.dpi,)
        return tuple(id(a) for a in moving), cameras, size

    def _draw_moving(self, renderer):
        by_axes = {}
        for a in self._moving_artists():
            by_axes.setdefault(id(a.axes), []).append(a)
        for ax in self.figure.axes:
            moving = sorted(by_axes.get(id(ax), ()), key=lambda a: a.get_zorder())
            if not moving:
                continue
            # Every collection's draw freezes the axes' data transform (twice, in matplotlib
            # 3.11): the same matrices for all of them while this axes is drawn, so freeze once.
            data = ax.transData
            data.frozen = _constant(data.frozen())
            try:
                for a in moving:
                    if not a.get_visible():
                        continue
                    project = getattr(a, "do_3d_projection", None)
                    if project is not None:
                        project()
                    if isinstance(a, LineCollection) and not a.get_paths():
                        continue  # no pieces (say, nothing hidden): it would draw nothing
                    a.draw(renderer)
            finally:
                del data.frozen

    def _on_full_draw(self, event):
        """After a full draw (which leaves out the animated artists): keep the background,
        then draw the moving artists, so that the picture is complete."""
        canvas = self.figure.canvas
        if canvas.is_saving():  # savefig draws the animated artists itself
            return
        self._background = canvas.copy_from_bbox(self.figure.bbox)
        self._draw_moving(event.renderer)

    def _blit(self, canvas):
        """Restore the background and draw the moving artists; False if a full draw is needed
        (no background yet, artists added, the camera turned with the mouse, a new size)."""
        key = self._blit_key()
        if self._background is None or key != self._background_key:
            self._background_key = key
            self._background = None
            return False
        canvas.restore_region(self._background)
        self._draw_moving(canvas.get_renderer())
        return True

    def _setup_blit(self):
        self._background = None
        self._background_key = None
        if self.render != "none":
            self._blit_key()  # marks the moving artists animated
            self.figure.canvas.mpl_connect("draw_event", self._on_full_draw)

    def _png(self, caption=False):
        """The figure as PNG bytes; with ``caption`` the numbers are written into the title."""
        title = getattr(self, "_title", None)
        show = caption and title is not None and not self._captioned
        if show:
            title.set_text(self.caption)
        hidpi = self.figure.dpi != self._dpi  # rendered for a HiDPI browser: the thumbnail is not
        try:
            buf = io.BytesIO()
            if hidpi:
                self.figure.canvas.print_figure(buf, format="png", dpi=self._dpi)
            else:
                self.figure.canvas.print_png(buf)
        finally:
            if show:
                title.set_text("")
            if show or hidpi:
                self._background = None  # saved with the caption in it, or at another size
        return buf.getvalue()

    def _set_caption(self, text):
        """Remember the caption; draw it in the figure only where no readouts are shown."""
        self.caption = text
        if self._captioned:
            self._title.set_text(text)

    @property
    def _captioned(self):
        # Interactive explorers show the numbers in HTML readouts beside the picture; every
        # text in the figure costs render time, so the title is only filled in for static
        # pictures (grader) and for the PNG thumbnail.
        return self.static

    # ---- layout -------------------------------------------------------------------------
    def _build_layout(self, controls, readouts):
        """Root box: controls on top, picture and readouts side by side, the error area."""
        self._background = None
        self._background_key = None
        if self._w is None:
            self._error = None
            self.widget = None
            self._image = None
            return
        w = self._w
        self._error = w.HTML()
        self._error.add_class("course-error")
        self._show_values()
        self._setup_blit()
        if self.render == "canvas":
            width, height = (int(round(v * self._dpi)) for v in self.figure.get_size_inches())
            self.figure.canvas.draw()  # saves the background (see _on_full_draw) ...
            self._background_key = self._blit_key()  # ... which holds for this state
            self._readouts = list(readouts)
            self._picture = _picture_class()(
                on_pointer=self._on_pointer,
                png=_png_fast(self.figure.canvas.buffer_rgba()),
                width=width,
                height=height,
                column_px=READOUT_PX,
                readout_classes=[r.classes for r in self._readouts],
                readouts=[r.value for r in self._readouts],
            )
            self._picture.observe(self._on_ratio, names="ratio")
            picture = self._picture
        elif self.render == "ipympl":
            picture = self.figure.canvas
            _start_picture(picture)
            # the picture's own width, not the row's: the readouts sit right next to it
            w_px = int(round(picture._size[0]))
            picture.layout = w.Layout(width=f"{w_px}px", flex="0 0 auto")
        else:
            width, height = (int(round(v * self.figure.dpi)) for v in self.figure.get_size_inches())
            self._image = w.Image(
                value=self._png(),
                format="png",
                layout=w.Layout(width=f"{width}px", height=f"{height}px"),
            )
            picture = self._image
        rows = []
        for c in controls:
            if c in self.sliders:
                c = w.HBox([c, self._value_labels[self.sliders.index(c)]])
            rows.append(c)
        # A readout column of fixed width beside the picture when the notebook is wide enough
        # (1920 px), below it otherwise (1280 px with the file browser open): nothing is cut off,
        # and the picture keeps its fixed size either way.
        if self.render == "canvas":  # the picture widget shows the readouts itself
            body = picture
        else:
            body = self._readout_row(picture, readouts)
        self.widget = w.VBox([w.VBox(rows), body, self._error])
        _BY_MODEL_ID[self.widget.model_id] = self
        self.widget.add_class("course-explorer")
        self.widget.add_class(f"course-{self.kind}-explorer")

    def _readout_row(self, picture, readouts):
        w = self._w
        right = w.VBox(
            readouts,
            layout=w.Layout(
                width=f"{READOUT_PX}px", min_width=f"{READOUT_PX}px", padding="0 0 0 12px"
            ),
        )
        right.add_class("course-readouts")
        return w.Box(
            [picture, right], layout=w.Layout(flex_flow="row wrap", align_items="flex-start")
        )

    # ---- display ------------------------------------------------------------------------
    def _repr_mimebundle_(self, include=None, exclude=None, **kwargs):
        png = base64.b64encode(self._png(caption=True)).decode("ascii")
        bundle = {"text/plain": self._text(), "image/png": png}
        if self.widget is not None:
            wb = self.widget._repr_mimebundle_(include=include, exclude=exclude, **kwargs)
            if isinstance(wb, tuple):
                wb = wb[0]
            bundle.update({k: v for k, v in (wb or {}).items() if k != "text/plain"})
        return bundle

    def _text(self):
        rows = _plot.format_matrix(self.matrix)
        lines = [f"{type(self).__name__}: A_B[R] ="] + ["  [" + "  ".join(r) + "]" for r in rows]
        return "\n".join(lines)

    def __repr__(self):
        return self._text()


# ============================================================================================
# Euler angles


def _canonical_sequence(sequence):
    """The library's check of a sequence ("X-Y-Z" -> "XYZ"); same errors as everywhere."""
    return "".join("XYZ"[i] for i in check_sequence(sequence))


def _is_classical(sequence):
    s = sequence.replace("-", "")
    return s[0] == s[2]


class EulerExplorer(_Explorer):
    r"""Three Euler angles, a sequence and a frame; the die, its frames, the matrix, the inverse.

    Lecture topics: T14-T22. The matrix is :func:`course_lib.matrix_from_euler` of the slider
    angles, and both sets of angles recovered from it by
    ``euler_from_matrix(R, sequence, frame, both=True)`` are shown (degrees, 4 decimals). When
    the middle angle reaches the singularity (:func:`course_lib.is_gimbal_lock`) the explorer
    shows "GIMBAL LOCK" instead of printing a warning.

    Attributes
    ----------
    sliders : list of 3 sliders (degrees)
    sequence, frame : str (settable)
    matrix : ndarray (3, 3)
    solutions : ndarray (2, 3), radians
    gimbal_lock : bool
    figure, widget, scene
    """

    kind = "euler"

    def __init__(self, sequence="XYZ", frame="body", angles=(0.0, 0.0, 0.0), render=None):
        seq = _canonical_sequence(sequence)
        check_frame(frame)
        a = np.asarray(angles, dtype=float)
        if a.shape != (3,) or not np.isfinite(a).all():
            raise ValueError(f"angles must be three finite angles in degrees, got {angles!r}")
        super().__init__(render)
        lo, hi = _CLASSICAL_MIDDLE if _is_classical(seq) else _TAIT_BRYAN_MIDDLE
        names = self._slider_names(seq)
        self.sliders = [
            self._slider(0, a[0], -180.0, 180.0, 1.0, names[0]),
            self._slider(1, float(np.clip(a[1], lo, hi)), lo, hi, 1.0, names[1]),
            self._slider(2, a[2], -180.0, 180.0, 1.0, names[2]),
        ]
        if self._w is None:
            self._sequence = PlainControl(seq, options=SEQUENCES, description="sequence")
            self._frame = PlainControl(frame, options=("body", "space"), description="frame")
        else:
            self._sequence = self._w.Dropdown(
                options=list(SEQUENCES),
                value=seq,
                description="sequence",
                layout=self._w.Layout(width="180px"),
            )
            self._frame = self._w.ToggleButtons(
                options=["body", "space"],
                value=frame,
                description="frame",
                style={"button_width": "70px", "description_width": "50px"},
                # ipywidgets 8.1 lays the description out as a block above the buttons: a flex
                # row keeps "frame" beside them
                layout=self._w.Layout(
                    width="300px", flex="0 0 300px", display="flex", align_items="center"
                ),
            )
            self._sequence.add_class("course-sequence")
            self._frame.add_class("course-frame")
        self._sequence.observe(self._on_sequence, names="value")
        self._frame.observe(self._on_change, names="value")

        ax = _plot.dice_axes(fig=self.figure)
        self.figure.subplots_adjust(left=0.0, right=1.0, bottom=0.0, top=0.95)
        self.scene = _plot.DiceScene(ax)
        self._title = self.figure.suptitle("", fontsize=10, y=0.985)

        self._formula = self._html("course-formula")
        self._matrix_html = self._html("course-matrix")
        self._solutions_html = self._html("course-solutions")
        self._lock_html = self._html("course-gimbal-lock")
        self._compute_and_move()
        if self._w is not None:
            controls = [
                self.sliders[0],
                self.sliders[1],
                self.sliders[2],
                self._w.HBox([self._sequence, self._frame]),
            ]
            readouts = [self._formula, self._matrix_html, self._solutions_html, self._lock_html]
        else:
            controls = readouts = []
        self._build_layout(controls, readouts)

    @staticmethod
    def _slider_names(seq):
        return [f"θ{i + 1} about {seq[i]} (°)" for i in range(3)]

    # properties
    @property
    def sequence(self):
        """The Euler-angle sequence, e.g. ``"XYZ"`` (settable)."""
        return self._sequence.value

    @sequence.setter
    def sequence(self, value):
        self._sequence.value = _canonical_sequence(value)

    @property
    def frame(self):
        """``"body"`` or ``"space"`` (settable)."""
        return self._frame.value

    @frame.setter
    def frame(self, value):
        self._frame.value = check_frame(value)

    @property
    def angles(self):
        """The slider angles in radians, shape (3,)."""
        return np.radians([s.value for s in self.sliders])

    def _on_sequence(self, change):
        self._guarded(self._adapt_to_sequence)

    def _adapt_to_sequence(self):
        """Adapt the middle slider's range to the new sequence, keeping the values valid."""
        seq = self.sequence
        mid = self.sliders[1]
        self._holding = True
        try:
            if _is_classical(seq) and mid.min < 0:
                mid.max = _CLASSICAL_MIDDLE[1]
                mid.value = abs(mid.value)
                mid.min = _CLASSICAL_MIDDLE[0]
            elif not _is_classical(seq) and mid.min >= 0:
                mid.min = _TAIT_BRYAN_MIDDLE[0]
                mid.value = float(np.clip(mid.value, *_TAIT_BRYAN_MIDDLE))
                mid.max = _TAIT_BRYAN_MIDDLE[1]
            for s, name in zip(self.sliders, self._slider_names(seq), strict=True):
                s.description = name
        finally:
            self._holding = False
        self.update()

    def _compute_and_move(self):
        seq, frame = self.sequence, self.frame
        deg = [s.value for s in self.sliders]
        R = matrix_from_euler(deg, seq, frame, degrees=True)
        lock = bool(is_gimbal_lock(R, seq, frame))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", GimbalLockWarning)
            sol = euler_from_matrix(R, seq, frame, both=True)
        self.matrix = R
        self.solutions = np.asarray(sol)
        self.gimbal_lock = lock
        self.scene.update(R)
        _plot.merge_coincident_labels(self.scene)
        name = "-".join(seq)
        self._set_caption(
            f"{frame}-fixed {name}  ({deg[0]:.0f}°, {deg[1]:.0f}°, {deg[2]:.0f}°)"
            + ("   GIMBAL LOCK" if lock else "")
        )
        if self._w is None:
            return
        a, b, c = seq
        if frame == "body":
            formula = f"R = R<sub>{a}</sub>(θ1) R<sub>{b}</sub>(θ2) R<sub>{c}</sub>(θ3)"
            note = "about the moving axes: post-multiply"
        else:
            formula = f"R = R<sub>{c}</sub>(θ3) R<sub>{b}</sub>(θ2) R<sub>{a}</sub>(θ1)"
            note = "about the fixed axes of {A}: pre-multiply"
        self._set_html(
            self._formula, f"<div><b>{frame}-fixed {name}</b>: {formula}<br><i>{note}</i></div>"
        )
        self._set_html(self._matrix_html, matrix_html(R))
        deg_sol = np.degrees(self.solutions)
        rows = "".join(
            f"<tr><td>{label}</td>"
            + "".join(f'<td style="text-align:right;padding:0 6px">{_fmt(v)}</td>' for v in r)
            + "</tr>"
            for label, r in zip(("solution 1", "solution 2"), deg_sol, strict=True)
        )
        # The note and the mark are always there, hidden when there is no gimbal lock: their
        # space is reserved, so the layout does not move when the lock comes and goes.
        shown = "visible" if lock else "hidden"
        zero = "θ1 = 0" if _is_classical(seq) else "θ3 = 0"
        extra = (
            f'<div style="visibility:{shown}"><i>θ1 and θ3 turn about the same line: only '
            f"their sum or difference is determined; the library returns the lecture's "
            f"choice {zero}.</i></div>"
        )
        self._set_html(
            self._solutions_html,
            "<div>angles recovered from R (degrees):</div>"
            '<table style="font-family:monospace"><tr><th></th><th>θ1</th><th>θ2</th>'
            f"<th>θ3</th></tr>{rows}</table>{extra}",
        )
        self._set_html(
            self._lock_html,
            f'<b style="color:#c00000;font-size:16px;visibility:{shown}">GIMBAL LOCK</b>',
        )


def euler_explorer(sequence="XYZ", frame="body", angles=(0.0, 0.0, 0.0), render=None):
    r"""Explore Euler angles: three sliders, the 12 sequences, body- or space-fixed.

    Lecture topics: Euler angles (T14-T22), gimbal lock (T17, T20). Shows the die and its
    frames, :math:`{}^A_B[R]` to 4 decimals, both Euler solutions recovered from the matrix, and
    "GIMBAL LOCK" when the middle angle reaches the singularity (:math:`\pm 90^\circ` for three
    distinct axes, :math:`0^\circ` or :math:`180^\circ` for two).

    Parameters
    ----------
    sequence : str
        One of the 12 sequences (``"XYZ"``, ``"ZYZ"``, ... ; dashes allowed).
    frame : {"body", "space"}
    angles : three floats
        Initial slider values in **degrees**.
    render : {None, "image", "none"}
        None chooses ipympl when it is the backend, else a PNG in an Image widget. "none" only
        moves the artists (the caller draws; used by the benchmark).

    Returns
    -------
    EulerExplorer

    Example
    -------
    >>> ex = euler_explorer("ZYZ")
    >>> ex.sliders[1].value = 0
    >>> ex.gimbal_lock
    True
    """
    return EulerExplorer(sequence, frame, angles, render)


# ============================================================================================
# axis-angle

#: The point Q rotated to Q' in the axis-angle explorer (outside the die: |Q| > sqrt(3)/2).
Q_POINT = np.array([0.25, 0.95, 0.55])


class AxisAngleExplorer(_Explorer):
    r"""An axis (polar and azimuth angles) and an angle φ; the axis through the die, the
    eigenvalues :math:`1, e^{\pm i\phi}` and a point Q rotated to Q' by Rodrigues' formula.

    Sliders (degrees): ``sliders[0]`` the axis' polar angle from :math:`Z_A` (0..180),
    ``sliders[1]`` its azimuth from :math:`X_A` (-180..180), ``sliders[2]`` the angle φ
    (-180..180). The default is the lecture's Example 2: 90° about :math:`(-1,-1,2)/\sqrt6`.

    Attributes
    ----------
    axis : ndarray (3,), unit
    angle : float, radians
    matrix : ndarray (3, 3)
    eigenvalues : ndarray (3,), complex: 1, e^{iφ}, e^{-iφ} (computed from the matrix)
    q, q_rotated : ndarray (3,): Q and Q' = rotate_vector(Q, k, φ)
    """

    kind = "axis-angle"
    figsize = (6.4, 4.8)

    def __init__(self, axis=(-1.0, -1.0, 2.0), angle=90.0, render=None):
        k = np.asarray(axis, dtype=float)
        if k.shape != (3,) or not np.isfinite(k).all() or not np.any(k):
            raise ValueError(f"axis must be a finite non-zero 3-vector, got {axis!r}")
        k = k / np.linalg.norm(k)
        _, polar, azim = spherical_from_cartesian(k, degrees=True)
        super().__init__(render)
        self.sliders = [
            self._slider(0, polar, 0.0, 180.0, 1.0, "axis polar angle from Z_A (°)", ".1f"),
            self._slider(1, azim, -180.0, 180.0, 1.0, "axis azimuth from X_A (°)", ".1f"),
            self._slider(2, float(angle), -180.0, 180.0, 1.0, "rotation angle φ (°)", ".1f"),
        ]
        fig = self.figure
        ax = _plot.dice_axes(fig=fig, rect=(0.0, 0.0, 0.75, 0.95))
        self.scene = _plot.DiceScene(ax)
        self.axis_line = _plot.AxisArtist(ax, dice=self.scene.dice)
        self.points = _plot.PointArtist(
            ax, ["Q", "Q'"], ["#7a3db8", "#e07b00"], dice=self.scene.dice
        )
        # eigenvalues on the unit circle
        eax = fig.add_axes((0.70, 0.06, 0.22, 0.30))  # clear of the toolbar (right edge)
        t = np.linspace(0, 2 * np.pi, 121)
        eax.plot(np.cos(t), np.sin(t), color="#999999", lw=0.8)
        eax.plot([-1.25, 1.25, np.nan, 0, 0], [0, 0, np.nan, -1.25, 1.25], color="#cccccc", lw=0.6)
        (self._eig_markers,) = eax.plot([1, 0, 0], [0, 1, -1], "o", color="#7a3db8", ms=6)
        eax.set_xlim(-1.3, 1.3)
        eax.set_ylim(-1.3, 1.3)
        eax.set_aspect("equal")
        eax.set_axis_off()
        eax.text(0, 1.32, r"eigenvalues $1, e^{\pm i\phi}$", ha="center", va="bottom", fontsize=9)
        self.eigen_ax = eax
        self._moving_2d = [self._eig_markers]
        self._title = fig.suptitle("", fontsize=10, y=0.985)

        self._axis_html = self._html("course-axis")
        self._matrix_html = self._html("course-matrix")
        self._eig_html = self._html("course-eigenvalues")
        self._q_html = self._html("course-rodrigues")
        self._compute_and_move()
        if self._w is not None:
            readouts = [self._axis_html, self._matrix_html, self._eig_html, self._q_html]
            self._build_layout(list(self.sliders), readouts)
        else:
            self._build_layout([], [])

    def _compute_and_move(self):
        polar, azim, phi_deg = (s.value for s in self.sliders)
        k = cartesian_from_spherical([1.0, polar, azim], degrees=True)
        phi = math.radians(phi_deg)
        R = matrix_from_axis_angle(k, phi_deg, degrees=True)
        arc = rotate_vector(Q_POINT, k, np.linspace(0.0, phi_deg, 41), degrees=True)
        q_rot = arc[-1].copy()  # Q' = rotate_vector(Q, k, phi): the arc's last point, phi itself
        ev = np.linalg.eigvals(R)
        # order: the real eigenvalue 1 first, then e^{+i phi}, e^{-i phi}
        i1 = int(np.argmin(np.abs(ev - 1.0)))
        rest = [ev[j] for j in range(3) if j != i1]
        rest.sort(key=lambda z: -z.imag * (1 if math.sin(phi) >= 0 else -1))
        self.axis = k
        self.angle = phi
        self.matrix = R
        self.eigenvalues = np.array([ev[i1], *rest])
        self.q = Q_POINT.copy()
        self.q_rotated = q_rot
        self.scene.update(R)
        _plot.merge_coincident_labels(self.scene)
        self.axis_line.update(k)  # hidden by the scene's die, at R
        self.points.update(np.array([Q_POINT, q_rot]), path=arc)
        self._eig_markers.set_data(self.eigenvalues.real, self.eigenvalues.imag)
        self._set_caption(f"φ = {phi_deg:.1f}° about k = ({k[0]:.3f}, {k[1]:.3f}, {k[2]:.3f})")
        if self._w is None:
            return
        self._set_html(
            self._axis_html,
            f"<div>k̂ = ({_fmt(k[0])}, {_fmt(k[1])}, {_fmt(k[2])}), φ = {_fmt(phi_deg, 2)}°</div>",
        )
        self._set_html(self._matrix_html, matrix_html(R))
        lam = self.eigenvalues
        self._set_html(
            self._eig_html,
            "<div>eigenvalues of R (computed): "
            f"λ<sub>1</sub> = {_fmt(lam[0].real)}, "
            f"λ<sub>2,3</sub> = {_fmt(lam[1].real)} ± {_fmt(abs(lam[1].imag))}i<br>"
            "expected: 1 and cos φ ± i sin φ = e<sup>±iφ</sup></div>",
        )
        self._set_html(
            self._q_html,
            "<div>Rodrigues: Q' = Q cos φ + (k̂ × Q) sin φ + (1 − cos φ)(k̂·Q) k̂<br>"
            f"Q = ({', '.join(_fmt(v, 3) for v in Q_POINT)}) → "
            f"Q' = ({', '.join(_fmt(v, 3) for v in q_rot)})</div>",
        )


def axis_angle_explorer(axis=(-1.0, -1.0, 2.0), angle=90.0, render=None):
    r"""Explore the axis-angle form: the axis through the die, φ, eigenvalues and Rodrigues.

    Lecture topics: eigenvalues :math:`1, e^{\pm i\phi}` (T8), the rotation axis (T9),
    Rodrigues' formula (T10) and the (k, φ) matrix (T11). The default is Example 2, 90° about
    :math:`(-1, -1, 2)/\sqrt6`.

    Parameters
    ----------
    axis : 3 floats
        Initial axis (normalised; it sets the polar and azimuth sliders).
    angle : float
        Initial φ in **degrees**.
    render : {None, "image", "none"}

    Returns
    -------
    AxisAngleExplorer

    Example
    -------
    >>> ex = axis_angle_explorer()
    >>> from course_lib.lecture import EXAMPLE2_SLIDE
    >>> bool(np.allclose(ex.matrix, EXAMPLE2_SLIDE, atol=5e-5))
    True
    """
    return AxisAngleExplorer(axis, angle, render)


# ============================================================================================
# quaternions


class QuaternionExplorer(_Explorer):
    r"""Slerp between two orientations with a t slider; the Euler parameters shown live.

    Lecture topics: Euler parameters (T25) and quaternions (T26): the lecture's video of the
    quaternion elements changing while the die turns. The die turns about a fixed axis from
    ``q0`` (t = 0) to ``q1`` (t = 1), :math:`q(t) =` :func:`course_lib.slerp`; a plot shows
    the four components against t with a marker at the current t, and :math:`|q(t)| = 1`.

    Attributes
    ----------
    sliders : [t slider] (0..1)
    quaternion : ndarray (4,), the current Euler parameters (e0 >= 0)
    q0, q1 : ndarray (4,) (settable)
    matrix : ndarray (3, 3)
    """

    kind = "quaternion"
    figsize = (7.6, 3.8)
    _unit = ""
    _T = np.linspace(0.0, 1.0, 101)

    def __init__(self, q0=(1.0, 0.0, 0.0, 0.0), q1=EXAMPLE2_QUATERNION, t=0.0, render=None):
        self._q0 = _unit_quaternion(q0, "q0")
        self._q1 = _unit_quaternion(q1, "q1")
        super().__init__(render)
        self.sliders = [self._slider(0, float(t), 0.0, 1.0, 0.01, "t", ".2f")]
        fig = self.figure
        ax = _plot.dice_axes(fig=fig, rect=(0.0, 0.0, 0.5, 0.93))
        self.scene = _plot.DiceScene(ax)
        self.axis_line = _plot.AxisArtist(ax, linewidth=1.6, dice=self.scene.dice)
        cax = fig.add_axes((0.56, 0.13, 0.34, 0.72))  # room for the toolbar at the right

        colours = ("#222222", "#d62728", "#2ca02c", "#1f3fbf")
        # the four curves in one collection (e2 dashed: it can lie on top of e1), the four
        # markers in one scatter: fewer artists to redraw
        self._curves = LineCollection(
            [np.zeros((2, 2))] * 4,
            colors=colours,
            linewidths=1.6,
            linestyles=["-", "-", (0, (4, 2)), "-"],
        )
        cax.add_collection(self._curves)
        self._curve_labels = [
            cax.text(1.02, 0.0, f"$e_{i}$", color=c, fontsize=10, va="center", clip_on=False)
            for i, c in enumerate(colours)
        ]
        (self._norm_line,) = cax.plot([], [], ":", color="#888888", lw=1.4)
        cax.text(0.02, 0.97, "$|q(t)|$", color="#666666", fontsize=9, va="top")
        (self._tline,) = cax.plot([0.0, 0.0], [-1.1, 1.15], color="#aaaaaa", lw=1.0)
        self._markers = cax.scatter(np.zeros(4), np.zeros(4), s=36, c=colours, zorder=3)
        _plot.light_axes(
            cax,
            (0.0, 1.0),
            (-1.1, 1.15),
            xticks=(0.0, 1.0),
            yticks=(-1.0, 0.0, 1.0),
            xlabel="t",
            title="Euler parameters q(t)",
        )
        self.curve_ax = cax
        self._moving_2d = [self._markers, self._tline]
        self._title = fig.suptitle("", fontsize=10, y=0.985)
        self._quat_html = self._html("course-quaternion")
        self._matrix_html = self._html("course-matrix")
        self._set_curves()
        self._compute_and_move()
        if self._w is not None:
            self._build_layout(list(self.sliders), [self._quat_html, self._matrix_html])
        else:
            self._build_layout([], [])

    @property
    def q0(self):
        """Start orientation (Euler parameters); settable."""
        return self._q0.copy()

    @q0.setter
    def q0(self, value):
        self._q0 = _unit_quaternion(value, "q0")
        self._set_curves()
        self._background = None  # the curves are in the background
        self._on_change()

    @property
    def q1(self):
        """End orientation (Euler parameters); settable."""
        return self._q1.copy()

    @q1.setter
    def q1(self, value):
        self._q1 = _unit_quaternion(value, "q1")
        self._set_curves()
        self._background = None  # the curves are in the background
        self._on_change()

    @property
    def t(self):
        return float(self.sliders[0].value)

    def _set_curves(self):
        path = slerp(self._q0, self._q1, self._T)
        ends = path[-1].copy()
        order = np.argsort(ends)
        for a, b in zip(order[:-1], order[1:], strict=True):  # keep the end labels apart
            if ends[b] - ends[a] < 0.1:
                ends[b] = ends[a] + 0.1
        self._curves.set_segments([np.column_stack([self._T, path[:, i]]) for i in range(4)])
        for i in range(4):
            self._curve_labels[i].set_y(ends[i])
        self._norm_line.set_data(self._T, np.linalg.norm(path, axis=1))
        # the fixed axis of the turn, in {A}: the axis of q(1) q(0)^-1
        R0 = matrix_from_euler_parameters(self._q0)
        R1 = matrix_from_euler_parameters(path[-1])
        rel = R1 @ R0.T
        w = np.array([rel[2, 1] - rel[1, 2], rel[0, 2] - rel[2, 0], rel[1, 0] - rel[0, 1]])
        if np.linalg.norm(w) < 1e-9:
            # no turn (or a half turn): fall back to the vector part of the relative quaternion
            e = euler_parameters_from_matrix(rel)
            w = e[1:] if np.linalg.norm(e[1:]) > 1e-9 else np.array([0.0, 0.0, 1.0])
        self._turn_axis = w / np.linalg.norm(w)

    def _compute_and_move(self):
        t = self.t
        q = np.asarray(slerp(self._q0, self._q1, t), dtype=float)
        self.path_quaternion = q
        self.quaternion = -q if q[0] < 0 else q.copy()
        R = matrix_from_euler_parameters(q)
        self.matrix = R
        self.scene.update(R)
        _plot.merge_coincident_labels(self.scene)
        self.axis_line.update(self._turn_axis)  # hidden by the scene's die, at R
        self._markers.set_offsets(np.column_stack([np.full(4, t), q]))
        self._tline.set_xdata([t, t])
        n = float(np.linalg.norm(q))
        e = self.quaternion
        self._set_caption(
            f"t = {t:.2f}:  q = ({e[0]:.4f}, {e[1]:.4f}, {e[2]:.4f}, {e[3]:.4f}),  |q| = {n:.4f}"
        )
        if self._w is None:
            return
        turn = math.degrees(2 * math.atan2(math.hypot(e[1], e[2], e[3]), e[0]))  # exact near 0
        cells = "".join(
            f'<td data-index="{i}" style="text-align:right;padding:0 8px">{_fmt(v)}</td>'
            for i, v in enumerate(e)
        )
        self._set_html(
            self._quat_html,
            f"<div>t = {t:.2f}; Euler parameters (e<sub>0</sub> ≥ 0):</div>"
            '<table style="font-family:monospace"><tr><th>e<sub>0</sub></th><th>e<sub>1</sub>'
            "</th><th>e<sub>2</sub></th><th>e<sub>3</sub></th></tr>"
            f"<tr>{cells}</tr></table><div>|q| = {n:.4f}; "
            f"angle 2 atan2(|e|, e<sub>0</sub>) = {turn:.2f}°</div>",
        )
        self._set_html(self._matrix_html, matrix_html(R))


def _unit_quaternion(q, name):
    q = np.asarray(q, dtype=float)
    if q.shape != (4,) or not np.isfinite(q).all():
        raise ValueError(f"{name} must be 4 finite numbers (e0, e1, e2, e3), got {q!r}")
    n = float(np.linalg.norm(q))
    if abs(n - 1.0) > 1e-3:
        raise ValueError(f"{name} must be a unit quaternion, got |{name}| = {n:.6g}")
    return q / n


def quaternion_explorer(q0=(1.0, 0.0, 0.0, 0.0), q1=EXAMPLE2_QUATERNION, t=0.0, render=None):
    r"""Explore Euler parameters and slerp: a t slider turns the die from q0 to q1.

    Lecture topics: T25, T26. Defaults: from the identity to the Example 2 orientation,
    :math:`(1/\sqrt2, -1/(2\sqrt3), -1/(2\sqrt3), 1/\sqrt3)`, a 90° turn about the fixed axis
    :math:`(-1,-1,2)/\sqrt6`. The components of :math:`q(t)` are plotted against t, with
    :math:`|q(t)| = 1` all the way.

    Returns
    -------
    QuaternionExplorer

    Example
    -------
    >>> ex = quaternion_explorer()
    >>> ex.sliders[0].value = 1.0
    >>> ex.quaternion.round(5)
    array([ 0.70711, -0.28868, -0.28868,  0.57735])
    """
    return QuaternionExplorer(q0, q1, t, render)
