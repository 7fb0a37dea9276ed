"""What the explorers show on the screen: never blank, never torn, never stale, never clipped.

Issue 12. These tests compare the browser's picture of an explorer with the kernel's own
complete render of the same figure state (``course_lib.widgets._reference_png``, a ``savefig``
that does not go through the path that sends pictures to the browser), pixel by pixel with a
tolerance for antialiasing (``picture_difference``): a canvas that stays empty, a picture torn
into differences painted on nothing, or a ghost of an old label all fail.

* Run All on 01 and 10 (the notebooks whose cells set sliders right after the explorer is
  shown), ``REPEATS`` times each with a fresh kernel, at 1280x800 and 1920x1080: every explorer
  shows a complete picture equal to the kernel's; after key presses it still is; and the
  values the cells set are still the kernel's and the browser's (no rounding echo undid them).
* At 1280x800, after the last Run All, 01 and 10 get the checks every course notebook gets in
  ``test_notebooks_in_browser`` (``check_notebook_after_run_all``: no error or widget problem,
  every explorer painted, nothing clipped at three screen sizes, screenshots), which therefore
  does not run them a second time.
* The explorers start exactly where the notebooks say (Example 2: polar 35.2644°, the readout
  with the slide's digits; Example 2's Z-Y-Z angles); every slider track has the same length,
  at most 1.5° per pixel; the layout moves at most 4 px when the gimbal-lock note toggles.

The issue asks for 20 Run Alls per notebook and size; ``REPEATS`` (environment variable
``COURSE_BROWSER_REPEATS``, default 2; 20 for the issue's count) keeps the default run shorter.
The first run opens the notebook; every later one is Kernel > Restart Kernel and Run All Cells
in the same page (no reload of JupyterLab), as a student restarts. One run of 01 or 10 with its
checks took 16-29 s on the shared 2-core machine at load 6-11 (the summary prints it), so the
issue's 80 runs do not fit in a 6-minute suite there. The key-press latencies and the kernel's
time per update are printed in the terminal summary (not asserted: the machine is shared).
"""

from __future__ import annotations

import os
import statistics
import time
from pathlib import Path

import pytest
from fixture_notebooks import EXPLORER_STARTS
from jupyter_harness import (
    ARTIFACTS_DIR,
    BrowserTestError,
    browser_picture,
    cpu_busy_since,
    cpu_times,
    explorer_boxes,
    explorer_state,
    explorers_on_page,
    kernel_exec,
    kernel_picture,
    move_slider,
    open_notebook,
    picture_difference,
    restart_and_run_all,
    run_all_cells,
    save_screenshot,
    visible_problems,
    wait_all_cells_ran,
    wait_canvas_image,
    wait_kernel_ready,
    wait_machine_quiet,
    wait_page_quiet,
)
from test_notebooks_in_browser import check_notebook_after_run_all

pytestmark = [pytest.mark.browser, pytest.mark.slow]

REPEATS = int(os.environ.get("COURSE_BROWSER_REPEATS", "2"))
SIZES = [(1280, 800), (1920, 1080)]
RUN_ALL_NOTEBOOKS = ["notebooks/01_rigid_body_and_position.ipynb", "notebooks/10_summary.ipynb"]
# What the cells after the explorer leave in it: (slider index, value) of its first explorer.
LEFT_BY_THE_CELLS = {
    "notebooks/01_rigid_body_and_position.ipynb": [(2, 120.0)],
    "notebooks/10_summary.ipynb": [(0, 60.0), (1, 45.0), (2, -75.0)],
}
MATCH_TIMEOUT = 10.0  # s for the browser's picture to equal the kernel's after a change
MAX_UNMATCHED = 40  # pixels without a close match (a ghost label is a few hundred)
KEY_MOVES = 11


def _kernel_values(page, path: str, model_id: str) -> list[float]:
    code = (
        "from course_lib.widgets import _BY_MODEL_ID as _course_x\n"
        f"print(*[float(s.value) for s in _course_x[{model_id!r}].sliders])"
    )
    return [float(v) for v in kernel_exec(page, path, code).split()]


def _kernel_update_ms(page, path: str, model_id: str) -> tuple[float, float]:
    """Median wall-clock and main-thread CPU time of ``update()`` (compute, readouts, picture)
    over 20 calls in the live kernel, after 5 warm-up calls. The wall clock also counts the
    kernel's IOPub thread sending the messages and waiting for a core."""
    code = (
        "import time as _t, statistics as _st\n"
        "from course_lib.widgets import _BY_MODEL_ID as _course_x\n"
        f"_e = _course_x[{model_id!r}]\n"
        "_d, _c = [], []\n"
        "for _i in range(25):\n"
        "    _t0, _c0 = _t.perf_counter(), _t.thread_time(); _e.update()\n"
        "    if _i >= 5: _d.append(_t.perf_counter() - _t0); _c.append(_t.thread_time() - _c0)\n"
        "print(1000 * _st.median(_d), 1000 * _st.median(_c))"
    )
    wall, cpu = (float(v) for v in kernel_exec(page, path, code).split())
    return wall, cpu


def wait_picture_matches_kernel(page, path: str, root, model_id: str, what: str) -> float:
    """Wait until the browser's canvas equals the kernel's complete render; returns the seconds
    waited. Fails with the number of unmatched pixels and saves both pictures."""
    t0 = time.monotonic()
    state = wait_canvas_image(root, timeout=MATCH_TIMEOUT)
    expected = kernel_picture(page, path, model_id)
    unmatched = None
    while True:
        shown = browser_picture(root)
        unmatched = picture_difference(shown, expected)
        if unmatched <= MAX_UNMATCHED:
            return time.monotonic() - t0
        if time.monotonic() - t0 > MATCH_TIMEOUT:
            break
        time.sleep(0.25)
    from PIL import Image

    stem = f"torn-{Path(path).stem}-{int(time.time())}"
    out = Path(save_screenshot(root, f"{stem}-screen.png")).parent
    Image.fromarray(shown).save(out / f"{stem}-browser.png")
    Image.fromarray(expected).save(out / f"{stem}-kernel.png")
    raise BrowserTestError(
        f"{what}: the browser's picture is not the kernel's render of the same state "
        f"{MATCH_TIMEOUT:.0f} s later: {unmatched} pixels without a match (canvas {state}); "
        f"pictures saved as {out / stem}-*.png"
    )


def _explorers_with_ids(page, state: dict) -> list[dict]:
    """The DOM explorers of the panel, each with the model id of its root box."""
    seen = explorers_on_page(page)["explorers"]
    ids = {c["index"]: list(c["explorerIds"]) for c in state["cells"]}
    out = []
    for e in seen:
        queue = ids.get(e["cell"]) or []
        if queue:
            out.append({**e, "model_id": queue.pop(0)})
    return out


def _open_and_run(page, server, path: str) -> dict:
    open_notebook(page, server, path)
    wait_kernel_ready(page, path, timeout=60)
    run_all_cells(page)
    return wait_all_cells_ran(page, path, timeout=120)


@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
@pytest.mark.parametrize("path", RUN_ALL_NOTEBOOKS, ids=lambda p: Path(p).stem)
def test_run_all_never_leaves_a_blank_torn_or_stale_explorer(
    lab_page, jupyter_server, browser_report, path, size
):
    page = lab_page
    page.set_viewport_size({"width": size[0], "height": size[1]})
    tag = f"{Path(path).stem}-{size[0]}"
    waits, image_ms, kernel_ms, run_s = [], [], [], []
    for run in range(REPEATS):
        t_run = time.monotonic()
        if run:  # a fresh kernel in the same page: Kernel > Restart Kernel and Run All Cells
            restart_and_run_all(page, path)
            state = wait_all_cells_ran(page, path, timeout=120)
        else:
            state = _open_and_run(page, jupyter_server, path)
        expected = sum(c["explorers"] for c in state["cells"])
        # The widget views render a moment after the kernel's outputs arrived (on a loaded
        # machine, seconds): wait for them as for the picture, at most MATCH_TIMEOUT.
        deadline = time.monotonic() + MATCH_TIMEOUT
        explorers = _explorers_with_ids(page, state)
        while len(explorers) < expected and time.monotonic() < deadline:
            time.sleep(0.2)
            explorers = _explorers_with_ids(page, state)
        assert len(explorers) == expected, (
            f"{path} run {run + 1}: {expected} explorer(s) displayed, {len(explorers)} rendered "
            f"{MATCH_TIMEOUT:.0f} s after Run All"
        )
        panel = page.locator(".jp-NotebookPanel:visible").first
        for e in explorers:
            root = panel.locator(".course-explorer").nth(e["nth"])
            root.scroll_into_view_if_needed(timeout=10_000)
            what = (
                f"{path} at {size[0]}x{size[1]}, run {run + 1}, {e['kind']} explorer "
                f"(cell {e['cell']})"
            )
            waits.append(wait_picture_matches_kernel(page, path, root, e["model_id"], what))
        problems = visible_problems(page)
        assert not problems, f"{path} run {run + 1}: " + "; ".join(problems)

        # The values the cells set are what the kernel and the browser hold (no echo undid them).
        first = explorers[0]
        root = panel.locator(".course-explorer").nth(first["nth"])
        time.sleep(0.5)  # room for a late echo from the browser (a round trip takes ~10 ms)
        held = _kernel_values(page, path, first["model_id"])
        n = len(held)
        shown = explorer_state(root, n)["values"]
        for i, value in LEFT_BY_THE_CELLS[path]:
            assert held[i] == value and shown[i] == value, (
                f"{path} run {run + 1}: a cell left slider {i} at {value}, but the kernel holds "
                f"{held[i]} and the browser shows {shown[i]} (the browser's echo undid the cell?)"
            )
        run_s.append(time.monotonic() - t_run)

    # After key presses the picture is still the kernel's complete render. The presses are
    # timed once the page has settled (JupyterLab typesets and lays out the notebook for a few
    # seconds after Run All) and the machine has calmed down (kernel, server and browser finish
    # their Run All work), as a student moving a slider meets it; how busy the CPUs were during
    # the presses is printed with the figure.
    settled = wait_page_quiet(page)
    machine = wait_machine_quiet()
    slider = explorer_state(root, n)["sliders"][0]
    key = "ArrowRight" if slider["exact"] + KEY_MOVES <= slider["max"] else "ArrowLeft"
    requests = []  # what the page asks the server for meanwhile (JupyterLab's busy tab icon?)
    page.on("request", requests.append)
    during = cpu_times()
    for _ in range(KEY_MOVES):
        image_ms.append(move_slider(page, root, 0, key, timeout=3.0, sliders=n)["image_ms"])
    busy = cpu_busy_since(during)
    page.remove_listener("request", requests.append)
    icons = [r.url for r in requests if "/favicon" in r.url]
    assert not icons, (
        f"{path}: during {KEY_MOVES} key presses the page requested {len(icons)} tab icon(s) "
        f"({icons[0]}): JupyterLab's busy favicon is on, which holds each new picture back "
        "(jupyter/labconfig/page_config.d/course_lib.json, installed by make setup, turns it off)"
    )
    wait_picture_matches_kernel(
        page, path, root, first["model_id"], f"{path} after {KEY_MOVES} x {key} on slider 0"
    )
    shot = save_screenshot(root, f"{tag}-explorer-after-keys.png")
    kernel_ms.append(_kernel_update_ms(page, path, first["model_id"]))
    line = (
        f"{tag}: median {statistics.median(image_ms):.0f} ms over {len(image_ms)} key presses, "
        f"kernel update {kernel_ms[0][0]:.1f} ms wall, {kernel_ms[0][1]:.1f} ms CPU, load average "
        f"{os.getloadavg()[0]:.1f}"
    )
    with open(ARTIFACTS_DIR / "latency.txt", "a") as f:  # printed by benchmarks/bench_explorers
        f.write(line + "\n")
    browser_report.append(
        f"{tag}: {REPEATS} Run All(s) (first {run_s[0]:.1f} s with opening the notebook, then "
        f"Restart Kernel and Run All Cells: median {statistics.median(run_s[1:] or run_s):.1f} s "
        f"each, checks included), every explorer equal to the kernel's render after "
        f"{max(waits):.1f} s at most; key press -> new canvas image median "
        f"{statistics.median(image_ms):.0f} ms (min {min(image_ms):.0f}, max {max(image_ms):.0f}; "
        f"target 50 ms; timed after {settled['waited']:.1f} s for a settled page"
        f"{'' if settled['quiet'] else ', which never came'} and {machine['waited']:.1f} s for "
        f"the machine to calm down (to {100 * machine['busy']:.0f}% of its 2 CPUs busy"
        f"{'' if machine['quiet'] else ', not below 35%'}); during the presses the CPUs were "
        f"{100 * busy:.0f}% busy, and the page made {len(requests)} request(s) to the server); "
        f"kernel update {kernel_ms[0][0]:.1f} ms wall, {kernel_ms[0][1]:.1f} ms "
        f"main-thread CPU (target 10 ms); load average "
        f"{os.getloadavg()[0]:.1f}; screenshot {shot.name}"
    )
    if size == (1280, 800):  # what every course notebook is checked for after Run All
        check_notebook_after_run_all(
            page, path, state, browser_report, run_s[-1], how="Restart & Run All (with checks)"
        )


def test_explorers_start_exactly_where_the_notebooks_say(lab_page, jupyter_server, browser_report):
    page = lab_page
    page.set_viewport_size({"width": 1280, "height": 800})
    state = _open_and_run(page, jupyter_server, EXPLORER_STARTS)
    explorers = _explorers_with_ids(page, state)
    assert [e["kind"] for e in explorers] == ["axis-angle", "euler", "euler", "quaternion"]
    panel = page.locator(".jp-NotebookPanel:visible").first
    roots = [panel.locator(".course-explorer").nth(e["nth"]) for e in explorers]
    for e, root in zip(explorers, roots):
        root.scroll_into_view_if_needed()
        wait_picture_matches_kernel(
            page, EXPLORER_STARTS, root, e["model_id"], f"fixture {e['kind']} explorer"
        )

    # Example 2's axis: polar 35.2644°, k = (-0.4082, -0.4082, 0.8165) as on the slide.
    axis = explorer_state(roots[0], 3)
    assert [s["text"] for s in axis["sliders"]] == ["35.2644°", "-135°", "90°"]
    text = roots[0].locator(".course-axis").text_content()
    assert "(-0.4082, -0.4082, 0.8165)" in text, text
    # Example 2's body Z-Y-Z angles, to the notebook's 4 decimals.
    zyz = explorer_state(roots[1], 3)
    assert [s["text"] for s in zyz["sliders"]] == ["174.2315°", "48.1897°", "-95.7685°"]

    # Every slider track has the same length and start, and 1 px is at most 1.5 degrees.
    tracks = []
    for e, root in zip(explorers, roots):
        n = 1 if e["kind"] == "quaternion" else 3
        b = explorer_boxes(root)
        sliders = explorer_state(root, n)["sliders"]
        for t, s in zip(b["tracks"], sliders):
            tracks.append((round(t["w"]), round(t["x"] - b["canvas"]["x"])))
            if e["kind"] != "quaternion":
                assert (s["max"] - s["min"]) / t["w"] <= 1.5, (e["kind"], s, t)
    assert len({w for w, _ in tracks}) == 1 and len({x for _, x in tracks}) == 1, tracks

    # The gimbal-lock note has its space reserved: the layout moves by at most 4 px.
    lock_root = roots[2]
    before = explorer_boxes(lock_root)
    assert explorer_state(lock_root, 3)["gimbalLock"]["text"], "no gimbal lock at (30, 90, 20)"
    move_slider(page, lock_root, 1, "ArrowLeft", timeout=3.0)
    after = explorer_boxes(lock_root)
    assert not explorer_state(lock_root, 3)["gimbalLock"]["text"]
    moved = max(
        abs(a[k] - b[k])
        for a, b in zip(
            [before["canvas"], *before["readouts"]], [after["canvas"], *after["readouts"]]
        )
        for k in ("x", "y", "w")
    )
    assert moved <= 4, f"the layout moved by {moved:.0f} px when the gimbal-lock note went away"
    for e, root in zip(explorers, roots):
        save_screenshot(root, f"fixture-{e['kind']}-{e['cell']}-1280.png")
    browser_report.append(
        f"explorer starts: exact (polar 35.2644°, Z-Y-Z 174.2315/48.1897/-95.7685); slider tracks "
        f"{tracks[0][0]} px in every explorer; gimbal-lock note moved the layout {moved:.0f} px"
    )


def _kernel_view(page, path: str, model_id: str) -> dict:
    code = (
        "import json as _j\n"
        "from course_lib.widgets import _BY_MODEL_ID as _course_x\n"
        f"_e = _course_x[{model_id!r}]\n"
        "print(_j.dumps({'elev': float(_e.scene.ax.elev), 'azim': float(_e.scene.ax.azim),"
        " 'dpi': float(_e.figure.dpi), 'error': _e.error}))"
    )
    import json

    return json.loads(kernel_exec(page, path, code))


def _canvas_size(root) -> dict:
    return root.evaluate(
        "(r) => { const c = r.querySelector('.course-picture-canvas'); const b = "
        "c.getBoundingClientRect(); return {w: c.width, h: c.height, css: b.width, "
        "cssH: b.height, drawn: +(c.dataset.pictures || 0)}; }"
    )


def test_dragging_the_picture_turns_the_view(lab_page, jupyter_server, browser_report):
    """A drag on an explorer's picture turns the 3-D view in the kernel (matplotlib's own mouse
    rotation), and the browser then shows the kernel's render of the new camera."""
    page = lab_page
    page.set_viewport_size({"width": 1280, "height": 800})
    state = _open_and_run(page, jupyter_server, EXPLORER_STARTS)
    explorers = _explorers_with_ids(page, state)
    e = next(x for x in explorers if x["kind"] == "euler")
    root = page.locator(".jp-NotebookPanel:visible").first.locator(".course-explorer").nth(e["nth"])
    root.scroll_into_view_if_needed()
    wait_picture_matches_kernel(page, EXPLORER_STARTS, root, e["model_id"], "before the drag")
    before = _kernel_view(page, EXPLORER_STARTS, e["model_id"])
    drawn = _canvas_size(root)["drawn"]
    box = root.locator(".course-picture-canvas").bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 80, y + 30, steps=8)
    page.mouse.up()
    deadline = time.monotonic() + MATCH_TIMEOUT
    after = _kernel_view(page, EXPLORER_STARTS, e["model_id"])
    while (after["elev"], after["azim"]) == (before["elev"], before["azim"]):
        assert time.monotonic() < deadline, f"the drag did not turn the view: {after}"
        time.sleep(0.2)
        after = _kernel_view(page, EXPLORER_STARTS, e["model_id"])
    assert after["error"] is None, after["error"]
    waited = wait_picture_matches_kernel(
        page, EXPLORER_STARTS, root, e["model_id"], "after a drag on the picture"
    )
    assert _canvas_size(root)["drawn"] > drawn
    save_screenshot(root, "fixture-euler-after-drag-1280.png")
    browser_report.append(
        f"drag on the picture: the view turned from (elev {before['elev']:.1f}, azim "
        f"{before['azim']:.1f}) to ({after['elev']:.1f}, {after['azim']:.1f}); the browser showed "
        f"the kernel's render {waited:.1f} s later"
    )


def test_pictures_are_sharp_on_a_hidpi_screen(lab_page, jupyter_server, browser_report):
    """With a device pixel ratio of 2 the kernel renders twice the pixels; the picture keeps its
    size on screen and equals the kernel's render."""
    page = lab_page
    cdp = page.context.new_cdp_session(page)
    cdp.send(
        "Emulation.setDeviceMetricsOverride",
        {"width": 1280, "height": 800, "deviceScaleFactor": 2, "mobile": False},
    )
    try:
        state = _open_and_run(page, jupyter_server, EXPLORER_STARTS)
        assert page.evaluate("() => window.devicePixelRatio") == 2
        explorers = _explorers_with_ids(page, state)
        panel = page.locator(".jp-NotebookPanel:visible").first
        sizes = []
        for e in explorers:
            root = panel.locator(".course-explorer").nth(e["nth"])
            root.scroll_into_view_if_needed()
            deadline = time.monotonic() + MATCH_TIMEOUT
            while _kernel_view(page, EXPLORER_STARTS, e["model_id"])["dpi"] != 200.0:
                assert time.monotonic() < deadline, "the kernel never rendered at 2x"
                time.sleep(0.2)
            wait_picture_matches_kernel(
                page, EXPLORER_STARTS, root, e["model_id"], f"{e['kind']} explorer at 2x"
            )
            size = _canvas_size(root)
            assert (size["w"], size["h"]) == (2 * size["css"], 2 * size["cssH"]), size
            sizes.append(f"{e['kind']} {size['w']}x{size['h']} px in {size['css']:.0f} CSS px")
        save_screenshot(
            panel.locator(".course-explorer").nth(explorers[0]["nth"]), "fixture-2x.png"
        )
    finally:
        cdp.send("Emulation.clearDeviceMetricsOverride")
        cdp.detach()
    browser_report.append("device pixel ratio 2: " + "; ".join(sizes))
