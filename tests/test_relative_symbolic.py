"""Tests of hodolib.relative.symbolic: Newton's attraction from its potential, the truncation
in the separation and the numerical evaluation of closed-form solutions."""

import numpy as np
import pytest
import sympy as sp

from hodolib.relative.motion import cw_propagate
from hodolib.relative.symbolic import inverse_square_gravity, solution_function, truncated_series

x, y, z, r = sp.symbols("x y z r", positive=True)


def test_linearized_gravity_gradient():
    # The relative attraction about a target at radius r: 2 mu x / r^3, -mu y / r^3, -mu z / r^3
    R = sp.sqrt((r + x) ** 2 + y**2 + z**2)
    difference = [1 / r**2 - (r + x) / R**3, -y / R**3, -z / R**3]
    linear = [truncated_series(g, (x, y, z), 1) for g in difference]
    assert [
        sp.simplify(a - b)
        for a, b in zip(linear, [2 * x / r**3, -y / r**3, -z / r**3], strict=True)
    ] == [0, 0, 0]


def test_truncation_keeps_the_total_degree():
    expr = 1 / (1 - x - y)
    second = truncated_series(expr, (x, y), 2)
    assert sp.expand(second - (1 + x + y + (x + y) ** 2)) == 0
    # symbols not declared small are kept whole
    assert truncated_series(sp.exp(z) / (1 + x), (x,), 1) == sp.expand(sp.exp(z) * (1 - x))
    assert truncated_series(x + 1, (x,), 0) == 1


def test_truncation_error_is_of_the_next_order():
    expr = (1 + 2 * x) ** sp.Rational(-3, 2)
    f = sp.lambdify(x, expr)
    for order in (1, 2, 3):
        g = sp.lambdify(x, truncated_series(expr, (x,), order))
        errors = [abs(f(d) - g(d)) for d in (1e-3, 5e-4)]
        assert np.log2(errors[0] / errors[1]) == pytest.approx(order + 1, abs=0.02)


def test_solution_function_evaluates_the_cw_closed_form():
    # The closed form of the Clohessy-Wiltshire x(t), y(t) against the library's matrix
    x0, y0, xd0, yd0, t, n = sp.symbols("x_0 y_0 xdot_0 ydot_0 t n", real=True)
    x_t = 4 * x0 + 2 * yd0 / n + xd0 / n * sp.sin(n * t) - (3 * x0 + 2 * yd0 / n) * sp.cos(n * t)
    y_t = (
        y0
        - 2 * xd0 / n
        - (6 * n * x0 + 3 * yd0) * t
        + 2 * xd0 / n * sp.cos(n * t)
        + (6 * x0 + 4 * yd0 / n) * sp.sin(n * t)
    )
    f = solution_function([x_t, y_t], [x0, y0, xd0, yd0], t, subs={n: 1.3})
    states = np.random.default_rng(3).normal(size=(5, 4))
    times = np.linspace(-2.0, 7.0, 11)
    spatial = np.zeros((5, 6))
    spatial[:, [0, 1, 3, 4]] = states
    expected = cw_propagate(spatial, times[:, None], 1.3)[..., :2]
    out = f(times, states)
    assert out.shape == (11, 5, 2)
    assert np.allclose(out, expected, rtol=0, atol=1e-12)


def test_solution_function_broadcasts_constant_forms():
    q0, t = sp.symbols("q_0 t")
    f = solution_function([sp.Integer(3), q0, t], [q0], t)
    out = f(np.array([0.0, 1.0]), np.array([[2.0], [5.0]]))
    assert out.shape == (2, 2, 3)
    assert np.array_equal(out[..., 0], np.full((2, 2), 3.0))
    assert np.array_equal(out[..., 1], [[2.0, 5.0], [2.0, 5.0]])
    assert np.array_equal(out[..., 2], [[0.0, 0.0], [1.0, 1.0]])


def test_inverse_square_gravity_matches_kepler_acceleration():
    # The gradient of -mu/|r| at random points against -mu r / |r|^3, in the plane and in space.
    mu = sp.Symbol("mu", positive=True)
    X, Y, Z = sp.symbols("X Y Z", real=True)
    rng = np.random.default_rng(3)
    for position in ((X, Y), (X, Y, Z)):
        components, radial = inverse_square_gravity(mu, position, distance=r)
        assert sp.simplify(radial + mu / r**2) == 0
        f = sp.lambdify((mu, *position), components)
        points = rng.normal(size=(20, len(position)))
        norm = np.linalg.norm(points, axis=-1, keepdims=True)
        got = np.stack(np.broadcast_arrays(*f(2.5, *points.T)), -1)
        assert np.allclose(got, -2.5 * points / norm**3, rtol=1e-14, atol=0)
    # without a distance symbol the radial part is in the coordinates
    _, radial = inverse_square_gravity(mu, (X, Y, Z))
    assert sp.simplify(radial + mu / (X**2 + Y**2 + Z**2)) == 0


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: truncated_series(x, (x,), 1.5), "order must be an integer"),
        (lambda: truncated_series(x, (), 1), "non-empty list of sympy symbols"),
        (lambda: truncated_series(x, (x + 1,), 1), "non-empty list of sympy symbols"),
        (lambda: solution_function([x * y], [x], z), r"still contain \[y\]"),
        (lambda: inverse_square_gravity(r, (x,)), "two or three sympy symbols"),
        (lambda: inverse_square_gravity(r, (x + 1, y)), "two or three sympy symbols"),
        (lambda: solution_function([x], [x], z)(np.zeros((2, 2)), np.zeros((2, 1))), "1-D"),
        (lambda: solution_function([x], [x], z)(np.zeros(2), np.zeros((2, 3))), r"\(m, 1\)"),
        (lambda: solution_function([x], [x], z)(np.zeros(2), np.full((2, 1), np.nan)), "finite"),
    ],
)
def test_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()
