"""Reference cases of thrusting relative motion, shared by the checks of Eades's Appendix D.

Six relative states and six constant thrusts of unit size, in the units of the linear
theory (positions in δ r_T, rates in δ r_T n, thrusts in δ r_T n²), scaled to a separation
δ in a circular target orbit. They include the zero state (Eades's ejected particle), a
purely radial and a purely along-track thrust, a drifting and a drift-free state, and a
particle behind the target.
"""

from dataclasses import dataclass, field

import numpy as np

from hodolib.twobody.validation import positive

__all__ = ["ThrustingCases", "LEO_THRUSTING"]

_UNIT_STATES = (
    (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),  # ejected particle
    (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    (1.0, 0.0, 0.0, 0.0, -2.0, 0.0),  # drift-free ellipse
    (0.5, -2.0, 0.3, 0.4, 0.2, -0.5),  # drifting, out of plane
    (-1.0, 1.5, -0.4, -0.3, 0.9, 0.2),
    (0.0, -3.0, 0.0, 0.0, 0.0, 0.0),  # behind the target
)
_UNIT_THRUSTS = (
    (1.0, 1.0, 1.0),
    (0.0, 1.0, 0.0),  # along-track only
    (1.0, 0.0, 0.0),  # radial only
    (0.3, -0.5, 0.4),
    (-0.6, 0.2, -0.3),
    (0.2, 0.4, 0.0),
)


@dataclass(frozen=True)
class ThrustingCases:
    """The unit cases in a circular target orbit of radius ``radius`` (km) about ``mu``.

    Attributes
    ----------
    mu : float
        Gravitational parameter (km³/s²).
    radius : float
        Target orbit radius (km).
    separations : tuple of float
        The separations δ the checks use, halving so that an error's order can be read.
    revolutions : float
        How long the cases are followed, in target revolutions.
    samples : int
        Number of times, evenly spaced over that span, endpoints included.

    Examples
    --------
    >>> cases = ThrustingCases(398600.4418, 6878.137)
    >>> states, thrusts = cases.scaled(1e-5)
    >>> states.shape, thrusts.shape
    ((6, 6), (6, 3))
    >>> round(float(np.abs(states[:, :3]).max()) * 1e3, 1)  # metres
    206.3
    >>> ThrustingCases(398600.4418, -1.0)
    Traceback (most recent call last):
    ...
    ValueError: radius must lie in (0, inf]; got -1.0
    """

    mu: float
    radius: float
    separations: tuple = (1e-5, 5e-6, 2.5e-6)
    revolutions: float = 2.0
    samples: int = 41
    unit_states: np.ndarray = field(
        default_factory=lambda: np.array(_UNIT_STATES), repr=False, compare=False
    )
    unit_thrusts: np.ndarray = field(
        default_factory=lambda: np.array(_UNIT_THRUSTS), repr=False, compare=False
    )

    def __post_init__(self):
        positive("mu", self.mu)
        positive("radius", self.radius)
        positive("separations", self.separations)

    @property
    def mean_motion(self):
        """The target's angular speed n (rad/s)."""
        return float(np.sqrt(self.mu / self.radius**3))

    @property
    def phi_grid(self):
        """The target's angle φ_T at the sample times (rad)."""
        return np.linspace(0.0, 2 * np.pi * self.revolutions, self.samples)

    @property
    def t_grid(self):
        """The sample times (s)."""
        return self.phi_grid / self.mean_motion

    @property
    def length_scale(self):
        """A unit state's six components in km and km/s, per unit of δ."""
        n = self.mean_motion
        return np.array([1, 1, 1, n, n, n]) * self.radius

    @property
    def thrust_scale(self):
        """A unit thrust in km/s², per unit of δ."""
        return self.radius * self.mean_motion**2

    def scaled(self, delta):
        """The states (km, km/s) and thrusts (km/s²) of the unit cases at separation δ."""
        delta = float(positive("delta", delta))
        return delta * self.unit_states * self.length_scale, (
            delta * self.unit_thrusts * self.thrust_scale
        )


#: The unit cases in the 500 km orbit of Eades's Appendix A.
LEO_THRUSTING = ThrustingCases(398600.4418, 6878.137)
