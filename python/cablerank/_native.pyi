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
from typing import Any, Dict, List, Literal, Optional, Sequence, Tuple, Union, overload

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
    def load(
        path: Union[str, os.PathLike[str]],
        tension_min: Optional[float] = None,
        tension_max: Optional[float] = None,
    ) -> Robot:
        """Load a robot file (TOML), or import one by its extension: ``.wcrfx`` (WireX) or
        ``.xml`` (CASPR); ``tension_min`` / ``tension_max`` (N) replace every cable's tension
        limits (the file's ``[tension]`` and ``tension = [min, max]``). Robot files are TOML or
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
        mass: float,
        center_of_mass: Optional[_Position] = (0.0, 0.0, 0.0),
        gravity: float = 9.81,
        tension_min: Optional[float] = None,
        tension_max: Optional[float] = None,
    ) -> Robot:
        """Build a robot from arrays of shape (m, 3): ``anchors`` (world frame, m) and
        ``attachments`` (platform frame, m), one row per cable; ``mass`` in kg (required:
        without it, ``RobotFileError`` naming ``platform.mass``), ``center_of_mass`` in the
        platform frame (m; None for the origin), ``gravity`` in m/s^2; ``tension_min`` /
        ``tension_max`` the tension limits of every cable (N; default 0 and none). Raises
        ``RobotFileError`` (kind field, too_few_cables, duplicate_cable)."""
    def with_tension_limits(self, min: Optional[float] = None, max: Optional[float] = None) -> Robot:
        """The same robot with every cable's tension limits replaced where given (N;
        ``float("inf")`` for no maximum). A configuration is then valid where every tension
        is proven within its limits, and criterion 1 measures the distance to where a tension
        reaches its minimum or its maximum. Raises ``ArgumentError`` naming the limit."""
    @property
    def tension_limits(self) -> List[Tuple[float, float]]:
        """``(min, max)`` of every cable, N (``max`` is ``inf`` when there is none)."""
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
    def ccs(
        self,
        pose: _Position,
        rpy: Optional[_Angles] = None,
        tension_min: Optional[float] = None,
        tension_max: Optional[float] = None,
    ) -> List[Configuration]:
        """Every 6-cable configuration at ``pose`` (x, y, z in m; ``rpy`` in degrees) with
        its certified status and tensions, in lexicographic order of the cables. Same as
        ``cablerank.configurations(robot, pose, rpy)``. Raises ``PoseError``."""
    def tensions(self, pose: _Position, cables: Sequence[int], rpy: Optional[_Angles] = None) -> Configuration:
        """Certified tensions (N) of one configuration (6 cables numbered from 1) at
        ``pose``. Raises ``PoseError``, ``ConfigurationError``."""
    @overload
    def rank(
        self,
        pose: _Position,
        tol: float = 1e-9,
        max_radius: Optional[float] = None,
        rpy: Optional[_Angles] = None,
        max_boxes: int = 200000,
        index_only: bool = False,
        tension_min: Optional[float] = None,
        tension_max: Optional[float] = None,
    ) -> Ranking:
        """Criterion 1 at ``pose`` (x, y, z in m; ``rpy`` in degrees): the valid
        configurations ranked by decreasing index, then the undecided ones. ``tol`` is the
        width asked of every distance enclosure (m), ``max_radius`` the search radius (m;
        None for ``default_max_radius``), ``max_boxes`` the box budget per condition;
        ``index_only`` certifies the index but gives conditions farther than it only a
        lower bound (faster). ``tension_min`` / ``tension_max`` (N) replace the cables' tension
        limits. Same as ``cablerank.rank(robot, ...)``. Raises ``PoseError``, ``ArgumentError``."""
    @overload
    def rank(
        self,
        pose: _Position,
        *,
        tilt: Optional[float] = None,
        rotation_index: bool = False,
        max_radius: Optional[float] = None,
        rpy: Optional[_Angles] = None,
        cables: Optional[Sequence[int]] = None,
        tension_min: Optional[float] = None,
        tension_max: Optional[float] = None,
    ) -> Dict[str, Any]:
        """Criterion 1 when the platform tilts (SPEC section 7), as the dictionary of
        ``cablerank rank --tilt THETA --rotation-index --json``: with ``tilt`` (rad), the
        tilt-tolerant index r(tilt) of every valid configuration (or of ``cables``), an
        enclosure ``{"lo", "hi"}`` (m) with a witness (an orientation within ``tilt``, Cayley
        parameters ``q``, and a segment with a proven sign change); with ``rotation_index``,
        the largest tilt (rad) each configuration survives at the pose."""
    @overload
    def rank(
        self,
        *,
        path: Path,
        tol: float = 1e-9,
        max_radius: Optional[float] = None,
        rpy: Optional[_Angles] = None,
        max_boxes: int = 200000,
        cables: Optional[Sequence[int]] = None,
        tension_min: Optional[float] = None,
        tension_max: Optional[float] = None,
        tilt: Optional[float] = None,
    ) -> PathRanking:
        """Criterion 1 along ``path`` at constant orientation ``rpy`` (degrees): for every
        configuration valid on the whole path, the index on the path (the minimum over the
        path of the pose index, certified to ``tol`` m), where it is reached and a witness;
        the others get their validity intervals. ``cables``: one configuration only.
        With ``tilt`` (rad): each configuration valid on the whole path also gets its
        tilt-tolerant index along it (``to_dict()["tilt"]``: valid within ``r`` of every
        path point for every orientation within ``tilt``, with a witness: an orientation
        ``q``, a path point and a segment) and the ranking is by it. Raises ``PoseError`` (a path leaving the frame), ``ConfigurationError`` (no CC
        valid anywhere on the path, bad cables), ``ArgumentError``."""
    @overload
    def rank(
        self,
        *,
        surface: Surface,
        tol: float = 1e-9,
        max_radius: Optional[float] = None,
        rpy: Optional[_Angles] = None,
        max_boxes: int = 200000,
        cables: Optional[Sequence[int]] = None,
        tension_min: Optional[float] = None,
        tension_max: Optional[float] = None,
        tilt: Optional[float] = None,
    ) -> SurfaceRanking:
        """Criterion 1 over ``surface`` at constant orientation ``rpy`` (degrees): for every
        configuration proven valid on the whole surface, the index over the surface (the
        minimum over the surface of the pose index, certified to ``tol`` m), where it is
        reached (enclosures of ``u`` and ``v``) and a witness; the others get a certificate
        that they are not valid on the whole surface, or are undecided with the reason.
        ``cables``: one configuration only. ``tilt`` (rad): as along a path, the
        tilt-tolerant index over the surface. Raises ``PoseError`` (a surface leaving the
        frame), ``ConfigurationError`` (bad cables), ``ArgumentError``."""
    def plan(
        self,
        path: Path,
        rpy: Optional[_Angles] = None,
        slack_margin: float = 0.05,
        grid: int = 64,
        tol: float = 1e-9,
        tension_min: Optional[float] = None,
        tension_max: Optional[float] = None,
    ) -> Plan:
        """A CC schedule along ``path``: portions, each with one configuration valid on all
        of it, chosen on a grid of ``grid`` steps to maximise the smallest index along the
        way (ties within 1e-6 m: fewest switches), each portion's index certified to ``tol``
        m; for the cables outside each portion's CC, the length to command (their certified
        largest length on the portion + ``slack_margin``, m). Raises ``PoseError``,
        ``ConfigurationError`` (no schedule), ``ArgumentError``."""
    def segments(
        self,
        path: Path,
        rpy: Optional[_Angles] = None,
        tol: float = 1e-10,
        max_boxes: int = 2000000,
        tension_min: Optional[float] = None,
        tension_max: Optional[float] = None,
    ) -> PathSegments:
        """The validity intervals of every 6-cable configuration along ``path`` at constant
        orientation ``rpy`` (degrees); each end is a certified enclosure of width at most
        ``tol`` (units of t) of the parameter where a determinant changes sign. Raises
        ``PoseError`` (a path leaving the frame), ``ConfigurationError`` (no CC valid
        anywhere on the path), ``ArgumentError``."""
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
    def fk(
        self,
        lengths: Optional[Sequence[float]] = None,
        from_pose: Optional[_Position] = None,
        cc: Optional[Sequence[int]] = None,
        slack: float = 0.05,
        rpy: Optional[_Angles] = None,
        region: Optional[Sequence[Tuple[float, float]]] = None,
        max_rotation: Optional[float] = None,
        max_boxes: int = 2000000,
        time_limit: Optional[float] = 60.0,
        geometric: bool = False,
    ) -> Dict[str, Any]:
        """Forward kinematics (SPEC section 8): every equilibrium for the cable lengths
        ``lengths`` (m, one per cable), or for the lengths at ``from_pose`` with ``cc`` at its
        lengths and the other cables ``slack`` m longer; ``region`` ((lo, hi) per axis, m) and
        ``max_rotation`` (rad, around ``rpy``) restrict the search; ``time_limit`` (s) and
        ``max_boxes`` are the budgets. Returns the dictionary of ``cablerank fk --json``
        (``complete``, ``equilibria``, ``undecided``). ``geometric=True``: the Gough-Stewart
        forward kinematics of a 6-cable robot over ``region``. Same as ``cablerank.fk``."""
    def subcc(
        self,
        pose: _Position,
        cc: Optional[Sequence[int]] = None,
        radius: float = 0.03,
        max_rotation: float = 0.1,
        rpy: Optional[_Angles] = None,
        max_boxes: int = 2000000,
        safe_radius: bool = False,
        safe_radius_cap: float = 0.1,
        tension_min: Optional[float] = None,
        tension_max: Optional[float] = None,
        engine: str = "fk",
    ) -> SubccReport:
        """Criterion 2 at ``pose`` (x, y, z in m; ``rpy`` in degrees): for the CC ``cc`` (6
        cables numbered from 1, proven valid at the pose; None for every valid CC), is there
        a pose within ``radius`` (m) and ``max_rotation`` (rad) where a proper subset of its
        cables, at their nominal lengths, holds the platform with the others slack?
        ``safe_radius`` also encloses the largest safe radius up to ``safe_radius_cap`` (m).
        ``tension_min`` / ``tension_max`` (N) replace every cable's limits (the subset must
        hold the platform with tensions within them). ``engine``: ``"fk"`` (the forward
        kinematics' search restricted to the CC, one search for all subsets, ``max_boxes`` its
        budget) or ``"direct"`` (each subset's own system, ``max_boxes`` per subset), as
        ``cablerank subcc --engine``. Same as ``cablerank.subcc(robot, ...)``. Raises ``PoseError``,
        ``ConfigurationError``, ``ArgumentError``."""
    def uncertain(
        self,
        pose: Optional[_Position] = None,
        cc: Optional[Sequence[int]] = None,
        dA: float = 0.005,
        dB: float = 0.001,
        drho: float = 0.005,
        ball: float = 0.05,
        ball_rotation: Optional[float] = None,
        slack_margin: float = 0.01,
        max_scale: bool = False,
        max_boxes: Optional[int] = None,
        rpy: Optional[_Angles] = None,
        path: Optional[Path] = None,
        surface: Optional[Surface] = None,
        tension_min: Optional[float] = None,
        tension_max: Optional[float] = None,
    ) -> Dict[str, Any]:
        """Criterion 3 at ``pose`` (or along ``path`` or over ``surface``, ``cc`` required): is the CC ``cc`` (6
        cables numbered from 1) still valid with anchors within ``dA``, attachments within
        ``dB`` (m, per coordinate) and lengths within ``drho`` (m)? The real pose is sought
        within ``ball`` (m) and ``ball_rotation`` (rad; default ball / largest attachment
        radius). ``max_scale`` also encloses the largest uniform factor on the bounds that
        keeps it robust; ``cc=None``: every valid CC with its margin, best first.
        ``max_boxes`` (box budget of one verdict): default 10000 at a pose, 20000 along a
        path or over a surface. Returns
        the ``cablerank uncertain --json`` document: each of ``configurations`` has
        ``verdict`` ("robust", "not_robust" with a certified ``witness``, "undecided" with
        the ``reason``), ``tensions`` enclosures, ``slack`` and ``max_scale``.
        ``tension_min`` / ``tension_max`` (N) replace every cable's limits: robust means every
        tension within them for every model. Same as
        ``cablerank.uncertain(robot, ...)``. Raises ``PoseError``, ``ConfigurationError``,
        ``ArgumentError``."""
    def attachment_points(self, pose: _Position, rpy: Optional[_Angles] = None) -> _FloatArray:
        """World coordinates ``b_i = c + R B_i`` of the attachments at ``pose`` (m; ``rpy``
        in degrees), shape (m, 3): floating point, for plots (not certified). Raises
        ``PoseError`` for a malformed pose."""
    def report(
        self,
        pose: _Position,
        path: Optional[Path] = None,
        rpy: Optional[_Angles] = None,
        radius: float = 0.03,
        max_rotation: float = 0.1,
        file: Optional[Union[str, os.PathLike[str]]] = None,
        dA: float = 0.005,
        dB: float = 0.001,
        drho: float = 0.005,
        max_boxes: Optional[int] = None,
        tension_min: Optional[float] = None,
        tension_max: Optional[float] = None,
    ) -> str:
        """The page of ``cablerank report``: one self-contained HTML document (inline CSS
        and SVG, no script) with the robot, the CC tables of every criterion at ``pose``
        (enumeration, criterion 1, criterion 2 within ``radius`` m and ``max_rotation``
        rad, criterion 3 with the bounds ``dA``, ``dB``, ``drho`` in m and ``max_boxes``
        boxes per CC, default 10000), a top view of the best CC, and with ``path`` the
        validity intervals, criterion 1 along the path and a CC schedule. Returned as a
        string, and written to ``file`` when given (an unwritable ``file`` is refused before
        the analyses). Raises ``PoseError``, ``ConfigurationError``, ``ArgumentError``."""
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
    @property
    def violation(self) -> Optional[Tuple[int, Literal["min", "max"]]]:
        """For an invalid configuration: the cable whose tension is proven outside its
        limits and which limit (``"min"``: 0 by default, the cable would have to push);
        None otherwise."""
    def to_dict(self) -> Dict[str, Any]:
        """This configuration's entry in ``cablerank ccs --json``: ``cables``, ``status``,
        ``tensions`` (list of ``{"lo", "hi"}`` in N, or None), ``det_sign``, ``reason``."""
    def __repr__(self) -> str: ...

# The module-level functions below that take the robot first and then exactly the arguments
# of a ``Robot`` method are that method (``cablerank.fk(robot, ...)`` is ``robot.fk(...)``).

def configurations(robot: Robot, pose: _Position, rpy: Optional[_Angles] = None) -> List[Configuration]:
    """Every 6-cable configuration of ``robot`` at ``pose`` (x, y, z in m; ``rpy`` in
    degrees) with its certified status and tensions, in lexicographic order of the cables.
    Raises ``PoseError``."""

tensions = Robot.tensions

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
    def limit(self) -> Optional[Literal["min", "max"]]:
        """For a tension: ``"min"`` (it reaches its minimum, 0 by default) or ``"max"`` (its
        maximum, for cables with one); None for the singularity."""
    @property
    def limit_value(self) -> Optional[float]:
        """The value of that limit, N; None for the singularity."""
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

reach = Robot.reach

# --- paths --------------------------------------------------------------------------------

_End = Tuple[float, float]

class Path:
    """A trajectory ``c(t)`` of the platform reference point, ``t`` in ``[t0, t1]``, at
    constant orientation: three expressions in ``t`` or a built-in shape (m)."""

    @staticmethod
    def parse(text: str, t0: float, t1: float) -> Path:
        """``c(t)`` from three comma-separated expressions in ``t`` (m), e.g.
        ``"cos(t), sin(t), 2"``, for ``t`` in ``[t0, t1]``: numbers, ``pi``, ``+ - * / ^``,
        unary minus, ``sin cos tan exp log sqrt``. Raises ``ArgumentError`` (a syntax error
        names its column; an empty range)."""
    @staticmethod
    def circle(centre: _Position, radius: float, t0: Optional[float] = None, t1: Optional[float] = None) -> Path:
        """The horizontal circle of centre ``centre`` and radius ``radius`` (m); ``t`` is the
        angle in radians, 0 to 2 pi by default; with ``t0`` and ``t1``, an arc."""
    @staticmethod
    def segment(p: _Position, q: _Position) -> Path:
        """The straight segment from ``p`` to ``q`` (m); ``t`` is the distance from ``p``
        (m)."""
    @staticmethod
    def polyline(points: npt.ArrayLike) -> Path:
        """The polyline through ``points`` (shape (n, 3), m); ``t`` is the distance along it
        (m)."""
    @staticmethod
    def spline(points: npt.ArrayLike) -> Path:
        """The uniform Catmull-Rom spline through ``points`` (shape (n, 3), m); waypoint
        ``k`` at ``t = k``."""
    @property
    def range(self) -> Tuple[float, float]:
        """The parameter range ``(t0, t1)``."""
    @property
    def description(self) -> str:
        """The expression or the shape, for people."""
    def points(self, t: Sequence[float]) -> _FloatArray:
        """Floating-point points ``c(t)`` (m), shape (len(t), 3); for plots, not
        certified."""
    def __repr__(self) -> str: ...

class ConfigurationSegments:
    """The validity of one configuration along a path."""

    @property
    def cables(self) -> List[int]:
        """The 6 cables, numbered from 1, increasing."""
    @property
    def intervals(self) -> List[Tuple[_End, _End]]:
        """The maximal validity intervals in increasing t, each ``((start_lo, start_hi),
        (end_lo, end_hi))``: certified enclosures of where it starts and stops being valid
        (``(t0, t0)``, ``(t1, t1)`` at the path's ends)."""
    @property
    def valid_somewhere(self) -> bool:
        """Valid on some interval of the path."""
    def to_dict(self) -> Dict[str, Any]:
        """This configuration as in ``cablerank segments --json``."""
    def __repr__(self) -> str: ...

class PathSegments:
    """The validity intervals of every 6-cable configuration along a path."""

    @property
    def configurations(self) -> List[ConfigurationSegments]:
        """Every configuration, in lexicographic order of the cables."""
    @property
    def range(self) -> Tuple[float, float]:
        """The parameter range ``(t0, t1)``."""
    @property
    def tol(self) -> float:
        """Largest width of an end enclosure, in units of t."""
    @property
    def path(self) -> Path:
        """The path."""
    def to_dict(self) -> Dict[str, Any]:
        """The document printed by ``cablerank segments --json``."""
    def to_svg(self) -> str:
        """The pictures of ``cablerank segments --plot``, as an SVG document."""
    def save_plot(self, file: str) -> None:
        """Write the pictures to ``file`` (``.svg``, or ``.png`` rasterised), as ``--plot``."""
    def __len__(self) -> int: ...
    def __repr__(self) -> str: ...

class PathRankedConfiguration:
    """Criterion 1 along a path for one configuration."""

    @property
    def cables(self) -> List[int]:
        """The 6 cables, numbered from 1, increasing."""
    @property
    def valid_on_whole_path(self) -> bool:
        """Valid at every point of the path."""
    @property
    def intervals(self) -> List[Tuple[_End, _End]]:
        """The validity intervals, as in ``ConfigurationSegments.intervals``."""
    @property
    def index(self) -> Optional[Enclosure]:
        """Certified enclosure of the index on the path (m), the minimum over the path of
        the pose index; None when not valid on the whole path."""
    @property
    def argmin_t(self) -> Optional[Tuple[float, float]]:
        """Enclosure ``(lo, hi)`` of the parameter where the limiting condition is
        nearest."""
    @property
    def limiting(self) -> Optional[Dict[str, Any]]:
        """The limiting condition, ``{"kind": "tension", "cable": i}`` or ``{"kind":
        "singularity"}``, with ``"condition_certified"`` (no other condition may tie)."""
    @property
    def witness(self) -> Optional[Tuple[float, _FloatArray]]:
        """``(t, ends)``: the parameter of a path point and the ends (shape (2, 3), m) of a
        segment on which the determinant has proven opposite signs, every point within
        ``index.hi`` of ``c(t)``."""
    @property
    def certified(self) -> bool:
        """Valid on the whole path and the index enclosure as narrow as asked."""
    @property
    def reason(self) -> Optional[str]:
        """Why not certified (or not valid on the whole path), for people."""
    def to_dict(self) -> Dict[str, Any]:
        """This configuration as in ``cablerank rank --path ... --json``."""
    def __repr__(self) -> str: ...

class PathRanking:
    """Criterion 1 along a path: the configurations valid on the whole path by decreasing
    index, then those valid on part of it, then those valid nowhere."""

    @property
    def configurations(self) -> List[PathRankedConfiguration]:
        """The configurations, best first."""
    @property
    def order_certified(self) -> bool:
        """True when consecutive configurations valid on the whole path have disjoint
        index enclosures."""
    @property
    def max_radius(self) -> float:
        """Search radius around the path, m."""
    @property
    def tol(self) -> float:
        """Width asked of the index enclosures, m."""
    @property
    def path(self) -> Path:
        """The path."""
    def index_samples(self, samples: int = 120) -> List[Dict[str, Any]]:
        """The index along the path of every configuration valid on the whole path, as
        ``to_svg()`` draws it: one dict per configuration with ``cables``, ``t`` and
        ``index`` (numpy arrays: the pose index at ``samples + 1`` equally spaced
        parameters, criterion 1 at each point with the index only, tolerance 1e-6 m, the
        midpoint of its enclosure; m), ``path_index`` (the certified ``Enclosure`` of the
        index on the path) and ``argmin_t`` (the midpoint of the enclosure of where it is
        reached, or None)."""
    def to_dict(self) -> Dict[str, Any]:
        """The document printed by ``cablerank rank --path ... --json``."""
    def to_svg(self) -> str:
        """The pictures of ``cablerank rank --path ... --plot``, as an SVG document (the
        pose index is computed at sampled points of the path)."""
    def save_plot(self, file: str) -> None:
        """Write the pictures to ``file`` (``.svg``, or ``.png`` rasterised), as ``--plot``."""
    def __len__(self) -> int: ...
    def __repr__(self) -> str: ...

class Surface:
    """A surface ``c(u, v)`` of the platform reference point over ``[u0, u1] x [v0, v1]``,
    at constant orientation: three expressions in ``u`` and ``v`` or a built-in shape (m)."""

    @staticmethod
    def parse(text: str, u0: float, u1: float, v0: float, v1: float) -> Surface:
        """``c(u, v)`` from three comma-separated expressions in ``u`` and ``v`` (m), e.g.
        ``"1+u*cos(v), u*sin(v), 2"``, over ``[u0, u1] x [v0, v1]`` (a range may be a single
        value; the surface is then a curve). Same language as ``Path.parse``. Raises
        ``ArgumentError`` (a syntax error names its column; a reversed or non-finite
        range)."""
    @staticmethod
    def disk(centre: _Position, radius: float) -> Surface:
        """The horizontal disk of centre ``centre`` and radius ``radius`` (m):
        ``c = centre + u (cos v, sin v, 0)``, ``u`` in ``[0, radius]`` (m), ``v`` in
        ``[0, 2 pi]`` (rad); its rim is ``Path.circle(centre, radius)``."""
    @staticmethod
    def rectangle(p: _Position, q: _Position, r: _Position) -> Surface:
        """The rectangle with corner ``p`` and neighbouring corners ``q`` and ``r`` (m; the
        edges ``pq`` and ``pr`` orthogonal): ``u`` is the distance from ``p`` along ``pq``,
        ``v`` along ``pr`` (m)."""
    def with_ranges(self, u0: float, u1: float, v0: float, v1: float) -> Surface:
        """The same surface on other parameter ranges (within a shape's own ranges; any
        angle range for a disk: a sector)."""
    @property
    def u_range(self) -> Tuple[float, float]:
        """The range ``(u0, u1)`` of ``u``."""
    @property
    def v_range(self) -> Tuple[float, float]:
        """The range ``(v0, v1)`` of ``v``."""
    @property
    def description(self) -> str:
        """The expression or the shape, for people."""
    def points(self, u: Sequence[float], v: Sequence[float]) -> _FloatArray:
        """Floating-point points ``c(u[k], v[k])`` (m), shape (len(u), 3); for plots, not
        certified."""
    def __repr__(self) -> str: ...

class SurfaceRankedConfiguration:
    """Criterion 1 over a surface for one configuration."""

    @property
    def cables(self) -> List[int]:
        """The 6 cables, numbered from 1, increasing."""
    @property
    def valid_on_whole_surface(self) -> bool:
        """Proven valid at every point of the surface."""
    @property
    def undecided(self) -> bool:
        """Neither proven valid on the whole surface nor proven not valid (see ``reason``)."""
    @property
    def not_valid(self) -> Optional[Dict[str, Any]]:
        """The certificate that it is not valid on the whole surface: ``{"kind":
        "invalid", "u", "v", "position", "condition"}`` (a tension proven negative at that
        surface point) or ``{"kind": "singular_between", "ends": [{"u", "v"}, {"u",
        "v"}]}`` (``det W_S`` with proven opposite signs at the two surface points); None
        when valid on the whole surface or undecided."""
    @property
    def index(self) -> Optional[Enclosure]:
        """Certified enclosure of the index over the surface (m); None when not valid on
        the whole surface."""
    @property
    def argmin_u(self) -> Optional[Tuple[float, float]]:
        """Enclosure ``(lo, hi)`` of ``u`` where the limiting condition is nearest."""
    @property
    def argmin_v(self) -> Optional[Tuple[float, float]]:
        """Enclosure ``(lo, hi)`` of ``v`` where the limiting condition is nearest."""
    @property
    def limiting(self) -> Optional[Dict[str, Any]]:
        """The limiting condition, ``{"kind": "tension", "cable": i}`` or ``{"kind":
        "singularity"}``, with ``"condition_certified"``."""
    @property
    def witness(self) -> Optional[Tuple[float, float, _FloatArray]]:
        """``(u, v, ends)``: the parameters of the surface point and the ends (shape (2, 3),
        m) of a segment on which the determinant has proven opposite signs, every point
        within ``index.hi`` of ``c(u, v)``."""
    @property
    def certified(self) -> bool:
        """Valid on the whole surface and the index enclosure as narrow as asked."""
    @property
    def reason(self) -> Optional[str]:
        """Why not certified (or not valid on the whole surface), for people."""
    def to_dict(self) -> Dict[str, Any]:
        """This configuration as in ``cablerank rank --surface ... --json``."""
    def __repr__(self) -> str: ...

class SurfaceRanking:
    """Criterion 1 over a surface: the configurations valid on the whole surface by
    decreasing index, then the undecided ones, then those proven not valid on it."""

    @property
    def configurations(self) -> List[SurfaceRankedConfiguration]:
        """The configurations, best first."""
    @property
    def order_certified(self) -> bool:
        """True when consecutive configurations valid on the whole surface have disjoint
        index enclosures."""
    @property
    def max_radius(self) -> float:
        """Search radius around the surface, m."""
    @property
    def tol(self) -> float:
        """Width asked of the index enclosures, m."""
    def to_dict(self) -> Dict[str, Any]:
        """The document printed by ``cablerank rank --surface ... --json``."""
    def __len__(self) -> int: ...
    def __repr__(self) -> str: ...

class Plan:
    """A CC schedule along a path (``Robot.plan``)."""

    @property
    def index(self) -> Enclosure:
        """The smallest index along the way (m): the minimum of the portions' certified
        indices."""
    @property
    def certified(self) -> bool:
        """Every portion valid on all of it with its index certified to tol."""
    @property
    def path(self) -> Path:
        """The path."""
    @property
    def portions(self) -> List[Dict[str, Any]]:
        """The portions as in ``cablerank plan --json``: ``t`` ``{lo, hi}``, ``cables``,
        ``index``, ``valid_on_whole_portion``, ``argmin``, ``slack_cables`` (each ``cable``,
        ``max_length``, ``command``, m)."""
    def to_dict(self) -> Dict[str, Any]:
        """The document printed by ``cablerank plan --json``."""
    def __len__(self) -> int: ...
    def __repr__(self) -> str: ...
# --- sub-configurations (criterion 2) -------------------------------------------------------

class SubccConfiguration:
    """Criterion 2 for one CC: ``verdict`` is ``"safe"`` (every one of the 62 subsets
    certified without solution in the region), ``"unsafe"`` (some subset has a certified
    solution) or ``"undecided"``."""

    @property
    def cables(self) -> List[int]:
        """The 6 cables of the CC, numbered from 1."""
    @property
    def verdict(self) -> str:
        """``"safe"``, ``"unsafe"`` or ``"undecided"``."""
    @property
    def lengths(self) -> _FloatArray:
        """Midpoints of the nominal cable lengths, m, shape (6,) (enclosures in
        ``to_dict()``)."""
    @property
    def subsets(self) -> List[Dict[str, Any]]:
        """The 62 subsets as in ``cablerank subcc --json``: ``cables``, ``result``
        (``"no_solution"``, ``"solution"``, ``"undecided"``), ``status``, ``boxes``,
        ``solutions`` (``position``, ``cgr``, ``angle``, ``distance``, ``rotation``,
        ``tensions``, ``lengths``, each an enclosure) and ``undecided`` (boxes left, with
        the reason)."""
    @property
    def safe_radius(self) -> Optional[Dict[str, Any]]:
        """Enclosure of the largest safe radius (``lo``, ``hi``, ``cap``, ``certified``,
        ``runs``, ``reason``; m), or None when not asked for."""
    @property
    def seconds(self) -> float:
        """Wall-clock time of the analysis, s."""
    def to_dict(self) -> Dict[str, Any]:
        """This CC's entry in ``cablerank subcc --json``."""
    def __repr__(self) -> str: ...

class SubccReport:
    """Criterion 2 at a pose: one ``SubccConfiguration`` per CC analysed."""

    @property
    def configurations(self) -> List[SubccConfiguration]:
        """The CCs analysed, in lexicographic order."""
    @property
    def radius(self) -> float:
        """Radius of the ball of positions, m."""
    @property
    def max_rotation(self) -> float:
        """Largest rotation angle, rad."""
    def to_dict(self) -> Dict[str, Any]:
        """The document printed by ``cablerank subcc --json``: ``robot``, ``pose``,
        ``radius``, ``max_rotation``, ``configurations``."""
    def __len__(self) -> int: ...
    def __repr__(self) -> str: ...

fk = Robot.fk
subcc = Robot.subcc
uncertain = Robot.uncertain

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

# --- certified workspace (native half of cablerank.workspace, in cablerank/_workspace.py) ---

def _workspace_blocks(x: Tuple[float, float], y: Tuple[float, float], z: Tuple[float, float]) -> int:
    """Number of blocks of the region (each range ``(lo, hi)`` in m; ``z`` lo = hi for a slice)."""

def _workspace_chunk(
    robot: Robot,
    x: Tuple[float, float],
    y: Tuple[float, float],
    z: Tuple[float, float],
    start: int,
    stop: int,
    rpy: Optional[_Angles] = None,
    ccs: Optional[Sequence[Sequence[int]]] = None,
    resolution: float = 0.01,
    max_cell: Optional[float] = None,
    max_cells: int = 20_000_000,
    max_radius: Optional[float] = None,
) -> Dict[str, Any]:
    """The cells of the blocks ``start..stop`` as arrays; see ``cablerank.workspace``."""

def _workspace_join(
    robot: Robot,
    x: Tuple[float, float],
    y: Tuple[float, float],
    z: Tuple[float, float],
    parts: Sequence[Dict[str, Any]],
    rpy: Optional[_Angles] = None,
    seconds: float = 0.0,
) -> Dict[str, Any]:
    """Join the parts in block order: the ``cablerank workspace --json`` document, plus ``arrays``."""
