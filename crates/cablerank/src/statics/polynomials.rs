//! The determinants of a cable configuration as exact polynomials of the position
//! (SPEC sections 1-3): at constant orientation every entry of `M_S` is affine in the
//! position `c`, so `det M_S` and each `det M_S^(i)` (column `i` replaced by the gravity
//! wrench) expand, around a centre `c0`, as polynomials in `d = c - c0` with interval
//! coefficients. The expansion uses exact identities only (column subtraction, then the
//! generalised Laplace expansion along rows 1-3), so each coefficient encloses the true one.
//! May depend on: `interval`, `solve`, `robot`, `statics`.

use crate::interval::mat3_vec;
use crate::interval::{cross3, pt, IVec3, Interval};
use crate::robot::Robot;
use crate::solve::poly::mul_acc;
use crate::solve::Poly3;
use crate::statics::{self, combinations, rotated_attachments_matrix, Rotation};

/// Which determinant a distance is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Condition {
    /// The tension of cable `cable` (numbered from 1) reaches its minimum: `det M_S^(i) = 0`
    /// when the minimum is 0 (the paper's model), `tau_i = tau_min` otherwise (SPEC 1).
    Tension { cable: usize },
    /// The tension of cable `cable` reaches its maximum `tau_max` (cables with one only).
    TensionMax { cable: usize },
    /// `det M_S = 0`: singularity.
    Singularity,
}

/// The determinants of a CC as polynomials in `d = c - c0` (constant orientation).
#[derive(Debug, Clone)]
pub struct CcPolynomials {
    pub c0: [f64; 3],
    pub cables: Vec<usize>,
    /// `det M_S(c0 + d)`.
    pub singularity: Poly3,
    /// `det M_S^(i)(c0 + d)`, in the order of `cables`.
    pub tension: Vec<Poly3>,
    /// `c0 + R B_i - A_i` for each cable of `cables` (so that `rho_i = |d + offset_i|`), m.
    pub offsets: Vec<IVec3>,
}

/// Column of `M_S` as six affine polynomials `[a, l_x, l_y, l_z]` in `d`.
type AffineColumn = [[Interval; 4]; 6];

fn affine_column(rb: &IVec3, dc: &IVec3) -> AffineColumn {
    // top: d + dc ; bottom: rb x (d + dc) = rb x d + rb x dc
    let m = cross3(rb, dc);
    let z = pt(0.0);
    let one = pt(1.0);
    [
        [dc[0], one, z, z],
        [dc[1], z, one, z],
        [dc[2], z, z, one],
        [m[0], z, -rb[2], rb[1]],
        [m[1], rb[2], z, -rb[0]],
        [m[2], -rb[1], rb[0], z],
    ]
}

/// `det` of six affine polynomial columns. Exact identities only: one column (the first
/// with a linear part) is subtracted from the others that have one, so that rows 1-3 are
/// constant but in that column; then the generalised Laplace expansion along rows 1-3.
fn det6(mut cols: [AffineColumn; 6]) -> Poly3 {
    let has_lin = |c: &AffineColumn| {
        c.iter()
            .any(|e| e[1..].iter().any(|x| !(x.inf() == 0.0 && x.sup() == 0.0)))
    };
    if let Some(j0) = (0..6).find(|&j| has_lin(&cols[j])) {
        let reference = cols[j0];
        for j in 0..6 {
            if j != j0 && has_lin(&cols[j]) {
                for r in 0..6 {
                    for k in 0..4 {
                        cols[j][r][k] -= reference[r][k];
                    }
                }
            }
        }
    }
    // 2x2 minors of rows (1,2) and of rows (4,5) for every pair of columns (shared by the
    // 20 terms of the expansion), then 3x3 minors by expansion along rows 0 and 3.
    let pairs = combinations(6, 2);
    let pair_index = |x: usize, y: usize| {
        pairs
            .iter()
            .position(|p| p[0] == x && p[1] == y)
            .expect("pair")
    };
    let minor2 = |r0: usize, r1: usize, x: usize, y: usize| {
        let mut q = [pt(0.0); 10];
        mul_acc(&cols[x][r0], 1, &cols[y][r1], 1, true, &mut q);
        mul_acc(&cols[y][r0], 1, &cols[x][r1], 1, false, &mut q);
        q
    };
    let top2: Vec<[Interval; 10]> = pairs.iter().map(|p| minor2(1, 2, p[0], p[1])).collect();
    let bot2: Vec<[Interval; 10]> = pairs.iter().map(|p| minor2(4, 5, p[0], p[1])).collect();
    let minor3 = |row: usize, m2: &Vec<[Interval; 10]>, c: [usize; 3]| {
        // det [rows row..row+2, columns c] = sum_j (-1)^j a[row][c_j] M2(c without c_j)
        let mut out = [pt(0.0); 20];
        mul_acc(
            &cols[c[0]][row],
            1,
            &m2[pair_index(c[1], c[2])],
            2,
            true,
            &mut out,
        );
        mul_acc(
            &cols[c[1]][row],
            1,
            &m2[pair_index(c[0], c[2])],
            2,
            false,
            &mut out,
        );
        mul_acc(
            &cols[c[2]][row],
            1,
            &m2[pair_index(c[0], c[1])],
            2,
            true,
            &mut out,
        );
        out
    };
    let mut total = Poly3::zero(4);
    let out = total.coefficients_mut();
    for jset in combinations(6, 3) {
        let comp: Vec<usize> = (0..6).filter(|j| !jset.contains(j)).collect();
        let t = minor3(0, &top2, [jset[0], jset[1], jset[2]]);
        let b = minor3(3, &bot2, [comp[0], comp[1], comp[2]]);
        // Rows 1-3 are constant but in one column, so the top minor is affine: its
        // coefficients of degree 2 and 3 come out exactly 0 (checked, not assumed).
        assert!(
            t[4..].iter().all(|x| x.inf() == 0.0 && x.sup() == 0.0),
            "top minor of degree > 1: the column subtraction failed"
        );
        // sign (-1)^(rows 1+2+3 + 1-based columns) = (-1)^(sum of 0-based columns + 1)
        let s: usize = jset.iter().sum();
        let top_deg = if t[1..4].iter().all(|x| x.inf() == 0.0 && x.sup() == 0.0) {
            0
        } else {
            1
        };
        mul_acc(&t, top_deg, &b, 3, (s + 1) % 2 == 0, out);
    }
    total
}

/// Expand the determinants of CC `cables` (numbered from 1) around `c0` at orientation
/// `rotation`.
pub fn cc_polynomials(
    robot: &Robot,
    rotation: &Rotation,
    c0: [f64; 3],
    cables: &[usize],
) -> CcPolynomials {
    cc_polynomials_matrix(robot, &rotation.matrix(), c0, cables)
}

/// [`cc_polynomials`] for an enclosure `r` of the rotation matrix: each coefficient encloses
/// the coefficients of every rotation in it (a family of polynomials, SPEC section 7).
pub fn cc_polynomials_matrix(
    robot: &Robot,
    r: &[[Interval; 3]; 3],
    c0: [f64; 3],
    cables: &[usize],
) -> CcPolynomials {
    let rb = rotated_attachments_matrix(robot, r);
    let f = statics::gravity_wrench_matrix(robot, r);
    let c0i = [pt(c0[0]), pt(c0[1]), pt(c0[2])];
    let offsets: Vec<IVec3> = cables
        .iter()
        .map(|&c| {
            let i = c - 1;
            let a = robot.cables()[i].anchor;
            [
                c0i[0] + rb[i][0] - pt(a[0]),
                c0i[1] + rb[i][1] - pt(a[1]),
                c0i[2] + rb[i][2] - pt(a[2]),
            ]
        })
        .collect();
    let cols: Vec<AffineColumn> = cables
        .iter()
        .zip(&offsets)
        .map(|(&c, dc)| affine_column(&rb[c - 1], dc))
        .collect();
    let cols: [AffineColumn; 6] = cols.try_into().expect("six cables");
    let singularity = det6(cols);
    let z = pt(0.0);
    let fcol: AffineColumn = f.map(|x| [x, z, z, z]);
    let tension = (0..6)
        .map(|k| {
            let mut c = cols;
            c[k] = fcol;
            det6(c)
        })
        .collect();
    CcPolynomials {
        c0,
        cables: cables.to_vec(),
        singularity,
        tension,
        offsets,
    }
}

impl CcPolynomials {
    /// The same determinants expanded around `c1` instead of `c0`: each polynomial shifted
    /// by an enclosure of `c1 - c0` ([`Poly3::shift`]), so one exact expansion serves every
    /// pose of a map (SPEC section 1: at constant orientation the determinants are the same
    /// polynomials of the position).
    pub fn shifted(&self, c1: [f64; 3]) -> CcPolynomials {
        let d = [0, 1, 2].map(|k| pt(c1[k]) - pt(self.c0[k]));
        CcPolynomials {
            c0: c1,
            cables: self.cables.clone(),
            singularity: self.singularity.shift(d),
            tension: self.tension.iter().map(|p| p.shift(d)).collect(),
            // c1 + R B_i - A_i = (c0 + R B_i - A_i) + (c1 - c0)
            offsets: self
                .offsets
                .iter()
                .map(|o| [o[0] + d[0], o[1] + d[1], o[2] + d[2]])
                .collect(),
        }
    }
}

/// The first derivatives of the determinants of a CC in the orientation: with the
/// orientations `C(q) R` (Cayley parameters `q`, [`crate::criteria::tilt`]), for `l = 0..3`
/// the polynomials in `d` of `d/dq_l det M_S(c0 + d; C(q) R)` at `q = 0` (`singularity`) and
/// of `d/dq_l det M_S^(i)` (`tension`, in the order of the cables).
#[derive(Debug, Clone)]
pub struct CcRotationDerivatives {
    pub singularity: [Poly3; 3],
    pub tension: Vec<[Poly3; 3]>,
}

/// [`CcRotationDerivatives`] of CC `cables` around `c0` at the orientation `r`. Exact
/// identities only: a column is affine in the rotated attachment `w = R B_j` (top
/// `c - A_j + w`, bottom `w x (c - A_j)`) and the wrench in `R G` (bottom `R G x f`), and
/// `d(C(q) w)/dq_l = 2 e_l x w` at `q = 0`; the determinant is linear in each column, so its
/// derivative is the sum over the columns `j` of `det(column j at w + 2 e_l x w) - det`.
pub fn cc_rotation_derivatives(
    robot: &Robot,
    r: &[[Interval; 3]; 3],
    c0: [f64; 3],
    cables: &[usize],
) -> CcRotationDerivatives {
    let rb = rotated_attachments_matrix(robot, r);
    let f = statics::gravity_wrench_matrix(robot, r);
    let c0i = [pt(c0[0]), pt(c0[1]), pt(c0[2])];
    let column = |w: &IVec3, cable: usize| {
        let a = robot.cables()[cable - 1].anchor;
        let dc: IVec3 = std::array::from_fn(|k| c0i[k] + w[k] - pt(a[k]));
        affine_column(w, &dc)
    };
    let z = pt(0.0);
    let fcol = |f: &[Interval; 6]| -> AffineColumn { f.map(|x| [x, z, z, z]) };
    let cols: Vec<AffineColumn> = cables.iter().map(|&c| column(&rb[c - 1], c)).collect();
    let cols: [AffineColumn; 6] = cols.try_into().expect("six cables");
    let rg = mat3_vec(r, &[0, 1, 2].map(|k| pt(robot.center_of_mass()[k])));
    let two = pt(2.0);
    let moved = |l: usize, w: &IVec3| -> IVec3 {
        let mut e = [z; 3];
        e[l] = two;
        let v = cross3(&e, w);
        std::array::from_fn(|k| w[k] + v[k])
    };
    // d/dq_l of det(cols) with column `replaced` (if any) the wrench: the sum over the
    // columns of the determinant with that column moved, minus the determinant.
    let derivative =
        |l: usize, replaced: Option<usize>, base: &[AffineColumn; 6], p: &Poly3| -> Poly3 {
            let base = *base;
            let mut total = Poly3::zero(0);
            for (j, &c) in cables.iter().enumerate() {
                let mut m = base;
                m[j] = if Some(j) == replaced {
                    let g = moved(l, &rg);
                    let mg = cross3(&g, &[f[0], f[1], f[2]]);
                    fcol(&[f[0], f[1], f[2], mg[0], mg[1], mg[2]])
                } else {
                    column(&moved(l, &rb[c - 1]), c)
                };
                total = total.add(&det6(m).sub(p));
            }
            total
        };
    let derivatives = |replaced: Option<usize>| -> [Poly3; 3] {
        let mut base = cols;
        if let Some(i) = replaced {
            base[i] = fcol(&f);
        }
        let p = det6(base);
        std::array::from_fn(|l| derivative(l, replaced, &base, &p))
    };
    CcRotationDerivatives {
        singularity: derivatives(None),
        tension: (0..6).map(|i| derivatives(Some(i))).collect(),
    }
}
