"""Symbolic forms of the relative motion, truncated and evaluated.

The book derives the linearized relative motion in sympy (Eades 1972, Appendices A and B)
and then compares the closed forms with computed motion. Two operations recur in those
derivations and checks:

- the *truncation in the separation*: an exact expression in the relative coordinates
  (and their rates) expanded in powers of the separation, every small symbol scaled by
  one bookkeeping parameter, and kept to a given total order (:func:`truncated_series`);
- the *evaluation of a closed-form solution* in its initial values and time, over stacked
  initial states and a grid of times (:func:`solution_function`).

The derivations start from Newton's law of gravitation, the acceleration of a point in the
potential of a central mass (:func:`inverse_square_gravity`).
"""

import numpy as np
import sympy as sp

from hodolib.twobody.validation import finite

__all__ = ["inverse_square_gravity", "solution_function", "truncated_series"]


def truncated_series(expr, small, order=1):
    """The series of ``expr`` in the symbols ``small``, all small together, to ``order``.

    Every symbol of ``small`` is scaled by one bookkeeping parameter ``epsilon``, the
    expression is expanded in ``epsilon`` and kept through ``epsilon**order``; terms of a
    higher total degree in the small symbols are dropped. Order 1 is the linearization.

    Parameters
    ----------
    expr : sympy expression
        The exact expression.
    small : iterable of sympy symbols
        The symbols that are small together (a separation and its rates, say).
    order : int, optional
        Highest total degree kept, >= 0.

    Returns
    -------
    sympy expression
        The truncated series, expanded.

    Examples
    --------
    The inverse-square attraction at ``1 + x`` to first and second order in ``x``:

    >>> x, y = sp.symbols("x y", real=True)
    >>> truncated_series(1 / (1 + x) ** 2, [x])
    1 - 2*x
    >>> truncated_series(1 / (1 + x) ** 2 + x * y, [x, y], order=2)
    3*x**2 + x*y - 2*x + 1
    >>> truncated_series(x, [x], order=-1)
    Traceback (most recent call last):
    ...
    ValueError: order must be an integer >= 0; got -1
    """
    if not isinstance(order, (int, np.integer)) or order < 0:
        raise ValueError(f"order must be an integer >= 0; got {order!r}")
    small = list(small)
    if not small or not all(isinstance(s, sp.Symbol) for s in small):
        raise ValueError(f"small must be a non-empty list of sympy symbols; got {small!r}")
    eps = sp.Dummy("epsilon", positive=True)
    scaled = sp.sympify(expr).subs({s: eps * s for s in small}, simultaneous=True)
    return sp.expand(sp.series(scaled, eps, 0, int(order) + 1).removeO().subs(eps, 1))


def solution_function(expressions, initial, time, *, subs=None):
    """A closed-form solution as a numerical function of the times and initial states.

    Parameters
    ----------
    expressions : sequence of sympy expressions
        The ``k`` solved quantities (positions, rates, ...) in the initial values and time.
    initial : sequence of sympy symbols
        The ``n`` initial values, in the order of the columns of the states passed later.
    time : sympy symbol
        The independent variable (a time, or an angle swept by the target).
    subs : dict, optional
        Substitutions made first: the values of the parameters and of any constants
        defined in terms of the initial values.

    Returns
    -------
    callable
        ``f(t, states0)`` with ``t`` of shape ``(len(t),)`` and ``states0`` of shape
        ``(m, n)`` returns an array of shape ``(len(t), m, k)``.

    Raises
    ------
    ValueError
        If a symbol other than ``initial`` and ``time`` remains after ``subs``, or (from the
        returned function) for states of the wrong shape.

    Examples
    --------
    The harmonic oscillator from ``(q_0, v_0)`` at unit frequency:

    >>> q0, v0, t, w = sp.symbols("q_0 v_0 t omega")
    >>> f = solution_function([q0 * sp.cos(w * t) + v0 / w * sp.sin(w * t)], [q0, v0], t,
    ...                       subs={w: 1})
    >>> f(np.array([0.0, np.pi / 2]), np.array([[1.0, 0.0], [0.0, 2.0]]))[..., 0]
    array([[1.000000e+00, 0.000000e+00],
           [6.123234e-17, 2.000000e+00]])
    >>> solution_function([q0 * w], [q0], t)
    Traceback (most recent call last):
    ...
    ValueError: the expressions still contain [omega]: give their values in subs
    """
    initial = list(initial)
    forms = [sp.sympify(e).subs(subs or {}) for e in expressions]
    left = set().union(*(e.free_symbols for e in forms)) - set(initial) - {time}
    if left:
        raise ValueError(
            f"the expressions still contain {sorted(left, key=str)}: give their values in subs"
        )
    functions = [sp.lambdify((*initial, time), e, modules="numpy") for e in forms]

    def evaluate(t, states0):
        t = finite("t", t)
        states0 = finite("states0", states0)
        if t.ndim != 1 or states0.ndim != 2 or states0.shape[1] != len(initial):
            raise ValueError(
                f"t must be 1-D and states0 of shape (m, {len(initial)}); got shapes "
                f"{t.shape} and {states0.shape}"
            )
        columns, tt = states0.T[:, None, :], t[:, None]
        shape = (t.size, states0.shape[0])
        return np.stack([np.broadcast_to(f(*columns, tt), shape) for f in functions], axis=-1)

    return evaluate


def inverse_square_gravity(mu, position, distance=None):
    """Newton's attraction of a central mass, from its potential, and its radial part.

    The acceleration of a point at ``position`` is ``-grad U`` with the potential
    ``U = -mu / |r|`` of a spherical central mass, differentiated by sympy in inertial
    Cartesian coordinates. Its component along the unit vector ``r / |r|`` is returned too,
    after proving that nothing is left across it (the attraction is central).

    Parameters
    ----------
    mu : sympy expression
        The gravitational parameter ``G M``.
    position : sequence of sympy symbols
        The inertial Cartesian coordinates of the point (two or three).
    distance : sympy symbol, optional
        A symbol for ``|r|``, in which the radial component is then written.

    Returns
    -------
    components : list of sympy expressions
        The Cartesian components of the acceleration.
    radial : sympy expression
        The component along ``r / |r|``: ``-mu / |r|**2``.

    Raises
    ------
    ValueError
        If ``position`` is not two or three sympy symbols.

    Examples
    --------
    >>> X, Y, Z = sp.symbols("X Y Z", real=True)
    >>> mu, r = sp.symbols("mu r", positive=True)
    >>> components, radial = inverse_square_gravity(mu, (X, Y, Z), distance=r)
    >>> radial
    -mu/r**2
    >>> components[0]
    -X*mu/(X**2 + Y**2 + Z**2)**(3/2)
    >>> inverse_square_gravity(mu, (X,))
    Traceback (most recent call last):
    ...
    ValueError: position must be two or three sympy symbols; got (X,)
    """
    position = tuple(position)
    if len(position) not in (2, 3) or not all(isinstance(c, sp.Symbol) for c in position):
        raise ValueError(f"position must be two or three sympy symbols; got {position!r}")
    squared = sum(c**2 for c in position)
    potential = -mu / sp.sqrt(squared)
    components = [-sp.diff(potential, c) for c in position]
    unit = [c / sp.sqrt(squared) for c in position]
    radial = sp.simplify(sum(a * u for a, u in zip(components, unit, strict=True)))
    across = [sp.simplify(a - radial * u) for a, u in zip(components, unit, strict=True)]
    if any(a != 0 for a in across):  # pragma: no cover - a central potential
        raise ValueError(f"the attraction has a part across the radius: {across}")
    if distance is not None:
        radial = sp.simplify(radial.subs(squared, distance**2))
    return components, radial
