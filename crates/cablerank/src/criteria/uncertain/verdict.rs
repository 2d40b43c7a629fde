//! One verdict: the branch and bound over the relaxed system (a depth-first
//! [`pave`](crate::solve::pave), the lower half first).

use super::carrier::{direct_cover, Cover};
use super::model::*;
use super::{PoseEscape, UncertainWitness, Verdict};
use crate::error::Result;
use crate::interval::Interval;
use crate::solve::{pave, Visit};

/// What one verdict found over the whole parameter box.
pub(super) struct Outcome {
    pub(super) verdict: Verdict,
    pub(super) tensions: Option<[Interval; 6]>,
    pub(super) z: Option<[Interval; NZ]>,
    pub(super) unique: bool,
    pub(super) witness: Option<UncertainWitness>,
    pub(super) reason: Option<String>,
    pub(super) boxes: usize,
    /// Some enclosure of real poses was not inside the ball.
    pub(super) leaves_ball: bool,
    /// A model whose FK pose is certified outside the ball.
    pub(super) escape: Option<PoseEscape>,
    /// The direct method proved a real pose for every model in the bounds (in `z`), and the
    /// ball was enlarged to `ball` (position radius, rotation bound) to hold them.
    pub(super) every_model: bool,
    pub(super) ball: Option<(f64, f64)>,
    /// On a carrier proven by the direct method: for each tension, the carrier parameters
    /// `(t, v)` of the piece holding its lowest bound, and the number of pieces.
    pub(super) lowest_at: Option<Vec<[Interval; 2]>>,
    pub(super) pieces: usize,
}

impl Outcome {
    /// Robust until shown otherwise, nothing enclosed yet.
    pub(super) fn empty() -> Outcome {
        Outcome {
            verdict: Verdict::Robust,
            tensions: None,
            z: None,
            unique: false,
            witness: None,
            reason: None,
            boxes: 0,
            leaves_ball: false,
            escape: None,
            every_model: false,
            ball: None,
            lowest_at: None,
            pieces: 0,
        }
    }
}

/// The direct method at a pose ([`Model::direct_pave`]): positivity of every tension on a
/// paving of the real parameter box (at most `direct_boxes` enclosures), with every model's real pose enclosed (no ball
/// needed; the ball reported is enlarged to hold the enclosure). With `tighten`, the paving
/// goes on (at most `tighten` enclosures) until every tension's lower bound is within 10% of
/// the float worst case (over every model, any pose). `false`: not proven this way.
fn direct_robust(
    real: &Model,
    out: &mut Outcome,
    max_boxes: usize,
    direct_boxes: usize,
    tighten: usize,
) -> bool {
    let goal: [f64; 6] = if tighten > 0 {
        std::array::from_fn(|i| {
            real.float_worst(&real.root, i, &[0.0; NZ], false)
                .unwrap_or(0.0)
        })
    } else {
        [0.0; 6]
    };
    let budget = if tighten > 0 {
        tighten
    } else {
        direct_boxes.min(max_boxes)
    };
    let Some(pv) = real.direct_pave(&goal, 0.9, budget) else {
        return false;
    };
    out.boxes += pv.boxes;
    if !pv.tau.iter().all(proven_positive) {
        return false;
    }
    let mag = |r: std::ops::Range<usize>| r.map(|k| pv.x[k].mag()).fold(0.0f64, f64::max);
    let (ball, rot) = (real.ball.max(mag(0..3)), real.rot.max(mag(3..6)));
    out.verdict = Verdict::Robust;
    out.tensions = Some(pv.tau);
    out.z = Some(std::array::from_fn(|k| {
        if k < 6 {
            pv.x[k]
        } else {
            pv.mu[k - 6]
        }
    }));
    out.every_model = true;
    out.ball = Some((ball, rot));
    out.unique = Model {
        ball,
        rot,
        ..real.clone()
    }
    .unique_in_ball(&real.root, 0);
    true
}

/// One verdict: branch and bound over the relaxed system.
///
/// The 42 parameters act on the FK equation of cable `j` only through the scalar `q_j`
/// (its value is `2 v_j.(R beta_j - alpha_j) + |R beta_j - alpha_j|^2 - 2 rho_j eps_j -
/// eps_j^2`), and on the statics through the column perturbations `Delta_j`; over the ball
/// both are enclosed ([`Model::relaxation`]). The **relaxed system** (nominal geometry plus
/// `q_j / 2` and `Delta_j`, with `q` and `Delta` free in their boxes) has every real
/// solution in the ball among its solutions, so positivity on it proves robustness; the
/// branch and bound needs to bisect only the 6 `q_j` (and `t` on a path) instead of 42
/// parameters. Each box gets the parametric Krawczyk enclosure `Z` of its solutions
/// (intersected with its parent's), and injectivity of the nominal FK map on `U =
/// hull(X_B, Z_x)` makes `Z` hold every real solution of the ball. Then: tensions positive
/// on `Z`: proven; `Z_x` disjoint from the ball: no real pose in the ball for these `q`;
/// otherwise a witness is sought in the real model, and failing that the box is bisected.
///
/// When robust, the proven boxes are then tightened ([`refine`], at most `tighten` more
/// boxes) so that the reported tension bounds approach the float worst case.
pub(super) fn decide(
    real: &Model,
    max_boxes: usize,
    direct_boxes: usize,
    tighten: usize,
) -> Result<Outcome> {
    struct Node {
        p: [Interval; NP],
        guess: [f64; NZ],
        parent: Option<[Interval; NZ]>,
    }
    let rm = Model {
        relaxed: true,
        root: real.relaxation(&real.root)?,
        ..real.clone()
    };
    let xb = real.ball_box();
    let mut out = Outcome::empty();
    let mut leaves: Vec<Leaf> = Vec::new();
    let mut undecided: Option<String> = None;
    let mut attempts = 0usize;
    let is_path = real.root[T].wid() > 0.0 || real.root[V].wid() > 0.0;
    // The halves of a node's box in parameter `k`, the lower one first.
    let split = |node: &Node,
                 k: usize,
                 guess: [f64; NZ],
                 parent: Option<[Interval; NZ]>|
     -> Visit<Node, Result<UncertainWitness>> {
        let (lo, hi) = (node.p[k].inf(), node.p[k].sup());
        let mid = 0.5 * (lo + hi);
        let mut a = node.p;
        let mut b = node.p;
        a[k] = crate::interval::iv(lo, mid);
        b[k] = crate::interval::iv(mid, hi);
        Visit::Split(
            Node {
                p: a,
                guess,
                parent,
            },
            Node {
                p: b,
                guess,
                parent,
            },
        )
    };
    // The real box with the node's carrier parameters (for witnesses and relaxations).
    let real_box = |node: &[Interval; NP]| -> [Interval; NP] {
        let mut p = real.root;
        p[T] = node[T];
        p[V] = node[V];
        p
    };
    // A witness for the first tension that has one, in the real box at the carrier
    // parameters of `t`.
    let try_witness = |t: &[Interval; NP],
                       order: &[usize],
                       guess: &[f64; NZ],
                       attempts: &mut usize|
     -> Option<UncertainWitness> {
        *attempts += 1;
        let rb = real_box(t);
        order.iter().find_map(|&i| real.witness(&rb, i, guess))
    };
    // At the root, a witness is looked for first: a CC that is not robust is usually
    // shown so at once by the linearisation's worst model.
    let mut root_order: Vec<usize> = (0..6).collect();
    if let Some(z0) = real.newton(&points(&mids(&real.root)), &[0.0; NZ]) {
        let tau0 = real.tensions(&points(&z0), &points(&mids(&real.root)))?;
        root_order.sort_by(|&a, &b| tau0[a].mid().total_cmp(&tau0[b].mid()));
        if let Some(w) = try_witness(&real.root, &root_order[..2], &z0, &mut attempts) {
            return Ok(not_robust(out, w, real));
        }
    }
    // On a carrier the direct cover gets half of the budget, the relaxation the rest.
    let mut direct_reason = None;
    if is_path {
        match direct_cover(real, &mut out, max_boxes / 2) {
            Cover::Decided => return Ok(out),
            Cover::Undecided(why) => direct_reason = Some(why),
        }
    } else if direct_robust(real, &mut out, max_boxes, direct_boxes, tighten) {
        return Ok(out);
    }
    let root = Node {
        p: rm.root,
        guess: [0.0; NZ],
        parent: None,
    };
    let paving = pave(root, |mut node, waiting| {
        out.boxes += 1;
        if is_path && out.boxes > 1 {
            // a narrower path interval: tighter relaxation
            let r = match real.relaxation(&real_box(&node.p)) {
                Ok(r) => r,
                Err(e) => return Visit::Stop(Err(e)),
            };
            for k in 0..NP {
                if k != T && k != V {
                    node.p[k] = node.p[k].intersection(r[k]);
                }
            }
        }
        let budget_left = out.boxes + waiting + 2 <= max_boxes;
        let e = match rm.enclose(&node.p, &node.guess, true) {
            Ok(mut e) => {
                if let Some(pz) = node.parent {
                    e.z = std::array::from_fn(|k| e.z[k].intersection(pz[k]));
                }
                e
            }
            Err(f) => {
                let (why, sens) = match f {
                    EncloseFailure::OutsideBall => return Visit::Done,
                    EncloseFailure::NoFloatSolution => ("no forward-kinematics solution was found near the nominal pose (Newton failed)", None),
                    EncloseFailure::NotContracted(s) => ("the Krawczyk test did not verify the pose and tensions over a parameter box", Some(s)),
                };
                if budget_left {
                    let k = split_choice(&node.p, sens.as_deref(), None);
                    return split(&node, k, node.guess, node.parent);
                }
                undecided.get_or_insert_with(|| format!("{why}; box budget of {max_boxes} spent"));
                return Visit::Done;
            }
        };
        if out.boxes == 1 {
            out.z = Some(e.z);
        }
        let zx: [Interval; 6] = std::array::from_fn(|k| e.z[k]);
        if !(0..6).all(|k| zx[k].interior(xb[k])) {
            out.leaves_ball = true;
        }
        // Z holds every real solution of the ball (injectivity, or contraction from the ball).
        let tau = match rm.tensions(&e.z, &node.p) {
            Ok(tau) => tau,
            Err(e) => return Visit::Stop(Err(e)),
        };
        if out.boxes == 1 {
            out.tensions = Some(tau);
        }
        if (0..6).any(|k| zx[k].disjoint(xb[k])) {
            return Visit::Done; // no real pose in the ball for these models
        }
        if tau.iter().all(proven_positive) {
            leaves.push(Leaf::new(node.p, &e, e.z, tau));
            return Visit::Done;
        }
        let mut order: Vec<usize> = (0..6).filter(|&k| !proven_positive(&tau[k])).collect();
        order.sort_by(|&a, &b| {
            (tau[a].inf() / tau[a].wid().max(1e-300))
                .total_cmp(&(tau[b].inf() / tau[b].wid().max(1e-300)))
        });
        let negative = tau.iter().any(|x| x.sup() < 0.0);
        if (negative || !budget_left) && attempts < 64 {
            if let Some(w) = try_witness(
                &node.p,
                &order,
                &real
                    .newton(&points(&mids(&real_box(&node.p))), &e.zt)
                    .unwrap_or(e.zt),
                &mut attempts,
            ) {
                return Visit::Stop(Ok(w));
            }
        }
        let i = order[0];
        if !budget_left {
            undecided.get_or_insert_with(|| {
                format!(
                    "the tension of cable {} is neither proven positive nor proven negative over the bounds (enclosure {} on a box of the relaxed system{}; no witness found); box budget of {max_boxes} spent",
                    real.cables[i],
                    fmt_iv(tau[i]),
                    if is_path { format!(", {}", super::carrier::where_text(&[node.p[T], node.p[V]], real.root[V].wid() > 0.0)) } else { String::new() }
                )
            });
            return Visit::Done;
        }
        let k = split_choice(&node.p, Some(&e.sens), Some(6 + i));
        split(&node, k, e.zt, Some(e.z))
    });
    match paving.stopped {
        Some(Ok(w)) => return Ok(not_robust(out, w, real)),
        Some(Err(e)) => return Err(e),
        None => {}
    }
    out.unique = real.unique_in_ball(&real.root, 6);
    if undecided.is_some() || out.leaves_ball {
        out.escape = real.pose_escape(&[0.0; NZ]);
    }
    if let Some(r) = undecided {
        out.verdict = Verdict::Undecided;
        out.reason = Some(match direct_reason {
            Some(d) => format!("{d}; then the relaxation: {r}"),
            None => r,
        });
        return Ok(out);
    }
    // Tighten the proven boxes where their tension bounds are far below the float worst
    // case, then report the union over them (boxes whose poses all leave the ball carry
    // nothing to prove and are not in the union).
    if !leaves.is_empty() && tighten > 0 {
        let goal: [f64; 6] = std::array::from_fn(|i| {
            real.float_worst(&real.root, i, &leaves[0].zt, true)
                .unwrap_or(f64::NAN)
        });
        out.boxes += refine(&rm, &mut leaves, &goal, tighten);
    }
    out.leaves_ball = leaves
        .iter()
        .any(|l| !(0..6).all(|k| l.z[k].interior(xb[k])));
    let hull_tau = leaves
        .iter()
        .map(|l| -> [Interval; 6] {
            std::array::from_fn(|k| crate::interval::iv(l.lo[k], l.tau[k].sup()))
        })
        .reduce(|h, t| std::array::from_fn(|k| h[k].convex_hull(t[k])));
    let hull_z = leaves
        .iter()
        .map(|l| l.z)
        .reduce(|h, t| std::array::from_fn(|k| h[k].convex_hull(t[k])));
    out.tensions = hull_tau.map(|h| match out.tensions {
        Some(r) => std::array::from_fn(|k| h[k].intersection(r[k])),
        None => h,
    });
    out.z = hull_z.map(|h| match out.z {
        Some(r) => std::array::from_fn(|k| h[k].intersection(r[k])),
        None => h,
    });
    if hull_tau.is_none() {
        out.reason = Some("no model within the bounds has its real pose in the ball: nothing to prove (enlarge --ball)".into());
    } else if out.leaves_ball {
        out.reason = Some(match &out.escape {
            Some(e) => format!(
                "the enclosure of the real poses reaches the edge of the ball, and a model within the bounds has its forward-kinematics pose certified outside it ({} in [{:.6}, {:.6}]{}): the verdict covers only the models whose real pose is in the ball (enlarge --ball or --ball-rotation)",
                ["x - x0", "y - y0", "z - z0", "delta_1", "delta_2", "delta_3"][e.coordinate],
                if e.coordinate < 3 { e.position[e.coordinate].inf() - real_c0(real)[e.coordinate] } else { e.rotation_offset[e.coordinate - 3].inf() },
                if e.coordinate < 3 { e.position[e.coordinate].sup() - real_c0(real)[e.coordinate] } else { e.rotation_offset[e.coordinate - 3].sup() },
                if e.no_pose_in_ball { "; proven: no forward-kinematics solution of that model in the ball" } else { "" }
            ),
            None => "the enclosure of the real poses reaches the edge of the ball: models whose real pose lies beyond it are not covered (enlarge --ball to include them)".into(),
        });
    }
    Ok(out)
}

pub(super) fn not_robust(out: Outcome, w: UncertainWitness, real: &Model) -> Outcome {
    not_robust_as(out, w, real, "negative")
}

/// [`not_robust`] with the witness's tension proven `what` ("negative", "below its minimum 1
/// N", ...).
pub(super) fn not_robust_as(
    mut out: Outcome,
    w: UncertainWitness,
    real: &Model,
    what: &str,
) -> Outcome {
    let k = real.cables.iter().position(|&c| c == w.cable).unwrap_or(0);
    out.verdict = Verdict::NotRobust;
    out.reason = Some(format!(
        "the tension of cable {} is proven {what} ({}) for a model within the bounds{}, with the real pose in the ball",
        w.cable,
        fmt_iv(w.tensions[k]),
        carrier_place(&w)
    ));
    out.witness = Some(w);
    out.unique = real.unique_in_ball(&real.root, 6);
    out
}

/// Where on the carrier a witness is (` at t = ...`), empty at a pose.
fn carrier_place(w: &UncertainWitness) -> String {
    match (w.t, w.v) {
        (Some(u), Some(v)) => format!(" at (u, v) = ({u}, {v})"),
        (Some(t), None) => format!(" at t = {t}"),
        _ => String::new(),
    }
}

/// The parameter of the relaxed system to bisect: among the `q_j` and `t`, the one with the
/// largest effect (from the float sensitivities `sens`) on row `row`, or on all rows
/// relative to their total when `row` is `None`; the widest when no sensitivity is known.
pub(super) fn split_choice(
    p: &[Interval; NP],
    sens: Option<&[[f64; NP]]>,
    row: Option<usize>,
) -> usize {
    let cand: Vec<usize> = (0..6)
        .map(|j| 7 * j + 6)
        .chain(CARRIER)
        .filter(|&k| p[k].wid() > 0.0)
        .collect();
    let Some(s) = sens else {
        return *cand
            .iter()
            .max_by(|&&a, &&b| p[a].wid().total_cmp(&p[b].wid()))
            .unwrap_or(&6);
    };
    let score = |k: usize| -> f64 {
        match row {
            Some(r) => s[r][k].abs() * p[k].wid(),
            None => (0..NZ)
                .map(|r| {
                    let tot: f64 = cand.iter().map(|&c| s[r][c].abs() * p[c].wid()).sum();
                    s[r][k].abs() * p[k].wid() / (tot + 1e-300)
                })
                .sum(),
        }
    };
    *cand
        .iter()
        .max_by(|&&a, &&b| score(a).total_cmp(&score(b)))
        .unwrap_or(&6)
}

pub(super) fn fmt_iv(x: Interval) -> String {
    format!("[{:.6e}, {:.6e}] N", x.inf(), x.sup())
}

/// A parameter box of the relaxed system whose tensions are proven positive.
pub(super) struct Leaf {
    pub(super) p: [Interval; NP],
    pub(super) zt: [f64; NZ],
    pub(super) z: [Interval; NZ],
    pub(super) tau: [Interval; 6],
    /// Proven lower bound of each tension over the box (`>= tau.inf()`: a box keeps the
    /// best bound of its ancestors).
    pub(super) lo: [f64; 6],
}

impl Leaf {
    fn new(p: [Interval; NP], e: &Enclosure, z: [Interval; NZ], tau: [Interval; 6]) -> Leaf {
        Leaf {
            p,
            zt: e.zt,
            z,
            tau,
            lo: std::array::from_fn(|i| tau[i].inf()),
        }
    }
}

/// Tightening of the proven boxes (best first): while some box's lower bound of a tension
/// `i` is below 95% of `goal_i` (a float estimate of the worst case, which only guides),
/// the box with the lowest ratio is bisected (on the parameter that moves that tension
/// most) and its halves enclosed; halves with no real pose in the ball are dropped, a half
/// that fails to be enclosed keeps its parent. At most `budget` boxes. Returns the number of
/// boxes enclosed. Every box stays proven: an enclosure of a half is intersected with its
/// parent's.
pub(super) fn refine(rm: &Model, leaves: &mut Vec<Leaf>, goal: &[f64; 6], budget: usize) -> usize {
    let xb = rm.ball_box();
    let score = |l: &Leaf| -> (f64, usize) {
        (0..6)
            .filter(|&i| goal[i] > 0.0)
            .map(|i| (l.lo[i] / goal[i], i))
            .fold((f64::INFINITY, 0), |a, b| if b.0 < a.0 { b } else { a })
    };
    let mut frozen: Vec<Leaf> = Vec::new();
    let mut n = 0;
    while n + 2 <= budget {
        let Some((at, (r, i))) = leaves
            .iter()
            .enumerate()
            .map(|(k, l)| (k, score(l)))
            .min_by(|a, b| a.1 .0.total_cmp(&b.1 .0))
        else {
            break;
        };
        if r >= 0.95 {
            break;
        }
        let leaf = leaves.swap_remove(at);
        let Some(sens) = rm.point_sensitivities(&points(&mids(&leaf.p)), &leaf.zt) else {
            frozen.push(leaf);
            continue;
        };
        let k = split_choice(&leaf.p, Some(&sens), Some(6 + i));
        let (lo, hi) = (leaf.p[k].inf(), leaf.p[k].sup());
        let mid = 0.5 * (lo + hi);
        let mut halves = Vec::with_capacity(2);
        let mut ok = true;
        for part in [crate::interval::iv(lo, mid), crate::interval::iv(mid, hi)] {
            let mut p = leaf.p;
            p[k] = part;
            n += 1;
            match rm.enclose(&p, &leaf.zt, true) {
                Ok(e) => {
                    let z: [Interval; NZ] = std::array::from_fn(|c| e.z[c].intersection(leaf.z[c]));
                    if (0..6).any(|c| z[c].disjoint(xb[c]) || z[c].is_empty()) {
                        continue;
                    }
                    match rm.tensions(&z, &p) {
                        Ok(tau) if tau.iter().all(proven_positive) => {
                            let mut h = Leaf::new(p, &e, z, tau);
                            h.lo = std::array::from_fn(|c| h.lo[c].max(leaf.lo[c]));
                            halves.push(h)
                        }
                        _ => ok = false,
                    }
                }
                Err(EncloseFailure::OutsideBall) => {}
                Err(_) => ok = false,
            }
        }
        if ok {
            leaves.extend(halves);
        } else {
            frozen.push(leaf);
        }
    }
    leaves.extend(frozen);
    n
}

/// The nominal position (float, for messages).
fn real_c0(real: &Model) -> [f64; 3] {
    (real.nominal)(real.root[T], real.root[V])
        .map(|(c, _, _)| mids(&c))
        .unwrap_or([0.0; 3])
}
