"""The reference numerics: finite differences, Richardson extrapolation, observed orders,
integration of accelerations."""

import numpy as np
import pytest

from hodolib.numerics.differences import (
    central_difference,
    observed_order,
    order_part,
    richardson_weights,
    stencil_derivative,
    stencil_points,
)
from hodolib.numerics.odes import integrate_accelerations


def test_central_differences_are_fourth_order():
    x = np.linspace(0.1, 2.0, 7)
    errors = [np.abs(central_difference(np.exp, x, h) - np.exp(x)).max() for h in (0.1, 0.05)]
    assert np.log2(errors[0] / errors[1]) == pytest.approx(4, abs=0.05)
    errors2 = [
        np.abs(central_difference(np.exp, x, h, derivative=2) - np.exp(x)).max()
        for h in (0.1, 0.05)
    ]
    assert np.log2(errors2[0] / errors2[1]) == pytest.approx(4, abs=0.05)
    with pytest.raises(ValueError, match="derivative must be 1 or 2"):
        central_difference(np.exp, x, 0.1, derivative=3)


def test_richardson_recovers_each_power():
    d = np.array([1e-2, 5e-3, 2.5e-3, 1.25e-3])
    c = np.array([2.0, -3.0, 5.0, 0.5])
    values = sum(ck * d**p for ck, p in zip(c, (1, 2, 3, 4), strict=True))
    w = richardson_weights(d, [1, 2, 3, 4])
    # the d**4 part is 5e-9 of values of 2e-2: rounding of the values (1e-18) amplified by the
    # weights (about 1e3) leaves it good to about 1e-7
    assert w @ values / d[0] ** np.arange(1, 5) == pytest.approx(c, rel=1e-6)
    assert order_part(values, d, (1, 2, 3, 4), part=2) == pytest.approx(-3.0 * d[0] ** 2)
    with pytest.raises(ValueError, match="distinct"):
        richardson_weights([1.0, 1.0], [1, 2])
    with pytest.raises(ValueError, match="one of the orders"):
        order_part(values, d, (1, 2, 3, 4), part=5)


def test_observed_order_of_a_known_error():
    h = np.array([0.1, 0.05, 0.025])
    assert observed_order(h**3, h) == pytest.approx([3, 3])
    assert observed_order(np.stack([h, h**2], axis=1), h) == pytest.approx(
        np.array([[1, 2], [1, 2]])
    )
    with pytest.raises(ValueError, match="one row per scale"):
        observed_order([1.0, 0.5], [1.0, 0.5, 0.25])


def test_integrated_oscillators_match_their_solutions():
    t = np.linspace(0.0, 10.0, 21)
    omega = np.array([[1.0], [2.0], [0.5]])
    states0 = np.array([[1.0, 0.0], [0.0, 2.0], [1.0, 0.5]])
    out = integrate_accelerations(lambda _, q, qd: -(omega**2) * q, states0, t)
    q0, v0 = states0[:, :1], states0[:, 1:]
    exact = q0.T * np.cos(omega.T * t[:, None]) + (v0 / omega).T * np.sin(omega.T * t[:, None])
    assert out.shape == (21, 3, 2)
    assert np.abs(out[..., 0] - exact).max() < 1e-11
    with pytest.raises(ValueError, match="strictly monotonic"):
        integrate_accelerations(lambda _, q, qd: -q, [1.0, 0.0], [0.0, 1.0, 1.0])


def test_stencil_derivative_equals_central_difference():
    x = np.linspace(-1.0, 2.0, 7)
    # the same sums in another order: they differ by rounding, eps |f| / h**p at most
    for derivative, bound in ((1, 1e-12), (2, 1e-10)):
        once = stencil_derivative(np.exp(stencil_points(x, 1e-2)), 1e-2, derivative=derivative)
        twice = central_difference(np.exp, x, 1e-2, derivative=derivative)
        assert np.allclose(once, twice, rtol=bound, atol=0)
    with pytest.raises(ValueError, match="derivative must be 1 or 2"):
        stencil_derivative(np.zeros((5, 2)), 1e-2, derivative=3)
