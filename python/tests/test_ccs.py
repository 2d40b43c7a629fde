"""Layer: statics at a pose (`Robot.ccs`, `configurations`, `tensions`)."""

from __future__ import annotations

import itertools
import json

import numpy as np
import pytest

import cablerank

POSE = (0.0, 1.0, 2.0)


def test_valid_ccs_at_0_1_2(robot: cablerank.Robot, vectors: dict) -> None:
    ccs = robot.ccs(POSE)
    assert len(ccs) == 28
    assert [c.cables for c in ccs] == [list(s) for s in itertools.combinations(range(1, 9), 6)]
    assert [c.cables for c in ccs if c.status == "valid"] == vectors["valid_ccs"]
    assert all(c.status in ("valid", "invalid") for c in ccs)


def test_tensions_are_certified_enclosures(robot: cablerank.Robot) -> None:
    for c in robot.ccs(POSE):
        t = c.tensions
        assert t is not None and len(t) == 6
        lo, hi = t.lo, t.hi
        assert lo.dtype == np.float64 and lo.shape == (6,) and hi.shape == (6,)
        assert np.all(lo <= hi)
        assert np.all(hi - lo <= 1e-9 * np.maximum(1.0, np.abs(hi)))
        assert np.all((lo <= t.mid) & (t.mid <= hi))
        if c.status == "valid":
            assert np.all(lo > 0) and c.reason is None
        else:
            assert np.any(hi < 0)
        assert c.det_sign in (-1, 1)


def test_tensions_balance_the_weight(robot: cablerank.Robot) -> None:
    # The vertical components of the cable forces carry the weight m g (N).
    c = robot.ccs(POSE)[0]
    rows = np.array(c.cables) - 1
    b = np.array(POSE) + robot.attachments[rows]
    u = robot.anchors[rows] - b
    u /= np.linalg.norm(u, axis=1)[:, None]
    assert float(np.dot(c.tensions.mid, u[:, 2])) == pytest.approx(robot.mass * robot.gravity, rel=1e-9)


def test_pose_as_list_tuple_or_array(robot: cablerank.Robot) -> None:
    ref = [c.to_dict() for c in robot.ccs(POSE)]
    for pose in ([0, 1, 2], np.array([0.0, 1.0, 2.0]), np.array([0, 1, 2], dtype=np.int32)):
        assert [c.to_dict() for c in robot.ccs(pose)] == ref
    assert [c.to_dict() for c in robot.ccs(POSE, rpy=(0, 0, 0))] == ref
    assert [c.to_dict() for c in cablerank.configurations(robot, POSE)] == ref


def test_rotation_changes_the_tensions(robot: cablerank.Robot) -> None:
    a = robot.ccs(POSE)[0].tensions
    b = robot.ccs(POSE, rpy=[0.0, 0.0, 5.0])[0].tensions
    assert a is not None and b is not None
    assert not np.allclose(a.mid, b.mid)


def test_single_configuration(robot: cablerank.Robot) -> None:
    ref = robot.ccs(POSE)[0]
    one = robot.tensions(POSE, [6, 5, 4, 3, 2, 1])
    assert one.cables == [1, 2, 3, 4, 5, 6]
    assert one.to_dict() == ref.to_dict()
    assert cablerank.tensions(robot, POSE, (1, 2, 3, 4, 5, 6)).to_dict() == ref.to_dict()


def test_to_dict_round_trips_through_json(robot: cablerank.Robot) -> None:
    for c in robot.ccs(POSE):
        d = c.to_dict()
        assert json.loads(json.dumps(d)) == d
        assert d["cables"] == c.cables and d["status"] == c.status and d["reason"] == c.reason
        assert d["det_sign"] == c.det_sign
        assert [t["lo"] for t in d["tensions"]] == c.tensions.lo.tolist()
        assert [t["hi"] for t in d["tensions"]] == c.tensions.hi.tolist()


def test_repr(robot: cablerank.Robot) -> None:
    c = robot.ccs(POSE)[0]
    assert repr(c) == "Configuration(cables=[1, 2, 3, 4, 5, 6], status='valid')"
    assert repr(c.tensions).startswith("Tensions([[")
