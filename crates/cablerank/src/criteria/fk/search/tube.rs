//! The part of a pose box where several cables are at their lengths together, as a tube:
//! the preconditioned mean-value forms of their length equalities solved for as many
//! pivot coordinates as there are cables, in terms of the other (free) coordinates. A
//! function's mean-value form over the tube then depends on the free coordinates only (to
//! first order), which is much tighter than its form over the tube's bounding box when the
//! tube runs across the box.

use super::forms::{add_scaled, MeanValue};
use super::*;

/// `dx_p = c_p + sum_f d_pf dx_f - sum_l e_pl dx_l` (`p`, `l` pivots, `f` free): what the
/// equalities say of the offsets from the forms' midpoint at any of their common zeros in
/// the box, with `dx` the offsets' ranges, contracted by it.
pub(super) struct Tube {
    piv: Vec<usize>,
    free: Vec<usize>,
    c: Vec<Interval>,
    d: Vec<Vec<Interval>>,
    /// `sum_l e_ql dx_l` per pivot `q` (over the contracted `dx`).
    ed: Vec<Interval>,
    pub dx: Vec<Interval>,
}

/// The tube of the common zeros of the expressions `rows` of `mv` in the sub-box `b` of the
/// forms' box; `None` when it is proven empty (no common zero in `b`). With `G` the
/// matrix of the forms' gradients at the mean-value points (each row in its interval
/// gradient) and `P` a float inverse of the midpoint matrix's pivot columns, every common
/// zero has `P e(m) + P G dx = 0` exactly, which is the form above with `P G` in `P J`.
pub(super) fn tube(mv: &MeanValue, rows: &[usize], b: &IBox) -> Option<Option<Tube>> {
    let n = mv.mid.len();
    let mut dx: Vec<Interval> = (0..n).map(|k| b.0[k] - pt(mv.mid[k])).collect();
    let k = rows.len();
    if k == 0 || k > n {
        return Some(None);
    }
    // pivots by complete pivoting on the midpoint matrix scaled by the widths (guidance)
    let mut s: Vec<Vec<f64>> = rows
        .iter()
        .map(|&r| (0..n).map(|j| mv.jac[r][j].mid() * dx[j].wid()).collect())
        .collect();
    let mut piv = vec![];
    let mut used_rows = vec![false; k];
    for _ in 0..k {
        let mut best = (0.0, 0, 0);
        for (i, row) in s.iter().enumerate() {
            if used_rows[i] {
                continue;
            }
            for (j, &v) in row.iter().enumerate() {
                if !piv.contains(&j) && v.abs() > best.0 {
                    best = (v.abs(), i, j);
                }
            }
        }
        let (v, i, j) = best;
        if !(v > 0.0 && v.is_finite()) {
            return Some(None);
        }
        used_rows[i] = true;
        piv.push(j);
        let pr = s[i].clone();
        for (r, row) in s.iter_mut().enumerate() {
            if !used_rows[r] {
                let f = row[j] / pr[j];
                for (x, y) in row.iter_mut().zip(&pr) {
                    *x -= f * y;
                }
            }
        }
    }
    let a: Vec<Vec<f64>> = rows
        .iter()
        .map(|&r| piv.iter().map(|&j| mv.jac[r][j].mid()).collect())
        .collect();
    let Some(p) = float_inverse(&a) else {
        return Some(None);
    };
    if p.iter().flatten().any(|x| !x.is_finite()) {
        return Some(None);
    }
    let free: Vec<usize> = (0..n).filter(|j| !piv.contains(j)).collect();
    // P e(m) and P J
    let pj = |q: usize, j: usize| {
        rows.iter()
            .enumerate()
            .fold(pt(0.0), |acc, (i, &r)| acc + pt(p[q][i]) * mv.jac[r][j])
    };
    let c: Vec<Interval> = (0..k)
        .map(|q| {
            -rows
                .iter()
                .enumerate()
                .fold(pt(0.0), |acc, (i, &r)| acc + pt(p[q][i]) * mv.at_mid[r])
        })
        .collect();
    let d: Vec<Vec<Interval>> = (0..k)
        .map(|q| free.iter().map(|&f| -pj(q, f)).collect())
        .collect();
    let e: Vec<Vec<Interval>> = (0..k)
        .map(|q| {
            (0..k)
                .map(|l| {
                    let x = pj(q, piv[l]);
                    if l == q {
                        x - pt(1.0)
                    } else {
                        x
                    }
                })
                .collect()
        })
        .collect();
    if c.iter()
        .chain(d.iter().flatten())
        .chain(e.iter().flatten())
        .any(|x| !x.is_common_interval())
    {
        return Some(None);
    }
    // Gauss-Seidel on the pivots: (1 + e_qq) dx_q = c_q + sum_f d_qf dx_f - sum_{l != q} e_ql dx_l
    for _ in 0..2 {
        for q in 0..k {
            let mut rhs = c[q];
            for (fi, &f) in free.iter().enumerate() {
                rhs += d[q][fi] * dx[f];
            }
            for l in 0..k {
                if l != q {
                    rhs -= e[q][l] * dx[piv[l]];
                }
            }
            let den = pt(1.0) + e[q][q];
            if !(den.inf() > 0.0) {
                continue;
            }
            let x = (rhs / den).intersection(dx[piv[q]]);
            if x.is_empty() {
                return None;
            }
            dx[piv[q]] = x;
        }
    }
    let ed = (0..k)
        .map(|q| {
            piv.iter()
                .enumerate()
                .fold(pt(0.0), |r, (l, &pl)| r + e[q][l] * dx[pl])
        })
        .collect();
    Some(Some(Tube {
        ed,
        piv,
        free,
        c,
        d,
        dx,
    }))
}

impl Tube {
    /// Enclosure over the tube's zeros of `sum_j y_j e_{r0 + j}` (expressions of `mv`):
    /// `h(m) + g . dx` with the pivots' offsets replaced by the tube's form, intersected
    /// with the sum of the natural enclosures `nat`.
    pub fn dot(&self, mv: &MeanValue, y: &[f64], r0: usize, nat: &[Interval]) -> Interval {
        let n = mv.mid.len();
        let mut at = pt(0.0);
        let mut natural = pt(0.0);
        for (j, &yy) in y.iter().enumerate() {
            at = add_scaled(at, yy, mv.at_mid[r0 + j]);
            natural = add_scaled(natural, yy, nat[j]);
        }
        let g: Vec<Interval> = (0..n)
            .map(|k| {
                y.iter()
                    .enumerate()
                    .fold(pt(0.0), |s, (j, &yy)| add_scaled(s, yy, mv.jac[r0 + j][k]))
            })
            .collect();
        let mut v = at;
        for (q, &pq) in self.piv.iter().enumerate() {
            v += g[pq] * self.c[q];
            v -= g[pq] * self.ed[q];
        }
        for (fi, &f) in self.free.iter().enumerate() {
            let coef = self
                .piv
                .iter()
                .enumerate()
                .fold(g[f], |s, (q, &pq)| s + g[pq] * self.d[q][fi]);
            v += coef * self.dx[f];
        }
        let both = v.intersection(natural);
        if both.is_empty() || !v.is_common_interval() {
            natural
        } else {
            both
        }
    }
}
