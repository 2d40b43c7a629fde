//! The equations of criterion 2: what is fixed for a CC at its nominal pose, the CGR
//! rotation `R(g)`, the pose-dependent expressions (`p_j`, the moments, gravity, `g.g`,
//! `d.d`), the 6-cable statics `M_S(X') t = F(X')` with its centred tension enclosure, and
//! the system of one subset.
//! May depend on: `error`, `interval`, `solve`, `robot`, `statics`.

use super::{SubccOptions, SubccSolution};
use crate::error::Result;
use crate::interval::{
    gauss_solve, iv, preconditioned_solve, pt, rel_width, IBox, IVec3, Interval,
};
use crate::robot::Robot;
use crate::solve::expr::{Builder, Expr, System};
use crate::statics::{balance_exprs, pose_geometry, Pose};

/// What is fixed for a CC at its nominal pose (cables in the CC's order).
#[derive(Debug, Clone)]
pub(crate) struct CcGeometry {
    pub cables: Vec<usize>,
    /// `c - a_j`, m.
    ca: Vec<IVec3>,
    /// `R B_j` at the nominal orientation, m.
    rb: Vec<IVec3>,
    /// `rho_j^2` and `rho_j`.
    pub(super) rho2: Vec<Interval>,
    pub rho: Vec<Interval>,
    /// `R G` and the force `f = m (0, 0, -g)`.
    rg: IVec3,
    f: IVec3,
    pub(super) c: [f64; 3],
    pub(super) rot: [[Interval; 3]; 3],
    /// Region: radius, `tan(theta_max/2)`.
    radius: f64,
    tan_half: Interval,
    /// Tension limits `(min, max)` of each cable of the CC, N (SPEC section 1).
    pub(super) limits: Vec<(f64, f64)>,
}

pub(super) fn cgr_rotate(g: &[Interval], v: &IVec3) -> IVec3 {
    // R(g) v = ((1 - g.g) v + 2 (g.v) g + 2 g x v) / (1 + g.g)
    let gg = g[0].sqr() + g[1].sqr() + g[2].sqr();
    let gv = g[0] * v[0] + g[1] * v[1] + g[2] * v[2];
    let one = pt(1.0);
    let two = pt(2.0);
    let s = one + gg;
    let a = one - gg;
    let cx = [
        g[1] * v[2] - g[2] * v[1],
        g[2] * v[0] - g[0] * v[2],
        g[0] * v[1] - g[1] * v[0],
    ];
    let mut out = [pt(0.0); 3];
    for i in 0..3 {
        out[i] = (a * v[i] + two * gv * g[i] + two * cx[i]) / s;
    }
    // every component of a rotated vector is at most |v| in magnitude
    let n = (v[0].sqr() + v[1].sqr() + v[2].sqr()).sqrt();
    let bound = iv(-n.sup(), n.sup());
    for o in out.iter_mut() {
        *o = o.intersection(bound);
    }
    out
}

impl CcGeometry {
    pub(super) fn new(
        robot: &Robot,
        pose: &Pose,
        cables: &[usize],
        opts: &SubccOptions,
    ) -> Result<CcGeometry> {
        let g = pose_geometry(robot, pose)?;
        let c = pose.position;
        let mut ca = vec![];
        let mut rb = vec![];
        let mut rho2 = vec![];
        let mut rho = vec![];
        for &j in cables {
            let a = robot.cables()[j - 1].anchor;
            ca.push([
                pt(c[0]) - pt(a[0]),
                pt(c[1]) - pt(a[1]),
                pt(c[2]) - pt(a[2]),
            ]);
            rb.push(g.rb[j - 1]);
            let d = g.d[j - 1];
            rho2.push(d[0].sqr() + d[1].sqr() + d[2].sqr());
            rho.push(g.rho[j - 1]);
        }
        let all_limits = robot.tension_limits();
        let limits = cables.iter().map(|&j| all_limits[j - 1]).collect();
        let rot = pose.rotation.matrix();
        let gc = robot.center_of_mass();
        let rg = crate::interval::mat3_vec(&rot, &[pt(gc[0]), pt(gc[1]), pt(gc[2])]);
        let w = pt(robot.mass()) * pt(robot.gravity());
        Ok(CcGeometry {
            cables: cables.to_vec(),
            ca,
            rb,
            rho2,
            rho,
            rg,
            f: [pt(0.0), pt(0.0), -w],
            c,
            rot,
            radius: opts.radius,
            tan_half: (pt(opts.max_rotation) / pt(2.0)).tan(),
            limits,
        })
    }

    /// The region box `[-R, R]^3 x [-T, T]^3` (T the upper end of `tan(theta_max/2)`).
    pub(super) fn region(&self) -> IBox {
        let (r, t) = (self.radius, self.tan_half.sup());
        IBox(vec![
            iv(-r, r),
            iv(-r, r),
            iv(-r, r),
            iv(-t, t),
            iv(-t, t),
            iv(-t, t),
        ])
    }

    /// True if the pose box `x` (6 components) is proven outside the region.
    pub(super) fn outside_region(&self, x: &[Interval]) -> bool {
        self.region_status(x) == Some(false)
    }

    /// The pose box `x` (`d`, `g`) proven inside the region (`Some(true)`), proven outside
    /// (`Some(false)`), or neither (`None`).
    pub(super) fn region_status(&self, x: &[Interval]) -> Option<bool> {
        let dd = x[0].sqr() + x[1].sqr() + x[2].sqr();
        let gg = x[3].sqr() + x[4].sqr() + x[5].sqr();
        let (r2, t2) = (pt(self.radius).sqr(), self.tan_half.sqr());
        if dd.inf() > r2.sup() || gg.inf() > t2.sup() {
            Some(false)
        } else if dd.sup() <= r2.inf() && gg.sup() <= t2.inf() {
            Some(true)
        } else {
            None
        }
    }

    /// Enclosure of the 6-cable unnormalised tensions `t = M_S(X')^-1 F(X')` over the pose
    /// box `x` (`d`, `g`), or `None` when the matrices are not proven regular.
    pub(super) fn six_cable_tensions(&self, x: &[Interval]) -> Option<[Interval; 6]> {
        let d = [x[0], x[1], x[2]];
        let g = [x[3], x[4], x[5]];
        let mut a = [[Interval::EMPTY; 6]; 6];
        for j in 0..6 {
            let q = cgr_rotate(&g, &self.rb[j]);
            let e = [
                self.ca[j][0] + d[0],
                self.ca[j][1] + d[1],
                self.ca[j][2] + d[2],
            ];
            let p = [e[0] + q[0], e[1] + q[1], e[2] + q[2]];
            let m = crate::interval::cross3(&q, &e);
            for r in 0..3 {
                a[r][j] = p[r];
                a[r + 3][j] = m[r];
            }
        }
        let qg = cgr_rotate(&g, &self.rg);
        let mf = crate::interval::cross3(&qg, &self.f);
        let b = [self.f[0], self.f[1], self.f[2], mf[0], mf[1], mf[2]];
        match gauss_solve(a, b) {
            Ok((t, _)) if t.iter().all(|x| rel_width(*x) <= 1e-3) => Some(t),
            Ok((t, _)) => match preconditioned_solve(&a, &b) {
                Ok(p) => Some(std::array::from_fn(|k| t[k].intersection(p[k]))),
                Err(_) => Some(t),
            },
            Err(_) => preconditioned_solve(&a, &b).ok(),
        }
    }

    /// An upper bound of every unnormalised tension over the region: from the vertical
    /// force balance `sum t_j p_jz = -m g` with every `t_j >= 0` and `p_jz < 0`,
    /// `t_j <= m g / |p_jz|`. `None` when some `p_jz` is not proven negative.
    pub(super) fn tension_bounds(&self) -> Vec<Option<f64>> {
        let reg = self.region();
        (0..6)
            .map(|j| {
                let q = cgr_rotate(&reg.0[3..6], &self.rb[j]);
                let pz = self.ca[j][2] + reg.0[2] + q[2];
                if pz.sup() < 0.0 {
                    Some(((-self.f[2]) / (-pz)).sup())
                } else {
                    None
                }
            })
            .collect()
    }

    /// The domain of the unnormalised tension `t_j = tau_j / rho_j` of cable `j` (of the CC)
    /// within its limits `min <= tau_j <= max`, capped by `tmax` (from
    /// [`Self::tension_bounds`]): an outer enclosure (every admissible `t_j` is in it; a
    /// solution found in it is checked against the limits by [`Self::within_limits`]).
    /// `None` when no tension is admissible (the cap is below the minimum).
    pub(super) fn tension_domain(&self, j: usize, tmax: Option<f64>) -> Option<Interval> {
        let (min, max) = self.limits[j];
        let lo = if min > 0.0 {
            (pt(min) / self.rho[j]).inf().max(0.0)
        } else {
            0.0
        };
        let mut hi = tmax.unwrap_or(f64::INFINITY);
        if max.is_finite() {
            hi = hi.min((pt(max) / self.rho[j]).sup());
        }
        (lo <= hi).then(|| iv(lo, hi))
    }

    /// Whether the tensions `tau` (N) of the cables `kept` (indices in the CC) are proven within
    /// their limits (`Some(true)`), proven outside (`Some(false)`), or neither (`None`).
    pub(super) fn within_limits(&self, kept: &[usize], tau: &[Interval]) -> Option<bool> {
        let mut proven = true;
        for (&j, t) in kept.iter().zip(tau) {
            let (min, max) = self.limits[j];
            if min == 0.0 && max == f64::INFINITY {
                continue; // the paper's model: t_j >= 0 is the solver's domain
            }
            if t.is_empty() || t.sup() < min || t.inf() > max {
                return Some(false);
            }
            if !(t.inf() >= min && t.sup() <= max) {
                proven = false;
            }
        }
        proven.then_some(true)
    }

    /// The expressions of the pose-dependent quantities in the variables `d = x_0..2`,
    /// `g = x_3..5` of `b`.
    pub(super) fn pose_exprs(&self, b: &mut Builder) -> PoseExprs {
        let d: Vec<Expr> = (0..3).map(|i| b.var(i)).collect();
        let g: Vec<Expr> = (3..6).map(|i| b.var(i)).collect();
        // R(g) v = Q v / s
        let gg = b.norm2(&g);
        let one = b.cst(1.0);
        let s = b.add(one, gg);
        let a = b.sub(one, gg);
        let rotate = |b: &mut Builder, v: &IVec3| -> [Expr; 3] {
            let vc: Vec<Expr> = v.iter().map(|x| b.cst_interval(*x)).collect();
            let gv = b.dot(&g, &vc);
            let gv2 = b.scale(2.0, gv);
            let gx = b.cross(&[g[0], g[1], g[2]], &[vc[0], vc[1], vc[2]]);
            let mut out = [one; 3];
            for i in 0..3 {
                let t1 = b.mul(a, vc[i]);
                let t2 = b.mul(gv2, g[i]);
                let t3 = b.scale(2.0, gx[i]);
                let num = b.add(t1, t2);
                let num = b.add(num, t3);
                out[i] = b.div(num, s);
            }
            out
        };
        let mut p = vec![];
        let mut m = vec![];
        for j in 0..6 {
            let qj = rotate(b, &self.rb[j]);
            let mut ej = [one; 3];
            let mut pj = [one; 3];
            for i in 0..3 {
                let c = b.cst_interval(self.ca[j][i]);
                ej[i] = b.add(c, d[i]);
                pj[i] = b.add(ej[i], qj[i]);
            }
            p.push(pj);
            // moment of the unnormalised column about C: q_j x p_j = q_j x e_j
            m.push(b.cross(&qj, &ej));
        }
        let qg = rotate(b, &self.rg);
        let fc: Vec<Expr> = self.f.iter().map(|x| b.cst_interval(*x)).collect();
        let mf = b.cross(&qg, &[fc[0], fc[1], fc[2]]);
        let dd = b.norm2(&d);
        PoseExprs {
            p,
            m,
            f: [fc[0], fc[1], fc[2]],
            mf,
            gg,
            dd,
        }
    }

    /// The system of subset `mask` (bit `k` set: the k-th cable of the CC is in `S'`).
    pub(super) fn system(&self, mask: u32) -> System {
        let kept: Vec<usize> = (0..6).filter(|k| mask & (1 << k) != 0).collect();
        let n = 6 + kept.len();
        let mut b = Builder::new(n);
        let PoseExprs {
            p,
            m,
            f,
            mf,
            gg,
            dd,
        } = self.pose_exprs(&mut b);
        let mut eqs = vec![];
        let mut ineqs = vec![];
        let len2: Vec<Expr> = (0..6)
            .map(|j| {
                let l = b.norm2(&p[j]);
                let r = b.cst_interval(self.rho2[j]);
                b.sub(l, r)
            })
            .collect();
        for &j in &kept {
            eqs.push(len2[j]);
        }
        let t: Vec<Expr> = (6..n).map(|i| b.var(i)).collect();
        // force balance, then the moment balance about C: sum t_j q_j x e_j = (R(g) R G) x f
        eqs.extend(balance_exprs(&mut b, &kept, &t, &p, f));
        eqs.extend(balance_exprs(&mut b, &kept, &t, &m, mf));
        // slack cables
        for j in 0..6 {
            if mask & (1 << j) == 0 {
                ineqs.push(len2[j]);
            }
        }
        // region
        let r2 = b.cst_interval(pt(self.radius).sqr());
        ineqs.push(b.sub(dd, r2));
        let t2 = b.cst_interval(self.tan_half.sqr());
        ineqs.push(b.sub(gg, t2));
        b.system(eqs, ineqs)
    }

    /// The answer's pose and tensions from a solver cell of subset `kept`.
    pub(super) fn solution(&self, kept: &[usize], cell: &IBox) -> SubccSolution {
        let x = &cell.0;
        let position = [
            pt(self.c[0]) + x[0],
            pt(self.c[1]) + x[1],
            pt(self.c[2]) + x[2],
        ];
        let cgr = [x[3], x[4], x[5]];
        let gn = (x[3].sqr() + x[4].sqr() + x[5].sqr()).sqrt();
        let angle = pt(2.0) * gn.atan();
        let distance = (x[0].sqr() + x[1].sqr() + x[2].sqr()).sqrt();
        // R' = R(g) R: column k of R' is R(g) applied to column k of R
        let mut rotation = [[pt(0.0); 3]; 3];
        for k in 0..3 {
            let col = cgr_rotate(&cgr, &[self.rot[0][k], self.rot[1][k], self.rot[2][k]]);
            for i in 0..3 {
                rotation[i][k] = col[i];
            }
        }
        let tensions = kept
            .iter()
            .enumerate()
            .map(|(i, &j)| x[6 + i] * self.rho[j])
            .collect();
        let lengths = (0..6)
            .map(|j| {
                let q = cgr_rotate(&cgr, &self.rb[j]);
                let p: Vec<Interval> = (0..3).map(|i| self.ca[j][i] + x[i] + q[i]).collect();
                (p[0].sqr() + p[1].sqr() + p[2].sqr()).sqrt()
            })
            .collect();
        SubccSolution {
            position,
            cgr,
            angle,
            distance,
            rotation,
            tensions,
            lengths,
            cell: cell.clone(),
        }
    }
}

/// The pose-dependent expressions: `p_j = b'_j - a_j`, the moments `m_j = q_j x e_j` of the
/// unnormalised columns, the force `f` and moment `mf` of gravity, `g.g` and `d.d`.
pub(super) struct PoseExprs {
    p: Vec<[Expr; 3]>,
    m: Vec<[Expr; 3]>,
    f: [Expr; 3],
    mf: [Expr; 3],
    gg: Expr,
    dd: Expr,
}

/// The 6-cable statics `M_S(X') t = F(X')` as expressions of the pose (`d`, `g`), for the
/// centred enclosure of the tensions ([`Statics::tensions`]).
pub(crate) struct Statics<'a> {
    pub(super) geo: &'a CcGeometry,
    /// Outputs: the 36 entries of `M_S` (column-major: column j is `p_j ; m_j`), then `F`.
    sys: System,
}

impl<'a> Statics<'a> {
    pub(super) fn new(geo: &'a CcGeometry) -> Self {
        let mut b = Builder::new(6);
        let e = geo.pose_exprs(&mut b);
        let mut out = vec![];
        for j in 0..6 {
            out.extend_from_slice(&e.p[j]);
            out.extend_from_slice(&e.m[j]);
        }
        out.extend_from_slice(&e.f);
        out.extend_from_slice(&e.mf);
        Statics {
            geo,
            sys: b.system(out, vec![]),
        }
    }

    /// Enclosure of the unnormalised 6-cable tensions `t(X')` for every pose `X'` of the
    /// box `x` (`d`, `g`); `None` when the matrices are not proven regular.
    ///
    /// Centred form. With `x0 = mid x`, `t0` the float solution at `x0` and `C` a float
    /// inverse of `M_S(x0)`: for every `X'` in `x`, `e = t(X') - t0` solves
    /// `C M_S(X') e = C r(X')` with `r(X) = F(X) - M_S(X) t0`, and by the mean-value theorem
    /// `r(X') ∈ r(x0) + J_r(x)(X' - x0)`, `J_r = dF/dX - sum_j t0_j dM_j/dX` enclosed on `x`
    /// by automatic differentiation; so `e` lies in the interval Gauss solution of
    /// `(C M_S(x)) e = C r(x0) + (C J_r(x))(x - x0)`. The result is intersected with the
    /// direct enclosure (both hold).
    pub(crate) fn tensions(&self, x: &[Interval]) -> Option<[Interval; 6]> {
        let direct = self.geo.six_cable_tensions(x);
        let x0: Vec<f64> = x.iter().map(|v| v.mid()).collect();
        let xi: Vec<Interval> = x0.iter().map(|&v| pt(v)).collect();
        let v0 = self.sys.eval_equations(&xi);
        let m0: Vec<Vec<f64>> = (0..6)
            .map(|r| (0..6).map(|j| v0[6 * j + r].mid()).collect())
            .collect();
        let Some(c) = crate::interval::float_inverse(&m0) else {
            return direct;
        };
        let f0: Vec<f64> = (36..42).map(|k| v0[k].mid()).collect();
        let t0: Vec<f64> = (0..6)
            .map(|i| (0..6).map(|k| c[i][k] * f0[k]).sum())
            .collect();
        // r(x0), enclosed
        let mut r0 = [pt(0.0); 6];
        for r in 0..6 {
            let mut s = v0[36 + r];
            for j in 0..6 {
                s -= v0[6 * j + r] * pt(t0[j]);
            }
            r0[r] = s;
        }
        let mut vals = Vec::new();
        self.sys.eval_all(x, &mut vals);
        let outs = self.sys.equations();
        let jac = self.sys.jacobian_with(&vals, outs);
        // J_r, rows r, columns k
        let mut jr = [[pt(0.0); 6]; 6];
        for r in 0..6 {
            for k in 0..6 {
                let mut s = jac[36 + r][k];
                for j in 0..6 {
                    s -= pt(t0[j]) * jac[6 * j + r][k];
                }
                jr[r][k] = s;
            }
        }
        let mx: Vec<Interval> = outs.iter().map(|e| vals[e.index()]).collect();
        let mut cm = [[pt(0.0); 6]; 6];
        let mut rhs = [pt(0.0); 6];
        let dx: Vec<Interval> = (0..6).map(|k| x[k] - pt(x0[k])).collect();
        for i in 0..6 {
            for j in 0..6 {
                let mut s = pt(0.0);
                for l in 0..6 {
                    s += pt(c[i][l]) * mx[6 * j + l];
                }
                cm[i][j] = s;
            }
            let mut s = pt(0.0);
            for l in 0..6 {
                s += pt(c[i][l]) * r0[l];
            }
            for k in 0..6 {
                let mut cj = pt(0.0);
                for l in 0..6 {
                    cj += pt(c[i][l]) * jr[l][k];
                }
                s += cj * dx[k];
            }
            rhs[i] = s;
        }
        let centred = gauss_solve(cm, rhs)
            .ok()
            .map(|(e, _)| -> [Interval; 6] { std::array::from_fn(|k| pt(t0[k]) + e[k]) });
        match (direct, centred) {
            (Some(a), Some(b)) => {
                let t: [Interval; 6] = std::array::from_fn(|k| a[k].intersection(b[k]));
                if t.iter().any(|v| v.is_empty()) {
                    // both enclose the same real solution: cannot happen; be safe
                    Some(b)
                } else {
                    Some(t)
                }
            }
            (a, b) => a.or(b),
        }
    }
}
