//! A lower bound of the tilt-tolerant index `r(theta)` at a pose by a branch and bound over
//! positions only (SPEC section 7; the idea recorded as `limits15` in docs/performance/limits-tilt.md),
//! for a robot without tension limits (the conditions are then the determinants).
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
//! The Hessian is first enclosed once over the whole initial box of positions; a box that
//! fails the test only because of that loose remainder gets it again over itself.
//!
//! May depend on: `interval`, `solve`, `robot`, `statics`, `criteria`.

use crate::solve::bnb::MinFirst;
use std::collections::BinaryHeap;

use super::tilt::TiltOptions;
use crate::interval::{iv, pt, IBox, IVec3, Interval};
use crate::robot::Robot;
use crate::solve::jet2::Jet2;
use crate::solve::{Field3, Poly3, PolyField};
use crate::statics::{cc_polynomials_matrix, cc_rotation_derivatives, Condition, Pose};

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
    fn new(
        robot: &'a Robot,
        r0: &[[Interval; 3]; 3],
        c0: [f64; 3],
        cables: &'a [usize],
        qmax: f64,
    ) -> Self {
        let q: [J; 3] = std::array::from_fn(|l| J::var(l, iv(-qmax, qmax)));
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

    /// Upper bounds of `qmax^2 |H|_F / 2` for each condition (the tensions in the order of
    /// `cables`, then the singularity), `H` the Hessian in `q` enclosed over the positions
    /// `c0 + d`, `d` in `dbox`, and the orientations of the box `|q_l| <= qmax`; `only`
    /// restricts to one condition (the others are left infinite).
    fn bounds(&self, dbox: &IVec3, only: Option<usize>) -> [f64; 7] {
        let mut m = [[J::cst(pt(0.0)); 6]; 6];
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
                m[l][j] = J::cst(ca[l]).add(&rb[l]);
                m[l + 3][j] = mo[l];
            }
        }
        let bound = |h: &[[Interval; 3]; 3]| -> f64 {
            let s = (0..3)
                .flat_map(|a| (0..3).map(move |b| (a, b)))
                .fold(pt(0.0), |acc, (a, b)| acc + pt(h[a][b].mag()).sqr());
            (self.q2 * s.sqrt()).sup()
        };
        std::array::from_fn(|c| {
            if only.is_some_and(|o| o != c) {
                return f64::INFINITY;
            }
            let mut mm = m;
            if c < 6 {
                for (row, x) in self.fcol.iter().enumerate() {
                    mm[row][c] = *x;
                }
            }
            bound(&det_j(&mm).h)
        })
    }
}

/// The lower bound of one condition's family: the smallest `|d|` of a box of positions in
/// `[-cap, cap]^3` not proven free of its zeros (`cap` when there is none), and the boxes
/// processed. `global` bounds the remainder on the whole box, `local` on a box; a box that
/// fails the test only because of its remainder gets it on itself, and its sub-boxes keep it.
#[allow(clippy::too_many_arguments)]
fn family_lower_bound(
    p: &Poly3,
    dp: &[Poly3; 3],
    qmax: f64,
    global: f64,
    local: &dyn Fn(&IVec3) -> f64,
    cap: f64,
    tol: f64,
    budget: usize,
) -> (f64, usize) {
    let pf = PolyField::new(p);
    let df: Vec<PolyField> = dp.iter().map(PolyField::new).collect();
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
        let value = pf.expand(m, r).range();
        let first = df
            .iter()
            .fold(pt(0.0), |acc, f| {
                acc + pt(f.expand(m, r).range().mag()).sqr()
            })
            .sqrt()
            * pt(qmax);
        // Proof: |p(d; q)| >= mig p(D; 0) - qmax |D(D)| - remainder > 0 on the box.
        let mig = if value.contains(0.0) {
            0.0
        } else {
            value.mig()
        };
        let excluded = |rem: f64| (first + pt(rem)).sup() < mig;
        if excluded(rem) {
            continue;
        }
        if first.sup() < mig && rem == global {
            rem = rem.min(local(&std::array::from_fn(|l| b.0[l])));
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
/// `|q| <= qmax`, robot without tension limits, and the boxes processed.
pub(super) fn family_lower_bound_at_pose(
    robot: &Robot,
    pose: &Pose,
    cables: &[usize],
    qmax: f64,
    ub: f64,
    first: Option<Condition>,
    opt: &TiltOptions,
) -> (f64, usize) {
    debug_assert!(robot.unlimited());
    let r0 = pose.rotation.matrix();
    let c0 = pose.position;
    let polys = cc_polynomials_matrix(robot, &r0, c0, cables);
    let ders = cc_rotation_derivatives(robot, &r0, c0, cables);
    let big: IVec3 = [iv(-ub, ub); 3];
    let rems = Remainders::new(robot, &r0, c0, cables, qmax);
    let global = rems.bounds(&big, None);
    let mut lo = ub;
    let mut boxes = 0;
    let conditions: Vec<(&Poly3, &[Poly3; 3])> = polys
        .tension
        .iter()
        .zip(&ders.tension)
        .chain(std::iter::once((&polys.singularity, &ders.singularity)))
        .collect();
    // The condition of the upper bound's witness first: its bound is likely the smallest,
    // and caps the others.
    let lead = match first {
        Some(Condition::Tension { cable }) => cables.iter().position(|&k| k == cable),
        Some(Condition::Singularity) => Some(6),
        _ => None,
    };
    let mut order: Vec<usize> = (0..7).collect();
    if let Some(k) = lead {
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
        let (p, dp) = conditions[c];
        let local = |d: &IVec3| rems.bounds(d, Some(c))[c];
        // Only up to the smallest bound so far: the index is the minimum. The precision asked
        // is that of the form itself: its remainder is a share of order qmax of the
        // first-order term (about 4 qmax on the paper's robot), so a bound finer than
        // qmax ub / 4 costs boxes (the cluster along the relaxed zero set) for nothing.
        let (l, n) = family_lower_bound(
            p,
            dp,
            qmax,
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
