"""Reference orbits and measured kinematics, shared by the checks of Altman's Section 1.

Five planar ballistic orbits, from near-circular to hyperbolic, and two powered arcs (one
through a periapsis), with the quantities the report's equations speak of measured on
each: the integrated states, Kepler's solution, the conic's time law, the polar
kinematics (r, nu and their rates, the polar velocity and acceleration components), the
osculating hodograph parameters, apsidal axes and their rates (Section 1.4), and the
hodograph rates of a Cartesian powered flight, all by central differences; the powered
flights of Section 1.7, with the torque and power of their thrust and the quadratures of
a transcribed equation's integrals along them; the state
variables of Section 3 and their rates on a computed motion; and the
extremal arcs of Section 2, on which Altman's state and adjoints are measured through
Lawden's primer vector. A check evaluates
a transcribed equation on these values with :func:`hodolib.numerics.lambdified.equation_sides`.

The orbits are given by conic elements and started from the state that
:func:`hodolib.twobody.conics.elements_to_state` gives, so that nothing here uses the
hodograph formulas being checked.
"""

import numpy as np
import sympy as sp
from scipy.integrate import cumulative_simpson
from sympy.core.function import AppliedUndef

from hodolib.hodograph import thrust as programs
from hodolib.hodograph.optimal import hamiltonian
from hodolib.hodograph.osculating import (
    cumulative_integral,
    quadrature_points,
    sampled_flight,
    thrust_vector,
)
from hodolib.hodograph.parameters import hodograph_parameters, hodograph_state
from hodolib.hodograph.powered import integrate_cartesian
from hodolib.hodograph.primer import measured_extremal
from hodolib.hodograph.velocity import polar_unit_vectors
from hodolib.numerics.differences import central_difference, stencil_derivative, stencil_points
from hodolib.twobody.conics import (
    eccentricity_vector,
    elements_to_state,
    mean_motion,
    mean_to_true,
    propagate_kepler,
    radius,
    true_to_mean,
)
from hodolib.twobody.integrator import integrate_two_body, two_body_acceleration
from hodolib.twobody.validation import finite, positive

__all__ = [
    "EXTREMAL_ARCS",
    "INTEGRAL_FLIGHTS",
    "JRN",
    "JRR",
    "PERIAPSIS_ARC",
    "POWERED_ARC",
    "REFERENCE_ORBITS",
    "RXT",
    "RXV",
    "TDV",
    "fitted_conic",
    "flight_point_values",
    "flight_quadratures",
    "measured_constants",
    "measured_extremal_arc",
    "measured_hodograph_rates",
    "measured_integral_flight",
    "measured_kinematics",
    "measured_program_kinematics",
    "measured_state_rates",
    "periapsis_arc_states",
    "polar_kinematics",
    "program_states",
    "powered_states",
    "reference_motions",
    "reference_orbit",
    "thrust_acceleration",
]

#: The ballistic reference orbits, by semi-latus rectum p, eccentricity e, apsidal angle
#: Psi, true anomaly phi0 at t = 0, gravitational parameter mu and the time span T
#: (more than a revolution, or through periapsis for the open orbits). O1 is Altman's
#: reference ellipse C = 1, R = 0.5.
REFERENCE_ORBITS = {
    "near-circular": dict(p=1.0, e=1e-4, Psi=0.4, phi0=0.5, mu=1.0, T=7.0),
    "e = 0.5 (O1)": dict(p=1.0, e=0.5, Psi=0.0, phi0=1.0, mu=1.0, T=12.0),
    "e = 0.2, mu = 2": dict(p=1.5, e=0.2, Psi=2.0, phi0=-2.0, mu=2.0, T=10.0),
    "near-parabolic": dict(p=1.0, e=0.99, Psi=-0.6, phi0=-1.5, mu=1.0, T=3.0),
    "hyperbolic": dict(p=1.0, e=1.5, Psi=1.0, phi0=-1.2, mu=1.0, T=3.0),
}

#: The powered arc, O1 from phi0 = 1 (Psi = 0, mu = 1), a constant thrust acceleration
#: ``thrust`` at ``gamma`` rad above the local horizon, for ``T`` time units.
POWERED_ARC = dict(C=1.0, R=0.5, phi0=1.0, thrust=0.05, gamma=0.3, T=8.0)


def _case(table, case):
    """The entry of a table of reference cases, or a ValueError naming the valid keys."""
    if case not in table:
        names = ", ".join(map(repr, table))
        raise ValueError(f"case must be one of {names}; got {case!r}")
    return table[case]


def reference_orbit(case, samples=41):
    """One reference orbit: initial state, integrated samples, Kepler's solution, time law.

    Parameters
    ----------
    case : str
        A key of :data:`REFERENCE_ORBITS`.
    samples : int
        Number of equally spaced times in [0, T].

    Returns
    -------
    dict
        The elements, and ``r0, v0`` (the initial state), ``t``, ``r, v`` (DOP853 at
        rtol = atol = 1e-12), ``kepler`` (``t -> (r, v)`` by universal variables),
        ``phi`` (the true anomaly from Kepler's equation), ``r_conic`` (the conic's
        radius at ``phi``), and the constants per unit mass ``ell_m = X Ydot - Y Xdot``,
        ``h_m = V**2 - 2 mu / r`` with ``C = mu / ell_m``, ``R = sqrt(h_m + C**2)``, all
        measured at t = 0.

    Examples
    --------
    >>> o = reference_orbit("e = 0.5 (O1)", samples=3)
    >>> round(float(o["C"]), 12), round(float(o["R"]), 12), o["r"].shape
    (1.0, 0.5, (3, 2))
    >>> reference_orbit("circle")
    Traceback (most recent call last):
    ...
    ValueError: case must be one of 'near-circular', 'e = 0.5 (O1)', 'e = 0.2, mu = 2', 'near-parabolic', 'hyperbolic'; got 'circle'
    """  # noqa: E501
    o = dict(_case(REFERENCE_ORBITS, case))
    r3, v3 = elements_to_state(o["p"], o["e"], 0.0, 0.0, o["Psi"], o["phi0"], o["mu"])
    r0, v0 = r3[:2], v3[:2]
    o.update(r0=r0, v0=v0, t=np.linspace(0.0, o["T"], samples))
    o["r"], o["v"] = integrate_two_body(r0, v0, o["t"], o["mu"])
    o["kepler"] = lambda tt: propagate_kepler(r0, v0, tt, o["mu"])
    n = mean_motion(o["p"], o["e"], o["mu"])
    o["phi"] = mean_to_true(true_to_mean(o["phi0"], o["e"]) + n * o["t"], o["e"])
    o["r_conic"] = radius(o["p"], o["e"], o["phi"])
    o["ell_m"] = r0[0] * v0[1] - r0[1] * v0[0]
    o["h_m"] = v0 @ v0 - 2 * o["mu"] / np.hypot(*r0)
    o["C"] = o["mu"] / o["ell_m"]
    o["R"] = np.sqrt(o["h_m"] + o["C"] ** 2)
    return o


def thrust_acceleration(t, r, v, thrust=POWERED_ARC["thrust"], gamma=POWERED_ARC["gamma"]):
    """Constant thrust acceleration at ``gamma`` above the local horizon (Fig. 1-9's gamma).

    ``thrust (cos gamma j_nu + sin gamma j_r)``, the signature that
    :func:`hodolib.twobody.integrator.integrate_two_body` takes as ``acceleration``.

    Examples
    --------
    >>> thrust_acceleration(0.0, np.array([2.0, 0.0]), None, thrust=1.0, gamma=0.0)
    array([0., 1.])
    """
    r = finite("r", r)
    j_r = r / np.linalg.norm(r, axis=-1, keepdims=True)
    j_nu = np.stack([-j_r[..., 1], j_r[..., 0]], axis=-1)
    return thrust * (np.cos(gamma) * j_nu + np.sin(gamma) * j_r)


def powered_states(t):
    """States ``(r, v)`` of :data:`POWERED_ARC` at times ``t`` (DOP853, rtol = atol = 1e-13).

    Examples
    --------
    >>> r, v = powered_states(np.array([0.0, 1.0]))
    >>> r.shape, bool(np.linalg.norm(v[1]) != np.linalg.norm(v[0]))
    ((2, 2), True)
    """
    a = POWERED_ARC
    r0, v0 = hodograph_state(a["C"], a["R"], 0.0, a["phi0"])
    return integrate_two_body(r0, v0, t, acceleration=thrust_acceleration, rtol=1e-13, atol=1e-13)


def _lifted(a, reference):
    """Angles ``a`` moved by whole turns to lie within half a turn of ``reference``."""
    return reference + np.angle(np.exp(1j * (a - reference)))


def _lifted_angle(xy, reference):
    return _lifted(np.arctan2(xy[..., 1], xy[..., 0]), reference)


def polar_kinematics(states, t, h1, h2, mu=1.0, thrust=None):
    """Polar and Cartesian kinematics of a motion, measured by central differences.

    Parameters
    ----------
    states : callable
        ``states(t) -> (r, v)``, each shape (len(t), 2), for an array of times.
    t : array_like
        Times at which to measure.
    h1, h2 : float
        Steps of the fourth-order central differences for first and second derivatives.
    mu : float
        Gravitational parameter of the force model.
    thrust : callable, optional
        ``thrust(t, r, v)``, the rest of the force model (its acceleration).

    Returns
    -------
    dict
        By symbol name: ``X, Y, Xdot, Ydot`` (the states), ``Xdot_fd, Ydot_fd, Xddot,
        Yddot`` (differences of the position), ``r, nu`` and ``rdot, rddot, nudot,
        nuddot`` (differences), ``V_r, V_nu`` (projections of the velocity on ``j_r,
        j_nu``) and their differences ``Vdot_r, Vdot_nu``, ``A_r, A_nu`` (projections of
        the force model's acceleration), and ``acc, vel, j_r, j_nu`` (vectors), ``mu``.

    Examples
    --------
    A circular orbit: r constant, nudot = 1, A_r = -1.

    >>> k = polar_kinematics(lambda tt: propagate_kepler([1.0, 0.0], [0.0, 1.0], tt),
    ...                      np.array([0.5]), 1e-3, 2e-3)
    >>> [round(float(k[s][0]), 8) + 0.0 for s in ("rdot", "nudot", "A_r", "A_nu")]
    [0.0, 1.0, -1.0, 0.0]
    """
    t = finite("t", t)
    h1, h2 = float(positive("h1", h1)), float(positive("h2", h2))
    r_vec, v_vec = states(t)
    rn = np.linalg.norm(r_vec, axis=-1)
    nu_c = np.arctan2(r_vec[..., 1], r_vec[..., 0])
    j_r, j_nu = polar_unit_vectors(nu_c)

    def radius_of(tt):
        return np.linalg.norm(states(tt)[0], axis=-1)

    def angle_of(tt):
        return _lifted_angle(states(tt)[0], nu_c)

    def v_polar(tt):
        rr, vv = states(tt)
        jr, jn = polar_unit_vectors(_lifted_angle(rr, nu_c))
        return np.stack([np.sum(vv * jr, -1), np.sum(vv * jn, -1)], -1)

    acc = two_body_acceleration(r_vec, mu)
    if thrust is not None:
        acc = acc + thrust(t, r_vec, v_vec)
    rates = central_difference(v_polar, t, h1)
    pos_dd = central_difference(lambda tt: states(tt)[0], t, h2, derivative=2)
    pos_d = central_difference(lambda tt: states(tt)[0], t, h1)
    return {
        "X": r_vec[..., 0],
        "Y": r_vec[..., 1],
        "Xdot": v_vec[..., 0],
        "Ydot": v_vec[..., 1],
        "Xdot_fd": pos_d[..., 0],
        "Ydot_fd": pos_d[..., 1],
        "Xddot": pos_dd[..., 0],
        "Yddot": pos_dd[..., 1],
        "r": rn,
        "nu": nu_c,
        "rdot": central_difference(radius_of, t, h1),
        "rddot": central_difference(radius_of, t, h2, derivative=2),
        "nudot": central_difference(angle_of, t, h1),
        "nuddot": central_difference(angle_of, t, h2, derivative=2),
        "V_r": np.sum(v_vec * j_r, -1),
        "V_nu": np.sum(v_vec * j_nu, -1),
        "Vdot_r": rates[..., 0],
        "Vdot_nu": rates[..., 1],
        "A_r": np.sum(acc * j_r, -1),
        "A_nu": np.sum(acc * j_nu, -1),
        "acc": acc,
        "vel": v_vec,
        "j_r": j_r,
        "j_nu": j_nu,
        "mu": mu,
    }


#: A powered arc through a periapsis, where the solved constraint (1-72B) is singular
#: (the thrust of :data:`POWERED_ARC` from O1 at ``phi0``, for ``T`` time units, integrated
#: at ``rtol = atol = tol``).
PERIAPSIS_ARC = dict(C=1.0, R=0.5, phi0=-1.5, T=4.0, tol=5e-14)


def periapsis_arc_states(t):
    """States ``(r, v)`` of :data:`PERIAPSIS_ARC` at times ``t`` (DOP853).

    Examples
    --------
    >>> r, v = periapsis_arc_states(np.array([0.0, 2.0]))
    >>> hp = hodograph_parameters(r, v)
    >>> bool(hp.phi[0] < 0 < hp.phi[1]), bool(hp.C[1] != hp.C[0])
    (True, True)
    """
    a = PERIAPSIS_ARC
    r0, v0 = hodograph_state(a["C"], a["R"], 0.0, a["phi0"])
    return integrate_two_body(
        r0, v0, t, acceleration=thrust_acceleration, rtol=a["tol"], atol=a["tol"]
    )


def _cached(states):
    """The states of a motion, computed once for each array of times asked for."""
    memo = {}

    def states_at(times):
        key = np.asarray(times, float).tobytes()
        if key not in memo:
            memo[key] = states(times)
        return memo[key]

    return states_at


def measured_kinematics(states, t, h1, h2, mu=1.0, thrust=None):
    """The quantities of the hodographic equations of motion, measured on a computed motion.

    Extends :func:`polar_kinematics` with the hodograph
    parameters of the osculating orbit and the apsidal axes, each measured without the
    formulas of Section 1.4: ``C, R, Psi, phi`` from
    :func:`hodolib.hodograph.parameters.hodograph_parameters` of the state; ``jbar_x``
    the direction of the eccentricity vector, ``jbar_y`` that of ``R = V - C j_nu``; the
    rotating coordinates ``x = r . j_x``, ``y = r . j_y`` and the
    velocity components ``alpha = V . j_x``, ``beta = V . j_y``. Their rates are central
    differences (fourth order) of these measurements along the motion, with the angles
    made continuous.

    Parameters
    ----------
    states : callable
        ``states(t) -> (r, v)``, each of shape ``(len(t), 2)``; called once per array of
        times.
    t : array_like
        Times at which to measure.
    h1, h2 : float
        Steps of the first and second differences.
    mu : float, optional
        Gravitational parameter.
    thrust : callable, optional
        ``thrust(t, r, v)``, the rest of the force model.

    Returns
    -------
    dict
        The values of :func:`polar_kinematics` and, by
        symbol name, ``C, R, Psi, phi, x, y, alpha, beta``, their rates ``Cdot, ...,
        betadot``, ``Psiddot, xddot, yddot``, the vectors ``jbar_x, jbar_y, jdot_x,
        jdot_y, jdot_r, jdot_nu`` (shape (n, 2)), the apsidal components ``A_x, A_y`` of
        the force model's acceleration and its magnitude ``A``.

    Examples
    --------
    On the reference ellipse the hodograph parameters are constant and ``alpha = -C sin
    phi``:

    >>> from hodolib.twobody.conics import propagate_kepler
    >>> r0, v0 = hodograph_state(1.0, 0.5, 0.0, 1.0)
    >>> k = measured_kinematics(lambda tt: propagate_kepler(r0, v0, tt), np.array([0.5]),
    ...                         2.5e-4, 1.5e-3)
    >>> [round(float(k[s][0]), 9) + 0.0 for s in ("Cdot", "Rdot", "Psidot")]
    [0.0, 0.0, 0.0]
    >>> round(float(k["alpha"][0] + k["C"][0] * np.sin(k["phi"][0])), 12) + 0.0
    0.0
    """
    states = _cached(states)
    t = finite("t", t)
    k = polar_kinematics(states, t, h1, h2, mu, thrust=thrust)
    first = hodograph_parameters(*states(t), mu)

    def track(tt):
        r, v = states(tt)
        hp = hodograph_parameters(r, v, mu)
        Psi, phi = _lifted(hp.Psi, first.Psi), _lifted(hp.phi, first.phi)
        rn = np.linalg.norm(r, axis=-1, keepdims=True)
        radial = np.sum(r * v, -1, keepdims=True)
        e_vec = (np.sum(v * v, -1, keepdims=True) - mu / rn) * r - radial * v
        j_x = e_vec / np.linalg.norm(e_vec, axis=-1, keepdims=True)
        j_r, j_nu = polar_unit_vectors(np.arctan2(r[:, 1], r[:, 0]))
        R_vec = v - hp.C[:, None] * j_nu
        j_y = R_vec / np.linalg.norm(R_vec, axis=-1, keepdims=True)
        scalars = [hp.C, hp.R, Psi, phi, np.sum(r * j_x, -1), np.sum(r * j_y, -1)]
        scalars += [np.sum(v * j_x, -1), np.sum(v * j_y, -1)]
        return np.concatenate([np.stack(scalars, -1), j_x, j_y, j_r, j_nu], -1)

    base = track(t)
    d1 = central_difference(track, t, h1)
    d2 = central_difference(track, t, h2, derivative=2)
    names = ["C", "R", "Psi", "phi", "x", "y", "alpha", "beta"]
    k.update({n: base[:, i] for i, n in enumerate(names)})
    k.update({n + "dot": d1[:, i] for i, n in enumerate(names)})
    k.update(Psiddot=d2[:, 2], xddot=d2[:, 4], yddot=d2[:, 5])
    k.update(jbar_x=base[:, 8:10], jbar_y=base[:, 10:12])
    k.update(jdot_x=d1[:, 8:10], jdot_y=d1[:, 10:12], jdot_r=d1[:, 12:14], jdot_nu=d1[:, 14:16])
    k.update(A_x=np.sum(k["acc"] * k["jbar_x"], -1), A_y=np.sum(k["acc"] * k["jbar_y"], -1))
    k["A"] = np.linalg.norm(k["acc"], axis=-1)
    return k


def measured_program_kinematics(r0, v0, m0, program, t, h1, h2, mu=1.0, tol=1e-13):
    """:func:`measured_kinematics` of a flight under a thrust program, with its mass.

    The flight starts at ``t = 0`` from ``r0, v0, m0`` and is integrated by
    :func:`hodolib.hodograph.powered.integrate_cartesian` (``rtol = atol = tol``) to each
    array of times the differences ask for; the force model's thrust acceleration is
    ``(T / m)(sin gamma j_r + cos gamma j_nu)`` with ``(T, gamma)`` from the program and
    ``m`` the integrated mass.

    Parameters
    ----------
    r0, v0, m0, program
        The initial state (position and velocity of shape (2,), mass > 0) and the thrust
        program (:mod:`hodolib.hodograph.thrust`); the times ``t - 2 h`` to ``t + 2 h``
        must not straddle one of its switch times (a difference across a corner is
        meaningless).
    t : array_like
        Increasing times, all later than ``2 max(h1, h2)``.
    h1, h2, mu
        As for :func:`measured_kinematics`.
    tol : float, optional
        Integration tolerances.

    Returns
    -------
    dict
        As :func:`measured_kinematics`, and ``m``, the mass at ``t``.

    Examples
    --------
    >>> from hodolib.hodograph.thrust import tangential
    >>> r0, v0 = hodograph_state(1.0, 0.5, 0.0, 1.0)
    >>> k = measured_program_kinematics(r0, v0, 1.0, tangential(0.05, 1.0), [1.0, 2.0],
    ...                                 1e-3, 5e-3)
    >>> [round(float(m), 12) for m in k["m"]], bool(np.all(k["Cdot"] < 0))
    ([0.95, 0.9], True)
    """
    t = finite("t", t)
    if t.ndim != 1 or np.any(t <= 2 * max(h1, h2)) or np.any(np.diff(t) <= 0):
        raise ValueError(
            f"t must be increasing and later than 2 max(h1, h2) = {2 * max(h1, h2):g}; got {t}"
        )

    @_cached
    def flight(times):
        return integrate_cartesian(
            r0, v0, m0, program, np.r_[0.0, times], mu=mu, rtol=tol, atol=tol
        )

    def states(times):
        f = flight(times)
        return f.r[1:], f.v[1:]

    def thrust(times, r, v):
        m = flight(times).m[1:]
        T, gamma = program(times, r, v, m)
        j_r, j_nu = polar_unit_vectors(np.arctan2(r[:, 1], r[:, 0]))
        return (T / m)[:, None] * (np.sin(gamma)[:, None] * j_r + np.cos(gamma)[:, None] * j_nu)

    k = measured_kinematics(states, t, h1, h2, mu, thrust=thrust)
    k["m"] = flight(t).m[1:]
    return k


def reference_motions():
    """The measured motions of the checks of Section 1.4: five orbits and two powered arcs.

    The five reference orbits of :data:`REFERENCE_ORBITS`
    (Kepler's solution, steps ``h1 = 2.5e-4``, ``h2 = 1.5e-3``), with the true anomaly
    ``phi_law`` of the conic's time law and its rate ``phidot_law``; the powered arc of
    :data:`POWERED_ARC` and :data:`PERIAPSIS_ARC` (41
    samples, steps ``1e-3``, ``5e-3``).

    Returns
    -------
    orbits : dict
        :func:`reference_orbit` by case.
    motions : dict
        :func:`measured_kinematics` by case: the orbits' names, ``"powered arc"`` and
        ``"powered through periapsis"``.
    """
    orbits = {case: reference_orbit(case) for case in REFERENCE_ORBITS}
    motions = {}
    for case, o in orbits.items():
        k = measured_kinematics(o["kepler"], o["t"], 2.5e-4, 1.5e-3, o["mu"])
        n, m0 = mean_motion(o["p"], o["e"], o["mu"]), true_to_mean(o["phi0"], o["e"])

        def time_law(times, n=n, m0=m0, e=o["e"]):
            return np.unwrap(mean_to_true(m0 + n * times, e))

        k.update(phi_law=time_law(o["t"]), phidot_law=central_difference(time_law, o["t"], 5e-4))
        motions[case] = k
    for case, states, span in (
        ("powered arc", powered_states, POWERED_ARC["T"]),
        ("powered through periapsis", periapsis_arc_states, PERIAPSIS_ARC["T"]),
    ):
        tt = np.linspace(0.0, span, 41)
        motions[case] = measured_kinematics(states, tt, 1e-3, 5e-3, 1.0, thrust=thrust_acceleration)
    return orbits, motions


def fitted_conic(r):
    """The conic through measured positions: p, e, Psi from ``1/r = (1 + e cos(nu - Psi))/p``.

    A linear least-squares fit of ``1/r = a + b cos nu + c sin nu``; it measures the
    eccentricity and the apsidal line of a computed orbit without any element formula.

    Parameters
    ----------
    r : array_like
        Positions, shape (n, 2), n >= 3, at distinct polar angles.

    Returns
    -------
    p, e, Psi : float

    Examples
    --------
    >>> nu = np.linspace(0.0, 3.0, 7)
    >>> rad = 1.0 / (1 + 0.5 * np.cos(nu - 0.3))
    >>> [round(x, 12) for x in fitted_conic(np.stack([rad * np.cos(nu), rad * np.sin(nu)], -1))]
    [1.0, 0.5, 0.3]
    """
    r = finite("r", r)
    nu = np.arctan2(r[:, 1], r[:, 0])
    design = np.column_stack([np.ones_like(nu), np.cos(nu), np.sin(nu)])
    (a, b, c), *_ = np.linalg.lstsq(design, 1 / np.linalg.norm(r, axis=1), rcond=None)
    return float(1 / a), float(np.hypot(b, c) / a), float(np.arctan2(c, b))


def measured_constants(orbit, m):
    """The values of the integrals' symbols on an integrated reference orbit.

    ``ell`` and ``h`` are the angular momentum and energy constants of a spacecraft of
    mass ``m`` (``ell = m (X Ydot - Y Xdot)``, ``h = m (V**2 - 2 mu / r)``, measured at
    t = 0), beside ``m``, ``mu`` and the integrated ``V, r, X, Y, Xdot, Ydot`` at every
    sample, by symbol name, for :func:`hodolib.numerics.lambdified.equation_sides`.

    Examples
    --------
    >>> vals = measured_constants(reference_orbit("e = 0.5 (O1)", samples=3), m=2.0)
    >>> round(float(vals["ell"]), 12), round(float(vals["h"]), 12), vals["r"].shape
    (2.0, -1.5, (3,))
    """
    m = float(positive("m", m))
    r, v = orbit["r"], orbit["v"]
    return {
        "ell": m * orbit["ell_m"],
        "h": m * orbit["h_m"],
        "m": m,
        "mu": orbit["mu"],
        "V": np.linalg.norm(v, axis=1),
        "r": np.linalg.norm(r, axis=1),
        "X": r[:, 0],
        "Y": r[:, 1],
        "Xdot": v[:, 0],
        "Ydot": v[:, 1],
    }


def measured_hodograph_rates(r0, v0, m0, program, times, h, mu=1.0, *, rtol=1e-13, atol=1e-13):
    """Hodograph parameters, mass and their rates, measured on a Cartesian powered flight.

    The flight from ``(r0, v0, m0)`` at ``t = 0`` under ``program`` is integrated in
    Cartesian form once, through every point of the five-point stencils about ``times``
    (:func:`hodolib.hodograph.osculating.sampled_flight`); the hodograph parameters of
    the computed states (:func:`hodolib.hodograph.parameters.hodograph_parameters`) are
    differenced there. Nothing here uses the hodographic rate equations.

    Parameters
    ----------
    r0, v0 : array_like
        Initial position and velocity, shape (2,).
    m0 : float
        Initial mass, > 0.
    program : thrust program
        See :mod:`hodolib.hodograph.thrust`.
    times : array_like
        Increasing measuring times, 1-D, all greater than ``2 h``.
    h : float
        Step of the fourth-order central differences, > 0.
    mu, rtol, atol : float, optional
        As for ``integrate_cartesian``.

    Returns
    -------
    dict
        By name, arrays over ``times``: ``R, C, phi, nu, m`` (angles in (-pi, pi]), their
        rates ``Rdot, Cdot, phidot, nudot, mdot``, and ``h_E = V**2 - 2 mu / r``.

    Examples
    --------
    With no thrust, C and R do not change:

    >>> from hodolib.hodograph.thrust import coast
    >>> k = measured_hodograph_rates([2 / 3, 0.0], [0.0, 1.5], 1.0, coast(), [0.5], 1e-3)
    >>> [round(float(k[n][0]), 9) + 0.0 for n in ("C", "R", "Cdot", "Rdot", "h_E")]
    [1.0, 0.5, 0.0, 0.0, -0.75]
    """
    times = finite("times", times)
    h = float(positive("h", h))
    if times.ndim != 1 or times[0] <= 2 * h or np.any(np.diff(times) <= 0):
        raise ValueError(
            f"times must be increasing and greater than 2 h = {2 * h:g}; got {times.tolist()}"
        )
    grid = stencil_points(times, h)
    r, v, m = sampled_flight(r0, v0, m0, program, grid, mu, rtol=rtol, atol=atol)(grid)
    hp = hodograph_parameters(r, v, mu)
    q = np.stack([hp.R, hp.C, hp.phi, hp.nu, m], -1)
    # phi and nu wrap at +-pi: each stencil's samples lifted next to its central value
    q[..., 2:4] = _lifted(q[..., 2:4], q[2:3, :, 2:4])
    rates = stencil_derivative(q, h)
    out = dict(zip(("R", "C", "phi", "nu", "m"), q[2].T, strict=True))
    out.update(zip(("Rdot", "Cdot", "phidot", "nudot", "mdot"), rates.T, strict=True))
    out["h_E"] = np.sum(v[2] ** 2, -1) - 2.0 * mu / np.linalg.norm(r[2], axis=-1)
    return out


#: The extremal arcs of the checks of Section 2, each with the hodographic state ``(R, C,
#: phi, nu, m)`` and the adjoints ``tau_1 ... tau_5`` at ``t = 0``, the mass flow
#: ``epsilon`` (0 on a coast) and the exhaust speed ``V_e``. Three coasts (on O1,
#: near-parabolic, hyperbolic) and two burns along the primer vector (on O1, and on an
#: orbit of e = 0.3).
EXTREMAL_ARCS = {
    "coast on O1": ((0.5, 1.0, 0.4, 0.9, 1.0), (0.3, -0.4, 0.2, 0.1, 0.8), 0.0, 1.0),
    "coast, near-parabolic": ((0.98, 1.0, -1.0, 0.0, 1.0), (0.1, 0.3, -0.2, 0.4, 0.5), 0.0, 1.0),
    "coast, hyperbolic": ((1.5, 1.0, 0.8, 0.5, 1.0), (-0.2, 0.1, 0.3, 0.2, 0.6), 0.0, 1.0),
    "burn on O1": ((0.5, 1.0, 1.0, 1.0, 1.0), (0.3, -0.4, 0.2, 0.1, 0.8), 0.02, 1.0),
    "burn, e = 0.3, V_e = 2": ((0.36, 1.2, -2.0, 0.3, 1.0), (0.5, 0.2, -0.3, 0.2, 0.9), 0.05, 2.0),
}


def measured_extremal_arc(case, times, h=1e-3):
    """Altman's state, adjoints, their rates and the Hamiltonian on one extremal arc.

    The arc of :data:`EXTREMAL_ARCS` is measured by
    :func:`hodolib.hodograph.primer.measured_extremal` (Lawden's primer arc integrated in
    Cartesian form, DOP853 at ``rtol = atol = 1e-13``, mapped to the hodographic variables
    by ``tau = J^T lambda``); the rate of the generated Hamiltonian (2-28) is differenced
    from its values on the same stencils.

    Parameters
    ----------
    case : str
        A key of :data:`EXTREMAL_ARCS`.
    times : array_like
        Increasing measuring times, all greater than ``2 h``.
    h : float, optional
        Step of the fourth-order central differences.

    Returns
    -------
    dict
        By symbol name, arrays over ``times``: ``R, C, phi, nu, m``, their rates ``Rdot,
        ..., mdot``, the adjoints ``tau_1 ... tau_5`` and their rates ``taudot_1 ...
        taudot_5``, the primer's thrust angle ``gamma``, the Hamiltonian ``H`` and its
        rate ``dH/dt`` (``partialH/partialt = 0``), Lawden's switching function ``S_L``;
        and the constants ``epsilon, V_e, mu``, ``K`` (H at the first time), ``K_4, K_5``
        (``tau_4``, ``tau_5`` there).

    Examples
    --------
    On a coast the Hamiltonian is a constant and ``tau_4`` (nu is ignorable) too:

    >>> k = measured_extremal_arc("coast on O1", [0.5, 1.0])
    >>> bool(abs(k["dH/dt"]).max() < 1e-9), bool(abs(k["taudot_4"]).max() < 1e-9)
    (True, True)
    >>> measured_extremal_arc("coast", [0.5])
    Traceback (most recent call last):
    ...
    ValueError: case must be one of 'coast on O1', 'coast, near-parabolic', 'coast, hyperbolic', 'burn on O1', 'burn, e = 0.3, V_e = 2'; got 'coast'
    """  # noqa: E501
    x0, tau0, epsilon, V_e = _case(EXTREMAL_ARCS, case)
    ex = measured_extremal(x0, tau0, times, h, epsilon=epsilon, V_e=V_e)
    Hdot = stencil_derivative(hamiltonian(*ex.stencil, epsilon, V_e), h)
    tau_names = [f"tau_{j}" for j in range(1, 6)]
    vals = dict(zip(("R", "C", "phi", "nu", "m"), ex.state.T, strict=True))
    vals.update(zip(("Rdot", "Cdot", "phidot", "nudot", "mdot"), ex.state_rate.T, strict=True))
    vals.update(zip(tau_names, ex.adjoint.T, strict=True))
    vals.update(zip([f"taudot_{j}" for j in range(1, 6)], ex.adjoint_rate.T, strict=True))
    vals.update({"dH/dt": Hdot, "partialH/partialt": 0.0, "S_L": ex.switching})
    vals.update(
        gamma=ex.gamma,
        epsilon=epsilon,
        V_e=V_e,
        mu=1.0,
        H=ex.hamiltonian,
        K=ex.hamiltonian[0],
        K_4=ex.adjoint[0, 3],
        K_5=ex.adjoint[0, 4],
    )
    return vals


# The symbol names under which the measured values of the products that Section 1.7
# writes as vectors normal to the plane (their j_3 components) and the scalar product
# T . V are given.
RXV, RXT, TDV = r"(\bar{r}\times\bar{V})", r"(\bar{r}\times\bar{T})", r"(\bar{T}\cdot\bar{V})"
JRR, JRN = r"(\bar{j}_r\times\bar{j}_r)", r"(\bar{j}_r\times\bar{j}_\nu)"


def _integral_flight(program, t_end, R0=0.5, switches=()):
    return dict(program=program, T=t_end, R0=R0, switches=switches)


#: The powered flights of the checks of Section 1.7, all from O1's point phi = 1 (or from
#: the near-circular orbit R = 1e-3) with m0 = 1 and V_e = 1: P1 constant angle, P2
#: tangential, S1 staged with a drop, C1 cut off, N1 near-circular. ``T`` is the span,
#: ``switches`` the program's switch times.
INTEGRAL_FLIGHTS = {
    "P1": _integral_flight(programs.constant_angle(0.01, 0.3, 1.0), 20.0),
    "P2": _integral_flight(programs.tangential(0.05, 1.0), 8.0),
    "S1": _integral_flight(
        programs.staged(
            [
                programs.constant_angle(0.02, 0.3, 1.0, t_on=0.0, t_off=5.0),
                programs.constant_angle(0.01, 0.3, 1.0, t_on=5.0, t_off=10.0),
            ],
            drops=[0.2],
        ),
        14.0,
        switches=(5.0, 10.0),
    ),
    "C1": _integral_flight(
        programs.constant_angle(0.01, 0.3, 1.0, t_off=8.0), 14.0, switches=(8.0,)
    ),
    "N1": _integral_flight(programs.constant_angle(0.01, 0.3, 1.0), 6.0, R0=1e-3),
}


def _thrust_at(f, tt, r, v, m):
    """The program's thrust (T, gamma) and its vector at integrated states."""
    T, gamma = f["program"](tt, r, v, m)
    T, gamma = (np.broadcast_to(np.asarray(a, float), tt.shape) for a in (T, gamma))
    return T, gamma, thrust_vector(r, T, gamma)


def flight_point_values(f, tt):
    """The values at times ``tt`` of a flight of :func:`measured_integral_flight` that need
    no differences: the state and mass, the program's thrust and its components, and the
    products of Section 1.7 under the names ``RXV``, ``RXT``, ``TDV``, ``JRR``, ``JRN``.

    Examples
    --------
    >>> f = measured_integral_flight("P1", samples=3)
    >>> b = flight_point_values(f, np.array([0.0]))
    >>> round(float(b[RXV][0]), 12), round(float(b["T_r"][0]), 12)
    (1.0, 0.002955202067)
    """
    tt = finite("tt", tt)
    r, v, m = f["states"](tt)
    T, gamma, Tvec = _thrust_at(f, tt, r, v, m)
    j_r, j_nu = polar_unit_vectors(np.arctan2(r[:, 1], r[:, 0]))
    return {
        "X": r[:, 0],
        "Y": r[:, 1],
        "Xdot": v[:, 0],
        "Ydot": v[:, 1],
        "m": m,
        "r": np.linalg.norm(r, axis=-1),
        "V": np.linalg.norm(v, axis=-1),
        "V_r": np.sum(v * j_r, -1),
        "V_nu": np.sum(v * j_nu, -1),
        "T_r": T * np.sin(gamma),
        "T_nu": T * np.cos(gamma),
        "T_X": Tvec[:, 0],
        "T_Y": Tvec[:, 1],
        "mu": f["mu"],
        RXV: r[:, 0] * v[:, 1] - r[:, 1] * v[:, 0],
        RXT: r[:, 0] * Tvec[:, 1] - r[:, 1] * Tvec[:, 0],
        TDV: np.sum(Tvec * v, -1),
        JRR: np.zeros(len(tt)),
        JRN: np.cross(np.c_[j_r, 0 * tt], np.c_[j_nu, 0 * tt])[:, 2],
        "tvec": Tvec,
    }


def measured_integral_flight(case, samples=33, h1=2e-3, h2=5e-3, mu=1.0, tol=3e-14):
    """One powered flight of :data:`INTEGRAL_FLIGHTS`, integrated once and measured.

    The flight is integrated by :func:`hodolib.hodograph.osculating.sampled_flight`
    (DOP853 at ``rtol = atol = tol``, restarted at every switch) at every time the checks
    need: ``samples`` times in ``[0.1, T - 0.1]`` (none within 0.05 of a switch), the
    five-point stencils of the central differences about them, and the Gauss-Legendre
    points of the quadratures between the sample and switch times. Measured at the sample
    times: the values of :func:`flight_point_values`; the polar kinematics of
    :func:`polar_kinematics` (``Xddot, Yddot, rdot, nudot, Vdot_r, Vdot_nu, nu``, the unit
    vectors ``j_r, j_nu``, the first differences ``Xdot_fd, Ydot_fd``); the acceleration
    *measured* as the second differences of the position (``acc``) and its polar
    components ``A_r, A_nu``; the thrust that acceleration implies, ``thrust_fd = m (acc +
    mu r / r**3)``; and the rates ``Vdot`` and ``RXV + "dot"`` by central differences.

    Parameters
    ----------
    case : str
        A key of :data:`INTEGRAL_FLIGHTS`.
    samples : int, optional
        Number of sample times before those near a switch are dropped.
    h1, h2 : float, optional
        Steps of the first and second differences.
    mu, tol : float, optional
        Gravitational parameter; integration tolerances.

    Returns
    -------
    dict
        The flight's specification and ``r0, v0, mu``, ``samples`` (times), ``grid`` (the
        quadrature nodes' interval ends, from 0), ``states`` (``t -> (r, v, m)``) and
        ``values`` (the measurements by symbol name).

    Examples
    --------
    >>> f = measured_integral_flight("C1", samples=5)
    >>> f["samples"].round(2).tolist(), f["values"]["acc"].shape
    ([0.1, 3.55, 7.0, 10.45, 13.9], (5, 2))
    >>> measured_integral_flight("P3")
    Traceback (most recent call last):
    ...
    ValueError: case must be one of 'P1', 'P2', 'S1', 'C1', 'N1'; got 'P3'
    """
    f = dict(_case(INTEGRAL_FLIGHTS, case), mu=mu)
    f["r0"], f["v0"] = hodograph_state(1.0, f["R0"], 0.0, 1.0, mu)
    tt = np.linspace(0.1, f["T"] - 0.1, samples)
    for s in f["switches"]:
        tt = tt[np.abs(tt - s) > 0.05]
    f["samples"] = tt
    f["grid"] = grid = np.unique(np.r_[0.0, tt, list(f["switches"])])
    needed = [tt + k * h for h in (h1, h2) for k in range(-2, 3)]
    f["states"] = sampled_flight(
        f["r0"],
        f["v0"],
        1.0,
        f["program"],
        np.concatenate([*needed, grid, quadrature_points(grid)]),
        mu,
        rtol=tol,
        atol=tol,
    )
    vals = flight_point_values(f, tt)

    def rv(x):
        return f["states"](x)[:2]

    def thrust_acc(x, r, v):
        m = f["states"](x)[2]
        return _thrust_at(f, x, r, v, m)[2] / m[:, None]

    k = polar_kinematics(rv, tt, h1, h2, mu, thrust=thrust_acc)
    acc_fd = np.stack([k["Xddot"], k["Yddot"]], -1)
    vals.update({n: k[n] for n in ("Xddot", "Yddot", "rdot", "nudot", "Vdot_r", "Vdot_nu")})
    vals.update(
        nu=k["nu"],
        A_r=np.sum(acc_fd * k["j_r"], -1),
        A_nu=np.sum(acc_fd * k["j_nu"], -1),
        acc=acc_fd,
        j_r=k["j_r"],
        j_nu=k["j_nu"],
        Xdot_fd=k["Xdot_fd"],
        Ydot_fd=k["Ydot_fd"],
        thrust_fd=vals["m"][:, None]
        * (acc_fd + mu * np.c_[vals["X"], vals["Y"]] / vals["r"][:, None] ** 3),
    )
    vals[RXV + "dot"] = central_difference(lambda x: flight_point_values(f, x)[RXV], tt, h1)
    vals["Vdot"] = central_difference(lambda x: flight_point_values(f, x)["V"], tt, h1)
    f["values"] = vals
    return f


def flight_quadratures(eq, f):
    """An equation's integrals replaced by symbols, and their values measured on a flight.

    Each ``Integral`` of ``eq`` over ``t`` from 0 is the cumulative quadrature of its own
    integrand along the flight ``f`` of :func:`measured_integral_flight`: the integrand,
    lambdified, is evaluated on :func:`flight_point_values` at the Gauss-Legendre points of
    every interval of ``f["grid"]`` (:func:`hodolib.hodograph.osculating.cumulative_integral`)
    and read at the sample times. The integrand's quantities are undefined functions of
    the variable of integration named as the symbols of :func:`flight_point_values`.

    Parameters
    ----------
    eq : sympy expression or relation
    f : dict
        A flight of :func:`measured_integral_flight`.

    Returns
    -------
    eq : sympy expression or relation
        With each integral replaced by a symbol ``quadrature_k``.
    values : dict
        The symbols' values at ``f["samples"]``.

    Examples
    --------
    P1 burns 0.01 of mass per unit time: the integral of its mass is ``t - 0.005 t**2``.

    >>> f = measured_integral_flight("P1", samples=3)
    >>> tau = sp.Symbol("tau")
    >>> e, q = flight_quadratures(sp.Integral(sp.Function("m")(tau), (tau, 0, sp.Symbol("t"))), f)
    >>> e, [round(float(x), 9) for x in q["quadrature_0"]]
    (quadrature_0, [0.09995, 9.5, 17.91995])
    """
    values, grid = {}, f["grid"]
    at = np.searchsorted(grid, f["samples"])
    for k, integral in enumerate(sorted(eq.atoms(sp.Integral), key=sp.srepr)):
        funcs = sorted(integral.function.atoms(AppliedUndef), key=str)
        names = [g.func.__name__ for g in funcs]
        dummies = [sp.Dummy() for _ in funcs]
        g = sp.lambdify(dummies, integral.function.subs(dict(zip(funcs, dummies, strict=True))))

        def integrand(x, g=g, names=names):
            b = flight_point_values(f, x)
            return np.broadcast_to(g(*[b[n] for n in names]), x.shape)

        name = f"quadrature_{k}"
        values[name] = cumulative_integral(integrand, grid)[at]
        eq = eq.subs(integral, sp.Symbol(name))
    return eq, values


def program_states(r0, v0, m0, program, mu=1.0, tol=1e-13):
    """The states ``t -> (r, v, m)`` of a flight under a thrust program from ``t = 0``.

    Each array of times is integrated afresh from the initial state by
    :func:`hodolib.hodograph.powered.integrate_cartesian` (``rtol = atol = tol``).

    Examples
    --------
    >>> from hodolib.hodograph.thrust import tangential
    >>> states = program_states([2 / 3, 0.0], [0.0, 1.5], 1.0, tangential(0.02, 1.0))
    >>> r, v, m = states(np.array([1.0, 2.0]))
    >>> r.shape, m.round(12).tolist()
    ((2, 2), [0.98, 0.96])
    """

    def states(tt):
        f = integrate_cartesian(r0, v0, m0, program, np.r_[0.0, tt], mu=mu, rtol=tol, atol=tol)
        return f.r[1:], f.v[1:], f.m[1:]

    return states


def measured_state_rates(states, t, program=None, mu=1.0, h=2e-3):
    """The state variables of Altman's Section 3 and their rates on one computed motion.

    Measured without the hodographic equations: the hodograph parameters ``C, R, Psi, nu``
    of the computed states (:func:`hodolib.hodograph.parameters.hodograph_parameters`),
    the true anomaly ``phi_e`` on its own from the eccentricity vector and the radius, and
    their rates by fourth-order central differences (step ``h``) of ``C``, ``R``, the mass,
    the velocity and the unit vectors of the angles (so that no wrap enters: ``Psidot =
    cos Psi (sin Psi)' - sin Psi (cos Psi)'``). The acceleration is the difference of the
    computed velocity, split into gravity ``-mu r / r**3`` and the applied remainder; all
    are projected on the apsidal axes ``j_x, j_y`` and the polar ones.

    Parameters
    ----------
    states : callable
        ``states(t) -> (r, v, m)`` for an array of times.
    t : array_like
        Increasing times, shape ``(n,)``.
    program : thrust program, optional
        Its thrust ``T, gamma``, exhaust speed and the cumulative mass integral (Simpson's
        rule over the measured ``mdot``, plus the mass lost before ``t[0]``) are added.
    mu, h : float, optional
        Gravitational parameter; difference step.

    Returns
    -------
    dict
        By symbol name, arrays over ``t``: ``t, C, R, Psi, phi, phi_e, nu, theta, r, mu,
        m``, the rates ``Cdot, Rdot, Psidot, nudot, phidot, mdot``, the apsidal components
        of the acceleration ``xddot, yddot``, of gravity ``xddot_b, yddot_b``, of the
        applied acceleration ``Dxddot, Dyddot`` and of the velocity ``xdot, ydot``; ``V_r,
        V_nu``, the radial gravity ``a_b``, the thrust components ``T_x, T_y`` (mass times
        the applied acceleration); the vectors ``r_vec, v_vec, acc_vec, gravity_vec``; and
        with a program ``T, gamma, V_e, m_0, int_dm``.

    Examples
    --------
    On the reference ellipse C and R do not change and the applied acceleration vanishes:

    >>> def o1(tt):
    ...     r, v = propagate_kepler([2 / 3, 0.0], [0.0, 1.5], tt)
    ...     return r, v, np.ones(len(tt))
    >>> k = measured_state_rates(o1, np.array([0.5, 1.0]), h=1e-3)
    >>> [float(abs(k[n]).max().round(9)) for n in ("Cdot", "Rdot", "Psidot", "Dxddot")]
    [0.0, 0.0, 0.0, 0.0]
    """
    t = finite("t", t)
    r, v, m = states(t)

    def stacked(tt):
        rr, vv, mm = states(tt)
        hp = hodograph_parameters(rr, vv, mu)
        # the true anomaly on its own, from the eccentricity vector and the radius
        ecc = eccentricity_vector(rr, vv, mu)
        f = np.arctan2(ecc[:, 0] * rr[:, 1] - ecc[:, 1] * rr[:, 0], np.sum(ecc * rr, 1))
        return np.stack(
            [hp.C, hp.R, np.cos(hp.Psi), np.sin(hp.Psi), np.cos(hp.nu), np.sin(hp.nu), mm]
            + [vv[:, 0], vv[:, 1], np.cos(f), np.sin(f)],
            -1,
        )

    now = stacked(t)
    d = central_difference(stacked, t, h)
    hp = hodograph_parameters(r, v, mu)
    Psi = np.unwrap(hp.Psi)
    nu = np.unwrap(hp.nu)
    acc = d[:, 7:9]
    gravity = two_body_acceleration(r, mu)
    applied = acc - gravity
    j_x, j_y = polar_unit_vectors(Psi)
    j_r, j_nu = polar_unit_vectors(nu)
    mdot = d[:, 6]
    vals = dict(
        t=t,
        C=hp.C,
        R=hp.R,
        Psi=Psi,
        phi=nu - Psi,
        phi_e=np.unwrap(np.arctan2(now[:, 10], now[:, 9])),
        nu=nu,
        theta=hp.theta,
        r=np.linalg.norm(r, axis=1),
        mu=np.full_like(t, mu),
        m=m,
        Cdot=d[:, 0],
        Rdot=d[:, 1],
        Psidot=now[:, 2] * d[:, 3] - now[:, 3] * d[:, 2],
        nudot=now[:, 4] * d[:, 5] - now[:, 5] * d[:, 4],
        phidot=now[:, 9] * d[:, 10] - now[:, 10] * d[:, 9],
        mdot=mdot,
        xddot=np.sum(acc * j_x, 1),
        yddot=np.sum(acc * j_y, 1),
        xddot_b=np.sum(gravity * j_x, 1),
        yddot_b=np.sum(gravity * j_y, 1),
        Dxddot=np.sum(applied * j_x, 1),
        Dyddot=np.sum(applied * j_y, 1),
        xdot=np.sum(v * j_x, 1),
        ydot=np.sum(v * j_y, 1),
        V_r=np.sum(v * j_r, 1),
        V_nu=np.sum(v * j_nu, 1),
        a_b=np.sum(gravity * j_r, 1),
        T_x=m * np.sum(applied * j_x, 1),
        T_y=m * np.sum(applied * j_y, 1),
        r_vec=r,
        v_vec=v,
        acc_vec=acc,
        gravity_vec=gravity,
    )
    if program is not None:
        T, gamma = program(t, r, v, m)
        vals.update(
            T=T,
            gamma=gamma,
            V_e=np.full_like(t, program.exhaust_speed),
            m_0=np.full_like(t, 1.0),
            int_dm=cumulative_simpson(mdot, x=t, initial=0.0) + (m[0] - 1.0),
        )
    return vals
