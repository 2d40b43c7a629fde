"""Pictures of cablerank's results with matplotlib (``pip install 'cablerank[plot]'``).

- ``map(result)``: the robustness map (``cablerank.map``) as a heat map of the certified
  lower bound of the best CC's index, the best-CC regions outlined and numbered;
- ``robot(robot, pose, cc=None)``: the robot in 3D, the CC's cables taut and the others
  slack;
- ``equilibria(robot, result)``: the robot drawn at each equilibrium of ``Robot.fk``, its
  taut cables solid and the slack ones dashed, with the stability in the title;
- ``segments(result)``, ``timeline(result)``, ``index_along(ranking)``: the pictures of a
  path (``Robot.segments``, ``Robot.rank(path=...)``), as the SVG of ``to_svg()`` and
  ``cablerank segments|rank --path ... --plot`` draws them (same colours, same lanes).

Every function draws into ``ax`` (a new figure when None) and returns the Axes. The
numbers drawn are the core's results: certified enclosures (their lower bounds where one
number is drawn), validity intervals, and, for the geometry and the index curves, the
floating-point points the core provides for plots (``Path.points``,
``Robot.attachment_points``, ``PathRanking.index_samples``). Units: m; ``rpy`` in degrees.

>>> import cablerank, cablerank.plot
>>> robot = cablerank.Robot.load("examples/merlet2015-8cable.toml")
>>> ax = cablerank.plot.robot(robot, (0, 1, 2))        # the best CC at (0, 1, 2) taut
"""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

__all__ = ["colour", "equilibria", "index_along", "map", "robot", "segments", "timeline"]

# The palettes of the SVG pictures (crates/cablerank-cli/src/svg.rs, `colour`).
_STRONG = ("#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f", "#393b79", "#e6550d")
_LIGHT = ("#bf812d", "#ff9896", "#98df8a", "#ffbb78", "#c5b0d5", "#c49c94", "#f7b6d2", "#9edae5", "#dbdb8d", "#252525", "#6b6ecf", "#843c39")

#: Colours of the map's points that have no certified best index, by status.
STATUS_COLOURS = {"undecided": "#c8c8c8", "no_valid_cc": "#8c8c8c", "outside": "#ffffff", "not_computed": "#000000"}


def _pyplot() -> Any:
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("cablerank.plot needs matplotlib: pip install 'cablerank[plot]'") from e
    return plt


def colour(k: int, n: int) -> str:
    """The colour of the ``k``-th of ``n`` CCs (from 0), as in the SVG pictures: 12
    well-separated colours; up to 24, strong and light ones alternating; beyond, spread
    hues."""
    if n <= len(_STRONG):
        return _STRONG[k]
    if n <= 24:
        return _STRONG[(k // 2) % 12] if k % 2 == 0 else _LIGHT[(k // 2 + 6) % 12]
    import colorsys

    r, g, b = colorsys.hls_to_rgb(round(k * 360 / n) / 360, 0.38 if k % 2 == 0 else 0.55, 0.7)
    return "#{:02x}{:02x}{:02x}".format(round(255 * r), round(255 * g), round(255 * b))


def _rounded(x: float, up: bool, digits: int = 6) -> str:
    """``x`` with ``digits`` decimals, rounded outward (down for a lower bound, up for an
    upper one), so that the printed interval still holds the enclosure."""
    from decimal import ROUND_CEILING, ROUND_FLOOR, Decimal

    return str(Decimal(x).quantize(Decimal(1).scaleb(-digits), rounding=ROUND_CEILING if up else ROUND_FLOOR))


def _cc_name(cables: Sequence[int]) -> str:
    return " ".join(str(int(c)) for c in cables)


def _axes(ax: Any, projection: Optional[str] = None, figsize: Tuple[float, float] = (7.0, 5.0), layout: Optional[str] = None) -> Any:
    if ax is not None:
        if projection == "3d" and getattr(ax, "name", "") != "3d":
            raise ValueError("cablerank.plot.robot draws in 3D: give an Axes made with projection='3d', or ax=None")
        return ax
    plt = _pyplot()
    # layout="constrained" makes room for a legend and a colour bar beside the axes, so a
    # figure saved with the default settings keeps them whole.
    fig = plt.figure(figsize=figsize, layout=layout) if layout else plt.figure(figsize=figsize)
    return fig.add_subplot(projection=projection) if projection else fig.add_subplot()


def _edges(v: np.ndarray) -> np.ndarray:
    """Cell edges around grid values (midpoints; half a step beyond the ends)."""
    if len(v) == 1:
        return np.array([v[0] - 0.5, v[0] + 0.5])
    mid = (v[1:] + v[:-1]) / 2
    return np.concatenate([[v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]])


def map(result: Any, ax: Any = None, *, z_index: int = 0, kind: str = "index", labels: bool = True) -> Any:  # noqa: A001 - mirrors cablerank.map
    """The robustness map ``result`` (a ``cablerank.MapResult``) at its ``z_index``-th
    height, x to the right and y up, in metres, equal scale.

    ``kind="index"`` (default): each point coloured by the certified **lower bound** of its
    best CC's index (colour bar in m; points with status ``ok`` only); ``kind="cc"``: one
    discrete colour per best CC, with a legend. Either way the best-CC regions are outlined
    (black lines between points whose best CC differs) and, with ``labels``, each region is
    numbered with its CC in the legend. Points without a certified answer: ``undecided``
    hatched light grey, ``no_valid_cc`` grey, ``outside`` white, ``not_computed`` black (in
    the legend when present). Returns the Axes."""
    if kind not in ("index", "cc"):
        raise ValueError(f"kind: expected 'index' or 'cc', found {kind!r}")
    nz = result.shape[0]
    if not 0 <= z_index < nz:
        raise ValueError(f"z_index: expected 0 to {nz - 1} (the map has {nz} heights), found {z_index}")
    import matplotlib.colors as mcolors
    from matplotlib.collections import LineCollection, PolyCollection
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    ax = _axes(ax, figsize=(10.0, 5.6), layout="constrained")
    x, y = np.asarray(result.x, float), np.asarray(result.y, float)
    xe, ye = _edges(x), _edges(y)
    status = np.asarray(result.status[z_index])
    best = np.asarray(result.best_cc[z_index])
    lo = np.asarray(result.index_lo[z_index], float)
    ok = status == "ok"
    # Best CCs by number of points, largest first: region numbers and discrete colours.
    ids, counts = np.unique(best[best >= 0], return_counts=True)
    order = [int(i) for i in ids[np.argsort(-counts, kind="stable")]]
    cables_of: Dict[int, str] = {}
    for i in order:
        iy, ix = np.argwhere(best == i)[0]
        cables_of[i] = _cc_name(result.best_cables[z_index, iy, ix])
    legend: List[Any] = []
    if kind == "index":
        data = np.ma.masked_where(~ok, lo)
        mesh = ax.pcolormesh(xe, ye, data, cmap="viridis", shading="flat", vmin=0.0)
        bar = ax.figure.colorbar(mesh, ax=ax, pad=0.02)
        bar.set_label("best CC's index, certified lower bound (m)")
    else:
        codes = np.full(best.shape, np.nan)
        for k, i in enumerate(order):
            codes[(best == i) & ok] = k
        cmap = mcolors.ListedColormap([colour(k, len(order)) for k in range(len(order))] or ["#ffffff"])
        ax.pcolormesh(xe, ye, np.ma.masked_invalid(codes), cmap=cmap, vmin=-0.5, vmax=max(len(order), 1) - 0.5, shading="flat")
        legend += [Patch(facecolor=colour(k, len(order)), label=f"CC {cables_of[i]}") for k, i in enumerate(order)]
    # Points without a certified best index.
    for name, fill in STATUS_COLOURS.items():
        where = np.argwhere(status == name)
        if not len(where):
            continue
        cells = [[(xe[ix], ye[iy]), (xe[ix + 1], ye[iy]), (xe[ix + 1], ye[iy + 1]), (xe[ix], ye[iy + 1])] for iy, ix in where]
        hatch = "////" if name == "undecided" else None
        ax.add_collection(PolyCollection(cells, facecolors=fill, edgecolors="#707070" if hatch else fill, linewidths=0.0, hatch=hatch))
        legend.append(Patch(facecolor=fill, edgecolor="#707070", hatch=hatch, label=f"{name.replace('_', ' ')} ({len(where)})"))
    # Region boundaries: cell edges between different best CCs.
    segs = []
    for iy, ix in zip(*np.nonzero(best[:, 1:] != best[:, :-1])):
        segs.append([(xe[ix + 1], ye[iy]), (xe[ix + 1], ye[iy + 1])])
    for iy, ix in zip(*np.nonzero(best[1:, :] != best[:-1, :])):
        segs.append([(xe[ix], ye[iy + 1]), (xe[ix + 1], ye[iy + 1])])
    if segs:
        ax.add_collection(LineCollection(segs, colors="black", linewidths=0.9))
    if labels and order:
        for k, i in enumerate(order):
            pts = np.argwhere(best == i)
            c = pts.mean(axis=0)
            iy, ix = pts[np.argmin(((pts - c) ** 2).sum(axis=1))]  # the region's point nearest its centroid
            ax.text(x[ix], y[iy], str(k + 1), ha="center", va="center", fontsize=9, fontweight="bold", bbox=dict(boxstyle="round,pad=0.15", facecolor="white", edgecolor="black", linewidth=0.6))
        if kind == "index":
            legend = [Line2D([], [], linestyle="none", marker=f"${k + 1}$", markersize=8, color="black", label=f"CC {cables_of[i]}") for k, i in enumerate(order)] + legend
    ax.set_xlim(xe[0], xe[-1])
    ax.set_ylim(ye[0], ye[-1])
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{result.robot.name}: best CC and its index at z = {result.z[z_index]:g} m")
    if legend:
        # Left of the colour bar's label when there is one; constrained layout keeps both in
        # the saved figure.
        ax.legend(handles=legend, title="best CC regions" if order else None, fontsize=8, title_fontsize=8, loc="upper left", bbox_to_anchor=(1.30 if kind == "index" else 1.02, 1.0), borderaxespad=0.0, prop={"family": "monospace", "size": 8})
    return ax


def _hull2(p: np.ndarray) -> List[int]:
    """Indices of the convex hull of 2D points (monotone chain), counter-clockwise."""
    order = sorted(range(len(p)), key=lambda i: (p[i][0], p[i][1]))
    if len(order) < 3:
        return order

    def cross(o: int, a: int, b: int) -> float:
        return (p[a][0] - p[o][0]) * (p[b][1] - p[o][1]) - (p[a][1] - p[o][1]) * (p[b][0] - p[o][0])

    hull: List[int] = []
    for seq in (order, order[::-1]):
        start = len(hull)
        for i in seq:
            while len(hull) >= start + 2 and cross(hull[-2], hull[-1], i) <= 0:
                hull.pop()
            hull.append(i)
        hull.pop()
    return hull


def _hull_faces(p: np.ndarray) -> List[List[int]]:
    """The faces of the convex hull of a few 3D points, each as the indices of its corners
    in order (for drawing): every plane through three points with no point strictly on
    both sides is a face; its points' 2D hull gives the corners. Coplanar points give one
    face (a planar platform); fewer than 3 points none."""
    n = len(p)
    if n < 3:
        return []
    scale = float(np.ptp(p, axis=0).max()) or 1.0
    eps = 1e-9 * scale
    faces: List[List[int]] = []
    seen = set()
    for i in range(n):
        for j in range(i + 1, n):
            for k in range(j + 1, n):
                normal = np.cross(p[j] - p[i], p[k] - p[i])
                length = np.linalg.norm(normal)
                if length < eps * scale:
                    continue
                normal /= length
                side = (p - p[i]) @ normal
                if (side > eps).any() and (side < -eps).any():
                    continue
                on = tuple(int(q) for q in np.nonzero(np.abs(side) <= eps)[0])
                if on in seen:
                    continue
                seen.add(on)
                u = p[j] - p[i]
                u /= np.linalg.norm(u)
                v = np.cross(normal, u)
                pts = p[list(on)] - p[i]
                corners = _hull2(np.stack([pts @ u, pts @ v], axis=1))
                if len(corners) >= 3:
                    faces.append([on[c] for c in corners])
    return faces


def robot(robot: Any, pose: Sequence[float], cc: Optional[Sequence[int]] = None, ax: Any = None, *, rpy: Optional[Sequence[float]] = None) -> Any:
    """The robot in 3D at ``pose`` (x, y, z in m; ``rpy`` in degrees): anchors (numbered
    squares), the platform (the faces of the convex hull of its attachment points, in the
    world frame), the reference point C, and the cables, from
    anchor to attachment: those of the CC ``cc`` taut (solid, one colour per cable), the
    others slack (dashed grey). With ``cc=None``, the best CC by criterion 1 at the pose
    (``robot.rank(pose, index_only=True)``; when no CC is proven valid, every cable is drawn
    slack and the title says so). Equal scale on the three axes. ``ax`` must be a 3D Axes
    (``projection='3d'``) or None. Returns the Axes."""
    from matplotlib.lines import Line2D
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    pose = [float(v) for v in pose]
    if cc is None:
        ranking = robot.rank(pose, rpy=rpy, index_only=True)
        valid = [c for c in ranking.configurations if c.status == "valid"]
        taut = list(valid[0].cables) if valid else []
        what = f"best CC {_cc_name(taut)} (criterion 1)" if taut else "no CC proven valid: every cable slack"
    else:
        taut = [int(c) for c in cc]
        bad = [c for c in taut if not 1 <= c <= robot.num_cables]
        if bad or len(set(taut)) != len(taut):
            raise ValueError(f"cc: expected distinct cable numbers from 1 to {robot.num_cables}, found {list(cc)!r}")
        what = f"CC {_cc_name(taut)}"
    ax = _axes(ax, projection="3d", figsize=(8.0, 6.5))
    a = np.asarray(robot.anchors, float)
    b = np.asarray(robot.attachment_points(pose, rpy), float)
    m = len(a)
    for i in range(m):
        seg = np.stack([a[i], b[i]])
        if i + 1 in taut:
            ax.plot(seg[:, 0], seg[:, 1], seg[:, 2], color=colour(i, m), linewidth=2.0)
        else:
            ax.plot(seg[:, 0], seg[:, 1], seg[:, 2], color="#999999", linewidth=1.0, linestyle=(0, (5, 4)))
    ax.scatter(a[:, 0], a[:, 1], a[:, 2], marker="s", color="#222222", s=22, depthshade=False)
    # Anchor numbers; anchors closer than 2 % of the frame share one label ("3,4").
    size = float(np.ptp(a, axis=0).max()) or 1.0
    done = [False] * m
    for i in range(m):
        if done[i]:
            continue
        group = [j for j in range(i, m) if not done[j] and np.linalg.norm(a[j] - a[i]) < 0.02 * size]
        for j in group:
            done[j] = True
        ax.text(a[i, 0], a[i, 1], a[i, 2] + 0.03 * size, ",".join(str(j + 1) for j in group), fontsize=9, ha="center", va="bottom")
    # The platform: the faces of the convex hull of its attachment points.
    faces = _hull_faces(b)
    if faces:
        ax.add_collection3d(Poly3DCollection([b[f] for f in faces], facecolors="#d9d9d9", edgecolors="#333333", linewidths=0.8, alpha=0.55))
    ax.scatter(b[:, 0], b[:, 1], b[:, 2], color="#333333", s=8, depthshade=False)
    ax.scatter([pose[0]], [pose[1]], [pose[2]], marker="+", color="black", s=40, depthshade=False)
    pts = np.concatenate([a, b])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(min(lo[2], 0.0), hi[2])
    ax.set_box_aspect((hi[0] - lo[0], hi[1] - lo[1], hi[2] - min(lo[2], 0.0)))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.set_title(f"{robot.name} at ({', '.join(f'{v:g}' for v in pose)}): {what}", fontsize=10)
    handles = [Line2D([], [], color=colour(taut[0] - 1, m) if taut else "#999999", linewidth=2.0, label="taut (the CC's cables)"), Line2D([], [], color="#999999", linewidth=1.0, linestyle=(0, (5, 4)), label="slack")]
    ax.legend(handles=handles, loc="upper left", fontsize=8)
    return ax


def _valid_somewhere(result: Any) -> List[Any]:
    return [c for c in result.configurations if c.intervals]


def _plane(points: np.ndarray) -> Tuple[int, int]:
    """The two plotted coordinates, as in the SVG: x, y unless z varies more than one of
    them (then the two of largest extent, in their order)."""
    e = points.max(axis=0) - points.min(axis=0)
    if e[2] > e[0] or e[2] > e[1]:
        return (0, 2) if e[0] >= e[1] else (1, 2)
    return (0, 1)


def segments(result: Any, ax: Any = None) -> Any:
    """The path of ``result`` (a ``PathSegments`` from ``Robot.segments`` or a
    ``PathRanking`` from ``Robot.rank(path=...)``) in its plane (x, y, or the two
    coordinates of largest extent), with each CC valid somewhere drawn along its validity
    intervals, offset outwards by one lane per CC (concentric arcs on a circle: the paper's
    Figure 2); stretches too short to see as a ringed dot; the start ``t = t0`` marked.
    Equal scale; legend of the CCs, in the SVG's colours. Returns the Axes."""
    from matplotlib.lines import Line2D

    ax = _axes(ax, figsize=(8.0, 6.0))
    path = result.path
    t0, t1 = path.range
    ts = np.linspace(t0, t1, 721)
    p3 = np.asarray(path.points(list(ts)))
    ia, ib = _plane(p3)
    p = p3[:, [ia, ib]]
    span = float(max(np.ptp(p[:, 0]), np.ptp(p[:, 1]), 1e-9))
    ccs = _valid_somewhere(result)
    n = len(ccs)
    lane = span * min(0.02, 0.3 / max(n, 1))
    centre = (p.min(axis=0) + p.max(axis=0)) / 2

    def at(t: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        q = np.asarray(path.points(list(np.clip(t, t0, t1))))[:, [ia, ib]]
        h = (t1 - t0) * 1e-5
        d = np.asarray(path.points(list(np.clip(t + h, t0, t1))))[:, [ia, ib]] - np.asarray(path.points(list(np.clip(t - h, t0, t1))))[:, [ia, ib]]
        norm = np.hypot(d[:, 0], d[:, 1])
        norm[norm == 0] = 1.0
        return q, np.stack([-d[:, 1] / norm, d[:, 0] / norm], axis=1)

    q, nrm = at((ts[1:] + ts[:-1]) / 2)
    sign = -1.0 if float(((q - centre) * nrm).sum()) < 0 else 1.0
    ax.plot(p[:, 0], p[:, 1], color="black", linewidth=1.2)
    handles = []
    for k, c in enumerate(ccs):
        col = colour(k, n)
        off = sign * lane * (k + 1)
        for (a, _), (_, b) in c.intervals:
            m = max(2, int(np.ceil((b - a) / (t1 - t0) * 720)) + 1)
            q, nrm = at(np.linspace(a, b, m))
            xy = q + off * nrm
            if np.hypot(*(xy[-1] - xy[0])) < span * 4e-3 and np.abs(np.diff(xy, axis=0)).sum() < span * 4e-3:
                mid = xy[len(xy) // 2]
                ax.plot([mid[0]], [mid[1]], marker="o", markersize=4, color=col)
                ax.plot([mid[0]], [mid[1]], marker="o", markersize=9, markerfacecolor="none", markeredgecolor=col, markeredgewidth=0.8)
            else:
                ax.plot(xy[:, 0], xy[:, 1], color=col, linewidth=2.2, solid_capstyle="butt")
        handles.append(Line2D([], [], color=col, linewidth=3, label=f"CC {_cc_name(c.cables)}"))
    # The start, labelled on the inner side (away from the lanes).
    ax.plot([p[0, 0]], [p[0, 1]], marker="o", color="black", markersize=4)
    _, n0 = at(np.array([t0]))
    inner = -sign * n0[0]
    ha = "left" if inner[0] > 0.3 else "right" if inner[0] < -0.3 else "center"
    ax.annotate(f"t = {t0:g}", p[0], xytext=(10 * inner[0], 10 * inner[1]), textcoords="offset points", ha=ha, va="center", fontsize=9)
    pad = lane * (n + 2)
    ax.set_xlim(p[:, 0].min() - pad, p[:, 0].max() + pad)
    ax.set_ylim(p[:, 1].min() - pad, p[:, 1].max() + pad)
    ax.set_aspect("equal")
    names = "xyz"
    ax.set_xlabel(f"{names[ia]} (m)")
    ax.set_ylabel(f"{names[ib]} (m)")
    ax.set_title(f"valid stretches along {path.description}", fontsize=10)
    if handles:
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, title="lane k: k-th CC, inner to outer", title_fontsize=8, prop={"family": "monospace", "size": 8})
    else:
        ax.text(0.5, 0.5, "no CC is valid anywhere on the path", transform=ax.transAxes, ha="center")
    return ax


def timeline(result: Any, ax: Any = None, *, plan: Any = None) -> Any:
    """A timeline of ``result`` (``PathSegments`` or ``PathRanking``): the parameter t on
    the x axis, one row per CC valid somewhere (in the SVG's order and colours), a bar per
    validity interval (at least 0.4 % of the range wide, so that short ones show). With
    ``plan`` (a ``Plan`` of the same path), a first row shows its portions in the colours of
    their CCs. Returns the Axes."""
    ccs = _valid_somewhere(result)
    n = len(ccs)
    rows = n + (1 if plan is not None else 0)
    created = ax is None
    # Room for the title, the x axis and its label (about 1.3 in) above and below the rows.
    ax = _axes(ax, figsize=(8.0, 1.4 + 0.28 * max(rows, 1)))
    t0, t1 = result.path.range
    least = (t1 - t0) * 4e-3
    labels = []
    y = 0
    if plan is not None:
        index_of = {tuple(c.cables): k for k, c in enumerate(ccs)}
        portions = plan.portions
        spans = [(q["t"]["lo"], max(q["t"]["hi"] - q["t"]["lo"], least)) for q in portions]
        fills = [colour(index_of[tuple(q["cables"])], n) if tuple(q["cables"]) in index_of else "#444444" for q in portions]
        ax.broken_barh(spans, (y + 0.15, 0.7), facecolors=fills, edgecolors="black", linewidth=0.6)
        labels.append("plan")
        y += 1
    for k, c in enumerate(ccs):
        bars = []
        for (a, _), (_, b) in c.intervals:
            w = b - a
            bars.append(((a + b) / 2 - least / 2, least) if w < least else (a, w))
        ax.broken_barh(bars, (y + 0.2, 0.6), facecolors=colour(k, n))
        labels.append(f"CC {_cc_name(c.cables)}")
        y += 1
    ax.set_yticks(np.arange(rows) + 0.5)
    ax.set_yticklabels(labels, family="monospace", fontsize=8)
    ax.set_ylim(max(rows, 1), 0)
    ax.set_xlim(t0, t1)
    ax.set_xlabel("parameter t")
    ax.set_title("validity intervals along the path" if n else "no CC is valid anywhere on the path", fontsize=10)
    ax.grid(axis="x", color="#dddddd", linewidth=0.6)
    ax.set_axisbelow(True)
    if created:
        # A figure of its own: lay it out so that a plain savefig() keeps the title, the
        # row labels and the x axis inside the picture (issue 11).
        ax.figure.set_layout_engine("constrained")
    return ax


def index_along(ranking: Any, ax: Any = None, *, samples: int = 120) -> Any:
    """The index along the path of ``ranking`` (a ``PathRanking``): for each CC valid on the
    whole path, its pose index at ``samples + 1`` points (``ranking.index_samples``) against
    t, its certified path index (the lower bound) as a dashed line and its argmin as a dot;
    the legend gives the enclosure. Colours as in the other path pictures. Returns the
    Axes."""
    ax = _axes(ax, figsize=(8.0, 4.2))
    ccs = _valid_somewhere(ranking)
    pos = {tuple(c.cables): k for k, c in enumerate(ccs)}
    series = ranking.index_samples(samples)
    n = max(len(ccs), len(series))
    for k, s in enumerate(series):
        col = colour(pos.get(tuple(s["cables"]), k), n)
        e = s["path_index"]
        hi = "?" if e is None or e.hi is None else _rounded(e.hi, up=True)
        label = f"CC {_cc_name(s['cables'])}: path index in [{_rounded(e.lo, up=False)}, {hi}] m" if e is not None else f"CC {_cc_name(s['cables'])}"
        ax.plot(s["t"], s["index"], color=col, linewidth=1.5, label=label)
        if e is not None:
            ax.axhline(e.lo, color=col, linewidth=0.9, linestyle=(0, (5, 3)))
            if s["argmin_t"] is not None:
                ax.plot([s["argmin_t"]], [e.lo], marker="o", markersize=6, color=col, markeredgecolor="black", markeredgewidth=0.7)
    t0, t1 = ranking.path.range
    ax.set_xlim(t0, t1)
    ax.set_xlabel("parameter t")
    ax.set_ylabel("pose index (m)")
    if series:
        ax.set_title("index along the path (CCs valid on the whole path); dashed: certified path index, dot: argmin", fontsize=9)
        ax.legend(prop={"family": "monospace", "size": 8}, loc="upper center", bbox_to_anchor=(0.5, -0.16), borderaxespad=0.0)
    else:
        ax.set_title("index along the path", fontsize=10)
        ax.text(0.5, 0.5, "no CC is valid on the whole path", transform=ax.transAxes, ha="center")
    return ax


def equilibria(robot: Any, result: Dict[str, Any], *, max_plots: int = 6) -> List[Any]:
    """The robot at each equilibrium of ``result`` (the dictionary of ``Robot.fk``), one 3D
    Axes per equilibrium (at most ``max_plots``, in the order listed): the taut cables solid,
    the others dashed, the title giving the taut set and the stability. Positions and
    orientations drawn are the midpoints of the certified enclosures. Returns the Axes."""
    plt = _pyplot()
    eqs = list(result.get("equilibria", []))[: max(0, int(max_plots))]
    if not eqs:
        ax = _axes(None, projection="3d", figsize=(8.0, 6.5))
        state = "complete" if result.get("complete") else "not complete"
        ax.set_title(f"{robot.name}: no equilibrium found (search {state})", fontsize=10)
        return [ax]
    n = len(eqs)
    cols = min(n, 3)
    rows = (n + cols - 1) // cols
    fig = plt.figure(figsize=(5.5 * cols, 4.8 * rows))
    axes = []
    for k, e in enumerate(eqs):
        ax = fig.add_subplot(rows, cols, k + 1, projection="3d")
        pos = [0.5 * (x["lo"] + x["hi"]) for x in e["position"]]
        rpy = [0.5 * (x["lo"] + x["hi"]) for x in e["rpy_deg"]]
        robot_ax = globals()["robot"]
        robot_ax(robot, pos, cc=e["taut"], ax=ax, rpy=rpy)
        ax.set_title(f"taut {_cc_name(e['taut'])}: {e['stability']}", fontsize=9)
        axes.append(ax)
    return axes
