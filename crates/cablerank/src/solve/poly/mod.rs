//! Polynomials in three variables with interval coefficients, and their enclosures on boxes.
//!
//! A [`Poly3`] stores the coefficients of `sum c_(i,j,k) x^i y^j z^k` in graded order. Each
//! coefficient is an interval that contains the exact coefficient, so every evaluation below
//! encloses the exact polynomial. The box enclosure ([`TaylorForm`]) is the exact Taylor
//! expansion at the centre `m` of the box, `p(m + h) = sum q_a h^a`, bounded with the ranges
//! of the monomials `h^a` on `[-r, r]`: tight (quadratically convergent) on small boxes.

use crate::interval::{iv, pt, Interval};

mod taylor;
pub use taylor::*;

/// Highest total degree supported.
pub const MAX_DEGREE: usize = 6;

/// Number of monomials of total degree at most `d` in 3 variables.
pub const fn num_monomials(d: usize) -> usize {
    (d + 1) * (d + 2) * (d + 3) / 6
}

/// Index of `x^i y^j z^k` in graded order.
#[inline]
pub fn monomial_index(i: usize, j: usize, k: usize) -> usize {
    let d = i + j + k;
    let s = j + k;
    let off = if d == 0 { 0 } else { num_monomials(d - 1) };
    off + s * (s + 1) / 2 + k
}

/// Exponents of every monomial of degree <= MAX_DEGREE, in graded order.
fn exponents() -> &'static [[usize; 3]] {
    use std::sync::OnceLock;
    static E: OnceLock<Vec<[usize; 3]>> = OnceLock::new();
    E.get_or_init(|| {
        let mut v = vec![[0usize; 3]; num_monomials(MAX_DEGREE)];
        for d in 0..=MAX_DEGREE {
            for s in 0..=d {
                for k in 0..=s {
                    let (i, j) = (d - s, s - k);
                    v[monomial_index(i, j, k)] = [i, j, k];
                }
            }
        }
        v
    })
}

fn binom(n: usize, k: usize) -> f64 {
    let mut r = 1.0;
    for t in 0..k {
        r = r * (n - t) as f64 / (t + 1) as f64;
    }
    r.round()
}

/// A polynomial in `(x, y, z)` with interval coefficients, of total degree at most `deg`.
#[derive(Debug, Clone, PartialEq)]
pub struct Poly3 {
    deg: usize,
    c: Vec<Interval>,
}

impl Poly3 {
    /// The zero polynomial of (structural) degree `deg`.
    pub fn zero(deg: usize) -> Poly3 {
        assert!(deg <= MAX_DEGREE, "degree {deg} > {MAX_DEGREE}");
        Poly3 {
            deg,
            c: vec![pt(0.0); num_monomials(deg)],
        }
    }

    /// A constant.
    pub fn constant(a: Interval) -> Poly3 {
        Poly3 { deg: 0, c: vec![a] }
    }

    /// `a + l . (x, y, z)`.
    pub fn affine(a: Interval, l: [Interval; 3]) -> Poly3 {
        Poly3 {
            deg: 1,
            c: vec![a, l[0], l[1], l[2]],
        }
    }

    /// Structural degree (an upper bound of the true degree).
    pub fn degree(&self) -> usize {
        self.deg
    }

    /// Coefficients in graded order.
    pub fn coefficients(&self) -> &[Interval] {
        &self.c
    }

    /// Mutable coefficients in graded order.
    pub fn coefficients_mut(&mut self) -> &mut [Interval] {
        &mut self.c
    }

    /// Coefficient of `x^i y^j z^k`.
    pub fn coeff(&self, i: usize, j: usize, k: usize) -> Interval {
        let n = monomial_index(i, j, k);
        if n < self.c.len() {
            self.c[n]
        } else {
            pt(0.0)
        }
    }

    /// The highest total degree having a coefficient whose enclosure excludes 0: the
    /// true degree is at least this; the terms above it are enclosed around 0 and kept.
    pub fn proven_degree(&self) -> usize {
        let e = exponents();
        let mut d = 0;
        for (n, a) in self.c.iter().enumerate() {
            if !a.contains(0.0) {
                d = d.max(e[n][0] + e[n][1] + e[n][2]);
            }
        }
        d
    }

    /// Widest magnitude of the coefficients of total degree `d` (how close to zero they are).
    pub fn max_coefficient_of_degree(&self, d: usize) -> f64 {
        if d > self.deg {
            return 0.0;
        }
        let e = exponents();
        (num_monomials(d) - (d + 1) * (d + 2) / 2..num_monomials(d))
            .map(|n| {
                debug_assert_eq!(e[n].iter().sum::<usize>(), d);
                self.c[n].mag()
            })
            .fold(0.0, f64::max)
    }

    pub fn add(&self, o: &Poly3) -> Poly3 {
        let (big, small) = if self.deg >= o.deg {
            (self, o)
        } else {
            (o, self)
        };
        let mut r = big.clone();
        for (n, a) in small.c.iter().enumerate() {
            r.c[n] += *a;
        }
        r
    }

    pub fn sub(&self, o: &Poly3) -> Poly3 {
        self.add(&o.scale(pt(-1.0)))
    }

    pub fn scale(&self, s: Interval) -> Poly3 {
        Poly3 {
            deg: self.deg,
            c: self.c.iter().map(|a| *a * s).collect(),
        }
    }

    pub fn mul(&self, o: &Poly3) -> Poly3 {
        let deg = self.deg + o.deg;
        assert!(deg <= MAX_DEGREE, "product degree {deg} > {MAX_DEGREE}");
        let e = exponents();
        let mut r = Poly3::zero(deg);
        for (n1, a) in self.c.iter().enumerate() {
            if a.inf() == 0.0 && a.sup() == 0.0 {
                continue;
            }
            let e1 = e[n1];
            for (n2, b) in o.c.iter().enumerate() {
                let e2 = e[n2];
                let n = monomial_index(e1[0] + e2[0], e1[1] + e2[1], e1[2] + e2[2]);
                r.c[n] += *a * *b;
            }
        }
        r
    }

    /// The same polynomial in the shifted variable: `q(h) = p(d + h)` for every `d` in the
    /// box `d` (each coefficient `q_a = sum_b c_b binom(b, a) d^(b - a)` enclosed over `d`), of
    /// the same structural degree. Exact algebra with outward rounding: `q` encloses the
    /// expansion of the exact polynomial around every point of `d`.
    pub fn shift(&self, d: [Interval; 3]) -> Poly3 {
        let e = exponents();
        let pw: [Vec<Interval>; 3] = std::array::from_fn(|l| {
            let mut v = vec![pt(1.0); self.deg + 1];
            for k in 1..=self.deg {
                v[k] = if k % 2 == 0 {
                    v[k / 2].sqr()
                } else {
                    v[k - 1] * d[l]
                };
            }
            v
        });
        let mut q = Poly3::zero(self.deg);
        for (nb, c) in self.c.iter().enumerate() {
            if c.inf() == 0.0 && c.sup() == 0.0 {
                continue;
            }
            let b = e[nb];
            for i in 0..=b[0] {
                for j in 0..=b[1] {
                    for l in 0..=b[2] {
                        let f = binom(b[0], i) * binom(b[1], j) * binom(b[2], l);
                        let g = pw[0][b[0] - i] * pw[1][b[1] - j] * pw[2][b[2] - l];
                        let t = if f == 1.0 { *c * g } else { *c * pt(f) * g };
                        q.c[monomial_index(i, j, l)] += t;
                    }
                }
            }
        }
        q
    }

    /// Enclosure of `p` at the box `x` by the natural extension of the monomial sum.
    pub fn eval_box(&self, x: &[Interval; 3]) -> Interval {
        let pw = powers(x, self.deg);
        let e = exponents();
        let mut s = pt(0.0);
        for (n, a) in self.c.iter().enumerate() {
            let ex = e[n];
            // Bit for bit `a x_0^e_0 x_1^e_1 x_2^e_2` multiplied left to right: the products
            // by `x_l^0 = 1` are exact, so they are skipped.
            let mut t = *a;
            for l in 0..3 {
                if ex[l] > 0 {
                    t *= pw[l][ex[l]];
                }
            }
            s += t;
        }
        s
    }

    /// Enclosure of `p` on the box `x` by nested Horner schemes (in `z`, then `y`, then `x`)
    /// with fused multiply-adds: one interval operation per coefficient, about a third of
    /// [`Poly3::eval_box`]'s. An enclosure on any box, as tight as that one on thin boxes
    /// (points, where neither has a dependency problem), and wider on wide ones.
    pub fn eval_horner(&self, x: &[Interval; 3]) -> Interval {
        let d = self.deg;
        let mut sx = pt(0.0);
        for i in (0..=d).rev() {
            let mut sy = pt(0.0);
            for j in (0..=d - i).rev() {
                let mut sz = self.c[monomial_index(i, j, d - i - j)];
                for k in (0..d - i - j).rev() {
                    sz = sz.mul_add(x[2], self.c[monomial_index(i, j, k)]);
                }
                sy = if j == d - i { sz } else { sy.mul_add(x[1], sz) };
            }
            sx = if i == d { sy } else { sx.mul_add(x[0], sy) };
        }
        sx
    }

    /// Enclosure of `p` at a point.
    pub fn eval_point(&self, x: [f64; 3]) -> Interval {
        self.eval_box(&[pt(x[0]), pt(x[1]), pt(x[2])])
    }
}

/// `powers[l][e] = x_l^e` for `e <= deg`, enclosed (even powers via `sqr` are non-negative).
fn powers(x: &[Interval; 3], deg: usize) -> [Vec<Interval>; 3] {
    let one = |xl: Interval| {
        let mut v = Vec::with_capacity(deg + 1);
        v.push(pt(1.0));
        for e in 1..=deg {
            let next = if e == 1 {
                xl // 1 * x_l, exactly
            } else if e % 2 == 0 {
                v[e / 2].sqr()
            } else {
                v[e - 1] * xl
            };
            v.push(next);
        }
        v
    };
    [one(x[0]), one(x[1]), one(x[2])]
}

/// Determinant of a 3x3 matrix of polynomials (expansion along the first row).
pub fn det3(m: &[[Poly3; 3]; 3]) -> Poly3 {
    let minor = |a: &Poly3, b: &Poly3, c: &Poly3, d: &Poly3| a.mul(d).sub(&b.mul(c));
    let t0 = m[0][0].mul(&minor(&m[1][1], &m[1][2], &m[2][1], &m[2][2]));
    let t1 = m[0][1].mul(&minor(&m[1][0], &m[1][2], &m[2][0], &m[2][2]));
    let t2 = m[0][2].mul(&minor(&m[1][0], &m[1][1], &m[2][0], &m[2][1]));
    t0.sub(&t1).add(&t2)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Poly3 {
        // p = 1 + 2x - y z + 3 x^2 y - z^3
        let mut p = Poly3::zero(3);
        p.c[monomial_index(0, 0, 0)] = pt(1.0);
        p.c[monomial_index(1, 0, 0)] = pt(2.0);
        p.c[monomial_index(0, 1, 1)] = pt(-1.0);
        p.c[monomial_index(2, 1, 0)] = pt(3.0);
        p.c[monomial_index(0, 0, 3)] = pt(-1.0);
        p
    }

    fn f(x: [f64; 3]) -> f64 {
        1.0 + 2.0 * x[0] - x[1] * x[2] + 3.0 * x[0] * x[0] * x[1] - x[2].powi(3)
    }

    #[test]
    fn indices_are_a_bijection() {
        let e = exponents();
        for (n, ex) in e.iter().enumerate() {
            assert_eq!(monomial_index(ex[0], ex[1], ex[2]), n);
        }
        assert_eq!(num_monomials(3), 20);
    }

    #[test]
    fn taylor_form_encloses_value_gradient_and_hessian_of_a_cubic() {
        let p = sample();
        let tf = TaylorForm::new(&p);
        let m = [0.3, -0.7, 1.1];
        let r = [0.05, 0.1, 0.02];
        let ex = tf.expand(m, r);
        assert!(ex.value_at_centre().contains(f(m)));
        // analytic: grad = (2 + 6xy, -z + 3x^2, -y - 3z^2); Hessian rows (6y, 6x, 0), (6x, 0, -1), (0, -1, -6z)
        check_enclosures(&ex, m, r, (5, 2.0), [1e-12, 1e-12], |x| {
            let gf = [
                2.0 + 6.0 * x[0] * x[1],
                -x[2] + 3.0 * x[0] * x[0],
                -x[1] - 3.0 * x[2] * x[2],
            ];
            let hf = [
                [6.0 * x[1], 6.0 * x[0], 0.0],
                [6.0 * x[0], 0.0, -1.0],
                [0.0, -1.0, -6.0 * x[2]],
            ];
            (f(x), gf, hf)
        });
    }

    #[test]
    fn shift_encloses_the_expansion_at_the_new_centre() {
        let p = sample();
        let d = [0.3, -0.7, 1.1];
        let q = p.shift([pt(d[0]), pt(d[1]), pt(d[2])]);
        for h in [[0.0, 0.0, 0.0], [0.5, -1.0, 2.0], [-2.0, 0.25, -0.5]] {
            let v = f([d[0] + h[0], d[1] + h[1], d[2] + h[2]]);
            assert!(q.eval_point(h).contains(v), "{h:?}");
        }
        // An interval shift encloses every point shift.
        let wide = p.shift([iv(0.29, 0.31), pt(d[1]), pt(d[2])]);
        assert!(wide
            .eval_point([0.01, 0.0, 0.0])
            .contains(f([0.3, d[1], d[2]])));
    }

    #[test]
    fn products_and_det3() {
        let x = Poly3::affine(pt(0.0), [pt(1.0), pt(0.0), pt(0.0)]);
        let y = Poly3::affine(pt(0.0), [pt(0.0), pt(1.0), pt(0.0)]);
        let one = Poly3::constant(pt(1.0));
        let zero = Poly3::constant(pt(0.0));
        // det [[x,1,0],[0,y,1],[1,0,x]] = x*y*x - 1*(0 - 1) = x^2 y + 1
        let m = [
            [x.clone(), one.clone(), zero.clone()],
            [zero.clone(), y.clone(), one.clone()],
            [one.clone(), zero, x],
        ];
        let d = det3(&m);
        assert!(d.coeff(2, 1, 0).contains(1.0) && d.coeff(0, 0, 0).contains(1.0));
        assert_eq!(d.proven_degree(), 3);
        assert!(d.eval_point([2.0, 3.0, 5.0]).contains(13.0));
    }
}

/// Check that `ex` (expanded about `m` with radii `r`) encloses the value, gradient and
/// Hessian that `exact` gives (to `tol`: gradient, Hessian) at the `n^3` points
/// `m + r (i / d - 1)`, `i` in `0..n` per axis (test).
#[cfg(test)]
fn check_enclosures(
    ex: &Expansion,
    m: [f64; 3],
    r: [f64; 3],
    (n, d): (usize, f64),
    tol: [f64; 2],
    exact: impl Fn([f64; 3]) -> (f64, [f64; 3], [[f64; 3]; 3]),
) {
    let (range, g, h) = (ex.range(), ex.grad_range(), ex.hess_range());
    for i in 0..n * n * n {
        let idx = [i / (n * n), i / n % n, i % n];
        let x: [f64; 3] = std::array::from_fn(|l| m[l] + r[l] * (idx[l] as f64 / d - 1.0));
        let (v, gx, hx) = exact(x);
        assert!(range.contains(v), "{x:?}");
        for l in 0..3 {
            assert!(g[l].inf() <= gx[l] + tol[0] && gx[l] - tol[0] <= g[l].sup());
            for k in 0..3 {
                assert!(
                    h[l][k].inf() <= hx[l][k] + tol[1] && hx[l][k] - tol[1] <= h[l][k].sup(),
                    "{l}{k} {x:?}"
                );
            }
        }
    }
}

/// The quartic of coefficients `coef(n)` in graded order (test input).
#[cfg(test)]
fn quartic(coef: impl Fn(usize) -> f64) -> Poly3 {
    let mut p = Poly3::zero(4);
    for (n, c) in p.c.iter_mut().enumerate() {
        *c = pt(coef(n));
    }
    p
}

/// Direct floating-point evaluation of a polynomial from its monomials (test reference).
#[cfg(test)]
fn direct(p: &Poly3, x: [f64; 3]) -> f64 {
    let e = exponents();
    p.c.iter()
        .enumerate()
        .map(|(n, a)| {
            a.mid()
                * x[0].powi(e[n][0] as i32)
                * x[1].powi(e[n][1] as i32)
                * x[2].powi(e[n][2] as i32)
        })
        .sum()
}

/// Central finite-difference gradient and Hessian of `direct` (test reference).
#[cfg(test)]
fn direct_derivatives(p: &Poly3, x: [f64; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
    let hstep = 1e-4;
    let at = |d: [f64; 3]| direct(p, [x[0] + d[0], x[1] + d[1], x[2] + d[2]]);
    let mut g = [0.0; 3];
    let mut h = [[0.0; 3]; 3];
    for l in 0..3 {
        let mut e = [0.0; 3];
        e[l] = hstep;
        g[l] = (at(e) - at(e.map(|v| -v))) / (2.0 * hstep);
        for k in 0..3 {
            let mut a = [0.0; 3];
            a[l] += hstep;
            a[k] += hstep;
            let mut b = [0.0; 3];
            b[l] += hstep;
            b[k] -= hstep;
            let mut c = [0.0; 3];
            c[l] -= hstep;
            c[k] += hstep;
            let mut d = [0.0; 3];
            d[l] -= hstep;
            d[k] -= hstep;
            h[l][k] = (at(a) - at(b) - at(c) + at(d)) / (4.0 * hstep * hstep);
        }
    }
    (g, h)
}

/// Floating-point copy of a [`Poly3`] (coefficient midpoints), to guide searches. Nothing
/// certified is computed from it.
#[derive(Debug, Clone)]
pub struct FloatPoly {
    c: Vec<f64>,
    deg: usize,
    /// For each monomial n and variable l: index of the monomial divided by x_l (or usize::MAX).
    down: Vec<[usize; 3]>,
}

impl FloatPoly {
    pub fn new(p: &Poly3) -> FloatPoly {
        let e = exponents();
        let down = (0..p.c.len())
            .map(|n| {
                let ex = e[n];
                [0, 1, 2].map(|l| {
                    if ex[l] == 0 {
                        usize::MAX
                    } else {
                        let mut d = ex;
                        d[l] -= 1;
                        monomial_index(d[0], d[1], d[2])
                    }
                })
            })
            .collect();
        FloatPoly {
            c: p.c.iter().map(|x| x.mid()).collect(),
            deg: p.deg,
            down,
        }
    }

    fn monomials(&self, x: [f64; 3]) -> Vec<f64> {
        let e = exponents();
        let mut v = vec![1.0; self.c.len()];
        for n in 1..self.c.len() {
            let l = if e[n][0] > 0 {
                0
            } else if e[n][1] > 0 {
                1
            } else {
                2
            };
            v[n] = v[self.down[n][l]] * x[l];
        }
        v
    }

    pub fn eval(&self, x: [f64; 3]) -> f64 {
        self.monomials(x)
            .iter()
            .zip(&self.c)
            .map(|(a, b)| a * b)
            .sum()
    }

    /// Value, gradient and Hessian at `x`.
    pub fn eval_all(&self, x: [f64; 3]) -> (f64, [f64; 3], [[f64; 3]; 3]) {
        let e = exponents();
        let mv = self.monomials(x);
        let mut v = 0.0;
        let mut g = [0.0; 3];
        let mut h = [[0.0; 3]; 3];
        for n in 0..self.c.len() {
            let c = self.c[n];
            v += c * mv[n];
            for l in 0..3 {
                let d = self.down[n][l];
                if d == usize::MAX {
                    continue;
                }
                let fl = e[n][l] as f64;
                g[l] += c * fl * mv[d];
                for k in l..3 {
                    let dd = self.down[d][k];
                    if dd == usize::MAX {
                        continue;
                    }
                    h[l][k] += c * fl * e[d][k] as f64 * mv[dd];
                }
            }
        }
        for l in 0..3 {
            for k in 0..l {
                h[l][k] = h[k][l];
            }
        }
        (v, g, h)
    }

    /// Coefficients `a_0..a_deg` of `t -> p(t u)`.
    pub fn along_ray(&self, u: [f64; 3]) -> Vec<f64> {
        let e = exponents();
        let mv = self.monomials(u);
        let mut a = vec![0.0; self.deg + 1];
        for n in 0..self.c.len() {
            a[e[n][0] + e[n][1] + e[n][2]] += self.c[n] * mv[n];
        }
        a
    }
}

#[cfg(test)]
mod float_tests {
    use super::*;

    #[test]
    fn float_poly_matches_the_reference_evaluations() {
        let p = quartic(|n| ((n * 13 % 7) as f64 - 3.0) * 0.5);
        let f = FloatPoly::new(&p);
        let x = [0.3, -1.2, 0.7];
        let (v, g, h) = f.eval_all(x);
        assert!((v - direct(&p, x)).abs() < 1e-12);
        let (gr, hr) = direct_derivatives(&p, x);
        for l in 0..3 {
            assert!((g[l] - gr[l]).abs() < 1e-6);
            for k in 0..3 {
                assert!(
                    (h[l][k] - hr[l][k]).abs() < 1e-4,
                    "{l}{k} {} {}",
                    h[l][k],
                    hr[l][k]
                );
            }
        }
        let a = f.along_ray([0.6, 0.0, 0.8]);
        let t = 1.7;
        let direct = direct(&p, [0.6 * t, 0.0, 0.8 * t]);
        assert!((a.iter().rev().fold(0.0, |s, c| s * t + c) - direct).abs() < 1e-10);
    }
}

/// Product of two polynomials given as coefficient slices in graded order, of total degrees
/// `da` and `db`, accumulated into `out` (graded order, length >= num_monomials(da + db)).
/// No allocation; used by the determinant expansions.
pub fn mul_acc(
    a: &[Interval],
    da: usize,
    b: &[Interval],
    db: usize,
    sign_plus: bool,
    out: &mut [Interval],
) {
    let e = exponents();
    let (na, nb) = (num_monomials(da), num_monomials(db));
    for i in 0..na {
        let x = a[i];
        if x.inf() == 0.0 && x.sup() == 0.0 {
            continue;
        }
        let ei = e[i];
        for j in 0..nb {
            let y = b[j];
            if y.inf() == 0.0 && y.sup() == 0.0 {
                continue;
            }
            let ej = e[j];
            let n = monomial_index(ei[0] + ej[0], ei[1] + ej[1], ei[2] + ej[2]);
            out[n] = if sign_plus {
                out[n] + x * y
            } else {
                out[n] - x * y
            };
        }
    }
}

/// A pair `[lo, hi]` of doubles with round-to-nearest operations: the floating-point twin of
/// an interval, to predict what an interval enclosure will be (guidance only: rounding may
/// put its ends on either side of the true range; nothing certified is computed from it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fi {
    pub lo: f64,
    pub hi: f64,
}

impl Fi {
    pub fn point(x: f64) -> Fi {
        Fi { lo: x, hi: x }
    }
    /// `[-r, r]`.
    pub fn sym(r: f64) -> Fi {
        Fi { lo: -r, hi: r }
    }
    /// `s * self` for a double `s`.
    pub fn scale(self, s: f64) -> Fi {
        if s >= 0.0 {
            Fi {
                lo: s * self.lo,
                hi: s * self.hi,
            }
        } else {
            Fi {
                lo: s * self.hi,
                hi: s * self.lo,
            }
        }
    }
    /// `self / o`; `None` when `o` may vanish.
    pub fn checked_div(self, o: Fi) -> Option<Fi> {
        if o.lo > 0.0 || o.hi < 0.0 {
            let (a, b, c, d) = (
                self.lo / o.lo,
                self.lo / o.hi,
                self.hi / o.lo,
                self.hi / o.hi,
            );
            Some(Fi {
                lo: a.min(b).min(c.min(d)),
                hi: a.max(b).max(c.max(d)),
            })
        } else {
            None
        }
    }
    pub fn sqr(self) -> Fi {
        if self.lo >= 0.0 {
            Fi {
                lo: self.lo * self.lo,
                hi: self.hi * self.hi,
            }
        } else if self.hi <= 0.0 {
            Fi {
                lo: self.hi * self.hi,
                hi: self.lo * self.lo,
            }
        } else {
            Fi {
                lo: 0.0,
                hi: (self.lo * self.lo).max(self.hi * self.hi),
            }
        }
    }
    pub fn sqrt(self) -> Fi {
        Fi {
            lo: self.lo.max(0.0).sqrt(),
            hi: self.hi.max(0.0).sqrt(),
        }
    }
    /// The intersection, `None` when empty.
    pub fn intersection(self, o: Fi) -> Option<Fi> {
        let (lo, hi) = (self.lo.max(o.lo), self.hi.min(o.hi));
        (lo <= hi).then_some(Fi { lo, hi })
    }
    /// True when `0` lies inside with a margin of `rel` times the larger end's magnitude on
    /// each side (then the interval twin surely contains 0 too, rounding notwithstanding),
    /// false otherwise (including NaN ends).
    pub fn surely_contains_zero(self, rel: f64) -> bool {
        let mag = self.lo.abs().max(self.hi.abs());
        self.lo < -rel * mag && self.hi > rel * mag
    }
}

impl std::ops::Add for Fi {
    type Output = Fi;
    fn add(self, o: Fi) -> Fi {
        Fi {
            lo: self.lo + o.lo,
            hi: self.hi + o.hi,
        }
    }
}

impl std::ops::Sub for Fi {
    type Output = Fi;
    fn sub(self, o: Fi) -> Fi {
        Fi {
            lo: self.lo - o.hi,
            hi: self.hi - o.lo,
        }
    }
}

impl std::ops::Mul for Fi {
    type Output = Fi;
    fn mul(self, o: Fi) -> Fi {
        // A point factor (the same bits at both ends, as the Taylor form's coefficients and
        // the centre's monomials are) makes two of the four products repeat the other two:
        // the same min and max from two products (bit for bit).
        if self.lo.to_bits() == self.hi.to_bits() {
            let (a, b) = (self.lo * o.lo, self.lo * o.hi);
            return Fi {
                lo: a.min(b),
                hi: a.max(b),
            };
        }
        if o.lo.to_bits() == o.hi.to_bits() {
            let (a, c) = (self.lo * o.lo, self.hi * o.lo);
            return Fi {
                lo: a.min(c),
                hi: a.max(c),
            };
        }
        let (a, b, c, d) = (
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        );
        Fi {
            lo: a.min(b).min(c.min(d)),
            hi: a.max(b).max(c.max(d)),
        }
    }
}
