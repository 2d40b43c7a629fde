"""Type stubs of ``cablerank._native``, the private native module that ``cablerank``
re-exports. Keep in step with python/src/*.rs; tests/test_stubs.py checks that every public
name, method and property of the module appears here and the other way round.

Units everywhere: lengths in m, forces (tensions) in N, mass in kg, gravity in m/s^2,
orientation angles ``rpy`` (roll, pitch, yaw; ``R = Rz(yaw) Ry(pitch) Rx(roll)``) in
degrees. Cables are numbered from 1. Every enclosure is certified (outward-rounded interval
arithmetic); what could not be proven is reported as undecided or not certified, with the
reason.
"""

from __future__ import annotations

import os
from typing import Any, Dict, List, Literal, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

_FloatArray = npt.NDArray[np.float64]
_Position = Union[Sequence[float], npt.ArrayLike]
"""Three numbers x, y, z in metres (world frame), as a sequence or a numpy array."""
_Angles = Union[Sequence[float], npt.ArrayLike]
"""Three angles roll, pitch, yaw in degrees."""
_Status = Literal["valid", "invalid", "undecided"]

# --- errors -------------------------------------------------------------------------------

class CablerankError(Exception):
    """Base class of every error raised by cablerank. ``str(err)`` is the core's message
    (naming the file, field or argument); ``err.kind`` is the core's error kind."""

    kind: str
    """One of io, syntax, field, too_few_cables, duplicate_cable, not_suspended_robot,
    invalid_pose, attachment_at_anchor, not_suspended, invalid_configuration,
    invalid_argument."""

class RobotFileError(CablerankError):
    """A robot description could not be read or is not valid (kinds io, syntax, field,
    too_few_cables, duplicate_cable, not_suspended_robot). The message names the file (or
    ``<robot given in memory>``) and the field, e.g. ``cable[3].anchor[1]``."""

class PoseError(CablerankError):
    """A pose cannot be used (kinds invalid_pose, attachment_at_anchor, not_suspended):
    malformed, not finite, outside the frame, or not a suspended equilibrium pose."""

class ConfigurationError(CablerankError):
    """A cable configuration given by the caller is not usable (kind
    invalid_configuration): not 6 distinct cables numbered from 1 to m."""

class ArgumentError(CablerankError, ValueError):
    """An argument is out of its domain (kind invalid_argument), e.g. a tolerance or a
    radius that is not positive. Also a ``ValueError``."""

# --- robot --------------------------------------------------------------------------------

class Robot:
    """A suspended cable-driven parallel robot with m >= 6 cables (immutable).

    Anchors ``A_i`` are in the world frame, attachments ``B_i`` in the platform frame (m);
    the platform mass is in kg and gravity in m/s^2. Two robots are equal when every field,
    names included, is equal.
    """

    @staticmethod
    def load(path: Union[str, os.PathLike[str]]) -> Robot:
        """Load a robot file (TOML), or import one by its extension: ``.wcrfx`` (WireX) or
        ``.xml`` (a CASPR cables file ``X_cables.xml``, with ``X_bodies.xml`` beside it), with
        the file's mass and centre of mass; what the file holds beyond the geometry is not
        carried over (``cablerank import`` lists it). Raises ``RobotFileError`` naming the
        file and the field (e.g. ``platform.mass``, ``cable[3].anchor[1]``,
        ``chain[3].base@x``); kind ``not_suspended_robot`` for an imported robot that is not
        suspended."""
    @staticmethod
    def from_toml(text: str) -> Robot:
        """A robot from TOML text in the schema of robot files (the inverse of
        ``to_toml``). Raises ``RobotFileError`` naming the field. Robots pickle as their
        TOML text (for executors and dask workers)."""
    @staticmethod
    def from_arrays(
        anchors: npt.ArrayLike,
        attachments: npt.ArrayLike,
        mass: float = 1.0,
        center_of_mass: Optional[_Position] = (0.0, 0.0, 0.0),
        gravity: float = 9.81,
    ) -> Robot:
        """Build a robot from arrays of shape (m, 3): ``anchors`` (world frame, m) and
        ``attachments`` (platform frame, m), one row per cable; ``mass`` in kg,
        ``center_of_mass`` in the platform frame (m; None for the origin), ``gravity`` in
        m/s^2. Raises ``RobotFileError`` (kind field, too_few_cables, duplicate_cable)."""
    @property
    def name(self) -> str:
        """The robot's name (from its file; ``"robot"`` for ``from_arrays``)."""
    @property
    def num_cables(self) -> int:
        """Number of cables m."""
    @property
    def anchors(self) -> _FloatArray:
        """Anchors ``A_i``, shape (m, 3), world frame, m (a copy)."""
    @property
    def attachments(self) -> _FloatArray:
        """Attachments ``B_i``, shape (m, 3), platform frame, m (a copy)."""
    @property
    def cable_names(self) -> List[Optional[str]]:
        """Optional cable names, in cable order (None where the file gives none)."""
    @property
    def mass(self) -> float:
        """Platform mass, kg."""
    @property
    def gravity(self) -> float:
        """Gravitational acceleration, m/s^2."""
    @property
    def center_of_mass(self) -> _FloatArray:
        """Centre of mass ``G``, platform frame, m, shape (3,)."""
    @property
    def default_max_radius(self) -> float:
        """Default search radius of criterion 1 (m): the diagonal of the anchors' bounding
        box."""
    def anchor_bounds(self) -> Tuple[_FloatArray, _FloatArray]:
        """Axis-aligned bounding box of the anchors, ``(lo, hi)``, each of shape (3,), m."""
    def with_mass(self, mass: float) -> Robot:
        """The same robot with another platform mass (kg)."""
    def to_toml(self) -> str:
        """The robot in the TOML schema of robot files (reads back exactly)."""
    def ccs(self, pose: _Position, rpy: Optional[_Angles] = None) -> List[Configuration]:
        """Every 6-cable configuration at ``pose`` (x, y, z in m; ``rpy`` in degrees) with
        its certified status and tensions, in lexicographic order of the cables. Same as
        ``cablerank.configurations(robot, pose, rpy)``. Raises ``PoseError``."""
    def tensions(self, pose: _Position, cables: Sequence[int], rpy: Optional[_Angles] = None) -> Configuration:
        """Certified tensions (N) of one configuration (6 cables numbered from 1) at
        ``pose``. Raises ``PoseError``, ``ConfigurationError``."""
    def rank(
        self,
        pose: _Position,
        tol: float = 1e-9,
        max_radius: Optional[float] = None,
        rpy: Optional[_Angles] = None,
        max_boxes: int = 200000,
        index_only: bool = False,
    ) -> Ranking:
        """Criterion 1 at ``pose`` (x, y, z in m; ``rpy`` in degrees): the valid
        configurations ranked by decreasing index, then the undecided ones. ``tol`` is the
        width asked of every distance enclosure (m), ``max_radius`` the search radius (m;
        None for ``default_max_radius``), ``max_boxes`` the box budget per condition;
        ``index_only`` certifies the index but gives conditions farther than it only a
        lower bound (faster). Same as ``cablerank.rank(robot, ...)``. Raises ``PoseError``, ``ArgumentError``."""
    def reach(
        self,
        pose: _Position,
        cables: Sequence[int],
        tol: float = 1e-9,
        max_radius: Optional[float] = None,
        rpy: Optional[_Angles] = None,
        max_boxes: int = 200000,
        index_only: bool = False,
    ) -> RankedConfiguration:
        """Criterion 1 for one configuration (6 cables numbered from 1); options as for
        ``rank``. Distances are computed only when the configuration is valid."""
    def __eq__(self, other: object) -> bool: ...
    def __repr__(self) -> str: ...

# --- statics ------------------------------------------------------------------------------

class Tensions:
    """Interval tensions of a configuration, N, one per cable of the configuration:
    ``lo[k] <= t_k <= hi[k]`` is proven."""

    @property
    def lo(self) -> _FloatArray:
        """Lower bounds, N, shape (6,)."""
    @property
    def hi(self) -> _FloatArray:
        """Upper bounds, N, shape (6,)."""
    @property
    def mid(self) -> _FloatArray:
        """Midpoints, N, shape (6,) (not certified: for display and plots)."""
    def __len__(self) -> int: ...
    def __repr__(self) -> str: ...

class Configuration:
    """A 6-cable configuration at a pose with its certified status and tensions."""

    @property
    def cables(self) -> List[int]:
        """The 6 cables, numbered from 1, increasing."""
    @property
    def status(self) -> _Status:
        """``"valid"`` (every tension proven positive), ``"invalid"`` (some tension proven
        negative) or ``"undecided"`` (a sign could not be proven; see ``reason``)."""
    @property
    def tensions(self) -> Optional[Tensions]:
        """Tension enclosures in N, in the order of ``cables``; None when the wrench
        matrix is not proven regular."""
    @property
    def det_sign(self) -> Optional[int]:
        """Sign of the determinant of the wrench matrix when proven (+1 or -1)."""
    @property
    def reason(self) -> Optional[str]:
        """Why the status is undecided or invalid, for people; None otherwise."""
    def to_dict(self) -> Dict[str, Any]:
        """This configuration's entry in ``cablerank ccs --json``: ``cables``, ``status``,
        ``tensions`` (list of ``{"lo", "hi"}`` in N, or None), ``det_sign``, ``reason``."""
    def __repr__(self) -> str: ...

def configurations(robot: Robot, pose: _Position, rpy: Optional[_Angles] = None) -> List[Configuration]:
    """Every 6-cable configuration of ``robot`` at ``pose`` (x, y, z in m; ``rpy`` in
    degrees) with its certified status and tensions, in lexicographic order of the cables.
    Raises ``PoseError``."""

def tensions(robot: Robot, pose: _Position, cables: Sequence[int], rpy: Optional[_Angles] = None) -> Configuration:
    """Certified tensions (N) of the configuration ``cables`` (6 cables numbered from 1) of
    ``robot`` at ``pose``. Raises ``PoseError``, ``ConfigurationError``."""

# --- criteria -----------------------------------------------------------------------------

class Enclosure:
    """A certified enclosure ``lo <= r <= hi`` of a distance, m; ``hi`` is None when only
    ``r >= lo`` is proven (no zero within the search radius; then ``lo`` is the radius)."""

    @property
    def lo(self) -> float:
        """Proven lower bound, m."""
    @property
    def hi(self) -> Optional[float]:
        """Proven upper bound, m, or None when only the lower bound is proven."""
    @property
    def width(self) -> float:
        """``hi - lo``, m (infinite when ``hi`` is None)."""
    def contains(self, x: float) -> bool:
        """Whether ``lo <= x <= hi`` (x in m)."""
    def __eq__(self, other: object) -> bool: ...
    def __repr__(self) -> str: ...

class ConditionDistance:
    """The distance from the pose to the zero set of one determinant, at constant
    orientation: a tension reaching zero (``kind == "tension"``, for ``cable``) or a
    singularity (``kind == "singularity"``)."""

    @property
    def kind(self) -> Literal["tension", "singularity"]:
        """``"tension"`` or ``"singularity"``."""
    @property
    def cable(self) -> Optional[int]:
        """The cable whose tension reaches zero (numbered from 1); None for the
        singularity."""
    @property
    def distance(self) -> Enclosure:
        """Certified enclosure of the distance, m."""
    @property
    def witness(self) -> Optional[_FloatArray]:
        """Certificate of the upper bound, world frame, m, shape (2, 3): the ends of a
        segment on which the determinant has proven opposite signs (``witness_kind ==
        "sign_change"``) or the corners lo, hi of a box in which Krawczyk proved a zero
        (``"krawczyk"``); None when there is no upper bound."""
    @property
    def witness_kind(self) -> Optional[Literal["sign_change", "krawczyk"]]:
        """``"sign_change"``, ``"krawczyk"``, or None (see ``witness``)."""
    @property
    def certified(self) -> bool:
        """True when the enclosure is as narrow as asked (width <= tol), or is the proven
        one-sided ``r >= max_radius``."""
    @property
    def reason(self) -> Optional[str]:
        """Why not certified, for people; None when certified."""
    @property
    def boxes(self) -> int:
        """Boxes processed by the branch and bound."""
    @property
    def proven_degree(self) -> int:
        """Highest degree of the determinant whose coefficients provably do not vanish."""
    @property
    def max_coefficient_above_3(self) -> float:
        """Largest magnitude of the determinant's coefficients above degree 3."""
    def to_dict(self) -> Dict[str, Any]:
        """This condition as in ``cablerank rank --json``."""
    def __repr__(self) -> str: ...

class RankedConfiguration:
    """One configuration ranked by criterion 1: its index is the smallest distance (m) from
    the pose to a zero of a tension or to a singularity, at constant orientation."""

    @property
    def cables(self) -> List[int]:
        """The 6 cables, numbered from 1, increasing."""
    @property
    def status(self) -> _Status:
        """Status at the pose (distances are computed for valid configurations only)."""
    @property
    def tensions(self) -> Optional[Tensions]:
        """Tension enclosures at the pose, N, in the order of ``cables``, or None."""
    @property
    def index(self) -> Enclosure:
        """Certified enclosure of the index, m: the minimum of the distances."""
    @property
    def limiting(self) -> Optional[ConditionDistance]:
        """The condition giving the index's upper bound (the limiting one), or None."""
    @property
    def conditions(self) -> List[ConditionDistance]:
        """The distances: tension conditions in the order of ``cables``, then the
        singularity."""
    @property
    def certified(self) -> bool:
        """True when every condition is certified."""
    @property
    def reason(self) -> Optional[str]:
        """Why not certified (or why undecided), for people; None otherwise."""
    def to_dict(self) -> Dict[str, Any]:
        """This configuration as in ``cablerank rank --json``."""
    def __repr__(self) -> str: ...

class Ranking:
    """The configurations at a pose ranked by criterion 1: valid ones by decreasing index,
    then the undecided ones (with their reason); invalid ones are left out."""

    @property
    def configurations(self) -> List[RankedConfiguration]:
        """The ranked configurations, best first."""
    @property
    def order_certified(self) -> bool:
        """True when consecutive valid configurations have disjoint index enclosures (the
        order is proven)."""
    @property
    def max_radius(self) -> float:
        """Search radius used, m."""
    @property
    def tol(self) -> float:
        """Width asked of every distance enclosure, m."""
    @property
    def pose(self) -> _FloatArray:
        """_Position of the platform, world frame, m, shape (3,)."""
    @property
    def rpy(self) -> _FloatArray:
        """Orientation of the platform: roll, pitch, yaw in degrees, shape (3,)."""
    def to_dict(self) -> Dict[str, Any]:
        """The document printed by ``cablerank rank --json``, as ``json.loads`` gives it:
        ``robot``, ``pose``, ``max_radius``, ``tol``, ``order_certified``,
        ``configurations``."""
    def __len__(self) -> int: ...
    def __repr__(self) -> str: ...

def rank(
    robot: Robot,
    pose: _Position,
    tol: float = 1e-9,
    max_radius: Optional[float] = None,
    rpy: Optional[_Angles] = None,
    max_boxes: int = 200000,
    index_only: bool = False,
) -> Ranking:
    """Criterion 1 for ``robot`` at ``pose`` (x, y, z in m; ``rpy`` in degrees): every
    valid configuration ranked by decreasing index, then the undecided ones. ``tol`` is the
    width asked of every distance enclosure (m), ``max_radius`` the search radius (m; None
    for the diagonal of the anchors' bounding box), ``max_boxes`` the box budget per
    condition; ``index_only`` certifies the index but gives conditions farther than it
    only a lower bound (faster). Raises ``PoseError``, ``ArgumentError``."""

def reach(
    robot: Robot,
    pose: _Position,
    cables: Sequence[int],
    tol: float = 1e-9,
    max_radius: Optional[float] = None,
    rpy: Optional[_Angles] = None,
    max_boxes: int = 200000,
    index_only: bool = False,
) -> RankedConfiguration:
    """Criterion 1 for one configuration ``cables`` (6 cables numbered from 1) of
    ``robot`` at ``pose``; options as for ``rank``. Raises ``PoseError``,
    ``ConfigurationError``, ``ArgumentError``."""

# --- command line -------------------------------------------------------------------------

def main(argv: Sequence[str]) -> int:
    """Run the ``cablerank`` command line with ``argv`` (``argv[0]`` is the program name)
    and return its exit code; the same code as the Rust binary."""

# --- robustness map (native half of cablerank.map, in cablerank/_map.py) ------------------

def _map_chunk(
    robot: Robot,
    x: Tuple[float, float, int],
    y: Tuple[float, float, int],
    z: Tuple[float, float, int],
    start: int,
    stop: int,
    rpy: Optional[_Angles] = None,
    tol: float = 1e-9,
    max_radius: Optional[float] = None,
    max_boxes: int = 200_000,
) -> Dict[str, Any]:
    """Points ``start..stop`` (x fastest) of the grid as flat arrays; see ``cablerank.map``."""
