"""The certified workspace in Python: ``cablerank.workspace(robot, z=2, ...)``.

The region is paved by the Rust core into cells certified, for each CC, ``inside`` (valid at
every point of the cell), ``outside`` (invalid at every point) or ``boundary`` (neither
proven; no larger than ``resolution``). The region's blocks are split into tasks, each
computed by the native ``_workspace_chunk`` (all cores, the GIL released), locally or on any
``concurrent.futures``-style executor (``submit(fn, *args)`` returning futures with
``result()``: a ``ProcessPoolExecutor`` with the spawn context, a
``dask.distributed.Client``); the parts are joined by the core, so the result is identical
whatever the executor and the split.

Units: positions and the index in m, areas in m^2, volumes in m^3, ``rpy`` in degrees;
cables numbered from 1.
"""

from __future__ import annotations

import numbers
import time
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from ._native import ArgumentError, Robot, _workspace_blocks, _workspace_chunk, _workspace_join

#: Cell status names by code (the ``status`` array).
CELL_STATUS_NAMES = ("inside", "outside", "boundary", "not_computed")


def _range(value: Any, name: str) -> Tuple[float, float]:
    try:
        lo, hi = value
        return (float(lo), float(hi))
    except (TypeError, ValueError):
        raise ArgumentError(f"{name}: expected (lo, hi) in metres, found {value!r}") from None


class WorkspaceResult:
    """The certified workspace of the CCs over a region.

    - ``configurations``: one dict per CC, ``{"cables", "area" or "volume": {"inside",
      "boundary", "not_computed", "upper", "outside"}, "boundary_share"}``:
      ``inside <= area <= upper``;
    - ``ccs`` (int64, ``(k, 6)``), and the cells: ``lo``, ``hi`` (``(n, 3)``, m), ``status``
      (uint8, ``(n, k)``, codes of ``CELL_STATUS_NAMES``), ``best`` (``(n,)``, the row in ``ccs``
      of the CC with the largest certified lower bound of the index over the cell, -1 for
      none) and ``index_lo`` (m, NaN for none);
    - ``complete`` (False when a budget left cells ``not_computed``; the enclosures stay true);
    - ``to_dict()``: the document of ``cablerank workspace --json``.
    """

    def __init__(self, doc: Dict[str, Any]) -> None:
        arrays = doc.pop("arrays")
        self._doc = doc
        self.configurations: List[Dict[str, Any]] = doc["configurations"]
        self.complete: bool = doc["complete"]
        self.ccs = np.array(arrays["ccs"], dtype=np.int64).reshape(-1, 6)
        self.lo: np.ndarray = arrays["lo"]
        self.hi: np.ndarray = arrays["hi"]
        self.status: np.ndarray = arrays["status"]
        self.best: np.ndarray = arrays["best"]
        self.index_lo: np.ndarray = arrays["index_lo"]

    @property
    def measure(self) -> str:
        """``"area"`` (a slice) or ``"volume"`` (a box)."""
        return "area" if self._doc["region"]["dims"] == 2 else "volume"

    def enclosure(self, cables: Sequence[int]) -> Tuple[float, float]:
        """``(inside, upper)``: the certified enclosure of the CC's area (volume)."""
        want = sorted(int(c) for c in cables)
        for c in self.configurations:
            if c["cables"] == want:
                m = c[self.measure]
                return (m["inside"], m["upper"])
        raise ArgumentError(f"cables: {want} is not among the CCs of this workspace")

    def to_dict(self) -> Dict[str, Any]:
        """The document of ``cablerank workspace --json`` (plain Python)."""
        return dict(self._doc)

    def __repr__(self) -> str:
        return f"WorkspaceResult({self.measure}, {len(self.lo)} cells, {len(self.ccs)} CCs, complete={self.complete})"


def _compute_chunk(robot: Robot, region: Tuple[Tuple[float, float], ...], start: int, stop: int, kw: Dict[str, Any]) -> Dict[str, Any]:
    """One task (module level, so that executors can pickle it by reference)."""
    x, y, z = region
    return _workspace_chunk(robot, x, y, z, start, stop, **kw)


def workspace(
    robot: Robot,
    z: Optional[float] = None,
    *,
    zrange: Optional[Sequence[float]] = None,
    x: Optional[Sequence[float]] = None,
    y: Optional[Sequence[float]] = None,
    ccs: Optional[Sequence[Sequence[int]]] = None,
    rpy: Optional[Sequence[float]] = None,
    resolution: float = 0.01,
    max_cell: Optional[float] = None,
    max_cells: int = 20_000_000,
    max_radius: Optional[float] = None,
    tension_min: Optional[float] = None,
    tension_max: Optional[float] = None,
    tilt: Optional[float] = None,
    executor: Any = None,
    blocks_per_task: Optional[int] = None,
) -> WorkspaceResult:
    """The certified workspace of each CC of ``robot`` over the rectangle ``x`` x ``y`` at
    height ``z`` (m), or over the box with ``zrange=(lo, hi)``, at the orientation ``rpy``
    (degrees); ``x`` and ``y`` default to the anchors' range. ``ccs``: only these CCs (lists
    of six cables from 1). ``resolution``: the largest boundary cell (m). ``executor``: None
    to compute here (all cores), or a ``concurrent.futures``-style executor or a
    ``dask.distributed.Client``; ``blocks_per_task`` (default: all the blocks locally, 16
    per task with an executor). ``tension_min`` / ``tension_max`` (N) replace the robot's
    tension limits for every cable (SPEC section 1): a cell is inside only where every
    tension is proven within its limits. ``tilt`` (rad): inside only where the CC is proven
    valid for every orientation within ``tilt`` of ``rpy`` (SPEC section 7; slower, and a
    band of boundary cells remains). The same as ``cablerank workspace``; the result does
    not depend on the executor. Raises ``ArgumentError`` for a bad region or option."""
    if tension_min is not None or tension_max is not None:
        robot = robot.with_tension_limits(tension_min, tension_max)
    if (z is None) == (zrange is None):
        raise ArgumentError("z: give z (a slice) or zrange=(lo, hi) (a box), not both")
    lo_a, hi_a = robot.anchor_bounds()
    xr = _range(x, "x") if x is not None else (float(lo_a[0]), float(hi_a[0]))
    yr = _range(y, "y") if y is not None else (float(lo_a[1]), float(hi_a[1]))
    if z is not None:
        if not isinstance(z, numbers.Real):
            raise ArgumentError(f"z: expected a height in metres, found {z!r}")
        zr = (float(z), float(z))
    else:
        zr = _range(zrange, "zrange")
    if not isinstance(max_cells, numbers.Integral) or isinstance(max_cells, bool):
        raise ArgumentError(f"max_cells: expected a positive integer, found {max_cells!r}")
    if blocks_per_task is not None and (not isinstance(blocks_per_task, numbers.Integral) or isinstance(blocks_per_task, bool) or blocks_per_task < 1):
        raise ArgumentError(f"blocks_per_task: expected a positive integer, found {blocks_per_task!r}")
    region = (xr, yr, zr)
    kw: Dict[str, Any] = {
        "rpy": None if rpy is None else tuple(float(a) for a in rpy),
        "ccs": None if ccs is None else [[int(c) for c in s] for s in ccs],
        "resolution": float(resolution),
        "max_cell": None if max_cell is None else float(max_cell),
        "max_cells": int(max_cells),
        "max_radius": None if max_radius is None else float(max_radius),
        "tilt": None if tilt is None else float(tilt),
    }
    n = _workspace_blocks(xr, yr, zr)
    per = blocks_per_task or (n if executor is None else 16)
    bounds = [(s, min(n, s + per)) for s in range(0, n, per)]
    start = time.perf_counter()
    if executor is None:
        parts = [_compute_chunk(robot, region, s, e, kw) for s, e in bounds]
    else:
        futures = [executor.submit(_compute_chunk, robot, region, s, e, kw) for s, e in bounds]
        parts = [f.result() for f in futures]
    seconds = time.perf_counter() - start
    doc = _workspace_join(robot, xr, yr, zr, parts, rpy=kw["rpy"], seconds=seconds)
    return WorkspaceResult(doc)
