//! The search of criterion 1 over a carrier (a path or a surface), per CC: the conditions
//! nearest first by their floating-point guess, each capped at the best certified upper
//! bound so far (the cross-condition pruning), the argmin enclosure as the hull of the boxes
//! left open for the limiting condition and of the witness's parameter.
//! May depend on: `interval`, `solve`, `robot`, `statics`, `criteria`.

use super::guidance::grid_node;
use super::problem::{Carrier, ParamWitness, ZeroDistance};
use crate::criteria::reach::{condition_fields, first_reason, settle, DistanceOutcome};
use crate::criteria::Enclosure;
use crate::interval::{iv, pt, IBox, IVec3, Interval};
use crate::robot::Robot;
use crate::solve::{minimize, MinOptions};
use crate::statics::{cc_polynomials, CcPolynomials, Condition, Rotation};

/// The distance from a carrier (a path or a surface) to one zero set: `W` is the witness of
/// the carrier, `A` the enclosure of its parameters ([`super::PathConditionReach`],
/// [`crate::criteria::SurfaceConditionReach`]).
#[derive(Debug, Clone)]
pub struct CarrierConditionReach<W, A> {
    pub condition: Condition,
    /// `min dist(carrier point, Z_k)`, enclosed; `hi = None` when only `>= lo` is proven (no
    /// zero below the search cap).
    pub distance: Enclosure,
    pub witness: Option<W>,
    /// Enclosure of the parameters where the minimum is reached (when `hi` is known).
    pub argmin: Option<A>,
    /// Width <= tol, or the proven one-sided bound at the cap.
    pub certified: bool,
    pub reason: Option<String>,
    pub boxes: usize,
}

impl<W, A> CarrierConditionReach<W, A> {
    /// The same result with its witness and argmin converted.
    pub(in crate::criteria) fn convert<V, B>(
        self,
        witness: impl FnOnce(W) -> V,
        argmin: impl FnOnce(A) -> B,
    ) -> CarrierConditionReach<V, B> {
        CarrierConditionReach {
            condition: self.condition,
            distance: self.distance,
            witness: self.witness.map(witness),
            argmin: self.argmin.map(argmin),
            certified: self.certified,
            reason: self.reason,
            boxes: self.boxes,
        }
    }
}

/// The distance from a carrier to one zero set, in the carrier's parameters.
pub(in crate::criteria) type ParamConditionReach<const N: usize> =
    CarrierConditionReach<ParamWitness<N>, [(f64, f64); N]>;

/// Criterion 1 over a carrier for one CC (every determinant of it already proven of constant
/// sign on the carrier).
#[derive(Debug, Clone)]
pub(in crate::criteria) struct ParamReach<const N: usize> {
    /// Tension conditions in the order of the cables, then the singularity.
    pub conditions: Vec<ParamConditionReach<N>>,
    pub index: Enclosure,
    /// Enclosure of the parameters, the condition, and whether it is certainly the one.
    #[allow(clippy::type_complexity)]
    pub argmin: Option<([(f64, f64); N], Condition, bool)>,
    pub witness: Option<ParamWitness<N>>,
    pub certified: bool,
    pub reason: Option<String>,
}

/// Enclosure of the carrier's positions `c(box) - c0`, on `n` sub-intervals per parameter.
fn carrier_hull<C: Carrier<N>, const N: usize>(carrier: &C, c0: [f64; 3], n: usize) -> IVec3 {
    let ranges = carrier.ranges();
    let cuts = |k: usize| -> Vec<(f64, f64)> {
        let (t0, t1) = ranges[k];
        if t0 == t1 {
            return vec![(t0, t1)];
        }
        (0..n)
            .map(|i| (grid_node(t0, t1, i, n), grid_node(t0, t1, i + 1, n)))
            .collect()
    };
    let mut cells: Vec<[Interval; N]> = vec![[pt(0.0); N]];
    for k in 0..N {
        let c = cuts(k);
        cells = cells
            .iter()
            .flat_map(|p| {
                c.iter().map(move |&(a, b)| {
                    let mut q = *p;
                    q[k] = iv(a, b);
                    q
                })
            })
            .collect();
    }
    let mut h = [Interval::EMPTY; 3];
    for cell in &cells {
        let c = carrier.value(cell);
        for l in 0..3 {
            h[l] = h[l].convex_hull(c[l] - pt(c0[l]));
        }
    }
    h
}

/// The distance of one condition, and the enclosure of its argmin's parameters.
type Outcome<const N: usize> = (DistanceOutcome<ParamWitness<N>>, Option<[(f64, f64); N]>);

fn distance<C: Carrier<N>, const N: usize>(
    problem: &ZeroDistance<C, N>,
    hull: &IVec3,
    inc: Option<(f64, ParamWitness<N>)>,
    rmax: f64,
    cap: f64,
    tol: f64,
    max_boxes: usize,
) -> Outcome<N> {
    let ub = inc.as_ref().map(|w| w.0).unwrap_or(cap).min(cap);
    let mut parts: Vec<Interval> = problem.ranges.iter().map(|&(a, b)| iv(a, b)).collect();
    parts.extend((0..3).map(|l| hull[l] + iv(-ub, ub)));
    let res = minimize(
        problem,
        IBox(parts),
        inc,
        MinOptions {
            tol,
            cap,
            max_boxes,
        },
    );
    let (out, open_hull) = settle(res, rmax, cap, tol, max_boxes, "", "a degenerate point");
    // Every minimiser with objective below hi lies in an open box; one with objective hi
    // is the witness's own point.
    let argmin = out.witness.as_ref().map(|w| {
        std::array::from_fn(|k| match &open_hull {
            Some(b) => (b.0[k].inf().min(w.p[k]), b.0[k].sup().max(w.p[k])),
            None => (w.p[k], w.p[k]),
        })
    });
    (out, argmin)
}

/// Criterion 1 over `carrier` for the CC `cables`, every determinant of which is proven of
/// constant sign on the carrier: one branch and bound per condition, nearest first (by the
/// floating-point guess), each capped at the index's best certified upper bound so far.
/// `c0` is the expansion point of the polynomials.
#[allow(clippy::too_many_arguments)]
pub(in crate::criteria) fn carrier_reach<C: Carrier<N>, const N: usize>(
    robot: &Robot,
    carrier: &C,
    rotation: &Rotation,
    c0: [f64; 3],
    cables: &[usize],
    rmax: f64,
    tol: f64,
    max_boxes: usize,
) -> ParamReach<N> {
    let polys = cc_polynomials(robot, rotation, c0, cables);
    let hull = carrier_hull(carrier, c0, if N == 1 { 64 } else { 12 });
    // The conditions of the pose case: each tension reaching its minimum (and its maximum,
    // when it has one), then the singularity.
    let items = condition_fields(robot, &polys);
    let final_width = tol * 0.05;
    type Prepared<'p, C, const N: usize> = (
        Condition,
        ZeroDistance<'p, C, N>,
        Option<(f64, ParamWitness<N>)>,
    );
    let prepared: Vec<Prepared<C, N>> = items
        .into_iter()
        .map(|it| {
            let pr = ZeroDistance::new(carrier, c0, it.field, final_width);
            let inc = pr.initial_witness(rmax, tol);
            (it.condition, pr, inc)
        })
        .collect();
    let mut order: Vec<usize> = (0..prepared.len()).collect();
    order.sort_by(|&a, &b| {
        let ha = prepared[a].2.as_ref().map(|w| w.0).unwrap_or(f64::INFINITY);
        let hb = prepared[b].2.as_ref().map(|w| w.0).unwrap_or(f64::INFINITY);
        ha.total_cmp(&hb)
    });
    let mut results: Vec<Option<ParamConditionReach<N>>> = vec![None; prepared.len()];
    let mut index_hi = rmax;
    for k in order {
        let (cond, pr, inc) = &prepared[k];
        let (out, argmin) = distance(
            pr,
            &hull,
            inc.clone(),
            rmax,
            index_hi.min(rmax),
            tol,
            max_boxes,
        );
        if let Some(h) = out.enc.hi {
            index_hi = index_hi.min(h);
        }
        results[k] = Some(ParamConditionReach {
            condition: *cond,
            distance: out.enc,
            witness: out.witness,
            argmin,
            certified: out.certified,
            reason: out.reason,
            boxes: out.boxes,
        });
    }
    let conditions: Vec<ParamConditionReach<N>> = results.into_iter().flatten().collect();
    let lo = conditions
        .iter()
        .map(|c| c.distance.lo)
        .fold(f64::INFINITY, f64::min);
    let mut best: Option<&ParamConditionReach<N>> = None;
    for c in &conditions {
        if let Some(h) = c.distance.hi {
            if best
                .and_then(|b| b.distance.hi)
                .map(|x| h < x)
                .unwrap_or(true)
            {
                best = Some(c);
            }
        }
    }
    let hi = best.and_then(|b| b.distance.hi);
    let argmin = best.and_then(|b| {
        let a = b.argmin?;
        let h = b.distance.hi?;
        let others_farther = conditions
            .iter()
            .filter(|c| c.condition != b.condition)
            .all(|c| c.distance.lo >= h);
        Some((a, b.condition, others_farther))
    });
    let witness = best.and_then(|b| b.witness.clone());
    let index = Enclosure {
        lo: lo.min(hi.unwrap_or(f64::INFINITY)),
        hi,
    };
    let certified = match hi {
        Some(h) => h - index.lo <= tol,
        None => index.lo >= rmax,
    };
    let reason = first_reason(
        certified,
        conditions.iter().map(|c| (c.certified, &c.reason)),
    );
    ParamReach {
        conditions,
        index,
        argmin,
        witness,
        certified,
        reason,
    }
}

/// A certified upper bound of the distance from `carrier` to the nearest zero set of the
/// conditions of `polys` (expanded at `c0`), with the condition and its witness: each
/// condition's floating-point guess from sampled carrier points, certified by a proven sign
/// change (no branch and bound: an upper bound only). `None` when no guess is certified.
pub(in crate::criteria) fn carrier_upper_bound<C: Carrier<N>, const N: usize>(
    robot: &Robot,
    carrier: &C,
    polys: &CcPolynomials,
    c0: [f64; 3],
    rmax: f64,
    tol: f64,
) -> Option<(f64, Condition, ParamWitness<N>)> {
    condition_fields(robot, polys)
        .into_iter()
        .filter_map(|it| {
            let pr = ZeroDistance::new(carrier, c0, it.field, tol * 0.05);
            pr.initial_witness(rmax, tol)
                .map(|(h, w)| (h, it.condition, w))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
}
