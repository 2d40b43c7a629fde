//! The system of one CC with its bounds: the residual, its Jacobians, the float Newton,
//! the two-stage parametric Krawczyk enclosures and the relaxation (see the module
//! documentation of [`super`]).

use super::NominalFn;
use crate::error::Result;
use crate::interval::{cross3, dot3, float_inverse, mid_rows, norm3, pt, pt3, IVec3, Interval};

/// Number of unknowns: position offset (3), rotation offset (3), scaled tensions (6).
pub(super) const NZ: usize = 12;
/// Number of parameters: 7 per cable of the CC, then the carrier's parameters.
pub(super) const NP: usize = 44;
/// Slot of the path parameter `t` in the parameter vector (`u` on a surface).
pub(super) const T: usize = 42;
/// Slot of a surface's second parameter `v` (degenerate on a path and at a pose).
pub(super) const V: usize = 43;
/// The carrier's parameter slots.
pub(super) const CARRIER: [usize; 2] = [T, V];

/// The system of one CC with its bounds (see the module documentation).
#[derive(Clone)]
pub(super) struct Model<'a> {
    pub(super) cables: Vec<usize>,
    pub(super) anchors: [[f64; 3]; 6],
    pub(super) attach: [[f64; 3]; 6],
    pub(super) r0: [[Interval; 3]; 3],
    pub(super) com: [f64; 3],
    /// `-m g`, the z component of the gravity force.
    pub(super) fz: Interval,
    pub(super) nominal: &'a NominalFn<'a>,
    pub(super) root: [Interval; NP],
    pub(super) ball: f64,
    pub(super) rot: f64,
    /// The relaxed system (see [`decide`]): the parameters are the effective length errors
    /// `q_j` (slot `7j + 6`) and the column perturbations `Delta_j` (slots `7j..7j + 6`),
    /// and the geometry is the nominal one.
    pub(super) relaxed: bool,
    /// `drho` (the real lengths' bound, for the tensions of the relaxed system).
    pub(super) dlen: f64,
}

/// Quantities shared by the residual and the Jacobians at `(z, p)`.
pub(super) struct Geo {
    /// `c - a_j`.
    pub(super) ca: [IVec3; 6],
    /// `R b_j`.
    pub(super) r: [IVec3; 6],
    /// `R0 E_k b_j`: derivative of `R b_j` in `delta_k`.
    pub(super) rk: [[IVec3; 3]; 6],
    /// `v_j = c + R b_j - a_j`.
    pub(super) v: [IVec3; 6],
    /// `rho_j + eps_j`.
    pub(super) rho: [Interval; 6],
    /// `d rho_j / d t` and `d rho_j / d v` (nominal length along the carrier).
    pub(super) drho: [Interval; 6],
    pub(super) drhov: [Interval; 6],
    /// `R` (columns used for the attachment derivatives).
    pub(super) rmat: [[Interval; 3]; 3],
    /// `R G` and its derivatives.
    pub(super) rg: IVec3,
    pub(super) rgk: [IVec3; 3],
    /// `dc0 / dt` and `dc0 / dv`.
    pub(super) dc0: IVec3,
    pub(super) dc0v: IVec3,
}

pub(super) type Mat3 = [[Interval; 3]; 3];

/// A tension enclosure proven positive: non-empty (an empty interval, whose lower end is
/// `+inf`, would pass a bare `inf() > 0` test) with a positive lower end.
pub(super) fn proven_positive(t: &Interval) -> bool {
    !t.is_empty() && t.inf() > 0.0
}

pub(super) fn mat_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j])
    })
}

pub(super) fn mat_vec(a: &Mat3, v: &IVec3) -> IVec3 {
    std::array::from_fn(|i| a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2])
}

pub(super) fn add(a: &IVec3, b: &IVec3) -> IVec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub(super) fn sub(a: &IVec3, b: &IVec3) -> IVec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `E(delta) = Rz Ry Rx` and its three partial derivatives.
pub(super) fn rotation_offset(d: &[Interval; 3]) -> (Mat3, [Mat3; 3]) {
    let (z, o) = (pt(0.0), pt(1.0));
    let (sa, ca) = (d[0].sin(), d[0].cos());
    let (sb, cb) = (d[1].sin(), d[1].cos());
    let (sc, cc) = (d[2].sin(), d[2].cos());
    let rx = [[o, z, z], [z, ca, -sa], [z, sa, ca]];
    let rx_ = [[z, z, z], [z, -sa, -ca], [z, ca, -sa]];
    let ry = [[cb, z, sb], [z, o, z], [-sb, z, cb]];
    let ry_ = [[-sb, z, cb], [z, z, z], [-cb, z, -sb]];
    let rz = [[cc, -sc, z], [sc, cc, z], [z, z, o]];
    let rz_ = [[-sc, -cc, z], [cc, -sc, z], [z, z, z]];
    let e = mat_mul(&rz, &mat_mul(&ry, &rx));
    let e1 = mat_mul(&rz, &mat_mul(&ry, &rx_));
    let e2 = mat_mul(&rz, &mat_mul(&ry_, &rx));
    let e3 = mat_mul(&rz_, &mat_mul(&ry, &rx));
    (e, [e1, e2, e3])
}

/// `(Y A)_{i,c}` for the rows `b..b + 6` of `a` (zero entries skipped): the product of a
/// float preconditioner row with an interval column.
pub(super) fn y_col(
    y: &[Vec<f64>],
    i: usize,
    a: &[[Interval; NP]],
    b: usize,
    c: usize,
) -> Interval {
    let mut s = pt(0.0);
    for l in 0..6 {
        let x = a[b + l][c];
        if x != pt(0.0) {
            s += pt(y[i][l]) * x;
        }
    }
    s
}

/// `(I - Y J)_{i,j}` for the 6x6 block of `jz` at rows `b..` and columns `c..`.
pub(super) fn i_minus_yj(
    y: &[Vec<f64>],
    i: usize,
    j: usize,
    jz: &[[Interval; NZ]; NZ],
    b: usize,
    c: usize,
) -> Interval {
    let mut a = if i == j { pt(1.0) } else { pt(0.0) };
    for l in 0..6 {
        a -= pt(y[i][l]) * jz[b + l][c + j];
    }
    a
}

/// `zt` with its block of 6 unknowns at `b..` projected onto the box `x` (a point of `x`,
/// the centre of an expansion whose segments must stay in `x`).
pub(super) fn centred(zt: &[f64; NZ], x: &[Interval; 6], b: usize) -> [f64; NZ] {
    let mut z = *zt;
    for k in 0..6 {
        z[b + k] = z[b + k].clamp(x[k].inf(), x[k].sup());
    }
    z
}

pub(super) fn mids<const N: usize>(x: &[Interval; N]) -> [f64; N] {
    std::array::from_fn(|k| x[k].mid())
}

pub(super) fn points<const N: usize>(x: &[f64; N]) -> [Interval; N] {
    std::array::from_fn(|k| pt(x[k]))
}

/// A proven enclosure of the unique solution over a parameter box.
pub(super) struct Enclosure {
    pub(super) z: [Interval; NZ],
    /// `Y J_p(z~, P)` midpoints: the float sensitivity `-dz/dp`.
    pub(super) sens: Vec<[f64; NP]>,
    /// Float solution at the box centre.
    pub(super) zt: [f64; NZ],
}

/// Why an enclosure failed.
pub(super) enum EncloseFailure {
    /// Newton diverged or the Jacobian is singular in floating point.
    NoFloatSolution,
    /// The Krawczyk test did not pass (box too wide for the linearisation); the float
    /// sensitivities at the centre.
    NotContracted(Vec<[f64; NP]>),
    /// No real pose in the ball for these parameters.
    OutsideBall,
}

impl<'a> Model<'a> {
    pub(super) fn geo(&self, z: &[Interval; NZ], p: &[Interval; NP]) -> Result<Geo> {
        let (c0, dc0, dc0v) = (self.nominal)(p[T], p[V])?;
        let c = [c0[0] + z[0], c0[1] + z[1], c0[2] + z[2]];
        let (e, ek) = rotation_offset(&[z[3], z[4], z[5]]);
        let rmat = mat_mul(&self.r0, &e);
        let r0ek: [Mat3; 3] = std::array::from_fn(|k| mat_mul(&self.r0, &ek[k]));
        let g = pt3(self.com);
        let rg = mat_vec(&rmat, &g);
        let rgk = std::array::from_fn(|k| mat_vec(&r0ek[k], &g));
        let mut geo = Geo {
            ca: [[Interval::EMPTY; 3]; 6],
            r: [[Interval::EMPTY; 3]; 6],
            rk: [[[Interval::EMPTY; 3]; 3]; 6],
            v: [[Interval::EMPTY; 3]; 6],
            rho: [Interval::EMPTY; 6],
            drho: [Interval::EMPTY; 6],
            drhov: [Interval::EMPTY; 6],
            rmat,
            rg,
            rgk,
            dc0,
            dc0v,
        };
        for j in 0..6 {
            let q = 7 * j;
            let (a, b, eps) = if self.relaxed {
                (pt3(self.anchors[j]), pt3(self.attach[j]), pt(0.0))
            } else {
                (
                    [
                        pt(self.anchors[j][0]) + p[q],
                        pt(self.anchors[j][1]) + p[q + 1],
                        pt(self.anchors[j][2]) + p[q + 2],
                    ],
                    [
                        pt(self.attach[j][0]) + p[q + 3],
                        pt(self.attach[j][1]) + p[q + 4],
                        pt(self.attach[j][2]) + p[q + 5],
                    ],
                    p[q + 6],
                )
            };
            // Nominal length along the path and its derivative in t.
            let dn = sub(
                &add(&c0, &mat_vec(&self.r0, &pt3(self.attach[j]))),
                &pt3(self.anchors[j]),
            );
            let rn = norm3(&dn);
            geo.rho[j] = rn + eps;
            geo.drho[j] = dot3(&dn, &dc0) / rn;
            geo.drhov[j] = dot3(&dn, &dc0v) / rn;
            geo.r[j] = mat_vec(&rmat, &b);
            geo.rk[j] = std::array::from_fn(|k| mat_vec(&r0ek[k], &b));
            geo.ca[j] = sub(&c, &a);
            geo.v[j] = add(&geo.ca[j], &geo.r[j]);
        }
        Ok(geo)
    }

    pub(super) fn residual(
        &self,
        g: &Geo,
        z: &[Interval; NZ],
        p: &[Interval; NP],
    ) -> [Interval; NZ] {
        let mut h = [pt(0.0); NZ];
        for j in 0..6 {
            h[j] = (dot3(&g.v[j], &g.v[j]) - g.rho[j].sqr()) * pt(0.5);
        }
        let mut m = [pt(0.0); 3];
        let mut f = [pt(0.0); 3];
        for j in 0..6 {
            let mu = z[6 + j];
            let mj = cross3(&g.r[j], &g.ca[j]);
            for k in 0..3 {
                f[k] += mu * g.v[j][k];
                m[k] += mu * mj[k];
            }
        }
        let fg = [pt(0.0), pt(0.0), self.fz];
        let mg = cross3(&g.rg, &fg);
        for k in 0..3 {
            h[6 + k] = f[k] - fg[k];
            h[9 + k] = m[k] - mg[k];
        }
        if self.relaxed {
            for j in 0..6 {
                let q = 7 * j;
                h[j] += p[q + 6] * pt(0.5);
                for k in 0..3 {
                    h[6 + k] += z[6 + j] * p[q + k];
                    h[9 + k] += z[6 + j] * p[q + 3 + k];
                }
            }
        }
        h
    }

    /// `dh / dz` (rows: 6 FK, 3 force, 3 moment; columns: dc, delta, mu).
    pub(super) fn jac_z(
        &self,
        g: &Geo,
        z: &[Interval; NZ],
        p: &[Interval; NP],
    ) -> [[Interval; NZ]; NZ] {
        let zero = pt(0.0);
        let mut jz = [[zero; NZ]; NZ];
        let fg = [zero, zero, self.fz];
        let musum = (0..6).fold(zero, |s, j| s + z[6 + j]);
        for j in 0..6 {
            for l in 0..3 {
                jz[j][l] = g.v[j][l];
            }
            for k in 0..3 {
                jz[j][3 + k] = dot3(&g.v[j], &g.rk[j][k]);
            }
        }
        for l in 0..3 {
            jz[6 + l][l] = musum;
        }
        // d/d(dc_l) of sum mu_j r_j x (c - a_j) = sum mu_j r_j x e_l.
        let mut sr = [zero; 3];
        for j in 0..6 {
            for k in 0..3 {
                sr[k] += z[6 + j] * g.r[j][k];
            }
        }
        // r x e_x = (0, r_z, -r_y), r x e_y = (-r_z, 0, r_x), r x e_z = (r_y, -r_x, 0)
        let rxe = |r: &IVec3| -> [IVec3; 3] {
            [
                [zero, r[2], -r[1]],
                [-r[2], zero, r[0]],
                [r[1], -r[0], zero],
            ]
        };
        let srx = rxe(&sr);
        for l in 0..3 {
            for k in 0..3 {
                jz[9 + k][l] = srx[l][k];
            }
        }
        for kk in 0..3 {
            let mut df = [zero; 3];
            let mut dm = [zero; 3];
            for j in 0..6 {
                let mu = z[6 + j];
                let cm = cross3(&g.rk[j][kk], &g.ca[j]);
                for k in 0..3 {
                    df[k] += mu * g.rk[j][kk][k];
                    dm[k] += mu * cm[k];
                }
            }
            let dg = cross3(&g.rgk[kk], &fg);
            for k in 0..3 {
                jz[6 + k][3 + kk] = df[k];
                jz[9 + k][3 + kk] = dm[k] - dg[k];
            }
        }
        for j in 0..6 {
            let mj = cross3(&g.r[j], &g.ca[j]);
            for k in 0..3 {
                jz[6 + k][6 + j] = g.v[j][k];
                jz[9 + k][6 + j] = mj[k];
                if self.relaxed {
                    jz[6 + k][6 + j] += p[7 * j + k];
                    jz[9 + k][6 + j] += p[7 * j + 3 + k];
                }
            }
        }
        jz
    }

    /// `dh / dp` (rows as `jac_z`; columns: 7 per cable, then t).
    pub(super) fn jac_p(&self, g: &Geo, z: &[Interval; NZ]) -> Vec<[Interval; NP]> {
        let zero = pt(0.0);
        let mut jp = vec![[zero; NP]; NZ];
        for j in 0..6 {
            if self.relaxed {
                let q = 7 * j;
                jp[j][q + 6] = pt(0.5);
                for k in 0..6 {
                    jp[6 + k][q + k] = z[6 + j];
                }
                continue;
            }
            let q = 7 * j;
            let mu = z[6 + j];
            for l in 0..3 {
                // anchor coordinate l
                jp[j][q + l] = -g.v[j][l];
                jp[6 + l][q + l] = -mu;
                // d/da_l [r x (c - a)] = -(r x e_l)
                let mut e = [zero; 3];
                e[l] = pt(1.0);
                let rxe = cross3(&g.r[j], &e);
                for k in 0..3 {
                    jp[9 + k][q + l] = -(mu * rxe[k]);
                }
                // attachment coordinate l: d(R b)/d b_l = column l of R
                let col = [g.rmat[0][l], g.rmat[1][l], g.rmat[2][l]];
                jp[j][q + 3 + l] = dot3(&g.v[j], &col);
                let cm = cross3(&col, &g.ca[j]);
                for k in 0..3 {
                    jp[6 + k][q + 3 + l] = mu * col[k];
                    jp[9 + k][q + 3 + l] = mu * cm[k];
                }
            }
            jp[j][q + 6] = -g.rho[j];
        }
        // the carrier's parameters: dc0/dt, dc0/dv
        for (slot, dc0, drho) in [(T, &g.dc0, &g.drho), (V, &g.dc0v, &g.drhov)] {
            let mut musum = zero;
            let mut m = [zero; 3];
            for j in 0..6 {
                let mu = z[6 + j];
                jp[j][slot] = dot3(&g.v[j], dc0) - g.rho[j] * drho[j];
                musum += mu;
                let rc = cross3(&g.r[j], dc0);
                for k in 0..3 {
                    m[k] += mu * rc[k];
                }
            }
            for k in 0..3 {
                jp[6 + k][slot] = musum * dc0[k];
                jp[9 + k][slot] = m[k];
            }
        }
        jp
    }

    /// Float Newton on `h(., p) = 0` from `z0` (guides only).
    pub(super) fn newton(&self, p: &[Interval; NP], z0: &[f64; NZ]) -> Option<[f64; NZ]> {
        let mut z = *z0;
        for it in 0..30 {
            let zi = points(&z);
            let g = self.geo(&zi, p).ok()?;
            let h = self.residual(&g, &zi, p);
            let jz = self.jac_z(&g, &zi, p);
            let m = mid_rows(&jz);
            let y = float_inverse(&m)?;
            let hm = mids(&h);
            let mut step = 0.0f64;
            let mut scale = 0.0f64;
            for i in 0..NZ {
                let d: f64 = (0..NZ).map(|k| y[i][k] * hm[k]).sum();
                z[i] -= d;
                step = step.max(d.abs());
                scale = scale.max(z[i].abs());
            }
            if !z.iter().all(|x| x.is_finite()) {
                return None;
            }
            if step <= 1e-15 * (1.0 + scale) && it > 0 {
                break;
            }
        }
        Some(z)
    }

    /// Parametric Krawczyk over `p` (see the module documentation), from a float guess, in
    /// two stages: the pose `x` from the FK equations alone (they do not involve `mu`), then
    /// `mu` from the statics with the pose box of the first stage as a parameter. (One
    /// 12-dimensional step wraps the coupling of the tensions and the rotation and needs
    /// far smaller parameter boxes.)
    ///
    /// With `from_ball`, the pose stage starts from the ball ([`Model::contract_ball`]) and
    /// the result holds every solution in the ball; without, it is an epsilon-inflation
    /// around the float solution and proves one solution (for witnesses).
    pub(super) fn enclose(
        &self,
        p: &[Interval; NP],
        guess: &[f64; NZ],
        from_ball: bool,
    ) -> std::result::Result<Enclosure, EncloseFailure> {
        let pm: [Interval; NP] = points(&mids(p));
        let zt = self
            .newton(&pm, guess)
            .ok_or(EncloseFailure::NoFloatSolution)?;
        let sens = self
            .point_sensitivities(&pm, &zt)
            .ok_or(EncloseFailure::NoFloatSolution)?;
        let zti = points(&zt);
        // Fast path: a tight epsilon-inflation enclosure, which holds every solution of the
        // ball when the FK map is injective on the hull of the ball and the enclosure.
        let inflated = self.block(p, &pm, &zt, &zti, 0, None).ok().filter(|x| {
            let xb = self.ball_box();
            !from_ball
                || self.uniqueness_norm(&std::array::from_fn(|k| xb[k].convex_hull(x[k])), p) < 1.0
        });
        let x = if let Some(x) = inflated {
            x
        } else if from_ball {
            match self.contract_ball(p, &zt) {
                Ok(Some((x, _))) => x,
                Ok(None) => return Err(EncloseFailure::OutsideBall),
                Err(()) => return Err(EncloseFailure::NotContracted(sens)),
            }
        } else {
            return Err(EncloseFailure::NotContracted(sens));
        };
        let mut other = zti;
        other[..6].copy_from_slice(&x);
        let aff = self.affine(p, &pm, &zt, &x);
        // Both enclosures hold: the pose-box form is tighter on wide boxes, the affine one on
        // narrow boxes; intersect them.
        let plain = self.block(p, &pm, &zt, &other, 6, None);
        let lin = aff
            .as_ref()
            .map(|a| self.block(p, &pm, &zt, &other, 6, Some(a)));
        let mu: [Interval; 6] = match (plain, lin) {
            (Ok(a), Some(Ok(b))) => std::array::from_fn(|k| a[k].intersection(b[k])),
            (Ok(a), _) => a,
            (Err(_), Some(Ok(b))) => b,
            _ => return Err(EncloseFailure::NotContracted(sens)),
        };
        let z = std::array::from_fn(|k| if k < 6 { x[k] } else { mu[k - 6] });
        Ok(Enclosure { z, sens, zt })
    }

    /// Every FK solution in the ball, for every parameter in `p`: the parametric Krawczyk
    /// operator applied from the ball box `X_B` itself, `X <- X ∩ K(X, P)`, which keeps
    /// every zero of `X` (no uniqueness needed). `None`: the intersection is empty, no model
    /// of `p` has a real pose in the ball. The flag says whether `K(X) ⊂ int X` was reached
    /// (then the solution in the ball is unique).
    pub(super) fn contract_ball(
        &self,
        p: &[Interval; NP],
        zt: &[f64; NZ],
    ) -> std::result::Result<Option<([Interval; 6], bool)>, ()> {
        let pm: [Interval; NP] = points(&mids(p));
        let mut x = self.ball_box();
        let mut unique = false;
        let mut extra = 0;
        for _ in 0..40 {
            let inside = (0..6).all(|k| x[k].contains(zt[k]));
            let y: [f64; 6] = std::array::from_fn(|k| if inside { zt[k] } else { x[k].mid() });
            let mut zy = points(zt);
            for k in 0..6 {
                zy[k] = pt(y[k]);
            }
            let mut zx = zy;
            zx[..6].copy_from_slice(&x);
            let gx = self.geo(&zx, p).map_err(|_| ())?;
            let jx = self.jac_z(&gx, &zx, p);
            let m: Vec<Vec<f64>> = (0..6)
                .map(|i| (0..6).map(|j| jx[i][j].mid()).collect())
                .collect();
            let yinv = float_inverse(&m).ok_or(())?;
            let g0 = self.geo(&zy, &pm).map_err(|_| ())?;
            let h0 = self.residual(&g0, &zy, &pm);
            let gp = self.geo(&zy, p).map_err(|_| ())?;
            let jp = self.jac_p(&gp, &zy);
            let k: [Interval; 6] = std::array::from_fn(|i| {
                let mut s = pt(y[i]);
                for l in 0..6 {
                    s -= pt(yinv[i][l]) * h0[l];
                }
                for c in 0..NP {
                    if p[c].wid() == 0.0 {
                        continue;
                    }
                    s -= y_col(&yinv, i, &jp, 0, c) * (p[c] - pm[c]);
                }
                for j in 0..6 {
                    s += i_minus_yj(&yinv, i, j, &jx, 0, 0) * (x[j] - pt(y[j]));
                }
                s
            });
            if !unique && (0..6).all(|i| k[i].interior(x[i])) {
                unique = true;
            }
            let next: [Interval; 6] = std::array::from_fn(|i| x[i].intersection(k[i]));
            if next.iter().any(|v| v.is_empty()) {
                return Ok(None);
            }
            let shrink = (0..6)
                .map(|i| next[i].wid() / x[i].wid().max(1e-300))
                .fold(0.0f64, f64::max);
            x = next;
            if unique {
                extra += 1;
                if extra >= 2 || shrink > 0.9 {
                    break;
                }
            } else if shrink > 0.9 {
                break;
            }
        }
        Ok(Some((x, unique)))
    }

    /// The affine enclosure of the pose over `p`: `x(p) - x~ ∈ S (p - p~) + r` for every zero
    /// `x(p)` in `x`, where `x~` is the float solution `zt` (which need not lie in `x`). The
    /// expansion is centred at `x^c`, the projection of `x~` onto `x`, so that the segment
    /// from the centre to every zero stays in `x` (the mean-value theorem needs the Jacobian
    /// on it): `S = -mid(Y J_p(x^c, P))` and `r = -Y h(x^c, p~) - (Y J_p - mid)(P - p~) + (I -
    /// Y J_x(X, P))(X - x^c) + (x^c - x~)` (the Krawczyk inclusion at each `p`).
    pub(super) fn affine(
        &self,
        p: &[Interval; NP],
        pm: &[Interval; NP],
        zt: &[f64; NZ],
        x: &[Interval; 6],
    ) -> Option<(Vec<[f64; NP]>, [Interval; 6])> {
        let zc = centred(zt, x, 0);
        let zti = points(&zc);
        let g0 = self.geo(&zti, pm).ok()?;
        let h0 = self.residual(&g0, &zti, pm);
        let j0 = self.jac_z(&g0, &zti, pm);
        let m: Vec<Vec<f64>> = (0..6)
            .map(|i| (0..6).map(|j| j0[i][j].mid()).collect())
            .collect();
        let y = float_inverse(&m)?;
        let gp = self.geo(&zti, p).ok()?;
        let jp = self.jac_p(&gp, &zti);
        let mut zx = zti;
        zx[..6].copy_from_slice(x);
        let gx = self.geo(&zx, p).ok()?;
        let jx = self.jac_z(&gx, &zx, p);
        let mut s = vec![[0.0; NP]; 6];
        let mut r = [pt(0.0); 6];
        for i in 0..6 {
            let mut ri = pt(0.0);
            for l in 0..6 {
                ri -= pt(y[i][l]) * h0[l];
            }
            for c in 0..NP {
                if p[c].wid() == 0.0 {
                    continue;
                }
                let a = y_col(&y, i, &jp, 0, c);
                s[i][c] = -a.mid();
                ri -= (a - pt(a.mid())) * (p[c] - pm[c]);
            }
            for j in 0..6 {
                ri += i_minus_yj(&y, i, j, &jx, 0, 0) * (x[j] - zti[j]);
            }
            // back from the centre to x~
            r[i] = ri + (zti[i] - pt(zt[i]));
        }
        Some((s, r))
    }

    /// Krawczyk on one block of 6 unknowns (`b = 0`: pose from the FK rows; `b = 6`:
    /// tensions from the statics rows), the other block within `other` (its own block
    /// entries are ignored), parameters in `p`, around the float solution `zt` with its
    /// other block projected onto `other` (so that the expansion's segments stay in the boxes
    /// where the Jacobians are enclosed; written `z~` below):
    /// `K = z~_b - Y [h_b(z~, p~) + J_{b,p}(z~, P)(P - p~) + J_{b,o}(z~_b, O, P)(O - z~_o)] +
    /// (I - Y J_{b,b}(Z_b, O, P))(Z_b - z~_b)`, with every `Y J` formed before it meets its
    /// box. Returns the verified enclosure of the block.
    ///
    /// With `affine = (S, r)` (the other block is the pose, `x(p) - x~ ∈ S (p - p~) + r`,
    /// see [`Model::affine`]), the other-block term is `(Y J_{b,o} S)(P - p~) + (Y J_{b,o}) r`:
    /// the tensions' dependence on the parameters through the pose is then first-order
    /// tight instead of spread over the pose box.
    pub(super) fn block(
        &self,
        p: &[Interval; NP],
        pm: &[Interval; NP],
        zt: &[f64; NZ],
        other: &[Interval; NZ],
        b: usize,
        affine: Option<&(Vec<[f64; NP]>, [Interval; 6])>,
    ) -> std::result::Result<[Interval; 6], ()> {
        let zt0 = zt;
        let o = 6 - b; // the other block's first index
        let zc = centred(zt, &std::array::from_fn(|k| other[o + k]), o);
        let zt = &zc;
        let zti = points(zt);
        let g0 = self.geo(&zti, pm).map_err(|_| ())?;
        let h0 = self.residual(&g0, &zti, pm);
        let jz0 = self.jac_z(&g0, &zti, pm);
        let m: Vec<Vec<f64>> = (0..6)
            .map(|i| (0..6).map(|j| jz0[b + i][b + j].mid()).collect())
            .collect();
        let y = float_inverse(&m).ok_or(())?;
        // parameter term at z~
        let gp = self.geo(&zti, p).map_err(|_| ())?;
        let jp = self.jac_p(&gp, &zti);
        // other-block term over (z~_b, O, P)
        let mut zo = zti;
        zo[o..o + 6].copy_from_slice(&other[o..o + 6]);
        let go = self.geo(&zo, p).map_err(|_| ())?;
        let jo = self.jac_z(&go, &zo, p);
        let mut base = [pt(0.0); 6];
        for i in 0..6 {
            let mut s = pt(0.0);
            for l in 0..6 {
                s += pt(y[i][l]) * h0[b + l];
            }
            // Y J_{b,o}, row i
            let yjo: [Interval; 6] = std::array::from_fn(|k| {
                (0..6).fold(pt(0.0), |acc, l| acc + pt(y[i][l]) * jo[b + l][o + k])
            });
            for k in 0..NP {
                if p[k].wid() == 0.0 {
                    continue;
                }
                let mut a = y_col(&y, i, &jp, b, k);
                if let Some((sx, _)) = affine {
                    for q in 0..6 {
                        if sx[q][k] != 0.0 {
                            a += yjo[q] * pt(sx[q][k]);
                        }
                    }
                }
                s += a * (p[k] - pm[k]);
            }
            if let Some((_, r)) = affine {
                // the affine form is relative to the float solution `zt0`, the
                // expansion to the centre: x - x^c = (x - x~) + (x~ - x^c)
                for k in 0..6 {
                    s += yjo[k] * (r[k] + (pt(zt0[o + k]) - zti[o + k]));
                }
                base[i] = s;
                continue;
            }
            for k in 0..6 {
                let d = other[o + k] - zti[o + k];
                if d.wid() == 0.0 && d == pt(0.0) {
                    continue;
                }
                let mut a = pt(0.0);
                for l in 0..6 {
                    a += pt(y[i][l]) * jo[b + l][o + k];
                }
                s += a * d;
            }
            base[i] = s;
        }
        // epsilon-inflation around z~_b (the parametric Krawczyk test)
        let yb: [f64; 6] = std::array::from_fn(|i| zt[b + i]);
        let z = crate::solve::param_krawczyk::inflate(
            &yb,
            &base,
            |z| {
                let mut zz = *other;
                zz[b..b + 6].copy_from_slice(z);
                let g = self.geo(&zz, p).ok()?;
                let jz = self.jac_z(&g, &zz, p);
                Some(
                    (0..6)
                        .map(|i| (0..6).map(|j| i_minus_yj(&y, i, j, &jz, b, b)).collect())
                        .collect(),
                )
            },
            10,
        )
        .ok_or(())?;
        Ok(std::array::from_fn(|i| z[i]))
    }

    /// Step 1: `||I - Y J_x(U, P)||_inf`, below 1 proves at most one FK solution in the
    /// box `U` of `(dc, delta)` for every parameter in `p`.
    pub(super) fn uniqueness_norm(&self, region: &[Interval; 6], p: &[Interval; NP]) -> f64 {
        let z: [Interval; NZ] = std::array::from_fn(|i| if i < 6 { region[i] } else { pt(0.0) });
        let g = match self.geo(&z, p) {
            Ok(g) => g,
            Err(_) => return f64::INFINITY,
        };
        let jz = self.jac_z(&g, &z, p);
        let m: Vec<Vec<f64>> = (0..6)
            .map(|i| (0..6).map(|j| jz[i][j].mid()).collect())
            .collect();
        let y = match float_inverse(&m) {
            Some(y) => y,
            None => return f64::INFINITY,
        };
        let mut norm = 0.0f64;
        for i in 0..6 {
            let mut s = pt(0.0);
            for j in 0..6 {
                s += pt(i_minus_yj(&y, i, j, &jz, 0, 0).mag());
            }
            norm = norm.max(s.sup());
        }
        norm
    }

    /// Uniqueness of the real FK solution in the ball for every model of `p`: the norm test
    /// on `X_B`, the path parameter bisected up to `depth` times where it fails.
    pub(super) fn unique_in_ball(&self, p: &[Interval; NP], depth: usize) -> bool {
        if self.uniqueness_norm(&self.ball_box(), p) < 1.0 {
            return true;
        }
        if depth == 0 || p[T].wid() == 0.0 {
            return false;
        }
        let (lo, hi) = (p[T].inf(), p[T].sup());
        let mid = 0.5 * (lo + hi);
        let (mut a, mut b) = (*p, *p);
        a[T] = crate::interval::iv(lo, mid);
        b[T] = crate::interval::iv(mid, hi);
        self.unique_in_ball(&a, depth - 1) && self.unique_in_ball(&b, depth - 1)
    }

    /// The ball box `X_B` of `(dc, delta)`.
    pub(super) fn ball_box(&self) -> [Interval; 6] {
        let b = crate::interval::iv(-self.ball, self.ball);
        let r = crate::interval::iv(-self.rot, self.rot);
        std::array::from_fn(|i| if i < 3 { b } else { r })
    }

    /// Tensions `tau_j = mu_j (rho_j + eps_j)` over an enclosure.
    pub(super) fn tensions(&self, e: &[Interval; NZ], p: &[Interval; NP]) -> Result<[Interval; 6]> {
        let (c0, _, _) = (self.nominal)(p[T], p[V])?;
        Ok(std::array::from_fn(|j| {
            let q = 7 * j;
            let dn = sub(
                &add(&c0, &mat_vec(&self.r0, &pt3(self.attach[j]))),
                &pt3(self.anchors[j]),
            );
            let eps = if self.relaxed {
                crate::interval::iv(-self.dlen, self.dlen)
            } else {
                p[q + 6]
            };
            e[6 + j] * (norm3(&dn) + eps)
        }))
    }

    /// The boxes of the relaxed system's parameters over the ball and the real parameter
    /// box `p` (its path parameter included): for every real model in `p` and every pose in
    /// the ball, the FK equation of cable `j` is the nominal one plus `q_j / 2` and its
    /// statics column the nominal one plus `Delta_j`, with `q_j` and `Delta_j` in them.
    pub(super) fn relaxation(&self, p: &[Interval; NP]) -> Result<[Interval; NP]> {
        let xb = self.ball_box();
        let (c0, _, _) = (self.nominal)(p[T], p[V])?;
        let c = [c0[0] + xb[0], c0[1] + xb[1], c0[2] + xb[2]];
        let (e, _) = rotation_offset(&[xb[3], xb[4], xb[5]]);
        let rmat = mat_mul(&self.r0, &e);
        let mut out = [pt(0.0); NP];
        out[T] = p[T];
        out[V] = p[V];
        for j in 0..6 {
            let q = 7 * j;
            let alpha = [p[q], p[q + 1], p[q + 2]];
            let beta = [p[q + 3], p[q + 4], p[q + 5]];
            let eps = p[q + 6];
            let (an, bn) = (pt3(self.anchors[j]), pt3(self.attach[j]));
            let rb = mat_vec(&rmat, &bn);
            let v = sub(&add(&c, &rb), &an);
            let rbeta = mat_vec(&rmat, &beta);
            let d = sub(&rbeta, &alpha);
            let rho = norm3(&sub(&add(&c0, &mat_vec(&self.r0, &bn)), &an));
            // |v + d|^2 - (rho + eps)^2 = |v|^2 - rho^2 + q
            out[q + 6] = pt(2.0) * dot3(&v, &d) + (d[0].sqr() + d[1].sqr() + d[2].sqr())
                - pt(2.0) * rho * eps
                - eps.sqr();
            // (R b) x (c - a) - (R B) x (c - A) = (R beta) x (c - A - alpha) - (R B) x alpha
            let m1 = cross3(&rbeta, &sub(&sub(&c, &an), &alpha));
            let m2 = cross3(&rb, &alpha);
            for k in 0..3 {
                out[q + k] = d[k];
                out[q + 3 + k] = m1[k] - m2[k];
            }
        }
        Ok(out)
    }
}
