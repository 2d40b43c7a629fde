//! Certified validity intervals of every 6-cable configuration along a path (SPEC sections
//! 2 and 3, the paper's Figure 2).
//!
//! A CC `S` is valid at `c` when `det M_S(c) != 0` and every `det M_S^(i)(c)` has the sign
//! of `det M_S(c)` (Cramer: `tau_i = rho_i det M_S^(i) / det M_S`, `rho_i > 0`). Along the
//! path each of these 7 determinants is `f_k(t) = p_k(c(t) - c0)`, where `p_k` is the exact
//! polynomial of [`cc_polynomials`] (interval coefficients) and `c0` the centre of the
//! path's bounding box.
//!
//! Method.
//! 1. The path is proven to stay within the robot's frame (interval enclosures of `c(T)`,
//!    bisecting as needed): `C` within the anchors' horizontal box, below the highest
//!    anchor, every attachment strictly below its anchor, the expression defined.
//! 2. One interval branch and bound over `t`, shared by all `7 x 28` functions (each box
//!    keeps the list of the functions not yet decided on it, so the path is evaluated once
//!    per box). On a box `T` the enclosure of `f_k(T)` is the intersection of the Taylor
//!    form of `p_k` on the box `c(T) - c0` and the mean-value form
//!    `f_k(t_m) + (grad p_k(c(T) - c0) . c'(T)) (T - t_m)`. A box is discarded for `f_k`
//!    only when `0` is proven outside `f_k(T)`, so no zero, and in particular no sign
//!    change, can be missed, however short the stretch between two zeros.
//! 3. Where the derivative enclosure excludes 0, `f_k` is strictly monotone on `T` and the
//!    interval Newton operator `N(X) = x_m - f_k(x_m) / f_k'(X)` contracts `X` onto its only
//!    possible zero (every zero of `f_k` in `X` lies in `N(X) ∩ X`; an empty intersection
//!    proves there is none). The zero is then certified by proven opposite signs of `f_k` at
//!    the two ends of `X` (widened within `T` while an end is within rounding of the zero),
//!    and the enclosure is narrowed to `tol` by bisection on proven signs where Newton stops
//!    short of it. A sign at a point comes from the polynomial, or, next to a zero where its
//!    enclosure contains 0, from the 6x6 determinant itself (interval Gaussian elimination,
//!    preconditioned near the singular set), which is not limited by the rounding of the
//!    polynomial's coefficients.
//! 4. Boxes narrower than `tol` on which neither is possible (a tangential zero, several zeros
//!    closer than `tol`) and boxes on which `|f_k|` is proven below its own rounding error
//!    (the determinant vanishes, possibly identically, along the path) are merged, then
//!    shrunk by bisection with the determinant itself (interval elimination on the 6x6
//!    matrix over `c(T)` proves it nonzero on a box); a piece left with proven opposite signs
//!    at its ends is a certified crossing (not simple), any other is reported undecided with
//!    the reason.
//! 5. Per CC, the crossings and undecided stretches of its 7 determinants cut `[t0, t1]`
//!    into open gaps on which every determinant has a constant proven sign; the status of the
//!    CC on a gap is its certified status at one interior point (the signs of the 7
//!    determinants there). A validity interval is a valid gap; each of its ends is the
//!    stretch (or merged cluster of stretches) that bounds the gap, or the path's end.
//!
//! What is proven: the CC is valid at every `t` with `start.hi < t < end.lo` (and at `t0`,
//! `t1` when an interval starts or ends there); it is not valid at
//! some point of each certified end enclosure (a determinant vanishes there) or beyond it (it
//! is invalid on the next gap), so each certified end encloses the end of the maximal
//! validity interval. An end is not certified when it is an undecided stretch between two
//! valid gaps: if no determinant vanishes there, the two intervals are one.
//! May depend on: `error`, `interval`, `solve`, `robot`, `statics`, `criteria`, `path`.

use super::limits_path::{cc_functions, direct_sign, status_with_wants, BoxForm, CcFunction};
use crate::error::{Error, Result, Source};
use crate::interval::{cross3, gauss_solve, iv, pt, pt3, sign, IVec3, Interval};
use crate::path::{Domain, Path};
use crate::robot::Robot;
use crate::solve::LocalForm;
use crate::statics::{
    cc_polynomials, combinations, gravity_wrench, rotated_attachments, CcPolynomials, Condition,
    Rotation, Status,
};

/// Options of [`segments`].
#[derive(Debug, Clone, Copy)]
pub struct SegmentOptions {
    /// Largest width of a certified crossing enclosure, in units of the parameter `t`
    /// (default 1e-10). Also the width below which a box is not split further.
    pub tol: f64,
    /// Budget of parameter boxes (joint branch and bound plus Newton steps); when it runs
    /// out, what is left is reported undecided.
    pub max_boxes: usize,
    /// Wall-clock budget (default 60 s); when it runs out, what is left is reported
    /// undecided, like the box budget. `None`: no time limit.
    pub time_limit: Option<std::time::Duration>,
}

impl Default for SegmentOptions {
    fn default() -> Self {
        SegmentOptions {
            tol: 1e-10,
            max_boxes: 2_000_000,
            time_limit: Some(std::time::Duration::from_secs(60)),
        }
    }
}

impl SegmentOptions {
    fn check(&self) -> Result<()> {
        if !(self.tol.is_finite() && self.tol > 0.0) {
            return Err(Error::argument(
                "--tol",
                format!(
                    "expected a positive tolerance on the parameter t, found {}",
                    self.tol
                ),
            ));
        }
        if self.max_boxes == 0 {
            return Err(Error::argument(
                "--max-boxes",
                "expected a positive number of boxes, found 0",
            ));
        }
        if !(1e-15..=1.0).contains(&self.tol) {
            return Err(Error::argument(
                "--tol",
                format!(
                    "expected a positive tolerance on the parameter t between 1e-15 and 1, found {:e}",
                    self.tol
                ),
            ));
        }
        if self.time_limit.is_some_and(|d| d.is_zero()) {
            return Err(Error::argument(
                "--time-limit",
                "expected a positive time limit in seconds, found 0",
            ));
        }
        Ok(())
    }
}

/// One end of a validity interval: the parameter where the CC stops (or starts) being
/// valid lies in `[lo, hi]`.
#[derive(Debug, Clone, PartialEq)]
pub struct IntervalEnd {
    pub lo: f64,
    pub hi: f64,
    /// False only when the end is an undecided stretch with the CC valid on both sides
    /// (then the interval may continue through it).
    pub certified: bool,
    /// The determinants with a certified sign change in `[lo, hi]` (empty at the path's
    /// ends and at undecided stretches).
    pub conditions: Vec<Condition>,
}

/// A maximal parameter interval on which a CC is valid.
#[derive(Debug, Clone, PartialEq)]
pub struct ValidInterval {
    /// `[t0, t0]` when the CC is valid from the start of the path.
    pub start: IntervalEnd,
    /// `[t1, t1]` when the CC is valid to the end of the path.
    pub end: IntervalEnd,
}

/// A certified sign change of one determinant: proven opposite signs at `lo` and `hi`.
#[derive(Debug, Clone, PartialEq)]
pub struct Crossing {
    pub lo: f64,
    pub hi: f64,
    pub condition: Condition,
    /// The determinant is proven strictly monotone around it (a single simple zero in
    /// `[lo, hi]`); false for a crossing found on a merged undecided stretch (odd number of
    /// zeros, counted with multiplicity).
    pub simple: bool,
}

/// A stretch of the path where a sign (of one determinant, or the CC's status) could not be
/// proven.
#[derive(Debug, Clone, PartialEq)]
pub struct Undecided {
    pub lo: f64,
    pub hi: f64,
    /// The determinant concerned; `None` for a gap whose status could not be proven.
    pub condition: Option<Condition>,
    pub reason: String,
}

/// The validity of one CC along the path.
#[derive(Debug, Clone, PartialEq)]
pub struct CcSegments {
    /// The cables, numbered from 1, increasing.
    pub cables: Vec<usize>,
    /// Maximal validity intervals, in increasing `t`.
    pub intervals: Vec<ValidInterval>,
    /// Every certified sign change of the 7 determinants of the CC, by increasing `lo`.
    pub crossings: Vec<Crossing>,
    /// Undecided stretches, by increasing `lo`.
    pub undecided: Vec<Undecided>,
}

impl CcSegments {
    /// Valid on some interval of the path.
    pub fn valid_somewhere(&self) -> bool {
        !self.intervals.is_empty()
    }
}

/// The validity intervals of every CC along a path.
#[derive(Debug, Clone)]
pub struct Segments {
    /// The parameter range `[t0, t1]`.
    pub range: (f64, f64),
    pub tol: f64,
    /// The point around which the determinants were expanded (world frame, m).
    pub c0: [f64; 3],
    /// Every 6-cable CC, in lexicographic order of the cables.
    pub configurations: Vec<CcSegments>,
    /// Parameter boxes processed.
    pub boxes: usize,
}

// ---------------------------------------------------------------------------------------
// The frame.

fn leaves(noun: &str, problem: String) -> Error {
    Error::InvalidPose {
        origin: Source::Argument(noun.into()),
        problem,
    }
}

/// What is checked against the frame: a path (`N = 1`) or a surface (`N = 2`), through the
/// enclosures of its positions over parameter boxes.
pub(super) struct FrameQuery<'a, const N: usize> {
    /// "path" or "surface", in messages.
    pub noun: &'static str,
    /// The option naming the expression: "--path" or "--surface".
    pub option: &'static str,
    /// The parameters' names: `["t"]` or `["u", "v"]`.
    pub names: [&'static str; N],
    pub ranges: [(f64, f64); N],
    /// `c(P)` (world frame) and whether the expression is defined on `P`.
    #[allow(clippy::type_complexity)]
    pub enclose: &'a dyn Fn(&[Interval; N]) -> ([Interval; 3], Domain),
    /// Floating-point `c(p)`, for messages.
    pub point: &'a dyn Fn([f64; N]) -> [f64; 3],
}

impl<const N: usize> FrameQuery<'_, N> {
    /// "at t = 0.5", "at (u, v) = (0.1, 2)".
    fn at(&self, p: [f64; N]) -> String {
        if N == 1 {
            format!("at {} = {}", self.names[0], p[0])
        } else {
            format!(
                "at ({}) = ({})",
                self.names.join(", "),
                p.iter()
                    .map(|x| x.to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        }
    }

    /// "for t in [0, 1]", "for u in [0, 1], v in [2, 3]" (or "at ..." for a single point).
    fn over(&self, b: &[(f64, f64); N]) -> String {
        if b.iter().all(|(lo, hi)| lo == hi) {
            return self.at(b.map(|x| x.0));
        }
        format!(
            "for {}",
            (0..N)
                .map(|k| format!("{} in [{}, {}]", self.names[k], b[k].0, b[k].1))
                .collect::<Vec<_>>()
                .join(", ")
        )
    }
}

/// What the frame check proves on a parameter box.
enum FrameCheck {
    /// Every condition holds on the whole box.
    Inside,
    /// Some condition fails on the whole box (the message says which).
    Outside(String),
    /// Neither could be proven.
    Unknown,
}

/// The conditions of a suspended pose (SPEC section 1, as checked by `pose_geometry` at a
/// point) on the box `c` of positions: `C` within the anchors' horizontal box and below
/// the highest anchor, every attachment strictly below its anchor. `at` names the place.
fn frame_check(
    robot: &Robot,
    rb: &[IVec3],
    noun: &str,
    c: &[Interval; 3],
    dom: Domain,
    at: &str,
    p: [f64; 3],
) -> FrameCheck {
    if let Domain::Undefined { .. } = dom {
        return FrameCheck::Outside(format!("the {noun} expression is undefined {at} ({dom})"));
    }
    if !dom.is_defined() {
        return FrameCheck::Unknown;
    }
    let (lo, hi) = robot.anchor_bounds();
    let place = format!(
        "the {noun} leaves the robot's frame {at}: C = ({}, {}, {})",
        p[0], p[1], p[2]
    );
    let mut unknown = false;
    for k in 0..2 {
        if c[k].sup() < lo[k] || c[k].inf() > hi[k] {
            return FrameCheck::Outside(format!(
                "{place} has {} outside the anchors' range [{}, {}]",
                ["x", "y"][k],
                lo[k],
                hi[k]
            ));
        }
        unknown |= !(c[k].inf() >= lo[k] && c[k].sup() <= hi[k]);
    }
    if c[2].inf() >= hi[2] {
        return FrameCheck::Outside(format!(
            "{place} is not below the highest anchor (z = {})",
            hi[2]
        ));
    }
    unknown |= !(c[2].sup() < hi[2]);
    for (i, (r, cable)) in rb.iter().zip(robot.cables()).enumerate() {
        // Suspended: b_z - a_z = c_z + (R B_i)_z - a_z < 0.
        let dz = c[2] + r[2] - pt(cable.anchor[2]);
        if dz.inf() >= 0.0 {
            return FrameCheck::Outside(format!("{place}: the attachment of cable {} is not below its anchor (the robot is not suspended there)", i + 1));
        }
        unknown |= !(dz.sup() < 0.0);
    }
    if unknown {
        FrameCheck::Unknown
    } else {
        FrameCheck::Inside
    }
}

/// Prove that the path or surface stays within the robot's frame and is defined on its
/// whole parameter box, bisecting until every box is proven inside; returns the hull of its
/// positions (lower and upper corners, world frame).
pub(super) fn check_frame<const N: usize>(
    robot: &Robot,
    rotation: &Rotation,
    q: &FrameQuery<N>,
) -> Result<([f64; 3], [f64; 3])> {
    const MAX_BOXES: usize = 200_000;
    let rb = rotated_attachments(robot, rotation);
    let ranges = q.ranges;
    // Left first: the first box proven outside is where the path first leaves the frame
    // (up to the boxes left undecided before it).
    let mut stack = vec![ranges];
    let mut hull = [Interval::EMPTY; 3];
    let mut boxes = 0usize;
    let undefined = |msg: String, dom: Domain| {
        if matches!(dom, Domain::Undefined { .. }) {
            Error::argument(q.option, msg)
        } else {
            leaves(q.noun, msg)
        }
    };
    while let Some(b) = stack.pop() {
        boxes += 1;
        let (c, dom) = (q.enclose)(&b.map(|(lo, hi)| iv(lo, hi)));
        let lower = b.map(|x| x.0);
        // Proven on all of the box, so at its lower corner in particular.
        let at = q.at(lower);
        match frame_check(robot, &rb, q.noun, &c, dom, &at, (q.point)(lower)) {
            FrameCheck::Inside => {
                for k in 0..3 {
                    hull[k] = hull[k].convex_hull(c[k]);
                }
                continue;
            }
            FrameCheck::Outside(msg) => {
                // An undefined expression is named over the whole box; a position outside the
                // frame at the box's lower corner.
                let msg = if matches!(dom, Domain::Undefined { .. }) {
                    msg.replacen(&at, &q.over(&b), 1)
                } else {
                    msg
                };
                return Err(undefined(msg, dom));
            }
            FrameCheck::Unknown => {}
        }
        // Split the parameter of largest width relative to its range, when it can be.
        let split = (0..N)
            .filter(|&k| {
                let (lo, hi) = b[k];
                let m = lo + 0.5 * (hi - lo);
                hi - lo > 1e-12 * lo.abs().max(hi.abs()).max(1.0) && m > lo && m < hi
            })
            .max_by(|&x, &y| {
                let rel = |k: usize| (b[k].1 - b[k].0) / (ranges[k].1 - ranges[k].0);
                rel(x).total_cmp(&rel(y))
            });
        let mid = b.map(|(lo, hi)| lo + 0.5 * (hi - lo));
        match split {
            Some(k) if boxes <= MAX_BOXES => {
                let (mut left, mut right) = (b, b);
                left[k].1 = mid[k];
                right[k].0 = mid[k];
                stack.push(right);
                stack.push(left);
            }
            _ => {
                // Report a violation proven at one of the box's points when there is one (the
                // box straddles the frame's boundary or the expression's domain).
                for p in [lower, mid, b.map(|x| x.1)] {
                    let (cm, dm) = (q.enclose)(&p.map(pt));
                    if let FrameCheck::Outside(msg) =
                        frame_check(robot, &rb, q.noun, &cm, dm, &q.at(p), (q.point)(p))
                    {
                        return Err(undefined(msg, dm));
                    }
                }
                let p = (q.point)(mid);
                let why = if !dom.is_defined() {
                    format!("the expression may be undefined there ({dom})")
                } else {
                    "it comes too close to the frame's boundary".to_string()
                };
                return Err(leaves(
                    q.noun,
                    format!("cannot prove that the {} stays within the robot's frame near {} (C = ({}, {}, {})): {why}", q.noun, q.at(mid).trim_start_matches("at "), p[0], p[1], p[2]),
                ));
            }
        }
    }
    Ok((hull.map(|x| x.inf()), hull.map(|x| x.sup())))
}

// ---------------------------------------------------------------------------------------
// Enclosures of the determinants along the path.

/// A path or surface on a parameter box `T` (`N` parameters), offset by `-c0`.
pub(super) struct Probe<const N: usize> {
    pub t: [Interval; N],
    /// The box's centre.
    pub tm: [f64; N],
    /// `c(T) - c0`.
    pub c: [Interval; 3],
    /// `dc/dt_k (T)`.
    pub dc: [[Interval; 3]; N],
    /// `c(t_m) - c0`.
    pub cm: [Interval; 3],
    pub defined: bool,
}

/// Enclosures of one determinant on a probe.
#[derive(Debug, Clone, Copy)]
pub(super) struct FEnc<const N: usize> {
    /// `f(T)`.
    pub f: Interval,
    /// `f(t_m)`.
    pub fm: Interval,
    /// `df/dt_k (T)`.
    pub fp: [Interval; N],
}

/// A centre `m` and radius `r` with `m +- r` containing the box `b` (rounded outward).
fn centre_radius(b: &[Interval; 3], m: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|l| {
        (pt(b[l].sup()) - pt(m[l]))
            .sup()
            .max((pt(m[l]) - pt(b[l].inf())).sup())
            .max(0.0)
    })
}

fn mid3(b: &[Interval; 3]) -> [f64; 3] {
    [b[0].mid(), b[1].mid(), b[2].mid()]
}

/// `p` on the box `b` (a Taylor form, or a tension compared with its limit), e.g. a tiny
/// box around one point of the path.
pub(super) fn enclose_on_box<F: BoxForm>(tf: &F, b: &[Interval; 3]) -> Interval {
    let m = mid3(b);
    tf.expand_on(m, centre_radius(b, m)).range()
}

/// The determinant `f(t) = p(c(t) - c0)` on a probe: the Taylor form of `p` on the box of
/// positions, intersected with the mean-value form in the parameters.
pub(super) fn enclose<F: BoxForm, const N: usize>(tf: &F, p: &Probe<N>) -> FEnc<N> {
    let m = mid3(&p.cm);
    let hull: [Interval; 3] = std::array::from_fn(|l| p.c[l].convex_hull(p.cm[l]));
    let e = tf.expand_on(m, centre_radius(&hull, m));
    let g = e.grad_range();
    // f(t_m) = p(m + h) with h in c(t_m) - m: mean value theorem on the segment [m, m + h],
    // which lies in the box.
    let fm = e.value_at_centre()
        + g[0] * (p.cm[0] - pt(m[0]))
        + g[1] * (p.cm[1] - pt(m[1]))
        + g[2] * (p.cm[2] - pt(m[2]));
    // df/dt_k (T) = grad p(c(T) - c0) . c_k(T) (chain rule; one-sided derivatives at vertices).
    let fp: [Interval; N] =
        std::array::from_fn(|k| g[0] * p.dc[k][0] + g[1] * p.dc[k][1] + g[2] * p.dc[k][2]);
    let natural = e.range();
    // Mean-value form: f(t) = f(t_m) + sum_k df/dt_k(xi) (t_k - t_m,k) with xi in T (T convex).
    let mv = (0..N).fold(fm, |acc, k| acc + fp[k] * (p.t[k] - pt(p.tm[k])));
    let f = natural.intersection(mv);
    // Both contain f(T); an empty intersection is impossible, but never conclude from it.
    FEnc {
        f: if f.is_empty() { natural } else { f },
        fm,
        fp,
    }
}

/// Proven sign of `det A` for every real matrix in the interval matrix `a`, or `None`.
///
/// First plain interval Gaussian elimination (the product of the pivots). Where a pivot
/// contains 0 (`A` nearly singular), the preconditioned form of Rump: with `P mid(A) ≈ L U`
/// in floating point, `X_L ≈ L^-1` unit lower triangular and `X_U ≈ U^-1` upper triangular,
/// `B = X_L P A X_U` (enclosed with intervals) is close to the identity, and
/// `det B = det P det A prod_i (X_U)_ii` exactly (`det X_L = 1`), so
/// `sign det A = sign det P * sign det B * prod_i sign (X_U)_ii`; elimination on `B` has no
/// error growth, which proves the sign much closer to the singular set. The floating-point
/// factors only condition the computation.
fn det_sign(a: &[[Interval; 6]; 6]) -> Option<i8> {
    if let Ok((_, s)) = gauss_solve(*a, [pt(0.0); 6]) {
        return Some(s);
    }
    const N: usize = 6;
    let mut lu: [[f64; N]; N] = std::array::from_fn(|i| std::array::from_fn(|j| a[i][j].mid()));
    if lu.iter().flatten().any(|x| !x.is_finite()) {
        return None;
    }
    let mut perm: [usize; N] = std::array::from_fn(|i| i);
    let mut sign_p: i8 = 1;
    for k in 0..N {
        let p = (k..N)
            .max_by(|&x, &y| lu[x][k].abs().total_cmp(&lu[y][k].abs()))
            .unwrap_or(k);
        if lu[p][k] == 0.0 {
            return None;
        }
        if p != k {
            lu.swap(p, k);
            perm.swap(p, k);
            sign_p = -sign_p;
        }
        for r in k + 1..N {
            let f = lu[r][k] / lu[k][k];
            lu[r][k] = f;
            for c in k + 1..N {
                lu[r][c] -= f * lu[k][c];
            }
        }
    }
    // X_L: inverse of the unit lower factor (exactly unit lower triangular).
    let mut xl = [[0.0f64; N]; N];
    for j in 0..N {
        xl[j][j] = 1.0;
        for i in j + 1..N {
            let mut s = 0.0;
            for k in j..i {
                s -= lu[i][k] * xl[k][j];
            }
            xl[i][j] = s;
        }
    }
    // X_U: inverse of the upper factor (exactly upper triangular).
    let mut xu = [[0.0f64; N]; N];
    for j in (0..N).rev() {
        xu[j][j] = 1.0 / lu[j][j];
        for i in (0..j).rev() {
            let mut s = 0.0;
            for k in i + 1..=j {
                s -= lu[i][k] * xu[k][j];
            }
            xu[i][j] = s / lu[i][i];
        }
    }
    if xl.iter().chain(xu.iter()).flatten().any(|x| !x.is_finite()) {
        return None;
    }
    let mut sign_u: i8 = 1;
    for i in 0..N {
        if xu[i][i] < 0.0 {
            sign_u = -sign_u;
        } else if xu[i][i] == 0.0 {
            return None;
        }
    }
    // B = X_L (P A) X_U with intervals.
    let pa: [[Interval; N]; N] = std::array::from_fn(|i| a[perm[i]]);
    let mut la = [[pt(0.0); N]; N];
    for i in 0..N {
        for j in 0..N {
            let mut s = pt(0.0);
            for k in 0..=i {
                if xl[i][k] != 0.0 {
                    s += pt(xl[i][k]) * pa[k][j];
                }
            }
            la[i][j] = s;
        }
    }
    let mut b = [[pt(0.0); N]; N];
    for i in 0..N {
        for j in 0..N {
            let mut s = pt(0.0);
            for k in 0..=j {
                if xu[k][j] != 0.0 {
                    s += la[i][k] * pt(xu[k][j]);
                }
            }
            b[i][j] = s;
        }
    }
    gauss_solve(b, [pt(0.0); N])
        .ok()
        .map(|(_, s)| s * sign_p * sign_u)
}

/// What the direct determinants need: per cable `R B_i` and `A_i`, and the gravity wrench.
pub(super) struct DirectGeometry {
    cables: Vec<(IVec3, IVec3)>,
    wrench: [Interval; 6],
}

impl DirectGeometry {
    pub fn new(robot: &Robot, rotation: &Rotation) -> DirectGeometry {
        let rb = rotated_attachments(robot, rotation);
        DirectGeometry {
            cables: robot
                .cables()
                .iter()
                .zip(rb)
                .map(|(c, r)| (r, pt3(c.anchor)))
                .collect(),
            wrench: gravity_wrench(robot, rotation),
        }
    }

    /// Sign of determinant `j` of the CC `cables` (`j < 6`: `det M_S^(j)`, the `j`-th cable's
    /// column replaced by `F`; `j = 6`: `det M_S`) for every position in the box `c` (world
    /// frame), computed directly: interval Gaussian elimination on the 6x6 matrix proves it
    /// regular and gives the sign of its determinant ([`det_sign`]). Tighter than the
    /// expanded polynomial next to a zero, whose coefficients carry the rounding of the
    /// expansion.
    pub fn sign(&self, cables: &[usize], j: usize, c: &[Interval; 3]) -> Option<i8> {
        det_sign(&self.matrix(cables, Some(j).filter(|&j| j < 6), c))
    }

    /// `M_S` on the box `c` of positions (world frame), with the column of the `j`-th cable
    /// replaced by `F` when `j` is given.
    pub(super) fn matrix(
        &self,
        cables: &[usize],
        j: Option<usize>,
        c: &[Interval; 3],
    ) -> [[Interval; 6]; 6] {
        let mut a = [[pt(0.0); 6]; 6];
        for (k, &cable) in cables.iter().enumerate() {
            let col: [Interval; 6] = if Some(k) == j {
                self.wrench
            } else {
                let (rb, anchor) = &self.cables[cable - 1];
                // b_i - a_i = c + R B_i - A_i; the moment row is (R B_i) x (b_i - a_i).
                let dv: IVec3 = std::array::from_fn(|l| c[l] + rb[l] - anchor[l]);
                let m = cross3(rb, &dv);
                [dv[0], dv[1], dv[2], m[0], m[1], m[2]]
            };
            for r in 0..6 {
                a[r][k] = col[r];
            }
        }
        a
    }

    /// The gravity wrench `F`.
    pub(super) fn wrench(&self) -> [Interval; 6] {
        self.wrench
    }

    /// The length `rho = |c + R B_i - A_i|` of cable `cable` (numbered from 1) on the box `c`.
    pub(super) fn length(&self, cable: usize, c: &[Interval; 3]) -> Interval {
        let (rb, anchor) = &self.cables[cable - 1];
        (0..3)
            .fold(pt(0.0), |s, l| s + (c[l] + rb[l] - anchor[l]).sqr())
            .sqrt()
    }
}

/// One of the functions of every CC (its 7 determinants without limits).
struct Det<'a> {
    cc: usize,
    f: CcFunction<'a>,
}

/// Why a stretch of one determinant was left undecided.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Pending {
    /// Narrower than `tol` without a proven sign change or sign.
    Width,
    /// `|f|` proven below its own rounding error.
    Noise,
    /// The box budget ran out.
    Budget,
}

impl Pending {
    fn reason(&self) -> &'static str {
        match self {
            Pending::Width => "no sign of the determinant can be proven on this stretch narrower than the tolerance, and no sign change either (a tangential zero, or zeros closer together than the tolerance)",
            Pending::Noise => "the determinant is within rounding error of 0 on this stretch (a tangential zero, or it vanishes identically along the path)",
            Pending::Budget => "the box or time budget ran out before this stretch was decided",
        }
    }
}

#[derive(Debug, Clone)]
enum EventKind {
    Crossing { simple: bool },
    Undecided(String),
}

#[derive(Debug, Clone)]
struct Event {
    lo: f64,
    hi: f64,
    kind: EventKind,
}

struct Work<'a> {
    path: &'a Path,
    c0: [Interval; 3],
    dets: Vec<Det<'a>>,
    /// The functions of CC `k` are `dets[starts[k]..starts[k + 1]]`.
    starts: Vec<usize>,
    /// For the direct determinants.
    geometry: DirectGeometry,
    /// The cables of each CC, numbered from 1.
    ccs: Vec<Vec<usize>>,
    tol: f64,
    max_boxes: usize,
    deadline: Option<std::time::Instant>,
    boxes: usize,
    events: Vec<Vec<Event>>,
    pending: Vec<Vec<(f64, f64, Pending)>>,
}

impl<'a> Work<'a> {
    /// The box or the time budget has run out.
    fn exhausted(&self) -> bool {
        self.boxes >= self.max_boxes
            || self
                .deadline
                .is_some_and(|d| std::time::Instant::now() >= d)
    }

    fn probe(&mut self, lo: f64, hi: f64) -> Probe<1> {
        self.boxes += 1;
        let tm = lo + 0.5 * (hi - lo);
        let t = iv(lo, hi);
        let e = self.path.enclose(t);
        let (cm, dm) = if lo == hi {
            (e.c, e.domain)
        } else {
            self.path.enclose_value(pt(tm))
        };
        let c0 = self.c0;
        Probe {
            t: [t],
            tm: [tm],
            c: std::array::from_fn(|l| e.c[l] - c0[l]),
            dc: [e.dc],
            cm: std::array::from_fn(|l| cm[l] - c0[l]),
            defined: e.domain.is_defined() && dm.is_defined(),
        }
    }

    /// Enclosure of `c(t)` (world frame) at one parameter value.
    fn point(&mut self, t: f64) -> Option<[Interval; 3]> {
        self.boxes += 1;
        let (c, dom) = self.path.enclose_value(pt(t));
        if !dom.is_defined() {
            return None;
        }
        Some(c)
    }

    fn offset(&self, c: &[Interval; 3]) -> [Interval; 3] {
        std::array::from_fn(|l| c[l] - self.c0[l])
    }

    /// Sign of determinant `d` for every position in the box `c` (world frame), computed
    /// directly ([`DirectGeometry::sign`]).
    fn sign_direct(&self, d: usize, c: &[Interval; 3]) -> Option<i8> {
        let det = &self.dets[d];
        direct_sign(&self.geometry, &self.ccs[det.cc], &det.f, c)
    }

    /// Proven sign of determinant `d` at `t`: from its polynomial, else computed directly.
    fn sign_at(&mut self, d: usize, t: f64) -> Option<i8> {
        let c = self.point(t)?;
        sign(enclose_on_box(&self.dets[d].f.field, &self.offset(&c)))
            .or_else(|| self.sign_direct(d, &c))
    }

    /// The joint branch and bound over `[t0, t1]`.
    fn run(&mut self) {
        let (t0, t1) = self.path.range();
        let mut stack: Vec<(f64, f64, Vec<u32>)> =
            vec![(t0, t1, (0..self.dets.len() as u32).collect())];
        while let Some((lo, hi, active)) = stack.pop() {
            if self.exhausted() {
                for &d in &active {
                    self.pending[d as usize].push((lo, hi, Pending::Budget));
                }
                continue;
            }
            let p = self.probe(lo, hi);
            let mut keep = Vec::new();
            let can_split = hi - lo > self.tol && p.tm[0] > lo && p.tm[0] < hi;
            for &d in &active {
                if !p.defined {
                    keep.push(d);
                    continue;
                }
                let e = enclose(&self.dets[d as usize].f.field, &p);
                if sign(e.f).is_some() {
                    continue; // no zero of f_d on T
                }
                if sign(e.fp[0]).is_some() {
                    self.newton(d as usize, lo, hi, e, &p);
                    continue;
                }
                if e.fm.wid().is_finite() && e.f.mag() <= 4.0 * e.fm.wid() {
                    self.pending[d as usize].push((lo, hi, Pending::Noise));
                    continue;
                }
                keep.push(d);
            }
            if keep.is_empty() {
                continue;
            }
            if !can_split {
                for &d in &keep {
                    self.pending[d as usize].push((lo, hi, Pending::Width));
                }
                continue;
            }
            stack.push((p.tm[0], hi, keep.clone()));
            stack.push((lo, p.tm[0], keep));
        }
    }

    /// `f_d` is strictly monotone on `mono = [lo, hi]` (its derivative enclosure `e.fp`
    /// excludes 0): isolate its zero, if any, with the interval Newton operator.
    fn newton(&mut self, d: usize, lo: f64, hi: f64, e: FEnc<1>, p: &Probe<1>) {
        let mono = (lo, hi);
        let (mut x, mut e, mut tm, mut fp_prev) = (iv(lo, hi), e, p.tm[0], e.fp[0]);
        loop {
            if sign(e.f).is_some() {
                return;
            }
            // Both enclose f' on X (X lies in every previous box).
            let fp = {
                let i = e.fp[0].intersection(fp_prev);
                if i.is_empty() || sign(i).is_none() {
                    fp_prev
                } else {
                    i
                }
            };
            // Every zero of f in X lies in N(X) = t_m - f(t_m) / f'(X).
            let n = (pt(tm) - e.fm / fp).intersection(x);
            if n.is_empty() {
                return;
            }
            let progress = n.wid() < x.wid();
            x = n;
            if x.wid() <= self.tol || !progress {
                break;
            }
            if self.exhausted() {
                self.pending[d].push((x.inf(), x.sup(), Pending::Budget));
                return;
            }
            fp_prev = fp;
            let q = self.probe(x.inf(), x.sup());
            if !q.defined {
                break;
            }
            tm = q.tm[0];
            e = enclose(&self.dets[d].f.field, &q);
        }
        self.certify(d, mono, x.inf(), x.sup());
    }

    /// Every zero of `f_d` in `mono` lies in `[a, b]` and `f_d` is monotone on `mono`: prove
    /// the sign change with the signs at the ends, widening `[a, b]` within `mono` (where
    /// `f_d != 0`) while an end is within rounding of the zero; then bisect on proven signs
    /// down to `tol` where Newton stopped short of it.
    fn certify(&mut self, d: usize, mono: (f64, f64), a: f64, b: f64) {
        let (mut lo, mut hi) = (a, b);
        let (mut slo, mut shi) = (self.sign_at(d, lo), self.sign_at(d, hi));
        let mut w = (b - a).max(f64::EPSILON * a.abs().max(b.abs()).max(f64::MIN_POSITIVE));
        for _ in 0..80 {
            if slo.is_some() && shi.is_some() {
                break;
            }
            let (nlo, nhi) = ((a - w).max(mono.0), (b + w).min(mono.1));
            if (slo.is_some() || nlo == lo) && (shi.is_some() || nhi == hi) {
                break;
            }
            if slo.is_none() && nlo < lo {
                lo = nlo;
                slo = self.sign_at(d, lo);
            }
            if shi.is_none() && nhi > hi {
                hi = nhi;
                shi = self.sign_at(d, hi);
            }
            w *= 2.0;
        }
        match (slo, shi) {
            (Some(x), Some(y)) if x != y => {
                // Bisection on proven signs: the sign change stays between lo and hi.
                // When the sign at the middle is within rounding of 0, a point a quarter
                // away still halves the stretch on one side.
                'bisect: while hi - lo > self.tol {
                    for frac in [0.5, 0.25, 0.75] {
                        let m = lo + frac * (hi - lo);
                        if !(m > lo && m < hi) {
                            break 'bisect;
                        }
                        match self.sign_at(d, m) {
                            Some(s) if s == x => lo = m,
                            Some(_) => hi = m,
                            None => continue,
                        }
                        continue 'bisect;
                    }
                    break;
                }
                self.events[d].push(Event { lo, hi, kind: EventKind::Crossing { simple: true } });
            }
            // Monotone with the same sign at both ends: no zero.
            (Some(_), Some(_)) => {}
            _ => self.events[d].push(Event {
                lo,
                hi,
                kind: EventKind::Undecided("a zero of the determinant whose sign change cannot be proven (the values next to it are within rounding error of 0)".into()),
            }),
        }
    }

    /// Merge the undecided boxes of each determinant into stretches; a stretch with proven
    /// opposite signs at its ends is a certified (non-simple) crossing.
    fn settle_pending(&mut self) {
        for d in 0..self.dets.len() {
            let mut v = std::mem::take(&mut self.pending[d]);
            v.sort_by(|x, y| x.0.total_cmp(&y.0));
            let mut merged: Vec<(f64, f64, Vec<Pending>)> = Vec::new();
            for (lo, hi, why) in v {
                match merged.last_mut() {
                    Some(m) if lo <= m.1 => {
                        m.1 = m.1.max(hi);
                        if !m.2.contains(&why) {
                            m.2.push(why);
                        }
                    }
                    _ => merged.push((lo, hi, vec![why])),
                }
            }
            for (lo, hi, mut why) in merged {
                why.sort();
                let pieces = if why.contains(&Pending::Budget) {
                    vec![(lo, hi)]
                } else {
                    self.refine_direct(d, lo, hi)
                };
                for (a, b) in pieces {
                    // f_d has no zero outside its events, so the signs at the ends of a
                    // piece are those next to it.
                    let (sa, sb) = (self.sign_at(d, a), self.sign_at(d, b));
                    let kind = match (sa, sb) {
                        (Some(x), Some(y)) if x != y => EventKind::Crossing { simple: false },
                        _ => EventKind::Undecided(
                            why.iter()
                                .map(|w| w.reason())
                                .collect::<Vec<_>>()
                                .join("; "),
                        ),
                    };
                    self.events[d].push(Event { lo: a, hi: b, kind });
                }
            }
        }
    }

    /// Shrink an undecided stretch of determinant `d` with the direct determinant on
    /// parameter boxes: where interval elimination proves the 6x6 matrix regular for every
    /// position in `c(T)`, the determinant has no zero on `T`. Returns what is left, merged,
    /// in increasing order.
    fn refine_direct(&mut self, d: usize, lo: f64, hi: f64) -> Vec<(f64, f64)> {
        let mut out: Vec<(f64, f64)> = Vec::new();
        let mut stack = vec![(lo, hi)];
        let mut budget = 20_000usize;
        while let Some((a, b)) = stack.pop() {
            self.boxes += 1;
            let (c, dom) = self.path.enclose_value(iv(a, b));
            if dom.is_defined() && self.sign_direct(d, &c).is_some() {
                continue;
            }
            let m = a + 0.5 * (b - a);
            if b - a <= self.tol || !(m > a && m < b) || budget == 0 || self.exhausted() {
                match out.last_mut() {
                    Some(l) if a <= l.1 => l.1 = l.1.max(b),
                    _ => out.push((a, b)),
                }
                continue;
            }
            budget -= 1;
            stack.push((m, b));
            stack.push((a, m));
        }
        out
    }

    /// Certified status of CC `k` at the parameter `t`, from the signs of its functions
    /// (without limits: valid when every `det M_S^(i)` has the sign of `det M_S`).
    fn status_at(&mut self, k: usize, t: f64) -> Status {
        let c = match self.point(t) {
            Some(c) => c,
            None => return Status::Undecided,
        };
        let off = self.offset(&c);
        let fs = self.starts[k]..self.starts[k + 1];
        let s: Vec<Option<i8>> = fs
            .clone()
            .map(|d| {
                sign(enclose_on_box(&self.dets[d].f.field, &off))
                    .or_else(|| self.sign_direct(d, &c))
            })
            .collect();
        let want: Vec<i8> = fs.map(|d| self.dets[d].f.want).collect();
        status_with_wants(&s, &want)
    }
}

/// The tolerance must be representable at the parameter values of the range (at least 4
/// ulps of its largest end) and below the range's length, else no box can be split to it.
fn check_tol_range(tol: f64, (t0, t1): (f64, f64)) -> Result<()> {
    let ulps = 4.0 * f64::EPSILON * t0.abs().max(t1.abs());
    if tol < ulps || (t1 > t0 && tol >= t1 - t0) {
        return Err(Error::argument(
            "--tol",
            format!(
                "the tolerance {tol:e} on the parameter t does not fit the range [{t0:e}, {t1:e}] of t: expected --tol between {ulps:e} (4 ulps of the range's ends, the finest doubles there can resolve) and the range's length {:e}",
                t1 - t0
            ),
        ));
    }
    Ok(())
}

/// True when every event of the cluster `cl` is a certified simple crossing of `condition`
/// (no undecided event and no non-simple crossing lies in it).
fn all_events_simple(
    crossings: &[Crossing],
    undecided: &[Undecided],
    cl: &Cluster,
    condition: Condition,
) -> bool {
    let inside = |lo: f64, hi: f64| lo >= cl.lo && hi <= cl.hi;
    !undecided.iter().any(|u| inside(u.lo, u.hi))
        && crossings
            .iter()
            .filter(|c| inside(c.lo, c.hi))
            .all(|c| c.simple && c.condition == condition)
}

/// A cluster of overlapping events of the determinants of one CC.
struct Cluster {
    lo: f64,
    hi: f64,
    crossings: Vec<Condition>,
}

/// The validity intervals of every 6-cable CC of `robot` along `path` at constant
/// orientation `rotation` (SPEC sections 2 and 3). See the module documentation for the
/// method and what is proven.
///
/// Errors: invalid options; a path that leaves the robot's frame or whose expression is not
/// defined on the whole range; a path on which no CC is valid anywhere.
pub fn segments(
    robot: &Robot,
    path: &Path,
    rotation: &Rotation,
    opts: &SegmentOptions,
) -> Result<Segments> {
    opts.check()?;
    check_tol_range(opts.tol, path.range())?;
    crate::statics::check_cc_count(robot)?;
    let query = FrameQuery {
        noun: "path",
        option: "--path",
        names: ["t"],
        ranges: [path.range()],
        enclose: &|t: &[Interval; 1]| path.enclose_value(t[0]),
        point: &|t: [f64; 1]| path.point_f64(t[0]),
    };
    let (lo, hi) = check_frame(robot, rotation, &query)?;
    let c0: [f64; 3] = std::array::from_fn(|l| lo[l] + 0.5 * (hi[l] - lo[l]));
    let ccs: Vec<Vec<usize>> = combinations(robot.num_cables(), 6)
        .into_iter()
        .map(|s| s.iter().map(|i| i + 1).collect())
        .collect();
    // The polynomials are kept only for the limit fields, which borrow them.
    let limited: Vec<CcPolynomials> = if robot.unlimited() {
        Vec::new()
    } else {
        ccs.iter()
            .map(|cables| cc_polynomials(robot, rotation, c0, cables))
            .collect()
    };
    let mut dets = Vec::with_capacity(7 * ccs.len());
    let mut starts = vec![0];
    for (k, cables) in ccs.iter().enumerate() {
        let functions = match limited.get(k) {
            Some(p) => cc_functions(robot, p, Some(p)),
            None => cc_functions(robot, &cc_polynomials(robot, rotation, c0, cables), None),
        };
        dets.extend(functions.into_iter().map(|f| Det { cc: k, f }));
        starts.push(dets.len());
    }
    let n = dets.len();
    let mut w = Work {
        path,
        c0: c0.map(pt),
        dets,
        starts,
        geometry: DirectGeometry::new(robot, rotation),
        ccs: ccs.clone(),
        tol: opts.tol,
        max_boxes: opts.max_boxes,
        deadline: opts.time_limit.map(|d| std::time::Instant::now() + d),
        boxes: 0,
        events: vec![Vec::new(); n],
        pending: vec![Vec::new(); n],
    };
    w.run();
    w.settle_pending();
    let (t0, t1) = path.range();
    let mut configurations = Vec::with_capacity(ccs.len());
    for (k, cables) in ccs.iter().enumerate() {
        let fs = w.starts[k]..w.starts[k + 1];
        let mut crossings = Vec::new();
        let mut undecided = Vec::new();
        let mut all: Vec<(f64, f64, Option<Condition>)> = Vec::new();
        for j in fs {
            let condition = w.dets[j].f.condition;
            for ev in &w.events[j] {
                match &ev.kind {
                    EventKind::Crossing { simple } => {
                        crossings.push(Crossing {
                            lo: ev.lo,
                            hi: ev.hi,
                            condition,
                            simple: *simple,
                        });
                        all.push((ev.lo, ev.hi, Some(condition)));
                    }
                    EventKind::Undecided(reason) => {
                        undecided.push(Undecided {
                            lo: ev.lo,
                            hi: ev.hi,
                            condition: Some(condition),
                            reason: reason.clone(),
                        });
                        all.push((ev.lo, ev.hi, None));
                    }
                }
            }
        }
        all.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut clusters: Vec<Cluster> = Vec::new();
        for (lo, hi, c) in all {
            match clusters.last_mut() {
                Some(cl) if lo <= cl.hi => {
                    cl.hi = cl.hi.max(hi);
                    if let Some(c) = c {
                        if !cl.crossings.contains(&c) {
                            cl.crossings.push(c);
                        }
                    }
                }
                _ => clusters.push(Cluster {
                    lo,
                    hi,
                    crossings: c.into_iter().collect(),
                }),
            }
        }
        for cl in &mut clusters {
            cl.crossings.sort();
        }
        // Gaps: gap g lies between cluster g-1 and cluster g (gap 0 starts at t0, gap nc
        // ends at t1). Merged clusters are disjoint, so inner gaps are never empty.
        let nc = clusters.len();
        let gaps: Vec<Option<(f64, f64)>> = (0..=nc)
            .map(|g| {
                let a = if g == 0 { t0 } else { clusters[g - 1].hi };
                let b = if g == nc { t1 } else { clusters[g].lo };
                if a < b || (g == 0 && g == nc) {
                    Some((a, b))
                } else {
                    None
                }
            })
            .collect();
        // The status on each gap, from one interior point (t0 and t1 are not in any event).
        let statuses: Vec<Option<Status>> = gaps
            .iter()
            .enumerate()
            .map(|(g, gap)| {
                let (a, b) = (*gap)?;
                let mut st = Status::Undecided;
                for frac in [0.5, 0.25, 0.75, 0.125, 0.875, 0.0, 1.0] {
                    let t = a + frac * (b - a);
                    if (t > a || g == 0) && (t < b || g == nc) {
                        st = w.status_at(k, t);
                        if st != Status::Undecided {
                            break;
                        }
                    }
                }
                Some(st)
            })
            .collect();
        for (g, gap) in gaps.iter().enumerate() {
            if let (Some((a, b)), Some(Status::Undecided)) = (gap, statuses[g]) {
                undecided.push(Undecided { lo: *a, hi: *b, condition: None, reason: "the status of the configuration could not be proven at any sample point of this stretch".into() });
            }
        }
        // An end at cluster `cl` whose other side is gap `other` encloses the end of the
        // maximal interval when a determinant provably vanishes in it, when it touches the
        // path's end, or when the CC is invalid on the other side.
        let end_at = |cl: &Cluster, other: usize| -> IntervalEnd {
            let certified = !cl.crossings.is_empty()
                || cl.lo <= t0
                || cl.hi >= t1
                || statuses[other] == Some(Status::Invalid);
            IntervalEnd {
                lo: cl.lo,
                hi: cl.hi,
                certified,
                conditions: cl.crossings.clone(),
            }
        };
        let mut intervals = Vec::new();
        for (g, gap) in gaps.iter().enumerate() {
            if gap.is_none() || statuses[g] != Some(Status::Valid) {
                continue;
            }
            let start = if g == 0 {
                IntervalEnd {
                    lo: t0,
                    hi: t0,
                    certified: true,
                    conditions: vec![],
                }
            } else {
                end_at(&clusters[g - 1], g - 1)
            };
            let end = if g == nc {
                IntervalEnd {
                    lo: t1,
                    hi: t1,
                    certified: true,
                    conditions: vec![],
                }
            } else {
                end_at(&clusters[g], g + 1)
            };
            intervals.push(ValidInterval { start, end });
        }
        // A cluster that no valid neighbour accounts for (an end of a valid interval) is
        // proven invalid only when both neighbouring gaps exist and are proven invalid and
        // it is one certified simple crossing of one condition (the other determinants keep
        // their signs across it, so one of them keeps the CC invalid on the whole cluster).
        // Any other cluster (several conditions, a non-simple crossing, an undecided event,
        // a cluster touching an end of the path) may hold a stretch where the CC is valid:
        // it is reported undecided, so that a budget never turns "may be valid" into
        // "valid nowhere".
        for (i, cl) in clusters.iter().enumerate() {
            let (before, after) = (statuses[i], statuses[i + 1]);
            if before == Some(Status::Valid) || after == Some(Status::Valid) {
                continue;
            }
            let simple_alone = cl.crossings.len() == 1
                && all_events_simple(&crossings, &undecided, cl, cl.crossings[0]);
            if before == Some(Status::Invalid) && after == Some(Status::Invalid) && simple_alone {
                continue;
            }
            undecided.push(Undecided {
                lo: cl.lo,
                hi: cl.hi,
                condition: None,
                reason: "the configuration may be valid somewhere in this stretch (determinants change sign in it and their order is not proven)".into(),
            });
        }
        crossings.sort_by(|x, y| x.lo.total_cmp(&y.lo));
        undecided.sort_by(|x, y| x.lo.total_cmp(&y.lo));
        configurations.push(CcSegments {
            cables: cables.clone(),
            intervals,
            crossings,
            undecided,
        });
    }
    if configurations
        .iter()
        .all(|c| c.intervals.is_empty() && c.undecided.is_empty())
    {
        return Err(Error::InvalidConfiguration {
            origin: Source::Argument("path".into()),
            problem: "no cable configuration is valid anywhere on this path".into(),
        });
    }
    Ok(Segments {
        range: (t0, t1),
        tol: opts.tol,
        c0,
        configurations,
        boxes: w.boxes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Exact determinant of a small integer matrix (Bareiss, fraction-free).
    fn det_exact(m: &[Vec<i128>]) -> i128 {
        let n = m.len();
        let mut a = m.to_vec();
        let mut sign = 1;
        let mut prev = 1i128;
        for k in 0..n {
            if a[k][k] == 0 {
                match (k + 1..n).find(|&r| a[r][k] != 0) {
                    Some(r) => {
                        a.swap(r, k);
                        sign = -sign;
                    }
                    None => return 0,
                }
            }
            for i in k + 1..n {
                for j in k + 1..n {
                    a[i][j] = (a[i][j] * a[k][k] - a[i][k] * a[k][j]) / prev;
                }
            }
            prev = a[k][k];
        }
        sign * a[n - 1][n - 1]
    }

    /// `A = S + eps e_6 e_6^T` with `S` a singular integer matrix: `det A = eps C_66` exactly
    /// (`C_66` the leading 5x5 minor), far below what plain elimination resolves.
    #[test]
    fn det_sign_is_right_next_to_the_singular_set() {
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 33) % 19) as i64 - 9
        };
        let (mut rescued, mut cases, mut proven) = (0, 0, 0);
        for _ in 0..200 {
            let u: Vec<Vec<i64>> = (0..6).map(|_| (0..5).map(|_| rnd()).collect()).collect();
            let v: Vec<Vec<i64>> = (0..5).map(|_| (0..6).map(|_| rnd()).collect()).collect();
            let s: Vec<Vec<i64>> = (0..6)
                .map(|i| {
                    (0..6)
                        .map(|j| (0..5).map(|k| u[i][k] * v[k][j]).sum())
                        .collect()
                })
                .collect();
            let minor: Vec<Vec<i128>> = (0..5)
                .map(|i| (0..5).map(|j| s[i][j] as i128).collect())
                .collect();
            let c = det_exact(&minor);
            if c == 0 {
                continue;
            }
            let eps = 2f64.powi(-40);
            let a: [[Interval; 6]; 6] = std::array::from_fn(|i| {
                std::array::from_fn(|j| {
                    pt(s[i][j] as f64 + if i == 5 && j == 5 { eps } else { 0.0 })
                })
            });
            cases += 1;
            let plain = gauss_solve(a, [pt(0.0); 6]).is_ok();
            if let Some(sg) = det_sign(&a) {
                proven += 1;
                rescued += usize::from(!plain);
                assert_eq!(sg as i128, c.signum(), "{s:?}");
            }
        }
        // Plain elimination fails on most of these; the preconditioned form decides most.
        assert!(
            rescued > cases / 4 && proven > cases * 3 / 4,
            "{rescued} {proven} {cases}"
        );
    }
}
