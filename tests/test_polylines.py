"""Self-crossings of plane polylines and the areas of closed ones."""

import numpy as np
import pytest

from hodolib.numerics.polylines import polygon_area, self_crossings


def trochoid(ratio, turns=2, n=801):
    """A point at distance `ratio` from the centre of a rolling unit circle: loops when > 1."""
    t = np.linspace(np.pi, np.pi + 2 * np.pi * turns, n)  # whole loops, at t = 2 pi k
    return np.stack([t - ratio * np.sin(t), 1 - ratio * np.cos(t)], axis=-1)


def test_trochoid_loops_once_a_turn_only_when_prolate():
    assert self_crossings(trochoid(1.9)) == 2
    assert self_crossings(trochoid(1.3, turns=3)) == 3
    assert self_crossings(trochoid(0.7)) == 0


def test_shared_vertices_and_touching_ends_are_not_crossings():
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]], float)
    assert self_crossings(square) == 0  # closes on its first vertex
    bow = np.array([[0, 0], [1, 1], [1, 0], [0, 1]], float)
    assert self_crossings(bow) == 1
    assert self_crossings(np.array([[0, 0], [1, 0], [2, 0], [3, 0]], float)) == 0  # collinear


@pytest.mark.parametrize(
    "path, message",
    [
        (np.zeros((4, 3)), r"shape \(\.\.\., 2\)"),
        (np.zeros((1, 2)), "n >= 2"),
        ([[0, np.nan]] * 3, "path"),
    ],
)
def test_bad_paths_raise(path, message):
    with pytest.raises(ValueError, match=message):
        self_crossings(path)


def test_polygon_area_of_inscribed_polygons():
    """A regular n-gon inscribed in the unit circle has the area (n / 2) sin(2 pi / n)."""
    for n in (3, 4, 17, 1000):
        t = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
        ring = np.stack([np.cos(t), np.sin(t)], -1)
        assert polygon_area(ring) == pytest.approx(n / 2 * np.sin(2 * np.pi / n), rel=1e-13)
        assert polygon_area(ring[::-1]) == pytest.approx(-n / 2 * np.sin(2 * np.pi / n))


def test_polygon_area_is_vectorised():
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    areas = polygon_area(np.stack([square, 2.0 * square, square[::-1]]))
    np.testing.assert_allclose(areas, [1.0, 4.0, -1.0])


@pytest.mark.parametrize(
    "points, message",
    [([[0.0, 0.0], [1.0, 0.0]], "n >= 3"), ([[0.0, 0.0], [1.0, np.nan], [0.0, 1.0]], "finite")],
)
def test_polygon_area_names_bad_points(points, message):
    with pytest.raises(ValueError, match=message):
        polygon_area(points)
