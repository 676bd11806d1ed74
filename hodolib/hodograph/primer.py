"""Lawden's primer vector: the optimal-control problem of powered flight in Cartesian form.

In Cartesian coordinates, with the state ``(r, v, m)`` (position, velocity, mass) and a
thrust ``epsilon V_e`` along the unit vector ``u``, the Hamiltonian is

``H = lambda_r . v + lambda_v . (-mu r / |r|**3) + (epsilon V_e / m) lambda_v . u -
lambda_m epsilon``,

so that it is maximised by thrusting along ``lambda_v``, Lawden's *primer vector*, and
the costates obey

``lambda_r' = -G(r) lambda_v``, ``lambda_v' = -lambda_r``, ``lambda_m' = (epsilon V_e /
m**2) |lambda_v|``, with ``G(r) = mu (3 r r^T / |r|**2 - I) / |r|**3``

(the gravity gradient), hence the primer equation ``lambda_v'' = G(r) lambda_v``. This is
the best-known result of the field (Lawden 1963) and it shares no algebra with Altman's
hodographic formulation (:mod:`hodolib.hodograph.optimal`): :func:`integrate_primer`
integrates it on its own, and :func:`cartesian_costates` maps Altman's adjoints
``tau_1 ... tau_5`` of ``(R, C, phi, nu, m)`` to the Cartesian costates. A canonical change
of the state variables carries the costates by the transposed Jacobian: ``tau = J^T
lambda`` with ``J = d(X, Y, Xdot, Ydot, m) / d(R, C, phi, nu, m)``, which is generated
here by sympy from the state map ``r = mu / (C (C + R cos phi)) (cos nu, sin nu)``,
``v = C j_nu + R j_R`` (``j_R = (-sin Psi, cos Psi)``, ``Psi = nu - phi``).
"""

from functools import cache
from typing import NamedTuple

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from hodolib.twobody.validation import finite, in_range, positive, vectors

__all__ = [
    "MeasuredExtremal",
    "PrimerArc",
    "cartesian_costates",
    "hodographic_adjoints",
    "integrate_primer",
    "measured_extremal",
    "primer_hamiltonian",
    "state_jacobian",
]


@cache
def _jacobian():
    R, C, m, mu = sp.symbols("R C m mu", positive=True)
    phi, nu = sp.symbols("phi nu", real=True)
    Psi = nu - phi
    r = mu / (C * (C + R * sp.cos(phi)))
    cart = sp.Matrix(
        [
            r * sp.cos(nu),
            r * sp.sin(nu),
            -C * sp.sin(nu) - R * sp.sin(Psi),
            C * sp.cos(nu) + R * sp.cos(Psi),
            m,
        ]
    )
    J = cart.jacobian([R, C, phi, nu, m])
    return sp.lambdify((R, C, phi, nu, m, mu), [*cart, *J], "numpy")


def state_jacobian(state, mu=1.0):
    """The Cartesian state and ``J = d(X, Y, Xdot, Ydot, m) / d(R, C, phi, nu, m)``.

    Parameters
    ----------
    state : array_like
        ``(R, C, phi, nu, m)`` on the last axis; R, C, m > 0, C + R cos phi > 0.
    mu : float, optional
        Gravitational parameter, > 0.

    Returns
    -------
    cartesian : ndarray
        ``(X, Y, Xdot, Ydot, m)``, shape ``batch + (5,)``.
    J : ndarray
        Shape ``batch + (5, 5)``, rows the Cartesian variables.

    Examples
    --------
    Altman's reference ellipse C = 1, R = 0.5 at periapsis on the X axis:

    >>> x, J = state_jacobian([0.5, 1.0, 0.0, 0.0, 1.0])
    >>> np.round(x, 12) + 0.0
    array([0.66666667, 0.        , 0.        , 1.5       , 1.        ])
    >>> round(float(J[0, 0]), 12)  # dr/dR = -mu cos(phi) / (C (C + R cos phi)**2)
    -0.444444444444
    >>> state_jacobian([0.5, 1.0, 0.0, 0.0, -1.0])
    Traceback (most recent call last):
    ...
    ValueError: m must lie in (0, inf]; got -1.0
    """
    state = finite("state", state)
    if state.shape[-1:] != (5,):
        raise ValueError(
            f"state must have a last axis of 5 (R, C, phi, nu, m); got shape {state.shape}"
        )
    R, C, phi, nu, m = np.moveaxis(state, -1, 0)
    positive("R", R)
    positive("C", C)
    positive("m", m)
    mu = positive("mu", mu)
    v_nu = C + R * np.cos(phi)
    if np.any(v_nu <= 0):
        raise ValueError(
            "the state must satisfy C + R cos(phi) > 0 (inside the asymptotes); got "
            f"{float(np.asarray(v_nu)[v_nu <= 0].ravel()[0])!r}"
        )
    batch = np.broadcast_shapes(R.shape, C.shape, phi.shape, nu.shape, m.shape, mu.shape)
    values = [
        np.broadcast_to(np.asarray(e, float), batch) for e in _jacobian()(R, C, phi, nu, m, mu)
    ]
    cart = np.stack(values[:5], -1)
    J = np.stack(values[5:], -1).reshape(batch + (5, 5))
    return cart, J


def cartesian_costates(state, adjoint, mu=1.0):
    """Altman's adjoints ``tau`` of ``(R, C, phi, nu, m)`` as Cartesian costates.

    Solves ``J^T lambda = tau`` (:func:`state_jacobian`), the transformation of the
    costates under the change of state variables.

    Parameters
    ----------
    state : array_like
        ``(R, C, phi, nu, m)`` on the last axis.
    adjoint : array_like
        ``(tau_1, ..., tau_5)`` on the last axis.
    mu : float, optional

    Returns
    -------
    cartesian : ndarray
        ``(X, Y, Xdot, Ydot, m)``.
    costate : ndarray
        ``(lambda_X, lambda_Y, lambda_Xdot, lambda_Ydot, lambda_m)``; the primer vector is
        ``costate[..., 2:4]``.

    Examples
    --------
    The multiplier of the mass is the same in both sets:

    >>> x, lam = cartesian_costates([0.5, 1.0, 0.4, 0.1, 2.0], [0.1, 0.2, 0.3, 0.4, 0.7])
    >>> round(float(lam[4]), 12)
    0.7
    """
    cart, J = state_jacobian(state, mu)
    tau = finite("adjoint", adjoint)
    if tau.shape[-1:] != (5,):
        raise ValueError(f"adjoint must have a last axis of 5; got shape {tau.shape}")
    JT = np.swapaxes(J, -1, -2)
    tau = np.broadcast_to(tau, JT.shape[:-1])
    lam = np.linalg.solve(JT, tau[..., None])[..., 0]
    return cart, lam


def primer_hamiltonian(y, *, epsilon, V_e, mu=1.0):
    """The Cartesian Hamiltonian at its maximum over the thrust direction.

    Parameters
    ----------
    y : array_like
        ``(X, Y, Xdot, Ydot, m, lambda_X, lambda_Y, lambda_Xdot, lambda_Ydot, lambda_m)`` on
        the last axis.
    epsilon, V_e, mu : float
        Mass flow (>= 0), exhaust speed and gravitational parameter (> 0).

    Returns
    -------
    ndarray
        ``lambda_r . v - mu lambda_v . r / |r|**3 + (epsilon V_e / m)|lambda_v| -
        lambda_m epsilon``.

    Examples
    --------
    >>> float(primer_hamiltonian([1, 0, 0, 1, 1, 0, 1, 0, 0, 0], epsilon=0.0, V_e=1.0))
    1.0
    """
    y = finite("y", y)
    if y.shape[-1:] != (10,):
        raise ValueError(f"y must have a last axis of 10; got shape {y.shape}")
    epsilon = float(in_range("epsilon", epsilon, 0.0))
    V_e = float(positive("V_e", V_e))
    mu = float(positive("mu", mu))
    r, v, m = y[..., 0:2], y[..., 2:4], y[..., 4]
    lr, lv, lm = y[..., 5:7], y[..., 7:9], y[..., 9]
    rn = np.linalg.norm(r, axis=-1)
    return (
        np.sum(lr * v, -1)
        - mu * np.sum(lv * r, -1) / rn**3
        + epsilon * V_e / m * np.linalg.norm(lv, axis=-1)
        - lm * epsilon
    )


class PrimerArc(NamedTuple):
    """The Cartesian state and costates along an arc.

    Attributes
    ----------
    t : ndarray
        Shape (n,).
    r : ndarray
        Position and velocity, shape (n, 2).
    v : ndarray
        Position and velocity, shape (n, 2).
    m : ndarray
        Mass, shape (n,).
    lambda_r : ndarray
        Costates of position and velocity (``lambda_v`` is the primer vector), (n, 2).
    lambda_v : ndarray
        Costates of position and velocity (``lambda_v`` is the primer vector), (n, 2).
    lambda_m : ndarray
        Costate of the mass, (n,).
    """

    t: np.ndarray
    r: np.ndarray
    v: np.ndarray
    m: np.ndarray
    lambda_r: np.ndarray
    lambda_v: np.ndarray
    lambda_m: np.ndarray


def integrate_primer(
    r0, v0, m0, lambda_r0, lambda_v0, lambda_m0, t, *, epsilon, V_e, mu=1.0, rtol=1e-12, atol=1e-12
):
    """Integrate the Cartesian state and costates, thrusting along the primer vector.

    The canonical equations of the Cartesian Hamiltonian (module docstring) with the
    maximising thrust direction ``u = lambda_v / |lambda_v|`` and the constant mass flow
    ``epsilon`` (0 on a coast arc). DOP853.

    Parameters
    ----------
    r0, v0 : array_like
        Position and velocity at ``t[0]``, shape (2,).
    m0 : float
        Mass, > 0.
    lambda_r0, lambda_v0 : array_like
        Costates at ``t[0]``, shape (2,); ``lambda_v0 != 0`` when ``epsilon > 0``.
    lambda_m0 : float
    t : array_like
        Strictly monotonic times, 1-D, at least two; ``t[0]`` is the epoch of the initial
        values (decreasing times integrate backwards).
    epsilon, V_e : float
        Mass flow (>= 0) and exhaust speed (> 0).
    mu : float, optional
    rtol, atol : float, optional

    Returns
    -------
    PrimerArc

    Examples
    --------
    On a circular coast ``lambda_v = j_nu``, ``lambda_r = -j_r`` (a rotation of the orbit
    in its plane) solves the costate equations; after a period the primer is back:

    >>> arc = integrate_primer([1, 0], [0, 1], 1.0, [1, 0], [0, 1], 0.0,
    ...                        [0, 2 * np.pi], epsilon=0.0, V_e=1.0)
    >>> np.round(arc.lambda_v[-1], 9) + 0.0
    array([0., 1.])
    """
    r0 = vectors("r0", r0, dims=(2,))
    v0 = vectors("v0", v0, dims=(2,))
    lr0 = vectors("lambda_r0", lambda_r0, dims=(2,))
    lv0 = vectors("lambda_v0", lambda_v0, dims=(2,))
    m0 = float(positive("m0", m0))
    lm0 = float(finite("lambda_m0", lambda_m0))
    epsilon = float(in_range("epsilon", epsilon, 0.0))
    V_e = float(positive("V_e", V_e))
    mu = float(positive("mu", mu))
    t = finite("t", t)
    steps = np.diff(t)
    if t.ndim != 1 or t.size < 2 or not (np.all(steps > 0) or np.all(steps < 0)):
        raise ValueError(
            f"t must be a 1-D strictly monotonic array of at least two times; got {t!r}"
        )
    if epsilon > 0 and not np.any(lv0):
        raise ValueError("lambda_v0 must be nonzero on a thrust arc; got [0, 0]")

    def rhs(_, y):
        r, v, m, lr, lv = y[0:2], y[2:4], y[4], y[5:7], y[7:9]
        rn = np.hypot(*r)
        G = mu / rn**3 * (3.0 * np.outer(r, r) / rn**2 - np.eye(2))
        lvn = np.hypot(*lv)
        u = lv / lvn if epsilon > 0 else np.zeros(2)
        a = -mu * r / rn**3 + epsilon * V_e / m * u
        return np.concatenate(
            [v, a, [-epsilon], -G @ lv, -lr, [epsilon * V_e / m**2 * lvn if epsilon else 0.0]]
        )

    y0 = np.concatenate([r0, v0, [m0], lr0, lv0, [lm0]])
    sol = solve_ivp(rhs, (t[0], t[-1]), y0, method="DOP853", t_eval=t, rtol=rtol, atol=atol)
    if not sol.success:
        raise ValueError(f"the primer arc could not be integrated: {sol.message}")
    y = sol.y.T
    return PrimerArc(t, y[:, 0:2], y[:, 2:4], y[:, 4], y[:, 5:7], y[:, 7:9], y[:, 9])


def hodographic_adjoints(arc, mu=1.0):
    """The hodographic state, Altman's adjoints and the thrust angle along a primer arc.

    The inverse of :func:`cartesian_costates`: ``tau = J^T lambda`` at every sample, with
    the state ``(R, C, phi, nu, m)`` measured from the Cartesian one
    (:func:`hodolib.hodograph.parameters.hodograph_parameters`, angles in (-pi, pi]) and
    the thrust angle of the primer vector above the local horizon, ``gamma =
    atan2(lambda_v . j_r, lambda_v . j_nu)``.

    Parameters
    ----------
    arc : PrimerArc
    mu : float, optional

    Returns
    -------
    state, adjoint : ndarray
        Shape (n, 5) each.
    gamma : ndarray
        Shape (n,).

    Examples
    --------
    A round trip through :func:`cartesian_costates`:

    >>> x, tau = np.array([0.5, 1.0, 0.4, 0.9, 2.0]), np.array([0.1, 0.2, 0.3, 0.4, 0.7])
    >>> c, lam = cartesian_costates(x, tau)
    >>> arc = PrimerArc(np.zeros(1), c[None, :2], c[None, 2:4], c[None, 4], lam[None, :2],
    ...                 lam[None, 2:4], lam[None, 4])
    >>> s, t, g = hodographic_adjoints(arc)
    >>> bool(np.allclose(s[0], x) and np.allclose(t[0], tau))
    True
    """
    from hodolib.hodograph.parameters import hodograph_parameters

    hp = hodograph_parameters(arc.r, arc.v, mu)
    state = np.stack([hp.R, hp.C, hp.phi, hp.nu, arc.m], -1)
    _, J = state_jacobian(state, mu)
    lam = np.concatenate([arc.lambda_r, arc.lambda_v, arc.lambda_m[..., None]], -1)
    tau = np.einsum("...ij,...i->...j", J, lam)
    j_r = np.stack([np.cos(hp.nu), np.sin(hp.nu)], -1)
    j_nu = np.stack([-np.sin(hp.nu), np.cos(hp.nu)], -1)
    gamma = np.arctan2(np.sum(arc.lambda_v * j_r, -1), np.sum(arc.lambda_v * j_nu, -1))
    return state, tau, gamma


class MeasuredExtremal(NamedTuple):
    """Altman's variables measured along a primer arc, by :func:`measured_extremal`.

    Attributes
    ----------
    state : ndarray
        ``(R, C, phi, nu, m)`` at the measuring times, shape (n, 5), the angles in (-pi,
        pi] (:func:`hodographic_adjoints`).
    adjoint : ndarray
        ``tau_1 ... tau_5``, shape (n, 5).
    gamma : ndarray
        The primer's thrust angle above the local horizon, shape (n,).
    state_rate : ndarray
        The rates of the state by fourth-order central differences, shape (n, 5).
    adjoint_rate : ndarray
        The rates of the adjoints, likewise, shape (n, 5).
    hamiltonian : ndarray
        Lawden's Cartesian Hamiltonian (:func:`primer_hamiltonian`), shape (n,).
    switching : ndarray
        Lawden's switching function ``|lambda_v| V_e / m - lambda_m``, shape (n,).
    stencil : tuple of ndarray
        ``(state, adjoint, gamma)`` on the five stencil points of every time, each with a
        leading axis of 5 (:func:`hodolib.numerics.differences.stencil_points`; the angles
        of each stencil lifted next to its central value), for the rate of any other
        function of them (:func:`hodolib.numerics.differences.stencil_derivative`).
    """

    state: np.ndarray
    adjoint: np.ndarray
    gamma: np.ndarray
    state_rate: np.ndarray
    adjoint_rate: np.ndarray
    hamiltonian: np.ndarray
    switching: np.ndarray
    stencil: tuple


def measured_extremal(state0, adjoint0, times, h, *, epsilon, V_e, mu=1.0, rtol=1e-13, atol=1e-13):
    """Altman's state, adjoints and their rates, measured on Lawden's primer arc.

    The hodographic state and adjoints at ``t = 0`` are carried to the Cartesian state and
    costates (:func:`cartesian_costates`); that arc is integrated on its own, thrusting
    along the primer (:func:`integrate_primer`), in one run through every point of the
    five-point stencils about ``times``; mapped back by ``tau = J^T lambda``
    (:func:`hodographic_adjoints`), the samples give the rates by central differences. The
    measurement shares no algebra with Altman's adjoint equations.

    Parameters
    ----------
    state0, adjoint0 : array_like
        ``(R, C, phi, nu, m)`` and ``tau_1 ... tau_5`` at ``t = 0``, shape (5,).
    times : array_like
        Increasing measuring times, 1-D, all greater than ``2 h``.
    h : float
        Step of the central differences, > 0 (``1e-3`` balances their truncation,
        ``h**4 |f^(5)| / 30``, against the integration's noise over ``h``).
    epsilon, V_e : float
        Mass flow (>= 0; 0 on a coast arc) and exhaust speed (> 0).
    mu, rtol, atol : float, optional
        As for :func:`integrate_primer`.

    Returns
    -------
    MeasuredExtremal

    Examples
    --------
    On a coast arc the Hamiltonian is constant and the mass does not change:

    >>> x0, tau0 = [0.5, 1.0, 0.4, 0.9, 1.0], [0.3, -0.4, 0.2, 0.1, 0.8]
    >>> ex = measured_extremal(x0, tau0, [0.5, 1.0], 1e-3, epsilon=0.0, V_e=1.0)
    >>> bool(np.ptp(ex.hamiltonian) < 1e-12), bool(np.all(np.abs(ex.state_rate[:, 4]) < 1e-9))
    (True, True)
    >>> measured_extremal(x0, tau0, [0.001], 1e-3, epsilon=0.0, V_e=1.0)
    Traceback (most recent call last):
    ...
    ValueError: times must be increasing and greater than 2 h = 0.002; got [0.001]
    """
    from hodolib.numerics.differences import stencil_derivative, stencil_points

    times = finite("times", times)
    h = float(positive("h", h))
    if times.ndim != 1 or times[0] <= 2 * h or np.any(np.diff(times) <= 0):
        raise ValueError(
            f"times must be increasing and greater than 2 h = {2 * h:g}; got {times.tolist()}"
        )
    cart, lam = cartesian_costates(np.asarray(state0, float), np.asarray(adjoint0, float), mu)
    grid = stencil_points(times, h)
    order = np.argsort(grid.ravel())
    arc = integrate_primer(
        cart[:2],
        cart[2:4],
        cart[4],
        lam[:2],
        lam[2:4],
        lam[4],
        np.concatenate([[0.0], grid.ravel()[order]]),
        epsilon=epsilon,
        V_e=V_e,
        mu=mu,
        rtol=rtol,
        atol=atol,
    )
    state, tau, gamma = hodographic_adjoints(arc, mu)
    y = np.concatenate(
        [arc.r, arc.v, arc.m[:, None], arc.lambda_r, arc.lambda_v, arc.lambda_m[:, None]], 1
    )
    hamiltonian = primer_hamiltonian(y, epsilon=epsilon, V_e=V_e, mu=mu)
    switching = np.linalg.norm(arc.lambda_v, axis=1) * V_e / arc.m - arc.lambda_m
    back = np.empty_like(order)
    back[order] = np.arange(order.size)

    def on_grid(values):  # the samples at the stencil points, in the grid's shape
        return values[1:][back].reshape(grid.shape + values.shape[1:])

    state_s, tau_s, gamma_s = on_grid(state), on_grid(tau), on_grid(gamma)
    # phi and nu wrap at +-pi: each stencil's samples lifted next to its central value
    state_s[..., 2:4] = state_s[2:3, :, 2:4] + np.angle(
        np.exp(1j * (state_s[..., 2:4] - state_s[2:3, :, 2:4]))
    )
    return MeasuredExtremal(
        state_s[2],
        tau_s[2],
        gamma_s[2],
        stencil_derivative(state_s, h),
        stencil_derivative(tau_s, h),
        on_grid(hamiltonian)[2],
        on_grid(switching)[2],
        (state_s, tau_s, gamma_s),
    )
