//! The witness scan of a carrier (issue 12): before the direct cover of a path or a surface
//! spends enclosures on proving it, a floating-point scan looks for a point of the carrier
//! where some model in the bounds has a negative tension with its real pose in the ball, and
//! [`Model::certify`] certifies it (a model and a carrier point, its FK pose enclosed in the
//! ball, the tension proven negative). The paper's circle is not robust around `t = 4.07`:
//! there the float worst case of cable 5 is about -0.094 N over every model and -0.043 N over
//! the models whose pose stays in the ball (the rotation bound binds); no cover could prove it
//! robust, and the scan decides it with about a hundred float Newton solves. When no witness is
//! certified but some model's tension is negative at a pose outside the ball, the scan says so
//! ([`Scan::OutsideBall`]): the direct method, which covers every model, cannot succeed there.
//!
//! Floats only choose where to look; the witness is certified by interval arithmetic.

use super::model::*;
use super::UncertainWitness;
use crate::interval::{norm3, pt, Interval};

/// Spacing of the scan's grid along the carrier (m of nominal movement between points).
const SPACING: f64 = 0.04;
/// Points per carrier parameter: at least, at most.
const MIN_POINTS: usize = 4;
const MAX_POINTS: usize = 64;
/// Grid points (the lowest nominal tensions) whose float worst case is estimated.
const CANDIDATES: usize = 8;

/// The real parameter box of `real` with its carrier parameters at the point `c`.
fn at_point(real: &Model, c: [f64; 2]) -> [Interval; NP] {
    let mut p = real.root;
    p[T] = pt(c[0]);
    p[V] = pt(c[1]);
    p
}

/// The grid of the carrier box `c`: per parameter, the centres of equal cells spaced by
/// about [`SPACING`] of nominal movement (one point for a degenerate parameter).
fn grid(real: &Model, c: &[Interval; 2]) -> Vec<[f64; 2]> {
    let moves: [f64; 2] = match (real.nominal)(c[0], c[1]) {
        Ok((_, dt, dv)) => [norm3(&dt).sup() * c[0].wid(), norm3(&dv).sup() * c[1].wid()],
        Err(_) => [f64::INFINITY; 2],
    };
    let counts: [usize; 2] = std::array::from_fn(|k| {
        if c[k].wid() == 0.0 {
            1
        } else if moves[k].is_finite() {
            ((moves[k] / SPACING).ceil() as usize).clamp(MIN_POINTS, MAX_POINTS)
        } else {
            MAX_POINTS
        }
    });
    let at = |k: usize, n: usize| -> f64 {
        if counts[k] == 1 {
            c[k].mid()
        } else {
            c[k].inf() + (n as f64 + 0.5) / counts[k] as f64 * c[k].wid()
        }
    };
    (0..counts[0])
        .flat_map(|a| (0..counts[1]).map(move |b| [at(0, a), at(1, b)]))
        .collect()
}

/// What the scan of a carrier found.
pub(super) enum Scan {
    /// A certified witness: the carrier is not robust.
    Witness(Box<UncertainWitness>),
    /// No witness, but at the carrier point `at` some model has tension `cable` (index in the
    /// CC) at about `worst < 0` (floating point) at a real pose outside the ball: the direct
    /// method, which covers every model's real pose, cannot prove the carrier robust.
    OutsideBall {
        at: [f64; 2],
        cable: usize,
        worst: f64,
    },
    /// Nothing found.
    Nothing,
}

/// The scan of the carrier of `real` (its root's carrier parameters): the nominal model's
/// tensions on a grid of the carrier; at the [`CANDIDATES`] points where the lowest is
/// lowest, that tension's float worst case over the models whose pose stays in the ball
/// ([`in_ball_worst`]), and at each point where it is negative (lowest first) the model found
/// certified by [`Model::certify`]. Failing that, the float worst case over every model (any
/// pose, [`Model::float_worst`]) at the same points. The points are examined in parallel
/// (rayon).
pub(super) fn scan_carrier(real: &Model) -> Scan {
    use rayon::prelude::*;
    let c = [real.root[T], real.root[V]];
    // (point, its float solution, lowest nominal tension, its cable index)
    let mut nominal: Vec<([f64; 2], [f64; NZ], f64, usize)> = grid(real, &c)
        .par_iter()
        .filter_map(|&q| {
            let pm = points(&mids(&at_point(real, q)));
            let z = real.newton(&pm, &[0.0; NZ])?;
            let tau = real.tensions(&points(&z), &pm).ok()?;
            let (i, lo) = (0..6)
                .map(|i| (i, tau[i].mid()))
                .min_by(|a, b| a.1.total_cmp(&b.1))?;
            Some((q, z, lo, i))
        })
        .collect();
    nominal.sort_by(|a, b| a.2.total_cmp(&b.2));
    nominal.truncate(CANDIDATES);
    // (the worst model's parameters, its float solution, its tension, the cable index)
    let mut worst: Vec<([f64; NP], [f64; NZ], f64, usize)> = nominal
        .par_iter()
        .filter_map(|&(q, z, _, i)| {
            let w = in_ball_worst(real, &at_point(real, q), i, &z)?;
            (w.2 < 0.0).then_some((w.0, w.1, w.2, i))
        })
        .collect();
    worst.sort_by(|a, b| a.2.total_cmp(&b.2));
    if let Some(w) = worst
        .par_iter()
        .find_map_first(|(point, g, _, i)| real.certify(point, g, *i))
    {
        return Scan::Witness(Box::new(w));
    }
    nominal
        .par_iter()
        .filter_map(|&(q, z, _, i)| {
            let w = real.float_worst(&at_point(real, q), i, &z, false)?;
            (w < 0.0).then_some((q, i, w))
        })
        .min_by(|a, b| a.2.total_cmp(&b.2))
        .map_or(Scan::Nothing, |(at, cable, worst)| Scan::OutsideBall {
            at,
            cable,
            worst,
        })
}

/// A witness for tension `i` in the real box `p` (from the float solution `guess` at its
/// centre): [`Model::witness`], else the model of [`in_ball_worst`] when its float tension is
/// negative, certified by [`Model::certify`].
pub(super) fn witness_in_box(
    real: &Model,
    p: &[Interval; NP],
    i: usize,
    guess: &[f64; NZ],
) -> Option<UncertainWitness> {
    real.witness(p, i, guess).or_else(|| {
        let (point, g, tau) = in_ball_worst(real, p, i, guess)?;
        if tau < 0.0 {
            real.certify(&point, &g, i)
        } else {
            None
        }
    })
}

/// Fraction of the ball the float search keeps the pose in (room for the certified
/// enclosure).
const IN_BALL: f64 = 0.995;

/// A float estimate (a guide) of the model of the real box `p` minimising tension `i` with
/// its FK pose in the ball: from the corner that the linearisation at the current point says
/// minimises `mu_i`, the most violated pose coordinate is brought back to the ball's edge
/// by the moves that cost `mu_i` least per unit of that coordinate (the exact solution of the
/// linearised problem with that one constraint), coordinate after coordinate; then Newton,
/// re-linearised at the new point, four times. Returns the lowest model found whose float pose
/// is in the ball: its parameters, its float solution and its tension.
pub(super) fn in_ball_worst(
    real: &Model,
    p: &[Interval; NP],
    i: usize,
    z0: &[f64; NZ],
) -> Option<([f64; NP], [f64; NZ], f64)> {
    let lim: [f64; 6] = std::array::from_fn(|l| IN_BALL * if l < 3 { real.ball } else { real.rot });
    let active: Vec<usize> = (0..NP).filter(|&k| p[k].wid() > 0.0).collect();
    let mut point = mids(p);
    let mut g = *z0;
    let mut best: Option<([f64; NP], [f64; NZ], f64)> = None;
    for _ in 0..4 {
        let sens = real.point_sensitivities(&points(&point), &g)?;
        // d z / d p = -sens
        let mut u = point;
        for &k in &active {
            u[k] = if sens[6 + i][k] > 0.0 {
                p[k].sup()
            } else {
                p[k].inf()
            };
        }
        let pose = |u: &[f64; NP]| -> [f64; 6] {
            std::array::from_fn(|l| {
                g[l] - active
                    .iter()
                    .map(|&k| sens[l][k] * (u[k] - point[k]))
                    .sum::<f64>()
            })
        };
        for _ in 0..24 {
            let x = pose(&u);
            let Some((l, over)) = (0..6)
                .map(|l| (l, x[l].abs() - lim[l]))
                .max_by(|a, b| a.1.total_cmp(&b.1))
            else {
                break;
            };
            if over <= 0.0 {
                break;
            }
            let sg = x[l].signum();
            // moving u_k by d reduces sg x_l by sg sens[l][k] d; it costs -sens[6+i][k] d of mu
            let mut moves: Vec<(usize, f64, f64, f64)> = active
                .iter()
                .filter(|&&k| sens[l][k] != 0.0)
                .map(|&k| {
                    let dir = sg * sens[l][k].signum();
                    let room = if dir > 0.0 {
                        p[k].sup() - u[k]
                    } else {
                        u[k] - p[k].inf()
                    };
                    let gain = sens[l][k].abs();
                    let cost = -sens[6 + i][k] * dir / gain;
                    (k, dir, room, cost)
                })
                .filter(|m| m.2 > 0.0)
                .collect();
            moves.sort_by(|a, b| a.3.total_cmp(&b.3));
            let mut left = over;
            for (k, dir, room, _) in moves {
                if left <= 0.0 {
                    break;
                }
                let gain = sens[l][k].abs();
                let d = room.min(left / gain);
                u[k] += dir * d;
                u[k] = u[k].clamp(p[k].inf(), p[k].sup());
                left -= gain * d;
            }
            if left > 0.0 {
                break;
            }
        }
        let Some(zn) = real.newton(&points(&u), &g) else {
            break;
        };
        let tau = real.tensions(&points(&zn), &points(&u)).ok()?[i].mid();
        let inside = (0..6).all(|l| zn[l].abs() <= if l < 3 { real.ball } else { real.rot });
        if inside && best.as_ref().map_or(true, |b| tau < b.2) {
            best = Some((u, zn, tau));
        }
        point = u;
        g = zn;
    }
    best
}
