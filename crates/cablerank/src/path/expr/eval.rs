//! Evaluation of the tape: in `f64` (guidance only), over intervals (an enclosure: every
//! operation rounds outward), and over interval jets (forward-mode derivatives), each with
//! the [`Domain`] status saying where an operation left its domain.
//! May depend on: `interval`.

use super::compile::Op;
use super::{Domain, Evaluation, Expr, Func, Jet};
use crate::interval::{pt, Interval};

impl Expr {
    /// The outputs' values among the nodes' `v`, and the worst of their domains `dom`.
    fn evaluation<T: Copy>(&self, v: &[T], dom: &[Domain]) -> Evaluation<T> {
        let mut domain = Domain::Defined;
        for &o in &self.outputs {
            domain = domain.worst(&dom[o]);
        }
        Evaluation {
            values: self.outputs.iter().map(|&o| v[o]).collect(),
            domain,
        }
    }

    /// Floating-point values (guidance only; NaN outside the domain).
    pub fn eval_f64(&self, x: &[f64]) -> Vec<f64> {
        let mut v = vec![0.0; self.ops.len()];
        for (i, op) in self.ops.iter().enumerate() {
            v[i] = match *op {
                Op::Const(_, f) => f,
                Op::Var(k) => x[k],
                Op::Neg(a) => -v[a],
                Op::Add(a, b) => v[a] + v[b],
                Op::Sub(a, b) => v[a] - v[b],
                Op::Mul(a, b) => v[a] * v[b],
                Op::Div(a, b) => v[a] / v[b],
                Op::Powi(a, n) => v[a].powi(n),
                Op::PowConst(a, _, y) => {
                    if v[a] < 0.0 {
                        f64::NAN
                    } else {
                        v[a].powf(y)
                    }
                }
                Op::Pow(a, b) => {
                    if v[a] <= 0.0 {
                        f64::NAN
                    } else {
                        v[a].powf(v[b])
                    }
                }
                Op::Call(f, a) => {
                    let u = v[a];
                    match f {
                        Func::Sin => u.sin(),
                        Func::Cos => u.cos(),
                        Func::Tan => u.tan(),
                        Func::Exp => u.exp(),
                        Func::Log => u.ln(),
                        Func::Sqrt => u.sqrt(),
                    }
                }
            };
        }
        self.outputs.iter().map(|&o| v[o]).collect()
    }

    /// Enclosures of the outputs over the box `x` (one interval per variable).
    pub fn eval(&self, x: &[Interval]) -> Evaluation<Interval> {
        let mut v = vec![pt(0.0); self.ops.len()];
        let mut dom = vec![Domain::Defined; self.ops.len()];
        for (i, op) in self.ops.iter().enumerate() {
            let col = self.cols[i];
            let (val, d): (Interval, Domain) = match *op {
                Op::Const(c, _) => (c, Domain::Defined),
                Op::Var(k) => (x[k], Domain::Defined),
                Op::Neg(a) => (-v[a], dom[a]),
                Op::Add(a, b) => (v[a] + v[b], dom[a].worst(&dom[b])),
                Op::Sub(a, b) => (v[a] - v[b], dom[a].worst(&dom[b])),
                Op::Mul(a, b) => (v[a] * v[b], dom[a].worst(&dom[b])),
                Op::Div(a, b) => {
                    let d = dom[a].worst(&dom[b]).worst(&div_domain(v[b], col));
                    (v[a] / v[b], d)
                }
                Op::Powi(a, n) => (powi(v[a], n), dom[a].worst(&powi_domain(v[a], n, col))),
                Op::PowConst(a, y, _) => {
                    (v[a].pow(y), dom[a].worst(&pow_const_domain(v[a], y, col)))
                }
                Op::Pow(a, b) => (
                    v[a].pow(v[b]),
                    dom[a].worst(&dom[b]).worst(&pow_domain(v[a], col)),
                ),
                Op::Call(f, a) => {
                    let u = v[a];
                    let r = match f {
                        Func::Sin => u.sin(),
                        Func::Cos => u.cos(),
                        Func::Tan => u.tan(),
                        Func::Exp => u.exp(),
                        Func::Log => u.ln(),
                        Func::Sqrt => u.sqrt(),
                    };
                    (r, dom[a].worst(&call_domain(f, u, col)))
                }
            };
            v[i] = match d {
                Domain::Defined => val,
                Domain::Partly { .. } => Interval::ENTIRE,
                Domain::Undefined { .. } => Interval::EMPTY,
            };
            dom[i] = d;
        }
        self.evaluation(&v, &dom)
    }

    /// Enclosures of the outputs and of their partial derivatives over the box `x`
    /// (forward mode). Where a function is not differentiable (`sqrt` at 0, `x^y` with
    /// `y < 1` at 0) the derivative enclosure is `ENTIRE`; the value stays tight.
    pub fn eval_jet<const N: usize>(&self, x: &[Interval; N]) -> Evaluation<Jet<N>> {
        assert_eq!(
            N,
            self.vars.len(),
            "eval_jet: {} variables expected",
            self.vars.len()
        );
        let mut v: Vec<Jet<N>> = vec![Jet::constant(pt(0.0)); self.ops.len()];
        let mut dom = vec![Domain::Defined; self.ops.len()];
        // sin and cos of a node's value, computed once (both are needed by either's jet).
        let mut trig: Vec<Option<(Interval, Interval)>> = vec![None; self.ops.len()];
        for (i, op) in self.ops.iter().enumerate() {
            let col = self.cols[i];
            let (val, d): (Jet<N>, Domain) = match *op {
                Op::Const(c, _) => (Jet::constant(c), Domain::Defined),
                Op::Var(k) => (Jet::variable(x[k], k), Domain::Defined),
                Op::Neg(a) => (
                    Jet {
                        v: -v[a].v,
                        d: v[a].d.map(|q| -q),
                    },
                    dom[a],
                ),
                Op::Add(a, b) => {
                    let (p, q) = (v[a], v[b]);
                    (
                        Jet {
                            v: p.v + q.v,
                            d: std::array::from_fn(|k| p.d[k] + q.d[k]),
                        },
                        dom[a].worst(&dom[b]),
                    )
                }
                Op::Sub(a, b) => {
                    let (p, q) = (v[a], v[b]);
                    (
                        Jet {
                            v: p.v - q.v,
                            d: std::array::from_fn(|k| p.d[k] - q.d[k]),
                        },
                        dom[a].worst(&dom[b]),
                    )
                }
                Op::Mul(a, b) => {
                    let (p, q) = (v[a], v[b]);
                    (
                        Jet {
                            v: p.v * q.v,
                            d: std::array::from_fn(|k| p.v * q.d[k] + p.d[k] * q.v),
                        },
                        dom[a].worst(&dom[b]),
                    )
                }
                Op::Div(a, b) => {
                    let (p, q) = (v[a], v[b]);
                    let r = p.v / q.v;
                    // (p/q)' = (p' - r q') / q
                    let d = std::array::from_fn(|k| (p.d[k] - r * q.d[k]) / q.v);
                    (
                        Jet { v: r, d },
                        dom[a].worst(&dom[b]).worst(&div_domain(q.v, col)),
                    )
                }
                Op::Powi(a, n) => {
                    let p = v[a];
                    let jet = match n {
                        0 => Jet::constant(pt(1.0)),
                        1 => p,
                        _ => {
                            // (p^n)' = n p^(n-1) p'
                            let s = pt(n as f64) * powi(p.v, n - 1);
                            Jet {
                                v: powi(p.v, n),
                                d: p.map_d(s),
                            }
                        }
                    };
                    (jet, dom[a].worst(&powi_domain(p.v, n, col)))
                }
                Op::PowConst(a, y, _) => {
                    let p = v[a];
                    let val = p.v.pow(y);
                    // (p^y)' = y p^(y-1) p'; unbounded at p = 0 when y < 1.
                    let s = if p.v.inf() > 0.0 || (y - pt(1.0)).inf() > 0.0 {
                        y * p.v.pow(y - pt(1.0))
                    } else {
                        Interval::ENTIRE
                    };
                    (
                        Jet {
                            v: val,
                            d: p.map_d(s),
                        },
                        dom[a].worst(&pow_const_domain(p.v, y, col)),
                    )
                }
                Op::Pow(a, b) => {
                    let (p, q) = (v[a], v[b]);
                    let val = p.v.pow(q.v);
                    // (p^q)' = p^q (q' log p + q p' / p)
                    let lp = p.v.ln();
                    let d = std::array::from_fn(|k| val * (q.d[k] * lp + q.v * p.d[k] / p.v));
                    (
                        Jet { v: val, d },
                        dom[a].worst(&dom[b]).worst(&pow_domain(p.v, col)),
                    )
                }
                Op::Call(f, a) => {
                    let p = v[a];
                    let jet = match f {
                        Func::Sin | Func::Cos => {
                            let (s, c) = *trig[a].get_or_insert_with(|| (p.v.sin(), p.v.cos()));
                            if f == Func::Sin {
                                Jet {
                                    v: s,
                                    d: p.map_d(c),
                                }
                            } else {
                                Jet {
                                    v: c,
                                    d: p.map_d(-s),
                                }
                            }
                        }
                        Func::Tan => {
                            let t = p.v.tan();
                            Jet {
                                v: t,
                                d: p.map_d(pt(1.0) + t.sqr()),
                            }
                        }
                        Func::Exp => {
                            let e = p.v.exp();
                            Jet {
                                v: e,
                                d: p.map_d(e),
                            }
                        }
                        Func::Log => Jet {
                            v: p.v.ln(),
                            d: p.d.map(|q| q / p.v),
                        },
                        Func::Sqrt => {
                            let r = p.v.sqrt();
                            let d = if r.inf() > 0.0 {
                                p.d.map(|q| q / (pt(2.0) * r))
                            } else {
                                [Interval::ENTIRE; N]
                            };
                            Jet { v: r, d }
                        }
                    };
                    (jet, dom[a].worst(&call_domain(f, p.v, col)))
                }
            };
            v[i] = match d {
                Domain::Defined => val,
                Domain::Partly { .. } => Jet::entire(),
                Domain::Undefined { .. } => Jet::empty(),
            };
            dom[i] = d;
        }
        self.evaluation(&v, &dom)
    }
}

/// Integer power with `sqr` for squares (non-negative enclosure).
fn powi(x: Interval, n: i32) -> Interval {
    match n {
        0 => pt(1.0),
        1 => x,
        2 => x.sqr(),
        _ => x.powi(n),
    }
}

/// `Undefined` where the operation is proven undefined on the whole box (`undefined`),
/// else `Defined` where proven defined on it (`defined`), else `Partly`, with `problem`.
fn verdict(undefined: bool, defined: bool, column: usize, problem: &'static str) -> Domain {
    if undefined {
        Domain::Undefined { column, problem }
    } else if defined {
        Domain::Defined
    } else {
        Domain::Partly { column, problem }
    }
}

fn div_domain(den: Interval, column: usize) -> Domain {
    let zero = den.is_empty() || (den.inf() == 0.0 && den.sup() == 0.0);
    verdict(zero, !den.contains(0.0), column, "a division by zero")
}

fn powi_domain(x: Interval, n: i32, column: usize) -> Domain {
    if n >= 0 {
        return Domain::Defined;
    }
    let zero = x.is_empty() || (x.inf() == 0.0 && x.sup() == 0.0);
    verdict(zero, !x.contains(0.0), column, "a negative power of zero")
}

fn pow_const_domain(x: Interval, y: Interval, column: usize) -> Domain {
    // y > 0: defined for x >= 0 (0^y = 0); otherwise for x > 0.
    let positive = y.inf() > 0.0;
    let problem = if positive {
        "a real power of a negative number"
    } else {
        "a real power of a number <= 0"
    };
    verdict(
        x.is_empty() || x.sup() < 0.0 || (!positive && x.sup() <= 0.0),
        x.inf() > 0.0 || (positive && x.inf() >= 0.0),
        column,
        problem,
    )
}

fn pow_domain(x: Interval, column: usize) -> Domain {
    let problem = "a real power of a number <= 0";
    verdict(
        x.is_empty() || x.sup() <= 0.0,
        x.inf() > 0.0,
        column,
        problem,
    )
}

fn call_domain(f: Func, x: Interval, column: usize) -> Domain {
    if x.is_empty() {
        return Domain::Undefined {
            column,
            problem: "an empty argument",
        };
    }
    match f {
        Func::Sin | Func::Cos | Func::Exp => Domain::Defined,
        Func::Log => verdict(
            x.sup() <= 0.0,
            x.inf() > 0.0,
            column,
            "the logarithm of a number <= 0",
        ),
        Func::Sqrt => verdict(
            x.sup() < 0.0,
            x.inf() >= 0.0,
            column,
            "the square root of a negative number",
        ),
        Func::Tan => {
            // Poles at (k + 1/2) pi: x is free of them when y = x/pi - 1/2 lies strictly
            // between two consecutive integers (y enclosed outward, so this is proven).
            if !(x.inf().is_finite() && x.sup().is_finite()) {
                return Domain::Partly {
                    column,
                    problem: "tan at a pole (an odd multiple of pi/2)",
                };
            }
            let y = x / Interval::PI - pt(0.5);
            let k = y.inf().floor();
            if y.inf() > k && y.sup() < k + 1.0 {
                Domain::Defined
            } else {
                Domain::Partly {
                    column,
                    problem: "tan at a pole (an odd multiple of pi/2)",
                }
            }
        }
    }
}
