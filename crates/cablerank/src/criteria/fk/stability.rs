//! Stability of an equilibrium (SPEC section 8), proven with intervals.
//!
//! With `U = m g z_G` and the constraints written `h~_i = rho_i^2 - |p_i|^2 >= 0`, the KKT
//! multipliers are `tau~_i = tau_i / (2 rho_i) = t_i / 2` (`h~_i = h_i (2 rho_i - h_i)`, so
//! `grad h~_i = 2 rho_i grad h_i` where `h_i = 0`), and on the tangent space
//! `{v : grad h_i . v = 0}` the Hessians of `U - sum tau_i h_i` and `U - sum tau~_i h~_i`
//! agree (they differ by `sum tau~_i 2 grad h_i grad h_i^T`, which vanishes there). At a
//! critical point of the Lagrangian the reduced Hessian's inertia does not depend on the
//! coordinates, so it is computed in the chart coordinates `(c, v)` of the solution.
//!
//! Over the solution's enclosure: the Hessian `H` and the constraint gradients `J` (rows
//! `grad |p_i|^2`, `i` in `S`) are enclosed with second-order jets; `k` columns of `J` with
//! a proven regular block `J_B` give the tangent basis `Z = [-J_B^-1 J_N ; I]` (interval
//! Gauss), and `Z^T H Z` encloses the reduced Hessian at the true equilibrium. Interval
//! Cholesky proves it positive definite (stable); a float vector with a proven negative
//! quadratic form proves a descent direction (unstable). With 6 taut cables the tangent
//! space is `{0}`: stable when `J` is proven regular (equivalently `W_S`). A tension not
//! proven positive leaves the verdict undecided (the tangent space is then not known).

use super::search::Model;
use super::Stability;
use crate::interval::{mid_rows, pt, IBox, Interval};
use crate::solve::jet2::{negative_direction, proven_positive_definite, Jet2};
use crate::solve::so3::chart_quaternion;

type J6 = Jet2<6>;

/// The verdict and, when undecided, the reason.
pub(super) fn stability(
    model: &Model,
    chart: usize,
    kept: &[usize],
    k: &IBox,
) -> (Stability, Option<String>) {
    for (j, &i) in kept.iter().enumerate() {
        if !(k.0[6 + j].inf() > 0.0) {
            return (
                Stability::Undecided,
                Some(format!(
                    "the tension of cable {} is not proven positive",
                    i + 1
                )),
            );
        }
    }
    let x: Vec<J6> = (0..6).map(|i| J6::var(i, k.0[i])).collect();
    let one = J6::cst(pt(1.0));
    let q = chart_quaternion(chart, [x[3], x[4], x[5]], one);
    let s = q.iter().fold(J6::cst(pt(0.0)), |a, b| a.add(&b.mul(b)));
    let two = pt(2.0);
    let sq = |a: &J6| a.mul(a);
    let [a, b, c, d] = q;
    let m = [
        [
            sq(&a).add(&sq(&b)).sub(&sq(&c)).sub(&sq(&d)),
            b.mul(&c).sub(&a.mul(&d)).scale(two),
            b.mul(&d).add(&a.mul(&c)).scale(two),
        ],
        [
            b.mul(&c).add(&a.mul(&d)).scale(two),
            sq(&a).sub(&sq(&b)).add(&sq(&c)).sub(&sq(&d)),
            c.mul(&d).sub(&a.mul(&b)).scale(two),
        ],
        [
            b.mul(&d).sub(&a.mul(&c)).scale(two),
            c.mul(&d).add(&a.mul(&b)).scale(two),
            sq(&a).sub(&sq(&b)).sub(&sq(&c)).add(&sq(&d)),
        ],
    ];
    let rot = |w: &[f64; 3], row: usize| -> J6 {
        let mut acc = J6::cst(pt(0.0));
        for (j, &wj) in w.iter().enumerate() {
            acc = acc.add(&m[row][j].scale(pt(wj)));
        }
        acc.div(&s)
    };
    // L = w (c_z + (R G)_z) + sum (t_i / 2) |p_i|^2 (constants dropped)
    let mut lag = x[2].add(&rot(&model.com, 2)).scale(model.weight);
    let mut grads = vec![];
    for (j, &i) in kept.iter().enumerate() {
        let mut n2 = J6::cst(pt(0.0));
        for r in 0..3 {
            let pr = x[r]
                .add(&rot(&model.att[i], r))
                .sub(&J6::cst(pt(model.anchors[i][r])));
            n2 = n2.add(&pr.mul(&pr));
        }
        grads.push(n2.g.to_vec());
        lag = lag.add(&n2.scale(k.0[6 + j] / pt(2.0)));
    }
    let nk = kept.len();
    let h: Vec<Vec<Interval>> = lag.h.iter().map(|r| r.to_vec()).collect();
    let Some(z) = tangent_basis(&grads) else {
        return (
            Stability::Undecided,
            Some("the taut cables' constraint gradients are not proven independent".into()),
        );
    };
    if nk == 6 {
        return (Stability::Stable, None);
    }
    // reduced Hessian Z^T H Z
    let nz = 6 - nk;
    let mut hz = vec![vec![pt(0.0); nz]; 6];
    for r in 0..6 {
        for cidx in 0..nz {
            let mut acc = pt(0.0);
            for l in 0..6 {
                acc += h[r][l] * z[l][cidx];
            }
            hz[r][cidx] = acc;
        }
    }
    let mut red = vec![vec![pt(0.0); nz]; nz];
    for r in 0..nz {
        for cidx in 0..nz {
            let mut acc = pt(0.0);
            for l in 0..6 {
                acc += z[l][r] * hz[l][cidx];
            }
            red[r][cidx] = acc;
        }
    }
    if proven_positive_definite(&red) {
        (Stability::Stable, None)
    } else if negative_direction(&red).is_some() {
        (Stability::Unstable, None)
    } else {
        (
            Stability::Undecided,
            Some("the reduced Hessian is neither proven positive definite nor proven to have a negative direction".into()),
        )
    }
}

/// `Z = [-J_B^-1 J_N ; I]` (rows in the original variable order, `6 x (6 - k)`) for the
/// `k x 6` interval matrix `grads`, with the basic columns chosen on the midpoint; `None`
/// when the block is not proven regular. For `k = 6`, an empty basis when `J` is proven
/// regular.
fn tangent_basis(grads: &[Vec<Interval>]) -> Option<Vec<Vec<Interval>>> {
    let k = grads.len();
    // choose k columns by complete pivoting on the midpoint
    let mut a = mid_rows(grads);
    let mut basic = vec![];
    let mut used_rows = vec![false; k];
    for _ in 0..k {
        let mut best = (0.0, 0, 0);
        for (r, row) in a.iter().enumerate() {
            if used_rows[r] {
                continue;
            }
            for (c, &v) in row.iter().enumerate() {
                if !basic.contains(&c) && v.abs() > best.0 {
                    best = (v.abs(), r, c);
                }
            }
        }
        if best.0 == 0.0 {
            return None;
        }
        let (_, pr, pc) = best;
        used_rows[pr] = true;
        basic.push(pc);
        let prow = a[pr].clone();
        for (r, row) in a.iter_mut().enumerate() {
            if r != pr {
                let f = row[pc] / prow[pc];
                for c in 0..6 {
                    row[c] -= f * prow[c];
                }
            }
        }
    }
    let nonbasic: Vec<usize> = (0..6).filter(|c| !basic.contains(c)).collect();
    // interval Gauss: J_B X = J_N, partial pivoting on magnitudes
    let mut m: Vec<Vec<Interval>> = grads
        .iter()
        .map(|r| {
            let mut row: Vec<Interval> = basic.iter().map(|&c| r[c]).collect();
            row.extend(nonbasic.iter().map(|&c| r[c]));
            row
        })
        .collect();
    let w = 6;
    for col in 0..k {
        let p = (col..k).max_by(|&x, &y| m[x][col].mig().total_cmp(&m[y][col].mig()))?;
        m.swap(col, p);
        let piv = m[col][col];
        if piv.contains(0.0) {
            return None;
        }
        for r in (col + 1)..k {
            let f = m[r][col] / piv;
            for c in col..w {
                let v = m[col][c];
                m[r][c] -= f * v;
            }
        }
    }
    let nz = 6 - k;
    let mut x = vec![vec![pt(0.0); nz]; k];
    for rhs in 0..nz {
        for r in (0..k).rev() {
            let mut s = m[r][k + rhs];
            for c in (r + 1)..k {
                s -= m[r][c] * x[c][rhs];
            }
            x[r][rhs] = s / m[r][r];
        }
    }
    let mut z = vec![vec![pt(0.0); nz]; 6];
    for (bi, &c) in basic.iter().enumerate() {
        for rhs in 0..nz {
            z[c][rhs] = -x[bi][rhs];
        }
    }
    for (ni, &c) in nonbasic.iter().enumerate() {
        z[c][ni] = pt(1.0);
    }
    Some(z)
}
