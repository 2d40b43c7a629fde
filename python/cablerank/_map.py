"""The robustness map in Python: ``cablerank.map(robot, grid, executor=None)``.

The grid is split into chunks of consecutive points (x fastest, then y, then z); each
chunk is computed by the native ``_map_chunk`` (criterion 1 in index-only mode at every
point, all cores, the GIL released), locally or on any ``concurrent.futures``-style
executor (an object with ``submit(fn, *args)`` returning futures with ``result()``): a
``concurrent.futures.ProcessPoolExecutor``, or a ``dask.distributed.Client`` to run on a
cluster. Every point is computed on its own by the same code, so the assembled arrays are
identical to a local run, whatever the chunks and the executor.

Units: positions in m, the index in m, ``rpy`` in degrees; cables numbered from 1.
"""

from __future__ import annotations

import itertools
import numbers
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from ._native import ArgumentError, Robot, _map_chunk

Axis = Tuple[float, float, int]
AxisLike = Union[float, int, Sequence[float]]

#: Status names by code (the ``status_code`` array).
STATUS_NAMES = ("ok", "undecided", "no_valid_cc", "outside", "not_computed")


def _axis(value: AxisLike, name: str) -> Axis:
    if isinstance(value, bool):
        raise ArgumentError(f"grid axis {name}: expected a number or (lo, hi, n), found {value!r}")
    if isinstance(value, numbers.Real):
        return (float(value), float(value), 1)
    try:
        lo, hi, n = value  # type: ignore[misc]
    except (TypeError, ValueError):
        raise ArgumentError(f"grid axis {name}: expected a number or (lo, hi, n), found {value!r}") from None
    # n must be a whole positive number: 2.5 points is an error, not 2.
    if isinstance(n, bool) or not isinstance(n, numbers.Integral):
        if isinstance(n, numbers.Real) and float(n).is_integer():
            n = int(n)
        else:
            raise ArgumentError(f"grid axis {name}: n (the number of points) must be a whole number, found {n!r}")
    if n < 1:
        raise ArgumentError(f"grid axis {name}: n (the number of points) must be at least 1, found {n}")
    try:
        return (float(lo), float(hi), int(n))
    except (TypeError, ValueError):
        raise ArgumentError(f"grid axis {name}: lo and hi must be numbers in metres, found {lo!r}, {hi!r}") from None


@dataclass(frozen=True)
class Grid:
    """A grid of positions of the platform reference point (world frame, m): each axis is
    ``(lo, hi, n)``, ``n`` equally spaced values from ``lo`` to ``hi`` included, or one
    number. ``Grid(x=(-6, 6, 121), y=(-4, 4, 81), z=2)`` is a horizontal slice."""

    x: Axis
    y: Axis
    z: Axis

    def __init__(self, x: AxisLike, y: AxisLike, z: AxisLike) -> None:
        object.__setattr__(self, "x", _axis(x, "x"))
        object.__setattr__(self, "y", _axis(y, "y"))
        object.__setattr__(self, "z", _axis(z, "z"))

    @property
    def shape(self) -> Tuple[int, int, int]:
        """``(nz, ny, nx)``: the shape of the map's arrays."""
        return (self.z[2], self.y[2], self.x[2])

    @property
    def size(self) -> int:
        """Number of points."""
        return self.x[2] * self.y[2] * self.z[2]

    def values(self) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The values along x, y, z (m), as the core computes them (ends exact)."""
        return tuple(_axis_values(a) for a in (self.x, self.y, self.z))  # type: ignore[return-value]


def _axis_values(a: Axis) -> np.ndarray:
    lo, hi, n = a
    if n == 1:
        return np.array([lo])
    v = np.array([lo + (hi - lo) * i / (n - 1) for i in range(n)])
    v[0], v[-1] = lo, hi
    return v


def _as_grid(grid: Any) -> Grid:
    if isinstance(grid, Grid):
        return grid
    if isinstance(grid, dict):
        missing = [k for k in ("x", "y", "z") if k not in grid]
        if missing:
            raise ArgumentError(f"grid: the dict lacks the axes {missing} (expected keys x, y, z)")
        return Grid(grid["x"], grid["y"], grid["z"])
    try:
        x, y, z = grid
    except (TypeError, ValueError):
        raise ArgumentError(f"grid: expected a Grid, a dict {{'x', 'y', 'z'}} or three axes, found {grid!r}") from None
    return Grid(x, y, z)


class MapResult:
    """A robustness map: arrays of shape ``(nz, ny, nx)`` (``grid.shape``; index
    ``[iz, iy, ix]``), one entry per grid point.

    - ``x``, ``y``, ``z``: the axes (m);
    - ``valid_ccs``, ``undecided_ccs``: numbers of CCs proven valid / undecided;
    - ``best_cables`` (shape ``(nz, ny, nx, 6)``, 0 for none): the CC with the largest proven
      lower bound of the index; ``best_cc``: its position in the lexicographic order of the
      6-cable configurations (from 0; -1 for none);
    - ``index_lo``, ``index_hi``: its certified index enclosure (m; NaN for none; ``hi`` is
      inf when only ``index >= lo = max_radius`` is proven);
    - ``best_certified``: the best CC is proven best (certified, disjoint from the others);
    - ``status`` (str) and ``status_code`` (uint8, see ``STATUS_NAMES``): ``ok``,
      ``undecided``, ``no_valid_cc``, ``outside``, ``not_computed``; ``reason``: why a
      point is not ``ok`` (an object array of str or None).
    """

    def __init__(self, robot: Robot, grid: Grid, rpy: Tuple[float, float, float], tol: float, max_radius: float, arrays: Dict[str, Any]) -> None:
        self.robot = robot
        self.grid = grid
        self.rpy = rpy
        self.tol = tol
        self.max_radius = max_radius
        shape = grid.shape
        self.x, self.y, self.z = grid.values()
        self.valid_ccs: np.ndarray = arrays["valid_ccs"].reshape(shape)
        self.undecided_ccs: np.ndarray = arrays["undecided_ccs"].reshape(shape)
        self.best_cables: np.ndarray = arrays["best_cables"].reshape(shape + (6,))
        self.index_lo: np.ndarray = arrays["index_lo"].reshape(shape)
        self.index_hi: np.ndarray = arrays["index_hi"].reshape(shape)
        self.best_certified: np.ndarray = arrays["best_certified"].reshape(shape)
        self.status_code: np.ndarray = arrays["status"].reshape(shape)
        self.status: np.ndarray = np.array(STATUS_NAMES)[self.status_code]
        reasons = np.empty(grid.size, dtype=object)
        reasons[:] = arrays["reason"]
        self.reason: np.ndarray = reasons.reshape(shape)
        numbers = {c: k for k, c in enumerate(itertools.combinations(range(1, robot.num_cables + 1), 6))}
        flat = self.best_cables.reshape(-1, 6)
        self.best_cc: np.ndarray = np.array([numbers.get(tuple(int(c) for c in row), -1) for row in flat], dtype=np.int64).reshape(shape)

    @property
    def shape(self) -> Tuple[int, int, int]:
        """``(nz, ny, nx)``."""
        return self.grid.shape

    def positions(self) -> np.ndarray:
        """Every point's position, shape ``(nz, ny, nx, 3)`` (m)."""
        zz, yy, xx = np.meshgrid(self.z, self.y, self.x, indexing="ij")
        return np.stack([xx, yy, zz], axis=-1)

    def counts(self) -> Dict[str, int]:
        """Number of points of each status."""
        return {s: int((self.status == s).sum()) for s in STATUS_NAMES}

    def to_dict(self) -> Dict[str, Any]:
        """Plain Python: the grid and one dict per point (in grid order), as in
        ``cablerank map --json`` (``best_cc`` the cables, ``index`` ``{lo, hi}`` with
        ``hi`` None when only ``index >= lo`` is proven)."""
        pos = self.positions().reshape(-1, 3)
        pts: List[Dict[str, Any]] = []
        for k in range(self.grid.size):
            i = np.unravel_index(k, self.shape)
            has = self.best_cables[i][0] != 0
            hi = float(self.index_hi[i])
            pts.append({
                "position": [float(v) for v in pos[k]],
                "status": str(self.status[i]),
                "valid_ccs": int(self.valid_ccs[i]),
                "undecided_ccs": int(self.undecided_ccs[i]),
                "best_cc": [int(c) for c in self.best_cables[i]] if has else None,
                "index": {"lo": float(self.index_lo[i]), "hi": None if hi == np.inf else hi} if has else None,
                "best_certified": bool(self.best_certified[i]),
                "reason": self.reason[i],
            })
        axis = lambda a: {"lo": a[0], "hi": a[1], "n": a[2]}  # noqa: E731
        return {
            "grid": {"x": axis(self.grid.x), "y": axis(self.grid.y), "z": axis(self.grid.z), "order": "x fastest, then y, then z"},
            "rpy_deg": list(self.rpy),
            "tol": self.tol,
            "max_radius": self.max_radius,
            "counts": self.counts(),
            "points": pts,
        }

    def to_dataframe(self) -> Any:
        """A pandas DataFrame, one row per point in grid order: ``x, y, z, valid_ccs,
        best_cc`` (the cables as text ``"2 3 4 5 6 7"``, None for none), ``index_lo,
        index_hi, status, best_certified, reason``. Needs pandas."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("MapResult.to_dataframe needs pandas (pip install pandas)") from e
        pos = self.positions().reshape(-1, 3)
        cables = self.best_cables.reshape(-1, 6)
        return pd.DataFrame({
            "x": pos[:, 0],
            "y": pos[:, 1],
            "z": pos[:, 2],
            "valid_ccs": self.valid_ccs.ravel(),
            "best_cc": [" ".join(str(int(c)) for c in row) if row[0] else None for row in cables],
            "index_lo": self.index_lo.ravel(),
            "index_hi": self.index_hi.ravel(),
            "status": self.status.ravel(),
            "best_certified": self.best_certified.ravel(),
            "reason": self.reason.ravel(),
        })

    def __repr__(self) -> str:
        c = self.counts()
        shown = ", ".join(f"{k}={v}" for k, v in c.items() if v)
        return f"MapResult(shape={self.shape}, {shown})"


def _compute_chunk(robot: Robot, grid: Tuple[Axis, Axis, Axis], start: int, stop: int, rpy: Optional[Tuple[float, float, float]], tol: float, max_radius: Optional[float], max_boxes: int) -> Dict[str, Any]:
    """One chunk (module level, so that executors can pickle it by reference)."""
    x, y, z = grid
    return _map_chunk(robot, x, y, z, start, stop, rpy=rpy, tol=tol, max_radius=max_radius, max_boxes=max_boxes)


def map(  # noqa: A001 - the name mirrors the Rust crate's `criteria::map`
    robot: Robot,
    grid: Union[Grid, Dict[str, AxisLike], Sequence[AxisLike]],
    executor: Any = None,
    *,
    rpy: Optional[Sequence[float]] = None,
    tol: float = 1e-9,
    max_radius: Optional[float] = None,
    max_boxes: int = 200_000,
    chunk_size: Optional[int] = None,
) -> MapResult:
    """The robustness map of ``robot`` over ``grid`` at constant orientation ``rpy``
    (degrees): at every point, what ``robot.rank(point, index_only=True)`` gives (the
    number of valid CCs, the best CC by the largest proven lower bound of the index, its
    index enclosure, and the point's status; the enclosures agree with ``rank``'s to
    ``tol``: the map shares one expansion of the determinants among its points).

    ``grid``: a ``Grid``, a dict ``{"x": .., "y": .., "z": ..}`` or a triple, each axis
    ``(lo, hi, n)`` in m or one number. ``executor``: None to compute here (all cores), or
    any object with ``submit(fn, *args)`` whose futures have ``result()``:
    ``concurrent.futures.ProcessPoolExecutor(mp_context=multiprocessing.get_context("spawn"))``
    (spawn, not fork: a forked child of a process that already ran a map deadlocks in
    rayon's thread pool), or ``dask.distributed.Client(address)``
    to run on a cluster (every worker needs cablerank installed; the robot is sent as its
    TOML text). ``chunk_size``: points per task (default: the whole grid locally, about
    1000 points per task with an executor). The result does not depend on the executor or
    the chunks. Raises ``ArgumentError`` for a bad grid or option."""
    g = _as_grid(grid)
    axes = (g.x, g.y, g.z)
    rpy_t = None if rpy is None else tuple(float(a) for a in rpy)
    n = g.size
    if chunk_size is None:
        chunk_size = n if executor is None else 1000
    elif isinstance(chunk_size, bool) or not isinstance(chunk_size, numbers.Integral) or chunk_size < 1:
        raise ArgumentError(f"chunk_size: expected a positive whole number of points per task, found {chunk_size!r}")
    chunk_size = int(chunk_size)
    bounds = [(s, min(n, s + chunk_size)) for s in range(0, n, chunk_size)] or [(0, 0)]
    if executor is None:
        parts = [_compute_chunk(robot, axes, s, e, rpy_t, tol, max_radius, max_boxes) for s, e in bounds]
    else:
        futures = [executor.submit(_compute_chunk, robot, axes, s, e, rpy_t, tol, max_radius, max_boxes) for s, e in bounds]
        parts = [f.result() for f in futures]
    arrays: Dict[str, Any] = {}
    for key in ("valid_ccs", "undecided_ccs", "best_cables", "index_lo", "index_hi", "best_certified", "status"):
        arrays[key] = np.concatenate([p[key] for p in parts])
    arrays["reason"] = [r for p in parts for r in p["reason"]]
    return MapResult(robot, g, rpy_t or (0.0, 0.0, 0.0), tol, parts[0]["max_radius"], arrays)
