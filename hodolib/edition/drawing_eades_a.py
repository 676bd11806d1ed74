"""Drawing primitives for the figures of Eades's appendices A and B.

A three-dimensional scene (a target's orbit, its turning frame, an interceptor) is drawn
on ordinary two-dimensional axes as an orthographic projection, so that its labels,
extents and aspect are those the renderer measures (three-dimensional axes keep hidden
tick labels and place their texts only when drawn).
"""

import numpy as np

__all__ = ["orthographic"]


def orthographic(points, elev, azim):
    """Orthographic projection of points in space onto the screen of a viewer.

    The viewer looks at the origin from the direction of elevation ``elev`` and azimuth
    ``azim`` (degrees, as matplotlib's ``view_init``); the screen's horizontal axis is
    ``(-sin azim, cos azim, 0)`` and its vertical axis is the projection of ``z``.

    Parameters
    ----------
    points : array_like, shape (..., 3)
        Points (or vectors: the projection is linear) in space.
    elev, azim : float
        Elevation above the xy plane and azimuth from the x axis, degrees; ``elev``
        within [-90, 90].

    Returns
    -------
    ndarray, shape (..., 2)
        Screen coordinates, in the units of ``points``.

    Raises
    ------
    ValueError
        If the points are not 3-vectors or ``elev`` is outside [-90, 90].

    Examples
    --------
    Seen from above, the projection keeps x and y turned by the azimuth:

    >>> orthographic([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]], 90.0, -90.0).round(12) + 0.0
    array([[1., 0.],
           [0., 0.]])
    >>> orthographic([0.0, 0.0, 1.0], 0.0, 30.0)
    array([0., 1.])
    >>> orthographic([1.0, 2.0], 0.0, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: points must have shape (..., 3); got (2,)
    """
    points = np.asarray(points, dtype=float)
    if points.ndim < 1 or points.shape[-1] != 3:
        raise ValueError(f"points must have shape (..., 3); got {points.shape}")
    if not -90.0 <= elev <= 90.0:
        raise ValueError(f"elev must be within [-90, 90] degrees; got {elev}")
    e, a = np.radians(elev), np.radians(azim)
    horizontal = np.array([-np.sin(a), np.cos(a), 0.0])
    vertical = np.array([-np.sin(e) * np.cos(a), -np.sin(e) * np.sin(a), np.cos(e)])
    return np.stack([points @ horizontal, points @ vertical], axis=-1)
