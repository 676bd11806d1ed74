"""Drawing of Altman's areal map of time (Section 6, Figures 6-3 to 6-8).

The map lives in velocity space with angles from the ``+y`` axis toward ``+x``: the circle
of radius ``C`` about the origin O, the point ``A = (0, R)`` and ``P = C (sin E, cos E)``.
Every point drawn comes from :mod:`hodolib.hodograph.areal` or from the eccentric anomaly
given; nothing is placed by hand.
"""

import numpy as np

from hodolib.edition.drawing import label_points
from hodolib.hodograph.areal import areal_parameters

__all__ = ["areal_region", "draw_areal_map"]


def areal_region(C, R, E, n=200):
    """The region of the areal map (A, the arc from the ``y`` axis to P), as vertices.

    Parameters
    ----------
    C, R : float
        Hodograph parameters, ``0 <= R < C``.
    E : float
        Eccentric anomaly, radians.
    n : int
        Chords of the arc.

    Returns
    -------
    ndarray
        Shape ``(n + 2, 2)``.

    Examples
    --------
    >>> areal_region(1.0, 0.5, np.pi / 2, n=2).round(6)
    array([[0.      , 0.5     ],
           [0.      , 1.      ],
           [0.707107, 0.707107],
           [1.      , 0.      ]])
    """
    areal_parameters(C, R, E)  # validates the ellipse
    th = np.linspace(0.0, float(E), int(n) + 1)
    arc = float(C) * np.stack([np.sin(th), np.cos(th)], -1)
    return np.concatenate([[[0.0, float(R)]], arc])


def draw_areal_map(ax, C, R, E, *, shade=True, labels=True, fontsize=9):
    """Draw the areal map at ``E``: circle, axes, A, P, OP, AP and the shaded region.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    C, R : float
        Hodograph parameters, ``0 <= R < C``.
    E : float
        Eccentric anomaly, radians.
    shade : bool
        Fill the region whose area is ``C**2 n t / 2``.
    labels : bool
        Label O, A and P.
    fontsize : float

    Returns
    -------
    dict
        The points ``O``, ``A``, ``P`` and ``x_prime``, ``beta`` of the construction.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> pts = draw_areal_map(ax, 1.0, 0.5, 1.2)
    >>> np.round(pts["P"], 6), round(float(pts["x_prime"]), 6)
    (array([0.932039, 0.362358]), 0.942148)
    >>> plt.close(fig)
    """
    C, R, E = float(C), float(R), float(E)
    x_prime, beta = areal_parameters(C, R, E)
    origin, A = np.zeros(2), np.array([0.0, R])
    P = C * np.array([np.sin(E), np.cos(E)])
    ring = np.linspace(0.0, 2 * np.pi, 361)
    ax.plot(C * np.sin(ring), C * np.cos(ring), color="0.5", lw=0.8)
    ax.axhline(0.0, color="0.7", lw=0.6)
    ax.axvline(0.0, color="0.7", lw=0.6)
    if shade:
        region = areal_region(C, R, E)
        ax.fill(region[:, 0], region[:, 1], color="tab:blue", alpha=0.3, lw=0)
    ax.plot(*np.stack([origin, P]).T, color="k", lw=1.0)
    ax.plot(*np.stack([A, P]).T, color="tab:red", lw=1.2)
    ax.plot(*np.stack([origin, A]).T, color="tab:green", lw=2.0)
    ax.plot(*np.stack([origin, A, P]).T, "ko", ms=3)
    if labels:
        label_points(
            ax, [origin[0], A[0], P[0]], [origin[1], A[1], P[1]], ["O", "A", "P"], fontsize=fontsize
        )
    ax.set_xlabel(r"$\dot x$")
    ax.set_ylabel(r"$\dot y$")
    return {"O": origin, "A": A, "P": P, "x_prime": x_prime, "beta": beta}
