"""Busemann's configuration space of coplanar elliptic orbits about a common focus.

Every ellipse of the orbital plane with one focus at the centre of attraction O (the
origin) is a point ``(f_x, f_y, ell)`` of a three-dimensional space (Busemann 1965; Culp
1966, section I.c):

- ``f = (f_x, f_y)`` is the vector from O to the second, *vacant*, focus F, drawn in the
  physical plane of the orbits, so that orbits and their images share the plane;
- ``ell`` (Culp's ℓ) is the major axis, ``2a``, measured along the axis normal to the
  plane.

A point is an array whose last axis has length 3. Since an ellipse's major axis is at
least the distance between its foci, the space is the inside of the boundary cone Σ,
``ell >= |f|``, whose points are the degenerate (rectilinear) ellipses; the ``ell`` axis
holds the circles and the eccentricity is ``e = |f| / ell``.

Two ellipses with the common focus meet if and only if ``|ell' - ell| <= |f' - f|``
(Culp's inequality (3)); equality is tangency. So each orbit E has an *associated cone*,
the 45° cone with vertex at E and axis parallel to the ``ell`` axis: points on it are the
ellipses tangent to E, points outside it the ellipses crossing E, points inside its
upper half the ellipses wholly outside E and points inside its lower half the ellipses
wholly inside E. The orbits through a physical point P form the upper half of the
associated cone of the degenerate ellipse with second focus at P.

Positions and major axes share one length unit; ``mu`` is the gravitational parameter in
that unit (canonical units, ``mu = 1``, unless stated).
"""

import numpy as np

from hodolib.twobody import conics
from hodolib.twobody.validation import eccentricity, finite, in_range, positive, vectors


def orbit_point(r, v, mu=1.0):
    """The configuration-space point of the elliptic orbit through a planar state.

    Parameters
    ----------
    r, v : array_like, shape (..., 2)
        Position and velocity in the orbital plane, O at the origin.
    mu : float or array_like
        Gravitational parameter.

    Returns
    -------
    ndarray, shape (..., 3)
        ``(f_x, f_y, ell)``: the vacant focus ``f = -2 a e_vec`` (Culp's f̄) and the major
        axis ``ell = 2 a`` (Culp's ℓ), with ``a`` from vis-viva and ``e_vec`` the
        eccentricity vector (pointing to periapsis).

    Raises
    ------
    ValueError
        If a state is parabolic or hyperbolic (specific energy >= 0).

    Notes
    -----
    A radial state (``v`` parallel to ``r``, including ``v = 0``) gives the degenerate
    ellipse on Σ: ``ell = |f|``, the vacant focus at the apoapsis of the rectilinear orbit.

    Examples
    --------
    A circular orbit of radius 1 is the point ``(0, 0, 2)`` on the ℓ axis; speeding up at
    periapsis moves the vacant focus to the far side of O:

    >>> orbit_point([1.0, 0.0], [0.0, 1.0])
    array([0., 0., 2.])
    >>> f_x, f_y, ell = orbit_point([1.0, 0.0], [0.0, 1.2])
    >>> round(float(f_x), 6), round(float(ell), 6)
    (-1.571429, 3.571429)
    >>> orbit_point([1.0, 0.0], [0.0, 1.5])
    Traceback (most recent call last):
    ...
    ValueError: the configuration space holds ellipses only; state has specific energy ≥ 0 (got 0.125)
    """  # noqa: E501
    r = vectors("r", r, dims=(2,))
    v = vectors("v", v, dims=(2,))
    energy = np.asarray(conics.specific_energy(r, v, mu))
    if (energy >= 0).any():
        raise ValueError(
            "the configuration space holds ellipses only; state has specific energy ≥ 0 "
            f"(got {float(energy[energy >= 0].ravel()[0])!r})"
        )
    a = np.asarray(conics.semi_major_axis(r, v, mu))
    e_vec = np.asarray(conics.eccentricity_vector(r, v, mu))
    return np.concatenate([-2.0 * a[..., None] * e_vec, 2.0 * a[..., None]], axis=-1)


def orbit_point_from_elements(ell, e, argp):
    """The configuration-space point of the ellipse with major axis, eccentricity, periapsis.

    Parameters
    ----------
    ell : array_like
        Major axis ``2a`` (Culp's ℓ), > 0.
    e : array_like
        Eccentricity in [0, 1]; ``e = 1`` is the degenerate ellipse on Σ.
    argp : array_like
        Direction of periapsis from the ``f_x`` axis, radians (argument of periapsis).

    Returns
    -------
    ndarray, shape (..., 3)
        ``(f_x, f_y, ell)`` with ``f = -ell e (cos argp, sin argp)``: the vacant focus lies
        on the apse line, on the apoapsis side, ``2ae`` from O.

    Examples
    --------
    >>> orbit_point_from_elements(2.0, 0.5, 0.0)
    array([-1.,  0.,  2.])
    >>> orbit_point_from_elements(2.0, 1.5, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: e must lie in [0, 1] for an ellipse or its degenerate limit; got 1.5
    """
    ell = positive("ell", ell)
    e = eccentricity(e, "closed")
    argp = finite("argp", argp)
    ell, e, argp = np.broadcast_arrays(ell, e, argp)
    return np.stack([-ell * e * np.cos(argp), -ell * e * np.sin(argp), ell], axis=-1)


def elements_from_orbit_point(point):
    """Major axis, eccentricity and periapsis direction of a configuration-space point.

    Parameters
    ----------
    point : array_like, shape (..., 3)
        ``(f_x, f_y, ell)`` inside or on the boundary cone Σ.

    Returns
    -------
    ell, e, argp : ndarray
        Major axis (Culp's ℓ), eccentricity ``e = |f| / ell`` and argument of periapsis in
        [0, 2π) (0 for a circle, whose periapsis is undefined).

    Raises
    ------
    ValueError
        If ``ell <= 0`` or the point lies outside Σ (``ell < |f|``).

    Examples
    --------
    >>> ell, e, argp = elements_from_orbit_point([0.0, -1.0, 4.0])
    >>> float(ell), float(e), round(float(argp), 12)
    (4.0, 0.25, 1.570796326795)
    >>> elements_from_orbit_point([3.0, 4.0, 4.0])
    Traceback (most recent call last):
    ...
    ValueError: point lies outside the boundary cone Σ: ℓ = 4.0 < |f| = 5.0 (an ellipse needs ℓ ≥ |f|)
    """  # noqa: E501
    point = _points("point", point)
    f_norm = _focal_distance(point)
    ell = point[..., 2]
    argp = np.where(f_norm > 0, np.mod(np.arctan2(-point[..., 1], -point[..., 0]), 2 * np.pi), 0.0)
    return ell, f_norm / ell, argp


def degenerate_orbit_point(p):
    """The degenerate ellipse with second focus at a physical point: its point on Σ.

    The rectilinear ellipse from O to P (``e = 1``, zero minor axis) is the shortest
    ellipse through P; its image is ``(P, |P|)`` on the boundary cone Σ.

    Parameters
    ----------
    p : array_like, shape (..., 2)
        Physical point P of the orbital plane.

    Returns
    -------
    ndarray, shape (..., 3)

    Examples
    --------
    >>> degenerate_orbit_point([3.0, 4.0])
    array([3., 4., 5.])
    """
    p = vectors("p", p, dims=(2,))
    return np.concatenate([p, np.hypot(p[..., 0], p[..., 1])[..., None]], axis=-1)


def boundary_cone(ell, psi):
    """Points of the boundary cone Σ (``ell = |f|``, semivertex angle 45°).

    Parameters
    ----------
    ell : array_like
        Height on the ℓ axis, >= 0.
    psi : array_like
        Azimuth of the vacant focus about the ℓ axis, radians. ``ell`` and ``psi``
        broadcast (pass a mesh to draw the surface).

    Returns
    -------
    ndarray, shape (..., 3)
        The degenerate ellipses ``(ell cos psi, ell sin psi, ell)``.

    Examples
    --------
    >>> boundary_cone(2.0, np.pi / 2).round(12)
    array([0., 2., 2.])
    """
    ell = in_range("ell", ell, 0.0)
    psi = finite("psi", psi)
    ell, psi = np.broadcast_arrays(ell, psi)
    return degenerate_orbit_point(np.stack([ell * np.cos(psi), ell * np.sin(psi)], axis=-1))


def tangency_residual(point_a, point_b):
    """Culp's inequality (3) as a signed margin: ``|f' - f| - |ell' - ell|``.

    Parameters
    ----------
    point_a, point_b : array_like, shape (..., 3)
        Two orbits E and E' (broadcast against each other).

    Returns
    -------
    ndarray
        Positive: the ellipses cross (at two points); zero: they are tangent (the point
        E' lies on the associated cone of E); negative: they have no common point, one
        lies wholly inside the other.

    Examples
    --------
    Two circles of radii 1 and 2 are nested; a circle of radius 1 and the ellipse of
    ``a = 1.5`` with periapsis 1 are tangent there:

    >>> float(tangency_residual([0, 0, 2.0], [0, 0, 4.0]))
    -2.0
    >>> float(tangency_residual([0, 0, 2.0], orbit_point_from_elements(3.0, 1 / 3, 0.0)))
    0.0
    """
    point_a = _points("point_a", point_a)
    point_b = _points("point_b", point_b)
    df = point_b[..., :2] - point_a[..., :2]
    return np.hypot(df[..., 0], df[..., 1]) - np.abs(point_b[..., 2] - point_a[..., 2])


def orbits_intersect(point_a, point_b, atol=0.0):
    """Whether two ellipses with the common focus meet: ``|ell' - ell| <= |f' - f|`` (3).

    The inequality is necessary (the triangle of the meeting point and the two vacant
    foci) and sufficient (the ellipses of its complement are nested); equality is
    tangency.

    Parameters
    ----------
    point_a, point_b : array_like, shape (..., 3)
        The two orbits.
    atol : float
        Tolerance on the tangency residual for points computed in floating point; a pair
        whose residual is at least ``-atol`` counts as meeting.

    Returns
    -------
    ndarray of bool

    Examples
    --------
    >>> orbits_intersect([0, 0, 2.0], [[1.0, 0, 2.0], [0.5, 0, 3.0]])
    array([ True, False])
    """
    atol = in_range("atol", atol, 0.0)
    return tangency_residual(point_a, point_b) >= -atol


def encloses(outer, inner):
    """Whether the ellipse ``inner`` lies wholly inside the ellipse ``outer``.

    ``inner`` is inside the lower half of the associated cone of ``outer``
    (``ell_outer - ell_inner > |f_outer - f_inner|``), equivalently ``outer`` is inside
    the upper half of the associated cone of ``inner``.

    Examples
    --------
    >>> encloses([0, 0, 4.0], [[0.5, 0, 2.0], [2.5, 0, 3.0]])
    array([ True, False])
    """
    outer = _points("outer", outer)
    inner = _points("inner", inner)
    df = outer[..., :2] - inner[..., :2]
    return outer[..., 2] - inner[..., 2] > np.hypot(df[..., 0], df[..., 1])


def associated_cone(point, s, psi):
    """Points of the associated cone of an orbit: the ellipses tangent to it.

    The cone has its vertex at the orbit's point E, axis parallel to the ℓ axis and
    semivertex angle 45°.

    Parameters
    ----------
    point : array_like, shape (..., 3)
        The orbit E.
    s : array_like
        Signed height above E along the axis: ``s > 0`` the upper half (ellipses
        externally tangent to E), ``s < 0`` the lower half (internally tangent).
    psi : array_like
        Azimuth of the generator about the axis, radians. ``point[..., 0]``, ``s`` and
        ``psi`` broadcast.

    Returns
    -------
    ndarray, shape (..., 3)
        ``E + (|s| cos psi, |s| sin psi, s)``. Only the part with ``ell >= |f|`` represents
        ellipses: the lower half leaves the space where it meets Σ, along
        :func:`boundary_trace`.

    Examples
    --------
    >>> associated_cone([0.0, 0.0, 2.0], [-1.0, 1.0], 0.0)
    array([[1., 0., 1.],
           [1., 0., 3.]])
    """
    point = _points("point", point)
    s = finite("s", s)
    psi = finite("psi", psi)
    fx, fy, ell, s, psi = np.broadcast_arrays(point[..., 0], point[..., 1], point[..., 2], s, psi)
    d = np.abs(s)
    return np.stack([fx + d * np.cos(psi), fy + d * np.sin(psi), ell + s], axis=-1)


def locus_through_point(p, s, psi):
    """The orbits through a physical point P: the upper half cone with vertex ``(P, |P|)``.

    It is the upper half of the associated cone of the degenerate ellipse with second
    focus at P (Culp's Figure 4). Its generator at azimuth ``psi`` holds the orbits
    whose vacant focus lies in the direction ``psi`` from P.

    Parameters
    ----------
    p : array_like, shape (..., 2)
        Physical point P.
    s : array_like
        Height above the vertex, >= 0: the orbit of major axis ``|P| + s``, whose vacant
        focus is ``s = ell - r`` from P.
    psi : array_like
        Azimuth about the vertical through P, radians.

    Returns
    -------
    ndarray, shape (..., 3)

    Examples
    --------
    The circle through (1, 0) is on the locus, at height 1 and azimuth π:

    >>> locus_through_point([1.0, 0.0], 1.0, np.pi).round(12)
    array([0., 0., 2.])
    """
    s = in_range("s", s, 0.0)
    return associated_cone(degenerate_orbit_point(p), s, psi)


def boundary_trace(point, psi):
    """Where the associated cone of an orbit meets Σ: the degenerate ellipses tangent to it.

    The lower half generator of azimuth ``psi`` from E reaches Σ after the height
    ``s = (ell**2 - |f|**2) / (2 (ell + f . u))``, ``u = (cos psi, sin psi)``, at the
    degenerate ellipse whose second focus is ``g = f + s u``; ``g`` is the point of the
    physical orbit E seen from the vacant focus in the direction ``u`` (the formula is the
    polar equation of E about F), so the trace projects onto the orbit itself. The upper
    half never meets Σ.

    Parameters
    ----------
    point : array_like, shape (..., 3)
        The orbit E.
    psi : array_like
        Azimuth about the cone's axis, radians; broadcasts against ``point[..., 0]``.

    Returns
    -------
    ndarray, shape (..., 3)
        Points ``(g, |g|)`` on Σ; ``g`` traces the physical orbit once as ``psi`` runs
        over a turn.

    Examples
    --------
    The trace of the circle of radius 1 is the circle of radius 1 at height 1:

    >>> boundary_trace([0.0, 0.0, 2.0], np.pi / 2).round(12)
    array([0., 1., 1.])
    """
    point = _points("point", point)
    psi = finite("psi", psi)
    fx, fy, ell, psi = np.broadcast_arrays(point[..., 0], point[..., 1], point[..., 2], psi)
    ux, uy = np.cos(psi), np.sin(psi)
    # ell + f.u >= ell - |f| >= 0 vanishes only for a degenerate ellipse and u pointing
    # back to O: that generator lies on Σ all along (it is the rectilinear orbit itself),
    # and the vertex stands for it.
    denom = ell + fx * ux + fy * uy
    s = np.divide(
        (ell - np.hypot(fx, fy)) * (ell + np.hypot(fx, fy)),
        2.0 * denom,
        out=np.zeros_like(denom),
        where=denom > 0,
    )
    return degenerate_orbit_point(np.stack([fx + s * ux, fy + s * uy], axis=-1))


def minimum_escape_impulse(point, mu=1.0):
    """The smallest single impulse that turns an elliptic orbit into a parabola.

    It is applied at periapsis along the velocity:
    ``sqrt(2 mu / r_p) - v_p = sqrt(mu (1 - e) / a) / (sqrt(2) + sqrt(1 + e))``, with
    ``r_p = (ell - |f|) / 2``, ``a = ell / 2``, ``e = |f| / ell``; the second form stays
    finite for the degenerate ellipse (``e = 1``, where it is 0).

    Parameters
    ----------
    point : array_like, shape (..., 3)
        The orbit.
    mu : float or array_like
        Gravitational parameter.

    Returns
    -------
    ndarray
        Characteristic velocity of the escape.

    Examples
    --------
    From a circular orbit of unit radius the escape impulse is ``sqrt(2) - 1``:

    >>> bool(np.isclose(minimum_escape_impulse([0.0, 0.0, 2.0]), np.sqrt(2) - 1, rtol=1e-15))
    True
    """
    ell, e, _ = elements_from_orbit_point(point)
    mu = positive("mu", mu)
    return np.sqrt(2.0 * mu * (1.0 - e) / ell) / (np.sqrt(2.0) + np.sqrt(1.0 + e))


def four_impulse_bound(point_a, point_b, mu=1.0):
    """Characteristic velocity of the four-impulse (bi-parabolic) transfer between ellipses.

    Escape from the first orbit with its minimum escape impulse, turn the parabola into
    the one that returns to the second orbit's periapsis with infinitesimal impulses far
    away, and capture with the second orbit's minimum escape impulse (Marchal 1965;
    Culp 1966, section I.b). In the time-open problem it bounds the optimal transfer cost
    from above.

    Parameters
    ----------
    point_a, point_b : array_like, shape (..., 3)
        The two orbits.
    mu : float or array_like
        Gravitational parameter.

    Returns
    -------
    ndarray
        The sum of the two minimum escape impulses.

    Examples
    --------
    Between circles of radii 1 and 16 (unit ``mu``):

    >>> round(float(four_impulse_bound([0, 0, 2.0], [0, 0, 32.0])), 12)
    0.517766952966
    """
    return minimum_escape_impulse(point_a, mu) + minimum_escape_impulse(point_b, mu)


def _points(name, point):
    """``point`` as a float array of configuration-space points inside or on Σ."""
    point = vectors(name, point, dims=(3,))
    positive(f"{name} major axis ℓ", point[..., 2])
    f_norm = _focal_distance(point)
    outside = point[..., 2] < f_norm
    if outside.any():
        k = np.flatnonzero(outside.ravel())[0]
        raise ValueError(
            f"{name} lies outside the boundary cone Σ: ℓ = {float(point[..., 2].ravel()[k])!r} "
            f"< |f| = {float(f_norm.ravel()[k])!r} (an ellipse needs ℓ ≥ |f|)"
        )
    return point


def _focal_distance(point):
    """``|f|``, computed one way everywhere so that points on Σ test as ``ell == |f|``."""
    return np.hypot(point[..., 0], point[..., 1])
