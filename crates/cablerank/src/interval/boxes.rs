//! Boxes: products of intervals, the cells of every branch and bound.

use super::{iv, Interval};

/// An axis-aligned box in `R^n`.
#[derive(Debug, Clone, PartialEq)]
pub struct IBox(pub Vec<Interval>);

impl IBox {
    /// The box `[lo_i, hi_i]`.
    pub fn new(lo: &[f64], hi: &[f64]) -> IBox {
        IBox(lo.iter().zip(hi).map(|(&a, &b)| iv(a, b)).collect())
    }

    /// Dimension.
    pub fn dim(&self) -> usize {
        self.0.len()
    }

    /// True if some component is empty.
    pub fn is_empty(&self) -> bool {
        self.0.iter().any(|x| x.is_empty())
    }

    /// Midpoint (floating point; used to guide, never to conclude).
    pub fn mid(&self) -> Vec<f64> {
        self.0.iter().map(|x| x.mid()).collect()
    }

    /// Largest width of a component.
    pub fn max_width(&self) -> f64 {
        self.0.iter().map(|x| x.wid()).fold(0.0, f64::max)
    }

    /// Index of the widest component.
    pub fn widest(&self) -> usize {
        let mut k = 0;
        let mut w = -1.0;
        for (i, x) in self.0.iter().enumerate() {
            if x.wid() > w {
                w = x.wid();
                k = i;
            }
        }
        k
    }

    /// Split component `k` at its midpoint. The two halves cover the box.
    pub fn bisect(&self, k: usize) -> (IBox, IBox) {
        let x = self.0[k];
        let m = x.mid();
        let mut a = self.clone();
        let mut b = self.clone();
        a.0[k] = iv(x.inf(), m);
        b.0[k] = iv(m, x.sup());
        (a, b)
    }

    /// Componentwise intersection.
    pub fn intersection(&self, other: &IBox) -> IBox {
        self.zip_with(other, Interval::intersection)
    }

    /// Componentwise convex hull.
    pub fn hull(&self, other: &IBox) -> IBox {
        self.zip_with(other, Interval::convex_hull)
    }

    /// The box of `f` applied to the components of `self` and `other`.
    fn zip_with(&self, other: &IBox, f: impl Fn(Interval, Interval) -> Interval) -> IBox {
        IBox(
            self.0
                .iter()
                .zip(&other.0)
                .map(|(&a, &b)| f(a, b))
                .collect(),
        )
    }

    /// True if `self` lies in the interior of `other` (every component).
    pub fn interior_of(&self, other: &IBox) -> bool {
        self.0.iter().zip(&other.0).all(|(a, b)| a.interior(*b))
    }

    /// True if the point lies in the box.
    pub fn contains(&self, p: &[f64]) -> bool {
        self.0.iter().zip(p).all(|(x, &v)| x.contains(v))
    }

    /// Rigorous lower bound of the Euclidean norm over the box (distance from the origin).
    pub fn min_norm(&self) -> f64 {
        self.norm_of(Interval::mig).inf()
    }

    /// Rigorous upper bound of the Euclidean norm over the box.
    pub fn max_norm(&self) -> f64 {
        self.norm_of(Interval::mag).sup()
    }

    /// The enclosure of the Euclidean norm of the point of components `m(x_i)`.
    fn norm_of(&self, m: fn(Interval) -> f64) -> Interval {
        let s = self
            .0
            .iter()
            .fold(super::pt(0.0), |acc, x| acc + super::pt(m(*x)).sqr());
        s.sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bisection_covers() {
        let b = IBox::new(&[0.0, -1.0], &[1.0, 3.0]);
        let (l, r) = b.bisect(b.widest());
        assert_eq!(l.hull(&r), b);
        assert_eq!(l.0[1].sup(), 1.0);
    }

    #[test]
    fn norm_bounds() {
        let b = IBox::new(&[3.0, 4.0, -1.0], &[3.0, 4.0, 1.0]);
        assert!(b.min_norm() <= 5.0 && b.min_norm() > 4.999999);
        assert!(b.max_norm() >= 26f64.sqrt());
    }
}
