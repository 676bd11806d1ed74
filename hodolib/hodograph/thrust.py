"""Thrust programs of powered flight: magnitude, direction and mass flow over time.

A thrust program says, at each time and state, how hard and in which direction the
engine pushes, in Altman's terms (Section 1.5, Fig. 1-9): the thrust magnitude ``T`` and
the thrust angle ``gamma`` measured from the local horizon ``j_nu`` towards the radius
``j_r`` (``T_r = T sin gamma``, ``T_nu = T cos gamma``), with the mass flow ``epsilon =
-dm/dt`` and the exhaust speed ``V_e = T / epsilon``.

Every program is an object with

- ``program(t, r, v, m) -> (T, gamma)``: times ``t`` (scalar or shape (n,)), positions
  and velocities of shape (n, 2), masses of shape (n,); arrays of shape (n,) out;
- ``program.mass_flow(t) -> epsilon``;
- ``program.switch_times``: the sorted times where the thrust is discontinuous, where an
  integrator must stop and restart;
- ``program.mass_drops``: ``((time, fraction), ...)``, the fractions of the current mass
  jettisoned at staging times (empty but for :func:`staged`).

A burn is on over ``t_on <= t < t_off``. The integrators of :mod:`hodolib.hodograph.powered`
take any object with these four members.
"""

import numpy as np

from hodolib.twobody.validation import finite, in_range, positive

__all__ = ["ThrustProgram", "coast", "constant_angle", "retro", "staged", "tangential"]


def _flight_path_angle(r, v):
    """Angle of ``v`` above the local horizon of ``r``, ``atan2(V_r, V_nu)``."""
    rn = np.linalg.norm(r, axis=-1)
    v_r = np.sum(r * v, axis=-1) / rn
    v_nu = (r[..., 0] * v[..., 1] - r[..., 1] * v[..., 0]) / rn
    return np.arctan2(v_r, v_nu)


class ThrustProgram:
    """A burn of constant thrust and mass flow over ``t_on <= t < t_off``.

    Build one with :func:`constant_angle`, :func:`tangential`, :func:`retro` or
    :func:`coast`; the direction rule is ``steering(r, v) -> gamma``.

    Parameters
    ----------
    thrust : float
        Thrust magnitude T, >= 0, while the burn is on.
    exhaust_speed : float
        Exhaust speed V_e, > 0; the mass flow is ``T / V_e`` while on.
    steering : callable
        ``steering(r, v)`` -> gamma, shape (n,), from r, v of shape (n, 2).
    t_on, t_off : float
        The burn window, ``t_on < t_off`` (``t_on`` may be ``-inf``, ``t_off`` ``inf``).
    name : str
        A short description, for ``repr``.
    """

    def __init__(self, thrust, exhaust_speed, steering, t_on=0.0, t_off=np.inf, name="burn"):
        self.thrust = float(in_range("thrust", thrust, 0.0))
        self.exhaust_speed = float(positive("exhaust_speed", exhaust_speed))
        t_on, t_off = float(np.asarray(t_on, dtype=float)), float(np.asarray(t_off, dtype=float))
        if np.isnan(t_on) or t_on == np.inf:
            raise ValueError(f"t_on must be a number below inf; got {t_on!r}")
        if np.isnan(t_off) or t_off <= t_on:
            raise ValueError(f"t_off must be greater than t_on = {t_on!r}; got {t_off!r}")
        self.t_on, self.t_off = t_on, t_off
        self.steering = steering
        self.name = name
        self.switch_times = tuple(x for x in (t_on, t_off) if np.isfinite(x))
        self.mass_drops = ()

    def __repr__(self):
        return (
            f"{self.name}(thrust={self.thrust!r}, exhaust_speed={self.exhaust_speed!r}, "
            f"t_on={self.t_on!r}, t_off={self.t_off!r})"
        )

    def active(self, t):
        """True where the burn is on, ``t_on <= t < t_off``."""
        t = np.asarray(t, dtype=float)
        return (t >= self.t_on) & (t < self.t_off)

    def __call__(self, t, r, v, m):
        """Thrust magnitude and angle ``(T, gamma)`` at times ``t`` and states ``r, v, m``."""
        r = np.atleast_2d(np.asarray(r, dtype=float))
        v = np.atleast_2d(np.asarray(v, dtype=float))
        n = np.broadcast_shapes(r.shape[:-1], v.shape[:-1], np.shape(m), np.shape(t))
        thrust = np.broadcast_to(np.where(self.active(t), self.thrust, 0.0), n)
        gamma = np.broadcast_to(np.asarray(self.steering(r, v), dtype=float), n)
        return thrust.astype(float), gamma.astype(float)

    def mass_flow(self, t):
        """Mass flow ``epsilon = -dm/dt = T / V_e`` while on, zero otherwise."""
        return np.where(self.active(t), self.thrust / self.exhaust_speed, 0.0)


def constant_angle(thrust, gamma, exhaust_speed, t_on=0.0, t_off=np.inf):
    """Thrust at a constant angle ``gamma`` from the local horizon (Fig. 1-9).

    Parameters
    ----------
    thrust : float
        Thrust magnitude T, >= 0.
    gamma : float
        Thrust angle from ``j_nu`` towards ``j_r``, radians (finite).
    exhaust_speed : float
        Exhaust speed V_e, > 0.
    t_on, t_off : float, optional
        Burn window ``t_on <= t < t_off``.

    Returns
    -------
    ThrustProgram

    Examples
    --------
    >>> p = constant_angle(0.01, 0.3, 1.0, t_off=20.0)
    >>> T, g = p(np.array([0.0, 20.0]), np.array([[1.0, 0.0]] * 2), np.array([[0.0, 1.0]] * 2),
    ...          np.ones(2))
    >>> T.tolist(), g.tolist(), p.mass_flow(5.0).item(), p.switch_times
    ([0.01, 0.0], [0.3, 0.3], 0.01, (0.0, 20.0))
    >>> constant_angle(-1.0, 0.3, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: thrust must lie in [0, inf]; got -1.0
    """
    gamma = float(finite("gamma", gamma))

    def steering(r, v):
        return np.full(np.shape(r)[:-1], gamma)

    return ThrustProgram(thrust, exhaust_speed, steering, t_on, t_off, name="constant_angle")


def tangential(thrust, exhaust_speed, t_on=0.0, t_off=np.inf):
    """Thrust along the velocity: ``gamma`` equals the flight-path angle ``theta``.

    Examples
    --------
    At 45 degrees above the horizon the velocity (and so the thrust) has ``gamma = pi/4``:

    >>> p = tangential(0.05, 1.0)
    >>> round(float(p(0.0, [[1.0, 0.0]], [[1.0, 1.0]], [1.0])[1][0] / np.pi), 12)
    0.25
    """
    return ThrustProgram(thrust, exhaust_speed, _flight_path_angle, t_on, t_off, name="tangential")


def retro(thrust, exhaust_speed, t_on=0.0, t_off=np.inf):
    """Thrust against the velocity: ``gamma = theta + pi``.

    Examples
    --------
    >>> p = retro(0.05, 1.0)
    >>> round(float(p(0.0, [[1.0, 0.0]], [[0.0, 1.0]], [1.0])[1][0] / np.pi), 12)
    1.0
    """

    def steering(r, v):
        return _flight_path_angle(r, v) + np.pi

    return ThrustProgram(thrust, exhaust_speed, steering, t_on, t_off, name="retro")


def coast():
    """No thrust and no mass flow, at every time (a ballistic arc).

    Examples
    --------
    >>> p = coast()
    >>> p(3.0, [[1.0, 0.0]], [[0.0, 1.0]], [1.0])[0].tolist(), p.switch_times
    ([0.0], ())
    """
    return ThrustProgram(
        0.0, 1.0, lambda r, v: np.zeros(np.shape(r)[:-1]), -np.inf, np.inf, name="coast"
    )


class _Staged:
    """Stages in turn, with mass fractions dropped at the staging times."""

    def __init__(self, stages, drops):
        self.stages = tuple(stages)
        if not self.stages:
            raise ValueError("stages must hold at least one thrust program; got none")
        for k, (a, b) in enumerate(zip(self.stages[:-1], self.stages[1:], strict=True)):
            if b.t_on < a.t_off:
                raise ValueError(
                    f"stage {k + 1} must start at or after stage {k} ends (t_off = "
                    f"{a.t_off!r}); got t_on = {b.t_on!r}"
                )
        drops = np.atleast_1d(in_range("drops", drops, 0.0, 1.0, high_open=True))
        if drops.ndim != 1 or len(drops) > len(self.stages):
            raise ValueError(
                f"drops must hold at most one fraction per stage ({len(self.stages)}); "
                f"got shape {drops.shape}"
            )
        times = [s.t_off for s in self.stages[: len(drops)]]
        if not np.all(np.isfinite(times)):
            raise ValueError("a mass drop needs its stage to end (finite t_off); got inf")
        self.mass_drops = tuple(
            (float(x), float(f)) for x, f in zip(times, drops, strict=True) if f > 0.0
        )
        self.switch_times = tuple(
            sorted(
                {x for s in self.stages for x in s.switch_times} | {x for x, _ in self.mass_drops}
            )
        )

    def __repr__(self):
        return f"staged({list(self.stages)!r}, drops={[f for _, f in self.mass_drops]!r})"

    def __call__(self, t, r, v, m):
        thrust, gamma = self.stages[0](t, r, v, m)
        thrust, gamma = thrust.copy(), gamma.copy()
        for stage in self.stages[1:]:
            on = np.broadcast_to(stage.active(t), thrust.shape)
            T_k, g_k = stage(t, r, v, m)
            thrust = np.where(on, T_k, thrust)
            gamma = np.where(on, g_k, gamma)
        return thrust, gamma

    def mass_flow(self, t):
        return sum(s.mass_flow(t) for s in self.stages)


def staged(stages, drops):
    """Thrust programs run in turn, jettisoning mass fractions at the staging times.

    Parameters
    ----------
    stages : sequence of ThrustProgram
        Burns in time order, each starting at or after the previous one ends.
    drops : array_like
        ``drops[k]`` in [0, 1) is the fraction of the current mass jettisoned when stage
        ``k`` ends (at its ``t_off``); at most one per stage, zeros allowed.

    Returns
    -------
    program
        With ``mass_drops = ((t_off_k, drops[k]), ...)``.

    Examples
    --------
    Altman's staging case S1: 0.2 of the mass dropped at t* = 5 between two burns.

    >>> s1 = staged([constant_angle(0.02, 0.3, 1.0, 0.0, 5.0),
    ...              constant_angle(0.01, 0.3, 1.0, 5.0, 10.0)], drops=[0.2])
    >>> s1.mass_drops, s1.switch_times, s1.mass_flow(np.array([1.0, 6.0, 11.0])).tolist()
    (((5.0, 0.2),), (0.0, 5.0, 10.0), [0.02, 0.01, 0.0])
    >>> staged([constant_angle(0.02, 0.3, 1.0, 0.0, 5.0)], drops=[1.0])
    Traceback (most recent call last):
    ...
    ValueError: drops must lie in [0, 1); got 1.0
    """
    return _Staged(stages, drops)
