//! Independent re-checks shared by the tests of criterion 1 along a path, over a surface and
//! with tension limits: witnesses, pose indices at sampled points, random shapes.

use cablerank::criteria::{reach, Condition, Enclosure, ReachOptions};
use cablerank::interval::{pt, Interval};
use cablerank::statics::pose_geometry;
use cablerank::{Pose, Robot};

/// Float distance between two points.
pub fn dist3(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// The column of the CC `cables` replaced by `F` in the determinant of `condition` (`None`:
/// the singularity, `det M_S` itself). No tension limits here.
pub fn replaced_column(cables: &[usize], condition: Condition) -> Option<usize> {
    match condition {
        Condition::Tension { cable } => Some(cables.iter().position(|&x| x == cable).unwrap()),
        Condition::Singularity => None,
        Condition::TensionMax { .. } => unreachable!("no tension limits here"),
    }
}

/// The proven sign of determinant `replace` (None: the singularity) of the CC at the float
/// position `p`: the core's pose geometry, interval elimination built independently.
pub fn det_sign_at(
    robot: &Robot,
    p: [f64; 3],
    cables: &[usize],
    replace: Option<usize>,
) -> Option<i8> {
    let g = pose_geometry(robot, &Pose::new(p).unwrap()).unwrap();
    super::interval_det_sign(&g.col, &g.wrench, cables, replace)
}

/// The witness of one condition with the upper bound `h` re-checked: the determinant's
/// proven signs at the two ends are opposite, and both ends are within `h` of `p` (the point
/// of the path or surface enclosed with intervals, named `at` in the messages).
pub fn check_witness_ends(
    robot: &Robot,
    cables: &[usize],
    condition: Condition,
    h: f64,
    ends: &[[f64; 3]; 2],
    p: &[Interval; 3],
    at: &str,
) {
    let replace = replaced_column(cables, condition);
    let signs: Vec<i8> = ends
        .iter()
        .map(|e| {
            det_sign_at(robot, *e, cables, replace)
                .unwrap_or_else(|| panic!("sign not proven at {e:?}"))
        })
        .collect();
    assert_ne!(
        signs[0], signs[1],
        "{cables:?} {condition:?}: no sign change on the witness"
    );
    for e in ends {
        let d = (0..3)
            .fold(pt(0.0), |s, l| s + (pt(e[l]) - p[l]).sqr())
            .sqrt();
        assert!(
            d.sup() <= h,
            "{cables:?} {condition:?}: witness end {e:?} at {} > {h} from {at}",
            d.sup()
        );
    }
}

/// A witness checked in floating point: both ends within `hi` (+ 1e-12) of `c`, and the float
/// condition `f` of opposite signs at them. The ends are within ~1e-10 of the zero set: the
/// float values may be rounding noise, so only a clear same-sign pair is a contradiction.
pub fn check_float_witness(
    f: &dyn Fn([f64; 3]) -> f64,
    c: [f64; 3],
    ends: &[[f64; 3]],
    hi: f64,
    what: &str,
) {
    for e in ends {
        let d = dist3(*e, c);
        assert!(d <= hi + 1e-12, "{d} {hi}");
    }
    let (a, b) = (f(ends[0]), f(ends[1]));
    let scale = f(c).abs();
    assert!(
        a.signum() != b.signum() || a.abs().min(b.abs()) < 1e-6 * scale,
        "{what}: {a} {b}"
    );
}

/// Criterion 1 of the CC `cables` at the sampled position `p` (index only, tol 1e-9): certified,
/// and the `kind` index `idx` (of a path or a surface) is not above it. Returns the pose
/// index's lower end; `at` names the sample in the messages.
pub fn pose_index_at_sample(
    robot: &Robot,
    p: [f64; 3],
    cables: &[usize],
    idx: Enclosure,
    kind: &str,
    at: &str,
) -> f64 {
    let opt = ReachOptions {
        tol: 1e-9,
        index_only: true,
        ..ReachOptions::default()
    };
    let r = reach(robot, &Pose::new(p).unwrap(), cables, &opt).unwrap();
    assert!(r.certified, "{cables:?} at {at}");
    // The sample point is within 1e-15 of the exact point.
    assert!(
        idx.lo <= r.index.hi.unwrap() + 1e-12,
        "{cables:?}: {kind} index {idx:?} above the pose index {:?} at {at}",
        r.index
    );
    r.index.lo
}

/// Up to 40 random robots (8 cables, seeded with `seed`), each with a random centre and the
/// radius `0.05 + spread * U(0, 1)`, given to `check`, which returns the number of CCs it
/// checked (`None` when the shape or its ranking is refused); stops once `enough` CCs are
/// checked. Returns the numbers of shapes analysed and of CCs checked.
pub fn random_robots_around(
    seed: u64,
    spread: f64,
    enough: usize,
    mut check: impl FnMut(&Robot, [f64; 3], f64) -> Option<usize>,
) -> (usize, usize) {
    use rand::SeedableRng;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let (mut shapes, mut ccs) = (0, 0);
    for _ in 0..40 {
        let r = super::random_robot(&mut rng, 8);
        let centre = super::random_position(&mut rng);
        let radius = 0.05 + spread * rand::Rng::gen::<f64>(&mut rng);
        let Some(n) = check(&r, centre, radius) else {
            continue;
        };
        shapes += 1;
        ccs += n;
        if ccs >= enough {
            break;
        }
    }
    (shapes, ccs)
}
