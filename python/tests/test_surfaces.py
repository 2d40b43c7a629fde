"""Layer: surfaces (`Surface`, `Robot.rank(surface=...)`) on the paper's circle filled in
(the disk of radius 0.4 around (1, 0, 2) in the plane z = 2)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import cablerank

DISK = ("1+u*cos(v), u*sin(v), 2", 0.0, 0.4, 0.0, 2 * math.pi)


@pytest.fixture(scope="module")
def disk() -> cablerank.Surface:
    return cablerank.Surface.parse(*DISK)


def test_surfaces_from_expressions_and_shapes(disk: cablerank.Surface) -> None:
    assert disk.u_range == (0.0, 0.4) and disk.v_range == (0.0, 2 * math.pi)
    assert np.allclose(disk.points([0.0, 0.4], [1.0, 0.0]), [[1, 0, 2], [1.4, 0, 2]], atol=1e-15)
    d = cablerank.Surface.disk((1, 0, 2), 0.4)
    assert d.u_range == (0.0, 0.4) and "disk" in d.description
    assert d.with_ranges(0.1, 0.4, 0.0, 1.0).v_range == (0.0, 1.0)
    r = cablerank.Surface.rectangle((0.6, -0.4, 2), (1.4, -0.4, 2), (0.6, 0.4, 2))
    assert abs(r.u_range[1] - 0.8) < 1e-15 and r.v_range == (0.0, 0.8)
    assert "Surface(" in repr(disk)


def test_bad_surfaces_raise_argument_errors() -> None:
    with pytest.raises(cablerank.ArgumentError, match="^surface: column 22"):
        cablerank.Surface.parse("1+u*cos(v), u*sin(v)*, 2", 0, 0.4, 0, 1)
    with pytest.raises(cablerank.ArgumentError, match="^u: the parameter range .* is reversed"):
        cablerank.Surface.parse("u, v, 2", 0.4, 0, 0, 1)
    with pytest.raises(cablerank.ArgumentError, match="^v: expected a finite parameter range"):
        cablerank.Surface.parse("u, v, 2", 0, 0.4, 0, math.nan)
    with pytest.raises(cablerank.ArgumentError, match="^disk: expected a positive radius"):
        cablerank.Surface.disk((1, 0, 2), -0.4)
    with pytest.raises(cablerank.ArgumentError, match="not orthogonal"):
        cablerank.Surface.rectangle((0, 0, 2), (1, 0, 2), (1, 1, 2))
    with pytest.raises(cablerank.ArgumentError, match="^u: the range .* is not within"):
        cablerank.Surface.disk((1, 0, 2), 0.4).with_ranges(0, 1, 0, 1)
    with pytest.raises(cablerank.ArgumentError, match="as many v as u"):
        cablerank.Surface.disk((1, 0, 2), 0.4).points([0.0], [])


def test_rank_over_the_disk(robot: cablerank.Robot, disk: cablerank.Surface) -> None:
    rk = robot.rank(surface=disk)
    assert len(rk) == 28 and rk.order_certified
    whole = [c for c in rk.configurations if c.valid_on_whole_surface]
    assert [c.cables for c in whole] == [[1, 2, 5, 6, 7, 8], [2, 3, 5, 6, 7, 8], [3, 4, 5, 6, 7, 8], [1, 4, 5, 6, 7, 8]]
    circle = robot.rank(path=cablerank.Path.circle((1, 0, 2), 0.4))
    on_circle = {tuple(c.cables): c for c in circle.configurations if c.valid_on_whole_path}
    for c in whole:
        assert c.certified and c.index.hi - c.index.lo <= 1e-9
        # The disk contains its rim: its index is at most the circle's.
        assert c.index.lo <= on_circle[tuple(c.cables)].index.hi
        u, v, ends = c.witness
        assert ends.shape == (2, 3)
        assert c.argmin_u[0] <= u <= c.argmin_u[1] and c.argmin_v[0] <= v <= c.argmin_v[1]
        assert c.limiting["kind"] in ("tension", "singularity")
        assert c.not_valid is None and not c.undecided
    for c in rk.configurations:
        if not c.valid_on_whole_surface:
            assert c.index is None and c.reason
            assert c.undecided or c.not_valid["kind"] in ("invalid", "singular_between")
    d = rk.to_dict()
    assert d["surface"]["u"] == [0.0, 0.4]
    assert d["configurations"][0] == whole[0].to_dict()
    assert d["configurations"][0]["validity"] == "valid"


def test_one_configuration_and_bad_arguments(robot: cablerank.Robot) -> None:
    d = cablerank.Surface.disk((1, 0, 2), 0.4)
    one = robot.rank(surface=d, cables=[8, 7, 6, 5, 4, 3])
    assert len(one) == 1 and one.configurations[0].cables == [3, 4, 5, 6, 7, 8]
    assert one.configurations[0].valid_on_whole_surface
    square = cablerank.Surface.rectangle((0.6, -0.4, 2), (1.4, -0.4, 2), (0.6, 0.4, 2))
    c = robot.rank(surface=square, cables=[3, 4, 5, 6, 7, 8]).configurations[0]
    assert not c.valid_on_whole_surface and c.not_valid["kind"] in ("invalid", "singular_between")
    with pytest.raises(cablerank.ArgumentError, match="exactly one of a pose, a path"):
        robot.rank((0, 1, 2), surface=d)
    with pytest.raises(cablerank.ArgumentError, match="tol: expected a positive tolerance"):
        robot.rank(surface=d, tol=-1.0)
    with pytest.raises(cablerank.PoseError, match="the surface leaves the robot's frame"):
        robot.rank(surface=cablerank.Surface.disk((1, 0, 2), 20.0), cables=[3, 4, 5, 6, 7, 8])
