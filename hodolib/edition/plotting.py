"""Drawing primitives and deterministic figure files.

Every report figure is written by :func:`save_figure` with fixed resolution, fixed
metadata and matplotlib's bundled DejaVu fonts, so that the same code and the same pinned
libraries give the same file, byte for byte on one machine and within a small pixel
tolerance across machines. :data:`BOOK_STYLE` is the style every figure is drawn in.
"""

import io
import json
import os
from pathlib import Path

import matplotlib as mpl

#: The rcParams every book figure uses (bundled fonts only, fixed sizes).
BOOK_STYLE = {
    "font.family": "DejaVu Sans",
    "mathtext.fontset": "dejavusans",
    "font.size": 10,
    "axes.titlesize": 11,
    "figure.figsize": (6.4, 4.8),
    "figure.dpi": 100,
    "savefig.dpi": 100,
    "axes.grid": False,
    "lines.linewidth": 1.5,
}

#: Resolution of every saved figure file, dots per inch.
FIGURE_DPI = 100

mpl.rcParams.update(BOOK_STYLE)


def figure_dir():
    """Directory the report figures are written to.

    ``$HODOLIB_FIGURE_DIR`` if set, else ``book/_build/figures`` of the project (the
    committed reference set is ``figures/``; ``make figures`` copies the build's set there).

    Examples
    --------
    >>> import os
    >>> os.environ["HODOLIB_FIGURE_DIR"] = "/tmp/figs"
    >>> str(figure_dir())
    '/tmp/figs'
    """
    env = os.environ.get("HODOLIB_FIGURE_DIR")
    if env:
        return Path(env)
    return Path(__file__).resolve().parents[2] / "book" / "_build" / "figures"


def figure_path(item_id):
    """File name of a report figure from its catalogue id.

    Examples
    --------
    >>> import os
    >>> os.environ["HODOLIB_FIGURE_DIR"] = "/tmp/figs"
    >>> figure_path("eades:fig:III.4a").as_posix()
    '/tmp/figs/eades/fig-III.4a.png'
    """
    report, kind, number = item_id.split(":")
    if kind != "fig":
        raise ValueError(f"{item_id!r} is not a figure id (report:fig:number)")
    return figure_dir() / report / f"fig-{number}.png"


def save_figure(fig, path, *, equal_aspect=False):
    """Write ``fig`` as a deterministic PNG to ``path`` and return the bytes written.

    Beside it, ``<name>.layout.json`` holds what a reader sees of the layout
    (:func:`hodolib.edition.figure_layout.layout_report`), and whether the figure shows
    shapes, whose panels must then have equal scales (``equal_aspect``); the test suite
    reads these over the whole committed set.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt, tempfile, pathlib
    >>> fig, ax = plt.subplots()
    >>> _ = ax.plot([0, 1], [1, 0])
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "a.png"
    >>> save_figure(fig, p) == save_figure(fig, p)
    True
    >>> sorted(json.loads(p.with_suffix(".layout.json").read_text()))
    ['equal_aspect', 'legends_over_data', 'outside', 'overlaps', 'panels']
    """
    from hodolib.edition.figure_layout import layout_report

    report = {"equal_aspect": bool(equal_aspect), **layout_report(fig)}
    buf = io.BytesIO()
    # No software/date metadata: the file depends on the drawing alone.
    fig.savefig(buf, format="png", dpi=FIGURE_DPI, metadata={"Software": None})
    png = buf.getvalue()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(png)
    path.with_suffix(".layout.json").write_text(
        json.dumps(_rounded(report), indent=1, sort_keys=True) + "\n", encoding="utf-8"
    )
    return png


def save_and_read(fig, path, *, equal_aspect=False):
    """Write ``fig`` (:func:`save_figure`), close it, and read its layout as a reader would.

    Returns
    -------
    png : bytes
        The file written.
    problems : list of str
        What does not read cleanly
        (:func:`hodolib.edition.figure_layout.layout_problems`); empty if nothing.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt, tempfile, pathlib
    >>> fig, ax = plt.subplots()
    >>> _ = ax.plot([0, 1], [1, 0])
    >>> png, problems = save_and_read(fig, pathlib.Path(tempfile.mkdtemp()) / "a.png")
    >>> problems
    []
    """
    import matplotlib.pyplot as plt

    from hodolib.edition.figure_layout import layout_problems

    png = save_figure(fig, path, equal_aspect=equal_aspect)
    plt.close(fig)
    layout = json.loads(Path(path).with_suffix(".layout.json").read_text(encoding="utf-8"))
    return png, layout_problems(layout, equal_aspect=equal_aspect)


def _rounded(x):
    """Floats to three decimals, so that the layout file does not churn in the last bits."""
    if isinstance(x, float):
        return round(x, 3)
    if isinstance(x, dict):
        return {k: _rounded(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_rounded(v) for v in x]
    return x


def draw_conic(ax, points, *, height=0.0, **style):
    """Draw a curve of the orbital plane (a conic, an orbit arc) from its points.

    Parameters
    ----------
    ax : matplotlib.axes.Axes or mpl_toolkits.mplot3d.Axes3D
        Target axes.
    points : array_like, shape (n, 2) or (n, 3)
        Points along the curve, e.g. positions from :func:`hodolib.twobody.conics.perifocal_state`.
        Planar points on 3-D axes are drawn in the plane ``z = height`` (the physical
        plane of the orbits at the default 0).
    height : float
        Height of planar points on 3-D axes.
    **style
        Passed to ``ax.plot``.

    Returns
    -------
    matplotlib.lines.Line2D

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> t = np.linspace(0, 2 * np.pi, 50)
    >>> ax = plt.figure().add_subplot(projection="3d")
    >>> line = draw_conic(ax, np.stack([np.cos(t), np.sin(t)], axis=-1), color="k")
    >>> float(line.get_data_3d()[2].max())
    0.0
    >>> plt.close("all")
    """
    import numpy as np

    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] not in (2, 3):
        raise ValueError(f"points must have shape (n, 2) or (n, 3); got shape {pts.shape}")
    if getattr(ax, "name", "") == "3d":
        z = pts[:, 2] if pts.shape[1] == 3 else np.full(len(pts), float(height))
        (line,) = ax.plot(pts[:, 0], pts[:, 1], z, **style)
    else:
        (line,) = ax.plot(pts[:, 0], pts[:, 1], **style)
    return line


def draw_cone(ax, grid, **style):
    """Draw a surface of the configuration space (a cone) sampled on a grid of points.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.Axes3D
        Target axes.
    grid : array_like, shape (m, n, 3)
        Surface points, e.g. :func:`hodolib.busemann.configuration_space.associated_cone` on a mesh
        of heights and azimuths.
    **style
        Passed to ``ax.plot_surface``; by default a translucent, unshaded surface with
        no edges, so that curves and points behind it stay visible.

    Returns
    -------
    mpl_toolkits.mplot3d.art3d.Poly3DCollection

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> s, psi = np.meshgrid(np.linspace(0, 1, 5), np.linspace(0, 2 * np.pi, 9))
    >>> grid = np.stack([s * np.cos(psi), s * np.sin(psi), s], axis=-1)
    >>> ax = plt.figure().add_subplot(projection="3d")
    >>> draw_cone(ax, grid, color="C0").get_alpha()
    0.2
    >>> plt.close("all")
    """
    import numpy as np

    g = np.asarray(grid, dtype=float)
    if g.ndim != 3 or g.shape[2] != 3:
        raise ValueError(f"grid must have shape (m, n, 3); got shape {g.shape}")
    options = {"alpha": 0.2, "linewidth": 0, "shade": False, "antialiased": True}
    options.update(style)
    return ax.plot_surface(g[..., 0], g[..., 1], g[..., 2], **options)


def equal_aspect_3d(ax, points, *, zoom=1.0):
    """Give 3-D axes one scale on all three axes, fitted to ``points``.

    In the configuration space angles carry meaning (the 45° cones); equal scales keep
    them true on the page.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.Axes3D
        Target axes.
    points : array_like, shape (..., 3)
        Points that must be in view.
    zoom : float
        Magnification of the box in the axes (matplotlib's default leaves a wide margin
        around a 3-D box).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> ax = plt.figure().add_subplot(projection="3d")
    >>> equal_aspect_3d(ax, [[0, 0, 0], [2, 1, 1]])
    >>> aspect = ax.get_box_aspect()
    >>> [round(float(v / aspect[2]), 12) for v in aspect]
    [2.0, 1.0, 1.0]
    >>> plt.close("all")
    """
    import numpy as np

    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    span = np.where(hi > lo, hi - lo, 1.0)
    ax.set_xlim(lo[0], lo[0] + span[0])
    ax.set_ylim(lo[1], lo[1] + span[1])
    ax.set_zlim(lo[2], lo[2] + span[2])
    ax.set_box_aspect(tuple(span / span.max()), zoom=zoom)


def draw_angle(ax, vertex, start, end, radius, *, label=None, label_radius=None, **style):
    """Mark the plane angle at ``vertex`` turning counterclockwise from ``start`` to ``end``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Target (2-D) axes.
    vertex : array_like, shape (2,)
        Apex of the angle.
    start, end : array_like, shape (2,)
        Directions of its two sides (any length). A negative (clockwise) angle is drawn
        when the counterclockwise turn from ``start`` to ``end`` exceeds 180°.
    radius : float
        Radius of the arc, in data units.
    label : str, optional
        Text placed at the middle of the arc, at ``label_radius`` (default 1.35 radius).
    **style
        Passed to ``ax.plot`` for the arc.

    Returns
    -------
    float
        The signed angle drawn, radians, in (-π, π].

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> round(draw_angle(ax, [0, 0], [1, 0], [0, 1], 0.2, label="a"), 12)
    1.570796326795
    >>> round(draw_angle(ax, [0, 0], [0, 1], [1, 0], 0.2), 12)
    -1.570796326795
    >>> plt.close("all")
    """
    import numpy as np

    v = np.asarray(vertex, dtype=float)
    a0 = np.arctan2(start[1], start[0])
    turn = float(np.angle(np.exp(1j * (np.arctan2(end[1], end[0]) - a0))))
    t = a0 + turn * np.linspace(0.0, 1.0, 60)
    ax.plot(v[0] + radius * np.cos(t), v[1] + radius * np.sin(t), **style)
    if label is not None:
        rl = 1.35 * radius if label_radius is None else label_radius
        mid = a0 + 0.5 * turn
        ax.text(v[0] + rl * np.cos(mid), v[1] + rl * np.sin(mid), label, ha="center", va="center")
    return turn


def draw_facets(ax, points, triangles, colors, *, light=(0.3, -0.5, 0.8), **style):
    """Draw triangles of a surface in 3-D (a convex hull's facets), flat-shaded.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.Axes3D
        Target axes.
    points : array_like, shape (n, 3)
        Vertex coordinates.
    triangles : array_like of int, shape (m, 3)
        Vertex indices of each triangle (e.g. ``ConvexHull.simplices``).
    colors : sequence of colours, length m, or one colour
        Base colour of each triangle; it is darkened by the angle to ``light`` so the
        shape reads without a lighting model (matplotlib has none for polygons).
    light : array_like, shape (3,)
        Direction toward the light.
    **style
        Passed to :class:`mpl_toolkits.mplot3d.art3d.Poly3DCollection`.

    Returns
    -------
    mpl_toolkits.mplot3d.art3d.Poly3DCollection

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> ax = plt.figure().add_subplot(projection="3d")
    >>> pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    >>> tris = np.array([[0, 1, 2], [0, 1, 3]])
    >>> draw_facets(ax, pts, tris, "C0").get_facecolor().shape
    (2, 4)
    >>> plt.close("all")
    """
    import numpy as np
    from matplotlib.colors import to_rgba_array
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    pts = np.asarray(points, dtype=float)
    tri = np.asarray(triangles)
    corners = pts[tri]
    normal = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-300)
    towards = np.asarray(light, dtype=float) / np.linalg.norm(light)
    # Two-sided shading: a facet's orientation in ``triangles`` carries no meaning.
    shade = 0.55 + 0.45 * np.abs(normal @ towards)
    rgba = np.broadcast_to(to_rgba_array(colors), (len(tri), 4)).copy()
    rgba[:, :3] *= shade[:, None]
    options = {"linewidths": 0.0, "edgecolors": "none"}
    options.update(style)
    collection = Poly3DCollection(corners, facecolors=rgba, **options)
    ax.add_collection3d(collection)
    return collection


def draw_vector(ax, tail, vector, *, label=None, head=0.06, label_shift=(0.0, 0.0, 0.0), **style):
    """Draw a vector (a position, a unit vector of a frame) as an arrow from ``tail``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes or mpl_toolkits.mplot3d.Axes3D
        Target axes; 2-D axes take 2-D vectors, 3-D axes 3-D ones.
    tail, vector : array_like, shape (2,) or (3,)
        Start of the arrow and the vector itself, in data units.
    label : str, optional
        Text placed just beyond the tip, shifted by ``label_shift`` (data units).
    head : float
        Length of the arrow head, in data units (the same for every arrow of a figure,
        whatever its length).
    **style
        Passed to ``ax.quiver`` (3-D) or as ``arrowprops`` to ``ax.annotate`` (2-D).

    Returns
    -------
    artist
        The quiver (3-D) or annotation (2-D).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> ax = plt.figure().add_subplot(projection="3d")
    >>> q = draw_vector(ax, [0, 0, 0], [1.0, 0, 0], label="x", color="k")
    >>> [tuple(float(c) for c in text.get_position()) for text in ax.texts]
    [(1.0, 0.0)]
    >>> fig, ax2 = plt.subplots()
    >>> draw_vector(ax2, [0, 0], [0, 2.0], label="y").xy
    (0.0, 2.0)
    >>> plt.close("all")
    """
    import numpy as np

    p = np.asarray(tail, dtype=float)
    d = np.asarray(vector, dtype=float)
    if p.shape != d.shape or p.shape not in ((2,), (3,)):
        raise ValueError(
            f"tail and vector must both have shape (2,) or (3,); got {p.shape} and {d.shape}"
        )
    length = float(np.linalg.norm(d))
    tip = p + d
    if getattr(ax, "name", "") == "3d":
        if d.shape != (3,):
            raise ValueError(f"3-D axes need 3-D vectors; got shape {d.shape}")
        ratio = min(head / length, 0.5) if length > 0 else 0.0
        artist = ax.quiver(*p, *d, arrow_length_ratio=ratio, **style)
        if label is not None:
            ax.text(*(tip + np.asarray(label_shift, dtype=float)), label, ha="center", va="center")
        return artist
    if d.shape != (2,):
        raise ValueError(f"2-D axes need 2-D vectors; got shape {d.shape}")
    props = {"arrowstyle": "-|>", "shrinkA": 0, "shrinkB": 0}
    props.update(style)
    artist = ax.annotate("", xy=(float(tip[0]), float(tip[1])), xytext=tuple(p), arrowprops=props)
    if label is not None:
        shift = np.asarray(label_shift, dtype=float)[:2]
        ax.text(*(tip + shift), label, ha="center", va="center")
    return artist


def draw_clockwise_angle(ax, vertex, start, angle, radius, *, label=None, **style):
    """Mark a plane angle turning *clockwise* from the direction ``start`` by ``angle``.

    Unlike :func:`draw_angle`, which draws the smaller turn between two directions, this
    draws the whole turn, so that an angle above 180° (a look angle measured against the
    motion, Eades's Figs. C.1, C.2) shows as such.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Target (2-D) axes.
    vertex, start : array_like, shape (2,)
        Apex of the angle and the direction it is measured from.
    angle : float
        The clockwise turn, radians, in [0, 2π).
    radius : float
        Radius of the arc, in data units.
    label : str, optional
        Text placed at the middle of the arc, at 1.35 radius.
    **style
        Passed to ``ax.plot``.

    Returns
    -------
    ndarray, shape (2,)
        The unit direction at the end of the turn.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> fig, ax = plt.subplots()
    >>> np.round(draw_clockwise_angle(ax, [0, 0], [0, 1], 0.5 * np.pi, 0.2), 12) + 0.0
    array([1., 0.])
    >>> np.round(draw_clockwise_angle(ax, [0, 0], [0, 1], 1.5 * np.pi, 0.2), 12) + 0.0
    array([-1.,  0.])
    >>> plt.close("all")
    """
    import numpy as np

    if not 0.0 <= angle < 2.0 * np.pi:
        raise ValueError(f"angle must be in [0, 2 pi); got {angle}")
    v = np.asarray(vertex, dtype=float)
    a0 = np.arctan2(start[1], start[0])
    t = a0 - angle * np.linspace(0.0, 1.0, 90)
    ax.plot(v[0] + radius * np.cos(t), v[1] + radius * np.sin(t), **style)
    if label is not None:
        mid = a0 - 0.5 * angle
        ax.text(
            v[0] + 1.35 * radius * np.cos(mid),
            v[1] + 1.35 * radius * np.sin(mid),
            label,
            ha="center",
            va="center",
        )
    return np.array([np.cos(t[-1]), np.sin(t[-1])])
