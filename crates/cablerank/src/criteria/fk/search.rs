//! The search of the forward kinematics: shared pruning over pose boxes per chart, then the
//! general solver per taut set on the boxes left; the geometric (Gough–Stewart) variant.

use super::stability::stability;
use super::{Equilibrium, FkOptions, FkResult, FkUndecided};
use crate::error::{Error, Result};
use crate::interval::{float_inverse, iv, pt, IBox, Interval};
use crate::robot::Robot;
use crate::solve::cone::{certify_dots, cone_excluded_with, farkas_vectors};
use crate::solve::expr::{Builder, Expr, System};
use crate::solve::hc4::{Contractor, Fixpoint, Hc4, Newton, Outcome, Sequence};
use crate::solve::so3::{chart_quaternion, chart_rotation, rpy_deg, ChartExprs};
use crate::solve::solver::{LargestFirst, Reason, SolveResult, Solver, SolverOptions};
use crate::solve::{pave, Visit};
use crate::statics::balance_exprs;
use std::collections::BTreeMap;
use std::time::{Duration, Instant};

mod forms;
mod per_set;
mod rank;
mod sets;
mod tube;
use forms::{mean_value, set_excluded, tighten, Forms};
use per_set::run_solver;

/// Half-width of a chart's box of accepted solutions: the search cells cover `[-1, 1]^3`,
/// zeros proven a little outside (in the overlap with the next chart) are kept too.
const CHART_MARGIN: f64 = 1.25;

/// The shared pruning splits, among the coordinates at least this fraction of the box's
/// widest (weighted) one, the coordinate of largest smear (`MeanValue::smear_split`).
const SMEAR_MIN_FRACTION: f64 = 0.5;

/// The geometric variant's bisection weight of the chart coordinates, in units of `|B|`.
const GEOMETRIC_ROTATION_WEIGHT: f64 = 8.0;

/// Cable lengths as the systems take them: enclosures of `rho_i` and of `rho_i^2`. Points
/// for lengths given as numbers; for criterion 2 the enclosures of the exact
/// inverse-kinematics lengths, so that an answer holds for every length in them.
#[derive(Debug, Clone)]
pub(crate) struct Lengths {
    pub rho: Vec<Interval>,
    pub rho2: Vec<Interval>,
}

impl Lengths {
    /// Lengths given as numbers, each taken as exact.
    pub fn points(lengths: &[f64]) -> Lengths {
        Lengths {
            rho: lengths.iter().map(|&l| pt(l)).collect(),
            rho2: lengths.iter().map(|&l| pt(l).sqr()).collect(),
        }
    }

    /// The midpoints, for the report.
    pub fn mids(&self) -> Vec<f64> {
        self.rho.iter().map(|r| r.mid()).collect()
    }
}

/// The robot and the lengths, as the systems need them.
pub(super) struct Model {
    pub anchors: Vec<[f64; 3]>,
    pub att: Vec<[f64; 3]>,
    pub rho: Vec<Interval>,
    pub rho2: Vec<Interval>,
    pub com: [f64; 3],
    /// `m g`, N.
    pub weight: Interval,
    /// Largest `|B_i|`, m (scales the rotation coordinates for bisection).
    pub bmax: f64,
    /// Reference rotation and `1 + 2 cos(theta_max)` (orientation restriction).
    pub orient: Option<([[Interval; 3]; 3], Interval)>,
    /// Centre and radius of the ball of positions (restriction).
    pub ball: Option<([f64; 3], f64)>,
    /// Largest taut set searched.
    pub max_taut: usize,
}

/// The pose-dependent expressions of one chart.
pub(super) struct PoseExprs {
    pub p: Vec<[Expr; 3]>,
    pub mom: Vec<[Expr; 3]>,
    pub mf: [Expr; 3],
    pub len2: Vec<Expr>,
    /// The restrictions of the region as inequalities `<= 0`: the orientation bound, the
    /// ball of positions.
    pub bounds: Vec<Expr>,
}

impl Model {
    pub fn new(robot: &Robot, lengths: &Lengths, opts: &FkOptions) -> Model {
        let anchors: Vec<[f64; 3]> = robot.cables().iter().map(|c| c.anchor).collect();
        let att: Vec<[f64; 3]> = robot.cables().iter().map(|c| c.attachment).collect();
        let bmax = att
            .iter()
            .map(|b| (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt())
            .fold(0.0, f64::max);
        let orient = opts.max_rotation.map(|(r, t)| {
            let c = pt(1.0) + pt(2.0) * pt(t.min(std::f64::consts::PI)).cos();
            (r.matrix(), c)
        });
        Model {
            anchors,
            att,
            rho: lengths.rho.clone(),
            rho2: lengths.rho2.clone(),
            com: robot.center_of_mass(),
            weight: pt(robot.mass()) * pt(robot.gravity()),
            bmax,
            orient,
            ball: opts.ball,
            max_taut: opts.max_taut,
        }
    }

    pub fn m(&self) -> usize {
        self.anchors.len()
    }

    /// Expressions in the variables `c = x_0..2`, `v = x_3..5` of `b`, chart `chart`.
    pub fn pose_exprs(&self, b: &mut Builder, chart: usize) -> PoseExprs {
        self.pose_exprs_with(b, chart, true)
    }

    /// [`Model::pose_exprs`]; without `wrenches`, the lengths (and the orientation bound)
    /// only: `mom` is empty and `mf` zero (a smaller graph for HC4 on the lengths).
    pub fn pose_exprs_with(&self, b: &mut Builder, chart: usize, wrenches: bool) -> PoseExprs {
        let c = [b.var(0), b.var(1), b.var(2)];
        let v = [b.var(3), b.var(4), b.var(5)];
        let ch = ChartExprs::new(b, chart, v);
        let mut p = vec![];
        let mut mom = vec![];
        let mut len2 = vec![];
        for i in 0..self.m() {
            let rb = ch.rotate(b, &self.att[i].map(pt));
            let e: [Expr; 3] = [0, 1, 2].map(|k| {
                let a = b.cst(self.anchors[i][k]);
                b.sub(c[k], a)
            });
            let pi: [Expr; 3] = [0, 1, 2].map(|k| b.add(e[k], rb[k]));
            let n = b.norm2(&pi);
            let r = b.cst_interval(self.rho2[i]);
            len2.push(b.sub(n, r));
            if wrenches {
                mom.push(b.cross(&rb, &e));
            }
            p.push(pi);
        }
        let zero = b.cst(0.0);
        let mf = if wrenches {
            // (R G) x (0, 0, -w) = (-w (RG)_y, w (RG)_x, 0)
            let rg = ch.rotate(b, &self.com.map(pt));
            let w = b.cst_interval(self.weight);
            let mx = b.mul(w, rg[1]);
            let mx = b.neg(mx);
            let my = b.mul(w, rg[0]);
            [mx, my, zero]
        } else {
            [zero; 3]
        };
        let orient = self.orient.map(|(r0, c)| {
            // trace(R R0^T) = sum_ij M_ij R0_ij / s >= 1 + 2 cos(theta_max)
            let mut terms = vec![];
            for i in 0..3 {
                for j in 0..3 {
                    let k = b.cst_interval(r0[i][j]);
                    terms.push(b.mul(ch.m[i][j], k));
                }
            }
            let s = b.sum(&terms);
            let tr = b.div(s, ch.s);
            let cc = b.cst_interval(c);
            b.sub(cc, tr)
        });
        let ball = self.ball.map(|(o, r)| {
            // |c - o|^2 - r^2 <= 0
            let d: [Expr; 3] = [0, 1, 2].map(|k| {
                let ok = b.cst(o[k]);
                b.sub(c[k], ok)
            });
            let n = b.norm2(&d);
            let r2 = b.cst_interval(pt(r).sqr());
            b.sub(n, r2)
        });
        PoseExprs {
            p,
            mom,
            mf,
            len2,
            bounds: orient.into_iter().chain(ball).collect(),
        }
    }

    /// The bounding box of the positions every cable allows (`|c - a_i| <= rho_i + |B_i|`),
    /// cut by the region if given; `None` when empty.
    pub fn search_box(&self, region: Option<[[f64; 2]; 3]>) -> Option<[Interval; 3]> {
        let mut bx = [Interval::ENTIRE; 3];
        for i in 0..self.m() {
            let bn = (self.att[i]
                .map(pt)
                .iter()
                .map(|x| x.sqr())
                .fold(pt(0.0), |a, b| a + b))
            .sqrt();
            let r = (self.rho[i] + bn).sup();
            for k in 0..3 {
                bx[k] = bx[k].intersection(pt(self.anchors[i][k]) + iv(-r, r));
            }
        }
        if let Some(reg) = region {
            for k in 0..3 {
                bx[k] = bx[k].intersection(iv(reg[k][0], reg[k][1]));
            }
        }
        if bx.iter().any(|x| x.is_empty()) {
            None
        } else {
            Some(bx)
        }
    }

    /// Bisection weights: positions in m, chart coordinates scaled to the displacement of
    /// the farthest attachment (about `2 |B| dv`).
    pub(super) fn weights(&self, n: usize) -> Vec<f64> {
        self.weights_with(n, 2.0)
    }

    /// Bisection weights with the chart coordinates scaled by `f |B|`.
    fn weights_with(&self, n: usize, f: f64) -> Vec<f64> {
        let wv = (f * self.bmax).max(1e-3);
        (0..n)
            .map(|k| if (3..6).contains(&k) { wv } else { 1.0 })
            .collect()
    }
}

/// A box the shared pruning could not exclude, with its candidate taut cables and their
/// wrench enclosures.
struct Leaf {
    b: IBox,
    cand: Vec<usize>,
    cols: Vec<Vec<Interval>>,
    f: Vec<Interval>,
    tmax: Vec<f64>,
    /// When the set test ran ([`sets`]): the taut sets (cable masks) it left, each with
    /// its box contracted by the set's length equalities.
    sets: Option<Vec<(u32, IBox)>>,
}

/// The shared system of a chart: the length inequalities (and the orientation bound).
struct Shared {
    sys: System,
    pe: PoseExprs,
    /// The same inequalities without the wrenches' nodes (for HC4: the same contraction,
    /// a smaller graph).
    lens: System,
}

impl Shared {
    /// The natural enclosure of cable `i`'s wrench column (`vals`: the values over a box).
    fn wrench(&self, i: usize, vals: &[Interval]) -> Vec<Interval> {
        let p = self.pe.p[i].map(|e| vals[e.index()]);
        let m = self.pe.mom[i].map(|e| vals[e.index()]);
        vec![p[0], p[1], p[2], m[0], m[1], m[2]]
    }

    /// The natural enclosure of gravity's wrench `F`.
    fn gravity(&self, model: &Model, vals: &[Interval]) -> Vec<Interval> {
        vec![
            pt(0.0),
            pt(0.0),
            -model.weight,
            vals[self.pe.mf[0].index()],
            vals[self.pe.mf[1].index()],
            pt(0.0),
        ]
    }
}

fn shared_system(model: &Model, chart: usize) -> Shared {
    let system = |wrenches| {
        let mut b = Builder::new(6);
        let pe = model.pose_exprs_with(&mut b, chart, wrenches);
        let mut ineqs = pe.len2.clone();
        ineqs.extend(pe.bounds.iter().copied());
        (b.system(vec![], ineqs), pe)
    };
    let (sys, pe) = system(true);
    Shared {
        sys,
        pe,
        lens: system(false).0,
    }
}

/// Candidates, wrenches and tension bounds on a contracted box; `None` when the box is
/// proven free of equilibria (no candidate, or gravity outside their cone). The box is
/// contracted further by the mean-value forms of the candidates' length inequalities.
fn analyse(
    model: &Model,
    sh: &Shared,
    b: &mut IBox,
    vals: &mut Vec<Interval>,
) -> Option<(Leaf, Forms)> {
    sh.sys.eval_all(&b.0, vals);
    let cand: Vec<usize> = (0..model.m())
        .filter(|&i| vals[sh.pe.len2[i].index()].sup() >= 0.0)
        .collect();
    if cand.is_empty() {
        return None;
    }
    let f = sh.gravity(model, vals);
    let mut cols = vec![];
    let mut rows = vec![];
    for &i in &cand {
        cols.push(sh.wrench(i, vals));
        rows.extend(sh.pe.p[i]);
        rows.extend(sh.pe.mom[i]);
    }
    // First the natural enclosures (cheap); then, on the boxes they leave, the mean-value
    // forms.
    let tmax = tension_bounds(model, &cols);
    if cone_excluded_with(&cols, &f, &tmax, &vertical()) {
        return None;
    }
    let mut f = f;
    let nf = rows.len();
    rows.extend(&sh.pe.mf[..2]);
    rows.extend(cand.iter().map(|&i| sh.pe.len2[i]));
    // Mean-value forms about the midpoint `m` of the box: for `x` in the box,
    // `e(x) = e(m) + grad e(xi) . (x - m)` for some `xi` in the box, `grad e(xi)` in the
    // interval Jacobian; each is intersected with the natural enclosure. `mv` keeps the
    // Jacobian rows and the point values (rows: the candidates' wrenches, 6 each, the
    // moment of gravity, 2, the candidates' length inequalities).
    let mv = mean_value(&sh.sys, b, vals, &rows);
    // A candidate whose length inequality is proven strict on the box is slack there.
    let keep: Vec<usize> = (0..cand.len())
        .filter(|&j| tighten(vals[sh.pe.len2[cand[j]].index()], &mv, nf + 2 + j).sup() >= 0.0)
        .collect();
    if keep.is_empty() {
        return None;
    }
    // Every cable is at most its length: the candidates' inequalities, through their
    // mean-value forms, cut off the parts of the box where one of them is too long (near
    // the boundary of that volume a box shrinks instead of being bisected; the forms, the
    // wrenches' enclosures and the tension bounds stay valid on the smaller box).
    for j in 0..cand.len() {
        if !mv.contract_le0(nf + 2 + j, b) {
            return None;
        }
    }
    let cand: Vec<usize> = keep.iter().map(|&j| cand[j]).collect();
    let cols: Vec<Vec<Interval>> = keep
        .iter()
        .map(|&j| {
            cols[j]
                .iter()
                .enumerate()
                .map(|(k, x)| tighten(*x, &mv, 6 * j + k))
                .collect()
        })
        .collect();
    f[3] = tighten(f[3], &mv, nf);
    f[4] = tighten(f[4], &mv, nf + 1);
    let tmax = tension_bounds(model, &cols);
    let forms = Forms { mv, row: keep, nf };
    if model.max_taut < 6 && cols.len() == 6 && six_positive(&cols, &f) {
        // Only the six candidates together can hold the platform here.
        return None;
    }
    // The cone test of the mean-value forms over the box (cheap), then with each
    // candidate's wrench over the part of the box where its cable is at its length.
    let all: Vec<usize> = (0..cols.len()).collect();
    if forms.exclude(&all, &cols, &f, &tmax) || forms.exclude_at_lengths(model, b, &cols, &f) {
        return None;
    }
    let leaf = Leaf {
        b: b.clone(),
        cand,
        cols,
        f,
        tmax,
        sets: None,
    };
    Some((leaf, forms))
}

/// Whether the six candidates' wrench matrix is proven regular on the box and the unique
/// solution of `W t = F` proven positive (`cols`, `f`: enclosures over the box; the
/// preconditioned interval Gauss elimination encloses the solutions of every matrix in
/// them). Then no proper subset of them holds the platform anywhere in the box: its
/// tensions, padded with zeros, would be a second solution. Every other cable is slack on
/// the box, so the only taut set possible there is the six.
fn six_positive(cols: &[Vec<Interval>], f: &[Interval]) -> bool {
    let a: [[Interval; 6]; 6] = std::array::from_fn(|r| std::array::from_fn(|j| cols[j][r]));
    let b: [Interval; 6] = std::array::from_fn(|r| f[r]);
    match crate::interval::preconditioned_solve(&a, &b) {
        Ok(t) => t.iter().all(|x| x.inf() > 0.0),
        Err(_) => false,
    }
}

/// Vertical balance: `sum_j t_j (-p_jz) = m g`. When every candidate pulls up on the whole
/// box (`-p_jz > 0`), every term is `>= 0`, so `t_i <= m g / inf(-p_iz)` for any taut set
/// of candidates; otherwise no bound (one cable pulling down lets the others pull more).
fn tension_bounds(model: &Model, cols: &[Vec<Interval>]) -> Vec<f64> {
    let all_up = cols.iter().all(|c| c[2].sup() < 0.0);
    cols.iter()
        .map(|c| {
            if all_up {
                (model.weight / -c[2]).sup()
            } else {
                f64::INFINITY
            }
        })
        .collect()
}

/// The Farkas vector of the vertical balance: no cable pulling the platform up (every
/// candidate attachment at or above its anchor) cannot hold it against gravity.
fn vertical() -> [Vec<f64>; 1] {
    [vec![0.0, 0.0, -1.0, 0.0, 0.0, 0.0]]
}

struct Budget {
    start: Instant,
    max_boxes: usize,
    time_limit: Option<Duration>,
    boxes: usize,
}

impl Budget {
    fn exhausted(&self) -> Option<Reason> {
        if self.boxes >= self.max_boxes {
            Some(Reason::BoxLimit)
        } else if self
            .time_limit
            .map(|t| self.start.elapsed() > t)
            .unwrap_or(false)
        {
            Some(Reason::TimeLimit)
        } else {
            None
        }
    }

    fn remaining_time(&self) -> Option<Duration> {
        self.time_limit
            .map(|t| t.saturating_sub(self.start.elapsed()))
    }
}

fn undecided_of(chart: usize, taut: Option<Vec<usize>>, b: &IBox, reason: &str) -> FkUndecided {
    FkUndecided {
        taut,
        merged: vec![],
        chart,
        position: [b.0[0], b.0[1], b.0[2]],
        chart_coordinates: [b.0[3], b.0[4], b.0[5]],
        reason: reason.to_string(),
    }
}

/// Step 1 for one chart.
fn prune(
    model: &Model,
    sh: &Shared,
    chart: usize,
    sbox: &[Interval; 3],
    opts: &FkOptions,
    budget: &mut Budget,
    undecided: &mut Vec<FkUndecided>,
) -> (Vec<Leaf>, usize) {
    let root = IBox(vec![
        sbox[0],
        sbox[1],
        sbox[2],
        iv(-1.0, 1.0),
        iv(-1.0, 1.0),
        iv(-1.0, 1.0),
    ]);
    let w = model.weights(6);
    let widest = |b: &IBox| {
        (0..6)
            .map(|k| (k, b.0[k].wid() * w[k]))
            .max_by(|x, y| x.1.total_cmp(&y.1))
            .unwrap()
    };
    let mut ctc = Fixpoint::new(Hc4::new(&sh.lens));
    let mut systems = sets::SetSystems::new(chart);
    let mut vals = vec![];
    let mut leaves = vec![];
    let mut boxes = 0;
    let paving = pave(root, |mut b, _| {
        if let Some(r) = budget.exhausted() {
            undecided.push(undecided_of(chart, None, &b, &r.describe()));
            return Visit::Stop(r);
        }
        budget.boxes += 1;
        boxes += 1;
        if ctc.contract(&mut b) == Outcome::Empty || b.is_empty() {
            return Visit::Done;
        }
        let Some((mut leaf, forms)) = analyse(model, sh, &mut b, &mut vals) else {
            return Visit::Done;
        };
        let (k, wk) = widest(&b);
        if wk <= opts.leaf_width && leaf.cand.len() == 6 && six_positive(&leaf.cols, &leaf.f) {
            // Only the six candidates together can hold the platform here (with `max_taut`
            // below 6 `analyse` has dropped the box).
            let full = leaf.cand.iter().map(|&i| 1u32 << i).sum();
            leaf.sets = Some(vec![(full, leaf.b.clone())]);
            leaves.push(leaf);
            return Visit::Done;
        }
        if opts.set_width.is_some_and(|sw| wk <= sw) {
            // The sets the set test leaves go to the per-set solver, each on its own box.
            let Some(left) = sets::set_test(model, sh, &mut systems, &leaf, &forms) else {
                return Visit::Done;
            };
            leaf.b = left[1..]
                .iter()
                .fold(left[0].1.clone(), |h, s| h.hull(&s.1));
            leaf.sets = Some(left);
            leaves.push(leaf);
            return Visit::Done;
        }
        if wk <= opts.leaf_width {
            leaves.push(leaf);
            return Visit::Done;
        }
        // Split where the box's functions vary most (not merely its widest side): on wide
        // rotation boxes the two differ (docs/performance/fk.md, `fk8`).
        let k = forms
            .mv
            .smear_split(&b, &w, SMEAR_MIN_FRACTION * wk)
            .unwrap_or(k);
        // cut off the midpoint (as the solver does), so that a zero at a round point is
        // not on the corner of many leaves
        let x = b.0[k];
        let m = x.inf() + 0.4531 * (x.sup() - x.inf());
        let (mut l, mut r) = (b.clone(), b.clone());
        l.0[k] = iv(x.inf(), m);
        r.0[k] = iv(m, x.sup());
        Visit::Split(l, r)
    });
    if let Some(r) = paving.stopped {
        undecided.extend(
            paving
                .waiting
                .iter()
                .map(|b| undecided_of(chart, None, b, &r.describe())),
        );
    }
    (leaves, boxes)
}

/// The system of a taut set with the handles of its wrench columns and of the moment of
/// gravity (for [`TensionContractor`]).
pub(super) struct TautSystem {
    pub sys: System,
    /// Per taut cable, `(p_i, (R B_i) x (c - a_i))`.
    cols: Vec<[Expr; 6]>,
    mf: [Expr; 3],
    weight: Interval,
}

/// The system of taut set `kept` (cable indices from 0) in chart `chart`; variables
/// `(c, v, t)`.
pub(super) fn taut_system(model: &Model, chart: usize, kept: &[usize]) -> TautSystem {
    let n = 6 + kept.len();
    let mut b = Builder::new(n);
    let pe = model.pose_exprs(&mut b, chart);
    let t: Vec<Expr> = (6..n).map(|i| b.var(i)).collect();
    let mut eqs: Vec<Expr> = kept.iter().map(|&i| pe.len2[i]).collect();
    let f = [b.cst(0.0), b.cst(0.0), b.cst_interval(-model.weight)];
    // Forces, then moments: sum_i t_i row_i[k] = rhs[k].
    for (rows, rhs) in [(&pe.p, f), (&pe.mom, pe.mf)] {
        eqs.extend(balance_exprs(&mut b, kept, &t, rows, rhs));
    }
    let mut ineqs: Vec<Expr> = (0..model.m())
        .filter(|i| !kept.contains(i))
        .map(|i| pe.len2[i])
        .collect();
    ineqs.extend(pe.bounds);
    let cols = kept
        .iter()
        .map(|&i| {
            let (p, m) = (pe.p[i], pe.mom[i]);
            [p[0], p[1], p[2], m[0], m[1], m[2]]
        })
        .collect();
    TautSystem {
        sys: b.system(eqs, ineqs),
        cols,
        mf: pe.mf,
        weight: model.weight,
    }
}

/// Same zero, proven: `a`'s enclosure mapped into `b`'s chart lies in `b`'s uniqueness box.
fn maps_into(a_chart: usize, a: &IBox, b_chart: usize, b: &IBox) -> bool {
    let q = chart_quaternion(a_chart, [a.0[3], a.0[4], a.0[5]], pt(1.0));
    let qb = q[b_chart];
    if qb.contains(0.0) {
        return false;
    }
    let others: Vec<Interval> = (0..4)
        .filter(|&l| l != b_chart)
        .map(|l| q[l] / qb)
        .collect();
    let mut m = a.clone();
    m.0[3..6].copy_from_slice(&others);
    m.dim() == b.dim() && m.0.iter().zip(&b.0).all(|(x, y)| x.subset(*y))
}

/// A zero of a chart's system: the chart, the enclosure `K` and the box `X` where it is unique.
type Zero<'a> = (usize, &'a IBox, &'a IBox);

fn same_zero((a_chart, a_k, a_x): Zero<'_>, (b_chart, b_k, b_x): Zero<'_>) -> bool {
    if a_chart == b_chart {
        return a_k.0.iter().zip(&b_x.0).all(|(x, y)| x.subset(*y))
            || b_k.0.iter().zip(&a_x.0).all(|(x, y)| x.subset(*y));
    }
    maps_into(a_chart, a_k, b_chart, b_x) || maps_into(b_chart, b_k, a_chart, a_x)
}

fn mask_cables(mask: u32) -> Vec<usize> {
    (0..32).filter(|i| mask & (1 << i) != 0).collect()
}

/// The whole-robot search.
pub(super) fn search(robot: &Robot, lengths: &Lengths, opts: &FkOptions) -> FkResult {
    let model = Model::new(robot, lengths, opts);
    let mut budget = Budget {
        start: Instant::now(),
        max_boxes: opts.max_boxes,
        time_limit: opts.time_limit,
        boxes: 0,
    };
    let mut res = FkResult {
        lengths: lengths.mids(),
        search_box: [Interval::EMPTY; 3],
        equilibria: vec![],
        undecided: vec![],
        complete: true,
        boxes: 0,
        prune_boxes: 0,
        leaves: 0,
        set_runs: 0,
        seconds: 0.0,
    };
    let Some(sbox) = model.search_box(opts.region) else {
        res.seconds = budget.start.elapsed().as_secs_f64();
        return res;
    };
    res.search_box = sbox;
    let weights = model.weights(6);
    // Proven zeros whose sign conditions are undecidable (a tension at 0 or a slack cable at
    // its length, to the precision of the arithmetic): merged below.
    let mut zeros: Vec<FkUndecided> = vec![];
    for chart in 0..4 {
        let sh = shared_system(&model, chart);
        let (leaves, nb) = prune(
            &model,
            &sh,
            chart,
            &sbox,
            opts,
            &mut budget,
            &mut res.undecided,
        );
        res.prune_boxes += nb;
        res.leaves += leaves.len();
        // Cells per taut set.
        let mut cells: BTreeMap<u32, Vec<IBox>> = BTreeMap::new();
        let mut leaf_of: BTreeMap<u32, Vec<usize>> = BTreeMap::new();
        for (li, leaf) in leaves.iter().enumerate() {
            let c = leaf.cand.len();
            for sub in 1u32..(1 << c) {
                if sub.count_ones() as usize > opts.max_taut {
                    continue;
                }
                let idx: Vec<usize> = (0..c).filter(|j| sub & (1 << j) != 0).collect();
                let cols: Vec<Vec<Interval>> = idx.iter().map(|&j| leaf.cols[j].clone()).collect();
                // The vertical balance of this set alone (its cables may all pull up where
                // some other candidate does not): the smaller bound of the two.
                let tm = sets::set_tensions(&model, &cols, idx.iter().map(|&j| leaf.tmax[j]));
                if cone_excluded_with(&cols, &leaf.f, &tm, &vertical()) {
                    continue;
                }
                let mask: u32 = idx.iter().map(|&j| 1u32 << leaf.cand[j]).sum();
                // The set test's box of this set, when it ran (the sets it excluded have none).
                let base = match &leaf.sets {
                    None => &leaf.b,
                    Some(left) => match left.iter().find(|s| s.0 == mask) {
                        Some(s) => &s.1,
                        None => continue,
                    },
                };
                let mut cell = base.clone();
                for &t in &tm {
                    cell.0.push(iv(0.0, tm_or(t)));
                }
                cells.entry(mask).or_default().push(cell);
                leaf_of.entry(mask).or_default().push(li);
            }
        }
        // Leaves reported undecided for want of budget (each once, for every taut set).
        let mut reported = vec![false; leaves.len()];
        for (mask, cs) in cells {
            if let Some(r) = budget.exhausted() {
                for &li in &leaf_of[&mask] {
                    if !reported[li] {
                        reported[li] = true;
                        res.undecided
                            .push(undecided_of(chart, None, &leaves[li].b, &r.describe()));
                    }
                }
                continue;
            }
            let kept = mask_cables(mask);
            let taut: Vec<usize> = kept.iter().map(|i| i + 1).collect();
            let ts = taut_system(&model, chart, &kept);
            let sys = &ts.sys;
            let mut domain = IBox(vec![
                sbox[0],
                sbox[1],
                sbox[2],
                iv(-CHART_MARGIN, CHART_MARGIN),
                iv(-CHART_MARGIN, CHART_MARGIN),
                iv(-CHART_MARGIN, CHART_MARGIN),
            ]);
            // t in [0, T]: T the largest bound of the cells (finite, so that the solver's
            // minimum widths are finite); zeros with a larger t are outside every cell.
            for j in 0..kept.len() {
                let hi = cs.iter().map(|c| c.0[6 + j].sup()).fold(0.0, f64::max);
                domain.0.push(iv(0.0, hi));
            }
            res.set_runs += 1;
            let r = run_solver(sys, Some(&ts), domain, cs, &weights, &budget);
            budget.boxes += r.boxes;
            for u in &r.undecided {
                let zero = matches!(u.reason, Reason::DomainBoundary | Reason::Inequality { .. });
                let und = undecided_of(chart, Some(taut.clone()), &u.cell, &u.reason.describe());
                if zero {
                    zeros.push(und);
                } else {
                    res.undecided.push(und);
                }
            }
            for s in &r.solutions {
                let dup = res.equilibria.iter().any(|e| {
                    e.taut == taut
                        && same_zero(
                            (e.chart, &e.enclosure, &e.uniqueness),
                            (chart, &s.enclosure, &s.uniqueness),
                        )
                });
                if dup {
                    continue;
                }
                res.equilibria.push(equilibrium(
                    &model,
                    chart,
                    &kept,
                    &s.enclosure,
                    &s.uniqueness,
                ));
            }
        }
    }
    res.equilibria.sort_by(|a, b| {
        (a.taut.len(), &a.taut, a.position[2].mid())
            .partial_cmp(&(b.taut.len(), &b.taut, b.position[2].mid()))
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    res.equilibria.reverse();
    res.undecided.extend(merge_zeros(zeros));
    res.complete = res.undecided.is_empty();
    res.boxes = budget.boxes;
    res.seconds = budget.start.elapsed().as_secs_f64();
    res
}

/// An equilibrium with a tension exactly 0 solves the system of `S` (tension 0 on the
/// boundary of its domain) and that of `S` without the cable (its slack inequality at 0):
/// both are undecided at the same pose. Proven zeros whose poses (rotation matrix and
/// position enclosures, widened by 1e-7) meet are reported once, naming every taut set.
fn merge_zeros(zeros: Vec<FkUndecided>) -> Vec<FkUndecided> {
    let pose = |u: &FkUndecided| -> Vec<Interval> {
        let r = chart_rotation(u.chart, u.chart_coordinates);
        let mut v: Vec<Interval> = u.position.to_vec();
        v.extend(r.iter().flatten().copied());
        v.iter().map(|x| *x + iv(-1e-7, 1e-7)).collect()
    };
    let mut groups: Vec<(Vec<Interval>, FkUndecided, Vec<Vec<usize>>)> = vec![];
    for u in zeros {
        let p = pose(&u);
        let t = u.taut.clone().unwrap_or_default();
        match groups.iter_mut().find(|(q, _, _)| {
            q.iter()
                .zip(&p)
                .all(|(a, b)| !a.intersection(*b).is_empty())
        }) {
            Some((_, _, sets)) => {
                if !sets.contains(&t) {
                    sets.push(t);
                }
            }
            None => groups.push((p, u, vec![t])),
        }
    }
    groups
        .into_iter()
        .map(|(_, mut u, sets)| {
            if sets.len() > 1 {
                let names: Vec<String> = sets.iter().map(|s| format!("{s:?}")).collect();
                u.merged = sets
                    .iter()
                    .filter(|s| Some(*s) != u.taut.as_ref())
                    .cloned()
                    .collect();
                u.reason = format!(
                    "one equilibrium with a tension at 0 or a slack cable exactly at its length \
                     (to the precision of the arithmetic), the proven zero of the taut sets {}: \
                     the signs are not decidable",
                    names.join(" and ")
                );
            }
            u
        })
        .collect()
}

fn tm_or(t: f64) -> f64 {
    if t.is_finite() {
        t
    } else {
        f64::MAX
    }
}

/// The reported equilibrium of a proven zero.
fn equilibrium(model: &Model, chart: usize, kept: &[usize], k: &IBox, x: &IBox) -> Equilibrium {
    let v = [k.0[3], k.0[4], k.0[5]];
    let rot = chart_rotation(chart, v);
    let c = [k.0[0], k.0[1], k.0[2]];
    let cable_lengths = (0..model.m())
        .map(|i| {
            let rb = crate::solve::so3::rotate(&rot, &model.att[i].map(pt));
            let p: Vec<Interval> = (0..3)
                .map(|j| c[j] + rb[j] - pt(model.anchors[i][j]))
                .collect();
            (p[0].sqr() + p[1].sqr() + p[2].sqr()).sqrt()
        })
        .collect();
    let tensions = kept
        .iter()
        .enumerate()
        .map(|(j, &i)| k.0[6 + j] * model.rho[i])
        .collect();
    let (st, why) = stability(model, chart, kept, k);
    Equilibrium {
        taut: kept.iter().map(|i| i + 1).collect(),
        position: c,
        rotation: rot,
        rpy_deg: rpy_deg(&rot),
        tensions,
        cable_lengths,
        stability: st,
        stability_reason: why,
        chart,
        enclosure: k.clone(),
        uniqueness: x.clone(),
    }
}

/// A certified solution of the geometric forward kinematics.
#[derive(Debug, Clone)]
pub struct GeometricSolution {
    pub position: [Interval; 3],
    pub rotation: [[Interval; 3]; 3],
    pub rpy_deg: [Interval; 3],
    pub chart: usize,
    pub enclosure: IBox,
    pub uniqueness: IBox,
}

/// The answer of the geometric variant.
#[derive(Debug, Clone)]
pub struct GeometricResult {
    pub lengths: Vec<f64>,
    pub solutions: Vec<GeometricSolution>,
    pub undecided: Vec<FkUndecided>,
    pub complete: bool,
    pub boxes: usize,
    pub seconds: f64,
}

/// The forward kinematics of a 6-leg Gough–Stewart platform (SPEC section 8, geometric
/// variant): every pose with `|c + R B_i - a_i| = rho_i` for the 6 legs, `c` in `region`,
/// any orientation. Statics and slackness play no part. At most 40 solutions exist.
pub fn fk_geometric(
    robot: &Robot,
    lengths: &[f64],
    region: [[f64; 2]; 3],
    opts: &FkOptions,
) -> Result<GeometricResult> {
    if robot.num_cables() != 6 {
        return Err(Error::argument(
            "geometric",
            format!(
                "the geometric forward kinematics is for 6 legs, the robot has {} cables",
                robot.num_cables()
            ),
        ));
    }
    super::check_lengths(robot, lengths, "lengths")?;
    let o = FkOptions {
        region: Some(region),
        ..opts.clone()
    };
    super::check_options(&o)?;
    let model = Model::new(robot, &Lengths::points(lengths), &o);
    let start = Instant::now();
    let budget = Budget {
        start,
        max_boxes: o.max_boxes,
        time_limit: o.time_limit,
        boxes: 0,
    };
    let mut budget = budget;
    let sbox = [0, 1, 2].map(|k| iv(region[k][0], region[k][1]));
    // Rotation coordinates split first while wide (weight 8 |B| instead of the 2 |B| of
    // their displacement): about 4x fewer boxes on random hexapods (docs/performance/fk.md).
    let weights = model.weights_with(6, GEOMETRIC_ROTATION_WEIGHT);
    let mut out = GeometricResult {
        lengths: lengths.to_vec(),
        solutions: vec![],
        undecided: vec![],
        complete: true,
        boxes: 0,
        seconds: 0.0,
    };
    for chart in 0..4 {
        let mut b = Builder::new(6);
        let pe = model.pose_exprs(&mut b, chart);
        let sys = b.system(pe.len2.clone(), pe.bounds);
        let mut domain = IBox(sbox.to_vec());
        domain.0.extend([iv(-CHART_MARGIN, CHART_MARGIN); 3]);
        let mut cell = IBox(sbox.to_vec());
        cell.0.extend([iv(-1.0, 1.0); 3]);
        if budget.exhausted().is_some() {
            let r = budget.exhausted().unwrap();
            out.undecided
                .push(undecided_of(chart, None, &cell, &r.describe()));
            continue;
        }
        let r = run_solver(&sys, None, domain, vec![cell], &weights, &budget);
        budget.boxes += r.boxes;
        for u in &r.undecided {
            out.undecided
                .push(undecided_of(chart, None, &u.cell, &u.reason.describe()));
        }
        for s in &r.solutions {
            if out.solutions.iter().any(|e| {
                same_zero(
                    (e.chart, &e.enclosure, &e.uniqueness),
                    (chart, &s.enclosure, &s.uniqueness),
                )
            }) {
                continue;
            }
            let rot = chart_rotation(
                chart,
                [s.enclosure.0[3], s.enclosure.0[4], s.enclosure.0[5]],
            );
            out.solutions.push(GeometricSolution {
                position: [s.enclosure.0[0], s.enclosure.0[1], s.enclosure.0[2]],
                rotation: rot,
                rpy_deg: rpy_deg(&rot),
                chart,
                enclosure: s.enclosure.clone(),
                uniqueness: s.uniqueness.clone(),
            });
        }
    }
    out.complete = out.undecided.is_empty();
    out.boxes = budget.boxes;
    out.seconds = start.elapsed().as_secs_f64();
    Ok(out)
}
