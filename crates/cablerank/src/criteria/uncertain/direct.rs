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
//! On a slab (module `slab`: the box cut along the effective scalars `q_j`, when the whole box
//! fails) the same test runs over the set, centred at a point of it, with the range of `S (p -
//! p~)` over the set as its own variable in the second-order and gap forms (intersected with
//! the forms in `p`), and the tensions' linear parts bounded over the set by weak duality.
//!
//! 4. **Monotonicity.** Where a box of the paving misses its target, the monotonicity test
//!    (module `mono`) replaces its tension bounds and chooses its bisection.
//!
//! Floats (the centre, `S`, the preconditioners) only guide; every inclusion is interval
//! arithmetic.

use super::hessian::*;
use super::model::*;
use super::slab::Slab;
use crate::interval::{cross3, float_inverse, pt, Interval};
use crate::solve::param_krawczyk::inflate;

/// The proven enclosure of one parameter box (see the module documentation).
#[derive(Clone)]
pub(super) struct Direct {
    /// The centre `p~` of the expansions (the box's; on a slab a point of its set).
    pub(super) centre: [f64; NP],
    /// On a slab: the cable whose `q_l` moves the lowest tension bound most (its bisection).
    pub(super) slab_split: Option<usize>,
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
    /// Float `d x / d p` at the centre.
    pub(super) sx: Vec<[f64; NP]>,
    /// The tensions' form `mu(p) ∈ mu~ + S_mu (p - p~) + S_e e + emu`, `e = x(p) - c(p) ∈ ex`
    /// (for the monotonicity test, module `mono`).
    pub(super) smu: Vec<[f64; NP]>,
    pub(super) se: [[f64; 6]; 6],
    pub(super) emu: [Interval; 6],
    /// The parameter whose unproven derivative sign costs a tension bound most (module
    /// `mono`), if known.
    pub(super) split: Option<usize>,
}

/// `sum_k s_k d_k` over the active parameters.
fn lin(s: &[f64; NP], d: &[Interval; NP], active: &[usize]) -> Interval {
    active.iter().fold(pt(0.0), |acc, &k| acc + pt(s[k]) * d[k])
}

/// `S = -Y J_p` (floats): the pose's float sensitivity at the centre.
fn pose_sensitivity(y: &[Vec<f64>], jp0: &[[Interval; NP]]) -> Vec<[f64; NP]> {
    (0..6)
        .map(|i| std::array::from_fn(|k| -(0..6).map(|l| y[i][l] * jp0[l][k].mid()).sum::<f64>()))
        .collect()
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

/// The data of [`Model::gap_form`] besides the boxes.
struct GapForm<'f> {
    sx: &'f [[f64; NP]],
    y: &'f [Vec<f64>],
    jz0: &'f [[Interval; NZ]; NZ],
    dp: &'f [Interval; NP],
    active: &'f [usize],
    statics: bool,
    /// On a slab: the range of the pose offset `S u` over the set (module `slab`).
    sigma: Option<&'f [Interval; 6]>,
}

impl<'a> Model<'a> {
    /// The direct enclosure over the real parameter box `p` from the float guess (see the
    /// module documentation); `None` when Newton fails or a Krawczyk test does not pass.
    pub(super) fn direct(&self, p: &[Interval; NP], guess: &[f64; NZ]) -> Option<Direct> {
        self.direct_in(p, guess, None)
    }

    /// [`Model::direct`] over the models of the box `p` in the set of `slab` (module `slab`;
    /// at a pose), centred at a point of that set.
    pub(super) fn direct_in(
        &self,
        p: &[Interval; NP],
        guess: &[f64; NZ],
        slab: Option<&Slab>,
    ) -> Option<Direct> {
        assert!(
            !self.relaxed,
            "the direct method's Hessians are those of the real model"
        );
        let centre = slab.map_or_else(|| mids(p), |s| s.centre(p));
        // the expansions run along segments from the centre: it must lie in the set
        if slab.is_some_and(|s| !s.contains(&centre)) {
            return None;
        }
        let pm = points(&centre);
        let zt = self.newton(&pm, guess)?;
        let zti = points(&zt);
        let g0 = self.geo(&zti, &pm).ok()?;
        let h0 = self.residual(&g0, &zti, &pm);
        let jz0 = self.jac_z(&g0, &zti, &pm);
        let jp0 = self.jac_p(&g0, &zti);
        let dp: [Interval; NP] = std::array::from_fn(|k| p[k] - pm[k]);
        let active: Vec<usize> = (0..NP).filter(|&k| p[k].wid() > 0.0).collect();
        // The carrier's parameters (path, surface) enter by a mean-value term over the box,
        // the others by the second-order form (`local`).
        let carrier: Vec<usize> = CARRIER.into_iter().filter(|&k| p[k].wid() > 0.0).collect();
        let local: Vec<usize> = active
            .iter()
            .copied()
            .filter(|k| !carrier.contains(k))
            .collect();
        assert!(
            slab.is_none() || carrier.is_empty(),
            "slabs are for a pose (no carrier)"
        );

        // 1. the pose
        let y = float_inverse(&block_mid(&jz0, 0, 0))?;
        let sx = pose_sensitivity(&y, &jp0);
        // the range of the pose offset S (p - p~) over the set
        let mut sigma: [Interval; 6] = std::array::from_fn(|i| lin(&sx[i], &dp, &active));
        if let Some(s) = slab {
            let t = s.sigma(&centre, &y, &jp0, &sx, &dp);
            for i in 0..6 {
                sigma[i] = sigma[i].intersection(t[i]);
            }
        }
        let xc: [Interval; 6] = std::array::from_fn(|i| pt(zt[i]) + sigma[i]);
        let sig = slab.map(|_| &sigma);
        // Y grad g(0) (zero up to rounding) and the second-order term
        let yjx0 = y_block(&y, &jz0, 0, 0);
        let quad = self.fk_quadratic(p, &zt, &xc, &sx, &y, &dp, &local, sig)?;
        // The carrier's term: `g(u) - g(u_local, 0) = (d g / d t)(u_local, s) dt`, the
        // derivative `Y (J_x S_t + J_t)` enclosed over `(X_c, P)` (holds every point).
        let (yjxc, jpc) = if carrier.is_empty() {
            (yjx0, Vec::new())
        } else {
            let mut z = zti;
            z[..6].copy_from_slice(&xc);
            let g = self.geo(&z, p).ok()?;
            (
                y_block(&y, &self.jac_z(&g, &z, p), 0, 0),
                self.jac_p(&g, &z),
            )
        };
        let f: [Interval; 6] = std::array::from_fn(|i| {
            let mut s = (0..6).fold(pt(0.0), |s, l| s + pt(y[i][l]) * h0[l]);
            for &k in &active {
                let (jp, yjx) = if carrier.contains(&k) {
                    (&jpc, &yjxc)
                } else {
                    (&jp0, &yjx0)
                };
                let mut a = y_col(&y, i, jp, 0, k);
                for l in 0..6 {
                    if sx[l][k] != 0.0 {
                        a += yjx[i][l] * pt(sx[l][k]);
                    }
                }
                s += a * dp[k];
            }
            s + quad[i]
        });
        let ex = inflate(
            &[0.0; 6],
            &f,
            |e| {
                let gap = if carrier.is_empty() {
                    let f = GapForm {
                        sx: &sx,
                        y: &y,
                        jz0: &jz0,
                        dp: &dp,
                        active: &active,
                        statics: false,
                        sigma: sig,
                    };
                    self.fk_gap(p, &zt, &xc, e, &f)
                } else {
                    self.fk_gap_hull(p, &zti, &xc, e, &y).map(|(g, _, _)| g)
                };
                gap.map(|g| g.iter().map(|r| r.to_vec()).collect())
            },
            12,
        )?;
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
        // the centre of the tensions over (P, e), e in `e_box`
        // S_mu (p - p~) over the set (on a slab: also by its duality bound)
        let lin_mu: [Interval; 6] = std::array::from_fn(|i| {
            let l = lin(&smu[i], &dp, &active);
            slab.map_or(l, |s| {
                let coef: Vec<Interval> = smu[i][..T].iter().map(|&c| pt(c)).collect();
                l.intersection(s.linear(&centre, &coef, &dp).0)
            })
        });
        let centre_mu = |e_box: &[Interval; 6]| -> [Interval; 6] {
            std::array::from_fn(|i| {
                (0..6).fold(pt(zt[6 + i]) + lin_mu[i], |s, l| {
                    s + pt(se[i][l]) * e_box[l]
                })
            })
        };
        let mc = centre_mu(&ex);
        let mut zh = zti;
        zh[..6].copy_from_slice(&xh);
        zh[6..].copy_from_slice(&mc);
        // The Lagrange form of the statics runs along the segment from q = 0 to q = (u, e): the
        // Hessians need the boxes of its points, (x~ + S tu + te, mu~ + S_mu tu + S_e te) for t
        // in [0, 1], which hold when the box of `e` holds 0 (`ex` need not).
        let ex0: [Interval; 6] = std::array::from_fn(|i| ex[i].convex_hull(pt(0.0)));
        let mut zs = zti;
        for i in 0..6 {
            zs[i] = xc[i] + ex0[i];
        }
        zs[6..].copy_from_slice(&centre_mu(&ex0));
        let ygx0 = y_block(&y2, &jz0, 6, 0);
        let ygm0 = y_block(&y2, &jz0, 6, 6);
        let lift = slab.map(|_| (&sigma, &lin_mu));
        let quad2 = self.statics_quadratic(p, &zs, &sx, &smu, &se, &y2, &dp, &ex, &local, lift)?;
        let gh = self.geo(&zh, p).ok()?;
        let jzh = self.jac_z(&gh, &zh, p);
        // the carrier's term, as for the pose, over the box `zh` of every point
        let (ygxh, ygmh, jph) = if carrier.is_empty() {
            (ygx0, ygm0, Vec::new())
        } else {
            (
                y_block(&y2, &jzh, 6, 0),
                y_block(&y2, &jzh, 6, 6),
                self.jac_p(&gh, &zh),
            )
        };
        let f2: [Interval; 6] = std::array::from_fn(|i| {
            let mut s = (0..6).fold(pt(0.0), |s, l| s + pt(y2[i][l]) * h0[6 + l]);
            for &k in &active {
                let (jp, ygx, ygm) = if carrier.contains(&k) {
                    (&jph, &ygxh, &ygmh)
                } else {
                    (&jp0, &ygx0, &ygm0)
                };
                let mut a = y_col(&y2, i, jp, 6, k);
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
                let a = (0..6).fold(ygx0[i][l], |a, m| a + ygm0[i][m] * pt(se[m][l]));
                s += a * ex[l];
            }
            s + quad2[i]
        });
        let mut gap: [[Interval; 6]; 6] =
            std::array::from_fn(|i| std::array::from_fn(|j| i_minus_yj(&y2, i, j, &jzh, 6, 6)));
        if carrier.is_empty() {
            // G_mu over the points (c(p) + e, p), e in ex: by its first-order form too
            let gs = self.geo(&zs, p).ok()?;
            let f = GapForm {
                sx: &sx,
                y: &y2,
                jz0: &jz0,
                dp: &dp,
                active: &active,
                statics: true,
                sigma: sig,
            };
            self.gap_form(&mut gap, &gs, &zs, p, &ex, &f)?;
        }
        let gap: Vec<Vec<Interval>> = gap.iter().map(|r| r.to_vec()).collect();
        let emu = inflate(&[0.0; 6], &f2, |_| Some(gap.clone()), 12)?;
        let mu: [Interval; 6] = std::array::from_fn(|i| mc[i] + emu[i]);

        // 3. the tensions tau_j = mu_j (rho_j + eps_j), mu_j = mu~_j + m_j, eps_j = eps~_j + d_j
        // along a carrier, rho_j(t) - rho_j(t~) lies in rho_j'(T) dt (mean value)
        let rho = self.nominal_lengths(p).ok()?;
        let rho_c = self.nominal_lengths(&pm).ok()?;
        let drho = |k: usize, j: usize| -> Interval {
            if k == T {
                gh.drho[j]
            } else {
                gh.drhov[j]
            }
        };
        let mut tau = [pt(0.0); 6];
        let mut shares = [[0.0; 6]; 6];
        for j in 0..6 {
            let q = 7 * j + 6;
            // rho_j + eps~_j at the centre
            let r = rho_c[j] + pm[q];
            let mu0 = pt(zt[6 + j]);
            let mut lin_part = pt(0.0);
            let mut dlen = dp[q];
            let mut coef = [pt(0.0); NP];
            for &k in &active {
                let mut c = r * pt(smu[j][k]);
                if k == q {
                    c += mu0;
                }
                if carrier.contains(&k) {
                    c += mu0 * drho(k, j);
                    dlen += drho(k, j) * dp[k];
                }
                coef[k] = c;
                lin_part += c * dp[k];
            }
            if let Some(s) = slab {
                let (b, share) = s.linear(&centre, &coef[..T], &dp);
                lin_part = lin_part.intersection(b);
                shares[j] = share;
            }
            let rest = (0..6).fold(emu[j], |s, l| s + pt(se[j][l]) * ex[l]);
            let m = mu[j] - mu0;
            tau[j] = mu0 * r + lin_part + r * rest + m * dlen;
            tau[j] = tau[j].intersection(mu[j] * (rho[j] + p[q]));
        }
        // on a slab: the cable whose q_l moves the lowest tension most (its bisection)
        let low = (0..6).min_by(|&a, &b| tau[a].inf().total_cmp(&tau[b].inf()));
        let slab_split = slab.and(low).and_then(|j| {
            (0..6)
                .filter(|&l| shares[j][l] > 0.0)
                .max_by(|&a, &b| shares[j][a].total_cmp(&shares[j][b]))
        });
        Some(Direct {
            centre,
            slab_split,
            zt,
            x: xh,
            ex,
            mu,
            tau,
            sx,
            smu,
            se,
            emu: std::array::from_fn(|i| emu[i]),
            split: None,
        })
    }

    /// `I - Y J_x` by interval evaluation over the box of the points `(c(p) + e, p)` (`p` in
    /// the box `p`, `e` in `e`), with the enclosure `g` and the point `z` it is evaluated at.
    fn fk_gap_hull(
        &self,
        p: &[Interval; NP],
        zti: &[Interval; NZ],
        xc: &[Interval; 6],
        e: &[Interval],
        y: &[Vec<f64>],
    ) -> Option<([[Interval; 6]; 6], Geo, [Interval; NZ])> {
        let mut z = *zti;
        for i in 0..6 {
            z[i] = xc[i] + e[i].convex_hull(pt(0.0));
        }
        let g = self.geo(&z, p).ok()?;
        let jz = self.jac_z(&g, &z, p);
        let gap = std::array::from_fn(|i| std::array::from_fn(|j| i_minus_yj(y, i, j, &jz, 0, 0)));
        Some((gap, g, z))
    }

    /// `I - Y J_x` over the points `(c(p) + e, p)` for the pose Krawczyk test of
    /// [`Model::direct`] (at a pose: the carrier's parameters fixed): the interval evaluation
    /// over their box ([`Model::fk_gap_hull`]) intersected with the first-order form
    /// ([`Model::gap_form`]).
    fn fk_gap(
        &self,
        p: &[Interval; NP],
        zt: &[f64; NZ],
        xc: &[Interval; 6],
        e: &[Interval],
        f: &GapForm,
    ) -> Option<[[Interval; 6]; 6]> {
        let (mut gap, g, z) = self.fk_gap_hull(p, &points(zt), xc, e, f.y)?;
        self.gap_form(&mut gap, &g, &z, p, e, f)?;
        Some(gap)
    }

    /// Narrows `gap`, an enclosure of `I - Y J` (`J = J_x` of the FK rows, or `G_mu` of the
    /// statics rows with `f.statics`) over the points `(c(p) + e, p)` (`p` in the box `p`, `e`
    /// in `e`), by its first-order form around `(x~, p~)`. Each entry is a first derivative of
    /// one cable's FK row or statics term; along the segment (in the box `z` of `g`, which
    /// holds both ends) it moves by `H_j (w_j - w~_j)`, `H_j` the Hessian in the cable's 13
    /// local variables `w_j` ([`fk_hessian`], [`statics_hessians`]: `G_mu` does not depend on
    /// `mu`) enclosed over the box and `w_j - w~_j` the direct method's form in the box
    /// variables `(u, e)`: `S u + e` for the pose, `u` for the cable's own parameters. The
    /// coefficients of each box variable are combined with `Y` over the rows before they meet
    /// its range, so that the pose's and the parameters' effects cancel as on the set.
    fn gap_form(
        &self,
        gap: &mut [[Interval; 6]; 6],
        g: &Geo,
        z: &[Interval; NZ],
        p: &[Interval; NP],
        e: &[Interval],
        f: &GapForm,
    ) -> Option<()> {
        let d = [z[3], z[4], z[5]];
        let (_, ek) = rotation_offset(&d);
        let r0ek: [Mat3; 3] = std::array::from_fn(|m| mat_mul(&self.r0, &ek[m]));
        let e2 = rotation_second(&d);
        let (active, sx, y) = (f.active, f.sx, f.y);
        let na = active.len();
        // the form in (u, e), and on a slab (module `slab`) also in the lifted variables (u,
        // sigma, e), the pose offset w_pose = sigma + e with sigma's own range
        let lifts: &[bool] = if f.sigma.is_some() {
            &[false, true]
        } else {
            &[false]
        };
        let b = if f.statics { 6 } else { 0 };
        for &lift in lifts {
            let mut ranges: Vec<Interval> = active.iter().map(|&k| f.dp[k]).collect();
            if let (true, Some(s)) = (lift, f.sigma) {
                ranges.extend_from_slice(s);
            }
            let ne = ranges.len();
            ranges.extend(e.iter().map(|x| x.convex_hull(pt(0.0))));
            let n = ranges.len();
            // c[i][col] = sum over the rows r of Y_ir (H_r T)[col]
            let mut c = vec![vec![vec![pt(0.0); n]; 6]; 6];
            for j in 0..6 {
                let q = 7 * j;
                let bj = self.real_attachment(p, j);
                let der = Derivatives::new(g, j, &bj, &r0ek, &e2, &self.r0);
                // (row, column, the Hessian's row of that entry)
                let (h, hs);
                let entries: Vec<(usize, usize, &Vec<Interval>)> = if f.statics {
                    hs = statics_hessians(g, j, &der, pt(0.0));
                    (0..6).map(|r| (r, j, &hs[r][12])).collect()
                } else {
                    h = fk_hessian(g, j, &der);
                    (0..6).map(|a| (j, a, &h[a])).collect()
                };
                let t = |w: usize, v: usize| -> f64 {
                    match (w, v < na) {
                        (0..=5, true) if lift => 0.0,
                        (0..=5, true) => sx[w][active[v]],
                        (0..=5, false) if v < ne => f64::from(u8::from(v - na == w)),
                        (0..=5, false) => f64::from(u8::from(v - ne == w)),
                        (6..=11, true) => f64::from(u8::from(active[v] == q + w - 6)),
                        (12, true) => f64::from(u8::from(!f.statics && active[v] == q + 6)),
                        _ => 0.0,
                    }
                };
                for (row, col, hrow) in entries {
                    for v in 0..n {
                        let cv = (0..13).fold(pt(0.0), |s, w| {
                            let tw = t(w, v);
                            if tw == 0.0 || hrow[w] == pt(0.0) {
                                s
                            } else {
                                s + hrow[w] * pt(tw)
                            }
                        });
                        if cv != pt(0.0) {
                            for i in 0..6 {
                                c[i][col][v] += pt(y[i][row]) * cv;
                            }
                        }
                    }
                }
            }
            for i in 0..6 {
                for a in 0..6 {
                    let form = (0..n).fold(i_minus_yj(y, i, a, f.jz0, b, b), |s, v| {
                        s - c[i][a][v] * ranges[v]
                    });
                    gap[i][a] = gap[i][a].intersection(form);
                    if gap[i][a].is_empty() {
                        return None;
                    }
                }
            }
        }
        Some(())
    }

    /// The second-order term of `Y f(c(p), p)` over the box (see [`Model::direct`]): for
    /// each FK row `j`, `f_j` as a function of its 13 arguments `w_j = (x, alpha_j, beta_j,
    /// eps_j)`, affine in `u = p - p~` (`x = x~ + S u`), has the Lagrange form `g_j(u) = g_j(0) +
    /// grad g_j(0) u + w^T H_j(xi) w / 2` with its Hessian `H_j` enclosed over `(X_c, P)`
    /// ([`second_order`]). `active`: the parameters of the form (not the carrier's, whose
    /// term [`Model::direct`] adds by the mean-value theorem).
    #[allow(clippy::too_many_arguments)]
    fn fk_quadratic(
        &self,
        p: &[Interval; NP],
        zt: &[f64; NZ],
        xc: &[Interval; 6],
        sx: &[[f64; NP]],
        y: &[Vec<f64>],
        dp: &[Interval; NP],
        active: &[usize],
        sigma: Option<&[Interval; 6]>,
    ) -> Option<[Interval; 6]> {
        let mut z = points(zt);
        z[..6].copy_from_slice(xc);
        let g = self.geo(&z, p).ok()?;
        let d = [xc[3], xc[4], xc[5]];
        let (_, ek) = rotation_offset(&d);
        let r0ek: [Mat3; 3] = std::array::from_fn(|m| mat_mul(&self.r0, &ek[m]));
        let e2 = rotation_second(&d);
        let na = active.len();
        let mut ranges: Vec<Interval> = active.iter().map(|&k| dp[k]).collect();
        // on a slab (module `slab`) also the form in the lifted variables (u, sigma), the
        // pose offset sigma = S u with its own range: w_pose = sigma
        let lifted = sigma.is_some();
        if let Some(s) = sigma {
            ranges.extend_from_slice(s);
        }
        let mut terms = Vec::with_capacity(6);
        let mut terms_l = Vec::with_capacity(6);
        for j in 0..6 {
            let q = 7 * j;
            let b = self.real_attachment(p, j);
            let der = Derivatives::new(&g, j, &b, &r0ek, &e2, &self.r0);
            let h = fk_hessian(&g, j, &der);
            let row = |a: usize, lift: bool| -> Vec<f64> {
                let mut r: Vec<f64> = active
                    .iter()
                    .map(|&k| {
                        if a < 6 {
                            if lift {
                                0.0
                            } else {
                                sx[a][k]
                            }
                        } else if k == q + a - 6 {
                            1.0
                        } else {
                            0.0
                        }
                    })
                    .collect();
                if lift {
                    r.extend((0..6).map(|l| f64::from(u8::from(a == l))));
                }
                r
            };
            let hs: Vec<Vec<Vec<Interval>>> = (0..6)
                .map(|i| {
                    h.iter()
                        .map(|row| row.iter().map(|&x| pt(y[i][j]) * x).collect())
                        .collect()
                })
                .collect();
            if lifted {
                terms_l.push((hs.clone(), (0..13).map(|a| row(a, true)).collect()));
            }
            terms.push((hs, (0..13).map(|a| row(a, false)).collect()));
        }
        let mut out = second_order(&terms, &ranges[..na]);
        if lifted {
            let l = second_order(&terms_l, &ranges);
            for i in 0..6 {
                out[i] = out[i].intersection(l[i]);
            }
        }
        Some(out)
    }

    /// The second-order term of `Y2 g(c(q), q)` for the statics rows (see [`Model::direct`]):
    /// `q = (u, e)`, the pose `x~ + S u + e`, the centre of the tensions `mu~ + S_mu u + S_e
    /// e`; each cable's force and moment terms as functions of `(x, alpha_j, beta_j, mu_j)`,
    /// and the moment of the weight as a function of `delta`, with Hessians enclosed over
    /// `zh` (the points of the segments from `q = 0`: `X_c + hull(E, 0)` and the centre of the
    /// tensions over it) and `P` ([`second_order`]; `ex`: the range of `e`).
    #[allow(clippy::too_many_arguments)]
    fn statics_quadratic(
        &self,
        p: &[Interval; NP],
        zh: &[Interval; NZ],
        sx: &[[f64; NP]],
        smu: &[[f64; NP]],
        se: &[[f64; 6]; 6],
        y2: &[Vec<f64>],
        dp: &[Interval; NP],
        ex: &[Interval; 6],
        active: &[usize],
        lift: Option<(&[Interval; 6], &[Interval; 6])>,
    ) -> Option<[Interval; 6]> {
        let g = self.geo(zh, p).ok()?;
        let d = [zh[3], zh[4], zh[5]];
        let (_, ek) = rotation_offset(&d);
        let r0ek: [Mat3; 3] = std::array::from_fn(|m| mat_mul(&self.r0, &ek[m]));
        let e2 = rotation_second(&d);
        let na = active.len();
        // the form in (u, e), and on a slab (module `slab`) also in the lifted variables (u,
        // sigma, tau, e): the pose offset sigma = S u and that of the tensions' centre tau =
        // S_mu u, each with its own range (`lift`)
        let forms: &[bool] = if lift.is_some() {
            &[false, true]
        } else {
            &[false]
        };
        let mut out = [Interval::ENTIRE; 6];
        let hs: Vec<Vec<Vec<Vec<Interval>>>> = (0..6)
            .map(|j| {
                let b = self.real_attachment(p, j);
                let der = Derivatives::new(&g, j, &b, &r0ek, &e2, &self.r0);
                combine(y2, &statics_hessians(&g, j, &der, zh[6 + j]))
            })
            .collect();
        let hw = combine(y2, &self.weight_hessian(&e2));
        for &lifted in forms {
            let mut ranges: Vec<Interval> = active.iter().map(|&k| dp[k]).collect();
            if let (true, Some((sg, tu))) = (lifted, lift) {
                ranges.extend_from_slice(sg);
                ranges.extend_from_slice(tu);
            }
            let ne = ranges.len();
            ranges.extend_from_slice(ex);
            let n = ranges.len();
            let unit = |v: usize, at: usize| f64::from(u8::from(v == at));
            // coefficient of variable v in x_a, or in mu_j (a = 12)
            let pose_row = |a: usize| -> Vec<f64> {
                (0..n)
                    .map(|v| match (v < na, lifted) {
                        (true, false) => sx[a][active[v]],
                        (true, true) => 0.0,
                        (false, true) if v < ne => unit(v, na + a),
                        _ => unit(v, ne + a),
                    })
                    .collect()
            };
            let mut terms = Vec::with_capacity(7);
            for (j, h) in hs.iter().enumerate() {
                let q = 7 * j;
                let t: Vec<Vec<f64>> = (0..13)
                    .map(|a| match a {
                        0..=5 => pose_row(a),
                        6..=11 => (0..n)
                            .map(|v| f64::from(u8::from(v < na && active[v] == q + a - 6)))
                            .collect(),
                        _ => (0..n)
                            .map(|v| match (v < na, lifted) {
                                (true, false) => smu[j][active[v]],
                                (true, true) => 0.0,
                                (false, true) if v < ne => unit(v, na + 6 + j),
                                _ => se[j][v - ne],
                            })
                            .collect(),
                    })
                    .collect();
                terms.push((h.clone(), t));
            }
            let t: Vec<Vec<f64>> = (3..6).map(pose_row).collect();
            terms.push((hw.clone(), t));
            let f = second_order(&terms, &ranges);
            for i in 0..6 {
                out[i] = out[i].intersection(f[i]);
            }
        }
        Some(out)
    }

    /// The Hessians of the statics rows' weight term, the moment `-(R G) x F_g`, in `delta`
    /// (rows: force (3, zero), moment (3)), with `e2` from [`rotation_second`].
    pub(super) fn weight_hessian(&self, e2: &[[Mat3; 3]; 3]) -> Vec<Vec<Vec<Interval>>> {
        let fg = [pt(0.0), pt(0.0), self.fz];
        let gv = crate::interval::pt3(self.com);
        let mut h = vec![vec![vec![pt(0.0); 3]; 3]; 6];
        for m in 0..3 {
            for n in 0..3 {
                let w = cross3(&mat_vec(&mat_mul(&self.r0, &e2[m][n]), &gv), &fg);
                for k in 0..3 {
                    h[3 + k][m][n] = -w[k];
                }
            }
        }
        h
    }

    /// The real attachment `B_j + beta_j` over the box.
    pub(super) fn real_attachment(&self, p: &[Interval; NP], j: usize) -> crate::interval::IVec3 {
        let q = 7 * j;
        std::array::from_fn(|l| pt(self.attach[j][l]) + p[q + 3 + l])
    }

    /// The nominal lengths `rho_j` over the path parameter's range of `p`.
    pub(super) fn nominal_lengths(
        &self,
        p: &[Interval; NP],
    ) -> crate::error::Result<[Interval; 6]> {
        let (c0, _, _) = (self.nominal)(p[T], p[V])?;
        Ok(std::array::from_fn(|j| {
            let dn = sub(
                &add(
                    &c0,
                    &mat_vec(&self.r0, &crate::interval::pt3(self.attach[j])),
                ),
                &crate::interval::pt3(self.anchors[j]),
            );
            crate::interval::norm3(&dn)
        }))
    }
}

/// A paving of the real parameter box by direct enclosures.
pub(super) struct DirectPaving {
    /// Hull over the boxes of the tension enclosures (N) and of the real poses.
    pub(super) tau: [Interval; 6],
    pub(super) x: [Interval; 6],
    pub(super) mu: [Interval; 6],
    /// Direct enclosures computed.
    pub(super) boxes: usize,
}

/// Is the pose parallelotope of `child` (over its box `pc`, inside `pp`; centres `p~`) inside that of
/// `parent` for every model of `pc`? With `c(p) = x~ + S (p - p~)`, `c_child(p) - c_parent(p)
/// = x~_c - x~_p - S_p (p~_c - p~_p) + (S_c - S_p) (p - p~_c)`, enclosed in `D` over `pc`;
/// `D + E_child ⊂ E_parent` puts the child's solution in the set where the parent's is the
/// only one, so both are the same real pose (one FK branch).
pub(super) fn nested(
    child: &Direct,
    pc: &[Interval; NP],
    parent: &Direct,
    pp: &[Interval; NP],
) -> bool {
    let (mc, mp) = (child.centre, parent.centre);
    (0..6).all(|i| {
        let mut d = pt(child.zt[i]) - pt(parent.zt[i]);
        for k in 0..NP {
            if pp[k].wid() > 0.0 {
                d -= pt(parent.sx[i][k]) * (pt(mc[k]) - pt(mp[k]));
            }
            if pc[k].wid() > 0.0 {
                d += (pt(child.sx[i][k]) - pt(parent.sx[i][k])) * (pc[k] - pt(mc[k]));
            }
        }
        (d + child.ex[i]).subset(parent.ex[i])
    })
}

/// For the tests: what the gap tests share at the centre of a box `p` (at a pose).
#[cfg(test)]
struct GapCentre {
    zt: [f64; NZ],
    jz0: [[Interval; NZ]; NZ],
    y: Vec<Vec<f64>>,
    y2: Vec<Vec<f64>>,
    sx: Vec<[f64; NP]>,
    dp: [Interval; NP],
    active: Vec<usize>,
}

/// What a gap test returns: the gap, its preconditioner, the float solution and `S`.
#[cfg(test)]
pub(super) type GapForTests = ([[Interval; 6]; 6], Vec<Vec<f64>>, [f64; NZ], Vec<[f64; NP]>);

#[cfg(test)]
impl<'a> Model<'a> {
    fn gap_centre(&self, p: &[Interval; NP]) -> Option<GapCentre> {
        let pm = points(&mids(p));
        let zt = self.newton(&pm, &[0.0; NZ])?;
        let zti = points(&zt);
        let g0 = self.geo(&zti, &pm).ok()?;
        let jz0 = self.jac_z(&g0, &zti, &pm);
        let y = float_inverse(&block_mid(&jz0, 0, 0))?;
        let y2 = float_inverse(&block_mid(&jz0, 6, 6))?;
        let sx = pose_sensitivity(&y, &self.jac_p(&g0, &zti));
        let dp: [Interval; NP] = std::array::from_fn(|k| p[k] - pm[k]);
        let active: Vec<usize> = (0..NP).filter(|&k| p[k].wid() > 0.0).collect();
        Some(GapCentre {
            zt,
            jz0,
            y,
            y2,
            sx,
            dp,
            active,
        })
    }

    /// For the tests: the pose gap of [`Model::fk_gap`] over the box `p` (at a pose) with `e`
    /// in `e`, with its preconditioner `Y`, the float solution and `S` at the centre.
    pub(super) fn fk_gap_for_tests(
        &self,
        p: &[Interval; NP],
        e: &[Interval; 6],
    ) -> Option<GapForTests> {
        let c = self.gap_centre(p)?;
        let xc: [Interval; 6] =
            std::array::from_fn(|i| pt(c.zt[i]) + lin(&c.sx[i], &c.dp, &c.active));
        let f = GapForm {
            sx: &c.sx,
            y: &c.y,
            jz0: &c.jz0,
            dp: &c.dp,
            active: &c.active,
            statics: false,
            sigma: None,
        };
        let gap = self.fk_gap(p, &c.zt, &xc, e, &f)?;
        Some((gap, c.y, c.zt, c.sx))
    }

    /// For the tests: the first-order form alone ([`Model::gap_form`] from an unbounded
    /// `gap`) of the statics gap `I - Y2 G_mu` over the points `(c(p) + e, p)`, `e` in `e`, as
    /// [`Model::direct`] builds it at a pose, with `Y2`, the float solution and `S`.
    pub(super) fn statics_gap_form_for_tests(
        &self,
        p: &[Interval; NP],
        e: &[Interval; 6],
    ) -> Option<GapForTests> {
        let c = self.gap_centre(p)?;
        // G_mu does not depend on mu: the centre's tensions stand for every point's
        let mut zs = points(&c.zt);
        for i in 0..6 {
            zs[i] = pt(c.zt[i]) + lin(&c.sx[i], &c.dp, &c.active) + e[i].convex_hull(pt(0.0));
        }
        let gs = self.geo(&zs, p).ok()?;
        let mut gap = [[Interval::ENTIRE; 6]; 6];
        let f = GapForm {
            sx: &c.sx,
            y: &c.y2,
            jz0: &c.jz0,
            dp: &c.dp,
            active: &c.active,
            statics: true,
            sigma: None,
        };
        self.gap_form(&mut gap, &gs, &zs, p, e, &f)?;
        Some((gap, c.y2, c.zt, c.sx))
    }
}
