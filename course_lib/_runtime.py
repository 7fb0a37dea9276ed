"""How the course is being run: interactively, or by the grader.

The grader (``python -m course_lib.grade``) sets ``COURSE_LIB_GRADING=1`` in the environment of
the kernels it starts. Explorers then draw one static picture and create no ipywidgets, because
widgets under nbclient can hang (see the tooling notes).
"""

import os

GRADING_ENV = "COURSE_LIB_GRADING"


def grading():
    """Return True when the course is being graded (``COURSE_LIB_GRADING=1``)."""
    return os.environ.get(GRADING_ENV, "") == "1"
