//! Contractors (after ibex's `Ctc`): a [`Contractor`] narrows a box without losing any
//! solution of its constraints, or proves the box holds none. [`Hc4`] is HC4-revise
//! (forward-backward propagation over the expression graph of a [`System`]); [`Newton`]
//! is the Krawczyk contraction of the square part; [`Sequence`] and [`Fixpoint`] compose
//! contractors and are contractors themselves.
//!
//! Contract of every contractor: after `contract(b)`, every point of the original `b`
//! satisfying the constraints lies in the new `b`; [`Outcome::Empty`] means there is none.
//! May depend on: `interval`, `solve::expr`, `solve::krawczyk`.

use super::expr::{Op, System};
use super::krawczyk::{krawczyk_step, Krawczyk};
use crate::interval::{iv, pt, IBox, Interval};

/// What a contraction proved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// No point of the box satisfies the constraints (the box may be left in any state).
    Empty,
    /// The box was narrowed (possibly not at all); its solutions are all still in it.
    Nonempty,
}

/// A contractor (ibex: `Ctc::contract`).
pub trait Contractor {
    fn contract(&mut self, b: &mut IBox) -> Outcome;
}

impl<C: Contractor + ?Sized> Contractor for Box<C> {
    fn contract(&mut self, b: &mut IBox) -> Outcome {
        (**self).contract(b)
    }
}

/// The contractors one after the other (ibex: `CtcCompo`).
pub struct Sequence<'a>(pub Vec<Box<dyn Contractor + 'a>>);

impl Contractor for Sequence<'_> {
    fn contract(&mut self, b: &mut IBox) -> Outcome {
        for c in self.0.iter_mut() {
            if c.contract(b) == Outcome::Empty || b.is_empty() {
                return Outcome::Empty;
            }
        }
        Outcome::Nonempty
    }
}

/// Apply a contractor until no component shrinks by more than `ratio` of its width
/// (relative), at most `max_iter` times (ibex: `CtcFixPoint`).
pub struct Fixpoint<C> {
    pub inner: C,
    pub ratio: f64,
    pub max_iter: usize,
}

impl<C: Contractor> Fixpoint<C> {
    pub fn new(inner: C) -> Self {
        Fixpoint {
            inner,
            ratio: 0.1,
            max_iter: 20,
        }
    }
}

/// Largest relative shrink of a component from `before` to `after`.
fn shrink(before: &IBox, after: &IBox) -> f64 {
    let mut m: f64 = 0.0;
    for (x, y) in before.0.iter().zip(&after.0) {
        let (w0, w1) = (x.wid(), y.wid());
        if w0.is_infinite() {
            if !w1.is_infinite() {
                return 1.0;
            }
            continue;
        }
        if w0 > 0.0 {
            m = m.max((w0 - w1) / w0);
        }
    }
    m
}

impl<C: Contractor> Contractor for Fixpoint<C> {
    fn contract(&mut self, b: &mut IBox) -> Outcome {
        for _ in 0..self.max_iter {
            let before = b.clone();
            if self.inner.contract(b) == Outcome::Empty || b.is_empty() {
                return Outcome::Empty;
            }
            if shrink(&before, b) <= self.ratio {
                break;
            }
        }
        Outcome::Nonempty
    }
}

/// HC4-revise over all the constraints of a system at once.
///
/// Forward: the value of every node over the box. Then each equation's root is intersected
/// with `[0, 0]` and each inequality's with `[-inf, 0]`, and the nodes are visited in
/// reverse topological order (every user of a node before the node), each projecting its
/// value onto its operands: for `z = a op b`, `a` is intersected with the set of `a` such
/// that `a op b = z` for some `b` and `z` in their intervals. Every projection keeps every
/// value that some feasible point of the box takes, so the variables' final intervals keep
/// every feasible point; an empty intersection proves there is none.
pub struct Hc4<'a> {
    sys: &'a System,
    vals: Vec<Interval>,
}

impl<'a> Hc4<'a> {
    pub fn new(sys: &'a System) -> Self {
        Hc4 {
            sys,
            vals: Vec::new(),
        }
    }
}

/// Hull of `(a ∩ p[0]) ∪ (a ∩ p[1])`.
#[inline]
fn meet_pair(a: Interval, p: [Interval; 2]) -> Interval {
    a.intersection(p[0]).convex_hull(a.intersection(p[1]))
}

/// Projection of `z = a * b` onto `a`: `{a in A : a b in Z for some b in B}`, enclosed.
#[inline]
pub fn mul_rev(a: Interval, b: Interval, z: Interval) -> Interval {
    // a = z / b, with b possibly containing 0 (two pieces).
    meet_pair(a, b.mul_rev_to_pair(z))
}

/// Projection of `z = a^2` onto `a`: `a in ±sqrt(z)`.
#[inline]
pub fn sqr_rev(a: Interval, z: Interval) -> Interval {
    let z = z.intersection(iv(0.0, f64::INFINITY));
    if z.is_empty() {
        return Interval::EMPTY;
    }
    let r = z.sqrt();
    meet_pair(a, [r, -r])
}

/// Projection of `z = a^n` (`n >= 2`) onto `a`. Rigour: `t -> t^(1/n)` is monotone; its
/// bounds are enclosed with `pow` on intervals (outward) at `|z|`'s ends.
pub fn powi_rev(a: Interval, z: Interval, n: i32) -> Interval {
    if z.is_empty() {
        return Interval::EMPTY;
    }
    let inv = pt(1.0) / pt(n as f64);
    let root = |t: Interval| -> Interval {
        // t >= 0
        if t.sup() == 0.0 {
            pt(0.0)
        } else {
            t.pow(inv).convex_hull(if t.inf() == 0.0 {
                pt(0.0)
            } else {
                Interval::EMPTY
            })
        }
    };
    if n % 2 == 0 {
        let zp = z.intersection(iv(0.0, f64::INFINITY));
        if zp.is_empty() {
            return Interval::EMPTY;
        }
        let r = root(zp);
        meet_pair(a, [r, -r])
    } else {
        // odd: a = sign(z) |z|^(1/n), monotone increasing
        let pos = z.intersection(iv(0.0, f64::INFINITY));
        let neg = -(z.intersection(iv(f64::NEG_INFINITY, 0.0)));
        let rp = if pos.is_empty() {
            Interval::EMPTY
        } else {
            root(pos)
        };
        let rn = if neg.is_empty() {
            Interval::EMPTY
        } else {
            -root(neg)
        };
        meet_pair(a, [rp, rn])
    }
}

impl Hc4<'_> {
    /// One forward-backward pass over the box `x` (its components are narrowed in place).
    pub fn revise(&mut self, x: &mut [Interval]) -> Outcome {
        let sys = self.sys;
        sys.eval_all(x, &mut self.vals);
        let v = &mut self.vals;
        for e in sys.equations() {
            let k = e.index();
            v[k] = v[k].intersection(pt(0.0));
            if v[k].is_empty() {
                return Outcome::Empty;
            }
        }
        for e in sys.inequalities() {
            let k = e.index();
            v[k] = v[k].intersection(iv(f64::NEG_INFINITY, 0.0));
            if v[k].is_empty() {
                return Outcome::Empty;
            }
        }
        for i in (0..sys.num_nodes()).rev() {
            let z = v[i];
            if z.is_empty() {
                return Outcome::Empty;
            }
            match sys.op(i) {
                Op::Const(c) => {
                    // The constant's value must meet what its users allow.
                    if z.intersection(sys.constant(c)).is_empty() {
                        return Outcome::Empty;
                    }
                }
                Op::Var(k) => {
                    let k = k as usize;
                    x[k] = x[k].intersection(z);
                    if x[k].is_empty() {
                        return Outcome::Empty;
                    }
                }
                Op::Add(a, b) => {
                    let (ia, ib) = (a.index(), b.index());
                    v[ia] = v[ia].intersection(z - v[ib]);
                    v[ib] = v[ib].intersection(z - v[ia]);
                }
                Op::Sub(a, b) => {
                    let (ia, ib) = (a.index(), b.index());
                    v[ia] = v[ia].intersection(z + v[ib]);
                    v[ib] = v[ib].intersection(v[ia] - z);
                }
                Op::Mul(a, b) => {
                    let (ia, ib) = (a.index(), b.index());
                    v[ia] = mul_rev(v[ia], v[ib], z);
                    v[ib] = mul_rev(v[ib], v[ia], z);
                }
                Op::Div(a, b) => {
                    // z = a / b: a in z b; b in {b : b z = a}
                    let (ia, ib) = (a.index(), b.index());
                    v[ia] = v[ia].intersection(z * v[ib]);
                    v[ib] = mul_rev(v[ib], z, v[ia]);
                }
                Op::Neg(a) => {
                    let ia = a.index();
                    v[ia] = v[ia].intersection(-z);
                }
                Op::Sqr(a) => {
                    let ia = a.index();
                    v[ia] = sqr_rev(v[ia], z);
                }
                Op::Sqrt(a) => {
                    // z = sqrt(a), a >= 0: a in z^2 (z restricted to [0, inf)).
                    let ia = a.index();
                    let zp = z.intersection(iv(0.0, f64::INFINITY));
                    v[ia] = v[ia].intersection(zp.sqr());
                }
                Op::Exp(a) => {
                    // z = exp(a): a in log(z) (log increasing, rounded outward).
                    let ia = a.index();
                    v[ia] = v[ia].intersection(z.ln());
                }
                Op::Log(a) => {
                    // z = log(a): a in exp(z).
                    let ia = a.index();
                    v[ia] = v[ia].intersection(z.exp());
                }
                Op::Sin(_) | Op::Cos(_) | Op::Tan(_) | Op::PowConst(..) | Op::Pow(..) => {
                    // No backward projection (periodic, or not needed by the solver): the
                    // operands keep their intervals, which is always sound.
                }
                Op::Powi(a, n) => {
                    let ia = a.index();
                    v[ia] = powi_rev(v[ia], z, n);
                }
            }
            let (a, b) = sys.op(i).args();
            if a.map(|a| v[a.index()].is_empty()).unwrap_or(false)
                || b.map(|b| v[b.index()].is_empty()).unwrap_or(false)
            {
                return Outcome::Empty;
            }
        }
        Outcome::Nonempty
    }
}

impl Contractor for Hc4<'_> {
    fn contract(&mut self, b: &mut IBox) -> Outcome {
        self.revise(&mut b.0)
    }
}

/// Krawczyk contraction of the square part of a system (its equations, as many as its
/// variables): `b := b ∩ K(b)`, empty when `K(b) ∩ b = ∅` (no zero of the equations in
/// `b`). Applied only when every component of `b` is at most `ceil` wide (on wide boxes
/// the operator is too loose to pay for its cost).
pub struct Newton<'a> {
    sys: &'a System,
    pub ceil: Vec<f64>,
    vals: Vec<Interval>,
}

impl<'a> Newton<'a> {
    /// `ceil[k]`: the widest `x_k` on which the contraction is attempted.
    pub fn new(sys: &'a System, ceil: Vec<f64>) -> Self {
        assert!(
            sys.is_square(),
            "Newton needs as many equations as variables"
        );
        Newton {
            sys,
            ceil,
            vals: Vec::new(),
        }
    }
}

/// One Krawczyk step of the equations of `sys` on `b` (centre: the midpoint).
pub fn krawczyk_on(sys: &System, b: &IBox, vals: &mut Vec<Interval>) -> Krawczyk {
    let y = b.mid();
    let yi: Vec<Interval> = y.iter().map(|&t| pt(t)).collect();
    sys.eval_all(&yi, vals);
    let fy: Vec<Interval> = sys.equations().iter().map(|e| vals[e.index()]).collect();
    sys.eval_all(&b.0, vals);
    let jac = sys.jacobian_with(vals, sys.equations());
    krawczyk_step(b, &y, &fy, &jac)
}

impl Contractor for Newton<'_> {
    fn contract(&mut self, b: &mut IBox) -> Outcome {
        if b.0.iter().zip(&self.ceil).any(|(x, c)| !(x.wid() <= *c)) {
            return Outcome::Nonempty;
        }
        for _ in 0..4 {
            match krawczyk_on(self.sys, b, &mut self.vals) {
                Krawczyk::NoZero => return Outcome::Empty,
                Krawczyk::Unique(k) | Krawczyk::Contracted(k) => {
                    let nb = b.intersection(&k);
                    if nb.is_empty() {
                        return Outcome::Empty;
                    }
                    let s = shrink(b, &nb);
                    *b = nb;
                    if s < 0.1 {
                        break;
                    }
                }
            }
        }
        Outcome::Nonempty
    }
}

#[cfg(test)]
mod tests {
    use super::super::expr::{Builder, Expr};
    use super::*;

    /// A builder of two variables `x`, `y`.
    fn plane() -> (Builder, Expr, Expr) {
        let mut b = Builder::new(2);
        let (x, y) = (b.var(0), b.var(1));
        (b, x, y)
    }

    /// `e - c`.
    fn minus(b: &mut Builder, e: Expr, c: f64) -> Expr {
        let c = b.cst(c);
        b.sub(e, c)
    }

    #[test]
    fn backward_projections_enclose_the_true_projections() {
        // sample real points: for z = op(a, b) with a, b, z in their intervals, every
        // consistent a must survive the projection.
        let a = iv(-2.0, 3.0);
        let b = iv(-1.0, 0.5);
        let z = iv(0.2, 0.7);
        let pa = mul_rev(a, b, z);
        let pb = mul_rev(b, a, z);
        for i in 0..=100 {
            for j in 0..=100 {
                let x = -2.0 + 5.0 * i as f64 / 100.0;
                let y = -1.0 + 1.5 * j as f64 / 100.0;
                let p = x * y;
                if (0.2..=0.7).contains(&p) {
                    assert!(pa.contains(x) && pb.contains(y), "{x} {y}");
                }
            }
        }
        // and it contracts where it can: a * [1, 2] in [0.2, 0.7] gives a in [0.1, 0.7].
        let c = mul_rev(iv(-2.0, 3.0), iv(1.0, 2.0), z);
        assert!(
            c.inf() >= 0.1 - 1e-15 && c.sup() <= 0.7 + 1e-15 && c.contains(0.1) && c.contains(0.7)
        );
        // a^2 in [1, 4] with a in [-3, 1]: a in [-2, -1] ∪ {1}, hull [-2, 1].
        let s = sqr_rev(iv(-3.0, 1.0), iv(1.0, 4.0));
        assert!(s.contains(-2.0) && s.contains(1.0) && s.inf() >= -2.0 - 1e-15);
        assert!(sqr_rev(iv(0.5, 3.0), iv(1.0, 4.0)).inf() >= 1.0 - 1e-15);
        let c = powi_rev(iv(-5.0, 5.0), iv(-8.0, 27.0), 3);
        assert!(
            c.contains(-2.0)
                && c.contains(3.0)
                && c.inf() >= -2.0 - 1e-12
                && c.sup() <= 3.0 + 1e-12
        );
        let e = powi_rev(iv(-5.0, 5.0), iv(16.0, 16.0), 4);
        assert!(e.contains(2.0) && e.contains(-2.0));
        assert_eq!(powi_rev(iv(-5.0, 5.0), iv(-3.0, -1.0), 4), Interval::EMPTY);
    }

    #[test]
    fn hc4_contracts_a_linear_system_and_excludes() {
        // x + y = 1, x - y = 0 on [-10, 10]^2: HC4 keeps (0.5, 0.5).
        let (mut b, x, y) = plane();
        let s = b.add(x, y);
        let e1 = minus(&mut b, s, 1.0);
        let e2 = b.sub(x, y);
        let sys = b.system(vec![e1, e2], vec![]);
        let mut c = Fixpoint::new(Hc4::new(&sys));
        let mut bx = IBox::new(&[-10.0, -10.0], &[10.0, 10.0]);
        assert_eq!(c.contract(&mut bx), Outcome::Nonempty);
        assert!(bx.contains(&[0.5, 0.5]));
        assert!(bx.max_width() < 20.0);
        // x^2 + y^2 + 1 = 0 has no real point.
        let (mut b, x, y) = plane();
        let n = b.norm2(&[x, y]);
        let e = minus(&mut b, n, -1.0);
        let sys = b.system(vec![e], vec![]);
        let mut bx = IBox::new(&[-10.0, -10.0], &[10.0, 10.0]);
        assert_eq!(Hc4::new(&sys).contract(&mut bx), Outcome::Empty);
    }

    #[test]
    fn hc4_keeps_every_sampled_solution() {
        // x*y = 1, x + sqrt(y) <= 3 on a box: every sampled feasible point stays.
        let (mut b, x, y) = plane();
        let xy = b.mul(x, y);
        let e = minus(&mut b, xy, 1.0);
        let sy = b.sqrt(y);
        let s = b.add(x, sy);
        let g = minus(&mut b, s, 3.0);
        let sys = b.system(vec![e], vec![g]);
        let mut bx = IBox::new(&[-4.0, -4.0], &[4.0, 4.0]);
        assert_eq!(
            Fixpoint::new(Hc4::new(&sys)).contract(&mut bx),
            Outcome::Nonempty
        );
        for i in 1..400 {
            let xv = 0.25 + 3.75 * i as f64 / 400.0;
            let yv = 1.0 / xv;
            if xv + yv.sqrt() <= 3.0 {
                assert!(bx.contains(&[xv, yv]), "{xv} {bx:?}");
            }
        }
        // y >= 0 is implied by sqrt, x > 0 by x y = 1.
        assert!(bx.0[1].inf() >= 0.0 && bx.0[0].inf() >= 0.0);
    }
}
