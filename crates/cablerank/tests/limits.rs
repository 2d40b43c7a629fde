//! Tension limits (SPEC section 1, issue 15): validity within the limits and criterion 1's
//! conditions "tension i reaches its minimum / maximum", against independent floating-point
//! checks written here (a float solve of `W_S tau = F`, dense ray sampling with bisection).

mod common;

use cablerank::criteria::{rank, ReachOptions, Witness};
use cablerank::statics::{Condition, Limit};
use cablerank::{configurations, Pose, Status};
use common::reach_checks::check_float_witness;
use common::{example_robot, fibonacci_sphere, first_sign_change, float_tensions};

const MIN: f64 = 0.5;
const MAX: f64 = 8.0;

fn limited() -> cablerank::Robot {
    example_robot()
        .with_tension_limits(Some(MIN), Some(MAX), "min", "max")
        .unwrap()
}

/// With limits 0 and none given explicitly, every distance at (0,1,2) is the unlimited one,
/// bit for bit (all 28 of the 4 valid CCs).
#[test]
fn zero_and_no_limits_change_nothing() {
    let plain = example_robot();
    let explicit = plain
        .with_tension_limits(Some(0.0), Some(f64::INFINITY), "min", "max")
        .unwrap();
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let opt = ReachOptions::default();
    let a = rank(&plain, &pose, &opt).unwrap();
    let b = rank(&explicit, &pose, &opt).unwrap();
    assert_eq!(a.configurations.len(), b.configurations.len());
    let mut n = 0;
    for (x, y) in a.configurations.iter().zip(&b.configurations) {
        assert_eq!(x.cables, y.cables);
        assert_eq!(x.conditions.len(), 7);
        for (p, q) in x.conditions.iter().zip(&y.conditions) {
            assert_eq!(p.condition, q.condition);
            assert_eq!(p.distance, q.distance, "{:?} {:?}", x.cables, p.condition);
            n += 1;
        }
    }
    assert_eq!(n, 28);
}

/// The float tension of `cables[k]` at `c` (NaN where the float solve fails).
fn tau(robot: &cablerank::Robot, c: [f64; 3], cables: &[usize], k: usize) -> f64 {
    float_tensions(robot, c, cables)
        .map(|t| t[k])
        .unwrap_or(f64::NAN)
}

/// Valid CCs within [0.5, 8] N at (0,1,2) agree with a float solve and the limits; an
/// invalid CC names a cable and a limit the float tensions violate.
#[test]
fn validity_within_limits_agrees_with_a_float_solve() {
    let robot = limited();
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let all = configurations(&robot, &pose).unwrap();
    let mut valid = 0;
    for cc in &all {
        let t = float_tensions(&robot, pose.position, &cc.cables).unwrap();
        let inside = t.iter().all(|&x| x > MIN && x < MAX);
        match cc.status {
            Status::Valid => {
                assert!(inside, "{:?} {t:?}", cc.cables);
                valid += 1;
            }
            Status::Invalid => {
                assert!(!inside, "{:?}", cc.cables);
                let (cable, limit) = cc.violation.expect("an invalid CC names its violation");
                let k = cc.cables.iter().position(|&c| c == cable).unwrap();
                match limit {
                    Limit::Min => assert!(t[k] < MIN, "{:?} {t:?}", cc.cables),
                    Limit::Max => assert!(t[k] > MAX, "{:?} {t:?}", cc.cables),
                }
            }
            Status::Undecided => {}
        }
    }
    // the float check agrees on the count (computed, not assumed)
    let float_valid = all
        .iter()
        .filter(|cc| {
            float_tensions(&robot, pose.position, &cc.cables)
                .map(|t| t.iter().all(|&x| x > MIN && x < MAX))
                .unwrap_or(false)
        })
        .count();
    assert_eq!(valid, float_valid);
}

/// Every distance with limits: dense ray sampling of the float tension minus its limit (and
/// of the float determinant for the singularity) never finds a violation closer than the
/// certified lower bound; every witness segment has float ends on both sides of the limit
/// within the upper bound.
/// Every distance of every valid CC of `robot` at `c0`, checked against a float search: no
/// float sign change of `det M_S (tau_i - limit)` (or `det M_S`) before the certified lower
/// bound along any of 300 rays, and the witness ends straddle the limit within `hi`.
/// Returns the number of conditions checked.
fn check_distances_against_rays(robot: &cablerank::Robot, c0: [f64; 3]) -> usize {
    let pose = Pose::new(c0).unwrap();
    let r = rank(robot, &pose, &ReachOptions::default()).unwrap();
    let limits = robot.tension_limits();
    let dirs = fibonacci_sphere(300);
    let mut checked = 0;
    for cc in common::valid_ccs(&r) {
        for cond in &cc.conditions {
            assert!(cond.certified, "{:?} {:?}", cc.cables, cond.condition);
            let (k, lim) = match cond.condition {
                Condition::Tension { cable } => (
                    cc.cables.iter().position(|&c| c == cable),
                    limits[cable - 1].0,
                ),
                Condition::TensionMax { cable } => (
                    cc.cables.iter().position(|&c| c == cable),
                    limits[cable - 1].1,
                ),
                Condition::Singularity => (None, 0.0),
            };
            assert_eq!(cond.limit, k.map(|_| lim));
            // The zero set is that of det M_S (tau_i - limit): a tension crossing its limit
            // through the singularity (a pole) is not a zero of it, and is within r_d anyway.
            let f = |p: [f64; 3]| {
                let d = common::det6(common::float_matrix(robot, p, &cc.cables, None));
                match k {
                    Some(k) => d * (tau(robot, p, &cc.cables, k) - lim),
                    None => d,
                }
            };
            // lower bound: no float sign change before lo along any sampled ray
            let lo = cond.distance.lo;
            for u in &dirs {
                let g = |t: f64| f([c0[0] + t * u[0], c0[1] + t * u[1], c0[2] + t * u[2]]);
                if let Some(t) = first_sign_change(g, lo * 0.999_999, 200, 1e-12) {
                    panic!(
                        "{:?} {:?}: float sign change at {t} < lo {lo}",
                        cc.cables, cond.condition
                    );
                }
            }
            // upper bound: the witness ends straddle the limit (float) and lie within hi
            let hi = cond.distance.hi.expect("a zero within R_max");
            assert!(hi - lo <= 1e-9);
            match &cond.witness {
                Some(Witness::SignChange { ends }) => {
                    let what = format!("{:?} {:?}", cc.cables, cond.condition);
                    check_float_witness(&f, c0, ends, hi, &what);
                }
                Some(Witness::Krawczyk { .. }) => {}
                None => panic!("an upper bound without a witness"),
            }
            checked += 1;
        }
    }
    checked
}

#[test]
fn distances_with_limits_agree_with_float_ray_search() {
    // 3 valid CCs, 6 cables with two limits each, plus the singularity
    assert_eq!(
        check_distances_against_rays(&limited(), [0.0, 1.0, 2.0]),
        3 * 13
    );
}

/// A real robot with its own limits: CASPR's CoGiRo model (100 N to 5000 N per cable, 91 kg,
/// frame of about 15 m x 11 m), imported from the shared files, at (1, 1, 2) where one CC is
/// valid within the limits.
#[test]
fn distances_on_caspr_cogiro_with_its_limits_agree_with_float_ray_search() {
    let dir = common::shared_dir().join("data/imports/caspr-CoGiRo");
    let cables = dir.join("CoGiRo_cables.xml");
    let bodies = dir.join("CoGiRo_bodies.xml");
    let imp = cablerank::robot::import::import(
        &cables.to_string_lossy(),
        Some(&bodies.to_string_lossy()),
    )
    .unwrap();
    assert!(imp
        .robot
        .tension_limits()
        .iter()
        .all(|&l| l == (100.0, 5000.0)));
    assert_eq!(
        check_distances_against_rays(&imp.robot, [1.0, 1.0, 2.0]),
        13
    );
}

/// Renumbering the cables does not change the distances with limits (per-cable limits
/// travel with their cables).
#[test]
fn per_cable_limits_follow_renumbering() {
    let base = example_robot();
    let mut cables = base.cables().to_vec();
    for (i, c) in cables.iter_mut().enumerate() {
        c.tau_min = 0.2 + 0.1 * i as f64;
        c.tau_max = 8.0 + i as f64;
    }
    let robot = common::with_cables(&base, "r", cables);
    let order = [7, 6, 5, 4, 3, 2, 1, 0];
    let perm = robot.permuted(&order).unwrap();
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let opt = ReachOptions {
        index_only: true,
        ..Default::default()
    };
    let a = rank(&robot, &pose, &opt).unwrap();
    let b = rank(&perm, &pose, &opt).unwrap();
    assert_eq!(a.configurations.len(), b.configurations.len());
    for x in &a.configurations {
        let mapped: Vec<usize> = {
            let mut v: Vec<usize> = x
                .cables
                .iter()
                .map(|&c| order.iter().position(|&o| o == c - 1).unwrap() + 1)
                .collect();
            v.sort_unstable();
            v
        };
        let y = b
            .configurations
            .iter()
            .find(|y| y.cables == mapped)
            .expect("the same CC");
        let (ha, hb) = (x.index.hi.unwrap(), y.index.hi.unwrap());
        assert!(x.index.lo <= hb + 1e-12 && y.index.lo <= ha + 1e-12);
    }
}

/// Errors name the option.
#[test]
fn bad_limits_are_refused() {
    let r = example_robot();
    for (min, max, name) in [
        (Some(-1.0), None, "--tension-min"),
        (Some(f64::NAN), None, "--tension-min"),
        (Some(9.0), Some(8.0), "--tension-max"),
        (None, Some(f64::NAN), "--tension-max"),
    ] {
        let e = r
            .with_tension_limits(min, max, "--tension-min", "--tension-max")
            .unwrap_err();
        assert!(e.to_string().contains(name), "{e}");
    }
}

/// Criteria 2 and 3 with per-cable limits follow a renumbering of the cables: the same verdict
/// for the same CC, tension enclosures that meet cable by cable (criterion 3), the same subsets
/// with solutions (criterion 2, on the top-heavy platform whose 5-cable solution the limits keep).
#[test]
fn criteria_2_and_3_with_limits_follow_renumbering() {
    use cablerank::criteria::{subcc, uncertain, SubccOptions, SubsetResult, UncertainOptions};
    let base = example_robot();
    let order = [7, 6, 5, 4, 3, 2, 1, 0];
    let renumber = |c: usize| order.iter().position(|&o| o == c - 1).unwrap() + 1;
    let sorted = |v: Vec<usize>| {
        let mut v = v;
        v.sort_unstable();
        v
    };
    // criterion 3 at (0,1,2): a minimum on cable 6 between the float worst case (0.975 N)
    // and the nominal tension, a maximum on cable 3; each case with its permuted twin
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let cc = [3, 4, 5, 6, 7, 8];
    for limits in [
        vec![(6, 1.01, f64::INFINITY)],
        vec![(3, 0.0, 7.5)],
        vec![(5, 0.5, 8.0)],
    ] {
        let robot = common::with_cable_limits(&base, &limits);
        let perm = robot.permuted(&order).unwrap();
        let a = uncertain(&robot, &pose, &cc, &UncertainOptions::default()).unwrap();
        let pcc = sorted(cc.iter().map(|&c| renumber(c)).collect());
        let b = uncertain(&perm, &pose, &pcc, &UncertainOptions::default()).unwrap();
        assert_eq!(
            a.verdict, b.verdict,
            "{limits:?}: {:?} / {:?}",
            a.reason, b.reason
        );
        if let (Some(ta), Some(tb)) = (&a.tensions, &b.tensions) {
            for (k, &c) in cc.iter().enumerate() {
                let j = pcc.iter().position(|&x| x == renumber(c)).unwrap();
                let (x, y) = (ta[k], tb[j]);
                // both enclose the same set (the pavings' order differs): they meet
                assert!(
                    x.inf() <= y.sup() && y.inf() <= x.sup(),
                    "cable {c}: {x:?} / {y:?}"
                );
            }
        }
    }
    // criterion 2 on the top-heavy platform at (1,0,2), a maximum on cable 4 kept above both
    // its tensions
    let top = common::with_cables(
        &cablerank::Robot::from_arrays(
            &base.cables().iter().map(|c| c.anchor).collect::<Vec<_>>(),
            &base
                .cables()
                .iter()
                .map(|c| c.attachment)
                .collect::<Vec<_>>(),
            base.mass(),
            [0.0, 0.0, 2.0],
            base.gravity(),
        )
        .unwrap(),
        "top",
        base.cables().to_vec(),
    );
    let robot = common::with_cable_limits(&top, &[(4, 0.1, 20.0)]);
    let perm = robot.permuted(&order).unwrap();
    let pose = Pose::new([1.0, 0.0, 2.0]).unwrap();
    let a = subcc(&robot, &pose, &cc, &SubccOptions::default()).unwrap();
    let pcc = sorted(cc.iter().map(|&c| renumber(c)).collect());
    let b = subcc(&perm, &pose, &pcc, &SubccOptions::default()).unwrap();
    assert_eq!(a.verdict, b.verdict);
    let with =
        |r: &cablerank::criteria::CcSubcc, map: &dyn Fn(usize) -> usize| -> Vec<Vec<usize>> {
            let mut v: Vec<Vec<usize>> = r
                .subsets
                .iter()
                .filter(|s| s.result == SubsetResult::Solution)
                .map(|s| sorted(s.cables.iter().map(|&c| map(c)).collect()))
                .collect();
            v.sort();
            v
        };
    assert_eq!(with(&a, &renumber), with(&b, &|c| c));
    assert!(
        !with(&a, &|c| c).is_empty(),
        "the top-heavy platform keeps its 5-cable solution"
    );
}
