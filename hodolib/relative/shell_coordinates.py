"""Shell (curvilinear) coordinates of the relative motion about a circular target orbit
(Eades 1972, Appendix B and Sections II.6-II.13).

Coordinates and conventions
---------------------------
The target T is on a circular orbit of radius ``r_T``; the interceptor I is in the same
plane. Eades's shell coordinates of I relative to T (eq. B.1) are

``rho = r_I - r_T``
    the difference of the radii (``rho > 0``: the interceptor is higher);
``s = r_T (phi_I - phi_T)``
    the arc length, at the target's radius, of the difference of the polar angles
    (``s > 0``: the interceptor is ahead).

A *shell state* is ``(rho, s, rho dot, s dot)``, shape (..., 4). The matching planar
Cartesian state is ``(x, y, x dot, y dot)`` of :mod:`hodolib.relative.motion` (x radial
out, y along-track ahead, rates seen in the rotating frame): ``state[..., [0, 1, 3, 4]]``
of a relative state whose ``z`` and ``z dot`` vanish. Both conversions are homogeneous of
degree one in ``(r_T, lengths)``, so the same functions convert Eades's dimensionless
states: with ``r_T = 1`` the Cartesian state is ``(xi, eta, xi', eta')`` and the shell state
``(lambda, sigma, lambda', sigma')`` (eq. B.10), primes meaning ``d / d phi_T`` with
``phi_T = phi_T dot t`` (eq. B.12).

The solutions (:func:`shell_linear_propagate`, :func:`modified_shell_propagate`), the
exact equations (:func:`shell_exact_rhs`), and the two references they are compared with,
the exact motion (:func:`exact_shell_motion`) and the Cartesian linear solution
(:func:`cw_shell_propagate`), are written in these dimensionless variables.
The exact shell equations (B.13) do not contain ``sigma``: a rotation of the interceptor
along the target's orbit is a symmetry of the problem, so the linear shell solution is
not degraded by a large along-track separation, where the Cartesian one is.
"""

import numpy as np

from hodolib.relative.motion import cw_propagate, exact_relative_motion
from hodolib.twobody.validation import finite, positive, vectors

__all__ = [
    "cartesian_to_shell",
    "cw_shell_propagate",
    "energy_ratio",
    "exact_shell_motion",
    "modified_shell_propagate",
    "momentum_ratio",
    "shell_exact_rhs",
    "shell_linear_propagate",
    "shell_to_cartesian",
]


def cartesian_to_shell(state, r_T=1.0):
    """Shell state ``(rho, s, rho dot, s dot)`` from the planar Cartesian relative state.

    ``rho = r_I - r_T`` and ``s = r_T delta_phi`` with ``delta_phi = phi_I - phi_T =
    atan2(y, r_T + x)`` (eqs. B.1, C.2); the rates follow by differentiating the polar
    radius and angle of ``(r_T + x, y)``.

    Parameters
    ----------
    state : array_like
        ``(x, y, x dot, y dot)``, shape (..., 4), in the target's rotating frame.
    r_T : array_like, optional
        Radius of the target's circular orbit, > 0 (1 for Eades's dimensionless states).

    Returns
    -------
    ndarray
        ``(rho, s, rho dot, s dot)``, shape ``broadcast(...) + (4,)``; ``s / r_T`` in
        (-pi, pi].

    Examples
    --------
    An interceptor on the target's circle, a quarter of a revolution ahead:

    >>> np.round(cartesian_to_shell([-1.0, 1.0, 0.0, 0.0]), 12) + 0.0
    array([0.        , 1.57079633, 0.        , 0.        ])
    """
    state = vectors("state", state, dims=(4,))
    r_T = positive("r_T", r_T)
    X = r_T + state[..., 0]
    y, xd, yd = state[..., 1], state[..., 2], state[..., 3]
    r_I = np.hypot(X, y)
    if (r_I == 0.0).any():
        raise ValueError("the interceptor is at the attracting centre (x = -r_T, y = 0)")
    # r_I - r_T written without the cancellation that loses digits for a separation much
    # smaller than r_T.
    x = state[..., 0]
    rho = (x * (2.0 * r_T + x) + y**2) / (r_I + r_T)
    return np.stack(
        np.broadcast_arrays(
            rho,
            r_T * np.arctan2(y, X),
            (X * xd + y * yd) / r_I,
            r_T * (X * yd - y * xd) / r_I**2,
        ),
        axis=-1,
    )


def shell_to_cartesian(shell, r_T=1.0):
    """Planar Cartesian relative state from the shell state (eq. C.6 and its derivative).

    ``x = (r_T + rho) cos(s / r_T) - r_T``, ``y = (r_T + rho) sin(s / r_T)``.

    Parameters
    ----------
    shell : array_like
        ``(rho, s, rho dot, s dot)``, shape (..., 4), with ``rho > -r_T``.
    r_T : array_like, optional
        Radius of the target's circular orbit, > 0.

    Returns
    -------
    ndarray
        ``(x, y, x dot, y dot)``, shape ``broadcast(...) + (4,)``.

    Examples
    --------
    >>> np.round(shell_to_cartesian([0.0, np.pi / 2, 0.0, 0.0]), 12) + 0.0
    array([-1.,  1.,  0.,  0.])
    """
    shell = vectors("shell", shell, dims=(4,))
    r_T = positive("r_T", r_T)
    r_I = r_T + shell[..., 0]
    if (r_I <= 0.0).any():
        bad = float(np.min(shell[..., 0] / r_T))
        raise ValueError(f"rho / r_T must be > -1 (r_I > 0); got {bad}")
    dphi = shell[..., 1] / r_T
    c, s = np.cos(dphi), np.sin(dphi)
    rd, dphid = shell[..., 2], shell[..., 3] / r_T
    return np.stack(
        np.broadcast_arrays(
            r_I * c - r_T,
            r_I * s,
            rd * c - r_I * s * dphid,
            rd * s + r_I * c * dphid,
        ),
        axis=-1,
    )


def shell_exact_rhs(shell):
    """Right-hand side of the exact dimensionless shell equations (B.13).

    ``sigma'' = -2 lambda' (1 + sigma') / (1 + lambda)`` and
    ``lambda'' = (1 + lambda) (1 + sigma')**2 - (1 + lambda)**-2``, primes ``d / d phi_T``.

    Parameters
    ----------
    shell : array_like
        ``(lambda, sigma, lambda', sigma')``, shape (..., 4), ``lambda > -1``.

    Returns
    -------
    ndarray
        ``(lambda', sigma', lambda'', sigma'')``, same shape.

    Examples
    --------
    The target's own circle is an equilibrium, and so is any point on it:

    >>> shell_exact_rhs([0.0, 0.7, 0.0, 0.0]) + 0.0
    array([0., 0., 0., 0.])
    """
    shell = vectors("shell", shell, dims=(4,))
    one_lam = 1.0 + shell[..., 0]
    if (one_lam <= 0.0).any():
        raise ValueError(f"lambda must be > -1; got {float(one_lam.min() - 1.0)}")
    lp, sp = shell[..., 2], shell[..., 3]
    return np.stack(
        [lp, sp, one_lam * (1.0 + sp) ** 2 - one_lam**-2, -2.0 * lp * (1.0 + sp) / one_lam],
        axis=-1,
    )


def shell_linear_propagate(shell0, phi):
    """Linearized shell solution (eqs. B.20, B.21 = B.22a, B.22b).

    ``lambda = lambda_0 + lambda'_0 sin phi + (3 lambda_0 + 2 sigma'_0)(1 - cos phi)``,
    ``sigma = sigma_0 + sigma'_0 phi - 2 [lambda'_0 (1 - cos phi) + (3 lambda_0 +
    2 sigma'_0)(phi - sin phi)]`` and their derivatives, ``phi = phi_T`` the angle swept
    by the target since the initial state.

    Parameters
    ----------
    shell0 : array_like
        Initial ``(lambda_0, sigma_0, lambda'_0, sigma'_0)``, shape (..., 4).
    phi : array_like
        Angle ``phi_T``, radians, broadcast against the batch of ``shell0``.

    Returns
    -------
    ndarray
        ``(lambda, sigma, lambda', sigma')``, shape ``broadcast(...) + (4,)``.

    Examples
    --------
    A radial offset drifts back by ``6 pi lambda_0`` a revolution:

    >>> np.round(shell_linear_propagate([1e-3, 0, 0, 0], 2 * np.pi), 12) + 0.0
    array([ 0.        , -0.03769911,  0.        ,  0.        ])
    """
    shell0 = vectors("shell0", shell0, dims=(4,))
    phi = finite("phi", phi)
    lam0, sig0, lamp0, sigp0 = np.moveaxis(shell0, -1, 0)
    c, s = np.cos(phi), np.sin(phi)
    # 1 - cos(phi) and phi - sin(phi) without the cancellation that loses them near phi = 0.
    omc = 2.0 * np.sin(0.5 * phi) ** 2
    k = 3.0 * lam0 + 2.0 * sigp0
    return np.stack(
        np.broadcast_arrays(
            lam0 + lamp0 * s + k * omc,
            sig0 + sigp0 * phi - 2.0 * (lamp0 * omc + k * (phi - s)),
            lamp0 * c + k * s,
            sigp0 - 2.0 * (lamp0 * s + k * omc),
        ),
        axis=-1,
    )


def momentum_ratio(shell):
    """Ratio of the specific angular momenta, ``H = h_I / h_T = (1 + lambda)**2 (1 + sigma')``
    (eq. II.18c), the first integral (II.15b) of the exact shell equations.

    Parameters
    ----------
    shell : array_like
        ``(lambda, sigma, lambda', sigma')``, shape (..., 4).

    Returns
    -------
    ndarray
        ``H``, shape ``shell.shape[:-1]``.

    Examples
    --------
    >>> float(momentum_ratio([0.0, 0.0, 0.0, 0.0]))
    1.0
    """
    shell = vectors("shell", shell, dims=(4,))
    return (1.0 + shell[..., 0]) ** 2 * (1.0 + shell[..., 3])


def energy_ratio(shell):
    """Ratio of the interceptor's specific energy to minus the target's,
    ``E_I / (-E_T) = lambda'**2 + (1 + lambda)**2 (1 + sigma')**2 - 2 / (1 + lambda)``
    (eq. II.20a).

    Parameters
    ----------
    shell : array_like
        ``(lambda, sigma, lambda', sigma')``, shape (..., 4), ``lambda > -1``.

    Returns
    -------
    ndarray
        ``E_I / (-E_T)``, shape ``shell.shape[:-1]`` (-1 on the target's circle, 0 at
        escape).

    Examples
    --------
    >>> float(energy_ratio([0.0, 0.0, 0.0, 0.0]))
    -1.0
    """
    shell = vectors("shell", shell, dims=(4,))
    one_lam = 1.0 + shell[..., 0]
    if (one_lam <= 0.0).any():
        raise ValueError(f"lambda must be > -1; got {float(one_lam.min() - 1.0)}")
    return shell[..., 2] ** 2 + one_lam**2 * (1.0 + shell[..., 3]) ** 2 - 2.0 / one_lam


def modified_shell_propagate(shell0, phi):
    """Eades's modified shell solution (eqs. II.29a-d, with II.29c corrected).

    The momentum ratio ``H`` (II.18c) is kept exactly; the radial equation (II.21) is
    linearized in ``lambda`` with ``H`` retained, which gives the frequency ``A``,
    ``A**2 = 3 H**2 - 2`` (II.25a), and the centre ``B**2 / A**2 = (A**2 - 1) / (3 A**2)``::

        lambda  = (A^2 - 1)/(3 A^2) (1 - cos A phi) + lambda_0 cos A phi + lambda'_0/A sin A phi
        lambda' = lambda'_0 cos A phi - A [lambda_0 - (A^2 - 1)/(3 A^2)] sin A phi
        sigma   = sigma_0 + [H (A^2 + 2)/(3 A^2) - 1] phi + 2 H (lambda' - lambda'_0) / A^2
        sigma'  = H / (1 + lambda)^2 - 1

    The ``sigma`` line is the integral of ``sigma' = H (1 - 2 lambda) - 1`` (II.27); the
    report's (II.29c) has ``2 H (lambda' - lambda'_0) / (3 A^3)`` for its last term.

    Parameters
    ----------
    shell0 : array_like
        Initial ``(lambda_0, sigma_0, lambda'_0, sigma'_0)``, shape (..., 4), with
        ``H**2 > 2/3`` (a real frequency ``A``) and ``lambda > -1``.
    phi : array_like
        Angle ``phi_T`` swept by the target, radians, broadcast against the batch.

    Returns
    -------
    ndarray
        ``(lambda, sigma, lambda', sigma')``, shape ``broadcast(...) + (4,)``.

    Examples
    --------
    An interceptor on a circular orbit 1 % higher than the target's: the exact motion
    keeps ``lambda = 0.01``; the truncation of (II.22) makes ``lambda`` oscillate about
    ``B**2 / A**2`` instead, by ``3 lambda_0**2`` (second order):

    >>> lam0 = 0.01
    >>> state0 = [lam0, 0.0, 0.0, (1 + lam0) ** -1.5 - 1]
    >>> np.round(modified_shell_propagate(state0, [0.0, np.pi])[:, 0], 6)
    array([0.01    , 0.009418])
    """
    shell0 = vectors("shell0", shell0, dims=(4,))
    phi = finite("phi", phi)
    H = momentum_ratio(shell0)
    A2 = 3.0 * H**2 - 2.0
    if (A2 <= 0.0).any():
        bad = float(np.min(H**2))
        raise ValueError(
            f"H**2 = h_I**2 / h_T**2 must be > 2/3 for the modified solution; got {bad}"
        )
    A = np.sqrt(A2)
    lam0, sig0, lamp0, _ = np.moveaxis(shell0, -1, 0)
    centre = (A2 - 1.0) / (3.0 * A2)
    c, s = np.cos(A * phi), np.sin(A * phi)
    lam = centre * (1.0 - c) + lam0 * c + lamp0 / A * s
    lamp = lamp0 * c - A * (lam0 - centre) * s
    if (lam <= -1.0).any():
        raise ValueError(f"the solution reaches lambda <= -1; got {float(lam.min())}")
    sig = sig0 + (H * (A2 + 2.0) / (3.0 * A2) - 1.0) * phi + 2.0 * H * (lamp - lamp0) / A2
    sigp = H / (1.0 + lam) ** 2 - 1.0
    return np.stack(np.broadcast_arrays(lam, sig, lamp, sigp), axis=-1)


#: Columns of a relative state ``(x, y, z, x dot, y dot, z dot)`` that make the planar state.
_PLANAR = [0, 1, 3, 4]


def _spatial(planar):
    """The relative state with z = z dot = 0 of a planar Cartesian state (..., 4)."""
    state = np.zeros(planar.shape[:-1] + (6,))
    state[..., _PLANAR] = planar
    return state


def exact_shell_motion(shell0, phi, *, rtol=1e-13, atol=1e-13):
    """The exact relative motion from dimensionless shell states, in shell coordinates.

    The shell states are converted to the rotating frame (:func:`shell_to_cartesian`),
    both satellites are integrated in inertial space
    (:func:`hodolib.relative.motion.exact_relative_motion`, DOP853) and the relative
    states converted back (:func:`cartesian_to_shell`). Units: ``r_T = phi_T dot = 1``, so
    the times are the angles ``phi_T`` swept by the target.

    Parameters
    ----------
    shell0 : array_like
        Initial ``(lambda, sigma, lambda', sigma')``, shape (4,) or (m, 4).
    phi : array_like
        1-D array of angles ``phi_T`` since the initial state, any order and sign.
    rtol, atol : float, optional
        Tolerances of the integration, in units of ``r_T`` and ``r_T phi_T dot``. At the
        default ``1e-13`` the relative states are good to a few ``1e-14`` of ``r_T`` over
        two revolutions (at ``1e-12``, to a few ``1e-13``).

    Returns
    -------
    ndarray
        Shape ``(len(phi),) + shell0.shape``.

    Examples
    --------
    An interceptor on the target's circle, any distance ahead, stays where it is:

    >>> np.round(exact_shell_motion([0.0, 1.0, 0.0, 0.0], [0.0, np.pi]), 12) + 0.0
    array([[0., 1., 0., 0.],
           [0., 1., 0., 0.]])
    >>> exact_shell_motion([0.0, 1.0, 0.0, 0.0], [[0.0, 1.0]])
    Traceback (most recent call last):
    ...
    ValueError: t must be a 1-D array of times; got shape (1, 2)
    """
    shell0 = vectors("shell0", shell0, dims=(4,))
    exact = exact_relative_motion(
        _spatial(shell_to_cartesian(shell0)), phi, 1.0, 1.0, rtol=rtol, atol=atol
    )
    return cartesian_to_shell(exact[..., _PLANAR])


def cw_shell_propagate(shell0, phi):
    """The Cartesian linear solution from dimensionless shell states, in shell coordinates.

    The state is converted to the rotating frame, propagated by the Clohessy-Wiltshire
    solution (eqs. A.29b, A.30b: :func:`hodolib.relative.motion.cw_propagate`, ``r_T =
    phi_T dot = 1``) and converted back: the solution of Appendix A seen in the
    coordinates of Appendix B. Its straight axes leave the target's circle, so it degrades
    with the along-track separation, where :func:`shell_linear_propagate` does not.

    Parameters
    ----------
    shell0 : array_like
        Initial ``(lambda, sigma, lambda', sigma')``, shape (..., 4).
    phi : array_like
        Angle ``phi_T``, radians, broadcast against the batch of ``shell0``.

    Returns
    -------
    ndarray
        ``(lambda, sigma, lambda', sigma')``, shape ``broadcast(...) + (4,)``.

    Examples
    --------
    Near the target the two linear solutions agree; a quarter revolution ahead they do not:

    >>> near = [1e-3, 0.0, 0.0, 0.0]
    >>> bool(np.allclose(cw_shell_propagate(near, 1.0), shell_linear_propagate(near, 1.0),
    ...                  atol=1e-5))
    True
    >>> far = [1e-3, np.pi / 2, 0.0, 0.0]
    >>> bool(np.allclose(cw_shell_propagate(far, 1.0), shell_linear_propagate(far, 1.0),
    ...                  atol=1e-3))
    False
    """
    shell0 = vectors("shell0", shell0, dims=(4,))
    phi = finite("phi", phi)
    cw = cw_propagate(_spatial(shell_to_cartesian(shell0)), phi, 1.0)
    return cartesian_to_shell(cw[..., _PLANAR])
