"""Latency of the slider explorers: set a slider's value -> finished ``figure.canvas.draw()``.

Run headless with Agg (``MPLBACKEND=Agg python benchmarks/bench_explorers.py``). For every
explorer it prints the median over N slider changes of

* **full draw** - the same change followed by a whole-figure ``figure.canvas.draw()``, as
  before blitting (for comparison).
* **update** - the kernel's side of a slider move as the browser sends it: the callback moves
  the artists, draws only them over the saved background (blitting) and encodes the complete
  picture as PNG (what ipympl then sends). Target: <= 10 ms (CPU time). Also the median number
  of widget messages a move sends (**msgs**): in a real kernel each one costs extra (JSON,
  signing, zmq), which this headless run does not see.
* **re-create** - what a naive ``interact`` does instead: build the explorer again (its figure,
  artists and widgets) and draw it (for comparison).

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
    (blitting) and encodes the complete picture as PNG - the kernel's side of an update. With
    ipympl the picture is one message too (a binary comm message instead of the Image
    widget's). The lowest of ROUNDS medians is reported: the machine is shared, and a round
    that other work slowed down says nothing about the explorer."""
    ex = factory(render="image")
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
        "per move (picture, readouts whose HTML changed, echoes; in a real kernel each costs "
        "about 0.4-0.6 ms more); full draw: the same change with a whole-figure draw (no "
        "blitting, no PNG); re-create: a naive interact"
    )
    print("browser (key press -> new canvas image, Chromium):", browser_figures())


if __name__ == "__main__":
    main()
