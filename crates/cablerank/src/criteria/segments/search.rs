//! Steps 2 to 4 of [`segments`](super::segments): the joint branch and bound over `t`, the
//! interval Newton isolation of the simple zeros and their certification by proven signs,
//! and the merging and direct shrinking of the stretches left undecided.
//!
//! One branch and bound shared by all the determinants of all the CCs: a box keeps the list
//! of the functions not yet decided on it, and a function is dropped from a box only when 0
//! is proven outside its enclosure there, so no zero is missed. The events recorded per
//! determinant (certified crossings, undecided stretches) enclose all its zeros.
//! May depend on: `interval`, `solve`, `statics`, `criteria`, `path`.

use super::direct::DirectGeometry;
use super::enclose::{enclose, enclose_on_box, Probe};
use crate::criteria::limits_path::{direct_sign, status_with_wants, CcFunction};
use crate::interval::{iv, pt, sign, Interval};
use crate::path::Path;
use crate::solve::{pave, shrink_stretch, StretchTest, Visit};
use crate::statics::Status;
use std::convert::Infallible;

/// One of the functions of every CC (its 7 determinants without limits).
pub(super) struct Det<'a> {
    pub(super) cc: usize,
    pub(super) f: CcFunction<'a>,
}

/// Why a stretch of one determinant was left undecided.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(super) enum Pending {
    /// Narrower than `tol` without a proven sign change or sign.
    Width,
    /// `|f|` proven below its own rounding error.
    Noise,
    /// The box budget ran out.
    Budget,
}

impl Pending {
    pub(super) fn reason(&self) -> &'static str {
        match self {
            Pending::Width => "no sign of the determinant can be proven on this stretch narrower than the tolerance, and no sign change either (a tangential zero, or zeros closer together than the tolerance)",
            Pending::Noise => "the determinant is within rounding error of 0 on this stretch (a tangential zero, or it vanishes identically along the path)",
            Pending::Budget => "the box or time budget ran out before this stretch was decided",
        }
    }
}

#[derive(Debug, Clone)]
pub(super) enum EventKind {
    Crossing { simple: bool },
    Undecided(String),
}

#[derive(Debug, Clone)]
pub(super) struct Event {
    pub(super) lo: f64,
    pub(super) hi: f64,
    pub(super) kind: EventKind,
}

pub(super) struct Work<'a> {
    pub(super) path: &'a Path,
    pub(super) c0: [Interval; 3],
    pub(super) dets: Vec<Det<'a>>,
    /// The functions of CC `k` are `dets[starts[k]..starts[k + 1]]`.
    pub(super) starts: Vec<usize>,
    /// For the direct determinants.
    pub(super) geometry: DirectGeometry,
    /// The cables of each CC, numbered from 1.
    pub(super) ccs: Vec<Vec<usize>>,
    pub(super) tol: f64,
    pub(super) max_boxes: usize,
    pub(super) deadline: Option<std::time::Instant>,
    pub(super) boxes: usize,
    pub(super) events: Vec<Vec<Event>>,
    pub(super) pending: Vec<Vec<(f64, f64, Pending)>>,
}

impl<'a> Work<'a> {
    /// The box or the time budget has run out.
    pub(super) fn exhausted(&self) -> bool {
        self.boxes >= self.max_boxes
            || self
                .deadline
                .is_some_and(|d| std::time::Instant::now() >= d)
    }

    pub(super) fn probe(&mut self, lo: f64, hi: f64) -> Probe<1> {
        self.boxes += 1;
        let tm = lo + 0.5 * (hi - lo);
        let t = iv(lo, hi);
        let e = self.path.enclose(t);
        let (cm, dm) = if lo == hi {
            (e.c, e.domain)
        } else {
            self.path.enclose_value(pt(tm))
        };
        let c0 = self.c0;
        Probe {
            t: [t],
            tm: [tm],
            c: std::array::from_fn(|l| e.c[l] - c0[l]),
            dc: [e.dc],
            cm: std::array::from_fn(|l| cm[l] - c0[l]),
            defined: e.domain.is_defined() && dm.is_defined(),
        }
    }

    /// Enclosure of `c(t)` (world frame) at one parameter value.
    pub(super) fn point(&mut self, t: f64) -> Option<[Interval; 3]> {
        self.boxes += 1;
        let (c, dom) = self.path.enclose_value(pt(t));
        if !dom.is_defined() {
            return None;
        }
        Some(c)
    }

    pub(super) fn offset(&self, c: &[Interval; 3]) -> [Interval; 3] {
        std::array::from_fn(|l| c[l] - self.c0[l])
    }

    /// Sign of determinant `d` for every position in the box `c` (world frame), computed
    /// directly ([`DirectGeometry::sign`]).
    pub(super) fn sign_direct(&self, d: usize, c: &[Interval; 3]) -> Option<i8> {
        let det = &self.dets[d];
        direct_sign(&self.geometry, &self.ccs[det.cc], &det.f, c)
    }

    /// Proven sign of determinant `d` at `t`: from its polynomial, else computed directly.
    pub(super) fn sign_at(&mut self, d: usize, t: f64) -> Option<i8> {
        let c = self.point(t)?;
        sign(enclose_on_box(&self.dets[d].f.field, &self.offset(&c)))
            .or_else(|| self.sign_direct(d, &c))
    }

    /// The joint branch and bound over `[t0, t1]`, depth first (left before right).
    pub(super) fn run(&mut self) {
        let (t0, t1) = self.path.range();
        let root = (t0, t1, (0..self.dets.len() as u32).collect::<Vec<u32>>());
        pave(root, |(lo, hi, active), _| -> Visit<_, Infallible> {
            if self.exhausted() {
                for &d in &active {
                    self.pending[d as usize].push((lo, hi, Pending::Budget));
                }
                return Visit::Done;
            }
            let p = self.probe(lo, hi);
            let mut keep = Vec::new();
            let can_split = hi - lo > self.tol && p.tm[0] > lo && p.tm[0] < hi;
            for &d in &active {
                if !p.defined {
                    keep.push(d);
                    continue;
                }
                let e = enclose(&self.dets[d as usize].f.field, &p);
                if sign(e.f).is_some() {
                    continue; // no zero of f_d on T
                }
                if sign(e.fp[0]).is_some() {
                    self.newton(d as usize, lo, hi, e, &p);
                    continue;
                }
                if e.fm.wid().is_finite() && e.f.mag() <= 4.0 * e.fm.wid() {
                    self.pending[d as usize].push((lo, hi, Pending::Noise));
                    continue;
                }
                keep.push(d);
            }
            if keep.is_empty() {
                return Visit::Done;
            }
            if !can_split {
                for &d in &keep {
                    self.pending[d as usize].push((lo, hi, Pending::Width));
                }
                return Visit::Done;
            }
            Visit::Split((lo, p.tm[0], keep.clone()), (p.tm[0], hi, keep))
        });
    }

    /// Merge the undecided boxes of each determinant into stretches; a stretch with proven
    /// opposite signs at its ends is a certified (non-simple) crossing.
    pub(super) fn settle_pending(&mut self) {
        for d in 0..self.dets.len() {
            let mut v = std::mem::take(&mut self.pending[d]);
            v.sort_by(|x, y| x.0.total_cmp(&y.0));
            let mut merged: Vec<(f64, f64, Vec<Pending>)> = Vec::new();
            for (lo, hi, why) in v {
                match merged.last_mut() {
                    Some(m) if lo <= m.1 => {
                        m.1 = m.1.max(hi);
                        if !m.2.contains(&why) {
                            m.2.push(why);
                        }
                    }
                    _ => merged.push((lo, hi, vec![why])),
                }
            }
            for (lo, hi, mut why) in merged {
                why.sort();
                let pieces = if why.contains(&Pending::Budget) {
                    vec![(lo, hi)]
                } else {
                    self.refine_direct(d, lo, hi)
                };
                for (a, b) in pieces {
                    // f_d has no zero outside its events, so the signs at the ends of a
                    // piece are those next to it.
                    let (sa, sb) = (self.sign_at(d, a), self.sign_at(d, b));
                    let kind = match (sa, sb) {
                        (Some(x), Some(y)) if x != y => EventKind::Crossing { simple: false },
                        _ => EventKind::Undecided(
                            why.iter()
                                .map(|w| w.reason())
                                .collect::<Vec<_>>()
                                .join("; "),
                        ),
                    };
                    self.events[d].push(Event { lo: a, hi: b, kind });
                }
            }
        }
    }

    /// Shrink an undecided stretch of determinant `d` with the direct determinant on
    /// parameter boxes: where interval elimination proves the 6x6 matrix regular for every
    /// position in `c(T)`, the determinant has no zero on `T`. Returns what is left, merged,
    /// in increasing order.
    pub(super) fn refine_direct(&mut self, d: usize, lo: f64, hi: f64) -> Vec<(f64, f64)> {
        let tol = self.tol;
        shrink_stretch(lo, hi, tol, 20_000, |a, b| {
            self.boxes += 1;
            let (c, dom) = self.path.enclose_value(iv(a, b));
            if dom.is_defined() && self.sign_direct(d, &c).is_some() {
                StretchTest::Proven
            } else if self.exhausted() {
                StretchTest::Exhausted
            } else {
                StretchTest::Open
            }
        })
    }

    /// Certified status of CC `k` at the parameter `t`, from the signs of its functions
    /// (without limits: valid when every `det M_S^(i)` has the sign of `det M_S`).
    pub(super) fn status_at(&mut self, k: usize, t: f64) -> Status {
        let c = match self.point(t) {
            Some(c) => c,
            None => return Status::Undecided,
        };
        let off = self.offset(&c);
        let fs = self.starts[k]..self.starts[k + 1];
        let s: Vec<Option<i8>> = fs
            .clone()
            .map(|d| {
                sign(enclose_on_box(&self.dets[d].f.field, &off))
                    .or_else(|| self.sign_direct(d, &c))
            })
            .collect();
        let want: Vec<i8> = fs.map(|d| self.dets[d].f.want).collect();
        status_with_wants(&s, &want)
    }
}
