"""Latency of the slider explorers: set a slider's value -> finished ``figure.canvas.draw()``.

Run headless with Agg (``MPLBACKEND=Agg python benchmarks/bench_explorers.py``). For every
explorer it prints the median over N slider changes of

* **full draw** - the same change followed by a whole-figure ``figure.canvas.draw()``, as
  before blitting (for comparison).
* **update** - the kernel's side of a slider move as the browser sends it: the callback moves
  the artists, draws only them over the saved background (blitting) and encodes the complete
  picture as PNG (what the explorer's picture widget then sends, with the readouts). Target:
  <= 10 ms (CPU time). Also the median number of widget messages a move sends (**msgs**): in
  a real kernel each one costs extra (JSON, signing, zmq), which this headless run does not
  see.
* **re-create** - what a naive ``interact`` does instead: build the explorer again (its figure,
  artists and widgets) and draw it (for comparison).

``--kernel`` also measures the same moves inside a real ipykernel under ``%matplotlib widget``,
explorers with their default picture (the course's canvas widget; the kernel gets
comm messages as the browser would send them; no browser): the CPU time of the kernel's
handling of a move (its main thread, and the whole process, which includes the threads that
send the messages) and the comm messages it publishes per move.

It prints PASS/MISS against the target and asserts nothing: the machine is shared, so a loaded
moment shows up as a MISS that a quiet re-run clears. Figures and artists are counted in the
tests (tests/test_widgets.py), not here.
"""

import os
import statistics
import sys
import time

os.environ.setdefault("MPLBACKEND", "Agg")
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

import matplotlib  # noqa: E402

matplotlib.use("Agg")

from course_lib.widgets import (  # noqa: E402
    axis_angle_explorer,
    euler_explorer,
    quaternion_explorer,
)

UPDATE_TARGET_MS = 10.0
N_CHANGES = 30
#: The update is measured in this many rounds of N_CHANGES moves; the quietest round counts.
ROUNDS = 3
N_RECREATE = 8


def _values(explorer):
    """N_CHANGES slider settings (slider index, value) that sweep every slider."""
    out = []
    for n in range(N_CHANGES):
        i = n % len(explorer.sliders)
        s = explorer.sliders[i]
        lo, hi = float(s.min), float(s.max)
        frac = ((n * 7919) % 97) / 97.0  # a deterministic scatter over the range
        v = lo + (hi - lo) * frac
        if s.step and s.step >= 1:
            v = round(v)
        out.append((i, v))
    return out


def _median_ms(samples):
    return 1000.0 * statistics.median(samples)


def bench_in_place(factory):
    """Median wall-clock and CPU time of (set slider value -> finished canvas.draw())."""
    ex = factory(render="none")
    fig = ex.figure
    fig.canvas.draw()
    wall, cpu = [], []
    for i, v in _values(ex):
        t0, c0 = time.perf_counter(), time.process_time()
        ex.sliders[i].value = v
        fig.canvas.draw()
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return _median_ms(wall), _median_ms(cpu)


def _count_messages():
    """Count the widget messages sent (ipywidgets ``Widget._send``; here the comms are dummies).
    Returns the list that each message appends to, and a function that undoes the counting."""
    import ipywidgets

    sent = []
    original = ipywidgets.Widget._send

    def counting(self, msg, buffers=None):
        sent.append(msg.get("method"))
        return original(self, msg, buffers=buffers)

    ipywidgets.Widget._send = counting

    def undo():
        ipywidgets.Widget._send = original

    return sent, undo


def bench_update(factory):
    """Median wall-clock and CPU time of one slider move with the picture, and the median
    number of widget messages it sends. The move is made as the browser makes it
    (``set_state`` with the slider's whole steps, so ipywidgets' echo counts too); the callback
    recomputes, fills the readouts, draws the moving artists over the saved background
    (blitting) and encodes the complete picture as PNG - the kernel's side of an update; the
    picture and the readouts go out as one message. The lowest of ROUNDS medians is reported:
    the machine is shared, and a round that other work slowed down says nothing about the
    explorer."""
    ex = factory(render="canvas")
    rounds = []
    sent, undo = _count_messages()
    try:
        for r in range(ROUNDS):
            wall, cpu, messages = [], [], []
            for i, v in _values(ex):
                s = ex.sliders[i]
                steps = int(round(v / s.unit)) + r  # each round a little elsewhere
                del sent[:]
                t0, c0 = time.perf_counter(), time.process_time()
                s.set_state({"value": steps})
                wall.append(time.perf_counter() - t0)
                cpu.append(time.process_time() - c0)
                messages.append(len(sent))
            rounds.append((_median_ms(cpu), _median_ms(wall), statistics.median(messages)))
    finally:
        undo()
    assert ex._background is not None, "the update did not blit"
    c, t, n = min(rounds)  # the round least disturbed by other work on the machine
    return t, c, n


def bench_recreate(factory):
    times = []
    for _ in range(N_RECREATE):
        t0 = time.perf_counter()
        ex = factory(render="none")
        ex.figure.canvas.draw()
        times.append(time.perf_counter() - t0)
    return _median_ms(times)


def browser_figures():
    """The key press -> new canvas image latencies of the last browser test run, if any."""
    path = os.path.join(os.path.dirname(__file__), "..", "test-artifacts", "browser", "latency.txt")
    try:
        with open(path) as f:
            return "\n  " + f.read().strip().replace("\n", "\n  ")
    except OSError:
        return "(none yet: run `make test-browser`; its summary prints them)"


_KERNEL_SETUP = """
import time
from course_lib import widgets as _W
_ex = _W.{name}()
_cpu, _thread, _sent = [], [], []
for _s in _ex.sliders:
    def _timed(sync, _orig=_s.set_state):
        c, t = time.process_time(), time.thread_time()
        _orig(sync)
        _cpu.append(time.process_time() - c)
        _thread.append(time.thread_time() - t)
    _s.set_state = _timed
_comm = type(_ex.sliders[0].comm)
if not hasattr(_comm, "_course_publish"):
    _comm._course_publish = _comm.publish_msg
    def _counting(self, *a, **k):
        _sent.append(1)
        return _comm._course_publish(self, *a, **k)
    _comm.publish_msg = _counting
print(" ".join(s.comm.comm_id for s in _ex.sliders))
"""


def bench_in_kernel(names, warm=60, moves=45):
    """Per explorer: median CPU ms of a move in a real kernel (main thread, whole process) and
    the comm messages published per move. The moves are comm messages like the browser's."""
    from jupyter_client.manager import start_new_kernel

    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    env = dict(os.environ, PYTHONPATH=os.path.abspath(root))
    env.pop("MPLBACKEND", None)  # the kernel uses ipympl (%matplotlib widget)
    km, kc = start_new_kernel(kernel_name="python3", env=env)

    def wait_idle(msg_id):
        out = []
        while True:
            m = kc.get_iopub_msg(timeout=120)
            if m["parent_header"].get("msg_id") != msg_id:
                continue
            if m["msg_type"] in ("stream", "error"):
                out.append(m["content"].get("text") or "\n".join(m["content"]["traceback"]))
            if m["msg_type"] == "status" and m["content"]["execution_state"] == "idle":
                return "".join(out)

    def run(code):
        return wait_idle(kc.execute(code))

    def move(comm_id, steps):
        data = {"method": "update", "state": {"value": steps}, "buffer_paths": []}
        msg = kc.session.msg("comm_msg", {"comm_id": comm_id, "data": data})
        kc.shell_channel.send(msg)
        wait_idle(msg["header"]["msg_id"])

    results = {}
    try:
        run("%matplotlib widget")
        for name in names:
            ids = run(_KERNEL_SETUP.format(name=name)).split()
            for n in range(warm + moves):
                if n == warm:
                    run("_cpu.clear(); _thread.clear(); _sent.clear()")
                move(ids[n % len(ids)], (n * 37) % 90 + 5)
            out = run(
                "import statistics as _st; print(1000 * _st.median(_thread), "
                "1000 * _st.median(_cpu), len(_sent) / len(_cpu), _ex.error is None)"
            )
            thread, cpu, msgs, ok = out.split()
            assert ok == "True", f"{name}: the explorer reported an error"
            results[name] = (float(thread), float(cpu), float(msgs))
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)
    return results


def main():
    explorers = [
        ("euler_explorer", euler_explorer),
        ("axis_angle_explorer", axis_angle_explorer),
        ("quaternion_explorer", quaternion_explorer),
    ]
    for _, f in explorers:  # warm up fonts, mathtext and caches
        bench_in_place(f)
        bench_update(f)
    print(
        f"matplotlib {matplotlib.__version__}, backend {matplotlib.get_backend()}, "
        f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}"
    )
    print(
        f"median over {N_CHANGES} slider changes (ms; update: the lowest of {ROUNDS} rounds' "
        f"medians); target: kernel update <= {UPDATE_TARGET_MS:.0f} ms"
    )
    header = (
        f"{'explorer':22s} {'update':>7s} {'(CPU)':>7s} {'result':>7s} {'msgs':>5s} "
        f"{'full draw':>10s} {'re-create':>10s}"
    )
    print(header)
    print("-" * len(header))
    for name, f in explorers:
        t_up, c_up, n_msg = bench_update(f)
        t_full, _ = bench_in_place(f)
        t_new = bench_recreate(f)
        verdict = "PASS" if c_up <= UPDATE_TARGET_MS else "MISS"
        print(
            f"{name:22s} {t_up:7.1f} {c_up:7.1f} {verdict:>7s} {n_msg:5.0f} {t_full:10.1f} "
            f"{t_new:10.1f}"
        )
    print(
        "update: the kernel's side of a slider move (compute, readouts, moving artists over the "
        "saved background, complete PNG); (CPU): its CPU time, judged against the target (on a "
        "loaded machine the wall clock also counts waiting for a core); msgs: widget messages "
        "per move (picture, readouts whose HTML changed, echoes; in a real kernel each also "
        "costs JSON, signing and a zmq send: see --kernel); full draw: the same change with a "
        "whole-figure draw (no blitting, no PNG); re-create: a naive interact"
    )
    if "--kernel" in sys.argv[1:]:
        print(
            f"in a real kernel (%matplotlib widget, comm messages as from the browser; load "
            f"average {os.getloadavg()[0]:.2f}): median CPU ms per move, messages per move"
        )
        for name, (thread, cpu, msgs) in bench_in_kernel([n for n, _ in explorers]).items():
            print(f"  {name:22s} main thread {thread:5.1f}  process {cpu:5.1f}  msgs {msgs:4.1f}")
    print("browser (key press -> new canvas image, Chromium):", browser_figures())


if __name__ == "__main__":
    main()
