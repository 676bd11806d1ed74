"""The physical orbits behind the configuration space: the references of its checks.

:mod:`hodolib.busemann.configuration_space` decides questions about orbits (do two meet,
is one inside the other, which orbit passes through a state) from their points
``(f_x, f_y, ℓ)``. The functions here answer the same questions from the curves in the
physical plane and from trajectories, sharing none of its algebra:

- :func:`planar_state` -- a state on an orbit given by its elements, and :func:`rotate`;
- :func:`orbit_elements` -- the elements ``(p, e, ω)`` of a planar state;
- :func:`flight_path_angle` and :func:`angle_at_vacant_focus` -- the angles of Culp's
  notation measured on the vectors themselves (no conic);
- :func:`implicit_function` and :func:`implicit_extremes` -- one orbit's implicit function
  ``g(x) = r (1 + e cos(θ - ω)) - p`` (negative inside it) along another: the curves meet
  exactly when it takes both signs;
- :func:`fitted_focus` -- the vacant focus and major axis fitted to points of a
  trajectory by the focal property ``|x| + |x - f| = ℓ``.

Canonical units, ``mu = 1``.
"""

import numpy as np

from hodolib.twobody import conics
from hodolib.twobody.validation import finite, vectors

__all__ = [
    "angle_at_vacant_focus",
    "fitted_focus",
    "flight_path_angle",
    "implicit_extremes",
    "implicit_function",
    "orbit_elements",
    "planar_state",
    "rotate",
]

_GOLDEN = (np.sqrt(5.0) - 1.0) / 2.0


def planar_state(p, e, argp, nu, mu=1.0):
    """Position and velocity in the orbital plane at true anomaly ν.

    Parameters
    ----------
    p, e, argp, nu : array_like
        Semi-latus rectum, eccentricity, argument of periapsis and true anomaly (radians).
    mu : array_like, optional
        Gravitational parameter.

    Returns
    -------
    r, v : ndarray, shape (..., 2)

    Examples
    --------
    >>> r, v = planar_state(1.0, 0.0, np.pi / 2, 0.0)
    >>> r.round(12) + 0.0, v.round(12) + 0.0
    (array([0., 1.]), array([-1.,  0.]))
    """
    r, v = conics.elements_to_state(p, e, 0.0, 0.0, argp, nu, mu)
    return r[..., :2], v[..., :2]


def rotate(x, angle):
    """Planar vectors turned counterclockwise by ``angle`` (radians).

    Parameters
    ----------
    x : array_like, shape (..., 2)
    angle : array_like
        Broadcast against ``x.shape[:-1]``.

    Returns
    -------
    ndarray, shape (..., 2)

    Examples
    --------
    >>> rotate([1.0, 0.0], np.pi / 2).round(12) + 0.0
    array([0., 1.])
    """
    x = vectors("x", x, dims=(2,))
    angle = finite("angle", angle)
    cos, sin = np.cos(angle), np.sin(angle)
    return np.stack([cos * x[..., 0] - sin * x[..., 1], sin * x[..., 0] + cos * x[..., 1]], -1)


def orbit_elements(r, v, mu=1.0):
    """The elements ``(p, e, ω)`` of planar states, stacked on the last axis.

    Examples
    --------
    >>> orbit_elements([1.0, 0.0], [0.0, 1.2]).round(12)
    array([1.44, 0.44, 0.  ])
    """
    el = conics.state_to_elements(r, v, mu)
    return np.stack(np.broadcast_arrays(el.p, el.e, el.argp), axis=-1)


def flight_path_angle(r, v):
    """The flight-path angle γ of counterclockwise planar states, from the vectors.

    ``atan2(r · v, r × v)``: the angle of the velocity above the local horizontal.

    Examples
    --------
    >>> round(float(flight_path_angle([1.0, 0.0], [1.0, 1.0])), 12)
    0.785398163397
    """
    r, v = vectors("r", r, dims=(2,)), vectors("v", v, dims=(2,))
    return np.arctan2(np.sum(r * v, axis=-1), r[..., 0] * v[..., 1] - r[..., 1] * v[..., 0])[()]


def angle_at_vacant_focus(focus, r):
    """Culp's δ measured in the triangle O F P: the angle at F from F->O to F->P.

    Counterclockwise, in [0, 2π); O is the origin, F the vacant focus, P the position.

    Examples
    --------
    The vacant focus of the ellipse ℓ = 2, e = 0.5 is at (-1, 0); at the end of the minor
    axis, (-0.5, 0.866), the angle at F is arccos(e) = 60°:

    >>> float(np.degrees(angle_at_vacant_focus([-1.0, 0.0], [-0.5, np.sqrt(0.75)])).round(9))
    60.0
    """
    focus, r = vectors("focus", focus, dims=(2,)), vectors("r", r, dims=(2,))
    fo, fp = -focus, r - focus
    cross = fo[..., 0] * fp[..., 1] - fo[..., 1] * fp[..., 0]
    return np.mod(np.arctan2(cross, np.sum(fo * fp, axis=-1)), 2 * np.pi)[()]


def _elements(name, elements):
    el = vectors(name, elements, dims=(3,))
    return el[..., 0:1], el[..., 1:2], el[..., 2:3]


def implicit_function(curve, other, theta):
    """The implicit function of the orbit ``other`` along the orbit ``curve``.

    ``g = r (1 + e' cos(θ - ω')) - p'`` at the point of ``curve`` at polar angle θ (from
    its polar equation, :func:`hodolib.twobody.conics.radius`): negative inside
    ``other``, zero on it, positive outside.

    Parameters
    ----------
    curve, other : array_like, shape (..., 3)
        The two orbits as ``(p, e, ω)``.
    theta : array_like, shape (..., k)
        Polar angles of the points of ``curve``.

    Returns
    -------
    ndarray, shape (..., k)

    Examples
    --------
    The points of the unit circle lie inside the circle of radius 2:

    >>> implicit_function([1.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 1.0])
    array([-1., -1.])
    """
    pa, ea, wa = _elements("curve", curve)
    pb, eb, wb = _elements("other", other)
    theta = finite("theta", theta)
    return conics.radius(pa, ea, theta - wa) * (1 + eb * np.cos(theta - wb)) - pb


def implicit_extremes(curve, other, *, n=2048, iterations=60):
    """Least and greatest of the implicit function of ``other`` along ``curve``.

    ``n`` samples of :func:`implicit_function`, each extreme then refined by
    golden-section search over the two sample intervals around it (``iterations`` steps,
    to ``4π/n · 0.618^iterations`` rad, 1e-15 at the defaults). The curves meet exactly
    when the least is ``<= 0`` and the greatest ``>= 0``.

    Parameters
    ----------
    curve, other : array_like, shape (m, 3)
        Pairs of orbits as ``(p, e, ω)``.
    n, iterations : int, optional

    Returns
    -------
    low, high : ndarray, shape (m,)

    Examples
    --------
    A circle of radius 1 and an ellipse from radius 0.5 to 1.5 cross:

    >>> low, high = implicit_extremes([[1.0, 0.0, 0.0]], [[0.75, 0.5, 0.0]])
    >>> low.round(9), high.round(9)
    (array([-0.25]), array([0.75]))
    """
    curve = vectors("curve", curve, dims=(3,))
    other = vectors("other", other, dims=(3,))

    def g(theta):
        return implicit_function(curve, other, theta)

    theta = np.linspace(0, 2 * np.pi, int(n), endpoint=False)[None, :]
    values = g(theta)
    extremes = []
    for sign in (1.0, -1.0):
        lo = theta[0, np.argmin(sign * values, axis=1)][:, None] - 2 * np.pi / n
        hi = lo + 4 * np.pi / n
        for _ in range(int(iterations)):
            c, d = hi - _GOLDEN * (hi - lo), lo + _GOLDEN * (hi - lo)
            left = sign * g(c) < sign * g(d)
            hi, lo = np.where(left, d, hi), np.where(left, lo, c)
        best = np.minimum(sign * g((lo + hi) / 2)[:, 0], (sign * values).min(axis=1))
        extremes.append(sign * best)
    return extremes[0], extremes[1]


def fitted_focus(points):
    """Vacant focus and major axis of the ellipse through points, by the focal property.

    ``|x| + |x - f| = ℓ``, squared, is linear in ``(f, ℓ, ℓ² - |f|²)``: the homogeneous
    least-squares solution (the last right singular vector) of those rows, normalised.

    Parameters
    ----------
    points : array_like, shape (n, 2)
        Points of one orbit about O at the origin, n >= 4.

    Returns
    -------
    ndarray, shape (3,)
        ``(f_x, f_y, ℓ)``, the orbit's point of the configuration space.

    Examples
    --------
    >>> t = np.linspace(0, 2 * np.pi, 9)
    >>> ellipse = np.stack([-0.5 + 1.5 * np.cos(t), np.sqrt(2.0) * np.sin(t)], axis=-1)
    >>> fitted_focus(ellipse).round(9) + 0.0
    array([-1.,  0.,  3.])
    """
    x = vectors("points", points, dims=(2,))
    if x.ndim != 2 or len(x) < 4:
        raise ValueError(f"points must have shape (n, 2) with n >= 4; got {x.shape}")
    rows = np.column_stack([-2 * x, 2 * np.linalg.norm(x, axis=1), -np.ones(len(x))])
    w = np.linalg.svd(rows)[2][-1]
    scale = (w[2] ** 2 - w[0] ** 2 - w[1] ** 2) / w[3]
    return w[:3] / scale
