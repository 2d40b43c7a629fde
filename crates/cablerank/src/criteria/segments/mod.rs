//! Certified validity intervals of every 6-cable configuration along a path (SPEC sections
//! 2 and 3, the paper's Figure 2).
//!
//! A CC `S` is valid at `c` when `det M_S(c) != 0` and every `det M_S^(i)(c)` has the sign
//! of `det M_S(c)` (Cramer: `tau_i = rho_i det M_S^(i) / det M_S`, `rho_i > 0`). Along the
//! path each of these 7 determinants is `f_k(t) = p_k(c(t) - c0)`, where `p_k` is the exact
//! polynomial of [`cc_polynomials`] (interval coefficients) and `c0` the centre of the
//! path's bounding box.
//!
//! Method.
//! 1. The path is proven to stay within the robot's frame (interval enclosures of `c(T)`,
//!    bisecting as needed): `C` within the anchors' horizontal box, below the highest
//!    anchor, every attachment strictly below its anchor, the expression defined.
//! 2. One interval branch and bound over `t`, shared by all `7 x 28` functions (each box
//!    keeps the list of the functions not yet decided on it, so the path is evaluated once
//!    per box). On a box `T` the enclosure of `f_k(T)` is the intersection of the Taylor
//!    form of `p_k` on the box `c(T) - c0` and the mean-value form
//!    `f_k(t_m) + (grad p_k(c(T) - c0) . c'(T)) (T - t_m)`. A box is discarded for `f_k`
//!    only when `0` is proven outside `f_k(T)`, so no zero, and in particular no sign
//!    change, can be missed, however short the stretch between two zeros.
//! 3. Where the derivative enclosure excludes 0, `f_k` is strictly monotone on `T` and the
//!    interval Newton operator `N(X) = x_m - f_k(x_m) / f_k'(X)` contracts `X` onto its only
//!    possible zero (every zero of `f_k` in `X` lies in `N(X) ∩ X`; an empty intersection
//!    proves there is none). The zero is then certified by proven opposite signs of `f_k` at
//!    the two ends of `X` (widened within `T` while an end is within rounding of the zero),
//!    and the enclosure is narrowed to `tol` by bisection on proven signs where Newton stops
//!    short of it. A sign at a point comes from the polynomial, or, next to a zero where its
//!    enclosure contains 0, from the 6x6 determinant itself (interval Gaussian elimination,
//!    preconditioned near the singular set), which is not limited by the rounding of the
//!    polynomial's coefficients.
//! 4. Boxes narrower than `tol` on which neither is possible (a tangential zero, several zeros
//!    closer than `tol`) and boxes on which `|f_k|` is proven below its own rounding error
//!    (the determinant vanishes, possibly identically, along the path) are merged, then
//!    shrunk by bisection with the determinant itself (interval elimination on the 6x6
//!    matrix over `c(T)` proves it nonzero on a box); a piece left with proven opposite signs
//!    at its ends is a certified crossing (not simple), any other is reported undecided with
//!    the reason.
//! 5. Per CC, the crossings and undecided stretches of its 7 determinants cut `[t0, t1]`
//!    into open gaps on which every determinant has a constant proven sign; the status of the
//!    CC on a gap is its certified status at one interior point (the signs of the 7
//!    determinants there). A validity interval is a valid gap; each of its ends is the
//!    stretch (or merged cluster of stretches) that bounds the gap, or the path's end.
//!
//! What is proven: the CC is valid at every `t` with `start.hi < t < end.lo` (and at `t0`,
//! `t1` when an interval starts or ends there); it is not valid at
//! some point of each certified end enclosure (a determinant vanishes there) or beyond it (it
//! is invalid on the next gap), so each certified end encloses the end of the maximal
//! validity interval. An end is not certified when it is an undecided stretch between two
//! valid gaps: if no determinant vanishes there, the two intervals are one.
//!
//! Files: `frame` (step 1), `search` (the joint branch and bound of step 2, the stretches of
//! step 4), `crossings` (step 3), `enclose` (the enclosures of step 2), `direct` (the signs
//! of the 6x6 determinants computed directly), and here the public types and step 5, the
//! assembly of the validity intervals.
//! May depend on: `error`, `interval`, `robot`, `statics`, `criteria`, `path`.

mod crossings;
mod direct;
mod enclose;
mod frame;
mod search;

pub(super) use direct::DirectGeometry;
pub(super) use enclose::{enclose, enclose_on_box, Probe};
pub(super) use frame::{check_frame, FrameQuery};

use super::limits_path::cc_functions;
use crate::error::{check_argument, check_boxes, Error, Result, Source};
use crate::interval::{pt, Interval};
use crate::path::Path;
use crate::robot::Robot;
use crate::statics::{cc_polynomials, combinations, CcPolynomials, Condition, Rotation, Status};
use search::{Det, EventKind, Work};

options! {
    /// Options of [`segments`].
    #[derive(Debug, Clone, Copy)]
    pub struct SegmentOptions {
        /// Largest width of a certified crossing enclosure, in units of the parameter `t`
        /// (default 1e-10). Also the width below which a box is not split further.
        pub tol: f64 = 1e-10,
        /// Budget of parameter boxes (joint branch and bound plus Newton steps); when it runs
        /// out, what is left is reported undecided.
        pub max_boxes: usize = 2_000_000,
        /// Wall-clock budget (default 60 s); when it runs out, what is left is reported
        /// undecided, like the box budget. `None`: no time limit.
        pub time_limit: Option<std::time::Duration> = Some(std::time::Duration::from_secs(60)),
    }
}

impl SegmentOptions {
    fn check(&self) -> Result<()> {
        check_argument(
            self.tol.is_finite() && self.tol > 0.0,
            "tol",
            "a positive tolerance on the parameter t",
            self.tol,
        )?;
        check_boxes(self.max_boxes)?;
        check_argument(
            (1e-15..=1.0).contains(&self.tol),
            "tol",
            "a positive tolerance on the parameter t between 1e-15 and 1",
            format!("{:e}", self.tol),
        )?;
        check_argument(
            !self.time_limit.is_some_and(|d| d.is_zero()),
            "time_limit",
            "a positive time limit in seconds",
            0,
        )?;
        Ok(())
    }
}

/// One end of a validity interval: the parameter where the CC stops (or starts) being
/// valid lies in `[lo, hi]`.
#[derive(Debug, Clone, PartialEq)]
pub struct IntervalEnd {
    pub lo: f64,
    pub hi: f64,
    /// False only when the end is an undecided stretch with the CC valid on both sides
    /// (then the interval may continue through it).
    pub certified: bool,
    /// The determinants with a certified sign change in `[lo, hi]` (empty at the path's
    /// ends and at undecided stretches).
    pub conditions: Vec<Condition>,
}

/// A maximal parameter interval on which a CC is valid.
#[derive(Debug, Clone, PartialEq)]
pub struct ValidInterval {
    /// `[t0, t0]` when the CC is valid from the start of the path.
    pub start: IntervalEnd,
    /// `[t1, t1]` when the CC is valid to the end of the path.
    pub end: IntervalEnd,
}

/// A certified sign change of one determinant: proven opposite signs at `lo` and `hi`.
#[derive(Debug, Clone, PartialEq)]
pub struct Crossing {
    pub lo: f64,
    pub hi: f64,
    pub condition: Condition,
    /// The determinant is proven strictly monotone around it (a single simple zero in
    /// `[lo, hi]`); false for a crossing found on a merged undecided stretch (odd number of
    /// zeros, counted with multiplicity).
    pub simple: bool,
}

/// A stretch of the path where a sign (of one determinant, or the CC's status) could not be
/// proven.
#[derive(Debug, Clone, PartialEq)]
pub struct Undecided {
    pub lo: f64,
    pub hi: f64,
    /// The determinant concerned; `None` for a gap whose status could not be proven.
    pub condition: Option<Condition>,
    pub reason: String,
}

/// The validity of one CC along the path.
#[derive(Debug, Clone, PartialEq)]
pub struct CcSegments {
    /// The cables, numbered from 1, increasing.
    pub cables: Vec<usize>,
    /// Maximal validity intervals, in increasing `t`.
    pub intervals: Vec<ValidInterval>,
    /// Every certified sign change of the 7 determinants of the CC, by increasing `lo`.
    pub crossings: Vec<Crossing>,
    /// Undecided stretches, by increasing `lo`.
    pub undecided: Vec<Undecided>,
}

impl CcSegments {
    /// Valid on some interval of the path.
    pub fn valid_somewhere(&self) -> bool {
        !self.intervals.is_empty()
    }
}

/// The validity intervals of every CC along a path.
#[derive(Debug, Clone)]
pub struct Segments {
    /// The parameter range `[t0, t1]`.
    pub range: (f64, f64),
    pub tol: f64,
    /// The point around which the determinants were expanded (world frame, m).
    pub c0: [f64; 3],
    /// Every 6-cable CC, in lexicographic order of the cables.
    pub configurations: Vec<CcSegments>,
    /// Parameter boxes processed.
    pub boxes: usize,
}

/// The tolerance must be representable at the parameter values of the range (at least 4
/// ulps of its largest end) and below the range's length, else no box can be split to it.
fn check_tol_range(tol: f64, (t0, t1): (f64, f64)) -> Result<()> {
    let ulps = 4.0 * f64::EPSILON * t0.abs().max(t1.abs());
    if tol < ulps || (t1 > t0 && tol >= t1 - t0) {
        return Err(Error::argument(
            "tol",
            format!(
                "the tolerance {tol:e} on the parameter t does not fit the range [{t0:e}, {t1:e}] of t: expected --tol between {ulps:e} (4 ulps of the range's ends, the finest doubles there can resolve) and the range's length {:e}",
                t1 - t0
            ),
        ));
    }
    Ok(())
}

/// True when every event of the cluster `cl` is a certified simple crossing of `condition`
/// (no undecided event and no non-simple crossing lies in it).
fn all_events_simple(
    crossings: &[Crossing],
    undecided: &[Undecided],
    cl: &Cluster,
    condition: Condition,
) -> bool {
    let inside = |lo: f64, hi: f64| lo >= cl.lo && hi <= cl.hi;
    !undecided.iter().any(|u| inside(u.lo, u.hi))
        && crossings
            .iter()
            .filter(|c| inside(c.lo, c.hi))
            .all(|c| c.simple && c.condition == condition)
}

/// A cluster of overlapping events of the determinants of one CC.
struct Cluster {
    lo: f64,
    hi: f64,
    crossings: Vec<Condition>,
}

/// The validity intervals of every 6-cable CC of `robot` along `path` at constant
/// orientation `rotation` (SPEC sections 2 and 3). See the module documentation for the
/// method and what is proven.
///
/// Errors: invalid options; a path that leaves the robot's frame or whose expression is not
/// defined on the whole range; a path on which no CC is valid anywhere.
pub fn segments(
    robot: &Robot,
    path: &Path,
    rotation: &Rotation,
    opts: &SegmentOptions,
) -> Result<Segments> {
    opts.check()?;
    check_tol_range(opts.tol, path.range())?;
    crate::statics::check_cc_count(robot)?;
    let query = FrameQuery {
        noun: "path",
        option: "path",
        names: ["t"],
        ranges: [path.range()],
        enclose: &|t: &[Interval; 1]| path.enclose_value(t[0]),
        point: &|t: [f64; 1]| path.point_f64(t[0]),
    };
    let (lo, hi) = check_frame(robot, rotation, &query)?;
    let c0: [f64; 3] = std::array::from_fn(|l| lo[l] + 0.5 * (hi[l] - lo[l]));
    let ccs: Vec<Vec<usize>> = combinations(robot.num_cables(), 6)
        .into_iter()
        .map(|s| s.iter().map(|i| i + 1).collect())
        .collect();
    // The polynomials are kept only for the limit fields, which borrow them.
    let limited: Vec<CcPolynomials> = if robot.unlimited() {
        Vec::new()
    } else {
        ccs.iter()
            .map(|cables| cc_polynomials(robot, rotation, c0, cables))
            .collect()
    };
    let mut dets = Vec::with_capacity(7 * ccs.len());
    let mut starts = vec![0];
    for (k, cables) in ccs.iter().enumerate() {
        let functions = match limited.get(k) {
            Some(p) => cc_functions(robot, p, Some(p)),
            None => cc_functions(robot, &cc_polynomials(robot, rotation, c0, cables), None),
        };
        dets.extend(functions.into_iter().map(|f| Det { cc: k, f }));
        starts.push(dets.len());
    }
    let n = dets.len();
    let mut w = Work {
        path,
        c0: c0.map(pt),
        dets,
        starts,
        geometry: DirectGeometry::new(robot, rotation),
        ccs: ccs.clone(),
        tol: opts.tol,
        max_boxes: opts.max_boxes,
        deadline: opts.time_limit.map(|d| std::time::Instant::now() + d),
        boxes: 0,
        events: vec![Vec::new(); n],
        pending: vec![Vec::new(); n],
    };
    w.run();
    w.settle_pending();
    let (t0, t1) = path.range();
    let mut configurations = Vec::with_capacity(ccs.len());
    for (k, cables) in ccs.iter().enumerate() {
        let fs = w.starts[k]..w.starts[k + 1];
        let mut crossings = Vec::new();
        let mut undecided = Vec::new();
        let mut all: Vec<(f64, f64, Option<Condition>)> = Vec::new();
        for j in fs {
            let condition = w.dets[j].f.condition;
            for ev in &w.events[j] {
                match &ev.kind {
                    EventKind::Crossing { simple } => {
                        crossings.push(Crossing {
                            lo: ev.lo,
                            hi: ev.hi,
                            condition,
                            simple: *simple,
                        });
                        all.push((ev.lo, ev.hi, Some(condition)));
                    }
                    EventKind::Undecided(reason) => {
                        undecided.push(Undecided {
                            lo: ev.lo,
                            hi: ev.hi,
                            condition: Some(condition),
                            reason: reason.clone(),
                        });
                        all.push((ev.lo, ev.hi, None));
                    }
                }
            }
        }
        all.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut clusters: Vec<Cluster> = Vec::new();
        for (lo, hi, c) in all {
            match clusters.last_mut() {
                Some(cl) if lo <= cl.hi => {
                    cl.hi = cl.hi.max(hi);
                    if let Some(c) = c {
                        if !cl.crossings.contains(&c) {
                            cl.crossings.push(c);
                        }
                    }
                }
                _ => clusters.push(Cluster {
                    lo,
                    hi,
                    crossings: c.into_iter().collect(),
                }),
            }
        }
        for cl in &mut clusters {
            cl.crossings.sort();
        }
        // Gaps: gap g lies between cluster g-1 and cluster g (gap 0 starts at t0, gap nc
        // ends at t1). Merged clusters are disjoint, so inner gaps are never empty.
        let nc = clusters.len();
        let gaps: Vec<Option<(f64, f64)>> = (0..=nc)
            .map(|g| {
                let a = if g == 0 { t0 } else { clusters[g - 1].hi };
                let b = if g == nc { t1 } else { clusters[g].lo };
                if a < b || (g == 0 && g == nc) {
                    Some((a, b))
                } else {
                    None
                }
            })
            .collect();
        // The status on each gap, from one interior point (t0 and t1 are not in any event).
        let statuses: Vec<Option<Status>> = gaps
            .iter()
            .enumerate()
            .map(|(g, gap)| {
                let (a, b) = (*gap)?;
                let mut st = Status::Undecided;
                for frac in [0.5, 0.25, 0.75, 0.125, 0.875, 0.0, 1.0] {
                    let t = a + frac * (b - a);
                    if (t > a || g == 0) && (t < b || g == nc) {
                        st = w.status_at(k, t);
                        if st != Status::Undecided {
                            break;
                        }
                    }
                }
                Some(st)
            })
            .collect();
        for (g, gap) in gaps.iter().enumerate() {
            if let (Some((a, b)), Some(Status::Undecided)) = (gap, statuses[g]) {
                undecided.push(Undecided { lo: *a, hi: *b, condition: None, reason: "the status of the configuration could not be proven at any sample point of this stretch".into() });
            }
        }
        // An end at cluster `cl` whose other side is gap `other` encloses the end of the
        // maximal interval when a determinant provably vanishes in it, when it touches the
        // path's end, or when the CC is invalid on the other side.
        let end_at = |cl: &Cluster, other: usize| -> IntervalEnd {
            let certified = !cl.crossings.is_empty()
                || cl.lo <= t0
                || cl.hi >= t1
                || statuses[other] == Some(Status::Invalid);
            IntervalEnd {
                lo: cl.lo,
                hi: cl.hi,
                certified,
                conditions: cl.crossings.clone(),
            }
        };
        let mut intervals = Vec::new();
        for (g, gap) in gaps.iter().enumerate() {
            if gap.is_none() || statuses[g] != Some(Status::Valid) {
                continue;
            }
            let start = if g == 0 {
                IntervalEnd {
                    lo: t0,
                    hi: t0,
                    certified: true,
                    conditions: vec![],
                }
            } else {
                end_at(&clusters[g - 1], g - 1)
            };
            let end = if g == nc {
                IntervalEnd {
                    lo: t1,
                    hi: t1,
                    certified: true,
                    conditions: vec![],
                }
            } else {
                end_at(&clusters[g], g + 1)
            };
            intervals.push(ValidInterval { start, end });
        }
        // A cluster that no valid neighbour accounts for (an end of a valid interval) is
        // proven invalid only when both neighbouring gaps exist and are proven invalid and
        // it is one certified simple crossing of one condition (the other determinants keep
        // their signs across it, so one of them keeps the CC invalid on the whole cluster).
        // Any other cluster (several conditions, a non-simple crossing, an undecided event,
        // a cluster touching an end of the path) may hold a stretch where the CC is valid:
        // it is reported undecided, so that a budget never turns "may be valid" into
        // "valid nowhere".
        for (i, cl) in clusters.iter().enumerate() {
            let (before, after) = (statuses[i], statuses[i + 1]);
            if before == Some(Status::Valid) || after == Some(Status::Valid) {
                continue;
            }
            let simple_alone = cl.crossings.len() == 1
                && all_events_simple(&crossings, &undecided, cl, cl.crossings[0]);
            if before == Some(Status::Invalid) && after == Some(Status::Invalid) && simple_alone {
                continue;
            }
            undecided.push(Undecided {
                lo: cl.lo,
                hi: cl.hi,
                condition: None,
                reason: "the configuration may be valid somewhere in this stretch (determinants change sign in it and their order is not proven)".into(),
            });
        }
        crossings.sort_by(|x, y| x.lo.total_cmp(&y.lo));
        undecided.sort_by(|x, y| x.lo.total_cmp(&y.lo));
        configurations.push(CcSegments {
            cables: cables.clone(),
            intervals,
            crossings,
            undecided,
        });
    }
    if configurations
        .iter()
        .all(|c| c.intervals.is_empty() && c.undecided.is_empty())
    {
        return Err(Error::InvalidConfiguration {
            origin: Source::Argument("path".into()),
            problem: "no cable configuration is valid anywhere on this path".into(),
        });
    }
    Ok(Segments {
        range: (t0, t1),
        tol: opts.tol,
        c0,
        configurations,
        boxes: w.boxes,
    })
}

#[cfg(test)]
mod tests {
    use super::direct::det_sign;
    use super::*;
    use crate::interval::gauss_solve;

    /// Exact determinant of a small integer matrix (Bareiss, fraction-free).
    fn det_exact(m: &[Vec<i128>]) -> i128 {
        let n = m.len();
        let mut a = m.to_vec();
        let mut sign = 1;
        let mut prev = 1i128;
        for k in 0..n {
            if a[k][k] == 0 {
                match (k + 1..n).find(|&r| a[r][k] != 0) {
                    Some(r) => {
                        a.swap(r, k);
                        sign = -sign;
                    }
                    None => return 0,
                }
            }
            for i in k + 1..n {
                for j in k + 1..n {
                    a[i][j] = (a[i][j] * a[k][k] - a[i][k] * a[k][j]) / prev;
                }
            }
            prev = a[k][k];
        }
        sign * a[n - 1][n - 1]
    }

    /// `A = S + eps e_6 e_6^T` with `S` a singular integer matrix: `det A = eps C_66` exactly
    /// (`C_66` the leading 5x5 minor), far below what plain elimination resolves.
    #[test]
    fn det_sign_is_right_next_to_the_singular_set() {
        let mut next = crate::solve::lcg(12345);
        let mut rnd = || ((next() >> 33) % 19) as i64 - 9;
        let (mut rescued, mut cases, mut proven) = (0, 0, 0);
        for _ in 0..200 {
            let u: Vec<Vec<i64>> = (0..6).map(|_| (0..5).map(|_| rnd()).collect()).collect();
            let v: Vec<Vec<i64>> = (0..5).map(|_| (0..6).map(|_| rnd()).collect()).collect();
            let s: Vec<Vec<i64>> = (0..6)
                .map(|i| {
                    (0..6)
                        .map(|j| (0..5).map(|k| u[i][k] * v[k][j]).sum())
                        .collect()
                })
                .collect();
            let minor: Vec<Vec<i128>> = (0..5)
                .map(|i| (0..5).map(|j| s[i][j] as i128).collect())
                .collect();
            let c = det_exact(&minor);
            if c == 0 {
                continue;
            }
            let eps = 2f64.powi(-40);
            let a: [[Interval; 6]; 6] = std::array::from_fn(|i| {
                std::array::from_fn(|j| {
                    pt(s[i][j] as f64 + if i == 5 && j == 5 { eps } else { 0.0 })
                })
            });
            cases += 1;
            let plain = gauss_solve(a, [pt(0.0); 6]).is_ok();
            if let Some(sg) = det_sign(&a) {
                proven += 1;
                rescued += usize::from(!plain);
                assert_eq!(sg as i128, c.signum(), "{s:?}");
            }
        }
        // Plain elimination fails on most of these; the preconditioned form decides most.
        assert!(
            rescued > cases / 4 && proven > cases * 3 / 4,
            "{rescued} {proven} {cases}"
        );
    }
}
