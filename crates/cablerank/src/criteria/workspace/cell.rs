//! The enclosures of one cell: the CC polynomials re-centred on it ([`FormSet`]), the
//! tension limits as more conditions ([`CcLimits`]) and, with a tilt, the interval statics over
//! the cell times the box of orientations with its refinement ([`Tilt`]).

use super::*;

/// Admissibility of a cell: every point, no point, or some.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Admissible {
    All,
    None,
    Some,
}

/// The tension limits of one CC's cables (in the order of its cables) and the offsets that
/// give the cable lengths, `rho_i = |d + e_i|` (`d` the offset from the region's centre).
pub(super) struct CcLimits {
    pub(super) offsets: Vec<IVec3>,
    pub(super) limits: Vec<(f64, f64)>,
}

impl CcLimits {
    /// The cable tensions `tau_i = rho_i det M_S^(i) / det M_S` on the box `m + [-r, r]` (in
    /// offsets), from the determinants' ranges on it (`ranges[6]` is `det M_S`), and whether
    /// they are proven within the limits on the whole box (`Some(true)`), proven out of a
    /// limit on the whole box (`Some(false)`: one tension below its minimum or above its
    /// maximum everywhere), or neither. `strict`: within means strictly inside the limits
    /// (no tension reaches a limit on the box). Needs `det M_S` of one proven sign on the box,
    /// `None` otherwise. A minimum of 0 is not tested here: the sign condition of
    /// [`cell_verdict`] is that limit, proven from the determinants' signs.
    pub(super) fn verdict(
        &self,
        m: [f64; 3],
        r: [f64; 3],
        ranges: &[Interval; 7],
        strict: bool,
    ) -> Option<bool> {
        sign(ranges[6])?;
        let d: [Interval; 3] = std::array::from_fn(|k| pt(m[k]) + iv(-r[k], r[k]));
        let mut within = true;
        for (i, &(lo, hi)) in self.limits.iter().enumerate() {
            if lo == 0.0 && hi == f64::INFINITY {
                continue;
            }
            let e = &self.offsets[i];
            let rho = ((d[0] + e[0]).sqr() + (d[1] + e[1]).sqr() + (d[2] + e[2]).sqr()).sqrt();
            let tau = rho * ranges[i] / ranges[6];
            if (lo > 0.0 && tau.sup() < lo) || tau.inf() > hi {
                return Some(false);
            }
            let above_min = lo == 0.0
                || if strict {
                    tau.inf() > lo
                } else {
                    tau.inf() >= lo
                };
            let below_max = if strict {
                tau.sup() < hi
            } else {
                tau.sup() <= hi
            };
            within &= above_min && below_max;
        }
        within.then_some(true)
    }
}

/// A cell in the coordinates of a [`FormSet`]: the centre and half-widths of a box holding
/// it, in offsets from the set's expansion point, and the box's monomials (in intervals, and
/// in floating point for the predictions).
pub(super) struct Local {
    pub(super) m: [f64; 3],
    pub(super) r: [f64; 3],
    pub(super) mo: Monomials,
    pub(super) fmo: FloatMonomials,
}

/// The signs of a CC's seven determinants proven so far on a cell or one of its ancestors
/// (bit `k`: form `k` proven positive; bit `8 + k`: proven negative). A sign proven on a
/// cell holds at every point of it, so on each of its sub-cells: a sub-cell evaluates only
/// the forms whose sign is still open.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(super) struct Signs(u16);

impl Signs {
    const ALL: u16 = 0x7f;

    fn known(self, k: usize) -> bool {
        self.0 & (0x101 << k) != 0
    }

    /// The sign of form `k` proven so far, if any.
    pub(super) fn of(self, k: usize) -> Option<i8> {
        if self.0 & (1 << k) != 0 {
            Some(1)
        } else if self.0 & (0x100 << k) != 0 {
            Some(-1)
        } else {
            None
        }
    }

    pub(super) fn set(&mut self, k: usize, s: i8) {
        self.0 |= if s > 0 { 1 << k } else { 0x100 << k };
    }

    /// The verdict of [`cell_verdict`] from the signs known: every form positive, or every
    /// form negative, is `Some(true)`; a positive and a negative form `Some(false)`.
    pub(super) fn verdict(self) -> Option<bool> {
        let (pos, neg) = (self.0 & Self::ALL, self.0 >> 8);
        if pos != 0 && neg != 0 {
            Some(false)
        } else if pos == Self::ALL || neg == Self::ALL {
            Some(true)
        } else {
            None
        }
    }
}

/// Relative margin of the floating-point predictions: a float range that contains 0 with
/// this margin of its ends' magnitude on each side is taken to mean that the interval range
/// contains 0 as well (the float formulas' rounding is some 10^-13 of that magnitude).
const PREDICT_MARGIN: f64 = 1e-6;

/// The CCs' determinants expanded once around `c0` (for one orientation, or for a family of
/// orientations: interval coefficients enclosing every member), with their tension limits.
pub(super) struct FormSet {
    pub(super) c0: [f64; 3],
    /// Per CC: the forms of `det M_S^(i)` (in the order of the cables), then `det M_S`.
    pub(super) forms: Vec<Vec<TaylorForm>>,
    /// Per CC: its cables' tension limits, `None` when they are the paper's (`0`, `+inf`).
    pub(super) limits: Vec<Option<CcLimits>>,
    /// The forms' floating-point twins (coefficient midpoints), to predict open signs.
    pub(super) floats: Vec<Vec<FloatTaylor>>,
}

impl FormSet {
    /// The forms of `ccs` at the orientations of the interval matrix `rot` around `c0`.
    pub(super) fn new(
        robot: &Robot,
        rot: &[[Interval; 3]; 3],
        c0: [f64; 3],
        ccs: &[Vec<usize>],
    ) -> FormSet {
        let limits_of = robot.tension_limits();
        let mut forms: Vec<Vec<TaylorForm>> = Vec::with_capacity(ccs.len());
        let mut limits = Vec::with_capacity(ccs.len());
        for cc in ccs {
            let p = cc_polynomials_matrix(robot, rot, c0, cc);
            forms.push(
                p.tension
                    .iter()
                    .chain(std::iter::once(&p.singularity))
                    .map(TaylorForm::new)
                    .collect(),
            );
            let l: Vec<(f64, f64)> = cc.iter().map(|&c| limits_of[c - 1]).collect();
            limits.push(
                l.iter()
                    .any(|&(lo, hi)| lo != 0.0 || hi != f64::INFINITY)
                    .then(|| CcLimits {
                        offsets: p.offsets.clone(),
                        limits: l,
                    }),
            );
        }
        let floats = forms
            .iter()
            .map(|f| f.iter().map(FloatTaylor::new).collect())
            .collect();
        FormSet {
            c0,
            forms,
            limits,
            floats,
        }
    }

    /// The cell in this set's coordinates: a box containing it, in offsets from `c0`.
    pub(super) fn local(&self, c: &Cell) -> Local {
        let mut m = [0.0; 3];
        let mut r = [0.0; 3];
        for k in 0..3 {
            let lo = (pt(c.lo[k]) - pt(self.c0[k])).inf();
            let hi = (pt(c.hi[k]) - pt(self.c0[k])).sup();
            m[k] = 0.5 * (lo + hi);
            r[k] = (pt(m[k]) - pt(lo)).sup().max((pt(hi) - pt(m[k])).sup());
        }
        Local {
            m,
            r,
            mo: Monomials::new(m, r),
            fmo: FloatMonomials::new(m, r),
        }
    }

    /// The ranges of CC `j`'s determinants on the box of `mo` (`det M_S` last).
    pub(super) fn ranges(&self, j: usize, mo: &Monomials) -> [Interval; 7] {
        let mut ranges = [pt(0.0); 7];
        for (k, t) in self.forms[j].iter().enumerate() {
            ranges[k] = t.expand_with(mo).range();
        }
        ranges
    }

    /// Verdict of CC `j` on the cell: the signs of the determinants ([`cell_verdict`]), and
    /// the tension limits when the CC has any. The signs proven are added to `known`.
    fn verdict(&self, j: usize, l: &Local, known: &mut Signs) -> Option<bool> {
        let ranges = self.ranges(j, &l.mo);
        for (k, r) in ranges.iter().enumerate() {
            if let Some(s) = sign(*r) {
                known.set(k, s);
            }
        }
        let signs = cell_verdict(ranges[6], &ranges[..6]);
        let Some(lim) = &self.limits[j] else {
            return signs;
        };
        if signs == Some(false) {
            return signs;
        }
        match lim.verdict(l.m, l.r, &ranges, false) {
            Some(false) => Some(false),
            Some(true) => signs,
            None => None,
        }
    }

    /// The verdict of [`FormSet::verdict`] given the signs already proven on an ancestor of
    /// the cell (`signs`, updated with those proven on this cell): only the forms whose sign
    /// is open are evaluated, first in floating point (a float range surely containing 0
    /// means an interval range containing 0: no interval evaluation), and the evaluation
    /// stops at the first pair of opposite signs (outside). With tension limits every
    /// range is needed: the full [`FormSet::verdict`].
    pub(super) fn verdict_with(&self, j: usize, l: &Local, signs: &mut Signs) -> Option<bool> {
        if self.limits[j].is_some() {
            return self.verdict(j, l, signs);
        }
        for k in 0..7 {
            if signs.known(k) {
                continue;
            }
            let guess = self.floats[j][k].expand_with(&l.fmo).range();
            if guess.surely_contains_zero(PREDICT_MARGIN) {
                continue;
            }
            if let Some(s) = sign(self.forms[j][k].expand_with(&l.mo).range()) {
                signs.set(k, s);
                if signs.verdict() == Some(false) {
                    return Some(false);
                }
            }
        }
        signs.verdict()
    }

    /// A floating-point guess (guidance only) of the index of CC `j` at the cell's centre:
    /// the smallest first-order distance `|p| / |grad p|` to a zero of one of its forms, and
    /// that form.
    pub(super) fn index_guess(&self, j: usize, l: &Local) -> (f64, usize) {
        let mut best = (f64::INFINITY, 6);
        for (k, f) in self.floats[j].iter().enumerate() {
            let (v, g) = centre_value_grad(&f.expand_with(&l.fmo));
            let d = v.abs() / norm(g);
            if d < best.0 {
                best = (d, k);
            }
        }
        best
    }

    /// Whether form `k` of CC `j`, of the proven sign `sigma` on the cell `c` (`l` in this
    /// set's coordinates), is proven to vanish within distance `bound` of a point of the
    /// cell: a point `x` found in floating point along the first-order direction to the zero,
    /// where the interval value of the form has the opposite sign, with `|x - y| < bound`
    /// in intervals (`y` the point of the cell nearest to `x`, rounded into it). Then the
    /// index of the CC is below `bound` at `y` (the segment holds a zero), so is every
    /// certified lower bound of its minimum over the cell.
    pub(super) fn zero_within(
        &self,
        j: usize,
        k: usize,
        l: &Local,
        c: &Cell,
        sigma: i8,
        bound: f64,
    ) -> bool {
        let f = &self.floats[j][k];
        let (v, g) = centre_value_grad(&f.expand_with(&l.fmo));
        let gn = norm(g);
        if !(gn > 0.0) || v.is_nan() {
            return false;
        }
        // Towards decreasing |p|, past the first-order zero.
        let u: [f64; 3] = std::array::from_fn(|i| -v.signum() * g[i] / gn);
        let t1 = v.abs() / gn;
        let zero = [0.0; 3];
        for factor in [1.02, 1.2, 1.6, 2.5] {
            let t = t1 * factor + 1e-9;
            let x: [f64; 3] = std::array::from_fn(|i| l.m[i] + t * u[i]);
            // The point of the cell nearest to x (world coordinates, within the cell).
            let y: [f64; 3] = std::array::from_fn(|i| (self.c0[i] + x[i]).clamp(c.lo[i], c.hi[i]));
            let dist = |i: usize| pt(self.c0[i]) + pt(x[i]) - pt(y[i]);
            let d2 = (0..3).map(|i| dist(i).sqr()).fold(pt(0.0), |a, b| a + b);
            if d2.sqrt().inf() >= bound {
                return false;
            }
            let (fv, _) = centre_value_grad(&f.expand_with(&FloatMonomials::new(x, zero)));
            if fv * f64::from(sigma) >= 0.0 {
                continue;
            }
            // The proof: the sign at x, and the distance from a point of the cell.
            let at = self.forms[j][k]
                .expand_with(&Monomials::new(x, zero))
                .range();
            if sign(at) != Some(-sigma) {
                return false;
            }
            return d2.sqrt().sup() < bound;
        }
        false
    }

    /// Certified lower bound (capped at `rmax`) of the index of CC `j` over the cell, for a
    /// CC inside on it: the largest `delta` such that no determinant vanishes on the cell
    /// grown by `delta` on every side, and, with tension limits, that every tension is proven
    /// strictly within its limits there (the grown box is connected and holds the cell,
    /// where they are within, so no limit is reached in it).
    pub(super) fn index_lower_bound(&self, j: usize, l: &Local, rmax: f64) -> f64 {
        let mut d = rmax;
        for t in &self.forms[j] {
            d = d.min(t.zero_free_neighbourhood(&l.mo, &t.expand_with(&l.mo), d));
            if d == 0.0 {
                return 0.0;
            }
        }
        let Some(lim) = &self.limits[j] else {
            return d;
        };
        let opt = MonotoneOptions {
            start: d,
            cap: d,
            growth: 1.0,
            abs_tol: 0.0,
            rel_tol: 0.1,
            floor: d * 1e-3,
            max_evals: 12,
        };
        threshold(&opt, |delta| {
            let big: [f64; 3] = std::array::from_fn(|k| (pt(l.r[k]) + pt(delta)).sup());
            let ranges = self.ranges(j, &Monomials::new(l.m, big));
            if lim.verdict(l.m, big, &ranges, true) == Some(true) {
                Proven::Yes
            } else {
                Proven::Unknown
            }
        })
        .lo
    }
}

/// The tilt of the platform (SPEC section 7): every orientation within `theta` of the
/// nominal one, enclosed by the Cayley matrices of the box `|q_k| <= tan(theta / 2)`. The
/// cell test is the interval statics over the cell and that box at once (the 6x6 system
/// `M_S t = F` solved with interval elimination, preconditioned where wide): the expanded
/// determinants with interval coefficients lose too much to the correlation of their terms.
pub(super) struct Tilt {
    /// Enclosure of every orientation of the box.
    pub(super) rot: [[Interval; 3]; 3],
    /// Per cable: `(R B_i)_z - a_z` enclosed for every orientation of the box.
    pub(super) lift: Vec<Interval>,
    /// A pose for the messages of the statics (never shown: their errors make a cell open).
    pub(super) pose: Pose,
    /// The nominal orientation, `tan(theta / 2)` (rounded up) and its square (enclosed).
    pub(super) r0: [[Interval; 3]; 3],
    pub(super) qmax: f64,
    pub(super) qmax2: Interval,
}

impl Tilt {
    /// The statics over the box of positions `c` (world) and every orientation of the tilt,
    /// `None` where it cannot be set up (a cable not proven suspended, or of zero length).
    pub(super) fn geometry(&self, robot: &Robot, c: &Cell, grow: f64) -> Option<PoseGeometry> {
        let b: IVec3 = std::array::from_fn(|k| {
            iv(
                (pt(c.lo[k]) - pt(grow)).inf(),
                (pt(c.hi[k]) + pt(grow)).sup(),
            )
        });
        geometry_over(robot, &b, &self.rot, &self.pose).ok()
    }

    /// The verdict of `cc` on the cell for every orientation of the tilt, by a small branch
    /// and bound over boxes of `q` (at most `budget` of them): `Some(true)` when every box
    /// meeting the ball `|q| <= tan(theta/2)` is proven valid (the boxes cover the ball),
    /// `Some(false)` when one such box is proven invalid (an orientation within the tilt is
    /// invalid at every point of the cell), `None` otherwise.
    pub(super) fn refine(
        &self,
        robot: &Robot,
        cc: &[usize],
        c: &Cell,
        budget: usize,
    ) -> Option<bool> {
        let mut used = 0;
        let paving = pave([self.qmax; 3].map(|t| (-t, t)), |q, _| {
            // The box's nearest point to 0 (rounded down): beyond the ball, nothing to prove.
            let near2: Interval = q
                .iter()
                .map(|&(lo, hi)| {
                    let m = if lo > 0.0 {
                        lo
                    } else if hi < 0.0 {
                        -hi
                    } else {
                        0.0
                    };
                    pt(m).sqr()
                })
                .fold(pt(0.0), |a, b| a + b);
            if near2.inf() > self.qmax2.sup() {
                return Visit::Done;
            }
            used += 1;
            if used > budget {
                return Visit::Stop(None);
            }
            let qi = q.map(|(lo, hi)| iv(lo, hi));
            let rot = cayley_matrix(&qi, &self.r0);
            let b: IVec3 = std::array::from_fn(|k| iv(c.lo[k], c.hi[k]));
            let status = geometry_over(robot, &b, &rot, &self.pose)
                .map(|g| cc_tensions(&g, cc).status)
                .unwrap_or(Status::Undecided);
            match status {
                Status::Valid => Visit::Done,
                Status::Invalid if near2.sup() <= self.qmax2.inf() => Visit::Stop(Some(false)),
                _ => {
                    let k = (0..3)
                        .max_by(|&a, &b| (q[a].1 - q[a].0).total_cmp(&(q[b].1 - q[b].0)))
                        .expect("three axes");
                    let mid = 0.5 * (q[k].0 + q[k].1);
                    let (x, y) = halves(q, k, mid);
                    Visit::Split(y, x)
                }
            }
        });
        if let Some(v) = paving.stopped {
            return v;
        }
        Some(true)
    }

    /// Certified lower bound (capped at `rmax`) of the tilt-tolerant index of `cc` over the
    /// cell: the largest `delta` found such that the CC is proven valid (every tension
    /// strictly within its limits, `M_S` regular) at every position within `delta` of the
    /// cell (a box, connected) and every orientation of the tilt.
    pub(super) fn index_lower_bound(
        &self,
        robot: &Robot,
        cc: &[usize],
        c: &Cell,
        rmax: f64,
    ) -> f64 {
        let opt = MonotoneOptions {
            start: (c.width()).clamp(1e-6, rmax),
            cap: rmax,
            growth: 2.0,
            abs_tol: 0.0,
            rel_tol: 0.1,
            floor: 1e-6,
            max_evals: 16,
        };
        threshold(&opt, |delta| match self.geometry(robot, c, delta) {
            Some(g) if cc_tensions(&g, cc).status == Status::Valid => Proven::Yes,
            _ => Proven::Unknown,
        })
        .lo
    }
}

/// The value and gradient at the centre of a float expansion (the midpoints of the twins).
fn centre_value_grad(ex: &FloatExpansion) -> (f64, [f64; 3]) {
    let mid = |x: Fi| 0.5 * (x.lo + x.hi);
    let g = ex.grad_at_centre();
    (mid(ex.value_at_centre()), [mid(g[0]), mid(g[1]), mid(g[2])])
}

fn norm(g: [f64; 3]) -> f64 {
    (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt()
}

impl Prepared<'_> {
    /// The index bounds of the CCs inside on the cell that have none yet (computed once, on
    /// the first cell no wider than `max_cell` where the CC is inside; the sub-cells keep
    /// them). The leaves report only the best CC (the largest bound, the first at a tie), so
    /// a CC whose bound is proven below another inside CC's bound needs no bound: at the
    /// nominal orientation the CCs are taken by decreasing floating-point guess, and one
    /// whose guess is below the largest bound `b` so far (plus the cell's half-diagonal) and that has a zero proven within
    /// `b` of the cell ([`FormSet::zero_within`]: its index, hence its computed bound, is
    /// below `b`) gets the trivial bound 0 instead. The other inside CC keeps its bound on
    /// every sub-cell, so the best CC and its bound are those of computing every bound.
    pub(super) fn index_bounds(
        &self,
        cell: &Cell,
        local: &Local,
        st: &[u8],
        idx: &mut [f64],
        signs: &[Signs],
    ) {
        let inside = |j: usize| st[j] == CellStatus::Inside as u8;
        let new: Vec<usize> = (0..st.len())
            .filter(|&j| inside(j) && idx[j].is_nan())
            .collect();
        if new.is_empty() {
            return;
        }
        if self.tilt.is_some() {
            for j in new {
                idx[j] = self.index_lower_bound(j, cell, Some(local));
            }
            return;
        }
        let mut top = (0..st.len())
            .filter(|&j| inside(j) && !idx[j].is_nan())
            .map(|j| idx[j])
            .fold(f64::NEG_INFINITY, f64::max);
        let mut guesses: Vec<(usize, f64, usize)> = new
            .into_iter()
            .map(|j| {
                let (g, k) = self.nominal.index_guess(j, local);
                (j, g, k)
            })
            .collect();
        guesses.sort_by(|a, b| b.1.total_cmp(&a.1));
        let reach = norm(local.r);
        for (j, guess, k) in guesses {
            // The guess is from the centre; the zero may be nearer to the cell's side.
            if top > 0.0 && guess < top + reach {
                if let Some(sigma) = signs[j].of(k) {
                    if self.nominal.zero_within(j, k, local, cell, sigma, top) {
                        idx[j] = 0.0;
                        continue;
                    }
                }
            }
            idx[j] = self.index_lower_bound(j, cell, Some(local));
            top = top.max(idx[j]);
        }
    }
}
