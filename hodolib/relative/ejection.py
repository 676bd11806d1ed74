"""Objects ejected from a target on a circular orbit: their linear motion and its traces.

Eades's Chapter III follows a particle given an impulse at the target. Its state equations
are special cases of the dimensionless linear solution (the target's angle φ_T as time,
lengths over r_T); its traces, the trajectory and the hodograph, follow by eliminating
φ_T between two state equations. This module holds that algebra, and the numerical
measures that compare a linear form with the exact motion of both particles:

- :func:`linear_solution` -- the dimensionless linear equations solved by ``dsolve``;
- :func:`launch_solution`, :func:`state_expressions` -- special cases, as full states;
- :func:`ellipse_trace`, :func:`line_trace` -- φ_T eliminated between two state equations;
- :func:`scaled_exact_states` -- the exact motion at several separations, in unit units;
- :func:`linear_errors`, :func:`trace_residuals` -- a linear form against that motion;
- :func:`return_distance` -- how far an ejected object is from the target a revolution on.
"""

import numpy as np
import sympy as sp

from hodolib.relative import intercept as ic
from hodolib.relative import thrusting as th
from hodolib.twobody.validation import finite

__all__ = [
    "ellipse_trace",
    "launch_solution",
    "line_trace",
    "linear_errors",
    "linear_solution",
    "return_distance",
    "scaled_exact_states",
    "state_expressions",
    "trace_residuals",
]


def _six(name, symbols):
    symbols = tuple(symbols)
    if len(symbols) != 6:
        raise ValueError(
            f"{name} must hold 6 symbols (xi, eta, zeta and rates); got {len(symbols)}"
        )
    return symbols


def linear_solution(phi, initial, state):
    """The dimensionless linear relative motion from a general initial state, by ``dsolve``.

    The equations are (A.17) of Eades divided by r_T φ̇_T²: ξ'' − 2η' − 3ξ = 0,
    η'' + 2ξ' = 0, ζ'' + ζ = 0, primes meaning d/dφ_T.

    Parameters
    ----------
    phi : sympy.Symbol
        The target's angle φ_T (the dimensionless time).
    initial : sequence of 6 sympy.Symbol
        ξ₀, η₀, ζ₀, ξ'₀, η'₀, ζ'₀.
    state : sequence of 6 sympy.Symbol
        ξ, η, ζ, ξ', η', ζ': the keys of the result.

    Returns
    -------
    dict
        Each state symbol mapped to its expanded expression in ``phi`` and ``initial``.

    Examples
    --------
    >>> phi = sp.Symbol("phi", real=True)
    >>> initial = sp.symbols("x0 y0 z0 u0 v0 w0", real=True)
    >>> state = sp.symbols("x y z u v w", real=True)
    >>> sol = linear_solution(phi, initial, state)
    >>> sp.simplify(sol[state[1]].coeff(phi, 1).subs(sp.sin(phi), 0))
    -3*v0 - 6*x0
    >>> linear_solution(phi, initial[:3], state)
    Traceback (most recent call last):
    ...
    ValueError: initial must hold 6 symbols (xi, eta, zeta and rates); got 3
    """
    xi_0, eta_0, zeta_0, xip_0, etap_0, zetap_0 = _six("initial", initial)
    state = _six("state", state)
    X, Y, Z = (sp.Function(name) for name in ("X", "Y", "Z"))
    in_plane = sp.dsolve(
        [
            sp.Eq(X(phi).diff(phi, 2) - 2 * Y(phi).diff(phi) - 3 * X(phi), 0),
            sp.Eq(Y(phi).diff(phi, 2) + 2 * X(phi).diff(phi), 0),
        ],
        [X(phi), Y(phi)],
        ics={
            X(0): xi_0,
            Y(0): eta_0,
            X(phi).diff(phi).subs(phi, 0): xip_0,
            Y(phi).diff(phi).subs(phi, 0): etap_0,
        },
    )
    out_of_plane = sp.dsolve(
        sp.Eq(Z(phi).diff(phi, 2) + Z(phi), 0),
        Z(phi),
        ics={Z(0): zeta_0, Z(phi).diff(phi).subs(phi, 0): zetap_0},
    )
    positions = [sp.expand(in_plane[0].rhs), sp.expand(in_plane[1].rhs)]
    positions.append(sp.expand(out_of_plane.rhs))
    rates = [sp.expand(p.diff(phi)) for p in positions]
    return dict(zip(state, positions + rates, strict=True))


def launch_solution(solution, initial, nonzero):
    """A solution with every initial value but the given ones set to zero.

    Parameters
    ----------
    solution : dict
        State symbol to expression, as from :func:`linear_solution`.
    initial : sequence of sympy.Symbol
        All the initial values.
    nonzero : iterable of sympy.Symbol
        The initial values kept as symbols (an example's impulse components); each must be
        one of ``initial``.

    Returns
    -------
    dict
        The same keys, expressions expanded.

    Examples
    --------
    >>> a, b, t = sp.symbols("a b t")
    >>> launch_solution({a: a + b * sp.sin(t)}, [a, b], [b])
    {a: b*sin(t)}
    >>> launch_solution({a: a}, [a, b], [t])
    Traceback (most recent call last):
    ...
    ValueError: nonzero must be initial values (a, b); got t
    """
    initial = list(initial)
    nonzero = list(nonzero)
    stray = [s for s in nonzero if s not in initial]
    if stray:
        names = ", ".join(map(str, initial))
        raise ValueError(
            f"nonzero must be initial values ({names}); got {', '.join(map(str, stray))}"
        )
    zeros = {s: 0 for s in initial if s not in nonzero}
    return {s: sp.expand(e.subs(zeros)) for s, e in solution.items()}


def state_expressions(lines, columns, width=6):
    """The right sides of state equations as a full state, zero in the columns not given.

    Parameters
    ----------
    lines : sequence of sympy.Eq
        State equations, one per entry of ``columns``.
    columns : sequence of int
        The state column (0 to ``width - 1``) of each line.
    width : int
        The length of the full state.

    Returns
    -------
    list of sympy expressions, length ``width``

    Examples
    --------
    >>> x, u, t = sp.symbols("x u t")
    >>> state_expressions([sp.Eq(x, sp.sin(t)), sp.Eq(u, sp.cos(t))], [0, 3])
    [sin(t), 0, 0, cos(t), 0, 0]
    >>> state_expressions([sp.Eq(x, t)], [6])
    Traceback (most recent call last):
    ...
    ValueError: columns must lie in 0..5; got [6]
    """
    lines, columns = list(lines), [int(c) for c in columns]
    if len(lines) != len(columns):
        raise ValueError(f"one column per line: got {len(lines)} lines, {len(columns)} columns")
    if any(not 0 <= c < width for c in columns):
        raise ValueError(f"columns must lie in 0..{width - 1}; got {columns}")
    exprs = {c: line.rhs for c, line in zip(columns, lines, strict=True)}
    return [exprs.get(c, sp.Integer(0)) for c in range(width)]


def _in_trig(expr, phi, S, C):
    return sp.expand(expr).subs({sp.sin(phi): S, sp.cos(phi): C})


def ellipse_trace(solution, u, v, phi):
    """The trace of two state functions, sin φ_T and cos φ_T eliminated: sin² + cos² in u, v.

    The two state equations u = u(φ_T), v = v(φ_T) are solved for sin φ_T and cos φ_T
    (they must be linear in them, with no secular term); the trace is then the returned
    expression equal to one.

    Parameters
    ----------
    solution : dict
        State symbol to expression, as from :func:`launch_solution`.
    u, v : sympy.Symbol
        Two keys of ``solution``.
    phi : sympy.Symbol
        φ_T.

    Returns
    -------
    sympy expression
        sin² φ_T + cos² φ_T written in ``u``, ``v`` and the initial values.

    Examples
    --------
    >>> x, y, a, t = sp.symbols("x y a t")
    >>> ellipse_trace({x: a * sp.sin(t), y: 2 * a * sp.cos(t)}, x, y, t)
    x**2/a**2 + y**2/(4*a**2)
    >>> ellipse_trace({x: a * sp.sin(t)}, x, t, t)
    Traceback (most recent call last):
    ...
    ValueError: u and v must be keys of the solution; got x, t
    """
    if u not in solution or v not in solution:
        raise ValueError(f"u and v must be keys of the solution; got {u}, {v}")
    S, C = sp.Dummy("S", real=True), sp.Dummy("C", real=True)
    found = sp.solve(
        [sp.Eq(u, _in_trig(solution[u], phi, S, C)), sp.Eq(v, _in_trig(solution[v], phi, S, C))],
        [S, C],
        dict=True,
    )
    if not found:
        raise ValueError(f"sin and cos of {phi} cannot be solved from the {u} and {v} lines")
    return sp.expand(found[0][S] ** 2 + found[0][C] ** 2)


def line_trace(solution, u, v, phi, trig):
    """u as a function of v, the one trigonometric function both share eliminated.

    Parameters
    ----------
    solution : dict
        State symbol to expression.
    u, v : sympy.Symbol
        Two keys of ``solution``; ``v``'s line must be linear in ``trig``.
    phi : sympy.Symbol
        φ_T.
    trig : {"sin", "cos"}
        The function of φ_T eliminated.

    Returns
    -------
    sympy expression
        u in terms of ``v``, the initial values and any secular ``phi`` left.

    Examples
    --------
    >>> x, z, a, b, t = sp.symbols("x z a b t")
    >>> line_trace({x: a * sp.sin(t), z: b * sp.sin(t)}, x, z, t, "sin")
    a*z/b
    >>> line_trace({x: a, z: b}, x, z, t, "tan")
    Traceback (most recent call last):
    ...
    ValueError: trig must be 'sin' or 'cos'; got 'tan'
    """
    if trig not in ("sin", "cos"):
        raise ValueError(f"trig must be 'sin' or 'cos'; got {trig!r}")
    if u not in solution or v not in solution:
        raise ValueError(f"u and v must be keys of the solution; got {u}, {v}")
    S, C = sp.Dummy("S", real=True), sp.Dummy("C", real=True)
    target = S if trig == "sin" else C
    found = sp.solve(sp.Eq(v, _in_trig(solution[v], phi, S, C)), target)
    if len(found) != 1:
        raise ValueError(f"the {v} line must be linear in {trig}({phi}); got {len(found)} roots")
    return sp.expand(_in_trig(solution[u], phi, S, C).subs(target, found[0]))


def scaled_exact_states(states0, phi, scales):
    """The exact relative motion of unit-scaled initial states at several separations.

    Each initial state is scaled by each entry of ``scales``, both particles are integrated
    in inertial space (:func:`hodolib.relative.thrusting.scaled_exact_motion`, DOP853 at
    1e-12) and the result divided by the scale: in the units of the linear solution, it
    differs from it by an amount of the order of the scale.

    Parameters
    ----------
    states0 : array_like
        Dimensionless initial states, shape (6,) or (m, 6).
    phi : array_like
        1-D array of target angles.
    scales : array_like
        1-D array of separations, each > 0.

    Returns
    -------
    ndarray
        Shape ``(len(scales), len(phi), m, 6)``.

    Examples
    --------
    >>> s = scaled_exact_states([0, 0, 0, 1, 0, 0], np.array([0.0, np.pi]), [1e-4, 5e-5])
    >>> s.shape
    (2, 2, 1, 6)
    >>> bool(np.abs(s[:, 1, 0, 1] + 4).max() < 1e-3)  # eta = -2 xi'_0 (1 - cos pi)
    True
    >>> scaled_exact_states([0, 0, 0, 1, 0, 0], [0.0], [0.0])
    Traceback (most recent call last):
    ...
    ValueError: scales must be > 0; got [0.]
    """
    states0 = np.atleast_2d(finite("states0", states0))
    scales = np.atleast_1d(finite("scales", scales))
    if scales.ndim != 1 or np.any(scales <= 0):
        raise ValueError(f"scales must be > 0; got {scales}")
    return np.stack([th.scaled_exact_motion(states0, np.zeros(3), phi, d) for d in scales])


def linear_errors(f, states0, exact, phi, columns):
    """A linear closed form minus the exact motion, at each separation, component first.

    Parameters
    ----------
    f : callable
        ``f(phi, states0)`` of shape ``(len(phi), m, k)``, e.g. from
        :func:`hodolib.numerics.lambdified.lambdify_states`.
    states0 : array_like
        Unit initial states, shape (m, 6).
    exact : ndarray
        :func:`scaled_exact_states` of those states, shape ``(d, len(phi), m, 6)``.
    phi : array_like
        The target angles of ``exact``.
    columns : sequence of int or slice
        The ``k`` state columns that ``f`` returns.

    Returns
    -------
    ndarray
        Shape ``(d, k, len(phi), m)``: the layout of
        :func:`hodolib.edition.verify.check_no_order_part` (separations first, then
        components).

    Examples
    --------
    >>> exact = np.ones((3, 4, 1, 6))
    >>> f = lambda t, s: np.zeros((len(t), len(s), 2))
    >>> linear_errors(f, np.zeros((1, 6)), exact, np.arange(4.0), [0, 3]).shape
    (3, 2, 4, 1)
    >>> linear_errors(f, np.zeros((1, 6)), exact[0], np.arange(4.0), [0, 3])
    Traceback (most recent call last):
    ...
    ValueError: exact must have shape (d, len(phi), m, 6); got (4, 1, 6)
    """
    exact = np.asarray(exact)
    if exact.ndim != 4 or exact.shape[-1] != 6:
        raise ValueError(f"exact must have shape (d, len(phi), m, 6); got {exact.shape}")
    return np.moveaxis(f(phi, states0) - exact[..., columns], -1, 1)


def trace_residuals(residual, phi_symbol, state, initial, phi, exact, initial_values):
    """A trace equation F − G evaluated on the exact motion of one launch, per separation.

    A trace holds exactly on the linear motion, so on the exact motion divided by the
    separation its residual is of first order in the separation.

    Parameters
    ----------
    residual : sympy expression
        F − G, in ``phi_symbol``, the state and the initial values.
    phi_symbol : sympy.Symbol
        φ_T.
    state, initial : sequence of 6 sympy.Symbol
        The state and initial-value symbols, in the column order of ``exact``.
    phi : array_like
        The target angles of ``exact``.
    exact : ndarray
        Exact states of one launch, shape ``(d, len(phi), 6)``.
    initial_values : array_like
        The launch's unit initial state, shape (6,).

    Returns
    -------
    ndarray
        Shape ``(d, 1, len(phi))`` (one component).

    Examples
    --------
    >>> t = sp.Symbol("t")
    >>> st, ini = sp.symbols("x y z u v w"), sp.symbols("x0 y0 z0 u0 v0 w0")
    >>> exact = np.zeros((2, 3, 6))
    >>> exact[..., 0] = np.sin([0.0, 1.0, 2.0])
    >>> r = trace_residuals(st[0] - sp.sin(t), t, st, ini, np.array([0, 1, 2.0]), exact,
    ...                     np.zeros(6))
    >>> r.shape, float(np.abs(r).max())
    ((2, 1, 3), 0.0)
    >>> trace_residuals(st[0], t, st, ini, np.zeros(3), exact, np.zeros(5))
    Traceback (most recent call last):
    ...
    ValueError: initial_values must have shape (6,); got (5,)
    """
    state, initial = _six("state", state), _six("initial", initial)
    exact = np.asarray(exact)
    initial_values = np.asarray(finite("initial_values", initial_values))
    if initial_values.shape != (6,):
        raise ValueError(f"initial_values must have shape (6,); got {initial_values.shape}")
    phi = np.asarray(finite("phi", phi))
    if exact.ndim != 3 or exact.shape[1:] != (phi.size, 6):
        raise ValueError(f"exact must have shape (d, {phi.size}, 6); got {exact.shape}")
    f = sp.lambdify((phi_symbol, *state, *initial), residual, "numpy")
    values = f(phi[None, :], *np.moveaxis(exact, -1, 0), *initial_values)
    return np.broadcast_to(values, exact.shape[:2])[:, None, :] + 0.0


def return_distance(impulses, revolutions=1):
    """The distance from the target of objects ejected from it, whole revolutions later.

    Linear motion (:func:`hodolib.relative.intercept.ejected_object_state`): zero to
    rounding when the along-track impulse is zero, 6π |η'₀| per revolution otherwise.

    Parameters
    ----------
    impulses : array_like
        Dimensionless impulses (ξ'₀, η'₀, ζ'₀), shape (3,) or (m, 3).
    revolutions : int
        Whole revolutions, >= 1.

    Returns
    -------
    ndarray
        Shape (m,): the distances, in r_T.

    Examples
    --------
    >>> return_distance([[1.0, 0.0, 0.5], [0.0, 1.0, 0.0]]).round(10)
    array([ 0.        , 18.84955592])
    >>> return_distance([1.0, 0.0, 0.0], revolutions=0)
    Traceback (most recent call last):
    ...
    ValueError: revolutions must be a whole number >= 1; got 0
    """
    if int(revolutions) != revolutions or revolutions < 1:
        raise ValueError(f"revolutions must be a whole number >= 1; got {revolutions}")
    impulses = np.atleast_2d(finite("impulses", impulses))
    after = ic.ejected_object_state(impulses, 2 * np.pi * revolutions)
    return np.linalg.norm(np.atleast_2d(after)[..., :3], axis=-1)
