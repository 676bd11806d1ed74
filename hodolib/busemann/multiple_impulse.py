"""Culp's multiple-impulse construction: impulses on the lips joined at bitangent corners.

Culp (1966, II.g) generates maneuvers that can be optimal. An impulse of fixed direction
ψ* at a fixed position θ* = θ + β (eqs. (51)-(52)) moves the orbit through the
configuration space; it satisfies the necessary condition while its point on the local
metric body stays on the convex portion (a *lip*, :mod:`hodolib.busemann.necessary_condition`).
Where the point reaches an edge of the lip the impulse ends, and the *corner condition*
names the next impulse: the one at the opposite endpoint of the bitangent whose end the
edge is (a mantle bitangent joins the upper and the lower body, a top or bottom bitangent
two points of one half). Along the way the maneuver competes with the four-impulse
transfer (Marchal 1965): escape at periapsis of the initial orbit, return to periapsis of
the current one, two infinitesimal impulses at infinity. Its characteristic velocity is
the sum of the two minimum escape impulses, Culp's unnumbered equation (53)

``min Δu_esc = [2 - (2 (1 + e))^(1/2)] / [ℓ (1 - e)]^(1/2)``

in units of (μ/L)^(1/2); where the generated maneuver becomes dearer, it is defeated.

Conventions are those of :mod:`hodolib.busemann.orbit_variation`: angles in radians, ψ* from the
local horizontal toward the outward radial, u the speed variable of eq. (39), lengths in
the units of Culp's reference length ``L`` (``length_unit``).
"""

from typing import NamedTuple

import numpy as np
from scipy.optimize import brentq

from hodolib.busemann import metric_body
from hodolib.busemann import necessary_condition as nc
from hodolib.busemann import orbit_variation as ov
from hodolib.twobody.validation import eccentricity, finite, in_range, positive

__all__ = [
    "Corner",
    "ImpulseArc",
    "Maneuver",
    "bitangent_partner",
    "follow_impulse",
    "lip_margin",
    "minimum_escape_impulse",
    "multiple_impulse_maneuver",
]

#: Margin (radians of ψ*) by which a point may fall outside the lip and still count as on
#: it: the rounding of the lip edges of :func:`hodolib.busemann.necessary_condition.lip_boundaries`
#: (bisected to ~1e-11 rad) with a factor ten to spare.
EDGE_TOLERANCE = 1e-10

# Scan step in u for the end of an impulse before it is refined: the margin of the lip
# changes by a few degrees per unit of u along Culp's arcs, so one crossing per scan
# interval is resolved (the tests compare with a scan ten times finer).
_SCAN = 0.1


def _wrap(angle):
    return np.angle(np.exp(1j * np.asarray(angle, dtype=float)))


def _direction(name, psi_star):
    return in_range(name, psi_star, -np.pi, np.pi)


def _flight_path_angle(e, theta):
    # γ of an ellipse, as hodolib.twobody.conics.flight_path_angle, for checked input
    return np.arctan2(e * np.sin(theta), 1.0 + e * np.cos(theta))


def minimum_escape_impulse(e, ell, *, length_unit=1.0):
    """Culp's eq. (53): the smallest impulse that turns the ellipse into a parabola.

    Tangential at periapsis, where the speed is ``[2 (1 + e) / (ℓ (1 - e))]^(1/2)`` and
    the escape speed ``2 / [ℓ (1 - e)]^(1/2)`` in units of (μ/L)^(1/2) (ℓ in units of L).

    Parameters
    ----------
    e : array_like
        Eccentricity, in [0, 1).
    ell : array_like
        Major axis ℓ, > 0.
    length_unit : array_like, optional
        Culp's reference length L of eq. (39), > 0.

    Returns
    -------
    ndarray
        ``min Δu_esc``, dimensionless.

    Examples
    --------
    Culp's initial orbit of III.b (e = .6, ℓ = L = 1) and a circle of radius 1:

    >>> round(float(minimum_escape_impulse(0.6, 1.0)), 6)
    0.33385
    >>> bool(np.isclose(minimum_escape_impulse(0.0, 2.0), np.sqrt(2) - 1))
    True
    >>> minimum_escape_impulse(1.0, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: e must lie in [0, 1) for an ellipse; got 1.0
    """
    e = eccentricity(e, "ellipse")
    lam = positive("ell", ell) / positive("length_unit", length_unit)
    return _minimum_escape(e, lam)[()]


def _minimum_escape(e, ell_over_length):
    return (2.0 - np.sqrt(2.0 * (1.0 + e))) / np.sqrt(ell_over_length * (1.0 - e))


def lip_margin(e, theta, psi_star):
    """Signed distance in ψ* of an impulse from the nearest edge of the lip it belongs to.

    The impulse (θ, ψ*) raises the energy when it points forward of the normal to the
    velocity (``cos(ψ* - γ) > 0``): its point is on the upper body, and on the lip when
    ψ* lies between the bounds of
    :func:`hodolib.busemann.necessary_condition.necessary_condition_bounds`.
    Otherwise it is on the lower body, whose lips are those of the upper body reversed
    (the infinitesimal body is symmetric about its centre), so ψ* ± π is tested.

    Parameters
    ----------
    e : array_like
        Eccentricity, in [0, 1); broadcast with ``theta`` and ``psi_star``, so that the
        samples of a whole arc, each on its own orbit, are tested at once.
    theta : array_like
        True anomaly, radians.
    psi_star : array_like
        Direction from the local horizontal, radians in [-π, π].

    Returns
    -------
    margin : ndarray
        ``min(ψ* - lower bound, upper bound - ψ*)`` (radians; of the reversed direction on
        the lower body): positive inside the lip, negative outside, ``-inf`` where the
        orbit has no lip at that position (e above about 0.92).
    edge : ndarray of str
        The nearer edge: ``"mantle"`` (a side bitangent ends there), ``"top"`` (upper body)
        or ``"bottom"`` (lower body).

    Examples
    --------
    Culp's first impulse (e = .6, θ = 150°, ψ* = 10°) lies 2.8° inside the mantle edge;
    its reverse is on the lower body's lip, the same distance from the mantle edge:

    >>> m, edge = lip_margin(0.6, np.radians(150.0), np.radians([10.0, -170.0]))
    >>> np.degrees(m).round(3), edge.tolist()
    (array([2.775, 2.775]), ['mantle', 'mantle'])
    """
    e = eccentricity(e, "ellipse")
    return _lip_margin(e, finite("theta", theta), _direction("psi_star", psi_star))


def _lip_margin(e, theta, psi_star):
    """:func:`lip_margin` for checked input."""
    theta = _wrap(theta)
    theta, psi_star = np.broadcast_arrays(theta, psi_star)
    gamma = _flight_path_angle(e, theta)
    upper = np.cos(psi_star - gamma) >= 0.0
    d = np.where(upper, psi_star, _wrap(psi_star + np.pi))
    b = nc._bounds(e, theta)
    below, above = d - b.psi_star_mantle, b.psi_star_top - d
    # At θ < 0 the polar symmetry (ψ*, θ) -> (-ψ*, -θ) of eq. (31) swaps the order of
    # the edges: the smaller bound is the top edge there.
    low_is_mantle = theta >= 0.0
    near_low = below <= above
    mantle = near_low == low_is_mantle
    margin = np.where(np.isnan(b.psi_star_mantle), -np.inf, np.minimum(below, above))
    edge = np.where(mantle, "mantle", np.where(upper, "top", "bottom"))
    return margin[()], edge[()]


class Corner(NamedTuple):
    """The opposite endpoint of a bitangent: the impulse that the corner condition allows."""

    #: True anomaly θ of the next impulse on the same orbit, radians in (-π, π].
    theta: float
    #: Its direction ψ*, radians in (-π, π].
    psi_star: float
    #: The developable surface the bitangent belongs to ("mantle", "top" or "bottom").
    surface: str


def bitangent_partner(e, theta, psi_star, edge):
    """Culp's corner condition: the other endpoint of the bitangent ending at a lip edge.

    Parameters
    ----------
    e : float
        Eccentricity, in (0, 1).
    theta : float
        True anomaly of the impulse at the edge, radians.
    psi_star : float
        Its direction, radians in [-π, π].
    edge : {"mantle", "top", "bottom"}
        The edge reached (from :func:`lip_margin`).

    Returns
    -------
    Corner
        A mantle bitangent leads to the other half of the body (a forward impulse is
        followed by a backward one), a top or bottom bitangent stays on its half.

    Raises
    ------
    ValueError
        For bad input, or an edge that does not match the half of the body ψ* is on.

    Examples
    --------
    The end b of Culp's first impulse (e = .523, θ = 80°, ψ* = 10°, III.b): the partner
    is at θ = -138° (his eq. (60)), in direction 172° (his eq. (61), read off his figures):

    >>> c = bitangent_partner(0.523, np.radians(80.0), np.radians(10.0), "mantle")
    >>> round(float(np.degrees(c.theta)), 2), round(float(np.degrees(c.psi_star)), 2), c.surface
    (-138.01, 171.97, 'mantle')
    """
    e = float(eccentricity(e, "noncircular ellipse"))
    theta = float(finite("theta", theta))
    psi_star = float(_direction("psi_star", psi_star))
    if edge not in ("mantle", "top", "bottom"):
        raise ValueError(f"edge must be 'mantle', 'top' or 'bottom'; got {edge!r}")
    return _bitangent_partner(e, theta, psi_star, edge)


def _bitangent_partner(e, theta, psi_star, edge):
    """:func:`bitangent_partner` for checked input."""
    theta = float(_wrap(theta))
    gamma = float(_flight_path_angle(e, theta))
    upper = np.cos(psi_star - gamma) >= 0.0
    if (edge == "top" and not upper) or (edge == "bottom" and upper):
        raise ValueError(
            f"edge {edge!r} does not bound the {'upper' if upper else 'lower'} body, "
            f"where ψ* = {psi_star!r} at θ = {theta!r} lies"
        )
    sign = -1.0 if theta < 0.0 else 1.0
    # Reduce to the upper body at 0 <= θ <= π, where lip_boundaries gives the partners.
    # δ = θ - 2γ (metric_body.delta_from_true_anomaly)
    delta = float(np.clip(abs(theta) - 2.0 * _flight_path_angle(e, abs(theta)), 0.0, np.pi))
    lip = nc._lip_boundaries(e, np.array([delta]), 32, 36)
    if edge == "mantle":
        d2, p2 = lip.mantle_partner_delta[0], lip.mantle_partner_psi[0]
    else:
        d2, p2 = lip.top_partner_delta[0], lip.top_partner_psi[0]
    if not np.isfinite(d2):
        raise ValueError(f"no bitangent ends at θ = {theta!r} on the orbit e = {e!r}")
    _, theta2 = metric_body._position(e, 1.0, d2)
    psi2 = p2 + _flight_path_angle(e, theta2)  # (52)
    theta2, psi2 = sign * _wrap(theta2), sign * _wrap(psi2)
    if not upper:
        psi2 = _wrap(psi2 + np.pi)
    surface = "mantle" if edge == "mantle" else edge
    return Corner(float(_wrap(theta2)), float(_wrap(psi2)), surface)


class ImpulseArc(NamedTuple):
    """One impulse of fixed direction, sampled from its start to its end."""

    #: Direction ψ*, radians (constant).
    psi_star: float
    #: Fixed position θ* = θ + β of the impulse, radians (eq. (51)).
    theta_star: float
    #: Magnitude u reached at each sample (0 at the start), units of (μ/L)^(1/2).
    u: np.ndarray
    #: Eccentricity, major axis, true anomaly (continuous) and argument of periapsis
    #: (continuous) at each sample.
    e: np.ndarray
    ell: np.ndarray
    theta: np.ndarray
    beta: np.ndarray
    #: Why the impulse ends. "mantle", "top" or "bottom" (the edge of the lip reached),
    #: "escape" (the orbit reached a parabola on the lip, a tangential impulse at an apse)
    #: or "no lip" (the orbit's lip broke up).
    end: str


def _arc_states(e0, ell0, theta0, beta0, psi_star, u, method, step, length_unit):
    if method == "exact":
        s = ov._impulse_exact(e0, ell0, theta0, psi_star, u, beta0, length_unit, 1.0)
        theta = theta0 + np.unwrap(_wrap(s.theta - theta0))
        return s.e, s.ell, theta, theta0 + beta0 - theta
    e, ell, theta = _euler_nodes(e0, ell0, theta0, psi_star, u.size - 1, step, length_unit)
    return e, ell, theta, theta0 + beta0 - theta


def _euler_nodes(e0, ell0, theta0, psi_star, n, step, length_unit):
    """Up to ``n`` single Euler steps of the rate equations, every node kept.

    Each step is the one that :func:`hodolib.busemann.orbit_variation.integrate_impulse`
    takes with ``method="euler"`` and Δu = ``step``; the nodes end before the first step it
    would refuse: one leaving the admissible range, passing a circular orbit, or, Euler
    overshooting the parabola, leaving the ellipses.
    """
    e, ell, theta = [e0], [ell0], [theta0]
    for _ in range(n):
        lam = ell[-1] / length_unit
        low, high = ov._admissible(e[-1], lam, theta[-1], psi_star)
        if not (low < step < high) or ov._circularizes(e[-1], lam, theta[-1], psi_star, step):
            break
        d_lam, d_theta, d_e = ov._rates(e[-1], lam, theta[-1], psi_star)
        y = np.array([lam, e[-1], theta[-1]]) + step * np.array([lam * d_lam, d_e, d_theta])
        if not (np.isfinite(y).all() and 0.0 < y[1] < 1.0 and y[0] > 0.0):
            break
        e.append(float(y[1]))
        ell.append(float(y[0] * length_unit))
        theta.append(float(y[2]))
    return np.array(e), np.array(ell), np.array(theta)


def _inside(e, theta, psi_star):
    m, edge = _lip_margin(float(e), theta, psi_star)
    return float(m), str(edge)


def follow_impulse(
    e0,
    ell0,
    theta0,
    psi_star,
    *,
    beta0=0.0,
    length_unit=1.0,
    method="exact",
    step=1e-3,
    samples=201,
    start=0.0,
):
    """Culp's steps 3-4 of II.g: continue an impulse until it leaves the convex portion.

    Parameters
    ----------
    e0 : float
        Eccentricity of the orbit at the start, in (0, 1).
    ell0 : float
        Its major axis, > 0.
    theta0 : float
        True anomaly of the impulse point, radians.
    psi_star : float
        Direction from the local horizontal, radians in [-π, π].
    beta0 : float, optional
        Argument of periapsis at the start, radians.
    length_unit : float, optional
        Culp's L, > 0.
    method : {"exact", "euler"}, optional
        ``"exact"``: the orbit after each magnitude from the state vector
        (:func:`hodolib.busemann.orbit_variation.impulse_exact`), the end found by Brent's method
        to 1e-10 in u. ``"euler"``: Culp's scheme, Euler steps of ``step`` in u
        (:func:`hodolib.busemann.orbit_variation.integrate_impulse`); the end is the last node on
        the lip, as in III.b.
    step : float, optional
        Euler step, > 0; for the exact method, where the scan for the end begins (the end
        is bracketed by a scan every 0.1 in u, then refined).
    samples : int, optional
        Samples of the returned exact arc, >= 2 (the Euler arc returns all its nodes).
    start : float, optional
        Magnitude already spent before the first test (>= 0): an impulse starting on an
        edge (after a corner) is tested from there.

    Returns
    -------
    ImpulseArc

    Raises
    ------
    ValueError
        For bad input, or an impulse not on the convex portion at its start.

    Examples
    --------
    Culp's first impulse (III.b) ends at Δu = .434 on the mantle edge:

    >>> arc = follow_impulse(0.6, 1.0, np.radians(150.0), np.radians(10.0))
    >>> round(float(arc.u[-1]), 4), round(float(arc.e[-1]), 4), arc.end
    (0.4342, 0.5223, 'mantle')
    >>> follow_impulse(0.6, 1.0, np.radians(150.0), np.radians(20.0))
    Traceback (most recent call last):
    ...
    ValueError: the impulse ψ* = 20° at θ = 150° of the orbit e = 0.6 is not on the convex portion of the metric body (it lies 7.12° outside its top edge): it cannot be optimal
    """  # noqa: E501
    e0 = float(eccentricity(e0, "noncircular ellipse", name="e0"))
    ell0 = float(positive("ell0", ell0))
    theta0 = float(finite("theta0", theta0))
    psi_star = float(_direction("psi_star", psi_star))
    beta0 = float(finite("beta0", beta0))
    length_unit = float(positive("length_unit", length_unit))
    step = float(positive("step", step))
    start = float(in_range("start", start, 0.0))
    samples = _samples(samples)
    _method(method)
    return _follow_impulse(
        e0, ell0, theta0, psi_star, beta0, length_unit, method, step, samples, start
    )


def _samples(samples):
    if int(samples) != samples or samples < 2:
        raise ValueError(f"samples must be an integer >= 2; got {samples!r}")
    return int(samples)


def _method(method):
    if method not in ("exact", "euler"):
        raise ValueError(f"method must be 'exact' or 'euler'; got {method!r}")


def _follow_impulse(e0, ell0, theta0, psi_star, beta0, length_unit, method, step, samples, start):
    """:func:`follow_impulse` for checked input."""
    margin0, edge0 = _inside(e0, theta0, psi_star)
    if margin0 < -EDGE_TOLERANCE:
        raise ValueError(
            f"the impulse ψ* = {np.degrees(psi_star):.4g}° at θ = {np.degrees(theta0):.4g}° "
            f"of the orbit e = {e0:.4g} is not on the convex portion of the metric body (it "
            f"lies {np.degrees(-margin0):.3g}° outside its {edge0} edge): it cannot be optimal"
        )
    _, high = ov._admissible(e0, ell0 / length_unit, theta0, psi_star)
    # Stop short of the parabola, where (40)-(43) and the metric body cease to exist.
    limit = float(high) * (1.0 - 1e-9)

    def states(u):
        e, _, th, _ = _arc_states(
            e0,
            ell0,
            theta0,
            beta0,
            psi_star,
            np.concatenate([[0.0], u]),
            "exact",
            step,
            length_unit,
        )
        return e[1:], th[1:]

    def margin(u):
        e, th = states(np.array([u]))
        m, _ = _inside(e[0], th[0], psi_star)
        return max(m, -np.pi)

    if method == "exact":
        # The scan for the first sample off the lip, all samples at once (each on its own
        # orbit); then Brent's method between it and the sample before.
        scan = np.arange(start + step, limit, _SCAN)
        u_lo, u_hi = start, None
        if scan.size:
            e_scan, th_scan = states(scan)
            m_scan = np.maximum(_lip_margin(e_scan, th_scan, psi_star)[0], -np.pi)
            out = np.flatnonzero(m_scan < -EDGE_TOLERANCE)
            if out.size:
                u_hi = float(scan[out[0]])
                u_lo = float(scan[out[0] - 1]) if out[0] > 0 else start
            else:
                u_lo = float(scan[-1])
        if u_hi is None:
            end_u, end = limit, "escape"
        else:
            if margin(u_lo) < 0.0:
                end_u = u_lo
            else:
                end_u = brentq(margin, u_lo, u_hi, xtol=1e-10)
            e, th = states(np.array([min(end_u + 1e-9, u_hi)]))
            end = _inside(e[0], th[0], psi_star)[1] if np.isfinite(margin(u_hi)) else "no lip"
        u = np.linspace(0.0, end_u, samples)
        e, ell, theta, beta = _arc_states(
            e0, ell0, theta0, beta0, psi_star, u, "exact", step, length_unit
        )
        return ImpulseArc(psi_star, theta0 + beta0, u, e, ell, theta, beta, end)

    e, ell, theta, beta = _arc_states(
        e0,
        ell0,
        theta0,
        beta0,
        psi_star,
        step * np.arange(int(limit / step) + 1),
        "euler",
        step,
        length_unit,
    )
    n_max = e.size - 1
    u = step * np.arange(n_max + 1)
    stride = max(1, int(round(_SCAN / step)))

    def on(k):
        m, _ = _inside(e[k], theta[k], psi_star)
        return m >= -EDGE_TOLERANCE

    first = int(np.ceil(start / step))
    k_lo, k_hi = first, None
    # the scan every stride nodes, all at once; then bisection between the first node off
    # the lip and the scanned node before it
    scan = np.array(list(range(first + 1, n_max + 1, stride)) + [n_max])
    m_scan = _lip_margin(e[scan], theta[scan], psi_star)[0]
    off = np.flatnonzero(~(m_scan >= -EDGE_TOLERANCE))
    if off.size:
        k_hi = int(scan[off[0]])
        k_lo = int(scan[off[0] - 1]) if off[0] > 0 else first
    if k_hi is None:
        last, end = n_max, "escape"
    else:
        while k_hi - k_lo > 1:
            mid = (k_lo + k_hi) // 2
            k_lo, k_hi = (mid, k_hi) if on(mid) else (k_lo, mid)
        last = k_lo
        m_out, edge_out = _inside(e[k_hi], theta[k_hi], psi_star)
        end = edge_out if np.isfinite(m_out) else "no lip"
    sl = slice(0, last + 1)
    return ImpulseArc(psi_star, theta0 + beta0, u[sl], e[sl], ell[sl], theta[sl], beta[sl], end)


class Maneuver(NamedTuple):
    """A multiple-impulse maneuver generated by Culp's construction (II.g)."""

    #: The impulses in order, each followed to the edge of the lip.
    arcs: tuple
    #: ``corners[k]`` is the impulse the corner condition allows after ``arcs[k]`` (None
    #: where the arc ends at escape or where no bitangent ends).
    corners: tuple
    #: Characteristic velocity spent at every sample of every arc, Δu summed, per arc.
    cost: tuple
    #: Four-impulse competitor from the initial orbit to the orbit at every sample:
    #: min Δu_esc (53) of the initial orbit plus that of the current orbit, per arc.
    four_impulse: tuple
    #: Where the four-impulse transfer overtakes, Culp's point c. ``(arc index, u, e, ℓ, θ,
    #: β)`` there, or None if it never does along the arcs followed.
    overtaken: object


def _overtaking(e0, ell0, theta0, beta0, psi_star, arc, spent, esc0, method, step, length_unit):
    """Culp's point c in the arc: where the generated cost meets the four-impulse one."""
    gap = spent + arc.u - esc0 - _minimum_escape(arc.e, arc.ell / length_unit)
    beyond = np.flatnonzero(gap > 0.0)
    if beyond.size == 0:
        return None
    k = int(beyond[0])
    if method == "euler" or k == 0:
        # As for the lip's edge: the last node where the generated maneuver is still cheaper.
        k = max(k - 1, 0)
        return (
            float(arc.u[k]),
            float(arc.e[k]),
            float(arc.ell[k]),
            float(arc.theta[k]),
            float(arc.beta[k]),
        )

    def at(u):
        return _arc_states(
            e0, ell0, theta0, beta0, psi_star, np.array([0.0, u]), "exact", step, length_unit
        )

    def excess(u):
        e, ell, _, _ = at(u)
        return spent + u - esc0 - _minimum_escape(e[-1], ell[-1] / length_unit)

    u = float(brentq(excess, arc.u[k - 1], arc.u[k], xtol=1e-12))
    e, ell, theta, beta = at(u)
    return u, float(e[-1]), float(ell[-1]), float(theta[-1]), float(beta[-1])


def multiple_impulse_maneuver(
    e0,
    ell0,
    theta0,
    psi_star,
    *,
    beta0=0.0,
    length_unit=1.0,
    method="exact",
    step=1e-3,
    max_impulses=2,
    samples=201,
):
    """Culp's construction of II.g from an initial orbit and an admissible first impulse.

    Each impulse is followed to the edge of the lip (:func:`follow_impulse`); the corner
    condition gives the next (:func:`bitangent_partner`), started on the orbit where the
    last ended (the coast between them leaves the orbit unchanged). The four-impulse
    competitor is compared at every sample; the construction stops at the end of the
    impulse in which it overtakes (Culp's point c), after ``max_impulses`` impulses, or at
    an impulse that ends in escape.

    Parameters
    ----------
    e0, ell0, theta0, psi_star, beta0, length_unit, method, step, samples
        As for :func:`follow_impulse`, for the first impulse.
    max_impulses : int, optional
        Largest number of impulses followed, >= 1.

    Returns
    -------
    Maneuver

    Raises
    ------
    ValueError
        For bad input, or a first impulse not on the convex portion (not admissible).

    Examples
    --------
    Culp's sample maneuver (III.b): the first impulse ends at b, the corner leads to a
    backward impulse, and the four-impulse transfer overtakes during the second, at c:

    >>> m = multiple_impulse_maneuver(0.6, 1.0, np.radians(150.0), np.radians(10.0))
    >>> [a.end for a in m.arcs], np.degrees(m.corners[0].theta).round(1)
    (['mantle', 'bottom'], np.float64(-137.6))
    >>> arc, u = m.overtaken[:2]
    >>> arc, round(u, 3), round(float(m.arcs[0].u[-1] + u), 3)
    (1, 0.138, 0.572)
    """
    if int(max_impulses) != max_impulses or max_impulses < 1:
        raise ValueError(f"max_impulses must be an integer >= 1; got {max_impulses!r}")
    e0 = float(eccentricity(e0, "noncircular ellipse", name="e0"))
    ell0 = float(positive("ell0", ell0))
    theta0 = float(finite("theta0", theta0))
    psi_star = float(_direction("psi_star", psi_star))
    beta0 = float(finite("beta0", beta0))
    length_unit = float(positive("length_unit", length_unit))
    step = float(positive("step", step))
    samples = _samples(samples)
    _method(method)
    esc0 = float(_minimum_escape(e0, ell0 / length_unit))
    arcs, corners, costs, fours = [], [], [], []
    overtaken = None
    spent = 0.0
    e, ell, theta, beta, psi, start = e0, ell0, theta0, beta0, psi_star, 0.0
    for n in range(int(max_impulses)):
        arc = _follow_impulse(e, ell, theta, psi, beta, length_unit, method, step, samples, start)
        arcs.append(arc)
        costs.append(spent + arc.u)
        fours.append(esc0 + _minimum_escape(arc.e, arc.ell / length_unit))
        if overtaken is None:
            u_c = _overtaking(e, ell, theta, beta, psi, arc, spent, esc0, method, step, length_unit)
            if u_c is not None:
                overtaken = (n, *u_c)
        e, ell, beta = float(arc.e[-1]), float(arc.ell[-1]), float(arc.beta[-1])
        corner = None
        if arc.end in ("mantle", "top", "bottom"):
            corner = _bitangent_partner(e, float(arc.theta[-1]), psi, arc.end)
        corners.append(corner)
        spent += float(arc.u[-1])
        if corner is None or overtaken is not None:
            break
        theta, psi = corner.theta, corner.psi_star
        # The new impulse starts on an edge: step off it before testing the lip.
        start = step
    return Maneuver(tuple(arcs), tuple(corners), tuple(costs), tuple(fours), overtaken)
