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
//! May depend on: `error`, `interval`.

use crate::error::{Error, Result};
use crate::interval::{pt, Interval};
use std::collections::HashMap;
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

// ---------------------------------------------------------------------------------------
// Tokens.

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Num(String),
    Ident(String),
    Sym(char),
    End,
}

#[derive(Debug, Clone)]
struct Token {
    tok: Tok,
    /// 1-based column (in characters) of the first character.
    col: usize,
}

impl Token {
    fn describe(&self) -> String {
        match &self.tok {
            Tok::Num(s) => format!("the number '{s}'"),
            Tok::Ident(s) => format!("'{s}'"),
            Tok::Sym(c) => format!("'{c}'"),
            Tok::End => "the end of the text".to_string(),
        }
    }
}

fn syntax(option: &str, col: usize, msg: impl fmt::Display) -> Error {
    Error::argument(option, format!("column {col}: {msg}"))
}

fn tokenize(text: &str, option: &str) -> Result<Vec<Token>> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let col = i + 1;
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_digit()
            || (c == '.' && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit()))
        {
            let start = i;
            while i < chars.len() && chars[i].is_ascii_digit() {
                i += 1;
            }
            if i < chars.len() && chars[i] == '.' {
                i += 1;
                while i < chars.len() && chars[i].is_ascii_digit() {
                    i += 1;
                }
            }
            // An exponent only when digits follow (`2e-3`); `2e` or `2exp(t)` are not numbers.
            if i < chars.len() && (chars[i] == 'e' || chars[i] == 'E') {
                let mut j = i + 1;
                if j < chars.len() && (chars[j] == '+' || chars[j] == '-') {
                    j += 1;
                }
                if j < chars.len() && chars[j].is_ascii_digit() {
                    while j < chars.len() && chars[j].is_ascii_digit() {
                        j += 1;
                    }
                    i = j;
                }
            }
            out.push(Token {
                tok: Tok::Num(chars[start..i].iter().collect()),
                col,
            });
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            out.push(Token {
                tok: Tok::Ident(chars[start..i].iter().collect()),
                col,
            });
        } else if "+-*/^(),:".contains(c) {
            out.push(Token {
                tok: Tok::Sym(c),
                col,
            });
            i += 1;
        } else {
            return Err(syntax(option, col, format!("unexpected character '{c}' (expected a number, a name, or one of + - * / ^ ( ) ,)")));
        }
    }
    out.push(Token {
        tok: Tok::End,
        col: chars.len() + 1,
    });
    Ok(out)
}

// ---------------------------------------------------------------------------------------
// Syntax tree.

#[derive(Debug, Clone)]
enum Node {
    Const {
        value: Interval,
        f: f64,
    },
    Var(usize),
    Neg(Box<Node>),
    Add(Box<Node>, Box<Node>),
    Sub(Box<Node>, Box<Node>),
    Mul(Box<Node>, Box<Node>),
    /// Division; the column of the `/` for domain messages.
    Div(Box<Node>, Box<Node>, usize),
    /// Power; the column of the `^`.
    Pow(Box<Node>, Box<Node>, usize),
    /// A function call; the column of the function name.
    Call(Func, Box<Node>, usize),
}

impl Node {
    fn has_var(&self) -> bool {
        match self {
            Node::Const { .. } => false,
            Node::Var(_) => true,
            Node::Neg(a) | Node::Call(_, a, _) => a.has_var(),
            Node::Add(a, b)
            | Node::Sub(a, b)
            | Node::Mul(a, b)
            | Node::Div(a, b, _)
            | Node::Pow(a, b, _) => a.has_var() || b.has_var(),
        }
    }
}

/// The deepest nesting accepted (parentheses, function calls, unary signs, powers): far
/// beyond any path a user writes, far below what overflows a thread's stack.
pub const MAX_NESTING: usize = 256;

/// The deepest expression tree accepted (a chain of 2,000 operands `a + b + ...` is a tree
/// that deep; the compiler and the tree's drop recurse along it).
pub const MAX_DEPTH: usize = 2000;

struct Parser<'a> {
    toks: Vec<Token>,
    pos: usize,
    /// Current recursion depth of [`Parser::unary`].
    nesting: usize,
    vars: &'a [&'a str],
    option: &'a str,
}

impl<'a> Parser<'a> {
    fn peek(&self) -> &Token {
        &self.toks[self.pos]
    }

    fn next(&mut self) -> Token {
        let t = self.toks[self.pos].clone();
        if self.pos + 1 < self.toks.len() {
            self.pos += 1;
        }
        t
    }

    fn is_sym(&self, c: char) -> bool {
        self.peek().tok == Tok::Sym(c)
    }

    fn err(&self, col: usize, msg: impl fmt::Display) -> Error {
        syntax(self.option, col, msg)
    }

    /// The error for a missing operand after the token `after`.
    fn expected_operand(&self, after: Option<&Token>) -> Error {
        let t = self.peek();
        let found = if t.tok == Tok::End {
            String::new()
        } else {
            format!(", found {}", t.describe())
        };
        match after {
            Some(a) => {
                let what = match &a.tok {
                    Tok::Sym(c) => format!("'{c}'"),
                    _ => a.describe(),
                };
                self.err(t.col, format!("expected an expression after {what}{found}"))
            }
            None => self.err(t.col, format!("expected an expression{found}")),
        }
    }

    /// A node of depth `d` (the longest chain from it to a leaf): refused beyond
    /// [`MAX_DEPTH`], so that neither the parser nor the compiler (both recursive) nor the
    /// tree's drop can overflow the stack on deeply nested input.
    fn deep(&self, d: usize, col: usize) -> Result<usize> {
        if d > MAX_DEPTH {
            return Err(self.err(
                col,
                format!("the expression is too deep (more than {MAX_DEPTH} levels of operations; a chain of {MAX_DEPTH} operands is that deep)"),
            ));
        }
        Ok(d)
    }

    fn expr(&mut self, after: Option<&Token>) -> Result<Node> {
        self.expr_d(after).map(|(n, _)| n)
    }

    fn expr_d(&mut self, after: Option<&Token>) -> Result<(Node, usize)> {
        let (mut lhs, mut d) = self.term(after)?;
        while self.is_sym('+') || self.is_sym('-') {
            let op = self.next();
            let (rhs, e) = self.term(Some(&op))?;
            d = self.deep(d.max(e) + 1, op.col)?;
            lhs = if op.tok == Tok::Sym('+') {
                Node::Add(Box::new(lhs), Box::new(rhs))
            } else {
                Node::Sub(Box::new(lhs), Box::new(rhs))
            };
        }
        Ok((lhs, d))
    }

    fn term(&mut self, after: Option<&Token>) -> Result<(Node, usize)> {
        let (mut lhs, mut d) = self.unary(after)?;
        while self.is_sym('*') || self.is_sym('/') {
            let op = self.next();
            let (rhs, e) = self.unary(Some(&op))?;
            d = self.deep(d.max(e) + 1, op.col)?;
            lhs = if op.tok == Tok::Sym('*') {
                Node::Mul(Box::new(lhs), Box::new(rhs))
            } else {
                Node::Div(Box::new(lhs), Box::new(rhs), op.col)
            };
        }
        Ok((lhs, d))
    }

    fn unary(&mut self, after: Option<&Token>) -> Result<(Node, usize)> {
        // The recursion depth of the parser itself (every nesting passes here).
        self.nesting += 1;
        let col = self.peek().col;
        let r = if self.nesting > MAX_NESTING {
            Err(self.err(col, format!("the expression is nested too deeply (more than {MAX_NESTING} levels of parentheses, function calls, unary signs or powers)")))
        } else {
            self.unary_inner(after)
        };
        self.nesting -= 1;
        r
    }

    fn unary_inner(&mut self, after: Option<&Token>) -> Result<(Node, usize)> {
        if self.is_sym('-') {
            let op = self.next();
            let (a, d) = self.unary(Some(&op))?;
            let d = self.deep(d + 1, op.col)?;
            return Ok((Node::Neg(Box::new(a)), d));
        }
        if self.is_sym('+') {
            let op = self.next();
            return self.unary(Some(&op));
        }
        self.power(after)
    }

    fn power(&mut self, after: Option<&Token>) -> Result<(Node, usize)> {
        let (base, d) = self.atom(after)?;
        if self.is_sym('^') {
            let op = self.next();
            let (exponent, e) = self.unary(Some(&op))?;
            let d = self.deep(d.max(e) + 1, op.col)?;
            return Ok((Node::Pow(Box::new(base), Box::new(exponent), op.col), d));
        }
        Ok((base, d))
    }

    fn atom(&mut self, after: Option<&Token>) -> Result<(Node, usize)> {
        let t = self.peek().clone();
        match &t.tok {
            Tok::Num(s) => {
                self.next();
                // A decimal exponent beyond +-9999 is out of the range of doubles by thousands
                // of orders of magnitude, and the exact decimal parser below would take time
                // proportional to it (found by fuzzing: `1e800000000`): refuse it first.
                if let Some(k) = s.find(['e', 'E']) {
                    let digits = s[k + 1..]
                        .trim_start_matches(['+', '-'])
                        .trim_start_matches('0');
                    if digits.len() > 4 {
                        return Err(self.err(
                            t.col,
                            format!(
                                "the number '{s}' is out of range (its exponent is beyond +-9999)"
                            ),
                        ));
                    }
                }
                // Tightest enclosure of the decimal value (inari's correctly rounded parser).
                let value: Interval = format!("[{s}]")
                    .parse()
                    .map_err(|_| self.err(t.col, format!("cannot read the number '{s}'")))?;
                if value.is_empty() || !value.inf().is_finite() || !value.sup().is_finite() {
                    return Err(self.err(t.col, format!("the number '{s}' is too large")));
                }
                let f = s.parse::<f64>().unwrap_or(value.mid());
                Ok((Node::Const { value, f }, 1))
            }
            Tok::Ident(name) => {
                self.next();
                if let Some(f) = Func::from_name(name) {
                    if !self.is_sym('(') {
                        let found = self.peek().describe();
                        return Err(self.err(
                            self.peek().col,
                            format!("expected '(' after the function '{name}', found {found}"),
                        ));
                    }
                    let open = self.next();
                    let (arg, d) = self.expr_d(Some(&open))?;
                    self.close(&open)?;
                    let d = self.deep(d + 1, t.col)?;
                    return Ok((Node::Call(f, Box::new(arg), t.col), d));
                }
                if name == "pi" {
                    return Ok((
                        Node::Const {
                            value: Interval::PI,
                            f: std::f64::consts::PI,
                        },
                        1,
                    ));
                }
                if let Some(k) = self.vars.iter().position(|v| v == name) {
                    return Ok((Node::Var(k), 1));
                }
                let vars = match self.vars.len() {
                    0 => "no variable is allowed here".to_string(),
                    1 => format!("the variable is {}", self.vars[0]),
                    _ => format!("the variables are {}", self.vars.join(", ")),
                };
                Err(self.err(t.col, format!("unknown name '{name}' ({vars}; constants: pi; functions: sin cos tan exp log sqrt)")))
            }
            Tok::Sym('(') => {
                let open = self.next();
                let inner = self.expr_d(Some(&open))?;
                self.close(&open)?;
                Ok(inner)
            }
            _ => Err(self.expected_operand(after)),
        }
    }

    fn close(&mut self, open: &Token) -> Result<()> {
        if self.is_sym(')') {
            self.next();
            return Ok(());
        }
        let t = self.peek();
        Err(self.err(
            t.col,
            format!(
                "expected ')' to close the '(' at column {}, found {}",
                open.col,
                t.describe()
            ),
        ))
    }

    /// After a complete expression: the next token must be one of `allowed` separators or
    /// the end.
    fn after_expression(&self, allowed: &str) -> Error {
        let t = self.peek();
        let seps: Vec<String> = allowed.chars().map(|c| format!("'{c}'")).collect();
        let sep = if seps.is_empty() {
            String::new()
        } else {
            format!(", {}", seps.join(", "))
        };
        let extra = match &t.tok {
            Tok::Sym(')') => " (a ')' without its '(')".to_string(),
            Tok::Num(_) | Tok::Ident(_) | Tok::Sym('(') => {
                " (multiplication needs '*')".to_string()
            }
            _ => String::new(),
        };
        self.err(
            t.col,
            format!(
                "expected an operator (+ - * / ^){sep} or the end, found {}{extra}",
                t.describe()
            ),
        )
    }
}

/// Parse `text` as expressions separated by `sep`.
fn parse_nodes(text: &str, vars: &[&str], sep: char, option: &str) -> Result<Vec<(Node, usize)>> {
    let toks = tokenize(text, option)?;
    let mut p = Parser {
        toks,
        pos: 0,
        nesting: 0,
        vars,
        option,
    };
    let mut out = Vec::new();
    let mut after: Option<Token> = None;
    loop {
        let col = p.peek().col;
        let node = p.expr(after.as_ref())?;
        out.push((node, col));
        if p.is_sym(sep) {
            after = Some(p.next());
            continue;
        }
        if p.peek().tok == Tok::End {
            return Ok(out);
        }
        return Err(p.after_expression(&sep.to_string()));
    }
}

// ---------------------------------------------------------------------------------------
// The compiled program: a tape shared by every output, with common subexpressions merged.

#[derive(Debug, Clone, Copy, PartialEq)]
enum Op {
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

    fn rank(&self) -> u8 {
        match self {
            Domain::Defined => 0,
            Domain::Partly { .. } => 1,
            Domain::Undefined { .. } => 2,
        }
    }

    /// The worse of two (the first one on ties).
    fn worst(self, other: &Domain) -> Domain {
        if other.rank() > self.rank() {
            *other
        } else {
            self
        }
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
    fn map_d(&self, s: Interval) -> [Interval; N] {
        self.d.map(|x| x * s)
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
/// tape.
#[derive(Debug, Clone)]
pub struct Expr {
    text: String,
    vars: Vec<String>,
    ops: Vec<Op>,
    /// Column of each op in the text (for domain messages).
    cols: Vec<usize>,
    outputs: Vec<usize>,
    /// Per output: does it depend on some variable?
    varying: Vec<bool>,
}

struct Compiler<'a> {
    ops: Vec<Op>,
    cols: Vec<usize>,
    seen: HashMap<Key, usize>,
    option: &'a str,
}

impl<'a> Compiler<'a> {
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

    fn compile(&mut self, n: &Node) -> Result<usize> {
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
                let mut sub = Compiler {
                    ops: Vec::new(),
                    cols: Vec::new(),
                    seen: HashMap::new(),
                    option: self.option,
                };
                let root = sub.compile(b)?;
                let prog = Expr {
                    text: String::new(),
                    vars: Vec::new(),
                    ops: sub.ops,
                    cols: sub.cols,
                    outputs: vec![root],
                    varying: vec![false],
                };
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
        let mut c = Compiler {
            ops: Vec::new(),
            cols: Vec::new(),
            seen: HashMap::new(),
            option,
        };
        let mut outputs = Vec::new();
        let mut varying = Vec::new();
        for (n, _) in &nodes {
            outputs.push(c.compile(n)?);
            varying.push(n.has_var());
        }
        Ok(Expr {
            text: text.to_string(),
            vars: vars.iter().map(|s| s.to_string()).collect(),
            ops: c.ops,
            cols: c.cols,
            outputs,
            varying,
        })
    }

    /// The text parsed.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// Number of outputs.
    pub fn num_outputs(&self) -> usize {
        self.outputs.len()
    }

    /// The variables' names.
    pub fn variables(&self) -> &[String] {
        &self.vars
    }

    /// Whether output `k` depends on a variable.
    pub fn is_constant(&self, k: usize) -> bool {
        !self.varying[k]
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
        let mut domain = Domain::Defined;
        for &o in &self.outputs {
            domain = domain.worst(&dom[o]);
        }
        Evaluation {
            values: self.outputs.iter().map(|&o| v[o]).collect(),
            domain,
        }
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
        let mut domain = Domain::Defined;
        for &o in &self.outputs {
            domain = domain.worst(&dom[o]);
        }
        Evaluation {
            values: self.outputs.iter().map(|&o| v[o]).collect(),
            domain,
        }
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

fn div_domain(den: Interval, column: usize) -> Domain {
    let problem = "a division by zero";
    if den.is_empty() || (den.inf() == 0.0 && den.sup() == 0.0) {
        Domain::Undefined { column, problem }
    } else if den.contains(0.0) {
        Domain::Partly { column, problem }
    } else {
        Domain::Defined
    }
}

fn powi_domain(x: Interval, n: i32, column: usize) -> Domain {
    if n >= 0 {
        return Domain::Defined;
    }
    let problem = "a negative power of zero";
    if x.is_empty() || (x.inf() == 0.0 && x.sup() == 0.0) {
        Domain::Undefined { column, problem }
    } else if x.contains(0.0) {
        Domain::Partly { column, problem }
    } else {
        Domain::Defined
    }
}

fn pow_const_domain(x: Interval, y: Interval, column: usize) -> Domain {
    // y > 0: defined for x >= 0 (0^y = 0); otherwise for x > 0.
    let positive = y.inf() > 0.0;
    let problem = if positive {
        "a real power of a negative number"
    } else {
        "a real power of a number <= 0"
    };
    if x.is_empty() || x.sup() < 0.0 || (!positive && x.sup() <= 0.0) {
        Domain::Undefined { column, problem }
    } else if x.inf() > 0.0 || (positive && x.inf() >= 0.0) {
        Domain::Defined
    } else {
        Domain::Partly { column, problem }
    }
}

fn pow_domain(x: Interval, column: usize) -> Domain {
    let problem = "a real power of a number <= 0";
    if x.is_empty() || x.sup() <= 0.0 {
        Domain::Undefined { column, problem }
    } else if x.inf() > 0.0 {
        Domain::Defined
    } else {
        Domain::Partly { column, problem }
    }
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
        Func::Log => {
            let problem = "the logarithm of a number <= 0";
            if x.sup() <= 0.0 {
                Domain::Undefined { column, problem }
            } else if x.inf() > 0.0 {
                Domain::Defined
            } else {
                Domain::Partly { column, problem }
            }
        }
        Func::Sqrt => {
            let problem = "the square root of a negative number";
            if x.sup() < 0.0 {
                Domain::Undefined { column, problem }
            } else if x.inf() >= 0.0 {
                Domain::Defined
            } else {
                Domain::Partly { column, problem }
            }
        }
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

/// A parameter range `a:b` (each end an expression without variables, e.g. `0:2*pi`),
/// returned as the doubles nearest to the ends' values. The range must not be empty
/// (`a < b`). `option` names the input in error messages (`--t`).
///
/// The parameter domain analysed is exactly `[a, b]` with these doubles: for `0:pi/2` the
/// upper end is the double nearest to pi/2.
///
/// ```
/// let (a, b) = cablerank::path::parse_range("0:pi/2", "--t").unwrap();
/// assert_eq!((a, b), (0.0, std::f64::consts::FRAC_PI_2));
/// ```
pub fn parse_range(text: &str, option: &str) -> Result<(f64, f64)> {
    range_ends(text, option, false)
}

/// A parameter range `a:b` as [`parse_range`], where a single value is allowed (`a <= b`;
/// `1:1` is the range of one value): the ranges of a surface's parameters, where a range
/// of one value makes the surface a curve. A reversed range (`b < a`) is an error.
///
/// ```
/// assert_eq!(cablerank::path::parse_closed_range("0:0", "--v").unwrap(), (0.0, 0.0));
/// assert!(cablerank::path::parse_closed_range("1:0", "--v").is_err());
/// ```
pub fn parse_closed_range(text: &str, option: &str) -> Result<(f64, f64)> {
    range_ends(text, option, true)
}

fn range_ends(text: &str, option: &str, allow_point: bool) -> Result<(f64, f64)> {
    let nodes = parse_nodes(text, &[], ':', option)?;
    if nodes.len() != 2 {
        return Err(Error::argument(
            option,
            format!(
                "expected a range a:b (e.g. 0:2*pi), found {} part{} separated by ':' in {text:?}",
                nodes.len(),
                if nodes.len() == 1 { "" } else { "s" }
            ),
        ));
    }
    let mut ends = [0.0; 2];
    for (k, (node, col)) in nodes.iter().enumerate() {
        let mut c = Compiler {
            ops: Vec::new(),
            cols: Vec::new(),
            seen: HashMap::new(),
            option,
        };
        let root = c.compile(node)?;
        let prog = Expr {
            text: String::new(),
            vars: Vec::new(),
            ops: c.ops,
            cols: c.cols,
            outputs: vec![root],
            varying: vec![false],
        };
        let e = prog.eval(&[]);
        if !e.domain.is_defined() {
            return Err(syntax(
                option,
                *col,
                format!("this end of the range is undefined ({})", e.domain),
            ));
        }
        let x = e.values[0];
        if !(x.inf().is_finite() && x.sup().is_finite()) {
            return Err(syntax(
                option,
                *col,
                "this end of the range is not a finite number",
            ));
        }
        // The double nearest to the value: the evaluation in f64 when it lies in the
        // enclosure, else the enclosure's midpoint.
        let f = prog.eval_f64(&[])[0];
        ends[k] = if x.contains(f) { f } else { x.mid() };
    }
    if allow_point && ends[1] < ends[0] {
        return Err(Error::argument(
            option,
            format!(
                "the range {text:?} is reversed: expected a:b with a <= b, found a = {} and b = {}",
                ends[0], ends[1]
            ),
        ));
    }
    if !allow_point && !(ends[0] < ends[1]) {
        return Err(Error::argument(
            option,
            format!(
                "the range {text:?} is empty: expected a:b with a < b, found a = {} and b = {}",
                ends[0], ends[1]
            ),
        ));
    }
    Ok((ends[0], ends[1]))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interval::iv;

    fn err(text: &str) -> String {
        Expr::parse_list(text, &["t"], 3, "--path")
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn syntax_errors_name_the_column() {
        assert_eq!(
            err("cos(t), sin(t)*, 2"),
            "--path: column 16: expected an expression after '*', found ','"
        );
        assert_eq!(
            Expr::parse("t*", &["t"], "--path").unwrap_err().to_string(),
            "--path: column 3: expected an expression after '*'"
        );
        assert_eq!(
            err("cos(t, sin(t), 2"),
            "--path: column 6: expected ')' to close the '(' at column 4, found ','"
        );
        assert!(err("cos(t), sin(t)")
            .contains("expected 3 comma-separated expressions (x, y and z in metres), found 2"));
        assert!(err("cos(x), sin(t), 2")
            .starts_with("--path: column 5: unknown name 'x' (the variable is t"));
        assert!(err("cos t, sin(t), 2")
            .starts_with("--path: column 5: expected '(' after the function 'cos'"));
        assert!(
            err("2t, 0, 1").starts_with("--path: column 2: expected an operator"),
            "{}",
            err("2t, 0, 1")
        );
        assert!(err("1, 2, 3)").starts_with("--path: column 8: expected an operator"));
        assert!(err("1, 2 $ 3, 4").starts_with("--path: column 6: unexpected character '$'"));
        assert_eq!(
            err("1, , 3"),
            "--path: column 4: expected an expression after ',', found ','"
        );
        assert_eq!(err(""), "--path: column 1: expected an expression");
        assert!(err("(1, 2, 3")
            .starts_with("--path: column 3: expected ')' to close the '(' at column 1"));
        assert!(err("1, 2^, 3").starts_with("--path: column 6: expected an expression after '^'"));
        assert!(err("1, 0^(log(0-1)), 3").contains("the exponent is undefined"));
        // found by the fuzzer (a timeout): a huge decimal exponent is refused at once
        assert!(err("1e10, 1/5, 01e00000800000000^t^").contains("out of range"));
        assert!(err("1, 2, 3e-123456").contains("out of range"));
        assert!(Expr::parse_list("1e-400 + t, 2e300, 0.5e+0009", &["t"], 3, "--path").is_ok());
    }

    #[test]
    fn ranges() {
        assert_eq!(
            parse_range("0:2*pi", "--t").unwrap(),
            (0.0, 2.0 * std::f64::consts::PI)
        );
        assert_eq!(parse_range(" -1e-3 : 0.5 ", "--t").unwrap(), (-1e-3, 0.5));
        assert!(parse_range("1:0", "--t")
            .unwrap_err()
            .to_string()
            .contains("is empty"));
        assert!(parse_range("1:1", "--t")
            .unwrap_err()
            .to_string()
            .contains("is empty"));
        assert!(parse_range("0:t", "--t")
            .unwrap_err()
            .to_string()
            .starts_with("--t: column 3: unknown name 't' (no variable is allowed here"));
        assert!(parse_range("0", "--t")
            .unwrap_err()
            .to_string()
            .contains("expected a range a:b"));
        assert!(parse_range("0:log(0)", "--t")
            .unwrap_err()
            .to_string()
            .contains("undefined"));
        assert!(parse_range("0:1:2", "--t").is_err());
    }

    #[test]
    fn precedence_and_numbers() {
        let e = Expr::parse_list("-t^2, 2^3^2, 1e-3 + .5 - 2/4*3", &["t"], 3, "x").unwrap();
        assert_eq!(e.eval_f64(&[3.0]), vec![-9.0, 512.0, 1e-3 + 0.5 - 1.5]);
        // 0.1 is enclosed by the tightest interval around one tenth, not the double 0.1.
        let one_tenth = Expr::parse("0.1", &[], "x").unwrap().eval(&[]).values[0];
        assert!(one_tenth.inf() < one_tenth.sup() && one_tenth.contains(0.1));
        let three = Expr::parse("0.1*30", &[], "x").unwrap().eval(&[]).values[0];
        assert!(three.contains(3.0));
    }

    /// Pseudo-random expressions' interval values enclose the f64 values at sample points,
    /// and the derivatives enclose central finite differences.
    #[test]
    fn evaluation_encloses_floats_and_finite_differences() {
        let texts = [
            "cos(t), sin(t), 2",
            "1+0.4*cos(t), 0.4*sin(t), 2",
            "exp(-t^2)*sin(3*t), log(2+t)/sqrt(1+t^2), tan(t/2)^3",
            "t^0.5 + (1+t)^(t/3), -t^-2 + 2^t, sqrt(t)*sqrt(t) - t",
            "(t-1)*(t+2)/(t^2+1), sin(cos(t))^2 + cos(sin(t))^2, pi*t - t^3/6",
        ];
        for text in texts {
            let e = Expr::parse_list(text, &["t"], 3, "x").unwrap();
            for k in 0..60 {
                let t0 = 0.05 + 1.3 * k as f64 / 60.0;
                for w in [0.0, 1e-9, 1e-4, 0.03] {
                    let b = iv(t0, t0 + w);
                    let ev = e.eval_jet::<1>(&[b]);
                    assert!(ev.domain.is_defined(), "{text} at {t0}: {}", ev.domain);
                    let plain = e.eval(&[b]);
                    for s in [0.0, 0.3, 1.0] {
                        let t = t0 + s * w;
                        let f = e.eval_f64(&[t]);
                        let h = 1e-6;
                        let fp = e.eval_f64(&[t + h]);
                        let fm = e.eval_f64(&[t - h]);
                        for o in 0..3 {
                            let tolv = 1e-12 * (1.0 + f[o].abs());
                            let j = ev.values[o];
                            assert!(
                                j.v.inf() - tolv <= f[o] && f[o] <= j.v.sup() + tolv,
                                "{text}[{o}] at {t}: {:?} vs {}",
                                j.v,
                                f[o]
                            );
                            assert!(
                                plain.values[o].inf() - tolv <= f[o]
                                    && f[o] <= plain.values[o].sup() + tolv
                            );
                            let fd = (fp[o] - fm[o]) / (2.0 * h);
                            let told = 1e-5 * (1.0 + fd.abs());
                            assert!(
                                j.d[0].inf() - told <= fd && fd <= j.d[0].sup() + told,
                                "{text}[{o}]' at {t}: {:?} vs {fd}",
                                j.d[0]
                            );
                        }
                    }
                    if w == 0.0 {
                        // A point: the enclosures are tight.
                        for o in 0..3 {
                            assert!(
                                ev.values[o].v.wid() <= 1e-13 * (1.0 + ev.values[o].v.mag()),
                                "{text}: {:?}",
                                ev.values[o].v
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn domain_errors_never_give_wrong_answers() {
        let e = Expr::parse("log(t) + sqrt(t - 1)", &["t"], "x").unwrap();
        let inside = e.eval(&[iv(2.0, 3.0)]);
        assert!(inside.domain.is_defined());
        let partly = e.eval(&[iv(0.5, 3.0)]);
        assert_eq!(
            partly.domain,
            Domain::Partly {
                column: 10,
                problem: "the square root of a negative number"
            }
        );
        assert!(partly.values[0].is_entire());
        let outside = e.eval(&[iv(-2.0, -1.0)]);
        assert_eq!(
            outside.domain,
            Domain::Undefined {
                column: 1,
                problem: "the logarithm of a number <= 0"
            }
        );
        assert!(outside.values[0].is_empty());
        let j = e.eval_jet::<1>(&[iv(-2.0, 0.5)]);
        assert!(!j.domain.is_defined() && (j.values[0].v.is_empty() || j.values[0].v.is_entire()));
        let d = Expr::parse("1/t", &["t"], "x").unwrap();
        assert!(matches!(
            d.eval(&[iv(-1.0, 1.0)]).domain,
            Domain::Partly { .. }
        ));
        assert!(matches!(
            d.eval(&[iv(0.0, 0.0)]).domain,
            Domain::Undefined { .. }
        ));
        let tan = Expr::parse("tan(t)", &["t"], "x").unwrap();
        assert!(tan.eval(&[iv(0.0, 1.5)]).domain.is_defined());
        assert!(!tan.eval(&[iv(1.5, 1.6)]).domain.is_defined());
        assert!(tan.eval(&[iv(1.6, 4.6)]).domain.is_defined());
        let neg = Expr::parse("t^-1 + t^(1/3)", &["t"], "x").unwrap();
        assert!(matches!(
            neg.eval(&[iv(-2.0, -1.0)]).domain,
            Domain::Undefined { .. }
        ));
        // sqrt at 0: value defined, derivative unbounded (ENTIRE, not wrong).
        let s = Expr::parse("sqrt(t)", &["t"], "x")
            .unwrap()
            .eval_jet::<1>(&[iv(0.0, 1.0)]);
        assert!(
            s.domain.is_defined() && s.values[0].v.contains(0.0) && s.values[0].d[0].is_entire()
        );
    }

    #[test]
    fn common_subexpressions_are_shared() {
        let e = Expr::parse_list("cos(t), sin(t), cos(t)*sin(t)", &["t"], 3, "x").unwrap();
        // t, cos t, sin t, product
        assert_eq!(e.ops.len(), 4);
        let two = Expr::parse_list("t, 2*t, 2", &["u", "t"], 3, "x");
        assert!(two.is_ok());
    }

    #[test]
    fn two_variables() {
        let e = Expr::parse_list("1+u*cos(v), u*sin(v), 2", &["u", "v"], 3, "--surface").unwrap();
        let ev = e.eval_jet::<2>(&[pt(0.2), pt(0.5)]);
        assert!(
            ev.values[0].d[0].contains(0.5f64.cos())
                && ev.values[0].d[1].contains(-0.2 * 0.5f64.sin())
        );
        assert!(ev.values[2].d[0].contains(0.0) && ev.values[2].d[1].inf() == 0.0);
    }

    /// Issue 11: deep nesting used to overflow the stack (a segfault of the CLI and of the
    /// Python interpreter). Run on a test thread (2 MB stack), smaller than the main one.
    #[test]
    fn deep_nesting_is_a_clear_error_not_a_stack_overflow() {
        let chain = |op: &str, n: usize| vec!["t"; n].join(op);
        let cases = [
            format!("{}t{}", "(".repeat(10_000), ")".repeat(10_000)),
            format!("{}t", "-".repeat(100_000)),
            format!("{}t{}", "sin(".repeat(20_000), ")".repeat(20_000)),
            chain("^", 5_000),
            chain("+", 100_000),
            chain("*", 100_000),
        ];
        for c in &cases {
            let msg = Expr::parse(c, &["t"], "--path").unwrap_err().to_string();
            assert!(
                msg.starts_with("--path: column") && msg.contains("deep"),
                "{}",
                &msg[..msg.len().min(200)]
            );
            let three = format!("{c}, 0, 0");
            assert!(Expr::parse_list(&three, &["t"], 3, "--path").is_err());
            let msg = parse_range(&format!("0:{c}").replace('t', "1"), "--t")
                .unwrap_err()
                .to_string();
            assert!(msg.contains("deep"), "{}", &msg[..msg.len().min(200)]);
        }
        // Within the limits the same shapes parse and evaluate like their float value.
        let ok = [
            format!("{}t{}", "(".repeat(200), ")".repeat(200)),
            format!("{}t", "-".repeat(200)),
            format!("{}t{}", "sin(".repeat(200), ")".repeat(200)),
            chain("+", 1_500),
        ];
        for c in &ok {
            let e = Expr::parse(c, &["t"], "--path").unwrap();
            let f = e.eval_f64(&[0.5])[0];
            assert!(e.eval(&[Interval::try_from((0.5, 0.5)).unwrap()]).values[0].contains(f));
        }
    }
}
