//! The distance problem of criterion 1 along a path or over a surface: `min |d - e(p)|`
//! over the parameter box and `p_k(d) = 0` (`e(p) = c(p) - c0`), as a [`MinProblem`] for the
//! certified best-first branch and bound [`minimize`](crate::solve::minimize).
//!
//! [`Carrier`] is the set of positions `c(p)` (a path, one parameter, or a surface, two) with
//! interval enclosures of `c` and its derivatives. The lower bound of a box is the smallest
//! norm of `D - e(P)`; a box is discarded only when it provably holds no Fritz-John point of
//! the problem or none below the incumbent (see the module documentation of the parent).
//! The floating-point guidance is in `guidance`, the certificates of upper bounds in
//! `witness`.
//! May depend on: `interval`, `solve`, `criteria`, `path`.

use crate::criteria::reach::CondField;
use crate::interval::{cross3, dot3, iv, pt, IBox, IVec3, Interval};
use crate::path::Path;
use crate::solve::{Field3, LocalForm, MinProblem, Processed};

/// A set of positions `c(p)` parametrised over a box of `N` parameters (a path, `N = 1`, or
/// a surface, `N = 2`), with interval enclosures of `c` and of its partial derivatives.
pub(in crate::criteria) trait Carrier<const N: usize> {
    /// The parameter box (a range may be a single value).
    fn ranges(&self) -> [(f64, f64); N];
    /// `c(P)`, world frame.
    fn value(&self, p: &[Interval; N]) -> IVec3;
    /// `c(P)` and `dc/dp_k (P)`.
    fn jet(&self, p: &[Interval; N]) -> (IVec3, [IVec3; N]);
    /// Floating-point `c(p)` (guidance only).
    fn point_f64(&self, p: [f64; N]) -> [f64; 3];
}

impl Carrier<1> for Path {
    fn ranges(&self) -> [(f64, f64); 1] {
        [self.range()]
    }
    fn value(&self, p: &[Interval; 1]) -> IVec3 {
        self.enclose_value(p[0]).0
    }
    fn jet(&self, p: &[Interval; 1]) -> (IVec3, [IVec3; 1]) {
        let e = self.enclose(p[0]);
        (e.c, [e.dc])
    }
    fn point_f64(&self, p: [f64; 1]) -> [f64; 3] {
        Path::point_f64(self, p[0])
    }
}

/// Certificate of an upper bound of the distance from a carrier point `c(p)` to a zero set:
/// the determinant has proven opposite signs at the two ends of the segment (world, m), and
/// both ends are proven within the bound of `c(p)`.
#[derive(Debug, Clone, PartialEq)]
pub(in crate::criteria) struct ParamWitness<const N: usize> {
    pub p: [f64; N],
    pub ends: [[f64; 3]; 2],
}

/// `min |d - e(p)|` over the parameter box and `p(d) = 0`, boxes `[P_1..P_N, D_x, D_y, D_z]`,
/// `e(p) = c(p) - c0`.
pub(super) struct ZeroDistance<'a, C: Carrier<N>, const N: usize> {
    pub(super) carrier: &'a C,
    pub(super) ranges: [(f64, f64); N],
    pub(super) c0: [f64; 3],
    /// The condition's field: a determinant, or a tension compared with its limit.
    pub(super) f: CondField<'a>,
    pub(super) final_width: f64,
}

pub(super) fn norm(x: [f64; 3]) -> f64 {
    (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt()
}

pub(super) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(super) fn dotf(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

impl<'a, C: Carrier<N>, const N: usize> ZeroDistance<'a, C, N> {
    pub(super) fn new(carrier: &'a C, c0: [f64; 3], f: CondField<'a>, final_width: f64) -> Self {
        ZeroDistance {
            carrier,
            ranges: carrier.ranges(),
            c0,
            f,
            final_width,
        }
    }

    /// `e(P) = c(P) - c0`.
    pub(super) fn e(&self, p: &[Interval; N]) -> IVec3 {
        let c = self.carrier.value(p);
        std::array::from_fn(|l| c[l] - pt(self.c0[l]))
    }

    /// `e(P)` and the partial derivatives `c_k(P)`.
    pub(super) fn e_de(&self, p: &[Interval; N]) -> (IVec3, [IVec3; N]) {
        let (c, dc) = self.carrier.jet(p);
        (std::array::from_fn(|l| c[l] - pt(self.c0[l])), dc)
    }

    pub(super) fn in_range(&self, p: &[f64; N]) -> bool {
        (0..N).all(|k| self.ranges[k].0 <= p[k] && p[k] <= self.ranges[k].1)
    }

    pub(super) fn params(b: &IBox) -> [Interval; N] {
        std::array::from_fn(|k| b.0[k])
    }
}

impl<'a, C: Carrier<N>, const N: usize> MinProblem for ZeroDistance<'a, C, N> {
    type Witness = ParamWitness<N>;

    fn lower_bound(&self, b: &IBox) -> f64 {
        let e = self.e(&Self::params(b));
        // min over the box of |d - e(p)| >= |mig(D - e(P))|.
        let s = (0..3).fold(pt(0.0), |acc, l| acc + pt((b.0[N + l] - e[l]).mig()).sqr());
        s.sqrt().inf()
    }

    fn process(&self, b: IBox, ub: f64) -> Processed<ParamWitness<N>> {
        let discard = Processed::discard(None);
        let pb = Self::params(&b);
        let (e, de) = self.e_de(&pb);
        // Clip D to the tube |d - e| <= ub around e(P).
        let mut dd: IVec3 = [b.0[N], b.0[N + 1], b.0[N + 2]];
        let u2 = pt(ub).sqr();
        for l in 0..3 {
            let mut s = u2;
            for k in 0..3 {
                if k != l {
                    s -= pt((dd[k] - e[k]).mig()).sqr();
                }
            }
            if s.sup() < 0.0 {
                return discard;
            }
            let a = pt(s.sup()).sqrt().sup();
            dd[l] = dd[l].intersection(iv((e[l] - pt(a)).inf(), (e[l] + pt(a)).sup()));
            if dd[l].is_empty() {
                return discard;
            }
        }
        let m = [dd[0].mid(), dd[1].mid(), dd[2].mid()];
        let r: [f64; 3] = std::array::from_fn(|l| {
            (pt(m[l]) - pt(dd[l].inf()))
                .sup()
                .max((pt(dd[l].sup()) - pt(m[l])).sup())
        });
        let s = self.f.expand(m, r);
        // (a) no zero of p in D.
        if !s.range().contains(0.0) {
            return discard;
        }
        // (b) Fritz-John in d: (d - e(q)) x grad p(d) = 0 at every minimiser.
        let v: IVec3 = std::array::from_fn(|l| dd[l] - e[l]);
        let g = s.grad_range();
        if cross3(&v, &g).iter().any(|c| !c.contains(0.0)) {
            return discard;
        }
        // (c) stationarity in each parameter k at a minimiser with q_k strictly inside its
        // range (the box constraints are separate): (d - e(q)) . c_k(q) = 0.
        for k in 0..N {
            let interior = pb[k].inf() > self.ranges[k].0 && pb[k].sup() < self.ranges[k].1;
            if interior && !dot3(&v, &de[k]).contains(0.0) {
                return discard;
            }
        }
        // Widths in metres: a parameter's width times the speed of c along it.
        let wp: [f64; N] = std::array::from_fn(|k| {
            pb[k].wid()
                * de[k]
                    .iter()
                    .map(|x| x.mag())
                    .fold(0.0, f64::max)
                    .max(1e-300)
        });
        let (kp, wt) = (0..N)
            .map(|k| (k, wp[k]))
            .fold((0, 0.0), |a, x| if x.1 > a.1 { x } else { a });
        let wd = dd.iter().map(|x| x.wid()).fold(0.0, f64::max);
        let w = wt.max(wd);
        let mut parts: Vec<Interval> = pb.to_vec();
        parts.extend_from_slice(&dd);
        let nb = IBox(parts);
        let found = if w < 1e-2 {
            self.certify_guess(pb.map(|x| x.mid()), m, (0.05 * w).max(self.final_width))
        } else {
            None
        };
        if w <= self.final_width {
            return Processed::last(nb, true, found);
        }
        let (l, rr) = if wt >= wd {
            nb.bisect(kp)
        } else {
            let k = (0..3)
                .max_by(|&a, &b| dd[a].wid().total_cmp(&dd[b].wid()))
                .unwrap_or(0);
            nb.bisect(N + k)
        };
        Processed::boxes(vec![l, rr], found)
    }
}
