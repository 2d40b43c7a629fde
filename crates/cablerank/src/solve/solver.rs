//! A certified branch-and-prune solver for square systems `f(x) = 0` with side
//! inequalities `g(x) <= 0` over a box (after ibex's `Solver`): a contractor narrows each
//! cell, the Krawczyk test proves existence and uniqueness of a zero, a bisector splits
//! what is left, a buffer holds the cells. It knows nothing of robots.
//!
//! What is proven (per cell of the initial box, all of which are accounted for):
//! - [`Step::NoSolution`]: the contractor emptied the cell, or the cell lies inside the
//!   uniqueness box of an already found zero (so it holds no other zero);
//! - [`Solution`]: a box `X` in which the equations have exactly one zero, located in the
//!   box `K ⊂ int X` (Krawczyk: `K(X) ⊂ int X`); `K` lies in the domain (the initial box)
//!   and every inequality is proven `<= 0` on `K`. A zero of the equations in `X` that is
//!   proven to violate an inequality or to lie outside the domain is not a solution and is
//!   not reported (its `X` then excludes the cells inside it);
//! - [`Undecided`]: the cell could not be decided, with the reason.
//!
//! Floating point only guides: the Newton iteration that proposes where a zero is, the
//! preconditioner of the Krawczyk operator and the choice of the bisected variable.
//! May depend on: `interval`, `solve::{expr, hc4, krawczyk}`.

use super::expr::System;
use super::hc4::{Contractor, Outcome};
use super::krawczyk::krawczyk_operator;
use crate::interval::{float_inverse, iv, pt, IBox, Interval};
use std::time::{Duration, Instant};

/// Why a cell is left undecided.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reason {
    /// Narrower than the minimum width in every component, and not decided.
    TooSmall,
    /// A zero of the equations is proven in a tiny box, but the sign of inequality
    /// `index` on it cannot be decided (the zero lies on `g_index = 0`, to the precision
    /// of the arithmetic).
    Inequality { index: usize },
    /// A zero is proven in a tiny box that straddles the boundary of the domain.
    DomainBoundary,
    /// Some component is unbounded after contraction (the cell cannot be bisected).
    Unbounded,
    /// The box budget ran out before the cell was processed.
    BoxLimit,
    /// The time limit was reached before the cell was processed.
    TimeLimit,
}

impl Reason {
    /// A short text for people.
    pub fn describe(&self) -> String {
        match self {
            Reason::TooSmall => "box too small to split, not decided".into(),
            Reason::Inequality { index } => {
                format!("a zero is proven but inequality {index} is not decidable at it")
            }
            Reason::DomainBoundary => "a zero is proven on the boundary of the domain".into(),
            Reason::Unbounded => "a component is unbounded".into(),
            Reason::BoxLimit => "box budget exhausted".into(),
            Reason::TimeLimit => "time limit reached".into(),
        }
    }
}

/// A proven solution: exactly one zero of the equations in `uniqueness`, located in
/// `enclosure` (`enclosure ⊂ int uniqueness`), inside the domain, satisfying every
/// inequality.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    pub enclosure: IBox,
    pub uniqueness: IBox,
}

/// A cell left undecided.
#[derive(Debug, Clone, PartialEq)]
pub struct Undecided {
    pub cell: IBox,
    pub reason: Reason,
}

/// How a run ended (ibex: success / infeasible / not all validated / time out / cell
/// overflow; here the first two are `Complete` with or without solutions).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolveStatus {
    /// Every cell was decided: the solutions listed are all the solutions in the domain.
    Complete,
    /// Every cell was processed but some are undecided (listed, with reasons).
    Unresolved,
    /// The box budget ran out; the remaining cells are listed as undecided.
    BoxLimit,
    /// The time limit was reached; the remaining cells are listed as undecided.
    TimeLimit,
}

impl SolveStatus {
    pub fn as_str(&self) -> &'static str {
        match self {
            SolveStatus::Complete => "complete",
            SolveStatus::Unresolved => "unresolved",
            SolveStatus::BoxLimit => "box_limit",
            SolveStatus::TimeLimit => "time_limit",
        }
    }
}

/// The result of a run.
#[derive(Debug, Clone)]
pub struct SolveResult {
    pub solutions: Vec<Solution>,
    pub undecided: Vec<Undecided>,
    pub status: SolveStatus,
    /// Cells processed.
    pub boxes: usize,
    /// Cells proven to hold no solution.
    pub excluded: usize,
    /// Zeros of the equations proven, but proven infeasible (an inequality violated, or
    /// outside the domain).
    pub infeasible_zeros: usize,
}

impl SolveResult {
    /// No solution, proven (complete run, nothing found).
    pub fn proves_no_solution(&self) -> bool {
        self.status == SolveStatus::Complete && self.solutions.is_empty()
    }
}

/// What processing one cell gave (ibex: the cell's status).
#[derive(Debug, Clone)]
pub enum Step {
    /// Proven: no solution in the cell.
    NoSolution,
    /// A new solution was proven (its zone is recorded); the parts of the cell outside its
    /// uniqueness box remain to be processed.
    Solution(Solution, Vec<IBox>),
    /// A zero was proven in the cell but is infeasible or undecidable; the parts of the
    /// cell outside its uniqueness box remain. The undecided part, if any, is given.
    Zero(Option<Undecided>, Vec<IBox>),
    /// Not decided and not split.
    Undecided(Undecided),
    /// Bisected (or otherwise split): the parts cover the feasible points of the cell.
    Split(Vec<IBox>),
}

/// Chooses the variable to bisect.
pub trait Bisector {
    /// The variable to split, or `None` when no component may be split (all narrower
    /// than `min_width`).
    fn choose(&mut self, b: &IBox, min_width: &[f64]) -> Option<usize>;
}

/// The widest component relative to a scale (round-robin free).
pub struct LargestFirst {
    pub scale: Vec<f64>,
}

impl Bisector for LargestFirst {
    fn choose(&mut self, b: &IBox, min_width: &[f64]) -> Option<usize> {
        let mut best = None;
        let mut bw = 0.0;
        for (k, x) in b.0.iter().enumerate() {
            let w = x.wid();
            if w > min_width[k] {
                let s = w / self.scale[k];
                if s > bw || best.is_none() {
                    bw = s;
                    best = Some(k);
                }
            }
        }
        best
    }
}

/// The smear heuristic (ibex `SmearMax`): split the variable with the largest
/// `max_i |d f_i / d x_k| * wid(x_k)` over the equations and the inequalities not proven
/// satisfied on the cell, from the interval Jacobian on the cell.
///
/// With `relative`, each row's impacts are divided by the row's total impact first (ibex
/// `SmearMaxRelative`), so that equations of different scales weigh alike.
pub struct Smear<'a> {
    sys: &'a System,
    vals: Vec<Interval>,
    pub relative: bool,
}

impl<'a> Smear<'a> {
    pub fn new(sys: &'a System) -> Self {
        Smear {
            sys,
            vals: Vec::new(),
            relative: false,
        }
    }

    pub fn relative(sys: &'a System) -> Self {
        Smear {
            sys,
            vals: Vec::new(),
            relative: true,
        }
    }
}

impl Bisector for Smear<'_> {
    fn choose(&mut self, b: &IBox, min_width: &[f64]) -> Option<usize> {
        self.sys.eval_all(&b.0, &mut self.vals);
        let mut rows: Vec<_> = self.sys.equations().to_vec();
        for e in self.sys.inequalities() {
            if !(self.vals[e.index()].sup() <= 0.0) {
                rows.push(*e);
            }
        }
        let jac = self.sys.jacobian_with(&self.vals, &rows);
        let n = b.dim();
        let mut score = vec![0.0f64; n];
        for row in &jac {
            let total: f64 = if self.relative {
                (0..n).map(|k| row[k].mag() * b.0[k].wid()).sum()
            } else {
                1.0
            };
            let total = if total > 0.0 { total } else { 1.0 };
            for k in 0..n {
                let s = row[k].mag() * b.0[k].wid() / total;
                if s > score[k] || s.is_nan() {
                    score[k] = if s.is_nan() { f64::INFINITY } else { s };
                }
            }
        }
        let mut best = None;
        let mut bs = -1.0;
        for k in 0..n {
            if b.0[k].wid() > min_width[k] && score[k] > bs {
                bs = score[k];
                best = Some(k);
            }
        }
        if bs == 0.0 {
            // Nothing depends on the splittable variables here: split the widest.
            return LargestFirst {
                scale: min_width.iter().map(|w| w.max(f64::MIN_POSITIVE)).collect(),
            }
            .choose(b, min_width);
        }
        best
    }
}

options! {
    /// Options of a run.
    #[derive(Debug, Clone)]
    pub struct SolverOptions {
        /// Cells to process at most.
        pub max_boxes: usize = 1_000_000,
        /// Wall-clock limit.
        pub time_limit: Option<Duration> = None,
        /// A component is not split below this width, relative to the width of the
        /// initial domain's component (after the first contraction).
        pub min_width_rel: f64 = 1e-10,
        /// Bisection point, as a fraction of the width (ibex uses 0.45: not the midpoint, so
        /// that a symmetric zero does not lie on the cut).
        pub ratio: f64 = 0.4531,
    }
}

/// A recorded zero: its uniqueness box (every cell inside it is decided).
#[derive(Debug, Clone)]
struct Zone {
    x: IBox,
    k: IBox,
}

/// The solver: a system, a contractor, a bisector.
pub struct Solver<'a> {
    sys: &'a System,
    ctc: Box<dyn Contractor + 'a>,
    bisector: Box<dyn Bisector + 'a>,
    pub opts: SolverOptions,
    domain: IBox,
    min_width: Vec<f64>,
    zones: Vec<Zone>,
    vals: Vec<Interval>,
    fvals: Vec<f64>,
}

impl<'a> Solver<'a> {
    /// A solver for `sys` with contractor `ctc` and the smear bisector.
    pub fn new(sys: &'a System, ctc: Box<dyn Contractor + 'a>, opts: SolverOptions) -> Self {
        Solver {
            sys,
            ctc,
            bisector: Box::new(Smear::new(sys)),
            opts,
            domain: IBox(vec![]),
            min_width: vec![],
            zones: vec![],
            vals: vec![],
            fvals: vec![],
        }
    }

    pub fn with_bisector(mut self, b: Box<dyn Bisector + 'a>) -> Self {
        self.bisector = b;
        self
    }

    /// Every solution in `domain`.
    pub fn solve(&mut self, domain: IBox) -> SolveResult {
        self.solve_cells(domain.clone(), vec![domain])
    }

    /// Every solution in `domain`, the search starting from `cells` (which must cover the
    /// part of `domain` where solutions may be; each inside `domain`).
    pub fn solve_cells(&mut self, domain: IBox, cells: Vec<IBox>) -> SolveResult {
        let start = Instant::now();
        self.set_domain(domain);
        let mut stack: Vec<IBox> = cells;
        let mut res = SolveResult {
            solutions: vec![],
            undecided: vec![],
            status: SolveStatus::Complete,
            boxes: 0,
            excluded: 0,
            infeasible_zeros: 0,
        };
        while let Some(b) = stack.pop() {
            if res.boxes >= self.opts.max_boxes
                || self
                    .opts
                    .time_limit
                    .map(|t| start.elapsed() > t)
                    .unwrap_or(false)
            {
                let (status, reason) = if res.boxes >= self.opts.max_boxes {
                    (SolveStatus::BoxLimit, Reason::BoxLimit)
                } else {
                    (SolveStatus::TimeLimit, Reason::TimeLimit)
                };
                res.status = status;
                res.undecided.push(Undecided { cell: b, reason });
                res.undecided
                    .extend(stack.drain(..).map(|cell| Undecided { cell, reason }));
                break;
            }
            res.boxes += 1;
            match self.process(b) {
                Step::NoSolution => res.excluded += 1,
                Step::Solution(s, rest) => {
                    res.solutions.push(s);
                    stack.extend(rest);
                }
                Step::Zero(u, rest) => {
                    match u {
                        Some(u) => res.undecided.push(u),
                        None => res.infeasible_zeros += 1,
                    }
                    stack.extend(rest);
                }
                Step::Undecided(u) => res.undecided.push(u),
                Step::Split(parts) => {
                    // depth first: the second part is processed next
                    stack.extend(parts.into_iter().rev());
                }
            }
        }
        if res.status == SolveStatus::Complete && !res.undecided.is_empty() {
            res.status = SolveStatus::Unresolved;
        }
        res
    }

    /// Fix the domain (for the boundary checks and the minimum widths) and forget the
    /// zeros found so far. Called by [`Solver::solve_cells`]; call it before driving
    /// [`Solver::process`] yourself.
    pub fn set_domain(&mut self, domain: IBox) {
        self.min_width = domain
            .0
            .iter()
            .map(|x| {
                let w = x.wid();
                if w.is_finite() && w > 0.0 {
                    w * self.opts.min_width_rel
                } else {
                    self.opts.min_width_rel * x.mag().max(1.0)
                }
            })
            .collect();
        self.domain = domain;
        self.zones.clear();
    }

    fn in_zone(&self, b: &IBox) -> bool {
        self.zones
            .iter()
            .any(|z| b.0.iter().zip(&z.x.0).all(|(a, x)| a.subset(*x)))
    }

    /// Process one cell: contract, look for a zero and prove it, or split.
    pub fn process(&mut self, mut b: IBox) -> Step {
        if self.in_zone(&b) {
            return Step::NoSolution;
        }
        if self.ctc.contract(&mut b) == Outcome::Empty || b.is_empty() {
            return Step::NoSolution;
        }
        if self.in_zone(&b) {
            return Step::NoSolution;
        }
        if b.0.iter().any(|x| !x.wid().is_finite()) {
            return Step::Undecided(Undecided {
                cell: b,
                reason: Reason::Unbounded,
            });
        }
        if self.sys.is_square() {
            if let Some((k, x)) = self.prove_zero(&b) {
                let mut rest = difference(&b, &x);
                if rest.len() == 1 && rest[0] == b {
                    // The zero's uniqueness box misses the cell's interior: record it (it
                    // decides other cells) and go on with the halves of the cell.
                    match self.split(&b) {
                        Some(parts) => rest = parts,
                        None => {
                            let _ = self.record_zero(k, x, vec![]);
                            return Step::Undecided(Undecided {
                                cell: b,
                                reason: Reason::TooSmall,
                            });
                        }
                    }
                }
                return self.record_zero(k, x, rest);
            }
        }
        match self.split(&b) {
            None => Step::Undecided(Undecided {
                cell: b,
                reason: Reason::TooSmall,
            }),
            Some(parts) => Step::Split(parts),
        }
    }

    /// The two parts of the cell cut by the bisector, or `None` when it cannot be split.
    fn split(&mut self, b: &IBox) -> Option<Vec<IBox>> {
        let v = self.bisector.choose(b, &self.min_width)?;
        let x = b.0[v];
        let m = x.inf() + self.opts.ratio * (x.sup() - x.inf());
        let m = if m > x.inf() && m < x.sup() {
            m
        } else {
            x.mid()
        };
        if !(m > x.inf() && m < x.sup()) {
            return None;
        }
        let mut l = b.clone();
        let mut r = b.clone();
        l.0[v] = iv(x.inf(), m);
        r.0[v] = iv(m, x.sup());
        Some(vec![l, r])
    }

    /// A zero proven unique in `x`, located in `k`: classify it, record its zone, and go
    /// on with `rest` (the parts of the cell outside `x`, or its halves).
    fn record_zero(&mut self, mut k: IBox, x: IBox, rest: Vec<IBox>) -> Step {
        // Same zero as a recorded one? (its enclosure lies in the other's uniqueness box, or
        // the other way round: then the two zeros coincide.)
        let known = self.zones.iter().any(|z| {
            k.0.iter().zip(&z.x.0).all(|(a, c)| a.subset(*c))
                || z.k.0.iter().zip(&x.0).all(|(a, c)| a.subset(*c))
        });
        let verdict = self.classify(&mut k);
        self.zones.push(Zone {
            x: x.clone(),
            k: k.clone(),
        });
        if known {
            return Step::Split(rest);
        }
        match verdict {
            Ok(true) => Step::Solution(
                Solution {
                    enclosure: k,
                    uniqueness: x,
                },
                rest,
            ),
            Ok(false) => Step::Zero(None, rest),
            Err(reason) => Step::Zero(Some(Undecided { cell: k, reason }), rest),
        }
    }

    /// `Ok(true)`: the zero in `k` is a solution (in the domain, every inequality `<= 0`);
    /// `Ok(false)`: proven not; `Err`: undecided. `k` is tightened by Krawczyk iterations
    /// while undecided.
    /// Evaluates every node of the system at the point `y` (degenerate intervals) into
    /// `self.vals`.
    fn eval_at_point(&mut self, y: &[f64]) {
        let yi: Vec<Interval> = y.iter().map(|&t| pt(t)).collect();
        self.sys.eval_all(&yi, &mut self.vals);
    }

    /// Enclosures of the equations at the point `y` (every node's is left in `self.vals`).
    fn equations_at_point(&mut self, y: &[f64]) -> Vec<Interval> {
        self.eval_at_point(y);
        self.sys
            .equations()
            .iter()
            .map(|e| self.vals[e.index()])
            .collect()
    }

    fn classify(&mut self, k: &mut IBox) -> Result<bool, Reason> {
        for round in 0..6 {
            let mut undecided = None;
            // domain
            let mut inside = true;
            for (a, d) in k.0.iter().zip(&self.domain.0) {
                if a.intersection(*d).is_empty() {
                    return Ok(false);
                }
                if !a.subset(*d) {
                    inside = false;
                }
            }
            if !inside {
                undecided = Some(Reason::DomainBoundary);
            }
            let g = self.sys.eval_inequalities(&k.0);
            for (i, v) in g.iter().enumerate() {
                if v.inf() > 0.0 {
                    return Ok(false);
                }
                if !(v.sup() <= 0.0) && undecided.is_none() {
                    undecided = Some(Reason::Inequality { index: i });
                }
            }
            match undecided {
                None => return Ok(true),
                Some(r) if round == 5 => return Err(r),
                Some(_) => {
                    // K(K) ⊂ K contains the zero (it is in K); iterate to tighten.
                    let y = k.mid();
                    let fy = self.equations_at_point(&y);
                    self.sys.eval_all(&k.0, &mut self.vals);
                    let jac = self.sys.jacobian_with(&self.vals, self.sys.equations());
                    match krawczyk_operator(k, &y, &fy, &jac) {
                        Some(nk) => {
                            let cut = k.intersection(&nk);
                            if cut.is_empty() {
                                // cannot happen for a box holding a zero; stay undecided
                                return Err(undecided.unwrap());
                            }
                            if cut == *k {
                                return Err(undecided.unwrap());
                            }
                            *k = cut;
                        }
                        None => return Err(undecided.unwrap()),
                    }
                }
            }
        }
        Err(Reason::TooSmall)
    }

    /// Look for a zero near the cell by floating-point Newton from its midpoint, and prove
    /// it by the Krawczyk test on an inflated box around it ("epsilon inflation", ibex's
    /// `inflating_newton`). Returns `(K, X)` with `K(X) = K ⊂ int X`.
    fn prove_zero(&mut self, b: &IBox) -> Option<(IBox, IBox)> {
        let n = b.dim();
        let mut y = b.mid();
        let scale: Vec<f64> =
            b.0.iter()
                .zip(&self.min_width)
                .map(|(x, m)| x.wid().max(m * 1e3))
                .collect();
        let mut last_step = vec![0.0; n];
        let mut converged = false;
        for _ in 0..12 {
            let f = self.sys.eval_equations_f64(&y, &mut self.fvals);
            self.eval_at_point(&y);
            let jac = self.sys.jacobian_with(&self.vals, self.sys.equations());
            let jm: Vec<Vec<f64>> = jac
                .iter()
                .map(|r| r.iter().map(|a| a.mid()).collect())
                .collect();
            let c = float_inverse(&jm)?;
            let mut small = true;
            for i in 0..n {
                let d: f64 = (0..n).map(|j| c[i][j] * f[j]).sum();
                if !d.is_finite() {
                    return None;
                }
                y[i] -= d;
                last_step[i] = d;
                if d.abs() > 1e-13 * (y[i].abs() + scale[i]) {
                    small = false;
                }
            }
            // The iterate must stay near the cell (otherwise the zero is another cell's).
            for i in 0..n {
                let x = b.0[i];
                let w = x.wid();
                if !(y[i] >= x.inf() - 0.1 * w && y[i] <= x.sup() + 0.1 * w) {
                    return None;
                }
            }
            if small {
                converged = true;
                break;
            }
        }
        if !converged {
            // Rounding noise can keep the last step above the relative threshold for a
            // component whose zero is at 0 in a tiny cell: accept a step that is negligible
            // against the domain (only the Krawczyk test below concludes anything).
            let tiny = (0..n).all(|i| {
                let w = self.domain.0.get(i).map(|x| x.wid()).unwrap_or(1.0);
                let w = if w.is_finite() { w } else { 1.0 };
                last_step[i].abs() <= 1e-10 * (y[i].abs() + w)
            });
            if !tiny {
                return None;
            }
        }
        // Inflation: X = y + [-r, r], r from the last Newton step and a floor.
        let mut r: Vec<f64> = (0..n)
            .map(|i| (10.0 * last_step[i].abs()).max(1e-12 * (y[i].abs() + scale[i])))
            .collect();
        let fy = self.equations_at_point(&y);
        for _ in 0..10 {
            let x = IBox((0..n).map(|i| pt(y[i]) + iv(-r[i], r[i])).collect());
            self.sys.eval_all(&x.0, &mut self.vals);
            let jac = self.sys.jacobian_with(&self.vals, self.sys.equations());
            let k = krawczyk_operator(&x, &y, &fy, &jac)?;
            if k.is_empty() {
                return None;
            }
            if k.interior_of(&x) {
                // Grow the uniqueness box while the test still succeeds (up to the cell's
                // size): the larger it is, the more of the cell it decides, and the fewer
                // thin slices of the cell are left next to it.
                let mut best = (k, x);
                let mut f = 8.0;
                while (0..n).all(|i| f * r[i] <= scale[i]) {
                    let xg = IBox((0..n).map(|i| pt(y[i]) + iv(-f * r[i], f * r[i])).collect());
                    self.sys.eval_all(&xg.0, &mut self.vals);
                    let jac = self.sys.jacobian_with(&self.vals, self.sys.equations());
                    match krawczyk_operator(&xg, &y, &fy, &jac) {
                        Some(kg) if !kg.is_empty() && kg.interior_of(&xg) => {
                            best = (best.0.intersection(&kg), xg)
                        }
                        _ => break,
                    }
                    f *= 8.0;
                }
                return Some(best);
            }
            let mut grew = false;
            for i in 0..n {
                let e = (k.0[i].inf() - y[i]).abs().max((k.0[i].sup() - y[i]).abs());
                if !e.is_finite() {
                    return None;
                }
                let nr = (1.5 * e).max(2.0 * r[i]);
                if nr > r[i] {
                    grew = true;
                }
                r[i] = nr;
            }
            // Beyond the cell's size the Jacobian is no longer nearly constant: give up.
            if !grew || (0..n).any(|i| r[i] > 0.5 * scale[i]) {
                return None;
            }
        }
        None
    }
}

/// `b \ x` as boxes (closed; they may share boundary points with `x`), covering every
/// point of `b` outside `int x`.
pub fn difference(b: &IBox, x: &IBox) -> Vec<IBox> {
    let n = b.dim();
    let mut out = Vec::new();
    let mut rest = b.clone();
    for k in 0..n {
        let (r, c) = (rest.0[k], x.0[k]);
        let inter = r.intersection(c);
        if inter.is_empty() {
            out.push(rest);
            return out;
        }
        if r.inf() < c.inf() {
            let mut lo = rest.clone();
            lo.0[k] = iv(r.inf(), c.inf());
            out.push(lo);
        }
        if r.sup() > c.sup() {
            let mut hi = rest.clone();
            hi.0[k] = iv(c.sup(), r.sup());
            out.push(hi);
        }
        rest.0[k] = inter;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::expr::{Builder, Expr};
    use super::super::hc4::{Fixpoint, Hc4, Newton, Sequence};
    use super::*;

    fn default_ctc<'a>(sys: &'a System, dom: &IBox) -> Box<dyn Contractor + 'a> {
        let ceil = dom.0.iter().map(|x| 0.1 * x.wid()).collect();
        Box::new(Sequence(vec![
            Box::new(Fixpoint::new(Hc4::new(sys))),
            Box::new(Newton::new(sys, ceil)),
        ]))
    }

    fn run(sys: &System, dom: IBox) -> SolveResult {
        let mut s = Solver::new(sys, default_ctc(sys, &dom), SolverOptions::default());
        s.solve(dom)
    }

    /// (x-1)^2 + y^2 = 4, (x+1)^2 + y^2 = 4: (0, ±sqrt 3). Returns the builder, `y` and the
    /// two equations.
    fn circle_equations() -> (Builder, Expr, Expr, Expr) {
        let mut b = Builder::new(2);
        let (x, y) = (b.var(0), b.var(1));
        let one = b.cst(1.0);
        let four = b.cst(4.0);
        let xm = b.sub(x, one);
        let xp = b.add(x, one);
        let y2 = b.sqr(y);
        let a = b.sqr(xm);
        let a = b.add(a, y2);
        let e1 = b.sub(a, four);
        let c = b.sqr(xp);
        let c = b.add(c, y2);
        let e2 = b.sub(c, four);
        (b, y, e1, e2)
    }

    fn circles() -> System {
        let (b, _, e1, e2) = circle_equations();
        b.system(vec![e1, e2], vec![])
    }

    #[test]
    fn two_circles_meet_twice() {
        let sys = circles();
        let r = run(&sys, IBox::new(&[-5.0, -5.0], &[5.0, 5.0]));
        assert_eq!(r.status, SolveStatus::Complete, "{:?}", r.undecided);
        assert_eq!(r.solutions.len(), 2);
        let s3 = 3f64.sqrt();
        for s in &r.solutions {
            assert!(s.enclosure.contains(&[0.0, s3]) || s.enclosure.contains(&[0.0, -s3]));
            assert!(s.enclosure.max_width() < 1e-8);
            assert!(s.enclosure.interior_of(&s.uniqueness));
        }
    }

    #[test]
    fn an_inequality_selects_one_solution() {
        // the same circles with y <= 0 (g = y), and with y <= -2: none.
        let (mut b, y, e1, e2) = circle_equations();
        let two = b.cst(2.0);
        let g2 = b.add(y, two);
        let sys = b.clone().system(vec![e1, e2], vec![y]);
        let r = run(&sys, IBox::new(&[-5.0, -5.0], &[5.0, 5.0]));
        assert_eq!(r.status, SolveStatus::Complete);
        assert_eq!(r.solutions.len(), 1);
        assert!(r.solutions[0].enclosure.contains(&[0.0, -3f64.sqrt()]));
        let sys = b.system(vec![e1, e2], vec![g2]);
        let r = run(&sys, IBox::new(&[-5.0, -5.0], &[5.0, 5.0]));
        assert!(r.proves_no_solution(), "{r:?}");
    }

    /// The variables x, y of `b` (two variables) and x^2 + y^2 - 1.
    fn unit_circle(b: &mut Builder) -> (Expr, Expr, Expr) {
        let (x, y) = (b.var(0), b.var(1));
        let n = b.norm2(&[x, y]);
        let one = b.cst(1.0);
        (x, y, b.sub(n, one))
    }

    #[test]
    fn parabola_and_circle() {
        // x^2 + y^2 = 1, y = x^2: y = (sqrt 5 - 1)/2, x = ±sqrt y (the negative root of
        // y^2 + y - 1 = 0 gives y < 0, not x^2): 2 real solutions.
        let mut b = Builder::new(2);
        let (x, y, e1) = unit_circle(&mut b);
        let x2 = b.sqr(x);
        let e2 = b.sub(y, x2);
        let sys = b.system(vec![e1, e2], vec![]);
        let r = run(&sys, IBox::new(&[-3.0, -3.0], &[3.0, 3.0]));
        assert_eq!(r.status, SolveStatus::Complete);
        assert_eq!(r.solutions.len(), 2);
        let yv = (5f64.sqrt() - 1.0) / 2.0;
        for s in &r.solutions {
            assert!(
                s.enclosure.contains(&[yv.sqrt(), yv]) || s.enclosure.contains(&[-yv.sqrt(), yv])
            );
        }
    }

    #[test]
    fn no_solution_is_proven() {
        // x^2 + y^2 = 1 and x + y = 3: the line misses the circle.
        let mut b = Builder::new(2);
        let (x, y, e1) = unit_circle(&mut b);
        let s = b.add(x, y);
        let three = b.cst(3.0);
        let e2 = b.sub(s, three);
        let sys = b.system(vec![e1, e2], vec![]);
        let r = run(&sys, IBox::new(&[-10.0, -10.0], &[10.0, 10.0]));
        assert!(r.proves_no_solution());
    }

    /// Broyden tridiagonal: (3 - 2 x_i) x_i - x_{i-1} - 2 x_{i+1} + 1 = 0, x_0 = x_{n+1} = 0.
    /// On [-1, 1]^n it has exactly one solution for small n (a classic of the interval
    /// literature; solutions with x outside [-1,1] exist on larger boxes).
    fn broyden(n: usize) -> System {
        let mut b = Builder::new(n);
        let xs: Vec<Expr> = (0..n).map(|i| b.var(i)).collect();
        let mut eqs = vec![];
        for i in 0..n {
            let three = b.cst(3.0);
            let tx = b.scale(2.0, xs[i]);
            let f = b.sub(three, tx);
            let mut e = b.mul(f, xs[i]);
            if i > 0 {
                e = b.sub(e, xs[i - 1]);
            }
            if i + 1 < n {
                let t = b.scale(2.0, xs[i + 1]);
                e = b.sub(e, t);
            }
            let one = b.cst(1.0);
            e = b.add(e, one);
            eqs.push(e);
        }
        b.system(eqs, vec![])
    }

    #[test]
    fn broyden_tridiagonal() {
        for n in [3, 5, 8] {
            let sys = broyden(n);
            let r = run(&sys, IBox::new(&vec![-1.0; n], &vec![1.0; n]));
            assert_eq!(r.status, SolveStatus::Complete, "n={n}");
            assert_eq!(r.solutions.len(), 1, "n={n}");
            // float check of the residual at the enclosure's midpoint
            let m = r.solutions[0].enclosure.mid();
            let mut v = vec![];
            for f in sys.eval_equations_f64(&m, &mut v) {
                assert!(f.abs() < 1e-10);
            }
        }
    }

    #[test]
    fn box_limit_is_reported() {
        let sys = circles();
        let dom = IBox::new(&[-5.0, -5.0], &[5.0, 5.0]);
        let mut s = Solver::new(
            &sys,
            default_ctc(&sys, &dom),
            SolverOptions {
                max_boxes: 2,
                ..Default::default()
            },
        );
        let r = s.solve(dom);
        assert_eq!(r.status, SolveStatus::BoxLimit);
        assert!(r.undecided.iter().all(|u| u.reason == Reason::BoxLimit));
        assert!(!r.undecided.is_empty());
    }

    #[test]
    fn a_singular_zero_is_undecided_not_wrong() {
        // x^2 = 0, y = 0: a double zero at the origin, Krawczyk cannot prove it; the
        // solver must neither claim a solution nor exclude the origin.
        let mut b = Builder::new(2);
        let (x, y) = (b.var(0), b.var(1));
        let x2 = b.sqr(x);
        let sys = b.system(vec![x2, y], vec![]);
        let dom = IBox::new(&[-1.0, -1.0], &[1.0, 1.0]);
        let mut s = Solver::new(
            &sys,
            default_ctc(&sys, &dom),
            SolverOptions {
                min_width_rel: 1e-6,
                ..Default::default()
            },
        );
        let r = s.solve(dom);
        assert!(r.solutions.is_empty());
        assert_eq!(r.status, SolveStatus::Unresolved);
        assert!(r.undecided.iter().any(|u| u.cell.contains(&[0.0, 0.0])));
    }

    #[test]
    fn difference_covers() {
        let b = IBox::new(&[0.0, 0.0], &[4.0, 4.0]);
        let x = IBox::new(&[1.0, 1.0], &[2.0, 5.0]);
        let parts = difference(&b, &x);
        for i in 0..=40 {
            for j in 0..=40 {
                let p = [i as f64 / 10.0, j as f64 / 10.0];
                let inside_x = p[0] > 1.0 && p[0] < 2.0 && p[1] > 1.0;
                if !inside_x {
                    assert!(parts.iter().any(|q| q.contains(&p)), "{p:?}");
                }
            }
        }
    }
}
