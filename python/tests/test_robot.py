"""Layer: the robot model (`Robot.load`, `Robot.from_arrays`, accessors, TOML)."""

from __future__ import annotations

import doctest
from pathlib import Path

import numpy as np
import pytest

import cablerank


def test_load_matches_the_vectors(robot: cablerank.Robot, vectors: dict) -> None:
    assert robot.name == "merlet2015-8cable"
    assert robot.num_cables == 8
    assert robot.mass == vectors["mass"]
    assert robot.gravity == vectors["gravity"]
    np.testing.assert_array_equal(robot.anchors, np.array(vectors["anchors_A"]))
    np.testing.assert_array_equal(robot.attachments, np.array(vectors["attachments_B"]))
    np.testing.assert_array_equal(robot.center_of_mass, [0.0, 0.0, 0.0])
    assert robot.cable_names == [f"c{i}" for i in range(1, 9)]


def test_arrays_are_float_copies(robot: cablerank.Robot) -> None:
    a = robot.anchors
    assert a.dtype == np.float64 and a.shape == (8, 3)
    assert robot.attachments.shape == (8, 3)
    assert robot.center_of_mass.shape == (3,)
    a[0, 0] = 1e9
    assert robot.anchors[0, 0] != 1e9


def test_from_arrays_equals_load(robot: cablerank.Robot, vectors: dict) -> None:
    from_lists = cablerank.Robot.from_arrays(
        vectors["anchors_A"], vectors["attachments_B"], mass=vectors["mass"], gravity=vectors["gravity"]
    )
    from_numpy = cablerank.Robot.from_arrays(
        np.array(vectors["anchors_A"]), np.array(vectors["attachments_B"]), vectors["mass"], np.zeros(3), vectors["gravity"]
    )
    assert from_lists == from_numpy
    for r in (from_lists, from_numpy):
        assert r.name == "robot"
        assert r.cable_names == [None] * 8
        np.testing.assert_array_equal(r.anchors, robot.anchors)
        np.testing.assert_array_equal(r.attachments, robot.attachments)
        np.testing.assert_array_equal(r.center_of_mass, robot.center_of_mass)
        assert (r.mass, r.gravity, r.num_cables) == (robot.mass, robot.gravity, robot.num_cables)
        assert r.default_max_radius == robot.default_max_radius
    # Same robot, same answers.
    a = [(c.cables, c.status, c.to_dict()) for c in from_numpy.ccs((0, 1, 2))]
    b = [(c.cables, c.status, c.to_dict()) for c in robot.ccs((0, 1, 2))]
    assert a == b


def test_from_arrays_defaults_and_integer_input() -> None:
    anchors = [[5, 0, 4], [0, 5, 4], [-5, 0, 4], [0, -5, 4], [4, 4, 5], [-4, -4, 5]]
    attach = [[1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0], [1, 1, 1], [-1, -1, 1]]
    # Issue 11: no silent 1 kg when the mass is not given.
    with pytest.raises(cablerank.RobotFileError, match="platform.mass"):
        cablerank.Robot.from_arrays(anchors, attach)
    r = cablerank.Robot.from_arrays(anchors, attach, mass=1.0)
    assert r.mass == 1.0 and r.gravity == 9.81
    np.testing.assert_array_equal(r.center_of_mass, [0.0, 0.0, 0.0])
    assert r.anchors.dtype == np.float64
    r2 = cablerank.Robot.from_arrays(anchors, attach, 2.5, (0.1, 0.2, 0.3), 9.8)
    assert (r2.mass, r2.gravity) == (2.5, 9.8)
    np.testing.assert_array_equal(r2.center_of_mass, [0.1, 0.2, 0.3])


def test_load_accepts_pathlib(example_path: Path, robot: cablerank.Robot) -> None:
    assert cablerank.Robot.load(example_path) == robot
    assert cablerank.Robot.load(str(example_path)) == robot


def test_to_toml_round_trips(robot: cablerank.Robot, write_robot) -> None:
    text = robot.to_toml()
    assert "[[cable]]" in text and "[platform]" in text
    assert cablerank.Robot.load(write_robot(text)) == robot


def test_with_mass_and_bounds(robot: cablerank.Robot) -> None:
    heavy = robot.with_mass(3.0)
    assert heavy.mass == 3.0 and robot.mass == 1.0
    assert heavy != robot
    lo, hi = robot.anchor_bounds()
    np.testing.assert_array_equal(lo, robot.anchors.min(axis=0))
    np.testing.assert_array_equal(hi, robot.anchors.max(axis=0))
    assert robot.default_max_radius == pytest.approx(float(np.linalg.norm(hi - lo)), rel=1e-15)


def test_robot_is_immutable(robot: cablerank.Robot) -> None:
    with pytest.raises(AttributeError):
        robot.mass = 2.0  # type: ignore[misc]


def test_repr(robot: cablerank.Robot) -> None:
    assert repr(robot) == "Robot(name='merlet2015-8cable', num_cables=8, mass=1.0, gravity=9.81)"


def test_package_docstring_examples(monkeypatch: pytest.MonkeyPatch) -> None:
    # The examples in `help(cablerank)` run (from the repository root, as written).
    monkeypatch.chdir(Path(__file__).resolve().parents[2])
    result = doctest.testmod(cablerank)
    assert result.attempted >= 6 and result.failed == 0
