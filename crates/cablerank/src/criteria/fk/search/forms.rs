//! Mean-value forms of the wrenches over a pose box, and the cone test (Farkas vectors)
//! checked with them: the shared pruning's (`analyse`), the set test's and the per-set
//! solver's.

use super::tube;
use super::*;
use crate::solve::cone::box_farkas_vector;

/// The cone test at the cables' lengths goes on to sets of candidates (all of them at
/// their lengths together, or all but one) this many levels down...
const SETS_DEPTH: usize = 2;

/// ... on boxes whose widest weighted side is below this.
const SETS_MAX_WIDTH: f64 = 0.7;

/// The mean-value forms of a box's candidates (see `analyse`).
pub(super) struct Forms {
    pub mv: MeanValue,
    /// Per kept candidate, its index among the candidates before the slack ones were
    /// dropped (its wrench is rows `6 row .. 6 row + 6` of `mv`).
    pub row: Vec<usize>,
    /// First row of the moment of gravity in `mv`.
    pub nf: usize,
}

impl Forms {
    /// Proven: the kept candidates `idx` (their columns `cols`, tension bounds `tmax`) do
    /// not hold `f` anywhere in the box. The Farkas vectors are checked with the scalar
    /// mean-value forms of `y . w_i` and `y . F` (each within the componentwise bound): the
    /// first-order correlations between the components (one rotation moves them all)
    /// cancel in the sum.
    pub fn exclude(
        &self,
        idx: &[usize],
        cols: &[Vec<Interval>],
        f: &[Interval],
        tmax: &[f64],
    ) -> bool {
        farkas_candidates(cols, f, tmax).iter().any(|y| {
            let (yf, yw) = self.dots(y, idx, cols, f);
            certify_dots(yf, &yw, tmax)
        })
    }

    /// The mean-value enclosures of `y . F` and of `y . w_i` for the kept candidates `idx`
    /// (their columns `cols`), each within the sum of the natural enclosures.
    fn dots(
        &self,
        y: &[f64],
        idx: &[usize],
        cols: &[Vec<Interval>],
        f: &[Interval],
    ) -> (Interval, Vec<Interval>) {
        let yw: Vec<Interval> = idx
            .iter()
            .zip(cols)
            .map(|(&j, col)| self.mv.dot(y, 6 * self.row[j], col))
            .collect();
        let yf = f[..3]
            .iter()
            .zip(y)
            .fold(pt(0.0), |s, (x, &yy)| s + *x * pt(yy))
            + self.mv.dot(&y[3..5], self.nf, &f[3..5]);
        (yf, yw)
    }

    /// The cone test with each candidate's wrench enclosed only where its cable is at its
    /// length: at an equilibrium `x` of the box with taut set `S`, every cable of `S` is at
    /// its length, so `x` lies in the box `b_i` of `b` contracted by `|p_i|^2 = rho_i^2`
    /// (mean-value forms) for each `i` in `S`, and `F(x) = sum_S t_i w_i(x)` with `w_i(x)`
    /// in its enclosure over `b_i`. A Farkas vector `y` with `inf(y . F) > sum_i T_i
    /// max(0, sup_{b_i} y . w_i)` (`T_i` the tension bounds from the same enclosures) then
    /// proves that no equilibrium is in `b`; a candidate whose `b_i` is empty is never taut
    /// in `b`. On wide boxes `b_i` is the shell about cable `i`'s sphere, thinner than `b`
    /// across it. `cols`: the kept candidates' columns over `b`.
    ///
    /// Where that fails (on boxes below `SETS_MAX_WIDTH`), the equilibria are split by the
    /// set `S` of their positive tensions: `S` is every candidate left (then all of them
    /// are at their lengths together: the cone test on the tube of their common zeros,
    /// [`Forms::joint_excluded`]; a set above `max_taut` is not searched), or it misses one
    /// of them, and the same test goes on for each such set, `SETS_DEPTH` levels down.
    pub fn exclude_at_lengths(
        &self,
        model: &Model,
        b: &IBox,
        cols: &[Vec<Interval>],
        f: &[Interval],
    ) -> bool {
        let parts: Vec<AtLength> = (0..cols.len())
            .filter_map(|j| self.at_length(b, cols, j))
            .collect();
        // On wider boxes the sets' tests hardly ever succeed (docs/performance/fk.md, `fk10`).
        let w = model.weights(6);
        let wk = (0..6).map(|k| b.0[k].wid() * w[k]).fold(0.0, f64::max);
        let depth = if wk < SETS_MAX_WIDTH { SETS_DEPTH } else { 0 };
        let mut memo = vec![None; 1 << parts.len()];
        let full = (1u32 << parts.len()) - 1;
        self.excluded_sets(model, b, cols, &parts, f, full, depth, &mut memo)
    }

    /// Proven: no equilibrium of `b` has its positive tensions among the cables `mask` of
    /// `parts`: the cone test of their per-cable enclosures; or, `depth` levels down, by
    /// the largest such set `S`: all of `mask` at their lengths together (only up to
    /// `max_taut`, [`Forms::joint_excluded`]), or `mask` less one cable.
    #[allow(clippy::too_many_arguments)]
    fn excluded_sets(
        &self,
        model: &Model,
        b: &IBox,
        cols: &[Vec<Interval>],
        parts: &[AtLength],
        f: &[Interval],
        mask: u32,
        depth: usize,
        memo: &mut Vec<Option<bool>>,
    ) -> bool {
        if let Some(v) = memo[mask as usize] {
            return v;
        }
        let idx: Vec<usize> = (0..parts.len()).filter(|&j| mask & (1 << j) != 0).collect();
        let sub: Vec<&AtLength> = idx.iter().map(|&j| &parts[j]).collect();
        let mut v = self.cone_excludes(model, &sub, f, &self.mv.dx);
        if !v && depth > 0 && idx.len() >= 2 {
            let whole = idx.len() > model.max_taut || self.joint_excluded(model, b, cols, &sub, f);
            v = whole
                && idx.iter().all(|&j| {
                    self.excluded_sets(model, b, cols, parts, f, mask & !(1 << j), depth - 1, memo)
                });
        }
        memo[mask as usize] = Some(v);
        v
    }

    /// Candidate `j`'s wrench over `b_j`, the box `b` contracted by its cable at its length
    /// (the others at most theirs, then its equality again); `None` when `b_j` is empty
    /// (the cable is never taut in `b`).
    fn at_length(&self, b: &IBox, cols: &[Vec<Interval>], j: usize) -> Option<AtLength> {
        let mut bi = b.clone();
        let at_length = self.mv.contract_eq0(self.len_row(j), &mut bi)
            && (0..cols.len()).all(|l| l == j || self.mv.contract_le0(self.len_row(l), &mut bi))
            && self.mv.contract_eq0(self.len_row(j), &mut bi);
        if !at_length {
            return None;
        }
        let dx = self.mv.offsets(&bi);
        let row = 6 * self.row[j];
        let col = (0..6)
            .map(|k| meet(cols[j][k], self.mv.form_with(row + k, &dx)))
            .collect();
        Some(AtLength { j, row, dx, col })
    }

    /// The row of candidate `j`'s length inequality in `mv`.
    fn len_row(&self, j: usize) -> usize {
        self.nf + 2 + self.row[j]
    }

    /// Proven: no tensions of the cables `parts` (each wrench over its own box) hold `f`
    /// (gravity's moment by its mean-value form over the sub-box `fdx`) at a pose of `b`.
    fn cone_excludes(
        &self,
        model: &Model,
        parts: &[&AtLength],
        f: &[Interval],
        fdx: &[Interval],
    ) -> bool {
        self.cone_with(
            model,
            parts,
            f,
            &|j, y| {
                self.mv
                    .dot_with(y, parts[j].row, &parts[j].col, &parts[j].dx)
            },
            &|y| self.mv.dot_with(y, self.nf, &f[3..5], fdx),
        )
    }

    /// The cone test of the columns `parts` with the enclosures `wdot(j, y)` of `y . w_j`
    /// and `fdot(y)` of gravity's moment's part `y_3 F_3 + y_4 F_4` (`y` the first 5 or 2
    /// components): the vertical Farkas vector and the one optimised for the enclosures.
    fn cone_with(
        &self,
        model: &Model,
        parts: &[&AtLength],
        f: &[Interval],
        wdot: &dyn Fn(usize, &[f64]) -> Interval,
        fdot: &dyn Fn(&[f64]) -> Interval,
    ) -> bool {
        if parts.is_empty() {
            // no cable can be taut: only a zero `F` would be held
            return f.iter().any(|x| !x.contains(0.0));
        }
        let ecols: Vec<Vec<Interval>> = parts.iter().map(|p| p.col.clone()).collect();
        let tmax = tension_bounds(model, &ecols);
        let mut ys = vertical().to_vec();
        ys.extend(box_farkas_vector(&ecols, f, &tmax));
        ys.iter().any(|y| {
            let yw: Vec<Interval> = (0..parts.len()).map(|j| wdot(j, y)).collect();
            let yf = f[..3]
                .iter()
                .zip(y)
                .fold(pt(0.0), |s, (x, &yy)| s + *x * pt(yy))
                + fdot(&y[3..5]);
            certify_dots(yf, &yw, &tmax)
        })
    }

    /// Proven: no equilibrium of `b` has all the cables `parts` at their lengths together:
    /// `b` contracted by all their equalities (and every candidate's inequality), twice, is
    /// empty, or the cone test fails on the tube of their common zeros in it.
    fn joint_excluded(
        &self,
        model: &Model,
        b: &IBox,
        cols: &[Vec<Interval>],
        parts: &[&AtLength],
        f: &[Interval],
    ) -> bool {
        let mut bt = b.clone();
        for _ in 0..2 {
            let ok = parts
                .iter()
                .all(|p| self.mv.contract_eq0(self.len_row(p.j), &mut bt))
                && (0..cols.len()).all(|l| self.mv.contract_le0(self.len_row(l), &mut bt));
            if !ok {
                return true;
            }
        }
        let rows: Vec<usize> = parts.iter().map(|p| self.len_row(p.j)).collect();
        let tb = match tube::tube(&self.mv, &rows, &bt) {
            None => return true,
            Some(None) => return false,
            Some(Some(t)) => t,
        };
        let unit =
            |k: usize| -> [f64; 6] { std::array::from_fn(|r| if r == k { 1.0 } else { 0.0 }) };
        let joint: Vec<AtLength> = parts
            .iter()
            .map(|p| AtLength {
                j: p.j,
                row: p.row,
                col: (0..6)
                    .map(|k| tb.dot(&self.mv, &unit(k), p.row, &p.col))
                    .collect(),
                dx: tb.dx.clone(),
            })
            .collect();
        let mut ft = f.to_vec();
        ft[3] = tb.dot(&self.mv, &[1.0], self.nf, &f[3..4]);
        ft[4] = tb.dot(&self.mv, &[1.0], self.nf + 1, &f[4..5]);
        let refs: Vec<&AtLength> = joint.iter().collect();
        self.cone_with(
            model,
            &refs,
            &ft,
            &|j, y| tb.dot(&self.mv, y, refs[j].row, &refs[j].col),
            &|y| tb.dot(&self.mv, y, self.nf, &ft[3..5]),
        )
    }
}

/// A candidate's wrench enclosed over a sub-box of the forms' box where its cable is at its
/// length.
#[derive(Clone)]
struct AtLength {
    /// Its index among the kept candidates.
    j: usize,
    /// Its first wrench row in `mv`.
    row: usize,
    /// `x - m` over the sub-box.
    dx: Vec<Interval>,
    /// The wrench's enclosure over the sub-box.
    col: Vec<Interval>,
}

/// The Farkas vectors the cone tests try: the vertical one, then those of
/// [`farkas_vectors`] (guidance: each is checked with intervals).
fn farkas_candidates(cols: &[Vec<Interval>], f: &[Interval], tmax: &[f64]) -> Vec<Vec<f64>> {
    let mut ys = vertical().to_vec();
    ys.extend(farkas_vectors(cols, f, tmax));
    ys
}

/// Point values and interval Jacobian rows of some expressions over a box, for
/// mean-value forms about the box's midpoint.
pub(super) struct MeanValue {
    /// `x - m` over the box, per variable.
    pub(super) dx: Vec<Interval>,
    /// Enclosure of each expression at the midpoint.
    pub(super) at_mid: Vec<Interval>,
    /// Interval gradient of each expression over the box.
    pub(super) jac: Vec<Vec<Interval>>,
    /// The midpoint.
    pub(super) mid: Vec<f64>,
}

/// The mean-value forms of `rows` of `sys` over `b` (`vals`: the natural values over `b`),
/// in the first 6 variables (the pose; the expressions must not depend on the others).
pub(super) fn mean_value(sys: &System, b: &IBox, vals: &[Interval], rows: &[Expr]) -> MeanValue {
    let m = b.mid();
    let jac = sys.jacobian_with(vals, rows);
    let mb: Vec<Interval> = m.iter().map(|&x| pt(x)).collect();
    let mut vm = vec![];
    sys.eval_all(&mb, &mut vm);
    MeanValue {
        dx: b.0[..6].iter().zip(&m).map(|(x, &c)| *x - pt(c)).collect(),
        at_mid: rows.iter().map(|e| vm[e.index()]).collect(),
        jac,
        mid: m[..6].to_vec(),
    }
}

impl MeanValue {
    /// Enclosure over the box of `sum_j y_j e_{r0 + j}` (the expressions `r0..r0+len(y)`):
    /// `sum_j y_j e_j(m) + sum_k (sum_j y_j J_jk) (x_k - m_k)`, intersected with the sum of
    /// the natural enclosures `nat`.
    pub fn dot(&self, y: &[f64], r0: usize, nat: &[Interval]) -> Interval {
        self.dot_with(y, r0, nat, &self.dx)
    }

    /// [`MeanValue::dot`] over a sub-box of the forms' box, `dx` its `x - m`.
    fn dot_with(&self, y: &[f64], r0: usize, nat: &[Interval], dx: &[Interval]) -> Interval {
        let mut v = pt(0.0);
        let mut natural = pt(0.0);
        for (j, &yy) in y.iter().enumerate() {
            v = add_scaled(v, yy, self.at_mid[r0 + j]);
            natural = add_scaled(natural, yy, nat[j]);
        }
        for (k, dk) in dx.iter().enumerate() {
            let g = y.iter().enumerate().fold(pt(0.0), |s, (j, &yy)| {
                add_scaled(s, yy, self.jac[r0 + j][k])
            });
            v += g * *dk;
        }
        let both = v.intersection(natural);
        if both.is_empty() {
            natural
        } else {
            both
        }
    }
}

impl MeanValue {
    /// The coordinate to split `b` (the box of the forms, or a sub-box of it) on: the
    /// largest relative smear summed over the rows, each row's smears
    /// `|J_rk| wid(b_k)` divided by their sum (so that every row weighs the same whatever
    /// its units), among the coordinates whose width times `w_k` is at least `min_w`. A
    /// heuristic choice (floats), nothing is concluded from it; `None` when no row has a
    /// finite positive smear.
    pub fn smear_split(&self, b: &IBox, w: &[f64], min_w: f64) -> Option<usize> {
        let n = self.dx.len();
        let mut tot = vec![0.0; n];
        let mut any = false;
        for row in &self.jac {
            let s: Vec<f64> = (0..n).map(|k| row[k].mag() * b.0[k].wid()).collect();
            let sum: f64 = s.iter().sum();
            if !(sum.is_finite() && sum > 0.0) {
                continue;
            }
            any = true;
            for (t, sk) in tot.iter_mut().zip(&s) {
                *t += sk / sum;
            }
        }
        if !any {
            return None;
        }
        (0..n)
            .filter(|&k| b.0[k].wid() * w[k] >= min_w)
            .max_by(|&x, &y| tot[x].total_cmp(&tot[y]))
    }

    /// Contract the box `b` (the box of the forms, or a sub-box of it) by the inequality
    /// `e_r <= 0` through its mean-value form: a point `x` of `b` satisfies it only if
    /// `e_r(m) + sum_k j_k (x_k - m_k) <= 0` for some `j` in the interval gradient, so for
    /// each `k` whose gradient entry `[lo, hi]` has one sign, `min(lo d, hi d) <= R` with
    /// `d = x_k - m_k` and `R = sup(-e_r(m) - sum_{l != k} J_l (x_l - m_l))` (`x_l` over the
    /// current `b`): this bounds `d` on one side. `false` when the box is proven empty.
    pub fn contract_le0(&self, r: usize, b: &mut IBox) -> bool {
        self.contract_signed(r, b, false)
    }

    /// Contract `b` by the equality `e_r = 0` ([`MeanValue::contract_le0`] for `e_r` and
    /// for `-e_r`); `false` when the box is proven to hold no zero of `e_r`.
    pub fn contract_eq0(&self, r: usize, b: &mut IBox) -> bool {
        self.contract_signed(r, b, false) && self.contract_signed(r, b, true)
    }

    /// [`MeanValue::contract_le0`] for `e_r`, or for `-e_r` when `neg` (exact negations).
    fn contract_signed(&self, r: usize, b: &mut IBox, neg: bool) -> bool {
        let n = self.dx.len();
        let sg = |x: Interval| if neg { -x } else { x };
        for k in 0..n {
            let g = sg(self.jac[r][k]);
            if g.contains(0.0) || !g.is_common_interval() {
                continue;
            }
            let rest = (0..n)
                .filter(|&l| l != k)
                .fold(-sg(self.at_mid[r]), |s, l| {
                    s - sg(self.jac[r][l]) * (b.0[l] - pt(self.mid[l]))
                });
            if !rest.is_common_interval() {
                continue;
            }
            let rr = pt(rest.sup());
            let m = pt(self.mid[k]);
            let x = b.0[k];
            if g.inf() > 0.0 {
                // d <= R / lo (R >= 0) or R / hi (R < 0)
                let den = if rr.inf() >= 0.0 { g.inf() } else { g.sup() };
                let ub = (m + rr / pt(den)).sup();
                if ub < x.inf() {
                    return false;
                }
                if ub < x.sup() {
                    b.0[k] = iv(x.inf(), ub);
                }
            } else {
                // d >= R / hi (R >= 0) or R / lo (R < 0)
                let den = if rr.inf() >= 0.0 { g.sup() } else { g.inf() };
                let lb = (m + rr / pt(den)).inf();
                if lb > x.sup() {
                    return false;
                }
                if lb > x.inf() {
                    b.0[k] = iv(lb, x.sup());
                }
            }
        }
        true
    }

    /// The mean-value form of expression `r` over a sub-box of the forms' box (`dx` its
    /// `x - m`).
    fn form_with(&self, r: usize, dx: &[Interval]) -> Interval {
        dx.iter()
            .zip(&self.jac[r])
            .fold(self.at_mid[r], |s, (d, g)| s + *g * *d)
    }

    /// `x - m` over a sub-box of the forms' box.
    fn offsets(&self, b: &IBox) -> Vec<Interval> {
        b.0[..self.mid.len()]
            .iter()
            .zip(&self.mid)
            .map(|(x, &c)| *x - pt(c))
            .collect()
    }
}

/// `s + y x`, the same interval as inari's, with the product skipped where `y` is zero and
/// `x` not empty (then it is exactly `[0, 0]`: the Farkas vectors are often sparse).
pub(super) fn add_scaled(s: Interval, y: f64, x: Interval) -> Interval {
    if y == 0.0 && !x.is_empty() {
        s
    } else {
        s + pt(y) * x
    }
}

/// `a` intersected with `b` (two enclosures of one value), or `a` if they do not meet
/// (rounding only).
fn meet(a: Interval, b: Interval) -> Interval {
    let both = a.intersection(b);
    if both.is_empty() {
        a
    } else {
        both
    }
}

/// `x` (the natural enclosure of expression `r` over the box) intersected with its
/// mean-value form.
pub(super) fn tighten(x: Interval, mv: &MeanValue, r: usize) -> Interval {
    meet(x, mv.form_with(r, &mv.dx))
}

/// The cone test and the rank test (`rank`) of a taut set over the pose part of `b`, with
/// the mean-value forms of its wrench columns `cols` and of the moment of gravity `mf`
/// (expressions of `sys`; `vals` their natural values over `b`, `w` and `f` the natural
/// enclosures of the columns and of gravity's wrench, `tmax` the tension bounds). Proven:
/// no tensions in `[0, tmax]` (cone), or none at all (rank), balance gravity in the box.
#[allow(clippy::too_many_arguments)]
pub(super) fn set_excluded(
    sys: &System,
    b: &IBox,
    vals: &[Interval],
    cols: &[[Expr; 6]],
    mf: &[Expr; 3],
    w: &[Vec<Interval>],
    f: &[Interval; 6],
    tmax: &[f64],
) -> bool {
    let k = w.len();
    let mut rows: Vec<Expr> = cols.iter().flatten().copied().collect();
    rows.extend(&mf[..2]);
    let forms = Forms {
        mv: mean_value(sys, b, vals, &rows),
        row: (0..k).collect(),
        nf: 6 * k,
    };
    let cols: Vec<Vec<Interval>> = w
        .iter()
        .enumerate()
        .map(|(j, c)| {
            c.iter()
                .enumerate()
                .map(|(r, x)| tighten(*x, &forms.mv, 6 * j + r))
                .collect()
        })
        .collect();
    let mut f = *f;
    f[3] = tighten(f[3], &forms.mv, 6 * k);
    f[4] = tighten(f[4], &forms.mv, 6 * k + 1);
    let all: Vec<usize> = (0..k).collect();
    forms.exclude(&all, &cols, &f, tmax) || forms.rank_excludes(&all, &cols, &f)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `x0 + 2 x1 - 1 <= 0` (and `x0 x0 - x2 <= 0`) over boxes of 6 variables.
    fn forms_over(b: &IBox) -> MeanValue {
        let mut bld = Builder::new(6);
        let (x0, x1, x2) = (bld.var(0), bld.var(1), bld.var(2));
        let two = bld.cst(2.0);
        let one = bld.cst(1.0);
        let t = bld.mul(two, x1);
        let s = bld.add(x0, t);
        let e = bld.sub(s, one);
        let q = bld.mul(x0, x0);
        let e2 = bld.sub(q, x2);
        let sys = bld.system(vec![], vec![e, e2]);
        let mut vals = vec![];
        sys.eval_all(&b.0, &mut vals);
        mean_value(&sys, b, &vals, &[e, e2])
    }

    #[test]
    fn the_skipped_products_change_no_sum() {
        let xs = [
            iv(-1.5, 2.25),
            iv(1e300, 1.7e308),
            Interval::ENTIRE,
            iv(0.1, 0.1),
            iv(f64::NEG_INFINITY, -3.0),
        ];
        for s in xs {
            for x in xs {
                for y in [0.0, -0.0, 0.1, -7.0] {
                    let want = s + pt(y) * x;
                    assert_eq!(add_scaled(s, y, x), want, "{s} + {y} {x}");
                }
            }
            // an empty operand empties the sum, skipped or not
            assert!(add_scaled(s, 0.0, Interval::EMPTY).is_empty());
        }
    }

    #[test]
    fn the_split_goes_where_the_functions_vary_most() {
        // x0 + 2 x1 - 1 and x0^2 - x2 on [0, 1]^6: relative smears x0: 1/3 + 2/3,
        // x1: 2/3, x2: 1/3 (x3..x5: 0)
        let b = IBox(vec![iv(0.0, 1.0); 6]);
        let mv = forms_over(&b);
        let w = [1.0; 6];
        assert_eq!(mv.smear_split(&b, &w, 0.5), Some(0));
        // x0 narrow: below the minimum width, x1 next
        let mut c = b.clone();
        c.0[0] = iv(0.0, 0.1);
        assert_eq!(mv.smear_split(&c, &w, 0.5), Some(1));
        // nothing wide enough
        assert_eq!(mv.smear_split(&b, &w, 2.0), None);
    }

    #[test]
    fn the_equality_contraction_keeps_every_zero() {
        let b = IBox(vec![iv(0.0, 1.0); 6]);
        let mv = forms_over(&b);
        let mut c = b.clone();
        // x0 + 2 x1 = 1: x1 = (1 - x0) / 2 in [0, 1/2]
        assert!(mv.contract_eq0(0, &mut c));
        assert!(c.0[1].sup() >= 0.5 && c.0[1].sup() < 0.5 + 1e-12);
        for k in 0..=20 {
            let x0 = k as f64 / 20.0;
            assert!(c.0[0].contains(x0) && c.0[1].contains((1.0 - x0) / 2.0));
        }
        // a box where the expression is positive everywhere, one where it is negative
        for lo in [0.7, -0.5] {
            let d = IBox(vec![iv(lo, lo + 0.1); 6]);
            let mvd = forms_over(&d);
            let mut e = d.clone();
            assert!(!mvd.contract_eq0(0, &mut e), "{lo}");
        }
    }

    #[test]
    fn the_tube_keeps_every_common_zero() {
        // x0 + 2 x1 = 1 and x2 = x0^2 on [0, 1]^6
        let b = IBox(vec![iv(0.0, 1.0); 6]);
        let mv = forms_over(&b);
        let t = tube::tube(&mv, &[0, 1], &b).unwrap().unwrap();
        for k in 0..=20 {
            let x0 = k as f64 / 20.0;
            let x = [x0, (1.0 - x0) / 2.0, x0 * x0, 0.3, 0.9, 0.1];
            for (d, (&xk, &m)) in t.dx.iter().zip(x.iter().zip(&mv.mid)) {
                assert!(d.contains(xk - m), "{k}");
            }
        }
        // both expressions vanish at the common zeros: their tube forms contain 0, and a
        // constant shift of one of them does not
        assert!(t.dot(&mv, &[1.0], 0, &[iv(-1.0, 2.0)]).contains(0.0));
        assert!(t.dot(&mv, &[1.0], 1, &[iv(-1.0, 1.0)]).contains(0.0));
        assert!(t
            .dot(&mv, &[1.0, 1.0], 0, &[iv(-1.0, 2.0), iv(-1.0, 1.0)])
            .contains(0.0));
        // no common zero: x0 + 2 x1 >= 1.8 for x0 >= 0.8, x1 >= 0.5
        let mut c = b.clone();
        c.0[0] = iv(0.8, 1.0);
        c.0[1] = iv(0.5, 1.0);
        assert!(tube::tube(&mv, &[0, 1], &c).is_none());
    }

    #[test]
    fn the_length_contraction_cuts_off_the_infeasible_part_only() {
        let b = IBox(vec![iv(0.0, 1.0); 6]);
        let mv = forms_over(&b);
        let mut c = b.clone();
        assert!(mv.contract_le0(0, &mut c));
        // x1 <= (1 - x0) / 2 <= 1/2; x0 <= 1 - 2 x1 <= 1 (no cut)
        assert!(c.0[1].sup() >= 0.5 && c.0[1].sup() < 0.5 + 1e-12);
        assert_eq!(c.0[0], iv(0.0, 1.0));
        assert_eq!(c.0[2..], b.0[2..]);
        // every feasible point stays
        for (x0, x1) in [(0.0, 0.5), (1.0, 0.0), (0.3, 0.35)] {
            assert!(c.0[0].contains(x0) && c.0[1].contains(x1));
        }
        // x0^2 <= x2: the gradient in x2 is -1, so x2 >= x0^2 (lower bound 0: no cut here)
        assert!(mv.contract_le0(1, &mut c));
        assert_eq!(c.0[2], iv(0.0, 1.0));
        // a box where the inequality fails everywhere: empty
        let far = IBox(vec![iv(2.0, 3.0); 6]);
        let mvf = forms_over(&far);
        let mut f = far.clone();
        assert!(!mvf.contract_le0(0, &mut f));
    }
}
