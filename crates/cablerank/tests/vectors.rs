//! Integration tests against the shared test vectors (`../shared/data`).

mod common;

use cablerank::criteria::{rank, Condition, ReachOptions};
use cablerank::{configurations, Pose, Status};

#[test]
fn valid_ccs_at_0_1_2_are_the_published_ones() {
    let v = common::vectors();
    let robot = common::example_robot();
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let ccs = configurations(&robot, &pose).unwrap();
    assert_eq!(ccs.len(), 28);
    let valid: Vec<Vec<usize>> = ccs
        .iter()
        .filter(|c| c.status == Status::Valid)
        .map(|c| c.cables.clone())
        .collect();
    let expected: Vec<Vec<usize>> = serde_json::from_value(v["valid_ccs"].clone()).unwrap();
    assert_eq!(valid, expected);
    assert!(ccs.iter().all(|c| c.status != Status::Undecided));
}

#[test]
fn valid_ccs_at_1_0_2_match_the_paper() {
    // The paper (section IV-B.1) lists the CCs valid at (1,0,2) only in a withheld table;
    // what is checked here is the mirror symmetry of the geometry is NOT assumed. Instead the
    // certified statuses must agree with a floating-point solve wherever it has a margin.
    let robot = common::example_robot();
    let pose = Pose::new([1.0, 0.0, 2.0]).unwrap();
    for cc in configurations(&robot, &pose).unwrap() {
        let f = common::float_tensions(&robot, [1.0, 0.0, 2.0], &cc.cables).unwrap();
        let t = cc.tensions.as_ref().unwrap();
        for (x, enc) in f.iter().zip(t) {
            // enclosure contains the float solution up to its rounding
            assert!(enc.inf() - 1e-9 * enc.mag() <= *x && *x <= enc.sup() + 1e-9 * enc.mag());
        }
        let min = f.iter().cloned().fold(f64::INFINITY, f64::min);
        if min > 1e-6 {
            assert_eq!(cc.status, Status::Valid, "{:?}", cc.cables);
        } else if min < -1e-6 {
            assert_eq!(cc.status, Status::Invalid, "{:?}", cc.cables);
        }
    }
}

#[test]
fn tension_enclosures_are_tight() {
    let robot = common::example_robot();
    for pos in [[0.0, 1.0, 2.0], [1.0, 0.0, 2.0]] {
        let pose = Pose::new(pos).unwrap();
        for cc in configurations(&robot, &pose).unwrap() {
            for t in cc.tensions.unwrap() {
                assert!(t.wid() <= 1e-9 * t.mag(), "{t:?}");
            }
        }
    }
}

#[test]
fn criterion1_reproduces_every_distance_at_0_1_2() {
    let v = common::vectors();
    let robot = common::example_robot();
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let r = rank(&robot, &pose, &ReachOptions::default()).unwrap();
    let expected = v["criterion1"].as_array().unwrap();
    assert_eq!(r.configurations.len(), expected.len());
    for e in expected {
        let cables: Vec<usize> = serde_json::from_value(e["cables"].clone()).unwrap();
        let got = r
            .configurations
            .iter()
            .find(|c| c.cables == cables)
            .expect("CC ranked");
        for c in &got.conditions {
            let want = match c.condition {
                Condition::Tension { cable } => e["tension_zero_distance"][cable.to_string()]
                    .as_f64()
                    .unwrap(),
                Condition::Singularity => e["singularity_distance"].as_f64().unwrap(),
                Condition::TensionMax { .. } => unreachable!("the paper's robot has no limits"),
            };
            let hi = c.distance.hi.expect("a zero within R_max");
            assert!(c.certified, "{:?} {:?} {:?}", cables, c.condition, c.reason);
            assert!(hi - c.distance.lo <= 1e-9, "{:?}", c.distance);
            assert!(
                (c.distance.lo - want).abs() <= 1e-8 && (hi - want).abs() <= 1e-8,
                "{cables:?} {:?}: [{}, {}] vs {want}",
                c.condition,
                c.distance.lo,
                hi
            );
        }
        let want = e["index"].as_f64().unwrap();
        assert!(
            (got.index.lo - want).abs() <= 1e-8,
            "{cables:?} index {} vs {want}",
            got.index.lo
        );
    }
    // best first
    for w in r.configurations.windows(2) {
        assert!(w[0].index.lo >= w[1].index.lo);
    }
}

#[test]
fn shared_elimination_agrees_with_the_per_configuration_solve() {
    // `configurations` shares elimination steps between CCs; `statics::tensions` solves each
    // CC on its own. Same statuses, overlapping enclosures, on the example and random robots.
    use rand::SeedableRng;
    let mut robots = vec![common::example_robot()];
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    for m in [7, 9, 12] {
        robots.push(common::random_robot(&mut rng, m));
    }
    for robot in &robots {
        for pos in [[0.0, 1.0, 2.0], [1.0, 0.0, 2.0], [-0.5, 0.3, 1.5]] {
            let pose = Pose::new(pos).unwrap();
            let Ok(all) = configurations(robot, &pose) else {
                continue;
            };
            assert_eq!(
                all.len(),
                cablerank::statics::combinations(robot.num_cables(), 6).len()
            );
            for cc in &all {
                let one = cablerank::statics::tensions(robot, &pose, &cc.cables).unwrap();
                assert_eq!(one.status, cc.status, "{:?}", cc.cables);
                if let (Some(a), Some(b)) = (&one.tensions, &cc.tensions) {
                    for (x, y) in a.iter().zip(b) {
                        assert!(
                            !x.intersection(*y).is_empty(),
                            "{:?}: {x:?} vs {y:?}",
                            cc.cables
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn index_only_mode_gives_the_same_index_with_fewer_boxes() {
    let v = common::vectors();
    let (robot, pose) = (common::example_robot(), Pose::new([0.0, 1.0, 2.0]).unwrap());
    let full = rank(&robot, &pose, &ReachOptions::default()).unwrap();
    let fast = rank(
        &robot,
        &pose,
        &ReachOptions {
            index_only: true,
            ..Default::default()
        },
    )
    .unwrap();
    let boxes = |r: &cablerank::criteria::Ranking| {
        r.configurations
            .iter()
            .flat_map(|c| c.conditions.iter().map(|k| k.boxes))
            .sum::<usize>()
    };
    assert!(
        boxes(&fast) < boxes(&full),
        "{} vs {}",
        boxes(&fast),
        boxes(&full)
    );
    for e in v["criterion1"].as_array().unwrap() {
        let cables: Vec<usize> = serde_json::from_value(e["cables"].clone()).unwrap();
        let want = e["index"].as_f64().unwrap();
        let c = fast
            .configurations
            .iter()
            .find(|c| c.cables == cables)
            .unwrap();
        let hi = c.index.hi.unwrap();
        assert!(
            c.certified && hi - c.index.lo <= 1e-9 && (c.index.lo - want).abs() <= 1e-8,
            "{cables:?}"
        );
        for k in &c.conditions {
            // every condition is either tight or proven farther than the index
            assert!(k.certified);
            match k.distance.hi {
                Some(h) => assert!(h - k.distance.lo <= 1e-9),
                None => assert!(k.distance.lo >= hi - 1e-12),
            }
        }
    }
}
