"""Layer: forward kinematics (`Robot.fk`, `cablerank.fk`), the same document as
`cablerank fk --json`, and its picture (`cablerank.plot.equilibria`)."""

from __future__ import annotations

import math

import pytest

import cablerank

REGION = [(-0.05, 0.05), (0.95, 1.05), (1.95, 2.05)]


def test_the_paper_case_near_the_pose(robot: cablerank.Robot) -> None:
    d = robot.fk(from_pose=(0, 1, 2), cc=[3, 4, 5, 6, 7, 8], slack=0.05, region=REGION, max_rotation=0.1)
    assert d["complete"] is True and d["undecided"] == []
    assert len(d["equilibria"]) == 1
    e = d["equilibria"][0]
    assert e["taut"] == [3, 4, 5, 6, 7, 8] and e["stability"] == "stable"
    for k, want in enumerate((0.0, 1.0, 2.0)):
        assert e["position"][k]["lo"] - 1e-9 <= want <= e["position"][k]["hi"] + 1e-9
    assert all(t["lo"] > 0 for t in e["tensions"])
    # the same document as the free function, lengths given explicitly
    d2 = cablerank.fk(robot, lengths=d["lengths"], region=REGION, max_rotation=0.1)
    assert [x["taut"] for x in d2["equilibria"]] == [e["taut"]]
    assert math.isclose(d2["equilibria"][0]["tensions"][0]["lo"], e["tensions"][0]["lo"], rel_tol=1e-9)


def test_bad_input_raises_argument_error(robot: cablerank.Robot) -> None:
    with pytest.raises(cablerank.ArgumentError, match="lengths"):
        robot.fk(lengths=[1.0, 2.0])
    with pytest.raises(cablerank.ArgumentError, match="cc"):
        robot.fk(from_pose=(0, 1, 2))
    with pytest.raises(cablerank.ArgumentError, match="region"):
        robot.fk(lengths=[9.0] * 8, region=[(0.0, 1.0)])


def test_picture_of_the_equilibria(robot: cablerank.Robot) -> None:
    pytest.importorskip("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    import cablerank.plot

    d = robot.fk(from_pose=(0, 1, 2), cc=[3, 4, 5, 6, 7, 8], region=REGION, max_rotation=0.1)
    axes = cablerank.plot.equilibria(robot, d)
    assert len(axes) == 1 and "stable" in axes[0].get_title()
