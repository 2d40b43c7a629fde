"""The robustness map in Python: agreement with ``rank(index_only=True)``, chunks and
executors give identical arrays (a thread pool, a process pool, and a real
``dask.distributed`` local cluster with worker processes), pickling robots, the
conversions, the CLI's data files read back."""

from __future__ import annotations

import concurrent.futures
import multiprocessing
import pickle
import subprocess
import sys

import numpy as np
import pytest

import cablerank

GRID = cablerank.Grid(x=(-1.0, 1.0, 5), y=(0.0, 1.0, 3), z=2.0)
FIELDS = ("valid_ccs", "undecided_ccs", "best_cables", "index_lo", "index_hi", "best_certified", "status_code", "best_cc")


@pytest.fixture(scope="module")
def local(robot: cablerank.Robot) -> cablerank.MapResult:
    return cablerank.map(robot, GRID)


def assert_identical(a: cablerank.MapResult, b: cablerank.MapResult) -> None:
    for f in FIELDS:
        np.testing.assert_array_equal(getattr(a, f), getattr(b, f), err_msg=f)
    assert list(a.reason.ravel()) == list(b.reason.ravel())


def test_shape_axes_and_agreement_with_rank(robot: cablerank.Robot, local: cablerank.MapResult) -> None:
    assert local.shape == (1, 3, 5)
    assert list(local.x) == [-1.0, -0.5, 0.0, 0.5, 1.0]
    assert list(local.y) == [0.0, 0.5, 1.0]
    assert (local.status == "ok").all(), local.reason
    for iy, ix in [(0, 0), (2, 2), (1, 3)]:
        pos = (local.x[ix], local.y[iy], 2.0)
        best = robot.rank(pos, index_only=True).configurations[0]
        assert list(local.best_cables[0, iy, ix]) == best.cables
        # the same index: both enclosures certified, of width <= tol, overlapping (the map
        # shares one expansion of the determinants, so the last bits may differ)
        lo, hi = local.index_lo[0, iy, ix], local.index_hi[0, iy, ix]
        assert lo <= best.index.hi and best.index.lo <= hi
        assert hi - lo <= 1e-9 and best.index.hi - best.index.lo <= 1e-9
    # (0, 1, 2): the paper's pose; CC 2..7 is number 21 (from 0) of the 28 in lexicographic order.
    assert list(local.best_cables[0, 2, 2]) == [2, 3, 4, 5, 6, 7]
    assert local.best_cc[0, 2, 2] == 21
    assert local.best_certified[0, 2, 2]


def test_outside_points_are_marked(robot: cablerank.Robot) -> None:
    m = cablerank.map(robot, {"x": (0.0, 8.0, 2), "y": 0.0, "z": 2.0})
    assert list(m.status.ravel()) == ["ok", "outside"]
    assert "outside the frame" in m.reason[0, 0, 1]
    assert np.isnan(m.index_lo[0, 0, 1]) and m.best_cc[0, 0, 1] == -1


def test_chunks_and_executors_are_identical(robot: cablerank.Robot, local: cablerank.MapResult) -> None:
    assert_identical(local, cablerank.map(robot, GRID, chunk_size=4))
    with concurrent.futures.ThreadPoolExecutor(2) as ex:
        assert_identical(local, cablerank.map(robot, GRID, executor=ex, chunk_size=3))
    # "spawn": a forked child of a process whose rayon pool is running would deadlock.
    with concurrent.futures.ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("spawn")) as ex:
        assert_identical(local, cablerank.map(robot, GRID, executor=ex, chunk_size=7))


def test_dask_local_cluster_with_worker_processes(robot: cablerank.Robot, local: cablerank.MapResult) -> None:
    distributed = pytest.importorskip("dask.distributed", reason="dask[distributed] is not installed (pip install 'dask[distributed]')")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            m = cablerank.map(robot, GRID, executor=client, chunk_size=4)
            # the work was done in the worker processes
            assert len(client.scheduler_info()["workers"]) == 2
    assert_identical(local, m)


def test_robot_pickles_as_toml(robot: cablerank.Robot) -> None:
    back = pickle.loads(pickle.dumps(robot))
    assert back == robot and back.name == robot.name
    assert cablerank.Robot.from_toml(robot.to_toml()) == robot
    with pytest.raises(cablerank.RobotFileError):
        cablerank.Robot.from_toml("name = 1")


def test_conversions(local: cablerank.MapResult) -> None:
    d = local.to_dict()
    assert d["counts"]["ok"] == 15 and len(d["points"]) == 15
    p = d["points"][12]  # x = 0, y = 1 (x fastest)
    assert p["position"] == [0.0, 1.0, 2.0] and p["best_cc"] == [2, 3, 4, 5, 6, 7]
    assert p["index"]["lo"] == local.index_lo[0, 2, 2]
    pd = pytest.importorskip("pandas", reason="pandas is not installed")
    df = local.to_dataframe()
    assert isinstance(df, pd.DataFrame) and len(df) == 15
    assert df.loc[12, "best_cc"] == "2 3 4 5 6 7"
    assert "MapResult(shape=(1, 3, 5), ok=15)" == repr(local)


def test_bad_grid_raises_argument_error(robot: cablerank.Robot) -> None:
    with pytest.raises(cablerank.ArgumentError, match=r"^x: "):  # the keyword, not the CLI flag (issue 11)
        cablerank.map(robot, cablerank.Grid(x=(1.0, 0.0, 3), y=0.0, z=2.0))
    with pytest.raises(cablerank.ArgumentError, match="tol"):
        cablerank.map(robot, GRID, tol=-1.0)


def test_cli_data_files_match(tmp_path, example_path, local: cablerank.MapResult) -> None:
    npz, csv = tmp_path / "m.npz", tmp_path / "m.csv"
    args = ["map", str(example_path), "--z", "2", "--x=-1:1:5", "--y", "0:1:3"]
    for out in (npz, csv):
        r = subprocess.run([sys.executable, "-m", "cablerank", *args, "--data", str(out)], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
    d = np.load(npz)
    for f in ("valid_ccs", "best_cables", "index_lo", "index_hi", "best_certified", "best_cc"):
        np.testing.assert_array_equal(d[f], getattr(local, f), err_msg=f)
    np.testing.assert_array_equal(d["status"], local.status_code)
    np.testing.assert_array_equal(d["x"], local.x)
    lines = csv.read_text().splitlines()
    assert lines[0] == "x,y,z,valid_ccs,best_cc,index_lo,index_hi,status"
    assert lines[13].split(",")[4] == "2 3 4 5 6 7"
    assert float(lines[13].split(",")[5]) == local.index_lo[0, 2, 2]


@pytest.mark.parametrize(
    "make, needle",
    [
        (lambda r: cablerank.Grid(x=(-1.0, 1.0, 2.5), y=0.0, z=2.0), "whole number"),
        (lambda r: cablerank.Grid(x=(-1.0, 1.0, -3), y=0.0, z=2.0), "at least 1"),
        (lambda r: cablerank.map(r, None), "grid"),
        (lambda r: cablerank.map(r, {"x": 0.0, "y": 0.0}), "grid"),
        (lambda r: cablerank.map(r, GRID, chunk_size=0), "chunk_size"),
        (lambda r: cablerank.map(r, GRID, chunk_size=2.5), "chunk_size"),
    ],
)
def test_bad_grids_and_chunks_are_clear_errors(robot: cablerank.Robot, make, needle: str) -> None:
    with pytest.raises(cablerank.ArgumentError, match=needle):
        make(robot)
