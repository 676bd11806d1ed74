"""Lambert's problem by universal variables (zero revolutions).

Given two positions about one centre and the time of flight between them, find the
conic that joins them: the velocities at both ends. The universal-variable formulation
(Bate, Mueller and White, *Fundamentals of Astrodynamics*, 1971, ch. 5; Vallado,
*Fundamentals of Astrodynamics and Applications*, algorithm 58) solves

    sqrt(mu) dt = (y / c2(z))**1.5 c3(z) + A sqrt(y),
    y(z) = r1 + r2 + A (z c3(z) - 1) / sqrt(c2(z)),   A = sin(dnu) sqrt(r1 r2 / (1 - cos dnu))

for ``z`` (``z > 0`` ellipse, ``z < 0`` hyperbola) with the Stumpff functions ``c2``,
``c3``; the time is increasing in ``z``, so a bracketing root finder (Brent) converges.
Then ``f = 1 - y / r1``, ``g = A sqrt(y / mu)``, ``g' = 1 - y / r2`` and ``v1 = (r2 - f
r1) / g``, ``v2 = (g' r2 - r1) / g``.
"""

import numpy as np

from hodolib.twobody.validation import positive, vectors

__all__ = ["lambert"]


def _stumpff(z):
    if z > 1e-8:
        s = np.sqrt(z)
        return (1.0 - np.cos(s)) / z, (s - np.sin(s)) / s**3
    if z < -1e-8:
        s = np.sqrt(-z)
        return (np.cosh(s) - 1.0) / -z, (np.sinh(s) - s) / s**3
    return 0.5 - z / 24.0, 1.0 / 6.0 - z / 120.0


def lambert(r1, r2, tof, mu=1.0, *, prograde=True):
    """Velocities at both ends of the zero-revolution transfer from r1 to r2 in time tof.

    Parameters
    ----------
    r1, r2 : array_like
        Positions, shape ``(2,)`` (in the plane; the normal is +z) or ``(3,)``, not
        collinear with the centre.
    tof : float
        Time of flight, > 0.
    mu : float, optional
        Gravitational parameter, > 0.
    prograde : bool, optional
        Counterclockwise about +z (the transfer angle below pi when ``r1 x r2`` points
        along +z), else clockwise.

    Returns
    -------
    v1, v2 : ndarray
        Shape of ``r1``.

    Raises
    ------
    ValueError
        For collinear positions (the plane is undefined) or no zero-revolution solution.

    Examples
    --------
    A quarter of the unit circle takes pi/2:

    >>> v1, v2 = lambert([1.0, 0.0], [0.0, 1.0], np.pi / 2)
    >>> np.round(v1, 10) + 0.0, np.round(v2, 10) + 0.0
    (array([0., 1.]), array([-1.,  0.]))
    >>> lambert([1.0, 0.0], [-2.0, 0.0], 3.0)
    Traceback (most recent call last):
    ...
    ValueError: r1 and r2 must not be collinear with the centre (the transfer plane is undefined); got a transfer angle of 180 degrees
    """  # noqa: E501
    from scipy.optimize import brentq

    r1 = vectors("r1", r1, dims=(2, 3))
    r2 = vectors("r2", r2, dims=(2, 3))
    if r1.shape != r2.shape or r1.ndim != 1:
        raise ValueError(
            f"r1 and r2 must be single vectors of one shape; got {r1.shape}, {r2.shape}"
        )
    tof, mu = float(positive("tof", tof)), float(positive("mu", mu))
    a3 = np.pad(r1, (0, 3 - len(r1)))
    b3 = np.pad(r2, (0, 3 - len(r2)))
    n1, n2 = np.linalg.norm(a3), np.linalg.norm(b3)
    cos_dnu = np.clip(a3 @ b3 / (n1 * n2), -1.0, 1.0)
    normal_z = np.cross(a3, b3)[2]
    dnu = np.arccos(cos_dnu)
    if (normal_z < 0) == prograde:
        dnu = 2.0 * np.pi - dnu
    if abs(np.sin(dnu)) < 1e-12:
        raise ValueError(
            "r1 and r2 must not be collinear with the centre (the transfer plane is "
            f"undefined); got a transfer angle of {np.degrees(dnu):.6g} degrees"
        )
    A = np.sin(dnu) * np.sqrt(n1 * n2 / (1.0 - np.cos(dnu)))

    def y(z):
        c2, c3 = _stumpff(z)
        return n1 + n2 + A * (z * c3 - 1.0) / np.sqrt(c2)

    def time_error(z):
        c2, c3 = _stumpff(z)
        yz = y(z)
        return ((yz / c2) ** 1.5 * c3 + A * np.sqrt(yz)) / np.sqrt(mu) - tof

    upper = (2.0 * np.pi) ** 2 * (1.0 - 1e-6)
    grid = np.concatenate([-np.geomspace(400.0, 1e-3, 60), np.linspace(0.0, upper, 200)])
    ok = np.array([y(z) > 0 for z in grid])
    zs = grid[ok]
    errs = np.array([time_error(z) for z in zs])
    change = np.nonzero(np.diff(np.sign(errs)) > 0)[0]
    if len(change) == 0:
        raise ValueError(
            f"no zero-revolution transfer of time {tof!r} between these positions "
            f"(times reachable: {errs.min() + tof:.6g} to {errs.max() + tof:.6g})"
        )
    z = brentq(time_error, zs[change[0]], zs[change[0] + 1], xtol=1e-15, rtol=1e-15)
    yz = y(z)
    f, g, gdot = 1.0 - yz / n1, A * np.sqrt(yz / mu), 1.0 - yz / n2
    v1 = (b3 - f * a3) / g
    v2 = (gdot * b3 - a3) / g
    return v1[: len(r1)], v2[: len(r1)]
