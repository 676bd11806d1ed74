"""Objects ejected from the target: the linear solution, its traces, and their measures."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import sympy as sp  # noqa: E402

from hodolib.edition.figure_layout import layout_problems, layout_report  # noqa: E402
from hodolib.edition.trace_figures import (  # noqa: E402
    draw_exact_trace,
    draw_trace,
    label_pending,
)
from hodolib.numerics.lambdified import lambdify_states  # noqa: E402
from hodolib.relative import ejection as ej  # noqa: E402
from hodolib.relative import motion as rm  # noqa: E402

PHI = sp.Symbol("phi", real=True)
INITIAL = sp.symbols("x0 y0 z0 u0 v0 w0", real=True)
STATE = sp.symbols("x y z u v w", real=True)


@pytest.fixture(scope="module")
def solution():
    return ej.linear_solution(PHI, INITIAL, STATE)


def test_linear_solution_matches_cw_propagation(solution):
    f = lambdify_states([solution[s] for s in STATE], PHI, INITIAL)
    states = np.random.default_rng(3).normal(size=(5, 6))
    t = np.linspace(0, 7, 13)
    np.testing.assert_allclose(f(t, states), rm.cw_propagate(states, t[:, None], 1.0), atol=1e-12)


def test_linear_solution_satisfies_its_initial_values(solution):
    at0 = [solution[s].subs(PHI, 0) for s in STATE]
    assert [sp.simplify(a - b) for a, b in zip(at0, INITIAL, strict=True)] == [0] * 6


def test_traces_of_a_radial_impulse(solution):
    sol = ej.launch_solution(solution, INITIAL, [INITIAL[3]])
    x, y, _, u, v, _ = STATE
    a = INITIAL[3]
    ellipse = ej.ellipse_trace(sol, x, y, PHI)
    assert sp.simplify(ellipse - ((x / a) ** 2 + ((y + 2 * a) / (2 * a)) ** 2)) == 0
    sol4 = ej.launch_solution(solution, INITIAL, [INITIAL[3], INITIAL[5]])
    line = ej.line_trace(sol4, x, STATE[2], PHI, "sin")
    assert sp.simplify(line - a / INITIAL[5] * STATE[2]) == 0
    line = ej.line_trace(sol4, u, STATE[5], PHI, "cos")
    assert sp.simplify(line - a / INITIAL[5] * STATE[5]) == 0
    assert v in sol


def test_trace_errors_are_named(solution):
    with pytest.raises(ValueError, match="trig must be"):
        ej.line_trace(solution, STATE[0], STATE[2], PHI, "tan")
    with pytest.raises(ValueError, match="keys of the solution"):
        ej.ellipse_trace(solution, STATE[0], PHI, PHI)
    with pytest.raises(ValueError, match="nonzero must be initial values"):
        ej.launch_solution(solution, INITIAL, [PHI])
    with pytest.raises(ValueError, match="initial must hold 6"):
        ej.linear_solution(PHI, INITIAL[:5], STATE)


def test_state_expressions_fill_missing_columns():
    lines = [sp.Eq(STATE[0], PHI), sp.Eq(STATE[4], 2 * PHI)]
    assert ej.state_expressions(lines, [0, 4]) == [PHI, 0, 0, 0, 2 * PHI, 0]
    with pytest.raises(ValueError, match="one column per line"):
        ej.state_expressions(lines, [0])


def test_linear_errors_are_first_order_and_a_wrong_form_is_not(solution):
    phi = np.linspace(0, 2 * np.pi, 21)
    deltas = np.array([1e-4, 5e-5])
    launch = np.array([[0, 0, 0, 1.0, 1.0, 1.0]])
    exact = ej.scaled_exact_states(launch, phi, deltas)
    f = lambdify_states([solution[s] for s in STATE], PHI, INITIAL)
    err = ej.linear_errors(f, launch, exact, phi, slice(0, 6))
    assert err.shape == (2, 6, 21, 1)
    # halving the separation halves the error: no part of order zero
    ratio = np.abs(err[0]).max() / np.abs(err[1]).max()
    assert abs(ratio - 2) < 0.01
    wrong = lambdify_states([1.01 * solution[s] for s in STATE], PHI, INITIAL)
    assert np.abs(ej.linear_errors(wrong, launch, exact, phi, slice(0, 6))).max() > 1e-3


def test_trace_residuals_vanish_with_the_separation(solution):
    phi = np.linspace(0, 2 * np.pi, 17)
    deltas = np.array([1e-4, 5e-5])
    launch = np.array([0, 0, 0, 1.0, 0, 0])
    exact = ej.scaled_exact_states(launch, phi, deltas)[:, :, 0]
    x, y = STATE[:2]
    a = INITIAL[3]
    residual = (x / a) ** 2 + ((y + 2 * a) / (2 * a)) ** 2 - 1
    r = ej.trace_residuals(residual, PHI, STATE, INITIAL, phi, exact, launch)
    assert r.shape == (2, 1, 17)
    assert abs(np.abs(r[0]).max() / np.abs(r[1]).max() - 2) < 0.01
    with pytest.raises(ValueError, match="exact must have shape"):
        ej.trace_residuals(residual, PHI, STATE, INITIAL, phi[:-1], exact, launch)


def test_scaled_exact_states_rejects_bad_scales():
    with pytest.raises(ValueError, match="scales must be > 0"):
        ej.scaled_exact_states(np.zeros(6), [0.0, 1.0], [1e-4, -1e-4])


def test_return_distance():
    impulses = np.array([[0.3, 0.0, -0.2], [0.0, 0.5, 0.0], [1.0, -1.0, 1.0]])
    d = ej.return_distance(impulses, revolutions=2)
    np.testing.assert_allclose(d, [0.0, 12 * np.pi * 0.5, 12 * np.pi], atol=1e-12)
    with pytest.raises(ValueError, match="revolutions must be a whole number"):
        ej.return_distance(impulses, revolutions=1.5)


def test_draw_trace_and_exact_trace_lay_out_cleanly():
    def f(t, s):
        t = np.atleast_1d(t)
        return np.stack([np.sin(t), -2 * (1 - np.cos(t))] + [0 * t] * 4, -1)[:, None]

    fig, ax = plt.subplots(layout="constrained")
    pending = []
    s = draw_trace(ax, f, np.zeros(6), 1, 0, pending=pending, color="C0")
    exact = draw_exact_trace(ax, [0, 0, 0, 1, 0, 0], 1, 0, phi=np.linspace(0, 2 * np.pi, 50))
    assert s.shape == (721, 6) and exact.shape == (50, 6)
    assert len(pending) == 1
    texts = label_pending(pending)
    assert pending == [] and texts[0][0].get_text() == "0, 2π"
    assert layout_problems(layout_report(fig), equal_aspect=True) == []
    with pytest.raises(ValueError, match="u must be a state column"):
        draw_trace(ax, f, np.zeros(6), -1, 0, pending=pending)
    plt.close(fig)
