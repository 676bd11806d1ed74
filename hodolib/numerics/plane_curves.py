"""Differential geometry of plane curves: arc length, tangent angle, curvature, Frenet frame,
and the derived curves of a curve: its involute, its pedal and its inverse in a circle.

A plane curve ``q(t)`` is given either by its derivatives in a parameter (``q'``, ``q''``,
from a closed form) or by samples (:func:`sampled_derivatives` then estimates them). The
geometry does not depend on the parameter: the unit tangent ``T = q' / |q'|``, the normal
``N`` (``T`` turned by +90 degrees), the signed curvature ``kappa = (q' x q'') / |q'|**3``
(positive where the curve turns to the left, ``dT/ds = kappa N``), the tangent angle
``tau`` (``d tau / ds = kappa``) and the osculating circle, of radius ``1 / |kappa|`` about
``q + N / kappa``. The involute ``q - s T`` is the path of the end of a taut cord
unwound from the curve (``s`` the arc length from where the cord leaves it); the pedal
with respect to a point is the locus of the feet of the perpendiculars from the point to
the tangents; the inverse in a circle of radius ``k`` maps ``q`` to ``k**2 q / |q|**2``.

Vectors have their two components on the last axis; every function is vectorised over
the leading axes.
"""

import numpy as np

from hodolib.twobody.validation import finite, positive, vectors

__all__ = [
    "arc_length",
    "circle_points",
    "curvature",
    "frenet_frame",
    "involute",
    "invert_in_circle",
    "osculating_circle",
    "parametric_arc_length",
    "pedal",
    "sampled_derivatives",
    "tangent_angle",
]


def _cross(a, b):
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def _speed(name, d1):
    d1 = vectors(name, d1, dims=(2,))
    speed = np.hypot(d1[..., 0], d1[..., 1])
    if (speed == 0).any():
        raise ValueError(f"{name} must not vanish (a singular point has no tangent); got 0")
    return d1, speed


def tangent_angle(d1, *, unwrap=False):
    """Angle of the tangent ``q'`` from the first axis, ``atan2(y', x')``.

    Parameters
    ----------
    d1 : array_like
        First derivative ``q'``, shape ``(..., 2)``, nonzero.
    unwrap : bool
        Make the angle continuous along the first axis (for samples of one curve).

    Returns
    -------
    ndarray
        Shape ``d1.shape[:-1]``.

    Examples
    --------
    >>> tangent_angle([[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]], unwrap=True)
    array([0.        , 1.57079633, 3.14159265, 4.71238898])
    >>> tangent_angle([0.0, 0.0])
    Traceback (most recent call last):
    ...
    ValueError: d1 must not vanish (a singular point has no tangent); got 0
    """
    d1, _ = _speed("d1", d1)
    angle = np.arctan2(d1[..., 1], d1[..., 0])
    return np.unwrap(angle, axis=0) if unwrap else angle


def curvature(d1, d2):
    """Signed curvature ``kappa = (q' x q'') / |q'|**3`` of a plane curve.

    Positive where the curve turns counterclockwise; independent of the parameter.

    Parameters
    ----------
    d1, d2 : array_like
        First and second derivatives ``q'``, ``q''`` in any parameter, shape ``(..., 2)``,
        broadcast together; ``q'`` nonzero.

    Returns
    -------
    ndarray

    Examples
    --------
    The circle of radius 2, counterclockwise and clockwise:

    >>> t = np.array([0.0, 1.0])
    >>> d1 = np.stack([-2 * np.sin(t), 2 * np.cos(t)], -1)
    >>> d2 = np.stack([-2 * np.cos(t), -2 * np.sin(t)], -1)
    >>> curvature(d1, d2), curvature(-d1, d2)
    (array([0.5, 0.5]), array([-0.5, -0.5]))
    """
    d1, speed = _speed("d1", d1)
    d2 = vectors("d2", d2, dims=(2,))
    return _cross(d1, d2) / speed**3


def frenet_frame(d1):
    """The Frenet frame of a plane curve: unit tangent ``T`` and normal ``N``.

    ``N`` is ``T`` turned by +90 degrees, so that ``dT/ds = kappa N`` with the signed
    curvature of :func:`curvature`.

    Returns
    -------
    T, N : ndarray
        Each of shape ``(..., 2)``.

    Examples
    --------
    >>> T, N = frenet_frame([3.0, 4.0])
    >>> T, N
    (array([0.6, 0.8]), array([-0.8,  0.6]))
    """
    d1, speed = _speed("d1", d1)
    T = d1 / speed[..., None]
    return T, np.stack([-T[..., 1], T[..., 0]], axis=-1)


def circle_points(centre, radius, n=361):
    """Points of a circle, counter-clockwise from the +x side, the first repeated at the end.

    Parameters
    ----------
    centre : array_like, shape (2,)
    radius : float
        > 0.
    n : int
        Number of points, >= 3 (the last is the first again, so that a plot closes).

    Returns
    -------
    ndarray, shape (n, 2)

    Examples
    --------
    >>> circle_points([1.0, 0.0], 2.0, n=5).round(12) + 0.0
    array([[ 3.,  0.],
           [ 1.,  2.],
           [-1.,  0.],
           [ 1., -2.],
           [ 3.,  0.]])
    >>> circle_points([0.0, 0.0], -1.0)
    Traceback (most recent call last):
    ...
    ValueError: radius must lie in (0, inf]; got -1.0
    """
    centre = vectors("centre", centre)
    positive("radius", radius)
    if int(n) != n or n < 3:
        raise ValueError(f"n must be an integer >= 3; got {n!r}")
    a = np.linspace(0.0, 2 * np.pi, int(n))
    return centre + radius * np.stack([np.cos(a), np.sin(a)], -1)


def osculating_circle(q, d1, d2):
    """Centre and radius of the osculating circle, ``q + N / kappa`` and ``1 / |kappa|``.

    Parameters
    ----------
    q, d1, d2 : array_like
        Point and derivatives, shape ``(..., 2)``; the curvature must not vanish (an
        inflection point has a line, not a circle).

    Returns
    -------
    centre : ndarray
        Shape ``(..., 2)``.
    radius : ndarray

    Examples
    --------
    The parabola ``y = x**2`` at its vertex osculates the circle of radius 1/2 about
    (0, 1/2):

    >>> osculating_circle([0.0, 0.0], [1.0, 0.0], [0.0, 2.0])
    (array([0. , 0.5]), array(0.5))
    >>> osculating_circle([0.0, 0.0], [1.0, 0.0], [1.0, 0.0])
    Traceback (most recent call last):
    ...
    ValueError: the curvature must not vanish (an inflection or straight point has no osculating circle); got 0.0
    """  # noqa: E501
    q = vectors("q", q, dims=(2,))
    kappa = curvature(d1, d2)
    flat = kappa == 0
    if flat.any():
        raise ValueError(
            "the curvature must not vanish (an inflection or straight point has no "
            f"osculating circle); got {float(kappa[flat].ravel()[0])!r}"
        )
    _, N = frenet_frame(d1)
    return q + N / kappa[..., None], np.asarray(1.0 / np.abs(kappa))


def arc_length(points):
    """Cumulative chord length along a sampled curve, from its first point.

    The polyline length: for a smooth curve sampled with spacing ``h`` it falls short of
    the arc length by ``O(h**2)`` per unit length (``kappa**2 h**2 / 24``).

    Parameters
    ----------
    points : array_like
        Shape ``(n, 2)``, ``n >= 1``.

    Returns
    -------
    ndarray
        Shape ``(n,)``, starting at 0.

    Examples
    --------
    >>> arc_length([[0.0, 0.0], [3.0, 4.0], [3.0, 5.0]])
    array([0., 5., 6.])
    """
    points = vectors("points", points, dims=(2,))
    if points.ndim != 2 or len(points) < 1:
        raise ValueError(f"points must have shape (n, 2) with n >= 1; got {points.shape}")
    steps = np.hypot(*np.diff(points, axis=0).T)
    return np.concatenate([[0.0], np.cumsum(steps)])


def parametric_arc_length(d1, t):
    """Cumulative arc length ``s(t) = integral |q'| dt`` from the first parameter value.

    Simpson's cumulative rule (:func:`scipy.integrate.cumulative_simpson`), error
    ``O(h**4)`` for a smooth speed.

    Parameters
    ----------
    d1 : array_like
        ``q'`` at the parameters ``t``, shape ``(n, 2)``.
    t : array_like
        Increasing parameters, shape ``(n,)``, ``n >= 3``.

    Returns
    -------
    ndarray
        Shape ``(n,)``, starting at 0.

    Examples
    --------
    A quarter of the unit circle:

    >>> t = np.linspace(0.0, np.pi / 2, 41)
    >>> s = parametric_arc_length(np.stack([-np.sin(t), np.cos(t)], -1), t)
    >>> round(float(s[-1]), 9)
    1.570796327
    """
    from scipy.integrate import cumulative_simpson

    d1 = vectors("d1", d1, dims=(2,))
    t = finite("t", t)
    if t.ndim != 1 or len(t) < 3 or d1.shape != (len(t), 2):
        raise ValueError(
            f"t must have shape (n,) with n >= 3 and d1 shape (n, 2); got {t.shape}, {d1.shape}"
        )
    if (np.diff(t) <= 0).any():
        raise ValueError("t must be strictly increasing")
    speed = np.hypot(d1[:, 0], d1[:, 1])
    return cumulative_simpson(speed, x=t, initial=0.0)


def sampled_derivatives(points, t):
    """First and second derivatives of a sampled curve in its parameter.

    Second-order finite differences on the (possibly uneven) samples
    (:func:`numpy.gradient` with second-order ends); error ``O(h**2)``. For a curve
    known as a function, :func:`hodolib.numerics.differences.central_difference` is more
    accurate.

    Parameters
    ----------
    points : array_like
        Shape ``(n, 2)``, ``n >= 3``.
    t : array_like
        Increasing parameters, shape ``(n,)``.

    Returns
    -------
    d1, d2 : ndarray
        Each of shape ``(n, 2)``.

    Examples
    --------
    >>> t = np.linspace(0.0, 1.0, 5)
    >>> d1, d2 = sampled_derivatives(np.stack([t, t**2], -1), t)
    >>> d1[:, 1].round(12), d2[:, 1].round(12)
    (array([0. , 0.5, 1. , 1.5, 2. ]), array([2., 2., 2., 2., 2.]))
    """
    points = vectors("points", points, dims=(2,))
    t = finite("t", t)
    if points.ndim != 2 or t.shape != (len(points),) or len(t) < 3:
        raise ValueError(
            f"points must have shape (n, 2) and t shape (n,), n >= 3; got {points.shape}, {t.shape}"
        )
    if (np.diff(t) <= 0).any():
        raise ValueError("t must be strictly increasing")
    d1 = np.gradient(points, t, axis=0, edge_order=2)
    d2 = np.gradient(d1, t, axis=0, edge_order=2)
    return d1, d2


def involute(q, d1, t):
    """Involute of a curve: the end of a taut cord unwound from it, ``q - s T``.

    ``z_I = z_B - s_B dz_B/ds_B`` (Altman's eq. 5-70B): the cord leaves the curve at the
    first sample ``t[0]`` (the point of initiation); at the tangency point ``q(t)`` its free
    length is the arc length ``s`` from there (:func:`parametric_arc_length`), laid back
    along the unit tangent ``T = q' / |q'|``.

    Parameters
    ----------
    q, d1 : array_like
        The curve and its derivative ``q'`` at the parameters ``t``, shape ``(n, 2)``.
    t : array_like
        Increasing parameters, shape ``(n,)``, ``n >= 3``.

    Returns
    -------
    ndarray
        Shape ``(n, 2)``; the first point is ``q[0]``.

    Examples
    --------
    The involute of the unit circle is ``(cos t + t sin t, sin t - t cos t)``:

    >>> t = np.linspace(0.0, np.pi, 201)
    >>> q = np.stack([np.cos(t), np.sin(t)], -1)
    >>> z = involute(q, np.stack([-np.sin(t), np.cos(t)], -1), t)
    >>> exact = np.stack([np.cos(t) + t * np.sin(t), np.sin(t) - t * np.cos(t)], -1)
    >>> bool(np.max(np.abs(z - exact)) < 1e-8)
    True
    """
    q = vectors("q", q, dims=(2,))
    d1, speed = _speed("d1", d1)
    if q.shape != d1.shape:
        raise ValueError(f"q and d1 must have one shape; got {q.shape}, {d1.shape}")
    s = parametric_arc_length(d1, t)
    return q - s[:, None] * d1 / speed[:, None]


def pedal(q, d1, point=(0.0, 0.0)):
    """Pedal of a curve: the foot of the perpendicular from ``point`` to each tangent.

    ``point + (q - point) - ((q - point) . T) T`` with ``T = q' / |q'|``.

    Parameters
    ----------
    q, d1 : array_like
        Points of the curve and its derivatives, shape ``(..., 2)``.
    point : array_like, optional
        The pedal point, shape ``(2,)``.

    Returns
    -------
    ndarray
        Shape ``q.shape``.

    Examples
    --------
    The pedal of the unit circle about (0, -0.5): at the top of the circle the foot is the
    point of contact, on the vertical tangent x = 1 it is level with the pedal point:

    >>> pedal([[0.0, 1.0]], [[-1.0, 0.0]], point=(0.0, -0.5))
    array([[0., 1.]])
    >>> pedal([[1.0, 0.0]], [[0.0, 1.0]], point=(0.0, -0.5))
    array([[ 1. , -0.5]])
    """
    q = vectors("q", q, dims=(2,))
    d1, speed = _speed("d1", d1)
    point = vectors("point", point, dims=(2,))
    unit = d1 / speed[..., None]
    rel = q - point
    along = np.sum(rel * unit, axis=-1)
    return q - along[..., None] * unit


def invert_in_circle(points, radius, centre=(0.0, 0.0)):
    """Geometric inversion in the circle of ``radius`` about ``centre``.

    ``c + radius**2 (p - c) / |p - c|**2``: the image lies on the ray from the centre
    through the point, at the distance ``radius**2 / |p - c|``.

    Parameters
    ----------
    points : array_like
        Shape ``(..., 2)``, none at the centre.
    radius : float
        Radius of the circle of inversion, > 0.
    centre : array_like, optional
        Shape ``(2,)``.

    Returns
    -------
    ndarray
        Shape ``points.shape``.

    Examples
    --------
    >>> invert_in_circle([[2.0, 0.0], [0.0, 0.5]], 1.0)
    array([[0.5, 0. ],
           [0. , 2. ]])
    >>> invert_in_circle([[0.0, 0.0]], 1.0)
    Traceback (most recent call last):
    ...
    ValueError: points must not lie at the centre of inversion; got [0. 0.]
    """
    points = vectors("points", points, dims=(2,))
    radius = positive("radius", radius)
    centre = vectors("centre", centre, dims=(2,))
    rel = points - centre
    d2 = np.sum(rel * rel, axis=-1)
    if (d2 == 0).any():
        raise ValueError(
            f"points must not lie at the centre of inversion; got {points[d2 == 0][0]}"
        )
    return centre + radius**2 * rel / d2[..., None]
