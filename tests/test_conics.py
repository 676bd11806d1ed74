"""Tests of hodolib.twobody.conics: conic invariants, anomaly conversions, Kepler solvers,
elements <-> state and analytic propagation.

Tolerances are stated in units of the double-precision machine epsilon EPS and scaled by
the conditioning of the quantity where that is not of order one (see each test).
Exact references come from mpmath at 50 digits or from closed forms that share no code
with the function under test.
"""

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hodolib.twobody import conics

EPS = np.finfo(float).eps
TAU = 2.0 * np.pi
mpmath.mp.dps = 50

FAST = settings(max_examples=60, deadline=None)

# Eccentricities that stress the elliptic solver: circular, near-parabolic and the last
# double below 1.
ELLIPTIC_E = [0.0, 1e-12, 0.1, 0.5, 0.9, 0.99, 1 - 1e-6, 1 - 1e-9, 1 - 1e-12, np.nextafter(1, 0)]
HYPERBOLIC_E = [1 + 1e-12, 1 + 1e-9, 1.0001, 1.5, 2.0, 10.0, 1e3, 1e6]

elliptic_e = st.one_of(
    st.sampled_from(ELLIPTIC_E), st.floats(0.0, 1.0, exclude_max=True, allow_subnormal=False)
)
hyperbolic_e = st.one_of(
    st.sampled_from(HYPERBOLIC_E), st.floats(1.0, 50.0, exclude_min=True, allow_subnormal=False)
)
angle = st.floats(-TAU, TAU, allow_subnormal=False)


def exact_kepler_residual(E, e, M):
    """|E - e sin E - M| in 50-digit arithmetic, for the doubles E, e, M."""
    E, e, M = mpmath.mpf(float(E)), mpmath.mpf(float(e)), mpmath.mpf(float(M))
    return abs(E - e * mpmath.sin(E) - M)


def exact_hyperbolic_error(H, e, M):
    """Distance of the double H from the exact root of e sinh H - H = M (one Newton step
    in 50-digit arithmetic, exact to second order)."""
    H, e, M = mpmath.mpf(float(H)), mpmath.mpf(float(e)), mpmath.mpf(float(M))
    return abs((e * mpmath.sinh(H) - H - M) / (e * mpmath.cosh(H) - 1))


def random_elements(rng, n, *, hyperbolic_fraction=0.3):
    """Random ellipses and hyperbolas with the true anomaly well inside any asymptote."""
    hyperbolic = rng.random(n) < hyperbolic_fraction
    e = np.where(hyperbolic, rng.uniform(1.001, 4.0, n), rng.uniform(0.0, 0.95, n))
    p = rng.uniform(0.3, 3.0, n)
    inc = rng.uniform(0.0, np.pi, n)
    raan = rng.uniform(0.0, TAU, n)
    argp = rng.uniform(0.0, TAU, n)
    limit = np.where(hyperbolic, 0.8 * np.arccos(-1.0 / np.maximum(e, 1.0)), np.pi)
    nu = rng.uniform(-1.0, 1.0, n) * limit
    return p, e, inc, raan, argp, nu


def state_condition(r, v, p):
    """Conditioning of the elements of a state: |r||v|/|h| (r nearly parallel to v) times
    r/p = 1/(1 + e cos nu), which is large near the apoapsis of a near-parabolic ellipse,
    where 1 - e is known only to the absolute rounding of e."""
    rn = np.linalg.norm(r, axis=-1)
    h = np.linalg.norm(np.cross(r, v), axis=-1)
    return rn * np.linalg.norm(v, axis=-1) / h * np.maximum(1.0, rn / p)


# ---------------------------------------------------------------------------
# the conic


def test_radius_at_apsides_and_latus_rectum():
    p, e = 1.7, 0.3
    r = conics.radius(p, e, np.array([0.0, np.pi / 2, np.pi]))
    np.testing.assert_allclose(r, [p / 1.3, p, p / 0.7], rtol=4 * EPS)


def test_radius_broadcasts():
    r = conics.radius(np.array([[1.0], [2.0]]), np.array([0.0, 0.5, 2.0]), 0.0)
    assert r.shape == (2, 3)
    np.testing.assert_allclose(r, [[1, 1 / 1.5, 1 / 3], [2, 2 / 1.5, 2 / 3]], rtol=4 * EPS)


def test_hyperbola_radius_grows_toward_asymptote():
    e = 2.0
    limit = np.arccos(-1.0 / e)
    nu = limit * np.array([0.0, 0.9, 0.99, 0.999999])
    r = conics.radius(1.0, e, nu)
    assert np.all(np.diff(r) > 0)
    assert r[-1] > 1e5


@given(p=st.floats(0.1, 10.0), e=st.floats(0.0, 3.0), frac=st.floats(-0.999, 0.999))
@FAST
def test_perifocal_state_is_on_the_conic(p, e, frac):
    mu = 2.5
    limit = np.pi if e < 1 else np.arccos(-1.0 / e)
    nu = frac * limit
    r, v = conics.perifocal_state(p, e, nu, mu)
    rn = np.linalg.norm(r)
    h = r[0] * v[1] - r[1] * v[0]
    # Far out on a near-parabolic conic 1 + e cos nu = p / r is small and r, v are large:
    # rounding is relative to these scales, so the tolerances carry them.
    cond = rn * np.linalg.norm(v) / h + rn / p
    # Focus-directrix property r = p - e x, and the direction along the true anomaly.
    assert rn + e * r[0] == pytest.approx(p, abs=8 * EPS * (rn + e * abs(r[0]) + p))
    assert np.arctan2(r[1], r[0]) == pytest.approx(nu, abs=8 * EPS)
    # Integrals of the conic: h = sqrt(mu p), energy = -mu (1 - e^2) / (2 p).
    assert h == pytest.approx(np.sqrt(mu * p), rel=16 * EPS * cond)
    energy = 0.5 * v @ v - mu / rn
    scale = 0.5 * v @ v + mu / rn + mu / p
    assert energy == pytest.approx(-mu * (1 - e * e) / (2 * p), abs=16 * EPS * scale)
    # Flight-path angle from the vectors themselves: radial over transverse speed.
    gamma = np.arctan2(r @ v, h)
    assert conics.flight_path_angle(e, nu) == pytest.approx(gamma, abs=16 * EPS * cond)


def test_flight_path_angle_is_zero_at_apsides_and_positive_outbound():
    gamma = conics.flight_path_angle(0.6, np.array([0.0, 1.0, np.pi, -1.0]))
    assert gamma[0] == 0.0
    assert gamma[1] > 0.0
    assert abs(gamma[2]) < 1e-15
    assert gamma[3] == -gamma[1]


# ---------------------------------------------------------------------------
# elliptic anomalies and Kepler's equation

SPECIAL_M = [0.0, 1e-300, 1e-20, 1e-10, 1e-5, 0.1, 1.0, 3.0, np.pi, -np.pi, 10.0, 1e3, -1e5]


@pytest.mark.parametrize("e", ELLIPTIC_E)
def test_kepler_solver_residual_within_4_ulp(e):
    # The stated accuracy: exact |E - e sin E - M| below 4 ulp of max(|M|, 1).
    M = np.array(SPECIAL_M)
    E = conics.mean_to_eccentric(M, e)
    for Ei, Mi in zip(E, M, strict=True):
        assert exact_kepler_residual(Ei, e, Mi) <= 4 * np.spacing(max(abs(Mi), 1.0))


@given(e=elliptic_e, M=st.floats(-1e4, 1e4, allow_subnormal=False))
@FAST
def test_kepler_solver_residual_random(e, M):
    E = conics.mean_to_eccentric(M, e)
    assert exact_kepler_residual(E, e, M) <= 4 * np.spacing(max(abs(M), 1.0))


def test_kepler_solver_near_parabolic_tiny_mean_anomaly():
    # e = 1 - 1e-9, M = 1e-10 is the hardest corner: E ~ (6 M)^(1/3) >> M.
    e, M = 1 - 1e-9, 1e-10
    E = float(conics.mean_to_eccentric(M, e))
    Ee, Me = mpmath.mpf(e), mpmath.mpf(M)
    exact = mpmath.findroot(lambda x: x - Ee * mpmath.sin(x) - Me, mpmath.mpf(8e-4))
    assert abs(E - exact) <= 2 * np.spacing(E)
    # ... and the relative accuracy of M survives the round trip.
    assert float(conics.eccentric_to_mean(E, e)) == pytest.approx(M, rel=4 * EPS)


@given(e=elliptic_e, M=st.floats(-np.pi, np.pi, allow_subnormal=False))
@FAST
def test_mean_eccentric_mean_round_trip_relative(e, M):
    # eccentric_to_mean avoids cancellation, so even tiny M come back to a few ulp.
    M2 = conics.eccentric_to_mean(conics.mean_to_eccentric(M, e), e)
    assert abs(M2 - M) <= 8 * np.spacing(abs(M))


@given(e=elliptic_e, E=st.floats(-20.0, 20.0, allow_subnormal=False))
@FAST
def test_eccentric_mean_eccentric_round_trip(e, E):
    E2 = conics.mean_to_eccentric(conics.eccentric_to_mean(E, e), e)
    # dE/dM = 1 / (1 - e cos E) amplifies the rounding of M; add that term.
    slope = 1.0 / ((1 - e) + 2 * e * np.sin(E / 2) ** 2)
    assert abs(E2 - E) <= 8 * np.spacing(abs(E)) + 4 * EPS * min(slope, 1e16) * max(abs(E), 1)


def test_kepler_solver_vectorised_and_revolution_preserving():
    M = np.linspace(-3.0, 3.0, 7)[:, None]
    e = np.array([0.0, 0.3, 0.97])
    E = conics.mean_to_eccentric(M, e)
    assert E.shape == (7, 3)
    E_later = conics.mean_to_eccentric(M + 5 * TAU, e)
    np.testing.assert_allclose(E_later - E, 5 * TAU, rtol=0, atol=64 * EPS * 5 * TAU)
    np.testing.assert_array_equal(conics.mean_to_eccentric(M, 0.0)[:, 0], M[:, 0])


@given(e=st.floats(0.0, 0.999999), nu=angle)
@FAST
def test_true_to_eccentric_matches_half_angle_formula(e, nu):
    # Independent form: tan(E/2) = sqrt((1 - e)/(1 + e)) tan(nu/2), on the same branch.
    E = conics.true_to_eccentric(nu, e)
    expected = np.arctan2(np.sqrt(1 - e * e) * np.sin(nu), e + np.cos(nu))
    wrapped = np.angle(np.exp(1j * (E - expected)))
    # Near nu = pi with e -> 1 dE/dnu = sqrt((1 - e)/(1 + e)) ... / small: allow for it.
    assert abs(wrapped) <= 1e-13 / np.sqrt(1 - e)
    # Same revolution as nu: E - nu is periodic, so |E - nu| < pi.
    assert abs(E - nu) < np.pi


@given(e=elliptic_e, nu=st.floats(-3.0, 3.0))
@FAST
def test_true_eccentric_true_round_trip(e, nu):
    nu2 = conics.eccentric_to_true(conics.true_to_eccentric(nu, e), e)
    # dnu/dE ~ sqrt((1 + e)/(1 - e)) near periapsis amplifies the rounding of E.
    amplification = np.sqrt((1 + e) / max(1 - e, 1e-16))
    assert abs(nu2 - nu) <= 16 * EPS * max(abs(nu), 1.0) * max(1.0, amplification)


def test_true_to_eccentric_preserves_revolutions():
    nu = np.array([0.3, 0.3 + TAU, 0.3 - 3 * TAU])
    E = conics.true_to_eccentric(nu, 0.7)
    np.testing.assert_allclose(E - E[0], [0.0, TAU, -3 * TAU], atol=1e-13)


# ---------------------------------------------------------------------------
# hyperbolic anomalies

SPECIAL_HYPERBOLIC_M = [0.0, 1e-300, 1e-10, 1e-3, 1.0, 10.0, 1e3, 1e6, 1e12, 1e100, 1e300, -5.0]


@pytest.mark.parametrize("e", HYPERBOLIC_E)
def test_hyperbolic_solver_within_2_ulp_of_exact_root(e):
    M = np.array(SPECIAL_HYPERBOLIC_M)
    H = conics.mean_to_hyperbolic(M, e)
    assert np.all(np.isfinite(H))
    assert H[0] == 0.0
    for Hi, Mi in zip(H, M, strict=True):
        assert exact_hyperbolic_error(Hi, e, Mi) <= 2 * np.spacing(abs(Hi))


@given(e=hyperbolic_e, H=st.floats(-200.0, 200.0, allow_subnormal=False))
@FAST
def test_hyperbolic_round_trip(e, H):
    M = conics.hyperbolic_to_mean(H, e)
    H2 = conics.mean_to_hyperbolic(M, e)
    # The rounding of M (one ulp, which is absolute once M is subnormal) moves H by
    # ulp(M) / (dM/dH), dM/dH = e cosh H - 1.
    slope = (e - 1) + 2 * e * np.sinh(H / 2) ** 2
    assert abs(H2 - H) <= 8 * np.spacing(abs(H)) + 4 * np.spacing(abs(M)) / slope


@given(e=hyperbolic_e, frac=st.floats(-0.999, 0.999))
@FAST
def test_true_to_hyperbolic_matches_tanh_formula(e, frac):
    nu = frac * np.arccos(-1.0 / e)
    H = conics.true_to_hyperbolic(nu, e)
    # Independent form: tanh(H/2) = sqrt((e - 1)/(e + 1)) tan(nu/2).
    expected = 2 * np.arctanh(np.sqrt((e - 1) / (e + 1)) * np.tan(nu / 2))
    assert H == pytest.approx(expected, rel=1e-9, abs=1e-12)
    assert conics.hyperbolic_to_true(H, e) == pytest.approx(nu, rel=1e-9, abs=1e-12)


# ---------------------------------------------------------------------------
# any conic: dispatchers, Barker's equation and the time law


@given(e=st.one_of(elliptic_e, hyperbolic_e, st.just(1.0)), frac=st.floats(-0.99, 0.99))
@FAST
def test_true_mean_true_round_trip_any_conic(e, frac):
    limit = np.pi if e < 1 else np.arccos(-1.0 / e)
    nu = frac * limit
    nu2 = conics.mean_to_true(conics.true_to_mean(nu, e), e)
    assert nu2 == pytest.approx(nu, abs=1e-13)


def test_barker_closed_form():
    # D + D^3/3 at D = tan(nu/2) = 1, sqrt(3): 4/3 and 2 sqrt(3).
    M = conics.true_to_mean(np.array([np.pi / 2, 2 * np.pi / 3]), 1.0)
    np.testing.assert_allclose(M, [4 / 3, 2 * np.sqrt(3)], rtol=4 * EPS)
    np.testing.assert_allclose(
        conics.mean_to_true(M, 1.0), [np.pi / 2, 2 * np.pi / 3], rtol=4 * EPS
    )


@pytest.mark.parametrize("nu", [0.5, 2.0, -2.5])
def test_time_since_periapsis_is_continuous_across_parabola(nu):
    # t - T = M / n for ellipse, parabola and hyperbola: three different laws, one limit.
    p = 1.3
    times = [
        conics.true_to_mean(nu, e) / conics.mean_motion(p, e) for e in (1 - 1e-7, 1.0, 1 + 1e-7)
    ]
    assert times[0] == pytest.approx(times[1], rel=1e-6)
    assert times[2] == pytest.approx(times[1], rel=1e-6)
    assert times[0] != times[2]


def test_dispatchers_broadcast_mixed_conics():
    e = np.array([0.0, 0.5, 1.0, 2.0])
    nu = np.array([[0.1], [-0.4]])
    M = conics.true_to_mean(nu, e)
    assert M.shape == (2, 4)
    np.testing.assert_allclose(conics.mean_to_true(M, e), np.broadcast_to(nu, (2, 4)), atol=1e-14)


@pytest.mark.parametrize("e", [0.0, 0.4, 0.95, 1 - 1e-6, 1.0, 1 + 1e-6, 1.5, 5.0])
def test_time_law_matches_universal_variable_propagation(e):
    # Kepler's/Barker's equation against the universal-variable propagator, which shares
    # none of the anomaly algebra: start at periapsis, read nu off the propagated state.
    p, mu = 1.2, 3.0
    r0, v0 = conics.perifocal_state(p, e, 0.0, mu)
    n = conics.mean_motion(p, e, mu)
    t = np.linspace(-2.0, 2.0, 9) * (TAU / n if e < 1 else 1.0)
    r, _ = conics.propagate_kepler(r0, v0, t, mu)
    nu_propagated = np.arctan2(r[:, 1], r[:, 0])
    M_law = n * t
    M_propagated = conics.true_to_mean(nu_propagated, e)
    # Compare mean anomalies (mod 2 pi for the ellipse). nu is read off r to ~EPS, which
    # moves M by EPS dM/dnu, dM/dnu = n r**2 / h. M itself carries EPS |M| times the
    # conditioning of 1/a = 2/r0 - v0**2/mu (near-parabolic: the rounded state has its
    # own period, which differs from that of (p, e) by ~EPS times this).
    dM_dnu = n * np.sum(r * r, axis=-1) / np.sqrt(mu * p)
    r0n, v0sq = np.linalg.norm(r0), v0 @ v0
    kappa_a = (2 / r0n + v0sq / mu) / abs(2 / r0n - v0sq / mu) if e != 1 else 1.0
    tol = 32 * EPS * (np.maximum(np.abs(M_law), 1.0) * kappa_a + np.pi * dM_dnu)
    diff = M_propagated - M_law
    if e < 1:
        diff = np.angle(np.exp(1j * diff))
    assert np.all(np.abs(diff) <= tol)
    assert np.ptp(nu_propagated) > 1.0


# ---------------------------------------------------------------------------
# state and elements


def test_integrals_of_a_known_state():
    r, v = np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.2, 0.0])
    assert conics.specific_energy(r, v) == pytest.approx(0.72 - 1.0, rel=4 * EPS)
    assert conics.semi_major_axis(r, v) == pytest.approx(1 / 0.56, rel=4 * EPS)
    np.testing.assert_allclose(conics.angular_momentum(r, v), [0, 0, 1.2], rtol=4 * EPS)
    np.testing.assert_allclose(conics.eccentricity_vector(r, v), [0.44, 0, 0], rtol=8 * EPS)
    assert conics.angular_momentum(r[:2], v[:2]) == pytest.approx(1.2, rel=4 * EPS)
    assert conics.period(r, v) == pytest.approx(TAU * (1 / 0.56) ** 1.5, rel=8 * EPS)


def test_semi_major_axis_signs():
    assert conics.semi_major_axis([2.0, 0.0], [0.0, 1.0]) == np.inf  # exact parabola
    assert conics.semi_major_axis([1.0, 0.0], [0.0, 2.0]) == pytest.approx(-0.5, rel=4 * EPS)
    el = conics.state_to_elements([2.0, 0.0], [0.0, 1.0])
    assert el.a == np.inf
    assert el.e == pytest.approx(1.0, abs=4 * EPS)


@given(seed=st.integers(0, 2**32 - 1))
@settings(max_examples=20, deadline=None)
def test_state_elements_state_round_trip_random(seed):
    rng = np.random.default_rng(seed)
    p, e, inc, raan, argp, nu = random_elements(rng, 200)
    r, v = conics.elements_to_state(p, e, inc, raan, argp, nu)
    el = conics.state_to_elements(r, v)
    r2, v2 = conics.elements_to_state(el.p, el.e, el.inc, el.raan, el.argp, el.nu)
    cond = state_condition(r, v, p)
    rn, vn = np.linalg.norm(r, axis=-1), np.linalg.norm(v, axis=-1)
    assert np.all(np.linalg.norm(r2 - r, axis=-1) <= 64 * EPS * cond * rn)
    assert np.all(np.linalg.norm(v2 - v, axis=-1) <= 64 * EPS * cond * vn)
    # The elements themselves, away from the degenerate cases, modulo 2 pi.
    assert np.all(np.abs(el.p - p) <= 64 * EPS * cond * p)
    assert np.all(np.abs(el.e - e) <= 64 * EPS * cond * (1 + e))
    assert np.all(np.sign(el.a) == np.sign(1 - e))

    def wrapped(x):
        return np.abs(np.angle(np.exp(1j * x)))

    fine = (e > 1e-3) & (np.sin(inc) > 1e-3)
    tol = 1e-12 * cond / np.minimum(e, np.sin(inc))
    for got, want in [(el.inc, inc), (el.raan, raan), (el.argp, argp), (el.nu, nu)]:
        assert np.all(wrapped(got - want)[fine] <= tol[fine])


SPECIAL_ORBITS = [
    # (p, e, inc, raan, argp, nu): circular, near-circular, near-parabolic (both sides),
    # equatorial prograde/retrograde, near-equatorial, polar, at both apsides.
    (1.0, 0.0, 0.5, 1.0, 0.0, 0.7),
    (1.0, 1e-15, 0.5, 1.0, 2.0, 0.7),
    (1.0, 1e-9, 0.5, 1.0, 2.0, 0.7),
    (2.0, 1 - 1e-9, 1.0, 2.0, 3.0, 2.0),
    (2.0, 1 + 1e-9, 1.0, 2.0, 3.0, 2.0),
    (2.0, 1.0, 1.0, 2.0, 3.0, -2.5),
    (1.5, 0.3, 0.0, 0.0, 1.0, 0.5),
    (1.5, 0.3, np.pi, 0.0, 1.0, 0.5),
    (1.5, 0.3, 1e-14, 2.0, 1.0, 0.5),
    (1.5, 0.3, 1e-10, 2.0, 1.0, 0.5),
    (1.5, 0.3, np.pi - 1e-10, 2.0, 1.0, 0.5),
    (1.5, 0.3, np.pi / 2, 2.0, 1.0, 0.5),
    (1.5, 0.8, 0.4, 2.0, 1.0, 0.0),
    (1.5, 0.8, 0.4, 2.0, 1.0, np.pi),
    (1.5, 3.0, 0.4, 2.0, 1.0, 0.0),
    (1.5, 0.0, 0.0, 0.0, 0.0, 2.0),
]


@pytest.mark.parametrize("orbit", SPECIAL_ORBITS)
def test_state_elements_state_round_trip_special(orbit):
    p, e, *_ = orbit
    r, v = conics.elements_to_state(*orbit, mu=0.7)
    el = conics.state_to_elements(r, v, mu=0.7)
    r2, v2 = conics.elements_to_state(el.p, el.e, el.inc, el.raan, el.argp, el.nu, mu=0.7)
    cond = state_condition(r, v, p)
    np.testing.assert_allclose(r2, r, rtol=0, atol=64 * EPS * cond * np.linalg.norm(r))
    np.testing.assert_allclose(v2, v, rtol=0, atol=64 * EPS * cond * np.linalg.norm(v))
    assert 0.0 <= el.inc <= np.pi
    assert 0.0 <= el.raan < TAU and 0.0 <= el.argp < TAU
    assert -np.pi < el.nu <= np.pi


def test_apsides_give_nu_zero_and_pi():
    r, v = conics.elements_to_state(1.5, 0.8, 0.4, 2.0, 1.0, np.array([0.0, np.pi]))
    el = conics.state_to_elements(r, v)
    assert abs(el.nu[0]) < 1e-14
    assert abs(abs(el.nu[1]) - np.pi) < 1e-14
    assert el.argp[0] == pytest.approx(1.0, abs=1e-14)


def test_degenerate_conventions():
    # Circular, inclined: argp = 0 and nu is the argument of latitude from the node.
    r, v = conics.elements_to_state(1.0, 0.0, 0.5, 1.0, 0.3, 0.4)
    el = conics.state_to_elements(r, v)
    assert el.argp == 0.0
    assert el.nu == pytest.approx(0.7, abs=1e-14)
    assert el.raan == pytest.approx(1.0, abs=1e-14)
    # Equatorial, eccentric: raan = 0 and argp is the longitude of periapsis.
    r, v = conics.elements_to_state(1.0, 0.2, 0.0, 1.0, 0.3, 0.4)
    el = conics.state_to_elements(r, v)
    assert el.raan == 0.0
    assert el.argp == pytest.approx(1.3, abs=1e-14)
    # Circular and equatorial: nu is the true longitude from the x axis.
    el = conics.state_to_elements([0.0, 2.0], [-np.sqrt(0.5), 0.0])
    assert (el.raan, el.argp, el.inc) == (0.0, 0.0, 0.0)
    assert el.nu == pytest.approx(np.pi / 2, abs=1e-14)
    assert el.e < 1e-15


def test_planar_states_give_reference_plane_elements():
    rng = np.random.default_rng(7)
    p, e, _, _, argp, nu = random_elements(rng, 50)
    r, v = conics.perifocal_state(p, e, nu)

    def turn(x):
        """Rotate planar vectors counterclockwise by argp (as complex numbers)."""
        z = (x[:, 0] + 1j * x[:, 1]) * np.exp(1j * argp)
        return np.stack([z.real, z.imag], axis=-1)

    el = conics.state_to_elements(turn(r), turn(v))
    np.testing.assert_array_equal(el.inc, 0.0)
    np.testing.assert_array_equal(el.raan, 0.0)
    np.testing.assert_allclose(np.angle(np.exp(1j * (el.argp - argp))), 0.0, atol=1e-11)
    np.testing.assert_allclose(el.nu, nu, atol=1e-11)
    # Clockwise planar motion is retrograde: inc = pi.
    el = conics.state_to_elements([1.0, 0.0], [0.0, -1.1])
    assert el.inc == np.pi


def test_planar_and_embedded_states_agree():
    r2, v2 = np.array([0.3, -1.1]), np.array([0.9, 0.2])
    el2 = conics.state_to_elements(r2, v2)
    el3 = conics.state_to_elements(np.append(r2, 0.0), np.append(v2, 0.0))
    for a, b in zip(el2, el3, strict=True):
        assert a == pytest.approx(b, rel=1e-15, abs=1e-15)


def test_state_to_elements_broadcasts_batch_shape():
    r = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    el = conics.state_to_elements(r, [[0.0, 0.0, 1.1]], mu=np.array([[1.0], [2.0]]))
    assert el.p.shape == (2, 2) and el.inc.shape == (2, 2)


# ---------------------------------------------------------------------------
# analytic propagation


@given(seed=st.integers(0, 2**32 - 1))
@settings(max_examples=20, deadline=None)
def test_propagation_conserves_integrals(seed):
    rng = np.random.default_rng(seed)
    p, e, inc, raan, argp, nu = random_elements(rng, 100)
    mu = 1.7
    r0, v0 = conics.elements_to_state(p, e, inc, raan, argp, nu, mu)
    # Ellipses over many revolutions; hyperbolas out to a few hundred p.
    t = np.where(e < 1, rng.uniform(-300, 300, 100), rng.uniform(-20, 20, 100))
    r, v = conics.propagate_kepler(r0, v0, t, mu)
    rn, vn = np.linalg.norm(r, axis=-1), np.linalg.norm(v, axis=-1)
    # Rounding of r and v alone perturbs the integrals by EPS times these scales.
    energy_scale = vn**2 / 2 + mu / rn
    h_scale = rn * vn
    e_scale = (rn * vn**2 + mu) / mu
    d_energy = conics.specific_energy(r, v, mu) - conics.specific_energy(r0, v0, mu)
    d_h = conics.angular_momentum(r, v) - conics.angular_momentum(r0, v0)
    d_e = conics.eccentricity_vector(r, v, mu) - conics.eccentricity_vector(r0, v0, mu)
    assert np.all(np.abs(d_energy) <= 256 * EPS * energy_scale)
    assert np.all(np.linalg.norm(d_h, axis=-1) <= 256 * EPS * h_scale)
    assert np.all(np.linalg.norm(d_e, axis=-1) <= 256 * EPS * e_scale)
    # ... and the motion really happened.
    assert np.all(np.linalg.norm(r - r0, axis=-1)[np.abs(t) > 1] > 0)


@pytest.mark.parametrize("e", [0.0, 0.5, 0.99, 1 - 1e-9, 1.0, 1 + 1e-9, 2.0, 30.0])
def test_propagation_against_50_digit_reference(e):
    # Reference: Kepler's equation in the eccentric/hyperbolic anomaly at 50 digits.
    p, nu0 = 1.3, 0.3
    r0, v0 = conics.perifocal_state(p, e, nu0)
    ts = [-20.0, -0.7, 0.0, 3.0, 20.0]
    r, v = conics.propagate_kepler(r0, v0, np.array(ts))
    P, E_ = mpmath.mpf(p), mpmath.mpf(e)
    for k, t in enumerate(ts):
        rr, vv = _reference_perifocal(P, E_, mpmath.mpf(nu0), mpmath.mpf(t))
        assert np.linalg.norm(r[k] - rr) <= 32 * EPS * np.linalg.norm(rr)
        assert np.linalg.norm(v[k] - vv) <= 32 * EPS * np.linalg.norm(vv)


def _reference_perifocal(p, e, nu0, t):
    """Perifocal state at time t (mu = 1) from nu0, in mpmath arithmetic."""
    if e == 1:
        d0 = mpmath.tan(nu0 / 2)
        M = d0 + d0**3 / 3 + 2 * mpmath.sqrt(1 / p**3) * t
        start = float(np.tan(float(conics.mean_to_true(float(M), 1.0)) / 2))
        d = mpmath.findroot(lambda x: x + x**3 / 3 - M, start)
        nu = 2 * mpmath.atan(d)
    elif e < 1:
        a = p / (1 - e**2)
        E0 = 2 * mpmath.atan(mpmath.sqrt((1 - e) / (1 + e)) * mpmath.tan(nu0 / 2))
        M = E0 - e * mpmath.sin(E0) + mpmath.sqrt(1 / a**3) * t
        E = mpmath.findroot(
            lambda x: x - e * mpmath.sin(x) - M, float(conics.mean_to_eccentric(float(M), float(e)))
        )
        nu = 2 * mpmath.atan(mpmath.sqrt((1 + e) / (1 - e)) * mpmath.tan(E / 2))
    else:
        a = -p / (e**2 - 1)
        H0 = 2 * mpmath.atanh(mpmath.sqrt((e - 1) / (e + 1)) * mpmath.tan(nu0 / 2))
        M = e * mpmath.sinh(H0) - H0 + mpmath.sqrt(1 / (-a) ** 3) * t
        H = mpmath.findroot(
            lambda x: e * mpmath.sinh(x) - x - M,
            float(conics.mean_to_hyperbolic(float(M), float(e))),
        )
        nu = 2 * mpmath.atan(mpmath.sqrt((e + 1) / (e - 1)) * mpmath.tanh(H / 2))
    rn = p / (1 + e * mpmath.cos(nu))
    speed = mpmath.sqrt(1 / p)
    r = np.array([float(rn * mpmath.cos(nu)), float(rn * mpmath.sin(nu))])
    v = np.array([float(-speed * mpmath.sin(nu)), float(speed * (e + mpmath.cos(nu)))])
    return r, v


def test_propagation_far_along_a_hyperbola():
    # Universal variables stay accurate where the true anomaly is useless (|H| ~ 27).
    r0, v0 = np.array([1.0, 0.0]), np.array([0.0, 2.0])  # periapsis, e = 3, a = -1/2
    t = 1e12
    r, _ = conics.propagate_kepler(r0, v0, t)
    e, a = mpmath.mpf(3), mpmath.mpf("0.5")
    M = mpmath.sqrt(1 / a**3) * t
    H = mpmath.findroot(lambda x: e * mpmath.sinh(x) - x - M, mpmath.asinh(M / e))
    ref = np.array([float(a * (e - mpmath.cosh(H))), float(a * mpmath.sqrt(8) * mpmath.sinh(H))])
    assert np.linalg.norm(r - ref) <= 8 * EPS * np.linalg.norm(ref)


def test_propagation_composes_and_reverses():
    r0, v0 = np.array([1.0, 0.2, 0.1]), np.array([0.1, 1.2, 0.3])
    r1, v1 = conics.propagate_kepler(r0, v0, 3.7)
    r2, v2 = conics.propagate_kepler(r1, v1, 1.1)
    r3, v3 = conics.propagate_kepler(r0, v0, 4.8)
    np.testing.assert_allclose(r2, r3, atol=1e-14)
    np.testing.assert_allclose(v2, v3, atol=1e-14)
    rb, vb = conics.propagate_kepler(r1, v1, -3.7)
    np.testing.assert_allclose(rb, r0, atol=1e-14)
    np.testing.assert_allclose(vb, v0, atol=1e-14)
    r0_again, v0_again = conics.propagate_kepler(r0, v0, 0.0)
    np.testing.assert_array_equal(r0_again, r0)
    np.testing.assert_array_equal(v0_again, v0)


def test_propagation_many_revolutions_returns_to_start():
    r0, v0 = np.array([1.0, 0.2, 0.1]), np.array([0.1, 1.2, 0.3])
    P = conics.period(r0, v0)
    r, v = conics.propagate_kepler(r0, v0, 1000 * P)
    # t = 1000 P is known to ~1000 ulp(P) only; that sets the tolerance.
    assert np.linalg.norm(r - r0) <= 1e-11
    assert np.linalg.norm(r - r0) > 0.0 or np.linalg.norm(v - v0) > 0.0


def test_propagation_shapes():
    rng = np.random.default_rng(11)
    p, e, inc, raan, argp, nu = random_elements(rng, 4)
    r0, v0 = conics.elements_to_state(p, e, inc, raan, argp, nu)
    t = np.linspace(0.0, 2.0, 5)
    r, v = conics.propagate_kepler(r0[0], v0[0], t)
    assert r.shape == v.shape == (5, 3)
    r, v = conics.propagate_kepler(r0, v0, t[:, None])
    assert r.shape == v.shape == (5, 4, 3)
    for k in range(4):
        rk, _ = conics.propagate_kepler(r0[k], v0[k], t)
        np.testing.assert_allclose(r[:, k], rk, rtol=0, atol=1e-15)
    r, v = conics.propagate_kepler(r0[:, :2], v0[:, :2], 1.0)
    assert r.shape == (4, 2)


# ---------------------------------------------------------------------------
# bad input


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (
            lambda: conics.true_to_eccentric(0.1, 1.2),
            r"e must lie in \[0, 1\) for an ellipse; got 1\.2",
        ),
        (
            lambda: conics.mean_to_eccentric(0.1, 1.0),
            r"e must lie in \[0, 1\) for an ellipse; got 1\.0",
        ),
        (lambda: conics.eccentric_to_mean(0.1, -0.1), r"for an ellipse; got -0\.1"),
        (lambda: conics.eccentric_to_true(0.1, [0.5, 2.0]), r"for an ellipse; got 2\.0"),
        (
            lambda: conics.mean_to_hyperbolic(1.0, 0.5),
            r"e must lie in \(1, inf\) for a hyperbola; got 0\.5",
        ),
        (lambda: conics.hyperbolic_to_true(1.0, 1.0), r"for a hyperbola; got 1\.0"),
        (lambda: conics.radius(1.0, -0.1, 0.0), r"e must lie in \[0, inf\) for a conic; got -0\.1"),
        (lambda: conics.radius(1.0, np.nan, 0.0), r"e must be finite; got nan"),
        (lambda: conics.radius(1.0, np.inf, 0.0), r"e must be finite; got inf"),
        (lambda: conics.radius(0.0, 0.5, 0.0), r"p must lie in \(0, inf\]; got 0\.0"),
        (lambda: conics.radius(1.0, 2.0, 2.5), r"asymptotes .* = 2\.0944 for e = 2; got nu = 2\.5"),
        (lambda: conics.radius(1.0, 1.0, np.pi), r"arccos\(-1/e\) = 3\.14159 for e = 1; got nu"),
        (
            lambda: conics.perifocal_state(1.0, 0.5, 0.0, mu=-1.0),
            r"mu must lie in \(0, inf\]; got -1\.0",
        ),
        (lambda: conics.true_to_mean(3.0, 1.5), r"strictly inside the asymptotes"),
        (lambda: conics.mean_to_true("x", 0.5), r"M must be a real number"),
        (
            lambda: conics.state_to_elements([1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]),
            r"r must have shape \(\.\.\., 2\) or \(\.\.\., 3\); got shape \(4,\)",
        ),
        (
            lambda: conics.state_to_elements([1.0, 0.0], [0.0, 1.0, 0.0]),
            r"same dimension .* got shapes \(2,\) and \(3,\)",
        ),
        (
            lambda: conics.state_to_elements(np.ones((2, 3)), np.ones((3, 3))),
            r"shapes do not broadcast together: r \(2, 3\), v \(3, 3\)",
        ),
        (lambda: conics.state_to_elements([0.0, 0.0], [0.0, 1.0]), r"r must be nonzero"),
        (
            lambda: conics.state_to_elements([1.0, 0.0], [2.0, 0.0]),
            r"rectilinear: \|r x v\| must exceed",
        ),
        (
            lambda: conics.state_to_elements([1.0, 0.0], [0.0, 1.0], mu=0.0),
            r"mu must lie in \(0, inf\]; got 0\.0",
        ),
        (
            lambda: conics.period([1.0, 0.0], [0.0, 2.0]),
            r"elliptic state: specific energy must lie in \(-inf, 0\); got 1\.0",
        ),
        (lambda: conics.period([2.0, 0.0], [0.0, 1.0]), r"elliptic state: .* got 0\.0"),
        (
            lambda: conics.propagate_kepler([1.0, 0.0], [0.0, 1.0], np.inf),
            r"t must be finite; got inf",
        ),
        (
            lambda: conics.propagate_kepler([[1.0, 0.0]] * 2, [0.0, 1.0], [1.0, 2.0, 3.0]),
            r"batch shape of r0",
        ),
        (lambda: conics.propagate_kepler([1.0, 0.0], [3.0, 0.0], 1.0), r"rectilinear"),
        (
            lambda: conics.elements_to_state(1.0, 0.5, np.nan, 0.0, 0.0, 0.0),
            r"inc must be finite; got nan",
        ),
        (
            lambda: conics.radius([1.0, 2.0], [0.1, 0.2, 0.3], 0.0),
            r"shapes do not broadcast together: p \(2,\), e \(3,\)",
        ),
        (lambda: conics.mean_motion(1.0, -1.0), r"e must lie in \[0, inf\) for a conic; got -1\.0"),
    ],
)
def test_bad_input_raises_value_error_naming_value_and_range(call, message):
    with pytest.raises(ValueError, match=message):
        call()
