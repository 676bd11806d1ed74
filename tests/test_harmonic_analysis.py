"""Trigonometric polynomials (sympy) and the harmonic analysis of sampled periodic motion."""

import numpy as np
import pytest
import sympy as sp

from hodolib.numerics.harmonic_analysis import (
    basis_coefficients,
    fourier_coefficients,
    harmonic_equations,
    harmonic_form,
    periodic_mean,
    solve_forced_oscillator,
    trigonometric_basis,
)

phi, a, b = sp.symbols("phi a b", real=True)


def test_harmonic_form_is_canonical():
    # Two forms of one trigonometric polynomial have the same harmonic form.
    one = (a * sp.sin(phi) + b * sp.cos(phi)) ** 2 * phi
    other = phi * (a**2 + b**2) / 2 + phi * (b**2 - a**2) / 2 * sp.cos(2 * phi)
    other += a * b * phi * sp.sin(2 * phi)
    assert harmonic_form(one) == harmonic_form(other)
    assert harmonic_form(one - other) == 0


def test_harmonic_equations_keep_structure_and_substitute_both_sides():
    x, y = sp.symbols("x y", real=True)
    eqs = [sp.Eq(x, sp.sin(phi) ** 2), sp.Eq(y, a)]
    out = harmonic_equations(eqs, subs={a: sp.cos(phi) ** 2})
    assert isinstance(out, list) and len(out) == 2
    assert out[0].rhs == harmonic_form(sp.sin(phi) ** 2)
    assert out[1].rhs == sp.cos(2 * phi) / 2 + sp.Rational(1, 2)
    with pytest.raises(ValueError, match="sympy Eq"):
        harmonic_equations(sp.sin(phi))


@pytest.mark.parametrize(
    "forcing",
    [
        sp.Integer(3),
        a * sp.cos(phi),  # resonant: a secular term
        sp.sin(2 * phi) + b * phi,
        a * phi * sp.sin(phi) + sp.cos(phi) ** 2,  # resonant, with phi^2 terms in f
    ],
)
def test_forced_oscillator_solves_the_equation_from_its_initial_values(forcing):
    f = solve_forced_oscillator(forcing, phi, value=a, rate=b)
    assert harmonic_form(f.diff(phi, 2) + f - forcing) == 0
    assert sp.simplify(f.subs(phi, 0) - a) == 0
    assert sp.simplify(f.diff(phi).subs(phi, 0) - b) == 0


def test_basis_coefficients_round_trip_and_reject_other_functions():
    basis = trigonometric_basis(phi)
    coefficients = sp.symbols("c0:9")
    expr = sum(c * f for c, f in zip(coefficients, basis, strict=True))
    found = basis_coefficients(expr, phi)
    assert list(found) == basis
    assert list(found.values()) == list(coefficients)
    # Products are reduced first: sin cos is half sin 2 phi.
    assert basis_coefficients(sp.sin(phi) * sp.cos(phi), phi)[sp.sin(2 * phi)] == sp.S.Half
    with pytest.raises(ValueError, match="outside the basis"):
        basis_coefficients(phi * sp.sin(2 * phi), phi)
    # A basis of one's own.
    own = basis_coefficients(a + b * sp.cos(3 * phi), phi, basis=[1, sp.cos(3 * phi)])
    assert own == {sp.S.One: a, sp.cos(3 * phi): b}
    with pytest.raises(ValueError, match="Symbol"):
        basis_coefficients(phi, 2 * phi)


def test_mean_and_fourier_coefficients_are_exact_for_resolved_harmonics():
    t = np.linspace(1.0, 1.0 + 2 * np.pi, 17)  # a period that does not start at zero
    values = np.stack([2 + np.cos(3 * (t - 1)), 0.5 * np.sin(t - 1) + np.cos(t - 1)], axis=-1)
    np.testing.assert_allclose(periodic_mean(values, t), [2.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(fourier_coefficients(values, t)[1], [1.0, 0.5], atol=1e-15)
    np.testing.assert_allclose(fourier_coefficients(values, t, 3)[0], [1.0, 0.0], atol=1e-14)
    # Any period: time in seconds over a 5400 s orbit.
    s = np.linspace(0.0, 5400.0, 65)
    a1b1 = fourier_coefficients(3 * np.cos(2 * np.pi * s / 5400.0 - 0.3), s)
    np.testing.assert_allclose(a1b1, 3 * np.array([np.cos(0.3), np.sin(0.3)]), atol=1e-14)
    # A secular part has its exact mean: the rule is exact for linear functions.
    assert periodic_mean(t - 1, t) == pytest.approx(np.pi, abs=1e-14)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: periodic_mean(np.ones(3), [0.0, 1.0]), "three or more"),
        (lambda: periodic_mean(np.ones(3), [0.0, 1.0, 1.5]), "equally spaced"),
        (lambda: periodic_mean(np.ones(4), [0.0, 1.0, 2.0]), "one row per angle"),
        (lambda: periodic_mean(np.ones(3), [0.0, -1.0, -2.0]), "period"),
        (lambda: fourier_coefficients(np.ones(3), [0.0, 1.0, 2.0], 1.5), "integer"),
        (lambda: periodic_mean([1.0, np.nan, 1.0], [0.0, 1.0, 2.0]), "values"),
    ],
)
def test_bad_samples_raise(call, message):
    with pytest.raises(ValueError, match=message):
        call()
