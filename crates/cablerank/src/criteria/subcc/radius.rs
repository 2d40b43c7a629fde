//! The largest radius for which a CC is safe ([`SafeRadius`]), enclosed by bisection on the
//! radius between proven verdicts of criterion 2.
//! May depend on: `error`, `robot`, `statics`.

use super::{subcc, CcSubcc, SubccOptions, Verdict};
use crate::error::{Error, Result};
use crate::robot::Robot;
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
    if !(cap.is_finite() && cap > 0.0) {
        return Err(Error::argument(
            "safe_radius_cap",
            format!("expected a positive radius in metres, found {cap}"),
        ));
    }
    if !(tol.is_finite() && tol > 0.0) {
        return Err(Error::argument(
            "safe_radius_tol",
            format!("expected a positive tolerance in metres, found {tol}"),
        ));
    }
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
    let mut runs = 1;
    let first = run(cap)?;
    let mut lo = 0.0;
    let mut hi: Option<f64> = None;
    let mut reason = None;
    match first.verdict {
        Verdict::Safe => {
            return Ok(SafeRadius {
                lo: cap,
                hi: None,
                cap,
                certified: true,
                runs,
                reason: None,
            })
        }
        Verdict::Unsafe => hi = closest(&first),
        Verdict::Undecided => reason = Some(format!("undecided at radius {cap}")),
    }
    let mut upper = hi.unwrap_or(cap);
    while upper - lo > tol && runs < 64 {
        let r = 0.5 * (lo + upper);
        runs += 1;
        let c = run(r)?;
        match c.verdict {
            Verdict::Safe => lo = r,
            Verdict::Unsafe => {
                let h = closest(&c).unwrap_or(r);
                hi = Some(hi.map_or(h, |x: f64| x.min(h)));
                upper = h.min(r);
            }
            Verdict::Undecided => {
                reason = Some(format!("undecided at radius {r}"));
                upper = r;
            }
        }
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
