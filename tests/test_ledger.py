"""The catalogue and the ledger's status rules."""

import csv
from pathlib import Path

import pytest

from hodolib.edition.ledger import REPORTS, STATUS_RANK, build_ledger, catalogue

SHARED = Path(__file__).resolve().parents[2] / "shared" / "catalog"
KINDS = {"sec", "eq", "fig", "table", "example"}


def status(records, item_id):
    led = build_ledger({"ch": records})
    return next(i for i in led["items"] if i["id"] == item_id)


def rec(item_id, layer, **kw):
    return {"id": item_id, "layer": layer, **kw}


def test_catalogue_is_well_formed():
    cat = catalogue()
    for item_id, row in cat.items():
        report, kind, _ = item_id.split(":", 2)
        assert report in REPORTS and kind == row["kind"] in KINDS and row["number"]
        assert int(row["seed_line"]) > 0


@pytest.mark.skipif(not SHARED.exists(), reason="the neutral catalogue is not beside the project")
def test_catalogue_keeps_every_item_of_the_neutral_list():
    ours = set(catalogue())
    for report in REPORTS:
        with open(SHARED / f"{report}.csv", newline="", encoding="utf-8") as fh:
            theirs = {row["id"] for row in csv.DictReader(fh)}
        assert theirs <= ours, sorted(theirs - ours)[:5]


def test_one_ledger_entry_per_catalogue_item():
    led = build_ledger({})
    assert [i["id"] for i in led["items"]] == list(catalogue())
    assert {i["status"] for i in led["items"]} == {"missing"}


def test_equation_needs_all_three_layers():
    layers = [rec("culp:eq:4", "transcribed", definition=False), rec("culp:eq:4", "checked")]
    assert status(layers, "culp:eq:4")["status"] == "partial"
    assert status(layers + [rec("culp:eq:4", "derived")], "culp:eq:4")["status"] == "verified"


def test_definition_needs_no_derivation():
    layers = [rec("culp:eq:2", "transcribed", definition=True), rec("culp:eq:2", "checked")]
    item = status(layers, "culp:eq:2")
    assert item["status"] == "verified" and item["layers"]["derived"] is None


def test_quoted_theorem_needs_no_derivation_and_names_its_source():
    layers = [
        rec("culp:eq:2", "transcribed", definition=False, quoted="Bliss 1946"),
        rec("culp:eq:2", "checked"),
    ]
    item = status(layers, "culp:eq:2")
    assert item["status"] == "verified" and item["layers"]["derived"] is None
    assert item["quoted"] == "Bliss 1946"
    assert status(layers[1:], "culp:eq:2")["quoted"] is None


def test_erratum_needs_the_correction_checked():
    e = rec(
        "culp:eq:11",
        "erratum",
        what="w",
        printed_latex="a",
        corrected_latex="b",
        demonstration="d",
        witness={},
    )
    t = rec("culp:eq:11", "transcribed", definition=False)
    assert status([t, e], "culp:eq:11")["status"] == "partial"
    item = status([t, e, rec("culp:eq:11", "checked")], "culp:eq:11")
    assert item["status"] == "erratum" and item["erratum"]["what"] == "w"


def test_figures_sections_and_not_applicable():
    assert status([rec("culp:fig:1", "figure")], "culp:fig:1")["status"] == "verified"
    assert status([rec("culp:sec:I", "checked")], "culp:sec:I")["status"] == "verified"
    na = status([rec("culp:sec:II", "not-applicable", reason="heading")], "culp:sec:II")
    assert na["status"] == "not-applicable" and na["reason"] == "heading"
    with pytest.raises(ValueError, match="both as not applicable"):
        build_ledger(
            {
                "ch": [
                    rec("culp:sec:II", "not-applicable", reason="r"),
                    rec("culp:sec:II", "checked"),
                ]
            }
        )


def test_unknown_record_id_is_an_error():
    with pytest.raises(ValueError, match="unknown catalogue id"):
        build_ledger({"ch": [rec("culp:eq:999", "checked")]})


def test_status_ranks_cover_every_status():
    assert set(STATUS_RANK) == {"missing", "partial", "erratum", "verified", "not-applicable"}


def test_a_false_prose_claim_makes_its_section_an_erratum():
    e = rec(
        "culp:sec:II.b",
        "erratum",
        what="w",
        printed_text="p",
        corrected_text="c",
        demonstration="d",
        witness={},
    )
    assert status([e], "culp:sec:II.b")["status"] == "partial"
    item = status([e, rec("culp:sec:II.b", "checked")], "culp:sec:II.b")
    assert item["status"] == "erratum" and item["erratum"]["corrected_text"] == "c"
