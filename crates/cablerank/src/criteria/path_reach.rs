//! Criterion 1 along a path (SPEC section 3, "Index on a path"): for a CC valid on the whole
//! path `c(t)`, `t in [t0, t1]`,
//!
//! `index(S, path) = min_t index(S, c(t)) = min_k dist(path, Z_k)`,
//!
//! certified, with where it is reached (an enclosure of the parameter and the condition) and
//! a witness. A CC not valid on the whole path gets its validity intervals instead.
//!
//! Method. Validity on the whole path comes from [`segments`]: one interval `[t0, t1]`,
//! i.e. every determinant of the CC has a constant proven sign along the path. For each
//! condition `k` (the polynomial `p_k` of [`cc_polynomials`] in `d = c - c0`), a best-first
//! branch and bound ([`minimize`]) over boxes `(T, D)` in `(t, d)` minimises `|d - e(t)|`,
//! `e(t) = c(t) - c0`, subject to `p_k(d) = 0`:
//! - lower bound: the smallest norm of the interval vector `D - e(T)`;
//! - a box is discarded when `D` lies outside the tube of radius `ub` around `e(T)`, when the
//!   Taylor form of `p_k` on `D` excludes 0, or when it has no Fritz-John point: every
//!   minimiser `(t*, d*)` has `(d* - e(t*)) x grad p_k(d*) = 0` (so the cross product over
//!   the box must contain 0), and, for `t*` strictly inside `(t0, t1)`,
//!   `(d* - e(t*)) . c'(t*) = 0` (tested only on boxes not touching `t0` or `t1`);
//! - upper bounds: floating point proposes `(t, d)` (the nearest zero from sampled points
//!   of the path along rays, polished by Newton on the Lagrange system in `(d, t, l)`; then
//!   at the centre of every small surviving box), and intervals prove a sign change of
//!   `p_k` on a short segment near `d`; the distance from both ends of the segment to the
//!   enclosure of `c(t)` is bounded above with intervals, and so bounds the distance from
//!   `c(t)` to `Z_k` (the segment lies in the ball of that radius around `c(t)`, which is
//!   convex).
//!
//! The conditions are searched nearest first (by their floating-point guess), each capped
//! at the best certified upper bound of the index so far: the index needs each condition
//! only up to it (the cross-condition pruning), so the farther conditions get the one-sided
//! `r >= lo`. The argmin enclosure is the hull of the parameter ranges of every box left
//! open for the limiting condition and of the witness's parameter: it holds every `t` at
//! which the distance to that condition's zero set reaches its minimum, whenever that
//! minimum is below the (rounded-up) upper bound `hi` (a box is dropped only when it holds
//! no Fritz-John point, or none with objective below the incumbent).
//!
//! With tension limits (SPEC section 1) the conditions are those of the pose case
//! ([`super::reach`]): a minimum other than 0 and a maximum are the zero sets of
//! `rho_i det M_S^(i) - limit det M_S` (a [`crate::solve::NormWeighted`] field instead of a
//! polynomial; its floating-point guesses along rays are sampled, not interpolated), searched
//! by the same branch and bound; validity on the whole path comes from [`segments`] with the
//! limits. Without limits the fields are the polynomials and every result is unchanged.
//!
//! May depend on: `error`, `interval`, `solve`, `robot`, `statics`, `criteria`, `path`.

use super::reach::{condition_fields, CondField};
use super::segments::{segments, SegmentOptions, Segments, ValidInterval};
use super::Enclosure;
use crate::error::Result;
use crate::interval::{cross3, dot3, float_inverse, iv, pt, sign, IBox, IVec3, Interval};
use crate::path::Path;
use crate::robot::Robot;
use crate::solve::{
    minimize, Field3, LocalForm, MinOptions, MinProblem, Processed, RunStatus, Step,
};
use crate::statics::{cc_polynomials, check_cc, Condition, Rotation};

/// Options of [`path_reach`] and [`path_rank`].
#[derive(Debug, Clone, Copy)]
pub struct PathReachOptions {
    /// Absolute width of the index enclosure, m (default 1e-9).
    pub tol: f64,
    /// Search radius around the path, m; `None` for the SPEC default (diagonal of the
    /// anchors' box).
    pub max_radius: Option<f64>,
    /// Box budget per condition.
    pub max_boxes: usize,
    /// Options of the validity intervals.
    pub segments: SegmentOptions,
}

impl Default for PathReachOptions {
    fn default() -> Self {
        PathReachOptions {
            tol: 1e-9,
            max_radius: None,
            max_boxes: 400_000,
            segments: SegmentOptions::default(),
        }
    }
}

impl PathReachOptions {
    fn check(&self) -> Result<()> {
        super::reach::check_search(self.tol, self.max_radius, self.max_boxes)
    }
}

/// Certificate of an upper bound of a distance from the path: the determinant has proven
/// opposite signs at the two ends of the segment (world coordinates, m), so it vanishes on
/// it, and both ends (hence every point of the segment) are proven within `hi` of the path
/// point `c(t)`.
#[derive(Debug, Clone, PartialEq)]
pub struct PathWitness {
    /// The parameter of the path point (a double; `c(t)` is enclosed with intervals).
    pub t: f64,
    pub ends: [[f64; 3]; 2],
}

/// Where the minimum over the path is reached.
#[derive(Debug, Clone, PartialEq)]
pub struct Argmin {
    /// Enclosure of every parameter where the distance to the limiting condition's zero set
    /// reaches its minimum (when the minimum is below the rounded-up bound `hi`, which it is
    /// but in the degenerate case of equality).
    pub t_lo: f64,
    pub t_hi: f64,
    /// The condition giving the index's upper bound.
    pub condition: Condition,
    /// True when every other condition is proven farther (its lower bound above the index's
    /// upper bound), so the condition is certainly the one reaching the index.
    pub condition_certified: bool,
}

/// The distance from the path to one zero set.
#[derive(Debug, Clone)]
pub struct PathConditionReach {
    pub condition: Condition,
    /// `min_t dist(c(t), Z_k)`, enclosed; `hi = None` when only `>= lo` is proven (no zero
    /// below the search cap).
    pub distance: Enclosure,
    pub witness: Option<PathWitness>,
    /// Enclosure `(lo, hi)` of the parameters where the minimum is reached (when `hi` is
    /// known).
    pub argmin_t: Option<(f64, f64)>,
    /// Width <= tol, or the proven one-sided bound at the cap.
    pub certified: bool,
    pub reason: Option<String>,
    pub boxes: usize,
}

/// Criterion 1 along the path for one CC.
#[derive(Debug, Clone)]
pub struct CcPathReach {
    pub cables: Vec<usize>,
    /// Valid at every point of the path (one validity interval `[t0, t1]`).
    pub valid_on_whole_path: bool,
    /// The validity intervals (all of them; one covering the path when valid on the whole
    /// path).
    pub intervals: Vec<ValidInterval>,
    /// The index on the path (only when valid on the whole path).
    pub index: Option<Enclosure>,
    pub argmin: Option<Argmin>,
    pub witness: Option<PathWitness>,
    /// Tension conditions in the order of `cables`, then the singularity (empty when not
    /// valid on the whole path).
    pub conditions: Vec<PathConditionReach>,
    /// Valid on the whole path and the index enclosure within tol.
    pub certified: bool,
    pub reason: Option<String>,
    /// Some stretch of the path is left undecided for this CC (a budget ran out or a sign
    /// could not be proven): it may be valid there, even when `intervals` is empty.
    pub undecided: bool,
}

/// Every CC along a path ranked by criterion 1.
#[derive(Debug, Clone)]
pub struct PathRanking {
    pub range: (f64, f64),
    pub tol: f64,
    pub max_radius: f64,
    /// The CCs valid on the whole path by decreasing index, then those valid on part of it
    /// (lexicographic order), then those valid nowhere.
    pub configurations: Vec<CcPathReach>,
    /// True when consecutive CCs valid on the whole path have disjoint index enclosures.
    pub order_certified: bool,
    /// The validity intervals the ranking was built on.
    pub segments: Segments,
}

// ---------------------------------------------------------------------------------------
// The distance problem, for a path (one parameter) or a surface (two).

/// A set of positions `c(p)` parametrised over a box of `N` parameters (a path, `N = 1`, or
/// a surface, `N = 2`), with interval enclosures of `c` and of its partial derivatives.
pub(super) trait Carrier<const N: usize> {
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
pub(super) struct ParamWitness<const N: usize> {
    pub p: [f64; N],
    pub ends: [[f64; 3]; 2],
}

/// `min |d - e(p)|` over the parameter box and `p(d) = 0`, boxes `[P_1..P_N, D_x, D_y, D_z]`,
/// `e(p) = c(p) - c0`.
struct ZeroDistance<'a, C: Carrier<N>, const N: usize> {
    carrier: &'a C,
    ranges: [(f64, f64); N],
    c0: [f64; 3],
    /// The condition's field: a determinant, or a tension compared with its limit.
    f: CondField<'a>,
    final_width: f64,
}

fn norm(x: [f64; 3]) -> f64 {
    (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt()
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dotf(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

impl<'a, C: Carrier<N>, const N: usize> ZeroDistance<'a, C, N> {
    fn new(carrier: &'a C, c0: [f64; 3], f: CondField<'a>, final_width: f64) -> Self {
        ZeroDistance {
            carrier,
            ranges: carrier.ranges(),
            c0,
            f,
            final_width,
        }
    }

    /// `e(P) = c(P) - c0`.
    fn e(&self, p: &[Interval; N]) -> IVec3 {
        let c = self.carrier.value(p);
        std::array::from_fn(|l| c[l] - pt(self.c0[l]))
    }

    /// `e(P)` and the partial derivatives `c_k(P)`.
    fn e_de(&self, p: &[Interval; N]) -> (IVec3, [IVec3; N]) {
        let (c, dc) = self.carrier.jet(p);
        (std::array::from_fn(|l| c[l] - pt(self.c0[l])), dc)
    }

    fn in_range(&self, p: &[f64; N]) -> bool {
        (0..N).all(|k| self.ranges[k].0 <= p[k] && p[k] <= self.ranges[k].1)
    }

    /// Floating-point `e(p)`, its first and second partial derivatives (guidance only; the
    /// second by differences of the first).
    #[allow(clippy::type_complexity)]
    fn e_f64(&self, p: [f64; N]) -> ([f64; 3], [[f64; 3]; N], [[[f64; 3]; N]; N]) {
        let e = sub(self.carrier.point_f64(p), self.c0);
        let d1 = |q: [f64; N]| -> [[f64; 3]; N] {
            self.carrier.jet(&q.map(pt)).1.map(|v| v.map(|x| x.mid()))
        };
        let first = d1(p);
        let mut second = [[[0.0; 3]; N]; N];
        for j in 0..N {
            let (lo, hi) = self.ranges[j];
            let h = 1e-5 * (hi - lo).max(1e-3);
            let (mut a, mut b) = (p, p);
            a[j] = (p[j] - h).max(lo);
            b[j] = (p[j] + h).min(hi);
            if !(b[j] > a[j]) {
                continue;
            }
            let (da, db) = (d1(a), d1(b));
            for k in 0..N {
                second[k][j] = std::array::from_fn(|l| (db[k][l] - da[k][l]) / (b[j] - a[j]));
            }
        }
        (e, first, second)
    }

    /// Try to prove a sign change of `p` on a short segment through `d` along `dir`; the
    /// certified upper bound is the largest distance from an end to `c(q)`.
    fn sign_change_witness(
        &self,
        q: [f64; N],
        d: [f64; 3],
        dir: [f64; 3],
        scale: f64,
    ) -> Option<(f64, ParamWitness<N>)> {
        let n = norm(dir);
        if !(n > 0.0 && n.is_finite() && self.in_range(&q)) {
            return None;
        }
        let u = dir.map(|x| x / n);
        let et = self.e(&q.map(pt));
        let mut eps = scale;
        for _ in 0..24 {
            let a: [f64; 3] = std::array::from_fn(|l| self.c0[l] + d[l] - eps * u[l]);
            let b: [f64; 3] = std::array::from_fn(|l| self.c0[l] + d[l] + eps * u[l]);
            let da: IVec3 = std::array::from_fn(|l| pt(a[l]) - pt(self.c0[l]));
            let db: IVec3 = std::array::from_fn(|l| pt(b[l]) - pt(self.c0[l]));
            // Proof: p has proven opposite signs at the ends, so it vanishes on the segment
            // [a, b]; both ends are within `hi` of c(q) (enclosed by et + c0), so the whole
            // segment is (a ball is convex).
            if let (Some(sa), Some(sb)) = (sign(self.f.eval_box(&da)), sign(self.f.eval_box(&db))) {
                if sa != sb {
                    let dist = |x: &IVec3| {
                        let v: IVec3 = std::array::from_fn(|l| x[l] - et[l]);
                        (v[0].sqr() + v[1].sqr() + v[2].sqr()).sqrt().sup()
                    };
                    let hi = dist(&da).max(dist(&db));
                    return Some((hi, ParamWitness { p: q, ends: [a, b] }));
                }
            }
            eps *= 4.0;
        }
        None
    }

    /// Certify a floating-point guess `(q, d)`: one Newton step onto `p = 0` along the
    /// gradient, then a sign change across it.
    fn certify_guess(
        &self,
        q: [f64; N],
        d: [f64; 3],
        scale: f64,
    ) -> Option<(f64, ParamWitness<N>)> {
        let (v, g, _) = self.f.eval_float(d);
        let gg = dotf(g, g);
        if !(gg > 0.0) || !gg.is_finite() {
            return None;
        }
        let d1: [f64; 3] = std::array::from_fn(|l| d[l] - v * g[l] / gg);
        let s = scale.max(1e-14 * (1.0 + norm(d1)));
        self.sign_change_witness(q, d1, g, s)
            .or_else(|| self.sign_change_witness(q, d, g, s))
    }

    /// The first root of `p` along the ray `q + s u`, `0 < s <= rmax` (floating point).
    fn first_root_along(&self, q: [f64; 3], u: [f64; 3], rmax: f64, nsamp: usize) -> Option<f64> {
        let at = |s: f64| [q[0] + s * u[0], q[1] + s * u[1], q[2] + s * u[2]];
        let ev: Box<dyn Fn(f64) -> f64 + '_> = match &self.f {
            // A tension against its limit is not polynomial: evaluated as it is.
            CondField::Weighted(f) => Box::new(move |s: f64| f.eval_float(at(s)).0),
            CondField::Poly(f) => {
                // s -> p(q + s u) is a polynomial of degree <= deg: interpolate it at deg + 1
                // equally spaced nodes (Newton's divided differences), then scan and bisect
                // with the cheap univariate form.
                let deg = f.p.degree().max(1);
                let nodes: Vec<f64> = (0..=deg).map(|k| rmax * k as f64 / deg as f64).collect();
                let mut dd: Vec<f64> = nodes.iter().map(|&s| f.float_poly().eval(at(s))).collect();
                for k in 1..=deg {
                    for i in (k..=deg).rev() {
                        dd[i] = (dd[i] - dd[i - 1]) / (nodes[i] - nodes[i - k]);
                    }
                }
                Box::new(move |s: f64| {
                    (0..deg)
                        .rev()
                        .fold(dd[deg], |acc, i| acc * (s - nodes[i]) + dd[i])
                })
            }
        };
        let mut s0 = 0.0;
        let mut f0 = ev(0.0);
        for j in 1..=nsamp {
            let s1 = rmax * j as f64 / nsamp as f64;
            let f1 = ev(s1);
            if f0 == 0.0 || f0.signum() != f1.signum() {
                // 30 halvings: within 1e-9 of the step; Newton polishes the rest.
                let (mut lo, mut hi) = (s0, s1);
                for _ in 0..30 {
                    let mid = 0.5 * (lo + hi);
                    if ev(mid).signum() == f0.signum() {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                return Some(0.5 * (lo + hi));
            }
            s0 = s1;
            f0 = f1;
        }
        None
    }

    /// Newton on the Lagrange system of `min |d - e(q)|^2 / 2` s.t. `p(d) = 0`:
    /// `d - e(q) - l grad p(d) = 0`, `(d - e(q)) . e_k(q) = 0` for each parameter `k` inside
    /// its range, `p(d) = 0` (a parameter that reaches an end of its range is fixed there
    /// and its equation dropped). Floating point, guidance only.
    fn polish(&self, q_start: [f64; N], d_start: [f64; 3]) -> ([f64; N], [f64; 3]) {
        let (mut q, mut d) = (q_start, d_start);
        let (e, _, _) = self.e_f64(q);
        let g = self.f.eval_float(d).1;
        let gg = dotf(g, g);
        if !(gg > 0.0) {
            return (q, d);
        }
        let mut lam = dotf(sub(d, e), g) / gg;
        let mut free: Vec<usize> = (0..N)
            .filter(|&k| self.ranges[k].0 < self.ranges[k].1)
            .collect();
        for _ in 0..40 {
            let (e, e1, e2) = self.e_f64(q);
            let (v, g, h) = self.f.eval_float(d);
            let w = sub(d, e);
            let n = 4 + free.len();
            let mut f = vec![w[0] - lam * g[0], w[1] - lam * g[1], w[2] - lam * g[2], v];
            let mut j = vec![vec![0.0; n]; n];
            for r in 0..3 {
                for c in 0..3 {
                    j[r][c] = if r == c { 1.0 } else { 0.0 } - lam * h[r][c];
                }
                j[r][3] = -g[r];
                j[3][r] = g[r];
            }
            for (i, &k) in free.iter().enumerate() {
                f.push(dotf(w, e1[k]));
                for r in 0..3 {
                    j[r][4 + i] = -e1[k][r];
                    j[4 + i][r] = e1[k][r];
                }
                for (i2, &k2) in free.iter().enumerate() {
                    j[4 + i][4 + i2] = -dotf(e1[k2], e1[k]) + dotf(w, e2[k][k2]);
                }
            }
            let inv = match float_inverse(&j) {
                Some(i) => i,
                None => break,
            };
            let step: Vec<f64> = (0..n)
                .map(|r| (0..n).map(|c| inv[r][c] * f[c]).sum())
                .collect();
            let nd = [d[0] - step[0], d[1] - step[1], d[2] - step[2]];
            if !nd.iter().all(|x| x.is_finite()) {
                break;
            }
            d = nd;
            lam -= step[3];
            let mut left = None;
            for (i, &k) in free.iter().enumerate() {
                let nq = q[k] - step[4 + i];
                let (lo, hi) = self.ranges[k];
                if nq <= lo || nq >= hi || !nq.is_finite() {
                    q[k] = if nq.is_finite() {
                        nq.clamp(lo, hi)
                    } else {
                        q[k]
                    };
                    left = Some(k);
                } else {
                    q[k] = nq;
                }
            }
            if let Some(k) = left {
                free.retain(|&x| x != k);
                continue;
            }
            let small = norm([step[0], step[1], step[2]]) <= 1e-15 * (1.0 + norm(d))
                && free
                    .iter()
                    .enumerate()
                    .all(|(i, &k)| step[4 + i].abs() <= 1e-15 * (1.0 + q[k].abs()));
            if small {
                break;
            }
        }
        (q, d)
    }

    /// Floating-point guess of the nearest zero from sampled points of the carrier (9 along
    /// a path, a 5 x 5 grid on a surface), polished, and its certificate.
    fn initial_witness(&self, rmax: f64, tol: f64) -> Option<(f64, ParamWitness<N>)> {
        let per_dim = if N == 1 { 9 } else { 5 };
        let ndir = 32;
        let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
        let dirs: Vec<[f64; 3]> = (0..ndir)
            .map(|k| {
                let z = 1.0 - 2.0 * (k as f64 + 0.5) / ndir as f64;
                let rr = (1.0 - z * z).sqrt();
                let th = golden * k as f64;
                [rr * th.cos(), rr * th.sin(), z]
            })
            .collect();
        let mut cands: Vec<(f64, [f64; N], [f64; 3])> = Vec::new();
        for q in grid_points(&self.ranges, per_dim) {
            let base = sub(self.carrier.point_f64(q), self.c0);
            let mut best: Option<(f64, [f64; 3])> = None;
            for u in &dirs {
                if let Some(s) = self.first_root_along(base, *u, rmax, 32) {
                    if best.map(|b| s < b.0).unwrap_or(true) {
                        best = Some((
                            s,
                            [base[0] + s * u[0], base[1] + s * u[1], base[2] + s * u[2]],
                        ));
                    }
                }
            }
            if let Some((s, d)) = best {
                cands.push((s, q, d));
            }
        }
        cands.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut best: Option<(f64, ParamWitness<N>)> = None;
        for &(_, q, d) in cands.iter().take(3) {
            let (qp, dp) = self.polish(q, d);
            for (qq, dd) in [(qp, dp), (q, d)] {
                if let Some((h, w)) = self.certify_guess(qq, dd, tol * 0.05) {
                    if best.as_ref().map(|b| h < b.0).unwrap_or(true) {
                        best = Some((h, w));
                    }
                }
            }
        }
        best
    }

    fn params(b: &IBox) -> [Interval; N] {
        std::array::from_fn(|k| b.0[k])
    }
}

/// `n` equally spaced points per parameter (one for a range of a single value), the ends
/// included.
pub(super) fn grid_points<const N: usize>(ranges: &[(f64, f64); N], n: usize) -> Vec<[f64; N]> {
    let axis = |k: usize| -> Vec<f64> {
        let (lo, hi) = ranges[k];
        if lo == hi {
            return vec![lo];
        }
        (0..n)
            .map(|i| {
                if i + 1 == n {
                    hi
                } else {
                    lo + (hi - lo) * i as f64 / (n - 1) as f64
                }
            })
            .collect()
    };
    let axes: Vec<Vec<f64>> = (0..N).map(axis).collect();
    let mut out = vec![[0.0; N]];
    for (k, ax) in axes.iter().enumerate() {
        out = out
            .iter()
            .flat_map(|p| {
                ax.iter().map(move |&x| {
                    let mut q = *p;
                    q[k] = x;
                    q
                })
            })
            .collect();
    }
    out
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
        let discard = Processed {
            step: Step::Discard,
            found: None,
        };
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
            return Processed {
                step: Step::Final {
                    boxes: nb,
                    decided: true,
                },
                found,
            };
        }
        let (l, rr) = if wt >= wd {
            nb.bisect(kp)
        } else {
            let k = (0..3)
                .max_by(|&a, &b| dd[a].wid().total_cmp(&dd[b].wid()))
                .unwrap_or(0);
            nb.bisect(N + k)
        };
        Processed {
            step: Step::Boxes(vec![l, rr]),
            found,
        }
    }
}

/// The distance from a carrier to one zero set.
#[derive(Debug, Clone)]
pub(super) struct ParamConditionReach<const N: usize> {
    pub condition: Condition,
    pub distance: Enclosure,
    pub witness: Option<ParamWitness<N>>,
    /// Enclosure of the parameters where the minimum is reached (when `hi` is known).
    pub argmin: Option<[(f64, f64); N]>,
    pub certified: bool,
    pub reason: Option<String>,
    pub boxes: usize,
}

/// Criterion 1 over a carrier for one CC (every determinant of it already proven of constant
/// sign on the carrier).
#[derive(Debug, Clone)]
pub(super) struct ParamReach<const N: usize> {
    /// Tension conditions in the order of the cables, then the singularity.
    pub conditions: Vec<ParamConditionReach<N>>,
    pub index: Enclosure,
    /// Enclosure of the parameters, the condition, and whether it is certainly the one.
    #[allow(clippy::type_complexity)]
    pub argmin: Option<([(f64, f64); N], Condition, bool)>,
    pub witness: Option<ParamWitness<N>>,
    pub certified: bool,
    pub reason: Option<String>,
}

/// Enclosure of the carrier's positions `c(box) - c0`, on `n` sub-intervals per parameter.
fn carrier_hull<C: Carrier<N>, const N: usize>(carrier: &C, c0: [f64; 3], n: usize) -> IVec3 {
    let ranges = carrier.ranges();
    let cuts = |k: usize| -> Vec<(f64, f64)> {
        let (t0, t1) = ranges[k];
        if t0 == t1 {
            return vec![(t0, t1)];
        }
        (0..n)
            .map(|i| {
                let a = if i == 0 {
                    t0
                } else {
                    t0 + (t1 - t0) * i as f64 / n as f64
                };
                let b = if i + 1 == n {
                    t1
                } else {
                    t0 + (t1 - t0) * (i + 1) as f64 / n as f64
                };
                (a, b)
            })
            .collect()
    };
    let mut cells: Vec<[Interval; N]> = vec![[pt(0.0); N]];
    for k in 0..N {
        let c = cuts(k);
        cells = cells
            .iter()
            .flat_map(|p| {
                c.iter().map(move |&(a, b)| {
                    let mut q = *p;
                    q[k] = iv(a, b);
                    q
                })
            })
            .collect();
    }
    let mut h = [Interval::EMPTY; 3];
    for cell in &cells {
        let c = carrier.value(cell);
        for l in 0..3 {
            h[l] = h[l].convex_hull(c[l] - pt(c0[l]));
        }
    }
    h
}

struct Outcome<const N: usize> {
    enc: Enclosure,
    witness: Option<ParamWitness<N>>,
    argmin: Option<[(f64, f64); N]>,
    certified: bool,
    reason: Option<String>,
    boxes: usize,
}

fn distance<C: Carrier<N>, const N: usize>(
    problem: &ZeroDistance<C, N>,
    hull: &IVec3,
    inc: Option<(f64, ParamWitness<N>)>,
    rmax: f64,
    cap: f64,
    tol: f64,
    max_boxes: usize,
) -> Outcome<N> {
    let ub = inc.as_ref().map(|w| w.0).unwrap_or(cap).min(cap);
    let mut parts: Vec<Interval> = problem.ranges.iter().map(|&(a, b)| iv(a, b)).collect();
    parts.extend((0..3).map(|l| hull[l] + iv(-ub, ub)));
    let res = minimize(
        problem,
        IBox(parts),
        inc,
        MinOptions {
            tol,
            cap,
            max_boxes,
        },
    );
    let (hi, witness) = match res.hi {
        Some((h, w)) => (Some(h), Some(w)),
        None => (None, None),
    };
    let enc = Enclosure {
        lo: res.lo.max(0.0),
        hi,
    };
    let certified = match hi {
        Some(h) => h - res.lo <= tol,
        None => res.lo >= cap,
    };
    // Every minimiser with objective below hi lies in an open box; one with objective hi
    // is the witness's own point.
    let argmin = witness.as_ref().map(|w| {
        std::array::from_fn(|k| match &res.open_hull {
            Some(b) => (b.0[k].inf().min(w.p[k]), b.0[k].sup().max(w.p[k])),
            None => (w.p[k], w.p[k]),
        })
    });
    let reason = if certified {
        if hi.is_none() && cap < rmax {
            Some(format!("not searched beyond {cap:.10} m, the index's certified upper bound: only r >= lo is proven"))
        } else {
            None
        }
    } else {
        Some(match res.status {
            RunStatus::BoxLimit => format!("box budget of {max_boxes} exhausted before reaching the tolerance"),
            RunStatus::Unresolved => "boxes around a degenerate point could not be decided at this precision".into(),
            RunStatus::Complete => "no certified zero found to close the enclosure (tangential zero without sign change?)".into(),
        })
    };
    Outcome {
        enc,
        witness,
        argmin,
        certified,
        reason,
        boxes: res.boxes,
    }
}

/// Criterion 1 over `carrier` for the CC `cables`, every determinant of which is proven of
/// constant sign on the carrier: one branch and bound per condition, nearest first (by the
/// floating-point guess), each capped at the index's best certified upper bound so far.
/// `c0` is the expansion point of the polynomials.
#[allow(clippy::too_many_arguments)]
pub(super) fn carrier_reach<C: Carrier<N>, const N: usize>(
    robot: &Robot,
    carrier: &C,
    rotation: &Rotation,
    c0: [f64; 3],
    cables: &[usize],
    rmax: f64,
    tol: f64,
    max_boxes: usize,
) -> ParamReach<N> {
    let polys = cc_polynomials(robot, rotation, c0, cables);
    let hull = carrier_hull(carrier, c0, if N == 1 { 64 } else { 12 });
    // The conditions of the pose case: each tension reaching its minimum (and its maximum,
    // when it has one), then the singularity.
    let items = condition_fields(robot, &polys);
    let final_width = tol * 0.05;
    type Prepared<'p, C, const N: usize> = (
        Condition,
        ZeroDistance<'p, C, N>,
        Option<(f64, ParamWitness<N>)>,
    );
    let prepared: Vec<Prepared<C, N>> = items
        .into_iter()
        .map(|it| {
            let pr = ZeroDistance::new(carrier, c0, it.field, final_width);
            let inc = pr.initial_witness(rmax, tol);
            (it.condition, pr, inc)
        })
        .collect();
    let mut order: Vec<usize> = (0..prepared.len()).collect();
    order.sort_by(|&a, &b| {
        let ha = prepared[a].2.as_ref().map(|w| w.0).unwrap_or(f64::INFINITY);
        let hb = prepared[b].2.as_ref().map(|w| w.0).unwrap_or(f64::INFINITY);
        ha.total_cmp(&hb)
    });
    let mut results: Vec<Option<ParamConditionReach<N>>> = vec![None; prepared.len()];
    let mut index_hi = rmax;
    for k in order {
        let (cond, pr, inc) = &prepared[k];
        let out = distance(
            pr,
            &hull,
            inc.clone(),
            rmax,
            index_hi.min(rmax),
            tol,
            max_boxes,
        );
        if let Some(h) = out.enc.hi {
            index_hi = index_hi.min(h);
        }
        results[k] = Some(ParamConditionReach {
            condition: *cond,
            distance: out.enc,
            witness: out.witness,
            argmin: out.argmin,
            certified: out.certified,
            reason: out.reason,
            boxes: out.boxes,
        });
    }
    let conditions: Vec<ParamConditionReach<N>> = results.into_iter().flatten().collect();
    let lo = conditions
        .iter()
        .map(|c| c.distance.lo)
        .fold(f64::INFINITY, f64::min);
    let mut best: Option<&ParamConditionReach<N>> = None;
    for c in &conditions {
        if let Some(h) = c.distance.hi {
            if best
                .and_then(|b| b.distance.hi)
                .map(|x| h < x)
                .unwrap_or(true)
            {
                best = Some(c);
            }
        }
    }
    let hi = best.and_then(|b| b.distance.hi);
    let argmin = best.and_then(|b| {
        let a = b.argmin?;
        let h = b.distance.hi?;
        let others_farther = conditions
            .iter()
            .filter(|c| c.condition != b.condition)
            .all(|c| c.distance.lo >= h);
        Some((a, b.condition, others_farther))
    });
    let witness = best.and_then(|b| b.witness.clone());
    let index = Enclosure {
        lo: lo.min(hi.unwrap_or(f64::INFINITY)),
        hi,
    };
    let certified = match hi {
        Some(h) => h - index.lo <= tol,
        None => index.lo >= rmax,
    };
    let reason = if certified {
        None
    } else {
        conditions
            .iter()
            .find(|c| !c.certified)
            .and_then(|c| c.reason.clone())
    };
    ParamReach {
        conditions,
        index,
        argmin,
        witness,
        certified,
        reason,
    }
}

/// Decreasing index (by lower bound, then upper bound); `None` (no index) ties.
pub(super) fn by_decreasing_index(
    a: Option<Enclosure>,
    b: Option<Enclosure>,
) -> std::cmp::Ordering {
    match (a, b) {
        (Some(x), Some(y)) => y.lo.total_cmp(&x.lo).then_with(|| {
            y.hi.unwrap_or(f64::INFINITY)
                .total_cmp(&x.hi.unwrap_or(f64::INFINITY))
        }),
        _ => std::cmp::Ordering::Equal,
    }
}

/// True when consecutive index enclosures (best first) are disjoint: the order is proven.
pub(super) fn order_certified(indices: &[Option<Enclosure>]) -> bool {
    indices.windows(2).all(|w| match (w[0], w[1]) {
        (Some(a), Some(b)) => b.hi.map(|h| h < a.lo).unwrap_or(false),
        _ => false,
    })
}

/// True when `intervals` is the single interval `[t0, t1]` with certified ends.
pub(super) fn covers_whole_path(intervals: &[ValidInterval], t0: f64, t1: f64) -> bool {
    intervals.len() == 1 && {
        let i = &intervals[0];
        i.start.lo == t0
            && i.start.hi == t0
            && i.end.lo == t1
            && i.end.hi == t1
            && i.start.certified
            && i.end.certified
    }
}

/// Criterion 1 along the path for one CC, given the validity intervals of every CC.
fn reach_known(
    robot: &Robot,
    path: &Path,
    rotation: &Rotation,
    seg: &Segments,
    cables: &[usize],
    rmax: f64,
    opt: &PathReachOptions,
) -> CcPathReach {
    let (t0, t1) = path.range();
    let found = seg.configurations.iter().find(|c| c.cables == cables);
    let intervals = found.map(|c| c.intervals.clone()).unwrap_or_default();
    let undecided = found.is_some_and(|c| !c.undecided.is_empty());
    if !covers_whole_path(&intervals, t0, t1) {
        let reason = match (intervals.is_empty(), undecided) {
            (true, false) => "not valid anywhere on the path",
            (false, false) => "not valid on the whole path: see its validity intervals",
            (true, true) => "undecided: no valid stretch is proven, but stretches of the path are left undecided (see its segments)",
            (false, true) => "not proven valid on the whole path: see its validity intervals and the stretches left undecided",
        };
        return CcPathReach {
            cables: cables.to_vec(),
            valid_on_whole_path: false,
            intervals,
            index: None,
            argmin: None,
            witness: None,
            conditions: vec![],
            certified: false,
            reason: Some(reason.into()),
            undecided,
        };
    }
    let r = carrier_reach::<Path, 1>(
        robot,
        path,
        rotation,
        seg.c0,
        cables,
        rmax,
        opt.tol,
        opt.max_boxes,
    );
    let witness = |w: ParamWitness<1>| PathWitness {
        t: w.p[0],
        ends: w.ends,
    };
    let conditions = r
        .conditions
        .into_iter()
        .map(|c| PathConditionReach {
            condition: c.condition,
            distance: c.distance,
            witness: c.witness.map(witness),
            argmin_t: c.argmin.map(|a| a[0]),
            certified: c.certified,
            reason: c.reason,
            boxes: c.boxes,
        })
        .collect();
    let argmin = r.argmin.map(|(a, condition, condition_certified)| Argmin {
        t_lo: a[0].0,
        t_hi: a[0].1,
        condition,
        condition_certified,
    });
    CcPathReach {
        cables: cables.to_vec(),
        valid_on_whole_path: true,
        intervals,
        index: Some(r.index),
        argmin,
        witness: r.witness.map(witness),
        conditions,
        certified: r.certified,
        reason: r.reason,
        undecided,
    }
}

fn check_rmax(robot: &Robot, opt: &PathReachOptions) -> Result<f64> {
    opt.check()?;
    Ok(opt.max_radius.unwrap_or_else(|| robot.default_max_radius()))
}

/// Criterion 1 along `path` for the CC `cables` (numbered from 1), at constant orientation
/// `rotation`. See the module documentation for the method and what is proven.
///
/// Errors: invalid options or cables; those of [`segments`] (a path leaving the frame, an
/// undefined expression, a path on which no CC is valid).
pub fn path_reach(
    robot: &Robot,
    path: &Path,
    rotation: &Rotation,
    cables: &[usize],
    opt: &PathReachOptions,
) -> Result<CcPathReach> {
    let rmax = check_rmax(robot, opt)?;
    let cables = check_cc(robot, cables, "--cc")?;
    let seg = segments(robot, path, rotation, &opt.segments)?;
    Ok(reach_known(robot, path, rotation, &seg, &cables, rmax, opt))
}

/// Criterion 1 along `path` for every CC: those valid on the whole path ranked by
/// decreasing index, then the others with their validity intervals.
pub fn path_rank(
    robot: &Robot,
    path: &Path,
    rotation: &Rotation,
    opt: &PathReachOptions,
) -> Result<PathRanking> {
    let rmax = check_rmax(robot, opt)?;
    let seg = segments(robot, path, rotation, &opt.segments)?;
    let mut all: Vec<CcPathReach> = seg
        .configurations
        .iter()
        .map(|c| reach_known(robot, path, rotation, &seg, &c.cables, rmax, opt))
        .collect();
    let key = |c: &CcPathReach| {
        (
            c.valid_on_whole_path,
            c.valid_on_whole_path || !c.intervals.is_empty(),
        )
    };
    all.sort_by(|a, b| {
        let (ka, kb) = (key(a), key(b));
        kb.cmp(&ka)
            .then_with(|| by_decreasing_index(a.index, b.index))
    });
    let whole: Vec<Option<Enclosure>> = all
        .iter()
        .filter(|c| c.valid_on_whole_path)
        .map(|c| c.index)
        .collect();
    let order_certified = order_certified(&whole);
    Ok(PathRanking {
        range: path.range(),
        tol: opt.tol,
        max_radius: rmax,
        configurations: all,
        order_certified,
        segments: seg,
    })
}
