//! Intervals, interval vectors, boxes and small interval matrices over [`inari`].
//!
//! Every operation here is an enclosure: inari rounds each bound outward (IEEE 1788), so
//! the result of a computation on intervals contains the exact result for every choice of
//! real numbers in the inputs. Nothing here knows about robots. May depend on: inari.

mod boxes;
mod linalg;

pub use boxes::IBox;
pub use inari::Interval;
pub use linalg::{
    float_inverse, gauss_solve, mid_rows, preconditioned_solve, GaussFailure, Preconditioned,
};

/// A 3-vector of intervals.
pub type IVec3 = [Interval; 3];

/// The degenerate interval `[x, x]`. `x` must be finite (checked in debug builds; the
/// core validates every input before it gets here).
#[inline]
pub fn pt(x: f64) -> Interval {
    debug_assert!(x.is_finite(), "pt({x})");
    Interval::try_from((x, x)).unwrap_or(Interval::ENTIRE)
}

/// The interval `[lo, hi]`; `ENTIRE` if the bounds are not ordered (never narrower than
/// asked, so never wrong).
#[inline]
pub fn iv(lo: f64, hi: f64) -> Interval {
    Interval::try_from((lo, hi)).unwrap_or(Interval::ENTIRE)
}

/// `[x - r, x + r]` with outward rounding.
#[inline]
pub fn ball(x: f64, r: f64) -> Interval {
    pt(x) + iv(-r, r)
}

/// Point vector as intervals.
#[inline]
pub fn pt3(v: [f64; 3]) -> IVec3 {
    [pt(v[0]), pt(v[1]), pt(v[2])]
}

#[inline]
pub fn add3(a: &IVec3, b: &IVec3) -> IVec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

#[inline]
pub fn sub3(a: &IVec3, b: &IVec3) -> IVec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline]
pub fn scale3(s: Interval, a: &IVec3) -> IVec3 {
    [s * a[0], s * a[1], s * a[2]]
}

/// Cross product `a x b`.
#[inline]
pub fn cross3(a: &IVec3, b: &IVec3) -> IVec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Dot product.
#[inline]
pub fn dot3(a: &IVec3, b: &IVec3) -> Interval {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Euclidean norm, `sqrt(x^2+y^2+z^2)` with `sqr` (so a straddling interval gives `[0, ..]`).
#[inline]
pub fn norm3(a: &IVec3) -> Interval {
    (a[0].sqr() + a[1].sqr() + a[2].sqr()).sqrt()
}

/// Matrix (row-major, 3x3) times vector.
#[inline]
pub fn mat3_vec(m: &[[Interval; 3]; 3], v: &IVec3) -> IVec3 {
    [
        m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
        m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
        m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
    ]
}

/// Sign of an interval when it is proven: `Some(1)` if `inf > 0`, `Some(-1)` if `sup < 0`,
/// `None` if it contains 0 (or is empty).
#[inline]
pub fn sign(x: Interval) -> Option<i8> {
    if x.is_empty() {
        None
    } else if x.inf() > 0.0 {
        Some(1)
    } else if x.sup() < 0.0 {
        Some(-1)
    } else {
        None
    }
}

/// Relative width `wid / mag` (0 for a point, infinity when the interval contains 0 with
/// nonzero width).
pub fn rel_width(x: Interval) -> f64 {
    let w = x.wid();
    if w == 0.0 {
        0.0
    } else {
        w / x.mig().max(f64::MIN_POSITIVE)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cross_encloses_float_cross() {
        let a = [0.1, -2.5, 3.25];
        let b = [7.0, 0.3, -1.1];
        let c = cross3(&pt3(a), &pt3(b));
        let f = [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ];
        for i in 0..3 {
            assert!(c[i].contains(f[i]));
        }
    }

    #[test]
    fn sign_is_only_given_when_proven() {
        assert_eq!(sign(iv(1e-300, 1.0)), Some(1));
        assert_eq!(sign(iv(-1.0, -1e-300)), Some(-1));
        assert_eq!(sign(iv(-1e-300, 1.0)), None);
        assert_eq!(sign(Interval::EMPTY), None);
    }

    #[test]
    fn norm_of_straddling_vector_is_not_negative() {
        let v = [iv(-1.0, 1.0), pt(0.0), pt(0.0)];
        assert_eq!(norm3(&v).inf(), 0.0);
        assert!(norm3(&v).sup() >= 1.0);
    }
}
