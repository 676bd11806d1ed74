"""The inverse hodograph transforms (Altman, Section 4.4).

An inverse transform takes a point of a higher space of the orbit (acceleration or
velocity), with what is measurable there, to the corresponding point of a lower one
without quadrature. With the maps of :mod:`hodolib.hodograph.complex_maps` (position
``z = x + i y``, velocity ``w = u + i v = C V``, acceleration ``q = l + i d``):

- IT3, acceleration to position (eq. 4-57C): ``z = sqrt(mu / |q|) exp[i (phi_q - pi)]``,
  the radius from the inverse-square law and the direction opposite the acceleration;
- IT2, acceleration to velocity (eq. 4-64B): ``w = (1/2) sqrt(mu |q| (4 + tan**2
  theta')) exp{i [phi_q - pi/2 - arctan(tan theta' / 2)]}``, with ``theta'`` the
  tangent angle of the acceleration hodograph (:func:`hodograph_tangent_angle`, ``tan
  theta' = 2 tan theta``, eq. 4-62);
- IT1, velocity to position (eq. 4-67A): ``z = mu (1 + i v') / (v - u v')``, ``v'`` the
  slope of the velocity map.

Tangents are given as directions, complex numbers of any length and either orientation,
so that the transforms hold where a slope is infinite. The report's modulus-argument form
of IT1 (4-67B, 4-67C) and its root forms of IT3 (4-52D, 4-54C, 4-57A) lose a sign on half
the orbit; the functions here hold everywhere (see the chapter of Section 4.4). A whole
orbit can carry an apsidal angle: every transform commutes with the turn ``exp(i Psi)``.

Units are any consistent set, ``mu`` 1 by default.
"""

import numpy as np

from hodolib.hodograph.parameters import _out
from hodolib.twobody.validation import complex_finite, nonzero, positive

__all__ = [
    "hodograph_tangent_angle",
    "it1_velocity_to_position",
    "it2_acceleration_to_velocity",
    "it3_acceleration_to_position",
]


def _moment(w, tangent):
    """``Im(conj(tangent) w)``, nonzero: the tangent line must miss the origin."""
    w, tangent = np.broadcast_arrays(w, tangent)
    nonzero("tangent", tangent, "a tangent direction needs a length")
    moment = np.imag(np.conj(tangent) * w)
    bad = moment == 0
    if bad.any():
        raise ValueError(
            f"the tangent line at w = {complex(w[bad].ravel()[0])!r} must not pass through "
            f"the origin (direction {complex(tangent[bad].ravel()[0])!r}): v - u v' = 0 is no "
            "point of a conic of finite radius"
        )
    return tangent, moment


def hodograph_tangent_angle(q, tangent):
    """The tangent angle ``theta'`` of the acceleration hodograph at ``q``.

    The angle from the perpendicular to the polar ``q`` (its direction of increasing
    argument, ``i q / |q|``) to the tangent line, ``arctan(Im s / Re s)`` with ``s =
    tangent / (i q)``; in (-pi/2, pi/2), independent of the tangent's length and
    orientation. For the ballistic hodograph ``rho = (C**2 / mu)(C + R cos phi)**2``
    it is ``tan theta' = -rho' / rho = 2 tan theta`` (eq. 4-62, Figure 3-8).

    Parameters
    ----------
    q : array_like of complex
        Points of the acceleration hodograph, nonzero.
    tangent : array_like of complex
        Its tangent directions there, not along ``q``.

    Returns
    -------
    ndarray

    Raises
    ------
    ValueError
        Where ``q`` or the tangent is zero, or the tangent is radial (``theta' = +-pi/2``).

    Examples
    --------
    At phi = 90 degrees on O1 (C = 1, R = 0.5) the flight-path angle is arctan(0.5):

    >>> from hodolib.hodograph.complex_maps import acceleration_map
    >>> h = 1e-6
    >>> q = acceleration_map(1.0, 0.5, np.pi / 2 + np.array([-h, 0.0, h]))
    >>> round(float(np.tan(hodograph_tangent_angle(q[1], q[2] - q[0]))), 9)
    1.0
    >>> hodograph_tangent_angle(1.0, 2.0)
    Traceback (most recent call last):
    ...
    ValueError: tangent must not be along q (theta' = +-pi/2); got q = (1+0j), tangent = (2+0j)
    """
    q = complex_finite("q", q)
    tangent = complex_finite("tangent", tangent)
    q, tangent = np.broadcast_arrays(q, tangent)
    nonzero("q", q, "the acceleration of a finite orbit")
    nonzero("tangent", tangent, "a tangent direction needs a length")
    s = tangent * np.conj(1j * q)
    bad = s.real == 0
    if bad.any():
        raise ValueError(
            "tangent must not be along q (theta' = +-pi/2); got "
            f"q = {complex(q[bad].ravel()[0])!r}, tangent = {complex(tangent[bad].ravel()[0])!r}"
        )
    return _out(np.arctan(s.imag / s.real))


def it3_acceleration_to_position(q, mu=1.0):
    """IT3: the position ``z`` of the ballistic acceleration ``q``.

    ``z = sqrt(mu / |q|) exp[i (phi_q - pi)] = -sqrt(mu / |q|) q / |q|`` (eqs. 4-57C,
    4-52E, 4-54D): no slope is needed.

    Parameters
    ----------
    q : array_like of complex
        Points of the acceleration map, nonzero.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    complex ndarray

    Examples
    --------
    >>> it3_acceleration_to_position(np.array([-0.25, -1j]))
    array([2.+0.j, 0.+1.j])
    >>> it3_acceleration_to_position(0.0)
    Traceback (most recent call last):
    ...
    ValueError: q must not be 0 (the acceleration of a finite orbit); got 0j
    """
    q = complex_finite("q", q)
    mu = positive("mu", mu)
    nonzero("q", q, "the acceleration of a finite orbit")
    size = np.abs(q)
    return _out(-np.sqrt(mu / size) * q / size)


def it2_acceleration_to_velocity(q, tangent, mu=1.0):
    """IT2: the velocity map point ``w = C V`` of the acceleration ``q`` and its tangent.

    ``w = (1/2) sqrt(mu |q| (4 + tan**2 theta')) exp{i [phi_q - pi/2 - arctan(tan theta'
    / 2)]}`` (eq. 4-64B), evaluated as ``w = -(1/2) sqrt(mu |q|) (tan theta' + 2 i) q /
    |q|``, whose components are (4-60E) and (4-63D).

    Parameters
    ----------
    q : array_like of complex
        Points of the ballistic acceleration hodograph, nonzero.
    tangent : array_like of complex
        Its tangent directions there (any length and orientation).
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    complex ndarray

    Examples
    --------
    >>> from hodolib.hodograph.complex_maps import acceleration_map, velocity_map
    >>> phi = np.array([0.3, 2.0, 4.0])
    >>> q = acceleration_map(1.0, 0.5, phi)
    >>> h = 1e-5
    >>> dq = acceleration_map(1.0, 0.5, phi + h) - acceleration_map(1.0, 0.5, phi - h)
    >>> bool(np.allclose(it2_acceleration_to_velocity(q, dq), velocity_map(1.0, 0.5, phi)))
    True
    """
    q = complex_finite("q", q)
    mu = positive("mu", mu)
    tan_tp = np.tan(hodograph_tangent_angle(q, tangent))
    q = np.broadcast_to(q, np.shape(tan_tp))
    size = np.abs(q)
    return _out(-0.5 * np.sqrt(mu * size) * (tan_tp + 2j) * q / size)


def it1_velocity_to_position(w, tangent, mu=1.0):
    """IT1: the position ``z`` of the velocity map point ``w`` and its tangent.

    ``z = mu (1 + i v') / (v - u v')`` (eq. 4-67A); with the tangent direction ``s = a + i
    b`` of the velocity map (``v' = b / a``), ``z = mu s / Im(conj(s) w)``, which holds
    where the slope is infinite too.

    Parameters
    ----------
    w : array_like of complex
        Points ``u + i v`` of the velocity map.
    tangent : array_like of complex
        Its tangent directions there.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    complex ndarray

    Raises
    ------
    ValueError
        If a tangent is zero or its line passes through the origin (a parabola's or
        hyperbola's velocity map at an asymptote).

    Examples
    --------
    >>> from hodolib.hodograph.complex_maps import position_map, velocity_map
    >>> phi = np.array([0.0, np.pi / 2, 3.0])
    >>> w = velocity_map(1.0, 0.5, phi)
    >>> bool(np.allclose(it1_velocity_to_position(w, np.exp(1j * phi)),
    ...                  position_map(1.0, 0.5, phi)))
    True
    """
    w = complex_finite("w", w)
    tangent = complex_finite("tangent", tangent)
    mu = positive("mu", mu)
    tangent, moment = _moment(w, tangent)
    return _out(mu * tangent / moment)
