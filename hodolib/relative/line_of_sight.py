"""Line-of-sight ("look") angles between two satellites in one orbital plane (Eades 1972,
Appendix C and Section II.14).

Angles are measured in the orbital plane, from a particle's local forward horizon (the
direction of circular motion, ``e_phi``), *clockwise* -- against the motion, towards the
local vertical ``e_r`` -- to the other particle (Eades's Figs. C.1 and C.2):

``chi_los``
    at the target T, from ``e_y`` towards ``e_x``, to the interceptor (eq. C.3):
    ``chi_los = atan2(x, y)``, in (-pi, pi];
``chi_LOS``
    at the interceptor I, from ``e_phi_I`` towards ``e_r_I``, to the target (eq. C.4):
    ``chi_LOS = pi + delta_phi + chi_los`` reduced to [0, 2 pi), with ``delta_phi =
    phi_I - phi_T = atan2(y, r_T + x)`` (eq. C.2).

Eades writes the arctangents of one argument; they give the right angle only where
``y > 0`` (the interceptor ahead). The two-argument arctangent used here is right
everywhere. ``(x, y)`` are the Cartesian relative coordinates of
:mod:`hodolib.relative.motion` and ``(lambda, sigma)`` the dimensionless shell coordinates
of :mod:`hodolib.relative.shell_coordinates`; the functions take the dimensionless ``(xi, eta) =
(x, y) / r_T`` (the angles do not depend on the scale).
"""

import numpy as np

from hodolib.twobody.validation import finite, in_range, vectors

__all__ = [
    "angular_offset",
    "line_of_sight_from_positions",
    "los_from_interceptor",
    "los_from_interceptor_shell",
    "los_from_target",
]

TWO_PI = 2.0 * np.pi


def angular_offset(xi, eta):
    """Difference of polar angles ``delta_phi = phi_I - phi_T = atan2(eta, 1 + xi)`` (C.2).

    Parameters
    ----------
    xi, eta : array_like
        Dimensionless radial and along-track offsets ``x / r_T``, ``y / r_T``; not both
        ``xi = -1`` and ``eta = 0`` (the centre of attraction).

    Returns
    -------
    ndarray
        ``delta_phi`` in (-pi, pi].

    Examples
    --------
    >>> round(float(angular_offset(-1.0, 1.0)), 12)
    1.570796326795
    """
    xi, eta = np.broadcast_arrays(finite("xi", xi), finite("eta", eta))
    if ((xi == -1.0) & (eta == 0.0)).any():
        raise ValueError("(xi, eta) = (-1, 0) is the centre of attraction")
    return np.arctan2(eta, 1.0 + xi)


def los_from_target(xi, eta):
    """Look angle at the target to the interceptor, ``chi_los = atan2(xi, eta)`` (C.3).

    Measured from the target's forward horizon ``e_y`` clockwise (towards ``e_x``).

    Parameters
    ----------
    xi, eta : array_like
        Dimensionless offsets of the interceptor, not both zero.

    Returns
    -------
    ndarray
        ``chi_los`` in (-pi, pi].

    Examples
    --------
    Above and behind the target the angle is obtuse (Eades's ``atan(x/y)`` gives -45 deg):

    >>> round(float(np.degrees(los_from_target(1e-3, -1e-3))), 9)
    135.0
    """
    xi, eta = np.broadcast_arrays(finite("xi", xi), finite("eta", eta))
    if ((xi == 0.0) & (eta == 0.0)).any():
        raise ValueError("the line of sight is undefined at zero separation (xi = eta = 0)")
    return np.arctan2(xi, eta)


def los_from_interceptor(xi, eta):
    """Look angle at the interceptor to the target, ``chi_LOS = pi + delta_phi + chi_los``
    (C.4b), reduced to [0, 2 pi).

    Parameters
    ----------
    xi, eta : array_like
        Dimensionless Cartesian offsets of the interceptor, not both zero.

    Returns
    -------
    ndarray
        ``chi_LOS`` in [0, 2 pi): in (pi, 2 pi) when the target is below the interceptor's
        local horizon.

    Examples
    --------
    Directly above the target the interceptor looks straight down (270 deg clockwise
    from its forward horizon):

    >>> round(float(np.degrees(los_from_interceptor(1e-3, 0.0))), 9)
    270.0
    """
    chi_los = los_from_target(xi, eta)
    return np.mod(np.pi + angular_offset(xi, eta) + chi_los, TWO_PI)


def los_from_interceptor_shell(lam, sigma):
    """Look angle at the interceptor to the target from the dimensionless shell coordinates,
    ``chi_LOS = pi + sigma + atan2((1 + lambda) cos sigma - 1, (1 + lambda) sin sigma)``
    (C.8), reduced to [0, 2 pi).

    Parameters
    ----------
    lam : array_like
        ``lambda = rho / r_T``, > -1.
    sigma : array_like
        ``sigma = s / r_T = delta_phi``, radians, in [-pi, pi].

    Returns
    -------
    ndarray
        ``chi_LOS`` in [0, 2 pi).

    Examples
    --------
    >>> round(float(np.degrees(los_from_interceptor_shell(1e-3, 0.0))), 9)
    270.0
    """
    lam = in_range("lam", lam, -1.0, np.inf, low_open=True)
    sigma = in_range("sigma", sigma, -np.pi, np.pi)
    lam, sigma = np.broadcast_arrays(lam, sigma)
    if ((lam == 0.0) & (sigma == 0.0)).any():
        raise ValueError("the line of sight is undefined at zero separation (lam = sigma = 0)")
    x = (1.0 + lam) * np.cos(sigma) - 1.0
    y = (1.0 + lam) * np.sin(sigma)
    return np.mod(np.pi + sigma + np.arctan2(x, y), TWO_PI)


def line_of_sight_from_positions(r_interceptor, r_target, normal):
    """Both look angles computed directly from the two position vectors.

    At each particle the local frame is ``e_r = r / |r|`` and ``e_phi = n x e_r`` (``n``
    the unit normal of the orbital plane, along the target's angular momentum); the angle
    to the other particle is ``atan2(d . e_r, d . e_phi)``, ``d`` the direction to it.

    Parameters
    ----------
    r_interceptor, r_target : array_like
        Positions, shape (..., 3), in any frame; both in the plane normal to ``normal``.
    normal : array_like
        Orbit normal, shape (..., 3), any length > 0.

    Returns
    -------
    chi_los, chi_LOS : ndarray
        The angle at the target, in (-pi, pi], and at the interceptor, in [0, 2 pi).

    Examples
    --------
    >>> los, LOS = line_of_sight_from_positions([1.1, 0, 0], [1.0, 0, 0], [0, 0, 1.0])
    >>> round(float(np.degrees(los)), 9), round(float(np.degrees(LOS)), 9)
    (90.0, 270.0)
    """
    r_i = vectors("r_interceptor", r_interceptor, dims=(3,))
    r_t = vectors("r_target", r_target, dims=(3,))
    nrm = vectors("normal", normal, dims=(3,))
    length = np.linalg.norm(nrm, axis=-1, keepdims=True)
    if (length == 0.0).any():
        raise ValueError("normal must be a nonzero vector")
    nrm = nrm / length
    d = r_i - r_t

    def angle(r, to_other):
        e_r = r / np.linalg.norm(r, axis=-1, keepdims=True)
        e_phi = np.cross(nrm, e_r)
        return np.arctan2(np.sum(to_other * e_r, -1), np.sum(to_other * e_phi, -1))

    return angle(r_t, d), np.mod(angle(r_i, -d), TWO_PI)
