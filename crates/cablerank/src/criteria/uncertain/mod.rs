//! Criterion 3 (SPEC section 5): is a cable configuration still valid when the anchors,
//! the attachments and the cable lengths are only known within bounds?
//!
//! ## The system
//! For a CC `S = {j_1..j_6}` the controller commands the nominal lengths `rho_j` of the
//! nominal model at the nominal pose `(c0, R0)`. The real robot has anchors `a_j = A_j +
//! alpha_j`, attachments `b_j = B_j + beta_j` (platform frame) and lengths `rho_j + eps_j`,
//! with `|alpha|, |beta|, |eps|` within `dA`, `dB`, `drho` per coordinate: **42 uncertain
//! parameters** `p` (7 per cable, laid out `alpha_j, beta_j, eps_j`), plus the path
//! parameter `t` along a path (slot 42, degenerate at a pose). It reaches a pose
//! `c = c0 + dc`, `R = R0 E(delta)` with `E = Rz(delta_3) Ry(delta_2) Rx(delta_1)`: **6 pose
//! unknowns** `x = (dc, delta)` near 0. Its tensions are `tau_j = mu_j rho_j^r` where `mu`
//! solves the statics with the unnormalised columns. Unknowns `z = (dc, delta, mu)`, 12
//! equations `h(z, p) = 0`:
//!
//! - forward kinematics `f_j = (|v_j|^2 - (rho_j + eps_j)^2) / 2`, `v_j = c + R b_j - a_j`;
//! - statics `sum_j mu_j v_j = F_f`, `sum_j mu_j (R b_j) x (c - a_j) = (R G) x F_f`.
//!
//! ## The proof
//! 1. **Uniqueness in the ball.** Over the ball box `X_B = [-ball, ball]^3 x [-rot, rot]^3`
//!    and the parameter box `P`, with `Y` a float inverse of the midpoint, `||I - Y J_x(X_B,
//!    P)||_inf < 1` proves every matrix in the interval FK Jacobian regular, so for each
//!    `p` the map `x -> f(x, p)` is injective on the convex `X_B`: at most one FK solution
//!    in the ball.
//! 2. **Parametric Krawczyk.** Around a float solution `z~` at the box centre `p~`,
//!    `K(Z, P) = z~ - Y [h(z~, p~) + J_p(z~, P)(P - p~)] + (I - Y J_z(Z, P))(Z - z~)`, with
//!    `Y J_p` formed as an interval matrix before it meets `P - p~` (first-order tight).
//!    `K(Z, P) ⊂ int Z` proves that for every `p` in `P` exactly one `z` lies in `Z`; with
//!    `Z_x ⊂ X_B` and step 1 it is the FK solution of the ball, and `Z_mu` encloses its
//!    statics.
//! 3. **Verdict.** All `mu > 0` on every box: *robust*. Otherwise the parameter box is
//!    bisected (on the parameter that contributes most to the undecided tension), and a
//!    witness is sought at the corner of the box that the linearisation says minimises the
//!    tension: its FK solution is certified by a Krawczyk step on a point parameter, and a
//!    tension proven `< 0` there makes the CC *not robust*. What remains undecided when the
//!    box budget is spent is said, with the reason.
//!
//! 0. **Direct method, at a pose, tried first** (module `direct`): a parametric Krawczyk
//!    test in parallelotope form on the real 42-parameter model, `x(p) ∈ x~ + S (p - p~) + E`
//!    and `mu(p) ∈ mu~ + S_mu (p - p~) + S_e e + E_mu`, with second-order (Lagrange) forms of
//!    the residuals: it proves a real pose for every model (no ball needed; the ball reported
//!    is enlarged to hold the enclosure) and encloses the tensions first-order tightly. When a
//!    paving by such enclosures proves every tension positive the CC is robust for every
//!    model; otherwise steps 1-3 (the relaxation) decide.
//!
//! Floating point (Newton, the preconditioner, the choice of corners and of bisections)
//! only guides; every conclusion is an interval inclusion test.

mod carrier;
mod direct;
mod hessian;
mod limits;
mod model;
mod mono;
mod pave;
mod scan;
mod slab;
#[cfg(test)]
mod tests;
mod verdict;
mod witness;

use crate::error::{check_argument, Error, Result};
use crate::interval::{norm3, pt, pt3, Interval};
use crate::robot::Robot;
use crate::statics::{check_cc, pose_geometry, Pose, Rotation, Status};
use model::*;
use verdict::{decide, Outcome};

/// Bounds on the errors of the model, in metres (per coordinate for anchors and
/// attachments, the attachments in the platform frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// `dA`: anchor coordinates, world frame, m.
    pub anchor: f64,
    /// `dB`: attachment coordinates, platform frame, m.
    pub attachment: f64,
    /// `drho`: cable lengths, m.
    pub length: f64,
}

impl Bounds {
    pub fn scaled(&self, s: f64) -> Bounds {
        Bounds {
            anchor: self.anchor * s,
            attachment: self.attachment * s,
            length: self.length * s,
        }
    }
}

options! {
    /// Options of criterion 3.
    #[derive(Debug, Clone, PartialEq)]
    pub struct UncertainOptions {
        pub bounds: Bounds = Bounds {
            anchor: 0.005,
            attachment: 0.001,
            length: 0.005,
        },
        /// Radius of the neighbourhood of the nominal position where the real pose is sought
        /// (each coordinate of `c - c0` within it), m.
        pub ball: f64 = 0.05,
        /// Bound on each angle of the rotation offset `delta`, radians. `None`: `ball` divided by
        /// the largest distance of an attachment of the CC from `C` (the rotation that moves no
        /// attachment by more than about `ball`).
        pub ball_rotation: Option<f64> = None,
        /// Extra length commanded to the cables outside the CC so that they stay slack, m.
        pub slack_margin: f64 = 0.01,
        /// Budget of parameter boxes for one verdict (each step of the margin search gets a
        /// twentieth).
        pub max_boxes: usize = 10_000,
        /// Relative precision of the margin search (`max_scale`).
        pub scale_tol: f64 = 0.01,
        /// Largest scale the margin search tries.
        pub scale_cap: f64 = 1000.0,
        /// Direct enclosures (the direct method at a pose) spent on proving positivity before
        /// the relaxation takes over, in every verdict and in each step of the margin search:
        /// where the whole box fails the direct test, its slab cover (module `slab`) needs
        /// about 90 enclosures at twice the paper's bounds (docs/performance/uncertain.md,
        /// `margin12b`; a verdict whose root box passes spends one).
        pub direct_boxes: usize = 128,
        /// Budget of extra parameter boxes spent, once the CC is proven robust, on tightening
        /// the tension enclosures toward the float worst case (0: none; the margin steps never
        /// tighten). At a pose (the direct method) the tightening stops once every lower bound
        /// is within 10% of the float worst case over every model.
        pub tighten_boxes: usize = 0,
    }
}

impl UncertainOptions {
    /// The default box budget of one verdict along a path (the path parameter is bisected
    /// too, so it gets more than at a pose).
    pub const PATH_MAX_BOXES: usize = 20_000;

    /// The default options along a path: [`UncertainOptions::default`] with the budget
    /// [`Self::PATH_MAX_BOXES`].
    pub fn along_path() -> UncertainOptions {
        UncertainOptions {
            max_boxes: Self::PATH_MAX_BOXES,
            ..UncertainOptions::default()
        }
    }
}

/// Answer of criterion 3 for one CC.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Proven: every tension of the CC stays positive for every model in the bounds.
    Robust,
    /// Proven by a witness: a model in the bounds whose FK pose in the ball has a tension
    /// `< 0`.
    NotRobust,
    /// Neither could be proven (the reason says why).
    Undecided,
}

impl Verdict {
    pub fn as_str(&self) -> &'static str {
        match self {
            Verdict::Robust => "robust",
            Verdict::NotRobust => "not_robust",
            Verdict::Undecided => "undecided",
        }
    }
}

/// A concrete model in the bounds, the certified FK pose it reaches and its tensions.
#[derive(Debug, Clone, PartialEq)]
pub struct UncertainWitness {
    /// The cable (numbered from 1) whose tension is proven negative.
    pub cable: usize,
    /// Real anchors of the CC's cables (CC order), world frame, m. Exact doubles, proven
    /// within `A +- dA`.
    pub anchors: Vec<[f64; 3]>,
    /// Real attachments (platform frame), exact doubles within `B +- dB`.
    pub attachments: Vec<[f64; 3]>,
    /// Real cable lengths, exact doubles within `rho +- drho`.
    pub lengths: Vec<f64>,
    /// Path parameter of the nominal pose (paths only; on a surface its first parameter
    /// `u`).
    pub t: Option<f64>,
    /// A surface's second parameter `v` (surfaces only).
    pub v: Option<f64>,
    /// Nominal position at `t` (the pose itself at a pose), m.
    pub nominal_position: [f64; 3],
    /// Certified enclosure of the real position of `C`, m.
    pub position: [Interval; 3],
    /// Certified enclosure of the rotation offset `delta` (radians): the real orientation is
    /// `R0 Rz(delta_3) Ry(delta_2) Rx(delta_1)`.
    pub rotation_offset: [Interval; 3],
    /// Certified tensions there, N (CC order).
    pub tensions: Vec<Interval>,
}

/// A model in the bounds whose forward-kinematics pose is certified outside the ball: the
/// ball is then a restriction (the verdict covers only the models whose real pose is in it).
#[derive(Debug, Clone, PartialEq)]
pub struct PoseEscape {
    /// Real anchors (CC order), attachments (platform frame) and lengths: exact doubles
    /// proven within the bounds.
    pub anchors: Vec<[f64; 3]>,
    pub attachments: Vec<[f64; 3]>,
    pub lengths: Vec<f64>,
    /// Certified enclosure of an FK solution of this model (found by Newton from the
    /// nominal pose): position of `C` (m) and rotation offset (radians).
    pub position: [Interval; 3],
    pub rotation_offset: [Interval; 3],
    /// The pose coordinate proven beyond the ball: 0..3 position x, y, z; 3..6 the
    /// rotation offsets `delta_1..3`.
    pub coordinate: usize,
    /// Also proven: this model has no FK solution at all in the ball.
    pub no_pose_in_ball: bool,
}

/// Is a cable outside the CC slack at every real pose?
#[derive(Debug, Clone, PartialEq)]
pub struct SlackCheck {
    pub cable: usize,
    /// Commanded length: nominal length plus the slack margin, m.
    pub commanded_length: f64,
    /// Upper bound of the distance from its real anchor to its real attachment over every
    /// model in the bounds and every real pose enclosed, m.
    pub max_distance: f64,
    /// A slack margin that is sufficient (upper bound of the least sufficient one), m.
    pub sufficient_margin: f64,
    /// Proven slack with the given margin (`false`: not proven, the cable may be taut).
    pub slack: bool,
}

/// The largest uniform scale `s` of the bounds for which the CC stays certified robust.
#[derive(Debug, Clone, PartialEq)]
pub struct ScaleMargin {
    /// Proven robust at `lo` (0 when not even at the smallest scale tried).
    pub lo: f64,
    /// Proven not robust at `hi` (a witness exists); `None`: not proven up to the cap, or
    /// only undecided above `lo`.
    pub hi: Option<f64>,
    /// The smallest scale at which the verdict was undecided, if any (the search treats it
    /// as not proven robust).
    pub undecided_at: Option<f64>,
    /// The ball the witness at `hi` has its certified real pose in: the largest distance of
    /// its position from the nominal one (m) and the largest angle of its rotation offset
    /// (radians). The witness is sought beyond the float limit of the margin with the ball
    /// enlarged, as the robust verdicts of the direct method cover every model's real pose.
    pub hi_ball: Option<(f64, f64)>,
    /// Number of verdicts computed.
    pub evaluations: usize,
}

/// Criterion 3 for one CC.
#[derive(Debug, Clone, PartialEq)]
pub struct CcUncertain {
    /// The cables, numbered from 1, increasing.
    pub cables: Vec<usize>,
    pub verdict: Verdict,
    /// Status of the CC in the nominal model at the nominal pose.
    pub nominal_status: Status,
    /// Certified enclosure of each tension over every model in the bounds (CC order), N;
    /// `None` when no enclosure over the whole box was proven.
    pub tensions: Option<Vec<Interval>>,
    /// Enclosure of the real position of `C`, m (over every model in the bounds).
    pub position: Option<[Interval; 3]>,
    /// Enclosure of the rotation offset, radians.
    pub rotation_offset: Option<[Interval; 3]>,
    /// Uniqueness of the FK solution in the ball proven for every model in the bounds.
    pub unique_in_ball: bool,
    /// Proven: every model in the bounds has a real pose in the enclosure `position`,
    /// `rotation_offset` (exactly one near the parametric centre of the direct method), and
    /// the verdict covers them all; the ball is then enlarged to hold the enclosure when
    /// needed (`ball`, `ball_rotation`). `false`: only the real poses in the ball are
    /// considered.
    pub every_model_enclosed: bool,
    /// The ball used: position radius (m) and rotation bound (radians).
    pub ball: f64,
    pub ball_rotation: f64,
    pub witness: Option<UncertainWitness>,
    /// When the real-pose enclosure reaches the edge of the ball: a model whose FK pose is
    /// certified outside it (so the ball restricts the models covered), if one was found.
    pub pose_escape: Option<PoseEscape>,
    /// For people: why undecided, or what the witness shows.
    pub reason: Option<String>,
    /// Parameter boxes examined.
    pub boxes: usize,
    /// Slackness of the cables outside the CC (when the whole box is enclosed).
    pub slack: Vec<SlackCheck>,
    pub max_scale: Option<ScaleMargin>,
    /// On a path or a surface proven robust by the direct method: for each tension (CC
    /// order), the carrier parameters of the piece of the cover holding its lowest proven
    /// bound (`[t]` on a path, `[u, v]` on a surface). `None` otherwise.
    pub lowest_at: Option<Vec<Vec<Interval>>>,
    /// Pieces of the carrier's cover by the direct method (0 when it did not decide).
    pub pieces: usize,
}

/// The nominal position over the carrier's parameter boxes `(T, V)` (`V` degenerate along a
/// path): `c0(T, V)`, `dc0/dt` and `dc0/dv` over them ([`NominalJet`]).
pub type NominalFn<'a> = dyn Fn(Interval, Interval) -> Result<NominalJet> + Sync + 'a;

/// The nominal position and its derivatives in the carrier's parameters: `(c0, dc0/dt,
/// dc0/dv)`.
pub type NominalJet = ([Interval; 3], [Interval; 3], [Interval; 3]);

fn check_bounds(b: &Bounds, opt: &UncertainOptions) -> Result<()> {
    for (name, v) in [("dA", b.anchor), ("dB", b.attachment), ("drho", b.length)] {
        check_argument(
            v.is_finite() && v >= 0.0,
            name,
            "a bound in metres, finite and >= 0",
            v,
        )?;
    }
    check_argument(
        opt.ball.is_finite() && opt.ball > 0.0,
        "ball",
        "a radius in metres, finite and > 0",
        opt.ball,
    )?;
    if let Some(r) = opt.ball_rotation {
        check_argument(
            r.is_finite() && r > 0.0 && r < 0.5,
            "ball_rotation",
            "an angle bound in (0, 0.5) radians",
            r,
        )?;
    }
    check_argument(
        opt.slack_margin.is_finite() && opt.slack_margin >= 0.0,
        "slack_margin",
        "a length in metres, finite and >= 0",
        opt.slack_margin,
    )?;
    if opt.max_boxes == 0 {
        return Err(Error::argument("max_boxes", "expected at least 1 box"));
    }
    check_argument(
        opt.scale_tol.is_finite() && opt.scale_tol > 0.0 && opt.scale_tol < 1.0,
        "scale_tol",
        "a relative precision in (0, 1)",
        opt.scale_tol,
    )
}

/// The model of a CC for given bounds; `carrier` the ranges of the path parameter `t` and
/// of a surface's second parameter `v` (`[0, 0]` when absent).
fn model<'a>(
    robot: &Robot,
    rotation: &Rotation,
    cables: &[usize],
    b: &Bounds,
    opt: &UncertainOptions,
    carrier: [Interval; 2],
    nominal: &'a NominalFn<'a>,
) -> Result<Model<'a>> {
    let mut anchors = [[0.0; 3]; 6];
    let mut attach = [[0.0; 3]; 6];
    let mut rmax = 0.0f64;
    for (j, &c) in cables.iter().enumerate() {
        anchors[j] = robot.cables()[c - 1].anchor;
        attach[j] = robot.cables()[c - 1].attachment;
        rmax = rmax.max(attach[j].iter().map(|x| x * x).sum::<f64>().sqrt());
    }
    let rot = match opt.ball_rotation {
        Some(r) => r,
        None => {
            if !(rmax > 0.0) {
                return Err(Error::argument("ball_rotation", "every attachment of the CC is at C, so the orientation is not determined by the lengths: give --ball-rotation"));
            }
            (opt.ball / rmax).min(0.49)
        }
    };
    let mut root = [pt(0.0); NP];
    for j in 0..6 {
        let q = 7 * j;
        for l in 0..3 {
            root[q + l] = crate::interval::iv(-b.anchor, b.anchor);
            root[q + 3 + l] = crate::interval::iv(-b.attachment, b.attachment);
        }
        root[q + 6] = crate::interval::iv(-b.length, b.length);
    }
    root[T] = carrier[0];
    root[V] = carrier[1];
    Ok(Model {
        cables: cables.to_vec(),
        anchors,
        attach,
        r0: rotation.matrix(),
        com: robot.center_of_mass(),
        fz: -(pt(robot.mass()) * pt(robot.gravity())),
        nominal,
        root,
        ball: opt.ball,
        rot,
        relaxed: false,
        dlen: b.length,
    })
}

/// The tension limits `(min, max)` of the CC's cables, in its order.
fn cc_limits(robot: &Robot, cc: &[usize]) -> [(f64, f64); 6] {
    let all = robot.tension_limits();
    std::array::from_fn(|j| all[cc[j] - 1])
}

/// Slackness of the cables outside the CC over the enclosure of the real pose.
fn slack_checks(
    robot: &Robot,
    m: &Model,
    z: &[Interval; NZ],
    b: &Bounds,
    slack_margin: f64,
    c0: [Interval; 3],
) -> Vec<SlackCheck> {
    let (e, _) = rotation_offset(&[z[3], z[4], z[5]]);
    let rmat = mat_mul(&m.r0, &e);
    let c = [c0[0] + z[0], c0[1] + z[1], c0[2] + z[2]];
    let da = crate::interval::iv(-b.anchor, b.anchor);
    let db = crate::interval::iv(-b.attachment, b.attachment);
    let mut out = Vec::new();
    for (k, cable) in robot.cables().iter().enumerate() {
        if m.cables.contains(&(k + 1)) {
            continue;
        }
        let a = [
            pt(cable.anchor[0]) + da,
            pt(cable.anchor[1]) + da,
            pt(cable.anchor[2]) + da,
        ];
        let bb = [
            pt(cable.attachment[0]) + db,
            pt(cable.attachment[1]) + db,
            pt(cable.attachment[2]) + db,
        ];
        let d = norm3(&sub(&add(&c, &mat_vec(&rmat, &bb)), &a));
        let dn = norm3(&sub(
            &add(&c0, &mat_vec(&m.r0, &pt3(cable.attachment))),
            &pt3(cable.anchor),
        ));
        // commanded length L = rho_nom + margin; real length within L +- drho; slack iff
        // distance < real length, proven when sup(d) < inf(rho_nom + margin - drho).
        let commanded = dn + pt(slack_margin);
        let real_lo = commanded - pt(b.length);
        let suff = d - dn + pt(b.length);
        out.push(SlackCheck {
            cable: k + 1,
            commanded_length: commanded.mid(),
            max_distance: d.sup(),
            sufficient_margin: suff.sup().max(0.0),
            slack: d.sup() < real_lo.inf(),
        });
    }
    out
}

/// Criterion 3 for one CC at a pose.
pub fn uncertain(
    robot: &Robot,
    pose: &Pose,
    cables: &[usize],
    opt: &UncertainOptions,
) -> Result<CcUncertain> {
    let cc = check_cc(robot, cables, "cc")?;
    check_bounds(&opt.bounds, opt)?;
    let g = pose_geometry(robot, pose)?;
    let nominal_status = crate::statics::cc_tensions(&g, &cc).status;
    for &c in &cc {
        if !(g.rho[c - 1].inf() > opt.bounds.length) {
            return Err(Error::argument(
                "drho",
                format!(
                    "the length bound {} m is not smaller than the length of cable {c} ({} m)",
                    opt.bounds.length,
                    g.rho[c - 1].mid()
                ),
            ));
        }
    }
    with_pose_model(robot, pose, &cc, &opt.bounds, opt, |m| {
        let o = decide(m, opt.max_boxes, opt.direct_boxes, opt.tighten_boxes)?;
        let o = limits::apply_limits(m, o, &cc_limits(robot, &cc));
        let c0 = pt3(pose.position);
        Ok(report(robot, m, o, nominal_status, &opt.bounds, opt, c0))
    })?
}

/// `f` on the model of the CC `cc` (checked) at a pose for the bounds `b`.
fn with_pose_model<R>(
    robot: &Robot,
    pose: &Pose,
    cc: &[usize],
    b: &Bounds,
    opt: &UncertainOptions,
    f: impl FnOnce(&Model) -> R,
) -> Result<R> {
    let c0 = pt3(pose.position);
    let zero = [pt(0.0); 3];
    let nominal = move |_t: Interval, _v: Interval| -> Result<NominalJet> { Ok((c0, zero, zero)) };
    let m = model(robot, &pose.rotation, cc, b, opt, [pt(0.0); 2], &nominal)?;
    Ok(f(&m))
}

/// The float worst case (guide only) of the CC's tensions at a pose for the bounds scaled by
/// `s`: the lowest over the tensions of [`Model::float_worst`] (every model, any pose), `-inf`
/// where the float FK fails.
fn float_worst_at(robot: &Robot, pose: &Pose, cc: &[usize], opt: &UncertainOptions, s: f64) -> f64 {
    with_pose_model(robot, pose, cc, &opt.bounds.scaled(s), opt, |m| {
        let p = m.root;
        let Some(z0) = m.newton(&points(&mids(&p)), &[0.0; NZ]) else {
            return f64::NEG_INFINITY;
        };
        (0..6)
            .map(|i| {
                m.float_worst(&p, i, &z0, false)
                    .unwrap_or(f64::NEG_INFINITY)
            })
            .fold(f64::INFINITY, f64::min)
    })
    .unwrap_or(f64::NEG_INFINITY)
}

/// The float limit of the margin (guide only): the scale where [`float_worst_at`] first
/// reaches 0, bracketed `(lo, hi)` (positive at `lo`, not at `hi`) by doubling from `from`
/// (where it is positive) and bisection to the relative precision `rel_tol`. `None`: positive
/// up to `cap`, or not positive at `from`.
fn float_limit(
    robot: &Robot,
    pose: &Pose,
    cc: &[usize],
    opt: &UncertainOptions,
    from: f64,
    rel_tol: f64,
) -> Option<(f64, f64)> {
    let worst = |s: f64| float_worst_at(robot, pose, cc, opt, s);
    let (mut lo, mut hi) = (from, 2.0 * from);
    if !(worst(lo) > 0.0) {
        return None;
    }
    while worst(hi) > 0.0 {
        (lo, hi) = (hi, 2.0 * hi);
        if hi > opt.scale_cap {
            return None;
        }
    }
    while hi - lo > rel_tol * lo {
        let mid = 0.5 * (lo + hi);
        if worst(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some((lo, hi))
}

/// The radius of the ball the witnesses of the margin's upper end may have their pose in, m
/// (the rotation bound follows from it, at most 0.49 radians).
const WITNESS_BALL: f64 = 0.5;

/// A certified upper end of the margin above `lo`: from the float limit of the margin
/// ([`float_limit`]), the first of a few scales just above it (steps of `scale_tol`) at which
/// a model has a tension proven negative at a certified real pose ([`Model::witness`], with
/// the ball enlarged to [`WITNESS_BALL`]), with the ball that pose lies in.
fn margin_witness(
    robot: &Robot,
    pose: &Pose,
    cc: &[usize],
    opt: &UncertainOptions,
    lo: f64,
) -> Option<(f64, (f64, f64))> {
    let (_, start) = float_limit(robot, pose, cc, opt, lo.max(opt.scale_tol), opt.scale_tol)?;
    let wide = UncertainOptions {
        ball: WITNESS_BALL,
        ball_rotation: None,
        ..opt.clone()
    };
    let c0 = pose.position;
    (0..4).find_map(|k| {
        let s = start * (1.0 + opt.scale_tol).powi(k);
        with_pose_model(robot, pose, cc, &wide.bounds.scaled(s), &wide, |m| {
            let p = m.root;
            let z0 = m.newton(&points(&mids(&p)), &[0.0; NZ])?;
            let tau0 = m.tensions(&points(&z0), &points(&mids(&p))).ok()?;
            let mut order: Vec<usize> = (0..6).collect();
            order.sort_by(|&a, &b| tau0[a].mid().total_cmp(&tau0[b].mid()));
            let w = order.iter().find_map(|&i| m.witness(&p, i, &z0))?;
            let r2 = (0..3).fold(pt(0.0), |a, l| a + (w.position[l] - pt(c0[l])).sqr());
            let rot = w
                .rotation_offset
                .iter()
                .map(|x| x.mag())
                .fold(0.0, f64::max);
            Some((s, (r2.sqrt().sup(), rot)))
        })
        .ok()
        .flatten()
    })
}

fn report(
    robot: &Robot,
    m: &Model,
    o: Outcome,
    nominal_status: Status,
    b: &Bounds,
    opt: &UncertainOptions,
    c0: [Interval; 3],
) -> CcUncertain {
    // Only the real poses in the ball are considered (SPEC section 5); the direct method
    // enlarges the ball to hold every model's real pose.
    let (ball, rot) = o.ball.unwrap_or((m.ball, m.rot));
    let xb = Model {
        ball,
        rot,
        ..m.clone()
    }
    .ball_box();
    let z_ball: Option<[Interval; NZ]> = o.z.map(|z| {
        std::array::from_fn(|k| {
            if k < 6 {
                z[k].intersection(xb[k])
            } else {
                z[k]
            }
        })
    });
    let slack = match (&z_ball, o.verdict) {
        (Some(z), Verdict::Robust) => slack_checks(robot, m, z, b, opt.slack_margin, c0),
        _ => Vec::new(),
    };
    CcUncertain {
        cables: m.cables.clone(),
        verdict: o.verdict,
        nominal_status,
        tensions: o.tensions.map(|t| t.to_vec()),
        position: z_ball.map(|z| [c0[0] + z[0], c0[1] + z[1], c0[2] + z[2]]),
        rotation_offset: z_ball.map(|z| [z[3], z[4], z[5]]),
        unique_in_ball: o.unique,
        every_model_enclosed: o.every_model,
        ball,
        ball_rotation: rot,
        witness: o.witness,
        pose_escape: o.escape,
        reason: o.reason,
        boxes: o.boxes,
        slack,
        max_scale: None,
        lowest_at: o.lowest_at.map(|l| {
            let surface = m.root[V].wid() > 0.0;
            l.iter()
                .map(|c| if surface { c.to_vec() } else { vec![c[0]] })
                .collect()
        }),
        pieces: o.pieces,
    }
}

/// The margin: bisection on the uniform scale `s` of the bounds, on proven verdicts
/// (robustness is monotone in `s`: the parameter boxes are nested), by
/// [`crate::solve::monotone::threshold`]: doubling from 1 while robust (up to the cap), then
/// bisecting between the largest robust scale and the smallest one not proven robust. A
/// witnessed scale is an upper bound of the margin; an undecided one narrows the search only.
pub fn max_scale<F>(opt: &UncertainOptions, mut verdict_at: F) -> ScaleMargin
where
    F: FnMut(f64) -> Verdict,
{
    use crate::solve::monotone::{threshold, MonotoneOptions, Proven};
    let t = threshold(
        &MonotoneOptions {
            start: 1.0,
            cap: opt.scale_cap,
            growth: 2.0,
            abs_tol: 0.0,
            rel_tol: opt.scale_tol,
            floor: 1e-6,
            max_evals: 60,
        },
        |s| match verdict_at(s) {
            Verdict::Robust => Proven::Yes,
            Verdict::NotRobust => Proven::No { bound: s },
            Verdict::Undecided => Proven::Unknown,
        },
    );
    ScaleMargin {
        lo: t.lo,
        hi: t.hi,
        undecided_at: t.unknown_at,
        hi_ball: None,
        evaluations: t.evaluations,
    }
}

/// Criterion 3 at a pose with the margin `max_scale` of the CC.
pub fn uncertain_with_margin(
    robot: &Robot,
    pose: &Pose,
    cables: &[usize],
    opt: &UncertainOptions,
) -> Result<CcUncertain> {
    let mut r = uncertain(robot, pose, cables, opt)?;
    // A scale whose bounds leave the domain (e.g. drho longer than a cable) counts as
    // undecided: the nominal bounds' errors were reported by the first call.
    // Scale 1 is the verdict just computed (with the full budget); the others get a
    // twentieth (an undecided step spends all of its budget).
    let first = r.verdict;
    let mut margin = max_scale(opt, |s| {
        if s == 1.0 {
            return first;
        }
        // A step whose float worst case over every model is not positive (above the float
        // limit of the margin, [`float_limit`]) cannot be proven by the direct method, which
        // encloses every model's real pose: it gets no direct budget beyond the root's test
        // (floats only choose where to spend; the relaxation still decides).
        let hopeless = !(float_worst_at(robot, pose, cables, opt, s) > 0.0);
        let o = UncertainOptions {
            bounds: opt.bounds.scaled(s),
            max_boxes: (opt.max_boxes / 20).max(1),
            tighten_boxes: 0,
            direct_boxes: if hopeless { 1 } else { opt.direct_boxes },
            ..opt.clone()
        };
        uncertain(robot, pose, cables, &o)
            .map(|r| r.verdict)
            .unwrap_or(Verdict::Undecided)
    });
    if margin.hi.is_none() {
        if let Some((hi, ball)) = margin_witness(robot, pose, cables, opt, margin.lo) {
            margin.hi = Some(hi);
            margin.hi_ball = Some(ball);
        }
    }
    r.max_scale = Some(margin);
    Ok(r)
}

/// Criterion 3 for every CC valid at the pose (nominal model), with margins, best margin
/// first (by the proven lower bound). The CCs run in parallel on all cores (rayon).
pub fn uncertain_rank(
    robot: &Robot,
    pose: &Pose,
    opt: &UncertainOptions,
) -> Result<Vec<CcUncertain>> {
    use rayon::prelude::*;
    let ccs = crate::statics::configurations(robot, pose)?;
    // one CC per core (RAYON_NUM_THREADS limits them)
    let valid: Vec<&Vec<usize>> = ccs
        .iter()
        .filter(|c| c.status == Status::Valid)
        .map(|c| &c.cables)
        .collect();
    let mut out = valid
        .par_iter()
        .map(|cc| uncertain_with_margin(robot, pose, cc, opt))
        .collect::<Result<Vec<_>>>()?;
    out.sort_by(|a, b| {
        let ka = a.max_scale.as_ref().map_or(0.0, |m| m.lo);
        let kb = b.max_scale.as_ref().map_or(0.0, |m| m.lo);
        kb.total_cmp(&ka).then_with(|| a.cables.cmp(&b.cables))
    });
    Ok(out)
}

/// Criterion 3 along a path: the nominal position follows `nominal(t)` for `t` in `t`,
/// orientation `rotation`, nominal lengths those of the nominal model at `c0(t)`; `t` is
/// one more uncertain parameter. `path_check` validates the path (frame) beforehand.
pub fn uncertain_along(
    robot: &Robot,
    rotation: &Rotation,
    cables: &[usize],
    t: (f64, f64),
    nominal: &NominalFn,
    opt: &UncertainOptions,
) -> Result<CcUncertain> {
    uncertain_on_carrier(robot, rotation, cables, [t, (0.0, 0.0)], nominal, opt)
}

/// Criterion 3 over a surface: the nominal position follows `nominal(u, v)` for `(u, v)` in
/// `u x v`, as [`uncertain_along`] with two carrier parameters.
pub fn uncertain_over(
    robot: &Robot,
    rotation: &Rotation,
    cables: &[usize],
    u: (f64, f64),
    v: (f64, f64),
    nominal: &NominalFn,
    opt: &UncertainOptions,
) -> Result<CcUncertain> {
    uncertain_on_carrier(robot, rotation, cables, [u, v], nominal, opt)
}

/// Criterion 3 on a carrier with parameter ranges `ranges` (`(t, v)`).
fn uncertain_on_carrier(
    robot: &Robot,
    rotation: &Rotation,
    cables: &[usize],
    ranges: [(f64, f64); 2],
    nominal: &NominalFn,
    opt: &UncertainOptions,
) -> Result<CcUncertain> {
    let cc = check_cc(robot, cables, "cc")?;
    check_bounds(&opt.bounds, opt)?;
    let carrier = ranges.map(|r| crate::interval::iv(r.0, r.1));
    let m = model(robot, rotation, &cc, &opt.bounds, opt, carrier, nominal)?;
    let (c_all, _, _) = nominal(carrier[0], carrier[1])?;
    for (j, &c) in cc.iter().enumerate() {
        let dn = sub(
            &add(&c_all, &mat_vec(&m.r0, &pt3(m.attach[j]))),
            &pt3(m.anchors[j]),
        );
        if !(norm3(&dn).inf() > opt.bounds.length) {
            let place = if carrier[1].wid() > 0.0 {
                "over the surface"
            } else {
                "along the path"
            };
            return Err(Error::argument("drho", format!("the length bound {} m is not proven smaller than the length of cable {c} {place}", opt.bounds.length)));
        }
    }
    let o = decide(&m, opt.max_boxes, opt.direct_boxes, opt.tighten_boxes)?;
    let o = limits::apply_limits(&m, o, &cc_limits(robot, &cc));
    // Validity on the whole carrier is checked by the caller (criteria::path_uncertain).
    let mut r = report(robot, &m, o, Status::Valid, &opt.bounds, opt, c_all);
    // The slack lengths along a path are per portion (`cablerank plan`); the position
    // enclosure is then over the whole carrier.
    r.slack.clear();
    Ok(r)
}
