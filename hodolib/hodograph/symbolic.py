"""The hodographic equations of powered flight, derived in sympy from Newton's law.

Altman (Section 1.5) writes the velocity of a spacecraft as ``V = C j_nu + R j_R``: the
vector ``C`` of magnitude ``C = mu / (l/m)`` turns with the radius (``j_nu`` is the local
horizon), the vector ``R`` of magnitude ``R = e C`` is perpendicular to the apsidal line,
``j_R = (-sin Psi, cos Psi)``. A thrust ``T`` at the angle ``gamma`` above the local
horizon, with mass flow ``epsilon = -dm/dt``, changes ``C``, ``R`` and ``Psi``.
:func:`powered_state_equations` derives their rates from

- the osculating conditions: the position ``r (cos nu, sin nu)`` with ``r = mu / (C (C +
  R cos phi))``, ``phi = nu - Psi``, has the velocity ``C j_nu + R j_R`` (its radial part
  is Altman's constraint (1-72), its transverse part ``nu' = C (C + R cos phi)**2 / mu``,
  eq. 1-79);
- Newton's law ``d/dt (C j_nu + R j_R) = -mu / r**2 j_r + (T / m) (sin gamma j_r + cos
  gamma j_nu)``, projected on ``j_r`` and ``j_nu``;
- ``dm/dt = -epsilon``;

solved as one linear system for the rates (sympy ``linsolve``), never typed.
:func:`in_true_anomaly` gives the same rates with the true anomaly ``phi`` as the
independent variable (Section 3's time-free form), with ``dt/dphi`` among them.

Every symbol comes from :func:`hodograph_symbols`: sympy tells symbols apart by their
assumptions, so an expression built from ``sympy.Symbol("C")`` is not one in these.
"""

from functools import cache
from typing import NamedTuple

import sympy as sp

__all__ = ["HodographSymbols", "hodograph_symbols", "in_true_anomaly", "powered_state_equations"]

#: The state variables of Table 1-4, in the order of the rates' dictionary.
STATE_NAMES = ("R", "C", "Psi", "nu", "phi", "m")

#: The seed of sympy's generator while the rates are factored (:func:`_factored`): the
#: time their factoring takes depends on it, and this one takes about a second.
FACTOR_SEED = 5


class HodographSymbols(NamedTuple):
    """The sympy symbols of Altman's hodographic equations, named as in the report.

    Attributes
    ----------
    t : Symbol
        Time.
    R : Symbol
        The hodograph parameters (speeds), positive.
    C : Symbol
        The hodograph parameters (speeds), positive.
    Psi : Symbol
        Apsidal angle, polar angle of the radius, true anomaly ``phi = nu - Psi``; real.
    nu : Symbol
        Apsidal angle, polar angle of the radius, true anomaly ``phi = nu - Psi``; real.
    phi : Symbol
        Apsidal angle, polar angle of the radius, true anomaly ``phi = nu - Psi``; real.
    m : Symbol
        Mass, positive.
    T : Symbol
        Thrust magnitude, nonnegative.
    gamma : Symbol
        Thrust angle above the local horizon ``j_nu``, real.
    epsilon : Symbol
        Mass flow ``-dm/dt``, nonnegative.
    V_e : Symbol
        Exhaust speed, positive; ``T = epsilon V_e``.
    mu : Symbol
        Gravitational parameter, positive.
    """

    t: sp.Symbol
    R: sp.Symbol
    C: sp.Symbol
    Psi: sp.Symbol
    nu: sp.Symbol
    phi: sp.Symbol
    m: sp.Symbol
    T: sp.Symbol
    gamma: sp.Symbol
    epsilon: sp.Symbol
    V_e: sp.Symbol
    mu: sp.Symbol


@cache
def hodograph_symbols():
    """The symbols of the hodographic equations of motion (one shared set).

    Returns
    -------
    HodographSymbols
        ``t, R, C, Psi, nu, phi, m, T, gamma, epsilon, V_e, mu``, with the assumptions
        listed on :class:`HodographSymbols`; the same objects on every call.

    Examples
    --------
    >>> s = hodograph_symbols()
    >>> s.C, s.C.is_positive, s.gamma.is_real, s.T.is_nonnegative
    (C, True, True, True)
    >>> hodograph_symbols() is s
    True
    """
    pos = dict(positive=True)
    return HodographSymbols(
        t=sp.Symbol("t", real=True),
        R=sp.Symbol("R", **pos),
        C=sp.Symbol("C", **pos),
        Psi=sp.Symbol("Psi", real=True),
        nu=sp.Symbol("nu", real=True),
        phi=sp.Symbol("phi", real=True),
        m=sp.Symbol("m", **pos),
        T=sp.Symbol("T", nonnegative=True),
        gamma=sp.Symbol("gamma", real=True),
        epsilon=sp.Symbol("epsilon", nonnegative=True),
        V_e=sp.Symbol("V_e", **pos),
        mu=sp.Symbol("mu", **pos),
    )


def _factored(expr, seed=FACTOR_SEED):
    """``sympy.factor`` with sympy's random generator fixed for the call.

    Multivariate factoring (Wang's algorithm) draws its evaluation points from sympy's
    generator, which a fresh process seeds from the operating system: the factors are
    the same, but the time to find them is not (from one second to minutes for the rates
    below). A fixed seed makes it the same in every process and every chapter; the
    generator's state is restored afterwards.
    """
    from sympy.core import random as sympy_random

    state = sympy_random.rng.getstate()
    sympy_random.seed(seed)
    try:
        return sp.factor(expr)
    finally:
        sympy_random.rng.setstate(state)


def _pythagorean(expr, phi):
    """``expr`` over a common denominator, reduced by ``sin(phi)**2 + cos(phi)**2 = 1``.

    The remainder is taken in sin and in cos; the shorter form is returned."""
    sn, cs = sp.symbols("_sin _cos", real=True)
    num, den = sp.fraction(sp.together(expr.subs({sp.sin(phi): sn, sp.cos(phi): cs})))
    unit = sn**2 + cs**2 - 1
    forms = []
    for var in (sn, cs):
        n, d = (sp.rem(sp.expand(x), unit, var) for x in (num, den))
        forms.append(_factored(sp.cancel(n / d)))
    best = min(forms, key=sp.count_ops)
    return best.subs({sn: sp.sin(phi), cs: sp.cos(phi)})


@cache
def _derived_rates():
    s = hodograph_symbols()
    t = s.t
    C, R, Psi, nu, m = (sp.Function(n, real=True)(t) for n in ("C", "R", "Psi", "nu", "m"))
    phi = nu - Psi
    j_r = sp.Matrix([sp.cos(nu), sp.sin(nu)])
    j_nu = sp.Matrix([-sp.sin(nu), sp.cos(nu)])
    j_R = sp.Matrix([-sp.sin(Psi), sp.cos(Psi)])
    r = s.mu / (C * (C + R * sp.cos(phi)))
    velocity = C * j_nu + R * j_R
    # Osculating conditions: the hodograph velocity is the derivative of the position.
    kinematic = (r * j_r).diff(t) - velocity
    # Newton's law with thrust T at gamma above the local horizon, and the mass flow.
    thrust = (s.T / m) * (sp.sin(s.gamma) * j_r + sp.cos(s.gamma) * j_nu)
    newton = velocity.diff(t) - (-s.mu / r**2 * j_r + thrust)
    functions = (R, C, Psi, nu, m)
    rates = sp.symbols("Rdot Cdot Psidot nudot mdot", real=True)
    # Projections on j_r, j_nu are invariant under a rotation of the inertial frame, so
    # they depend on nu and Psi through phi = nu - Psi only: evaluate them at Psi = 0.
    plain = {f.diff(t): d for f, d in zip(functions, rates, strict=True)}
    values = {R: s.R, C: s.C, Psi: 0, nu: s.phi, m: s.m}
    equations = [
        _pythagorean(e.subs(plain).subs(values), s.phi)
        for e in (kinematic.dot(j_r), kinematic.dot(j_nu), newton.dot(j_r), newton.dot(j_nu))
    ]
    equations.append(m.diff(t).subs(plain) + s.epsilon)
    matrix, forcing = sp.linear_eq_to_matrix(equations, rates)
    out = {}
    # Cramer's rule (adjugate over determinant): no division by a pivot such as sin(phi).
    determinant = _pythagorean(matrix.det(method="berkowitz"), s.phi)
    solution = matrix.adjugate(method="berkowitz") * forcing
    for name, rate in zip(("R", "C", "Psi", "nu", "m"), solution, strict=True):
        out[name] = _pythagorean(rate / determinant, s.phi)
    out["phi"] = _pythagorean(out["nu"] - out["Psi"], s.phi)
    return {n: out[n] for n in STATE_NAMES}


def powered_state_equations():
    """The rates of R, C, Psi, nu, phi, m in time, derived from Newton's law.

    The osculating conditions and the polar components of Newton's law with thrust,
    together with ``dm/dt = -epsilon``, are solved as a linear system for the five rates
    ``R', C', Psi', nu', m'`` (see the module docstring); ``phi' = nu' - Psi'``. These are
    Altman's Tables 1-4 and 1-5 with ``T`` for ``epsilon V_e``.

    Returns
    -------
    dict
        ``{"R": R', "C": C', "Psi": Psi', "nu": nu', "phi": phi', "m": m'}``, sympy
        expressions in the symbols of :func:`hodograph_symbols` (``R, C, phi, m, T, gamma,
        epsilon, mu``). A fresh dictionary on every call (the derivation is cached).

    Examples
    --------
    >>> s = hodograph_symbols()
    >>> rates = powered_state_equations()
    >>> list(rates)
    ['R', 'C', 'Psi', 'nu', 'phi', 'm']
    >>> rates["nu"], rates["m"]
    (C*(C + R*cos(phi))**2/mu, -epsilon)

    The angular momentum ``l/m = mu / C`` changes at the thrust's moment arm, ``r T cos
    gamma / m`` (with ``r = mu / (C (C + R cos phi))``):

    >>> r = s.mu / (s.C * (s.C + s.R * sp.cos(s.phi)))
    >>> sp.simplify(sp.diff(s.mu / s.C, s.C) * rates["C"] - r * s.T * sp.cos(s.gamma) / s.m)
    0
    """
    return dict(_derived_rates())


def in_true_anomaly(rates):
    """The same rates with the true anomaly ``phi`` as the independent variable.

    ``dX/dphi = X' / phi'`` for every state X, and ``dt/dphi = 1 / phi'`` (valid where
    ``phi' != 0``; under a strong thrust ``phi`` can stop and turn back).

    Parameters
    ----------
    rates : dict
        Rates in time, as :func:`powered_state_equations` gives, with a ``"phi"`` entry.

    Returns
    -------
    dict
        ``{"R": dR/dphi, "C": dC/dphi, "Psi": dPsi/dphi, "nu": dnu/dphi, "m": dm/dphi,
        "t": dt/dphi}`` (the entries of ``rates`` other than ``"phi"``, then ``"t"``),
        unsimplified quotients.

    Raises
    ------
    ValueError
        If ``rates`` has no ``"phi"`` entry or it is identically zero.

    Examples
    --------
    A ballistic orbit (T = 0, epsilon = 0): ``dt/dphi = mu / (C (C + R cos phi)**2)``,
    the conic's time law, and the apsidal angle stays fixed:

    >>> s = hodograph_symbols()
    >>> d = in_true_anomaly(powered_state_equations())
    >>> [sp.simplify(d[k].subs({s.T: 0, s.epsilon: 0})) for k in ("Psi", "nu", "t")]
    [0, 1, mu/(C*(C + R*cos(phi))**2)]
    >>> in_true_anomaly({"R": s.R})
    Traceback (most recent call last):
    ...
    ValueError: rates must hold a nonzero 'phi' entry (the rate of the true anomaly); got keys ['R']
    """
    phidot = rates.get("phi")
    if phidot is None or sp.sympify(phidot) == 0:
        raise ValueError(
            "rates must hold a nonzero 'phi' entry (the rate of the true anomaly); "
            f"got keys {list(rates)}"
        )
    out = {k: v / phidot for k, v in rates.items() if k != "phi"}
    out["t"] = 1 / phidot
    return out
