//! The compiler: the syntax trees into one graph of the expression engine
//! ([`crate::solve::expr`]), every operation exactly as written (no simplification, so that
//! the evaluation follows the text), common subexpressions merged, with the column of each
//! node for domain messages; a constant exponent is evaluated once, rigorously, to choose
//! between an integer power and a real power.
//! May depend on: `error`, `interval`, `solve::expr`, the parser.

use super::lexer::syntax;
use super::parser::Node;
use super::{Expr, Func};
use crate::error::Result;
use crate::solve::expr::{Builder, Expr as Id, Op};

pub(super) struct Compiler<'a> {
    b: Builder,
    /// Column of each node of `b` in the text.
    cols: Vec<usize>,
    option: &'a str,
}

impl<'a> Compiler<'a> {
    /// An empty graph in `n_vars` variables; `option` names the input in error messages.
    pub(super) fn new(n_vars: usize, option: &'a str) -> Compiler<'a> {
        Compiler {
            b: Builder::new(n_vars),
            cols: Vec::new(),
            option,
        }
    }

    /// The program of one expression without variables (an exponent, the end of a range),
    /// to be evaluated once.
    pub(super) fn constant(node: &Node, option: &str) -> Result<Expr> {
        let mut c = Compiler::new(0, option);
        let root = c.compile(node)?;
        Ok(c.finish("", &[], vec![root], vec![false]))
    }

    /// The compiled expressions: `outputs` (their nodes) of `text` in the variables `vars`.
    pub(super) fn finish(
        self,
        text: &str,
        vars: &[&str],
        outputs: Vec<Id>,
        varying: Vec<bool>,
    ) -> Expr {
        Expr {
            text: text.to_string(),
            vars: vars.iter().map(|s| s.to_string()).collect(),
            graph: self.b.system(outputs, vec![]),
            cols: self.cols,
            varying,
        }
    }

    /// The node `e` just returned by the builder, at column `col` if it is new (a merged
    /// subexpression keeps the column of its first occurrence).
    fn at(&mut self, e: Id, col: usize) -> Id {
        if e.index() == self.cols.len() {
            self.cols.push(col);
        }
        e
    }

    fn push(&mut self, op: Op, col: usize) -> Id {
        let e = self.b.exact(op);
        self.at(e, col)
    }

    pub(super) fn compile(&mut self, n: &Node) -> Result<Id> {
        Ok(match n {
            Node::Const { value, f } => {
                let e = self.b.cst_guided(*value, *f);
                self.at(e, 0)
            }
            Node::Var(k) => self.push(Op::Var(*k as u32), 0),
            Node::Neg(a) => {
                let a = self.compile(a)?;
                self.push(Op::Neg(a), 0)
            }
            Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b, _) => {
                let (a, b) = (self.compile(a)?, self.compile(b)?);
                let (op, col) = match n {
                    Node::Add(..) => (Op::Add(a, b), 0),
                    Node::Sub(..) => (Op::Sub(a, b), 0),
                    Node::Mul(..) => (Op::Mul(a, b), 0),
                    Node::Div(_, _, col) => (Op::Div(a, b), *col),
                    _ => unreachable!(),
                };
                self.push(op, col)
            }
            Node::Call(f, a, col) => {
                let a = self.compile(a)?;
                let op = match f {
                    Func::Sin => Op::Sin(a),
                    Func::Cos => Op::Cos(a),
                    Func::Tan => Op::Tan(a),
                    Func::Exp => Op::Exp(a),
                    Func::Log => Op::Log(a),
                    Func::Sqrt => Op::Sqrt(a),
                };
                self.push(op, *col)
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
                    let k = self.b.constant_slot(y, yf);
                    self.push(Op::PowConst(ai, k), *col)
                }
            }
        })
    }
}
