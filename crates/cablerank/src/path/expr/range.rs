//! Parameter ranges `a:b` whose ends are expressions without variables (`0:2*pi`).
//! May depend on: `error`, the parser.

use super::compile::Compiler;
use super::lexer::syntax;
use super::parser::parse_nodes;
use crate::error::{Error, Result};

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
        let prog = Compiler::constant(node, option)?;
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
