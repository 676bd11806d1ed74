"""The worked examples: the registry, the command line and its JSON, and each kind of example
against an independent route to the same numbers."""

import json
import subprocess
import sys

import numpy as np
import pytest

from hodolib import examples
from hodolib.busemann import multiple_impulse as mi
from hodolib.busemann import orbit_variation as ov
from hodolib.edition.ledger import catalogue_item
from hodolib.examples import eades_table, registry

SAMPLE = "culp:example:sample-maneuver"
KEYS = {"id", "description", "line", "computed", "printed", "difference", "tolerance"}
KEYS |= {"within_tolerance", "errata"}


def run(*args):
    return subprocess.run(
        [sys.executable, "-m", "hodolib.examples", *args],
        capture_output=True,
        text=True,
        timeout=300,
    )


@pytest.fixture(scope="module")
def outputs():
    return {key: examples.example(key) for key in examples.EXAMPLES}


def test_every_example_is_a_catalogue_item_with_a_description_and_a_line():
    assert len(examples.EXAMPLES) == 5 + 7 + 15 + 6 + 1 + 9 + 3
    for key, ex in examples.EXAMPLES.items():
        assert catalogue_item(key)["kind"] == "example"
        assert ex.id == key and ex.description.strip() and "\n" not in ex.description
        assert ex.line > 0


def test_list_prints_one_line_of_description_per_example():
    out = run("--list")
    assert out.returncode == 0
    lines = out.stdout.splitlines()
    assert len(lines) == len(examples.EXAMPLES)
    for line, key in zip(lines, sorted(examples.EXAMPLES), strict=True):
        name, description = line.split(maxsplit=1)
        assert name == key and description == examples.EXAMPLES[key].description


def test_help_says_what_the_json_holds():
    out = run("--help")
    assert out.returncode == 0
    for key in KEYS:
        assert f"  {key}" in out.stdout, key


def test_one_id_prints_its_json():
    out = run("eades:example:III.4-ex-IV")
    assert out.returncode == 0
    data = json.loads(out.stdout)
    assert data["id"] == "eades:example:III.4-ex-IV" and set(data) >= KEYS
    two = json.loads(run("eades:example:III.4-ex-I", "eades:example:V.5.2-tau-xi").stdout)
    assert [d["id"] for d in two] == ["eades:example:III.4-ex-I", "eades:example:V.5.2-tau-xi"]


def test_a_bad_id_suggests_the_closest():
    bad = run("eades:example:table-III.1-case-2")
    assert bad.returncode == 2
    assert "no worked example 'eades:example:table-III.1-case-2'" in bad.stderr
    assert "eades:example:table-III.1-case-02" in bad.stderr
    with pytest.raises(ValueError, match="did you mean culp:example:sample-maneuver"):
        examples.example("culp:example:sample-manoeuvre")
    with pytest.raises(ValueError, match="--list"):
        examples.example("culp:eq:4")
    assert run().returncode == 2


def test_every_output_has_one_form(outputs):
    for key, out in outputs.items():
        assert set(out) >= KEYS and out["id"] == key, key
        printed = set(out["printed"])
        assert set(out["tolerance"]["value"]) == printed == set(out["within_tolerance"])
        assert out["tolerance"]["reason"].strip()
        assert set(out["errata"]) <= printed
        values = out["computed"][out["compared"]] if "compared" in out else out["computed"]
        diff = out["difference"][out["compared"]] if "compared" in out else out["difference"]
        for k in printed:
            assert diff[k] == pytest.approx(values[k] - out["printed"][k], abs=1e-12)
            within = abs(diff[k]) <= out["tolerance"]["value"][k]
            assert out["within_tolerance"][k] == within
            # every difference beyond its tolerance is named
            assert within or k in out["errata"], (key, k)
        json.dumps(out)


def test_comparison_refuses_an_unexplained_difference():
    args = (SAMPLE, {"x": 1.1}, {"x": 1.0}, {"x": 0.01}, "a reason")
    with pytest.raises(ValueError, match="no erratum names it"):
        registry.comparison(*args)
    out = registry.comparison(*args, errata={"x": "a known erratum"})
    assert out["within_tolerance"] == {"x": False}
    with pytest.raises(ValueError, match="needs a computed value and a tolerance"):
        registry.comparison(SAMPLE, {}, {"x": 1.0}, {"x": 0.1}, "r")
    with pytest.raises(ValueError, match="not a printed value"):
        registry.comparison(SAMPLE, {"x": 1.0}, {"x": 1.0}, {"x": 0.1}, "r", errata={"y": "e"})


# -- Culp III.b -----------------------------------------------------------------------------


def test_culp_printed_values_are_the_report_numbers():
    p = examples.SAMPLE_MANEUVER_PRINTED
    # (56), (61), (63), (71) and (74) as they stand in the OCR of III.b.
    assert (p["delta_u_1"].value, p["psi_2"].value, p["e_d"].value) == (0.437, 172.0, 0.920)
    assert (p["delta_u_ac"].value, p["delta_beta_12c"].value) == (0.571, 87.5)
    assert p["e_d"].equation == "63" and p["e_d"].line == 882


def test_culp_every_printed_number_is_within_its_tolerance(outputs):
    out = outputs[SAMPLE]
    assert out["compared"] == "euler" and all(out["within_tolerance"].values())
    assert not out["errata"]


def test_culp_orbit_d_from_the_printed_inputs_reproduces_63_and_64():
    out = examples.orbit_d_from_printed_inputs()
    exact = out["computed"]["exact"]
    assert exact["e_d"] == pytest.approx(0.9192, abs=5e-5)
    assert exact["ell_d"] == pytest.approx(1.3439, abs=5e-5)
    assert exact["theta_2d"] == pytest.approx(-172.98, abs=5e-3)
    # Independently: the finite impulse from the printed b, corner and magnitude.
    direct = ov.impulse_exact(0.523, 2.0, np.radians(-138.0), np.radians(172.0), 0.450)
    assert exact["e_d"] == pytest.approx(float(direct.e), abs=1e-12)
    assert all(out["within_tolerance"].values())
    # The rounding of the printed inputs, not the print's own, is what the tolerance needs.
    assert abs(exact["e_d"] - 0.920) > 0.0005
    assert out["propagated_rounding"]["e_d"] > abs(exact["e_d"] - 0.920)


def test_culp_json_matches_the_construction_step_by_step():
    data = json.loads(run(SAMPLE).stdout)
    for method in ("exact", "euler"):
        got = data["computed"][method]
        one = mi.follow_impulse(0.6, 1.0, np.radians(150.0), np.radians(10.0), method=method)
        corner = mi.bitangent_partner(one.e[-1], one.theta[-1], one.psi_star, one.end)
        two = mi.follow_impulse(
            one.e[-1],
            one.ell[-1],
            corner.theta,
            corner.psi_star,
            beta0=one.beta[-1],
            method=method,
            start=1e-3,
        )
        assert got["delta_u_1"] == pytest.approx(one.u[-1], abs=1e-9)
        assert got["ell_b"] == pytest.approx(one.ell[-1], abs=1e-9)
        assert got["theta_2b"] == pytest.approx(np.degrees(corner.theta), abs=1e-7)
        assert got["delta_u_2d"] == pytest.approx(two.u[-1], abs=1e-9)
        assert got["e_d"] == pytest.approx(two.e[-1], abs=1e-9)


# -- Eades III.4 ----------------------------------------------------------------------------


def test_ejected_examples_measure_the_printed_geometry(outputs):
    for key in eades_impulse_ids():
        out = outputs[key]
        for k, d in out["difference"].items():
            if k not in out["errata"]:
                assert abs(d) < 1e-11, (key, k, d)
    assert outputs["eades:example:III.4-ex-II"]["computed"]["eta_sign_change_phi"] == (
        pytest.approx(1.2757, abs=1e-4)
    )
    vi = outputs["eades:example:III.4-ex-VI"]
    assert vi["computed"]["xi_at_3pi_2"] == pytest.approx(-1.0) and "xi_at_3pi_2" in vi["errata"]


def eades_impulse_ids():
    return [k for k in examples.EXAMPLES if k.startswith("eades:example:III.4-ex-")]


def test_numerical_check_error_is_first_order(outputs):
    c = outputs["eades:example:III.4-ex-III-numerical-check"]["computed"]
    assert c["observed_order_1"] == pytest.approx(1.0, abs=0.01)
    assert c["observed_order_2"] == pytest.approx(1.0, abs=0.01)
    assert 0.1 < c["relative_position_error"] / c["largest_separation"] < 10


# -- Eades Table III.1 ----------------------------------------------------------------------


def test_table_text_parses_to_the_printed_rows():
    assert eades_table.printed_number("156 3/4") == 156.75
    assert eades_table.printed_number("+3.048e-4") == 3.048e-4
    assert eades_table.half_unit("2.377") == pytest.approx(5e-4)
    assert eades_table.half_unit("78 2/3") == pytest.approx(1 / 6)
    row = eades_table.printed_row(15)
    assert (row["delta_y_dot"], row["t_star"], row["transfer_arc_deg"]) == (1.219, 171.0, 11.0)
    with pytest.raises(ValueError, match="case must be an integer in 1..15"):
        eades_table.printed_row(16)


def test_table_rows_fit_their_positions_and_name_the_inconsistent_entry(outputs):
    table = eades_table.table_iii_1()
    assert 6800 < table["r_T"] < 6900
    fitted = {2: 78.40, 6: 157.34, 11: 81.15}
    for case in range(1, 16):
        out = outputs[f"eades:example:table-III.1-case-{case:02d}"]
        row = table["rows_fitted_t_star"][case - 1]
        # One t* reproduces both printed coordinates, far inside the rounding of t*.
        assert row["position_residual"] < 1e-4
        if case in fitted:
            assert out["computed"]["t_star"] == pytest.approx(fitted[case], abs=0.01)
            assert not out["within_tolerance"]["t_star"] and "t_star" in out["errata"]
            # At that t* the arc and the printed percentages come out again.
            assert out["within_tolerance"]["transfer_arc_deg"]
            assert out["within_tolerance"]["error_x_percent"]
            assert out["within_tolerance"]["error_y_percent"]
        else:
            assert out["within_tolerance"]["t_star"], case
    assert set(outputs["eades:example:table-III.1-case-14"]["errata"]) == {
        "delta_x_dot",
        "error_x_percent",
    }
    assert "delta_y_dot" in outputs["eades:example:table-III.1-case-15"]["errata"]


def test_table_case_15_x_column_is_an_eleven_degree_transfer():
    # Row 15's delta x dot_0* is that of an 11.2 deg transfer (the printed arc is 11 deg);
    # its 3.2 % is that difference over the x speed of the row's own 10 deg transfer.
    table = eades_table.table_iii_1()
    t = eades_table.t_star_for(15, "delta_x_dot", -39.014)
    row = eades_table.recompute_row(table["r_T"], 0.2, t)
    assert row["delta_x_dot"] == pytest.approx(-39.014, abs=1e-6)
    assert abs(row["transfer_arc_deg"] - 11.0) < 0.5
    ten = table["rows_fitted_t_star"][14]
    assert ten["transfer_arc_deg"] == pytest.approx(10.0, abs=0.01)
    assert 100 * 39.014 / abs(ten["x_dot_exact"]) == pytest.approx(3.2, abs=0.01)


# -- Eades V.5 ------------------------------------------------------------------------------


def test_thrust_examples(outputs):
    xe = outputs["eades:example:V.5.4-tau-xi-eta"]
    assert xe["difference"]["eta_drift"] == pytest.approx(-3.0, abs=1e-9)
    assert "open question" in xe["errata"]["eta_drift"]
    allt = outputs["eades:example:V.5.7-tau-all"]
    assert allt["computed"]["axis_ratio"] == pytest.approx((3 + np.sqrt(5)) / 2, abs=1e-9)
    assert round(allt["computed"]["major_axis_angle_deg"], 2) == 13.28
    assert set(allt["errata"]) == {"major_axis_angle_deg", "axis_ratio", "v10_residual"}
