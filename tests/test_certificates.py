"""Certificates of tangency and convexity against geometry with known answers."""

import numpy as np
import pytest

from hodolib.numerics import certificates as cert


def test_chord_along_a_ruling_of_a_cylinder_is_tangent():
    """On the cylinder x² + y² = 1 a chord along a ruling is tangent at both ends; a chord
    across makes the angle of the circle's chord with the radii."""
    a = np.array([[1.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
    b = np.array([[1.0, 0.0, 2.0], [np.sqrt(0.5), np.sqrt(0.5), 0.0]])
    normals = np.stack([a * [1.0, 1.0, 0.0], b * [1.0, 1.0, 0.0]], axis=-2)
    cos = cert.chord_normal_cosine(a, b, normals)
    assert cos.shape == (2, 2)
    np.testing.assert_array_equal(cos[0], 0.0)
    # a chord of the unit circle between angles 0 and 45 deg makes 67.5 deg with the radii
    np.testing.assert_allclose(cos[1], np.cos(np.radians(67.5)), rtol=1e-14)


def test_support_excess_decides_the_hull_of_a_sample():
    """Points of a convex polygon's hull have a support line through them; an interior
    point has none among many directions."""
    rng = np.random.default_rng(0)
    t = np.sort(rng.uniform(0, 2 * np.pi, 40))
    ring = np.stack([2 * np.cos(t), np.sin(t)], axis=-1)
    inner = 0.5 * ring[:5]
    samples = np.concatenate([ring, inner])
    normals = np.stack([np.cos(t) / 2, np.sin(t)], axis=-1)  # ellipse normals
    assert np.all(cert.support_excess(normals, ring, samples) <= 1e-15)
    phi = np.linspace(0, 2 * np.pi, 720, endpoint=False)
    dirs = np.stack([np.cos(phi), np.sin(phi)], axis=-1)
    for p in inner:
        assert cert.support_excess(dirs, np.broadcast_to(p, dirs.shape), samples).min() > 0.1


def test_attainable_residual_scales_with_the_conditioning():
    eps = np.finfo(float).eps
    J = np.diag([1.0, 1e-6])
    assert cert.attainable_residual(J, [1.0, 0.0]) == pytest.approx(eps * 1e6)
    assert cert.attainable_residual(np.stack([J, np.eye(2)]), [[1.0, 0.0], [3.0, 4.0]])[
        1
    ] == pytest.approx(5 * eps)
    assert np.isinf(cert.attainable_residual(np.zeros((2, 2)), [1.0, 1.0]))


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: cert.chord_normal_cosine([0.0, 0.0], [0.0, 0.0], [1.0, 0.0]), "chord"),
        (lambda: cert.chord_normal_cosine([0.0, 0.0], [1.0, 0.0], [0.0, 0.0]), "normals"),
        (lambda: cert.chord_normal_cosine([0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0]), "shape"),
        (lambda: cert.support_excess([1.0, np.nan], [0.0, 0.0], [[0.0, 0.0]]), "finite"),
        (lambda: cert.attainable_residual(np.eye(3), [1.0, 2.0]), "shape"),
    ],
)
def test_bad_input_raises(call, message):
    with pytest.raises(ValueError, match=message):
        call()
