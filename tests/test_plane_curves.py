"""Plane-curve geometry (hodolib.numerics.plane_curves)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hodolib.numerics.plane_curves import (
    arc_length,
    curvature,
    frenet_frame,
    osculating_circle,
    parametric_arc_length,
    sampled_derivatives,
    tangent_angle,
)


def ellipse(a, b, t):
    q = np.stack([a * np.cos(t), b * np.sin(t)], -1)
    d1 = np.stack([-a * np.sin(t), b * np.cos(t)], -1)
    return q, d1, -q


@settings(max_examples=40, deadline=None)
@given(
    a=st.floats(0.2, 5.0),
    b=st.floats(0.2, 5.0),
    t=st.floats(-10.0, 10.0),
    speed=st.floats(0.1, 10.0),
)
def test_curvature_of_an_ellipse_is_parameter_free(a, b, t, speed):
    q, d1, d2 = ellipse(a, b, t)
    expected = a * b / (a**2 * np.sin(t) ** 2 + b**2 * np.cos(t) ** 2) ** 1.5
    assert curvature(d1, d2) == pytest.approx(expected, rel=1e-12)
    # the same curve run at another constant speed: q' scales, q'' scales squared
    assert curvature(speed * d1, speed**2 * d2) == pytest.approx(expected, rel=1e-12)
    assert curvature(-d1, d2) == pytest.approx(-expected, rel=1e-12)


def test_frenet_frame_is_orthonormal_and_tangent_turns_with_curvature():
    t = np.linspace(0.0, 6.0, 400)
    q, d1, d2 = ellipse(2.0, 0.7, t)
    T, N = frenet_frame(d1)
    np.testing.assert_allclose(np.sum(T * T, -1), 1.0, rtol=1e-14)
    np.testing.assert_allclose(np.sum(T * N, -1), 0.0, atol=1e-15)
    np.testing.assert_allclose(T[:, 0] * N[:, 1] - T[:, 1] * N[:, 0], 1.0, rtol=1e-14)
    # d tau / ds = kappa
    tau = tangent_angle(d1, unwrap=True)
    s = parametric_arc_length(d1, t)
    dtau_ds = np.gradient(tau, s, edge_order=2)
    np.testing.assert_allclose(dtau_ds[5:-5], curvature(d1, d2)[5:-5], rtol=1e-3)


def test_osculating_circle_has_second_order_contact():
    t0 = 0.4
    q, d1, d2 = ellipse(2.0, 0.7, t0)
    centre, radius = osculating_circle(q, d1, d2)
    for h in (1e-2, 5e-3):
        qq, *_ = ellipse(2.0, 0.7, np.array([t0 - h, t0 + h]))
        gap = np.abs(np.linalg.norm(qq - centre, axis=-1) - radius)
        assert np.all(gap < 5 * h**3)


def test_arc_lengths():
    t = np.linspace(0.0, 2 * np.pi, 2001)
    q, d1, _ = ellipse(1.0, 1.0, t)
    assert arc_length(q)[-1] == pytest.approx(2 * np.pi, rel=1e-6)
    assert parametric_arc_length(d1, t)[-1] == pytest.approx(2 * np.pi, rel=1e-12)
    with pytest.raises(ValueError, match="strictly increasing"):
        parametric_arc_length(d1[:3], np.array([0.0, 0.0, 1.0]))


def test_sampled_derivatives_converge_at_second_order():
    errors = []
    for n in (101, 201):
        t = np.linspace(0.0, 2.0, n)
        q, d1, d2 = ellipse(2.0, 0.7, t)
        e1, e2 = sampled_derivatives(q, t)
        errors.append(np.max(np.abs(curvature(e1, e2) - curvature(d1, d2))))
    assert np.log2(errors[0] / errors[1]) > 1.8


def test_bad_inputs():
    with pytest.raises(ValueError, match="must not vanish"):
        curvature([0.0, 0.0], [1.0, 0.0])
    with pytest.raises(ValueError, match="shape"):
        frenet_frame([1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="curvature must not vanish"):
        osculating_circle([0.0, 0.0], [1.0, 0.0], [2.0, 0.0])
    with pytest.raises(ValueError, match="finite"):
        tangent_angle([np.nan, 1.0])
    with pytest.raises(ValueError, match="n >= 3"):
        sampled_derivatives([[0.0, 0.0], [1.0, 1.0]], [0.0, 1.0])


def test_involute_of_circle_and_its_pedal_is_archimedes_spiral():
    from hodolib.numerics.plane_curves import involute, pedal

    t = np.linspace(0.0, 4 * np.pi, 2001)
    q = 1.5 * np.stack([np.cos(t), np.sin(t)], -1)
    d1 = 1.5 * np.stack([-np.sin(t), np.cos(t)], -1)
    z = involute(q, d1, t)
    exact = 1.5 * np.stack([np.cos(t) + t * np.sin(t), np.sin(t) - t * np.cos(t)], -1)
    assert np.allclose(z, exact, atol=1e-9)
    # the involute's tangent is along the circle's radius, so its pedal about the centre
    # is the foot on that tangent: Archimedes' spiral of polar 1.5 t
    dz = 1.5 * np.stack([t * np.cos(t), t * np.sin(t)], -1)
    feet = pedal(z[1:], dz[1:])
    assert np.allclose(np.hypot(feet[:, 0], feet[:, 1]), 1.5 * t[1:], atol=1e-8)


def test_involute_curvature_centre_is_the_tangency_point():
    from hodolib.numerics.plane_curves import involute

    t = np.linspace(0.0, 3.0, 3001)
    q = np.stack([np.cos(t), 0.6 * np.sin(t)], -1)
    d1 = np.stack([-np.sin(t), 0.6 * np.cos(t)], -1)
    z = involute(q, d1, t)
    e1, e2 = sampled_derivatives(z, t)
    centre, _ = osculating_circle(z[100:-100], e1[100:-100], e2[100:-100])
    assert np.allclose(centre, q[100:-100], atol=1e-4)


def test_pedal_and_inversion_errors():
    from hodolib.numerics.plane_curves import invert_in_circle, pedal

    with pytest.raises(ValueError, match="must not vanish"):
        pedal([[1.0, 0.0]], [[0.0, 0.0]])
    p = np.array([[2.0, 1.0], [-0.3, 0.4]])
    assert np.allclose(invert_in_circle(invert_in_circle(p, 1.3), 1.3), p)
    with pytest.raises(ValueError, match="centre"):
        invert_in_circle([[1.0, 1.0]], 1.0, centre=(1.0, 1.0))
