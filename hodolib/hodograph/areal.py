"""The areal map of elapsed time in velocity space (Altman, Section 6).

Multiplied by ``C**2 / 2``, Kepler's equation ``M = E - e sin E`` reads as an area of
velocity space: the sector of the circle of radius ``C`` about the origin O, from the
``y`` axis to the radius ``OP`` at the eccentric anomaly ``E``, less the triangle ``OAP``
with the point ``A = (0, R)`` on the ``y`` axis. That region has the area ``C**2 M / 2``
(his eq. 6-19). Angles are measured from the ``+y`` axis toward ``+x``, as in the report's
figures, so that ``P = C (sin E, cos E)``.

- the *areal mapping parameters* are the length ``x' = |AP|`` and the angle ``beta`` of
  ``AP`` from the ``y`` axis (his Figure 6-4, eqs. 6-20 to 6-29);
- the mean-anomaly ray from O, at the angle ``M`` from the ``y`` axis, cuts the line
  ``AP`` at the *map point* F, at the distance ``S = R sin beta / sin(beta - M)`` from O
  (eq. 6-45); as ``E`` runs over a revolution, F traces an oval symmetric about the ``y``
  axis (Figure 6-8), from ``y_max = C**2 / (2C - R)`` at the perigee to ``y_min = -C**2 /
  (2C + R)`` at the apogee (eqs. 6-61, 6-62);
- :func:`fit_cassini_oval` and :func:`fit_cartesian_oval` fit the two classical ovals to
  sampled points, by least squares on the geometric distance, so that the report's remark
  that the locus of F is neither can be tested.

The map is defined for ellipses only (``0 <= R < C``): a ``ValueError`` names any other
``R/C``. Inputs broadcast; ``E`` is in radians and not reduced (``beta`` follows ``E``
continuously, ``beta - E`` in ``(-pi/2, pi/2)``).
"""

from typing import NamedTuple

import numpy as np
from scipy.optimize import least_squares

from hodolib.hodograph.parameters import hodograph_state
from hodolib.twobody.integrator import integrate_two_body
from hodolib.twobody.validation import eccentricity, finite, positive

__all__ = [
    "OvalFit",
    "areal_map_point",
    "areal_parameters",
    "fit_cartesian_oval",
    "fit_cassini_oval",
    "integrated_areal_map",
    "oval_extremes",
    "sampled_areal_map",
]


def _ellipse(C, R):
    C = positive("C", C)
    R = finite("R", R)
    eccentricity(R / C, "ellipse", name="R/C")
    return C, R


def areal_parameters(C, R, E):
    """The areal mapping parameters ``x'`` and ``beta`` at the eccentric anomaly ``E``.

    ``x'`` is the length of ``AP`` (A = (0, R), P = C (sin E, cos E)) and ``beta`` its
    angle from the ``y`` axis: ``beta = E + arctan2(R sin E, C - R cos E)`` (the exterior
    angle of the triangle OAP at P, eq. 6-21A), so that ``beta`` follows ``E`` through every
    revolution.

    Parameters
    ----------
    C, R : array_like
        Hodograph parameters, ``0 <= R < C`` (an ellipse).
    E : array_like
        Eccentric anomaly, radians.

    Returns
    -------
    x_prime, beta : ndarray
        Broadcast together.

    Examples
    --------
    >>> xp, beta = areal_parameters(1.0, 0.5, np.array([0.0, np.pi / 2, np.pi]))
    >>> np.round(xp, 12), np.round(beta, 12)
    (array([0.5     , 1.118034, 1.5     ]), array([0.        , 2.034444, 3.141593]))
    >>> areal_parameters(1.0, 1.0, 0.3)
    Traceback (most recent call last):
    ...
    ValueError: R/C must lie in [0, 1) for an ellipse; got 1.0
    """
    C, R = _ellipse(C, R)
    E = finite("E", E)
    sE, cE = np.sin(E), np.cos(E)
    x_prime = np.sqrt((C * sE) ** 2 + (C * cE - R) ** 2)
    beta = E + np.arctan2(R * sE, C - R * cE)
    return x_prime, beta


def areal_map_point(C, R, E):
    """The map point F, where the mean-anomaly ray from O cuts the line AP.

    By the law of sines in the triangle OAF, ``|OF| = S = R sin beta / sin(beta - M)``
    (eq. 6-45) with ``M = E - e sin E``, and ``F = S (sin M, cos M)`` (eqs. 6-59, 6-60A);
    with ``x' sin(beta - M) = R sin E cos kappa + (C - R cos E) sin kappa``, ``kappa = e
    sin E``, it is evaluated without an arctangent.
    At the apsides (``sin E = 0``) the quotient is 0/0; its limits there are ``C**2 / (2C
    - R)`` at the perigee and ``-C**2 / (2C + R)`` at the apogee (eqs. 6-61, 6-62), used
    where ``sin E`` vanishes. Numerator and denominator are both proportional to ``sin
    E``, so ``S`` keeps full relative precision next to the apsides.

    Parameters
    ----------
    C, R : array_like
        Hodograph parameters, ``0 < R < C`` (a noncircular ellipse: for ``R = 0`` the point
        A is O and F is undefined).
    E : array_like
        Eccentric anomaly, radians.

    Returns
    -------
    ndarray
        Shape ``broadcast(C, R, E).shape + (2,)``: the ``(x, y)`` of F.

    Examples
    --------
    >>> F = areal_map_point(1.0, 0.5, np.array([0.0, 1.2, np.pi]))
    >>> np.round(F, 6)
    array([[ 0.      ,  0.666667],
           [ 0.398029,  0.44122 ],
           [ 0.      , -0.4     ]])
    >>> areal_map_point(1.0, 0.0, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: R/C must lie in (0, 1) for a noncircular ellipse; got 0.0
    """
    C = positive("C", C)
    R = finite("R", R)
    eccentricity(R / C, "noncircular ellipse", name="R/C")
    E = finite("E", E)
    C, R = (C, R) if C.ndim == R.ndim == 0 else np.broadcast_arrays(C, R, E)[:2]
    sE, cE = np.sin(E), np.cos(E)
    sk = np.sin((R / C) * sE)  # sin kappa, kappa = e sin E
    ck = np.sqrt(1.0 - sk * sk)  # |kappa| <= e < 1, so cos kappa > 0
    # x' sin(beta - M) = R sin E cos kappa + (C - R cos E) sin kappa (beta - M is the angle
    # OPA plus kappa), so S = R C sin E / that: no arctangent, and full precision next to
    # E = pi, where sin E and the denominator vanish together
    den = R * sE * ck + (C - R * cE) * sk
    with np.errstate(invalid="ignore", divide="ignore"):
        S = (R * C) * sE / den
    apse = den == 0.0  # only where sin E = 0
    if np.any(apse):
        S = np.where(apse, np.where(cE > 0, C**2 / (2 * C - R), C**2 / (2 * C + R)), S)
    # F = S (sin M, cos M) with M = E - kappa; at the apogee cos M = -1: F lies below O
    out = np.empty(np.shape(S) + (2,))
    out[..., 0] = S * (sE * ck - cE * sk)
    out[..., 1] = S * (cE * ck + sE * sk)
    return out


def oval_extremes(C, R):
    """The extreme points of the locus of F: ``y_max``, ``y_min`` and ``x_max``.

    ``y_max = C**2 / (2C - R)`` and ``y_min = -C**2 / (2C + R)`` (the apsides, eqs. 6-61,
    6-62); ``x_max`` is reached where ``2E - e sin E = pi`` (``E + M = pi``), solved by
    Newton's method from ``E = pi/2`` (its derivative ``2 - e cos E >= 1``).

    Parameters
    ----------
    C, R : array_like
        Hodograph parameters, ``0 < R < C``.

    Returns
    -------
    dict
        ``y_max``, ``y_min``, ``x_max`` and ``E_x_max`` (the eccentric anomaly there).

    Examples
    --------
    >>> out = oval_extremes(1.0, 0.5)
    >>> {k: round(float(v), 6) for k, v in out.items()}
    {'y_max': 0.666667, 'y_min': -0.4, 'x_max': 0.494952, 'E_x_max': 1.813471}
    """
    C = positive("C", C)
    R = finite("R", R)
    e = eccentricity(R / C, "noncircular ellipse", name="R/C")
    E = np.full(np.shape(e), np.pi / 2)
    for _ in range(60):
        step = (2 * E - e * np.sin(E) - np.pi) / (2 - e * np.cos(E))
        E = E - step
        if np.all(np.abs(step) < 1e-15):
            break
    return {
        "y_max": C**2 / (2 * C - R),
        "y_min": -(C**2) / (2 * C + R),
        "x_max": areal_map_point(C, R, E)[..., 0],
        "E_x_max": E,
    }


def sampled_areal_map(r, v, mu=1.0):
    """The areal-map quantities of sampled states of an orbit, constructed point by point.

    Nothing here uses the report's formulas: ``C = mu / |r x v|`` and ``R = e C`` from
    the state's eccentricity vector; the eccentric anomaly from the auxiliary circle (the
    perifocal position is ``(a (cos E - e), b sin E)``, with ``a`` from the energy); the
    true anomaly and the flight-path angle from the position and velocity; ``x'`` and
    ``beta`` by drawing ``AP`` (A = (0, R), P = C (sin E, cos E)).

    Parameters
    ----------
    r, v : array_like
        Shape (n, 2), planar states of one ellipse (of any orientation).
    mu : float, optional

    Returns
    -------
    dict of ndarray
        ``C, R, e, a, phi, theta, x, y`` (perifocal position), ``E``, ``x_prime``, ``beta``,
        each of shape (n,); ``phi`` and ``E`` are unwrapped from the first sample.

    Examples
    --------
    >>> from hodolib.hodograph.parameters import hodograph_state
    >>> r, v = hodograph_state(1.0, 0.5, 0.3, np.array([0.0, 2.0]))
    >>> q = sampled_areal_map(r, v)
    >>> np.round([q["C"][0], q["R"][1], q["phi"][1], q["E"][1]], 6)
    array([1.      , 0.5     , 2.      , 1.464712])
    >>> sampled_areal_map(r, 3 * v)
    Traceback (most recent call last):
    ...
    ValueError: e must lie in [0, 1) for an ellipse; got 12.4...
    """
    r = finite("r", r)
    v = finite("v", v)
    mu = float(positive("mu", mu))
    if r.ndim != 2 or r.shape[1] != 2 or v.shape != r.shape:
        raise ValueError(f"r and v must have one shape (n, 2); got {r.shape} and {v.shape}")
    h = r[:, 0] * v[:, 1] - r[:, 1] * v[:, 0]
    rn = np.hypot(r[:, 0], r[:, 1])
    e_vec = np.stack([v[:, 1] * h, -v[:, 0] * h], -1) / mu - r / rn[:, None]
    e = np.hypot(e_vec[:, 0], e_vec[:, 1])
    eccentricity(e, "ellipse")
    C = mu / np.abs(h)
    R = e * C
    apse = np.arctan2(e_vec[:, 1], e_vec[:, 0]) if np.all(e > 0) else np.zeros_like(e)
    c, s = np.cos(apse), np.sin(apse)
    x = c * r[:, 0] + s * r[:, 1]
    y = -s * r[:, 0] + c * r[:, 1]
    energy = 0.5 * np.sum(v**2, axis=1) - mu / rn
    a = -mu / (2 * energy)
    b = a * np.sqrt(1 - e**2)
    E = np.unwrap(np.arctan2(y / b, x / a + e))
    phi = np.unwrap(np.arctan2(y, x))
    radial = np.sum(r * v, axis=1) / rn
    theta = np.arctan2(radial, np.abs(h) / rn)
    P = C[:, None] * np.stack([np.sin(E), np.cos(E)], -1)
    AP = P - np.stack([np.zeros_like(R), R], -1)
    x_prime = np.hypot(AP[:, 0], AP[:, 1])
    beta = np.unwrap(np.arctan2(AP[:, 0], AP[:, 1]))
    beta = beta + 2 * np.pi * np.round((E[0] - beta[0]) / (2 * np.pi))
    return dict(C=C, R=R, e=e, a=a, phi=phi, theta=theta, x=x, y=y, E=E, x_prime=x_prime, beta=beta)


def integrated_areal_map(C, R, samples=100, mu=1.0, *, rtol=1e-13, atol=1e-13):
    """One period of an integrated ellipse from its perigee, with its areal-map quantities.

    The orbit ``(C, R)`` is integrated in Cartesian coordinates (DOP853) from the perigee;
    its period is measured as the time of its return to the perigee direction (Newton
    steps on the integration, started from Kepler's third law), and ``samples`` equal
    steps of that period are analysed by :func:`sampled_areal_map`.

    Parameters
    ----------
    C, R : float
        Hodograph parameters, ``0 < R < C``.
    samples : int
        Equal steps of the period (``t = 0`` included, ``t = period`` not); an even number
        puts the apogee among them.
    mu : float
    rtol, atol : float
        Integrator tolerances.

    Returns
    -------
    dict of ndarray
        The keys of :func:`sampled_areal_map`, plus ``t``, ``n`` (``2 pi / period``,
        repeated), ``mu`` (repeated) and ``period`` (a float).

    Examples
    --------
    >>> q = integrated_areal_map(1.0, 0.5, samples=4)
    >>> round(float(q["period"]), 10), np.round(q["E"], 8)
    (9.6735966093, array([0.        , 2.02097994, 3.14159265, 4.26220537]))
    """
    C = float(positive("C", C))
    R = float(finite("R", R))
    eccentricity(R / C, "noncircular ellipse", name="R/C")
    mu = float(positive("mu", mu))
    tol = dict(rtol=rtol, atol=atol)
    r0, v0 = hodograph_state(C, R, 0.0, 0.0, mu)
    period = 2 * np.pi * (mu / (C**2 - R**2)) ** 1.5
    for _ in range(4):
        r1, v1 = integrate_two_body(r0, v0, np.array([0.0, period]), mu, **tol)
        rate = (r1[1, 0] * v1[1, 1] - r1[1, 1] * v1[1, 0]) / np.sum(r1[1] ** 2)
        period -= np.arctan2(r1[1, 1], r1[1, 0]) / rate
    t = np.linspace(0.0, period, int(samples) + 1)[:-1]
    r, v = integrate_two_body(r0, v0, t, mu, **tol)
    q = sampled_areal_map(r, v, mu)
    q.update(
        t=t, n=np.full_like(t, 2 * np.pi / period), mu=np.full_like(t, mu), period=float(period)
    )
    return q


class OvalFit(NamedTuple):
    """A least-squares fit of a classical oval to sampled points.

    Attributes
    ----------
    parameters : dict
        The fitted parameters, by name.
    rms : float
        Root-mean-square geometric distance of the points from the fitted oval (the
        algebraic residual over the length of its gradient).
    max_distance : float
        The largest such distance.
    """

    parameters: dict
    rms: float
    max_distance: float


def _points(x, y):
    x, y = np.broadcast_arrays(finite("x", x), finite("y", y))
    if x.ndim != 1 or x.size < 8:
        raise ValueError(f"x and y must be 1-d with at least 8 points; got shape {x.shape}")
    return x, y


def _best(residual, starts):
    best = None
    for start in starts:
        fit = least_squares(residual, start, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15)
        if best is None or fit.cost < best.cost:
            best = fit
    d = residual(best.x)
    return best.x, float(np.sqrt(np.mean(d**2))), float(np.max(np.abs(d)))


def fit_cassini_oval(x, y):
    """Fit a Cassini oval with foci on the ``y`` axis: ``r1 r2 = b**2``.

    The foci are ``(0, y0 - a)`` and ``(0, y0 + a)``; the distance of a point from the
    oval is taken as ``(r1 r2 - b**2) / |grad(r1 r2)|``.

    Parameters
    ----------
    x, y : array_like
        Points of the curve, at least 8.

    Returns
    -------
    OvalFit
        ``parameters``: ``y0``, ``a``, ``b``.

    Examples
    --------
    >>> t = np.linspace(0, 2 * np.pi, 40, endpoint=False)
    >>> # a Cassini oval with a = 1, b = 1.2 about y0 = 0.3, sampled in polar form
    >>> rho2 = np.cos(2 * t) + np.sqrt(np.cos(2 * t) ** 2 + 1.2**4 - 1)
    >>> fit = fit_cassini_oval(np.sqrt(rho2) * np.sin(t), 0.3 + np.sqrt(rho2) * np.cos(t))
    >>> fit.rms < 1e-10, {k: round(float(abs(v)), 8) for k, v in fit.parameters.items()}
    (True, {'y0': 0.3, 'a': 1.0, 'b': 1.2})
    """
    x, y = _points(x, y)
    span = max(np.ptp(x), np.ptp(y))

    def residual(q):
        y0, a, b = q
        d1 = np.hypot(x, y - y0 + a)
        d2 = np.hypot(x, y - y0 - a)
        gx = x / d1 * d2 + x / d2 * d1
        gy = (y - y0 + a) / d1 * d2 + (y - y0 - a) / d2 * d1
        return (d1 * d2 - b**2) / np.hypot(gx, gy)

    mid = 0.5 * (np.max(y) + np.min(y))
    starts = [[mid, f * span, 0.6 * span] for f in (0.05, 0.2, 0.4)]
    q, rms, dmax = _best(residual, starts)
    return OvalFit({"y0": q[0], "a": abs(q[1]), "b": abs(q[2])}, rms, dmax)


def fit_cartesian_oval(x, y):
    """Fit a Cartesian oval with foci on the ``y`` axis: ``r1 + m r2 = k``.

    The foci are ``(0, f1)`` and ``(0, f2)``; ``m = 1`` is an ellipse and a focus at
    infinity a conic, so the class holds the ellipses and the limacons. The distance of a
    point from the oval is ``(r1 + m r2 - k) / |grad(r1 + m r2)|``.

    Parameters
    ----------
    x, y : array_like
        Points of the curve, at least 8.

    Returns
    -------
    OvalFit
        ``parameters``: ``f1``, ``f2``, ``m``, ``k``.

    Examples
    --------
    >>> t = np.linspace(0, 2 * np.pi, 40, endpoint=False)
    >>> fit = fit_cartesian_oval(0.8 * np.sin(t), 0.2 + np.cos(t))  # an ellipse: m = 1
    >>> fit.rms < 1e-10, round(float(fit.parameters["m"]), 8), round(float(fit.parameters["k"]), 8)
    (True, 1.0, 2.0)
    """
    x, y = _points(x, y)
    span = max(np.ptp(x), np.ptp(y))
    mid = 0.5 * (np.max(y) + np.min(y))

    def residual(q):
        f1, f2, m, k = q
        d1 = np.hypot(x, y - f1)
        d2 = np.hypot(x, y - f2)
        gx = x / d1 + m * x / d2
        gy = (y - f1) / d1 + m * (y - f2) / d2
        return (d1 + m * d2 - k) / np.hypot(gx, gy)

    starts = []
    for m0 in (1.0, 0.5, 2.0, -0.5):
        for s0 in (0.1, 0.3):
            f1, f2 = mid - s0 * span, mid + s0 * span
            d = np.hypot(x, y - f1) + m0 * np.hypot(x, y - f2)
            starts.append([f1, f2, m0, float(np.mean(d))])
    q, rms, dmax = _best(residual, starts)
    f1, f2, m, k = q
    if f1 > f2:
        # the same oval with the foci named the other way round, scaled to m <= 1
        f1, f2, m, k = f2, f1, 1 / m, k / m
    return OvalFit({"f1": f1, "f2": f2, "m": m, "k": k}, rms, dmax)
