"""Families of orbits in velocity vector space (Altman, Section 7).

An orbit is fixed by three parameters: the conic set ``(a, e, Psi)`` or the hodograph
set ``(C, R, Psi)``. Varying one with the other two held gives a one-parameter family
of orbits, whose velocity hodographs share a geometric constraint (Tables 7-1 to 7-3):
common intersection points with an axis, common tangent lines from the origin, equal
radii, centres on a line or a circle, inner and outer envelope circles.

- :func:`conic_family` and :func:`hodograph_family` generate the families of Figures
  7-9 to 7-11 as arrays of ``(C, R, Psi)``;
- :func:`semi_major_to_hodograph` and :func:`hodograph_to_semi_major` are Table 7-4's
  conversions (``C = sqrt(mu / (a (1 - e**2)))``, ``R = e C``; ``e = R / C``, ``a = mu /
  (C**2 - R**2)``, ``n = (C**2 - R**2)**1.5 / mu``, ``p = mu / C**2``);
- :func:`polar_hodograph_turned` is the polar hodograph drawn turned by the apsidal
  angle, as the families of varying ``Psi`` show it;
- :func:`axis_crossings`, :func:`tangent_points`, :func:`axis_chord_points` and
  :func:`apsidal_distances` are the constructions of the tables on any family of
  circles (measured from computed velocities, say), and :data:`CONSTRAINTS` with
  :func:`constraint_residual` the tables' cells as predicates: the residual is zero
  where the cell holds;
- :func:`constant_radius_speed` and :func:`constant_speed_radius` give the contours of
  Figures 7-4 and 7-5, the circles ``|V| = sqrt(2 mu / r + R**2 - C**2)`` about the
  origin of velocity space, and :func:`contour_anomalies` where an orbit's hodograph
  crosses one.

A circle is given by its centre, shape (..., 2), and radius, shape (...). The inertial
hodograph is the circle of radius C about ``R (-sin Psi, cos Psi)``, the polar one the
circle of radius R about ``(V_r, V_nu) = (0, C)``, with ``V_r`` as abscissa.
"""

import numpy as np

from hodolib.hodograph.parameters import _out
from hodolib.twobody.validation import eccentricity, finite, in_range, positive

__all__ = [
    "CONSTRAINTS",
    "apsidal_distances",
    "axis_chord_points",
    "axis_crossings",
    "conic_family",
    "constant_radius_speed",
    "constant_speed_radius",
    "constraint_residual",
    "contour_anomalies",
    "hodograph_family",
    "hodograph_to_semi_major",
    "polar_hodograph_turned",
    "semi_major_to_hodograph",
    "tangent_points",
]


def semi_major_to_hodograph(a, e, mu=1.0):
    """Hodograph parameters of the conic with semi-major axis a and eccentricity e.

    ``C = sqrt(mu / (a (1 - e**2)))`` and ``R = e C`` (Table 7-4, from ``p = a (1 -
    e**2) = mu / C**2`` and ``e = R / C``). An ellipse has ``a > 0`` and ``e < 1``, a
    hyperbola ``a < 0`` and ``e > 1``; the parabola has no finite a.

    Parameters
    ----------
    a : array_like
        Semi-major axis, nonzero and finite.
    e : array_like
        Eccentricity, in [0, 1) for a > 0 and in (1, inf) for a < 0.
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    C, R : ndarray

    Raises
    ------
    ValueError
        Where ``a (1 - e**2) <= 0``: the pair is no conic.

    Examples
    --------
    >>> C, R = semi_major_to_hodograph(4 / 3, 0.5)
    >>> round(float(C), 12), round(float(R), 12)
    (1.0, 0.5)
    >>> semi_major_to_hodograph(-1.0, 0.5)
    Traceback (most recent call last):
    ...
    ValueError: a (1 - e**2) must be > 0 (a > 0 with e < 1, a < 0 with e > 1); got a = -1.0, e = 0.5
    """  # noqa: E501
    a = finite("a", a)
    e = eccentricity(e)
    mu = positive("mu", mu)
    a, e, mu = np.broadcast_arrays(a, e, mu)
    p = a * (1.0 - e) * (1.0 + e)
    bad = ~(p > 0.0)
    if bad.any():
        ab, eb = float(a[bad].ravel()[0]), float(e[bad].ravel()[0])
        raise ValueError(
            "a (1 - e**2) must be > 0 (a > 0 with e < 1, a < 0 with e > 1); "
            f"got a = {ab!r}, e = {eb!r}"
        )
    C = np.sqrt(mu / p)
    return _out(C), _out(e * C)


def hodograph_to_semi_major(C, R, mu=1.0):
    """Table 7-4's conic variables of the hodograph parameters C, R.

    ``e = R / C``, ``a = mu / (C**2 - R**2)``, the mean motion ``n = |C**2 -
    R**2|**1.5 / mu`` (for the hyperbola the rate of its hyperbolic mean anomaly) and
    ``p = mu / C**2``.

    Parameters
    ----------
    C : array_like
        Velocity parameter, > 0.
    R : array_like
        Velocity parameter, >= 0 and != C (the parabola has no finite a or n).
    mu : array_like, optional
        Gravitational parameter, > 0.

    Returns
    -------
    e, a, n, p : ndarray

    Examples
    --------
    >>> e, a, n, p = hodograph_to_semi_major(1.0, 0.5)
    >>> float(e), round(float(a), 12), round(float(n), 12), float(p)
    (0.5, 1.333333333333, 0.649519052838, 1.0)
    >>> hodograph_to_semi_major(1.0, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: R must differ from C (the parabola R = C has no finite a or n); got R = C = 1.0
    """
    C = positive("C", C)
    R = in_range("R", R, 0.0)
    mu = positive("mu", mu)
    C, R, mu = np.broadcast_arrays(C, R, mu)
    gap = (C - R) * (C + R)
    bad = gap == 0.0
    if bad.any():
        raise ValueError(
            "R must differ from C (the parabola R = C has no finite a or n); "
            f"got R = C = {float(C[bad].ravel()[0])!r}"
        )
    return _out(R / C), _out(mu / gap), _out(np.abs(gap) ** 1.5 / mu), _out(mu / C**2)


def conic_family(vary, values, *, a=None, e=None, Psi=0.0, mu=1.0):
    """A family of orbits of Figures 7-9 and 7-10: one conic parameter varied.

    Parameters
    ----------
    vary : {"e", "a", "Psi"}
        The varied parameter; the other two are given as keywords.
    values : array_like
        Its values, one per member.
    a, e, Psi : float, optional
        The fixed parameters (the two not varied).
    mu : float, optional

    Returns
    -------
    C, R, Psi : ndarray
        Shape ``(len(values),)`` each.

    Examples
    --------
    >>> C, R, Psi = conic_family("e", [0.0, 0.5], a=4 / 3)
    >>> np.round(C**2 - R**2, 12)
    array([0.75, 0.75])
    >>> conic_family("i", [1.0], a=1.0, e=0.1)
    Traceback (most recent call last):
    ...
    ValueError: vary must be one of 'e', 'a', 'Psi'; got 'i'
    """
    return _family(vary, values, dict(a=a, e=e, Psi=Psi), ("e", "a", "Psi"), mu)


def hodograph_family(vary, values, *, C=None, R=None, Psi=0.0):
    """A family of orbits of Figure 7-11: one hodograph parameter varied.

    Parameters
    ----------
    vary : {"R", "C", "Psi"}
        The varied parameter; the other two are given as keywords.
    values : array_like
        Its values, one per member.
    C, R, Psi : float, optional
        The fixed parameters.

    Returns
    -------
    C, R, Psi : ndarray

    Examples
    --------
    >>> hodograph_family("R", [0.0, 0.5, 1.5], C=1.0)[1]
    array([0. , 0.5, 1.5])
    """
    return _family(vary, values, dict(C=C, R=R, Psi=Psi), ("R", "C", "Psi"), None)


def _family(vary, values, fixed, names, mu):
    if vary not in names:
        raise ValueError(f"vary must be one of {', '.join(map(repr, names))}; got {vary!r}")
    values = finite(vary, values).ravel()
    missing = [k for k in names if k != vary and fixed[k] is None]
    if missing:
        raise ValueError(f"the fixed parameter {missing[0]} must be given")
    par = {k: np.full(values.shape, float(fixed[k])) for k in names if k != vary}
    par[vary] = values
    Psi = finite("Psi", par["Psi"])
    if mu is None:
        return positive("C", par["C"]), in_range("R", par["R"], 0.0), Psi
    C, R = semi_major_to_hodograph(par["a"], par["e"], mu)
    return np.asarray(C), np.asarray(R), Psi


def polar_hodograph_turned(C, R, Psi):
    """The polar hodograph turned by the apsidal angle: centre ``C (-sin Psi, cos Psi)``.

    The polar hodograph, radius R about ``(V_r, V_nu) = (0, C)``, does not depend on
    Psi; the family of varying Psi (Tables 7-1 to 7-3, row c) draws each member turned
    by its apsidal angle from the ``V_nu`` axis.

    Returns
    -------
    centre : ndarray
        Shape ``broadcast(C, R, Psi).shape + (2,)``.
    radius : ndarray

    Examples
    --------
    >>> centre, radius = polar_hodograph_turned(1.0, 0.5, np.pi / 2)
    >>> np.round(centre, 12) + 0.0, float(radius)
    (array([-1.,  0.]), 0.5)
    """
    C = positive("C", C)
    R = in_range("R", R, 0.0)
    Psi = finite("Psi", Psi)
    C, R, Psi = np.broadcast_arrays(C, R, Psi)
    return np.stack([-C * np.sin(Psi), C * np.cos(Psi)], -1), R.copy()


def _circles(centre, radius):
    centre = finite("centre", centre)
    if centre.ndim == 0 or centre.shape[-1] != 2:
        raise ValueError(f"centre must have shape (..., 2); got shape {centre.shape}")
    radius = positive("radius", radius)
    try:
        radius = np.broadcast_to(radius, centre.shape[:-1])
    except ValueError:
        raise ValueError(
            f"radius must broadcast to the centres' shape {centre.shape[:-1]}; got {radius.shape}"
        ) from None
    return centre, radius


def axis_crossings(centre, radius, axis):
    """Where circles cross a coordinate axis: the two abscissae (or ordinates).

    Parameters
    ----------
    centre, radius : array_like
        The circles.
    axis : {0, 1}
        0: the first axis (``V_x`` or ``V_r``, second coordinate zero); 1: the second.

    Returns
    -------
    ndarray
        Shape (..., 2), the two crossings in increasing order.

    Raises
    ------
    ValueError
        Where a circle misses the axis.

    Examples
    --------
    The hodograph of O1 (radius 1 about (0, 0.5)) meets the V_x axis at +-sqrt(0.75):

    >>> [round(float(x), 12) for x in axis_crossings([0.0, 0.5], 1.0, 0)]
    [-0.866025403784, 0.866025403784]
    >>> axis_crossings([0.0, 2.0], 1.0, 0)
    Traceback (most recent call last):
    ...
    ValueError: the circle of radius 1.0 about (0.0, 2.0) does not meet axis 0
    """
    centre, radius = _circles(centre, radius)
    if axis not in (0, 1):
        raise ValueError(f"axis must be 0 or 1; got {axis!r}")
    along, off = centre[..., axis], centre[..., 1 - axis]
    half2 = (radius - off) * (radius + off)
    bad = half2 < 0.0
    if bad.any():
        i = np.argwhere(bad)[0] if bad.ndim else ()
        c = centre[tuple(i)]
        raise ValueError(
            f"the circle of radius {float(radius[tuple(i)])!r} about ({float(c[0])!r}, "
            f"{float(c[1])!r}) "
            f"does not meet axis {axis}"
        )
    half = np.sqrt(half2)
    return np.stack([along - half, along + half], -1)


def tangent_points(centre, radius):
    """The points where the two tangents from the origin touch circles.

    Parameters
    ----------
    centre, radius : array_like
        Circles that do not enclose the origin.

    Returns
    -------
    ndarray
        Shape (..., 2, 2): the touching points, clockwise then counterclockwise of the
        centre as seen from the origin. Their distance from the origin is ``sqrt(d**2 -
        rho**2)``, ``d = |centre|``.

    Raises
    ------
    ValueError
        Where the origin lies on or inside a circle.

    Examples
    --------
    The polar hodograph of O1 (radius 0.5 about (0, 1)): touched at the flight-path
    angle arcsin(0.5), at distance sqrt(0.75):

    >>> p = tangent_points([0.0, 1.0], 0.5)
    >>> [round(float(x), 12) for x in np.hypot(*p.T)]
    [0.866025403784, 0.866025403784]
    >>> np.round(np.degrees(np.arctan2(p[:, 0], p[:, 1])), 9)
    array([ 30., -30.])
    >>> tangent_points([0.0, 0.5], 1.0)
    Traceback (most recent call last):
    ...
    ValueError: the origin must lie outside the circle; got radius 1.0 >= distance 0.5
    """
    centre, radius = _circles(centre, radius)
    d = np.hypot(centre[..., 0], centre[..., 1])
    bad = radius >= d
    if bad.any():
        raise ValueError(
            "the origin must lie outside the circle; got radius "
            f"{float(radius[bad].ravel()[0])!r} >= distance {float(d[bad].ravel()[0])!r}"
        )
    length = np.sqrt((d - radius) * (d + radius))
    half = np.arcsin(radius / d)
    base = np.arctan2(centre[..., 1], centre[..., 0])
    angles = np.stack([base - half, base + half], -1)
    return length[..., None, None] * np.stack([np.cos(angles), np.sin(angles)], -1)


def axis_chord_points(centre, radius, axis):
    """The ends of the diameters parallel to a coordinate axis.

    ``centre +- radius`` along the axis (0: the first coordinate). Table 7-1 (row b)
    asserts that for the family of fixed eccentricity they lie on two lines through the
    origin, of slope ``+- R / C``.

    Returns
    -------
    ndarray
        Shape (..., 2, 2): the two points.

    Examples
    --------
    >>> axis_chord_points([0.0, 0.5], 1.0, 0)
    array([[-1. ,  0.5],
           [ 1. ,  0.5]])
    """
    centre, radius = _circles(centre, radius)
    if axis not in (0, 1):
        raise ValueError(f"axis must be 0 or 1; got {axis!r}")
    step = np.zeros(centre.shape)
    step[..., axis] = radius
    return np.stack([centre - step, centre + step], -2)


def apsidal_distances(centre, radius):
    """Distances from the origin of the circles' points on the line through their centre.

    The line from the origin through a hodograph's centre (along ``R`` for the inertial
    hodograph, the apsidal direction of velocity space) meets it at the apsidal speeds:
    ``|d - rho|`` and ``d + rho``, ``d = |centre|``; the circles about the origin of
    these radii are the inner and outer envelopes of Tables 7-1 to 7-3, row c.

    Returns
    -------
    inner, outer : ndarray

    Examples
    --------
    >>> [float(x) for x in apsidal_distances([0.0, 0.5], 1.0)]
    [0.5, 1.5]
    """
    centre, radius = _circles(centre, radius)
    d = np.hypot(centre[..., 0], centre[..., 1])
    return _out(np.abs(d - radius)), _out(d + radius)


def _spread(x, axis=0):
    x = np.asarray(x, float)
    return float(np.max(np.max(x, axis=axis) - np.min(x, axis=axis)))


def _slopes(points, axis):
    """Slope of the lines from the origin to points, measured from the ``1 - axis`` axis."""
    return points[..., axis] / points[..., 1 - axis]


#: The cells of Tables 7-1 to 7-3 as predicates, keyed by table, row and plane; each gives
#: what the cell asserts, the hodographs' plane ("inertial", or "polar" with V_r as first
#: coordinate; "polar turned" for the family of varying Psi, :func:`polar_hodograph_turned`)
#: and the class of orbit. :func:`constraint_residual` measures each.
CONSTRAINTS = {
    ("7-1", "a", "inertial"): "two common points of intersection with the V_x axis",
    ("7-1", "a", "polar"): "the tangents from the origin have a common length",
    ("7-1", "b", "inertial"): "the ends of the diameters parallel to the V_x axis lie on two "
    "lines through the origin of slope +-R/C",
    ("7-1", "b", "polar"): "two common tangent lines from the origin, of slope +-m', m' = (R/C) "
    "sec theta (slope V_r / V_nu, theta the flight-path angle at the tangency)",
    ("7-1", "c", "inertial"): "the points on the line through the centre lie on fixed inner and "
    "outer circles; equal radii, centres on a circle about the origin",
    ("7-1", "c", "polar turned"): "the points on the line through the centre lie on fixed inner "
    "and outer circles, envelopes of the hodographs; equal radii, centres on a circle",
    ("7-2", "a", "inertial"): "the tangents from the origin have a common length",
    ("7-2", "a", "polar"): "two common points of intersection with the V_r axis",
    ("7-2", "b", "inertial"): "two common tangent lines from the origin",
    ("7-2", "b", "polar"): "the ends of the diameters parallel to the V_r axis lie on two lines "
    "through the origin of slope +-R/C (slope V_r / V_nu)",
    ("7-2", "c", "inertial"): "the points on the line through the centre lie on fixed inner and "
    "outer circles, envelopes; equal radii, centres on a circle about the origin",
    ("7-2", "c", "polar turned"): "the points on the line through the centre lie on fixed inner "
    "and outer circles; equal radii, centres on a circle about the origin",
    ("7-3", "a", "inertial"): "equal radii, centres on the V_y axis: bounded by two lines "
    "parallel to the V_y axis",
    ("7-3", "a", "polar"): "all centres at one common point of the V_nu axis",
    ("7-3", "b", "inertial"): "all centres at one common point of the V_y axis",
    ("7-3", "b", "polar"): "equal radii, centres on the V_nu axis: bounded by two lines "
    "parallel to the V_nu axis",
    ("7-3", "c", "inertial"): "the points on the line through the centre lie on fixed inner and "
    "outer circles; equal radii, centres on a circle about the origin",
    ("7-3", "c", "polar turned"): "the points on the line through the centre lie on fixed inner "
    "and outer circles, envelopes; equal radii, centres on a circle about the origin",
}


def constraint_residual(cell, centre, radius, *, ratio=None):
    """Measure one cell of Tables 7-1 to 7-3 on a family of hodograph circles.

    Parameters
    ----------
    cell : tuple
        A key of :data:`CONSTRAINTS`.
    centre, radius : array_like
        The family's hodographs, shapes (k, 2) and (k,), k >= 2, in the cell's plane.
    ratio : float, optional
        The family's common R / C, for the cells that name a slope (rows b); it is then
        compared with the slopes measured.

    Returns
    -------
    dict
        Name -> measured deviation (each zero where the cell holds): the spread over
        the family of the feature the cell holds common, and for the slope cells the
        slope's deviation from the printed value.

    Raises
    ------
    ValueError
        For an unknown cell, fewer than two members, a family outside the table's class
        (Table 7-1 elliptic, 7-2 hyperbolic), or a slope cell without ``ratio``.

    Examples
    --------
    >>> from hodolib.hodograph.velocity import inertial_hodograph_circle
    >>> C, R, Psi = conic_family("e", [0.2, 0.4, 0.6], a=1.0)
    >>> centre, radius = inertial_hodograph_circle(C, R, Psi)
    >>> res = constraint_residual(("7-1", "a", "inertial"), centre, radius)
    >>> res["spread of the V_x-axis crossings"] < 1e-14
    True
    >>> constraint_residual(("7-2", "a", "inertial"), centre, radius)
    Traceback (most recent call last):
    ...
    ValueError: Table 7-2 is for hyperbolic orbits (R > C); member 0 has R/C = 0.2
    """
    if cell not in CONSTRAINTS:
        raise ValueError(f"cell must be a key of CONSTRAINTS; got {cell!r}")
    centre, radius = _circles(centre, radius)
    if centre.ndim != 2 or len(centre) < 2:
        raise ValueError(f"a family needs k >= 2 circles, centre shape (k, 2); got {centre.shape}")
    table, row, plane = cell
    d = np.hypot(centre[:, 0], centre[:, 1])
    # R / C of each member: the inertial circle has radius C about |R|, the polar radius R
    # about |C|.
    e = d / radius if plane == "inertial" else radius / d
    if table != "7-3":
        ok = e < 1.0 if table == "7-1" else e > 1.0
        if not ok.all():
            i = int(np.argmin(ok))
            kind = "elliptic orbits (R < C)" if table == "7-1" else "hyperbolic orbits (R > C)"
            raise ValueError(f"Table {table} is for {kind}; member {i} has R/C = {float(e[i])!r}")
    slope_cell = row == "b" and table != "7-3"
    if slope_cell and ratio is None:
        raise ValueError(f"the cell {cell} names a slope: give the family's ratio R/C")
    out = {}
    if (table, row) in (("7-1", "a"), ("7-2", "a")) and cell[2] in ("inertial", "polar"):
        crossing = (table == "7-1") == (plane == "inertial")
        if crossing:
            name = "V_x" if plane == "inertial" else "V_r"
            out[f"spread of the {name}-axis crossings"] = _spread(axis_crossings(centre, radius, 0))
        else:
            length = np.hypot(*np.moveaxis(tangent_points(centre, radius)[:, 0], -1, 0))
            out["spread of the tangent lengths"] = _spread(length)
    elif slope_cell:
        chord = (table == "7-1") == (plane == "inertial")
        # The inertial slopes are V_y / V_x; the polar ones V_r / V_nu (tan theta).
        axis = 1 if plane == "inertial" else 0
        if chord:
            pts = axis_chord_points(centre, radius, 0)
            s = np.abs(_slopes(pts, axis))
            out["spread of the chord-end slopes"] = _spread(s.reshape(len(s), -1))
            out["slope - R/C"] = float(np.max(np.abs(s - ratio)))
        else:
            pts = tangent_points(centre, radius)
            s = np.abs(_slopes(pts, axis))
            out["spread of the tangent slopes"] = _spread(s.reshape(len(s), -1))
            if plane == "polar":
                theta = np.arctan(s)
                out["slope - (R/C) sec theta"] = float(np.max(np.abs(s - ratio / np.cos(theta))))
    elif table == "7-3" and row in ("a", "b"):
        common = (row == "a") == (plane == "polar")
        if common:
            out["spread of the centres"] = _spread(centre)
        else:
            out["spread of the radii"] = _spread(radius)
            out["centres off the axis"] = float(np.max(np.abs(centre[:, 0])))
            out["spread of the bounding lines"] = _spread(
                np.stack([centre[:, 0] - radius, centre[:, 0] + radius], -1)
            )
    else:  # row c: the family of varying Psi
        inner, outer = apsidal_distances(centre, radius)
        out["spread of the inner circle"] = _spread(inner)
        out["spread of the outer circle"] = _spread(outer)
        out["spread of the radii"] = _spread(radius)
        out["spread of the centre distances"] = _spread(d)
    return out


def constant_radius_speed(C, R, r, mu=1.0):
    """The speed at radius r on the orbit (C, R): ``sqrt(2 mu / r + R**2 - C**2)``.

    The contour of constant radius of Figure 7-4 is the circle of this radius about the
    origin of velocity space (the energy integral, ``V**2 - 2 mu / r = R**2 - C**2``).

    Parameters
    ----------
    C, R : array_like
        Hodograph parameters, C > 0, R >= 0.
    r : array_like
        Radius, > 0, reached by the orbit: ``r_p <= r`` (and ``r <= r_a`` for an ellipse).
    mu : array_like, optional

    Raises
    ------
    ValueError
        Where the orbit does not reach the radius r.

    Examples
    --------
    O1 at r = 1 (phi = 90 degrees): the speed is sqrt(C**2 + R**2):

    >>> round(float(constant_radius_speed(1.0, 0.5, 1.0)), 12)
    1.118033988750
    >>> constant_radius_speed(1.0, 0.5, 3.0)
    Traceback (most recent call last):
    ...
    ValueError: r must lie in [0.666667, 2] for the orbit C = 1, R = 0.5; got 3.0
    """
    C, R, r, mu = _contour_args(C, R, r, mu)
    _reached(C, R, r, mu)
    return _out(np.sqrt(2.0 * mu / r + (R - C) * (R + C)))


def constant_speed_radius(C, R, V, mu=1.0):
    """The radius at which the orbit (C, R) has the speed V: ``2 mu / (V**2 + C**2 - R**2)``.

    The contour of constant speed (Figure 7-5) is the circle ``|V| = V`` about the
    origin; the orbit crosses it where its radius is this one.

    Raises
    ------
    ValueError
        Where the orbit never has the speed V (outside ``[|C - R|, C + R]``).

    Examples
    --------
    >>> round(float(constant_speed_radius(1.0, 0.5, 1.5)), 12)
    0.666666666667
    >>> constant_speed_radius(1.0, 0.5, 2.0)
    Traceback (most recent call last):
    ...
    ValueError: V must lie in [0.5, 1.5] for the orbit C = 1, R = 0.5; got 2.0
    """
    C, R, V, mu = _contour_args(C, R, V, mu, name="V")
    low = np.where(R < C, np.abs(C - R), np.sqrt(np.maximum((R - C) * (R + C), 0.0)))
    bad = (V < low * (1 - 1e-15)) | (V > (C + R) * (1 + 1e-15))
    if R.size and (R >= C).any():
        bad |= (R >= C) & (V <= low)
    if bad.any():
        i = tuple(np.argwhere(bad)[0]) if bad.ndim else ()
        hi = "inf)" if R[i] >= C[i] else f"{float(C[i] + R[i]):g}]"
        lo = "(" if R[i] >= C[i] else "["
        raise ValueError(
            f"V must lie in {lo}{float(low[i]):g}, {hi} for the orbit C = {float(C[i]):g}, "
            f"R = {float(R[i]):g}; got {float(V[i])!r}"
        )
    return _out(2.0 * mu / (V * V + (C - R) * (C + R)))


def contour_anomalies(C, R, r, mu=1.0):
    """True anomalies where the orbit (C, R) has the radius r: ``+- arccos((mu/(C r) - C)/R)``.

    The two points where the hodograph meets the contour of constant radius of Figure
    7-4 (one at an apsis).

    Returns
    -------
    ndarray
        Shape (..., 2): ``(-phi_r, phi_r)``, ``phi_r`` in [0, pi].

    Raises
    ------
    ValueError
        Where the orbit does not reach r, or for a circular orbit (R = 0), every point
        of which has the radius ``mu / C**2``.

    Examples
    --------
    >>> np.round(np.degrees(contour_anomalies(1.0, 0.5, 1.0)), 9)
    array([-90.,  90.])
    """
    C, R, r, mu = _contour_args(C, R, r, mu)
    if (R == 0.0).any():
        raise ValueError("R must be > 0: a circular orbit has one radius, mu / C**2, everywhere")
    _reached(C, R, r, mu)
    cos_phi = np.clip((mu / (C * r) - C) / R, -1.0, 1.0)
    phi = np.arccos(cos_phi)
    return np.stack([-phi, phi], -1)


def _contour_args(C, R, x, mu, name="r"):
    C = positive("C", C)
    R = in_range("R", R, 0.0)
    x = positive(name, x)
    mu = positive("mu", mu)
    return np.broadcast_arrays(C, R, x, mu)


def _reached(C, R, r, mu):
    rp = mu / (C * (C + R))
    with np.errstate(divide="ignore"):
        ra = np.where(R < C, mu / (C * np.abs(C - R)), np.inf)
    bad = (r < rp * (1 - 1e-15)) | (r > ra * (1 + 1e-15))
    if bad.any():
        i = tuple(np.argwhere(bad)[0]) if bad.ndim else ()
        hi = f"{float(ra[i]):g}]" if np.isfinite(ra[i]) else "inf)"
        raise ValueError(
            f"r must lie in [{float(rp[i]):g}, {hi} for the orbit C = {float(C[i]):g}, "
            f"R = {float(R[i]):g}; got {float(r[i])!r}"
        )
