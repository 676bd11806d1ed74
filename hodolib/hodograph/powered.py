"""Integrators of powered planar flight: Cartesian reference and hodographic equations.

Two independent descriptions of the same motion under a thrust program
(:mod:`hodolib.hodograph.thrust`):

- :func:`integrate_cartesian`, the physics reference: ``r'' = -mu r / |r|**3 + (T / m)
  (sin gamma j_r + cos gamma j_nu)``, ``m' = -epsilon``, in inertial Cartesian
  coordinates. It uses none of the hodographic algebra.
- :func:`integrate_hodographic` (time as independent variable) and
  :func:`integrate_hodographic_phi` (the true anomaly), which integrate rates of the
  hodograph parameters ``R, C, Psi, nu, phi, m``: by default those derived from Newton's
  law in :func:`hodolib.hodograph.symbolic.powered_state_equations`, or any other set of
  sympy rates (a transcription of Altman's Tables 1-4 and 1-5, say), lambdified once.

All use scipy's DOP853, stop and restart at every thrust discontinuity (the program's
``switch_times``) and apply the program's ``mass_drops`` there. The state at a switch
time is the state just after it. Several trajectories integrate together as one system
with a shared step and a vectorised right-hand side.
"""

from functools import cache
from typing import NamedTuple

import numpy as np
import sympy as sp
from scipy.integrate import quad, solve_ivp

from hodolib.hodograph.symbolic import hodograph_symbols, in_true_anomaly, powered_state_equations
from hodolib.twobody.validation import finite, positive

__all__ = [
    "HodographicFlight",
    "PoweredFlight",
    "hodographic_rates",
    "integrate_cartesian",
    "integrate_hodographic",
    "integrate_hodographic_phi",
]

_ANGLES = ("Psi", "nu", "phi")

#: Trajectories integrated as one stacked system, with one shared step. Larger sets are
#: integrated in blocks of this size: DOP853 keeps 13 stage arrays of 5 doubles per
#: trajectory, half a megabyte here; at twice the size they leave a core's L2 cache and the
#: time per trajectory grew fourfold (10^4 trajectories, 1 MB of L2 a core).
_BLOCK = 1024


class PoweredFlight(NamedTuple):
    """Samples of a Cartesian powered flight (:func:`integrate_cartesian`).

    Attributes
    ----------
    t : ndarray
        Shape (k,).
    r : ndarray
        Shape (k, 2) or (k, n, 2).
    v : ndarray
        Shape (k, 2) or (k, n, 2).
    m : ndarray
        Shape (k,) or (k, n).
    """

    t: np.ndarray
    r: np.ndarray
    v: np.ndarray
    m: np.ndarray


class HodographicFlight(NamedTuple):
    """Samples of a hodographic powered flight (``integrate_hodographic*``).

    Each attribute has shape (k,) for one trajectory, (k, n) for n.
    """

    t: np.ndarray
    C: np.ndarray
    R: np.ndarray
    Psi: np.ndarray
    phi: np.ndarray
    nu: np.ndarray
    m: np.ndarray


def _check_program(program):
    for name in ("mass_flow", "switch_times", "mass_drops"):
        if not hasattr(program, name) or not callable(program):
            raise ValueError(
                "program must be a thrust program (callable, with mass_flow, switch_times "
                f"and mass_drops; see hodolib.hodograph.thrust); got {program!r}"
            )


def _times(t):
    t = finite("t", t)
    if t.ndim != 1 or t.size < 1 or np.any(np.diff(t) <= 0):
        raise ValueError(f"t must be a 1-D array of increasing times; got {t!r}")
    return t


def _segments(program, start, end):
    """Segment ends between ``start`` and ``end`` at the program's switch times."""
    inner = [x for x in program.switch_times if start < x < end]
    return [start, *inner, end]


def _drop_at(program, time):
    return [f for x, f in program.mass_drops if x == time]


def _inside(t, a, b):
    # Evaluate the program strictly inside the segment, so that the solver's stages at
    # the ends see the burn that holds over the segment, not the one beyond its end.
    return np.clip(t, np.nextafter(a, b), np.nextafter(b, a))


def _mass_budget(program, a, b, m):
    """Raise unless the mass stays positive over [a, b] (the mass flow depends on t only)."""
    flow = float(quad(lambda x: float(np.max(program.mass_flow(x))), a, b, limit=200)[0])
    if np.any(m - flow <= 0.0):
        raise ValueError(
            f"the mass must stay positive; a mass {float(np.min(m))!r} at t = {a!r} is "
            f"exhausted before t = {b!r} (the burn uses {flow!r})"
        )


def _positive_mass(m, t):
    if np.any(m <= 0.0):
        raise ValueError(
            f"the mass must stay positive; it reaches {float(np.min(m))!r} at t = {float(t)!r}"
            " (the burn exhausts the mass)"
        )


def integrate_cartesian(r0, v0, m0, program, t, mu=1.0, rtol=1e-12, atol=1e-12):
    """Planar two-body motion with a thrust program and mass flow, in Cartesian form.

    ``r'' = -mu r / |r|**3 + (T / m) (sin gamma j_r + cos gamma j_nu)`` and ``m' =
    -epsilon(t)``, with ``(T, gamma) = program(t, r, v, m)``, DOP853, restarted at every
    switch time, mass drops applied there.

    Parameters
    ----------
    r0, v0 : array_like
        Position and velocity at ``t[0]``, shape (2,) or (n, 2). The n trajectories are
        integrated as one stacked system with a vectorised right-hand side and one shared
        step (in blocks of 1024 trajectories, which keeps the stepper's arrays in cache).
    m0 : array_like
        Mass at ``t[0]``, > 0, scalar or shape (n,).
    program : thrust program
        See :mod:`hodolib.hodograph.thrust`.
    t : array_like
        Increasing output times; ``t[0]`` is the epoch of ``r0, v0, m0``.
    mu : float, optional
        Gravitational parameter, > 0.
    rtol, atol : float, optional
        DOP853 tolerances.

    Returns
    -------
    PoweredFlight
        ``(t, r, v, m)``, r and v of shape (len(t), 2) (or (len(t), n, 2)).

    Raises
    ------
    ValueError
        For bad inputs, a mass that reaches zero, or a failed integration (collision).

    Examples
    --------
    A circular orbit with no thrust closes after 2 pi; a tangential burn raises it:

    >>> from hodolib.hodograph.thrust import coast, tangential
    >>> f = integrate_cartesian([1.0, 0.0], [0.0, 1.0], 1.0, coast(), [0.0, 2 * np.pi])
    >>> np.round(f.r[-1], 9) + 0.0
    array([1., 0.])
    >>> f = integrate_cartesian([1.0, 0.0], [0.0, 1.0], 1.0, tangential(0.1, 1.0, 0.0, 1.0),
    ...                         [0.0, 1.0, 2.0])
    >>> np.round(f.m, 12).tolist(), bool(np.linalg.norm(f.r[-1]) > 1.0)
    ([1.0, 0.9, 0.9], True)
    >>> integrate_cartesian([1.0, 0.0], [0.0, 1.0], 0.0, coast(), [0.0, 1.0])
    Traceback (most recent call last):
    ...
    ValueError: m0 must lie in (0, inf]; got 0.0
    """
    _check_program(program)
    r0 = finite("r0", r0)
    v0 = finite("v0", v0)
    if r0.shape != v0.shape or r0.shape[-1:] != (2,) or r0.ndim > 2:
        raise ValueError(
            f"r0 and v0 must both have shape (2,) or (n, 2); got {r0.shape} and {v0.shape}"
        )
    single = r0.ndim == 1
    r0, v0 = np.atleast_2d(r0), np.atleast_2d(v0)
    n = r0.shape[0]
    if np.any(np.hypot(r0[:, 0], r0[:, 1]) == 0.0):
        raise ValueError("r0 must be nonzero (the attracting centre is at the origin); got 0")
    m0 = np.broadcast_to(positive("m0", m0), (n,)).astype(float)
    t = _times(t)
    mu = float(positive("mu", mu))
    if n > _BLOCK:
        blocks = [
            integrate_cartesian(
                r0[k : k + _BLOCK],
                v0[k : k + _BLOCK],
                m0[k : k + _BLOCK],
                program,
                t,
                mu,
                rtol,
                atol,
            )
            for k in range(0, n, _BLOCK)
        ]
        return PoweredFlight(
            t, *(np.concatenate([getattr(b, f) for b in blocks], axis=1) for f in "rvm")
        )

    def rhs(a, b):
        def f(time, y):
            r = y[: 2 * n].reshape(n, 2)
            v = y[2 * n : 4 * n].reshape(n, 2)
            m = y[4 * n :]
            _positive_mass(m, time)
            te = _inside(time, a, b)
            thrust, gamma = program(te, r.copy(), v.copy(), m.copy())
            # component arithmetic on whole arrays: with many trajectories the right-hand
            # side, not the stepper, would otherwise dominate
            x, z = r[:, 0], r[:, 1]
            inv_r = 1.0 / np.hypot(x, z)
            along = thrust / m * inv_r  # thrust acceleration over r
            sin_g, cos_g = np.sin(gamma), np.cos(gamma)
            pull = mu * inv_r**3
            dy = np.empty_like(y)
            dy[: 2 * n] = y[2 * n : 4 * n]
            dy[2 * n : 4 * n : 2] = along * (sin_g * x - cos_g * z) - pull * x
            dy[2 * n + 1 : 4 * n : 2] = along * (sin_g * z + cos_g * x) - pull * z
            dy[4 * n :] = -np.broadcast_to(program.mass_flow(te), (n,))
            return dy

        return f

    y = np.concatenate([r0.ravel(), v0.ravel(), m0])
    out = np.empty((t.size, y.size))
    ends = _segments(program, t[0], t[-1])
    for k, (a, b) in enumerate(zip(ends[:-1], ends[1:], strict=True)):
        for frac in _drop_at(program, a) if k > 0 else ():
            y[4 * n :] *= 1.0 - frac
        _mass_budget(program, a, b, y[4 * n :])
        last = k == len(ends) - 2
        sel = (t >= a) & ((t <= b) if last else (t < b))
        sol = _segment(rhs(a, b), a, b, y, t[sel], rtol, atol, "Cartesian")
        out[sel] = sol.y.T[: sel.sum()]
        y = sol.y[:, -1].copy()
        _positive_mass(y[4 * n :], b)
    r = out[:, : 2 * n].reshape(-1, n, 2)
    v = out[:, 2 * n : 4 * n].reshape(-1, n, 2)
    m = out[:, 4 * n :]
    if single:
        r, v, m = r[:, 0], v[:, 0], m[:, 0]
    return PoweredFlight(t, r, v, m)


def _segment(f, a, b, y, t_out, rtol, atol, what):
    """Integrate one segment, sampling ``t_out`` and ending with the state at ``b``."""
    t_eval = t_out if t_out.size and t_out[-1] == b else np.append(t_out, b)
    sol = solve_ivp(f, (a, b), y, method="DOP853", t_eval=t_eval, rtol=rtol, atol=atol)
    if sol.status != 0:
        raise ValueError(f"the {what} integration failed on [{a}, {b}]: {sol.message}")
    return sol


@cache
def _default_rates(independent):
    rates = powered_state_equations()
    return rates if independent == "t" else in_true_anomaly(rates)


def hodographic_rates(rates=None, independent="t"):
    """Lambdify a set of hodographic rates for the integrators (once per set).

    Parameters
    ----------
    rates : dict, optional
        Name -> sympy expression: in time (``independent="t"``) the rates of ``"R", "C",
        "m"`` and at least two of ``"Psi", "nu", "phi"``; in true anomaly
        (``independent="phi"``) ``dX/dphi`` for ``"R", "C", "m", "t"`` and ``"Psi"`` or
        ``"nu"``. The expressions may use the symbols ``R, C, Psi, nu, phi, m, T, gamma,
        epsilon, V_e, mu`` (matched by name). By default those of
        :func:`hodolib.hodograph.symbolic.powered_state_equations` (or their
        :func:`~hodolib.hodograph.symbolic.in_true_anomaly` form).
    independent : {"t", "phi"}

    Returns
    -------
    names : tuple of str
        The integrated states, in order.
    function : callable
        ``function(R, C, Psi, nu, phi, m, T, gamma, epsilon, V_e, mu)`` -> list of rates
        in the order of ``names``.

    Examples
    --------
    >>> names, f = hodographic_rates()
    >>> names
    ('R', 'C', 'Psi', 'nu', 'phi', 'm')
    >>> [round(float(x), 12) for x in f(0.5, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0)]
    [0.0, 0.0, 0.0, 2.25, 2.25, 0.0]
    >>> hodographic_rates({"R": 0, "C": 0, "m": 0})
    Traceback (most recent call last):
    ...
    ValueError: rates in t must give R, C, m and two of Psi, nu, phi; got ['R', 'C', 'm']
    """
    if independent not in ("t", "phi"):
        raise ValueError(f"independent must be 't' or 'phi'; got {independent!r}")
    if rates is None:
        rates = _default_rates(independent)
    s = hodograph_symbols()
    if independent == "t":
        need = ("R", "C", "m")
        ok = all(k in rates for k in need) and sum(k in rates for k in _ANGLES) >= 2
        order = ("R", "C", "Psi", "nu", "phi", "m")
    else:
        need = ("R", "C", "m", "t")
        ok = all(k in rates for k in need) and any(k in rates for k in ("Psi", "nu"))
        order = ("R", "C", "Psi", "nu", "m", "t")
    if not ok:
        if independent == "t":
            what = "R, C, m and two of Psi, nu, phi"
        else:
            what = "R, C, m, t and Psi or nu"
        raise ValueError(f"rates in {independent} must give {what}; got {list(rates)}")
    args = (s.R, s.C, s.Psi, s.nu, s.phi, s.m, s.T, s.gamma, s.epsilon, s.V_e, s.mu)
    by_name = {a.name: a for a in args}
    names = tuple(k for k in order if k in rates)
    exprs = []
    for k in names:
        e = sp.sympify(rates[k])
        unknown = sorted(x.name for x in e.free_symbols if x.name not in by_name)
        if unknown:
            raise ValueError(
                f"the rate of {k} uses {unknown[0]!r}; allowed symbols: {', '.join(by_name)}"
            )
        exprs.append(e.subs({x: by_name[x.name] for x in e.free_symbols}))
    return names, sp.lambdify(args, exprs, "numpy")


def _hodograph_to_state(C, R, Psi, phi, mu):
    nu = phi + Psi
    rad = mu / (C * (C + R * np.cos(phi)))
    r = rad[:, None] * np.stack([np.cos(nu), np.sin(nu)], -1)
    v = C[:, None] * np.stack([-np.sin(nu), np.cos(nu)], -1)
    v = v + R[:, None] * np.stack([-np.sin(Psi), np.cos(Psi)], -1)
    return r, v


def _initial(C0, R0, Psi0, phi0, m0):
    C0 = positive("C0", C0)
    R0 = positive("R0", R0)
    Psi0 = finite("Psi0", Psi0)
    phi0 = finite("phi0", phi0)
    m0 = positive("m0", m0)
    arrays = np.broadcast_arrays(C0, R0, Psi0, phi0, m0)
    single = arrays[0].ndim == 0
    C0, R0, Psi0, phi0, m0 = (np.atleast_1d(a).astype(float).ravel() for a in arrays)
    bad = C0 + R0 * np.cos(phi0) <= 0
    if bad.any():
        raise ValueError(
            "phi0 must satisfy C0 + R0 cos(phi0) > 0 (inside the asymptotes); got phi0 = "
            f"{float(phi0[bad][0])!r}"
        )
    return single, C0, R0, Psi0, phi0, m0


def _angles(values, names):
    """Complete Psi, nu, phi from those integrated (nu = phi + Psi, eq. 1-94)."""
    if "Psi" not in names:
        values["Psi"] = values["nu"] - values["phi"]
    if "nu" not in names:
        values["nu"] = values["phi"] + values["Psi"]
    if "phi" not in names:
        values["phi"] = values["nu"] - values["Psi"]
    return values


def _evaluate(function, values, program, t, mu):
    _positive_mass(values["m"], np.min(t))
    r, v = _hodograph_to_state(values["C"], values["R"], values["Psi"], values["phi"], mu)
    thrust, gamma = program(t, r, v, values["m"].copy())
    eps = np.broadcast_to(program.mass_flow(t), thrust.shape)
    with np.errstate(divide="ignore", invalid="ignore"):
        # V_e multiplies epsilon wherever it appears; any finite value serves when off.
        v_e = np.where(eps > 0, thrust / np.where(eps > 0, eps, 1.0), 0.0)
    return function(
        values["R"], values["C"], values["Psi"], values["nu"], values["phi"],
        values["m"], thrust, gamma, eps, v_e, mu,
    )  # fmt: skip


def integrate_hodographic(
    C0, R0, Psi0, phi0, m0, program, t, mu=1.0, rtol=1e-12, atol=1e-12, rates=None
):
    """Integrate the hodographic equations of motion (Table 1-4) in time.

    Parameters
    ----------
    C0, R0 : array_like
        Hodograph parameters at ``t[0]``, > 0 (R0 = 0, the circle, is a singular point of
        the apsidal-angle rate), scalar or shape (n,).
    Psi0, phi0 : array_like
        Apsidal angle and true anomaly at ``t[0]``, with ``C0 + R0 cos(phi0) > 0``.
    m0 : array_like
        Mass at ``t[0]``, > 0.
    program : thrust program
        See :mod:`hodolib.hodograph.thrust`; it receives the osculating state r, v.
    t : array_like
        Increasing output times; ``t[0]`` is the epoch.
    mu : float, optional
        Gravitational parameter, > 0.
    rtol, atol : float, optional
        DOP853 tolerances.
    rates : dict, optional
        Rates in t to integrate instead of the derived ones (see
        :func:`hodographic_rates`).

    Returns
    -------
    HodographicFlight
        ``(t, C, R, Psi, phi, nu, m)``; the angles are not wrapped.

    Examples
    --------
    A coast keeps C, R and Psi and advances phi as Kepler's law does (the period of the
    orbit C = 1, R = 0.5 is 2 pi a**1.5 with a = 4/3):

    >>> from hodolib.hodograph.thrust import coast
    >>> period = 2 * np.pi * (4 / 3) ** 1.5
    >>> f = integrate_hodographic(1.0, 0.5, 0.0, 0.0, 1.0, coast(), [0.0, period])
    >>> round(float(f.phi[-1] / np.pi), 9), float(f.C[-1]), float(f.R[-1])
    (2.0, 1.0, 0.5)
    """
    _check_program(program)
    single, C0, R0, Psi0, phi0, m0 = _initial(C0, R0, Psi0, phi0, m0)
    t = _times(t)
    mu = float(positive("mu", mu))
    names, function = hodographic_rates(rates, "t")
    n = C0.size
    init = {"R": R0, "C": C0, "Psi": Psi0, "nu": phi0 + Psi0, "phi": phi0, "m": m0}
    k_m = names.index("m")

    def rhs(a, b):
        def f(time, y):
            values = _angles(dict(zip(names, y.reshape(len(names), n), strict=True)), names)
            out = _evaluate(function, values, program, _inside(time, a, b), mu)
            return np.concatenate([np.broadcast_to(o, (n,)) for o in out])

        return f

    y = np.concatenate([init[k] for k in names])
    out = np.empty((t.size, y.size))
    ends = _segments(program, t[0], t[-1])
    for k, (a, b) in enumerate(zip(ends[:-1], ends[1:], strict=True)):
        for frac in _drop_at(program, a) if k > 0 else ():
            y[k_m * n : (k_m + 1) * n] *= 1.0 - frac
        _mass_budget(program, a, b, y[k_m * n : (k_m + 1) * n])
        last = k == len(ends) - 2
        sel = (t >= a) & ((t <= b) if last else (t < b))
        sol = _segment(rhs(a, b), a, b, y, t[sel], rtol, atol, "hodographic")
        out[sel] = sol.y.T[: sel.sum()]
        y = sol.y[:, -1].copy()
        _positive_mass(y[k_m * n : (k_m + 1) * n], b)
    values = _angles({k: out[:, i * n : (i + 1) * n] for i, k in enumerate(names)}, names)
    cols = [values[k] for k in ("C", "R", "Psi", "phi", "nu", "m")]
    if single:
        cols = [c[:, 0] for c in cols]
    return HodographicFlight(t, *cols)


def integrate_hodographic_phi(
    C0, R0, Psi0, phi0, m0, program, phi, t0=0.0, mu=1.0, rtol=1e-12, atol=1e-12, rates=None
):
    """Integrate the hodographic equations with the true anomaly as independent variable.

    ``dX/dphi = X' / phi'`` for ``R, C, Psi`` (or ``nu``), ``m`` and the time ``t``
    (:func:`hodolib.hodograph.symbolic.in_true_anomaly`). The integration stops at each
    switch time of the program (an event on ``t``), applies the mass drops and restarts.

    Parameters
    ----------
    C0, R0, Psi0, phi0, m0, program, mu, rtol, atol
        As :func:`integrate_hodographic`; here ``phi0`` is ``phi[0]`` for every
        trajectory, so it must be a scalar equal to it.
    phi : array_like
        Increasing output true anomalies, ``phi[0]`` the initial one; the true anomaly
        must keep increasing (``phi' > 0``) over the arc.
    t0 : float, optional
        The time at ``phi[0]``.
    rates : dict, optional
        Rates in phi to integrate instead of the derived ones (see
        :func:`hodographic_rates`).

    Returns
    -------
    HodographicFlight
        ``(t, C, R, Psi, phi, nu, m)``, with ``t`` the time reached at each ``phi``.

    Raises
    ------
    ValueError
        For bad inputs, or where the true anomaly stops increasing.

    Examples
    --------
    Half a revolution of a coast from periapsis takes half the period:

    >>> from hodolib.hodograph.thrust import coast
    >>> f = integrate_hodographic_phi(1.0, 0.5, 0.0, 0.0, 1.0, coast(), [0.0, np.pi])
    >>> round(float(f.t[-1] / (np.pi * (4 / 3) ** 1.5)), 9)
    1.0
    """
    _check_program(program)
    phi = _times(phi)
    single, C0, R0, Psi0, phi0, m0 = _initial(C0, R0, Psi0, phi0, m0)
    if np.any(phi0 != phi[0]):
        raise ValueError(f"phi0 must equal phi[0] = {phi[0]!r}; got {phi0!r}")
    t0 = float(finite("t0", t0))
    mu = float(positive("mu", mu))
    names, function = hodographic_rates(rates, "phi")
    n = C0.size
    init = {"R": R0, "C": C0, "Psi": Psi0, "nu": phi0 + Psi0, "m": m0, "t": np.full(n, t0)}
    k_m, k_t = names.index("m"), names.index("t")
    angle_names = tuple(k for k in names if k in _ANGLES) + ("phi",)

    def rhs(a, b):
        def f(x, y):
            parts = y.reshape(len(names), n)
            values = dict(zip(names, parts, strict=True))
            values["phi"] = np.full(n, x)
            values = _angles(values, angle_names)
            times = _inside(values["t"], a, b)
            out = _evaluate(function, values, program, times, mu)
            out = [np.broadcast_to(o, (n,)) for o in out]
            if not np.all(np.isfinite(out[k_t])) or np.any(out[k_t] <= 0):
                raise ValueError(
                    f"the true anomaly must keep increasing (dt/dphi > 0); at phi = {x!r} "
                    f"dt/dphi = {float(np.min(out[k_t]))!r}"
                )
            return np.concatenate(out)

        return f

    y = np.concatenate([init[k] for k in names])
    out = np.empty((phi.size, y.size))
    done = np.zeros(phi.size, bool)
    x, a = phi[0], t0
    switches = [s for s in program.switch_times if s > t0]
    first = True
    while True:
        if not first:
            for frac in _drop_at(program, a):
                y[k_m * n : (k_m + 1) * n] *= 1.0 - frac
        first = False
        b = switches[0] if switches else np.inf
        events = None
        if np.isfinite(b):

            def reach(xx, yy, b=b):
                return np.min(yy[k_t * n : (k_t + 1) * n]) - b

            reach.terminal = True
            reach.direction = 1
            events = reach
        todo = (~done) & (phi >= x)
        sol = solve_ivp(
            rhs(a, b), (x, phi[-1]), y, method="DOP853", t_eval=phi[todo], rtol=rtol,
            atol=atol, events=events,
        )  # fmt: skip
        if sol.status == -1:
            raise ValueError(f"the hodographic integration in phi failed: {sol.message}")
        got = np.isin(phi, sol.t) & todo
        out[got] = sol.y.T[np.searchsorted(sol.t, phi[got])]
        done |= got
        if sol.status != 1:
            break
        x, y = sol.t_events[0][0], sol.y_events[0][0].copy()
        if n > 1 and np.ptp(y[k_t * n : (k_t + 1) * n]) > 0:
            raise ValueError(
                "trajectories integrated together in phi must reach a switch time at the "
                "same phi; integrate them one by one"
            )
        y[k_t * n : (k_t + 1) * n] = b
        a = b
        switches = switches[1:]
    _positive_mass(out[:, k_m * n : (k_m + 1) * n], out[-1, k_t * n])
    values = {k: out[:, i * n : (i + 1) * n] for i, k in enumerate(names)}
    values["phi"] = np.broadcast_to(phi[:, None], (phi.size, n)).copy()
    values = _angles(values, angle_names)
    cols = [values[k] for k in ("t", "C", "R", "Psi", "phi", "nu", "m")]
    if single:
        cols = [c[:, 0] for c in cols]
    return HodographicFlight(*cols)
