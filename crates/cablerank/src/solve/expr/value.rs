//! The values an expression graph is evaluated over: the [`Value`] trait (one method per
//! operation) and its implementations for `f64` (guidance only; NaN outside a domain),
//! [`Interval`] (an enclosure, inari's operations: outside a domain, the part of the value
//! on it) and [`Jet`] (interval value and first derivatives). [`Enclosure`] is what the
//! strict evaluation of paths needs on top: the interval enclosing the value, and the
//! values standing for "possibly undefined" (`ENTIRE`) and "undefined" (`EMPTY`).
//! May depend on: `interval`.

use crate::interval::{pt, Interval};

/// A value type the graph is evaluated over: each method is the operation of the
/// [`super::Op`] of the same name.
pub trait Value: Copy {
    /// An interval constant, and the double it stands for in floating-point evaluation.
    fn constant(x: Interval, guide: f64) -> Self;
    fn add(self, b: Self) -> Self;
    fn sub(self, b: Self) -> Self;
    fn mul(self, b: Self) -> Self;
    fn div(self, b: Self) -> Self;
    fn neg(self) -> Self;
    fn sqr(self) -> Self;
    fn sqrt(self) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    fn tan(self) -> Self;
    fn exp(self) -> Self;
    fn log(self) -> Self;
    fn powi(self, n: i32) -> Self;
    /// `self^y` for a constant `y` (not an integer), `guide` its double.
    fn pow_const(self, y: Interval, guide: f64) -> Self;
    fn pow(self, y: Self) -> Self;
}

/// A value with an interval enclosure, for the strict evaluation (domain tracking).
pub trait Enclosure: Value {
    /// The interval enclosing the value.
    fn enclosure(&self) -> Interval;
    /// The value of an operation possibly undefined on part of the box.
    fn entire() -> Self;
    /// The value of an operation undefined on the whole box.
    fn empty() -> Self;
    /// Whether `sin` and `cos` of one operand are best computed together (the derivative
    /// of either needs both): the strict evaluation then computes them once per operand.
    const PAIRED_TRIG: bool = false;
    /// `(sin, cos)` of the value.
    fn sin_cos(self) -> (Self, Self) {
        (self.sin(), self.cos())
    }
}

/// Integer power with `sqr` for squares (a non-negative enclosure).
pub(super) fn powi(x: Interval, n: i32) -> Interval {
    match n {
        0 => pt(1.0),
        1 => x,
        2 => x.sqr(),
        _ => x.powi(n),
    }
}

/// The operations `f64` and [`Interval`] share by name: the arithmetic operators and the
/// elementary functions.
macro_rules! shared_operations {
    ($t:ty) => {
        fn add(self, b: $t) -> $t {
            self + b
        }
        fn sub(self, b: $t) -> $t {
            self - b
        }
        fn mul(self, b: $t) -> $t {
            self * b
        }
        fn div(self, b: $t) -> $t {
            self / b
        }
        fn neg(self) -> $t {
            -self
        }
        fn sqrt(self) -> $t {
            <$t>::sqrt(self)
        }
        fn sin(self) -> $t {
            <$t>::sin(self)
        }
        fn cos(self) -> $t {
            <$t>::cos(self)
        }
        fn tan(self) -> $t {
            <$t>::tan(self)
        }
        fn exp(self) -> $t {
            <$t>::exp(self)
        }
        fn log(self) -> $t {
            self.ln()
        }
    };
}

/// Guidance only: rounding errors are not accounted for; NaN outside a domain.
impl Value for f64 {
    shared_operations!(f64);
    fn constant(_: Interval, guide: f64) -> f64 {
        guide
    }
    fn sqr(self) -> f64 {
        self * self
    }
    fn powi(self, n: i32) -> f64 {
        f64::powi(self, n)
    }
    fn pow_const(self, _: Interval, y: f64) -> f64 {
        if self < 0.0 {
            f64::NAN
        } else {
            self.powf(y)
        }
    }
    fn pow(self, y: f64) -> f64 {
        if self <= 0.0 {
            f64::NAN
        } else {
            self.powf(y)
        }
    }
}

/// inari's operations, rounded outward: an enclosure of the value on the domain.
impl Value for Interval {
    shared_operations!(Interval);
    fn constant(x: Interval, _: f64) -> Interval {
        x
    }
    fn sqr(self) -> Interval {
        Interval::sqr(self)
    }
    fn powi(self, n: i32) -> Interval {
        powi(self, n)
    }
    fn pow_const(self, y: Interval, _: f64) -> Interval {
        Interval::pow(self, y)
    }
    fn pow(self, y: Interval) -> Interval {
        Interval::pow(self, y)
    }
}

impl Enclosure for Interval {
    fn enclosure(&self) -> Interval {
        *self
    }
    fn entire() -> Interval {
        Interval::ENTIRE
    }
    fn empty() -> Interval {
        Interval::EMPTY
    }
}

/// A value with its partial derivatives with respect to the `N` variables, as intervals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jet<const N: usize> {
    pub v: Interval,
    pub d: [Interval; N],
}

impl<const N: usize> Jet<N> {
    pub fn constant(v: Interval) -> Jet<N> {
        Jet { v, d: [pt(0.0); N] }
    }
    /// The `k`-th variable at `v`.
    pub fn variable(v: Interval, k: usize) -> Jet<N> {
        let mut d = [pt(0.0); N];
        d[k] = pt(1.0);
        Jet { v, d }
    }
    /// The value `v` of a function whose derivative is `s` times the argument's.
    fn chain(&self, v: Interval, s: Interval) -> Jet<N> {
        Jet {
            v,
            d: self.d.map(|x| x * s),
        }
    }
}

/// Forward-mode differentiation over intervals: each derivative encloses the derivative
/// at every point of the box. Where a function is not differentiable (`sqrt` at 0, `x^y`
/// with `y < 1` at 0) the derivative enclosure is `ENTIRE`; the value stays tight.
impl<const N: usize> Value for Jet<N> {
    fn constant(x: Interval, _: f64) -> Jet<N> {
        Jet::constant(x)
    }
    fn add(self, q: Jet<N>) -> Jet<N> {
        Jet {
            v: self.v + q.v,
            d: std::array::from_fn(|k| self.d[k] + q.d[k]),
        }
    }
    fn sub(self, q: Jet<N>) -> Jet<N> {
        Jet {
            v: self.v - q.v,
            d: std::array::from_fn(|k| self.d[k] - q.d[k]),
        }
    }
    fn mul(self, q: Jet<N>) -> Jet<N> {
        let p = self;
        Jet {
            v: p.v * q.v,
            d: std::array::from_fn(|k| p.v * q.d[k] + p.d[k] * q.v),
        }
    }
    fn div(self, q: Jet<N>) -> Jet<N> {
        let p = self;
        let r = p.v / q.v;
        // (p/q)' = (p' - r q') / q
        let d = std::array::from_fn(|k| (p.d[k] - r * q.d[k]) / q.v);
        Jet { v: r, d }
    }
    fn neg(self) -> Jet<N> {
        Jet {
            v: -self.v,
            d: self.d.map(|q| -q),
        }
    }
    fn sqr(self) -> Jet<N> {
        self.chain(self.v.sqr(), pt(2.0) * self.v)
    }
    fn sqrt(self) -> Jet<N> {
        let r = self.v.sqrt();
        let d = if r.inf() > 0.0 {
            self.d.map(|q| q / (pt(2.0) * r))
        } else {
            [Interval::ENTIRE; N]
        };
        Jet { v: r, d }
    }
    fn sin(self) -> Jet<N> {
        self.chain(self.v.sin(), self.v.cos())
    }
    fn cos(self) -> Jet<N> {
        self.chain(self.v.cos(), -self.v.sin())
    }
    fn tan(self) -> Jet<N> {
        let t = self.v.tan();
        self.chain(t, pt(1.0) + t.sqr())
    }
    fn exp(self) -> Jet<N> {
        let e = self.v.exp();
        self.chain(e, e)
    }
    fn log(self) -> Jet<N> {
        Jet {
            v: self.v.ln(),
            d: self.d.map(|q| q / self.v),
        }
    }
    fn powi(self, n: i32) -> Jet<N> {
        match n {
            0 => Jet::constant(pt(1.0)),
            1 => self,
            // (p^n)' = n p^(n-1) p'
            _ => self.chain(powi(self.v, n), pt(n as f64) * powi(self.v, n - 1)),
        }
    }
    fn pow_const(self, y: Interval, _: f64) -> Jet<N> {
        let p = self;
        // (p^y)' = y p^(y-1) p'; unbounded at p = 0 when y < 1.
        let s = if p.v.inf() > 0.0 || (y - pt(1.0)).inf() > 0.0 {
            y * p.v.pow(y - pt(1.0))
        } else {
            Interval::ENTIRE
        };
        p.chain(p.v.pow(y), s)
    }
    fn pow(self, q: Jet<N>) -> Jet<N> {
        let p = self;
        let val = p.v.pow(q.v);
        // (p^q)' = p^q (q' log p + q p' / p)
        let lp = p.v.ln();
        let d = std::array::from_fn(|k| val * (q.d[k] * lp + q.v * p.d[k] / p.v));
        Jet { v: val, d }
    }
}

impl<const N: usize> Enclosure for Jet<N> {
    fn enclosure(&self) -> Interval {
        self.v
    }
    fn entire() -> Jet<N> {
        Jet {
            v: Interval::ENTIRE,
            d: [Interval::ENTIRE; N],
        }
    }
    fn empty() -> Jet<N> {
        Jet {
            v: Interval::EMPTY,
            d: [Interval::EMPTY; N],
        }
    }
    const PAIRED_TRIG: bool = true;
    fn sin_cos(self) -> (Jet<N>, Jet<N>) {
        let (s, c) = (self.v.sin(), self.v.cos());
        (self.chain(s, c), self.chain(c, -s))
    }
}
