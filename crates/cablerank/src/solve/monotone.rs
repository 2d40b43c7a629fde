//! Bisection on a monotone proven verdict: the largest value `s*` of a scalar parameter up
//! to which a property is proven, when the property is monotone in it (true at `s` implies
//! true at every smaller `s`, as for nested uncertainty boxes or nested balls).
//!
//! Each evaluation is a proof attempt: [`Proven::Yes`] proves `s* >= s`, [`Proven::No`]
//! proves `s* <= bound` (a counter-example at some value `bound <= s`), [`Proven::Unknown`]
//! proves nothing but is treated as "not proven" for the search (the interval searched
//! shrinks, the enclosure reported stays what was proven). The result brackets `s*` between
//! the largest value proven and, when one was found, the smallest counter-example; the
//! budget of evaluations bounds the work.

/// What one proof attempt at a value `s` established.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Proven {
    /// The property holds at `s` (so `s* >= s`).
    Yes,
    /// A counter-example at `bound <= s` (so `s* <= bound`).
    No { bound: f64 },
    /// Neither.
    Unknown,
}

/// How the search proceeds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MonotoneOptions {
    /// First value tried (> 0).
    pub start: f64,
    /// Largest value tried: proven at the cap, the search stops there.
    pub cap: f64,
    /// While proven, the next value is `growth` times the last (capped); `1` or less: no
    /// growth (the first value is then usually the cap).
    pub growth: f64,
    /// Stop when `up - lo <= max(abs_tol, rel_tol * lo)`.
    pub abs_tol: f64,
    pub rel_tol: f64,
    /// Stop when nothing is proven and the value tried falls below `floor`.
    pub floor: f64,
    /// Budget of evaluations.
    pub max_evals: usize,
}

/// The bracket found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Threshold {
    /// Largest value proven (0 when none was).
    pub lo: f64,
    /// Smallest counter-example bound found (`s* <= hi`).
    pub hi: Option<f64>,
    /// Smallest value at which the attempt was [`Proven::Unknown`].
    pub unknown_at: Option<f64>,
    /// Evaluations made.
    pub evaluations: usize,
}

/// The search: grow from `start` while proven (up to the cap), then bisect between the
/// largest proven value and the smallest value not proven.
pub fn threshold<F>(opt: &MonotoneOptions, mut prove: F) -> Threshold
where
    F: FnMut(f64) -> Proven,
{
    let mut out = Threshold {
        lo: 0.0,
        hi: None,
        unknown_at: None,
        evaluations: 0,
    };
    let mut eval = |s: f64, out: &mut Threshold| -> Option<f64> {
        out.evaluations += 1;
        match prove(s) {
            Proven::Yes => {
                out.lo = out.lo.max(s);
                None
            }
            Proven::No { bound } => {
                let b = bound.min(s);
                out.hi = Some(out.hi.map_or(b, |h: f64| h.min(b)));
                Some(b)
            }
            Proven::Unknown => {
                out.unknown_at = Some(out.unknown_at.map_or(s, |u: f64| u.min(s)));
                Some(s)
            }
        }
    };
    // bracket upward
    let mut s = opt.start.min(opt.cap);
    let mut up = loop {
        match eval(s, &mut out) {
            None => {
                if s >= opt.cap || opt.growth <= 1.0 || out.evaluations >= opt.max_evals {
                    return out;
                }
                s = (s * opt.growth).min(opt.cap);
            }
            Some(u) => break u,
        }
    };
    // bisect between lo (proven) and up (not proven)
    while out.evaluations < opt.max_evals {
        let tol = opt.abs_tol.max(opt.rel_tol * out.lo);
        if up - out.lo <= tol || (out.lo == 0.0 && up < opt.floor) {
            break;
        }
        let s = 0.5 * (out.lo + up);
        if let Some(u) = eval(s, &mut out) {
            up = u.min(up);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opts() -> MonotoneOptions {
        MonotoneOptions {
            start: 1.0,
            cap: 1000.0,
            growth: 2.0,
            abs_tol: 0.0,
            rel_tol: 1e-3,
            floor: 1e-9,
            max_evals: 100,
        }
    }

    /// A toy property, `s <= s*`, proven exactly: the bracket holds `s*` and is as narrow as
    /// asked, whether `s*` is above or below the start.
    #[test]
    fn brackets_the_threshold() {
        for star in [0.013, 0.7, 1.0, 3.3, 250.0] {
            let t = threshold(&opts(), |s| {
                if s <= star {
                    Proven::Yes
                } else {
                    Proven::No { bound: s }
                }
            });
            let hi = t.hi.unwrap();
            assert!(t.lo <= star && star <= hi, "{star}: {t:?}");
            assert!(hi - t.lo <= 1e-3 * t.lo + 1e-15, "{star}: {t:?}");
            assert_eq!(t.unknown_at, None);
        }
    }

    /// Proven at the cap: stop there, no counter-example.
    #[test]
    fn proven_up_to_the_cap() {
        let t = threshold(&opts(), |_| Proven::Yes);
        assert_eq!(t.lo, 1000.0);
        assert_eq!(t.hi, None);
        assert!(t.evaluations <= 12);
    }

    /// A counter-example's bound below the value tried tightens the bracket; a band of
    /// unknown answers is never reported as proven, and the search stops at the floor
    /// when nothing is proven.
    #[test]
    fn bounds_and_unknowns() {
        let star = 2.0;
        let t = threshold(
            &MonotoneOptions {
                start: 10.0,
                growth: 1.0,
                abs_tol: 1e-6,
                rel_tol: 0.0,
                ..opts()
            },
            |s| {
                if s <= star {
                    Proven::Yes
                } else {
                    Proven::No {
                        bound: star + 0.5 * (s - star),
                    }
                }
            },
        );
        assert!(t.lo <= star && star <= t.hi.unwrap() && t.hi.unwrap() - t.lo <= 1e-6);
        let t = threshold(&opts(), |s| {
            if s <= 0.5 {
                Proven::Yes
            } else if s <= 0.8 {
                Proven::Unknown
            } else {
                Proven::No { bound: s }
            }
        });
        assert!(t.lo <= 0.5 && t.lo > 0.49, "{t:?}");
        assert!(t.unknown_at.unwrap() > 0.5 && t.unknown_at.unwrap() <= 0.8);
        assert!(t.hi.unwrap() > 0.8);
        let t = threshold(&opts(), |_| Proven::Unknown);
        assert_eq!(t.lo, 0.0);
        assert!(t.evaluations < 40, "{t:?}");
    }
}
