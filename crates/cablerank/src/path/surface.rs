//! Surfaces swept by the platform at constant orientation (SPEC section 3, "On a
//! surface"): a [`Surface`] `c(u, v)` over the parameter box `[u0, u1] x [v0, v1]`, given by
//! three analytic expressions in `u` and `v` ([`super::expr`]) or a built-in shape, with
//! rigorous enclosures of `c(U, V)` and of its partial derivatives `c_u`, `c_v` over
//! parameter boxes `U x V`.
//!
//! Parameters of the shapes: for a disk, `u` is the distance from the centre (m, `0` to the
//! radius) and `v` the angle (rad, `0` to `2 pi`): `c = centre + u (cos v e1 + sin v e2)`,
//! so that `u = radius` is exactly the circle [`super::Path::circle`] of the same centre,
//! radius and plane with `t = v`. For a rectangle given by a corner `P` and its two
//! neighbours `Q`, `R` (the edges `PQ`, `PR` orthogonal), `u` is the distance from `P` along
//! `PQ` and `v` along `PR` (m): `c = P + u (Q - P)/|PQ| + v (R - P)/|PR|`, `u in [0, |PQ|]`,
//! `v in [0, |PR|]` (the lengths are doubles; the unit vectors are enclosed with intervals,
//! so `c(|PQ|, 0)` encloses `Q` exactly).
//!
//! A parameter range may be a single value (`u0 = u1`): the surface is then a curve, and
//! everything computed on it is what the same computation gives on that curve.
//!
//! May depend on: `error`, `interval`, `path` (expressions, planes).

use super::{check_point, fmt_point, Circle, Domain, Expr, Plane};
use crate::error::{Error, Result};
use crate::interval::{pt, pt3, IVec3, Interval};

/// Enclosure of a surface and its partial derivatives over a parameter box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceEnclosure {
    /// `c(U, V)`, world frame, m.
    pub c: [Interval; 3],
    /// `dc/du (U, V)`.
    pub du: [Interval; 3],
    /// `dc/dv (U, V)`.
    pub dv: [Interval; 3],
    /// Whether the expression is proven defined on the whole box (when it is not, the
    /// enclosures are `ENTIRE` or `EMPTY`).
    pub domain: Domain,
}

#[derive(Debug, Clone)]
enum Shape {
    Expression(Expr),
    /// `c = centre + u (cos v e1 + sin v e2)`, the rim of radius `u`.
    Disk(Circle),
    /// `c = corner + u a + v b` with `a`, `b` the enclosed unit edge vectors.
    Rectangle {
        corner: [f64; 3],
        a: IVec3,
        b: IVec3,
        lengths: (f64, f64),
    },
}

/// A surface `c(u, v)` of the platform reference point over `[u0, u1] x [v0, v1]`, at
/// constant orientation.
#[derive(Debug, Clone)]
pub struct Surface {
    shape: Shape,
    u: (f64, f64),
    v: (f64, f64),
    description: String,
}

/// A finite range `a <= b` (a single value allowed) for the option `name`.
fn check_closed_range(name: &str, (a, b): (f64, f64)) -> Result<()> {
    if !(a.is_finite() && b.is_finite()) {
        return Err(Error::argument(
            name,
            format!("expected a finite parameter range, found [{a}, {b}]"),
        ));
    }
    if b < a {
        return Err(Error::argument(
            name,
            format!("the parameter range [{a}, {b}] is reversed: expected a <= b"),
        ));
    }
    Ok(())
}

fn norm(x: [f64; 3]) -> f64 {
    (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt()
}

impl Surface {
    /// `c(u, v)` from three comma-separated expressions in `u` and `v`
    /// (`"1+u*cos(v), u*sin(v), 2"`), over `[u0, u1] x [v0, v1]`. Syntax errors name
    /// `surface` and the column; a reversed range names `u` or `v`.
    ///
    /// ```
    /// let s = cablerank::path::Surface::parse("1+u*cos(v), u*sin(v), 2", (0.0, 0.4), (0.0, 1.0)).unwrap();
    /// assert_eq!(s.point_f64(0.0, 0.5), [1.0, 0.0, 2.0]);
    /// ```
    pub fn parse(text: &str, u: (f64, f64), v: (f64, f64)) -> Result<Surface> {
        let e = Expr::parse_list(text, &["u", "v"], 3, "surface")?;
        Surface::from_expression(e, u, v)
    }

    /// A surface from compiled expressions in two variables `u`, `v`, three outputs.
    pub fn from_expression(e: Expr, u: (f64, f64), v: (f64, f64)) -> Result<Surface> {
        if e.num_outputs() != 3 || e.variables().len() != 2 {
            return Err(Error::argument(
                "surface",
                "a surface needs three expressions x, y, z in two variables u, v",
            ));
        }
        check_closed_range("u", u)?;
        check_closed_range("v", v)?;
        let description = format!("({})", e.text().trim());
        Ok(Surface {
            shape: Shape::Expression(e),
            u,
            v,
            description,
        })
    }

    /// The disk of centre `centre` and radius `radius` (m) in `plane`:
    /// `c = centre + u (cos v e1 + sin v e2)`, `u in [0, radius]` (m), `v in [0, 2 pi]` (rad;
    /// the upper end is the double nearest to 2 pi). [`Surface::with_ranges`] makes it an
    /// annulus or a sector.
    pub fn disk(centre: [f64; 3], radius: f64, plane: Plane) -> Result<Surface> {
        Circle::check("disk", &centre, radius)?;
        let disk = Circle::new(centre, radius, plane)?;
        let description = disk.describe("disk", plane);
        Ok(Surface {
            shape: Shape::Disk(disk),
            u: (0.0, radius),
            v: (0.0, super::FULL_TURN),
            description,
        })
    }

    /// The rectangle with corner `p` and the two neighbouring corners `q` and `r` (m; the
    /// edges `pq` and `pr` must be orthogonal, to 1e-9 in the cosine of their angle):
    /// `c = p + u (q - p)/|pq| + v (r - p)/|pr|`, `u in [0, |pq|]`, `v in [0, |pr|]` (m).
    pub fn rectangle(p: [f64; 3], q: [f64; 3], r: [f64; 3]) -> Result<Surface> {
        for x in [&p, &q, &r] {
            check_point("rectangle", x)?;
        }
        let ea = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
        let eb = [r[0] - p[0], r[1] - p[1], r[2] - p[2]];
        let (la, lb) = (norm(ea), norm(eb));
        let positive = |l: f64| l > 0.0 && l.is_finite();
        if !positive(la) || !positive(lb) {
            return Err(Error::argument("rectangle", format!("expected three distinct corners P; Q; R (the corner P and its two neighbours), found P = {}, Q = {}, R = {}", fmt_point(&p), fmt_point(&q), fmt_point(&r))));
        }
        let cos = (ea[0] * eb[0] + ea[1] * eb[1] + ea[2] * eb[2]) / (la * lb);
        if !(cos.abs() <= 1e-9) {
            return Err(Error::argument(
                "rectangle",
                format!("the edges PQ and PR are not orthogonal (angle {:.6} degrees): expected the corner P and its two neighbours Q and R of a rectangle", cos.clamp(-1.0, 1.0).acos().to_degrees()),
            ));
        }
        // Enclosures of the unit vectors (q - p)/la and (r - p)/lb, la and lb the doubles used
        // as the parameter ranges: c(la, 0) = p + la (q - p)/la encloses q.
        let (pi, qi, ri) = (pt3(p), pt3(q), pt3(r));
        let a: IVec3 = std::array::from_fn(|k| (qi[k] - pi[k]) / pt(la));
        let b: IVec3 = std::array::from_fn(|k| (ri[k] - pi[k]) / pt(lb));
        let description = format!(
            "rectangle with corner {} and edges to {} and {}",
            fmt_point(&p),
            fmt_point(&q),
            fmt_point(&r)
        );
        Ok(Surface {
            shape: Shape::Rectangle {
                corner: p,
                a,
                b,
                lengths: (la, lb),
            },
            u: (0.0, la),
            v: (0.0, lb),
            description,
        })
    }

    /// The same surface on other parameter ranges (each may be a single value): any ranges
    /// for expressions (on which they must be defined); for a disk, `u` within `[0, radius]`
    /// and any `v`; for a rectangle, within its own ranges.
    pub fn with_ranges(mut self, u: (f64, f64), v: (f64, f64)) -> Result<Surface> {
        check_closed_range("u", u)?;
        check_closed_range("v", v)?;
        let within = |name: &str, r: (f64, f64), own: (f64, f64)| -> Result<()> {
            if r.0 < own.0 || r.1 > own.1 {
                return Err(Error::argument(
                    name,
                    format!(
                        "the range [{}, {}] is not within the shape's parameter range [{}, {}]",
                        r.0, r.1, own.0, own.1
                    ),
                ));
            }
            Ok(())
        };
        match &self.shape {
            Shape::Expression(_) => {}
            Shape::Disk(disk) => within("u", u, (0.0, disk.radius))?,
            Shape::Rectangle { lengths, .. } => {
                within("u", u, (0.0, lengths.0))?;
                within("v", v, (0.0, lengths.1))?;
            }
        }
        self.u = u;
        self.v = v;
        Ok(self)
    }

    /// The parameter ranges `([u0, u1], [v0, v1])`.
    pub fn ranges(&self) -> ((f64, f64), (f64, f64)) {
        (self.u, self.v)
    }

    /// For people: the expression or the shape.
    pub fn description(&self) -> &str {
        &self.description
    }

    /// Floating-point position (guidance and plots only).
    pub fn point_f64(&self, u: f64, v: f64) -> [f64; 3] {
        match &self.shape {
            Shape::Expression(e) => {
                let x = e.eval_f64(&[u, v]);
                [x[0], x[1], x[2]]
            }
            Shape::Disk(disk) => disk.point_f64(u, v),
            Shape::Rectangle { corner, a, b, .. } => {
                std::array::from_fn(|k| corner[k] + u * a[k].mid() + v * b[k].mid())
            }
        }
    }

    /// Enclosures of `c(U, V)`, `c_u(U, V)` and `c_v(U, V)` for `U x V` within the ranges.
    pub fn enclose(&self, u: Interval, v: Interval) -> SurfaceEnclosure {
        match &self.shape {
            Shape::Expression(e) => {
                let ev = e.eval_jet::<2>(&[u, v]);
                let j = &ev.values;
                SurfaceEnclosure {
                    c: [j[0].v, j[1].v, j[2].v],
                    du: [j[0].d[0], j[1].d[0], j[2].d[0]],
                    dv: [j[0].d[1], j[1].d[1], j[2].d[1]],
                    domain: ev.domain,
                }
            }
            Shape::Disk(disk) => {
                // c_u = cos v e1 + sin v e2 (the radial unit vector), c_v = u (-sin v e1 + cos v e2).
                let (radial, tangent) = disk.radial(v);
                SurfaceEnclosure {
                    c: disk.at(u, &radial),
                    du: radial,
                    dv: tangent.map(|x| u * x),
                    domain: Domain::Defined,
                }
            }
            Shape::Rectangle { corner, a, b, .. } => SurfaceEnclosure {
                c: std::array::from_fn(|k| pt(corner[k]) + u * a[k] + v * b[k]),
                du: *a,
                dv: *b,
                domain: Domain::Defined,
            },
        }
    }

    /// Enclosure of `c(U, V)` only (cheaper than [`Surface::enclose`] for expressions).
    pub fn enclose_value(&self, u: Interval, v: Interval) -> ([Interval; 3], Domain) {
        match &self.shape {
            Shape::Expression(e) => {
                let ev = e.eval(&[u, v]);
                ([ev.values[0], ev.values[1], ev.values[2]], ev.domain)
            }
            _ => {
                let e = self.enclose(u, v);
                (e.c, e.domain)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interval::iv;
    use crate::path::assert_within;

    /// Points and finite-difference derivatives at sampled parameters lie in the enclosures
    /// over boxes around them.
    fn check_enclosures(s: &Surface) {
        let ((u0, u1), (v0, v1)) = s.ranges();
        for i in 0..12 {
            for j in 0..12 {
                let a = u0 + (u1 - u0) * i as f64 / 12.0;
                let b = v0 + (v1 - v0) * j as f64 / 12.0;
                for w in [0.0, 1e-7, 0.05] {
                    let (ua, ub) = (a, (a + w * (u1 - u0)).min(u1));
                    let (va, vb) = (b, (b + w * (v1 - v0)).min(v1));
                    let e = s.enclose(iv(ua, ub), iv(va, vb));
                    assert!(e.domain.is_defined());
                    for f in [0.0, 0.5, 1.0] {
                        let (u, v) = (ua + f * (ub - ua), va + f * (vb - va));
                        let c = s.point_f64(u, v);
                        let h = 1e-6;
                        let du: Vec<f64> = (0..3)
                            .map(|l| {
                                (s.point_f64(u + h, v)[l] - s.point_f64(u - h, v)[l]) / (2.0 * h)
                            })
                            .collect();
                        let dv: Vec<f64> = (0..3)
                            .map(|l| {
                                (s.point_f64(u, v + h)[l] - s.point_f64(u, v - h)[l]) / (2.0 * h)
                            })
                            .collect();
                        let at = |what: &str| format!("{} {what}at ({u}, {v})", s.description());
                        for l in 0..3 {
                            assert_within(e.c[l], c[l], 1e-12, &|| at(""));
                            assert_within(e.du[l], du[l], 1e-6, &|| at("c_u "));
                            assert_within(e.dv[l], dv[l], 1e-6, &|| at("c_v "));
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn shapes_enclose_their_points_and_derivatives() {
        check_enclosures(
            &Surface::parse("1+u*cos(v), u*sin(v), 2", (0.0, 0.4), (0.0, 6.0)).unwrap(),
        );
        check_enclosures(&Surface::disk([1.0, 0.0, 2.0], 0.4, Plane::XY).unwrap());
        check_enclosures(
            &Surface::disk([0.0, 0.5, 2.0], 0.3, Plane::Normal([1.0, 2.0, 3.0])).unwrap(),
        );
        check_enclosures(
            &Surface::rectangle([0.0, 0.0, 2.0], [1.0, 0.0, 2.0], [0.0, 0.5, 2.5]).unwrap(),
        );
    }

    #[test]
    fn the_disk_rim_is_the_circle_and_the_rectangle_has_its_corners() {
        let d = Surface::disk([1.0, 0.0, 2.0], 0.4, Plane::XY).unwrap();
        let c = super::super::Path::circle([1.0, 0.0, 2.0], 0.4, Plane::XY).unwrap();
        for k in 0..20 {
            let t = 0.3 * k as f64;
            assert_eq!(d.point_f64(0.4, t), c.point_f64(t));
        }
        let (p, q, r) = ([0.0, 0.0, 2.0], [0.3, 0.4, 2.0], [-0.8, 0.6, 2.0]);
        let s = Surface::rectangle(p, q, r).unwrap();
        let ((_, la), (_, lb)) = s.ranges();
        for (u, v, x) in [(0.0, 0.0, p), (la, 0.0, q), (0.0, lb, r)] {
            let e = s.enclose(pt(u), pt(v));
            assert!((0..3).all(|l| e.c[l].contains(x[l])), "{e:?} {x:?}");
        }
    }

    #[test]
    fn bad_surfaces() {
        let e = |r: Result<Surface>| r.unwrap_err().to_string();
        assert!(e(Surface::parse("u, v", (0.0, 1.0), (0.0, 1.0)))
            .contains("expected 3 comma-separated expressions"));
        assert!(e(Surface::parse("u, v, t", (0.0, 1.0), (0.0, 1.0)))
            .starts_with("surface: column 7: unknown name 't' (the variables are u, v"));
        assert!(e(Surface::parse("u, v, 2", (1.0, 0.0), (0.0, 1.0)))
            .starts_with("u: the parameter range [1, 0] is reversed"));
        assert!(e(Surface::parse("u, v, 2", (0.0, 1.0), (f64::NAN, 1.0)))
            .starts_with("v: expected a finite parameter range"));
        assert!(Surface::parse("u, v, 2", (0.0, 1.0), (0.5, 0.5)).is_ok());
        assert!(e(Surface::disk([0.0; 3], 0.0, Plane::XY))
            .starts_with("disk: expected a positive radius"));
        assert!(e(Surface::disk([f64::NAN, 0.0, 0.0], 1.0, Plane::XY))
            .starts_with("disk: expected finite coordinates"));
        assert!(e(Surface::rectangle(
            [0.0; 3],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0]
        ))
        .contains("not orthogonal (angle 45"));
        assert!(e(Surface::rectangle([0.0; 3], [0.0; 3], [1.0, 1.0, 0.0]))
            .contains("three distinct corners"));
        let d = Surface::disk([0.0, 0.0, 2.0], 0.4, Plane::XY).unwrap();
        assert!(e(d.clone().with_ranges((0.0, 0.5), (0.0, 1.0)))
            .starts_with("u: the range [0, 0.5] is not within"));
        assert_eq!(
            d.with_ranges((0.1, 0.4), (-1.0, 7.0)).unwrap().ranges(),
            ((0.1, 0.4), (-1.0, 7.0))
        );
    }
}
