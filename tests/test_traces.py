"""hodolib.numerics.traces: the geometry of sampled traces, by least squares."""

import numpy as np
import pytest

from hodolib.numerics import traces


def test_trace_ellipse_of_a_rotated_drifting_ellipse():
    phi = np.linspace(0.0, 4 * np.pi, 801)
    a, b, angle = 3.0, 1.0, np.radians(30.0)
    u0, v0 = a * np.cos(phi), b * np.sin(phi)
    u = 1.0 + 0.5 * phi + np.cos(angle) * u0 - np.sin(angle) * v0
    v = -2.0 - 0.25 * phi**2 + np.sin(angle) * u0 + np.cos(angle) * v0
    e = traces.trace_ellipse(phi, u, v)
    assert (e["centre_u"], e["centre_v"]) == (pytest.approx(1.0), pytest.approx(-2.0))
    assert (e["semi_major"], e["semi_minor"]) == (pytest.approx(3.0), pytest.approx(1.0))
    assert e["major_axis_angle_deg"] == pytest.approx(30.0)
    assert (e["drift_u"], e["acceleration_v"]) == (pytest.approx(0.5), pytest.approx(-0.5))
    assert e["eccentricity"] == pytest.approx(np.sqrt(8.0) / 3.0)


def test_traces_reject_bad_input():
    with pytest.raises(ValueError, match="values must have shape"):
        traces.secular_decomposition(np.linspace(0, 1, 6), np.zeros(5))
    with pytest.raises(ValueError, match="phi must be finite"):
        traces.secular_decomposition([0, 1, 2, 3, np.nan], np.zeros(5))
    with pytest.raises(ValueError, match="u must not vanish"):
        traces.line_through_origin(np.zeros(3), np.ones(3))


def test_periodic_part_removes_only_the_drift():
    phi = np.linspace(0.0, 4 * np.pi, 201)
    values = np.stack([1.5 - 0.3 * phi + 0.2 * phi**2 + np.cos(phi), -np.sin(phi) + 0 * phi], -1)
    np.testing.assert_allclose(
        traces.periodic_part(phi, values),
        np.stack([1.5 + np.cos(phi), -np.sin(phi)], -1),
        atol=1e-12,
    )
