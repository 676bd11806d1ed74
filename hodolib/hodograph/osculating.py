"""The osculating hodographs of powered flight (Altman, Section 1.7).

Under thrust the areal and energy integrals of the ballistic motion become histories,
the *generalised integrals* of eqs. (1-117) and (1-119):

- ``K(t) = r V_nu = X Ydot - Y Xdot``, with rate ``r T_nu / m`` (eq. 1-121A);
- ``h(t) = V**2 - 2 mu / r``, with rate ``2 (T . V) / m`` (eq. 1-120A).

At each instant they define the instantaneous (osculating) Kepler motion, whose velocity
hodograph is again a circle: ``C(t) = mu / K(t)`` and ``R(t) = sqrt(h(t) + C(t)**2)``
(eqs. 1-125, 1-127). The polar hodograph is the circle of radius R about ``(V_r, V_nu) =
(0, C)``, the inertial one the circle of radius C about ``R (-sin Psi, cos Psi)``; the
velocity of the powered flight lies on the circle of its own instant, and the locus of the
velocity threads through the family (Figures 1-10 and 1-12).

In the apsidal (x, y) system, which turns with the apsidal angle ``Psi(t)`` of the
osculating orbit, the velocity components are ``alpha = xdot - Psidot y = -C sin phi``
and ``beta = ydot + Psidot x = R + C cos phi`` (eqs. 1-134 to 1-141): the rates of the
rotating coordinates carry the ``Psidot`` terms.

Arrays in, arrays out: states have the components (X, Y) on the last axis.
"""

from typing import NamedTuple

import numpy as np

from hodolib.hodograph.parameters import hodograph_parameters
from hodolib.hodograph.powered import integrate_cartesian
from hodolib.hodograph.velocity import inertial_hodograph_circle, polar_unit_vectors
from hodolib.twobody.validation import finite, positive, vectors

__all__ = [
    "OsculatingHodograph",
    "RotatingVelocity",
    "cumulative_integral",
    "generalised_integrals",
    "integral_rates",
    "osculating_hodograph",
    "parameters_from_integrals",
    "quadrature_points",
    "rotating_frame_velocity",
    "sampled_flight",
    "thrust_vector",
]


class OsculatingHodograph(NamedTuple):
    """The instantaneous velocity hodograph of a state of powered flight.

    Attributes
    ----------
    C : ndarray
        Hodograph parameters, apsidal angle and true anomaly of the osculating orbit.
    R : ndarray
        Hodograph parameters, apsidal angle and true anomaly of the osculating orbit.
    Psi : ndarray
        Hodograph parameters, apsidal angle and true anomaly of the osculating orbit.
    phi : ndarray
        Hodograph parameters, apsidal angle and true anomaly of the osculating orbit.
    K : ndarray
        The generalised integrals ``K = X Ydot - Y Xdot`` and ``h = V**2 - 2 mu / r``.
    h : ndarray
        The generalised integrals ``K = X Ydot - Y Xdot`` and ``h = V**2 - 2 mu / r``.
    centre : ndarray
        Centre of the inertial hodograph circle, ``R (-sin Psi, cos Psi)``, shape (..., 2).
    radius : ndarray
        Its radius, C.
    """

    C: np.ndarray
    R: np.ndarray
    Psi: np.ndarray
    phi: np.ndarray
    K: np.ndarray
    h: np.ndarray
    centre: np.ndarray
    radius: np.ndarray


class RotatingVelocity(NamedTuple):
    """Coordinates and velocity components in the apsidal (x, y) system turning with Psi.

    Attributes
    ----------
    x : ndarray
        ``x = X cos Psi + Y sin Psi``, ``y = -X sin Psi + Y cos Psi``.
    y : ndarray
        ``x = X cos Psi + Y sin Psi``, ``y = -X sin Psi + Y cos Psi``.
    xdot : ndarray
        Their time rates, including the turning of the axes (eqs. 1-130, 1-131).
    ydot : ndarray
        Their time rates, including the turning of the axes (eqs. 1-130, 1-131).
    alpha : ndarray
        Velocity components on ``j_x``, ``j_y``: ``alpha = xdot - Psidot y``, ``beta =
        ydot + Psidot x``.
    beta : ndarray
        Velocity components on ``j_x``, ``j_y``: ``alpha = xdot - Psidot y``, ``beta =
        ydot + Psidot x``.
    """

    x: np.ndarray
    y: np.ndarray
    xdot: np.ndarray
    ydot: np.ndarray
    alpha: np.ndarray
    beta: np.ndarray


def _states(r, v):
    r = vectors("r", r, dims=(2,))
    v = vectors("v", v, dims=(2,))
    try:
        r, v = np.broadcast_arrays(r, v)
    except ValueError:
        raise ValueError(
            f"r and v must broadcast together; got shapes {r.shape} and {v.shape}"
        ) from None
    rn = np.hypot(r[..., 0], r[..., 1])
    if (rn == 0.0).any():
        raise ValueError("r must be nonzero (the attracting centre is at the origin); got |r| = 0")
    return r, v, rn


def thrust_vector(r, T, gamma):
    """The thrust vector in (X, Y) of a thrust T at ``gamma`` above the local horizon.

    ``T (sin gamma j_r + cos gamma j_nu)``: ``T_r = T sin gamma``, ``T_nu = T cos gamma``
    (Figure 1-9).

    Parameters
    ----------
    r : array_like
        Position, shape (..., 2), nonzero.
    T : array_like
        Thrust magnitude, >= 0, broadcast against ``r.shape[:-1]``.
    gamma : array_like
        Thrust angle from the local horizon ``j_nu``, rad.

    Returns
    -------
    ndarray
        Shape ``r.shape``.

    Examples
    --------
    >>> thrust_vector([2.0, 0.0], 1.0, np.pi / 2).round(12) + 0.0
    array([1., 0.])
    >>> thrust_vector([2.0, 0.0], -1.0, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: T must lie in [0, inf]; got -1.0
    """
    r = vectors("r", r, dims=(2,))
    T = finite("T", T)
    if (T < 0).any():
        raise ValueError(f"T must lie in [0, inf]; got {float(T[T < 0].ravel()[0])!r}")
    gamma = finite("gamma", gamma)
    rn = np.hypot(r[..., 0], r[..., 1])
    if (rn == 0.0).any():
        raise ValueError("r must be nonzero (the attracting centre is at the origin); got |r| = 0")
    j_r, j_nu = polar_unit_vectors(np.arctan2(r[..., 1], r[..., 0]))
    g = np.asarray(gamma)[..., None]
    return np.asarray(T)[..., None] * (np.sin(g) * j_r + np.cos(g) * j_nu)


def generalised_integrals(r, v, mu=1.0):
    """The generalised areal and energy integrals ``K = r V_nu`` and ``h = V**2 - 2 mu/r``.

    Eqs. (1-117) and (1-119): constants of a ballistic motion (``l/m`` and ``h/m``),
    histories of a powered one.

    Parameters
    ----------
    r, v : array_like
        Position and velocity, shape (..., 2), broadcast together; r nonzero.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    K, h : ndarray
        Each of the batch shape.

    Examples
    --------
    At periapsis of Altman's reference ellipse C = 1, R = 0.5 (r = 2/3, V = 1.5):

    >>> K, h = generalised_integrals([2 / 3, 0.0], [0.0, 1.5])
    >>> round(float(K), 12), round(float(h), 12)
    (1.0, -0.75)
    >>> generalised_integrals([0.0, 0.0], [0.0, 1.0])
    Traceback (most recent call last):
    ...
    ValueError: r must be nonzero (the attracting centre is at the origin); got |r| = 0
    """
    r, v, rn = _states(r, v)
    mu = positive("mu", mu)
    K = r[..., 0] * v[..., 1] - r[..., 1] * v[..., 0]
    h = np.sum(v * v, axis=-1) - 2.0 * mu / rn
    return K, h


def integral_rates(r, v, thrust, m):
    """Rates of the generalised integrals: ``Kdot = (r x T)/m``, ``hdot = 2 (T . V)/m``.

    Eqs. (1-107) and (1-112): gravity leaves both unchanged; only the thrust's torque and
    power move them. At a cutoff or a staging the thrust (and the mass) jump, so the
    rates jump while K and h stay continuous: the corners of Figures 1-13 and 1-14.

    Parameters
    ----------
    r, v : array_like
        Position and velocity, shape (..., 2).
    thrust : array_like
        Thrust vector in (X, Y), shape (..., 2) (see :func:`thrust_vector`).
    m : array_like
        Mass, > 0.

    Returns
    -------
    Kdot, hdot : ndarray

    Examples
    --------
    A tangential thrust on a circular orbit raises both:

    >>> Kdot, hdot = integral_rates([1.0, 0.0], [0.0, 1.0], [0.0, 0.1], 2.0)
    >>> float(Kdot), float(hdot)
    (0.05, 0.1)
    >>> integral_rates([1.0, 0.0], [0.0, 1.0], [0.0, 0.1], 0.0)
    Traceback (most recent call last):
    ...
    ValueError: m must lie in (0, inf]; got 0.0
    """
    r, v, _ = _states(r, v)
    thrust = vectors("thrust", thrust, dims=(2,))
    m = positive("m", m)
    torque = r[..., 0] * thrust[..., 1] - r[..., 1] * thrust[..., 0]
    return torque / m, 2.0 * np.sum(thrust * v, axis=-1) / m


def parameters_from_integrals(K, h, mu=1.0):
    """The hodograph parameters ``C = mu / K`` and ``R = sqrt(h + C**2)`` (1-125, 1-127).

    Parameters
    ----------
    K : array_like
        Areal integral ``r V_nu``, > 0 (counterclockwise motion).
    h : array_like
        Energy integral ``V**2 - 2 mu / r``; ``h + C**2 = R**2`` must be >= 0.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    C, R : ndarray

    Notes
    -----
    ``R`` from ``h + C**2`` loses half its digits near a circular orbit;
    :func:`hodolib.hodograph.parameters.hodograph_parameters` computes it from the
    eccentricity vector instead.

    Examples
    --------
    >>> [float(x) for x in parameters_from_integrals(1.0, -0.75)]
    [1.0, 0.5]
    >>> parameters_from_integrals(1.0, -1.5)
    Traceback (most recent call last):
    ...
    ValueError: h must satisfy h + (mu/K)**2 >= 0 (R**2 of a real orbit); got h = -1.5 with mu/K = 1
    """  # noqa: E501
    K = positive("K", K)
    h = finite("h", h)
    mu = positive("mu", mu)
    C = mu / K
    square = h + C**2
    # A circular orbit's h + C**2 = 0 comes out a few roundings either side of zero.
    bad = square < -16 * np.finfo(float).eps * C**2
    if bad.any():
        hb, cb = (float(np.broadcast_to(a, bad.shape)[bad].ravel()[0]) for a in (h, C))
        raise ValueError(
            "h must satisfy h + (mu/K)**2 >= 0 (R**2 of a real orbit); "
            f"got h = {hb!r} with mu/K = {cb:.6g}"
        )
    return C, np.sqrt(np.maximum(square, 0.0))


def osculating_hodograph(r, v, mu=1.0):
    """The osculating velocity hodograph of each state of a powered flight.

    The hodograph parameters of the instantaneous Kepler motion (by
    :func:`hodolib.hodograph.parameters.hodograph_parameters`), the generalised integrals
    and the inertial hodograph circle, on which the state's own velocity lies.

    Parameters
    ----------
    r, v : array_like
        Position and velocity, shape (..., 2), counterclockwise motion.
    mu : float, optional
        Gravitational parameter, > 0.

    Returns
    -------
    OsculatingHodograph

    Examples
    --------
    >>> o = osculating_hodograph([2 / 3, 0.0], [0.0, 1.5])
    >>> [round(float(x), 12) for x in (o.C, o.R, o.Psi, o.K, o.h, o.radius)]
    [1.0, 0.5, 0.0, 1.0, -0.75, 1.0]
    >>> o.centre.round(12) + 0.0
    array([0. , 0.5])
    """
    hp = hodograph_parameters(r, v, mu)
    K, h = generalised_integrals(r, v, mu)
    centre, radius = inertial_hodograph_circle(hp.C, hp.R, hp.Psi)
    return OsculatingHodograph(hp.C, hp.R, hp.Psi, hp.phi, K, h, centre, radius)


def rotating_frame_velocity(r, v, Psi, Psidot):
    """Coordinates and velocities in the apsidal system turning with ``Psi(t)`` (1.7.2).

    ``x = X cos Psi + Y sin Psi``, ``y = -X sin Psi + Y cos Psi``; their rates (1-130,
    1-131) include the turning of the axes, ``xdot = alpha + Psidot y`` and ``ydot = beta
    - Psidot x``, where ``alpha, beta`` are the components of the velocity on ``j_x,
    j_y``.

    Parameters
    ----------
    r, v : array_like
        Position and velocity in (X, Y), shape (..., 2).
    Psi, Psidot : array_like
        Apsidal angle of the osculating orbit and its rate, broadcast against the batch.

    Returns
    -------
    RotatingVelocity

    Examples
    --------
    A state at periapsis (on the x axis) while the apsides turn at Psidot = 0.1:

    >>> w = rotating_frame_velocity([2 / 3, 0.0], [0.0, 1.5], 0.0, 0.1)
    >>> [round(float(a), 12) + 0.0 for a in w]
    [0.666666666667, 0.0, 0.0, 1.433333333333, 0.0, 1.5]
    """
    r, v, _ = _states(r, v)
    Psi = finite("Psi", Psi)
    Psidot = finite("Psidot", Psidot)
    c, s = np.cos(Psi), np.sin(Psi)
    x = r[..., 0] * c + r[..., 1] * s
    y = -r[..., 0] * s + r[..., 1] * c
    alpha = v[..., 0] * c + v[..., 1] * s
    beta = -v[..., 0] * s + v[..., 1] * c
    return RotatingVelocity(x, y, alpha + Psidot * y, beta - Psidot * x, alpha, beta)


def cumulative_integral(f, t, *, nodes=8):
    """Cumulative integral of a smooth function from ``t[0]`` to each ``t[i]`` (Gauss).

    Each interval ``[t[i], t[i+1]]`` is integrated by Gauss-Legendre quadrature with
    ``nodes`` points, exact for polynomials of degree ``2 nodes - 1``; ``f`` is called
    once, on all the nodes. A jump of ``f`` (a thrust cutoff) must fall on a point of
    ``t``, where the rule never evaluates it.

    Parameters
    ----------
    f : callable
        Vectorised: an array of times, shape (n,), to values of shape (n, ...).
    t : array_like
        Increasing times, shape (k,), k >= 1.
    nodes : int, optional
        Gauss points per interval, >= 1.

    Returns
    -------
    ndarray
        Shape (k, ...): 0 at ``t[0]``.

    Examples
    --------
    >>> cumulative_integral(np.cos, np.array([0.0, 1.0, 2.0])).round(14)
    array([0.        , 0.84147098, 0.90929743])
    >>> cumulative_integral(np.cos, np.array([1.0, 0.0]))
    Traceback (most recent call last):
    ...
    ValueError: t must be increasing; got 0.0 after 1.0
    """
    t = _increasing(t)
    points, weights = _gauss(t, nodes)
    values = np.asarray(f(points), dtype=float)
    values = values.reshape((t.size - 1, int(nodes)) + values.shape[1:])
    weights = weights.reshape((t.size - 1, int(nodes)) + (1,) * (values.ndim - 2))
    pieces = np.sum(weights * values, axis=1)
    return np.concatenate([np.zeros((1,) + pieces.shape[1:]), np.cumsum(pieces, axis=0)])


def _increasing(t):
    t = finite("t", t)
    if t.ndim != 1 or t.size < 1:
        raise ValueError(f"t must be a 1-D array of times; got shape {t.shape}")
    step = np.diff(t)
    if (step <= 0).any():
        i = int(np.flatnonzero(step <= 0)[0])
        raise ValueError(f"t must be increasing; got {float(t[i + 1])!r} after {float(t[i])!r}")
    return t


def _gauss(t, nodes):
    if int(nodes) != nodes or nodes < 1:
        raise ValueError(f"nodes must be an integer >= 1; got {nodes!r}")
    x, w = np.polynomial.legendre.leggauss(int(nodes))
    half = np.diff(t) / 2
    return (t[:-1, None] + half[:, None] * (x + 1)).ravel(), (half[:, None] * w).ravel()


def quadrature_points(t, *, nodes=8):
    """The times at which :func:`cumulative_integral` evaluates its integrand.

    So that a computed motion can be sampled there in advance, with the very same floats.

    Examples
    --------
    >>> quadrature_points(np.array([0.0, 2.0]), nodes=2).round(6)
    array([0.42265, 1.57735])
    """
    return _gauss(_increasing(t), nodes)[0]


def sampled_flight(r0, v0, m0, program, times, mu=1.0, *, rtol=1e-13, atol=1e-13):
    """Integrate a powered flight once at ``times``; look its states up at any of them.

    A check compares closed forms with central differences and quadratures of one
    computed flight: every time they need (the stencils' and the quadrature's) is given
    here, the flight is integrated once
    (:func:`hodolib.hodograph.powered.integrate_cartesian`), and the returned function
    hands back the states at any array of those times, in its order and shape.

    Parameters
    ----------
    r0, v0 : array_like
        Initial position and velocity, shape (2,).
    m0 : float
        Initial mass, > 0.
    program : thrust program
        See :mod:`hodolib.hodograph.thrust`.
    times : array_like
        Every time at which the flight will be looked up, >= 0; t = 0 is the epoch of
        ``r0, v0, m0``.
    mu : float, optional
        Gravitational parameter, > 0.
    rtol, atol : float, optional
        Integrator tolerances.

    Returns
    -------
    callable
        ``states(tt) -> (r, v, m)``, shapes ``tt.shape + (2,)``, ``tt.shape + (2,)``,
        ``tt.shape``; ValueError for a time that was not integrated.

    Examples
    --------
    >>> from hodolib.hodograph import thrust
    >>> states = sampled_flight([1.0, 0.0], [0.0, 1.0], 1.0, thrust.coast(),
    ...                         [0.0, np.pi / 2, np.pi])
    >>> r, v, m = states(np.array([np.pi, 0.0]))
    >>> r.round(9) + 0.0, m
    (array([[-1.,  0.],
           [ 1.,  0.]]), array([1., 1.]))
    >>> states(np.array([1.0]))
    Traceback (most recent call last):
    ...
    ValueError: tt must be among the integrated times; got 1.0
    """
    grid = np.unique(np.r_[0.0, np.ravel(finite("times", times))])
    if grid[0] < 0:
        raise ValueError(
            f"times must be >= 0 (t = 0 is the epoch of r0, v0, m0); got {float(grid[0])!r}"
        )
    flight = integrate_cartesian(
        np.asarray(r0, float),
        np.asarray(v0, float),
        float(positive("m0", m0)),
        program,
        grid,
        mu=mu,
        rtol=rtol,
        atol=atol,
    )
    r, v, m = (np.asarray(a, float) for a in (flight.r, flight.v, flight.m))

    def states(tt):
        tt = finite("tt", tt)
        i = np.clip(np.searchsorted(grid, tt), 0, grid.size - 1)
        miss = grid[i] != tt
        if miss.any():
            raise ValueError(
                f"tt must be among the integrated times; got {float(tt[miss].ravel()[0])!r}"
            )
        return r[i], v[i], m[i]

    return states
