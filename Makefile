# Two commands for students and instructors (see README "Quick start"):
#   make lab    set up .venv from environment.txt, create/refresh your copy of the course in
#               workspace/ and open JupyterLab on it (make lab-instructor: notebooks/, solutions in)
#   make test   set up .venv (plus the test oracles) and run every test
# Everything is installed into ./.venv; nothing is installed globally.

PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
export MPLBACKEND ?= Agg
export PIP_DISABLE_PIP_VERSION_CHECK = 1
# JupyterLab refuses to run as root unless told to (containers, CI machines).
LAB_ARGS ?= $(if $(filter 0,$(shell id -u)),--allow-root,)

.PHONY: help setup setup-test lab lab-instructor test test-lib test-notebooks test-browser test-browser-soak lint format bench clean site

help:
	@echo "make lab    - set up $(VENV) and open JupyterLab on your copy of the course (workspace/)"
	@echo "make lab-instructor - open JupyterLab on notebooks/, the instructor view with solutions"
	@echo "make test   - set up $(VENV) and run all tests (library, notebooks, browser)"
	@echo "make bench  - print the speed benchmarks (ratios against scipy, explorers, grader)"
	@echo "make site   - build the course website into site/ (static files, works offline)"
	@echo "make lint   - ruff check + ruff format --check"

$(BIN)/python:
	@$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else "Python 3.11 or newer is needed, found " + sys.version.split()[0])'
	@echo ">>> creating the virtual environment $(VENV) with $$($(PYTHON) --version)"
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(VENV)/.setup-done: $(BIN)/python environment.txt pyproject.toml jupyter/overrides.d/course_lib.json \
		jupyter/jupyter_server_config.d/course_lib.json jupyter/labconfig/page_config.d/course_lib.json
	@echo ">>> installing the course requirements from environment.txt (first time: 1-3 minutes)"
	$(BIN)/python -m pip install --quiet -r environment.txt
	@# The course's JupyterLab setting and server extension (docs/deploying.md); `pip install -e .`
	@# installs no data file.
	@mkdir -p $(VENV)/share/jupyter/lab/settings/overrides.d
	@cp jupyter/overrides.d/course_lib.json $(VENV)/share/jupyter/lab/settings/overrides.d/
	@# The course's server extension (course_lib/server_extension.py: no Nagle delay on kernel
	@# websockets), enabled for the server of this environment.
	@mkdir -p $(VENV)/etc/jupyter/jupyter_server_config.d
	@cp jupyter/jupyter_server_config.d/course_lib.json $(VENV)/etc/jupyter/jupyter_server_config.d/
	@# JupyterLab without its busy tab icon (docs/deploying.md: each slider move re-requested it).
	@mkdir -p $(VENV)/etc/jupyter/labconfig/page_config.d
	@cp jupyter/labconfig/page_config.d/course_lib.json $(VENV)/etc/jupyter/labconfig/page_config.d/
	@touch $@

$(VENV)/.setup-test-done: $(VENV)/.setup-done
	@echo ">>> installing the test oracles (scipy, hypothesis, playwright, ruff, repo2docker, sphinx)"
	$(BIN)/python -m pip install --quiet -e ".[test,docs]"
	@touch $@

$(VENV)/.setup-docs-done: $(VENV)/.setup-done
	@echo ">>> installing the website builder (sphinx, myst-nb, sphinx-book-theme, mathjax)"
	$(BIN)/python -m pip install --quiet -e ".[docs]"
	@touch $@

setup: $(VENV)/.setup-done
setup-test: $(VENV)/.setup-test-done

lab: setup
	@$(BIN)/python -m course_lib.workspace --source notebooks --dest workspace
	@echo "    Work and save there; make lab never overwrites a notebook you changed."
	@echo "    The instructor view, notebooks/ with the solutions in place: make lab-instructor"
	@echo ">>> opening JupyterLab on workspace/00_start_here.ipynb (stop it with Ctrl-C)"
	env -u MPLBACKEND $(BIN)/jupyter lab $(LAB_ARGS) --ServerApp.root_dir=. workspace/00_start_here.ipynb

lab-instructor: setup
	@echo ">>> instructor view: notebooks/, solutions in place (students: make lab)"
	@$(BIN)/jupyter trust notebooks/*.ipynb > /dev/null
	env -u MPLBACKEND $(BIN)/jupyter lab $(LAB_ARGS) --ServerApp.root_dir=. notebooks/00_start_here.ipynb

test: setup-test
	@echo ">>> lint (ruff)"
	$(BIN)/ruff check course_lib tests benchmarks
	@echo ">>> library tests, notebook validation (nbval) and the browser test"
	$(BIN)/python -m pytest tests notebooks --nbval-lax --nbval-current-env --nbval-sanitize-with notebooks/nbval-sanitize.cfg -p no:cacheprovider

test-lib: setup-test
	$(BIN)/python -m pytest tests --ignore=tests/browser

test-notebooks: setup-test
	$(BIN)/python -m pytest notebooks --nbval-lax --nbval-current-env --nbval-sanitize-with notebooks/nbval-sanitize.cfg

test-browser: setup-test
	$(BIN)/python -m pytest tests/browser -s

# The issue's full count: Restart & Run All 20 times on 01 and 10 at both screen sizes, every
# explorer compared with the kernel's render (20-40 minutes on 2 cores; make test runs 2 each).
test-browser-soak: setup-test
	COURSE_BROWSER_REPEATS=20 $(BIN)/python -m pytest tests/browser/test_explorer_screens.py -s -k run_all_never

lint: setup-test
	$(BIN)/ruff check course_lib tests benchmarks
	$(BIN)/ruff format --check course_lib tests benchmarks

format: setup-test
	$(BIN)/ruff format course_lib tests benchmarks
	$(BIN)/ruff check --fix course_lib tests benchmarks

bench: setup-test
	$(BIN)/python benchmarks/bench_core.py
	$(BIN)/python benchmarks/bench_explorers.py
	$(BIN)/python benchmarks/bench_grade.py

site: $(VENV)/.setup-docs-done
	$(BIN)/python docs/site/build.py --out site

clean:  # never workspace/: it holds the student's work
	rm -rf $(VENV) test-artifacts .pytest_cache site build/site-src build/site-doctrees build/site-html .cache/hub-server-env
