//! Small dense interval linear algebra.
//!
//! [`gauss_solve`] is interval Gaussian elimination with partial pivoting chosen on the
//! midpoints. It encloses, for every real matrix `A` and right-hand side `b` in the
//! intervals, the solution of `A x = b` obtained by the same sequence of row operations;
//! when every pivot interval excludes 0, every real matrix in `A` is regular (its
//! determinant is the product of the pivots, up to the permutation sign) and the returned
//! vector encloses every solution.

use super::Interval;

/// Why [`gauss_solve`] gave up.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GaussFailure {
    /// A pivot interval contains 0: regularity is not proven (the matrix may be singular
    /// or just too wide).
    PivotContainsZero { step: usize },
}

/// The pivot row of step `k`: the row `r >= k` with the largest magnitude of `a[r][k]` (a
/// heuristic; any choice keeps the enclosure valid).
fn pivot_row<const N: usize>(a: &[[Interval; N]; N], k: usize) -> usize {
    let mut p = k;
    let mut best = -1.0;
    for r in k..N {
        let m = a[r][k].mag();
        if m > best {
            best = m;
            p = r;
        }
    }
    p
}

/// Solve `A x = b` for an `N x N` interval matrix (row-major). Returns the enclosure of
/// `x` and the proven sign of `det A`.
pub fn gauss_solve<const N: usize>(
    mut a: [[Interval; N]; N],
    mut b: [Interval; N],
) -> Result<([Interval; N], i8), GaussFailure> {
    let mut sign: i8 = 1;
    for k in 0..N {
        let p = pivot_row(&a, k);
        if p != k {
            a.swap(p, k);
            b.swap(p, k);
            sign = -sign;
        }
        let piv = a[k][k];
        // Proof of regularity: the exact pivot lies in `piv`, which excludes 0.
        match super::sign(piv) {
            Some(s) => sign *= s,
            None => return Err(GaussFailure::PivotContainsZero { step: k }),
        }
        for r in (k + 1)..N {
            let f = a[r][k] / piv;
            for c in (k + 1)..N {
                a[r][c] -= f * a[k][c];
            }
            b[r] -= f * b[k];
        }
    }
    let mut x = [Interval::EMPTY; N];
    for k in (0..N).rev() {
        let mut s = b[k];
        for c in (k + 1)..N {
            s -= a[k][c] * x[c];
        }
        x[k] = s / a[k][k];
    }
    Ok((x, sign))
}

/// Preconditioned solve of `A x = b` for tight enclosures of ill-conditioned systems.
///
/// With `C` a floating-point approximate inverse of `mid A` and `x0` a floating-point
/// solution, the error `e = x - x0` satisfies `(C A) e = C (b - A x0)` exactly; `C A` is
/// close to the identity, so interval Gaussian elimination on it has no growth, and
/// `x0 + e` encloses every solution. Success (no pivot containing 0) proves `C A`, hence
/// `A`, regular. `C` and `x0` only condition the computation.
pub fn preconditioned_solve<const N: usize>(
    a: &[[Interval; N]; N],
    b: &[Interval; N],
) -> Result<[Interval; N], GaussFailure> {
    Ok(Preconditioned::new(a)?.solve(b))
}

/// [`preconditioned_solve`] with one matrix and several right-hand sides: the preconditioner
/// `C`, the product `C A` and its elimination (pivots and multipliers) are computed once, and
/// [`Preconditioned::solve`] performs on each right-hand side the operations
/// [`preconditioned_solve`] performs, in the same order (the same enclosures).
pub struct Preconditioned<'a, const N: usize> {
    a: &'a [[Interval; N]; N],
    c: Vec<Vec<f64>>,
    /// `C A` after elimination (its upper triangle is used).
    u: [[Interval; N]; N],
    /// The row swapped with row `k` at step `k`.
    swap: [usize; N],
    /// The multipliers `f[r][k]` of the elimination, `r > k`.
    f: [[Interval; N]; N],
}

impl<'a, const N: usize> Preconditioned<'a, N> {
    /// Precondition and eliminate; fails as [`gauss_solve`] on `C A` does (a pivot
    /// containing 0), or when `mid A` is singular in floating point.
    pub fn new(a: &'a [[Interval; N]; N]) -> Result<Self, GaussFailure> {
        let c = float_inverse(&mid_rows(a)).ok_or(GaussFailure::PivotContainsZero { step: 0 })?;
        let mut u = [[Interval::EMPTY; N]; N];
        for i in 0..N {
            for j in 0..N {
                let mut s = super::pt(0.0);
                for l in 0..N {
                    s += super::pt(c[i][l]) * a[l][j];
                }
                u[i][j] = s;
            }
        }
        // The elimination of `gauss_solve`, recording its row operations.
        let mut swap = [0; N];
        let mut f = [[Interval::EMPTY; N]; N];
        for k in 0..N {
            let p = pivot_row(&u, k);
            swap[k] = p;
            if p != k {
                u.swap(p, k);
            }
            let piv = u[k][k];
            if super::sign(piv).is_none() {
                return Err(GaussFailure::PivotContainsZero { step: k });
            }
            for r in (k + 1)..N {
                let fr = u[r][k] / piv;
                for col in (k + 1)..N {
                    u[r][col] -= fr * u[k][col];
                }
                f[r][k] = fr;
            }
        }
        Ok(Preconditioned { a, c, u, swap, f })
    }

    /// The enclosure of `A^{-1} b` (every solution for every real matrix in `A`).
    pub fn solve(&self, b: &[Interval; N]) -> [Interval; N] {
        let (a, c) = (self.a, &self.c);
        let bm: Vec<f64> = b.iter().map(|x| x.mid()).collect();
        let mut x0 = [0.0; N];
        for i in 0..N {
            x0[i] = (0..N).map(|j| c[i][j] * bm[j]).sum();
        }
        let mut r = [Interval::EMPTY; N];
        for i in 0..N {
            let mut s = b[i];
            for j in 0..N {
                s -= a[i][j] * super::pt(x0[j]);
            }
            r[i] = s;
        }
        let mut e = [Interval::EMPTY; N];
        for i in 0..N {
            let mut s = super::pt(0.0);
            for l in 0..N {
                s += super::pt(c[i][l]) * r[l];
            }
            e[i] = s;
        }
        for k in 0..N {
            if self.swap[k] != k {
                e.swap(self.swap[k], k);
            }
            for rr in (k + 1)..N {
                e[rr] -= self.f[rr][k] * e[k];
            }
        }
        let mut x = [Interval::EMPTY; N];
        for k in (0..N).rev() {
            let mut s = e[k];
            for col in (k + 1)..N {
                s -= self.u[k][col] * x[col];
            }
            x[k] = s / self.u[k][k];
        }
        std::array::from_fn(|i| super::pt(x0[i]) + x[i])
    }
}

/// The midpoints of a matrix given by rows (or columns), in floating point: a guide.
pub fn mid_rows<R: AsRef<[Interval]>>(m: &[R]) -> Vec<Vec<f64>> {
    m.iter()
        .map(|r| r.as_ref().iter().map(|x| x.mid()).collect())
        .collect()
}

/// Approximate inverse of a floating-point matrix (Gauss-Jordan, partial pivoting).
/// Used only as a preconditioner: nothing is concluded from it. `None` if singular in
/// floating point.
pub fn float_inverse(m: &[Vec<f64>]) -> Option<Vec<Vec<f64>>> {
    let n = m.len();
    let mut a: Vec<Vec<f64>> = m.to_vec();
    let mut inv: Vec<Vec<f64>> = (0..n)
        .map(|i| (0..n).map(|j| if i == j { 1.0 } else { 0.0 }).collect())
        .collect();
    for k in 0..n {
        let mut p = k;
        for r in k..n {
            if a[r][k].abs() > a[p][k].abs() {
                p = r;
            }
        }
        if a[p][k] == 0.0 || !a[p][k].is_finite() {
            return None;
        }
        a.swap(p, k);
        inv.swap(p, k);
        let d = a[k][k];
        for c in 0..n {
            a[k][c] /= d;
            inv[k][c] /= d;
        }
        for r in 0..n {
            if r != k {
                let f = a[r][k];
                if f != 0.0 {
                    for c in 0..n {
                        a[r][c] -= f * a[k][c];
                        inv[r][c] -= f * inv[k][c];
                    }
                }
            }
        }
    }
    Some(inv)
}

#[cfg(test)]
mod tests {
    use super::super::{iv, pt};
    use super::*;

    /// One elimination, several right-hand sides: each solve encloses the solutions of
    /// point systems sampled in the interval matrix and right-hand side.
    #[test]
    fn preconditioned_solves_share_one_elimination() {
        let w = 1e-6;
        let base = [
            [4.0, 1.0, 0.5, 0.0],
            [1.0, 3.0, 0.0, 0.2],
            [0.0, 2.0, 5.0, 1.0],
            [0.3, 0.0, 1.0, 2.0],
        ];
        let a: [[Interval; 4]; 4] =
            std::array::from_fn(|i| std::array::from_fn(|j| iv(base[i][j] - w, base[i][j] + w)));
        let s = Preconditioned::new(&a).unwrap();
        for (k, rhs) in [[1.0, 2.0, 3.0, 4.0], [-1.0, 0.5, 0.0, 7.0]]
            .iter()
            .enumerate()
        {
            let b: [Interval; 4] = std::array::from_fn(|i| iv(rhs[i] - w, rhs[i] + w));
            let x = s.solve(&b);
            assert_eq!(x, preconditioned_solve(&a, &b).unwrap());
            for t in 0..20 {
                let z = |i: usize, j: usize| ((i * 7 + j * 3 + t + k) % 5) as f64 / 2.0 - 1.0;
                let am: Vec<Vec<f64>> = (0..4)
                    .map(|i| (0..4).map(|j| base[i][j] + w * z(i, j)).collect())
                    .collect();
                let inv = float_inverse(&am).unwrap();
                for i in 0..4 {
                    let xi: f64 = (0..4).map(|j| inv[i][j] * (rhs[j] + w * z(j, 4))).sum();
                    assert!(
                        x[i].inf() - 1e-12 <= xi && xi <= x[i].sup() + 1e-12,
                        "{xi} {:?}",
                        x[i]
                    );
                }
            }
        }
    }

    #[test]
    fn solves_and_encloses() {
        let a = [
            [pt(2.0), pt(1.0), pt(0.0)],
            [pt(1.0), pt(3.0), pt(1.0)],
            [pt(0.0), pt(1.0), pt(4.0)],
        ];
        let b = [pt(1.0), pt(2.0), pt(3.0)];
        let (x, s) = gauss_solve(a, b).unwrap();
        // exact solution: det = 2*(12-1) - 1*(4-0) = 18
        assert_eq!(s, 1);
        let exact = [1.0 / 3.0, 1.0 / 3.0, 2.0 / 3.0];
        for i in 0..3 {
            assert!(x[i].contains(exact[i]), "{:?}", x[i]);
            assert!(x[i].wid() < 1e-14);
        }
    }

    #[test]
    fn singular_is_not_claimed_regular() {
        let a = [[pt(1.0), pt(2.0)], [pt(2.0), pt(4.0)]];
        assert!(gauss_solve(a, [pt(1.0), pt(1.0)]).is_err());
        let wide = [[iv(-1.0, 1.0), pt(0.0)], [pt(0.0), pt(1.0)]];
        assert!(gauss_solve(wide, [pt(1.0), pt(1.0)]).is_err());
    }

    #[test]
    fn preconditioning_tightens_an_ill_conditioned_solve() {
        // Hilbert matrix of order 6 (condition ~1.5e7); exact solution of H x = H 1 is 1.
        let mut h = [[pt(0.0); 6]; 6];
        for i in 0..6 {
            for j in 0..6 {
                h[i][j] = pt(1.0) / pt((i + j + 1) as f64);
            }
        }
        let mut b = [pt(0.0); 6];
        for i in 0..6 {
            b[i] = (0..6).fold(pt(0.0), |s, j| s + h[i][j]);
        }
        let (plain, _) = gauss_solve(h, b).unwrap();
        let pre = preconditioned_solve(&h, &b).unwrap();
        for i in 0..6 {
            assert!(pre[i].contains(1.0) && plain[i].contains(1.0));
            assert!(pre[i].wid() <= plain[i].wid());
        }
    }

    #[test]
    fn float_inverse_inverts() {
        let m = vec![vec![4.0, 7.0], vec![2.0, 6.0]];
        let inv = float_inverse(&m).unwrap();
        assert!((inv[0][0] - 0.6).abs() < 1e-15 && (inv[1][0] + 0.2).abs() < 1e-15);
    }
}
