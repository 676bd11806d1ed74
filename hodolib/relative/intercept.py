"""Ejected objects, two-impulse intercept and rendezvous, and the small-arc approximation
(Eades 1972, Chapter III).

Frame, signs and the dimensionless variables are those of :mod:`hodolib.relative.motion`:
``x`` radial out, ``y`` along-track ahead, ``z`` along the orbit normal, interceptor minus
target, about a circular target orbit of radius ``r_T`` and mean motion ``n =
phi_T dot``. Dimensionless lengths are ``(xi, eta, zeta) = (x, y, z) / r_T``, rates
``(xi', eta', zeta') = (x dot, y dot, z dot) / (r_T n)``, and the dimensionless time is the
target's angle ``phi_T = n t``; with ``n = 1`` the dimensional functions below are the
dimensionless ones.

*Ejected objects* (III.2-III.4) leave the target, or a point near it, with a velocity
impulse and then coast under the linear solution (:func:`ejected_object_state`).

The *intercept* (III.8) is the coasting arc that reaches the target at ``t*``: the initial
relative velocity that makes the linear solution vanish at ``t*``
(:func:`intercept_velocity`, eqs. III.20-III.21). The *impulse schedule* (III.22-III.24)
is the change of velocity that puts the interceptor on that arc and the change that
cancels its relative velocity on arrival (:func:`impulse_schedule`).

The *small-arc approximation* (III.28-III.30) keeps the leading terms of the intercept
velocity for a short transfer (:func:`small_arc_intercept_velocity`).
"""

import copy
import functools

import numpy as np

from hodolib.relative import motion as rm
from hodolib.twobody.validation import finite, positive, vectors

__all__ = [
    "ejected_object_state",
    "example_along_track_impulse",
    "example_along_track_out_of_plane_impulse",
    "example_in_plane_impulse",
    "example_numerical_check",
    "example_radial_impulse",
    "example_radial_out_of_plane_impulse",
    "example_stop_and_release",
    "example_table_case_01",
    "example_table_case_02",
    "example_table_case_03",
    "example_table_case_04",
    "example_table_case_05",
    "example_table_case_06",
    "example_table_case_07",
    "example_table_case_08",
    "example_table_case_09",
    "example_table_case_10",
    "example_table_case_11",
    "example_table_case_12",
    "example_table_case_13",
    "example_table_case_14",
    "example_table_case_15",
    "MU_EARTH",
    "TABLE_III_1_COLUMNS",
    "TABLE_III_1_PRINTED",
    "table_iii_1",
    "impulse_schedule",
    "intercept_velocity",
    "small_arc_intercept_velocity",
]


def ejected_object_state(impulse, phi_T, position=(0.0, 0.0, 0.0)):
    """Dimensionless relative state of an object ejected with a velocity impulse
    (Eades's Examples I-VI, eqs. III.3-III.16).

    The object starts at rest relative to the target at ``position`` = ``(xi_0, eta_0,
    zeta_0)`` (the target itself by default), receives the dimensionless impulse
    ``(xi'_0, eta'_0, zeta'_0)`` at ``phi_T = 0`` and coasts on the linear solution
    (A.33b), (A.34b corrected).

    Parameters
    ----------
    impulse : array_like
        ``(xi'_0, eta'_0, zeta'_0)``, rates over the circular speed ``r_T n``, shape (..., 3).
    phi_T : array_like
        Angle swept by the target since the ejection (dimensionless time), any sign.
    position : array_like, optional
        ``(xi_0, eta_0, zeta_0)``, lengths over ``r_T``, shape (..., 3).

    Returns
    -------
    ndarray
        ``(xi, eta, zeta, xi', eta', zeta')``, shape ``broadcast(...) + (6,)``, with the
        batch shapes of ``impulse`` and ``position`` broadcast against ``phi_T``.

    Examples
    --------
    A unit radial impulse (Example I) returns the object to the target after one
    revolution, having gone 4 units aft at half a revolution:

    >>> state = ejected_object_state([1.0, 0.0, 0.0], [np.pi, 2 * np.pi])
    >>> np.round(state, 12) + 0.0
    array([[ 0., -4.,  0., -1.,  0.,  0.],
           [ 0.,  0.,  0.,  1.,  0.,  0.]])
    """
    impulse = vectors("impulse", impulse, dims=(3,))
    position = vectors("position", position, dims=(3,))
    phi_T = finite("phi_T", phi_T)
    try:
        impulse, position = np.broadcast_arrays(impulse, position)
    except ValueError:
        raise ValueError(
            f"impulse {impulse.shape} and position {position.shape} must broadcast"
        ) from None
    return rm.cw_propagate(np.concatenate([position, impulse], axis=-1), phi_T, 1.0)


def intercept_velocity(r0, t_star, n):
    """Initial relative velocity of the coasting arc that meets the target at ``t*``
    (Eades's eqs. III.20, III.21, the linear solution).

    Solves ``Phi_rr(t*) r0 + Phi_rv(t*) v0* = 0`` for ``v0* = (x dot_0*, y dot_0*,
    z dot_0*)``: :func:`hodolib.relative.motion.cw_intercept_velocity` with the target's
    position as the end point. With ``n = 1`` and ``r0`` in units of ``r_T`` it is the
    dimensionless (III.20), ``(xi'_0*, eta'_0*, zeta'_0*)`` at ``phi_T* = t*``.

    Parameters
    ----------
    r0 : array_like
        Initial relative position ``(x_0, y_0, z_0)``, shape (..., 3).
    t_star : array_like
        Transfer time ``t*``, not singular (see Raises).
    n : array_like
        Mean motion of the circular target orbit, > 0.

    Returns
    -------
    ndarray
        ``v0*``, shape ``broadcast(...) + (3,)``.

    Raises
    ------
    ValueError
        Where the transfer angle ``n t*`` is singular: ``n t* = 2 k pi`` or
        ``tan(n t*/2) = 3 n t*/8`` (the denominator ``8 (1 - cos phi*) - 3 phi* sin phi*``
        of III.20 vanishes), and out of plane at ``n t* = k pi`` (``sin phi* = 0``).

    Examples
    --------
    From 1 km below the target to the target in a quarter revolution of a 500 km orbit:

    >>> n = np.sqrt(398600.4418 / 6878.137**3)
    >>> v = intercept_velocity([-1.0, 0.0, 0.0], 0.25 * 2 * np.pi / n, n)
    >>> np.round(v * 1000, 4) + 0.0  # m/s
    array([1.3466, 1.5403, 0.    ])
    >>> intercept_velocity([-1.0, 0.0, 0.0], 2 * np.pi, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: the transfer time t = 6.283185307179586 is singular for n = 1.0 ...
    """
    r0 = vectors("r0", r0, dims=(3,))
    return rm.cw_intercept_velocity(r0, np.zeros(3), t_star, n)


def impulse_schedule(state0, t_star, n):
    """The two impulses of the intercept and rendezvous (Eades's eqs. III.22-III.24).

    The first, at t = 0, changes the interceptor's relative velocity from its value in
    ``state0`` to the intercept velocity :func:`intercept_velocity` (III.22); the second,
    at ``t*``, cancels the relative velocity with which it reaches the target (III.23,
    III.24). Both are velocity changes in the rotating frame, which equal the inertial
    ones because the impulses do not move the interceptor.

    Parameters
    ----------
    state0 : array_like
        Relative state ``(x, y, z, x dot, y dot, z dot)`` before the first impulse,
        shape (..., 6).
    t_star : array_like
        Transfer time, not singular (see :func:`intercept_velocity`).
    n : array_like
        Mean motion of the circular target orbit, > 0.

    Returns
    -------
    delta_v0, delta_vf : ndarray
        The impulse vectors at 0 and at ``t*``, each of shape ``broadcast(...) + (3,)``;
        their norms are Eades's ``delta V_o`` (III.22) and ``delta V_f`` (III.24).

    Examples
    --------
    From rest 1 unit behind the target, a transfer of a third of a revolution:

    >>> dv0, dvf = impulse_schedule([0.0, -1.0, 0.0, 0.0, 0.0, 0.0], 2 * np.pi / 3, 1.0)
    >>> np.round(dv0, 6) + 0.0, np.round(dvf, 6) + 0.0
    (array([-0.457415,  0.132044,  0.      ]), array([-0.457415, -0.132044,  0.      ]))
    """
    state0 = vectors("state0", state0, dims=(6,))
    v_star = intercept_velocity(state0[..., :3], t_star, n)
    arrival = rm.cw_propagate(
        np.concatenate(np.broadcast_arrays(state0[..., :3], v_star), axis=-1), t_star, n
    )
    return v_star - state0[..., 3:], -arrival[..., 3:]


def small_arc_intercept_velocity(r0, t_star, n):
    """Small-arc approximation of the intercept velocity (Eades's eqs. III.28-III.30).

    ``v0* = -r0 / t* - omega x r0 + (omega . r0 / 3) omega t*`` with ``omega = n e_z``
    (III.29, as printed), in components (III.28)::

        x dot_0* = -x_0 / t* + n y_0
        y dot_0* = -y_0 / t* - n x_0
        z dot_0* = -z_0 / t* + z_0 n**2 t* / 3

    With ``n = 1`` and lengths in ``r_T`` it is the dimensionless (III.30), ``t*`` then
    being the transfer angle ``phi_T*``.

    Parameters
    ----------
    r0 : array_like
        Initial relative position ``(x_0, y_0, z_0)``, shape (..., 3).
    t_star : array_like
        Transfer time, != 0 (the straight-line term ``-r0/t*`` diverges there).
    n : array_like
        Mean motion of the circular target orbit, > 0.

    Returns
    -------
    ndarray
        Approximate ``v0*``, shape ``broadcast(...) + (3,)``.

    Examples
    --------
    >>> small_arc_intercept_velocity([-1.0, 0.0, 0.0], 0.1, 1.0)
    array([10.,  1.,  0.])
    >>> small_arc_intercept_velocity([-1.0, 0.0, 0.0], 0.0, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: t_star must be != 0 (the small-arc intercept velocity diverges as 1/t*); got 0.0
    """
    r0 = vectors("r0", r0, dims=(3,))
    t_star = finite("t_star", t_star)
    n = positive("n", n)
    if (t_star == 0.0).any():
        raise ValueError(
            "t_star must be != 0 (the small-arc intercept velocity diverges as 1/t*); got 0.0"
        )
    t_star, n = t_star[..., None], n[..., None]
    x0, y0, z0 = r0[..., 0:1], r0[..., 1:2], r0[..., 2:3]
    return np.concatenate(
        np.broadcast_arrays(
            -x0 / t_star + n * y0, -y0 / t_star - n * x0, -z0 / t_star + z0 * n**2 * t_star / 3
        ),
        axis=-1,
    )


# Worked examples of Section III.4, recomputed. Each samples the motion of the report's
# unit impulse densely over the stated span and measures the geometry the report states.

_PHI = np.linspace(0.0, 2.0 * np.pi, 20001)


def _ellipse(u, v):
    """Centre, semi-axes along u and v, axis ratio and eccentricity of an axis-aligned
    ellipse sampled densely over one period."""
    cu, cv = 0.5 * (u.max() + u.min()), 0.5 * (v.max() + v.min())
    au, av = 0.5 * (u.max() - u.min()), 0.5 * (v.max() - v.min())
    big, small = max(au, av), min(au, av)
    return {
        "centre_u": float(cu),
        "centre_v": float(cv),
        "semi_axis_u": float(au),
        "semi_axis_v": float(av),
        "axis_ratio": float(big / small),
        "eccentricity": float(np.sqrt(1.0 - (small / big) ** 2)),
    }


def _result(item_id, computed, printed):
    return {
        "id": item_id,
        "computed": computed,
        "printed": printed,
        "difference": {k: float(computed[k] - printed[k]) for k in printed},
    }


def _prefixed(prefix, d):
    return {f"{prefix}_{k}": v for k, v in d.items()}


def example_radial_impulse():
    """Example I (``eades:example:III.4-ex-I``): unit radial impulse from the target.

    Printed: trajectory ellipse centred at ``eta = -2 xi'_0``, axes 2:1, eccentricity
    ``sqrt(3)/2``; hodograph ellipse centred at the origin with the same shape; return to
    the target after one revolution.

    Examples
    --------
    >>> result = example_radial_impulse()
    >>> abs(result["difference"]["trajectory_centre_v"]) < 1e-6
    True
    """
    s = ejected_object_state([1.0, 0.0, 0.0], _PHI)
    traj = _ellipse(s[:, 0], s[:, 1])
    hodo = _ellipse(s[:, 3], s[:, 4])
    computed = {
        **_prefixed("trajectory", traj),
        **_prefixed("hodograph", hodo),
        "return_distance_2pi": float(np.linalg.norm(s[-1, :3])),
    }
    printed = {
        "trajectory_centre_u": 0.0,
        "trajectory_centre_v": -2.0,
        "trajectory_axis_ratio": 2.0,
        "trajectory_eccentricity": float(np.sqrt(3.0) / 2.0),
        "hodograph_centre_u": 0.0,
        "hodograph_centre_v": 0.0,
        "hodograph_axis_ratio": 2.0,
        "hodograph_eccentricity": float(np.sqrt(3.0) / 2.0),
        "return_distance_2pi": 0.0,
    }
    return _result("eades:example:III.4-ex-I", computed, printed)


def example_along_track_impulse():
    """Example II (``eades:example:III.4-ex-II``): unit along-track impulse from the target.

    Printed: the centre of the trajectory moves as ``eta_c = -3 eta'_0 phi_T`` (a drift of
    ``-6 pi`` per revolution); hodograph ellipse 2:1, eccentricity ``sqrt(3)/2``, centred
    3 units below the origin in ``eta'``; ``xi >= 0`` throughout; eta changes sign where
    ``3 phi_T = 4 sin phi_T`` (no value printed: the root is reported computed only).

    Examples
    --------
    >>> round(example_along_track_impulse()["computed"]["eta_sign_change_phi"], 4)
    1.2757
    """
    s = ejected_object_state([0.0, 1.0, 0.0], _PHI)
    hodo = _ellipse(s[:, 3], s[:, 4])
    # The first zero of eta after the start: 3 phi = 4 sin phi, bracketed on (1, 1.5).
    lo, hi = 1.0, 1.5
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ejected_object_state([0, 1.0, 0], mid)[1] > 0 else (lo, mid)
    computed = {
        "drift_per_revolution": float(s[-1, 1] - s[0, 1]),
        **_prefixed("hodograph", hodo),
        "min_xi": float(s[:, 0].min()),
        "eta_sign_change_phi": float(0.5 * (lo + hi)),
    }
    printed = {
        "drift_per_revolution": float(-6.0 * np.pi),
        "hodograph_centre_v": -3.0,
        "hodograph_axis_ratio": 2.0,
        "hodograph_eccentricity": float(np.sqrt(3.0) / 2.0),
        "min_xi": 0.0,
    }
    return _result("eades:example:III.4-ex-II", computed, printed)


def example_in_plane_impulse():
    """Example III (``eades:example:III.4-ex-III``): unit impulse components xi'_0 = eta'_0.

    Printed: hodograph ellipse (III.10) with semi-axes ``sqrt(xi'_0^2 + 4 eta'_0^2)`` and
    twice that, centred at ``eta' = -3 eta'_0``; xi < 0 near the end of each cycle.

    Examples
    --------
    >>> example_in_plane_impulse()["computed"]["min_xi"] < 0
    True
    """
    s = ejected_object_state([1.0, 1.0, 0.0], _PHI)
    hodo = _ellipse(s[:, 3], s[:, 4])
    computed = {**_prefixed("hodograph", hodo), "min_xi": float(s[:, 0].min())}
    printed = {
        "hodograph_semi_axis_u": float(np.sqrt(5.0)),
        "hodograph_semi_axis_v": float(2.0 * np.sqrt(5.0)),
        "hodograph_centre_v": -3.0,
    }
    return _result("eades:example:III.4-ex-III", computed, printed)


def example_numerical_check():
    """Numerical check of Example III (``eades:example:III.4-ex-III-numerical-check``).

    Eades integrated the case ``xi'_0 = eta'_0 = 1e-4`` (fourth-order Runge-Kutta) and
    found agreement "more than close" with the linear solution, printing no number. Here
    the exact motion of both particles (DOP853) over one revolution is compared with the
    linear solution; the computed value is the largest position difference relative to
    the largest separation, which for a linear theory is of the order of the separation,
    ``1e-4``. Nothing numerical is printed, so ``printed`` holds only the impulse used.

    Examples
    --------
    >>> result = example_numerical_check()
    >>> c = result["computed"]
    >>> 0.1 < c["relative_position_error"] / c["largest_separation"] < 10
    True
    """
    phi = np.linspace(0.0, 2.0 * np.pi, 201)
    state0 = np.array([0.0, 0.0, 0.0, 1e-4, 1e-4, 0.0])
    exact = rm.exact_relative_motion(state0, phi, 1.0, 1.0)
    linear = rm.cw_propagate(state0, phi, 1.0)
    error = np.linalg.norm(exact[:, :3] - linear[:, :3], axis=-1).max()
    computed = {
        "impulse": 1e-4,
        "relative_position_error": float(error / np.linalg.norm(linear[:, :3], axis=-1).max()),
        "largest_separation": float(np.linalg.norm(linear[:, :3], axis=-1).max()),
    }
    return _result("eades:example:III.4-ex-III-numerical-check", computed, {"impulse": 1e-4})


def example_radial_out_of_plane_impulse():
    """Example IV (``eades:example:III.4-ex-IV``): unit impulse components xi'_0 = zeta'_0.

    Printed: the (xi, zeta) trace is a line of slope ``xi'_0 / zeta'_0 = 1`` through the
    origin; the (eta, zeta) trace an ellipse of axes 2:1 with the origin at an end of its
    major axis.

    Examples
    --------
    >>> round(example_radial_out_of_plane_impulse()["computed"]["xi_zeta_slope"], 12)
    1.0
    """
    s = ejected_object_state([1.0, 0.0, 1.0], _PHI)
    slope = np.polyfit(s[:, 2], s[:, 0], 1)[0]
    ell = _ellipse(s[:, 1], s[:, 2])
    computed = {
        "xi_zeta_slope": float(slope),
        **_prefixed("eta_zeta", ell),
        "origin_to_major_axis_end": float(abs(ell["centre_u"]) - ell["semi_axis_u"]),
    }
    printed = {
        "xi_zeta_slope": 1.0,
        "eta_zeta_axis_ratio": 2.0,
        "origin_to_major_axis_end": 0.0,
    }
    return _result("eades:example:III.4-ex-IV", computed, printed)


def example_along_track_out_of_plane_impulse():
    """Example V (``eades:example:III.4-ex-V``): unit impulse components eta'_0 = zeta'_0.

    Printed: the (xi, zeta) trace is an ellipse centred at ``xi = 2 eta'_0``; the
    (eta', zeta') hodograph a straight line crossing the eta' axis aft of the origin, at
    ``eta' = -3 eta'_0`` (III.16c corrected).

    Examples
    --------
    >>> round(example_along_track_out_of_plane_impulse()["computed"]["line_crossing_eta_p"], 9)
    -3.0
    """
    s = ejected_object_state([0.0, 1.0, 1.0], _PHI)
    ell = _ellipse(s[:, 0], s[:, 2])
    slope, crossing = np.polyfit(s[:, 5], s[:, 4], 1)
    computed = {
        "xi_zeta_centre_u": ell["centre_u"],
        "line_slope": float(slope),
        "line_crossing_eta_p": float(crossing),
    }
    printed = {"xi_zeta_centre_u": 2.0, "line_slope": 4.0, "line_crossing_eta_p": -3.0}
    return _result("eades:example:III.4-ex-V", computed, printed)


def example_stop_and_release():
    """Example VI (``eades:example:III.4-ex-VI``): Example I stopped at phi_T = 3 pi/2.

    Printed: the particle is at ``(xi, eta) = (1, -2)`` at ``phi_T = 3 pi/2`` (the report's
    next line has ``xi_0 = -1``, which is what (III.3) gives); the impulse that nulls the
    relative velocity is printed illegibly ("-(xi' = -1)"); the new motion has ``xi < 0``
    throughout. The computed values: position and velocity at 3 pi/2 from (III.3), and
    the largest xi of the subsequent revolution.

    Examples
    --------
    >>> result = example_stop_and_release()
    >>> result["difference"]["xi_at_3pi_2"]
    -2.0
    """
    stop = ejected_object_state([1.0, 0.0, 0.0], 1.5 * np.pi)
    after = ejected_object_state([0.0, 0.0, 0.0], _PHI, position=stop[:3])
    computed = {
        "xi_at_3pi_2": float(np.round(stop[0], 12)),
        "eta_at_3pi_2": float(np.round(stop[1], 12)),
        "xi_prime_at_3pi_2": float(np.round(stop[3], 12)) + 0.0,
        "eta_prime_at_3pi_2": float(np.round(stop[4], 12)),
        "max_xi_after": float(after[:, 0].max()),
        "drift_per_revolution_after": float(after[-1, 1] - after[0, 1]),
    }
    printed = {"xi_at_3pi_2": 1.0, "eta_at_3pi_2": -2.0}
    return _result("eades:example:III.4-ex-VI", computed, printed)


# Table III.1 (Eades's small-arc accuracy study), reconstructed. The report does not say how
# the cases were set up; the set-up below reproduces the printed initial positions (see
# :func:`table_iii_1`).

#: Gravitational parameter of the Earth, km^3/s^2.
MU_EARTH = 398600.4418

#: The printed rows of Table III.1. Columns eccentricity, x_0 (m), y_0 (m), delta x dot_0*
#: (m/s), error (%), delta y dot_0* (m/s), error (%), t* (s), transfer arc (deg), r_r0 (km).
TABLE_III_1_PRINTED = (
    (0.002, 8.333, -238.75, -1.22e-4, 0.023, -3.353e-3, 0.046, 31 + 1 / 3, 2, 0.2414),
    (0.002, 52.048, -594.361, -2.134e-3, 0.154, -1.9202e-2, 0.26, 75 + 1 / 3, 5, 0.5955),
    (0.002, 207.801, -1170.739, -1.707e-2, 0.64, -7.62e-2, 1.07, 156.75, 10, 1.1909),
    (0.005, -21.031, 599.847, 3.048e-4, 0.025, 7.62e-3, 0.041, 31.5, 2, 0.5955),
    (0.005, -131.247, 1493.523, 5.182e-3, 0.16, 4.877e-2, 0.26, 78 + 2 / 3, 5, 1.497),
    (0.005, -523.952, 2941.326, 4.267e-2, 0.64, 1.938e-1, 1.08, 159.5, 10, 2.993),
    (0.04, 8382.017, 2729.489, -2.316e-1, 0.08, 3.322e-2, 0.035, 31.75, 2, 8.851),
    (0.04, 20646.3, 7935.179, -1.372, 0.54, 2.134e-1, 0.17, 79.5, 5, 22.128),
    (0.04, 40162.67, 19492.304, -5.364, 2.3, 9.144e-1, 0.55, 159.5, 10, 44.659),
    (0.1, 21656.39, 7017.42, -5.791e-1, 0.08, 9.144e-2, 0.035, 32 + 1 / 3, 2, 22.692),
    (0.1, 53481.53, 20536.86, -3.688, 0.57, 5.486e-1, 0.18, 80.5, 5, 57.293),
    (0.1, 104430.48, 50968.76, -14.204, 2.4, 2.377, 0.55, 163.5, 10, 116.195),
    (0.2, 45871.58, 14737.41, -1.25, 0.09, 2.012e-1, 0.04, 33 + 1 / 3, 2, 48.28),
    (0.2, 113821.08, 43656.9, -8.23, 0.62, 1.219, 0.18, 84.0, 5, 121.99),
    (0.2, 223806.86, 110414.33, -39.014, 3.2, 1.219, 0.13, 171.0, 11, 249.45),
)

#: Column names of :data:`TABLE_III_1_PRINTED`.
TABLE_III_1_COLUMNS = (
    "eccentricity",
    "x_0",
    "y_0",
    "delta_x_dot",
    "error_x_percent",
    "delta_y_dot",
    "error_y_percent",
    "t_star",
    "transfer_arc_deg",
    "r_r0_km",
)


def _interceptor_true_anomaly(e):
    # The interceptor meets the target at its perigee (e = 0.002), its apogee (e = 0.005)
    # or 240 deg past perigee (the other cases): the three values that reproduce the table.
    return {0.002: 0.0, 0.005: np.pi}.get(e, 4.0 * np.pi / 3.0)


def _table_case(r_T, e, t_star):
    """Relative state (m, m/s) at t = 0 of an interceptor of eccentricity e that meets the
    circular target at t*, on the target's circle; and the interceptor's arc (deg)."""
    from hodolib.twobody import conics

    nu = _interceptor_true_anomaly(e)
    p = r_T * (1.0 + e * np.cos(nu))
    # Perigee placed so that the meeting point is on the inertial x axis.
    r_i, v_i = conics.elements_to_state(p, e, 0.0, 0.0, -nu, nu, mu=MU_EARTH)
    r_t, v_t = np.array([r_T, 0.0, 0.0]), np.array([0.0, np.sqrt(MU_EARTH / r_T), 0.0])
    r_i0, v_i0 = conics.propagate_kepler(r_i, v_i, -t_star, mu=MU_EARTH)
    r_t0, v_t0 = conics.propagate_kepler(r_t, v_t, -t_star, mu=MU_EARTH)
    arc = np.degrees(np.arctan2(r_i[1], r_i[0]) - np.arctan2(r_i0[1], r_i0[0]))
    return 1000.0 * rm.inertial_to_rotating(r_i0, v_i0, r_t0, v_t0), float(arc)


def table_iii_1():
    """Table III.1 recomputed: the exact intercept velocity against the small-arc one.

    Reconstruction (the report states only the eccentricity of the interceptor's orbit, the
    initial relative position, t* and the arc): the target is on a circular orbit of
    radius ``r_T``; the interceptor, on a coplanar Kepler orbit of eccentricity ``e``,
    meets it on that circle at ``t*`` (at its perigee for e = 0.002, its apogee for e =
    0.005, 240 deg past perigee otherwise); ``(x_0, y_0)`` is its relative position ``t*``
    earlier. The "numerical" intercept velocity is its exact relative velocity there; the
    approximate one is (III.28) at that position. One parameter, ``r_T``, is fitted (least
    absolute relative deviation of the 15 printed initial positions, with the printed t*);
    the transfer arc is then the interceptor's, not the target's.

    Returns
    -------
    dict
        ``r_T`` (km) and ``rows``: for each case a dict with the keys of
        :data:`TABLE_III_1_COLUMNS` (recomputed, the eccentricity and t* as printed) and
        ``x_dot_exact``, ``y_dot_exact``, ``x_dot_small_arc``, ``y_dot_small_arc`` (m/s).

    Examples
    --------
    >>> table = table_iii_1()
    >>> round(table["r_T"])
    6858
    >>> round(table["rows"][0]["y_0"], 1)
    -238.6
    """
    # A copy: the fit is computed once, callers may change what they receive.
    return copy.deepcopy(_table_iii_1_computed())


@functools.cache
def _table_iii_1_computed():
    from scipy.optimize import minimize_scalar

    def misfit(r_T):
        total = 0.0
        for e, x0, y0, *_, t_star, _arc, _rr in TABLE_III_1_PRINTED:
            state, _ = _table_case(r_T, e, t_star)
            # Least absolute deviations: robust to a case whose printed t* is off.
            total += np.hypot(state[0] - x0, state[1] - y0) / np.hypot(x0, y0)
        return total

    r_T = minimize_scalar(
        misfit, bounds=(6600.0, 7100.0), method="bounded", options={"xatol": 1e-6}
    ).x
    n = np.sqrt(MU_EARTH / r_T**3)
    rows = []
    for e, *_, t_star, _arc, _rr in TABLE_III_1_PRINTED:
        state, arc = _table_case(r_T, e, t_star)
        approx = small_arc_intercept_velocity(state[:3], t_star, n)
        dx, dy = state[3] - approx[0], state[4] - approx[1]
        rows.append(
            {
                "eccentricity": e,
                "x_0": float(state[0]),
                "y_0": float(state[1]),
                "delta_x_dot": float(dx),
                "error_x_percent": float(100 * abs(dx / state[3])),
                "delta_y_dot": float(dy),
                "error_y_percent": float(100 * abs(dy / state[4])),
                "t_star": float(t_star),
                "transfer_arc_deg": arc,
                "r_r0_km": float(np.hypot(state[0], state[1]) / 1000),
                "x_dot_exact": float(state[3]),
                "y_dot_exact": float(state[4]),
                "x_dot_small_arc": float(approx[0]),
                "y_dot_small_arc": float(approx[1]),
            }
        )
    return {"r_T": float(r_T), "rows": rows}


def _table_example(case):
    row = table_iii_1()["rows"][case - 1]
    printed = dict(zip(TABLE_III_1_COLUMNS, TABLE_III_1_PRINTED[case - 1], strict=True))
    printed = {k: float(v) for k, v in printed.items()}
    return _result(
        f"eades:example:table-III.1-case-{case:02d}",
        {k: float(row[k]) for k in row},
        printed,
    )


def example_table_case_01():
    """Table III.1, case 1 (``eades:example:table-III.1-case-01``), recomputed by
    :func:`table_iii_1`.

    Examples
    --------
    >>> example_table_case_01()["id"]
    'eades:example:table-III.1-case-01'
    """
    return _table_example(1)


def example_table_case_02():
    """Table III.1, case 2 (``eades:example:table-III.1-case-02``), recomputed by
    :func:`table_iii_1`.

    Examples
    --------
    >>> example_table_case_02()["id"]
    'eades:example:table-III.1-case-02'
    """
    return _table_example(2)


def example_table_case_03():
    """Table III.1, case 3 (``eades:example:table-III.1-case-03``), recomputed by
    :func:`table_iii_1`.

    Examples
    --------
    >>> example_table_case_03()["id"]
    'eades:example:table-III.1-case-03'
    """
    return _table_example(3)


def example_table_case_04():
    """Table III.1, case 4 (``eades:example:table-III.1-case-04``), recomputed by
    :func:`table_iii_1`.

    Examples
    --------
    >>> example_table_case_04()["id"]
    'eades:example:table-III.1-case-04'
    """
    return _table_example(4)


def example_table_case_05():
    """Table III.1, case 5 (``eades:example:table-III.1-case-05``), recomputed by
    :func:`table_iii_1`.

    Examples
    --------
    >>> example_table_case_05()["id"]
    'eades:example:table-III.1-case-05'
    """
    return _table_example(5)


def example_table_case_06():
    """Table III.1, case 6 (``eades:example:table-III.1-case-06``), recomputed by
    :func:`table_iii_1`.

    Examples
    --------
    >>> example_table_case_06()["id"]
    'eades:example:table-III.1-case-06'
    """
    return _table_example(6)


def example_table_case_07():
    """Table III.1, case 7 (``eades:example:table-III.1-case-07``), recomputed by
    :func:`table_iii_1`.

    Examples
    --------
    >>> example_table_case_07()["id"]
    'eades:example:table-III.1-case-07'
    """
    return _table_example(7)


def example_table_case_08():
    """Table III.1, case 8 (``eades:example:table-III.1-case-08``), recomputed by
    :func:`table_iii_1`.

    Examples
    --------
    >>> example_table_case_08()["id"]
    'eades:example:table-III.1-case-08'
    """
    return _table_example(8)


def example_table_case_09():
    """Table III.1, case 9 (``eades:example:table-III.1-case-09``), recomputed by
    :func:`table_iii_1`.

    Examples
    --------
    >>> example_table_case_09()["id"]
    'eades:example:table-III.1-case-09'
    """
    return _table_example(9)


def example_table_case_10():
    """Table III.1, case 10 (``eades:example:table-III.1-case-10``), recomputed by
    :func:`table_iii_1`.

    Examples
    --------
    >>> example_table_case_10()["id"]
    'eades:example:table-III.1-case-10'
    """
    return _table_example(10)


def example_table_case_11():
    """Table III.1, case 11 (``eades:example:table-III.1-case-11``), recomputed by
    :func:`table_iii_1`.

    Examples
    --------
    >>> example_table_case_11()["id"]
    'eades:example:table-III.1-case-11'
    """
    return _table_example(11)


def example_table_case_12():
    """Table III.1, case 12 (``eades:example:table-III.1-case-12``), recomputed by
    :func:`table_iii_1`.

    Examples
    --------
    >>> example_table_case_12()["id"]
    'eades:example:table-III.1-case-12'
    """
    return _table_example(12)


def example_table_case_13():
    """Table III.1, case 13 (``eades:example:table-III.1-case-13``), recomputed by
    :func:`table_iii_1`.

    Examples
    --------
    >>> example_table_case_13()["id"]
    'eades:example:table-III.1-case-13'
    """
    return _table_example(13)


def example_table_case_14():
    """Table III.1, case 14 (``eades:example:table-III.1-case-14``), recomputed by
    :func:`table_iii_1`.

    Examples
    --------
    >>> example_table_case_14()["id"]
    'eades:example:table-III.1-case-14'
    """
    return _table_example(14)


def example_table_case_15():
    """Table III.1, case 15 (``eades:example:table-III.1-case-15``), recomputed by
    :func:`table_iii_1`.

    Examples
    --------
    >>> example_table_case_15()["id"]
    'eades:example:table-III.1-case-15'
    """
    return _table_example(15)
