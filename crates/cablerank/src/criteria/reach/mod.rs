//! Criterion 1 (SPEC section 3): for a CC valid at the pose `c0`, the distance from `c0` to
//! the zero set of each tension determinant `det M_S^(i)` and of the singularity
//! determinant `det M_S`, at constant orientation; the index is their minimum.
//!
//! Method.
//! 1. Each determinant is expanded once, exactly, as a polynomial in `d = c - c0` with
//!    interval coefficients ([`cc_polynomials`]): entries of `M_S` are affine in `d`; one
//!    column is subtracted from the others so that the top three rows are constant but in
//!    one column, and the determinant is the generalised Laplace expansion along those rows
//!    (structural degree 4; the terms of degree 4 come out enclosed around 0, which is the
//!    cubic structure of SPEC section 1, and they are kept, so nothing relies on it).
//! 2. Floating point proposes a nearest zero (first roots along rays, polished by Newton on
//!    the Lagrange system); intervals then prove a sign change on a short segment near it:
//!    the first certified upper bound, with its witness.
//! 3. Best-first branch and bound over boxes in `d`, ordered by their distance to `c0`. A
//!    box is discarded when it lies outside the ball of the current upper bound, when the
//!    determinant has no zero in it (Taylor enclosure), when it has none within that ball
//!    (`p + mu (|d|^2 - ub^2)` keeps the sign of `mu` on the box, `mu` picked by floating
//!    point, the range proved with intervals), or when it has no Fritz-John point
//!    of `min |d|` subject to `p(d) = 0` (the cross product `d x grad p` excludes 0 in some
//!    component): the nearest zero is always such a point. Near the minimiser, the
//!    Krawczyk operator on the Lagrange system `(d - l grad p(d), p(d)) = 0` contracts the
//!    box quadratically and proves a zero of `p` in it.
//!
//! The lower bound is the smallest distance of a box never discarded; the upper bound is a
//! segment with proven opposite signs of the determinant at its ends (or a Krawczyk box).

use crate::error::{check_argument, check_boxes, Error, Result};
use crate::interval::{cross3, dot3, iv, pt, sign, IBox, IVec3, Interval};
use crate::robot::Robot;
use crate::solve::field::{ray_direction, NormWeightedLocal, PolyField, Prediction, RAY_DIRS};
use crate::solve::poly::{Expansion, ExpansionOf, Fi, FloatExpansion, TaylorNum};
use crate::solve::roots::{bisect_sign, first_bracket, first_sign_change, Bracket};
use crate::solve::{
    krawczyk_step, minimize, Field3, Krawczyk, LocalForm, MinOptions, MinProblem, MinResult,
    NormWeighted, Poly3, Processed, RunStatus,
};
use crate::statics::{
    self, cc_polynomials, configurations, CcPolynomials, CcTensions, Condition, Pose, Status,
};
use std::sync::Arc;

mod distance;
pub(crate) use distance::{
    polish_kkt, settle, zero_set_distance, DistanceOutcome, ZeroSetDistance,
};

options! {
    /// Options of criterion 1.
    #[derive(Debug, Clone, Copy)]
    pub struct ReachOptions {
        /// Absolute width of every distance enclosure, m (default 1e-9).
        pub tol: f64 = 1e-9,
        /// Search radius `R_max`, m; `None` for the SPEC default (diagonal of the anchors' box).
        pub max_radius: Option<f64> = None,
        /// Box budget per condition.
        pub max_boxes: usize = 200_000,
        /// Compute the index only: each condition is searched only up to the best certified
        /// upper bound of the index found so far (nearest conditions first), so the conditions
        /// farther than the index get the one-sided `r >= lo` instead of a tight enclosure.
        pub index_only: bool = false,
    }
}

impl ReachOptions {
    pub(crate) fn check(&self) -> Result<()> {
        check_search(self.tol, self.max_radius, self.max_boxes)
    }
}

/// The range of the distance tolerance (m): below `MIN_TOL` rounding in double precision
/// cannot narrow an enclosure that far at robot coordinates of a few hundred metres; above
/// `MAX_TOL` an enclosure says nothing.
pub(crate) const MIN_TOL: f64 = 1e-13;
pub(crate) const MAX_TOL: f64 = 1.0;

/// The checks shared by every distance search: a positive finite tolerance and radius, a
/// positive box budget. Errors name the quantity (`tol`, `max_boxes`, `max_radius`); the
/// front ends name their own flag.
pub(crate) fn check_search(tol: f64, max_radius: Option<f64>, max_boxes: usize) -> Result<()> {
    check_argument(
        tol.is_finite() && tol > 0.0,
        "tol",
        "a positive tolerance in metres",
        tol,
    )?;
    check_argument(
        (MIN_TOL..=MAX_TOL).contains(&tol),
        "tol",
        &format!("a positive tolerance in metres between {MIN_TOL:e} (below it, rounding in double precision cannot reach it) and {MAX_TOL} m"),
        format!("{tol:e}"),
    )?;
    check_boxes(max_boxes)?;
    if let Some(r) = max_radius {
        check_argument(
            r.is_finite() && r > 0.0,
            "max_radius",
            "a positive radius in metres",
            r,
        )?;
    }
    Ok(())
}

/// Refuse a computation that does not honour tension limits yet, rather than answer for the
/// paper's model silently (the error names the limits and what to do).
pub(crate) fn require_unlimited(robot: &Robot, what: &str) -> Result<()> {
    if robot.unlimited() {
        return Ok(());
    }
    Err(Error::argument(
        "tension limits",
        format!(
            "{what} does not take tension limits into account yet: run it without limits \
             (tension min 0, no max, in the robot file and the options), or use criterion 1 at a pose"
        ),
    ))
}

/// Certificate of an upper bound on a distance, in world coordinates (m).
#[derive(Debug, Clone, PartialEq)]
pub enum Witness {
    /// The determinant has proven opposite signs at the two ends, so it vanishes on the
    /// segment; every point of the segment is within `hi` of the pose.
    SignChange { ends: [[f64; 3]; 2] },
    /// The Krawczyk operator proved a zero of the determinant in this box (lo, hi corners);
    /// used for zeros without a sign change.
    Krawczyk { lo: [f64; 3], hi: [f64; 3] },
}

/// A certified enclosure `lo <= r <= hi`; `hi = None` means only `r >= lo` is proven
/// (no zero within the search radius, then `lo = R_max`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Enclosure {
    pub lo: f64,
    pub hi: Option<f64>,
}

impl Enclosure {
    pub fn width(&self) -> f64 {
        self.hi.map(|h| h - self.lo).unwrap_or(f64::INFINITY)
    }
    pub fn contains(&self, x: f64) -> bool {
        self.lo <= x && self.hi.map(|h| x <= h).unwrap_or(true)
    }
}

/// The distance to one zero set.
#[derive(Debug, Clone)]
pub struct ConditionReach {
    pub condition: Condition,
    /// The tension limit this condition is about, N (`tau_min`, 0 by default, for
    /// [`Condition::Tension`]; `tau_max` for [`Condition::TensionMax`]); `None` for the
    /// singularity.
    pub limit: Option<f64>,
    pub distance: Enclosure,
    pub witness: Option<Witness>,
    /// True when the enclosure is as precise as asked (width <= tol), or is the proven
    /// one-sided `r >= R_max`.
    pub certified: bool,
    /// Why not certified, for people.
    pub reason: Option<String>,
    /// Boxes processed by the branch and bound.
    pub boxes: usize,
    /// Highest degree whose coefficients provably do not vanish, and the largest magnitude
    /// of the coefficients above degree 3 (SPEC: "verify this for any robot").
    pub proven_degree: usize,
    pub max_coefficient_above_3: f64,
}

/// Criterion 1 for one CC.
#[derive(Debug, Clone)]
pub struct CcReach {
    pub cables: Vec<usize>,
    /// Status of the CC at the pose; distances are computed only for valid CCs.
    pub status: Status,
    pub tensions: Option<Vec<Interval>>,
    /// `index = min(r_d, min_i r_i)`, enclosed.
    pub index: Enclosure,
    /// The condition whose enclosure gives the index's upper bound (the limiting one).
    pub limiting: Option<Condition>,
    /// Tension conditions in the order of `cables`, then the singularity.
    pub conditions: Vec<ConditionReach>,
    /// All conditions certified.
    pub certified: bool,
    pub reason: Option<String>,
}

/// The CCs at a pose ranked by criterion 1.
#[derive(Debug, Clone)]
pub struct Ranking {
    pub pose: Pose,
    pub max_radius: f64,
    pub tol: f64,
    /// Valid CCs by decreasing index (by lower bound, then upper bound), then the undecided
    /// ones (with their reason).
    pub configurations: Vec<CcReach>,
    /// True when consecutive valid CCs have disjoint index enclosures (the order is proven).
    pub order_certified: bool,
}

pub(crate) fn check_rmax(robot: &Robot, opt: &ReachOptions) -> Result<f64> {
    search_radius(robot, opt.tol, opt.max_radius, opt.max_boxes)
}

/// The checks of [`check_search`], then the search radius: `max_radius`, or the SPEC default
/// (the diagonal of the anchors' box).
pub(crate) fn search_radius(
    robot: &Robot,
    tol: f64,
    max_radius: Option<f64>,
    max_boxes: usize,
) -> Result<f64> {
    check_search(tol, max_radius, max_boxes)?;
    Ok(max_radius.unwrap_or_else(|| robot.default_max_radius()))
}

/// The field of one condition of criterion 1: a determinant (a tension reaching 0, the
/// singularity), or a tension compared with a limit other than 0.
// One per condition, built once: the size difference does not matter.
#[allow(clippy::large_enum_variant)]
pub(crate) enum CondField<'a> {
    Poly(Arc<PolyField<'a>>),
    Weighted(NormWeighted<'a>),
}

/// The local enclosures of a [`CondField`].
// On the stack per box, never stored: boxing would allocate per box.
#[allow(clippy::large_enum_variant)]
pub(crate) enum CondLocal {
    Poly(Expansion),
    Weighted(NormWeightedLocal),
}

macro_rules! both {
    ($self:expr, $x:ident => $e:expr) => {
        match $self {
            CondLocal::Poly($x) => $e,
            CondLocal::Weighted($x) => $e,
        }
    };
}

impl LocalForm for CondLocal {
    fn range(&self) -> Interval {
        both!(self, x => x.range())
    }
    fn grad_range(&self) -> [Interval; 3] {
        both!(self, x => x.grad_range())
    }
    fn hess_range(&self) -> [[Interval; 3]; 3] {
        both!(self, x => x.hess_range())
    }
    fn value_at_centre(&self) -> Interval {
        both!(self, x => x.value_at_centre())
    }
    fn grad_at_centre(&self) -> [Interval; 3] {
        both!(self, x => x.grad_at_centre())
    }
    fn excludes_zero(&self) -> bool {
        both!(self, x => x.excludes_zero())
    }
    fn quadratic_form(&self) -> Option<(&Expansion, Interval)> {
        both!(self, x => x.quadratic_form())
    }
}

impl<'a> Field3 for CondField<'a> {
    type Local = CondLocal;
    fn expand(&self, m: [f64; 3], r: [f64; 3]) -> CondLocal {
        match self {
            CondField::Poly(f) => CondLocal::Poly(f.expand(m, r)),
            CondField::Weighted(f) => CondLocal::Weighted(f.expand(m, r)),
        }
    }
    fn expand_fused(&self, m: [f64; 3], r: [f64; 3]) -> CondLocal {
        match self {
            CondField::Poly(f) => CondLocal::Poly(f.expand_fused(m, r)),
            CondField::Weighted(f) => CondLocal::Weighted(f.expand_fused(m, r)),
        }
    }
    fn eval_box(&self, d: &[Interval; 3]) -> Interval {
        match self {
            CondField::Poly(f) => f.eval_box(d),
            CondField::Weighted(f) => f.eval_box(d),
        }
    }
    fn eval_float(&self, x: [f64; 3]) -> (f64, [f64; 3], [[f64; 3]; 3]) {
        match self {
            CondField::Poly(f) => f.eval_float(x),
            CondField::Weighted(f) => f.eval_float(x),
        }
    }
    fn ray(&self, u: [f64; 3]) -> Box<dyn Fn(f64) -> f64 + '_> {
        match self {
            CondField::Poly(f) => f.ray(u),
            CondField::Weighted(f) => f.ray(u),
        }
    }
    fn ray_dir(&self, k: usize) -> Box<dyn Fn(f64) -> f64 + '_> {
        match self {
            CondField::Poly(f) => f.ray_dir(k),
            CondField::Weighted(f) => f.ray_dir(k),
        }
    }
    fn predict(&self, m: [f64; 3], r: [f64; 3]) -> Option<Prediction> {
        match self {
            CondField::Poly(f) => f.predict(m, r),
            CondField::Weighted(f) => f.predict(m, r),
        }
    }
}

/// One condition of criterion 1 with its field and the polynomial whose degree is reported.
pub(crate) struct CondItem<'a> {
    pub(crate) condition: Condition,
    /// The tension limit the condition concerns, N (`None` for the singularity).
    pub(crate) limit: Option<f64>,
    pub(crate) field: CondField<'a>,
    pub(crate) poly: &'a Poly3,
}

/// The conditions of a CC (SPEC sections 1 and 3): for each cable, its tension reaching its
/// minimum (the zero set of `det M_S^(i)` when the minimum is 0, as in the paper; otherwise
/// of `g = rho_i det M_S^(i) - tau_min det M_S`, which is `det M_S (tau_i - tau_min)`) and,
/// when it has one, its maximum (the same with `tau_max`); then the singularity
/// `det M_S = 0`. Off the singularity set `g` vanishes exactly where `tau_i` reaches the limit,
/// and on it `g = rho_i det M_S^(i)`, whose zeros there are within `r_d` at most... so
/// `min(r_d, r_i...)` is the index whatever the limits.
pub(crate) fn condition_fields<'a>(robot: &Robot, polys: &'a CcPolynomials) -> Vec<CondItem<'a>> {
    let mut items = Vec::with_capacity(13);
    // One field per polynomial, shared by the conditions on it.
    let singularity = Arc::new(PolyField::new(&polys.singularity));
    for (k, &c) in polys.cables.iter().enumerate() {
        let cable = &robot.cables()[c - 1];
        let p = &polys.tension[k];
        let pf = Arc::new(PolyField::new(p));
        let weighted = |lim: f64| {
            CondField::Weighted(NormWeighted::with_fields(
                pf.clone(),
                singularity.clone(),
                polys.offsets[k],
                pt(lim),
            ))
        };
        items.push(CondItem {
            condition: Condition::Tension { cable: c },
            limit: Some(cable.tau_min),
            field: if cable.tau_min == 0.0 {
                CondField::Poly(pf.clone())
            } else {
                weighted(cable.tau_min)
            },
            poly: p,
        });
        if cable.tau_max.is_finite() {
            items.push(CondItem {
                condition: Condition::TensionMax { cable: c },
                limit: Some(cable.tau_max),
                field: weighted(cable.tau_max),
                poly: p,
            });
        }
    }
    items.push(CondItem {
        condition: Condition::Singularity,
        limit: None,
        field: CondField::Poly(singularity),
        poly: &polys.singularity,
    });
    items
}

/// The certified distances of every condition from `c0` (the expansion point of the fields).
/// In index-only mode the conditions are taken nearest first, and each search stops at the
/// best certified upper bound of the index so far (the cross-condition pruning).
pub(crate) fn condition_distances(
    items: &[CondItem],
    c0: [f64; 3],
    rmax: f64,
    opt: &ReachOptions,
) -> Vec<ConditionReach> {
    condition_distances_capped(items, c0, rmax, rmax, opt)
}

/// [`condition_distances`], in index-only mode searching no farther than `cap0 <= rmax`
/// from the start (a bound known from elsewhere).
pub(crate) fn condition_distances_capped(
    items: &[CondItem],
    c0: [f64; 3],
    rmax: f64,
    cap0: f64,
    opt: &ReachOptions,
) -> Vec<ConditionReach> {
    // Floating point proposes a nearest zero for each condition; intervals certify it.
    type Prepared<'p> = (
        ZeroSetDistance<&'p CondField<'p>>,
        bool,
        Option<(f64, Witness)>,
    );
    let prepared: Vec<Prepared> = items
        .iter()
        .map(|it| {
            let problem = ZeroSetDistance {
                p: &it.field,
                c0,
                final_width: opt.tol * 0.05,
            };
            let nonzero = sign(it.field.eval_box(&[pt(0.0); 3])).is_some();
            let inc = if nonzero {
                problem.initial_witness(rmax, opt.tol)
            } else {
                None
            };
            (problem, nonzero, inc)
        })
        .collect();
    let mut order: Vec<usize> = (0..prepared.len()).collect();
    if opt.index_only {
        order.sort_by(|&a, &b| {
            let ha = prepared[a].2.as_ref().map(|w| w.0).unwrap_or(f64::INFINITY);
            let hb = prepared[b].2.as_ref().map(|w| w.0).unwrap_or(f64::INFINITY);
            ha.total_cmp(&hb)
        });
    }
    let mut results: Vec<Option<ConditionReach>> = (0..prepared.len()).map(|_| None).collect();
    let mut index_hi = cap0.min(rmax);
    for k in order {
        let (problem, nonzero, inc) = &prepared[k];
        let it = &items[k];
        let out = if !nonzero {
            DistanceOutcome {
                enc: Enclosure { lo: 0.0, hi: None },
                witness: None,
                certified: false,
                reason: Some(match it.condition {
                    Condition::Singularity | Condition::Tension { .. } if it.limit.unwrap_or(0.0) == 0.0 => "the determinant is not provably nonzero at the pose (the pose is on, or numerically on, this zero set)".into(),
                    _ => "the tension is not provably different from its limit at the pose (the pose is on, or numerically on, this zero set)".into(),
                }),
                boxes: 0,
            }
        } else {
            let cap = if opt.index_only {
                index_hi.min(rmax)
            } else {
                rmax
            };
            zero_set_distance(problem, inc.clone(), rmax, cap, opt)
        };
        if let Some(h) = out.enc.hi {
            index_hi = index_hi.min(h);
        }
        results[k] = Some(condition_reach(it, out));
    }
    results.into_iter().flatten().collect()
}

fn condition_reach(it: &CondItem, out: DistanceOutcome) -> ConditionReach {
    let p = it.poly;
    ConditionReach {
        condition: it.condition,
        limit: it.limit,
        distance: out.enc,
        witness: out.witness,
        certified: out.certified,
        reason: out.reason,
        boxes: out.boxes,
        proven_degree: p.proven_degree(),
        max_coefficient_above_3: (4..=p.degree())
            .map(|d| p.max_coefficient_of_degree(d))
            .fold(0.0, f64::max),
    }
}

/// [`condition_distances`] in index-only mode when only the CC's index is wanted (its
/// enclosure, whether it is certified and why not), with floating-point ray searches for
/// the `candidates` only (the conditions guessed nearest) instead of for every condition.
///
/// `condition_distances` searches first the condition `a` whose ray-search witness `h_a`
/// is the smallest, then the others capped at the index's upper bound `hi_a <= h_a`, where
/// the witness of each no longer matters (an incumbent at or above the cap is dropped).
/// Here the candidate with the smallest witness is searched first, as there, and every
/// other condition without a witness, capped just above `h_a` (the next float): when none
/// has a zero there, each has its witness above `h_a` (a witness bounds its distance from
/// above), so that candidate was `a`, the others find no zero below `hi_a` either, and the
/// CC's index (the smallest lower bound, the smallest upper bound) is the same, bit for
/// bit. The others' own lower bounds differ (they are searched to another cap), which is
/// why this is for the index only. `Err` whenever that argument does not hold, for the
/// caller to run `condition_distances`: `Err(Some(k))` when condition `k` has a zero below
/// the cap (a better guess), `Err(None)` for a condition not provably nonzero at the pose,
/// no witness, or anything not certified (a searched condition that `condition_distances`
/// might leave uncertified is not proven the same, so it is not claimed).
pub(crate) fn index_distances(
    items: &[CondItem],
    c0: [f64; 3],
    rmax: f64,
    opt: &ReachOptions,
    candidates: &[usize],
) -> std::result::Result<Vec<ConditionReach>, Option<usize>> {
    let problems: Vec<ZeroSetDistance<&CondField>> = items
        .iter()
        .map(|it| ZeroSetDistance {
            p: &it.field,
            c0,
            final_width: opt.tol * 0.05,
        })
        .collect();
    if problems
        .iter()
        .any(|p| sign(p.p.eval_box(&[pt(0.0); 3])).is_none())
    {
        return Err(None);
    }
    // The candidates' witnesses; the first searched is the one with the smallest (the
    // first of them on a tie, as `condition_distances` sorts).
    let mut best: Option<(usize, (f64, Witness))> = None;
    for &k in candidates {
        if let Some(w) = problems.get(k).ok_or(None)?.initial_witness(rmax, opt.tol) {
            let better = match &best {
                None => true,
                Some((b, bw)) => w.0 < bw.0 || (w.0 == bw.0 && k < *b),
            };
            if better {
                best = Some((k, w));
            }
        }
    }
    let (first, inc) = best.ok_or(None)?;
    let h_a = inc.0;
    if !(h_a > 0.0 && h_a < rmax) {
        return Err(None);
    }
    let cap = f64::from_bits(h_a.to_bits() + 1).min(rmax);
    let mut results: Vec<ConditionReach> = Vec::with_capacity(items.len());
    for (k, (it, problem)) in items.iter().zip(&problems).enumerate() {
        let out = if k == first {
            let out = zero_set_distance(problem, Some(inc.clone()), rmax, rmax, opt);
            if out.enc.hi.is_none() {
                return Err(None);
            }
            out
        } else {
            let out = zero_set_distance(problem, None, rmax, cap, opt);
            if out.enc.hi.is_some() {
                return Err(Some(k));
            }
            out
        };
        if !out.certified {
            return Err(None);
        }
        results.push(condition_reach(it, out));
    }
    Ok(results)
}

/// Criterion 1 for a CC whose status at the pose is already known.
pub(crate) fn reach_known(
    robot: &Robot,
    pose: &Pose,
    t: CcTensions,
    rmax: f64,
    opt: &ReachOptions,
    shared: Option<&SharedPolynomials>,
) -> CcReach {
    if let reason @ Some(_) = t.not_valid() {
        return CcReach {
            cables: t.cables,
            status: t.status,
            tensions: t.tensions,
            index: Enclosure { lo: 0.0, hi: None },
            limiting: None,
            conditions: vec![],
            certified: false,
            reason,
        };
    }
    let polys = match shared {
        Some(f) => f(&t.cables),
        None => cc_polynomials(robot, &pose.rotation, pose.position, &t.cables),
    };
    let items = condition_fields(robot, &polys);
    reach_items(pose.position, t, &items, rmax, opt)
}

/// Criterion 1 for a CC valid at the pose `c0`, from its conditions ([`condition_fields`]
/// of its determinants expanded around `c0`).
pub(crate) fn reach_items(
    c0: [f64; 3],
    t: CcTensions,
    items: &[CondItem],
    rmax: f64,
    opt: &ReachOptions,
) -> CcReach {
    let results = condition_distances(items, c0, rmax, opt);
    reach_from(t, results)
}

/// A CC's criterion 1 from its conditions' distances.
pub(crate) fn reach_from(t: CcTensions, results: Vec<ConditionReach>) -> CcReach {
    let mut conditions = Vec::with_capacity(results.len());
    conditions.extend(results);
    let lo = conditions
        .iter()
        .map(|c| c.distance.lo)
        .fold(f64::INFINITY, f64::min);
    let mut hi: Option<f64> = None;
    let mut limiting = None;
    for c in &conditions {
        if let Some(h) = c.distance.hi {
            if hi.map(|x| h < x).unwrap_or(true) {
                hi = Some(h);
                limiting = Some(c.condition);
            }
        }
    }
    let certified = conditions.iter().all(|c| c.certified);
    let reason = first_reason(
        certified,
        conditions.iter().map(|c| (c.certified, &c.reason)),
    );
    CcReach {
        cables: t.cables,
        status: t.status,
        tensions: t.tensions,
        index: Enclosure { lo, hi },
        limiting,
        conditions,
        certified,
        reason,
    }
}

/// Why an index is not certified (`None` when it is): the reason of the first condition
/// that is not, of `conditions` given as `(certified, reason)`.
pub(crate) fn first_reason<'a>(
    certified: bool,
    mut conditions: impl Iterator<Item = (bool, &'a Option<String>)>,
) -> Option<String> {
    if certified {
        return None;
    }
    conditions.find(|c| !c.0).and_then(|c| c.1.clone())
}

/// Criterion 1 for one CC at a pose (any status; distances only when valid).
pub fn reach(robot: &Robot, pose: &Pose, cables: &[usize], opt: &ReachOptions) -> Result<CcReach> {
    let rmax = check_rmax(robot, opt)?;
    let t = statics::tensions(robot, pose, cables)?;
    Ok(reach_known(robot, pose, t, rmax, opt, None))
}

/// The determinants of a CC expanded around the pose, from elsewhere (a map shares one
/// expansion per CC among its poses): `f(cables)` must return [`cc_polynomials`] of those
/// cables around the pose's position, or an enclosure of them.
pub(crate) type SharedPolynomials<'a> = dyn Fn(&[usize]) -> statics::CcPolynomials + Sync + 'a;

/// `rank`'s order of the valid CCs: by decreasing lower bound of the index, then by
/// decreasing upper bound (none above every bound).
pub(crate) fn by_decreasing_index(a: &CcReach, b: &CcReach) -> std::cmp::Ordering {
    b.index.lo.total_cmp(&a.index.lo).then_with(|| {
        b.index
            .hi
            .unwrap_or(f64::INFINITY)
            .total_cmp(&a.index.hi.unwrap_or(f64::INFINITY))
    })
}

/// Criterion 1 for every CC valid at the pose, ranked by decreasing index; undecided CCs
/// follow with their reason; invalid CCs are left out.
pub fn rank(robot: &Robot, pose: &Pose, opt: &ReachOptions) -> Result<Ranking> {
    rank_with(robot, pose, opt, None)
}

/// [`rank`] with the CCs' polynomials given by `shared` (see [`SharedPolynomials`]).
pub(crate) fn rank_with(
    robot: &Robot,
    pose: &Pose,
    opt: &ReachOptions,
    shared: Option<&SharedPolynomials>,
) -> Result<Ranking> {
    let rmax = check_rmax(robot, opt)?;
    let all = configurations(robot, pose)?;
    let mut valid: Vec<CcReach> = all
        .iter()
        .filter(|t| t.status == Status::Valid)
        .map(|t| reach_known(robot, pose, t.clone(), rmax, opt, shared))
        .collect();
    valid.sort_by(by_decreasing_index);
    let order_certified = valid
        .windows(2)
        .all(|w| w[1].index.hi.map(|h| h < w[0].index.lo).unwrap_or(false));
    let undecided = all
        .into_iter()
        .filter(|t| t.status == Status::Undecided)
        .map(|t| reach_known(robot, pose, t, rmax, opt, shared));
    valid.extend(undecided);
    Ok(Ranking {
        pose: *pose,
        max_radius: rmax,
        tol: opt.tol,
        configurations: valid,
        order_certified,
    })
}
