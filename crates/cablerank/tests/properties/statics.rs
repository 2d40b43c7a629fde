//! Property tests of the statics: certified tensions against a floating-point solve on random
//! robots with 7 to 12 cables, and invariance under renumbering, rigid motions and mass.

use crate::{common, predicted_pose_error};
use cablerank::interval::{pt, Interval};
use cablerank::statics::tensions;
use cablerank::{configurations, Pose, Robot, Status};
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::{BTreeMap, BTreeSet};

fn binomial(n: usize, k: usize) -> usize {
    (0..k).fold(1, |acc, i| acc * (n - i) / (i + 1))
}

#[test]
fn statics_agree_with_a_float_solve_on_random_robots() {
    let mut rng = ChaCha8Rng::seed_from_u64(0x5EED_0001);
    let (mut n_poses, mut n_rejected, mut n_ccs) = (0usize, 0usize, 0usize);
    let mut counts: BTreeMap<&str, usize> = BTreeMap::new();
    let mut margin_checked = 0usize;
    for m in 7..=12 {
        for _ in 0..6 {
            let robot = common::random_robot(&mut rng, m);
            let w = robot.mass() * robot.gravity();
            for k in 0..4 {
                // half inside the frame, half anywhere (exercises the rejections)
                let pos = if k % 2 == 0 {
                    common::random_position(&mut rng)
                } else {
                    [
                        rng.gen_range(-8.0..8.0),
                        rng.gen_range(-6.5..6.5),
                        rng.gen_range(0.0..6.5),
                    ]
                };
                let pose = Pose::new(pos).unwrap();
                let res = configurations(&robot, &pose);
                match (predicted_pose_error(&robot, pos), &res) {
                    (Err(kind), Err(e)) => {
                        assert_eq!(e.kind(), kind, "robot {m} cables, pose {pos:?}: {e}");
                        n_rejected += 1;
                        continue;
                    }
                    (Ok(()), Ok(_)) => {}
                    (p, r) => panic!(
                        "robot with {m} cables at {pos:?}: predicted {p:?}, core says {:?}",
                        r.as_ref().map(|_| ()).map_err(|e| e.to_string())
                    ),
                }
                let ccs = res.unwrap();
                n_poses += 1;
                assert_eq!(ccs.len(), binomial(m, 6));
                for cc in &ccs {
                    n_ccs += 1;
                    *counts.entry(cc.status.as_str()).or_default() += 1;
                    let f = common::float_tensions(&robot, pos, &cc.cables).expect("float solve");
                    let kappa = common::float_condition(&robot, pos, &cc.cables);
                    let fmax = f.iter().fold(0.0f64, |a, x| a.max(x.abs()));
                    // forward error bound of a backward-stable float solve (generous)
                    let ferr = kappa * 1e-14 * fmax;
                    let ctx = format!("robot {m} cables (mass {}), pose {pos:?}, CC {:?}: float {f:?}, kappa {kappa:.2e}, core {:?} {:?} {:?}", robot.mass(), cc.cables, cc.status, cc.tensions, cc.reason);
                    let fmin = f.iter().cloned().fold(f64::INFINITY, f64::min);
                    let clear = 1e-6 * w;
                    let trustworthy = ferr < 0.1 * clear;
                    if trustworthy && fmin > clear {
                        assert_eq!(cc.status, Status::Valid, "{ctx}");
                        margin_checked += 1;
                    } else if trustworthy && fmin < -clear {
                        assert_eq!(cc.status, Status::Invalid, "{ctx}");
                        margin_checked += 1;
                    }
                    if fmin < -clear - ferr {
                        assert_ne!(
                            cc.status,
                            Status::Valid,
                            "clearly negative float tension, {ctx}"
                        );
                    }
                    // certified claims against the float solve
                    match cc.status {
                        Status::Valid => assert!(f.iter().all(|&x| x > -ferr - 1e-9 * w), "{ctx}"),
                        Status::Invalid => assert!(f.iter().any(|&x| x < ferr + 1e-9 * w), "{ctx}"),
                        Status::Undecided => {
                            assert!(cc.reason.is_some(), "{ctx}");
                            assert!(
                                !trustworthy || fmin.abs() <= clear,
                                "undecided with a clear float margin: {ctx}"
                            );
                        }
                    }
                    if cc.status != Status::Undecided {
                        let t = cc.tensions.as_ref().expect("tensions of a decided CC");
                        assert_eq!(t.len(), 6);
                        for (x, enc) in f.iter().zip(t) {
                            let slack = 1e-9 * enc.mag().max(x.abs()) + ferr;
                            assert!(
                                enc.inf() - slack <= *x && *x <= enc.sup() + slack,
                                "enclosure {enc:?} misses {x}: {ctx}"
                            );
                        }
                        // the proven sign of det M_S agrees with the float determinant
                        let d = common::det6(common::float_matrix(&robot, pos, &cc.cables, None));
                        if kappa < 1e8 {
                            assert_eq!(cc.det_sign, Some(if d > 0.0 { 1 } else { -1 }), "{ctx}");
                        }
                    }
                }
            }
        }
    }
    eprintln!("statics: {n_poses} poses ({n_rejected} rejected), {n_ccs} CCs, {counts:?}, {margin_checked} with a clear float margin");
    assert!(n_poses >= 60 && n_rejected >= 10, "{n_poses} {n_rejected}");
    assert!(
        counts.get("valid").copied().unwrap_or(0) >= 100,
        "{counts:?}"
    );
    assert!(
        counts.get("invalid").copied().unwrap_or(0) >= 1000,
        "{counts:?}"
    );
    assert!(
        margin_checked as f64 >= 0.99 * n_ccs as f64,
        "{margin_checked} of {n_ccs}"
    );
}

#[test]
fn single_cc_tensions_equal_the_enumeration() {
    let mut rng = ChaCha8Rng::seed_from_u64(0x5EED_0002);
    let robot = common::random_robot(&mut rng, 12);
    let pos = [0.3, -0.4, 1.5];
    let pose = Pose::new(pos).unwrap();
    let all = configurations(&robot, &pose).unwrap();
    assert_eq!(all.len(), 924);
    for cc in all.iter().step_by(37) {
        // any order of the same cables gives the same (sorted) answer
        let mut shuffled = cc.cables.clone();
        shuffled.shuffle(&mut rng);
        let one = tensions(&robot, &pose, &shuffled).unwrap();
        assert_eq!(one.cables, cc.cables);
        assert_eq!(one.status, cc.status);
        assert_eq!(one.det_sign, cc.det_sign);
        match (&one.tensions, &cc.tensions) {
            (Some(a), Some(b)) => {
                assert!(a.iter().zip(b).all(|(x, y)| common::overlap(*x, *y, 0.0)))
            }
            (None, None) => {}
            other => panic!("{other:?}"),
        }
    }
}

/// Compare the CCs of `a` with those of `b`, where cable `k` (1-based) of `b` is cable
/// `map[k-1]` (1-based) of `a`; `scale` encloses the ratio of the tensions (b / a) and
/// `rel_slack` the allowed relative floating-point discrepancy.
#[allow(clippy::too_many_arguments)]
fn compare_statics(
    a: &Robot,
    pa: [f64; 3],
    b: &Robot,
    pb: [f64; 3],
    map: &[usize],
    scale: Interval,
    rel_slack: f64,
    what: &str,
) -> usize {
    let ca = configurations(a, &Pose::new(pa).unwrap()).unwrap();
    let cb = configurations(b, &Pose::new(pb).unwrap()).unwrap();
    assert_eq!(ca.len(), cb.len());
    let by_set: BTreeMap<Vec<usize>, &cablerank::statics::CcTensions> =
        ca.iter().map(|c| (c.cables.clone(), c)).collect();
    let valid_a: BTreeSet<Vec<usize>> = ca
        .iter()
        .filter(|c| c.status == Status::Valid)
        .map(|c| c.cables.clone())
        .collect();
    let mut valid_b_mapped = BTreeSet::new();
    let mut compared = 0;
    for cbb in &cb {
        let mut orig: Vec<(usize, usize)> = cbb
            .cables
            .iter()
            .enumerate()
            .map(|(j, &k)| (map[k - 1], j))
            .collect();
        orig.sort();
        let key: Vec<usize> = orig.iter().map(|x| x.0).collect();
        let caa = by_set[&key];
        let ctx = format!(
            "{what}: CC {:?} of the original = {:?} of the transformed: {:?} {:?} vs {:?} {:?}",
            key, cbb.cables, caa.status, caa.tensions, cbb.status, cbb.tensions
        );
        assert_eq!(caa.status, cbb.status, "{ctx}");
        if cbb.status == Status::Valid {
            valid_b_mapped.insert(key.clone());
        }
        if let (Some(ta), Some(tb)) = (&caa.tensions, &cbb.tensions) {
            for (ia, &(_, jb)) in orig.iter().enumerate() {
                let expect = ta[ia] * scale;
                let got = tb[jb];
                let slack = rel_slack * expect.mag().max(got.mag());
                assert!(
                    common::overlap(expect, got, slack),
                    "tension of cable {}: {expect:?} vs {got:?}; {ctx}",
                    key[ia]
                );
            }
            compared += 1;
        } else {
            assert!(caa.tensions.is_none() && cbb.tensions.is_none(), "{ctx}");
        }
    }
    assert_eq!(
        valid_a, valid_b_mapped,
        "{what}: the valid CCs do not map through"
    );
    compared
}

#[test]
fn statics_are_invariant_under_renumbering_rigid_motion_and_mass() {
    let mut rng = ChaCha8Rng::seed_from_u64(0x5EED_0003);
    let mut compared = 0;
    let mut robots = vec![
        (common::example_robot(), [0.0, 1.0, 2.0]),
        (common::example_robot(), [1.0, 0.0, 2.0]),
    ];
    for m in [7, 8, 9, 10, 12] {
        let r = common::random_robot(&mut rng, m);
        let p = common::random_position(&mut rng);
        robots.push((r, p));
    }
    for (robot, pos) in &robots {
        let m = robot.num_cables();
        let id: Vec<usize> = (1..=m).collect();
        if predicted_pose_error(robot, *pos).is_err() {
            continue;
        }
        // renumbering
        let mut order: Vec<usize> = (0..m).collect();
        order.shuffle(&mut rng);
        let map: Vec<usize> = order.iter().map(|i| i + 1).collect();
        compared += compare_statics(
            robot,
            *pos,
            &robot.permuted(&order).unwrap(),
            *pos,
            &map,
            pt(1.0),
            0.0,
            "renumbering",
        );
        // translation (exact for the example robot: then the real problem is identical and
        // the enclosures must intersect with no slack)
        let v = [0.25, 0.25, 0.5];
        let moved = common::translated(robot, v);
        let exact = robot
            .cables()
            .iter()
            .all(|c| (0..3).all(|k| common::exact_sum(c.anchor[k], v[k])))
            && (0..3).all(|k| common::exact_sum(pos[k], v[k]));
        if robot.name() == "merlet2015-8cable" {
            assert!(exact);
        }
        let pv = [pos[0] + v[0], pos[1] + v[1], pos[2] + v[2]];
        compared += compare_statics(
            robot,
            *pos,
            &moved,
            pv,
            &id,
            pt(1.0),
            if exact { 0.0 } else { 1e-9 },
            "translation",
        );
        // rotation by 90 degrees about z (exact) and by a generic angle
        compared += compare_statics(
            robot,
            *pos,
            &common::rotated_z(robot, 0.0, 1.0),
            common::rot_z(*pos, 0.0, 1.0),
            &id,
            pt(1.0),
            0.0,
            "rotation by 90 deg",
        );
        let (c, s) = (0.37f64.cos(), 0.37f64.sin());
        let rp = common::rot_z(*pos, c, s);
        let rr = common::rotated_z(robot, c, s);
        if predicted_pose_error(&rr, rp).is_ok() {
            compared += compare_statics(
                robot,
                *pos,
                &rr,
                rp,
                &id,
                pt(1.0),
                1e-9,
                "rotation by 0.37 rad",
            );
        }
        // mass: tensions scale by exactly the ratio of the masses
        for k in [2.0, 3.7, 0.013] {
            let heavy = robot.with_mass(robot.mass() * k).unwrap();
            let ratio = pt(heavy.mass()) / pt(robot.mass());
            compared += compare_statics(
                robot,
                *pos,
                &heavy,
                *pos,
                &id,
                ratio,
                0.0,
                &format!("mass x{k}"),
            );
        }
    }
    assert!(compared > 2000, "{compared}");
}
