//! Best-first branch and bound for certified minimisation.
//!
//! A [`MinProblem`] supplies a rigorous lower bound of the objective on a box and a
//! `process` step (contract, exclude, split, certify). The driver keeps the boxes in a
//! priority queue ordered by lower bound, the best certified upper bound with its witness
//! (the incumbent), and stops when the smallest lower bound is within `tol` of the
//! incumbent. Every box the problem does not exclude stays accounted for, so the returned
//! `lo` is a proven lower bound of the minimum over the initial box, and `hi` is proven by
//! its witness.

use crate::interval::IBox;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// What `process` decided for a box.
#[derive(Debug, Clone)]
pub enum Step {
    /// The box holds no feasible point (or none better than the incumbent).
    Discard,
    /// Continue with these boxes (a contraction, or the halves of a bisection); they
    /// must cover every feasible point of the processed box.
    Boxes(Vec<IBox>),
    /// Stop refining this box: its lower bound stays part of the answer (a certified tiny
    /// box around a proven minimiser, or a box too small to decide).
    Final { boxes: IBox, decided: bool },
}

/// The answer of one `process` call: the step, and possibly a new certified upper bound
/// of the minimum with its witness.
#[derive(Debug, Clone)]
pub struct Processed<W> {
    pub step: Step,
    pub found: Option<(f64, W)>,
}

impl<W> Processed<W> {
    /// Drop the box.
    pub fn discard(found: Option<(f64, W)>) -> Self {
        Processed {
            step: Step::Discard,
            found,
        }
    }

    /// Continue with `boxes`.
    pub fn boxes(boxes: Vec<IBox>, found: Option<(f64, W)>) -> Self {
        let step = Step::Boxes(boxes);
        Processed { step, found }
    }

    /// Continue with the halves of `b` split at component `k` ([`IBox::bisect`]).
    pub fn split(b: &IBox, k: usize, found: Option<(f64, W)>) -> Self {
        let (l, r) = b.bisect(k);
        Self::boxes(vec![l, r], found)
    }

    /// Stop refining `b` ([`Step::Final`]).
    pub fn last(b: IBox, decided: bool, found: Option<(f64, W)>) -> Self {
        let step = Step::Final { boxes: b, decided };
        Processed { step, found }
    }
}

/// A certified minimisation problem.
pub trait MinProblem {
    /// The certificate of an upper bound.
    type Witness: Clone;
    /// A rigorous lower bound of the objective over the feasible points of `b`.
    fn lower_bound(&self, b: &IBox) -> f64;
    /// Test, contract or split `b`, knowing the incumbent upper bound `ub`.
    fn process(&self, b: IBox, ub: f64) -> Processed<Self::Witness>;
    /// True when the problem can tell that `lower_bound(child)` is `lower_bound(parent)` bit
    /// for bit ([`MinProblem::same_lower_bound`]); the driver then keeps a copy of each box it
    /// processes to ask.
    const SHARES_LOWER_BOUNDS: bool = false;
    /// True when `lower_bound(child)` is provably `lower_bound(parent)`, bit for bit, for a
    /// box `child` that `process(parent)` returned (so it need not be computed).
    fn same_lower_bound(&self, _parent: &IBox, _child: &IBox) -> bool {
        false
    }
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunStatus {
    /// The requested precision was reached (or the problem was shown infeasible below the cap).
    Complete,
    /// The box budget ran out first.
    BoxLimit,
    /// Boxes too small to split were left undecided.
    Unresolved,
}

/// Result of [`minimize`].
#[derive(Debug, Clone)]
pub struct MinResult<W> {
    /// Proven lower bound of the minimum (or of `cap` when nothing is found below it).
    pub lo: f64,
    /// Proven upper bound, with its witness; `None` if no feasible point was certified
    /// below `cap`.
    pub hi: Option<(f64, W)>,
    pub status: RunStatus,
    /// Boxes processed.
    pub boxes: usize,
    /// Hull of the boxes still open when the run ended (left in the queue with a lower
    /// bound below the final upper bound, or final): every feasible point with objective
    /// below the final upper bound (or below `cap` when none was found) that the problem
    /// never excluded lies in it. `None` when no box is open.
    pub open_hull: Option<IBox>,
}

/// An item of a best-first heap: a `BinaryHeap<MinFirst<T>>` pops the item of the smallest
/// `key` first (the heap is a max-heap, so the order is reversed; ties in any order).
pub struct MinFirst<T> {
    pub key: f64,
    pub item: T,
}
impl<T> PartialEq for MinFirst<T> {
    fn eq(&self, o: &Self) -> bool {
        self.key == o.key
    }
}
impl<T> Eq for MinFirst<T> {}
impl<T> PartialOrd for MinFirst<T> {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl<T> Ord for MinFirst<T> {
    fn cmp(&self, o: &Self) -> Ordering {
        o.key.total_cmp(&self.key)
    }
}

/// Options of [`minimize`].
#[derive(Debug, Clone, Copy)]
pub struct MinOptions {
    /// Absolute precision: stop when `hi - lo <= tol`.
    pub tol: f64,
    /// Search cap: feasible points with objective `>= cap` are not looked for.
    pub cap: f64,
    /// Box budget.
    pub max_boxes: usize,
}

/// Certified minimisation of `problem` over `init`, starting from an optional certified
/// incumbent.
pub fn minimize<P: MinProblem>(
    problem: &P,
    init: IBox,
    incumbent: Option<(f64, P::Witness)>,
    opt: MinOptions,
) -> MinResult<P::Witness> {
    let mut best: Option<(f64, P::Witness)> = incumbent.filter(|(u, _)| *u < opt.cap);
    let ub = |best: &Option<(f64, P::Witness)>| best.as_ref().map(|b| b.0).unwrap_or(opt.cap);
    let mut heap = BinaryHeap::new();
    let lb0 = problem.lower_bound(&init);
    heap.push(MinFirst {
        key: lb0,
        item: init,
    });
    let mut finals_lb = f64::INFINITY;
    let mut open_hull: Option<IBox> = None;
    let add_open = |h: &mut Option<IBox>, b: &IBox| {
        *h = Some(match h.take() {
            Some(x) => x.hull(b),
            None => b.clone(),
        })
    };
    let mut unresolved = false;
    let mut boxes = 0usize;
    let mut status = RunStatus::Complete;
    let mut frontier = f64::INFINITY;
    while let Some(e) = heap.pop() {
        let u = ub(&best);
        let stop_at = if best.is_some() { u - opt.tol } else { u };
        if e.key >= stop_at {
            // Every remaining box has lower bound >= e.key.
            frontier = e.key;
            if e.key < u {
                add_open(&mut open_hull, &e.item);
            }
            break;
        }
        if boxes >= opt.max_boxes {
            frontier = e.key;
            add_open(&mut open_hull, &e.item);
            status = RunStatus::BoxLimit;
            break;
        }
        boxes += 1;
        let parent = P::SHARES_LOWER_BOUNDS.then(|| e.item.clone());
        let out = problem.process(e.item, u);
        if let Some((v, w)) = out.found {
            if v < ub(&best) {
                best = Some((v, w));
            }
        }
        let u = ub(&best);
        match out.step {
            Step::Discard => {}
            Step::Boxes(bs) => {
                for b in bs {
                    // `e.key >= lower_bound(parent)`, so a child with the parent's lower
                    // bound has `e.key` as its own.
                    let same = parent
                        .as_ref()
                        .is_some_and(|a| problem.same_lower_bound(a, &b));
                    let lb = if same {
                        e.key
                    } else {
                        problem.lower_bound(&b).max(e.key)
                    };
                    if lb < u {
                        heap.push(MinFirst { key: lb, item: b });
                    }
                }
            }
            Step::Final { boxes: b, decided } => {
                let lb = problem.lower_bound(&b).max(e.key);
                if lb < u {
                    add_open(&mut open_hull, &b);
                    finals_lb = finals_lb.min(lb);
                    if !decided {
                        unresolved = true;
                    }
                }
            }
        }
    }
    let u = ub(&best);
    for e in heap.iter().filter(|e| e.key < u) {
        add_open(&mut open_hull, &e.item);
    }
    let lo = frontier.min(finals_lb).min(u);
    let hi_ok = best
        .as_ref()
        .map(|(h, _)| h - lo <= opt.tol)
        .unwrap_or(lo >= opt.cap);
    if status == RunStatus::Complete && !hi_ok && unresolved {
        status = RunStatus::Unresolved;
    }
    MinResult {
        lo,
        hi: best,
        status,
        boxes,
        open_hull,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interval::{iv, pt, Interval};

    /// Distance from the origin to the line x = 1 in the plane, with the witness being a
    /// point on the line: minimum 1.
    struct Line;
    impl MinProblem for Line {
        type Witness = f64;
        fn lower_bound(&self, b: &IBox) -> f64 {
            b.min_norm()
        }
        fn process(&self, b: IBox, _ub: f64) -> Processed<f64> {
            let x: Interval = b.0[0];
            if !x.contains(1.0) {
                return Processed::discard(None);
            }
            let b = IBox(vec![pt(1.0), b.0[1]]);
            let y = b.0[1];
            // certified point (1, y_mid) on the line
            let ym = y.mid();
            let found = Some(((pt(1.0) + pt(ym).sqr()).sqrt().sup(), ym));
            if y.wid() < 1e-12 {
                return Processed::last(b, true, found);
            }
            Processed::split(&b, 1, found)
        }
    }

    /// [`minimize`] of [`Line`] over `init`: tol 1e-9, cap 10, 10,000 boxes.
    fn minimize_line(init: IBox) -> MinResult<f64> {
        minimize(
            &Line,
            init,
            None,
            MinOptions {
                tol: 1e-9,
                cap: 10.0,
                max_boxes: 10_000,
            },
        )
    }

    #[test]
    fn finds_the_distance_to_a_line() {
        let r = minimize_line(IBox(vec![iv(-3.0, 3.0), iv(-3.0, 3.0)]));
        assert_eq!(r.status, RunStatus::Complete);
        let hi = r.hi.unwrap().0;
        assert!(
            r.lo <= 1.0 && 1.0 <= hi && hi - r.lo <= 1e-9,
            "{} {}",
            r.lo,
            hi
        );
    }

    #[test]
    fn reports_the_cap_when_nothing_is_below_it() {
        let r = minimize_line(IBox(vec![iv(-0.5, 0.5), iv(-0.5, 0.5)]));
        assert!(r.hi.is_none());
        assert_eq!(r.lo, 10.0);
    }
}
