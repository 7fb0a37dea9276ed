"""The course in a hub-like server environment: repo2docker's pinned server stack, then the
course's requirements on top, as a Binder or JupyterHub image built by repo2docker has them.

repo2docker's base environment (its conda lock file for this Python) pins the server side:
JupyterLab 4.4.x, Notebook 7.4.x, jupyter_server, ipywidgets, ipykernel. This test installs
those exact versions with pip into a separate virtual environment, cached in
``.cache/hub-server-env`` (git-ignored; rebuilt when the pins or the course's requirement files
change, so a rerun starts at once), then runs repo2docker's two build steps on top:
``pip install -r requirements.txt`` and ``pip install .``. Then:

* the requirements must have lifted JupyterLab to 4.5 or newer and Notebook to 7.5 or newer (in
  JupyterLab 4.4 off-screen cells are taken out of the page, and explorers further down a
  notebook never render), and ``pip check`` must find no broken requirement;
* in Chromium, on a JupyterLab server started from that environment (the browser tests'
  harness), the Euler-angle notebook runs to the end with no error, every explorer it displays
  is rendered with its picture painted, and a key press on the dice explorer's slider
  changes its figure and its matrix readout;
* the server has the course's JupyterLab setting (``jupyter/overrides.d/course_lib.json``,
  installed by ``pip install .``): widget messages are not sent to kernel subshells. Without it,
  under repo2docker's ipykernel 7.0.1, notebook 06 fails in this test with matplotlib mathtext
  ``ParseException`` errors: an explorer's redraw on a subshell thread races the next cell's
  figure on the main thread.

What repo2docker's image also has and this environment has not: conda's Python, jupyterhub's
single-user server, jupyter-resource-usage and jupyter-offlinenotebook.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
from packaging.version import Version

REPO_ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO_ROOT / "tests" / "browser"))

from fixture_notebooks import copy_course_notebooks  # noqa: E402
from jupyter_harness import (  # noqa: E402
    JupyterServer,
    first_explorer,
    move_slider,
    save_screenshot,
    visible_problems,
    wait_canvas_image,
)
from test_notebooks_in_browser import (  # noqa: E402
    _with_cell_heads,
    check_every_explorer,
    run_notebook_state,
)

pytestmark = [pytest.mark.browser, pytest.mark.slow]

CACHE = REPO_ROOT / ".cache" / "hub-server-env"
OVERRIDES = "jupyter/overrides.d/course_lib.json"
SERVER_CONFIG = "jupyter/jupyter_server_config.d/course_lib.json"
PAGE_CONFIG = "jupyter/labconfig/page_config.d/course_lib.json"
FAVICON_BUSY = "@jupyterlab/application-extension:faviconbusy"
KERNELS_SETTINGS = "@jupyterlab/apputils-extension:kernels-settings"
NOTEBOOK = "notebooks/06_euler_angles.ipynb"
#: The server stack as repo2docker's lock file names it (conda names), pip names beside.
SERVER_STACK = {
    "jupyterlab": "jupyterlab",
    "notebook": "notebook",
    "jupyter_server": "jupyter-server",
    "jupyterlab_server": "jupyterlab-server",
    "notebook-shim": "notebook-shim",
    "ipywidgets": "ipywidgets",
    "jupyterlab_widgets": "jupyterlab-widgets",
    "widgetsnbextension": "widgetsnbextension",
    "ipykernel": "ipykernel",
}


def repo2docker_pins() -> tuple[Path, dict[str, str]]:
    """repo2docker's lock file for this Python (else 3.12) and its server-stack pins."""
    try:
        import repo2docker
    except ImportError:
        reason = "hub test skipped: repo2docker is missing (pip install -e '.[test]')"
        if os.environ.get("CI") == "true":
            pytest.fail(reason + " (under CI a skip is a failure)")
        pytest.skip(reason)
    folder = Path(repo2docker.__file__).parent / "buildpacks" / "conda"
    version = f"{sys.version_info.major}.{sys.version_info.minor}"
    lock = folder / f"environment.py-{version}-linux-64.lock"
    if not lock.is_file():
        lock = folder / "environment.py-3.12-linux-64.lock"
    text = lock.read_text()
    pins = {}
    for conda_name, pip_name in SERVER_STACK.items():
        match = re.search(rf"/{re.escape(conda_name)}-(\d[\w.]*)-[^/-]+\.conda", text)
        if match:
            pins[pip_name] = match.group(1)
    assert "jupyterlab" in pins and "notebook" in pins, f"{lock.name} pins no JupyterLab/Notebook"
    return lock, pins


def installed_versions(python: Path, names) -> dict[str, str]:
    script = (
        "import importlib.metadata as m, json, sys\n"
        "out = {}\n"
        "for n in sys.argv[1:]:\n"
        "    try: out[n] = m.version(n)\n"
        "    except m.PackageNotFoundError: out[n] = None\n"
        "print(json.dumps(out))"
    )
    proc = subprocess.run([str(python), "-c", script, *names], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


def _pip(python: Path, args: list[str], log: Path) -> None:
    cmd = [str(python), "-m", "pip", "install", "--disable-pip-version-check", *args]
    with log.open("a") as out:
        out.write(f"\n$ {' '.join(cmd)}\n")
        out.flush()
        proc = subprocess.run(cmd, cwd=REPO_ROOT, stdout=out, stderr=subprocess.STDOUT)
    if proc.returncode != 0:
        tail = "\n".join(log.read_text().splitlines()[-30:])
        pytest.fail(f"pip install {' '.join(args)} failed in the hub environment:\n{tail}")


@pytest.fixture(scope="module")
def hub_env(deploy_report) -> dict:
    """The hub-like server environment (built once, then reused while its inputs are the same)."""
    lock, pins = repo2docker_pins()
    inputs = [
        REPO_ROOT / name
        for name in (
            "requirements.txt",
            "environment.txt",
            "pyproject.toml",
            OVERRIDES,
            SERVER_CONFIG,
        )
    ]
    key = hashlib.sha256(
        json.dumps([sys.version, pins] + [p.read_text() for p in inputs]).encode()
    ).hexdigest()
    python = CACHE / "bin" / "python"
    stamp = CACHE / ".course-hub-env.json"
    t0 = time.monotonic()
    reused = stamp.is_file() and python.exists() and json.loads(stamp.read_text())["key"] == key
    if not reused:
        shutil.rmtree(CACHE, ignore_errors=True)
        CACHE.parent.mkdir(parents=True, exist_ok=True)
        subprocess.run([sys.executable, "-m", "venv", str(CACHE)], check=True)
        log = CACHE / "pip.log"
        # 1. repo2docker's server stack, exactly as pinned.
        _pip(python, ["--quiet", *(f"{n}=={v}" for n, v in pins.items())], log)
        base = installed_versions(python, pins)
        assert base == pins, f"the pinned server stack did not install as pinned: {base}"
        # 2. The course on top, as repo2docker's build steps install it.
        _pip(python, ["--quiet", "-r", "requirements.txt"], log)
        _pip(python, ["--quiet", "."], log)
        stamp.write_text(json.dumps({"key": key, "base": base, "lock": lock.name}))
    info = json.loads(stamp.read_text())
    now = installed_versions(
        python, ["jupyterlab", "notebook", "ipympl", "anywidget", "jupyterlab-widgets"]
    )
    check = subprocess.run([str(python), "-m", "pip", "check"], capture_output=True, text=True)
    deploy_report.append(
        f"hub env ({'reused' if reused else 'built'} in {time.monotonic() - t0:.0f} s): "
        f"{info['lock']} pins jupyterlab {info['base']['jupyterlab']}, notebook "
        f"{info['base']['notebook']}; after requirements.txt: jupyterlab {now['jupyterlab']}, "
        f"notebook {now['notebook']}, ipympl {now['ipympl']}, jupyterlab_widgets "
        f"{now['jupyterlab-widgets']}"
    )
    return {"python": python, "base": info["base"], "now": now, "pip_check": check}


def test_requirements_lift_the_pinned_server_stack(hub_env):
    base, now = hub_env["base"], hub_env["now"]
    assert Version(base["jupyterlab"]) < Version("4.5"), (
        f"repo2docker now pins JupyterLab {base['jupyterlab']}: this test expects the 4.4 base"
    )
    assert Version(now["jupyterlab"]) >= Version("4.5"), (
        f"after requirements.txt JupyterLab is {now['jupyterlab']} (base {base['jupyterlab']})"
    )
    assert now["notebook"] is None or Version(now["notebook"]) >= Version("7.5"), (
        f"Notebook {now['notebook']} is left, which pins JupyterLab below 4.5"
    )
    missing = [n for n in ("ipympl", "anywidget", "jupyterlab-widgets") if not now[n]]
    assert not missing, f"missing in the hub environment: {missing}"
    check = hub_env["pip_check"]
    assert check.returncode == 0, f"pip check in the hub environment:\n{check.stdout}"


@pytest.fixture(scope="module")
def hub_server(hub_env, deploy_scratch):
    scratch = deploy_scratch / "hub"
    server = JupyterServer(scratch, python=str(hub_env["python"]))
    server.root.mkdir(parents=True, exist_ok=True)
    copy_course_notebooks(REPO_ROOT / "notebooks", server.root)
    try:
        server.start(timeout=90)
        yield server
    finally:
        server.stop()


def test_hub_server_sends_no_widget_message_to_a_subshell(hub_server):
    status, body = hub_server.api("GET", f"/lab/api/settings/{KERNELS_SETTINGS}")
    assert status == 200 and body, f"the settings API answered {status}"
    default = body["schema"]["properties"]["commsOverSubshells"]["default"]
    assert default == "disabled", (
        f"commsOverSubshells is {default!r} in the hub server: {OVERRIDES} is not installed in "
        "<env>/share/jupyter/lab/settings/overrides.d (it comes with `pip install .`)"
    )


def test_hub_server_loads_the_course_server_extension(hub_server):
    """``pip install .`` installs and enables course_lib.server_extension (kernel websockets
    without Nagle's delay) for the hub's server."""
    log = hub_server.log_path.read_text(errors="replace")
    assert "kernel websockets send without Nagle's delay" in log, (
        f"the hub server did not load course_lib.server_extension ({SERVER_CONFIG} is not in "
        f"<env>/etc/jupyter/jupyter_server_config.d):\n{hub_server.log_tail()}"
    )


def test_hub_server_serves_jupyterlab_without_the_busy_favicon(hub_server):
    """``pip install .`` installs the course's page config: the page JupyterLab serves disables
    the plugin that re-requested the tab icon on every slider move."""
    import urllib.request

    request = urllib.request.Request(hub_server.url("/lab"))
    request.add_header("Authorization", f"token {hub_server.token}")
    with urllib.request.urlopen(request, timeout=10) as response:
        html = response.read().decode()
    match = re.search(
        r'<script id="jupyter-config-data" type="application/json">(.*?)</script>', html, re.S
    )
    assert match, "the hub server's /lab page has no jupyter-config-data"
    disabled = json.loads(match.group(1)).get("disabledExtensions", [])
    assert FAVICON_BUSY in disabled, (
        f"the hub server's JupyterLab still has {FAVICON_BUSY} ({PAGE_CONFIG} is not in "
        f"<env>/etc/jupyter/labconfig/page_config.d; it comes with `pip install .`); disabled: "
        f"{disabled}"
    )


def test_explorers_render_in_the_hub_environment(chromium, hub_server, hub_env, deploy_report):
    page = chromium.new_page()
    page.set_default_timeout(15_000)
    try:
        state = run_notebook_state(page, hub_server, NOTEBOOK, run_timeout=180)
        meant_to_raise = [c["index"] for c in state["cells"] if c["expectsError"]]
        explorers = check_every_explorer(page, NOTEBOOK, state, meant_to_raise)
        assert explorers, f"{NOTEBOOK} rendered no explorer in the hub environment"
        problems = visible_problems(page, skip_cells=meant_to_raise)
        heads = {c["index"]: c["head"] for c in state["cells"]}
        assert not problems, f"{NOTEBOOK} after Run All: " + _with_cell_heads(problems, heads)

        root = first_explorer(page)
        wait_canvas_image(root, timeout=15)
        result = move_slider(page, root, 0, "ArrowRight", timeout=5.0)
        assert result["after"]["matrix_text"] != result["before"]["matrix_text"]
        shot = save_screenshot(root, "hub-env-06-explorer.png")
        deploy_report.append(
            f"hub env: {NOTEBOOK} ran with JupyterLab {hub_env['now']['jupyterlab']}; "
            f"{len(explorers)} explorer(s) rendered and painted, a slider key turned the dice; "
            f"{shot}"
        )
    finally:
        page.close()
        hub_server.shutdown_kernels()
