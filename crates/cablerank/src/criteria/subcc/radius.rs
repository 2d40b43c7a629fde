//! The largest radius for which a CC is safe ([`SafeRadius`]), enclosed by bisection on the
//! radius between proven verdicts of criterion 2 ([`threshold`]).
//! May depend on: `error`, `solve`, `robot`, `statics`.

use super::{subcc, CcSubcc, SubccOptions, Verdict};
use crate::error::{check_argument, Result};
use crate::robot::Robot;
use crate::solve::monotone::{threshold, MonotoneOptions, Proven};
use crate::statics::Pose;

/// The largest radius for which a CC is safe, enclosed: `lo <= R* <= hi`, where `R*` is
/// the smallest `|c' - c|` of a sub-CC solution with rotation angle at most
/// `max_rotation` (the CC is safe for every radius below `R*`).
#[derive(Debug, Clone)]
pub struct SafeRadius {
    /// Proven: the CC is safe at radius `lo` (0 when no radius was proven safe).
    pub lo: f64,
    /// Proven: a certified solution lies within `hi`; `None` when none was found up to
    /// the cap (then, if `lo == cap`, the CC is safe up to the cap).
    pub hi: Option<f64>,
    /// The cap asked for, m.
    pub cap: f64,
    /// True when `hi - lo <= tol` or the CC is proven safe at the cap.
    pub certified: bool,
    /// Criterion-2 runs made.
    pub runs: usize,
    pub reason: Option<String>,
}

/// The default cap of [`safe_radius`], m (the command line's `--safe-radius-cap`).
pub const SAFE_RADIUS_CAP: f64 = 0.1;

/// The default width of the [`safe_radius`] enclosure, m (`--safe-radius-tol`).
pub const SAFE_RADIUS_TOL: f64 = 1e-3;

/// [`SafeRadius`] of the CC `cables` at `pose`, by bisection on the radius between proven
/// verdicts: a *safe* run at `r` proves `R* > r` (so `lo = r`); an *unsafe* run proves
/// `R* <= hi`, with `hi` the largest distance in its solution's box; an undecided run
/// narrows the search interval but proves nothing (the enclosure stays as proven).
pub fn safe_radius(
    robot: &Robot,
    pose: &Pose,
    cables: &[usize],
    opts: &SubccOptions,
    cap: f64,
    tol: f64,
) -> Result<SafeRadius> {
    check_argument(
        cap.is_finite() && cap > 0.0,
        "safe_radius_cap",
        "a positive radius in metres",
        cap,
    )?;
    check_argument(
        tol.is_finite() && tol > 0.0,
        "safe_radius_tol",
        "a positive tolerance in metres",
        tol,
    )?;
    let run = |r: f64| -> Result<CcSubcc> {
        subcc(robot, pose, cables, &SubccOptions { radius: r, ..*opts })
    };
    let closest = |c: &CcSubcc| -> Option<f64> {
        c.subsets
            .iter()
            .flat_map(|s| s.solutions.iter())
            .map(|s| s.distance.sup())
            .min_by(|a, b| a.total_cmp(b))
    };
    // Bisection on the monotone proven verdict (safe at `r` implies safe at every smaller
    // radius): `threshold` tries the cap first, then halves between the largest safe radius
    // and the smallest one not proven safe. An unsafe run bounds the search by the largest
    // distance of its solution (`hi` keeps that distance, the search `min(h, r)`); an error
    // stops the search (bound -inf) and is returned.
    let mut hi: Option<f64> = None;
    let mut reason = None;
    let mut error = None;
    let t = threshold(
        &MonotoneOptions {
            start: cap,
            cap,
            growth: 1.0,
            abs_tol: tol,
            rel_tol: 0.0,
            floor: 0.0,
            max_evals: 64,
        },
        |r| match run(r) {
            Err(e) => {
                error = Some(e);
                Proven::No {
                    bound: f64::NEG_INFINITY,
                }
            }
            Ok(c) => match c.verdict {
                Verdict::Safe => Proven::Yes,
                Verdict::Unsafe => match closest(&c) {
                    Some(h) => {
                        hi = Some(hi.map_or(h, |x: f64| x.min(h)));
                        Proven::No { bound: h }
                    }
                    // At the cap without a solution: the search stays below the cap.
                    None if r == cap => Proven::No { bound: cap },
                    None => {
                        hi = Some(hi.map_or(r, |x: f64| x.min(r)));
                        Proven::No { bound: r }
                    }
                },
                Verdict::Undecided => {
                    reason = Some(format!("undecided at radius {r}"));
                    Proven::Unknown
                }
            },
        },
    );
    if let Some(e) = error {
        return Err(e);
    }
    let (lo, runs) = (t.lo, t.evaluations);
    if t.evaluations == 1 && lo == cap {
        return Ok(SafeRadius {
            lo: cap,
            hi: None,
            cap,
            certified: true,
            runs,
            reason: None,
        });
    }
    let certified = hi.map(|h| h - lo <= tol).unwrap_or(false);
    if !certified && reason.is_none() {
        reason =
            Some("no solution was certified below the cap, and the cap is not proven safe".into());
    }
    Ok(SafeRadius {
        lo,
        hi,
        cap,
        certified,
        runs,
        reason: if certified { None } else { reason },
    })
}
