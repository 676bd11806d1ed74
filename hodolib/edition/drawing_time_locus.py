"""Figures of the time locus of an orbit (Altman's Figures 5-3 and 5-4, repeated as 7-6, 7-7).

Every point comes from the library: the orbit from
:func:`hodolib.hodograph.parameters.hodograph_state`, the time locus from
:func:`hodolib.hodograph.loci.time_locus` (Kepler's equation), the spiral of the circular
orbit of equal period from :func:`hodolib.hodograph.loci.equal_period_spiral`, the polar
slope measured on the drawn curve.
"""

import numpy as np

from hodolib.edition.drawing import direction_arrows, label_points, legend_clear_of_data
from hodolib.edition.plotting import draw_angle
from hodolib.hodograph.loci import archimedes_spiral, equal_period_spiral, time_locus
from hodolib.hodograph.parameters import hodograph_state
from hodolib.numerics.plane_curves import circle_points
from hodolib.twobody.validation import positive

__all__ = ["circular_time_locus_figure", "elliptic_time_locus_figure"]


def circular_time_locus_figure(
    C=1.0, mu=1.0, *, title="Figure 5-3. Time locus of a circular orbit", slope_at=2.5
):
    """Figure 5-3: a circular orbit and its time locus, Archimedes' spiral ``(mu/C**3) phi``.

    Panel A: the orbit of radius ``mu / C**2`` with the points at every quarter revolution
    and the epoch (circled) on +x. Panel B: the time locus over two revolutions with the
    same points, and at ``phi = slope_at`` the angle alpha between the tangent and the
    perpendicular to the polar, ``tan alpha = (d rho / d phi) / rho``.

    Parameters
    ----------
    C, mu : float
        The circle's hodograph parameter and the gravitational parameter, > 0.
    title : str
        The figure's title.
    slope_at : float
        True anomaly where alpha is drawn.

    Returns
    -------
    fig : matplotlib.figure.Figure
    alpha : float
        The angle alpha drawn, measured on the drawn curve (radians).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, alpha = circular_time_locus_figure()
    >>> round(alpha, 6) == round(float(np.arctan(1 / 2.5)), 6)
    True
    >>> plt.close(fig)
    """
    import matplotlib.pyplot as plt

    C, mu = float(positive("C", C)), float(positive("mu", mu))
    k = mu / C**3
    radius = mu / C**2
    phis = np.linspace(0.0, 4 * np.pi, 721)
    spiral = archimedes_spiral(k, phis)
    marks = np.pi / 2 * np.arange(1, 9)
    mark_z = archimedes_spiral(k, marks)
    fig, (axA, axB) = plt.subplots(
        1, 2, figsize=(10.0, 5.0), gridspec_kw={"width_ratios": [1, 2.2]}, layout="constrained"
    )
    x, y = circle_points([0.0, 0.0], radius).T
    axA.plot(x, y, color="C0", lw=1.4)
    direction_arrows(axA, x, y, count=3, color="C0")
    pts = radius * np.stack([np.cos(marks[:4]), np.sin(marks[:4])], -1)
    axA.plot(pts[:, 0], pts[:, 1], "o", color="C3", ms=4)
    axA.plot(radius, 0.0, "o", mfc="none", mec="k", ms=10)
    label_points(
        axA,
        pts[:, 0],
        pts[:, 1],
        [r"$P_{\pi/2}$", r"$P_\pi$", r"$P_{3\pi/2}$", r"$P_{2\pi}$"],
        fontsize=8,
    )
    axA.plot(0, 0, "+", color="k")
    axA.set_aspect("equal")
    axA.set_xlim(-1.5 * radius, 1.5 * radius)
    axA.set_ylim(-1.5 * radius, 1.5 * radius)
    axA.set_xlabel("$x$")
    axA.set_ylabel("$y$")
    axA.set_title("A. The orbit in position vector space", fontsize=9)
    axB.plot(spiral.real, spiral.imag, color="C0", lw=1.4)
    direction_arrows(axB, spiral.real, spiral.imag, count=4, color="C0")
    axB.plot(mark_z.real, mark_z.imag, "o", color="C3", ms=4)
    label_points(
        axB,
        mark_z.real,
        mark_z.imag,
        [r"$t_{\pi/2}$"] + [rf"$t_{{{j}\pi/2}}$" for j in range(2, 9)],
        fontsize=8,
    )
    # alpha from the drawn curve: tangent by central differences of the sampled spiral
    h = 1e-5
    z0 = archimedes_spiral(k, slope_at)
    dz = (archimedes_spiral(k, slope_at + h) - archimedes_spiral(k, slope_at - h)) / (2 * h)
    u = z0 / abs(z0)
    perp = 1j * u
    tangent = dz / abs(dz)
    alpha = float(np.angle(perp / tangent))  # the tangent leans outward of the perpendicular
    p0 = np.array([z0.real, z0.imag])
    scale = 0.35 * abs(z0)
    axB.plot([0, z0.real], [0, z0.imag], color="0.4", lw=0.8)
    for vec, style in ((perp, dict(color="C2", ls="--")), (tangent, dict(color="C3"))):
        ends = np.stack(
            [
                p0 - scale * np.array([vec.real, vec.imag]),
                p0 + scale * np.array([vec.real, vec.imag]),
            ]
        )
        axB.plot(ends[:, 0], ends[:, 1], lw=1.0, **style)
    draw_angle(
        axB,
        p0,
        [perp.real, perp.imag],
        [tangent.real, tangent.imag],
        0.5 * scale,
        label=r"$\alpha$",
    )
    axB.plot(0, 0, "+", color="k")
    axB.set_aspect("equal")
    axB.set_xlabel("$t_x$")
    axB.set_ylabel("$t_y$")
    axB.set_title(r"B. In time state space: $\rho = (\mu/C^3)\,\phi$", fontsize=9)
    fig.suptitle(title, fontsize=10)
    return fig, alpha


def elliptic_time_locus_figure(
    C=1.0, R=0.5, mu=1.0, *, title="Figure 5-4. Time locus of an elliptical orbit"
):
    """Figure 5-4: an ellipse and its time locus against the circle of equal period.

    Panel A: the orbit with the epoch at periapsis on +x and dots every eighth of the
    period. Panel B: the time locus from periapsis (Kepler's equation) and the spiral of
    the circular orbit of equal period over two revolutions, the region between them
    shaded where the ellipse's locus lies inside (periapsis to apoapsis) and outside
    (apoapsis to periapsis), and the apsides where they meet.

    Parameters
    ----------
    C, R : float
        Hodograph parameters of an ellipse, 0 < R < C.
    mu : float
        Gravitational parameter.
    title : str
        The figure's title.

    Returns
    -------
    fig : matplotlib.figure.Figure
    inside : ndarray of bool
        For phi on the drawn grid (0, 4 pi], whether the ellipse's locus is the nearer
        to the origin.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, inside = elliptic_time_locus_figure()
    >>> bool(inside[10]), bool(inside[300])  # phi near 0.17 and near 5.2
    (True, False)
    >>> plt.close(fig)
    """
    import matplotlib.pyplot as plt

    phis = np.linspace(0.0, 4 * np.pi, 721)
    locus = time_locus(C, R, phis, mu)
    spiral = equal_period_spiral(C, R, phis, mu)
    inside = np.abs(locus) < np.abs(spiral)
    apse = np.pi * np.arange(1, 5)
    meet = time_locus(C, R, apse, mu)
    ell = hodograph_state(C, R, 0.0, phis[:361], mu)[0]
    period = float(2 * np.pi * mu / (C**2 - R**2) ** 1.5)
    # dots every eighth of the period: invert the time law by bisection on the sampled grid
    fine = np.linspace(0.0, 2 * np.pi, 20001)
    t_fine = np.abs(time_locus(C, R, fine, mu))
    phi_ticks = np.interp(period * np.arange(1, 8) / 8, t_fine, fine)
    ticks = hodograph_state(C, R, 0.0, phi_ticks, mu)[0]
    fig, (axA, axB) = plt.subplots(
        1, 2, figsize=(10.0, 5.2), gridspec_kw={"width_ratios": [1, 1.6]}, layout="constrained"
    )
    axA.plot(ell[:, 0], ell[:, 1], color="C0", lw=1.4)
    direction_arrows(axA, ell[:, 0], ell[:, 1], count=3, color="C0")
    axA.plot(ticks[:, 0], ticks[:, 1], "o", color="C3", ms=3, label="every 1/8 period")
    axA.plot(ell[0, 0], ell[0, 1], "o", mfc="none", mec="k", ms=10, label="epoch, periapsis")
    axA.plot(0, 0, "+", color="k")
    axA.set_aspect("equal")
    span = np.ptp(ell, axis=0)
    axA.set_xlim(ell[:, 0].min() - 0.1 * span[0], ell[:, 0].max() + 0.1 * span[0])
    axA.set_ylim(ell[:, 1].min() - 0.1 * span[1], ell[:, 1].max() + 0.1 * span[1])
    legend_clear_of_data(axA, fontsize=7)
    axA.set_xlabel("$x$")
    axA.set_ylabel("$y$")
    axA.set_title("A. Orbit in position vector space", fontsize=9)
    axB.plot(locus.real, locus.imag, color="C0", lw=1.4, label="time locus of the ellipse")
    axB.plot(
        spiral.real,
        spiral.imag,
        color="0.5",
        lw=1.0,
        ls="--",
        label="circular orbit of equal period",
    )
    direction_arrows(axB, locus.real, locus.imag, count=4, color="C0")
    for mask, color, name in (
        (inside, "C2", "inside (periapsis to apoapsis)"),
        (~inside, "C1", "outside (apoapsis to periapsis)"),
    ):
        edges = np.flatnonzero(np.diff(np.r_[0, mask.astype(int), 0]))
        for n_run, (j0, j1) in enumerate(edges.reshape(-1, 2)):
            lo, hi = max(j0 - 1, 0), min(j1 + 1, len(phis))
            ring = np.r_[locus[lo:hi], spiral[lo:hi][::-1]]
            axB.fill(
                ring.real,
                ring.imag,
                color=color,
                alpha=0.35,
                lw=0,
                label=name if n_run == 0 else None,
            )
    axB.plot(meet.real, meet.imag, "o", color="C3", ms=4, label=r"apsides, $\phi = k\pi$")
    axB.plot(0, 0, "+", color="k")
    axB.set_aspect("equal")
    legend_clear_of_data(axB, fontsize=7)
    axB.set_xlabel("$t_x$")
    axB.set_ylabel("$t_y$")
    axB.set_title("B. In time state space", fontsize=9)
    fig.suptitle(title, fontsize=10)
    return fig, inside
