//! Criterion 1 along a path (SPEC section 3, "Index on a path"): for a CC valid on the whole
//! path `c(t)`, `t in [t0, t1]`,
//!
//! `index(S, path) = min_t index(S, c(t)) = min_k dist(path, Z_k)`,
//!
//! certified, with where it is reached (an enclosure of the parameter and the condition) and
//! a witness. A CC not valid on the whole path gets its validity intervals instead.
//!
//! Method. Validity on the whole path comes from [`segments`]: one interval `[t0, t1]`,
//! i.e. every determinant of the CC has a constant proven sign along the path. For each
//! condition `k` (the polynomial `p_k` of [`cc_polynomials`](crate::statics::cc_polynomials) in `d = c - c0`), a best-first
//! branch and bound ([`minimize`](crate::solve::bnb::minimize)) over boxes `(T, D)` in `(t, d)` minimises `|d - e(t)|`,
//! `e(t) = c(t) - c0`, subject to `p_k(d) = 0`:
//! - lower bound: the smallest norm of the interval vector `D - e(T)`;
//! - a box is discarded when `D` lies outside the tube of radius `ub` around `e(T)`, when the
//!   Taylor form of `p_k` on `D` excludes 0, or when it has no Fritz-John point: every
//!   minimiser `(t*, d*)` has `(d* - e(t*)) x grad p_k(d*) = 0` (so the cross product over
//!   the box must contain 0), and, for `t*` strictly inside `(t0, t1)`,
//!   `(d* - e(t*)) . c'(t*) = 0` (tested only on boxes not touching `t0` or `t1`);
//! - upper bounds: floating point proposes `(t, d)` (the nearest zero from sampled points
//!   of the path along rays, polished by Newton on the Lagrange system in `(d, t, l)`; then
//!   at the centre of every small surviving box), and intervals prove a sign change of
//!   `p_k` on a short segment near `d`; the distance from both ends of the segment to the
//!   enclosure of `c(t)` is bounded above with intervals, and so bounds the distance from
//!   `c(t)` to `Z_k` (the segment lies in the ball of that radius around `c(t)`, which is
//!   convex).
//!
//! The conditions are searched nearest first (by their floating-point guess), each capped
//! at the best certified upper bound of the index so far: the index needs each condition
//! only up to it (the cross-condition pruning), so the farther conditions get the one-sided
//! `r >= lo`. The argmin enclosure is the hull of the parameter ranges of every box left
//! open for the limiting condition and of the witness's parameter: it holds every `t` at
//! which the distance to that condition's zero set reaches its minimum, whenever that
//! minimum is below the (rounded-up) upper bound `hi` (a box is dropped only when it holds
//! no Fritz-John point, or none with objective below the incumbent).
//!
//! With tension limits (SPEC section 1) the conditions are those of the pose case
//! ([`super::reach()`]): a minimum other than 0 and a maximum are the zero sets of
//! `rho_i det M_S^(i) - limit det M_S` (a [`crate::solve::NormWeighted`] field instead of a
//! polynomial; its floating-point guesses along rays are sampled, not interpolated), searched
//! by the same branch and bound; validity on the whole path comes from [`segments`] with the
//! limits. Without limits the fields are the polynomials and every result is unchanged.
//!
//! Files: `problem` (the distance problem for the branch and bound), `guidance` (its
//! floating-point guesses), `witness` (the certified upper bounds), `search` (per CC, the
//! conditions nearest first with the cross-condition pruning), `samples` (the pose index
//! sampled along the path, for pictures: [`index_series`]), and here the public types and
//! the path entry points.
//!
//! May depend on: `error`, `robot`, `statics`, `criteria`, `path`.

mod guidance;
pub(in crate::criteria) use guidance::grid_node;
mod problem;
mod samples;
mod search;
mod witness;

pub(super) use guidance::grid_points;
pub(super) use problem::{Carrier, ParamWitness};
pub use search::CarrierConditionReach;
pub(super) use search::{carrier_reach, carrier_upper_bound, ParamReach};

pub use samples::{index_series, IndexSeries, INDEX_SAMPLES, INDEX_SAMPLE_TOL};

use super::segments::{segments, SegmentOptions, Segments, ValidInterval};
use super::tilt::TiltOptions;
use super::tilt_carrier::{carrier_tilt, CarrierTilt};
use super::Enclosure;
use crate::error::Result;
use crate::path::Path;
use crate::robot::Robot;
use crate::statics::{check_cc, Condition, Rotation};

options! {
    /// Options of [`path_reach`] and [`path_rank`].
    #[derive(Debug, Clone, Copy)]
    pub struct PathReachOptions {
        /// Absolute width of the index enclosure, m (default 1e-9).
        pub tol: f64 = 1e-9,
        /// Search radius around the path, m; `None` for the SPEC default (diagonal of the
        /// anchors' box).
        pub max_radius: Option<f64> = None,
        /// Box budget per condition.
        pub max_boxes: usize = 400_000,
        /// Options of the validity intervals.
        pub segments: SegmentOptions = SegmentOptions::default(),
        /// The tilt, rad (SPEC section 7): with one, each CC valid on the whole path also gets
        /// its tilt-tolerant index along the path ([`CcPathReach::tilt`]) and the ranking
        /// is by it. `None`: the nominal orientation only.
        pub tilt: Option<f64> = None,
        /// The precision and budgets of the tilt-tolerant index (its `max_radius` is not
        /// used: the search radius is `max_radius` above).
        pub tilt_options: TiltOptions = TiltOptions::default(),
    }
}

/// Certificate of an upper bound of a distance from the path: the determinant has proven
/// opposite signs at the two ends of the segment (world coordinates, m), so it vanishes on
/// it, and both ends (hence every point of the segment) are proven within `hi` of the path
/// point `c(t)`.
#[derive(Debug, Clone, PartialEq)]
pub struct PathWitness {
    /// The parameter of the path point (a double; `c(t)` is enclosed with intervals).
    pub t: f64,
    pub ends: [[f64; 3]; 2],
}

/// Where the minimum over the path is reached.
#[derive(Debug, Clone, PartialEq)]
pub struct Argmin {
    /// Enclosure of every parameter where the distance to the limiting condition's zero set
    /// reaches its minimum (when the minimum is below the rounded-up bound `hi`, which it is
    /// but in the degenerate case of equality).
    pub t_lo: f64,
    pub t_hi: f64,
    /// The condition giving the index's upper bound.
    pub condition: Condition,
    /// True when every other condition is proven farther (its lower bound above the index's
    /// upper bound), so the condition is certainly the one reaching the index.
    pub condition_certified: bool,
}

/// The distance from the path to one zero set: `argmin` is the enclosure `(lo, hi)` of the
/// parameters where the minimum is reached.
pub type PathConditionReach = CarrierConditionReach<PathWitness, (f64, f64)>;

/// Criterion 1 along the path for one CC.
#[derive(Debug, Clone)]
pub struct CcPathReach {
    pub cables: Vec<usize>,
    /// Valid at every point of the path (one validity interval `[t0, t1]`).
    pub valid_on_whole_path: bool,
    /// The validity intervals (all of them; one covering the path when valid on the whole
    /// path).
    pub intervals: Vec<ValidInterval>,
    /// The index on the path (only when valid on the whole path).
    pub index: Option<Enclosure>,
    pub argmin: Option<Argmin>,
    pub witness: Option<PathWitness>,
    /// Tension conditions in the order of `cables`, then the singularity (empty when not
    /// valid on the whole path).
    pub conditions: Vec<PathConditionReach>,
    /// Valid on the whole path and the index enclosure within tol.
    pub certified: bool,
    pub reason: Option<String>,
    /// Some stretch of the path is left undecided for this CC (a budget ran out or a sign
    /// could not be proven): it may be valid there, even when `intervals` is empty.
    pub undecided: bool,
    /// With a tilt ([`PathReachOptions::tilt`]) and valid on the whole path: the
    /// tilt-tolerant index along the path.
    pub tilt: Option<CarrierTilt<PathWitness>>,
}

/// Every CC along a path ranked by criterion 1.
#[derive(Debug, Clone)]
pub struct PathRanking {
    pub range: (f64, f64),
    pub tol: f64,
    pub max_radius: f64,
    /// The CCs valid on the whole path by decreasing index, then those valid on part of it
    /// (lexicographic order), then those valid nowhere.
    pub configurations: Vec<CcPathReach>,
    /// True when consecutive CCs valid on the whole path have disjoint index enclosures.
    pub order_certified: bool,
    /// The validity intervals the ranking was built on.
    pub segments: Segments,
}

/// Decreasing index (by lower bound, then upper bound); `None` (no index) ties.
pub(super) fn by_decreasing_index(
    a: Option<Enclosure>,
    b: Option<Enclosure>,
) -> std::cmp::Ordering {
    match (a, b) {
        (Some(x), Some(y)) => y.lo.total_cmp(&x.lo).then_with(|| {
            y.hi.unwrap_or(f64::INFINITY)
                .total_cmp(&x.hi.unwrap_or(f64::INFINITY))
        }),
        _ => std::cmp::Ordering::Equal,
    }
}

/// True when consecutive index enclosures (best first) are disjoint: the order is proven.
pub(super) fn order_certified(indices: &[Option<Enclosure>]) -> bool {
    indices.windows(2).all(|w| match (w[0], w[1]) {
        (Some(a), Some(b)) => b.hi.map(|h| h < a.lo).unwrap_or(false),
        _ => false,
    })
}

/// True when `intervals` is the single interval `[t0, t1]` with certified ends.
pub(super) fn covers_whole_path(intervals: &[ValidInterval], t0: f64, t1: f64) -> bool {
    intervals.len() == 1 && {
        let i = &intervals[0];
        i.start.lo == t0
            && i.start.hi == t0
            && i.end.lo == t1
            && i.end.hi == t1
            && i.start.certified
            && i.end.certified
    }
}

/// Criterion 1 along the path for one CC, given the validity intervals of every CC.
fn reach_known(
    robot: &Robot,
    path: &Path,
    rotation: &Rotation,
    seg: &Segments,
    cables: &[usize],
    rmax: f64,
    opt: &PathReachOptions,
) -> CcPathReach {
    let (t0, t1) = path.range();
    let found = seg.configurations.iter().find(|c| c.cables == cables);
    let intervals = found.map(|c| c.intervals.clone()).unwrap_or_default();
    let undecided = found.is_some_and(|c| !c.undecided.is_empty());
    if !covers_whole_path(&intervals, t0, t1) {
        let reason = match (intervals.is_empty(), undecided) {
            (true, false) => "not valid anywhere on the path",
            (false, false) => "not valid on the whole path: see its validity intervals",
            (true, true) => "undecided: no valid stretch is proven, but stretches of the path are left undecided (see its segments)",
            (false, true) => "not proven valid on the whole path: see its validity intervals and the stretches left undecided",
        };
        return CcPathReach {
            cables: cables.to_vec(),
            valid_on_whole_path: false,
            intervals,
            index: None,
            argmin: None,
            witness: None,
            conditions: vec![],
            certified: false,
            reason: Some(reason.into()),
            undecided,
            tilt: None,
        };
    }
    let r = carrier_reach::<Path, 1>(
        robot,
        path,
        rotation,
        seg.c0,
        cables,
        rmax,
        opt.tol,
        opt.max_boxes,
    );
    let witness = |w: ParamWitness<1>| PathWitness {
        t: w.p[0],
        ends: w.ends,
    };
    let case = (robot, rotation, seg.c0, cables, rmax);
    let tilt = opt
        .tilt
        .map(|th| carrier_tilt(path, case, &r, th, &opt.tilt_options).convert(witness));
    let conditions = r
        .conditions
        .into_iter()
        .map(|c| c.convert(witness, |a| a[0]))
        .collect();
    let argmin = r.argmin.map(|(a, condition, condition_certified)| Argmin {
        t_lo: a[0].0,
        t_hi: a[0].1,
        condition,
        condition_certified,
    });
    CcPathReach {
        cables: cables.to_vec(),
        valid_on_whole_path: true,
        intervals,
        index: Some(r.index),
        argmin,
        witness: r.witness.map(witness),
        conditions,
        certified: r.certified,
        reason: r.reason,
        undecided,
        tilt,
    }
}

fn check_rmax(robot: &Robot, opt: &PathReachOptions) -> Result<f64> {
    check_tilt(opt.tilt, &opt.tilt_options)?;
    super::reach::search_radius(robot, opt.tol, opt.max_radius, opt.max_boxes)
}

/// The tilt and its options checked, when there is one.
pub(in crate::criteria) fn check_tilt(tilt: Option<f64>, opt: &TiltOptions) -> Result<()> {
    if let Some(theta) = tilt {
        super::tilt::check_theta(theta)?;
        if !(opt.tol > 0.0 && opt.tol.is_finite()) {
            return Err(crate::error::Error::argument(
                "tol",
                format!("expected a positive width, found {}", opt.tol),
            ));
        }
        if opt.max_orientation_boxes == 0 {
            return Err(crate::error::Error::argument(
                "max_boxes",
                "expected a positive number of boxes for the tilt, found 0",
            ));
        }
    }
    Ok(())
}

/// The index a carrier's CC is ranked by: the tilt-tolerant one when there is a tilt.
pub(in crate::criteria) fn ranked_index(
    index: Option<Enclosure>,
    tilt: Option<Enclosure>,
) -> Option<Enclosure> {
    tilt.or(index)
}

/// Criterion 1 along `path` for the CC `cables` (numbered from 1), at constant orientation
/// `rotation`. See the module documentation for the method and what is proven.
///
/// Errors: invalid options or cables; those of [`segments`] (a path leaving the frame, an
/// undefined expression, a path on which no CC is valid).
pub fn path_reach(
    robot: &Robot,
    path: &Path,
    rotation: &Rotation,
    cables: &[usize],
    opt: &PathReachOptions,
) -> Result<CcPathReach> {
    let rmax = check_rmax(robot, opt)?;
    let cables = check_cc(robot, cables, "cc")?;
    let seg = segments(robot, path, rotation, &opt.segments)?;
    Ok(reach_known(robot, path, rotation, &seg, &cables, rmax, opt))
}

fn path_ranked(c: &CcPathReach) -> Option<Enclosure> {
    ranked_index(c.index, c.tilt.as_ref().map(|t| t.index))
}

/// Criterion 1 along `path` for every CC: those valid on the whole path ranked by
/// decreasing index, then the others with their validity intervals.
pub fn path_rank(
    robot: &Robot,
    path: &Path,
    rotation: &Rotation,
    opt: &PathReachOptions,
) -> Result<PathRanking> {
    let rmax = check_rmax(robot, opt)?;
    let seg = segments(robot, path, rotation, &opt.segments)?;
    let mut all: Vec<CcPathReach> = seg
        .configurations
        .iter()
        .map(|c| reach_known(robot, path, rotation, &seg, &c.cables, rmax, opt))
        .collect();
    let key = |c: &CcPathReach| {
        (
            c.valid_on_whole_path,
            c.valid_on_whole_path || !c.intervals.is_empty(),
        )
    };
    all.sort_by(|a, b| {
        let (ka, kb) = (key(a), key(b));
        kb.cmp(&ka)
            .then_with(|| by_decreasing_index(path_ranked(a), path_ranked(b)))
    });
    let whole: Vec<Option<Enclosure>> = all
        .iter()
        .filter(|c| c.valid_on_whole_path)
        .map(path_ranked)
        .collect();
    let order_certified = order_certified(&whole);
    Ok(PathRanking {
        range: path.range(),
        tol: opt.tol,
        max_radius: rmax,
        configurations: all,
        order_certified,
        segments: seg,
    })
}
