"""The build pipeline on a tiny book: a failing check fails it, records survive the cache."""

import json
import os
import shutil
import subprocess
import sys

import pytest

from conftest import NOTEBOOK_HEADER, ROOT

pytestmark = pytest.mark.book

HEADER = (
    NOTEBOOK_HEADER
    + """# A chapter

{prose}

```{{code-cell}} ipython3
import sympy as sp
from hodolib.edition import verify as V
x = sp.symbols("x", positive=True)
V.transcribe("culp:eq:2", sp.Eq(x, x), definition=True)
V.check(
    "culp:eq:2", [1.0], [{reference}], rtol=1e-12, against="a stand-in", kind="construction"
)
```
"""
)


def make_book(path, reference=1.0, prose="Some prose."):
    (path / "ch.md").write_text(HEADER.format(reference=reference, prose=prose))
    (path / "index.md").write_text("# Tiny book\n")
    (path / "_toc.yml").write_text("format: jb-book\nroot: index\nchapters:\n  - file: ch\n")
    for name in ("_config.yml", "references.bib"):
        shutil.copy(ROOT / "book" / name, path / name)
    shutil.copytree(ROOT / "book" / "_static", path / "_static", dirs_exist_ok=True)


def build(path):
    run = subprocess.run(
        [sys.executable, "-m", "hodolib.edition.render", str(path), "-W", "-n", "--keep-going"],
        capture_output=True,
        text=True,
        env={**os.environ, "HODOLIB_FIGURE_DIR": str(path / "figs")},
        timeout=600,
    )
    return run.returncode, run.stdout + run.stderr


def statuses(path):
    led = json.loads((path / "_build" / "ledger.json").read_text())
    return {i["id"]: i["status"] for i in led["items"] if i["status"] != "missing"}


def test_a_failing_check_fails_the_build(tmp_path):
    make_book(tmp_path, reference=1.5)
    code, out = build(tmp_path)
    assert code != 0
    assert "VerificationError" in out and "culp:eq:2" in out


def test_records_survive_cached_rebuilds(tmp_path):
    make_book(tmp_path)
    code, out = build(tmp_path)
    assert code == 0, out
    assert statuses(tmp_path) == {"culp:eq:2": "verified"}
    # nothing changed: the chapter is not even read again
    code, out = build(tmp_path)
    assert code == 0 and "Executing notebook" not in out, out
    assert statuses(tmp_path) == {"culp:eq:2": "verified"}
    # prose changed: the chapter is read again, its outputs come from the execution cache
    make_book(tmp_path, prose="Other prose.")
    code, out = build(tmp_path)
    assert code == 0 and "Executing notebook" not in out, out
    assert statuses(tmp_path) == {"culp:eq:2": "verified"}
