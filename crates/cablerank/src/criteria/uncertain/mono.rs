//! The monotonicity test on the real model (issue 12): tight tension bounds over a parameter
//! box whose real poses the direct method has enclosed.
//!
//! Over a box `P` with the direct enclosure `Z` of every model's solution `z(p) = (x(p),
//! mu(p))` (one FK branch: `x(p)` the only solution in `c(p) + E`):
//!
//! 1. **Derivatives.** The Krawczyk-type test on `Z` proves every matrix of the interval
//!    Jacobian `J_z(Z, P)` regular, so `z(p)` is `C^1` on `P` with `dz/dp = -J_z^{-1} J_p` at
//!    `(z(p), p)`. Its enclosure `D` over `(Z, P)`: with `Y` a float inverse of the midpoint
//!    and `Delta = I - Y J_z(Z, P)` of norm `beta < 1`, every column `d` of every such
//!    solution satisfies `d = -Y J_p + Delta d`, so `||d|| <= ||Y J_p|| / (1 - beta)` and the
//!    iteration `d <- (-Y J_p + Delta d) ∩ d` keeps it. The tensions `tau_i = mu_i (rho_i +
//!    eps_i)` have `dtau_i/dp_k = D_{mu_i,k} (rho_i + eps_i) + [k = eps_i] mu_i`.
//! 2. **Faces.** A parameter whose derivative has a proven sign over `P` is fixed at the end
//!    that lowers (raises) `tau_i`: along the segment that moves only those parameters to
//!    their ends `tau_i` is monotone, so its extremes over `P` are those over the face. The
//!    others keep a mean-value term around the face's centre `p^` (the segment stays in `P`,
//!    where `D` holds): `tau_i(p) >= tau_i(p^) + sum_k D_ik (p_k - p^_k)` (their derivatives
//!    are small). `tau_i(p^)` is a point enclosure, the same branch as `P`'s (its pose box
//!    lies in `c(p^) + E`).
//! 3. The tension bounds so obtained narrow `mu`, and then `Z`, and the derivatives are
//!    enclosed again (a second pass).
//!
//! Floats (the preconditioner, the centres) only guide; every bound is an interval inclusion.

use super::direct::{fk_hessian, rotation_second, statics_hessians, Derivatives, Direct};
use super::model::*;
use crate::interval::{float_inverse, iv, mid_rows, pt, Interval};

/// Passes of the test (each narrows `mu` for the next).
const PASSES: usize = 2;

/// What the test found over one box.
pub(super) struct Monotone {
    /// Proven enclosure of each tension over the box, N (intersected with the direct one).
    pub(super) tau: [Interval; 6],
    /// For people and for the bisection: the parameter whose undecided derivative sign costs
    /// the lowest tension (relative to its goal) most, with that cost (`|D_ik| rad(P_k)`).
    pub(super) split: Option<(usize, f64)>,
}

impl<'a> Model<'a> {
    /// `J_z` and `J_p` over the solutions of the box `p` of `d` (in the hull `z`): their hull
    /// evaluation intersected with their first-order forms in the box variables. Every entry is
    /// a first derivative of a cable's FK row, force or moment term (or of the weight's
    /// moment) in its local variables `w` ([`Derivatives`]); along the segment from the centre
    /// `w~` to `w(p)` (in the hull, which holds both) it moves by `H (w(p) - w~)`, `H` the
    /// Hessian enclosed over the hull, and `w(p) - w~` is the direct method's form: `S u + e`
    /// for the pose, `u` for the cable's own parameters, `S_mu u + S_e e + emu` for `mu_j`
    /// (`u = p - p~`). The coefficients of each box variable are summed over the cables before
    /// they meet its range, so that the pose's and the parameters' effects cancel as they do on
    /// the solution set.
    #[allow(clippy::type_complexity)]
    fn jacobians_over(
        &self,
        z: &[Interval; NZ],
        p: &[Interval; NP],
        d: &Direct,
        active: &[usize],
    ) -> Option<([[Interval; NZ]; NZ], Vec<[Interval; NP]>)> {
        // the hull, widened to hold the centre
        let zs: [Interval; NZ] = std::array::from_fn(|i| z[i].convex_hull(pt(d.zt[i])));
        let g = self.geo(&zs, p).ok()?;
        let mut jz = self.jac_z(&g, &zs, p);
        let mut jp = self.jac_p(&g, &zs);
        let pm = points(&mids(p));
        let zti = points(&d.zt);
        let g0 = self.geo(&zti, &pm).ok()?;
        let jz0 = self.jac_z(&g0, &zti, &pm);
        let jp0 = self.jac_p(&g0, &zti);
        let dl = [zs[3], zs[4], zs[5]];
        let (_, ek) = rotation_offset(&dl);
        let r0ek: [Mat3; 3] = std::array::from_fn(|m| mat_mul(&self.r0, &ek[m]));
        let e2 = rotation_second(&dl);
        // box variables: the active parameters, e (6), emu (6)
        let na = active.len();
        let n = na + 12;
        let mut ranges: Vec<Interval> = active.iter().map(|&k| p[k] - pm[k]).collect();
        ranges.extend_from_slice(&d.ex);
        ranges.extend_from_slice(&d.emu);
        // the local variables of cable j in the box variables (13 x n); `last`: eps_j or mu_j
        let local = |j: usize, statics: bool| -> Vec<Vec<f64>> {
            let q = 7 * j;
            (0..13)
                .map(|a| {
                    (0..n)
                        .map(|v| match a {
                            0..=5 => {
                                if v < na {
                                    d.sx[a][active[v]]
                                } else if v - na == a {
                                    1.0
                                } else {
                                    0.0
                                }
                            }
                            12 if statics => {
                                if v < na {
                                    d.smu[j][active[v]]
                                } else if v < na + 6 {
                                    d.se[j][v - na]
                                } else if v - na - 6 == j {
                                    1.0
                                } else {
                                    0.0
                                }
                            }
                            _ => {
                                if v < na && active[v] == q + a - 6 {
                                    1.0
                                } else {
                                    0.0
                                }
                            }
                        })
                        .collect()
                })
                .collect()
        };
        // `H T`, row a
        let coef = |h: &[Vec<Interval>], t: &[Vec<f64>], a: usize| -> Vec<Interval> {
            (0..n)
                .map(|v| {
                    (0..13).fold(pt(0.0), |s, b| {
                        if t[b][v] == 0.0 || h[a][b] == pt(0.0) {
                            s
                        } else {
                            s + h[a][b] * pt(t[b][v])
                        }
                    })
                })
                .collect()
        };
        let apply = |c: &[Interval]| -> Interval {
            c.iter().zip(&ranges).fold(pt(0.0), |s, (a, r)| s + *a * *r)
        };
        let meet = |x: &mut Interval, centre: Interval, c: &[Interval]| -> bool {
            let y = x.intersection(centre + apply(c));
            *x = y;
            !y.is_empty()
        };
        // statics: the pose columns are shared by the cables (and the weight)
        let mut shared = vec![vec![vec![pt(0.0); n]; 6]; 6];
        let hw = self.weight_hessian(&e2);
        let tw = local(0, false);
        for r in 0..6 {
            for a in 3..6 {
                for v in 0..n {
                    for m in 0..3 {
                        if tw[3 + m][v] != 0.0 {
                            shared[r][a][v] += hw[r][a - 3][m] * pt(tw[3 + m][v]);
                        }
                    }
                }
            }
        }
        for j in 0..6 {
            let q = 7 * j;
            let b = self.real_attachment(p, j);
            let der = Derivatives::new(&g, j, &b, &r0ek, &e2, &self.r0);
            // FK row j
            let h = fk_hessian(&g, j, &der);
            let t = local(j, false);
            for a in 0..13 {
                let c = coef(&h, &t, a);
                let ok = if a < 6 {
                    meet(&mut jz[j][a], jz0[j][a], &c)
                } else {
                    meet(&mut jp[j][q + a - 6], jp0[j][q + a - 6], &c)
                };
                if !ok {
                    return None;
                }
            }
            // statics terms of cable j
            let hs = statics_hessians(&g, j, &der, zs[6 + j]);
            let t = local(j, true);
            for r in 0..6 {
                for a in 0..13 {
                    let c = coef(&hs[r], &t, a);
                    let ok = match a {
                        0..=5 => {
                            for v in 0..n {
                                shared[r][a][v] += c[v];
                            }
                            true
                        }
                        12 => meet(&mut jz[6 + r][6 + j], jz0[6 + r][6 + j], &c),
                        _ => meet(&mut jp[6 + r][q + a - 6], jp0[6 + r][q + a - 6], &c),
                    };
                    if !ok {
                        return None;
                    }
                }
            }
        }
        for r in 0..6 {
            for a in 0..6 {
                if !meet(&mut jz[6 + r][a], jz0[6 + r][a], &shared[r][a]) {
                    return None;
                }
            }
        }
        Some((jz, jp))
    }

    /// The enclosure of `dz/dp` over the solutions in `z` for every parameter in `p` (see the
    /// module documentation), one column per parameter of `active` (`None`: the Jacobian is
    /// not proven regular).
    pub(super) fn solution_derivatives(
        &self,
        z: &[Interval; NZ],
        p: &[Interval; NP],
        d: &Direct,
        active: &[usize],
    ) -> Option<Vec<[Interval; NZ]>> {
        let (jz, jp) = self.jacobians_over(z, p, d, active)?;
        // block triangular (the FK rows do not involve mu): the pose first, then the tensions
        let block = |r: usize, c: usize| -> [[Interval; 6]; 6] {
            std::array::from_fn(|i| std::array::from_fn(|j| jz[r + i][c + j]))
        };
        let rhs_x: Vec<[Interval; 6]> = active
            .iter()
            .map(|&k| std::array::from_fn(|i| jp[i][k]))
            .collect();
        let dx = neg_solve(&block(0, 0), &rhs_x)?;
        let gx = block(6, 0);
        let rhs_mu: Vec<[Interval; 6]> = active
            .iter()
            .zip(&dx)
            .map(|(&k, d)| {
                std::array::from_fn(|i| {
                    (0..6).fold(jp[6 + i][k], |s, l| {
                        if gx[i][l] == pt(0.0) {
                            s
                        } else {
                            s + gx[i][l] * d[l]
                        }
                    })
                })
            })
            .collect();
        let dmu = neg_solve(&block(6, 6), &rhs_mu)?;
        Some(
            dx.iter()
                .zip(&dmu)
                .map(|(a, b)| std::array::from_fn(|i| if i < 6 { a[i] } else { b[i - 6] }))
                .collect(),
        )
    }

    /// The monotonicity test over the box `p` of the direct enclosure `d` (see the module
    /// documentation); `goal` (a float estimate of each tension's lowest value, or 0: only
    /// guides) weighs the bisection hint. Poses only (the point enclosures are the direct
    /// method's). `None`: no derivative enclosure.
    pub(super) fn monotone(
        &self,
        p: &[Interval; NP],
        d: &Direct,
        goal: &[f64; 6],
    ) -> Option<Monotone> {
        let active: Vec<usize> = (0..NP).filter(|&k| p[k].wid() > 0.0).collect();
        if active.is_empty() || p[T].wid() > 0.0 {
            return None;
        }
        let pm = mids(p);
        let rho = self.nominal_lengths(p).ok()?;
        let mut tau = d.tau;
        let mut mu = d.mu;
        let mut split: Option<(usize, f64, f64)> = None;
        for _ in 0..PASSES {
            let mut z = [pt(0.0); NZ];
            z[..6].copy_from_slice(&d.x);
            z[6..].copy_from_slice(&mu);
            let dz = self.solution_derivatives(&z, p, d, &active)?;
            split = None;
            for i in 0..6 {
                let q = 7 * i + 6;
                let r = rho[i] + p[q];
                // dtau_i / dp_k over the box, per active parameter
                let dt: Vec<Interval> = active
                    .iter()
                    .zip(&dz)
                    .map(|(&k, col)| {
                        let mut v = col[6 + i] * r;
                        if k == q {
                            v += mu[i];
                        }
                        v
                    })
                    .collect();
                for lower in [true, false] {
                    let mut face = pm;
                    for (n, &k) in active.iter().enumerate() {
                        let (s, up) = (dt[n], !lower);
                        if s.inf() > 0.0 {
                            face[k] = if up { p[k].sup() } else { p[k].inf() };
                        } else if s.sup() < 0.0 {
                            face[k] = if up { p[k].inf() } else { p[k].sup() };
                        }
                    }
                    let Some(v) = self.branch_point(&face, d, &pm) else {
                        continue;
                    };
                    let mut b = v[i];
                    for (n, &k) in active.iter().enumerate() {
                        if dt[n].contains(0.0) {
                            b += dt[n] * (p[k] - pt(face[k]));
                        }
                    }
                    tau[i] = if lower {
                        tau[i].intersection(iv(b.inf(), f64::INFINITY))
                    } else {
                        tau[i].intersection(iv(f64::NEG_INFINITY, b.sup()))
                    };
                }
                // the hint: the undecided sign costing tension i most, relative to its goal
                let scale = if goal[i] > 0.0 { goal[i] } else { 1.0 };
                for (n, &k) in active.iter().enumerate() {
                    if dt[n].contains(0.0) {
                        let cost = dt[n].mag() * 0.5 * p[k].wid();
                        let rel = (tau[i].inf() - cost) / scale;
                        if split.map_or(true, |(_, _, r)| rel < r) {
                            split = Some((k, cost, rel));
                        }
                    }
                }
            }
            if tau.iter().any(|t| t.is_empty()) {
                return None;
            }
            // the tighter tensions narrow mu for the next pass
            for i in 0..6 {
                let r = rho[i] + p[7 * i + 6];
                mu[i] = mu[i].intersection(tau[i] / r);
            }
        }
        Some(Monotone {
            tau,
            split: split.map(|(k, c, _)| (k, c)),
        })
    }

    /// The tensions of the model at the point `face` of the box of `d` (whose centre is
    /// `pm`), proven on the branch of `d`: the point's pose box lies in `c(face) + E`, where
    /// `d` proves exactly one solution. `None`: not proven.
    fn branch_point(&self, face: &[f64; NP], d: &Direct, pm: &[f64; NP]) -> Option<[Interval; 6]> {
        let pp = points(face);
        let e = self.direct(&pp, &d.zt)?;
        let ok = (0..6).all(|i| {
            let c = (0..NP).fold(pt(d.zt[i]), |s, k| {
                if d.sx[i][k] == 0.0 || face[k] == pm[k] {
                    s
                } else {
                    s + pt(d.sx[i][k]) * (pt(face[k]) - pt(pm[k]))
                }
            });
            e.x[i].subset(c + d.ex[i])
        });
        ok.then_some(e.tau)
    }
}

/// Enclosures of `-A^{-1} b` for every matrix `A` in `a` and every column `b` of `rhs` (boxes):
/// with `Y` a float inverse of the midpoint and `Delta = I - Y a` of norm `beta < 1`, each
/// solution `d` satisfies `d = -Y b + Delta d`, so `||d|| <= ||Y b|| / (1 - beta)`, and the
/// iteration `d <- (-Y b + Delta d) ∩ d` keeps it. `None`: `beta >= 1` (not proven regular).
fn neg_solve(a: &[[Interval; 6]; 6], rhs: &[[Interval; 6]]) -> Option<Vec<[Interval; 6]>> {
    let y = float_inverse(&mid_rows(a))?;
    let delta: [[Interval; 6]; 6] = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            (0..6).fold(pt(if i == j { 1.0 } else { 0.0 }), |s, l| {
                s - pt(y[i][l]) * a[l][j]
            })
        })
    });
    let beta = delta
        .iter()
        .map(|row| row.iter().fold(pt(0.0), |s, x| s + pt(x.mag())).sup())
        .fold(0.0f64, f64::max);
    if !(beta < 1.0) {
        return None;
    }
    let mut out = Vec::with_capacity(rhs.len());
    for b in rhs {
        let c: [Interval; 6] =
            std::array::from_fn(|i| -(0..6).fold(pt(0.0), |s, l| s + pt(y[i][l]) * b[l]));
        let cmax = c.iter().map(|x| x.mag()).fold(0.0f64, f64::max);
        let e = (pt(cmax) / (pt(1.0) - pt(beta))).sup();
        if !e.is_finite() {
            return None;
        }
        let mut d = [iv(-e, e); 6];
        for _ in 0..12 {
            let mut shrunk = false;
            for i in 0..6 {
                let v = (0..6).fold(c[i], |s, j| s + delta[i][j] * d[j]);
                let nv = v.intersection(d[i]);
                if nv.is_empty() {
                    return None;
                }
                if nv.wid() < 0.99 * d[i].wid() {
                    shrunk = true;
                }
                d[i] = nv;
            }
            if !shrunk {
                break;
            }
        }
        out.push(d);
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::super::*;
    use super::*;
    use crate::interval::pt3;

    /// The paper's CC at (0, 1, 2) with the paper's bounds scaled by `s`, and the nominal
    /// pose function it borrows.
    fn with_model(s: f64, f: impl FnOnce(&Model)) {
        let robot = Robot::load(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../examples/merlet2015-8cable.toml"
        ))
        .unwrap();
        let c0 = pt3([0.0, 1.0, 2.0]);
        let nominal = move |_t: Interval| Ok((c0, [pt(0.0); 3]));
        let opt = UncertainOptions::default();
        let b = opt.bounds.scaled(s);
        let m = model(
            &robot,
            &Rotation::identity(),
            &[3, 4, 5, 6, 7, 8],
            &b,
            &opt,
            pt(0.0),
            &nominal,
        )
        .unwrap();
        f(&m)
    }

    /// A pseudo-random generator in [0, 1).
    fn rng(mut seed: u64) -> impl FnMut() -> f64 {
        move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Float `dtau_i / dp` of the model at a point (from `dz/dp = -Y J_p`).
    fn float_tension_derivatives(m: &Model, ps: &[f64; NP], z: &[f64; NZ], i: usize) -> Vec<f64> {
        let rho = m.nominal_lengths(&points(ps)).unwrap();
        let s = m.point_sensitivities(&points(ps), z).unwrap();
        (0..NP)
            .map(|k| {
                -s[6 + i][k] * (rho[i].mid() + ps[7 * i + 6])
                    + if k == 7 * i + 6 { z[6 + i] } else { 0.0 }
            })
            .collect()
    }

    /// The enclosures of `dz/dp` over the paper's whole box hold the float derivatives of
    /// sampled models (corners and interior points), and the tension derivatives built from
    /// them too.
    #[test]
    fn derivative_enclosures_hold_sampled_models() {
        with_model(1.0, |m| {
            let p = m.root;
            let d = m.direct(&p, &[0.0; NZ]).unwrap();
            let active: Vec<usize> = (0..NP).filter(|&k| p[k].wid() > 0.0).collect();
            let mut z = [pt(0.0); NZ];
            z[..6].copy_from_slice(&d.x);
            z[6..].copy_from_slice(&d.mu);
            let dz = m.solution_derivatives(&z, &p, &d, &active).unwrap();
            let mut rnd = rng(7);
            for n in 0..100 {
                let ps: [f64; NP] = std::array::from_fn(|k| {
                    let u = rnd();
                    let u = if n % 2 == 0 {
                        (u < 0.5) as u8 as f64
                    } else {
                        u
                    };
                    p[k].inf() + u * p[k].wid()
                });
                let zs = m.newton(&points(&ps), &d.zt).unwrap();
                let s = m.point_sensitivities(&points(&ps), &zs).unwrap();
                for (c, &k) in active.iter().enumerate() {
                    for r in 0..NZ {
                        let x = -s[r][k];
                        assert!(
                            dz[c][r].inf() - 1e-9 <= x && x <= dz[c][r].sup() + 1e-9,
                            "sample {n}: dz{r}/dp{k} = {x} not in {:?}",
                            dz[c][r]
                        );
                    }
                }
            }
        });
    }

    /// On a box small enough for the derivative signs to be proven, the monotonicity test's
    /// bounds hold every sampled model, the corners that the float gradient says minimise or
    /// maximise each tension included (a wrong end for a proven sign, or a sign taken as
    /// proven when it is not, would put one of them outside), and are at least as tight as
    /// the direct method's.
    #[test]
    fn monotone_bounds_hold_the_extreme_corners() {
        with_model(0.05, |m| {
            let p = m.root;
            let d = m.direct(&p, &[0.0; NZ]).unwrap();
            let mono = m.monotone(&p, &d, &[0.0; 6]).expect("the test runs");
            let pm = mids(&p);
            let mut samples: Vec<[f64; NP]> = Vec::new();
            for i in 0..6 {
                let g = float_tension_derivatives(m, &pm, &d.zt, i);
                for s in [-1.0, 1.0] {
                    samples.push(std::array::from_fn(|k| {
                        if p[k].wid() == 0.0 {
                            pm[k]
                        } else if s * g[k] > 0.0 {
                            p[k].sup()
                        } else {
                            p[k].inf()
                        }
                    }));
                }
            }
            let mut rnd = rng(11);
            for _ in 0..100 {
                samples.push(std::array::from_fn(|k| p[k].inf() + rnd() * p[k].wid()));
            }
            let mut gain = 0.0f64;
            for i in 0..6 {
                assert!(mono.tau[i].subset(d.tau[i]));
                gain = gain.max(mono.tau[i].inf() - d.tau[i].inf());
            }
            let mut extreme = [(f64::INFINITY, f64::NEG_INFINITY); 6];
            for (n, ps) in samples.iter().enumerate() {
                let z = m.newton(&points(ps), &d.zt).unwrap();
                let t = m.tensions(&points(&z), &points(ps)).unwrap();
                for i in 0..6 {
                    let x = t[i].mid();
                    extreme[i] = (extreme[i].0.min(x), extreme[i].1.max(x));
                    assert!(
                        mono.tau[i].inf() - 1e-12 <= x && x <= mono.tau[i].sup() + 1e-12,
                        "sample {n}, tension {i}: {x} not in {:?}",
                        mono.tau[i]
                    );
                }
            }
            for i in 0..6 {
                eprintln!(
                    "tension {i}: monotone [{:.9}, {:.9}], direct [{:.9}, {:.9}], samples [{:.9}, {:.9}]",
                    mono.tau[i].inf(),
                    mono.tau[i].sup(),
                    d.tau[i].inf(),
                    d.tau[i].sup(),
                    extreme[i].0,
                    extreme[i].1
                );
            }
            assert!(gain > 0.0, "the test tightened no tension bound");
            // the hint names a parameter of the box, with a cost within the tensions' spread
            if let Some((k, cost)) = mono.split {
                assert!(p[k].wid() > 0.0 && (0.0..1.0).contains(&cost), "{k} {cost}");
            }
        });
    }
}
