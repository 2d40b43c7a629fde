"""Layer: paths (`Path`, `Robot.segments`, `Robot.rank(path=...)`) on the paper's arc."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

import cablerank

ARC = ("cos(t), sin(t), 2", 0.0, math.pi / 2)


@pytest.fixture(scope="module")
def arc() -> cablerank.Path:
    return cablerank.Path.parse(*ARC)


def test_paths_from_expressions_and_shapes(arc: cablerank.Path) -> None:
    assert arc.range == (0.0, math.pi / 2)
    assert np.allclose(arc.points([0.0, math.pi / 2]), [[1, 0, 2], [0, 1, 2]], atol=1e-15)
    c = cablerank.Path.circle((1, 0, 2), 0.4)
    assert c.range[0] == 0.0 and abs(c.range[1] - 2 * math.pi) < 1e-15
    a = cablerank.Path.circle((1, 0, 2), 0.4, 0.0, 1.0)
    assert a.range == (0.0, 1.0)
    s = cablerank.Path.segment((0, 0, 1), (1, 0, 1))
    assert s.range == (0.0, 1.0)
    assert cablerank.Path.polyline([[0, 0, 1], [1, 0, 1], [1, 1, 1]]).range == (0.0, 2.0)
    assert cablerank.Path.spline([[0, 0, 1], [1, 0, 1], [1, 1, 1]]).range == (0.0, 2.0)
    assert "Path(" in repr(arc)


def test_bad_paths_raise_argument_errors() -> None:
    with pytest.raises(cablerank.ArgumentError, match="column"):
        cablerank.Path.parse("cos(t), sin(t, 2", 0, 1)
    with pytest.raises(cablerank.ArgumentError, match="empty"):
        cablerank.Path.parse("t, t, 2", 1, 1)
    with pytest.raises(cablerank.ArgumentError):
        cablerank.Path.circle((1, 0, 2), -0.4)
    with pytest.raises(cablerank.ArgumentError):
        cablerank.Path.circle((1, 0, 2), 0.4, 0.0)


def test_segments_on_the_arc(robot: cablerank.Robot, arc: cablerank.Path) -> None:
    s = robot.segments(arc)
    assert len(s) == 28 and len(s.configurations) == 28
    somewhere = [c for c in s.configurations if c.valid_somewhere]
    assert len(somewhere) == 10
    for c in somewhere:
        for (a, b), (x, y) in c.intervals:
            assert a <= b <= x <= y
    d = s.to_dict()
    assert d["configurations"][0]["cables"] == [1, 2, 3, 4, 5, 6]
    assert len(d["configurations"]) == 28


def test_rank_along_the_arc(robot: cablerank.Robot, arc: cablerank.Path) -> None:
    r = robot.rank(path=arc)
    assert isinstance(r, cablerank.PathRanking) and len(r) == 28
    whole = [c for c in r.configurations if c.valid_on_whole_path]
    assert whole, "some CC is valid on the whole arc"
    for c in whole:
        assert c.certified and c.reason is None
        i = c.index
        assert i is not None and i.hi is not None and i.hi - i.lo <= 1e-9
        lo, hi = c.argmin_t
        assert 0.0 <= lo <= hi <= math.pi / 2
        t, ends = c.witness
        assert ends.shape == (2, 3) and lo <= t <= hi
        # every witness end within index.hi of c(t) (floating-point re-check)
        p = arc.points([t])[0]
        assert np.all(np.linalg.norm(ends - p, axis=1) <= i.hi + 1e-12)
        # the path index never exceeds the pose index at the argmin
        pose = robot.reach(p, c.cables, index_only=True)
        assert i.lo <= pose.index.hi + 1e-12
        assert c.limiting["kind"] in ("tension", "singularity")
    for c in r.configurations:
        if not c.valid_on_whole_path:
            assert c.index is None and c.argmin_t is None
    # one CC, and the same numbers as the CLI's JSON
    one = robot.rank(path=arc, cables=whole[0].cables)
    assert len(one) == 1 and one.configurations[0].index == whole[0].index
    out = subprocess.run(
        [sys.executable, "-m", "cablerank", "rank", str(cablerank_example()), "--path", ARC[0], "--t", "0:pi/2",
         "--cc", ",".join(map(str, whole[0].cables)), "--json"],
        capture_output=True, text=True, check=True,
    ).stdout
    assert json.loads(out)["configurations"][0]["index"] == one.to_dict()["configurations"][0]["index"]


def cablerank_example():
    from conftest import EXAMPLE

    return EXAMPLE


def test_rank_needs_a_pose_or_a_path(robot: cablerank.Robot, arc: cablerank.Path) -> None:
    with pytest.raises(cablerank.ArgumentError):
        robot.rank()
    with pytest.raises(cablerank.ArgumentError):
        robot.rank((0, 1, 2), path=arc)
    with pytest.raises(cablerank.ConfigurationError):
        robot.rank(path=arc, cables=[1, 2, 3])
    leaving = cablerank.Path.segment((0, 0, 2), (50, 0, 2))
    with pytest.raises(cablerank.PoseError):
        robot.segments(leaving)


def test_plan_on_the_circle(robot: cablerank.Robot) -> None:
    circle = cablerank.Path.circle((1, 0, 2), 0.4)
    p = robot.plan(circle, slack_margin=0.02)
    assert p.certified and len(p) >= 1
    portions = p.portions
    assert portions[0]["t"]["lo"] == 0.0 and portions[-1]["t"]["hi"] == circle.range[1]
    for a, b in zip(portions, portions[1:]):
        assert a["t"]["hi"] == b["t"]["lo"] and a["cables"] != b["cables"]
    for q in portions:
        assert q["valid_on_whole_portion"]
        assert q["index"]["lo"] >= p.index.lo
        for s in q["slack_cables"]:
            assert abs(s["command"] - s["max_length"] - 0.02) < 1e-12
    assert p.to_dict()["portions"] == portions
    with pytest.raises(cablerank.ArgumentError):
        robot.plan(circle, grid=0)
