//! The value parsers of the command line: one per kind of value (a number, a count, a triple,
//! a cable list, a range, ...), shared by every subcommand and given to clap as
//! `value_parser`, so that every option arrives typed. A parser returns the problem only
//! (`expected ..., found "abc"`); [`crate::run`] names the flag from clap's context and
//! prints `cablerank: error: --flag: problem` with exit code 1. The parsers check the syntax
//! and what only the command line knows (a `Duration` that exists, a positive cell width of
//! `workspace`); the values' domains (a tolerance > 0, a pose inside the frame) are the
//! core's checks, with its errors.

use cablerank::path::{parse_closed_range, parse_points, parse_range};
use cablerank::{Error, Pose};
use std::time::Duration;

/// What a parser returns: the value, or the problem (without the flag).
pub type Parsed<T> = Result<T, String>;

/// A parser for clap (`value_parser = ...`): a function of the text.
pub trait ParseFn<T>: Fn(&str) -> Parsed<T> + Clone + Send + Sync + 'static {}
impl<T, F: Fn(&str) -> Parsed<T> + Clone + Send + Sync + 'static> ParseFn<T> for F {}

/// The problem of a core error about an argument: its message without the origin (the flag
/// is added by [`crate::run`]).
fn problem(e: Error) -> String {
    match e {
        Error::InvalidArgument { problem, .. }
        | Error::InvalidPose { problem, .. }
        | Error::InvalidConfiguration { problem, .. } => problem,
        e => e.to_string(),
    }
}

/// A number; `expected` says which (`a positive radius in metres`): its domain is checked
/// where it is used (by the core).
pub fn number(expected: &'static str) -> impl ParseFn<f64> {
    move |text: &str| {
        text.trim()
            .parse::<f64>()
            .map_err(|_| format!("expected {expected}, found {text:?}"))
    }
}

/// A finite number > 0 (the widths of `workspace`, the mass of `import`), `expected` saying
/// which.
pub fn positive(expected: &'static str) -> impl ParseFn<f64> {
    move |text: &str| {
        text.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite() && *v > 0.0)
            .ok_or_else(|| format!("expected {expected}, found {text:?}"))
    }
}

/// A finite number (`workspace --z`), `expected` saying which.
pub fn finite(expected: &'static str) -> impl ParseFn<f64> {
    move |text: &str| {
        text.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("expected {expected}, found {text:?}"))
    }
}

/// A positive integer such as `--max-boxes` (a budget of nothing at all is refused).
pub fn count(text: &str) -> Parsed<usize> {
    match text.trim().parse::<usize>() {
        Ok(n) if n > 0 => Ok(n),
        _ => Err(format!("expected a positive integer, found {text:?}")),
    }
}

/// An integer >= 0 whose domain the core checks (`plan --grid`), `expected` saying which.
pub fn integer(expected: &'static str) -> impl ParseFn<usize> {
    move |text: &str| {
        text.trim()
            .parse::<usize>()
            .map_err(|_| format!("expected {expected}, found {text:?}"))
    }
}

/// A time budget in seconds, positive and at most `max` (a `Duration` that exists);
/// `beyond` is the wording of the values out of that range.
pub fn seconds(max: f64, beyond: &'static str) -> impl ParseFn<Duration> {
    move |text: &str| {
        let s = text
            .trim()
            .parse::<f64>()
            .map_err(|_| format!("expected a positive number of seconds, found {text:?}"))?;
        if !(s > 0.0 && s <= max) {
            return Err(format!("expected {beyond}, found {text:?}"));
        }
        Duration::try_from_secs_f64(s).map_err(|_| format!("expected {beyond}, found {text:?}"))
    }
}

/// A position `x,y,z` in metres (the core's syntax and messages).
pub fn xyz(text: &str) -> Parsed<[f64; 3]> {
    Pose::parse_position(text, "").map_err(problem)
}

/// `--pose`: the position with the text given, which the errors found at the pose quote.
#[derive(Debug, Clone)]
pub struct Position {
    pub xyz: [f64; 3],
    pub text: String,
}

/// The position of `--pose` (see [`xyz`]).
pub fn position(text: &str) -> Parsed<Position> {
    Ok(Position {
        xyz: xyz(text)?,
        text: text.to_string(),
    })
}

/// Three comma-separated angles in degrees for `--rpy` (the core parses `x,y,z` positions
/// only, with a message about metres).
pub fn rpy(text: &str) -> Parsed<[f64; 3]> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(format!("expected three comma-separated angles roll,pitch,yaw in degrees (e.g. 0,0,10), found {text:?}"));
    }
    let mut v = [0.0; 3];
    for (k, p) in parts.iter().enumerate() {
        v[k] = p.parse().map_err(|_| {
            format!(
                "angle {} of {text:?} is not a number: {p:?}",
                ["roll", "pitch", "yaw"][k]
            )
        })?;
    }
    Ok(v)
}

/// Comma-separated cable numbers (`--cc 3,4,5,6,7,8`; the core checks them against the
/// robot), `expected` the wording of the command.
pub fn cables(expected: &'static str) -> impl ParseFn<Vec<usize>> {
    move |text: &str| {
        text.split(',')
            .map(|s| s.trim().parse::<usize>())
            .collect::<Result<Vec<_>, _>>()
            .map_err(|_| format!("expected {expected}, found {text:?}"))
    }
}

/// The `--cc` of `rank`, `uncertain` and `workspace`.
pub const SIX_CABLES: &str = "six cable numbers from 1, comma-separated (e.g. 3,4,5,6,7,8)";

/// The wording of a bad distance tolerance (`rank`, `map`, `plan --tol`).
pub const TOL_M: &str = "a positive tolerance in metres (e.g. 1e-9)";

/// The wording of a bad search radius (`rank`, `map --max-radius`, `subcc --safe-radius-cap`).
pub const RADIUS_M: &str = "a positive radius in metres";

/// The wording of a bad radius >= 0 (`subcc --radius`, `report --radius`).
pub const RADIUS_M0: &str = "a non-negative radius in metres";

/// The wording of a bad angle (`--max-rotation`, `--ball-rotation`).
pub const ANGLE_RAD: &str = "an angle in radians";

/// Comma-separated numbers (`fk --lengths`); the problem quotes the part that is not one.
pub fn numbers(expected: &'static str) -> impl ParseFn<Vec<f64>> {
    move |text: &str| {
        text.split(',')
            .map(|p| {
                p.trim()
                    .parse::<f64>()
                    .map_err(|_| format!("expected {expected}, found {p:?}"))
            })
            .collect()
    }
}

/// `N` finite comma-separated numbers (`--circle`, `--disk`: `cx,cy,cz,r`), `expected`
/// saying which.
pub fn finite_numbers<const N: usize>(expected: &'static str) -> impl ParseFn<[f64; N]> {
    move |text: &str| {
        let v: Vec<Option<f64>> = text
            .split(',')
            .map(|s| s.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect();
        let v: Option<Vec<f64>> = v.into_iter().collect();
        v.and_then(|v| <[f64; N]>::try_from(v).ok())
            .ok_or_else(|| format!("expected {expected}, found {text:?}"))
    }
}

/// The centre and the radius `cx,cy,cz,r` of `--circle` and `--disk`.
pub const CENTRE_RADIUS: &str = "cx,cy,cz,r: the centre and the radius in metres (e.g. 1,0,2,0.4)";

/// Points `x,y,z; x,y,z; ...` in metres (the core's syntax and messages).
pub fn points(text: &str) -> Parsed<Vec<[f64; 3]>> {
    parse_points(text, "").map_err(problem)
}

/// A parameter range `a:b`, each end an expression, a < b (the core's syntax and messages).
pub fn range(text: &str) -> Parsed<(f64, f64)> {
    parse_range(text, "").map_err(problem)
}

/// A parameter range `a:b`, a <= b (the core's syntax and messages).
pub fn closed_range(text: &str) -> Parsed<(f64, f64)> {
    parse_closed_range(text, "").map_err(problem)
}

/// A grid axis `lo:hi:n` or one value (`map --x`; the core's syntax, checks and messages).
pub fn axis(text: &str) -> Parsed<cablerank::criteria::map::Axis> {
    cablerank::criteria::map::parse_axis(text, "").map_err(problem)
}

/// `LO:HI` in metres, finite, LO < HI (`workspace --x`, `--zrange`).
pub fn interval(text: &str) -> Parsed<(f64, f64)> {
    let bad = || format!("expected LO:HI in metres (e.g. -6:6), found {text:?}");
    let parts: Vec<&str> = text.split(':').map(str::trim).collect();
    let [a, b] = parts.as_slice() else {
        return Err(bad());
    };
    let (a, b) = (
        a.parse::<f64>().map_err(|_| bad())?,
        b.parse::<f64>().map_err(|_| bad())?,
    );
    if !(a.is_finite() && b.is_finite() && a < b) {
        return Err(format!("expected finite LO < HI in metres, found {text:?}"));
    }
    Ok((a, b))
}

/// `xmin:xmax,ymin:ymax,zmin:zmax` in metres (`fk --region`).
pub fn region(text: &str) -> Parsed<[[f64; 2]; 3]> {
    let err = || format!("expected xmin:xmax,ymin:ymax,zmin:zmax in metres, found {text:?}");
    let axes: Vec<&str> = text.split(',').collect();
    if axes.len() != 3 {
        return Err(err());
    }
    let mut r = [[0.0; 2]; 3];
    for (k, a) in axes.iter().enumerate() {
        let ends: Vec<&str> = a.split(':').collect();
        if ends.len() != 2 {
            return Err(err());
        }
        for e in 0..2 {
            r[k][e] = ends[e].trim().parse().map_err(|_| err())?;
        }
    }
    Ok(r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_problems_quote_the_text_given() {
        assert_eq!(
            count("0"),
            Err(r#"expected a positive integer, found "0""#.into())
        );
        assert_eq!(count(" 7 "), Ok(7));
        assert_eq!(
            number(TOL_M)("abc"),
            Err(r#"expected a positive tolerance in metres (e.g. 1e-9), found "abc""#.into())
        );
        assert_eq!(cables(SIX_CABLES)("3, 4,5"), Ok(vec![3, 4, 5]));
        assert_eq!(
            finite_numbers::<4>(CENTRE_RADIUS)("1,0,2"),
            Err(format!("expected {CENTRE_RADIUS}, found \"1,0,2\""))
        );
        assert_eq!(
            finite_numbers::<4>(CENTRE_RADIUS)("1,0,2,0.4"),
            Ok([1.0, 0.0, 2.0, 0.4])
        );
        assert_eq!(
            interval("2:1"),
            Err(r#"expected finite LO < HI in metres, found "2:1""#.into())
        );
        assert_eq!(
            region("0:1,0:1,0:2"),
            Ok([[0.0, 1.0], [0.0, 1.0], [0.0, 2.0]])
        );
    }

    #[test]
    fn seconds_are_a_duration_that_exists() {
        let fk = seconds(f64::MAX, "a positive number of seconds");
        assert_eq!(fk("2.5"), Ok(Duration::from_millis(2500)));
        for bad in ["0", "-1", "inf", "nan", "1e300"] {
            assert_eq!(
                fk(bad),
                Err(format!(
                    "expected a positive number of seconds, found {bad:?}"
                ))
            );
        }
        let segments = seconds(1e9, "a positive number of seconds (at most 1e9)");
        assert!(segments("2e9").unwrap_err().contains("(at most 1e9)"));
        assert!(!segments("x").unwrap_err().contains("(at most 1e9)"));
    }

    #[test]
    fn positions_and_angles_use_the_core_s_wording() {
        assert_eq!(xyz("0, 1,2"), Ok([0.0, 1.0, 2.0]));
        assert_eq!(
            xyz("0,a,2"),
            Err(r#"coordinate y of "0,a,2" is not a number: "a""#.into())
        );
        assert_eq!(position("0,1,2").unwrap().text, "0,1,2");
        assert!(rpy("1,x,2").unwrap_err().starts_with("angle pitch"));
        assert_eq!(points("0,0,2; 1,0,2").map(|p| p.len()), Ok(2));
        assert_eq!(range("0:pi").map(|r| r.0), Ok(0.0));
        assert_eq!(closed_range("1:1"), Ok((1.0, 1.0)));
    }
}
