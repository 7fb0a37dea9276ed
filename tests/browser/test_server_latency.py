"""The course's server extension is active in the test server, and what it saves is printed.

``course_lib.server_extension`` turns on TCP_NODELAY for kernel websockets (without it a
kernel's second small message in a row waits for the first one's acknowledgement, which the
receiver delays by up to 40 ms). This test checks that the server of the course's environment
loaded it, then runs 20 empty cells over the kernel websocket, as JupyterLab does, and prints
the median time from sending a cell to its "idle" status (not asserted: the machine is shared).
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import json
import statistics
import time
import uuid

import pytest

pytestmark = [pytest.mark.browser]

LOADED = "course_lib.server_extension: kernel websockets send without Nagle's delay"


async def _cells_to_idle(server, n: int) -> list[float]:
    from tornado.websocket import websocket_connect

    status, kernel = server.api("POST", "/api/kernels", {"name": "python3"}, timeout=30)
    assert status == 201, f"starting a kernel answered {status}"
    url = f"ws://127.0.0.1:{server.port}/api/kernels/{kernel['id']}/channels?token={server.token}"
    ws = await websocket_connect(url)
    session = uuid.uuid4().hex
    out = []
    try:
        for i in range(n + 3):
            msg_id = uuid.uuid4().hex
            header = {"msg_id": msg_id, "msg_type": "execute_request", "session": session,
                      "username": "", "version": "5.3", "date": ""}  # fmt: skip
            content = {"code": "pass", "silent": False, "store_history": False,
                       "user_expressions": {}, "allow_stdin": False}  # fmt: skip
            message = {"header": header, "parent_header": {}, "metadata": {},
                       "content": content, "channel": "shell", "buffers": []}  # fmt: skip
            t0 = time.perf_counter()
            await ws.write_message(json.dumps(message))
            while True:
                raw = await asyncio.wait_for(ws.read_message(), timeout=30)
                assert raw is not None, "the kernel websocket closed"
                reply = json.loads(raw)
                if reply["parent_header"].get("msg_id") != msg_id:
                    continue
                if reply["msg_type"] == "status" and reply["content"]["execution_state"] == "idle":
                    break
            if i >= 3:  # the first cells warm the kernel up
                out.append(1000 * (time.perf_counter() - t0))
    finally:
        ws.close()
        server.api("DELETE", f"/api/kernels/{kernel['id']}", timeout=30)
    return out


def test_server_extension_is_loaded_and_its_effect_printed(jupyter_server, browser_report):
    log = jupyter_server.log_path.read_text(errors="replace")
    assert LOADED in log, (
        "the course's server extension is not active in the test server (is "
        "jupyter/jupyter_server_config.d/course_lib.json in <env>/etc/jupyter/"
        f"jupyter_server_config.d?); server log:\n{jupyter_server.log_tail()}"
    )
    # In a thread of its own: Playwright's sync API keeps an event loop running in this one.
    with concurrent.futures.ThreadPoolExecutor(1) as pool:
        times = pool.submit(asyncio.run, _cells_to_idle(jupyter_server, 20)).result(timeout=300)
    browser_report.append(
        "kernel websocket: an empty cell to its 'idle' status median "
        f"{statistics.median(times):.1f} ms over {len(times)} cells (max {max(times):.1f}; "
        "about 48 ms with Nagle's delay, measured before course_lib.server_extension)"
    )
