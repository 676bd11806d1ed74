"""Closed forms from sympy, evaluated over arrays of times and of parameter sets.

A chapter derives a closed-form solution in sympy, as expressions of a time and of
parameters (initial values, thrusts), and compares it with a computed motion sampled at
many times for many parameter sets. :func:`lambdify_states` turns the expressions into one
vectorised function with that calling convention, whatever the expressions are (a
constant, a line that does not depend on the time). :func:`equation_sides` evaluates both
sides of a transcribed equation on measured values, so that a check compares one side
with the other on a computed motion; :func:`complex_equation_sides` does the same for an
equation between complex quantities (the maps of Altman's Section 4 on), and
:func:`equation_parts` splits such an equation into real ones. :func:`path_integrals`
evaluates an expression with indefinite integrals as line integrals along a sampled path,
and :func:`half_angle_form` rewrites the curvature forms of the acceleration hodograph in
variables that make them rational, so that sympy proves their equality quickly.
"""

import numpy as np
import sympy as sp
from scipy.integrate import cumulative_simpson

from hodolib.twobody.validation import finite

__all__ = [
    "complex_equation_sides",
    "complex_value",
    "equation_parts",
    "equation_sides",
    "half_angle_form",
    "lambdify_states",
    "path_integrals",
]


def lambdify_states(exprs, time, parameters, subs=None):
    """A numpy function of times and parameter rows from sympy expressions.

    Parameters
    ----------
    exprs : sequence of sympy expressions
        The ``k`` components, in ``time`` and ``parameters`` (numbers are allowed).
    time : sympy.Symbol
        The independent variable.
    parameters : sequence of sympy.Symbol
        The ``p`` parameters, in the order of the columns of the rows passed in.
    subs : dict, optional
        Substitutions made in the expressions first (e.g. phases defined earlier).

    Returns
    -------
    callable
        ``f(t, rows)``: ``t`` of shape ``(n,)`` (or a scalar), ``rows`` of shape ``(m, p)``
        (or ``(p,)``, one set); returns shape ``(n, m, k)`` (``(m, k)`` for a scalar
        ``t``). Raises ValueError for rows of the wrong width or non-finite input.

    Examples
    --------
    >>> t, a, b = sp.symbols("t a b")
    >>> f = lambdify_states([a * sp.cos(t), b, 2], t, [a, b])
    >>> f(np.array([0.0, np.pi]), np.array([[1.0, 5.0], [2.0, 6.0]])).round(12) + 0.0
    array([[[ 1.,  5.,  2.],
            [ 2.,  6.,  2.]],
    <BLANKLINE>
           [[-1.,  5.,  2.],
            [-2.,  6.,  2.]]])
    >>> f(0.0, [1.0, 5.0, 7.0])
    Traceback (most recent call last):
    ...
    ValueError: rows must have 2 columns (a, b); got shape (1, 3)
    """
    parameters = list(parameters)
    exprs = [sp.sympify(e).subs(subs or {}) for e in exprs]
    f = sp.lambdify((time, *parameters), exprs, "numpy")

    def evaluate(t, rows):
        t = finite("t", t)
        rows = np.atleast_2d(finite("rows", rows))
        if rows.ndim != 2 or rows.shape[1] != len(parameters):
            names = ", ".join(map(str, parameters))
            raise ValueError(
                f"rows must have {len(parameters)} columns ({names}); got shape {rows.shape}"
            )
        scalar = t.ndim == 0
        tt = np.atleast_1d(t)[:, None]
        out = f(tt, *rows.T)
        shape = (tt.shape[0], rows.shape[0])
        values = np.stack([np.broadcast_to(np.asarray(o, dtype=float), shape) for o in out], -1)
        return values[0] if scalar else values

    return evaluate


def _total_derivative(expr, rates):
    return sum(sp.diff(expr, s) * d for s, d in rates.items())


def equation_sides(eq, values, vectors=None, rates=None):
    """Both sides of a sympy equation, lambdified and evaluated on measured values.

    Every free symbol must have a value in ``values`` (by name): a side is never
    evaluated with a number typed by hand. An unevaluated ``Derivative(expr, t)`` in the
    equation is replaced by the chain rule over ``rates`` (symbol -> its rate symbol).

    Parameters
    ----------
    eq : sympy.Eq
    values : dict or list of dict
        Symbol name -> array (broadcast together). A list (one dict per measured case)
        gives both sides raveled and concatenated over the cases.
    vectors : dict or list of dict, optional
        Symbol name -> array of shape (..., 2): the equation is then a vector equation,
        linear in these symbols, evaluated component by component (a list with ``values``).
    rates : dict, optional
        Symbol -> symbol of its time derivative, for printed d/dt.

    Returns
    -------
    lhs, rhs : ndarray
        Broadcast together (with a trailing axis of 2 for a vector equation).

    Examples
    --------
    >>> x, y = sp.symbols("x y")
    >>> equation_sides(sp.Eq(y, 2 * x), {"x": np.array([1.0, 2.0]), "y": np.array([2.0, 4.0])})
    [array([2., 4.]), array([2., 4.])]
    >>> equation_sides(sp.Eq(y, 2 * x), [{"x": 1.0, "y": 2.0}, {"x": [3.0, 4.0], "y": 6.0}])
    [array([2., 6., 6.]), array([2., 6., 8.])]
    >>> equation_sides(sp.Eq(y, 2 * x), {"y": 1.0})
    Traceback (most recent call last):
    ...
    ValueError: no measured value for the symbol x of Eq(y, 2*x)
    """
    if isinstance(values, (list, tuple)):
        vecs = vectors if vectors is not None else [None] * len(values)
        pairs = [equation_sides(eq, v, w, rates) for v, w in zip(values, vecs, strict=True)]
        return [np.concatenate([np.ravel(p[i]) for p in pairs]) for i in range(2)]
    if rates and eq.has(sp.Derivative):
        eq = eq.replace(
            lambda a: isinstance(a, sp.Derivative),
            lambda a: _total_derivative(a.expr, rates),
        )
    if vectors:
        comps = [
            equation_sides(eq, dict(values, **{n: v[..., k] for n, v in vectors.items()}))
            for k in range(2)
        ]
        return [np.stack([c[i] for c in comps], -1) for i in range(2)]
    return list(
        np.broadcast_arrays(*(_evaluated(side, values, eq, float) for side in (eq.lhs, eq.rhs)))
    )


def _evaluated(expr, values, where, dtype):
    """``expr`` lambdified and evaluated on ``values`` (by symbol name), as ``dtype``."""
    syms = sorted(sp.sympify(expr).free_symbols, key=str)
    missing = [s.name for s in syms if s.name not in values]
    if missing:
        raise ValueError(f"no measured value for the symbol {missing[0]} of {where}")
    f = sp.lambdify(syms, expr, "numpy")
    args = [np.asarray(values[s.name], dtype) for s in syms]
    out = np.asarray(f(*args), dtype)
    return np.broadcast_to(out, np.broadcast_shapes(out.shape, *(a.shape for a in args)))


def complex_value(expr, values):
    """A complex sympy expression evaluated on measured values (by symbol name).

    Parameters
    ----------
    expr : sympy expression
    values : dict
        Symbol name -> array (complex allowed), broadcast together.

    Returns
    -------
    ndarray
        Complex, of the broadcast shape of the values the expression uses.

    Raises
    ------
    ValueError
        A free symbol without a value.

    Examples
    --------
    >>> z, a = sp.symbols("z a")
    >>> complex_value(z * sp.exp(sp.I * a), {"z": 2.0, "a": np.array([0.0, np.pi / 2])}).round(12)
    array([2.+0.j, 0.+2.j])
    >>> complex_value(z + a, {"z": 1j})
    Traceback (most recent call last):
    ...
    ValueError: no measured value for the symbol a of a + z
    """
    return _evaluated(expr, values, expr, complex)


def complex_equation_sides(eq, values):
    """Both sides of a complex sympy equation on measured values, as real pairs.

    The complex counterpart of :func:`equation_sides`: every symbol takes its value from
    ``values`` (complex arrays allowed), and each side is returned with its real and
    imaginary parts stacked on a last axis, so that a check compares both parts at once.

    Parameters
    ----------
    eq : sympy.Eq
    values : dict or list of dict
        Symbol name -> array (broadcast together). A list (one dict per measured case)
        gives both sides raveled and concatenated over the cases.

    Returns
    -------
    lhs, rhs : ndarray
        Real, broadcast together, with a trailing axis of 2 (real part, imaginary part).

    Raises
    ------
    ValueError
        A free symbol without a value.

    Examples
    --------
    >>> z, a = sp.symbols("z a")
    >>> lhs, rhs = complex_equation_sides(sp.Eq(z, sp.I * a), {"z": np.array([2j]), "a": 2.0})
    >>> lhs.tolist(), rhs.tolist()
    ([[0.0, 2.0]], [[0.0, 2.0]])
    >>> cases = [{"z": 1j, "a": 1.0}, {"z": 0.0, "a": [0.0, 1.0]}]
    >>> lhs, rhs = complex_equation_sides(sp.Eq(z, sp.I * a), cases)
    >>> lhs.shape, (rhs - lhs).tolist()
    ((3, 2), [[0.0, 0.0], [0.0, 0.0], [0.0, 1.0]])
    >>> complex_equation_sides(sp.Eq(z, a), {"z": 1j})
    Traceback (most recent call last):
    ...
    ValueError: no measured value for the symbol a of Eq(z, a)
    """
    if isinstance(values, (list, tuple)):
        pairs = [complex_equation_sides(eq, v) for v in values]
        return [np.concatenate([p[i].reshape(-1, 2) for p in pairs]) for i in range(2)]
    sides = np.broadcast_arrays(
        *(_evaluated(side, values, eq, complex) for side in (eq.lhs, eq.rhs))
    )
    return [np.stack([s.real, s.imag], -1) for s in sides]


def path_integrals(expr, values, rates, t):
    """Evaluate a sympy expression whose ``Integral(f, x)`` parts are taken along a path.

    Each indefinite integral ``Integral(f, x)`` of ``expr`` is read as the line integral
    ``int f dx = int f (dx/dt) dt`` from ``t[0]`` along the sampled path (cumulative
    Simpson rule, error ``O(h**4)``), ``f`` evaluated on ``values`` and ``dx/dt`` taken
    from ``rates``; the rest of ``expr`` is evaluated on ``values``. Complex expressions
    are evaluated in complex arithmetic.

    Parameters
    ----------
    expr : sympy expression
    values : dict
        Symbol name -> samples at ``t`` (or scalars).
    rates : dict
        Name of each integration variable -> its rate ``dx/dt`` at ``t``.
    t : array_like
        Increasing times, shape ``(n,)``, ``n >= 3``.

    Returns
    -------
    ndarray
        Shape ``(n,)``; the integrals vanish at ``t[0]``.

    Examples
    --------
    >>> x, y = sp.symbols("x y", real=True)
    >>> tt = np.linspace(0.0, 1.0, 101)
    >>> out = path_integrals(1 + sp.Integral(2 * y, x), {"y": tt}, {"x": np.ones_like(tt)}, tt)
    >>> round(float(out[-1]), 12)
    2.0
    >>> path_integrals(sp.Integral(y, x), {"y": tt}, {}, tt)
    Traceback (most recent call last):
    ...
    ValueError: no rate for the integration variable x
    """
    t = finite("t", t)
    if t.ndim != 1 or len(t) < 3 or np.any(np.diff(t) <= 0):
        raise ValueError(f"t must be increasing, shape (n,), n >= 3; got shape {t.shape}")
    vals = dict(values)

    def evaluate(e):
        syms = sorted(e.free_symbols, key=str)
        missing = [s.name for s in syms if s.name not in vals]
        if missing:
            raise ValueError(f"no value for the symbol {missing[0]}")
        f = sp.lambdify(syms, e, "numpy")
        out = f(*[np.asarray(vals[s.name]) for s in syms])
        return np.broadcast_to(np.asarray(out, dtype=np.result_type(out, float)), t.shape)

    replaced = {}
    for k, integral in enumerate(sorted(expr.atoms(sp.Integral), key=str)):
        if len(integral.limits) != 1 or len(integral.limits[0]) != 1:
            raise ValueError(f"only indefinite integrals in one variable; got {integral}")
        (x,) = integral.variables
        if x.name not in rates:
            raise ValueError(f"no rate for the integration variable {x.name}")
        integrand = evaluate(integral.function) * np.asarray(rates[x.name])
        name = f"_path_integral_{k}"
        vals[name] = cumulative_simpson(integrand, x=t, initial=0.0)
        replaced[integral] = sp.Symbol(name)
    return evaluate(expr.xreplace(replaced))


def equation_parts(eq, complex_symbols=()):
    """The real and imaginary parts of a complex sympy equation in real symbols.

    Each symbol of ``complex_symbols`` (a complex map such as ``w``) is replaced by
    ``Symbol(name + "_re") + I Symbol(name + "_im")``, so that every side can be evaluated
    on measured real values; the other symbols must be real.

    Parameters
    ----------
    eq : sympy.Eq
    complex_symbols : sequence of sympy.Symbol

    Returns
    -------
    list of sympy.Eq
        ``[Eq(re lhs, re rhs), Eq(im lhs, im rhs)]``.

    Examples
    --------
    >>> x, y = sp.symbols("x y", real=True)
    >>> z = sp.Symbol("z")
    >>> equation_parts(sp.Eq(z, x + sp.I * y), [z])
    [Eq(z_re, x), Eq(z_im, y)]
    """
    swap = {
        s: sp.Symbol(f"{s.name}_re", real=True) + sp.I * sp.Symbol(f"{s.name}_im", real=True)
        for s in complex_symbols
    }
    out = []
    for part in (sp.re, sp.im):
        sides = [sp.expand_complex(part(sp.sympify(side).subs(swap))) for side in (eq.lhs, eq.rhs)]
        out.append(sp.Eq(*sides, evaluate=False))
    return out


def half_angle_form(expr, *, C, R, phi, V_r, V_nu, rho, theta, mu):
    """An expression of the acceleration hodograph made rational, for sympy comparisons.

    The curvature forms of Sections 8.4 and 8.8 mix ``C, R, phi``, the velocity
    components ``V_r = R sin phi``, ``V_nu = C + R cos phi``, the polar ``rho = (C
    V_nu)**2 / mu`` and the tangent angle ``tan theta' = 2 V_r / V_nu``; sympy proves their
    equality slowly through square roots and inverse tangents. Written in ``C``, a positive
    ``V_p = V_nu`` (the radius is positive) and the half-angle variable ``k > 0`` of
    ``theta'`` (``tan theta' = (k**2 - 1) / (2 k)``, ``cos theta' = 2 k / (k**2 + 1)``),
    every form is rational in them, and square roots of perfect squares are taken.

    Parameters
    ----------
    expr : sympy expression or Eq
    C, R, phi, V_r, V_nu, rho, theta, mu : sympy.Symbol
        The symbols the expression uses for these quantities.

    Returns
    -------
    sympy expression or Eq
        In ``C``, ``mu``, ``V_p`` and ``k`` (positive symbols of those names).

    Examples
    --------
    >>> C, R, mu, V_r, V_nu, rho = sp.symbols("C R mu V_r V_nu rho", positive=True)
    >>> phi, th = sp.symbols("phi theta", real=True)
    >>> names = dict(C=C, R=R, phi=phi, V_r=V_r, V_nu=V_nu, rho=rho, theta=th, mu=mu)
    >>> half_angle_form(sp.tan(th) - 2 * R * sp.sin(phi) / (C + R * sp.cos(phi)), **names)
    0
    """
    k, Vp = sp.symbols("k V_p", positive=True)
    e = expr.subs({sp.cot(phi): (V_nu - C) / V_r})
    e = e.subs({sp.sin(phi): V_r / R, sp.cos(phi): (V_nu - C) / R})
    e = e.subs(
        {
            sp.cos(theta): 2 * k / (k**2 + 1),
            sp.tan(theta): (k**2 - 1) / (2 * k),
            sp.sec(theta): (k**2 + 1) / (2 * k),
            sp.csc(theta): (k**2 + 1) / (k**2 - 1),
            sp.sin(theta): (k**2 - 1) / (k**2 + 1),
            rho: C**2 * V_nu**2 / mu,
        }
    )
    e = e.subs(V_r, V_nu * (k**2 - 1) / (4 * k)).subs(V_nu, Vp)
    return e.replace(
        lambda x: x.is_Pow and not x.exp.is_Integer,
        lambda x: sp.Pow(sp.factor(sp.expand(x.base)), x.exp),
    )
