"""Conic sections, anomalies, Kepler's equation, orbital elements and state vectors.

Every function is a pure function of numpy arrays and broadcasts its arguments
against one another in the usual numpy way. Bad input raises :class:`ValueError`
naming the argument, the offending value and the valid range.

Conventions
-----------
Units
    Any consistent set. The gravitational parameter ``mu`` (length**3 / time**2) is a
    keyword argument with default 1.0, i.e. canonical units in which the unit of time is
    chosen so that ``mu = 1``.
Angles
    Radians throughout.
Frames
    The *perifocal* frame has x toward periapsis, y along the velocity at periapsis
    (true anomaly 90 degrees) and z along the angular momentum. The *inertial* frame has
    the reference plane as its xy plane; the inclination ``inc`` is measured from its z
    axis, the right ascension of the ascending node ``raan`` from its x axis, and the
    argument of periapsis ``argp`` from the ascending node, in the direction of motion.
    Planar (2-D) states ``(x, y)`` are taken to lie in the reference plane.
Shape of the conic
    The semi-latus rectum ``p > 0`` and the eccentricity ``e >= 0`` describe every conic,
    including the parabola, so they are the primary shape elements. The semi-major axis
    ``a = p / (1 - e**2)`` is positive for an ellipse, negative for a hyperbola and
    ``inf`` for a parabola.
Mean anomaly
    ``M = n (t - T)`` with ``T`` the time of periapsis passage and ``n`` the value of
    :func:`mean_motion`: ``M = E - e sin E`` for an ellipse, ``M = e sinh H - H`` for a
    hyperbola and Barker's ``M = D + D**3 / 3``, ``D = tan(nu / 2)``, for a parabola.
    Elliptic anomalies are not wrapped: a true anomaly ``2 pi k + nu`` gives the mean
    anomaly ``2 pi k + M``, so that counting revolutions survives the conversions.
"""

from math import factorial
from typing import NamedTuple

import numpy as np

from hodolib.twobody.validation import eccentricity, finite, positive, vectors

__all__ = [
    "Elements",
    "angular_momentum",
    "eccentric_to_mean",
    "eccentric_to_true",
    "eccentricity_vector",
    "elements_to_state",
    "flight_path_angle",
    "hyperbolic_to_mean",
    "hyperbolic_to_true",
    "mean_motion",
    "mean_to_eccentric",
    "mean_to_hyperbolic",
    "mean_to_true",
    "period",
    "perifocal_state",
    "propagate_kepler",
    "radius",
    "semi_major_axis",
    "specific_energy",
    "state_to_elements",
    "true_to_eccentric",
    "true_to_hyperbolic",
    "true_to_mean",
]

_TAU = 2.0 * np.pi
_EPS = np.finfo(float).eps

# Below this, the eccentricity vector (or the node vector, relative to |h|) is too short
# for its direction to mean anything: rounding in r and v alone produces ~1e-15.
_DEGENERATE = 1e-13

# 1 / (2k + 3)! for k = 0..8: the series of (x - sin x) / x**3, (sinh x - x) / x**3 and
# the Stumpff function S(z), truncated where the next term is below 1e-19 for |x| <= 1.
_INV_ODD_FACTORIALS = [1.0 / factorial(2 * k + 3) for k in range(9)]


class Elements(NamedTuple):
    """Classical orbital elements returned by :func:`state_to_elements`.

    Attributes
    ----------
    p : ndarray
        Semi-latus rectum, > 0.
    e : ndarray
        Eccentricity, >= 0.
    inc : ndarray
        Inclination in [0, pi].
    raan : ndarray
        Right ascension of the ascending node in [0, 2 pi).
    argp : ndarray
        Argument of periapsis in [0, 2 pi).
    nu : ndarray
        True anomaly in (-pi, pi].
    a : ndarray
        Semi-major axis: > 0 ellipse, < 0 hyperbola, inf parabola.
    """

    p: np.ndarray
    e: np.ndarray
    inc: np.ndarray
    raan: np.ndarray
    argp: np.ndarray
    nu: np.ndarray
    a: np.ndarray


# ---------------------------------------------------------------------------
# input checking


def _scalar_out(x):
    """Return a numpy scalar for 0-d results, as numpy's own ufuncs do."""
    return x[()] if isinstance(x, np.ndarray) else x


def _broadcast(**named):
    """Broadcast the named arrays, reporting the shapes by name if they do not fit."""
    try:
        return np.broadcast_arrays(*named.values())
    except ValueError:
        shapes = ", ".join(f"{k} {np.shape(v)}" for k, v in named.items())
        raise ValueError(f"shapes do not broadcast together: {shapes}") from None


def _on_conic(e, nu):
    """Return 1 + e cos(nu), raising where nu is at or beyond a hyperbola's asymptote."""
    denominator = 1.0 + e * np.cos(nu)
    bad = denominator <= 0.0
    if bad.any():
        eb = float(e[bad].ravel()[0])
        nb = float(nu[bad].ravel()[0])
        limit = float(np.arccos(-1.0 / eb))
        raise ValueError(
            "nu must satisfy 1 + e cos(nu) > 0, i.e. lie strictly inside the asymptotes "
            f"|nu| < arccos(-1/e) = {limit:.6g} for e = {eb:.6g}; got nu = {nb!r}"
        )
    return denominator


def _state(r, v, *, nonzero=True):
    """Check a state (r, v): same dimension 2 or 3, broadcastable, r nonzero."""
    r = vectors("r", r)
    v = vectors("v", v)
    if r.shape[-1] != v.shape[-1]:
        raise ValueError(
            f"r and v must have the same dimension (2 or 3); got shapes {r.shape} and {v.shape}"
        )
    r, v = _broadcast(r=r, v=v)
    rn = np.linalg.norm(r, axis=-1)
    if nonzero and (rn == 0.0).any():
        raise ValueError("r must be nonzero (the attracting centre is at the origin); got |r| = 0")
    return r, v, rn


def _rectilinear_check(hn, rn, vn):
    """Raise if the angular momentum is zero to rounding: the conic degenerates to a line."""
    bad = hn <= 8.0 * _EPS * rn * vn
    if bad.any():
        raise ValueError(
            "the state is rectilinear: |r x v| must exceed 8 eps |r| |v|; "
            f"got |r x v| = {float(hn[bad].ravel()[0])!r}"
        )


# ---------------------------------------------------------------------------
# accurate elementary pieces


def _x_minus_sin(x):
    """x - sin x without the cancellation that ruins it for small x."""
    x2 = x * x
    series = x * x2 * np.polynomial.polynomial.polyval(-x2, _INV_ODD_FACTORIALS)
    return np.where(np.abs(x) < 1.0, series, x - np.sin(x))


def _sinh_minus_x(x):
    """sinh x - x without the cancellation that ruins it for small x."""
    x2 = x * x
    series = x * x2 * np.polynomial.polynomial.polyval(x2, _INV_ODD_FACTORIALS)
    with np.errstate(over="ignore"):
        return np.where(np.abs(x) < 1.0, series, np.sinh(x) - x)


def _solve_increasing(fun, x, lo, hi, maxiter=100):
    """Root of an increasing function on [lo, hi] by safeguarded Laguerre-Conway steps.

    ``fun(x)`` returns ``(f, f', f'')``. Laguerre's step (order n = 5) converges
    cubically and, unlike Newton's, does not overshoot badly far from the root; a step
    that leaves the shrinking bracket is replaced by bisection, so convergence is
    guaranteed whatever the starter.
    """
    mid = 0.5 * (lo + hi)
    x = np.clip(np.where(np.isfinite(x), x, mid), lo, hi)
    active = np.ones(x.shape, dtype=bool)
    n = 5.0
    for _ in range(maxiter):
        with np.errstate(over="ignore", invalid="ignore"):
            f, df, ddf = fun(x)
            # Overflow happens only far beyond the root, on the side of x's sign.
            f = np.where(np.isnan(f), np.copysign(np.inf, x), f)
            lo = np.where(active & (f < 0.0), x, lo)
            hi = np.where(active & (f > 0.0), x, hi)
            # Scaled by f' so that f'**2 cannot overflow for large hyperbolic anomalies.
            newton = f / df
            disc = np.sqrt(np.abs((n - 1.0) ** 2 - n * (n - 1.0) * newton * (ddf / df)))
            step = n * newton / (1.0 + disc)
            xn = x - step
        outside = ~((xn >= lo) & (xn <= hi))
        xn = np.where(outside, 0.5 * (lo + hi), xn)
        tol = 4.0 * _EPS * np.maximum(np.abs(x), np.abs(xn)) + 1e-300
        converged = (f == 0.0) | (np.abs(xn - x) <= tol) | (hi - lo <= tol)
        x = np.where(active, xn, x)
        active &= ~converged
        if not active.any():
            break
    return x


# ---------------------------------------------------------------------------
# the conic


def radius(p, e, nu):
    """Radius on a conic, the conic equation r = p / (1 + e cos nu).

    Parameters
    ----------
    p : array_like
        Semi-latus rectum, > 0.
    e : array_like
        Eccentricity, >= 0.
    nu : array_like
        True anomaly. For e >= 1 it must lie strictly inside the asymptotes,
        1 + e cos nu > 0.

    Returns
    -------
    ndarray
        The radius, broadcast over the arguments.

    Raises
    ------
    ValueError
        For p <= 0, e < 0, non-finite input, or nu at or beyond an asymptote.

    Examples
    --------
    >>> radius(1.0, 0.5, np.array([0.0, np.pi / 2, np.pi]))
    array([0.66666667, 1.        , 2.        ])
    >>> radius(1.0, 2.0, 2.5)
    Traceback (most recent call last):
    ...
    ValueError: nu must satisfy 1 + e cos(nu) > 0, i.e. lie strictly inside the asymptotes |nu| < arccos(-1/e) = 2.0944 for e = 2; got nu = 2.5
    """  # noqa: E501
    p = positive("p", p)
    e = eccentricity(e)
    nu = finite("nu", nu)
    p, e, nu = _broadcast(p=p, e=e, nu=nu)
    return _scalar_out(p / _on_conic(e, nu))


def flight_path_angle(e, nu):
    """Angle of the velocity above the local horizontal, atan2(e sin nu, 1 + e cos nu).

    Positive while the body recedes from the focus (0 < nu < pi).

    Parameters
    ----------
    e : array_like
        Eccentricity, >= 0.
    nu : array_like
        True anomaly, inside the asymptotes for e >= 1.

    Returns
    -------
    ndarray
        The flight-path angle gamma in (-pi/2, pi/2).

    Examples
    --------
    >>> flight_path_angle(0.5, np.array([0.0, np.pi / 2]))
    array([0.        , 0.46364761])
    >>> float(flight_path_angle(0.0, 1.0))
    0.0
    """
    e = eccentricity(e)
    nu = finite("nu", nu)
    e, nu = _broadcast(e=e, nu=nu)
    return _scalar_out(np.arctan2(e * np.sin(nu), _on_conic(e, nu)))


def perifocal_state(p, e, nu, mu=1.0):
    """Position and velocity in the perifocal frame (x toward periapsis).

    r = p / (1 + e cos nu) (cos nu, sin nu) and v = sqrt(mu / p) (-sin nu, e + cos nu).

    Parameters
    ----------
    p, e, nu : array_like
        Semi-latus rectum (> 0), eccentricity (>= 0), true anomaly.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    r, v : ndarray
        Each of shape ``broadcast(p, e, nu, mu).shape + (2,)``.

    Examples
    --------
    >>> r, v = perifocal_state(1.0, 0.0, np.pi / 2)
    >>> r, v
    (array([6.123234e-17, 1.000000e+00]), array([-1.000000e+00,  6.123234e-17]))
    """
    p = positive("p", p)
    e = eccentricity(e)
    nu = finite("nu", nu)
    mu = positive("mu", mu)
    p, e, nu, mu = _broadcast(p=p, e=e, nu=nu, mu=mu)
    rn = p / _on_conic(e, nu)
    c, s = np.cos(nu), np.sin(nu)
    speed = np.sqrt(mu / p)
    r = np.stack([rn * c, rn * s], axis=-1)
    v = np.stack([-speed * s, speed * (e + c)], axis=-1)
    return r, v


def elements_to_state(p, e, inc, raan, argp, nu, mu=1.0):
    """Inertial position and velocity from classical elements.

    Parameters
    ----------
    p : array_like
        Semi-latus rectum, > 0.
    e : array_like
        Eccentricity, >= 0.
    inc, raan, argp : array_like
        Inclination, right ascension of the ascending node and argument of periapsis.
        Any finite angles are accepted (each defines a rotation); :func:`state_to_elements`
        returns them in [0, pi], [0, 2 pi) and [0, 2 pi).
    nu : array_like
        True anomaly, inside the asymptotes for e >= 1.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    r, v : ndarray
        Each of shape ``broadcast(...).shape + (3,)``.

    Examples
    --------
    >>> r, v = elements_to_state(1.0, 0.0, np.pi / 2, 0.0, 0.0, 0.0)
    >>> r, v
    (array([1., 0., 0.]), array([0.000000e+00, 6.123234e-17, 1.000000e+00]))
    """
    p = positive("p", p)
    e = eccentricity(e)
    inc = finite("inc", inc)
    raan = finite("raan", raan)
    argp = finite("argp", argp)
    nu = finite("nu", nu)
    mu = positive("mu", mu)
    p, e, inc, raan, argp, nu, mu = _broadcast(
        p=p, e=e, inc=inc, raan=raan, argp=argp, nu=nu, mu=mu
    )
    r_pf, v_pf = perifocal_state(p, e, nu, mu)
    cO, sO = np.cos(raan), np.sin(raan)
    cw, sw = np.cos(argp), np.sin(argp)
    ci, si = np.cos(inc), np.sin(inc)
    # Columns of the perifocal-to-inertial rotation R3(-raan) R1(-inc) R3(-argp).
    P = np.stack([cO * cw - sO * sw * ci, sO * cw + cO * sw * ci, sw * si], axis=-1)
    Q = np.stack([-cO * sw - sO * cw * ci, -sO * sw + cO * cw * ci, cw * si], axis=-1)
    r = r_pf[..., :1] * P + r_pf[..., 1:] * Q
    v = v_pf[..., :1] * P + v_pf[..., 1:] * Q
    return r, v


# ---------------------------------------------------------------------------
# integrals of the motion


def angular_momentum(r, v):
    """Specific angular momentum h = r x v.

    Parameters
    ----------
    r, v : array_like
        Position and velocity, shape (..., 2) or (..., 3), the same dimension.

    Returns
    -------
    ndarray
        The z component (shape (...)) for planar input, the vector (shape (..., 3))
        for 3-D input.

    Examples
    --------
    >>> float(angular_momentum([1.0, 0.0], [0.0, 2.0]))
    2.0
    >>> angular_momentum([1.0, 0.0, 0.0], [0.0, 0.0, 2.0])
    array([ 0., -2.,  0.])
    """
    r, v, _ = _state(r, v, nonzero=False)
    if r.shape[-1] == 2:
        return _scalar_out(r[..., 0] * v[..., 1] - r[..., 1] * v[..., 0])
    return np.cross(r, v)


def specific_energy(r, v, mu=1.0):
    """Specific orbital energy v**2 / 2 - mu / r (negative for an ellipse).

    Parameters
    ----------
    r, v : array_like
        Position and velocity, shape (..., 2) or (..., 3), the same dimension; r nonzero.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    ndarray
        The energy per unit mass, shape (...).

    Examples
    --------
    >>> float(specific_energy([1.0, 0.0], [0.0, 1.0]))
    -0.5
    """
    r, v, rn = _state(r, v)
    mu = positive("mu", mu)
    return _scalar_out(0.5 * np.sum(v * v, axis=-1) - mu / rn)


def semi_major_axis(r, v, mu=1.0):
    """Semi-major axis from the vis-viva integral, a = 1 / (2 / r - v**2 / mu).

    Positive for an ellipse, negative for a hyperbola, ``inf`` for an exact parabola.

    Parameters
    ----------
    r, v : array_like
        Position and velocity, shape (..., 2) or (..., 3), the same dimension; r nonzero.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    ndarray
        a, shape (...).

    Examples
    --------
    >>> float(semi_major_axis([1.0, 0.0], [0.0, 1.0]))
    1.0
    >>> float(semi_major_axis([2.0, 0.0], [0.0, 1.0]))
    inf
    """
    r, v, rn = _state(r, v)
    mu = positive("mu", mu)
    inverse = 2.0 / rn - np.sum(v * v, axis=-1) / mu
    with np.errstate(divide="ignore"):
        a = np.where(inverse == 0.0, np.inf, 1.0 / inverse)
    return _scalar_out(a)


def eccentricity_vector(r, v, mu=1.0):
    """Eccentricity (Laplace-Runge-Lenz) vector, pointing to periapsis.

    e = ((v**2 - mu / r) r - (r . v) v) / mu, for planar or 3-D states.

    Parameters
    ----------
    r, v : array_like
        Position and velocity, shape (..., 2) or (..., 3), the same dimension; r nonzero.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    ndarray
        The vector e, same shape as r; its length is the eccentricity.

    Examples
    --------
    >>> eccentricity_vector([1.0, 0.0], [0.0, 1.2])
    array([0.44, 0.  ])
    """
    r, v, rn = _state(r, v)
    mu = positive("mu", mu)[..., None]
    vv = np.sum(v * v, axis=-1, keepdims=True)
    rv = np.sum(r * v, axis=-1, keepdims=True)
    return ((vv - mu / rn[..., None]) * r - rv * v) / mu


def period(r, v, mu=1.0):
    """Orbital period 2 pi sqrt(a**3 / mu) of an elliptic state.

    Parameters
    ----------
    r, v : array_like
        Position and velocity, shape (..., 2) or (..., 3), the same dimension; r nonzero.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    ndarray
        The period, shape (...).

    Raises
    ------
    ValueError
        If the state is not elliptic (specific energy >= 0).

    Examples
    --------
    >>> float(period([1.0, 0.0], [0.0, 1.0]))
    6.283185307179586
    >>> period([1.0, 0.0], [0.0, 1.5])
    Traceback (most recent call last):
    ...
    ValueError: period needs an elliptic state: specific energy must lie in (-inf, 0); got 0.125
    """
    energy = np.asarray(specific_energy(r, v, mu))
    bad = energy >= 0.0
    if bad.any():
        raise ValueError(
            "period needs an elliptic state: specific energy must lie in (-inf, 0); "
            f"got {float(energy[bad].ravel()[0])!r}"
        )
    mu = positive("mu", mu)
    a = -mu / (2.0 * energy)
    return _scalar_out(_TAU * np.sqrt(a**3 / mu))


def mean_motion(p, e, mu=1.0):
    """Mean motion n, so that the mean anomaly is M = n (t - T).

    ``n = sqrt(mu / |a|**3) = sqrt(mu / p**3) |1 - e**2|**1.5`` for an ellipse or
    hyperbola and ``n = 2 sqrt(mu / p**3)`` for a parabola (Barker's equation in the form
    ``M = D + D**3 / 3``). With these, ``t - T = M / n`` is continuous across e = 1.

    Parameters
    ----------
    p : array_like
        Semi-latus rectum, > 0.
    e : array_like
        Eccentricity, >= 0.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    ndarray
        n, broadcast over the arguments.

    Examples
    --------
    >>> float(mean_motion(1.0, 0.0))
    1.0
    >>> float(mean_motion(2.0, 1.0))
    0.7071067811865476
    """
    p = positive("p", p)
    e = eccentricity(e)
    mu = positive("mu", mu)
    p, e, mu = _broadcast(p=p, e=e, mu=mu)
    # (1 - e)(1 + e) rather than 1 - e**2 keeps relative accuracy as e -> 1.
    shape = np.where(e == 1.0, 2.0, np.abs((1.0 - e) * (1.0 + e)) ** 1.5)
    return _scalar_out(np.sqrt(mu / p**3) * shape)


# ---------------------------------------------------------------------------
# state <-> elements


def state_to_elements(r, v, mu=1.0):
    """Classical orbital elements from a planar or 3-D state.

    Parameters
    ----------
    r, v : array_like
        Position and velocity, shape (..., 2) or (..., 3). A planar state lies in the
        reference plane, so inc = 0 (or pi for clockwise motion) and raan = 0.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    Elements
        ``Elements(p, e, inc, raan, argp, nu, a)``, each of the broadcast batch shape.

    Notes
    -----
    Degenerate cases are resolved so that :func:`elements_to_state` reproduces the state:

    - *Equatorial* (sin inc < 1e-13, which includes every planar state): raan = 0 and
      the ascending node is replaced by the x axis, so argp (or, if also circular, nu)
      is measured from the x axis in the direction of motion -- clockwise seen from +z
      when inc = pi.
    - *Circular* (e < 1e-13): argp = 0 and nu is the argument of latitude, measured from
      the node (the x axis if also equatorial).

    Below these thresholds the direction of the node or of the eccentricity vector is set
    by rounding in r and v, not by the orbit.

    Raises
    ------
    ValueError
        For bad shapes, r = 0, mu <= 0, or a rectilinear state (r parallel to v).

    Examples
    --------
    >>> el = state_to_elements([1.0, 0.0], [0.0, 1.2])
    >>> float(el.p), float(el.e), float(el.nu), float(el.a)
    (1.44, 0.44, 0.0, 1.7857142857142856)
    >>> el = state_to_elements([0.0, 2.0, 0.0], [-0.5, 0.0, 0.5])
    >>> float(el.inc), float(el.raan)
    (0.7853981633974483, 1.5707963267948966)
    """
    r, v, rn = _state(r, v)
    mu = positive("mu", mu)
    a = semi_major_axis(r, v, mu)
    if r.shape[-1] == 2:
        r = np.concatenate([r, np.zeros(r.shape[:-1] + (1,))], axis=-1)
        v = np.concatenate([v, np.zeros(v.shape[:-1] + (1,))], axis=-1)
    h = np.cross(r, v)
    hn = np.linalg.norm(h, axis=-1)
    _rectilinear_check(hn, rn, np.linalg.norm(v, axis=-1))
    evec = eccentricity_vector(r, v, mu)
    e = np.linalg.norm(evec, axis=-1)
    p = hn * hn / mu
    h_xy = np.hypot(h[..., 0], h[..., 1])
    inc = np.arctan2(h_xy, h[..., 2])

    def angle_about_h(a_vec, b_vec):
        """Angle from a_vec to b_vec, positive in the direction of motion."""
        sin_part = np.sum(h * np.cross(a_vec, b_vec), axis=-1) / hn
        return np.arctan2(sin_part, np.sum(a_vec * b_vec, axis=-1))

    equatorial = h_xy < _DEGENERATE * hn
    node = np.stack([-h[..., 1], h[..., 0], np.zeros_like(hn)], axis=-1)
    node = np.where(equatorial[..., None], np.array([1.0, 0.0, 0.0]), node)
    raan = np.where(equatorial, 0.0, np.arctan2(node[..., 1], node[..., 0]))

    circular = e < _DEGENERATE
    argp = np.where(circular, 0.0, angle_about_h(node, evec))
    nu = np.where(circular, angle_about_h(node, r), angle_about_h(evec, r))

    raan = _wrap_positive(raan)
    argp = _wrap_positive(argp)
    nu = np.where(nu == -np.pi, np.pi, nu)
    fields = np.broadcast_arrays(p, e, inc, raan, argp, nu, a)
    return Elements(*(_scalar_out(np.array(f)) for f in fields))


def _wrap_positive(angle):
    """Wrap into [0, 2 pi); np.mod alone can return 2 pi for tiny negative input."""
    wrapped = np.mod(angle, _TAU)
    return np.where(wrapped >= _TAU, 0.0, wrapped)


# ---------------------------------------------------------------------------
# elliptic anomalies


def _half_angle_map(angle, factor):
    """2 atan(factor tan(angle / 2)) on the revolution of ``angle``.

    The anomaly is reduced to (-pi, pi] first, so the result keeps the revolution count;
    in the reduced range each step is relatively accurate, which matters as e -> 1, where
    E ~ sqrt(1 - e) nu is much smaller than nu.
    """
    k = np.round(angle / _TAU)
    reduced = angle - _TAU * k
    mapped = 2.0 * np.arctan(factor * np.tan(0.5 * reduced))
    return np.where(k == 0.0, mapped, mapped + _TAU * k)


def true_to_eccentric(nu, e):
    """Eccentric anomaly E of an ellipse from the true anomaly nu.

    tan(E / 2) = sqrt((1 - e) / (1 + e)) tan(nu / 2), on the same revolution as nu
    (a true anomaly 2 pi k + nu gives 2 pi k + E).

    Parameters
    ----------
    nu : array_like
        True anomaly.
    e : array_like
        Eccentricity, in [0, 1).

    Returns
    -------
    ndarray
        E, broadcast over the arguments.

    Examples
    --------
    >>> true_to_eccentric(np.array([0.0, np.pi / 2, np.pi, 2 * np.pi]), 0.5)
    array([0.        , 1.04719755, 3.14159265, 6.28318531])
    """
    nu = finite("nu", nu)
    e = eccentricity(e, "ellipse")
    nu, e = _broadcast(nu=nu, e=e)
    return _scalar_out(_half_angle_map(nu, np.sqrt((1.0 - e) / (1.0 + e))))


def eccentric_to_true(E, e):
    """True anomaly nu of an ellipse from the eccentric anomaly E.

    tan(nu / 2) = sqrt((1 + e) / (1 - e)) tan(E / 2), on the same revolution as E.

    Parameters
    ----------
    E : array_like
        Eccentric anomaly.
    e : array_like
        Eccentricity, in [0, 1).

    Returns
    -------
    ndarray
        nu, broadcast over the arguments.

    Examples
    --------
    >>> eccentric_to_true(np.array([0.0, np.pi / 3, np.pi]), 0.5)
    array([0.        , 1.57079633, 3.14159265])
    """
    E = finite("E", E)
    e = eccentricity(e, "ellipse")
    E, e = _broadcast(E=E, e=e)
    return _scalar_out(_half_angle_map(E, np.sqrt((1.0 + e) / (1.0 - e))))


def eccentric_to_mean(E, e):
    """Mean anomaly M = E - e sin E of an ellipse (Kepler's equation).

    Evaluated as (1 - e) E + e (E - sin E) with a series for E - sin E, so that M keeps
    full relative accuracy for small E even when e is close to 1.

    Parameters
    ----------
    E : array_like
        Eccentric anomaly.
    e : array_like
        Eccentricity, in [0, 1).

    Returns
    -------
    ndarray
        M, broadcast over the arguments.

    Examples
    --------
    >>> eccentric_to_mean(np.array([0.0, np.pi / 2, np.pi]), 0.5)
    array([0.        , 1.07079633, 3.14159265])
    """
    E = finite("E", E)
    e = eccentricity(e, "ellipse")
    E, e = _broadcast(E=E, e=e)
    return _scalar_out((1.0 - e) * E + e * _x_minus_sin(E))


def _markley_starter(m, e):
    """Markley's (1995) cubic starter for Kepler's equation, m in [0, pi]."""
    pi = np.pi
    alpha = (3.0 * pi**2 + 1.6 * pi * (pi - m) / (1.0 + e)) / (pi**2 - 6.0)
    d = 3.0 * (1.0 - e) + alpha * e
    q = 2.0 * alpha * d * (1.0 - e) - m * m
    r = 3.0 * alpha * d * (d - 1.0 + e) * m + m**3
    w = (np.abs(r) + np.sqrt(q**3 + r * r)) ** (2.0 / 3.0)
    return (2.0 * r * w / (w * w + w * q + q * q) + m) / d


def mean_to_eccentric(M, e):
    """Solve Kepler's equation M = E - e sin E for the eccentric anomaly E.

    Vectorised and robust for every e in [0, 1), including e -> 1 with M -> 0. The mean
    anomaly is reduced to [-pi, pi] (the result keeps the revolution count), Markley's
    (1995) cubic starter is refined by Laguerre-Conway steps on the residual
    (1 - e) E + e (E - sin E) - M, evaluated without cancellation, and safeguarded by
    bisection inside the bracket M <= E <= min(pi, M + e, M / (1 - e)).

    Accuracy: the exact residual |E - e sin E - M| at the returned E is below 4 ulp of
    max(|M|, 1) (in practice about 1 ulp), and for |M| <= pi the residual is also within
    a few ulp of M itself, so tiny mean anomalies keep their relative accuracy.

    Parameters
    ----------
    M : array_like
        Mean anomaly, any finite value.
    e : array_like
        Eccentricity, in [0, 1).

    Returns
    -------
    ndarray
        E, broadcast over the arguments, on the same revolution as M.

    Examples
    --------
    >>> E = mean_to_eccentric(np.array([0.0, 1.0707963267948966, np.pi]), 0.5)
    >>> E
    array([0.        , 1.57079633, 3.14159265])
    >>> float(mean_to_eccentric(1e-10, 1 - 1e-9))
    0.0008410614195985
    """
    M = finite("M", M)
    e = eccentricity(e, "ellipse")
    M, e = _broadcast(M=M, e=e)
    k = np.round(M / _TAU)
    Mr = M - _TAU * k
    m = np.minimum(np.abs(Mr), np.pi)
    one_minus_e = 1.0 - e

    def kepler(E):
        return (
            one_minus_e * E + e * _x_minus_sin(E) - m,
            one_minus_e + 2.0 * e * np.sin(0.5 * E) ** 2,
            e * np.sin(E),
        )

    lo = m
    hi = np.minimum(np.minimum(np.pi, m + e), m / one_minus_e)
    with np.errstate(invalid="ignore", divide="ignore"):
        start = _markley_starter(m, e)
    Er = np.copysign(_solve_increasing(kepler, start, lo, hi), Mr)
    # E - M is periodic, so add the reduced offset to M rather than 2 pi k to Er.
    return _scalar_out(np.where(k == 0.0, Er, M + (Er - Mr)))


# ---------------------------------------------------------------------------
# hyperbolic anomalies


def true_to_hyperbolic(nu, e):
    """Hyperbolic anomaly H from the true anomaly nu (inside the asymptotes).

    sinh H = sqrt(e**2 - 1) sin nu / (1 + e cos nu).

    Parameters
    ----------
    nu : array_like
        True anomaly, 1 + e cos nu > 0.
    e : array_like
        Eccentricity, > 1.

    Returns
    -------
    ndarray
        H, broadcast over the arguments.

    Examples
    --------
    >>> true_to_hyperbolic(np.array([0.0, 1.0, -1.0]), 2.0)
    array([ 0.        ,  0.65307888, -0.65307888])
    >>> true_to_hyperbolic(2.1, 2.0)
    Traceback (most recent call last):
    ...
    ValueError: nu must satisfy 1 + e cos(nu) > 0, i.e. lie strictly inside the asymptotes |nu| < arccos(-1/e) = 2.0944 for e = 2; got nu = 2.1
    """  # noqa: E501
    nu = finite("nu", nu)
    e = eccentricity(e, "hyperbola")
    nu, e = _broadcast(nu=nu, e=e)
    denominator = _on_conic(e, nu)
    s = np.sqrt((e - 1.0) * (e + 1.0))
    return _scalar_out(np.arcsinh(s * np.sin(nu) / denominator))


def hyperbolic_to_true(H, e):
    """True anomaly nu from the hyperbolic anomaly H, nu = 2 atan(sqrt((e+1)/(e-1)) tanh(H/2)).

    Far out on the asymptote nu carries the distance only in its last bits:
    1 + e cos nu = (e**2 - 1) / (e cosh H - 1) shrinks like exp(-|H|) while nu is
    resolved to ~1e-16, so :func:`radius` at the returned nu has a relative error of
    order 1e-16 exp(|H|). Beyond |H| ~ 10 work with H itself (or with
    :func:`propagate_kepler`).

    Parameters
    ----------
    H : array_like
        Hyperbolic anomaly.
    e : array_like
        Eccentricity, > 1.

    Returns
    -------
    ndarray
        nu in (-arccos(-1/e), arccos(-1/e)), broadcast over the arguments.

    Examples
    --------
    >>> hyperbolic_to_true(np.array([0.0, 0.6530788770187442, 50.0]), 2.0)
    array([0.       , 1.       , 2.0943951])
    """
    H = finite("H", H)
    e = eccentricity(e, "hyperbola")
    H, e = _broadcast(H=H, e=e)
    return _scalar_out(2.0 * np.arctan(np.sqrt((e + 1.0) / (e - 1.0)) * np.tanh(0.5 * H)))


def hyperbolic_to_mean(H, e):
    """Hyperbolic mean anomaly M = e sinh H - H.

    Evaluated as (e - 1) H + e (sinh H - H) with a series for small H, so M keeps its
    relative accuracy as e -> 1.

    Parameters
    ----------
    H : array_like
        Hyperbolic anomaly.
    e : array_like
        Eccentricity, > 1.

    Returns
    -------
    ndarray
        M, broadcast over the arguments.

    Examples
    --------
    >>> hyperbolic_to_mean(np.array([0.0, 1.0]), 2.0)
    array([0.        , 1.35040239])
    """
    H = finite("H", H)
    e = eccentricity(e, "hyperbola")
    H, e = _broadcast(H=H, e=e)
    return _scalar_out((e - 1.0) * H + e * _sinh_minus_x(H))


def mean_to_hyperbolic(M, e):
    """Solve the hyperbolic Kepler equation M = e sinh H - H for H.

    Robust for all e > 1 and all finite M for which e sinh H does not overflow
    (|M| up to about 1e307). For m = |M| the root is bracketed by
    g(g(0)) <= H <= g(H_c), where g(H) = asinh((m + H) / e) and H_c solves the cubic
    (e - 1) H + e H**3 / 6 = m (an upper bound since sinh H >= H + H**3 / 6); these bounds
    are tight for small and for large m respectively. Laguerre-Conway steps from the
    upper bound, safeguarded by bisection, converge in a few iterations. The residual is
    evaluated as (e - 1) H + e (sinh H - H) - m, so the relative accuracy is a few ulp.

    Parameters
    ----------
    M : array_like
        Hyperbolic mean anomaly.
    e : array_like
        Eccentricity, > 1.

    Returns
    -------
    ndarray
        H, broadcast over the arguments.

    Examples
    --------
    >>> mean_to_hyperbolic(np.array([0.0, 1.3504023872876028, -1e6]), 2.0)
    array([  0.        ,   1.        , -13.81552437])
    """
    M = finite("M", M)
    e = eccentricity(e, "hyperbola")
    M, e = _broadcast(M=M, e=e)
    m = np.abs(M)
    e_minus_one = e - 1.0

    # Cubic (e - 1) H + e H^3 / 6 = m in depressed form H^3 + a H - b = 0, solved by
    # Cardano in the cancellation-free form b / (A^2 + a/3 + (a / 3A)^2).
    a3 = 2.0 * e_minus_one / e
    b = 6.0 * m / e
    A = np.cbrt(0.5 * b + np.hypot(0.5 * b, np.sqrt(a3**3)))
    cubic = b / (A * A + a3 + (a3 / A) ** 2)

    def g(H):
        return np.arcsinh((m + H) / e)

    # Widen slightly so rounding in the bounds can never exclude the root.
    hi = g(cubic) * (1.0 + 1e-8)
    lo = g(g(0.0)) * (1.0 - 1e-8)

    def kepler(H):
        sinh_h = np.sinh(H)
        return (
            e_minus_one * H + e * _sinh_minus_x(H) - m,
            e_minus_one + 2.0 * e * np.sinh(0.5 * H) ** 2,
            e * sinh_h,
        )

    return _scalar_out(np.copysign(_solve_increasing(kepler, hi, lo, hi), M))


# ---------------------------------------------------------------------------
# any conic


def true_to_mean(nu, e):
    """Mean anomaly from the true anomaly for an ellipse, parabola or hyperbola.

    Ellipse (e < 1): M = E - e sin E. Parabola (e = 1): Barker's M = D + D**3 / 3 with
    D = tan(nu / 2). Hyperbola (e > 1): M = e sinh H - H. See :func:`mean_motion` for the
    matching mean motions.

    Parameters
    ----------
    nu : array_like
        True anomaly, 1 + e cos nu > 0.
    e : array_like
        Eccentricity, >= 0 (ellipse, parabola and hyperbola may be mixed).

    Returns
    -------
    ndarray
        M, broadcast over the arguments.

    Examples
    --------
    >>> true_to_mean(np.pi / 2, np.array([0.0, 0.5, 1.0, 2.0]))
    array([1.57079633, 0.61418485, 1.33333333, 2.14714372])
    """
    nu = finite("nu", nu)
    e = eccentricity(e)
    nu, e = _broadcast(nu=nu, e=e)
    _on_conic(e, nu)
    out = np.empty(nu.shape)
    ell, par, hyp = e < 1.0, e == 1.0, e > 1.0
    out[ell] = eccentric_to_mean(true_to_eccentric(nu[ell], e[ell]), e[ell])
    d = np.tan(0.5 * nu[par])
    out[par] = d + d**3 / 3.0
    out[hyp] = hyperbolic_to_mean(true_to_hyperbolic(nu[hyp], e[hyp]), e[hyp])
    return _scalar_out(out)


def mean_to_true(M, e):
    """True anomaly from the mean anomaly for an ellipse, parabola or hyperbola.

    The inverse of :func:`true_to_mean`. For the parabola Barker's cubic has the closed
    form D = 2 sinh(asinh(3 M / 2) / 3).

    Parameters
    ----------
    M : array_like
        Mean anomaly.
    e : array_like
        Eccentricity, >= 0 (ellipse, parabola and hyperbola may be mixed).

    Returns
    -------
    ndarray
        nu, broadcast over the arguments (on the revolution of M for an ellipse).

    Examples
    --------
    >>> e = np.array([0.0, 0.5, 1.0, 2.0])
    >>> M = true_to_mean(np.pi / 2, e)
    >>> M
    array([1.57079633, 0.61418485, 1.33333333, 2.14714372])
    >>> mean_to_true(M, e)
    array([1.57079633, 1.57079633, 1.57079633, 1.57079633])
    """
    M = finite("M", M)
    e = eccentricity(e)
    M, e = _broadcast(M=M, e=e)
    out = np.empty(M.shape)
    ell, par, hyp = e < 1.0, e == 1.0, e > 1.0
    out[ell] = eccentric_to_true(mean_to_eccentric(M[ell], e[ell]), e[ell])
    out[par] = 2.0 * np.arctan(2.0 * np.sinh(np.arcsinh(1.5 * M[par]) / 3.0))
    out[hyp] = hyperbolic_to_true(mean_to_hyperbolic(M[hyp], e[hyp]), e[hyp])
    return _scalar_out(out)


# ---------------------------------------------------------------------------
# analytic propagation


def _universal_functions(chi, alpha):
    """Universal functions U0..U3 of chi for 1/a = alpha (Stumpff C, S in disguise).

    U0 = cos(sqrt(alpha) chi), U1 = sin(sqrt(alpha) chi) / sqrt(alpha), etc., with the
    hyperbolic functions for alpha < 0. Half-angle forms and a series keep full relative
    accuracy near z = alpha chi**2 = 0 (the parabola and short times).
    """
    z = alpha * chi * chi
    x = np.sqrt(np.abs(z))
    half = 0.5 * x
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        sinc = np.sinc(x / np.pi)
        sinc_half = np.sinc(half / np.pi)
        sinhc = np.where(x == 0.0, 1.0, np.sinh(x) / x)
        sinhc_half = np.where(half == 0.0, 1.0, np.sinh(half) / half)
        elliptic = z >= 0.0
        u0 = np.where(elliptic, np.cos(x), np.cosh(x))
        c = 0.5 * np.where(elliptic, sinc_half, sinhc_half) ** 2
        small = np.abs(z) < 1.0
        s_series = np.polynomial.polynomial.polyval(-z, _INV_ODD_FACTORIALS)
        s_direct = np.where(elliptic, x - np.sin(x), np.sinh(x) - x) / x**3
        s = np.where(small, s_series, s_direct)
    u1 = chi * np.where(elliptic, sinc, sinhc)
    u2 = chi * chi * c
    u3 = chi**3 * s
    return u0, u1, u2, u3


def propagate_kepler(r0, v0, t, mu=1.0):
    """Analytic two-body propagation by universal variables.

    Parameters
    ----------
    r0, v0 : array_like
        Initial position and velocity at t = 0, shape (..., 2) or (..., 3). Any conic
        (ellipse, parabola, hyperbola) except a rectilinear one.
    t : array_like
        Time since the initial state, of either sign. Broadcast against the batch shape
        ``r0.shape[:-1]``: a single state with ``t`` of shape (n,) gives n states; states
        of shape (m, 3) with ``t[:, None]`` of shape (n, 1) give shape (n, m, 3).
    mu : array_like, optional
        Gravitational parameter, > 0, broadcast against the batch shape.

    Returns
    -------
    r, v : ndarray
        Each of shape ``broadcast(r0.shape[:-1], t.shape) + (dim,)``.

    Notes
    -----
    The universal Kepler equation sqrt(mu) t = r0 U1 + sigma0 U2 + U3 (sigma0 =
    r0 . v0 / sqrt(mu)) is increasing in chi with derivative r > 0, and its root lies in
    [0, sqrt(mu) t / q] (q the periapsis radius), so safeguarded Laguerre-Conway
    iteration always converges. For an ellipse t is first reduced modulo the period, so
    many revolutions cost no accuracy beyond the rounding of t itself. The state follows
    from the Lagrange coefficients f, g, f', g'.

    Accuracy: against a 50-digit reference the relative error in r and v is a few
    1e-16 for e from 0 to 30, including e = 1 and 1 +- 1e-9, and stays so far out on a
    hyperbola (t = 1e12, |H| ~ 27) where the true anomaly has lost all precision. Near a
    parabola 1/a = 2/r0 - v0**2/mu is itself ill-conditioned, so the rounded state has a
    period differing from that of the nominal elements by ~1e-16 (2/r0 + v0**2/mu) / |1/a|
    relative.

    Examples
    --------
    >>> r, v = propagate_kepler([1.0, 0.0], [0.0, 1.0], np.array([np.pi / 2, 2 * np.pi]))
    >>> np.round(r, 12) + 0.0
    array([[0., 1.],
           [1., 0.]])
    """
    r0, v0, r0n = _state(r0, v0)
    t = finite("t", t)
    mu = positive("mu", mu)
    dim = r0.shape[-1]
    try:
        batch = np.broadcast_shapes(r0.shape[:-1], t.shape, mu.shape)
    except ValueError:
        raise ValueError(
            f"t and mu must broadcast against the batch shape of r0; got r0 {r0.shape}, "
            f"t {t.shape}, mu {mu.shape}"
        ) from None
    r0 = np.broadcast_to(r0, batch + (dim,))
    v0 = np.broadcast_to(v0, batch + (dim,))
    r0n = np.broadcast_to(r0n, batch)
    t = np.broadcast_to(t, batch)
    mu = np.broadcast_to(mu, batch)

    sqrt_mu = np.sqrt(mu)
    vv = np.sum(v0 * v0, axis=-1)
    rv = np.sum(r0 * v0, axis=-1)
    sigma0 = rv / sqrt_mu
    alpha = 2.0 / r0n - vv / mu
    if dim == 2:
        hn = np.abs(r0[..., 0] * v0[..., 1] - r0[..., 1] * v0[..., 0])
    else:
        hn = np.linalg.norm(np.cross(r0, v0), axis=-1)
    _rectilinear_check(hn, r0n, np.sqrt(vv))
    p = hn * hn / mu
    e = np.sqrt(np.maximum(0.0, 1.0 - alpha * p))
    q = p / (1.0 + e)

    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        per = _TAU / (sqrt_mu * alpha**1.5)
        tr = np.where(alpha > 0.0, t - per * np.round(t / per), t)
    tr = np.where(np.isfinite(tr), tr, t)

    # F(chi) >= q chi - sqrt(mu) t, so chi <= sqrt(mu) t / q; doubled for rounding safety.
    bound = 2.0 * sqrt_mu * tr / q
    lo = np.minimum(0.0, bound)
    hi = np.maximum(0.0, bound)
    with np.errstate(divide="ignore", invalid="ignore"):
        a = 1.0 / alpha
        # Vallado's starters: exact for a circle, asymptotically right for a hyperbola.
        sgn = np.sign(tr)
        hyp_start = (
            sgn
            * np.sqrt(-a)
            * np.log((-2.0 * mu * alpha * tr) / (rv + sgn * np.sqrt(-mu * a) * (1.0 - r0n * alpha)))
        )
    start = np.where(alpha > 0.0, sqrt_mu * alpha * tr, hyp_start)

    def universal_kepler(chi):
        u0, u1, u2, u3 = _universal_functions(chi, alpha)
        f = r0n * u1 + sigma0 * u2 + u3 - sqrt_mu * tr
        dr = sigma0 * u0 + (1.0 - alpha * r0n) * u1
        return f, r0n * u0 + sigma0 * u1 + u2, dr

    chi = _solve_increasing(universal_kepler, start, lo, hi)
    u0, u1, u2, u3 = _universal_functions(chi, alpha)
    rn = r0n * u0 + sigma0 * u1 + u2
    f = 1.0 - u2 / r0n
    # g from U1, U2 rather than t - U3 / sqrt(mu): no cancellation, and no t needed.
    g = (r0n * u1 + sigma0 * u2) / sqrt_mu
    fdot = -sqrt_mu * u1 / (rn * r0n)
    gdot = 1.0 - u2 / rn
    r = f[..., None] * r0 + g[..., None] * v0
    v = fdot[..., None] * r0 + gdot[..., None] * v0
    return r, v
