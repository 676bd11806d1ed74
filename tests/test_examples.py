"""The worked-example command: its JSON, and agreement with the construction step by step."""

import json
import subprocess
import sys

import numpy as np
import pytest

from hodolib import examples
from hodolib.busemann import multiple_impulse as mi

SAMPLE = "culp:example:sample-maneuver"

#: The one printed value of III.b that no computation reproduces: e at d (eq. (63)), .920
#: printed, .922 by every scheme (the erratum shown in the chapter III.b).
ERRATA = {"e_d": 0.922}


@pytest.fixture(scope="module")
def output():
    run = subprocess.run(
        [sys.executable, "-m", "hodolib.examples", SAMPLE],
        capture_output=True,
        text=True,
        check=True,
        timeout=120,
    )
    return json.loads(run.stdout)


def test_structure(output):
    assert set(output) == {"computed", "printed", "difference", "tolerance"}
    keys = set(examples.SAMPLE_MANEUVER_PRINTED)
    assert set(output["printed"]) == keys
    for scheme in ("euler", "exact"):
        assert set(output["computed"][scheme]) == keys
        for k in keys:
            diff = output["computed"][scheme][k] - output["printed"][k]
            assert output["difference"][scheme][k] == pytest.approx(diff, abs=1e-12)
    assert set(output["tolerance"]["value"]) == keys
    assert "half a unit" in output["tolerance"]["reason"]


def test_printed_values_are_the_report_numbers(output):
    # (56), (61), (71) and (74) as they stand in the OCR of III.b.
    assert output["printed"]["delta_u_1"] == 0.437
    assert output["printed"]["psi_2"] == 172.0
    assert output["printed"]["delta_u_ac"] == 0.571
    assert output["printed"]["delta_beta_12c"] == 87.5


def test_euler_reproduces_the_printed_numbers_within_tolerance(output):
    tol = output["tolerance"]["value"]
    for k, printed in output["printed"].items():
        euler = output["computed"]["euler"][k]
        if k in ERRATA:
            assert abs(euler - printed) > tol[k]
            assert euler == pytest.approx(ERRATA[k], abs=0.0005 + tol[k])
        else:
            assert abs(euler - printed) <= tol[k], k


def test_json_matches_the_construction_step_by_step(output):
    """The chapter's route: follow_impulse and bitangent_partner called one by one."""
    for method in ("exact", "euler"):
        got = output["computed"][method]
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


def test_list_and_unknown_id():
    run = subprocess.run(
        [sys.executable, "-m", "hodolib.examples", "--list"], capture_output=True, text=True
    )
    assert run.returncode == 0 and SAMPLE in run.stdout.split()
    bad = subprocess.run(
        [sys.executable, "-m", "hodolib.examples", "culp:example:none"],
        capture_output=True,
        text=True,
    )
    assert bad.returncode == 2
    assert "no worked example 'culp:example:none'" in bad.stderr
    with pytest.raises(ValueError, match="no worked example"):
        examples.example("culp:eq:4")
