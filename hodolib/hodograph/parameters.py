"""Hodograph parameters of a planar Kepler motion (Altman, Section 1.3).

Altman describes the ballistic orbit in its plane by the hodograph parameters ``C`` and
``R`` (speeds), the apsidal angle ``Psi`` and the true anomaly ``phi``, instead of the
conic elements ``p``, ``e``, ``omega``, ``nu``. The dictionary is

- ``C = mu / (l/m)`` (eq. 1-14), ``R = sqrt(h/m + C**2)`` (eq. 1-15), ``e = R / C``
  (eq. 1-16), with ``l/m = X Ydot - Y Xdot`` the angular momentum and ``h/m = V**2 - 2 mu
  / r`` the energy constant (twice the energy), both per unit mass (eqs. 1-3, 1-4A);
- ``r = mu / (C (C + R cos phi))`` (eq. 1-17), so ``p = mu / C**2``;
- ``nu = phi + Psi``, the polar angle of the radius vector from the X axis;
- ``V_r = R sin phi``, ``V_nu = C + R cos phi`` (eqs. 1-19, 1-20) and the flight-path
  angle ``theta = atan2(V_r, V_nu)``.

The conversions call :mod:`hodolib.twobody.conics` (``state_to_elements``,
``perifocal_state``) and add only Altman's names and frame. Motion is counterclockwise
(``l/m > 0``), as in the report; states are planar, shape (..., 2).

In three dimensions (Figure 1-1) the orbital plane is placed by two orientation angles:
its inclination ``i`` to the equatorial (X, Y) plane and the direction angle ``Omega`` of
its line of nodes from the X axis. The plane-imbedded system has its X axis on the line of
nodes, so that ``Psi`` and ``nu`` are referred to the nodes (:func:`oriented_state`,
:func:`oriented_parameters`).
"""

from typing import NamedTuple

import numpy as np

from hodolib.twobody.conics import perifocal_state, state_to_elements
from hodolib.twobody.validation import eccentricity, finite, in_range, positive, vectors

__all__ = [
    "HodographParameters",
    "OrientedParameters",
    "angular_momentum_constant",
    "conic_to_hodograph",
    "energy_constant",
    "hodograph_parameters",
    "hodograph_state",
    "hodograph_to_conic",
    "oriented_parameters",
    "oriented_state",
]


class HodographParameters(NamedTuple):
    """Altman's description of a planar state, returned by :func:`hodograph_parameters`.

    Attributes
    ----------
    C : ndarray
        Magnitude of the velocity parameter vector C (turning with the radius), ``mu / ell``.
    R : ndarray
        Magnitude of the velocity parameter vector R (inertially fixed), ``e C``.
    Psi : ndarray
        Apsidal angle: direction of periapsis from the X axis, in [0, 2 pi). Zero for a
        circular orbit, whose apsidal line is undefined.
    phi : ndarray
        True anomaly, the angle of the radius from the apsidal line, in (-pi, pi].
    nu : ndarray
        Polar angle of the radius vector from the X axis, in (-pi, pi]; ``nu = phi + Psi``
        modulo 2 pi.
    theta : ndarray
        Flight-path angle, of the velocity above the local horizon, in (-pi/2, pi/2).
    ell : ndarray
        Angular momentum per unit mass, ``l/m = r V_nu`` (eqs. 1-3, 1-7A).
    h : ndarray
        Energy constant per unit mass, ``h/m = V**2 - 2 mu / r`` (eq. 1-4A).
    """

    C: np.ndarray
    R: np.ndarray
    Psi: np.ndarray
    phi: np.ndarray
    nu: np.ndarray
    theta: np.ndarray
    ell: np.ndarray
    h: np.ndarray


def _out(x):
    return x[()] if isinstance(x, np.ndarray) else x


def _hodograph_args(C, R, phi):
    """Check hodograph arguments and return them broadcast, with ``V_nu = C + R cos phi``.

    A private helper shared with :mod:`hodolib.hodograph.velocity`: C > 0, R >= 0, phi
    finite and, for R >= C (parabola, hyperbola), strictly inside the asymptotes.
    """
    C = positive("C", C)
    R = in_range("R", R, 0.0)
    phi = finite("phi", phi)
    try:
        C, R, phi = np.broadcast_arrays(C, R, phi)
    except ValueError:
        raise ValueError(
            f"C, R and phi must broadcast together; got shapes {C.shape}, {R.shape}, {phi.shape}"
        ) from None
    v_nu = C + R * np.cos(phi)
    bad = v_nu <= 0.0
    if bad.any():
        cb, rb, pb = (float(a[bad].ravel()[0]) for a in (C, R, phi))
        raise ValueError(
            "phi must satisfy C + R cos(phi) > 0, i.e. lie strictly inside the asymptotes "
            f"|phi| < arccos(-C/R) = {np.arccos(-cb / rb):.6g} for C = {cb:.6g}, "
            f"R = {rb:.6g}; got phi = {pb!r}"
        )
    return C, R, phi, v_nu


def hodograph_parameters(r, v, mu=1.0):
    """Hodograph parameters (C, R, Psi, phi, ...) of a planar state.

    Parameters
    ----------
    r, v : array_like
        Position (X, Y) and velocity (Xdot, Ydot) in the plane-imbedded system, shape
        (..., 2), broadcast together. The motion must be counterclockwise: ``X Ydot - Y
        Xdot > 0``.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    HodographParameters
        ``(C, R, Psi, phi, nu, theta, ell, h)``, each of the batch shape.

    Raises
    ------
    ValueError
        For bad shapes, r = 0, mu <= 0, a rectilinear state, or clockwise motion.

    Notes
    -----
    ``R`` is computed as ``e C`` from the eccentricity vector rather than as
    ``sqrt(h/m + C**2)`` (eq. 1-15), which loses half the digits near a circular orbit.

    Examples
    --------
    Altman's reference ellipse C = 1, R = 0.5 at periapsis (r = mu / (C (C + R)) = 2/3),
    and the same orbit at phi = 90 degrees, where V_r = R and V_nu = C:

    >>> hp = hodograph_parameters([2 / 3, 0.0], [0.0, 1.5])
    >>> [round(float(x), 12) for x in (hp.C, hp.R, hp.Psi, hp.phi, hp.theta, hp.ell, hp.h)]
    [1.0, 0.5, 0.0, 0.0, 0.0, 1.0, -0.75]
    >>> hp = hodograph_parameters([0.0, 1.0], [-1.0, 0.5])
    >>> round(float(hp.phi), 12), round(float(hp.nu), 12), round(float(hp.theta), 12)
    (1.570796326795, 1.570796326795, 0.463647609001)
    >>> hodograph_parameters([1.0, 0.0], [0.0, -1.0])
    Traceback (most recent call last):
    ...
    ValueError: the motion must be counterclockwise, X Ydot - Y Xdot > 0; got -1.0
    """
    r = vectors("r", r, dims=(2,))
    v = vectors("v", v, dims=(2,))
    mu = positive("mu", mu)
    el = state_to_elements(r, v, mu)
    r, v = np.broadcast_arrays(r, v)
    ell = r[..., 0] * v[..., 1] - r[..., 1] * v[..., 0]
    bad = ell <= 0.0
    if bad.any():
        raise ValueError(
            "the motion must be counterclockwise, X Ydot - Y Xdot > 0; "
            f"got {float(ell[bad].ravel()[0])!r}"
        )
    rn = np.hypot(r[..., 0], r[..., 1])
    v_r = np.sum(r * v, axis=-1) / rn
    v_nu = ell / rn
    C = mu / ell
    fields = np.broadcast_arrays(
        C,
        el.e * C,
        el.argp,
        el.nu,
        np.arctan2(r[..., 1], r[..., 0]),
        np.arctan2(v_r, v_nu),
        ell,
        np.sum(v * v, axis=-1) - 2.0 * mu / rn,
    )
    return HodographParameters(*(_out(np.array(f)) for f in fields))


def hodograph_state(C, R, Psi, phi, mu=1.0):
    """Planar position and velocity from the hodograph parameters.

    ``r = mu / (C (C + R cos phi))`` along ``nu = phi + Psi`` (eq. 1-17) and ``V = C j_nu +
    R (-sin Psi, cos Psi)`` (eqs. 1-24A, 1-25A).

    Parameters
    ----------
    C : array_like
        Velocity parameter C, > 0.
    R : array_like
        Velocity parameter R, >= 0.
    Psi : array_like
        Apsidal angle from the X axis.
    phi : array_like
        True anomaly; for R >= C strictly inside the asymptotes, C + R cos phi > 0.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    r, v : ndarray
        Each of shape ``broadcast(C, R, Psi, phi, mu).shape + (2,)``.

    Examples
    --------
    >>> r, v = hodograph_state(1.0, 0.5, 0.0, np.array([0.0, np.pi]))
    >>> np.round(r, 12) + 0.0
    array([[ 0.66666667,  0.        ],
           [-2.        ,  0.        ]])
    >>> np.round(v, 12) + 0.0
    array([[ 0. ,  1.5],
           [ 0. , -0.5]])
    >>> hodograph_state(1.0, 2.0, 0.0, 2.5)
    Traceback (most recent call last):
    ...
    ValueError: phi must satisfy C + R cos(phi) > 0, i.e. lie strictly inside the asymptotes |phi| < arccos(-C/R) = 2.0944 for C = 1, R = 2; got phi = 2.5
    """  # noqa: E501
    C, R, phi, _ = _hodograph_args(C, R, phi)
    Psi = finite("Psi", Psi)
    mu = positive("mu", mu)
    C, R, phi, Psi, mu = np.broadcast_arrays(C, R, phi, Psi, mu)
    rp, vp = perifocal_state(mu / C**2, eccentricity(R / C, name="R/C"), phi, mu)
    c, s = np.cos(Psi)[..., None], np.sin(Psi)[..., None]

    def turn(w):
        return np.stack(
            [
                c[..., 0] * w[..., 0] - s[..., 0] * w[..., 1],
                s[..., 0] * w[..., 0] + c[..., 0] * w[..., 1],
            ],
            axis=-1,
        )

    return turn(rp), turn(vp)


class OrientedParameters(NamedTuple):
    """A state in space as Altman describes it, returned by :func:`oriented_parameters`.

    Attributes
    ----------
    planar : HodographParameters
        The hodograph parameters in the plane-imbedded system (X axis on the line of
        nodes, Z along the angular momentum).
    inclination : ndarray
        Incidence angle ``i`` of the orbital plane on the equatorial plane, in [0, pi].
    node : ndarray
        Direction angle ``Omega`` of the ascending node from the X axis, in [0, 2 pi);
        zero for an equatorial orbit, whose line of nodes is undefined.
    """

    planar: HodographParameters
    inclination: np.ndarray
    node: np.ndarray


def _plane_axes(inclination, node):
    """The plane-imbedded X, Y axes in inertial components: the nodes and 90 deg on."""
    ci, si = np.cos(inclination), np.sin(inclination)
    cn, sn = np.cos(node), np.sin(node)
    nodes = np.stack([cn, sn, np.zeros_like(cn)], axis=-1)
    normal = np.stack([-sn * ci, cn * ci, si], axis=-1)
    return nodes, normal


def oriented_state(C, R, Psi, phi, inclination, node, mu=1.0):
    """Inertial position and velocity in space from the hodograph parameters.

    The planar state of :func:`hodograph_state`, with ``Psi`` referred to the line of
    nodes, is carried into the inertial (X, Y, Z) system by the orientation of its plane:
    the plane-imbedded X axis lies on the ascending node at ``node`` from the inertial X
    axis, and the plane is inclined by ``inclination`` about it (Figure 1-1).

    Parameters
    ----------
    C, R, Psi, phi : array_like
        As for :func:`hodograph_state`; ``Psi`` from the ascending node.
    inclination : array_like
        Inclination of the orbital plane, in [0, pi].
    node : array_like
        Direction angle of the ascending node, finite.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    r, v : ndarray
        Each of shape ``broadcast(...).shape + (3,)``.

    Examples
    --------
    The reference ellipse at periapsis, its plane inclined by 90 degrees about the X axis:

    >>> r, v = oriented_state(1.0, 0.5, 0.0, 0.0, np.pi / 2, 0.0)
    >>> np.round(r, 12) + 0.0, np.round(v, 12) + 0.0
    (array([0.66666667, 0.        , 0.        ]), array([0. , 0. , 1.5]))
    >>> oriented_state(1.0, 0.5, 0.0, 0.0, 4.0, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: inclination must lie in [0, 3.14159]; got 4.0
    """
    inclination = in_range("inclination", inclination, 0.0, np.pi)
    node = finite("node", node)
    r, v = hodograph_state(C, R, Psi, phi, mu)
    nodes, normal = _plane_axes(inclination, node)

    def embed(w):
        return w[..., :1] * nodes + w[..., 1:] * normal

    return embed(r), embed(v)


def oriented_parameters(r, v, mu=1.0):
    """Hodograph parameters and plane orientation of a state in space.

    The inverse of :func:`oriented_state`: the inclination and node come from the angular
    momentum ``r x v``, and the state, turned into its plane-imbedded system, gives the
    planar parameters of :func:`hodograph_parameters`.

    Parameters
    ----------
    r, v : array_like
        Inertial position and velocity, shape (..., 3), not collinear.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    OrientedParameters

    Examples
    --------
    >>> r, v = oriented_state(1.0, 0.5, 0.3, 1.0, 0.4, 2.0)
    >>> op = oriented_parameters(r, v)
    >>> [round(float(x), 12) for x in (op.planar.C, op.planar.R, op.planar.Psi,
    ...                                 op.planar.phi, op.inclination, op.node)]
    [1.0, 0.5, 0.3, 1.0, 0.4, 2.0]
    >>> oriented_parameters([1.0, 0.0, 0.0], [2.0, 0.0, 0.0])
    Traceback (most recent call last):
    ...
    ValueError: r and v must not be collinear (no orbital plane); got |r x v| = 0.0
    """
    r = vectors("r", r, dims=(3,))
    v = vectors("v", v, dims=(3,))
    r, v = np.broadcast_arrays(r, v)
    h = np.cross(r, v)
    hn = np.linalg.norm(h, axis=-1)
    scale = np.linalg.norm(r, axis=-1) * np.linalg.norm(v, axis=-1)
    flat = hn <= 1e-14 * scale
    if flat.any():
        raise ValueError(
            "r and v must not be collinear (no orbital plane); "
            f"got |r x v| = {float(hn[flat].ravel()[0])!r}"
        )
    inclination = np.arccos(np.clip(h[..., 2] / hn, -1.0, 1.0))
    # the ascending node is along z x h; an equatorial plane has none, and takes node 0
    node = np.where(
        np.hypot(h[..., 0], h[..., 1]) > 1e-14 * hn,
        np.mod(np.arctan2(h[..., 0], -h[..., 1]), 2 * np.pi),
        0.0,
    )
    nodes, normal = _plane_axes(inclination, node)

    def flatten(w):
        return np.stack([np.sum(w * nodes, -1), np.sum(w * normal, -1)], axis=-1)

    planar = hodograph_parameters(flatten(r), flatten(v), mu)
    return OrientedParameters(planar, _out(np.array(inclination)), _out(np.array(node)))


def hodograph_to_conic(C, R, mu=1.0):
    """Conic parameters of the orbit with hodograph parameters C, R.

    ``p = mu / C**2`` and ``e = R / C`` (eqs. 1-16, 1-17); ``a = mu / (C**2 - R**2)``,
    positive for an ellipse, negative for a hyperbola, ``inf`` for the parabola R = C.

    Parameters
    ----------
    C : array_like
        Velocity parameter C, > 0.
    R : array_like
        Velocity parameter R, >= 0.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    p, e, a : ndarray
        Semi-latus rectum, eccentricity, semi-major axis.

    Examples
    --------
    Altman's reference ellipse:

    >>> p, e, a = hodograph_to_conic(1.0, 0.5)
    >>> float(p), float(e), round(float(a), 12)
    (1.0, 0.5, 1.333333333333)
    >>> float(hodograph_to_conic(1.0, 1.0)[2])
    inf
    """
    C = positive("C", C)
    R = in_range("R", R, 0.0)
    mu = positive("mu", mu)
    C, R, mu = np.broadcast_arrays(C, R, mu)
    e = eccentricity(R / C, name="R/C")
    gap = (C - R) * (C + R)
    with np.errstate(divide="ignore"):
        a = np.where(gap == 0.0, np.inf, mu / np.where(gap == 0.0, 1.0, gap))
    return _out(mu / C**2), _out(e), _out(a)


def conic_to_hodograph(p, e, mu=1.0):
    """Hodograph parameters C, R of the conic with semi-latus rectum p, eccentricity e.

    ``C = sqrt(mu / p)`` (the inverse of ``p = mu / C**2``) and ``R = e C`` (eq. 1-16).

    Parameters
    ----------
    p : array_like
        Semi-latus rectum, > 0.
    e : array_like
        Eccentricity, >= 0.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    C, R : ndarray

    Examples
    --------
    >>> C, R = conic_to_hodograph(1.0, 0.5)
    >>> float(C), float(R)
    (1.0, 0.5)
    >>> conic_to_hodograph(1.0, -0.1)
    Traceback (most recent call last):
    ...
    ValueError: e must lie in [0, inf) for a conic; got -0.1
    """
    p = positive("p", p)
    e = eccentricity(e)
    mu = positive("mu", mu)
    C = np.sqrt(mu / p)
    C, e = np.broadcast_arrays(C, e)
    return _out(C), _out(e * C)


def angular_momentum_constant(C, mu=1.0):
    """Angular momentum per unit mass ``l/m = mu / C`` (eq. 1-14 solved for l/m).

    Examples
    --------
    >>> float(angular_momentum_constant(0.5, mu=2.0))
    4.0
    """
    return _out(positive("mu", mu) / positive("C", C))


def energy_constant(C, R):
    """Energy constant per unit mass ``h/m = R**2 - C**2`` (eq. 1-15), ``V**2 - 2 mu / r``.

    Negative for an ellipse (R < C), zero for the parabola, positive for a hyperbola.
    Evaluated as ``(R - C) (R + C)``, exact at the parabola.

    Examples
    --------
    >>> float(energy_constant(1.0, 0.5)), float(energy_constant(1.0, 1.0))
    (-0.75, 0.0)
    """
    C = positive("C", C)
    R = in_range("R", R, 0.0)
    return _out((R - C) * (R + C))
