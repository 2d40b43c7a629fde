"""Layer: tension limits (SPEC section 1) and the tilt (SPEC section 7) from Python, checked
against numpy float solves and the unlimited results."""

from __future__ import annotations

import numpy as np
import pytest

import cablerank

POSE = (0.0, 1.0, 2.0)


def float_tensions(robot: cablerank.Robot, pos, cables) -> np.ndarray:
    """numpy solve of W_S tau = F at `pos` (R = I)."""
    a, b = robot.anchors, robot.attachments
    cols = []
    for c in cables:
        d = np.asarray(pos) + b[c - 1] - a[c - 1]
        u = d / np.linalg.norm(d)
        cols.append(np.concatenate([u, np.cross(b[c - 1], u)]))
    w = robot.mass * robot.gravity
    g = robot.center_of_mass
    f = np.concatenate([[0.0, 0.0, -w], np.cross(g, [0.0, 0.0, -w])])
    return np.linalg.solve(np.array(cols).T, f)


def test_limits_0_and_none_change_no_distance(robot: cablerank.Robot) -> None:
    plain = robot.rank(POSE)
    same = robot.rank(POSE, tension_min=0.0, tension_max=float("inf"))
    for a, b in zip(plain.configurations, same.configurations):
        assert a.cables == b.cables
        for x, y in zip(a.conditions, b.conditions):
            assert (x.distance.lo, x.distance.hi) == (y.distance.lo, y.distance.hi)


def test_validity_and_conditions_with_limits(robot: cablerank.Robot) -> None:
    limited = robot.with_tension_limits(0.5, 8.0)
    assert limited.tension_limits == [(0.5, 8.0)] * robot.num_cables
    ccs = limited.ccs(POSE)
    for cc in ccs:
        t = float_tensions(robot, POSE, cc.cables)
        inside = bool(np.all((t > 0.5) & (t < 8.0)))
        if cc.status == "valid":
            assert inside
        elif cc.status == "invalid":
            assert not inside
            cable, limit = cc.violation
            t_c = t[cc.cables.index(cable)]
            assert (limit == "min" and t_c < 0.5) or (limit == "max" and t_c > 8.0)
    r = robot.rank(POSE, tension_min=0.5, tension_max=8.0)
    valid = [c for c in r.configurations if c.status == "valid"]
    assert {tuple(c.cables) for c in valid} == {tuple(c.cables) for c in ccs if c.status == "valid"}
    for cc in valid:
        limits = [(c.limit, c.limit_value) for c in cc.conditions if c.kind == "tension"]
        assert limits.count(("min", 0.5)) == 6 and limits.count(("max", 8.0)) == 6
        d = cc.to_dict()
        assert {c.get("limit") for c in d["conditions"] if c["kind"] == "tension"} == {"min", "max"}


def test_load_and_from_arrays_take_limits(robot: cablerank.Robot, example_path) -> None:
    r = cablerank.Robot.load(example_path, tension_min=1.0)
    assert r.tension_limits[0] == (1.0, float("inf"))
    r2 = cablerank.Robot.from_arrays(robot.anchors, robot.attachments, robot.mass, tension_max=5.0)
    assert r2.tension_limits[0] == (0.0, 5.0)
    with pytest.raises(cablerank.ArgumentError, match="tension_max"):
        robot.with_tension_limits(9.0, 8.0)
    with pytest.raises(cablerank.ArgumentError, match="tension_min"):
        robot.rank(POSE, tension_min=-1.0)


def test_tilt_zero_is_the_index_and_a_tilt_lowers_it(robot: cablerank.Robot) -> None:
    plain = {tuple(c.cables): c.index for c in robot.rank(POSE).configurations}
    t0 = robot.rank(POSE, tilt=0.0, cables=[3, 4, 5, 6, 7, 8])["tilt"][0]
    idx = plain[(3, 4, 5, 6, 7, 8)]
    assert t0["index"]["lo"] <= idx.hi + 1e-12 and idx.lo <= t0["index"]["hi"] + 1e-12
    t1 = robot.rank(POSE, tilt=0.02, cables=[3, 4, 5, 6, 7, 8])["tilt"][0]
    assert t1["index"]["hi"] < t0["index"]["lo"]
    assert t1["witness"]["angle"] <= 0.02
    # along a path or over a surface: the carrier's tilt-tolerant index, ranked by it
    circle = cablerank.Path.circle((1.0, 0.0, 2.0), 0.4)
    cc = [1, 2, 5, 6, 7, 8]
    d = robot.rank(path=circle, cables=cc, tilt=0.002, max_boxes=400).to_dict()
    assert d["tilt"] == 0.002
    c = d["configurations"][0]
    t = c["tilt"]
    assert t["theta"] == 0.002
    assert t["index"]["lo"] <= t["index"]["hi"] <= c["index"]["hi"]
    assert t["witness"]["angle"] <= 0.002 and len(t["witness"]["ends"]) == 2
    # r(0) along the path is the path index
    plain_path = robot.rank(path=circle, cables=cc).configurations[0].to_dict()
    zero = robot.rank(path=circle, cables=cc, tilt=0.0).configurations[0].to_dict()
    assert zero["tilt"]["index"] == plain_path["index"]
    assert "tilt" not in plain_path
    # the rotation index is at a pose only: refused, never silently dropped
    with pytest.raises(cablerank.ArgumentError, match="rotation_index.*at a pose"):
        robot.rank(path=circle, rotation_index=True)


def test_limits_along_a_path(robot: cablerank.Robot) -> None:
    """`segments`, `rank(path=...)` and `plan` take the limits: 0 and none change nothing;
    with [0.5, 8] N every certified valid stretch keeps the numpy tensions within them."""
    circle = cablerank.Path.circle((1.0, 0.0, 2.0), 0.4)
    plain = robot.segments(circle).to_dict()
    assert robot.segments(circle, tension_min=0.0, tension_max=float("inf")).to_dict() == plain
    limited = robot.segments(circle, tension_min=0.5, tension_max=8.0).to_dict()
    ends = 0
    for cc in limited["configurations"]:
        for iv in cc["intervals"]:
            a, b = iv["start"]["hi"], iv["end"]["lo"]
            for t in np.linspace(a, b, 50)[1:-1]:
                pos = (1.0 + 0.4 * np.cos(t), 0.4 * np.sin(t), 2.0)
                tau = float_tensions(robot, pos, cc["cables"])
                assert np.all(tau > 0.5 - 1e-9) and np.all(tau < 8.0 + 1e-9), (cc["cables"], t)
            conds = iv["start"]["conditions"] + iv["end"]["conditions"]
            ends += sum(k.get("limit") == "max" for k in conds)
    assert ends >= 1
    small = cablerank.Path.circle((1.0, 0.0, 2.0), 0.2)
    by_option = robot.rank(path=small, tension_min=0.5, tension_max=8.0)
    whole = [c for c in by_option.configurations if c.valid_on_whole_path]
    assert len(whole) == 3
    assert all(c.index.hi < 0.06 for c in whole)
    plan = robot.plan(circle, tension_min=0.5, tension_max=8.0)
    assert plan.index.lo > 0.0


def test_criteria_2_and_3_take_limits(robot: cablerank.Robot) -> None:
    """`subcc` and `uncertain` take `tension_min` / `tension_max`: 0 and none change nothing; a
    maximum below the largest tension some model reaches (read off the unlimited run) is never
    proven met; the robot's own limits act as the options do."""
    cc = [3, 4, 5, 6, 7, 8]
    plain = robot.uncertain(POSE, cc=cc)["configurations"][0]
    zero = robot.uncertain(POSE, cc=cc, tension_min=0.0, tension_max=float("inf"))["configurations"][0]
    assert plain["verdict"] == zero["verdict"] == "robust"
    assert plain["tensions"] == zero["tensions"]
    hi = max(t["hi"] for t in plain["tensions"])
    k = max(range(6), key=lambda i: plain["tensions"][i]["hi"])
    nominal = float_tensions(robot, POSE, cc)[k]
    assert nominal < hi
    cap = 0.5 * (nominal + hi)
    r = robot.uncertain(POSE, cc=cc, tension_max=cap)["configurations"][0]
    assert r["verdict"] != "robust"
    same = robot.with_tension_limits(0.0, cap).uncertain(POSE, cc=cc)["configurations"][0]
    assert same["verdict"] == r["verdict"]
    if r["verdict"] == "not_robust":
        assert "above its maximum" in r["reason"]
    s = robot.subcc(POSE, cc=cc, tension_min=0.5, tension_max=8.0)
    assert s.to_dict()["robot"]["tension_limits"][0] == [0.5, 8.0]
    assert [c.verdict for c in s.configurations] == [c.verdict for c in robot.subcc(POSE, cc=cc).configurations]


def test_report_takes_limits(robot: cablerank.Robot) -> None:
    """The page states the limits and decides every criterion with them."""
    html = robot.report(POSE, tension_min=0.5, tension_max=8.0)
    assert "tension limits (N): [0.5, 8] for every cable" in html
    assert "tension limits (N)" not in robot.report(POSE)
