//! An upper bound of the tilt-tolerant index `r(theta)` at a pose (SPEC section 7): floating
//! point finds the worst orientation and the nearest zero, intervals prove one sign change
//! there.
//!
//! An upper bound needs only a witness: an orientation `C(q) R0` with `|q| <= tan(theta/2)`
//! and a segment of positions on which a condition's determinant has proven opposite signs
//! at that orientation. So the search is floating point throughout (guidance only): for each
//! condition, from its nearest zeros at the nominal orientation (the rays of criterion 1), a
//! successive linearisation of `min |d|` subject to `p(d; q) = 0`, `|q| <= qmax` over the six
//! unknowns `(d, q)` (`p` the condition built in floating point at `(d, q)`: a determinant
//! of the statics matrix, or `rho_k det M_S^(k) - t det M_S` for a tension limit `t`; its
//! gradient by forward differences). The best point found is then certified
//! as criterion 1 certifies its own guesses ([`ZeroSetDistance::certify_near`]) on the
//! interval polynomials at that orientation: the bound is as tight as floating point finds.
//!
//! May depend on: `interval`, `solve`, `robot`, `statics`, `criteria`.

use super::reach::{condition_fields, CondItem, ZeroSetDistance};
use super::tilt::{angle_up, cayley_matrix, TiltWitness};
use super::tilt_family::Kind;
use crate::interval::pt;
use crate::robot::Robot;
use crate::statics::{cc_polynomials_matrix, CcPolynomials, Pose};

/// The statics matrix of a CC in floating point (guidance only): `M(d, q)` has the columns
/// `(c - A_j + R B_j, R B_j x (c - A_j))` at `c = c0 + d`, `R = C(q) R0`; the wrench is
/// `(f, R G x f)`, `f` the weight.
pub(super) struct FloatStatics {
    c0: [f64; 3],
    anchors: [[f64; 3]; 6],
    /// `R0 B_j`.
    attachments: [[f64; 3]; 6],
    /// `R0 G`.
    com: [f64; 3],
    weight: f64,
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `C(q) w` (Cayley) in floating point.
fn rotate(q: [f64; 3], w: [f64; 3]) -> [f64; 3] {
    let n2 = dot(q, q);
    let qw = dot(q, w);
    let qxw = cross(q, w);
    std::array::from_fn(|k| ((1.0 - n2) * w[k] + 2.0 * q[k] * qw + 2.0 * qxw[k]) / (1.0 + n2))
}

/// Determinant by Gaussian elimination with partial pivoting (floating point).
fn det6(mut m: [[f64; 6]; 6]) -> f64 {
    let mut det = 1.0;
    for k in 0..6 {
        let p = (k..6)
            .max_by(|&a, &b| m[a][k].abs().total_cmp(&m[b][k].abs()))
            .unwrap_or(k);
        if m[p][k] == 0.0 {
            return 0.0;
        }
        if p != k {
            m.swap(p, k);
            det = -det;
        }
        det *= m[k][k];
        for r in k + 1..6 {
            let f = m[r][k] / m[k][k];
            for c in k + 1..6 {
                m[r][c] -= f * m[k][c];
            }
        }
    }
    det
}

impl FloatStatics {
    pub(super) fn new(robot: &Robot, pose: &Pose, cables: &[usize]) -> Self {
        let r0 = pose.rotation.matrix();
        let r0w = |v: [f64; 3]| -> [f64; 3] {
            std::array::from_fn(|i| (0..3).map(|k| r0[i][k].mid() * v[k]).sum())
        };
        let cab = |j: usize| &robot.cables()[cables[j] - 1];
        FloatStatics {
            c0: pose.position,
            anchors: std::array::from_fn(|j| cab(j).anchor),
            attachments: std::array::from_fn(|j| r0w(cab(j).attachment)),
            com: r0w(robot.center_of_mass()),
            weight: robot.mass() * robot.gravity(),
        }
    }

    /// Condition `kind` at `x = (d, q)`: `det M` with column `k` replaced by the wrench (the
    /// tension of the CC's `k`-th cable), `det M` itself, or `rho_k det M^(k) - t det M`.
    pub(super) fn value(&self, kind: Kind, x: &[f64; 6]) -> f64 {
        match kind {
            Kind::Det(k) => self.det(k.unwrap_or(6), x),
            Kind::Limit { k, t } => {
                let q = [x[3], x[4], x[5]];
                let rb = rotate(q, self.attachments[k]);
                let v: [f64; 3] =
                    std::array::from_fn(|l| self.c0[l] + x[l] - self.anchors[k][l] + rb[l]);
                dot(v, v).sqrt() * self.det(k, x) - t * self.det(6, x)
            }
        }
    }

    /// `det M` at `x = (d, q)` with column `cond` replaced by the wrench (none for 6).
    fn det(&self, cond: usize, x: &[f64; 6]) -> f64 {
        let q = [x[3], x[4], x[5]];
        let mut m = [[0.0; 6]; 6];
        for j in 0..6 {
            let col = if j == cond {
                let f = [0.0, 0.0, -self.weight];
                let mg = cross(rotate(q, self.com), f);
                [f[0], f[1], f[2], mg[0], mg[1], mg[2]]
            } else {
                let rb = rotate(q, self.attachments[j]);
                let ca: [f64; 3] = std::array::from_fn(|l| self.c0[l] + x[l] - self.anchors[j][l]);
                let mo = cross(rb, ca);
                [
                    ca[0] + rb[0],
                    ca[1] + rb[1],
                    ca[2] + rb[2],
                    mo[0],
                    mo[1],
                    mo[2],
                ]
            };
            for (row, v) in col.iter().enumerate() {
                m[row][j] = *v;
            }
        }
        det6(m)
    }

    /// The value and its gradient in `(d, q)` (forward differences).
    fn gradient(&self, kind: Kind, x: &[f64; 6]) -> (f64, [f64; 6]) {
        let h = 1e-7;
        let v = self.value(kind, x);
        let g = std::array::from_fn(|l| {
            let mut a = *x;
            a[l] += h;
            (self.value(kind, &a) - v) / h
        });
        (v, g)
    }

    /// From a zero `d0` at the nominal orientation, `min |d|` subject to `p(d; q) = 0` and
    /// `|q| <= qmax` by successive linearisation: on the tangent plane `gd . d + gq . q = s`,
    /// the best `q` makes `|s - gq . q|` smallest and `d` is then the plane's nearest point.
    /// Returns `(d, q)` where it settled, `None` when it did not.
    fn descend(&self, kind: Kind, d0: [f64; 3], qmax: f64) -> Option<([f64; 3], [f64; 3])> {
        let (mut d, mut q) = (d0, [0.0; 3]);
        for _ in 0..100 {
            let x = [d[0], d[1], d[2], q[0], q[1], q[2]];
            let (v, g) = self.gradient(kind, &x);
            let gd = [g[0], g[1], g[2]];
            let gq = [g[3], g[4], g[5]];
            let (gd2, ngq) = (dot(gd, gd), dot(gq, gq).sqrt());
            if !(gd2 > 0.0 && gd2.is_finite() && ngq.is_finite()) {
                return None;
            }
            let s = dot(gd, d) + dot(gq, q) - v;
            let q1 = if ngq == 0.0 {
                q
            } else if ngq * qmax >= s.abs() {
                gq.map(|x| x * s / (ngq * ngq))
            } else {
                gq.map(|x| x * s.signum() * qmax / ngq)
            };
            let t = (s - dot(gq, q1)) / gd2;
            let d1 = gd.map(|x| x * t);
            let step = dot(
                [d1[0] - d[0], d1[1] - d[1], d1[2] - d[2]],
                [d1[0] - d[0], d1[1] - d[1], d1[2] - d[2]],
            )
            .sqrt();
            let dq = [q1[0] - q[0], q1[1] - q[1], q1[2] - q[2]];
            d = d1;
            q = q1;
            if !d.iter().chain(&q).all(|v| v.is_finite()) {
                return None;
            }
            if step <= 1e-11 * (1.0 + dot(d, d).sqrt()) && dot(dq, dq).sqrt() <= 1e-11 * qmax {
                return Some((d, q));
            }
        }
        Some((d, q))
    }
}

/// A certified upper bound of `r(theta)` below `cap` with its witness, for CC `cables` at
/// `pose` (`polys` its polynomials at the nominal orientation,
/// `qmax = tan(theta/2)` rounded up), or `None` when floating point found nothing it could
/// prove.
pub(super) fn float_upper_bound(
    robot: &Robot,
    pose: &Pose,
    cables: &[usize],
    polys: &CcPolynomials,
    qmax: f64,
    cap: f64,
    tol: f64,
) -> Option<(f64, TiltWitness)> {
    let c0 = pose.position;
    let statics = FloatStatics::new(robot, pose, cables);
    // Stay strictly inside the ball, so that the interval norm of q is within qmax.
    let inside = qmax * (1.0 - 1e-9);
    let items = condition_fields(robot, polys);
    let mut found: Vec<(f64, usize, [f64; 3], [f64; 3])> = Vec::new();
    for (cond, it) in items.iter().enumerate() {
        let problem = ZeroSetDistance {
            p: &it.field,
            c0,
            final_width: tol * 0.05,
        };
        for &(_, x) in problem.ray_candidates(cap).iter().take(2) {
            if let Some((d, q)) = statics.descend(Kind::of(it, cables), x, inside) {
                found.push((dot(d, d).sqrt(), cond, d, q));
            }
        }
    }
    found.sort_by(|a, b| a.0.total_cmp(&b.0));
    for &(_, cond, d, q) in &found {
        let qi = q.map(pt);
        if (qi[0].sqr() + qi[1].sqr() + qi[2].sqr()).sqrt().sup() > qmax {
            continue;
        }
        let at_q = cc_polynomials_matrix(
            robot,
            &cayley_matrix(&qi, &pose.rotation.matrix()),
            c0,
            cables,
        );
        let items_q: Vec<CondItem> = condition_fields(robot, &at_q);
        let problem = ZeroSetDistance {
            p: &items_q[cond].field,
            c0,
            final_width: tol * 0.05,
        };
        if let Some((h, w)) = problem.certify_near(d, tol) {
            if h < cap {
                return Some((
                    h,
                    TiltWitness {
                        q,
                        angle: angle_up(q),
                        condition: items_q[cond].condition,
                        witness: w,
                    },
                ));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::Field3;

    fn example() -> Robot {
        let p = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../examples/merlet2015-8cable.toml"
        );
        Robot::load(p).unwrap()
    }

    /// The floating-point statics are the conditions of criterion 1: at a tilted orientation,
    /// the same values as the interval fields there, with and without tension limits
    /// (guidance must aim at the zero sets that the certificate is proven on).
    #[test]
    fn the_float_statics_are_the_polynomials() {
        let plain = example();
        let limited = plain
            .with_tension_limits(Some(0.5), Some(8.0), "min", "max")
            .unwrap();
        let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
        let cables = [3, 4, 5, 6, 7, 8];
        for (robot, n) in [(&plain, 7), (&limited, 13)] {
            let statics = FloatStatics::new(robot, &pose, &cables);
            let q = [0.01, -0.007, 0.004];
            let r = cayley_matrix(&q.map(pt), &pose.rotation.matrix());
            let polys = cc_polynomials_matrix(robot, &r, pose.position, &cables);
            let items = condition_fields(robot, &polys);
            assert_eq!(items.len(), n);
            for d in [[0.0, 0.0, 0.0], [0.3, -0.2, 0.1], [-0.4, 0.5, -0.25]] {
                for (cond, it) in items.iter().enumerate() {
                    let x = [d[0], d[1], d[2], q[0], q[1], q[2]];
                    let fv = statics.value(Kind::of(it, &cables), &x);
                    let pv = it.field.eval_float(d).0;
                    assert!(
                        (fv - pv).abs() <= 1e-9 * pv.abs().max(1.0),
                        "{n} {cond} {d:?}: {fv} {pv}"
                    );
                }
            }
        }
    }

    /// The bound is a proven sign change within the tilt, at or below criterion 1's distance at
    /// the nominal orientation.
    #[test]
    fn the_upper_bound_is_within_the_tilt_and_below_the_nominal_index() {
        let robot = example();
        let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
        let cables = [2, 3, 4, 5, 6, 7];
        let polys = cc_polynomials_matrix(&robot, &pose.rotation.matrix(), pose.position, &cables);
        let qmax = super::super::tilt::half_tan(0.035).sup();
        let (h, w) = float_upper_bound(&robot, &pose, &cables, &polys, qmax, 10.0, 1e-6).unwrap();
        assert!(w.angle <= 0.035, "{}", w.angle);
        // r(0) = 0.7601 m for this CC; a 2-degree tilt brings a zero to 0.5531 m
        assert!(h > 0.5 && h < 0.56, "{h}");
    }
}
