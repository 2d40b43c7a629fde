//! The method of criterion 2: step 1 prunes the region for all subsets at once (regular
//! `M_S` and all 6-cable tensions positive proves no subset has a solution in a box); step
//! 2 decides each subset on the boxes left, with the statics contractor, HC4 and Krawczyk
//! in the general solver (`solve::solver`).
//! May depend on: `interval`, `solve`.

use super::system::Statics;
use super::{SubccOptions, SubccSolution, SubsetAnswer, SubsetResult, UndecidedRegion};
use crate::interval::{pt, IBox, Interval};
use crate::solve::hc4::{Contractor, Fixpoint, Hc4, Newton, Outcome, Sequence};
use crate::solve::solver::{LargestFirst, SolveStatus, Solver, SolverOptions};
use crate::solve::{pave, Visit};
use std::convert::Infallible;

/// The statics contractor of one subset: on the pose part of a cell, the 6-cable tensions
/// must vanish for the dropped cables and equal the kept cables' tensions (when `M_S` is
/// proven regular on the cell; otherwise it does nothing).
struct StaticsCtc<'a> {
    statics: &'a Statics<'a>,
    mask: u32,
}

impl Contractor for StaticsCtc<'_> {
    fn contract(&mut self, b: &mut IBox) -> Outcome {
        if self.statics.geo.outside_region(&b.0[..6]) {
            return Outcome::Empty;
        }
        let Some(t) = self.statics.tensions(&b.0[..6]) else {
            return Outcome::Nonempty;
        };
        let mut v = 6;
        for j in 0..6 {
            if self.mask & (1 << j) == 0 {
                // A dropped cable: the padded equilibrium has t_j = 0.
                if !t[j].contains(0.0) {
                    return Outcome::Empty;
                }
            } else {
                let nt = b.0[v].intersection(t[j]);
                if nt.is_empty() {
                    return Outcome::Empty;
                }
                b.0[v] = nt;
                v += 1;
            }
        }
        Outcome::Nonempty
    }
}

/// A pose box left by the shared pruning, with its 6-cable tension enclosure.
pub(super) struct Left {
    pose: IBox,
    t: Option<[Interval; 6]>,
}

/// Step 1: bisect the region until each box is proven free of sub-CC solutions for every
/// subset (regular `M_S`, all 6-cable tensions positive) or the budget is spent.
pub(super) fn prune(statics: &Statics, budget: usize) -> (Vec<Left>, usize) {
    let geo = statics.geo;
    let region = geo.region();
    let scale: Vec<f64> = region.0.iter().map(|x| x.wid().max(1e-300)).collect();
    let mut left = vec![];
    let mut boxes = 0;
    // The right half first (the order the results were recorded in before the paver).
    pave(region.clone(), |b, waiting| -> Visit<IBox, Infallible> {
        if geo.outside_region(&b.0) {
            return Visit::Done;
        }
        boxes += 1;
        let t = statics.tensions(&b.0);
        if let Some(t) = &t {
            if t.iter().all(|x| x.inf() > 0.0) {
                return Visit::Done;
            }
        }
        if boxes + waiting >= budget || b.max_width() == 0.0 {
            left.push(Left { pose: b, t });
            return Visit::Done;
        }
        // split the widest relative component
        let k = (0..6)
            .max_by(|&i, &j| (b.0[i].wid() / scale[i]).total_cmp(&(b.0[j].wid() / scale[j])))
            .unwrap();
        let (l, r) = b.bisect(k);
        Visit::Split(r, l)
    });
    (left, boxes)
}

/// Every non-empty proper subset of the 6 cables as a bit mask, by size then
/// lexicographically.
pub(super) fn subsets() -> Vec<u32> {
    let mut v: Vec<u32> = (1..63).collect();
    v.sort_by_key(|m| {
        let bits: Vec<u32> = (0..6).filter(|k| m & (1 << k) != 0).collect();
        (m.count_ones(), bits)
    });
    v
}

impl SubsetAnswer {
    /// The subset `cables` proven to have no solution before any search.
    fn none(cables: Vec<usize>) -> SubsetAnswer {
        SubsetAnswer {
            cables,
            result: SubsetResult::NoSolution,
            solutions: vec![],
            undecided: vec![],
            boxes: 0,
            status: SolveStatus::Complete,
        }
    }
}

/// Criterion 2 for one subset, from the boxes left by the pruning.
pub(super) fn solve_subset(
    statics: &Statics,
    mask: u32,
    left: &[Left],
    tmax: &[Option<f64>],
    opts: &SubccOptions,
) -> SubsetAnswer {
    let geo = statics.geo;
    let kept: Vec<usize> = (0..6).filter(|k| mask & (1 << k) != 0).collect();
    let cables: Vec<usize> = kept.iter().map(|&k| geo.cables[k]).collect();
    // Boxes where this subset is still possible.
    let possible: Vec<&Left> = left
        .iter()
        .filter(|l| match &l.t {
            None => true,
            Some(t) => (0..6).all(|j| {
                if mask & (1 << j) == 0 {
                    t[j].contains(0.0)
                } else {
                    t[j].sup() >= 0.0
                }
            }),
        })
        .collect();
    if possible.is_empty() {
        return SubsetAnswer::none(cables);
    }
    let tdom: Option<Vec<Interval>> = kept
        .iter()
        .map(|&j| geo.tension_domain(j, tmax[j]))
        .collect();
    let Some(tdom) = tdom else {
        // some kept cable cannot reach its minimum tension anywhere in the region
        return SubsetAnswer::none(cables);
    };
    let sys = geo.system(mask);
    let mut domain = geo.region();
    domain.0.extend(tdom.iter().copied());
    let cells: Vec<IBox> = possible
        .iter()
        .map(|l| {
            let mut c = l.pose.clone();
            for (i, &j) in kept.iter().enumerate() {
                let mut x = tdom[i];
                if let Some(t) = &l.t {
                    x = x.intersection(t[j]);
                }
                c.0.push(x);
            }
            c
        })
        .filter(|c| !c.is_empty())
        .collect();
    let ceil: Vec<f64> = domain
        .0
        .iter()
        .map(|x| {
            if x.wid().is_finite() {
                0.05 * x.wid()
            } else {
                1.0
            }
        })
        .collect();
    let ctc = Sequence(vec![
        Box::new(StaticsCtc { statics, mask }),
        Box::new(Fixpoint::new(Hc4::new(&sys))),
        Box::new(Newton::new(&sys, ceil)),
    ]);
    // Bisection: the widest component relative to the region (and tension range). On
    // these systems it needs several times fewer cells than the smear heuristic, whose
    // Jacobian-weighted impacts favour the tensions.
    let scale = domain
        .0
        .iter()
        .map(|x| {
            if x.wid().is_finite() && x.wid() > 0.0 {
                x.wid()
            } else {
                1.0
            }
        })
        .collect();
    let mut solver = Solver::new(
        &sys,
        Box::new(ctc),
        SolverOptions {
            max_boxes: opts.max_boxes,
            time_limit: opts.time_limit,
            min_width_rel: 1e-9,
            ..Default::default()
        },
    )
    .with_bisector(Box::new(LargestFirst { scale }));
    let res = solver.solve_cells(domain, cells);
    let region = |cell: &IBox, reason: String| UndecidedRegion {
        position: [
            pt(geo.c[0]) + cell.0[0],
            pt(geo.c[1]) + cell.0[1],
            pt(geo.c[2]) + cell.0[2],
        ],
        cgr: [cell.0[3], cell.0[4], cell.0[5]],
        reason,
    };
    let mut undecided: Vec<UndecidedRegion> = res
        .undecided
        .iter()
        .map(|u| region(&u.cell, u.reason.describe()))
        .collect();
    // The tension domain is an outer enclosure of the limits: a solution counts only when
    // its tensions are proven within them.
    let mut solutions: Vec<SubccSolution> = vec![];
    for s in &res.solutions {
        let sol = geo.solution(&kept, &s.enclosure);
        match geo.within_limits(&kept, &sol.tensions) {
            Some(true) => solutions.push(sol),
            Some(false) => {}
            None => undecided.push(region(
                &s.enclosure,
                "a solution whose tension is within rounding of its limit".into(),
            )),
        }
    }
    let complete = res.status == SolveStatus::Complete && undecided.is_empty();
    let result = SubsetResult::of(&solutions, complete);
    SubsetAnswer {
        cables,
        result,
        solutions,
        undecided,
        boxes: res.boxes,
        status: if res.status == SolveStatus::Complete && !complete {
            SolveStatus::Unresolved
        } else {
            res.status
        },
    }
}
