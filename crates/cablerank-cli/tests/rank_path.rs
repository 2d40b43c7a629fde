//! Integration tests of `cablerank rank` along a path (criterion 1 on a trajectory): the
//! table, the JSON document (`index`, `valid_on_whole_path`, `argmin`, intervals), `--cc`,
//! and usage errors (a pose and a path together, neither).

mod common;
use common::{cablerank, example, ok};
use serde_json::Value;

const ARC: [&str; 4] = ["--path", "cos(t), sin(t), 2", "--t", "0:pi/2"];

#[test]
fn the_arc_json_has_the_index_of_the_ccs_valid_on_the_whole_arc() {
    let v = common::json_ex("rank", &[&ARC[..], &["--json"]].concat());
    let ccs = v["configurations"].as_array().unwrap();
    assert_eq!(ccs.len(), 28);
    let whole = common::where_flag(ccs, "valid_on_whole_path", true);
    assert!(!whole.is_empty());
    for c in &whole {
        let (lo, hi) = (
            c["index"]["lo"].as_f64().unwrap(),
            c["index"]["hi"].as_f64().unwrap(),
        );
        assert!(lo <= hi && hi - lo <= 1e-9, "{c}");
        let t = &c["argmin"]["t"];
        assert!(t["lo"].as_f64().unwrap() <= t["hi"].as_f64().unwrap());
        assert!(c["argmin"]["condition"]["kind"].is_string());
        assert_eq!(c["witness"]["ends"].as_array().unwrap().len(), 2);
    }
    for c in common::where_flag(ccs, "valid_on_whole_path", false) {
        assert!(c["index"].is_null());
        assert!(c["intervals"].is_array());
    }
}

#[test]
fn the_arc_table_and_one_cc() {
    let r = example();
    let out = common::ok_ex("rank", &ARC);
    let rows = [
        "configurations valid on the whole path",
        "valid on part of the path only",
    ];
    common::assert_has_all(&out, &rows);
    let out = common::ok_ex("rank", &[&ARC[..], &["--cc", "8,7,6,5,4,3"]].concat());
    assert!(out.contains("3 4 5 6 7 8"), "{out}");
    // A CC valid on part of the arc only: its intervals, no index.
    let mut args = vec!["rank", &r];
    args.extend(ARC);
    args.extend(["--cc", "1,2,5,6,7,8", "--json"]);
    let v: Value = serde_json::from_str(&ok(&args)).unwrap();
    let c = &v["configurations"][0];
    assert_eq!(c["valid_on_whole_path"], Value::Bool(false));
    assert!(c["index"].is_null() && !c["intervals"].as_array().unwrap().is_empty());
}

#[test]
fn a_pose_and_a_path_together_or_neither_are_usage_errors() {
    let r = example();
    assert_eq!(
        cablerank(&["rank", &r, "--pose", "0,1,2", "--circle", "1,0,2,0.4"])
            .status
            .code(),
        Some(2)
    );
    assert_eq!(cablerank(&["rank", &r]).status.code(), Some(2));
    let o = cablerank(&["rank", &r, "--circle", "1,0,2,0.4", "--cc", "1,2,x"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--cc"));
    let o = cablerank(&["rank", &r, "--circle", "1,0,2,0.4", "--cc", "1,2,3"]);
    assert_eq!(o.status.code(), Some(1));
}

#[test]
fn plan_on_the_circle() {
    let r = example();
    let v: Value = serde_json::from_str(&ok(&[
        "plan",
        &r,
        "--circle",
        "1,0,2,0.4",
        "--slack-margin",
        "0.02",
        "--json",
    ]))
    .unwrap();
    let portions = v["portions"].as_array().unwrap();
    assert!(!portions.is_empty());
    assert_eq!(portions[0]["t"]["lo"].as_f64().unwrap(), 0.0);
    assert_eq!(
        portions.last().unwrap()["t"]["hi"].as_f64().unwrap(),
        f64::from_bits((2.0 * std::f64::consts::PI).to_bits() + 1)
    );
    for p in portions {
        assert_eq!(p["valid_on_whole_portion"], Value::Bool(true));
        assert_eq!(p["slack_cables"].as_array().unwrap().len(), 2);
        for s in p["slack_cables"].as_array().unwrap() {
            assert!(
                (s["command"].as_f64().unwrap() - s["max_length"].as_f64().unwrap() - 0.02).abs()
                    < 1e-12
            );
        }
    }
    assert!(v["index"]["lo"].as_f64().unwrap() > 0.0);
    let out = ok(&["plan", &r, "--path", "cos(t), sin(t), 2", "--t", "0:pi/2"]);
    assert!(
        out.contains("CC schedule of") && out.contains("slack cables"),
        "{out}"
    );
    let o = cablerank(&["plan", &r, "--circle", "1,0,2,0.4", "--slack-margin", "-1"]);
    assert_eq!(o.status.code(), Some(1));
}

#[test]
fn bad_paths_are_clear_errors() {
    let r = example();
    let cases: [(&[&str], &str); 4] = [
        (&["--path", "cos(t), sin(t, 2", "--t", "0:1"], "column"),
        (&["--path", "cos(t), sin(t), 2", "--t", "1:1"], "empty"),
        (&["--segment", "0,0,2; 50,0,2"], "frame"),
        (
            &["--path", "t, 0, 2", "--t", "0:1", "--cc", "1,2,3,4,5,9"],
            "cable 9",
        ),
    ];
    for (args, needle) in cases {
        let mut a = vec!["rank", &r];
        a.extend(args);
        let o = cablerank(&a);
        let err = String::from_utf8_lossy(&o.stderr).into_owned();
        assert_eq!(o.status.code(), Some(1), "{a:?}: {err}");
        assert!(err.contains(needle), "{a:?}: {err}");
    }
}
