"""cablerank: certified analysis of the cable configurations of suspended cable-driven
parallel robots.

Every number is an enclosure computed with outward-rounded interval arithmetic by the
Rust core; every answer is proven, or reported as undecided with the reason. Units: lengths
in m, forces in N, mass in kg, gravity in m/s^2, orientation angles (``rpy``) in degrees;
cables are numbered from 1.

>>> import cablerank
>>> robot = cablerank.Robot.load("examples/merlet2015-8cable.toml")
>>> robot
Robot(name='merlet2015-8cable', num_cables=8, mass=1.0, gravity=9.81)
>>> [c.cables for c in robot.ccs((0, 1, 2)) if c.status == "valid"]
[[1, 2, 3, 4, 5, 6], [1, 3, 4, 5, 6, 8], [2, 3, 4, 5, 6, 7], [3, 4, 5, 6, 7, 8]]
>>> best = robot.rank((0, 1, 2)).configurations[0]   # criterion 1, best first
>>> best.cables, round(best.index.lo, 6), best.limiting.kind, best.limiting.cable
([2, 3, 4, 5, 6, 7], 0.7601, 'tension', 5)

The names mirror the Rust crate: ``Robot``, ``configurations``, ``tensions``, ``rank``,
``reach``, ``subcc``, ``uncertain``, ``map`` (the robustness map over a ``Grid``, optionally on a
``concurrent.futures``-style executor such as a ``dask.distributed.Client``), ``workspace``
(the certified workspace of each CC: cells proven inside, outside or boundary, same executors);
``Robot.ccs``, ``Robot.rank``, ``Robot.subcc`` and ``Robot.uncertain`` are the same analyses as methods;
``Robot.report`` writes the page of ``cablerank report``. Pictures with matplotlib:
``import cablerank.plot`` (``pip install 'cablerank[plot]'``; not imported here, so that
``import cablerank`` does not load matplotlib).
"""

from ._native import (
    ArgumentError,
    CablerankError,
    ConditionDistance,
    Configuration,
    ConfigurationError,
    ConfigurationSegments,
    Enclosure,
    Path,
    PathRankedConfiguration,
    PathRanking,
    PathSegments,
    Plan,
    PoseError,
    RankedConfiguration,
    Ranking,
    Robot,
    RobotFileError,
    SubccConfiguration,
    SubccReport,
    Surface,
    SurfaceRankedConfiguration,
    SurfaceRanking,
    Tensions,
    __version__,
    configurations,
    fk,
    rank,
    reach,
    subcc,
    tensions,
    uncertain,
)
from ._map import Grid, MapResult, map  # noqa: A004 - mirrors the Rust crate's `criteria::map`
from ._workspace import CELL_STATUS_NAMES, WorkspaceResult, workspace

__all__ = [
    "ArgumentError",
    "CablerankError",
    "ConditionDistance",
    "Configuration",
    "ConfigurationError",
    "ConfigurationSegments",
    "Enclosure",
    "Path",
    "PathRankedConfiguration",
    "PathRanking",
    "PathSegments",
    "Plan",
    "Grid",
    "MapResult",
    "PoseError",
    "RankedConfiguration",
    "Ranking",
    "Robot",
    "RobotFileError",
    "SubccConfiguration",
    "SubccReport",
    "Surface",
    "SurfaceRankedConfiguration",
    "SurfaceRanking",
    "Tensions",
    "WorkspaceResult",
    "CELL_STATUS_NAMES",
    "__version__",
    "configurations",
    "fk",
    "map",
    "rank",
    "reach",
    "subcc",
    "tensions",
    "uncertain",
    "workspace",
]
