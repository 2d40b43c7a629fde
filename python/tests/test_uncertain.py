"""Criterion 3 from Python: the same documents as `cablerank uncertain --json`."""

import json
import subprocess

import pytest

import cablerank



def test_paper_case_matches_the_cli(robot, example_path):
    d = robot.uncertain((0, 1, 2), cc=[3, 4, 5, 6, 7, 8], dA=0.005, dB=0.001, drho=0.005)
    (c,) = d["configurations"]
    assert c["cables"] == [3, 4, 5, 6, 7, 8]
    assert c["verdict"] in ("robust", "not_robust", "undecided")
    out = subprocess.run(
        ["cablerank", "uncertain", str(example_path), "--pose", "0,1,2", "--cc", "3,4,5,6,7,8", "--json"],
        check=True, capture_output=True, text=True,
    ).stdout
    cli = json.loads(out)["configurations"][0]
    assert cli["verdict"] == c["verdict"]
    for a, b in zip(cli["tensions"], c["tensions"]):
        assert a == b
    for t in c["tensions"]:
        assert t["lo"] <= t["hi"]


def test_not_robust_has_a_witness_inside_the_bounds(robot):
    r = robot
    d = cablerank.uncertain(r, (-0.43, 0.40, 1.994), cc=[3, 4, 5, 6, 7, 8])
    (c,) = d["configurations"]
    assert c["verdict"] == "not_robust"
    w = c["witness"]
    k = c["cables"].index(w["cable"])
    assert w["tensions"][k]["hi"] < 0
    assert len(w["anchors"]) == 6 and len(w["lengths"]) == 6


def test_margin_and_path(robot):
    r = robot
    d = r.uncertain((0, 1, 2), cc=[3, 4, 5, 6, 7, 8], max_scale=True, max_boxes=800)
    m = d["configurations"][0]["max_scale"]
    assert m["lo"] >= 0 and (m["hi"] is None or m["hi"] >= m["lo"])
    path = cablerank.Path.parse("cos(t), sin(t), 2", 1.5, 1.6)
    d = r.uncertain(path=path, cc=[3, 4, 5, 6, 7, 8])
    assert "path" in d and d["configurations"][0]["verdict"] in ("robust", "not_robust", "undecided")


def test_bad_input(robot):
    r = robot
    with pytest.raises(cablerank.ArgumentError, match="^dA: "):  # the keyword, not the CLI flag (issue 11)
        r.uncertain((0, 1, 2), cc=[3, 4, 5, 6, 7, 8], dA=-1)
    with pytest.raises(cablerank.ArgumentError, match="pose"):
        r.uncertain(cc=[3, 4, 5, 6, 7, 8])
    with pytest.raises(cablerank.ConfigurationError):
        r.uncertain((0, 1, 2), cc=[3, 4, 5])


def test_over_a_disk_sector_matches_the_cli_and_holds_the_nominal_tensions(robot, example_path):
    import math

    sector = cablerank.Surface.disk((1, 0, 2), 0.4).with_ranges(0.38, 0.4, 0.0, 0.1)
    cc = [3, 4, 5, 6, 7, 8]
    d = robot.uncertain(surface=sector, cc=cc)
    assert d["surface"]["u"] == [0.38, 0.4] and d["surface"]["v"] == [0.0, 0.1]
    (c,) = d["configurations"]
    out = subprocess.run(
        ["cablerank", "uncertain", str(example_path), "--disk", "1,0,2,0.4", "--u", "0.38:0.4",
         "--v", "0:0.1", "--cc", "3,4,5,6,7,8", "--json"],
        check=True, capture_output=True, text=True,
    ).stdout
    cli = json.loads(out)["configurations"][0]
    assert cli["verdict"] == c["verdict"]
    assert cli["tensions"] == c["tensions"]
    if c["verdict"] == "robust":
        assert all(t["lo"] > 0 for t in c["tensions"])
    # The nominal model's tensions at points of the sector lie in the enclosures (the nominal
    # model is one of the models within the bounds).
    for u, v in [(0.38, 0.0), (0.39, 0.05), (0.4, 0.1)]:
        p = (1 + u * math.cos(v), u * math.sin(v), 2)
        t = robot.tensions(p, cc).tensions
        for k in range(6):
            assert c["tensions"][k]["lo"] <= t.hi[k] and t.lo[k] <= c["tensions"][k]["hi"]


def test_over_a_surface_bad_input(robot):
    sector = cablerank.Surface.disk((1, 0, 2), 0.4).with_ranges(0.38, 0.4, 0.0, 0.1)
    with pytest.raises(cablerank.ArgumentError, match="^surface: "):
        robot.uncertain((0, 1, 2), surface=sector, cc=[3, 4, 5, 6, 7, 8])
    with pytest.raises(cablerank.ArgumentError, match="^cc: "):
        robot.uncertain(surface=sector)
    with pytest.raises(cablerank.ArgumentError, match="^max_scale: "):
        robot.uncertain(surface=sector, cc=[3, 4, 5, 6, 7, 8], max_scale=True)
