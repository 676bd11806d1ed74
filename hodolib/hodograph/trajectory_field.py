"""The trajectory field in acceleration space: the geometry of acceleration hodographs.

Altman's Section 8 reads an orbit, ballistic or powered, as a space curve in the
acceleration vector space: the *acceleration hodograph*, traced by the polar
``rho_bar = -mu j_r / r**2`` (of modulus ``rho = (C V_nu)**2 / mu``, eqs. 8-1, 8-2, at the
argument ``phi + pi`` from the apsidal line, 8-3, 8-4). Its tangent leans from the
perpendicular of the polar by the angle ``theta'`` with ``tan theta' = 2 V_r / V_nu = 2 tan
theta`` (8-5, 8-6), and its intrinsic geometry is that of the moving trihedron: unit
tangent ``j_T``, principal normal ``j_K``, binormal ``j_3``, curvature ``kappa``, torsion
``lambda`` and arc length ``s`` (8-40 to 8-46, 8-51).

Four sets of unit vectors describe a point of the hodograph (Figure 8-9):

- the *position polar* set ``(j_r, j_nu)`` of the radius;
- the *polar* set ``(j_r', j_nu') = (-j_r, -j_nu)`` of the acceleration polar;
- the *hodographic* set ``(j_C, j_R, j_e)``: ``j_C = j_nu``, ``j_R`` normal to the apsidal
  line (the direction of the velocity parameter R) and ``j_e`` along it, to periapsis;
- the *geometric* set ``(j_T, j_K)``: ``j_T = cos theta' j_nu' - sin theta' j_r'`` along
  the curve in the sense of increasing ``phi``, ``j_K`` it turned by +90 degrees, so that
  ``d j_T / ds = kappa j_K`` with the signed curvature of
  :func:`hodolib.numerics.plane_curves.curvature`.

The binormal ``j_3 = j_z`` is common to all four in a plane motion and is left out of the
returned plane vectors. Space curves (for the three-dimensional Serret-Frenet formulas)
are handled by :func:`space_curve_frame`. Canonical units ``mu = 1`` by default; vectors
carry their components on the last axis; every function is vectorised.
"""

from typing import NamedTuple

import numpy as np

from hodolib.hodograph.acceleration import acceleration_hodograph_derivatives
from hodolib.hodograph.osculating import cumulative_integral
from hodolib.hodograph.parameters import _hodograph_args
from hodolib.numerics.differences import central_difference
from hodolib.numerics.plane_curves import curvature, frenet_frame
from hodolib.twobody.validation import finite, positive, vectors

__all__ = [
    "HodographFrame",
    "SpaceCurveFrame",
    "acceleration_hodograph_arc_length",
    "acceleration_hodograph_frame",
    "hodograph_tangent_angle",
    "measured_acceleration_hodograph",
    "space_curve_frame",
    "state_from_hodograph_point",
    "unit_vector_sets",
]


def _out(x):
    return x[()] if isinstance(x, np.ndarray) else x


def _plane(angle):
    """Unit vectors at the angles ``angle`` from the X axis, shape ``angle.shape + (2,)``."""
    return np.stack([np.cos(angle), np.sin(angle)], axis=-1)


def hodograph_tangent_angle(C, R, phi):
    """The tangent angle ``theta'`` of the ballistic acceleration hodograph (8-5, 8-6).

    The angle between the tangent of the hodograph and the perpendicular of its polar,
    ``theta' = arctan(2 V_r / V_nu) = arctan(2 tan theta)``, in ``(-pi/2, pi/2)``, with
    ``V_r = R sin phi``, ``V_nu = C + R cos phi`` and ``theta`` the flight-path angle;
    positive where the polar shrinks (``0 < phi < pi``).

    Parameters
    ----------
    C, R, phi : array_like
        Hodograph parameters (``C > 0``, ``R >= 0``) and true anomaly, ``C + R cos phi >
        0`` (strictly inside the asymptotes of a hyperbola).

    Returns
    -------
    ndarray or float

    Examples
    --------
    >>> round(float(hodograph_tangent_angle(1.0, 0.5, np.pi / 2)), 12)
    0.785398163397
    >>> hodograph_tangent_angle(1.0, 2.0, 2.5)
    Traceback (most recent call last):
    ...
    ValueError: phi must satisfy C + R cos(phi) > 0, ...
    """
    C, R, phi, v_nu = _hodograph_args(C, R, phi)
    return _out(np.arctan(2 * R * np.sin(phi) / v_nu))


def unit_vector_sets(phi, theta_p, Psi=0.0):
    """The four unit-vector sets of Figure 8-9 at a point of an acceleration hodograph.

    Parameters
    ----------
    phi : array_like
        True anomaly of the point (the argument of the acceleration polar is ``phi + Psi +
        pi`` from the X axis).
    theta_p : array_like
        Tangent angle ``theta'`` of the hodograph at the point, from the perpendicular of
        the polar (:func:`hodograph_tangent_angle` on a ballistic hodograph; measured from
        the curve on a powered one), in ``(-pi/2, pi/2)``.
    Psi : array_like, optional
        Apsidal angle from the X axis.

    Returns
    -------
    dict
        Plane unit vectors in inertial axes, each of shape ``broadcast.shape + (2,)``:
        ``"j_r", "j_nu"`` (position polar), ``"j_r'", "j_nu'"`` (polar), ``"j_C", "j_R",
        "j_e"`` (hodographic), ``"j_T", "j_K"`` (geometric).

    Examples
    --------
    At periapsis (``phi = 0``, ``theta' = 0``) with ``Psi = 0`` the tangent runs along
    ``-j_nu = -j_Y``:

    >>> sets = unit_vector_sets(0.0, 0.0)
    >>> sets["j_T"].round(12) + 0.0, sets["j_K"].round(12) + 0.0
    (array([ 0., -1.]), array([1., 0.]))
    >>> bool(np.allclose(sets["j_C"], sets["j_nu"]))
    True
    >>> unit_vector_sets(0.0, 2.0)
    Traceback (most recent call last):
    ...
    ValueError: theta_p must lie in (-pi/2, pi/2); got 2.0
    """
    phi = finite("phi", phi)
    theta_p = finite("theta_p", theta_p)
    Psi = finite("Psi", Psi)
    bad = np.abs(theta_p) >= np.pi / 2
    if bad.any():
        raise ValueError(
            f"theta_p must lie in (-pi/2, pi/2); got {float(theta_p[bad].ravel()[0])!r}"
        )
    phi, theta_p, Psi = np.broadcast_arrays(phi, theta_p, Psi)
    nu = phi + Psi
    j_r = _plane(nu)
    j_nu = _plane(nu + np.pi / 2)
    c, s = np.cos(theta_p)[..., None], np.sin(theta_p)[..., None]
    j_T = -c * j_nu + s * j_r
    return {
        "j_r": j_r,
        "j_nu": j_nu,
        "j_r'": -j_r,
        "j_nu'": -j_nu,
        "j_C": j_nu.copy(),
        "j_R": _plane(Psi + np.pi / 2),
        "j_e": _plane(Psi),
        "j_T": j_T,
        "j_K": np.stack([-j_T[..., 1], j_T[..., 0]], axis=-1),
    }


class HodographFrame(NamedTuple):
    """The geometry of a ballistic acceleration hodograph at its points."""

    #: Points ``(A_X, A_Y)``, shape ``(..., 2)``.
    point: np.ndarray
    #: Unit tangent ``j_T`` (in the sense of increasing ``phi``), shape ``(..., 2)``.
    tangent: np.ndarray
    #: Unit normal ``j_K``, the tangent turned by +90 degrees.
    normal: np.ndarray
    #: Signed curvature ``kappa`` (``d j_T / ds = kappa j_K``).
    curvature: np.ndarray
    #: ``|d rho_bar / d phi|``, the arc-length rate ``ds / dphi``.
    speed: np.ndarray


def acceleration_hodograph_frame(C, R, phi, Psi=0.0, mu=1.0):
    """The Frenet frame, curvature and arc-length rate of a ballistic acceleration hodograph.

    From the exact derivatives of the polar curve
    (:func:`hodolib.hodograph.acceleration.acceleration_hodograph_derivatives`) through
    :func:`hodolib.numerics.plane_curves.frenet_frame` and
    :func:`~hodolib.numerics.plane_curves.curvature`; none of Altman's closed forms of
    Section 8 is used.

    Parameters
    ----------
    C, R, phi : array_like
        Hodograph parameters and true anomaly, as for :func:`hodograph_tangent_angle`.
    Psi : array_like, optional
        Apsidal angle.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    HodographFrame

    Examples
    --------
    A circular orbit's hodograph is the circle of radius ``C**4 / mu``:

    >>> f = acceleration_hodograph_frame(1.0, 0.0, 0.3)
    >>> round(float(f.curvature), 12), round(float(f.speed), 12)
    (1.0, 1.0)
    """
    q, d1, d2 = acceleration_hodograph_derivatives(C, R, phi, Psi, mu)
    tangent, normal = frenet_frame(d1)
    return HodographFrame(
        q, tangent, normal, _out(curvature(d1, d2)), _out(np.hypot(d1[..., 0], d1[..., 1]))
    )


def acceleration_hodograph_arc_length(C, R, phi, mu=1.0, *, nodes=8):
    """Arc length of a ballistic acceleration hodograph from ``phi[0]`` to each ``phi``.

    ``s = integral |d rho_bar / d phi| d phi = integral sqrt(rho**2 + (d rho / d phi)**2)
    d phi`` (8-46), by Gauss-Legendre quadrature on each interval of ``phi``
    (:func:`hodolib.hodograph.osculating.cumulative_integral`).

    Parameters
    ----------
    C, R : float
        Hodograph parameters of one orbit.
    phi : array_like
        Increasing true anomalies, shape ``(k,)``, inside the asymptotes of a hyperbola.
    mu : float, optional
        Gravitational parameter, > 0.
    nodes : int, optional
        Gauss points per interval.

    Returns
    -------
    ndarray
        Shape ``(k,)``, 0 at ``phi[0]``.

    Examples
    --------
    The circle of radius ``C**4 / mu = 1`` over half a turn:

    >>> float(acceleration_hodograph_arc_length(1.0, 0.0, [0.0, np.pi])[-1]) == np.pi
    True
    >>> acceleration_hodograph_arc_length(1.0, 0.5, [1.0, 0.0])
    Traceback (most recent call last):
    ...
    ValueError: t must be increasing; got 0.0 after 1.0
    """
    C = float(positive("C", C))
    mu = float(positive("mu", mu))

    def speed(p):
        return acceleration_hodograph_frame(C, R, p, 0.0, mu).speed

    return cumulative_integral(speed, phi, nodes=nodes)


def state_from_hodograph_point(rho_bar, theta_p, kappa, mu=1.0):
    """The orbit through a point of the acceleration space with given tangent and curvature.

    A point ``rho_bar`` and the tangent angle ``theta'`` fix the radius vector and the
    flight-path angle (``tan theta = tan theta' / 2``) but not the speed: the orbits
    through one position with one flight-path angle share ``(rho_bar, theta')``. The
    curvature ``kappa`` is the missing datum. With ``rho = |rho_bar|`` the curvature
    ``kappa = (cos**3 theta' / rho)(1 + cot phi tan theta' + 3/2 tan**2 theta')`` gives
    ``phi`` (``sin phi`` has the sign of ``theta'``), then ``R / V_nu = tan theta' / (2
    sin phi)``, ``C / V_nu = 1 - (R / V_nu) cos phi`` and ``C V_nu = sqrt(mu rho)``.

    Parameters
    ----------
    rho_bar : array_like
        Acceleration polar ``(A_X, A_Y)``, shape ``(..., 2)``, nonzero.
    theta_p : array_like
        Tangent angle, ``0 < |theta'| < pi/2`` (at an apsis, ``theta' = 0``, the
        curvature does not separate ``phi = 0`` from ``phi = pi``).
    kappa : array_like
        Signed curvature of the hodograph at the point.
    mu : float, optional
        Gravitational parameter, > 0.

    Returns
    -------
    C, R, Psi, phi : ndarray
        The hodograph parameters, the apsidal angle (in ``(-pi, pi]``) and the true
        anomaly; ValueError where no orbit has these data (``R < 0`` or ``C <= 0``).

    Examples
    --------
    >>> f = acceleration_hodograph_frame(1.0, 0.5, 1.0, 0.3)
    >>> th = hodograph_tangent_angle(1.0, 0.5, 1.0)
    >>> [round(float(x), 12) for x in state_from_hodograph_point(f.point, th, f.curvature)]
    [1.0, 0.5, 0.3, 1.0]
    >>> state_from_hodograph_point([1.0, 0.0], 0.0, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: theta_p must satisfy 0 < |theta_p| < pi/2 (not at an apsis); got 0.0
    """
    rho_bar = vectors("rho_bar", rho_bar, dims=(2,))
    theta_p = finite("theta_p", theta_p)
    kappa = finite("kappa", kappa)
    mu = positive("mu", mu)
    bad = (theta_p == 0) | (np.abs(theta_p) >= np.pi / 2)
    if bad.any():
        raise ValueError(
            "theta_p must satisfy 0 < |theta_p| < pi/2 (not at an apsis); got "
            f"{float(theta_p[bad].ravel()[0])!r}"
        )
    rho = np.hypot(rho_bar[..., 0], rho_bar[..., 1])
    if (rho == 0).any():
        raise ValueError("rho_bar must not vanish; got 0")
    tan_t = np.tan(theta_p)
    cot_phi = (kappa * rho / np.cos(theta_p) ** 3 - 1 - 1.5 * tan_t**2) / tan_t
    sign = np.sign(tan_t)
    phi = np.arctan2(sign, sign * cot_phi)
    g = tan_t / (2 * np.sin(phi))
    c = 1 - g * np.cos(phi)
    if (g < 0).any() or (c <= 0).any():
        raise ValueError("no orbit has this point, tangent and curvature (R < 0 or C <= 0)")
    v_nu = np.sqrt(np.sqrt(mu * rho) / c)
    arg = np.arctan2(rho_bar[..., 1], rho_bar[..., 0])
    Psi = np.angle(np.exp(1j * (arg - phi - np.pi)))
    return _out(c * v_nu), _out(g * v_nu), _out(Psi), _out(phi)


class SpaceCurveFrame(NamedTuple):
    """The moving trihedron of a space curve (Figure 8-8)."""

    #: Unit tangent ``j_T``.
    tangent: np.ndarray
    #: Principal normal ``j_K``.
    normal: np.ndarray
    #: Binormal ``j_3 = j_T x j_K``.
    binormal: np.ndarray
    #: Curvature ``kappa >= 0``.
    curvature: np.ndarray
    #: Torsion ``lambda``.
    torsion: np.ndarray


def space_curve_frame(d1, d2, d3):
    """The moving trihedron, curvature and torsion of a space curve in any parameter.

    ``j_T = q'/|q'|``, ``j_3 = (q' x q'') / |q' x q''|``, ``j_K = j_3 x j_T``, ``kappa =
    |q' x q''| / |q'|**3`` and ``lambda = (q' x q'') . q''' / |q' x q''|**2``, so that
    ``d j_T/ds = kappa j_K``, ``d j_K/ds = -kappa j_T + lambda j_3`` and ``d j_3/ds =
    -lambda j_K``.

    Parameters
    ----------
    d1, d2, d3 : array_like
        ``q'``, ``q''``, ``q'''`` in any parameter, shape ``(..., 3)``; ``q' x q''``
        nonzero (a straight stretch has no principal normal).

    Returns
    -------
    SpaceCurveFrame

    Examples
    --------
    The helix ``(cos t, sin t, t)`` has ``kappa = lambda = 1/2``:

    >>> t = 0.4
    >>> d1 = [-np.sin(t), np.cos(t), 1.0]
    >>> d2 = [-np.cos(t), -np.sin(t), 0.0]
    >>> d3 = [np.sin(t), -np.cos(t), 0.0]
    >>> f = space_curve_frame(d1, d2, d3)
    >>> round(float(f.curvature), 12), round(float(f.torsion), 12)
    (0.5, 0.5)
    >>> space_curve_frame([1.0, 0, 0], [2.0, 0, 0], [0, 0, 1.0])
    Traceback (most recent call last):
    ...
    ValueError: q' x q'' must not vanish (no principal normal); got 0
    """
    d1 = vectors("d1", d1, dims=(3,))
    d2 = vectors("d2", d2, dims=(3,))
    d3 = vectors("d3", d3, dims=(3,))
    b = np.cross(d1, d2)
    nb = np.linalg.norm(b, axis=-1)
    if (nb == 0).any():
        raise ValueError("q' x q'' must not vanish (no principal normal); got 0")
    speed = np.linalg.norm(d1, axis=-1)
    tangent = d1 / speed[..., None]
    binormal = b / nb[..., None]
    normal = np.cross(binormal, tangent)
    return SpaceCurveFrame(
        tangent,
        normal,
        binormal,
        _out(nb / speed**3),
        _out(np.sum(b * d3, axis=-1) / nb**2),
    )


def _gravity_point(states, mu):
    def q(x):
        r = np.asarray(states(x)[0], dtype=float)
        return -mu * r / np.linalg.norm(r, axis=-1, keepdims=True) ** 3

    return q


def measured_acceleration_hodograph(states, t, h, mu=1.0):
    """The acceleration hodograph of a computed motion and its geometry, by differences.

    The polar ``rho_bar(t) = -mu r / r**3`` of the computed positions (for a powered motion
    the point of the instantaneous ballistic hodograph, whose locus is Altman's powered
    trajectory hodograph), its derivatives in time by fourth-order central differences
    (:func:`hodolib.numerics.differences.central_difference`, step ``h``), and from them,
    without any closed form of the hodograph: the modulus ``rho``, the argument, the
    tangent angle ``theta'`` (from the perpendicular of the polar, turned counterclockwise
    from ``rho_bar``, to the tangent, positive towards the centre), the Frenet frame, the
    signed curvature, the arc-length rate ``ds/dt`` and the arc-length rates of the unit
    tangent and normal (nested differences).

    Parameters
    ----------
    states : callable
        ``states(t) -> (r, ...)`` with ``r`` of shape ``(len(t), 2)``, for any array of
        times within ``2 h`` (nested: ``4 h``) of ``t``.
    t : array_like
        Times, shape ``(n,)``.
    h : float
        Difference step, > 0.
    mu : float, optional
        Gravitational parameter, > 0.

    Returns
    -------
    dict
        ``q, d1, d2, tangent, normal, dT_ds, dN_ds`` (shape ``(n, 2)``) and ``rho, arg,
        theta_p, kappa, speed`` (shape ``(n,)``).

    Examples
    --------
    On a circular orbit of radius 1 the hodograph is the unit circle:

    >>> def circle(tt):
    ...     return (np.stack([np.cos(tt), np.sin(tt)], -1),)
    >>> g = measured_acceleration_hodograph(circle, np.array([0.5]), 1e-3)
    >>> [round(float(g[k][0]), 9) + 0.0 for k in ("rho", "theta_p", "kappa", "speed")]
    [1.0, 0.0, 1.0, 1.0]
    """
    t = finite("t", t)
    h = float(positive("h", h))
    mu = float(positive("mu", mu))
    q = _gravity_point(states, mu)
    q0 = q(t)
    d1 = central_difference(q, t, h)
    d2 = central_difference(q, t, h, derivative=2)
    rho = np.linalg.norm(q0, axis=-1)
    u = q0 / rho[..., None]
    n = np.stack([-u[..., 1], u[..., 0]], axis=-1)
    speed = np.linalg.norm(d1, axis=-1)
    tangent, normal = frenet_frame(d1)

    def frame(x, i):
        return frenet_frame(central_difference(q, x, h))[i]

    return {
        "q": q0,
        "d1": d1,
        "d2": d2,
        "rho": rho,
        "arg": np.arctan2(q0[..., 1], q0[..., 0]),
        "theta_p": np.arctan2(-np.sum(d1 * u, -1), np.sum(d1 * n, -1)),
        "tangent": tangent,
        "normal": normal,
        "kappa": curvature(d1, d2),
        "speed": speed,
        "dT_ds": central_difference(lambda x: frame(x, 0), t, h) / speed[..., None],
        "dN_ds": central_difference(lambda x: frame(x, 1), t, h) / speed[..., None],
    }
