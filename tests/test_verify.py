"""The verification API: every layer raises when it fails and records when it passes."""

import functools

import numpy as np
import pytest
import sympy as sp

from hodolib.edition import verify as V

x, y = sp.symbols("x y", positive=True)

# The layers under test, with the classification every call must carry (tested below).
check = functools.partial(V.check, kind="integration")
claim = functools.partial(V.claim, kind="construction")
erratum = functools.partial(V.erratum, origin="misprint or OCR", effect="changed result")
claim_erratum = functools.partial(V.claim_erratum, origin="author", kind="construction")


def last():
    return V.RECORDS[-1]


def test_unknown_id_is_an_error():
    with pytest.raises(KeyError, match="unknown catalogue id 'culp:eq:0'"):
        V.transcribe("culp:eq:0", x)


def test_transcribe_records_the_report_number():
    V.transcribe("culp:eq:19-xi", sp.Eq(y, x**2))
    assert last()["layer"] == "transcribed"
    assert last()["latex"].endswith(r"\tag{19}")


def test_transcribe_rejects_non_sympy():
    with pytest.raises(V.VerificationError, match="sympy"):
        V.transcribe("culp:eq:4", "v**2 = 2 mu / r")


def test_derive_proves_equal_forms_including_radicals():
    V.derive("culp:eq:17", sp.sqrt(x**2 * y), x * sp.sqrt(y), how="positive symbols")
    assert last()["layer"] == "derived"


def test_derive_compares_both_sides_of_equations():
    with pytest.raises(V.VerificationError, match="part 0"):
        V.derive("culp:eq:4", sp.Eq(x, y), sp.Eq(2 * x, y), how="lhs differs")


def test_derive_uses_substitutions_on_both_forms():
    V.derive("culp:eq:7", x * y, x**2, how="with y = x", subs={y: x})
    with pytest.raises(V.VerificationError):
        V.derive("culp:eq:7", x * y, x**2, how="without the relation")


def test_erratum_needs_a_real_difference_and_a_correct_correction():
    with pytest.raises(V.VerificationError, match="no erratum"):
        erratum("culp:eq:11", printed=x, corrected=x, derived=x, what="-", demonstration="-")
    with pytest.raises(V.VerificationError, match="corrected form is not"):
        erratum(
            "culp:eq:11", printed=x, corrected=2 * x, derived=3 * x, what="-", demonstration="-"
        )
    erratum(
        "culp:eq:11",
        printed=x / y,
        corrected=x * y,
        derived=y * x,
        what="inverted y",
        demonstration="numbers",
    )
    assert last()["layer"] == "erratum"
    assert last()["witness"] is not None


def test_check_tolerances_are_enforced():
    check("culp:eq:6", [1.0, 2.0], [1.0 + 1e-11, 2.0], rtol=1e-9, against="reference")
    assert last()["max_abs_error"] == pytest.approx(1e-11, rel=1e-3)
    assert last()["headroom"] == pytest.approx(100, rel=1e-3)
    with pytest.raises(V.VerificationError, match="1 of 2 values out of tolerance"):
        check("culp:eq:6", [1.0, 2.0], [1.0 + 1e-8, 2.0], rtol=1e-9, against="reference")


def test_check_refuses_what_cannot_be_compared():
    with pytest.raises(V.VerificationError, match="shapes differ"):
        check("culp:eq:6", [1.0, 2.0], [1.0], rtol=1e-9, against="reference")
    with pytest.raises(V.VerificationError, match="non-finite"):
        check("culp:eq:6", [np.nan], [1.0], rtol=1e-9, against="reference")
    with pytest.raises(V.VerificationError, match="empty"):
        check("culp:eq:6", [], [], rtol=1e-9, against="reference")


def test_claim_needs_booleans_all_true():
    claim("culp:sec:I.c", np.array([True, True]), statement="s", how="h")
    with pytest.raises(V.VerificationError, match="1 of 3 cases"):
        claim("culp:sec:I.c", [True, False, True], statement="s", how="h")
    with pytest.raises(V.VerificationError, match="booleans"):
        claim("culp:sec:I.c", [1.0], statement="s", how="h")


def test_figure_only_for_figure_items(tmp_path, monkeypatch):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    monkeypatch.setenv("HODOLIB_FIGURE_DIR", str(tmp_path))
    fig, _ = plt.subplots()
    with pytest.raises(V.VerificationError, match="not a figure"):
        V.figure("culp:eq:4", fig, parameters="-")
    V.figure("culp:fig:2", fig, parameters="-")
    assert (tmp_path / "culp" / "fig-2.png").stat().st_size > 0


def test_claim_erratum_needs_a_failing_printed_claim_and_a_holding_correction():
    kw = dict(printed="p", corrected="c", what="w", demonstration="d")
    with pytest.raises(V.VerificationError, match="no erratum"):
        claim_erratum("culp:sec:II.b", printed_holds=[True], corrected_holds=[True], **kw)
    with pytest.raises(V.VerificationError, match="corrected claim fails in 1 of 2"):
        claim_erratum(
            "culp:sec:II.b", printed_holds=[False, True], corrected_holds=[True, False], **kw
        )
    claim_erratum("culp:sec:II.b", printed_holds=[False, True], corrected_holds=[True, True], **kw)
    assert [r["layer"] for r in V.RECORDS[-2:]] == ["erratum", "checked"]


def test_low_headroom_fails_unless_explained():
    with pytest.raises(V.VerificationError, match="headroom 2 .* below 10"):
        check("culp:eq:6", [1.0], [1.0 + 5e-10], rtol=1e-9, against="reference")
    check(
        "culp:eq:6",
        [1.0],
        [1.0 + 5e-10],
        rtol=1e-9,
        against="reference",
        headroom_reason="the reference itself is accurate to 1e-9 only",
    )
    assert last()["headroom"] == pytest.approx(2, rel=1e-3)
    assert last()["headroom_reason"].startswith("the reference")
    check("culp:eq:6", [1.0], [1.0], rtol=1e-9, against="reference")
    assert last()["headroom"] is None  # exact agreement


def test_claim_bounds_record_measured_value_and_headroom():
    claim("culp:sec:I.c", [True], statement="s", how="h", bounds={"r": ([1e-13, 2e-13], 1e-11)})
    (b,) = last()["bounds"]
    assert (b["measured"], b["bound"], b["headroom"]) == pytest.approx((2e-13, 1e-11, 50))
    with pytest.raises(V.VerificationError, match="breaks the bound"):
        claim("culp:sec:I.c", statement="s", how="h", bounds={"r": (2.0, 1.0)})
    with pytest.raises(V.VerificationError, match="breaks the bound >="):
        claim("culp:sec:I.c", statement="s", how="h", bounds={"depth": (0.5, ">=", 1.0)})
    with pytest.raises(V.VerificationError, match="headroom 3"):
        claim("culp:sec:I.c", statement="s", how="h", bounds={"depth": (3.0, ">=", 1.0)})


def test_derive_refuses_a_comparison_that_cannot_fail():
    printed = sp.Eq(y, 2 * x)
    V.derive("culp:eq:7", printed, printed, how="a restatement", restatement=True)
    # a substitution that turns every form into 0 = 0 proves nothing
    with pytest.raises(V.VerificationError, match="cannot fail"):
        V.derive("culp:eq:7", sp.Eq(y, x + x), printed, how="trivial", subs={y: 2 * x, x: 0})
    # a genuine derivation that sympy lands on the printed tree is allowed, and flagged
    V.derive("culp:eq:7", sp.solve(sp.Eq(y / 2, x), y)[0], 2 * x, how="solve")
    assert last()["identical_tree"] is True


def test_equations_compare_as_equations():
    V.derive("culp:eq:7", sp.Eq(2 * y, 4 * x), sp.Eq(y, 2 * x), how="doubled")
    with pytest.raises(V.VerificationError, match="could not prove"):
        V.derive("culp:eq:7", sp.Eq(y, 2 * x), sp.Eq(y, 2 * x + 1), how="differs")
    with pytest.raises(V.VerificationError, match="derive_inequality"):
        V.derive("culp:eq:3", sp.Le(x, y), sp.Le(x, y + 0), how="an inequality")


def test_derive_refutes_differing_forms_by_numbers_before_any_proof():
    # a wrong printed form of this kind is where the symbolic attempts are slowest
    e, th = sp.symbols("e theta", positive=True)
    s2 = sp.sqrt(1 - e**2)
    form = 2 * sp.atan(s2 / (1 + e) * sp.cos(th) / (1 - e * sp.sin(th))) + e * s2 * sp.sin(th)
    with pytest.raises(V.VerificationError, match="every sampled point"):
        V.derive("culp:eq:7", form, sp.Rational(8, 7) * form, how="a misprint")
    with pytest.raises(V.VerificationError, match="no constant ratio"):
        V.derive("culp:eq:7", sp.Eq(y, form), sp.Eq(y, 2 * form), how="a misprint")
    # a result that holds on part of the sampled box only is left to the proof
    assert V._refuted_numerically(sp.sqrt((x - y) ** 2), x - y) is None
    # so is one with an unevaluated derivative of a composite form
    f, g = sp.Function("f")(x), sp.Function("g")(x)
    product_rule = f.diff(x) * g + f * g.diff(x)
    assert V._refuted_numerically(sp.Derivative(f * g, x), product_rule) is None
    V.derive("culp:eq:7", product_rule, sp.Derivative(f * g, x), how="the product rule")


def test_inequalities_are_proven_as_inequalities():
    V.derive_inequality("culp:eq:3", sp.Ge(x**2 + y**2, 2 * x * y), gap=(x - y) ** 2, how="square")
    with pytest.raises(V.VerificationError, match="do not show the gap"):
        V.derive_inequality("culp:eq:3", sp.Ge(x, y), gap=x - y, how="not shown")


def test_a_mutant_changes_the_printed_form_on_either_side():
    printed = sp.Eq(y, 2 * x)
    assert V.mutant(printed) == sp.Eq(y, sp.Rational(16, 7) * x)
    assert V.mutant(printed, side="lhs") == sp.Eq(sp.Rational(8, 7) * y, 2 * x)


def test_every_check_says_its_kind_and_every_erratum_its_origin_and_effect():
    with pytest.raises(V.VerificationError, match="kind must be one of"):
        V.check("culp:eq:6", [1.0], [1.0], rtol=1e-9, against="reference")
    with pytest.raises(V.VerificationError, match="kind must be one of"):
        V.claim("culp:sec:I.c", [True], statement="s", how="h")
    with pytest.raises(V.VerificationError, match="kind must be one of"):
        V.claim("culp:sec:I.c", [True], statement="s", how="h", kind="a hunch")
    args = dict(printed=x / y, corrected=x * y, derived=y * x, what="-", demonstration="-")
    with pytest.raises(V.VerificationError, match="origin must be one of"):
        V.erratum("culp:eq:11", effect="changed result", **args)
    with pytest.raises(V.VerificationError, match="effect must be one of"):
        V.erratum("culp:eq:11", origin="author", **args)
    with pytest.raises(V.VerificationError, match="origin must be one of"):
        V.claim_erratum(
            "culp:sec:II.b",
            printed="p",
            corrected="c",
            what="w",
            demonstration="d",
            printed_holds=[False],
            corrected_holds=[True],
            kind="construction",
        )


def test_quoted_theorem_is_recorded_with_its_source():
    x = sp.Symbol("x")
    V.transcribe("culp:eq:2", sp.Ge(x**2, 0), quoted="a textbook")
    assert V.RECORDS[-1]["quoted"] == "a textbook" and not V.RECORDS[-1]["definition"]
    with pytest.raises(V.VerificationError, match="one of a definition"):
        V.transcribe("culp:eq:2", sp.Ge(x**2, 0), quoted="a textbook", definition=True)
    with pytest.raises(V.VerificationError, match="names the source"):
        V.transcribe("culp:eq:2", sp.Ge(x**2, 0), quoted=" ")


def test_solved_for_counts_the_left_side():
    x, y = sp.symbols("x y")
    assert V.solved_for(sp.Eq(2 * y, x), y) == x / 2
    with pytest.raises(ValueError, match="not a multiple"):
        V.solved_for(sp.Eq(y**2, x), y)
