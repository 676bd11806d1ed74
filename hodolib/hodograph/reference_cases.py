"""Reference orbits and measured kinematics, shared by the checks of Altman's Section 1.

Five planar ballistic orbits, from near-circular to hyperbolic, and a powered arc, with
the quantities the report's equations speak of measured on each: the integrated states,
Kepler's solution, the conic's time law, and the polar kinematics (r, nu and their rates,
the polar velocity and acceleration components) by central differences. A check evaluates
a transcribed equation on these values with :func:`hodolib.numerics.lambdified.equation_sides`.

The orbits are given by conic elements and started from the state that
:func:`hodolib.twobody.conics.elements_to_state` gives, so that nothing here uses the
hodograph formulas being checked.
"""

import numpy as np

from hodolib.hodograph.parameters import hodograph_state
from hodolib.hodograph.velocity import polar_unit_vectors
from hodolib.numerics.differences import central_difference
from hodolib.twobody.conics import (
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
    "POWERED_ARC",
    "REFERENCE_ORBITS",
    "fitted_conic",
    "measured_constants",
    "measured_hodograph_rates",
    "polar_kinematics",
    "powered_states",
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
    if case not in REFERENCE_ORBITS:
        names = ", ".join(map(repr, REFERENCE_ORBITS))
        raise ValueError(f"case must be one of {names}; got {case!r}")
    o = dict(REFERENCE_ORBITS[case])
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


def _lifted_angle(xy, reference):
    a = np.arctan2(xy[..., 1], xy[..., 0])
    return reference + np.angle(np.exp(1j * (a - reference)))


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
    from hodolib.hodograph.osculating import sampled_flight
    from hodolib.hodograph.parameters import hodograph_parameters
    from hodolib.numerics.differences import stencil_derivative, stencil_points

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
    q[..., 2:4] = q[2:3, :, 2:4] + np.angle(np.exp(1j * (q[..., 2:4] - q[2:3, :, 2:4])))
    rates = stencil_derivative(q, h)
    out = dict(zip(("R", "C", "phi", "nu", "m"), q[2].T, strict=True))
    out.update(zip(("Rdot", "Cdot", "phidot", "nudot", "mdot"), rates.T, strict=True))
    out["h_E"] = np.sum(v[2] ** 2, -1) - 2.0 * mu / np.linalg.norm(r[2], axis=-1)
    return out
