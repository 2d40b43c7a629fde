//! A lower bound of the tilt-tolerant index `r(theta)` at a pose by a branch and bound over
//! positions only (SPEC section 7; the idea recorded as `limits15` in docs/performance/limits-tilt.md).
//!
//! For each condition `p(d; q)` (`det M_S` or `det M_S^(i)` at the position `c0 + d` and the
//! orientation `C(q) R0`, Cayley parameters `q`), Taylor's formula in `q` with Lagrange's
//! remainder gives, for `|q| <= qmax = tan(theta/2)`,
//!
//! `p(d; q) = p(d; 0) + sum_l q_l D_l(d) + q^T H(d, xi) q / 2`, `xi` on the segment `[0, q]`,
//!
//! with `D_l = dp/dq_l (d; 0)` polynomials with point coefficients
//! ([`cc_rotation_derivatives`], tight) and the Hessian `H` enclosed over the box of
//! positions and the box of orientations `|q_l| <= qmax` by second-order interval jets
//! ([`Jet2`]), damped by `qmax^2 / 2`. So `|p(d; q)| >= |p(d; 0)| - qmax |D(d)| -
//! qmax^2 |H|_F / 2`: a box of positions where this is proven positive (Taylor forms of
//! `p(.; 0)` and of the `D_l`) holds no zero of the condition for any orientation within
//! `theta`. The best-first branch and bound over boxes of positions stops at the first box
//! that is not excluded and no wider than `tol` or a share of the form's own error, of
//! order `qmax ub` (every other box has a larger lower bound):
//! its smallest `|d|` bounds the distance to the zero sets of the whole family from below.
//! Within that radius no determinant vanishes at any position and orientation, the CC is
//! valid at `(c0, R0)` and the set of `(d, q)` is connected, so the CC is valid there.
//!
//! With tension limits (SPEC section 1), the limit `t` of the CC's cable `k` is criterion 1's
//! condition `g = rho_k det M_S^(k) - t det M_S` (`rho_k = |v_k|`, `v_k = c - A_k + C(q) R0 B_k`
//! the cable's vector): `g(.; 0)` is criterion 1's field, its first-order term follows from
//! the determinants' (`d rho_k / dq_l = 2 (R0 B_k x v_k)_l / rho_k` at `q = 0`), and its Hessian
//! is that of the jet `sqrt(v_k . v_k) det M_S^(k) - t det M_S`.
//!
//! The Hessian is first enclosed once over the whole initial box of positions; a box that
//! fails the test only because of that loose remainder gets it again over itself.
//!
//! May depend on: `interval`, `solve`, `robot`, `statics`, `criteria`.

use crate::solve::bnb::MinFirst;
use std::collections::BinaryHeap;

use super::reach::{condition_fields, CondField, CondItem};
use super::tilt::TiltOptions;
use crate::interval::{iv, pt, IBox, IVec3, Interval};
use crate::robot::Robot;
use crate::solve::jet2::Jet2;
use crate::solve::{Field3, LocalForm, PolyField};
use crate::statics::{
    cc_polynomials_matrix, cc_rotation_derivatives, CcPolynomials, CcRotationDerivatives,
    Condition, Pose,
};

type J = Jet2<3>;

fn cross_j(a: &[J; 3], b: &[J; 3]) -> [J; 3] {
    [
        a[1].mul(&b[2]).sub(&a[2].mul(&b[1])),
        a[2].mul(&b[0]).sub(&a[0].mul(&b[2])),
        a[0].mul(&b[1]).sub(&a[1].mul(&b[0])),
    ]
}

/// `C(q) w` as jets in `q` over the box `q`: `((1 - |q|^2) w + 2 q (q.w) + 2 q x w) / (1 + |q|^2)`.
fn rotate_j(q: &[J; 3], w: &IVec3) -> [J; 3] {
    let n2 = q[0].mul(&q[0]).add(&q[1].mul(&q[1])).add(&q[2].mul(&q[2]));
    let one = J::cst(pt(1.0));
    let s = one.add(&n2);
    let a = one.sub(&n2);
    let wj = w.map(J::cst);
    let qw = q[0]
        .scale(w[0])
        .add(&q[1].scale(w[1]))
        .add(&q[2].scale(w[2]));
    let qxw = cross_j(q, &wj);
    let two = pt(2.0);
    std::array::from_fn(|k| {
        a.scale(w[k])
            .add(&q[k].mul(&qw).scale(two))
            .add(&qxw[k].scale(two))
            .div(&s)
    })
}

/// The determinant of a 6x6 matrix of jets (`m[row][column]`), by expansion along the rows
/// with the minors of the first rows on every subset of columns.
fn det_j(m: &[[J; 6]; 6]) -> J {
    let mut minors: Vec<Option<J>> = vec![None; 64];
    minors[0] = Some(J::cst(pt(1.0)));
    for set in 1usize..64 {
        let k = set.count_ones() as usize; // rows 0..k, the last one is k - 1
        let mut acc = J::cst(pt(0.0));
        for (pos, j) in (0..6).filter(|&j| set & (1 << j) != 0).enumerate() {
            let rest = minors[set & !(1 << j)].expect("smaller subsets first");
            acc.mul_sym_acc(&m[k - 1][j], &rest, (k - 1 + pos) % 2 != 0);
        }
        minors[set] = Some(acc);
    }
    minors[63].expect("the full set")
}

/// What a condition is made of (SPEC sections 1 and 3): a determinant (`det M_S^(i)` for a
/// tension minimum of 0, `det M_S` for the singularity), or a tension limit `t` of the CC's
/// `k`-th cable, `rho_k det M_S^(k) - t det M_S` (with `rho_k` the cable's length).
#[derive(Debug, Clone, Copy)]
pub(super) enum Kind {
    /// `det M_S^(k)`, or `det M_S` for `None`.
    Det(Option<usize>),
    Limit {
        k: usize,
        t: f64,
    },
}

impl Kind {
    /// The kind of criterion 1's condition `item` of CC `cables`.
    pub(super) fn of(item: &CondItem, cables: &[usize]) -> Kind {
        let column = match item.condition {
            Condition::Tension { cable } | Condition::TensionMax { cable } => {
                cables.iter().position(|&c| c == cable)
            }
            Condition::Singularity => None,
        };
        match (&item.field, column, item.limit) {
            (CondField::Weighted(_), Some(k), Some(t)) => Kind::Limit { k, t },
            _ => Kind::Det(column),
        }
    }
}

/// The jets in `q` over the box `|q_l| <= qmax` of a CC's statics matrix that do not depend on
/// the position: the rotated attachments `C(q) R0 B_j` and the wrench column.
struct Remainders<'a> {
    robot: &'a Robot,
    c0: [f64; 3],
    cables: &'a [usize],
    rb: [[J; 3]; 6],
    fcol: [J; 6],
    /// `qmax^2 / 2`.
    q2: Interval,
}

impl<'a> Remainders<'a> {
    /// The jets over the box `qbox` of orientations (part of the box `|q_l| <= qmax`).
    fn over(
        robot: &'a Robot,
        r0: &[[Interval; 3]; 3],
        c0: [f64; 3],
        cables: &'a [usize],
        qbox: [Interval; 3],
        qmax: f64,
    ) -> Self {
        let q: [J; 3] = std::array::from_fn(|l| J::var(l, qbox[l]));
        let r0w = |v: [f64; 3]| -> IVec3 {
            std::array::from_fn(|i| (0..3).fold(pt(0.0), |a, k| a + r0[i][k] * pt(v[k])))
        };
        let rb =
            std::array::from_fn(|j| rotate_j(&q, &r0w(robot.cables()[cables[j] - 1].attachment)));
        let w = pt(robot.mass()) * pt(robot.gravity());
        let f = [J::cst(pt(0.0)), J::cst(pt(0.0)), J::cst(-w)];
        let rg = rotate_j(&q, &r0w(robot.center_of_mass()));
        let mg = cross_j(&rg, &f);
        Remainders {
            robot,
            c0,
            cables,
            rb,
            fcol: [f[0], f[1], f[2], mg[0], mg[1], mg[2]],
            q2: pt(qmax).sqr() / pt(2.0),
        }
    }

    /// Upper bounds of `qmax^2 |H|_F / 2` for each condition of `kinds`, `H` the Hessian in
    /// `q` enclosed over the positions `c0 + d`, `d` in `dbox`, and the orientations of the
    /// jets' box; only for the conditions `which` (the others are left infinite).
    fn bounds(&self, dbox: &IVec3, kinds: &[Kind], which: &dyn Fn(usize) -> bool) -> Vec<f64> {
        let mut m = [[J::cst(pt(0.0)); 6]; 6];
        // The columns' top halves `c - A_j + C(q) R0 B_j`: the cables' vectors.
        let mut v = [[J::cst(pt(0.0)); 3]; 6];
        for (j, &k) in self.cables.iter().enumerate() {
            let cab = &self.robot.cables()[k - 1];
            let rb = &self.rb[j];
            let ca: IVec3 = std::array::from_fn(|l| pt(self.c0[l]) + dbox[l] - pt(cab.anchor[l]));
            // rb x ca with ca constant in q: products by constants (the same bits as jet
            // products by constant jets).
            let mo = [
                rb[1].scale(ca[2]).sub(&rb[2].scale(ca[1])),
                rb[2].scale(ca[0]).sub(&rb[0].scale(ca[2])),
                rb[0].scale(ca[1]).sub(&rb[1].scale(ca[0])),
            ];
            for l in 0..3 {
                v[j][l] = J::cst(ca[l]).add(&rb[l]);
                m[l][j] = v[j][l];
                m[l + 3][j] = mo[l];
            }
        }
        // The determinants asked for, each once: `det M_S^(k)` at k, `det M_S` at 6.
        let mut dets: [Option<J>; 7] = [None; 7];
        let mut det = |c: usize| -> J {
            *dets[c].get_or_insert_with(|| {
                let mut mm = m;
                if c < 6 {
                    for (row, x) in self.fcol.iter().enumerate() {
                        mm[row][c] = *x;
                    }
                }
                det_j(&mm)
            })
        };
        let bound = |h: &[[Interval; 3]; 3]| -> f64 {
            let s = (0..3)
                .flat_map(|a| (0..3).map(move |b| (a, b)))
                .fold(pt(0.0), |acc, (a, b)| acc + pt(h[a][b].mag()).sqr());
            let b = (self.q2 * s.sqrt()).sup();
            if b.is_nan() {
                f64::INFINITY
            } else {
                b
            }
        };
        kinds
            .iter()
            .enumerate()
            .map(|(c, kind)| {
                if !which(c) {
                    return f64::INFINITY;
                }
                match *kind {
                    Kind::Det(k) => bound(&det(k.unwrap_or(6)).h),
                    Kind::Limit { k, t } => {
                        // g = rho_k det M^(k) - t det M is, the determinant being linear in
                        // column k, the determinant with column k replaced by
                        // rho_k F - t M_k: one determinant, its cancellation within a column.
                        let vk = &v[k];
                        let mut n2 = vk[0]
                            .mul(&vk[0])
                            .add(&vk[1].mul(&vk[1]))
                            .add(&vk[2].mul(&vk[2]));
                        // the same value, enclosed as a sum of squares (never negative)
                        n2.v = vk[0].v.sqr() + vk[1].v.sqr() + vk[2].v.sqr();
                        let rho = n2.sqrt();
                        let mut mm = m;
                        for (row, x) in self.fcol.iter().enumerate() {
                            mm[row][k] = rho.mul(x).sub(&m[row][k].scale(pt(t)));
                        }
                        bound(&det_j(&mm).h)
                    }
                }
            })
            .collect()
    }
}

/// The remainders' bounds of a CC's conditions: a determinant's from its jets over the whole
/// box `|q_l| <= qmax`; a tension limit's, whose determinant cancels more (`rho_k F - t M_k`),
/// where asked the largest over a cover of the box by 27 equal boxes (about a third of the
/// single box's bound on the paper's robot). The Lagrange point of the
/// remainder lies in the ball `|q| <= qmax`, inside the box and so in one of its parts.
struct RemainderBounds<'a> {
    /// The jets over the box, then over its cover by 27 boxes (only when some condition is a
    /// limit).
    levels: Vec<Vec<Remainders<'a>>>,
    kinds: Vec<Kind>,
}

impl<'a> RemainderBounds<'a> {
    fn new(
        robot: &'a Robot,
        r0: &[[Interval; 3]; 3],
        c0: [f64; 3],
        cables: &'a [usize],
        qmax: f64,
        kinds: Vec<Kind>,
    ) -> Self {
        let limits = kinds.iter().any(|k| matches!(k, Kind::Limit { .. }));
        // (Covers by 8 then 27, 8 then 64, or 27 then 125 boxes: the same bounds or tighter by
        // a few percent, at 1.0x-4.3x the time on the paper's robot.)
        let splits: &[usize] = if limits { &[1, 3] } else { &[1] };
        let levels = splits
            .iter()
            .map(|&n| {
                // the n-th parts of [-qmax, qmax], enclosed outward and clamped to it
                let part = |i: usize| {
                    let at = |j: usize| pt(-qmax) + pt(2.0 * qmax) * pt(j as f64) / pt(n as f64);
                    iv(at(i).inf().max(-qmax), at(i + 1).sup().min(qmax))
                };
                (0..n * n * n)
                    .map(|i| {
                        let qb = [part(i % n), part((i / n) % n), part(i / (n * n))];
                        Remainders::over(robot, r0, c0, cables, qb, qmax)
                    })
                    .collect()
            })
            .collect();
        RemainderBounds { levels, kinds }
    }

    /// The bounds over the positions `dbox` of every condition, or of `only` (the others
    /// left infinite). A limit's bound is refined over the finer cover when it is above
    /// `need` (guidance only: every level's bound is an upper bound).
    fn bounds(&self, dbox: &IVec3, only: Option<usize>, need: f64) -> Vec<f64> {
        let asked = |c: usize| only.map_or(true, |o| o == c);
        let limit = |c: usize| matches!(self.kinds[c], Kind::Limit { .. });
        let mut b = self.levels[0][0].bounds(dbox, &self.kinds, &asked);
        for level in &self.levels[1..] {
            let still: Vec<bool> = (0..b.len())
                .map(|c| asked(c) && limit(c) && b[c] > need)
                .collect();
            if !still.contains(&true) {
                break;
            }
            let open = |c: usize| still[c];
            let mut finer = vec![0.0f64; b.len()];
            for r in level {
                let part = r.bounds(dbox, &self.kinds, &open);
                for (c, x) in part.into_iter().enumerate() {
                    // (a NaN bound is made infinite where it is computed)
                    finer[c] = finer[c].max(x);
                }
            }
            for (c, x) in finer.into_iter().enumerate() {
                if open(c) {
                    b[c] = b[c].min(x);
                }
            }
        }
        b
    }
}

/// The polynomials of a CC's conditions at the nominal orientation and their derivatives in
/// `q` at `q = 0`, as fields (Taylor forms over boxes of positions).
struct FirstOrder<'a> {
    /// The derivatives in `q_l` at `q = 0` of `det M_S^(k)` for k < 6, of `det M_S` at 6.
    ders: Vec<[PolyField<'a>; 3]>,
    /// `c0 + R0 B_k - A_k` and `R0 B_k` of each of the CC's cables.
    offsets: &'a [IVec3],
    attachments: [IVec3; 6],
    qmax: Interval,
}

impl<'a> FirstOrder<'a> {
    fn new(
        robot: &Robot,
        r0: &[[Interval; 3]; 3],
        cables: &[usize],
        polys: &'a CcPolynomials,
        ders: &'a CcRotationDerivatives,
        qmax: f64,
    ) -> Self {
        FirstOrder {
            ders: ders
                .tension
                .iter()
                .chain(std::iter::once(&ders.singularity))
                .map(|d| d.each_ref().map(PolyField::new))
                .collect(),
            offsets: &polys.offsets,
            attachments: std::array::from_fn(|j| {
                let b = robot.cables()[cables[j] - 1].attachment;
                std::array::from_fn(|i| (0..3).fold(pt(0.0), |a, k| a + r0[i][k] * pt(b[k])))
            }),
            qmax: pt(qmax),
        }
    }

    /// An enclosure of `qmax |grad_q p(d; 0)|` over the box `m + [-r, r]` (containing `b`),
    /// `field` the condition's at `q = 0` (for a limit, its `det M_S^(k)` is the field's `p`).
    /// For a limit, `grad_q (rho_k N_k - t D) = rho_k grad N_k + N_k grad rho_k - t grad D`,
    /// with `d rho_k / dq_l = (v_k . 2 e_l x w_k) / rho_k = 2 (w_k x v_k)_l / rho_k` at `q = 0`
    /// (`v_k = d + offset_k` the cable's vector, `w_k = R0 B_k`, `a` below).
    fn bound(&self, kind: Kind, field: &CondField, b: &IBox, m: [f64; 3], r: [f64; 3]) -> Interval {
        let range = |f: &PolyField| f.expand(m, r).range();
        let norm = |g: [Interval; 3]| {
            g.iter()
                .fold(pt(0.0), |acc, x| acc + pt(x.mag()).sqr())
                .sqrt()
                * self.qmax
        };
        match kind {
            Kind::Det(k) => norm(self.ders[k.unwrap_or(6)].each_ref().map(range)),
            Kind::Limit { k, t } => {
                // (a limit's field is always weighted, [`Kind::of`]; nothing is proven otherwise)
                let CondField::Weighted(w) = field else {
                    return Interval::ENTIRE;
                };
                let v: IVec3 = std::array::from_fn(|l| b.0[l] + self.offsets[k][l]);
                let rho = (v[0].sqr() + v[1].sqr() + v[2].sqr()).sqrt();
                let a = &self.attachments[k];
                let wv = [
                    a[1] * v[2] - a[2] * v[1],
                    a[2] * v[0] - a[0] * v[2],
                    a[0] * v[1] - a[1] * v[0],
                ];
                let n = range(&w.p);
                let dn = self.ders[k].each_ref().map(range);
                let dd = self.ders[6].each_ref().map(range);
                norm(std::array::from_fn(|l| {
                    rho * dn[l] + n * (pt(2.0) * wv[l]) / rho - pt(t) * dd[l]
                }))
            }
        }
    }
}

/// An enclosure of a condition's first-order term on the box `b` = `m + [-r, r]`.
type FirstOrderBound<'f> = dyn Fn(&IBox, [f64; 3], [f64; 3]) -> Interval + 'f;

/// The lower bound of one condition's family: the smallest `|d|` of a box of positions in
/// `[-cap, cap]^3` not proven free of its zeros (`cap` when there is none), and the boxes
/// processed. `value` is the condition at the nominal orientation, `first` encloses the
/// first-order term `qmax |grad_q|` on a box; `global` bounds the remainder on the whole box,
/// `local` on a box (refined while above the bound that would exclude it); a box that fails
/// the test only because of its remainder gets it on itself, and its sub-boxes keep it.
#[allow(clippy::too_many_arguments)]
fn family_lower_bound(
    value: &CondField,
    first: &FirstOrderBound,
    global: f64,
    local: &dyn Fn(&IVec3, f64) -> f64,
    cap: f64,
    tol: f64,
    budget: usize,
) -> (f64, usize) {
    let mut heap = BinaryHeap::new();
    let init = IBox(vec![iv(-cap, cap); 3]);
    heap.push(MinFirst {
        key: init.min_norm(),
        item: (init, global),
    });
    let mut boxes = 0;
    while let Some(MinFirst {
        key: lb,
        item: (b, mut rem),
    }) = heap.pop()
    {
        if lb >= cap {
            return (cap, boxes);
        }
        if lb >= cap - tol || boxes >= budget {
            // Every box left has a lower bound >= lb (within tol of the cap: the cluster of
            // boxes along the sphere of radius cap is not worth splitting).
            return (lb, boxes);
        }
        boxes += 1;
        let m: [f64; 3] = std::array::from_fn(|l| b.0[l].mid());
        let r: [f64; 3] = std::array::from_fn(|l| {
            (pt(m[l]) - pt(b.0[l].inf()))
                .sup()
                .max((pt(b.0[l].sup()) - pt(m[l])).sup())
        });
        let range = value.expand(m, r).range();
        let first = first(&b, m, r);
        // Proof: |p(d; q)| >= mig p(D; 0) - qmax |D(D)| - remainder > 0 on the box.
        let mig = if range.contains(0.0) {
            0.0
        } else {
            range.mig()
        };
        let excluded = |rem: f64| (first + pt(rem)).sup() < mig;
        if excluded(rem) {
            continue;
        }
        if first.sup() < mig && rem == global {
            let need = (pt(mig) - first).inf();
            rem = rem.min(local(&std::array::from_fn(|l| b.0[l]), need));
            if excluded(rem) {
                continue;
            }
        }
        if b.max_width() <= tol {
            return (lb, boxes);
        }
        let (x, y) = b.bisect(b.widest());
        for c in [x, y] {
            let lb = c.min_norm().max(lb);
            if lb < cap {
                heap.push(MinFirst {
                    key: lb,
                    item: (c, rem),
                });
            }
        }
    }
    (cap, boxes)
}

/// A certified lower bound (capped at `ub`) of `r(theta)` of CC `cables` at `pose` for
/// `|q| <= qmax`, and the boxes processed.
pub(super) fn family_lower_bound_at_pose(
    robot: &Robot,
    pose: &Pose,
    cables: &[usize],
    qmax: f64,
    ub: f64,
    first: Option<Condition>,
    opt: &TiltOptions,
) -> (f64, usize) {
    let r0 = pose.rotation.matrix();
    let c0 = pose.position;
    let polys = cc_polynomials_matrix(robot, &r0, c0, cables);
    let ders = cc_rotation_derivatives(robot, &r0, c0, cables);
    let items = condition_fields(robot, &polys);
    let kinds: Vec<Kind> = items.iter().map(|it| Kind::of(it, cables)).collect();
    let fo = FirstOrder::new(robot, &r0, cables, &polys, &ders, qmax);
    let big: IVec3 = [iv(-ub, ub); 3];
    let rems = RemainderBounds::new(robot, &r0, c0, cables, qmax, kinds.clone());
    let global = rems.bounds(&big, None, f64::INFINITY);
    let mut lo = ub;
    let mut boxes = 0;
    // The condition of the upper bound's witness first: its bound is likely the smallest,
    // and caps the others.
    let mut order: Vec<usize> = (0..items.len()).collect();
    if let Some(k) = items.iter().position(|it| Some(it.condition) == first) {
        order.retain(|&c| c != k);
        order.insert(0, k);
    }
    // Position boxes per condition: a twelfth of the budget of the 6-D search (416 by
    // default), so that a smaller budget asked (`--max-boxes`) bounds this stage too. (A
    // sixteenth before the upper bound came from floating point: the bound the budget
    // reaches moves with the box grid, i.e. with the upper bound's last digits, by up to
    // 0.003 m at 312 boxes; 416 keep every bound measured at least as tight as before.)
    let budget = (opt.max_orientation_boxes / 12).max(1);
    for c in order {
        let kind = kinds[c];
        let local = |d: &IVec3, need: f64| rems.bounds(d, Some(c), need)[c];
        let first = |b: &IBox, m: [f64; 3], r: [f64; 3]| fo.bound(kind, &items[c].field, b, m, r);
        // Only up to the smallest bound so far: the index is the minimum. The precision asked
        // is that of the form itself: its remainder is a share of order qmax of the
        // first-order term (about 4 qmax on the paper's robot), so a bound finer than
        // qmax ub / 4 costs boxes (the cluster along the relaxed zero set) for nothing.
        let (l, n) = family_lower_bound(
            &items[c].field,
            &first,
            global[c],
            &local,
            lo,
            opt.tol.max(0.25 * qmax * ub),
            budget,
        );
        lo = lo.min(l);
        boxes += n;
    }
    (lo.max(0.0), boxes)
}

#[cfg(test)]
mod tests {
    use super::super::tilt_upper::FloatStatics;
    use super::*;
    use rand::{Rng, SeedableRng};

    /// With tension limits, the first-order bound and the remainder bound of every condition
    /// hold the floating-point derivatives in `q` (central differences of the conditions
    /// built in floating point) at sampled positions of a box and tilts of the ball.
    #[test]
    fn limit_bounds_hold_the_float_derivatives() {
        let p = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../examples/merlet2015-8cable.toml"
        );
        let robot = Robot::load(p)
            .unwrap()
            .with_tension_limits(Some(0.5), Some(8.0), "min", "max")
            .unwrap();
        let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
        let cables = [3usize, 4, 5, 6, 7, 8];
        let qmax = (0.035f64 / 2.0).tan();
        let r0 = pose.rotation.matrix();
        let polys = cc_polynomials_matrix(&robot, &r0, pose.position, &cables);
        let ders = cc_rotation_derivatives(&robot, &r0, pose.position, &cables);
        let items = condition_fields(&robot, &polys);
        let kinds: Vec<Kind> = items.iter().map(|it| Kind::of(it, &cables)).collect();
        assert_eq!(
            kinds
                .iter()
                .filter(|k| matches!(k, Kind::Limit { .. }))
                .count(),
            12
        );
        let fo = FirstOrder::new(&robot, &r0, &cables, &polys, &ders, qmax);
        let rems = RemainderBounds::new(&robot, &r0, pose.position, &cables, qmax, kinds.clone());
        let statics = FloatStatics::new(&robot, &pose, &cables);
        let (m, r) = ([0.05, -0.03, 0.1], [0.01, 0.01, 0.01]);
        let b = IBox((0..3).map(|l| iv(m[l] - r[l], m[l] + r[l])).collect());
        let dbox: IVec3 = std::array::from_fn(|l| b.0[l]);
        // need 0: every limit's bound refined over the finer cover
        let rem = rems.bounds(&dbox, None, 0.0);
        let mut rng = rand::rngs::StdRng::seed_from_u64(11);
        let mut rnd = move || rng.gen_range(-1.0..1.0);
        let h = 1e-4;
        for _ in 0..40 {
            let d: [f64; 3] = std::array::from_fn(|l| m[l] + r[l] * rnd());
            let q: [f64; 3] = loop {
                let q: [f64; 3] = std::array::from_fn(|_| qmax * rnd());
                if q.iter().map(|x| x * x).sum::<f64>() <= qmax * qmax {
                    break q;
                }
            };
            for (c, &kind) in kinds.iter().enumerate() {
                let g = |dq: [f64; 3]| {
                    statics.value(
                        kind,
                        &[d[0], d[1], d[2], q[0] + dq[0], q[1] + dq[1], q[2] + dq[2]],
                    )
                };
                let e = |l: usize, s: f64| std::array::from_fn(|k| if k == l { s } else { 0.0 });
                let add = |a: [f64; 3], b: [f64; 3]| std::array::from_fn(|k| a[k] + b[k]);
                let mut fro = 0.0;
                for a in 0..3 {
                    for bb in 0..3 {
                        let v = (g(add(e(a, h), e(bb, h)))
                            - g(add(e(a, h), e(bb, -h)))
                            - g(add(e(a, -h), e(bb, h)))
                            + g(add(e(a, -h), e(bb, -h))))
                            / (4.0 * h * h);
                        fro += v * v;
                    }
                }
                let true_rem = qmax * qmax / 2.0 * fro.sqrt();
                assert!(
                    true_rem <= rem[c] * 1.01,
                    "{c} {kind:?}: float {true_rem} > bound {}",
                    rem[c]
                );
                // the first-order term at q = 0
                let g0 =
                    |dq: [f64; 3]| statics.value(kind, &[d[0], d[1], d[2], dq[0], dq[1], dq[2]]);
                let grad: f64 = (0..3)
                    .map(|l| ((g0(e(l, h)) - g0(e(l, -h))) / (2.0 * h)).powi(2))
                    .sum::<f64>()
                    .sqrt();
                let first = fo.bound(kind, &items[c].field, &b, m, r).sup();
                assert!(
                    qmax * grad <= first * 1.001,
                    "{c}: {} > {first}",
                    qmax * grad
                );
            }
        }
        // the finer cover tightens the limits' bounds
        let coarse = rems.bounds(&dbox, None, f64::INFINITY);
        for (c, k) in kinds.iter().enumerate() {
            if matches!(k, Kind::Limit { .. }) {
                assert!(rem[c] < 0.7 * coarse[c], "{c}: {} {}", rem[c], coarse[c]);
            }
        }
    }
}
