//! Second-order jets over intervals: value, gradient and Hessian of an expression in `N`
//! variables, propagated by the rules of calculus with interval arithmetic (forward-mode
//! automatic differentiation of order 2). Over a box, every component encloses the
//! corresponding derivative at every point of the box. Also: certified definiteness of a
//! symmetric interval matrix (interval Cholesky) and a certified negative direction.
//! May depend on: `interval`.

use crate::interval::{mid_rows, pt, Interval};

/// Value, gradient and Hessian.
#[derive(Debug, Clone, Copy)]
pub struct Jet2<const N: usize> {
    pub v: Interval,
    pub g: [Interval; N],
    pub h: [[Interval; N]; N],
}

impl<const N: usize> Jet2<N> {
    /// A constant.
    pub fn cst(c: Interval) -> Self {
        Jet2 {
            v: c,
            g: [pt(0.0); N],
            h: [[pt(0.0); N]; N],
        }
    }

    /// The variable `x_k` over the interval `x`.
    pub fn var(k: usize, x: Interval) -> Self {
        let mut j = Self::cst(x);
        j.g[k] = pt(1.0);
        j
    }

    pub fn add(&self, o: &Self) -> Self {
        let mut r = *self;
        r.v = self.v + o.v;
        for i in 0..N {
            r.g[i] = self.g[i] + o.g[i];
            for k in 0..N {
                r.h[i][k] = self.h[i][k] + o.h[i][k];
            }
        }
        r
    }

    pub fn sub(&self, o: &Self) -> Self {
        // The same bits as `self + (-1) o`: negation is exact, and `a - b` rounds as `a + (-b)`.
        let mut r = *self;
        r.v = self.v - o.v;
        for i in 0..N {
            r.g[i] = self.g[i] - o.g[i];
            for k in 0..N {
                r.h[i][k] = self.h[i][k] - o.h[i][k];
            }
        }
        r
    }

    pub fn scale(&self, c: Interval) -> Self {
        let mut r = *self;
        r.v = c * self.v;
        for i in 0..N {
            r.g[i] = c * self.g[i];
            for k in 0..N {
                r.h[i][k] = c * self.h[i][k];
            }
        }
        r
    }

    /// `(ab)'' = a'' b + a b'' + a' b'^T + b' a'^T`.
    pub fn mul(&self, o: &Self) -> Self {
        let mut r = *self;
        r.v = self.v * o.v;
        for i in 0..N {
            r.g[i] = self.g[i] * o.v + self.v * o.g[i];
            for k in 0..N {
                r.h[i][k] = self.h[i][k] * o.v
                    + self.v * o.h[i][k]
                    + self.g[i] * o.g[k]
                    + o.g[i] * self.g[k];
            }
        }
        r
    }

    /// The jet with every component negated (exact).
    pub fn neg(&self) -> Self {
        let mut r = *self;
        r.v = -self.v;
        for i in 0..N {
            r.g[i] = -self.g[i];
            for k in 0..N {
                r.h[i][k] = -self.h[i][k];
            }
        }
        r
    }

    /// `self += a b`, or `self -= a b` when `neg`, as [`Self::mul`] and [`Self::add`] would,
    /// with the Hessian's upper triangle computed and mirrored (the Hessian of a smooth function
    /// is symmetric, so each mirrored entry encloses its own true value) and each product
    /// accumulated by inari's fused `mul_add` (one outward rounding per product instead of one
    /// for the product and one for the sum): half the interval operations, other last bits.
    pub fn mul_sym_acc(&mut self, a: &Self, b: &Self, neg: bool) {
        let a = if neg { a.neg() } else { *a };
        self.v = a.v.mul_add(b.v, self.v);
        for i in 0..N {
            self.g[i] = a.v.mul_add(b.g[i], a.g[i].mul_add(b.v, self.g[i]));
            for k in i..N {
                let x = a.h[i][k].mul_add(b.v, self.h[i][k]);
                let x = a.v.mul_add(b.h[i][k], x);
                let x = a.g[i].mul_add(b.g[k], x);
                let x = b.g[i].mul_add(a.g[k], x);
                self.h[i][k] = x;
                self.h[k][i] = x;
            }
        }
    }

    /// `z = sqrt(a)`: `z' = a' / (2 z)`, `z'' = (a'' - 2 z' z'^T) / (2 z)` (from `z^2 = a`).
    /// Where the value's enclosure reaches 0 the derivatives are unbounded (never wrong).
    pub fn sqrt(&self) -> Self {
        let mut r = *self;
        let z = self.v.sqrt();
        let two_z = pt(2.0) * z;
        r.v = z;
        for i in 0..N {
            r.g[i] = self.g[i] / two_z;
        }
        for i in 0..N {
            for k in 0..N {
                r.h[i][k] = (self.h[i][k] - pt(2.0) * r.g[i] * r.g[k]) / two_z;
            }
        }
        r
    }

    /// `z = a / b`: `z' = (a' - z b') / b`, `z'' = (a'' - z b'' - z' b'^T - b' z'^T) / b`.
    pub fn div(&self, o: &Self) -> Self {
        let mut r = *self;
        let z = self.v / o.v;
        r.v = z;
        let mut zg = [pt(0.0); N];
        for i in 0..N {
            zg[i] = (self.g[i] - z * o.g[i]) / o.v;
        }
        for i in 0..N {
            for k in 0..N {
                r.h[i][k] = (self.h[i][k] - z * o.h[i][k] - zg[i] * o.g[k] - o.g[i] * zg[k]) / o.v;
            }
        }
        r.g = zg;
        r
    }
}

/// Proven positive definite: interval Cholesky of the symmetric enclosure `a` succeeds
/// with every pivot's lower end positive. Then every symmetric real matrix in `a` is
/// positive definite (the pivots of the real factorisation lie in the interval pivots).
pub fn proven_positive_definite(a: &[Vec<Interval>]) -> bool {
    let n = a.len();
    let mut l = vec![vec![pt(0.0); n]; n];
    for j in 0..n {
        let mut d = a[j][j];
        for k in 0..j {
            d -= l[j][k].sqr();
        }
        if !(d.inf() > 0.0) {
            return false;
        }
        let s = d.sqrt();
        l[j][j] = s;
        for i in (j + 1)..n {
            let mut x = a[i][j];
            for k in 0..j {
                x -= l[i][k] * l[j][k];
            }
            l[i][j] = x / s;
        }
    }
    true
}

/// A float vector `w` with `w^T A w < 0` proven for every matrix in the enclosure `a`, if
/// one is found (eigenvector of the smallest eigenvalue of the midpoint, by Jacobi
/// rotations; the conclusion is the interval evaluation of `w^T A w`).
pub fn negative_direction(a: &[Vec<Interval>]) -> Option<Vec<f64>> {
    let n = a.len();
    let mut m = mid_rows(a);
    let mut v = vec![vec![0.0; n]; n];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for _sweep in 0..60 {
        let mut off = 0.0;
        for p in 0..n {
            for q in (p + 1)..n {
                off += m[p][q] * m[p][q];
            }
        }
        if off < 1e-30 {
            break;
        }
        for p in 0..n {
            for q in (p + 1)..n {
                if m[p][q].abs() < 1e-300 {
                    continue;
                }
                let theta = (m[q][q] - m[p][p]) / (2.0 * m[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    let (mkp, mkq) = (m[k][p], m[k][q]);
                    m[k][p] = c * mkp - s * mkq;
                    m[k][q] = s * mkp + c * mkq;
                }
                for k in 0..n {
                    let (mpk, mqk) = (m[p][k], m[q][k]);
                    m[p][k] = c * mpk - s * mqk;
                    m[q][k] = s * mpk + c * mqk;
                }
                for row in v.iter_mut() {
                    let (a1, a2) = (row[p], row[q]);
                    row[p] = c * a1 - s * a2;
                    row[q] = s * a1 + c * a2;
                }
            }
        }
    }
    let k = (0..n).min_by(|&x, &y| m[x][x].total_cmp(&m[y][y]))?;
    let w: Vec<f64> = (0..n).map(|i| v[i][k]).collect();
    let mut q = pt(0.0);
    for i in 0..n {
        for j in 0..n {
            q += pt(w[i]) * a[i][j] * pt(w[j]);
        }
    }
    if q.sup() < 0.0 {
        Some(w)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interval::iv;

    #[test]
    fn hessian_of_a_rational_function() {
        // f = x^2 y / (1 + y^2) at (1.5, 0.5)
        let x = Jet2::<2>::var(0, pt(1.5));
        let y = Jet2::<2>::var(1, pt(0.5));
        let one = Jet2::<2>::cst(pt(1.0));
        let f = x.mul(&x).mul(&y).div(&one.add(&y.mul(&y)));
        let (xv, yv) = (1.5f64, 0.5f64);
        let d = 1.0 + yv * yv;
        let fxx = 2.0 * yv / d;
        let fxy = 2.0 * xv * (1.0 - yv * yv) / (d * d);
        let fyy = xv * xv * (2.0 * yv * yv * yv - 6.0 * yv) / (d * d * d);
        assert!(f.h[0][0].contains(fxx) || (f.h[0][0].mid() - fxx).abs() < 1e-14);
        assert!((f.h[0][1].mid() - fxy).abs() < 1e-13);
        assert!(
            (f.h[1][1].mid() - fyy).abs() < 1e-13,
            "{:?} {fyy}",
            f.h[1][1]
        );
    }

    /// The fused accumulation encloses every real product-sum of members of its operands
    /// (sampled inside them), as the unfused one does, and the two overlap.
    #[test]
    fn square_root_of_a_norm() {
        // f = sqrt(x^2 + x y + 2 y^2) at (0.7, -0.4), against the closed forms
        let (xv, yv) = (0.7f64, -0.4f64);
        let x = Jet2::<2>::var(0, pt(xv));
        let y = Jet2::<2>::var(1, pt(yv));
        let f = x
            .mul(&x)
            .add(&x.mul(&y))
            .add(&y.mul(&y).scale(pt(2.0)))
            .sqrt();
        let a = xv * xv + xv * yv + 2.0 * yv * yv;
        let z = a.sqrt();
        let (ax, ay) = (2.0 * xv + yv, xv + 4.0 * yv);
        let (axx, axy, ayy) = (2.0, 1.0, 4.0);
        let g = [ax / (2.0 * z), ay / (2.0 * z)];
        let h = [
            [
                (axx - 2.0 * g[0] * g[0]) / (2.0 * z),
                (axy - 2.0 * g[0] * g[1]) / (2.0 * z),
            ],
            [
                (axy - 2.0 * g[1] * g[0]) / (2.0 * z),
                (ayy - 2.0 * g[1] * g[1]) / (2.0 * z),
            ],
        ];
        let near = |i: Interval, v: f64| i.contains(v) || (i.mid() - v).abs() < 1e-14;
        assert!(near(f.v, z));
        for i in 0..2 {
            assert!(near(f.g[i], g[i]), "{i}");
            for k in 0..2 {
                assert!(near(f.h[i][k], h[i][k]), "{i} {k}");
            }
        }
        // finite differences of the float function agree with the Hessian
        let fl = |x: f64, y: f64| (x * x + x * y + 2.0 * y * y).sqrt();
        let e = 1e-4;
        let fxx = (fl(xv + e, yv) - 2.0 * z + fl(xv - e, yv)) / (e * e);
        assert!((fxx - f.h[0][0].mid()).abs() < 1e-5, "{fxx}");
        // an enclosure that reaches 0 gives unbounded derivatives, never a wrong one
        let w = Jet2::<1>::var(0, iv(-1.0, 1.0));
        let r = w.mul(&w).sqrt();
        assert!(r.g[0].mag().is_infinite() || r.g[0].is_empty());
    }

    #[test]
    fn fused_accumulation_encloses_the_products() {
        let mut seed = 7u64;
        let mut rnd = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let jet = |rnd: &mut dyn FnMut() -> f64| {
            let mut x = || {
                let (c, r) = (3.0 * rnd(), 0.01 + 0.1 * rnd().abs());
                iv(c - r, c + r)
            };
            let mut j = Jet2::<3>::cst(x());
            for i in 0..3 {
                j.g[i] = x();
                for k in i..3 {
                    j.h[i][k] = x();
                    j.h[k][i] = j.h[i][k];
                }
            }
            j
        };
        for case in 0..200 {
            let (a, b, c) = (jet(&mut rnd), jet(&mut rnd), jet(&mut rnd));
            let neg = case % 2 == 1;
            let mut fused = c;
            fused.mul_sym_acc(&a, &b, neg);
            let plain = if neg {
                c.sub(&a.mul(&b))
            } else {
                c.add(&a.mul(&b))
            };
            // A member of an interval, strictly inside it.
            let mut pick = |x: Interval| x.inf() + (0.1 + 0.8 * rnd().abs()) * x.wid();
            let s = if neg { -1.0 } else { 1.0 };
            let (av, bv) = (pick(a.v), pick(b.v));
            let ag: Vec<f64> = a.g.iter().map(|&x| pick(x)).collect();
            let bg: Vec<f64> = b.g.iter().map(|&x| pick(x)).collect();
            let v = pick(c.v) + s * av * bv;
            assert!(fused.v.contains(v) && !fused.v.intersection(plain.v).is_empty());
            for i in 0..3 {
                let g = pick(c.g[i]) + s * (ag[i] * bv + av * bg[i]);
                assert!(fused.g[i].contains(g) && !fused.g[i].intersection(plain.g[i]).is_empty());
                for k in i..3 {
                    let h = pick(c.h[i][k])
                        + s * (pick(a.h[i][k]) * bv
                            + av * pick(b.h[i][k])
                            + ag[i] * bg[k]
                            + bg[i] * ag[k]);
                    assert!(fused.h[i][k].contains(h), "{case} {i} {k}");
                    assert_eq!(fused.h[k][i], fused.h[i][k]);
                    assert!(!fused.h[i][k].intersection(plain.h[i][k]).is_empty());
                }
            }
        }
    }

    #[test]
    fn definiteness_verdicts() {
        let e = iv(-0.01, 0.01);
        let a = vec![
            vec![pt(2.0) + e, pt(1.0) + e],
            vec![pt(1.0) + e, pt(2.0) + e],
        ];
        assert!(proven_positive_definite(&a));
        assert!(negative_direction(&a).is_none());
        let b = vec![
            vec![pt(1.0) + e, pt(2.0) + e],
            vec![pt(2.0) + e, pt(1.0) + e],
        ];
        assert!(!proven_positive_definite(&b));
        assert!(negative_direction(&b).is_some());
    }
}
