//! The parser: recursive descent over the tokens into a syntax tree, with the nesting and
//! the depth bounded ([`MAX_NESTING`], [`MAX_DEPTH`]) so that no input overflows the stack.
//! Numbers are enclosed here by the tightest interval containing the decimal value.
//! May depend on: `error`, `interval`, the lexer.

use super::lexer::{syntax, tokenize, Tok, Token};
use super::Func;
use crate::error::{Error, Result};
use crate::interval::Interval;
use std::fmt;

#[derive(Debug, Clone)]
pub(super) enum Node {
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
    pub(super) fn has_var(&self) -> bool {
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

/// A parsed node and its depth (the longest chain from it to a leaf).
type Parsed = Result<(Node, usize)>;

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

    fn expr_d(&mut self, after: Option<&Token>) -> Parsed {
        self.chain(after, ['+', '-'], Parser::term)
    }

    fn term(&mut self, after: Option<&Token>) -> Parsed {
        self.chain(after, ['*', '/'], Parser::unary)
    }

    /// A left-associative chain of `operand`s joined by the operators `ops` (one level of
    /// precedence), with its depth.
    fn chain(
        &mut self,
        after: Option<&Token>,
        ops: [char; 2],
        operand: fn(&mut Self, Option<&Token>) -> Parsed,
    ) -> Parsed {
        let (mut lhs, mut d) = operand(self, after)?;
        while self.is_sym(ops[0]) || self.is_sym(ops[1]) {
            let op = self.next();
            let (rhs, e) = operand(self, Some(&op))?;
            d = self.deep(d.max(e) + 1, op.col)?;
            let (l, r) = (Box::new(lhs), Box::new(rhs));
            lhs = match op.tok {
                Tok::Sym('+') => Node::Add(l, r),
                Tok::Sym('-') => Node::Sub(l, r),
                Tok::Sym('*') => Node::Mul(l, r),
                _ => Node::Div(l, r, op.col),
            };
        }
        Ok((lhs, d))
    }

    fn unary(&mut self, after: Option<&Token>) -> Parsed {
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

    fn unary_inner(&mut self, after: Option<&Token>) -> Parsed {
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

    fn power(&mut self, after: Option<&Token>) -> Parsed {
        let (base, d) = self.atom(after)?;
        if self.is_sym('^') {
            let op = self.next();
            let (exponent, e) = self.unary(Some(&op))?;
            let d = self.deep(d.max(e) + 1, op.col)?;
            return Ok((Node::Pow(Box::new(base), Box::new(exponent), op.col), d));
        }
        Ok((base, d))
    }

    fn atom(&mut self, after: Option<&Token>) -> Parsed {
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
pub(super) fn parse_nodes(
    text: &str,
    vars: &[&str],
    sep: char,
    option: &str,
) -> Result<Vec<(Node, usize)>> {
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
