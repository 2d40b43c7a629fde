//! The sparse interval Jacobian of a system's expressions (forward-mode automatic
//! differentiation over intervals, each node's gradient kept only for the variables it
//! depends on), for the solver's Newton and Krawczyk steps.
//! May depend on: `interval`.

use super::{Expr, Op, System};
use crate::interval::{pt, Interval};

impl System {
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
        let n = self.num_vars();
        let zero = pt(0.0);
        // Only the nodes below the highest row are differentiated; gradients are dense rows
        // of `n` entries, computed only at the variables the node depends on (the others
        // are exactly 0).
        let top = rows.iter().map(|e| e.index() + 1).max().unwrap_or(0);
        let mut g = vec![zero; top * n];
        for i in 0..top {
            let op = self.nodes()[i];
            let (head, tail) = g.split_at_mut(i * n);
            let gi = &mut tail[..n];
            let ga = |a: Expr, k: usize| head[a.index() * n + k];
            match op {
                Op::Const(_) => {}
                Op::Var(k) => gi[k as usize] = pt(1.0),
                Op::Add(a, b) => {
                    for &k in self.deps(i) {
                        let k = k as usize;
                        gi[k] = ga(a, k) + ga(b, k);
                    }
                }
                Op::Sub(a, b) => {
                    for &k in self.deps(i) {
                        let k = k as usize;
                        gi[k] = ga(a, k) - ga(b, k);
                    }
                }
                Op::Mul(a, b) => {
                    let (va, vb) = (vals[a.index()], vals[b.index()]);
                    for &k in self.deps(i) {
                        let k = k as usize;
                        gi[k] = ga(a, k) * vb + va * ga(b, k);
                    }
                }
                Op::Div(a, b) => {
                    // d(a/b) = (da - (a/b) db) / b
                    let (vb, vz) = (vals[b.index()], vals[i]);
                    for &k in self.deps(i) {
                        let k = k as usize;
                        gi[k] = (ga(a, k) - vz * ga(b, k)) / vb;
                    }
                }
                Op::Pow(a, b) => {
                    // d(a^b) = a^b (db log a + b da / a)
                    let (va, vb, vz) = (vals[a.index()], vals[b.index()], vals[i]);
                    let la = va.ln();
                    for &k in self.deps(i) {
                        let k = k as usize;
                        gi[k] = vz * (ga(b, k) * la + vb * ga(a, k) / va);
                    }
                }
                _ => {
                    // One operand: the chain rule with the derivative `f` of the function.
                    let a = op.args().0.expect("an operation of one operand");
                    let va = vals[a.index()];
                    let f = match op {
                        Op::Neg(_) => pt(-1.0),
                        Op::Sqr(_) => pt(2.0) * va,
                        Op::Sqrt(_) => pt(1.0) / (pt(2.0) * vals[i]),
                        Op::Sin(_) => va.cos(),
                        Op::Cos(_) => -va.sin(),
                        Op::Tan(_) => pt(1.0) + vals[i].sqr(),
                        Op::Exp(_) => vals[i],
                        Op::Log(_) => pt(1.0) / va,
                        Op::Powi(_, m) => pt(m as f64) * va.powi(m - 1),
                        Op::PowConst(_, c) => {
                            let y = self.constant(c);
                            y * va.pow(y - pt(1.0))
                        }
                        _ => unreachable!(),
                    };
                    for &k in self.deps(i) {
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
