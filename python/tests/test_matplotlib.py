"""Layer: matplotlib pictures (`cablerank.plot`). Each picture is checked against the
result it draws: the heat map's values are the map's certified lower bounds, the regions'
outlines are where the best CC changes, every validity interval is one stretch and one
bar, the taut cables are the CC's; and each is saved as a PNG that is not blank."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

matplotlib = pytest.importorskip("matplotlib", reason="cablerank[plot] needs matplotlib (test.sh installs it)")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection, QuadMesh  # noqa: E402

import cablerank  # noqa: E402
import cablerank.plot as cp  # noqa: E402

POSE = (0.0, 1.0, 2.0)


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def small_map(robot: cablerank.Robot) -> cablerank.MapResult:
    # x = +-8 lies outside the anchors' range (+-7.3): those points are `outside`.
    return cablerank.map(robot, cablerank.Grid(x=(-8, 8, 17), y=(-4, 4, 9), z=2))


@pytest.fixture(scope="module")
def arc(robot: cablerank.Robot) -> cablerank.PathSegments:
    return robot.segments(cablerank.Path.parse("cos(t), sin(t), 2", 0.0, math.pi / 2))


@pytest.fixture(scope="module")
def circle_ranking(robot: cablerank.Robot) -> cablerank.PathRanking:
    return robot.rank(path=cablerank.Path.circle((1, 0, 2), 0.4))


def saved_png_is_not_blank(ax, path: Path) -> None:
    ax.figure.savefig(path, dpi=60)
    img = plt.imread(path)[..., :3]
    assert (img < 0.95).any(axis=-1).mean() > 0.05, f"{path.name} is almost blank"


def legend_texts(ax) -> list:
    leg = ax.get_legend()
    return [t.get_text() for t in leg.get_texts()] if leg else []


def test_map_heat_map_is_the_certified_lower_bound(small_map: cablerank.MapResult, tmp_path: Path) -> None:
    ax = cp.map(small_map)
    mesh = next(c for c in ax.collections if isinstance(c, QuadMesh))
    drawn = np.ma.masked_array(mesh.get_array()).reshape(small_map.shape[1:])
    ok = small_map.status[0] == "ok"
    assert ok.any() and (~ok).any()
    assert np.array_equal(np.ma.getmaskarray(drawn), ~ok)
    assert np.array_equal(drawn.compressed(), small_map.index_lo[0][ok])
    # One outline segment per pair of neighbouring points with different best CCs.
    best = small_map.best_cc[0]
    changes = int((best[:, 1:] != best[:, :-1]).sum() + (best[1:, :] != best[:-1, :]).sum())
    lines = [c for c in ax.collections if isinstance(c, LineCollection)]
    assert changes > 0 and sum(len(c.get_segments()) for c in lines) == changes
    # Every best CC is a numbered region in the legend; the outside points are listed.
    regions = {" ".join(map(str, row)) for row in small_map.best_cables[0].reshape(-1, 6) if row[0]}
    texts = legend_texts(ax)
    assert {t[3:] for t in texts if t.startswith("CC ")} == regions
    assert f"outside ({int((small_map.status[0] == 'outside').sum())})" in texts
    numbers = sorted(int(t.get_text()) for t in ax.texts)
    assert numbers == list(range(1, len(regions) + 1))
    assert ax.get_xlabel() == "x (m)" and ax.get_ylabel() == "y (m)"
    saved_png_is_not_blank(ax, tmp_path / "map.png")


def test_map_by_cc_and_bad_arguments(small_map: cablerank.MapResult, tmp_path: Path) -> None:
    ax = cp.map(small_map, kind="cc")
    assert not any(isinstance(c, QuadMesh) and c.colorbar for c in ax.collections)
    regions = {" ".join(map(str, row)) for row in small_map.best_cables[0].reshape(-1, 6) if row[0]}
    assert {t[3:] for t in legend_texts(ax) if t.startswith("CC ")} == regions
    saved_png_is_not_blank(ax, tmp_path / "map-cc.png")
    with pytest.raises(ValueError, match="kind"):
        cp.map(small_map, kind="heat")
    with pytest.raises(ValueError, match="z_index"):
        cp.map(small_map, z_index=1)


def test_map_shows_undecided_points_hatched(robot: cablerank.Robot) -> None:
    # A box budget of 1 leaves the index of every point undecided.
    m = cablerank.map(robot, cablerank.Grid(x=(-1, 1, 3), y=(0, 1, 2), z=2), max_boxes=1)
    undecided = int((m.status[0] == "undecided").sum())
    assert undecided > 0
    ax = cp.map(m)
    hatched = [c for c in ax.collections if isinstance(c, PolyCollection) and c.get_hatch()]
    assert len(hatched) == 1 and len(hatched[0].get_paths()) == undecided
    assert f"undecided ({undecided})" in legend_texts(ax)


def solid_and_dashed(ax):
    cables = [ln for ln in ax.lines if len(ln.get_xdata()) == 2]
    solid = [ln for ln in cables if ln.get_linestyle() == "-"]
    dashed = [ln for ln in cables if ln.get_linestyle() != "-"]
    return solid, dashed


def test_robot_draws_the_best_cc_taut(robot: cablerank.Robot, tmp_path: Path) -> None:
    best = next(c for c in robot.rank(POSE, index_only=True).configurations if c.status == "valid").cables
    ax = cp.robot(robot, POSE)
    assert ax.name == "3d"
    solid, dashed = solid_and_dashed(ax)
    assert len(solid) == 6 and len(dashed) == robot.num_cables - 6
    # Each taut cable runs from its anchor to its attachment point in the world frame.
    ends = robot.attachment_points(POSE)
    taut = []
    for ln in solid:
        x, y, z = ln.get_data_3d()
        i = int(np.argmin(np.linalg.norm(robot.anchors - [x[0], y[0], z[0]], axis=1)))
        assert np.allclose([x[1], y[1], z[1]], ends[i])
        taut.append(i + 1)
    assert sorted(taut) == best
    assert " ".join(map(str, best)) in ax.get_title()
    # Equal scale: the box aspect follows the extents.
    lims = np.array([ax.get_xlim(), ax.get_ylim(), ax.get_zlim()])
    aspect = np.array(ax.get_box_aspect())
    assert np.allclose(aspect / aspect[0], (lims[:, 1] - lims[:, 0]) / (lims[0, 1] - lims[0, 0]))
    saved_png_is_not_blank(ax, tmp_path / "robot.png")


def test_robot_with_a_given_cc_and_bad_arguments(robot: cablerank.Robot) -> None:
    ax = cp.robot(robot, POSE, cc=[1, 2, 3, 4, 5, 6], rpy=(0, 0, 10))
    solid, _ = solid_and_dashed(ax)
    assert len(solid) == 6
    assert np.allclose(robot.attachment_points(POSE, (0, 0, 10)).mean(axis=0)[:2], POSE[:2], atol=0.1)
    with pytest.raises(ValueError, match="cc"):
        cp.robot(robot, POSE, cc=[1, 2, 3, 4, 5, 9])
    _, flat = plt.subplots()
    with pytest.raises(ValueError, match="3d"):
        cp.robot(robot, POSE, ax=flat)
    with pytest.raises(cablerank.PoseError):
        robot.attachment_points((0, 1))


def intervals_of(result) -> dict:
    return {" ".join(map(str, c.cables)): c.intervals for c in result.configurations if c.intervals}


def test_segments_one_stretch_per_interval(arc: cablerank.PathSegments, tmp_path: Path) -> None:
    ax = cp.segments(arc)
    expected = intervals_of(arc)
    assert [t[3:] for t in legend_texts(ax)] == list(expected)
    stretches = [ln for ln in ax.lines if ln.get_linewidth() == 2.2]
    dots = [ln for ln in ax.lines if ln.get_marker() == "o" and ln.get_markersize() == 4 and ln.get_color() != "black"]
    assert len(stretches) + len(dots) == sum(len(v) for v in expected.values())
    assert ax.get_aspect() == 1.0
    saved_png_is_not_blank(ax, tmp_path / "segments.png")


def test_segments_short_stretches_are_dots(robot: cablerank.Robot) -> None:
    full = robot.segments(cablerank.Path.circle((0, 0, 2), 1.0))
    ax = cp.segments(full)
    dots = [ln for ln in ax.lines if ln.get_marker() == "o" and ln.get_markersize() == 4 and ln.get_color() != "black"]
    assert dots, "the 0.1 mm stretch of CC 2 3 4 6 7 8 is drawn"


def test_timeline_one_bar_per_interval_and_the_plan(robot: cablerank.Robot, arc: cablerank.PathSegments, circle_ranking: cablerank.PathRanking, tmp_path: Path) -> None:
    ax = cp.timeline(arc)
    expected = intervals_of(arc)
    assert [t.get_text()[3:] for t in ax.get_yticklabels()] == list(expected)
    bars = sum(len(c.get_paths()) for c in ax.collections)
    assert bars == sum(len(v) for v in expected.values())
    saved_png_is_not_blank(ax, tmp_path / "timeline.png")
    plan = robot.plan(circle_ranking.path)
    ax = cp.timeline(circle_ranking, plan=plan)
    assert ax.get_yticklabels()[0].get_text() == "plan"
    assert len(ax.collections[0].get_paths()) == len(plan)


def test_index_along_the_path(robot: cablerank.Robot, circle_ranking: cablerank.PathRanking, tmp_path: Path) -> None:
    whole = [c for c in circle_ranking.configurations if c.valid_on_whole_path]
    series = circle_ranking.index_samples(8)
    assert [s["cables"] for s in series] == [c.cables for c in whole]
    # Each sample is the pose index that criterion 1 certifies at that point.
    s = series[0]
    assert len(s["t"]) == 9
    for t, v in list(zip(s["t"], s["index"]))[::4]:
        r = robot.reach(circle_ranking.path.points([t])[0], s["cables"], tol=1e-6, index_only=True)
        assert r.index.lo <= v <= r.index.hi
        assert s["path_index"].lo <= r.index.hi
    ax = cp.index_along(circle_ranking, samples=30)
    curves = [ln for ln in ax.lines if len(ln.get_xdata()) == 31]
    assert len(curves) == len(whole)
    for c, text in zip(whole, legend_texts(ax)):
        lo, hi = (float(v) for v in text.split("[")[1].split("]")[0].split(", "))
        assert lo <= c.index.lo and c.index.hi <= hi, (text, c.index)
    saved_png_is_not_blank(ax, tmp_path / "index.png")


def test_results_know_their_path(arc: cablerank.PathSegments, circle_ranking: cablerank.PathRanking, robot: cablerank.Robot) -> None:
    assert arc.path.description == "(cos(t), sin(t), 2)"
    assert circle_ranking.path.range == (0.0, math.nextafter(2 * math.pi, 7.0))  # the double above 2 pi
    assert robot.plan(circle_ranking.path).path.range == circle_ranking.path.range


def test_issue11_timeline_saved_with_default_settings_keeps_its_labels(arc: cablerank.PathSegments, tmp_path: Path) -> None:
    # Saved with a plain savefig(), the title, the row labels and the x axis used to be cut.
    for result in (arc, type("OneRow", (), {"path": arc.path, "configurations": [c for c in arc.configurations if c.intervals][:1]})()):
        ax = cp.timeline(result)
        fig = ax.figure
        fig.savefig(tmp_path / "timeline-default.png")
        renderer = fig.canvas.get_renderer()
        box = fig.bbox
        lo, hi = ax.get_xlim()
        texts = [ax.title, ax.xaxis.label, *ax.get_yticklabels()]
        texts += [t for t, x in zip(ax.get_xticklabels(), ax.get_xticks()) if lo <= x <= hi]
        for t in texts:
            if not t.get_text():
                continue
            e = t.get_window_extent(renderer)
            assert box.x0 - 0.5 <= e.x0 and e.x1 <= box.x1 + 0.5 and box.y0 - 0.5 <= e.y0 and e.y1 <= box.y1 + 0.5, t.get_text()


@pytest.mark.parametrize("kind", ["index", "cc"])
def test_map_saved_with_default_settings_keeps_its_legend_and_labels(small_map: cablerank.MapResult, tmp_path: Path, kind: str) -> None:
    ax = cp.map(small_map, kind=kind)
    fig = ax.figure
    fig.savefig(tmp_path / "m.png")  # default settings: no bbox_inches="tight"
    renderer = fig.canvas.get_renderer()
    page = fig.bbox
    for artist in [ax.get_legend(), ax.xaxis.label, ax.yaxis.label, ax.title]:
        bb = artist.get_window_extent(renderer)
        assert page.x0 - 1 <= bb.x0 and bb.x1 <= page.x1 + 1 and page.y0 - 1 <= bb.y0 and bb.y1 <= page.y1 + 1, f"{artist} is cut: {bb} outside {page}"
