//! Criterion 1 when the platform tilts (SPEC section 7): the tilt-tolerant index `r(theta)`,
//! the radius of the largest ball of positions around `c0` in which the CC is valid for
//! every orientation within `theta` of the nominal `R0`, and the rotation index, the
//! largest `theta` for which the CC is valid at `c0` for every such orientation.
//!
//! Orientations. `R = C(q) R0` with the Cayley (rational) parametrisation
//! `C(q) = ((1 - |q|^2) I + 2 q q^T + 2 [q]x) / (1 + |q|^2)`, whose rotation angle is
//! `2 atan |q|`: the orientations within `theta` are exactly `|q| <= tan(theta / 2)`. Over a
//! box of `q` the entries of `C(q)` are enclosed by interval arithmetic (every rotation of
//! the box is inside), so the columns of `M_S`, the wrench and the determinants' coefficients
//! enclose those of every orientation of the box.
//!
//! `r(theta)`: best-first branch and bound over boxes of `q` covering the ball
//! `|q| <= tan(theta/2)`. On each box, criterion 1 on the *family* of determinants (interval
//! coefficients over the box, [`cc_polynomials_matrix`]) gives a lower bound of the distance
//! for every orientation of the box (a box is discarded when that bound is within `tol` of
//! the best upper bound); at the box's centre orientation (a point) criterion 1 gives an upper
//! bound with its witness: a segment of positions with a proven sign change at that
//! orientation. The CC's validity at `c0` for every orientation is part of it: each box's
//! determinants are proven nonzero at `d = 0` (else the box is split), and the ball of `q` is
//! connected.
//!
//! At a pose, the upper bound comes first from floating point and one proven sign change
//! (`tilt_upper.rs`) and the lower bound from the second-order form over positions
//! (`tilt_family.rs`); the search above runs where those do not suffice.
//!
//! Rotation index: best-first branch and bound over boxes of `q` minimising `|q|` subject to
//! the CC not being valid at `c0`: a box on which the interval tensions at `c0` are proven
//! within their limits (and `W_S` regular) is discarded; the upper bound is a pair of
//! orientations on one ray, valid and proven invalid.

use crate::error::{Error, Result};
use crate::interval::{iv, preconditioned_solve, pt, IBox, Interval, Preconditioned};
use crate::robot::Robot;
use crate::solve::roots::bisect_predicate;
use crate::solve::{minimize, MinOptions, MinProblem, MinResult, Processed, RunStatus};
use crate::statics::{
    self, cc_polynomials_matrix, cc_tensions, pose_geometry_matrix, CcTensions, Condition, Pose,
    Status,
};

use super::reach::{
    check_rmax, condition_distances_capped, condition_fields, Enclosure, ReachOptions, Witness,
};

options! {
    /// Options of the tilt criteria.
    #[derive(Debug, Clone, Copy)]
    pub struct TiltOptions {
        /// Absolute width of the `r(theta)` enclosure, m (default 1e-6).
        pub tol: f64 = 1e-6,
        /// Absolute width of the rotation index enclosure, rad (default 1e-4).
        pub rotation_tol: f64 = 1e-4,
        /// Search radius `R_max`, m; `None` for the SPEC default.
        pub max_radius: Option<f64> = None,
        /// Budget of boxes of positions and orientations of `r(theta)` (default 5000).
        pub max_orientation_boxes: usize = 5_000,
        /// Budget of position boxes per condition and orientation box (default 300).
        pub max_boxes: usize = 300,
        /// Budget of orientation boxes of the rotation index (default 50000).
        pub max_rotation_boxes: usize = 50_000,
    }
}

/// Certificate of an upper bound of `r(theta)`: at the orientation `C(q) R0` (|q| <=
/// tan(theta/2)), the condition's function has proven opposite signs at the ends of the
/// segment (world frame, m), so the CC is not valid somewhere on it.
#[derive(Debug, Clone, PartialEq)]
pub struct TiltWitness {
    /// Cayley parameters of the orientation relative to the nominal one.
    pub q: [f64; 3],
    /// Its rotation angle, rad (enclosure upper bound).
    pub angle: f64,
    pub condition: Condition,
    pub witness: Witness,
}

/// `r(theta)` of one CC.
#[derive(Debug, Clone)]
pub struct TiltReach {
    pub cables: Vec<usize>,
    pub status: Status,
    pub theta: f64,
    pub index: Enclosure,
    pub witness: Option<TiltWitness>,
    pub certified: bool,
    pub reason: Option<String>,
    /// Orientation boxes processed.
    pub orientation_boxes: usize,
}

/// Certificate of an upper bound of the rotation index: at `C(q_valid) R0` the CC is proven
/// valid at `c0`, at `C(q_invalid) R0` (same ray) proven not valid; the angle of `q_invalid`
/// bounds the index.
#[derive(Debug, Clone, PartialEq)]
pub struct RotationWitness {
    pub q_valid: [f64; 3],
    pub q_invalid: [f64; 3],
    /// Why the CC is not valid at `q_invalid`.
    pub reason: String,
}

/// The rotation index of one CC at a pose, rad.
#[derive(Debug, Clone)]
pub struct RotationIndex {
    pub cables: Vec<usize>,
    pub status: Status,
    pub index: Enclosure,
    pub witness: Option<RotationWitness>,
    pub certified: bool,
    pub reason: Option<String>,
    pub boxes: usize,
}

/// Enclosure of `C(q) R0` for every `q` in the box.
pub fn cayley_matrix(q: &[Interval; 3], r0: &[[Interval; 3]; 3]) -> [[Interval; 3]; 3] {
    let n2 = q[0].sqr() + q[1].sqr() + q[2].sqr();
    let den = pt(1.0) + n2;
    let one = pt(1.0) - n2;
    let two = pt(2.0);
    // (1 - |q|^2) I + 2 q q^T + 2 [q]x, [q]x v = q x v
    let cx = [
        [pt(0.0), -q[2], q[1]],
        [q[2], pt(0.0), -q[0]],
        [-q[1], q[0], pt(0.0)],
    ];
    let c: [[Interval; 3]; 3] = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let diag = if i == j { one } else { pt(0.0) };
            // q_i q_i via sqr on the diagonal keeps it non-negative
            let qq = if i == j { q[i].sqr() } else { q[i] * q[j] };
            (diag + two * qq + two * cx[i][j]) / den
        })
    });
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            (0..3)
                .map(|k| c[i][k] * r0[k][j])
                .fold(pt(0.0), |a, b| a + b)
        })
    })
}

/// Angle `2 atan |q|` rounded up, rad.
pub(super) fn angle_up(q: [f64; 3]) -> f64 {
    let n = (pt(q[0]).sqr() + pt(q[1]).sqr() + pt(q[2]).sqr()).sqrt();
    (pt(2.0) * n.atan()).sup()
}

/// `tan(theta / 2)` rounded down and up.
pub(crate) fn half_tan(theta: f64) -> Interval {
    (pt(theta) / pt(2.0)).tan()
}

pub(crate) fn check_theta(theta: f64) -> Result<()> {
    if !(0.0..3.0).contains(&theta) {
        return Err(Error::argument(
            "tilt",
            format!("expected a rotation radius in radians in [0, 3), found {theta}"),
        ));
    }
    Ok(())
}

fn q_box(q: &IBox) -> [Interval; 3] {
    [q.0[0], q.0[1], q.0[2]]
}

/// The tilt-tolerant index `r(theta)` of CC `cables` at `pose` (SPEC section 7).
pub fn tilt_reach(
    robot: &Robot,
    pose: &Pose,
    cables: &[usize],
    theta: f64,
    opt: &TiltOptions,
) -> Result<TiltReach> {
    check_theta(theta)?;
    let inner = ReachOptions {
        tol: opt.tol,
        max_radius: opt.max_radius,
        max_boxes: opt.max_boxes,
        index_only: true,
    };
    let rmax = check_rmax(robot, &inner)?;
    let t = statics::tensions(robot, pose, cables)?;
    let cables = t.cables.clone();
    let mut out = TiltReach {
        cables: cables.clone(),
        status: t.status,
        theta,
        index: Enclosure { lo: 0.0, hi: None },
        witness: None,
        certified: false,
        reason: t.not_valid(),
        orientation_boxes: 0,
    };
    if out.reason.is_some() {
        return Ok(out);
    }
    let r0 = pose.rotation.matrix();
    let qmax = half_tan(theta).sup();
    // Criterion 1 at the orientations of a box of q: (lo over the family, whether every
    // condition is proven nonzero at c0, the best upper bound with its witness).
    let family = |q: [Interval; 3], cap: f64| {
        let r = cayley_matrix(&q, &r0);
        let polys = cc_polynomials_matrix(robot, &r, pose.position, &cables);
        let items = condition_fields(robot, &polys);
        let res = condition_distances_capped(&items, pose.position, rmax, cap, &inner);
        let nonzero = res
            .iter()
            .all(|c| c.boxes > 0 || c.distance.hi.is_some() || c.distance.lo > 0.0);
        let lo = res
            .iter()
            .map(|c| c.distance.lo)
            .fold(f64::INFINITY, f64::min);
        let best = res
            .iter()
            .filter_map(|c| c.distance.hi.map(|h| (h, c)))
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .and_then(|(h, c)| c.witness.clone().map(|w| (h, c.condition, w)));
        (lo, nonzero, best)
    };
    // Upper bound at a point orientation q (inside the ball).
    let mut ub = rmax;
    let mut best: Option<TiltWitness> = None;
    let try_point = |qp: [f64; 3], ub: &mut f64, best: &mut Option<TiltWitness>| {
        let qi = qp.map(pt);
        if (qi[0].sqr() + qi[1].sqr() + qi[2].sqr()).sqrt().sup() > qmax {
            return;
        }
        let (_, _, found) = family(qi, *ub);
        if let Some((h, cond, w)) = found {
            if h < *ub {
                *ub = h;
                *best = Some(TiltWitness {
                    q: qp,
                    angle: angle_up(qp),
                    condition: cond,
                    witness: w,
                });
            }
        }
    };
    if qmax == 0.0 {
        // No tilt: r(0) is criterion 1 at the nominal orientation (SPEC section 7).
        let (lo, nonzero, found) = family([pt(0.0); 3], rmax);
        let hi = found.as_ref().map(|f| f.0);
        out.index = Enclosure {
            lo: if nonzero {
                lo.min(hi.unwrap_or(lo))
            } else {
                0.0
            },
            hi,
        };
        out.witness = found.map(|(_, condition, witness)| TiltWitness {
            q: [0.0; 3],
            angle: 0.0,
            condition,
            witness,
        });
        out.certified = match hi {
            Some(h) => nonzero && h - out.index.lo <= opt.tol,
            None => nonzero && lo >= rmax,
        };
        if !out.certified {
            out.reason = Some("criterion 1 at the nominal orientation is not certified".into());
        }
        return Ok(out);
    }
    // Floating point finds the worst orientation and the nearest zero there, and one sign
    // change is proven ([`super::tilt_upper`]); when that proves nothing, criterion 1 at
    // orientations on the sphere of tilts.
    let fast = {
        let polys = cc_polynomials_matrix(robot, &r0, pose.position, &cables);
        super::tilt_upper::float_upper_bound(robot, pose, &cables, &polys, qmax, rmax, opt.tol)
    };
    if let Some((h, w)) = fast {
        ub = h;
        best = Some(w);
    } else {
        try_point([0.0; 3], &mut ub, &mut best);
        search_sphere(qmax, |qp| {
            let before = ub;
            try_point(qp, &mut ub, &mut best);
            ub < before
        });
    }
    // Lower bound: best-first branch and bound over boxes of (d, q), each discarded when the
    // interval statics prove the CC valid at every position and orientation of the box.
    // First the branch and bound over positions only on the second-order form of the family
    // of conditions ([`super::tilt_family`]); the 6-D one
    // below only when that bound is below half the upper bound (both are certified: the
    // larger holds).
    let (family_lo, family_boxes) = super::tilt_family::family_lower_bound_at_pose(
        robot,
        pose,
        &cables,
        qmax,
        ub,
        best.as_ref().map(|w| w.condition),
        opt,
    );
    let (lo, status) = if family_lo >= 0.5 * ub {
        out.orientation_boxes = family_boxes;
        (family_lo.min(ub), None)
    } else {
        let problem = TiltProblem::new(robot, pose, &cables, qmax);
        let cap = ub;
        let mut init = vec![iv(-cap, cap); 3];
        init.extend(vec![iv(-qmax, qmax); 3]);
        let res = minimize_tilt(&problem, init, best.clone().map(|w| (ub, w)), rmax, opt);
        out.orientation_boxes = family_boxes + res.boxes;
        (res.lo.min(ub).max(family_lo), Some(res.status))
    };
    let lo = lo.max(0.0);
    out.index = Enclosure {
        lo,
        hi: best.as_ref().map(|_| ub),
    };
    out.witness = best;
    out.certified = match out.index.hi {
        Some(h) => h - lo <= opt.tol,
        None => lo >= rmax,
    };
    if !out.certified {
        out.reason = Some(match status {
            None => "the lower bound is the second-order form's in the orientation (branch and bound over positions): within its remainder of the true value, not to tol".into(),
            Some(RunStatus::BoxLimit) => format!(
                "budget of {} boxes of positions and orientations exhausted: the lower bound is where the interval statics stopped",
                opt.max_orientation_boxes
            ),
            Some(_) => "boxes of positions and orientations too small to decide".into(),
        });
    }
    Ok(out)
}

/// The best-first branch and bound of a tilt-tolerant index's lower bound from the box `init`
/// (positions and orientations, and a carrier's parameters), with its incumbent, to the tilt's
/// `tol` and box budget, capped at `rmax`.
pub(super) fn minimize_tilt<P: MinProblem>(
    problem: &P,
    init: Vec<Interval>,
    incumbent: Option<(f64, P::Witness)>,
    rmax: f64,
    opt: &TiltOptions,
) -> MinResult<P::Witness> {
    let options = MinOptions {
        tol: opt.tol,
        cap: rmax,
        max_boxes: opt.max_orientation_boxes,
    };
    minimize(problem, IBox(init), incumbent, options)
}

/// The lower bound of `r(theta)`: `min |d|` over the boxes of `(d, q)` on which the CC is not
/// proven valid.
pub(super) struct TiltProblem<'a> {
    robot: &'a Robot,
    pose: &'a Pose,
    r0: [[Interval; 3]; 3],
    cables: &'a [usize],
    pub(super) qmax: f64,
    /// Metres moved by an attachment per unit of `q` (about `2 |B|`): to compare widths.
    pub(super) q_scale: f64,
}

/// `C(q) w = N w / s` enclosed for every `q` of the box, with `N w`, `s = 1 + |q|^2` and `q.w`.
#[allow(clippy::type_complexity)]
fn cayley_value(
    q: &[Interval; 3],
    w: &[Interval; 3],
) -> ([Interval; 3], [Interval; 3], Interval, Interval) {
    let two = pt(2.0);
    let n2 = q[0].sqr() + q[1].sqr() + q[2].sqr();
    let s = pt(1.0) + n2;
    let qw = q[0] * w[0] + q[1] * w[1] + q[2] * w[2];
    let qxw = cross(q, w);
    // N w = (1 - |q|^2) w + 2 q (q.w) + 2 q x w
    let nw: [Interval; 3] =
        std::array::from_fn(|k| (pt(1.0) - n2) * w[k] + two * q[k] * qw + two * qxw[k]);
    (nw.map(|x| x / s), nw, s, qw)
}

/// `C(q) w` and its partial derivatives in `q`, enclosed for every `q` of the box.
fn cayley_apply(q: &[Interval; 3], w: &[Interval; 3]) -> ([Interval; 3], [[Interval; 3]; 3]) {
    let two = pt(2.0);
    let (cw, nw, s, qw) = cayley_value(q, w);
    // d(N w)/dq_l = -2 q_l w + 2 e_l (q.w) + 2 q w_l + 2 e_l x w;  d(1/s)/dq_l = -2 q_l / s^2
    let dcw: [[Interval; 3]; 3] = std::array::from_fn(|l| {
        let mut el = [pt(0.0); 3];
        el[l] = pt(1.0);
        let exw = cross(&el, w);
        std::array::from_fn(|k| {
            let dn = -two * q[l] * w[k] + two * el[k] * qw + two * q[k] * w[l] + two * exw[k];
            dn / s - nw[k] * two * q[l] / s.sqr()
        })
    });
    (cw, dcw)
}

fn cross(a: &[Interval; 3], b: &[Interval; 3]) -> [Interval; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The unnormalised system `M(p) t = F(p)` of the CC at `p = (d, q)` over a box: `M` (row
/// major), `F`, `d_i = b_i - a_i`, and the partial derivatives of `M`, `F`, `d_i` in the six
/// parameters (`d` then `q`), all enclosed (left 0 when `derivatives` is false: the same
/// `M`, `F` and `d_i` for less work).
#[allow(clippy::type_complexity)]
fn system_with_derivatives(
    robot: &Robot,
    pose: &Pose,
    r0: &[[Interval; 3]; 3],
    cables: &[usize],
    b: &[Interval],
    derivatives: bool,
) -> (
    [[Interval; 6]; 6],
    [Interval; 6],
    [[Interval; 3]; 6],
    [[[Interval; 6]; 6]; 6],
    [[Interval; 6]; 6],
    [[[Interval; 3]; 6]; 6],
) {
    let q = [b[3], b[4], b[5]];
    let c: [Interval; 3] = std::array::from_fn(|l| pt(pose.position[l]) + b[l]);
    let mut m = [[pt(0.0); 6]; 6];
    let mut dm = [[[pt(0.0); 6]; 6]; 6];
    let mut dvec = [[pt(0.0); 3]; 6];
    let mut dd = [[[pt(0.0); 3]; 6]; 6];
    let r0w = |v: [f64; 3]| -> [Interval; 3] {
        std::array::from_fn(|i| {
            (0..3)
                .map(|k| r0[i][k] * pt(v[k]))
                .fold(pt(0.0), |a, x| a + x)
        })
    };
    for (j, &k) in cables.iter().enumerate() {
        let cab = &robot.cables()[k - 1];
        let (rb, drb) = if derivatives {
            cayley_apply(&q, &r0w(cab.attachment))
        } else {
            (cayley_value(&q, &r0w(cab.attachment)).0, [[pt(0.0); 3]; 3])
        };
        let ca: [Interval; 3] = std::array::from_fn(|l| c[l] - pt(cab.anchor[l]));
        let d: [Interval; 3] = std::array::from_fn(|l| ca[l] + rb[l]);
        let mo = cross(&rb, &ca); // RB x (c - A) = RB x d
        for l in 0..3 {
            m[l][j] = d[l];
            m[l + 3][j] = mo[l];
        }
        dvec[j] = d;
        for p in 0..if derivatives { 6 } else { 0 } {
            // derivative of column j in parameter p
            let (ddp, dmo) = if p < 3 {
                let mut e = [pt(0.0); 3];
                e[p] = pt(1.0);
                (e, cross(&rb, &e))
            } else {
                let v = drb[p - 3];
                (v, cross(&v, &ca))
            };
            dd[p][j] = ddp;
            for l in 0..3 {
                dm[p][l][j] = ddp[l];
                dm[p][l + 3][j] = dmo[l];
            }
        }
    }
    let w = pt(robot.mass()) * pt(robot.gravity());
    let f = [pt(0.0), pt(0.0), -w];
    let (rg, drg) = if derivatives {
        cayley_apply(&q, &r0w(robot.center_of_mass()))
    } else {
        (
            cayley_value(&q, &r0w(robot.center_of_mass())).0,
            [[pt(0.0); 3]; 3],
        )
    };
    let mg = cross(&rg, &f);
    let fv = [f[0], f[1], f[2], mg[0], mg[1], mg[2]];
    let mut df = [[pt(0.0); 6]; 6];
    for p in (3..6).filter(|_| derivatives) {
        let t = cross(&drg[p - 3], &f);
        df[p] = [pt(0.0), pt(0.0), pt(0.0), t[0], t[1], t[2]];
    }
    (m, fv, dvec, dm, df, dd)
}

impl<'a> TiltProblem<'a> {
    /// The problem of CC `cables` around `pose` for the tilts `|q| <= qmax`.
    pub(super) fn new(robot: &'a Robot, pose: &'a Pose, cables: &'a [usize], qmax: f64) -> Self {
        let bmax = robot
            .cables()
            .iter()
            .map(|c| {
                (c.attachment[0].powi(2) + c.attachment[1].powi(2) + c.attachment[2].powi(2)).sqrt()
            })
            .fold(0.0, f64::max)
            .max(1e-3);
        TiltProblem {
            robot,
            pose,
            r0: pose.rotation.matrix(),
            cables,
            qmax,
            q_scale: 2.0 * bmax,
        }
    }

    /// True when the CC is proven valid at every position `c0 + d` and orientation
    /// `C(q) R0` of the box `b = (d, q)`: the interval statics over the box, else the
    /// mean-value form of the tensions.
    pub(super) fn proven_valid(&self, b: &IBox) -> bool {
        let q = IBox(b.0[3..].to_vec());
        let c = std::array::from_fn(|l| pt(self.pose.position[l]) + b.0[l]);
        let r = cayley_matrix(&q_box(&q), &self.r0);
        // Proof: every position and orientation of the box is enclosed by the columns and
        // the wrench, so a valid verdict holds at each of them.
        if let Ok(g) = statics::geometry_over(self.robot, &c, &r, self.pose) {
            if cc_tensions(&g, self.cables).status == Status::Valid {
                return true;
            }
        }
        self.valid_mean_value(b)
    }

    /// Mean-value form of the tensions over the box of `(d, q)`:
    /// `tau(p) in tau(p_c) + sum_l dtau/dp_l(box) (p_l - p_c,l)`, with
    /// `dt/dp = M^{-1} (dF/dp - dM/dp t)` (implicit differentiation of `M t = F`, `M` proven
    /// regular on the box) and `tau_i = rho_i t_i`. True when every tension is proven
    /// within its limits on the box.
    ///
    /// Each term of the sum is an enclosure containing 0 (`p_l - p_c,l` does), so the partial
    /// sums only widen: once a partial sum (from `tau(p_c)` on) leaves the limits, the whole
    /// does, and the test stops there with the same verdict.
    fn valid_mean_value(&self, b: &IBox) -> bool {
        let lim = self.robot.tension_limits();
        let within = |tau: &[Interval; 6]| {
            self.cables.iter().zip(tau).all(|(&k, x)| {
                let (lo, hi) = lim[k - 1];
                x.inf() > lo && (hi == f64::INFINITY || x.sup() < hi)
            })
        };
        let centre: Vec<Interval> = b.0.iter().map(|x| pt(x.mid())).collect();
        let (mc, fc, dvc, _, _, _) =
            system_with_derivatives(self.robot, self.pose, &self.r0, self.cables, &centre, false);
        let Ok(tc) = preconditioned_solve(&mc, &fc) else {
            return false;
        };
        let mut tau: [Interval; 6] = std::array::from_fn(|i| {
            let d = dvc[i];
            (d[0].sqr() + d[1].sqr() + d[2].sqr()).sqrt() * tc[i]
        });
        if !within(&tau) {
            return false;
        }
        let (m, f, dv, dm, df, dd) =
            system_with_derivatives(self.robot, self.pose, &self.r0, self.cables, &b.0, true);
        // One preconditioning and elimination of M for its seven right-hand sides.
        let Ok(msolve) = Preconditioned::new(&m) else {
            return false;
        };
        let t = msolve.solve(&f);
        let rho: [Interval; 6] = dv.map(|d| (d[0].sqr() + d[1].sqr() + d[2].sqr()).sqrt());
        for p in 0..6 {
            let rhs: [Interval; 6] =
                std::array::from_fn(|r| (0..6).fold(df[p][r], |acc, j| acc - dm[p][r][j] * t[j]));
            let dt = msolve.solve(&rhs);
            let h = b.0[p] - centre[p];
            for i in 0..6 {
                let d = dv[i];
                let drho = (d[0] * dd[p][i][0] + d[1] * dd[p][i][1] + d[2] * dd[p][i][2]) / rho[i];
                tau[i] += (drho * t[i] + rho[i] * dt[i]) * h;
            }
            if !within(&tau) {
                return false;
            }
        }
        true
    }
}

impl<'a> MinProblem for TiltProblem<'a> {
    type Witness = TiltWitness;
    fn lower_bound(&self, b: &IBox) -> f64 {
        IBox(b.0[..3].to_vec()).min_norm()
    }
    fn process(&self, b: IBox, _ub: f64) -> Processed<TiltWitness> {
        let discard = Processed::discard(None);
        let q = IBox(b.0[3..].to_vec());
        if q.min_norm() > self.qmax {
            return discard;
        }
        if self.proven_valid(&b) {
            return discard;
        }
        let widths: Vec<f64> = (0..6)
            .map(|l| b.0[l].wid() * if l < 3 { 1.0 } else { self.q_scale })
            .collect();
        let k = (0..6)
            .max_by(|&x, &y| widths[x].total_cmp(&widths[y]))
            .unwrap_or(0);
        if widths[k] < 1e-12 {
            return Processed::last(b, false, None);
        }
        Processed::split(&b, k, None)
    }
}

/// Upper bounds first: orientations on the sphere `|q| = qmax` (the worst tilt is on it for
/// small theta), then a pattern search around the best one. `try_q(q)` certifies an upper
/// bound at the orientation `q` and says whether it improved the best one.
pub(super) fn search_sphere(qmax: f64, mut try_q: impl FnMut([f64; 3]) -> bool) {
    let inside = qmax * (1.0 - 1e-9);
    let dirs = sphere_directions(26);
    let mut best_dir = None;
    for u in &dirs {
        if try_q(u.map(|x| x * inside)) {
            best_dir = Some(*u);
        }
    }
    if let Some(mut u) = best_dir {
        let mut h = 0.3;
        while h > 0.02 {
            let mut improved = false;
            for k in 0..3 {
                for s in [-1.0, 1.0] {
                    let mut v = u;
                    v[k] += s * h;
                    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                    let v = v.map(|x| x / n);
                    if try_q(v.map(|x| x * inside)) {
                        u = v;
                        improved = true;
                    }
                }
            }
            if !improved {
                h *= 0.5;
            }
        }
    }
}

/// `n` unit vectors on a Fibonacci sphere (guidance only).
fn sphere_directions(n: usize) -> Vec<[f64; 3]> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|k| {
            let z = 1.0 - 2.0 * (k as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).sqrt();
            let th = golden * k as f64;
            [r * th.cos(), r * th.sin(), z]
        })
        .collect()
}

/// The CC at `c0` for every orientation of a box of `q`.
fn tensions_over(
    robot: &Robot,
    pose: &Pose,
    r0: &[[Interval; 3]; 3],
    q: [Interval; 3],
    cables: &[usize],
) -> Option<CcTensions> {
    let r = cayley_matrix(&q, r0);
    pose_geometry_matrix(robot, pose, &r)
        .ok()
        .map(|g| cc_tensions(&g, cables))
}

struct RotationProblem<'a> {
    robot: &'a Robot,
    pose: &'a Pose,
    r0: [[Interval; 3]; 3],
    cables: &'a [usize],
    final_width: f64,
}

impl<'a> RotationProblem<'a> {
    fn status_at(&self, q: [f64; 3]) -> (Status, Option<String>) {
        match tensions_over(self.robot, self.pose, &self.r0, q.map(pt), self.cables) {
            Some(t) => (t.status, t.reason),
            None => (Status::Undecided, None),
        }
    }

    /// Bisect along the ray from 0 (valid) to `q` (proven not valid) for a tight pair.
    fn witness_on_ray(&self, q: [f64; 3], reason: String) -> (f64, RotationWitness) {
        let mut why = reason;
        let (a, b) = bisect_predicate(
            |mid| match self.status_at(q.map(|x| x * mid)) {
                (Status::Valid, _) => Some(true),
                (Status::Invalid, r) => {
                    if let Some(r) = r {
                        why = r;
                    }
                    Some(false)
                }
                _ => None,
            },
            0.0,
            1.0,
            60,
        );
        let qb = q.map(|x| x * b);
        (
            (pt(qb[0]).sqr() + pt(qb[1]).sqr() + pt(qb[2]).sqr())
                .sqrt()
                .sup(),
            RotationWitness {
                q_valid: q.map(|x| x * a),
                q_invalid: qb,
                reason: why,
            },
        )
    }
}

impl<'a> MinProblem for RotationProblem<'a> {
    type Witness = RotationWitness;
    fn lower_bound(&self, b: &IBox) -> f64 {
        b.min_norm()
    }
    fn process(&self, b: IBox, _ub: f64) -> Processed<RotationWitness> {
        let t = tensions_over(self.robot, self.pose, &self.r0, q_box(&b), self.cables);
        if t.as_ref()
            .map(|t| t.status == Status::Valid)
            .unwrap_or(false)
        {
            return Processed::discard(None);
        }
        let m = b.mid();
        let m = [m[0], m[1], m[2]];
        let found = match self.status_at(m) {
            (Status::Invalid, r) => Some(self.witness_on_ray(m, r.unwrap_or_default())),
            _ => None,
        };
        if b.max_width() <= self.final_width {
            return Processed::last(b, false, found);
        }
        Processed::split(&b, b.widest(), found)
    }
}

/// The rotation index of CC `cables` at `pose` (SPEC section 7), searched up to
/// `max_angle` rad (default 1 rad when `None`).
pub fn rotation_index(
    robot: &Robot,
    pose: &Pose,
    cables: &[usize],
    max_angle: Option<f64>,
    opt: &TiltOptions,
) -> Result<RotationIndex> {
    let cap_angle = max_angle.unwrap_or(1.0);
    check_theta(cap_angle)?;
    let t = statics::tensions(robot, pose, cables)?;
    let mut out = RotationIndex {
        cables: t.cables.clone(),
        status: t.status,
        index: Enclosure { lo: 0.0, hi: None },
        witness: None,
        certified: false,
        reason: t.not_valid(),
        boxes: 0,
    };
    if out.reason.is_some() {
        return Ok(out);
    }
    let qcap = half_tan(cap_angle).sup();
    let problem = RotationProblem {
        robot,
        pose,
        r0: pose.rotation.matrix(),
        cables: &t.cables,
        final_width: 1e-13,
    };
    // |q| tolerance from the angle tolerance: d(2 atan x)/dx <= 2
    let res = minimize(
        &problem,
        IBox(vec![iv(-qcap, qcap); 3]),
        None,
        MinOptions {
            tol: 0.5 * opt.rotation_tol,
            cap: qcap,
            max_boxes: opt.max_rotation_boxes,
        },
    );
    let lo = (pt(2.0) * pt(res.lo.max(0.0)).atan()).inf().max(0.0);
    out.boxes = res.boxes;
    match res.hi {
        Some((h, w)) => {
            let hi = (pt(2.0) * pt(h).atan()).sup();
            out.index = Enclosure { lo, hi: Some(hi) };
            out.certified = hi - lo <= opt.rotation_tol;
            out.witness = Some(w);
        }
        None => {
            out.index = Enclosure {
                lo: if res.lo >= qcap { cap_angle } else { lo },
                hi: None,
            };
            out.certified = res.lo >= qcap;
        }
    }
    if !out.certified {
        out.reason = Some(format!(
            "the enclosure did not reach {:e} rad within {} orientation boxes",
            opt.rotation_tol, opt.max_rotation_boxes
        ));
    }
    Ok(out)
}

/// `r(theta)` of every CC valid at the pose, by decreasing lower bound.
pub fn tilt_rank(
    robot: &Robot,
    pose: &Pose,
    theta: f64,
    opt: &TiltOptions,
) -> Result<Vec<TiltReach>> {
    check_theta(theta)?;
    rank_valid(
        robot,
        pose,
        |cables| tilt_reach(robot, pose, cables, theta, opt),
        |r| r.index.lo,
    )
}

/// The rotation index of every CC valid at the pose, by decreasing lower bound.
pub fn rotation_rank(robot: &Robot, pose: &Pose, opt: &TiltOptions) -> Result<Vec<RotationIndex>> {
    rank_valid(
        robot,
        pose,
        |cables| rotation_index(robot, pose, cables, None, opt),
        |r| r.index.lo,
    )
}

/// `index` of every CC valid at the pose, by decreasing `lo`.
fn rank_valid<T>(
    robot: &Robot,
    pose: &Pose,
    mut index: impl FnMut(&[usize]) -> Result<T>,
    lo: impl Fn(&T) -> f64,
) -> Result<Vec<T>> {
    let all = statics::configurations(robot, pose)?;
    let mut v = Vec::new();
    for t in all.iter().filter(|t| t.status == Status::Valid) {
        v.push(index(&t.cables)?);
    }
    v.sort_by(|a, b| lo(b).total_cmp(&lo(a)));
    Ok(v)
}
