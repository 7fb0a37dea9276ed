"""Harness for the browser tests: a private JupyterLab server, headless Chromium, page helpers.

The browser tests check what a student sees, which nbval cannot: that the widgets render, that
ipympl's frontend paints the figure as an image, and that moving a slider turns the dice.

* :class:`JupyterServer` starts ``python -m jupyterlab`` from the environment that runs the
  tests (under ``make test`` that is the project's ``.venv``) on 127.0.0.1, a free port and a
  random token, with every Jupyter/IPython/matplotlib directory inside a scratch folder. It stops
  the server through the REST API, then by killing its process group, and reports any process
  whose command line still names the scratch folder (kernels, Chromium) after killing it.
* :func:`launch_chromium` starts the system Chromium (Debian's ``chromium``) through Playwright
  with a fresh profile in the scratch folder.
* The page helpers open a notebook, wait (always with a bound) for the kernel, run all cells,
  wait for them to finish, and read what is on the screen. A dead kernel, a server that does not
  answer or a missing widget frontend end the wait at once with a clear message.

Everything here raises :class:`BrowserTestError` (an ``AssertionError``), so pytest reports a
failure with the message rather than an error deep inside Playwright.
"""

from __future__ import annotations

import json
import os
import re
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.parse
import urllib.request
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
ARTIFACTS_DIR = REPO_ROOT / "test-artifacts" / "browser"

CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
CHROMIUM_MISSING = (
    "browser test skipped: Chromium not found; install it with "
    "`sudo apt-get install chromium` (Debian/Ubuntu)"
)

WIDGET_HINT = (
    "the widget frontend seems missing or stale: reinstall the course environment "
    "(`python -m pip install -r environment.txt`, which brings jupyterlab_widgets and ipympl) "
    "and restart JupyterLab"
)

# A traceback in an output, as IPython renders one: "Traceback (most recent call last)" or a
# line that starts with the exception's name ("NameError: ...", "SyntaxError: ..."). Warnings
# ("file.py:12: UserWarning: ...") start with a path and do not match.
TRACEBACK_RE = re.compile(
    r"Traceback \(most recent call last\)|^\s*[A-Za-z_][\w.]*(?:Error|Exception|Exit)\b\s*:",
    re.MULTILINE,
)
# A widget or an ipympl canvas that the frontend did not render shows its text/plain repr.
WIDGET_AS_TEXT_RE = re.compile(
    r"^(?:Canvas|VBox|HBox|Box|GridBox|AppLayout|IntSlider|FloatSlider|Dropdown|ToggleButtons"
    r"|HTML|Output)\(",
    re.MULTILINE,
)


class BrowserTestError(AssertionError):
    """A browser-test failure with a message meant for a person."""


class ServerDidNotStart(BrowserTestError):
    """The Jupyter server exited or did not answer /api/status in time."""


class KernelDied(BrowserTestError):
    """The notebook's kernel died (JupyterLab shows "Kernel Restarting" or "Dead")."""


class NotebookError(BrowserTestError):
    """A cell produced an error output."""


# --------------------------------------------------------------------------------------------
# Chromium and the scratch folder
# --------------------------------------------------------------------------------------------


def find_chromium() -> str | None:
    """Path of a Chromium executable: $CHROMIUM, else ``chromium``, else ``chromium-browser``."""
    candidates = [os.environ.get("CHROMIUM", ""), "chromium", "chromium-browser"]
    for name in candidates:
        if not name:
            continue
        path = shutil.which(name)
        if path:
            return path
    return None


def free_port() -> int:
    """A TCP port on 127.0.0.1 that is free right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def processes_mentioning(text: str) -> list[tuple[int, str]]:
    """(pid, command line) of every process whose command line contains ``text``."""
    found = []
    own = os.getpid()
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit() or int(entry.name) == own:
            continue
        try:
            raw = (entry / "cmdline").read_bytes()
        except OSError:
            continue
        cmdline = raw.replace(b"\0", b" ").decode(errors="replace").strip()
        if text in cmdline:
            found.append((int(entry.name), cmdline))
    return found


def kill_leftovers(text: str, grace: float = 3.0) -> list[str]:
    """Kill (TERM, then KILL) every process whose command line contains ``text``.

    Returns a description of each process that was still there, so that the caller can fail.
    """
    leftovers = processes_mentioning(text)
    for pid, _ in leftovers:
        try:
            os.kill(pid, signal.SIGTERM)
        except ProcessLookupError:
            pass
    deadline = time.monotonic() + grace
    while time.monotonic() < deadline and processes_mentioning(text):
        time.sleep(0.1)
    for pid, _ in processes_mentioning(text):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    return [f"pid {pid}: {cmd[:200]}" for pid, cmd in leftovers]


def launch_chromium(playwright, executable: str, profile_dir: Path):
    """Start headless Chromium with a fresh profile; returns Playwright's persistent context."""
    profile_dir.mkdir(parents=True, exist_ok=True)
    try:
        context = playwright.chromium.launch_persistent_context(
            str(profile_dir),
            executable_path=executable,
            headless=True,
            args=CHROMIUM_ARGS,
            viewport={"width": 1280, "height": 1000},
            timeout=60_000,
        )
    except Exception as exc:  # Playwright's errors are long; keep the first lines
        first = "\n".join(str(exc).splitlines()[:8])
        raise BrowserTestError(f"Chromium ({executable}) did not start: {first}") from exc
    context.set_default_timeout(15_000)
    context.set_default_navigation_timeout(60_000)
    return context


# --------------------------------------------------------------------------------------------
# The Jupyter server
# --------------------------------------------------------------------------------------------


class JupyterServer:
    """A private JupyterLab server on 127.0.0.1 with a random port and token.

    Parameters
    ----------
    scratch : Path
        Empty folder owned by the test run. The server's root_dir is ``scratch/root``; all of
        Jupyter's, IPython's and matplotlib's config, data and runtime folders go in there too,
        so that the kernel's connection file, and so every process the server starts, names it.
    python : str
        Interpreter whose ``jupyterlab`` is started (default: the one running the tests).
    """

    def __init__(self, scratch: Path, python: str = sys.executable):
        self.scratch = Path(scratch)
        self.root = self.scratch / "root"
        self.python = python
        self.token = secrets.token_hex(24)
        self.port: int | None = None
        self.proc: subprocess.Popen | None = None
        self.log_path = self.scratch / "jupyter-server.log"
        self.startup_seconds: float | None = None

    # -- environment -------------------------------------------------------------------------
    def _env(self) -> dict[str, str]:
        env = dict(os.environ)
        dirs = {
            "JUPYTER_CONFIG_DIR": "jupyter-config",
            "JUPYTER_DATA_DIR": "jupyter-data",
            "JUPYTER_RUNTIME_DIR": "jupyter-runtime",
            "JUPYTERLAB_SETTINGS_DIR": "lab-settings",
            "JUPYTERLAB_WORKSPACES_DIR": "lab-workspaces",
            "IPYTHONDIR": "ipython",
            "MPLCONFIGDIR": "matplotlib",
        }
        for var, sub in dirs.items():
            path = self.scratch / sub
            path.mkdir(parents=True, exist_ok=True)
            env[var] = str(path)
        env["JUPYTER_PLATFORM_DIRS"] = "1"
        # What a student has under `make lab`: no forced backend, not in grading mode.
        env.pop("MPLBACKEND", None)
        env.pop("COURSE_LIB_GRADING", None)
        env["PATH"] = str(Path(self.python).parent) + os.pathsep + env.get("PATH", "")
        env["PYTHONUNBUFFERED"] = "1"
        return env

    def _write_lab_settings(self) -> None:
        # No news / update toast over the notebook.
        path = self.scratch / "lab-settings" / "@jupyterlab" / "apputils-extension"
        path.mkdir(parents=True, exist_ok=True)
        (path / "notification.jupyterlab-settings").write_text(
            json.dumps({"fetchNews": "false", "checkForUpdates": False})
        )

    # -- start / stop ------------------------------------------------------------------------
    def start(self, timeout: float = 60.0, attempts: int = 3) -> None:
        """Start the server and wait (at most ``timeout`` s) until /api/status answers."""
        self.root.mkdir(parents=True, exist_ok=True)
        self._write_lab_settings()
        env = self._env()
        for attempt in range(1, attempts + 1):
            self.port = free_port()
            cmd = [
                self.python,
                "-m",
                "jupyterlab",
                "--no-browser",
                "--ServerApp.ip=127.0.0.1",
                f"--ServerApp.port={self.port}",
                "--ServerApp.port_retries=0",
                "--ServerApp.allow_root=True",
                f"--IdentityProvider.token={self.token}",
                f"--ServerApp.root_dir={self.root}",
                "--LabApp.news_url=None",
                "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
                # window.jupyterapp, to read kernel states and cell outputs exactly
                "--LabApp.expose_app_in_browser=True",
            ]
            log = open(self.log_path, "ab")  # the child keeps its own copy of the descriptor
            t0 = time.monotonic()
            try:
                self.proc = subprocess.Popen(
                    cmd,
                    cwd=self.root,
                    env=env,
                    stdin=subprocess.DEVNULL,
                    stdout=log,
                    stderr=subprocess.STDOUT,
                    start_new_session=True,
                )
            finally:
                log.close()
            try:
                self._wait_ready(timeout)
            except ServerDidNotStart:
                port_taken = "address already in use" in self.log_tail().lower()
                if port_taken and attempt < attempts:
                    self._kill_group()
                    continue
                self._kill_group()
                raise
            self.startup_seconds = time.monotonic() - t0
            return

    def _wait_ready(self, timeout: float) -> None:
        deadline = time.monotonic() + timeout
        last_error = "no answer yet"
        while time.monotonic() < deadline:
            rc = self.proc.poll()
            if rc is not None:
                raise ServerDidNotStart(
                    f"the Jupyter server exited with code {rc} before it answered.\n"
                    f"Its output ({self.log_path}):\n{self.log_tail()}"
                )
            try:
                status, _ = self.api("GET", "/api/status", timeout=2)
                if status == 200:
                    return
                last_error = f"HTTP {status}"
            except OSError as exc:
                last_error = str(exc)
            time.sleep(0.2)
        raise ServerDidNotStart(
            f"the Jupyter server did not answer /api/status within {timeout:.0f} s "
            f"(last: {last_error}).\nIts output ({self.log_path}):\n{self.log_tail()}"
        )

    def _kill_group(self) -> None:
        if self.proc is None or self.proc.poll() is not None:
            return
        for sig, wait in ((signal.SIGTERM, 5.0), (signal.SIGKILL, 5.0)):
            try:
                os.killpg(self.proc.pid, sig)
            except ProcessLookupError:
                return
            try:
                self.proc.wait(timeout=wait)
                return
            except subprocess.TimeoutExpired:
                continue

    def stop(self) -> None:
        """Shut down: REST API first (it stops the kernels), then kill the process group."""
        if self.proc is None:
            return
        if self.proc.poll() is None:
            try:
                self.api("POST", "/api/shutdown", timeout=5)
            except OSError:
                pass
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                pass
        self._kill_group()

    def log_tail(self, lines: int = 40) -> str:
        try:
            text = self.log_path.read_text(errors="replace")
        except OSError:
            return "(no server log)"
        return "\n".join(text.splitlines()[-lines:]) or "(the server printed nothing)"

    # -- REST --------------------------------------------------------------------------------
    def url(self, path: str) -> str:
        return f"http://127.0.0.1:{self.port}{path}"

    def api(self, method: str, path: str, body=None, timeout: float = 5.0):
        """Call the server's REST API; returns (HTTP status, decoded JSON or None)."""
        data = None if body is None else json.dumps(body).encode()
        request = urllib.request.Request(self.url(path), data=data, method=method)
        request.add_header("Authorization", f"token {self.token}")
        if data is not None:
            request.add_header("Content-Type", "application/json")
        try:
            with urllib.request.urlopen(request, timeout=timeout) as response:
                raw = response.read()
                status = response.status
        except urllib.error.HTTPError as exc:
            return exc.code, None
        try:
            return status, json.loads(raw) if raw else None
        except json.JSONDecodeError:
            return status, None

    def shutdown_kernels(self) -> None:
        """Stop every kernel (between tests, so that they do not compete for the CPU)."""
        try:
            status, sessions = self.api("GET", "/api/sessions")
            for session in sessions or []:
                self.api("DELETE", f"/api/sessions/{session['id']}", timeout=10)
            status, kernels = self.api("GET", "/api/kernels")
            for kernel in kernels or []:
                self.api("DELETE", f"/api/kernels/{kernel['id']}", timeout=10)
        except OSError:
            pass

    def contents_exists(self, path: str) -> tuple[bool, str]:
        """Whether ``path`` (relative to root_dir) exists for the server, and its type."""
        quoted = urllib.request.quote(path.lstrip("/"))
        status, model = self.api("GET", f"/api/contents/{quoted}?content=0")
        if status == 200 and model:
            return True, model.get("type", "")
        return False, f"HTTP {status}"

    def lab_url(self, notebook: str) -> str:
        """URL that opens ``notebook`` in a fresh JupyterLab workspace, logged in by token."""
        quoted = urllib.request.quote(notebook)
        return self.url(f"/lab/tree/{quoted}?reset&token={self.token}")


# --------------------------------------------------------------------------------------------
# Page helpers
# --------------------------------------------------------------------------------------------

# Snapshot of one notebook panel, read through window.jupyterapp (exact model state) and the DOM
# (what is on screen). ``path`` is the notebook's path relative to root_dir.
_PANEL_STATE_JS = r"""
(path) => {
  const out = {found: false, status: null, connection: null, cells: [], pending: 0,
               dialogs: [], statusbar: '', kernelName: ''};
  const bar = document.querySelector('#jp-main-statusbar');
  out.statusbar = bar ? bar.innerText.replace(/\s+/g, ' ') : '';
  out.dialogs = [...document.querySelectorAll('.jp-Dialog')]
      .map(d => d.innerText.replace(/\s+/g, ' ').trim()).filter(t => t);
  const app = window.jupyterapp;
  if (!app) return out;
  let panel = null;
  for (const w of app.shell.widgets('main')) {
    if (w.context && w.context.path === path && w.content && w.content.model) { panel = w; }
  }
  if (!panel) return out;
  out.found = true;
  const ctx = panel.sessionContext;
  const kernel = ctx.session ? ctx.session.kernel : null;
  out.status = kernel ? kernel.status : (ctx.isReady ? 'no-kernel' : 'starting');
  out.connection = kernel ? kernel.connectionStatus : null;
  out.kernelName = ctx.kernelDisplayName;
  const cells = panel.content.model.cells;
  for (let i = 0; i < cells.length; i++) {
    const c = cells.get(i);
    if (c.type !== 'code') continue;
    const src = c.sharedModel.getSource();
    const errors = [];
    const outputs = c.outputs.toJSON();
    let explorers = 0;  // outputs that are a course_lib explorer (a widget view + its repr)
    const explorerIds = [];  // the model ids of their root boxes, in output order
    for (const o of outputs) {
      if (o.output_type === 'error') errors.push({ename: o.ename, evalue: o.evalue});
      const data = o.data || {};
      const plain = [].concat(data['text/plain'] || []).join('');
      const view = data['application/vnd.jupyter.widget-view+json'];
      if (view && /^\w+Explorer: /.test(plain)) {
        explorers++;
        explorerIds.push(view.model_id);
      }
    }
    const tags = (typeof c.getMetadata === 'function' ? c.getMetadata('tags') : null) || [];
    const expectsError = tags.includes('raises-exception') || /NBVAL_RAISES_EXCEPTION/.test(src);
    out.cells.push({index: i, blank: src.trim() === '', count: c.executionCount,
                    errors, expectsError, explorers, explorerIds,
                    head: src.split('\n')[0].slice(0, 80)});
  }
  out.pending = [...panel.node.querySelectorAll('.jp-InputPrompt')]
      .filter(p => p.textContent.includes('*')).length;
  return out;
}
"""

_DEAD_WORDS = ("restarting", "autorestarting", "dead")


def _dead_message(state: dict, where: str) -> str | None:
    """A "the kernel died" message if the state shows it, else None."""
    dialog = next(
        (d for d in state["dialogs"] if "Kernel Restarting" in d or "Dead" in d or "died" in d),
        None,
    )
    if state["status"] in _DEAD_WORDS or dialog:
        return (
            f"the kernel died {where} (kernel status {state['status']!r}"
            + (f"; JupyterLab says: {dialog[:200]!r}" if dialog else "")
            + f"; status bar: {state['statusbar'][:120]!r})"
        )
    return None


def is_timeout(exc: BaseException) -> bool:
    """Whether ``exc`` is Playwright's TimeoutError (a wait ran out, nothing else went wrong)."""
    return type(exc).__name__ == "TimeoutError"


def kernel_trouble(page) -> str | None:
    """A sentence if JupyterLab shows a dying or dead kernel (dialog or status bar), else None."""
    seen = page.evaluate(
        "() => ({dialogs: [...document.querySelectorAll('.jp-Dialog')]"
        ".map(d => d.innerText.replace(/\\s+/g, ' ').trim()),"
        " bar: (document.querySelector('#jp-main-statusbar') || {}).innerText || ''})"
    )
    for dialog in seen["dialogs"]:
        if "Kernel Restarting" in dialog or "Dead" in dialog or "died" in dialog:
            return f"the kernel died; JupyterLab says: {dialog[:200]!r}"
    bar = " ".join(seen["bar"].split())
    if re.search(r"\| (Restarting|Dead|Unknown)\b", bar):
        return f"the kernel died; status bar: {bar[:120]!r}"
    return None


def panel_state(page, path: str) -> dict:
    return page.evaluate(_PANEL_STATE_JS, path)


def open_notebook(page, server: JupyterServer, path: str, timeout: float = 60.0) -> None:
    """Open ``path`` in JupyterLab and wait until its cells are on screen."""
    try:
        page.goto(server.lab_url(path), wait_until="domcontentloaded", timeout=timeout * 1000)
        page.locator(".jp-NotebookPanel .jp-Cell").first.wait_for(timeout=timeout * 1000)
    except Exception as exc:
        if server.proc is not None and server.proc.poll() is not None:
            raise ServerDidNotStart(
                f"the Jupyter server died while opening {path}:\n{server.log_tail()}"
            ) from exc
        raise BrowserTestError(
            f"JupyterLab did not show the cells of {path} within {timeout:.0f} s "
            f"({type(exc).__name__}). Server output:\n{server.log_tail(15)}"
        ) from exc


def wait_kernel_ready(page, path: str, timeout: float = 60.0) -> float:
    """Wait until the notebook's kernel is connected and idle; returns the seconds waited.

    A premature "idle" exists (the execution indicator says idle while the status bar still
    says "No Kernel | Initializing"), so the kernel must be idle *and* connected *and* the status
    bar must show "| Idle".
    """
    t0 = time.monotonic()
    deadline = t0 + timeout
    state = {}
    while time.monotonic() < deadline:
        state = panel_state(page, path)
        dead = _dead_message(state, "while starting") if state.get("found") else None
        if dead:
            raise KernelDied(dead)
        if any("Select Kernel" in d for d in state.get("dialogs", [])):
            raise BrowserTestError(
                f"JupyterLab asks to select a kernel for {path}: the notebook's kernelspec is "
                "not installed in the course environment"
            )
        if (
            state.get("found")
            and state["status"] == "idle"
            and state["connection"] == "connected"
            and "| Idle" in state["statusbar"]
            and "No Kernel" not in state["statusbar"]
        ):
            return time.monotonic() - t0
        time.sleep(0.1)
    raise BrowserTestError(
        f"the kernel of {path} was not ready within {timeout:.0f} s "
        f"(kernel status {state.get('status')!r}, status bar {state.get('statusbar', '')!r})"
    )


def run_all_cells(page) -> None:
    """Run > Run All Cells, through the menu, as a student does."""
    page.locator(".lm-MenuBar-itemLabel", has_text=re.compile(r"^Run$")).click(timeout=10_000)
    item = page.locator(".lm-Menu-item:visible", has_text=re.compile(r"^Run All Cells"))
    item.first.click(timeout=10_000)


def restart_and_run_all(page, path: str, timeout: float = 60.0) -> float:
    """Kernel > Restart Kernel and Run All Cells..., confirmed in its dialog, as a student does.

    The page stays open (no reload of JupyterLab): only the kernel restarts. Returns once the
    new kernel is connected (the seconds waited); then :func:`wait_all_cells_ran` waits for the
    cells. A kernel that dies or restarts by itself fails at once.
    """
    t0 = time.monotonic()
    page.locator(".lm-MenuBar-itemLabel", has_text=re.compile(r"^Kernel$")).click(timeout=10_000)
    item = page.locator(
        ".lm-Menu-item:visible", has_text=re.compile(r"^Restart Kernel and Run All Cells")
    )
    item.first.click(timeout=10_000)
    page.locator(".jp-Dialog .jp-mod-accept").first.click(timeout=10_000)
    deadline = t0 + timeout
    state: dict = {}
    while time.monotonic() < deadline:
        state = panel_state(page, path)
        if state.get("status") in ("autorestarting", "dead"):
            raise KernelDied(f"the kernel of {path} died on restart (status {state['status']!r})")
        # The new kernel runs the cells: connected, and cells queued (the old kernel was idle
        # with none queued, so this cannot be the state from before the restart).
        if (
            state.get("status") in ("idle", "busy")
            and state.get("connection") == "connected"
            and state.get("pending", 0) > 0
            and not state.get("dialogs")
        ):
            return time.monotonic() - t0
        time.sleep(0.1)
    raise BrowserTestError(
        f"the kernel of {path} did not come back within {timeout:.0f} s after Restart Kernel and "
        f"Run All Cells (status {state.get('status')!r}, dialogs {state.get('dialogs')!r})"
    )


def wait_all_cells_ran(page, path: str, timeout: float, fail_on_error: bool = True) -> dict:
    """After Run All: wait until the kernel is idle and every code cell has a number.

    Returns the last state. Raises :class:`KernelDied` at once if the kernel dies,
    :class:`NotebookError` at once if a cell has an error output (unless ``fail_on_error`` is
    False, in which case the wait ends there too: Run All stops at an error), and
    :class:`BrowserTestError` if the bound passes. A cell that is meant to raise (tag
    ``raises-exception`` or the comment ``# NBVAL_RAISES_EXCEPTION``, the conventions of
    JupyterLab and nbval) may show its error; JupyterLab's Run All goes on after it.
    """
    deadline = time.monotonic() + timeout
    started = False
    stable = 0
    state: dict = {}
    while time.monotonic() < deadline:
        state = panel_state(page, path)
        if not state.get("found"):
            raise BrowserTestError(f"the notebook {path} is no longer open in JupyterLab")
        dead = _dead_message(state, "while running the cells")
        if dead:
            raise KernelDied(dead)
        code = [c for c in state["cells"] if not c["blank"]]
        errors = [(c, e) for c in code if not c["expectsError"] for e in c["errors"]]
        if errors:
            if fail_on_error:
                raise NotebookError(
                    "a cell raised an error: "
                    + "; ".join(
                        f"cell {c['index']} ({c['head']!r}): {e['ename']}: {e['evalue']}"
                        for c, e in errors
                    )
                )
            return state
        queued = state["pending"] > 0 or any(c["count"] is None for c in code)
        started = started or queued or state["status"] == "busy"
        done = (
            started
            and not queued
            and state["status"] == "idle"
            and all(c["count"] is not None for c in code)
        )
        stable = stable + 1 if done else 0
        if stable >= 2:
            return state
        time.sleep(0.2)
    missing = [c for c in state.get("cells", []) if not c["blank"] and c["count"] is None]
    raise BrowserTestError(
        f"Run All did not finish within {timeout:.0f} s: kernel status {state.get('status')!r}, "
        f"{len(missing)} code cell(s) without an execution count"
        + (f", first: cell {missing[0]['index']} ({missing[0]['head']!r})" if missing else "")
        + ("" if started else "; no cell was ever queued (was Run All accepted?)")
    )


# Problems a student sees, read from the DOM of one notebook panel. Each item carries the model
# index of its cell (-1 outside any cell), so that a message can name the cell.
_VISIBLE_PROBLEMS_JS = r"""
(panel, skip) => {
  // Outputs of the cells in `skip` (model indices: cells meant to raise) do not count.
  const cells = [...panel.querySelectorAll('.jp-Cell')];
  const cellOf = (n) => { const c = n.closest('.jp-Cell'); return c ? cells.indexOf(c) : -1; };
  const nodes = (sel) => [...panel.querySelectorAll(sel)].filter(n => !skip.includes(cellOf(n)));
  const texts = (sel) => nodes(sel).map(n => ({cell: cellOf(n), text: n.textContent || ''}));
  return {
    errorWidgets: nodes('.jupyter-widgets-error-widget').map(n => {
      // ipywidgets shows the error's message only after a click on the widget.
      if (n.classList.contains('icon-error') && n.parentElement) n.parentElement.click();
      return {cell: cellOf(n), text: (n.innerText || '').replace('[Open Browser Console for '
          + 'more detailed log - Double click to close this message]', '').trim().split('\n')[0]};
    }),
    outputs: texts('.jp-OutputArea-output'),
    stderr: texts('.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]'),
    plain: texts('.jp-OutputArea-output[data-mime-type="text/plain"]'),
    courseErrors: texts('.course-error').filter(t => t.text.trim()),
  };
}
"""


def _in_cells(items: list[dict]) -> str:
    """The cells (model indices) that the items are in, as ' (cell 12)' or ' (cells 3, 12)'."""
    found = sorted({item["cell"] for item in items if item["cell"] >= 0})
    if not found:
        return ""
    return f" (cell{'s' if len(found) > 1 else ''} {', '.join(str(i) for i in found)})"


def visible_problems(
    page, panel_selector: str = ".jp-NotebookPanel:visible", skip_cells=()
) -> list[str]:
    """What is wrong on the screen of the notebook panel, one sentence per problem.

    Looks for: "Error displaying widget" text, ipywidgets' error widgets, outputs that show a
    traceback (error outputs render with the stderr mime type; warnings do not match), an
    explorer's error area (``.course-error``, where course_lib's explorers show an exception of
    a slider callback), and a widget or an ipympl canvas shown as its text repr
    (``Canvas(...)``), which means the widget frontend or ipympl's frontend is missing.
    ``skip_cells`` are model indices of cells whose outputs are not looked at (cells meant to
    raise, see :func:`wait_all_cells_ran`). Each sentence ends with the cell(s) it was seen in,
    as "(cell 12)" (0-based model indices, as in JupyterLab's "Cell 13/78" minus one).
    """
    panel = page.locator(panel_selector).first
    seen = panel.evaluate(_VISIBLE_PROBLEMS_JS, list(skip_cells))
    problems = []
    shown = [o for o in seen["outputs"] if "Error displaying widget" in o["text"]]
    count = sum(o["text"].count("Error displaying widget") for o in shown)
    if count:
        line = next(x for x in shown[0]["text"].splitlines() if "Error displaying widget" in x)
        problems.append(
            f'{count} output(s) say "Error displaying widget" ({line.strip()!r})' + _in_cells(shown)
        )
    if seen["errorWidgets"]:
        problems.append(
            f"{len(seen['errorWidgets'])} ipywidgets error widget(s) on the page "
            f"({seen['errorWidgets'][0]['text'][:160]!r})" + _in_cells(seen["errorWidgets"])
        )
    for item in seen["stderr"]:
        if TRACEBACK_RE.search(item["text"]):
            last = [x for x in item["text"].strip().splitlines() if x.strip()][-1]
            problems.append(
                f"an output shows a traceback ending {last.strip()[:160]!r}" + _in_cells([item])
            )
    for item in seen["plain"]:
        match = WIDGET_AS_TEXT_RE.search(item["text"])
        if match:
            snippet = item["text"][match.start() : match.start() + 80].replace("\n", " ")
            kind = "an ipympl figure" if snippet.startswith("Canvas(") else "a widget"
            problems.append(
                f"{kind} is shown as text instead of being rendered: {snippet!r}"
                + _in_cells([item])
            )
    for item in seen["courseErrors"]:
        last = [x for x in item["text"].splitlines() if x.strip()][-1]
        problems.append(
            f"an explorer shows an error in its update: {last.strip()[:160]!r}" + _in_cells([item])
        )
    loading = [o for o in seen["outputs"] if o["text"].strip() == "Loading widget..."]
    if loading:
        problems.append(
            f'{len(loading)} output(s) still say "Loading widget..."' + _in_cells(loading)
        )
    return problems


# The picture of an explorer (course_lib._picture) or of an ipympl figure: its canvas.
_CANVAS = "'.course-picture-canvas, .jupyter-matplotlib-canvas-div canvas'"

_CANVAS_STATE_JS = r"""
(scope) => {
  const canvas = scope.querySelector(__CANVAS__);
  if (!canvas) {
    const text = [...scope.querySelectorAll('.jp-OutputArea-output')]
        .map(n => n.textContent || '').find(t => /(^|\n)Canvas\(/.test(t));
    return text ? {state: 'text', detail: text.slice(text.indexOf('Canvas('), 120)}
                : {state: 'missing', detail: 'no .jupyter-matplotlib canvas'};
  }
  const r = canvas.getBoundingClientRect();
  if (canvas.width === 0 || canvas.height === 0 || r.width === 0 || r.height === 0) {
    return {state: 'blank', detail: `canvas of size ${canvas.width}x${canvas.height}`};
  }
  const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
  let opaque = 0; const colours = new Set();
  for (let i = 0; i < data.length; i += 16) {
    if (data[i + 3] > 0) { opaque++; if (colours.size < 64)
      colours.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]); }
  }
  if (opaque === 0 || colours.size < 2) {
    return {state: 'blank', detail: `${opaque} painted samples, ${colours.size} colour(s)`};
  }
  return {state: 'image', detail: `${canvas.width}x${canvas.height} px, ${colours.size}+ colours`};
}
""".replace("__CANVAS__", _CANVAS)


def canvas_render_state(scope_locator) -> dict:
    """How the first ipympl figure inside ``scope_locator`` is shown.

    ``{"state": "image"}`` when its canvas is on screen and painted (opaque pixels of more than
    one colour); ``"blank"`` when the canvas exists but is unpainted; ``"text"`` when the figure is
    shown as its ``Canvas(...)`` text (ipympl's frontend missing); ``"missing"`` otherwise.
    """
    return scope_locator.evaluate(_CANVAS_STATE_JS)


def wait_canvas_image(scope_locator, timeout: float = 15.0) -> dict:
    """Wait until :func:`canvas_render_state` says "image"; fail with the state otherwise."""
    t0 = time.monotonic()
    state = canvas_render_state(scope_locator)
    while state["state"] != "image" and time.monotonic() < t0 + timeout:
        if state["state"] == "text" or _shows_widget_error(scope_locator):
            break  # it will not get better
        time.sleep(0.1)
        state = canvas_render_state(scope_locator)
    if state["state"] != "image":
        hint = f"; {WIDGET_HINT}" if state["state"] in ("text", "missing") else ""
        problems = visible_problems(scope_locator.page)
        console = console_errors(scope_locator.page)
        raise BrowserTestError(
            f"the ipympl figure is not shown as an image after {time.monotonic() - t0:.0f} s: "
            f"{state['state']} ({state['detail']})"
            + (" - the page shows: " + "; ".join(problems) if problems else "")
            + (" - the browser console says: " + " | ".join(console[-3:]) if console else "")
            + hint
        )
    return state


# Console errors of each page (see record_console_errors), by id(page).
_CONSOLE_ERRORS: dict[int, list[str]] = {}
# Console errors that are harmless (see the browser testing notes).
_CONSOLE_NOISE = ("No handler for the 'capture_scroll' message type", "favicon")


def record_console_errors(page) -> None:
    """From now on, keep the page's console errors and uncaught exceptions (for messages)."""
    errors: list[str] = []
    _CONSOLE_ERRORS[id(page)] = errors

    def keep(text: str) -> None:
        text = " ".join(text.split())[:300]
        if text and not any(noise in text for noise in _CONSOLE_NOISE) and text not in errors:
            errors.append(text)

    page.on("console", lambda msg: keep(msg.text) if msg.type == "error" else None)
    page.on("pageerror", lambda exc: keep(f"uncaught {exc}"))


def console_errors(page, forget: bool = False) -> list[str]:
    """The distinct console errors of ``page`` so far (empty unless it was recorded)."""
    if forget:
        return _CONSOLE_ERRORS.pop(id(page), [])
    return list(_CONSOLE_ERRORS.get(id(page), []))


def _shows_widget_error(scope_locator) -> bool:
    return scope_locator.evaluate(
        "(n) => !!n.querySelector('.jupyter-widgets-error-widget') || "
        "(n.textContent || '').includes('Error displaying widget')"
    )


def disable_lab_plugins(server: JupyterServer, plugin_ids: list[str]) -> Path:
    """Disable JupyterLab plugins for the pages opened from now on (simulates a missing
    frontend extension); returns the page_config.json written, to be removed afterwards.

    ipympl's plugin is ``matplotlib-jupyter:main`` (not its package name), anywidget's (the
    explorers' pictures) ``anywidget``, the widget manager's
    ``@jupyter-widgets/jupyterlab-manager``.
    """
    path = server.scratch / "jupyter-config" / "labconfig" / "page_config.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"disabledExtensions": {pid: True for pid in plugin_ids}}))
    return path


# Where an element is on screen, and whether the browser paints it: its box, the notebook
# panel's visible part and scroll position, and whether its cell is skipped by JupyterLab's
# default windowing (``content-visibility: auto`` on every cell: the browser does not paint
# a cell it judges off screen).
_ON_SCREEN_JS = r"""
(el) => {
  const r = (n) => { if (!n) return null; const b = n.getBoundingClientRect();
                     return {x: Math.round(b.x), y: Math.round(b.y), w: Math.round(b.width),
                             h: Math.round(b.height), bottom: Math.round(b.bottom)}; };
  const cell = el.closest('.jp-Cell');
  const outer = el.closest('.jp-WindowedPanel-outer');
  const box = r(el), panel = r(outer);
  let hit = null;
  if (box && panel) {
    const x = box.x + Math.min(box.w / 2, 200);
    const top = Math.max(box.y, panel.y);
    const y = top + Math.min(120, (panel.bottom - top) / 2);
    const e = document.elementFromPoint(x, y);
    hit = !e ? null : el.contains(e) ? 'the element' : (e.className || e.tagName).toString();
  }
  return {box, panel, scrollTop: outer ? Math.round(outer.scrollTop) : null,
          cellContentVisibility: cell ? getComputedStyle(cell).contentVisibility : null,
          cellSkipped: cell && cell.checkVisibility
              ? !cell.checkVisibility({contentVisibilityAuto: true}) : null,
          hit, activeCell: (document.querySelector('.jp-Notebook .jp-Cell.jp-mod-active')
                            || {}).dataset?.windowedListIndex ?? null};
}
"""

_TWO_FRAMES_JS = "() => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))"
SCREENSHOT_LOG = ARTIFACTS_DIR / "screenshot-retries.txt"


def _blank_fraction(png: bytes, visible_rows: int) -> float:
    """Share of near-white pixels in the first ``visible_rows`` rows of a screenshot."""
    import io

    import numpy as np
    from PIL import Image

    px = np.asarray(Image.open(io.BytesIO(png)).convert("L"))[: max(1, visible_rows)]
    return float((px >= 245).mean())


def save_screenshot(locator_or_page, name: str) -> Path:
    """Screenshot into test-artifacts/browser/: the page, or an element as the student sees it.

    An element inside the notebook panel is taken from the screen, not with Playwright's
    element screenshot: an element taller than the window (an explorer at 1280x800) makes that
    one capture beyond the viewport, and Chromium then intermittently paints the notebook's
    scrolled content white (seen on 01's explorer at 1280: the page itself showed the explorer
    complete at that moment). The panel is scrolled so that the element's top is at the
    panel's top, the visible part is captured, the panel scrolled on, and the parts are
    stacked. The picture must not be blank (over 99.5% near-white): a blank one is taken again
    once and the retry logged (``screenshot-retries.txt``); blank twice fails: the student
    would see a blank element.
    """
    ARTIFACTS_DIR.mkdir(parents=True, exist_ok=True)
    path = ARTIFACTS_DIR / name
    if not hasattr(locator_or_page, "evaluate_all"):  # a page
        locator_or_page.screenshot(path=str(path))
        return path
    root = locator_or_page
    root.scroll_into_view_if_needed(timeout=10_000)
    if root.evaluate(_ON_SCREEN_JS)["panel"] is None:  # not in a notebook panel
        root.screenshot(path=str(path))
        return path
    records = []
    for attempt in (1, 2):
        png, where = _screenshot_in_panel(root)
        blank = _blank_fraction(png, 10**6)
        records.append({"attempt": attempt, "blank": round(blank, 4), **where})
        if blank <= 0.995:
            break
        time.sleep(0.5)
    path.write_bytes(png)
    if len(records) > 1:
        with SCREENSHOT_LOG.open("a") as f:
            f.write(f"{time.strftime('%H:%M:%S')} {name}: {json.dumps(records)}\n")
        print(f"\n[screenshot] {name} was blank at first: {records}")
    if records[-1]["blank"] > 0.995:
        raise BrowserTestError(
            f"{name}: the element is blank on screen (twice, {records[-1]['blank']:.1%} "
            f"near-white): {records}"
        )
    return path


_SCROLL_BY_JS = "(el, dy) => { el.closest('.jp-WindowedPanel-outer').scrollTop += dy; }"


def _screenshot_in_panel(root) -> tuple[bytes, dict]:
    """The element, captured in parts from the screen while the panel scrolls (see above)."""
    import io

    from PIL import Image

    page = root.page
    where = root.evaluate(_ON_SCREEN_JS)
    # the panel's top rows lie under the notebook toolbar's shadow, its last row is its edge
    inset = 4
    root.evaluate(_SCROLL_BY_JS, where["box"]["y"] - where["panel"]["y"] - inset)
    parts, covered, first_where = [], 0, None
    for _ in range(8):
        page.evaluate(_TWO_FRAMES_JS)
        where = root.evaluate(_ON_SCREEN_JS)
        first_where = first_where or where
        box, panel = where["box"], where["panel"]
        shown_from = max(box["y"], panel["y"] + inset) - box["y"]  # element rows on screen
        shown_to = min(box["bottom"], panel["bottom"] - 1) - box["y"]
        start = max(shown_from, covered)
        if shown_to > start:
            clip = {
                "x": box["x"],
                "y": box["y"] + start,
                "width": box["w"],
                "height": shown_to - start,
            }
            parts.append(Image.open(io.BytesIO(page.screenshot(clip=clip))).convert("RGB"))
            covered = shown_to
        if covered >= box["h"]:
            break
        root.evaluate(_SCROLL_BY_JS, shown_to - shown_from)
        if root.evaluate(_ON_SCREEN_JS)["scrollTop"] == where["scrollTop"]:
            break  # the panel scrolls no further
    width = max(p.width for p in parts)
    whole = Image.new("RGB", (width, sum(p.height for p in parts)), "white")
    y = 0
    for p in parts:
        whole.paste(p, (0, y))
        y += p.height
    buf = io.BytesIO()
    whole.save(buf, format="PNG")
    root.scroll_into_view_if_needed(timeout=10_000)
    return buf.getvalue(), {**first_where, "parts": len(parts), "rows": covered}


# --------------------------------------------------------------------------------------------
# The explorers (course_lib.widgets): their DOM hooks are
#   .course-explorer and .course-<kind>-explorer   root widget (kind: euler, axis-angle,
#                                                  quaternion; the Euler one is the dice explorer)
#   .course-slider-<i> .noUi-handle   slider i, aria-valuenow holds the value to 1 decimal,
#                                     aria-valuetext the full value
#   .course-matrix td[data-row][data-col]   the nine entries, 4 decimals
#   .course-quaternion td[data-index]       the quaternion explorer's e0..e3, 4 decimals
#   a Dropdown (sequence) and a ToggleButtons (frame) inside the Euler explorer
#   .jupyter-matplotlib-canvas-div canvas   the figure (the first canvas is the image)
# --------------------------------------------------------------------------------------------

_EXPLORER_STATE_JS = r"""
(root, n) => {
  const scope = root.querySelector('.course-matrix') ? root
      : (root.closest('.jp-OutputArea') || root);
  const sliders = [...Array(n).keys()].map(i => {
    const h = root.querySelector(`.course-slider-${i} .noUi-handle`);
    if (!h) return null;
    // The explorer's own readout beside the slider holds the kernel's exact value and range
    // (the browser's slider counts whole steps: degrees, or hundredths of t).
    const label = root.querySelector(`.course-slider-value-${i} [data-value]`);
    if (label) {
      const d = label.dataset;
      return {now: parseFloat(d.value), exact: parseFloat(d.value), min: parseFloat(d.min),
              max: parseFloat(d.max), step: parseFloat(d.step), text: label.textContent.trim(),
              handle: parseFloat(h.getAttribute('aria-valuenow'))};
    }
    const now = parseFloat(h.getAttribute('aria-valuenow'));
    const exact = parseFloat(h.getAttribute('aria-valuetext'));
    return {now, exact: Number.isFinite(exact) ? exact : now,
            min: parseFloat(h.getAttribute('aria-valuemin')),
            max: parseFloat(h.getAttribute('aria-valuemax'))};
  });
  const select = root.querySelector('.course-sequence select') || root.querySelector('select');
  const option = select && select.selectedIndex >= 0 ? select.options[select.selectedIndex] : null;
  const active = root.querySelector('.course-frame button.mod-active')
      || root.querySelector('.widget-toggle-buttons button.mod-active');
  const cells = [...scope.querySelectorAll('.course-matrix td[data-row][data-col]')];
  const matrix = cells.map(td => ({row: +td.dataset.row, col: +td.dataset.col,
                                   text: td.textContent.trim()}));
  const quat = [...scope.querySelectorAll('.course-quaternion td[data-index]')]
      .map(td => ({index: +td.dataset.index, text: td.textContent.trim()}));
  const lock = scope.querySelector('.course-gimbal-lock');
  return {
    sliders,
    sequence: option ? option.textContent.replace(/\u00a0/g, ' ').trim() : null,
    frame: active ? (active.textContent.trim() ||
                     decodeURIComponent(active.dataset.value || '')) : null,
    matrix,
    quaternion: quat,
    gimbalLock: lock ? {visible: !!(lock.offsetWidth || lock.offsetHeight),
                        text: lock.innerText.trim()} : null,
    hasFigure: !!scope.querySelector(__CANVAS__),
  };
}
""".replace("__CANVAS__", _CANVAS)

# Watches one slider move: the keydown's time stamp, then on every animation frame whether the
# readout's text (the matrix, unless told otherwise) and the figure's pixels differ from what
# they were before the key. The pixels are read only on frames after something was drawn onto
# the canvas (its context's drawImage/putImageData, wrapped for this watch only), and on every
# 10th frame in case it was changed another way: reading and comparing the whole canvas on every
# frame cost the page itself 2-5 ms per frame, which delayed the very picture being timed.
_WATCH_JS = r"""
(root, readoutSelector) => {
  const scope = root.querySelector(__CANVAS__) ? root
      : (root.closest('.jp-OutputArea') || root);
  const canvas = scope.querySelector(__CANVAS__);
  const readout = scope.querySelector(readoutSelector);
  if (!canvas) throw new Error('the explorer has no picture canvas');
  if (!readout) throw new Error(`the explorer has no readout ${readoutSelector}`);
  const ctx = canvas.getContext('2d');
  const pixels = () => new Uint32Array(
      ctx.getImageData(0, 0, canvas.width, canvas.height).data.buffer);
  const base = pixels().slice();
  const baseText = readout.textContent;
  const w = {t0: null, tImage: null, tText: null, done: false, frames: 0, reads: 0};
  const old = window.__courseWatch;
  if (old && old.restore) old.restore();
  window.__courseWatch = w;
  // A picture drawn by an animation frame callback (or a promise it settles) is painted with
  // that frame; one drawn in any other task, with the next frame. Every callback runs wrapped
  // to tell which: ``inFrame`` holds from its start until the microtasks it queued have run.
  let drawn = false, drawnAt = null, frameTime = null, frameStamp = null, inFrame = false;
  const ownRaf = window.requestAnimationFrame;
  window.requestAnimationFrame = function (callback) {
    return ownRaf.call(window, (ts) => {
      if (ts !== frameStamp) { frameStamp = ts; frameTime = performance.now(); }
      inFrame = true;
      try { return callback(ts); } finally { queueMicrotask(() => { inFrame = false; }); }
    });
  };
  const wrapped = [() => { window.requestAnimationFrame = ownRaf; }];
  for (const name of ['drawImage', 'putImageData']) {
    const own = Object.prototype.hasOwnProperty.call(ctx, name);
    const original = ctx[name];
    ctx[name] = function (...args) {
      drawnAt = inFrame ? frameTime : null;  // the latest draw is the one the pixels show
      drawn = true;
      return original.apply(this, args);
    };
    wrapped.push(() => { if (own) ctx[name] = original; else delete ctx[name]; });
  }
  w.restore = () => { w.done = true; while (wrapped.length) wrapped.pop()(); };
  const start = (e) => {
    if (w.t0 === null) w.t0 = e.timeStamp;
    drawn = false;  // a draw before the key press is not its picture
    drawnAt = null;
  };
  document.addEventListener('keydown', start, {capture: true, once: true});
  const differs = () => {
    w.reads++;
    const now = pixels();
    if (now.length !== base.length) return true;
    for (let i = 0; i < now.length; i++) if (now[i] !== base[i]) return true;
    return false;
  };
  const tick = () => {
    if (w.done) { w.restore(); return; }
    const t = frameTime;  // this frame's time (set by the wrapper)
    if (w.t0 !== null) {
      w.frames++;
      if (w.tText === null && readout.textContent !== baseText) w.tText = t;
      if (w.tImage === null && (drawn || w.frames % 10 === 0)) {
        const at = drawn && drawnAt !== null && drawnAt >= w.t0 ? drawnAt : t;
        drawn = false;
        drawnAt = null;
        if (differs()) w.tImage = at;
      }
      if (w.tText !== null && w.tImage !== null) { w.done = true; w.restore(); return; }
    }
    window.requestAnimationFrame(tick);
  };
  window.requestAnimationFrame(tick);
}
""".replace("__CANVAS__", _CANVAS)

# The explorers and the ipympl figures of one notebook panel, with the model index of their cell.
_EXPLORERS_JS = r"""
(panel) => {
  const cells = [...panel.querySelectorAll('.jp-Cell')];
  const cellOf = (n) => { const c = n.closest('.jp-Cell'); return c ? cells.indexOf(c) : -1; };
  const explorers = [...panel.querySelectorAll('.course-explorer')].map((r, nth) => {
    const kind = [...r.classList].find(c => /^course-.+-explorer$/.test(c));
    return {nth, cell: cellOf(r), kind: kind ? kind.slice('course-'.length, -'-explorer'.length)
                                             : 'unknown'};
  });
  const figures = [...panel.querySelectorAll('.jupyter-matplotlib')].map((f, nth) => ({
    nth, cell: cellOf(f), inExplorer: !!f.closest('.course-explorer')}));
  return {explorers, figures};
}
"""


def explorers_on_page(page, panel_selector: str = ".jp-NotebookPanel:visible") -> dict:
    """The rendered explorers and ipympl figures of the notebook panel.

    ``{"explorers": [{"nth", "cell", "kind"}], "figures": [{"nth", "cell", "inExplorer"}]}``:
    ``nth`` counts ``.course-explorer`` (or ``.jupyter-matplotlib``) elements in the panel,
    ``cell`` is the model index of the cell they are in, ``kind`` is "euler", "axis-angle" or
    "quaternion".
    """
    return page.locator(panel_selector).first.evaluate(_EXPLORERS_JS)


def first_explorer(
    page, timeout: float = 30.0, selector: str = ".course-euler-explorer", name="dice explorer"
):
    """The first explorer matching ``selector`` in the notebook (by default the dice explorer),
    once on screen.

    Fails with what the page shows instead (for instance the widget as text) if it does not
    render within ``timeout``.
    """
    root = page.locator(f".jp-NotebookPanel:visible {selector}").first
    try:
        root.wait_for(state="attached", timeout=timeout * 1000)
        root.scroll_into_view_if_needed(timeout=10_000)
        root.wait_for(state="visible", timeout=10_000)
    except Exception as exc:
        if not is_timeout(exc):
            raise
        trouble = kernel_trouble(page)
        if trouble:
            raise KernelDied(f"no {name} was rendered: {trouble}") from exc
        problems = visible_problems(page)
        counts = page.locator(".jp-NotebookPanel:visible").first.evaluate(
            "(p) => ({widgets: p.querySelectorAll('.jupyter-widgets').length,"
            " images: p.querySelectorAll('.jp-OutputArea-output .jp-RenderedImage img').length})"
        )
        if counts["widgets"] == 0:
            problems.append(
                "the page shows no widget at all"
                + (f" ({counts['images']} static picture(s) instead)" if counts["images"] else "")
            )
        raise BrowserTestError(
            f"no {name} ({selector}) was rendered within {timeout:.0f} s"
            + (": " + "; ".join(problems) if problems else "")
            + f". {WIDGET_HINT}"
        ) from exc
    return root


def _numbers(entries: list[dict], what: str) -> list[float]:
    values = []
    for entry in entries:
        try:
            values.append(float(entry["text"].replace("\u2212", "-")))
        except ValueError as exc:
            raise BrowserTestError(f"{what} entry {entry} is not a number") from exc
    return values


def explorer_state(root, sliders: int = 3) -> dict:
    """What the explorer shows: its ``sliders`` slider values, sequence and frame (Euler
    explorer), the matrix readout (3x3 floats) and the quaternion readout (4 floats or None).

    ``angles`` and ``values`` are the slider values the kernel holds, read from the explorer's
    readout beside each slider (``.course-slider-value-<i> [data-value]``, with its range);
    without that readout, from the handle's aria-valuenow / aria-valuetext.
    """
    raw = root.evaluate(_EXPLORER_STATE_JS, sliders)
    if any(s is None for s in raw["sliders"]):
        missing = [i for i, s in enumerate(raw["sliders"]) if s is None]
        raise BrowserTestError(f"the explorer has no slider .course-slider-{missing[0]}")
    if len(raw["matrix"]) != 9:
        raise BrowserTestError(
            f"the matrix readout (.course-matrix td[data-row][data-col]) has "
            f"{len(raw['matrix'])} entries, expected 9"
        )
    matrix = [[None] * 3 for _ in range(3)]
    texts = [[None] * 3 for _ in range(3)]
    for entry, value in zip(raw["matrix"], _numbers(raw["matrix"], "matrix"), strict=True):
        texts[entry["row"]][entry["col"]] = entry["text"]
        matrix[entry["row"]][entry["col"]] = value
    raw["matrix"] = matrix
    raw["matrix_text"] = texts
    raw["angles"] = [s["now"] for s in raw["sliders"]]
    raw["values"] = [s["exact"] for s in raw["sliders"]]
    quat = sorted(raw["quaternion"], key=lambda e: e["index"])
    raw["quaternion_text"] = [e["text"] for e in quat] or None
    raw["quaternion"] = _numbers(quat, "quaternion") if quat else None
    return raw


def sequence_from_label(label: str | None) -> str:
    """The Euler sequence named by the dropdown's label ("X-Y-Z", "XYZ", "X-Y-Z (Tait-Bryan)")."""
    match = re.search(r"\b([XYZ])\W?([XYZ])\W?([XYZ])\b", (label or "").upper())
    if not match:
        raise BrowserTestError(f"cannot read an Euler sequence from the dropdown: {label!r}")
    return "".join(match.groups())


def frame_from_label(label: str | None) -> str:
    """'body' or 'space' from the frame toggle's label (body/moving, space/fixed)."""
    text = (label or "").lower()
    if "body" in text or "moving" in text:
        return "body"
    if "space" in text or "fixed" in text:
        return "space"
    raise BrowserTestError(f"cannot read the frame from the toggle buttons: {label!r}")


_QUIET_JS = r"""
async ([quietMs, timeoutMs]) => {
  const t0 = performance.now();
  let last = t0, longTasks = 0;
  const note = (list) => {
    for (const e of list.getEntries()) {
      longTasks++;
      last = Math.max(last, e.startTime + e.duration);
    }
  };
  const observer = new PerformanceObserver(note);
  observer.observe({type: 'longtask'});  // from now on: the page's earlier tasks are not known
  while (true) {
    await new Promise(r => setTimeout(r, 100));
    const now = performance.now();
    if (now - last >= quietMs || now - t0 >= timeoutMs) {
      observer.disconnect();
      return {waited: now - t0, quiet: now - last >= quietMs, longTasks};
    }
  }
}
"""


def cpu_times() -> tuple[float, float]:
    """(busy, total) CPU time of the whole machine so far, in clock ticks (``/proc/stat``;
    ``(0, 0)`` where there is none, which makes every reading 0% busy)."""
    try:
        with open("/proc/stat") as f:
            fields = [float(v) for v in f.readline().split()[1:]]
    except OSError:  # not Linux
        return 0.0, 0.0
    idle = fields[3] + (fields[4] if len(fields) > 4 else 0.0)  # idle + iowait
    total = sum(fields[:8])  # user nice system idle iowait irq softirq steal
    return total - idle, total


def cpu_busy_since(start: tuple[float, float]) -> float:
    """The fraction of all CPUs busy since ``start`` (a :func:`cpu_times` reading)."""
    busy, total = cpu_times()
    return (busy - start[0]) / max(total - start[1], 1e-9)


def wait_machine_quiet(busy: float = 0.35, window: float = 0.5, timeout: float = 10.0) -> dict:
    """Wait until the machine's CPUs were at most ``busy`` busy over ``window`` seconds, at most
    ``timeout`` seconds: after Run All the kernel, the server and the browser go on working for
    a moment, and a key press timed then measures their work too.
    Returns ``{"waited": s, "busy": fraction of the last window, "quiet": bool}``."""
    t0 = time.monotonic()
    while True:
        start = cpu_times()
        time.sleep(window)
        now = cpu_busy_since(start)
        waited = time.monotonic() - t0
        if now <= busy or waited >= timeout:
            return {"waited": waited, "busy": now, "quiet": now <= busy}


def wait_page_quiet(page, quiet: float = 1.0, timeout: float = 15.0) -> dict:
    """Wait until the page has run no long task (over 50 ms, the browser's Long Tasks API) for
    ``quiet`` seconds, at most ``timeout`` seconds: after Run All, JupyterLab goes on typesetting
    and laying out the notebook for a few seconds, and a key press timed then measures that
    work too. Returns ``{"waited": s, "quiet": bool, "longTasks": n}``."""
    out = page.evaluate(_QUIET_JS, [quiet * 1000.0, timeout * 1000.0])
    out["waited"] = out["waited"] / 1000.0
    return out


def _stop_watch(page) -> None:
    """Take the key-press watch's wrappers off the page (after a failed wait)."""
    try:
        page.evaluate("() => { const w = window.__courseWatch; if (w && w.restore) w.restore(); }")
    except Exception:  # noqa: BLE001 - a closed or crashed page has nothing left to restore
        pass


def move_slider(
    page,
    root,
    index: int,
    key: str,
    timeout: float = 2.0,
    readout: str = ".course-matrix",
    sliders: int = 3,
) -> dict:
    """Press ``key`` on slider ``index`` and wait until both the readout and the image changed.

    ``readout`` is the CSS selector of the readout to watch (the matrix by default), ``sliders``
    the explorer's number of sliders. Returns ``{"image_ms", "readout_ms", "before", "after"}``:
    the times from the keydown event to the first animation frame with new figure pixels and
    with a new readout text, and :func:`explorer_state` before and after.
    """
    readout_name = "the matrix readout" if readout == ".course-matrix" else f"the readout {readout}"
    handle = root.locator(f".course-slider-{index} .noUi-handle")
    before = explorer_state(root, sliders)
    root.evaluate(_WATCH_JS, readout)
    handle.focus()
    page.keyboard.press(key)
    try:
        page.wait_for_function(
            "() => window.__courseWatch.done", timeout=timeout * 1000, polling=50
        )
    except Exception as exc:
        _stop_watch(page)
        if not is_timeout(exc):
            raise
        trouble = kernel_trouble(page)
        if trouble:
            raise KernelDied(f"after {key} on slider {index}: {trouble}") from exc
        watch = page.evaluate(
            "() => { const w = window.__courseWatch; w.done = true; w.restore(); "
            "return {t0: w.t0, tImage: w.tImage, tText: w.tText}; }"
        )
        if watch["t0"] is None:
            what = "the key press never reached the page"
        else:
            lost = []
            if watch["tImage"] is None:
                lost.append("the figure's image")
            if watch["tText"] is None:
                lost.append(readout_name)
            what = " and ".join(lost) + " did not change"
        raise BrowserTestError(
            f"after {key} on slider {index} (value {before['angles'][index]}), {what} "
            f"within {timeout:.0f} s"
        ) from exc
    watch = page.evaluate(
        "() => { const w = window.__courseWatch; return {t0: w.t0, tImage: w.tImage, "
        "tText: w.tText}; }"
    )
    after = explorer_state(root, sliders)
    return {
        "image_ms": watch["tImage"] - watch["t0"],
        "readout_ms": watch["tText"] - watch["t0"],
        "before": before,
        "after": after,
    }


# --------------------------------------------------------------------------------------------
# Links between notebooks
# --------------------------------------------------------------------------------------------

_LINK_RE = re.compile(r"\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)|href=[\"']([^\"']+)[\"']")


def notebook_links_in_source(path: Path) -> list[str]:
    """Targets of the links to notebooks in the Markdown cells of the notebook at ``path``."""
    targets = []
    for cell in json.loads(Path(path).read_text())["cells"]:
        if cell["cell_type"] != "markdown":
            continue
        source = cell["source"]
        text = "".join(source) if isinstance(source, list) else source
        for match in _LINK_RE.finditer(text):
            target = match.group(1) or match.group(2)
            if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.IGNORECASE):
                continue  # http:, https:, mailto:
            if target.split("#")[0].split("?")[0].endswith(".ipynb"):
                targets.append(target)
    return targets


def notebook_links_on_page(page, at_least: int, timeout: float = 30.0) -> list[dict]:
    """The rendered links to notebooks (``{"href", "text"}``), once at least ``at_least`` show."""
    selector = ".jp-NotebookPanel:not(.lm-mod-hidden) .jp-MarkdownOutput a[href]"
    script = (
        "([sel, n]) => [...document.querySelectorAll(sel)]"
        ".filter(a => a.getAttribute('href').includes('.ipynb')).length >= n"
    )
    try:
        page.wait_for_function(script, arg=[selector, at_least], timeout=timeout * 1000)
    except Exception as exc:
        if not is_timeout(exc):
            raise
        raise BrowserTestError(
            f"fewer than {at_least} rendered links to notebooks after {timeout:.0f} s "
            "(are the Markdown cells rendered?)"
        ) from exc
    links = page.locator(selector).evaluate_all(
        "as => as.filter(a => a.href.startsWith(location.origin))"
        ".map(a => ({href: a.getAttribute('href'), text: a.innerText.trim()}))"
    )
    return [link for link in links if ".ipynb" in link["href"]]


def _loose_anchor(text: str) -> str:
    return re.sub(r"[^0-9a-z]+", "", text.lower())


def heading_ids(path: Path) -> set[str]:
    """Loose forms of the anchors of a notebook's Markdown headings.

    JupyterLab's anchor is the heading's rendered text with spaces turned into '-'. As the
    rendered text of a heading with Markdown or math differs from its source, the comparison is
    loose: lower case, letters and digits only (use :func:`anchor_matches`).
    """
    ids = set()
    for cell in json.loads(Path(path).read_text())["cells"]:
        if cell["cell_type"] != "markdown":
            continue
        source = cell["source"]
        text = "".join(source) if isinstance(source, list) else source
        for match in re.finditer(r"^#{1,6}\s+(.+?)\s*#*\s*$", text, re.MULTILINE):
            ids.add(_loose_anchor(match.group(1)))
        for match in re.finditer(r"<h[1-6][^>]*\bid=[\"']([^\"']+)", text):
            ids.add(_loose_anchor(match.group(1)))
    return ids


def anchor_matches(fragment: str, path: Path) -> bool:
    """Whether ``#fragment`` names a heading of the notebook at ``path`` (loosely)."""
    return _loose_anchor(fragment) in heading_ids(path)


def server_path_of_link(href: str, server: JupyterServer, notebook: str) -> str:
    """The root_dir-relative path that a rendered link in ``notebook`` points to."""
    path = urllib.parse.unquote(urllib.parse.urlsplit(href).path)
    for prefix in ("/files/", "/lab/tree/", "/tree/", "/notebooks/", "/edit/"):
        if path.startswith(prefix):
            return path[len(prefix) :]
    base = Path(notebook).parent
    return os.path.normpath(str(base / path))


# --------------------------------------------------------------------------------------------
# The kernel's own picture, and the browser's
# --------------------------------------------------------------------------------------------

_KERNEL_EXEC_JS = r"""
async ([path, code]) => {
  const app = window.jupyterapp;
  let panel = null;
  for (const w of app.shell.widgets('main')) {
    if (w.context && w.context.path === path && w.sessionContext) { panel = w; }
  }
  if (!panel) throw new Error(`the notebook ${path} is not open`);
  const kernel = panel.sessionContext.session.kernel;
  const future = kernel.requestExecute({code, silent: false, store_history: false});
  let out = '';
  future.onIOPub = (msg) => {
    const t = msg.header.msg_type;
    if (t === 'stream') out += msg.content.text;
    if (t === 'error') out += `KERNEL-ERROR ${msg.content.ename}: ${msg.content.evalue}`;
  };
  await future.done;
  return out;
}
"""


def kernel_exec(page, path: str, code: str) -> str:
    """Run ``code`` in the kernel of the open notebook ``path`` (no cell, no output area);
    returns what it printed. Raises :class:`BrowserTestError` if it raised."""
    out = page.evaluate(_KERNEL_EXEC_JS, [path, code])
    if "KERNEL-ERROR" in out:
        raise BrowserTestError(f"code run in the kernel of {path} failed: {out[-400:]}")
    return out


def kernel_picture(page, path: str, model_id: str):
    """The kernel's complete render (savefig) of the explorer with root box ``model_id``, as an
    RGB array."""
    import base64
    import io

    import numpy as np
    from PIL import Image

    code = (
        "from course_lib.widgets import _reference_png as _course_ref\n"
        f"print(_course_ref({model_id!r}))"
    )
    raw = base64.b64decode(kernel_exec(page, path, code).strip())
    return np.asarray(Image.open(io.BytesIO(raw)).convert("RGB"))


def browser_picture(scope_locator):
    """The pixels of the first ipympl canvas inside ``scope_locator``, as an RGB array."""
    import base64
    import io

    import numpy as np
    from PIL import Image

    url = scope_locator.evaluate(
        "(n) => n.querySelector(__CANVAS__).toDataURL('image/png')".replace("__CANVAS__", _CANVAS)
    )
    raw = base64.b64decode(url.split(",", 1)[1])
    image = Image.open(io.BytesIO(raw))
    rgba = np.asarray(image.convert("RGBA")).astype(float)
    alpha = rgba[:, :, 3:] / 255.0  # an unpainted pixel is transparent: count it as black
    return (rgba[:, :, :3] * alpha).round().astype(np.uint8)


def picture_difference(shown, expected, threshold: int = 80) -> int:
    """How many pixels of either picture have no close match in the other one.

    A pixel matches when some pixel of the other picture within one pixel of the same place
    differs by at most ``threshold`` in every channel (antialiasing and a 1-pixel shift are
    tolerated; a missing label, a ghost of an old one or an unpainted area are not). Pictures
    of different sizes differ everywhere.
    """
    import numpy as np

    a = np.asarray(shown, dtype=np.int16)
    b = np.asarray(expected, dtype=np.int16)
    if a.shape != b.shape:
        return max(a.size, b.size) // 3

    def unmatched(x, y):
        padded = np.pad(y, ((1, 1), (1, 1), (0, 0)), mode="edge")
        best = None
        h, w = x.shape[:2]
        for dy in (0, 1, 2):
            for dx in (0, 1, 2):
                d = np.abs(x - padded[dy : dy + h, dx : dx + w]).max(axis=2)
                best = d if best is None else np.minimum(best, d)
        return int((best > threshold).sum())

    return unmatched(a, b) + unmatched(b, a)


def explorer_boxes(root) -> dict:
    """Bounding boxes (x, right) of the explorer's canvas, readout column and sliders."""
    return root.evaluate(
        """(r) => {
      // relative to the explorer's root box, so that scrolling does not count as moving
      const o = r.getBoundingClientRect();
      const box = (n) => { if (!n) return null; const b = n.getBoundingClientRect();
                           return {x: b.x - o.x, y: b.y - o.y, right: b.right - o.x,
                                   bottom: b.bottom - o.y, w: b.width, h: b.height}; };
      const canvas = r.querySelector(__CANVAS__);
      const readouts = [...r.querySelectorAll('.course-matrix, .course-quaternion, .course-axis,'
          + ' .course-solutions, .course-formula, .course-eigenvalues, .course-rodrigues')];
      const tracks = [...r.querySelectorAll('.course-slider .noUi-target')].map(box);
      const frame = r.querySelector('.course-frame');
      return {root: {x: o.x, y: o.y}, canvas: box(canvas), readouts: readouts.map(box), tracks,
              matrix: box(r.querySelector('.course-matrix')),
              frameLabel: box(frame && frame.querySelector('.widget-label')),
              frameButtons: box(frame && frame.querySelector('button'))};
    }""".replace("__CANVAS__", _CANVAS)
    )


def assert_not_clipped(page, root, what: str) -> dict:
    """Every readout of the explorer is fully inside the notebook panel, nothing scrolls."""
    b = explorer_boxes(root)
    panel = page.locator(".jp-NotebookPanel:visible .jp-WindowedPanel-outer").first
    p = panel.bounding_box()
    right = p["x"] + p["width"]
    for r in [b["canvas"], *b["readouts"]]:
        assert r is not None and r["w"] > 0, f"{what}: a readout is missing or empty: {b}"
        edge = b["root"]["x"] + r["right"]
        assert edge <= right + 0.5, (
            f"{what}: a readout's right edge is at {edge:.0f} px, the notebook panel ends "
            f"at {right:.0f} px"
        )
    overflow = root.evaluate(
        "(r) => [...r.querySelectorAll('.course-matrix, .course-quaternion, .course-solutions,'"
        " + '.course-axis, .course-eigenvalues, .course-rodrigues, .course-formula')]"
        ".filter(n => n.scrollWidth > n.clientWidth + 1).map(n => n.className)"
    )
    assert not overflow, f"{what}: readouts cut off (wider than their box): {overflow}"
    label, button = b["frameLabel"], b["frameButtons"]
    if label is not None and button is not None:  # the Euler explorer's "frame" toggle
        dy = (label["y"] + label["h"] / 2) - (button["y"] + button["h"] / 2)
        gap = button["x"] - label["right"]
        assert abs(dy) <= 4 and 0 <= gap <= 16, (
            f"{what}: the 'frame' label is not beside its buttons (label {label}, first button "
            f"{button}: {dy:+.0f} px apart vertically, {gap:.0f} px horizontally)"
        )
    return b


def check_explorer_screens(page, path: str) -> None:
    """At 1280x800, 1366x768 (file browser open) and 1920x1080: nothing clipped; at 1920 the
    readouts sit next to the picture. Screenshots of every explorer and animation at 1280 and
    1920 (:func:`check_animations`)."""
    stem = Path(path).stem
    panel = page.locator(".jp-NotebookPanel:visible").first
    sizes = [(1280, 800), (1366, 768), (1920, 1080)]
    for w, h in sizes:
        page.set_viewport_size({"width": w, "height": h})
        time.sleep(0.3)
        n = panel.locator(".course-explorer").count()
        for k in range(n):
            root = panel.locator(".course-explorer").nth(k)
            root.scroll_into_view_if_needed(timeout=10_000)
            wait_canvas_image(root, timeout=10)
            b = assert_not_clipped(page, root, f"{path}, explorer {k + 1} at {w}x{h}")
            if w == 1920:
                gap = b["matrix"]["x"] - b["canvas"]["right"]
                assert gap <= 60, f"{path}, explorer {k + 1}: readouts {gap:.0f} px from the dice"
            if w != 1366:
                save_screenshot(root, f"{stem}-explorer{k + 1}-{w}.png")
        if w != 1366:
            check_animations(page, path, w)
    page.set_viewport_size({"width": 1280, "height": 800})


def check_animations(page, path: str, width: int) -> int:
    """Every animation player shows a picture with no click, and its controls stay put when a
    frame changes; saves a screenshot of each. Returns how many there are."""
    stem = Path(path).stem
    panel = page.locator(".jp-NotebookPanel:visible").first
    players = panel.locator(".course-animation")
    n = players.count()
    for k in range(n):
        player = players.nth(k)
        player.scroll_into_view_if_needed(timeout=10_000)
        shown = player.evaluate(
            "(p) => { const i = p.querySelector('img'); const r = i.getBoundingClientRect();"
            " return {w: r.width, h: r.height, natural: i.naturalWidth, complete: i.complete}; }"
        )
        if not (shown["complete"] and shown["natural"] > 0 and shown["w"] >= 700):
            raise BrowserTestError(
                f"{path}: animation {k + 1} shows no picture without a click at {width} px: {shown}"
            )
        offset = (
            "(p) => p.querySelector('.course-animation-controls').getBoundingClientRect().y"
            " - p.getBoundingClientRect().y"
        )  # relative to the player: a click may scroll the page
        y0 = player.evaluate(offset)
        player.locator('button[data-action="next"]').click()
        y1 = player.evaluate(offset)
        if abs(y1 - y0) > 1:
            raise BrowserTestError(
                f"{path}: animation {k + 1}'s controls moved by {y1 - y0:.0f} px on a click"
            )
        save_screenshot(player, f"{stem}-animation{k + 1}-{width}.png")
    return n
