//! Certified exclusion of a conic combination: over a box of parameters, prove that no
//! `t >= 0` (with `t_i <= T_i`) solves `sum_i t_i w_i(X) = F(X)` for any `X` in the box.
//!
//! Farkas' lemma: `F` is not in the cone of the `w_i` iff some `y` has `y . w_i <= 0` for
//! every `i` and `y . F > 0`. Floating point picks `y`: the residual `y = F - W t*` of the
//! non-negative least-squares solution `t*` at the box's midpoint (Lawson–Hanson; its
//! optimality conditions give `W^T y <= 0` and `y . F = |y|^2`). The conclusion is drawn
//! with intervals only: for every `X` in the box and every `t` in `[0, T]`,
//!
//! `y . (F(X) - sum t_i w_i(X)) >= inf(y . F) - sum_i T_i max(0, sup(y . w_i))`,
//!
//! so a positive right-hand side proves that the equation has no solution in the box
//! (with bounded `T_i`; an unbounded `T_i` is allowed where `sup(y . w_i) <= 0`).
//! May depend on: `interval`.

use crate::interval::{pt, Interval};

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
    let a: Vec<Vec<f64>> = cols
        .iter()
        .map(|c| c.iter().map(|x| x.mid()).collect())
        .collect();
    let b: Vec<f64> = f.iter().map(|x| x.mid()).collect();
    if a.iter().flatten().chain(&b).any(|x| !x.is_finite()) {
        return false;
    }
    let t = nnls(&a, &b);
    let y: Vec<f64> = (0..b.len())
        .map(|r| b[r] - (0..a.len()).map(|j| a[j][r] * t[j]).sum::<f64>())
        .collect();
    if y.iter().all(|&v| v == 0.0) {
        return false;
    }
    certify(cols, f, tmax, &y)
}

/// The interval check of a Farkas vector `y` (see the module doc).
pub fn certify(cols: &[Vec<Interval>], f: &[Interval], tmax: &[f64], y: &[f64]) -> bool {
    let dot = |v: &[Interval]| -> Interval {
        v.iter().zip(y).fold(pt(0.0), |s, (a, &yy)| s + *a * pt(yy))
    };
    let mut lo = dot(f);
    for (c, &tm) in cols.iter().zip(tmax) {
        let s = dot(c).sup();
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
