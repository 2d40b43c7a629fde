"""The certified workspace in Python: the same document as ``cablerank workspace --json``,
identical results whatever the executor and the split into tasks (a thread pool, a process
pool, a dask local cluster with worker processes), the cells' statuses agree with the
certified statics at sample points, and bad arguments are clear errors."""

from __future__ import annotations

import concurrent.futures
import json
import multiprocessing
import subprocess
import sys

import numpy as np
import pytest

import cablerank

KW = dict(z=2.0, x=(-1.0, 1.0), y=(0.0, 2.0), resolution=0.05)


@pytest.fixture(scope="module")
def local(robot: cablerank.Robot) -> cablerank.WorkspaceResult:
    return cablerank.workspace(robot, **KW)


def assert_identical(a: cablerank.WorkspaceResult, b: cablerank.WorkspaceResult) -> None:
    for f in ("lo", "hi", "status", "best", "index_lo", "ccs"):
        np.testing.assert_array_equal(getattr(a, f), getattr(b, f), err_msg=f)
    assert a.configurations == b.configurations


def test_same_document_as_the_cli(local: cablerank.WorkspaceResult, example_path) -> None:
    out = subprocess.run(
        [sys.executable, "-m", "cablerank", "workspace", str(example_path), "--z", "2", "--x=-1:1", "--y=0:2", "--resolution", "0.05", "--json"],
        capture_output=True, text=True, check=True,
    )
    cli = json.loads(out.stdout)
    assert cli["configurations"] == local.configurations
    assert cli["cells"] == len(local.lo)


def test_executors_and_tasks_give_identical_results(robot: cablerank.Robot, local: cablerank.WorkspaceResult) -> None:
    assert_identical(local, cablerank.workspace(robot, **KW, executor=concurrent.futures.ThreadPoolExecutor(2), blocks_per_task=5))
    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(2, mp_context=ctx) as ex:
        assert_identical(local, cablerank.workspace(robot, **KW, executor=ex, blocks_per_task=7))


def test_dask_local_cluster(robot: cablerank.Robot, local: cablerank.WorkspaceResult) -> None:
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            assert_identical(local, cablerank.workspace(robot, **KW, executor=client))


def check_statics(robot: cablerank.Robot, ws: cablerank.WorkspaceResult, seed: int) -> None:
    """At random points of KW's rectangle the cells agree with the certified statics."""
    rng = np.random.default_rng(seed)
    ccs = [list(c) for c in ws.ccs]
    for _ in range(40):
        p = (rng.uniform(-1, 1), rng.uniform(0, 2), 2.0)
        cells = np.nonzero(np.all((ws.lo <= p) & (p <= ws.hi), axis=1))[0]
        assert len(cells) >= 1
        for c in robot.ccs(p):
            j = ccs.index(c.cables)
            for k in cells:
                s = cablerank.CELL_STATUS_NAMES[ws.status[k, j]]
                if c.status == "valid":
                    assert s != "outside", (p, c.cables)
                elif c.status == "invalid":
                    assert s != "inside", (p, c.cables)


def test_cells_agree_with_the_statics(robot: cablerank.Robot, local: cablerank.WorkspaceResult) -> None:
    check_statics(robot, local, 5)
    lo, hi = local.enclosure([3, 4, 5, 6, 7, 8])
    assert 0 < lo <= hi <= 4.0


def test_volume(robot: cablerank.Robot) -> None:
    w = cablerank.workspace(robot, zrange=(1.5, 2.5), x=(-1, 1), y=(0, 1), resolution=0.1, ccs=[[3, 4, 5, 6, 7, 8]])
    assert w.measure == "volume"
    lo, hi = w.enclosure([3, 4, 5, 6, 7, 8])
    assert 0 < lo <= hi <= 2.0 + 1e-12


@pytest.mark.parametrize(
    "kw, needle",
    [
        (dict(), "z"),
        (dict(z=2.0, zrange=(1, 2)), "z"),
        (dict(z=2.0, resolution=0.0), "resolution"),
        (dict(z=2.0, x=(1.0, 0.0)), "x"),
        (dict(z=2.0, ccs=[[1, 2, 3, 4, 5, 9]]), "ccs"),
        (dict(z=2.0, max_cells=2.5), "max_cells"),
        (dict(z=2.0, blocks_per_task=0), "blocks_per_task"),
    ],
)
def test_bad_arguments(robot: cablerank.Robot, kw, needle: str) -> None:
    with pytest.raises(cablerank.CablerankError, match=needle):
        cablerank.workspace(robot, **kw)


def test_tension_limits(robot: cablerank.Robot, local: cablerank.WorkspaceResult, example_path) -> None:
    """Issue 15: ``tension_min`` / ``tension_max`` give the workspace within the limits, the same
    as a robot loaded with them, as the CLI's ``--tension-min/--tension-max``, and in worker
    processes (the limits travel with the robot); the cells agree with the certified statics."""
    lim = cablerank.workspace(robot, **KW, tension_min=0.5, tension_max=8.0)
    limited = robot.with_tension_limits(0.5, 8.0)
    assert_identical(lim, cablerank.workspace(limited, **KW))
    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(2, mp_context=ctx) as ex:
        assert_identical(lim, cablerank.workspace(limited, **KW, executor=ex, blocks_per_task=7))
    out = subprocess.run(
        [sys.executable, "-m", "cablerank", "workspace", str(example_path), "--z", "2", "--x=-1:1", "--y=0:2",
         "--resolution", "0.05", "--tension-min", "0.5", "--tension-max", "8", "--json"],
        capture_output=True, text=True, check=True,
    )
    assert json.loads(out.stdout)["configurations"] == lim.configurations
    check_statics(limited, lim, 6)
    ccs = [list(c) for c in lim.ccs]
    # The limits cut the areas: within them <= without them, and strictly less for some CC.
    cut = False
    for c in ccs:
        lo, hi = lim.enclosure(c)
        lo0, hi0 = local.enclosure(c)
        assert lo <= hi0
        cut |= hi < lo0
    assert cut
    with pytest.raises(cablerank.ArgumentError, match="tension_min"):
        cablerank.workspace(robot, **KW, tension_min=-1.0)


def test_tilt(robot: cablerank.Robot, example_path) -> None:
    """Issue 15/16: ``tilt=`` gives the same document as ``--tilt``, in worker processes too,
    and the workspace for every orientation within the tilt lies within the untilted one."""
    kw = dict(z=2.0, x=(-0.5, 0.5), y=(0.5, 1.5), resolution=0.1, ccs=[[3, 4, 5, 6, 7, 8]])
    t = cablerank.workspace(robot, **kw, tilt=0.035)
    flat = cablerank.workspace(robot, **kw)
    with concurrent.futures.ThreadPoolExecutor(2) as ex:
        assert_identical(t, cablerank.workspace(robot, **kw, tilt=0.035, executor=ex, blocks_per_task=3))
    out = subprocess.run(
        [sys.executable, "-m", "cablerank", "workspace", str(example_path), "--z", "2", "--x=-0.5:0.5", "--y=0.5:1.5",
         "--resolution", "0.1", "--cc", "3,4,5,6,7,8", "--tilt", "0.035", "--json"],
        capture_output=True, text=True, check=True,
    )
    cli = json.loads(out.stdout)
    assert cli["configurations"] == t.configurations and cli["tilt"] == 0.035
    lo, hi = t.enclosure([3, 4, 5, 6, 7, 8])
    lo0, hi0 = flat.enclosure([3, 4, 5, 6, 7, 8])
    assert 0 < lo <= hi0
    with pytest.raises(cablerank.ArgumentError, match="tilt"):
        cablerank.workspace(robot, **kw, tilt=5.0)
