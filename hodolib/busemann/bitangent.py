"""Bitangents of the metric body: the cheapest split of an impulse into two.

Where an impulse's point ``p`` of the metric body (:mod:`hodolib.busemann.metric_body`)
lies in a concave portion, two impulses do its work for less (Culp 1966, II.a): the ray
from E through ``p`` leaves the improved body (the convex hull) through a bitangent, a
segment ``q1 q2`` between two points of the body tangent to it at both, and

``s p = λ q1 + (1 - λ) q2``,  ``0 < λ < 1``,  ``s`` as large as possible:

the impulses ``λ dv / s`` at ``q1`` and ``(1 - λ) dv / s`` at ``q2`` reach ``p`` for the
characteristic velocity ``dv / s``.

:func:`bitangent_through` finds it in three steps. The facet of a sampled hull that the
ray crosses (:func:`ray_exit`) gives a start; SLSQP maximises ``s`` over the continuous
body from there; Newton's method then solves the stationarity conditions of that problem
to rounding level, so that the answer does not depend on the optimiser's path (which varies
with the CPU and the BLAS). :func:`certify_bitangent` tests the result with closed forms
alone: tangency at both ends from the exact surface normal, the point equation, both ends
on the true hull (the support function of
:func:`hodolib.busemann.necessary_condition.support_gap`), and the sampled hull inside it.
"""

from typing import NamedTuple

import numpy as np
from scipy.optimize import minimize

from hodolib.busemann import metric_body
from hodolib.busemann import necessary_condition as nc
from hodolib.numerics.certificates import attainable_residual, chord_normal_cosine
from hodolib.twobody.validation import eccentricity, positive, vectors

__all__ = [
    "Bitangent",
    "BitangentCertificate",
    "bitangent_conditions",
    "bitangent_through",
    "certify_bitangent",
    "ray_exit",
]

# Central-difference step of the Newton Jacobian: eps^(1/3) balances its truncation and
# rounding (both ~1e-11 relative), far below what slows Newton's convergence.
_JACOBIAN_STEP = 6e-6
_NEWTON_STEPS = 8


def ray_exit(body, points):
    """The facet of a sampled improved body through which the ray from E leaves, and where.

    For the facet planes ``n_j · x + d_j = 0`` (outer normals, ``d_j < 0`` since E is
    inside) the ray ``s u`` crosses plane ``j`` at ``s = -d_j / (n_j · u)``; it leaves the
    convex hull through the facet with the smallest positive crossing, the largest *gauge*
    ``n_j · u / -d_j``.

    Parameters
    ----------
    body : MetricBodyHull
        From :func:`hodolib.busemann.metric_body.convex_portion`.
    points : array_like, shape (..., 3)
        Directions of the rays (any length but zero).

    Returns
    -------
    facet : ndarray of int, shape (...)
        Row of ``body.hull.simplices`` and ``body.hull.equations``.
    scale : ndarray, shape (...)
        ``s`` with ``s u`` on the surface of the sampled hull: the cost ``1 / s`` (per unit
        of ``|u|``) of the cheapest combination of the sampled impulses that moves E along
        ``u``.

    Examples
    --------
    The improved body of a circular orbit (radius 1, ℓ = 2) is a can of height ±4 and
    radius 4 for dv = 1: straight up, the ray leaves through the lid at 4; sideways,
    between two of the 36 sampled rim points, through the mantle at 4 cos 5°:

    >>> body = metric_body.convex_portion(0.0, 2.0, delta=36, psi=36)
    >>> side = [np.cos(np.radians(5.0)), np.sin(np.radians(5.0)), 0.0]
    >>> _, s = ray_exit(body, [[0.0, 0.0, 1.0], side])
    >>> s.round(6)
    array([4.      , 3.984779])
    """
    points = vectors("points", points, dims=(3,))
    if np.any(np.linalg.norm(points, axis=-1) == 0.0):
        raise ValueError("points must not vanish: a ray needs a direction")
    return _ray_exit(body, points)


def _ray_exit(body, points):
    planes = body.hull.equations
    gauge = points @ planes[:, :3].T / -planes[:, 3]
    facet = np.argmax(gauge, axis=-1)
    return facet[()], (1.0 / np.take_along_axis(gauge, facet[..., None], axis=-1)[..., 0])[()]


def bitangent_conditions(e, ell, point, x):
    """Stationarity conditions of ``max s`` subject to ``s p = λ q1 + (1 - λ) q2``.

    With the multiplier ``m`` the conditions are: ``m`` normal to the body at ``q1`` and at
    ``q2`` (``∂q/∂δ`` and ``∂q/∂ψ`` orthogonal to it), orthogonal to ``q1 - q2`` (from
    ``∂/∂λ``), and ``m · p = 1`` (from ``∂/∂s``), which fixes only its length. Eliminating
    ``m``: the unit normals ``n1``, ``n2`` are parallel and orthogonal to the chord ``c``.
    The six conditions on ``x = (δ1, ψ1, δ2, ψ2, λ, s)`` are

    ``(s p - λ q1 - (1 - λ) q2) / R = 0`` (three components, R Culp's size of the body),
    ``n1 · ĉ = 0``, ``n2 · ĉ = 0``, ``det(n1, n2, ĉ) = 0``

    (with both normals orthogonal to ĉ, the determinant is the sine of their angle).

    Parameters
    ----------
    e, ell : float
        The orbit (eccentricity in [0, 1), major axis > 0); ``mu = dv = 1``.
    point : array_like, shape (3,)
        ``p``, in the metric-body frame.
    x : array_like, shape (6,)
        ``(δ1, ψ1, δ2, ψ2, λ, s)``.

    Returns
    -------
    ndarray, shape (6,)

    Examples
    --------
    They vanish, to rounding, at the bitangent of :func:`bitangent_through`, and not a
    hundredth of a radian away from it:

    >>> body = metric_body.convex_portion(0.5, 2.0, delta=180, psi=180)
    >>> p = metric_body.metric_body_surface(0.5, 2.0, np.radians(60.0), np.pi / 2)
    >>> b = bitangent_through(0.5, 2.0, body, p)
    >>> x = [b.delta[0], b.psi[0], b.delta[1], b.psi[1], b.lam, b.s]
    >>> bool(np.abs(bitangent_conditions(0.5, 2.0, p, x)).max() < 1e-14)
    True
    >>> x[1] += 0.01
    >>> bool(np.abs(bitangent_conditions(0.5, 2.0, p, x)).max() > 1e-3)
    True
    """
    e = float(eccentricity(e, "ellipse"))
    ell = float(positive("ell", ell))
    point = vectors("point", point, dims=(3,))
    x = vectors("x", x, dims=(6,))
    return _conditions(e, ell, point, x, np.sqrt(2.0 * ell**3))


def _conditions(e, ell, point, x, size):
    d = np.stack([x[..., 0], x[..., 2]], axis=-1)
    p = np.stack([x[..., 1], x[..., 3]], axis=-1)
    lam, s = x[..., 4], x[..., 5]
    q = metric_body._surface(e, ell, d, p, 1.0, 1.0)
    n = metric_body._normal(e, ell, d, p, 1.0, 1.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        n = n / np.linalg.norm(n, axis=-1, keepdims=True)
        chord = q[..., 1, :] - q[..., 0, :]
        chord = chord / np.linalg.norm(chord, axis=-1, keepdims=True)
    mismatch = (
        s[..., None] * point - lam[..., None] * q[..., 0, :] - (1.0 - lam[..., None]) * q[..., 1, :]
    )
    sine = np.sum(np.cross(n[..., 0, :], n[..., 1, :]) * chord, axis=-1)
    tangency = np.sum(n * chord[..., None, :], axis=-1)
    return np.concatenate([mismatch / size, tangency, sine[..., None]], axis=-1)


def _jacobian(e, ell, point, x, size):
    steps = _JACOBIAN_STEP * np.eye(6)
    ahead = _conditions(e, ell, point, x + steps, size)
    behind = _conditions(e, ell, point, x - steps, size)
    return ((ahead - behind) / (2.0 * _JACOBIAN_STEP)).T


def _polish(e, ell, point, x, size):
    """Newton's method on the six conditions; the iterate with the smallest residual."""
    best, best_res = x, np.abs(_conditions(e, ell, point, x, size)).max()
    for _ in range(_NEWTON_STEPS):
        f = _conditions(e, ell, point, x, size)
        jac = _jacobian(e, ell, point, x, size)
        if not (np.isfinite(f).all() and np.isfinite(jac).all()):
            break
        try:
            x = x - np.linalg.solve(jac, f)
        except np.linalg.LinAlgError:
            break
        res = np.abs(_conditions(e, ell, point, x, size)).max()
        if not np.isfinite(res):
            break
        if res < best_res:
            best, best_res = x, res
    return best, best_res


class Bitangent(NamedTuple):
    """A bitangent of the metric body crossing the ray through ``p``."""

    #: Positions δ1, δ2 of the two ends, radians.
    delta: np.ndarray
    #: Impulse directions ψ1, ψ2 of the two ends, radians.
    psi: np.ndarray
    #: Weight λ of the first end -- ``s p = λ q1 + (1 - λ) q2``.
    lam: float
    #: The scale s -- the split reaches ``p`` for the characteristic velocity ``dv / s``.
    s: float
    #: The scale at which the ray leaves the sampled hull (``s >= s_hull``).
    s_hull: float
    #: The exit facet of the sampled hull.
    facet: int
    #: The ends ``q1``, ``q2``, shape (2, 3).
    ends: np.ndarray
    #: Largest residual of the six conditions of :func:`bitangent_conditions` (Newton's).
    residual: float
    #: Its attainable floor (:func:`hodolib.numerics.certificates.attainable_residual`).
    floor: float


def bitangent_through(e, ell, body, point):
    """The bitangent of the metric body crossing the ray from E through a concave point.

    Starts from the exit facet of the sampled hull (:func:`ray_exit`): two of its vertices
    lie on one lip and are merged into one start point, the third gives the other end.
    SLSQP then maximises ``s`` subject to ``s p = λ q1 + (1 - λ) q2`` over the continuous
    body (:func:`hodolib.busemann.metric_body.metric_body_surface`), and Newton's method
    polishes its answer on the stationarity conditions (:func:`bitangent_conditions`) to
    rounding level: SLSQP stops where its own tolerances are met, which depends on the
    path it took, and that on the CPU and BLAS.

    Parameters
    ----------
    e : float
        Eccentricity, in [0, 1).
    ell : float
        Major axis, > 0 (``mu = dv = 1``).
    body : MetricBodyHull
        The sampled improved body of the same orbit
        (:func:`hodolib.busemann.metric_body.convex_portion`, ``dv = mu = 1``).
    point : array_like, shape (3,)
        The point ``p``, in a concave portion of the body.

    Returns
    -------
    Bitangent
        Test it with :func:`certify_bitangent`.

    Examples
    --------
    A normal impulse at δ = 60° on e = 0.5 is split into a nearly retrograde impulse at
    δ = 125.4° and a nearly tangential forward one at δ = 346.9°, for 57% of its cost:

    >>> body = metric_body.convex_portion(0.5, 2.0, delta=180, psi=180)
    >>> p = metric_body.metric_body_surface(0.5, 2.0, np.radians(60.0), np.pi / 2)
    >>> b = bitangent_through(0.5, 2.0, body, p)
    >>> round(1 / b.s, 5), (np.degrees(b.delta) % 360).round(1)
    (0.56959, array([125.4, 346.9]))
    >>> bool(b.residual < 1e-2 * b.floor), bool(b.s >= b.s_hull)
    (True, True)
    """
    e = float(eccentricity(e, "ellipse"))
    ell = float(positive("ell", ell))
    point = vectors("point", point, dims=(3,))
    if point.ndim != 1:
        raise ValueError(f"point must have shape (3,); got shape {point.shape}")
    size = np.sqrt(2.0 * ell**3)
    facet, s0 = _ray_exit(body, point)
    i, j = np.divmod(body.hull.simplices[facet], body.psi.size)
    corners = body.points[i, j]
    weights = np.linalg.solve(corners.T, s0 * point)
    # the two nearest vertices of the facet lie on one lip: merge them into one start point
    gaps = np.linalg.norm(corners[:, None] - corners[None], axis=-1) + np.diag([np.inf] * 3)
    a, b = np.unravel_index(np.argmin(gaps), gaps.shape)
    c = 3 - a - b
    start = [body.delta[i[a]], body.psi[j[a]], body.delta[i[c]], body.psi[j[c]]]

    def mismatch(x):
        q1 = metric_body._surface(e, ell, x[0], x[1], 1.0, 1.0)
        q2 = metric_body._surface(e, ell, x[2], x[3], 1.0, 1.0)
        return x[5] * point - x[4] * q1 - (1 - x[4]) * q2

    result = minimize(
        lambda x: -x[5],
        [*start, weights[a] + weights[b], s0],
        constraints=[{"type": "eq", "fun": mismatch}],
        method="SLSQP",
        options={"ftol": 1e-15, "maxiter": 500},
    )
    x, residual = _polish(e, ell, point, np.asarray(result.x, dtype=float), size)
    floor = float(attainable_residual(_jacobian(e, ell, point, x, size), x))
    delta, psi = np.array([x[0], x[2]]), np.array([x[1], x[3]])
    ends = metric_body._surface(e, ell, delta, psi, 1.0, 1.0)
    return Bitangent(
        delta, psi, float(x[4]), float(x[5]), float(s0), int(facet), ends, float(residual), floor
    )


class BitangentCertificate(NamedTuple):
    """Tests of a bitangent from closed forms, each with the bound it is judged against.

    Every ``*_bound`` is an error estimate: the rounding floor of the polished solution
    (``floor``), or the sampling error of the sampled hull.
    """

    #: Cosines between the chord and the closed-form normals at both ends (0 when tangent).
    tangency: np.ndarray
    #: ``|s p - λ q1 - (1 - λ) q2| / R``.
    point_residual: float
    #: The attainable residual of the polished solution -- the bound of both above.
    floor: float
    #: Support gaps of the ends' tangent planes (units of R; 0 when the end is on the hull).
    support_gap: np.ndarray
    #: Their bound -- ``floor`` times the chord (the gap of an end is ``n · (q_other - q)``
    #: for an exact bitangent) plus the support search's rounding.
    support_bound: float
    #: ``s - s_hull`` (>= 0 -- the sampled hull lies inside the true one).
    hull_gap: float
    #: Its bound from the sampling -- the true ends lie at most ``M h²`` outside the hull of
    #: samples ``h`` apart (``M`` the body's second derivative at the ends), so
    #: ``s - s_hull <= M h² / (n̂ · p)`` over the exit facet's normal ``n̂``.
    hull_bound: float


def certify_bitangent(e, ell, body, point, bitangent):
    """Certify a bitangent from closed forms, independently of the solver's residuals.

    Parameters
    ----------
    e, ell, body, point
        As for :func:`bitangent_through`.
    bitangent : Bitangent
        What :func:`bitangent_through` returned.

    Returns
    -------
    BitangentCertificate

    Examples
    --------
    >>> body = metric_body.convex_portion(0.5, 2.0, delta=180, psi=180)
    >>> p = metric_body.metric_body_surface(0.5, 2.0, np.radians(60.0), np.pi / 2)
    >>> c = certify_bitangent(0.5, 2.0, body, p, bitangent_through(0.5, 2.0, body, p))
    >>> bool(c.tangency.max() < 1e-3 * c.floor), bool(c.support_gap.max() < c.support_bound)
    (True, True)
    >>> bool(0 <= c.hull_gap < c.hull_bound)
    True
    """
    e = float(eccentricity(e, "ellipse"))
    ell = float(positive("ell", ell))
    point = vectors("point", point, dims=(3,))
    size = np.sqrt(2.0 * ell**3)
    delta, psi = bitangent.delta, bitangent.psi
    ends = metric_body._surface(e, ell, delta, psi, 1.0, 1.0)
    normals = metric_body._normal(e, ell, delta, psi, 1.0, 1.0)
    tangency = chord_normal_cosine(ends[0], ends[1], normals)
    combination = bitangent.lam * ends[0] + (1.0 - bitangent.lam) * ends[1]
    point_residual = float(np.linalg.norm(bitangent.s * point - combination) / size)
    # The support gap is in units of R (1 - e²)^(1/2); here in units of R.
    unit = np.sqrt(1.0 - e * e)
    gap = nc._support_gap(e, np.mod(delta, 2.0 * np.pi), psi)[0] * unit
    chord = np.linalg.norm(ends[1] - ends[0]) / size
    support_bound = bitangent.floor * chord + nc.GAP_TOLERANCE * unit
    # Sampling error of the hull near the ends: a point of the surface lies at most
    # (M / 2) max |u - u_i|² <= M h² from the triangle of the samples u_i around its
    # parameters u (linear interpolation, cells h wide), M bounding the second derivative
    # of ρ(δ, ψ) in every direction: |A c² + 2 B c s + C s²| <= max(|A|, |C|) + |B|.
    # The derivatives by central differences: an estimate, with its own error ~1e-8.
    h = 1e-4

    def second(dd, dp):
        ahead = metric_body._surface(e, ell, delta + dd, psi + dp, 1.0, 1.0)
        behind = metric_body._surface(e, ell, delta - dd, psi - dp, 1.0, 1.0)
        return (ahead - 2.0 * ends + behind) / h**2

    d_dd, d_pp = second(h, 0.0), second(0.0, h)
    d_dp = (second(h, h) - second(h, -h)) / 4.0
    norm = lambda v: np.linalg.norm(v, axis=-1)  # noqa: E731
    curvature = np.max(np.maximum(norm(d_dd), norm(d_pp)) + norm(d_dp))
    step = max(np.max(np.diff(body.delta)), np.max(np.diff(body.psi)))
    # the ends lie at most M h² outside the sampled hull, so the ray's crossing of the
    # exit facet's plane (unit normal n̂) is at most M h² / (n̂ · p) short in s
    normal = body.hull.equations[bitangent.facet, :3]
    hull_bound = float(curvature * step**2 / (normal @ point))
    return BitangentCertificate(
        tangency,
        point_residual,
        bitangent.floor,
        gap,
        float(support_bound),
        float(bitangent.s - bitangent.s_hull),
        hull_bound,
    )
