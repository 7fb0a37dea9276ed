"""The course's JupyterLab page config (``jupyter/labconfig/page_config.d/course_lib.json``):
JupyterLab without its busy tab icon, installed for the server of the course's environment.

JupyterLab's ``faviconbusy`` plugin swaps the tab's icon whenever the kernel turns busy or idle,
which a slider move does each time: the browser re-requested the icon from the server on every
move, in the middle of the move's messages, and each new picture reached the screen about 9 ms
later (docs/deploying.md). The end-to-end checks: the browser tests record every request during
the explorers' key presses and find none for the icon (tests/browser/test_explorer_screens.py);
the hub environment's server disables the plugin (tests/deploy/test_hub_env.py).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
CONFIG = REPO / "jupyter" / "labconfig" / "page_config.d" / "course_lib.json"
PLUGIN = "@jupyterlab/application-extension:faviconbusy"


def test_page_config_disables_only_the_busy_favicon():
    config = json.loads(CONFIG.read_text())
    assert config == {"disabledExtensions": {PLUGIN: True}}


def test_setup_and_pyproject_install_the_page_config():
    try:
        import tomllib
    except ImportError:  # Python 3.10
        tomllib = pytest.importorskip("tomli")
    data = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]["data-files"]
    assert data["etc/jupyter/labconfig/page_config.d"] == [
        "jupyter/labconfig/page_config.d/course_lib.json"
    ]
    makefile = (REPO / "Makefile").read_text()
    assert (
        "cp jupyter/labconfig/page_config.d/course_lib.json $(VENV)/etc/jupyter/labconfig/"
        in makefile
    )


def test_the_plugin_exists_in_the_installed_jupyterlab():
    """If JupyterLab renamed the plugin, the page config would silently disable nothing."""
    pytest.importorskip("jupyterlab")
    static = Path(sys.prefix) / "share" / "jupyter" / "lab" / "static"
    bundles = sorted(static.glob("*.js"))
    assert bundles, f"no JupyterLab bundle in {static}"
    assert any(PLUGIN.encode() in path.read_bytes() for path in bundles), (
        f"JupyterLab's bundles in {static} have no plugin {PLUGIN!r}: renamed upstream? Update "
        f"{CONFIG.relative_to(REPO)}"
    )


def test_jupyterlab_reads_the_drop_in_directory(tmp_path):
    """The page config JupyterLab serves merges ``labconfig/page_config.d/*.json`` of every
    Jupyter config directory (jupyter_server's ConfigManager, as jupyterlab_server builds it),
    and ``<env>/etc/jupyter``, where the file is installed, is one of them."""
    pytest.importorskip("jupyterlab_server")
    from jupyter_core.paths import jupyter_config_path
    from jupyter_server.services.config.manager import ConfigManager

    labconfig = tmp_path / "labconfig"
    (labconfig / "page_config.d").mkdir(parents=True)
    assert ConfigManager(read_config_path=[str(labconfig)]).get("page_config") == {}
    (labconfig / "page_config.d" / "course_lib.json").write_text(CONFIG.read_text())
    page = ConfigManager(read_config_path=[str(labconfig)]).get("page_config")
    assert page["disabledExtensions"][PLUGIN] is True
    env_config = str(Path(sys.prefix) / "etc" / "jupyter")
    assert env_config in jupyter_config_path()
