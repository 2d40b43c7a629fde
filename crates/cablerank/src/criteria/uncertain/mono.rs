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
//!    others keep a mean-value term around a point `p^` of the face (the segment stays in
//!    `P`, where `D` holds): `tau_i(p) >= tau_i(p^) + sum_k D_ik (p_k - p^_k)` (their
//!    derivatives are small), `p^_k` the centre of `P_k`, or the end that lowers (raises)
//!    `tau_i` when `D_ik` leans to one side (`rad < 2 |mid|`: the term `-(2 rad - |mid|) r_k`
//!    beats `-(rad + |mid|) r_k`). `tau_i(p^)` is a point enclosure, the same branch as `P`'s (its pose box
//!    lies in `c(p^) + E`).
//! 3. **Splitting.** The parameter whose undecided sign costs a tension bound most (`|D_ik|
//!    rad(P_k)`, relative to its goal) is the one to bisect ([`Monotone::split`]).
//!
//! Tighter derivative enclosures come from the Jacobians' first-order forms over the solution
//! set ([`Model::jacobians_over`]) and from the residual form `D = D~ + delta` around the float
//! derivatives `D~` at the centre: `J_z delta = -(J_p + J_z D~)`, whose right-hand side is
//! zero at the centre and formed, preconditioned, as a first-order form before it meets the
//! box (so the pose's and the parameters' effects on it cancel).
//! (Mean-value passes that narrow `mu` from the bounds and enclose the derivatives again
//! gained nothing on the paper's case, measured, and were dropped.)
//!
//! Floats (the preconditioner, the centres) only guide; every bound is an interval inclusion.

use super::direct::Direct;
use super::hessian::{fk_hessian, rotation_second, statics_hessians, Derivatives};
use super::model::*;
use super::pave::holds_at;
use crate::interval::{float_inverse, iv, pt, Interval};

/// What the test found over one box.
pub(super) struct Monotone {
    /// Proven enclosure of each tension over the box, N (intersected with the direct one).
    pub(super) tau: [Interval; 6],
    /// For people and for the bisection: the parameter whose undecided derivative sign costs
    /// the lowest tension (relative to its goal) most, with that cost (`|D_ik| rad(P_k)`).
    pub(super) split: Option<(usize, f64)>,
}

/// The Jacobians over the solution set of a box (see [`Model::jacobians_over`]).
struct Forms {
    /// Enclosures over the set (hull evaluation within the first-order forms).
    jz: [[Interval; NZ]; NZ],
    jp: Vec<[Interval; NP]>,
    /// At the centre.
    jz0: [[Interval; NZ]; NZ],
    jp0: Vec<[Interval; NP]>,
    /// The first-order forms' coefficients of the box variables, per entry (`cp` per active
    /// parameter; empty: the entry is constant).
    cz: Vec<Vec<Vec<Interval>>>,
    cp: Vec<Vec<Vec<Interval>>>,
    /// The ranges of the box variables.
    ranges: Vec<Interval>,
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
    fn jacobians_over(
        &self,
        z: &[Interval; NZ],
        p: &[Interval; NP],
        d: &Direct,
        active: &[usize],
    ) -> Option<Forms> {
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
        let mut pos = [usize::MAX; NP];
        for (c, &k) in active.iter().enumerate() {
            pos[k] = c;
        }
        let mut cz = vec![vec![Vec::new(); NZ]; NZ];
        let mut cp = vec![vec![Vec::new(); na]; NZ];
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
                if a < 6 {
                    cz[j][a] = c;
                } else if pos[q + a - 6] != usize::MAX {
                    cp[j][pos[q + a - 6]] = c;
                }
            }
            // statics terms of cable j
            let hs = statics_hessians(&g, j, &der, zs[6 + j]);
            let t = local(j, true);
            for r in 0..6 {
                for a in 0..13 {
                    let c = coef(&hs[r], &t, a);
                    match a {
                        0..=5 => {
                            for v in 0..n {
                                shared[r][a][v] += c[v];
                            }
                        }
                        12 => cz[6 + r][6 + j] = c,
                        _ => {
                            if pos[q + a - 6] != usize::MAX {
                                cp[6 + r][pos[q + a - 6]] = c;
                            }
                        }
                    }
                }
            }
        }
        for (r, row) in shared.into_iter().enumerate() {
            for (a, c) in row.into_iter().enumerate() {
                cz[6 + r][a] = c;
            }
        }
        // the first-order forms narrow the hull evaluation
        for i in 0..NZ {
            for j in 0..NZ {
                if !cz[i][j].is_empty() {
                    jz[i][j] = jz[i][j].intersection(jz0[i][j] + apply(&cz[i][j]));
                }
            }
            for (c, &k) in active.iter().enumerate() {
                if !cp[i][c].is_empty() {
                    jp[i][k] = jp[i][k].intersection(jp0[i][k] + apply(&cp[i][c]));
                }
            }
        }
        if jz
            .iter()
            .flatten()
            .chain(jp.iter().flatten())
            .any(|x| x.is_empty())
        {
            return None;
        }
        Some(Forms {
            jz,
            jp,
            jz0,
            jp0,
            cz,
            cp,
            ranges,
        })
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
        let f = self.jacobians_over(z, p, d, active)?;
        // the float derivatives at the centre: D = D~ + delta
        let sens = self.point_sensitivities(&points(&mids(p)), &d.zt)?;
        let mid_block = |r: usize| -> Vec<Vec<f64>> {
            (0..6)
                .map(|i| (0..6).map(|j| f.jz[r + i][r + j].mid()).collect())
                .collect()
        };
        let yx = float_inverse(&mid_block(0))?;
        let ym = float_inverse(&mid_block(6))?;
        let apply = |c: &[Interval]| -> Interval {
            c.iter()
                .zip(&f.ranges)
                .fold(pt(0.0), |s, (a, r)| s + *a * *r)
        };
        // `sum_l y_il c_l` of coefficient vectors (rows r.., some possibly empty)
        let combine = |y: &[Vec<f64>], i: usize, rows: &dyn Fn(usize) -> Option<Vec<Interval>>| {
            let n = f.ranges.len();
            let mut out = vec![pt(0.0); n];
            for (l, yl) in y[i].iter().enumerate() {
                if let Some(c) = rows(l) {
                    for v in 0..n {
                        out[v] += pt(*yl) * c[v];
                    }
                }
            }
            out
        };
        // I - Y J over the set, for the diagonal block at r: centre minus the preconditioned
        // first-order form, within the hull evaluation
        let delta = |y: &[Vec<f64>], r: usize| -> [[Interval; 6]; 6] {
            std::array::from_fn(|i| {
                std::array::from_fn(|j| {
                    let id = pt(if i == j { 1.0 } else { 0.0 });
                    let hull = (0..6).fold(id, |s, l| s - pt(y[i][l]) * f.jz[r + l][r + j]);
                    let c0 = (0..6).fold(id, |s, l| s - pt(y[i][l]) * f.jz0[r + l][r + j]);
                    let c = combine(y, i, &|l| {
                        let c = &f.cz[r + l][r + j];
                        (!c.is_empty()).then(|| c.clone())
                    });
                    hull.intersection(c0 - apply(&c))
                })
            })
        };
        let dx_ = delta(&yx, 0);
        let dm_ = delta(&ym, 6);
        let mut out = Vec::with_capacity(active.len());
        for (c, &k) in active.iter().enumerate() {
            let dt: [f64; NZ] = std::array::from_fn(|r| -sens[r][k]);
            // R = J_p + J_z D~ (zero at the centre up to rounding), its first-order form
            let rc: Vec<Vec<Interval>> = (0..NZ)
                .map(|l| {
                    let n = f.ranges.len();
                    let mut v: Vec<Interval> = if f.cp[l][c].is_empty() {
                        vec![pt(0.0); n]
                    } else {
                        f.cp[l][c].clone()
                    };
                    for (j, &dj) in dt.iter().enumerate() {
                        if dj != 0.0 && !f.cz[l][j].is_empty() {
                            for (x, y) in v.iter_mut().zip(&f.cz[l][j]) {
                                *x += *y * pt(dj);
                            }
                        }
                    }
                    v
                })
                .collect();
            let r0: [Interval; NZ] = std::array::from_fn(|l| {
                (0..NZ).fold(f.jp0[l][k], |s, j| s + f.jz0[l][j] * pt(dt[j]))
            });
            let rh: [Interval; NZ] = std::array::from_fn(|l| {
                (0..NZ).fold(f.jp[l][k], |s, j| s + f.jz[l][j] * pt(dt[j]))
            });
            // -Y R for the block at r
            let rhs = |y: &[Vec<f64>], r: usize| -> [Interval; 6] {
                std::array::from_fn(|i| {
                    let hull = -(0..6).fold(pt(0.0), |s, l| s + pt(y[i][l]) * rh[r + l]);
                    let cen = (0..6).fold(pt(0.0), |s, l| s + pt(y[i][l]) * r0[r + l]);
                    let co = combine(y, i, &|l| Some(rc[r + l].clone()));
                    hull.intersection(-(cen + apply(&co)))
                })
            };
            let ddx = fixed_point(&rhs(&yx, 0), &dx_)?;
            // the tensions: G_mu delta_mu = -(R_mu + G_x delta_x)
            let mut cm = rhs(&ym, 6);
            for (i, x) in cm.iter_mut().enumerate() {
                for (j, e) in ddx.iter().enumerate() {
                    let ygx = (0..6).fold(pt(0.0), |s, l| s + pt(ym[i][l]) * f.jz[6 + l][j]);
                    *x -= ygx * *e;
                }
            }
            let ddm = fixed_point(&cm, &dm_)?;
            out.push(std::array::from_fn(|r| {
                pt(dt[r]) + if r < 6 { ddx[r] } else { ddm[r - 6] }
            }));
        }
        Some(out)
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
        if active.is_empty() || CARRIER.iter().any(|&k| p[k].wid() > 0.0) {
            return None;
        }
        let pm = mids(p);
        let rho = self.nominal_lengths(p).ok()?;
        let mut tau = d.tau;
        let mut z = [pt(0.0); NZ];
        z[..6].copy_from_slice(&d.x);
        z[6..].copy_from_slice(&d.mu);
        let dz = self.solution_derivatives(&z, p, d, &active)?;
        let mut split: Option<(usize, f64, f64)> = None;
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
                        v += d.mu[i];
                    }
                    v
                })
                .collect();
            for lower in [true, false] {
                let mut face = pm;
                for (n, &k) in active.iter().enumerate() {
                    let (s, up) = (dt[n], !lower);
                    // An undecided sign whose enclosure leans to one side (`rad < 2 |mid|`)
                    // is expanded at the end that side points to too: `-(2 rad - |mid|) r`
                    // instead of `-(rad + |mid|) r` about the centre (r: the radius of P_k).
                    let lean = s.rad() < 2.0 * s.mid().abs();
                    if s.inf() > 0.0 || (lean && s.mid() > 0.0) {
                        face[k] = if up { p[k].sup() } else { p[k].inf() };
                    } else if s.sup() < 0.0 || (lean && s.mid() < 0.0) {
                        face[k] = if up { p[k].inf() } else { p[k].sup() };
                    }
                }
                let Some(v) = self.branch_point(&face, d) else {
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
        Some(Monotone {
            tau,
            split: split.map(|(k, c, _)| (k, c)),
        })
    }

    /// The tensions of the model at the point `face` of the box of `d`, proven on the branch
    /// of `d`: the point's pose box lies in `c(face) + E`, where `d` proves exactly one
    /// solution. `None`: not proven.
    fn branch_point(&self, face: &[f64; NP], d: &Direct) -> Option<[Interval; 6]> {
        let e = self.direct(&points(face), &d.zt)?;
        holds_at(d, face, &e.x).then_some(e.tau)
    }
}

/// The enclosure of the solution `d` of `d = c + Delta d` for every `c` and `Delta` in the
/// boxes given: with `beta = || |Delta| ||_inf < 1`, `||d|| <= ||c|| / (1 - beta)`, and the
/// iteration `d <- (c + Delta d) ∩ d` keeps it. `None`: `beta >= 1`.
fn fixed_point(c: &[Interval; 6], delta: &[[Interval; 6]; 6]) -> Option<[Interval; 6]> {
    let beta = delta
        .iter()
        .map(|row| row.iter().fold(pt(0.0), |s, x| s + pt(x.mag())).sup())
        .fold(0.0f64, f64::max);
    if !(beta < 1.0) {
        return None;
    }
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
    Some(d)
}

#[cfg(test)]
mod tests {
    use super::super::tests::{rng, sample};
    use super::super::*;
    use super::*;

    /// The paper's CC at (0, 1, 2) with the paper's bounds scaled by `s`, and the nominal
    /// pose function it borrows.
    fn with_model(s: f64, f: impl FnOnce(&Model)) {
        with_model_at([0.0, 1.0, 2.0], s, f)
    }

    /// The same at the position `c`.
    fn with_model_at(c: [f64; 3], s: f64, f: impl FnOnce(&Model)) {
        with_cc_at(&[3, 4, 5, 6, 7, 8], c, s, f)
    }

    /// The same for the CC `cc`.
    fn with_cc_at(cc: &[usize], c: [f64; 3], s: f64, f: impl FnOnce(&Model)) {
        let robot = example_robot();
        let opt = UncertainOptions::default();
        with_pose_model(&robot, &at_pose(c), cc, &opt.bounds.scaled(s), &opt, f).unwrap()
    }

    fn example_robot() -> Robot {
        Robot::load(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../examples/merlet2015-8cable.toml"
        ))
        .unwrap()
    }

    fn at_pose(c: [f64; 3]) -> Pose {
        Pose {
            position: c,
            rotation: Rotation::identity(),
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
                let ps = sample(&p, n % 2 == 0, &mut rnd);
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
                samples.push(sample(&p, false, &mut rnd));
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

    /// A measurement, not a check (`--ignored`): the float limit of the margin of the 4 valid
    /// CCs at (0, 1, 2), the scale of the bounds where the float worst case of some tension
    /// (over every model, any pose; [`Model::float_worst`]) reaches 0 or the float FK fails,
    /// by bisection, against the certified margins (docs/performance.md, `mono12`, `pose12`).
    #[test]
    #[ignore]
    fn float_limit_of_the_margin() {
        let robot = example_robot();
        let opt = UncertainOptions::default();
        for cc in MARGIN_CCS {
            let (lo, _) = float_limit(&robot, &at_pose([0.0, 1.0, 2.0]), cc, &opt, 1.0, 1e-6)
                .expect("a float limit above 1");
            eprintln!(
                "CC {cc:?}: float limit of the margin: scale {lo:.4} (worst tension {:.4} N there)",
                float_worst_at(&robot, &at_pose([0.0, 1.0, 2.0]), cc, &opt, lo)
            );
        }
    }

    /// The 4 CCs valid at (0, 1, 2).
    const MARGIN_CCS: [&[usize]; 4] = [
        &[3, 4, 5, 6, 7, 8],
        &[1, 2, 3, 4, 5, 6],
        &[1, 3, 4, 5, 6, 8],
        &[2, 3, 4, 5, 6, 7],
    ];

    /// The certified margin of the paper's CC at (0, 1, 2) is a bracket `[lo, hi]` (robust
    /// proven at `lo`, a witness at `hi`) holding the float limit of the margin computed here
    /// (the scale where the float worst case of some tension over every model reaches 0).
    #[test]
    fn the_margin_bracket_holds_the_float_limit() {
        let robot = example_robot();
        let pose = at_pose([0.0, 1.0, 2.0]);
        let opt = UncertainOptions::default();
        let cc = MARGIN_CCS[0];
        let (flo, fhi) = float_limit(&robot, &pose, cc, &opt, 1.0, 1e-5).unwrap();
        let r = uncertain_with_margin(&robot, &pose, cc, &opt).unwrap();
        let m = r.max_scale.unwrap();
        let hi = m.hi.expect("a witness above the float limit");
        eprintln!(
            "margin [{}, {hi}] (ball {:?}), float limit [{flo}, {fhi}]",
            m.lo, m.hi_ball
        );
        assert!(
            m.lo >= 1.0 && m.lo <= fhi,
            "{} above the float limit {fhi}",
            m.lo
        );
        assert!(hi >= flo, "{hi} below the float limit {flo}");
        let (ball, rot) = m.hi_ball.unwrap();
        assert!(ball > 0.0 && ball <= WITNESS_BALL && rot > 0.0 && rot < 0.5);
    }

    /// The paving's node linking on a root box that fails (the paper's CC at (0, 1, 2) with
    /// the bounds scaled by 1.75: no direct enclosure of the whole box): a first cover on one
    /// FK branch is found, and its hulls hold the pose and the tensions that floating point
    /// finds (Newton from the nominal pose) for sampled models of the box, corners included.
    #[test]
    fn a_failing_root_box_is_covered_on_the_nominal_branch() {
        with_model(1.75, |m| {
            assert!(
                m.direct(&m.root, &[0.0; NZ]).is_none(),
                "the root box passes at 1.75x: the test needs one that fails"
            );
            let pv = m
                .direct_pave(&[0.0; 6], 0.9, 64)
                .expect("a first cover on one branch within 64 enclosures");
            assert!(pv.boxes > 2);
            let mut rnd = rng(17);
            let mut checked = 0;
            for n in 0..200 {
                let ps = points(&sample(&m.root, n % 2 == 0, &mut rnd));
                let Some(z) = m.newton(&ps, &[0.0; NZ]) else {
                    continue;
                };
                let Ok(tau) = m.tensions(&points(&z), &ps) else {
                    continue;
                };
                checked += 1;
                for i in 0..6 {
                    assert!(
                        pv.x[i].inf() - 1e-9 <= z[i] && z[i] <= pv.x[i].sup() + 1e-9,
                        "sample {n}: pose {i} {} not in {:?}",
                        z[i],
                        pv.x[i]
                    );
                    let t = tau[i].mid();
                    assert!(
                        pv.tau[i].inf() - 1e-9 <= t && t <= pv.tau[i].sup() + 1e-9,
                        "sample {n}: tension {i} {t} not in {:?}",
                        pv.tau[i]
                    );
                }
            }
            assert!(checked > 150, "Newton converged on {checked} samples only");
        });
    }

    /// The slab enclosures (module `slab`) where the root box fails the direct test (the
    /// paper's CC at (0, 1, 2), the bounds scaled by 2 and 2.5): the root's slab is bisected
    /// along the effective scalars until each part passes, and every sampled model (corners
    /// included) that lies in a part has its float pose (Newton from the nominal pose) and its
    /// float tensions inside that part's enclosure.
    #[test]
    fn slab_enclosures_hold_the_sampled_models() {
        for (s, calls) in [(2.0, 120), (2.5, 600)] {
            with_model(s, |m| {
                assert!(
                    m.direct(&m.root, &[0.0; NZ]).is_none(),
                    "x{s}: the root passes"
                );
                let root = m.root_slab(&m.root).expect("the root's slab");
                let (mut todo, mut parts) = (vec![root], Vec::new());
                let mut n = 0;
                while let Some(sl) = todo.pop() {
                    n += 1;
                    assert!(n <= calls, "x{s}: no slab cover within {calls} enclosures");
                    if let Some(d) = m.direct_in(&m.root, &[0.0; NZ], Some(&sl)) {
                        parts.push((sl, d));
                        continue;
                    }
                    let c = sl.centre(&m.root);
                    let zt = m
                        .newton(&points(&c), &[0.0; NZ])
                        .expect("Newton at a centre");
                    let j = m.slab_split(&sl, &c, &zt).expect("a cable to split");
                    let (a, b) = sl.halves(j, &c);
                    todo.extend([a, b]);
                }
                let mut rnd = rng(29);
                let mut checked = 0;
                for k in 0..300 {
                    let ps = sample(&m.root, k % 3 == 0, &mut rnd);
                    let pi = points(&ps);
                    let Some(z) = m.newton(&pi, &[0.0; NZ]) else {
                        continue;
                    };
                    let Ok(tau) = m.tensions(&points(&z), &pi) else {
                        continue;
                    };
                    for (sl, d) in parts.iter().filter(|(sl, _)| sl.contains(&ps)) {
                        checked += 1;
                        let inside =
                            |x: &Interval, v: f64| x.inf() - 1e-9 <= v && v <= x.sup() + 1e-9;
                        for i in 0..6 {
                            assert!(
                                inside(&d.x[i], z[i]),
                                "x{s} sample {k}: pose {i} {} not in {:?} (slab {:?})",
                                z[i],
                                d.x[i],
                                sl.q
                            );
                            assert!(inside(&d.mu[i], z[6 + i]), "x{s} sample {k}: mu {i}");
                            let t = tau[i].mid();
                            assert!(
                                inside(&d.tau[i], t),
                                "x{s} sample {k}: tension {i} {t} not in {:?}",
                                d.tau[i]
                            );
                        }
                    }
                }
                assert!(checked > 200, "x{s}: {checked} checks only");
                assert!(parts.len() > 1, "x{s}: the root's slab passes");
            });
        }
    }

    /// The direct paving (positivity) of `m` within `budget` enclosures: boxes, lowest bounds
    /// and time, for the measurements below.
    fn print_paving(label: &str, m: &Model, budget: usize) {
        let t0 = std::time::Instant::now();
        let pv = m.direct_pave(&[0.0; 6], 0.9, budget);
        eprintln!(
            "{label} budget {budget}: {:?} ({:?})",
            pv.map(|v| (v.boxes, v.tau.map(|t| t.inf()))),
            t0.elapsed()
        );
    }

    /// A measurement (`--ignored`): the direct paving with the monotonicity test at (1, -0.4,
    /// 2) on the paper's circle and beside it, positivity only, for a few budgets.
    #[test]
    #[ignore]
    fn circle_point_paving() {
        // t = -pi/2 on the circle, then t = -pi/2 - 0.1 and - 0.2 (undecided in the CLI)
        let at = |t: f64| [1.0 + 0.4 * t.cos(), 0.4 * t.sin(), 2.0];
        let h = -std::f64::consts::FRAC_PI_2;
        for (c, budget) in [
            (at(h), 32),
            (at(h), 128),
            (at(h - 0.1), 128),
            (at(h - 0.2), 128),
        ] {
            with_model_at(c, 1.0, |m| print_paving(&format!("{c:?}"), m, budget));
        }
    }

    /// The early stop of a positivity paving (module `pave`) changes no outcome: at 1.75x
    /// the paper's bounds (a slab cover, then its refinement) the paving proves positivity
    /// with exactly the enclosures it needs with a large budget (the stop must not fire
    /// before), and not with one fewer.
    #[test]
    fn the_early_stop_keeps_every_provable_paving() {
        with_model(1.75, |m| {
            let proven = |budget: usize| {
                m.direct_pave(&[0.0; 6], 0.9, budget)
                    .filter(|v| v.tau.iter().all(|t| t.inf() > 0.0))
                    .map(|v| v.boxes)
            };
            let n = proven(256).expect("1.75x is proven (docs/performance/uncertain.md)");
            assert!(n > 1, "the root box alone proves it: nothing tested");
            assert_eq!(proven(n), Some(n));
            assert_eq!(proven(n - 1), None);
        });
    }

    /// A measurement (`--ignored`): the direct paving (positivity) of the paper's CC at (0, 1,
    /// 2) with the bounds scaled, for the margin's steps: boxes and lowest bounds.
    #[test]
    #[ignore]
    fn margin_scale_paving() {
        for s in [1.75, 2.0, 2.5] {
            for budget in [32, 128, 512] {
                with_model(s, |m| print_paving(&format!("scale {s}"), m, budget));
            }
        }
    }
}
