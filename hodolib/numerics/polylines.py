"""Plane polylines: where a sampled path meets itself, and the area a closed one bounds.

A path sampled finely enough crosses itself where its polyline does. The test is
geometric and shares nothing with the formulas that classify a path (a looped, cusped or
wave-like trochoid, say), so it can decide between them. The area of a sampled closed
region (:func:`polygon_area`, the shoelace formula) is likewise a measurement that shares
nothing with a closed-form area.
"""

import numpy as np

from hodolib.twobody.validation import finite, vectors

__all__ = ["polygon_area", "self_crossings"]


def _cross(a, b):
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def self_crossings(path):
    """Number of crossings between non-adjacent segments of a plane polyline.

    Two segments ``p_i -> p_(i+1)`` and ``p_j -> p_(j+1)`` (``j >= i + 2``) cross when each
    meets the other strictly inside: ``p_i + s d_i = p_j + u d_j`` with ``0 < s, u < 1``.
    Adjacent segments share a vertex and are not counted; segments that only touch at an
    end, or are parallel, are not crossings.

    Parameters
    ----------
    path : array_like
        Vertices, shape ``(n, 2)``, ``n >= 2``.

    Returns
    -------
    int
        The number of crossing pairs (a loop of the path gives one).

    Examples
    --------
    A figure eight crosses itself once, a circle not at all:

    >>> t = np.linspace(0.0, 2 * np.pi, 200)
    >>> self_crossings(np.stack([np.cos(t), np.sin(t) * np.cos(t)], axis=-1))
    1
    >>> self_crossings(np.stack([np.cos(t), np.sin(t)], axis=-1)[:-1])
    0
    >>> self_crossings(np.zeros((4, 3)))
    Traceback (most recent call last):
    ...
    ValueError: path must have shape (..., 2); got shape (4, 3)
    """
    path = vectors("path", path, dims=(2,))
    if path.ndim != 2 or len(path) < 2:
        raise ValueError(f"path must have shape (n, 2) with n >= 2; got shape {path.shape}")
    p, d = path[:-1], np.diff(path, axis=0)
    start = p[None, :] - p[:, None]  # start[i, j] = p_j - p_i
    denom = _cross(d[:, None], d[None, :])
    with np.errstate(divide="ignore", invalid="ignore"):
        s = _cross(start, d[None, :]) / denom
        u = _cross(start, d[:, None]) / denom
    hit = (s > 0) & (s < 1) & (u > 0) & (u < 1)
    return int(np.count_nonzero(np.triu(hit, k=2)))


def polygon_area(points):
    """The signed area of a closed polygon (the shoelace formula).

    Parameters
    ----------
    points : array_like
        Shape ``(..., n, 2)``, the vertices in order (the last joined to the first), n >= 3.

    Returns
    -------
    ndarray or float
        Positive for counterclockwise vertices.

    Examples
    --------
    >>> polygon_area([[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]])
    2.0
    >>> polygon_area([[0.0, 0.0], [1.0, 1.0]])
    Traceback (most recent call last):
    ...
    ValueError: points must have shape (..., n, 2) with n >= 3; got (2, 2)
    """
    p = finite("points", points)
    if p.ndim < 2 or p.shape[-1] != 2 or p.shape[-2] < 3:
        raise ValueError(f"points must have shape (..., n, 2) with n >= 3; got {p.shape}")
    x, y = p[..., 0], p[..., 1]
    area = 0.5 * np.sum(x * np.roll(y, -1, axis=-1) - np.roll(x, -1, axis=-1) * y, axis=-1)
    return float(area) if np.ndim(area) == 0 else area
