//! Slabs of the effective length errors (issue 12, the margins): the sets on which the direct
//! method ([`Model::direct_in`]) is applied when the root box fails it.
//!
//! To first order the pose depends on the 42 parameters only through the six scalars `q_j =
//! g_j . p_j` (`g_j`: the float gradient of FK row `j` in cable `j`'s seven parameters `p_j`
//! at the root's centre; `J_p` is block diagonal), each a sum of comparable terms, so bisecting
//! one coordinate barely narrows the pose. A [`Slab`] is the set `{p in P : q_j(p) in Q_j for
//! every j}` (convex: a box cut by six pairs of half-spaces); bisecting `Q_j` halves the
//! pose's spread along `q_j`. Over a slab set the direct method
//!
//! - expands around a point `c` of the set (every segment from it stays in the set),
//! - encloses the pose offset `sigma(p) = S (p - c)` over the set ([`Slab::sigma`]): with `G'`
//!   the float `J_p` at `c`, `S (p - c) = -Y a + D (p - c)`, `a_l = G'_l . (p - c)_l = (q_l(p) -
//!   q_l(c)) + (G'_l - g_l) . (p - c)_l`, `D = S + Y G'` (an interval of rounding width),
//! - and bounds the linear part `c . (p - c)` of a tension over the set by weak duality:
//!   `c . u = (c - sum_l lambda_l g_l) . u + sum_l lambda_l g_l . u` with `g_l . u` in `Q_l -
//!   q_l(c)`, valid for every multiplier `lambda` (floats, chosen to narrow the bound).
//!
//! Floats (`g`, `c`, `lambda`) only guide; every inclusion is interval arithmetic.

use super::model::*;
use crate::interval::{iv, pt, Interval};

/// The set `{p in P : g_j . p_j in q_j}` of a box `P` (see the module documentation).
#[derive(Clone)]
pub(super) struct Slab {
    /// `g[j]`: the float gradient of FK row `j` in cable `j`'s parameters `7 j .. 7 j + 7`.
    pub(super) g: [[f64; 7]; 6],
    /// The ranges of `q_j`.
    pub(super) q: [Interval; 6],
}

impl Slab {
    /// `q_j` over the box `p` (interval evaluation).
    pub(super) fn q_over(&self, j: usize, p: &[Interval; NP]) -> Interval {
        (0..7).fold(pt(0.0), |s, k| s + pt(self.g[j][k]) * p[7 * j + k])
    }

    /// Is the point `at` (in the box) in the set?
    pub(super) fn contains(&self, at: &[f64; NP]) -> bool {
        let pa = points(at);
        (0..6).all(|j| self.q_over(j, &pa).subset(self.q[j]))
    }

    /// The slab narrowed to the box `p` (a part of the box it was made for).
    pub(super) fn within(&self, p: &[Interval; NP]) -> Slab {
        Slab {
            g: self.g,
            q: std::array::from_fn(|j| self.q[j].intersection(self.q_over(j, p))),
        }
    }

    /// A point of the set in the box `p`: per cable, the box's centre moved along the corner
    /// direction `sign(g_k) rad(p_k)` to `q_j = mid(Q_j)` (floats: its membership is checked
    /// where it matters, [`Slab::contains`]).
    pub(super) fn centre(&self, p: &[Interval; NP]) -> [f64; NP] {
        let mut c = mids(p);
        for j in 0..6 {
            let (g, q) = (&self.g[j], 7 * j);
            let reach: f64 = (0..7).map(|k| g[k].abs() * p[q + k].rad()).sum();
            let at: f64 = (0..7).map(|k| g[k] * c[q + k]).sum();
            if reach > 0.0 {
                let t = ((self.q[j].mid() - at) / reach).clamp(-1.0, 1.0);
                for k in 0..7 {
                    c[q + k] += t * g[k].signum() * p[q + k].rad();
                    c[q + k] = c[q + k].clamp(p[q + k].inf(), p[q + k].sup());
                }
            }
        }
        c
    }

    /// The halves of the set in `q_j` at its value at the point `c` of the set (they overlap
    /// in the enclosure of `q_j(c)`, so `c` lies in both).
    pub(super) fn halves(&self, j: usize, c: &[f64; NP]) -> (Slab, Slab) {
        let qc = self.q_over(j, &points(c));
        let (mut a, mut b) = (self.clone(), self.clone());
        a.q[j] = iv(self.q[j].inf(), qc.sup().min(self.q[j].sup()));
        b.q[j] = iv(qc.inf().max(self.q[j].inf()), self.q[j].sup());
        (a, b)
    }

    /// The ranges of `g_l . (p - c)_l` over the set (`dp = P - c`).
    fn offsets(&self, c: &[f64; NP], dp: &[Interval; NP]) -> [Interval; 6] {
        let pc = points(c);
        std::array::from_fn(|l| {
            let q = 7 * l;
            let lin = (0..7).fold(pt(0.0), |s, k| s + pt(self.g[l][k]) * dp[q + k]);
            (self.q[l] - self.q_over(l, &pc)).intersection(lin)
        })
    }

    /// The range of the pose offset `S (p - c)` over the set (see the module documentation):
    /// `y` the float inverse of `J_x`, `jp0` the `J_p` at `c`, `sx` the float `S`.
    pub(super) fn sigma(
        &self,
        c: &[f64; NP],
        y: &[Vec<f64>],
        jp0: &[[Interval; NP]],
        sx: &[[f64; NP]],
        dp: &[Interval; NP],
    ) -> [Interval; 6] {
        let off = self.offsets(c, dp);
        // a_l = G'_l . (p - c)_l over the set
        let a: [Interval; 6] = std::array::from_fn(|l| {
            let q = 7 * l;
            let drift = (0..7).fold(pt(0.0), |s, k| {
                s + (pt(jp0[l][q + k].mid()) - pt(self.g[l][k])) * dp[q + k]
            });
            let full = (0..7).fold(pt(0.0), |s, k| s + pt(jp0[l][q + k].mid()) * dp[q + k]);
            (off[l] + drift).intersection(full)
        });
        std::array::from_fn(|i| {
            let main = (0..6).fold(pt(0.0), |s, l| s - pt(y[i][l]) * a[l]);
            // D (p - c): S_ik + Y_il G'_lk, l the cable of k (the carrier's entries of J_p
            // are not in any a_l)
            (0..NP).fold(main, |s, k| {
                if dp[k] == pt(0.0) {
                    return s;
                }
                let d = if k < T {
                    let l = k / 7;
                    pt(sx[i][k]) + pt(y[i][l]) * pt(jp0[l][k].mid())
                } else {
                    pt(sx[i][k])
                };
                s + d * dp[k]
            })
        })
    }

    /// A bound of `sum_k coef_k (p - c)_k` over the set (`dp = P - c`, `coef` over the
    /// cables' 42 parameters) by weak duality, with one multiplier per cable: the weighted
    /// median that minimises the float width (floats guide, the bound holds for any); with
    /// each cable's share `|lambda_l| rad(g_l . u)` of its width.
    pub(super) fn linear(
        &self,
        c: &[f64; NP],
        coef: &[Interval],
        dp: &[Interval; NP],
    ) -> (Interval, [f64; 6]) {
        let off = self.offsets(c, dp);
        let mut s = pt(0.0);
        let mut share = [0.0; 6];
        for l in 0..6 {
            let q = 7 * l;
            // points t_k = coef_k / g_k with weights |g_k| rad_k, and 0 with weight rad(off)
            let mut pts: Vec<(f64, f64)> = (0..7)
                .filter(|&k| self.g[l][k] != 0.0)
                .map(|k| {
                    (
                        coef[q + k].mid() / self.g[l][k],
                        self.g[l][k].abs() * dp[q + k].mag(),
                    )
                })
                .collect();
            pts.push((0.0, off[l].rad()));
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            let half: f64 = pts.iter().map(|p| p.1).sum::<f64>() / 2.0;
            let mut acc = 0.0;
            let mut lambda = 0.0;
            for (t, w) in &pts {
                acc += w;
                if acc >= half {
                    lambda = *t;
                    break;
                }
            }
            let lam = if lambda.is_finite() { lambda } else { 0.0 };
            share[l] = lam.abs() * off[l].rad();
            s += pt(lam) * off[l];
            for k in 0..7 {
                s += (coef[q + k] - pt(lam) * pt(self.g[l][k])) * dp[q + k];
            }
        }
        (s, share)
    }
}

impl<'a> Model<'a> {
    /// The slab of the whole box `p` whose gradients are those at its centre (at a pose: the
    /// carrier's parameters fixed); `None` when Newton fails there.
    pub(super) fn root_slab(&self, p: &[Interval; NP]) -> Option<Slab> {
        let pm = points(&mids(p));
        let zt = self.newton(&pm, &[0.0; NZ])?;
        let zti = points(&zt);
        let g0 = self.geo(&zti, &pm).ok()?;
        let jp = self.jac_p(&g0, &zti);
        let g: [[f64; 7]; 6] =
            std::array::from_fn(|j| std::array::from_fn(|k| jp[j][7 * j + k].mid()));
        let s = Slab {
            g,
            q: [Interval::ENTIRE; 6],
        };
        Some(s.within(p))
    }

    /// The cable whose `q_j` moves the pose most relative to its spread over the set (the
    /// float `Y = J_x^{-1}` at the point `c`): the slab bisection of the first cover.
    pub(super) fn slab_split(&self, s: &Slab, c: &[f64; NP], zt: &[f64; NZ]) -> Option<usize> {
        let (pc, zti) = (points(c), points(zt));
        let g = self.geo(&zti, &pc).ok()?;
        let jz = self.jac_z(&g, &zti, &pc);
        let m: Vec<Vec<f64>> = (0..6)
            .map(|i| (0..6).map(|j| jz[i][j].mid()).collect())
            .collect();
        let y = crate::interval::float_inverse(&m)?;
        let w: Vec<f64> = (0..6).map(|l| s.q[l].rad()).collect();
        let spread: Vec<f64> = (0..6)
            .map(|i| (0..6).map(|l| (y[i][l] * w[l]).abs()).sum::<f64>() + 1e-300)
            .collect();
        (0..6).filter(|&l| w[l] > 0.0).max_by(|&a, &b| {
            let e = |l: usize| {
                (0..6)
                    .map(|i| (y[i][l] * w[l]).abs() * spread[i])
                    .sum::<f64>()
            };
            e(a).total_cmp(&e(b))
        })
    }
}
