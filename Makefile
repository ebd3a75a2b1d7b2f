# One command to set up and run the default campaign (make run), one to set up and run the
# tests (make test). Both create the virtualenv .venv on first use.

PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
# Rules call the `lunarwheel` command: put the virtualenv first on PATH for every command.
export PATH := $(abspath $(BIN)):$(PATH)

.PHONY: setup solver run verify test dryrun clean-results

setup: $(VENV)/.installed

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test]'
	touch $@

solver:
	$(MAKE) -C solver

# The embedded default campaign (config/config.yaml), on every core.
run: setup solver
	$(BIN)/snakemake --cores all

# The default campaign, then its verification stage (thesis section 6.3: each trade-off's
# best feasible cell as a lattice wheel, strut by strut, both drives) and the page rebuilt
# with the verified objectives; tens of minutes on 2 cores (README, Verification).
verify: setup solver
	$(BIN)/snakemake --cores all verify

# The test suite: Python stages, solver verification, workflow checks, and formatting and
# lint (tests/frame/test_style.py). PYTEST_ARGS picks a part, e.g. PYTEST_ARGS=tests/frame.
PYTEST_ARGS ?=
test: setup solver
	$(BIN)/python -m pytest -q -n 2 --dist loadfile $(PYTEST_ARGS)

dryrun: setup
	$(BIN)/snakemake -n --quiet
