//! Criterion 1 along a path or over a surface when the platform tilts (SPEC sections 3 and
//! 7): the tilt-tolerant index of a carrier (a path or a surface), the largest `r` such that
//! the CC is valid at every position within `r` of a carrier point and every orientation
//! within `theta` of the nominal `R0`, i.e. `min over the carrier of r(theta, c(p))`.
//!
//! Method (the pose case of [`super::tilt`] with the carrier's parameters added):
//! - `theta = 0`: the carrier's index of section 3, as computed without a tilt.
//! - Upper bounds: at point orientations `C(q) R0` (`q = 0`, where the carrier's own index
//!   and witness hold, then the sphere `|q| = tan(theta/2)` and a pattern search around its
//!   best direction), the conditions' floating-point guesses from sampled carrier points,
//!   each certified by a proven sign change of the condition on a short segment whose ends are
//!   proven within the bound of the enclosure of a carrier point `c(p)`
//!   ([`carrier_upper_bound`]).
//! - Lower bound: best-first branch and bound over boxes `(P, D, Q)` of the carrier's
//!   parameters, the offset `d` from the carrier point and the orientation, minimising `|d|`
//!   over the boxes on which the CC is not proven valid; a box is discarded when the interval
//!   statics (or their mean-value form) prove the CC valid at every position of the
//!   enclosure `c(P) + D` and every orientation of `Q` (the test of the pose case,
//!   [`TiltProblem::proven_valid`]), or when `Q` misses the ball `|q| <= tan(theta/2)`. Every
//!   point `(p, d, q)` with `|d| < lo` and `|q|` within the ball lies in a discarded box, so
//!   the CC is valid there.
//!
//! May depend on: `interval`, `solve`, `robot`, `statics`, `criteria`.

use super::path_reach::{carrier_upper_bound, Carrier, ParamReach, ParamWitness};
use super::reach::Enclosure;
use super::tilt::{
    angle_up, cayley_matrix, half_tan, minimize_tilt, search_sphere, TiltOptions, TiltProblem,
};
use crate::interval::{iv, pt, IBox};
use crate::robot::Robot;
use crate::solve::{MinProblem, Processed, RunStatus};
use crate::statics::{cc_polynomials_matrix, Condition, Pose, Rotation};

/// Certificate of an upper bound of the tilt-tolerant index of a carrier: at the orientation
/// `C(q) R0` (`|q| <= tan(theta/2)`), the condition's function has proven opposite signs at
/// the ends of the carrier witness's segment, both ends within the bound of its carrier point.
#[derive(Debug, Clone, PartialEq)]
pub struct CarrierTiltWitness<W> {
    /// Cayley parameters of the orientation relative to the nominal one.
    pub q: [f64; 3],
    /// Its rotation angle, rad (enclosure upper bound).
    pub angle: f64,
    pub condition: Condition,
    /// The carrier point and the segment (a [`super::PathWitness`] or a
    /// [`super::SurfaceWitness`]).
    pub witness: W,
}

/// The tilt-tolerant index of a carrier for one CC (valid on the whole carrier at the
/// nominal orientation).
#[derive(Debug, Clone, PartialEq)]
pub struct CarrierTilt<W> {
    /// The tilt, rad.
    pub theta: f64,
    /// `min over the carrier of r(theta)`, enclosed, m.
    pub index: Enclosure,
    pub witness: Option<CarrierTiltWitness<W>>,
    /// The enclosure within the tilt's tol (or the one-sided bound at the search radius).
    pub certified: bool,
    pub reason: Option<String>,
    /// Boxes of parameters, positions and orientations processed.
    pub orientation_boxes: usize,
}

impl<W> CarrierTilt<W> {
    /// The same result with its carrier witness converted.
    pub(super) fn convert<V>(self, f: impl FnOnce(W) -> V) -> CarrierTilt<V> {
        CarrierTilt {
            theta: self.theta,
            index: self.index,
            witness: self.witness.map(|w| CarrierTiltWitness {
                q: w.q,
                angle: w.angle,
                condition: w.condition,
                witness: f(w.witness),
            }),
            certified: self.certified,
            reason: self.reason,
            orientation_boxes: self.orientation_boxes,
        }
    }
}

/// `min |d|` over the boxes `(P, D, Q)` on which the CC is not proven valid at `c(P) + D`
/// for every orientation of `Q`.
struct CarrierTiltProblem<'a, C: Carrier<N>, const N: usize> {
    carrier: &'a C,
    /// The pose problem at `c0` (the offsets are taken from `c0`).
    tilt: TiltProblem<'a>,
    c0: [f64; 3],
}

impl<'a, C: Carrier<N>, const N: usize> MinProblem for CarrierTiltProblem<'a, C, N> {
    type Witness = CarrierTiltWitness<ParamWitness<N>>;
    fn lower_bound(&self, b: &IBox) -> f64 {
        IBox(b.0[N..N + 3].to_vec()).min_norm()
    }
    fn process(&self, b: IBox, _ub: f64) -> Processed<Self::Witness> {
        let q = IBox(b.0[N + 3..].to_vec());
        if q.min_norm() > self.tilt.qmax {
            return Processed::discard(None);
        }
        let p: [crate::interval::Interval; N] = std::array::from_fn(|k| b.0[k]);
        let (c, dc) = self.carrier.jet(&p);
        // The offsets from c0 of every position c(p) + d of the box.
        let mut b6: Vec<_> = (0..3).map(|l| c[l] - pt(self.c0[l]) + b.0[N + l]).collect();
        b6.extend_from_slice(&q.0);
        if self.tilt.proven_valid(&IBox(b6)) {
            return Processed::discard(None);
        }
        // Widths in metres: a parameter's times the carrier's speed along it, an
        // orientation's times the attachments' lever.
        let widths: Vec<f64> = (0..N + 6)
            .map(|k| {
                let scale = if k < N {
                    dc[k].iter().map(|x| x.mag()).fold(0.0, f64::max)
                } else if k < N + 3 {
                    1.0
                } else {
                    self.tilt.q_scale
                };
                b.0[k].wid() * scale
            })
            .collect();
        let k = (0..N + 6)
            .max_by(|&x, &y| widths[x].total_cmp(&widths[y]))
            .unwrap_or(0);
        if widths[k] < 1e-12 {
            return Processed::last(b, false, None);
        }
        Processed::split(&b, k, None)
    }
}

/// The robot, the nominal orientation, the polynomials' expansion point, the CC and the search
/// radius of a carrier's criterion 1.
pub(super) type CarrierCase<'a> = (&'a Robot, &'a Rotation, [f64; 3], &'a [usize], f64);

/// The tilt-tolerant index over `carrier` of CC `cables`, valid on the whole carrier at the
/// nominal orientation `rotation`, whose index there is `nominal` (polynomials expanded at
/// `c0`); `rmax` the search radius.
/// `case` is `(robot, rotation, c0, cables, rmax)`.
pub(super) fn carrier_tilt<C: Carrier<N>, const N: usize>(
    carrier: &C,
    case: CarrierCase,
    nominal: &ParamReach<N>,
    theta: f64,
    opt: &TiltOptions,
) -> CarrierTilt<ParamWitness<N>> {
    let (robot, rotation, c0, cables, rmax) = case;
    let qmax = half_tan(theta).sup();
    // q = 0 is within the ball: the carrier's own index bounds r(theta) above.
    let mut best: Option<CarrierTiltWitness<ParamWitness<N>>> = nominal
        .witness
        .clone()
        .zip(nominal.argmin.map(|a| a.1))
        .map(|(witness, condition)| CarrierTiltWitness {
            q: [0.0; 3],
            angle: 0.0,
            condition,
            witness,
        });
    if qmax == 0.0 {
        // No tilt: r(0) is the carrier's index of section 3.
        return CarrierTilt {
            theta,
            index: nominal.index,
            witness: best,
            certified: nominal.certified,
            reason: nominal.reason.clone(),
            orientation_boxes: 0,
        };
    }
    let mut ub = match (&best, nominal.index.hi) {
        (Some(_), Some(h)) => h,
        _ => rmax,
    };
    let r0 = rotation.matrix();
    search_sphere(qmax, |qp| {
        let qi = qp.map(pt);
        if (qi[0].sqr() + qi[1].sqr() + qi[2].sqr()).sqrt().sup() > qmax {
            return false;
        }
        let polys = cc_polynomials_matrix(robot, &cayley_matrix(&qi, &r0), c0, cables);
        match carrier_upper_bound(robot, carrier, &polys, c0, rmax, opt.tol) {
            Some((h, condition, witness)) if h < ub => {
                ub = h;
                best = Some(CarrierTiltWitness {
                    q: qp,
                    angle: angle_up(qp),
                    condition,
                    witness,
                });
                true
            }
            _ => false,
        }
    });
    let pose = Pose {
        position: c0,
        rotation: *rotation,
    };
    let problem = CarrierTiltProblem {
        carrier,
        tilt: TiltProblem::new(robot, &pose, cables, qmax),
        c0,
    };
    let mut init: Vec<_> = carrier.ranges().iter().map(|&(a, b)| iv(a, b)).collect();
    init.extend([iv(-ub, ub); 3]);
    init.extend([iv(-qmax, qmax); 3]);
    let res = minimize_tilt(&problem, init, best.clone().map(|w| (ub, w)), rmax, opt);
    let lo = res.lo.min(ub).max(0.0);
    let index = Enclosure {
        lo,
        hi: best.as_ref().map(|_| ub),
    };
    let certified = match index.hi {
        Some(h) => h - lo <= opt.tol,
        None => lo >= rmax,
    };
    let reason = (!certified).then(|| match res.status {
        RunStatus::BoxLimit => format!(
            "budget of {} boxes of parameters, positions and orientations exhausted: the lower bound is where the interval statics stopped",
            opt.max_orientation_boxes
        ),
        _ => "boxes of parameters, positions and orientations too small to decide".into(),
    });
    CarrierTilt {
        theta,
        index,
        witness: best,
        certified,
        reason,
        orientation_boxes: res.boxes,
    }
}
