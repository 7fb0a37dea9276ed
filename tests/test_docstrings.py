"""Every example in the docstrings of the mathematics modules runs and prints what it says."""

import doctest
import importlib

import numpy as np
import pytest

import course_lib

MODULES = ["rotation", "position", "axis_angle", "euler", "quaternion", "symbolic", "nbtools"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples_run_and_match(name):
    module = importlib.import_module(f"course_lib.{name}")
    globs = {"np": np, **{k: getattr(course_lib, k) for k in course_lib.__all__}}
    globs.update({k: getattr(module, k) for k in getattr(module, "__all__", [])})
    result = doctest.testmod(
        module, extraglobs=globs, optionflags=doctest.NORMALIZE_WHITESPACE, report=True
    )
    assert result.attempted > 0, f"course_lib.{name} has no examples"
    assert result.failed == 0, f"{result.failed} docstring example(s) of course_lib.{name} failed"
