//! The bodies of the fuzz targets (issue 11), one function per parser. Each takes arbitrary
//! bytes and must never panic, overflow the stack or hang; where the parser accepts the
//! input, a property of the result is checked too (round trip of the robot file, interval
//! enclosure of the float value of an expression).
//!
//! The libFuzzer targets in `fuzz_targets/` call these functions; the stable test
//! `crates/cablerank/tests/fuzz_regressions.rs` includes this file and replays every seed
//! of `fuzz/corpus/` and every input of `fuzz/regressions/` through them, so a crash the
//! fuzzer once found stays a regression test in the ordinary `cargo test`.

use cablerank::interval::{iv, Interval};
use cablerank::path::{parse_closed_range, parse_points, parse_range, Expr, Path, Surface};
use cablerank::robot::{from_toml_str, import_with, to_toml_string, ImportOptions};
use cablerank::{Pose, Rotation, Source};

/// At most this many bytes are parsed (the fuzzer's inputs are small; the limit keeps a
/// replay of a huge regression input fast).
const MAX_LEN: usize = 1 << 20;

fn text(data: &[u8]) -> Option<&str> {
    if data.len() > MAX_LEN {
        return None;
    }
    std::str::from_utf8(data).ok()
}

/// The TOML robot file: parse; an accepted robot written back and read again is the same
/// robot.
pub fn robot_toml(data: &[u8]) {
    let Some(s) = text(data) else { return };
    if let Ok(r) = from_toml_str(s, Source::Memory) {
        let back = from_toml_str(&to_toml_string(&r), Source::Memory)
            .expect("a robot written by to_toml_string reads back");
        assert_eq!(back, r, "round trip");
    }
}

/// A per-process scratch directory for the import targets (the importers read files).
fn scratch() -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("cablerank-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("a scratch directory");
    d
}

fn import_file(path: &std::path::Path) {
    let p = path.to_string_lossy().into_owned();
    for allow in [false, true] {
        let opts = ImportOptions {
            allow_not_suspended: allow,
            ..ImportOptions::default()
        };
        if let Ok(imp) = import_with(&p, &opts) {
            // What is imported is a robot file that reads back.
            let t = to_toml_string(&imp.robot);
            assert!(
                from_toml_str(&t, Source::Memory).is_ok(),
                "imported robot reads back"
            );
        }
    }
}

/// The WireX reader (`.wcrfx` XML).
pub fn wirex(data: &[u8]) {
    if data.len() > MAX_LEN {
        return;
    }
    let f = scratch().join("robot.wcrfx");
    std::fs::write(&f, data).expect("write the input");
    import_file(&f);
}

/// The CASPR reader: the cables file, then a NUL byte, then the bodies file (found beside
/// it as `X_bodies.xml`).
pub fn caspr(data: &[u8]) {
    if data.len() > MAX_LEN {
        return;
    }
    let (cables, bodies) = match data.iter().position(|&b| b == 0) {
        Some(i) => (&data[..i], &data[i + 1..]),
        None => (data, &b""[..]),
    };
    let d = scratch();
    let (c, b) = (d.join("fz_cables.xml"), d.join("fz_bodies.xml"));
    std::fs::write(&c, cables).expect("write the input");
    std::fs::write(&b, bodies).expect("write the input");
    import_file(&c);
}

fn check_enclosure(e: &Expr, x: &[f64]) {
    let iv: Vec<Interval> = x.iter().map(|&v| iv(v, v)).collect();
    let ev = e.eval(&iv);
    let f = e.eval_f64(x);
    if ev.domain.is_defined() {
        for (k, (v, fv)) in ev.values.iter().zip(&f).enumerate() {
            // A float evaluation of a defined expression lies in its enclosure (or is not
            // finite: an overflow in floating point the intervals enclose as unbounded), up to
            // the float evaluation's own rounding: it is not correctly rounded (`t^123` by
            // repeated products is 3 ulps off at t = -1.25, while the enclosure holds the true
            // value, fuzz/regressions/expression/pow-123-ulps), so a relative slack of 1e-12
            // (thousands of ulps, far below any real error of the enclosure) is allowed.
            let slack = 1e-12 * fv.abs();
            let near = v.inf() - slack <= *fv && *fv <= v.sup() + slack;
            assert!(
                !fv.is_finite() || near || v.is_empty(),
                "output {k} of {:?} at {x:?}: {fv} not in {v:?}",
                e.text()
            );
        }
    }
    let _ = e.eval_jet::<1>(&[iv[0]]);
}

/// The expression language: as a path (`--path`), a surface (`--surface`) and a range
/// (`--t`); an accepted expression is evaluated with intervals and floats at a few points.
pub fn expression(data: &[u8]) {
    let Some(s) = text(data) else { return };
    if let Ok(e) = Expr::parse_list(s, &["t"], 3, "--path") {
        for t in [0.0, 0.5, -1.25, 3.0, 1e3] {
            check_enclosure(&e, &[t]);
        }
        if let Ok(p) = Path::from_expression(e, 0.0, 1.0) {
            let _ = p.point_f64(0.5);
            let _ = p.enclose(iv(0.0, 1.0));
        }
    }
    if let Ok(e) = Expr::parse(s, &["t"], "--path") {
        check_enclosure(&e, &[0.75]);
    }
    if let Ok(sf) = Surface::parse(s, (0.0, 1.0), (0.0, 1.0)) {
        let _ = sf.point_f64(0.5, 0.5);
    }
    let _ = parse_range(s, "--t");
    let _ = parse_closed_range(s, "--t");
}

/// Option values: positions (`--pose`), angles (`--rpy`), point lists (`--polyline`),
/// ranges.
pub fn options(data: &[u8]) {
    let Some(s) = text(data) else { return };
    if let Ok(p) = Pose::parse_position(s, "--pose") {
        let _ = Pose::new(p);
        if let Ok(r) = Rotation::from_rpy_deg(p) {
            let _ = Pose::with_rotation(p, r);
        }
    }
    if let Ok(pts) = parse_points(s, "--polyline") {
        let _ = Path::polyline(&pts);
        let _ = Path::catmull_rom(&pts);
        if pts.len() == 2 {
            let _ = Path::segment(pts[0], pts[1]);
        }
    }
    let _ = parse_range(s, "--u");
    let _ = cablerank::criteria::map::parse_axis(s, "--x");
}
