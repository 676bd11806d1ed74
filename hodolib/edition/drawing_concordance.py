"""Figures of the concordance chapter: one orbit and one maneuver in three pictures.

Every panel is drawn from computed data (the outputs of :mod:`hodolib.examples.concordance`
and the library's curves), one function per panel, each returning the figure. The panels
are not figures of a report, so they carry no catalogue number: :func:`save_panel` writes
them deterministically (:func:`hodolib.edition.plotting.save_figure`) beside the report
figures, in ``<figure dir>/../concordance/``, refuses a layout that does not read cleanly
and shows the panel in the notebook.
"""

import numpy as np

from hodolib.edition.drawing import equal_aspect_figure, legend_clear_of_data

__all__ = [
    "CASE_COLORS",
    "acceleration_panel",
    "configuration_space_panel",
    "impulse_chord_panel",
    "orbits_panel",
    "panel_path",
    "relative_hodograph_panel",
    "relative_motion_panel",
    "save_panel",
    "velocity_panel",
]

#: Colour of each impulse direction, in the order of the case.
CASE_COLORS = ("C0", "C1", "C2")


def panel_path(name):
    """File of a concordance panel: ``<figure dir>/../concordance/<name>.png``.

    Examples
    --------
    >>> import os
    >>> os.environ["HODOLIB_FIGURE_DIR"] = "/tmp/figs/book"
    >>> panel_path("a-orbits").as_posix()
    '/tmp/figs/concordance/a-orbits.png'
    """
    from hodolib.edition.plotting import figure_dir

    if not name or "/" in name:
        raise ValueError(f"name must be a plain file stem; got {name!r}")
    return figure_dir().parent / "concordance" / f"{name}.png"


def save_panel(fig, name, *, equal_aspect=False, show=True):
    """Write a panel deterministically, check that it reads cleanly, show it, close it.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    name : str
        File stem (:func:`panel_path`).
    equal_aspect : bool
        The panel shows shapes and must have equal scales.
    show : bool
        Display the PNG in the notebook.

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    ValueError
        If the layout has problems (:func:`hodolib.edition.figure_layout.layout_problems`).

    Examples
    --------
    >>> import matplotlib, os, tempfile
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> os.environ["HODOLIB_FIGURE_DIR"] = os.path.join(tempfile.mkdtemp(), "figures")
    >>> fig, ax = plt.subplots()
    >>> _ = ax.plot([0, 1], [0, 1])
    >>> save_panel(fig, "line", show=False).name
    'line.png'
    """
    from hodolib.edition.plotting import save_and_read

    path = panel_path(name)
    png, problems = save_and_read(fig, path, equal_aspect=equal_aspect)
    if problems:
        raise ValueError(f"{name}: the panel does not read cleanly: " + "; ".join(problems))
    if show:
        from IPython.display import Image, display

        display(Image(data=png))
    return path


def _names(names):
    return list(names)


def _thinned(points, count=241):
    """Every k-th point of a sampled closed curve (axis -2), k such that about ``count``
    remain: enough for a smooth line, and fewer for the layout's measurements."""
    points = np.asarray(points)
    step = max(1, points.shape[-2] // count)
    return points[..., ::step, :]


def _legend_beside(ax):
    """The legend to the right of the axes: a panel of concentric closed curves has data
    under every corner and side, where :func:`legend_clear_of_data` would end after
    trying each of them."""
    return ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, fontsize=8)


def _trimmed(fig):
    """Shrink the figure's height to what its equal-aspect axes and legend use."""
    fig.canvas.draw()
    used = fig.get_tightbbox(fig.canvas.get_renderer()).height
    fig.set_figheight(min(fig.get_figheight(), used + 0.3))
    return fig


def orbits_panel(r_circle, orbits, r0, impulses, names, *, arrow_scale=5.0):
    """(a) The circle and the orbits after the impulses, in the physical plane.

    Parameters
    ----------
    r_circle : array_like, shape (n, 2)
        Points of the circle.
    orbits : array_like, shape (k, n, 2)
        Points of each orbit after its impulse.
    r0 : array_like, shape (2,)
        The impulse point.
    impulses : array_like, shape (k, 2)
        The impulses as (dX, dY), drawn ``arrow_scale`` times longer from a point beside r0.
    names : sequence of str

    Returns
    -------
    matplotlib.figure.Figure
    """
    orbits, r_circle = _thinned(orbits), _thinned(r_circle)
    xy = np.concatenate([r_circle, orbits.reshape(-1, 2)])
    fig, ax = equal_aspect_figure(xy[:, 0], xy[:, 1], width=6.0, margin=0.06)
    ax.plot(*r_circle.T, color="0.3", lw=2.2, label="circle (before)")
    for orbit, name, color in zip(orbits, _names(names), CASE_COLORS, strict=True):
        ax.plot(*orbit.T, color=color, lw=1.1, label=f"after the {name} impulse")
    ax.plot(0, 0, "k+", ms=10)
    ax.plot(*r0, "ko", ms=5)
    ax.text(r0[0] - 0.06, r0[1] - 0.06, "P", ha="right", va="top")
    for dv, color in zip(np.asarray(impulses), CASE_COLORS, strict=True):
        ax.annotate(
            "",
            xy=tuple(np.asarray(r0) + arrow_scale * dv),
            xytext=tuple(r0),
            arrowprops=dict(arrowstyle="->", color=color, lw=1.2, shrinkA=0, shrinkB=0),
        )
    ax.set_xlabel("X")
    ax.set_ylabel("Y")
    ax.set_title(f"Orbits; impulses at P drawn x{arrow_scale:g}")
    _legend_beside(ax)
    return _trimmed(fig)


def velocity_panel(v_circle, velocities, centres, radii, v0, v1, names):
    """(b) Altman's velocity hodographs before and after, and the impulse as their chord.

    Parameters
    ----------
    v_circle : array_like, shape (n, 2)
        The circle's hodograph (its integrated velocities).
    velocities : array_like, shape (k, m, 2)
        Integrated velocities of each orbit after its impulse (dots).
    centres, radii : array_like, shapes (k, 2), (k,)
        The closed-form hodographs: the tip of R and the radius C.
    v0 : array_like, shape (2,)
        The velocity before the impulse.
    v1 : array_like, shape (k, 2)
        The velocities after.
    names : sequence of str

    Returns
    -------
    matplotlib.figure.Figure
    """
    ring = np.linspace(0.0, 2 * np.pi, 361)
    circle = np.stack([np.cos(ring), np.sin(ring)], axis=-1)
    curves = [np.asarray(c) + r * circle for c, r in zip(centres, radii, strict=True)]
    v_circle = _thinned(v_circle)
    xy = np.concatenate([v_circle] + curves)
    fig, ax = equal_aspect_figure(xy[:, 0], xy[:, 1], width=6.0, margin=0.06)
    ax.plot(*v_circle.T, color="0.3", lw=2.2, label="circle: radius C = 1 about O")
    for curve, vel, centre, name, color in zip(
        curves, velocities, centres, _names(names), CASE_COLORS, strict=True
    ):
        ax.plot(*curve.T, color=color, lw=1.1, label=f"{name}: radius C about tip of R")
        ax.plot(*np.asarray(vel)[::24].T, "o", ms=2.5, color=color)
        ax.plot(*centre, "x", color=color, ms=6)
    for w, color in zip(np.asarray(v1), CASE_COLORS, strict=True):
        ax.annotate(
            "",
            xy=tuple(w),
            xytext=tuple(v0),
            arrowprops=dict(arrowstyle="->", color=color, lw=1.4, shrinkA=0, shrinkB=0),
        )
    ax.plot(0, 0, "k+", ms=10)
    ax.set_xlabel(r"$\dot X$")
    ax.set_ylabel(r"$\dot Y$")
    ax.set_title("Velocity hodographs (dots: integrated velocities)")
    _legend_beside(ax)
    return _trimmed(fig)


def impulse_chord_panel(v0, v1, centres, radii, names, *, half_width=0.05):
    """(b, detail) The hodographs near the impulse: the impulses as chords between them.

    Parameters
    ----------
    v0 : array_like, shape (2,)
        The velocity before the impulse, on the circle of radius 1 about O.
    v1 : array_like, shape (k, 2)
        The velocities after, each on its own hodograph.
    centres, radii : array_like, shapes (k, 2), (k,)
        The hodographs after the impulses.
    names : sequence of str
    half_width : float
        Half the side of the window about ``v0``.

    Returns
    -------
    matplotlib.figure.Figure
    """
    v0 = np.asarray(v0, dtype=float)
    # the arcs of each circle inside the window, by angle about its own centre
    base = np.arctan2(v0[1], v0[0])
    ring = base + np.linspace(-0.12, 0.12, 241)
    unit = np.stack([np.cos(ring), np.sin(ring)], axis=-1)
    inside = np.abs(unit[:, 0] - v0[0]) <= half_width
    arcs = []
    for w, c, rad in zip(np.asarray(v1), np.asarray(centres), np.asarray(radii), strict=True):
        angle = np.arctan2(w[1] - c[1], w[0] - c[0]) + np.linspace(-0.12, 0.12, 241)
        arc = c + rad * np.stack([np.cos(angle), np.sin(angle)], axis=-1)
        arcs.append(arc[np.abs(arc[:, 0] - v0[0]) <= half_width])
    xy = np.concatenate([unit[inside], np.asarray(v1)] + arcs)
    fig, ax = equal_aspect_figure(xy[:, 0], xy[:, 1], width=7.0, margin=0.05)
    ax.plot(*unit[inside].T, color="0.3", lw=2.2, label="circle's hodograph")
    for w, arc, name, color in zip(np.asarray(v1), arcs, _names(names), CASE_COLORS, strict=True):
        ax.plot(*arc.T, color=color, lw=1.1, label=f"after the {name} impulse")
        ax.annotate(
            "",
            xy=tuple(w),
            xytext=tuple(v0),
            arrowprops=dict(arrowstyle="->", color=color, lw=1.6, shrinkA=0, shrinkB=0),
        )
        ax.plot(*w, "o", color=color, ms=4)
    ax.plot(*v0, "ko", ms=5)
    ax.text(v0[0] - 0.002, v0[1] + 0.001, r"$\bar V^-$", ha="right", va="bottom")
    ax.set_xlabel(r"$\dot X$")
    ax.set_ylabel(r"$\dot Y$")
    ax.set_title(r"Near the impulse: $\Delta\bar V$ as the chord $\bar V^- \to \bar V^+$")
    legend_clear_of_data(ax, fontsize=8)
    return _trimmed(fig)


def acceleration_panel(a_circle, closed_forms, integrated, names):
    """(c) Altman's acceleration hodographs: the circle's and the orbits' after the impulse.

    Parameters
    ----------
    a_circle : array_like, shape (n, 2)
        The circle's acceleration hodograph (a circle of radius mu / r**2).
    closed_forms : array_like, shape (k, n, 2)
        Eq. (1-64) drawn at the polar angles of the integrated orbits.
    integrated : array_like, shape (k, n, 2)
        ``-mu r / r**3`` of the integrated positions (dots).
    names : sequence of str

    Returns
    -------
    matplotlib.figure.Figure
    """
    closed_forms = _thinned(closed_forms)
    xy = np.concatenate([np.asarray(a_circle), closed_forms.reshape(-1, 2)])
    fig, ax = equal_aspect_figure(xy[:, 0], xy[:, 1], width=6.0, margin=0.06)
    ax.plot(*np.asarray(a_circle).T, color="0.3", lw=2.2, label="circle")
    for curve, dots, name, color in zip(
        closed_forms, integrated, _names(names), CASE_COLORS, strict=True
    ):
        ax.plot(*curve.T, color=color, lw=1.1, label=f"after the {name} impulse")
        ax.plot(*np.asarray(dots)[::24].T, "o", ms=2.5, color=color)
    ax.plot(0, 0, "k+", ms=10)
    ax.plot(-1.0, 0.0, "ko", ms=5)
    ax.text(-0.95, 0.04, "P''", ha="left", va="bottom")
    ax.set_xlabel(r"$A_X$")
    ax.set_ylabel(r"$A_Y$")
    ax.set_title("Acceleration hodographs (dots: integrated)")
    _legend_beside(ax)
    return _trimmed(fig)


def configuration_space_panel(before, paths, names):
    """(d) Culp's configuration space: the circle's point, the impulses' paths, the cone.

    Drawn in the half-plane through the ℓ axis: horizontal the focal distance ``|f|``,
    vertical the major axis ``ℓ``. The associated cone of the circle, ``|ℓ - ℓ_0| = |f|``,
    separates the orbits that cross the circle (outside it) from those that enclose it or
    lie inside it; an orbit after an impulse on the circle passes through the impulse
    point and lies on or outside the cone.

    Parameters
    ----------
    before : array_like, shape (3,)
        The circle's point ``(0, 0, ℓ_0)``.
    paths : array_like, shape (k, m, 3)
        Points along each impulse's path, magnitude 0 to dv; the last is the orbit after.
    names : sequence of str

    Returns
    -------
    matplotlib.figure.Figure
    """
    paths = np.asarray(paths)
    f = np.hypot(paths[..., 0], paths[..., 1])
    ell = paths[..., 2]
    ell0 = float(before[2])
    reach = 1.15 * float(max(f.max(), np.abs(ell - ell0).max()))
    fig, ax = equal_aspect_figure(
        np.concatenate([f.ravel(), [0.0, reach]]),
        np.concatenate([ell.ravel(), [ell0 - 0.3 * reach, ell0 + reach]]),
        width=6.0,
        margin=0.06,
    )
    s = np.array([0.0, reach])
    ax.plot(s, ell0 + s, "--", color="0.5", lw=1, label="associated cone of the circle")
    ax.plot(s, ell0 - s, "--", color="0.5", lw=1)
    for fi, li, name, color in zip(f, ell, _names(names), CASE_COLORS, strict=True):
        ax.plot(fi, li, color=color, lw=1.6, label=f"{name} impulse, 0 to dv")
        ax.plot(fi[-1], li[-1], "o", color=color, ms=5)
    ax.plot(0.0, ell0, "ks", ms=6)
    ax.text(0.02 * reach, ell0 - 0.04 * reach, "circle", va="top")
    ax.set_xlabel(r"focal distance $|\bar f|$")
    ax.set_ylabel(r"major axis $\ell$")
    ax.set_title("Configuration space, half-plane through the ℓ axis")
    legend_clear_of_data(ax, fontsize=8)
    return fig


def relative_motion_panel(exact, linear, names):
    """(e) Eades's relative motion over one revolution: exact (dots) and linear (lines).

    Parameters
    ----------
    exact, linear : array_like, shape (n, k, >= 2)
        Relative states ``(xi, eta, ...)`` over the revolution.
    names : sequence of str

    Returns
    -------
    matplotlib.figure.Figure
    """
    exact, linear = np.asarray(exact), np.asarray(linear)
    fig, ax = equal_aspect_figure(
        np.concatenate([linear[..., 1].ravel(), exact[..., 1].ravel()]),
        np.concatenate([linear[..., 0].ravel(), exact[..., 0].ravel()]),
        width=7.0,
        margin=0.05,
    )
    for k, (name, color) in enumerate(zip(_names(names), CASE_COLORS, strict=True)):
        ax.plot(linear[:, k, 1], linear[:, k, 0], color=color, lw=1.2, label=f"{name} (A.33)")
        ax.plot(exact[::20, k, 1], exact[::20, k, 0], "o", color=color, ms=2.5)
    ax.plot(0, 0, "ks", ms=6)
    ax.text(0.0, -0.01, "T", ha="center", va="top")
    ax.set_xlabel(r"$\eta$ (along-track)")
    ax.set_ylabel(r"$\xi$ (radial)")
    ax.set_title("Relative motion, one revolution (dots: exact)")
    legend_clear_of_data(ax, fontsize=8)
    return fig


def relative_hodograph_panel(from_hodographs, ellipse_velocity, names):
    """(f) Eades's relative-motion hodograph against the difference of Altman's hodographs.

    Parameters
    ----------
    from_hodographs : array_like, shape (n, k, 6)
        Relative states from the two Altman hodographs (dots: their velocity part).
    ellipse_velocity : array_like, shape (n, k, 2)
        Eades's velocity ellipse ``(xi', eta')`` (lines).
    names : sequence of str

    Returns
    -------
    matplotlib.figure.Figure
    """
    dots = np.asarray(from_hodographs)[..., 3:5]
    lines = np.asarray(ellipse_velocity)
    fig, ax = equal_aspect_figure(
        np.concatenate([lines[..., 1].ravel(), dots[..., 1].ravel()]),
        np.concatenate([lines[..., 0].ravel(), dots[..., 0].ravel()]),
        width=6.0,
        margin=0.06,
    )
    for k, (name, color) in enumerate(zip(_names(names), CASE_COLORS, strict=True)):
        ax.plot(lines[:, k, 1], lines[:, k, 0], color=color, lw=1.2, label=f"{name} (A.34a)")
        ax.plot(dots[::20, k, 1], dots[::20, k, 0], "o", color=color, ms=2.5)
    ax.plot(0, 0, "k+", ms=10)
    ax.set_xlabel(r"$\eta'$ (along-track rate)")
    ax.set_ylabel(r"$\xi'$ (radial rate)")
    ax.set_title("Relative-motion hodographs (dots: Altman's, differenced)")
    legend_clear_of_data(ax, fontsize=8)
    return fig
