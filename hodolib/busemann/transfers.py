"""Impulsive transfers and their costs: the references Culp's analysis is measured against.

Culp (1966) measures a maneuver by its *characteristic velocity* (I.a), approximates short
burns by impulses, and compares the maneuvers his conditions allow with classical
transfers: escape, the bi-parabolic (four-impulse) transfer, Hohmann's. This module holds
those references, each computed from the physics rather than from the configuration
space:

- :func:`rocket_packets` -- a rocket that throws its propellant away in equal packets, by
  exact momentum balances (eq. (1) is their limit);
- :func:`straight_line_burn` and :func:`finite_burn` -- burns integrated in time (DOP853),
  in free space and in a gravity field;
- :func:`escape_impulse`, :func:`searched_escape_impulse` -- the impulse that reaches the
  escape speed, in a given direction and the least over a whole orbit;
- :func:`escape_legs` and :func:`escape_legs_from_states` -- three impulses from an escape
  orbit to a circle of large radius, the construction behind the time-open argument (I.b);
- :func:`hohmann_cost`, :func:`bi_elliptic_cost`, :func:`biparabolic_cost`,
  :func:`two_impulse_cost` -- transfers between circles;
- :func:`primer_vector` -- Lawden's primer along a coast, from the state-transition
  matrix of integrated trajectories.

Canonical units: ``mu = 1`` unless stated; radii of circles in units of the inner one.
"""

from typing import NamedTuple

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq, minimize

from hodolib.busemann import configuration_space
from hodolib.twobody import conics
from hodolib.twobody.integrator import integrate_two_body, two_body_acceleration
from hodolib.twobody.validation import eccentricity, finite, in_range, positive, vectors

__all__ = [
    "FiniteBurn",
    "Primer",
    "bi_elliptic_cost",
    "biparabolic_cost",
    "escape_impulse",
    "escape_legs",
    "escape_legs_from_states",
    "finite_burn",
    "hohmann_cost",
    "primer_vector",
    "rocket_packets",
    "searched_escape_impulse",
    "straight_line_burn",
    "two_impulse_cost",
]


def rocket_packets(c, m0, m1, n):
    """Velocity gained by a rocket that ejects its propellant in ``n`` equal packets.

    A packet of mass ``δ = (m0 - m1) / n`` leaves the vehicle of mass ``m_k`` (before the
    release) at the exhaust speed ``c``. Momentum is conserved exactly at each release; the
    vehicle gains ``c δ / m_k`` if ``c`` is relative to the vehicle before the release, and
    ``c δ / (m_k - δ)`` if relative to it after. As ``n -> ∞`` both tend to the integral of
    Culp's eq. (1), ``c ln(m0 / m1)``, which lies between them for every ``n``; their mean
    is the trapezoidal rule, off by ``c δ² (1/m1² - 1/m0²) / 12``.

    Parameters
    ----------
    c : array_like
        Exhaust speed, > 0.
    m0, m1 : array_like
        Initial and final mass, ``m0 > m1 > 0``.
    n : int
        Number of packets, >= 1.

    Returns
    -------
    before, after : ndarray
        The sums with ``c`` relative to the vehicle before and after each release
        (``before <= c ln(m0/m1) <= after``).

    Examples
    --------
    One packet of half the mass, c = 1: gains of 1/2 and 1, around ln 2 = 0.693:

    >>> rocket_packets(1.0, 1.0, 0.5, 1)
    (np.float64(0.5), np.float64(1.0))
    >>> rocket_packets(1.0, 0.5, 1.0, 10)
    Traceback (most recent call last):
    ...
    ValueError: m1 must lie in (0, m0); got m1 = 1.0 for m0 = 0.5
    """
    c, m0, m1 = np.broadcast_arrays(positive("c", c), positive("m0", m0), positive("m1", m1))
    if np.any(m1 >= m0):
        k = np.flatnonzero((m1 >= m0).ravel())[0]
        raise ValueError(
            f"m1 must lie in (0, m0); got m1 = {float(m1.ravel()[k])!r} for m0 = "
            f"{float(m0.ravel()[k])!r}"
        )
    if int(n) != n or n < 1:
        raise ValueError(f"n must be an integer >= 1; got {n!r}")
    packet = (m0 - m1) / int(n)
    mass = m0[..., None] - packet[..., None] * np.arange(int(n))
    gain = (c * packet)[..., None]
    return np.sum(gain / mass, axis=-1)[()], np.sum(gain / (mass - packet[..., None]), axis=-1)[()]


def straight_line_burn(m0, m1, exhaust, flow, *, rtol=1e-12, atol=1e-14, t_max=1e4):
    """A rocket in free space burning from mass ``m0`` to ``m1``, integrated in time.

    ``dm/dt = -β(t)``, ``dv/dt = β(t) c(m) / m`` (DOP853) until the mass reaches ``m1``.

    Parameters
    ----------
    m0, m1 : float
        Initial and burnout mass, ``m0 > m1 > 0``.
    exhaust : callable
        ``c(m)``, the exhaust speed, > 0.
    flow : callable
        ``β(t)``, the mass flow, > 0.
    rtol, atol : float, optional
        DOP853 tolerances.
    t_max : float, optional
        The longest burn looked for.

    Returns
    -------
    gained : float
        The velocity at burnout (starting from rest).
    t_burnout : float
    solution : OdeSolution
        The dense solution ``(m, v)(t)`` over ``[0, t_burnout]``.

    Examples
    --------
    A constant exhaust speed gives the logarithm of the mass ratio:

    >>> gained, t, _ = straight_line_burn(1.0, 0.5, lambda m: 3.0 + 0 * m, lambda t: 0.1 + 0 * t)
    >>> bool(np.isclose(gained, 3 * np.log(2), rtol=1e-11)), round(t, 9)
    (True, 5.0)
    """
    m0 = float(positive("m0", m0))
    m1 = float(in_range("m1", m1, 0.0, m0, low_open=True, high_open=True))

    def rocket(time, y):
        mass, _ = y
        return [-flow(time), flow(time) * exhaust(mass) / mass]

    def burnout(time, y):
        return y[0] - m1

    burnout.terminal = True
    sol = solve_ivp(
        rocket,
        (0.0, float(positive("t_max", t_max))),
        [m0, 0.0],
        method="DOP853",
        rtol=rtol,
        atol=atol,
        events=burnout,
        dense_output=True,
    )
    if sol.status != 1:
        raise RuntimeError(f"the burn did not reach the mass {m1!r}: {sol.message}")
    return float(sol.y_events[0][0][1]), float(sol.t_events[0][0]), sol.sol


class FiniteBurn(NamedTuple):
    """A burn of finite duration, integrated, with the integrals along it."""

    #: Position and velocity at the end of the burn.
    r: np.ndarray
    v: np.ndarray
    #: Velocity change over the burn, ``v(T/2) - v(-T/2)``.
    delta_v: np.ndarray
    #: ``∫ g dt`` along the integrated path (Gauss-Legendre).
    gravity: np.ndarray
    #: ``∫ τ dt``, the vector integral of the thrust acceleration (Gauss-Legendre).
    thrust: np.ndarray


def finite_burn(r0, v0, phi, steering, duration, *, n_nodes=40, mu=1.0):
    """A burn of characteristic velocity ``φ`` centred on the state ``(r0, v0)``, integrated.

    The thrust acceleration has the constant magnitude ``τ = φ / T`` and the direction
    ``steering(r, v)`` (a unit vector); the burn runs from ``-T/2`` to ``T/2`` about the
    instant at which the state is ``(r0, v0)`` on the coasting orbit (DOP853 with the thrust
    as a perturbing acceleration, :func:`hodolib.twobody.integrator.integrate_two_body`).
    As ``T -> 0`` the orbit reached tends to that of the impulse ``φ`` at ``(r0, v0)``,
    with an error ``O(T²)`` since the burn is centred.

    Parameters
    ----------
    r0, v0 : array_like, shape (2,)
        The state at the centre of the burn (on the coast, without thrust).
    phi : float
        Characteristic velocity, > 0.
    steering : callable
        ``steering(r, v)`` -> unit vector of the thrust.
    duration : float
        ``T``, > 0.
    n_nodes : int, optional
        Gauss-Legendre nodes of the gravity and thrust integrals.
    mu : float, optional
        Gravitational parameter.

    Returns
    -------
    FiniteBurn

    Examples
    --------
    A short burn in a fixed direction on the unit circle: the thrust integral is the
    characteristic velocity, and the velocity change less gravity is the thrust integral:

    >>> burn = finite_burn([1.0, 0.0], [0.0, 1.0], 0.1, lambda r, v: np.array([0.0, 1.0]), 1e-3)
    >>> bool(abs(np.linalg.norm(burn.thrust) - 0.1) < 1e-12)
    True
    >>> bool(np.allclose(burn.delta_v - burn.gravity, burn.thrust, atol=1e-11))
    True
    """
    r0, v0 = vectors("r0", r0, dims=(2,)), vectors("v0", v0, dims=(2,))
    phi = float(positive("phi", phi))
    duration = float(positive("duration", duration))
    mu = float(positive("mu", mu))
    r_start, v_start = integrate_two_body(r0, v0, [-duration / 2], mu)
    nodes, weights = np.polynomial.legendre.leggauss(int(n_nodes))
    times = np.concatenate([(nodes + 1) / 2 * duration, [duration]])

    def thrust(time, r, v):
        return phi / duration * steering(r, v)

    r, v = integrate_two_body(r_start[0], v_start[0], times, mu, acceleration=thrust)
    half = duration / 2
    gravity = half * np.sum(weights[:, None] * two_body_acceleration(r[:-1], mu), axis=0)
    along = np.array(
        [thrust(t, rr, vv) for t, rr, vv in zip(times[:-1], r[:-1], v[:-1], strict=True)]
    )
    thrust_integral = half * np.sum(weights[:, None] * along, axis=0)
    return FiniteBurn(r[-1], v[-1], v[-1] - v_start[0], gravity, thrust_integral)


def escape_impulse(p, e, nu, alpha, mu=1.0):
    """The impulse that brings a point of an ellipse to the escape speed, in a direction.

    At true anomaly ν, with speed ``v`` and escape speed ``v_e = (2 μ / r)^(1/2)``, the
    impulse of direction ``α`` from the velocity reaches ``v_e`` for the magnitude
    ``s = -v cos α + ((v cos α)² + v_e² - v²)^(1/2)``, the positive root of
    ``|v + s û|² = v_e²``.

    Parameters
    ----------
    p, e : array_like
        Semi-latus rectum (> 0) and eccentricity (in [0, 1)).
    nu, alpha : array_like
        True anomaly and direction from the velocity, radians.
    mu : array_like, optional
        Gravitational parameter.

    Returns
    -------
    ndarray

    Examples
    --------
    Along the velocity of the unit circle, the escape impulse is 2^(1/2) - 1:

    >>> bool(np.isclose(escape_impulse(1.0, 0.0, 0.3, 0.0), np.sqrt(2) - 1))
    True
    """
    e = eccentricity(e, "ellipse")
    r, v = conics.perifocal_state(p, e, nu, mu)
    speed, r_mag = np.linalg.norm(v, axis=-1), np.linalg.norm(r, axis=-1)
    along = speed * np.cos(finite("alpha", alpha))
    return -along + np.sqrt(along**2 + 2.0 * positive("mu", mu) / r_mag - speed**2)


def searched_escape_impulse(p, e, *, n_nu=1200, n_alpha=360, xatol=1e-10):
    """The least escape impulse of an ellipse, found by search over every position and
    direction: a grid of ``n_nu`` true anomalies and ``n_alpha`` directions
    (:func:`escape_impulse`), offset from the apsides and the velocity, then Nelder-Mead,
    then Newton's method on the gradient (fourth-order central differences, step 1e-3).

    Function values alone locate a minimum only to ``(eps f / f'')^(1/2)``, about 1e-7 rad
    here; the zero of the gradient is located to its error over the curvature, ~1e-10.

    Parameters
    ----------
    p, e : float
        Semi-latus rectum (> 0) and eccentricity (in [0, 1)); ``mu = 1``.
    n_nu, n_alpha : int, optional
        The grid.
    xatol : float, optional
        Nelder-Mead's tolerance in the angles.

    Returns
    -------
    cost : float
    nu, alpha : float
        Where it is attained, radians in (-π, π].

    Examples
    --------
    At periapsis along the velocity (Culp I.b, eq. (53)):

    >>> cost, nu, alpha = searched_escape_impulse(0.91, 0.3)
    >>> rp, vp = 0.7, np.sqrt(1.3 / 0.7)
    >>> bool(abs(cost - (np.sqrt(2 / rp) - vp)) < 1e-12), abs(nu) < 1e-4, abs(alpha) < 1e-4
    (True, True, True)
    """
    p = float(positive("p", p))
    e = float(eccentricity(e, "ellipse"))
    nu_grid, alpha_grid = np.meshgrid(
        np.linspace(-np.pi, np.pi, n_nu + 1)[:-1] + 1e-3,
        np.linspace(-np.pi, np.pi, n_alpha + 1)[:-1] + 2e-3,
        indexing="ij",
    )
    grid = escape_impulse(p, e, nu_grid, alpha_grid)
    k = np.unravel_index(np.argmin(grid), grid.shape)
    best = minimize(
        lambda x: float(escape_impulse(p, e, x[0], x[1])),
        [nu_grid[k], alpha_grid[k]],
        method="Nelder-Mead",
        options={"xatol": xatol, "fatol": 1e-16, "maxiter": 4000},
    )
    x = np.asarray(best.x, dtype=float)
    h = 1e-3
    axes = h * np.eye(2)
    for _ in range(3):
        # cost at x + i a1 + j a2 on the 5 x 5 stencil
        grid = (
            x[:, None, None]
            + axes[0][:, None, None] * np.arange(-2, 3)[:, None]
            + axes[1][:, None, None] * np.arange(-2, 3)[None, :]
        )
        f = escape_impulse(p, e, grid[0], grid[1])
        w1 = np.array([1.0, -8.0, 0.0, 8.0, -1.0]) / (12.0 * h)
        w2 = np.array([-1.0, 16.0, -30.0, 16.0, -1.0]) / (12.0 * h * h)
        gradient = np.array([w1 @ f[:, 2], w1 @ f[2, :]])
        hessian = np.array([[w2 @ f[:, 2], w1 @ f @ w1], [w1 @ f @ w1, w2 @ f[2, :]]])
        x = x - np.linalg.lstsq(hessian, gradient, rcond=1e-10)[0]
    wrap = np.angle(np.exp(1j * x))
    return float(escape_impulse(p, e, x[0], x[1])), float(wrap[0]), float(wrap[1])


def escape_legs(p, e, radius, rho):
    """Three impulses from an escape orbit to the circle of a large radius, in closed form.

    Far out on the incoming branch, at the radius ``R``, the transverse velocity is cut to
    leave the angular momentum ``(2 ρ)^(1/2)`` (periapsis near ``ρ``); at that periapsis the
    energy is lowered to that of the ellipse with apoapsis ``R``; at apoapsis the orbit is
    circularised. The energy and angular momentum are written without cancellation. With
    ``ρ = 1 / R`` every impulse is ``O(R^(-1/2))`` (Culp I.b, the time-open argument).

    Parameters
    ----------
    p, e : array_like
        The escape orbit: semi-latus rectum > 0, eccentricity >= 1.
    radius : array_like
        ``R``, beyond the orbit's periapsis.
    rho : array_like
        The small periapsis parameter, > 0.

    Returns
    -------
    ndarray, shape (..., 3)
        The three impulse magnitudes.

    Examples
    --------
    >>> escape_legs(2.0, 1.5, 100.0, 0.01).round(6)
    array([0.012728, 0.022745, 0.098588])
    """
    p = positive("p", p)
    e = eccentricity(e, "open")
    radius, rho = positive("radius", radius), positive("rho", rho)
    energy, h = (e**2 - 1) / (2 * p), np.sqrt(p)
    h_small = np.sqrt(2 * rho)
    dv1 = (h - h_small) / radius
    energy1 = energy - ((h / radius) ** 2 - (h_small / radius) ** 2) / 2
    r_peri = h_small**2 / (1 + np.sqrt(1 + 2 * energy1 * h_small**2))
    v_peri = h_small / r_peri
    v_new = np.sqrt(2 * radius / (r_peri * (r_peri + radius)))
    dv2 = (2 * energy1 + 2 / (r_peri + radius)) / (v_peri + v_new)
    dv3 = np.sqrt(1 / radius) - r_peri * v_new / radius
    return np.stack(np.broadcast_arrays(dv1, dv2, dv3), axis=-1)


def _planar_state(p, e, argp, nu):
    r, v = conics.elements_to_state(p, e, 0.0, 0.0, argp, nu)
    return r[..., :2], v[..., :2]


def escape_legs_from_states(p, e, argp, radius, rho):
    """The impulses of :func:`escape_legs`, computed from states and elements instead.

    The state at the radius ``R`` on the incoming branch comes from the conic; the impulse
    sets the transverse velocity; the periapsis of the new orbit comes from its elements;
    the periapsis speed whose orbit has apoapsis ``R`` is found by Brent's method on the
    apoapsis of :func:`hodolib.twobody.conics.state_to_elements`; the circular velocity at
    that apoapsis gives the third impulse. No energy or angular momentum is written out.

    Parameters
    ----------
    p, e, argp : float
        The escape orbit (semi-latus rectum, eccentricity >= 1, argument of periapsis).
    radius, rho : float
        As for :func:`escape_legs`.

    Returns
    -------
    ndarray, shape (3,)

    Examples
    --------
    >>> escape_legs_from_states(2.0, 1.5, 0.3, 100.0, 0.01).round(6)
    array([0.012728, 0.022745, 0.098588])
    """
    p, e, argp = (
        float(positive("p", p)),
        float(eccentricity(e, "open")),
        float(finite("argp", argp)),
    )
    radius, rho = float(positive("radius", radius)), float(positive("rho", rho))
    r, v = _planar_state(p, e, argp, -np.arccos((p / radius - 1) / e))
    r_hat = r / np.linalg.norm(r)
    t_hat = np.array([-r_hat[1], r_hat[0]])
    v1 = v - (v @ t_hat - np.sqrt(2 * rho) / radius) * t_hat
    el1 = conics.state_to_elements(r, v1)
    rp, vp = _planar_state(el1.p, el1.e, el1.argp, 0.0)
    unit = vp / np.linalg.norm(vp)

    def apoapsis_miss(speed):
        el = conics.state_to_elements(rp, speed * unit)
        return el.p / (1 - el.e) - radius

    speed = brentq(
        apoapsis_miss,
        np.sqrt(1.0 / np.linalg.norm(rp)),
        np.sqrt(2.0 / np.linalg.norm(rp)) * (1 - 1e-15),
        xtol=1e-15,
        rtol=1e-15,
    )
    el2 = conics.state_to_elements(rp, speed * unit)
    ra, va = _planar_state(el2.p, el2.e, el2.argp, np.pi)
    v_circular = np.sqrt(1 / radius) * np.array([-ra[1], ra[0]]) / np.linalg.norm(ra)
    return np.array(
        [np.linalg.norm(v1 - v), np.linalg.norm(vp) - speed, np.linalg.norm(v_circular - va)]
    )


def hohmann_cost(ratio):
    """Characteristic velocity of the Hohmann transfer between circles of radii 1 and R.

    ``(2R / (1 + R))^(1/2) - 1 + R^(-1/2) (1 - (2 / (1 + R))^(1/2))`` in units of the
    circular speed of the inner circle (Hohmann 1925).

    Examples
    --------
    >>> round(float(hohmann_cost(2.0)), 12)
    0.284457050376
    >>> hohmann_cost(0.5)
    Traceback (most recent call last):
    ...
    ValueError: ratio must lie in [1, inf]; got 0.5
    """
    ratio = in_range("ratio", ratio, 1.0)
    return (np.sqrt(2 * ratio / (1 + ratio)) - 1) + np.sqrt(1 / ratio) * (
        1 - np.sqrt(2 / (1 + ratio))
    )


def bi_elliptic_cost(ratio, apoapsis):
    """Characteristic velocity of the bi-elliptic transfer from the circle 1 to the circle R.

    Three tangential impulses: at radius 1 onto the ellipse with apoapsis ``r_b``, at
    ``r_b`` onto the ellipse with periapsis R, at R onto the circle (vis-viva).

    Examples
    --------
    With ``r_b = R`` it is the Hohmann transfer:

    >>> bool(np.isclose(bi_elliptic_cost(5.0, 5.0), hohmann_cost(5.0)))
    True
    """
    ratio = in_range("ratio", ratio, 1.0)
    rb = in_range("apoapsis", apoapsis, 1.0)
    if np.any(rb < ratio):
        raise ValueError("apoapsis must be at least the ratio R (the outer circle)")
    a1, a2 = 0.5 * (1 + rb), 0.5 * (ratio + rb)

    def speed(r, a):
        return np.sqrt(2 / r - 1 / a)

    return (
        (speed(1.0, a1) - 1)
        + (speed(rb, a2) - speed(rb, a1))
        + (speed(ratio, a2) - np.sqrt(1 / ratio))
    )


def biparabolic_cost(ratio):
    """Characteristic velocity of the bi-parabolic transfer from the circle 1 to the circle R.

    Escape, two infinitesimal impulses at infinity, capture: Culp's four-impulse bound
    (:func:`hodolib.busemann.configuration_space.four_impulse_bound`) between the two
    circles, ``(2^(1/2) - 1)(1 + R^(-1/2))``.

    Examples
    --------
    >>> bool(np.isclose(biparabolic_cost(4.0), 1.5 * (np.sqrt(2) - 1)))
    True
    """
    ratio = in_range("ratio", ratio, 1.0)
    circle = np.zeros(ratio.shape + (3,))
    circle[..., 2] = 2.0 * ratio
    return configuration_space.four_impulse_bound([0.0, 0.0, 2.0], circle)[()]


def two_impulse_cost(rp, ra, ratio):
    """The two impulses of a transfer ellipse from the circle 1 to the circle R, from states.

    The ellipse of periapsis ``rp <= 1`` and apoapsis ``ra >= R`` meets both circles; at
    each crossing its velocity (from the conic's state) is compared with the circular
    velocity there. Infinite where the ellipse does not reach both circles.

    Parameters
    ----------
    rp, ra : array_like
        Periapsis and apoapsis of the transfer ellipse, > 0.
    ratio : array_like
        R >= 1.

    Returns
    -------
    ndarray

    Examples
    --------
    The Hohmann ellipse is the cheapest:

    >>> bool(np.isclose(two_impulse_cost(1.0, 3.0, 3.0), hohmann_cost(3.0)))
    True
    >>> float(two_impulse_cost(1.2, 3.0, 3.0))
    inf
    """
    rp, ra = positive("rp", rp), positive("ra", ra)
    ratio = in_range("ratio", ratio, 1.0)
    rp, ra, ratio = np.broadcast_arrays(rp, ra, ratio)
    valid = (rp <= 1.0) & (ra >= ratio) & (ra >= rp)
    rp_v, ra_v = np.where(valid, rp, 0.5), np.where(valid, ra, 2.0)
    a, e = 0.5 * (rp_v + ra_v), (ra_v - rp_v) / (ra_v + rp_v)
    p = a * (1 - e * e)
    cost = np.zeros(rp.shape)
    for r_circ in (np.ones(rp.shape), np.where(valid, ratio, 1.0)):
        with np.errstate(invalid="ignore", divide="ignore"):
            cos_nu = np.where(e > 0, (p / r_circ - 1) / np.where(e > 0, e, 1.0), 1.0)
        nu = np.arccos(np.clip(cos_nu, -1, 1))
        r, v = conics.perifocal_state(p, e, nu)
        v_circ = np.stack([-r[..., 1], r[..., 0]], axis=-1) / (
            np.linalg.norm(r, axis=-1, keepdims=True) ** 1.5
        )
        cost = cost + np.linalg.norm(v - v_circ, axis=-1)
    return np.where(valid, cost, np.inf)[()]


class Primer(NamedTuple):
    """Lawden's primer vector along a coast."""

    #: Sample times, from 0 to the end of the coast.
    t: np.ndarray
    #: |p(t)|.
    norm: np.ndarray
    #: The Hamiltonian ``H = ṗ · v - p · g`` (constant along a coast; 0 in the time-open
    #: problem).
    hamiltonian: np.ndarray
    #: p at the end (the unit impulse direction it was aimed at).
    end: np.ndarray


def primer_vector(r0, v0, duration, u1, u2, *, n=181, step=1e-4):
    """Lawden's primer vector along the coast between two impulses of directions u1, u2.

    The primer obeys ``p̈ = G(r) p`` (G the gravity gradient) along the coast, so
    ``p(t) = Φ_rr p0 + Φ_rv ṗ0`` with the state-transition matrix Φ of the coasting
    trajectory. Φ is obtained by central differences (``step``, truncation ``O(step²)``)
    of trajectories integrated with DOP853 (tolerance 1e-12); ``p0 = u1`` and ``ṗ0`` is
    chosen so that ``p`` reaches ``u2`` at the end (Lawden 1963).

    Parameters
    ----------
    r0, v0 : array_like, shape (2,)
        The state after the first impulse.
    duration : float
        Length of the coast, > 0.
    u1, u2 : array_like, shape (2,)
        Unit directions of the two impulses.
    n : int, optional
        Samples along the coast.
    step : float, optional
        Difference step of Φ.

    Returns
    -------
    Primer

    Examples
    --------
    Along half the unit circle between two tangential impulses the primer is the unit
    tangent: |p| = 1 and H = 0 throughout:

    >>> pr = primer_vector([1.0, 0.0], [0.0, 1.0], np.pi, [0.0, 1.0], [0.0, -1.0], n=7)
    >>> bool(np.allclose(pr.norm, 1.0, atol=1e-7)), bool(abs(pr.hamiltonian).max() < 1e-7)
    (True, True)
    """
    r0, v0 = vectors("r0", r0, dims=(2,)), vectors("v0", v0, dims=(2,))
    u1, u2 = vectors("u1", u1, dims=(2,)), vectors("u2", u2, dims=(2,))
    duration = float(positive("duration", duration))
    h = float(positive("step", step))
    ts = np.linspace(0.0, duration, int(n))
    x0 = np.concatenate([r0, v0])
    kicks = np.array([x0 + s * h * np.eye(4)[k] for k in range(4) for s in (1, -1)])
    r, v = integrate_two_body(kicks[:, :2], kicks[:, 2:], ts)
    x = np.concatenate([r, v], axis=-1)
    phi = np.stack([(x[:, 2 * k] - x[:, 2 * k + 1]) / (2 * h) for k in range(4)], axis=-1)
    dp0 = np.linalg.solve(phi[-1, :2, 2:], u2 - phi[-1, :2, :2] @ u1)
    y = phi @ np.concatenate([u1, dp0])
    rr, vv = integrate_two_body(r0, v0, ts)
    g = two_body_acceleration(rr)
    ham = np.sum(y[:, 2:] * vv, axis=-1) - np.sum(y[:, :2] * g, axis=-1)
    return Primer(ts, np.linalg.norm(y[:, :2], axis=-1), ham, y[-1, :2])
