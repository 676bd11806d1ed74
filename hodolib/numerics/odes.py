"""Numerical integration of second-order systems given as accelerations.

The book checks many closed-form solutions against the equations of motion they solve,
integrated numerically with no knowledge of the solution. The equations usually come from
sympy (a lambdified acceleration); this module integrates them for many initial states at
once, with scipy's DOP853 at tight tolerances, so that a chapter states only the equations.
"""

import numpy as np
from scipy.integrate import solve_ivp

from hodolib.twobody.validation import finite, positive

__all__ = ["integrate_accelerations"]


def integrate_accelerations(acceleration, states0, times, *, rtol=1e-13, atol=None):
    """Integrate ``q'' = acceleration(t, q, q')`` for stacked initial states.

    Parameters
    ----------
    acceleration : callable
        ``acceleration(t, q, qdot)`` with ``q`` and ``qdot`` of shape ``(m, k)`` returns the
        accelerations, shape ``(m, k)`` (or a sequence of ``k`` arrays of shape ``(m,)``, as a
        lambdified sympy vector gives).
    states0 : array_like
        Initial states ``(q, qdot)``, shape ``(2k,)`` or ``(m, 2k)``.
    times : array_like
        Increasing (or decreasing) output times, the first being the initial time.
    rtol : float, optional
        DOP853's relative tolerance (1e-13 by default, near the limit of double precision).
    atol : float, optional
        Absolute tolerance; by default ``1e-15`` times the largest initial value, so that a
        small state is integrated to the same relative accuracy as a large one.

    Returns
    -------
    ndarray
        States at ``times``, shape ``(len(times),) + states0.shape``.

    Raises
    ------
    ValueError
        For a state of odd length, non-monotonic times, or a failed integration.

    Examples
    --------
    The harmonic oscillator ``q'' = -q`` from ``q = 1, q' = 0`` is ``cos t``:

    >>> t = np.linspace(0.0, 2 * np.pi, 5)
    >>> out = integrate_accelerations(lambda t, q, qd: -q, [1.0, 0.0], t)
    >>> bool(np.allclose(out[:, 0], np.cos(t), atol=1e-12))
    True
    >>> integrate_accelerations(lambda t, q, qd: -q, [1.0, 0.0, 0.0], t)
    Traceback (most recent call last):
    ...
    ValueError: states0 must hold positions and velocities (an even length); got shape (3,)
    """
    states0 = finite("states0", states0)
    if states0.ndim not in (1, 2) or states0.shape[-1] % 2:
        raise ValueError(
            "states0 must hold positions and velocities (an even length); got shape "
            f"{states0.shape}"
        )
    times = finite("times", times)
    steps = np.diff(times)
    if times.ndim != 1 or times.size < 2 or not (np.all(steps > 0) or np.all(steps < 0)):
        raise ValueError(f"times must be a strictly monotonic 1-D array; got {times!r}")
    stacked = np.atleast_2d(states0)
    m, width = stacked.shape
    k = width // 2
    if atol is None:
        atol = 1e-15 * max(float(np.abs(stacked).max()), np.finfo(float).tiny)
    atol = float(positive("atol", atol))

    def rhs(t, flat):
        s = flat.reshape(m, width)
        acc = acceleration(t, s[:, :k], s[:, k:])
        acc = np.broadcast_to(
            np.stack(acc, axis=-1) if isinstance(acc, (list, tuple)) else acc, (m, k)
        )
        return np.concatenate([s[:, k:], acc], axis=-1).ravel()

    sol = solve_ivp(
        rhs,
        (times[0], times[-1]),
        stacked.ravel(),
        method="DOP853",
        t_eval=times,
        rtol=rtol,
        atol=atol,
    )
    if not sol.success:
        raise ValueError(f"the integration failed: {sol.message}")
    return sol.y.T.reshape((times.size,) + states0.shape)
