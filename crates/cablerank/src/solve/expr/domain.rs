//! The domain verdicts of the strict evaluation ([`super::System::forward_strict`]): for
//! each partial operation, whether it is proven defined on the whole input box, possibly
//! undefined on part of it, or undefined on all of it, and why ([`Fault`]).
//! May depend on: `interval`.

use super::Op;
use crate::interval::{pt, Interval};

/// Why an operation may leave its domain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Fault {
    /// A division by zero.
    DivisionByZero,
    /// A negative integer power of zero.
    NegativePowerOfZero,
    /// A real power with a positive exponent, of a negative number.
    PowerOfNegative,
    /// A real power of a number `<= 0`.
    PowerOfNonPositive,
    /// The logarithm of a number `<= 0`.
    LogOfNonPositive,
    /// The square root of a negative number.
    SqrtOfNegative,
    /// `tan` at a pole (an odd multiple of pi/2).
    TanPole,
    /// A function of an empty argument.
    EmptyArgument,
}

/// The domain status of a node: the worst verdict among its operation and its operands,
/// naming the node whose operation failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// Every operation is proven defined on the whole input box.
    Defined,
    /// The operation of `node` may be undefined on part of the box (the value is `ENTIRE`).
    Partly { node: usize, fault: Fault },
    /// The operation of `node` is undefined on the whole box (the value is `EMPTY`).
    Undefined { node: usize, fault: Fault },
}

impl Status {
    pub fn is_defined(&self) -> bool {
        matches!(self, Status::Defined)
    }

    fn rank(&self) -> u8 {
        match self {
            Status::Defined => 0,
            Status::Partly { .. } => 1,
            Status::Undefined { .. } => 2,
        }
    }

    /// The worse of two (the first one on ties).
    pub fn worst(self, other: Status) -> Status {
        if other.rank() > self.rank() {
            other
        } else {
            self
        }
    }
}

/// `Undefined` where the operation is proven undefined on the whole box (`undefined`),
/// else `Defined` where proven defined on it (`defined`), else `Partly`.
fn verdict(undefined: bool, defined: bool, node: usize, fault: Fault) -> Status {
    if undefined {
        Status::Undefined { node, fault }
    } else if defined {
        Status::Defined
    } else {
        Status::Partly { node, fault }
    }
}

/// The verdict of an operation defined where its operand `x` is not 0: undefined where `x`
/// is empty or `[0, 0]`.
fn nonzero(x: Interval, node: usize, fault: Fault) -> Status {
    let zero = x.is_empty() || (x.inf() == 0.0 && x.sup() == 0.0);
    verdict(zero, !x.contains(0.0), node, fault)
}

/// The verdict of the operation `op` of `node` alone, its operands enclosed by `arg` and
/// its constants by `constant`.
pub(super) fn own_status(
    op: Op,
    node: usize,
    arg: impl Fn(super::Expr) -> Interval,
    constant: impl Fn(u32) -> Interval,
) -> Status {
    match op {
        Op::Div(_, b) => nonzero(arg(b), node, Fault::DivisionByZero),
        Op::Powi(a, n) if n < 0 => nonzero(arg(a), node, Fault::NegativePowerOfZero),
        Op::PowConst(a, k) => {
            let (x, y) = (arg(a), constant(k));
            // y > 0: defined for x >= 0 (0^y = 0); otherwise for x > 0.
            let positive = y.inf() > 0.0;
            let fault = if positive {
                Fault::PowerOfNegative
            } else {
                Fault::PowerOfNonPositive
            };
            verdict(
                x.is_empty() || x.sup() < 0.0 || (!positive && x.sup() <= 0.0),
                x.inf() > 0.0 || (positive && x.inf() >= 0.0),
                node,
                fault,
            )
        }
        Op::Pow(a, _) => {
            let x = arg(a);
            verdict(
                x.is_empty() || x.sup() <= 0.0,
                x.inf() > 0.0,
                node,
                Fault::PowerOfNonPositive,
            )
        }
        Op::Sqrt(a) | Op::Sin(a) | Op::Cos(a) | Op::Tan(a) | Op::Exp(a) | Op::Log(a) => {
            function_status(op, arg(a), node)
        }
        _ => Status::Defined,
    }
}

/// The verdict of a function of one argument `x`.
fn function_status(op: Op, x: Interval, node: usize) -> Status {
    if x.is_empty() {
        return Status::Undefined {
            node,
            fault: Fault::EmptyArgument,
        };
    }
    match op {
        Op::Log(_) => verdict(x.sup() <= 0.0, x.inf() > 0.0, node, Fault::LogOfNonPositive),
        Op::Sqrt(_) => verdict(x.sup() < 0.0, x.inf() >= 0.0, node, Fault::SqrtOfNegative),
        Op::Tan(_) => {
            // Poles at (k + 1/2) pi: x is free of them when y = x/pi - 1/2 lies strictly
            // between two consecutive integers (y enclosed outward, so this is proven).
            let free = x.inf().is_finite() && x.sup().is_finite() && {
                let y = x / Interval::PI - pt(0.5);
                let k = y.inf().floor();
                y.inf() > k && y.sup() < k + 1.0
            };
            verdict(false, free, node, Fault::TanPole)
        }
        _ => Status::Defined,
    }
}
