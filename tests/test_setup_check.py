"""The environment check of notebook 00 (course_lib.setup_check)."""

from course_lib import setup_check


def run(**kwargs):
    lines = []
    problems = setup_check.check_environment(say=lines.append, **kwargs)
    return problems, lines


def test_everything_installed_reports_no_problem():
    problems, lines = run(backend=False, extensions=False)
    assert problems == []
    assert sum(line.startswith("  ok ") for line in lines) == len(setup_check.NEEDED)
    assert "Everything the course needs is installed." in lines


def test_missing_and_old_packages_are_problems_with_the_fix():
    needed = [("no_such_package_xyz", "1.0", "x"), ("numpy", "99.0", "arrays")]
    problems, lines = run(needed=needed, backend=False, extensions=False)
    assert len(problems) == 2
    assert problems[0].startswith("no_such_package_xyz cannot be imported")
    assert "is older than 99.0" in problems[1]
    assert all(setup_check.FIX in p for p in problems)
    assert any(line.startswith("  MISSING  no_such_package_xyz") for line in lines)
    assert any(line.startswith("  OLD      numpy") for line in lines)
    assert "2 problem(s):" in lines


def test_outside_ipython_the_backend_is_left_alone():
    import matplotlib

    before = matplotlib.get_backend()
    problems, lines = run(needed=[], extensions=False)
    assert problems == []
    assert any("not running in IPython" in line for line in lines)
    assert matplotlib.get_backend() == before


def test_missing_extension_is_reported(monkeypatch, tmp_path):
    import jupyter_core.paths

    monkeypatch.setattr(jupyter_core.paths, "jupyter_path", lambda *parts: [str(tmp_path)])
    problems, lines = run(needed=[], backend=False)
    assert len(problems) == len(setup_check.EXTENSIONS)
    assert all("JupyterLab extension" in p for p in problems)
    (tmp_path / "jupyter-matplotlib").mkdir()
    (tmp_path / "@jupyter-widgets" / "jupyterlab-manager").mkdir(parents=True)
    assert run(needed=[], backend=False)[0] == [
        f"the JupyterLab extension anywidget is not installed: {setup_check.FIX}"
    ]
    (tmp_path / "anywidget").mkdir()
    assert run(needed=[], backend=False)[0] == []


def test_version_tuple_compares_release_versions():
    assert setup_check.version_tuple("0.10.0") > setup_check.version_tuple("0.9.4")
    assert setup_check.version_tuple("1.26.4") >= setup_check.version_tuple("1.26")
    assert setup_check.version_tuple("?") == (0,)
