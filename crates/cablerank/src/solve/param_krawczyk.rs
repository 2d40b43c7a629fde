//! The parametric Krawczyk operator with epsilon-inflation: a box holding, for every
//! parameter `p` of a box `P`, exactly one zero of `h(., p)`.
//!
//! With a centre `y` (any float point), `C` any real matrix (in practice a float inverse of
//! the Jacobian at `y`), `base ⊇ C [h(y, p~) + J_p(y, P)(P - p~)]` (everything that does not
//! depend on the unknowns' box; `J_p` enclosed on the segment `{y} x P`) and
//! `gap(Z) ⊇ I - C J_z(Z, P)` for a box `Z` containing `y`,
//!
//! `K(Z) = y - base + gap(Z)(Z - y)`
//!
//! encloses, for each `p` in `P`, every zero of `h(., p)` in `Z` (mean-value theorem on the
//! segment from `(y, p~)` to `(y, p)`, then from `(y, p)` to `(z, p)`, both inside the boxes
//! where the Jacobians are enclosed), and `K(Z) ⊂ int Z` proves that there is exactly one
//! (Krawczyk's theorem for each fixed `p`; Neumaier 1990, section 5.1). The caller writes
//! `base` and `gap` for its system; this module only runs the inflation and the test.

use crate::interval::{iv, pt, Interval};

/// Epsilon-inflation around `y`: start from `y +- (2 |base| + 1e-14 (1 + |y|))`, and while
/// `K(Z) ⊄ int Z` replace `Z` by the hull of `Z` and `K(Z)` widened by half its width on
/// each side, at most `iters` times. Returns `K(Z) ∩ Z` for the first `Z` that passes (every
/// zero for every parameter lies in it, exactly one per parameter), `None` when none did
/// (or `gap` could not be enclosed, or a bound overflowed).
pub fn inflate<F>(y: &[f64], base: &[Interval], mut gap: F, iters: usize) -> Option<Vec<Interval>>
where
    F: FnMut(&[Interval]) -> Option<Vec<Vec<Interval>>>,
{
    let n = y.len();
    debug_assert_eq!(base.len(), n);
    let mut z: Vec<Interval> = (0..n)
        .map(|i| {
            let r = 2.0 * base[i].mag() + 1e-14 * (1.0 + y[i].abs());
            pt(y[i]) + iv(-r, r)
        })
        .collect();
    for _ in 0..iters {
        let g = gap(&z)?;
        let k: Vec<Interval> = (0..n)
            .map(|i| {
                let mut s = pt(y[i]) - base[i];
                for j in 0..n {
                    s += g[i][j] * (z[j] - pt(y[j]));
                }
                s
            })
            .collect();
        if (0..n).all(|i| k[i].interior(z[i])) {
            return Some((0..n).map(|i| k[i].intersection(z[i])).collect());
        }
        z = (0..n)
            .map(|i| {
                let lo = z[i].inf().min(k[i].inf());
                let hi = z[i].sup().max(k[i].sup());
                let w = hi - lo;
                iv(lo - 0.5 * w, hi + 0.5 * w)
            })
            .collect();
        if z.iter()
            .any(|x| !(x.inf().is_finite() && x.sup().is_finite()))
        {
            return None;
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `z^2 = p` for `p` in `[3.9, 4.1]`: the enclosure holds `sqrt(p)` for every sampled `p`
    /// and is first-order tight.
    #[test]
    fn square_root_over_a_parameter_box() {
        let p = iv(3.9, 4.1);
        let (y, c) = (2.0, 0.25);
        // base = C (h(y, p~) + dh/dp (P - p~)), dh/dp = -1
        let base = [pt(c) * ((pt(y * y) - pt(4.0)) - (p - pt(4.0)))];
        let z = inflate(
            &[y],
            &base,
            |z| Some(vec![vec![pt(1.0) - pt(c) * (pt(2.0) * z[0])]]),
            10,
        )
        .unwrap();
        for k in 0..=100 {
            let q = 3.9 + 0.2 * k as f64 / 100.0;
            assert!(z[0].contains(q.sqrt()), "sqrt({q}) not in {z:?}");
        }
        let w = 4.1f64.sqrt() - 3.9f64.sqrt();
        assert!(z[0].wid() < 1.2 * w, "{z:?} vs {w}");
    }

    /// A 2x2 system `z_1 + z_2 = p_1`, `z_1 z_2 = p_2` around `(1, 2)` with a centre that is
    /// not a zero: the enclosure holds the float solution of every sampled parameter.
    #[test]
    fn two_unknowns_off_centre() {
        let (p1, p2) = (iv(2.99, 3.01), iv(1.99, 2.01));
        let y = [1.001, 1.998];
        let jac = |z: &[Interval]| [[pt(1.0), pt(1.0)], [z[1], z[0]]];
        let j0 = jac(&[pt(y[0]), pt(y[1])]);
        let m = crate::interval::mid_rows(&j0);
        let c = crate::interval::float_inverse(&m).unwrap();
        // h(y, p) = (y1 + y2 - p1, y1 y2 - p2): centre residual and dh/dp = -I
        let h = [pt(y[0]) + pt(y[1]) - p1, pt(y[0]) * pt(y[1]) - p2];
        let base: Vec<Interval> = (0..2)
            .map(|i| pt(c[i][0]) * h[0] + pt(c[i][1]) * h[1])
            .collect();
        let z = inflate(
            &y,
            &base,
            |z| {
                let j = jac(z);
                Some(
                    (0..2)
                        .map(|i| {
                            (0..2)
                                .map(|k| {
                                    let d = if i == k { pt(1.0) } else { pt(0.0) };
                                    d - (pt(c[i][0]) * j[0][k] + pt(c[i][1]) * j[1][k])
                                })
                                .collect()
                        })
                        .collect(),
                )
            },
            10,
        )
        .unwrap();
        for a in 0..=10 {
            for b in 0..=10 {
                let s = 2.99 + 0.002 * a as f64;
                let q = 1.99 + 0.002 * b as f64;
                // the root near 1: (s - sqrt(s^2 - 4q)) / 2
                let z1 = 0.5 * (s - (s * s - 4.0 * q).sqrt());
                let z2 = s - z1;
                assert!(z[0].contains(z1) && z[1].contains(z2), "{z1} {z2} {z:?}");
            }
        }
    }
}
