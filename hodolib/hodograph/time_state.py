"""Time state space: the polar slope, the perimetric time curve, intercept and rendezvous.

Altman's Sections 5.3-5.5. The time locus ``t exp(i nu)`` of an orbit (see
:mod:`hodolib.hodograph.loci`) has the *polar slope* ``f = dt/dphi``
(:func:`hodolib.hodograph.time_laws.polar_slope`); for a ballistic orbit

    f = mu / (C (C + R cos phi)**2) = mu / (C V_nu**2) = r / V_nu      (eqs. 5-44, 5-50, 5-53)

which is least at periapsis, ``mu / (C (C + R)**2)``, and greatest at apoapsis, ``mu / (C
(C - R)**2)`` (5-45, 5-46). The two apsidal slopes give back C and R
(:func:`hodograph_from_apsidal_slopes`), and a sampled time locus gives C, R and the
apsidal angle Psi (:func:`hodograph_from_time_locus`).

The *perimetric time curve* is the polar curve ``f(phi)`` drawn along the acceleration
vector, at the polar angle ``phi + Psi + pi``: the inverse of the acceleration hodograph
``A = (C V_nu)**2 / mu`` in the circle of radius ``sqrt(C)`` (``f A = C``). The elapsed
time is ``integral f dphi`` (5-51); the perimeter of the curve,
``integral sqrt(f**2 + f'**2) dphi``, is longer except on a circle
(:func:`perimetric_arc_length`).

Intercept and rendezvous as conditions in time state space: two coplanar orbits about one
centre cross where their radii agree (:func:`orbit_crossings`); each spacecraft reaches a
crossing at the time read off its time locus on that ray (:func:`passage_time`); the
intercept succeeds when the two time loci meet on the ray of the crossing, and the time
gap is the difference (:func:`intercept_time_gap`). The isochrone construction of
Figure 5-20 gives the position of the second spacecraft when the first reaches a state
(:func:`isochrone_position`).

Canonical units (``mu = 1``) by default; angles in radians.
"""

import numpy as np

from hodolib.hodograph.loci import _out, time_since_periapsis
from hodolib.hodograph.parameters import hodograph_state, hodograph_to_conic
from hodolib.hodograph.time_laws import polar_slope
from hodolib.twobody.conics import mean_motion, mean_to_true
from hodolib.twobody.validation import eccentricity, finite, in_range, positive

__all__ = [
    "hodograph_from_apsidal_slopes",
    "hodograph_from_time_locus",
    "intercept_time_gap",
    "isochrone_position",
    "orbit_crossings",
    "passage_time",
    "perimetric_arc_length",
    "perimetric_time_curve",
]


def _transverse(C, R, phi):
    C = positive("C", C)
    R = in_range("R", R, 0.0)
    phi = finite("phi", phi)
    C, R, phi = np.broadcast_arrays(C, R, phi)
    v_nu = C + R * np.cos(phi)
    bad = v_nu <= 0.0
    if bad.any():
        cb, rb, pb = (float(a[bad].ravel()[0]) for a in (C, R, phi))
        raise ValueError(
            "phi must satisfy C + R cos(phi) > 0 (inside the asymptotes |phi| < "
            f"{np.arccos(-cb / rb):.6g} for C = {cb:.6g}, R = {rb:.6g}); got {pb!r}"
        )
    return C, R, phi, v_nu


def perimetric_time_curve(C, R, phi, mu=1.0, *, Psi=0.0):
    """Altman's perimetric time curve: ``f(phi) exp(i (phi + Psi + pi))``.

    The polar slope (:func:`hodolib.hodograph.time_laws.polar_slope`) drawn along the
    direction of the gravitational acceleration, 180 degrees ahead of the radius (Section
    5.4): the inverse of the acceleration hodograph ``(C V_nu)**2 / mu`` in the circle of
    radius ``sqrt(C)``. It closes after one period of a ballistic orbit.

    Parameters
    ----------
    C, R, phi, mu : array_like
        Hodograph parameters (C > 0, R >= 0), true anomaly (inside the asymptotes of an
        open orbit) and gravitational parameter.
    Psi : array_like, optional
        Apsidal angle from the x axis.

    Returns
    -------
    ndarray of complex

    Examples
    --------
    At periapsis (phi = 0) of the reference ellipse the curve lies on the -x axis at 4/9:

    >>> z = perimetric_time_curve(1.0, 0.5, np.array([0.0, np.pi / 2]))
    >>> np.round(z, 12) + 0.0
    array([-0.44444444+0.j,  0.        -1.j])
    """
    f = polar_slope(C, R, phi, mu)
    phi, Psi = finite("phi", phi), finite("Psi", Psi)
    return _out(f * np.exp(1j * (phi + Psi + np.pi)))


def perimetric_arc_length(C, R, phi, mu=1.0):
    """Perimeter of the perimetric time curve from ``phi[0]``, and the elapsed time.

    The arc length ``s = integral sqrt(f**2 + (df/dphi)**2) dphi`` of the polar curve,
    with ``df/dphi = 2 mu R sin phi / (C V_nu**3)``, and the elapsed time ``t = integral f
    dphi``, both by Simpson's cumulative rule (error ``O(h**4)``). They agree only where
    ``df/dphi = 0`` throughout, on a circular orbit.

    Parameters
    ----------
    C, R : float
        Hodograph parameters (scalars: one orbit).
    phi : array_like
        Increasing true anomalies, shape ``(n,)``, ``n >= 3``.
    mu : float, optional
        Gravitational parameter, > 0.

    Returns
    -------
    s, t : ndarray
        Each of shape ``(n,)``, starting at 0.

    Examples
    --------
    Over one revolution of the reference ellipse the time is its period 2 pi a**1.5 =
    9.67, the perimeter longer:

    >>> s, t = perimetric_arc_length(1.0, 0.5, np.linspace(0.0, 2 * np.pi, 2001))
    >>> round(float(t[-1]), 6), bool(s[-1] > t[-1])
    (9.673597, True)
    """
    from scipy.integrate import cumulative_simpson

    phi = finite("phi", phi)
    if phi.ndim != 1 or len(phi) < 3 or (np.diff(phi) <= 0).any():
        raise ValueError(f"phi must be increasing with shape (n,), n >= 3; got shape {phi.shape}")
    C, R, _, v_nu = _transverse(C, R, phi)
    mu = positive("mu", mu)
    f = mu / (C * v_nu**2)
    df = 2.0 * mu * R * np.sin(phi) / (C * v_nu**3)
    s = cumulative_simpson(np.hypot(f, df), x=phi, initial=0.0)
    t = cumulative_simpson(f, x=phi, initial=0.0)
    return s, t


def hodograph_from_apsidal_slopes(f_perigee, f_apogee, mu=1.0):
    """Hodograph parameters C, R from the polar slopes at the two apsides (5-45, 5-46).

    ``f_p = mu / (C (C + R)**2)`` and ``f_a = mu / (C (C - R)**2)``: with ``q =
    sqrt(f_a / f_p) = (C + R) / (C - R)``, ``R = C (q - 1) / (q + 1)`` and ``C**3 = (mu /
    f_p) ((q + 1) / (2 q))**2``.

    Parameters
    ----------
    f_perigee, f_apogee : array_like
        Polar slopes at periapsis and apoapsis, ``0 < f_perigee <= f_apogee``.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    C, R : ndarray

    Examples
    --------
    >>> [round(float(x), 12) for x in hodograph_from_apsidal_slopes(4 / 9, 4.0)]
    [1.0, 0.5]
    >>> hodograph_from_apsidal_slopes(4.0, 4 / 9)
    Traceback (most recent call last):
    ...
    ValueError: f_apogee must lie in [4, inf]; got 0.4444444444444444
    """
    fp = positive("f_perigee", f_perigee)
    fa = in_range("f_apogee", f_apogee, float(np.max(fp)))
    mu = positive("mu", mu)
    q = np.sqrt(fa / fp)
    C = np.cbrt(mu / fp * ((q + 1.0) / (2.0 * q)) ** 2)
    return _out(C), _out(C * (q - 1.0) / (q + 1.0))


def hodograph_from_time_locus(nu, t, mu=1.0):
    """C, R and the apsidal angle Psi of a ballistic orbit from samples of its time locus.

    Section 5.3: the polar slope ``f = dt/dnu`` of the given locus is least on the ray of
    periapsis and greatest on that of apoapsis. Here ``f`` is measured on the samples
    (a cubic spline of ``t(nu)``, differentiated), and ``f**(-1/2) = sqrt(C / mu) (C + R
    cos(nu - Psi))`` is fitted by least squares as ``a + b cos nu + c sin nu``: the
    apsidal line is ``Psi = atan2(c, b)``, the apsidal slopes ``(a +- sqrt(b**2 +
    c**2))**-2``, and C, R follow from :func:`hodograph_from_apsidal_slopes`. The epoch of
    the locus need not be known: only ``dt`` enters.

    Parameters
    ----------
    nu : array_like
        Increasing polar angles of the samples (unwrapped), shape ``(n,)``, ``n >= 8``,
        covering at least a revolution for a well-determined fit.
    t : array_like
        Times at those angles (the scalars of the complex times), shape ``(n,)``.
    mu : float, optional
        Gravitational parameter, > 0.

    Returns
    -------
    C, R, Psi : float
        ``Psi`` in ``(-pi, pi]``.

    Examples
    --------
    The reference ellipse turned by Psi = 0.7, sampled from an unknown epoch:

    >>> from hodolib.hodograph.loci import _out, time_since_periapsis
    >>> phi = np.linspace(-1.0, 6.0, 400)
    >>> t = time_since_periapsis(1.0, 0.5, phi) + 3.0
    >>> [round(float(x), 6) for x in hodograph_from_time_locus(phi + 0.7, t)]
    [1.0, 0.5, 0.7]
    """
    from scipy.interpolate import CubicSpline

    nu, t = finite("nu", nu), finite("t", t)
    if nu.ndim != 1 or nu.shape != t.shape or len(nu) < 8 or (np.diff(nu) <= 0).any():
        raise ValueError(
            f"nu and t must have one shape (n,), n >= 8, nu increasing; got {nu.shape}, {t.shape}"
        )
    mu = positive("mu", mu)
    f = CubicSpline(nu, t)(nu, 1)
    if (f <= 0).any():
        raise ValueError(f"t must increase with nu along a time locus; got dt/dnu = {f.min()!r}")
    design = np.stack([np.ones_like(nu), np.cos(nu), np.sin(nu)], -1)
    a, b, c = np.linalg.lstsq(design, f**-0.5, rcond=None)[0]
    amp = np.hypot(b, c)
    C, R = hodograph_from_apsidal_slopes((a + amp) ** -2, (a - amp) ** -2, mu)
    return float(C), float(R), float(np.arctan2(c, b))


def orbit_crossings(C1, R1, Psi1, C2, R2, Psi2, mu=1.0):
    """Polar angles where two coplanar orbits about one centre cross.

    Their radii ``mu / (C (C + R cos(nu - Psi)))`` agree where ``A cos nu + B sin nu =
    C2**2 - C1**2`` with ``A = C1 R1 cos Psi1 - C2 R2 cos Psi2`` and ``B = C1 R1 sin Psi1 -
    C2 R2 sin Psi2``: ``nu = atan2(B, A) -+ arccos((C2**2 - C1**2) / hypot(A, B))``.

    Parameters
    ----------
    C1, R1, Psi1, C2, R2, Psi2 : float
        Hodograph parameters and apsidal angles of the two orbits.
    mu : float, optional
        Gravitational parameter (it cancels; kept for a uniform signature).

    Returns
    -------
    ndarray
        The two crossing angles in ``(-pi, pi]``, shape ``(2,)``.

    Raises
    ------
    ValueError
        If the orbits do not cross (or coincide), or a crossing lies outside an open
        orbit's asymptotes.

    Examples
    --------
    The unit circle and the ellipse C = 0.9, R = 0.4 turned by 30 degrees:

    >>> np.round(orbit_crossings(1.0, 0.0, 0.0, 0.9, 0.4, np.radians(30.0)), 6)
    array([-0.491215,  1.538413])
    >>> orbit_crossings(1.0, 0.0, 0.0, 2.0, 0.1, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: the orbits do not cross: |C2**2 - C1**2| / hypot(A, B) = 15 must be <= 1
    """
    C1, C2 = positive("C1", C1), positive("C2", C2)
    R1, R2 = in_range("R1", R1, 0.0), in_range("R2", R2, 0.0)
    Psi1, Psi2 = finite("Psi1", Psi1), finite("Psi2", Psi2)
    positive("mu", mu)
    A = C1 * R1 * np.cos(Psi1) - C2 * R2 * np.cos(Psi2)
    B = C1 * R1 * np.sin(Psi1) - C2 * R2 * np.sin(Psi2)
    amp = float(np.hypot(A, B))
    ratio = float(C2**2 - C1**2) / amp if amp > 0 else np.inf
    if not abs(ratio) <= 1.0:
        raise ValueError(
            f"the orbits do not cross: |C2**2 - C1**2| / hypot(A, B) = {abs(ratio):.6g} "
            "must be <= 1"
        )
    base, half = np.arctan2(B, A), np.arccos(ratio)
    nu = np.angle(np.exp(1j * np.array([base - half, base + half])))
    for C, R, Psi in ((C1, R1, Psi1), (C2, R2, Psi2)):
        _transverse(C, R, nu - Psi)
    return np.sort(nu)


def passage_time(C, R, Psi, t_periapsis, nu, mu=1.0, *, revolution=0):
    """Time at which an orbit passes the polar angle ``nu``: its time locus on that ray.

    ``t = t_periapsis + t(phi) + k P`` with ``phi = nu - Psi`` reduced to ``(-pi, pi]``,
    ``t(phi)`` from Kepler's equation (:func:`hodolib.hodograph.loci.time_since_periapsis`)
    and, for an ellipse, ``k = revolution`` periods ``P`` added.

    Parameters
    ----------
    C, R, Psi : array_like
        Hodograph parameters and apsidal angle.
    t_periapsis : array_like
        Time of a periapsis passage.
    nu : array_like
        Polar angle of the ray.
    mu : array_like, optional
        Gravitational parameter, > 0.
    revolution : int or array_like, optional
        Whole revolutions added (ellipses only).

    Returns
    -------
    ndarray

    Examples
    --------
    The reference ellipse reaches apoapsis half a period after periapsis:

    >>> round(float(passage_time(1.0, 0.5, 0.0, 0.0, np.pi)), 10)
    4.8367983046
    """
    phi = np.angle(np.exp(1j * (finite("nu", nu) - finite("Psi", Psi))))
    t = time_since_periapsis(C, R, phi, mu)
    k = finite("revolution", revolution)
    if np.any(k != 0):
        p, e, _ = hodograph_to_conic(C, R, mu)
        e = eccentricity(e, "ellipse", name="R/C")
        t = t + k * 2.0 * np.pi / mean_motion(p, e, mu)
    return _out(finite("t_periapsis", t_periapsis) + t)


def intercept_time_gap(orbit1, orbit2, nu, mu=1.0, *, revolutions=(0, 0)):
    """Time gap ``t_2 - t_1`` of two spacecraft at the ray ``nu`` of a crossing.

    Each orbit is ``(C, R, Psi, t_periapsis)``. Altman's intercept condition (Section 5.5):
    the two time loci meet on the ray of the position crossing, ``t_1 = t_2`` there; a
    gap is the delay of the second spacecraft at the passages of the given revolutions
    (:func:`passage_time`).

    Parameters
    ----------
    orbit1, orbit2 : tuple of float
        ``(C, R, Psi, t_periapsis)``.
    nu : array_like
        Polar angle of the crossing.
    mu : float, optional
    revolutions : tuple of int, optional
        Whole revolutions added to each passage (ellipses only).

    Returns
    -------
    ndarray

    Examples
    --------
    Two spacecraft on one orbit, one period apart, meet one revolution later:

    >>> P = 2 * np.pi * (4 / 3) ** 1.5
    >>> o1, o2 = (1.0, 0.5, 0.0, 0.0), (1.0, 0.5, 0.0, P)
    >>> round(float(intercept_time_gap(o1, o2, 1.0)), 6)
    9.673597
    >>> abs(float(intercept_time_gap(o1, o2, 1.0, revolutions=(1, 0)))) < 1e-12
    True
    """
    t1 = passage_time(*orbit1, nu, mu, revolution=revolutions[0])
    t2 = passage_time(*orbit2, nu, mu, revolution=revolutions[1])
    return _out(t2 - t1)


def isochrone_position(C, R, Psi, t_periapsis, t, mu=1.0):
    """Position of a spacecraft at time t: where the isochrone ``|t|`` meets its time locus.

    Figure 5-20's construction: the circle of radius t about the origin of time state
    space (an isochrone) meets the time locus of the spacecraft on the ray of its polar
    angle; the position is the point of the orbit on that ray. Computed by Kepler's
    equation: ``phi = mean_to_true(n (t - t_periapsis), e)``.

    Parameters
    ----------
    C, R, Psi, t_periapsis : float
        The orbit.
    t : array_like
        Times.
    mu : float, optional

    Returns
    -------
    ndarray
        Positions, shape ``t.shape + (2,)``.

    Examples
    --------
    >>> np.round(isochrone_position(1.0, 0.0, 0.0, 0.0, np.pi / 2), 12) + 0.0
    array([0., 1.])
    """
    p, e, _ = hodograph_to_conic(C, R, mu)
    t = finite("t", t)
    phi = mean_to_true(mean_motion(p, e, mu) * (t - finite("t_periapsis", t_periapsis)), e)
    return hodograph_state(C, R, Psi, phi, mu)[0]
