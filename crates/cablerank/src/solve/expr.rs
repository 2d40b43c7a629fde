//! Expression graphs for certified solving: a small DAG of arithmetic operations with shared
//! subexpressions, built once programmatically ([`Builder`]) and then evaluated over
//! intervals (forward), projected backward (HC4-revise, in [`super::hc4`]) and
//! differentiated (forward-mode automatic differentiation over intervals).
//!
//! A [`System`] is a set of equations `f_i(x) = 0` and inequalities `g_j(x) <= 0` over one
//! graph. Nodes are stored in topological order (every operand has a smaller index than
//! the node using it) and are hash-consed: building the same operation on the same operands
//! twice returns the same node, so a subexpression used by several constraints is evaluated
//! once.
//!
//! Rigour: every operation is inari's, rounded outward, so the value of a node over a box
//! encloses the value of the real expression for every point of the box (and for every
//! real constant in the interval constants). Outside its domain an operation returns the
//! part of its value on the domain (`sqrt([-1, 4]) = [0, 2]`): a point where an expression
//! is undefined is not a solution of any constraint written with it.
//! May depend on: `interval`.

use crate::interval::{pt, Interval};
use std::collections::HashMap;

/// A node of an expression graph (an index into its [`Builder`] or [`System`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Expr(pub(crate) u32);

impl Expr {
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// One operation. Operands are earlier nodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Op {
    /// Interval constant, by index in the constant table.
    Const(u32),
    /// Variable `x_k`.
    Var(u32),
    Add(Expr, Expr),
    Sub(Expr, Expr),
    Mul(Expr, Expr),
    Div(Expr, Expr),
    Neg(Expr),
    Sqr(Expr),
    Sqrt(Expr),
    Sin(Expr),
    Cos(Expr),
    /// Integer power `x^n`, `n >= 2` (0 and 1 are simplified away, negative `n` is
    /// `1 / x^|n|`).
    Powi(Expr, i32),
}

impl Op {
    /// The operands.
    pub fn args(&self) -> (Option<Expr>, Option<Expr>) {
        match *self {
            Op::Const(_) | Op::Var(_) => (None, None),
            Op::Add(a, b) | Op::Sub(a, b) | Op::Mul(a, b) | Op::Div(a, b) => (Some(a), Some(b)),
            Op::Neg(a) | Op::Sqr(a) | Op::Sqrt(a) | Op::Sin(a) | Op::Cos(a) | Op::Powi(a, _) => {
                (Some(a), None)
            }
        }
    }
}

/// Builds an expression graph. Every method returns the node of the result; the same
/// operation on the same operands returns the same node (shared subexpressions).
///
/// ```
/// use cablerank::solve::expr::Builder;
/// let mut b = Builder::new(2);
/// let (x, y) = (b.var(0), b.var(1));
/// let x2 = b.sqr(x);
/// let y2 = b.sqr(y);
/// let r = b.add(x2, y2);
/// let one = b.cst(1.0);
/// let circle = b.sub(r, one); // x^2 + y^2 - 1
/// assert_eq!(b.sqr(x), x2);   // shared
/// let sys = b.system(vec![circle], vec![]);
/// assert_eq!(sys.num_vars(), 2);
/// ```
#[derive(Debug, Clone)]
pub struct Builder {
    n_vars: usize,
    nodes: Vec<Op>,
    consts: Vec<Interval>,
    memo: HashMap<Op, Expr>,
    const_memo: HashMap<(u64, u64), u32>,
}

impl Builder {
    /// A builder for expressions in `n_vars` variables `x_0 .. x_{n-1}`.
    pub fn new(n_vars: usize) -> Builder {
        Builder {
            n_vars,
            nodes: Vec::new(),
            consts: Vec::new(),
            memo: HashMap::new(),
            const_memo: HashMap::new(),
        }
    }

    pub fn num_vars(&self) -> usize {
        self.n_vars
    }

    fn push(&mut self, op: Op) -> Expr {
        if let Some(&e) = self.memo.get(&op) {
            return e;
        }
        let e = Expr(self.nodes.len() as u32);
        self.nodes.push(op);
        self.memo.insert(op, e);
        e
    }

    fn const_value(&self, e: Expr) -> Option<Interval> {
        match self.nodes[e.index()] {
            Op::Const(k) => Some(self.consts[k as usize]),
            _ => None,
        }
    }

    fn is_const(&self, e: Expr, v: f64) -> bool {
        self.const_value(e)
            .map(|c| c.inf() == v && c.sup() == v)
            .unwrap_or(false)
    }

    /// The variable `x_k`.
    pub fn var(&mut self, k: usize) -> Expr {
        assert!(
            k < self.n_vars,
            "variable {k} out of range (the builder has {} variables)",
            self.n_vars
        );
        self.push(Op::Var(k as u32))
    }

    /// The constant `x` (a finite double, taken exactly).
    pub fn cst(&mut self, x: f64) -> Expr {
        self.cst_interval(pt(x))
    }

    /// An interval constant: the expression stands for every real value in it (a
    /// parametric system); a proof holds for each.
    pub fn cst_interval(&mut self, x: Interval) -> Expr {
        let key = (x.inf().to_bits(), x.sup().to_bits());
        let k = match self.const_memo.get(&key) {
            Some(&k) => k,
            None => {
                let k = self.consts.len() as u32;
                self.consts.push(x);
                self.const_memo.insert(key, k);
                k
            }
        };
        self.push(Op::Const(k))
    }

    pub fn add(&mut self, a: Expr, b: Expr) -> Expr {
        if self.is_const(a, 0.0) {
            return b;
        }
        if self.is_const(b, 0.0) {
            return a;
        }
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        self.push(Op::Add(a, b))
    }

    pub fn sub(&mut self, a: Expr, b: Expr) -> Expr {
        if self.is_const(b, 0.0) {
            return a;
        }
        if self.is_const(a, 0.0) {
            return self.neg(b);
        }
        self.push(Op::Sub(a, b))
    }

    pub fn mul(&mut self, a: Expr, b: Expr) -> Expr {
        if self.is_const(a, 1.0) {
            return b;
        }
        if self.is_const(b, 1.0) {
            return a;
        }
        if self.is_const(a, 0.0) || self.is_const(b, 0.0) {
            return self.cst(0.0);
        }
        if a == b {
            return self.sqr(a);
        }
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        self.push(Op::Mul(a, b))
    }

    pub fn div(&mut self, a: Expr, b: Expr) -> Expr {
        if self.is_const(b, 1.0) {
            return a;
        }
        self.push(Op::Div(a, b))
    }

    pub fn neg(&mut self, a: Expr) -> Expr {
        if let Op::Neg(x) = self.nodes[a.index()] {
            return x;
        }
        self.push(Op::Neg(a))
    }

    pub fn sqr(&mut self, a: Expr) -> Expr {
        self.push(Op::Sqr(a))
    }

    pub fn sqrt(&mut self, a: Expr) -> Expr {
        self.push(Op::Sqrt(a))
    }

    pub fn sin(&mut self, a: Expr) -> Expr {
        self.push(Op::Sin(a))
    }

    pub fn cos(&mut self, a: Expr) -> Expr {
        self.push(Op::Cos(a))
    }

    /// `a^n` for any integer `n` (`a^0 = 1`, `a^-n = 1 / a^n`).
    pub fn powi(&mut self, a: Expr, n: i32) -> Expr {
        match n {
            0 => self.cst(1.0),
            1 => a,
            2 => self.sqr(a),
            n if n < 0 => {
                let one = self.cst(1.0);
                let p = self.powi(a, -n);
                self.div(one, p)
            }
            n => self.push(Op::Powi(a, n)),
        }
    }

    /// `c * a` for a constant `c`.
    pub fn scale(&mut self, c: f64, a: Expr) -> Expr {
        let k = self.cst(c);
        self.mul(k, a)
    }

    /// Sum of the terms (0 for none), as a left-to-right chain.
    pub fn sum(&mut self, terms: &[Expr]) -> Expr {
        match terms.split_first() {
            None => self.cst(0.0),
            Some((&first, rest)) => rest.iter().fold(first, |acc, &t| self.add(acc, t)),
        }
    }

    /// `sum_k a_k b_k`.
    pub fn dot(&mut self, a: &[Expr], b: &[Expr]) -> Expr {
        let terms: Vec<Expr> = a.iter().zip(b).map(|(&x, &y)| self.mul(x, y)).collect();
        self.sum(&terms)
    }

    /// `sum_k a_k^2`.
    pub fn norm2(&mut self, a: &[Expr]) -> Expr {
        let terms: Vec<Expr> = a.iter().map(|&x| self.sqr(x)).collect();
        self.sum(&terms)
    }

    /// The cross product of two 3-vectors of expressions.
    pub fn cross(&mut self, a: &[Expr; 3], b: &[Expr; 3]) -> [Expr; 3] {
        let mut out = [a[0]; 3];
        for i in 0..3 {
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            let p = self.mul(a[j], b[k]);
            let q = self.mul(a[k], b[j]);
            out[i] = self.sub(p, q);
        }
        out
    }

    /// Freeze into a system: `eqs[i] = 0`, `ineqs[j] <= 0`.
    pub fn system(self, eqs: Vec<Expr>, ineqs: Vec<Expr>) -> System {
        let n = self.nodes.len();
        // Which variables each node depends on (for the sparse Jacobian).
        let mut deps: Vec<Vec<u32>> = Vec::with_capacity(n);
        for op in &self.nodes {
            let d = match *op {
                Op::Const(_) => vec![],
                Op::Var(k) => vec![k],
                _ => {
                    let (a, b) = op.args();
                    let mut d: Vec<u32> = a.map(|a| deps[a.index()].clone()).unwrap_or_default();
                    if let Some(b) = b {
                        d.extend_from_slice(&deps[b.index()]);
                        d.sort_unstable();
                        d.dedup();
                    }
                    d
                }
            };
            deps.push(d);
        }
        System {
            n_vars: self.n_vars,
            nodes: self.nodes,
            consts: self.consts,
            eqs,
            ineqs,
            deps,
        }
    }
}

/// A system of equations `f_i(x) = 0` and inequalities `g_j(x) <= 0` over one expression
/// graph. Immutable; evaluation uses caller-provided scratch space.
#[derive(Debug, Clone)]
pub struct System {
    n_vars: usize,
    nodes: Vec<Op>,
    consts: Vec<Interval>,
    eqs: Vec<Expr>,
    ineqs: Vec<Expr>,
    deps: Vec<Vec<u32>>,
}

impl System {
    pub fn num_vars(&self) -> usize {
        self.n_vars
    }

    pub fn num_nodes(&self) -> usize {
        self.nodes.len()
    }

    pub fn equations(&self) -> &[Expr] {
        &self.eqs
    }

    pub fn inequalities(&self) -> &[Expr] {
        &self.ineqs
    }

    /// True if there are as many equations as variables (the Krawczyk test applies).
    pub fn is_square(&self) -> bool {
        self.eqs.len() == self.n_vars
    }

    pub(crate) fn op(&self, i: usize) -> Op {
        self.nodes[i]
    }

    pub(crate) fn constant(&self, k: u32) -> Interval {
        self.consts[k as usize]
    }

    /// Interval value of every node for `x` (forward evaluation); `vals` is resized.
    pub fn eval_all(&self, x: &[Interval], vals: &mut Vec<Interval>) {
        vals.clear();
        vals.reserve(self.nodes.len());
        for op in &self.nodes {
            let v = match *op {
                Op::Const(k) => self.consts[k as usize],
                Op::Var(k) => x[k as usize],
                Op::Add(a, b) => vals[a.index()] + vals[b.index()],
                Op::Sub(a, b) => vals[a.index()] - vals[b.index()],
                Op::Mul(a, b) => vals[a.index()] * vals[b.index()],
                Op::Div(a, b) => vals[a.index()] / vals[b.index()],
                Op::Neg(a) => -vals[a.index()],
                Op::Sqr(a) => vals[a.index()].sqr(),
                Op::Sqrt(a) => vals[a.index()].sqrt(),
                Op::Sin(a) => vals[a.index()].sin(),
                Op::Cos(a) => vals[a.index()].cos(),
                Op::Powi(a, n) => vals[a.index()].powi(n),
            };
            vals.push(v);
        }
    }

    /// Enclosures of the equations' values over `x`.
    pub fn eval_equations(&self, x: &[Interval]) -> Vec<Interval> {
        self.eval_roots(x, &self.eqs)
    }

    /// Enclosures of the inequalities' left-hand sides over `x`.
    pub fn eval_inequalities(&self, x: &[Interval]) -> Vec<Interval> {
        self.eval_roots(x, &self.ineqs)
    }

    /// Enclosures of the values of `roots` (nodes of this system) over `x`.
    fn eval_roots(&self, x: &[Interval], roots: &[Expr]) -> Vec<Interval> {
        let mut vals = Vec::new();
        self.eval_all(x, &mut vals);
        roots.iter().map(|e| vals[e.index()]).collect()
    }

    /// Floating-point values of the equations at a point (guidance only: rounding errors
    /// are not accounted for).
    pub fn eval_equations_f64(&self, x: &[f64], vals: &mut Vec<f64>) -> Vec<f64> {
        vals.clear();
        for op in &self.nodes {
            let v = match *op {
                Op::Const(k) => self.consts[k as usize].mid(),
                Op::Var(k) => x[k as usize],
                Op::Add(a, b) => vals[a.index()] + vals[b.index()],
                Op::Sub(a, b) => vals[a.index()] - vals[b.index()],
                Op::Mul(a, b) => vals[a.index()] * vals[b.index()],
                Op::Div(a, b) => vals[a.index()] / vals[b.index()],
                Op::Neg(a) => -vals[a.index()],
                Op::Sqr(a) => vals[a.index()] * vals[a.index()],
                Op::Sqrt(a) => vals[a.index()].max(0.0).sqrt(),
                Op::Sin(a) => vals[a.index()].sin(),
                Op::Cos(a) => vals[a.index()].cos(),
                Op::Powi(a, n) => vals[a.index()].powi(n),
            };
            vals.push(v);
        }
        self.eqs.iter().map(|e| vals[e.index()]).collect()
    }

    /// Interval Jacobian of the expressions `rows` over `x` by forward-mode automatic
    /// differentiation: entry `(i, k)` encloses `d rows[i] / d x_k` at every point of `x`
    /// (chain rule evaluated with interval arithmetic; each node's gradient is kept only
    /// for the variables it depends on). A `sqrt` whose argument reaches 0 has an
    /// unbounded derivative there (the entry is `ENTIRE`).
    pub fn jacobian(&self, x: &[Interval], rows: &[Expr]) -> Vec<Vec<Interval>> {
        let mut vals = Vec::new();
        self.eval_all(x, &mut vals);
        self.jacobian_with(&vals, rows)
    }

    /// [`System::jacobian`] from already computed node values.
    pub fn jacobian_with(&self, vals: &[Interval], rows: &[Expr]) -> Vec<Vec<Interval>> {
        let n = self.n_vars;
        let zero = pt(0.0);
        // Only the nodes below the highest row are differentiated; gradients are dense rows
        // of `n` entries, computed only at the variables the node depends on (the others
        // are exactly 0).
        let top = rows.iter().map(|e| e.index() + 1).max().unwrap_or(0);
        let mut g = vec![zero; top * n];
        for i in 0..top {
            let op = self.nodes[i];
            let (head, tail) = g.split_at_mut(i * n);
            let gi = &mut tail[..n];
            let ga = |a: Expr, k: usize| head[a.index() * n + k];
            match op {
                Op::Const(_) => {}
                Op::Var(k) => gi[k as usize] = pt(1.0),
                Op::Add(a, b) => {
                    for &k in &self.deps[i] {
                        let k = k as usize;
                        gi[k] = ga(a, k) + ga(b, k);
                    }
                }
                Op::Sub(a, b) => {
                    for &k in &self.deps[i] {
                        let k = k as usize;
                        gi[k] = ga(a, k) - ga(b, k);
                    }
                }
                Op::Mul(a, b) => {
                    let (va, vb) = (vals[a.index()], vals[b.index()]);
                    for &k in &self.deps[i] {
                        let k = k as usize;
                        gi[k] = ga(a, k) * vb + va * ga(b, k);
                    }
                }
                Op::Div(a, b) => {
                    // d(a/b) = (da - (a/b) db) / b
                    let (vb, vz) = (vals[b.index()], vals[i]);
                    for &k in &self.deps[i] {
                        let k = k as usize;
                        gi[k] = (ga(a, k) - vz * ga(b, k)) / vb;
                    }
                }
                Op::Neg(a)
                | Op::Sqr(a)
                | Op::Sqrt(a)
                | Op::Sin(a)
                | Op::Cos(a)
                | Op::Powi(a, _) => {
                    let va = vals[a.index()];
                    let f = match op {
                        Op::Neg(_) => pt(-1.0),
                        Op::Sqr(_) => pt(2.0) * va,
                        Op::Sqrt(_) => pt(1.0) / (pt(2.0) * vals[i]),
                        Op::Sin(_) => va.cos(),
                        Op::Cos(_) => -va.sin(),
                        Op::Powi(_, m) => pt(m as f64) * va.powi(m - 1),
                        _ => unreachable!(),
                    };
                    for &k in &self.deps[i] {
                        let k = k as usize;
                        gi[k] = f * ga(a, k);
                    }
                }
            }
        }
        rows.iter()
            .map(|e| g[e.index() * n..(e.index() + 1) * n].to_vec())
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interval::iv;

    #[test]
    fn shared_subexpressions_and_evaluation() {
        let mut b = Builder::new(2);
        let x = b.var(0);
        let y = b.var(1);
        let xy = b.mul(x, y);
        assert_eq!(b.mul(y, x), xy);
        let s = b.sin(xy);
        let e = b.add(s, xy);
        let sys = b.system(vec![e], vec![]);
        let v = sys.eval_equations(&[iv(1.0, 2.0), iv(0.5, 0.5)]);
        for t in [1.0, 1.3, 2.0] {
            let f = (t * 0.5f64).sin() + t * 0.5;
            assert!(v[0].contains(f));
        }
        assert_eq!(sys.num_nodes(), 5);
    }

    #[test]
    fn jacobian_encloses_derivatives() {
        // f = x^3 / (1 + y^2) + sqrt(x) cos(y)
        let mut b = Builder::new(2);
        let x = b.var(0);
        let y = b.var(1);
        let x3 = b.powi(x, 3);
        let y2 = b.sqr(y);
        let one = b.cst(1.0);
        let den = b.add(one, y2);
        let q = b.div(x3, den);
        let sx = b.sqrt(x);
        let cy = b.cos(y);
        let p = b.mul(sx, cy);
        let f = b.add(q, p);
        let sys = b.system(vec![f], vec![]);
        let bx = [iv(1.0, 1.5), iv(-0.5, 0.25)];
        let j = sys.jacobian(&bx, &[f]);
        for &xv in &[1.0f64, 1.2, 1.5] {
            for &yv in &[-0.5f64, 0.0, 0.25] {
                let dx = 3.0 * xv * xv / (1.0 + yv * yv) + 0.5 / xv.sqrt() * yv.cos();
                let dy = -xv.powi(3) * 2.0 * yv / (1.0 + yv * yv).powi(2) - xv.sqrt() * yv.sin();
                assert!(j[0][0].contains(dx) && j[0][1].contains(dy), "{:?}", j);
            }
        }
    }
}
