//! The per-taut-set phase of the search: the general solver on one taut set's equations
//! (lengths at their values, the equilibrium linear in the tensions) over a cell, with the
//! tension contractor ([`TensionContractor`]) before its Krawczyk proofs.

use super::rank::left_inverse;
use super::*;
use crate::interval::mid_rows;

/// The equilibrium of a taut set is linear in the tensions: `W(x) t = F(x)` (`W` the
/// `6 x k` wrench columns, `F` gravity's wrench). On a box, with `W` and `F` enclosed over
/// its poses and `P` a float left inverse of `mid W` (a preconditioner, nothing concluded
/// from it): every solution has `t = P F - (P W - I) t` (Gauss–Seidel, each `t_j` narrowed in
/// turn), and `y . (W t - F) = 0` for every `y`, here the rows of `I - mid W P` (the
/// directions `mid W` cannot reach): when `0` is outside its enclosure with the narrowed
/// `t`, the box holds no solution. HC4 alone leaves the tensions at their whole range
/// (products `t_i p_i` of wide factors), and Krawczyk then fails on the wide Jacobian.
pub(super) struct TensionContractor<'a> {
    ts: &'a TautSystem,
    vals: Vec<Interval>,
}

impl Contractor for TensionContractor<'_> {
    fn contract(&mut self, b: &mut IBox) -> Outcome {
        let ts = self.ts;
        let k = ts.cols.len();
        ts.sys.eval_all(&b.0, &mut self.vals);
        let w: Vec<Vec<Interval>> = ts
            .cols
            .iter()
            .map(|c| c.iter().map(|e| self.vals[e.index()]).collect())
            .collect();
        let f = [
            pt(0.0),
            pt(0.0),
            -ts.weight,
            self.vals[ts.mf[0].index()],
            self.vals[ts.mf[1].index()],
            self.vals[ts.mf[2].index()],
        ];
        if w.iter()
            .flatten()
            .chain(&f)
            .any(|x| !x.is_common_interval())
        {
            return Outcome::Nonempty;
        }
        // The set's cone test on the box (tensions `0 <= t <= sup t`): natural enclosures,
        // then mean-value forms of the Farkas products (see `analyse`).
        let tmax: Vec<f64> = (0..k).map(|j| b.0[6 + j].sup()).collect();
        if cone_excluded_with(&w, &f, &tmax, &vertical()) || self.cone_forms(b, &w, &f, &tmax) {
            return Outcome::Empty;
        }
        let m = mid_rows(&w);
        // P = (M^T M)^-1 M^T, k x 6
        let Some(pm) = left_inverse(&m) else {
            return Outcome::Nonempty;
        };
        let mut t: Vec<Interval> = (0..k).map(|j| b.0[6 + j]).collect();
        // y = M (M^T M)^-1 1 has y . mid w_l = 1 for every l: where every `y . w_l > 0` on the
        // box, `y . F = sum_l (y . w_l) t_l` with `t >= 0` bounds each `t_l` above.
        let y: Vec<f64> = (0..6).map(|r| (0..k).map(|j| pm[j][r]).sum()).collect();
        let dot = |v: &[Interval], y: &[f64]| {
            v.iter().zip(y).fold(pt(0.0), |s, (x, &yy)| s + *x * pt(yy))
        };
        let yw: Vec<Interval> = w.iter().map(|c| dot(c, &y)).collect();
        if yw.iter().all(|x| x.inf() > 0.0) {
            let yf = dot(&f, &y);
            for l in 0..k {
                let rest = (0..k)
                    .filter(|&o| o != l)
                    .fold(pt(0.0), |s, o| s + yw[o] * pt(t[o].inf().max(0.0)));
                let hi = ((yf - rest) / yw[l]).sup();
                if hi < t[l].inf() {
                    return Outcome::Empty;
                }
                if hi < t[l].sup() {
                    t[l] = iv(t[l].inf(), hi);
                }
            }
        }
        for _ in 0..2 {
            for j in 0..k {
                let mut v = (0..6).fold(pt(0.0), |s, r| s + pt(pm[j][r]) * f[r]);
                for l in 0..k {
                    let pw = (0..6).fold(pt(0.0), |s, r| s + pt(pm[j][r]) * w[l][r]);
                    let a = if l == j { pw - pt(1.0) } else { pw };
                    v -= a * t[l];
                }
                t[j] = t[j].intersection(v);
                if t[j].is_empty() {
                    return Outcome::Empty;
                }
            }
        }
        for r in 0..6 {
            // y = row r of I - M P
            let y: Vec<f64> = (0..6)
                .map(|s| {
                    let mp: f64 = (0..k).map(|l| m[l][r] * pm[l][s]).sum();
                    if r == s {
                        1.0 - mp
                    } else {
                        -mp
                    }
                })
                .collect();
            let res = (0..k).fold(-dot(&f, &y), |s, l| s + dot(&w[l], &y) * t[l]);
            if !res.contains(0.0) {
                return Outcome::Empty;
            }
        }
        b.0[6..6 + k].copy_from_slice(&t);
        Outcome::Nonempty
    }
}

impl TensionContractor<'_> {
    /// The cone and rank tests with the mean-value forms over the pose part of `b` (`w`,
    /// `f`: the natural enclosures, `self.vals` current).
    fn cone_forms(&self, b: &IBox, w: &[Vec<Interval>], f: &[Interval; 6], tmax: &[f64]) -> bool {
        let ts = self.ts;
        set_excluded(&ts.sys, b, &self.vals, &ts.cols, &ts.mf, w, f, tmax)
    }
}

/// With the rank test (taut sets of at most 5 cables), the tensions' bisection scale, in
/// units of their widest range over the cells (1 otherwise): the pose is split first
/// (docs/performance/fk.md, `fk6`).
const RANK_TENSION_SCALE: f64 = 16.0;

/// Run the general solver on `cells` of `sys` (first 6 variables the pose).
pub(super) fn run_solver(
    sys: &System,
    tension: Option<&TautSystem>,
    domain: IBox,
    cells: Vec<IBox>,
    weights: &[f64],
    budget: &Budget,
) -> SolveResult {
    let n = sys.num_vars();
    let ceil: Vec<f64> = (0..n)
        .map(|k| {
            if k < 6 {
                0.5 / weights[k]
            } else {
                f64::INFINITY
            }
        })
        .collect();
    let mut steps: Vec<Box<dyn Contractor + '_>> = vec![Box::new(Fixpoint::new(Hc4::new(sys)))];
    if let Some(ts) = tension {
        steps.push(Box::new(TensionContractor { ts, vals: vec![] }));
    }
    steps.push(Box::new(Newton::new(sys, ceil)));
    let ctc = Sequence(steps);
    // With the rank test (at most 5 taut cables), the pose is split before the tensions:
    // the rank test needs small pose boxes, and on them the tension contractor narrows `t`.
    let t_scale = match tension {
        Some(ts) if ts.cols.len() <= 5 => RANK_TENSION_SCALE,
        _ => 1.0,
    };
    let scale: Vec<f64> = (0..n)
        .map(|k| {
            if k < 6 {
                1.0 / weights[k]
            } else {
                cells
                    .iter()
                    .map(|c| c.0[k].wid())
                    .fold(0.0, f64::max)
                    .max(1e-9)
                    * t_scale
            }
        })
        .collect();
    let mut solver = Solver::new(
        sys,
        Box::new(ctc),
        SolverOptions {
            max_boxes: budget.max_boxes.saturating_sub(budget.boxes).max(1),
            time_limit: budget.remaining_time(),
            min_width_rel: 1e-9,
            ..Default::default()
        },
    )
    .with_bisector(Box::new(LargestFirst { scale }));
    solver.solve_cells(domain, cells)
}
