//! The compiled program: a tape of operations shared by every output, with common
//! subexpressions merged (hash-consing); a constant exponent is evaluated once, rigorously,
//! to choose between an integer power and a real power.
//! May depend on: `error`, `interval`, the parser.

use super::lexer::syntax;
use super::parser::Node;
use super::{Expr, Func};
use crate::error::Result;
use crate::interval::Interval;
use std::collections::HashMap;

#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Op {
    Const(Interval, f64),
    Var(usize),
    Neg(usize),
    Add(usize, usize),
    Sub(usize, usize),
    Mul(usize, usize),
    Div(usize, usize),
    /// Integer power.
    Powi(usize, i32),
    /// Real power with a constant exponent (not an integer).
    PowConst(usize, Interval, f64),
    /// Real power `x^y = exp(y log x)`.
    Pow(usize, usize),
    Call(Func, usize),
}

#[derive(Debug, Clone, PartialEq, Eq, Hash)]
enum Key {
    Const(u64, u64, u64),
    Var(usize),
    Neg(usize),
    Add(usize, usize),
    Sub(usize, usize),
    Mul(usize, usize),
    Div(usize, usize),
    Powi(usize, i32),
    PowConst(usize, u64, u64),
    Pow(usize, usize),
    Call(Func, usize),
}

fn key(op: &Op) -> Key {
    match *op {
        Op::Const(v, f) => Key::Const(v.inf().to_bits(), v.sup().to_bits(), f.to_bits()),
        Op::Var(k) => Key::Var(k),
        Op::Neg(a) => Key::Neg(a),
        Op::Add(a, b) => Key::Add(a, b),
        Op::Sub(a, b) => Key::Sub(a, b),
        Op::Mul(a, b) => Key::Mul(a, b),
        Op::Div(a, b) => Key::Div(a, b),
        Op::Powi(a, n) => Key::Powi(a, n),
        Op::PowConst(a, v, _) => Key::PowConst(a, v.inf().to_bits(), v.sup().to_bits()),
        Op::Pow(a, b) => Key::Pow(a, b),
        Op::Call(f, a) => Key::Call(f, a),
    }
}

pub(super) struct Compiler<'a> {
    pub(super) ops: Vec<Op>,
    pub(super) cols: Vec<usize>,
    seen: HashMap<Key, usize>,
    option: &'a str,
}

impl<'a> Compiler<'a> {
    /// An empty tape; `option` names the input in error messages.
    pub(super) fn new(option: &'a str) -> Compiler<'a> {
        Compiler {
            ops: Vec::new(),
            cols: Vec::new(),
            seen: HashMap::new(),
            option,
        }
    }

    /// The program of one expression without variables (an exponent, the end of a range),
    /// to be evaluated once.
    pub(super) fn constant(node: &Node, option: &str) -> Result<Expr> {
        let mut c = Compiler::new(option);
        let root = c.compile(node)?;
        Ok(Expr {
            text: String::new(),
            vars: Vec::new(),
            ops: c.ops,
            cols: c.cols,
            outputs: vec![root],
            varying: vec![false],
        })
    }

    fn push(&mut self, op: Op, col: usize) -> usize {
        let k = key(&op);
        if let Some(&i) = self.seen.get(&k) {
            return i;
        }
        self.ops.push(op);
        self.cols.push(col);
        self.seen.insert(k, self.ops.len() - 1);
        self.ops.len() - 1
    }

    pub(super) fn compile(&mut self, n: &Node) -> Result<usize> {
        Ok(match n {
            Node::Const { value, f } => self.push(Op::Const(*value, *f), 0),
            Node::Var(k) => self.push(Op::Var(*k), 0),
            Node::Neg(a) => {
                let a = self.compile(a)?;
                self.push(Op::Neg(a), 0)
            }
            Node::Add(a, b) => {
                let (a, b) = (self.compile(a)?, self.compile(b)?);
                self.push(Op::Add(a, b), 0)
            }
            Node::Sub(a, b) => {
                let (a, b) = (self.compile(a)?, self.compile(b)?);
                self.push(Op::Sub(a, b), 0)
            }
            Node::Mul(a, b) => {
                let (a, b) = (self.compile(a)?, self.compile(b)?);
                self.push(Op::Mul(a, b), 0)
            }
            Node::Div(a, b, col) => {
                let (a, b) = (self.compile(a)?, self.compile(b)?);
                self.push(Op::Div(a, b), *col)
            }
            Node::Call(f, a, col) => {
                let a = self.compile(a)?;
                self.push(Op::Call(*f, a), *col)
            }
            Node::Pow(a, b, col) => {
                let ai = self.compile(a)?;
                if b.has_var() {
                    let bi = self.compile(b)?;
                    return Ok(self.push(Op::Pow(ai, bi), *col));
                }
                // A constant exponent: evaluate it once (rigorously).
                let prog = Compiler::constant(b, self.option)?;
                let e = prog.eval(&[]);
                if !e.domain.is_defined() {
                    return Err(syntax(
                        self.option,
                        *col + 1,
                        format!("the exponent is undefined ({})", e.domain),
                    ));
                }
                let y = e.values[0];
                let yf = prog.eval_f64(&[])[0];
                if y.is_singleton() && y.inf() == y.inf().round() && y.inf().abs() <= 1024.0 {
                    self.push(Op::Powi(ai, y.inf() as i32), *col)
                } else {
                    self.push(Op::PowConst(ai, y, yf), *col)
                }
            }
        })
    }
}
