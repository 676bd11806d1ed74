"""Closed forms from sympy, evaluated over arrays of times and of parameter sets.

A chapter derives a closed-form solution in sympy, as expressions of a time and of
parameters (initial values, thrusts), and compares it with a computed motion sampled at
many times for many parameter sets. :func:`lambdify_states` turns the expressions into one
vectorised function with that calling convention, whatever the expressions are (a
constant, a line that does not depend on the time).
"""

import numpy as np
import sympy as sp

from hodolib.twobody.validation import finite

__all__ = ["lambdify_states"]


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
