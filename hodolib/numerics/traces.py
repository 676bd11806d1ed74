"""Geometry of a sampled relative-motion trace, measured without the report's formulas.

The linear relative motion of an ejected particle, coasting or under a constant thrust, is
made of a few functions of the target's angle ``phi``: ``1, phi, phi**2, cos phi, sin phi``.
A sampled coordinate is therefore decomposed exactly (to rounding) by least squares on
them: its *secular* part ``c0 + c1 phi + c2 phi**2`` and its *oscillation*
``p cos phi + q sin phi``. The trace of two coordinates without its secular drift is the
ellipse ``centre + M (cos phi, sin phi)``, ``M`` the 2 x 2 matrix of the oscillation
coefficients; its semi-axes are the square roots of the eigenvalues of ``M M^T``.
"""

import numpy as np

from hodolib.twobody.validation import finite

__all__ = ["line_through_origin", "periodic_part", "secular_decomposition", "trace_ellipse"]


def secular_decomposition(phi, values):
    """Least-squares coefficients of ``values`` on ``1, phi, phi**2, cos phi, sin phi``.

    Parameters
    ----------
    phi : array_like
        Sample angles, 1-D, at least 5 distinct values spanning more than a revolution's
        fraction that separates the functions (a revolution or more is well conditioned).
    values : array_like
        Samples, shape ``(len(phi), ...)``.

    Returns
    -------
    ndarray
        ``(c0, c1, c2, p, q)``, shape ``(5,) + values.shape[1:]``.

    Raises
    ------
    ValueError
        For fewer than 5 samples, or values that do not match ``phi``.

    Examples
    --------
    >>> phi = np.linspace(0.0, 2 * np.pi, 9)
    >>> c = secular_decomposition(phi, 1 - 3 * phi + 2 * np.cos(phi) - np.sin(phi))
    >>> np.round(c, 12) + 0.0
    array([ 1., -3.,  0.,  2., -1.])
    >>> secular_decomposition(phi[:4], phi[:4])
    Traceback (most recent call last):
    ...
    ValueError: phi must have at least 5 samples (one per function); got 4
    """
    phi = finite("phi", phi)
    values = finite("values", values)
    if phi.ndim != 1 or phi.size < 5:
        raise ValueError(f"phi must have at least 5 samples (one per function); got {phi.size}")
    if values.shape[:1] != phi.shape:
        raise ValueError(f"values must have shape ({phi.size}, ...); got {values.shape}")
    basis = np.stack([np.ones_like(phi), phi, phi**2, np.cos(phi), np.sin(phi)], axis=-1)
    flat = values.reshape(phi.size, -1)
    coef = np.linalg.lstsq(basis, flat, rcond=None)[0]
    return coef.reshape((5,) + values.shape[1:])


def periodic_part(phi, values):
    """``values`` without their secular terms: ``c0 + p cos phi + q sin phi``.

    The drift ``c1 phi + c2 phi**2`` of :func:`secular_decomposition` is removed, the
    constant kept: what remains of a coordinate of the linear motion traces a fixed curve.

    Examples
    --------
    >>> phi = np.linspace(0.0, 4 * np.pi, 9)
    >>> np.round(periodic_part(phi, 2 + 3 * phi**2 - np.sin(phi)) - (2 - np.sin(phi)), 9) + 0.0
    array([0., 0., 0., 0., 0., 0., 0., 0., 0.])
    """
    phi = finite("phi", phi)
    c = secular_decomposition(phi, values)
    shape = (-1,) + (1,) * (c.ndim - 1)
    return c[0] + c[3] * np.cos(phi).reshape(shape) + c[4] * np.sin(phi).reshape(shape)


def trace_ellipse(phi, u, v):
    """The ellipse traced by ``(u, v)`` once their secular parts are removed.

    Parameters
    ----------
    phi : array_like
        Sample angles (see :func:`secular_decomposition`).
    u, v : array_like
        The two sampled coordinates, shape ``(len(phi),)``.

    Returns
    -------
    dict
        ``centre_u``, ``centre_v`` (the constant terms), ``semi_axis_u``, ``semi_axis_v``
        (amplitudes of the oscillation of each coordinate), ``semi_major``, ``semi_minor``,
        ``axis_ratio`` (major over minor; ``inf`` for a line), ``eccentricity``,
        ``major_axis_angle_deg`` (of the major axis from the u axis, in (-90, 90]), and
        ``drift_u``, ``drift_v`` (the coefficients of ``phi``) and ``acceleration_u``,
        ``acceleration_v`` (twice those of ``phi**2``).

    Examples
    --------
    The trace ``(2 - 2 cos, sin)`` is an ellipse of centre (2, 0), axes 2 and 1:

    >>> phi = np.linspace(0.0, 2 * np.pi, 41)
    >>> e = trace_ellipse(phi, 2 - 2 * np.cos(phi), np.sin(phi))
    >>> [round(e[k], 12) + 0.0 for k in ("centre_u", "semi_major", "semi_minor", "axis_ratio")]
    [2.0, 2.0, 1.0, 2.0]
    """
    cu, cv = secular_decomposition(phi, np.stack([u, v], axis=-1)).T
    m = np.array([[cu[3], cu[4]], [cv[3], cv[4]]])
    w, vec = np.linalg.eigh(m @ m.T)
    major = vec[:, 1] * (np.sign(vec[0, 1]) if vec[0, 1] != 0 else 1.0)
    big, small = np.sqrt(w[1]), np.sqrt(max(w[0], 0.0))
    ratio = big / small if small > 1e-12 * big else np.inf
    return {
        "centre_u": float(cu[0]),
        "centre_v": float(cv[0]),
        "semi_axis_u": float(np.hypot(cu[3], cu[4])),
        "semi_axis_v": float(np.hypot(cv[3], cv[4])),
        "semi_major": float(big),
        "semi_minor": float(small),
        "axis_ratio": float(ratio),
        "eccentricity": float(np.sqrt(1.0 - (small / big) ** 2)),
        "major_axis_angle_deg": float(np.degrees(np.arctan2(major[1], major[0]))),
        "drift_u": float(cu[1]),
        "drift_v": float(cv[1]),
        "acceleration_u": float(2.0 * cu[2]),
        "acceleration_v": float(2.0 * cv[2]),
    }


def line_through_origin(u, v):
    """Slope of the line through the origin fitted to ``(u, v)``, and the trace's largest
    distance from it relative to the trace's size.

    Examples
    --------
    >>> slope, off = line_through_origin(np.array([1.0, 2.0, -1.0]), np.array([3.0, 6.0, -3.0]))
    >>> slope, off
    (3.0, 0.0)
    """
    u = finite("u", u)
    v = finite("v", v)
    if not np.any(u):
        raise ValueError("u must not vanish everywhere: no slope v/u")
    slope = float(np.dot(u, v) / np.dot(u, u))
    off = np.abs(v - slope * u) / np.sqrt(1.0 + slope**2)
    return slope, float(off.max() / np.hypot(u, v).max())
