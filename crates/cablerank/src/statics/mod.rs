//! Statics at a pose: poses and orientations, inverse kinematics, the wrench matrix of a
//! set of cables, certified tensions of a 6-cable configuration and the enumeration of
//! every configuration (SPEC sections 1 and 2), and the equilibrium as expressions of the
//! general solver (`balance_exprs`). May depend on: `interval`, `solve`, `robot`.

mod polynomials;
mod pose;

pub use polynomials::{
    cc_polynomials, cc_polynomials_matrix, cc_rotation_derivatives, CcPolynomials,
    CcRotationDerivatives, Condition,
};
pub use pose::{Pose, Rotation};

use crate::error::{Error, Result, Source};
use crate::interval::{
    add3, cross3, gauss_solve, mat3_vec, norm3, preconditioned_solve, pt, pt3, sign, sub3, IVec3,
    Interval,
};
use crate::robot::Robot;
use crate::solve::expr::{Builder, Expr};

/// Three rows of an equilibrium as expressions: `sum_j t[j] rows[kept[j]][k] - rhs[k]`
/// (`k = 0..3`), `t[j]` the tension variable of the taut cable `kept[j]`; the force balance
/// (`rows` the cable vectors, `rhs` the weight) or the moment balance.
pub(crate) fn balance_exprs(
    b: &mut Builder,
    kept: &[usize],
    t: &[Expr],
    rows: &[[Expr; 3]],
    rhs: [Expr; 3],
) -> [Expr; 3] {
    std::array::from_fn(|k| {
        let terms: Vec<Expr> = kept
            .iter()
            .zip(t)
            .map(|(&i, &ti)| b.mul(ti, rows[i][k]))
            .collect();
        let s = b.sum(&terms);
        b.sub(s, rhs[k])
    })
}

/// Geometry of every cable at one pose, shared by all configurations at that pose.
#[derive(Debug, Clone)]
pub struct PoseGeometry {
    /// `R B_i`: attachment relative to `C`, world axes, m.
    pub rb: Vec<IVec3>,
    /// `b_i - a_i`: from the anchor to the attachment, m (the cable pulls along `-d_i`... no:
    /// the platform is pulled towards the anchor; the wrench column uses `u_i` as in SPEC).
    pub d: Vec<IVec3>,
    /// Cable lengths `rho_i = |b_i - a_i|`, m.
    pub rho: Vec<Interval>,
    /// Unnormalised wrench columns `(b_i - a_i ; R B_i x (b_i - a_i))` (SPEC: `M_S`).
    pub col: Vec<[Interval; 6]>,
    /// The external wrench `F = (m g_vec ; R G x m g_vec)`, N and N m, moments about `C`.
    pub wrench: [Interval; 6],
    /// Tension limits `(tau_min, tau_max)` of every cable, N (SPEC section 1).
    pub limits: Vec<(f64, f64)>,
}

/// Which tension limit of a cable (SPEC section 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Limit {
    /// `tau_min` (0 by default: the cable must pull).
    Min,
    /// `tau_max` (none by default).
    Max,
}

impl Limit {
    pub fn as_str(&self) -> &'static str {
        match self {
            Limit::Min => "min",
            Limit::Max => "max",
        }
    }
}

/// Orientation-dependent but position-independent data: `R B_i`, `R G` and `F`'s force.
pub(crate) fn rotated_attachments(robot: &Robot, rot: &Rotation) -> Vec<IVec3> {
    rotated_attachments_matrix(robot, &rot.matrix())
}

/// `R B_i` for an enclosure `r` of the rotation matrix (every rotation in it).
pub(crate) fn rotated_attachments_matrix(robot: &Robot, r: &[[Interval; 3]; 3]) -> Vec<IVec3> {
    robot
        .cables()
        .iter()
        .map(|c| mat3_vec(r, &pt3(c.attachment)))
        .collect()
}

/// The gravity wrench `F` for orientation `rot` (SPEC section 1).
pub fn gravity_wrench(robot: &Robot, rot: &Rotation) -> [Interval; 6] {
    gravity_wrench_matrix(robot, &rot.matrix())
}

/// The gravity wrench `F` for an enclosure `r` of the rotation matrix.
pub fn gravity_wrench_matrix(robot: &Robot, r: &[[Interval; 3]; 3]) -> [Interval; 6] {
    let w = pt(robot.mass()) * pt(robot.gravity());
    let f: IVec3 = [pt(0.0), pt(0.0), -w];
    let rg = mat3_vec(r, &pt3(robot.center_of_mass()));
    let m = cross3(&rg, &f);
    [f[0], f[1], f[2], m[0], m[1], m[2]]
}

/// Inverse kinematics and wrench columns at `pose`, with the checks every analysis needs:
/// the pose lies within the frame (horizontal bounding box of the anchors), no attachment
/// coincides with its anchor, and every anchor is strictly above its attachment point (the
/// robot is suspended there: no cable can pull downward).
pub fn pose_geometry(robot: &Robot, pose: &Pose) -> Result<PoseGeometry> {
    pose.check_within_frame(robot)?;
    pose_geometry_matrix(robot, pose, &pose.rotation.matrix())
}

/// [`pose_geometry`] at the position of `pose` for every rotation in the enclosure `r` of
/// the rotation matrix (the frame check is the caller's): the columns, lengths and wrench
/// enclose those of every such orientation.
pub fn pose_geometry_matrix(
    robot: &Robot,
    pose: &Pose,
    r: &[[Interval; 3]; 3],
) -> Result<PoseGeometry> {
    geometry_over(robot, &pt3(pose.position), r, pose)
}

/// [`pose_geometry_matrix`] for every position in the box `c` (errors name `pose`).
pub fn geometry_over(
    robot: &Robot,
    c: &IVec3,
    r: &[[Interval; 3]; 3],
    pose: &Pose,
) -> Result<PoseGeometry> {
    let c = *c;
    let rb = rotated_attachments_matrix(robot, r);
    let mut d = Vec::with_capacity(rb.len());
    let mut rho = Vec::with_capacity(rb.len());
    let mut col = Vec::with_capacity(rb.len());
    for (i, cable) in robot.cables().iter().enumerate() {
        let di = sub3(&add3(&c, &rb[i]), &pt3(cable.anchor));
        let r = norm3(&di);
        if !(r.inf() > 0.0) {
            return Err(Error::AttachmentAtAnchor {
                pose: pose.to_string(),
                cable: i + 1,
            });
        }
        // Suspended: the anchor is above the attachment, i.e. d_z = b_z - a_z < 0 (proven).
        if !(di[2].sup() < 0.0) {
            return Err(Error::NotSuspended {
                pose: pose.to_string(),
                cable: i + 1,
            });
        }
        let m = cross3(&rb[i], &di);
        col.push([di[0], di[1], di[2], m[0], m[1], m[2]]);
        d.push(di);
        rho.push(r);
    }
    Ok(PoseGeometry {
        rb,
        d,
        rho,
        col,
        wrench: gravity_wrench_matrix(robot, r),
        limits: robot.tension_limits(),
    })
}

/// Certified status of a cable configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Status {
    /// `W_S` is proven regular and every tension proven positive (within its limits, when
    /// the cables have limits: `tau_min < tau_i < tau_max`).
    Valid,
    /// `W_S` is proven regular and some tension proven negative (outside its limits).
    Invalid,
    /// A sign could not be proven (singular or nearly singular `W_S`, or a tension
    /// numerically zero).
    Undecided,
}

impl Status {
    pub fn as_str(&self) -> &'static str {
        match self {
            Status::Valid => "valid",
            Status::Invalid => "invalid",
            Status::Undecided => "undecided",
        }
    }
}

/// A 6-cable configuration at a pose, with its certified tensions.
#[derive(Debug, Clone)]
pub struct CcTensions {
    /// The cables, numbered from 1, increasing.
    pub cables: Vec<usize>,
    pub status: Status,
    /// Tension enclosures in N, one per cable of `cables` (same order); `None` when the
    /// wrench matrix could not be proven regular.
    pub tensions: Option<Vec<Interval>>,
    /// Sign of `det M_S` when proven.
    pub det_sign: Option<i8>,
    /// Why the status is undecided or invalid, for people.
    pub reason: Option<String>,
    /// For an invalid CC: the cable (numbered from 1) whose tension is proven outside its
    /// limits, and which limit.
    pub violation: Option<(usize, Limit)>,
}

impl CcTensions {
    /// Why the criteria stop at this CC: `None` when it is valid, otherwise its reason (or
    /// that it is not valid at the pose).
    pub fn not_valid(&self) -> Option<String> {
        (self.status != Status::Valid).then(|| {
            self.reason
                .clone()
                .unwrap_or_else(|| "the configuration is not valid at the pose".into())
        })
    }
}

/// Check a configuration given by a user: 6 distinct cables numbered in `1..=m`.
/// Returns them sorted.
pub fn check_cc(robot: &Robot, cables: &[usize], origin: &str) -> Result<Vec<usize>> {
    let m = robot.num_cables();
    let err = |p: String| Error::InvalidConfiguration {
        origin: Source::Argument(origin.to_string()),
        problem: p,
    };
    if cables.len() != 6 {
        return Err(err(format!(
            "a cable configuration has 6 cables, {} given",
            cables.len()
        )));
    }
    let mut s = cables.to_vec();
    s.sort_unstable();
    for w in s.windows(2) {
        if w[0] == w[1] {
            return Err(err(format!("cable {} is listed twice", w[0])));
        }
    }
    if let Some(&bad) = s.iter().find(|&&c| c == 0 || c > m) {
        return Err(err(format!(
            "cable {bad} does not exist: cables are numbered 1 to {m}"
        )));
    }
    Ok(s)
}

/// Certified tensions of the configuration `cables` (numbered from 1) at a pose whose
/// geometry is `g`.
///
/// Proof: `M_S t = F` is solved by interval Gaussian elimination; when every pivot excludes
/// 0 every real matrix in the enclosure of `M_S` is regular and `t` encloses the solution.
/// The tensions are `tau_i = rho_i t_i` (since `W_S = M_S diag(1/rho)`), so their signs are
/// those of `t`.
pub fn cc_tensions(g: &PoseGeometry, cables: &[usize]) -> CcTensions {
    debug_assert_eq!(cables.len(), 6);
    let mut a = [[Interval::EMPTY; 6]; 6];
    for (j, &c) in cables.iter().enumerate() {
        let col = &g.col[c - 1];
        for r in 0..6 {
            a[r][j] = col[r];
        }
    }
    // Fast path: plain interval elimination (also proves the sign of det M_S). Where its
    // enclosure is wide (ill-conditioned M_S) or it fails, the preconditioned solve
    // tightens it; both enclosures hold, so they are intersected.
    let solved = match gauss_solve(a, g.wrench) {
        Ok((t, s)) if t.iter().all(|x| crate::interval::rel_width(*x) <= TIGHT) => Ok((t, Some(s))),
        Ok((t, s)) => match preconditioned_solve(&a, &g.wrench) {
            Ok(p) => Ok((std::array::from_fn(|k| t[k].intersection(p[k])), Some(s))),
            Err(_) => Ok((t, Some(s))),
        },
        Err(e) => preconditioned_solve(&a, &g.wrench)
            .map(|t| (t, None))
            .map_err(|_| e),
    };
    match solved {
        Err(_) => CcTensions {
            cables: cables.to_vec(),
            status: Status::Undecided,
            tensions: None,
            det_sign: None,
            reason: Some(
                "the wrench matrix is singular or too close to singular to prove it regular".into(),
            ),
            violation: None,
        },
        Ok((t, det_sign)) => classify(g, cables.to_vec(), t, det_sign),
    }
}

/// Relative width below which a tension enclosure is not tightened further.
const TIGHT: f64 = 2e-10;

/// Tensions `tau_i = rho_i t_i` and the status they prove.
fn classify(
    g: &PoseGeometry,
    cables: Vec<usize>,
    t: [Interval; 6],
    det_sign: Option<i8>,
) -> CcTensions {
    let tau: Vec<Interval> = cables
        .iter()
        .zip(t.iter())
        .map(|(&c, &ti)| ti * g.rho[c - 1])
        .collect();
    let mut status = Status::Valid;
    let mut reason = None;
    let mut violation = None;
    for (k, x) in tau.iter().enumerate() {
        let (lo, hi) = g.limits[cables[k] - 1];
        // Proof: the sign of tau_i - tau_min (and of tau_max - tau_i) is proven with
        // intervals; with the default limits (0, +inf) this is the sign of tau_i alone.
        let above = sign(*x - pt(lo));
        let below = if hi == f64::INFINITY {
            Some(1)
        } else {
            sign(pt(hi) - *x)
        };
        let out = match (above, below) {
            (Some(a), _) if a < 0 => Some(Limit::Min),
            (_, Some(b)) if b < 0 => Some(Limit::Max),
            _ => None,
        };
        if let Some(l) = out {
            status = Status::Invalid;
            violation = Some((cables[k], l));
            reason = Some(match (l, lo == 0.0) {
                (Limit::Min, true) => {
                    format!("cable {} would have to push (tension < 0)", cables[k])
                }
                (Limit::Min, false) => format!(
                    "the tension of cable {} is below its minimum {lo} N",
                    cables[k]
                ),
                (Limit::Max, _) => format!(
                    "the tension of cable {} is above its maximum {hi} N",
                    cables[k]
                ),
            });
            break;
        }
        if above != Some(1) || below != Some(1) {
            status = Status::Undecided;
            reason = Some(match (above == Some(1), lo == 0.0) {
                (false, true) => {
                    format!("the tension of cable {} is not provably nonzero", cables[k])
                }
                (false, false) => format!(
                    "the tension of cable {} is not provably different from its minimum {lo} N",
                    cables[k]
                ),
                (true, _) => format!(
                    "the tension of cable {} is not provably different from its maximum {hi} N",
                    cables[k]
                ),
            });
        }
    }
    CcTensions {
        cables,
        status,
        tensions: Some(tau),
        det_sign,
        reason,
        violation,
    }
}

/// The most 6-cable configurations a command enumerates: `C(20, 6)`, every CC of a robot
/// with 20 cables. Beyond it the enumeration alone takes minutes and gigabytes (a robot
/// with 40 cables has 3.8 million CCs, one with 1,000 cables 1.4e15): the command refuses
/// before starting, and the analyses of one given CC (`--cc`) still work.
pub const MAX_CCS: u64 = 38_760;

/// The number of `k`-subsets of `m` elements, saturating at `u64::MAX`.
pub fn binomial(m: usize, k: usize) -> u64 {
    if k > m {
        return 0;
    }
    let mut c: u128 = 1;
    for i in 0..k.min(m - k) as u128 {
        c = c * (m as u128 - i) / (i + 1);
        if c > u64::MAX as u128 {
            return u64::MAX;
        }
    }
    c as u64
}

/// Refuse, before any work, a robot whose 6-cable configurations are more than
/// [`MAX_CCS`].
pub fn check_cc_count(robot: &Robot) -> Result<()> {
    let m = robot.num_cables();
    let n = binomial(m, 6);
    if n > MAX_CCS {
        return Err(Error::argument(
            "robot",
            format!(
                "the robot has {m} cables, hence {} cable configurations of 6 cables: more than the {MAX_CCS} (every CC of 20 cables) that a command enumerates; analyse given configurations instead (`--cc`)",
                if n == u64::MAX { "more than 1.8e19".to_string() } else { n.to_string() }
            ),
        ));
    }
    Ok(())
}

/// Every `k`-subset of `0..m` in lexicographic order, as sorted index vectors.
pub fn combinations(m: usize, k: usize) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    if k > m {
        return out;
    }
    let mut idx: Vec<usize> = (0..k).collect();
    loop {
        out.push(idx.clone());
        let mut i = k;
        loop {
            if i == 0 {
                return out;
            }
            i -= 1;
            if idx[i] != i + m - k {
                break;
            }
            if i == 0 && idx[0] == m - k {
                return out;
            }
        }
        idx[i] += 1;
        for j in (i + 1)..k {
            idx[j] = idx[j - 1] + 1;
        }
    }
}

/// Certified status and tensions of every 6-cable configuration at `pose`, in
/// lexicographic order of the cables.
///
/// The eliminations are shared: configurations are visited depth first in lexicographic
/// order, and the interval Gaussian elimination step of each chosen column is done once for
/// every configuration that starts with the same columns (each step is the same exact row
/// operation as in [`cc_tensions`], so the enclosures and their proofs are the same).
pub fn configurations(robot: &Robot, pose: &Pose) -> Result<Vec<CcTensions>> {
    check_cc_count(robot)?;
    let g = pose_geometry(robot, pose)?;
    let m = robot.num_cables();
    let mut cols: Vec<[Interval; 6]> = g.col.clone();
    cols.push(g.wrench);
    let mut out = Vec::with_capacity(combinations(m, 6).len());
    let mut chosen = [0usize; 6];
    dfs(&g, m, &cols, 0, 0, 1, &mut chosen, &mut out);
    Ok(out)
}

/// One level of the shared elimination: `state` holds every column (cables then `F`, index
/// `m`) after `k` elimination steps on the columns `chosen[..k]`.
#[allow(clippy::too_many_arguments)]
fn dfs(
    g: &PoseGeometry,
    m: usize,
    state: &[[Interval; 6]],
    k: usize,
    start: usize,
    det_sign: i8,
    chosen: &mut [usize; 6],
    out: &mut Vec<CcTensions>,
) {
    if k == 6 {
        out.push(finish_leaf(g, m, state, chosen, det_sign));
        return;
    }
    for c in start..=(m - (6 - k)) {
        chosen[k] = c;
        let mut st = state.to_vec();
        // pivot row: largest magnitude among the rows not yet used (any choice is valid)
        let mut p = k;
        for r in k..6 {
            if st[c][r].mag() > st[c][p].mag() {
                p = r;
            }
        }
        let mut sign_here = det_sign;
        if p != k {
            for col in st.iter_mut().skip(c) {
                col.swap(p, k);
            }
            sign_here = -sign_here;
        }
        let piv = st[c][k];
        match sign(piv) {
            Some(s) => sign_here *= s,
            None => {
                // Regularity not proven along this prefix: decide each configuration that
                // starts with it on its own (with preconditioning).
                complete_separately(g, m, k + 1, c + 1, chosen, out);
                continue;
            }
        }
        for r in (k + 1)..6 {
            let f = st[c][r] / piv;
            for col in (c + 1)..=m {
                st[col][r] = st[col][r] - f * st[col][k];
            }
        }
        dfs(g, m, &st, k + 1, c + 1, sign_here, chosen, out);
    }
}

/// Decide on its own each configuration that starts with `chosen[..k]` and goes on with
/// cables from `start`, in lexicographic order.
fn complete_separately(
    g: &PoseGeometry,
    m: usize,
    k: usize,
    start: usize,
    chosen: &[usize; 6],
    out: &mut Vec<CcTensions>,
) {
    for rest in combinations(m - start, 6 - k) {
        let cables: Vec<usize> = chosen[..k]
            .iter()
            .copied()
            .chain(rest.iter().map(|r| r + start))
            .map(|i| i + 1)
            .collect();
        out.push(cc_tensions(g, &cables));
    }
}

/// Back substitution on the shared elimination, then the same checks as [`cc_tensions`].
fn finish_leaf(
    g: &PoseGeometry,
    m: usize,
    st: &[[Interval; 6]],
    chosen: &[usize; 6],
    det_sign: i8,
) -> CcTensions {
    let mut t = [Interval::EMPTY; 6];
    for i in (0..6).rev() {
        let mut s = st[m][i];
        for j in (i + 1)..6 {
            s -= st[chosen[j]][i] * t[j];
        }
        t[i] = s / st[chosen[i]][i];
    }
    let cables: Vec<usize> = chosen.iter().map(|i| i + 1).collect();
    if t.iter().all(|x| crate::interval::rel_width(*x) <= TIGHT) {
        classify(g, cables, t, Some(det_sign))
    } else {
        // Wide enclosure (ill-conditioned M_S): tighten with the preconditioned solve and
        // intersect (both enclose the solution).
        let a: [[Interval; 6]; 6] =
            std::array::from_fn(|r| std::array::from_fn(|j| g.col[chosen[j]][r]));
        if let Ok(p) = preconditioned_solve(&a, &g.wrench) {
            for k in 0..6 {
                t[k] = t[k].intersection(p[k]);
            }
        }
        classify(g, cables, t, Some(det_sign))
    }
}

/// Certified tensions of one configuration at `pose`.
pub fn tensions(robot: &Robot, pose: &Pose, cables: &[usize]) -> Result<CcTensions> {
    let cc = check_cc(robot, cables, "cc")?;
    let g = pose_geometry(robot, pose)?;
    Ok(cc_tensions(&g, &cc))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn combinations_count() {
        assert_eq!(combinations(8, 6).len(), 28);
        assert_eq!(combinations(12, 6).len(), 924);
        assert_eq!(combinations(6, 6), vec![vec![0, 1, 2, 3, 4, 5]]);
        let c = combinations(5, 2);
        assert_eq!(c.len(), 10);
        assert_eq!(c[0], vec![0, 1]);
        assert_eq!(c[9], vec![3, 4]);
    }
}
