"""Certificates: tests of a computed object that do not trust the method that found it.

An optimiser or a root finder reports its own residual, and that residual says only that
the method stopped. A certificate recomputes what the object must satisfy from closed forms
(a surface normal, the points of a body), so that a wrong answer fails it whatever path the
solver took on the machine at hand:

- :func:`chord_normal_cosine` -- tangency of a chord to a surface, from the surface normals
  at its ends;
- :func:`support_excess` -- whether a plane supports a set of points (convexity: a point is
  on the convex hull exactly when some plane through it supports the set);
- :func:`attainable_residual` -- the residual below which a root of a system of equations
  cannot be pushed in double precision, the error estimate against which a polished root's
  residual is judged.
"""

import numpy as np

from hodolib.twobody.validation import finite

__all__ = ["attainable_residual", "chord_normal_cosine", "support_excess"]

_EPS = np.finfo(float).eps


def _vectors(name, x, dim=None):
    """``x`` as a finite array of vectors along its last axis, of length ``dim`` if given."""
    arr = finite(name, x)
    if arr.ndim == 0 or arr.shape[-1] == 0 or (dim is not None and arr.shape[-1] != dim):
        want = f"(..., {dim})" if dim is not None else "(..., d) with d >= 1"
        raise ValueError(f"{name} must have shape {want}; got shape {arr.shape}")
    return arr


def chord_normal_cosine(a, b, normals):
    """Cosine of the angle between the chord from ``a`` to ``b`` and surface normals.

    ``|n · (b - a)| / (|n| |b - a|)``: zero when the chord lies in the tangent plane whose
    normal is ``n``, one when it is along the normal. A chord tangent to a surface at both
    of its ends (a *bitangent*) has zero cosine with the normals at both.

    Parameters
    ----------
    a, b : array_like, shape (..., d)
        The ends of the chords.
    normals : array_like, shape (..., d) or (..., k, d)
        Normals (any length, not zero), one or ``k`` per chord.

    Returns
    -------
    ndarray, shape (...) or (..., k)

    Raises
    ------
    ValueError
        If a chord or a normal has zero length.

    Examples
    --------
    The chord between two points of the unit circle at ±60° from the x axis is tangent to
    the line x = 1/2 through both (normal along x), and makes 60° with the radial normals:

    >>> a, b = [0.5, -np.sqrt(0.75)], [0.5, np.sqrt(0.75)]
    >>> float(chord_normal_cosine(a, b, [1.0, 0.0]))
    0.0
    >>> chord_normal_cosine(a, b, [a, b]).round(12)
    array([0.8660254, 0.8660254])
    >>> chord_normal_cosine(a, a, [1.0, 0.0])
    Traceback (most recent call last):
    ...
    ValueError: the chord b - a must not vanish; got length 0.0
    """
    a = _vectors("a", a)
    b = _vectors("b", b, a.shape[-1])
    normals = _vectors("normals", normals, a.shape[-1])
    chord = b - a
    length = np.linalg.norm(chord, axis=-1)
    if np.any(length == 0.0):
        raise ValueError(f"the chord b - a must not vanish; got length {float(length.min())!r}")
    size = np.linalg.norm(normals, axis=-1)
    if np.any(size == 0.0):
        raise ValueError("normals must not vanish; got a normal of length 0.0")
    if normals.ndim > chord.ndim:
        chord, length = chord[..., None, :], length[..., None]
    return np.abs(np.sum(normals * chord, axis=-1)) / (size * length)


def support_excess(normal, point, samples):
    """How far a set of points rises above the plane through a point, along its normal.

    ``max_j n̂ · (x_j - p)`` over the samples ``x_j``, with ``n̂`` the unit normal: zero or
    negative when the plane through ``p`` supports the set (every sample on the side
    opposite to ``n̂``). A point of a set lies on the surface of the set's convex hull
    exactly when a plane through it supports the set; the excess of its tangent plane over
    a dense sample is the certificate, and the positive part of the excess is how far the
    plane misses being a support plane.

    Parameters
    ----------
    normal : array_like, shape (..., d)
        Normal of the plane, pointing out of the set; any length but zero.
    point : array_like, shape (..., d)
        A point of the plane.
    samples : array_like, shape (m, d) or (..., m, d)
        The set.

    Returns
    -------
    ndarray, shape (...)

    Examples
    --------
    The tangent line of the unit circle at (1, 0) supports it; the line through (0.9, 0)
    with the same normal does not, and misses by 0.1:

    >>> t = np.linspace(0.0, 2.0 * np.pi, 721)
    >>> circle = np.stack([np.cos(t), np.sin(t)], axis=-1)
    >>> float(support_excess([1.0, 0.0], [1.0, 0.0], circle))
    0.0
    >>> round(float(support_excess([2.0, 0.0], [0.9, 0.0], circle)), 12)
    0.1
    """
    normal = _vectors("normal", normal)
    point = _vectors("point", point, normal.shape[-1])
    samples = _vectors("samples", samples, normal.shape[-1])
    size = np.linalg.norm(normal, axis=-1, keepdims=True)
    if np.any(size == 0.0):
        raise ValueError("normal must not vanish; got a normal of length 0.0")
    unit = normal / size
    height = np.einsum("...d,...md->...m", unit, samples) - np.sum(unit * point, axis=-1)[..., None]
    return height.max(axis=-1)


def attainable_residual(jacobian, x):
    """The residual of a root of ``F(x) = 0`` correct to the accuracy double precision allows.

    A root can be known only to the relative accuracy ``eps cond(J)``, ``J`` the Jacobian of
    ``F`` there (the rounding of ``F`` itself, of order ``eps |J| |x|``, amplified by the
    condition number). At a point that far from the exact root the residual is
    ``|J| · eps cond(J) |x|``: a polished root whose residual lies well below that has
    converged as far as the arithmetic permits, whatever path the solver took.

    Parameters
    ----------
    jacobian : array_like, shape (..., n, n)
        ``∂F/∂x`` at the root (a finite-difference estimate serves).
    x : array_like, shape (..., n)
        The root.

    Returns
    -------
    ndarray, shape (...)
        ``eps cond(J) |J| |x|`` in the 2-norm; infinite for a singular ``J``.

    Examples
    --------
    >>> J = np.array([[2.0, 0.0], [0.0, 0.5]])
    >>> float(attainable_residual(J, [3.0, 4.0]) / np.finfo(float).eps)
    40.0
    """
    jacobian = finite("jacobian", jacobian)
    x = _vectors("x", x)
    if jacobian.shape[-2:] != (x.shape[-1], x.shape[-1]):
        raise ValueError(
            f"jacobian must have shape (..., {x.shape[-1]}, {x.shape[-1]}); got {jacobian.shape}"
        )
    sv = np.linalg.svd(jacobian, compute_uv=False)
    singular = sv[..., -1] == 0.0
    cond = sv[..., 0] / np.where(singular, 1.0, sv[..., -1])
    residual = np.where(singular, np.inf, _EPS * cond * sv[..., 0])
    return (residual * np.linalg.norm(x, axis=-1))[()]
