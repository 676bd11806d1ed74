"""The complex maps of an orbit and the direct hodograph transforms (Altman, Section 4).

Altman writes the three orbital hodographs as curves of the complex plane, in the apsidal
system (x along periapsis, so that the polar angle of the radius is the true anomaly
``phi`` when ``Psi = 0``):

- the position map ``z = x + i y = [mu / (C (C + R cos phi))] exp(i phi)`` (eq. 4-7);
- the velocity (or "potential") map ``w = u + i v = C V_x + i C V_y
  = C**2 exp[i (phi + pi/2)] + i C R`` (eq. 4-15): the velocity hodograph scaled by C, a
  circle of radius ``C**2`` about ``i C R``;
- the acceleration map ``q = l + i d = A_x + i A_y = [C nudot] exp[i (phi + pi)]``
  (eq. 4-28), with ``C nudot = mu / r**2``.

The direct transforms take a point of a lower space, with the direction of the curve's
tangent there, to the corresponding point of a higher one, without quadrature:

- DT1, position to velocity (eq. 4-36B): ``w = [mu / (y - x y')] (-1 - i y')``;
- DT2, velocity to acceleration: ``q = -(v - u v') |v - u v'| (1 + i v')
  / (mu (1 + v'**2)**(3/2))``. The report prints ``(v - u v')**2`` in place of
  ``(v - u v') |v - u v'|`` (eq. 4-46B), which gives ``-q`` on the half of the orbit
  where ``cos phi < 0``;
- DT3, position to acceleration (eq. 4-51B): ``q = -mu z / |z|**3``.

Here the slopes ``y'`` and ``v'`` are given as tangent directions, complex numbers
``a + i b`` of any length and either orientation (the slope is ``b / a``), so that the
transforms hold at the apsides too, where the position map's tangent is vertical. A whole
orbit can carry an apsidal angle ``Psi``: every map is then turned by ``exp(i Psi)``.

Units are any consistent set, ``mu`` 1 by default. Angles in radians.
"""

import numpy as np

from hodolib.hodograph.parameters import _hodograph_args, _out
from hodolib.numerics.differences import central_difference
from hodolib.twobody.validation import complex_finite, finite, nonzero, positive

__all__ = [
    "acceleration_argument",
    "acceleration_map",
    "dt1_position_to_velocity",
    "dt2_velocity_to_acceleration",
    "dt3_position_to_acceleration",
    "flight_path_angle",
    "lifted_angle",
    "position_map",
    "reference_maps",
    "sampled_maps",
    "slope_direction",
    "velocity_argument",
    "velocity_map",
]


def _apsidal(Psi, shape):
    Psi = finite("Psi", Psi)
    if Psi.ndim == 0:  # one apsidal angle for the whole orbit: a single rotation
        return np.exp(1j * float(Psi))
    return np.exp(1j * np.broadcast_to(Psi, shape))


def position_map(C, R, phi, mu=1.0, Psi=0.0):
    """The position map ``z = x + i y`` of the orbit (C, R) at true anomaly ``phi``.

    ``z = [mu / (C (C + R cos phi))] exp(i (phi + Psi))`` (eqs. 4-5 to 4-7, turned by the
    apsidal angle ``Psi``).

    Parameters
    ----------
    C, R : array_like
        Hodograph parameters, C > 0 and R >= 0 (R = e C).
    phi : array_like
        True anomaly; for R >= C strictly inside the asymptotes, C + R cos phi > 0.
    mu : array_like, optional
        Gravitational parameter, > 0.
    Psi : array_like, optional
        Apsidal angle of the x axis of the map from the reference axis.

    Returns
    -------
    complex ndarray

    Examples
    --------
    >>> position_map(1.0, 0.5, np.array([0.0, np.pi]))
    array([ 0.66666667+0.j, -2.        +0.j])
    >>> position_map(1.0, 1.5, np.pi)
    Traceback (most recent call last):
    ...
    ValueError: phi must satisfy C + R cos(phi) > 0, i.e. lie strictly inside the asymptotes |phi| < arccos(-C/R) = 2.30052 for C = 1, R = 1.5; got phi = 3.141592653589793
    """  # noqa: E501
    C, R, phi, v_nu = _hodograph_args(C, R, phi)
    mu = positive("mu", mu)
    return _out(mu / (C * v_nu) * np.exp(1j * phi) * _apsidal(Psi, phi.shape))


def velocity_map(C, R, phi, Psi=0.0):
    """The velocity (or potential) map ``w = u + i v = C V_x + i C V_y``.

    ``w = C**2 exp[i (phi + pi/2)] + i C R`` (eq. 4-15): the circle of radius ``C**2``
    about ``i C R``, turned by ``exp(i Psi)``. It does not depend on mu.

    Parameters
    ----------
    C, R, phi, Psi : array_like
        As for :func:`position_map`.

    Returns
    -------
    complex ndarray

    Examples
    --------
    >>> velocity_map(1.0, 0.5, np.array([0.0, np.pi / 2]))
    array([ 0.+1.5j, -1.+0.5j])
    >>> velocity_map(0.0, 0.5, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: C must lie in (0, inf]; got 0.0
    """
    C, R, phi, _ = _hodograph_args(C, R, phi)
    w = 1j * C * (C * np.exp(1j * phi) + R)
    return _out(w * _apsidal(Psi, phi.shape))


def acceleration_map(C, R, phi, mu=1.0, Psi=0.0):
    """The acceleration map ``q = l + i d = A_x + i A_y`` of the ballistic orbit.

    ``q = [C nudot] exp[i (phi + pi)]`` with ``C nudot = (C**2 / mu)(C + R cos phi)**2
    = mu / r**2`` (eqs. 4-27B, 4-28, 4-30), turned by ``exp(i Psi)``.

    Parameters
    ----------
    C, R, phi, mu, Psi : array_like
        As for :func:`position_map`.

    Returns
    -------
    complex ndarray

    Examples
    --------
    >>> acceleration_map(1.0, 0.5, np.array([0.0, np.pi]))
    array([-2.25+0.j,  0.25-0.j])
    """
    C, R, phi, v_nu = _hodograph_args(C, R, phi)
    mu = positive("mu", mu)
    return _out(-(C**2) * v_nu**2 / mu * np.exp(1j * phi) * _apsidal(Psi, phi.shape))


def flight_path_angle(C, R, phi):
    """The flight-path angle ``theta = arctan[R sin phi / (C + R cos phi)]`` (eq. 4-18).

    The angle of the velocity above the local horizon, in (-pi/2, pi/2).

    Parameters
    ----------
    C, R, phi : array_like
        As for :func:`position_map`.

    Returns
    -------
    ndarray

    Examples
    --------
    >>> round(float(flight_path_angle(1.0, 1.0, np.pi / 2)), 12)
    0.785398163397
    """
    C, R, phi, v_nu = _hodograph_args(C, R, phi)
    return _out(np.arctan2(R * np.sin(phi), v_nu))


def velocity_argument(C, R, phi, Psi=0.0):
    """The argument of the velocity map, ``phi_w = pi/2 + phi - theta`` (eq. 4-23).

    Continuous in phi (not reduced to a principal value), plus ``Psi``.

    Parameters
    ----------
    C, R, phi, Psi : array_like
        As for :func:`position_map`.

    Returns
    -------
    ndarray

    Examples
    --------
    >>> w = velocity_map(1.0, 0.5, 2.0)
    >>> bool(np.isclose(np.exp(1j * velocity_argument(1.0, 0.5, 2.0)), w / abs(w)))
    True
    """
    theta = flight_path_angle(C, R, phi)
    return _out(np.pi / 2 + finite("phi", phi) - theta + finite("Psi", Psi))


def acceleration_argument(phi, Psi=0.0):
    """The argument of the ballistic acceleration map, ``phi_q = phi + pi`` (eq. 4-31A).

    Parameters
    ----------
    phi, Psi : array_like
        True anomaly and apsidal angle.

    Returns
    -------
    ndarray

    Examples
    --------
    >>> float(acceleration_argument(0.0))
    3.141592653589793
    """
    return _out(finite("phi", phi) + np.pi + finite("Psi", Psi))


def slope_direction(slope):
    """The tangent direction ``1 + i slope`` of a curve of slope ``dy/dx``.

    An infinite slope (a vertical tangent) gives ``i``.

    Parameters
    ----------
    slope : array_like
        Real slopes; +-inf allowed, NaN not.

    Returns
    -------
    complex ndarray

    Examples
    --------
    >>> slope_direction(np.array([0.5, np.inf]))
    array([1.+0.5j, 0.+1.j ])
    >>> slope_direction(np.nan)
    Traceback (most recent call last):
    ...
    ValueError: slope must not be NaN; got nan
    """
    s = np.asarray(slope, dtype=float)
    if np.isnan(s).any():
        raise ValueError(f"slope must not be NaN; got {float(s[np.isnan(s)].ravel()[0])!r}")
    vertical = np.isinf(s)
    out = np.where(vertical, 1j, 1.0 + 1j * np.where(vertical, 0.0, s))
    return _out(out)


def _tangent_moment(name, point, tangent):
    """``Im(conj(tangent) point)``: the tangent line's moment about the origin, times
    ``|tangent|``; zero when the tangent line passes through the origin."""
    point, tangent = np.broadcast_arrays(point, tangent)
    nonzero(f"{name} tangent", tangent, "a tangent direction needs a length")
    moment = np.imag(np.conj(tangent) * point)
    bad = moment == 0
    if bad.any():
        raise ValueError(
            f"the tangent line at {name} = {complex(point[bad].ravel()[0])!r} must not pass "
            f"through the origin (direction {complex(tangent[bad].ravel()[0])!r}): no conic "
            "of nonzero angular momentum has such a point"
        )
    return point, tangent, moment


def dt1_position_to_velocity(z, tangent, mu=1.0):
    """DT1: the velocity map point ``w`` of the position map point ``z`` and its tangent.

    ``w = [mu / (y - x y')] (-1 - i y')`` (eq. 4-36B); with the tangent direction
    ``a + i b`` (``y' = b / a``), ``w = -mu (a + i b) / (a y - b x)``, which holds at a
    vertical tangent as well and does not depend on the tangent's length or orientation.

    Parameters
    ----------
    z : array_like of complex
        Points ``x + i y`` of the orbit in position space.
    tangent : array_like of complex
        Tangent directions of the orbit there (e.g. :func:`slope_direction` of ``y'``).
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    complex ndarray

    Raises
    ------
    ValueError
        If a tangent is zero or its line passes through the origin.

    Examples
    --------
    >>> phi = np.array([0.0, 1.0, 4.0])
    >>> z = position_map(1.0, 0.5, phi)
    >>> bool(np.allclose(dt1_position_to_velocity(z, velocity_map(1.0, 0.5, phi)),
    ...                  velocity_map(1.0, 0.5, phi)))
    True
    >>> dt1_position_to_velocity(1.0, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: the tangent line at z = (1+0j) must not pass through the origin (direction (1+0j)): no conic of nonzero angular momentum has such a point
    """  # noqa: E501
    z = complex_finite("z", z)
    tangent = complex_finite("tangent", tangent)
    mu = positive("mu", mu)
    z, tangent, moment = _tangent_moment("z", z, tangent)
    return _out(-mu * tangent / moment)


def dt2_velocity_to_acceleration(w, tangent, mu=1.0):
    """DT2: the acceleration map point ``q`` of the velocity map point ``w`` and its tangent.

    ``q = -(v - u v') |v - u v'| (1 + i v') / (mu (1 + v'**2)**(3/2))``; with the tangent
    direction ``s = a + i b`` of the velocity map (``v' = b / a``) and ``m = Im(conj(s) w)``,
    ``q = -m |m| s / (mu |s|**3)``. The report's eq. (4-46B) has ``(v - u v')**2`` for
    ``(v - u v') |v - u v'|``: right where ``cos phi > 0``, the negative of ``q`` where
    ``cos phi < 0``.

    Parameters
    ----------
    w : array_like of complex
        Points ``u + i v`` of the velocity map.
    tangent : array_like of complex
        Tangent directions of the velocity map there.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    complex ndarray

    Raises
    ------
    ValueError
        If a tangent is zero or its line passes through the origin (the velocity map of a
        parabola or hyperbola at its asymptotes, C + R cos phi = 0).

    Examples
    --------
    >>> phi = np.array([0.0, 2.0, np.pi])
    >>> w = velocity_map(1.0, 0.5, phi)
    >>> q = dt2_velocity_to_acceleration(w, np.exp(1j * phi))
    >>> bool(np.allclose(q, acceleration_map(1.0, 0.5, phi)))
    True
    """
    w = complex_finite("w", w)
    tangent = complex_finite("tangent", tangent)
    mu = positive("mu", mu)
    w, tangent, moment = _tangent_moment("w", w, tangent)
    return _out(-moment * np.abs(moment) * tangent / (mu * np.abs(tangent) ** 3))


def dt3_position_to_acceleration(z, mu=1.0):
    """DT3: the acceleration map point ``q = -mu z / |z|**3`` of the position ``z``.

    Eq. (4-51B), ``q = [mu / (x**2 + y**2)**(3/2)] (-x - i y)``: no slope is needed.

    Parameters
    ----------
    z : array_like of complex
        Points of the orbit in position space, nonzero.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    complex ndarray

    Examples
    --------
    >>> dt3_position_to_acceleration(np.array([2.0, 1j]))
    array([-0.25+0.j, -0.  -1.j])
    >>> dt3_position_to_acceleration(0.0)
    Traceback (most recent call last):
    ...
    ValueError: z must not be 0 (the centre of attraction); got 0j
    """
    z = complex_finite("z", z)
    mu = positive("mu", mu)
    nonzero("z", z, "the centre of attraction")
    return _out(-mu * z / np.abs(z) ** 3)


def sampled_maps(states, t, h1, h2, mu=1.0, Psi=0.0):
    """The three maps of a computed motion, and their tangents, measured point by point.

    The position ``z``, the velocity map ``w = C V`` (with the instantaneous ``C = mu /
    (x V_y - y V_x)``) and the acceleration ``q``, in the apsidal system turned by ``-Psi``
    from the states' axes. The acceleration and the tangents of the maps come from
    fourth-order central differences of the motion itself
    (:func:`hodolib.numerics.differences.central_difference`), so that no formula of the
    maps enters them.

    Parameters
    ----------
    states : callable
        ``states(t) -> (r, v)``, each of shape (len(t), 2), for an array of times.
    t : array_like
        Times of the samples.
    h1, h2 : float
        Steps of the first and second differences, > 0.
    mu : float, optional
        Gravitational parameter, > 0.
    Psi : float, optional
        Apsidal angle: the x axis of the maps is turned by Psi from the states' X axis.

    Returns
    -------
    dict
        ``z, w, q`` (complex); ``x, y, u, v, V_x, V_y, A_x, A_y`` (their parts, ``V`` and
        ``A`` from the states and from second differences of the position); ``C`` and
        ``r``; ``dz, dw`` (the time derivatives of ``z`` and ``w`` by central differences,
        the tangent directions); ``yprime = dy/dx`` and ``vprime = dv/du`` (the slopes of the
        position and velocity maps, from those tangents).

    Examples
    --------
    A circular orbit of radius 1: w = i at t = 0, q = -1, the slope of w there is 0.

    >>> from hodolib.twobody.conics import propagate_kepler
    >>> m = sampled_maps(lambda tt: propagate_kepler([1.0, 0.0], [0.0, 1.0], tt),
    ...                  np.array([0.0]), 1e-3, 2e-3)
    >>> [complex(np.round(m[k][0], 8)) for k in ("z", "w", "q")]
    [(1+0j), 1j, (-1+0j)]
    >>> abs(float(m["vprime"][0])) < 1e-8
    True
    """
    t = finite("t", t)
    h1, h2 = float(positive("h1", h1)), float(positive("h2", h2))
    mu = float(positive("mu", mu))
    turn = np.exp(-1j * float(finite("Psi", Psi)))

    def z_of(tt):
        rr = states(tt)[0]
        return (rr[..., 0] + 1j * rr[..., 1]) * turn

    def w_of(tt):
        rr, vv = states(tt)
        c = mu / (rr[..., 0] * vv[..., 1] - rr[..., 1] * vv[..., 0])
        return c * (vv[..., 0] + 1j * vv[..., 1]) * turn

    def parts(f):
        return lambda tt: np.stack([f(tt).real, f(tt).imag], -1)

    r_vec, v_vec = states(t)
    z = z_of(t)
    vel = (v_vec[..., 0] + 1j * v_vec[..., 1]) * turn
    C = mu / (r_vec[..., 0] * v_vec[..., 1] - r_vec[..., 1] * v_vec[..., 0])
    w = C * vel
    acc = central_difference(parts(z_of), t, h2, derivative=2)
    q = acc[..., 0] + 1j * acc[..., 1]
    dz = central_difference(parts(z_of), t, h1)
    dw = central_difference(parts(w_of), t, h1)
    return {
        "z": z,
        "x": z.real,
        "y": z.imag,
        "r": np.abs(z),
        "V_x": vel.real,
        "V_y": vel.imag,
        "C": C,
        "w": w,
        "u": w.real,
        "v": w.imag,
        "q": q,
        "A_x": q.real,
        "A_y": q.imag,
        "dz": dz[..., 0] + 1j * dz[..., 1],
        "dw": dw[..., 0] + 1j * dw[..., 1],
        "yprime": dz[..., 1] / dz[..., 0],
        "vprime": dw[..., 1] / dw[..., 0],
    }


def lifted_angle(angle, reference):
    """An angle known mod 2 pi, on the branch within pi of ``reference``.

    Examples
    --------
    >>> float(lifted_angle(-3.0, 3.0))
    3.2831853071795862
    """
    reference = finite("reference", reference)
    return _out(reference + np.angle(np.exp(1j * (finite("angle", angle) - reference))))


def reference_maps(case, samples=41, h1=5e-4, h2=1.5e-3):
    """The maps of one reference orbit of Section 1, measured at its samples and apsides.

    The orbit (:data:`hodolib.hodograph.reference_cases.REFERENCE_ORBITS`) is started from
    its conic elements and integrated with DOP853 at ``rtol = atol = 1e-13``, at
    ``samples`` equally spaced times and at the times of its apsides (phi = 0, and phi = pi
    for a closed orbit) from Kepler's time law. The true anomaly comes from Kepler's
    equation; the acceleration, the rate of the polar angle and the maps' tangents from
    central differences of Kepler's solution (:func:`sampled_maps`).

    Parameters
    ----------
    case : str
        A key of ``REFERENCE_ORBITS``.
    samples : int
        Equally spaced times in [0, T].
    h1, h2 : float
        Steps of the first and second differences.

    Returns
    -------
    dict
        By symbol name: ``t, mu, C, R, phi``; ``z, x, y, r, phi_z`` (integrated); ``V_x,
        V_y, V, V_r, V_nu, theta``, ``w`` (integrated) and ``u, v`` (Kepler's solution),
        ``phi_w``; ``q, A_x, A_y, ell, d, phi_q, nudot`` (differences); ``y'`` and ``v'``
        (the slopes), ``dz, dw`` (the tangents); ``kepler_z`` (Kepler's positions) and
        ``fd_spread`` (the largest change of q when h2 is doubled, over the largest |q|).
        The arguments are lifted to the branches within pi of phi, phi + pi/2, phi + pi.

    Examples
    --------
    >>> m = reference_maps("e = 0.5 (O1)", samples=5)
    >>> m["z"].shape, round(float(m["C"]), 12), bool(np.isclose(m["phi"][0], 1.0))
    ((7,), 1.0, True)
    """
    from hodolib.hodograph.reference_cases import REFERENCE_ORBITS
    from hodolib.twobody.conics import (
        elements_to_state,
        mean_motion,
        mean_to_true,
        propagate_kepler,
        true_to_mean,
    )
    from hodolib.twobody.integrator import integrate_two_body

    if case not in REFERENCE_ORBITS:
        raise ValueError(
            f"case must be one of {', '.join(map(repr, REFERENCE_ORBITS))}; got {case!r}"
        )
    o = REFERENCE_ORBITS[case]
    r3, v3 = elements_to_state(o["p"], o["e"], 0.0, 0.0, o["Psi"], o["phi0"], o["mu"])
    r0, v0 = r3[:2], v3[:2]
    n = mean_motion(o["p"], o["e"], o["mu"])
    M0 = true_to_mean(o["phi0"], o["e"])
    if o["e"] >= 1:
        apsides = [-M0 / n]
    else:
        apsides = [(-M0) % (2 * np.pi) / n, (np.pi - M0) % (2 * np.pi) / n]
    t = np.sort(np.concatenate([np.linspace(0.0, o["T"], samples), apsides]))
    phi = mean_to_true(M0 + n * t, o["e"])
    r_int, v_int = integrate_two_body(r0, v0, t, o["mu"], rtol=1e-13, atol=1e-13)

    def kepler(tt):
        return propagate_kepler(r0, v0, tt, o["mu"])

    k = sampled_maps(kepler, t, h1, h2, o["mu"], o["Psi"])
    k_coarse = sampled_maps(kepler, t, h1, 2 * h2, o["mu"], o["Psi"])
    turn = np.exp(-1j * o["Psi"])
    z = (r_int[:, 0] + 1j * r_int[:, 1]) * turn
    vel = (v_int[:, 0] + 1j * v_int[:, 1]) * turn
    C = o["mu"] / (r0[0] * v0[1] - r0[1] * v0[0])
    R = float(np.sqrt(v0 @ v0 - 2 * o["mu"] / np.hypot(*r0) + C**2))
    w = C * vel
    j_r = z / np.abs(z)
    V_r, V_nu = np.real(vel * np.conj(j_r)), np.imag(vel * np.conj(j_r))
    q = k["q"]
    return {
        "t": t,
        "mu": o["mu"],
        "C": float(C),
        "R": R,
        "phi": phi,
        "z": z,
        "x": z.real,
        "y": z.imag,
        "r": np.abs(z),
        "phi_z": lifted_angle(np.angle(z), phi),
        "V_x": vel.real,
        "V_y": vel.imag,
        "V": np.abs(vel),
        "V_r": V_r,
        "V_nu": V_nu,
        "theta": np.arctan2(V_r, V_nu),
        "w": w,
        "u": k["u"],
        "v": k["v"],
        "phi_w": lifted_angle(np.angle(w), phi + np.pi / 2),
        "q": q,
        "A_x": q.real,
        "A_y": q.imag,
        "ell": q.real,
        "d": q.imag,
        "phi_q": lifted_angle(np.angle(q), phi + np.pi),
        "nudot": np.imag(np.conj(k["z"]) * k["dz"]) / np.abs(k["z"]) ** 2,
        "y'": k["yprime"],
        "v'": k["vprime"],
        "dz": k["dz"],
        "dw": k["dw"],
        "kepler_z": k["z"],
        "fd_spread": float(np.max(np.abs(q - k_coarse["q"])) / np.max(np.abs(q))),
    }
