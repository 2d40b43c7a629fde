//! The Krawczyk operator: existence, uniqueness and contraction for square systems.
//!
//! For `F: R^n -> R^n`, a box `X`, a point `y` in `X`, any real matrix `C` and an interval
//! matrix `J` enclosing the Jacobian of `F` on `X`,
//!
//! `K(X) = y - C F(y) + (I - C J)(X - y)`
//!
//! contains every zero of `F` in `X` (so `X ∩ K(X)` is a valid contraction, and an empty
//! intersection proves there is none), and `K(X) ⊂ int X` proves that `X` contains exactly
//! one zero (Krawczyk 1969; Neumaier 1990, Thm 5.1.8). `C` is the floating-point inverse of
//! the midpoint of `J`: it only conditions the test, it never enters the conclusion.

use crate::interval::{float_inverse, pt, IBox, Interval};

/// What one Krawczyk step proved.
#[derive(Debug, Clone, PartialEq)]
pub enum Krawczyk {
    /// `X ∩ K(X)` is empty: no zero of `F` in `X`.
    NoZero,
    /// `K(X) ⊂ int X`: exactly one zero in `X`, and it lies in the returned box `K(X)`.
    Unique(IBox),
    /// Neither: every zero in `X` lies in the returned box `X ∩ K(X)`.
    Contracted(IBox),
}

/// The Krawczyk operator `K(X) = y - C F(y) + (I - C J)(X - y)` itself (not intersected
/// with `X`), with `C` the floating-point inverse of `mid J`; `None` when `mid J` is
/// singular in floating point. `fy` encloses `F(y)`, `jac` the Jacobian on `x`
/// (row-major, `n x n`), `y` must be a point of `x` (the mean-value argument needs the
/// segment from `y` to every point of `x` inside `x`).
pub fn krawczyk_operator(
    x: &IBox,
    y: &[f64],
    fy: &[Interval],
    jac: &[Vec<Interval>],
) -> Option<IBox> {
    let n = x.dim();
    let mid: Vec<Vec<f64>> = jac
        .iter()
        .map(|row| row.iter().map(|a| a.mid()).collect())
        .collect();
    let c = float_inverse(&mid)?;
    let dx: Vec<Interval> = (0..n).map(|j| x.0[j] - pt(y[j])).collect();
    // Entries of J that are exactly 0 contribute exactly 0 to `C J`: their products and
    // subtractions are skipped (the same bits).
    let zero = |a: &Interval| a.inf() == 0.0 && a.sup() == 0.0;
    let mut k = Vec::with_capacity(n);
    for i in 0..n {
        // y_i - (C F(y))_i + sum_j (I - C J)_ij (X_j - y_j)
        let mut s = pt(y[i]);
        for j in 0..n {
            s -= pt(c[i][j]) * fy[j];
        }
        for j in 0..n {
            let mut g = if i == j { pt(1.0) } else { pt(0.0) };
            for l in 0..n {
                if !zero(&jac[l][j]) {
                    g -= pt(c[i][l]) * jac[l][j];
                }
            }
            s += g * dx[j];
        }
        k.push(s);
    }
    Some(IBox(k))
}

/// One Krawczyk step. `fy` encloses `F(y)`, `jac` encloses the Jacobian on `x` (row-major,
/// `n x n`), `y` is a point of `x`.
pub fn krawczyk_step(x: &IBox, y: &[f64], fy: &[Interval], jac: &[Vec<Interval>]) -> Krawczyk {
    let kb = match krawczyk_operator(x, y, fy, jac) {
        Some(k) => k,
        None => return Krawczyk::Contracted(x.clone()),
    };
    if kb.is_empty() {
        return Krawczyk::Contracted(x.clone());
    }
    if kb.interior_of(x) {
        return Krawczyk::Unique(kb);
    }
    let cut = x.intersection(&kb);
    if cut.is_empty() {
        Krawczyk::NoZero
    } else {
        Krawczyk::Contracted(cut)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interval::iv;

    /// F(x, y) = (x^2 + y^2 - 1, x - y): zeros at ±(1/√2, 1/√2).
    fn step(b: &IBox) -> Krawczyk {
        let y = b.mid();
        let fy = vec![
            pt(y[0]).sqr() + pt(y[1]).sqr() - pt(1.0),
            pt(y[0]) - pt(y[1]),
        ];
        let jac = vec![
            vec![pt(2.0) * b.0[0], pt(2.0) * b.0[1]],
            vec![pt(1.0), pt(-1.0)],
        ];
        krawczyk_step(b, &y, &fy, &jac)
    }

    #[test]
    fn proves_a_unique_zero_and_contracts_to_it() {
        let mut b = IBox(vec![iv(0.6, 0.8), iv(0.6, 0.8)]);
        let mut proven = false;
        for _ in 0..6 {
            match step(&b) {
                Krawczyk::Unique(k) => {
                    proven = true;
                    b = k;
                }
                Krawczyk::Contracted(k) => b = k,
                Krawczyk::NoZero => panic!("zero lost"),
            }
        }
        assert!(proven);
        let r = std::f64::consts::FRAC_1_SQRT_2;
        assert!(b.contains(&[r, r]) && b.max_width() < 1e-14, "{b:?}");
    }

    #[test]
    fn excludes_a_box_without_zero() {
        let b = IBox(vec![iv(0.2, 0.3), iv(0.2, 0.3)]);
        assert_eq!(step(&b), Krawczyk::NoZero);
    }
}
