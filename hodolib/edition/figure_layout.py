"""What a reader sees of a figure's layout, measured from matplotlib's own renderer.

A regenerated figure can be right in every number and still fail its reader: two labels
printed over one another, a tick label cut off at the edge, a legend over the curve it
explains, the data squeezed into a strip of an empty panel, an ellipse of axes 1:2 drawn
round. :func:`layout_report` measures these on the drawn figure, from the extents the
renderer gives each text and each axes; :func:`layout_problems` turns a report into the
list of what is wrong. Every figure file of the book is written with its report beside it
(``fig-<number>.layout.json``), and the test suite reads the whole committed set.
"""

import itertools

import numpy as np

__all__ = ["MIN_DATA_SHARE", "layout_problems", "layout_report"]

#: The smallest share of a panel's width and of its height that its data must span.
MIN_DATA_SHARE = 0.5

# Overlaps and overhangs smaller than this many pixels (at the saved resolution) are
# antialiasing, not collisions.
_SLACK = 1.0


def _drawn_texts(fig, renderer):
    """(description, bbox) of every text the renderer draws, legends taken whole."""
    from matplotlib.axis import Axis
    from matplotlib.legend import Legend
    from matplotlib.text import Text

    out = []
    legends = [a for a in fig.findobj(Legend) if a.get_visible()]
    skip = {id(t) for leg in legends for t in leg.findobj(Text)}
    for leg in legends:
        out.append(("legend", leg.get_window_extent(renderer)))
    for axis in fig.findobj(Axis):
        every = axis.get_major_ticks() + axis.get_minor_ticks()
        skip |= {id(label) for tick in every for label in (tick.label1, tick.label2)}
        if axis.axes is None or not axis.axes.axison or not axis.get_visible():
            continue  # an axes drawn without its axes shows none of its tick labels
        # only the ticks inside the view are drawn; the others keep stale positions
        for tick in axis._update_ticks():
            for label in (tick.label1, tick.label2):
                if label.get_visible() and label.get_text().strip():
                    name = f"tick label {label.get_text()!r}"
                    out.append((name, label.get_window_extent(renderer)))
    for text in fig.findobj(Text):
        if id(text) in skip or not text.get_visible() or not text.get_text().strip():
            continue
        out.append((f"text {text.get_text()!r}", _extent(text, renderer)))
    return out


def _extent(text, renderer):
    """A text's drawn box; a text of a 3-D axes is measured where its projection puts it
    (between draws it keeps its 3-D coordinates, which are not display positions)."""
    from matplotlib import cbook
    from mpl_toolkits.mplot3d import art3d, proj3d

    if isinstance(text, art3d.Text3D) and text.axes is not None:
        x, y, _ = proj3d.proj_transform(*text.get_position_3d(), text.axes.M)
        with cbook._setattr_cm(text, _x=x, _y=y):
            return text.get_window_extent(renderer)
    return text.get_window_extent(renderer)


def _overlap(a, b):
    width = min(a.x1, b.x1) - max(a.x0, b.x0)
    height = min(a.y1, b.y1) - max(a.y0, b.y0)
    return width > _SLACK and height > _SLACK


def _data_points(ax):
    """Display coordinates of the plotted data of a 2-D axes (lines and scatter points)."""
    points = []
    for line in ax.get_lines():
        if line.get_visible() and len(line.get_xydata()):
            xy = line.get_transform().transform(line.get_xydata())
            if line.get_linestyle() not in ("None", "", " ", "none"):
                xy = _densified(xy)
            points.append(xy)
    for coll in ax.collections:
        offsets = coll.get_offsets()
        if coll.get_visible() and len(offsets):
            points.append(coll.get_offset_transform().transform(offsets))
    if not points:
        return np.empty((0, 2))
    pts = np.vstack(points)
    return pts[np.isfinite(pts).all(axis=1)]


def _densified(xy, spacing=2.0):
    """Points every ``spacing`` pixels along a drawn polyline, so that a legend over the
    middle of a long straight segment is seen to cover it."""
    xy = xy[np.isfinite(xy).all(axis=1)]
    if len(xy) < 2:
        return xy
    steps = np.maximum(np.ceil(np.linalg.norm(np.diff(xy, axis=0), axis=1) / spacing), 1)
    parts = [
        a + np.linspace(0.0, 1.0, int(k), endpoint=False)[:, None] * (b - a)
        for a, b, k in zip(xy[:-1], xy[1:], steps, strict=True)
    ]
    return np.vstack([*parts, xy[-1:]])


def layout_report(fig):
    """Measure a figure's layout: text collisions, overhangs, legends over data, fill.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        A figure on the Agg canvas, drawn as it will be saved (no tight bounding box).

    Returns
    -------
    dict
        ``overlaps``: pairs of texts whose boxes intersect; ``outside``: texts that leave
        the canvas; ``legends_over_data``: legends with plotted points beneath them (how
        many); ``panels``: for each 2-D axes, the shares of its width and height that its
        data span, and its aspect.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> _ = ax.plot([0, 1], [0, 1], label="a line")
    >>> _ = ax.legend(loc="lower right")
    >>> report = layout_report(fig)
    >>> report["overlaps"], report["outside"], report["legends_over_data"]
    ([], [], [])
    >>> [round(p["width_share"], 2) for p in report["panels"]]
    [0.91]
    >>> fig.text(0.5, 0.5, "x"), fig.text(0.5, 0.5, "y")  # doctest: +ELLIPSIS
    (...)
    >>> layout_report(fig)["overlaps"]
    [["text 'x'", "text 'y'"]]
    >>> plt.close(fig)
    """
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    canvas = fig.bbox
    texts = _drawn_texts(fig, renderer)
    overlaps = [[a, b] for (a, ba), (b, bb) in itertools.combinations(texts, 2) if _overlap(ba, bb)]
    outside = [
        name
        for name, box in texts
        if box.x0 < canvas.x0 - _SLACK
        or box.y0 < canvas.y0 - _SLACK
        or box.x1 > canvas.x1 + _SLACK
        or box.y1 > canvas.y1 + _SLACK
    ]
    legends, panels = [], []
    for k, ax in enumerate(fig.axes):
        if ax.name != "rectilinear" or not ax.get_visible() or not ax.axison:
            continue
        points = _data_points(ax)
        leg = ax.get_legend()
        if leg is not None and leg.get_visible() and len(points):
            box = leg.get_window_extent(renderer)
            under = (
                (points[:, 0] > box.x0)
                & (points[:, 0] < box.x1)
                & (points[:, 1] > box.y0)
                & (points[:, 1] < box.y1)
            )
            if under.any():
                legends.append({"axes": k, "points_under": int(under.sum())})
        frame = ax.bbox
        if len(points):
            inside = points[
                (points[:, 0] >= frame.x0 - _SLACK)
                & (points[:, 0] <= frame.x1 + _SLACK)
                & (points[:, 1] >= frame.y0 - _SLACK)
                & (points[:, 1] <= frame.y1 + _SLACK)
            ]
        else:
            inside = points
        span = np.ptp(inside, axis=0) if len(inside) else np.zeros(2)
        aspect = ax.get_aspect()
        panels.append(
            {
                "axes": k,
                "width_share": float(span[0] / frame.width),
                "height_share": float(span[1] / frame.height),
                "aspect": aspect if isinstance(aspect, str) else float(aspect),
                "has_data": bool(len(points)),
            }
        )
    return {
        "overlaps": overlaps,
        "outside": outside,
        "legends_over_data": legends,
        "panels": panels,
    }


def layout_problems(report, *, equal_aspect=False, min_share=MIN_DATA_SHARE):
    """What is wrong with a figure's layout, in words (empty when nothing is).

    Parameters
    ----------
    report : dict
        From :func:`layout_report`.
    equal_aspect : bool
        The figure shows shapes (ellipses, arches, orbits): every panel must have equal
        scales on its axes.
    min_share : float
        The smallest share of a panel's width and of its height its data must span.

    Examples
    --------
    >>> layout_problems({"overlaps": [["a", "b"]], "outside": [], "legends_over_data": [],
    ...                  "panels": [{"axes": 0, "width_share": 0.9, "height_share": 0.2,
    ...                              "aspect": "auto", "has_data": True}]},
    ...                 equal_aspect=True)  # doctest: +NORMALIZE_WHITESPACE
    ['a and b overlap', 'panel 0: its data span 20% of its height (at least 50%)',
     'panel 0: unequal scales on its axes (aspect auto)']
    """
    problems = [f"{a} and {b} overlap" for a, b in report["overlaps"]]
    problems += [f"{name} leaves the canvas" for name in report["outside"]]
    problems += [
        f"panel {leg['axes']}: the legend covers {leg['points_under']} plotted points"
        for leg in report["legends_over_data"]
    ]
    for p in report["panels"]:
        if not p["has_data"]:
            continue
        for side in ("width", "height"):
            share = p[f"{side}_share"]
            if share < min_share:
                problems.append(
                    f"panel {p['axes']}: its data span {share:.0%} of its {side} "
                    f"(at least {min_share:.0%})"
                )
        if equal_aspect and p["aspect"] != 1.0:
            problems.append(f"panel {p['axes']}: unequal scales on its axes (aspect {p['aspect']})")
    return problems
