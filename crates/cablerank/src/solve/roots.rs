//! Floating-point guidance for the searches: where a function of one variable first changes
//! sign along a sampled range, refined by bisection. Nothing here is a proof: the callers use
//! the point found as a start, a candidate or the centre of a segment whose sign change they
//! then prove with intervals (e.g. `criteria::reach`'s witnesses). Written once here so that no
//! criterion carries its own bisection loop.

/// Bisect `[lo, hi]`, where `f` has the sign of `f_lo` at `lo` and (by the caller's sampling)
/// another sign at `hi`, `halvings` times; returns the midpoint of the last bracket. A value of
/// 0 counts as positive (`f64::signum`), as in the callers' sampling.
pub fn bisect_sign(f: impl Fn(f64) -> f64, lo: f64, hi: f64, f_lo: f64, halvings: usize) -> f64 {
    let (mut lo, mut hi) = (lo, hi);
    for _ in 0..halvings {
        let mid = 0.5 * (lo + hi);
        let (l, h) = (lo, hi);
        if f(mid).signum() == f_lo.signum() {
            lo = mid;
        } else {
            hi = mid;
        }
        // A bracket the halving left as it was stays so (the same midpoint, the same value
        // of `f`): the remaining halvings would change nothing.
        if lo.to_bits() == l.to_bits() && hi.to_bits() == h.to_bits() {
            break;
        }
    }
    0.5 * (lo + hi)
}

/// The first sign change of `f` on `[0, end]` sampled at `samples` equal steps (a sample of
/// exactly 0 also counts), refined by `halvings` bisections: `None` when every sample has the
/// sign of `f(0)`.
pub fn first_sign_change(
    f: impl Fn(f64) -> f64,
    end: f64,
    samples: usize,
    halvings: usize,
) -> Option<f64> {
    let b = first_bracket(&f, end, samples)?;
    Some(bisect_sign(&f, b.lo, b.hi, b.f_lo, halvings))
}

/// The first sampled sign change of a function of one variable ([`first_bracket`]): `f` has
/// the sign of `f_lo` at `lo` (or `f_lo = 0`) and another at `hi`, whose value is `f_hi`.
#[derive(Debug, Clone, Copy)]
pub struct Bracket {
    pub lo: f64,
    pub hi: f64,
    pub f_lo: f64,
    pub f_hi: f64,
}

/// The first sign change of `f` on `[0, end]` sampled at `samples` equal steps (a sample of
/// exactly 0 also counts), unrefined: `None` when every sample has the sign of `f(0)`.
pub fn first_bracket(f: impl Fn(f64) -> f64, end: f64, samples: usize) -> Option<Bracket> {
    let (mut t0, mut f0) = (0.0, f(0.0));
    for j in 1..=samples {
        let t1 = end * j as f64 / samples as f64;
        let f1 = f(t1);
        if f0 == 0.0 || f0.signum() != f1.signum() {
            return Some(Bracket {
                lo: t0,
                hi: t1,
                f_lo: f0,
                f_hi: f1,
            });
        }
        t0 = t1;
        f0 = f1;
    }
    None
}

/// Bisect `[a, b]` on a predicate true at `a` and false at `b` (`Some(true)`: keep the lower
/// end there, `Some(false)`: the upper one, `None`: stop), `halvings` times at most; returns the
/// last bracket.
pub fn bisect_predicate(
    mut holds: impl FnMut(f64) -> Option<bool>,
    a: f64,
    b: f64,
    halvings: usize,
) -> (f64, f64) {
    let (mut a, mut b) = (a, b);
    for _ in 0..halvings {
        let mid = 0.5 * (a + b);
        match holds(mid) {
            Some(true) => a = mid,
            Some(false) => b = mid,
            None => break,
        }
    }
    (a, b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_first_root_and_brackets_it() {
        // roots at 0.3 and 0.7: the first one is found
        let f = |t: f64| (t - 0.3) * (t - 0.7);
        let r = first_sign_change(f, 1.0, 10, 50).unwrap();
        assert!((r - 0.3).abs() < 1e-12, "{r}");
        assert_eq!(first_sign_change(|t: f64| t * t + 1.0, 1.0, 10, 50), None);
        // a sample exactly at 0 counts
        assert_eq!(first_sign_change(|t: f64| t - 0.5, 1.0, 2, 0), Some(0.25));
        let (a, b) = bisect_predicate(|x| Some(x < 0.25), 0.0, 1.0, 40);
        assert!(a < 0.25 && 0.25 <= b && b - a < 1e-11);
        assert_eq!(bisect_predicate(|_| None, 0.0, 1.0, 40), (0.0, 1.0));
        // the bracket first_sign_change refines
        let b = first_bracket(f, 1.0, 10).unwrap();
        assert!(b.lo <= 0.3 && 0.3 <= b.hi && b.hi - b.lo <= 0.1 + 1e-15);
        assert_eq!(bisect_sign(f, b.lo, b.hi, b.f_lo, 50), r);
    }
}
