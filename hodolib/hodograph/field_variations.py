"""Variations of the trajectory field in acceleration space (Altman, Sections 8.4-8.8).

The ballistic acceleration hodograph of an orbit is the polar curve ``rho(phi) = C**2 (C +
R cos phi)**2 / mu`` drawn at the angle ``phi + pi`` from the apsidal line (eq. 8-1, 8-98).
Its geometry in the report's variables:

- the tangent angle ``theta'``, measured from the perpendicular to the polar:
  ``tan theta' = 2 R sin phi / (C + R cos phi) = 2 V_r / V_nu`` (8-5), so that ``d rho /
  d phi = -rho tan theta'`` (8-76);
- the curvature ``kappa = cos**3 theta' / rho (1 + cot phi tan theta' + 3/2 tan**2
  theta')`` (8-106F), equal to ``mu (V**2 + 2 R V cos phi + 6 R**2 sin**2 phi) / (C**2 V
  (V**2 + 4 R**2 sin**2 phi)**(3/2))`` with ``V = C + R cos phi`` (8-105);
- the partial derivatives of Tables 8-2 (Block B: ``rho`` and ``theta'`` in ``C, R, phi``)
  and 8-3 (Block C: ``kappa`` in ``rho, theta', phi`` and the arc length along the curve),
  and their use in the flow of Figure 8-11 (:func:`propagate_variations`).

For powered flight: the mass rate that a trajectory requires (8-80 to 8-82,
:func:`log_mass_rate`), and the measures of a powered transfer that Section 8.5 proposes
as optimisation criteria in acceleration space (:func:`transfer_measures`: flight time,
characteristic velocity, arc length of the powered acceleration hodograph and the area
1FF' between it and the initial hodograph).

The partials of Table 8-3 are given here as the derivation gives them: the report's
``kappa_theta'`` and ``kappa_phi`` are misprinted (see the book's chapter on Section 8.4).
"""

import numpy as np

from hodolib.hodograph.acceleration import acceleration_hodograph_derivatives
from hodolib.hodograph.parameters import hodograph_parameters
from hodolib.numerics.plane_curves import parametric_arc_length
from hodolib.numerics.polylines import polygon_area
from hodolib.twobody.validation import finite, in_range, positive, vectors

__all__ = [
    "ballistic_hodograph_curvature",
    "constant_angle_transfer",
    "intrinsic_partials",
    "log_mass_rate",
    "polar_partials",
    "propagate_variations",
    "swept_area",
    "tangent_angle_prime",
    "transfer_measures",
]


def _cross(a, b):
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def _orbit(C, R, phi):
    """Validated ``C, R, phi`` and ``V = C + R cos phi``, which must be positive."""
    C = positive("C", C)
    R = in_range("R", R, 0.0)
    phi = finite("phi", phi)
    V = C + R * np.cos(phi)
    if np.any(V <= 0):
        bad = np.asarray(np.broadcast_to(phi, V.shape))[V <= 0].ravel()[0]
        raise ValueError(
            f"phi must lie where C + R cos phi > 0 (inside the open orbit's asymptotes, "
            f"|phi| < arccos(-C / R)); got phi = {float(bad):g}"
        )
    return C, R, phi, V


def tangent_angle_prime(C, R, phi):
    """The tangent angle ``theta'`` of the ballistic acceleration hodograph (eq. 8-5).

    Measured from the perpendicular to the polar: ``theta' = arctan(2 R sin phi / (C + R
    cos phi))``, in ``(-pi/2, pi/2)``.

    Parameters
    ----------
    C, R : array_like
        Hodograph parameters, ``C > 0``, ``R >= 0``.
    phi : array_like
        True anomaly, where ``C + R cos phi > 0``.

    Returns
    -------
    ndarray

    Examples
    --------
    >>> round(float(tangent_angle_prime(1.0, 0.5, np.pi / 2)), 12)
    0.785398163397
    >>> tangent_angle_prime(1.0, 2.0, np.pi)
    Traceback (most recent call last):
    ...
    ValueError: phi must lie where C + R cos phi > 0 (inside the open orbit's asymptotes, \
|phi| < arccos(-C / R)); got phi = 3.14159
    """
    C, R, phi, V = _orbit(C, R, phi)
    return np.arctan(2 * R * np.sin(phi) / V)


def ballistic_hodograph_curvature(C, R, phi, mu=1.0):
    """Curvature ``kappa`` of the ballistic acceleration hodograph (eqs. 8-105A, 8-106F).

    ``kappa = mu (V**2 + 2 R V cos phi + 6 R**2 sin**2 phi) / (C**2 V (V**2 + 4 R**2
    sin**2 phi)**(3/2))``, ``V = C + R cos phi``; positive (the curve turns toward the
    origin) for every orbit.

    Parameters
    ----------
    C, R, phi : array_like
        As for :func:`tangent_angle_prime`.
    mu : float, optional
        Gravitational parameter, > 0.

    Returns
    -------
    ndarray

    Examples
    --------
    A circle of radius ``C**4 / mu`` has curvature ``mu / C**4``:

    >>> float(ballistic_hodograph_curvature(2.0, 0.0, 0.3))
    0.0625
    >>> round(float(ballistic_hodograph_curvature(1.0, 0.5, 0.0)), 12)  # at perigee
    0.740740740741
    """
    C, R, phi, V = _orbit(C, R, phi)
    mu = positive("mu", mu)
    s, c = np.sin(phi), np.cos(phi)
    return (
        mu * (V**2 + 2 * R * V * c + 6 * R**2 * s**2) / (C**2 * V * (V**2 + 4 * R**2 * s**2) ** 1.5)
    )


def polar_partials(C, R, phi, mu=1.0):
    """The Block B partial derivatives of Table 8-2: ``rho`` and ``theta'`` in ``C, R, phi``.

    Parameters
    ----------
    C, R, phi : array_like
        As for :func:`tangent_angle_prime`.
    mu : float, optional
        Gravitational parameter, > 0.

    Returns
    -------
    dict
        ``rho_C, rho_R, rho_phi, theta_C, theta_R, theta_phi`` (eqs. 8-56 to 8-67).

    Examples
    --------
    >>> p = polar_partials(1.0, 0.5, 0.0)
    >>> [round(float(p[k]), 12) + 0.0 for k in ("rho_C", "rho_R", "rho_phi", "theta_phi")]
    [7.5, 3.0, 0.0, 0.666666666667]
    """
    C, R, phi, V = _orbit(C, R, phi)
    mu = positive("mu", mu)
    s, c = np.sin(phi), np.cos(phi)
    den = V**2 + (2 * R * s) ** 2
    return {
        "rho_C": 2 * C / mu * (2 * C + R * c) * V,
        "rho_R": 2 * C**2 / mu * c * V,
        "rho_phi": -2 * C**2 / mu * R * s * V,
        "theta_C": -2 * R * s / den,
        "theta_R": 2 * C * s / den,
        "theta_phi": 2 * R * (R + C * c) / den,
    }


def intrinsic_partials(rho, theta_p, phi):
    """The Block C partial derivatives of Table 8-3, as derived.

    ``kappa(rho, theta', phi) = cos**3 theta' / rho (1 + cot phi tan theta' + 3/2 tan**2
    theta')`` differentiated at fixed other arguments, and the arc length along the curve,
    ``s_rho = -csc theta'`` and ``s_phi = rho sec theta'`` (8-71, 8-72).

    Parameters
    ----------
    rho : array_like
        Polar, > 0.
    theta_p : array_like
        Tangent angle, in ``(-pi/2, pi/2)``.
    phi : array_like
        True anomaly, not a multiple of pi (``cot phi`` is undefined there).

    Returns
    -------
    dict
        ``kappa, kappa_rho, kappa_theta, kappa_phi, s_rho, s_phi``.

    Examples
    --------
    >>> p = intrinsic_partials(2.0, 0.3, 1.0)
    >>> bool(np.isclose(p["kappa_rho"], -p["kappa"] / 2.0))
    True
    >>> intrinsic_partials(2.0, 0.3, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: phi must not be a multiple of pi (cot phi is undefined); got 0
    """
    rho = positive("rho", rho)
    th = finite("theta_p", theta_p)
    if np.any(np.abs(th) >= np.pi / 2):
        raise ValueError(f"theta_p must lie in (-pi/2, pi/2); got {float(th.max()):g}")
    phi = finite("phi", phi)
    sphi = np.sin(phi)
    if np.any(np.abs(sphi) < 1e-300):
        raise ValueError(
            "phi must not be a multiple of pi (cot phi is undefined); "
            f"got {float(phi.ravel()[0]):g}"
        )
    cot, t, c, s = np.cos(phi) / sphi, np.tan(th), np.cos(th), np.sin(th)
    kappa = c**3 / rho * (1 + cot * t + 1.5 * t**2)
    return {
        "kappa": kappa,
        "kappa_rho": -kappa / rho,
        "kappa_theta": c / rho * (cot * (1 - 3 * s**2) - 1.5 * s**2 * t),
        "kappa_phi": -s * c**2 / (sphi**2 * rho),
        "s_rho": -1 / s,
        "s_phi": rho / c,
    }


def propagate_variations(C, R, phi, dC, dR, dphi, mu=1.0):
    """The flow of Figure 8-11: variations of ``C, R, phi`` to ``rho, theta'`` to ``kappa, s``.

    Block B (8-52, 8-53) with the partials of Table 8-2, then Block C (8-54, 8-55) with those
    of Table 8-3 (as derived); first order in the variations.

    Parameters
    ----------
    C, R, phi : array_like
        The state, as for :func:`tangent_angle_prime`; ``phi`` not a multiple of pi.
    dC, dR, dphi : array_like
        Variations.
    mu : float, optional

    Returns
    -------
    dict
        ``d_rho, d_theta, d_kappa, d_s`` (``d_s >= 0``, eq. 8-55).

    Examples
    --------
    >>> d = propagate_variations(1.0, 0.5, 1.0, 1e-3, 0.0, 0.0)
    >>> from hodolib.hodograph.acceleration import acceleration_hodograph_radius
    >>> rho = acceleration_hodograph_radius
    >>> bool(abs(d["d_rho"] - (rho(1.001, 0.5, 1.0) - rho(1.0, 0.5, 1.0))) < 1e-5)
    True
    """
    C, R, phi, V = _orbit(C, R, phi)
    mu = positive("mu", mu)
    dC, dR, dphi = (finite(n, x) for n, x in (("dC", dC), ("dR", dR), ("dphi", dphi)))
    sphi, cphi = np.sin(phi), np.cos(phi)
    if np.any(np.abs(sphi) < 1e-300):
        bad = np.asarray(np.broadcast_to(phi, sphi.shape))[np.abs(sphi) < 1e-300].ravel()[0]
        raise ValueError(
            f"phi must not be a multiple of pi (cot phi is undefined); got {float(bad):g}"
        )
    # Tables 8-2 and 8-3 written out once: theta' enters only through tan theta' = 2 V_r / V
    # and cos theta' = V / sqrt(den), so no inverse or direct trigonometry of theta' is needed
    two_rs = 2 * R * sphi
    den = V**2 + two_rs**2
    rho = C**2 * V**2 / mu
    d_rho = 2 * C * V / mu * ((2 * C + R * cphi) * dC + C * cphi * dR - C * R * sphi * dphi)
    d_theta = (2 * (R * (R + C * cphi)) * dphi - two_rs * dC + 2 * C * sphi * dR) / den
    tan_t = two_rs / V
    cos2 = V**2 / den
    sin2 = two_rs**2 / den
    cos_t = np.sqrt(cos2)
    cot = cphi / sphi
    kappa_rho = -(cos2 * cos_t) * (1 + cot * tan_t + 1.5 * tan_t**2) / rho**2
    kappa_theta = cos_t / rho * (cot * (1 - 3 * sin2) - 1.5 * sin2 * tan_t)
    kappa_phi = -tan_t * cos2 * cos_t / (sphi**2 * rho)
    return {
        "d_rho": d_rho,
        "d_theta": d_theta,
        "d_kappa": kappa_rho * d_rho + kappa_theta * d_theta + kappa_phi * dphi,
        "d_s": np.sqrt(d_rho**2 + (rho * dphi) ** 2),
    }


def log_mass_rate(Rdot, Cdot, phi, gamma):
    """The rate ``-V_e m'/m = (R' + C' cos phi) / cos(phi - gamma)`` a trajectory requires.

    Eqs. 8-80 to 8-82: with the time rates of ``R`` and ``C`` it is ``T / m``; with their
    rates in ``phi`` it is ``(T / m) dt/dphi``.

    Parameters
    ----------
    Rdot, Cdot, phi, gamma : array_like
        Rates of the hodograph parameters, true anomaly, thrust angle above the local
        horizon; ``cos(phi - gamma)`` must not vanish.

    Returns
    -------
    ndarray

    Examples
    --------
    >>> float(log_mass_rate(0.1, 0.0, 0.0, 0.0))
    0.1
    >>> log_mass_rate(0.1, 0.0, np.pi / 2, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: phi - gamma must not be an odd multiple of pi/2 (cos(phi - gamma) = 0 \
makes (8-80) singular); got 1.5708
    """
    Rdot, Cdot, phi, gamma = (
        finite(n, x)
        for n, x in zip(("Rdot", "Cdot", "phi", "gamma"), (Rdot, Cdot, phi, gamma), strict=True)
    )
    lever = np.cos(phi - gamma)
    if np.any(np.abs(lever) < 1e-12):
        bad = np.asarray(np.broadcast_to(phi - gamma, lever.shape))[np.abs(lever) < 1e-12].ravel()[
            0
        ]
        raise ValueError(
            "phi - gamma must not be an odd multiple of pi/2 (cos(phi - gamma) = 0 "
            f"makes (8-80) singular); got {float(bad):g}"
        )
    return (Rdot + Cdot * np.cos(phi)) / lever


def swept_area(powered, initial):
    """Area of the loop I -> F (powered hodograph), F -> F' (the polar), F' -> I (initial).

    Section 8.5's area 1FF': ``powered`` runs from I to F, ``initial`` is the initial
    ballistic hodograph from I to F' (F' on the polar of F). The loop is closed by the
    straight segment F F' and the area is the absolute value of the shoelace sum (net area
    if the loop crosses itself).

    Parameters
    ----------
    powered, initial : array_like
        Shape ``(n, 2)`` and ``(k, 2)``, both starting at I.

    Returns
    -------
    float

    Examples
    --------
    A unit quarter disc, as the quadrant's arc and its radii:

    >>> a = np.linspace(0.0, np.pi / 2, 2001)
    >>> arc = np.stack([np.cos(a), np.sin(a)], -1)
    >>> round(swept_area(np.array([[1.0, 0.0], [0.0, 0.0], [0.0, 1.0]]), arc), 6)
    0.785398
    """
    powered = vectors("powered", powered, dims=(2,))
    initial = vectors("initial", initial, dims=(2,))
    if powered.ndim != 2 or initial.ndim != 2 or len(powered) < 2 or len(initial) < 2:
        raise ValueError(
            "powered and initial must have shape (n, 2), n >= 2; "
            f"got {powered.shape}, {initial.shape}"
        )
    return abs(polygon_area(np.concatenate([powered, initial[::-1]])))


def transfer_measures(t, r, v, thrust_acceleration, mu=1.0, samples=2001):
    """Section 8.5's measures of a powered transfer, from its integrated states.

    Parameters
    ----------
    t : array_like
        Increasing times, shape ``(n,)``, an odd number of equally spaced samples (Simpson).
    r, v : array_like
        States, shape ``(n, 2)``, integrated with the thrust.
    thrust_acceleration : array_like
        ``T / m`` at ``t``, shape ``(n,)``.
    mu : float, optional
    samples : int, optional
        Points of the initial hodograph segment I F'.

    Returns
    -------
    dict
        ``dt`` (flight time), ``dv`` (``int T/m dt``), ``dnu`` (central angle), ``length``
        (arc length of the powered acceleration hodograph ``-mu r / r**3``, by Simpson's
        rule on its speed), ``area`` (the area 1FF', ``|int (x dy - y dx) / 2|`` along
        the powered curve minus the same along the initial hodograph to F', by Simpson's
        rule; the segment F F' lies on a ray from the origin and adds nothing) and the
        curves ``powered`` and ``initial`` (shape ``(n, 2)``, ``(samples, 2)``, for
        :func:`swept_area` as a polygon).

    Examples
    --------
    A ballistic arc sweeps no area and has the length of its hodograph:

    >>> from hodolib.twobody.integrator import integrate_two_body
    >>> tt = np.linspace(0.0, 2 * np.pi, 401)
    >>> r, v = integrate_two_body([1.0, 0.0], [0.0, 1.0], tt)
    >>> m = transfer_measures(tt, r, v, np.zeros_like(tt))
    >>> round(m["length"], 8), bool(m["area"] < 1e-9), round(m["dnu"], 8)
    (6.28318531, True, 6.28318531)
    """
    t = finite("t", t)
    r = vectors("r", r, dims=(2,))
    v = vectors("v", v, dims=(2,))
    a_t = finite("thrust_acceleration", thrust_acceleration)
    if r.shape != v.shape or r.shape != (len(t), 2) or a_t.shape != t.shape or len(t) % 2 == 0:
        raise ValueError(
            "t, r, v and thrust_acceleration must have shapes (n,), (n, 2), (n, 2), (n,), "
            "n odd; "
            f"got {t.shape}, {r.shape}, {v.shape}, {a_t.shape}"
        )
    from scipy.integrate import simpson

    rn = np.linalg.norm(r, axis=-1, keepdims=True)
    q = -mu * r / rn**3
    dq = -mu * (v / rn**3 - 3 * r * np.sum(r * v, -1, keepdims=True) / rn**5)
    nu = np.unwrap(np.arctan2(r[:, 1], r[:, 0]))
    hp = hodograph_parameters(r[0], v[0], mu)
    phi_i = float(hp.phi) + np.linspace(0.0, nu[-1] - nu[0], samples)
    if samples < 3 or samples % 2 == 0:
        raise ValueError(f"samples must be odd and >= 3; got {samples}")
    initial, d_init, _ = acceleration_hodograph_derivatives(
        float(hp.C), float(hp.R), phi_i, float(hp.Psi), mu
    )
    return {
        "dt": float(t[-1] - t[0]),
        "dv": float(simpson(a_t, x=t)),
        "dnu": float(nu[-1] - nu[0]),
        "length": float(parametric_arc_length(dq, t)[-1]),
        "area": abs(
            0.5 * (simpson(_cross(q, dq), x=t) - simpson(_cross(initial, d_init), x=phi_i))
        ),
        "powered": q,
        "initial": initial,
    }


def constant_angle_transfer(C, R, Psi, phi, thrust, gamma, dnu, *, V_e=2.0, samples=201, tol=1e-11):
    """A powered transfer at a constant thrust angle, stopped after a central angle ``dnu``.

    The flight starts at unit mass from the state of the hodograph ``(C, R, Psi, phi)``
    and is integrated by :func:`hodolib.hodograph.powered.integrate_cartesian` (DOP853);
    the end time is where the polar angle has advanced by ``dnu`` (Brent's method on the
    integrated angle), and the flight is sampled at ``samples`` equal steps to it.

    Parameters
    ----------
    C, R, Psi, phi : float
        Initial hodograph state.
    thrust, gamma : float
        Thrust (at unit initial mass), thrust angle above the local horizon.
    dnu : float
        Central angle of the transfer, in ``(0, pi)``.
    V_e : float, optional
        Exhaust speed.
    samples : int, optional
        Odd number of samples (for :func:`transfer_measures`).
    tol : float, optional
        Integration tolerances.

    Returns
    -------
    dict
        :func:`transfer_measures` of the flight, and ``t, r, v, m``.

    Examples
    --------
    >>> out = constant_angle_transfer(1.0, 0.4, 0.0, 0.0, 0.02, 0.0, 1.5)
    >>> round(out["dnu"], 9), bool(out["dv"] > 0), bool(out["area"] > 0)
    (1.5, True, True)
    """
    from scipy.optimize import brentq

    from hodolib.hodograph.parameters import hodograph_state
    from hodolib.hodograph.powered import integrate_cartesian
    from hodolib.hodograph.thrust import constant_angle

    dnu = float(in_range("dnu", dnu, 0.0, np.pi, low_open=True, high_open=True))
    if samples < 3 or samples % 2 == 0:
        raise ValueError(f"samples must be odd and >= 3; got {samples}")
    r0, v0 = hodograph_state(C, R, Psi, phi)
    program = constant_angle(thrust, gamma, V_e)
    nu0 = np.arctan2(r0[1], r0[0])

    def flight(times):
        return integrate_cartesian(r0, v0, 1.0, program, times, rtol=tol, atol=tol)

    coarse = np.linspace(0.0, 4.0 * dnu / float(np.hypot(*v0)) * float(np.hypot(*r0)) + 1.0, 401)
    f = flight(coarse)
    swept = np.unwrap(np.arctan2(f.r[:, 1], f.r[:, 0])) - nu0
    if swept[-1] < dnu:
        raise ValueError(f"the flight does not sweep dnu = {dnu:g} within t = {coarse[-1]:g}")
    k = int(np.argmax(swept >= dnu))

    def miss(x):
        end = flight(np.array([0.0, x])).r[-1]
        return np.angle(np.exp(1j * (np.arctan2(end[1], end[0]) - nu0 - dnu)))

    t_end = brentq(miss, coarse[k - 1], coarse[k], xtol=1e-13)
    t = np.linspace(0.0, t_end, samples)
    f = flight(t)
    out = transfer_measures(t, f.r, f.v, thrust / f.m)
    out.update(t=t, r=f.r, v=f.v, m=f.m)
    return out
