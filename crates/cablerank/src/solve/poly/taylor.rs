//! The box enclosures of a [`Poly3`]: its exact Taylor expansion at the centre of a box
//! ([`TaylorForm`], [`Expansion`], [`Monomials`]), generic over intervals and their
//! floating-point twin [`Fi`] (one copy of the formulas for the proof and its guidance).

use super::*;

/// Number of monomials of degree <= 3.
const N3: usize = 20;

/// A fast box enclosure of a [`Poly3`]: the part of degree <= 3 is expanded exactly at the
/// box centre (Taylor form); the terms of degree `k >= 4` are bounded as a remainder,
/// `|sum_{|b|=k} c_b x^b| <= M_k X^k` with `M_k = sum |c_b|` and `X = max_l |x_l|`, and
/// likewise their first derivatives (`<= k M_k X^(k-1)`) and second derivatives
/// (`<= k(k-1) M_k X^(k-2)`). For the determinants of criterion 1 the terms of degree
/// 4 are enclosures of 0 (SPEC section 1), so the remainder is tiny, but nothing relies on it.
///
/// Generic over its arithmetic ([`TaylorNum`]): [`TaylorForm`] with intervals (certified),
/// [`FloatTaylor`] its floating-point twin (coefficient midpoints, to guide).
#[derive(Debug, Clone)]
pub struct TaylorFormOf<T> {
    /// `(alpha, gamma, c_beta * binom(beta, alpha))` with `beta = alpha + gamma`:
    /// `q_alpha = sum c_beta binom(beta, alpha) m^gamma`.
    pairs: Vec<(u8, u8, T)>,
    /// Per pair, true when it is the first to reach its `q_alpha` (which then starts at the
    /// term itself: `0 + t = t` exactly, the addition is skipped).
    first: Vec<bool>,
    /// `M_k` (rounded up) for k = 4..=6; zero where absent.
    m_high: [f64; 7],
    /// The constants of the remainder bounds ([`rem_coefs`]).
    rem: RemCoefs<T>,
    /// Degree of the cubic part actually present (<= 3).
    deg: usize,
    /// The coefficients of degree <= 3 (graded order) and the synthetic-division schedule of
    /// the fused Taylor shift ([`horner_schedule`]).
    c3: [T; N3],
    schedule: &'static [(u8, u8, u8)],
}

/// The Taylor shift `p(m + h)` of a cubic of degree `deg` by repeated synthetic division,
/// one variable after the other: for each variable `l` and each monomial of the other two,
/// the coefficients `a_0..a_n` of the powers of `x_l` get `a_i += m_l a_(i+1)` for
/// `i = n-1..s`, `s = 0..n-1` (Horner's scheme applied `n` times). Entries `(l, i, j)`: add
/// `m_l q_j` to `q_i`. 45 fused multiply-adds for a full cubic, where the sum over the pairs
/// `(alpha, gamma)` takes 64 products and the monomials of the centre 16 more.
fn horner_schedule(deg: usize) -> &'static [(u8, u8, u8)] {
    use std::sync::OnceLock;
    static S: OnceLock<[Vec<(u8, u8, u8)>; 4]> = OnceLock::new();
    let all = S.get_or_init(|| {
        std::array::from_fn(|deg| {
            let mut v = Vec::new();
            for l in 0..3 {
                let (o1, o2) = ((l + 1) % 3, (l + 2) % 3);
                for a in 0..=deg {
                    for b in 0..=deg - a {
                        let n = deg - a - b;
                        let idx = |i: usize| {
                            let mut e = [0; 3];
                            e[l] = i;
                            e[o1] = a;
                            e[o2] = b;
                            monomial_index(e[0], e[1], e[2]) as u8
                        };
                        for st in 0..n {
                            for i in (st..n).rev() {
                                v.push((l as u8, idx(i), idx(i + 1)));
                            }
                        }
                    }
                }
            }
            v
        })
    });
    &all[deg.min(3)]
}

/// The Taylor form with interval arithmetic: every enclosure is certified.
pub type TaylorForm = TaylorFormOf<Interval>;
/// The floating-point twin of a [`TaylorForm`] (guidance only).
pub type FloatTaylor = TaylorFormOf<Fi>;
/// [`ExpansionOf`] with intervals.
pub type Expansion = ExpansionOf<Interval>;
/// [`ExpansionOf`] in floating point (guidance only).
pub type FloatExpansion = ExpansionOf<Fi>;
/// [`MonomialsOf`] with intervals.
pub type Monomials = MonomialsOf<Interval>;
/// [`MonomialsOf`] in floating point (guidance only).
pub type FloatMonomials = MonomialsOf<Fi>;

/// The arithmetic of the Taylor form: intervals (outward rounding, certified), or their
/// floating-point twin [`Fi`] (the same formulas rounded to nearest, to guide).
pub trait TaylorNum:
    Copy + std::fmt::Debug + std::ops::Add<Output = Self> + std::ops::Mul<Output = Self>
{
    fn num(x: f64) -> Self;
    /// `[-r, r]`.
    fn sym(r: f64) -> Self;
    fn square(self) -> Self;
    /// The upper end.
    fn upper(self) -> f64;
    /// The largest absolute value.
    fn magnitude(self) -> f64;
    /// `c * m` for a coefficient `c` of a [`TaylorFormOf`] and a monomial `m` of a box's
    /// centre (the products of the Taylor shift).
    fn shift_product(c: Self, m: Self) -> Self {
        c * m
    }
    /// `a b + c` with one rounding (with intervals: an enclosure inside `a * b + c`'s).
    fn fma(a: Self, b: Self, c: Self) -> Self;
    /// The fused Taylor shift of [`TaylorFormOf::expand_fused_with`]: for each step
    /// `(l, i, j)` of `schedule`, `q_i = fma(m_l, q_j, q_i)` (skipped where `m_l = 0`).
    fn taylor_shift(q: &mut [Self; N3], schedule: &[(u8, u8, u8)], m: [f64; 3]) {
        shift_steps(q, schedule, m);
    }
}

/// The steps of [`TaylorNum::taylor_shift`] in the arithmetic `T`.
fn shift_steps<T: TaylorNum>(q: &mut [T; N3], schedule: &[(u8, u8, u8)], m: [f64; 3]) {
    let mi = m.map(T::num);
    for &(l, i, j) in schedule {
        let l = l as usize;
        // A shift by 0 leaves the coefficients as they are (exactly).
        if m[l] != 0.0 {
            q[i as usize] = T::fma(mi[l], q[j as usize], q[i as usize]);
        }
    }
}

impl TaylorNum for Interval {
    fn num(x: f64) -> Self {
        pt(x)
    }
    fn sym(r: f64) -> Self {
        iv(-r, r)
    }
    fn square(self) -> Self {
        self.sqr()
    }
    fn upper(self) -> f64 {
        self.sup()
    }
    fn magnitude(self) -> f64 {
        self.mag()
    }
    fn fma(a: Self, b: Self, c: Self) -> Self {
        a.mul_add(b, c)
    }
}

impl TaylorNum for Fi {
    fn num(x: f64) -> Self {
        Fi::point(x)
    }
    fn sym(r: f64) -> Self {
        Fi::sym(r)
    }
    fn square(self) -> Self {
        self.sqr()
    }
    fn upper(self) -> f64 {
        self.hi
    }
    fn magnitude(self) -> f64 {
        self.lo.abs().max(self.hi.abs())
    }
    /// In the float twin both factors are points (the coefficients' midpoints, products of
    /// the centre's coordinates), so the product is the point `c.lo * m.lo`: the four equal
    /// products and their min and max, computed once (bit for bit the same).
    fn shift_product(c: Self, m: Self) -> Self {
        debug_assert!(c.lo.to_bits() == c.hi.to_bits() && m.lo.to_bits() == m.hi.to_bits());
        Fi::point(c.lo * m.lo)
    }
    fn fma(a: Self, b: Self, c: Self) -> Self {
        a * b + c
    }
    /// The float twin's coefficients are points (the midpoints), and a shift by a point keeps
    /// them points: each step is `m_l q_j + q_i` in doubles, the same two roundings as the
    /// generic step's product of points and sum (bit for bit), without the pairs of ends.
    fn taylor_shift(q: &mut [Self; N3], schedule: &[(u8, u8, u8)], m: [f64; 3]) {
        if !q.iter().all(|c| c.lo.to_bits() == c.hi.to_bits()) {
            return shift_steps(q, schedule, m);
        }
        let mut a: [f64; N3] = q.map(|c| c.lo);
        for &(l, i, j) in schedule {
            let l = l as usize;
            if m[l] != 0.0 {
                a[i as usize] += m[l] * a[j as usize];
            }
        }
        *q = a.map(Fi::point);
    }
}

/// A [`TaylorFormOf`] expanded at a box: `p(m + h) = sum_{|a|<=3} q_a h^a + remainder`.
#[derive(Debug, Clone)]
pub struct ExpansionOf<T> {
    q: [T; N3],
    h: [T; N3],
    /// Remainder bound of the value on the box; those of the gradient and the Hessian when
    /// first asked (most boxes are decided by a range), from `xbox` and `src`.
    rem_box: f64,
    rem_derivs: std::cell::OnceCell<[f64; 2]>,
    xbox: f64,
    /// Remainder bounds at the centre point: value, gradient; computed when first asked
    /// (only Krawczyk and the mean-value forms need them), from `xc` and `rem`.
    rem_centre: std::cell::OnceCell<[f64; 2]>,
    xc: f64,
    src: RemSource<T>,
    /// Fused multiply-adds in the shift, the ranges and the combinations ([`TaylorNum::fma`]:
    /// tighter enclosures, one rounding-mode switch instead of two per term; see
    /// [`TaylorFormOf::expand_fused_with`]).
    fused: bool,
}

/// The constants of the remainder bounds of degree `k` = 4..=6 (index `k - 4`): `M_k`,
/// `M_k k` and `M_k k (k - 1)`, each product rounded as in [`rem_bounds`] (computed once per
/// form); `None` where `M_k = 0`.
type RemCoefs<T> = [Option<(T, T, T)>; 3];

fn rem_coefs<T: TaylorNum>(m_high: &[f64; 7]) -> RemCoefs<T> {
    std::array::from_fn(|i| {
        let k = i + 4;
        (m_high[k] != 0.0).then(|| {
            let mk = T::num(m_high[k]);
            let c1 = mk * T::num(k as f64);
            (mk, c1, c1 * T::num((k - 1) as f64))
        })
    })
}

/// The remainder bounds at `x` of the value, the gradient and the Hessian, each only where
/// `want` asks for it (`0` elsewhere).
fn rem_bounds<T: TaylorNum>(rem: &RemCoefs<T>, x: f64, want: [bool; 3]) -> [f64; 3] {
    // Rigorous with intervals: every product below is rounded up. Bit for bit the sums
    // `0 + sum_k M_k k (k-1) x^(k-2)`, `0 + sum_k M_k k x^(k-2) x`, `0 + sum_k M_k x^(k-2) x x`
    // (the addition to the initial 0 and the product of x^(k-2) by 1 are exact: skipped);
    // each component is its own sum, so those not wanted are not computed.
    let xi = T::num(x);
    let mut r: [Option<T>; 3] = [None; 3];
    for (i, c) in rem.iter().enumerate() {
        let Some((mk, c1, c2)) = *c else {
            continue;
        };
        let k = i + 4;
        let xk2 = powi_up(xi, k - 2);
        let t = [
            want[0].then(|| mk * xk2 * xi * xi),
            want[1].then(|| c1 * xk2 * xi),
            want[2].then(|| c2 * xk2),
        ];
        for j in 0..3 {
            if let Some(tj) = t[j] {
                r[j] = Some(match r[j] {
                    None => tj,
                    Some(a) => a + tj,
                });
            }
        }
    }
    r.map(|v| v.map(T::upper).unwrap_or(0.0))
}

/// Where the remainder bounds of an [`ExpansionOf`] come from: the constants of its form, or
/// those of the two expansions it combines (`|a| R_p + |b| R_q`, [`ExpansionOf::combination`]).
#[derive(Debug, Clone)]
enum RemSource<T> {
    Own(RemCoefs<T>),
    Comb(Box<(T, T, RemSource<T>, RemSource<T>)>),
}

impl<T: TaylorNum> RemSource<T> {
    /// [`rem_bounds`] of the source at `x`.
    fn bounds(&self, x: f64, want: [bool; 3]) -> [f64; 3] {
        match self {
            RemSource::Own(rem) => rem_bounds(rem, x, want),
            RemSource::Comb(c) => {
                let (ma, mb, a, b) = &**c;
                let (ra, rb) = (a.bounds(x, want), b.bounds(x, want));
                std::array::from_fn(|k| {
                    if want[k] {
                        comb_rem(*ma, *mb, ra[k], rb[k])
                    } else {
                        0.0
                    }
                })
            }
        }
    }
}

/// `ma x + mb y`, rounded up: the remainder of a combination from those of its parts.
fn comb_rem<T: TaylorNum>(ma: T, mb: T, x: f64, y: f64) -> f64 {
    (ma * T::num(x) + mb * T::num(y)).upper()
}

/// `x^n`, `n >= 1`.
fn powi_up<T: TaylorNum>(x: T, n: usize) -> T {
    let mut p = x;
    for _ in 1..n {
        p = p * x;
    }
    p
}

impl<T: TaylorNum> TaylorFormOf<T> {
    /// Expand on the box `m + [-r, r]` (`r` must make the box contain the true box).
    pub fn expand(&self, m: [f64; 3], r: [f64; 3]) -> ExpansionOf<T> {
        self.expand_with(&MonomialsOf::new(m, r))
    }

    /// [`Self::expand`] with fused multiply-adds ([`Self::expand_fused_with`]).
    pub fn expand_fused(&self, m: [f64; 3], r: [f64; 3]) -> ExpansionOf<T> {
        self.expand_fused_with(&MonomialsOf::without_centre(m, r))
    }

    /// Expand on the box of `mo` (the monomials of its centre and of its half-widths,
    /// shared by every polynomial expanded on the same box).
    pub fn expand_with(&self, mo: &MonomialsOf<T>) -> ExpansionOf<T> {
        // Bit for bit the sum `q_alpha = 0 + sum c m^gamma` in the order of `pairs`: the
        // product by `m^0 = 1` and the addition to the initial 0 are exact, so they are skipped.
        let mp = mo
            .mp
            .as_ref()
            .expect("the monomials of the centre (MonomialsOf::new)");
        let mut q = [T::num(0.0); N3];
        for (&(a, g, c), &first) in self.pairs.iter().zip(&self.first) {
            let t = if g == 0 {
                c
            } else {
                T::shift_product(c, mp[g as usize])
            };
            let a = a as usize;
            q[a] = if first { t } else { q[a] + t };
        }
        self.with_remainders(q, mo, false)
    }

    /// [`Self::expand_with`] with fused multiply-adds `q_alpha + c m^gamma`, and an expansion
    /// whose ranges and combinations fuse theirs too: every enclosure lies inside the unfused
    /// one (each step of a sum is inclusion-isotone, and a fused step rounds once where the
    /// other rounds twice), with about half the rounding-mode switches (the host without
    /// AVX-512 switches the rounding mode per interval operation). Not bit for bit the
    /// unfused expansion: for the exclusion tests, whose verdicts can then only get stronger.
    ///
    /// The shift itself is the synthetic division of [`horner_schedule`] with fused steps
    /// (fewer operations than the sum over the pairs; another rounding, an enclosure all the
    /// same: every step encloses the exact one for every coefficient in its interval).
    pub fn expand_fused_with(&self, mo: &MonomialsOf<T>) -> ExpansionOf<T> {
        let mut q = self.c3;
        T::taylor_shift(&mut q, self.schedule, mo.m);
        self.with_remainders(q, mo, true)
    }

    fn with_remainders(&self, q: [T; N3], mo: &MonomialsOf<T>, fused: bool) -> ExpansionOf<T> {
        ExpansionOf {
            q,
            h: mo.h,
            rem_box: rem_bounds(&self.rem, mo.xbox, [true, false, false])[0],
            rem_derivs: std::cell::OnceCell::new(),
            xbox: mo.xbox,
            rem_centre: std::cell::OnceCell::new(),
            xc: mo.xc,
            src: RemSource::Own(self.rem),
            fused,
        }
    }

    /// Degree of the cubic part.
    pub fn degree(&self) -> usize {
        self.deg
    }
}

impl FloatTaylor {
    pub fn new(tf: &TaylorForm) -> FloatTaylor {
        TaylorFormOf {
            pairs: tf
                .pairs
                .iter()
                .map(|&(a, g, c)| (a, g, Fi::point(c.mid())))
                .collect(),
            first: tf.first.clone(),
            m_high: tf.m_high,
            rem: rem_coefs(&tf.m_high),
            deg: tf.deg,
            c3: tf.c3.map(|c| Fi::point(c.mid())),
            schedule: tf.schedule,
        }
    }
}

impl FloatExpansion {
    /// The multipliers `mu` at which a coefficient that [`ExpansionOf::add_ball`] changes
    /// crosses 0 (those of `h_l` and of `h_l^2`): the corners of the range's bounds as
    /// piecewise-linear functions of `mu`, where the best `mu` lies (guidance).
    pub fn ball_breakpoints(&self, m: [f64; 3]) -> [f64; 6] {
        let q = |n: usize| 0.5 * (self.q[n].lo + self.q[n].hi);
        let sq = [
            monomial_index(2, 0, 0),
            monomial_index(0, 2, 0),
            monomial_index(0, 0, 2),
        ];
        std::array::from_fn(|k| {
            if k < 3 {
                -q(k + 1) / (2.0 * m[k])
            } else {
                -q(sq[k - 3])
            }
        })
    }
}

impl TaylorForm {
    pub fn new(p: &Poly3) -> TaylorForm {
        let e = exponents();
        let mut pairs = Vec::new();
        let mut m_high = [0.0f64; 7];
        let mut sums = [pt(0.0); 7];
        let mut deg = 0;
        for (nb, c) in p.c.iter().enumerate() {
            let b = e[nb];
            let k = b[0] + b[1] + b[2];
            if k >= 4 {
                sums[k] += pt(c.mag());
                continue;
            }
            if c.inf() == 0.0 && c.sup() == 0.0 {
                continue;
            }
            deg = deg.max(k);
            for i in 0..=b[0] {
                for j in 0..=b[1] {
                    for l in 0..=b[2] {
                        let f = binom(b[0], i) * binom(b[1], j) * binom(b[2], l);
                        let a = monomial_index(i, j, l) as u8;
                        let g = monomial_index(b[0] - i, b[1] - j, b[2] - l) as u8;
                        pairs.push((a, g, *c * pt(f)));
                    }
                }
            }
        }
        for k in 4..=6 {
            m_high[k] = sums[k].sup();
        }
        let mut seen = [false; N3];
        let first = pairs
            .iter()
            .map(|&(a, _, _)| !std::mem::replace(&mut seen[a as usize], true))
            .collect();
        let c3 = std::array::from_fn(|n| p.c.get(n).copied().unwrap_or(pt(0.0)));
        TaylorForm {
            pairs,
            first,
            m_high,
            rem: rem_coefs(&m_high),
            deg,
            c3,
            schedule: horner_schedule(deg),
        }
    }

    /// A proven zero-free neighbourhood of the box `B = m + [-r, r]` of `mo`, from the
    /// expansion `ex` of `p` on it: a `delta` in `[0, cap]` such that `p` has no zero at any
    /// point within Euclidean distance `delta` of `B`. `0` when `p` may vanish on `B` itself.
    ///
    /// Proof: a point of the neighbourhood is `m + v` with `v = h + u`, `|h_l| <= r_l`,
    /// `|u| <= delta`, so `|v_l| <= r_l + delta`. Then `p(m + v) = q_0 + g . v + sum_{|a|>=2}
    /// q_a v^a + remainder`, with `|g . v| <= sum |g_l| r_l + |g| delta` (Cauchy-Schwarz) and
    /// the other terms bounded on the box `m + [-(r + delta), r + delta]`; `p != 0` when
    /// `|q_0|` exceeds the sum, evaluated with outward rounding. Floating point proposes
    /// `delta` (bisection on the same bound); the interval evaluation proves it (halved up to
    /// four times if the proof fails).
    pub fn zero_free_neighbourhood(&self, mo: &Monomials, ex: &Expansion, cap: f64) -> f64 {
        if !(cap > 0.0) || ex.range().contains(0.0) {
            return 0.0;
        }
        let e = exponents();
        let r = mo.r;
        let q0 = ex.q[0].mig();
        let gl = [ex.q[1].mag(), ex.q[2].mag(), ex.q[3].mag()];
        let high: Vec<(usize, f64)> = (4..N3)
            .map(|n| (n, ex.q[n].mag()))
            .filter(|&(_, a)| a > 0.0)
            .collect();
        // Guidance only: the bound in floating point, decreasing in t.
        let gnorm = (gl[0] * gl[0] + gl[1] * gl[1] + gl[2] * gl[2]).sqrt();
        let lin_box = gl[0] * r[0] + gl[1] * r[1] + gl[2] * r[2];
        let g = |t: f64| {
            let s: f64 = high
                .iter()
                .map(|&(n, a)| {
                    let x = e[n];
                    a * (r[0] + t).powi(x[0] as i32)
                        * (r[1] + t).powi(x[1] as i32)
                        * (r[2] + t).powi(x[2] as i32)
                })
                .sum();
            q0 - lin_box - gnorm * t - s
        };
        let mut delta = if g(cap) > 0.0 {
            cap
        } else {
            let (mut lo, mut hi) = (0.0, cap);
            for _ in 0..40 {
                let mid = 0.5 * (lo + hi);
                if g(mid) > 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            lo * 0.999
        };
        let gi = [pt(gl[0]), pt(gl[1]), pt(gl[2])];
        let lin_box_i = gi[0] * pt(r[0]) + gi[1] * pt(r[1]) + gi[2] * pt(r[2]);
        let gnorm_i = (gi[0].sqr() + gi[1].sqr() + gi[2].sqr()).sqrt();
        for _ in 0..5 {
            if !(delta > 0.0) {
                return 0.0;
            }
            let rr = [0, 1, 2].map(|l| (pt(r[l]) + pt(delta)).sup());
            let big = Monomials::new(mo.m, rr);
            let rem = rem_bounds(&self.rem, big.xbox, [true, false, false])[0];
            let mut bound = lin_box_i + gnorm_i * pt(delta) + pt(rem);
            for &(n, _) in &high {
                bound += pt(ex.q[n].mag()) * pt(big.h[n].mag());
            }
            if pt(q0).inf() > bound.sup() {
                return delta;
            }
            delta *= 0.5;
        }
        0.0
    }
}

/// How each monomial `x^a` of degree 1..=3 is built from a lower one (index `n` of
/// [`exponents`]; entry 0 unused): `x^a = x^lower * x_l` with `lower` = `(ln, l)`, and, when
/// `x_l` divides `x^lower` too, the index `Some(k)` of `x^a / x_l^2`, so that the range of
/// `h^a` is built with the non-negative range of `h_l^2`.
fn recipes() -> &'static [(usize, usize, Option<usize>); N3] {
    use std::sync::OnceLock;
    static R: OnceLock<[(usize, usize, Option<usize>); N3]> = OnceLock::new();
    R.get_or_init(|| {
        let e = exponents();
        std::array::from_fn(|n| {
            if n == 0 {
                return (0, 0, None);
            }
            let ex = e[n];
            // build from a lower monomial: divide out one variable
            let l = if ex[0] > 0 {
                0
            } else if ex[1] > 0 {
                1
            } else {
                2
            };
            let mut lower = ex;
            lower[l] -= 1;
            let ln = monomial_index(lower[0], lower[1], lower[2]);
            let l2 = (lower[l] >= 1).then(|| {
                let mut l2 = lower;
                l2[l] -= 1;
                monomial_index(l2[0], l2[1], l2[2])
            });
            (ln, l, l2)
        })
    })
}

/// The monomials of a box `m + [-r, r]` shared by every expansion on it: `m^g` and the
/// ranges of `h^a` on `[-r, r]` (even powers via `sqr`, non-negative), `|a| <= 3`.
#[derive(Debug, Clone)]
pub struct MonomialsOf<T> {
    m: [f64; 3],
    r: [f64; 3],
    /// `m^g`; `None` for the fused expansions, which do not use them
    /// ([`MonomialsOf::without_centre`]).
    mp: Option<[T; N3]>,
    h: [T; N3],
    xbox: f64,
    xc: f64,
}

impl<T: TaylorNum> MonomialsOf<T> {
    pub fn new(m: [f64; 3], r: [f64; 3]) -> MonomialsOf<T> {
        let mut mo = Self::without_centre(m, r);
        let mi = [T::num(m[0]), T::num(m[1]), T::num(m[2])];
        let mut mp = [T::num(1.0); N3];
        // Bit for bit the products of `recipes`; those by `x^0 = 1` are exact: skipped.
        for (n, &(ln, l, _)) in recipes().iter().enumerate().skip(1) {
            mp[n] = if ln == 0 { mi[l] } else { mp[ln] * mi[l] };
        }
        mo.mp = Some(mp);
        mo
    }

    /// [`MonomialsOf::new`] without the monomials of the centre `m^g`: for
    /// [`TaylorFormOf::expand_fused_with`] only (the synthetic division shifts by `m` itself).
    pub fn without_centre(m: [f64; 3], r: [f64; 3]) -> MonomialsOf<T> {
        let mut h = [T::num(1.0); N3];
        let hr = [T::sym(r[0]), T::sym(r[1]), T::sym(r[2])];
        let hr2 = [hr[0].square(), hr[1].square(), hr[2].square()];
        for (n, &(ln, l, l2)) in recipes().iter().enumerate().skip(1) {
            h[n] = match l2 {
                Some(0) => hr2[l],
                Some(k) => h[k] * hr2[l],
                None if ln == 0 => hr[l],
                None => h[ln] * hr[l],
            };
        }
        let xbox = (0..3)
            .map(|l| (T::num(m[l].abs()) + T::num(r[l])).upper())
            .fold(0.0, f64::max);
        let xc = m.iter().map(|v| v.abs()).fold(0.0, f64::max);
        MonomialsOf {
            m,
            r,
            mp: None,
            h,
            xbox,
            xc,
        }
    }
}

/// The coefficients that [`add_ball_terms`] changes, in increasing order: the constant, those
/// of `h_l` and of `h_l^2`.
fn ball_indices() -> [usize; 7] {
    [
        0,
        1,
        2,
        3,
        monomial_index(2, 0, 0),
        monomial_index(0, 2, 0),
        monomial_index(0, 0, 2),
    ]
}

/// `mu (|m|^2 - b^2)` added to `q_0`, `2 mu m_l` to `q_l`, `mu` to the coefficients of
/// `h_l^2` ([`ExpansionOf::add_ball`]).
fn add_ball_terms<T: TaylorNum>(q: &mut [T; N3], mu: T, m: [f64; 3], b: f64) {
    let mut c = T::num(-b) * T::num(b);
    for l in 0..3 {
        c = c + T::num(m[l]) * T::num(m[l]);
    }
    q[0] = q[0] + mu * c;
    for l in 0..3 {
        q[l + 1] = q[l + 1] + mu * T::num(2.0 * m[l]);
    }
    for n in [
        monomial_index(2, 0, 0),
        monomial_index(0, 2, 0),
        monomial_index(0, 0, 2),
    ] {
        q[n] = q[n] + mu;
    }
}

/// `sum q_n h_n` plus the remainder `[-rem, rem]` ([`ExpansionOf::range`]).
fn range_of<T: TaylorNum>(q: &[T; N3], h: &[T; N3], rem: f64, fused: bool) -> T {
    let mut s = q[0];
    for n in 1..N3 {
        s = if fused {
            T::fma(q[n], h[n], s)
        } else {
            s + q[n] * h[n]
        };
    }
    s + T::sym(rem)
}

impl<T: TaylorNum> ExpansionOf<T> {
    /// The expansion of `a p + b q` on the same box, `self` that of `p` and `o` that of `q`
    /// (the same monomials): the coefficients are combined before they multiply the
    /// monomials, so the enclosures keep the cancellations between the two polynomials. The
    /// remainders are `|a| R_p + |b| R_q` (with intervals, rounded up).
    pub fn combination(&self, a: T, o: &Self, b: T) -> Self {
        let (ma, mb) = (T::num(a.magnitude()), T::num(b.magnitude()));
        let fused = self.fused && o.fused;
        ExpansionOf {
            q: std::array::from_fn(|n| {
                if fused {
                    T::fma(a, self.q[n], b * o.q[n])
                } else {
                    a * self.q[n] + b * o.q[n]
                }
            }),
            h: self.h,
            // The value's remainder now (the ranges need it), the others when first asked,
            // from the parts' constants (the same bits as from the parts' bounds).
            rem_box: comb_rem(ma, mb, self.rem_box, o.rem_box),
            rem_derivs: std::cell::OnceCell::new(),
            xbox: self.xbox,
            rem_centre: std::cell::OnceCell::new(),
            xc: self.xc,
            src: RemSource::Comb(Box::new((ma, mb, self.src.clone(), o.src.clone()))),
            fused,
        }
    }

    /// Add `g_l` to the coefficient of `h_l` (the expansion of `p + g . h`).
    pub fn add_linear(&mut self, g: [T; 3]) {
        for l in 0..3 {
            self.q[l + 1] = self.q[l + 1] + g[l];
        }
    }

    /// The expansion of `p(d) + mu (|d|^2 - b^2)` (`d = m + h`, `m` the centre of the box):
    /// `mu (|m|^2 - b^2)` added to the constant, `2 mu m_l` to the coefficient of `h_l`, `mu`
    /// to those of `h_l^2` (the quadratic is exact, the remainders do not change).
    pub fn add_ball(&mut self, mu: T, m: [f64; 3], b: f64) {
        add_ball_terms(&mut self.q, mu, m, b);
    }

    /// The range of [`ExpansionOf::add_ball`]'s expansion on the box, bit for bit, without
    /// building it (the guidance tries many `mu`).
    pub fn range_with_ball(&self, mu: T, m: [f64; 3], b: f64) -> T {
        let mut q = self.q;
        add_ball_terms(&mut q, mu, m, b);
        range_of(&q, &self.h, self.rem_box, self.fused)
    }

    /// For many multipliers `mu` at once (the guidance of test (a')): the range of the terms
    /// that [`ExpansionOf::add_ball`] leaves as they are, with the remainder; the range of
    /// `add_ball`'s expansion is `self.ball_terms_range(mu, m, b)` plus it (an enclosure with
    /// intervals, its terms summed in another order than [`ExpansionOf::range_with_ball`]'s).
    pub fn range_without_ball_terms(&self) -> T {
        let ball = ball_indices();
        (1..N3)
            .filter(|n| !ball.contains(n))
            .fold(T::sym(self.rem_box), |s, n| T::fma(self.q[n], self.h[n], s))
    }

    /// The range of the terms that [`ExpansionOf::add_ball`] changes, with `mu` added (see
    /// [`ExpansionOf::range_without_ball_terms`]).
    pub fn ball_terms_range(&self, mu: T, m: [f64; 3], b: f64) -> T {
        let mut q = self.q;
        add_ball_terms(&mut q, mu, m, b);
        ball_indices()[1..]
            .iter()
            .fold(q[0], |s, &n| T::fma(q[n], self.h[n], s))
    }

    /// Enclosure of the constant coefficient: the value at the centre of the part of degree
    /// <= 3.
    pub fn constant(&self) -> T {
        self.q[0]
    }

    /// The remainder bounds at the centre: value, gradient.
    fn rem_centre(&self) -> [f64; 2] {
        *self.rem_centre.get_or_init(|| {
            let rc = self.src.bounds(self.xc, [true, true, false]);
            [rc[0], rc[1]]
        })
    }

    /// The remainder bounds of the gradient and the Hessian on the box.
    fn rem_derivs(&self) -> [f64; 2] {
        *self.rem_derivs.get_or_init(|| {
            let r = self.src.bounds(self.xbox, [false, true, true]);
            [r[1], r[2]]
        })
    }

    /// Enclosure of `p(m)`.
    pub fn value_at_centre(&self) -> T {
        self.q[0] + T::sym(self.rem_centre()[0])
    }

    /// Enclosure of `grad p(m)`.
    pub fn grad_at_centre(&self) -> [T; 3] {
        let r = T::sym(self.rem_centre()[1]);
        [self.q[1] + r, self.q[2] + r, self.q[3] + r]
    }

    /// Enclosure of `p` on the box.
    pub fn range(&self) -> T {
        range_of(&self.q, &self.h, self.rem_box, self.fused)
    }

    /// Enclosure of `grad p` on the box.
    pub fn grad_range(&self) -> [T; 3] {
        let e = exponents();
        let r = T::sym(self.rem_derivs()[0]);
        let mut g = [r; 3];
        for n in 1..N3 {
            let ex = e[n];
            for l in 0..3 {
                if ex[l] > 0 {
                    let mut d = ex;
                    d[l] -= 1;
                    let f = if ex[l] == 1 {
                        self.q[n]
                    } else {
                        self.q[n] * T::num(ex[l] as f64)
                    };
                    let k = monomial_index(d[0], d[1], d[2]);
                    g[l] = if k == 0 {
                        g[l] + f // h^0 = 1: the product is exact, skipped
                    } else if self.fused {
                        T::fma(f, self.h[k], g[l])
                    } else {
                        g[l] + f * self.h[k]
                    };
                }
            }
        }
        g
    }

    /// Enclosure of the Hessian on the box.
    pub fn hess_range(&self) -> [[T; 3]; 3] {
        let e = exponents();
        let r = T::sym(self.rem_derivs()[1]);
        let mut hs = [[r; 3]; 3];
        for n in 4..N3 {
            let ex = e[n];
            for l in 0..3 {
                for k in l..3 {
                    let mut d = ex;
                    if d[l] == 0 {
                        continue;
                    }
                    d[l] -= 1;
                    if d[k] == 0 {
                        continue;
                    }
                    let f = (ex[l] * d[k]) as f64;
                    d[k] -= 1;
                    let (c, h) = (
                        self.q[n] * T::num(f),
                        self.h[monomial_index(d[0], d[1], d[2])],
                    );
                    hs[l][k] = if self.fused {
                        T::fma(c, h, hs[l][k])
                    } else {
                        hs[l][k] + c * h
                    };
                }
            }
        }
        for l in 0..3 {
            for k in 0..l {
                hs[l][k] = hs[k][l];
            }
        }
        hs
    }
}

#[cfg(test)]
mod taylor_tests {
    use super::*;

    #[test]
    fn taylor_form_encloses_a_quartic_with_its_remainder() {
        // a quartic with a small quartic part
        let p = quartic(|n| {
            let v = ((n * 37 % 11) as f64 - 5.0) / 3.0;
            if n >= num_monomials(3) {
                v * 1e-3
            } else {
                v
            }
        });
        let tf = TaylorForm::new(&p);
        let m = [0.4, -0.3, 0.9];
        let r = [0.01, 0.02, 0.005];
        let ex = tf.expand(m, r);
        let a = ex.range();
        assert!(a.wid() < 0.2, "{a:?}");
        check_enclosures(&ex, m, r, (7, 3.0), [1e-6, 1e-4], |x| {
            let (g, h) = direct_derivatives(&p, x);
            (direct(&p, x), g, h)
        });
        assert!(ex.value_at_centre().contains(direct(&p, m)));
        // The fused expansion (synthetic division): the same coefficients to rounding, and
        // enclosures all the same.
        let fe = tf.expand_fused(m, r);
        for n in 0..N3 {
            let (a, b) = (ex.q[n], fe.q[n]);
            assert!(!a.intersection(b).is_empty(), "{n} {a:?} {b:?}");
            assert!((a.mid() - b.mid()).abs() <= 1e-13 * (1.0 + a.mag()), "{n}");
        }
        check_enclosures(&fe, m, r, (7, 3.0), [1e-6, 1e-4], |x| {
            let (g, h) = direct_derivatives(&p, x);
            (direct(&p, x), g, h)
        });
    }
}
