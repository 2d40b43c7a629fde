//! The set test of the shared pruning: a box holds an equilibrium only if some taut set `S`
//! of its candidates holds gravity (its cone test fails) **and** has all its cables at their
//! lengths at once somewhere in the box (HC4 on the `|S|` length equalities with every
//! other cable's inequality does not empty the box). The candidate test alone asks only
//! whether each cable may reach its length somewhere in the box, and where gravity is in the
//! cone of cables that are each near their length but never together it cannot conclude.
//!
//! The sets a box leaves are inherited by its sub-boxes (a set excluded on a box is excluded
//! on every sub-box), and the box is contracted to the hull of its sets' contracted boxes
//! (every equilibrium of the box lies in the box of its own taut set). A set whose length
//! equalities are infeasible makes every superset infeasible too.

use super::*;

/// The set test runs on the boxes narrower than this many leaf widths (and on every box
/// below one where it ran).
pub(super) const SET_WIDTH: f64 = 4.0;

/// Per chart, the system of each taut set tried: its lengths as equations, the other
/// cables' lengths (and the orientation bound) as inequalities; built on first use.
pub(super) struct SetSystems {
    chart: usize,
    systems: BTreeMap<u32, System>,
}

impl SetSystems {
    pub fn new(chart: usize) -> SetSystems {
        SetSystems {
            chart,
            systems: BTreeMap::new(),
        }
    }

    fn get(&mut self, model: &Model, mask: u32) -> &System {
        let chart = self.chart;
        self.systems.entry(mask).or_insert_with(|| {
            let mut b = Builder::new(6);
            let pe = model.pose_exprs(&mut b, chart);
            let (mut eqs, mut ineqs) = (vec![], vec![]);
            for (i, &e) in pe.len2.iter().enumerate() {
                if mask & (1 << i) != 0 {
                    eqs.push(e);
                } else {
                    ineqs.push(e);
                }
            }
            ineqs.extend(pe.orient);
            b.system(eqs, ineqs)
        })
    }
}

/// The taut sets (cable masks) of `leaf`'s candidates that the box may hold, each with its
/// box contracted by its length equalities; `None` when there is none (the box holds no
/// equilibrium). `alive`: the sets left on the parent box (only those are tried).
pub(super) fn set_test(
    model: &Model,
    sh: &Shared,
    systems: &mut SetSystems,
    leaf: &Leaf,
    forms: &Forms,
    alive: Option<&[u32]>,
) -> Option<Vec<(u32, IBox)>> {
    let c = leaf.cand.len();
    let mut infeasible: Vec<u32> = vec![];
    let mut left = vec![];
    let mut vals = vec![];
    for sub in 1u32..(1 << c) {
        if sub.count_ones() > 6 {
            continue;
        }
        let idx: Vec<usize> = (0..c).filter(|j| sub & (1 << j) != 0).collect();
        let mask: u32 = idx.iter().map(|&j| 1u32 << leaf.cand[j]).sum();
        if alive.is_some_and(|a| !a.contains(&mask)) || infeasible.iter().any(|&m| mask & m == m) {
            continue;
        }
        let cols: Vec<Vec<Interval>> = idx.iter().map(|&j| leaf.cols[j].clone()).collect();
        let tm = set_tensions(model, &cols, idx.iter().map(|&j| leaf.tmax[j]));
        if cone_excluded_with(&cols, &leaf.f, &tm, &vertical())
            || forms.exclude(&idx, &cols, &leaf.f, &tm)
        {
            continue;
        }
        let mut bx = leaf.b.clone();
        let sys = systems.get(model, mask);
        if Fixpoint::new(Hc4::new(sys)).contract(&mut bx) == Outcome::Empty || bx.is_empty() {
            infeasible.push(mask);
            continue;
        }
        if bx != leaf.b && cone_excluded_on(model, sh, &bx, &leaf.cand, &idx, &mut vals) {
            continue;
        }
        left.push((mask, bx));
    }
    (!left.is_empty()).then_some(left)
}

/// The tension bounds of a taut set: the smaller of the leaf's and of the set's own vertical
/// balance (its cables may all pull up where some other candidate does not).
pub(super) fn set_tensions(
    model: &Model,
    cols: &[Vec<Interval>],
    leaf_tmax: impl Iterator<Item = f64>,
) -> Vec<f64> {
    tension_bounds(model, cols)
        .into_iter()
        .zip(leaf_tmax)
        .map(|(o, l)| o.min(l))
        .collect()
}

/// The cone test of the candidates `idx` (of `cand`) with the natural enclosures over `b`.
fn cone_excluded_on(
    model: &Model,
    sh: &Shared,
    b: &IBox,
    cand: &[usize],
    idx: &[usize],
    vals: &mut Vec<Interval>,
) -> bool {
    sh.sys.eval_all(&b.0, vals);
    let cols: Vec<Vec<Interval>> = idx
        .iter()
        .map(|&j| {
            let i = cand[j];
            let p = sh.pe.p[i].map(|e| vals[e.index()]);
            let m = sh.pe.mom[i].map(|e| vals[e.index()]);
            vec![p[0], p[1], p[2], m[0], m[1], m[2]]
        })
        .collect();
    let f = [
        pt(0.0),
        pt(0.0),
        -model.weight,
        vals[sh.pe.mf[0].index()],
        vals[sh.pe.mf[1].index()],
        pt(0.0),
    ];
    let tm = tension_bounds(model, &cols);
    cone_excluded_with(&cols, &f, &tm, &vertical())
}
