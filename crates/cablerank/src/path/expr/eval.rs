//! Evaluation, by the engine's modes ([`crate::solve::expr`]): in `f64` (guidance only),
//! and strictly over intervals (an enclosure: every operation rounds outward) and interval
//! jets (forward-mode derivatives), each with the [`Domain`] status saying where (at which
//! column of the text, and why) an operation left its domain.
//! May depend on: `interval`, `solve::expr`.

use super::{Domain, Evaluation, Expr, Jet};
use crate::interval::Interval;
use crate::solve::expr::{Enclosure, Fault, Status};

/// The message of a domain fault.
fn problem(fault: Fault) -> &'static str {
    match fault {
        Fault::DivisionByZero => "a division by zero",
        Fault::NegativePowerOfZero => "a negative power of zero",
        Fault::PowerOfNegative => "a real power of a negative number",
        Fault::PowerOfNonPositive => "a real power of a number <= 0",
        Fault::LogOfNonPositive => "the logarithm of a number <= 0",
        Fault::SqrtOfNegative => "the square root of a negative number",
        Fault::TanPole => "tan at a pole (an odd multiple of pi/2)",
        Fault::EmptyArgument => "an empty argument",
    }
}

impl Expr {
    /// The domain status of the engine, placed in the text.
    fn domain(&self, s: Status) -> Domain {
        match s {
            Status::Defined => Domain::Defined,
            Status::Partly { node, fault } => Domain::Partly {
                column: self.cols[node],
                problem: problem(fault),
            },
            Status::Undefined { node, fault } => Domain::Undefined {
                column: self.cols[node],
                problem: problem(fault),
            },
        }
    }

    /// The strict evaluation over `x`: the outputs' values and the worst of their statuses.
    fn strict<V: Enclosure>(&self, x: &[V]) -> Evaluation<V> {
        let (mut v, mut s) = (Vec::new(), Vec::new());
        self.graph.forward_strict(x, &mut v, &mut s);
        let outputs = self.graph.equations();
        let status = outputs
            .iter()
            .fold(Status::Defined, |d, o| d.worst(s[o.index()]));
        Evaluation {
            values: outputs.iter().map(|o| v[o.index()]).collect(),
            domain: self.domain(status),
        }
    }

    /// Floating-point values (guidance only; NaN outside the domain).
    pub fn eval_f64(&self, x: &[f64]) -> Vec<f64> {
        let mut v = Vec::new();
        self.graph.eval_equations_f64(x, &mut v)
    }

    /// Enclosures of the outputs over the box `x` (one interval per variable).
    pub fn eval(&self, x: &[Interval]) -> Evaluation<Interval> {
        self.strict(x)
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
        let jets: [Jet<N>; N] = std::array::from_fn(|k| Jet::variable(x[k], k));
        self.strict(&jets)
    }
}
