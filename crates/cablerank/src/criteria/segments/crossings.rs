//! Step 3 of [`segments`](super::segments): where a determinant is strictly monotone on a
//! box of the joint branch and bound, the interval Newton operator contracts the box onto
//! its only possible zero, and the zero is certified by proven opposite signs at the two
//! ends of its enclosure, narrowed to `tol` by bisection on proven signs.
//!
//! What is proven: every zero of the determinant in the monotone box lies in the recorded
//! event; a `Crossing { simple: true }` event has proven opposite signs at its ends.
//! May depend on: `interval`, `solve`, `criteria`.

use super::enclose::{enclose, FEnc, Probe};
use super::search::{Event, EventKind, Pending, Work};
use crate::interval::{iv, pt, sign};
use crate::solve::narrow_sign_change;

impl Work<'_> {
    /// `f_d` is strictly monotone on `mono = [lo, hi]` (its derivative enclosure `e.fp`
    /// excludes 0): isolate its zero, if any, with the interval Newton operator.
    pub(super) fn newton(&mut self, d: usize, lo: f64, hi: f64, e: FEnc<1>, p: &Probe<1>) {
        let mono = (lo, hi);
        let (mut x, mut e, mut tm, mut fp_prev) = (iv(lo, hi), e, p.tm[0], e.fp[0]);
        loop {
            if sign(e.f).is_some() {
                return;
            }
            // Both enclose f' on X (X lies in every previous box).
            let fp = {
                let i = e.fp[0].intersection(fp_prev);
                if i.is_empty() || sign(i).is_none() {
                    fp_prev
                } else {
                    i
                }
            };
            // Every zero of f in X lies in N(X) = t_m - f(t_m) / f'(X).
            let n = (pt(tm) - e.fm / fp).intersection(x);
            if n.is_empty() {
                return;
            }
            let progress = n.wid() < x.wid();
            x = n;
            if x.wid() <= self.tol || !progress {
                break;
            }
            if self.exhausted() {
                self.pending[d].push((x.inf(), x.sup(), Pending::Budget));
                return;
            }
            fp_prev = fp;
            let q = self.probe(x.inf(), x.sup());
            if !q.defined {
                break;
            }
            tm = q.tm[0];
            e = enclose(&self.dets[d].f.field, &q);
        }
        self.certify(d, mono, x.inf(), x.sup());
    }

    /// Every zero of `f_d` in `mono` lies in `[a, b]` and `f_d` is monotone on `mono`: prove
    /// the sign change with the signs at the ends, widening `[a, b]` within `mono` (where
    /// `f_d != 0`) while an end is within rounding of the zero; then bisect on proven signs
    /// down to `tol` where Newton stopped short of it.
    fn certify(&mut self, d: usize, mono: (f64, f64), a: f64, b: f64) {
        let (mut lo, mut hi) = (a, b);
        let (mut slo, mut shi) = (self.sign_at(d, lo), self.sign_at(d, hi));
        let mut w = (b - a).max(f64::EPSILON * a.abs().max(b.abs()).max(f64::MIN_POSITIVE));
        for _ in 0..80 {
            if slo.is_some() && shi.is_some() {
                break;
            }
            let (nlo, nhi) = ((a - w).max(mono.0), (b + w).min(mono.1));
            if (slo.is_some() || nlo == lo) && (shi.is_some() || nhi == hi) {
                break;
            }
            if slo.is_none() && nlo < lo {
                lo = nlo;
                slo = self.sign_at(d, lo);
            }
            if shi.is_none() && nhi > hi {
                hi = nhi;
                shi = self.sign_at(d, hi);
            }
            w *= 2.0;
        }
        match (slo, shi) {
            (Some(x), Some(y)) if x != y => {
                // Bisection on proven signs: the sign change stays between lo and hi.
                let tol = self.tol;
                (lo, hi) = narrow_sign_change(lo, hi, x, tol, |m| self.sign_at(d, m));
                self.events[d].push(Event { lo, hi, kind: EventKind::Crossing { simple: true } });
            }
            // Monotone with the same sign at both ends: no zero.
            (Some(_), Some(_)) => {}
            _ => self.events[d].push(Event {
                lo,
                hi,
                kind: EventKind::Undecided("a zero of the determinant whose sign change cannot be proven (the values next to it are within rounding error of 0)".into()),
            }),
        }
    }
}
