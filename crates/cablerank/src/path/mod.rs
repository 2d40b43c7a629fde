//! Trajectories of the platform at constant orientation (SPEC section 3, "On a trajectory"):
//! a [`Path`] `c(t)`, `t in [t0, t1]`, given by an analytic expression ([`expr`]) or a
//! built-in shape, with rigorous enclosures of `c(T)` and `c'(T)` over parameter intervals
//! `T`.
//! Surfaces (SPEC section 3, "On a surface"): a [`Surface`] `c(u, v)` over a parameter box
//! (expression or shape, `surface`). This module holds the carriers only; the criteria
//! along them (validity intervals, criterion 1, the plan, criterion 3) are in `criteria`.
//!
//! Parameters: for an expression, `t` is whatever the expression says; for circles and arcs
//! `t` is the angle in radians; for segments and polylines `t` is the distance along the
//! path in metres (cumulated in floating point: the parameter of each vertex is a double,
//! and between vertices the path is exactly the straight segment); for Catmull-Rom splines
//! `t` runs from 0 to `n - 1` through the `n` waypoints.
//!
//! May depend on: `error`, `interval`, `solve`.

pub mod expr;
mod surface;

pub use expr::{parse_closed_range, parse_range, Domain, Evaluation, Expr, Func, Jet};
pub use surface::{Surface, SurfaceEnclosure};

use crate::error::{Error, Result};
use crate::interval::{iv, pt, Interval};

/// Enclosure of a path and its derivative over a parameter interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathEnclosure {
    /// `c(T)`, world frame, m.
    pub c: [Interval; 3],
    /// `c'(T)` (one-sided derivatives included at the vertices of piecewise paths), m per
    /// unit of `t`.
    pub dc: [Interval; 3],
    /// Whether the path's expression is proven defined on all of `T` (when it is not, the
    /// enclosures are `ENTIRE` or `EMPTY`).
    pub domain: Domain,
}

/// The plane of a circle or an arc.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Plane {
    /// Horizontal: `c = centre + r (cos t, sin t, 0)`.
    XY,
    /// `c = centre + r (0, cos t, sin t)`.
    YZ,
    /// `c = centre + r (sin t, 0, cos t)`.
    ZX,
    /// The plane through the centre orthogonal to this vector (need not be unit):
    /// `c = centre + r (cos t e1 + sin t e2)` with `(e1, e2, n/|n|)` a right-handed
    /// orthonormal frame computed in floating point (the path analysed is exactly the one
    /// with these doubles; it is a circle to within 1e-16 relative).
    Normal([f64; 3]),
}

#[derive(Debug, Clone)]
enum Shape {
    Expression(Expr),
    Arc(Circle),
    /// Piecewise polynomial: on `[breaks[k], breaks[k+1]]`, `c = sum_j coef[k][l][j] u^j`
    /// with `u = t - breaks[k]`.
    Pieces {
        breaks: Vec<f64>,
        coef: Vec<[[Interval; 4]; 3]>,
        degree: usize,
    },
}

/// A trajectory `c(t)` of the platform reference point, `t in [t0, t1]`, at constant
/// orientation.
#[derive(Debug, Clone)]
pub struct Path {
    shape: Shape,
    t0: f64,
    t1: f64,
    description: String,
}

/// A circle `centre + radius (cos a e1 + sin a e2)` in the plane of the orthonormal `e1`,
/// `e2`: an arc's path, a disk's rim.
#[derive(Debug, Clone)]
pub(crate) struct Circle {
    pub(crate) centre: [f64; 3],
    pub(crate) radius: f64,
    e1: [f64; 3],
    e2: [f64; 3],
}

impl Circle {
    /// The circle of `centre` and `radius` (m, see [`Circle::check`]) in `plane`.
    pub(crate) fn new(centre: [f64; 3], radius: f64, plane: Plane) -> Result<Circle> {
        let (e1, e2) = plane_frame(plane)?;
        Ok(Circle {
            centre,
            radius,
            e1,
            e2,
        })
    }

    /// Refuse a centre or radius that is not finite, or a radius not positive.
    pub(crate) fn check(name: &str, centre: &[f64; 3], radius: f64) -> Result<()> {
        check_point(name, centre)?;
        if !(radius.is_finite() && radius > 0.0) {
            return Err(Error::argument(
                name,
                format!("expected a positive radius in metres, found {radius}"),
            ));
        }
        Ok(())
    }

    /// `"{kind} of centre .. and radius .. m, {plane}"`.
    pub(crate) fn describe(&self, kind: &str, plane: Plane) -> String {
        format!(
            "{kind} of centre {} and radius {} m, {}",
            fmt_point(&self.centre),
            self.radius,
            plane_name(plane)
        )
    }

    /// `centre + rho (cos a e1 + sin a e2)` in floating point.
    pub(crate) fn point_f64(&self, rho: f64, a: f64) -> [f64; 3] {
        let (s, c) = a.sin_cos();
        std::array::from_fn(|k| self.centre[k] + rho * (c * self.e1[k] + s * self.e2[k]))
    }

    /// Enclosures of the radial unit vector `cos A e1 + sin A e2` and of its derivative
    /// `-sin A e1 + cos A e2`.
    pub(crate) fn radial(&self, a: Interval) -> ([Interval; 3], [Interval; 3]) {
        let (s, c) = (a.sin(), a.cos());
        let (e1, e2) = (self.e1, self.e2);
        (
            std::array::from_fn(|k| c * pt(e1[k]) + s * pt(e2[k])),
            std::array::from_fn(|k| s * pt(-e1[k]) + c * pt(e2[k])),
        )
    }

    /// Enclosure of `centre + rho u` for the vector `u`.
    pub(crate) fn at(&self, rho: Interval, u: &[Interval; 3]) -> [Interval; 3] {
        std::array::from_fn(|k| pt(self.centre[k]) + rho * u[k])
    }
}

pub(crate) fn check_point(name: &str, p: &[f64; 3]) -> Result<()> {
    if p.iter().any(|x| !x.is_finite()) {
        return Err(Error::argument(
            name,
            format!("expected finite coordinates in metres, found {p:?}"),
        ));
    }
    Ok(())
}

fn check_range(name: &str, t0: f64, t1: f64) -> Result<()> {
    if !(t0.is_finite() && t1.is_finite()) {
        return Err(Error::argument(
            name,
            format!("expected a finite parameter range, found [{t0}, {t1}]"),
        ));
    }
    if !(t0 < t1) {
        return Err(Error::argument(
            name,
            format!("the parameter range [{t0}, {t1}] is empty: expected t0 < t1"),
        ));
    }
    Ok(())
}

/// The end of a full turn: the smallest double above 2 pi (twice the upper bound of the
/// enclosure of pi, an exact doubling), so that `[0, FULL_TURN]` contains `[0, 2 pi]`.
#[allow(clippy::excessive_precision)]
pub const FULL_TURN: f64 = 6.283_185_307_179_587;

pub(crate) fn fmt_point(p: &[f64; 3]) -> String {
    format!("({}, {}, {})", p[0], p[1], p[2])
}

impl Path {
    /// `c(t)` from three comma-separated expressions in `t` (`"cos(t), sin(t), 2"`), for `t`
    /// in `[t0, t1]`. Syntax errors name `path` and the column; an empty range names `t`.
    ///
    /// ```
    /// let p = cablerank::path::Path::parse("cos(t), sin(t), 2", 0.0, 1.0).unwrap();
    /// assert_eq!(p.point_f64(0.0), [1.0, 0.0, 2.0]);
    /// ```
    pub fn parse(text: &str, t0: f64, t1: f64) -> Result<Path> {
        let e = Expr::parse_list(text, &["t"], 3, "path")?;
        Path::from_expression(e, t0, t1)
    }

    /// A path from compiled expressions in one variable, three outputs.
    pub fn from_expression(e: Expr, t0: f64, t1: f64) -> Result<Path> {
        if e.num_outputs() != 3 || e.variables().len() != 1 {
            return Err(Error::argument(
                "path",
                "a path needs three expressions x, y, z in one variable t",
            ));
        }
        check_range("t", t0, t1)?;
        let description = format!("({})", e.text().trim());
        Ok(Path {
            shape: Shape::Expression(e),
            t0,
            t1,
            description,
        })
    }

    /// The arc `centre + radius (cos t e1 + sin t e2)`, `t in [t0, t1]` (radians), in `plane`.
    pub fn arc(centre: [f64; 3], radius: f64, plane: Plane, t0: f64, t1: f64) -> Result<Path> {
        Circle::check("circle", &centre, radius)?;
        check_range("t", t0, t1)?;
        let circle = Circle::new(centre, radius, plane)?;
        let description = circle.describe("arc", plane);
        Ok(Path {
            shape: Shape::Arc(circle),
            t0,
            t1,
            description,
        })
    }

    /// The full circle: [`Path::arc`] for `t in [0, T]`, `T` = [`FULL_TURN`], the smallest
    /// double above 2 pi, so that the whole circle is analysed (the double nearest to 2 pi
    /// lies below it and would leave a sliver of 2.4e-16 rad out).
    pub fn circle(centre: [f64; 3], radius: f64, plane: Plane) -> Result<Path> {
        let mut p = Path::arc(centre, radius, plane, 0.0, FULL_TURN)?;
        p.description = p.description.replacen("arc", "circle", 1);
        Ok(p)
    }

    /// The segment from `p` to `q`; `t` is the distance from `p`, in `[0, |q - p|]` (m).
    pub fn segment(p: [f64; 3], q: [f64; 3]) -> Result<Path> {
        check_point("segment", &p)?;
        check_point("segment", &q)?;
        let d = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
        if !((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() > 0.0) {
            return Err(Error::argument(
                "segment",
                format!(
                    "the two ends {} and {} coincide (or are too close to be told apart): expected two distinct points",
                    fmt_point(&p),
                    fmt_point(&q)
                ),
            ));
        }
        let mut path = Path::polyline(&[p, q])?;
        path.description = format!("segment from {} to {}", fmt_point(&p), fmt_point(&q));
        Ok(path)
    }

    /// The polyline through `points` (at least 2, consecutive ones distinct); `t` is the
    /// distance along it from the first point (m), cumulated in floating point.
    pub fn polyline(points: &[[f64; 3]]) -> Result<Path> {
        check_vertices("polyline", points, 2)?;
        let mut breaks = vec![0.0];
        let mut coef = Vec::new();
        for (k, w) in points.windows(2).enumerate() {
            let d = [w[1][0] - w[0][0], w[1][1] - w[0][1], w[1][2] - w[0][2]];
            let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            let s = breaks[k] + len;
            if !(s > breaks[k]) {
                return Err(Error::argument(
                    "polyline",
                    format!(
                        "points {} and {} coincide (or are too close to be told apart)",
                        k + 1,
                        k + 2
                    ),
                ));
            }
            breaks.push(s);
            // c = P_k + u (P_{k+1} - P_k) / (s_{k+1} - s_k), u = t - s_k: exactly P_{k+1} at u = s_{k+1} - s_k.
            let l = pt(s) - pt(breaks[k]);
            coef.push(std::array::from_fn(|c| {
                [
                    pt(w[0][c]),
                    (pt(w[1][c]) - pt(w[0][c])) / l,
                    pt(0.0),
                    pt(0.0),
                ]
            }));
        }
        let t1 = *breaks.last().expect("two points");
        let description = format!("polyline through {} points, length {} m", points.len(), t1);
        Ok(Path {
            shape: Shape::Pieces {
                breaks,
                coef,
                degree: 1,
            },
            t0: 0.0,
            t1,
            description,
        })
    }

    /// The uniform Catmull-Rom spline through `points` (at least 2): the cubic Hermite
    /// interpolant with tangents `(P_{k+1} - P_{k-1}) / 2` at the inner waypoints and the
    /// one-sided differences `P_1 - P_0`, `P_{n-1} - P_{n-2}` at the ends; `t in [0, n-1]`,
    /// waypoint `k` at `t = k`. C1, exact at the waypoints, local.
    pub fn catmull_rom(points: &[[f64; 3]]) -> Result<Path> {
        check_vertices("spline", points, 2)?;
        let n = points.len();
        let p: Vec<[Interval; 3]> = points.iter().map(|q| q.map(pt)).collect();
        let half = pt(0.5);
        let tangent = |k: usize| -> [Interval; 3] {
            std::array::from_fn(|c| {
                if k == 0 {
                    p[1][c] - p[0][c]
                } else if k == n - 1 {
                    p[n - 1][c] - p[n - 2][c]
                } else {
                    (p[k + 1][c] - p[k - 1][c]) * half
                }
            })
        };
        let mut breaks = vec![0.0];
        let mut coef = Vec::new();
        for k in 0..n - 1 {
            let (m0, m1) = (tangent(k), tangent(k + 1));
            coef.push(std::array::from_fn(|c| {
                let (a, b) = (p[k][c], p[k + 1][c]);
                // Hermite: a + m0 u + (3(b - a) - 2 m0 - m1) u^2 + (2(a - b) + m0 + m1) u^3
                [
                    a,
                    m0[c],
                    pt(3.0) * (b - a) - pt(2.0) * m0[c] - m1[c],
                    pt(2.0) * (a - b) + m0[c] + m1[c],
                ]
            }));
            breaks.push((k + 1) as f64);
        }
        let description = format!("Catmull-Rom spline through {n} points");
        Ok(Path {
            shape: Shape::Pieces {
                breaks,
                coef,
                degree: 3,
            },
            t0: 0.0,
            t1: (n - 1) as f64,
            description,
        })
    }

    /// The same path on another parameter range: any range for expressions (on which they
    /// must be defined) and arcs; within the shape's own range for segments, polylines and
    /// splines.
    pub fn with_range(mut self, t0: f64, t1: f64) -> Result<Path> {
        check_range("t", t0, t1)?;
        if let Shape::Pieces { breaks, .. } = &self.shape {
            let (s0, s1) = (breaks[0], breaks[breaks.len() - 1]);
            if t0 < s0 || t1 > s1 {
                return Err(Error::argument("t", format!("the range [{t0}, {t1}] is not within the shape's parameter range [{s0}, {s1}]")));
            }
        }
        self.t0 = t0;
        self.t1 = t1;
        Ok(self)
    }

    /// The parameter range `[t0, t1]`.
    pub fn range(&self) -> (f64, f64) {
        (self.t0, self.t1)
    }

    /// For people: the expression or the shape.
    pub fn description(&self) -> &str {
        &self.description
    }

    /// Floating-point position (guidance and plots only).
    pub fn point_f64(&self, t: f64) -> [f64; 3] {
        match &self.shape {
            Shape::Expression(e) => {
                let v = e.eval_f64(&[t]);
                [v[0], v[1], v[2]]
            }
            Shape::Arc(circle) => circle.point_f64(circle.radius, t),
            Shape::Pieces { breaks, coef, .. } => {
                let k = piece_of(breaks, t);
                let u = t - breaks[k];
                std::array::from_fn(|c| coef[k][c].iter().rev().fold(0.0, |s, a| s * u + a.mid()))
            }
        }
    }

    /// Enclosures of `c(T)` and `c'(T)` for `T` within the parameter range.
    pub fn enclose(&self, t: Interval) -> PathEnclosure {
        match &self.shape {
            Shape::Expression(e) => {
                let ev = e.eval_jet::<1>(&[t]);
                let j = &ev.values;
                PathEnclosure {
                    c: [j[0].v, j[1].v, j[2].v],
                    dc: [j[0].d[0], j[1].d[0], j[2].d[0]],
                    domain: ev.domain,
                }
            }
            Shape::Arc(circle) => {
                let (radial, tangent) = circle.radial(t);
                let r = pt(circle.radius);
                PathEnclosure {
                    c: circle.at(r, &radial),
                    dc: tangent.map(|x| r * x),
                    domain: Domain::Defined,
                }
            }
            Shape::Pieces {
                breaks,
                coef,
                degree,
            } => {
                let mut c = [Interval::EMPTY; 3];
                let mut dc = [Interval::EMPTY; 3];
                let (k0, k1) = (piece_of(breaks, t.inf()), piece_of(breaks, t.sup()));
                for k in k0..=k1 {
                    let lo = t.inf().max(breaks[k]);
                    let hi = t.sup().min(breaks[k + 1]);
                    if lo > hi {
                        continue;
                    }
                    // u = t - s_k over the part of T in piece k (outward rounded, >= 0 up to rounding).
                    let u = iv(lo, hi) - pt(breaks[k]);
                    for l in 0..3 {
                        let a = &coef[k][l];
                        let (v, d) = if *degree == 1 {
                            (a[0] + a[1] * u, a[1])
                        } else {
                            (
                                a[0] + u * (a[1] + u * (a[2] + u * a[3])),
                                a[1] + u * (pt(2.0) * a[2] + pt(3.0) * a[3] * u),
                            )
                        };
                        c[l] = c[l].convex_hull(v);
                        dc[l] = dc[l].convex_hull(d);
                    }
                }
                PathEnclosure {
                    c,
                    dc,
                    domain: Domain::Defined,
                }
            }
        }
    }

    /// Enclosure of `c(T)` only (cheaper than [`Path::enclose`]).
    pub fn enclose_value(&self, t: Interval) -> ([Interval; 3], Domain) {
        match &self.shape {
            Shape::Expression(e) => {
                let ev = e.eval(&[t]);
                ([ev.values[0], ev.values[1], ev.values[2]], ev.domain)
            }
            Shape::Arc(circle) => {
                let (radial, _) = circle.radial(t);
                (circle.at(pt(circle.radius), &radial), Domain::Defined)
            }
            Shape::Pieces { .. } => {
                let e = self.enclose(t);
                (e.c, e.domain)
            }
        }
    }
}

/// The orthonormal vectors `(e1, e2)` spanning `plane` (see [`Plane`]); for
/// [`Plane::Normal`] computed in floating point, `(e1, e2, n/|n|)` right-handed.
pub(crate) fn plane_frame(plane: Plane) -> Result<([f64; 3], [f64; 3])> {
    Ok(match plane {
        Plane::XY => ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
        Plane::YZ => ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
        Plane::ZX => ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0]),
        Plane::Normal(n) => {
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            if !(len.is_finite() && len > 0.0) {
                return Err(Error::argument(
                    "normal",
                    format!("expected a nonzero finite normal vector, found {n:?}"),
                ));
            }
            let n = [n[0] / len, n[1] / len, n[2] / len];
            // e1: the axis least aligned with n, made orthogonal to n.
            let k = (0..3)
                .min_by(|&a, &b| n[a].abs().total_cmp(&n[b].abs()))
                .unwrap_or(0);
            let mut a = [0.0; 3];
            a[k] = 1.0;
            let d = a[0] * n[0] + a[1] * n[1] + a[2] * n[2];
            let mut e1 = [a[0] - d * n[0], a[1] - d * n[1], a[2] - d * n[2]];
            let l1 = (e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]).sqrt();
            e1 = e1.map(|x| x / l1);
            let e2 = [
                n[1] * e1[2] - n[2] * e1[1],
                n[2] * e1[0] - n[0] * e1[2],
                n[0] * e1[1] - n[1] * e1[0],
            ];
            (e1, e2)
        }
    })
}

/// For people: "horizontal", "in the plane x = const", ...
pub(crate) fn plane_name(plane: Plane) -> String {
    match plane {
        Plane::XY => "horizontal".to_string(),
        Plane::YZ => "in the plane x = const".to_string(),
        Plane::ZX => "in the plane y = const".to_string(),
        Plane::Normal(n) => format!("normal {}", fmt_point(&n)),
    }
}

fn check_vertices(name: &str, points: &[[f64; 3]], min: usize) -> Result<()> {
    if points.len() < min {
        return Err(Error::argument(
            name,
            format!("expected at least {min} points, found {}", points.len()),
        ));
    }
    for p in points {
        check_point(name, p)?;
    }
    for (k, w) in points.windows(2).enumerate() {
        if w[0] == w[1] {
            return Err(Error::argument(
                name,
                format!("points {} and {} coincide", k + 1, k + 2),
            ));
        }
    }
    Ok(())
}

/// The piece containing `t` (the last piece for `t` at or beyond the last break).
fn piece_of(breaks: &[f64], t: f64) -> usize {
    let n = breaks.len() - 1;
    match breaks.binary_search_by(|b| b.total_cmp(&t)) {
        Ok(k) => k.min(n - 1),
        Err(k) => k.saturating_sub(1).min(n - 1),
    }
}

/// Parse a list of points `x,y,z; x,y,z; ...` (metres), as given on the command line.
pub fn parse_points(text: &str, option: &str) -> Result<Vec<[f64; 3]>> {
    let mut out = Vec::new();
    for (k, part) in text.split(';').enumerate() {
        let part = part.trim();
        if part.is_empty() && k > 0 && text.trim_end().ends_with(';') {
            continue;
        }
        let nums: Vec<&str> = part.split(',').map(str::trim).collect();
        if nums.len() != 3 {
            return Err(Error::argument(option, format!("point {}: expected x,y,z (three comma-separated numbers in metres, points separated by ';'), found {part:?}", k + 1)));
        }
        let mut p = [0.0; 3];
        for (c, s) in nums.iter().enumerate() {
            p[c] = s
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    Error::argument(
                        option,
                        format!(
                            "point {}: coordinate {} is not a finite number: {s:?}",
                            k + 1,
                            ["x", "y", "z"][c]
                        ),
                    )
                })?;
        }
        out.push(p);
    }
    Ok(out)
}

/// Assert that `e` holds `x` up to `tol` (`what` says where, in the message) (test).
#[cfg(test)]
fn assert_within(e: Interval, x: f64, tol: f64, what: &dyn Fn() -> String) {
    assert!(
        e.inf() - tol <= x && x <= e.sup() + tol,
        "{}: {e:?} {x}",
        what()
    );
}

/// The waypoints of the tests of polylines and splines.
#[cfg(test)]
const WAYPOINTS: [[f64; 3]; 4] = [
    [0.0, 0.0, 1.0],
    [1.0, 0.0, 1.0],
    [1.0, 1.0, 2.0],
    [0.5, 0.5, 1.5],
];

#[cfg(test)]
mod tests {
    use super::*;

    fn check_enclosures(p: &Path) {
        let (t0, t1) = p.range();
        for k in 0..50 {
            let a = t0 + (t1 - t0) * k as f64 / 50.0;
            for w in [0.0, 1e-7, 0.01, (t1 - t0) / 7.0] {
                let b = (a + w).min(t1);
                let e = p.enclose(iv(a, b));
                assert!(e.domain.is_defined());
                for s in [0.0, 0.5, 1.0] {
                    let t = a + s * (b - a);
                    let c = p.point_f64(t);
                    let h = 1e-6;
                    let (cp, cm) = (p.point_f64((t + h).min(t1)), p.point_f64((t - h).max(t0)));
                    let span = (t + h).min(t1) - (t - h).max(t0);
                    for l in 0..3 {
                        let at = || format!("{} at {t}", p.description());
                        assert_within(e.c[l], c[l], 1e-12, &at);
                        let fd = (cp[l] - cm[l]) / span;
                        assert_within(e.dc[l], fd, 1e-5, &|| format!("{}'", at()));
                    }
                }
            }
        }
    }

    #[test]
    fn shapes_enclose_their_points_and_derivatives() {
        check_enclosures(&Path::parse("1+0.4*cos(t), 0.4*sin(t), 2", 0.0, 6.0).unwrap());
        check_enclosures(&Path::circle([1.0, 0.0, 2.0], 0.4, Plane::XY).unwrap());
        check_enclosures(
            &Path::arc(
                [0.0, 0.5, 2.0],
                0.3,
                Plane::Normal([1.0, 2.0, 3.0]),
                -1.0,
                2.0,
            )
            .unwrap(),
        );
        check_enclosures(&Path::arc([0.0, 0.5, 2.0], 0.3, Plane::ZX, 0.0, 1.0).unwrap());
        check_enclosures(&Path::segment([0.0, 0.0, 1.0], [1.0, 2.0, 2.0]).unwrap());
        check_enclosures(&Path::polyline(&WAYPOINTS).unwrap());
        check_enclosures(&Path::catmull_rom(&WAYPOINTS).unwrap());
    }

    #[test]
    fn shapes_pass_through_their_points() {
        let pts = WAYPOINTS;
        let s = Path::catmull_rom(&pts).unwrap();
        for (k, q) in pts.iter().enumerate() {
            let e = s.enclose(pt(k as f64));
            for l in 0..3 {
                assert!(e.c[l].contains(q[l]));
            }
        }
        let p = Path::polyline(&pts).unwrap();
        let (_, t1) = p.range();
        let e = p.enclose(pt(t1));
        for l in 0..3 {
            assert!(e.c[l].contains(pts[3][l]));
        }
        let n = Path::arc([0.0; 3], 1.0, Plane::Normal([0.0, 0.0, 2.0]), 0.0, 1.0).unwrap();
        let c = n.point_f64(0.7);
        assert!(c[2].abs() < 1e-15 && (c[0].hypot(c[1]) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn bad_shapes() {
        assert!(Path::segment([0.0; 3], [0.0; 3]).is_err());
        assert!(Path::polyline(&[[0.0; 3]]).is_err());
        assert!(Path::circle([0.0; 3], -1.0, Plane::XY).is_err());
        assert!(Path::arc([0.0; 3], 1.0, Plane::Normal([0.0; 3]), 0.0, 1.0).is_err());
        assert!(Path::parse("t, t, t", 1.0, 1.0)
            .unwrap_err()
            .to_string()
            .contains("empty"));
        assert!(Path::segment([0.0; 3], [1.0, 0.0, 0.0])
            .unwrap()
            .with_range(0.5, 2.0)
            .unwrap_err()
            .to_string()
            .contains("not within"));
        assert_eq!(
            Path::segment([0.0; 3], [1.0, 0.0, 0.0])
                .unwrap()
                .with_range(0.25, 0.5)
                .unwrap()
                .range(),
            (0.25, 0.5)
        );
        assert_eq!(
            parse_points("0,0,1; 1,2,3;", "--polyline").unwrap(),
            vec![[0.0, 0.0, 1.0], [1.0, 2.0, 3.0]]
        );
        assert!(parse_points("0,0; 1,2,3", "--polyline")
            .unwrap_err()
            .to_string()
            .contains("point 1"));
    }

    /// Issue 11: the full circle used to end at the double below 2 pi.
    #[test]
    fn full_circles_and_disks_cover_two_pi() {
        let two_pi = Interval::PI * pt(2.0);
        assert!(FULL_TURN >= two_pi.sup() && FULL_TURN > 2.0 * std::f64::consts::PI);
        // The smallest such double: the one below it is the double nearest 2 pi, below 2 pi.
        assert_eq!(
            f64::from_bits(FULL_TURN.to_bits() - 1),
            2.0 * std::f64::consts::PI
        );
        assert!(2.0 * std::f64::consts::PI < two_pi.sup());
        let c = Path::circle([0.0, 0.0, 2.0], 1.0, Plane::XY).unwrap();
        assert!(c.range().1 >= two_pi.sup(), "{:?}", c.range());
        let d = crate::path::Surface::disk([0.0, 0.0, 2.0], 1.0, Plane::XY).unwrap();
        assert!(d.ranges().1 .1 >= two_pi.sup(), "{:?}", d.ranges());
    }

    #[test]
    fn a_segment_with_equal_ends_blames_segment() {
        let e = Path::segment([1.0, 2.0, 3.0], [1.0, 2.0, 3.0])
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("segment:") && e.contains("coincide"), "{e}");
    }
}
