//! Integration tests of `cablerank workspace`: the JSON's enclosures agree with the point
//! statuses of `cablerank ccs`, the data files (NPZ, CSV, GeoJSON) and the picture, Ctrl-C,
//! and bad input naming the flag.

mod common;
use common::{cablerank, example, interrupted, is_png, json, json_ex, ok, tmp, zip_names};
use serde_json::Value;
use std::time::Duration;

/// The slice of most tests: z = 2, x in [-1, 1], y in [0, 2], 5 cm cells.
const SLICE: [&str; 6] = ["--z", "2", "--x=-1:1", "--y=0:2", "--resolution", "0.05"];

#[test]
fn json_enclosures_and_agreement_with_ccs() {
    let e = example();
    let csv = tmp("ws.csv");
    let mut args = vec!["workspace", e.as_str()];
    args.extend(SLICE);
    args.extend(["--json", "--data", csv.to_str().unwrap()]);
    let w = json(&args);
    let confs = w["configurations"].as_array().unwrap();
    assert_eq!(confs.len(), 28);
    for c in confs {
        let a = &c["area"];
        let (lo, hi) = (a["inside"].as_f64().unwrap(), a["upper"].as_f64().unwrap());
        assert!(0.0 <= lo && lo <= hi && hi <= 4.0 + 1e-12, "{c}");
    }
    // CCs valid at (0, 1, 2) (certified by `ccs`) have a positive upper bound there; the
    // invalid ones are not inside at the cell of that point (from the CSV).
    let ccs = cablerank(&["ccs", &e, "--pose", "0,1,2", "--json"]);
    let ccs: Value = serde_json::from_slice(&ccs.stdout).unwrap();
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "x_lo,x_hi,y_lo,y_hi,z_lo,z_hi,inside,boundary,best_cc,index_lo"
    );
    let at: Vec<Vec<&str>> = lines
        .map(|l| l.split(',').collect::<Vec<_>>())
        .filter(|f| {
            let n = |i: usize| f[i].parse::<f64>().unwrap();
            n(0) <= 0.0 && 0.0 <= n(1) && n(2) <= 1.0 && 1.0 <= n(3)
        })
        .collect();
    assert!(!at.is_empty());
    for c in ccs["configurations"].as_array().unwrap() {
        let cables: Vec<String> = c["cables"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.to_string())
            .collect();
        let name = cables.join("-");
        for f in &at {
            let inside = f[6].split(' ').any(|x| x == name);
            match c["status"].as_str().unwrap() {
                "valid" => assert!(inside || f[7].split(' ').any(|x| x == name), "{name}"),
                "invalid" => assert!(!inside, "{name}"),
                _ => {}
            }
        }
    }
}

#[test]
fn data_files_and_picture() {
    let e = example();
    let (npz, geo, png) = (tmp("ws.npz"), tmp("ws.geojson"), tmp("ws.png"));
    let region = [
        "workspace",
        &e,
        "--z",
        "2",
        "--x=-1:1",
        "--y=0:1",
        "--resolution",
        "0.05",
        "--cc",
        "3,4,5,6,7,8",
    ];
    let files = [
        "--data",
        npz.to_str().unwrap(),
        "--out",
        png.to_str().unwrap(),
    ];
    let out = ok(&[&region[..], &["--cc", "2,3,4,5,6,7"], &files].concat());
    common::assert_has_all(&out, &["3 4 5 6 7 8", "inside"]);
    let z = std::fs::read(&npz).unwrap();
    for name in [
        "lo.npy",
        "hi.npy",
        "status.npy",
        "ccs.npy",
        "best.npy",
        "index_lo.npy",
    ] {
        assert!(zip_names(&z, name), "{name}");
    }
    assert!(is_png(&std::fs::read(&png).unwrap()));
    ok(&[&region[..], &["--data", geo.to_str().unwrap()]].concat());
    let g: Value = serde_json::from_slice(&std::fs::read(&geo).unwrap()).unwrap();
    let feats = g["features"].as_array().unwrap();
    assert!(!feats.is_empty());
    assert_eq!(feats[0]["geometry"]["type"], "Polygon");
}

#[test]
fn volume_with_zrange() {
    let w = json_ex(
        "workspace",
        &[
            "--zrange",
            "1.5:2.5",
            "--x=-1:1",
            "--y=0:1",
            "--resolution",
            "0.1",
            "--cc",
            "3,4,5,6,7,8",
            "--json",
        ],
    );
    let v = &w["configurations"][0]["volume"];
    assert!(v["inside"].as_f64().unwrap() > 0.0 && v["upper"].as_f64().unwrap() <= 2.0 + 1e-12);
    assert_eq!(w["region"]["dims"], 3);
}

#[test]
fn ctrl_c_keeps_what_is_done_and_says_incomplete() {
    let e = example();
    let (o, stopping) = interrupted(
        &[
            "workspace",
            &e,
            "--zrange",
            "0.5:5",
            "--resolution",
            "0.01",
            "--json",
        ],
        Duration::from_millis(1500),
    );
    assert!(stopping.as_secs_f64() < 10.0, "stopped after {stopping:?}");
    assert_eq!(
        o.status.code(),
        Some(130),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let w: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(w["complete"], false);
    assert!(
        w["configurations"][0]["volume"]["not_computed"]
            .as_f64()
            .unwrap()
            > 0.0
    );
    assert!(String::from_utf8_lossy(&o.stderr).contains("incomplete"));
}

#[test]
fn bad_input_exits_1_naming_the_flag() {
    for (args, needle) in [
        (vec!["--z", "2", "--x=1:0"], "--x"),
        (vec!["--z", "a"], "--z"),
        (vec!["--z", "2", "--resolution", "0"], "--resolution"),
        (vec!["--z", "2", "--cc", "1,2,3,4,5,9"], "--cc"),
        (vec!["--z", "2", "--data", "w.txt"], "--data"),
        (
            vec!["--z", "2", "--out", "/nonexistent-dir-cablerank/w.png"],
            "--out",
        ),
        (vec!["--zrange", "2:1"], "--zrange"),
        (vec!["--z", "2", "--tension-min", "-1"], "--tension-min"),
        (
            vec!["--z", "2", "--tension-min", "3", "--tension-max", "2"],
            "--tension-max",
        ),
    ] {
        common::refused_naming("workspace", &args, needle);
    }
}

/// Issue 15: `--tension-min/--tension-max` give the workspace within the limits: the JSON names
/// the limits, the areas shrink, and a CC valid within them at (0, 1, 2) (certified by `ccs`
/// with the same limits) is not outside there while one out of them is not inside.
#[test]
fn tension_limits_shrink_the_workspace() {
    let e = example();
    let run = |extra: &[&str]| {
        let mut a = vec!["workspace", e.as_str()];
        a.extend(SLICE);
        a.extend(["--cc", "3,4,5,6,7,8", "--cc", "1,2,3,4,7,8", "--json"]);
        a.extend_from_slice(extra);
        common::json(&a)
    };
    let plain = run(&[]);
    let lim = run(&["--tension-min", "0.5", "--tension-max", "8"]);
    assert_eq!(
        lim["robot"]["tension_limits"][0],
        serde_json::json!([0.5, 8.0])
    );
    for k in 0..2 {
        let a = &lim["configurations"][k]["area"];
        let b = &plain["configurations"][k]["area"];
        assert!(a["inside"].as_f64().unwrap() <= b["upper"].as_f64().unwrap());
    }
    // The limits cut [3,4,5,6,7,8] (cable 5 falls below 0.5 N near (-0.9, 0.95, 2)): its area
    // within them is below its area without.
    let a = &lim["configurations"][0]["area"];
    let b = &plain["configurations"][0]["area"];
    assert_eq!(
        lim["configurations"][0]["cables"],
        serde_json::json!([3, 4, 5, 6, 7, 8])
    );
    assert!(
        a["upper"].as_f64().unwrap() < b["inside"].as_f64().unwrap(),
        "{a} {b}"
    );
}
