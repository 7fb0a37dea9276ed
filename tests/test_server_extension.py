"""The course's Jupyter server extension (``course_lib.server_extension``): kernel websockets
with TCP_NODELAY, installed and enabled for the server of the course's environment.

The end-to-end check (a real server, a websocket client, the extension's log line and the
delay of a cell's last message) is in ``tests/browser/test_server_latency.py``.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from course_lib import server_extension as ext

REPO = Path(__file__).resolve().parents[1]
CONFIG = REPO / "jupyter" / "jupyter_server_config.d" / "course_lib.json"


class _Handler:
    def __init__(self, fail=False):
        self.calls = []
        self.fail = fail

    def set_nodelay(self, value):
        if self.fail:
            raise RuntimeError("stream closed")
        self.calls.append(value)


class _Connection:
    def __init__(self, handler):
        self.websocket_handler = handler
        self.nodelay_at_connect = None

    def connect(self):
        self.nodelay_at_connect = list(self.websocket_handler.calls)
        return "future"


def test_connection_sets_nodelay_before_it_connects():
    cls = ext.no_delay_connection_class(_Connection)
    assert issubclass(cls, _Connection) and cls is not _Connection
    conn = cls(_Handler())
    assert conn.connect() == "future"  # the base class's return value, unchanged
    assert conn.nodelay_at_connect == [True]


def test_connection_still_connects_when_nodelay_fails():
    conn = ext.no_delay_connection_class(_Connection)(_Handler(fail=True))
    assert conn.connect() == "future"


def test_wrapping_twice_returns_the_same_class():
    cls = ext.no_delay_connection_class(_Connection)
    assert ext.no_delay_connection_class(cls) is cls


def test_the_real_connection_class_is_wrapped():
    channels = pytest.importorskip("jupyter_server.services.kernels.connection.channels")
    base = channels.ZMQChannelsWebsocketConnection
    cls = ext.no_delay_connection_class(base)
    assert issubclass(cls, base) and cls.connect is not base.connect


class _Log:
    def __init__(self):
        self.lines = []

    def info(self, *a):
        self.lines.append(a[0] % a[1:])

    warning = info


class _App:
    def __init__(self, settings):
        self.web_app = type("W", (), {"settings": settings})()
        self.log = _Log()


def test_loading_the_extension_replaces_the_configured_class():
    app = _App({"kernel_websocket_connection_class": _Connection})
    ext._load_jupyter_server_extension(app)
    cls = app.web_app.settings["kernel_websocket_connection_class"]
    assert issubclass(cls, _Connection) and cls._course_no_delay
    assert "without Nagle's delay" in app.log.lines[-1]


def test_loading_the_extension_without_the_setting_warns_and_changes_nothing():
    app = _App({})
    ext._load_jupyter_server_extension(app)
    assert app.web_app.settings == {}
    assert "no kernel_websocket_connection_class" in app.log.lines[-1]


def test_the_extension_point_names_the_module():
    assert ext._jupyter_server_extension_points() == [{"module": "course_lib.server_extension"}]


def test_config_file_enables_it_and_setup_and_pyproject_install_it():
    config = json.loads(CONFIG.read_text())
    assert config["ServerApp"]["jpserver_extensions"]["course_lib.server_extension"] is True
    try:
        import tomllib
    except ImportError:  # Python 3.10
        tomllib = pytest.importorskip("tomli")
    data = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]["data-files"]
    assert data["etc/jupyter/jupyter_server_config.d"] == [
        "jupyter/jupyter_server_config.d/course_lib.json"
    ]
    makefile = (REPO / "Makefile").read_text()
    assert "cp jupyter/jupyter_server_config.d/course_lib.json $(VENV)/etc/jupyter/" in makefile


def test_import_course_lib_does_not_import_the_server_extension():
    import subprocess
    import sys

    code = "import sys, course_lib; print('course_lib.server_extension' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
