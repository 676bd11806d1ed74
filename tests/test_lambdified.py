"""hodolib.numerics.lambdified: closed forms evaluated over times and parameter rows."""

import numpy as np
import pytest
import sympy as sp

from hodolib.numerics.lambdified import (
    complex_equation_sides,
    complex_value,
    equation_parts,
    half_angle_form,
    lambdify_states,
    path_integrals,
)

t, a, b = sp.symbols("t a b", real=True)


def test_shapes_and_values_against_direct_evaluation():
    f = lambdify_states([a * sp.sin(t) + b, a * b, sp.Integer(3)], t, [a, b])
    times = np.linspace(-1.0, 4.0, 7)
    rows = np.array([[1.0, 2.0], [-0.5, 0.3], [2.0, -1.0]])
    out = f(times, rows)
    assert out.shape == (7, 3, 3)
    expected = np.stack(
        [
            rows[:, 0] * np.sin(times[:, None]) + rows[:, 1],
            np.broadcast_to(rows[:, 0] * rows[:, 1], (7, 3)),
            np.full((7, 3), 3.0),
        ],
        axis=-1,
    )
    np.testing.assert_allclose(out, expected, rtol=1e-15)
    np.testing.assert_allclose(f(times[2], rows), expected[2], rtol=1e-15)
    assert f(times, rows[0]).shape == (7, 1, 3)


def test_substitutions_are_made_first():
    k = sp.Symbol("k")
    f = lambdify_states([k * t], t, [a], subs={k: 2 * a})
    np.testing.assert_allclose(f(np.array([1.0, 2.0]), [[3.0]])[..., 0], [[6.0], [12.0]])


def test_bad_input_raises():
    f = lambdify_states([a * t], t, [a, b])
    with pytest.raises(ValueError, match="rows must have 2 columns"):
        f(np.zeros(2), np.zeros((3, 3)))
    with pytest.raises(ValueError, match="t must be finite"):
        f(np.array([np.nan]), np.zeros((1, 2)))


def test_path_integrals_and_complex_equation_sides():
    t = np.linspace(0.0, 1.0, 201)
    x, y = sp.symbols("x y", real=True)
    out = path_integrals(sp.I * sp.Integral(y, x), {"y": t}, {"x": 2 * t}, t)
    assert np.isclose(out[-1], 2j / 3)
    lhs, rhs = complex_equation_sides(sp.Eq(x, sp.I * y), {"x": 1j, "y": 1.0})
    assert np.allclose(lhs, rhs)


def test_half_angle_form_makes_curvature_forms_rational():
    C, R, mu, V_r, V_nu, rho = sp.symbols("C R mu V_r V_nu rho", positive=True)
    phi, th = sp.symbols("phi theta", real=True)
    names = dict(C=C, R=R, phi=phi, V_r=V_r, V_nu=V_nu, rho=rho, theta=th, mu=mu)
    Vn = C + R * sp.cos(phi)
    a = (
        mu
        * (Vn**2 + 2 * R * sp.cos(phi) * Vn + 6 * R**2 * sp.sin(phi) ** 2)
        / (C**2 * Vn * (Vn**2 + 4 * R**2 * sp.sin(phi) ** 2) ** sp.Rational(3, 2))
    )
    b = sp.cos(th) ** 3 / rho * (1 + sp.cot(phi) * sp.tan(th) + sp.Rational(3, 2) * sp.tan(th) ** 2)
    assert sp.simplify(half_angle_form(a - b, **names)) == 0


def test_equation_parts():
    x, y = sp.symbols("x y", real=True)
    z = sp.Symbol("z")
    re, im = equation_parts(sp.Eq(z, (x + sp.I * y) * sp.exp(sp.I * x)), [z])
    assert sp.simplify(re.rhs - (x * sp.cos(x) - y * sp.sin(x))) == 0
    assert sp.simplify(im.rhs - (x * sp.sin(x) + y * sp.cos(x))) == 0


def test_complex_sides_over_cases_and_against_direct_evaluation():
    z, a = sp.symbols("z a")
    eq = sp.Eq(z, a * sp.exp(sp.I * a))
    aa = np.linspace(0.0, 3.0, 5)
    cases = [{"z": aa * np.exp(1j * aa), "a": aa}, {"z": 0.0, "a": 1.0}]
    lhs, rhs = complex_equation_sides(eq, cases)
    assert lhs.shape == rhs.shape == (6, 2)
    np.testing.assert_allclose(lhs[:5], rhs[:5], atol=1e-15)
    np.testing.assert_allclose(rhs[5], [np.cos(1.0), np.sin(1.0)])
    np.testing.assert_allclose(complex_value(eq.rhs, {"a": aa}), aa * np.exp(1j * aa))
    with pytest.raises(ValueError, match="symbol a"):
        complex_equation_sides(eq, {"z": 1j})
