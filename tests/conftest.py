"""Shared paths and fixtures for the test suite."""

import os
from pathlib import Path

import pytest
from hypothesis import settings

# CI runs the property tests on a fixed sequence of examples, so that a red run can be
# reproduced; locally they explore new examples every time.
settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")

ROOT = Path(__file__).resolve().parents[1]

#: The front matter of a MyST-Markdown notebook, for the tiny chapters the tests write.
NOTEBOOK_HEADER = """---
jupytext:
  text_representation:
    extension: .md
    format_name: myst
kernelspec:
  display_name: Python 3
  language: python
  name: python3
---
"""
BUILD = ROOT / "book" / "_build"
HTML = BUILD / "html"
LEDGER = BUILD / "ledger.json"


@pytest.fixture(scope="session")
def built_book():
    """The book built by `make book`; the built-book tests need it."""
    if not (HTML / "index.html").exists() or not LEDGER.exists():
        pytest.fail("the book is not built: run `make book` first (make test does)")
    return HTML
