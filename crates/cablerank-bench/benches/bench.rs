//! Benchmarks of the core (criterion). `bench/run.sh` runs them and prints a table.
//!
//! (a) certified enumeration of the 28 CCs of the example robot at (0,1,2);
//! (b) criterion 1 for every valid CC at (0,1,2), tol 1e-9; (c) the same at (1,0,2);
//! (d) the floating-point baseline a user might write instead of criterion 1 (dense ray
//!     sampling of the float determinants, bisection of the first sign change to 1e-10,
//!     minimum over rays) for one CC at (0,1,2);
//! (e) criterion 1 for every valid CC of a 12-cable random robot (924 CCs);
//! (f) 1000 dependent interval multiply-adds (the unit cost of everything above);
//! (g) criterion 1 over the disk of radius 0.4 around (1, 0, 2) in the plane z = 2 (the
//!     paper's circle filled in) for the CC 3 4 5 6 7 8 (`criteria::surface_reach`, tol 1e-9 m;
//!     includes its validity check on the whole disk).
//! (h) the map's points: 11 points along y = 1 at z = 2, criterion 1 index only, each with
//!     its own expansion of the CCs' determinants (`map_point`) or shifting one shared
//!     expansion (`map_point_shared`, what `criteria::map` does);
//! (i) the certified workspace of the 28 CCs over the 12 m x 8 m slice at z = 2, resolution
//!     5 cm (`criteria::workspace`, all cores).
//!
//! Before the measurements, `main` computes once what the table needs besides times (boxes
//! processed, valid CCs, the agreement of the float baseline with the certified values) and
//! writes it to `$CARGO_TARGET_DIR/criterion/cablerank-summary.json`.

#[path = "../../cablerank/tests/common/mod.rs"]
mod common;

use cablerank::criteria::{rank, Ranking, ReachOptions};
use cablerank::criteria::{surface_reach, SurfaceReachOptions};
use cablerank::interval::Interval;
use cablerank::path::{Plane, Surface};
use cablerank::{configurations, Pose, Robot, Status};
use criterion::{black_box, Criterion};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::time::Duration;

/// Settings of the float baseline (d).
const RAY_DIRECTIONS: usize = 2000;
const RAY_STEP: f64 = 0.01; // m
const RAY_BISECTION: f64 = 1e-10; // m

/// The float baseline: for every condition (the six tensions, then the singularity), the
/// smallest first-sign-change distance over `RAY_DIRECTIONS` rays, scanning with
/// `RAY_STEP` up to `rmax` and bisecting to `RAY_BISECTION`. Returns the 7 distances
/// (`None`: no sign change found) and their minimum.
fn float_baseline(
    robot: &Robot,
    pos: [f64; 3],
    cables: &[usize],
    rmax: f64,
) -> (Vec<Option<f64>>, f64) {
    let dirs = common::fibonacci_sphere(RAY_DIRECTIONS);
    let steps = (rmax / RAY_STEP).ceil() as usize;
    let d: Vec<Option<f64>> = (0..7)
        .map(|k| {
            let replace = if k < 6 { Some(k) } else { None };
            dirs.iter()
                .filter_map(|&u| {
                    common::first_sign_change(
                        |t| common::det_along(robot, pos, cables, replace, u, t),
                        rmax,
                        steps,
                        RAY_BISECTION,
                    )
                })
                .fold(None, |m: Option<f64>, t| Some(m.map_or(t, |m| m.min(t))))
        })
        .collect();
    let index = d.iter().flatten().cloned().fold(f64::INFINITY, f64::min);
    (d, index)
}

/// A 12-cable random robot (fixed seed) and a pose where several CCs are valid.
fn random12() -> (Robot, [f64; 3]) {
    let mut rng = ChaCha8Rng::seed_from_u64(0xBE7C_0012);
    loop {
        let robot = common::random_robot(&mut rng, 12);
        for _ in 0..10 {
            let pos = common::random_position(&mut rng);
            if let Ok(ccs) = configurations(&robot, &Pose::new(pos).unwrap()) {
                if ccs.iter().filter(|c| c.status == Status::Valid).count() >= 5 {
                    return (robot, pos);
                }
            }
        }
    }
}

fn ranking_summary(name: &str, r: &Ranking) -> String {
    let valid: Vec<_> = r
        .configurations
        .iter()
        .filter(|c| c.status == Status::Valid)
        .collect();
    let boxes: usize = valid
        .iter()
        .flat_map(|c| c.conditions.iter().map(|k| k.boxes))
        .sum();
    let certified = valid.iter().all(|c| c.certified);
    let widest = valid.iter().map(|c| c.index.width()).fold(0.0, f64::max);
    format!("\"{name}\": {{\"valid_ccs\": {}, \"boxes\": {boxes}, \"all_certified\": {certified}, \"widest_index\": {widest:e}}}", valid.len())
}

/// What the table needs besides the times; printed and written as JSON.
fn summary() {
    let robot = common::example_robot();
    let opt = ReachOptions {
        tol: 1e-9,
        ..Default::default()
    };
    let mut parts = vec![];
    for (name, pos) in [
        ("rank_0_1_2", [0.0, 1.0, 2.0]),
        ("rank_1_0_2", [1.0, 0.0, 2.0]),
    ] {
        let r = rank(&robot, &Pose::new(pos).unwrap(), &opt).unwrap();
        parts.push(ranking_summary(name, &r));
    }
    let fast = ReachOptions {
        index_only: true,
        ..opt
    };
    let r = rank(&robot, &Pose::new([0.0, 1.0, 2.0]).unwrap(), &fast).unwrap();
    parts.push(ranking_summary("rank_index_only_0_1_2", &r));
    let (r12, p12) = random12();
    let r = rank(&r12, &Pose::new(p12).unwrap(), &opt).unwrap();
    parts.push(ranking_summary("rank_random12", &r));
    parts.push(format!(
        "\"random12_pose\": [{}, {}, {}]",
        p12[0], p12[1], p12[2]
    ));
    // the float baseline against the certified values
    let pos = [0.0, 1.0, 2.0];
    let r = rank(&robot, &Pose::new(pos).unwrap(), &opt).unwrap();
    let cc = &r.configurations[0];
    let (d, index) = float_baseline(&robot, pos, &cc.cables, r.max_radius);
    let mut worst: f64 = 0.0;
    let mut rows = vec![];
    for (k, cond) in cc.conditions.iter().enumerate() {
        let (lo, hi) = (cond.distance.lo, cond.distance.hi.unwrap_or(f64::INFINITY));
        let err = d[k]
            .map(|x| {
                if x < lo {
                    lo - x
                } else if x > hi {
                    x - hi
                } else {
                    0.0
                }
            })
            .unwrap_or(f64::INFINITY);
        worst = worst.max(err);
        rows.push(format!("{{\"condition\": \"{:?}\", \"certified\": [{lo:.12}, {hi:.12}], \"float\": {}, \"error\": {err:e}}}", cond.condition, d[k].map(|x| format!("{x:.12}")).unwrap_or("null".into())));
    }
    let ierr = if index < cc.index.lo {
        cc.index.lo - index
    } else {
        (index - cc.index.hi.unwrap_or(f64::INFINITY)).max(0.0)
    };
    parts.push(format!(
        "\"float_baseline\": {{\"cc\": {:?}, \"directions\": {RAY_DIRECTIONS}, \"step\": {RAY_STEP}, \"bisection\": {RAY_BISECTION:e}, \"index_float\": {index:.12}, \"index_certified\": [{:.12}, {:.12}], \"index_error\": {ierr:e}, \"worst_condition_error\": {worst:e}, \"conditions\": [{}]}}",
        cc.cables,
        cc.index.lo,
        cc.index.hi.unwrap_or(f64::INFINITY),
        rows.join(", ")
    ));
    let (disk, cc) = disk_case();
    let d = surface_reach(
        &robot,
        &disk,
        &cablerank::Rotation::identity(),
        &cc,
        &SurfaceReachOptions::default(),
    )
    .unwrap();
    let idx = d.index.unwrap();
    parts.push(format!(
        "\"surface_index_disk\": {{\"cc\": {:?}, \"boxes\": {}, \"certified\": {}, \"index\": [{:.12}, {:.12}]}}",
        d.cables,
        d.conditions.iter().map(|k| k.boxes).sum::<usize>(),
        d.certified,
        idx.lo,
        idx.hi.unwrap_or(f64::INFINITY)
    ));
    let json = format!("{{{}}}\n", parts.join(",\n "));
    print!("cablerank summary: {json}");
    let dir = std::path::PathBuf::from(
        std::env::var("CARGO_TARGET_DIR")
            .unwrap_or_else(|_| concat!(env!("CARGO_MANIFEST_DIR"), "/../../target").into()),
    )
    .join("criterion");
    std::fs::create_dir_all(&dir).ok();
    std::fs::write(dir.join("cablerank-summary.json"), json).ok();
}

/// (g): the disk of radius 0.4 around (1, 0, 2), z = 2, and the CC 3 4 5 6 7 8.
fn disk_case() -> (Surface, Vec<usize>) {
    (
        Surface::disk([1.0, 0.0, 2.0], 0.4, Plane::XY).unwrap(),
        vec![3, 4, 5, 6, 7, 8],
    )
}

fn benches(c: &mut Criterion) {
    let robot = common::example_robot();
    let p012 = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let p102 = Pose::new([1.0, 0.0, 2.0]).unwrap();
    let opt = ReachOptions {
        tol: 1e-9,
        ..Default::default()
    };
    let mut g = c.benchmark_group("cablerank");
    g.bench_function("enumerate_28_ccs_0_1_2", |b| {
        b.iter(|| configurations(black_box(&robot), black_box(&p012)).unwrap())
    });
    g.sample_size(20);
    g.bench_function("rank_0_1_2", |b| {
        b.iter(|| rank(black_box(&robot), black_box(&p012), &opt).unwrap())
    });
    let fast = ReachOptions {
        index_only: true,
        ..opt
    };
    g.bench_function("rank_index_only_0_1_2", |b| {
        b.iter(|| rank(black_box(&robot), black_box(&p012), &fast).unwrap())
    });
    g.bench_function("rank_1_0_2", |b| {
        b.iter(|| rank(black_box(&robot), black_box(&p102), &opt).unwrap())
    });
    g.sample_size(10);
    let r = rank(&robot, &p012, &opt).unwrap();
    let cables = r.configurations[0].cables.clone();
    let rmax = r.max_radius;
    g.bench_function("float_rays_one_cc_0_1_2", |b| {
        b.iter(|| float_baseline(black_box(&robot), [0.0, 1.0, 2.0], &cables, rmax))
    });
    let (r12, p12) = random12();
    let p12 = Pose::new(p12).unwrap();
    g.bench_function("rank_random12", |b| {
        b.iter(|| rank(black_box(&r12), black_box(&p12), &opt).unwrap())
    });
    let (disk, cc) = disk_case();
    let rot = cablerank::Rotation::identity();
    g.bench_function("surface_index_disk_cc_345678", |b| {
        b.iter(|| {
            surface_reach(
                black_box(&robot),
                black_box(&disk),
                &rot,
                &cc,
                &SurfaceReachOptions::default(),
            )
            .unwrap()
        })
    });
    // (h) the map's points, with and without the shared expansion
    let row: Vec<[f64; 3]> = (0..11).map(|i| [-5.0 + i as f64, 1.0, 2.0]).collect();
    let id = cablerank::Rotation::identity();
    g.bench_function("map_11_points_own_expansions", |b| {
        b.iter(|| {
            for p in &row {
                cablerank::criteria::map_point(black_box(&robot), *p, &id, &fast).unwrap();
            }
        })
    });
    let shared = cablerank::criteria::map::SharedExpansions::new(&robot, &id, [0.0, 0.0, 2.0]);
    g.bench_function("map_11_points_shared_expansions", |b| {
        b.iter(|| {
            for p in &row {
                cablerank::criteria::map::map_point_shared(
                    black_box(&robot),
                    *p,
                    &id,
                    &fast,
                    &shared,
                )
                .unwrap();
            }
        })
    });
    // (i) the certified workspace, 12 m x 8 m at 5 cm
    let region = cablerank::criteria::Region::new([-6.0, -4.0, 2.0], [6.0, 4.0, 2.0]).unwrap();
    let never = std::sync::atomic::AtomicBool::new(false);
    g.bench_function("workspace_12x8_5cm", |b| {
        b.iter(|| {
            cablerank::criteria::workspace(
                black_box(&robot),
                &region,
                &id,
                None,
                &cablerank::criteria::WorkspaceOptions {
                    resolution: 0.05,
                    ..Default::default()
                },
                &|_| {},
                &never,
            )
            .unwrap()
        })
    });
    // (f) the unit cost behind everything: one interval multiply-add (a dependent chain of
    // 1000, so the time per operation is latency, not throughput)
    let xs: Vec<Interval> = (0..1000)
        .map(|i| cablerank::interval::iv(1.0 + i as f64 * 1e-3, 1.0 + i as f64 * 1e-3 + 1e-12))
        .collect();
    g.sample_size(50);
    g.bench_function("interval_mul_add_x1000", |b| {
        b.iter(|| {
            let mut acc = cablerank::interval::pt(0.5);
            for x in black_box(&xs) {
                acc = acc * cablerank::interval::pt(0.999) + *x * cablerank::interval::pt(1e-3);
            }
            acc
        })
    });
    g.finish();
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    // `cargo bench` passes --bench; `cargo test --benches` and `--list` do not need the summary
    if args.iter().any(|a| a == "--bench") && !args.iter().any(|a| a == "--list") {
        summary();
    }
    let mut c = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .configure_from_args();
    benches(&mut c);
    c.final_summary();
}
