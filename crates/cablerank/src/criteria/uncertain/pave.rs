//! The paving of the real parameter box by direct enclosures (module `direct`), on one branch
//! of the forward kinematics (issue 12).
//!
//! **One branch.** Each enclosure `d` over a box `P` proves, for every `p` in `P`, exactly one
//! FK solution `x_d(p)` in a box `c(p) + Z` (the inflated box of its Krawczyk test), and that
//! it lies in `c(p) + K(p) ⊂ c(p) + int Z` (`K ⊂ E = d.ex ⊂ Z`); `x_d` is continuous on `P`
//! (the Krawczyk test proves every Jacobian there regular). Two such functions `x_1`, `x_2`
//! on a connected set `F` of parameters (a box, or the common face of two boxes), each of
//! them locally one of these enclosures' solutions, agree on all of `F` as soon as they agree
//! at one point: the set where they agree is closed, and open, since near a point `p` where
//! they agree `x_2` stays in the interior of the box `c_1 + Z_1` of an enclosure of `x_1`
//! holding `p` (finitely many, closed), where `x_1` is the only solution. The point check
//! ([`Model::same_branch_at`]): a point enclosure at `p` (a box holding a solution) inside
//! both parallelotopes at `p` (`c(p) + E`).
//!
//! So the first cover (when the root box itself fails the direct test) is linked node by node
//! of its bisection tree: the covers of the two halves of a node, each one branch by
//! induction, agree at the node's centre (on the common face), hence on the whole face, and
//! glue into one continuous branch over the node's box. A half of the tightening agrees with
//! its parent at one point of the half. At a pose the first cover cuts the box into slabs
//! (module `slab`) instead: the halves of a slab overlap in a convex set (where `q_j` is that
//! of the parent's centre) that holds the parent's centre, the linking point; the same
//! argument applies, the sets being convex (connected). The branch over the root box holds the nominal model,
//! so it is the real pose continued from the nominal one (docs/decisions.md).

use super::direct::{nested, Direct, DirectPaving};
use super::model::*;
use super::slab::Slab;
use crate::interval::{pt, Interval};

struct DirectLeaf {
    p: [Interval; NP],
    /// The part of the box (module `slab`), if only a part.
    slab: Option<Slab>,
    d: Direct,
}

impl DirectLeaf {
    /// Is the point `at` in the leaf's set?
    fn holds(&self, at: &[f64; NP]) -> bool {
        (0..NP).all(|i| self.p[i].contains(at[i]))
            && self.slab.as_ref().map_or(true, |s| s.contains(at))
    }
}

/// Budgets and goals of one paving.
struct Goals<'g> {
    goal: &'g [f64; 6],
    target: f64,
    budget: usize,
}

/// Is the box `x` inside the parallelotope of `d` (centre `p~`) at the point `at` of its set,
/// `c(at) + E`, `c(at) = x~ + S (at - p~)`? Then the solution in `x` is `d`'s at `at`.
pub(super) fn holds_at(d: &Direct, at: &[f64; NP], x: &[Interval; 6]) -> bool {
    let pm = &d.centre;
    (0..6).all(|i| {
        let c = (0..NP).fold(pt(d.zt[i]), |s, k| {
            if d.sx[i][k] == 0.0 || at[k] == pm[k] {
                s
            } else {
                s + pt(d.sx[i][k]) * (pt(at[k]) - pt(pm[k]))
            }
        });
        x[i].subset(c + d.ex[i])
    })
}

impl<'a> Model<'a> {
    /// The real parameter box paved by direct enclosures: the box whose lowest tension bound
    /// is furthest below its goal (`goal_i`, a float estimate of the worst case that only
    /// guides; `target` its fraction) is bisected, on the parameter that moves the pose most
    /// relative to its spread, until every box meets the target (tensions whose goal is not
    /// positive ask only for positivity) or `budget` enclosures are spent. A half that cannot
    /// be enclosed, or not proven on its parent's branch, leaves its parent in the paving.
    /// `None`: the root box has no first cover on one branch within the budget (see the
    /// module documentation).
    pub(super) fn direct_pave(
        &self,
        goal: &[f64; 6],
        target: f64,
        budget: usize,
    ) -> Option<DirectPaving> {
        let g = Goals {
            goal,
            target,
            budget,
        };
        let mut boxes = 0;
        let mut linked = true;
        let mut leaves =
            self.first_cover(&self.root, None, &[0.0; NZ], 0, &mut boxes, &mut linked, &g)?;
        // The premise of the one-branch argument: the branch holds the nominal model, whose
        // pose is the nominal one (offset x = 0, exactly). Checked at the nominal parameters
        // (the carrier's at the root's centre): a leaf holding them has x = 0 inside its
        // parallelotope there, so its solution there is x = 0.
        let mut p0 = mids(&self.root);
        p0[..T].fill(0.0);
        let zero = [pt(0.0); 6];
        if !leaves
            .iter()
            .any(|l| l.holds(&p0) && holds_at(&l.d, &p0, &zero))
        {
            return None;
        }
        // Where a node's halves were not linked at its centre: the FK map of every model of
        // each leaf injective on the hull of all their pose boxes (every leaf then encloses
        // the one solution of its models in that hull), else no verdict.
        if !linked {
            let u: [Interval; 6] = std::array::from_fn(|i| {
                leaves
                    .iter()
                    .map(|l| l.d.x[i])
                    .reduce(|a, b| a.convex_hull(b))
                    .expect("a cover is not empty")
            });
            for l in &leaves {
                let norm = self.uniqueness_norm(&u, &l.p);
                if norm.is_nan() || norm >= 1.0 {
                    return None;
                }
            }
        }

        let mut frozen: Vec<DirectLeaf> = Vec::new();
        let score = |l: &DirectLeaf| -> f64 {
            (0..6)
                .map(|i| {
                    let lo = l.d.tau[i].inf();
                    if goal[i] > 0.0 && goal[i].is_finite() {
                        lo / (target * goal[i])
                    } else if lo > 0.0 {
                        f64::INFINITY
                    } else {
                        -1.0
                    }
                })
                .fold(f64::INFINITY, f64::min)
        };
        // Positivity only (no positive goal): the leaves short of it must all be split
        // before the paving proves it, each split spends two enclosures and removes at most
        // one short leaf, and a frozen short leaf stays short. So once the short leaves
        // outnumber half of the enclosures left (or one is frozen), the budget cannot end in
        // a proof: the paving stops there, with the same outcome (the proof's total work,
        // the sum of the short leaves' bisection trees, does not depend on their order).
        let positivity = !goal.iter().any(|&g| g > 0.0 && g.is_finite());
        let lowest = |l: &DirectLeaf| -> f64 {
            (0..6)
                .map(|i| l.d.tau[i].inf())
                .fold(f64::INFINITY, f64::min)
        };
        while boxes + 2 <= budget {
            // the lowest score first; among the leaves short of positivity the lowest bound
            // first (the hardest, so that a hopeless paving stops early)
            let Some((at, s)) = leaves
                .iter()
                .enumerate()
                .map(|(k, l)| (k, (score(l), lowest(l))))
                .min_by(|a, b| a.1 .0.total_cmp(&b.1 .0).then(a.1 .1.total_cmp(&b.1 .1)))
                .map(|(k, s)| (k, s.0))
            else {
                break;
            };
            if s >= 1.0 {
                break;
            }
            if positivity {
                let short = leaves.iter().filter(|l| score(l) < 1.0).count();
                if frozen.iter().any(|l| score(l) < 1.0) || 2 * short > budget - boxes {
                    break;
                }
            }
            let leaf = leaves.swap_remove(at);
            let parts = match &leaf.slab {
                Some(s) => {
                    let j = match leaf.d.slab_split {
                        Some(j) => j,
                        None => self.slab_split(s, &leaf.d.centre, &leaf.d.zt)?,
                    };
                    let (a, b) = s.halves(j, &leaf.d.centre);
                    [(leaf.p, Some(a)), (leaf.p, Some(b))]
                }
                None => {
                    let k = match leaf.d.split {
                        Some(k) => k,
                        None => pose_split(&leaf.p, |i, k| leaf.d.sx[i][k])?,
                    };
                    let (a, b) = halves(&leaf.p, k);
                    [(a, None), (b, None)]
                }
            };
            let mut halves = Vec::with_capacity(2);
            for (p, slab) in parts {
                boxes += 1;
                if let Some(mut d) = self.direct_in(&p, &leaf.d.zt, slab.as_ref()) {
                    // The half's pose must be its parent's (two FK solutions of one model
                    // would not be comparable, and the leaves would not follow one branch):
                    // the half's parallelotope lies in its parent's for every model of the
                    // half ([`nested`]: the parent's solution is unique there), or both agree
                    // at the half's centre (the module documentation), or the FK map is
                    // injective on the hull of the two pose boxes.
                    if !nested(&d, &p, &leaf.d, &leaf.p)
                        && !self.same_branch_at(&d.centre, &d.zt, [(&d, &p), (&leaf.d, &leaf.p)])
                    {
                        let u: [Interval; 6] =
                            std::array::from_fn(|i| d.x[i].convex_hull(leaf.d.x[i]));
                        let norm = self.uniqueness_norm(&u, &p);
                        if norm.is_nan() || norm >= 1.0 {
                            continue;
                        }
                    }
                    // so the parent's enclosures hold on the half too
                    for i in 0..6 {
                        d.tau[i] = d.tau[i].intersection(leaf.d.tau[i]);
                        d.mu[i] = d.mu[i].intersection(leaf.d.mu[i]);
                    }
                    if slab.is_none() {
                        self.tighten(&p, &mut d, goal, target, false);
                    }
                    for i in 0..6 {
                        d.x[i] = d.x[i].intersection(leaf.d.x[i]);
                    }
                    halves.push(DirectLeaf { p, slab, d });
                }
            }
            if halves.len() == 2 {
                leaves.extend(halves);
            } else {
                frozen.push(leaf);
            }
        }
        leaves.extend(frozen);
        let hull = |f: &dyn Fn(&DirectLeaf) -> [Interval; 6]| -> [Interval; 6] {
            leaves
                .iter()
                .map(f)
                .reduce(|a, b| std::array::from_fn(|i| a[i].convex_hull(b[i])))
                .unwrap_or([Interval::EMPTY; 6])
        };
        Some(DirectPaving {
            tau: hull(&|l| l.d.tau),
            x: hull(&|l| l.d.x),
            mu: hull(&|l| l.d.mu),
            boxes,
        })
    }

    /// A cover of `p` by boxes that the direct test encloses, on one FK branch: `p` itself,
    /// or the covers of its halves (depth first, the lower half first) linked at the centre
    /// of `p` ([`Model::same_branch_at`]; see the module documentation; `linked` turns false
    /// where that fails). `pending`: the halves still waiting above, counted against the
    /// budget. `None`: no cover within the budget.
    #[allow(clippy::too_many_arguments)]
    fn first_cover(
        &self,
        p: &[Interval; NP],
        slab: Option<&Slab>,
        guess: &[f64; NZ],
        pending: usize,
        boxes: &mut usize,
        linked: &mut bool,
        g: &Goals,
    ) -> Option<Vec<DirectLeaf>> {
        *boxes += 1;
        if let Some(mut d) = self.direct_in(p, guess, slab) {
            // the root box gets the monotonicity test even when it meets its target (one
            // test, about as costly as two enclosures: the reported bounds of a plain verdict;
            // not on a slab, whose enclosure holds only on part of the box)
            if slab.is_none() {
                self.tighten(p, &mut d, g.goal, g.target, *boxes == 1);
            }
            return Some(vec![DirectLeaf {
                p: *p,
                slab: slab.cloned(),
                d,
            }]);
        }
        if *boxes + pending + 2 > g.budget {
            return None;
        }
        // At a pose the sets are cut along the effective scalars `q_j` (module `slab`), else
        // the box along the parameter that moves the pose most.
        let at_pose = CARRIER.iter().all(|&k| p[k].wid() == 0.0);
        let root_slab;
        let slab = match slab {
            None if at_pose => {
                root_slab = self.root_slab(p)?;
                Some(&root_slab)
            }
            s => s,
        };
        let pc = slab.map_or_else(|| mids(p), |s| s.centre(p));
        let zt = self.newton(&points(&pc), guess)?;
        let (a, b, at) = match slab {
            Some(s) => {
                let j = self.slab_split(s, &pc, &zt)?;
                let (sa, sb) = s.halves(j, &pc);
                // the halves overlap where q_j is that of the centre, which lies in both
                ((*p, Some(sa)), (*p, Some(sb)), pc)
            }
            None => {
                let sens = self.point_sensitivities(&points(&pc), &zt)?;
                let k = pose_split(p, |i, k| sens[i][k])?;
                let (a, b) = halves(p, k);
                // the point of the common face at the centre of `p` (the split value exactly)
                let mut at = pc;
                at[k] = a[k].sup();
                ((a, None), (b, None), at)
            }
        };
        let mut la = self.first_cover(&a.0, a.1.as_ref(), &zt, pending + 1, boxes, linked, g)?;
        let lb = self.first_cover(&b.0, b.1.as_ref(), &zt, pending, boxes, linked, g)?;
        fn holding<'l>(
            l: &'l [DirectLeaf],
            at: &[f64; NP],
        ) -> Vec<(&'l Direct, &'l [Interval; NP])> {
            l.iter()
                .filter(|l| l.holds(at))
                .map(|l| (&l.d, &l.p))
                .collect()
        }
        let (ha, hb) = (holding(&la, &at), holding(&lb, &at));
        if !ha
            .iter()
            .any(|&da| hb.iter().any(|&db| self.same_branch_at(&at, &zt, [da, db])))
        {
            *linked = false;
        }
        la.extend(lb);
        Some(la)
    }

    /// Do the enclosures `ds` (each over its box, all holding the point `at`) give the same
    /// FK solution at `at`? Proven when a point enclosure there (a box holding a solution) lies
    /// in each one's parallelotope at `at`, where each has only one solution ([`holds_at`]).
    pub(super) fn same_branch_at(
        &self,
        at: &[f64; NP],
        guess: &[f64; NZ],
        ds: [(&Direct, &[Interval; NP]); 2],
    ) -> bool {
        let Some(e) = self.direct(&points(at), guess) else {
            return false;
        };
        ds.iter().all(|(d, _)| holds_at(d, at, &e.x))
    }

    /// The monotonicity test (module `mono`) on a direct enclosure whose tension bounds miss
    /// their target (positivity, or `target` times a positive goal): its bounds replace those
    /// of `d` (they are within them), and its bisection hint is kept. `always`: also when
    /// the bounds meet their target.
    fn tighten(
        &self,
        p: &[Interval; NP],
        d: &mut Direct,
        goal: &[f64; 6],
        target: f64,
        always: bool,
    ) {
        let short = always
            || (0..6).any(|i| {
                let lo = d.tau[i].inf();
                !(lo > 0.0) || (goal[i] > 0.0 && goal[i].is_finite() && lo < target * goal[i])
            });
        if !short {
            return;
        }
        if let Some(m) = self.monotone(p, d, goal) {
            d.tau = m.tau;
            d.split = m.split.map(|(k, _)| k);
            if let Ok(rho) = self.nominal_lengths(p) {
                for i in 0..6 {
                    d.mu[i] = d.mu[i].intersection(d.tau[i] / (rho[i] + p[7 * i + 6]));
                }
            }
        }
    }
}

/// The parameter of `p` that moves the pose most relative to its spread (`sx(i, k)`: the
/// float `dx_i / dp_k`, up to sign): the bisection of [`Model::direct_pave`].
fn pose_split(p: &[Interval; NP], sx: impl Fn(usize, usize) -> f64) -> Option<usize> {
    let spread: Vec<f64> = (0..6)
        .map(|i| (0..NP).map(|k| (sx(i, k) * p[k].wid()).abs()).sum::<f64>() + 1e-300)
        .collect();
    let effect = |k: usize| -> f64 {
        (0..6)
            .map(|i| (sx(i, k) * p[k].wid()).abs() / spread[i])
            .sum()
    };
    (0..NP)
        .filter(|&k| p[k].wid() > 0.0)
        .max_by(|&a, &b| effect(a).total_cmp(&effect(b)))
}

/// The halves of `p` in parameter `k`.
fn halves(p: &[Interval; NP], k: usize) -> ([Interval; NP], [Interval; NP]) {
    let (lo, hi) = (p[k].inf(), p[k].sup());
    let mid = 0.5 * (lo + hi);
    let (mut a, mut b) = (*p, *p);
    a[k] = crate::interval::iv(lo, mid);
    b[k] = crate::interval::iv(mid, hi);
    (a, b)
}
