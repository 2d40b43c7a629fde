//! The paper's ranking indices, each as free functions over `(&Robot, query)`:
//! [`reach()`] is criterion 1 (how far the platform can move and keep its CC), [`subcc()`]
//! criterion 2 (no nearby configuration with fewer cables), [`uncertain()`] criterion 3; [`map()`]
//! is criterion 1 over a grid of positions (the robustness map). Along a path or over a
//! surface: the certified validity intervals of every CC ([`segments()`]), criterion 1
//! ([`path_reach()`], [`surface_reach()`]), the CC schedule ([`plan()`]) and criterion 3
//! ([`path_uncertain()`]). [`fk()`] is the forward kinematics of the whole robot (SPEC section 8):
//! every equilibrium for given cable lengths, with its taut cables and its stability.
//! [`workspace()`] paves a region into cells certified inside / outside /
//! boundary for each CC (the certified workspace, SPEC section 9).
//! [`tilt`] is criterion 1 when the platform tilts (SPEC section 7), [`tilt_carrier`] the same
//! along a path or over a surface.
//! May depend on: `interval`, `solve`, `robot`, `statics`, `path`.

pub mod fk;
mod limits_path;
pub mod map;
pub mod path_reach;
pub mod path_uncertain;
pub mod plan;
pub mod reach;
pub mod segments;
pub mod subcc;
pub mod surface_reach;
pub mod surface_uncertain;
pub mod tilt;
pub mod tilt_carrier;
mod tilt_family;
mod tilt_upper;
pub mod uncertain;
pub mod workspace;

pub use crate::statics::{cc_polynomials, CcPolynomials, Condition};
pub use path_reach::{
    index_series, path_rank, path_reach, Argmin, CarrierConditionReach, CcPathReach, IndexSeries,
    PathConditionReach, PathRanking, PathReachOptions, PathWitness,
};
pub use path_uncertain::path_uncertain;
pub use plan::{plan, Plan, PlanOptions, Portion, SlackLength};
pub use segments::{
    segments, CcSegments, Crossing, IntervalEnd, SegmentOptions, Segments, Undecided, ValidInterval,
};
pub use surface_reach::{
    surface_rank, surface_reach, CcSurfaceReach, NotValid, SurfaceArgmin, SurfaceConditionReach,
    SurfaceRanking, SurfaceReachOptions, SurfaceWitness,
};
pub use surface_uncertain::surface_uncertain;

pub use fk::{
    fk, fk_geometric, lengths_from_pose, Equilibrium, FkOptions, FkResult, FkUndecided,
    GeometricResult, GeometricSolution, Stability,
};
pub use map::{map, map_point, map_range, Grid, MapPoint, MapResult, PointStatus};
pub use reach::{rank, reach, CcReach, ConditionReach, Enclosure, Ranking, ReachOptions, Witness};
pub use subcc::{
    safe_radius, subcc, subcc_all, CcSubcc, Engine as SubccEngine, SafeRadius, SubccOptions,
    SubccReport, SubccSolution, SubsetAnswer, SubsetResult, UndecidedRegion, Verdict,
};
pub use tilt::{
    rotation_index, rotation_rank, tilt_rank, tilt_reach, RotationIndex, RotationWitness,
    TiltOptions, TiltReach, TiltWitness,
};
pub use tilt_carrier::{CarrierTilt, CarrierTiltWitness};
pub use uncertain::{
    max_scale, uncertain, uncertain_along, uncertain_over, uncertain_rank, uncertain_with_margin,
    Bounds, CcUncertain, NominalFn, NominalJet, PoseEscape, ScaleMargin, SlackCheck,
    UncertainOptions, UncertainWitness, Verdict as UncertainVerdict,
};
pub use workspace::{
    cell_verdict, workspace, workspace_blocks, workspace_range, Cell, CellStatus, Measure, Region,
    WorkspaceOptions, WorkspaceResult,
};
