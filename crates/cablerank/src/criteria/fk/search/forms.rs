//! Mean-value forms of the wrenches over a pose box, and the cone test (Farkas vectors)
//! checked with them: the shared pruning's (`analyse`), the set test's and the per-set
//! solver's.

use super::*;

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
        let mut ys = vertical().to_vec();
        ys.extend(farkas_vectors(cols, f, tmax));
        ys.iter().any(|y| {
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
            certify_dots(yf, &yw, tmax)
        })
    }
}

/// Point values and interval Jacobian rows of some expressions over a box, for
/// mean-value forms about the box's midpoint.
pub(super) struct MeanValue {
    /// `x - m` over the box, per variable.
    dx: Vec<Interval>,
    /// Enclosure of each expression at the midpoint.
    at_mid: Vec<Interval>,
    /// Interval gradient of each expression over the box.
    jac: Vec<Vec<Interval>>,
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
    }
}

impl MeanValue {
    /// Enclosure over the box of `sum_j y_j e_{r0 + j}` (the expressions `r0..r0+len(y)`):
    /// `sum_j y_j e_j(m) + sum_k (sum_j y_j J_jk) (x_k - m_k)`, intersected with the sum of
    /// the natural enclosures `nat`.
    pub fn dot(&self, y: &[f64], r0: usize, nat: &[Interval]) -> Interval {
        let mut v = pt(0.0);
        let mut natural = pt(0.0);
        for (j, &yy) in y.iter().enumerate() {
            v += pt(yy) * self.at_mid[r0 + j];
            natural += pt(yy) * nat[j];
        }
        for (k, dk) in self.dx.iter().enumerate() {
            let g = y
                .iter()
                .enumerate()
                .fold(pt(0.0), |s, (j, &yy)| s + pt(yy) * self.jac[r0 + j][k]);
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

/// `x` (the natural enclosure of expression `r` over the box) intersected with its
/// mean-value form.
pub(super) fn tighten(x: Interval, mv: &MeanValue, r: usize) -> Interval {
    let v = mv
        .dx
        .iter()
        .zip(&mv.jac[r])
        .fold(mv.at_mid[r], |s, (d, g)| s + *g * *d);
    let both = x.intersection(v);
    if both.is_empty() {
        x
    } else {
        both
    }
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
