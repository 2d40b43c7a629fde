"""Layer: the robot model, imported files. ``Robot.load`` reads WireX ``.wcrfx`` and CASPR
model ``.xml`` files directly (through the core's ``Robot::load``), from the real files in
``<repo>/../shared/data/imports`` (or ``$CABLERANK_SHARED/data/imports``)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import cablerank
from cablerank import RobotFileError

REPO = Path(__file__).resolve().parents[2]
EXAMPLE = REPO / "examples" / "merlet2015-8cable.toml"
POSE = (0.0, 1.0, 2.0)


def imports() -> Path:
    env = os.environ.get("CABLERANK_SHARED")
    path = (Path(env) if env else REPO.parent / "shared") / "data" / "imports"
    if not path.is_dir():
        pytest.fail(f"shared import files not found at {path} (set CABLERANK_SHARED to the shared/ folder)")
    return path


def valid(robot: cablerank.Robot, pose=POSE) -> list:
    return [c.cables for c in robot.ccs(pose) if c.status == "valid"]


def test_wirex_cogiro_has_the_geometry_of_the_example_within_1e_3(robot: cablerank.Robot) -> None:
    r = cablerank.Robot.load(imports() / "wirex" / "CoGiRo.wcrfx")
    assert r.name == "CoGiRo" and r.num_cables == 8
    np.testing.assert_allclose(r.anchors, robot.anchors, rtol=0, atol=1e-3)
    np.testing.assert_allclose(r.attachments, robot.attachments, rtol=0, atol=1e-3)
    # The file's placeholder values are carried over (cablerank import warns about them).
    assert r.mass == 25.0
    np.testing.assert_array_equal(r.center_of_mass, [0.0, 1.0, 0.2])


def test_wirex_cogiro_with_the_centre_of_mass_at_the_origin_has_the_valid_ccs_of_the_example(
    robot: cablerank.Robot,
) -> None:
    # As `cablerank import CoGiRo.wcrfx --mass 1 --center-of-mass 0,0,0` does.
    r = cablerank.Robot.load(imports() / "wirex" / "CoGiRo.wcrfx")
    r0 = cablerank.Robot.from_arrays(r.anchors, r.attachments, mass=1.0, center_of_mass=(0.0, 0.0, 0.0))
    expected = valid(robot)
    assert len(expected) == 4
    assert valid(r0) == expected
    # The placeholder centre of gravity (0, 1, 0.2), 1 m off, changes them.
    assert valid(r) != expected


def test_caspr_cogiro_has_its_mass_and_centre_of_mass() -> None:
    r = cablerank.Robot.load(imports() / "caspr-CoGiRo" / "CoGiRo_cables.xml")
    assert r.name == "CoGiRo" and r.num_cables == 8
    assert r.mass == 91.058
    np.testing.assert_array_equal(r.center_of_mass, [-0.034, -0.013, 0.264])
    np.testing.assert_array_equal(r.anchors[0], [-7.1775, -5.4361, 5.3911])
    np.testing.assert_array_equal(r.attachments[6], [0.5021, 0.2750, -0.0007])
    assert r.cable_names == [f"cable {i}" for i in range(1, 9)]
    # the cables' force_min / force_max are carried as tension limits (issue 15) ...
    assert r.tension_limits == [(100.0, 5000.0)] * 8
    # ... and without them some CC holds the 91 kg platform at the reference pose
    unlimited = r.with_tension_limits(0.0, float("inf"))
    assert len(valid(unlimited, (0.0, 0.0, 2.0))) > 0


@pytest.mark.parametrize("name, anchors", [("IPAnema", "anchors 5-8"), ("Segesta", "anchors 1, 3, 5, 7")])
def test_robots_that_are_not_suspended_are_refused(name: str, anchors: str) -> None:
    path = imports() / "wirex" / f"{name}.wcrfx"
    with pytest.raises(RobotFileError) as info:
        cablerank.Robot.load(path)
    err = info.value
    assert err.kind == "not_suspended_robot"
    for word in (str(path), "not a suspended robot", anchors, "suspended CDPRs only"):
        assert word in str(err), (word, str(err))


def test_a_truncated_file_is_a_syntax_error_naming_it(tmp_path: Path) -> None:
    text = (imports() / "wirex" / "CoGiRo.wcrfx").read_text()
    cut = tmp_path / "cut.wcrfx"
    cut.write_text(text[: len(text) // 2])
    with pytest.raises(RobotFileError) as info:
        cablerank.Robot.load(cut)
    assert info.value.kind == "syntax" and str(cut) in str(info.value)


def test_a_missing_attribute_is_named(tmp_path: Path) -> None:
    text = (imports() / "wirex" / "CoGiRo.wcrfx").read_text()
    bad = tmp_path / "noy.wcrfx"
    bad.write_text(text.replace(' y="5.236000"', "", 1))
    with pytest.raises(RobotFileError) as info:
        cablerank.Robot.load(bad)
    assert info.value.kind == "field" and "chain[3].base@y" in str(info.value)


def test_toml_round_trip_of_an_imported_robot(write_robot) -> None:
    r = cablerank.Robot.load(imports() / "caspr-CoGiRo" / "CoGiRo_cables.xml")
    assert cablerank.Robot.load(write_robot(r.to_toml())) == r
    assert cablerank.Robot.load(EXAMPLE).name == "merlet2015-8cable"


def test_the_console_script_imports(tmp_path: Path) -> None:
    out = tmp_path / "cogiro.toml"
    args = ["import", str(imports() / "wirex" / "CoGiRo.wcrfx"), "--mass", "1", "--center-of-mass", "0,0,0", "-o", str(out)]
    p = subprocess.run([sys.executable, "-m", "cablerank", *args], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert "not carried over" in p.stderr
    r = cablerank.Robot.load(out)
    assert r.mass == 1.0
    assert valid(r) == valid(cablerank.Robot.load(EXAMPLE))
