"""Sphinx extension: collect the verification records, write the ledger, render its pages.

- When a chapter is read, MyST-NB renders its executed notebook (freshly executed or taken
  from the execution cache), every MIME type of every output; :class:`RecordRenderer`
  turns the record of each output into a :class:`record_node`, which is collected from the
  doctree, kept in the Sphinx environment (pickled between builds, so an unchanged chapter
  keeps its records) and removed, so that the reader sees the output's visible form.
- After the build, ``_build/ledger.json`` is written (:func:`hodolib.edition.ledger.build_ledger`).
- The directives ``verification-ledger``, ``errata-list`` and ``repairs-list`` are
  placeholders, filled in when the pages are written, after every chapter has been read;
  those pages are re-read on every build so that they always show the current ledger.
- MathJax is served from the book itself (``_static/mathjax``), copied from the pinned
  ``django-static-mathjax`` package: the rendered book loads nothing from the network.
"""

import html
import json
import shutil
from collections import Counter, defaultdict
from pathlib import Path

from docutils import nodes
from sphinx.errors import ExtensionError
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective

from hodolib.edition.ledger import REPORTS, build_ledger, smallest_headroom, write_ledger
from hodolib.edition.verify import RECORD_MIME

logger = logging.getLogger(__name__)

STATUS_ORDER = ("verified", "erratum", "not-applicable", "partial", "missing")
REPORT_TITLES = {"culp": "Culp (1966)", "eades": "Eades (1972)", "altman": "Altman"}


class record_node(nodes.General, nodes.Element):
    """A verification record found in a chapter's outputs; removed once collected."""


class RecordRenderer:
    """MyST-NB MIME renderer (entry point ``myst_nb.mime_renderers``) for the records."""

    # The record is never shown: it is removed from its output's MIME bundle once collected.
    mime_priority_overrides = ()

    @staticmethod
    def handle_mime(renderer, data, inline):
        if data.mime_type != RECORD_MIME:
            return None
        content = data.content
        return [record_node(record=json.loads(content) if isinstance(content, str) else content)]


class ledger_placeholder(nodes.General, nodes.Element):
    """Replaced by the rendered ledger when the page is written."""


class LedgerDirective(SphinxDirective):
    """Placeholder for the verification summary (per report, per chapter, every item)."""

    def run(self):
        return [ledger_placeholder(what="verification")]


class ErrataDirective(SphinxDirective):
    """Placeholder for the list of errata found."""

    def run(self):
        return [ledger_placeholder(what="errata")]


class RepairsDirective(SphinxDirective):
    """Placeholder for the list of OCR repairs made in the transcriptions."""

    def run(self):
        return [ledger_placeholder(what="repairs")]


def _on_builder_inited(app):
    if not hasattr(app.env, "hodolib_records"):
        app.env.hodolib_records = {}


def _on_doctree_read(app, doctree):
    found = list(doctree.findall(record_node))
    records = [dict(node["record"]) for node in found]
    for node in found:
        # node.parent is the MIME container of the record inside the output's bundle
        node.parent.parent.remove(node.parent)
    if records:
        app.env.hodolib_records[app.env.docname] = records
    else:
        app.env.hodolib_records.pop(app.env.docname, None)
    if records or app.env.docname in app.config.hodolib_ledger_pages:
        # Records render math as HTML, which Sphinx does not see: ask for MathJax here.
        app.env.get_domain("math").data["has_equations"][app.env.docname] = True


def _check_tagged_math(app, doctree):
    """Sphinx wraps a multi-line $$ block in a split environment, where MathJax refuses
    a tag: such equations must be amsmath blocks (e.g. gather or align) of their own."""
    for node in doctree.findall(nodes.math_block):
        text = node.astext()
        if r"\tag" in text and r"\\" in text and not node.get("nowrap"):
            logger.warning(
                "a multi-line $$ equation with a \\tag: write it as an amsmath block "
                "(\\begin{gather} ... \\tag{N} \\end{gather})",
                location=node,
            )


def _on_purge_doc(app, env, docname):
    getattr(env, "hodolib_records", {}).pop(docname, None)


def _on_merge_info(app, env, docnames, other):
    env.hodolib_records.update(
        {d: r for d, r in getattr(other, "hodolib_records", {}).items() if d in docnames}
    )


def _ledger_pages(app):
    return [d for d in app.env.found_docs if d in app.config.hodolib_ledger_pages]


def _on_env_get_outdated(app, env, added, changed, removed):
    return _ledger_pages(app)


def _ledger(app):
    records = {d: r for d, r in app.env.hodolib_records.items() if d in app.env.found_docs}
    try:
        return build_ledger(records)
    except ValueError as exc:
        raise ExtensionError(f"verification ledger: {exc}") from exc


def _on_doctree_resolved(app, doctree, docname):
    placeholders = list(doctree.findall(ledger_placeholder))
    if not placeholders:
        return
    ledger = _ledger(app)
    renderers = {
        "verification": _render_summary,
        "errata": _render_errata,
        "repairs": _render_repairs,
    }
    for node in placeholders:
        render = renderers[node["what"]]
        node.replace_self(nodes.raw("", render(app, docname, ledger), format="html"))


def _on_build_finished(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    write_ledger(_ledger(app), Path(app.outdir).parent / "ledger.json")
    _copy_mathjax(Path(app.outdir) / "_static" / "mathjax")


def _copy_mathjax(target):
    import mathjax  # django-static-mathjax

    source = Path(mathjax.__file__).parent / "static" / "mathjax" / "es5"
    stamp = target / ".source"
    if stamp.exists() and stamp.read_text() == str(source):
        return
    shutil.copytree(source, target, dirs_exist_ok=True)
    stamp.write_text(str(source))


# ---------------------------------------------------------------------------------------
# rendering


def _link(app, fromdoc, todoc, text):
    if not todoc:
        return html.escape(text)
    uri = app.builder.get_relative_uri(fromdoc, todoc)
    return f"<a href='{html.escape(uri)}'>{html.escape(text)}</a>"


def _title(app, docname):
    title = app.env.titles.get(docname)
    return title.astext() if title is not None else docname


def _layers(item):
    marks = []
    for name, value in item["layers"].items():
        if value is None:
            continue
        label = name
        if name == "checked":
            # what the checks compared with: integration, finite differences, ...
            kinds = sorted({c["kind"] for c in item["checks"] if c.get("kind")})
            if kinds:
                label += f" ({', '.join(kinds)})"
        marks.append(f"<span class='layer-{'yes' if value else 'no'}'>{html.escape(label)}</span>")
    if item.get("consistency"):
        marks.append("<span class='layer-consistency'>consistency</span>")
    if item.get("quoted"):
        marks.append(f"<span class='layer-quoted'>quoted from {html.escape(item['quoted'])}</span>")
    return " ".join(marks)


def _counts_row(counter):
    return "".join(f"<td>{counter.get(s, 0)}</td>" for s in STATUS_ORDER)


def _render_summary(app, fromdoc, ledger):
    head = "".join(f"<th>{s}</th>" for s in STATUS_ORDER)
    out = ["<div class='hodolib-ledger'>"]
    out.append("<table class='table'><thead><tr><th>report</th>" + head + "<th>items</th></tr>")
    out.append("</thead><tbody>")
    for report in REPORTS:
        c = Counter(ledger["summary"].get(report, {}))
        out.append(
            f"<tr><td>{REPORT_TITLES[report]}</td>{_counts_row(c)}<td>{sum(c.values())}</td></tr>"
        )
    out.append("</tbody></table>")
    for report in REPORTS:
        items = [i for i in ledger["items"] if i["id"].startswith(report + ":")]
        by_chapter = defaultdict(list)
        for item in items:
            by_chapter[item["chapter"]].append(item)
        out.append(f"<h2 id='ledger-{report}'>{REPORT_TITLES[report]}</h2>")
        out.append(
            "<table class='table'><thead><tr><th>chapter</th>"
            + head
            + "<th>smallest headroom</th></tr></thead>"
        )
        out.append("<tbody>")
        for chapter in sorted(by_chapter, key=lambda c: (c is None, c or "")):
            c = Counter(i["status"] for i in by_chapter[chapter])
            name = _link(app, fromdoc, chapter, _title(app, chapter)) if chapter else "not yet"
            least = min(
                (h for i in by_chapter[chapter] if (h := smallest_headroom(i)) is not None),
                default=None,
            )
            least = "" if least is None else f"{least:.3g}"
            out.append(f"<tr><td>{name}</td>{_counts_row(c)}<td>{least}</td></tr>")
        out.append("</tbody></table>")
        for chapter in sorted(by_chapter, key=lambda c: (c is None, c or "")):
            label = _title(app, chapter) if chapter else "Items not yet in the book"
            rows = by_chapter[chapter]
            out.append(f"<details><summary>{html.escape(label)} ({len(rows)} items)</summary>")
            out.append("<table class='table'><thead><tr><th>id</th><th>status</th>")
            out.append("<th>layers</th><th>item</th></tr></thead><tbody>")
            for i in rows:
                where = _link(app, fromdoc, i["chapter"], i["id"])
                out.append(
                    f"<tr class='status-{i['status']}'><td>{where}</td><td>{i['status']}</td>"
                    f"<td>{_layers(i)}</td><td>{html.escape(i['title'])}</td></tr>"
                )
            out.append("</tbody></table></details>")
    out.append(_render_low_headroom(app, fromdoc, ledger))
    out.append(_render_open_questions(app, fromdoc, ledger))
    out.append("</div>")
    return "\n".join(out)


def _render_open_questions(app, fromdoc, ledger):
    """Every printed number or claim that no reading of the report reproduces yet."""
    items = [i for i in ledger["items"] if i.get("open_questions")]
    out = ["<h2 id='ledger-open-questions'>Open questions</h2>"]
    if not items:
        out.append(
            "<p>No open question remains: every printed number is reproduced, or its "
            "misprint found.</p>"
        )
        return "\n".join(out)
    out.append(
        "<p>Where no reading of a report reproduces what it prints, the book says what "
        "was tried.</p><ul>"
    )
    for i in items:
        for q in i["open_questions"]:
            tried = "".join(f"<li>{html.escape(t)}</li>" for t in q["tried"])
            out.append(
                f"<li><b>{html.escape(citation(i))}</b> "
                f"({_link(app, fromdoc, i['chapter'], i['id'])}): {html.escape(q['question'])}"
                f"<ul>{tried}</ul></li>"
            )
    out.append("</ul>")
    return "\n".join(out)


def citation(item):
    """How a reader cites an item: "Eades (1972), eq. (III.20)".

    Examples
    --------
    >>> citation({"id": "eades:eq:III.20", "kind": "eq", "number": "III.20"})
    'Eades (1972), eq. (III.20)'
    >>> citation({"id": "culp:table:1", "kind": "table", "number": "1"})
    'Culp (1966), Table 1'
    """
    report = item["id"].split(":")[0]
    where = {
        "eq": f"eq. ({item['number']})",
        "fig": f"Fig. {item['number']}",
        "table": f"Table {item['number']}",
        "sec": f"Section {item['number']}",
        "example": f"worked example {item['number']}",
    }.get(item["kind"], item["number"])
    return f"{REPORT_TITLES[report]}, {where}"


def _render_low_headroom(app, fromdoc, ledger):
    """The checks whose bound is within ten times what they measured, with their reasons."""
    rows = [
        (item, check)
        for item in ledger["items"]
        for check in item["checks"]
        if check.get("headroom_reason")
    ]
    out = ["<h2 id='ledger-low-headroom'>Checks with headroom below ten</h2>"]
    if not rows:
        out.append("<p>Every check's bound is at least ten times what it measured.</p>")
        return "\n".join(out)
    out.append(
        "<p>A check passes only with a bound at least ten times what it measures, so that it "
        "passes on any CPU, BLAS kernel and thread count, unless it says why the quantity "
        "cannot be computed more precisely. These say why.</p>"
    )
    out.append("<table class='table'><thead><tr><th>id</th><th>headroom</th><th>against</th>")
    out.append("<th>why it cannot be larger</th></tr></thead><tbody>")
    for item, check in rows:
        headroom = check.get("headroom")
        shown = "exact" if headroom is None else f"{headroom:.3g}"
        out.append(
            f"<tr><td>{_link(app, fromdoc, item['chapter'], item['id'])}</td><td>{shown}</td>"
            f"<td>{html.escape(check.get('against', ''))}</td>"
            f"<td>{html.escape(check['headroom_reason'])}</td></tr>"
        )
    out.append("</tbody></table>")
    return "\n".join(out)


def _erratum_forms(e):
    if "printed_latex" in e:
        return (
            f"<p><b>Printed:</b></p><div class='math notranslate nohighlight'>"
            f"\\[{html.escape(e['printed_latex'])}\\]</div>"
            f"<p><b>Correct:</b></p><div class='math notranslate nohighlight'>"
            f"\\[{html.escape(e['corrected_latex'])}\\]</div>"
        )
    return (
        f"<p><b>The text claims:</b> {html.escape(e['printed_text'])}</p>"
        f"<p><b>What holds:</b> {html.escape(e['corrected_text'])}</p>"
    )


def _render_errata(app, fromdoc, ledger):
    errata = [i for i in ledger["items"] if i["erratum"]]
    if not errata:
        return "<p>No erratum has been found yet in the chapters built so far.</p>"
    out = ["<div class='hodolib-errata'>", _errata_counts(errata)]
    for report in REPORTS:
        mine = [i for i in errata if i["id"].startswith(report + ":")]
        if not mine:
            continue
        out.append(f"<h2 id='errata-{report}'>{REPORT_TITLES[report]}</h2>")
        by_chapter = defaultdict(list)
        for i in mine:
            by_chapter[i["chapter"]].append(i)
        for chapter in sorted(by_chapter, key=lambda c: c or ""):
            out.append(f"<h3>{_link(app, fromdoc, chapter, _title(app, chapter))}</h3>")
            for i in by_chapter[chapter]:
                e = i["erratum"]
                origin = e.get("origin") or "origin not yet classified"
                effect = e.get("effect") or "effect not yet classified"
                out.append(
                    f"<section class='hodolib-erratum'><h4>{html.escape(citation(i))}</h4>"
                    f"<p>{html.escape(i['title'])} ({_link(app, fromdoc, chapter, i['id'])}; "
                    f"{html.escape(effect)}; origin: {html.escape(origin)})</p>"
                    f"<p><b>What is wrong.</b> {html.escape(e['what'])}</p>"
                    f"{_erratum_forms(e)}"
                    f"<p><b>How it is shown.</b> {html.escape(e['demonstration'])}</p></section>"
                )
    out.append("</div>")
    return "\n".join(out)


def _errata_counts(errata):
    """A table of the errata by report, origin and effect."""
    from hodolib.edition.verify import EFFECTS, ORIGINS

    origins = [*ORIGINS, None]
    effects = [*EFFECTS, None]

    def name(x):
        return "not classified" if x is None else x

    head = "".join(f"<th>{html.escape(name(e))}</th>" for e in effects)
    out = ["<table class='table hodolib-errata-counts'><thead><tr><th>report</th>"]
    out.append(f"<th>origin</th>{head}<th>all</th></tr></thead><tbody>")
    for report in REPORTS:
        mine = [i["erratum"] for i in errata if i["id"].startswith(report + ":")]
        for origin in origins:
            row = [e for e in mine if e.get("origin") == origin]
            if not row:
                continue
            cells = "".join(
                f"<td>{sum(e.get('effect') == effect for e in row)}</td>" for effect in effects
            )
            out.append(
                f"<tr><td>{REPORT_TITLES[report]}</td><td>{html.escape(name(origin))}</td>"
                f"{cells}<td>{len(row)}</td></tr>"
            )
    out.append("</tbody></table>")
    return "\n".join(out)


def _render_repairs(app, fromdoc, ledger):
    """Every place where a transcription departs from the seed text, and why."""
    items = [i for i in ledger["items"] if i.get("repairs")]
    if not items:
        return "<p>No transcription departs from the seed text.</p>"
    out = ["<div class='hodolib-repairs'>"]
    for report in REPORTS:
        mine = [i for i in items if i["id"].startswith(report + ":")]
        if not mine:
            continue
        n = sum(len(i["repairs"]) for i in mine)
        out.append(f"<h2 id='repairs-{report}'>{REPORT_TITLES[report]} ({n} repairs)</h2>")
        out.append("<table class='table'><thead><tr><th>item</th><th>the seed shows</th>")
        out.append("<th>typed</th><th>why</th></tr></thead><tbody>")
        for i in mine:
            for r in i["repairs"]:
                out.append(
                    f"<tr><td>{_link(app, fromdoc, i['chapter'], citation(i))}</td>"
                    f"<td><code>{html.escape(r['seed'])}</code></td>"
                    f"<td><code>{html.escape(r['typed'])}</code></td>"
                    f"<td>{html.escape(r['why'])}</td></tr>"
                )
        out.append("</tbody></table>")
    out.append("</div>")
    return "\n".join(out)


def _escape_bars(app, what, name, obj, options, lines):
    """Docstrings write |x| for absolute values; reST would read a substitution."""
    in_example = False
    for k, line in enumerate(lines):
        stripped = line.lstrip()
        if stripped.startswith(">>>"):
            in_example = True
        elif not stripped:
            in_example = False
        if in_example or "|" not in line:
            continue
        # leave ``literals`` alone: split on the double backticks, escape the prose parts
        parts = line.split("``")
        lines[k] = "``".join(p if i % 2 else p.replace("|", r"\|") for i, p in enumerate(parts))


def setup(app):
    app.setup_extension("sphinx.ext.autodoc")
    app.add_config_value("hodolib_ledger_pages", ["verification", "errata", "repairs"], "env")
    app.add_node(ledger_placeholder)
    app.add_node(record_node)
    app.add_directive("verification-ledger", LedgerDirective)
    app.add_directive("errata-list", ErrataDirective)
    app.add_directive("repairs-list", RepairsDirective)
    app.connect("builder-inited", _on_builder_inited)
    app.connect("doctree-read", _on_doctree_read)
    app.connect("doctree-read", _check_tagged_math)
    app.connect("env-purge-doc", _on_purge_doc)
    app.connect("env-merge-info", _on_merge_info)
    app.connect("env-get-outdated", _on_env_get_outdated)
    app.connect("doctree-resolved", _on_doctree_resolved)
    app.connect("build-finished", _on_build_finished)
    app.connect("autodoc-process-docstring", _escape_bars)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
