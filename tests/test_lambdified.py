"""hodolib.numerics.lambdified: closed forms evaluated over times and parameter rows."""

import numpy as np
import pytest
import sympy as sp

from hodolib.numerics.lambdified import lambdify_states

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
