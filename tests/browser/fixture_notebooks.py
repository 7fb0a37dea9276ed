"""Notebooks the browser tests write into the server's scratch root (never into the repository).

They are made here, not stored as ``.ipynb`` files, so that nbval does not collect them.

* ``explorer_fixture.ipynb``: ``%matplotlib widget`` and the dice explorer, the smallest notebook
  on which the harness can be checked independently of the course notebooks.
* ``broken_outputs.ipynb``: what a student sees when things go wrong (an ipympl figure shown as
  ``Canvas(...)`` text, "Error displaying widget: model not found", a traceback) next to a plain
  warning, to show that the detectors fire on each problem and not on the warning.
* ``kernel_dies.ipynb``: a cell that kills its kernel.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

EXPLORER_FIXTURE = "fixtures/explorer_fixture.ipynb"
BROKEN_OUTPUTS = "fixtures/broken_outputs.ipynb"
KERNEL_DIES = "fixtures/kernel_dies.ipynb"

_EXPLORER_CELLS = [
    "%matplotlib widget",
    "from course_lib.widgets import euler_explorer",
    "ex = euler_explorer()\nex",
]

# Used only while course_lib.widgets.euler_explorer does not exist: the same DOM hooks, built
# from plain ipywidgets and an ipympl figure of a cube.
_STAND_IN_CELLS = [
    "%matplotlib widget",
    """\
import ipywidgets as w
import matplotlib.pyplot as plt
import numpy as np
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

def _rot(axis, t):
    c, s = np.cos(t), np.sin(t)
    return {"X": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]),
            "Y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
            "Z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis]

def _matrix(deg, seq, frame):
    seq = seq.replace("-", "")
    mats = [_rot(a, np.radians(d)) for a, d in zip(seq, deg)]
    if frame == "space":
        mats = mats[::-1]
    return mats[0] @ mats[1] @ mats[2]

corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * 0.5
faces = [[0, 1, 3, 2], [4, 5, 7, 6], [0, 1, 5, 4], [2, 3, 7, 6], [0, 2, 6, 4], [1, 3, 7, 5]]
with plt.ioff():
    fig = plt.figure(figsize=(4, 4))
    ax = fig.add_subplot(projection="3d")
ax.set(xlim=(-1, 1), ylim=(-1, 1), zlim=(-1, 1))
pc = Poly3DCollection([corners[f] for f in faces], facecolors=plt.cm.tab10(range(6)))
ax.add_collection3d(pc)
fig.canvas.header_visible = False
sliders = [w.IntSlider(0, min=-180, max=180, step=1, description=f"t{i + 1}") for i in range(3)]
for i, s in enumerate(sliders):
    s.add_class("course-slider")
    s.add_class(f"course-slider-{i}")
seq = w.Dropdown(options=["X-Y-Z", "Z-Y-Z"], value="X-Y-Z")
frame = w.ToggleButtons(options=["body", "space"])
html = w.HTML()
html.add_class("course-matrix")

def update(*_):
    R = _matrix([s.value for s in sliders], seq.value, frame.value)
    rows = "".join("<tr>" + "".join(f'<td data-row="{i}" data-col="{j}">{R[i, j]:.4f}</td>'
                   for j in range(3)) + "</tr>" for i in range(3))
    html.value = f"<table>{rows}</table>"
    pc.set_verts([(corners @ R.T)[f] for f in faces])
    fig.canvas.draw_idle()

for s in (*sliders, seq, frame):
    s.observe(update, names="value")
update()
root = w.VBox([seq, frame, *sliders, html, fig.canvas])
root.add_class("course-explorer")
root.add_class("course-euler-explorer")
root""",
]

_BROKEN_CELLS = [
    # What ipympl's figure looks like when its frontend is missing.
    "display({'text/plain': 'Canvas(toolbar=Toolbar(toolitems=[(\"Home\", \"Reset original "
    'view", "home", "home")]))\'}, raw=True)',
    # A widget view whose model the frontend does not know.
    "display({'application/vnd.jupyter.widget-view+json': {'model_id': 'f' * 32, "
    "'version_major': 2, 'version_minor': 0}, 'text/plain': 'VBox()'}, raw=True)",
    "import warnings\nwarnings.warn('only a warning, not a problem')",
    "raise ValueError('deliberate error for the detector test')",
]

_KERNEL_DIES_CELLS = ["import os\nos._exit(1)"]


def _notebook(sources: list[str]) -> dict:
    return {
        "cells": [
            {
                "cell_type": "code",
                "execution_count": None,
                "id": f"cell-{i}",
                "metadata": {},
                "outputs": [],
                "source": source,
            }
            for i, source in enumerate(sources)
        ],
        "metadata": {
            "kernelspec": {
                "display_name": "Python 3 (ipykernel)",
                "language": "python",
                "name": "python3",
            },
            "language_info": {"name": "python"},
        },
        "nbformat": 4,
        "nbformat_minor": 5,
    }


def write_fixture_notebooks(root: Path, stand_in: bool = False) -> None:
    """Write the three fixture notebooks under ``root/fixtures``.

    ``stand_in=True`` builds the explorer fixture from plain widgets with the same DOM hooks.
    """
    folder = Path(root) / "fixtures"
    folder.mkdir(parents=True, exist_ok=True)
    for name, cells in (
        (EXPLORER_FIXTURE, _STAND_IN_CELLS if stand_in else _EXPLORER_CELLS),
        (BROKEN_OUTPUTS, _BROKEN_CELLS),
        (KERNEL_DIES, _KERNEL_DIES_CELLS),
    ):
        (Path(root) / name).write_text(json.dumps(_notebook(cells), indent=1))


def copy_course_notebooks(source: Path, root: Path) -> Path:
    """Copy the course's notebooks folder into ``root/notebooks``, without stored outputs.

    Outputs and execution counts are cleared in the copies, so that every number the test later
    sees comes from its own Run All. The repository's files are never touched.
    """
    target = Path(root) / "notebooks"
    if target.exists():
        shutil.rmtree(target)
    if not Path(source).is_dir():
        target.mkdir(parents=True)
        return target
    shutil.copytree(source, target, ignore=shutil.ignore_patterns(".ipynb_checkpoints"))
    for path in target.rglob("*.ipynb"):
        notebook = json.loads(path.read_text())
        for cell in notebook.get("cells", []):
            if cell.get("cell_type") == "code":
                cell["outputs"] = []
                cell["execution_count"] = None
        path.write_text(json.dumps(notebook, indent=1))
    return target
