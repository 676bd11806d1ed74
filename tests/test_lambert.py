"""The universal-variable Lambert solver against integration (and lamberthub if present)."""

import numpy as np
import pytest

from hodolib.twobody.integrator import integrate_two_body
from hodolib.twobody.lambert import lambert

CASES = [
    ([1.0, 0.0], [0.0, 1.5], 2.0, True),
    ([1.0, 0.0], [0.0, 1.5], 2.0, False),
    ([1.0, 0.0], [-1.2, 0.3], 0.7, True),  # hyperbolic: fast
    ([1.0, 0.2], [0.3, -1.4], 8.0, True),
    ([1.0, 0.0, 0.0], [0.0, 0.8, 0.6], 1.5, True),
]


@pytest.mark.parametrize("r1, r2, tof, prograde", CASES)
def test_lambert_against_integration(r1, r2, tof, prograde):
    v1, v2 = lambert(r1, r2, tof, prograde=prograde)
    r, v = integrate_two_body(np.array(r1), v1, [0.0, tof])
    assert np.allclose(r[-1], r2, atol=1e-9)
    assert np.allclose(v[-1], v2, atol=1e-9)


def test_lambert_errors():
    with pytest.raises(ValueError, match="collinear"):
        lambert([1.0, 0.0], [2.0, 0.0], 1.0)
    with pytest.raises(ValueError, match="tof"):
        lambert([1.0, 0.0], [0.0, 1.0], -1.0)


def test_lambert_against_lamberthub():
    lamberthub = pytest.importorskip("lamberthub")
    for r1, r2, tof, prograde in CASES:
        a, b = np.pad(r1, (0, 3 - len(r1))), np.pad(r2, (0, 3 - len(r2)))
        w1, w2 = lamberthub.izzo2015(1.0, a, b, tof, prograde=prograde)
        v1, v2 = lambert(a, b, tof, prograde=prograde)
        assert np.allclose(v1, w1, atol=1e-10) and np.allclose(v2, w2, atol=1e-10)
