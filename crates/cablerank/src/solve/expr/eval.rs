//! Forward evaluation of a graph over any [`Value`] (one operation per node, in
//! topological order), and the strict evaluation of paths that also tracks where an
//! operation leaves its domain ([`Status`]).
//! May depend on: `interval`.

use super::domain::own_status;
use super::{Enclosure, Op, Status, System, Value};
use crate::interval::Interval;

impl System {
    /// The value of node `op` from its operands' values `vals` and the variables' `x`.
    #[inline(always)]
    fn apply<V: Value>(&self, op: Op, x: &[V], vals: &[V]) -> V {
        let v = |e: super::Expr| vals[e.index()];
        match op {
            Op::Const(k) => V::constant(self.constant(k), self.guide(k)),
            Op::Var(k) => x[k as usize],
            Op::Add(a, b) => V::add(v(a), v(b)),
            Op::Sub(a, b) => V::sub(v(a), v(b)),
            Op::Mul(a, b) => V::mul(v(a), v(b)),
            Op::Div(a, b) => V::div(v(a), v(b)),
            Op::Neg(a) => V::neg(v(a)),
            Op::Sqr(a) => V::sqr(v(a)),
            Op::Sqrt(a) => V::sqrt(v(a)),
            Op::Sin(a) => V::sin(v(a)),
            Op::Cos(a) => V::cos(v(a)),
            Op::Tan(a) => V::tan(v(a)),
            Op::Exp(a) => V::exp(v(a)),
            Op::Log(a) => V::log(v(a)),
            Op::Powi(a, n) => V::powi(v(a), n),
            Op::PowConst(a, k) => V::pow_const(v(a), self.constant(k), self.guide(k)),
            Op::Pow(a, b) => V::pow(v(a), v(b)),
        }
    }

    /// The value of every node for the variables' values `x` (forward evaluation; `vals`
    /// is resized). Over intervals, the solver's semantics: an enclosure of each value on
    /// the operations' domains.
    pub fn forward<V: Value>(&self, x: &[V], vals: &mut Vec<V>) {
        vals.clear();
        vals.reserve(self.num_nodes());
        for &op in self.nodes() {
            let v = self.apply(op, x, vals);
            vals.push(v);
        }
    }

    /// Forward evaluation with the strict semantics of paths: a node whose operation is
    /// possibly undefined on part of the box (or whose operand is) has the value `ENTIRE`,
    /// one undefined on all of it `EMPTY`, and `status[i]` says which node failed first
    /// (the worst verdict, the first operand's on ties). `vals` and `status` are resized.
    pub fn forward_strict<V: Enclosure>(
        &self,
        x: &[V],
        vals: &mut Vec<V>,
        status: &mut Vec<Status>,
    ) {
        let n = self.num_nodes();
        vals.clear();
        vals.reserve(n);
        status.clear();
        status.reserve(n);
        // sin and cos of an operand, computed once when the value type needs both for either.
        let mut trig: Vec<Option<(V, V)>> = if V::PAIRED_TRIG {
            vec![None; n]
        } else {
            Vec::new()
        };
        for (i, &op) in self.nodes().iter().enumerate() {
            let (a, b) = op.args();
            let mut s = Status::Defined;
            for e in a.iter().chain(b.iter()) {
                s = s.worst(status[e.index()]);
            }
            let s = s.worst(own_status(
                op,
                i,
                |e| vals[e.index()].enclosure(),
                |k| self.constant(k),
            ));
            let v = match (op, V::PAIRED_TRIG) {
                (Op::Sin(a) | Op::Cos(a), true) => {
                    let (sin, cos) =
                        *trig[a.index()].get_or_insert_with(|| vals[a.index()].sin_cos());
                    if matches!(op, Op::Sin(_)) {
                        sin
                    } else {
                        cos
                    }
                }
                _ => self.apply(op, x, vals),
            };
            vals.push(match s {
                Status::Defined => v,
                Status::Partly { .. } => V::entire(),
                Status::Undefined { .. } => V::empty(),
            });
            status.push(s);
        }
    }

    /// Interval value of every node for `x` (forward evaluation); `vals` is resized.
    pub fn eval_all(&self, x: &[Interval], vals: &mut Vec<Interval>) {
        self.forward(x, vals)
    }

    /// Enclosures of the equations' values over `x`.
    pub fn eval_equations(&self, x: &[Interval]) -> Vec<Interval> {
        self.eval_roots(x, self.equations())
    }

    /// Enclosures of the inequalities' left-hand sides over `x`.
    pub fn eval_inequalities(&self, x: &[Interval]) -> Vec<Interval> {
        self.eval_roots(x, self.inequalities())
    }

    /// Enclosures of the values of `roots` (nodes of this system) over `x`.
    fn eval_roots(&self, x: &[Interval], roots: &[super::Expr]) -> Vec<Interval> {
        let mut vals = Vec::new();
        self.eval_all(x, &mut vals);
        roots.iter().map(|e| vals[e.index()]).collect()
    }

    /// Floating-point values of the equations at a point (guidance only: rounding errors
    /// are not accounted for; NaN outside a domain).
    pub fn eval_equations_f64(&self, x: &[f64], vals: &mut Vec<f64>) -> Vec<f64> {
        self.forward(x, vals);
        self.equations().iter().map(|e| vals[e.index()]).collect()
    }
}
