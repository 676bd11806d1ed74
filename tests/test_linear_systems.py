"""Forced response of a linear system to a constant input (Van Loan's method)."""

import numpy as np
import pytest

from hodolib.numerics.linear_systems import constant_input_response
from hodolib.relative.thrusting import thrust_response_matrix


def test_oscillator_response_is_the_closed_form():
    # x'' + w^2 x = u from rest: x = u (1 - cos w t) / w^2, x' = u sin(w t) / w.
    w = 1.7
    t = np.linspace(-3.0, 10.0, 27)
    gamma = constant_input_response([[0.0, 1.0], [-(w**2), 0.0]], [[0.0], [1.0]], t)
    assert gamma.shape == (27, 2, 1)
    np.testing.assert_allclose(gamma[:, 0, 0], (1 - np.cos(w * t)) / w**2, atol=1e-13)
    np.testing.assert_allclose(gamma[:, 1, 0], np.sin(w * t) / w, atol=1e-13)


def test_thrusting_relative_motion_matches_the_closed_form_of_eq_d11():
    n = 1.1e-3
    a = np.zeros((6, 6))
    a[:3, 3:] = np.eye(3)
    a[3, 0], a[3, 4], a[4, 3], a[5, 2] = 3 * n**2, 2 * n, -2 * n, -(n**2)
    b = np.vstack([np.zeros((3, 3)), np.eye(3)])
    t = np.linspace(0.0, 4 * np.pi / n, 9).reshape(3, 3)
    gamma = constant_input_response(a, b, t)
    expected = thrust_response_matrix(n, t)
    np.testing.assert_allclose(gamma, expected, rtol=0, atol=1e-9 * np.abs(expected).max())


@pytest.mark.parametrize(
    "system, inputs, message",
    [
        (np.zeros((2, 3)), np.zeros((2, 1)), "square"),
        (np.zeros((2, 2)), np.zeros(2), "inputs"),
        (np.full((2, 2), np.inf), np.zeros((2, 1)), "system"),
    ],
)
def test_bad_matrices_raise(system, inputs, message):
    with pytest.raises(ValueError, match=message):
        constant_input_response(system, inputs, 1.0)
