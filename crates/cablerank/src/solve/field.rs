//! Smooth scalar functions of `d` in R^3 with rigorous local enclosures, for the distance
//! searches of criterion 1 (a branch and bound over boxes in `d`).
//!
//! A [`Field3`] gives, on a box `m + [-r, r]`, enclosures of its value, gradient and
//! Hessian over the box and of its value and gradient at the centre `m` ([`LocalForm`]),
//! plus floating-point evaluations that only guide searches. Two fields are provided:
//! [`PolyField`], a [`Poly3`] through its Taylor form (the determinants of criterion 1),
//! and [`NormWeighted`], `f(d) = |d + e| p(d) - s q(d)` for polynomials `p`, `q`, an
//! interval vector `e` and an interval `s` (a tension `rho_i det M^(i) / det M` compared
//! with a limit `s`, multiplied out by `det M`).

use crate::interval::{iv, pt, Interval};
use crate::solve::poly::{
    Expansion, ExpansionOf, Fi, FloatExpansion, FloatMonomials, FloatPoly, FloatTaylor, Monomials,
    Poly3, TaylorForm, TaylorNum,
};
use std::sync::Arc;

/// Enclosures of a function on a box `m + [-r, r]`.
pub trait LocalForm {
    /// Enclosure of `f` on the box.
    fn range(&self) -> Interval;
    /// Enclosure of `grad f` on the box.
    fn grad_range(&self) -> [Interval; 3];
    /// Enclosure of the Hessian of `f` on the box.
    fn hess_range(&self) -> [[Interval; 3]; 3];
    /// Enclosure of `f(m)`.
    fn value_at_centre(&self) -> Interval;
    /// Enclosure of `grad f(m)`.
    fn grad_at_centre(&self) -> [Interval; 3];
    /// `!self.range().contains(0.0)`, possibly computed with less work.
    fn excludes_zero(&self) -> bool {
        !self.range().contains(0.0)
    }
    /// An expansion `E` and an interval `X` with `f(m + h) in E(h) + X` on the box (to which
    /// a polynomial may be added before the range is taken); `None` when there is none.
    fn quadratic_form(&self) -> Option<(&Expansion, Interval)> {
        None
    }
}

/// A floating-point prediction of a [`LocalForm`]'s range and gradient range on a box (the
/// same formulas rounded to nearest; guidance only).
#[derive(Debug, Clone)]
pub struct Prediction {
    pub range: Fi,
    pub grad: [Fi; 3],
    /// The float twin of [`LocalForm::quadratic_form`].
    pub quad: Option<(FloatExpansion, Fi)>,
}

/// A C^2 function of `d` in R^3 with rigorous enclosures.
pub trait Field3 {
    type Local: LocalForm;
    /// Enclosures on the box `m + [-r, r]` (`r` must make it contain the true box).
    fn expand(&self, m: [f64; 3], r: [f64; 3]) -> Self::Local;
    /// Enclosures on the box inside those of [`Field3::expand`] (fused multiply-adds, see
    /// [`TaylorForm::expand_fused_with`]), for exclusion tests only: not bit for bit those of
    /// `expand`. By default `expand`'s.
    fn expand_fused(&self, m: [f64; 3], r: [f64; 3]) -> Self::Local {
        self.expand(m, r)
    }
    /// Enclosure of `f` on the box `d` (meant for points and thin boxes: the witnesses).
    fn eval_box(&self, d: &[Interval; 3]) -> Interval;
    /// Floating-point value, gradient and Hessian at `x` (guidance only).
    fn eval_float(&self, x: [f64; 3]) -> (f64, [f64; 3], [[f64; 3]; 3]);
    /// Floating-point `t -> f(t u)` (guidance only).
    fn ray(&self, u: [f64; 3]) -> Box<dyn Fn(f64) -> f64 + '_>;
    /// [`Field3::ray`] along the `k`-th of the fixed directions [`ray_direction`] (the fields
    /// of polynomials keep their coefficients along them, shared by the conditions).
    fn ray_dir(&self, k: usize) -> Box<dyn Fn(f64) -> f64 + '_> {
        self.ray(ray_direction(k))
    }
    /// Floating-point prediction of `expand_fused(m, r)`'s range and gradient range (guidance
    /// only: a search may split a box the prediction says no interval test can decide);
    /// `None` when there is none, or when the predicted range surely excludes 0 (a search
    /// then uses nothing of it).
    fn predict(&self, _m: [f64; 3], _r: [f64; 3]) -> Option<Prediction> {
        None
    }
}

impl<F: Field3 + ?Sized> Field3 for &F {
    type Local = F::Local;
    fn expand(&self, m: [f64; 3], r: [f64; 3]) -> F::Local {
        (**self).expand(m, r)
    }
    fn expand_fused(&self, m: [f64; 3], r: [f64; 3]) -> F::Local {
        (**self).expand_fused(m, r)
    }
    fn eval_box(&self, d: &[Interval; 3]) -> Interval {
        (**self).eval_box(d)
    }
    fn eval_float(&self, x: [f64; 3]) -> (f64, [f64; 3], [[f64; 3]; 3]) {
        (**self).eval_float(x)
    }
    fn ray(&self, u: [f64; 3]) -> Box<dyn Fn(f64) -> f64 + '_> {
        (**self).ray(u)
    }
    fn ray_dir(&self, k: usize) -> Box<dyn Fn(f64) -> f64 + '_> {
        (**self).ray_dir(k)
    }
    fn predict(&self, m: [f64; 3], r: [f64; 3]) -> Option<Prediction> {
        (**self).predict(m, r)
    }
}

impl LocalForm for Expansion {
    fn range(&self) -> Interval {
        Expansion::range(self)
    }
    fn grad_range(&self) -> [Interval; 3] {
        Expansion::grad_range(self)
    }
    fn hess_range(&self) -> [[Interval; 3]; 3] {
        Expansion::hess_range(self)
    }
    fn value_at_centre(&self) -> Interval {
        Expansion::value_at_centre(self)
    }
    fn grad_at_centre(&self) -> [Interval; 3] {
        Expansion::grad_at_centre(self)
    }
    fn quadratic_form(&self) -> Option<(&Expansion, Interval)> {
        Some((self, pt(0.0)))
    }
}

/// How many fixed directions the floating-point ray searches use ([`ray_direction`]).
pub const RAY_DIRS: usize = 64;

/// The `k`-th of `RAY_DIRS` unit vectors spread over the sphere (a golden spiral), for the
/// floating-point ray searches (guidance).
pub fn ray_direction(k: usize) -> [f64; 3] {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let z = 1.0 - 2.0 * (k as f64 + 0.5) / RAY_DIRS as f64;
    let rr = (1.0 - z * z).sqrt();
    let th = golden * k as f64;
    [rr * th.cos(), rr * th.sin(), z]
}

/// A polynomial as a field: its Taylor form on boxes, its coefficient midpoints to guide.
#[derive(Debug, Clone)]
pub struct PolyField<'a> {
    pub p: &'a Poly3,
    tf: TaylorForm,
    fp: FloatPoly,
    ft: FloatTaylor,
    /// The coefficients along each of the directions [`ray_direction`], when first asked.
    rays: std::sync::OnceLock<Vec<Vec<f64>>>,
}

impl<'a> PolyField<'a> {
    pub fn new(p: &'a Poly3) -> PolyField<'a> {
        let tf = TaylorForm::new(p);
        let ft = FloatTaylor::new(&tf);
        PolyField {
            p,
            tf,
            fp: FloatPoly::new(p),
            ft,
            rays: std::sync::OnceLock::new(),
        }
    }
}

impl PolyField<'_> {
    /// The coefficient midpoints, to guide.
    pub fn float_poly(&self) -> &FloatPoly {
        &self.fp
    }

    /// The coefficients of `t -> p(t u)` for `u` the `k`-th [`ray_direction`] (guidance).
    fn ray_coefficients(&self, k: usize) -> &[f64] {
        let rays = self.rays.get_or_init(|| {
            (0..RAY_DIRS)
                .map(|k| self.fp.along_ray(ray_direction(k)))
                .collect()
        });
        &rays[k]
    }
}

/// `t -> sum c_k t^k` (Horner, guidance).
fn horner(c: &[f64], t: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, x| acc * t + x)
}

impl<'a> Field3 for PolyField<'a> {
    type Local = Expansion;
    fn expand(&self, m: [f64; 3], r: [f64; 3]) -> Expansion {
        self.tf.expand(m, r)
    }
    fn expand_fused(&self, m: [f64; 3], r: [f64; 3]) -> Expansion {
        self.tf.expand_fused(m, r)
    }
    fn eval_box(&self, d: &[Interval; 3]) -> Interval {
        self.p.eval_horner(d)
    }
    fn eval_float(&self, x: [f64; 3]) -> (f64, [f64; 3], [[f64; 3]; 3]) {
        self.fp.eval_all(x)
    }
    fn ray(&self, u: [f64; 3]) -> Box<dyn Fn(f64) -> f64 + '_> {
        let a = self.fp.along_ray(u);
        Box::new(move |t: f64| horner(&a, t))
    }
    fn ray_dir(&self, k: usize) -> Box<dyn Fn(f64) -> f64 + '_> {
        let a = self.ray_coefficients(k);
        Box::new(move |t: f64| horner(a, t))
    }
    fn predict(&self, m: [f64; 3], r: [f64; 3]) -> Option<Prediction> {
        let ex = self
            .ft
            .expand_fused_with(&FloatMonomials::without_centre(m, r));
        Some(Prediction {
            range: ex.range(),
            grad: ex.grad_range(),
            quad: Some((ex, Fi::point(0.0))),
        })
    }
}

/// `f(d) = |d + e| p(d) - s q(d)`: `e` an interval vector (the field is enclosed for every
/// real `e` in it), `s` an interval. Smooth where `d + e != 0`; on boxes that reach
/// `d = -e` the derivative enclosures are unbounded (never wrong).
#[derive(Debug, Clone)]
pub struct NormWeighted<'a> {
    pub p: Arc<PolyField<'a>>,
    pub q: Arc<PolyField<'a>>,
    pub e: [Interval; 3],
    pub s: Interval,
    e_mid: [f64; 3],
    s_mid: f64,
}

impl<'a> NormWeighted<'a> {
    pub fn new(p: &'a Poly3, q: &'a Poly3, e: [Interval; 3], s: Interval) -> NormWeighted<'a> {
        let (p, q) = (PolyField::new(p), PolyField::new(q));
        NormWeighted::with_fields(Arc::new(p), Arc::new(q), e, s)
    }

    /// [`NormWeighted::new`] from the fields of `p` and `q`, which the fields of other
    /// conditions may share (their Taylor forms and their coefficients along the rays).
    pub fn with_fields(
        p: Arc<PolyField<'a>>,
        q: Arc<PolyField<'a>>,
        e: [Interval; 3],
        s: Interval,
    ) -> NormWeighted<'a> {
        NormWeighted {
            p,
            q,
            e,
            s,
            e_mid: [e[0].mid(), e[1].mid(), e[2].mid()],
            s_mid: s.mid(),
        }
    }
}

/// The enclosures of a [`NormWeighted`] field on a box, each computed when first asked
/// (most boxes are decided by the range alone).
#[derive(Debug, Clone)]
pub struct NormWeightedLocal {
    ep: Expansion,
    eq: Expansion,
    s: Interval,
    r: [f64; 3],
    /// `d + e` on the box and at the centre, `|d + e|` on the box; `(d + e) / |d + e|` on the
    /// box, and `|d + e|` and `(d + e) / |d + e|` at the centre, when first asked
    /// ([`norm_and_unit`]'s formulas).
    v: [Interval; 3],
    v_c: [Interval; 3],
    rho: Interval,
    u: std::cell::OnceCell<[Interval; 3]>,
    centre: std::cell::OnceCell<(Interval, [Interval; 3])>,
    /// `p` on the box, and the natural enclosure of `f`.
    pv: std::cell::OnceCell<Interval>,
    natural: std::cell::OnceCell<Interval>,
    /// The paired form of `f` ([`paired_form`]).
    paired: std::cell::OnceCell<Paired<Interval>>,
    grad: std::cell::OnceCell<[Interval; 3]>,
}

/// The second-order form of `f = rho p - s q` on the box `m + h`, `|h_l| <= r_l`
/// (`rho = |d + e|`), generic over the arithmetic: with `rho(m + h) = rho(m) + u(xi) . h`
/// (mean value, `u` the unit vector over the box) and `p(m + h) = p_0 + (p(m + h) - p_0)`
/// (`p_0` the constant of `ep`),
/// `f = [rho(m) p - s q](m + h) + (u p_0) . h + (u . h)(p(m + h) - p_0)`: the bracket and
/// the second term are one expansion (`rho(m) p - s q`, its coefficients combined, `u_l p_0`
/// added to those of `h_l`), the last term is `(sum u_l [-r_l, r_l]) (p(box) - p_0)`.
fn paired_form<T: TaylorNum + std::ops::Sub<Output = T>>(
    ep: &ExpansionOf<T>,
    eq: &ExpansionOf<T>,
    pv: T,
    rho_c: T,
    u: &[T; 3],
    neg_s: T,
    r: [f64; 3],
) -> Paired<T> {
    let p0 = ep.constant();
    let mut cl = ep.combination(rho_c, eq, neg_s);
    cl.add_linear(std::array::from_fn(|l| u[l] * p0));
    let uh = u[0] * T::sym(r[0]) + u[1] * T::sym(r[1]) + u[2] * T::sym(r[2]);
    let extra = uh * (pv - p0);
    let range = cl.range() + extra;
    Paired { cl, extra, range }
}

/// The result of [`paired_form`]: `f in cl(h) + extra` on the box (`cl` the expansion of
/// `rho(m) p - s q` with the linear terms of `rho`), and that range.
#[derive(Debug, Clone)]
struct Paired<T> {
    cl: ExpansionOf<T>,
    extra: T,
    range: T,
}

impl NormWeightedLocal {
    fn u(&self) -> [Interval; 3] {
        *self.u.get_or_init(|| unit(&self.v, self.rho))
    }
    fn rho_c(&self) -> Interval {
        self.centre().0
    }
    fn centre(&self) -> (Interval, [Interval; 3]) {
        *self.centre.get_or_init(|| norm_and_unit(&self.v_c))
    }
    fn pv(&self) -> Interval {
        *self.pv.get_or_init(|| self.ep.range())
    }
    /// The natural enclosure of `f` on the box.
    fn natural(&self) -> Interval {
        *self
            .natural
            .get_or_init(|| self.rho * self.pv() - self.s * self.eq.range())
    }
    fn paired(&self) -> &Paired<Interval> {
        self.paired.get_or_init(|| {
            paired_form(
                &self.ep,
                &self.eq,
                self.pv(),
                self.rho_c(),
                &self.u(),
                -self.s,
                self.r,
            )
        })
    }
}

impl LocalForm for NormWeightedLocal {
    fn excludes_zero(&self) -> bool {
        // `range` is the natural enclosure intersected with another: when the natural one
        // excludes 0, so does `range`, and the gradient need not be computed.
        // The paired form is tried before the mean-value form, which needs the gradient.
        !self.natural().contains(0.0)
            || !self.paired().range.contains(0.0)
            || !self.range().contains(0.0)
    }
    fn range(&self) -> Interval {
        // Two enclosures of f on the box, both valid: the natural one and the mean-value
        // form f(m) + grad f(box) . (box - m).
        let natural = self.natural();
        let g = self.grad_range();
        let mut mv = self.value_at_centre();
        for l in 0..3 {
            mv += g[l] * iv(-self.r[l], self.r[l]);
        }
        let inter = natural.intersection(mv);
        if inter.is_empty() {
            natural
        } else {
            inter
        }
    }
    fn grad_range(&self) -> [Interval; 3] {
        *self.grad.get_or_init(|| {
            // grad f = u p + rho grad p - s grad q   (grad rho = u)
            let (pv, pg, qg) = (self.pv(), self.ep.grad_range(), self.eq.grad_range());
            let u = self.u();
            std::array::from_fn(|l| u[l] * pv + self.rho * pg[l] - self.s * qg[l])
        })
    }
    fn hess_range(&self) -> [[Interval; 3]; 3] {
        // Hess f = (I - u u^T)/rho p + u grad p^T + grad p u^T + rho Hess p - s Hess q
        let (pv, pg, ph) = (self.pv(), self.ep.grad_range(), self.ep.hess_range());
        let qh = self.eq.hess_range();
        let (u, rho) = (self.u(), self.rho);
        // Symmetric: the entries below the diagonal are those above (the same formula).
        let mut hs = [[pt(0.0); 3]; 3];
        for l in 0..3 {
            for k in l..3 {
                let delta = if l == k { pt(1.0) } else { pt(0.0) };
                hs[l][k] =
                    (delta - u[l] * u[k]) / rho * pv + u[l] * pg[k] + pg[l] * u[k] + rho * ph[l][k]
                        - self.s * qh[l][k];
                hs[k][l] = hs[l][k];
            }
        }
        hs
    }
    fn value_at_centre(&self) -> Interval {
        self.rho_c() * self.ep.value_at_centre() - self.s * self.eq.value_at_centre()
    }
    fn quadratic_form(&self) -> Option<(&Expansion, Interval)> {
        let p = self.paired();
        Some((&p.cl, p.extra))
    }
    fn grad_at_centre(&self) -> [Interval; 3] {
        let (pvc, pgc) = (self.ep.value_at_centre(), self.ep.grad_at_centre());
        let qgc = self.eq.grad_at_centre();
        let (rho_c, u_c) = self.centre();
        std::array::from_fn(|l| u_c[l] * pvc + rho_c * pgc[l] - self.s * qgc[l])
    }
}

/// `(rho, u)` with `rho = |v|` and `u = v / rho`, enclosed.
fn norm_and_unit(v: &[Interval; 3]) -> (Interval, [Interval; 3]) {
    let rho = norm(v);
    (rho, unit(v, rho))
}

/// `|v|`, enclosed.
fn norm(v: &[Interval; 3]) -> Interval {
    (v[0].sqr() + v[1].sqr() + v[2].sqr()).sqrt()
}

/// `v / rho`, enclosed.
fn unit(v: &[Interval; 3], rho: Interval) -> [Interval; 3] {
    [v[0] / rho, v[1] / rho, v[2] / rho]
}

/// The float twin of [`norm_and_unit`]; `None` when the norm may vanish.
fn norm_and_unit_float(v: [Fi; 3]) -> Option<(Fi, [Fi; 3])> {
    let rho = (v[0].sqr() + v[1].sqr() + v[2].sqr()).sqrt();
    Some((
        rho,
        [
            v[0].checked_div(rho)?,
            v[1].checked_div(rho)?,
            v[2].checked_div(rho)?,
        ],
    ))
}

impl<'a> NormWeighted<'a> {
    /// [`Field3::expand`], or [`Field3::expand_fused`] with `fused`.
    fn expand_local(&self, m: [f64; 3], r: [f64; 3], fused: bool) -> NormWeightedLocal {
        let bx = [
            pt(m[0]) + iv(-r[0], r[0]),
            pt(m[1]) + iv(-r[1], r[1]),
            pt(m[2]) + iv(-r[2], r[2]),
        ];
        let v = self.shifted(&bx);
        let v_c = self.shifted(&[pt(m[0]), pt(m[1]), pt(m[2])]);
        // One set of monomials for both polynomials (the same box); the fused expansions do
        // without the centre's.
        let mo = if fused {
            Monomials::without_centre(m, r)
        } else {
            Monomials::new(m, r)
        };
        let expand = |tf: &TaylorForm| {
            if fused {
                tf.expand_fused_with(&mo)
            } else {
                tf.expand_with(&mo)
            }
        };
        NormWeightedLocal {
            ep: expand(&self.p.tf),
            eq: expand(&self.q.tf),
            s: self.s,
            r,
            v,
            v_c,
            rho: norm(&v),
            u: std::cell::OnceCell::new(),
            centre: std::cell::OnceCell::new(),
            pv: std::cell::OnceCell::new(),
            natural: std::cell::OnceCell::new(),
            paired: std::cell::OnceCell::new(),
            grad: std::cell::OnceCell::new(),
        }
    }

    fn shifted(&self, d: &[Interval; 3]) -> [Interval; 3] {
        [d[0] + self.e[0], d[1] + self.e[1], d[2] + self.e[2]]
    }
}

impl<'a> Field3 for NormWeighted<'a> {
    type Local = NormWeightedLocal;

    fn expand(&self, m: [f64; 3], r: [f64; 3]) -> NormWeightedLocal {
        self.expand_local(m, r, false)
    }

    fn expand_fused(&self, m: [f64; 3], r: [f64; 3]) -> NormWeightedLocal {
        self.expand_local(m, r, true)
    }

    fn eval_box(&self, d: &[Interval; 3]) -> Interval {
        let (rho, _) = norm_and_unit(&self.shifted(d));
        rho * self.p.p.eval_horner(d) - self.s * self.q.p.eval_horner(d)
    }

    fn eval_float(&self, x: [f64; 3]) -> (f64, [f64; 3], [[f64; 3]; 3]) {
        let (pv, pg, ph) = self.p.eval_float(x);
        let (qv, qg, qh) = self.q.eval_float(x);
        let v = [
            x[0] + self.e_mid[0],
            x[1] + self.e_mid[1],
            x[2] + self.e_mid[2],
        ];
        let rho = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        let u = [v[0] / rho, v[1] / rho, v[2] / rho];
        let s = self.s_mid;
        let g = std::array::from_fn(|l| u[l] * pv + rho * pg[l] - s * qg[l]);
        let h = std::array::from_fn(|l| {
            std::array::from_fn(|k| {
                let delta = if l == k { 1.0 } else { 0.0 };
                (delta - u[l] * u[k]) / rho * pv + u[l] * pg[k] + pg[l] * u[k] + rho * ph[l][k]
                    - s * qh[l][k]
            })
        });
        (rho * pv - s * qv, g, h)
    }

    fn predict(&self, m: [f64; 3], r: [f64; 3]) -> Option<Prediction> {
        self.predict_where(m, r, true)
    }

    fn ray(&self, u: [f64; 3]) -> Box<dyn Fn(f64) -> f64 + '_> {
        let (a, b) = (self.p.fp.along_ray(u), self.q.fp.along_ray(u));
        self.ray_with(u, a, b)
    }

    fn ray_dir(&self, k: usize) -> Box<dyn Fn(f64) -> f64 + '_> {
        let (a, b) = (self.p.ray_coefficients(k), self.q.ray_coefficients(k));
        self.ray_with(ray_direction(k), a, b)
    }
}

impl NormWeighted<'_> {
    /// `t -> |t u + e| p(t u) - s q(t u)` from the coefficients `a` of `p` and `b` of `q`
    /// along `u` (guidance).
    fn ray_with<'s, C: AsRef<[f64]> + 's>(
        &self,
        u: [f64; 3],
        a: C,
        b: C,
    ) -> Box<dyn Fn(f64) -> f64 + 's> {
        let (e, s) = (self.e_mid, self.s_mid);
        Box::new(move |t: f64| {
            let v = [t * u[0] + e[0], t * u[1] + e[1], t * u[2] + e[2]];
            (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() * horner(a.as_ref(), t)
                - s * horner(b.as_ref(), t)
        })
    }
}

impl NormWeighted<'_> {
    /// [`Field3::predict`]; with `undecided`, `None` as soon as the natural enclosure
    /// excludes 0 (the predicted range lies inside it, so it excludes 0 too: a prediction the
    /// search does not use, see [`Field3::predict`]).
    pub(crate) fn predict_where(
        &self,
        m: [f64; 3],
        r: [f64; 3],
        undecided: bool,
    ) -> Option<Prediction> {
        // The formulas of `expand_fused` and of `NormWeightedLocal::range`/`grad_range`, in
        // floats.
        let mo = FloatMonomials::without_centre(m, r);
        let (ep, eq) = (
            self.p.ft.expand_fused_with(&mo),
            self.q.ft.expand_fused_with(&mo),
        );
        let (rho, u) = norm_and_unit_float(std::array::from_fn(|l| {
            Fi::point(m[l] + self.e_mid[l]) + Fi::sym(r[l])
        }))?;
        let (rho_c, _) =
            norm_and_unit_float(std::array::from_fn(|l| Fi::point(m[l] + self.e_mid[l])))?;
        let s = self.s_mid;
        let pv: Fi = ep.range();
        let natural = rho * pv - eq.range().scale(s);
        if undecided && (natural.lo > 0.0 || natural.hi < 0.0) {
            return None;
        }
        let (pg, qg) = (ep.grad_range(), eq.grad_range());
        let grad: [Fi; 3] = std::array::from_fn(|l| u[l] * pv + rho * pg[l] - qg[l].scale(s));
        let paired = paired_form(&ep, &eq, pv, rho_c, &u, Fi::point(-s), r);
        let mut mv = rho_c * ep.value_at_centre() - eq.value_at_centre().scale(s);
        for l in 0..3 {
            mv = mv + grad[l] * Fi::sym(r[l]);
        }
        let range = natural.intersection(mv).unwrap_or(natural);
        let range = range.intersection(paired.range).unwrap_or(range);
        Some(Prediction {
            range,
            grad,
            quad: Some((paired.cl, paired.extra)),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wide(x: Interval, eps: f64) -> Interval {
        iv(x.inf() - eps, x.sup() + eps)
    }

    fn sample_polys() -> (Poly3, Poly3) {
        let mut p = Poly3::zero(3);
        let mut q = Poly3::zero(3);
        for (n, c) in p.coefficients_mut().iter_mut().enumerate() {
            *c = pt(((n * 7 % 5) as f64 - 2.0) * 0.3);
        }
        for (n, c) in q.coefficients_mut().iter_mut().enumerate() {
            *c = pt(((n * 3 % 7) as f64 - 3.0) * 0.2);
        }
        (p, q)
    }

    /// The floating-point predictions (guidance) agree with the interval enclosures they
    /// stand for, to rounding, for both fields, on boxes near and far from the centre.
    #[test]
    fn predictions_agree_with_the_interval_enclosures() {
        let (p, q) = sample_polys();
        let nw = NormWeighted::new(&p, &q, [pt(0.4), pt(-1.1), pt(2.0)], pt(0.7));
        let pf = PolyField::new(&p);
        let close = |f: Fi, x: Interval| {
            let scale = 1.0 + x.mag();
            (f.lo - x.inf()).abs() <= 1e-12 * scale && (f.hi - x.sup()).abs() <= 1e-12 * scale
        };
        for (m, r) in [
            ([0.2, -0.1, 0.3], [0.05, 0.08, 0.03]),
            ([1.5, 0.7, -2.0], [0.6, 0.2, 0.9]),
            ([-0.01, 0.02, 0.0], [1e-4, 3e-5, 2e-4]),
        ] {
            let loc = nw.expand(m, r);
            let pr = nw.predict_where(m, r, false).unwrap();
            // The prediction stands for the range intersected with the paired form.
            let paired = loc.paired().range;
            let range = loc.range().intersection(paired);
            assert!(close(pr.range, range), "{pr:?} {range:?}");
            for l in 0..3 {
                assert!(close(pr.grad[l], loc.grad_range()[l]));
            }
            assert_eq!(
                loc.excludes_zero(),
                !loc.range().contains(0.0) || !paired.contains(0.0)
            );
            let (fe, fx) = pr.quad.unwrap();
            let (e, x) = loc.quadratic_form().unwrap();
            assert!(close(fe.range() + fx, e.range() + x));
            let ex = pf.expand(m, r);
            let pr = pf.predict(m, r).unwrap();
            assert!(close(pr.range, ex.range()));
            for l in 0..3 {
                assert!(close(pr.grad[l], ex.grad_range()[l]));
            }
        }
    }

    /// The box enclosures of `|d + e| p - s q` contain dense floating-point samples of the
    /// value and of finite-difference derivatives.
    #[test]
    fn norm_weighted_enclosures_contain_samples() {
        let (p, q) = sample_polys();
        let e = [pt(0.4), pt(-1.1), pt(2.0)];
        let f = NormWeighted::new(&p, &q, e, pt(0.7));
        let m = [0.2, -0.1, 0.3];
        let r = [0.05, 0.08, 0.03];
        let loc = f.expand(m, r);
        let fl = |x: [f64; 3]| f.eval_float(x).0;
        // The quadratic form with the ball term of test (a'), `f + mu (|d|^2 - b^2)`.
        let (mu, b) = (-3.0, 0.35);
        let (e, x) = loc.quadratic_form().unwrap();
        let mut e = e.clone();
        e.add_ball(pt(mu), m, b);
        let ball = e.range() + x;
        for k in 0..200 {
            let t = k as f64 * 0.618;
            let x = [
                m[0] + r[0] * (t.sin()),
                m[1] + r[1] * ((1.3 * t).cos()),
                m[2] + r[2] * ((0.7 * t).sin()),
            ];
            let (v, g, h) = f.eval_float(x);
            assert!(
                wide(loc.range(), 1e-12).contains(v),
                "{v} {:?}",
                loc.range()
            );
            // the float derivatives against finite differences
            let eps = 1e-6;
            for l in 0..3 {
                let mut xp = x;
                xp[l] += eps;
                let mut xm = x;
                xm[l] -= eps;
                let fd = (fl(xp) - fl(xm)) / (2.0 * eps);
                assert!(
                    (fd - g[l]).abs() < 1e-6 * (1.0 + g[l].abs()),
                    "{fd} {}",
                    g[l]
                );
                assert!(wide(loc.grad_range()[l], 1e-9).contains(g[l]));
                assert!(wide(loc.paired().range, 1e-12).contains(v));
                let d2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
                assert!(wide(ball, 1e-12).contains(v + mu * (d2 - b * b)));
                for kk in 0..3 {
                    assert!(wide(loc.hess_range()[l][kk], 1e-9).contains(h[l][kk]));
                }
            }
        }
        let (v, g, _) = f.eval_float(m);
        assert!(wide(loc.value_at_centre(), 1e-12).contains(v));
        for l in 0..3 {
            assert!(wide(loc.grad_at_centre()[l], 1e-12).contains(g[l]));
        }
        assert!(wide(f.eval_box(&[pt(m[0]), pt(m[1]), pt(m[2])]), 1e-12).contains(v));
        let ray = f.ray([0.6, 0.0, 0.8]);
        assert!((ray(0.5) - fl([0.3, 0.0, 0.4])).abs() < 1e-12);
    }
}
