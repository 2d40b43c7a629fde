//! The distance problem of criterion 1: `min |d|` subject to `p(d) = 0` for one condition
//! (a determinant, or a tension against its limit), its floating-point guesses and their
//! certificates (a sign change on a short segment), and the branch and bound
//! ([`ZeroSetDistance`], [`zero_set_distance`]).

use super::*;

/// `min |d|` subject to `p(d) = 0`, for the branch and bound (`p` any [`Field3`]: a
/// determinant, or a tension compared with its limit).
pub(crate) struct ZeroSetDistance<F: Field3> {
    pub(crate) p: F,
    pub(crate) c0: [f64; 3],
    /// Boxes narrower than this are final.
    pub(crate) final_width: f64,
}

/// Enclosure of `d = w - c0` for a world point `w`.
fn offset(w: [f64; 3], c0: [f64; 3]) -> [Interval; 3] {
    [
        pt(w[0]) - pt(c0[0]),
        pt(w[1]) - pt(c0[1]),
        pt(w[2]) - pt(c0[2]),
    ]
}

fn norm_sup(d: &[Interval; 3]) -> f64 {
    (d[0].sqr() + d[1].sqr() + d[2].sqr()).sqrt().sup()
}

impl<F: Field3> ZeroSetDistance<F> {
    /// Try to prove a sign change of `p` on a short segment through the world point
    /// `c0 + d`, across the zero set along `dir` (normalised inside). Returns the upper bound
    /// of the distance and the witness.
    fn sign_change_witness(
        &self,
        d: [f64; 3],
        dir: [f64; 3],
        scale: f64,
    ) -> Option<(f64, Witness)> {
        let n = (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]).sqrt();
        if !(n > 0.0) || !n.is_finite() {
            return None;
        }
        let u = [dir[0] / n, dir[1] / n, dir[2] / n];
        let mut eps = scale;
        for _ in 0..24 {
            let a = [
                self.c0[0] + d[0] - eps * u[0],
                self.c0[1] + d[1] - eps * u[1],
                self.c0[2] + d[2] - eps * u[2],
            ];
            let b = [
                self.c0[0] + d[0] + eps * u[0],
                self.c0[1] + d[1] + eps * u[1],
                self.c0[2] + d[2] + eps * u[2],
            ];
            // Floating point first: intervals can prove opposite signs only where the
            // floats have them too (but for a value within rounding of 0, which intervals
            // cannot sign either), so the ends where they agree are not evaluated.
            let fa = self
                .p
                .eval_float([a[0] - self.c0[0], a[1] - self.c0[1], a[2] - self.c0[2]])
                .0;
            let fb = self
                .p
                .eval_float([b[0] - self.c0[0], b[1] - self.c0[1], b[2] - self.c0[2]])
                .0;
            if !(fa * fb < 0.0) {
                eps *= 4.0;
                continue;
            }
            let (da, db) = (offset(a, self.c0), offset(b, self.c0));
            // Proof: p has opposite proven signs at the ends; p is continuous, so it
            // vanishes on the segment, all of whose points are within max(|a|,|b|) of c0.
            if let (Some(sa), Some(sb)) = (sign(self.p.eval_box(&da)), sign(self.p.eval_box(&db))) {
                if sa != sb {
                    let hi = norm_sup(&da).max(norm_sup(&db));
                    return Some((hi, Witness::SignChange { ends: [a, b] }));
                }
                // Same sign on both sides: maybe a tangential zero; widening won't help much
                // but a larger step may jump a thin layer.
            }
            eps *= 4.0;
        }
        None
    }

    /// Floating-point guess of the nearest zero (guidance only), and its certificate.
    pub(crate) fn initial_witness(&self, rmax: f64, tol: f64) -> Option<(f64, Witness)> {
        let cands = self.ray_candidates(rmax);
        let mut best: Option<(f64, Witness)> = None;
        for &(_, x) in &cands {
            if let Some((h, w)) = self.certify_near(x, tol) {
                if best.as_ref().map(|b| h < b.0).unwrap_or(true) {
                    best = Some((h, w));
                }
            }
        }
        best
    }

    /// The first zeros of `p` along 64 rays from `c0` up to `rmax`, in floating point
    /// (guidance only): the `RAY_CANDIDATES` nearest, `(t, d)` by increasing `t`, `d` the
    /// offset of the zero. Each ray is sampled for its first bracket; the brackets are refined
    /// (bisection, [`bisect_sign`]) nearest first, until the next one starts beyond the last
    /// candidate kept (its zero cannot be nearer): the candidates of refining every ray, bit
    /// for bit (but for ties), with a few rays refined instead of all.
    pub(crate) fn ray_candidates(&self, rmax: f64) -> Vec<(f64, [f64; 3])> {
        let nsamp = 48;
        let mut brackets: Vec<(Bracket, usize)> = Vec::new();
        for k in 0..RAY_DIRS {
            if let Some(b) = first_bracket(self.p.ray_dir(k), rmax, nsamp) {
                brackets.push((b, k));
            }
        }
        brackets.sort_by(|a, b| a.0.lo.total_cmp(&b.0.lo));
        let mut cands: Vec<(f64, [f64; 3])> = Vec::with_capacity(RAY_CANDIDATES + 1);
        for (b, k) in brackets {
            if cands.len() == RAY_CANDIDATES && b.lo > cands[RAY_CANDIDATES - 1].0 {
                break;
            }
            let u = ray_direction(k);
            let t = bisect_sign(self.p.ray_dir(k), b.lo, b.hi, b.f_lo, 56);
            cands.push((t, [t * u[0], t * u[1], t * u[2]]));
            cands.sort_by(|a, b| a.0.total_cmp(&b.0));
            cands.truncate(RAY_CANDIDATES);
        }
        cands
    }

    /// The certificate of a floating-point guess `x` (offset from `c0`) of a zero: a proven
    /// sign change across the zero set near the guess polished to the nearest Lagrange point,
    /// and near `x` itself; the better of the two.
    pub(crate) fn certify_near(&self, x: [f64; 3], tol: f64) -> Option<(f64, Witness)> {
        let mut best: Option<(f64, Witness)> = None;
        let polished = polish_kkt(&self.p, x).unwrap_or(x);
        for pnt in [polished, x] {
            let g = self.p.eval_float(pnt).1;
            let dir = if g.iter().all(|v| v.is_finite()) && g != [0.0; 3] {
                g
            } else {
                pnt
            };
            let scale = (tol * 0.05).max(1e-14 * (1.0 + norm(pnt)));
            if let Some((h, w)) = self.sign_change_witness(pnt, dir, scale) {
                if best.as_ref().map(|b| h < b.0).unwrap_or(true) {
                    best = Some((h, w));
                }
            }
        }
        best
    }
}

impl<F: Field3> ZeroSetDistance<F> {
    /// A certified upper bound below `t_max` on the distance from `c0` to the zero set, found
    /// cheaply (floating point proposes, intervals prove the sign change): the first zero on
    /// the ray from `c0` down the gradient of `|p|` (searched to `2 t_max`) and the
    /// first-order estimate `-p grad p / |grad p|^2`, each polished to the nearest Lagrange
    /// point and tried as is. `None` says nothing about the distance (no candidate was proven
    /// below `t_max`).
    pub(crate) fn zero_within(&self, t_max: f64, tol: f64) -> Option<f64> {
        let (v, g, _) = self.p.eval_float([0.0; 3]);
        let gg = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
        if !(gg > 0.0 && gg.is_finite() && v.is_finite() && v != 0.0 && t_max > 0.0) {
            return None;
        }
        let s = -v.signum() / gg.sqrt();
        let u = [g[0] * s, g[1] * s, g[2] * s];
        let mut starts: Vec<[f64; 3]> = Vec::with_capacity(2);
        if let Some(t) = first_sign_change(self.p.ray(u), 2.0 * t_max, 24, 52) {
            starts.push([t * u[0], t * u[1], t * u[2]]);
        }
        starts.push([-v * g[0] / gg, -v * g[1] / gg, -v * g[2] / gg]);
        let try_point = |pnt: [f64; 3]| -> Option<f64> {
            if !(norm(pnt) < t_max) {
                return None;
            }
            let g = self.p.eval_float(pnt).1;
            let dir = if g.iter().all(|v| v.is_finite()) && g != [0.0; 3] {
                g
            } else {
                pnt
            };
            let scale = (tol * 0.05).max(1e-14 * (1.0 + norm(pnt)));
            self.sign_change_witness(pnt, dir, scale)
                .map(|(h, _)| h)
                .filter(|&h| h < t_max)
        };
        for x in starts {
            let polished = polish_kkt(&self.p, x);
            if let Some(h) = polished.and_then(try_point).or_else(|| try_point(x)) {
                return Some(h);
            }
        }
        None
    }
}

fn norm(x: [f64; 3]) -> f64 {
    (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt()
}

/// Newton on the Lagrange system `d - l grad p(d) = 0, p(d) = 0` in floating point
/// (guidance only).
pub(crate) fn polish_kkt<F: Field3>(p: &F, x0: [f64; 3]) -> Option<[f64; 3]> {
    let mut x = x0;
    let g = p.eval_float(x).1;
    let gg = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
    if !(gg > 0.0) {
        return None;
    }
    let mut l = (x[0] * g[0] + x[1] * g[1] + x[2] * g[2]) / gg;
    for _ in 0..40 {
        let (v, g, h) = p.eval_float(x);
        let f = [x[0] - l * g[0], x[1] - l * g[1], x[2] - l * g[2], v];
        let mut j = vec![vec![0.0; 4]; 4];
        for r in 0..3 {
            for c in 0..3 {
                j[r][c] = if r == c { 1.0 } else { 0.0 } - l * h[r][c];
            }
            j[r][3] = -g[r];
            j[3][r] = g[r];
        }
        let inv = crate::interval::float_inverse(&j)?;
        let mut step = [0.0; 4];
        for r in 0..4 {
            step[r] = (0..4).map(|c| inv[r][c] * f[c]).sum();
        }
        x = [x[0] - step[0], x[1] - step[1], x[2] - step[2]];
        l -= step[3];
        if !x.iter().all(|v| v.is_finite()) {
            return None;
        }
        if norm([step[0], step[1], step[2]]) <= 1e-15 * (1.0 + norm(x)) {
            break;
        }
    }
    // Accept only a point that moved little relative to the start: the aim is the nearest
    // zero, not some other critical point.
    if norm([x[0] - x0[0], x[1] - x0[1], x[2] - x0[2]]) <= 0.5 * norm(x0).max(1e-12) {
        Some(x)
    } else {
        None
    }
}

/// Half-widths `r` with `[m - r, m + r]` containing each component.
fn radii(b: &IBox, m: &[f64]) -> [f64; 3] {
    let mut r = [0.0; 3];
    for l in 0..3 {
        let x = b.0[l];
        r[l] = (pt(m[l]) - pt(x.inf()))
            .sup()
            .max((pt(x.sup()) - pt(m[l])).sup());
    }
    r
}

/// Intersect with the ball `|d| <= ub`. `None` if empty.
fn clip_to_ball(b: &IBox, ub: f64) -> Option<IBox> {
    let mut out = b.clone();
    // `mig` of a component is the same after its intersection with `[-a, a]` (when not
    // empty), so the squares are those of `b`'s components, computed once (when first
    // needed), with `ub^2`.
    let squares = std::cell::OnceCell::new();
    let squares = || -> &(Interval, [Interval; 3]) {
        squares.get_or_init(|| {
            let m2 = std::array::from_fn(|k| pt(b.0[k].mig()).sqr());
            (pt(ub).sqr(), m2)
        })
    };
    // Floating point says which components the clipping leaves as they are: where
    // `mag_l^2 + sum_(k != l) mig_k^2` is below `ub^2` by far more than its rounding, the
    // bound `a` below is at least `mag_l` (it encloses the square root from above), so the
    // intersection would return the component itself. Skipping it changes no bit.
    let mig2: [f64; 3] = std::array::from_fn(|k| {
        let v = b.0[k].mig();
        v * v
    });
    let room = ub * ub * (1.0 - 1e-12);
    for l in 0..3 {
        let mag = b.0[l].mag();
        let others: f64 = (0..3).filter(|&k| k != l).map(|k| mig2[k]).sum();
        if mag * mag + others < room {
            continue;
        }
        let (u2, m2) = squares();
        let mut s = *u2;
        for k in 0..3 {
            if k != l {
                s -= m2[k];
            }
        }
        if s.sup() < 0.0 {
            return None;
        }
        let a = pt(s.sup()).sqrt().sup();
        out.0[l] = out.0[l].intersection(iv(-a, a));
        if out.0[l].is_empty() {
            return None;
        }
    }
    Some(out)
}

/// An enclosure of the multiplier `l` of every Fritz-John point `d = l grad p(d)` in the
/// box `b` at which `grad p(d)` lies in `g` (`gg` encloses `|g|^2`, with `gg > 0`): the
/// quotient `d . grad p / |grad p|^2`, intersected with `|l| = |d| / |grad p(d)|` signed as
/// `d . grad p(d) = l |grad p(d)|^2`. The second is often much tighter on a box far from
/// `c0`, where the quotient multiplies the gradient's spread; both enclose every such `l`,
/// so does their intersection (an empty one, impossible for a real point, falls back to the
/// quotient).
fn multiplier(b: &IBox, g: &IVec3, gg: Interval) -> Interval {
    let x: IVec3 = [b.0[0], b.0[1], b.0[2]];
    let dg = dot3(&x, g);
    let quotient = dg / gg;
    let mag = iv(b.min_norm(), b.max_norm()) / gg.sqrt();
    let signed = if dg.inf() > 0.0 {
        mag
    } else if dg.sup() < 0.0 {
        -mag
    } else {
        mag.convex_hull(-mag)
    };
    match quotient.intersection(signed) {
        l if l.is_empty() => quotient,
        l => l,
    }
}

/// The component to bisect (guidance: any choice covers the box): of those at least
/// `SPLIT_WIDTH` times as wide as the widest, the one whose centre is farthest from `c0`,
/// i.e. nearest the radial direction. A box that sticks out of the ball of the incumbent is
/// then cut across the sphere, so that its outer half is clipped to the ball or dropped
/// ([`clip_to_ball`]) and its inner half lies farther inside (6% fewer boxes for the
/// ranking with limits at (0,1,2) than the widest component alone).
fn split_axis(b: &IBox) -> usize {
    let k = b.widest();
    let w = b.0[k].wid();
    let mut best = k;
    let mut far = b.0[k].mid().abs();
    for (l, x) in b.0.iter().enumerate() {
        if x.wid() >= SPLIT_WIDTH * w && x.mid().abs() > far {
            far = x.mid().abs();
            best = l;
        }
    }
    best
}

/// See [`split_axis`].
const SPLIT_WIDTH: f64 = 0.8;

/// How many ray zeros [`ZeroSetDistance::ray_candidates`] returns.
const RAY_CANDIDATES: usize = 2;

/// The relative margin by which a predicted enclosure must contain 0 for the prediction to
/// count: far above the rounding of the formulas (about 1e-16 of their terms), so that the
/// interval tests the prediction stands for fail too (the box sequence is the one the
/// interval tests alone give); a wrong prediction would only cost boxes.
const PREDICT_MARGIN: f64 = 1e-9;

/// The relative margin by which the predicted range of test (a') must exclude 0 for its
/// multiplier to be tried with intervals (a failed try only costs the evaluation).
const BALL_MARGIN: f64 = 1e-6;

impl<F: Field3> ZeroSetDistance<F> {
    /// Floating point's guidance for the box `b` (centre `m`, half-widths `r`, width `w`)
    /// within the ball of radius `ub`: `split` when it predicts what `process` would conclude
    /// after evaluating the box with intervals (neither test (a), (a') nor (b) discards it, it
    /// is wider than final and too wide for Krawczyk, so it is split), and the multiplier `mu`
    /// of test (a') predicted to succeed, if any.
    fn guide(&self, b: &IBox, m: [f64; 3], r: [f64; 3], w: f64, ub: f64) -> Guide {
        let none = Guide::NONE;
        let Some(f) = self.p.predict(m, r) else {
            return none;
        };
        if !f.range.surely_contains_zero(PREDICT_MARGIN) {
            return none;
        }
        let mu = f
            .quad
            .as_ref()
            .and_then(|(e, x)| ball_multiplier(e, *x, m, r, ub));
        let undecided = Guide {
            split: false,
            mu,
            zero_in_range: true,
        };
        if mu.is_some() || w <= self.final_width || w <= 0.125 * norm(m).max(1e-9) {
            return undecided;
        }
        // The cross product d x grad p of test (b), on the box itself.
        let x: [Fi; 3] = std::array::from_fn(|l| Fi {
            lo: b.0[l].inf(),
            hi: b.0[l].sup(),
        });
        let g = f.grad;
        let cr = [
            x[1] * g[2] - x[2] * g[1],
            x[2] * g[0] - x[0] * g[2],
            x[0] * g[1] - x[1] * g[0],
        ];
        // Where the two other components of the box hold 0, the component of the interval
        // cross product holds 0 too (each product has a factor holding 0), whatever the
        // gradient: test (b) surely fails there (a box around `c0` never passes it).
        let holds_zero = |l: usize| b.0[l].contains(0.0);
        Guide {
            split: (0..3).all(|l| {
                cr[l].surely_contains_zero(PREDICT_MARGIN)
                    || (holds_zero((l + 1) % 3) && holds_zero((l + 2) % 3))
            }),
            ..undecided
        }
    }
}

/// What floating point predicts for a box ([`ZeroSetDistance::guide`]).
struct Guide {
    split: bool,
    mu: Option<f64>,
    /// The predicted range contains 0 with the margin: test (a) would fail.
    zero_in_range: bool,
}

impl Guide {
    /// No prediction.
    const NONE: Guide = Guide {
        split: false,
        mu: None,
        zero_in_range: false,
    };
}

/// The range of `f + mu (|d|^2 - b^2)` on the box from its quadratic form `(e, x)`
/// ([`LocalForm::quadratic_form`]), `m` the centre: with intervals, an enclosure.
fn ball_range<T: TaylorNum>(e: &ExpansionOf<T>, x: T, mu: T, m: [f64; 3], b: f64) -> T {
    e.range_with_ball(mu, m, b) + x
}

/// Test (a'): no zero of `f` in the box within the ball `|d| <= b`. For `mu > 0`,
/// `g = f + mu (|d|^2 - b^2) <= f` on the ball, so `g > 0` on the box proves `f > 0` there;
/// for `mu < 0`, `g < 0` proves `f < 0`. Floating point picks `mu` (guidance): a few
/// multiples of `|f(m)| / (b^2 - |m|^2)`, then the corners of the range's bounds in `mu`
/// ([`FloatExpansion::ball_breakpoints`]), the first whose predicted range excludes 0 with
/// the right sign and a margin.
fn ball_multiplier(e: &FloatExpansion, x: Fi, m: [f64; 3], r: [f64; 3], b: f64) -> Option<f64> {
    let fm = e.constant().lo + x.lo;
    let rr = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    let room = (b * b - (m[0] * m[0] + m[1] * m[1] + m[2] * m[2])).max(0.25 * rr);
    if !(fm.is_finite() && fm != 0.0 && room > 0.0) {
        return None;
    }
    let base = fm.abs() / room * fm.signum();
    let multiples = [0.5, 0.25, 1.0, 2.0, 0.125, 4.0, 8.0, 0.0625, 16.0].map(|c| base * c);
    let corners = e.ball_breakpoints(m);
    let same_sign = |mu: &f64| mu.is_finite() && *mu != 0.0 && mu.signum() == fm.signum();
    // The terms that do not depend on `mu`, summed once (guidance: the order of the sum
    // does not matter to the proof, which `process` makes with `ball_range`).
    let fixed = e.range_without_ball_terms() + x;
    for mu in multiples
        .into_iter()
        .chain(corners.into_iter().filter(same_sign))
    {
        let g = e.ball_terms_range(Fi::point(mu), m, b) + fixed;
        let ok = if mu > 0.0 {
            g.lo > BALL_MARGIN * g.hi.abs()
        } else {
            g.hi < -BALL_MARGIN * g.lo.abs()
        };
        if ok {
            return Some(mu);
        }
    }
    None
}

impl<F: Field3> MinProblem for ZeroSetDistance<F> {
    type Witness = Witness;

    fn lower_bound(&self, b: &IBox) -> f64 {
        b.min_norm()
    }

    const SHARES_LOWER_BOUNDS: bool = true;

    /// `min_norm` is a function of the components' `mig`: the same `mig`s, the same bits (a
    /// half of a bisection keeps the parent's nearest point more often than not).
    fn same_lower_bound(&self, parent: &IBox, child: &IBox) -> bool {
        parent.dim() == child.dim()
            && parent
                .0
                .iter()
                .zip(&child.0)
                .all(|(a, b)| a.mig().to_bits() == b.mig().to_bits())
    }

    fn process(&self, b: IBox, ub: f64) -> Processed<Witness> {
        let discard = Processed::discard(None);
        let mut b = match clip_to_ball(&b, ub) {
            Some(b) => b,
            None => return discard,
        };
        let mut certified = false;
        let mut found: Option<(f64, Witness)> = None;
        for round in 0..12 {
            let m = b.mid();
            let r = radii(&b, &m);
            let w = b.max_width();
            let guide = if round == 0 {
                self.guide(&b, [m[0], m[1], m[2]], r, w, ub)
            } else {
                Guide::NONE
            };
            if guide.split {
                // Floating point predicts that the tests (a) and (b) below fail and that the
                // box is too wide for Krawczyk: split it without the interval evaluation
                // (splitting never loses a point; only a discard needs a proof).
                return Processed::split(&b, split_axis(&b), found);
            }
            // The fused enclosures (fewer interval operations, each an enclosure), for the
            // tests and for Krawczyk alike. A box too wide for Krawczyk is only tested.
            let mnorm = norm([m[0], m[1], m[2]]);
            let wide = w > self.final_width && w > 0.125 * mnorm.max(1e-9);
            let s = self.p.expand_fused([m[0], m[1], m[2]], r);
            // (a) no zero of p in the box; not tried when floating point predicts that it
            // fails (as for `guide.split`, the margin makes the box sequence the same)
            if !guide.zero_in_range && s.excludes_zero() {
                return Processed::discard(found);
            }
            // (a') no zero of p in the box within the ball |d| <= ub (see `ball_multiplier`)
            if let (Some(mu), Some((e, x))) = (guide.mu, s.quadratic_form()) {
                let g = ball_range(e, x, pt(mu), [m[0], m[1], m[2]], ub);
                if (mu > 0.0 && g.inf() > 0.0) || (mu < 0.0 && g.sup() < 0.0) {
                    return Processed::discard(found);
                }
            }
            // (b) no Fritz-John point: d x grad p(d) excludes 0 in some component
            let g = s.grad_range();
            let x: IVec3 = [b.0[0], b.0[1], b.0[2]];
            let cr = cross3(&x, &g);
            if cr.iter().any(|c| !c.contains(0.0)) {
                return Processed::discard(found);
            }
            if w <= self.final_width {
                return Processed::last(b, true, found);
            }
            if wide {
                break;
            }
            let gg = dot3(&g, &g);
            if !(gg.inf() > 0.0) {
                break;
            }
            // (c) Krawczyk on (d, l): every Fritz-John point with grad p != 0 has
            // l = d.grad p / |grad p|^2, enclosed by `lam`.
            let lam = multiplier(&b, &g, gg);
            let mut x4 = b.0.clone();
            x4.push(lam);
            let x4 = IBox(x4);
            let y = x4.mid();
            let gc = s.grad_at_centre();
            let ly = pt(y[3]);
            let fy = vec![
                pt(y[0]) - ly * gc[0],
                pt(y[1]) - ly * gc[1],
                pt(y[2]) - ly * gc[2],
                s.value_at_centre(),
            ];
            let h = s.hess_range();
            let mut jac = vec![vec![pt(0.0); 4]; 4];
            for i in 0..3 {
                for j in 0..3 {
                    jac[i][j] = if i == j { pt(1.0) } else { pt(0.0) } - lam * h[i][j];
                }
                jac[i][3] = -g[i];
                jac[3][i] = g[i];
            }
            // y's first three coordinates are m, the centre of the expansion.
            debug_assert!((0..3).all(|l| y[l] == m[l]));
            let next = match krawczyk_step(&x4, &y, &fy, &jac) {
                Krawczyk::NoZero => return Processed::discard(found),
                Krawczyk::Unique(k) => {
                    certified = true;
                    k
                }
                Krawczyk::Contracted(k) => k,
            };
            let nb = IBox(next.0[..3].to_vec()).intersection(&b);
            if nb.is_empty() {
                return Processed::discard(found);
            }
            if certified && found.is_none() {
                // A zero of p lies in nb (it is the unique Lagrange point of the box).
                let c = nb.mid();
                let c = [c[0], c[1], c[2]];
                let grad = self.p.eval_float(c).1;
                let scale = (self.final_width).max(1e-15 * (1.0 + mnorm));
                found = self.sign_change_witness(c, grad, scale);
                if found.is_none() {
                    let lo = [0, 1, 2].map(|l| (pt(self.c0[l]) + pt(nb.0[l].inf())).inf());
                    let hi = [0, 1, 2].map(|l| (pt(self.c0[l]) + pt(nb.0[l].sup())).sup());
                    found = Some((nb.max_norm(), Witness::Krawczyk { lo, hi }));
                }
            }
            let shrunk = nb.max_width() < 0.7 * w;
            b = nb;
            if !shrunk {
                break;
            }
        }
        if certified && b.max_width() <= self.final_width.max(1e-12 * (1.0 + b.max_norm())) {
            return Processed::last(b, true, found);
        }
        Processed::split(&b, split_axis(&b), found)
    }
}

/// The outcome of one distance computation (`W` the witness of the search).
pub(crate) struct DistanceOutcome<W = Witness> {
    pub(crate) enc: Enclosure,
    pub(crate) witness: Option<W>,
    pub(crate) certified: bool,
    pub(crate) reason: Option<String>,
    pub(crate) boxes: usize,
}

/// What the run `res` of a distance search proves, the search capped at `cap <= rmax` to
/// precision `tol` with `max_boxes` boxes: the enclosure `r >= lo` alone when nothing was
/// found below `cap`, certified when `cap = rmax`. In the reasons, `mode` follows the cap
/// and `point` names what the boxes left undecided surround. Also the hull of the boxes
/// left open.
pub(crate) fn settle<W>(
    res: MinResult<W>,
    rmax: f64,
    cap: f64,
    tol: f64,
    max_boxes: usize,
    mode: &str,
    point: &str,
) -> (DistanceOutcome<W>, Option<IBox>) {
    let (hi, witness) = match res.hi {
        Some((h, w)) => (Some(h), Some(w)),
        None => (None, None),
    };
    let enc = Enclosure {
        lo: res.lo.max(0.0),
        hi,
    };
    let certified = match hi {
        Some(h) => h - res.lo <= tol,
        None => res.lo >= cap,
    };
    let reason = if certified {
        if hi.is_none() && cap < rmax {
            Some(format!("not searched beyond {cap:.10} m, the index's certified upper bound{mode}: only r >= lo is proven"))
        } else {
            None
        }
    } else {
        Some(match res.status {
            RunStatus::BoxLimit => format!("box budget of {max_boxes} exhausted before reaching the tolerance"),
            RunStatus::Unresolved => format!("boxes around {point} could not be decided at this precision"),
            RunStatus::Complete => "no certified zero found to close the enclosure (tangential zero without sign change?)".into(),
        })
    };
    let out = DistanceOutcome {
        enc,
        witness,
        certified,
        reason,
        boxes: res.boxes,
    };
    (out, res.open_hull)
}

/// Certified distance from `c0` (the expansion point of `p`) to `{p = 0}`, searched up to
/// `cap <= rmax`, starting from the certified incumbent `inc` (if any). When nothing is found
/// below `cap`, the answer is the one-sided `r >= cap`: certified as such when `cap = rmax`.
pub(crate) fn zero_set_distance<F: Field3>(
    problem: &ZeroSetDistance<F>,
    inc: Option<(f64, Witness)>,
    rmax: f64,
    cap: f64,
    opt: &ReachOptions,
) -> DistanceOutcome {
    let ub = inc.as_ref().map(|w| w.0).unwrap_or(cap).min(cap);
    let init = IBox(vec![iv(-ub, ub), iv(-ub, ub), iv(-ub, ub)]);
    let res = minimize(
        problem,
        init,
        inc,
        MinOptions {
            tol: opt.tol,
            cap,
            max_boxes: opt.max_boxes,
        },
    );
    settle(
        res,
        rmax,
        cap,
        opt.tol,
        opt.max_boxes,
        " (index-only mode)",
        "a degenerate point of the zero set",
    )
    .0
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// The multiplier `l` of a point `d = l v` (the real product, enclosed) with `d` in the
    /// box and `v` in the gradient box lies in [`multiplier`]'s enclosure, which lies in the
    /// quotient's (boxes near and far from the origin, multipliers of either sign).
    #[test]
    fn the_multiplier_encloses_the_fritz_john_multipliers() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(15);
        let mut tighter = 0;
        for _ in 0..2000 {
            let scale = 10f64.powf(rng.gen_range(-2.0..1.0));
            let l = rng.gen_range(0.1..10.0) * if rng.gen_bool(0.5) { 1.0 } else { -1.0 };
            let v: [f64; 3] = std::array::from_fn(|_| rng.gen_range(-1.0..1.0) * scale);
            let spread = rng.gen_range(0.0..0.5);
            let bx = IBox(
                (0..3)
                    .map(|k| {
                        let d = pt(l) * pt(v[k]);
                        let r = spread * d.mag() * rng.gen_range(0.0..1.0);
                        iv(d.inf() - r * rng.gen_range(0.0..1.0), d.sup() + r)
                    })
                    .collect(),
            );
            let g: IVec3 = std::array::from_fn(|k| {
                let r = spread * v[k].abs() * rng.gen_range(0.0..1.0);
                iv(v[k] - r, v[k] + r * rng.gen_range(0.0..1.0))
            });
            let gg = dot3(&g, &g);
            if !(gg.inf() > 0.0) {
                continue;
            }
            let enc = multiplier(&bx, &g, gg);
            let quotient = dot3(&[bx.0[0], bx.0[1], bx.0[2]], &g) / gg;
            assert!(enc.contains(l), "{l} {bx:?} {g:?}: {enc:?}");
            assert!(enc.subset(quotient));
            if enc.wid() < 0.5 * quotient.wid() {
                tighter += 1;
            }
        }
        assert!(tighter > 100, "{tighter}");
    }
}
