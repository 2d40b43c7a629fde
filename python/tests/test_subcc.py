"""Layer: criterion 2 (`Robot.subcc`, `subcc`): the paper's case, a constructed unsafe case,
the JSON schema, bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest

import cablerank

POSE = (0.0, 1.0, 2.0)


def test_paper_case_every_valid_cc_is_safe(robot: cablerank.Robot) -> None:
    for pose in [(0.0, 1.0, 2.0), (1.0, 0.0, 2.0)]:
        r = robot.subcc(pose)
        assert r.radius == 0.03 and r.max_rotation == 0.1
        assert len(r) == 4
        for c in r.configurations:
            assert c.verdict == "safe", c.cables
            assert len(c.subsets) == 62
            assert all(s["result"] == "no_solution" for s in c.subsets)
            assert c.safe_radius is None
            assert c.lengths.shape == (6,) and np.all(c.lengths > 0)


def test_one_cc_and_the_free_function_agree(robot: cablerank.Robot) -> None:
    a = robot.subcc(POSE, cc=[3, 4, 5, 6, 7, 8])
    b = cablerank.subcc(robot, POSE, cc=[3, 4, 5, 6, 7, 8])
    assert [c.cables for c in a.configurations] == [[3, 4, 5, 6, 7, 8]]
    da, db = a.to_dict(), b.to_dict()
    for d in (da, db):
        for c in d["configurations"]:
            c.pop("seconds")
    assert da == db
    assert json.loads(json.dumps(da)) == da
    assert set(da) >= {"robot", "pose", "radius", "max_rotation", "configurations"}
    assert repr(a).startswith("SubccReport(pose=(0, 1, 2)")
    assert repr(a.configurations[0]) == "SubccConfiguration(cables=[3, 4, 5, 6, 7, 8], verdict='safe')"


def test_top_heavy_platform_is_unsafe_with_a_certified_solution(robot: cablerank.Robot) -> None:
    heavy = cablerank.Robot.from_arrays(robot.anchors, robot.attachments, mass=robot.mass, center_of_mass=(0.0, 0.0, 2.0))
    r = heavy.subcc((1.0, 0.0, 2.0), cc=[3, 4, 5, 6, 7, 8], safe_radius=True, safe_radius_cap=0.03)
    c = r.configurations[0]
    assert c.verdict == "unsafe"
    with_solution = [s for s in c.subsets if s["result"] == "solution"]
    assert [s["cables"] for s in with_solution] == [[3, 4, 5, 7, 8]]
    sol = with_solution[0]["solutions"][0]
    assert sol["distance"]["hi"] <= 0.03 and sol["angle"]["hi"] <= 0.1
    assert all(t["lo"] > 0 for t in sol["tensions"])
    rho = dict(zip(c.cables, c.to_dict()["lengths"]))
    for length in sol["lengths"]:
        if length["cable"] == 6:  # the slack cable
            assert length["hi"] <= rho[6]["lo"]
        else:
            assert length["lo"] <= rho[length["cable"]]["hi"] and rho[length["cable"]]["lo"] <= length["hi"]
    sr = c.safe_radius
    assert sr is not None and sr["certified"] and sr["lo"] <= sol["distance"]["lo"] <= sr["hi"] + 1e-12


def test_the_two_engines_agree_on_the_top_heavy_platform(robot: cablerank.Robot) -> None:
    """`engine="fk"` (the default) and `engine="direct"` share no search code: the same
    verdict, the same subsets with a solution, and solution boxes that meet."""
    heavy = cablerank.Robot.from_arrays(robot.anchors, robot.attachments, mass=robot.mass, center_of_mass=(0.0, 0.0, 2.0))
    a = heavy.subcc((1.0, 0.0, 2.0), cc=[3, 4, 5, 6, 7, 8]).configurations[0]
    b = heavy.subcc((1.0, 0.0, 2.0), cc=[3, 4, 5, 6, 7, 8], engine="direct").configurations[0]
    assert a.verdict == b.verdict == "unsafe"
    assert [s["result"] for s in a.subsets] == [s["result"] for s in b.subsets]
    sa = [s for s in a.subsets if s["solutions"]][0]["solutions"][0]
    sb = [s for s in b.subsets if s["solutions"]][0]["solutions"][0]
    for x, y in zip(sa["position"] + sa["cgr"], sb["position"] + sb["cgr"]):
        assert x["lo"] <= y["hi"] and y["lo"] <= x["hi"]
    with pytest.raises(cablerank.ArgumentError, match="engine"):
        robot.subcc(POSE, engine="newton")


def test_bad_input(robot: cablerank.Robot) -> None:
    with pytest.raises(cablerank.ConfigurationError, match="valid at the pose"):
        robot.subcc(POSE, cc=[1, 2, 3, 4, 5, 7])
    with pytest.raises(cablerank.ConfigurationError):
        robot.subcc(POSE, cc=[1, 2, 3])
    with pytest.raises(cablerank.ArgumentError, match="radius"):
        robot.subcc(POSE, radius=-1.0)
    with pytest.raises(cablerank.ArgumentError, match="max_boxes"):
        robot.subcc(POSE, max_boxes=0)
    with pytest.raises(cablerank.PoseError):
        robot.subcc((0.0, 1.0))
