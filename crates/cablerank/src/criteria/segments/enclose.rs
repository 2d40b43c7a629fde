//! Enclosures of the determinants `f(t) = p(c(t) - c0)` on a parameter box (used by the
//! joint branch and bound of [`segments`](super::segments) and by the surfaces).
//!
//! The Taylor form of the polynomial `p` on the box of positions `c(T) - c0`, intersected
//! with the mean-value form in the parameters; both contain `f(T)`, so their intersection
//! does. Also the derivative enclosures `df/dt_k (T)` (chain rule) that the Newton step and
//! the monotonicity test need.
//! May depend on: `interval`, `solve`, `criteria`.

use crate::criteria::limits_path::BoxForm;
use crate::interval::{pt, Interval};
use crate::solve::LocalForm;

// ---------------------------------------------------------------------------------------
// Enclosures of the determinants along the path.

/// A path or surface on a parameter box `T` (`N` parameters), offset by `-c0`.
pub(in crate::criteria) struct Probe<const N: usize> {
    pub t: [Interval; N],
    /// The box's centre.
    pub tm: [f64; N],
    /// `c(T) - c0`.
    pub c: [Interval; 3],
    /// `dc/dt_k (T)`.
    pub dc: [[Interval; 3]; N],
    /// `c(t_m) - c0`.
    pub cm: [Interval; 3],
    pub defined: bool,
}

/// Enclosures of one determinant on a probe.
#[derive(Debug, Clone, Copy)]
pub(in crate::criteria) struct FEnc<const N: usize> {
    /// `f(T)`.
    pub f: Interval,
    /// `f(t_m)`.
    pub fm: Interval,
    /// `df/dt_k (T)`.
    pub fp: [Interval; N],
}

/// A centre `m` and radius `r` with `m +- r` containing the box `b` (rounded outward).
fn centre_radius(b: &[Interval; 3], m: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|l| {
        (pt(b[l].sup()) - pt(m[l]))
            .sup()
            .max((pt(m[l]) - pt(b[l].inf())).sup())
            .max(0.0)
    })
}

fn mid3(b: &[Interval; 3]) -> [f64; 3] {
    [b[0].mid(), b[1].mid(), b[2].mid()]
}

/// `p` on the box `b` (a Taylor form, or a tension compared with its limit), e.g. a tiny
/// box around one point of the path.
pub(in crate::criteria) fn enclose_on_box<F: BoxForm>(tf: &F, b: &[Interval; 3]) -> Interval {
    let m = mid3(b);
    tf.expand_on(m, centre_radius(b, m)).range()
}

/// The determinant `f(t) = p(c(t) - c0)` on a probe: the Taylor form of `p` on the box of
/// positions, intersected with the mean-value form in the parameters.
pub(in crate::criteria) fn enclose<F: BoxForm, const N: usize>(tf: &F, p: &Probe<N>) -> FEnc<N> {
    let m = mid3(&p.cm);
    let hull: [Interval; 3] = std::array::from_fn(|l| p.c[l].convex_hull(p.cm[l]));
    let e = tf.expand_on(m, centre_radius(&hull, m));
    let g = e.grad_range();
    // f(t_m) = p(m + h) with h in c(t_m) - m: mean value theorem on the segment [m, m + h],
    // which lies in the box.
    let fm = e.value_at_centre()
        + g[0] * (p.cm[0] - pt(m[0]))
        + g[1] * (p.cm[1] - pt(m[1]))
        + g[2] * (p.cm[2] - pt(m[2]));
    // df/dt_k (T) = grad p(c(T) - c0) . c_k(T) (chain rule; one-sided derivatives at vertices).
    let fp: [Interval; N] =
        std::array::from_fn(|k| g[0] * p.dc[k][0] + g[1] * p.dc[k][1] + g[2] * p.dc[k][2]);
    let natural = e.range();
    // Mean-value form: f(t) = f(t_m) + sum_k df/dt_k(xi) (t_k - t_m,k) with xi in T (T convex).
    let mv = (0..N).fold(fm, |acc, k| acc + fp[k] * (p.t[k] - pt(p.tm[k])));
    let f = natural.intersection(mv);
    // Both contain f(T); an empty intersection is impossible, but never conclude from it.
    FEnc {
        f: if f.is_empty() { natural } else { f },
        fm,
        fp,
    }
}
