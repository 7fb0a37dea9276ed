"""The slider explorers, driven headlessly through their sliders.

Each test sets slider values as a notebook cell would (``explorer.sliders[0].value = 30``) and
checks ``.matrix`` and the readouts against the library; other tests check that the figure and
its artists are reused, the DOM hooks, error reporting, and the grader's widget-free mode.
"""

import base64
import math
import os
import warnings

import matplotlib

matplotlib.use("Agg")

import ipywidgets  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import course_lib  # noqa: E402
from course_lib import (  # noqa: E402
    GimbalLockWarning,
    euler_from_matrix,
    euler_parameters_from_matrix,
    is_gimbal_lock,
    matrix_from_axis_angle,
    matrix_from_euler,
    matrix_from_euler_parameters,
    rotate_vector,
    slerp,
)
from course_lib import widgets as W  # noqa: E402
from course_lib._cells import GRADING_ENV  # noqa: E402

EXAMPLE2 = np.array(
    [[0.1667, -0.6498, -0.7416], [0.9832, 0.1667, 0.0749], [0.0749, -0.7416, 0.6667]]
)
FACTORIES = [W.euler_explorer, W.axis_angle_explorer, W.quaternion_explorer]
KINDS = {
    "euler_explorer": "euler",
    "axis_angle_explorer": "axis-angle",
    "quaternion_explorer": "quaternion",
}


@pytest.fixture(autouse=True)
def _not_grading(monkeypatch):
    monkeypatch.delenv(GRADING_ENV, raising=False)
    yield
    plt.close("all")


def _count_artists(fig):
    return len(fig.findobj(include_self=False))


def _shown_png(ex):
    """The PNG the explorer last sent to the browser (canvas picture or ipywidgets.Image)."""
    return bytes(ex._picture.png if ex.render == "canvas" else ex._image.value)


def _readouts_sent(ex):
    """{CSS class: HTML} of the readouts as the browser has them."""
    if ex.render == "canvas":
        return dict(zip(ex._picture.readout_classes, ex._picture.readouts, strict=True))
    out = {}
    for w in _descendants(ex.widget):
        if isinstance(w, ipywidgets.HTML):
            for c in w._dom_classes:
                out[c] = w.value
    return out


# ---- Euler explorer ------------------------------------------------------------------------


@pytest.fixture(scope="module")
def shared_euler_explorer():
    """One explorer for the 24 sequence/frame cases: switching them is part of the test."""
    return W.euler_explorer(render="none")


@pytest.mark.parametrize("sequence", course_lib.SEQUENCES)
@pytest.mark.parametrize("frame", ["body", "space"])
def test_euler_explorer_matrix_and_solutions_follow_the_sliders(
    sequence, frame, shared_euler_explorer
):
    ex = shared_euler_explorer
    ex.sequence = sequence
    ex.frame = frame
    classical = sequence[0] == sequence[2]
    values = (35.0, 70.0 if classical else -40.0, -120.0)
    for s, v in zip(ex.sliders, values):
        s.value = v
    R = matrix_from_euler(np.radians(values), sequence, frame)
    np.testing.assert_allclose(ex.matrix, R, atol=1e-12)
    np.testing.assert_allclose(ex.solutions, euler_from_matrix(R, sequence, frame, both=True))
    for sol in ex.solutions:  # both solutions rebuild the matrix
        np.testing.assert_allclose(matrix_from_euler(sol, sequence, frame), R, atol=1e-12)
    assert ex.gimbal_lock is False


def test_euler_explorer_reproduces_the_lectures_body_and_space_xyz_numbers():
    ex = W.euler_explorer("XYZ", "body", angles=(60, 45, -75))
    np.testing.assert_allclose(
        ex.matrix,
        [[0.1830, 0.6830, 0.7071], [-0.3245, 0.7209, -0.6124], [-0.9280, -0.1174, 0.3536]],
        atol=5e-5,
    )
    np.testing.assert_allclose(
        np.degrees(ex.solutions), [[60, 45, -75], [-120, 135, 105]], atol=1e-9
    )
    ex.frame = "space"
    np.testing.assert_allclose(
        ex.matrix,
        [[0.1830, 0.6415, -0.7450], [-0.6830, -0.4621, -0.5657], [-0.7071, 0.6124, 0.3536]],
        atol=5e-5,
    )


def test_euler_explorer_has_three_degree_sliders_with_the_specified_ranges():
    ex = W.euler_explorer("XYZ")
    assert [(s.min, s.max, s.step) for s in ex.sliders] == [
        (-180, 180, 1),
        (-90, 90, 1),
        (-180, 180, 1),
    ]
    assert all(s.continuous_update for s in ex.sliders)
    ex.sequence = "ZYZ"
    assert (ex.sliders[1].min, ex.sliders[1].max) == (0, 180)
    ex.sequence = "Z-X-Y"
    assert (ex.sliders[1].min, ex.sliders[1].max) == (-90, 90)


def test_changing_the_sequence_keeps_slider_values_valid_and_updates_the_matrix():
    ex = W.euler_explorer("XYZ", angles=(10, -45, 20))
    ex.sequence = "ZYZ"
    assert ex.sliders[1].value == 45  # |theta2|: inside 0..180
    np.testing.assert_allclose(ex.matrix, matrix_from_euler(np.radians([10, 45, 20]), "ZYZ"))
    ex.sliders[1].value = 150
    ex.sequence = "XYZ"
    assert ex.sliders[1].value == 90
    np.testing.assert_allclose(ex.matrix, matrix_from_euler(np.radians([10, 90, 20]), "XYZ"))
    assert ex.gimbal_lock


@pytest.mark.parametrize(
    ("sequence", "middle"), [("XYZ", 90), ("XYZ", -90), ("ZYX", 90), ("ZYZ", 0), ("ZXZ", 180)]
)
def test_gimbal_lock_is_marked_without_a_warning_printout(sequence, middle):
    ex = W.euler_explorer(sequence)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        ex.sliders[0].value = 30
        ex.sliders[1].value = middle
        ex.sliders[2].value = 20
    assert not [w for w in caught if issubclass(w.category, GimbalLockWarning)]
    assert ex.gimbal_lock is True
    assert is_gimbal_lock(ex.matrix, sequence, "body")
    assert "GIMBAL LOCK" in ex._lock_html.value and "visibility:visible" in ex._lock_html.value
    for sol in ex.solutions:  # the lecture's convention still rebuilds R
        np.testing.assert_allclose(matrix_from_euler(sol, sequence), ex.matrix, atol=1e-9)
    ex.sliders[1].value = middle - 1 if middle > 0 else middle + 1
    assert ex.gimbal_lock is False
    # the mark and the note stay in the layout, hidden: their space is reserved
    assert "visibility:hidden" in ex._lock_html.value
    assert 'style="visibility:hidden"><i>θ1 and θ3' in ex._solutions_html.value


def test_euler_explorer_rejects_bad_arguments():
    with pytest.raises(ValueError, match="sequence"):
        W.euler_explorer("XXY")
    with pytest.raises(ValueError, match="frame"):
        W.euler_explorer("XYZ", "world")
    with pytest.raises(ValueError, match="angles"):
        W.euler_explorer("XYZ", angles=(1, 2))
    ex = W.euler_explorer()
    with pytest.raises(ValueError, match="sequence"):
        ex.sequence = "ABC"


# ---- axis-angle explorer -------------------------------------------------------------------


def test_axis_angle_explorer_default_is_the_lectures_example_2():
    ex = W.axis_angle_explorer()
    np.testing.assert_allclose(ex.matrix, EXAMPLE2, atol=1e-4)
    np.testing.assert_allclose(ex.axis, np.array([-1, -1, 2]) / math.sqrt(6), atol=1e-12)
    np.testing.assert_allclose(ex.eigenvalues, [1, 1j, -1j], atol=1e-12)


def test_axis_angle_explorer_follows_its_sliders():
    ex = W.axis_angle_explorer(render="none")
    ex.sliders[0].value = 60
    ex.sliders[1].value = 30
    ex.sliders[2].value = 130
    k = np.array(
        [
            math.sin(math.radians(60)) * math.cos(math.radians(30)),
            math.sin(math.radians(60)) * math.sin(math.radians(30)),
            math.cos(math.radians(60)),
        ]
    )
    phi = math.radians(130)
    np.testing.assert_allclose(ex.axis, k, atol=1e-12)
    assert ex.angle == pytest.approx(phi)
    np.testing.assert_allclose(ex.matrix, matrix_from_axis_angle(k, phi), atol=1e-12)
    np.testing.assert_allclose(ex.q_rotated, rotate_vector(ex.q, k, phi), atol=1e-12)
    np.testing.assert_allclose(ex.q_rotated, ex.matrix @ ex.q, atol=1e-12)  # Rodrigues = R Q
    np.testing.assert_allclose(ex.eigenvalues, [1, np.exp(1j * phi), np.exp(-1j * phi)], atol=1e-9)
    np.testing.assert_allclose(np.abs(ex.eigenvalues), 1.0)


# ---- quaternion explorer -------------------------------------------------------------------


def test_quaternion_explorer_slerps_from_identity_to_example_2():
    ex = W.quaternion_explorer(render="none")
    np.testing.assert_allclose(ex.quaternion, [1, 0, 0, 0], atol=1e-12)
    np.testing.assert_allclose(ex.matrix, np.eye(3), atol=1e-12)
    ex.sliders[0].value = 1.0
    np.testing.assert_allclose(ex.quaternion, W.EXAMPLE2_QUATERNION, atol=1e-12)
    np.testing.assert_allclose(ex.matrix, EXAMPLE2, atol=1e-4)
    for t in (0.25, 0.5, 0.8):
        ex.sliders[0].value = t
        q = slerp([1, 0, 0, 0], W.EXAMPLE2_QUATERNION, t)
        np.testing.assert_allclose(ex.quaternion, q, atol=1e-12)
        assert np.linalg.norm(ex.quaternion) == pytest.approx(1.0)
        np.testing.assert_allclose(ex.matrix, matrix_from_euler_parameters(q), atol=1e-12)
        np.testing.assert_allclose(
            euler_parameters_from_matrix(ex.matrix), ex.quaternion, atol=1e-12
        )
        assert "1.0000" in ex._quat_html.value  # |q| = 1 shown


def test_quaternion_explorer_endpoints_can_be_set_and_e0_stays_non_negative():
    ex = W.quaternion_explorer()
    half_turn_x = [0.0, 1.0, 0.0, 0.0]
    ex.q0 = [math.cos(1.4), math.sin(1.4), 0, 0]
    ex.q1 = half_turn_x
    ex.sliders[0].value = 1.0
    assert ex.quaternion[0] >= 0
    np.testing.assert_allclose(ex.matrix, np.diag([1.0, -1.0, -1.0]), atol=1e-12)
    with pytest.raises(ValueError, match="unit quaternion"):
        ex.q1 = [2.0, 0, 0, 0]


# ---- all explorers: contracts --------------------------------------------------------------


@pytest.mark.parametrize("factory", FACTORIES, ids=lambda f: f.__name__)
def test_figure_and_artists_are_reused_on_every_slider_change(factory):
    ex = factory()
    fig = ex.figure
    fignums = plt.get_fignums()
    n_axes = len(fig.axes)
    n_artists = _count_artists(fig)
    assert ex.render == "canvas"  # the default wherever widgets are shown
    png0 = _shown_png(ex)
    for n in range(12):
        s = ex.sliders[n % len(ex.sliders)]
        s.value = s.min + (s.max - s.min) * (1 + (n * 5) % 11) / 12
    assert ex.figure is fig
    assert plt.get_fignums() == fignums
    assert len(fig.axes) == n_axes
    assert _count_artists(fig) == n_artists
    png = _shown_png(ex)
    assert png != png0 and png.startswith(b"\x89PNG")


@pytest.mark.parametrize("factory", FACTORIES, ids=lambda f: f.__name__)
def test_explorer_exposes_sliders_figure_matrix_widget_and_update(factory):
    ex = factory()
    assert isinstance(ex.figure, matplotlib.figure.Figure)
    assert isinstance(ex.widget, ipywidgets.Box)
    assert all(isinstance(s, ipywidgets.IntSlider) for s in ex.sliders)  # see below
    assert ex.matrix.shape == (3, 3)
    np.testing.assert_allclose(ex.matrix.T @ ex.matrix, np.eye(3), atol=1e-12)
    before = ex.matrix.copy()
    ex.update()
    np.testing.assert_allclose(ex.matrix, before)


def test_sliders_keep_the_exact_value_set_in_the_kernel_and_send_whole_steps():
    ex = W.euler_explorer("ZYZ", angles=(174.2315, 48.1897, -95.7685))
    assert [s.value for s in ex.sliders] == [174.2315, 48.1897, -95.7685]
    # the browser is sent whole steps, which its slider keeps as they are (no rounding echo)
    assert [s.get_state()["value"] for s in ex.sliders] == [174, 48, -96]
    assert [lab.value.split(">")[1] for lab in ex._value_labels] == [
        "174.2315°</span",
        "48.1897°</span",
        "-95.7685°</span",
    ]
    assert 'data-value="174.2315" data-min="-180.0" data-max="180.0" data-step="1.0"' in (
        ex._value_labels[0].value
    )
    ex.sequence = "XYZ"  # the middle range changes; the browser gets whole steps again
    assert (ex.sliders[1].get_state()["min"], ex.sliders[1].get_state()["max"]) == (-90, 90)
    for s, v in zip(ex.sliders, (60, 45, -75)):
        s.value = v
    np.testing.assert_allclose(ex.matrix, matrix_from_euler(np.radians([60, 45, -75]), "XYZ"))
    ex.sliders[0].set_state({"value": 61})  # a student's move, in whole steps
    assert ex.sliders[0].value == 61.0
    assert ex._value_labels[0].value.endswith(">61°</span>")


def test_a_move_from_the_browser_is_not_echoed_back(monkeypatch):
    """ipywidgets 8 would answer each value from the browser with an echo_update message (a
    message per move that a single browser does not use); the readouts still go out."""
    ex = W.axis_angle_explorer()
    sent = []
    monkeypatch.setattr(
        ipywidgets.Widget, "_send", lambda self, msg, buffers=None: sent.append((self, msg))
    )
    ex.sliders[2].set_state({"value": 45})
    assert ex.sliders[2].value == 45.0
    assert [m["method"] for w, m in sent if w is ex.sliders[2]] == []
    # two messages: picture and readouts together, then the slider's value label
    assert [w for w, m in sent] == [ex._picture, ex._value_labels[2]]
    assert set(sent[0][1]["state"]) == {"readouts"} and sent[0][1]["buffer_paths"] == [["png"]]
    assert all(m["method"] == "update" for w, m in sent)


def test_axis_angle_explorer_starts_exactly_at_example_2():
    ex = W.axis_angle_explorer()
    assert ex.sliders[0].value == pytest.approx(math.degrees(math.acos(2 / math.sqrt(6))))
    assert "35.2644°" in ex._value_labels[0].value
    assert "k̂ = (-0.4082, -0.4082, 0.8165)" in ex._axis_html.value
    np.testing.assert_allclose(ex.axis, np.array([-1, -1, 2]) / math.sqrt(6), atol=1e-12)


def test_quaternion_t_slider_counts_hundredths_in_the_browser():
    ex = W.quaternion_explorer()
    s = ex.sliders[0]
    s.value = 0.29
    assert s.get_state()["value"] == 29 and s.get_state()["max"] == 100
    s.set_state({"value": 57})
    assert s.value == 0.57 and ex.t == 0.57
    assert ex._value_labels[0].value.endswith(">0.57</span>")


@pytest.mark.parametrize("factory", FACTORIES, ids=lambda f: f.__name__)
def test_every_slider_track_has_the_same_length(factory):
    ex = factory()
    for s in ex.sliders:
        assert s.style.description_width == f"{W.SLIDER_DESCRIPTION_PX}px"
        assert s.layout.width == f"{W.SLIDER_DESCRIPTION_PX + W.SLIDER_TRACK_PX}px"
        assert (s.max - s.min) / W.SLIDER_TRACK_PX <= 1.5  # degrees (or t) per pixel


@pytest.mark.parametrize("deflate", ["isal", "zlib"])
def test_png_encoder_round_trips_the_pixels(monkeypatch, deflate):
    """The PNG decodes to the same pixels with ISA-L's compressor and with zlib's fallback."""
    import sys

    from PIL import Image

    monkeypatch.setattr(W, "_DEFLATE", None)
    if deflate == "zlib":
        monkeypatch.setitem(sys.modules, "isal", None)  # import isal -> ImportError
    rng = np.random.default_rng(1)
    rgba = rng.integers(0, 256, size=(7, 5, 4), dtype=np.uint8)
    rgba[2:5] = 255  # runs, as in a picture, besides noise
    png = W._png_fast(rgba)
    back = np.asarray(Image.open(__import__("io").BytesIO(png)).convert("RGBA"))
    np.testing.assert_array_equal(back, rgba)
    assert W._fast_deflate().library == deflate


@pytest.mark.parametrize("how", ["image", "canvas", "canvas-dragged-2x"])
@pytest.mark.parametrize("factory", FACTORIES, ids=lambda f: f.__name__)
def test_blitted_picture_equals_a_complete_render(factory, how):
    """An update draws only the moving artists over the saved background; the picture it sends
    must be what a complete render (savefig) of the same state gives, also after the camera was
    turned with the mouse and at a HiDPI browser's pixel ratio."""
    import io

    from PIL import Image

    ex = factory(render=how.split("-")[0])
    if how == "canvas-dragged-2x":
        _from_browser(ex._picture, {"method": "update", "state": {"ratio": 2}, "buffer_paths": []})
        for kind, x, y in (("press", 200, 200), ("move", 260, 230), ("release", 260, 230)):
            ex._on_pointer(kind, x, y)
    for n in range(6):
        s = ex.sliders[n % len(ex.sliders)]
        s.value = s.min + (s.max - s.min) * (1 + (n * 5) % 11) / 12
    assert ex._background is not None  # the last updates were blitted
    sent = np.asarray(Image.open(io.BytesIO(_shown_png(ex))).convert("RGB")).astype(int)
    buf = io.BytesIO()
    ex.figure.savefig(buf, format="png", dpi=ex.figure.dpi, facecolor="white")
    full = np.asarray(Image.open(buf).convert("RGB")).astype(int)
    assert sent.shape == full.shape
    assert (np.abs(sent - full).max(axis=2) > 40).sum() <= 10


@pytest.mark.parametrize("factory", FACTORIES, ids=lambda f: f.__name__)
def test_the_fast_projection_draws_what_matplotlib_draws(factory, monkeypatch):
    """course_lib._fast3d projects the labels, line pieces and markers with cached matrices;
    the picture must be the one matplotlib's own projection gives, pixel for pixel."""
    from course_lib import _fast3d

    ex = factory(render="image")
    for n in range(5):
        s = ex.sliders[n % len(ex.sliders)]
        s.value = s.min + (s.max - s.min) * (2 + (n * 7) % 11) / 13
    assert ex._background is not None  # blitted, through the fast projection
    fast = np.asarray(ex.figure.canvas.buffer_rgba()).copy()
    monkeypatch.setattr(_fast3d, "ENABLED", False)
    ex._background = None
    ex.update()  # the same state, drawn completely by matplotlib's own code
    slow = np.asarray(ex.figure.canvas.buffer_rgba())
    assert fast.shape == slow.shape
    assert int((fast != slow).any(axis=2).sum()) == 0


def test_a_static_picture_is_the_same_with_the_fast_projection(monkeypatch):
    from course_lib import _fast3d, rot_x, rot_z

    R = rot_x(0.7) @ rot_z(1.2)
    pictures = []
    for enabled in (True, False):
        monkeypatch.setattr(_fast3d, "ENABLED", enabled)
        ax = course_lib.plotting.plot_frames({"B": R, "C": R @ rot_z(0.5)}, dice=R)
        ax.figure.canvas.draw()
        pictures.append(np.asarray(ax.figure.canvas.buffer_rgba()).copy())
        plt.close(ax.figure)
    assert np.array_equal(pictures[0], pictures[1])


def test_artists_added_after_construction_are_drawn_in_their_order():
    ex = W.axis_angle_explorer(render="image")
    ex.sliders[2].value = 30
    course_lib.plotting.PointArtist(ex.scene.ax, ["P"], ["#000000"]).update([[0.0, 0.0, 1.2]])
    ex.sliders[2].value = 40  # a new artist: a complete draw, then blitting again
    ex.sliders[2].value = 50
    marker = [a for a in ex.scene.ax.lines if a.get_label() != "" and a.get_animated()]
    assert marker, "the new point was not taken among the moving artists"


@pytest.mark.parametrize("factory", FACTORIES, ids=lambda f: f.__name__)
def test_the_right_edge_is_free_for_the_figure_toolbar(factory):
    """ipympl shows its toolbar on hover over the right edge (``toolbar_position="right"``):
    nothing of the picture may be there (before, the toolbar covered Z_A on the left)."""
    ex = factory(render="image")
    ex.figure.canvas.draw()
    px = np.asarray(ex.figure.canvas.buffer_rgba())[:, :, :3]
    assert (px[:, -40:].min(axis=2) >= 235).all()


def _descendants(widget):
    out = [widget]
    for child in getattr(widget, "children", ()):
        out += _descendants(child)
    return out


@pytest.mark.parametrize("factory", FACTORIES, ids=lambda f: f.__name__)
def test_dom_hooks_for_the_browser_test(factory):
    ex = factory()
    assert "course-explorer" in ex.widget._dom_classes
    assert f"course-{KINDS[factory.__name__]}-explorer" in ex.widget._dom_classes
    for i, s in enumerate(ex.sliders):
        assert "course-slider" in s._dom_classes
        assert f"course-slider-{i}" in s._dom_classes
    everything = _descendants(ex.widget)
    for s in ex.sliders:
        assert s in everything
    assert ex._picture in everything
    html = _readouts_sent(ex)["course-matrix"]
    assert html.count("<td ") == 9
    expected = course_lib.plotting.format_matrix(ex.matrix)
    for i in range(3):
        for j in range(3):
            assert f'data-row="{i}" data-col="{j}"' in html
            cell = html.split(f'data-row="{i}" data-col="{j}"', 1)[1]
            assert cell.split(">", 1)[1].startswith(expected[i][j] + "<")
    assert "-0.0000" not in html
    assert any("course-error" in getattr(w, "_dom_classes", ()) for w in everything)


@pytest.mark.parametrize("render", ["canvas", "image"])
def test_euler_gimbal_lock_hook_is_in_the_layout(render):
    ex = W.euler_explorer(render=render)
    assert "GIMBAL LOCK" in _readouts_sent(ex)["course-gimbal-lock"]
    assert "hidden" in _readouts_sent(ex)["course-gimbal-lock"]
    ex.sliders[1].value = 90  # X-Y-Z locks at theta2 = 90
    assert "visible" in _readouts_sent(ex)["course-gimbal-lock"]


def test_matrix_html_normalises_negative_zero():
    html = W.matrix_html(
        np.diag([1.0, -1.0, -1.0]) @ np.array([[1, -1e-17, 0], [0, 1, 0], [0, 0, 1.0]])
    )
    assert "-0.0000" not in html
    assert html.count("0.0000") == 6


@pytest.mark.parametrize("factory", FACTORIES, ids=lambda f: f.__name__)
def test_errors_in_a_callback_are_shown_in_the_explorer(factory, monkeypatch):
    ex = factory()

    def broken(R):
        raise RuntimeError("the update blew up")

    monkeypatch.setattr(ex.scene, "update", broken)
    ex.sliders[0].value = ex.sliders[0].max  # no exception escapes into the kernel log ...
    assert "RuntimeError: the update blew up" in ex._error.value  # ... it is shown instead
    assert "Traceback" in ex._error.value
    assert "course-error" in ex._error._dom_classes
    assert "the update blew up" in ex.error
    monkeypatch.undo()
    ex.sliders[0].value = ex.sliders[0].min
    assert ex._error.value == "" and ex.error is None


def test_errors_after_a_sequence_change_are_shown_too(monkeypatch):
    ex = W.euler_explorer()
    monkeypatch.setattr(ex.scene, "update", lambda R: 1 / 0)
    ex.sequence = "ZYZ"
    assert "ZeroDivisionError" in ex._error.value
    assert ex.sliders[1].min == 0  # the range was still adapted


@pytest.mark.parametrize("factory", FACTORIES, ids=lambda f: f.__name__)
def test_explorer_displays_as_its_widget_with_a_png_thumbnail(factory):
    ex = factory()
    bundle = ex._repr_mimebundle_()
    assert "application/vnd.jupyter.widget-view+json" in bundle
    assert bundle["application/vnd.jupyter.widget-view+json"]["model_id"] == ex.widget.model_id
    assert "image/png" in bundle and "text/plain" in bundle
    assert "A_B[R]" in bundle["text/plain"]


# ---- the grader's mode: no widgets at all --------------------------------------------------


@pytest.mark.parametrize("factory", FACTORIES, ids=lambda f: f.__name__)
def test_under_the_grader_no_widget_is_created_and_sliders_still_work(factory, monkeypatch):
    monkeypatch.setenv(GRADING_ENV, "1")

    def no_widgets(self, *args, **kwargs):
        raise AssertionError("an ipywidget was created under the grader")

    monkeypatch.setattr(ipywidgets.Widget, "__init__", no_widgets)
    ex = factory()
    assert ex.widget is None
    assert isinstance(ex.figure, matplotlib.figure.Figure)
    assert all(isinstance(s, W.PlainControl) for s in ex.sliders)
    before = ex.matrix.copy()
    s = ex.sliders[-1]
    s.value = s.max if s.value != s.max else s.min
    assert not np.allclose(ex.matrix, before)
    bundle = ex._repr_mimebundle_()
    assert set(bundle) == {"text/plain", "image/png"}


def test_under_the_grader_the_euler_sliders_update_the_matrix(monkeypatch):
    monkeypatch.setenv(GRADING_ENV, "1")
    ex = W.euler_explorer("ZYZ")
    for s, v in zip(ex.sliders, (30, 60, 90)):
        s.value = v
    np.testing.assert_allclose(
        ex.matrix, [[-0.5, -0.4330, 0.75], [0.8660, -0.25, 0.4330], [0, 0.8660, 0.5]], atol=5e-5
    )
    ex.sliders[1].value = 500  # clipped like a real slider
    assert ex.sliders[1].value == 180
    assert ex.gimbal_lock
    ex.sequence = "XYZ"
    assert ex.sliders[1].value == 90


def test_under_the_grader_callback_errors_are_raised_not_hidden(monkeypatch):
    monkeypatch.setenv(GRADING_ENV, "1")
    ex = W.euler_explorer()
    monkeypatch.setattr(ex.scene, "update", lambda R: 1 / 0)
    with pytest.raises(ZeroDivisionError):
        ex.sliders[0].value = 10


def test_plain_control_behaves_like_a_slider_and_a_dropdown():
    seen = []
    s = W.PlainControl(0.0, min=-90, max=90, step=1)
    s.observe(lambda change: seen.append((change["old"], change["new"])), names="value")
    s.value = 30
    s.value = 30  # unchanged: no notification
    s.value = -200
    assert seen == [(0.0, 30.0), (30.0, -90.0)]
    d = W.PlainControl("XYZ", options=course_lib.SEQUENCES)
    with pytest.raises(ValueError, match="one of"):
        d.value = "ABC"


def test_render_argument_is_checked(monkeypatch):
    with pytest.raises(ValueError, match="render must be None, 'canvas'.*got 'svg'"):
        W.euler_explorer(render="svg")
    with pytest.raises(ValueError, match="ipympl"):
        W.euler_explorer(render="ipympl")  # the backend here is Agg
    monkeypatch.setattr(W, "_picture_class", lambda: None)  # no anywidget
    with pytest.raises(ValueError, match="anywidget"):
        W.euler_explorer(render="canvas")
    assert W.euler_explorer().render == "image"  # without it: a PNG in an ipywidgets.Image


# ---- the canvas picture (course_lib._picture) ----------------------------------------------


def test_canvas_picture_sends_picture_and_readouts_in_one_message(monkeypatch):
    ex = W.euler_explorer("ZYZ")
    sent = []
    monkeypatch.setattr(
        ipywidgets.Widget,
        "_send",
        lambda self, msg, buffers=None: sent.append((self, msg, buffers)),
    )
    ex.sliders[1].value = 40
    pictures = [(m, b) for w, m, b in sent if w is ex._picture]
    assert len(pictures) == 1
    msg, buffers = pictures[0]
    assert set(msg["state"]) == {"readouts"} and msg["buffer_paths"] == [["png"]]
    assert bytes(buffers[0]) == _shown_png(ex) and bytes(buffers[0][:8]) == b"\x89PNG\r\n\x1a\n"
    readouts = dict(zip(ex._picture.readout_classes, msg["state"]["readouts"], strict=True))
    assert readouts["course-matrix"] == W.matrix_html(ex.matrix)
    assert list(readouts) == [
        "course-formula",
        "course-matrix",
        "course-solutions",
        "course-gimbal-lock",
    ]
    sent.clear()
    ex.sliders[1].value = 40  # unchanged: nothing is sent
    assert sent == []


def test_canvas_picture_is_the_figure_at_its_css_size():
    import io

    from PIL import Image

    ex = W.axis_angle_explorer()
    p = ex._picture
    assert (p.width, p.height) == (640, 480) == tuple(ex.figure.get_size_inches() * 100)
    assert p.column_px == W.READOUT_PX
    assert Image.open(io.BytesIO(p.png)).size == (640, 480)


def test_canvas_picture_renders_at_the_browsers_pixel_ratio():
    import io

    from PIL import Image

    ex = W.quaternion_explorer()
    css = (ex._picture.width, ex._picture.height)
    ex._picture.ratio = 2.0  # what a HiDPI browser reports
    assert Image.open(io.BytesIO(ex._picture.png)).size == (2 * css[0], 2 * css[1])
    assert (ex._picture.width, ex._picture.height) == css  # the same size on screen
    ex.sliders[0].value = 0.4
    assert Image.open(io.BytesIO(ex._picture.png)).size == (2 * css[0], 2 * css[1])
    before = ex._picture.png
    for bad in (0.0, float("nan"), 100.0):
        ex._picture.ratio = bad  # ignored
        assert ex._picture.png == before and ex.error is None


def test_dragging_the_canvas_picture_turns_the_camera():
    ex = W.euler_explorer("XYZ")
    ax = ex.scene.ax
    view = (ax.elev, ax.azim)
    pictures = []
    ex._picture.observe(lambda change: pictures.append(change["new"]), names="png")
    assert ex._on_pointer("press", 240, 240) is False  # a press alone moves nothing
    assert ex._on_pointer("move", 280, 250) is True
    assert ex._on_pointer("move", 320, 230) is True
    assert ex._on_pointer("release", 320, 230) is False
    assert (ax.elev, ax.azim) != view and len(pictures) == 2
    assert ex._on_pointer("move", 100, 100) is False  # no button held: nothing turns
    # after the drag the updates are blitted again, over the new camera's background
    ex.sliders[0].value = 30
    assert ex._background is not None and ex._background_key == ex._blit_key()
    assert ex.error is None


def _from_browser(widget, data):
    """A comm message from the browser, as ipywidgets' kernel side receives it."""
    widget._handle_msg({"content": {"data": data}, "buffers": []})


def test_canvas_picture_answers_every_pointer_event():
    """The browser sends the next move only once the previous one is answered: with a picture,
    or with an ack when nothing changed. The events arrive as custom comm messages."""
    ex = W.euler_explorer("XYZ")
    acks = []
    ex._picture.send = lambda content, buffers=None: acks.append(content)
    view = (ex.scene.ax.elev, ex.scene.ax.azim)
    pointer = {"method": "custom", "content": {"kind": "press", "x": 240, "y": 240}}
    _from_browser(ex._picture, pointer)
    assert acks == [{"ack": True}]
    pictures = []
    ex._picture.observe(lambda change: pictures.append(change["new"]), names="png")
    pointer["content"] = {"kind": "move", "x": 300, "y": 250}
    _from_browser(ex._picture, pointer)
    assert acks == [{"ack": True}] and len(pictures) == 1  # answered by the new picture
    assert (ex.scene.ax.elev, ex.scene.ax.azim) != view
    for bad in ({"kind": "nonsense"}, {"kind": "move", "x": None, "y": 3}, {"kind": "move"}):
        _from_browser(ex._picture, {"method": "custom", "content": bad})  # ignored, answered
    nan = {"kind": "move", "x": "nan", "y": 1}
    _from_browser(ex._picture, {"method": "custom", "content": nan})
    assert acks == [{"ack": True}] * 5 and len(pictures) == 1 and ex.error is None


def test_a_failed_update_still_shows_the_new_readouts_and_the_error(monkeypatch):
    ex = W.euler_explorer("XYZ")

    def broken():
        raise RuntimeError("drawing failed")

    monkeypatch.setattr(ex, "_draw", broken)
    ex.sliders[0].value = 30
    assert "drawing failed" in ex.error
    assert _readouts_sent(ex)["course-matrix"] == W.matrix_html(ex.matrix)
    assert "drawing failed" in ex._error.value


def test_a_failed_drag_is_shown_and_a_later_one_clears_it(monkeypatch):
    ex = W.euler_explorer("XYZ")
    calls = []
    real = W._png_fast

    def flaky(rgba):
        calls.append(1)
        if len(calls) == 1:
            raise RuntimeError("no PNG")
        return real(rgba)

    monkeypatch.setattr(W, "_png_fast", flaky)
    assert ex._on_pointer("press", 240, 240) is False and calls == []  # nothing to draw
    assert ex._on_pointer("move", 280, 250) is False and "no PNG" in ex.error
    assert ex._on_pointer("move", 300, 260) is True and ex.error is None


def test_the_browsers_pixel_ratio_is_not_echoed_back(monkeypatch):
    ex = W.euler_explorer("XYZ")
    sent = []
    monkeypatch.setattr(
        ipywidgets.Widget, "_send", lambda self, msg, buffers=None: sent.append((self, msg))
    )
    _from_browser(ex._picture, {"method": "update", "state": {"ratio": 2}, "buffer_paths": []})
    assert [m["method"] for w, m in sent if w is ex._picture] == ["update"]  # the new picture
    assert "ratio" not in sent[0][1]["state"]


def test_the_thumbnail_keeps_the_css_size_at_a_hidpi_ratio():
    import io

    from PIL import Image

    ex = W.euler_explorer("XYZ")
    ex._picture.ratio = 2.0
    png = base64.b64decode(ex._repr_mimebundle_()["image/png"])
    assert Image.open(io.BytesIO(png)).size == (480, 480)
    ex.sliders[0].value = 20  # the live picture is still rendered at 2x afterwards
    assert Image.open(io.BytesIO(ex._picture.png)).size == (960, 960)


def test_canvas_picture_takes_the_browsers_pixel_ratio_as_a_state_update():
    import io

    from PIL import Image

    ex = W.euler_explorer("XYZ")
    _from_browser(ex._picture, {"method": "update", "state": {"ratio": 2}, "buffer_paths": []})
    assert ex._picture.ratio == 2.0 and ex.figure.dpi == 200.0
    assert Image.open(io.BytesIO(ex._picture.png)).size == (960, 960)


def test_canvas_picture_browser_side_is_self_contained():
    """The ES module ships with the package: nothing to fetch (offline, no CDN)."""
    from course_lib import _picture

    esm = _picture._ESM
    assert "export default { render }" in esm
    assert "http" not in esm and "import " not in esm


# ---- a real kernel with ipympl -------------------------------------------------------------

KERNEL_CELLS = [
    "%matplotlib widget",
    """
import matplotlib, numpy as np
from course_lib.widgets import euler_explorer, axis_angle_explorer, quaternion_explorer
from course_lib import matrix_from_euler
d = euler_explorer("XYZ")  # the default: the course's canvas picture, under ipympl too
assert d.render == "canvas" and d._picture in d.widget.children[1:], d.render
ex = euler_explorer("XYZ", render="ipympl")  # ipympl's canvas, on request
ex.sliders[0].value = 60
ex.sliders[1].value = 45
ex.sliders[2].value = -75
assert np.allclose(ex.matrix, matrix_from_euler(np.radians([60, 45, -75]), "XYZ"))
assert ex.render == "ipympl", ex.render
assert ex.figure.canvas in ex.widget.children[1].children
assert ex.error is None, ex.error
canvas = ex.figure.canvas
# the canvas starts with its size and a picture (a data URL with its prefix) ...
assert canvas._size == (480.0, 480.0), canvas._size
assert canvas._data_url.startswith("data:image/png;base64,iVBOR"), canvas._data_url[:40]
# ... and, once the browser side has started, every picture it sends is a complete one
canvas._handle_message(canvas, {"type": "initialized"}, [])
sent = []
canvas.send = lambda msg, buffers=None: sent.append((msg, buffers))
for v in (10, 11, 12):
    ex.sliders[0].value = v
pictures = [b[0] for m, b in sent if b]
assert len(pictures) == 3 and all(bytes(p[1:4]) == b"PNG" for p in pictures), sent
assert canvas._current_image_mode == "full"
del canvas.send
ex
""",
    """
aa = axis_angle_explorer(render="ipympl"); aa.sliders[2].value = 45
q = quaternion_explorer(); q.sliders[0].value = 0.5
assert q.render == "canvas" and q._picture.png.startswith(b"\\x89PNG")
assert aa.error is None and q.error is None
print(type(ex.figure.canvas).__module__, len(matplotlib.pyplot.get_fignums()))
q
""",
]


@pytest.mark.slow
def test_explorers_run_in_a_real_kernel_with_ipympl():
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(src) for src in KERNEL_CELLS]
    env_backend = os.environ.pop("MPLBACKEND", None)
    try:
        client = nbclient.NotebookClient(
            nb, timeout=120, kernel_name="python3", resources={"metadata": {"path": os.getcwd()}}
        )
        client.execute()
    finally:
        if env_backend is not None:
            os.environ["MPLBACKEND"] = env_backend
    outputs = nb.cells[2].outputs
    text = "".join(o.get("text", "") for o in outputs if o.output_type == "stream")
    assert "ipympl" in text
    shown = [o for o in nb.cells[1].outputs + outputs if o.output_type == "execute_result"]
    assert all("application/vnd.jupyter.widget-view+json" in o["data"] for o in shown)
    assert not [o for c in nb.cells for o in c.outputs if o.output_type == "error"]


def test_an_axis_of_b_on_an_axis_of_a_gets_one_label():
    """The lecture's Example 2 (01's explorer: X_B on Z_A) and the gimbal lock of 06 (Z_B on
    X_A): one label, Z_A = X_B, at {A}'s, in {B}'s colour; moved off the line, both come back.
    The picture sent is the complete render's."""
    import io

    from PIL import Image

    ex = W.axis_angle_explorer(render="canvas")
    polar = math.degrees(math.acos(1 / math.sqrt(3)))
    for s, v in zip(ex.sliders, (polar, -45.0, 120.0), strict=True):
        s.value = v
    body, fixed = ex.scene.body.labels, ex.scene.fixed.labels
    assert [t.get_text() for t in body] == ["$Z_{A} = X_{B}$", "$Y_{B}$", "$Z_{B}$"]
    assert [t.get_visible() for t in fixed] == [True, True, False]
    np.testing.assert_allclose(body[0].get_position_3d(), fixed[2].get_position_3d())
    assert body[0].get_color() is not fixed[2].get_color()  # {B}'s red, not {A}'s grey
    sent = np.asarray(Image.open(io.BytesIO(_shown_png(ex))).convert("RGB")).astype(int)
    buf = io.BytesIO()
    ex.figure.savefig(buf, format="png", dpi=ex.figure.dpi, facecolor="white")
    full = np.asarray(Image.open(buf).convert("RGB")).astype(int)
    assert (np.abs(sent - full).max(axis=2) > 40).sum() <= 10
    ex.sliders[2].value = 119.0
    assert [t.get_text() for t in body] == ["$X_{B}$", "$Y_{B}$", "$Z_{B}$"]
    assert all(t.get_visible() for t in fixed)

    eu = W.euler_explorer(render="none")
    for s, v in zip(eu.sliders, (30.0, 90.0, 20.0), strict=True):
        s.value = v
    assert [t.get_text() for t in eu.scene.body.labels][2] == "$X_{A} = Z_{B}$"
    assert not eu.scene.fixed.labels[0].get_visible()
