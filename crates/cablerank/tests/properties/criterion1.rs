//! Property tests of criterion 1: invariances on the example robot, and random robots with
//! every witness re-checked independently and the index compared with dense float ray
//! sampling; the checks must catch deliberately corrupted results.

use crate::{common, predicted_pose_error, proven_sign, CORE_GEOMETRY_USED};
use cablerank::criteria::{rank, reach, CcReach, Condition, Ranking, ReachOptions, Witness};
use cablerank::{configurations, Pose, Robot, Status};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::collections::BTreeMap;

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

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

#[derive(Default)]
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
    let mut st = Criterion1Stats::default();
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
        let valid: Vec<&CcReach> = common::valid_ccs(&ranking);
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

/// The statistics of a run on random robots, printed; enough witnesses and samples checked.
fn report_random(label: &str, st: &Criterion1Stats) {
    eprintln!(
        "criterion 1 ({label}): {} CCs, {} conditions, {} sign-change witnesses, {} Krawczyk, {} sampled, worst float gap {:.2e} (coarse {:.2e})",
        st.ccs, st.conditions, st.sign_witnesses, st.krawczyk_witnesses, st.sampled, st.worst_gap, st.worst_coarse_gap
    );
    assert!(st.sign_witnesses >= 10 && st.sampled >= 10);
}

#[test]
fn criterion1_on_random_robots_a() {
    let st = criterion1_random(0x5EED_0004, &[7, 8, 9]);
    eprintln!(
        "sign evaluations through pose_geometry so far: {}",
        CORE_GEOMETRY_USED.load(std::sync::atomic::Ordering::Relaxed)
    );
    report_random("a", &st);
}

#[test]
fn criterion1_on_random_robots_b() {
    let st = criterion1_random(0x5EED_0005, &[8, 7, 10]);
    report_random("b", &st);
}

#[test]
fn criterion1_on_the_example_robot_against_float_sampling() {
    let robot = common::example_robot();
    let mut st = Criterion1Stats::default();
    for (pos, r) in super::paper_rankings(&robot) {
        for cc in common::valid_ccs(&r) {
            check_reach(&robot, pos, cc, 1e-9, &mut st);
        }
        sample_rays(&robot, pos, r.max_radius, &r.configurations[0], &mut st);
    }
    eprintln!("criterion 1 (example): {} CCs, {} sign-change witnesses, worst float gap {:.2e} (coarse {:.2e})", st.ccs, st.sign_witnesses, st.worst_gap, st.worst_coarse_gap);
}

/// The index of `cc` made the minimum of its conditions' distances again (after altering
/// them).
fn consistent_index(cc: &mut CcReach) {
    let (mut lo, mut hi) = (f64::INFINITY, None::<f64>);
    for c in &cc.conditions {
        lo = lo.min(c.distance.lo);
        if let Some(h) = c.distance.hi {
            hi = Some(hi.map_or(h, |m| m.min(h)));
        }
    }
    (cc.index.lo, cc.index.hi) = (lo, hi);
}

#[test]
fn the_criterion1_checks_catch_corrupted_results() {
    // The checks above must be able to fail: feed them results of the core altered in ways a
    // bug could produce, and expect each to be caught.
    let robot = common::example_robot();
    let pos = [0.0, 1.0, 2.0];
    let r = rank(&robot, &Pose::new(pos).unwrap(), &ReachOptions::default()).unwrap();
    let good = r.configurations[0].clone();
    let stats = || Criterion1Stats::default();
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
    consistent_index(&mut bad);
    let c1 = caught(bad, true);
    // an upper bound 1 mm too small: the float minimum is then farther than hi
    let mut bad = good.clone();
    bad.conditions[0].distance.hi = bad.conditions[0]
        .distance
        .hi
        .map(|h| h - 1e-3 * h.max(1.0) * 1.5);
    bad.conditions[0].distance.lo = bad.conditions[0].distance.hi.unwrap() - 1e-10;
    consistent_index(&mut bad);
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
