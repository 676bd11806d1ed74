"""Altman, Section 6: the areal map of O1, a worked example of the book's own.

The report prints no numbers for its areal map, so this example is the book's: the
reference ellipse O1 (C = 1, R = 0.5) at the eccentric anomaly E = 1.2 rad. The elapsed
time from the perigee is read off the map as an area (the polygon of A, the arc of radius
C to P, back to A, eq. 6-19) and set beside the time of an integration that reaches the
same point; the map parameters x', beta, the map point F with S = |OF| and U = |AF|, the
two equal areas A4 and A5 of Figure 6-7 and the extremes of the oval of F (Figure 6-8) are
listed with it, and so are the residuals of the best Cassini and Cartesian ovals fitted to
that oval. ``printed`` is empty.
"""

import numpy as np

from hodolib.examples.registry import comparison, register
from hodolib.hodograph.areal import (
    areal_map_point,
    areal_parameters,
    fit_cartesian_oval,
    fit_cassini_oval,
    oval_extremes,
    sampled_areal_map,
)
from hodolib.hodograph.parameters import hodograph_state
from hodolib.numerics.polylines import polygon_area
from hodolib.twobody.integrator import integrate_two_body

__all__ = ["O1_AREAL", "areal_map_example"]

#: The case, O1 at the eccentric anomaly E (rad), the arc in ``chords`` chords.
O1_AREAL = dict(C=1.0, R=0.5, E=1.2, chords=4000)


def _arc(C, a0, a1, n):
    th = np.linspace(a0, a1, n + 1)
    return C * np.stack([np.sin(th), np.cos(th)], -1)


def areal_map_example():
    """O1 at E = 1.2: the time as an area, the map point F, the areas A4 = A5, the oval.

    Examples
    --------
    >>> out = areal_map_example()
    >>> round(out["computed"]["t_from_area"], 6), out["agreement"] < 1e-7
    (1.130037, True)
    >>> round(out["computed"]["A4"], 6), round(out["computed"]["A5"], 6)
    (0.099507, 0.099507)
    """
    C, R, E, N = O1_AREAL["C"], O1_AREAL["R"], O1_AREAL["E"], O1_AREAL["chords"]
    e = R / C
    n = (C**2 - R**2) ** 1.5  # mu = 1
    M = E - e * np.sin(E)
    # the area, Richardson-extrapolated in the number of chords (the defect is of order N^-2)
    A = np.array([[0.0, R]])
    area_n = -polygon_area(np.concatenate([A, _arc(C, 0.0, E, N)]))
    area_2n = -polygon_area(np.concatenate([A, _arc(C, 0.0, E, 2 * N)]))
    area = (4 * area_2n - area_n) / 3
    t_area = 2 * area / (C**2 * n)
    # the integrated orbit, from the perigee to that time: its eccentric anomaly
    r0, v0 = hodograph_state(C, R, 0.0, 0.0)
    r1, v1 = integrate_two_body(r0, v0, np.array([0.0, t_area]), rtol=1e-13, atol=1e-13)
    E_integrated = float(sampled_areal_map(r1, v1)["E"][1])
    x_prime, beta = areal_parameters(C, R, E)
    F = areal_map_point(C, R, E)
    S, U = float(np.hypot(*F)), float(np.hypot(F[0], F[1] - R))
    A4 = abs(polygon_area(np.array([[0.0, 0.0], [0.0, R], F])))
    A5 = abs(polygon_area(np.concatenate([[F], _arc(C, M, E, 2 * N)])))
    ext = oval_extremes(C, R)
    locus = areal_map_point(C, R, np.linspace(0.0, 2 * np.pi, 721)[:-1])
    computed = {
        "t_from_area": float(t_area),
        "E_of_integration": E_integrated,
        "M": float(M),
        "x_prime": float(x_prime),
        "beta": float(beta),
        "S": S,
        "U": U,
        "F_x": float(F[0]),
        "F_y": float(F[1]),
        "A4": float(A4),
        "A5": float(A5),
        "y_max": float(ext["y_max"]),
        "y_min": float(ext["y_min"]),
        "x_max": float(ext["x_max"]),
        "cassini_rms": fit_cassini_oval(*locus.T).rms,
        "cartesian_rms": fit_cartesian_oval(*locus.T).rms,
    }
    return comparison(
        "altman:example:areal-map-O1",
        computed,
        {},
        {},
        "the report prints no numbers; the time read off the map as an area takes the "
        "integrated orbit (DOP853, 1e-13) to the eccentric anomaly E to the 'agreement' entry",
        agreement=abs(E_integrated - E),
    )


register(
    "altman:example:areal-map-O1",
    "Altman 6.2-6.4: O1 at E = 1.2, the time as an area, the map point F and its oval",
    3704,
    areal_map_example,
)
