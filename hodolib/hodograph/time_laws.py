"""Altman's time laws and the time locus transformation (Sections 5.1 and 5.2).

The elapsed time from periapsis in velocity-space (hodograph) parameters, Table 5-1:

- in the true anomaly, eq. (5-3): for an ellipse (R < C)
  ``t = mu / (C (C**2 - R**2)) [2 C / sqrt(C**2 - R**2) arctan(sqrt((C - R)/(C + R))
  tan(phi/2)) - R sin(phi) / (C + R cos(phi))]``, continued analytically to the hyperbola
  (R > C, the arctangent of an imaginary argument becomes an artanh) and, in the limit
  R = C, Barker's equation of the parabola: the time since periapsis of any conic, which
  :func:`hodolib.hodograph.loci.time_since_periapsis` computes (Kepler's, Barker's or the
  hyperbolic equation) and :func:`elapsed_time_conic` takes in conic parameters;
- in the eccentric anomaly, eq. (5-5): ``t = mu / (C**2 - R**2)**1.5 (E - (R/C) sin E)``,
  and for the hyperbola, with ``E = i H``, ``t = mu / (R**2 - C**2)**1.5 ((R/C) sinh H -
  H)``;
- the period (5-36), ``tau = 2 pi mu / (C**2 - R**2)**1.5``, and the polar slope of the
  time locus (5-10, 5-13), ``f = dt/dphi = mu / (C (C + R cos phi)**2)``.

The time locus transformation of Section 5.2 builds the modulus of the time locus from a
circle: its involute (5-21A), translated by the pedal point ``-i P`` (5-28), has the pedal
curve ``(C_B phi_B - P sin phi_B) exp(i phi_B)`` (5-34), the family of spirals that with
``phi_B = E``, ``C_B = mu / (C**2 - R**2)**1.5`` and ``P = C_B R / C`` is the elapsed time
drawn along the eccentric anomaly (5-40A). The *pseudo-hodograph*, the circle of radius
``sqrt(C**2 - R**2)`` about the origin, gives the same curve scaled by
``k = mu / (C**2 - R**2)**2`` (5-40B, with eq. 5-41A corrected; see the book).

Angles are radians, the true and eccentric anomalies unwrapped (a point ``k``
revolutions later has ``phi + 2 pi k``), canonical units ``mu = 1`` by default.
"""

from typing import NamedTuple

import numpy as np

from hodolib.hodograph.loci import _open_orbit_range, _out, time_since_periapsis
from hodolib.twobody.validation import eccentricity, finite, in_range, positive

__all__ = [
    "PseudoHodograph",
    "circle_involute",
    "elapsed_time_conic",
    "elapsed_time_eccentric",
    "involute_pedal_spiral",
    "orbital_period",
    "polar_slope",
    "pseudo_hodograph",
    "time_locus_transform",
]


def _parameters(C, R, mu):
    C = positive("C", C)
    R = in_range("R", R, 0.0)
    mu = positive("mu", mu)
    return C, R, mu


def _ellipse(C, R, mu):
    C, R, mu = _parameters(C, R, mu)
    eccentricity(R / C, "ellipse", name="R/C")
    return C, R, mu


def orbital_period(C, R, mu=1.0):
    """The period of the orbit (C, R), Altman's eq. (5-36): ``2 pi mu / (C**2 - R**2)**1.5``.

    Parameters
    ----------
    C, R : array_like
        Hodograph parameters of an ellipse, C > 0, 0 <= R < C.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    ndarray

    Raises
    ------
    ValueError
        For R >= C: an open orbit has no period.

    Examples
    --------
    >>> round(float(orbital_period(1.0, 0.5)), 10)
    9.6735966092
    >>> orbital_period(1.0, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: R/C must lie in [0, 1) for an ellipse; got 1.0
    """
    C, R, mu = _ellipse(C, R, mu)
    return _out(2.0 * np.pi * mu / ((C - R) * (C + R)) ** 1.5)


def polar_slope(C, R, phi, mu=1.0):
    """The polar slope of the time locus, ``f = dt/dphi = mu / (C (C + R cos phi)**2)``.

    Altman's eqs. (5-10) and (5-13B): ``f = C r**2 / mu = mu / (C V_nu**2) = C / A``, the
    reciprocal of the rate of the true anomaly on the orbit (C, R).

    Parameters
    ----------
    C, R : array_like
        Hodograph parameters, C > 0, R >= 0 (any conic).
    phi : array_like
        True anomaly, inside the asymptotes of an open orbit.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    ndarray

    Examples
    --------
    >>> float(polar_slope(1.0, 0.0, 2.0))
    1.0
    >>> float(polar_slope(1.0, 0.5, np.pi))
    4.0
    >>> polar_slope(1.0, 2.0, 2.5)
    Traceback (most recent call last):
    ...
    ValueError: phi must lie in (-2.0944, 2.0944) for the hyperbola R/C = 2; got 2.5
    """
    C, R, mu = _parameters(C, R, mu)
    phi = finite("phi", phi)
    _open_orbit_range(R / C, phi)
    return _out(mu / (C * (C + R * np.cos(phi)) ** 2))


def elapsed_time_eccentric(C, R, anomaly, mu=1.0):
    """Time from periapsis in the eccentric anomaly, Altman's eq. (5-5), for any conic.

    Ellipse (R < C), ``anomaly = E``: ``mu / (C**2 - R**2)**1.5 (E - (R/C) sin E)``.
    Hyperbola (R > C), ``anomaly = H`` (the continuation E = i H):
    ``mu / (R**2 - C**2)**1.5 ((R/C) sinh H - H)``. The parabola has no finite eccentric
    anomaly (use :func:`hodolib.hodograph.loci.time_since_periapsis`).

    Parameters
    ----------
    C, R : array_like
        Hodograph parameters, C > 0, R >= 0, R != C.
    anomaly : array_like
        E (ellipse, unwrapped) or H (hyperbola).
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    ndarray

    Raises
    ------
    ValueError
        For R = C.

    Examples
    --------
    >>> round(float(elapsed_time_eccentric(1.0, 0.5, np.pi)), 10)
    4.8367983046
    >>> round(float(elapsed_time_eccentric(1.0, 2.0, 1.0)), 10)
    0.2598850606
    >>> elapsed_time_eccentric(1.0, 1.0, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: R/C must not be 1 (a parabola has no eccentric anomaly); got 1.0
    """
    C, R, mu = _parameters(C, R, mu)
    x = finite("anomaly", anomaly)
    C, R, x, mu = np.broadcast_arrays(C, R, x, mu)
    par = R == C
    if par.any():
        raise ValueError(
            "R/C must not be 1 (a parabola has no eccentric anomaly); "
            f"got {float((R / C)[par].ravel()[0])!r}"
        )
    out = np.empty(x.shape)
    ell = R < C
    c, r, a, m = C[ell], R[ell], x[ell], mu[ell]
    out[ell] = m / ((c - r) * (c + r)) ** 1.5 * (a - r / c * np.sin(a))
    c, r, a, m = C[~ell], R[~ell], x[~ell], mu[~ell]
    out[~ell] = m / ((r - c) * (r + c)) ** 1.5 * (r / c * np.sinh(a) - a)
    return _out(out)


def elapsed_time_conic(a, e, phi, mu=1.0):
    """Time from periapsis in conic parameters, Altman's eq. (5-1): ellipse or hyperbola.

    ``[a (1 - e**2)]**1.5 / ((1 - e**2) sqrt(mu)) [2 / sqrt(1 - e**2) arctan(sqrt((1 - e)/
    (1 + e)) tan(phi/2)) - e sin phi / (1 + e cos phi)]``: the same function as (5-3) under
    ``p = a (1 - e**2) = mu / C**2``, ``e = R / C`` (a < 0 for a hyperbola).

    Parameters
    ----------
    a : array_like
        Semi-major axis, > 0 for an ellipse, < 0 for a hyperbola.
    e : array_like
        Eccentricity, [0, 1) with a > 0 or > 1 with a < 0.
    phi, mu
        As for :func:`hodolib.hodograph.loci.time_since_periapsis`.

    Returns
    -------
    ndarray

    Raises
    ------
    ValueError
        Where a (1 - e**2) <= 0 (no such conic; the parabola has no finite a).

    Examples
    --------
    >>> round(float(elapsed_time_conic(4 / 3, 0.5, np.pi)), 10)
    4.8367983046
    >>> elapsed_time_conic(2.0, 1.5, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: a (1 - e**2) must lie in (0, inf] (a > 0 with e < 1, a < 0 with e > 1); got -2.5
    """
    a, e = finite("a", a), in_range("e", e, 0.0)
    mu = positive("mu", mu)
    p = a * (1.0 - e**2)
    bad = ~(p > 0)
    if np.any(bad):
        raise ValueError(
            "a (1 - e**2) must lie in (0, inf] (a > 0 with e < 1, a < 0 with e > 1); "
            f"got {float(np.broadcast_to(p, bad.shape)[bad].ravel()[0])!r}"
        )
    C = np.sqrt(mu / p)
    return time_since_periapsis(C, e * C, phi, mu)


def circle_involute(C_B, phi_B):
    """The involute of the basis circle ``i C_B exp(i phi_B)``, eq. (5-21A).

    ``(C_B phi_B + i C_B) exp(i phi_B)``: the end of a cord unwound counter-clockwise from
    the circle of radius C_B, starting at ``i C_B`` (phi_B = 0).

    Parameters
    ----------
    C_B : array_like
        Radius of the basis circle, > 0.
    phi_B : array_like
        Angle of the tangency point from the +y axis.

    Returns
    -------
    ndarray of complex

    Examples
    --------
    >>> complex(circle_involute(1.0, 0.0))
    1j
    >>> round(float(abs(circle_involute(2.0, 1.0))), 12)  # C_B sqrt(1 + phi_B**2), eq. 5-24
    2.828427124746
    """
    C_B = positive("C_B", C_B)
    phi_B = finite("phi_B", phi_B)
    return _out((C_B * phi_B + 1j * C_B) * np.exp(1j * phi_B))


def involute_pedal_spiral(C_B, P, phi_B):
    """The pedal of the translated circle involute: ``(C_B phi_B - P sin phi_B) exp(i phi_B)``.

    Altman's eq. (5-34): the involute (5-21A) translated by ``-i P`` (5-28), its pedal with
    respect to the origin. ``P = 0`` gives Archimedes' spiral ``C_B phi_B exp(i phi_B)``.

    Parameters
    ----------
    C_B : array_like
        Radius of the basis circle, > 0.
    P : array_like
        Translation of the pedal point along the y axis, in [0, C_B] (above C_B the pedal
        is no spiral: its modulus turns negative near phi_B = pi/2).
    phi_B : array_like
        Basis angle.

    Returns
    -------
    ndarray of complex

    Examples
    --------
    >>> z = involute_pedal_spiral(1.0, 0.5, np.array([0.0, np.pi]))
    >>> np.round(z, 12) + 0
    array([ 0.        +0.j, -3.14159265+0.j])
    >>> involute_pedal_spiral(1.0, 1.5, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: P must lie in [0, 1.0] (the radius C_B); got 1.5
    """
    C_B = positive("C_B", C_B)
    P = finite("P", P)
    C_B, P = np.broadcast_arrays(C_B, P)
    bad = (P < 0) | (P > C_B)
    if bad.any():
        raise ValueError(
            f"P must lie in [0, {float(C_B[bad].ravel()[0])!r}] (the radius C_B); "
            f"got {float(P[bad].ravel()[0])!r}"
        )
    phi_B = finite("phi_B", phi_B)
    return _out((C_B * phi_B - P * np.sin(phi_B)) * np.exp(1j * phi_B))


class PseudoHodograph(NamedTuple):
    """The pseudo-hodograph of an ellipse (C, R), Altman's eqs. (5-41A) to (5-43A).

    Attributes
    ----------
    k : ndarray
        Scale factor ``mu / (C**2 - R**2)**2`` (5-41A corrected, = a**2 / mu).
    C_B : ndarray
        Its radius ``sqrt(C**2 - R**2)`` (5-42A, = sqrt(mu / a)): the circle about the
        origin through the x-axis intercepts of the velocity hodograph.
    P : ndarray
        The pedal point ``C_B R / C`` (5-43A, = e sqrt(mu / a)).
    """

    k: np.ndarray
    C_B: np.ndarray
    P: np.ndarray


def pseudo_hodograph(C, R, mu=1.0):
    """Scale, radius and pedal point of the pseudo-hodograph of the ellipse (C, R).

    Parameters
    ----------
    C, R : array_like
        Hodograph parameters of an ellipse, C > 0, 0 <= R < C.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    PseudoHodograph

    Examples
    --------
    O1 (a = 4/3, e = 0.5): k = a**2 = 16/9, C_B = sqrt(3)/2, P = C_B / 2:

    >>> ph = pseudo_hodograph(1.0, 0.5)
    >>> [round(float(x), 12) for x in ph]
    [1.777777777778, 0.866025403784, 0.433012701892]
    >>> pseudo_hodograph(1.0, 1.5)
    Traceback (most recent call last):
    ...
    ValueError: R/C must lie in [0, 1) for an ellipse; got 1.5
    """
    C, R, mu = _ellipse(C, R, mu)
    d = (C - R) * (C + R)
    C_B = np.sqrt(d)
    return PseudoHodograph(_out(mu / d**2), _out(C_B), _out(C_B * R / C))


def time_locus_transform(C, R, E, mu=1.0, *, along="E", Psi=0.0):
    """The time trajectory of the transformation, eqs. (5-40A) and (5-40B).

    ``k (C_B E - P sin E) exp(i E)`` with the pseudo-hodograph's k, C_B, P: the elapsed
    time from periapsis ``mu / (C (C**2 - R**2)**1.5) (C E - R sin E)`` drawn along the
    eccentric anomaly (``along="E"``, the report's curve), or along the central angle
    ``phi + Psi`` of the orbit point (``along="phi"``, the time locus (5-12)).

    Parameters
    ----------
    C, R : array_like
        Hodograph parameters of an ellipse, C > 0, 0 <= R < C.
    E : array_like
        Eccentric anomaly, unwrapped.
    mu : array_like, optional
        Gravitational parameter, > 0.
    along : {"E", "phi"}
        Direction of the time-line.
    Psi : array_like, optional
        Apsidal angle (``along="phi"`` only).

    Returns
    -------
    ndarray of complex

    Examples
    --------
    >>> z = time_locus_transform(1.0, 0.5, np.pi)
    >>> round(float(abs(z)), 10), round(float(np.angle(z)), 12)
    (4.8367983046, 3.14159265359)
    >>> time_locus_transform(1.0, 0.5, 1.0, along="nu")
    Traceback (most recent call last):
    ...
    ValueError: along must be 'E' or 'phi'; got 'nu'
    """
    if along not in ("E", "phi"):
        raise ValueError(f"along must be 'E' or 'phi'; got {along!r}")
    k, C_B, P = pseudo_hodograph(C, R, mu)
    E = finite("E", E)
    modulus = k * (C_B * E - P * np.sin(E))
    if along == "E":
        return _out(modulus * np.exp(1j * E))
    e = np.asarray(R, float) / np.asarray(C, float)
    # the same revolution as E (the half-angle map keeps the count)
    k_rev = np.round(E / (2 * np.pi))
    reduced = E - 2 * np.pi * k_rev
    phi = 2.0 * np.arctan(np.sqrt((1 + e) / (1 - e)) * np.tan(0.5 * reduced)) + 2 * np.pi * k_rev
    return _out(modulus * np.exp(1j * (phi + finite("Psi", Psi))))
