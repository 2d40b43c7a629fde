//! Step 1 of [`segments`](super::segments) (also used by the surfaces): prove that a path
//! or surface stays within the robot's frame and is defined on its whole parameter box.
//!
//! Interval enclosures of `c(P)` over parameter boxes, bisected until every box is proven
//! inside: `C` within the anchors' horizontal box and below the highest anchor, every
//! attachment strictly below its anchor, the expression defined. A box proven outside (or a
//! point of an undecidable box proven outside) is the error; a box that cannot be decided
//! within the budget is an error too, never a silent pass. Returns the hull of the positions.
//! The bisection is a [`pave`](crate::solve::pave), left first.
//! May depend on: `error`, `interval`, `robot`, `solve`, `statics`, `path`.

use crate::error::{Error, Result, Source};
use crate::interval::{iv, pt, IVec3, Interval};
use crate::path::Domain;
use crate::robot::Robot;
use crate::solve::{halves, pave, Visit};
use crate::statics::{rotated_attachments, Rotation};

fn leaves(noun: &str, problem: String) -> Error {
    Error::InvalidPose {
        origin: Source::Argument(noun.into()),
        problem,
    }
}

/// What is checked against the frame: a path (`N = 1`) or a surface (`N = 2`), through the
/// enclosures of its positions over parameter boxes.
pub(in crate::criteria) struct FrameQuery<'a, const N: usize> {
    /// "path" or "surface", in messages.
    pub noun: &'static str,
    /// The quantity naming the expression: "path" or "surface".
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
pub(in crate::criteria) fn check_frame<const N: usize>(
    robot: &Robot,
    rotation: &Rotation,
    q: &FrameQuery<N>,
) -> Result<([f64; 3], [f64; 3])> {
    const MAX_BOXES: usize = 200_000;
    let rb = rotated_attachments(robot, rotation);
    let ranges = q.ranges;
    // Left first: the first box proven outside is where the path first leaves the frame
    // (up to the boxes left undecided before it).
    let mut hull = [Interval::EMPTY; 3];
    let mut boxes = 0usize;
    let undefined = |msg: String, dom: Domain| {
        if matches!(dom, Domain::Undefined { .. }) {
            Error::argument(q.option, msg)
        } else {
            leaves(q.noun, msg)
        }
    };
    let paving = pave(ranges, |b, _| {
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
                return Visit::Done;
            }
            FrameCheck::Outside(msg) => {
                // An undefined expression is named over the whole box; a position outside the
                // frame at the box's lower corner.
                let msg = if matches!(dom, Domain::Undefined { .. }) {
                    msg.replacen(&at, &q.over(&b), 1)
                } else {
                    msg
                };
                return Visit::Stop(undefined(msg, dom));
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
                let (left, right) = halves(b, k, mid[k]);
                Visit::Split(left, right)
            }
            _ => {
                // Report a violation proven at one of the box's points when there is one (the
                // box straddles the frame's boundary or the expression's domain).
                for p in [lower, mid, b.map(|x| x.1)] {
                    let (cm, dm) = (q.enclose)(&p.map(pt));
                    if let FrameCheck::Outside(msg) =
                        frame_check(robot, &rb, q.noun, &cm, dm, &q.at(p), (q.point)(p))
                    {
                        return Visit::Stop(undefined(msg, dm));
                    }
                }
                let p = (q.point)(mid);
                let why = if !dom.is_defined() {
                    format!("the expression may be undefined there ({dom})")
                } else {
                    "it comes too close to the frame's boundary".to_string()
                };
                Visit::Stop(leaves(
                    q.noun,
                    format!("cannot prove that the {} stays within the robot's frame near {} (C = ({}, {}, {})): {why}", q.noun, q.at(mid).trim_start_matches("at "), p[0], p[1], p[2]),
                ))
            }
        }
    });
    if let Some(e) = paving.stopped {
        return Err(e);
    }
    Ok((hull.map(|x| x.inf()), hull.map(|x| x.sup())))
}
