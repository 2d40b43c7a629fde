"""Layer: criterion 1 (`Robot.rank`, `rank`, `reach`) against the shared vectors."""

from __future__ import annotations

import json
import threading
import time

import numpy as np
import pytest

import cablerank

POSE = (0.0, 1.0, 2.0)


def expected_distance(entry: dict, cond: cablerank.ConditionDistance) -> float:
    if cond.kind == "tension":
        return entry["tension_zero_distance"][str(cond.cable)]
    assert cond.kind == "singularity" and cond.cable is None
    return entry["singularity_distance"]


def test_every_criterion1_distance_within_1e_8(ranking: cablerank.Ranking, vectors: dict) -> None:
    expected = vectors["criterion1"]
    assert len(ranking.configurations) == len(expected)
    by_cables = {tuple(c.cables): c for c in ranking.configurations}
    for e in expected:
        got = by_cables[tuple(e["cables"])]
        assert got.status == "valid" and got.certified and got.reason is None
        conds = got.conditions
        assert [c.kind for c in conds] == ["tension"] * 6 + ["singularity"]
        assert [c.cable for c in conds[:6]] == got.cables
        for c in conds:
            want = expected_distance(e, c)
            d = c.distance
            assert c.certified, (got.cables, c.kind, c.cable, c.reason)
            assert d.hi is not None and d.hi - d.lo <= 1e-9
            assert abs(d.lo - want) <= 1e-8 and abs(d.hi - want) <= 1e-8, (got.cables, c, want)
        assert abs(got.index.lo - e["index"]) <= 1e-8


def test_ranking_order_and_limiting(ranking: cablerank.Ranking, robot: cablerank.Robot) -> None:
    los = [c.index.lo for c in ranking.configurations]
    assert los == sorted(los, reverse=True)
    assert ranking.order_certified in (True, False)
    assert len(ranking) == 4
    assert ranking.max_radius == robot.default_max_radius
    assert ranking.tol == 1e-9
    np.testing.assert_array_equal(ranking.pose, POSE)
    np.testing.assert_array_equal(ranking.rpy, [0.0, 0.0, 0.0])
    for cc in ranking.configurations:
        lim = cc.limiting
        assert lim is not None
        assert cc.index.hi == lim.distance.hi == min(c.distance.hi for c in cc.conditions)
        assert cc.index.lo == min(c.distance.lo for c in cc.conditions)
        assert cc.tensions is not None and np.all(cc.tensions.lo > 0)


def test_witnesses_certify_the_upper_bounds(ranking: cablerank.Ranking) -> None:
    c0 = np.array(POSE)
    for cc in ranking.configurations:
        for c in cc.conditions:
            w = c.witness
            assert w is not None and w.shape == (2, 3) and w.dtype == np.float64
            assert c.witness_kind in ("sign_change", "krawczyk")
            # Every point of the witness is within the upper bound of the pose.
            assert np.linalg.norm(w - c0, axis=1).max() <= c.distance.hi * (1 + 1e-12)
            assert c.boxes >= 0 and c.proven_degree >= 0


def test_to_dict_is_the_json_document(ranking: cablerank.Ranking, robot: cablerank.Robot) -> None:
    d = ranking.to_dict()
    assert json.loads(json.dumps(d)) == d
    assert set(d) >= {"robot", "pose", "max_radius", "tol", "order_certified", "configurations"}
    assert d["robot"]["name"] == robot.name and d["robot"]["num_cables"] == 8
    assert d["pose"]["position"] == list(POSE)
    assert d["max_radius"] == ranking.max_radius and d["tol"] == ranking.tol
    assert d["order_certified"] == ranking.order_certified
    assert len(d["configurations"]) == len(ranking.configurations)
    for dc, cc in zip(d["configurations"], ranking.configurations):
        assert dc == cc.to_dict()
        assert dc["cables"] == cc.cables and dc["status"] == cc.status
        assert dc["index"] == {"lo": cc.index.lo, "hi": cc.index.hi}
        assert dc["limiting"]["kind"] == cc.limiting.kind
        assert dc["limiting"].get("cable") == cc.limiting.cable
        for dk, c in zip(dc["conditions"], cc.conditions):
            assert dk == c.to_dict()
            assert dk["kind"] == c.kind and dk.get("cable") == c.cable
            assert dk["distance"] == {"lo": c.distance.lo, "hi": c.distance.hi}
            assert dk["witness"] == c.witness.tolist() and dk["witness_kind"] == c.witness_kind
            assert dk["boxes"] == c.boxes and dk["certified"] == c.certified


def test_reach_one_configuration(robot: cablerank.Robot, ranking: cablerank.Ranking) -> None:
    best = ranking.configurations[0]
    one = robot.reach(POSE, best.cables)
    assert one.to_dict() == best.to_dict()
    assert cablerank.reach(robot, POSE, best.cables).to_dict() == best.to_dict()
    assert cablerank.rank(robot, POSE).to_dict() == ranking.to_dict()


def test_invalid_configuration_has_no_distances(robot: cablerank.Robot) -> None:
    invalid = next(c for c in robot.ccs(POSE) if c.status == "invalid")
    r = robot.reach(POSE, invalid.cables)
    assert r.status == "invalid" and r.conditions == []


def test_small_radius_proves_a_lower_bound_only(robot: cablerank.Robot) -> None:
    r = robot.rank(POSE, max_radius=0.5, tol=1e-6)
    assert r.max_radius == 0.5
    for cc in r.configurations:
        assert cc.index.hi is None and cc.index.lo == 0.5 and cc.limiting is None
        for c in cc.conditions:
            assert c.distance.hi is None and c.witness is None and c.witness_kind is None
            assert c.distance.lo == 0.5 and c.certified
            assert c.distance.contains(1e6) and not c.distance.contains(0.4)
            assert c.distance.width == float("inf")


def test_box_budget_exhausted_is_not_certified(robot: cablerank.Robot) -> None:
    r = robot.rank(POSE, max_boxes=1)
    assert any(not c.certified for c in r.configurations)
    for cc in r.configurations:
        if not cc.certified:
            assert cc.reason


def test_enclosure_repr_and_eq(ranking: cablerank.Ranking) -> None:
    cc = ranking.configurations[0]
    assert cc.index == cc.limiting.distance
    assert repr(cc.index).startswith("Enclosure(lo=0.7")
    assert repr(cc).startswith("RankedConfiguration(cables=")
    assert repr(ranking) == f"Ranking(pose=(0, 1, 2), configurations=4, order_certified={ranking.order_certified})"


def test_rank_releases_the_gil(robot: cablerank.Robot) -> None:
    # While another thread is inside the core, this thread keeps running Python code: the
    # largest gap between its ticks during the call is a small part of the call. (A call of
    # a few tenths of a second, the ranking on a circle: one scheduling delay of the OS, some
    # milliseconds on a loaded machine, is then no part of what is measured.)
    span: list = []

    def work() -> None:
        t0 = time.perf_counter()
        robot.rank(path=cablerank.Path.circle((1.0, 0.0, 2.0), 0.4))
        span.extend([t0, time.perf_counter()])

    worker = threading.Thread(target=work)
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.0005)
    worker.join()
    t0, t1 = span
    inside = [t0] + [t for t in ticks if t0 < t < t1] + [t1]
    gap = max(b - a for a, b in zip(inside, inside[1:]))
    assert gap < 0.5 * (t1 - t0), (gap, t1 - t0)


def test_index_only_gives_the_same_index(robot: cablerank.Robot, ranking: cablerank.Ranking) -> None:
    fast = robot.rank(POSE, index_only=True)
    full = {tuple(c.cables): c for c in ranking.configurations}
    assert [c.cables for c in fast.configurations] == [c.cables for c in ranking.configurations]
    for c in fast.configurations:
        ref = full[tuple(c.cables)].index
        assert c.index.hi is not None and abs(c.index.lo - ref.lo) <= 1e-9 and abs(c.index.hi - ref.hi) <= 1e-9
        for k in c.conditions:
            # a condition is either enclosed tightly or proven farther than the index
            assert k.distance.hi is not None or k.distance.lo >= c.index.hi - 1e-12
