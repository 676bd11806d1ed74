# The two commands: `make book` and `make test`. Both set up .venv on a fresh machine.
SHELL := /bin/bash
.SHELLFLAGS := -eo pipefail -c
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
BUILD := book/_build
STAMP := $(VENV)/.installed
# pip prints one line per local index folder it skips; they say nothing useful. (sed, not
# grep -v: it succeeds on empty input, so that pipefail still reports a failing pip.)
QUIET_PIP := sed "/is ignored: it is neither a file nor a directory/d"

.PHONY: help venv book figures test lint unit book-tests browser bench expect lab clean

help:
	@echo "make book     build the book (executes every chapter, regenerates every figure)"
	@echo "make test     the whole validation (lint, unit, doctests, book, built-book and browser checks)"
	@echo "make figures  all report figures into figures/<report>/"
	@echo "make lab      JupyterLab with jupytext: open a chapter's .md as a notebook"
	@echo "make bench    build and chapter timings"
	@echo "make expect   raise tests/ledger_expected.json to the current ledger"
	@echo "make clean    remove the build and the virtual environment"

$(STAMP): requirements.txt pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.txt 2>&1 | $(QUIET_PIP)
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e . 2>&1 | $(QUIET_PIP)
	touch $@

venv: $(STAMP)

# The execution cache knows the chapters' code, not the library's: a changed library
# re-executes every chapter (and re-reads every page, so that Sphinx asks the cache).
$(BUILD)/.library-stamp: $(shell find hodolib -name "*.py" -o -name "*.csv") | $(STAMP)
	rm -rf $(BUILD)/.jupyter_cache $(BUILD)/.doctrees
	mkdir -p $(BUILD)
	touch $@

book: $(STAMP) $(BUILD)/.library-stamp
	$(VENV)/bin/jupyter-book build book -W -n --keep-going
	$(PY) -m hodolib.edition.ledger $(BUILD)/ledger.json
	@echo "The book: $(abspath $(BUILD)/html/index.html)"

figures: book
	mkdir -p figures
	cp -r $(BUILD)/figures/. figures/
	@echo "Figures: $(abspath figures)"

lint: $(STAMP)
	$(VENV)/bin/ruff check hodolib tests scripts
	$(VENV)/bin/ruff format --check hodolib tests scripts
	$(PY) scripts/lint_chapters.py

unit: $(STAMP)
	$(PY) -m pytest -q -m "not book and not browser"

book-tests: $(STAMP)
	$(PY) -m pytest -q -m "book" tests

browser: $(STAMP)
	$(PY) -m pytest -q -m "browser" tests

test: lint unit book book-tests browser

bench: $(STAMP)
	$(PY) scripts/bench.py

expect: $(STAMP)
	$(PY) -m hodolib.edition.ledger $(BUILD)/ledger.json --write-expectation tests/ledger_expected.json

lab: $(STAMP)
	$(VENV)/bin/jupyter lab book

clean:
	rm -rf $(BUILD) $(VENV) .pytest_cache .ruff_cache .hypothesis
