//! Integration tests of `cablerank map`: agreement with `cablerank rank --index-only`, the
//! data files (CSV, NPZ), the picture, quiet stderr when it is not a terminal, Ctrl-C, and
//! bad input.

mod common;
use common::{cablerank, example, interrupted, is_png, ok, tmp, zip_names};
use serde_json::Value;
use std::time::Duration;

#[test]
fn json_agrees_with_rank_index_only() {
    let e = example();
    let o = cablerank(&[
        "map", &e, "--z", "2", "--x", "-1:1:3", "--y", "0:1:2", "--json",
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    // Not a terminal: no progress bar, nothing on stderr.
    assert!(
        o.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let m: Value = serde_json::from_slice(&o.stdout).unwrap();
    let pts = m["points"].as_array().unwrap();
    assert_eq!(pts.len(), 6);
    for p in pts.iter().step_by(2) {
        let pos = common::f64s(&p["position"]);
        let pose = format!("--pose={},{},{}", pos[0], pos[1], pos[2]);
        let r = cablerank(&["rank", &e, &pose, "--index-only", "--json"]);
        let r: Value = serde_json::from_slice(&r.stdout).unwrap();
        let best = &r["configurations"][0];
        assert_eq!(p["best_cc"], best["cables"], "at {pos:?}");
        // Both certified to the tolerance: overlapping enclosures (the map shares one
        // expansion of the determinants; the last bits may differ).
        let f = |v: &Value| v.as_f64().unwrap();
        let (lo, hi) = (f(&p["index"]["lo"]), f(&p["index"]["hi"]));
        let (blo, bhi) = (f(&best["index"]["lo"]), f(&best["index"]["hi"]));
        assert!(lo <= bhi && blo <= hi, "at {pos:?}");
        assert!(hi - lo <= 1e-9 && bhi - blo <= 1e-9, "at {pos:?}");
        assert_eq!(p["status"], "ok");
    }
    assert_eq!(m["counts"]["ok"], 6);
}

#[test]
fn data_files_and_picture() {
    let e = example();
    let (csv, npz, png) = (tmp("m.csv"), tmp("m.npz"), tmp("m.png"));
    let grid = ["map", &e, "--z", "2", "--x", "0:8:3", "--y=-1:1:2"];
    let files = [
        "--data",
        csv.to_str().unwrap(),
        "--out",
        png.to_str().unwrap(),
    ];
    let out = ok(&[&grid[..], &files].concat());
    common::assert_has_all(&out, &["6 points", "2 outside"]);
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows = cablerank::criteria::map::from_csv(&text).unwrap();
    assert_eq!(rows.len(), 6);
    assert_eq!(rows[2].status, cablerank::criteria::PointStatus::Outside); // x = 8
    assert!(is_png(&std::fs::read(&png).unwrap()));
    ok(&[&grid[..], &["--data", npz.to_str().unwrap()]].concat());
    assert!(zip_names(&std::fs::read(&npz).unwrap(), "index_lo.npy"));
}

#[test]
fn bad_input_exits_1_naming_the_option() {
    for (args, needle) in [
        (vec!["--z", "2", "--x", "1:0:3", "--y", "0"], "--x"),
        (vec!["--z", "a", "--x", "0", "--y", "0"], "--z"),
        (
            vec!["--z", "2", "--x", "0", "--y", "0", "--tol", "-1"],
            "--tol",
        ),
        (
            vec!["--z", "2", "--x", "0", "--y", "0", "--data", "m.txt"],
            "--data",
        ),
        (
            vec!["--z", "2", "--x", "0", "--y", "0", "--out", "m.jpg"],
            "--out",
        ),
    ] {
        common::refused_naming("map", &args, needle);
    }
}

#[test]
fn ctrl_c_writes_what_is_done() {
    let e = example();
    let csv = tmp("interrupted.csv");
    // A grid far too large to finish before the signal.
    let (o, _) = interrupted(
        &[
            "map",
            &e,
            "--z",
            "2",
            "--x",
            "-6:6:200",
            "--y",
            "-4:4:200",
            "--data",
            csv.to_str().unwrap(),
        ],
        Duration::from_millis(1500),
    );
    assert_eq!(
        o.status.code(),
        Some(130),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("interrupted") && err.contains("points not computed"),
        "{err}"
    );
    // The CSV holds the points computed (streamed as they come), every one of them.
    let rows = cablerank::criteria::map::from_csv(&std::fs::read_to_string(&csv).unwrap()).unwrap();
    let done = rows.len();
    assert!(done > 0 && done < 40_000, "{done} done");
    assert!(rows
        .iter()
        .all(|r| r.status != cablerank::criteria::PointStatus::NotComputed));
    // The summary says how many were computed, not the size of the grid.
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains(&format!("{done} of 40000 points computed")),
        "{out}"
    );
}

#[test]
fn huge_maps_are_refused_before_any_work() {
    let e = example();
    // 10^8 points: refused without --yes, with an estimate, at once.
    let t = std::time::Instant::now();
    let o = cablerank(&["map", &e, "--z", "2", "--x=-6:6:10000", "--y=-4:4:10000"]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--yes") && err.contains("100000000 points"),
        "{err}"
    );
    // 10^12 points with --json: refused for memory even with --yes.
    let o = cablerank(&[
        "map",
        &e,
        "--z",
        "2",
        "--x=-6:6:1000000",
        "--y=-4:4:1000000",
        "--json",
        "--yes",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("memory"));
    // --z 1:2:1000000 (was a capacity-overflow panic).
    let o = cablerank(&[
        "map",
        &e,
        "--z",
        "1:2:1000000",
        "--x=-6:6:121",
        "--y=-4:4:81",
    ]);
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(t.elapsed().as_secs() < 20);
}

#[test]
fn output_paths_are_checked_before_the_work() {
    let e = example();
    for flag in ["--data", "--out"] {
        let file = if flag == "--data" { "m.csv" } else { "m.png" };
        let missing = format!("/nonexistent-dir-cablerank/{file}");
        let o = cablerank(&[
            "map",
            &e,
            "--z",
            "2",
            "--x=-6:6:121",
            "--y=-4:4:81",
            flag,
            &missing,
        ]);
        assert_eq!(o.status.code(), Some(1));
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.contains(flag) && err.contains("does not exist"),
            "{err}"
        );
    }
}
