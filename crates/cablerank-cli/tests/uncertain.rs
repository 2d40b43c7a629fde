//! `cablerank uncertain`: the JSON document, the table, a path, and bad input.
mod common;

use common::{cablerank, example, ok, ok_ex, stderr};
use serde_json::Value;

#[test]
fn json_document_of_the_paper_case() {
    let out = ok_ex("uncertain", &common::PAPER_UNCERTAIN);
    let d: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(d["bounds"]["dA"], 0.005);
    let c = &d["configurations"][0];
    assert_eq!(c["cables"], serde_json::json!([3, 4, 5, 6, 7, 8]));
    let v = c["verdict"].as_str().unwrap();
    assert!(["robust", "not_robust", "undecided"].contains(&v));
    if v != "undecided" {
        for t in c["tensions"].as_array().unwrap() {
            assert!(t["lo"].as_f64().unwrap() <= t["hi"].as_f64().unwrap());
        }
    }
    assert!(c.get("max_scale").is_some() && c.get("witness").is_some());
    // the table says the same verdict
    let table = ok_ex("uncertain", &["--pose", "0,1,2", "--cc", "3,4,5,6,7,8"]);
    assert!(table.lines().nth(1).unwrap().contains(v), "{table}");
}

#[test]
fn not_robust_near_a_tension_zero() {
    let out = ok_ex(
        "uncertain",
        &[
            "--pose",
            "-0.43,0.40,1.994",
            "--cc",
            "3,4,5,6,7,8",
            "--json",
        ],
    );
    let d: Value = serde_json::from_str(&out).unwrap();
    let c = &d["configurations"][0];
    assert_eq!(c["verdict"], "not_robust");
    let w = &c["witness"];
    let cable = w["cable"].as_u64().unwrap();
    let t = w["tensions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| t["cable"].as_u64() == Some(cable))
        .unwrap();
    assert!(t["hi"].as_f64().unwrap() < 0.0);
}

#[test]
fn along_a_path() {
    let out = ok_ex(
        "uncertain",
        &[
            "--path",
            "cos(t), sin(t), 2",
            "--t",
            "1.5:1.6",
            "--cc",
            "3,4,5,6,7,8",
            "--json",
        ],
    );
    let d: Value = serde_json::from_str(&out).unwrap();
    assert!(d.get("path").is_some());
    assert!(d["configurations"][0]["verdict"].is_string());
}

#[test]
fn bad_input() {
    let ex = example();
    for (args, needle) in [
        (
            vec!["--pose", "0,1,2", "--cc", "3,4,5,6,7,8", "--dA", "-1"],
            "--dA",
        ),
        (
            vec!["--pose", "0,1,2", "--cc", "3,4,5,6,7,8", "--drho", "x"],
            "--drho",
        ),
        (
            vec!["--pose", "0,1,2", "--cc", "3,4,5,6,7,8", "--ball", "0"],
            "--ball",
        ),
        (vec!["--pose", "0,1,2", "--cc", "3,4,5"], "--cc"),
        (
            vec!["--pose", "0,1,2", "--cc", "3,4,5,6,7,8", "--max-boxes", "0"],
            "--max-boxes",
        ),
        (
            vec!["--path", "cos(t), sin(t), 2", "--t", "1.5:1.6"],
            "--cc",
        ),
        (
            vec![
                "--path",
                "cos(t), sin(t), 2",
                "--t",
                "0:2*pi",
                "--cc",
                "3,4,5,6,7,8",
            ],
            "not proven valid on the whole path",
        ),
        (
            vec![
                "--path",
                "cos(t), sin(t, 2",
                "--t",
                "0:1",
                "--cc",
                "3,4,5,6,7,8",
            ],
            "--path",
        ),
    ] {
        let mut a = vec!["uncertain", ex.as_str()];
        a.extend(args.iter());
        let o = cablerank(&a);
        assert_eq!(o.status.code(), Some(1), "{a:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{a:?}: {}", stderr(&o));
    }
}

/// `--tighten-boxes` raises the proven lower bounds (never below the plain ones' union),
/// every model's real pose is enclosed (no pose-escape model: the ball is enlarged to hold
/// the enclosure), and a bad value names the flag.
#[test]
fn tighten_boxes_and_every_model_enclosed() {
    let ex = example();
    let run = |extra: &[&str]| -> Value {
        let mut args = vec![
            "uncertain",
            &ex,
            "--pose",
            "0,1,2",
            "--cc",
            "3,4,5,6,7,8",
            "--json",
        ];
        args.extend_from_slice(extra);
        let d: Value = serde_json::from_str(&ok(&args)).unwrap();
        d["configurations"][0].clone()
    };
    let plain = run(&[]);
    let tight = run(&["--tighten-boxes", "300"]);
    assert_eq!(tight["verdict"], "robust");
    for k in 0..6 {
        let (a, b) = (&plain["tensions"][k], &tight["tensions"][k]);
        assert!(
            b["lo"].as_f64().unwrap() >= a["lo"].as_f64().unwrap(),
            "{a} {b}"
        );
        assert!(
            b["hi"].as_f64().unwrap() <= a["hi"].as_f64().unwrap() + 1e-12,
            "{a} {b}"
        );
    }
    // the plain verdict (the monotonicity test on the root box) already meets the 10% target
    // on cable 5 (float worst case about 1.017 N), so tightening may add nothing
    assert!(plain["tensions"][2]["lo"].as_f64().unwrap() > 0.9 * 1.017);
    // every model's real pose is enclosed (the direct method): no ball restriction, no
    // pose-escape model, and the ball reported holds the enclosure
    assert_eq!(tight["every_model_enclosed"], true);
    assert!(tight["pose_escape"].is_null());
    for k in 0..3 {
        let r = &tight["rotation_offset"][k];
        let bound = tight["ball_rotation"].as_f64().unwrap();
        assert!(r["lo"].as_f64().unwrap() >= -bound && r["hi"].as_f64().unwrap() <= bound);
    }
    let err = stderr(&cablerank(&[
        "uncertain",
        &ex,
        "--pose",
        "0,1,2",
        "--tighten-boxes",
        "-3",
    ]));
    assert!(err.contains("--tighten-boxes"), "{err}");
}
