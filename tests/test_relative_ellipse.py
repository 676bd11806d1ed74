import numpy as np
import pytest

from hodolib.relative import ellipse as re
from hodolib.relative import motion as rm
from hodolib.twobody import conics

rng = np.random.default_rng(72)
STATES = rng.normal(scale=1e-3, size=(7, 6))
PHI = np.linspace(-3.0, 15.0, 41)


def test_position_and_hodograph_match_the_state_transition_matrix():
    # The ellipse form and the STM of relative_motion share no code: agreement to rounding.
    linear = rm.cw_propagate(STATES, PHI[:, None], 1.0)
    pos = re.relative_ellipse_position(STATES, PHI[:, None])
    vel = re.relative_velocity(STATES, PHI[:, None])
    assert pos.shape == vel.shape == (41, 7, 2)
    np.testing.assert_allclose(pos, linear[..., [0, 1]], rtol=0, atol=1e-16)
    np.testing.assert_allclose(vel, linear[..., [3, 4]], rtol=0, atol=1e-16)


def test_implicit_ellipse_and_eccentricity():
    pos = re.relative_ellipse_position(STATES, PHI[:, None])
    centre = re.ellipse_centre(STATES)
    a, b = re.ellipse_semi_axes(STATES)[..., 1], re.ellipse_semi_axes(STATES)[..., 0]
    drifted = pos[..., 1] - centre[..., 1] - re.along_track_drift(STATES) * PHI[:, None]
    lhs = ((pos[..., 0] - centre[..., 0]) / b) ** 2 + (drifted / a) ** 2
    np.testing.assert_allclose(lhs, 1.0, rtol=0, atol=1e-12)
    assert re.RELATIVE_ELLIPSE_ECCENTRICITY == pytest.approx(np.sqrt(1 - 0.25), abs=1e-16)


def test_drift_is_the_hodograph_centre_and_minus_three_halves_xi_c():
    drift = re.along_track_drift(STATES)
    np.testing.assert_allclose(re.relative_velocity_centre(STATES)[:, 1], drift, atol=1e-18)
    np.testing.assert_allclose(drift, -1.5 * re.ellipse_centre(STATES)[:, 0], atol=1e-18)
    # One revolution of the STM moves the state along the track by 2 pi eta_drift.
    linear = rm.cw_propagate(STATES, 2 * np.pi, 1.0)
    np.testing.assert_allclose(linear[:, 1] - STATES[:, 1], 2 * np.pi * drift, atol=1e-15)


def test_no_drift_and_centred_states():
    xi0, xip0 = rng.normal(size=(2, 5)) * 1e-3
    state = np.zeros((5, 6))
    state[:, 0], state[:, 3] = xi0, xip0
    state[:, 4] = re.no_drift_along_track_rate(xi0)
    np.testing.assert_allclose(re.along_track_drift(state), 0.0, atol=1e-18)
    np.testing.assert_allclose(re.in_plane_amplitude(state), np.hypot(xi0, xip0), rtol=1e-14)
    centred = re.centred_ellipse_state(xi0, xip0)
    np.testing.assert_allclose(re.ellipse_centre(centred), 0.0, atol=1e-18)
    # Eq. II.11: xi = xi_0 cos + xi'_0 sin, eta = eta_0 cos + eta'_0 sin.
    pos = re.relative_ellipse_position(centred, PHI[:, None])
    c, s = np.cos(PHI)[:, None], np.sin(PHI)[:, None]
    np.testing.assert_allclose(pos[..., 0], xi0 * c + xip0 * s, atol=1e-17)
    np.testing.assert_allclose(pos[..., 1], centred[:, 1] * c + centred[:, 4] * s, atol=1e-17)
    # Eq. II.10: K_3 = atan2(-xi'_0, xi_0) once the drift vanishes.
    np.testing.assert_allclose(re.ellipse_phase(centred), np.arctan2(-xip0, xi0), atol=1e-15)


def test_equal_period_rate_gives_the_target_semi_major_axis():
    # The vis-viva closed form against the semi-major axis of the inertial state, which it
    # does not use; and its first-order part is the linear no-drift condition (II.7).
    for scale in (1e-3, 1e-1):
        states = rng.normal(scale=scale, size=(9, 6))
        states[:, 4] = re.equal_period_along_track_rate(states)
        r, v = rm.rotating_to_inertial(states, [1.0, 0, 0], [0, 1.0, 0])
        np.testing.assert_allclose(conics.semi_major_axis(r, v), 1.0, rtol=0, atol=1e-14)
    deltas = np.array([1e-3, 5e-4])
    units = rng.normal(size=(4, 6))
    gaps = [
        np.abs(
            re.equal_period_along_track_rate(d * units)
            - re.no_drift_along_track_rate(d * units[:, 0])
        ).max()
        for d in deltas
    ]
    assert np.log2(gaps[0] / gaps[1]) == pytest.approx(2, abs=0.05)
    assert re.equal_period_along_track_rate(np.zeros((2, 3, 6))).shape == (2, 3)


def test_loop_ratio_decides_whether_the_along_track_rate_reverses():
    states = np.array(
        [[1, 0, 0, 0, 0, 0], [0, 0, 0, 0, 1, 0], [1, 0, 0, 0, -1, 0], [1, 0, 0, 0, -2, 0.0]]
    )
    ratio = re.loop_ratio(states)
    np.testing.assert_allclose(ratio[:3], [1.0, 4 / 3, 2 / 3])
    assert np.isinf(ratio[3])
    eta_rate = re.relative_velocity(states[:3], np.linspace(0, 2 * np.pi, 2001)[:, None])[..., 1]
    reverses = (eta_rate.max(axis=0) > 1e-9) & (eta_rate.min(axis=0) < -1e-9)
    assert list(reverses) == [False, True, False]


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: re.ellipse_centre([1.0, 0, 0]), r"state0 must have shape \(\.\.\., 6\)"),
        (lambda: re.along_track_drift([np.nan, 0, 0, 0, 0, 0]), "state0"),
        (lambda: re.relative_ellipse_position(np.zeros(6), np.inf), "phi_T"),
        (lambda: re.relative_ellipse_position(np.zeros((3, 6)), np.zeros(4)), "broadcast"),
        (lambda: re.centred_ellipse_state([1.0, 2.0], [1.0, 2.0, 3.0]), "broadcast"),
        (lambda: re.no_drift_along_track_rate(np.nan), "xi_0"),
        (lambda: re.equal_period_along_track_rate([1.5, 0, 0, 0, 0, 0]), "no orbit"),
        (lambda: re.equal_period_along_track_rate([0, 0, 0, 0, 0]), "state0"),
    ],
)
def test_bad_input_raises(call, message):
    with pytest.raises(ValueError, match=message):
        call()
