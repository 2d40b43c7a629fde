//! Tension limits in criterion 3 (SPEC section 1: "tension positive" means "within the
//! limits"). The verdict of the paper's model comes first ([`super::verdict::decide`]); its
//! proven enclosures of every tension over every model then decide the limits:
//!
//! - **robust** with limits: every enclosure inside its cable's `[min, max]` (the enclosures
//!   hold every model's real pose, so every model meets the limits);
//! - **not robust**: the paper's model is not robust (a model with a tension proven negative,
//!   so below any minimum `>= 0`, or a pose leaving the ball: both stand with limits), or a
//!   witness model whose tension is proven below its minimum or above its maximum
//!   ([`Model::limit_witness`]);
//! - otherwise **undecided**, with the cable, its enclosure and the limit it is not proven to
//!   meet.

use super::model::*;
use super::verdict::{fmt_iv, not_robust_as, Outcome};
use super::witness::Breach;
use super::Verdict;
use crate::interval::Interval;

/// Whether the enclosure `t` is proven within `(min, max)`.
fn within(t: &Interval, (min, max): (f64, f64)) -> bool {
    !t.is_empty() && t.inf() >= min && (max == f64::INFINITY || t.sup() <= max)
}

/// The outcome `o` of the paper's model turned into the outcome with the tension limits
/// `limits` (the CC's cables, in its order). Unchanged when every limit is `0` and `+inf`.
pub(super) fn apply_limits(m: &Model, mut o: Outcome, limits: &[(f64, f64); 6]) -> Outcome {
    if limits.iter().all(|&l| l == (0.0, f64::INFINITY)) || o.verdict == Verdict::NotRobust {
        return o;
    }
    let unproven: Vec<usize> = match &o.tensions {
        Some(t) if o.verdict == Verdict::Robust => {
            (0..6).filter(|&i| !within(&t[i], limits[i])).collect()
        }
        _ => (0..6).collect(),
    };
    if unproven.is_empty() {
        return o;
    }
    // A witness for a limit the enclosures do not prove: below a positive minimum, above a
    // finite maximum (a model below 0 was the paper's model's witness). Its real pose must lie
    // in the ball reported: the one the direct method enlarged to hold every model's pose.
    let (ball, rot) = o.ball.unwrap_or((m.ball, m.rot));
    let m = &Model {
        ball,
        rot,
        ..m.clone()
    };
    for &i in &unproven {
        let (min, max) = limits[i];
        let mut breaches = Vec::with_capacity(2);
        if min > 0.0 {
            breaches.push(Breach::Below(min));
        }
        if max.is_finite() {
            breaches.push(Breach::Above(max));
        }
        for b in breaches {
            if let Some(w) = m.limit_witness(&m.root, i, b, &[0.0; NZ]) {
                let (what, limit) = match b {
                    Breach::Below(l) => ("below its minimum", l),
                    Breach::Above(l) => ("above its maximum", l),
                };
                return not_robust_as(o, w, m, &format!("{what} {limit} N"));
            }
        }
    }
    if o.verdict == Verdict::Robust {
        let i = unproven[0];
        let (min, max) = limits[i];
        let proven = match &o.tensions {
            Some(t) => format!("proven only in {}", fmt_iv(t[i])),
            None => "not enclosed".to_string(),
        };
        o.verdict = Verdict::Undecided;
        o.reason = Some(format!(
            "every tension is proven positive, but the tension of cable {} is {proven} over the models, not within its limits [{min}, {max}] N, and no model within the bounds was found outside them",
            m.cables[i],
        ));
    }
    o
}
