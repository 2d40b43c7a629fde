//! The expression language of analytic paths and surfaces, and its rigorous evaluation.
//!
//! Grammar (usual precedence; `^` binds tighter than unary minus and is right-associative,
//! so `-t^2 = -(t^2)` and `2^3^2 = 2^9`):
//!
//! ```text
//! list   := expr (',' expr)*
//! expr   := term (('+' | '-') term)*
//! term   := unary (('*' | '/') unary)*
//! unary  := ('-' | '+') unary | power
//! power  := atom ('^' unary)?
//! atom   := number | 'pi' | variable | function '(' expr ')' | '(' expr ')'
//! ```
//!
//! Numbers are decimal (`2`, `0.5`, `.5`, `1e-3`); each is enclosed by the tightest interval
//! containing the decimal value (inari's correctly rounded parser), so `0.1` means one tenth,
//! not the nearest double. Functions: `sin cos tan exp log sqrt` (`log` is the natural
//! logarithm). An exponent without variables that evaluates to an integer is an integer
//! power (`t^2`, `t^-1`: defined for negative bases); any other exponent is a real power
//! `x^y = exp(y log x)`, defined for `x > 0` (and `x >= 0` when `y` is a positive constant).
//!
//! Evaluation over intervals is an enclosure (inari rounds every bound outward, and its
//! elementary functions are correctly rounded outward), optionally with forward-mode
//! derivatives ([`Jet`]). A domain error cannot give a wrong answer: where an operation is
//! applied outside its domain on part of the input box the result is `ENTIRE`, where on all
//! of it the result is `EMPTY`, and the [`Domain`] of the evaluation says which operation
//! (and at which column of the text) failed. Plain `f64` evaluation is for guidance only.
//!
//! One engine: this module holds only the language. The text compiles into a graph of
//! [`crate::solve::expr`] (the solver's expression engine, each operation taken exactly as
//! written, common subexpressions merged) and is evaluated by its modes: `f64`, and the
//! strict evaluation over intervals and jets, whose [`crate::solve::expr::Status`] names
//! the failing node; this module maps it to the column of the text and the message.
//!
//! Layout: `lexer` cuts the text into tokens, `parser` builds the syntax tree (recursive
//! descent, depth-limited), `compile` turns the trees into one graph, `eval` runs the
//! engine's evaluations and states where a domain was left (column and message); `range`
//! parses parameter ranges `a:b`. This file holds the public types.
//! May depend on: `error`, `interval`, `solve::expr`.

mod compile;
mod eval;
mod lexer;
mod parser;
mod range;
#[cfg(test)]
mod tests;

pub use parser::{MAX_DEPTH, MAX_NESTING};
pub use range::{parse_closed_range, parse_range};

pub use crate::solve::expr::Jet;

use crate::error::{Error, Result};
use crate::solve::expr::System;
use compile::Compiler;
use parser::parse_nodes;
use std::fmt;

/// The elementary functions of the language.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Func {
    Sin,
    Cos,
    Tan,
    Exp,
    Log,
    Sqrt,
}

impl Func {
    const ALL: [(&'static str, Func); 6] = [
        ("sin", Func::Sin),
        ("cos", Func::Cos),
        ("tan", Func::Tan),
        ("exp", Func::Exp),
        ("log", Func::Log),
        ("sqrt", Func::Sqrt),
    ];

    fn from_name(s: &str) -> Option<Func> {
        Func::ALL.iter().find(|(n, _)| *n == s).map(|(_, f)| *f)
    }

    /// The name in the language.
    pub fn name(&self) -> &'static str {
        Func::ALL
            .iter()
            .find(|(_, f)| f == self)
            .map(|(n, _)| *n)
            .unwrap_or("?")
    }
}

/// Where an evaluation left the domain of an operation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Domain {
    /// Every operation is proven defined on the whole input box.
    Defined,
    /// Some operation may be undefined on part of the box (the result is `ENTIRE`).
    Partly {
        column: usize,
        problem: &'static str,
    },
    /// Some operation is undefined on the whole box (the result is `EMPTY`).
    Undefined {
        column: usize,
        problem: &'static str,
    },
}

impl Domain {
    pub fn is_defined(&self) -> bool {
        matches!(self, Domain::Defined)
    }
}

impl fmt::Display for Domain {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Domain::Defined => write!(f, "defined"),
            Domain::Partly { column, problem } => write!(f, "column {column}: possibly {problem}"),
            Domain::Undefined { column, problem } => write!(f, "column {column}: {problem}"),
        }
    }
}

/// The result of an interval evaluation: one enclosure per output, and the domain status
/// (when it is not [`Domain::Defined`], the affected outputs are `ENTIRE` or `EMPTY`).
#[derive(Debug, Clone)]
pub struct Evaluation<T> {
    pub values: Vec<T>,
    pub domain: Domain,
}

/// Parsed and compiled expressions over named variables: one or more outputs sharing one
/// graph (its equations are the outputs).
#[derive(Debug, Clone)]
pub struct Expr {
    text: String,
    vars: Vec<String>,
    graph: System,
    /// Column of each node in the text (for domain messages).
    cols: Vec<usize>,
    /// Per output: does it depend on some variable?
    varying: Vec<bool>,
}

impl Expr {
    /// Parse one expression in the variables `vars` (e.g. `&["t"]`). `option` names the
    /// input in error messages (`--path`).
    ///
    /// ```
    /// use cablerank::path::Expr;
    /// let e = Expr::parse("2*t^2 - 1", &["t"], "--path").unwrap();
    /// assert_eq!(e.eval_f64(&[3.0]), vec![17.0]);
    /// let err = Expr::parse("2*", &["t"], "--path").unwrap_err();
    /// assert_eq!(err.to_string(), "--path: column 3: expected an expression after '*'");
    /// ```
    pub fn parse(text: &str, vars: &[&str], option: &str) -> Result<Expr> {
        Expr::parse_list(text, vars, 1, option)
    }

    /// Parse exactly `count` comma-separated expressions (`count = 3` for a path
    /// `x(t), y(t), z(t)`).
    pub fn parse_list(text: &str, vars: &[&str], count: usize, option: &str) -> Result<Expr> {
        let nodes = parse_nodes(text, vars, ',', option)?;
        if nodes.len() != count {
            let what = if count == 3 {
                " (x, y and z in metres)"
            } else {
                ""
            };
            return Err(Error::argument(
                option,
                format!(
                    "expected {count} comma-separated expression{}{what}, found {}",
                    if count == 1 { "" } else { "s" },
                    nodes.len()
                ),
            ));
        }
        let mut c = Compiler::new(vars.len(), option);
        let mut outputs = Vec::new();
        let mut varying = Vec::new();
        for (n, _) in &nodes {
            outputs.push(c.compile(n)?);
            varying.push(n.has_var());
        }
        Ok(c.finish(text, vars, outputs, varying))
    }

    /// The text parsed.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// Number of outputs.
    pub fn num_outputs(&self) -> usize {
        self.graph.equations().len()
    }

    /// The variables' names.
    pub fn variables(&self) -> &[String] {
        &self.vars
    }

    /// Whether output `k` depends on a variable.
    pub fn is_constant(&self, k: usize) -> bool {
        !self.varying[k]
    }
}
