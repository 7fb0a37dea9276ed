"""What Binder (and a JupyterHub image built by repo2docker) would build from this repository.

``repo2docker --no-build --debug`` prints the Dockerfile it would build, without Docker: no
daemon is needed (the test points DOCKER_HOST at a socket that does not exist to make sure). The
test runs it on a copy of the files git would hand to Binder (tracked and untracked, not the
ignored ``.venv``), and asserts on the generated build:

* the image's Python is 3.11 or newer (``runtime.txt``);
* a pip step installs ``requirements.txt``, which brings every requirement of
  ``environment.txt`` (the one source of truth), after the base environment is installed;
* ``postBuild`` is run, after the requirements, and it makes the student workspace with
  ``python -m course_lib.workspace``;
* no step would leave JupyterLab below 4.5: repo2docker's base environment pins JupyterLab 4.4.x
  and Notebook 7.4.x (read from its lock file), so the requirements must ask for
  ``jupyterlab>=4.5`` and ``notebook>=7.5`` (which pip then upgrades to), and no step pins
  either lower.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.version import Version

REPO_ROOT = Path(__file__).resolve().parents[2]
JUPYTERLAB_FLOOR = Version("4.5")
NOTEBOOK_FLOOR = Version("7.5")


def binder_files() -> list[str]:
    """The files Binder would see: git's tracked and untracked, not ignored (fresh clone)."""
    try:
        out = subprocess.run(
            ["git", "ls-files", "--cached", "--others", "--exclude-standard"],
            cwd=REPO_ROOT,
            capture_output=True,
            text=True,
            check=True,
        ).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.fail("git is needed to list the repository's files (as Binder would clone them)")
    return [line for line in out.splitlines() if line and (REPO_ROOT / line).exists()]


@pytest.fixture(scope="module")
def r2d(tmp_path_factory) -> dict:
    """repo2docker's Dockerfile (stdout) and log (stderr) for a clean copy of the repository."""
    pytest.importorskip("repo2docker", reason="install the test extra: pip install -e '.[test]'")
    copy = tmp_path_factory.mktemp("binder") / "repo"
    for name in binder_files():
        target = copy / name
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(REPO_ROOT / name, target)  # copy2 keeps postBuild's executable bit
    env = dict(os.environ, DOCKER_HOST="unix:///nonexistent/docker.sock")
    proc = subprocess.run(
        [sys.executable, "-m", "repo2docker", "--no-build", "--debug", str(copy)],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )
    assert proc.returncode == 0, f"repo2docker --no-build failed:\n{proc.stderr[-3000:]}"
    assert "FROM " in proc.stdout, f"repo2docker printed no Dockerfile:\n{proc.stdout[:2000]}"
    return {"dockerfile": proc.stdout, "log": proc.stderr, "copy": copy}


def run_steps(dockerfile: str) -> list[str]:
    """The Dockerfile's RUN and COPY instructions, continuation lines joined, in order."""
    steps, current = [], None
    for line in dockerfile.splitlines():
        if current is not None:
            current += " " + line.strip()
            if not line.rstrip().endswith("\\"):
                steps.append(current)
                current = None
            continue
        if re.match(r"^(RUN|COPY)\s", line):
            if line.rstrip().endswith("\\"):
                current = line.strip()
            else:
                steps.append(line.strip())
    return steps


def index_of(steps: list[str], pattern: str) -> int:
    found = [i for i, s in enumerate(steps) if re.search(pattern, s)]
    assert found, f"no build step matches {pattern!r}; the steps are:\n" + "\n".join(steps)
    return found[0]


def read_requirements(path: Path, seen: set | None = None) -> list[str]:
    """Requirement lines of a pip requirements file, following ``-r`` includes."""
    seen = seen or set()
    if path in seen:
        return []
    seen.add(path)
    lines = []
    for raw in path.read_text().splitlines():
        line = raw.split(" #")[0].strip()
        if not line or line.startswith("#"):
            continue
        match = re.match(r"^(?:-r|--requirement)\s*(\S+)$", line)
        if match:
            lines += read_requirements(path.parent / match.group(1), seen)
        else:
            lines.append(line)
    return lines


def specs(lines: list[str]) -> dict[str, Requirement]:
    out = {}
    for line in lines:
        if line.startswith("-"):  # -e ., options
            continue
        req = Requirement(line)
        out[req.name.lower().replace("_", "-")] = req
    return out


def floor_of(req: Requirement) -> Version | None:
    """The lowest version the requirement's specifier allows (from >=, >, ==, ~=), or None."""
    lows = [Version(s.version) for s in req.specifier if s.operator in (">=", ">", "==", "~=")]
    return max(lows) if lows else None


def base_env_lock(r2d: dict) -> Path:
    """repo2docker's lock file for the image's Python (its base server environment)."""
    import repo2docker

    major, minor = image_python(r2d)
    folder = Path(repo2docker.__file__).parent / "buildpacks" / "conda"
    lock = folder / f"environment.py-{major}.{minor}-linux-64.lock"
    assert lock.is_file(), f"repo2docker has no lock file {lock.name} in {folder}"
    return lock


def lock_version(lock: Path, name: str) -> Version:
    match = re.search(
        rf"/{re.escape(name)}-(\d[\w.]*)-[^/-]+\.(?:conda|tar\.bz2)", lock.read_text()
    )
    assert match, f"{lock.name} does not pin {name}"
    return Version(match.group(1))


def image_python(r2d: dict) -> tuple[int, int]:
    match = re.search(r"Building conda environment for python=(\d+)\.(\d+)", r2d["log"])
    assert match, f"repo2docker's log does not say which Python it uses:\n{r2d['log'][-2000:]}"
    return int(match.group(1)), int(match.group(2))


# ----------------------------------------------------------------------------------------------


def test_image_python_is_current(r2d):
    assert image_python(r2d) >= (3, 11), (
        f"repo2docker would build Python {'.'.join(map(str, image_python(r2d)))}: runtime.txt "
        "should ask for python-3.12"
    )
    assert "Python version unspecified" not in r2d["log"]
    steps = run_steps(r2d["dockerfile"])
    major, minor = image_python(r2d)
    # The base environment is installed from the lock file of that Python (name escaped by r2d).
    index_of(steps, rf"environment-2epy-2d{major}-2e{minor}-2dlinux-2d64-2elock")


def test_build_installs_the_course_requirements(r2d):
    steps = run_steps(r2d["dockerfile"])
    base = index_of(steps, r"install-base-env")
    pip = index_of(steps, r'pip install --no-cache-dir -r "?requirements\.txt"?')
    assert pip > base, "requirements.txt must be installed after the base environment"
    wanted = specs(read_requirements(REPO_ROOT / "environment.txt"))
    got = specs(read_requirements(r2d["copy"] / "requirements.txt"))
    missing = sorted(set(wanted) - set(got))
    assert not missing, f"requirements.txt does not bring {missing} from environment.txt"
    for name in ("numpy", "matplotlib", "ipywidgets", "ipympl", "anywidget", "sympy", "jupyterlab"):
        assert name in got, f"requirements.txt does not install {name}"
    # course_lib itself: `-e .` in the requirements, or repo2docker's `pip install .` step.
    local = "-e ." in read_requirements(r2d["copy"] / "requirements.txt")
    assert local or any(re.search(r"pip install --no-cache-dir \.$", s) for s in steps)


def _data_files(r2d, target: str) -> list[tuple[str, dict]]:
    """The JSON files pyproject.toml installs into ``target`` (``pip install .``), loaded."""
    try:
        import tomllib
    except ImportError:  # Python 3.10
        tomllib = pytest.importorskip("tomli")

    pyproject = tomllib.loads((r2d["copy"] / "pyproject.toml").read_text())
    files = pyproject["tool"]["setuptools"]["data-files"]
    assert target in files, f"pyproject.toml installs nothing into {target}"
    return [(name, json.loads((r2d["copy"] / name).read_text())) for name in files[target]]


def test_build_installs_the_course_jupyterlab_setting(r2d):
    """``pip install .`` (not editable) installs pyproject's data file into the image's
    ``share/jupyter/lab/settings/overrides.d``: no widget message to a kernel subshell."""
    steps = run_steps(r2d["dockerfile"])
    index_of(steps, r"pip install --no-cache-dir \.$")
    for name, setting in _data_files(r2d, "share/jupyter/lab/settings/overrides.d"):
        kernels = setting["@jupyterlab/apputils-extension:kernels-settings"]
        assert kernels["commsOverSubshells"] == "disabled", name


def test_build_installs_the_course_server_extension(r2d):
    """``pip install .`` installs the config that enables course_lib.server_extension into the
    image's ``etc/jupyter/jupyter_server_config.d``."""
    steps = run_steps(r2d["dockerfile"])
    index_of(steps, r"pip install --no-cache-dir \.$")
    for name, config in _data_files(r2d, "etc/jupyter/jupyter_server_config.d"):
        assert config["ServerApp"]["jpserver_extensions"]["course_lib.server_extension"], name


def test_build_installs_the_course_page_config(r2d):
    """``pip install .`` installs the page config that turns off JupyterLab's busy tab icon into
    the image's ``etc/jupyter/labconfig/page_config.d``."""
    steps = run_steps(r2d["dockerfile"])
    index_of(steps, r"pip install --no-cache-dir \.$")
    for name, config in _data_files(r2d, "etc/jupyter/labconfig/page_config.d"):
        assert config["disabledExtensions"]["@jupyterlab/application-extension:faviconbusy"], name


def test_build_runs_postbuild_which_makes_the_workspace(r2d):
    steps = run_steps(r2d["dockerfile"])
    pip = index_of(steps, r'pip install --no-cache-dir -r "?requirements\.txt"?')
    post = index_of(steps, r"^RUN \./postBuild$")
    assert post > pip, "postBuild must run after the requirements are installed"
    script = r2d["copy"] / "postBuild"
    assert os.access(script, os.X_OK), "postBuild is not executable in git (chmod +x postBuild)"
    commands = [
        line.strip()
        for line in script.read_text().splitlines()
        if line.strip() and not line.lstrip().startswith("#")
    ]
    assert "python -m course_lib.workspace" in commands, (
        f"postBuild should make the student workspace with `python -m course_lib.workspace`; it "
        f"runs {commands}"
    )


def test_no_step_leaves_jupyterlab_below_4_5(r2d):
    lock = base_env_lock(r2d)
    base_lab, base_nb = lock_version(lock, "jupyterlab"), lock_version(lock, "notebook")
    reqs = specs(read_requirements(r2d["copy"] / "requirements.txt"))

    # The requirements raise JupyterLab (and Notebook 7, which pins JupyterLab) above the base.
    lab = reqs.get("jupyterlab")
    assert lab is not None and floor_of(lab) is not None and floor_of(lab) >= JUPYTERLAB_FLOOR, (
        f"requirements.txt asks for {lab}, which repo2docker's base JupyterLab {base_lab} "
        f"satisfies: it needs jupyterlab>={JUPYTERLAB_FLOOR}"
    )
    assert not lab.specifier.contains(str(base_lab)), f"{lab} accepts the base's {base_lab}"
    if base_nb.major == 7:
        nb = reqs.get("notebook")
        assert nb is not None and floor_of(nb) is not None and floor_of(nb) >= NOTEBOOK_FLOOR, (
            f"the base environment has Notebook {base_nb}, which pins JupyterLab below 4.5: the "
            f"requirements need notebook>={NOTEBOOK_FLOOR} (they ask for {nb})"
        )

    # No step, and nothing postBuild runs, pins JupyterLab or Notebook lower.
    low_pin = re.compile(r"\b(jupyterlab|notebook)\s*(==|<=|<|~=)\s*(\d+(?:\.\d+)*)")
    texts = run_steps(r2d["dockerfile"]) + [(r2d["copy"] / "postBuild").read_text()]
    for text in texts:
        for name, op, version in low_pin.findall(text):
            floor = JUPYTERLAB_FLOOR if name == "jupyterlab" else NOTEBOOK_FLOOR
            assert not (op in ("==", "~=", "<=") and Version(version) < floor), text
            assert not (op == "<" and Version(version) <= floor), text
    for line in read_requirements(r2d["copy"] / "requirements.txt"):
        if line.startswith("-"):
            continue
        req = Requirement(line)
        if req.name.lower() in ("jupyterlab", "notebook"):
            floor = JUPYTERLAB_FLOOR if req.name.lower() == "jupyterlab" else NOTEBOOK_FLOOR
            below = [v for v in ("4.4.9", "4.4.99", "7.4.7", "7.4.99") if Version(v) < floor]
            assert not any(req.specifier.contains(v) for v in below), f"{line} allows {below}"


def test_postbuild_makes_the_workspace_that_the_binder_link_opens(r2d):
    """postBuild, run as repo2docker runs it (in the repository folder), creates the student
    copy that the README's Binder link opens."""
    copy = r2d["copy"]
    env = dict(os.environ, PATH=str(Path(sys.executable).parent) + os.pathsep + os.environ["PATH"])
    proc = subprocess.run(
        ["bash", "./postBuild"], cwd=copy, env=env, capture_output=True, text=True, timeout=300
    )
    assert proc.returncode == 0, f"postBuild failed:\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}"
    readme = (REPO_ROOT / "README.md").read_text()
    links = re.findall(r"https://mybinder\.org/v2/gh/[^)\s\]]+", readme)
    assert links, "README.md has no Binder link"
    for link in links:
        match = re.search(r"\?urlpath=lab/tree/(workspace/[\w.-]+\.ipynb)$", link)
        assert match, f"the Binder link {link} does not end in ?urlpath=lab/tree/workspace/..."
        assert (copy / match.group(1)).is_file(), f"postBuild did not create {match.group(1)}"
    notebooks = sorted(p.name for p in (copy / "notebooks").glob("*.ipynb"))
    made = sorted(p.name for p in (copy / "workspace").glob("*.ipynb"))
    assert made == notebooks, f"workspace/ has {made}, notebooks/ has {notebooks}"
