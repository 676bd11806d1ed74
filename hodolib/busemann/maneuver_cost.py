"""The cost of an impulsive maneuver read off Busemann's configuration space (Culp 1966).

Culp measures a maneuver by its characteristic velocity, the sum of the impulse
magnitudes (eq. 2). In the configuration space an impulse of magnitude ``s`` at the
position δ of an orbit, in the direction ψ from the velocity, carries the orbit's point
along the path ``s -> apply_impulse(point, δ, ψ, s)``; to first order the displacement is
``s ρ(δ, ψ)``, the point of the metric body (eqs. 20-21). Two readings of the cost follow:

- :func:`first_order_cost` -- the metric body as the unit ball of Culp's metric: the
  displacement over the body's radius in that direction, ``|Δ| / |ρ(δ, ψ)|``, which equals
  the impulse magnitude up to a term of second order in it;
- :func:`impulse_magnitude` -- the exact reading: the magnitude ``s`` whose real impulse
  (nothing linearised) carries the first point to the second, by a scalar least-squares
  fit along the path.

Canonical units: ``mu`` is the gravitational parameter in the unit of the points' lengths.
"""

import numpy as np
from scipy.optimize import brentq

from hodolib.busemann import configuration_space as cs
from hodolib.busemann.metric_body import apply_impulse, metric_body_surface
from hodolib.twobody.validation import finite, positive

__all__ = ["first_order_cost", "impulse_magnitude"]


def first_order_cost(point_a, point_b, delta, psi, mu=1.0):
    """Culp's cost of an impulse from the metric body: ``|Δ| / |ρ(δ, ψ)|``.

    The metric body of an orbit, drawn about its point, is the set of points that a unit
    impulse reaches to first order; the cost of a small displacement Δ made by an impulse
    at δ in the direction ψ is its length in units of the body's radius ``|ρ(δ, ψ)|`` in
    that direction. It equals the impulse magnitude up to a term of second order in it.

    Parameters
    ----------
    point_a, point_b : array_like, shape (..., 3)
        The orbit before the impulse (inside Σ, e < 1) and after it.
    delta, psi : array_like
        Position δ on the first orbit and direction ψ of the impulse, radians.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    ndarray

    Examples
    --------
    A tangential impulse of 1e-4 on the unit circle: ℓ and |f̄| grow by 4e-4 each.

    >>> b = apply_impulse([0.0, 0.0, 2.0], 0.0, 0.0, 1e-4)
    >>> round(float(first_order_cost([0.0, 0.0, 2.0], b, 0.0, 0.0)), 7)
    0.0001
    >>> first_order_cost([0.0, 0.0, 2.0], [3.0, 0.0, 2.0], 0.0, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: point lies outside the boundary cone Σ: ℓ = 2.0 < |f| = 3.0 (an ellipse needs ℓ ≥ |f|)
    """  # noqa: E501
    point_a = np.asarray(point_a, dtype=float)
    ell, e, _ = cs.elements_from_orbit_point(point_a)
    cs.elements_from_orbit_point(point_b)
    delta = finite("delta", delta)
    psi = finite("psi", psi)
    mu = positive("mu", mu)
    rho = metric_body_surface(e, ell, delta, psi, 1.0, mu)
    disp = np.asarray(point_b, dtype=float) - point_a
    return (np.linalg.norm(disp, axis=-1) / np.linalg.norm(rho, axis=-1))[()]


def impulse_magnitude(point_a, point_b, delta, psi, *, bracket, mu=1.0):
    """The magnitude of the real impulse at δ in the direction ψ that carries a to b.

    The root, in ``bracket``, of the projection of ``apply_impulse(point_a, δ, ψ, s) -
    point_b`` on the chord of the path across the bracket (Brent, to rounding); the miss
    distance left at the root says whether b lies on the path at all. This is the exact
    cost of a one-impulse maneuver in Culp's measure, read off the configuration space.

    Parameters
    ----------
    point_a, point_b : array_like, shape (3,)
        The orbits before and after.
    delta, psi : float
        Position and direction of the impulse, radians.
    bracket : tuple of float
        ``(low, high)``, the interval that holds the magnitude, ``low < high``.
    mu : float, optional
        Gravitational parameter, > 0.

    Returns
    -------
    s : float
    miss : float
        ``|apply_impulse(point_a, δ, ψ, s) - point_b|`` at the minimum: zero (to
        rounding) when b is reached by such an impulse.

    Examples
    --------
    >>> b = apply_impulse([0.0, 0.0, 2.0], 0.0, 0.6, 0.03)
    >>> s, miss = impulse_magnitude([0.0, 0.0, 2.0], b, 0.0, 0.6, bracket=(0.0, 0.1))
    >>> round(s, 12), miss < 1e-12
    (0.03, True)
    >>> impulse_magnitude([0.0, 0.0, 2.0], b, 0.0, 0.6, bracket=(0.1, 0.0))
    Traceback (most recent call last):
    ...
    ValueError: bracket must be (low, high) with low < high; got (0.1, 0.0)
    """
    low, high = (float(x) for x in finite("bracket", bracket))
    if not low < high:
        raise ValueError(f"bracket must be (low, high) with low < high; got {tuple(bracket)}")
    a = np.asarray(point_a, dtype=float)
    b = np.asarray(point_b, dtype=float)
    if a.shape != (3,) or b.shape != (3,):
        raise ValueError(f"point_a and point_b must have shape (3,); got {a.shape}, {b.shape}")

    def path(s):
        return apply_impulse(a, delta, psi, s, mu)

    chord = path(high) - path(low)
    chord = chord / np.linalg.norm(chord)
    s = brentq(lambda x: float((path(x) - b) @ chord), low, high, xtol=1e-300, rtol=1e-15)
    return float(s), float(np.linalg.norm(path(s) - b))
