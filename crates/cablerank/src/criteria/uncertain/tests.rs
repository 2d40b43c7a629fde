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
        pt(0.0),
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
    let c0 = pt3([0.0, 1.0, 2.0]);
    let zero = [pt(0.0); 3];
    let nominal = move |_t: Interval| -> Result<([Interval; 3], [Interval; 3])> { Ok((c0, zero)) };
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
    let nominal = move |t: Interval| -> Result<([Interval; 3], [Interval; 3])> {
        Ok((
            [c0[0] + t * dc[0], c0[1] + t * dc[1], c0[2] + t * dc[2]],
            dc,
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
    let c0 = pt3([0.0, 1.0, 2.0]);
    let zero = [pt(0.0); 3];
    let nominal = move |_t: Interval| -> Result<([Interval; 3], [Interval; 3])> { Ok((c0, zero)) };
    let opt = UncertainOptions::default();
    let real = paper_cc_model(&robot, &Rotation::identity(), &opt, &nominal);
    let p = real.root;
    let d = real
        .direct(&p, &[0.0; NZ])
        .expect("the direct test encloses the paper's box");
    let pm = mids(&p);
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for n in 0..300 {
        let ps: [f64; NP] = std::array::from_fn(|k| {
            let u = rnd();
            let u = if n % 2 == 0 {
                (u < 0.5) as u8 as f64
            } else {
                u
            };
            p[k].inf() + u * p[k].wid()
        });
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
