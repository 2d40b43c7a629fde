//! The paper's ranking indices, each as free functions over `(&Robot, query)`:
//! [`reach`] is criterion 1 (how far the platform can move and keep its CC), [`subcc`]
//! criterion 2 (no nearby configuration with fewer cables); [`map`] is criterion 1 over a grid
//! of positions (the robustness map).
//! May depend on: `interval`, `solve`, `robot`, `statics`.

pub mod map;
pub mod reach;
pub mod subcc;
pub mod uncertain;

pub use map::{map, map_point, map_range, Grid, MapPoint, MapResult, PointStatus};
pub use reach::{
    cc_polynomials, rank, reach, CcPolynomials, CcReach, Condition, ConditionReach, Enclosure,
    Ranking, ReachOptions, Witness,
};
pub use subcc::{
    safe_radius, subcc, subcc_all, CcSubcc, SafeRadius, SubccOptions, SubccReport, SubccSolution,
    SubsetAnswer, SubsetResult, UndecidedRegion, Verdict,
};
pub use uncertain::{
    max_scale, uncertain, uncertain_along, uncertain_rank, uncertain_with_margin, Bounds,
    CcUncertain, NominalFn, ScaleMargin, SlackCheck, UncertainOptions, UncertainWitness,
    Verdict as UncertainVerdict,
};
