//! `cablerank map`: the robustness map, criterion 1 over a grid of positions at constant
//! orientation ([`cablerank::criteria::map`]). This file parses the options, shows a
//! progress bar on a terminal, turns Ctrl-C into the core's cancel flag, and writes the
//! answer: a summary (or `--json`), the data (`--data` CSV or NPZ) and a picture (`--out`
//! PNG). The NPZ and PNG encoders are small and local (stored zip entries, stored deflate
//! blocks): layout, no mathematics.

use crate::text::{shared_digits, sig};
use cablerank::criteria::map::{map, parse_axis, to_csv, Grid, MapPoint, MapResult, PointStatus};
use cablerank::criteria::ReachOptions;
use cablerank::statics::combinations;
use cablerank::{Error, Robot};
use clap::Args;
use serde_json::{json, Value};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// Exit code of a run interrupted with Ctrl-C (what was done is written).
pub const EXIT_INTERRUPTED: i32 = 130;

/// Options of `cablerank map`.
#[derive(Debug, Args)]
pub struct MapArgs {
    /// Robot file (TOML, or a WireX .wcrfx / CASPR .xml file, imported)
    #[arg(
        value_name = "ROBOT",
        long_help = "The robot file (TOML), e.g. examples/merlet2015-8cable.toml; a WireX `.wcrfx` or CASPR `.xml` file is imported on the fly."
    )]
    pub robot: String,

    /// x values: lo:hi:n (m), or one value
    #[arg(
        long,
        value_name = "LO:HI:N",
        allow_hyphen_values = true,
        long_help = "The x values of the grid: `lo:hi:n`, n equally spaced values from lo to hi in metres (both included), e.g. `-6:6:121`; or one value, e.g. `0`."
    )]
    pub x: String,

    /// y values: lo:hi:n (m), or one value
    #[arg(
        long,
        value_name = "LO:HI:N",
        allow_hyphen_values = true,
        long_help = "The y values of the grid, as --x, e.g. `-4:4:81`."
    )]
    pub y: String,

    /// z values: one value (a horizontal slice) or lo:hi:n (a 3D box), m
    #[arg(
        long,
        value_name = "Z|LO:HI:N",
        allow_hyphen_values = true,
        long_help = "The z values of the grid, as --x: one value for a horizontal slice (`--z 2`), or `lo:hi:n` for a 3D box."
    )]
    pub z: String,

    /// Orientation: roll,pitch,yaw in degrees, held constant (default 0,0,0)
    #[arg(
        long,
        value_name = "R,P,Y",
        allow_hyphen_values = true,
        long_help = "Orientation of the platform at every grid point: roll, pitch and yaw in degrees, with R = Rz(yaw) Ry(pitch) Rx(roll). Default: 0,0,0."
    )]
    pub rpy: Option<String>,

    /// Width of every index enclosure, in metres (default 1e-9)
    #[arg(
        long,
        value_name = "T",
        allow_hyphen_values = true,
        long_help = "Absolute width, in metres, that the index enclosure of a CC must reach to be certified (as `cablerank rank --tol`). Default: 1e-9."
    )]
    pub tol: Option<String>,

    /// Search radius R_max in metres (default: diagonal of the anchors' bounding box)
    #[arg(
        long,
        value_name = "R",
        allow_hyphen_values = true,
        long_help = "Search radius R_max of criterion 1 in metres (as `cablerank rank --max-radius`)."
    )]
    pub max_radius: Option<String>,

    /// Box budget of the branch and bound per distance (default 200000)
    #[arg(
        long,
        value_name = "N",
        long_help = "Maximum number of boxes per distance (as `cablerank rank --max-boxes`)."
    )]
    pub max_boxes: Option<String>,

    /// Write every point to FILE: .csv or .npz (by the extension)
    #[arg(
        long,
        value_name = "FILE",
        long_help = "Write every grid point to FILE, by its extension:\n\
.csv: one line per point in grid order (x fastest, then y, then z), columns \
x,y,z,valid_ccs,best_cc,index_lo,index_hi,status; best_cc is the cables separated by spaces, \
index_hi is `inf` when only index >= R_max is proven, empty fields where there is no valid CC.\n\
.npz (numpy.load): axes `x`, `y`, `z` (m) and arrays of shape (nz, ny, nx): `valid_ccs` (int64), \
`best_cc` (int64, the best CC's position in the lexicographic order of the 6-cable \
configurations from 0, -1 for none), `best_cables` (int64, shape (nz, ny, nx, 6), 0 for none), \
`index_lo`, `index_hi` (float64, m; NaN for none, hi = inf when only index >= lo is proven), \
`best_certified` (bool) and `status` (uint8: 0 ok, 1 undecided, 2 no_valid_cc, 3 outside, \
4 not_computed)."
    )]
    pub data: Option<String>,

    /// Write a heat map of the best index, best-CC regions outlined, to FILE (.png)
    #[arg(
        long,
        value_name = "FILE",
        long_help = "Write a picture of a horizontal slice (the first z) to FILE (.png): one \
cell per grid point, x to the right and y up, coloured by the certified lower bound of the best \
CC's index (dark blue 0 to yellow at the largest value of the map), black lines between cells \
whose best CC differs; grey: no valid CC, white: outside, red: undecided, black: not computed. \
The picture has no axes or legend: for a labelled figure, plot the arrays of \
Python's `cablerank.map(...)` (or of --data map.npz) with matplotlib."
    )]
    pub out: Option<String>,

    /// Print a JSON document instead of the summary
    #[arg(
        long,
        long_help = "Print one JSON document on stdout instead of the summary: the grid, the counts, and every point with its status, valid CCs, best CC, index enclosure {lo, hi} (exact bounds), best_certified and reason."
    )]
    pub json: bool,
}

/// The cancel flag set by Ctrl-C (one handler per process; reset at each run).
pub(crate) static CANCEL: AtomicBool = AtomicBool::new(false);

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

fn parse_number(option: &str, text: &str, expected: &str) -> Result<f64, Error> {
    text.trim()
        .parse::<f64>()
        .map_err(|_| Error::argument(option, format!("expected {expected}, found {text:?}")))
}

fn options(a: &MapArgs) -> Result<ReachOptions, Error> {
    let mut opt = ReachOptions {
        index_only: true,
        ..ReachOptions::default()
    };
    if let Some(t) = &a.tol {
        opt.tol = parse_number("--tol", t, "a positive tolerance in metres (e.g. 1e-9)")?;
    }
    if let Some(r) = &a.max_radius {
        opt.max_radius = Some(parse_number(
            "--max-radius",
            r,
            "a positive radius in metres",
        )?);
    }
    if let Some(n) = &a.max_boxes {
        opt.max_boxes = n
            .trim()
            .parse::<usize>()
            .ok()
            .filter(|&n| n > 0)
            .ok_or_else(|| {
                Error::argument(
                    "--max-boxes",
                    format!("expected a positive integer, found {n:?}"),
                )
            })?;
    }
    Ok(opt)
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
    match run(a) {
        Ok((text, code)) => {
            let c = crate::write_stdout(&text);
            if c != crate::EXIT_SUCCESS {
                c
            } else {
                code
            }
        }
        Err(message) => {
            eprintln!("cablerank: error: {message}");
            crate::EXIT_BAD_INPUT
        }
    }
}

fn run(a: &MapArgs) -> Result<(String, i32), String> {
    let s = |e: Error| e.to_string();
    let grid = Grid::new(
        parse_axis(&a.x, "--x").map_err(s)?,
        parse_axis(&a.y, "--y").map_err(s)?,
        parse_axis(&a.z, "--z").map_err(s)?,
    )
    .map_err(s)?;
    let opt = options(a).map_err(s)?;
    let rotation = crate::rotation_arg(a.rpy.as_deref()).map_err(s)?;
    // Check the output names before the long computation.
    let format = a.data.as_deref().map(data_format).transpose().map_err(s)?;
    if let Some(o) = &a.out {
        if !o.to_ascii_lowercase().ends_with(".png") {
            return Err(s(Error::argument(
                "--out",
                format!("expected a file name ending in .png, found {o:?}"),
            )));
        }
    }
    let robot = crate::import::load_robot(&a.robot).map_err(s)?;

    CANCEL.store(false, Ordering::SeqCst);
    install_ctrlc();
    let bar = if std::io::stderr().is_terminal() {
        let b = indicatif::ProgressBar::new(grid.len() as u64);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{bar:40} {pos}/{len} points, {elapsed} elapsed, ~{eta} left",
            )
            .expect("a valid template"),
        );
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let start = Instant::now();
    let progress = |n: usize| bar.inc(n as u64);
    let result = map(&robot, &grid, &rotation, &opt, &progress, &CANCEL);
    bar.finish_and_clear();
    let result = result.map_err(s)?;
    let seconds = start.elapsed().as_secs_f64();

    let mut notes = String::new();
    if let Some(path) = &a.data {
        let bytes = match format {
            Some(DataFormat::Csv) => to_csv(&result.points).into_bytes(),
            _ => npz(&robot, &result),
        };
        std::fs::write(path, bytes)
            .map_err(|e| format!("--data {path}: cannot write the file: {e}"))?;
        writeln!(notes, "wrote {path}").unwrap();
    }
    if let Some(path) = &a.out {
        std::fs::write(path, png_map(&result))
            .map_err(|e| format!("--out {path}: cannot write the file: {e}"))?;
        writeln!(notes, "wrote {path}").unwrap();
    }
    let code = if result.cancelled {
        let missing = result.points.len() - result.computed();
        eprintln!("cablerank: interrupted: {missing} of {} points not computed (marked not_computed in the output)", result.points.len());
        EXIT_INTERRUPTED
    } else {
        crate::EXIT_SUCCESS
    };
    let text = if a.json {
        let mut t = serde_json::to_string_pretty(&map_json(&robot, &result, seconds))
            .expect("a Value serialises");
        t.push('\n');
        t
    } else {
        let mut t = summary(&robot, &result, seconds);
        t.push_str(&notes);
        t
    };
    Ok((text, code))
}

fn cables_text(c: &[usize]) -> String {
    c.iter()
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

fn axis_text(a: (f64, f64, usize)) -> String {
    if a.2 == 1 {
        format!("{}", a.0)
    } else {
        format!("{}:{}:{}", a.0, a.1, a.2)
    }
}

fn counts(r: &MapResult) -> BTreeMap<&'static str, usize> {
    let mut c = BTreeMap::new();
    for s in ["ok", "undecided", "no_valid_cc", "outside", "not_computed"] {
        c.insert(s, 0);
    }
    for p in &r.points {
        *c.get_mut(p.status.as_str()).expect("every status counted") += 1;
    }
    c
}

/// The summary printed without `--json`.
fn summary(robot: &Robot, r: &MapResult, seconds: f64) -> String {
    let mut t = String::new();
    let g = &r.grid;
    let rpy = r.rotation.rpy_deg();
    writeln!(
        t,
        "robot {} ({} cables), grid x {} y {} z {}, rpy {},{},{} deg: {} points in {:.1} s",
        robot.name(),
        robot.num_cables(),
        axis_text(g.x),
        axis_text(g.y),
        axis_text(g.z),
        rpy[0],
        rpy[1],
        rpy[2],
        r.points.len(),
        seconds
    )
    .unwrap();
    let c = counts(r);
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
    let not_proven_best = r
        .points
        .iter()
        .filter(|p| p.best.is_some() && !p.best_certified)
        .count();
    if not_proven_best > 0 {
        writeln!(t, "best CC not proven best (overlapping enclosures or undecided CCs) at {not_proven_best} points").unwrap();
    }
    // Regions of the best CC: points, and the range of the certified lower bound there.
    let mut regions: BTreeMap<Vec<usize>, (usize, f64, f64)> = BTreeMap::new();
    for p in &r.points {
        if let (Some(b), Some(e)) = (&p.best, &p.index) {
            let en = regions
                .entry(b.clone())
                .or_insert((0, f64::INFINITY, f64::NEG_INFINITY));
            en.0 += 1;
            en.1 = en.1.min(e.lo);
            en.2 = en.2.max(e.lo);
        }
    }
    if !regions.is_empty() {
        let mut rows: Vec<_> = regions.into_iter().collect();
        rows.sort_by(|a, b| b.1 .0.cmp(&a.1 .0).then(a.0.cmp(&b.0)));
        writeln!(t, "best CC (by the certified index, lower bounds in m):").unwrap();
        let w = rows
            .iter()
            .map(|(c, _)| cables_text(c).len())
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
                cables_text(&cc),
                n,
                sig(lo, 6),
                sig(hi, 6)
            )
            .unwrap();
        }
    }
    if let Some(p) = r
        .points
        .iter()
        .filter(|p| p.index.is_some())
        .max_by(|a, b| a.index.unwrap().lo.total_cmp(&b.index.unwrap().lo))
    {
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
            cables_text(p.best.as_ref().unwrap())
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

/// The `--json` document.
pub fn map_json(robot: &Robot, r: &MapResult, seconds: f64) -> Value {
    let g = &r.grid;
    let axis = |a: (f64, f64, usize)| json!({"lo": a.0, "hi": a.1, "n": a.2});
    json!({
        "robot": crate::json::robot_json(robot),
        "grid": {"x": axis(g.x), "y": axis(g.y), "z": axis(g.z), "order": "x fastest, then y, then z"},
        "rpy_deg": r.rotation.rpy_deg(),
        "tol": r.tol,
        "max_radius": r.max_radius,
        "cancelled": r.cancelled,
        "seconds": seconds,
        "counts": counts(r),
        "points": r.points.iter().map(point_json).collect::<Vec<_>>(),
    })
}

// ---------------------------------------------------------------------------------------
// NPZ: a zip of .npy arrays, stored (not compressed).

fn crc32(data: &[u8]) -> u32 {
    static TABLE: std::sync::OnceLock<[u32; 256]> = std::sync::OnceLock::new();
    let table = TABLE.get_or_init(|| {
        let mut t = [0u32; 256];
        for (i, e) in t.iter_mut().enumerate() {
            let mut c = i as u32;
            for _ in 0..8 {
                c = if c & 1 != 0 {
                    0xEDB8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
            *e = c;
        }
        t
    });
    let mut c = 0xFFFF_FFFFu32;
    for &b in data {
        c = table[((c ^ b as u32) & 0xFF) as usize] ^ (c >> 8);
    }
    c ^ 0xFFFF_FFFF
}

/// One `.npy` file (format 1.0): `descr` a numpy type string (`<f8`), C order.
fn npy(descr: &str, shape: &[usize], data: &[u8]) -> Vec<u8> {
    let shape_text = match shape {
        [n] => format!("({n},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(|n| n.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    };
    let mut header =
        format!("{{'descr': '{descr}', 'fortran_order': False, 'shape': {shape_text}, }}");
    // magic (6) + version (2) + length (2) + header + '\n' is a multiple of 64
    let total = 10 + header.len() + 1;
    header.push_str(&" ".repeat((64 - total % 64) % 64));
    header.push('\n');
    let mut out = Vec::with_capacity(10 + header.len() + data.len());
    out.extend_from_slice(b"\x93NUMPY\x01\x00");
    out.extend_from_slice(&(header.len() as u16).to_le_bytes());
    out.extend_from_slice(header.as_bytes());
    out.extend_from_slice(data);
    out
}

/// A zip archive of stored entries (no compression, no zip64: under 4 GiB).
fn zip_stored(entries: &[(String, Vec<u8>)]) -> Vec<u8> {
    let mut out = Vec::new();
    let mut central = Vec::new();
    for (name, data) in entries {
        let offset = out.len() as u32;
        let crc = crc32(data);
        let size = data.len() as u32;
        let mut local = Vec::new();
        local.extend_from_slice(&0x0403_4b50u32.to_le_bytes());
        local.extend_from_slice(&20u16.to_le_bytes()); // version needed
        local.extend_from_slice(&0u16.to_le_bytes()); // flags
        local.extend_from_slice(&0u16.to_le_bytes()); // method: stored
        local.extend_from_slice(&0u16.to_le_bytes()); // time
        local.extend_from_slice(&0x0021u16.to_le_bytes()); // date 1980-01-01
        local.extend_from_slice(&crc.to_le_bytes());
        local.extend_from_slice(&size.to_le_bytes());
        local.extend_from_slice(&size.to_le_bytes());
        local.extend_from_slice(&(name.len() as u16).to_le_bytes());
        local.extend_from_slice(&0u16.to_le_bytes()); // extra
        local.extend_from_slice(name.as_bytes());
        out.extend_from_slice(&local);
        out.extend_from_slice(data);
        central.extend_from_slice(&0x0201_4b50u32.to_le_bytes());
        central.extend_from_slice(&20u16.to_le_bytes()); // version made by
        central.extend_from_slice(&local[4..30]); // version needed .. name length, extra length
        central.extend_from_slice(&0u16.to_le_bytes()); // comment
        central.extend_from_slice(&0u16.to_le_bytes()); // disk
        central.extend_from_slice(&0u16.to_le_bytes()); // internal attributes
        central.extend_from_slice(&0u32.to_le_bytes()); // external attributes
        central.extend_from_slice(&offset.to_le_bytes());
        central.extend_from_slice(name.as_bytes());
    }
    let cd_offset = out.len() as u32;
    out.extend_from_slice(&central);
    out.extend_from_slice(&0x0605_4b50u32.to_le_bytes());
    out.extend_from_slice(&0u16.to_le_bytes());
    out.extend_from_slice(&0u16.to_le_bytes());
    out.extend_from_slice(&(entries.len() as u16).to_le_bytes());
    out.extend_from_slice(&(entries.len() as u16).to_le_bytes());
    out.extend_from_slice(&(central.len() as u32).to_le_bytes());
    out.extend_from_slice(&cd_offset.to_le_bytes());
    out.extend_from_slice(&0u16.to_le_bytes());
    out
}

fn f64_bytes(v: impl Iterator<Item = f64>) -> Vec<u8> {
    v.flat_map(f64::to_le_bytes).collect()
}

fn i64_bytes(v: impl Iterator<Item = i64>) -> Vec<u8> {
    v.flat_map(i64::to_le_bytes).collect()
}

/// The map as NPZ (see `--data` in the help).
fn npz(robot: &Robot, r: &MapResult) -> Vec<u8> {
    let shape = r.grid.shape().to_vec();
    let [xs, ys, zs] = r.grid.values();
    let ccs = combinations(robot.num_cables(), 6);
    let cc_number = |p: &MapPoint| -> i64 {
        p.best
            .as_ref()
            .and_then(|b| {
                ccs.iter()
                    .position(|c| c.iter().map(|i| i + 1).eq(b.iter().copied()))
            })
            .map(|k| k as i64)
            .unwrap_or(-1)
    };
    let pts = &r.points;
    let mut shape6 = shape.clone();
    shape6.push(6);
    let entries = vec![
        (
            "x.npy".to_string(),
            npy("<f8", &[xs.len()], &f64_bytes(xs.iter().copied())),
        ),
        (
            "y.npy".to_string(),
            npy("<f8", &[ys.len()], &f64_bytes(ys.iter().copied())),
        ),
        (
            "z.npy".to_string(),
            npy("<f8", &[zs.len()], &f64_bytes(zs.iter().copied())),
        ),
        (
            "valid_ccs.npy".to_string(),
            npy(
                "<i8",
                &shape,
                &i64_bytes(pts.iter().map(|p| p.valid_ccs as i64)),
            ),
        ),
        (
            "best_cc.npy".to_string(),
            npy("<i8", &shape, &i64_bytes(pts.iter().map(cc_number))),
        ),
        (
            "best_cables.npy".to_string(),
            npy(
                "<i8",
                &shape6,
                &i64_bytes(pts.iter().flat_map(|p| {
                    p.best
                        .clone()
                        .unwrap_or_else(|| vec![0; 6])
                        .into_iter()
                        .map(|c| c as i64)
                })),
            ),
        ),
        (
            "index_lo.npy".to_string(),
            npy(
                "<f8",
                &shape,
                &f64_bytes(
                    pts.iter()
                        .map(|p| p.index.map(|e| e.lo).unwrap_or(f64::NAN)),
                ),
            ),
        ),
        (
            "index_hi.npy".to_string(),
            npy(
                "<f8",
                &shape,
                &f64_bytes(pts.iter().map(|p| {
                    p.index
                        .map(|e| e.hi.unwrap_or(f64::INFINITY))
                        .unwrap_or(f64::NAN)
                })),
            ),
        ),
        (
            "best_certified.npy".to_string(),
            npy(
                "|b1",
                &shape,
                &pts.iter()
                    .map(|p| p.best_certified as u8)
                    .collect::<Vec<_>>(),
            ),
        ),
        (
            "status.npy".to_string(),
            npy(
                "|u1",
                &shape,
                &pts.iter().map(|p| p.status.code()).collect::<Vec<_>>(),
            ),
        ),
    ];
    zip_stored(&entries)
}

// ---------------------------------------------------------------------------------------
// PNG: RGB, deflate with stored blocks.

fn adler32(data: &[u8]) -> u32 {
    let (mut a, mut b) = (1u32, 0u32);
    for chunk in data.chunks(5552) {
        for &x in chunk {
            a += x as u32;
            b += a;
        }
        a %= 65521;
        b %= 65521;
    }
    (b << 16) | a
}

fn png_chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
    out.extend_from_slice(&(data.len() as u32).to_be_bytes());
    let mut body = kind.to_vec();
    body.extend_from_slice(data);
    out.extend_from_slice(&body);
    out.extend_from_slice(&crc32(&body).to_be_bytes());
}

fn png_rgb(width: usize, height: usize, rgb: &[u8]) -> Vec<u8> {
    let mut raw = Vec::with_capacity(height * (3 * width + 1));
    for row in rgb.chunks(3 * width) {
        raw.push(0); // filter: none
        raw.extend_from_slice(row);
    }
    let mut z = vec![0x78, 0x01];
    let blocks: Vec<&[u8]> = raw.chunks(65535).collect();
    for (i, blk) in blocks.iter().enumerate() {
        z.push(if i + 1 == blocks.len() { 1 } else { 0 });
        z.extend_from_slice(&(blk.len() as u16).to_le_bytes());
        z.extend_from_slice(&(!(blk.len() as u16)).to_le_bytes());
        z.extend_from_slice(blk);
    }
    z.extend_from_slice(&adler32(&raw).to_be_bytes());
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = Vec::new();
    ihdr.extend_from_slice(&(width as u32).to_be_bytes());
    ihdr.extend_from_slice(&(height as u32).to_be_bytes());
    ihdr.extend_from_slice(&[8, 2, 0, 0, 0]); // 8 bits, RGB
    png_chunk(&mut out, b"IHDR", &ihdr);
    png_chunk(&mut out, b"IDAT", &z);
    png_chunk(&mut out, b"IEND", &[]);
    out
}

/// A blue-green-yellow ramp (viridis-like), `t` in [0, 1].
fn ramp(t: f64) -> [u8; 3] {
    const STOPS: [[f64; 3]; 5] = [
        [68.0, 1.0, 84.0],
        [59.0, 82.0, 139.0],
        [33.0, 145.0, 140.0],
        [94.0, 201.0, 98.0],
        [253.0, 231.0, 37.0],
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    } * 4.0;
    let k = (t.floor() as usize).min(3);
    let f = t - k as f64;
    std::array::from_fn(|c| (STOPS[k][c] + f * (STOPS[k + 1][c] - STOPS[k][c])).round() as u8)
}

/// The first z slice as a picture: cells coloured by the best index's lower bound, black
/// lines between cells of different best CCs.
fn png_map(r: &MapResult) -> Vec<u8> {
    let (nx, ny) = (r.grid.x.2, r.grid.y.2);
    let cell = (600 / nx.max(ny)).clamp(1, 40);
    let (w, h) = (nx * cell, ny * cell);
    let slice = &r.points[..nx * ny];
    let top = slice
        .iter()
        .filter_map(|p| p.index.map(|e| e.lo))
        .fold(0.0, f64::max);
    let colour = |p: &MapPoint| -> [u8; 3] {
        match p.status {
            PointStatus::Outside => [255, 255, 255],
            PointStatus::NoValidCc => [160, 160, 160],
            PointStatus::NotComputed => [0, 0, 0],
            PointStatus::Undecided => [220, 40, 40],
            PointStatus::Ok => ramp(if top > 0.0 {
                p.index.map(|e| e.lo).unwrap_or(0.0) / top
            } else {
                0.0
            }),
        }
    };
    let mut rgb = vec![0u8; 3 * w * h];
    for py in 0..h {
        let iy = ny - 1 - py / cell; // y up
        for px in 0..w {
            let ix = px / cell;
            let p = &slice[iy * nx + ix];
            let mut c = colour(p);
            // region boundary: the last pixel column/row of a cell whose neighbour differs
            let right =
                px % cell == cell - 1 && ix + 1 < nx && slice[iy * nx + ix + 1].best != p.best;
            let below = py % cell == cell - 1 && iy > 0 && slice[(iy - 1) * nx + ix].best != p.best;
            if cell > 1 && (right || below) {
                c = [0, 0, 0];
            }
            rgb[3 * (py * w + px)..3 * (py * w + px) + 3].copy_from_slice(&c);
        }
    }
    png_rgb(w, h, &rgb)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crc_and_adler_known_values() {
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        assert_eq!(adler32(b"Wikipedia"), 0x11E6_0398);
    }

    #[test]
    fn npy_header_is_aligned() {
        let a = npy("<f8", &[2, 3], &[0u8; 48]);
        let hl = u16::from_le_bytes([a[8], a[9]]) as usize;
        assert_eq!((10 + hl) % 64, 0);
        assert_eq!(a[10 + hl - 1], b'\n');
    }
}
