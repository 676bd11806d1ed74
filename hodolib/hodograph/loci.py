"""The trajectory loci of time and mass state spaces (Altman, Sections 3.2 and 3.3).

Altman plots a scalar state of the spacecraft, time or mass, as the length of a vector
directed along the central angle of the corresponding point of the orbit: the *time
locus* ``t(phi) exp(i phi)`` and the *mass locus* ``m exp(i phi)``. The coordinate axes
of these state spaces coincide with those of position space, so a point of a locus and
the point of the orbit it belongs to lie on one ray from the centre.

- the time locus of a circular orbit, ``t = k phi`` with ``k = 1/n``, is Archimedes'
  spiral (his eq. 3-26); that of any orbit follows from its time law (Kepler's equation,
  Barker's for the parabola, the hyperbolic Kepler equation);
- the time locus of an ellipse meets the spiral of the circular orbit of equal period
  wherever the mean and true anomalies are equal, at the apsides;
- the mass locus of a ballistic flight is a circle of radius m; a powered flight's
  spirals inward as mass is spent.

Angles are radians; ``mu`` defaults to 1 (canonical units). The true anomaly ``phi`` is
unwrapped: ``phi + 2 pi k`` is the same point of an ellipse ``k`` revolutions later, and
the time locus keeps growing (it never closes).
"""

import numpy as np

from hodolib.hodograph.parameters import hodograph_to_conic
from hodolib.twobody.conics import mean_motion, true_to_mean
from hodolib.twobody.validation import eccentricity, finite, in_range, positive

__all__ = [
    "archimedes_spiral",
    "equal_period_spiral",
    "mass_locus",
    "time_locus",
    "time_since_periapsis",
]


def _out(x):
    x = np.asarray(x)
    return x[()] if x.ndim == 0 else x


def _orbit(C, R, mu):
    C = positive("C", C)
    R = in_range("R", R, 0.0)
    mu = positive("mu", mu)
    p, e, _ = hodograph_to_conic(C, R, mu)
    return np.asarray(p, float), np.asarray(e, float), mu


def _open_orbit_range(e, phi):
    """Raise where an open orbit is asked for a true anomaly beyond its asymptotes."""
    e, phi = np.broadcast_arrays(e, phi)
    open_ = e >= 1.0
    limit = np.where(open_, np.arccos(-1.0 / np.where(open_, e, 1.0)), np.inf)
    bad = open_ & (np.abs(phi) >= limit)
    if bad.any():
        eb, pb = float(e[bad].ravel()[0]), float(phi[bad].ravel()[0])
        kind = "parabola" if eb == 1.0 else "hyperbola"
        lim = float(np.arccos(-1.0 / eb))
        # An open orbit has one pass: phi outside its asymptotes is no point of it.
        raise ValueError(
            f"phi must lie in (-{lim:.6g}, {lim:.6g}) for the {kind} R/C = {eb:.6g}; got {pb!r}"
        )


def time_since_periapsis(C, R, phi, mu=1.0):
    """Time from periapsis passage to the true anomaly phi, for any conic.

    ``t = M(phi) / n``, the mean anomaly from the unwrapped true anomaly by Kepler's
    equation (ellipse), Barker's (parabola) or the hyperbolic one, and the mean motion
    ``n`` of :func:`hodolib.twobody.conics.mean_motion`; ``p = mu / C**2``, ``e = R / C``.

    Parameters
    ----------
    C : array_like
        Velocity parameter C, > 0.
    R : array_like
        Velocity parameter R, >= 0 (R < C ellipse, R = C parabola, R > C hyperbola).
    phi : array_like
        True anomaly, unwrapped for an ellipse; inside the asymptotes for an open orbit.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    ndarray
        t - T, negative before periapsis.

    Raises
    ------
    ValueError
        A bad C, R or mu, or an open orbit's phi at or beyond its asymptotes.

    Examples
    --------
    A circle of unit radius has n = 1, so t = phi; O1 (C = 1, R = 0.5) reaches apoapsis
    after half its period 2 pi a^1.5 = 9.67:

    >>> float(time_since_periapsis(1.0, 0.0, 2.0))
    2.0
    >>> round(float(time_since_periapsis(1.0, 0.5, np.pi)), 10)
    4.8367983046
    >>> time_since_periapsis(1.0, 1.5, 2.5)
    Traceback (most recent call last):
    ...
    ValueError: phi must lie in (-2.30052, 2.30052) for the hyperbola R/C = 1.5; got 2.5
    """
    p, e, mu = _orbit(C, R, mu)
    phi = finite("phi", phi)
    _open_orbit_range(e, phi)
    return _out(true_to_mean(phi, e) / mean_motion(p, e, mu))


def archimedes_spiral(k, phi, *, phi0=0.0, Psi=0.0):
    """Archimedes' spiral ``k (phi - phi0) exp(i (phi + Psi))``, Altman's eq. (3-26).

    The time locus of a circular orbit (``k = 1/n``, time from the crossing of the
    reference ray ``phi0``): equal central angles take equal times, so the radius grows
    by ``k pi / 2`` every quarter revolution.

    Parameters
    ----------
    k : array_like
        Polar slope dt/dphi, > 0.
    phi : array_like
        Central angle from the apsidal line.
    phi0 : array_like, optional
        Central angle where the locus starts (time zero).
    Psi : array_like, optional
        Apsidal angle: the locus is turned by it, as the orbit is.

    Returns
    -------
    ndarray of complex

    Examples
    --------
    >>> z = archimedes_spiral(1.0, np.pi * np.arange(1, 5) / 2)
    >>> np.round(np.abs(z) / (np.pi / 2), 12), np.round(np.angle(z) / np.pi, 12)
    (array([1., 2., 3., 4.]), array([ 0.5,  1. , -0.5,  0. ]))
    >>> archimedes_spiral(-1.0, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: k must lie in (0, inf]; got -1.0
    """
    k = positive("k", k)
    phi = finite("phi", phi)
    phi0, Psi = finite("phi0", phi0), finite("Psi", Psi)
    return _out(k * (phi - phi0) * np.exp(1j * (phi + Psi)))


def time_locus(C, R, phi, mu=1.0, *, phi0=0.0, Psi=0.0):
    """Altman's time locus of an orbit: ``(t(phi) - t(phi0)) exp(i (phi + Psi))``.

    The time elapsed since the orbit passed the true anomaly ``phi0`` is the length of a
    vector along the point's central angle ``nu = phi + Psi`` (Section 3.2). For a circle
    it is :func:`archimedes_spiral` with ``k = 1/n``.

    Parameters
    ----------
    C, R : array_like
        Hodograph parameters, C > 0, R >= 0 (any conic).
    phi : array_like
        True anomaly (unwrapped for an ellipse, inside the asymptotes otherwise).
    mu : array_like, optional
        Gravitational parameter, > 0.
    phi0 : array_like, optional
        True anomaly at time zero.
    Psi : array_like, optional
        Apsidal angle.

    Returns
    -------
    ndarray of complex

    Examples
    --------
    The circle of unit radius from the x axis: a quarter revolution takes pi/2:

    >>> z = time_locus(1.0, 0.0, np.pi * np.arange(1, 5) / 2)
    >>> np.round(np.abs(z) / (np.pi / 2), 12)
    array([1., 2., 3., 4.])
    >>> time_locus(1.0, 1.0, 4.0)
    Traceback (most recent call last):
    ...
    ValueError: phi must lie in (-3.14159, 3.14159) for the parabola R/C = 1; got 4.0
    """
    phi = finite("phi", phi)
    t = time_since_periapsis(C, R, phi, mu) - time_since_periapsis(C, R, phi0, mu)
    Psi = finite("Psi", Psi)
    return _out(t * np.exp(1j * (phi + Psi)))


def equal_period_spiral(C, R, phi, mu=1.0, *, phi0=0.0, Psi=0.0):
    """The time locus of the circular orbit with the period of the ellipse (C, R).

    Archimedes' spiral :func:`archimedes_spiral` with ``k = 1/n``, ``n`` the ellipse's
    mean motion. It meets the ellipse's :func:`time_locus` (from periapsis, ``phi0 = 0``)
    wherever the mean anomaly equals the true anomaly: at every apsis, ``phi = k pi``.

    Parameters
    ----------
    C, R : array_like
        Hodograph parameters of an ellipse, C > 0, 0 <= R < C.
    phi, mu, phi0, Psi
        As for :func:`time_locus`.

    Returns
    -------
    ndarray of complex

    Raises
    ------
    ValueError
        For R >= C: an open orbit has no period.

    Examples
    --------
    >>> phi = np.array([np.pi, 2 * np.pi])
    >>> bool(np.allclose(equal_period_spiral(1.0, 0.5, phi), time_locus(1.0, 0.5, phi)))
    True
    >>> equal_period_spiral(1.0, 1.2, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: R/C must lie in [0, 1) for an ellipse; got 1.2
    """
    p, e, mu = _orbit(C, R, mu)
    eccentricity(e, "ellipse", name="R/C")
    return archimedes_spiral(1.0 / mean_motion(p, e, mu), phi, phi0=phi0, Psi=Psi)


def mass_locus(m, angle):
    """Altman's mass locus: the mass as the length of a vector along the central angle.

    ``m exp(i angle)`` (Section 3.3): a circle of radius m for a ballistic flight, a curve
    approaching the origin while mass is spent. ``angle`` is the central angle of the
    spacecraft (the polar angle nu of its radius, or the true anomaly phi of the
    instantaneous orbit; say which).

    Parameters
    ----------
    m : array_like
        Mass, > 0.
    angle : array_like
        Central angle, broadcast with m.

    Returns
    -------
    ndarray of complex

    Examples
    --------
    >>> np.round(mass_locus([1.0, 0.5], [0.0, np.pi / 2]), 12)
    array([1.+0.j , 0.+0.5j])
    >>> mass_locus(-0.1, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: m must lie in (0, inf]; got -0.1
    """
    m = positive("m", m)
    angle = finite("angle", angle)
    return _out(m * np.exp(1j * angle))
