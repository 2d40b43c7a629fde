//! `cablerank map`: the robustness map, criterion 1 over a grid of positions at constant
//! orientation ([`cablerank::criteria::map`]). This file reads the options ([`MapArgs`]), shows a
//! progress bar on a terminal, turns Ctrl-C into the core's cancel flag, and writes the
//! answer: a summary (or `--json`), the data (`--data` CSV or NPZ) and a picture (`--out`
//! PNG). The grid is computed in chunks and the answer streamed: the CSV is written as the
//! chunks come, the summary is accumulated, and only the compact columns of the NPZ and the
//! picture (or the points of `--json`) are kept, so memory does not grow with the grid
//! otherwise. Before the work: the size of the job (points, memory, an estimate of the
//! time) is checked, a job too large for the memory is refused, and a long one needs `--yes`.
//! NPZ: npyz and zip ([`crate::npz`]); PNG: [`crate::figure`] (tiny-skia, the png crate).

pub use crate::args::MapArgs;

use crate::text::{shared_digits, sig};
use cablerank::criteria::map::{map_range, to_csv, Grid, MapPoint, MapResult, PointStatus};
use cablerank::criteria::ReachOptions;
use cablerank::statics::combinations;
use cablerank::{Error, Robot};
use serde_json::{json, Value};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::{IsTerminal, Write as _};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// Exit code of a run interrupted with Ctrl-C (what was done is written).
pub const EXIT_INTERRUPTED: i32 = 130;

/// The cancel flag set by Ctrl-C (one handler per process; reset at each run).
pub(crate) static CANCEL: AtomicBool = AtomicBool::new(false);

/// The progress bar of a long job of `n` `items` on stderr (hidden when stderr is not a
/// terminal).
pub(crate) fn progress_bar(n: u64, items: &str) -> indicatif::ProgressBar {
    if !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let b = indicatif::ProgressBar::new(n);
    let template =
        format!("{{bar:40}} {{pos}}/{{len}} {items}, {{elapsed}} elapsed, ~{{eta}} left");
    b.set_style(indicatif::ProgressStyle::with_template(&template).expect("a valid template"));
    b
}

pub(crate) fn install_ctrlc() {
    static INSTALLED: std::sync::Once = std::sync::Once::new();
    INSTALLED.call_once(|| {
        // A second Ctrl-C while the points in flight finish ends the process at once.
        let _ = ctrlc::set_handler(|| {
            if CANCEL.swap(true, Ordering::SeqCst) {
                std::process::exit(EXIT_INTERRUPTED);
            }
        });
    });
}

fn options(a: &MapArgs) -> ReachOptions {
    let opt = ReachOptions {
        index_only: true,
        ..ReachOptions::default()
    };
    crate::reach_options(opt, a.tol, a.max_radius, a.max_boxes)
}

enum DataFormat {
    Csv,
    Npz,
}

fn data_format(path: &str) -> Result<DataFormat, Error> {
    let lower = path.to_ascii_lowercase();
    if lower.ends_with(".csv") {
        Ok(DataFormat::Csv)
    } else if lower.ends_with(".npz") {
        Ok(DataFormat::Npz)
    } else {
        Err(Error::argument(
            "--data",
            format!("expected a file name ending in .csv or .npz, found {path:?}"),
        ))
    }
}

/// Run `cablerank map`; returns the exit code (output and errors printed here).
pub fn map_cmd(a: &MapArgs) -> i32 {
    crate::finish(run(a))
}

/// Points per chunk of the streamed computation.
const CHUNK: usize = 2048;
/// Maps above this many points need `--yes`.
const LARGE_MAP: usize = 1_000_000;
/// Bytes kept per point for the NPZ arrays and the picture; for `--json`.
const BYTES_COLUMNS: usize = 96;
const BYTES_JSON: usize = 600;

/// Available memory in bytes (Linux `MemAvailable`), if known.
fn available_memory() -> Option<usize> {
    let t = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = t.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kb: usize = line.split_whitespace().nth(1)?.parse().ok()?;
    kb.checked_mul(1024)
}

fn gib(b: f64) -> String {
    format!("{:.1} GB", b / 1e9)
}

/// The summary's running totals (streamed: a fixed size whatever the grid).
struct Stats {
    counts: BTreeMap<&'static str, usize>,
    not_proven_best: usize,
    regions: BTreeMap<Vec<usize>, (usize, f64, f64)>,
    most_robust: Option<MapPoint>,
}

impl Stats {
    fn new() -> Stats {
        let mut counts = BTreeMap::new();
        for s in ["ok", "undecided", "no_valid_cc", "outside", "not_computed"] {
            counts.insert(s, 0);
        }
        Stats {
            counts,
            not_proven_best: 0,
            regions: BTreeMap::new(),
            most_robust: None,
        }
    }

    fn add(&mut self, p: &MapPoint) {
        *self
            .counts
            .get_mut(p.status.as_str())
            .expect("every status counted") += 1;
        if p.best.is_some() && !p.best_certified {
            self.not_proven_best += 1;
        }
        if let (Some(b), Some(e)) = (&p.best, &p.index) {
            let en = self
                .regions
                .entry(b.clone())
                .or_insert((0, f64::INFINITY, f64::NEG_INFINITY));
            en.0 += 1;
            en.1 = en.1.min(e.lo);
            en.2 = en.2.max(e.lo);
            let better = self
                .most_robust
                .as_ref()
                .map(|m| e.lo > m.index.unwrap().lo)
                .unwrap_or(true);
            if better {
                self.most_robust = Some(p.clone());
            }
        }
    }
}

/// The compact columns of the NPZ and the picture, in grid order.
#[derive(Default)]
struct Columns {
    valid_ccs: Vec<i64>,
    best: Vec<Option<[u8; 6]>>,
    index_lo: Vec<f64>,
    index_hi: Vec<f64>,
    best_certified: Vec<bool>,
    status: Vec<u8>,
}

impl Columns {
    fn add(&mut self, p: &MapPoint) {
        self.valid_ccs.push(p.valid_ccs as i64);
        self.best.push(p.best.as_ref().map(|b| {
            let mut c = [0u8; 6];
            for (k, v) in b.iter().enumerate().take(6) {
                c[k] = *v as u8;
            }
            c
        }));
        self.index_lo
            .push(p.index.map(|e| e.lo).unwrap_or(f64::NAN));
        self.index_hi.push(
            p.index
                .map(|e| e.hi.unwrap_or(f64::INFINITY))
                .unwrap_or(f64::NAN),
        );
        self.best_certified.push(p.best_certified);
        self.status.push(p.status.code());
    }

    /// Pad the points never computed (an interrupted run).
    fn pad(&mut self, n: usize) {
        while self.status.len() < n {
            self.valid_ccs.push(0);
            self.best.push(None);
            self.index_lo.push(f64::NAN);
            self.index_hi.push(f64::NAN);
            self.best_certified.push(false);
            self.status.push(PointStatus::NotComputed.code());
        }
    }
}

fn run(a: &MapArgs) -> Result<(String, i32), String> {
    let s = crate::cli_message;
    let grid = Grid::new(a.x, a.y, a.z).map_err(s)?;
    let opt = options(a);
    let rotation = crate::rotation_arg(a.rpy).map_err(s)?;
    // Check the output names (extension, directory) before the long computation.
    let format = a.data.as_deref().map(data_format).transpose().map_err(s)?;
    if let Some(d) = &a.data {
        crate::workspace::check_output(d, "--data", &[".csv", ".npz"]).map_err(s)?;
    }
    if let Some(o) = &a.out {
        crate::workspace::check_output(o, "--out", &[".png"]).map_err(s)?;
    }
    let robot = crate::import::load_robot(&a.file.robot).map_err(s)?;
    let robot = crate::with_limits(robot, &a.file.tension)?;

    // The size of the job, before the job.
    let n = grid.len();
    let columns = matches!(format, Some(DataFormat::Npz)) || a.out.is_some();
    let per_point = if columns { BYTES_COLUMNS } else { 0 } + if a.json { BYTES_JSON } else { 0 };
    let need = (n as f64) * per_point as f64;
    if let Some(avail) = available_memory() {
        if need > 0.8 * avail as f64 {
            return Err(format!(
                "--x/--y/--z: a map of {n} points needs about {} of memory for {}, more than the {} available: use a smaller grid, or --data FILE.csv alone (streamed to the file)",
                gib(need),
                [
                    (matches!(format, Some(DataFormat::Npz)), "--data .npz"),
                    (a.out.is_some(), "--out"),
                    (a.json, "--json"),
                ]
                .iter()
                .filter(|x| x.0)
                .map(|x| x.1)
                .collect::<Vec<_>>()
                .join(", "),
                gib(avail as f64)
            ));
        }
    }
    let threads = rayon::current_num_threads().max(1);
    if n > LARGE_MAP && !a.yes {
        // About 3 ms per point and core on the example robot without AVX-512 (2.9 ms measured, docs/performance/map-workspace.md).
        let hours = n as f64 * 0.003 / threads as f64 / 3600.0;
        return Err(format!(
            "--x/--y/--z: a map of {n} points would take roughly {hours:.1} hours on {threads} cores (about 3 ms per point and core); pass --yes to run it (Ctrl-C stops it and keeps what is done)"
        ));
    }

    CANCEL.store(false, Ordering::SeqCst);
    install_ctrlc();
    let bar = progress_bar(n as u64, "points");
    let mut csv = match (&a.data, &format) {
        (Some(path), Some(DataFormat::Csv)) => Some(std::io::BufWriter::new(
            std::fs::File::create(path)
                .map_err(|e| format!("--data {path}: cannot write the file: {e}"))?,
        )),
        _ => None,
    };
    let start = Instant::now();
    let progress = |k: usize| bar.inc(k as u64);
    let mut stats = Stats::new();
    let mut cols = Columns::default();
    let mut points: Vec<MapPoint> = Vec::new();
    let mut max_radius = opt.max_radius.unwrap_or_else(|| robot.default_max_radius());
    let mut done = 0;
    let mut first = true;
    let chunk = CHUNK * threads;
    while done < n {
        let end = (done + chunk).min(n);
        let r = map_range(
            &robot,
            &grid,
            &rotation,
            &opt,
            done..end,
            &progress,
            &CANCEL,
        )
        .map_err(s)?;
        max_radius = r.max_radius;
        let computed: Vec<&MapPoint> = r
            .points
            .iter()
            .filter(|p| p.status != PointStatus::NotComputed)
            .collect();
        if let (Some(w), Some(path)) = (csv.as_mut(), &a.data) {
            let rows: Vec<MapPoint> = computed.iter().map(|p| (*p).clone()).collect();
            let text = to_csv(&rows);
            let body = if first {
                text.as_str()
            } else {
                text.split_once('\n').map(|x| x.1).unwrap_or("")
            };
            w.write_all(body.as_bytes())
                .map_err(|e| format!("--data {path}: cannot write the file: {e}"))?;
        }
        first = false;
        for p in &r.points {
            if p.status == PointStatus::NotComputed {
                continue;
            }
            stats.add(p);
            if columns {
                cols.add(p);
            }
        }
        if a.json {
            points.extend(
                r.points
                    .iter()
                    .filter(|p| p.status != PointStatus::NotComputed)
                    .cloned(),
            );
        }
        if r.cancelled {
            break;
        }
        done = end;
    }
    bar.finish_and_clear();
    let seconds = start.elapsed().as_secs_f64();
    let computed: usize = stats.counts.values().sum();
    let cancelled = computed < n;
    *stats.counts.get_mut("not_computed").expect("counted") = n - computed;

    let mut notes = String::new();
    if let (Some(w), Some(path)) = (csv.as_mut(), &a.data) {
        w.flush()
            .map_err(|e| format!("--data {path}: cannot write the file: {e}"))?;
        writeln!(
            notes,
            "wrote {path}{}",
            if cancelled {
                format!(" ({computed} computed points)")
            } else {
                String::new()
            }
        )
        .unwrap();
    }
    if columns {
        cols.pad(n);
    }
    if let (Some(path), Some(DataFormat::Npz)) = (&a.data, &format) {
        let bytes = npz(&robot, &grid, &cols).map_err(|e| format!("--data {path}: {e}"))?;
        std::fs::write(path, bytes)
            .map_err(|e| format!("--data {path}: cannot write the file: {e}"))?;
        writeln!(notes, "wrote {path}").unwrap();
    }
    if let Some(path) = &a.out {
        let png =
            png_map(&robot, &grid, &rotation, &cols).map_err(|e| format!("--out {path}: {e}"))?;
        std::fs::write(path, png)
            .map_err(|e| format!("--out {path}: cannot write the file: {e}"))?;
        writeln!(notes, "wrote {path}").unwrap();
    }
    let code = if cancelled {
        eprintln!("cablerank: interrupted: {} of {n} points not computed (marked not_computed in the output)", n - computed);
        EXIT_INTERRUPTED
    } else {
        crate::EXIT_SUCCESS
    };
    let text = if a.json {
        let result = MapResult {
            grid,
            rotation,
            tol: opt.tol,
            max_radius,
            points,
            start: 0,
            cancelled,
        };
        let mut t = serde_json::to_string_pretty(&map_json(&robot, &result, seconds, n))
            .expect("a Value serialises");
        t.push('\n');
        t
    } else {
        let mut t = summary(&robot, &grid, &rotation, &stats, n, seconds);
        t.push_str(&notes);
        t
    };
    Ok((text, code))
}

fn axis_text(a: (f64, f64, usize)) -> String {
    if a.2 == 1 {
        format!("{}", a.0)
    } else {
        format!("{}:{}:{}", a.0, a.1, a.2)
    }
}

/// The summary printed without `--json`.
fn summary(
    robot: &Robot,
    g: &Grid,
    rotation: &cablerank::Rotation,
    st: &Stats,
    n: usize,
    seconds: f64,
) -> String {
    let mut t = String::new();
    let rpy = rotation.rpy_deg();
    let c = &st.counts;
    let computed = n - c["not_computed"];
    let done = if computed == n {
        format!("{n} points in {seconds:.1} s")
    } else {
        format!("{computed} of {n} points computed in {seconds:.1} s (interrupted)")
    };
    writeln!(
        t,
        "{}, grid x {} y {} z {}, rpy {},{},{} deg: {done}",
        crate::text::robot_title(robot),
        axis_text(g.x),
        axis_text(g.y),
        axis_text(g.z),
        rpy[0],
        rpy[1],
        rpy[2],
    )
    .unwrap();
    writeln!(
        t,
        "status: {} ok, {} undecided, {} no valid CC, {} outside{}",
        c["ok"],
        c["undecided"],
        c["no_valid_cc"],
        c["outside"],
        if c["not_computed"] > 0 {
            format!(", {} not computed (interrupted)", c["not_computed"])
        } else {
            String::new()
        }
    )
    .unwrap();
    if st.not_proven_best > 0 {
        writeln!(
            t,
            "best CC not proven best (overlapping enclosures or undecided CCs) at {} points",
            st.not_proven_best
        )
        .unwrap();
    }
    if !st.regions.is_empty() {
        let mut rows: Vec<_> = st.regions.iter().collect();
        rows.sort_by(|a, b| b.1 .0.cmp(&a.1 .0).then(a.0.cmp(b.0)));
        writeln!(t, "best CC (by the certified index, lower bounds in m):").unwrap();
        let w = rows
            .iter()
            .map(|(c, _)| crate::text::cables(c).len())
            .max()
            .unwrap_or(2)
            .max(2);
        writeln!(
            t,
            "  {:<w$}  {:>6}  {:>10}  {:>10}",
            "CC", "points", "index min", "index max"
        )
        .unwrap();
        for (cc, (n, lo, hi)) in rows {
            writeln!(
                t,
                "  {:<w$}  {:>6}  {:>10}  {:>10}",
                crate::text::cables(cc),
                n,
                sig(*lo, 6),
                sig(*hi, 6)
            )
            .unwrap();
        }
    }
    if let Some(p) = &st.most_robust {
        let e = p.index.unwrap();
        let hi =
            e.hi.map(|h| shared_digits(e.lo, h, 10))
                .unwrap_or_else(|| ">= R_max".into());
        writeln!(
            t,
            "most robust point: ({}, {}, {}), CC {}, index {hi} m",
            p.position[0],
            p.position[1],
            p.position[2],
            crate::text::cables(p.best.as_ref().unwrap())
        )
        .unwrap();
    }
    t
}

fn point_json(p: &MapPoint) -> Value {
    json!({
        "position": p.position,
        "status": p.status.as_str(),
        "valid_ccs": p.valid_ccs,
        "undecided_ccs": p.undecided_ccs,
        "best_cc": p.best,
        "index": p.index.map(|e| json!({"lo": e.lo, "hi": e.hi})),
        "best_certified": p.best_certified,
        "reason": p.reason,
    })
}

/// The `--json` document: the points computed (all of them unless interrupted; then
/// `cancelled` is true and `counts.not_computed` says how many are missing); `total` is the
/// number of grid points.
pub fn map_json(robot: &Robot, r: &MapResult, seconds: f64, total: usize) -> Value {
    let g = &r.grid;
    let axis = |a: (f64, f64, usize)| json!({"lo": a.0, "hi": a.1, "n": a.2});
    let mut counts = BTreeMap::new();
    for s in ["ok", "undecided", "no_valid_cc", "outside", "not_computed"] {
        counts.insert(s, 0usize);
    }
    for p in &r.points {
        *counts
            .get_mut(p.status.as_str())
            .expect("every status counted") += 1;
    }
    let computed: usize = r.points.len() - counts["not_computed"];
    *counts.get_mut("not_computed").expect("counted") = total - computed;
    json!({
        "robot": crate::json::robot_json(robot),
        "grid": {"x": axis(g.x), "y": axis(g.y), "z": axis(g.z), "order": "x fastest, then y, then z"},
        "rpy_deg": r.rotation.rpy_deg(),
        "tol": r.tol,
        "max_radius": r.max_radius,
        "cancelled": r.cancelled,
        "total": total,
        "computed": computed,
        "seconds": seconds,
        "counts": counts,
        "points": r.points.iter().map(point_json).collect::<Vec<_>>(),
    })
}

/// The map as NPZ (see `--data` in the help).
fn npz(robot: &Robot, grid: &Grid, c: &Columns) -> Result<Vec<u8>, String> {
    let shape = grid.shape().to_vec();
    let [xs, ys, zs] = grid.values();
    let ccs = combinations(robot.num_cables(), 6);
    let cc_number = |b: &Option<[u8; 6]>| -> i64 {
        b.and_then(|b| {
            ccs.iter()
                .position(|c| c.iter().map(|i| i + 1).eq(b.iter().map(|&v| v as usize)))
        })
        .map(|k| k as i64)
        .unwrap_or(-1)
    };
    let mut shape6 = shape.clone();
    shape6.push(6);
    let mut z = crate::npz::Npz::new();
    z.add_f64("x", &[xs.len()], &xs)?;
    z.add_f64("y", &[ys.len()], &ys)?;
    z.add_f64("z", &[zs.len()], &zs)?;
    z.add_i64("valid_ccs", &shape, &c.valid_ccs)?;
    z.add_i64(
        "best_cc",
        &shape,
        &c.best.iter().map(cc_number).collect::<Vec<_>>(),
    )?;
    z.add_i64(
        "best_cables",
        &shape6,
        &c.best
            .iter()
            .flat_map(|b| b.unwrap_or([0; 6]).map(|v| v as i64))
            .collect::<Vec<_>>(),
    )?;
    z.add_f64("index_lo", &shape, &c.index_lo)?;
    z.add_f64("index_hi", &shape, &c.index_hi)?;
    z.add_bool("best_certified", &shape, &c.best_certified)?;
    z.add_u8("status", &shape, &c.status)?;
    z.finish()
}

/// The first z slice as a labelled picture: cells coloured by the best index's lower
/// bound, black lines between cells of different best CCs, axes, legend and colour bar.
fn png_map(
    robot: &Robot,
    grid: &Grid,
    rotation: &cablerank::Rotation,
    c: &Columns,
) -> Result<Vec<u8>, String> {
    use crate::figure::{render_png, viridis, ColourBar, Figure, Panel};
    let (nx, ny) = (grid.x.2, grid.y.2);
    let [xs, ys, _] = grid.values();
    let top = c.index_lo[..nx * ny]
        .iter()
        .filter(|v| v.is_finite())
        .fold(0.0, |a: f64, b| a.max(*b));
    const OUTSIDE: [u8; 3] = [255, 255, 255];
    const NONE: [u8; 3] = [160, 160, 160];
    const UNDECIDED: [u8; 3] = [220, 40, 40];
    const NOT_COMPUTED: [u8; 3] = [0, 0, 0];
    // Cell of grid point i along an axis: halfway to the neighbours.
    let half = |v: &[f64], lo: f64, hi: f64| -> (f64, f64) {
        if v.len() == 1 {
            (lo - 0.5, hi + 0.5)
        } else {
            let h = 0.5 * (v[1] - v[0]);
            (v[0] - h, v[v.len() - 1] + h)
        }
    };
    let (x0, x1) = half(&xs, grid.x.0, grid.x.1);
    let (y0, y1) = half(&ys, grid.y.0, grid.y.1);
    let cell = |x: f64, y: f64| -> (usize, usize) {
        let ix = (((x - x0) / (x1 - x0) * nx as f64).floor().max(0.0) as usize).min(nx - 1);
        let iy = (((y - y0) / (y1 - y0) * ny as f64).floor().max(0.0) as usize).min(ny - 1);
        (ix, iy)
    };
    let colour = move |x: f64, y: f64| -> Option<[u8; 3]> {
        let (ix, iy) = cell(x, y);
        let k = iy * nx + ix;
        // A black line where the best CC differs from the right or the upper neighbour.
        let edge = |jx: usize, jy: usize| c.best[jy * nx + jx] != c.best[k];
        let fx = (x - x0) / (x1 - x0) * nx as f64 - ix as f64;
        let fy = (y - y0) / (y1 - y0) * ny as f64 - iy as f64;
        let w = 0.08;
        if (fx > 1.0 - w && ix + 1 < nx && edge(ix + 1, iy))
            || (fy > 1.0 - w && iy + 1 < ny && edge(ix, iy + 1))
        {
            return Some([0, 0, 0]);
        }
        Some(match c.status[k] {
            3 => OUTSIDE,
            2 => NONE,
            4 => NOT_COMPUTED,
            1 => UNDECIDED,
            _ => viridis(if top > 0.0 { c.index_lo[k] / top } else { 0.0 }),
        })
    };
    let rpy = rotation.rpy_deg();
    let fig = Figure {
        title: format!(
            "{}: robustness map at z = {} m (rpy {},{},{} deg), {} x {} points",
            robot.name(),
            crate::figure::num(grid.z.0),
            rpy[0],
            rpy[1],
            rpy[2],
            nx,
            ny
        ),
        extent: [x0, x1, y0, y1],
        x_label: "x (m)".into(),
        y_label: "y (m)".into(),
        panels: vec![Panel {
            title: "certified lower bound of the best CC's index; lines: best CC changes".into(),
            colour: Box::new(colour),
            legend: vec![
                (NONE, "no valid CC".into()),
                (OUTSIDE, "outside (pose rejected)".into()),
                (UNDECIDED, "undecided".into()),
                (NOT_COMPUTED, "not computed (interrupted)".into()),
            ],
            bar: Some(ColourBar {
                label: "best index >= (m)".into(),
                lo: 0.0,
                hi: top,
                ramp: viridis,
            }),
        }],
    };
    render_png(&fig, 600)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_pad_marks_the_rest_not_computed() {
        let mut c = Columns::default();
        c.pad(3);
        assert_eq!(c.status, vec![PointStatus::NotComputed.code(); 3]);
        assert!(c.index_lo.iter().all(|v| v.is_nan()));
    }
}
