"""Checks on the built book: pages, figures, the ledger against the catalogue."""

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from conftest import BUILD, LEDGER, ROOT
from hodolib.edition.ledger import STATUS_RANK, catalogue

pytestmark = pytest.mark.book

EXPECTED = Path(__file__).with_name("ledger_expected.json")
# Pixel tolerance for regenerated figures: the same code and pinned libraries give the same
# file on one machine; across machines, font hinting may move a few anti-aliased pixels.
MAX_MEAN_ABS = 2e-3
MAX_FRACTION_CHANGED = 5e-3


def toc_files():
    toc = yaml.safe_load((ROOT / "book" / "_toc.yml").read_text())
    files = [toc["root"]]

    def walk(entries):
        for entry in entries:
            if "file" in entry:
                files.append(entry["file"])
            walk(entry.get("sections", []))

    for part in toc.get("parts", []):
        walk(part["chapters"])
    return files


def ledger():
    return json.loads(LEDGER.read_text())


def test_every_page_is_built(built_book):
    missing = [f for f in toc_files() if not (built_book / f"{f}.html").exists()]
    assert not missing


def test_ledger_has_one_entry_per_catalogue_item(built_book):
    items = ledger()["items"]
    assert [i["id"] for i in items] == list(catalogue())
    for item in items:
        assert set(item["layers"]) >= {"transcribed", "derived", "checked"}
        assert item["status"] in STATUS_RANK
        if item["status"] != "missing":
            assert item["chapter"] in toc_files(), item["id"]
        if item["status"] == "not-applicable":
            assert item["reason"], item["id"]
        if item["status"] == "erratum":
            correction = item["erratum"].get("corrected_latex") or item["erratum"].get(
                "corrected_text"
            )
            assert item["erratum"]["what"] and correction, item["id"]


def test_no_verified_item_drops(built_book):
    """A status may only rise; lowering tests/ledger_expected.json is a reviewed change."""
    expected = json.loads(EXPECTED.read_text())
    now = {i["id"]: i["status"] for i in ledger()["items"]}
    dropped = {
        k: (v, now.get(k, "missing"))
        for k, v in expected.items()
        if STATUS_RANK[now.get(k, "missing")] < STATUS_RANK[v]
        or (v == "erratum") != (now.get(k) == "erratum")
    }
    assert not dropped, f"items that lost their status (expected, now): {dropped}"


def regenerated_figures():
    return [i for i in ledger()["items"] if i["kind"] == "fig" and i["layers"].get("regenerated")]


def test_every_regenerated_figure_is_committed_and_unchanged(built_book):
    import matplotlib.image as mpimg

    figures = regenerated_figures()
    assert figures, "no figure has been regenerated"
    for item in figures:
        report, _, number = item["id"].split(":")
        built = BUILD / "figures" / report / f"fig-{number}.png"
        committed = ROOT / "figures" / report / f"fig-{number}.png"
        assert built.exists(), f"{item['id']}: {built} was not written by the build"
        assert committed.exists(), f"{item['id']}: run `make figures` and commit {committed}"
        a, b = mpimg.imread(built), mpimg.imread(committed)
        assert a.shape == b.shape, f"{item['id']}: size changed {b.shape} -> {a.shape}"
        diff = np.abs(a.astype(float) - b.astype(float))
        changed = (diff.max(axis=-1) > 1 / 255).mean()
        assert diff.mean() <= MAX_MEAN_ABS and changed <= MAX_FRACTION_CHANGED, (
            f"{item['id']}: figure differs from the committed one (mean |diff| {diff.mean():.2e},"
            f" {changed:.2%} of pixels changed): review it and run `make figures`"
        )


def test_no_stray_committed_figures(built_book):
    regenerated = {
        f"{i['id'].split(':')[0]}/fig-{i['id'].split(':')[2]}.png" for i in regenerated_figures()
    }
    committed = {
        p.relative_to(ROOT / "figures").as_posix() for p in (ROOT / "figures").rglob("*.png")
    }
    assert committed <= regenerated, sorted(committed - regenerated)


def test_errata_page_lists_every_erratum(built_book):
    page = (built_book / "errata.html").read_text()
    for item in ledger()["items"]:
        if item["status"] == "erratum":
            assert item["id"] in page


def test_math_is_served_with_the_book(built_book):
    assert (built_book / "_static" / "mathjax" / "tex-chtml.js").exists()
    page = (built_book / "intro.html").read_text()
    assert "_static/mathjax/tex-chtml.js" in page
    assert "cdn.jsdelivr" not in page
