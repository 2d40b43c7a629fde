//! The set test of the shared pruning (`FkOptions::set_width`): a box holds an equilibrium
//! only if some taut set `S` of its candidates holds gravity (its cone test fails) **and**
//! has all its cables at their lengths at once somewhere in the box (HC4 on the `|S|`
//! length equalities with every other cable's inequality does not empty the box). The
//! candidate test alone asks only whether each cable may reach its length somewhere in the
//! box; where gravity is in the cone of cables that are each near their length but never
//! together, it cannot conclude. The sets a box leaves go to the per-set solver, each on its
//! box contracted by its own equalities (every equilibrium of the box with taut set `S` lies
//! in `S`'s contracted box). The sets are tried largest first: a set whose cone cannot hold
//! gravity has no subset that can.

use super::*;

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
            let pe = model.pose_exprs_with(&mut b, chart, false);
            let (mut eqs, mut ineqs) = (vec![], vec![]);
            for (i, &e) in pe.len2.iter().enumerate() {
                if mask & (1 << i) != 0 {
                    eqs.push(e);
                } else {
                    ineqs.push(e);
                }
            }
            ineqs.extend(pe.bounds);
            b.system(eqs, ineqs)
        })
    }
}

/// The taut sets (cable masks) of `leaf`'s candidates that the box may hold, each with its
/// box contracted by its length equalities; `None` when there is none (the box holds no
/// equilibrium).
pub(super) fn set_test(
    model: &Model,
    sh: &Shared,
    systems: &mut SetSystems,
    leaf: &Leaf,
    forms: &Forms,
) -> Option<Vec<(u32, IBox)>> {
    let c = leaf.cand.len();
    // Largest sets first: a set whose cone test succeeds excludes every subset of it
    // (fewer columns, smaller cone).
    let mut subs: Vec<u32> = (1u32..(1 << c)).filter(|s| s.count_ones() <= 6).collect();
    subs.sort_by_key(|s| std::cmp::Reverse(s.count_ones()));
    let mut no_cone: Vec<u32> = vec![];
    let mut left = vec![];
    let mut vals = vec![];
    for sub in subs {
        let idx: Vec<usize> = (0..c).filter(|j| sub & (1 << j) != 0).collect();
        let mask: u32 = idx.iter().map(|&j| 1u32 << leaf.cand[j]).sum();
        if no_cone.iter().any(|&m| mask & m == mask) {
            continue;
        }
        let cols: Vec<Vec<Interval>> = idx.iter().map(|&j| leaf.cols[j].clone()).collect();
        let tm = set_tensions(model, &cols, idx.iter().map(|&j| leaf.tmax[j]));
        // (the mean-value forms are intersected with the natural enclosures: no weaker)
        // The cone test, then the rank condition (the tensions eliminated): either
        // excludes every subset of the set too (fewer columns: a smaller cone, a smaller
        // range).
        if forms.exclude(&idx, &cols, &leaf.f, &tm) || forms.rank_excludes(&idx, &cols, &leaf.f) {
            no_cone.push(mask);
            continue;
        }
        let mut bx = leaf.b.clone();
        let sys = systems.get(model, mask);
        if Fixpoint::new(Hc4::new(sys)).contract(&mut bx) == Outcome::Empty || bx.is_empty() {
            continue;
        }
        if bx != leaf.b && excluded_on(model, sh, &bx, &leaf.cand, &idx, &mut vals) {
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

/// The cone test of the candidates `idx` (of `cand`) over `b`, natural enclosures first,
/// then with the cone and rank tests on the mean-value forms.
fn excluded_on(
    model: &Model,
    sh: &Shared,
    b: &IBox,
    cand: &[usize],
    idx: &[usize],
    vals: &mut Vec<Interval>,
) -> bool {
    sh.sys.eval_all(&b.0, vals);
    let cols: Vec<Vec<Interval>> = idx.iter().map(|&j| sh.wrench(cand[j], vals)).collect();
    let f = sh.gravity(model, vals);
    let tm = tension_bounds(model, &cols);
    if cone_excluded_with(&cols, &f, &tm, &vertical()) {
        return true;
    }
    if cols
        .iter()
        .flatten()
        .chain(&f)
        .any(|x| !x.is_common_interval())
    {
        return false;
    }
    let exprs: Vec<[Expr; 6]> = idx
        .iter()
        .map(|&j| {
            let (p, m) = (sh.pe.p[cand[j]], sh.pe.mom[cand[j]]);
            [p[0], p[1], p[2], m[0], m[1], m[2]]
        })
        .collect();
    let f: [Interval; 6] = f.try_into().expect("a wrench has 6 components");
    set_excluded(&sh.sys, b, vals, &exprs, &sh.pe.mf, &cols, &f, &tm)
}
