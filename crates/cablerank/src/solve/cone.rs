//! Certified exclusion of a conic combination: over a box of parameters, prove that no
//! `t >= 0` (with `t_i <= T_i`) solves `sum_i t_i w_i(X) = F(X)` for any `X` in the box.
//!
//! Farkas' lemma: `F` is not in the cone of the `w_i` iff some `y` has `y . w_i <= 0` for
//! every `i` and `y . F > 0`. Floating point picks `y`: the residual `y = F - W t*` of the
//! non-negative least-squares solution `t*` at the box's midpoint (Lawson–Hanson; its
//! optimality conditions give `W^T y <= 0` and `y . F = |y|^2`), and when that one fails,
//! the `y` a small linear program optimises for the whole box ([`box_farkas_vector`]: the
//! residual has `y . w_i = 0` on the columns it uses, so any width of their enclosures
//! defeats it). The conclusion is drawn with intervals only: for every `X` in the box and
//! every `t` in `[0, T]`,
//!
//! `y . (F(X) - sum t_i w_i(X)) >= inf(y . F) - sum_i T_i max(0, sup(y . w_i))`,
//!
//! so a positive right-hand side proves that the equation has no solution in the box
//! (with bounded `T_i`; an unbounded `T_i` is allowed where `sup(y . w_i) <= 0`).
//! May depend on: `interval`.

use crate::interval::{mid_rows, pt, Interval};

/// Non-negative least squares `min |A x - b|, x >= 0` (Lawson–Hanson active set), `A`
/// given by columns of length `n`. Floating point, for guidance.
pub fn nnls(cols: &[Vec<f64>], b: &[f64]) -> Vec<f64> {
    let k = cols.len();
    let n = b.len();
    let mut x = vec![0.0; k];
    let mut passive = vec![false; k];
    let resid = |x: &[f64]| -> Vec<f64> {
        (0..n)
            .map(|r| b[r] - (0..k).map(|j| cols[j][r] * x[j]).sum::<f64>())
            .collect()
    };
    let scale: f64 = cols
        .iter()
        .flat_map(|c| c.iter())
        .chain(b.iter())
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(1e-300);
    let tol = 1e-12 * scale * scale * (k as f64 + 1.0);
    for _outer in 0..(3 * k + 3) {
        let r = resid(&x);
        let w: Vec<f64> = (0..k)
            .map(|j| (0..n).map(|i| cols[j][i] * r[i]).sum())
            .collect();
        let cand = (0..k)
            .filter(|&j| !passive[j] && w[j] > tol)
            .max_by(|&a, &b| w[a].total_cmp(&w[b]));
        let Some(j0) = cand else { break };
        passive[j0] = true;
        for _inner in 0..(3 * k + 3) {
            let idx: Vec<usize> = (0..k).filter(|&j| passive[j]).collect();
            let z = least_squares(cols, b, &idx);
            let Some(z) = z else {
                passive[j0] = false;
                return x;
            };
            if z.iter().all(|&v| v > 0.0) {
                for (i, &j) in idx.iter().enumerate() {
                    x[j] = z[i];
                }
                for j in 0..k {
                    if !passive[j] {
                        x[j] = 0.0;
                    }
                }
                break;
            }
            // step towards z until a variable hits 0
            let mut alpha = 1.0f64;
            for (i, &j) in idx.iter().enumerate() {
                if z[i] <= 0.0 {
                    let d = x[j] - z[i];
                    if d > 0.0 {
                        alpha = alpha.min(x[j] / d);
                    }
                }
            }
            for (i, &j) in idx.iter().enumerate() {
                x[j] += alpha * (z[i] - x[j]);
                if x[j] <= 1e-15 * scale {
                    x[j] = 0.0;
                    passive[j] = false;
                }
            }
        }
    }
    x
}

/// Least squares on the columns `idx` by the normal equations (small, guidance only).
fn least_squares(cols: &[Vec<f64>], b: &[f64], idx: &[usize]) -> Option<Vec<f64>> {
    let p = idx.len();
    let mut a = vec![vec![0.0; p + 1]; p];
    for (r, &i) in idx.iter().enumerate() {
        for (c, &j) in idx.iter().enumerate() {
            a[r][c] = cols[i].iter().zip(&cols[j]).map(|(x, y)| x * y).sum();
        }
        a[r][p] = cols[i].iter().zip(b).map(|(x, y)| x * y).sum();
    }
    for c in 0..p {
        let piv = (c..p).max_by(|&x, &y| a[x][c].abs().total_cmp(&a[y][c].abs()))?;
        if a[piv][c].abs() < 1e-300 {
            return None;
        }
        a.swap(c, piv);
        for r in 0..p {
            if r != c {
                let f = a[r][c] / a[c][c];
                for k in c..=p {
                    a[r][k] -= f * a[c][k];
                }
            }
        }
    }
    Some((0..p).map(|r| a[r][p] / a[r][r]).collect())
}

/// Proven: for every `X` of the box the columns `cols[i]` and the right-hand side `f`
/// enclose, no `t` with `0 <= t_i <= tmax[i]` solves `sum t_i cols[i] = f`. `false` means
/// not proven (never "a solution exists").
pub fn cone_excluded(cols: &[Vec<Interval>], f: &[Interval], tmax: &[f64]) -> bool {
    cone_excluded_with(cols, f, tmax, &[])
}

/// [`cone_excluded`], also trying the Farkas vectors `extra` (given by the caller, e.g. a
/// direction known to separate on wide boxes) when the least-squares one fails.
pub fn cone_excluded_with(
    cols: &[Vec<Interval>],
    f: &[Interval],
    tmax: &[f64],
    extra: &[Vec<f64>],
) -> bool {
    if extra
        .iter()
        .any(|y| !cols.is_empty() && certify(cols, f, tmax, y))
    {
        return true;
    }
    if cols.is_empty() {
        // only t = () : excluded when f is proven nonzero
        return f.iter().any(|x| !x.contains(0.0));
    }
    let a = mid_rows(cols);
    let b: Vec<f64> = f.iter().map(|x| x.mid()).collect();
    if a.iter().flatten().chain(&b).any(|x| !x.is_finite()) {
        return false;
    }
    let t = nnls(&a, &b);
    let y: Vec<f64> = (0..b.len())
        .map(|r| b[r] - (0..a.len()).map(|j| a[j][r] * t[j]).sum::<f64>())
        .collect();
    if y.iter().any(|&v| v != 0.0) && certify(cols, f, tmax, &y) {
        return true;
    }
    match box_farkas_vector(cols, f, tmax) {
        Some(y) => certify(cols, f, tmax, &y),
        None => false,
    }
}

/// The Farkas vectors worth trying on a box (floating point, for guidance): the
/// least-squares residual at the midpoint, and [`box_farkas_vector`].
pub fn farkas_vectors(cols: &[Vec<Interval>], f: &[Interval], tmax: &[f64]) -> Vec<Vec<f64>> {
    let mut out = vec![];
    let a = mid_rows(cols);
    let b: Vec<f64> = f.iter().map(|x| x.mid()).collect();
    if cols.is_empty() || a.iter().flatten().chain(&b).any(|x| !x.is_finite()) {
        return out;
    }
    let t = nnls(&a, &b);
    let y: Vec<f64> = (0..b.len())
        .map(|r| b[r] - (0..a.len()).map(|j| a[j][r] * t[j]).sum::<f64>())
        .collect();
    if y.iter().any(|&v| v != 0.0) {
        out.push(y);
    }
    out.extend(box_farkas_vector(cols, f, tmax));
    out
}

/// A Farkas vector optimised for the whole box (floating point, for guidance): the `y`
/// with `|y_k| <= 1` that maximises the bound [`certify`] checks, in the interval model of
/// the box (`sup(y . w) = y . mid(w) + |y| . rad(w)` for interval `w`),
///
/// `y . mid(F) - |y| . rad(F) - sum_i T_i max(0, y . mid(w_i) + |y| . rad(w_i))`
///
/// (a hard constraint `sup(y . w_i) <= 0` where `T_i` is infinite). A linear program in
/// `y = y+ - y-`, `u_i >= max(0, sup(y . w_i))`. Where the least-squares residual at the
/// midpoint leaves a column with `y . w_i` at 0 and a wide enclosure (large `T_i`), this
/// one keeps a margin. `None` when the optimum is not positive (or the data not finite).
pub fn box_farkas_vector(cols: &[Vec<Interval>], f: &[Interval], tmax: &[f64]) -> Option<Vec<f64>> {
    let n = f.len();
    let mr = |x: &Interval| -> Option<(f64, f64)> {
        let (m, r) = (x.mid(), x.rad());
        // a slightly wider radius, so that rounding leaves the margin on the safe side
        (m.is_finite() && r.is_finite()).then_some((m, r * (1.0 + 1e-9) + 1e-300))
    };
    let fm: Vec<(f64, f64)> = f.iter().map(mr).collect::<Option<_>>()?;
    let wm: Vec<Vec<(f64, f64)>> = cols
        .iter()
        .map(|c| c.iter().map(mr).collect::<Option<Vec<_>>>())
        .collect::<Option<_>>()?;
    // variables: y+ (n), y- (n), then u_i for every column with a finite T_i
    let fin: Vec<usize> = (0..cols.len()).filter(|&i| tmax[i].is_finite()).collect();
    let nv = 2 * n + fin.len();
    let mut obj = vec![0.0; nv];
    for k in 0..n {
        obj[k] = fm[k].0 - fm[k].1;
        obj[n + k] = -fm[k].0 - fm[k].1;
    }
    for (j, &i) in fin.iter().enumerate() {
        obj[2 * n + j] = -tmax[i];
    }
    let mut rows = vec![];
    let mut rhs = vec![];
    for (i, w) in wm.iter().enumerate() {
        // sup(y . w_i) <= y+ . (m + r) + y- . (r - m) <= u_i (or 0)
        let mut r = vec![0.0; nv];
        for k in 0..n {
            r[k] = w[k].0 + w[k].1;
            r[n + k] = w[k].1 - w[k].0;
        }
        if let Some(j) = fin.iter().position(|&x| x == i) {
            r[2 * n + j] = -1.0;
        }
        rows.push(r);
        rhs.push(0.0);
    }
    for k in 0..n {
        let mut r = vec![0.0; nv];
        r[k] = 1.0;
        r[n + k] = 1.0;
        rows.push(r);
        rhs.push(1.0);
    }
    let (x, val) = simplex_max(&obj, &rows, &rhs)?;
    if !(val > 0.0) {
        return None;
    }
    Some((0..n).map(|k| x[k] - x[n + k]).collect())
}

/// `max c . x` subject to `A x <= b`, `x >= 0`, with `b >= 0` (the origin feasible): the
/// dense tableau simplex with Bland's rule (no cycling), at most `50 (rows + cols)`
/// pivots. Floating point, for guidance; `None` if unbounded or out of pivots.
fn simplex_max(c: &[f64], a: &[Vec<f64>], b: &[f64]) -> Option<(Vec<f64>, f64)> {
    let (m, nv) = (a.len(), c.len());
    let w = nv + m + 1;
    // tableau rows: constraints with slacks, then the objective row (reduced costs -c)
    let mut t = vec![0.0; (m + 1) * w];
    for i in 0..m {
        t[i * w..i * w + nv].copy_from_slice(&a[i]);
        t[i * w + nv + i] = 1.0;
        t[i * w + w - 1] = b[i];
    }
    for j in 0..nv {
        t[m * w + j] = -c[j];
    }
    let mut basis: Vec<usize> = (nv..nv + m).collect();
    let eps = 1e-12;
    for _ in 0..50 * (m + nv) {
        let Some(e) = (0..nv + m).find(|&j| t[m * w + j] < -eps) else {
            let mut x = vec![0.0; nv];
            for (i, &bi) in basis.iter().enumerate() {
                if bi < nv {
                    x[bi] = t[i * w + w - 1];
                }
            }
            return Some((x, t[m * w + w - 1]));
        };
        // ratio test, ties by the smallest basic index (Bland)
        let mut leave: Option<(usize, f64)> = None;
        for i in 0..m {
            let aie = t[i * w + e];
            if aie > eps {
                let r = t[i * w + w - 1] / aie;
                let better = match leave {
                    None => true,
                    Some((l, rl)) => r < rl || (r == rl && basis[i] < basis[l]),
                };
                if better {
                    leave = Some((i, r));
                }
            }
        }
        let (l, _) = leave?;
        let p = t[l * w + e];
        for j in 0..w {
            t[l * w + j] /= p;
        }
        for i in 0..=m {
            if i != l {
                let fct = t[i * w + e];
                if fct != 0.0 {
                    for j in 0..w {
                        t[i * w + j] -= fct * t[l * w + j];
                    }
                }
            }
        }
        basis[l] = e;
    }
    None
}

/// The interval check of a Farkas vector `y` (see the module doc).
pub fn certify(cols: &[Vec<Interval>], f: &[Interval], tmax: &[f64], y: &[f64]) -> bool {
    let dot = |v: &[Interval]| -> Interval {
        v.iter().zip(y).fold(pt(0.0), |s, (a, &yy)| s + *a * pt(yy))
    };
    let yw: Vec<Interval> = cols.iter().map(|c| dot(c)).collect();
    certify_dots(dot(f), &yw, tmax)
}

/// The interval check from enclosures of `y . F` and of every `y . w_i` over the box
/// (however they were computed): `inf(y . F) - sum_i T_i max(0, sup(y . w_i)) > 0`.
pub fn certify_dots(yf: Interval, yw: &[Interval], tmax: &[f64]) -> bool {
    let mut lo = yf;
    for (d, &tm) in yw.iter().zip(tmax) {
        let s = d.sup();
        if s > 0.0 {
            if !tm.is_finite() {
                return false;
            }
            // t_i (y.w_i) <= T_i sup(y.w_i)
            lo -= pt(tm) * pt(s);
        }
    }
    lo.inf() > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interval::iv;

    #[test]
    fn nnls_solves_a_feasible_cone_and_projects_an_infeasible_one() {
        let cols = vec![vec![1.0, 0.0], vec![0.0, 1.0]];
        let x = nnls(&cols, &[2.0, 3.0]);
        assert!((x[0] - 2.0).abs() < 1e-12 && (x[1] - 3.0).abs() < 1e-12);
        let x = nnls(&cols, &[2.0, -3.0]);
        assert!((x[0] - 2.0).abs() < 1e-12 && x[1] == 0.0);
    }

    #[test]
    fn the_box_optimised_vector_keeps_a_margin_where_the_residual_has_none() {
        // one column (1, 0) +- 0.01 with a large tension bound, F = (0, 1): the residual
        // (0, 1) has y . w up to 0.01 on the box, times T = 1000 beats y . F = 1; the LP
        // vector leans away from the column.
        let e = iv(-0.01, 0.01);
        let cols = vec![vec![pt(1.0) + e, e]];
        let f = [pt(0.0), pt(1.0)];
        assert!(!certify(&cols, &f, &[1000.0], &[0.0, 1.0]));
        let y = box_farkas_vector(&cols, &f, &[1000.0]).unwrap();
        assert!(certify(&cols, &f, &[1000.0], &y));
        assert!(certify(&cols, &f, &[f64::INFINITY], &y));
        assert!(cone_excluded(&cols, &f, &[1000.0]));
        // inside the cone (F = (1, 0.005) is t w for some w of the box): no vector.
        assert!(!cone_excluded(&cols, &[pt(1.0), pt(0.005)], &[1000.0]));
    }

    #[test]
    fn exclusion_is_proven_only_outside_the_cone() {
        // columns (1, 0), (1, 1) ± 0.01: the cone is the sector between 0 and 45 degrees.
        let e = iv(-0.01, 0.01);
        let cols = vec![vec![pt(1.0) + e, e], vec![pt(1.0) + e, pt(1.0) + e]];
        // (0, 1) lies outside: proven.
        assert!(cone_excluded(&cols, &[pt(0.0), pt(1.0)], &[10.0, 10.0]));
        // (2, 1) lies inside: never proven.
        assert!(!cone_excluded(&cols, &[pt(2.0), pt(1.0)], &[10.0, 10.0]));
        // (-1, 0) outside, with unbounded tensions.
        assert!(cone_excluded(
            &cols,
            &[pt(-1.0), pt(0.0)],
            &[f64::INFINITY, f64::INFINITY]
        ));
    }
}
