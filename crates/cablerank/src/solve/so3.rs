//! Rotations without trigonometry: four quaternion charts that cover all of SO(3).
//!
//! A unit quaternion `q = (q_0, q_1, q_2, q_3)` (`q_0` the scalar part) gives the rotation
//! `R(q) = M(q) / |q|^2` with `M` quadratic:
//!
//! ```text
//! M = [[q0²+q1²-q2²-q3², 2(q1q2-q0q3),    2(q1q3+q0q2)],
//!      [2(q1q2+q0q3),    q0²-q1²+q2²-q3², 2(q2q3-q0q1)],
//!      [2(q1q3-q0q2),    2(q2q3+q0q1),    q0²-q1²-q2²+q3²]]
//! ```
//!
//! `M / |q|^2` is homogeneous of degree 0, so it is a rotation for every `q != 0`, and `q`,
//! `-q` and `lambda q` give the same one. **Chart `k`** (`k = 0..3`) fixes `q_k = 1` and takes the
//! other three components, in increasing index order, as the chart coordinates
//! `v = (v_0, v_1, v_2)`. Chart 0 is the Cayley–Gibbs–Rodrigues vector (`v = tan(theta/2) n`);
//! chart `k >= 1` is chart 0 composed with the half-turn about axis `k` (`q = e_k ⊗ q'`).
//!
//! **Coverage.** Every rotation `R` has a unit quaternion `q`. Let `k` be an index with
//! `|q_k| = max_l |q_l|`; then `|q_k| >= 1/2 > 0`, and `q / q_k` has `k`-th component 1 and
//! every other component in `[-1, 1]`. So `R = R(chart k, v)` with `v` in `[-1, 1]^3`: the four
//! boxes `[-1, 1]^3`, one per chart, cover SO(3) with no rotation left out (they overlap on
//! their faces, where two components have the same magnitude). On a chart's box
//! `|q|^2 = 1 + |v|^2` lies in `[1, 4]`: the map is rational with a denominator bounded away
//! from 0, smooth, and a local diffeomorphism (`v -> R` is injective on each chart, since
//! `q` and `q'` give the same rotation only if `q' = ±q`, and `q_k = 1` fixes the sign).
//! May depend on: `interval`, `solve::expr`.

use super::expr::{Builder, Expr};
use crate::interval::{iv, pt, Interval};

/// The quaternion components of chart `k` at `v` (component `k` is 1).
pub fn chart_quaternion<T: Copy>(k: usize, v: [T; 3], one: T) -> [T; 4] {
    let mut q = [one; 4];
    let mut j = 0;
    for (l, x) in q.iter_mut().enumerate() {
        if l != k {
            *x = v[j];
            j += 1;
        }
    }
    q
}

/// The matrix `M(q)` of a quaternion (real), row-major; `R = M / |q|^2`.
pub fn quaternion_matrix_f64(q: [f64; 4]) -> [[f64; 3]; 3] {
    let [a, b, c, d] = q;
    let s = a * a + b * b + c * c + d * d;
    [
        [
            (a * a + b * b - c * c - d * d) / s,
            2.0 * (b * c - a * d) / s,
            2.0 * (b * d + a * c) / s,
        ],
        [
            2.0 * (b * c + a * d) / s,
            (a * a - b * b + c * c - d * d) / s,
            2.0 * (c * d - a * b) / s,
        ],
        [
            2.0 * (b * d - a * c) / s,
            2.0 * (c * d + a * b) / s,
            (a * a - b * b - c * c + d * d) / s,
        ],
    ]
}

/// The rotation matrix of chart `k` at `v` (floating point, to guide and to plot).
pub fn chart_rotation_f64(k: usize, v: [f64; 3]) -> [[f64; 3]; 3] {
    quaternion_matrix_f64(chart_quaternion(k, v, 1.0))
}

/// Enclosure of the rotation matrix of chart `k` over the box `v` (row-major). Each entry
/// is intersected with `[-1, 1]` (entries of a rotation matrix).
pub fn chart_rotation(k: usize, v: [Interval; 3]) -> [[Interval; 3]; 3] {
    let q = chart_quaternion(k, v, pt(1.0));
    let [a, b, c, d] = q;
    let s = a.sqr() + b.sqr() + c.sqr() + d.sqr();
    let two = pt(2.0);
    let m = [
        [
            a.sqr() + b.sqr() - c.sqr() - d.sqr(),
            two * (b * c - a * d),
            two * (b * d + a * c),
        ],
        [
            two * (b * c + a * d),
            a.sqr() - b.sqr() + c.sqr() - d.sqr(),
            two * (c * d - a * b),
        ],
        [
            two * (b * d - a * c),
            two * (c * d + a * b),
            a.sqr() - b.sqr() - c.sqr() + d.sqr(),
        ],
    ];
    let unit = iv(-1.0, 1.0);
    m.map(|row| row.map(|x| (x / s).intersection(unit)))
}

/// `R v` for an interval rotation matrix, each component intersected with `[-|v|, |v|]`.
pub fn rotate(r: &[[Interval; 3]; 3], v: &[Interval; 3]) -> [Interval; 3] {
    let n = (v[0].sqr() + v[1].sqr() + v[2].sqr()).sqrt().sup();
    let bound = iv(-n, n);
    [0, 1, 2].map(|i| (r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2]).intersection(bound))
}

/// Expressions of a rotation in chart `k`: `R(v) w = M(q) w / s` for constant vectors `w`,
/// with `v` the expressions given (usually three variables).
#[derive(Debug, Clone, Copy)]
pub struct ChartExprs {
    /// `M(q)` entries (row-major).
    pub m: [[Expr; 3]; 3],
    /// `s = |q|^2 = 1 + |v|^2`.
    pub s: Expr,
}

impl ChartExprs {
    pub fn new(b: &mut Builder, k: usize, v: [Expr; 3]) -> ChartExprs {
        let one = b.cst(1.0);
        let q = chart_quaternion(k, v, one);
        let sq: Vec<Expr> = q.iter().map(|&x| b.sqr(x)).collect();
        let s = b.sum(&sq);
        let prod = |b: &mut Builder, i: usize, j: usize| -> Expr {
            let p = b.mul(q[i], q[j]);
            b.scale(2.0, p)
        };
        let diag = |b: &mut Builder, plus: usize| -> Expr {
            // q0² + q_plus² - the other two
            let mut pos = b.add(sq[0], sq[plus]);
            for l in 1..4 {
                if l != plus {
                    pos = b.sub(pos, sq[l]);
                }
            }
            pos
        };
        let m00 = diag(b, 1);
        let m11 = diag(b, 2);
        let m22 = diag(b, 3);
        let (p12, p03, p13, p02, p23, p01) = (
            prod(b, 1, 2),
            prod(b, 0, 3),
            prod(b, 1, 3),
            prod(b, 0, 2),
            prod(b, 2, 3),
            prod(b, 0, 1),
        );
        let m01 = b.sub(p12, p03);
        let m02 = b.add(p13, p02);
        let m10 = b.add(p12, p03);
        let m12 = b.sub(p23, p01);
        let m20 = b.sub(p13, p02);
        let m21 = b.add(p23, p01);
        ChartExprs {
            m: [[m00, m01, m02], [m10, m11, m12], [m20, m21, m22]],
            s,
        }
    }

    /// `R w` for a constant vector `w` (interval constants).
    pub fn rotate(&self, b: &mut Builder, w: &[Interval; 3]) -> [Expr; 3] {
        let wc: Vec<Expr> = w.iter().map(|x| b.cst_interval(*x)).collect();
        [0, 1, 2].map(|i| {
            let n = b.dot(&self.m[i], &wc);
            b.div(n, self.s)
        })
    }
}

/// The chart coordinates of a rotation matrix in chart `k` (floating point), from its
/// quaternion; `None` if `q_k` is too small for the chart.
pub fn chart_coordinates_f64(k: usize, r: &[[f64; 3]; 3]) -> Option<[f64; 3]> {
    let q = matrix_quaternion_f64(r);
    if q[k].abs() < 1e-9 {
        return None;
    }
    let mut v = [0.0; 3];
    let mut j = 0;
    for (l, x) in q.iter().enumerate() {
        if l != k {
            v[j] = x / q[k];
            j += 1;
        }
    }
    Some(v)
}

/// A unit quaternion of a rotation matrix (Shepperd's method, floating point).
pub fn matrix_quaternion_f64(r: &[[f64; 3]; 3]) -> [f64; 4] {
    let t = [
        1.0 + r[0][0] + r[1][1] + r[2][2],
        1.0 + r[0][0] - r[1][1] - r[2][2],
        1.0 - r[0][0] + r[1][1] - r[2][2],
        1.0 - r[0][0] - r[1][1] + r[2][2],
    ];
    let k = (0..4).max_by(|&a, &b| t[a].total_cmp(&t[b])).unwrap();
    let s = 0.5 / t[k].max(1e-300).sqrt();
    match k {
        0 => [
            0.25 / s,
            (r[2][1] - r[1][2]) * s,
            (r[0][2] - r[2][0]) * s,
            (r[1][0] - r[0][1]) * s,
        ],
        1 => [
            (r[2][1] - r[1][2]) * s,
            0.25 / s,
            (r[0][1] + r[1][0]) * s,
            (r[0][2] + r[2][0]) * s,
        ],
        2 => [
            (r[0][2] - r[2][0]) * s,
            (r[0][1] + r[1][0]) * s,
            0.25 / s,
            (r[1][2] + r[2][1]) * s,
        ],
        _ => [
            (r[1][0] - r[0][1]) * s,
            (r[0][2] + r[2][0]) * s,
            (r[1][2] + r[2][1]) * s,
            0.25 / s,
        ],
    }
}

/// Enclosure of roll, pitch, yaw (degrees, `R = Rz(yaw) Ry(pitch) Rx(roll)`) of every
/// rotation matrix in `r`: `roll = atan2(r21, r22)`, `pitch = asin(-r20)`,
/// `yaw = atan2(r10, r00)`, with inari's `atan2`/`asin` (outward). Where an atan2 argument
/// pair straddles its branch cut the enclosure is `[-180, 180]`.
pub fn rpy_deg(r: &[[Interval; 3]; 3]) -> [Interval; 3] {
    let deg = pt(180.0) / Interval::PI;
    let roll = r[2][1].atan2(r[2][2]);
    let pitch = (-r[2][0]).intersection(iv(-1.0, 1.0)).asin();
    let yaw = r[1][0].atan2(r[0][0]);
    let full = iv(-180.0, 180.0);
    [roll, pitch, yaw].map(|a| {
        let d = a * deg;
        if d.is_empty() {
            full
        } else {
            d
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn charts_cover_random_rotations_inside_the_unit_box() {
        // For random unit quaternions, the chart of the largest component gives the same
        // matrix with |v| <= 1 componentwise.
        let mut next = super::super::lcg(12345);
        let mut rnd = || ((next() >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0;
        for _ in 0..200 {
            let q = [rnd(), rnd(), rnd(), rnd()];
            let r = quaternion_matrix_f64(q);
            let k = (0..4)
                .max_by(|&a, &b| q[a].abs().total_cmp(&q[b].abs()))
                .unwrap();
            let v = chart_coordinates_f64(k, &r).unwrap();
            assert!(v.iter().all(|x| x.abs() <= 1.0 + 1e-12), "{v:?}");
            let r2 = chart_rotation_f64(k, v);
            let ri = chart_rotation(k, v.map(pt));
            for i in 0..3 {
                for j in 0..3 {
                    assert!((r[i][j] - r2[i][j]).abs() < 1e-12);
                    assert!(
                        ri[i][j].contains(r2[i][j]) || (ri[i][j].mid() - r2[i][j]).abs() < 1e-15
                    );
                }
            }
        }
    }

    #[test]
    fn rpy_encloses_the_angles() {
        let (r, p, y) = (0.3f64, -0.4f64, 2.0f64);
        let (cr, sr, cp, sp, cy, sy) = (r.cos(), r.sin(), p.cos(), p.sin(), y.cos(), y.sin());
        let m = [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ];
        let mi = m.map(|row| row.map(|x| pt(x) + iv(-1e-15, 1e-15)));
        let a = rpy_deg(&mi);
        for (e, x) in a.iter().zip([r, p, y]) {
            assert!(e.contains(x.to_degrees()) && e.wid() < 1e-9, "{e:?} {x}");
        }
    }
}
