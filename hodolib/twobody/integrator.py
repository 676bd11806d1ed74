"""Independent numerical reference for two-body motion.

The equations of motion ``r'' = -mu r / |r|**3`` (plus an optional perturbing acceleration)
are integrated with scipy's DOP853 at tight tolerances. This module deliberately shares
no algebra with :mod:`hodolib.twobody.conics` -- no conic, anomaly or Kepler's equation -- so that
agreement between the two is evidence that both are right.

Units are any consistent set; ``mu`` defaults to 1.0 (canonical units). States are
planar, shape (..., 2), or spatial, shape (..., 3).
"""

import numpy as np
from scipy.integrate import solve_ivp

from hodolib.twobody.validation import finite, positive, vectors

__all__ = ["integrate_two_body", "two_body_acceleration"]


def two_body_acceleration(r, mu=1.0):
    """Point-mass gravitational acceleration ``-mu r / |r|**3``.

    Parameters
    ----------
    r : array_like
        Position, shape (..., 2) or (..., 3), nonzero.
    mu : array_like, optional
        Gravitational parameter, > 0, broadcast against ``r.shape[:-1]``.

    Returns
    -------
    ndarray
        The acceleration, shape of ``r``.

    Examples
    --------
    >>> two_body_acceleration([2.0, 0.0, 0.0])
    array([-0.25, -0.  , -0.  ])
    >>> two_body_acceleration([0.0, 0.0])
    Traceback (most recent call last):
    ...
    ValueError: r must be nonzero (the attracting centre is at the origin); got |r| = 0
    """
    r = vectors("r", r)
    mu = positive("mu", mu)
    rn = np.sqrt(np.sum(r * r, axis=-1))
    if (rn == 0.0).any():
        raise ValueError("r must be nonzero (the attracting centre is at the origin); got |r| = 0")
    return -mu[..., None] * r / rn[..., None] ** 3


def _scalar_positive(name, x):
    x = positive(name, x)
    if x.ndim != 0:
        raise ValueError(f"{name} must be a scalar; got shape {x.shape}")
    return float(x)


def integrate_two_body(r0, v0, t, mu=1.0, *, acceleration=None, rtol=1e-12, atol=1e-12):
    """Integrate the two-body problem numerically (DOP853) and sample it at times ``t``.

    Parameters
    ----------
    r0, v0 : array_like
        State at t = 0: shape (dim,) for one body, or (n, dim) for n independent initial
        states, dim = 2 or 3. Several states are integrated as one stacked system of
        2 n dim equations (one vectorised right-hand side, one shared adaptive step), so
        every state is held to the tolerances with the step size of the most demanding.
    t : array_like
        1-D array of times, measured from the epoch of (r0, v0). Any order, either sign,
        repeats allowed; t = 0 returns the initial state exactly. The integration runs
        forward from 0 to max(t) and, separately, backward from 0 to min(t).
    mu : float, optional
        Gravitational parameter, > 0.
    acceleration : callable, optional
        ``acceleration(t, r, v)`` returning a perturbing (e.g. thrust) acceleration of the
        same shape as ``r0``; it receives copies of the current r and v with that shape.
    rtol, atol : float, optional
        Relative and absolute tolerances passed to ``solve_ivp`` (atol is in the units of
        r and v, so scale it for non-canonical units). With the defaults the global
        relative error over one period is ~1e-10 for e <= 0.5, 4e-9 at e = 0.9, and
        grows like (1 - e)**-2.5 (1.4e-6 at e = 0.99, 4e-4 at e = 0.999): the step error
        at periapsis feeds the small orbital energy and so the period.

    Returns
    -------
    r, v : ndarray
        Shape (len(t), dim) for one state, (len(t), n, dim) for n states.

    Raises
    ------
    ValueError
        For bad shapes or values, or if ``acceleration`` returns the wrong shape.
    TypeError
        If ``acceleration`` is given but is not callable.
    RuntimeError
        If the integrator fails (the solver's message is included), e.g. on collision.

    Examples
    --------
    A circular orbit returns to its start after one period 2 pi:

    >>> r, v = integrate_two_body([1.0, 0.0], [0.0, 1.0], [0.0, np.pi, 2 * np.pi])
    >>> np.round(r, 9) + 0.0
    array([[ 1.,  0.],
           [-1.,  0.],
           [ 1.,  0.]])
    """
    r0 = vectors("r0", r0)
    v0 = vectors("v0", v0)
    if r0.shape != v0.shape:
        raise ValueError(f"r0 and v0 must have the same shape; got {r0.shape} and {v0.shape}")
    if r0.ndim > 2:
        raise ValueError(f"r0 must have shape (dim,) or (n, dim); got shape {r0.shape}")
    if (np.sqrt(np.sum(r0 * r0, axis=-1)) == 0.0).any():
        raise ValueError("r0 must be nonzero (the attracting centre is at the origin); got 0")
    t = finite("t", t)
    if t.ndim != 1:
        raise ValueError(f"t must be a 1-D array of times; got shape {t.shape}")
    mu = _scalar_positive("mu", mu)
    rtol = _scalar_positive("rtol", rtol)
    atol = _scalar_positive("atol", atol)
    if acceleration is not None and not callable(acceleration):
        raise TypeError(
            f"acceleration must be callable as acceleration(t, r, v); got {acceleration!r}"
        )

    shape = r0.shape
    size = r0.size

    def rhs(time, y):
        r = y[:size].reshape(shape)
        v = y[size:].reshape(shape)
        rn = np.sqrt(np.sum(r * r, axis=-1, keepdims=True))
        a = -mu * r / rn**3
        if acceleration is not None:
            # Copies, so that a callback cannot alter the solver's state in place.
            extra = np.asarray(acceleration(time, r.copy(), v.copy()), dtype=float)
            if extra.shape != shape:
                raise ValueError(
                    f"acceleration must return an array of shape {shape}; got {extra.shape}"
                )
            a = a + extra
        return np.concatenate([v.ravel(), a.ravel()])

    y0 = np.concatenate([r0.ravel(), v0.ravel()])
    out = np.empty((t.size, 2 * size))
    out[t == 0.0] = y0
    for side in (t > 0.0, t < 0.0):
        if not side.any():
            continue
        times = np.unique(t[side])
        forward = times[0] > 0.0
        t_eval = times if forward else times[::-1]
        sol = solve_ivp(
            rhs,
            (0.0, t_eval[-1]),
            y0,
            method="DOP853",
            t_eval=t_eval,
            rtol=rtol,
            atol=atol,
        )
        if sol.status < 0:
            raise RuntimeError(f"two-body integration failed: {sol.message}")
        y = sol.y if forward else sol.y[:, ::-1]
        out[side] = y[:, np.searchsorted(times, t[side])].T
    r = out[:, :size].reshape((t.size,) + shape)
    v = out[:, size:].reshape((t.size,) + shape)
    return r, v
