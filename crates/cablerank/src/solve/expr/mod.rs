//! The expression engine: a small DAG of operations with shared subexpressions, built
//! programmatically ([`Builder`]) by the solver's users or compiled from a text by a front
//! end (the language of paths and surfaces), and evaluated in several modes over one graph:
//!
//! - forward, generic over a [`Value`] ([`System::forward`]): `f64` (guidance only),
//!   [`Interval`] (an enclosure), [`Jet`] (interval value and first derivatives);
//! - forward with domain tracking ([`System::forward_strict`], over an [`Enclosure`]): the
//!   semantics of paths, where an operation partly outside its domain gives `ENTIRE`, wholly
//!   outside `EMPTY`, and the [`Status`] of each node names the failing node and [`Fault`];
//! - backward (HC4-revise, in [`super::hc4`]) and the sparse interval Jacobian (forward-mode
//!   automatic differentiation, [`System::jacobian`]), for the solver.
//!
//! A [`System`] is a set of equations `f_i(x) = 0` and inequalities `g_j(x) <= 0` over one
//! graph (a front end that only evaluates takes its outputs as the equations). Nodes are
//! stored in topological order (every operand has a smaller index than the node using it)
//! and are hash-consed: building the same operation on the same operands twice returns the
//! same node, so a subexpression used by several constraints is evaluated once.
//!
//! Rigour: every interval operation is inari's, rounded outward, so the value of a node over
//! a box encloses the value of the real expression for every point of the box (and for every
//! real constant in the interval constants). The solver's semantics outside a domain: an
//! operation returns the part of its value on the domain (`sqrt([-1, 4]) = [0, 2]`), so a
//! point where an expression is undefined is not a solution of any constraint written with
//! it. The strict semantics of paths refuse instead (`ENTIRE` or `EMPTY`, with the fault).
//!
//! Layout: this file holds the graph ([`Op`], [`Builder`], [`System`]); `value` the
//! [`Value`] trait and its implementations (`f64`, [`Interval`], [`Jet`]); `eval` the
//! forward evaluations; `domain` the domain verdicts of the strict mode; `jacobian` the
//! sparse interval Jacobian.
//! May depend on: `interval`.

mod domain;
mod eval;
mod jacobian;
#[cfg(test)]
mod tests;
mod value;

pub use domain::{Fault, Status};
pub use value::{Enclosure, Jet, Value};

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
    Tan(Expr),
    Exp(Expr),
    /// Natural logarithm.
    Log(Expr),
    /// Integer power `x^n`. [`Builder::powi`] makes only `n >= 3` (0, 1 and 2 are
    /// simplified away, negative `n` is `1 / x^|n|`); an exact front end may make any `n`
    /// (`x^0 = 1`, `x^1 = x`, `x^2` the square, `x^-n` defined for `x != 0`).
    Powi(Expr, i32),
    /// Real power with a constant exponent (by index in the constant table), not an
    /// integer: `x^y = exp(y log x)`, defined for `x >= 0` when `y > 0`, else for `x > 0`.
    PowConst(Expr, u32),
    /// Real power `x^y = exp(y log x)`, defined for `x > 0`.
    Pow(Expr, Expr),
}

impl Op {
    /// The operands.
    pub fn args(&self) -> (Option<Expr>, Option<Expr>) {
        match *self {
            Op::Const(_) | Op::Var(_) => (None, None),
            Op::Add(a, b) | Op::Sub(a, b) | Op::Mul(a, b) | Op::Div(a, b) | Op::Pow(a, b) => {
                (Some(a), Some(b))
            }
            Op::Neg(a)
            | Op::Sqr(a)
            | Op::Sqrt(a)
            | Op::Sin(a)
            | Op::Cos(a)
            | Op::Tan(a)
            | Op::Exp(a)
            | Op::Log(a)
            | Op::Powi(a, _)
            | Op::PowConst(a, _) => (Some(a), None),
        }
    }
}

/// The builder's methods making one operation of one operand.
macro_rules! unary {
    ($($(#[$doc:meta])* $name:ident => $op:ident,)*) => {
        $(
            $(#[$doc])*
            pub fn $name(&mut self, a: Expr) -> Expr {
                self.push(Op::$op(a))
            }
        )*
    };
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
    /// The double each constant stands for in floating-point evaluation.
    guides: Vec<f64>,
    memo: HashMap<Op, Expr>,
    const_memo: HashMap<(u64, u64, u64), u32>,
}

impl Builder {
    /// A builder for expressions in `n_vars` variables `x_0 .. x_{n-1}`.
    pub fn new(n_vars: usize) -> Builder {
        Builder {
            n_vars,
            nodes: Vec::new(),
            consts: Vec::new(),
            guides: Vec::new(),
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
    /// parametric system); a proof holds for each. Its floating-point value is its midpoint.
    pub fn cst_interval(&mut self, x: Interval) -> Expr {
        self.cst_guided(x, x.mid())
    }

    /// An interval constant whose floating-point value is `guide` (a decimal number of a
    /// text: the enclosure of its value and the double nearest to it).
    pub fn cst_guided(&mut self, x: Interval, guide: f64) -> Expr {
        let k = self.constant_slot(x, guide);
        self.push(Op::Const(k))
    }

    /// The index of the constant `x` (with its floating-point value `guide`) in the
    /// constant table, for [`Op::Const`] and [`Op::PowConst`].
    pub fn constant_slot(&mut self, x: Interval, guide: f64) -> u32 {
        let key = (x.inf().to_bits(), x.sup().to_bits(), guide.to_bits());
        match self.const_memo.get(&key) {
            Some(&k) => k,
            None => {
                let k = self.consts.len() as u32;
                self.consts.push(x);
                self.guides.push(guide);
                self.const_memo.insert(key, k);
                k
            }
        }
    }

    /// The operation `op` exactly as given (hash-consed, never simplified nor reordered):
    /// for a front end whose evaluation must follow its text (`t * t` is not `t^2` over
    /// intervals). Its operands must be nodes of this builder.
    pub fn exact(&mut self, op: Op) -> Expr {
        let n = self.nodes.len();
        let (a, b) = op.args();
        assert!(
            a.iter().chain(b.iter()).all(|e| e.index() < n),
            "operand out of range"
        );
        match op {
            Op::Var(k) => assert!((k as usize) < self.n_vars, "variable out of range"),
            Op::Const(k) | Op::PowConst(_, k) => {
                assert!((k as usize) < self.consts.len(), "constant out of range")
            }
            _ => {}
        }
        self.push(op)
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

    unary! {
        sqr => Sqr,
        sqrt => Sqrt,
        sin => Sin,
        cos => Cos,
        tan => Tan,
        exp => Exp,
        /// The natural logarithm.
        log => Log,
    }

    /// The real power `a^b = exp(b log a)` (defined for `a > 0`).
    pub fn pow(&mut self, a: Expr, b: Expr) -> Expr {
        self.push(Op::Pow(a, b))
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
            guides: self.guides,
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
    guides: Vec<f64>,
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

    /// The floating-point value of the constant `k`.
    pub(crate) fn guide(&self, k: u32) -> f64 {
        self.guides[k as usize]
    }

    /// The operations, in topological order.
    pub(crate) fn nodes(&self) -> &[Op] {
        &self.nodes
    }

    /// The variables node `i` depends on.
    pub(crate) fn deps(&self, i: usize) -> &[u32] {
        &self.deps[i]
    }
}
