"""Cross-check against an independent implementation: the Clohessy-Wiltshire propagator of
the `beyond` flight-dynamics library (optional: `pip install -e .[crosscheck]`).

`beyond` works in the target's QSW (Hill) frame, which is Eades's frame: Q radial out, S
along-track, W along the orbit normal. Its code shares nothing with hodolib's.
"""

import numpy as np
import pytest

beyond = pytest.importorskip(
    "beyond", reason="the optional cross-check needs `beyond` (pip install -e .[crosscheck])"
)

from beyond.dates import Date, timedelta  # noqa: E402
from beyond.frames.frames import HillFrame  # noqa: E402
from beyond.orbits import StateVector  # noqa: E402
from beyond.propagators.rpo.cw import ClohessyWiltshire  # noqa: E402

from hodolib.relative.motion import cw_propagate  # noqa: E402
from hodolib.relative.thrusting import thrusting_propagate  # noqa: E402

EPOCH = Date(2020, 1, 1)
# Both evaluate the same closed form in double precision: agreement to round-off, relative
# to the size of the motion.
RTOL = 1e-12


def propagator(a):
    return ClohessyWiltshire(a, frame=HillFrame("QSW"))


def cases(seed=1972, n=12):
    rng = np.random.default_rng(seed)
    states = rng.normal(size=(n, 6)) * [100, 100, 100, 0.1, 0.1, 0.1]
    # whole seconds: beyond's dates keep microseconds, so other times would be rounded
    times = np.round(rng.uniform(-6000, 20000, n))
    return states, times


@pytest.mark.parametrize("a", [6778e3, 7000e3, 42164e3])
def test_free_motion_agrees(a):
    prop = propagator(a)
    states, times = cases()
    for state, t in zip(states, times, strict=True):
        prop.orbit = StateVector(state, EPOCH, "cartesian", prop.frame)
        theirs = np.array(prop.propagate(timedelta(seconds=float(t))))
        ours = cw_propagate(state, t, prop.n)
        scale = np.abs(theirs).max()
        np.testing.assert_allclose(ours, theirs, rtol=0, atol=RTOL * scale)


def test_constant_thrust_agrees():
    prop = propagator(7000e3)
    states, times = cases(seed=5)
    thrust = np.array([2e-5, -1e-5, 3e-6])  # m/s^2 along Q, S, W
    for state, t in zip(states, times, strict=True):
        orb = StateVector(state, EPOCH, "cartesian", prop.frame)
        theirs = np.array(prop._propagate(EPOCH + timedelta(seconds=float(t)), orb, thrust))
        ours = thrusting_propagate(state, thrust, t, prop.n)
        scale = np.abs(theirs).max()
        np.testing.assert_allclose(ours, theirs, rtol=0, atol=RTOL * scale)
