//! Integration tests of the certified workspace (`criteria::workspace`, SPEC section 9):
//! dense floating-point sampling never contradicts a cell (an independent float solve of
//! the tensions, with a margin); the area enclosures bracket a Monte Carlo estimate; the
//! certified statics at random points agree with the cells; the result does not depend on
//! the split into blocks or the number of threads; cancellation and bad options.

mod common;

use cablerank::criteria::workspace::{
    workspace, workspace_blocks, workspace_range, CellStatus, Region, WorkspaceOptions,
    WorkspaceResult,
};
use cablerank::statics::configurations;
use cablerank::{Pose, Robot, Rotation, Status};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::sync::atomic::AtomicBool;

fn no_progress(_: usize) {}

fn run(robot: &Robot, region: Region, resolution: f64) -> WorkspaceResult {
    let opts = WorkspaceOptions {
        resolution,
        ..WorkspaceOptions::default()
    };
    run_with(
        robot,
        region,
        None,
        &opts,
        &no_progress,
        &AtomicBool::new(false),
    )
}

/// The workspace of every CC over `region` at the identity orientation.
fn run_with(
    robot: &Robot,
    region: Region,
    ccs: Option<&[Vec<usize>]>,
    opts: &WorkspaceOptions,
    progress: &(dyn Fn(usize) + Sync),
    cancel: &AtomicBool,
) -> WorkspaceResult {
    let rot = Rotation::identity();
    workspace(robot, &region, &rot, ccs, opts, progress, cancel).unwrap()
}

/// Cells by bucket of a uniform grid over the region, to find the cells containing a point.
struct Lookup {
    lo: [f64; 3],
    step: [f64; 3],
    n: [usize; 3],
    buckets: Vec<Vec<usize>>,
}

impl Lookup {
    fn new(r: &WorkspaceResult, n: [usize; 3]) -> Lookup {
        let lo = r.region.lo;
        let step: [f64; 3] =
            std::array::from_fn(|k| ((r.region.hi[k] - lo[k]) / n[k] as f64).max(1e-300));
        let mut buckets = vec![vec![]; n[0] * n[1] * n[2]];
        let idx =
            |k: usize, v: f64| (((v - lo[k]) / step[k]).floor().max(0.0) as usize).min(n[k] - 1);
        for (c, cell) in r.cells.iter().enumerate() {
            let a: [usize; 3] = std::array::from_fn(|k| idx(k, cell.lo[k]));
            let b: [usize; 3] = std::array::from_fn(|k| idx(k, cell.hi[k]));
            for z in a[2]..=b[2] {
                for y in a[1]..=b[1] {
                    for x in a[0]..=b[0] {
                        buckets[(z * n[1] + y) * n[0] + x].push(c);
                    }
                }
            }
        }
        Lookup {
            lo,
            step,
            n,
            buckets,
        }
    }

    fn cells_at<'a>(
        &'a self,
        r: &'a WorkspaceResult,
        p: [f64; 3],
    ) -> impl Iterator<Item = usize> + 'a {
        let i: [usize; 3] = std::array::from_fn(|k| {
            (((p[k] - self.lo[k]) / self.step[k]).floor().max(0.0) as usize).min(self.n[k] - 1)
        });
        self.buckets[(i[2] * self.n[1] + i[1]) * self.n[0] + i[0]]
            .iter()
            .copied()
            .filter(move |&c| r.cells[c].contains(p))
    }
}

/// The float verdict at a point: `Some(true)` clearly valid, `Some(false)` clearly invalid
/// (a tension clearly below its minimum, 0 without limits, or above its maximum, or the pose
/// not admissible by a clear margin), `None` too close to call (within the relative margin).
fn float_verdict(robot: &Robot, p: [f64; 3], cables: &[usize]) -> Option<bool> {
    let (lo, hi) = robot.anchor_bounds();
    let m = 1e-9;
    let inside_frame = p[0] > lo[0] + m && p[0] < hi[0] - m && p[1] > lo[1] + m && p[1] < hi[1] - m;
    let suspended = robot
        .cables()
        .iter()
        .all(|c| p[2] + c.attachment[2] < c.anchor[2] - m);
    let outside_frame =
        p[0] < lo[0] - m || p[0] > hi[0] + m || p[1] < lo[1] - m || p[1] > hi[1] + m;
    if outside_frame
        || robot
            .cables()
            .iter()
            .any(|c| p[2] + c.attachment[2] > c.anchor[2] + m)
    {
        return Some(false);
    }
    if !(inside_frame && suspended) {
        return None;
    }
    let t = common::float_tensions(robot, p, cables)?;
    let scale = t.iter().map(|x| x.abs()).fold(0.0, f64::max);
    if !scale.is_finite() || scale > 1e8 {
        return None; // near a singularity: too close to call in floating point
    }
    let margin = 1e-7 * scale.max(1.0);
    let limits = robot.tension_limits();
    let lim: Vec<(f64, f64)> = cables.iter().map(|&c| limits[c - 1]).collect();
    if t.iter()
        .zip(&lim)
        .all(|(&x, &(lo, hi))| x > lo + margin && x < hi - margin)
    {
        Some(true)
    } else if t
        .iter()
        .zip(&lim)
        .any(|(&x, &(lo, hi))| x < lo - margin || x > hi + margin)
    {
        Some(false)
    } else {
        None
    }
}

/// The cells holding the point `p` agree with the certified statics there (`ccs`): a CC
/// valid at `p` is not outside on them, an invalid one not inside.
fn check_cells_at(robot: &Robot, r: &WorkspaceResult, p: [f64; 3]) {
    let look = Lookup::new(r, [80, 60, 1]);
    let at: Vec<usize> = look.cells_at(r, p).collect();
    assert!(!at.is_empty());
    for t in configurations(robot, &Pose::new(p).unwrap()).unwrap() {
        let j = r.ccs.iter().position(|c| *c == t.cables).unwrap();
        for &c in &at {
            let s = r.cell_status(c, j);
            match t.status {
                Status::Valid => assert_ne!(s, CellStatus::Outside, "{:?}", t.cables),
                Status::Invalid => assert_ne!(s, CellStatus::Inside, "{:?}", t.cables),
                Status::Undecided => {}
            }
        }
    }
}

fn check_sampling(robot: &Robot, r: &WorkspaceResult, n: usize, seed: u64) -> usize {
    let look = Lookup::new(r, [120, 80, if r.region.dims() == 3 { 20 } else { 1 }]);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut checked = 0;
    for _ in 0..n {
        let p: [f64; 3] = std::array::from_fn(|k| {
            r.region.lo[k] + rng.gen::<f64>() * (r.region.hi[k] - r.region.lo[k])
        });
        let cells: Vec<usize> = look.cells_at(r, p).collect();
        assert!(!cells.is_empty(), "no cell contains {p:?}");
        for (j, cc) in r.ccs.iter().enumerate() {
            let Some(v) = float_verdict(robot, p, cc) else {
                continue;
            };
            for &c in &cells {
                let s = r.cell_status(c, j);
                checked += 1;
                assert!(
                    s != if v {
                        CellStatus::Outside
                    } else {
                        CellStatus::Inside
                    },
                    "CC {cc:?} at {p:?}: float says {} but cell {:?} is {}",
                    if v { "valid" } else { "invalid" },
                    r.cells[c],
                    s.as_str()
                );
            }
        }
    }
    checked
}

/// The paper's robot and its complete workspace over the rectangle 12 m x 8 m at z = 2,
/// cells of `step`.
fn paper_rectangle(step: f64) -> (Robot, WorkspaceResult) {
    let robot = common::example_robot();
    let region = Region::new([-6.0, -4.0, 2.0], [6.0, 4.0, 2.0]).unwrap();
    let r = run(&robot, region, step);
    assert!(r.complete());
    (robot, r)
}

#[test]
fn dense_sampling_never_contradicts_a_cell_on_the_paper_robot() {
    let (robot, r) = paper_rectangle(0.03);
    // 10^5 points x 28 CCs: some 2.8 million verdicts compared (10^6 points in
    // bench/workspace.sh).
    let checked = check_sampling(&robot, &r, 100_000, 1);
    assert!(checked > 2_500_000, "{checked}");
    // The CCs valid at the paper's pose (0, 1, 2) have inside cells there.
    check_cells_at(&robot, &r, [0.0, 1.0, 2.0]);
}

#[test]
fn dense_sampling_in_a_box_and_on_random_robots() {
    let robot = common::example_robot();
    // A box through the top of the frame (cells not suspended, or partly) and off-centre.
    let region = Region::new([-1.0, 0.0, 3.5], [2.0, 2.0, 5.0]).unwrap();
    let r = run(&robot, region, 0.1);
    assert!(r.complete());
    assert!(check_sampling(&robot, &r, 20_000, 2) > 100_000);
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for seed in 0..3 {
        let robot = common::random_robot(&mut rng, 7);
        let region = Region::new([-3.0, -2.0, 1.5], [3.0, 2.0, 1.5]).unwrap();
        let r = run(&robot, region, 0.05);
        assert!(check_sampling(&robot, &r, 20_000, 10 + seed) > 10_000);
    }
}

#[test]
fn area_enclosures_bracket_the_monte_carlo_estimate() {
    let robot = common::example_robot();
    let region = Region::new([-6.0, -4.0, 2.0], [6.0, 4.0, 2.0]).unwrap();
    let r = run(&robot, region, 0.04);
    let area = 96.0;
    let n = 100_000;
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let pts: Vec<[f64; 3]> = (0..n)
        .map(|_| [rng.gen_range(-6.0..6.0), rng.gen_range(-4.0..4.0), 2.0])
        .collect();
    let mut some_valid = 0;
    for (j, cc) in r.ccs.iter().enumerate() {
        let m = r.measures[j];
        assert!(m.inside <= m.upper && m.upper <= area * (1.0 + 1e-12));
        let hits = pts
            .iter()
            .filter(|p| {
                common::float_tensions(&robot, **p, cc).is_some_and(|t| t.iter().all(|x| *x > 0.0))
            })
            .count();
        let est = area * hits as f64 / n as f64;
        // 5 standard deviations of the binomial estimate, plus one sample's area.
        let q = hits as f64 / n as f64;
        let sd = area * (q * (1.0 - q) / n as f64).sqrt();
        let slack = 5.0 * sd + area / n as f64;
        assert!(
            m.inside - slack <= est && est <= m.upper + slack,
            "CC {cc:?}: Monte Carlo {est} m2 outside [{}, {}] +- {slack}",
            m.inside,
            m.upper
        );
        // The boundary is thin: the enclosure is tight.
        assert!(
            m.boundary < 0.04 * area,
            "CC {cc:?}: boundary {} m2",
            m.boundary
        );
        if m.inside > 0.0 {
            some_valid += 1;
        }
    }
    assert!(some_valid >= 4, "{some_valid}");
}

#[test]
fn blocks_and_threads_do_not_change_the_result() {
    let robot = common::example_robot();
    let region = Region::new([-2.0, -1.0, 2.0], [2.0, 1.0, 2.0]).unwrap();
    let ccs = vec![vec![3, 4, 5, 6, 7, 8], vec![1, 2, 3, 4, 5, 6]];
    let opts = WorkspaceOptions {
        resolution: 0.02,
        ..WorkspaceOptions::default()
    };
    let never = AtomicBool::new(false);
    let rot = Rotation::identity();
    let run_all = || run_with(&robot, region, Some(&ccs), &opts, &no_progress, &never);
    let whole = run_all();
    let n = workspace_blocks(&region).len();
    let parts: Vec<_> = [0..n / 3, n / 3..n / 2, n / 2..n]
        .into_iter()
        .map(|rg| {
            workspace_range(
                &robot,
                &region,
                &rot,
                Some(&ccs),
                &opts,
                rg,
                &no_progress,
                &never,
            )
            .unwrap()
        })
        .collect();
    let joined = WorkspaceResult::join(parts).unwrap();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(run_all);
    for other in [&joined, &one] {
        assert_eq!(whole.cells, other.cells);
        assert_eq!(whole.status, other.status);
        assert_eq!(whole.best, other.best);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&whole.index_lo), bits(&other.index_lo));
        assert_eq!(whole.measures, other.measures);
    }
}

#[test]
fn the_best_cc_has_the_largest_index_bound_and_it_is_a_lower_bound() {
    let robot = common::example_robot();
    let region = Region::new([-0.5, 0.5, 2.0], [0.5, 1.5, 2.0]).unwrap();
    let r = run(&robot, region, 0.02);
    // At cells around (0, 1, 2) the best CC's index bound is below the index at any point
    // of the cell (criterion 1 at the cell's centre, certified by `rank`).
    let look = Lookup::new(&r, [20, 20, 1]);
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let ranking = cablerank::criteria::rank(&robot, &pose, &Default::default()).unwrap();
    for c in look.cells_at(&r, [0.0, 1.0, 2.0]) {
        let b = r.best[c].expect("a CC is inside around (0, 1, 2)");
        let lo = r.index_lo[c];
        let cc = &r.ccs[b];
        let reach = ranking
            .configurations
            .iter()
            .find(|x| &x.cables == cc)
            .unwrap();
        assert!(lo <= reach.index.hi.unwrap(), "{lo} > {:?}", reach.index);
        // The bound is useful: within 0.2 m of the index for a cell of 2-8 cm.
        assert!(
            lo > reach.index.lo - 0.2 - r.cells[c].width(),
            "{lo} vs {:?}",
            reach.index
        );
    }
}

#[test]
fn cancelled_runs_keep_what_is_done_and_stay_enclosures() {
    let robot = common::example_robot();
    let region = Region::new([-6.0, -4.0, 2.0], [6.0, 4.0, 2.0]).unwrap();
    let cancel = AtomicBool::new(false);
    let count = std::sync::atomic::AtomicUsize::new(0);
    let progress = common::cancel_after(10, &count, &cancel);
    let opts = WorkspaceOptions {
        resolution: 0.05,
        ..WorkspaceOptions::default()
    };
    let r = run_with(&robot, region, None, &opts, &progress, &cancel);
    assert!(r.cancelled && !r.complete());
    let full = run(&robot, region, 0.05);
    for j in 0..r.ccs.len() {
        let (a, b) = (r.measures[j], full.measures[j]);
        assert!(a.not_computed > 0.0 || a.upper == b.upper);
        // The interrupted enclosure contains the full one.
        assert!(a.inside <= b.inside + 1e-9 && b.upper <= a.upper + 1e-9);
    }
    // Budget: the same, with a reason.
    let opts = WorkspaceOptions {
        max_cells: 500,
        ..WorkspaceOptions::default()
    };
    let r = run_with(
        &robot,
        region,
        None,
        &opts,
        &no_progress,
        &AtomicBool::new(false),
    );
    assert!(r.incomplete.as_deref().unwrap().contains("budget"));
    assert!(r.status.contains(&CellStatus::NotComputed));
}

#[test]
fn bad_options_are_errors_naming_the_quantity() {
    let robot = common::example_robot();
    let never = AtomicBool::new(false);
    let rot = Rotation::identity();
    assert!(Region::new([1.0, 0.0, 2.0], [0.0, 1.0, 2.0])
        .unwrap_err()
        .to_string()
        .contains('x'));
    assert!(Region::new([0.0, 0.0, 2.0], [1.0, f64::NAN, 2.0]).is_err());
    let region = Region::new([0.0, 0.0, 2.0], [1.0, 1.0, 2.0]).unwrap();
    for (o, name) in [
        (
            WorkspaceOptions {
                resolution: 0.0,
                ..Default::default()
            },
            "resolution",
        ),
        (
            WorkspaceOptions {
                max_cells: 0,
                ..Default::default()
            },
            "max_cells",
        ),
    ] {
        let e = workspace(&robot, &region, &rot, None, &o, &no_progress, &never).unwrap_err();
        assert!(e.to_string().contains(name), "{e}");
    }
    let e = workspace(
        &robot,
        &region,
        &rot,
        Some(&[vec![1, 2, 3, 4, 5, 9]]),
        &Default::default(),
        &no_progress,
        &never,
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("ccs"), "{e}");
}

/// The acceptance run of the issue (bench/workspace.sh runs it; a minute or more): the
/// paper's robot at z = 2 over 12 m x 8 m at 1 cm, 10^6 random points never contradict a
/// cell, and the boundary share of every CC is under 2% of the rectangle.
#[test]
#[ignore]
fn acceptance_a_million_points_at_one_centimetre() {
    let (robot, r) = paper_rectangle(0.01);
    let checked = check_sampling(&robot, &r, 1_000_000, 42);
    assert!(checked > 25_000_000, "{checked}");
    let worst = r
        .measures
        .iter()
        .map(|m| m.boundary / 96.0)
        .fold(0.0, f64::max);
    assert!(worst < 0.02, "boundary share {worst}");
    println!(
        "verdicts compared: {checked}; largest boundary share: {:.4}%",
        100.0 * worst
    );
}

/// The paper's robot with the acceptance's tension limits, 0.5 N to 8 N.
fn paper_robot_with_limits() -> Robot {
    let robot = common::example_robot();
    robot
        .with_tension_limits(Some(0.5), Some(8.0), "min", "max")
        .unwrap()
}

/// Issue 15 in the workspace: with tension limits, dense sampling never contradicts a cell
/// (a point of an inside cell has every float tension within its limits, a point of an
/// outside cell one beyond a limit), on the paper's robot with the acceptance's limits and on
/// random robots with random limits per cable.
#[test]
fn with_tension_limits_dense_sampling_never_contradicts_a_cell() {
    let robot = paper_robot_with_limits();
    let region = Region::new([-4.0, -3.0, 2.0], [4.0, 3.0, 2.0]).unwrap();
    let r = run(&robot, region, 0.08);
    assert!(r.complete());
    assert!(check_sampling(&robot, &r, 30_000, 21) > 500_000);
    // The limits cut the workspaces: inside with limits <= upper without, and the CCs valid
    // at (0, 1, 2) within the limits are inside there.
    let plain = run(&common::example_robot(), region, 0.08);
    for j in 0..r.ccs.len() {
        assert!(r.measures[j].inside <= plain.measures[j].upper);
    }
    assert!(r.measures.iter().any(|m| m.inside > 1.0));
    assert!(r
        .measures
        .iter()
        .zip(&plain.measures)
        .any(|(a, b)| a.upper < b.inside));
    check_cells_at(&robot, &r, [0.0, 1.0, 2.0]);
    let mut rng = ChaCha8Rng::seed_from_u64(23);
    for seed in 0..1 {
        let base = common::random_robot(&mut rng, 7);
        // Per-cable limits: a minimum for every other cable, a maximum for each.
        let cables: Vec<cablerank::robot::Cable> = base
            .cables()
            .iter()
            .enumerate()
            .map(|(k, c)| {
                let mut c = c.clone();
                c.tau_min = if k % 2 == 1 {
                    rng.gen_range(0.2..2.0) * base.mass()
                } else {
                    0.0
                };
                c.tau_max = rng.gen_range(8.0..20.0) * base.mass();
                c
            })
            .collect();
        let robot = common::with_cables(&base, "random with limits", cables);
        assert!(!robot.unlimited());
        let region = Region::new([-3.0, -2.0, 1.5], [3.0, 2.0, 1.5]).unwrap();
        let r = run(&robot, region, 0.05);
        assert!(r.complete());
        assert!(check_sampling(&robot, &r, 10_000, 30 + seed) > 10_000);
    }
}

/// With tension limits the index bound of an inside cell is a lower bound: every point within
/// it of the cell is valid within the limits (float, where it can tell).
#[test]
fn with_tension_limits_the_index_bound_of_a_cell_is_a_lower_bound() {
    let robot = paper_robot_with_limits();
    let region = Region::new([-1.5, -0.5, 2.0], [1.5, 2.0, 2.0]).unwrap();
    let r = run(&robot, region, 0.05);
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let (mut checked, mut positive) = (0, 0);
    for (c, cell) in r.cells.iter().enumerate() {
        let Some(b) = r.best[c] else { continue };
        let d = r.index_lo[c];
        assert!(d >= 0.0, "{d}");
        if d > 0.0 {
            positive += 1;
        }
        for _ in 0..4 {
            let p0: [f64; 3] =
                std::array::from_fn(|k| cell.lo[k] + rng.gen::<f64>() * (cell.hi[k] - cell.lo[k]));
            let a = rng.gen_range(0.0..std::f64::consts::TAU);
            let z = rng.gen_range(-1.0f64..1.0);
            let h = (1.0 - z * z).sqrt();
            let u = [h * a.cos(), h * a.sin(), z];
            let s = d * rng.gen::<f64>().sqrt();
            let p = std::array::from_fn(|k| p0[k] + s * u[k]);
            let v = float_verdict(&robot, p, &r.ccs[b]);
            assert_ne!(
                v,
                Some(false),
                "CC {:?} invalid at {p:?}, within {d} of {cell:?}",
                r.ccs[b]
            );
            checked += usize::from(v.is_some());
        }
    }
    assert!(checked > 1000 && positive > 100, "{checked} {positive}");
}

/// Limits 0 and none are the paper's model: the same paving, cell for cell.
#[test]
fn zero_and_no_tension_limits_change_nothing() {
    let plain = common::example_robot();
    let robot = plain
        .with_tension_limits(Some(0.0), Some(f64::INFINITY), "min", "max")
        .unwrap();
    let region = Region::new([-2.0, -1.0, 2.0], [2.0, 2.0, 2.0]).unwrap();
    let a = run(&plain, region, 0.08);
    let b = run(&robot, region, 0.08);
    assert_eq!(a.cells, b.cells);
    assert_eq!(a.status, b.status);
    assert_eq!(a.best, b.best);
    assert_eq!(format!("{:?}", a.index_lo), format!("{:?}", b.index_lo));
}
