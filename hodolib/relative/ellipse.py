"""Geometry of the in-plane relative motion of the linear solution: the drifting
relative-motion ellipse and its hodograph (Eades 1972, Sections II.1 to II.3).

Conventions are those of :mod:`hodolib.relative.motion`: the interceptor is measured
relative to a target on a circular orbit, ``xi`` radial (outward), ``eta`` along-track
(ahead), ``zeta`` out of plane, in Eades's dimensionless variables (eq. A.31): lengths over
the target radius ``r_T``, rates over the circular speed ``r_T n``, primes meaning
``d / d phi_T`` with ``phi_T = n t`` the angle swept by the target. A state is the array
``(xi, eta, zeta, xi', eta', zeta')`` of shape (..., 6); only its in-plane components
``xi_0, eta_0, xi'_0, eta'_0`` enter here.

The in-plane linear solution (eq. A.33) is a point running clockwise, once per target
revolution, around an ellipse whose centre drifts along the track::

    xi  = xi_c + K_2 cos(phi_T + K_3)
    eta = eta_c + eta_drift phi_T - 2 K_2 sin(phi_T + K_3)

with centre ``(xi_c, eta_c) = (2 (2 xi_0 + eta'_0), eta_0 - 2 xi'_0)``, drift rate
``eta_drift = -3 (2 xi_0 + eta'_0) = -3 xi_c / 2``, radial semi-axis
``K_2 = sqrt(xi'_0**2 + (3 xi_0 + 2 eta'_0)**2)`` and along-track semi-axis ``2 K_2``.
Eades prints the centre (II.1a), the drift (II.2) and the hodograph centre (II.13) with
``xi'_0`` for ``xi_0``; the forms here are the corrected ones, derived from the equations
of motion.
"""

import numpy as np

from hodolib.twobody.validation import finite, vectors

__all__ = [
    "RELATIVE_ELLIPSE_ECCENTRICITY",
    "along_track_drift",
    "centred_ellipse_state",
    "ellipse_centre",
    "equal_period_along_track_rate",
    "ellipse_phase",
    "ellipse_semi_axes",
    "relative_velocity_centre",
    "relative_velocity",
    "in_plane_amplitude",
    "loop_ratio",
    "no_drift_along_track_rate",
    "relative_ellipse_position",
]

#: Eccentricity of every relative-motion ellipse and hodograph, ``sqrt(3) / 2`` (eq. II.6):
#: the semi-axes are in the ratio 1:2 whatever the initial state.
RELATIVE_ELLIPSE_ECCENTRICITY = float(np.sqrt(3.0) / 2.0)


def _in_plane(state0):
    state0 = vectors("state0", state0, dims=(6,))
    return state0[..., 0], state0[..., 1], state0[..., 3], state0[..., 4]


def _with_phase(state0, phi_T):
    """In-plane initial values and phi_T broadcast together (``phi_T`` against the batch)."""
    xi0, eta0, xip0, etap0 = _in_plane(state0)
    phi_T = finite("phi_T", phi_T)
    try:
        shape = np.broadcast_shapes(xi0.shape, phi_T.shape)
    except ValueError:
        raise ValueError(
            f"state0 (batch shape {xi0.shape}) and phi_T {phi_T.shape} must broadcast"
        ) from None
    return [np.broadcast_to(a, shape) for a in (xi0, eta0, xip0, etap0, phi_T)]


def ellipse_centre(state0):
    """Centre ``(xi_c, eta_c)`` of the relative-motion ellipse at ``phi_T = 0`` (eq. II.1,
    corrected).

    ``xi_c = 2 (2 xi_0 + eta'_0)`` and ``eta_c = eta_0 - 2 xi'_0``. The centre then moves
    along the track at the rate :func:`along_track_drift`; ``xi_c`` does not change.

    Parameters
    ----------
    state0 : array_like
        Dimensionless initial states ``(xi, eta, zeta, xi', eta', zeta')``, shape (..., 6).

    Returns
    -------
    ndarray
        ``(xi_c, eta_c)``, shape (..., 2).

    Examples
    --------
    A radial offset alone puts the centre at four times the offset (the interceptor starts
    at the ellipse's lowest point):

    >>> ellipse_centre([1e-3, 0, 0, 0, 0, 0])
    array([0.004, 0.   ])
    >>> ellipse_centre([[0, 0, 0, 1e-3, 0, 0], [0, 0, 0, 0, 1e-3, 0]])
    array([[ 0.   , -0.002],
           [ 0.002,  0.   ]])
    """
    xi0, eta0, xip0, etap0 = _in_plane(state0)
    return np.stack([2.0 * (2.0 * xi0 + etap0), eta0 - 2.0 * xip0], axis=-1)


def along_track_drift(state0):
    """Secular along-track drift rate ``eta_drift = d eta_c / d phi_T`` (eq. II.2,
    corrected): ``-3 (2 xi_0 + eta'_0)``.

    The drift per target revolution is ``2 pi eta_drift``. It is ``-3/2`` of the centre's
    radial offset ``xi_c``: an ellipse centred above the target (on a larger, slower orbit)
    falls behind it. It vanishes when the two orbits have the same semi-major axis to first
    order (:func:`no_drift_along_track_rate`).

    Parameters
    ----------
    state0 : array_like
        Dimensionless initial states, shape (..., 6).

    Returns
    -------
    ndarray
        ``eta_drift``, shape (...,), per radian of ``phi_T``.

    Examples
    --------
    >>> float(along_track_drift([1e-3, 0, 0, 0, 0, 0]))
    -0.006
    >>> along_track_drift([[1e-3, 0, 0, 0, -2e-3, 0], [0, 0, 0, 0, 1e-3, 0]]) + 0.0
    array([ 0.   , -0.003])
    """
    xi0, _, _, etap0 = _in_plane(state0)
    return -3.0 * (2.0 * xi0 + etap0)


def in_plane_amplitude(state0):
    """Amplitude ``K_2 = sqrt(xi'_0**2 + (3 xi_0 + 2 eta'_0)**2)`` of the radial
    oscillation (eq. II.3): the radial semi-axis of the relative-motion ellipse.

    Parameters
    ----------
    state0 : array_like
        Dimensionless initial states, shape (..., 6).

    Returns
    -------
    ndarray
        ``K_2 >= 0``, shape (...,).

    Examples
    --------
    >>> float(in_plane_amplitude([1e-3, 0, 0, 0, 0, 0]))
    0.003
    >>> float(in_plane_amplitude([1e-3, 0, 0, 0, -2e-3, 0]))  # drift-free: sqrt(xi'^2 + xi^2)
    0.001
    """
    xi0, _, xip0, etap0 = _in_plane(state0)
    return np.hypot(xip0, 3.0 * xi0 + 2.0 * etap0)


def ellipse_phase(state0):
    """Phase ``K_3`` of the motion on the ellipse (eq. A.33a):
    ``K_3 = atan2(-xi'_0, -(3 xi_0 + 2 eta'_0))``.

    ``xi - xi_c = K_2 cos(phi_T + K_3)``. For a drift-free state it reduces to
    ``atan2(-xi'_0, xi_0)`` (eq. II.10). The quadrant follows the signs of the numerator and
    the denominator, which Eades's ``tan^-1`` of a quotient leaves open; for ``K_2 = 0``
    (the interceptor at rest at the ellipse centre) the phase is undefined and 0 is returned.

    Parameters
    ----------
    state0 : array_like
        Dimensionless initial states, shape (..., 6).

    Returns
    -------
    ndarray
        ``K_3`` in (-pi, pi], shape (...,).

    Examples
    --------
    >>> float(ellipse_phase([1e-3, 0, 0, 0, 0, 0]))  # starts at the ellipse's lowest point
    3.141592653589793
    >>> float(ellipse_phase([1e-3, 0, 0, 0, -2e-3, 0]))  # drift-free: starts at the top
    0.0
    """
    xi0, _, xip0, etap0 = _in_plane(state0)
    # -0.0 + 0.0 makes atan2 of a vanishing component independent of its zero's sign.
    return np.arctan2(-xip0 + 0.0, -(3.0 * xi0 + 2.0 * etap0) + 0.0)


def ellipse_semi_axes(state0):
    """Semi-axes of the relative-motion ellipse (eq. II.5): radial ``K_2`` and along-track
    ``2 K_2``; their ratio 1:2 fixes the eccentricity ``sqrt(3) / 2`` (eq. II.6).

    Parameters
    ----------
    state0 : array_like
        Dimensionless initial states, shape (..., 6).

    Returns
    -------
    ndarray
        ``(K_2, 2 K_2)``: the radial (minor) and along-track (major) semi-axes, shape (..., 2).

    Examples
    --------
    >>> ellipse_semi_axes([0, 0, 0, 1e-3, 0, 0])
    array([0.001, 0.002])
    """
    k2 = in_plane_amplitude(state0)
    return np.stack([k2, 2.0 * k2], axis=-1)


def no_drift_along_track_rate(xi_0):
    """Initial along-track rate ``eta'_0 = -2 xi_0`` that makes the drift vanish (eq. II.7,
    corrected).

    It gives the interceptor the target's semi-major axis to first order in the
    separation: the relative motion is then periodic, the ellipse centred on the local
    vertical at ``(0, eta_0 - 2 xi'_0)``.

    Parameters
    ----------
    xi_0 : array_like
        Initial dimensionless radial offset.

    Returns
    -------
    ndarray
        ``eta'_0``, shape of ``xi_0``.

    Examples
    --------
    >>> no_drift_along_track_rate([1e-3, -2e-3])
    array([-0.002,  0.004])
    """
    return -2.0 * finite("xi_0", xi_0)


def equal_period_along_track_rate(state0):
    """Initial along-track rate ``eta'_0`` that gives the interceptor exactly the target's
    semi-major axis, so its period: the exact no-drift condition.

    The target is on the circular orbit of unit radius and unit speed (``mu = 1``). The
    interceptor at ``(1 + xi_0, eta_0, zeta_0)`` has the inertial velocity ``(xi'_0 -
    eta_0, 1 + xi_0 + eta'_0, zeta'_0)`` (the relative velocity plus the frame's rotation),
    and its semi-major axis is 1 when its speed squared is ``2 / r_I - 1`` (vis-viva)::

        eta'_0 = sqrt(2 / r_I - 1 - (xi'_0 - eta_0)**2 - zeta'_0**2) - (1 + xi_0)

    the prograde root. Its first-order part is :func:`no_drift_along_track_rate`; the two
    differ at second order in the separation.

    Parameters
    ----------
    state0 : array_like
        Dimensionless initial states, shape (..., 6); their ``eta'_0`` is not used.

    Returns
    -------
    ndarray
        ``eta'_0``, shape ``state0.shape[:-1]``.

    Raises
    ------
    ValueError
        If no prograde orbit of the target's semi-major axis passes through the state
        (the radicand is not positive).

    Examples
    --------
    >>> rate = equal_period_along_track_rate([1e-3, 0, 0, 0, 0, 0])
    >>> round(float(rate), 12), float(no_drift_along_track_rate(1e-3))
    (-0.0019995005, -0.002)
    >>> equal_period_along_track_rate([1.5, 0, 0, 0, 0, 0])
    Traceback (most recent call last):
    ...
    ValueError: no orbit of the target's semi-major axis passes through the state at index 0
    """
    state0 = vectors("state0", state0, dims=(6,))
    xi, eta, zeta, xip, _, zetap = np.moveaxis(state0, -1, 0)
    radius = np.sqrt((1.0 + xi) ** 2 + eta**2 + zeta**2)
    radicand = 2.0 / radius - 1.0 - (xip - eta) ** 2 - zetap**2
    if (radicand <= 0).any():
        k = int(np.flatnonzero(np.ravel(radicand <= 0))[0])
        raise ValueError(
            f"no orbit of the target's semi-major axis passes through the state at index {k}"
        )
    return np.sqrt(radicand) - (1.0 + xi)


def centred_ellipse_state(xi_0, xip_0):
    """Initial state of the drift-free ellipse centred on the target (Section II.2.4):
    ``eta'_0 = -2 xi_0`` (eq. II.7, corrected) and ``eta_0 = 2 xi'_0`` (eq. II.9).

    The motion is then ``xi = xi_0 cos phi_T + xi'_0 sin phi_T``, ``eta = eta_0 cos phi_T +
    eta'_0 sin phi_T`` (eq. II.11): the ellipse of semi-axes ``K_2 = sqrt(xi_0**2 +
    xi'_0**2)`` and ``2 K_2`` about the target.

    Parameters
    ----------
    xi_0, xip_0 : array_like
        Initial dimensionless radial offset ``xi_0`` and radial rate ``xi'_0``, broadcast
        together.

    Returns
    -------
    ndarray
        ``(xi_0, 2 xi'_0, 0, xi'_0, -2 xi_0, 0)``, shape ``broadcast(xi_0, xip_0) + (6,)``.

    Examples
    --------
    >>> centred_ellipse_state(1e-3, 0.0)
    array([ 0.001,  0.   ,  0.   ,  0.   , -0.002,  0.   ])
    >>> ellipse_centre(centred_ellipse_state([1e-3, 0.0], [0.0, 1e-3]))
    array([[0., 0.],
           [0., 0.]])
    """
    xi_0 = finite("xi_0", xi_0)
    xip_0 = finite("xip_0", xip_0)
    try:
        xi_0, xip_0 = np.broadcast_arrays(xi_0, xip_0)
    except ValueError:
        raise ValueError(f"xi_0 {xi_0.shape} and xip_0 {xip_0.shape} must broadcast") from None
    zero = np.zeros_like(xi_0)
    return np.stack([xi_0, 2.0 * xip_0, zero, xip_0, -2.0 * xi_0, zero], axis=-1)


def relative_ellipse_position(state0, phi_T):
    """In-plane relative position on the drifting ellipse (eqs. II.4 with the drift of
    II.2): ``xi = xi_c + K_2 cos(phi_T + K_3)``, ``eta = eta_c + eta_drift phi_T -
    2 K_2 sin(phi_T + K_3)``.

    This is the in-plane part of the linear solution (eq. A.33a), written through the
    ellipse's geometry; :func:`hodolib.relative.motion.cw_propagate` gives the same from
    the state-transition matrix.

    Parameters
    ----------
    state0 : array_like
        Dimensionless initial states, shape (..., 6).
    phi_T : array_like
        Angle swept by the target since the initial state (radians), broadcast against the
        batch shape ``state0.shape[:-1]``.

    Returns
    -------
    ndarray
        ``(xi, eta)``, shape ``broadcast(state0.shape[:-1], phi_T.shape) + (2,)``.

    Examples
    --------
    A radial offset returns to its radius after a revolution, 12 pi xi_0 behind:

    >>> np.round(relative_ellipse_position([1e-3, 0, 0, 0, 0, 0], 2 * np.pi), 12) + 0.0
    array([ 0.001     , -0.03769911])
    >>> relative_ellipse_position(np.zeros(6), np.linspace(0, 1, 5)).shape
    (5, 2)
    """
    xi0, eta0, xip0, etap0, phi_T = _with_phase(state0, phi_T)
    state = np.stack([xi0, eta0, 0 * xi0, xip0, etap0, 0 * xi0], axis=-1)
    centre = ellipse_centre(state)
    k2, k3 = in_plane_amplitude(state), ellipse_phase(state)
    return np.stack(
        [
            centre[..., 0] + k2 * np.cos(phi_T + k3),
            centre[..., 1] + along_track_drift(state) * phi_T - 2.0 * k2 * np.sin(phi_T + k3),
        ],
        axis=-1,
    )


def relative_velocity_centre(state0):
    """Centre ``(xi'_c, eta'_c) = (0, -3 (2 xi_0 + eta'_0))`` of the relative-motion
    hodograph (eq. II.13, corrected).

    The along-track offset of the hodograph is the drift rate: the hodograph is centred on
    the origin exactly when the drift vanishes.

    Parameters
    ----------
    state0 : array_like
        Dimensionless initial states, shape (..., 6).

    Returns
    -------
    ndarray
        ``(xi'_c, eta'_c)``, shape (..., 2).

    Examples
    --------
    >>> relative_velocity_centre([1e-3, 0, 0, 0, 0, 0])
    array([ 0.   , -0.006])
    """
    drift = along_track_drift(state0)
    return np.stack([np.zeros_like(drift), drift], axis=-1)


def relative_velocity(state0, phi_T):
    """Relative velocity on the hodograph ellipse (eq. A.34a, in-plane):
    ``xi' = -K_2 sin(phi_T + K_3)``, ``eta' = eta'_c - 2 K_2 cos(phi_T + K_3)``.

    Semi-axes ``K_2`` (radial rate) and ``2 K_2`` (along-track rate), centre
    :func:`relative_velocity_centre`; rates are ``d / d phi_T`` of the dimensionless coordinates,
    velocities seen in the rotating frame over the circular speed ``r_T n``.

    Parameters
    ----------
    state0 : array_like
        Dimensionless initial states, shape (..., 6).
    phi_T : array_like
        Angle swept by the target (radians), broadcast against the batch shape.

    Returns
    -------
    ndarray
        ``(xi', eta')``, shape ``broadcast(state0.shape[:-1], phi_T.shape) + (2,)``.

    Examples
    --------
    At ``phi_T = 0`` the hodograph returns the initial rates:

    >>> relative_velocity([1e-3, 2e-3, 0, 3e-4, -1e-3, 0], 0.0)
    array([ 0.0003, -0.001 ])
    """
    xi0, eta0, xip0, etap0, phi_T = _with_phase(state0, phi_T)
    state = np.stack([xi0, eta0, 0 * xi0, xip0, etap0, 0 * xi0], axis=-1)
    k2, k3 = in_plane_amplitude(state), ellipse_phase(state)
    return np.stack(
        [
            -k2 * np.sin(phi_T + k3),
            along_track_drift(state) - 2.0 * k2 * np.cos(phi_T + k3),
        ],
        axis=-1,
    )


def loop_ratio(state0):
    """Ratio ``2 K_2 / |eta_drift|`` that decides the shape of the full in-plane path.

    With its drift the ellipse traces a trochoid stretched by two along the track: the
    along-track rate ``eta_drift - 2 K_2 cos(phi_T + K_3)`` reverses, and the path loops
    (a prolate trochoid), when the ratio exceeds 1; it has cusps (a cycloid) when the ratio
    is 1, as for a pure radial offset; for a ratio below 1 the path is a wave without loops
    (a curtate trochoid). A drift-free state gives ``inf`` (the closed ellipse).

    Parameters
    ----------
    state0 : array_like
        Dimensionless initial states, shape (..., 6).

    Returns
    -------
    ndarray
        ``2 K_2 / |eta_drift|`` in [0, inf], shape (...,).

    Examples
    --------
    >>> loop_ratio([[1e-3, 0, 0, 0, 0, 0], [0, 0, 0, 0, 1e-3, 0], [1e-3, 0, 0, 0, -1e-3, 0]])
    array([1.        , 1.33333333, 0.66666667])
    """
    drift = np.abs(along_track_drift(state0))
    k2 = in_plane_amplitude(state0)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(drift > 0, 2.0 * k2 / np.where(drift > 0, drift, 1.0), np.inf)
