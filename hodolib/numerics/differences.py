"""Finite differences, Richardson extrapolation and observed orders of convergence.

These are the reference numerics behind the book's checks of a closed form against a
computed orbit: a rate compared with a finite difference of the orbit itself, an error
split into its parts of each order in a small parameter (a separation, a step, an impulse),
and the order at which an error falls as that parameter is reduced.
"""

import numpy as np

from hodolib.twobody.validation import finite, positive

__all__ = [
    "central_difference",
    "observed_order",
    "order_part",
    "richardson_weights",
    "stencil_derivative",
    "stencil_points",
]

# Fourth-order central stencils on the offsets -2h, -h, 0, h, 2h.
_STENCILS = {
    1: (np.array([1.0, -8.0, 0.0, 8.0, -1.0]) / 12.0, 1),
    2: (np.array([-1.0, 16.0, -30.0, 16.0, -1.0]) / 12.0, 2),
}


def central_difference(f, x, h, *, derivative=1):
    """Fourth-order central difference of ``f`` at ``x``.

    The truncation error is ``O(h**4)``: ``-h**4 f^(5) / 30`` for the first derivative and
    ``-h**4 f^(6) / 90`` for the second. The rounding error is about ``eps |f| / h`` and
    ``eps |f| / h**2``, so a step near ``eps**(1/5)`` (first) or ``eps**(1/6)`` (second)
    times the scale of ``x`` balances the two.

    Parameters
    ----------
    f : callable
        Vectorised function of an array of points; its value may carry trailing axes.
    x : array_like
        Points at which to differentiate.
    h : float
        Step, > 0.
    derivative : {1, 2}
        Which derivative.

    Returns
    -------
    ndarray
        The derivative at ``x``, the shape of ``f(x)``.

    Examples
    --------
    >>> x = np.array([0.0, 0.5, 1.0])
    >>> bool(np.allclose(central_difference(np.sin, x, 1e-3), np.cos(x), atol=1e-12))
    True
    >>> bool(np.allclose(central_difference(np.sin, x, 1e-2, derivative=2), -np.sin(x),
    ...                  atol=1e-9))
    True
    >>> central_difference(np.sin, x, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: h must lie in (0, inf]; got 0.0
    """
    if derivative not in _STENCILS:
        raise ValueError(f"derivative must be 1 or 2; got {derivative!r}")
    x = finite("x", x)
    h = float(positive("h", h))
    weights, power = _STENCILS[derivative]
    total = 0.0
    for k, w in zip(range(-2, 3), weights, strict=True):
        if w:
            total = total + w * np.asarray(f(x + k * h))
    return total / h**power


def stencil_points(x, h):
    """The points of :func:`central_difference`'s stencils: ``x + k h``, k = -2 ... 2.

    For a function that is costly to call but cheap to evaluate at many points at once (an
    integration sampled at every stencil point in one run): evaluate it on these points,
    adjust the samples if need be (an angle unwrapped next to its central value), and
    difference them with :func:`stencil_derivative`.

    Parameters
    ----------
    x : array_like
        Points at which to differentiate.
    h : float
        Step, > 0.

    Returns
    -------
    ndarray
        Shape ``(5,) + x.shape``.

    Examples
    --------
    >>> stencil_points([0.0, 1.0], 0.5)
    array([[-1. ,  0. ],
           [-0.5,  0.5],
           [ 0. ,  1. ],
           [ 0.5,  1.5],
           [ 1. ,  2. ]])
    """
    x = finite("x", x)
    h = float(positive("h", h))
    return np.stack([x + k * h for k in range(-2, 3)])


def stencil_derivative(samples, h, *, derivative=1):
    """Fourth-order central difference from the samples on :func:`stencil_points`.

    Parameters
    ----------
    samples : array_like
        Shape ``(5, ...)``: the function at ``x - 2h, x - h, x, x + h, x + 2h``.
    h : float
        Step, > 0.
    derivative : {1, 2}
        Which derivative.

    Returns
    -------
    ndarray
        Shape ``samples.shape[1:]``; the truncation error is that of
        :func:`central_difference`.

    Examples
    --------
    >>> x = np.array([0.0, 0.5])
    >>> d = stencil_derivative(np.sin(stencil_points(x, 1e-3)), 1e-3)
    >>> bool(np.allclose(d, np.cos(x), atol=1e-12))
    True
    >>> stencil_derivative(np.zeros((4, 2)), 1e-3)
    Traceback (most recent call last):
    ...
    ValueError: samples must have 5 rows, one per stencil point; got shape (4, 2)
    """
    if derivative not in _STENCILS:
        raise ValueError(f"derivative must be 1 or 2; got {derivative!r}")
    samples = finite("samples", samples)
    if samples.shape[:1] != (5,):
        raise ValueError(
            f"samples must have 5 rows, one per stencil point; got shape {samples.shape}"
        )
    h = float(positive("h", h))
    weights, power = _STENCILS[derivative]
    return np.tensordot(weights, samples, axes=(0, 0)) / h**power


def richardson_weights(scales, orders):
    """Weights that extract each power of a small parameter from values at several scales.

    For values ``E(s_i) = sum_k C_k (s_i / s_0)**p_k`` at the scales ``s_i``, the weights
    ``W`` (one row per power) give ``C_k = W[k] @ E``. With as many scales as powers, what
    is not among the powers leaks in at the size of the next power.

    Parameters
    ----------
    scales : array_like
        The small parameter at each evaluation, distinct and positive; the first is the
        reference scale.
    orders : array_like
        The powers ``p_k`` assumed present, as many as ``scales``.

    Returns
    -------
    ndarray
        Shape ``(len(orders), len(scales))``.

    Examples
    --------
    Errors ``3 d + 5 d**2 + 7 d**3`` at ``d = 1e-3, 5e-4, 2.5e-4``, in units of ``d = 1e-3``:

    >>> d = np.array([1e-3, 5e-4, 2.5e-4])
    >>> w = richardson_weights(d, [1, 2, 3])
    >>> errors = 3 * d + 5 * d**2 + 7 * d**3
    >>> np.round(w @ errors / np.array([1e-3, 1e-6, 1e-9]), 9)
    array([3., 5., 7.])
    """
    scales = positive("scales", scales)
    orders = finite("orders", orders)
    if scales.ndim != 1 or scales.shape != orders.shape:
        raise ValueError(
            "scales and orders must be 1-D and of one length; got shapes "
            f"{scales.shape} and {orders.shape}"
        )
    if len(np.unique(scales)) != scales.size or len(np.unique(orders)) != orders.size:
        raise ValueError(f"scales and orders must be distinct; got {scales} and {orders}")
    ratios = scales / scales[0]
    return np.linalg.inv(ratios[:, None] ** orders[None, :])


def order_part(values, scales, orders=(1, 2, 3), *, part=1):
    """The part of ``values`` of one power of the scale, at the first (largest) scale.

    Parameters
    ----------
    values : array_like
        Shape ``(len(scales), ...)``: a quantity computed at each scale.
    scales, orders : array_like
        See :func:`richardson_weights`.
    part : float
        The power whose part is wanted; one of ``orders``.

    Returns
    -------
    ndarray
        ``C_part * (s_0 / s_0)**part``: the part at the first scale, shape ``values[0]``.

    Examples
    --------
    An error with no first-order part has none extracted:

    >>> d = np.array([1e-3, 5e-4, 2.5e-4])
    >>> errors = np.stack([4 * d**2 - d**3, 2 * d**2], axis=1)
    >>> bool(np.allclose(order_part(errors, d), 0.0, atol=1e-18))
    True
    """
    orders = list(np.atleast_1d(orders))
    if part not in orders:
        raise ValueError(f"part must be one of the orders {orders}; got {part!r}")
    values = finite("values", values)
    if values.shape[:1] != (len(orders),):
        raise ValueError(
            f"values must have one row per scale ({len(orders)}); got shape {values.shape}"
        )
    weights = richardson_weights(scales, orders)[orders.index(part)]
    return np.tensordot(weights, values, axes=1)


def observed_order(errors, scales):
    """Observed orders of convergence between successive scales.

    ``p_i = log(E_i / E_{i+1}) / log(s_i / s_{i+1})`` for errors ``E_i`` at scales ``s_i``.

    Parameters
    ----------
    errors : array_like
        Shape ``(len(scales), ...)``, positive (an error magnitude per scale).
    scales : array_like
        The step, separation or impulse at each row, positive and distinct.

    Returns
    -------
    ndarray
        Shape ``(len(scales) - 1, ...)``.

    Examples
    --------
    >>> h = np.array([1e-2, 5e-3, 2.5e-3])
    >>> np.round(observed_order(2 * h**2 + h**3, h), 3)
    array([2.004, 2.002])
    >>> observed_order([1.0, 0.0], [1.0, 0.5])
    Traceback (most recent call last):
    ...
    ValueError: errors must lie in (0, inf]; got 0.0
    """
    errors = positive("errors", errors)
    scales = positive("scales", scales)
    if scales.ndim != 1 or errors.shape[:1] != scales.shape or scales.size < 2:
        raise ValueError(
            "errors must have one row per scale, and there must be two scales or more; got "
            f"shapes {errors.shape} and {scales.shape}"
        )
    ratio = np.log(scales[:-1] / scales[1:]).reshape((-1,) + (1,) * (errors.ndim - 1))
    return np.log(errors[:-1] / errors[1:]) / ratio
