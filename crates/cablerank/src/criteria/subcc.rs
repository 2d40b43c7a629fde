//! Criterion 2 (SPEC section 4): for a CC `S` valid at a nominal pose, with the lengths
//! `rho_j` of its cables fixed at their nominal values, is there a pose near the nominal
//! one where only a proper subset `S'` of the cables holds the platform (each of `S'` at its
//! length, in equilibrium with non-negative tensions, every other cable of `S` slack)?
//!
//! # Formulation
//! Unknowns (`6 + |S'|`): the displacement `d = c' - c` (m), the Cayley–Gibbs–Rodrigues
//! (CGR) vector `g` of the rotation `R' R^T` (dimensionless) and the unnormalised tensions
//! `t_j = tau_j / rho_j` (N/m) of the cables of `S'`. With `q_j = R(g) R B_j` and
//! `p_j = c + d + q_j - a_j` (`= b'_j - a_j`):
//! - lengths: `p_j . p_j - rho_j^2 = 0` for `j` in `S'`;
//! - equilibrium (SPEC: `W_S' tau = F`, `u_j = p_j / rho_j`): `sum t_j p_j = f` and
//!   `sum t_j q_j x (c + d - a_j) = (R(g) R G) x f` (using `q_j x q_j = 0`), `f = m (0,0,-g)`;
//! - `t_j >= 0` (the variable's domain), slack: `p_j . p_j - rho_j^2 <= 0` for `j` in
//!   `S \ S'`;
//! - region: `d . d <= R^2` and `g . g <= tan^2(theta_max / 2)`.
//!
//! # Rotation parametrisation
//! `R(g) = ((1 - g.g) I + 2 g g^T + 2 [g]x) / (1 + g.g)` is the rotation of angle `theta` about
//! the unit axis `n` for `g = tan(theta/2) n`: every rotation of angle `< pi` has exactly
//! one CGR vector, the map is rational (no trigonometry, no singularity near the identity)
//! and `|g| = tan(theta/2)` is increasing on `[0, pi)`, so `theta <= theta_max` (for
//! `theta_max < pi`) is exactly `|g| <= tan(theta_max/2)`. The bound is an interval constant
//! (inari's `tan`, outward): a solution is reported only if `g.g <= tan^2` is proven for the
//! lower end, a box excluded only if `g.g > tan^2` is proven for the upper end. The region in
//! the `g` coordinates is a ball of radius `~theta_max/2`, the box `[-T, T]^3` around it.
//!
//! # Method
//! 1. Prune for all subsets at once: over a box of poses in the region, the 6-cable
//!    system `M_S(X') t = F(X')` is solved with interval Gaussian elimination. If every
//!    matrix in the enclosure is regular and every `t_j > 0`, no subset has a solution in
//!    the box: an equilibrium of `S'` padded with zeros would solve the 6-cable system,
//!    whose only solution has no zero. The region is bisected (a bounded number of times);
//!    the boxes left go on to step 2.
//! 2. Per subset, the same enclosure also excludes a box where a dropped cable's 6-cable
//!    tension is proven nonzero, or a kept one's proven negative, and it narrows the
//!    tensions of the kept cables (they are the 6-cable tensions); then the general solver
//!    (`solve::solver`: this contractor, HC4 and Krawczyk, smear bisection) decides the box:
//!    no solution, a zero proven by Krawczyk with every inequality checked on it, or
//!    undecided. The slack inequalities are what rules out the 5-cable equilibrium found
//!    near a zero-tension boundary (it needs the dropped cable longer than `rho_j`).
//!
//! May depend on: `error`, `interval`, `solve`, `robot`, `statics`.

use crate::error::{Error, Result, Source};
use crate::interval::{
    gauss_solve, iv, preconditioned_solve, pt, rel_width, IBox, IVec3, Interval,
};
use crate::robot::Robot;
use crate::solve::expr::{Builder, Expr, System};
use crate::solve::hc4::{Contractor, Fixpoint, Hc4, Newton, Outcome, Sequence};
use crate::solve::solver::{LargestFirst, SolveStatus, Solver, SolverOptions};
use crate::statics::{self, check_cc, configurations, pose_geometry, Pose, Status};
use std::time::{Duration, Instant};

/// Options of criterion 2.
#[derive(Debug, Clone, Copy)]
pub struct SubccOptions {
    /// Radius of the ball of positions around the nominal one, m (default 0.03).
    pub radius: f64,
    /// Largest rotation angle of `R' R^T`, rad (default 0.1; less than pi).
    pub max_rotation: f64,
    /// Box budget of the solver, per subset (default 200000).
    pub max_boxes: usize,
    /// Box budget of the shared pruning step (default 256).
    pub prune_boxes: usize,
    /// Time limit per subset (default: none).
    pub time_limit: Option<Duration>,
}

impl Default for SubccOptions {
    fn default() -> Self {
        SubccOptions {
            radius: 0.03,
            max_rotation: 0.1,
            max_boxes: 200_000,
            prune_boxes: 256,
            time_limit: None,
        }
    }
}

impl SubccOptions {
    fn check(&self) -> Result<()> {
        if !(self.radius.is_finite() && self.radius >= 0.0) {
            return Err(Error::argument(
                "--radius",
                format!(
                    "expected a non-negative radius in metres, found {}",
                    self.radius
                ),
            ));
        }
        if !(self.max_rotation.is_finite() && self.max_rotation >= 0.0 && self.max_rotation < 3.0) {
            return Err(Error::argument(
                "--max-rotation",
                format!(
                    "expected an angle in radians in [0, 3), found {}",
                    self.max_rotation
                ),
            ));
        }
        if self.max_boxes == 0 {
            return Err(Error::argument(
                "--max-boxes",
                "expected a positive number of boxes, found 0",
            ));
        }
        Ok(())
    }
}

/// The answer for one subset.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SubsetResult {
    /// Certified: no pose of the region is a solution.
    NoSolution,
    /// At least one solution is certified (existence and uniqueness in a small box).
    Solution,
    /// Neither: some boxes are left undecided and no solution was proven.
    Undecided,
}

impl SubsetResult {
    pub fn as_str(&self) -> &'static str {
        match self {
            SubsetResult::NoSolution => "no_solution",
            SubsetResult::Solution => "solution",
            SubsetResult::Undecided => "undecided",
        }
    }
}

/// The verdict for a CC.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Every subset certified without solution in the region.
    Safe,
    /// Some subset has a certified solution.
    Unsafe,
    /// No solution proven, but some subset undecided.
    Undecided,
}

impl Verdict {
    pub fn as_str(&self) -> &'static str {
        match self {
            Verdict::Safe => "safe",
            Verdict::Unsafe => "unsafe",
            Verdict::Undecided => "undecided",
        }
    }
}

/// A certified sub-CC solution: the system has exactly one solution in the solver's
/// uniqueness box, and it lies in the boxes below, which satisfy every inequality.
#[derive(Debug, Clone)]
pub struct SubccSolution {
    /// Position of `C`, world frame, m.
    pub position: [Interval; 3],
    /// CGR vector of `R' R^T`.
    pub cgr: [Interval; 3],
    /// Rotation angle of `R' R^T`, rad (`2 atan |g|`).
    pub angle: Interval,
    /// Distance `|c' - c|`, m.
    pub distance: Interval,
    /// Orientation `R'` (row-major).
    pub rotation: [[Interval; 3]; 3],
    /// Tensions `tau_j`, N, one per cable of the subset (same order).
    pub tensions: Vec<Interval>,
    /// Lengths `|b'_j - a_j|` of every cable of the CC at the solution, m (same order as
    /// the CC's cables): equal to `rho_j` for the subset, at most `rho_j` for the others.
    pub lengths: Vec<Interval>,
    /// The solver's box `(d, g, t)`.
    pub cell: IBox,
}

/// A box of the region left undecided.
#[derive(Debug, Clone)]
pub struct UndecidedRegion {
    /// Positions, world frame, m.
    pub position: [Interval; 3],
    /// CGR vectors.
    pub cgr: [Interval; 3],
    pub reason: String,
}

/// The answer for one subset `S'`.
#[derive(Debug, Clone)]
pub struct SubsetAnswer {
    /// Cables of `S'`, numbered from 1.
    pub cables: Vec<usize>,
    pub result: SubsetResult,
    pub solutions: Vec<SubccSolution>,
    pub undecided: Vec<UndecidedRegion>,
    /// Solver cells processed (0 when the shared pruning decided).
    pub boxes: usize,
    pub status: SolveStatus,
}

/// Criterion 2 for one CC.
#[derive(Debug, Clone)]
pub struct CcSubcc {
    /// Cables of the CC, numbered from 1.
    pub cables: Vec<usize>,
    pub verdict: Verdict,
    /// Nominal lengths `rho_j`, m, in the order of `cables`.
    pub lengths: Vec<Interval>,
    /// The 62 subsets, by size then lexicographically.
    pub subsets: Vec<SubsetAnswer>,
    /// Boxes of the shared pruning step, and how many were left for the solver.
    pub prune_boxes: usize,
    pub prune_left: usize,
    /// Wall-clock time, s.
    pub seconds: f64,
}

/// Criterion 2 for every valid CC at a pose.
#[derive(Debug, Clone)]
pub struct SubccReport {
    pub pose: Pose,
    pub radius: f64,
    pub max_rotation: f64,
    pub configurations: Vec<CcSubcc>,
}

// ---------------------------------------------------------------------------------------
// Geometry of the CC, shared by the pruning, the contractor and the systems.

/// What is fixed for a CC at its nominal pose (cables in the CC's order).
#[derive(Debug, Clone)]
pub(crate) struct CcGeometry {
    pub cables: Vec<usize>,
    /// `c - a_j`, m.
    ca: Vec<IVec3>,
    /// `R B_j` at the nominal orientation, m.
    rb: Vec<IVec3>,
    /// `rho_j^2` and `rho_j`.
    rho2: Vec<Interval>,
    pub rho: Vec<Interval>,
    /// `R G` and the force `f = m (0, 0, -g)`.
    rg: IVec3,
    f: IVec3,
    c: [f64; 3],
    rot: [[Interval; 3]; 3],
    /// Region: radius, `tan(theta_max/2)`.
    radius: f64,
    tan_half: Interval,
}

fn cgr_rotate(g: &[Interval], v: &IVec3) -> IVec3 {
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
    fn new(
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
        })
    }

    /// The region box `[-R, R]^3 x [-T, T]^3` (T the upper end of `tan(theta_max/2)`).
    fn region(&self) -> IBox {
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
    fn outside_region(&self, x: &[Interval]) -> bool {
        let dd = x[0].sqr() + x[1].sqr() + x[2].sqr();
        let gg = x[3].sqr() + x[4].sqr() + x[5].sqr();
        dd.inf() > pt(self.radius).sqr().sup() || gg.inf() > self.tan_half.sqr().sup()
    }

    /// Enclosure of the 6-cable unnormalised tensions `t = M_S(X')^-1 F(X')` over the pose
    /// box `x` (`d`, `g`), or `None` when the matrices are not proven regular.
    fn six_cable_tensions(&self, x: &[Interval]) -> Option<[Interval; 6]> {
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
    fn tension_bounds(&self) -> Vec<Option<f64>> {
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

    /// The expressions of the pose-dependent quantities in the variables `d = x_0..2`,
    /// `g = x_3..5` of `b`.
    fn pose_exprs(&self, b: &mut Builder) -> PoseExprs {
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
    fn system(&self, mask: u32) -> System {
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
        // force balance
        for i in 0..3 {
            let terms: Vec<Expr> = kept
                .iter()
                .zip(&t)
                .map(|(&j, &tj)| b.mul(tj, p[j][i]))
                .collect();
            let s = b.sum(&terms);
            eqs.push(b.sub(s, f[i]));
        }
        // moment balance about C: sum t_j q_j x e_j = (R(g) R G) x f
        for i in 0..3 {
            let terms: Vec<Expr> = kept
                .iter()
                .zip(&t)
                .map(|(&j, &tj)| b.mul(tj, m[j][i]))
                .collect();
            let s = b.sum(&terms);
            eqs.push(b.sub(s, mf[i]));
        }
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
    fn solution(&self, kept: &[usize], cell: &IBox) -> SubccSolution {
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
struct PoseExprs {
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
    geo: &'a CcGeometry,
    /// Outputs: the 36 entries of `M_S` (column-major: column j is `p_j ; m_j`), then `F`.
    sys: System,
}

impl<'a> Statics<'a> {
    fn new(geo: &'a CcGeometry) -> Self {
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

/// The statics contractor of one subset: on the pose part of a cell, the 6-cable tensions
/// must vanish for the dropped cables and equal the kept cables' tensions (when `M_S` is
/// proven regular on the cell; otherwise it does nothing).
struct StaticsCtc<'a> {
    statics: &'a Statics<'a>,
    mask: u32,
}

impl Contractor for StaticsCtc<'_> {
    fn contract(&mut self, b: &mut IBox) -> Outcome {
        if self.statics.geo.outside_region(&b.0[..6]) {
            return Outcome::Empty;
        }
        let Some(t) = self.statics.tensions(&b.0[..6]) else {
            return Outcome::Nonempty;
        };
        let mut v = 6;
        for j in 0..6 {
            if self.mask & (1 << j) == 0 {
                // A dropped cable: the padded equilibrium has t_j = 0.
                if !t[j].contains(0.0) {
                    return Outcome::Empty;
                }
            } else {
                let nt = b.0[v].intersection(t[j]);
                if nt.is_empty() {
                    return Outcome::Empty;
                }
                b.0[v] = nt;
                v += 1;
            }
        }
        Outcome::Nonempty
    }
}

/// A pose box left by the shared pruning, with its 6-cable tension enclosure.
struct Left {
    pose: IBox,
    t: Option<[Interval; 6]>,
}

/// Step 1: bisect the region until each box is proven free of sub-CC solutions for every
/// subset (regular `M_S`, all 6-cable tensions positive) or the budget is spent.
fn prune(statics: &Statics, budget: usize) -> (Vec<Left>, usize) {
    let geo = statics.geo;
    let region = geo.region();
    let scale: Vec<f64> = region.0.iter().map(|x| x.wid().max(1e-300)).collect();
    let mut stack = vec![region.clone()];
    let mut left = vec![];
    let mut boxes = 0;
    while let Some(b) = stack.pop() {
        if geo.outside_region(&b.0) {
            continue;
        }
        boxes += 1;
        let t = statics.tensions(&b.0);
        if let Some(t) = &t {
            if t.iter().all(|x| x.inf() > 0.0) {
                continue;
            }
        }
        if boxes + stack.len() >= budget || b.max_width() == 0.0 {
            left.push(Left { pose: b, t });
            continue;
        }
        // split the widest relative component
        let k = (0..6)
            .max_by(|&i, &j| (b.0[i].wid() / scale[i]).total_cmp(&(b.0[j].wid() / scale[j])))
            .unwrap();
        let (l, r) = b.bisect(k);
        stack.push(l);
        stack.push(r);
    }
    (left, boxes)
}

/// Every non-empty proper subset of the 6 cables as a bit mask, by size then
/// lexicographically.
fn subsets() -> Vec<u32> {
    let mut v: Vec<u32> = (1..63).collect();
    v.sort_by_key(|m| {
        let bits: Vec<u32> = (0..6).filter(|k| m & (1 << k) != 0).collect();
        (m.count_ones(), bits)
    });
    v
}

/// Criterion 2 for one subset, from the boxes left by the pruning.
fn solve_subset(
    statics: &Statics,
    mask: u32,
    left: &[Left],
    tmax: &[Option<f64>],
    opts: &SubccOptions,
) -> SubsetAnswer {
    let geo = statics.geo;
    let kept: Vec<usize> = (0..6).filter(|k| mask & (1 << k) != 0).collect();
    let cables: Vec<usize> = kept.iter().map(|&k| geo.cables[k]).collect();
    // Boxes where this subset is still possible.
    let possible: Vec<&Left> = left
        .iter()
        .filter(|l| match &l.t {
            None => true,
            Some(t) => (0..6).all(|j| {
                if mask & (1 << j) == 0 {
                    t[j].contains(0.0)
                } else {
                    t[j].sup() >= 0.0
                }
            }),
        })
        .collect();
    if possible.is_empty() {
        return SubsetAnswer {
            cables,
            result: SubsetResult::NoSolution,
            solutions: vec![],
            undecided: vec![],
            boxes: 0,
            status: SolveStatus::Complete,
        };
    }
    let sys = geo.system(mask);
    let tdom: Vec<Interval> = kept
        .iter()
        .map(|&j| iv(0.0, tmax[j].unwrap_or(f64::INFINITY)))
        .collect();
    let mut domain = geo.region();
    domain.0.extend(tdom.iter().copied());
    let cells: Vec<IBox> = possible
        .iter()
        .map(|l| {
            let mut c = l.pose.clone();
            for (i, &j) in kept.iter().enumerate() {
                let mut x = tdom[i];
                if let Some(t) = &l.t {
                    x = x.intersection(t[j]);
                }
                c.0.push(x);
            }
            c
        })
        .filter(|c| !c.is_empty())
        .collect();
    let ceil: Vec<f64> = domain
        .0
        .iter()
        .map(|x| {
            if x.wid().is_finite() {
                0.05 * x.wid()
            } else {
                1.0
            }
        })
        .collect();
    let ctc = Sequence(vec![
        Box::new(StaticsCtc { statics, mask }),
        Box::new(Fixpoint::new(Hc4::new(&sys))),
        Box::new(Newton::new(&sys, ceil)),
    ]);
    // Bisection: the widest component relative to the region (and tension range). On
    // these systems it needs several times fewer cells than the smear heuristic, whose
    // Jacobian-weighted impacts favour the tensions.
    let scale = domain
        .0
        .iter()
        .map(|x| {
            if x.wid().is_finite() && x.wid() > 0.0 {
                x.wid()
            } else {
                1.0
            }
        })
        .collect();
    let mut solver = Solver::new(
        &sys,
        Box::new(ctc),
        SolverOptions {
            max_boxes: opts.max_boxes,
            time_limit: opts.time_limit,
            min_width_rel: 1e-9,
            ..Default::default()
        },
    )
    .with_bisector(Box::new(LargestFirst { scale }));
    let res = solver.solve_cells(domain, cells);
    let solutions: Vec<SubccSolution> = res
        .solutions
        .iter()
        .map(|s| geo.solution(&kept, &s.enclosure))
        .collect();
    let undecided: Vec<UndecidedRegion> = res
        .undecided
        .iter()
        .map(|u| UndecidedRegion {
            position: [
                pt(geo.c[0]) + u.cell.0[0],
                pt(geo.c[1]) + u.cell.0[1],
                pt(geo.c[2]) + u.cell.0[2],
            ],
            cgr: [u.cell.0[3], u.cell.0[4], u.cell.0[5]],
            reason: u.reason.describe(),
        })
        .collect();
    let result = if !solutions.is_empty() {
        SubsetResult::Solution
    } else if res.status == SolveStatus::Complete {
        SubsetResult::NoSolution
    } else {
        SubsetResult::Undecided
    };
    SubsetAnswer {
        cables,
        result,
        solutions,
        undecided,
        boxes: res.boxes,
        status: res.status,
    }
}

/// Criterion 2 for a CC already known valid at the pose.
fn subcc_valid(
    robot: &Robot,
    pose: &Pose,
    cables: &[usize],
    opts: &SubccOptions,
) -> Result<CcSubcc> {
    let start = Instant::now();
    let geo = CcGeometry::new(robot, pose, cables, opts)?;
    let statics = Statics::new(&geo);
    let (left, prune_boxes) = prune(&statics, opts.prune_boxes);
    let tmax = geo.tension_bounds();
    let subsets: Vec<SubsetAnswer> = subsets()
        .into_iter()
        .map(|m| solve_subset(&statics, m, &left, &tmax, opts))
        .collect();
    let verdict = if subsets.iter().any(|s| s.result == SubsetResult::Solution) {
        Verdict::Unsafe
    } else if subsets.iter().all(|s| s.result == SubsetResult::NoSolution) {
        Verdict::Safe
    } else {
        Verdict::Undecided
    };
    Ok(CcSubcc {
        cables: cables.to_vec(),
        verdict,
        lengths: geo.rho.clone(),
        subsets,
        prune_boxes,
        prune_left: left.len(),
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// Criterion 2 for the CC `cables` (6 cables numbered from 1) at `pose`. The CC must be
/// proven valid at the pose (otherwise an `InvalidConfiguration` error says why).
pub fn subcc(robot: &Robot, pose: &Pose, cables: &[usize], opts: &SubccOptions) -> Result<CcSubcc> {
    super::reach::require_unlimited(robot, "criterion 2")?;
    opts.check()?;
    let cc = check_cc(robot, cables, "--cc")?;
    let t = statics::tensions(robot, pose, &cc)?;
    if t.status != Status::Valid {
        return Err(Error::InvalidConfiguration {
            origin: Source::Argument("--cc".into()),
            problem: format!(
                "criterion 2 needs a CC valid at the pose; {:?} is {} at {pose}{}",
                cc,
                t.status.as_str(),
                t.reason.map(|r| format!(" ({r})")).unwrap_or_default()
            ),
        });
    }
    subcc_valid(robot, pose, &cc, opts)
}

/// Criterion 2 for every CC proven valid at `pose`, in lexicographic order.
pub fn subcc_all(robot: &Robot, pose: &Pose, opts: &SubccOptions) -> Result<SubccReport> {
    super::reach::require_unlimited(robot, "criterion 2")?;
    opts.check()?;
    let all = configurations(robot, pose)?;
    let mut out = vec![];
    for t in all.iter().filter(|t| t.status == Status::Valid) {
        out.push(subcc_valid(robot, pose, &t.cables, opts)?);
    }
    Ok(SubccReport {
        pose: *pose,
        radius: opts.radius,
        max_rotation: opts.max_rotation,
        configurations: out,
    })
}

/// The largest radius for which a CC is safe, enclosed: `lo <= R* <= hi`, where `R*` is
/// the smallest `|c' - c|` of a sub-CC solution with rotation angle at most
/// `max_rotation` (the CC is safe for every radius below `R*`).
#[derive(Debug, Clone)]
pub struct SafeRadius {
    /// Proven: the CC is safe at radius `lo` (0 when no radius was proven safe).
    pub lo: f64,
    /// Proven: a certified solution lies within `hi`; `None` when none was found up to
    /// the cap (then, if `lo == cap`, the CC is safe up to the cap).
    pub hi: Option<f64>,
    /// The cap asked for, m.
    pub cap: f64,
    /// True when `hi - lo <= tol` or the CC is proven safe at the cap.
    pub certified: bool,
    /// Criterion-2 runs made.
    pub runs: usize,
    pub reason: Option<String>,
}

/// [`SafeRadius`] of the CC `cables` at `pose`, by bisection on the radius between proven
/// verdicts: a *safe* run at `r` proves `R* > r` (so `lo = r`); an *unsafe* run proves
/// `R* <= hi`, with `hi` the largest distance in its solution's box; an undecided run
/// narrows the search interval but proves nothing (the enclosure stays as proven).
pub fn safe_radius(
    robot: &Robot,
    pose: &Pose,
    cables: &[usize],
    opts: &SubccOptions,
    cap: f64,
    tol: f64,
) -> Result<SafeRadius> {
    if !(cap.is_finite() && cap > 0.0) {
        return Err(Error::argument(
            "--safe-radius-cap",
            format!("expected a positive radius in metres, found {cap}"),
        ));
    }
    if !(tol.is_finite() && tol > 0.0) {
        return Err(Error::argument(
            "--safe-radius-tol",
            format!("expected a positive tolerance in metres, found {tol}"),
        ));
    }
    let run = |r: f64| -> Result<CcSubcc> {
        subcc(robot, pose, cables, &SubccOptions { radius: r, ..*opts })
    };
    let closest = |c: &CcSubcc| -> Option<f64> {
        c.subsets
            .iter()
            .flat_map(|s| s.solutions.iter())
            .map(|s| s.distance.sup())
            .min_by(|a, b| a.total_cmp(b))
    };
    let mut runs = 1;
    let first = run(cap)?;
    let mut lo = 0.0;
    let mut hi: Option<f64> = None;
    let mut reason = None;
    match first.verdict {
        Verdict::Safe => {
            return Ok(SafeRadius {
                lo: cap,
                hi: None,
                cap,
                certified: true,
                runs,
                reason: None,
            })
        }
        Verdict::Unsafe => hi = closest(&first),
        Verdict::Undecided => reason = Some(format!("undecided at radius {cap}")),
    }
    let mut upper = hi.unwrap_or(cap);
    while upper - lo > tol && runs < 64 {
        let r = 0.5 * (lo + upper);
        runs += 1;
        let c = run(r)?;
        match c.verdict {
            Verdict::Safe => lo = r,
            Verdict::Unsafe => {
                let h = closest(&c).unwrap_or(r);
                hi = Some(hi.map_or(h, |x: f64| x.min(h)));
                upper = h.min(r);
            }
            Verdict::Undecided => {
                reason = Some(format!("undecided at radius {r}"));
                upper = r;
            }
        }
    }
    let certified = hi.map(|h| h - lo <= tol).unwrap_or(false);
    if !certified && reason.is_none() {
        reason =
            Some("no solution was certified below the cap, and the cap is not proven safe".into());
    }
    Ok(SafeRadius {
        lo,
        hi,
        cap,
        certified,
        runs,
        reason: if certified { None } else { reason },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cgr_rotation_is_a_rotation_of_the_right_angle() {
        let g = [pt(0.01), pt(-0.02), pt(0.03)];
        let v = [pt(1.0), pt(2.0), pt(-0.5)];
        let w = cgr_rotate(&g, &v);
        let n0 = (v[0].sqr() + v[1].sqr() + v[2].sqr()).sqrt();
        let n1 = (w[0].sqr() + w[1].sqr() + w[2].sqr()).sqrt();
        assert!(n1.contains(n0.mid()) && n1.wid() < 1e-12);
        // angle between v and R v for v perpendicular to the axis is 2 atan |g|
        let gf = [0.01f64, -0.02, 0.03];
        let gn = (gf[0] * gf[0] + gf[1] * gf[1] + gf[2] * gf[2]).sqrt();
        let perp = [gf[1], -gf[0], 0.0]; // perpendicular to g
        let rp = cgr_rotate(&g, &[pt(perp[0]), pt(perp[1]), pt(perp[2])]);
        let dot = rp[0] * pt(perp[0]) + rp[1] * pt(perp[1]) + rp[2] * pt(perp[2]);
        let nn = perp[0] * perp[0] + perp[1] * perp[1];
        let ang = (dot.mid() / nn).acos();
        assert!((ang - 2.0 * gn.atan()).abs() < 1e-9);
    }

    #[test]
    fn sixty_two_subsets() {
        let s = subsets();
        assert_eq!(s.len(), 62);
        assert_eq!(s[0], 1);
        assert!(s.windows(2).all(|w| w[0].count_ones() <= w[1].count_ones()));
    }
}
