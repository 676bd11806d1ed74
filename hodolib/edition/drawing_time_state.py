"""Drawing of Altman's perimetric time curve (Figure 5-17, repeated as Figure 8-13).

The figure is drawn from computed curves only: the ballistic acceleration hodograph
(:func:`hodolib.hodograph.acceleration.acceleration_hodograph_points`), the circle of
inversion of radius ``sqrt(C)`` and its image, the perimetric time curve
(:func:`hodolib.hodograph.time_state.perimetric_time_curve`), with the inverse pairs on
common rays and an inset comparing the curve's perimeter with the elapsed time
(:func:`hodolib.hodograph.time_state.perimetric_arc_length`).
"""

import numpy as np

__all__ = ["draw_perimetric_time_curve"]


def draw_perimetric_time_curve(C=1.0, R=0.5, mu=1.0, *, rays=(0.0, 1.2, 2.3, 3.5, 4.7)):
    """Figure 5-17: acceleration hodograph, circle of inversion and perimetric time curve.

    Parameters
    ----------
    C, R, mu : float
        The ballistic orbit (an ellipse, ``0 <= R < C``).
    rays : sequence of float
        True anomalies at which a ray joins a hodograph point and its inverse.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> fig = draw_perimetric_time_curve()
    >>> len(fig.axes)
    2
    """
    import matplotlib.pyplot as plt

    from hodolib.edition.drawing import legend_clear_of_data
    from hodolib.hodograph.acceleration import acceleration_hodograph_points
    from hodolib.hodograph.time_state import perimetric_arc_length, perimetric_time_curve

    phi = np.linspace(0.0, 2.0 * np.pi, 721)
    acc = acceleration_hodograph_points(C, R, phi, 0.0, mu)
    per = perimetric_time_curve(C, R, phi, mu)
    ring = np.sqrt(C) * np.stack([np.cos(phi), np.sin(phi)], -1)
    fig, (ax, inset) = plt.subplots(
        1, 2, figsize=(10.0, 5.2), gridspec_kw={"width_ratios": [1.5, 1.0]}
    )
    ax.plot(acc[:, 0], acc[:, 1], color="C0", lw=1.4, label="acceleration hodograph $A$")
    ax.plot(
        ring[:, 0],
        ring[:, 1],
        color="0.5",
        lw=1.0,
        ls="--",
        label=r"circle of inversion, radius $\sqrt{C}$",
    )
    ax.plot(per.real, per.imag, color="C3", lw=1.5, label=r"perimetric time curve $f = C/A$")
    for p in rays:
        a = acceleration_hodograph_points(C, R, p, 0.0, mu)
        z = perimetric_time_curve(C, R, p, mu)
        far = a if np.hypot(*a) > abs(z) else np.array([z.real, z.imag])
        ax.plot([0.0, far[0]], [0.0, far[1]], color="0.7", lw=0.6)
        ax.plot([a[0], z.real], [a[1], z.imag], "o", color="k", ms=2.5)
    ax.plot(0.0, 0.0, "k+")
    ax.set_aspect("equal")
    ax.set_xlabel("$A_x$ (and $f$, time per radian)")
    ax.set_ylabel("$A_y$")
    legend_clear_of_data(ax, fontsize=7)
    ax.set_title(f"Acceleration space, C = {C:g}, R = {R:g}", fontsize=9)
    s, t = perimetric_arc_length(C, R, phi, mu)
    inset.plot(np.degrees(phi), t, color="C0", lw=1.4, label=r"elapsed time $\int f\,d\phi$")
    inset.plot(
        np.degrees(phi),
        s,
        color="C3",
        lw=1.4,
        ls="--",
        label=r"perimeter $\int\sqrt{f^2 + f'^2}\,d\phi$",
    )
    inset.set_xlabel(r"true anomaly $\phi$ (deg)")
    inset.set_ylabel("time, arc length")
    legend_clear_of_data(inset, fontsize=7)
    inset.set_title("Perimeter and elapsed time from periapsis", fontsize=9)
    fig.suptitle("Figure 5-17. Perimetric time curve", fontsize=10)
    fig.tight_layout()
    return fig
