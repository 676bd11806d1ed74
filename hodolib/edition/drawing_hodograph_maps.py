"""Drawing of Altman's vector space maps of an orbit (Figs. 4-1, 5-1 and 8-1).

Three panels: the orbit in position space (the map z), its velocity hodograph (the map
w = C V, or the physical V) and its acceleration hodograph (the map q), each computed from
:mod:`hodolib.hodograph.complex_maps`, with the corresponding points P, P', P'' of one true
anomaly, the vectors to them, the tangents of the three curves there (from the direct
transforms' inputs: the map's derivative in phi) and the flight-path angle theta.
"""

import numpy as np

from hodolib.edition.drawing import direction_arrows
from hodolib.edition.plotting import draw_angle, draw_vector
from hodolib.hodograph.complex_maps import (
    acceleration_map,
    flight_path_angle,
    position_map,
    velocity_map,
)
from hodolib.twobody.validation import finite

__all__ = ["vector_space_maps_figure"]


def _panel(ax, curve, point, tangent, *, title, vector_label, point_label, xlabel, ylabel):
    """One map: the curve, the vector from the origin to its point and the tangent there."""
    ax.plot(curve.real, curve.imag, color="k", lw=1.4)
    direction_arrows(ax, curve.real, curve.imag, count=2, color="k")
    ax.plot([0.0], [0.0], "k+", ms=9)
    draw_vector(ax, [0.0, 0.0], [point.real, point.imag], color="C0", lw=1.4)
    span = np.ptp(np.concatenate([curve.real, curve.imag]))
    t = tangent / abs(tangent) * 0.28 * span
    ax.plot(
        [point.real - t.real, point.real + t.real],
        [point.imag - t.imag, point.imag + t.imag],
        color="C3",
        lw=1.0,
        ls="--",
        label="tangent",
    )
    ax.plot([point.real], [point.imag], "o", color="C0", ms=5)
    out = point / abs(point) * 0.09 * span
    ax.text(point.real + out.real, point.imag + out.imag, point_label, ha="center", va="center")
    mid = 0.5 * point
    normal = 1j * point / abs(point) * 0.06 * span
    ax.text(mid.real + normal.real, mid.imag + normal.imag, vector_label, ha="center")
    ax.set_title(title, fontsize=10)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)


def _fit(ax, curves, margin=0.1):
    pts = np.concatenate(curves)
    x0, x1, y0, y1 = pts.real.min(), pts.real.max(), pts.imag.min(), pts.imag.max()
    pad = margin * max(x1 - x0, y1 - y0)
    ax.set_xlim(x0 - pad, x1 + pad)
    ax.set_ylim(y0 - pad, y1 + pad)
    ax.set_aspect("equal", adjustable="box")


def vector_space_maps_figure(C, R, phi, mu=1.0, *, velocity="CV", samples=361):
    """Altman's Fig. 4-1: an orbit in position, velocity and acceleration vector space.

    Parameters
    ----------
    C, R : float
        Hodograph parameters of an ellipse, C > 0, 0 <= R < C.
    phi : float
        True anomaly of the corresponding points P, P', P''.
    mu : float, optional
        Gravitational parameter.
    velocity : {"CV", "V"}
        Draw the map w = C V (Section 4) or the physical velocity V (Section 8).
    samples : int
        Points per curve.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> from hodolib.edition.figure_layout import layout_problems, layout_report
    >>> fig = vector_space_maps_figure(1.0, 0.5, np.pi / 3)
    >>> layout_problems(layout_report(fig), equal_aspect=True)
    []
    >>> plt.close(fig)
    >>> vector_space_maps_figure(1.0, 1.5, 0.0)
    Traceback (most recent call last):
    ...
    ValueError: R must lie in [0, C) (an ellipse, whose three maps are closed); got R = 1.5 with C = 1.0
    """  # noqa: E501
    import matplotlib.pyplot as plt

    C, R, phi = float(finite("C", C)), float(finite("R", R)), float(finite("phi", phi))
    if not 0.0 <= R < C:
        raise ValueError(
            f"R must lie in [0, C) (an ellipse, whose three maps are closed); got R = {R!r} "
            f"with C = {C!r}"
        )
    if velocity not in ("CV", "V"):
        raise ValueError(f"velocity must be 'CV' or 'V'; got {velocity!r}")
    scale = 1.0 if velocity == "CV" else 1.0 / C
    grid = np.linspace(0.0, 2 * np.pi, samples)
    z, w, q = (
        position_map(C, R, grid, mu),
        velocity_map(C, R, grid) * scale,
        acceleration_map(C, R, grid, mu),
    )
    zp, wp, qp = (
        complex(position_map(C, R, phi, mu)),
        complex(velocity_map(C, R, phi)) * scale,
        complex(acceleration_map(C, R, phi, mu)),
    )
    # tangents: the maps' derivatives in phi, by a central difference of the maps themselves
    h = 1e-6
    dz, dw, dq = (
        complex(f(phi + h) - f(phi - h)) / (2 * h)
        for f in (
            lambda a: position_map(C, R, a, mu),
            lambda a: velocity_map(C, R, a),
            lambda a: acceleration_map(C, R, a, mu),
        )
    )
    fig, axes = plt.subplots(1, 3, figsize=(12.0, 4.8), layout="constrained")
    wname = r"$C\bar V$" if velocity == "CV" else r"$\bar V$"
    _panel(
        axes[0],
        z,
        zp,
        dz,
        title="A. In position vector space (z)",
        vector_label=r"$\bar r$",
        point_label="P",
        xlabel="x",
        ylabel="y",
    )
    _panel(
        axes[1],
        w,
        wp,
        dw,
        title="B. In velocity (or potential) vector space (w)",
        vector_label=wname,
        point_label="P'",
        xlabel="u" if velocity == "CV" else r"$V_x$",
        ylabel="v" if velocity == "CV" else r"$V_y$",
    )
    _panel(
        axes[2],
        q,
        qp,
        dq,
        title="C. In acceleration vector space (q)",
        vector_label=r"$\bar A$",
        point_label="P''",
        xlabel=r"$\ell$",
        ylabel="d",
    )
    # the flight-path angle at P: from the local horizon (j_nu) to the velocity
    theta = float(flight_path_angle(C, R, phi))
    horizon = 1j * zp / abs(zp)
    arc = 0.18 * abs(zp)
    draw_angle(
        axes[0],
        [zp.real, zp.imag],
        [horizon.real, horizon.imag],
        [dz.real, dz.imag],
        arc,
        label=r"$\theta$",
        label_radius=1.8 * arc,
        color="C2",
    )
    axes[0].plot(
        [zp.real, zp.real + 1.3 * arc * horizon.real],
        [zp.imag, zp.imag + 1.3 * arc * horizon.imag],
        color="C2",
        lw=0.8,
    )
    for ax, curves in zip(axes, ([z, [0j]], [w, [0j]], [q, [0j]]), strict=True):
        _fit(ax, [np.asarray(c, dtype=complex) for c in curves])
    fig.suptitle(
        f"Vector space maps of the orbit C = {C:g}, R = {R:g} (mu = {mu:g}); "
        f"P, P', P'' at phi = {np.degrees(phi):.0f} deg (theta = {np.degrees(theta):.1f} deg)",
        fontsize=10,
    )
    return fig
