//! Property tests of the core: certified statics against a floating-point solve on random
//! robots, invariances (renumbering, rigid motions, mass), criterion 1 against dense
//! floating-point ray sampling with independent re-checks of every witness, and undecided
//! cases. Every random choice comes from a seeded ChaCha generator.

mod common;

use cablerank::criteria::{rank, reach, CcReach, Condition, Ranking, ReachOptions, Witness};
use cablerank::interval::{pt, Interval};
use cablerank::statics::{pose_geometry, tensions};
use cablerank::{configurations, Pose, Robot, Status};
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::{BTreeMap, BTreeSet};

fn binomial(n: usize, k: usize) -> usize {
    (0..k).fold(1, |acc, i| acc * (n - i) / (i + 1))
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// What the core must say about a pose, predicted in floating point from the geometry:
/// `Ok(())`, or the error kind.
fn predicted_pose_error(robot: &Robot, pos: [f64; 3]) -> Result<(), &'static str> {
    let (lo, hi) = robot.anchor_bounds();
    if pos[0] < lo[0] || pos[0] > hi[0] || pos[1] < lo[1] || pos[1] > hi[1] || pos[2] >= hi[2] {
        return Err("invalid_pose");
    }
    for c in robot.cables() {
        if pos[2] + c.attachment[2] >= c.anchor[2] {
            return Err("not_suspended");
        }
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// 1. Statics on random robots with 7 to 12 cables.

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

// ---------------------------------------------------------------------------------------
// 2. Invariances of the statics.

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

// ---------------------------------------------------------------------------------------
// 2b. Invariances of criterion 1 on the example robot at (0,1,2).

fn condition_key(c: Condition, map: &[usize]) -> Condition {
    match c {
        Condition::Tension { cable } => Condition::Tension {
            cable: map[cable - 1],
        },
        Condition::TensionMax { cable } => Condition::TensionMax {
            cable: map[cable - 1],
        },
        Condition::Singularity => Condition::Singularity,
    }
}

fn enclosures_overlap(
    a: cablerank::criteria::Enclosure,
    b: cablerank::criteria::Enclosure,
    slack: f64,
) -> bool {
    let ahi = a.hi.unwrap_or(f64::INFINITY);
    let bhi = b.hi.unwrap_or(f64::INFINITY);
    a.lo - slack <= bhi && b.lo - slack <= ahi
}

/// `b` is the ranking of a transformed robot whose cable `k` is cable `map[k-1]` of `a`'s.
fn compare_rankings(a: &Ranking, b: &Ranking, map: &[usize], what: &str) {
    let key = |c: &CcReach, map: &[usize]| -> Vec<usize> {
        let mut k: Vec<usize> = c.cables.iter().map(|&x| map[x - 1]).collect();
        k.sort();
        k
    };
    let id: Vec<usize> = (1..=64).collect();
    let ma: BTreeMap<Vec<usize>, &CcReach> =
        a.configurations.iter().map(|c| (key(c, &id), c)).collect();
    let mb: BTreeMap<Vec<usize>, &CcReach> =
        b.configurations.iter().map(|c| (key(c, map), c)).collect();
    assert_eq!(
        ma.keys().collect::<Vec<_>>(),
        mb.keys().collect::<Vec<_>>(),
        "{what}: ranked CCs differ"
    );
    for (k, ca) in &ma {
        let cb = mb[k];
        assert_eq!(ca.status, cb.status, "{what} {k:?}");
        assert!(
            enclosures_overlap(ca.index, cb.index, 1e-8),
            "{what} {k:?}: index {:?} vs {:?}",
            ca.index,
            cb.index
        );
        assert!(
            ca.index.width() <= 1e-9 && cb.index.width() <= 1e-9,
            "{what} {k:?}: {:?} {:?}",
            ca.index,
            cb.index
        );
        assert_eq!(ca.conditions.len(), cb.conditions.len());
        for cond in &ca.conditions {
            let other = cb
                .conditions
                .iter()
                .find(|x| condition_key(x.condition, map) == cond.condition)
                .expect("condition");
            assert!(
                enclosures_overlap(cond.distance, other.distance, 1e-8),
                "{what} {k:?} {:?}: {:?} vs {:?}",
                cond.condition,
                cond.distance,
                other.distance
            );
        }
    }
}

#[test]
fn criterion1_is_invariant_on_the_example_robot() {
    let robot = common::example_robot();
    let pos = [0.0, 1.0, 2.0];
    let opt = ReachOptions {
        tol: 1e-9,
        ..Default::default()
    };
    let base = rank(&robot, &Pose::new(pos).unwrap(), &opt).unwrap();
    assert!(base.configurations.len() >= 4);
    let id: Vec<usize> = (1..=8).collect();
    // renumbering
    let order = [6, 2, 7, 0, 3, 5, 1, 4];
    let map: Vec<usize> = order.iter().map(|i| i + 1).collect();
    let r = rank(
        &robot.permuted(&order).unwrap(),
        &Pose::new(pos).unwrap(),
        &opt,
    )
    .unwrap();
    compare_rankings(&base, &r, &map, "renumbering");
    // translation
    let v = [0.25, 0.25, 0.5];
    let r = rank(
        &common::translated(&robot, v),
        &Pose::new([pos[0] + v[0], pos[1] + v[1], pos[2] + v[2]]).unwrap(),
        &opt,
    )
    .unwrap();
    compare_rankings(&base, &r, &id, "translation");
    // rotations about z (R_max is the diagonal of the anchors' box, which a rotation by a
    // generic angle changes: fix it so that the one-sided results compare)
    let fixed = ReachOptions {
        max_radius: Some(robot.default_max_radius()),
        ..opt
    };
    let base_fixed = rank(&robot, &Pose::new(pos).unwrap(), &fixed).unwrap();
    for (c, s, what) in [
        (0.0, 1.0, "rotation by 90 deg"),
        (0.6f64.cos(), 0.6f64.sin(), "rotation by 0.6 rad"),
    ] {
        let r = rank(
            &common::rotated_z(&robot, c, s),
            &Pose::new(common::rot_z(pos, c, s)).unwrap(),
            &fixed,
        )
        .unwrap();
        compare_rankings(&base_fixed, &r, &id, what);
    }
    // mass
    let r = rank(
        &robot.with_mass(2.5).unwrap(),
        &Pose::new(pos).unwrap(),
        &opt,
    )
    .unwrap();
    compare_rankings(&base, &r, &id, "mass x2.5");
}

// ---------------------------------------------------------------------------------------
// 3. Criterion 1 on random robots: witnesses re-checked independently, dense float ray
//    sampling.

/// How many sign evaluations could use the core's `pose_geometry` (the others were at
/// points the core rejects as poses: outside the frame or not suspended).
static CORE_GEOMETRY_USED: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// Sign of the determinant of `cond` of CC `cables` at the world point `p`, proven twice:
/// with the core's pose geometry (when the core accepts the pose) and with columns computed
/// here; both must agree when both are proven.
fn proven_sign(robot: &Robot, p: [f64; 3], cables: &[usize], replace: Option<usize>) -> Option<i8> {
    let (cols, f) = common::interval_geometry(robot, p);
    let mine = common::interval_det_sign(&cols, &f, cables, replace);
    if let Ok(g) = pose_geometry(robot, &Pose::new(p).unwrap()) {
        CORE_GEOMETRY_USED.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let core = common::interval_det_sign(&g.col, &g.wrench, cables, replace);
        if let (Some(a), Some(b)) = (mine, core) {
            assert_eq!(a, b, "sign at {p:?}");
        }
        return mine.or(core);
    }
    mine
}

struct Criterion1Stats {
    ccs: usize,
    conditions: usize,
    sign_witnesses: usize,
    krawczyk_witnesses: usize,
    sampled: usize,
    worst_gap: f64,
    worst_coarse_gap: f64,
}

/// Structural and witness checks of one CC's criterion-1 result.
fn check_reach(robot: &Robot, pos: [f64; 3], cc: &CcReach, tol: f64, st: &mut Criterion1Stats) {
    assert_eq!(cc.status, Status::Valid);
    assert_eq!(cc.conditions.len(), 7, "{:?}", cc.cables);
    st.ccs += 1;
    let lo = cc
        .conditions
        .iter()
        .map(|c| c.distance.lo)
        .fold(f64::INFINITY, f64::min);
    assert_eq!(
        cc.index.lo, lo,
        "{:?}: index.lo is not the minimum of the conditions",
        cc.cables
    );
    let his: Vec<f64> = cc.conditions.iter().filter_map(|c| c.distance.hi).collect();
    let hi = his.iter().cloned().fold(f64::INFINITY, f64::min);
    if his.is_empty() {
        assert!(cc.index.hi.is_none());
    } else {
        assert_eq!(cc.index.hi, Some(hi), "{:?}", cc.cables);
        let lim = cc.limiting.expect("limiting condition");
        let lc = cc.conditions.iter().find(|c| c.condition == lim).unwrap();
        assert_eq!(lc.distance.hi, Some(hi));
    }
    for (k, cond) in cc.conditions.iter().enumerate() {
        st.conditions += 1;
        let want = if k < 6 {
            Condition::Tension {
                cable: cc.cables[k],
            }
        } else {
            Condition::Singularity
        };
        assert_eq!(cond.condition, want);
        let replace = if k < 6 { Some(k) } else { None };
        let ctx = format!(
            "CC {:?} {:?} at {pos:?}: {:?}",
            cc.cables, cond.condition, cond.distance
        );
        assert!(cond.distance.lo >= 0.0, "{ctx}");
        if let Some(h) = cond.distance.hi {
            assert!(cond.distance.lo <= h, "{ctx}");
            if cond.certified {
                assert!(h - cond.distance.lo <= tol, "{ctx}");
            }
            match cond
                .witness
                .as_ref()
                .expect("a witness for every upper bound")
            {
                Witness::SignChange { ends } => {
                    st.sign_witnesses += 1;
                    let s0 = proven_sign(robot, ends[0], &cc.cables, replace);
                    let s1 = proven_sign(robot, ends[1], &cc.cables, replace);
                    assert!(
                        s0.is_some() && s1.is_some() && s0 != s1,
                        "witness {ends:?}: signs {s0:?} {s1:?}; {ctx}"
                    );
                    let far = norm(sub(ends[0], pos)).max(norm(sub(ends[1], pos)));
                    assert!(
                        h >= far * (1.0 - 1e-14),
                        "witness end {far} beyond hi: {ctx}"
                    );
                }
                Witness::Krawczyk { lo, hi } => {
                    st.krawczyk_witnesses += 1;
                    let mut far: f64 = 0.0;
                    for corner in 0..8 {
                        let p = [0, 1, 2].map(|l| if corner >> l & 1 == 1 { hi[l] } else { lo[l] });
                        far = far.max(norm(sub(p, pos)));
                    }
                    assert!(h >= far * (1.0 - 1e-14), "{ctx}");
                }
            }
        } else {
            assert!(cond.witness.is_none(), "{ctx}");
        }
    }
}

/// Dense float ray sampling of every condition of `cc`: no zero closer than `lo`, and the
/// refined float minimum close to `hi`.
fn sample_rays(robot: &Robot, pos: [f64; 3], rmax: f64, cc: &CcReach, st: &mut Criterion1Stats) {
    for (k, cond) in cc.conditions.iter().enumerate() {
        let replace = if k < 6 { Some(k) } else { None };
        let tmax = match cond.distance.hi {
            Some(h) => (1.1 * h + 0.01).min(rmax),
            None => rmax,
        };
        let rs = common::ray_search(robot, pos, &cc.cables, replace, 2000, 300, tmax, 1e-12, 3);
        let ctx = format!(
            "CC {:?} {:?} at {pos:?}: certified {:?}, float {rs:?}",
            cc.cables, cond.condition, cond.distance
        );
        let lo = cond.distance.lo;
        let slack = 1e-9 * (1.0 + lo);
        for t in [rs.coarse, rs.refined].into_iter().flatten() {
            assert!(
                t >= lo - slack,
                "float sampling found a zero closer than lo: {ctx}"
            );
        }
        match (cond.distance.hi, rs.refined) {
            (Some(h), Some(t)) if cond.certified => {
                let gap = (t - h).abs();
                st.worst_gap = st.worst_gap.max(gap / h.max(1.0));
                if let Some(c) = rs.coarse {
                    st.worst_coarse_gap = st.worst_coarse_gap.max((c - h).abs() / h.max(1.0));
                }
                assert!(gap <= 1e-3 * h.max(1.0), "float minimum far from hi: {ctx}");
                // the raw sampling (2000 directions, angular spacing ~0.08 rad) is coarser
                let c = rs.coarse.unwrap();
                assert!(
                    c - h <= 5e-3 * h.max(1.0),
                    "coarse float minimum far from hi: {ctx}"
                );
                st.sampled += 1;
            }
            (Some(h), None) if matches!(cond.witness, Some(Witness::SignChange { .. })) => {
                panic!("no float sign change within {tmax} although hi = {h}: {ctx}")
            }
            _ => {}
        }
    }
}

fn criterion1_random(seed: u64, sizes: &[usize]) -> Criterion1Stats {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut st = Criterion1Stats {
        ccs: 0,
        conditions: 0,
        sign_witnesses: 0,
        krawczyk_witnesses: 0,
        sampled: 0,
        worst_gap: 0.0,
        worst_coarse_gap: 0.0,
    };
    let tol = 1e-7;
    let opt = ReachOptions {
        tol,
        ..Default::default()
    };
    for &m in sizes {
        // a random robot and a pose where some CC is valid
        let mut attempts = 0;
        let (robot, pos, ranking) = 'search: loop {
            let robot = common::random_robot(&mut rng, m);
            for _ in 0..10 {
                attempts += 1;
                assert!(
                    attempts < 500,
                    "no pose with a valid CC for random robots with {m} cables"
                );
                let pos = common::random_position(&mut rng);
                if predicted_pose_error(&robot, pos).is_err() {
                    continue;
                }
                // cheap filter first
                if !configurations(&robot, &Pose::new(pos).unwrap())
                    .unwrap()
                    .iter()
                    .any(|c| c.status == Status::Valid)
                {
                    continue;
                }
                let r = rank(&robot, &Pose::new(pos).unwrap(), &opt).unwrap();
                break 'search (robot, pos, r);
            }
        };
        let valid: Vec<&CcReach> = ranking
            .configurations
            .iter()
            .filter(|c| c.status == Status::Valid)
            .collect();
        for cc in &valid {
            check_reach(&robot, pos, cc, tol, &mut st);
        }
        // ranking order and the one-CC entry point
        for w in valid.windows(2) {
            assert!(w[0].index.lo >= w[1].index.lo);
        }
        let one = reach(&robot, &Pose::new(pos).unwrap(), &valid[0].cables, &opt).unwrap();
        assert_eq!(one.index, valid[0].index);
        // dense sampling of every valid CC
        for cc in valid.iter().copied() {
            sample_rays(&robot, pos, ranking.max_radius, cc, &mut st);
        }
    }
    st
}

#[test]
fn criterion1_on_random_robots_a() {
    let st = criterion1_random(0x5EED_0004, &[7, 8, 9]);
    eprintln!(
        "sign evaluations through pose_geometry so far: {}",
        CORE_GEOMETRY_USED.load(std::sync::atomic::Ordering::Relaxed)
    );
    eprintln!(
        "criterion 1 (a): {} CCs, {} conditions, {} sign-change witnesses, {} Krawczyk, {} sampled, worst float gap {:.2e} (coarse {:.2e})",
        st.ccs, st.conditions, st.sign_witnesses, st.krawczyk_witnesses, st.sampled, st.worst_gap, st.worst_coarse_gap
    );
    assert!(st.sign_witnesses >= 10 && st.sampled >= 10);
}

#[test]
fn criterion1_on_random_robots_b() {
    let st = criterion1_random(0x5EED_0005, &[8, 7, 10]);
    eprintln!(
        "criterion 1 (b): {} CCs, {} conditions, {} sign-change witnesses, {} Krawczyk, {} sampled, worst float gap {:.2e} (coarse {:.2e})",
        st.ccs, st.conditions, st.sign_witnesses, st.krawczyk_witnesses, st.sampled, st.worst_gap, st.worst_coarse_gap
    );
    assert!(st.sign_witnesses >= 10 && st.sampled >= 10);
}

#[test]
fn criterion1_on_the_example_robot_against_float_sampling() {
    let robot = common::example_robot();
    let mut st = Criterion1Stats {
        ccs: 0,
        conditions: 0,
        sign_witnesses: 0,
        krawczyk_witnesses: 0,
        sampled: 0,
        worst_gap: 0.0,
        worst_coarse_gap: 0.0,
    };
    for pos in [[0.0, 1.0, 2.0], [1.0, 0.0, 2.0]] {
        let r = rank(&robot, &Pose::new(pos).unwrap(), &ReachOptions::default()).unwrap();
        for cc in r
            .configurations
            .iter()
            .filter(|c| c.status == Status::Valid)
        {
            check_reach(&robot, pos, cc, 1e-9, &mut st);
        }
        sample_rays(&robot, pos, r.max_radius, &r.configurations[0], &mut st);
    }
    eprintln!("criterion 1 (example): {} CCs, {} sign-change witnesses, worst float gap {:.2e} (coarse {:.2e})", st.ccs, st.sign_witnesses, st.worst_gap, st.worst_coarse_gap);
}

#[test]
fn the_criterion1_checks_catch_corrupted_results() {
    // The checks above must be able to fail: feed them results of the core altered in ways a
    // bug could produce, and expect each to be caught.
    let robot = common::example_robot();
    let pos = [0.0, 1.0, 2.0];
    let r = rank(&robot, &Pose::new(pos).unwrap(), &ReachOptions::default()).unwrap();
    let good = r.configurations[0].clone();
    let stats = || Criterion1Stats {
        ccs: 0,
        conditions: 0,
        sign_witnesses: 0,
        krawczyk_witnesses: 0,
        sampled: 0,
        worst_gap: 0.0,
        worst_coarse_gap: 0.0,
    };
    check_reach(&robot, pos, &good, 1e-9, &mut stats());
    let caught = |cc: CcReach, rays: bool| {
        std::panic::catch_unwind(|| {
            check_reach(&robot, pos, &cc, 1e-9, &mut stats());
            if rays {
                sample_rays(&robot, pos, r.max_radius, &cc, &mut stats());
            }
        })
        .is_err()
    };
    // (each caught case prints its panic message in the captured output of this test)
    // a lower bound too large by 1 mm (and a consistent index): only the float sampling sees it
    let mut bad = good.clone();
    let k = bad
        .conditions
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.distance.lo.total_cmp(&b.1.distance.lo))
        .unwrap()
        .0;
    bad.conditions[k].distance.lo += 1e-3;
    bad.conditions[k].distance.hi = bad.conditions[k].distance.hi.map(|h| h + 1e-3);
    bad.conditions[k].certified = false;
    bad.index.lo = bad
        .conditions
        .iter()
        .map(|c| c.distance.lo)
        .fold(f64::INFINITY, f64::min);
    bad.index.hi = bad
        .conditions
        .iter()
        .filter_map(|c| c.distance.hi)
        .fold(None, |m: Option<f64>, h| Some(m.map_or(h, |m| m.min(h))));
    let c1 = caught(bad, true);
    // an upper bound 1 mm too small: the float minimum is then farther than hi
    let mut bad = good.clone();
    bad.conditions[0].distance.hi = bad.conditions[0]
        .distance
        .hi
        .map(|h| h - 1e-3 * h.max(1.0) * 1.5);
    bad.conditions[0].distance.lo = bad.conditions[0].distance.hi.unwrap() - 1e-10;
    bad.index.lo = bad
        .conditions
        .iter()
        .map(|c| c.distance.lo)
        .fold(f64::INFINITY, f64::min);
    bad.index.hi = bad
        .conditions
        .iter()
        .filter_map(|c| c.distance.hi)
        .fold(None, |m: Option<f64>, h| Some(m.map_or(h, |m| m.min(h))));
    bad.limiting = bad
        .conditions
        .iter()
        .min_by(|a, b| a.distance.hi.unwrap().total_cmp(&b.distance.hi.unwrap()))
        .map(|c| c.condition);
    let c2 = caught(bad, true);
    // a witness whose ends do not bracket a zero
    let mut bad = good.clone();
    if let Some(Witness::SignChange { ends }) = &mut bad.conditions[1].witness {
        ends[1] = ends[0];
    }
    let c3 = caught(bad, false);
    // a witness farther than hi
    let mut bad = good.clone();
    bad.conditions[2].distance.hi = bad.conditions[2].distance.hi.map(|h| h - 1e-6);
    bad.conditions[2].distance.lo -= 1e-6;
    let c4 = caught(bad, false);
    // an index that is not the minimum
    let mut bad = good.clone();
    bad.index.lo += 1e-12;
    let c5 = caught(bad, false);
    assert!(c1 && c2 && c3 && c4 && c5, "{c1} {c2} {c3} {c4} {c5}");
}

// ---------------------------------------------------------------------------------------
// 4. Undecided cases, constructed exactly.

/// A 6-cable robot with integer geometry at the pose (0,0,0): cables 1-3 alone hold the
/// platform (tensions proportional to 2:1:1, the forces and moments of the three cables
/// cancel but for the vertical force), so in the only CC the exact tensions of cables 4, 5
/// and 6 are 0, while the wrench matrix is regular (condition number ~5).
fn zero_tension_robot() -> Robot {
    let pairs = [
        ([3.0, 0.0, 4.0], [1.0, 0.0, 0.0]),
        ([-3.0, 3.0, 4.0], [-1.0, 1.0, 0.0]),
        ([-3.0, -3.0, 4.0], [-1.0, -1.0, 0.0]),
        ([0.0, 5.0, 5.0], [1.0, 0.0, 1.0]),
        ([4.0, -1.0, 3.0], [0.0, -1.0, 1.0]),
        ([2.0, 4.0, 6.0], [0.0, 1.0, 1.0]),
    ];
    common::robot_from(&pairs, 2.0, [0.0; 3]).unwrap()
}

#[test]
fn exact_zero_tension_is_undecided_with_a_reason() {
    let robot = zero_tension_robot();
    let pos = [0.0, 0.0, 0.0];
    // the construction: the wrench matrix is regular and, in floating point, cables 4-6
    // carry no tension while 1-3 carry 2:1:1
    let kappa = common::float_condition(&robot, pos, &[1, 2, 3, 4, 5, 6]);
    assert!(kappa < 1e3, "{kappa}");
    let f = common::float_tensions(&robot, pos, &[1, 2, 3, 4, 5, 6]).unwrap();
    assert!(
        f[3..].iter().all(|x| x.abs() < 1e-12) && f[0] > 1.0 && (f[1] - f[2]).abs() < 1e-9,
        "{f:?}"
    );
    let pose = Pose::new(pos).unwrap();
    let ccs = configurations(&robot, &pose).unwrap();
    assert_eq!(ccs.len(), 1);
    let cc = &ccs[0];
    assert_eq!(cc.status, Status::Undecided, "{cc:?}");
    let reason = cc.reason.as_deref().expect("a reason");
    assert!(
        ["cable 4", "cable 5", "cable 6"]
            .iter()
            .any(|c| reason.contains(c)),
        "{reason}"
    );
    let t = cc
        .tensions
        .as_ref()
        .expect("regular matrix: tensions are enclosed");
    assert!(t[3..].iter().all(|x| x.contains(0.0)), "{t:?}");
    // tau = rho * t with t = (2, 1, 1) * w / 16: tau_1 / tau_2 = 2 sqrt(20) / sqrt(24)
    let ratio = pt(2.0) * (pt(20.0) / pt(24.0)).sqrt();
    assert!(
        t[0].inf() > 0.0
            && common::overlap(t[1], t[2], 0.0)
            && common::overlap(t[0], t[1] * ratio, 0.0),
        "{t:?}"
    );
    assert!(cc.det_sign.is_some());
    let r = rank(&robot, &pose, &ReachOptions::default()).unwrap();
    assert_eq!(r.configurations.len(), 1);
    let c = &r.configurations[0];
    assert_eq!(c.status, Status::Undecided);
    assert!(c.reason.is_some() && c.conditions.is_empty() && c.index.hi.is_none());
    let one = reach(&robot, &pose, &[6, 5, 4, 3, 2, 1], &ReachOptions::default()).unwrap();
    assert_eq!(one.status, Status::Undecided);
    assert!(one.reason.is_some());
}

#[test]
fn singular_wrench_matrix_is_undecided_with_a_reason() {
    // all attachments at the platform origin: every cable line passes through C, the moment
    // rows of W_S vanish and W_S is singular at every pose
    let anchors = [
        [5.0, 0.0, 4.0],
        [2.5, 4.0, 4.5],
        [-2.5, 4.0, 4.0],
        [-5.0, 0.0, 4.5],
        [-2.5, -4.0, 4.0],
        [2.5, -4.0, 4.5],
        [0.0, 0.0, 6.0],
    ];
    let pairs: Vec<([f64; 3], [f64; 3])> = anchors.iter().map(|&a| (a, [0.0; 3])).collect();
    let robot = common::robot_from(&pairs, 3.0, [0.0; 3]).unwrap();
    let pose = Pose::new([0.2, -0.3, 1.0]).unwrap();
    let ccs = configurations(&robot, &pose).unwrap();
    assert_eq!(ccs.len(), 7);
    for cc in &ccs {
        assert_eq!(cc.status, Status::Undecided, "{cc:?}");
        assert!(cc.tensions.is_none() && cc.det_sign.is_none());
        assert!(
            cc.reason.as_deref().unwrap().contains("singular"),
            "{:?}",
            cc.reason
        );
    }
    let r = rank(&robot, &pose, &ReachOptions::default()).unwrap();
    assert_eq!(r.configurations.len(), 7);
    for c in &r.configurations {
        assert_eq!(c.status, Status::Undecided);
        assert!(c.reason.is_some() && c.conditions.is_empty());
    }
    // the same 6 cables with the attachments of a real platform are decided
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let pairs: Vec<([f64; 3], [f64; 3])> = anchors[..6]
        .iter()
        .map(|&a| {
            (
                a,
                [
                    rng.gen_range(-0.5..0.5),
                    rng.gen_range(-0.5..0.5),
                    rng.gen_range(0.0..0.5),
                ],
            )
        })
        .collect();
    let ok = common::robot_from(&pairs, 3.0, [0.0; 3]).unwrap();
    assert_ne!(
        configurations(&ok, &pose).unwrap()[0].status,
        Status::Undecided
    );
}

/// The proven sign of the quantity a condition is about at `p`: `det M_S` for the
/// singularity, the tension `tau_k` (sign of `det M_S^(k) / det M_S`) for cable `k`, computed
/// by this file (not by the core).
fn my_condition_sign(
    robot: &Robot,
    p: [f64; 3],
    cables: &[usize],
    replace: Option<usize>,
) -> Option<i8> {
    let d = proven_sign(robot, p, cables, None)?;
    match replace {
        None => Some(d),
        Some(_) => proven_sign(robot, p, cables, replace).map(|s| s * d),
    }
}

#[test]
fn poses_on_a_zero_set_found_by_criterion1_are_never_decided_wrongly() {
    // Criterion 1 gives, for the example robot at (0,1,2) and (1,0,2), a sign-change witness
    // of every condition: the tension (or det M_S) changes sign between its ends. Bisect down to the
    // floating-point numbers next to the zero: wherever the core decides a sign it agrees with
    // an independent interval evaluation, the CC is never valid where a tension is proven
    // negative, and on the zero itself (no sign provable) it is undecided with a reason.
    let robot = common::example_robot();
    let (mut checked, mut undecided) = (0, 0);
    for pos in [[0.0, 1.0, 2.0], [1.0, 0.0, 2.0]] {
        let r = rank(&robot, &Pose::new(pos).unwrap(), &ReachOptions::default()).unwrap();
        for cc in r
            .configurations
            .iter()
            .filter(|c| c.status == Status::Valid)
        {
            for (k, cond) in cc.conditions.iter().enumerate() {
                let replace = if k < 6 { Some(k) } else { None };
                let Some(Witness::SignChange { ends }) = &cond.witness else {
                    continue;
                };
                let (mut a, mut b) = (ends[0], ends[1]);
                if predicted_pose_error(&robot, a).is_err()
                    || predicted_pose_error(&robot, b).is_err()
                {
                    continue;
                }
                let core_sign = |t: &cablerank::statics::CcTensions| -> Option<i8> {
                    match replace {
                        None => t.det_sign,
                        Some(k) => t
                            .tensions
                            .as_ref()
                            .and_then(|v| cablerank::interval::sign(v[k])),
                    }
                };
                let sa = my_condition_sign(&robot, a, &cc.cables, replace)
                    .expect("proven sign at a witness end");
                let sb = my_condition_sign(&robot, b, &cc.cables, replace)
                    .expect("proven sign at a witness end");
                assert_ne!(sa, sb, "{:?} {:?}", cc.cables, cond.condition);
                for _ in 0..100 {
                    let mid = [
                        0.5 * (a[0] + b[0]),
                        0.5 * (a[1] + b[1]),
                        0.5 * (a[2] + b[2]),
                    ];
                    if mid == a || mid == b {
                        break;
                    }
                    let t = tensions(&robot, &Pose::new(mid).unwrap(), &cc.cables).unwrap();
                    let (core, mine) = (
                        core_sign(&t),
                        my_condition_sign(&robot, mid, &cc.cables, replace),
                    );
                    let ctx = format!(
                        "CC {:?} {:?} at {mid:?}: core {t:?}, independent sign {mine:?}",
                        cc.cables, cond.condition
                    );
                    if let (Some(x), Some(y)) = (core, mine) {
                        assert_eq!(x, y, "{ctx}");
                    }
                    if replace.is_some() && (core == Some(-1) || mine == Some(-1)) {
                        assert_ne!(t.status, Status::Valid, "{ctx}");
                    }
                    match core.or(mine) {
                        Some(s) if s == sa => a = mid,
                        Some(_) => b = mid,
                        None => {
                            // (on a singularity the core may still prove the matrix regular by
                            // its preconditioned solve; a tension it cannot sign forbids Valid)
                            if replace.is_some() {
                                assert_ne!(t.status, Status::Valid, "{ctx}");
                            }
                            if t.tensions.is_none() {
                                assert_eq!(t.status, Status::Undecided, "{ctx}");
                            }
                            if t.status == Status::Undecided {
                                assert!(t.reason.is_some(), "{ctx}");
                                undecided += 1;
                            }
                            break;
                        }
                    }
                }
                checked += 1;
            }
        }
    }
    eprintln!("zero-set bisection: {checked} conditions, {undecided} ended on a numerically zero tension or singular pose (undecided)");
    assert!(checked >= 20, "{checked}");
    // at the floating-point numbers next to a zero the tension is ~1e-15 of its scale, below
    // what any enclosure of width ~1e-14 can sign
    assert!(undecided >= 1);
}
