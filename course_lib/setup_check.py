"""Is this computer ready for the course? The environment check of notebook 00.

:func:`check_environment` imports every package the course needs and compares its version with
the oldest one the course is tested with, switches matplotlib to its interactive backend
(``%matplotlib widget``, when it runs inside IPython) and looks for the browser half of the
widgets, the JupyterLab extensions of ipywidgets and ipympl. It prints one line per item
(``ok`` or what is wrong and how to fix it) and returns the list of problems, empty when all is
well. Nothing heavy is imported at module level; ``import course_lib`` does not load this module.

Lecture topic: none (course set-up, notebook 00).

Examples
--------
>>> version_tuple("1.26.4"), version_tuple("0.10.0rc1"), version_tuple("3.8")
((1, 26, 4), (0, 10, 0), (3, 8))
>>> problems = check_environment(
...     needed=[("numpy", "1.0", "arrays"), ("no_such_package_xyz", "1.0", "nothing")],
...     backend=False, extensions=False)  # doctest: +ELLIPSIS
Python 3... (...)
  ok       numpy       ...
  MISSING  no_such_package_xyz (nothing): ModuleNotFoundError: No module named 'no_such_package_xyz'
<BLANKLINE>
1 problem(s):
  - no_such_package_xyz cannot be imported: run `make lab` again, ...
"""

import importlib
import sys
from pathlib import Path

__all__ = ["NEEDED", "FIX", "version_tuple", "check_environment"]

#: ``(package, oldest version the course is tested with, what it is for)``.
NEEDED = (
    ("numpy", "1.26", "arrays and matrices"),
    ("sympy", "1.12", "symbolic derivations"),
    ("matplotlib", "3.8", "pictures"),
    ("ipywidgets", "8.1", "sliders"),
    ("ipympl", "0.9.4", "live figures, %matplotlib widget"),
    ("anywidget", "0.9", "the explorers' pictures"),
    ("course_lib", "0.1", "the course's library"),
)

#: What to do about a missing or old package.
FIX = "run `make lab` again, or `python -m pip install -r environment.txt`, then restart JupyterLab"

#: The JupyterLab extensions the live pictures and sliders need in the browser.
EXTENSIONS = ("@jupyter-widgets/jupyterlab-manager", "jupyter-matplotlib", "anywidget")


def version_tuple(text):
    """The first three numeric parts of a version string, as a tuple of ints.

    Only the leading digits of each part count (``"0rc1"`` is 0), which is enough to compare
    release versions.

    Examples
    --------
    >>> version_tuple("2.4.6") >= version_tuple("1.26")
    True
    >>> version_tuple("1.9.0") < version_tuple("1.26")
    True
    """
    parts = []
    for piece in str(text).split(".")[:3]:
        digits = ""
        for ch in piece:
            if not ch.isdigit():
                break
            digits += ch
        parts.append(int(digits) if digits else 0)
    return tuple(parts)


def _check_packages(needed, problems, say):
    for name, oldest, purpose in needed:
        try:
            module = importlib.import_module(name)
        except Exception as exc:  # ImportError, or a broken installation
            say(f"  MISSING  {name:<11} ({purpose}): {type(exc).__name__}: {exc}")
            problems.append(f"{name} cannot be imported: {FIX}")
            continue
        version = str(getattr(module, "__version__", "?"))
        if version_tuple(version) < version_tuple(oldest):
            say(f"  OLD      {name:<11} {version:<9} needs >= {oldest} ({purpose})")
            problems.append(f"{name} {version} is older than {oldest}: {FIX}")
        else:
            say(f"  ok       {name:<11} {version:<9} ({purpose})")


def _check_backend(problems, say):
    try:
        from IPython import get_ipython
    except ImportError:
        get_ipython = None
    shell = get_ipython() if get_ipython is not None else None
    if shell is None:
        say("  ?        not running in IPython/Jupyter: %matplotlib widget not tried")
        return
    try:
        shell.run_line_magic("matplotlib", "widget")
    except Exception as exc:
        problems.append(f"%matplotlib widget failed ({type(exc).__name__}: {exc}): install ipympl")
        return
    try:
        import matplotlib
    except ImportError:
        return
    backend = matplotlib.get_backend()
    if "ipympl" in backend.lower() or backend.lower() == "widget":
        say(f"  ok       matplotlib backend: {backend} (live figures)")
    else:
        say(f"  PROBLEM  matplotlib backend: {backend} (pictures will not be live)")
        problems.append(f"the matplotlib backend is {backend}, not ipympl: install ipympl")


def _check_extensions(problems, say):
    try:
        from jupyter_core.paths import jupyter_path
    except ImportError:
        say("  ?        jupyter_core is not installed: cannot look for the JupyterLab extensions")
        return
    dirs = jupyter_path("labextensions")
    for ext in EXTENSIONS:
        found = any((Path(d) / ext).is_dir() for d in dirs)
        state = "ok     " if found else "MISSING"
        say(f"  {state}  JupyterLab extension {ext}" + ("" if found else " (not found here)"))
        if not found:
            problems.append(f"the JupyterLab extension {ext} is not installed: {FIX}")


def check_environment(needed=NEEDED, backend=True, extensions=True, say=print):
    """Check the packages, the matplotlib backend and the JupyterLab extensions; print a report.

    Parameters
    ----------
    needed : sequence of (str, str, str)
        ``(package, oldest version, purpose)`` for every package to import (default
        :data:`NEEDED`).
    backend : bool
        Switch matplotlib to ``%matplotlib widget`` (inside IPython only) and check the result.
    extensions : bool
        Look for the JupyterLab extensions of ipywidgets, ipympl and anywidget next to this
        Python.
    say : callable
        Where the report lines go (default :func:`print`).

    Returns
    -------
    list of str
        One sentence per problem, with its fix; empty when everything is ready.

    Examples
    --------
    >>> check_environment(needed=[("numpy", "99.0", "arrays")], backend=False,
    ...                   extensions=False, say=lambda line: None)  # doctest: +ELLIPSIS
    ['numpy ... is older than 99.0: run `make lab` again, ...']
    """
    problems = []
    venv = sys.prefix != sys.base_prefix
    where = f"virtual environment {Path(sys.prefix).name}" if venv else "no virtual environment"
    say(f"Python {sys.version.split()[0]} ({where})")
    _check_packages(needed, problems, say)
    if backend:
        _check_backend(problems, say)
    if extensions:
        _check_extensions(problems, say)
    say("")
    if problems:
        say(f"{len(problems)} problem(s):")
        for p in problems:
            say(f"  - {p}")
    else:
        say("Everything the course needs is installed.")
        say("The live dice below should appear as a picture (if not, read the next cell).")
    return problems
