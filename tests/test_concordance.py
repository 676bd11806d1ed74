"""The concordance of the three reports: notation table, maneuver cost, hodograph difference."""

import numpy as np
import pytest

from hodolib.busemann import configuration_space as cs
from hodolib.busemann.maneuver_cost import first_order_cost, impulse_magnitude
from hodolib.busemann.metric_body import apply_impulse
from hodolib.edition.concordance import NOTATION, notation_markdown, notation_table, resolve
from hodolib.hodograph.parameters import hodograph_parameters
from hodolib.relative.hodograph_difference import relative_state_from_hodographs
from hodolib.relative.motion import inertial_to_rotating
from hodolib.twobody.conics import propagate_kepler


@pytest.mark.parametrize("row", NOTATION, ids=lambda row: row.quantity)
def test_every_library_name_of_the_notation_table_resolves(row):
    assert row.library, row.quantity
    for name in row.library:
        obj = resolve(name)
        assert obj is not None, name


def test_every_row_names_a_quantity_two_reports_share():
    for row in NOTATION:
        used = [s for s in (row.altman, row.culp, row.eades) if s.strip()]
        assert len(used) >= 2 or "difference" in row.note, row.quantity


def test_resolve_refuses_names_outside_the_library():
    with pytest.raises(ValueError, match="must start with 'hodolib.'"):
        resolve("numpy.sin")
    with pytest.raises(ValueError, match="does not name an object"):
        resolve("hodolib.twobody.conics.radius.no_field")


def test_notation_table_and_markdown_have_one_row_per_quantity():
    rows = notation_table()
    assert len(rows) == len(NOTATION) + 1
    assert all(len(r) == 6 for r in rows)
    assert notation_markdown().count("\n") == len(NOTATION) + 1


@pytest.mark.parametrize("psi", [0.0, 0.6, np.pi / 2, 2.5])
def test_impulse_magnitude_inverts_a_real_impulse(psi):
    start = cs.orbit_point_from_elements(2.4, 0.3, 0.7)
    end = apply_impulse(start, 1.1, psi, 0.05)
    s, miss = impulse_magnitude(start, end, 1.1, psi, bracket=(0.01, 0.1))
    assert s == pytest.approx(0.05, abs=1e-13)
    assert miss < 1e-12


def test_impulse_magnitude_refuses_bad_input():
    with pytest.raises(ValueError, match="low < high"):
        impulse_magnitude([0, 0, 2.0], [0, 0, 2.1], 0.0, 0.0, bracket=(1.0, 1.0))
    with pytest.raises(ValueError, match="shape"):
        impulse_magnitude([[0, 0, 2.0]], [0, 0, 2.1], 0.0, 0.0, bracket=(0.0, 1.0))


def test_first_order_cost_is_the_magnitude_to_second_order():
    start = cs.orbit_point_from_elements(2.0, 0.2, 0.0)
    dv = np.array([1e-3, 5e-4])
    errors = [
        abs(first_order_cost(start, apply_impulse(start, 0.8, 0.4, d), 0.8, 0.4) - d) for d in dv
    ]
    assert errors[0] < 1e-4
    assert np.log2(errors[0] / errors[1]) == pytest.approx(2.0, abs=0.1)


def test_first_order_cost_is_vectorised():
    start = cs.orbit_point_from_elements(2.0, 0.0, 0.0)
    psi = np.array([0.0, 1.0, 2.0])
    ends = apply_impulse(start, 0.0, psi, 1e-5)
    assert first_order_cost(start, ends, 0.0, psi) == pytest.approx(1e-5, rel=1e-3)


def test_relative_state_from_hodographs_is_the_exact_relative_motion():
    # an ellipse and the unit circle, propagated by Kepler's equation (no hodograph algebra)
    r0, v0 = np.array([1.0, 0.0]), np.array([0.02, 1.03])
    t = np.linspace(0.0, 6.0, 13)
    r, v = propagate_kepler(r0, v0, t)
    rT, vT = propagate_kepler(r0, np.array([0.0, 1.0]), t)
    hp = hodograph_parameters(r0, v0)
    nu = np.arctan2(r[:, 1], r[:, 0])
    nu_T = np.arctan2(rT[:, 1], rT[:, 0])
    got = relative_state_from_hodographs((hp.C, hp.R, hp.Psi), nu, (1.0, 0.0, 0.0), nu_T)

    def pad(x):
        return np.concatenate([x, np.zeros((len(x), 1))], axis=-1)

    want = inertial_to_rotating(pad(r), pad(v), pad(rT), pad(vT))
    assert np.abs(got - want).max() < 1e-12
    assert got.shape == (13, 6)
