//! The direct enclosure on the real 42-parameter model (issue 12): a parametric Krawczyk
//! test in parallelotope form, with no a-priori ball.
//!
//! Over a parameter box `P` with centre `p~` and the float solution `z~ = (x~, mu~)` there:
//!
//! 1. **Pose.** `S = -J_x^{-1} J_p` at `(x~, p~)` (floats, 6 x 43) and `c(p) = x~ + S (p -
//!    p~)`. For every `p` in `P`, the Krawczyk operator of `f(., p)` on the box `c(p) + E`
//!    centred at `c(p)` is `c(p) - Y f(c(p), p) + (I - Y J_x(c(p) + E, p)) E`. The mean-value
//!    theorem on `g(p) = f(c(p), p)` along the segment from `p~` (where `c` stays in the
//!    interval hull `X_c = x~ + S (P - p~)`) gives `Y f(c(p), p) ∈ F = Y f(x~, p~) + [Y
//!    (J_x(X_c, P) S + J_p(X_c, P))] (P - p~)`, whose coefficient matrix is zero at the centre
//!    (first-order tight). So `-F + (I - Y J_x(X_c + E, P)) E ⊂ int E` proves, for each `p`,
//!    exactly one FK solution `x(p)` in `c(p) + E`: every model of `P` has a real pose, in
//!    `x~ + S (P - p~) + E`.
//! 2. **Tensions.** With `e = x(p) - c(p) ∈ E` as 6 more parameters, the same form on the
//!    statics rows: `mu(p) ∈ mu~ + S_mu (p - p~) + S_e e + E_mu`, `S_mu = -G_mu^{-1} (G_x S +
//!    G_p)`, `S_e = -G_mu^{-1} G_x` (floats), `E_mu` verified by the Krawczyk test of the
//!    statics (linear in `mu`) at each `(p, e)`.
//! 3. **Bounds.** `tau_j = mu_j (rho_j + eps_j)` is affine in `p` up to the remainders: its
//!    linear part is bounded exactly over `P` (the sum of `|coefficient| * radius`).
//!
//! Floats (the centre, `S`, the preconditioners) only guide; every inclusion is interval
//! arithmetic.

use super::model::*;
use crate::interval::{float_inverse, pt, Interval};
use crate::solve::param_krawczyk::inflate;

/// The proven enclosure of one parameter box (see the module documentation).
#[derive(Clone)]
pub(super) struct Direct {
    /// Float solution at the centre.
    pub(super) zt: [f64; NZ],
    /// Hull of the real poses `x(p)` over the box (offsets `dc, delta`).
    pub(super) x: [Interval; 6],
    /// Remainder of the pose: `x(p) - x~ - S (p - p~) ∈ ex`.
    pub(super) ex: [Interval; 6],
    /// Hull of `mu`.
    pub(super) mu: [Interval; 6],
    /// Proven enclosure of each tension over the box, N.
    pub(super) tau: [Interval; 6],
    /// Float `d tau_j / d p_k` at the centre (guides the bisection and the witnesses).
    pub(super) dtau: Vec<[f64; NP]>,
    /// Float `d x / d p` at the centre.
    pub(super) sx: Vec<[f64; NP]>,
    /// Width of each tension's enclosure beyond its linear part (the remainders), N.
    pub(super) excess: [f64; 6],
}

/// `sum_k s_k d_k` over the active parameters.
fn lin(s: &[f64; NP], d: &[Interval; NP], active: &[usize]) -> Interval {
    active
        .iter()
        .fold(pt(0.0), |acc, &k| acc + pt(s[k]) * d[k])
}

/// The float 6x6 block of `m` at rows `r..`, columns `c..`.
fn block_mid(m: &[[Interval; NZ]; NZ], r: usize, c: usize) -> Vec<Vec<f64>> {
    (0..6)
        .map(|i| (0..6).map(|j| m[r + i][c + j].mid()).collect())
        .collect()
}

/// `Y M` for a float `Y` (6x6) and the 6x6 interval block of `m` at rows `r..`, columns `c..`.
fn y_block(y: &[Vec<f64>], m: &[[Interval; NZ]; NZ], r: usize, c: usize) -> [[Interval; 6]; 6] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| (0..6).fold(pt(0.0), |s, l| s + pt(y[i][l]) * m[r + l][c + j]))
    })
}

impl<'a> Model<'a> {
    /// The direct enclosure over the real parameter box `p` from the float guess (see the
    /// module documentation); `None` when Newton fails or a Krawczyk test does not pass.
    pub(super) fn direct(&self, p: &[Interval; NP], guess: &[f64; NZ]) -> Option<Direct> {
        debug_assert!(!self.relaxed);
        let pm = points(&mids(p));
        let zt = self.newton(&pm, guess)?;
        let zti = points(&zt);
        let g0 = self.geo(&zti, &pm).ok()?;
        let h0 = self.residual(&g0, &zti, &pm);
        let jz0 = self.jac_z(&g0, &zti, &pm);
        let jp0 = self.jac_p(&g0, &zti);
        let dp: [Interval; NP] = std::array::from_fn(|k| p[k] - pm[k]);
        let active: Vec<usize> = (0..NP).filter(|&k| p[k].wid() > 0.0).collect();

        // 1. the pose
        let y = float_inverse(&block_mid(&jz0, 0, 0))?;
        let sx: Vec<[f64; NP]> = (0..6)
            .map(|i| std::array::from_fn(|k| -(0..6).map(|l| y[i][l] * jp0[l][k].mid()).sum::<f64>()))
            .collect();
        let xc: [Interval; 6] = std::array::from_fn(|i| pt(zt[i]) + lin(&sx[i], &dp, &active));
        let mut zc = zti;
        zc[..6].copy_from_slice(&xc);
        let gc = self.geo(&zc, p).ok()?;
        let yjx = y_block(&y, &self.jac_z(&gc, &zc, p), 0, 0);
        let jpc = self.jac_p(&gc, &zc);
        let f: [Interval; 6] = std::array::from_fn(|i| {
            let mut s = (0..6).fold(pt(0.0), |s, l| s + pt(y[i][l]) * h0[l]);
            for &k in &active {
                let mut a = y_col(&y, i, &jpc, 0, k);
                for l in 0..6 {
                    if sx[l][k] != 0.0 {
                        a += yjx[i][l] * pt(sx[l][k]);
                    }
                }
                s += a * dp[k];
            }
            s
        });
        if std::env::var("UNC_DEBUG").is_ok() {
            eprintln!("xc {xc:?}\nf {f:?}");
            let g = self.geo(&zc, p).ok()?;
            let jz = self.jac_z(&g, &zc, p);
            for i in 0..6 {
                let n: f64 = (0..6).map(|j| i_minus_yj(&y, i, j, &jz, 0, 0).mag()).sum();
                eprintln!("gap row {i}: {n}");
            }
        }
        let ex = inflate(
            &[0.0; 6],
            &f,
            |e| {
                let mut z = zti;
                for i in 0..6 {
                    z[i] = xc[i] + e[i];
                }
                let g = self.geo(&z, p).ok()?;
                let jz = self.jac_z(&g, &z, p);
                Some(
                    (0..6)
                        .map(|i| (0..6).map(|j| i_minus_yj(&y, i, j, &jz, 0, 0)).collect())
                        .collect(),
                )
            },
            12,
        );
        let ex = match ex {
            Some(e) => e,
            None if std::env::var("UNC_DEBUG").is_ok() => vec![crate::interval::iv(-1e-3, 1e-3); 6],
            None => return None,
        };
        let ex: [Interval; 6] = std::array::from_fn(|i| ex[i]);
        let xh: [Interval; 6] = std::array::from_fn(|i| xc[i] + ex[i]);

        // 2. the tensions, with e = x(p) - c(p) in ex as 6 more parameters
        let y2 = float_inverse(&block_mid(&jz0, 6, 6))?;
        let se: [[f64; 6]; 6] = std::array::from_fn(|i| {
            std::array::from_fn(|l| -(0..6).map(|m| y2[i][m] * jz0[6 + m][l].mid()).sum::<f64>())
        });
        let smu: Vec<[f64; NP]> = (0..6)
            .map(|i| {
                std::array::from_fn(|k| {
                    (0..6).map(|l| se[i][l] * sx[l][k]).sum::<f64>()
                        - (0..6).map(|l| y2[i][l] * jp0[6 + l][k].mid()).sum::<f64>()
                })
            })
            .collect();
        let mc: [Interval; 6] = std::array::from_fn(|i| {
            (0..6).fold(pt(zt[6 + i]) + lin(&smu[i], &dp, &active), |s, l| {
                s + pt(se[i][l]) * ex[l]
            })
        });
        let mut zh = zti;
        zh[..6].copy_from_slice(&xh);
        zh[6..].copy_from_slice(&mc);
        let gh = self.geo(&zh, p).ok()?;
        let jzh = self.jac_z(&gh, &zh, p);
        let jph = self.jac_p(&gh, &zh);
        let ygx = y_block(&y2, &jzh, 6, 0);
        let ygm = y_block(&y2, &jzh, 6, 6);
        let f2: [Interval; 6] = std::array::from_fn(|i| {
            let mut s = (0..6).fold(pt(0.0), |s, l| s + pt(y2[i][l]) * h0[6 + l]);
            for &k in &active {
                let mut a = y_col(&y2, i, &jph, 6, k);
                for l in 0..6 {
                    if sx[l][k] != 0.0 {
                        a += ygx[i][l] * pt(sx[l][k]);
                    }
                    if smu[l][k] != 0.0 {
                        a += ygm[i][l] * pt(smu[l][k]);
                    }
                }
                s += a * dp[k];
            }
            for l in 0..6 {
                let a = (0..6).fold(ygx[i][l], |a, m| a + ygm[i][m] * pt(se[m][l]));
                s += a * ex[l];
            }
            s
        });
        if std::env::var("UNC_DEBUG").is_ok() {
            eprintln!("mc {mc:?}\nf2 {f2:?}");
        }
        let gap: Vec<Vec<Interval>> = (0..6)
            .map(|i| (0..6).map(|j| i_minus_yj(&y2, i, j, &jzh, 6, 6)).collect())
            .collect();
        let emu = inflate(&[0.0; 6], &f2, |_| Some(gap.clone()), 12)?;
        let mu: [Interval; 6] = std::array::from_fn(|i| mc[i] + emu[i]);

        // 3. the tensions tau_j = mu_j (rho_j + eps_j), mu_j = mu~_j + m_j, eps_j = eps~_j + d_j
        let rho = self.nominal_lengths(p).ok()?;
        let mut tau = [pt(0.0); 6];
        let mut dtau = vec![[0.0; NP]; 6];
        let mut excess = [0.0; 6];
        for j in 0..6 {
            let q = 7 * j + 6;
            // rho_j + eps~_j over the box (the path parameter's range included)
            let r = rho[j] + pm[q];
            let mu0 = pt(zt[6 + j]);
            let mut lin_part = pt(0.0);
            for &k in &active {
                let mut c = r * pt(smu[j][k]);
                if k == q {
                    c += mu0;
                }
                dtau[j][k] = c.mid();
                lin_part += c * dp[k];
            }
            let rest = (0..6).fold(emu[j], |s, l| s + pt(se[j][l]) * ex[l]);
            let m = mu[j] - mu0;
            tau[j] = mu0 * r + lin_part + r * rest + m * dp[q];
            tau[j] = tau[j].intersection(mu[j] * (rho[j] + p[q]));
            excess[j] = tau[j].wid() - (mu0 * r + lin_part).wid();
        }
        Some(Direct {
            zt,
            x: xh,
            ex,
            mu,
            tau,
            dtau,
            sx,
            excess,
        })
    }

    /// The nominal lengths `rho_j` over the path parameter's range of `p`.
    pub(super) fn nominal_lengths(&self, p: &[Interval; NP]) -> crate::error::Result<[Interval; 6]> {
        let (c0, _) = (self.nominal)(p[T])?;
        Ok(std::array::from_fn(|j| {
            let dn = sub(
                &add(&c0, &mat_vec(&self.r0, &crate::interval::pt3(self.attach[j]))),
                &crate::interval::pt3(self.anchors[j]),
            );
            crate::interval::norm3(&dn)
        }))
    }
}
