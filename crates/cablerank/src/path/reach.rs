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
//! May depend on: `error`, `interval`, `solve`, `robot`, `statics`, `criteria`, `path`.

use super::{segments, Path, SegmentOptions, Segments, ValidInterval};
use crate::criteria::{cc_polynomials, Condition, Enclosure};
use crate::error::Result;
use crate::interval::{cross3, dot3, float_inverse, iv, pt, sign, IBox, IVec3, Interval};
use crate::robot::Robot;
use crate::solve::{minimize, FloatPoly, MinOptions, MinProblem, Poly3, Processed, RunStatus, Step, TaylorForm};
use crate::statics::{check_cc, Rotation};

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
        PathReachOptions { tol: 1e-9, max_radius: None, max_boxes: 400_000, segments: SegmentOptions::default() }
    }
}

impl PathReachOptions {
    fn check(&self) -> Result<()> {
        crate::criteria::reach::check_search(self.tol, self.max_radius, self.max_boxes)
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
// The distance problem.

/// `min |d - e(t)|` over `t in [t0, t1]` and `p(d) = 0`, boxes `[T, D_x, D_y, D_z]`.
struct PathZeroDistance<'a> {
    path: &'a Path,
    c0: [f64; 3],
    tf: TaylorForm,
    fp: FloatPoly,
    p: &'a Poly3,
    t0: f64,
    t1: f64,
    final_width: f64,
}

fn norm(x: [f64; 3]) -> f64 {
    (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt()
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

impl<'a> PathZeroDistance<'a> {
    /// `e(T) = c(T) - c0`.
    fn e(&self, t: Interval) -> IVec3 {
        let (c, _) = self.path.enclose_value(t);
        std::array::from_fn(|l| c[l] - pt(self.c0[l]))
    }

    /// `e(T)` and `c'(T)`.
    fn e_de(&self, t: Interval) -> (IVec3, IVec3) {
        let en = self.path.enclose(t);
        (std::array::from_fn(|l| en.c[l] - pt(self.c0[l])), en.dc)
    }

    /// Floating-point `e(t)`, `e'(t)`, `e''(t)` (guidance only).
    fn e_f64(&self, t: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
        let c = self.path.point_f64(t);
        let e = sub(c, self.c0);
        let d1 = self.path.enclose(pt(t)).dc.map(|x| x.mid());
        let h = 1e-5 * (self.t1 - self.t0).max(1e-3);
        let (a, b) = ((t - h).max(self.t0), (t + h).min(self.t1));
        let (da, db) = (self.path.enclose(pt(a)).dc.map(|x| x.mid()), self.path.enclose(pt(b)).dc.map(|x| x.mid()));
        let d2 = std::array::from_fn(|l| (db[l] - da[l]) / (b - a));
        (e, d1, d2)
    }

    /// Try to prove a sign change of `p` on a short segment through `d` along `dir`; the
    /// certified upper bound is the largest distance from an end to `c(t)`.
    fn sign_change_witness(&self, t: f64, d: [f64; 3], dir: [f64; 3], scale: f64) -> Option<(f64, PathWitness)> {
        let n = norm(dir);
        if !(n > 0.0 && n.is_finite() && self.t0 <= t && t <= self.t1) {
            return None;
        }
        let u = dir.map(|x| x / n);
        let et = self.e(pt(t));
        let mut eps = scale;
        for _ in 0..24 {
            let a: [f64; 3] = std::array::from_fn(|l| self.c0[l] + d[l] - eps * u[l]);
            let b: [f64; 3] = std::array::from_fn(|l| self.c0[l] + d[l] + eps * u[l]);
            let da: IVec3 = std::array::from_fn(|l| pt(a[l]) - pt(self.c0[l]));
            let db: IVec3 = std::array::from_fn(|l| pt(b[l]) - pt(self.c0[l]));
            // Proof: p has proven opposite signs at the ends, so it vanishes on the segment
            // [a, b]; both ends are within `hi` of c(t) (enclosed by et + c0), so the whole
            // segment is (a ball is convex).
            if let (Some(sa), Some(sb)) = (sign(self.p.eval_box(&da)), sign(self.p.eval_box(&db))) {
                if sa != sb {
                    let dist = |x: &IVec3| {
                        let v: IVec3 = std::array::from_fn(|l| x[l] - et[l]);
                        (v[0].sqr() + v[1].sqr() + v[2].sqr()).sqrt().sup()
                    };
                    let hi = dist(&da).max(dist(&db));
                    return Some((hi, PathWitness { t, ends: [a, b] }));
                }
            }
            eps *= 4.0;
        }
        None
    }

    /// Certify a floating-point guess `(t, d)`: one Newton step onto `p = 0` along the
    /// gradient, then a sign change across it.
    fn certify_guess(&self, t: f64, d: [f64; 3], scale: f64) -> Option<(f64, PathWitness)> {
        let (v, g, _) = self.fp.eval_all(d);
        let gg = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
        if !(gg > 0.0) || !gg.is_finite() {
            return None;
        }
        let d1: [f64; 3] = std::array::from_fn(|l| d[l] - v * g[l] / gg);
        let s = scale.max(1e-14 * (1.0 + norm(d1)));
        self.sign_change_witness(t, d1, g, s).or_else(|| self.sign_change_witness(t, d, g, s))
    }

    /// The first root of `p` along the ray `q + s u`, `0 < s <= rmax` (floating point).
    fn first_root_along(&self, q: [f64; 3], u: [f64; 3], rmax: f64, nsamp: usize) -> Option<f64> {
        // s -> p(q + s u) is a polynomial of degree <= deg: interpolate it at deg + 1 equally
        // spaced nodes (Newton's divided differences), then scan and bisect with the cheap
        // univariate form.
        let deg = self.p.degree().max(1);
        let nodes: Vec<f64> = (0..=deg).map(|k| rmax * k as f64 / deg as f64).collect();
        let mut dd: Vec<f64> = nodes.iter().map(|&s| self.fp.eval([q[0] + s * u[0], q[1] + s * u[1], q[2] + s * u[2]])).collect();
        for k in 1..=deg {
            for i in (k..=deg).rev() {
                dd[i] = (dd[i] - dd[i - 1]) / (nodes[i] - nodes[i - k]);
            }
        }
        let ev = |s: f64| (0..deg).rev().fold(dd[deg], |acc, i| acc * (s - nodes[i]) + dd[i]);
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

    /// Newton on the Lagrange system of `min |d - e(t)|^2 / 2` s.t. `p(d) = 0`:
    /// `d - e(t) - l grad p(d) = 0`, `(d - e(t)) . e'(t) = 0`, `p(d) = 0` (the second
    /// dropped, `t` fixed, when `t` reaches an end). Floating point, guidance only.
    fn polish(&self, t_start: f64, d_start: [f64; 3]) -> (f64, [f64; 3]) {
        let (mut t, mut d) = (t_start, d_start);
        let (e, _, _) = self.e_f64(t);
        let g = self.fp.eval_all(d).1;
        let gg = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
        if !(gg > 0.0) {
            return (t, d);
        }
        let w = sub(d, e);
        let mut lam = (w[0] * g[0] + w[1] * g[1] + w[2] * g[2]) / gg;
        let mut t_free = true;
        for _ in 0..40 {
            let (e, e1, e2) = self.e_f64(t);
            let (v, g, h) = self.fp.eval_all(d);
            let w = sub(d, e);
            let n = if t_free { 5 } else { 4 };
            let mut f = vec![w[0] - lam * g[0], w[1] - lam * g[1], w[2] - lam * g[2], v];
            let mut j = vec![vec![0.0; n]; n];
            for r in 0..3 {
                for c in 0..3 {
                    j[r][c] = if r == c { 1.0 } else { 0.0 } - lam * h[r][c];
                }
                j[r][3] = -g[r];
                j[3][r] = g[r];
            }
            if t_free {
                f.push(w[0] * e1[0] + w[1] * e1[1] + w[2] * e1[2]);
                for r in 0..3 {
                    j[r][4] = -e1[r];
                    j[4][r] = e1[r];
                }
                j[4][4] = -(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]) + w[0] * e2[0] + w[1] * e2[1] + w[2] * e2[2];
            }
            let inv = match float_inverse(&j) {
                Some(i) => i,
                None => break,
            };
            let step: Vec<f64> = (0..n).map(|r| (0..n).map(|c| inv[r][c] * f[c]).sum()).collect();
            let nd = [d[0] - step[0], d[1] - step[1], d[2] - step[2]];
            if !nd.iter().all(|x| x.is_finite()) {
                break;
            }
            d = nd;
            lam -= step[3];
            if t_free {
                let nt = t - step[4];
                if nt <= self.t0 || nt >= self.t1 || !nt.is_finite() {
                    t = nt.clamp(self.t0, self.t1);
                    t_free = false;
                    continue;
                }
                t = nt;
            }
            let small = norm([step[0], step[1], step[2]]) <= 1e-15 * (1.0 + norm(d)) && (!t_free || step[4].abs() <= 1e-15 * (1.0 + t.abs()));
            if small {
                break;
            }
        }
        (t, d)
    }

    /// Floating-point guess of the nearest zero from sampled points of the path, polished,
    /// and its certificate.
    fn initial_witness(&self, rmax: f64, tol: f64) -> Option<(f64, PathWitness)> {
        let nt = 9;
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
        let mut cands: Vec<(f64, f64, [f64; 3])> = Vec::new();
        for i in 0..nt {
            let t = self.t0 + (self.t1 - self.t0) * i as f64 / (nt - 1) as f64;
            let q = sub(self.path.point_f64(t), self.c0);
            let mut best: Option<(f64, [f64; 3])> = None;
            for u in &dirs {
                if let Some(s) = self.first_root_along(q, *u, rmax, 32) {
                    if best.map(|b| s < b.0).unwrap_or(true) {
                        best = Some((s, [q[0] + s * u[0], q[1] + s * u[1], q[2] + s * u[2]]));
                    }
                }
            }
            if let Some((s, d)) = best {
                cands.push((s, t, d));
            }
        }
        cands.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut best: Option<(f64, PathWitness)> = None;
        for &(_, t, d) in cands.iter().take(3) {
            let (tp, dp) = self.polish(t, d);
            for (tt, dd) in [(tp, dp), (t, d)] {
                if let Some((h, w)) = self.certify_guess(tt, dd, tol * 0.05) {
                    if best.as_ref().map(|b| h < b.0).unwrap_or(true) {
                        best = Some((h, w));
                    }
                }
            }
        }
        best
    }
}

impl<'a> MinProblem for PathZeroDistance<'a> {
    type Witness = PathWitness;

    fn lower_bound(&self, b: &IBox) -> f64 {
        let e = self.e(b.0[0]);
        // min over the box of |d - e(t)| >= |mig(D - e(T))|.
        let s = (0..3).fold(pt(0.0), |acc, l| acc + pt((b.0[l + 1] - e[l]).mig()).sqr());
        s.sqrt().inf()
    }

    fn process(&self, b: IBox, ub: f64) -> Processed<PathWitness> {
        let discard = Processed { step: Step::Discard, found: None };
        let tb = b.0[0];
        let (e, de) = self.e_de(tb);
        // Clip D to the tube |d - e| <= ub around e(T).
        let mut dd: IVec3 = [b.0[1], b.0[2], b.0[3]];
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
        let r: [f64; 3] = std::array::from_fn(|l| (pt(m[l]) - pt(dd[l].inf())).sup().max((pt(dd[l].sup()) - pt(m[l])).sup()));
        let s = self.tf.expand(m, r);
        // (a) no zero of p in D.
        if !s.range().contains(0.0) {
            return discard;
        }
        // (b) Fritz-John in d: (d - e(t)) x grad p(d) = 0 at every minimiser.
        let v: IVec3 = std::array::from_fn(|l| dd[l] - e[l]);
        let g = s.grad_range();
        if cross3(&v, &g).iter().any(|c| !c.contains(0.0)) {
            return discard;
        }
        // (c) stationarity in t at a minimiser strictly inside (t0, t1).
        let interior = tb.inf() > self.t0 && tb.sup() < self.t1;
        if interior && !dot3(&v, &de).contains(0.0) {
            return discard;
        }
        let speed = de.iter().map(|x| x.mag()).fold(0.0, f64::max);
        let wt = tb.wid() * speed.max(1e-300);
        let wd = dd.iter().map(|x| x.wid()).fold(0.0, f64::max);
        let w = wt.max(wd);
        let nb = IBox(vec![tb, dd[0], dd[1], dd[2]]);
        let found = if w < 1e-2 { self.certify_guess(tb.mid(), m, (0.05 * w).max(self.final_width)) } else { None };
        if w <= self.final_width {
            return Processed { step: Step::Final { boxes: nb, decided: true }, found };
        }
        let (l, rr) = if wt >= wd {
            nb.bisect(0)
        } else {
            let k = (0..3).max_by(|&a, &b| dd[a].wid().total_cmp(&dd[b].wid())).unwrap_or(0);
            nb.bisect(k + 1)
        };
        Processed { step: Step::Boxes(vec![l, rr]), found }
    }
}

struct Outcome {
    enc: Enclosure,
    witness: Option<PathWitness>,
    argmin_t: Option<(f64, f64)>,
    certified: bool,
    reason: Option<String>,
    boxes: usize,
}

/// Enclosure of the path's positions `c([t0, t1]) - c0`, on `n` sub-intervals.
fn path_hull(path: &Path, c0: [f64; 3], n: usize) -> IVec3 {
    let (t0, t1) = path.range();
    let mut h = [Interval::EMPTY; 3];
    for k in 0..n {
        let a = if k == 0 { t0 } else { t0 + (t1 - t0) * k as f64 / n as f64 };
        let b = if k + 1 == n { t1 } else { t0 + (t1 - t0) * (k + 1) as f64 / n as f64 };
        let (c, _) = path.enclose_value(iv(a, b));
        for l in 0..3 {
            h[l] = h[l].convex_hull(c[l] - pt(c0[l]));
        }
    }
    h
}

fn distance(problem: &PathZeroDistance, hull: &IVec3, inc: Option<(f64, PathWitness)>, rmax: f64, cap: f64, opt: &PathReachOptions) -> Outcome {
    let ub = inc.as_ref().map(|w| w.0).unwrap_or(cap).min(cap);
    let (t0, t1) = (problem.t0, problem.t1);
    let init = IBox(vec![iv(t0, t1), hull[0] + iv(-ub, ub), hull[1] + iv(-ub, ub), hull[2] + iv(-ub, ub)]);
    let res = minimize(problem, init, inc, MinOptions { tol: opt.tol, cap, max_boxes: opt.max_boxes });
    let (hi, witness) = match res.hi {
        Some((h, w)) => (Some(h), Some(w)),
        None => (None, None),
    };
    let enc = Enclosure { lo: res.lo.max(0.0), hi };
    let certified = match hi {
        Some(h) => h - res.lo <= opt.tol,
        None => res.lo >= cap,
    };
    // Every minimiser with objective below hi lies in an open box; one with objective hi
    // is the witness's own point.
    let argmin_t = witness.as_ref().map(|w| match &res.open_hull {
        Some(b) => (b.0[0].inf().min(w.t), b.0[0].sup().max(w.t)),
        None => (w.t, w.t),
    });
    let reason = if certified {
        if hi.is_none() && cap < rmax {
            Some(format!("not searched beyond {cap:.10} m, the index's certified upper bound: only r >= lo is proven"))
        } else {
            None
        }
    } else {
        Some(match res.status {
            RunStatus::BoxLimit => format!("box budget of {} exhausted before reaching the tolerance", opt.max_boxes),
            RunStatus::Unresolved => "boxes around a degenerate point could not be decided at this precision".into(),
            RunStatus::Complete => "no certified zero found to close the enclosure (tangential zero without sign change?)".into(),
        })
    };
    Outcome { enc, witness, argmin_t, certified, reason, boxes: res.boxes }
}

/// True when `intervals` is the single interval `[t0, t1]` with certified ends.
pub(super) fn covers_whole_path(intervals: &[ValidInterval], t0: f64, t1: f64) -> bool {
    intervals.len() == 1 && {
        let i = &intervals[0];
        i.start.lo == t0 && i.start.hi == t0 && i.end.lo == t1 && i.end.hi == t1 && i.start.certified && i.end.certified
    }
}

/// Criterion 1 along the path for one CC, given the validity intervals of every CC.
fn reach_known(robot: &Robot, path: &Path, rotation: &Rotation, seg: &Segments, cables: &[usize], rmax: f64, opt: &PathReachOptions) -> CcPathReach {
    let (t0, t1) = path.range();
    let intervals = seg.configurations.iter().find(|c| c.cables == cables).map(|c| c.intervals.clone()).unwrap_or_default();
    if !covers_whole_path(&intervals, t0, t1) {
        let reason = if intervals.is_empty() { "not valid anywhere on the path" } else { "not valid on the whole path: see its validity intervals" };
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
        };
    }
    let c0 = seg.c0;
    let polys = cc_polynomials(robot, rotation, c0, cables);
    let hull = path_hull(path, c0, 64);
    let items: Vec<(Condition, &Poly3)> = cables
        .iter()
        .zip(&polys.tension)
        .map(|(&c, p)| (Condition::Tension { cable: c }, p))
        .chain(std::iter::once((Condition::Singularity, &polys.singularity)))
        .collect();
    let final_width = opt.tol * 0.05;
    type Prepared<'p> = (Condition, PathZeroDistance<'p>, Option<(f64, PathWitness)>);
    let prepared: Vec<Prepared> = items
        .into_iter()
        .map(|(cond, p)| {
            let pr = PathZeroDistance { path, c0, tf: TaylorForm::new(p), fp: FloatPoly::new(p), p, t0, t1, final_width };
            let inc = pr.initial_witness(rmax, opt.tol);
            (cond, pr, inc)
        })
        .collect();
    let mut order: Vec<usize> = (0..prepared.len()).collect();
    order.sort_by(|&a, &b| {
        let ha = prepared[a].2.as_ref().map(|w| w.0).unwrap_or(f64::INFINITY);
        let hb = prepared[b].2.as_ref().map(|w| w.0).unwrap_or(f64::INFINITY);
        ha.total_cmp(&hb)
    });
    let mut results: Vec<Option<PathConditionReach>> = vec![None; prepared.len()];
    let mut index_hi = rmax;
    for k in order {
        let (cond, pr, inc) = &prepared[k];
        let out = distance(pr, &hull, inc.clone(), rmax, index_hi.min(rmax), opt);
        if let Some(h) = out.enc.hi {
            index_hi = index_hi.min(h);
        }
        results[k] = Some(PathConditionReach {
            condition: *cond,
            distance: out.enc,
            witness: out.witness,
            argmin_t: out.argmin_t,
            certified: out.certified,
            reason: out.reason,
            boxes: out.boxes,
        });
    }
    let conditions: Vec<PathConditionReach> = results.into_iter().flatten().collect();
    let lo = conditions.iter().map(|c| c.distance.lo).fold(f64::INFINITY, f64::min);
    let mut best: Option<&PathConditionReach> = None;
    for c in &conditions {
        if let Some(h) = c.distance.hi {
            if best.and_then(|b| b.distance.hi).map(|x| h < x).unwrap_or(true) {
                best = Some(c);
            }
        }
    }
    let hi = best.and_then(|b| b.distance.hi);
    let argmin = best.and_then(|b| {
        let (a, z) = b.argmin_t?;
        let h = b.distance.hi?;
        let others_farther = conditions.iter().filter(|c| c.condition != b.condition).all(|c| c.distance.lo >= h);
        Some(Argmin { t_lo: a, t_hi: z, condition: b.condition, condition_certified: others_farther })
    });
    let witness = best.and_then(|b| b.witness.clone());
    let index = Enclosure { lo: lo.min(hi.unwrap_or(f64::INFINITY)), hi };
    let certified = match hi {
        Some(h) => h - index.lo <= opt.tol,
        None => index.lo >= rmax,
    };
    let reason = if certified { None } else { conditions.iter().find(|c| !c.certified).and_then(|c| c.reason.clone()) };
    CcPathReach { cables: cables.to_vec(), valid_on_whole_path: true, intervals, index: Some(index), argmin, witness, conditions, certified, reason }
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
pub fn path_reach(robot: &Robot, path: &Path, rotation: &Rotation, cables: &[usize], opt: &PathReachOptions) -> Result<CcPathReach> {
    let rmax = check_rmax(robot, opt)?;
    let cables = check_cc(robot, cables, "--cc")?;
    let seg = segments(robot, path, rotation, &opt.segments)?;
    Ok(reach_known(robot, path, rotation, &seg, &cables, rmax, opt))
}

/// Criterion 1 along `path` for every CC: those valid on the whole path ranked by
/// decreasing index, then the others with their validity intervals.
pub fn path_rank(robot: &Robot, path: &Path, rotation: &Rotation, opt: &PathReachOptions) -> Result<PathRanking> {
    let rmax = check_rmax(robot, opt)?;
    let seg = segments(robot, path, rotation, &opt.segments)?;
    let mut all: Vec<CcPathReach> = seg.configurations.iter().map(|c| reach_known(robot, path, rotation, &seg, &c.cables, rmax, opt)).collect();
    let key = |c: &CcPathReach| (c.valid_on_whole_path, c.valid_on_whole_path || !c.intervals.is_empty());
    all.sort_by(|a, b| {
        let (ka, kb) = (key(a), key(b));
        kb.cmp(&ka).then_with(|| match (a.index, b.index) {
            (Some(x), Some(y)) => y.lo.total_cmp(&x.lo).then_with(|| y.hi.unwrap_or(f64::INFINITY).total_cmp(&x.hi.unwrap_or(f64::INFINITY))),
            _ => std::cmp::Ordering::Equal,
        })
    });
    let whole: Vec<&CcPathReach> = all.iter().filter(|c| c.valid_on_whole_path).collect();
    let order_certified = whole.windows(2).all(|w| match (w[0].index, w[1].index) {
        (Some(a), Some(b)) => b.hi.map(|h| h < a.lo).unwrap_or(false),
        _ => false,
    });
    Ok(PathRanking { range: path.range(), tol: opt.tol, max_radius: rmax, configurations: all, order_certified, segments: seg })
}
