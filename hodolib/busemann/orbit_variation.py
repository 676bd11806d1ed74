"""Culp's variation of elements: how a finite impulse of fixed direction moves an orbit.

An impulse applied at one position of an elliptic orbit moves its point through Busemann's
configuration space (:mod:`hodolib.busemann.configuration_space`) along an arc. Culp (1966, II.f)
follows the arc with rate equations for the major axis ℓ, the eccentricity e and the true
anomaly θ of the impulse point, with respect to the dimensionless speed increment
``u = v (L/μ)^(1/2)`` of his eq. (39) (``L`` a reference length, the unit in which ℓ is
measured):

``dℓ/du = ℓ S cos ψ``  (40),
``dθ/du = (S/e) [K sin ψ cos δ - cos ψ sin δ]``  (41),
``de/du = S [K sin ψ sin δ + cos ψ (cos δ - e)]``  (43),

with ``S = [2 (ℓ/L) (1 - e²) / Z²]^(1/2)``, ``K = Z² / (2 (1 - e cos δ))`` and
``Z² = 1 + e² - 2 e cos δ``. The argument of periapsis β turns the other way, dβ = -dθ
(34), because the position angle ``θ* = θ + β`` (51) of the impulse point does not change
during an impulse. The direction of the impulse is held fixed relative to the local
horizontal, ``ψ* = ψ + γ`` (52), while its angle ψ from the velocity changes with the
flight-path angle γ (50); δ, the position seen from the vacant focus, follows from θ and e
by (48)-(49).

Conventions are those of :mod:`hodolib.busemann.metric_body`: counterclockwise motion, angles in
radians, ψ* measured from the local horizontal (the direction of motion) toward the
outward radial, so ψ* = π/2 is radially outward. Lengths and ``mu`` are in one consistent
set of units; the rates and ``u`` are dimensionless.

Because the position and the direction relative to the (fixed) local horizontal stay
constant, the finite impulse of the rate equations is the vector ``Δv`` added at once to
the velocity: :func:`impulse_exact` computes that orbit from the state vector, the
independent reference for :func:`integrate_impulse`.
"""

from typing import NamedTuple

import numpy as np
from scipy.integrate import solve_ivp

from hodolib.twobody import conics
from hodolib.twobody.validation import eccentricity, finite, in_range, positive

__all__ = [
    "ElementRates",
    "PlanarElements",
    "admissible_impulse",
    "circularizes",
    "element_rates",
    "impulse_exact",
    "integrate_impulse",
]


class ElementRates(NamedTuple):
    """Rates of Culp's elements with respect to the speed variable u of eq. (39)."""

    #: dℓ/du, eq. (40), in the units of ℓ.
    d_ell: np.ndarray
    #: dθ/du, eq. (41), radians.
    d_theta: np.ndarray
    #: de/du, eq. (43).
    d_e: np.ndarray
    #: dβ/du = -dθ/du, eq. (34), radians.
    d_beta: np.ndarray


class PlanarElements(NamedTuple):
    """A coplanar ellipse and a position on it, in Culp's elements."""

    #: Eccentricity e.
    e: np.ndarray
    #: Major axis ℓ = 2a.
    ell: np.ndarray
    #: True anomaly θ of the impulse point, radians.
    theta: np.ndarray
    #: Argument of periapsis β (from the reference axis), radians.
    beta: np.ndarray


_CIRCULAR = (
    "the orbit becomes circular during the impulse: θ and β are undefined there and "
    "eq. (41) is singular; split the impulse at that point"
)


def _direction(psi_star):
    return in_range("psi_star", psi_star, -np.pi, np.pi)


def _rates(e, ell_over_length, theta, psi_star):
    """Unchecked (40), (41), (43) as functions of θ; returns dℓ/du / ℓ, dθ/du, de/du."""
    c, s = np.cos(theta), np.sin(theta)
    q = 1.0 + e * e + 2.0 * e * c
    # (48) and (49), with (49) brought over the common denominator q so that it stays
    # finite as e -> 0 instead of cancelling two O(1) terms divided by 2e.
    cos_d = (2.0 * e + (1.0 + e * e) * c) / q
    sin_d = (1.0 - e * e) * s / q
    z2 = 1.0 + e * e - 2.0 * e * cos_d
    psi = psi_star - np.arctan2(e * s, 1.0 + e * c)  # (52) with γ from (50)
    cp, sp = np.cos(psi), np.sin(psi)
    scale = np.sqrt(2.0 * ell_over_length * (1.0 - e * e) / z2)
    k = z2 / (2.0 * (1.0 - e * cos_d))
    return (
        scale * cp,
        scale / e * (k * sp * cos_d - cp * sin_d),
        scale * (k * sp * sin_d + cp * (cos_d - e)),
    )


def element_rates(e, ell, theta, psi_star, *, length_unit=1.0):
    """Culp's rate equations (40), (41), (43) and (34) for an impulse at θ in direction ψ*.

    Parameters
    ----------
    e : array_like
        Eccentricity, in (0, 1): θ and β are undefined on a circle.
    ell : array_like
        Major axis ℓ, > 0.
    theta : array_like
        True anomaly θ of the impulse point, radians.
    psi_star : array_like
        Direction ψ* of the impulse from the local horizontal toward the outward radial,
        radians in [-π, π] (eq. (52)).
    length_unit : array_like, optional
        Culp's reference length L of eq. (39), > 0, in the units of ``ell``.

    Returns
    -------
    ElementRates
        ``(d_ell, d_theta, d_e, d_beta)``: dℓ/du, dθ/du, de/du and dβ/du, broadcast.

    Examples
    --------
    At periapsis of e = 0.5, ℓ = 2 (speed √3) a forward tangential impulse raises ℓ by
    v ℓ² = 4√3 per unit of u and leaves the apse line where it is; a radial one turns it
    (the vehicle is now past periapsis: dθ/du > 0, dβ/du < 0) and leaves ℓ alone:

    >>> rates = element_rates(0.5, 2.0, 0.0, np.array([0.0, np.pi / 2]))
    >>> np.round(rates.d_ell, 12) + 0.0, np.round(rates.d_theta, 12) + 0.0
    (array([6.92820323, 0.        ]), array([0.        , 1.73205081]))
    >>> element_rates(0.0, 2.0, 0.0, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: e must lie in (0, 1) for a noncircular ellipse; got 0.0
    """  # noqa: E501
    e = eccentricity(e, "noncircular ellipse")
    ell = positive("ell", ell)
    theta = finite("theta", theta)
    psi_star = _direction(psi_star)
    length_unit = positive("length_unit", length_unit)
    e, ell, theta, psi_star, length_unit = np.broadcast_arrays(e, ell, theta, psi_star, length_unit)
    d_ell, d_theta, d_e = _rates(e, ell / length_unit, theta, psi_star)
    return ElementRates((ell * d_ell)[()], d_theta[()], d_e[()], (-d_theta)[()])


def admissible_impulse(e, ell, theta, psi_star, *, length_unit=1.0):
    """The open interval of Δu whose final orbit is an ellipse traversed in the same sense.

    Parameters
    ----------
    e : array_like
        Eccentricity, in (0, 1).
    ell : array_like
        Major axis ℓ, > 0.
    theta : array_like
        True anomaly of the impulse point, radians.
    psi_star : array_like
        Direction from the local horizontal, radians in [-π, π].
    length_unit : array_like, optional
        Culp's L, > 0.

    Returns
    -------
    low, high : ndarray
        ``low < 0 < high``: impulses ``low < Δu < high`` (negative: the direction ψ* + π)
        leave an ellipse; at the ends the orbit is parabolic or rectilinear.

    Notes
    -----
    In units of (μ/L)^(1/2) the speed is u0² = 2 (L/ℓ) q / (1 - e²) (eq. (44)) and the
    escape speed u_esc² = 2 L / r = 4 (L/ℓ) (1 + e cos θ) / (1 - e²); the impulse makes the
    angle ψ = ψ* - γ with the velocity, so the final speed stays below escape for
    Δu in (-u0 cos ψ - D, -u0 cos ψ + D), D = (u_esc² - u0² sin² ψ)^(1/2). The angular
    momentum keeps its sign while the horizontal speed u0 cos γ + Δu cos ψ* stays positive;
    where it vanishes the orbit degenerates to a line (e = 1). Both conditions are linear or
    convex along the straight segment in velocity space, so they hold all along the impulse
    when they hold at its end.

    Examples
    --------
    On a circular orbit of radius 1 (ℓ = 2, speed 1) a forward tangential impulse escapes
    at Δu = 2^(1/2) - 1; backward, the motion stops at Δu = -1:

    >>> low, high = admissible_impulse(1e-12, 2.0, 0.0, 0.0)
    >>> round(float(low), 12), round(float(high), 12)
    (-1.0, 0.414213562373)
    """
    e = eccentricity(e, "noncircular ellipse")
    ell = positive("ell", ell)
    theta = finite("theta", theta)
    psi_star = _direction(psi_star)
    length_unit = positive("length_unit", length_unit)
    return _admissible(e, ell / length_unit, theta, psi_star)


def _admissible(e, ell_over_length, theta, psi_star):
    c, s = np.cos(theta), np.sin(theta)
    u0 = np.sqrt(2.0 * (1.0 + e * e + 2.0 * e * c) / ((1.0 - e * e) * ell_over_length))
    esc_sq = 4.0 * (1.0 + e * c) / ((1.0 - e * e) * ell_over_length)
    gamma = np.arctan2(e * s, 1.0 + e * c)
    psi = psi_star - gamma
    half = np.sqrt(esc_sq - (u0 * np.sin(psi)) ** 2)
    low, high = -u0 * np.cos(psi) - half, -u0 * np.cos(psi) + half
    cos_star = np.cos(psi_star)
    with np.errstate(divide="ignore"):
        reversal = -u0 * np.cos(gamma) / cos_star
    low = np.where(cos_star > 0.0, np.maximum(low, reversal), low)
    high = np.where(cos_star < 0.0, np.minimum(high, reversal), high)
    return low, high


def circularizes(e, ell, theta, psi_star, delta_u, *, length_unit=1.0):
    """Whether the impulse passes through a circular orbit on its way to Δu.

    The velocity runs along a straight segment from its start in the direction ψ*; the
    orbit is circular where the velocity is horizontal and of circular speed, the point
    (radial 0, horizontal (L/r)^(1/2)) in units of (μ/L)^(1/2). There e = 0, θ and β jump
    and the rate (41) is singular, so the rate equations cannot be integrated through it.

    Parameters
    ----------
    e, ell, theta, psi_star, delta_u : array_like
        As for :func:`integrate_impulse`.
    length_unit : array_like, optional
        Culp's L, > 0.

    Returns
    -------
    ndarray of bool
        True where the segment passes within rounding (1e-12 of the speed) of that point,
        before or at Δu.

    Examples
    --------
    At θ = 90° the horizontal speed is already circular: cancelling the radial speed
    u0 sin γ = e (2 / (ℓ (1 - e²)))^(1/2) with an inward impulse circularises the orbit.

    >>> e, ell = 0.05, 1.3
    >>> radial = e * np.sqrt(2 / (ell * (1 - e * e)))
    >>> circularizes(e, ell, np.pi / 2, -np.pi / 2, np.array([0.5, 1.0, 1.5]) * radial)
    array([False,  True,  True])
    """
    e = eccentricity(e, "noncircular ellipse")
    ell = positive("ell", ell)
    theta = finite("theta", theta)
    psi_star = _direction(psi_star)
    delta_u = finite("delta_u", delta_u)
    length_unit = positive("length_unit", length_unit)
    return _circularizes(e, ell / length_unit, theta, psi_star, delta_u)


def _circularizes(e, ell_over_length, theta, psi_star, delta_u):
    c, s = np.cos(theta), np.sin(theta)
    scale = np.sqrt(2.0 / ((1.0 - e * e) * ell_over_length))  # (μ/p)^(1/2) in these units
    radial, horizontal = scale * e * s, scale * (1.0 + e * c)
    circular = scale * np.sqrt(1.0 + e * c)  # (L/r)^(1/2), r = p / (1 + e cos θ)
    to_circle_r, to_circle_h = -radial, circular - horizontal
    along = to_circle_r * np.sin(psi_star) + to_circle_h * np.cos(psi_star)
    off = np.abs(to_circle_r * np.cos(psi_star) - to_circle_h * np.sin(psi_star))
    reached = np.where(
        delta_u >= 0.0, (along >= 0.0) & (along <= delta_u), (along <= 0.0) & (along >= delta_u)
    )
    return (off <= 1e-12 * horizontal) & reached


def _checked_impulse(e0, ell0, theta0, psi_star, delta_u, beta0, length_unit):
    e0 = eccentricity(e0, "noncircular ellipse", name="e0")
    ell0 = positive("ell0", ell0)
    theta0 = finite("theta0", theta0)
    psi_star = _direction(psi_star)
    delta_u = finite("delta_u", delta_u)
    beta0 = finite("beta0", beta0)
    length_unit = positive("length_unit", length_unit)
    e0, ell0, theta0, psi_star, delta_u, beta0, length_unit = np.broadcast_arrays(
        e0, ell0, theta0, psi_star, delta_u, beta0, length_unit
    )
    low, high = _admissible(e0, ell0 / length_unit, theta0, psi_star)
    bad = (delta_u <= low) | (delta_u >= high)
    if bad.any():
        k = np.flatnonzero(bad.ravel())[0]
        raise ValueError(
            f"delta_u must lie in ({low.ravel()[k]:.6g}, {high.ravel()[k]:.6g}) at this "
            "position and direction (beyond it the orbit escapes or degenerates to a line); "
            f"got {float(delta_u.ravel()[k])!r}"
        )
    return e0, ell0, theta0, psi_star, delta_u, beta0, length_unit


def impulse_exact(e0, ell0, theta0, psi_star, delta_u, *, beta0=0.0, length_unit=1.0, mu=1.0):
    """The orbit after a finite impulse added at once to the state vector.

    The state at θ0 comes from the conic (:func:`hodolib.twobody.conics.elements_to_state`); the
    velocity change ``Δv = Δu (μ/L)^(1/2)`` along ``sin ψ* r̂ + cos ψ* ĥ`` (r̂ radial, ĥ
    the local horizontal in the direction of motion) is added, and the new elements come
    from :func:`hodolib.twobody.conics.state_to_elements`. Nothing is linearised or integrated:
    since the position and ψ* are fixed, this is exactly the finite impulse that the rate
    equations of :func:`integrate_impulse` describe.

    Parameters
    ----------
    e0 : array_like
        Eccentricity before the impulse, in (0, 1).
    ell0 : array_like
        Major axis before the impulse, > 0.
    theta0 : array_like
        True anomaly of the impulse point, radians.
    psi_star : array_like
        Direction from the local horizontal, radians in [-π, π].
    delta_u : array_like
        Magnitude Δu in units of (μ/L)^(1/2) (negative: the direction ψ* + π), inside
        :func:`admissible_impulse`.
    beta0 : array_like, optional
        Argument of periapsis before the impulse, radians.
    length_unit : array_like, optional
        Culp's L, > 0.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    PlanarElements
        ``e``, ``ell``, ``theta`` in (-π, π] and ``beta`` in [0, 2π) after the impulse.

    Raises
    ------
    ValueError
        For bad input, or a ``delta_u`` whose final orbit is parabolic or hyperbolic.

    Examples
    --------
    A forward tangential impulse of 0.2 on a (nearly) circular orbit of radius 1 makes
    that point the periapsis of the ellipse with r v² = 1.44 = 1 + e:

    >>> out = impulse_exact(1e-12, 2.0, 0.0, 0.0, 0.2)
    >>> round(float(out.e), 12), round(float(out.ell), 6), float(out.theta)
    (0.44, 3.571429, 0.0)
    >>> impulse_exact(0.5, 2.0, 0.0, 0.0, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: delta_u must lie in (-1.73205, 0.267949) at this position and direction (beyond it the orbit escapes or degenerates to a line); got 1.0
    """  # noqa: E501
    e0, ell0, theta0, psi_star, delta_u, beta0, length_unit = _checked_impulse(
        e0, ell0, theta0, psi_star, delta_u, beta0, length_unit
    )
    return _impulse_exact(
        e0, ell0, theta0, psi_star, delta_u, beta0, length_unit, positive("mu", mu)
    )


def _impulse_exact(e0, ell0, theta0, psi_star, delta_u, beta0, length_unit, mu):
    """:func:`impulse_exact` for checked input (a ``delta_u`` inside the admissible range)."""
    e0, ell0, theta0, psi_star, delta_u, beta0, length_unit = np.broadcast_arrays(
        e0, ell0, theta0, psi_star, delta_u, beta0, length_unit
    )
    zero = np.zeros_like(e0)
    r, v = conics.elements_to_state(0.5 * ell0 * (1.0 - e0 * e0), e0, zero, zero, beta0, theta0, mu)
    r, v = r[..., :2], v[..., :2]
    radial = r / np.linalg.norm(r, axis=-1, keepdims=True)
    horizontal = np.stack([-radial[..., 1], radial[..., 0]], axis=-1)
    dv = delta_u * np.sqrt(mu / length_unit)
    kick = dv[..., None] * (
        np.sin(psi_star)[..., None] * radial + np.cos(psi_star)[..., None] * horizontal
    )
    el = conics.state_to_elements(r, v + kick, mu)
    return PlanarElements(el.e, 2.0 * el.a, el.nu, el.argp)


def integrate_impulse(
    e0,
    ell0,
    theta0,
    psi_star,
    delta_u,
    *,
    beta0=0.0,
    length_unit=1.0,
    method="DOP853",
    step=1e-3,
    rtol=1e-12,
    atol=1e-12,
    rates=None,
):
    """Follow a finite impulse of fixed direction ψ* through Culp's rate equations.

    The rates (40), (41), (43) are integrated over ``u`` from 0 to Δu at the fixed position
    θ* = θ0 + β0 (eq. (51)); β follows from (51) as ``θ* - θ``. All cases broadcast and
    are integrated together.

    Parameters
    ----------
    e0 : array_like
        Eccentricity before the impulse, in (0, 1).
    ell0 : array_like
        Major axis before the impulse, > 0.
    theta0 : array_like
        True anomaly of the impulse point, radians.
    psi_star : array_like
        Direction from the local horizontal, radians in [-π, π] (constant, eq. (52)).
    delta_u : array_like
        Magnitude Δu (eq. (39)); negative integrates backward (the direction ψ* + π). It
        must lie inside :func:`admissible_impulse`.
    beta0 : array_like, optional
        Argument of periapsis before the impulse, radians.
    length_unit : array_like, optional
        Culp's L, > 0, in the units of ``ell0``.
    method : {"DOP853", "euler"}, optional
        ``"DOP853"``: :func:`scipy.integrate.solve_ivp` with ``rtol``, ``atol`` (on ℓ/L, e
        and θ, one stacked system, so every case gets the step of the most demanding).
        ``"euler"``: Euler's method with steps ``step`` in u, the scheme of Culp's sample
        maneuver (III.b, steps of .001), first order in ``step``.
    step : float, optional
        Euler step in u, > 0.
    rtol, atol : float, optional
        DOP853 tolerances, > 0.
    rates : callable, optional
        ``rates(e, ell, theta, psi_star) -> (dℓ/du, dθ/du, de/du)``, arrays in, arrays
        out, with ℓ in units of L: another form of (40), (41), (43) to integrate in place
        of the library's (a transcription of the printed equations, to be checked against
        :func:`impulse_exact` through the same integration).

    Returns
    -------
    PlanarElements
        ``e``, ``ell`` and the continuous (not wrapped) ``theta`` and ``beta``.

    Raises
    ------
    ValueError
        For bad input, a ``delta_u`` that reaches escape, or an orbit that becomes circular
        during the impulse (there θ and β jump and (41) is singular: split the impulse).

    Examples
    --------
    A forward tangential impulse of 0.2 at apoapsis of e = 0.6, ℓ = 1 (r = 0.8, speed
    0.5^(1/2)) keeps the apse line; vis-viva gives ℓ = 2 / (2/0.8 - (0.5^(1/2) + 0.2)²)
    and e = 2 r / ℓ - 1. Euler's steps of .001 are off by about 2e-4:

    >>> fine = integrate_impulse(0.6, 1.0, np.pi, 0.0, 0.2)
    >>> ell = 2 / (2 / 0.8 - (np.sqrt(0.5) + 0.2) ** 2)
    >>> bool(np.isclose(fine.ell, ell, rtol=1e-11)), bool(np.isclose(fine.e, 1.6 / ell - 1))
    (True, True)
    >>> coarse = integrate_impulse(0.6, 1.0, np.pi, 0.0, 0.2, method="euler")
    >>> round(float(coarse.e - fine.e), 6), round(float(coarse.ell - fine.ell), 6)
    (0.00019, -0.000356)

    The rates may be given; these are (40), (41), (43) for a tangential impulse at
    apoapsis, where ψ = ψ* = 0, δ = π and Z = 1 + e:

    >>> def tangential_at_apoapsis(e, ell, theta, psi_star):
    ...     scale = np.sqrt(2 * ell * (1 - e * e)) / (1 + e)
    ...     return ell * scale, 0 * e, -scale * (1 + e)
    >>> given = integrate_impulse(0.6, 1.0, np.pi, 0.0, 0.2, rates=tangential_at_apoapsis)
    >>> bool(np.isclose(given.ell, fine.ell, rtol=1e-11))
    True
    >>> integrate_impulse(0.6, 1.0, np.pi, 4.0, 0.2)
    Traceback (most recent call last):
    ...
    ValueError: psi_star must lie in [-3.14159, 3.14159]; got 4.0
    """
    e0, ell0, theta0, psi_star, delta_u, beta0, length_unit = _checked_impulse(
        e0, ell0, theta0, psi_star, delta_u, beta0, length_unit
    )
    if _circularizes(e0, ell0 / length_unit, theta0, psi_star, delta_u).any():
        raise ValueError(_CIRCULAR)
    if method not in ("DOP853", "euler"):
        raise ValueError(f"method must be 'DOP853' or 'euler'; got {method!r}")
    step = float(positive("step", step))
    rtol = float(positive("rtol", rtol))
    atol = float(positive("atol", atol))
    shape = e0.shape
    y0 = np.stack([ell0 / length_unit, e0, theta0]).reshape(3, -1)
    psi_flat, du_flat = psi_star.ravel(), delta_u.ravel()

    if rates is None:

        def given(e, ell, theta, psi):
            d_lam, d_theta, d_e = _rates(e, ell, theta, psi)
            return ell * d_lam, d_theta, d_e

    elif callable(rates):
        given = rates
    else:
        raise ValueError(f"rates must be a callable or None; got {rates!r}")

    def rates_of(y, scale):
        d_ell, d_theta, d_e = np.broadcast_arrays(*given(y[1], y[0], y[2], psi_flat), y[0])[:3]
        return scale * np.stack([d_ell, d_e, d_theta])

    if method == "euler":
        y = y0.copy()
        remaining = np.abs(du_flat)
        for k in range(int(np.ceil(remaining.max() / step))):
            h = np.clip(remaining - k * step, 0.0, step) * np.sign(du_flat)
            y = y + rates_of(y, h)
            if (y[1] <= 0.0).any():
                raise ValueError(_CIRCULAR)
            if (y[1] >= 1.0).any():
                raise ValueError("Euler's steps left the ellipses (e >= 1): take a smaller step")
    else:
        # Integrate in s = u / Δu over [0, 1], so that cases of different Δu share the grid.
        def circular(s, y):
            return y[1].min()

        circular.terminal = True
        sol = solve_ivp(
            lambda s, y: rates_of(y.reshape(3, -1), du_flat).ravel(),
            (0.0, 1.0),
            y0.ravel(),
            method="DOP853",
            rtol=rtol,
            atol=atol,
            events=circular,
        )
        if sol.status == 1:
            raise ValueError(_CIRCULAR)
        if sol.status != 0:
            raise RuntimeError(f"DOP853 failed: {sol.message}")
        y = sol.y[:, -1].reshape(3, -1)
    theta = y[2].reshape(shape)
    return PlanarElements(
        y[1].reshape(shape)[()],
        (y[0].reshape(shape) * length_unit)[()],
        theta[()],
        (theta0 + beta0 - theta)[()],
    )
