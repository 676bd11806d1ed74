"""The acceleration hodograph of a planar motion (Altman, Section 1.4).

With the velocity written through the hodograph parameters, ``V_r = R sin phi`` and
``V_nu = C + R cos phi``, the polar components of the acceleration are (eqs. 1-37C,
1-38C)

- ``A_r = Rdot sin phi - R Psidot cos phi - C nudot``,
- ``A_nu = Cdot + Rdot cos phi + R Psidot sin phi``,

and its components in the rotating apsidal system ``(x, y)`` are (eqs. 1-55, 1-56)

- ``A_x = -Cdot sin phi - R Psidot - C nudot cos phi``,
- ``A_y = Cdot cos phi + Rdot - C nudot sin phi``.

Of the three rates ``Cdot``, ``Rdot``, ``Psidot`` only two are free: the kinematic
constraint (1-72A) ``-(C V_r) Psidot = Cdot (2C + R cos phi) + Rdot C cos phi`` gives the
third (:func:`apsidal_rate`).

On a ballistic orbit the rates vanish and ``C nudot = (C V_nu)**2 / mu`` (eq. 1-71): the
acceleration is ``-mu j_r / r**2`` of magnitude ``rho = (C**2 / mu) (C + R cos phi)**2``
(eqs. 1-45, 1-64). In the inertial acceleration plane the *acceleration hodograph* is the
polar curve ``rho(phi)`` drawn at the polar angle ``phi + Psi + pi`` (the acceleration
points to the centre): a curve like Pascal's limacon ``k1 + k2 cos phi``, whose polar is
squared. :func:`acceleration_hodograph_derivatives` gives its derivatives in ``phi`` for
the plane-curve geometry of :mod:`hodolib.numerics.plane_curves`.

Vectors are returned with the components on the last axis.
"""

import numpy as np

from hodolib.hodograph.parameters import _hodograph_args, hodograph_parameters, hodograph_state
from hodolib.hodograph.velocity import polar_unit_vectors
from hodolib.numerics.differences import central_difference
from hodolib.twobody.validation import finite, positive

__all__ = [
    "PERIAPSIS_ARC",
    "acceleration_hodograph_derivatives",
    "acceleration_hodograph_points",
    "acceleration_hodograph_radius",
    "apsidal_acceleration",
    "apsidal_rate",
    "ballistic_polar_acceleration",
    "measured_kinematics",
    "measured_program_kinematics",
    "periapsis_arc_states",
    "polar_acceleration",
    "reference_motions",
]


def _rates(C, R, phi, **rates):
    """Check hodograph arguments and rates and broadcast them together."""
    C, R, phi, v_nu = _hodograph_args(C, R, phi)
    checked = {name: finite(name, value) for name, value in rates.items()}
    try:
        out = np.broadcast_arrays(C, R, phi, v_nu, *checked.values())
    except ValueError:
        shapes = ", ".join(str(np.shape(a)) for a in (C, R, phi, *checked.values()))
        raise ValueError(f"C, R, phi and the rates must broadcast together; got {shapes}") from None
    return out


def polar_acceleration(C, R, phi, Cdot, Rdot, Psidot, nudot):
    """Polar acceleration components ``(A_r, A_nu)`` from the hodograph rates (1-37C, 1-38C).

    Parameters
    ----------
    C, R : array_like
        Hodograph parameters, ``C > 0``, ``R >= 0``.
    phi : array_like
        True anomaly, ``C + R cos phi > 0``.
    Cdot, Rdot, Psidot : array_like
        Rates of ``C``, ``R`` and of the apsidal angle ``Psi``.
    nudot : array_like
        Rate of the polar angle of the radius, ``nu = phi + Psi``.

    Returns
    -------
    ndarray
        Shape ``broadcast(...).shape + (2,)``: ``(A_r, A_nu)``.

    Examples
    --------
    A ballistic point of the reference ellipse C = 1, R = 0.5 at periapsis, where
    ``nudot = C V_nu**2 / mu = 2.25``: the acceleration is ``-(C + R)**2 C**2 / mu``.

    >>> polar_acceleration(1.0, 0.5, 0.0, 0.0, 0.0, 0.0, 2.25)
    array([-2.25,  0.  ])
    >>> polar_acceleration(1.0, 0.5, 0.0, 0.0, 0.0, np.nan, 2.25)
    Traceback (most recent call last):
    ...
    ValueError: Psidot must be finite; got nan
    """
    C, R, phi, _, Cd, Rd, Pd, nd = _rates(
        C, R, phi, Cdot=Cdot, Rdot=Rdot, Psidot=Psidot, nudot=nudot
    )
    s, c = np.sin(phi), np.cos(phi)
    return np.stack([Rd * s - R * Pd * c - C * nd, Cd + Rd * c + R * Pd * s], axis=-1)


def apsidal_acceleration(C, R, phi, Cdot, Rdot, Psidot, nudot):
    """Acceleration components ``(A_x, A_y)`` in the rotating apsidal system (1-55, 1-56).

    ``j_x`` points to periapsis of the osculating orbit and ``j_y`` along the velocity
    parameter vector R; the parameters are as for :func:`polar_acceleration`.

    Returns
    -------
    ndarray
        Shape ``broadcast(...).shape + (2,)``: ``(A_x, A_y)``.

    Examples
    --------
    At periapsis of a ballistic orbit the acceleration points along ``-j_x``:

    >>> apsidal_acceleration(1.0, 0.5, 0.0, 0.0, 0.0, 0.0, 2.25)
    array([-2.25,  0.  ])
    >>> apsidal_acceleration(1.0, 2.0, 2.5, 0.0, 0.0, 0.0, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: phi must satisfy C + R cos(phi) > 0, i.e. lie strictly inside the asymptotes |phi| < arccos(-C/R) = 2.0944 for C = 1, R = 2; got phi = 2.5
    """  # noqa: E501
    C, R, phi, _, Cd, Rd, Pd, nd = _rates(
        C, R, phi, Cdot=Cdot, Rdot=Rdot, Psidot=Psidot, nudot=nudot
    )
    s, c = np.sin(phi), np.cos(phi)
    return np.stack([-Cd * s - R * Pd - C * nd * c, Cd * c + Rd - C * nd * s], axis=-1)


def apsidal_rate(C, R, phi, Cdot, Rdot):
    """The apsidal-angle rate that the kinematic constraint (1-72A) leaves: ``Psidot``.

    ``Psidot = -[Cdot (2C + R cos phi) + Rdot C cos phi] / (C R sin phi)``; only two of
    the three rates of ``C``, ``R``, ``Psi`` are free.

    Parameters
    ----------
    C, R, phi : array_like
        Hodograph parameters and true anomaly; ``R > 0`` and ``sin phi != 0`` (at the
        apsides, and for a circle, the constraint fixes ``Cdot`` and ``Rdot`` instead).
    Cdot, Rdot : array_like
        Rates of ``C`` and ``R``.

    Returns
    -------
    ndarray

    Examples
    --------
    >>> round(float(apsidal_rate(1.0, 0.5, np.pi / 2, 0.1, 0.0)), 12)
    -0.4
    >>> apsidal_rate(1.0, 0.5, 0.0, 0.1, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: phi must not be an apsis (R sin phi = 0 leaves Psidot free); got phi = 0.0 with R = 0.5
    """  # noqa: E501
    C, R, phi, _, Cd, Rd = _rates(C, R, phi, Cdot=Cdot, Rdot=Rdot)
    lever = R * np.sin(phi)
    bad = np.abs(lever) <= 1e-12 * C  # sin(pi) rounds to 1e-16, not 0
    if bad.any():
        raise ValueError(
            "phi must not be an apsis (R sin phi = 0 leaves Psidot free); got phi = "
            f"{float(phi[bad].ravel()[0])!r} with R = {float(R[bad].ravel()[0])!r}"
        )
    return -(Cd * (2 * C + R * np.cos(phi)) + Rd * C * np.cos(phi)) / (C * lever)


def acceleration_hodograph_radius(C, R, phi, mu=1.0):
    """The polar of the ballistic acceleration hodograph, ``(C**2 / mu)(C + R cos phi)**2``.

    The magnitude of the gravitational acceleration ``mu / r**2`` at true anomaly ``phi``
    (eq. 1-64).

    Parameters
    ----------
    C, R, phi : array_like
        As for :func:`hodolib.hodograph.velocity.polar_velocity`.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    ndarray

    Examples
    --------
    >>> acceleration_hodograph_radius(1.0, 0.5, np.array([0.0, np.pi]))
    array([2.25, 0.25])
    >>> acceleration_hodograph_radius(1.0, 0.5, 0.0, mu=0.0)
    Traceback (most recent call last):
    ...
    ValueError: mu must lie in (0, inf]; got 0.0
    """
    C, R, phi, v_nu = _hodograph_args(C, R, phi)
    mu = positive("mu", mu)
    return C**2 * v_nu**2 / mu


def ballistic_polar_acceleration(C, R, phi, mu=1.0):
    """Polar acceleration components ``(A_r, A_nu)`` of a ballistic orbit (1-44, 1-45).

    ``A_r = -(C**2 / mu)(C + R cos phi)**2`` and ``A_nu = 0``: in polar acceleration
    coordinates the hodograph is a segment of the negative ``A_r`` axis.

    Examples
    --------
    >>> ballistic_polar_acceleration(1.0, 0.5, np.array([0.0, np.pi / 2]))
    array([[-2.25,  0.  ],
           [-1.  ,  0.  ]])
    """
    rho = acceleration_hodograph_radius(C, R, phi, mu)
    return np.stack([-rho, np.zeros_like(rho)], axis=-1)


def acceleration_hodograph_points(C, R, phi, Psi=0.0, mu=1.0):
    """Points ``(A_X, A_Y)`` of the ballistic acceleration hodograph in inertial axes.

    The polar ``rho(phi)`` of :func:`acceleration_hodograph_radius` at the polar angle
    ``phi + Psi + pi``: the gravitational acceleration ``-mu j_r / r**2`` of the orbit
    point at true anomaly ``phi``.

    Parameters
    ----------
    C, R, phi : array_like
        As for :func:`acceleration_hodograph_radius`.
    Psi : array_like, optional
        Apsidal angle from the X axis.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    ndarray
        Shape ``broadcast(C, R, phi, Psi).shape + (2,)``.

    Examples
    --------
    At periapsis (phi = 0) of the reference ellipse the acceleration is 2.25 towards the
    centre, along -X:

    >>> np.round(acceleration_hodograph_points(1.0, 0.5, np.array([0.0, np.pi / 2])), 12) + 0.0
    array([[-2.25,  0.  ],
           [ 0.  , -1.  ]])
    """
    rho = acceleration_hodograph_radius(C, R, phi, mu)
    phi = finite("phi", phi)
    Psi = finite("Psi", Psi)
    angle = np.broadcast_to(phi + Psi + np.pi, np.broadcast_shapes(rho.shape, np.shape(Psi)))
    rho = np.broadcast_to(rho, angle.shape)
    return np.stack([rho * np.cos(angle), rho * np.sin(angle)], axis=-1)


def acceleration_hodograph_derivatives(C, R, phi, Psi=0.0, mu=1.0):
    """The ballistic acceleration hodograph and its first two derivatives in ``phi``.

    For the polar curve ``q(phi) = rho(phi) u(phi)`` with ``u = (cos a, sin a)``, ``a = phi
    + Psi + pi`` and ``n = (-sin a, cos a)``: ``q' = rho' u + rho n`` and ``q'' = (rho'' -
    rho) u + 2 rho' n``, with ``rho = k V_nu**2``, ``rho' = -2 k R V_nu sin phi`` and
    ``rho'' = 2 k R (R sin**2 phi - V_nu cos phi)``, ``k = C**2 / mu``. These are the
    inputs of :func:`hodolib.numerics.plane_curves.curvature` and its companions.

    Returns
    -------
    q, dq, ddq : ndarray
        Each of shape ``broadcast(C, R, phi, Psi).shape + (2,)``.

    Examples
    --------
    A circular orbit (R = 0) has the circle of radius C**4 / mu as its hodograph:

    >>> q, dq, ddq = acceleration_hodograph_derivatives(1.0, 0.0, 0.3)
    >>> from hodolib.numerics.plane_curves import curvature
    >>> round(float(curvature(dq, ddq)), 12)
    1.0
    """
    C, R, phi, v_nu = _hodograph_args(C, R, phi)
    mu = positive("mu", mu)
    Psi = finite("Psi", Psi)
    C, R, phi, v_nu, Psi, mu = np.broadcast_arrays(C, R, phi, v_nu, Psi, mu)
    k = C**2 / mu
    s, c = np.sin(phi), np.cos(phi)
    rho = k * v_nu**2
    d_rho = -2 * k * R * v_nu * s
    dd_rho = 2 * k * R * (R * s**2 - v_nu * c)
    a = phi + Psi + np.pi
    u = np.stack([np.cos(a), np.sin(a)], axis=-1)
    n = np.stack([-np.sin(a), np.cos(a)], axis=-1)
    q = rho[..., None] * u
    dq = d_rho[..., None] * u + rho[..., None] * n
    ddq = (dd_rho - rho)[..., None] * u + 2 * d_rho[..., None] * n
    return q, dq, ddq


#: A powered arc through a periapsis, where the solved constraint (1-72B) is singular. The
#: thrust of :data:`hodolib.hodograph.reference_cases.POWERED_ARC` from O1 at ``phi0``,
#: for ``T`` time units, integrated at ``rtol = atol = tol``.
PERIAPSIS_ARC = dict(C=1.0, R=0.5, phi0=-1.5, T=4.0, tol=5e-14)


def periapsis_arc_states(t):
    """States ``(r, v)`` of :data:`PERIAPSIS_ARC` at times ``t`` (DOP853).

    Examples
    --------
    >>> r, v = periapsis_arc_states(np.array([0.0, 2.0]))
    >>> hp = hodograph_parameters(r, v)
    >>> bool(hp.phi[0] < 0 < hp.phi[1]), bool(hp.C[1] != hp.C[0])
    (True, True)
    """
    from hodolib.hodograph.reference_cases import thrust_acceleration
    from hodolib.twobody.integrator import integrate_two_body

    a = PERIAPSIS_ARC
    r0, v0 = hodograph_state(a["C"], a["R"], 0.0, a["phi0"])
    return integrate_two_body(
        r0, v0, t, acceleration=thrust_acceleration, rtol=a["tol"], atol=a["tol"]
    )


def _cached(states):
    """The states of a motion, computed once for each array of times asked for."""
    memo = {}

    def states_at(times):
        key = np.asarray(times, float).tobytes()
        if key not in memo:
            memo[key] = states(times)
        return memo[key]

    return states_at


def _lifted(a, reference):
    return reference + np.angle(np.exp(1j * (a - reference)))


def measured_kinematics(states, t, h1, h2, mu=1.0, thrust=None):
    """The quantities of the hodographic equations of motion, measured on a computed motion.

    Extends :func:`hodolib.hodograph.reference_cases.polar_kinematics` with the hodograph
    parameters of the osculating orbit and the apsidal axes, each measured without the
    formulas of Section 1.4: ``C, R, Psi, phi`` from
    :func:`hodolib.hodograph.parameters.hodograph_parameters` of the state; ``jbar_x``
    the direction of the eccentricity vector, ``jbar_y`` that of ``R = V - C j_nu``; the
    rotating coordinates ``x = r . j_x``, ``y = r . j_y`` and the
    velocity components ``alpha = V . j_x``, ``beta = V . j_y``. Their rates are central
    differences (fourth order) of these measurements along the motion, with the angles
    made continuous.

    Parameters
    ----------
    states : callable
        ``states(t) -> (r, v)``, each of shape ``(len(t), 2)``; called once per array of
        times.
    t : array_like
        Times at which to measure.
    h1, h2 : float
        Steps of the first and second differences.
    mu : float, optional
        Gravitational parameter.
    thrust : callable, optional
        ``thrust(t, r, v)``, the rest of the force model.

    Returns
    -------
    dict
        The values of :func:`hodolib.hodograph.reference_cases.polar_kinematics` and, by
        symbol name, ``C, R, Psi, phi, x, y, alpha, beta``, their rates ``Cdot, ...,
        betadot``, ``Psiddot, xddot, yddot``, the vectors ``jbar_x, jbar_y, jdot_x,
        jdot_y, jdot_r, jdot_nu`` (shape (n, 2)), the apsidal components ``A_x, A_y`` of
        the force model's acceleration and its magnitude ``A``.

    Examples
    --------
    On the reference ellipse the hodograph parameters are constant and ``alpha = -C sin
    phi``:

    >>> from hodolib.twobody.conics import propagate_kepler
    >>> r0, v0 = hodograph_state(1.0, 0.5, 0.0, 1.0)
    >>> k = measured_kinematics(lambda tt: propagate_kepler(r0, v0, tt), np.array([0.5]),
    ...                         2.5e-4, 1.5e-3)
    >>> [round(float(k[s][0]), 9) + 0.0 for s in ("Cdot", "Rdot", "Psidot")]
    [0.0, 0.0, 0.0]
    >>> round(float(k["alpha"][0] + k["C"][0] * np.sin(k["phi"][0])), 12) + 0.0
    0.0
    """
    from hodolib.hodograph.reference_cases import polar_kinematics

    states = _cached(states)
    t = finite("t", t)
    k = polar_kinematics(states, t, h1, h2, mu, thrust=thrust)
    first = hodograph_parameters(*states(t), mu)

    def track(tt):
        r, v = states(tt)
        hp = hodograph_parameters(r, v, mu)
        Psi, phi = _lifted(hp.Psi, first.Psi), _lifted(hp.phi, first.phi)
        rn = np.linalg.norm(r, axis=-1, keepdims=True)
        radial = np.sum(r * v, -1, keepdims=True)
        e_vec = (np.sum(v * v, -1, keepdims=True) - mu / rn) * r - radial * v
        j_x = e_vec / np.linalg.norm(e_vec, axis=-1, keepdims=True)
        j_r, j_nu = polar_unit_vectors(np.arctan2(r[:, 1], r[:, 0]))
        R_vec = v - hp.C[:, None] * j_nu
        j_y = R_vec / np.linalg.norm(R_vec, axis=-1, keepdims=True)
        scalars = [hp.C, hp.R, Psi, phi, np.sum(r * j_x, -1), np.sum(r * j_y, -1)]
        scalars += [np.sum(v * j_x, -1), np.sum(v * j_y, -1)]
        return np.concatenate([np.stack(scalars, -1), j_x, j_y, j_r, j_nu], -1)

    base = track(t)
    d1 = central_difference(track, t, h1)
    d2 = central_difference(track, t, h2, derivative=2)
    names = ["C", "R", "Psi", "phi", "x", "y", "alpha", "beta"]
    k.update({n: base[:, i] for i, n in enumerate(names)})
    k.update({n + "dot": d1[:, i] for i, n in enumerate(names)})
    k.update(Psiddot=d2[:, 2], xddot=d2[:, 4], yddot=d2[:, 5])
    k.update(jbar_x=base[:, 8:10], jbar_y=base[:, 10:12])
    k.update(jdot_x=d1[:, 8:10], jdot_y=d1[:, 10:12], jdot_r=d1[:, 12:14], jdot_nu=d1[:, 14:16])
    k.update(A_x=np.sum(k["acc"] * k["jbar_x"], -1), A_y=np.sum(k["acc"] * k["jbar_y"], -1))
    k["A"] = np.linalg.norm(k["acc"], axis=-1)
    return k


def measured_program_kinematics(r0, v0, m0, program, t, h1, h2, mu=1.0, tol=1e-13):
    """:func:`measured_kinematics` of a flight under a thrust program, with its mass.

    The flight starts at ``t = 0`` from ``r0, v0, m0`` and is integrated by
    :func:`hodolib.hodograph.powered.integrate_cartesian` (``rtol = atol = tol``) to each
    array of times the differences ask for; the force model's thrust acceleration is
    ``(T / m)(sin gamma j_r + cos gamma j_nu)`` with ``(T, gamma)`` from the program and
    ``m`` the integrated mass.

    Parameters
    ----------
    r0, v0 : array_like
        Initial position and velocity, shape (2,).
    m0 : float
        Initial mass, > 0.
    program : thrust program
        See :mod:`hodolib.hodograph.thrust`; the times ``t - 2 h`` to ``t + 2 h`` must not
        straddle one of its switch times (a difference across a corner is meaningless).
    t : array_like
        Increasing times, all later than ``2 max(h1, h2)``.
    h1, h2, mu
        As for :func:`measured_kinematics`.
    tol : float, optional
        Integration tolerances.

    Returns
    -------
    dict
        As :func:`measured_kinematics`, and ``m``, the mass at ``t``.

    Examples
    --------
    >>> from hodolib.hodograph.thrust import tangential
    >>> r0, v0 = hodograph_state(1.0, 0.5, 0.0, 1.0)
    >>> k = measured_program_kinematics(r0, v0, 1.0, tangential(0.05, 1.0), [1.0, 2.0],
    ...                                 1e-3, 5e-3)
    >>> [round(float(m), 12) for m in k["m"]], bool(np.all(k["Cdot"] < 0))
    ([0.95, 0.9], True)
    """
    from hodolib.hodograph.powered import integrate_cartesian

    t = finite("t", t)
    if t.ndim != 1 or np.any(t <= 2 * max(h1, h2)) or np.any(np.diff(t) <= 0):
        raise ValueError(
            f"t must be increasing and later than 2 max(h1, h2) = {2 * max(h1, h2):g}; got {t}"
        )

    @_cached
    def flight(times):
        return integrate_cartesian(
            r0, v0, m0, program, np.r_[0.0, times], mu=mu, rtol=tol, atol=tol
        )

    def states(times):
        f = flight(times)
        return f.r[1:], f.v[1:]

    def thrust(times, r, v):
        m = flight(times).m[1:]
        T, gamma = program(times, r, v, m)
        j_r, j_nu = polar_unit_vectors(np.arctan2(r[:, 1], r[:, 0]))
        return (T / m)[:, None] * (np.sin(gamma)[:, None] * j_r + np.cos(gamma)[:, None] * j_nu)

    k = measured_kinematics(states, t, h1, h2, mu, thrust=thrust)
    k["m"] = flight(t).m[1:]
    return k


def reference_motions():
    """The measured motions of the checks of Section 1.4: five orbits and two powered arcs.

    The five reference orbits of :data:`hodolib.hodograph.reference_cases.REFERENCE_ORBITS`
    (Kepler's solution, steps ``h1 = 2.5e-4``, ``h2 = 1.5e-3``), with the true anomaly
    ``phi_law`` of the conic's time law and its rate ``phidot_law``; the powered arc of
    :data:`~hodolib.hodograph.reference_cases.POWERED_ARC` and :data:`PERIAPSIS_ARC` (41
    samples, steps ``1e-3``, ``5e-3``).

    Returns
    -------
    orbits : dict
        :func:`~hodolib.hodograph.reference_cases.reference_orbit` by case.
    motions : dict
        :func:`measured_kinematics` by case: the orbits' names, ``"powered arc"`` and
        ``"powered through periapsis"``.
    """
    from hodolib.hodograph.reference_cases import (
        POWERED_ARC,
        REFERENCE_ORBITS,
        powered_states,
        reference_orbit,
        thrust_acceleration,
    )
    from hodolib.twobody.conics import mean_motion, mean_to_true, true_to_mean

    orbits = {case: reference_orbit(case) for case in REFERENCE_ORBITS}
    motions = {}
    for case, o in orbits.items():
        k = measured_kinematics(o["kepler"], o["t"], 2.5e-4, 1.5e-3, o["mu"])
        n, m0 = mean_motion(o["p"], o["e"], o["mu"]), true_to_mean(o["phi0"], o["e"])

        def time_law(times, n=n, m0=m0, e=o["e"]):
            return np.unwrap(mean_to_true(m0 + n * times, e))

        k.update(phi_law=time_law(o["t"]), phidot_law=central_difference(time_law, o["t"], 5e-4))
        motions[case] = k
    for case, states, span in (
        ("powered arc", powered_states, POWERED_ARC["T"]),
        ("powered through periapsis", periapsis_arc_states, PERIAPSIS_ARC["T"]),
    ):
        tt = np.linspace(0.0, span, 41)
        motions[case] = measured_kinematics(states, tt, 1e-3, 5e-3, 1.0, thrust=thrust_acceleration)
    return orbits, motions
