//! The tensions eliminated: the rank condition of a taut set's equilibrium. For a taut set
//! `S` of `k <= 5` cables, `W_S t = F` has a solution only where gravity's wrench `F` is in
//! the range of `W_S`, i.e. where the `6 x (k+1)` matrix `A = [F | W_S]` has rank at most
//! `k` (every `(k+1) x (k+1)` minor vanishes: equations in the pose alone). The test here
//! proves the opposite on a whole box, whatever the tensions: `A(x)` has full column rank
//! `k + 1` at every pose `x` of the box. With `C` a float left inverse of `A` at the box's
//! midpoint (a preconditioner, nothing concluded from it), `E = I - C A(x)` is enclosed
//! entrywise, each entry `C_i . A_j(x)` by the mean-value form of that scalar (the
//! first-order correlations of a column's six components cancel, as in the Farkas checks);
//! when the spectral radius of `|E|` is proven below 1 (a positive `u` with `|E| u < u`),
//! every `C A(x)` is nonsingular, so no `A(x)` is rank-deficient. This combines the minors
//! best conditioned at the midpoint (through `C`) without writing them out: the symbolic
//! minors' interval gradients over the box were about 30 times wider than their float
//! gradients at the midpoint (docs/performance/fk.md, `fk6`).

use super::*;

/// A float left inverse `(M^T M)^-1 M^T` of the matrix whose columns are `cols` (each of
/// length 6): `k x 6`. A preconditioner only; `None` when `M^T M` is singular in floats.
pub(super) fn left_inverse(cols: &[Vec<f64>]) -> Option<Vec<Vec<f64>>> {
    let k = cols.len();
    let g: Vec<Vec<f64>> = (0..k)
        .map(|a| {
            (0..k)
                .map(|c| cols[a].iter().zip(&cols[c]).map(|(x, y)| x * y).sum())
                .collect()
        })
        .collect();
    let gi = float_inverse(&g)?;
    Some(
        (0..k)
            .map(|j| {
                (0..6)
                    .map(|r| (0..k).map(|l| gi[j][l] * cols[l][r]).sum())
                    .collect()
            })
            .collect(),
    )
}

impl Forms {
    /// Proven: gravity `f` is outside the range of the wrenches `cols` of the kept
    /// candidates `idx` at every pose of the box (`[f | W]` has full column rank there), so
    /// no tensions of any sign balance it. For `|idx| <= 5` only (six wrenches span the
    /// wrench space where they are independent).
    pub fn rank_excludes(&self, idx: &[usize], cols: &[Vec<Interval>], f: &[Interval]) -> bool {
        let n = idx.len() + 1;
        if n > 6 {
            return false;
        }
        let mut mid = vec![f.iter().map(|x| x.mid()).collect::<Vec<f64>>()];
        mid.extend(crate::interval::mid_rows(cols));
        let Some(c) = left_inverse(&mid) else {
            return false;
        };
        // |E|, E_ij = delta_ij - C_i . A_j over the box.
        let mut e = vec![vec![0.0; n]; n];
        for (i, ci) in c.iter().enumerate() {
            for (j, ej) in e[i].iter_mut().enumerate() {
                let d = if j == 0 {
                    f[..3]
                        .iter()
                        .zip(ci)
                        .fold(pt(0.0), |s, (x, &y)| s + *x * pt(y))
                        + self.mv.dot(&ci[3..5], self.nf, &f[3..5])
                        + f[5] * pt(ci[5])
                } else {
                    self.mv.dot(ci, 6 * self.row[idx[j - 1]], &cols[j - 1])
                };
                let v = if i == j { pt(1.0) - d } else { -d };
                if !v.is_common_interval() {
                    return false;
                }
                *ej = v.mag();
            }
        }
        spectral_radius_below_one(&e)
    }
}

/// Proven `rho(E) < 1` for the non-negative matrix `e` (a positive `u` with `E u < u`,
/// checked with interval arithmetic; `u` from a few float power iterations).
fn spectral_radius_below_one(e: &[Vec<f64>]) -> bool {
    let n = e.len();
    let mut u = vec![1.0; n];
    for _ in 0..4 {
        let v: Vec<f64> = e
            .iter()
            .map(|r| r.iter().zip(&u).map(|(a, b)| a * b).sum())
            .collect();
        let top = v.iter().cloned().fold(0.0, f64::max);
        if !(top.is_finite() && top > 0.0) {
            break;
        }
        u = v.iter().map(|x| (x / top).max(1e-3)).collect();
    }
    e.iter().zip(&u).all(|(r, &ui)| {
        let s = r
            .iter()
            .zip(&u)
            .fold(pt(0.0), |s, (&a, &b)| s + pt(a) * pt(b));
        s.sup() < ui
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn left_inverse_inverts_on_the_left() {
        let cols = vec![
            vec![1.0, 0.0, 2.0, 0.0, 1.0, 0.0],
            vec![0.0, 1.0, 0.0, 3.0, 0.0, 1.0],
            vec![1.0, 1.0, 0.0, 0.0, 0.0, 2.0],
        ];
        let c = left_inverse(&cols).unwrap();
        for (i, ci) in c.iter().enumerate() {
            for (j, cj) in cols.iter().enumerate() {
                let d: f64 = ci.iter().zip(cj).map(|(a, b)| a * b).sum();
                assert!((d - if i == j { 1.0 } else { 0.0 }).abs() < 1e-12);
            }
        }
        // parallel columns: M^T M singular
        assert!(left_inverse(&[cols[0].clone(), cols[0].clone()]).is_none());
    }

    #[test]
    fn spectral_radius_test_is_sharp_on_simple_matrices() {
        assert!(spectral_radius_below_one(&[vec![0.5, 0.4], vec![0.4, 0.5]]));
        // rho = 0.9 + 0.05 < 1 though a row sum is 1.35
        assert!(spectral_radius_below_one(&[
            vec![0.9, 0.45],
            vec![0.0, 0.05]
        ]));
        assert!(!spectral_radius_below_one(&[
            vec![0.5, 0.5],
            vec![0.5, 0.5]
        ]));
        assert!(!spectral_radius_below_one(&[
            vec![0.0, 4.0],
            vec![0.3, 0.0]
        ]));
        assert!(spectral_radius_below_one(&[
            vec![0.0; 3],
            vec![0.0; 3],
            vec![0.0; 3]
        ]));
    }
}
