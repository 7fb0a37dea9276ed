"""What a student sees in JupyterLab: widgets render, the figure paints, the slider turns the dice.

nbval runs only the kernel. These tests drive headless Chromium on a private JupyterLab server
(see ``jupyter_harness``) and check the screen:

* every notebook in ``notebooks/`` (found by a glob) runs to the end with no error output, no
  "Error displaying widget", no widget or figure shown as text, and every explorer the kernel
  displays is rendered with its picture painted; a failure names the notebook and the cell (01
  and 10 get these checks in ``test_explorer_screens``, after its Restart & Run All runs, and
  are not run a second time here); at 1280x800 and 1366x768 with the file browser open
  no readout is cut off or outside the notebook panel, at 1920x1080 the readouts sit next to
  the picture, and every animation shows its first frame with no click and keeps its controls
  in place (screenshots of every explorer and animation at 1280 and 1920);
* in the Euler-angle notebook (06), a key press on a slider of the dice explorer changes the
  figure within 2 s and the matrix readout to what ``course_lib.matrix_from_euler`` gives for
  the new angle; the median latency from key press to new image over 10 presses is printed in
  the terminal summary;
* the same key presses on the first axis-angle explorer of 04 (its angle phi) and the first
  quaternion explorer of 09 (its t) change the figure within 2 s and the readouts to what
  ``course_lib.matrix_from_axis_angle`` and ``course_lib.slerp`` give for the sliders shown; their
  median latencies are printed too (not a pass/fail criterion);
* every link to a notebook in ``00_start_here`` resolves;
* the detectors themselves fire on a notebook that shows the failures students meet, and a dead
  kernel ends the wait at once.

Screenshots go to ``test-artifacts/browser/``.
"""

from __future__ import annotations

import contextlib
import dataclasses
import os
import re
import statistics
import time
import urllib.parse
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
from fixture_notebooks import BROKEN_OUTPUTS, EXPLORER_FIXTURE, KERNEL_DIES
from jupyter_harness import (
    REPO_ROOT,
    WIDGET_HINT,
    BrowserTestError,
    KernelDied,
    anchor_matches,
    canvas_render_state,
    check_explorer_screens,
    disable_lab_plugins,
    explorer_state,
    explorers_on_page,
    first_explorer,
    frame_from_label,
    is_timeout,
    kernel_trouble,
    move_slider,
    notebook_links_in_source,
    notebook_links_on_page,
    open_notebook,
    run_all_cells,
    save_screenshot,
    sequence_from_label,
    server_path_of_link,
    visible_problems,
    wait_all_cells_ran,
    wait_canvas_image,
    wait_kernel_ready,
)

pytestmark = [pytest.mark.browser, pytest.mark.slow]

EULER_NOTEBOOK = "notebooks/06_euler_angles.ipynb"
START_NOTEBOOK = "notebooks/00_start_here.ipynb"
LATENCY_TARGET_MS = 150.0
MOVES = 10
# The readout shows 4 decimals: it may differ from the exact entry by half a unit in the last one.
READOUT_TOL = 0.5e-4 + 1e-9


def expected_matrix(angles_deg, sequence_label, frame_label) -> np.ndarray:
    """What the library gives for the angles, sequence and frame shown on the screen."""
    import course_lib

    return course_lib.matrix_from_euler(
        np.radians(angles_deg), sequence_from_label(sequence_label), frame_from_label(frame_label)
    )


def _shown(state: dict):
    """(angles in degrees, sequence label, frame label) as the explorer shows them."""
    return state["angles"], state["sequence"], state["frame"]


def assert_readout_matches_library(state: dict, when: str) -> None:
    expected = expected_matrix(*_shown(state))
    shown = np.array(state["matrix"], dtype=float)
    worst = np.max(np.abs(shown - expected))
    assert worst <= READOUT_TOL, (
        f"{when}: the matrix readout {state['matrix_text']} does not match "
        f"course_lib.matrix_from_euler({state['angles']} deg, {state['sequence']!r}, "
        f"{state['frame']!r}) = {np.round(expected, 4).tolist()} (largest difference {worst:.2g})"
    )


def require_notebook(path: str) -> None:
    if not (REPO_ROOT / path).is_file():
        pytest.fail(
            f"{path} does not exist in the repository yet: the browser test needs it "
            "(it is never skipped for a missing notebook)"
        )


def assert_gimbal_mark_matches_library(state: dict, when: str) -> None:
    import course_lib

    mark = state["gimbalLock"]
    assert mark is not None, f"{when}: the explorer has no gimbal-lock mark (.course-gimbal-lock)"
    seq, frame = sequence_from_label(state["sequence"]), frame_from_label(state["frame"])
    locked = bool(course_lib.is_gimbal_lock(expected_matrix(*_shown(state)), seq, frame))
    shown = bool(mark["visible"] and mark["text"])
    assert shown == locked, (
        f"{when}: the gimbal-lock mark is {'on' if shown else 'off'} ({mark['text']!r}) but "
        f"course_lib.is_gimbal_lock says {locked} for {state['angles']} deg {seq} {frame}"
    )


def run_notebook_state(page, server, path: str, run_timeout: float) -> dict:
    """Open, Run All, wait; returns the last panel state (see ``wait_all_cells_ran``)."""
    open_notebook(page, server, path)
    wait_kernel_ready(page, path, timeout=60)
    run_all_cells(page)
    return wait_all_cells_ran(page, path, timeout=run_timeout)


def run_notebook(page, server, path: str, run_timeout: float) -> list[int]:
    """Open, Run All, wait; returns the indices of the cells meant to raise."""
    state = run_notebook_state(page, server, path, run_timeout)
    return [c["index"] for c in state["cells"] if c["expectsError"]]


def check_dice_explorer(page, server, path: str, run_timeout: float, report: list, tag: str):
    """Run ``path``, check the screen, move a slider of its first dice explorer 10 times."""
    t0 = time.monotonic()
    meant_to_raise = run_notebook(page, server, path, run_timeout)
    drive_dice_explorer(page, path, meant_to_raise, report, tag, time.monotonic() - t0)


def drive_dice_explorer(page, path: str, meant_to_raise, report: list, tag: str, ran_s: float):
    """On a notebook that has run: check the screen, move slider 0 of its first dice explorer
    ``MOVES`` times; the figure and the matrix readout change each time, and the readouts and
    the gimbal-lock mark match the library. Reports the median latency."""
    root = first_explorer(page)
    wait_canvas_image(root, timeout=15)
    problems = visible_problems(page, skip_cells=meant_to_raise)
    assert not problems, f"{path} after Run All: " + "; ".join(problems)

    state = explorer_state(root)
    assert_readout_matches_library(state, f"{path} before any move")
    assert_gimbal_mark_matches_library(state, f"{path} before any move")
    before_shot = save_screenshot(root, f"{tag}-explorer-before.png")

    # Slider 0 (the first angle), one step at a time, away from the nearer end of its range.
    slider = state["sliders"][0]
    key = "ArrowRight" if slider["now"] + MOVES <= slider["max"] else "ArrowLeft"
    image_ms, readout_ms = [], []
    for move in range(MOVES):
        result = move_slider(page, root, 0, key, timeout=2.0)
        before, after = result["before"], result["after"]
        assert after["angles"][0] != before["angles"][0], (
            f"move {move + 1}: {key} did not change slider 0 (still {before['angles'][0]})"
        )
        assert after["angles"][1:] == before["angles"][1:], "another slider moved too"
        assert after["matrix_text"] != before["matrix_text"], (
            f"move {move + 1}: the matrix readout did not change"
        )
        assert_readout_matches_library(after, f"{path}, move {move + 1} ({key})")
        assert_gimbal_mark_matches_library(after, f"{path}, move {move + 1} ({key})")
        image_ms.append(result["image_ms"])
        readout_ms.append(result["readout_ms"])

    after_shot = save_screenshot(root, f"{tag}-explorer-after.png")
    problems = visible_problems(page, skip_cells=meant_to_raise)
    assert not problems, f"{path} after the slider moves: " + "; ".join(problems)

    median = statistics.median(image_ms)
    verdict = "met" if median <= LATENCY_TARGET_MS else "NOT met"
    report.append(
        f"{tag}: slider input -> updated figure image: median {median:.0f} ms over {MOVES} "
        f"key presses (min {min(image_ms):.0f}, max {max(image_ms):.0f}; target <= "
        f"{LATENCY_TARGET_MS:.0f} ms: {verdict}); -> matrix readout: median "
        f"{statistics.median(readout_ms):.0f} ms; open + Run All took {ran_s:.1f} s; "
        f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs"
    )
    report.append(f"{tag}: screenshots {before_shot} and {after_shot.name}")


# ----------------------------------------------------------------------------------------------
# The course notebooks
# ----------------------------------------------------------------------------------------------


def test_start_here_links_to_notebooks_resolve(lab_page, jupyter_server, browser_report):
    require_notebook(START_NOTEBOOK)
    expected = notebook_links_in_source(REPO_ROOT / START_NOTEBOOK)
    assert expected, f"{START_NOTEBOOK} links to no notebook"

    open_notebook(lab_page, jupyter_server, START_NOTEBOOK)
    links = notebook_links_on_page(lab_page, len(expected))
    broken = []
    for link in links:
        path = server_path_of_link(link["href"], jupyter_server, START_NOTEBOOK)
        exists, kind = jupyter_server.contents_exists(path)
        if not exists or kind != "notebook":
            broken.append(f"{link['text']!r} -> {path} ({kind})")
            continue
        fragment = urllib.parse.unquote(urllib.parse.urlsplit(link["href"]).fragment)
        if fragment and not anchor_matches(fragment, jupyter_server.root / path):
            broken.append(f"{link['text']!r} -> {path}#{fragment} (no such heading)")
    assert not broken, f"{START_NOTEBOOK}: links to notebooks that do not resolve: " + "; ".join(
        broken
    )
    shot = save_screenshot(lab_page, "00_start_here.png")

    # A click on the first link opens that notebook in a JupyterLab tab, as for a student.
    first = links[0]
    target = Path(server_path_of_link(first["href"], jupyter_server, START_NOTEBOOK)).name
    lab_page.locator(".jp-MarkdownOutput a", has_text=first["text"]).first.click()
    tab = lab_page.locator(".lm-DockPanel-tabBar .lm-TabBar-tabLabel", has_text=target)
    try:
        tab.first.wait_for(timeout=20_000)
    except Exception as exc:
        raise BrowserTestError(
            f"a click on the link {first['text']!r} did not open {target}"
        ) from exc
    browser_report.append(
        f"00_start_here: {len(links)} link(s) to notebooks, all resolve, a click opens "
        f"{target}; screenshot {shot}"
    )


# ----------------------------------------------------------------------------------------------
# Every course notebook and every explorer in it; the axis-angle and quaternion explorers driven
# by the keyboard as the dice explorer is above
# ----------------------------------------------------------------------------------------------

AXIS_ANGLE_NOTEBOOK = "notebooks/04_rodrigues_axis_angle.ipynb"
QUATERNION_NOTEBOOK = "notebooks/09_quaternions.ipynb"
DRIVEN_MOVES = 6
EXPLORERS_TIMEOUT = 30.0  # s after Run All for every explorer the kernel displayed to render


@contextlib.contextmanager
def failures_name(prefix: str):
    """Put ``prefix`` (the notebook, and the cell where known) in front of a failure's message."""
    try:
        yield
    except BrowserTestError as exc:
        raise type(exc)(f"{prefix}: {exc}") from exc
    except Exception as exc:
        if not is_timeout(exc):
            raise
        first = " ".join(str(exc).splitlines()[:2])
        raise BrowserTestError(f"{prefix}: {first}") from exc


def _with_cell_heads(problems: list[str], heads: dict) -> str:
    """The problems, then the first line of each cell they name ("(cell 12)")."""
    cells = sorted(
        {
            int(i)
            for p in problems
            for m in re.finditer(r"\(cells? ([\d, ]+)\)", p)
            for i in m.group(1).split(", ")
        }
    )
    named = [f"cell {i}: {heads[i]!r}" for i in cells if i in heads]
    return "; ".join(problems) + (f" [{'; '.join(named)}]" if named else "")


def check_every_explorer(page, path: str, state: dict, meant_to_raise: list[int]) -> list[dict]:
    """Every explorer the kernel displayed is rendered, and every ipympl figure (each explorer's
    and any other) is painted as an image; returns the explorers found (``explorers_on_page``).

    A failure names the notebook, the cell (model index and first line) and the explorer kind.
    """
    heads = {c["index"]: c["head"] for c in state["cells"]}
    expected = {c["index"]: c["explorers"] for c in state["cells"] if c["explorers"]}
    deadline = time.monotonic() + EXPLORERS_TIMEOUT
    while True:
        seen = explorers_on_page(page)
        shown = Counter(e["cell"] for e in seen["explorers"])
        missing = [cell for cell, n in expected.items() if shown[cell] < n]
        if not missing or time.monotonic() > deadline:
            break
        time.sleep(0.2)
    if missing:
        problems = visible_problems(page, skip_cells=meant_to_raise)
        counts = page.locator(".jp-NotebookPanel:visible").first.evaluate(
            "(p) => ({widgets: p.querySelectorAll('.jupyter-widgets').length,"
            " images: p.querySelectorAll('.jp-OutputArea-output .jp-RenderedImage img').length})"
        )
        if counts["widgets"] == 0:
            problems.append(
                f"the page shows no widget at all ({counts['images']} static picture(s))"
            )
        raise BrowserTestError(
            f"{path}: not every explorer was rendered {EXPLORERS_TIMEOUT:.0f} s after Run All: "
            + "; ".join(
                f"cell {cell} ({heads[cell]!r}) displayed {expected[cell]} explorer(s), the page "
                f"renders {shown[cell]}"
                for cell in missing
            )
            + (" - the page shows: " + _with_cell_heads(problems, heads) if problems else "")
            + f". {WIDGET_HINT}"
        )
    panel = page.locator(".jp-NotebookPanel:visible").first
    for explorer in seen["explorers"]:
        root = panel.locator(".course-explorer").nth(explorer["nth"])
        cell = explorer["cell"]
        with failures_name(
            f"{path}, cell {cell} ({heads.get(cell, '?')!r}), {explorer['kind']} explorer"
        ):
            root.scroll_into_view_if_needed(timeout=10_000)
            wait_canvas_image(root, timeout=15)
    for figure in seen["figures"]:
        if figure["inExplorer"]:
            continue
        cell = figure["cell"]
        with failures_name(f"{path}, cell {cell} ({heads.get(cell, '?')!r}), ipympl figure"):
            scope = panel.locator(".jupyter-matplotlib").nth(figure["nth"])
            scope.scroll_into_view_if_needed(timeout=10_000)
            wait_canvas_image(scope, timeout=15)
    return seen["explorers"]


def _readout_difference(shown, expected) -> float:
    return float(np.max(np.abs(np.asarray(shown, dtype=float) - np.asarray(expected))))


def assert_axis_angle_readout_matches_library(state: dict, when: str) -> None:
    """The matrix readout is matrix_from_axis_angle(k, phi) for the sliders shown: the axis' polar
    angle from Z_A, its azimuth from X_A (k = cartesian_from_spherical((1, polar, azimuth))) and
    phi, in degrees."""
    import course_lib

    polar, azimuth, phi = state["values"]
    k = course_lib.cartesian_from_spherical([1.0, np.radians(polar), np.radians(azimuth)])
    expected = course_lib.matrix_from_axis_angle(k, np.radians(phi))
    worst = _readout_difference(state["matrix"], expected)
    assert worst <= READOUT_TOL, (
        f"{when}: the matrix readout {state['matrix_text']} does not match "
        f"course_lib.matrix_from_axis_angle(k={np.round(k, 4).tolist()}, phi={phi} deg) for the "
        f"sliders polar {polar} deg, azimuth {azimuth} deg = {np.round(expected, 4).tolist()} "
        f"(largest difference {worst:.2g})"
    )


def quaternion_explorer_ends() -> tuple[np.ndarray, np.ndarray]:
    """q0 and q1 of ``quaternion_explorer()`` called without arguments (its defaults)."""
    import inspect

    from course_lib.widgets import quaternion_explorer

    params = inspect.signature(quaternion_explorer).parameters
    return (np.asarray(params["q0"].default, float), np.asarray(params["q1"].default, float))


def assert_quaternion_readout_matches_library(state: dict, when: str) -> None:
    """The quaternion readout is course_lib.slerp(q0, q1, t) (e0 >= 0) for the t shown, with the
    explorer's default q0, q1; the matrix readout is its matrix_from_euler_parameters."""
    import course_lib

    (t,) = state["values"]
    q0, q1 = quaternion_explorer_ends()
    q = np.asarray(course_lib.slerp(q0, q1, t), dtype=float)
    q = -q if q[0] < 0 else q
    assert state["quaternion"] is not None and len(state["quaternion"]) == 4, (
        f"{when}: the quaternion readout (.course-quaternion td[data-index]) shows "
        f"{state['quaternion_text']}, expected 4 entries"
    )
    worst = _readout_difference(state["quaternion"], q)
    assert worst <= READOUT_TOL, (
        f"{when}: the quaternion readout {state['quaternion_text']} does not match "
        f"course_lib.slerp({np.round(q0, 4).tolist()}, {np.round(q1, 4).tolist()}, t={t}) = "
        f"{np.round(q, 4).tolist()} (largest difference {worst:.2g}; q0, q1 are the defaults "
        "of quaternion_explorer(): does the notebook pass others?)"
    )
    expected = course_lib.matrix_from_euler_parameters(q)
    worst = _readout_difference(state["matrix"], expected)
    assert worst <= READOUT_TOL, (
        f"{when}: the matrix readout {state['matrix_text']} does not match "
        f"course_lib.matrix_from_euler_parameters({np.round(q, 4).tolist()}) = "
        f"{np.round(expected, 4).tolist()} (largest difference {worst:.2g})"
    )


@dataclasses.dataclass(frozen=True)
class DrivenExplorer:
    """How to drive the first explorer of a kind in a notebook (hooks from course_lib.widgets)."""

    kind: str  # "axis-angle" -> .course-axis-angle-explorer
    sliders: int  # how many sliders it has
    slider: int  # the one moved by the keys
    slider_name: str
    step: float  # its step (widgets.py)
    readout: str  # the readout watched for the latency
    check: object  # (state, when) -> None, asserts the readouts against the library


DRIVEN = {
    AXIS_ANGLE_NOTEBOOK: DrivenExplorer(
        kind="axis-angle",
        sliders=3,  # polar angle of the axis from Z_A, its azimuth from X_A, phi
        slider=2,
        slider_name="rotation angle phi",
        step=1.0,
        readout=".course-matrix",
        check=assert_axis_angle_readout_matches_library,
    ),
    QUATERNION_NOTEBOOK: DrivenExplorer(
        kind="quaternion",
        sliders=1,  # t, from q0 (t = 0) to q1 (t = 1)
        slider=0,
        slider_name="slerp parameter t",
        step=0.01,
        readout=".course-quaternion",
        check=assert_quaternion_readout_matches_library,
    ),
}


def drive_explorer(page, path: str, how: DrivenExplorer, meant_to_raise, report: list) -> None:
    """Move one slider of the first explorer of ``how.kind`` with DRIVEN_MOVES arrow keys; after
    each, the figure's image and the watched readout change within 2 s and the readouts match
    the library. Saves screenshots before and after; reports the median latencies."""
    tag = f"{Path(path).stem}-{how.kind}"
    name = f"{how.kind} explorer"
    root = first_explorer(page, selector=f".course-{how.kind}-explorer", name=name)
    wait_canvas_image(root, timeout=15)
    state = explorer_state(root, how.sliders)
    how.check(state, f"{path}, {name}, before any move")
    before_shot = save_screenshot(root, f"{tag}-explorer-before.png")

    # One step at a time, away from the nearer end of the slider's range.
    slider = state["sliders"][how.slider]
    room = slider["exact"] + DRIVEN_MOVES * how.step <= slider["max"] + 1e-9
    key, sign = ("ArrowRight", 1) if room else ("ArrowLeft", -1)
    image_ms, readout_ms = [], []
    for move in range(DRIVEN_MOVES):
        when = f"{path}, {name}, move {move + 1} ({key} on slider {how.slider})"
        result = move_slider(
            page, root, how.slider, key, timeout=2.0, readout=how.readout, sliders=how.sliders
        )
        before, after = result["before"]["values"], result["after"]["values"]
        moved = after[how.slider] - before[how.slider]
        assert abs(moved - sign * how.step) <= 1e-6 * max(1.0, how.step), (
            f"{when}: the slider went from {before[how.slider]} to {after[how.slider]}, "
            f"expected one step of {sign * how.step}"
        )
        others = [v for i, v in enumerate(after) if i != how.slider]
        assert others == [v for i, v in enumerate(before) if i != how.slider], (
            f"{when}: another slider moved too ({before} -> {after})"
        )
        how.check(result["after"], when)
        image_ms.append(result["image_ms"])
        readout_ms.append(result["readout_ms"])

    after_shot = save_screenshot(root, f"{tag}-explorer-after.png")
    problems = visible_problems(page, skip_cells=meant_to_raise)
    assert not problems, f"{path} after the slider moves: " + "; ".join(problems)
    report.append(
        f"{tag}: slider {how.slider} ({how.slider_name}) by {key} -> updated figure image: "
        f"median {statistics.median(image_ms):.0f} ms over {DRIVEN_MOVES} key presses (min "
        f"{min(image_ms):.0f}, max {max(image_ms):.0f}); -> {how.readout} readout: median "
        f"{statistics.median(readout_ms):.0f} ms; load average {os.getloadavg()[0]:.1f}"
    )
    report.append(f"{tag}: screenshots {before_shot} and {after_shot.name}")


#: Run with Restart & Run All and these same checks by test_explorer_screens (its run-all test
#: at 1280x800), so not a second time here.
RUN_ALL_ELSEWHERE = {
    "notebooks/01_rigid_body_and_position.ipynb",
    "notebooks/10_summary.ipynb",
}
ALL_COURSE_NOTEBOOKS = sorted(
    {p.relative_to(REPO_ROOT).as_posix() for p in (REPO_ROOT / "notebooks").glob("*.ipynb")}
    | set(DRIVEN)  # a driven notebook that is gone fails in require_notebook, not silently
    | {EULER_NOTEBOOK}
)
COURSE_NOTEBOOKS = [p for p in ALL_COURSE_NOTEBOOKS if p not in RUN_ALL_ELSEWHERE]


def check_notebook_after_run_all(
    page, path: str, state: dict, report: list, ran_s: float, how: str = "open + Run All"
):
    """What every course notebook must show after Run All at 1280x800 (file browser open): no
    error output, no widget error, no widget or figure shown as text; every explorer rendered
    with its picture painted; nothing clipped at 1280x800, 1366x768 and 1920x1080 and the
    readouts next to the picture at 1920 (screenshots of every explorer and animation); in 04
    and 09 the first axis-angle or quaternion explorer driven by the keyboard (``DRIVEN``), in
    06 the first dice explorer (``drive_dice_explorer``)."""
    meant_to_raise = [c["index"] for c in state["cells"] if c["expectsError"]]
    explorers = check_every_explorer(page, path, state, meant_to_raise)
    problems = visible_problems(page, skip_cells=meant_to_raise)
    heads = {c["index"]: c["head"] for c in state["cells"]}
    assert not problems, f"{path} after Run All: " + _with_cell_heads(problems, heads)
    report.append(
        f"{Path(path).stem}: {how} {ran_s:.1f} s, no errors; "
        f"{len(explorers)} explorer(s) painted"
        + (
            ": " + ", ".join(f"{e['kind']} in cell {e['cell']}" for e in explorers)
            if explorers
            else ""
        )
    )
    with failures_name(path):
        check_explorer_screens(page, path)  # 1280x800, 1366x768, 1920x1080; screenshots
    if path in DRIVEN:
        drive_explorer(page, path, DRIVEN[path], meant_to_raise, report)
    if path == EULER_NOTEBOOK:
        drive_dice_explorer(page, path, meant_to_raise, report, Path(path).stem, ran_s)


@pytest.mark.parametrize("path", COURSE_NOTEBOOKS, ids=lambda path: Path(path).stem)
def test_notebook_runs_and_its_explorers_work(lab_page, jupyter_server, browser_report, path):
    """Run All, then :func:`check_notebook_after_run_all`."""
    require_notebook(path)
    lab_page.set_viewport_size({"width": 1280, "height": 800})  # file browser open
    t0 = time.monotonic()
    with failures_name(path):
        state = run_notebook_state(lab_page, jupyter_server, path, run_timeout=120)
    check_notebook_after_run_all(lab_page, path, state, browser_report, ran_s=time.monotonic() - t0)


def test_every_course_notebook_is_run_in_the_browser():
    """The notebooks left out above are the run-all test's, which does the same checks."""
    from test_explorer_screens import RUN_ALL_NOTEBOOKS

    assert RUN_ALL_ELSEWHERE <= set(RUN_ALL_NOTEBOOKS)
    assert set(COURSE_NOTEBOOKS) | set(RUN_ALL_NOTEBOOKS) == set(ALL_COURSE_NOTEBOOKS)


# ----------------------------------------------------------------------------------------------
# The harness on its own fixtures (so that a failure above can be told from a harness failure)
# ----------------------------------------------------------------------------------------------


def test_harness_on_a_fixture_explorer(lab_page, jupyter_server, browser_report):
    check_dice_explorer(
        lab_page,
        jupyter_server,
        EXPLORER_FIXTURE,
        run_timeout=60,
        report=browser_report,
        tag="fixture",
    )


def test_detectors_fire_on_the_failures_students_meet(lab_page, jupyter_server):
    open_notebook(lab_page, jupyter_server, BROKEN_OUTPUTS)
    wait_kernel_ready(lab_page, BROKEN_OUTPUTS, timeout=60)
    run_all_cells(lab_page)
    state = wait_all_cells_ran(lab_page, BROKEN_OUTPUTS, timeout=60, fail_on_error=False)
    assert any(e["ename"] == "ValueError" for c in state["cells"] for e in c["errors"])
    lab_page.locator("text=Error displaying widget").first.wait_for(timeout=10_000)

    meant_to_raise = [c["index"] for c in state["cells"] if c["expectsError"]]
    assert len(meant_to_raise) == 1
    assert "KeyError" in " ".join(visible_problems(lab_page))
    problems = visible_problems(lab_page, skip_cells=meant_to_raise)
    text = " | ".join(problems)
    assert "KeyError" not in text, text
    assert "Error displaying widget" in text, text
    assert "an ipympl figure is shown as text" in text, text
    assert "traceback ending 'ValueError: deliberate error" in text, text
    assert "an explorer shows an error in its update: 'ZeroDivisionError" in text, text
    assert "warning" not in text, f"a warning was taken for a problem: {text}"
    panel = lab_page.locator(".jp-NotebookPanel:visible").first
    assert canvas_render_state(panel)["state"] == "text"
    with pytest.raises(BrowserTestError, match="not shown as an image.*text"):
        wait_canvas_image(panel, timeout=2)
    with pytest.raises(BrowserTestError, match="no dice explorer"):
        first_explorer(lab_page, timeout=1)


def test_a_dead_kernel_fails_the_wait_at_once(lab_page, jupyter_server):
    open_notebook(lab_page, jupyter_server, KERNEL_DIES)
    wait_kernel_ready(lab_page, KERNEL_DIES, timeout=60)
    run_all_cells(lab_page)
    t0 = time.monotonic()
    with pytest.raises(KernelDied, match="the kernel died"):
        wait_all_cells_ran(lab_page, KERNEL_DIES, timeout=60)
    assert time.monotonic() - t0 < 30
    assert "the kernel died" in (kernel_trouble(lab_page) or "")


@pytest.mark.parametrize(
    ("plugin", "expected"),
    [
        ("anywidget", "Failed to load model class 'AnyModel'"),
        ("@jupyter-widgets/jupyterlab-manager", "the page shows no widget at all"),
    ],
    ids=["picture-frontend-missing", "widget-manager-missing"],
)
def test_a_missing_widget_frontend_fails_with_a_clear_message(
    lab_page, jupyter_server, plugin, expected
):
    config = disable_lab_plugins(jupyter_server, [plugin])
    try:
        with pytest.raises(BrowserTestError, match="widget frontend seems missing") as failure:
            run_notebook(lab_page, jupyter_server, EXPLORER_FIXTURE, run_timeout=60)
            root = first_explorer(lab_page, timeout=5)
            wait_canvas_image(root, timeout=10)
    finally:
        config.unlink()
    assert expected in str(failure.value)
