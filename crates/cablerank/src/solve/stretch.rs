//! Bisection of a stretch `[lo, hi]` of a scalar parameter on proven verdicts at points and
//! on sub-stretches, knowing nothing of what is proven:
//! - [`narrow_sign_change`]: a function with proven opposite signs at `lo` and `hi` has a
//!   sign change between them; bisecting on the proven sign at interior points keeps one
//!   between the ends while the stretch shrinks to a tolerance;
//! - [`shrink_stretch`]: drop the sub-stretches on which a property is proven (e.g. a
//!   function proven nonzero), bisecting the others down to a tolerance or a budget; what is
//!   left, merged, holds every point where the property was not proven.
//!
//! Both only combine the proofs of their callback: the conclusion is as certified as they
//! are. The second is a [`pave`](super::paver::pave()). May depend on: `solve::paver`.

use super::paver::{pave, Visit};
use std::convert::Infallible;

/// Narrow the enclosure `[lo, hi]` of a sign change by bisection on proven signs.
///
/// `sign_lo` is the proven sign at `lo` (the one at `hi` is the opposite), `sign_at(t)` the
/// proven sign at `t`, if any. At each step the points at 0.5, then 0.25, then 0.75 of the
/// stretch are tried, and the first with a proven sign replaces the end of that sign (when
/// the sign at the middle is within rounding of 0, a point a quarter away still halves the
/// stretch on one side). Stops when `hi - lo <= tol`, when no tried point has a proven
/// sign, or when the stretch cannot be split in floating point. A sign change stays
/// between the returned ends: each end keeps its proven sign.
pub fn narrow_sign_change<F>(lo: f64, hi: f64, sign_lo: i8, tol: f64, mut sign_at: F) -> (f64, f64)
where
    F: FnMut(f64) -> Option<i8>,
{
    let (mut lo, mut hi) = (lo, hi);
    'bisect: while hi - lo > tol {
        for frac in [0.5, 0.25, 0.75] {
            let m = lo + frac * (hi - lo);
            if !(m > lo && m < hi) {
                break 'bisect;
            }
            match sign_at(m) {
                Some(s) if s == sign_lo => lo = m,
                Some(_) => hi = m,
                None => continue,
            }
            continue 'bisect;
        }
        break;
    }
    (lo, hi)
}

/// What [`shrink_stretch`]'s callback proved on a sub-stretch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StretchTest {
    /// The property holds on the whole sub-stretch: it is dropped.
    Proven,
    /// Not proven: it is split further when it can be.
    Open,
    /// Not proven, and the caller's budget ran out: it is kept whole.
    Exhausted,
}

/// Shrink `[lo, hi]` to the sub-stretches where `test` does not prove the property,
/// bisecting depth first (left before right) until a piece is proven, narrower than `tol`,
/// cannot be split in floating point, `budget` splits have been made, or `test` reports the
/// caller's budget exhausted. Returns the pieces left, overlapping or touching ones merged,
/// in increasing order: every point of `[lo, hi]` outside them is in a proven piece.
pub fn shrink_stretch<F>(lo: f64, hi: f64, tol: f64, budget: usize, mut test: F) -> Vec<(f64, f64)>
where
    F: FnMut(f64, f64) -> StretchTest,
{
    let mut out: Vec<(f64, f64)> = Vec::new();
    let mut budget = budget;
    pave((lo, hi), |(a, b), _| -> Visit<(f64, f64), Infallible> {
        let t = test(a, b);
        if t == StretchTest::Proven {
            return Visit::Done;
        }
        let m = a + 0.5 * (b - a);
        if b - a <= tol || !(m > a && m < b) || budget == 0 || t == StretchTest::Exhausted {
            match out.last_mut() {
                Some(l) if a <= l.1 => l.1 = l.1.max(b),
                _ => out.push((a, b)),
            }
            return Visit::Done;
        }
        budget -= 1;
        Visit::Split((a, m), (m, b))
    });
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn narrow_sign_change_keeps_the_root_between_proven_signs() {
        // sign(t - r), undecided within 1e-9 of r.
        for r in [0.1, 0.333, 0.5, 0.77] {
            let sign = |t: f64| {
                if (t - r).abs() < 1e-9 {
                    None
                } else if t > r {
                    Some(1)
                } else {
                    Some(-1)
                }
            };
            let (lo, hi) = narrow_sign_change(0.0, 1.0, -1, 1e-6, sign);
            assert!(lo < r && r < hi, "{r}: [{lo}, {hi}]");
            assert!(hi - lo <= 1e-6 || hi - lo < 4e-9, "{r}: [{lo}, {hi}]");
        }
    }

    #[test]
    fn shrink_stretch_leaves_what_is_not_proven() {
        // The property fails only near 0.3 and on [0.6, 0.62].
        let bad = |a: f64, b: f64| (a <= 0.3 && 0.3 <= b) || (a <= 0.62 && 0.6 <= b);
        let left = shrink_stretch(0.0, 1.0, 1e-3, 10_000, |a, b| {
            if bad(a, b) {
                StretchTest::Open
            } else {
                StretchTest::Proven
            }
        });
        assert!(left.iter().any(|&(a, b)| a <= 0.3 && 0.3 <= b));
        assert!(left.iter().any(|&(a, b)| a <= 0.6 && 0.62 <= b));
        assert!(left.windows(2).all(|w| w[0].1 < w[1].0));
        let total: f64 = left.iter().map(|(a, b)| b - a).sum();
        assert!(total < 0.03, "{left:?}");
        // A budget of 0 splits keeps the stretch whole.
        assert_eq!(
            shrink_stretch(0.0, 1.0, 1e-3, 0, |_, _| StretchTest::Open),
            vec![(0.0, 1.0)]
        );
    }
}
