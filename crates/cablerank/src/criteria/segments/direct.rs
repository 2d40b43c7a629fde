//! Signs of the 6x6 determinants computed directly on a box of positions, without the
//! expanded polynomial: interval Gaussian elimination on `M_S` (or `M_S^(i)`), preconditioned
//! near the singular set ([`det_sign`]). Used next to a zero of a determinant, where the
//! polynomial's enclosure contains 0 because of the rounding of its coefficients.
//!
//! What is proven: a returned sign holds for every real matrix in the interval matrix, so for
//! every position in the box.
//! May depend on: `interval`, `robot`, `statics`.

use crate::interval::{cross3, gauss_solve, pt, pt3, IVec3, Interval};
use crate::robot::Robot;
use crate::statics::{gravity_wrench, rotated_attachments, Rotation};

/// Proven sign of `det A` for every real matrix in the interval matrix `a`, or `None`.
///
/// First plain interval Gaussian elimination (the product of the pivots). Where a pivot
/// contains 0 (`A` nearly singular), the preconditioned form of Rump: with `P mid(A) ≈ L U`
/// in floating point, `X_L ≈ L^-1` unit lower triangular and `X_U ≈ U^-1` upper triangular,
/// `B = X_L P A X_U` (enclosed with intervals) is close to the identity, and
/// `det B = det P det A prod_i (X_U)_ii` exactly (`det X_L = 1`), so
/// `sign det A = sign det P * sign det B * prod_i sign (X_U)_ii`; elimination on `B` has no
/// error growth, which proves the sign much closer to the singular set. The floating-point
/// factors only condition the computation.
pub(super) fn det_sign(a: &[[Interval; 6]; 6]) -> Option<i8> {
    if let Ok((_, s)) = gauss_solve(*a, [pt(0.0); 6]) {
        return Some(s);
    }
    const N: usize = 6;
    let mut lu: [[f64; N]; N] = std::array::from_fn(|i| std::array::from_fn(|j| a[i][j].mid()));
    if lu.iter().flatten().any(|x| !x.is_finite()) {
        return None;
    }
    let mut perm: [usize; N] = std::array::from_fn(|i| i);
    let mut sign_p: i8 = 1;
    for k in 0..N {
        let p = (k..N)
            .max_by(|&x, &y| lu[x][k].abs().total_cmp(&lu[y][k].abs()))
            .unwrap_or(k);
        if lu[p][k] == 0.0 {
            return None;
        }
        if p != k {
            lu.swap(p, k);
            perm.swap(p, k);
            sign_p = -sign_p;
        }
        for r in k + 1..N {
            let f = lu[r][k] / lu[k][k];
            lu[r][k] = f;
            for c in k + 1..N {
                lu[r][c] -= f * lu[k][c];
            }
        }
    }
    // X_L: inverse of the unit lower factor (exactly unit lower triangular).
    let mut xl = [[0.0f64; N]; N];
    for j in 0..N {
        xl[j][j] = 1.0;
        for i in j + 1..N {
            let mut s = 0.0;
            for k in j..i {
                s -= lu[i][k] * xl[k][j];
            }
            xl[i][j] = s;
        }
    }
    // X_U: inverse of the upper factor (exactly upper triangular).
    let mut xu = [[0.0f64; N]; N];
    for j in (0..N).rev() {
        xu[j][j] = 1.0 / lu[j][j];
        for i in (0..j).rev() {
            let mut s = 0.0;
            for k in i + 1..=j {
                s -= lu[i][k] * xu[k][j];
            }
            xu[i][j] = s / lu[i][i];
        }
    }
    if xl.iter().chain(xu.iter()).flatten().any(|x| !x.is_finite()) {
        return None;
    }
    let mut sign_u: i8 = 1;
    for i in 0..N {
        if xu[i][i] < 0.0 {
            sign_u = -sign_u;
        } else if xu[i][i] == 0.0 {
            return None;
        }
    }
    // B = X_L (P A) X_U with intervals.
    let pa: [[Interval; N]; N] = std::array::from_fn(|i| a[perm[i]]);
    // The triangular factors: the terms of their zero entries are skipped.
    let la = triangular_product(
        |i, _| i,
        |i, j, k| (xl[i][k] != 0.0).then(|| pt(xl[i][k]) * pa[k][j]),
    );
    let b = triangular_product(
        |_, j| j,
        |i, j, k| (xu[k][j] != 0.0).then(|| la[i][k] * pt(xu[k][j])),
    );
    gauss_solve(b, [pt(0.0); N])
        .ok()
        .map(|(_, s)| s * sign_p * sign_u)
}

/// The matrix of entries `sum_{k <= last(i, j)} term(i, j, k)`, summed in order of `k`
/// (the terms `None` left out).
fn triangular_product(
    last: impl Fn(usize, usize) -> usize,
    term: impl Fn(usize, usize, usize) -> Option<Interval>,
) -> [[Interval; 6]; 6] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            (0..=last(i, j))
                .filter_map(|k| term(i, j, k))
                .fold(pt(0.0), |s, t| s + t)
        })
    })
}

/// What the direct determinants need: per cable `R B_i` and `A_i`, and the gravity wrench.
pub(in crate::criteria) struct DirectGeometry {
    cables: Vec<(IVec3, IVec3)>,
    wrench: [Interval; 6],
}

impl DirectGeometry {
    pub fn new(robot: &Robot, rotation: &Rotation) -> DirectGeometry {
        let rb = rotated_attachments(robot, rotation);
        DirectGeometry {
            cables: robot
                .cables()
                .iter()
                .zip(rb)
                .map(|(c, r)| (r, pt3(c.anchor)))
                .collect(),
            wrench: gravity_wrench(robot, rotation),
        }
    }

    /// Sign of determinant `j` of the CC `cables` (`j < 6`: `det M_S^(j)`, the `j`-th cable's
    /// column replaced by `F`; `j = 6`: `det M_S`) for every position in the box `c` (world
    /// frame), computed directly: interval Gaussian elimination on the 6x6 matrix proves it
    /// regular and gives the sign of its determinant ([`det_sign`]). Tighter than the
    /// expanded polynomial next to a zero, whose coefficients carry the rounding of the
    /// expansion.
    pub fn sign(&self, cables: &[usize], j: usize, c: &[Interval; 3]) -> Option<i8> {
        det_sign(&self.matrix(cables, Some(j).filter(|&j| j < 6), c))
    }

    /// `M_S` on the box `c` of positions (world frame), with the column of the `j`-th cable
    /// replaced by `F` when `j` is given.
    pub(in crate::criteria) fn matrix(
        &self,
        cables: &[usize],
        j: Option<usize>,
        c: &[Interval; 3],
    ) -> [[Interval; 6]; 6] {
        let mut a = [[pt(0.0); 6]; 6];
        for (k, &cable) in cables.iter().enumerate() {
            let col: [Interval; 6] = if Some(k) == j {
                self.wrench
            } else {
                let (rb, anchor) = &self.cables[cable - 1];
                // b_i - a_i = c + R B_i - A_i; the moment row is (R B_i) x (b_i - a_i).
                let dv: IVec3 = std::array::from_fn(|l| c[l] + rb[l] - anchor[l]);
                let m = cross3(rb, &dv);
                [dv[0], dv[1], dv[2], m[0], m[1], m[2]]
            };
            for r in 0..6 {
                a[r][k] = col[r];
            }
        }
        a
    }

    /// The gravity wrench `F`.
    pub(in crate::criteria) fn wrench(&self) -> [Interval; 6] {
        self.wrench
    }

    /// The length `rho = |c + R B_i - A_i|` of cable `cable` (numbered from 1) on the box `c`.
    pub(in crate::criteria) fn length(&self, cable: usize, c: &[Interval; 3]) -> Interval {
        let (rb, anchor) = &self.cables[cable - 1];
        (0..3)
            .fold(pt(0.0), |s, l| s + (c[l] + rb[l] - anchor[l]).sqr())
            .sqrt()
    }
}
