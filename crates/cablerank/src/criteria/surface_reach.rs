//! Criterion 1 over a surface (SPEC section 3, "On a surface"): for a CC valid at every
//! point of the surface `c(u, v)`, `(u, v) in [u0, u1] x [v0, v1]`,
//!
//! `index(S, surface) = min_(u,v) index(S, c(u, v)) = min_k dist(surface, Z_k)`,
//!
//! certified, with where it is reached (an enclosure of `(u, v)` and the condition) and a
//! witness; a CC not valid on the whole surface gets a certificate of that instead (a point
//! where it is proven invalid, or two points between which `det W_S` provably vanishes), or
//! is reported undecided with the reason.
//!
//! Method.
//! 1. The surface is proven to stay within the robot's frame and its expression defined on
//!    the whole parameter box (the same check as for paths, bisecting parameter boxes).
//! 2. Validity on the whole surface, per CC. The status is proven at a 5 x 5 grid of
//!    parameters (signs of the 7 determinants on the interval enclosure of `c(u, v)`); a point
//!    where it is invalid ends the question. Otherwise, from a point where it is valid (the
//!    reference signs), a branch and bound over parameter boxes `U x V` drops a determinant
//!    on a box only when its enclosure there (Taylor form of its polynomial on the box of
//!    positions `c(U, V) - c0`, intersected with the mean-value form in `(u, v)`) excludes 0
//!    with the reference sign: when every determinant is dropped everywhere, each has a
//!    constant proven sign on the surface, that of a valid point, so the CC is valid at every
//!    point. A box where a determinant has the opposite proven sign gives the certificate of
//!    non-validity at its centre `q`: if `det M_S` has the reference sign at `q`, the tension
//!    whose determinant flipped is proven negative there; if not, `det M_S` has proven
//!    opposite signs at the reference point and at `q`, so it vanishes on the image of the
//!    parameter segment between them (the surface is continuous, the parameter box convex),
//!    where `W_S` is singular. Boxes too small to split with an undecided determinant (a
//!    tangential zero), or a budget run out, leave the CC undecided.
//! 3. For a CC valid on the whole surface, the path branch and bound in two parameters
//!    ([`super::path_reach()`], shared): boxes `(U, V, D)`, minimising `|d - e(u, v)|` subject to
//!    `p_k(d) = 0`, lower bound `|mig(D - e(U, V))|`, exclusion by the tube, the Taylor form
//!    of `p_k`, the Fritz-John condition `(d - e) x grad p_k(d) = 0`, and the stationarity
//!    `(d - e) . c_u = 0` on boxes with `U` inside `(u0, u1)` (likewise `v`; a minimiser at an
//!    edge of the parameter box need not be stationary in that parameter). Upper bounds are
//!    sign changes of `p_k` on short segments near floating-point guesses, all within a
//!    certified distance of the enclosure of `c(u, v)`.
//!
//! May depend on: `error`, `interval`, `solve`, `robot`, `statics`, `criteria`, `path`.

use super::limits_path::{cc_functions, direct_sign, status_with_wants, CcFunction};
use super::path_reach::{
    by_decreasing_index, carrier_reach, check_tilt, grid_points, order_certified, ranked_index,
    Carrier, CarrierConditionReach, ParamWitness,
};
use super::segments::{check_frame, enclose, enclose_on_box, DirectGeometry, FrameQuery, Probe};
use super::tilt::TiltOptions;
use super::tilt_carrier::{carrier_tilt, CarrierTilt};
use super::Enclosure;
use crate::error::Result;
use crate::interval::{iv, pt, sign, IVec3, Interval};
use crate::path::Surface;
use crate::robot::Robot;
use crate::solve::{halves, pave, Visit};
use crate::statics::{cc_polynomials, check_cc, combinations, Condition, Rotation, Status};

impl Carrier<2> for Surface {
    fn ranges(&self) -> [(f64, f64); 2] {
        let (u, v) = Surface::ranges(self);
        [u, v]
    }
    fn value(&self, p: &[Interval; 2]) -> IVec3 {
        self.enclose_value(p[0], p[1]).0
    }
    fn jet(&self, p: &[Interval; 2]) -> (IVec3, [IVec3; 2]) {
        let e = self.enclose(p[0], p[1]);
        (e.c, [e.du, e.dv])
    }
    fn point_f64(&self, p: [f64; 2]) -> [f64; 3] {
        Surface::point_f64(self, p[0], p[1])
    }
}

options! {
    /// Options of [`surface_reach`] and [`surface_rank`].
    #[derive(Debug, Clone, Copy)]
    pub struct SurfaceReachOptions {
        /// Absolute width of the index enclosure, m (default 1e-9).
        pub tol: f64 = 1e-9,
        /// Search radius around the surface, m; `None` for the SPEC default (diagonal of the
        /// anchors' box).
        pub max_radius: Option<f64> = None,
        /// Box budget per condition (default 400000).
        pub max_boxes: usize = 400_000,
        /// Box budget of the validity check of each CC (default 200000).
        pub validity_boxes: usize = 200_000,
        /// The tilt, rad (SPEC section 7): with one, each CC valid on the whole surface also
        /// gets its tilt-tolerant index over the surface ([`CcSurfaceReach::tilt`]) and the
        /// ranking is by it. `None`: the nominal orientation only.
        pub tilt: Option<f64> = None,
        /// The precision and budgets of the tilt-tolerant index (its `max_radius` is not
        /// used: the search radius is `max_radius` above).
        pub tilt_options: TiltOptions = TiltOptions::default(),
    }
}

/// Certificate of an upper bound of a distance from the surface: the determinant has proven
/// opposite signs at the two ends of the segment (world coordinates, m), so it vanishes on
/// it, and both ends are proven within `hi` of the surface point `c(u, v)`.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceWitness {
    /// The parameters of the surface point (doubles; `c(u, v)` is enclosed with intervals).
    pub u: f64,
    pub v: f64,
    pub ends: [[f64; 3]; 2],
}

/// Where the minimum over the surface is reached.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceArgmin {
    /// Enclosures of every `(u, v)` where the distance to the limiting condition's zero set
    /// reaches its minimum (when the minimum is below the rounded-up bound `hi`).
    pub u: (f64, f64),
    pub v: (f64, f64),
    /// The condition giving the index's upper bound.
    pub condition: Condition,
    /// True when every other condition is proven farther.
    pub condition_certified: bool,
}

/// The distance from the surface to one zero set: `argmin` is the enclosure `(u, v)` of the
/// parameters where the minimum is reached.
pub type SurfaceConditionReach = CarrierConditionReach<SurfaceWitness, ((f64, f64), (f64, f64))>;

/// Certificate that a CC is not valid on the whole surface.
#[derive(Debug, Clone, PartialEq)]
pub enum NotValid {
    /// At the surface point `c(u, v)` (enclosed with intervals) the tension of `cable` is
    /// proven negative (its determinant and `det M_S` have proven opposite signs), or, with
    /// tension limits, proven beyond the limit `condition` names (its minimum, or its
    /// maximum). `position` is the floating-point `c(u, v)`, for people.
    Invalid {
        u: f64,
        v: f64,
        position: [f64; 3],
        cable: usize,
        condition: Condition,
    },
    /// `det M_S` has proven opposite signs at the surface points of parameters `ends[0]` and
    /// `ends[1]` (each `(u, v)`): it vanishes, and the CC is singular, at a point of the
    /// surface on the image of the parameter segment between them.
    Singular { ends: [(f64, f64); 2] },
}

/// Criterion 1 over the surface for one CC.
#[derive(Debug, Clone)]
pub struct CcSurfaceReach {
    pub cables: Vec<usize>,
    /// Proven valid at every point of the surface.
    pub valid_on_whole_surface: bool,
    /// When not valid on the whole surface: the certificate (`None` when undecided; then
    /// `reason` says why).
    pub not_valid: Option<NotValid>,
    /// The index over the surface (only when valid on the whole surface).
    pub index: Option<Enclosure>,
    pub argmin: Option<SurfaceArgmin>,
    pub witness: Option<SurfaceWitness>,
    /// Tension conditions in the order of `cables`, then the singularity (empty when not
    /// valid on the whole surface).
    pub conditions: Vec<SurfaceConditionReach>,
    /// Valid on the whole surface and the index enclosure within tol.
    pub certified: bool,
    pub reason: Option<String>,
    /// With a tilt ([`SurfaceReachOptions::tilt`]) and valid on the whole surface: the
    /// tilt-tolerant index over the surface.
    pub tilt: Option<CarrierTilt<SurfaceWitness>>,
}

impl CcSurfaceReach {
    /// Neither proven valid on the whole surface nor proven not valid on it.
    pub fn undecided(&self) -> bool {
        !self.valid_on_whole_surface && self.not_valid.is_none()
    }
}

/// Every CC over a surface ranked by criterion 1.
#[derive(Debug, Clone)]
pub struct SurfaceRanking {
    /// The parameter ranges `([u0, u1], [v0, v1])`.
    pub ranges: ((f64, f64), (f64, f64)),
    pub tol: f64,
    pub max_radius: f64,
    /// The CCs valid on the whole surface by decreasing index, then the undecided ones, then
    /// those proven not valid on the whole surface (each group in lexicographic order).
    pub configurations: Vec<CcSurfaceReach>,
    /// True when consecutive CCs valid on the whole surface have disjoint index enclosures.
    pub order_certified: bool,
}

// ---------------------------------------------------------------------------------------
// Validity on the whole surface.

enum Validity {
    Whole,
    Not(NotValid),
    Undecided(String),
}

/// The determinants of one CC on the surface.
struct CcDets<'a> {
    surface: &'a Surface,
    ranges: [(f64, f64); 2],
    c0: IVec3,
    cables: &'a [usize],
    /// The functions of the CC ([`cc_functions`]: the tensions in the order of `cables`,
    /// each against its minimum and its maximum when it has one), then `det M_S`.
    fs: Vec<CcFunction<'a>>,
    geometry: &'a DirectGeometry,
}

/// Proven signs of the functions of a CC at a point, `det M_S` last.
type Signs = Vec<Option<i8>>;

impl CcDets<'_> {
    /// Proven signs of the functions (without limits, the 7 determinants) at the surface
    /// point `c(u, v)` (from the polynomial or field on the enclosure of the point, else the
    /// 6x6 matrices themselves).
    fn signs_at(&self, q: [f64; 2]) -> Option<Signs> {
        let (c, dom) = self.surface.enclose_value(pt(q[0]), pt(q[1]));
        if !dom.is_defined() {
            return None;
        }
        let off: IVec3 = std::array::from_fn(|l| c[l] - self.c0[l]);
        Some(
            self.fs
                .iter()
                .map(|f| {
                    sign(enclose_on_box(&f.field, &off))
                        .or_else(|| direct_sign(self.geometry, self.cables, f, &c))
                })
                .collect(),
        )
    }

    fn wants(&self) -> Vec<i8> {
        self.fs.iter().map(|f| f.want).collect()
    }

    /// Function `j` has the sign the CC does not want at `q`.
    fn invalid_at(&self, q: [f64; 2], j: usize) -> NotValid {
        let f = &self.fs[j];
        NotValid::Invalid {
            u: q[0],
            v: q[1],
            position: self.surface.point_f64(q[0], q[1]),
            cable: self.cables[f.column.unwrap_or(0)],
            condition: f.condition,
        }
    }

    fn probe(&self, b: &[(f64, f64); 2]) -> Probe<2> {
        let t = [iv(b[0].0, b[0].1), iv(b[1].0, b[1].1)];
        let tm = b.map(|(lo, hi)| lo + 0.5 * (hi - lo));
        let e = self.surface.enclose(t[0], t[1]);
        let (cm, dm) = self.surface.enclose_value(pt(tm[0]), pt(tm[1]));
        Probe {
            t,
            tm,
            c: std::array::from_fn(|l| e.c[l] - self.c0[l]),
            dc: [e.du, e.dv],
            cm: std::array::from_fn(|l| cm[l] - self.c0[l]),
            defined: e.domain.is_defined() && dm.is_defined(),
        }
    }

    /// Determinant `j` has the sign opposite to the reference on a box containing `q`: the
    /// certificate of non-validity at `q`, when `det M_S` has a proven sign there.
    fn certificate(
        &self,
        reference: &([f64; 2], Signs),
        q: [f64; 2],
        j: usize,
    ) -> Option<NotValid> {
        let (r, rs) = reference;
        let last = rs.len() - 1;
        let det_q = if j == last {
            Some(-rs[last]?)
        } else {
            self.signs_at(q)?[last]
        };
        let det_q = det_q?;
        if Some(det_q) != rs[last] {
            // det M_S: proven sign rs[6] at r, the opposite at q.
            return Some(NotValid::Singular {
                ends: [(r[0], r[1]), (q[0], q[1])],
            });
        }
        // det M_S keeps its sign and function j flipped: at r it has the wanted sign
        // relative to det M_S, so at q the other one, and tension j is negative there (beyond
        // its limit).
        Some(self.invalid_at(q, j))
    }

    fn validity(&self, max_boxes: usize) -> Validity {
        let mut reference: Option<([f64; 2], Signs)> = None;
        let want = self.wants();
        let last = self.fs.len() - 1;
        for q in grid_points(&self.ranges, 5) {
            let Some(s) = self.signs_at(q) else { continue };
            match status_with_wants(&s, &want) {
                Status::Invalid => {
                    // An invalid status has a function of the unwanted sign.
                    let Some(j) =
                        (0..last).find(|&j| s[j].is_some() && s[j] != s[last].map(|d| d * want[j]))
                    else {
                        continue;
                    };
                    return Validity::Not(self.invalid_at(q, j));
                }
                Status::Valid if reference.is_none() => reference = Some((q, s)),
                _ => {}
            }
        }
        let Some(reference) = reference else {
            return Validity::Undecided("the status of the configuration could not be proven at any of the 5 x 5 sample points of the surface".into());
        };
        let rs = &reference.1;
        // Parameter boxes, each with the determinants not yet proven of the reference sign.
        type Cell = ([(f64, f64); 2], Vec<usize>);
        let mut boxes = 0usize;
        let mut undecided: Option<[(f64, f64); 2]> = None;
        let root: Cell = (self.ranges, (0..self.fs.len()).collect());
        let paving = pave(root, |(b, active), _| {
            boxes += 1;
            if boxes > max_boxes {
                return Visit::Stop(Validity::Undecided(format!(
                    "the box budget of the validity check ({max_boxes}) ran out"
                )));
            }
            let p = self.probe(&b);
            let mut keep = Vec::new();
            for &j in &active {
                if !p.defined {
                    keep.push(j);
                    continue;
                }
                match sign(enclose(&self.fs[j].field, &p).f) {
                    Some(s) if Some(s) == rs[j] => {}
                    Some(_) => match self.certificate(&reference, p.tm, j) {
                        Some(w) => return Visit::Stop(Validity::Not(w)),
                        None => undecided = Some(b),
                    },
                    None => keep.push(j),
                }
            }
            if keep.is_empty() {
                return Visit::Done;
            }
            // Split the parameter of largest extent in metres (width times speed).
            let metric =
                |k: usize| (b[k].1 - b[k].0) * p.dc[k].iter().map(|x| x.mag()).fold(0.0, f64::max);
            let splittable = |k: usize| {
                let m = p.tm[k];
                m > b[k].0 && m < b[k].1
            };
            let k = (0..2)
                .filter(|&k| splittable(k))
                .max_by(|&x, &y| metric(x).total_cmp(&metric(y)));
            match k {
                Some(k) if metric(k) > 1e-10 || !metric(k).is_finite() => {
                    let (lo, hi) = halves(b, k, p.tm[k]);
                    Visit::Split((lo, keep.clone()), (hi, keep))
                }
                _ => {
                    undecided = Some(b);
                    Visit::Done
                }
            }
        });
        if let Some(v) = paving.stopped {
            return v;
        }
        match undecided {
            Some(b) => Validity::Undecided(format!(
                "a determinant of the configuration could not be proven nonzero for u in [{}, {}], v in [{}, {}] (a tangential zero, or zeros closer together than the precision), and no point of the surface where it is not valid was found",
                b[0].0, b[0].1, b[1].0, b[1].1
            )),
            None => Validity::Whole,
        }
    }
}

// ---------------------------------------------------------------------------------------
// The index.

/// The surface checked against the frame; its expansion point `c0` (the centre of its
/// bounding box).
fn prepare(robot: &Robot, surface: &Surface, rotation: &Rotation) -> Result<[f64; 3]> {
    let query = FrameQuery {
        noun: "surface",
        option: "surface",
        names: ["u", "v"],
        ranges: Carrier::<2>::ranges(surface),
        enclose: &|p: &[Interval; 2]| surface.enclose_value(p[0], p[1]),
        point: &|p: [f64; 2]| surface.point_f64(p[0], p[1]),
    };
    let (lo, hi) = check_frame(robot, rotation, &query)?;
    Ok(std::array::from_fn(|l| lo[l] + 0.5 * (hi[l] - lo[l])))
}

fn check_rmax(robot: &Robot, opt: &SurfaceReachOptions) -> Result<f64> {
    check_tilt(opt.tilt, &opt.tilt_options)?;
    let rmax = super::reach::search_radius(robot, opt.tol, opt.max_radius, opt.max_boxes)?;
    if opt.validity_boxes == 0 {
        return Err(crate::error::Error::argument(
            "max_boxes",
            "expected a positive number of boxes for the validity check, found 0",
        ));
    }
    Ok(rmax)
}

/// Step 2 of the module documentation for the CC `cables` on the surface of `case` (the
/// robot, the surface, the orientation, the expansion point, the direct geometry).
fn validity(
    case: (&Robot, &Surface, &Rotation, [f64; 3], &DirectGeometry),
    cables: &[usize],
    boxes: usize,
) -> Validity {
    let (robot, surface, rotation, c0, geometry) = case;
    let polys = cc_polynomials(robot, rotation, c0, cables);
    CcDets {
        surface,
        ranges: Carrier::<2>::ranges(surface),
        c0: c0.map(pt),
        cables,
        fs: cc_functions(robot, &polys, Some(&polys)),
        geometry,
    }
    .validity(boxes)
}

/// Why the certificate `w` shows the CC not valid on the whole surface, for people.
fn not_valid_text(robot: &Robot, w: &NotValid) -> String {
    match w {
        NotValid::Invalid { u, v, cable, condition, .. } => {
            let what = match (condition, robot.cables()[cable - 1].tau_min) {
                (Condition::TensionMax { .. }, _) => "above its maximum",
                (_, m) if m > 0.0 => "below its minimum",
                _ => "negative",
            };
            format!("not valid on the whole surface: the tension of cable {cable} is proven {what} at (u, v) = ({u}, {v})")
        }
        NotValid::Singular { ends } => format!(
            "not valid on the whole surface: det W_S has proven opposite signs at (u, v) = ({}, {}) and ({}, {}), so the configuration is singular between them",
            ends[0].0, ends[0].1, ends[1].0, ends[1].1
        ),
    }
}

/// Validity of the CC `cables` (checked, from 1) on the whole surface in the nominal model
/// (step 2 of the module documentation, with `boxes` boxes), after the frame check: `Ok(Ok(()))`
/// proven valid everywhere, `Ok(Err(why))` not proven so (a certificate, or undecided).
pub(crate) fn valid_on_whole_surface(
    robot: &Robot,
    surface: &Surface,
    rotation: &Rotation,
    cables: &[usize],
    boxes: usize,
) -> Result<std::result::Result<(), String>> {
    let c0 = prepare(robot, surface, rotation)?;
    let geometry = DirectGeometry::new(robot, rotation);
    let case = (robot, surface, rotation, c0, &geometry);
    Ok(match validity(case, cables, boxes) {
        Validity::Not(w) => Err(not_valid_text(robot, &w)),
        Validity::Undecided(why) => Err(format!("validity on the whole surface undecided: {why}")),
        Validity::Whole => Ok(()),
    })
}

#[allow(clippy::too_many_arguments)]
fn reach_checked(
    robot: &Robot,
    surface: &Surface,
    rotation: &Rotation,
    c0: [f64; 3],
    geometry: &DirectGeometry,
    cables: &[usize],
    rmax: f64,
    opt: &SurfaceReachOptions,
) -> CcSurfaceReach {
    let not_whole = |not_valid: Option<NotValid>, reason: String| CcSurfaceReach {
        cables: cables.to_vec(),
        valid_on_whole_surface: false,
        not_valid,
        index: None,
        argmin: None,
        witness: None,
        conditions: vec![],
        certified: false,
        reason: Some(reason),
        tilt: None,
    };
    match validity(
        (robot, surface, rotation, c0, geometry),
        cables,
        opt.validity_boxes,
    ) {
        Validity::Not(w) => {
            let why = not_valid_text(robot, &w);
            return not_whole(Some(w), why);
        }
        Validity::Undecided(why) => {
            return not_whole(
                None,
                format!("validity on the whole surface undecided: {why}"),
            )
        }
        Validity::Whole => {}
    }
    let r = carrier_reach::<Surface, 2>(
        robot,
        surface,
        rotation,
        c0,
        cables,
        rmax,
        opt.tol,
        opt.max_boxes,
    );
    let witness = |w: ParamWitness<2>| SurfaceWitness {
        u: w.p[0],
        v: w.p[1],
        ends: w.ends,
    };
    let over = |theta| {
        let case = (robot, rotation, c0, cables, rmax);
        carrier_tilt(surface, case, &r, theta, &opt.tilt_options)
    };
    let tilt = opt.tilt.map(|theta| over(theta).convert(witness));
    let conditions = r
        .conditions
        .into_iter()
        .map(|c| c.convert(witness, |a| (a[0], a[1])))
        .collect();
    CcSurfaceReach {
        cables: cables.to_vec(),
        valid_on_whole_surface: true,
        not_valid: None,
        index: Some(r.index),
        argmin: r
            .argmin
            .map(|(a, condition, condition_certified)| SurfaceArgmin {
                u: a[0],
                v: a[1],
                condition,
                condition_certified,
            }),
        witness: r.witness.map(witness),
        conditions,
        certified: r.certified,
        reason: r.reason,
        tilt,
    }
}

/// Criterion 1 over `surface` for the CC `cables` (numbered from 1), at constant orientation
/// `rotation`. See the module documentation for the method and what is proven.
///
/// Errors: invalid options or cables; a surface leaving the robot's frame or whose
/// expression is not defined on its whole parameter box.
pub fn surface_reach(
    robot: &Robot,
    surface: &Surface,
    rotation: &Rotation,
    cables: &[usize],
    opt: &SurfaceReachOptions,
) -> Result<CcSurfaceReach> {
    let rmax = check_rmax(robot, opt)?;
    let cables = check_cc(robot, cables, "cc")?;
    let c0 = prepare(robot, surface, rotation)?;
    let geometry = DirectGeometry::new(robot, rotation);
    Ok(reach_checked(
        robot, surface, rotation, c0, &geometry, &cables, rmax, opt,
    ))
}

fn surface_ranked(c: &CcSurfaceReach) -> Option<Enclosure> {
    ranked_index(c.index, c.tilt.as_ref().map(|t| t.index))
}

/// Criterion 1 over `surface` for every 6-cable CC: those valid on the whole surface ranked
/// by decreasing index, then the undecided ones, then those proven not valid on it.
pub fn surface_rank(
    robot: &Robot,
    surface: &Surface,
    rotation: &Rotation,
    opt: &SurfaceReachOptions,
) -> Result<SurfaceRanking> {
    let rmax = check_rmax(robot, opt)?;
    crate::statics::check_cc_count(robot)?;
    let c0 = prepare(robot, surface, rotation)?;
    let geometry = DirectGeometry::new(robot, rotation);
    let mut all: Vec<CcSurfaceReach> = combinations(robot.num_cables(), 6)
        .into_iter()
        .map(|s| {
            let cables: Vec<usize> = s.iter().map(|i| i + 1).collect();
            reach_checked(robot, surface, rotation, c0, &geometry, &cables, rmax, opt)
        })
        .collect();
    let group = |c: &CcSurfaceReach| {
        if c.valid_on_whole_surface {
            0
        } else if c.undecided() {
            1
        } else {
            2
        }
    };
    all.sort_by(|a, b| {
        group(a)
            .cmp(&group(b))
            .then_with(|| by_decreasing_index(surface_ranked(a), surface_ranked(b)))
    });
    let whole: Vec<Option<Enclosure>> = all
        .iter()
        .filter(|c| c.valid_on_whole_surface)
        .map(surface_ranked)
        .collect();
    let order_certified = order_certified(&whole);
    Ok(SurfaceRanking {
        ranges: surface.ranges(),
        tol: opt.tol,
        max_radius: rmax,
        configurations: all,
        order_certified,
    })
}
