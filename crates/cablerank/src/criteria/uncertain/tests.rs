//! Unit tests of the model: the Jacobians, the expansions of the enclosures.

use super::model::*;
use super::*;
use crate::interval::{pt, pt3, Interval};

fn example() -> Robot {
    let p = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/merlet2015-8cable.toml"
    );
    Robot::load(p).unwrap()
}

/// The nominal pose function of a fixed pose `c` (no path).
fn fixed_pose(c: [f64; 3]) -> impl Fn(Interval, Interval) -> Result<NominalJet> {
    let c0 = pt3(c);
    move |_t: Interval, _v: Interval| Ok((c0, [pt(0.0); 3], [pt(0.0); 3]))
}

/// A pseudo-random generator in [0, 1).
pub(super) fn rng(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A point of the box `p`: a corner (`corner`) or uniform.
pub(super) fn sample(p: &[Interval; NP], corner: bool, rnd: &mut impl FnMut() -> f64) -> [f64; NP] {
    std::array::from_fn(|k| {
        let u = rnd();
        let u = if corner { (u < 0.5) as u8 as f64 } else { u };
        p[k].inf() + u * p[k].wid()
    })
}

/// The model of the paper's CC [3..8] at t = 0, with the bounds of `opt`.
fn paper_cc_model<'a>(
    robot: &Robot,
    rotation: &Rotation,
    opt: &UncertainOptions,
    nominal: &'a NominalFn<'a>,
) -> Model<'a> {
    model(
        robot,
        rotation,
        &[3, 4, 5, 6, 7, 8],
        &opt.bounds,
        opt,
        [pt(0.0); 2],
        nominal,
    )
    .unwrap()
}

/// The proof gap of issue 12: the expansions of `affine` and of the other-block term of
/// `block` must hold for every zero in the pose box `X` even when the float solution
/// `zt` at the box centre lies outside `X` (which happens when `contract_ball` returns
/// `X ∩ K`). Here `X` is a tiny box around the pose of one corner model `p*` of a wide
/// relaxed box, far from `zt`: the mean-value theorem needs the Jacobian on the segment
/// from `zt` to `x(p*)`, which a Jacobian enclosed over `X` alone misses by a
/// second-order term (about `|x(p*) - zt|^2 / |v|`, 1e-4 m here).
#[test]
fn expansions_hold_when_the_centre_is_outside_the_pose_box() {
    let robot = example();
    let nominal = fixed_pose([0.0, 1.0, 2.0]);
    let opt = UncertainOptions {
        bounds: Bounds {
            anchor: 0.02,
            attachment: 0.001,
            length: 0.005,
        },
        ball: 0.1,
        ..UncertainOptions::default()
    };
    let real = paper_cc_model(&robot, &Rotation::identity(), &opt, &nominal);
    let rm = Model {
        relaxed: true,
        root: real.relaxation(&real.root).unwrap(),
        ..real.clone()
    };
    let p = rm.root;
    let pm = points(&mids(&p));
    let zt = rm.newton(&pm, &[0.0; NZ]).unwrap();
    // the corner model: every q_j at the end that moves the pose most (the position
    // coordinate most sensitive to them, by the float sensitivities), Delta at the centre
    let sens = rm.point_sensitivities(&pm, &zt).unwrap();
    let effect = |l: usize| -> f64 {
        (0..6)
            .map(|j| (sens[l][7 * j + 6] * p[7 * j + 6].wid()).abs())
            .sum()
    };
    let l = (0..3)
        .max_by(|&a, &b| effect(a).total_cmp(&effect(b)))
        .unwrap();
    let mut ps = mids(&p);
    for j in 0..6 {
        let q = 7 * j + 6;
        ps[q] = if sens[l][q] < 0.0 {
            p[q].sup()
        } else {
            p[q].inf()
        };
    }
    let zs = rm.newton(&points(&ps), &zt).unwrap();
    let d = (0..3).map(|k| (zs[k] - zt[k]).abs()).fold(0.0, f64::max);
    assert!(d > 0.01, "the corner pose is only {d} m from the centre");
    let x: [Interval; 6] = std::array::from_fn(|k| crate::interval::iv(zs[k] - 1e-9, zs[k] + 1e-9));
    // affine: x(p*) - zt in S (p* - p~) + r
    let (s, r) = rm.affine(&p, &pm, &zt, &x).unwrap();
    for i in 0..6 {
        let mut v = pt(zs[i]) - pt(zt[i]);
        for c in 0..NP {
            v -= pt(s[i][c]) * (pt(ps[c]) - pm[c]);
        }
        let v = v + crate::interval::iv(-1e-8, 1e-8);
        assert!(
            !v.disjoint(r[i]),
            "affine, row {i}: x(p*) - zt - S (p* - p~) = {v:?} not in r = {:?}",
            r[i]
        );
    }
    // block of the tensions with the pose box X: mu(p*) inside
    let mut other = points(&zt);
    other[..6].copy_from_slice(&x);
    let mu = rm.block(&p, &pm, &zt, &other, 6, None).unwrap();
    let aff = rm.affine(&p, &pm, &zt, &x).unwrap();
    let mu2 = rm.block(&p, &pm, &zt, &other, 6, Some(&aff)).unwrap();
    for k in 0..6 {
        let m = crate::interval::iv(zs[6 + k] - 1e-9, zs[6 + k] + 1e-9);
        assert!(
            !m.disjoint(mu[k]),
            "block, mu {k}: {} not in {:?}",
            zs[6 + k],
            mu[k]
        );
        assert!(
            !m.disjoint(mu2[k]),
            "block (affine), mu {k}: {} not in {:?}",
            zs[6 + k],
            mu2[k]
        );
    }
}

/// The hand-written Jacobians agree with central differences of the residual.
#[test]
fn jacobians_match_finite_differences() {
    let robot = example();
    let c0 = pt3([0.0, 1.0, 2.0]);
    let zero = [pt(0.0); 3];
    let dc = [pt(0.1), pt(-0.2), pt(0.05)];
    let dv = [pt(-0.03), pt(0.02), pt(0.07)];
    let nominal = move |t: Interval, v: Interval| -> Result<NominalJet> {
        Ok((
            std::array::from_fn(|k| c0[k] + t * dc[k] + v * dv[k]),
            dc,
            dv,
        ))
    };
    let _ = zero;
    let opt = UncertainOptions::default();
    let rot = Rotation::from_rpy_deg([5.0, -3.0, 10.0]).unwrap();
    let m = paper_cc_model(&robot, &rot, &opt, &nominal);
    let z0: [f64; NZ] = [
        0.01, -0.02, 0.005, 0.01, -0.02, 0.03, 1.0, 2.0, 0.5, 1.5, 0.7, 0.3,
    ];
    let mut p0 = [0.0; NP];
    for k in 0..NP {
        p0[k] = 0.001 * ((k as f64) * 0.7).sin();
    }
    p0[T] = 0.3;
    p0[V] = -0.2;
    let h = |z: &[f64; NZ], p: &[f64; NP]| -> [f64; NZ] {
        let (zi, pi) = (points(z), points(p));
        mids(&m.residual(&m.geo(&zi, &pi).unwrap(), &zi, &pi))
    };
    let g = m.geo(&points(&z0), &points(&p0)).unwrap();
    let jz = m.jac_z(&g, &points(&z0), &points(&p0));
    let jp = m.jac_p(&g, &points(&z0));
    finite_differences("dz", |z| h(z, &p0), z0, |i, k| jz[i][k].mid());
    finite_differences("dp", |p| h(&z0, p), p0, |i, k| jp[i][k].mid());
}

/// Checks `jac(i, k)`, the derivative of row `i` of `f` in `x[k]` at `x0`, against the central
/// difference with step 1e-6 (relative error 1e-6).
fn finite_differences<const N: usize>(
    what: &str,
    f: impl Fn(&[f64; N]) -> [f64; NZ],
    x0: [f64; N],
    jac: impl Fn(usize, usize) -> f64,
) {
    let eps = 1e-6;
    for k in 0..N {
        let (mut a, mut b) = (x0, x0);
        a[k] += eps;
        b[k] -= eps;
        let (ha, hb) = (f(&a), f(&b));
        for i in 0..NZ {
            let fd = (ha[i] - hb[i]) / (2.0 * eps);
            assert!(
                (fd - jac(i, k)).abs() < 1e-6 * (1.0 + fd.abs()),
                "{what}: row {i} col {k}: fd {fd} vs {}",
                jac(i, k)
            );
        }
    }
}

/// The direct enclosure of the real model over the paper's whole parameter box holds, for
/// sampled models (corners and interior points, solved by float Newton), the parallelotope
/// form of the pose `x(p) - x~ - S (p - p~) ∈ E` and the tensions.
#[test]
fn direct_enclosure_holds_sampled_models() {
    let robot = example();
    let nominal = fixed_pose([0.0, 1.0, 2.0]);
    let opt = UncertainOptions::default();
    let real = paper_cc_model(&robot, &Rotation::identity(), &opt, &nominal);
    check_direct_samples(&real, &real.root, 300);
}

/// The two cases where only the first-order forms of the Krawczyk gaps let the root box pass:
/// the paper's bounds at (1, -0.4, 2) on the circle, and scaled by 1.5 at (0, 1, 2); `f` gets
/// the model and a label.
fn gap_cases(f: impl Fn(&Model, &str)) {
    let robot = example();
    for (c, s) in [([1.0, -0.4, 2.0], 1.0), ([0.0, 1.0, 2.0], 1.5)] {
        let nominal = fixed_pose(c);
        let base = UncertainOptions::default();
        let opt = UncertainOptions {
            bounds: base.bounds.scaled(s),
            ..base
        };
        let real = paper_cc_model(&robot, &Rotation::identity(), &opt, &nominal);
        f(&real, &format!("{c:?} x{s}"));
    }
}

/// The same in the [`gap_cases`], where only the first-order forms of the Krawczyk gaps let
/// the root box pass (`direct::gap_form`; the interval evaluation over the hull fails there).
#[test]
fn direct_enclosure_with_the_gap_forms_holds_sampled_models() {
    gap_cases(|real, _| check_direct_samples(real, &real.root, 300));
}

/// Every sampled point `(c(p) + e, p)` of the box `p` (corners and interior points, `e` in
/// `ex`) has its `I - Y J` (the block at `(b, b)` of the Jacobian, `Y` the given
/// preconditioner) inside `gap`.
#[allow(clippy::too_many_arguments)]
fn check_gap_samples(
    real: &Model,
    p: &[Interval; NP],
    ex: &[Interval; 6],
    (gap, y, zt, sx): &super::direct::GapForTests,
    block: usize,
    seed: u64,
    what: &str,
) {
    let pm = mids(p);
    let mut rnd = rng(seed);
    for n in 0..300 {
        let ps = sample(p, n % 2 == 0, &mut rnd);
        let mut z = points(zt);
        for i in 0..6 {
            let c: f64 = zt[i] + (0..NP).map(|k| sx[i][k] * (ps[k] - pm[k])).sum::<f64>();
            let e = if n % 3 == 0 {
                ex[i].inf().max(ex[i].sup().min(0.0))
            } else {
                ex[i].inf() + rnd() * ex[i].wid()
            };
            z[i] = pt(c + e);
        }
        let pp = points(&ps);
        let g = real.geo(&z, &pp).unwrap();
        let jz = real.jac_z(&g, &z, &pp);
        for i in 0..6 {
            for a in 0..6 {
                let v = super::model::i_minus_yj(y, i, a, &jz, block, block).mid();
                assert!(
                    gap[i][a].inf() - 1e-12 <= v && v <= gap[i][a].sup() + 1e-12,
                    "{what}, sample {n}, entry ({i}, {a}): {v} not in {:?}",
                    gap[i][a]
                );
            }
        }
    }
}

/// The first-order forms of the Krawczyk gaps hold the sampled Jacobians: the pose gap
/// (`direct::fk_gap`, `I - Y J_x`) and the statics gap's form alone (`direct::gap_form` on
/// `G_mu`, `I - Y2 G_mu`, before it meets the interval evaluation over the hull), at sampled
/// points `(c(p) + e, p)` (corners and interior points, `e` in the pose remainder of the
/// direct enclosure) of the paper's box at (1, -0.4, 2) and of the box scaled by 1.5 at
/// (0, 1, 2). The statics form shrunk to a fifth of its radius misses samples (measured: the
/// first sample already).
#[test]
fn gap_forms_hold_sampled_jacobians() {
    gap_cases(|real, case| {
        let p = real.root;
        let ex = real.direct(&p, &[0.0; NZ]).expect("the root box passes").ex;
        let pose = real.fk_gap_for_tests(&p, &ex).unwrap();
        check_gap_samples(real, &p, &ex, &pose, 0, 99, &format!("pose gap {case}"));
        let statics = real.statics_gap_form_for_tests(&p, &ex).unwrap();
        assert!(statics.0.iter().flatten().all(|g| g.wid().is_finite()));
        check_gap_samples(
            real,
            &p,
            &ex,
            &statics,
            6,
            7,
            &format!("statics gap {case}"),
        );
    });
}

/// The branch check of the paving (`pave::same_branch_at`): the enclosure of a box and one of
/// its halves agree at the half's centre; a parallelotope moved off the solution (as another
/// FK branch would be) is refused.
#[test]
fn branch_check_refuses_a_parallelotope_without_the_solution() {
    let robot = example();
    let nominal = fixed_pose([1.0, -0.4, 2.0]);
    let opt = UncertainOptions::default();
    let real = paper_cc_model(&robot, &Rotation::identity(), &opt, &nominal);
    let p = real.root;
    let d = real.direct(&p, &[0.0; NZ]).expect("the root box passes");
    let mut half = p;
    half[6] = crate::interval::iv(p[6].inf(), p[6].mid());
    let dh = real.direct(&half, &d.zt).expect("the half passes");
    let at = mids(&half);
    assert!(real.same_branch_at(&at, &d.zt, [(&d, &p), (&dh, &half)]));
    let mut moved = dh.clone();
    moved.zt[0] += 3.0 * dh.ex[0].wid();
    assert!(!real.same_branch_at(&at, &d.zt, [(&d, &p), (&moved, &half)]));
}

/// Monte Carlo: float FK solutions of sampled models of `p` (corners and interior points,
/// the carrier's parameters included) lie in the direct enclosure of `p` (pose remainder,
/// pose box, tensions).
fn check_direct_samples(real: &Model, p: &[Interval; NP], samples: usize) {
    let p = *p;
    let d = real
        .direct(&p, &[0.0; NZ])
        .expect("the direct test encloses the box");
    let pm = mids(&p);
    let mut rnd = rng(12345);
    for n in 0..samples {
        let ps = sample(&p, n % 2 == 0, &mut rnd);
        let z = real
            .newton(&points(&ps), &d.zt)
            .expect("float FK of a sample");
        for i in 0..6 {
            let lin: f64 = (0..NP).map(|k| d.sx[i][k] * (ps[k] - pm[k])).sum();
            let r = z[i] - d.zt[i] - lin;
            assert!(
                d.ex[i].inf() - 1e-12 <= r && r <= d.ex[i].sup() + 1e-12,
                "sample {n}, pose {i}: remainder {r} not in {:?}",
                d.ex[i]
            );
            assert!(
                d.x[i].contains(z[i])
                    || (d.x[i].inf() - 1e-12 <= z[i] && z[i] <= d.x[i].sup() + 1e-12)
            );
        }
        let t = real.tensions(&points(&z), &points(&ps)).unwrap();
        for j in 0..6 {
            let x = t[j].mid();
            assert!(
                d.tau[j].inf() - 1e-9 <= x && x <= d.tau[j].sup() + 1e-9,
                "sample {n}, tension {j}: {x} not in {:?}",
                d.tau[j]
            );
        }
    }
}

/// The circle of the paper, `(1 + 0.4 cos t, 0.4 sin t, 2)`, as a nominal function.
fn circle(t: Interval, _v: Interval) -> Result<NominalJet> {
    let r = pt(0.4);
    Ok((
        [pt(1.0) + r * t.cos(), r * t.sin(), pt(2.0)],
        [-(r * t.sin()), r * t.cos(), pt(0.0)],
        [pt(0.0); 3],
    ))
}

/// The disk of the paper, `(1 + u cos v, u sin v, 2)`.
fn disk(u: Interval, v: Interval) -> Result<NominalJet> {
    Ok((
        [pt(1.0) + u * v.cos(), u * v.sin(), pt(2.0)],
        [v.cos(), v.sin(), pt(0.0)],
        [-(u * v.sin()), u * v.cos(), pt(0.0)],
    ))
}

/// Along a path the direct enclosure of a piece (the path parameter an interval parameter,
/// entering by the mean-value term) holds every sampled model at every sampled `t`.
#[test]
fn direct_enclosure_on_a_path_piece_holds_sampled_models() {
    carrier_samples([crate::interval::iv(0.3, 0.33), pt(0.0)], &circle);
}

/// Over a surface: the same for a cell of the disk (both parameters intervals).
#[test]
fn direct_enclosure_on_a_surface_cell_holds_sampled_models() {
    carrier_samples(
        [
            crate::interval::iv(0.395, 0.4),
            crate::interval::iv(0.3, 0.31),
        ],
        &disk,
    );
}

/// [`check_direct_samples`] on the paper's CC over the carrier box `c` of `nominal`.
fn carrier_samples(c: [Interval; 2], nominal: &NominalFn) {
    let m = paper_carrier_model(&example(), c, nominal);
    check_direct_samples(&m, &m.root, 200);
}

/// The model of the paper's CC [3..8] with the paper's bounds on the carrier box `c` of
/// `nominal` (identity orientation).
fn paper_carrier_model<'a>(
    robot: &Robot,
    c: [Interval; 2],
    nominal: &'a NominalFn<'a>,
) -> Model<'a> {
    let opt = UncertainOptions::default();
    model(
        robot,
        &Rotation::identity(),
        &[3, 4, 5, 6, 7, 8],
        &opt.bounds,
        &opt,
        c,
        nominal,
    )
    .unwrap()
}

/// The residual with some local variables moved (variable, step).
type Residual<'a> = dyn Fn(&[(usize, f64)]) -> [f64; NZ] + 'a;

/// The hand-written first and second derivatives of the direct method ([`super::direct`]):
/// each cable's vectors `r = R b`, `v` and its FK row, force and moment terms in the 13 local
/// variables `w = (dc, delta, alpha_j, beta_j, last)` (`last`: `eps_j` for the FK row, `mu_j`
/// for the statics) and the weight's moment in `delta`, against central differences of the
/// float model (the residual itself, evaluated at points) at random poses and parameters.
/// A cable's statics terms are isolated by zeroing the other tensions and the weight.
#[test]
fn direct_hessians_match_finite_differences() {
    use super::hessian::{fk_hessian, rotation_second, statics_hessians, Derivatives};
    let robot = example();
    let nominal = fixed_pose([0.0, 1.0, 2.0]);
    let opt = UncertainOptions::default();
    let rot = Rotation::from_rpy_deg([5.0, -3.0, 10.0]).unwrap();
    // the centre of mass off C (the paper's is at C), so that the weight has a moment
    let m = Model {
        com: [0.05, -0.03, 0.1],
        ..paper_cc_model(&robot, &rot, &opt, &nominal)
    };
    let no_weight = Model {
        fz: pt(0.0),
        ..m.clone()
    };
    let mut seed = 987654321u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        2.0 * ((seed >> 11) as f64 / (1u64 << 53) as f64) - 1.0
    };
    // second differences with step h: truncation ~h^2, rounding ~1e-15 / h^2
    let (h1, h2) = (1e-6, 1e-4);
    let tol = |x: f64, h: f64| (1e2 * h * h + 1e-13 / (h * h)) * (1.0 + x.abs());
    let mut checked = 0;
    for n in 0..6 {
        let mut z0 = [0.0; NZ];
        for k in 0..3 {
            z0[k] = 0.03 * rnd();
            z0[3 + k] = 0.2 * rnd();
        }
        for k in 6..NZ {
            z0[k] = 1.5 + rnd();
        }
        let mut p0 = [0.0; NP];
        for v in p0.iter_mut().take(T) {
            *v = 0.01 * rnd();
        }
        let j = n % 6;
        let q = 7 * j;
        // slot of local variable a in (z, p); `mu`: the statics' last variable
        let slot = |a: usize, mu: bool| -> (bool, usize) {
            match a {
                0..=5 => (true, a),
                6..=11 => (false, q + a - 6),
                _ if mu => (true, 6 + j),
                _ => (false, q + 6),
            }
        };
        let moved = |mu: bool, d: &[(usize, f64)]| -> ([f64; NZ], [f64; NP]) {
            let (mut z, mut p) = (z0, p0);
            for &(a, s) in d {
                match slot(a, mu) {
                    (true, k) => z[k] += s,
                    (false, k) => p[k] += s,
                }
            }
            (z, p)
        };
        // the residual of `model`, the other tensions zeroed for the statics
        let res = |model: &Model, mu: bool, d: &[(usize, f64)]| -> [f64; NZ] {
            let (mut z, p) = moved(mu, d);
            if mu {
                for l in (0..6).filter(|&l| l != j) {
                    z[6 + l] = 0.0;
                }
            }
            let (zi, pi) = (points(&z), points(&p));
            mids(&model.residual(&model.geo(&zi, &pi).unwrap(), &zi, &pi))
        };
        let geo_at = |d: &[(usize, f64)]| {
            let (z, p) = moved(false, d);
            m.geo(&points(&z), &points(&p)).unwrap()
        };
        // the analytic derivatives at (z0, p0)
        let (zi, pi) = (points(&z0), points(&p0));
        let g = m.geo(&zi, &pi).unwrap();
        let dl = [zi[3], zi[4], zi[5]];
        let (_, ek) = rotation_offset(&dl);
        let r0ek: [Mat3; 3] = std::array::from_fn(|k| mat_mul(&m.r0, &ek[k]));
        let e2 = rotation_second(&dl);
        let b = m.real_attachment(&pi, j);
        let der = Derivatives::new(&g, j, &b, &r0ek, &e2, &m.r0);
        let hf = fk_hessian(&g, j, &der);
        let hs = statics_hessians(&g, j, &der, zi[6 + j]);
        let hw = m.weight_hessian(&e2);
        for a in 0..13 {
            // first derivatives of r and v (the statics' `mu_j` moves neither)
            let (gp, gm) = (geo_at(&[(a, h1)]), geo_at(&[(a, -h1)]));
            for k in 0..3 {
                let fdr = (gp.r[j][k].mid() - gm.r[j][k].mid()) / (2.0 * h1);
                let fdv = (gp.v[j][k].mid() - gm.v[j][k].mid()) / (2.0 * h1);
                let (dr, dv) = (der.dr[a][k].mid(), der.dv[a][k].mid());
                assert!(
                    (fdr - dr).abs() < 1e-6 * (1.0 + dr.abs()),
                    "{n} dr {a} {k}: {fdr} vs {dr}"
                );
                assert!(
                    (fdv - dv).abs() < 1e-6 * (1.0 + dv.abs()),
                    "{n} dv {a} {k}: {fdv} vs {dv}"
                );
            }
            for c in 0..13 {
                let second = |f: &Residual, i: usize| -> f64 {
                    let e = |sa: f64, sc: f64| f(&[(a, sa * h2), (c, sc * h2)])[i];
                    (e(1.0, 1.0) - e(1.0, -1.0) - e(-1.0, 1.0) + e(-1.0, -1.0)) / (4.0 * h2 * h2)
                };
                let fk = |d: &[(usize, f64)]| res(&m, false, d);
                let fd = second(&fk, j);
                let x = hf[a][c].mid();
                assert!(
                    (fd - x).abs() < tol(x, h2),
                    "{n} FK row {j} H[{a}][{c}]: fd {fd} vs {x}"
                );
                let st = |d: &[(usize, f64)]| res(&no_weight, true, d);
                for r in 0..6 {
                    let fd = second(&st, 6 + r);
                    let x = hs[r][a][c].mid();
                    assert!(
                        (fd - x).abs() < tol(x, h2),
                        "{n} statics row {r} cable {j} H[{a}][{c}]: fd {fd} vs {x}"
                    );
                }
                if (3..6).contains(&a) && (3..6).contains(&c) {
                    // the weight alone: every tension zero
                    let wt = |d: &[(usize, f64)]| {
                        let (mut z, p) = moved(false, d);
                        for k in 6..NZ {
                            z[k] = 0.0;
                        }
                        let (zi, pi) = (points(&z), points(&p));
                        mids(&m.residual(&m.geo(&zi, &pi).unwrap(), &zi, &pi))
                    };
                    for r in 0..6 {
                        let fd = second(&wt, 6 + r);
                        let x = hw[r][a - 3][c - 3].mid();
                        assert!(
                            (fd - x).abs() < tol(x, h2),
                            "{n} weight row {r} H[{a}][{c}]: fd {fd} vs {x}"
                        );
                    }
                }
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 6 * 13 * 13);
}

/// A measurement (`--ignored`): along the paper's circle (CC [3..8], the paper's bounds),
/// each tension's nominal value, its float worst case over every model (any pose,
/// [`Model::float_worst`]) and over the models whose pose is in the ball (the scan's
/// `in_ball_worst`), per `t`.
#[test]
#[ignore]
fn circle_float_worst_scan() {
    let robot = example();
    let n = 160;
    for s in 0..n {
        let t = s as f64 * std::f64::consts::TAU / n as f64;
        let m = paper_carrier_model(&robot, [pt(t), pt(0.0)], &circle);
        let pm = points(&mids(&m.root));
        let z0 = m.newton(&pm, &[0.0; NZ]).unwrap();
        let tau0 = m.tensions(&points(&z0), &pm).unwrap();
        let mut line = format!("t {t:.4}:");
        for i in 0..6 {
            let w = m.float_worst(&m.root, i, &z0, false).unwrap_or(f64::NAN);
            let b = super::scan::in_ball_worst(&m, &m.root, i, &z0).map_or(f64::NAN, |b| b.2);
            line += &format!(" {:.3}/{:.3}/{:.3}", tau0[i].mid(), w, b);
        }
        eprintln!("{line}");
    }
}

/// The witness scan ([`super::scan::scan_carrier`]) certifies a model of the paper's
/// circle, and one of its disk, with a negative tension and the pose in the ball (around
/// t = 4.07, where the float worst case of cable 5 with the pose in the ball is about
/// -0.043 N); a float Newton solve of the witness's model from the nominal pose agrees.
#[test]
fn the_scan_finds_witnesses_on_the_circle_and_the_disk() {
    let robot = example();
    let opt = UncertainOptions::default();
    let tau = crate::interval::iv(0.0, std::f64::consts::TAU);
    let cases: [([Interval; 2], &NominalFn); 2] = [
        ([tau, pt(0.0)], &circle),
        ([crate::interval::iv(0.0, 0.4), tau], &disk),
    ];
    for (c, nominal) in cases {
        let m = paper_carrier_model(&robot, c, nominal);
        let super::scan::Scan::Witness(w) = super::scan::scan_carrier(&m) else {
            panic!("no witness");
        };
        let k = m.cables.iter().position(|&c| c == w.cable).unwrap();
        assert!(w.tensions[k].sup() < 0.0);
        let (u0, v0) = (w.t.expect("the witness's t"), w.v.unwrap_or(0.0));
        let angle = if c[1].wid() > 0.0 { v0 } else { u0 };
        assert!((3.4..4.7).contains(&angle), "angle {angle}");
        // the witness's model, as parameters, solved in floats
        let mut p = [pt(0.0); NP];
        p[T] = pt(u0);
        p[V] = pt(v0);
        let (c0, _, _) = nominal(pt(u0), pt(v0)).unwrap();
        for j in 0..6 {
            for l in 0..3 {
                p[7 * j + l] = pt(w.anchors[j][l]) - pt(m.anchors[j][l]);
                p[7 * j + 3 + l] = pt(w.attachments[j][l]) - pt(m.attach[j][l]);
                assert!(p[7 * j + l].mag() <= opt.bounds.anchor);
                assert!(p[7 * j + 3 + l].mag() <= opt.bounds.attachment);
            }
            let dn = sub(
                &add(&c0, &mat_vec(&m.r0, &pt3(m.attach[j]))),
                &pt3(m.anchors[j]),
            );
            p[7 * j + 6] = pt(w.lengths[j]) - crate::interval::norm3(&dn);
            assert!(p[7 * j + 6].mag() <= opt.bounds.length);
        }
        let z = m.newton(&points(&mids(&p)), &[0.0; NZ]).unwrap();
        let tf = m.tensions(&points(&z), &points(&mids(&p))).unwrap();
        assert!(tf[k].mid() < 0.0 && w.tensions[k].contains(tf[k].mid()));
    }
}

/// An empty tension enclosure (its lower end is `+inf`) is never read as proven positive.
#[test]
fn an_empty_enclosure_is_not_a_positive_tension() {
    assert!(!proven_positive(&Interval::EMPTY));
    assert!(!proven_positive(&crate::interval::iv(-1e-3, 1.0)));
    assert!(proven_positive(&crate::interval::iv(1e-3, 1.0)));
}
