//! `cablerank workspace`: the certified workspace of each CC over a rectangle at height z
//! or a box ([`cablerank::criteria::workspace()`]). This file reads the options
//! ([`WorkspaceArgs`]), shows a progress bar on a terminal, turns Ctrl-C into the core's
//! cancel flag, and writes the answer: a summary (or `--json`), the cells (`--data` .npz,
//! .csv or .geojson) and a picture (`--out` .png). Layout only: every number comes from the
//! core.

pub use crate::args::WorkspaceArgs;

use crate::figure::{category, render_png, viridis, ColourBar, Figure, Panel};
use cablerank::criteria::workspace::{
    workspace, CellStatus, Region, WorkspaceOptions, WorkspaceResult, DEFAULT_MAX_CELLS,
    DEFAULT_RESOLUTION,
};
use cablerank::{Error, Robot};
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::sync::atomic::Ordering;
use std::time::Instant;

/// Check an output path before any computation: its extension among `exts` and its
/// directory existing. Errors name the flag.
pub(crate) fn check_output(path: &str, flag: &str, exts: &[&str]) -> Result<(), Error> {
    let lower = path.to_ascii_lowercase();
    if !exts.iter().any(|e| lower.ends_with(e)) {
        return Err(Error::argument(
            flag,
            format!(
                "expected a file name ending in {}, found {path:?}",
                exts.join(" or ")
            ),
        ));
    }
    let p = std::path::Path::new(path);
    let dir = match p.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => std::path::Path::new("."),
    };
    if !dir.is_dir() {
        return Err(Error::argument(
            flag,
            format!("the directory {} of {path:?} does not exist", dir.display()),
        ));
    }
    if p.is_dir() {
        return Err(Error::argument(
            flag,
            format!("{path:?} is a directory, expected a file name"),
        ));
    }
    Ok(())
}

/// Run `cablerank workspace`; returns the exit code.
pub fn workspace_cmd(a: &WorkspaceArgs) -> i32 {
    crate::finish(run(a))
}

fn run(a: &WorkspaceArgs) -> Result<(String, i32), String> {
    let s = crate::cli_message;
    let opts = WorkspaceOptions {
        resolution: a.resolution.unwrap_or(DEFAULT_RESOLUTION),
        max_cell: a.max_cell,
        max_cells: a.max_cells.unwrap_or(DEFAULT_MAX_CELLS),
        max_radius: a.max_radius,
        tilt: a.tilt,
    };
    let rotation = crate::rotation_arg(a.rpy).map_err(s)?;
    let ccs = a.cc.clone();
    if let Some(d) = &a.data {
        check_output(d, "--data", &[".npz", ".csv", ".geojson"]).map_err(s)?;
    }
    if let Some(o) = &a.out {
        check_output(o, "--out", &[".png"]).map_err(s)?;
    }
    let robot = crate::import::load_robot(&a.robot).map_err(s)?;
    let robot = crate::with_limits(robot, &a.tension)?;
    let (alo, ahi) = robot.anchor_bounds();
    let x = a.x.unwrap_or((alo[0], ahi[0]));
    let y = a.y.unwrap_or((alo[1], ahi[1]));
    let z = match (a.z, a.zrange) {
        (Some(v), _) => (v, v),
        (None, Some(r)) => r,
        (None, None) => return Err(s(Error::argument("--z", "give --z Z or --zrange LO:HI"))),
    };
    let region = Region::new([x.0, y.0, z.0], [x.1, y.1, z.1]).map_err(crate::cli_message)?;
    let ccs_opt = if ccs.is_empty() {
        None
    } else {
        Some(ccs.as_slice())
    };
    // Checks before the work (the CCs' cables, the options).
    cablerank::criteria::workspace::workspace_ccs(&robot, ccs_opt).map_err(crate::cli_message)?;
    opts.check().map_err(crate::cli_message)?;

    crate::map::CANCEL.store(false, Ordering::SeqCst);
    crate::map::install_ctrlc();
    let nblocks = cablerank::criteria::workspace_blocks(&region).len();
    let bar = crate::map::progress_bar(nblocks as u64, "blocks");
    let start = Instant::now();
    let progress = |n: usize| bar.inc(n as u64);
    let result = workspace(
        &robot,
        &region,
        &rotation,
        ccs_opt,
        &opts,
        &progress,
        &crate::map::CANCEL,
    );
    bar.finish_and_clear();
    let r = result.map_err(s)?;
    let seconds = start.elapsed().as_secs_f64();

    let mut notes = String::new();
    if let Some(path) = &a.data {
        let lower = path.to_ascii_lowercase();
        let bytes = if lower.ends_with(".csv") {
            to_csv(&r).into_bytes()
        } else if lower.ends_with(".geojson") {
            serde_json::to_vec(&geojson(&r)).expect("a Value serialises")
        } else {
            npz(&r).map_err(|e| format!("--data {path}: {e}"))?
        };
        std::fs::write(path, bytes)
            .map_err(|e| format!("--data {path}: cannot write the file: {e}"))?;
        writeln!(notes, "wrote {path}").unwrap();
    }
    if let Some(path) = &a.out {
        let png = picture(&robot, &r).map_err(|e| format!("--out {path}: {e}"))?;
        std::fs::write(path, png)
            .map_err(|e| format!("--out {path}: cannot write the file: {e}"))?;
        writeln!(notes, "wrote {path}").unwrap();
    }
    let code = if let Some(why) = &r.incomplete {
        eprintln!("cablerank: incomplete: {why}; the enclosures stay valid (not computed counts in the upper bound)");
        if r.cancelled {
            crate::map::EXIT_INTERRUPTED
        } else {
            crate::EXIT_SUCCESS
        }
    } else {
        crate::EXIT_SUCCESS
    };
    let text = if a.json {
        let mut t = serde_json::to_string_pretty(&workspace_json(&robot, &r, seconds))
            .expect("a Value serialises");
        t.push('\n');
        t
    } else {
        let mut t = summary(&robot, &r, seconds);
        t.push_str(&notes);
        t
    };
    Ok((text, code))
}

fn unit(r: &WorkspaceResult) -> (&'static str, &'static str) {
    if r.region.dims() == 2 {
        ("area", "m2")
    } else {
        ("volume", "m3")
    }
}

/// Per best CC: cells and their total measure, largest first.
fn best_regions(r: &WorkspaceResult) -> Vec<(usize, usize, f64)> {
    let mut acc = vec![(0usize, 0.0f64); r.ccs.len()];
    for (k, b) in r.best.iter().enumerate() {
        if let Some(j) = b {
            acc[*j].0 += 1;
            let c = &r.cells[k];
            acc[*j].1 += (0..3)
                .filter(|&d| c.hi[d] > c.lo[d])
                .map(|d| c.hi[d] - c.lo[d])
                .product::<f64>();
        }
    }
    let mut v: Vec<(usize, usize, f64)> = acc
        .into_iter()
        .enumerate()
        .filter(|(_, a)| a.0 > 0)
        .map(|(j, a)| (j, a.0, a.1))
        .collect();
    v.sort_by(|a, b| b.2.total_cmp(&a.2));
    v
}

fn summary(robot: &Robot, r: &WorkspaceResult, seconds: f64) -> String {
    let (what, u) = unit(r);
    let g = &r.region;
    let mut t = String::new();
    let z = if g.dims() == 2 {
        format!("z {}", g.lo[2])
    } else {
        format!("z {}:{}", g.lo[2], g.hi[2])
    };
    writeln!(
        t,
        "{}, region x {}:{} y {}:{} {z} ({what} {:.6} {u}), resolution {} m: {} cells in {:.1} s{}",
        crate::text::robot_title(robot),
        g.lo[0],
        g.hi[0],
        g.lo[1],
        g.hi[1],
        r.region_measure,
        r.resolution,
        r.cells.len(),
        seconds,
        if r.complete() { "" } else { " (INCOMPLETE)" }
    )
    .unwrap();
    if !robot.unlimited() {
        t.push_str(&crate::text::tension_limits_line(robot));
    }
    if let Some(why) = &r.incomplete {
        writeln!(t, "incomplete: {why}").unwrap();
    }
    writeln!(
        t,
        "certified {what} where each CC is valid ({u}): inside <= {what} <= inside + boundary{}",
        if r.complete() { "" } else { " + not computed" }
    )
    .unwrap();
    writeln!(
        t,
        "  {:<12}  {:>12}  {:>12}  {:>12}  {:>9}",
        "CC", "inside", "boundary", "upper", "boundary%"
    )
    .unwrap();
    let mut order: Vec<usize> = (0..r.ccs.len()).collect();
    order.sort_by(|&a, &b| r.measures[b].inside.total_cmp(&r.measures[a].inside));
    let mut nowhere = 0;
    for j in order {
        let m = r.measures[j];
        if m.upper == 0.0 {
            nowhere += 1;
            continue;
        }
        writeln!(
            t,
            "  {:<12}  {:>12.6}  {:>12.6}  {:>12.6}  {:>8.3}%",
            crate::text::cables(&r.ccs[j]),
            m.inside,
            m.boundary,
            m.upper,
            100.0 * m.boundary / r.region_measure
        )
        .unwrap();
    }
    if nowhere > 0 {
        writeln!(t, "valid nowhere in the region (proven): {nowhere} CC(s)").unwrap();
    }
    let best = best_regions(r);
    if !best.is_empty() {
        writeln!(
            t,
            "best CC per cell (largest certified lower bound of the index over the cell):"
        )
        .unwrap();
        for (j, n, a) in best {
            writeln!(
                t,
                "  {:<12}  {n:>8} cells  {a:>12.6} {u}",
                crate::text::cables(&r.ccs[j])
            )
            .unwrap();
        }
    }
    t
}

/// The `--json` document (also the dictionary of Python's `cablerank.workspace`).
pub fn workspace_json(robot: &Robot, r: &WorkspaceResult, seconds: f64) -> Value {
    let (what, _) = unit(r);
    let g = &r.region;
    let confs: Vec<Value> = r
        .ccs
        .iter()
        .zip(&r.measures)
        .map(|(c, m)| {
            json!({
                "cables": c,
                what: {
                    "inside": m.inside,
                    "boundary": m.boundary,
                    "not_computed": m.not_computed,
                    "upper": m.upper,
                    "outside": m.outside,
                },
                "boundary_share": m.boundary / r.region_measure,
            })
        })
        .collect();
    let best: Vec<Value> = best_regions(r)
        .into_iter()
        .map(|(j, n, a)| json!({"cables": r.ccs[j], "cells": n, what: a}))
        .collect();
    json!({
        "robot": crate::json::robot_json(robot),
        "region": {"x": [g.lo[0], g.hi[0]], "y": [g.lo[1], g.hi[1]], "z": [g.lo[2], g.hi[2]], "dims": g.dims(), what: r.region_measure},
        "rpy_deg": r.rotation.rpy_deg(),
        "resolution": r.resolution,
        "max_cell": r.max_cell,
        "max_radius": r.max_radius,
        "tilt": r.tilt,
        "complete": r.complete(),
        "cancelled": r.cancelled,
        "incomplete": r.incomplete,
        "cells": r.cells.len(),
        "examined": r.examined,
        "seconds": seconds,
        "configurations": confs,
        "best": best,
    })
}

fn cc_list(r: &WorkspaceResult, k: usize, s: CellStatus) -> Vec<&Vec<usize>> {
    (0..r.ccs.len())
        .filter(|&j| r.cell_status(k, j) == s)
        .map(|j| &r.ccs[j])
        .collect()
}

fn to_csv(r: &WorkspaceResult) -> String {
    let mut s = String::from("x_lo,x_hi,y_lo,y_hi,z_lo,z_hi,inside,boundary,best_cc,index_lo\n");
    let join = |v: Vec<&Vec<usize>>| {
        v.iter()
            .map(|c| {
                c.iter()
                    .map(|i| i.to_string())
                    .collect::<Vec<_>>()
                    .join("-")
            })
            .collect::<Vec<_>>()
            .join(" ")
    };
    for (k, c) in r.cells.iter().enumerate() {
        let best = r.best[k].map(|j| join(vec![&r.ccs[j]])).unwrap_or_default();
        let idx = if r.index_lo[k].is_nan() {
            String::new()
        } else {
            format!("{:?}", r.index_lo[k])
        };
        writeln!(
            s,
            "{:?},{:?},{:?},{:?},{:?},{:?},{},{},{best},{idx}",
            c.lo[0],
            c.hi[0],
            c.lo[1],
            c.hi[1],
            c.lo[2],
            c.hi[2],
            join(cc_list(r, k, CellStatus::Inside)),
            join(
                cc_list(r, k, CellStatus::Boundary)
                    .into_iter()
                    .chain(cc_list(r, k, CellStatus::NotComputed))
                    .collect()
            ),
        )
        .unwrap();
    }
    s
}

fn geojson(r: &WorkspaceResult) -> Value {
    let feats: Vec<Value> = r
        .cells
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let ring = [
                [c.lo[0], c.lo[1]],
                [c.hi[0], c.lo[1]],
                [c.hi[0], c.hi[1]],
                [c.lo[0], c.hi[1]],
                [c.lo[0], c.lo[1]],
            ];
            json!({
                "type": "Feature",
                "geometry": {"type": "Polygon", "coordinates": [ring]},
                "properties": {
                    "z_lo": c.lo[2], "z_hi": c.hi[2],
                    "inside": cc_list(r, k, CellStatus::Inside),
                    "boundary": cc_list(r, k, CellStatus::Boundary),
                    "not_computed": cc_list(r, k, CellStatus::NotComputed),
                    "best_cc": r.best[k].map(|j| &r.ccs[j]),
                    "index_lo": if r.index_lo[k].is_nan() { Value::Null } else { json!(r.index_lo[k]) },
                }
            })
        })
        .collect();
    json!({"type": "FeatureCollection", "features": feats})
}

/// The cells as NPZ (see `--data` in the help).
fn npz(r: &WorkspaceResult) -> Result<Vec<u8>, String> {
    let n = r.cells.len();
    let k = r.ccs.len();
    let lo: Vec<f64> = r.cells.iter().flat_map(|c| c.lo).collect();
    let hi: Vec<f64> = r.cells.iter().flat_map(|c| c.hi).collect();
    let st: Vec<u8> = r.status.iter().map(|s| s.code()).collect();
    let ccs: Vec<i64> = r.ccs.iter().flatten().map(|&c| c as i64).collect();
    let best: Vec<i64> = r
        .best
        .iter()
        .map(|b| b.map(|j| j as i64).unwrap_or(-1))
        .collect();
    let mut z = crate::npz::Npz::new();
    z.add_f64("lo", &[n, 3], &lo)?;
    z.add_f64("hi", &[n, 3], &hi)?;
    z.add_u8("status", &[n, k], &st)?;
    z.add_i64("ccs", &[k, 6], &ccs)?;
    z.add_i64("best", &[n], &best)?;
    z.add_f64("index_lo", &[n], &r.index_lo)?;
    z.finish()
}

/// The picture: for a slice one row of two panels (the best CC per cell; its index lower
/// bound), for a box the same at up to three heights.
fn picture(robot: &Robot, r: &WorkspaceResult) -> Result<Vec<u8>, String> {
    let g = r.region;
    let heights: Vec<f64> = if g.dims() == 2 {
        vec![g.lo[2]]
    } else {
        (0..3)
            .map(|i| g.lo[2] + (g.hi[2] - g.lo[2]) * (i as f64 + 0.5) / 3.0)
            .collect()
    };
    let best = best_regions(r);
    // Legend colours: the best CCs by area; the 12th and beyond share one colour.
    let mut colour_of = vec![[120u8, 120, 120]; r.ccs.len()];
    for (rank, (j, _, _)) in best.iter().enumerate() {
        colour_of[*j] = category(rank.min(11));
    }
    let colour_of = &colour_of;
    let top = r
        .index_lo
        .iter()
        .filter(|v| v.is_finite())
        .fold(0.0f64, |a, b| a.max(*b));
    const BOUNDARY: [u8; 3] = [230, 40, 40];
    const NONE: [u8; 3] = [200, 200, 200];
    const NOT_COMPUTED: [u8; 3] = [0, 0, 0];
    let mut pngs = Vec::new();
    let single = r.ccs.len() == 1;
    for z in heights {
        // Cells of this height, bucketed for the pixel lookups.
        let cells: Vec<usize> = (0..r.cells.len())
            .filter(|&k| r.cells[k].lo[2] <= z && z <= r.cells[k].hi[2])
            .collect();
        let grid = Buckets::new(r, &cells, 256);
        let kind = move |k: usize| -> [u8; 3] {
            if let Some(j) = r.best[k] {
                return colour_of[j];
            }
            let row = &r.status[k * r.ccs.len()..(k + 1) * r.ccs.len()];
            if row.contains(&CellStatus::NotComputed) {
                NOT_COMPUTED
            } else if row.contains(&CellStatus::Boundary) {
                BOUNDARY
            } else {
                NONE
            }
        };
        let grid2 = Buckets::new(r, &cells, 256);
        let mut legend: Vec<([u8; 3], String)> = best
            .iter()
            .take(11)
            .enumerate()
            .map(|(i, (j, _, _))| {
                (
                    category(i),
                    format!("CC {}", crate::text::cables(&r.ccs[*j])),
                )
            })
            .collect();
        if best.len() > 11 {
            legend.push((category(11), format!("{} other CCs", best.len() - 11)));
        }
        if single {
            legend = vec![(
                [31, 119, 180],
                format!("CC {}: inside (proven)", crate::text::cables(&r.ccs[0])),
            )];
        }
        legend.push((BOUNDARY, "boundary: no CC proven valid".into()));
        legend.push((NONE, "no CC valid (proven)".into()));
        if r.status.contains(&CellStatus::NotComputed) {
            legend.push((NOT_COMPUTED, "not computed (interrupted)".into()));
        }
        let first = Panel {
            title: if single {
                "where the CC is valid".into()
            } else {
                "best CC per cell (largest certified index bound)".into()
            },
            colour: Box::new(move |x, y| grid.find(r, x, y).map(kind)),
            legend,
            bar: None,
        };
        let second = Panel {
            title: "certified lower bound of the best CC's index (m)".into(),
            colour: Box::new(move |x, y| {
                grid2.find(r, x, y).map(|k| {
                    let v = r.index_lo[k];
                    if v.is_finite() {
                        viridis(if top > 0.0 { v / top } else { 0.0 })
                    } else {
                        kind(k)
                    }
                })
            }),
            legend: vec![],
            bar: Some(ColourBar {
                label: "index >= (m)".into(),
                lo: 0.0,
                hi: top,
                ramp: viridis,
            }),
        };
        let rpy = r.rotation.rpy_deg();
        let fig = Figure {
            title: format!(
                "{}: certified workspace at z = {} m (rpy {},{},{} deg), resolution {} m{}",
                robot.name(),
                crate::figure::num(z),
                rpy[0],
                rpy[1],
                rpy[2],
                r.resolution,
                if r.complete() { "" } else { " - INCOMPLETE" }
            ),
            extent: [g.lo[0], g.hi[0], g.lo[1], g.hi[1]],
            x_label: "x (m)".into(),
            y_label: "y (m)".into(),
            panels: vec![first, second],
        };
        pngs.push(render_png(&fig, 560)?);
    }
    if pngs.len() == 1 {
        return Ok(pngs.pop().unwrap());
    }
    stack_pngs(&pngs)
}

/// Stack PNG images vertically (the slices of a box).
fn stack_pngs(pngs: &[Vec<u8>]) -> Result<Vec<u8>, String> {
    use resvg::tiny_skia::{Pixmap, PixmapPaint, Transform};
    let imgs: Vec<Pixmap> = pngs
        .iter()
        .map(|p| Pixmap::decode_png(p).map_err(|e| e.to_string()))
        .collect::<Result<_, _>>()?;
    let w = imgs.iter().map(|i| i.width()).max().unwrap_or(1);
    let h: u32 = imgs.iter().map(|i| i.height()).sum();
    let mut out = Pixmap::new(w, h).ok_or("cannot make the image")?;
    let mut y = 0;
    for i in &imgs {
        out.draw_pixmap(
            0,
            y as i32,
            i.as_ref(),
            &PixmapPaint::default(),
            Transform::identity(),
            None,
        );
        y += i.height();
    }
    out.encode_png().map_err(|e| e.to_string())
}

/// Cells bucketed on a uniform grid of the region's rectangle, to find the cell at a point.
struct Buckets {
    x0: f64,
    y0: f64,
    sx: f64,
    sy: f64,
    n: usize,
    b: Vec<Vec<usize>>,
}

impl Buckets {
    fn new(r: &WorkspaceResult, cells: &[usize], n: usize) -> Buckets {
        let g = r.region;
        let (sx, sy) = (
            (g.hi[0] - g.lo[0]) / n as f64,
            (g.hi[1] - g.lo[1]) / n as f64,
        );
        let mut b = vec![vec![]; n * n];
        let idx = |v: f64, o: f64, s: f64| (((v - o) / s).floor().max(0.0) as usize).min(n - 1);
        for &k in cells {
            let c = &r.cells[k];
            for iy in idx(c.lo[1], g.lo[1], sy)..=idx(c.hi[1], g.lo[1], sy) {
                for ix in idx(c.lo[0], g.lo[0], sx)..=idx(c.hi[0], g.lo[0], sx) {
                    b[iy * n + ix].push(k);
                }
            }
        }
        Buckets {
            x0: g.lo[0],
            y0: g.lo[1],
            sx,
            sy,
            n,
            b,
        }
    }

    fn find(&self, r: &WorkspaceResult, x: f64, y: f64) -> Option<usize> {
        let ix = (((x - self.x0) / self.sx).floor().max(0.0) as usize).min(self.n - 1);
        let iy = (((y - self.y0) / self.sy).floor().max(0.0) as usize).min(self.n - 1);
        self.b[iy * self.n + ix].iter().copied().find(|&k| {
            let c = &r.cells[k];
            c.lo[0] <= x && x <= c.hi[0] && c.lo[1] <= y && y <= c.hi[1]
        })
    }
}
