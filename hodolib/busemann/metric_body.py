"""Busemann's metric body: the orbits one infinitesimal impulse can reach.

For an initial ellipse E (eccentricity ``e``, major axis ``ell``, Culp's ℓ) an impulse of
magnitude ``dv`` applied at every position of the orbit and in every direction of the
plane moves E's point of the configuration space (:mod:`hodolib.busemann.configuration_space`)
to a closed surface around E: the *metric body* (Busemann 1965; Culp 1966, II.a-c). Only
its convex portion, the part that lies on its convex hull, can belong to an optimal
maneuver.

Conventions (those of Culp, II.b-c, checked against real orbit changes in the tests):

Position on the orbit
    ``delta`` (Culp's δ) is the angle at the vacant focus F from the line F->O to the
    line F->P, measured from periapsis in the direction of motion: ``delta = 0`` at
    periapsis, ``pi`` at apoapsis. It is the true anomaly seen from the vacant focus,
    ``delta = theta - 2 gamma`` with ``gamma`` the flight-path angle. The motion is
    counterclockwise (right-handed about the ℓ axis).
Impulse direction
    ``psi`` (Culp's ψ) is the angle from the velocity to the impulse, positive toward the
    *outer* normal of the orbit: for counterclockwise motion that is the velocity turned
    clockwise by 90°, the side with a positive radial component, so "away from the orbit"
    and "away from the centre" pick the same side. A positive ``psi`` raises the
    flight-path angle.
Metric-body frame
    Origin at E; ``x`` along f̄ (from O to the vacant focus), ``z`` along ℓ and
    ``y = z x x`` (Culp's eq. (20)). For a circle, where f̄ = 0, the frame is the limit
    ``e -> 0`` at a fixed periapsis direction: ``x`` points away from periapsis.

Lengths and ``mu`` are in one consistent set of units (canonical, ``mu = 1``, by default).
"""

from typing import NamedTuple

import numpy as np
from scipy.spatial import ConvexHull

from hodolib.busemann import configuration_space
from hodolib.twobody import conics
from hodolib.twobody.validation import eccentricity, finite, in_range, positive, vectors

__all__ = [
    "MetricBodyHull",
    "anomaly_parameters",
    "apply_impulse",
    "convex_portion",
    "delta_from_true_anomaly",
    "developable_surfaces",
    "impulse_difference_error",
    "impulse_displacement",
    "impulse_point",
    "impulse_difference_step",
    "impulse_truncation_coefficient",
    "metric_body_from_impulses",
    "hull_depth",
    "impulse_vector",
    "metric_body_normal",
    "metric_body_surface",
    "metric_body_xi_eta",
    "position_from_delta",
    "spatial_metric_body",
]

_TAU = 2.0 * np.pi


def position_from_delta(e, ell, delta):
    """Radius and true anomaly of the orbit position seen at angle δ from the vacant focus.

    In the triangle O F P (|OF| = f = e ℓ, |FP| = ℓ - r, |OP| = r) the law of cosines at F
    gives ``r = ℓ (1 + e² - 2e cos δ) / (2 (1 - e cos δ))``, and the exterior angle at P,
    twice the flight-path angle, gives ``θ = δ + 2 atan2(e sin δ, 1 - e cos δ)``,
    equivalently ``tan(δ/2) = (1 - e)/(1 + e) tan(θ/2)``.

    Parameters
    ----------
    e : array_like
        Eccentricity, in [0, 1).
    ell : array_like
        Major axis ℓ = 2a, > 0.
    delta : array_like
        Culp's δ, radians (any finite value; the result follows it continuously).

    Returns
    -------
    r, theta : ndarray
        Radius and true anomaly θ; ``theta`` lies in [0, 2π) when ``delta`` does.

    Examples
    --------
    Periapsis and apoapsis are seen from both foci along the apse line; at the end of the
    minor axis (r = a) the vacant focus sees P at δ = arccos(e):

    >>> r, theta = position_from_delta(0.5, 2.0, np.array([0.0, np.pi]))
    >>> r, theta / np.pi
    (array([0.5, 1.5]), array([0., 1.]))
    >>> r, theta = position_from_delta(0.5, 2.0, np.arccos(0.5))
    >>> float(r), round(float(np.degrees(theta)), 9)
    (1.0, 120.0)
    """
    return _position(eccentricity(e, "ellipse"), positive("ell", ell), finite("delta", delta))


def _position(e, ell, delta):
    """:func:`position_from_delta` for checked input."""
    e, ell, delta = np.broadcast_arrays(e, ell, delta)
    c = np.cos(delta)
    r = ell * (1.0 + e * e - 2.0 * e * c) / (2.0 * (1.0 - e * c))
    theta = delta + 2.0 * np.arctan2(e * np.sin(delta), 1.0 - e * c)
    return r[()], theta[()]


def anomaly_parameters(e, theta, psi_star):
    """Culp's (δ, ψ) of an impulse given by its true anomaly θ and its direction ψ*.

    ψ* is measured from the local horizontal (eq. (52)): ``ψ = ψ* - γ``; the position is
    ``δ = θ - 2γ`` (:func:`delta_from_true_anomaly`), in [0, 2π). γ is the flight-path angle.

    Parameters
    ----------
    e : array_like
        Eccentricity, in [0, 1).
    theta, psi_star : array_like
        Radians.

    Returns
    -------
    delta, psi : ndarray

    Examples
    --------
    At θ = 90° of e = 0.5, γ = atan(0.5) = 26.57°: an impulse along the velocity (ψ* = γ)
    has ψ = 0:

    >>> d, p = anomaly_parameters(0.5, np.pi / 2, np.arctan(0.5))
    >>> round(float(np.degrees(d)), 6), round(float(p), 12) + 0.0
    (36.869898, 0.0)
    """
    e = eccentricity(e, "ellipse")
    theta = finite("theta", theta)
    psi_star = finite("psi_star", psi_star)
    gamma = conics.flight_path_angle(e, theta)
    return np.mod(theta - 2.0 * gamma, _TAU)[()], (psi_star - gamma)[()]


def delta_from_true_anomaly(e, theta):
    """Culp's δ of the orbit position at true anomaly θ: δ = θ - 2γ.

    The angle O P F at P is twice the flight-path angle γ (the tangent bisects the
    exterior angle of the focal radii), so the angle at F is θ - 2γ.

    Parameters
    ----------
    e : array_like
        Eccentricity, in [0, 1).
    theta : array_like
        True anomaly, radians.

    Returns
    -------
    ndarray
        δ, in [0, 2π) when ``theta`` is.

    Examples
    --------
    >>> delta_from_true_anomaly(0.5, np.radians([0.0, 120.0, 180.0])).round(12)
    array([0.        , 1.04719755, 3.14159265])
    >>> delta_from_true_anomaly(1.0, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: e must lie in [0, 1) for an ellipse; got 1.0
    """
    e = eccentricity(e, "ellipse")
    theta = finite("theta", theta)
    return np.asarray(theta - 2.0 * conics.flight_path_angle(e, theta))[()]


def _semi_axes(e, ell, delta, dv, mu):
    """Semi-axes (Culp's ξ and η amplitudes) of the ellipse generated at position δ.

    ``a_xi = v ℓ² dv / μ`` (eq. (7)) and ``b_eta = v r ℓ dv / μ`` (eq. (11)), written with
    (17) as functions of δ; also returns Z = (1 + e² - 2e cos δ)^(1/2).
    """
    c = np.cos(delta)
    z = np.sqrt(1.0 + e * e - 2.0 * e * c)
    scale = dv * np.sqrt(2.0 * ell**3 * (1.0 - e * e) / mu)
    return scale / z, scale * z / (2.0 * (1.0 - e * c)), z, scale


def _checked(e, ell, delta, psi, dv, mu):
    e = eccentricity(e, "ellipse")
    ell = positive("ell", ell)
    delta = finite("delta", delta)
    psi = finite("psi", psi)
    dv = finite("dv", dv)
    mu = positive("mu", mu)
    return np.broadcast_arrays(e, ell, delta, psi, dv, mu)


def metric_body_xi_eta(e, ell, delta, psi, dv=1.0, mu=1.0):
    """Culp's coordinates ξ, η of the metric body, eq. (19).

    ξ is the displacement of the vacant focus along P->F, equal to the change of the major
    axis dℓ; η is its displacement perpendicular to P->F (clockwise from it), 2 dγ (ℓ - r):

    ``ξ = dv μ^(-1/2) [2ℓ³(1 - e²) / Z²]^(1/2) cos ψ``,
    ``η = dv μ^(-1/2) [2ℓ³(1 - e²)]^(1/2) Z / (2(1 - e cos δ)) sin ψ``,
    ``Z² = 1 + e² - 2e cos δ``.

    Parameters
    ----------
    e : array_like
        Eccentricity, in [0, 1).
    ell : array_like
        Major axis ℓ, > 0.
    delta, psi : array_like
        Position δ and impulse direction ψ, radians (see the module conventions).
    dv : array_like, optional
        Impulse magnitude (the body scales linearly with it).
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    xi, eta : ndarray

    Examples
    --------
    On a circular orbit of radius 1 (ℓ = 2, v = 1) a tangential impulse changes ℓ by
    v ℓ² dv / μ = 4 dv, a normal one turns F about P by 2 dγ (ℓ - r) = 2 dv:

    >>> xi, eta = metric_body_xi_eta(0.0, 2.0, 0.3, np.array([0.0, np.pi / 2]))
    >>> xi.round(12), eta.round(12)
    (array([4., 0.]), array([0., 2.]))
    """
    return _xi_eta(*_checked(e, ell, delta, psi, dv, mu))


def _xi_eta(e, ell, delta, psi, dv, mu):
    """:func:`metric_body_xi_eta` for checked input."""
    e, ell, delta, psi, dv, mu = np.broadcast_arrays(e, ell, delta, psi, dv, mu)
    a_xi, b_eta, _, _ = _semi_axes(e, ell, delta, dv, mu)
    return (a_xi * np.cos(psi))[()], (b_eta * np.sin(psi))[()]


def metric_body_surface(e, ell, delta, psi, dv=1.0, mu=1.0):
    """Point ρ(ψ, δ) of the metric body in the metric-body frame, eqs. (20)-(21).

    ``x = ξ cos δ + η sin δ``, ``y = ξ sin δ - η cos δ``, ``z = ξ``: the unit vector
    P->F is (cos δ, sin δ) in the frame with x along f̄, and the rotation of F about P
    that a positive ψ causes is clockwise.

    Parameters
    ----------
    e, ell, delta, psi, dv, mu : array_like
        As for :func:`metric_body_xi_eta`.

    Returns
    -------
    ndarray, shape (..., 3)
        ``(x, y, z)``: the change of the vacant-focus vector along and across f̄, and the
        change of ℓ, for the impulse ``dv`` at δ in the direction ψ (to first order).

    Examples
    --------
    A forward tangential impulse at periapsis pushes F away from O along f̄ and raises ℓ
    by the same amount (a generator of the associated cone):

    >>> metric_body_surface(0.5, 2.0, 0.0, 0.0, dv=1e-3).round(9)
    array([0.00692820, 0.        , 0.00692820])
    """
    return _surface(*_checked(e, ell, delta, psi, dv, mu))


def _surface(e, ell, delta, psi, dv, mu):
    """:func:`metric_body_surface` for checked input."""
    e, ell, delta, psi, dv, mu = np.broadcast_arrays(e, ell, delta, psi, dv, mu)
    a_xi, b_eta, _, _ = _semi_axes(e, ell, delta, dv, mu)
    xi, eta = a_xi * np.cos(psi), b_eta * np.sin(psi)
    c, s = np.cos(delta), np.sin(delta)
    return np.stack([xi * c + eta * s, xi * s - eta * c, xi], axis=-1)


def impulse_point(e, ell, theta, psi_star, dv=1.0, mu=1.0):
    """The point of the metric body of the impulse at true anomaly θ, direction ψ*.

    :func:`metric_body_surface` at the parameters of :func:`anomaly_parameters`: Culp's
    construction (II.g) gives impulses by θ and ψ* (from the local horizontal, eq. (52)).

    Examples
    --------
    At periapsis ψ* = ψ and δ = θ = 0:

    >>> here = impulse_point(0.5, 2.0, 0.0, 0.3)
    >>> bool(np.allclose(here, metric_body_surface(0.5, 2.0, 0.0, 0.3)))
    True
    """
    delta, psi = anomaly_parameters(e, theta, psi_star)
    return metric_body_surface(e, ell, delta, psi, dv, mu)


def metric_body_normal(e, ell, delta, psi, dv=1.0, mu=1.0):
    """Normal vector n = ∂ρ/∂ψ × ∂ρ/∂δ of the metric body, eq. (22), in closed form.

    With u = (cos δ, sin δ, 0), w = (sin δ, -cos δ, 0), k = (0, 0, 1) the surface is
    ρ = ξ (u + k) + η w, and u' = -w, w' = u, so

    ``∂ρ/∂ψ = -a sin ψ (u + k) + b cos ψ w``,
    ``∂ρ/∂δ = a' cos ψ (u + k) - a cos ψ w + b' sin ψ w + b sin ψ u``

    with ``a``, ``b`` the semi-axes of ξ and η and primes d/dδ. It vanishes only for
    tangential impulses (ψ = 0, π) where the velocity is horizontal: at the apses, and all
    around a circular orbit.

    Parameters
    ----------
    e, ell, delta, psi, dv, mu : array_like
        As for :func:`metric_body_xi_eta`.

    Returns
    -------
    ndarray, shape (..., 3)
        Not normalised, and not consistently outward: since rho(psi + pi) = -rho while the
        cross product keeps its sign, no fixed orientation of it points out of the body
        everywhere (orient it by the sign of n . rho where that matters, as
        :func:`hodolib.busemann.necessary_condition.unit_body` does).

    Examples
    --------
    For a circular orbit the body is a surface of revolution about z; the normal of a
    normal impulse is horizontal and radial:

    >>> metric_body_normal(0.0, 2.0, 0.0, np.pi / 2).round(12)
    array([ 0., -8.,  0.])
    >>> metric_body_surface(0.0, 2.0, 0.0, np.pi / 2).round(12)
    array([ 0., -2.,  0.])
    """
    return _normal(*_checked(e, ell, delta, psi, dv, mu))


def _normal(e, ell, delta, psi, dv, mu):
    """:func:`metric_body_normal` for checked input."""
    e, ell, delta, psi, dv, mu = np.broadcast_arrays(e, ell, delta, psi, dv, mu)
    a, b, z, scale = _semi_axes(e, ell, delta, dv, mu)
    c, s = np.cos(delta), np.sin(delta)
    cp, sp = np.cos(psi), np.sin(psi)
    one_m = 1.0 - e * c
    da = -scale * e * s / z**3
    db = 0.5 * scale * e * s * (one_m / z - z) / one_m**2
    u = np.stack([c, s, np.zeros_like(c)], axis=-1)
    w = np.stack([s, -c, np.zeros_like(c)], axis=-1)
    k = np.zeros_like(u)
    k[..., 2] = 1.0
    d_psi = (-a * sp)[..., None] * (u + k) + (b * cp)[..., None] * w
    d_delta = (
        (da * cp)[..., None] * (u + k) + (db * sp - a * cp)[..., None] * w + (b * sp)[..., None] * u
    )
    return np.cross(d_psi, d_delta)


def impulse_vector(r, v, psi, dv):
    """The impulse of magnitude dv at angle ψ from the velocity, toward the outer normal.

    The outer normal is the velocity turned by 90° against the sense of motion (clockwise
    for counterclockwise motion): its radial component ``r · n = |h| / v`` is positive.

    Parameters
    ----------
    r, v : array_like, shape (..., 2)
        Position and velocity in the orbital plane.
    psi : array_like
        Culp's ψ, radians.
    dv : array_like
        Magnitude; a negative ``dv`` is the impulse in the direction ψ + π.

    Returns
    -------
    ndarray, shape (..., 2)

    Examples
    --------
    At periapsis of a counterclockwise orbit the outer normal is radially outward:

    >>> impulse_vector([1.0, 0.0], [0.0, 1.2], np.array([0.0, np.pi / 2]), 0.1).round(12)
    array([[0. , 0.1],
           [0.1, 0. ]])
    """
    r = vectors("r", r, dims=(2,))
    v = vectors("v", v, dims=(2,))
    psi = finite("psi", psi)
    dv = finite("dv", dv)
    t = v / np.linalg.norm(v, axis=-1, keepdims=True)
    h = r[..., 0] * v[..., 1] - r[..., 1] * v[..., 0]
    turn = np.where(h >= 0.0, 1.0, -1.0)[..., None]
    outer = turn * np.stack([t[..., 1], -t[..., 0]], axis=-1)
    return dv[..., None] * (np.cos(psi)[..., None] * t + np.sin(psi)[..., None] * outer)


def _turned(x, angle):
    """Planar vectors (..., 2) turned counterclockwise by ``angle`` (perifocal -> inertial)."""
    z = (x[..., 0] + 1j * x[..., 1]) * np.exp(1j * angle)
    return np.stack([z.real, z.imag], axis=-1)


def apply_impulse(point, delta, psi, dv, mu=1.0):
    """The configuration-space point of an orbit after a real impulse at position δ.

    The orbit is given by its point ``(f_x, f_y, ℓ)`` (any orientation, counterclockwise
    motion). The state at δ comes from the conic (:func:`hodolib.twobody.conics.perifocal_state`);
    the impulse is added to the velocity and the new orbit is recomputed from the state
    (:func:`hodolib.busemann.configuration_space.orbit_point`). Nothing is linearised.

    Parameters
    ----------
    point : array_like, shape (..., 3)
        The orbit before the impulse, inside Σ (e < 1).
    delta, psi : array_like
        Position δ on that orbit and direction ψ of the impulse, radians. For a circle δ
        is measured from the ``f_x`` axis (its periapsis direction by convention).
    dv : array_like
        Impulse magnitude (negative: the direction ψ + π).
    mu : array_like, optional
        Gravitational parameter.

    Returns
    -------
    ndarray, shape (..., 3)

    Raises
    ------
    ValueError
        If the impulse makes the orbit parabolic or hyperbolic.

    Examples
    --------
    A tangential impulse of 0.2 at the periapsis of the unit circle (v = 1 -> 1.2); the
    vacant focus moves to the far side of O:

    >>> apply_impulse([0.0, 0.0, 2.0], 0.0, 0.0, 0.2).round(6) + 0.0
    array([-1.571429,  0.      ,  3.571429])
    """
    ell, e, argp = configuration_space.elements_from_orbit_point(point)
    delta = finite("delta", delta)
    psi = finite("psi", psi)
    dv = finite("dv", dv)
    mu = positive("mu", mu)
    ell, e, argp, delta, psi, dv, mu = np.broadcast_arrays(ell, e, argp, delta, psi, dv, mu)
    _, theta = position_from_delta(e, ell, delta)
    r_pf, v_pf = conics.perifocal_state(0.5 * ell * (1.0 - e * e), e, theta, mu)
    r, v = _turned(r_pf, argp), _turned(v_pf, argp)
    return configuration_space.orbit_point(r, v + impulse_vector(r, v, psi, dv), mu)


def impulse_displacement(e, ell, delta, psi, dv, mu=1.0):
    """The real change of the orbit's point from a finite impulse, in the metric-body frame.

    The independent reference for eqs. (4)-(20): the orbit with periapsis on the ``f_x``
    axis receives the impulse ``dv`` at δ in the direction ψ (:func:`apply_impulse`), and
    the change of ``(f_x, f_y, ℓ)`` is expressed in the frame with x along f̄ (here
    ``-f_x``), y = z × x and z along ℓ. Divided by ``dv`` it tends to
    :func:`metric_body_surface` with ``dv = 1`` as ``dv -> 0``.

    Parameters
    ----------
    e : array_like
        Eccentricity, in [0, 1).
    ell : array_like
        Major axis, > 0.
    delta, psi : array_like
        Position and direction, radians.
    dv : array_like
        Impulse magnitude (negative: the direction ψ + π, for central differences).
    mu : array_like, optional
        Gravitational parameter.

    Returns
    -------
    ndarray, shape (..., 3)
        ``(Δx, Δy, Δℓ)``.

    Examples
    --------
    >>> d = impulse_displacement(0.5, 2.0, 0.0, 0.0, 1e-6) / 1e-6
    >>> d.round(5) + 0.0
    array([6.92823, 0.     , 6.92823])
    >>> impulse_displacement(1.0, 2.0, 0.0, 0.0, 1e-6)
    Traceback (most recent call last):
    ...
    ValueError: e must lie in [0, 1) for an ellipse; got 1.0
    """
    e = eccentricity(e, "ellipse")
    ell = positive("ell", ell)
    point = configuration_space.orbit_point_from_elements(ell, e, 0.0)
    change = apply_impulse(point, delta, psi, dv, mu) - point
    return change * np.array([-1.0, -1.0, 1.0])


def metric_body_from_impulses(e, ell, delta, psi, dv, mu=1.0, *, order=2):
    """The metric body per unit dv from real impulses: a central difference of the orbit change.

    The real first-order change of the orbit's point, with nothing linearised: the
    displacements of :func:`impulse_displacement` for the impulses ``±dv`` (and ``±2 dv``)
    combined by a central difference in ``dv``. It tends to :func:`metric_body_surface`
    with ``dv = 1``. With ``order=2``, ``(X(dv) - X(-dv)) / (2 dv)``, whose truncation is
    ``κ dv²`` of the local size ``v ℓ² / μ`` (:func:`impulse_truncation_coefficient`); with
    ``order=4`` the five-point stencil of
    :func:`hodolib.numerics.differences.central_difference`, truncation ``O(dv⁴)``. Rounding
    adds about ``eps ℓ (ℓ / r) / dv`` of the local size.

    Parameters
    ----------
    e, ell, delta, psi : array_like
        Orbit, position and direction (as for :func:`impulse_displacement`).
    dv : array_like
        The step, > 0 (one, or one per case).
    mu : array_like, optional
        Gravitational parameter.
    order : {2, 4}, optional
        Order of the central difference.

    Returns
    -------
    ndarray, shape (..., 3)

    Examples
    --------
    A forward tangential impulse at periapsis of e = 0.5: the body point is
    ``(12 / 3^(1/2), 0, 12 / 3^(1/2))`` (:func:`metric_body_surface`); the second-order
    difference is off by 1.4e-7 of it at dv = 1e-4 (κ dv² = 1.43e-7, κ = 14.3 there), the
    fourth-order one by about 1e-12:

    >>> exact = metric_body_surface(0.5, 2.0, 0.0, 0.0)
    >>> second = metric_body_from_impulses(0.5, 2.0, 0.0, 0.0, 1e-4)
    >>> fourth = metric_body_from_impulses(0.5, 2.0, 0.0, 0.0, 1e-4, order=4)
    >>> float(((second[2] - exact[2]) / exact[2]).round(9)), bool(abs(fourth - exact).max() < 1e-11)
    (1.4e-07, True)
    >>> metric_body_from_impulses(0.5, 2.0, 0.0, 0.0, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: dv must lie in (0, inf]; got 0.0
    """
    from hodolib.numerics.differences import central_difference

    e = eccentricity(e, "ellipse")
    ell = positive("ell", ell)
    delta, psi = finite("delta", delta), finite("psi", psi)
    dv = positive("dv", dv)
    mu = positive("mu", mu)
    if order not in (2, 4):
        raise ValueError(f"order must be 2 or 4; got {order!r}")
    point = configuration_space.orbit_point_from_elements(ell, e, 0.0)
    frame = np.array([-1.0, -1.0, 1.0])

    def change(s):
        # s is the impulse in units of dv: a unit step of the stencil is dv itself
        return (apply_impulse(point, delta, psi, s * dv, mu) - point) * frame

    if order == 2:
        return (change(1.0) - change(-1.0)) / (2.0 * dv[..., None])
    return central_difference(change, 0.0, 1.0) / dv[..., None]


def impulse_truncation_coefficient(e, ell, delta, mu=1.0):
    """Coefficient κ of the O(dv²) error of a central difference of the real orbit change.

    ``(X(dv) - X(-dv)) / (2 dv)`` with ``X`` from :func:`impulse_displacement` differs
    from the first-order displacement (:func:`metric_body_surface`) by about
    ``κ dv² · v ℓ² / μ`` at most, ``v ℓ² / μ`` being the size of the body's ellipse at δ.
    The major axis ``ℓ(v) = 2μ / (v_e² - v²)`` (``v_e`` the escape speed, and
    ``v_e² - v² = 2μ / ℓ`` by vis-viva) is the most singular component; its third
    derivative over six times its first is ``2 / (v_e² - v²) + 4 v² / (v_e² - v²)²``, that
    is ``ℓ/μ + (v ℓ / μ)²``. The direction of the velocity, turned by
    ``atan(dv sin ψ / (v + dv cos ψ))``, adds ``1 / v²`` (its relative error is at most
    ``(dv / v)² / 3``).

    Parameters
    ----------
    e, ell, delta : array_like
        Orbit and position (as for :func:`position_from_delta`).
    mu : array_like, optional
        Gravitational parameter.

    Returns
    -------
    ndarray
        κ, in units of 1 / speed².

    Examples
    --------
    On the unit circle (v = 1, ℓ = 2): 2 + 4 + 1.

    >>> float(impulse_truncation_coefficient(0.0, 2.0, 0.0))
    7.0
    """
    mu = positive("mu", mu)
    r, _ = position_from_delta(e, ell, delta)
    v2 = mu * (2.0 / r - 2.0 / ell)
    return (ell / mu + v2 * (ell / mu) ** 2 + 1.0 / v2)[()]


# Sum of |weights| of the central stencils of the first derivative (per unit step).
_STENCIL_WEIGHT = {2: 1.0, 4: 1.5}


def impulse_difference_error(e, ell, delta, dv, *, order=2, mu=1.0):
    """Error estimates of a central difference of the real orbit change, per unit local size.

    For :func:`metric_body_from_impulses` (and any central difference in ``dv`` of the
    orbit's point after real impulses at δ): the truncation, ``κ dv²`` for the second-order
    difference and ``4 (κ dv²)²`` for the fourth-order one, with κ of
    :func:`impulse_truncation_coefficient`; and the rounding, ten ulps of the major axis
    amplified by ``ℓ / r`` (the cancellation in ``2/r - v²/μ`` of vis-viva), times the
    stencil's sum of weights, divided by ``dv``. Both are in units of the size ``v ℓ² / μ``
    of the body's ellipse at δ.

    The fourth-order coefficient: the major axis ``ℓ(v) = 2μ / (v_e² - v²)`` is a
    geometric series in ``dv`` about ``v``, ``f^(k) / (k! f') = s^(k-1)`` with ``s² = κ``;
    the five-point stencil's error ``dv⁴ f^(5) / 30`` is then ``4 κ² dv⁴`` of ``f'``.

    Parameters
    ----------
    e, ell, delta : array_like
        Orbit and position.
    dv : array_like
        The step, > 0.
    order : {2, 4}, optional
    mu : array_like, optional

    Returns
    -------
    truncation, rounding : ndarray

    Examples
    --------
    At periapsis of e = 0.5 (κ = 14.3) with dv = 1e-3:

    >>> trunc, rnd = impulse_difference_error(0.5, 2.0, 0.0, 1e-3, order=4)
    >>> float(trunc.round(12)), bool(rnd < 1e-11)
    (8.2e-10, True)
    """
    if order not in _STENCIL_WEIGHT:
        raise ValueError(f"order must be 2 or 4; got {order!r}")
    e = eccentricity(e, "ellipse")
    ell = positive("ell", ell)
    delta = finite("delta", delta)
    dv = positive("dv", dv)
    mu = positive("mu", mu)
    r, _ = _position(e, ell, delta)
    v2 = mu * (2.0 / r - 2.0 / ell)
    kappa = ell / mu + v2 * (ell / mu) ** 2 + 1.0 / v2
    second = kappa * dv**2
    truncation = second if order == 2 else 4.0 * second**2
    size = np.sqrt(v2) * ell**2 / mu
    eps = np.finfo(float).eps
    rounding = 10.0 * eps * ell * (ell / r) * _STENCIL_WEIGHT[order] / dv / size
    return truncation[()], rounding[()]


def impulse_difference_step(e, ell, delta, truncation, *, order=2, mu=1.0):
    """The step ``dv`` at which a central difference of the real orbit change has the given
    truncation (per unit local size; see :func:`impulse_difference_error`).

    Examples
    --------
    >>> dv = impulse_difference_step(0.5, 2.0, 0.0, 1e-12, order=4)
    >>> float(impulse_difference_error(0.5, 2.0, 0.0, dv, order=4)[0])
    1e-12
    """
    if order not in _STENCIL_WEIGHT:
        raise ValueError(f"order must be 2 or 4; got {order!r}")
    truncation = positive("truncation", truncation)
    kappa = impulse_truncation_coefficient(e, ell, delta, mu)
    second = truncation if order == 2 else np.sqrt(truncation / 4.0)
    return np.sqrt(second / kappa)[()]


def spatial_metric_body(p, e, inc, raan, argp, nu, azimuth, elevation, dv=1e-4, mu=1.0):
    """The metric body of an orbit in space: the elements' change per unit impulse.

    The non-coplanar problem (Culp 1966, III.c): an orbit is five elements
    ``(a, e, i, Ω, ω)`` and an impulse three parameters, the true anomaly ν of its point and
    its direction, at ``azimuth`` from the local horizontal's transverse direction toward the
    radial and ``elevation`` out of the orbital plane. The real impulses ``±dv`` are added
    to the state vector (:func:`hodolib.twobody.conics.elements_to_state`) and the elements
    recomputed (:func:`hodolib.twobody.conics.state_to_elements`); their central
    difference over ``2 dv`` is the body point, with a truncation ``O(dv²)``.

    Parameters
    ----------
    p, e, inc, raan, argp : float
        The orbit (semi-latus rectum, eccentricity, inclination, node, argument of
        periapsis; radians). Inclined, so that the node and the periapsis are defined.
    nu, azimuth, elevation : float
        The impulse, radians.
    dv, mu : float, optional

    Returns
    -------
    ndarray, shape (5,)
        ``d(a, e, i, Ω, ω) / dv``.

    Examples
    --------
    A tangential impulse at periapsis (speed ``(μ/p)^(1/2) (1 + e)``) changes a by
    ``2 a² v / μ`` (vis-viva) and leaves the plane alone:

    >>> rate = spatial_metric_body(1.0, 0.1, 0.5, 0.3, 0.2, 0.0, 0.0, 0.0)
    >>> a, v = 1 / 0.99, 1.1
    >>> bool(np.isclose(rate[0], 2 * a**2 * v, rtol=1e-7)), bool(np.allclose(rate[2:4], 0.0))
    (True, True)
    """
    dv = float(positive("dv", dv))
    r, v = conics.elements_to_state(p, e, inc, raan, argp, nu, mu)
    h = np.cross(r, v)
    transverse = np.cross(h, r)
    basis = np.stack(
        [r / np.linalg.norm(r), transverse / np.linalg.norm(transverse), h / np.linalg.norm(h)]
    )
    direction = (
        np.array(
            [
                np.cos(elevation) * np.sin(azimuth),
                np.cos(elevation) * np.cos(azimuth),
                np.sin(elevation),
            ]
        )
        @ basis
    )

    def elements(kick):
        x = conics.state_to_elements(r, v + kick * direction, mu)
        return np.array([x.a, x.e, x.inc, x.raan, x.argp])

    return (elements(dv) - elements(-dv)) / (2 * dv)


class MetricBodyHull(NamedTuple):
    """A sampled metric body and its convex hull (the improved metric body)."""

    #: Sampled positions δ, shape (n_delta,).
    delta: np.ndarray
    #: Sampled impulse directions ψ, shape (n_psi,).
    psi: np.ndarray
    #: Body points ρ(δ, ψ), shape (n_delta, n_psi, 3).
    points: np.ndarray
    #: Which samples lie on the surface of the hull (the convex portion), (n_delta, n_psi).
    on_hull: np.ndarray
    #: The hull of the sample, a :class:`scipy.spatial.ConvexHull`.
    hull: ConvexHull
    #: Culp's R = (2 ℓ³ / μ)^(1/2) dv, the size of the body.
    size: float


def _angle_grid(name, spec):
    if np.ndim(spec) == 0:
        n = int(spec)
        if n != spec or n < 4:
            raise ValueError(f"{name} must be an integer >= 4 or an array of angles; got {spec!r}")
        return np.linspace(0.0, _TAU, n, endpoint=False)
    grid = in_range(name, spec, 0.0, _TAU, high_open=True)
    if grid.ndim != 1 or grid.size < 4 or np.any(np.diff(grid) <= 0):
        raise ValueError(
            f"{name} must be a strictly increasing 1-D array of >= 4 angles in [0, 2π)"
        )
    return grid


def convex_portion(e, ell, delta=360, psi=180, *, dv=1.0, mu=1.0):
    """Sample the metric body, build its convex hull and mark the convex portion.

    The convex hull of the body is Culp's *improved metric body*; the points of the
    original body on its surface are the *convex portion* (II.a). A sampled point is on
    the convex portion when qhull keeps it as a vertex of the hull of the sample, or as a
    point coplanar with a facet, within qhull's rounding tolerance of the hull's surface
    (the tests find these are exactly the points less than 1e-9 R below it, with
    ``R = (2 ℓ³/μ)^(1/2) dv``, Culp's R).

    The hull of a sample lies inside the true hull, so a sampled point strictly inside it
    (:func:`hull_depth` > 0) is strictly inside the improved body: a concave point. A point
    of the true convex portion is an extreme point, hence a vertex of the sampled hull.
    Only points within about a grid cell of a lip's edge can be misclassified, and that
    band shrinks with the grid spacing. Keep the steps in δ and ψ comparable: with a ψ step
    much finer than the δ step, points next to a lip poke out of the hull between two
    sampled ellipses (on a circular orbit, a ψ step below 0.58 of the δ step puts the
    neighbours of the rims on the hull).

    Parameters
    ----------
    e : float
        Eccentricity, in [0, 1).
    ell : float
        Major axis, > 0.
    delta, psi : int or array_like, optional
        Number of equally spaced samples over [0, 2π), or a strictly increasing array of
        angles in [0, 2π) (to refine near the lips).
    dv, mu : float, optional
        Impulse magnitude (> 0) and gravitational parameter.

    Returns
    -------
    MetricBodyHull

    Examples
    --------
    On a circular orbit only the tangential impulses (ψ = 0, π) are on the convex portion:
    the improved body is a can whose rims they are (Culp's Figure 9):

    >>> body = convex_portion(0.0, 2.0, delta=72, psi=36)
    >>> np.unique(np.degrees(body.psi[np.nonzero(body.on_hull)[1]])).round(6)
    array([  0., 180.])
    """
    e = float(eccentricity(e, "ellipse"))
    ell = float(positive("ell", ell))
    dv = float(positive("dv", dv))
    mu = float(positive("mu", mu))
    d = _angle_grid("delta", delta)
    p = _angle_grid("psi", psi)
    points = metric_body_surface(e, ell, d[:, None], p[None, :], dv, mu)
    # scipy's default qhull options include Qc: points within rounding of a facet are
    # reported as coplanar instead of being dropped.
    hull = ConvexHull(points.reshape(-1, 3))
    on_hull = np.zeros(points.shape[0] * points.shape[1], dtype=bool)
    on_hull[hull.vertices] = True
    on_hull[hull.coplanar[:, 0]] = True
    size = float(np.sqrt(2.0 * ell**3 / mu) * dv)
    return MetricBodyHull(d, p, points, on_hull.reshape(points.shape[:2]), hull, size)


def hull_depth(body, points):
    """Signed depth of points below the surface of the improved metric body.

    ``-max_j (n_j · p + d_j)`` over the facet planes ``n_j · x + d_j = 0`` (outer unit
    normals) of the sampled hull: for a point inside, its distance to the surface; zero on
    it; negative outside.

    Parameters
    ----------
    body : MetricBodyHull
        From :func:`convex_portion`.
    points : array_like, shape (..., 3)
        Points in the metric-body frame.

    Returns
    -------
    ndarray, shape (...)

    Examples
    --------
    The centre E lies half the can's height below the lid of a circular orbit's body:

    >>> body = convex_portion(0.0, 2.0, delta=72, psi=36)
    >>> float(hull_depth(body, [0.0, 0.0, 0.0]).round(12))
    4.0
    """
    points = vectors("points", points, dims=(3,))
    flat = points.reshape(-1, 3)
    planes = body.hull.equations
    depth = np.empty(flat.shape[0])
    # Blocks keep the (points x facets) matrix small enough for the cache.
    for start in range(0, flat.shape[0], 2048):
        block = flat[start : start + 2048]
        depth[start : start + 2048] = -(block @ planes[:, :3].T + planes[:, 3]).max(axis=1)
    return depth.reshape(points.shape[:-1])[()]


def developable_surfaces(body):
    """Label each facet of the improved metric body: original lip or developable cover.

    A facet whose three vertices are neighbours on the (δ, ψ) grid is a piece of the
    original body (a *lip*, the convex portion). Every other facet spans a concave
    portion: a *top* facet joins points of the upper half (z > 0) only, a *bottom* facet
    points of the lower half only, a *mantle* facet joins the two halves (Culp, II.b,
    Figure 12).

    Parameters
    ----------
    body : MetricBodyHull
        From :func:`convex_portion`.

    Returns
    -------
    ndarray of str, shape (n_facets,)
        ``"lip"``, ``"top"``, ``"bottom"`` or ``"mantle"`` for each row of
        ``body.hull.simplices``.

    Examples
    --------
    The can of a circular orbit has no lip (its rims are curves), a lid, a floor and a
    mantle:

    >>> labels = developable_surfaces(convex_portion(0.0, 2.0, delta=72, psi=36))
    >>> np.unique(labels).tolist()
    ['bottom', 'mantle', 'top']
    """
    n_delta, n_psi = body.points.shape[:2]
    i, j = np.divmod(body.hull.simplices, n_psi)

    def spread(k, n):
        # Largest cyclic index gap between the vertices of each facet.
        gaps = np.abs(k[:, [0, 1, 2]] - k[:, [1, 2, 0]])
        return np.minimum(gaps, n - gaps).max(axis=1)

    lip = (spread(i, n_delta) <= 1) & (spread(j, n_psi) <= 1)
    up = body.points[i, j, 2] > 0.0
    labels = np.where(up.all(axis=1), "top", np.where((~up).all(axis=1), "bottom", "mantle"))
    return np.where(lip, "lip", labels)
