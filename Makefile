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

.PHONY: help venv book figures test lint unit book-tests browser chromium second-env mutate mutate-sample bench expect lab clean

help:
	@echo "make book     build the book (executes every chapter, regenerates every figure)"
	@echo "make test     the whole validation (lint, unit, doctests, book, built-book and browser checks)"
	@echo "make figures  all report figures into figures/<report>/"
	@echo "make lab      JupyterLab with jupytext: open a chapter's .md as a notebook"
	@echo "make second-env  execute every chapter again under another numeric environment"
	@echo "make mutate   the mutation test: misprinted transcriptions must fail their own items"
	@echo "make mutate-sample  a sample of it: one item a chapter, drawn from the commit"
	@echo "make bench    build and chapter timings"
	@echo "make expect   raise tests/ledger_expected.json to the current ledger"
	@echo "make clean    remove the build and the virtual environment"

$(STAMP): requirements.txt pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.txt 2>&1 | $(QUIET_PIP)
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e . 2>&1 | $(QUIET_PIP)
	@# jsonschema's optional IRI format checker compiles 39 grammars when nbformat is first
	@# imported: 2.8 s in every kernel that glues a value. Nothing here validates IRIs.
	$(PY) -m pip uninstall --quiet --disable-pip-version-check -y rfc3987-syntax 2>&1 | $(QUIET_PIP)
	touch $@

venv: $(STAMP)

# The execution cache knows the chapters' code, not the library's: a changed library
# re-executes every chapter (and re-reads every page, so that Sphinx asks the cache).
$(BUILD)/.library-stamp: $(shell find hodolib -name "*.py" -o -name "*.csv") | $(STAMP)
	rm -rf $(BUILD)/.jupyter_cache $(BUILD)/.doctrees
	mkdir -p $(BUILD)
	touch $@

# The chapters execute in parallel into MyST-NB's cache first; Sphinx then only renders,
# reading and writing the pages on every core.
book: $(STAMP) $(BUILD)/.library-stamp
	$(PY) -m hodolib.edition.execute book
	$(PY) -m hodolib.edition.render book -W -n --keep-going
	$(PY) -m hodolib.edition.ledger $(BUILD)/ledger.json
	@echo "The book: $(abspath $(BUILD)/html/index.html)"

figures: book
	mkdir -p figures
	cp -r $(BUILD)/figures/. figures/
	@echo "Figures: $(abspath figures)"

lint: $(STAMP)
	$(VENV)/bin/ruff check hodolib tests scripts conftest.py
	$(VENV)/bin/ruff format --check hodolib tests scripts conftest.py
	$(PY) scripts/lint_chapters.py

unit: $(STAMP)
	$(PY) -m pytest -q -m "not book and not browser"

book-tests: $(STAMP)
	$(PY) -m pytest -q -m "book" tests

browser: $(STAMP) chromium
	$(PY) -m pytest -q -m "browser" tests

# The browser test drives Debian's Chromium; as root it is installed here when missing.
chromium:
	@if command -v chromium >/dev/null 2>&1; then :; \
	elif [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then \
	  echo "installing Debian's chromium for the browser test"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive \
	    apt-get install -y -qq --no-install-recommends chromium >/dev/null; \
	else \
	  echo "The browser test needs Chromium. Install it once with:"; \
	  echo "  sudo apt-get install chromium"; \
	  exit 1; \
	fi

# The second numeric environment: OpenBLAS on another core type, numpy's SIMD dispatch
# narrowed, one thread. Every chapter runs again under it into a cache of its own, and every
# item must reach the status it has in the book's ledger (every check within its bound).
ALT_ENV := OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
ifeq ($(shell uname -m),x86_64)
ALT_ENV += OPENBLAS_CORETYPE=Prescott "NPY_DISABLE_CPU_FEATURES=X86_V3 X86_V4 AVX512_ICL AVX512_SPR"
else ifeq ($(shell uname -m),aarch64)
ALT_ENV += OPENBLAS_CORETYPE=ARMV8
endif

second-env: $(STAMP)
	test -f $(BUILD)/ledger.json || { echo "build the book first (make book)"; exit 1; }
	$(PY) scripts/numeric_env_probe.py $(ALT_ENV)
	rm -rf $(BUILD)/second-env
	env $(ALT_ENV) HODOLIB_FIGURE_DIR=$(abspath $(BUILD)/second-env/figures) \
	  $(PY) -m hodolib.edition.execute book --cache $(BUILD)/second-env/.jupyter_cache \
	  --ledger $(BUILD)/second-env/ledger.json
	$(PY) -m hodolib.edition.ledger $(BUILD)/second-env/ledger.json --same-statuses $(BUILD)/ledger.json

# The mutation test of the ledger: perturbed transcriptions must fail their own items.
# `make mutate` draws five items a chapter; MUTATE_ARGS="--all" takes every one.
MUTATE_ARGS ?= --per-chapter 5
mutate: $(STAMP)
	$(PY) scripts/mutate.py $(MUTATE_ARGS)

# A sample of one item in every chapter, drawn from the commit checked out.
mutate-sample: $(STAMP)
	$(PY) scripts/mutate.py --per-chapter 1 --seed-from-commit

test: lint unit book book-tests browser

bench: $(STAMP)
	$(PY) scripts/bench.py

expect: $(STAMP)
	$(PY) -m hodolib.edition.ledger $(BUILD)/ledger.json --write-expectation tests/ledger_expected.json

lab: $(STAMP)
	$(VENV)/bin/jupyter lab book

clean:
	rm -rf $(BUILD) $(VENV) .pytest_cache .ruff_cache .hypothesis
