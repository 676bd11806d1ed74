"""The eccentric anomaly constructed in velocity space (Altman, Sections 5.6, 6.1, 7.6).

Two ruler-and-compass constructions on the inertial velocity hodograph of an ellipse
(apsidal angle Psi = 0: the hodograph is the circle of radius C about ``S = (0, R)``, and
the point of true anomaly ``phi`` is ``P = S + C (-sin phi, cos phi)``). Each is carried
out point by point; the eccentric anomaly is the angle of the last line from the y axis,
read off the constructed points (``atan2(-x, y)``, counterclockwise from +y, as ``phi``).

- :func:`projection_construction` (Figures 5-23, 7-15; from ``cos E = (R + C cos phi) /
  (C + R cos phi)``): the projection ``R + C cos phi`` of ``P`` on the y axis, the length
  ``C + R cos phi`` laid off along ``C``, and that length turned about the origin until it
  meets the horizontal through the projection;
- :func:`circle_construction` (Figures 6-1, 7-16; from ``tan E = sqrt(C**2 - R**2) sin
  phi / (R + C cos phi)``): the circle about ``S`` through the x-axis intercept ``T`` of
  the hodograph, its point ``Q`` on the radius ``SP``, and the vertical through ``Q`` to the
  horizontal ``PZ`` through ``P``, at ``W``.

Both return a :class:`Construction`: the named points (arrays of shape ``(..., 2)``), the
steps in words, and ``E``. Vectorised over ``phi`` (and C, R).
"""

from dataclasses import dataclass

import numpy as np

from hodolib.twobody.validation import eccentricity, finite, in_range, positive

__all__ = ["Construction", "circle_construction", "projection_construction"]


@dataclass(frozen=True)
class Construction:
    """A geometric construction carried out point by point.

    Attributes
    ----------
    points : dict
        The constructed points by the report's names, each of shape ``(..., 2)``.
    steps : tuple of str
        The steps, in the report's order.
    E : ndarray
        The final angle, from the y axis to the last line, counterclockwise, in ``[0, 2 pi)``.
    """

    points: dict
    steps: tuple
    E: np.ndarray


def _ellipse(C, R, phi):
    C = positive("C", C)
    R = in_range("R", R, 0.0)
    eccentricity(R / C, "ellipse", name="R/C")
    phi = finite("phi", phi)
    return np.broadcast_arrays(C, R, phi)


def _pt(x, y):
    return np.stack(np.broadcast_arrays(x, y), -1)


def _angle_from_y(p):
    return np.mod(np.arctan2(-p[..., 0], p[..., 1]), 2.0 * np.pi)


def projection_construction(C, R, phi, *, rotation="toward axis"):
    """Figure 5-23's construction of E from phi (steps a-e of Sections 5.6 and 7.6).

    a. ``A = (0, R + C cos phi)``: the projection of ``C`` on the y axis added to ``R``.
    b. ``B = (C + R cos phi) j_C``: the projection of ``R`` on the line of ``C``, added to
       ``C``.
    c. The perpendicular to the y axis through ``A``.
    d. ``B`` turned about the origin until it meets that line, at ``W``.
    e. ``E`` is the angle of ``OW`` from the y axis.

    The circle ``|W| = |B|`` meets the line at two points, mirror images in the y axis.
    ``rotation="clockwise"`` takes the first reached turning clockwise (the report's words);
    ``"toward axis"`` (the default) turns ``B`` towards the y axis, clockwise on the half
    ``0 <= phi <= pi`` and counterclockwise on the other, which gives E on both halves.

    Parameters
    ----------
    C, R : array_like
        Hodograph parameters of an ellipse, ``0 <= R < C``.
    phi : array_like
        True anomaly.
    rotation : {"toward axis", "clockwise"}

    Returns
    -------
    Construction
        Points ``O, S, P, A, B, W``.

    Examples
    --------
    >>> c = projection_construction(1.0, 0.5, np.radians([100.0, 260.0]))
    >>> np.degrees(c.E).round(6)
    array([ 69.060552, 290.939448])
    >>> from hodolib.twobody.conics import true_to_eccentric
    >>> bool(np.allclose(c.E, true_to_eccentric(np.radians([100.0, 260.0]), 0.5)))
    True
    >>> cw = projection_construction(1.0, 0.5, np.radians(260.0), rotation="clockwise")
    >>> round(float(np.degrees(cw.E)), 6)
    69.060552
    """
    if rotation not in ("toward axis", "clockwise"):
        raise ValueError(f"rotation must be 'toward axis' or 'clockwise'; got {rotation!r}")
    C, R, phi = _ellipse(C, R, phi)
    j_C = _pt(-np.sin(phi), np.cos(phi))
    O = np.zeros(phi.shape + (2,))  # noqa: E741
    S = _pt(0.0, R)
    P = S + C[..., None] * j_C
    A = _pt(0.0, P[..., 1])  # a: the projection of C on the y axis, added to R
    length = C + np.sum(S * j_C, -1)  # b: R projected on the line of C, added to C
    B = length[..., None] * j_C
    # c, d: the circle |W| = |B| meets the horizontal y = A_y at the angles +-E0 from +y
    E0 = np.arccos(np.clip(A[..., 1] / length, -1.0, 1.0))
    start = _angle_from_y(B)
    if rotation == "clockwise":
        # turning clockwise (the angle from +y decreasing) from ``start``, the first met
        pick = np.where((start >= E0) & (start < 2.0 * np.pi - E0), E0, 2.0 * np.pi - E0)
    else:
        pick = np.where(start <= np.pi, E0, 2.0 * np.pi - E0)
    W = length[..., None] * _pt(-np.sin(pick), np.cos(pick))
    points = {"O": O, "S": S, "P": P, "A": A, "B": B, "W": W}
    steps = (
        "a. project C on the y axis and add R: A = (0, R + C cos phi)",
        "b. project R on the line of C and add C: B, |B| = C + R cos phi",
        "c. the perpendicular to the y axis through A",
        f"d. turn B about O ({rotation}) to meet it at W",
        "e. E = angle of OW from the y axis",
    )
    return Construction(points, steps, _angle_from_y(W))


def circle_construction(C, R, phi):
    """Figure 6-1's construction of E from phi (steps a-d of Sections 6.1 and 7.6).

    a. The projection line ``PZ`` from the hodograph point ``P`` to the y axis, at ``Z = (0,
       R + C cos phi)``.
    b. The circle about the hodograph centre ``S`` with radius ``OT``, the x-axis intercept
       of the hodograph (``sqrt(C**2 - R**2)``).
    c. Its intersection ``Q`` with the radius ``SP``; the parallel to the y axis through
       ``Q`` meets ``PZ`` at ``W``.
    d. ``E`` is the angle of ``OW`` from the y axis.

    Parameters
    ----------
    C, R : array_like
        Hodograph parameters of an ellipse, ``0 <= R < C``.
    phi : array_like
        True anomaly.

    Returns
    -------
    Construction
        Points ``O, S, P, Z, T, Q, W``.

    Examples
    --------
    >>> c = circle_construction(1.0, 0.5, np.radians([100.0, 260.0]))
    >>> np.degrees(c.E).round(6)
    array([ 69.060552, 290.939448])
    >>> circle_construction(1.0, 1.0, 1.0)
    Traceback (most recent call last):
    ...
    ValueError: R/C must lie in [0, 1) for an ellipse; got 1.0
    """
    C, R, phi = _ellipse(C, R, phi)
    O = np.zeros(phi.shape + (2,))  # noqa: E741
    S = _pt(0.0, R)
    radial = _pt(-np.sin(phi), np.cos(phi))
    P = S + C[..., None] * radial
    Z = _pt(0.0, P[..., 1])
    # b: where the hodograph circle x**2 + (y - R)**2 = C**2 crosses y = 0
    T = _pt(np.sqrt(C**2 - R**2), 0.0)
    radius = np.hypot(T[..., 0], T[..., 1])
    Q = S + radius[..., None] * radial
    W = _pt(Q[..., 0], Z[..., 1])
    points = {"O": O, "S": S, "P": P, "Z": Z, "T": T, "Q": Q, "W": W}
    steps = (
        "a. the projection line PZ: Z = (0, R + C cos phi)",
        "b. the circle about S with radius OT (the x-axis intercept of the hodograph)",
        "c. Q on SP and that circle; the parallel to the y axis through Q meets PZ at W",
        "d. E = angle of OW from the y axis",
    )
    return Construction(points, steps, _angle_from_y(W))
