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

The measurements that check these formulas on computed motions are in
:mod:`hodolib.hodograph.reference_cases`.

Vectors are returned with the components on the last axis.
"""

import numpy as np

from hodolib.hodograph.parameters import _hodograph_args
from hodolib.twobody.validation import finite, positive

__all__ = [
    "acceleration_hodograph_derivatives",
    "acceleration_hodograph_points",
    "acceleration_hodograph_radius",
    "apsidal_acceleration",
    "apsidal_rate",
    "ballistic_polar_acceleration",
    "polar_acceleration",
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
    k = C**2 / mu
    s, c = np.sin(phi), np.cos(phi)
    rho = k * v_nu**2
    d_rho = -2 * k * R * v_nu * s
    dd_rho = 2 * k * R * (R * s**2 - v_nu * c)
    # the polar direction u = (cos a, sin a), a = phi + Psi + pi, from the sine and cosine
    # of phi already at hand (addition formulas), and its normal n = (-sin a, cos a)
    cos_Psi, sin_Psi = np.cos(Psi), np.sin(Psi)
    ua = -(c * cos_Psi - s * sin_Psi)
    ub = -(s * cos_Psi + c * sin_Psi)
    shape = np.broadcast_shapes(np.shape(rho), np.shape(ua), np.shape(mu)) + (2,)
    q, dq, ddq = (np.empty(shape) for _ in range(3))
    q[..., 0], q[..., 1] = rho * ua, rho * ub
    dq[..., 0], dq[..., 1] = d_rho * ua - rho * ub, d_rho * ub + rho * ua
    tangential = dd_rho - rho
    ddq[..., 0] = tangential * ua - 2 * d_rho * ub
    ddq[..., 1] = tangential * ub + 2 * d_rho * ua
    return q, dq, ddq
