//! Witnesses: a concrete model in the bounds, chosen by the linearisation, whose FK pose
//! is certified in the ball with a tension proven negative.

use super::model::*;
use super::{PoseEscape, UncertainWitness};
use crate::interval::{float_inverse, mid_rows, norm3, pt, pt3, Interval};

impl<'a> Model<'a> {
    /// A witness for tension `i` in the real parameter box `p`: candidates chosen by the
    /// linearisation at the box centre (the corner minimising `mu_i`, then the greedy point
    /// that keeps the linearised pose in the ball), refined by re-linearising, each
    /// certified by a Krawczyk step on the point parameter.
    pub(super) fn witness(
        &self,
        p: &[Interval; NP],
        i: usize,
        guess: &[f64; NZ],
    ) -> Option<UncertainWitness> {
        let (_, zt, sens) = self.linearised(p, guess)?;
        self.descent_walk(p, i, &zt, &sens, false, |point, _, g| {
            self.certify(point, g, i)
        })
    }

    /// A witness that tension `i` breaks a limit over the real parameter box `p`: as
    /// [`Model::witness`], the linearisation walking to the models that lower tension `i`
    /// (below a minimum) or raise it (above a maximum), each candidate certified.
    pub(super) fn limit_witness(
        &self,
        p: &[Interval; NP],
        i: usize,
        breach: Breach,
        guess: &[f64; NZ],
    ) -> Option<UncertainWitness> {
        let (_, zt, mut sens) = self.linearised(p, guess)?;
        let up = matches!(breach, Breach::Above(_));
        if up {
            flip_row(&mut sens, 6 + i);
        }
        self.descent_walk(p, i, &zt, &sens, up, |point, _, g| {
            self.certify_breach(point, g, i, breach)
        })
    }

    /// A float estimate (guide only) of the smallest value of tension `i` over the real
    /// parameter box `p` (poses in the ball with `in_ball`, else any pose): the worst points of [`Model::descent_point`]
    /// (free and constrained), re-linearised three times, solved by Newton.
    pub(super) fn float_worst(
        &self,
        p: &[Interval; NP],
        i: usize,
        guess: &[f64; NZ],
        in_ball: bool,
    ) -> Option<f64> {
        let (pm, zt, sens) = self.linearised(p, guess)?;
        let mut best = self.tensions(&points(&zt), &pm).ok()?[i].mid();
        self.descent_walk::<()>(p, i, &zt, &sens, false, |_, pp, g| {
            let inball =
                !in_ball || (0..6).all(|k| g[k].abs() <= if k < 3 { self.ball } else { self.rot });
            if inball {
                if let Ok(t) = self.tensions(&points(g), pp) {
                    best = best.min(t[i].mid());
                }
            }
            None
        });
        Some(best)
    }

    /// The linearisation of [`Model::witness`] and [`Model::float_worst`] at the centre of
    /// `p`: the centre (as points), the float pose solved there from `guess`, and its
    /// sensitivities.
    #[allow(clippy::type_complexity)]
    fn linearised(
        &self,
        p: &[Interval; NP],
        guess: &[f64; NZ],
    ) -> Option<([Interval; NP], [f64; NZ], Vec<[f64; NP]>)> {
        let pm = points(&mids(p));
        let zt = self.newton(&pm, guess)?;
        let sens = self.point_sensitivities(&pm, &zt)?;
        Some((pm, zt, sens))
    }

    /// The walk of [`Model::witness`] and [`Model::float_worst`] (floating point, a guide):
    /// for the free then the constrained [`Model::descent_point`] from the centre of `p`
    /// (pose `zt`, sensitivities `sens`), up to three points, each solved by Newton and
    /// re-linearised; `visit(point, its point box, its pose)` sees each and ends the walk by
    /// returning `Some`. `up`: the walk raises `mu_i` instead (the sensitivities given have
    /// their row `6 + i` negated, and so do the re-linearised ones).
    fn descent_walk<T>(
        &self,
        p: &[Interval; NP],
        i: usize,
        zt: &[f64; NZ],
        sens: &[[f64; NP]],
        up: bool,
        mut visit: impl FnMut(&[f64; NP], &[Interval; NP], &[f64; NZ]) -> Option<T>,
    ) -> Option<T> {
        for constrained in [false, true] {
            let mut point = self.descent_point(p, &mids(p), zt, sens, i, constrained);
            let mut g = *zt;
            for _ in 0..3 {
                let pp = points(&point);
                let Some(zn) = self.newton(&pp, &g) else {
                    break;
                };
                g = zn;
                if let Some(found) = visit(&point, &pp, &g) {
                    return Some(found);
                }
                let Some(mut s2) = self.point_sensitivities(&pp, &g) else {
                    break;
                };
                if up {
                    flip_row(&mut s2, 6 + i);
                }
                let next = self.descent_point(p, &point, &g, &s2, i, constrained);
                if next == point {
                    break;
                }
                point = next;
            }
        }
        None
    }

    /// Float `Y J_p` at a point (so `dz/dp = -Y J_p`).
    pub(super) fn point_sensitivities(
        &self,
        p: &[Interval; NP],
        zt: &[f64; NZ],
    ) -> Option<Vec<[f64; NP]>> {
        let zti = points(zt);
        let g = self.geo(&zti, p).ok()?;
        let jz = self.jac_z(&g, &zti, p);
        let m = mid_rows(&jz);
        let y = float_inverse(&m)?;
        let jp = self.jac_p(&g, &zti);
        Some(
            (0..NZ)
                .map(|row| {
                    std::array::from_fn(|k| (0..NZ).map(|l| y[row][l] * jp[l][k].mid()).sum())
                })
                .collect(),
        )
    }

    /// The point of `p` that the linearisation at `(p0, z0)` says minimises `mu_i`: every
    /// parameter at the end that lowers it; with `constrained`, parameters are taken
    /// greedily (best ratio of tension decrease to pose displacement first) and only as far
    /// as the linearised pose stays within 90% of the ball.
    pub(super) fn descent_point(
        &self,
        p: &[Interval; NP],
        p0: &[f64; NP],
        z0: &[f64; NZ],
        sens: &[[f64; NP]],
        i: usize,
        constrained: bool,
    ) -> [f64; NP] {
        // d mu_i / dp_k = -sens[6 + i][k]: lowering mu_i means moving p_k along sens.
        let target = |k: usize| {
            if sens[6 + i][k] > 0.0 {
                p[k].sup()
            } else {
                p[k].inf()
            }
        };
        if !constrained {
            return std::array::from_fn(|k| {
                if p[k].wid() == 0.0 || sens[6 + i][k] == 0.0 {
                    p0[k]
                } else {
                    target(k)
                }
            });
        }
        let lim: [f64; 6] = std::array::from_fn(|l| 0.9 * if l < 3 { self.ball } else { self.rot });
        let mut x: [f64; 6] = std::array::from_fn(|l| z0[l]);
        let mut out = *p0;
        let mut order: Vec<usize> = (0..NP)
            .filter(|&k| p[k].wid() > 0.0 && sens[6 + i][k] != 0.0)
            .collect();
        let score = |k: usize| {
            let dmu = sens[6 + i][k].abs();
            let dx: f64 = (0..6).map(|l| sens[l][k].abs() / lim[l]).sum();
            dmu / (dx + 1e-300)
        };
        order.sort_by(|&a, &b| score(b).total_cmp(&score(a)));
        for k in order {
            let step = target(k) - out[k];
            // largest fraction of the step keeping every linearised pose coordinate in lim
            let mut frac = 1.0f64;
            for l in 0..6 {
                let dx = -sens[l][k] * step;
                if dx > 0.0 {
                    frac = frac.min(((lim[l] - x[l]) / dx).max(0.0));
                } else if dx < 0.0 {
                    frac = frac.min(((-lim[l] - x[l]) / dx).max(0.0));
                }
            }
            if frac <= 0.0 {
                continue;
            }
            out[k] += frac * step;
            out[k] = out[k].clamp(p[k].inf(), p[k].sup());
            for l in 0..6 {
                x[l] -= sens[l][k] * frac * step;
            }
        }
        out
    }

    /// Turn a parameter point into exact model values within the bounds, certify its FK
    /// solution in the ball and check that tension `i` is proven negative.
    pub(super) fn certify(
        &self,
        corner: &[f64; NP],
        guess: &[f64; NZ],
        i: usize,
    ) -> Option<UncertainWitness> {
        self.certify_breach(corner, guess, i, Breach::Below(0.0))
    }

    /// [`Model::certify`] with tension `i` proven on the side `breach` of a limit.
    pub(super) fn certify_breach(
        &self,
        corner: &[f64; NP],
        guess: &[f64; NZ],
        i: usize,
        breach: Breach,
    ) -> Option<UncertainWitness> {
        let (anchors, attachments, lengths, pp, c0) = self.exact_model(corner)?;
        let t = corner[T];
        let e = self.enclose(&pp, guess, false).ok()?;
        let xb = self.ball_box();
        // The pose proven in the ball: every coordinate in the ball's box, and the position's
        // offset within the ball's radius (SPEC section 5: "position within ball").
        let r2 = e.z[0].sqr() + e.z[1].sqr() + e.z[2].sqr();
        if e.z.iter().any(|z| z.is_empty())
            || !(0..6).all(|k| e.z[k].subset(xb[k]))
            || !(r2.sup() <= self.ball * self.ball)
        {
            return None;
        }
        let tau = self.tensions(&e.z, &pp).ok()?;
        let breaks = match breach {
            Breach::Below(b) => tau[i].sup() < b,
            Breach::Above(b) => tau[i].inf() > b,
        };
        if tau[i].is_empty() || !breaks {
            return None;
        }
        Some(UncertainWitness {
            cable: self.cables[i],
            anchors,
            attachments,
            lengths,
            t: if self.root[T].wid() > 0.0 {
                Some(t)
            } else {
                None
            },
            v: if self.root[V].wid() > 0.0 {
                Some(corner[V])
            } else {
                None
            },
            nominal_position: mids(&c0),
            position: [c0[0] + e.z[0], c0[1] + e.z[1], c0[2] + e.z[2]],
            rotation_offset: [e.z[3], e.z[4], e.z[5]],
            tensions: tau.to_vec(),
        })
    }

    /// A model in the bounds whose forward-kinematics pose is certified outside the ball:
    /// candidates are the corners that the linearisation at the centre says move each pose
    /// coordinate furthest either way, and the corners minimising each tension; each is
    /// solved by Newton, turned into exact doubles within the bounds, and its FK solution
    /// certified (a Krawczyk step on the point parameter) with a coordinate strictly beyond
    /// the ball. Whether the model has no FK solution at all in the ball is then tested
    /// (Krawczyk from the ball box). Poses only (not along a path).
    pub(super) fn pose_escape(&self, guess: &[f64; NZ]) -> Option<PoseEscape> {
        let p = self.root;
        if p[T].wid() > 0.0 {
            return None;
        }
        let pm = points(&mids(&p));
        let zt = self.newton(&pm, guess)?;
        let sens = self.point_sensitivities(&pm, &zt)?;
        let xb = self.ball_box();
        let mut cands: Vec<[f64; NP]> = Vec::new();
        for l in 0..6 {
            for dir in [1.0, -1.0] {
                // dx_l / dp_k = -sens[l][k]
                cands.push(std::array::from_fn(|k| {
                    if p[k].wid() == 0.0 || sens[l][k] == 0.0 {
                        mids(&p)[k]
                    } else if -sens[l][k] * dir > 0.0 {
                        p[k].sup()
                    } else {
                        p[k].inf()
                    }
                }));
            }
        }
        for i in 0..6 {
            cands.push(self.descent_point(&p, &mids(&p), &zt, &sens, i, false));
        }
        for corner in cands {
            let Some(g) = self.newton(&points(&corner), &zt) else {
                continue;
            };
            if (0..6).all(|k| xb[k].contains(g[k])) {
                continue;
            }
            let Some((anchors, attachments, lengths, pp, c0)) = self.exact_model(&corner) else {
                continue;
            };
            let Ok(e) = self.enclose(&pp, &g, false) else {
                continue;
            };
            let Some(coordinate) =
                (0..6).find(|&k| e.z[k].inf() > xb[k].sup() || e.z[k].sup() < xb[k].inf())
            else {
                continue;
            };
            let no_pose_in_ball = matches!(self.contract_ball(&pp, &g), Ok(None));
            return Some(PoseEscape {
                anchors,
                attachments,
                lengths,
                position: [c0[0] + e.z[0], c0[1] + e.z[1], c0[2] + e.z[2]],
                rotation_offset: [e.z[3], e.z[4], e.z[5]],
                coordinate,
                no_pose_in_ball,
            });
        }
        None
    }

    /// A parameter point as exact model values within the bounds: anchors, attachments,
    /// lengths, the parameter box they make (point intervals of the offsets) and the
    /// nominal position.
    #[allow(clippy::type_complexity)]
    fn exact_model(
        &self,
        corner: &[f64; NP],
    ) -> Option<(
        Vec<[f64; 3]>,
        Vec<[f64; 3]>,
        Vec<f64>,
        [Interval; NP],
        [Interval; 3],
    )> {
        debug_assert!(!self.relaxed);
        let t = corner[T];
        let (c0, _, _) = (self.nominal)(pt(t), pt(corner[V])).ok()?;
        let mut anchors = Vec::with_capacity(6);
        let mut attachments = Vec::with_capacity(6);
        let mut lengths = Vec::with_capacity(6);
        let mut pp = [pt(0.0); NP];
        pp[T] = pt(t);
        pp[V] = pt(corner[V]);
        for j in 0..6 {
            let q = 7 * j;
            let mut a = [0.0; 3];
            let mut b = [0.0; 3];
            for l in 0..3 {
                a[l] = inside(self.anchors[j][l], corner[q + l], self.root[q + l].sup());
                b[l] = inside(
                    self.attach[j][l],
                    corner[q + 3 + l],
                    self.root[q + 3 + l].sup(),
                );
                pp[q + l] = pt(a[l]) - pt(self.anchors[j][l]);
                pp[q + 3 + l] = pt(b[l]) - pt(self.attach[j][l]);
            }
            let dn = sub(
                &add(&c0, &mat_vec(&self.r0, &pt3(self.attach[j]))),
                &pt3(self.anchors[j]),
            );
            let rn = norm3(&dn);
            let drho = self.root[q + 6].sup();
            let mut len = rn.mid() + corner[q + 6];
            // exact double within rho +- drho (proven), moved inward if rounding put it out
            for _ in 0..64 {
                let e = pt(len) - rn;
                if e.inf() >= -drho && e.sup() <= drho {
                    break;
                }
                len = if e.sup() > drho {
                    next_down(len)
                } else {
                    next_up(len)
                };
            }
            let e = pt(len) - rn;
            if !(e.inf() >= -drho && e.sup() <= drho) {
                return None;
            }
            pp[q + 6] = e;
            anchors.push(a);
            attachments.push(b);
            lengths.push(len);
        }
        Some((anchors, attachments, lengths, pp, c0))
    }
}

/// The side of a limit a witness's tension must be proven on: below a minimum (`Below(0)`:
/// negative, the paper's model) or above a maximum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Breach {
    Below(f64),
    Above(f64),
}

/// Negate row `r` of float sensitivities (a walk that raises `mu_r` instead of lowering it).
fn flip_row(sens: &mut [[f64; NP]], r: usize) {
    for x in sens[r].iter_mut() {
        *x = -*x;
    }
}

pub(super) fn next_up(x: f64) -> f64 {
    let b = x.to_bits();
    f64::from_bits(if x >= 0.0 { b + 1 } else { b - 1 })
}

pub(super) fn next_down(x: f64) -> f64 {
    -next_up(-x)
}

/// `centre + offset` as an exact double proven within `centre +- radius` (moved toward the
/// centre where rounding put it out).
pub(super) fn inside(centre: f64, offset: f64, radius: f64) -> f64 {
    let mut x = centre + offset;
    for _ in 0..64 {
        let d = pt(x) - pt(centre);
        if d.inf() >= -radius && d.sup() <= radius {
            return x;
        }
        x = if x > centre { next_down(x) } else { next_up(x) };
    }
    centre
}
