//! Certified upper bounds of the distance from a carrier point `c(p)` to a zero set: a
//! proven sign change of the condition on a short segment, both ends proven (with intervals)
//! within the bound of the enclosure of `c(p)`; the segment lies in the ball of that radius
//! around `c(p)`, which is convex, so the zero set meets the ball.
//! May depend on: `interval`, `solve`, `criteria`.

use super::problem::{dotf, norm, Carrier, ParamWitness, ZeroDistance};
use crate::interval::{pt, sign, IVec3};
use crate::solve::Field3;

impl<'a, C: Carrier<N>, const N: usize> ZeroDistance<'a, C, N> {
    /// Try to prove a sign change of `p` on a short segment through `d` along `dir`; the
    /// certified upper bound is the largest distance from an end to `c(q)`.
    pub(super) fn sign_change_witness(
        &self,
        q: [f64; N],
        d: [f64; 3],
        dir: [f64; 3],
        scale: f64,
    ) -> Option<(f64, ParamWitness<N>)> {
        let n = norm(dir);
        if !(n > 0.0 && n.is_finite() && self.in_range(&q)) {
            return None;
        }
        let u = dir.map(|x| x / n);
        let et = self.e(&q.map(pt));
        let mut eps = scale;
        for _ in 0..24 {
            let a: [f64; 3] = std::array::from_fn(|l| self.c0[l] + d[l] - eps * u[l]);
            let b: [f64; 3] = std::array::from_fn(|l| self.c0[l] + d[l] + eps * u[l]);
            let da: IVec3 = std::array::from_fn(|l| pt(a[l]) - pt(self.c0[l]));
            let db: IVec3 = std::array::from_fn(|l| pt(b[l]) - pt(self.c0[l]));
            // Proof: p has proven opposite signs at the ends, so it vanishes on the segment
            // [a, b]; both ends are within `hi` of c(q) (enclosed by et + c0), so the whole
            // segment is (a ball is convex).
            if let (Some(sa), Some(sb)) = (sign(self.f.eval_box(&da)), sign(self.f.eval_box(&db))) {
                if sa != sb {
                    let dist = |x: &IVec3| {
                        let v: IVec3 = std::array::from_fn(|l| x[l] - et[l]);
                        (v[0].sqr() + v[1].sqr() + v[2].sqr()).sqrt().sup()
                    };
                    let hi = dist(&da).max(dist(&db));
                    return Some((hi, ParamWitness { p: q, ends: [a, b] }));
                }
            }
            eps *= 4.0;
        }
        None
    }

    /// Certify a floating-point guess `(q, d)`: one Newton step onto `p = 0` along the
    /// gradient, then a sign change across it.
    pub(super) fn certify_guess(
        &self,
        q: [f64; N],
        d: [f64; 3],
        scale: f64,
    ) -> Option<(f64, ParamWitness<N>)> {
        let (v, g, _) = self.f.eval_float(d);
        let gg = dotf(g, g);
        if !(gg > 0.0) || !gg.is_finite() {
            return None;
        }
        let d1: [f64; 3] = std::array::from_fn(|l| d[l] - v * g[l] / gg);
        let s = scale.max(1e-14 * (1.0 + norm(d1)));
        self.sign_change_witness(q, d1, g, s)
            .or_else(|| self.sign_change_witness(q, d, g, s))
    }
}
