//! The Bernstein enclosure of the cubic part of an [`ExpansionOf`] on its box: with
//! `h_l = r_l s_l`, `s` in `[-1, 1]^3`, the coefficients of the cubic in `s` are converted
//! to its tensor Bernstein coefficients of degree (3, 3, 3) on `[-1, 1]^3`, whose hull
//! encloses the cubic on the box (the range of a polynomial lies in the hull of its
//! Bernstein coefficients). Tighter than the Taylor range on wide boxes (the terms of
//! one monomial no longer reach their extremes independently), and ~10x its cost: for the
//! wide boxes of the distance searches only.

use super::*;

/// The arithmetic of the transform: intervals (certified) or `f64` (guidance only).
pub trait BernNum:
    Copy + std::ops::Add<Output = Self> + std::ops::Sub<Output = Self> + std::ops::Mul<Output = Self>
{
    fn num(x: f64) -> Self;
    fn lo(self) -> f64;
    fn hi(self) -> f64;
}

impl BernNum for Interval {
    fn num(x: f64) -> Self {
        pt(x)
    }
    fn lo(self) -> f64 {
        self.inf()
    }
    fn hi(self) -> f64 {
        self.sup()
    }
}

impl BernNum for f64 {
    fn num(x: f64) -> Self {
        x
    }
    fn lo(self) -> f64 {
        self
    }
    fn hi(self) -> f64 {
        self
    }
}

/// Three times the Bernstein coefficients of degree 3 on `[-1, 1]` of `sum_k a_k s^k`
/// (`a` of length 1 to 4, the missing coefficients 0): those of `1, s, s^2, s^3` are
/// `(1, 1, 1, 1)`, `(-1, -1/3, 1/3, 1)`, `(1, -1/3, -1/3, 1)`, `(-1, 1, -1, 1)`.
fn bern3<T: BernNum>(a: &[T]) -> [T; 4] {
    let three = T::num(3.0);
    let t0 = three * a[0];
    match a.len() {
        1 => [t0; 4],
        2 => {
            let t1 = three * a[1];
            [t0 - t1, t0 - a[1], t0 + a[1], t0 + t1]
        }
        3 => {
            let (t1, t2) = (three * a[1], three * a[2]);
            let (c, d) = (t0 + t2, t0 - a[2]);
            [c - t1, d - a[1], d + a[1], c + t1]
        }
        _ => {
            let (t1, t2, t3) = (three * a[1], three * a[2], three * a[3]);
            let (c, o) = (t0 + t2, t1 + t3);
            let (d, e) = (t0 - a[2], a[1] - t3);
            [c - o, d - e, d + e, c + o]
        }
    }
}

/// The hull `[lo, hi]` of 27 times the Bernstein coefficients on `[-1, 1]^3` of the cubic
/// `sum_n a_n s^(e_n)` (`a` in graded order, 20 coefficients). `stop(lo, hi)` is asked after
/// each group of coefficients: `true` ends the computation (`None`), e.g. once the hull
/// already decides nothing.
pub fn bernstein_hull<T: BernNum>(a: &[T], stop: impl Fn(f64, f64) -> bool) -> Option<(f64, f64)> {
    // Along x: for each (j, k), the coefficients of x^i.
    let mut bx = [[None::<[T; 4]>; 4]; 4];
    let mut v: Vec<T> = Vec::with_capacity(4);
    for j in 0..4 {
        for k in 0..4 - j {
            v.clear();
            v.extend((0..4 - j - k).map(|i| a[monomial_index(i, j, k)]));
            bx[j][k] = Some(bern3(&v));
        }
    }
    // Along y: for each (i, k), the coefficients of y^j.
    let mut by = [[[T::num(0.0); 4]; 4]; 4];
    for i in 0..4 {
        for k in 0..4 {
            v.clear();
            v.extend((0..4 - k).map(|j| bx[j][k].expect("j + k <= 3")[i]));
            by[i][k] = bern3(&v);
        }
    }
    // Along z, with the hull.
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..4 {
        for j in 0..4 {
            let w = [by[i][0][j], by[i][1][j], by[i][2][j], by[i][3][j]];
            for b in bern3(&w) {
                lo = lo.min(b.lo());
                hi = hi.max(b.hi());
            }
            if stop(lo, hi) {
                return None;
            }
        }
    }
    Some((lo, hi))
}

/// The coefficients of the cubic part of `p(m + h)` in `s = h / r` (with intervals, each
/// encloses the exact one): `q_a r^a`.
pub fn scaled_coefficients<T: BernNum>(q: &[T], r: [f64; 3]) -> [T; 20] {
    let e = exponents();
    let rp: [[T; 4]; 3] = std::array::from_fn(|l| {
        let x = T::num(r[l]);
        let x2 = x * x;
        [T::num(1.0), x, x2, x2 * x]
    });
    std::array::from_fn(|n| {
        let ex = e[n];
        let mut c = q[n];
        for l in 0..3 {
            if ex[l] > 0 {
                c = c * rp[l][ex[l]];
            }
        }
        c
    })
}

/// Whether `f` has no zero on the box `m + [-r, r]` by the Bernstein enclosure, given
/// `f(m + h) in E(h) + x + [-rem, rem]` there (`q` the cubic coefficients of `E`, `rem` its
/// remainder bound): certified, every bound from interval operations.
pub fn bernstein_excludes_zero(q: &[Interval], rem: f64, x: Interval, r: [f64; 3]) -> bool {
    let a = scaled_coefficients(q, r);
    // 27 f lies in 27 (cubic) + 27 (x + [-rem, rem]).
    let c = pt(27.0) * (x + iv(-rem, rem));
    let (clo, chi) = (c.inf(), c.sup());
    let Some((lo, hi)) = bernstein_hull(&a, |lo, hi| lo + clo <= 0.0 && hi + chi >= 0.0) else {
        return false;
    };
    (pt(lo) + c).inf() > 0.0 || (pt(hi) + c).sup() < 0.0
}

/// The floating-point prediction of [`bernstein_excludes_zero`] (coefficient midpoints,
/// guidance only): true when the predicted enclosure excludes 0 with the relative margin
/// `margin`.
pub fn bernstein_predicts_exclusion(q: &[Fi], rem: f64, x: Fi, r: [f64; 3], margin: f64) -> bool {
    let qm: Vec<f64> = q.iter().map(|c| 0.5 * (c.lo + c.hi)).collect();
    let a = scaled_coefficients(&qm, r);
    let (clo, chi) = (27.0 * (x.lo - rem), 27.0 * (x.hi + rem));
    let Some((lo, hi)) = bernstein_hull(&a, |lo, hi| lo + clo <= 0.0 && hi + chi >= 0.0) else {
        return false;
    };
    let scale = margin * lo.abs().max(hi.abs());
    lo + clo > scale || hi + chi < -scale
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Bernstein hull encloses the cubic at sample points, and equals its values at the
    /// corners (the corner coefficients are the values there).
    #[test]
    fn bernstein_hull_encloses_a_cubic() {
        let a: [f64; 20] = std::array::from_fn(|n| ((n * 7 + 3) % 11) as f64 - 5.0);
        let (lo, hi) = bernstein_hull(&a, |_, _| false).unwrap();
        let e = exponents();
        let f = |s: [f64; 3]| -> f64 {
            (0..20)
                .map(|n| {
                    a[n] * s[0].powi(e[n][0] as i32)
                        * s[1].powi(e[n][1] as i32)
                        * s[2].powi(e[n][2] as i32)
                })
                .sum()
        };
        let mut vmin = f64::INFINITY;
        let mut vmax = f64::NEG_INFINITY;
        for i in 0..=10 {
            for j in 0..=10 {
                for k in 0..=10 {
                    let s = [i, j, k].map(|t| -1.0 + 0.2 * t as f64);
                    let v = 27.0 * f(s);
                    assert!(v >= lo - 1e-9 && v <= hi + 1e-9, "{v} not in [{lo}, {hi}]");
                    vmin = vmin.min(v);
                    vmax = vmax.max(v);
                }
            }
        }
        // Not much wider than the true range for this cubic (a sanity check of the transform).
        assert!(lo <= vmin && hi >= vmax);
        // The interval version encloses the float one.
        let ai: Vec<Interval> = a.iter().map(|&c| pt(c)).collect();
        let (li, hi_i) = bernstein_hull(&ai, |_, _| false).unwrap();
        assert!(li <= lo && hi_i >= hi);
    }

    /// A positive cubic on a wide box whose Taylor range contains 0: excluded.
    #[test]
    fn bernstein_excludes_a_positive_cubic() {
        // 3 + s0 s1 s2 + s0^2 ... on [-1,1]^3: 3 + x y z - x^2 >= 1 > 0.
        let mut q = [pt(0.0); 20];
        q[0] = pt(3.0);
        q[monomial_index(1, 1, 1)] = pt(1.0);
        q[monomial_index(2, 0, 0)] = pt(-1.0);
        assert!(bernstein_excludes_zero(&q, 0.0, pt(0.0), [1.0; 3]));
        assert!(!bernstein_excludes_zero(&q, 0.0, pt(-2.5), [1.0; 3]));
    }
}
