"""A Jupyter server extension: kernel messages reach the browser without Nagle's delay.

Why (issue 12, the explorers' latency)
--------------------------------------
A slider move makes the kernel send several small messages in a row: "busy", the slider's echo,
the new picture, the readouts, "idle". The Jupyter server forwards each to the browser over the
kernel's websocket. Tornado leaves Nagle's algorithm on for websockets, and jupyter_server does
not turn it off, so a small message written while the previous one is not yet acknowledged
waits for that acknowledgement, and the receiving side delays acknowledgements by up to 40 ms
(Linux's delayed ACK). Measured on the course machine with a websocket client and
``print``-free cells: from sending a cell to its "idle" status 48 ms through the server, 7 ms
with this extension (4 ms talking to the kernel directly). In the browser the explorers'
messages lost 5-25 ms per slider move to the same cause.

What it does
------------
It turns on ``TCP_NODELAY`` on every kernel websocket the server opens, by subclassing the
server's kernel websocket connection class (whatever class is configured, the default
``ZMQChannelsWebsocketConnection`` or a gateway's) with a ``connect`` that first calls the
handler's ``set_nodelay(True)``. Nothing else changes: the same messages, in the same order.

How it is enabled
-----------------
``jupyter/jupyter_server_config.d/course_lib.json`` enables it; ``make setup`` copies that file
into ``.venv/etc/jupyter/jupyter_server_config.d/`` and ``pip install .`` (Binder, the hub image)
installs it there as a data file. A server whose environment does not have ``course_lib`` logs
that the extension was not found and runs as before. By hand::

    jupyter server extension enable course_lib.server_extension

Examples
--------
>>> from course_lib.server_extension import no_delay_connection_class
>>> class Connection:
...     def __init__(self, handler):
...         self.websocket_handler = handler
...     def connect(self):
...         return "connected"
>>> class Handler:
...     def set_nodelay(self, value):
...         print("nodelay", value)
>>> no_delay_connection_class(Connection)(Handler()).connect()
nodelay True
'connected'
"""

from __future__ import annotations

import logging

__all__ = ["no_delay_connection_class"]

_LOG = logging.getLogger(__name__)
_SETTING = "kernel_websocket_connection_class"


def no_delay_connection_class(base: type) -> type:
    """A subclass of the kernel websocket connection class ``base`` whose ``connect`` first
    turns on ``TCP_NODELAY`` for the websocket (``websocket_handler.set_nodelay(True)``).

    Parameters
    ----------
    base : type
        The server's connection class (``ServerApp.kernel_websocket_connection_class``); it has
        a ``websocket_handler`` attribute and a ``connect()`` method.

    Returns
    -------
    type
        ``base`` itself if it already is such a subclass, else the subclass.
    """
    if getattr(base, "_course_no_delay", False):
        return base

    def connect(self):
        try:
            self.websocket_handler.set_nodelay(True)
        except Exception as exc:  # noqa: BLE001 - a closed stream: connect() reports it
            _LOG.debug("course_lib: could not set TCP_NODELAY on the kernel websocket: %s", exc)
        return base.connect(self)

    return type(
        f"NoDelay{base.__name__}",
        (base,),
        {"connect": connect, "_course_no_delay": True, "__module__": __name__},
    )


def _jupyter_server_extension_points():
    return [{"module": "course_lib.server_extension"}]


def _load_jupyter_server_extension(serverapp) -> None:
    settings = serverapp.web_app.settings
    base = settings.get(_SETTING)
    if base is None:
        serverapp.log.warning("course_lib.server_extension: no %s in the server settings", _SETTING)
        return
    settings[_SETTING] = no_delay_connection_class(base)
    serverapp.log.info(
        "course_lib.server_extension: kernel websockets send without Nagle's delay (%s)",
        settings[_SETTING].__name__,
    )
