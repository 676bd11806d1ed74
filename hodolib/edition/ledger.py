"""The catalogue of report items and the verification ledger built from the records.

The catalogue (``hodolib/edition/catalog/<report>.csv``) lists every section, numbered equation,
figure panel, table and worked example of each report, with the line where it starts in
the OCR text. The ledger joins it with the records that :mod:`hodolib.edition.verify` left in the
executed chapters: one entry per catalogue item, with the layers passed and a status.

Statuses:

``verified``
    every layer that applies passed (an equation: transcribed, derived and checked; a
    definition, a computed number or a quoted theorem: transcribed and checked; a section,
    table or example: checked; a figure: regenerated).
``erratum``
    the printed form (or a claim of the prose) is wrong; the correction is proven and
    checked.
``partial``
    some layers passed, not all.
``missing``
    no record yet.
``not-applicable``
    nothing to verify, with the reason.
"""

import csv
import functools
import json
from collections import Counter, defaultdict
from pathlib import Path

CATALOG_DIR = Path(__file__).resolve().parent / "catalog"

#: Report keys in book order.
REPORTS = ("culp", "eades", "altman")

#: What an erratum entry carries: equations give LaTeX, prose claims give text.
ERRATUM_KEYS = (
    "what",
    "printed_latex",
    "corrected_latex",
    "printed_text",
    "corrected_text",
    "demonstration",
    "witness",
    "origin",
    "effect",
)

#: What the ledger keeps of each check: what it was compared with, what it measured, the
#: bound, and the headroom between them (with the reason, where it is below ten).
CHECK_KEYS = (
    "against",
    "parameters",
    "claim",
    "max_abs_error",
    "max_rel_error",
    "rtol",
    "atol",
    "n",
    "bounds",
    "orders",
    "expected_order",
    "within",
    "headroom",
    "headroom_reason",
    "kind",
)

#: Statuses in increasing order of completeness (``not-applicable`` ranks as complete).
STATUS_RANK = {"missing": 0, "partial": 1, "erratum": 2, "verified": 2, "not-applicable": 2}


@functools.cache
def catalogue():
    """All catalogue items, keyed by id, in catalogue order.

    Examples
    --------
    >>> cat = catalogue()
    >>> cat["culp:eq:4"]["kind"], cat["culp:eq:4"]["section"]
    ('eq', 'II.b')
    """
    items = {}
    for report in REPORTS:
        with open(CATALOG_DIR / f"{report}.csv", newline="", encoding="utf-8") as fh:
            for row in csv.DictReader(fh):
                if row["id"] in items:
                    raise ValueError(f"duplicate catalogue id {row['id']!r}")
                items[row["id"]] = row
    return items


def catalogue_item(item_id):
    """The catalogue row of ``item_id``; an unknown id raises ``KeyError`` naming it.

    Examples
    --------
    >>> catalogue_item("culp:fig:9")["title"]
    'The original and improved metric bodies for a circular orbit.'
    >>> catalogue_item("culp:eq:999")
    Traceback (most recent call last):
    ...
    KeyError: "unknown catalogue id 'culp:eq:999' (ids look like 'culp:eq:4'; see the catalogue)"
    """
    try:
        return catalogue()[item_id]
    except KeyError:
        raise KeyError(
            f"unknown catalogue id {item_id!r} (ids look like 'culp:eq:4'; see the catalogue)"
        ) from None


def build_ledger(records_by_chapter):
    """Join the catalogue with the records of each chapter.

    Parameters
    ----------
    records_by_chapter : dict
        Chapter (document name) to its list of records.

    Returns
    -------
    dict
        ``{"items": [...], "summary": {report: {status: count}}}``, one item per catalogue
        entry.

    Raises
    ------
    ValueError
        For a record whose id is not in the catalogue, or an item both recorded as not
        applicable and verified.

    Examples
    --------
    >>> recs = {"culp/02b": [{"id": "culp:eq:4", "layer": "transcribed", "definition": False},
    ...                      {"id": "culp:eq:4", "layer": "derived"},
    ...                      {"id": "culp:eq:4", "layer": "checked"}]}
    >>> led = build_ledger(recs)
    >>> [i["status"] for i in led["items"] if i["id"] == "culp:eq:4"]
    ['verified']
    >>> led["summary"]["culp"]["verified"]
    1
    """
    cat = catalogue()
    per_item = defaultdict(list)
    for chapter, records in sorted(records_by_chapter.items()):
        for record in records:
            if record["id"] not in cat:
                raise ValueError(f"{chapter}: record for unknown catalogue id {record['id']!r}")
            per_item[record["id"]].append((chapter, record))
    items = [_ledger_item(row, per_item.get(item_id, [])) for item_id, row in cat.items()]
    summary = defaultdict(Counter)
    for item in items:
        summary[item["id"].split(":")[0]][item["status"]] += 1
    return {"items": items, "summary": {k: dict(v) for k, v in summary.items()}}


def _ledger_item(row, recorded):
    layers_seen = Counter(r["layer"] for _, r in recorded)
    chapters = Counter(ch for ch, _ in recorded)
    # a definition, a number the report computed or a theorem it quotes: none is derived
    quoted = next(
        (r["quoted"] for _, r in recorded if r["layer"] == "transcribed" and r.get("quoted")),
        None,
    )
    definition = quoted is not None or any(
        r.get("definition") or r.get("numeric_result")
        for _, r in recorded
        if r["layer"] == "transcribed"
    )
    kind = row["kind"]
    transcribed = layers_seen["transcribed"] > 0
    derived = layers_seen["derived"] > 0
    checked = layers_seen["checked"] > 0
    errata = [r for _, r in recorded if r["layer"] == "erratum"]
    na = [r for _, r in recorded if r["layer"] == "not-applicable"]
    questions = [r for _, r in recorded if r["layer"] == "open-question"]
    recorded = [(ch, r) for ch, r in recorded if r["layer"] != "open-question"]
    reason = None
    if na:
        if len(na) != len(recorded):
            raise ValueError(f"{row['id']} is recorded both as not applicable and as verified")
        status, reason = "not-applicable", na[0]["reason"]
    elif not recorded:
        status = "missing"
    elif kind == "eq":
        if errata:
            status = "erratum" if transcribed and checked else "partial"
        elif transcribed and checked and (derived or definition):
            status = "verified"
        else:
            status = "partial"
    elif kind == "fig":
        # a caption's formula can be wrong while the figure is regenerated
        if not layers_seen["figure"]:
            status = "partial"
        else:
            status = "erratum" if errata else "verified"
    elif errata:
        status = "erratum" if checked else "partial"
    else:
        status = "verified" if checked else "partial"
    if kind == "eq":
        layers = {
            "transcribed": transcribed,
            "derived": None if definition else (derived or bool(errata)),
            "checked": checked,
        }
    else:
        layers = {"transcribed": None, "derived": None, "checked": checked}
    if kind == "fig":
        layers["regenerated"] = layers_seen["figure"] > 0
    erratum = None
    if errata:
        e = errata[0]
        erratum = {k: e[k] for k in ERRATUM_KEYS if k in e}
    return {
        "id": row["id"],
        "kind": kind,
        "number": row["number"],
        "section": row["section"],
        "title": row["title"],
        "status": status,
        "layers": layers,
        "erratum": erratum,
        "reason": reason,
        "quoted": quoted,
        "chapter": chapters.most_common(1)[0][0] if chapters else None,
        "repairs": [
            rep for _, r in recorded if r["layer"] == "transcribed" for rep in r.get("repairs", [])
        ],
        "open_questions": [{"question": q["question"], "tried": q["tried"]} for q in questions],
        "checks": [
            {k: r[k] for k in CHECK_KEYS if k in r} for _, r in recorded if r["layer"] == "checked"
        ],
        "consistency": [
            {k: r[k] for k in CHECK_KEYS if k in r}
            for _, r in recorded
            if r["layer"] == "consistency"
        ],
    }


def smallest_headroom(item):
    """The smallest headroom (bound / measured) among an item's checks, or None.

    Examples
    --------
    >>> smallest_headroom({"checks": [{"headroom": 40.0}, {"headroom": None}, {}]})
    40.0
    >>> smallest_headroom({"checks": []}) is None
    True
    """
    values = [c["headroom"] for c in item["checks"] if c.get("headroom") is not None]
    return min(values, default=None)


def write_ledger(ledger, path):
    """Write the ledger as JSON (sorted keys, so that an unchanged ledger is byte-identical).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "ledger.json"
    >>> write_ledger(build_ledger({}), p)
    >>> json.loads(p.read_text())["summary"]["culp"]["missing"] == len(
    ...     [i for i in catalogue() if i.startswith("culp:")])
    True
    """
    Path(path).write_text(json.dumps(ledger, indent=1, sort_keys=True) + "\n", encoding="utf-8")


def summary_lines(ledger):
    """Lines summarising a ledger by report and status, for the terminal.

    Examples
    --------
    >>> print(summary_lines(build_ledger({}))[0])
    culp      140 items: missing 140
    """
    lines = []
    for report in REPORTS:
        counts = ledger["summary"].get(report, {})
        total = sum(counts.values())
        parts = ", ".join(f"{status} {n}" for status, n in sorted(counts.items()))
        lines.append(f"{report:8s}{total:5d} items: {parts}")
    return lines


def expectation(ledger):
    """The statuses a ledger has reached: every item that is not missing.

    ``tests/ledger_expected.json`` holds this; the built-book test fails if an item falls
    below it.

    Examples
    --------
    >>> expectation(build_ledger({"ch": [{"id": "culp:fig:1", "layer": "figure"}]}))
    {'culp:fig:1': 'verified'}
    """
    return {i["id"]: i["status"] for i in ledger["items"] if i["status"] != "missing"}


def main(argv=None):
    """Print a ledger's summary; with ``--write-expectation``, record what it reached."""
    import argparse

    parser = argparse.ArgumentParser(
        prog="python -m hodolib.edition.ledger", description=main.__doc__
    )
    parser.add_argument("ledger", type=Path, help="book/_build/ledger.json")
    parser.add_argument("--write-expectation", type=Path, metavar="JSON")
    parser.add_argument(
        "--same-statuses",
        type=Path,
        metavar="JSON",
        help="fail unless every item has the same status in this other ledger",
    )
    args = parser.parse_args(argv)
    if not args.ledger.exists():
        parser.error(f"{args.ledger} does not exist: build the book first (make book)")
    ledger = json.loads(args.ledger.read_text(encoding="utf-8"))
    print(f"Verification ledger {args.ledger}")
    print("\n".join(summary_lines(ledger)))
    if args.write_expectation:
        text = json.dumps(expectation(ledger), indent=1, sort_keys=True) + "\n"
        args.write_expectation.write_text(text, encoding="utf-8")
        print(f"expectation written to {args.write_expectation}")
    if args.same_statuses:
        other = json.loads(args.same_statuses.read_text(encoding="utf-8"))
        differ = status_differences(ledger, other)
        for line in differ:
            print(line)
        if differ:
            raise SystemExit(f"{len(differ)} items differ from {args.same_statuses}")
        print(f"every item has the status it has in {args.same_statuses}")


def status_differences(ledger, other):
    """Lines naming each item whose status differs between two ledgers.

    Examples
    --------
    >>> a = build_ledger({"ch": [{"id": "culp:fig:1", "layer": "figure"}]})
    >>> status_differences(a, a)
    []
    >>> status_differences(a, build_ledger({}))
    ['culp:fig:1: verified here, missing there']
    """
    theirs = {i["id"]: i["status"] for i in other["items"]}
    return [
        f"{i['id']}: {i['status']} here, {theirs.get(i['id'], 'absent')} there"
        for i in ledger["items"]
        if theirs.get(i["id"]) != i["status"]
    ]


if __name__ == "__main__":
    main()
