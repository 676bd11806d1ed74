"""Trigonometric polynomials in an angle and the harmonic analysis of periodic motion.

The linear relative motion about a circular orbit, and its second-order correction, are
sums of powers of the target's angle ``phi`` times sines and cosines of multiples of it.
Symbolically (sympy), this module puts such sums in one canonical form, so that proving
two of them equal is a cancellation of like terms rather than a slow ``simplify`` of
trigonometric products; solves the forced oscillator ``f'' + f = forcing`` that each
order of the expansion leads to; and reads off the coefficients of a sum on its functions
of ``phi``. Numerically, it takes the mean and the Fourier coefficients of a motion
sampled over one period, by the trapezoid rule, which is exact for the harmonics the
samples resolve.
"""

import numpy as np
import sympy as sp
from sympy.simplify.fu import TR8

from hodolib.twobody.validation import finite, positive

__all__ = [
    "basis_coefficients",
    "fourier_coefficients",
    "harmonic_equations",
    "harmonic_form",
    "periodic_mean",
    "solve_forced_oscillator",
    "trigonometric_basis",
]


def harmonic_form(expr):
    """``expr`` expanded into a sum of powers of the angle times sines and cosines of
    multiples of it.

    Products and powers of sines and cosines are reduced to sines and cosines of multiple
    angles (sympy's ``TR8``), then everything is expanded: two trigonometric polynomials
    are equal exactly when their harmonic forms are the same expression.

    Parameters
    ----------
    expr : sympy expression
        A polynomial in the angle, its sines and cosines and other symbols.

    Returns
    -------
    sympy expression
        The expanded sum.

    Examples
    --------
    >>> import sympy as sp
    >>> phi, a = sp.symbols("phi a", real=True)
    >>> harmonic_form(a * sp.sin(phi) * sp.cos(phi) + sp.cos(phi) ** 2)
    a*sin(2*phi)/2 + cos(2*phi)/2 + 1/2
    """
    return sp.expand(TR8(sp.expand(sp.sympify(expr))))


def harmonic_equations(eqs, subs=None):
    """Equations with both sides in :func:`harmonic_form` (after ``subs``), unevaluated.

    Proving such an equation is a cancellation of like terms, which is what sympy's
    proofs of equality then need.

    Parameters
    ----------
    eqs : sympy.Eq or list of sympy.Eq
        The equations.
    subs : dict, optional
        Substitutions made in both sides first.

    Returns
    -------
    sympy.Eq or list of sympy.Eq
        The same structure as ``eqs``.

    Examples
    --------
    >>> import sympy as sp
    >>> phi, y = sp.symbols("phi y", real=True)
    >>> harmonic_equations(sp.Eq(y, 2 * sp.sin(phi) ** 2))
    Eq(y, 1 - cos(2*phi))
    >>> harmonic_equations([sp.Eq(y, 1 - sp.sin(phi) ** 2)], subs={y: sp.cos(phi) ** 2})
    [Eq(cos(2*phi)/2 + 1/2, cos(2*phi)/2 + 1/2)]
    """
    if isinstance(eqs, (list, tuple)):
        return [harmonic_equations(e, subs) for e in eqs]
    if not isinstance(eqs, sp.Eq):
        raise ValueError(f"eqs must be a sympy Eq or a list of them; got {eqs!r}")
    lhs, rhs = (side.subs(subs) if subs else side for side in (eqs.lhs, eqs.rhs))
    return sp.Eq(harmonic_form(lhs), harmonic_form(rhs), evaluate=False)


def solve_forced_oscillator(forcing, phi, *, value=0, rate=0):
    """Solve ``f'' + f = forcing`` in the angle ``phi`` with ``f(0) = value``,
    ``f'(0) = rate``.

    The oscillator of unit frequency is what each order of the expansion of the relative
    motion about a circular orbit reduces to; a forcing at the resonant frequency gives the
    secular terms ``phi sin phi``, ``phi cos phi``. The forcing is put in
    :func:`harmonic_form` and solved by sympy's ``dsolve`` with the method of undetermined
    coefficients.

    Parameters
    ----------
    forcing : sympy expression
        A trigonometric polynomial in ``phi``.
    phi : sympy.Symbol
        The independent variable.
    value, rate : sympy expression, optional
        Initial value and rate (zero: started from rest).

    Returns
    -------
    sympy expression
        ``f(phi)``, expanded.

    Examples
    --------
    Resonant forcing grows linearly:

    >>> import sympy as sp
    >>> phi = sp.Symbol("phi", real=True)
    >>> solve_forced_oscillator(2 * sp.cos(phi), phi)
    phi*sin(phi)
    >>> solve_forced_oscillator(sp.Integer(1), phi, value=1, rate=2)
    2*sin(phi) + 1
    >>> solve_forced_oscillator(1, sp.Integer(2))
    Traceback (most recent call last):
    ...
    ValueError: phi must be a sympy Symbol; got 2
    """
    if not isinstance(phi, sp.Symbol):
        raise ValueError(f"phi must be a sympy Symbol; got {phi!r}")
    f = sp.Function("f")
    solution = sp.dsolve(
        f(phi).diff(phi, 2) + f(phi) - harmonic_form(forcing),
        f(phi),
        ics={f(0): value, f(phi).diff(phi).subs(phi, 0): rate},
        hint="nth_linear_constant_coeff_undetermined_coefficients",
    )
    return sp.expand(solution.rhs)


def trigonometric_basis(phi):
    """The functions of ``phi`` the second-order relative motion is made of.

    ``1, phi, phi**2, sin phi, cos phi, phi sin phi, phi cos phi, sin 2 phi, cos 2 phi``
    (Eades's eqs. E.31, IV.1), written as :func:`harmonic_form` writes them.

    Parameters
    ----------
    phi : sympy.Symbol
        The angle.

    Returns
    -------
    list of sympy expressions
        The nine functions, in that order.

    Examples
    --------
    >>> import sympy as sp
    >>> trigonometric_basis(sp.Symbol("phi"))[5]
    phi*sin(phi)
    """
    s, c = sp.sin(phi), sp.cos(phi)
    return [sp.S.One, phi, phi**2, s, c, phi * s, phi * c, sp.sin(2 * phi), sp.cos(2 * phi)]


def basis_coefficients(expr, phi, basis=None):
    """The coefficients of ``expr`` on functions of ``phi``: a proof that it lies in their
    span.

    Parameters
    ----------
    expr : sympy expression
        A trigonometric polynomial in ``phi``.
    phi : sympy.Symbol
        The angle.
    basis : list of sympy expressions, optional
        Products of powers of ``phi`` and single sines or cosines of multiples of it, as
        :func:`harmonic_form` writes them (:func:`trigonometric_basis` by default).

    Returns
    -------
    dict
        ``{function: coefficient}`` for every function of the basis (zero when absent),
        in the basis's order; the coefficients are free of ``phi``.

    Raises
    ------
    ValueError
        If ``expr`` has a term on a function outside the basis.

    Examples
    --------
    >>> import sympy as sp
    >>> phi, a = sp.symbols("phi a", real=True)
    >>> c = basis_coefficients(3 + a * phi * sp.cos(phi) + sp.sin(phi) ** 2, phi)
    >>> c[1], c[phi * sp.cos(phi)], c[sp.cos(2 * phi)], c[phi]
    (7/2, a, -1/2, 0)
    >>> basis_coefficients(phi**3, phi)
    Traceback (most recent call last):
    ...
    ValueError: expr has a term phi**3 outside the basis [1, phi, phi**2, ...]
    """
    if not isinstance(phi, sp.Symbol):
        raise ValueError(f"phi must be a sympy Symbol; got {phi!r}")
    basis = trigonometric_basis(phi) if basis is None else [sp.sympify(b) for b in basis]
    out = {b: sp.S.Zero for b in basis}
    for term in sp.Add.make_args(harmonic_form(expr)):
        coefficient, function = term.as_independent(phi, as_Add=False)
        if function not in out:
            shown = ", ".join(str(b) for b in basis[:3])
            raise ValueError(f"expr has a term {function} outside the basis [{shown}, ...]")
        out[function] += coefficient
    return {b: sp.expand(c) for b, c in out.items()}


def _period_weights(phis):
    """Trapezoid weights over samples spanning one period, and the period."""
    phis = finite("phis", phis)
    if phis.ndim != 1 or phis.size < 3:
        raise ValueError(f"phis must be a 1-D array of three or more angles; got {phis!r}")
    steps = np.diff(phis)
    period = float(positive("the period phis[-1] - phis[0]", phis[-1] - phis[0]))
    if np.abs(steps - period / steps.size).max() > 1e-12 * period:
        raise ValueError("phis must be equally spaced over one period, both ends included")
    weights = np.full(phis.size, period / steps.size)
    weights[[0, -1]] /= 2
    return weights, period


def periodic_mean(values, phis):
    """Mean over one period of samples of a periodic function (trapezoid rule).

    For samples at equally spaced ``phis`` from the start of a period to its end (both
    included), the trapezoid rule is exact for every harmonic below half the number of
    intervals; a secular part contributes its exact mean too (the rule is exact for
    linear functions).

    Parameters
    ----------
    values : array_like
        Shape ``(len(phis), ...)``.
    phis : array_like
        Equally spaced angles (or times) spanning one period, both ends included.

    Returns
    -------
    ndarray
        Shape ``values.shape[1:]``.

    Examples
    --------
    >>> phi = np.linspace(0.0, 2 * np.pi, 33)
    >>> float(np.round(periodic_mean(3 + np.cos(phi) ** 2, phi), 14))
    3.5
    >>> periodic_mean([1.0, 2.0, 3.0], [0.0, 1.0, 3.0])
    Traceback (most recent call last):
    ...
    ValueError: phis must be equally spaced over one period, both ends included
    """
    weights, period = _period_weights(phis)
    values = finite("values", values)
    if values.shape[:1] != weights.shape:
        raise ValueError(
            f"values must have one row per angle ({weights.size}); got shape {values.shape}"
        )
    return np.tensordot(weights, values, axes=1) / period


def fourier_coefficients(values, phis, harmonic=1):
    """Fourier coefficients ``(a_k, b_k)`` of samples over one period (trapezoid rule).

    ``f ~ a_0 / 2 + sum_k a_k cos(k w phi) + b_k sin(k w phi)`` with ``w = 2 pi / period``
    and ``phi`` measured from the first sample;
    ``a_k = (2 / period) int f cos(k w phi)`` and ``b_k`` likewise with the sine. The
    amplitude of the harmonic is ``hypot(a_k, b_k)``.

    Parameters
    ----------
    values : array_like
        Shape ``(len(phis), ...)``.
    phis : array_like
        Equally spaced angles spanning one period, both ends included.
    harmonic : int
        ``k >= 1``.

    Returns
    -------
    ndarray
        Shape ``values.shape[1:] + (2,)``: ``(a_k, b_k)``.

    Examples
    --------
    >>> phi = np.linspace(0.0, 2 * np.pi, 65)
    >>> np.round(fourier_coefficients(2 * np.cos(phi + 0.5), phi), 12) + 0.0
    array([ 1.75516512, -0.95885108])
    >>> fourier_coefficients(np.cos(phi), phi, harmonic=0)
    Traceback (most recent call last):
    ...
    ValueError: harmonic must be an integer >= 1; got 0
    """
    if int(harmonic) != harmonic or harmonic < 1:
        raise ValueError(f"harmonic must be an integer >= 1; got {harmonic!r}")
    weights, period = _period_weights(phis)
    phis = np.asarray(phis, dtype=float)
    values = finite("values", values)
    if values.shape[:1] != weights.shape:
        raise ValueError(
            f"values must have one row per angle ({weights.size}); got shape {values.shape}"
        )
    arg = 2 * np.pi * harmonic * (phis - phis[0]) / period
    basis = np.stack([np.cos(arg), np.sin(arg)], axis=-1)
    basis = basis.reshape((phis.size,) + (1,) * (values.ndim - 1) + (2,))
    return np.tensordot(weights, values[..., None] * basis, axes=1) * (2 / period)
