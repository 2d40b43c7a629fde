//! The floating-point guidance of the distance problem (it proposes, never concludes): the
//! nearest zero of the condition from sampled points of the carrier along rays, polished by
//! Newton on the Lagrange system in `(d, p, l)`. Every guess is then certified by
//! `witness` (a proven sign change within a proven distance) or dropped.
//! May depend on: `interval`, `solve`, `criteria`.

use super::problem::{dotf, norm, sub, Carrier, ParamWitness, ZeroDistance};
use crate::criteria::reach::CondField;
use crate::interval::{float_inverse, pt};
use crate::solve::roots::first_sign_change;
use crate::solve::Field3;

impl<'a, C: Carrier<N>, const N: usize> ZeroDistance<'a, C, N> {
    /// Floating-point `e(p)`, its first and second partial derivatives (guidance only; the
    /// second by differences of the first).
    #[allow(clippy::type_complexity)]
    pub(super) fn e_f64(&self, p: [f64; N]) -> ([f64; 3], [[f64; 3]; N], [[[f64; 3]; N]; N]) {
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

    /// The first root of `p` along the ray `q + s u`, `0 < s <= rmax` (floating point).
    pub(super) fn first_root_along(
        &self,
        q: [f64; 3],
        u: [f64; 3],
        rmax: f64,
        nsamp: usize,
    ) -> Option<f64> {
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
        // 30 halvings: within 1e-9 of the step; Newton polishes the rest.
        first_sign_change(ev, rmax, nsamp, 30)
    }

    /// Newton on the Lagrange system of `min |d - e(q)|^2 / 2` s.t. `p(d) = 0`:
    /// `d - e(q) - l grad p(d) = 0`, `(d - e(q)) . e_k(q) = 0` for each parameter `k` inside
    /// its range, `p(d) = 0` (a parameter that reaches an end of its range is fixed there
    /// and its equation dropped). Floating point, guidance only.
    pub(super) fn polish(&self, q_start: [f64; N], d_start: [f64; 3]) -> ([f64; N], [f64; 3]) {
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
    pub(super) fn initial_witness(&self, rmax: f64, tol: f64) -> Option<(f64, ParamWitness<N>)> {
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
}

/// Node `j` of the grid of `n` equal steps on `[a, b]` (`j` in `0..=n`): `b` exactly at
/// `j = n`.
pub(in crate::criteria) fn grid_node(a: f64, b: f64, j: usize, n: usize) -> f64 {
    if j == n {
        b
    } else {
        a + (b - a) * j as f64 / n as f64
    }
}

/// `n` equally spaced points per parameter (one for a range of a single value), the ends
/// included.
pub(in crate::criteria) fn grid_points<const N: usize>(
    ranges: &[(f64, f64); N],
    n: usize,
) -> Vec<[f64; N]> {
    let axis = |k: usize| -> Vec<f64> {
        let (lo, hi) = ranges[k];
        if lo == hi {
            return vec![lo];
        }
        (0..n).map(|i| grid_node(lo, hi, i, n - 1)).collect()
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
