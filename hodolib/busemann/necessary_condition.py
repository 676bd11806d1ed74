"""Culp's necessary condition: the convex portion (the lips) of the metric body.

An infinitesimal impulse can belong to an optimal transfer only if its point on the metric
body (:mod:`hodolib.busemann.metric_body`) lies on the body's convex hull, the *improved metric
body* (Culp 1966, II.a). The hull covers the concave portions by three developable
surfaces of bitangent lines: a top, a bottom and a side surface (the *mantle*). What is
left of the original body are two narrow *lips*; their edges are the endpoints of the
bitangents. This module computes them in two independent ways:

- **Culp's slicing method** (II.c-e). Every tangent plane ``c · x = 1`` is a point
  ``c = (c1, c2, c3)`` (eq. (28)); the tangent planes form a surface in c-space whose
  self-intersections are the bitangent planes. Slices of constant ``c2`` are traced and
  their crossings found (:func:`slice_trace`, :func:`slicing_bitangents`).
- **The support function.** A point of the body is on the convex portion exactly when its
  tangent plane supports the body. For a fixed position δ the body's points are an ellipse
  ``ρ = cos ψ A(δ) + sin ψ B(δ)``, so the support function in the direction ``n`` is
  ``h(n) = max_δ |(n · A(δ), n · B(δ))|``, a one-dimensional maximum; the *support gap*
  ``h(n) - n · ρ`` vanishes on the lips and nowhere else (:func:`support_gap`,
  :func:`lip_boundaries`).

Lengths are in units of ``R (1 - e²)^(1/2)`` with Culp's ``R = (2 ℓ³/μ)^(1/2) dv``: the body
of that size depends on ``e`` alone. Angles are radians; δ, ψ, θ and ψ* follow the
conventions of :mod:`hodolib.busemann.metric_body` (ψ* = ψ + γ is measured from the local
horizontal, positive away from the centre, Culp's eq. (52)).

In these conventions the lips of the half ``0 < δ < π`` (``y > 0``) of the upper body
(``z > 0``) lie at ``-γ < ψ < 0``: between the local horizontal and the velocity.
"""

import functools
from typing import NamedTuple

import numpy as np

from hodolib.busemann import metric_body
from hodolib.twobody import conics
from hodolib.twobody.validation import eccentricity, finite, in_range

__all__ = [
    "GAP_TOLERANCE",
    "Bitangents",
    "LipBoundaries",
    "NecessaryConditionBounds",
    "bottom_parameters",
    "lip_boundaries",
    "mirror_parameters",
    "mirror_xz",
    "necessary_condition_bounds",
    "rotate_about_y",
    "satisfies_necessary_condition",
    "slice_trace",
    "slicing_bitangents",
    "support_function",
    "support_gap",
    "tangent_plane_coordinates",
    "unit_body",
]

#: Support gap (units of R (1 - e²)^(1/2)) above which a point is off the convex portion:
#: a few hundred ulps of the body's size, well above the rounding of n · ρ (~1e-16) and
#: of the refined maxima (~1e-15).
GAP_TOLERANCE = 1e-12

_SEARCH = 360  # δ' samples of the support search; each local maximum is then refined


def _unit_dv(e):
    # dv for which R (1 - e²)^(1/2) = 1 with ℓ = μ = 1 (R = 2^(1/2) dv).
    return 1.0 / np.sqrt(2.0 * (1.0 - e * e))


def unit_body(e, delta, psi):
    """Point and outer unit normal of the metric body of size ``R (1 - e²)^(1/2) = 1``.

    The point is Culp's eq. (23), ``ρ / (R (1 - e²)^(1/2))``
    (:func:`hodolib.busemann.metric_body.metric_body_surface`); the normal is eq. (22)
    (:func:`hodolib.busemann.metric_body.metric_body_normal`) normalised and turned so that
    ``n · ρ > 0``. Since ``ρ(ψ + π, δ) = -ρ(ψ, δ)``, ``n · ρ(·, δ)`` on the ellipse of
    position δ is then largest at ψ: the normal points out of that ellipse.

    Parameters
    ----------
    e : array_like
        Eccentricity, in [0, 1).
    delta, psi : array_like
        Position δ and impulse direction ψ, radians.

    Returns
    -------
    rho, n : ndarray, shape (..., 3)
        ``n`` is NaN where the normal vanishes (ψ = 0 or π at an apse, or everywhere on a
        circular orbit).

    Examples
    --------
    A normal impulse on a circular orbit: the point is at distance 1/2 from the axis and
    the normal is horizontal:

    >>> rho, n = unit_body(0.0, 0.0, np.pi / 2)
    >>> rho.round(12) + 0.0, n.round(12) + 0.0
    (array([ 0. , -0.5,  0. ]), array([ 0., -1.,  0.]))
    """
    return _unit_body(eccentricity(e, "ellipse"), finite("delta", delta), finite("psi", psi))


def _unit_body(e, delta, psi):
    """:func:`unit_body` for checked input.

    The point and normal of :func:`hodolib.busemann.metric_body.metric_body_surface` and
    :func:`~hodolib.busemann.metric_body.metric_body_normal` for the body of size 1 (ℓ = μ = 1,
    ``R (1 - e²)^(1/2) = 1``, so the scale of the semi-axes is 1), written out in the frame
    u = (cos δ, sin δ, 0), w = (sin δ, -cos δ, 0), k = (0, 0, 1): with
    ``∂ρ/∂ψ = A1 (u + k) + B1 w`` and ``∂ρ/∂δ = (A2 + C2) u + A2 k + B2 w`` the products
    u × w = -k, w × k = -u, k × u = -w give
    ``n = (A1 B2 - A2 B1) u - A1 C2 w + (B1 (A2 + C2) - A1 B2) k``. This is the inner loop
    of every slice trace and support test: no stacked frames, no general cross product.
    """
    e, delta, psi = np.broadcast_arrays(e, delta, psi)
    c, s = np.cos(delta), np.sin(delta)
    cp, sp = np.cos(psi), np.sin(psi)
    one_m = 1.0 - e * c
    z = np.sqrt(1.0 + e * e - 2.0 * e * c)
    a, b = 1.0 / z, z / (2.0 * one_m)
    da = -e * s / z**3
    db = 0.5 * e * s * (one_m / z - z) / one_m**2
    a1, b1 = -a * sp, b * cp
    a2, b2, c2 = da * cp, db * sp - a * cp, b * sp
    nu, nw, nk = a1 * b2 - a2 * b1, -a1 * c2, b1 * (a2 + c2) - a1 * b2
    xi, eta = a * cp, b * sp
    rho = np.stack([xi * c + eta * s, xi * s - eta * c, xi], axis=-1)
    n = np.stack([nu * c + nw * s, nu * s - nw * c, nk], axis=-1)
    size = np.linalg.norm(n, axis=-1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        n = np.where(size > 1e-13, n / size, np.nan)
    n = n * np.where(np.sum(n * rho, axis=-1, keepdims=True) < 0.0, -1.0, 1.0)
    return rho, n


def tangent_plane_coordinates(e, delta, psi):
    """Culp's tangent-plane coordinates ``c = n / (ρ · n)``, eq. (28).

    The tangent plane at ρ(ψ, δ) is ``c1 x + c2 y + c3 z = 1`` (eq. (27)); ``c1, c2, c3``
    are the reciprocals of its intercepts ``x0, y0, z0`` with the axes.

    Parameters
    ----------
    e : array_like
        Eccentricity, in [0, 1).
    delta, psi : array_like
        Position δ and direction ψ, radians.

    Returns
    -------
    ndarray, shape (..., 3)
        In units of ``1 / (R (1 - e²)^(1/2))``.

    Examples
    --------
    On a circular orbit the tangent plane of a normal impulse is the vertical plane
    ``y = -1/2`` (the body's mantle):

    >>> tangent_plane_coordinates(0.0, 0.0, np.pi / 2).round(12) + 0.0
    array([ 0., -2.,  0.])
    """
    return _tangent_plane(eccentricity(e, "ellipse"), finite("delta", delta), finite("psi", psi))


def _tangent_plane(e, delta, psi):
    """:func:`tangent_plane_coordinates` for checked input."""
    rho, n = _unit_body(e, delta, psi)
    with np.errstate(invalid="ignore", divide="ignore"):
        return n / np.sum(n * rho, axis=-1, keepdims=True)


def mirror_xz(points):
    """Culp's mapping (29), ``(x, y, z) -> (x, -y, z)``: the body's symmetry in the xz plane.

    Examples
    --------
    >>> mirror_xz([1.0, 2.0, 3.0])
    array([ 1., -2.,  3.])
    """
    return finite("points", points) * np.array([1.0, -1.0, 1.0])


def rotate_about_y(points):
    """Culp's mapping (30), ``(x, y, z) -> (-x, y, -z)``: top half to bottom half.

    Examples
    --------
    >>> rotate_about_y([1.0, 2.0, 3.0])
    array([-1.,  2., -3.])
    """
    return finite("points", points) * np.array([-1.0, 1.0, -1.0])


def mirror_parameters(delta, psi):
    """Parameters of the mirror image (29) of the body point (ψ, δ): Culp's eq. (31).

    Returns
    -------
    delta, psi : ndarray
        ``(-δ, -ψ)``.

    Examples
    --------
    >>> [float(x) for x in mirror_parameters(0.5, 0.2)]
    [-0.5, -0.2]
    """
    return -finite("delta", delta), -finite("psi", psi)


def bottom_parameters(delta, psi):
    """Parameters of the image (30) of the body point (ψ, δ) in the other half: eq. (32).

    Culp prints ``ψ' = 180° - ψ`` only; the image of (30) also needs ``δ' = -δ``
    (the rotation about y reverses the sense of y, hence of the position).

    Returns
    -------
    delta, psi : ndarray
        ``(-δ, π - ψ)``.

    Examples
    --------
    >>> d, p = bottom_parameters(0.5, 0.25)
    >>> float(d), round(float(p), 8)
    (-0.5, 2.89159265)
    """
    return -finite("delta", delta), np.pi - finite("psi", psi)


# --------------------------------------------------------------------------------------
# the support function


def _ellipse_axes(e, delta):
    dv = _unit_dv(e)
    return (
        metric_body._surface(e, 1.0, delta, 0.0, dv, 1.0),
        metric_body._surface(e, 1.0, delta, 0.5 * np.pi, dv, 1.0),
    )


def _ellipse_support(e, n, delta):
    """``max_ψ n · ρ(ψ, δ)`` and its ψ, for normals n (..., 3) and positions δ (...).

    The axes of the ellipse of position δ are ``A = a (cos δ, sin δ, 1)`` and
    ``B = b (sin δ, -cos δ, 0)`` (eqs. (20)-(21) at ψ = 0 and π/2), with the semi-axes
    ``a = 1/Z``, ``b = Z / (2 (1 - e cos δ))`` of the body of size 1 (eqs. (7), (11)):
    written out here, since this is the inner loop of every support search.
    """
    c, s = np.cos(delta), np.sin(delta)
    ec = e * c
    z = np.sqrt(1.0 + e * e - 2.0 * ec)
    nx, ny, nz = n[..., 0], n[..., 1], n[..., 2]
    na = (nx * c + ny * s + nz) / z
    nb = (nx * s - ny * c) * (z / (2.0 * (1.0 - ec)))
    return np.hypot(na, nb), np.arctan2(nb, na)


@functools.lru_cache(maxsize=4096)
def _search_grid(e):
    """δ' samples equally spaced in true anomaly, with the ellipse axes A, B there.

    Near periapsis dδ/dθ = (1 - e)/(1 + e): a grid uniform in δ would miss the narrow
    features of the body of an eccentric orbit there.
    """
    theta = np.linspace(0.0, 2.0 * np.pi, _SEARCH, endpoint=False)
    grid = np.mod(theta - 2.0 * conics.flight_path_angle(e, theta), 2.0 * np.pi)
    spacing = np.mod(0.5 * (np.roll(grid, -1) - np.roll(grid, 1)), np.pi)
    a, b = _ellipse_axes(e, grid)
    for arr in (grid, spacing, a, b):
        arr.flags.writeable = False
    return grid, spacing, a, b


def _search_grids(e):
    """:func:`_search_grid` for every entry of ``e``, stacked: shapes ``e.shape + (360, ...)``."""
    if np.ndim(e) == 0:
        return _search_grid(float(e))
    flat = [_search_grid(float(v)) for v in np.ravel(e)]
    return tuple(
        np.stack([g[k] for g in flat]).reshape(np.shape(e) + flat[0][k].shape) for k in range(4)
    )


def _support(e, n):
    """Support function h(n) of the unit body, its maximising δ' and ψ'.

    ``e`` is a float or an array that broadcasts with ``n.shape[:-1]``. The three largest
    local maxima of the δ' search are refined by parabolas on shrinking stencils, to the
    rounding level of h.
    """
    grid, spacing, a, b = _search_grids(e)
    # The search ranks the squares of the ellipse supports: the same order as the supports,
    # without a square root over the whole grid.
    if np.ndim(e) == 0:
        values, other = n @ a.T, n @ b.T
    else:
        values = np.einsum("...k,...jk->...j", n, a)
        other = np.einsum("...k,...jk->...j", n, b)
        grid, spacing = (np.broadcast_to(g, values.shape) for g in (grid, spacing))
        e = np.asarray(e)[..., None]  # against the three candidates of each normal
    values *= values
    other *= other
    values += other
    peak = values >= np.roll(values, 1, axis=-1)
    peak &= values >= np.roll(values, -1, axis=-1)
    ranked = np.where(peak, values, -np.inf)
    # The three largest peaks by three passes of argmax: a partition of a row that is
    # almost all -inf is an order of magnitude slower.
    top, picked = [], []
    for _ in range(3):
        k = np.argmax(ranked, axis=-1)[..., None]
        top.append(k)
        picked.append(np.take_along_axis(ranked, k, axis=-1))
        np.put_along_axis(ranked, k, -np.inf, axis=-1)
    top = np.concatenate(top, axis=-1)
    alive = np.isfinite(np.concatenate(picked, axis=-1))
    x = np.take_along_axis(grid, top, axis=-1) if grid.ndim > 1 else grid[top]
    h = np.take_along_axis(spacing, top, axis=-1) if spacing.ndim > 1 else spacing[top]
    nn = n[..., None, :]
    for _ in range(5):
        fm, f0, fp = _ellipse_support(e, nn[None], np.stack([x - h, x, x + h]))[0]
        curv = fm - 2.0 * f0 + fp
        with np.errstate(invalid="ignore", divide="ignore"):
            shift = np.where(curv < 0.0, 0.5 * h * (fm - fp) / curv, 0.0)
        x = x + np.clip(shift, -h, h)
        h = h / 8.0
    f, psi = _ellipse_support(e, nn, x)
    f = np.where(alive, f, -np.inf)
    k = np.argmax(f, axis=-1)[..., None]
    take = lambda arr: np.take_along_axis(arr, k, axis=-1)[..., 0]  # noqa: E731
    return take(f), np.mod(take(x), 2.0 * np.pi), take(psi)


def support_function(e, n):
    """The support function ``h(n) = max n · ρ`` of the body of size ``R (1 - e²)^(1/2) = 1``.

    The plane ``n · x = h(n)`` touches the body and has it all on one side: a point ``x``
    with ``n · x < h(n)`` for some ``n`` may lie inside the improved body, and ``h(n) - n · x``
    (for unit ``n``) bounds its depth below the surface from above. The maximum over ψ' is
    exact (an ellipse); over δ' it is a search uniform in true anomaly refined at its three
    largest local maxima to rounding level (as for :func:`support_gap`).

    Parameters
    ----------
    e : float
        Eccentricity, in [0, 1).
    n : array_like, shape (..., 3)
        Directions (unit vectors for a depth in units of the body).

    Returns
    -------
    h : ndarray
    delta, psi : ndarray
        Where the maximum is attained.

    Examples
    --------
    Straight up, the body of a circular orbit reaches z = 1 (the rims of its can: the
    forward tangential impulses, at every δ):

    >>> h, _, psi = support_function(0.0, [0.0, 0.0, 1.0])
    >>> round(float(h), 12), round(float(psi), 12) + 0.0
    (1.0, 0.0)
    """
    e = float(eccentricity(e, "ellipse"))
    n = finite("n", n)
    if n.ndim == 0 or n.shape[-1] != 3:
        raise ValueError(f"n must have shape (..., 3); got shape {n.shape}")
    h, d, p = _support(e, n)
    return h[()], d[()], p[()]


def support_gap(e, delta, psi):
    """Depth of the tangent plane at ρ(ψ, δ) below the body's support plane.

    ``h(n) - n · ρ`` with ``n`` the outer unit normal and
    ``h(n) = max_δ' max_ψ' n · ρ(ψ', δ')`` the support function of the body of size
    ``R (1 - e²)^(1/2) = 1``. Zero on the convex portion (the tangent plane supports the
    whole body), positive where some other part of the body rises above the tangent
    plane. The inner maximum over ψ' is exact (an ellipse); the outer one is a 1° search
    refined at its three largest local maxima to rounding level.

    Parameters
    ----------
    e : array_like
        Eccentricity, in [0, 1) (broadcast with δ and ψ).
    delta, psi : array_like
        Position δ and direction ψ, radians.

    Returns
    -------
    gap : ndarray
        In units of ``R (1 - e²)^(1/2)``; NaN where the normal vanishes.
    delta_max, psi_max : ndarray
        The point of the body that touches the support plane (the point itself on the
        convex portion).

    Examples
    --------
    The tangential impulse at δ = 60° of an e = 0.5 orbit lies in a concave portion, the
    impulse 17° below it on the lip:

    >>> gap, _, _ = support_gap(0.5, np.radians(60.0), np.radians([0.0, -17.0]))
    >>> bool(gap[0] > 1.0), bool(abs(gap[1]) < 1e-12)
    (True, True)
    """
    e = eccentricity(e, "ellipse")
    delta, psi = finite("delta", delta), finite("psi", psi)
    return _support_gap(e[()] if e.ndim == 0 else e, delta, psi)


def _support_gap(e, delta, psi):
    """:func:`support_gap` for checked input.

    ``e`` is a float or an array that broadcasts with ``delta`` and ``psi``; keep its
    shape small (one entry per row of a scan): every entry gets its own search grid.
    """
    delta, psi = np.broadcast_arrays(delta, psi)
    if np.ndim(e):
        shape = np.broadcast_shapes(np.shape(e), delta.shape)
        delta, psi = np.broadcast_to(delta, shape), np.broadcast_to(psi, shape)
    rho, n = _unit_body(e, delta, psi)
    bad = ~np.isfinite(n).all(axis=-1)
    n = np.where(bad[..., None], 0.0, n)
    h, dmax, pmax = _support(e, n)
    own = np.sum(n * rho, axis=-1)
    # The point itself is a point of the body: h >= n · ρ even where the search's
    # refinement lands a rounding error below it.
    mine = own >= h
    gap = np.where(mine, 0.0, h - own)
    dmax = np.where(mine, np.mod(delta, 2.0 * np.pi), dmax)
    pmax = np.where(mine, psi, pmax)
    return np.where(bad, np.nan, gap)[()], dmax[()], pmax[()]


class LipBoundaries(NamedTuple):
    """Edges of the lip of the upper body at positions ``0 <= δ <= π``.

    Each edge is the endpoint of a bitangent; ``*_partner`` give its other endpoint.
    The *top* edge borders the top developable surface (larger ψ*), the *mantle* edge the
    side surface (smaller ψ*). Mantle partners lie on the lower body (cos ψ < 0).
    """

    delta: np.ndarray
    psi_top: np.ndarray
    psi_mantle: np.ndarray
    top_partner_delta: np.ndarray
    top_partner_psi: np.ndarray
    mantle_partner_delta: np.ndarray
    mantle_partner_psi: np.ndarray


def _off_lip(e, delta, psi):
    gap, d, p = _support_gap(e, delta, psi)
    return gap > GAP_TOLERANCE, d, p


def _lip_scan(e, delta, psi):
    # e and delta per row, psi (rows, n_scan)
    ee = e if np.ndim(e) == 0 else e[:, None]
    off, _, _ = _off_lip(ee, np.broadcast_to(delta[:, None], psi.shape), psi)
    return ~off


def lip_boundaries(e, delta, *, n_scan=32, iterations=36):
    """The edges of the convex portion of the metric body, by the support function.

    At each position δ the lip is an interval of ψ inside ``(-γ, 0)``; it is found by a
    scan of ``n_scan`` directions over ``(-1.5 γ, 0.5 γ)`` and its two ends are bisected
    on the support-gap test of :func:`support_gap` (gap > :data:`GAP_TOLERANCE`) to
    ``2γ 2^-iterations`` (about 1e-11 rad at the default). At the apses and on a circular
    orbit (γ = 0) the lip is the tangential impulse ψ = 0 alone.

    Parameters
    ----------
    e : array_like
        Eccentricity, in [0, 1), one or one per position.
    delta : array_like
        Positions δ in [0, π], radians (the other half follows from eq. (31)).
    n_scan, iterations : int, optional
        Resolution of the seed scan and number of bisections.

    Returns
    -------
    LipBoundaries

    Raises
    ------
    ValueError
        For ``e`` outside [0, 1) or δ outside [0, π]; RuntimeError if a lip is not a
        single interval of the scan (never met for 0 <= e <= 0.95).

    Notes
    -----
    Above e ≈ 0.92 the lip breaks: at some positions no direction is on the convex portion
    and both edges are NaN there.

    Examples
    --------
    >>> lip = lip_boundaries(0.5, np.radians([0.0, 60.0]))
    >>> np.degrees(lip.psi_mantle).round(4), np.degrees(lip.psi_top).round(4)
    (array([  0.    , -20.4671]), array([  0.   , -15.811]))
    >>> lip_boundaries(1.2, 0.5)
    Traceback (most recent call last):
    ...
    ValueError: e must lie in [0, 1) for an ellipse; got 1.2
    """
    e = eccentricity(e, "ellipse")
    delta = np.atleast_1d(in_range("delta", delta, 0.0, np.pi)).astype(float)
    if e.ndim:
        e, delta = (np.atleast_1d(x) for x in np.broadcast_arrays(e, delta))
    return _lip_boundaries(e[()], delta, int(n_scan), int(iterations))


def _lip_boundaries(e, delta, n_scan, iterations):
    """:func:`lip_boundaries` for checked input: ``e`` a float or one per entry of ``delta``."""
    rows_e = np.broadcast_to(e, delta.shape)
    gamma = np.arctan2(rows_e * np.sin(delta), 1.0 - rows_e * np.cos(delta))
    regular = gamma > 1e-9
    out = [np.zeros_like(delta) for _ in range(4)]
    partners = [np.full_like(delta, np.nan) for _ in range(4)]
    if regular.any():
        d, g = delta[regular], gamma[regular]
        # one eccentricity stays a float (one search grid for all rows)
        er = float(e) if np.ndim(e) == 0 else rows_e[regular]
        pick = (lambda mask: er) if np.ndim(er) == 0 else (lambda mask: er[mask])  # noqa: E731
        psi = g[:, None] * np.linspace(-1.5, 0.5, n_scan)[None, :]
        on = _lip_scan(er, d, psi)
        for _ in range(12):
            # A lip narrower than the scan step: zoom in around the smallest gap.
            missed = ~on.any(axis=1)
            if not missed.any():
                break
            shape = psi[missed].shape
            em = pick(missed)
            gap, _, _ = _support_gap(
                em if np.ndim(em) == 0 else em[:, None],
                np.broadcast_to(d[missed, None], shape),
                psi[missed],
            )
            centre = psi[missed][np.arange(missed.sum()), np.argmin(gap, axis=1)]
            half = 2.0 * (psi[missed, 1] - psi[missed, 0])
            psi[missed] = centre[:, None] + half[:, None] * np.linspace(-1.0, 1.0, n_scan)
            on[missed] = _lip_scan(pick(missed), d[missed], psi[missed])
        count = on.sum(axis=1)
        # No lip at all: twelve zooms, each by 16 around the smallest gap, found no direction
        # on the convex portion (the lip of a very eccentric orbit breaks up).
        absent = count == 0
        first = np.argmax(on, axis=1)
        last = n_scan - 1 - np.argmax(on[:, ::-1], axis=1)
        present = ~absent
        if (
            (last - first + 1 != count)[present].any()
            or (first == 0)[present].any()
            or (last == n_scan - 1)[present].any()
        ):
            bad = present & ((last - first + 1 != count) | (first == 0) | (last == n_scan - 1))
            raise RuntimeError(
                f"the lip of e = {float(np.broadcast_to(er, d.shape)[bad][0])} is not a single "
                "interval of the scan"
            )
        rows = np.arange(d.size)
        lo_out, lo_in = psi[rows, first - 1], psi[rows, first]
        hi_in, hi_out = psi[rows, last], psi[rows, last + 1 - (last == n_scan - 1)]
        both = er if np.ndim(er) == 0 else np.concatenate([er, er])
        for _ in range(iterations):
            mid_lo, mid_hi = 0.5 * (lo_out + lo_in), 0.5 * (hi_in + hi_out)
            o, _, _ = _off_lip(both, np.concatenate([d, d]), np.concatenate([mid_lo, mid_hi]))
            lo_out, lo_in = (
                np.where(o[: d.size], mid_lo, lo_out),
                np.where(o[: d.size], lo_in, mid_lo),
            )
            hi_out, hi_in = (
                np.where(o[d.size :], mid_hi, hi_out),
                np.where(o[d.size :], hi_in, mid_hi),
            )
        _, dm, pm = _off_lip(er, d, lo_out)
        _, dt, pt = _off_lip(er, d, hi_out)
        found = [0.5 * (hi_in + hi_out), 0.5 * (lo_in + lo_out), dt, pt, dm, pm]
        found = [np.where(absent, np.nan, x) for x in found]
        out[0][regular], out[1][regular] = found[0], found[1]
        partners[0][regular], partners[1][regular] = found[2], found[3]
        partners[2][regular], partners[3][regular] = found[4], found[5]
    return LipBoundaries(delta, out[0], out[1], *partners)


class NecessaryConditionBounds(NamedTuple):
    """The region satisfying the necessary condition at (e, θ): ψ* between two bounds.

    ``psi_star_mantle <= ψ* <= psi_star_top`` for impulses that raise the energy (upper
    body); the reversed impulses ψ* ± π (lower body) satisfy it too. The partners are the
    true anomalies of the other endpoints of the bitangents, the mantle partner mapped to
    the upper body by eq. (32) (Culp's Figures 19 and 20). Radians.
    """

    psi_star_mantle: np.ndarray
    psi_star_top: np.ndarray
    theta_top_partner: np.ndarray
    theta_mantle_partner: np.ndarray


def necessary_condition_bounds(e, theta):
    """Bounds on the impulse direction ψ* that satisfy Culp's necessary condition.

    Culp's region of Figure 16 in (ψ*, θ, e): at true anomaly θ an impulse of direction
    ψ* = ψ + γ (eq. (52)) can be optimal only if its point on the metric body lies on a
    lip (:func:`lip_boundaries`). The region has the polar symmetry
    ``(ψ*, θ) -> (-ψ*, -θ)`` of eq. (31).

    Parameters
    ----------
    e : array_like
        Eccentricity, in [0, 1).
    theta : array_like
        True anomaly, radians (any finite value).

    Returns
    -------
    NecessaryConditionBounds
        Arrays of the broadcast shape of ``e`` and ``theta``; partners are NaN at the
        apses and on circular orbits, where both bounds are 0 (the Hohmann group).

    Examples
    --------
    >>> b = necessary_condition_bounds(0.5, np.radians([0.0, 90.0, -90.0]))
    >>> np.degrees(b.psi_star_mantle).round(3), np.degrees(b.psi_star_top).round(3)
    (array([  0.   ,  10.02 , -13.389]), array([  0.   ,  13.389, -10.02 ]))
    >>> necessary_condition_bounds(-0.1, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: e must lie in [0, 1) for an ellipse; got -0.1
    """
    return _bounds(eccentricity(e, "ellipse"), finite("theta", theta))


def _bounds(e, theta):
    """:func:`necessary_condition_bounds` for checked input."""
    e, theta = np.broadcast_arrays(e, theta)
    if e.size == 0:
        return NecessaryConditionBounds(*(np.empty(e.shape) for _ in range(4)))
    wrapped = np.angle(np.exp(1j * theta))
    sign = np.where(wrapped < 0.0, -1.0, 1.0)
    upper = np.abs(wrapped)
    # One lip computation for each distinct (e, |θ|): the rows of lip_boundaries are
    # independent of each other.
    pairs, inverse = np.unique(
        np.stack([e.ravel(), upper.ravel()], axis=-1), axis=0, return_inverse=True
    )
    inverse = inverse.ravel()
    ee, th = pairs[:, 0], pairs[:, 1]
    gamma = conics.flight_path_angle(ee, th)
    delta = np.clip(th - 2.0 * gamma, 0.0, np.pi)  # δ = θ - 2γ
    lip = _grouped_lips(ee, delta)
    result = [
        lip.psi_mantle + gamma,
        lip.psi_top + gamma,
        _true_anomaly(ee, lip.top_partner_delta),
        _true_anomaly(ee, -lip.mantle_partner_delta),
    ]
    result = [r[inverse].reshape(e.shape) for r in result]
    lo = np.where(sign > 0, result[0], -result[1])
    hi = np.where(sign > 0, result[1], -result[0])
    return NecessaryConditionBounds(lo[()], hi[()], (sign * result[2])[()], (sign * result[3])[()])


def _grouped_lips(e, delta):
    """:func:`_lip_boundaries` of rows with their own eccentricities.

    An eccentricity shared by many rows is one call with one search grid; the rows of
    eccentricities of their own (the samples of an arc) go together, a grid each.
    """
    values, inverse, counts = np.unique(e, return_inverse=True, return_counts=True)
    inverse = inverse.ravel()
    shared = counts[inverse] > 8
    fields = [np.empty(delta.shape) for _ in LipBoundaries._fields]
    groups = [(float(v), inverse == k) for k, v in enumerate(values) if counts[k] > 8]
    if (~shared).any():
        rest = e[~shared]
        groups.append((float(rest[0]) if np.all(rest == rest[0]) else rest, ~shared))
    for value, rows in groups:
        lip = _lip_boundaries(value, delta[rows], 32, 36)
        for field, part in zip(fields, lip, strict=True):
            field[rows] = part
    return LipBoundaries(*fields)


def _true_anomaly(e, delta):
    finite_delta = np.where(np.isfinite(delta), delta, 0.0)
    theta = metric_body._position(e, 1.0, np.mod(finite_delta, 2.0 * np.pi))[1]
    return np.where(np.isfinite(delta), np.mod(theta, 2.0 * np.pi), np.nan)


def satisfies_necessary_condition(e, theta, psi_star):
    """Whether an infinitesimal impulse (ψ*, θ) on an orbit of eccentricity e may be optimal.

    True when its point lies on the convex portion of the metric body: ψ* within the
    bounds of :func:`necessary_condition_bounds` (energy-raising impulses), or the
    reversed direction ψ* ± π within them (energy-lowering impulses, the lower body).
    The point is tested directly by the test that defines those bounds, its support gap
    (:func:`support_gap` at most :data:`GAP_TOLERANCE`), rather than against the bisected
    edges: the answer is the same except within the bisection's 1e-11 rad of an edge.

    Parameters
    ----------
    e : array_like
        Eccentricity, in [0, 1).
    theta : array_like
        True anomaly, radians.
    psi_star : array_like
        Direction from the local horizontal, radians in [-π, π].

    Returns
    -------
    ndarray of bool

    Examples
    --------
    At periapsis only the tangential impulses qualify (the Hohmann group); at θ = 90° of
    an e = 0.5 orbit an impulse 12° above the horizontal does, and so does its reverse,
    but one along the velocity (ψ* = γ = 26.6°) does not:

    >>> satisfies_necessary_condition(0.5, 0.0, np.radians([0.0, 180.0, 1.0]))
    array([ True,  True, False])
    >>> satisfies_necessary_condition(0.5, np.pi / 2, np.radians([12.0, 26.6, -168.0]))
    array([ True, False,  True])
    >>> satisfies_necessary_condition(0.5, 0.0, 4.0)
    Traceback (most recent call last):
    ...
    ValueError: psi_star must lie in [-3.14159, 3.14159]; got 4.0
    """
    psi_star = in_range("psi_star", psi_star, -np.pi, np.pi)
    e, theta, psi_star = np.broadcast_arrays(
        eccentricity(e, "ellipse"), finite("theta", theta), psi_star
    )
    gamma = conics.flight_path_angle(e, theta)
    # Where the velocity is horizontal (apses, circular orbits) the lip is the tangential
    # impulse alone; the slack absorbs the rounding of ψ* ± π there.
    slack = 1e-12
    reversed_ = np.angle(np.exp(1j * (psi_star + np.pi)))
    inside = (np.abs(psi_star) <= slack) | (np.abs(reversed_) <= slack)
    regular = np.abs(gamma) > 1e-9
    if regular.any():
        # Elsewhere the test of the lip edges themselves, at the point: its support gap
        # (the body is centrally symmetric, ρ(ψ + π) = -ρ(ψ), so one test covers the
        # reversed impulse on the lower body too).
        delta = (theta - 2.0 * gamma)[regular]
        psi = (psi_star - gamma)[regular]
        er = e[regular]
        on = np.empty(er.shape, dtype=bool)
        values, inverse, counts = np.unique(er, return_inverse=True, return_counts=True)
        inverse = inverse.ravel()
        shared = counts[inverse] > 8
        for k in np.flatnonzero(counts > 8):
            rows = inverse == k
            on[rows] = ~_off_lip(float(values[k]), delta[rows], psi[rows])[0]
        if (~shared).any():
            on[~shared] = ~_off_lip(er[~shared], delta[~shared], psi[~shared])[0]
        inside[regular] = on
    return inside[()]


# --------------------------------------------------------------------------------------
# Culp's slicing method (II.e)


def _c2_residual(e, delta, psi, level):
    return _tangent_plane(e, delta, psi)[..., 1] - level


def slice_trace(e, c2, delta, *, n_psi=721, iterations=60):
    """Culp's steps 3-4: the trace of the tangent-plane surface in the plane ``c2 = C``.

    For each position δ every direction ψ in ``(-π/2, 0)`` (the quarter of the upper
    body with ``0 <= δ <= π``) with ``c2(ψ, δ) = C`` is found: sign changes on a grid of
    ``n_psi`` directions, each bisected ``iterations`` times (to about 1e-16 rad, where
    Culp iterated to ±1e-7 in c2). Sign changes across a pole of c2 (a tangent plane
    through the origin) are rejected.

    Parameters
    ----------
    e : float
        Eccentricity, in (0, 1).
    c2 : float
        The slicing level, units of ``1 / (R (1 - e²)^(1/2))``.
    delta : array_like
        Positions, radians in [0, π].

    Returns
    -------
    psi : ndarray, shape (n_delta, k)
        The roots at each δ in increasing order, NaN-padded to the largest count k.
    c : ndarray, shape (n_delta, k, 3)
        Their tangent-plane coordinates (``c[..., 1] == C`` to rounding).

    Examples
    --------
    >>> psi, c = slice_trace(0.5, 1.0, np.radians([60.0]))
    >>> np.degrees(psi).round(6), abs(c[..., 1] - 1.0).max() < 1e-9
    (array([[-87.388832, -20.959262]]), np.True_)
    """
    e = float(eccentricity(e, "noncircular ellipse"))
    level = float(finite("c2", c2))
    delta = np.atleast_1d(in_range("delta", delta, 0.0, np.pi)).astype(float)
    grid = np.linspace(-0.5 * np.pi, 0.0, n_psi)[1:-1]
    values = _c2_residual(e, delta[:, None], grid[None, :], level)
    change = np.sign(values[:, :-1]) * np.sign(values[:, 1:]) < 0
    rows, cols = np.nonzero(change)
    lo, hi = grid[cols], grid[cols + 1]
    f_lo = values[rows, cols]
    d = delta[rows]
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        f_mid = _c2_residual(e, d, mid, level)
        same = np.sign(f_mid) == np.sign(f_lo)
        lo, f_lo = np.where(same, mid, lo), np.where(same, f_mid, f_lo)
        hi = np.where(same, hi, mid)
    root = 0.5 * (lo + hi)
    good = np.abs(_c2_residual(e, d, root, level)) < 1e-8 * max(1.0, abs(level))
    rows, root = rows[good], root[good]
    counts = np.bincount(rows, minlength=delta.size)
    k = max(int(counts.max()), 1) if counts.size else 1
    slot = np.arange(rows.size) - np.concatenate([[0], np.cumsum(counts)[:-1]])[rows]
    psi = np.full((delta.size, k), np.nan)
    psi[rows, slot] = root
    c = tangent_plane_coordinates(e, delta[:, None], np.where(np.isnan(psi), -0.1, psi))
    c[np.isnan(psi)] = np.nan
    return psi, c


class Bitangents(NamedTuple):
    """Bitangent planes found by the slicing method at one level ``c2``.

    Endpoint 1 is ``(delta1, psi1)`` on the upper body; endpoint 2 is ``(delta2, psi2)``
    on the upper body for a *top* bitangent, and for a *mantle* bitangent the image by
    eqs. (30)/(32) of the lower-body endpoint, which is ``(-delta2, π - psi2)``.
    """

    kind: np.ndarray
    delta1: np.ndarray
    psi1: np.ndarray
    delta2: np.ndarray
    psi2: np.ndarray
    c: np.ndarray


def _segments(delta, psi, c, max_jump):
    """Polyline segments of the trace: roots at neighbouring δ joined by nearest ψ."""
    a, b = [], []
    for i in range(delta.size - 1):
        for k in np.flatnonzero(np.isfinite(psi[i])):
            gaps = np.abs(psi[i + 1] - psi[i, k])
            if np.isfinite(gaps).any() and np.nanmin(gaps) < max_jump:
                a.append((i, k))
                b.append((i + 1, int(np.nanargmin(gaps))))
    a, b = np.array(a, dtype=int).reshape(-1, 2), np.array(b, dtype=int).reshape(-1, 2)
    ends = lambda idx: (  # noqa: E731
        delta[idx[:, 0]],
        psi[idx[:, 0], idx[:, 1]],
        c[idx[:, 0], idx[:, 1]][:, [0, 2]],
    )
    return a, ends(a), ends(b)


def _crossings(p0, p1, q0, q1):
    """Parameters (t, u) in [0, 1) of crossing segments p0->p1, q0->q1 (pairwise)."""
    r = p1 - p0
    s = q1 - q0
    qp = q0[None, :, :] - p0[:, None, :]
    den = r[:, None, 0] * s[None, :, 1] - r[:, None, 1] * s[None, :, 0]
    with np.errstate(invalid="ignore", divide="ignore"):
        t = (qp[..., 0] * s[None, :, 1] - qp[..., 1] * s[None, :, 0]) / den
        u = (qp[..., 0] * r[:, None, 1] - qp[..., 1] * r[:, None, 0]) / den
    hit = (t >= 0) & (t < 1) & (u >= 0) & (u < 1)
    i, j = np.nonzero(hit)
    return i, j, t[i, j], u[i, j]


def _refine(e, level, sign, x, iterations=8):
    """Newton on (δ1, ψ1, δ2, ψ2): both on the slice, c1 and c3 equal up to ``sign``."""

    def residual(z):
        c1 = _tangent_plane(e, z[:, 0], z[:, 1])
        c2 = _tangent_plane(e, z[:, 2], z[:, 3])
        return np.stack(
            [
                c1[:, 1] - level,
                c2[:, 1] - level,
                c1[:, 0] - sign * c2[:, 0],
                c1[:, 2] - sign * c2[:, 2],
            ],
            axis=-1,
        )

    step = 1e-7
    for _ in range(iterations):
        f = residual(x)
        jac = np.empty(x.shape + (4,))
        for k in range(4):
            dz = np.zeros(4)
            dz[k] = step
            jac[:, :, k] = (residual(x + dz) - residual(x - dz)) / (2 * step)
        x = x - np.linalg.solve(jac, f[..., None])[..., 0]
    return x, np.abs(residual(x)).max(axis=-1)


def slicing_bitangents(e, c2, delta=None, *, refinements=8):
    """Culp's steps 4-7: the bitangent planes in the slice ``c2 = C``.

    The trace of :func:`slice_trace` is joined into polylines; their self-crossings are
    the top bitangents (both endpoints on the upper body), the crossings with the trace
    mapped by (30), ``(c1, c3) -> (-c1, -c3)``, the mantle bitangents. Each crossing of
    the straight-line interpolation (step 5) is refined (step 6) by Newton's method on
    the four equations "both points on the slice, same c1 and c3" to rounding level.

    Parameters
    ----------
    e : float
        Eccentricity, in (0, 1).
    c2 : float
        The level, units of ``1 / (R (1 - e²)^(1/2))``.
    delta : array_like, optional
        The positions of the trace, radians in [0, π]; default every 0.25°, Culp's finest
        step.
    refinements : int, optional
        Newton steps of step 6; with 0 the crossings of the interpolated polylines
        (step 5 alone) are returned.

    Returns
    -------
    Bitangents
        With four or more refinements, crossings whose refinement does not converge
        (residual > 1e-10) are dropped.

    Examples
    --------
    At e = 0.5 the level c2 = 0.1 cuts one top bitangent and the mantle bitangent with
    its image by (30):

    >>> b = slicing_bitangents(0.5, 0.1)
    >>> b.kind.tolist()
    ['top', 'mantle', 'mantle']
    >>> np.degrees([b.delta1[0], b.psi1[0], b.delta2[0], b.psi2[0]]).round(4)
    array([ 14.1807,  -6.3484, 117.0384, -11.7946])
    """
    e = float(eccentricity(e, "noncircular ellipse"))
    level = float(finite("c2", c2))
    if delta is None:
        delta = np.radians(np.arange(0.0, 180.0 + 1e-9, 0.25))
    delta = np.atleast_1d(in_range("delta", delta, 0.0, np.pi)).astype(float)
    psi, c = slice_trace(e, level, delta)
    step = np.max(np.diff(delta)) if delta.size > 1 else 1.0
    idx, p, q = _segments(delta, psi, c, max_jump=10.0 * step)
    found = []
    for kind, sign in (("top", 1.0), ("mantle", -1.0)):
        i, j, t, u = _crossings(p[2], q[2], sign * p[2], sign * q[2])
        if kind == "top":
            # a segment does not cross itself or its neighbours
            keep = (i < j) & (np.abs(idx[i, 0] - idx[j, 0]) > 1)
            i, j, t, u = i[keep], j[keep], t[keep], u[keep]
        x = np.stack(
            [
                p[0][i] + t * (q[0][i] - p[0][i]),
                p[1][i] + t * (q[1][i] - p[1][i]),
                p[0][j] + u * (q[0][j] - p[0][j]),
                p[1][j] + u * (q[1][j] - p[1][j]),
            ],
            axis=-1,
        )
        if refinements and x.size:
            x, res = _refine(e, level, sign, x, refinements)
            # a crossing of the polylines that is no crossing of the trace itself
            x = x[res < (1e-10 if refinements >= 4 else np.inf)]
        found.append((np.full(len(x), kind), x))
    kind = np.concatenate([k for k, _ in found])
    x = np.concatenate([v.reshape(-1, 4) for _, v in found])
    cc = tangent_plane_coordinates(e, x[:, 0], x[:, 1]) if x.size else np.empty((0, 3))
    return Bitangents(kind, x[:, 0], x[:, 1], x[:, 2], x[:, 3], cc)
