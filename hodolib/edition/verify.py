"""The three-layer verification records that the book's chapters leave behind.

Every catalogue item of a report (an equation, a figure, a table, a worked example, the
claims of a section) is verified in up to three layers (see the book's introduction):

1. **transcribed** -- the equation as the report prints it, typed into sympy
   (:func:`transcribe`);
2. **derived** -- the same result obtained in sympy from what came before and proven
   equal (:func:`derive`), or, when they are not equal, an erratum with the corrected form
   (:func:`erratum`);
3. **checked** -- compared with an independent numerical computation (:func:`check`), or,
   for a claim in the prose, tested (:func:`claim`; a false claim with its correction:
   :func:`claim_erratum`).

Figures are recorded by :func:`figure`, items with nothing to verify by
:func:`not_applicable`.

Every function raises :class:`VerificationError` when its check fails, so a chapter that
executes without error has passed all of its checks. Every function also leaves a
*record*: a dictionary carrying the catalogue id, displayed in the cell's output under the
MIME type :data:`RECORD_MIME` beside a readable rendering. Because the records live in the
executed notebooks, they survive cached builds; :mod:`hodolib.edition.ledger` collects them into the
ledger. Outside a notebook the records are kept in :data:`RECORDS` only.
"""

import base64
import html
import os
import random
import re

import numpy as np
import sympy as sp
import sympy.core.random
from sympy.core.function import AppliedUndef

from hodolib.edition import mutation
from hodolib.edition.ledger import catalogue_item
from hodolib.edition.mutation import MUTATE_ENV

#: MIME type of the verification records in the chapters' outputs.
RECORD_MIME = "application/vnd.hodolib.record+json"

#: Records made in this process, in order (the notebook outputs are the durable copy).
RECORDS = []

#: The origins of an erratum, by the book's errata rule. "misprint or OCR" when the
#: evidence cannot decide between the typesetting and the scan, "author" when the error
#: carries into later results of the report.
ORIGINS = ("misprint or OCR", "author")

#: The kinds of reference a check compares with. All but the last are independent of the
#: closed form checked ("symbolic proof": a claim about a formula proven in sympy, such as
#: which symbols it depends on); the last is a consistency check, not a check against
#: physics.
REFERENCE_KINDS = (
    "integration",
    "finite differences",
    "independent library",
    "construction",
    "symbolic proof",
    "same formula",
)

#: The effects of an erratum. A result of the report changes, a symbol or sign slips
#: without changing any result the report goes on to use, or a claim of the prose is false.
EFFECTS = ("changed result", "notation slip", "false claim")


# sympy draws at random in some algorithms (multivariate factoring picks its evaluation
# points so): the results do not depend on the draws, but the time does, from a fraction of
# a second to minutes. A chapter imports this module first; seeding sympy's generator here
# makes each chapter's execution, and its time, the same in every process and on every
# machine.
sympy.core.random.seed(20261221)


class VerificationError(AssertionError):
    """A verification layer failed: the report, the derivation or the check disagree."""


# --------------------------------------------------------------------------------------
# layer 1: transcription


def transcribe(
    item_id, expr, *, definition=False, numeric_result=False, quoted=None, note=None, repair=None
):
    """Record an equation as the report prints it and display it with the report's number.

    Parameters
    ----------
    item_id : str
        Catalogue id, e.g. ``"culp:eq:4"``.
    expr : sympy expression, sympy.Eq, or list/tuple of them
        The printed equation (OCR repaired, nothing else changed).
    definition : bool
        The item is a definition (or the given data of a problem): layers 1 and 3 make it
        verified, with no derivation.
    numeric_result : bool
        The item is a number the report computed (a worked example's result, a value read
        off a figure): it is recomputed and compared (layer 3), not derived in sympy, and
        layers 1 and 3 make it verified. It is not a definition.
    quoted : str, optional
        The item is a theorem the report quotes from the literature without proof (a
        necessary condition of the calculus of variations, say): the source, as the report
        cites it. It is tested (layer 3) on the book's computed cases, not derived, and
        layers 1 and 3 make it verified. It is not a definition.
    note : str, optional
        How the printed form is read, where that needs saying (a convention, an ambiguous
        inverse tangent); never a correction.
    repair : dict or list of dict, optional
        Where the seed text is visibly garbled (impossible glyphs, split or merged lines,
        symbols lost in the layout), each repair as ``{"seed": what the seed text shows,
        "typed": what was typed, "why": why that is what the page prints}``. A formula that
        reads cleanly and is wrong is not repaired: it is an erratum (:func:`erratum`).

    Returns
    -------
    expr
        The argument, unchanged, so that a chapter can write ``eq4 = transcribe(...)``.

    Examples
    --------
    >>> import sympy as sp
    >>> v, mu, r, ell = sp.symbols("v mu r ell", positive=True)
    >>> eq4 = transcribe("culp:eq:4", sp.Eq(v**2, 2*mu*(1/r - 1/ell)))
    >>> RECORDS[-1]["layer"], RECORDS[-1]["id"]
    ('transcribed', 'culp:eq:4')
    >>> _ = transcribe("culp:eq:4", sp.Eq(v**2, 2*mu*(1/r - 1/ell)),
    ...                repair={"seed": "v2 = 2p(l/r - 1/l)", "typed": "v**2 = 2 mu (1/r - 1/l)",
    ...                        "why": "superscript and Greek letter lost in the scan"})
    >>> RECORDS[-1]["repairs"][0]["seed"]
    'v2 = 2p(l/r - 1/l)'
    """
    item = catalogue_item(item_id)
    repairs = _repairs(item_id, repair)
    parts = _as_list(expr)
    for part in parts:
        if not isinstance(part, (sp.Basic, sp.Eq)):
            raise VerificationError(
                f"{item_id}: transcribe needs sympy expressions or equations; got {type(part)}"
            )
    latex = _latex_block(parts, tag=_tag(item))
    record = {
        "id": item_id,
        "layer": "transcribed",
        "definition": bool(definition),
        "numeric_result": bool(numeric_result),
        "quoted": quoted,
        "latex": latex,
        "note": note,
        "repairs": repairs,
    }
    if sum((bool(definition), bool(numeric_result), quoted is not None)) > 1:
        raise VerificationError(
            f"{item_id}: an item is one of a definition, a computed result or a quoted theorem"
        )
    if quoted is not None and not (isinstance(quoted, str) and quoted.strip()):
        raise VerificationError(f"{item_id}: quoted= names the source; got {quoted!r}")
    kind = (
        " (a definition)"
        if definition
        else " (a computed result)"
        if numeric_result
        else f" (a theorem quoted from {quoted}: tested here, not derived)"
        if quoted
        else ""
    )
    caption = f"Transcribed from the report{kind}"
    if note:
        caption += f"; {note}"
    for r in repairs:
        caption += (
            f"; OCR repaired: the seed shows {r['seed']!r}, typed {r['typed']!r} ({r['why']})"
        )
    _emit(record, html_body=_math_html(latex, caption))
    mutation.branch(item_id)  # the mutation test forks here; see hodolib.edition.mutation
    target, _, side = os.environ.get(MUTATE_ENV, "").partition("@")
    if target == item_id:
        return mutant(expr, side=side or "rhs")
    return expr


def mutant(expr, side="rhs"):
    """A perturbed copy of a printed form: what a misprint would have made of it.

    One side of an equation (or the expression) is scaled by 8/7, as a misprinted
    coefficient would; a side that is zero, or whose other side is, gets a term instead, so
    that the perturbed equation is never the same equation rescaled. A matrix printed on
    its own (read for its rank, say, which a scale keeps) gets a term in every entry. In a
    list the first part is perturbed.

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> mutant(sp.Eq(y, 2 * x))
    Eq(y, 16*x/7)
    >>> mutant(sp.Eq(y, 2 * x), side="lhs")
    Eq(8*y/7, 2*x)
    >>> mutant([sp.Eq(0, x - y), x])
    [Eq(0, x - y + 1/7), x]
    >>> mutant(sp.Le(x, y), side="lhs")
    8*x/7 <= y
    >>> mutant(sp.ImmutableMatrix([[x, 0]]))
    Matrix([[x + 1/7, 1/7]])
    """
    if isinstance(expr, (list, tuple)):
        return type(expr)([mutant(expr[0], side=side), *expr[1:]])
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(lambda entry: entry + sp.Rational(1, 7))
    if isinstance(expr, sp.core.relational.Relational):
        # an equation or an inequality, kept unevaluated: x <= 8 x / 7 must stay a relation
        if side == "lhs":
            return expr.func(_perturbed(expr.lhs, expr.rhs), expr.rhs, evaluate=False)
        return expr.func(expr.lhs, _perturbed(expr.rhs, expr.lhs), evaluate=False)
    return _perturbed(sp.sympify(expr), None)


def solved_for(eq, quantity):
    """The value a printed equation gives its quantity, its left side included.

    A check that evaluates only ``eq.rhs`` never sees the left side, so a misprinted
    coefficient there would pass it. The left side must be ``quantity`` times a factor
    free of it; the value is the right side over that factor.

    Parameters
    ----------
    eq : sympy.Eq
        A transcription whose left side is a multiple of ``quantity``.
    quantity : sympy.Expr
        A symbol, or a product such as ``3*x*z``.

    Returns
    -------
    sympy.Expr

    Examples
    --------
    >>> x, y, z = sp.symbols("x y z")
    >>> solved_for(sp.Eq(y, 2 * x), y)
    2*x
    >>> solved_for(mutant(sp.Eq(y, 2 * x), side="lhs"), y)
    7*x/4
    >>> solved_for(sp.Eq(3 * y * z, x), y * z)
    x/3
    >>> solved_for(sp.Eq(y + z, x), y)
    Traceback (most recent call last):
    ...
    ValueError: the left side y + z of Eq(y + z, x) is not a multiple of y
    """
    factor = sp.cancel(eq.lhs / quantity)
    if factor == 0 or factor.free_symbols & quantity.free_symbols:
        raise ValueError(f"the left side {eq.lhs} of {eq} is not a multiple of {quantity}")
    return eq.rhs / factor


def with_term(label, variable, equations):
    """Equations preceded by the coefficient of ``variable`` in the first one's right side.

    An erratum that lies in one term of a long equation shows that term on its own, as
    an equation ``label = coefficient``, first; it is also the part where a numerical
    witness of the difference is sought first.

    Examples
    --------
    >>> t, a = sp.symbols("t a")
    >>> with_term("coefficient of t^2", t**2, [sp.Eq(sp.Symbol("y"), a * t**2 / 2 + t)])
    [Eq(coefficient of t^2, a/2), Eq(y, a*t**2/2 + t)]
    """
    first = sp.expand(equations[0].rhs)
    return [sp.Eq(sp.Symbol(label), first.coeff(variable))] + list(equations)


def _perturbed(e, other):
    if e != 0 and other != 0:
        return e * sp.Rational(8, 7)
    return e + sp.Rational(1, 7)


def _sides(expr):
    return ("rhs", "lhs") if isinstance(expr, sp.core.relational.Relational) else ("rhs",)


# --------------------------------------------------------------------------------------
# layer 2: derivation


def derive(item_id, derived, printed, *, how, subs=None, restatement=False):
    """Prove that a result derived in sympy equals the printed one, and that the proof
    could have failed.

    Equations are compared as equations: ``a = b`` and ``c = d`` are the same when
    ``a - b`` and ``c - d`` are proven equal, or one a constant multiple of the other. Once
    equality is proven, the printed form is perturbed (a coefficient scaled by 8/7, on each
    side of an equation in turn) and the comparison must then fail: one that a misprint
    would pass proves nothing. A derived form that sympy's canonical form makes the same
    tree as the printed is allowed and recorded as such (``identical_tree``), for review; a
    copy of the transcription passed as the derivation is what the mutation test of the
    ledger catches, since the copy then carries the mutant.

    Parameters
    ----------
    item_id : str
        Catalogue id.
    derived, printed : sympy expression, sympy.Eq, or equal-length lists of them
        The derived result and the transcription. An inequality is not compared here: see
        :func:`derive_inequality`.
    how : str
        One-line account of the derivation.
    subs : dict, optional
        Substitutions applied to both before the comparison (relations derived earlier).
    restatement : bool
        The printed form restates an earlier result, from which ``derived`` comes.

    Raises
    ------
    VerificationError
        If sympy cannot prove the two equal, or if a perturbed printed form passes too.

    Examples
    --------
    >>> import sympy as sp
    >>> v, mu, r, ell = sp.symbols("v mu r ell", positive=True)
    >>> derive("culp:eq:5", r / (1 - v**2*r/(2*mu)), 2*mu*r/(2*mu - v**2*r),
    ...        how="solve (4) for ell")
    >>> derive("culp:eq:5", sp.Eq(2 * ell, 4*mu*r/(2*mu - v**2*r)),
    ...        sp.Eq(ell, 2*mu*r/(2*mu - v**2*r)), how="the same equation, doubled")
    >>> derive("culp:eq:5", r, 2*r, how="wrong")
    Traceback (most recent call last):
    ...
    hodolib.edition.verify.VerificationError: culp:eq:5: could not prove derived == printed; ...
    >>> derive("culp:eq:5", sp.Eq(ell, 2*mu), sp.Eq(ell, mu + mu), how="after subs",
    ...        subs={ell: 2*mu, mu: 0})
    Traceback (most recent call last):
    ...
    hodolib.edition.verify.VerificationError: culp:eq:5: part 0: the comparison cannot fail: ...
    """
    catalogue_item(item_id)
    la, lp = _as_list(derived), _as_list(printed)
    # sympy's canonical forms (and its cache, which hands back the very object for the same
    # tree) often make a genuine derivation land on the printed one, so an identical tree is
    # allowed and recorded, for review; a copy of the transcription is caught by the
    # mutation test of the ledger, where the copy carries the mutant and passes
    identical = [
        sp.srepr(sp.sympify(d)) == sp.srepr(sp.sympify(p)) for d, p in zip(la, lp, strict=False)
    ]
    pairs = _pairs(item_id, derived, printed, subs)
    for k, (d, p, equation) in enumerate(pairs):
        # Numbers first: a proof attempt on forms that differ is slow exactly then.
        values = _refuted_numerically(d, p, equation)
        if values:
            raise VerificationError(
                f"{item_id}: could not prove derived == printed; part {k}: they differ at "
                "every sampled point"
                + (" (as equations: no constant ratio)" if equation else "")
                + f", e.g. derived {values[0][0]:.6g}, printed {values[0][1]:.6g}"
            )
        if not _proven_same(d, p, equation):
            raise VerificationError(
                f"{item_id}: could not prove derived == printed; part {k}: "
                f"derived - printed = {sp.simplify(d - p)}"
            )
    for k, printed_part in enumerate(lp):
        for side in _sides(printed_part):
            mutated = list(lp)
            mutated[k] = mutant(printed_part, side=side)
            d, m, equation = _pairs(item_id, derived, mutated, subs)[k]
            if _cannot_tell_apart(d, m, equation):
                raise VerificationError(
                    f"{item_id}: part {k}: the comparison cannot fail: the printed form with "
                    f"its {side} perturbed passes too (check subs: a substitution that makes "
                    "both forms trivial proves nothing)"
                )
    record = {
        "id": item_id,
        "layer": "derived",
        "how": how,
        "restatement": bool(restatement),
        "identical_tree": all(identical),
        "derived_latex": _latex_block([sp.sympify(d) for d in la]),
    }
    _emit(record, html_body=_badge("derived", item_id, f"proved equal to the printed form: {how}"))


def derive_inequality(item_id, printed, *, gap, how):
    """Prove an inequality: the larger side minus the smaller is a given nonnegative form.

    Parameters
    ----------
    item_id : str
        Catalogue id.
    printed : sympy relational (``<=``, ``<``, ``>=``, ``>``)
        The inequality as transcribed.
    gap : sympy expression
        A form of (larger side - smaller side) that sympy's assumptions show nonnegative
        (positive for a strict inequality): a sum of squares, a product of positive
        symbols. Its equality with the printed gap is proven.
    how : str
        One-line account.

    Examples
    --------
    >>> import sympy as sp
    >>> a, b = sp.symbols("a b", positive=True)
    >>> derive_inequality("culp:eq:3", sp.Le(2*sp.sqrt(a*b), a + b),
    ...                   gap=(sp.sqrt(a) - sp.sqrt(b))**2, how="AM-GM")
    >>> derive_inequality("culp:eq:3", sp.Le(a + b, 2*sp.sqrt(a*b)),
    ...                   gap=(sp.sqrt(a) - sp.sqrt(b))**2, how="reversed")
    Traceback (most recent call last):
    ...
    hodolib.edition.verify.VerificationError: culp:eq:3: the gap is not the printed ...
    """
    catalogue_item(item_id)
    if not isinstance(printed, sp.core.relational.Relational) or isinstance(printed, sp.Eq):
        raise VerificationError(f"{item_id}: derive_inequality needs an inequality")
    larger, smaller = (
        (printed.rhs, printed.lhs)
        if printed.rel_op in ("<=", "<")
        else (
            printed.lhs,
            printed.rhs,
        )
    )
    strict = printed.rel_op in ("<", ">")
    if not _proven_equal(larger - smaller, gap):
        raise VerificationError(
            f"{item_id}: the gap is not the printed larger side minus the smaller; difference "
            f"{sp.simplify(larger - smaller - gap)}"
        )
    sign = gap.is_positive if strict else gap.is_nonnegative
    if sign is not True:
        which = "positive" if strict else "nonnegative"
        raise VerificationError(
            f"{item_id}: sympy's assumptions do not show the gap {which}: {gap}"
        )
    record = {
        "id": item_id,
        "layer": "derived",
        "how": how,
        "derived_latex": _latex(gap),
        "inequality": True,
    }
    _emit(record, html_body=_badge("derived", item_id, f"the inequality is proven: {how}"))


def erratum(
    item_id,
    *,
    printed,
    corrected,
    derived,
    what,
    demonstration,
    origin=None,
    effect=None,
    subs=None,
):
    """Record that the printed form is wrong: prove the derivation gives the corrected form.

    The record is made only if sympy proves ``derived == corrected`` and the printed form
    differs from the derived one both symbolically and at a numerical witness point.

    Parameters
    ----------
    item_id : str
        Catalogue id.
    printed, corrected, derived : sympy expression, sympy.Eq, or lists of them
        What the report prints, the corrected form, and the independent derivation.
    what : str
        What is wrong, in words.
    demonstration : str
        How the error is shown (typically a numerical check that decides between them).
    origin : {"misprint or OCR", "author"}
        See :data:`ORIGINS`.
    effect : {"changed result", "notation slip"}
        See :data:`EFFECTS`.
    subs : dict, optional
        Substitutions applied before the comparisons.

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.symbols("x", positive=True)
    >>> erratum("culp:eq:5", printed=2*x, corrected=x + x, derived=2*x,
    ...         what="none", demonstration="none", origin="author", effect="changed result")
    Traceback (most recent call last):
    ...
    hodolib.edition.verify.VerificationError: culp:eq:5: the printed form equals the derived ...
    """
    catalogue_item(item_id)
    _classify(item_id, origin, effect, EFFECTS[:2])
    for k, (d, c, equation) in enumerate(_pairs(item_id, derived, corrected, subs)):
        if not _proven_same(d, c, equation):
            raise VerificationError(
                f"{item_id}: the corrected form is not what the derivation gives; part {k}: "
                f"derived - corrected = {sp.simplify(d - c)}"
            )
    # Numbers first: a printed part that differs from the derived one at a sampled point
    # cannot be proven equal to it, and the symbolic attempt is slow exactly then.
    differing = [
        (d, p)
        for d, p, eq in _pairs(item_id, derived, printed, subs)
        if not _cannot_tell_apart(d, p, eq)
    ]
    if not differing:
        raise VerificationError(
            f"{item_id}: the printed form equals the derived one; there is no erratum"
        )
    witness = None
    for d, p in differing:
        witness = _numeric_witness(d, p)
        if witness is not None:
            break
    if witness is None:
        raise VerificationError(
            f"{item_id}: sympy could not prove the printed form equal to the derived one, but no "
            "numerical point tells them apart: prove the equality instead of recording an erratum"
        )
    record = {
        "id": item_id,
        "layer": "erratum",
        "printed_latex": _latex_block(_as_list(printed)),
        "corrected_latex": _latex_block(_as_list(corrected)),
        "what": what,
        "demonstration": demonstration,
        "witness": witness,
        "origin": origin,
        "effect": effect,
    }
    body = (
        f"<div class='hodolib-erratum'><p><b>Erratum</b> <code>{html.escape(item_id)}</code>: "
        f"{html.escape(what)}</p>"
        f"<p>Printed:</p><div class='math notranslate nohighlight'>"
        f"\\[{html.escape(record['printed_latex'])}\\]</div>"
        f"<p>Corrected (proved equal to the derivation):</p>"
        f"<div class='math notranslate nohighlight'>"
        f"\\[{html.escape(record['corrected_latex'])}\\]</div>"
        f"<p>{html.escape(demonstration)}</p></div>"
    )
    _emit(record, html_body=body)


# --------------------------------------------------------------------------------------
# layer 3: checks against physics


def check(
    item_id,
    computed,
    reference,
    *,
    rtol=0.0,
    atol=0.0,
    against,
    kind=None,
    parameters=None,
    headroom_reason=None,
):
    """Compare a closed form with an independent computation, elementwise.

    Passes when every ``|computed - reference| <= atol + rtol * |reference|`` and the
    *headroom*, the smallest ratio of that bound to the error, is at least
    :data:`MIN_HEADROOM`: a bound within a factor of ten of what is measured may be crossed
    on another CPU, BLAS kernel or thread count. A check that cannot do better says why in
    ``headroom_reason``; it is then listed on the verification page.

    Parameters
    ----------
    item_id : str
        Catalogue id.
    computed, reference : array_like
        Same shape, finite.
    rtol, atol : float
        Tolerances; at least one must be positive unless the values are exact integers.
    against : str
        What the independent computation is.
    kind : str
        What kind of reference it is, one of :data:`REFERENCE_KINDS`. All but
        ``"same formula"`` (the same closed form in another form, or a library function
        that holds it) check the item; that one is recorded as a consistency check.
    parameters : str, optional
        The parameter sets used.
    headroom_reason : str, optional
        Why the bound cannot be ten times the error (required when it is not).

    Examples
    --------
    >>> check("culp:eq:4", [1.0, 2.0], [1.0, 2.0 + 1e-12], rtol=1e-10,
    ...       against="an example", kind="integration")
    >>> RECORDS[-1]["headroom"] > 10
    True
    >>> check("culp:eq:4", [1.0], [1.1], rtol=1e-3, against="an example", kind="integration")
    Traceback (most recent call last):
    ...
    hodolib.edition.verify.VerificationError: culp:eq:4: check against an example failed: ...
    >>> check("culp:eq:4", [1.0], [1.0 + 5e-4], rtol=1e-3, against="an example",
    ...       kind="integration")
    Traceback (most recent call last):
    ...
    hodolib.edition.verify.VerificationError: culp:eq:4: headroom 2 (bound / error) is below 10 ...
    >>> check("culp:eq:4", [1.0], [1.0], rtol=1e-3, against="an example")
    Traceback (most recent call last):
    ...
    hodolib.edition.verify.VerificationError: culp:eq:4: kind must be one of ...
    """
    catalogue_item(item_id)
    _reference_kind(item_id, kind)
    c = np.asarray(computed, dtype=float)
    r = np.asarray(reference, dtype=float)
    if c.shape != r.shape:
        raise VerificationError(f"{item_id}: shapes differ: {c.shape} vs {r.shape}")
    if c.size == 0:
        raise VerificationError(f"{item_id}: nothing to compare (empty arrays)")
    if not (np.isfinite(c).all() and np.isfinite(r).all()):
        raise VerificationError(f"{item_id}: non-finite values in the comparison")
    if rtol < 0 or atol < 0:
        raise VerificationError(f"{item_id}: tolerances must be >= 0; got {rtol}, {atol}")
    err = np.abs(c - r)
    rel = err / np.maximum(np.abs(r), np.finfo(float).tiny)
    bad = err > atol + rtol * np.abs(r)
    if bad.any():
        k = int(np.flatnonzero(bad.ravel())[0])
        raise VerificationError(
            f"{item_id}: check against {against} failed: {int(bad.sum())} of {c.size} values "
            f"out of tolerance (rtol={rtol:g}, atol={atol:g}); first at index {k}: "
            f"computed {c.ravel()[k]!r}, reference {r.ravel()[k]!r}"
        )
    headroom = _headroom(atol + rtol * np.abs(r), err)
    _require_headroom(item_id, headroom, headroom_reason, f"check against {against}")
    record = {
        "id": item_id,
        "layer": "consistency" if kind == "same formula" else "checked",
        "kind": kind,
        "against": against,
        "parameters": parameters,
        "n": int(c.size),
        "max_abs_error": float(err.max()),
        "max_rel_error": float(rel.max()),
        "rtol": float(rtol),
        "atol": float(atol),
        "headroom": headroom,
        "headroom_reason": headroom_reason,
    }
    summary = (
        f"checked against {against}: {c.size} values, max |error| {err.max():.2e}, "
        f"max relative error {rel.max():.2e} (rtol {rtol:g}, atol {atol:g}; "
        f"headroom {_fmt_headroom(headroom)})"
    )
    if parameters:
        summary += f"; {parameters}"
    _emit(record, html_body=_badge("checked", item_id, summary))


def check_equation(item_id, eq, values, *, rtol, against, kind, parameters, size=None, **sides):
    """Check an equation on measured values: its two sides, each lambdified, must agree.

    Both sides of ``eq`` are evaluated on ``values`` (symbol name -> measured array, or a
    list of such dictionaries, one per computed motion) by
    :func:`hodolib.numerics.lambdified.equation_sides`, so that every symbol of the printed
    form takes a measured value, the left side's included; then :func:`check` compares
    them within ``rtol`` times ``size`` (by default the largest ``|right side|``).

    Parameters
    ----------
    item_id : str
    eq : sympy.Eq
        The transcription (or its correction).
    values : dict or list of dict
    rtol : float
        Relative bound, from the error of the measured values.
    against, kind, parameters
        As for :func:`check`.
    size : float, optional
        The scale of the bound, for a component that may vanish (for example the largest
        acceleration of the motions).
    **sides
        ``vectors=`` and ``rates=`` of :func:`hodolib.numerics.lambdified.equation_sides`.

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> check_equation("culp:eq:2", sp.Eq(y, 2 * x), {"x": np.array([1.0, 2.0]),
    ...                "y": np.array([2.0, 4.0 + 1e-13])}, rtol=1e-12, against="a doctest",
    ...                kind="construction", parameters="two points")
    >>> RECORDS[-1]["headroom"] > 10
    True
    """
    from hodolib.numerics.lambdified import equation_sides

    lhs, rhs = equation_sides(eq, values, **sides)
    scale = (np.max(np.abs(rhs)) or 1.0) if size is None else size
    check(item_id, lhs, rhs, atol=rtol * scale, against=against, kind=kind, parameters=parameters)


def check_order(
    item_id,
    errors,
    scales,
    *,
    expected,
    within,
    against,
    kind=None,
    parameters=None,
    headroom_reason=None,
):
    """Check the observed order of convergence of an error as a small parameter shrinks.

    The observed orders ``log(E_i / E_(i+1)) / log(s_i / s_(i+1))`` (see
    :func:`hodolib.numerics.differences.observed_order`) must all lie within ``within`` of
    ``expected``; the record carries the orders and the headroom ``within / max deviation``.

    Parameters
    ----------
    item_id : str
        Catalogue id.
    errors : array_like
        Error magnitudes, shape ``(len(scales), ...)``, positive.
    scales : array_like
        The step, separation or impulse of each row.
    expected, within : float
        The order the theory gives, and the allowed deviation (from the next term of the
        error's expansion, say so in ``against``).
    against, kind, parameters, headroom_reason : str
        As for :func:`check`.

    Returns
    -------
    ndarray
        The observed orders, shape ``(len(scales) - 1, ...)``.

    Examples
    --------
    >>> h = np.array([1e-2, 5e-3, 2.5e-3])
    >>> orders = check_order("culp:eq:4", 3 * h**2 + h**3, h, expected=2, within=0.05,
    ...                      against="a second-order error", kind="finite differences")
    >>> [round(p, 3) for p in RECORDS[-1]["orders"]]
    [2.002, 2.001]
    >>> check_order("culp:eq:4", 3 * h, h, expected=2, within=0.05, against="first order",
    ...             kind="finite differences")
    Traceback (most recent call last):
    ...
    hodolib.edition.verify.VerificationError: culp:eq:4: observed orders 1 to 1, not within ...
    """
    from hodolib.numerics.differences import observed_order

    catalogue_item(item_id)
    _reference_kind(item_id, kind)
    try:
        orders = observed_order(errors, scales)
    except ValueError as exc:
        raise VerificationError(f"{item_id}: {exc}") from None
    deviation = float(np.abs(orders - expected).max())
    if deviation > within:
        raise VerificationError(
            f"{item_id}: observed orders {orders.min():.4g} to {orders.max():.4g}, not within "
            f"{within:g} of {expected:g} ({against})"
        )
    headroom = _headroom(within, deviation)
    _require_headroom(item_id, headroom, headroom_reason, f"the order check against {against}")
    record = {
        "id": item_id,
        "layer": "consistency" if kind == "same formula" else "checked",
        "kind": kind,
        "against": against,
        "parameters": parameters,
        "n": int(orders.size),
        "orders": [float(o) for o in np.ravel(orders)],
        "expected_order": float(expected),
        "within": float(within),
        "headroom": headroom,
        "headroom_reason": headroom_reason,
    }
    summary = (
        f"observed order {orders.min():.4f} to {orders.max():.4f} against {expected:g} "
        f"(within {within:g}; headroom {_fmt_headroom(headroom)}): {against}"
    )
    if parameters:
        summary += f"; {parameters}"
    _emit(record, html_body=_badge("checked", item_id, summary))
    return orders


def check_no_order_part(
    item_id,
    errors,
    scales,
    *,
    part=1,
    orders=(1, 2, 3),
    within=0.02,
    against,
    kind=None,
    parameters=None,
    headroom_reason=None,
):
    """Check that an error has no part of one order in a small parameter (Richardson).

    ``errors`` are computed at several scales ``s`` of the parameter (a separation, an
    impulse). Their part of order ``part`` at the first scale is extracted by Richardson
    extrapolation over ``orders`` (:func:`hodolib.numerics.differences.order_part`), and the
    error at the first scale must equal what remains to within ``within`` of the largest
    error of each case: an error of that order in the formula would fail by its whole size.
    What the extraction leaves, the next order, must be small against ``within``.

    Parameters
    ----------
    item_id : str
        Catalogue id.
    errors : array_like
        Shape ``(len(scales), cases, ...)``: signed errors at each scale, for each case.
    scales : array_like
        The small parameter at each row.
    part : float
        The order that must be absent.
    orders : tuple of float
        The orders assumed in the extrapolation, as many as ``scales``.
    within : float
        Allowed share of each case's largest error.
    against, kind, parameters, headroom_reason : str
        As for :func:`check`.

    Examples
    --------
    >>> d = np.array([1e-3, 5e-4, 2.5e-4])
    >>> second = np.stack([4 * d**2 - d**3, -2 * d**2], axis=1)
    >>> check_no_order_part("culp:eq:4", second, d, against="a second-order error",
    ...                     kind="integration")
    >>> check_no_order_part("culp:eq:4", second + 1e-2 * d[:, None], d, against="first",
    ...                     kind="integration")
    Traceback (most recent call last):
    ...
    hodolib.edition.verify.VerificationError: culp:eq:4: check against first: ...
    """
    from hodolib.numerics.differences import order_part

    errors = np.asarray(errors, dtype=float)
    if errors.ndim < 2:
        raise VerificationError(
            f"{item_id}: errors must have shape (scales, cases, ...); got {errors.shape}"
        )
    try:
        first = order_part(errors, scales, orders, part=part)
    except ValueError as exc:
        raise VerificationError(f"{item_id}: {exc}") from None
    # Each case in units of its own largest error; one that vanishes to rounding in units
    # of a millionth of the overall largest.
    per_case = np.abs(errors[0]).reshape(errors.shape[1], -1).max(axis=1)
    scale = np.maximum(per_case, 1e-6 * per_case.max()).reshape((-1,) + (1,) * (errors.ndim - 2))
    check(
        item_id,
        errors[0] / scale,
        (errors[0] - first) / scale,
        atol=within,
        against=f"{against}: the error at the largest scale against its part of other "
        f"orders than {part:g}, extrapolated from {len(orders)} scales (Richardson); they "
        f"must differ by less than {within:g} of the largest error of each case",
        kind=kind,
        parameters=parameters,
        headroom_reason=headroom_reason,
    )


def claim(item_id, holds=(), *, statement, how, kind=None, bounds=None, headroom_reason=None):
    """Test a claim made in the report's prose.

    Every entry of ``holds`` must be true, and every numeric threshold the test needs is
    given in ``bounds`` rather than folded into a boolean, so that the record carries the
    measured value, its bound and the headroom between them (see :func:`check`).

    Parameters
    ----------
    item_id : str
        Catalogue id.
    holds : bool or array_like of bool
        Conditions with no numeric threshold (an ordering, a sign, a count).
    statement, how : str
        The claim as tested, and how it was tested.
    kind : str, optional
        The kind of the computation the claim is tested on, as for :func:`check`.
    bounds : dict, optional
        ``name: (measured, bound)`` requires ``max |measured| <= bound``;
        ``name: (measured, ">=", bound)`` requires ``min measured >= bound > 0``. The
        headroom is ``bound / measured`` or ``measured / bound``.
    headroom_reason : str, optional
        Why a bound cannot be ten times the measured value (required when it is not).

    Examples
    --------
    >>> claim("culp:sec:I.c", [True, True], statement="a claim", how="an example",
    ...       kind="construction")
    >>> claim("culp:sec:I.c", [True, False], statement="a claim", how="an example",
    ...       kind="construction")
    Traceback (most recent call last):
    ...
    hodolib.edition.verify.VerificationError: culp:sec:I.c: claim fails in 1 of 2 cases: a claim
    >>> claim("culp:sec:I.c", statement="a claim", how="an example", kind="construction",
    ...       bounds={"residual": ([1e-14, -3e-14], 1e-12), "depth": (0.5, ">=", 1e-3)})
    >>> [round(b["headroom"], 1) for b in RECORDS[-1]["bounds"]]
    [33.3, 500.0]
    >>> claim("culp:sec:I.c", statement="a claim", how="an example", kind="construction",
    ...       bounds={"exact": (0.0, 1e-12), "residual": (1e-14, 1e-12)})
    >>> RECORDS[-1]["headroom"]
    100.0
    >>> claim("culp:sec:I.c", statement="a claim", how="an example", kind="construction",
    ...       bounds={"residual": (1e-4, 1.5e-4)})
    Traceback (most recent call last):
    ...
    hodolib.edition.verify.VerificationError: culp:sec:I.c: headroom 1.5 (bound / error) is ...
    """
    catalogue_item(item_id)
    _reference_kind(item_id, kind)
    h = np.atleast_1d(np.asarray(holds, dtype=bool if np.size(holds) == 0 else None))
    if h.dtype != bool:
        raise VerificationError(f"{item_id}: claim needs booleans; got dtype {h.dtype}")
    if h.size == 0 and not bounds:
        raise VerificationError(f"{item_id}: claim tested on no cases")
    if not h.all():
        raise VerificationError(
            f"{item_id}: claim fails in {int((~h).sum())} of {h.size} cases: {statement}"
        )
    measured = [_bound_record(item_id, name, spec) for name, spec in (bounds or {}).items()]
    for b in measured:
        _require_headroom(item_id, b["headroom"], headroom_reason, f"the bound on {b['name']}")
    n = int(h.size) + sum(b["n"] for b in measured)
    record = {
        "id": item_id,
        "layer": "consistency" if kind == "same formula" else "checked",
        "kind": kind,
        "claim": statement,
        "against": how,
        "n": n,
        "bounds": measured,
        "headroom": min(
            (b["headroom"] for b in measured if b["headroom"] is not None), default=None
        ),
        "headroom_reason": headroom_reason,
    }
    detail = "".join(
        f"; {b['name']} {b['measured']:.2e} {b['relation']} {b['bound']:.2e}" for b in measured
    )
    _emit(record, html_body=_badge("checked", item_id, f"{statement} ({how}; {n} cases{detail})"))


def claim_erratum(
    item_id,
    *,
    printed,
    corrected,
    printed_holds,
    corrected_holds,
    what,
    demonstration,
    origin=None,
    kind=None,
    bounds=None,
    headroom_reason=None,
):
    """Record that a claim in the report's prose is false, and what holds instead.

    The record is made only if the printed claim fails in at least one tested case and the
    corrected claim holds in every one.

    Parameters
    ----------
    item_id : str
        Catalogue id (usually the section's).
    printed, corrected : str
        The claim as the report makes it, and as it is true.
    printed_holds, corrected_holds : bool or array of bool
        The two claims evaluated on the same tested cases.
    what : str
        What is wrong, in words.
    demonstration : str
        The cases tested and how.
    origin : {"misprint or OCR", "author"}
        See :data:`ORIGINS` (the effect of a false claim is ``"false claim"``).
    kind, bounds, headroom_reason
        The kind of the tested cases and the numeric thresholds of the corrected claim, as
        for :func:`claim`.

    Examples
    --------
    >>> claim_erratum("culp:sec:II.b", printed="x < 1 for all cases",
    ...               corrected="x < 1 for e < 0.8", printed_holds=[True, False],
    ...               corrected_holds=[True, True], what="fails for e >= 0.8",
    ...               demonstration="two cases", origin="author", kind="construction")
    >>> claim_erratum("culp:sec:II.b", printed="p", corrected="c", printed_holds=[True],
    ...               corrected_holds=[True], what="w", demonstration="d", origin="author",
    ...               kind="construction")
    Traceback (most recent call last):
    ...
    hodolib.edition.verify.VerificationError: culp:sec:II.b: the printed claim holds in every ...
    """
    catalogue_item(item_id)
    _classify(item_id, origin, "false claim", EFFECTS[2:])
    p = np.asarray(printed_holds)
    c = np.asarray(corrected_holds)
    if p.dtype != bool or c.dtype != bool or p.size == 0 or c.size == 0:
        raise VerificationError(f"{item_id}: claim_erratum needs non-empty boolean cases")
    if p.all():
        raise VerificationError(
            f"{item_id}: the printed claim holds in every tested case; there is no erratum"
        )
    if not c.all():
        raise VerificationError(
            f"{item_id}: the corrected claim fails in {int((~c).sum())} of {c.size} cases"
        )
    record = {
        "id": item_id,
        "layer": "erratum",
        "what": what,
        "printed_text": printed,
        "corrected_text": corrected,
        "demonstration": demonstration,
        "witness": {"printed_fails": int((~p).sum()), "cases": int(p.size)},
        "origin": origin,
        "effect": "false claim",
    }
    body = (
        f"<div class='hodolib-erratum'><p><b>Erratum</b> <code>{html.escape(item_id)}</code>: "
        f"{html.escape(what)}</p><p>The text claims: {html.escape(printed)}</p>"
        f"<p>What holds: {html.escape(corrected)}</p>"
        f"<p>{html.escape(demonstration)} (the printed claim fails in {int((~p).sum())} of "
        f"{p.size} cases)</p></div>"
    )
    _emit(record, html_body=body)
    # The corrected claim is itself a checked claim of the section.
    claim(
        item_id,
        c,
        statement=corrected,
        how=demonstration,
        kind=kind,
        bounds=bounds,
        headroom_reason=headroom_reason,
    )


# --------------------------------------------------------------------------------------
# figures and items with nothing to verify


def figure(item_id, fig, *, parameters, equal_aspect=False):
    """Save a regenerated report figure deterministically, display it once and close it.

    Raises :class:`VerificationError` when the figure does not read cleanly: texts that
    collide or leave the canvas, a legend over data, data filling less than half a panel,
    or unequal scales where ``equal_aspect`` is declared
    (:func:`hodolib.edition.figure_layout.layout_problems`); the file is written first, so
    that it can be looked at.

    The file is ``<figure dir>/<report>/fig-<number>.png``, with its layout report beside
    it; see :func:`hodolib.edition.plotting.figure_dir` and
    :func:`hodolib.edition.plotting.save_figure`. ``equal_aspect`` declares that the figure
    shows shapes (ellipses, arches, orbits), whose panels must have equal scales.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt, tempfile, os
    >>> os.environ["HODOLIB_FIGURE_DIR"] = tempfile.mkdtemp()
    >>> fig, ax = plt.subplots()
    >>> _ = ax.plot([0, 1], [0, 1])
    >>> figure("culp:fig:1", fig, parameters="a line")
    >>> os.path.exists(os.path.join(os.environ["HODOLIB_FIGURE_DIR"], "culp", "fig-1.png"))
    True
    """
    from hodolib.edition.plotting import figure_path, save_and_read

    item = catalogue_item(item_id)
    if item["kind"] != "fig":
        raise VerificationError(f"{item_id} is a {item['kind']}, not a figure")
    path = figure_path(item_id)
    # the layout the test suite reads over the committed set, refused here as it is made
    png, problems = save_and_read(fig, path, equal_aspect=equal_aspect)
    if problems:
        raise VerificationError(
            f"{item_id}: the figure does not read cleanly ({path.name}): " + "; ".join(problems)
        )
    record = {
        "id": item_id,
        "layer": "figure",
        "parameters": parameters,
        "file": f"{item_id.split(':')[0]}/{path.name}",
    }
    _emit(
        record,
        bundle={"image/png": base64.b64encode(png).decode("ascii")},
        text=f"Figure {item['number']} ({item_id}), {parameters}",
    )


def open_question(item_id, *, question, tried):
    """Record a printed number or claim that no reading of the report reproduces.

    An open question is a finding to chase, not a place to stop: each records what was
    tried (other conventions, misprints elsewhere, other set-ups). The verification page
    lists them all.

    Parameters
    ----------
    item_id : str
        Catalogue id.
    question : str
        What does not come out, and by how much.
    tried : list of str
        Each reading tried, with what it gave.

    Examples
    --------
    >>> open_question("culp:eq:63", question="e_d = .920 is not reproduced",
    ...               tried=["the printed inputs: .9192", "the exact construction: .922"])
    >>> RECORDS[-1]["layer"]
    'open-question'
    >>> open_question("culp:eq:63", question="q", tried=[])
    Traceback (most recent call last):
    ...
    hodolib.edition.verify.VerificationError: culp:eq:63: an open question must say what was tried
    """
    catalogue_item(item_id)
    tried = [t for t in tried if t and t.strip()]
    if not tried:
        raise VerificationError(f"{item_id}: an open question must say what was tried")
    record = {"id": item_id, "layer": "open-question", "question": question, "tried": tried}
    _emit(
        record,
        html_body=_badge("open question", item_id, f"{question} (tried: " + "; ".join(tried) + ")"),
    )


def not_applicable(item_id, reason):
    """Record that an item has nothing to verify, with the reason.

    Examples
    --------
    >>> not_applicable("culp:sec:II", "a heading whose content is in II.a-g")
    >>> not_applicable("culp:sec:II", "")
    Traceback (most recent call last):
    ...
    hodolib.edition.verify.VerificationError: culp:sec:II: a reason is required
    """
    catalogue_item(item_id)
    if not reason or not reason.strip():
        raise VerificationError(f"{item_id}: a reason is required")
    record = {"id": item_id, "layer": "not-applicable", "reason": reason}
    _emit(record, html_body=_badge("not applicable", item_id, reason))


# --------------------------------------------------------------------------------------
# helpers

#: Smallest headroom (bound / measured) a check may have without saying why.
MIN_HEADROOM = 10.0


def _repairs(item_id, repair):
    """The OCR repairs of a transcription as a list of complete dictionaries."""
    repairs = [] if repair is None else [repair] if isinstance(repair, dict) else list(repair)
    for r in repairs:
        missing = [k for k in ("seed", "typed", "why") if not str(r.get(k, "")).strip()]
        if missing:
            raise VerificationError(
                f"{item_id}: an OCR repair needs what the seed shows, what was typed and why; "
                f"missing {', '.join(missing)}"
            )
    return [{k: str(r[k]) for k in ("seed", "typed", "why")} for r in repairs]


def _reference_kind(item_id, kind):
    """Refuse a check that does not say what kind of reference it compares with."""
    if kind not in REFERENCE_KINDS:
        raise VerificationError(f"{item_id}: kind must be one of {REFERENCE_KINDS}; got {kind!r}")


def _classify(item_id, origin, effect, effects):
    """Refuse an erratum without an origin and an effect of the book's classes."""
    if origin not in ORIGINS:
        raise VerificationError(f"{item_id}: origin must be one of {ORIGINS}; got {origin!r}")
    if effect not in effects:
        raise VerificationError(f"{item_id}: effect must be one of {effects}; got {effect!r}")


def _headroom(bound, err):
    """min(bound / err) over the entries; None when every error is exactly zero."""
    bound, err = np.broadcast_arrays(np.asarray(bound, float), np.asarray(err, float))
    nonzero = err > 0
    if not nonzero.any():
        return None
    return float(np.min(bound[nonzero] / err[nonzero]))


def _fmt_headroom(headroom):
    return "exact" if headroom is None else f"{headroom:.3g}"


def _require_headroom(item_id, headroom, reason, what):
    if headroom is not None and headroom < MIN_HEADROOM and not (reason and reason.strip()):
        raise VerificationError(
            f"{item_id}: headroom {headroom:.2g} (bound / error) is below {MIN_HEADROOM:g} "
            f"in {what}: tighten the computation, or say in headroom_reason why it cannot be"
        )


def _bound_record(item_id, name, spec):
    """Check one named bound of a claim and describe it."""
    if len(spec) == 2:
        (measured, bound), relation = spec, "<="
    elif len(spec) == 3 and spec[1] in ("<=", ">="):
        measured, relation, bound = spec
    else:
        raise VerificationError(
            f"{item_id}: bound {name!r} must be (measured, bound) or (measured, '>=', bound)"
        )
    m = np.asarray(measured, dtype=float)
    if m.size == 0 or not np.isfinite(m).all() or not np.isfinite(bound) or bound <= 0:
        raise VerificationError(
            f"{item_id}: bound {name!r} needs finite measured values and a positive bound"
        )
    if relation == "<=":
        worst = float(np.abs(m).max())
        ok, headroom = worst <= bound, _headroom(bound, worst)
    else:
        worst = float(m.min())
        ok, headroom = worst >= bound, worst / bound
    if not ok:
        raise VerificationError(
            f"{item_id}: {name} is {worst:.3e}, which breaks the bound {relation} {bound:.3e}"
        )
    return {
        "name": name,
        "measured": worst,
        "relation": relation,
        "bound": float(bound),
        "headroom": headroom,
        "n": int(m.size),
    }


def _as_list(x):
    return list(x) if isinstance(x, (list, tuple)) else [x]


def _tag(item):
    # "19-xi" and "19-eta" are the two lines the report labels (19)
    return item["number"].split("-")[0] if item["kind"] == "eq" else None


def _latex(expr):
    r"""sympy's LaTeX, with primed subscripted symbols braced before an exponent.

    A symbol named ``\xi'_0`` prints as ``\xi'_{0}``; squared, ``\xi'_{0}^{2}`` is a double
    exponent (the prime is one), which MathJax rejects.

    Examples
    --------
    >>> print(_latex(sp.Symbol(r"\xi'_0") ** 2))
    {\xi'_{0}}^{2}
    >>> print(_latex(sp.Symbol(r"{\xi}'_0") ** 2))
    {{\xi}'_0}^{2}
    """
    return _PRIMED_POWER.sub(r"{\1}^", sp.latex(expr))


_PRIMED_POWER = re.compile(r"((?:\\?[A-Za-z]+|\{\\?[A-Za-z]+\})'+_(?:\{[^{}]*\}|[A-Za-z0-9]))\^")


def _latex_block(parts, tag=None):
    body = r" \\ ".join(_latex(p) for p in parts)
    if len(parts) > 1:
        body = r"\begin{gathered}" + body + r"\end{gathered}"
    if tag:
        body += rf" \tag{{{tag}}}"
    return body


def _math_html(latex, caption):
    return (
        f"<div class='hodolib-record'><p class='hodolib-caption'>{html.escape(caption)}</p>"
        f"<div class='math notranslate nohighlight'>\\[{html.escape(latex)}\\]</div></div>"
    )


def _badge(layer, item_id, text):
    return (
        f"<p class='hodolib-record hodolib-{layer.replace(' ', '-')}'>&#10004; "
        f"<b>{html.escape(layer)}</b> <code>{html.escape(item_id)}</code>: "
        f"{html.escape(text)}</p>"
    )


def _emit(record, *, html_body=None, bundle=None, text=None):
    RECORDS.append(record)
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython comes with the book's kernel
        return
    if get_ipython() is None:
        return
    from IPython.display import display

    # One output: what the reader sees, and the record, which the book's build collects
    # from the rendered page and then removes (see hodolib.edition.sphinxext).
    data = dict(bundle or {})
    if html_body is not None:
        data["text/html"] = html_body
    data["text/plain"] = text or f"{record['layer']}: {record['id']}"
    data[RECORD_MIME] = record
    display(data, raw=True)


def _pairs(item_id, a, b, subs):
    la, lb = _as_list(a), _as_list(b)
    if len(la) != len(lb):
        raise VerificationError(f"{item_id}: {len(la)} derived parts but {len(lb)} printed")
    out = []
    for x, y in zip(la, lb, strict=True):
        if isinstance(x, sp.Eq) != isinstance(y, sp.Eq):
            raise VerificationError(f"{item_id}: compare an equation with an equation")
        if isinstance(x, sp.core.relational.Relational) and not isinstance(x, sp.Eq):
            raise VerificationError(f"{item_id}: an inequality: prove it with derive_inequality")
        if isinstance(x, sp.Eq):
            # an equation as an equation: its residual
            out.append((x.lhs - x.rhs, y.lhs - y.rhs, True))
        else:
            out.append((x, y, False))
    if subs:
        out = [(sp.sympify(x).subs(subs), sp.sympify(y).subs(subs), e) for x, y, e in out]
    return [(sp.sympify(x), sp.sympify(y), e) for x, y, e in out]


def _proven_same(a, b, equation=False):
    """a == b proven, or, for the residuals of two equations, a a constant multiple of b."""
    if _proven_equal(a, b):
        return True
    if not equation or b == 0 or a == 0:
        return False
    ratio = sp.simplify(a / b)
    return bool(ratio.is_number and ratio != 0 and ratio.is_finite)


def _sampled_values(a, b, tries=12):
    """The values of a and b at sampled points (finite ones only), as complex pairs."""
    # A derivative of an unknown function is a value of its own at a point: a symbol in
    # its place (and in the function's), so that numpy can evaluate the rest.
    unknown = sorted(
        (
            d
            for d in a.atoms(sp.Derivative, AppliedUndef) | b.atoms(sp.Derivative, AppliedUndef)
            if d.atoms(AppliedUndef)
        ),
        key=str,
    )
    # xreplace works from the top: a derivative is replaced whole, before its function
    stand_ins = {d: sp.Dummy(f"u{k}") for k, d in enumerate(unknown)}
    na, nb = a.xreplace(stand_ins), b.xreplace(stand_ins)
    symbols = sorted(na.free_symbols | nb.free_symbols, key=str)
    try:
        f = sp.lambdify(symbols, [na, nb], modules="numpy", dummify=True)
    except Exception:  # a function numpy cannot print
        return None
    rng = random.Random(7)
    values = []
    for _ in range(tries):
        point = [rng.uniform(0.1, 0.9) for _ in symbols]
        with np.errstate(all="ignore"):
            try:
                # complex, so that a square root of a negative value is a value, not a NaN
                va, vb = (complex(v) for v in f(*[complex(x) for x in point]))
            except TypeError:  # e.g. atan2, which has no complex form: real points then
                try:
                    va, vb = (complex(v) for v in f(*point))
                except (TypeError, ValueError, ZeroDivisionError):
                    continue
            except (ValueError, ZeroDivisionError):
                continue
        if np.isfinite(va) and np.isfinite(vb):
            values.append((va, vb))
    return values


def _refuted_numerically(a, b, equation=False):
    """The sampled values when a and b (or, as equations' residuals, their ratio) disagree
    at every sampled point, None otherwise: no proof can make them the same, whatever the
    domain of the symbols.

    The test asks for disagreement at every point, not at one, so that a result that holds
    only on part of the sampled box (through assumptions on its symbols) is still left to
    the proof.
    """
    # A derivative of a composite form (d/dt of r^2 phi', unevaluated) stands for a value
    # its parts determine; the stand-ins below would make it independent of them.
    if any(
        not isinstance(d.expr, AppliedUndef)
        for d in a.atoms(sp.Derivative) | b.atoms(sp.Derivative)
    ):
        return None
    values = _sampled_values(a, b)
    if not values or len(values) < 3:
        return None
    # Both at the level of rounding at a point (an equation that holds there identically,
    # its residuals noise): that point cannot tell them apart, so the proof decides.
    if any(max(abs(va), abs(vb)) < 1e-10 for va, vb in values):
        return None
    if not equation:
        apart = all(abs(va - vb) > 1e-9 * (abs(va) + abs(vb) + 1e-300) for va, vb in values)
        return values if apart else None
    ratios = [va / vb for va, vb in values if abs(vb) > 1e-12 * (abs(va) + abs(vb) + 1e-300)]
    if len(ratios) < 3:
        return None
    # the residuals of one equation are proportional: two points with one ratio
    apart = all(
        abs(ratios[i] - ratios[j]) > 1e-9 * (abs(ratios[i]) + abs(ratios[j]))
        for i in range(len(ratios))
        for j in range(i)
    )
    return values if apart else None


def _cannot_tell_apart(a, b, equation=False, tries=12):
    """True when a and b agree (or, as equations' residuals, are proportional) at every
    sampled point, or sympy proves them the same: a comparison of them could not fail."""
    values = _sampled_values(a, b, tries)
    if values is None:
        return _proven_same(a, b, equation)
    ratios = []
    for va, vb in values:
        scale = abs(va) + abs(vb) + 1e-300
        if abs(va - vb) > 1e-9 * scale:
            # residuals are the same equation only if proportional by a nonzero constant
            if not equation or min(abs(va), abs(vb)) < 1e-12 * scale:
                return False
            ratios.append(va / vb)
            if len(ratios) > 1 and abs(ratios[-1] - ratios[0]) > 1e-9 * abs(ratios[0]):
                return False
    if len(ratios) == 1:
        return False  # one point differs and no second point to show proportionality
    return _proven_same(a, b, equation)


def _proven_equal(a, b):
    """True if sympy proves a == b (a proof, never a numerical test)."""
    diff = a - b
    if diff == 0:
        return True
    attempts = (
        sp.simplify,
        lambda x: sp.simplify(sp.factor(sp.together(sp.expand(x)))),
        lambda x: sp.simplify(sp.trigsimp(sp.expand_trig(x))),
        lambda x: sp.simplify(sp.radsimp(sp.together(x))),
    )
    for attempt in attempts:
        if attempt(diff) == 0:
            return True
    if b != 0 and sp.simplify(a / b - 1) == 0:
        return True
    return False


def _numeric_witness(a, b, tries=40):
    """A point where a and b differ numerically, or None."""
    # every symbol of either side: one that cancels from a - b must still be bound
    symbols = sorted(a.free_symbols | b.free_symbols, key=str)
    f = sp.lambdify(symbols, [a, b], modules="numpy", dummify=True)
    rng = random.Random(20261213)
    for _ in range(tries):
        point = [rng.uniform(0.1, 0.9) for _ in symbols]
        with np.errstate(all="ignore"):
            try:
                # complex, so that a square root of a negative value is a value, not a NaN
                va, vb = (complex(v) for v in f(*[complex(p) for p in point]))
            except TypeError:  # e.g. atan2, which has no complex form: real points then
                va, vb = (complex(v) for v in f(*point))
        if not (np.isfinite(va) and np.isfinite(vb)):
            continue
        if abs(va - vb) > 1e-6 * (abs(va) + abs(vb) + 1e-300):
            return {
                "point": {str(s): p for s, p in zip(symbols, point, strict=True)},
                "derived": str(va),
                "printed": str(vb),
            }
    return None
