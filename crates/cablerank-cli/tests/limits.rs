//! `--tension-min` / `--tension-max`, `--tilt` and `--rotation-index` on the command line:
//! the JSON against the robot file's own limits and the unlimited run, and the errors.

mod common;

use common::{cablerank, example, json, json_ex, ok, stderr};

/// The pose of the paper with the limits 0.5 N and 8 N, then `extra`.
fn limited<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut v = vec![
        "--pose",
        "0,1,2",
        "--tension-min",
        "0.5",
        "--tension-max",
        "8",
    ];
    v.extend_from_slice(extra);
    v
}

#[test]
fn options_and_file_limits_agree_and_name_the_limit() {
    let by_option = json_ex("rank", &limited(&["--json", "--index-only"]));
    let ex = example();
    // the same limits in the robot file: [tension] min, max
    let text = std::fs::read_to_string(&ex).unwrap();
    let with_table = text.replacen(
        "[platform]",
        "[tension]\nmin = 0.5\nmax = 8\n\n[platform]",
        1,
    );
    let dir = std::env::temp_dir().join(format!("cablerank-limits-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("limited.toml");
    std::fs::write(&file, with_table).unwrap();
    let by_file = json(&[
        "rank",
        file.to_str().unwrap(),
        "--pose",
        "0,1,2",
        "--json",
        "--index-only",
    ]);
    assert_eq!(by_option["configurations"], by_file["configurations"]);
    let confs = by_option["configurations"].as_array().unwrap();
    assert!(!confs.is_empty());
    let mut maxes = 0;
    for c in confs {
        for k in c["conditions"].as_array().unwrap() {
            if k["kind"] == "tension" {
                let l = k["limit"].as_str().unwrap();
                let v = k["limit_value"].as_f64().unwrap();
                assert!((l == "min" && v == 0.5) || (l == "max" && v == 8.0), "{k}");
                maxes += (l == "max") as usize;
            }
        }
    }
    assert_eq!(maxes, 6 * confs.len());
    // ccs: an invalid CC names the cable and the limit
    let ccs = json_ex("ccs", &limited(&["--json"]));
    let c = ccs["configurations"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["cables"] == serde_json::json!([1, 3, 4, 5, 6, 8]))
        .unwrap();
    assert_eq!(c["status"], "invalid");
    assert_eq!(
        c["violation"],
        serde_json::json!({"cable": 4, "limit": "max"})
    );
    let t4 = c["tensions"][2]["lo"].as_f64().unwrap();
    assert!(t4 > 8.0);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn zero_limits_print_the_unlimited_table() {
    let ex = example();
    let plain = ok(&["rank", &ex, "--pose", "0,1,2"]);
    let zero = ok(&[
        "rank",
        &ex,
        "--pose",
        "0,1,2",
        "--tension-min",
        "0",
        "--tension-max",
        "inf",
    ]);
    assert_eq!(plain, zero);
}

#[test]
fn tilt_along_a_path_or_a_surface_is_computed() {
    let ex = example();
    for (place, cc) in [
        (["--circle", "1,0,2,0.4"], "1,2,5,6,7,8"),
        (["--disk", "1,0,2,0.4"], "3,4,5,6,7,8"),
    ] {
        let a = [
            "rank",
            &ex,
            place[0],
            place[1],
            "--cc",
            cc,
            "--tilt",
            "0.002",
            "--max-boxes",
            "400",
            "--json",
        ];
        let j = json(&a);
        assert_eq!(j["tilt"], 0.002, "{a:?}");
        let c = &j["configurations"][0];
        let t = &c["tilt"];
        assert_eq!(t["theta"], 0.002, "{a:?}: {t}");
        let (lo, hi) = (
            t["index"]["lo"].as_f64().unwrap(),
            t["index"]["hi"].as_f64().unwrap(),
        );
        // below the carrier's own index, with a witness: an orientation and a segment
        assert!(
            lo <= hi && hi <= c["index"]["hi"].as_f64().unwrap(),
            "{a:?}: {t}"
        );
        let w = &t["witness"];
        assert!(
            w["q"].is_array() && w["angle"].as_f64().unwrap() <= 0.002,
            "{w}"
        );
        assert_eq!(w["ends"].as_array().unwrap().len(), 2, "{w}");
        assert!(w["condition"].is_object(), "{w}");
        // the table has the column
        let o = cablerank(&a[..a.len() - 1]);
        assert_eq!(o.status.code(), Some(0));
        assert!(String::from_utf8_lossy(&o.stdout).contains("r(theta = 0.002) (m)"));
    }
}

#[test]
fn rotation_index_along_a_path_or_a_surface_is_refused_not_dropped() {
    let ex = example();
    for place in [["--circle", "1,0,2,0.4"], ["--disk", "1,0,2,0.4"]] {
        let a = vec!["rank", ex.as_str(), place[0], place[1], "--rotation-index"];
        let o = cablerank(&a);
        assert_eq!(o.status.code(), Some(1), "{a:?}");
        let e = stderr(&o);
        assert!(
            e.contains("--rotation-index") && e.contains("at a pose"),
            "{a:?}: {e}"
        );
    }
}

#[test]
fn bad_limits_name_the_flag() {
    let ex = example();
    for (args, flag) in [
        (vec!["--tension-min", "-1"], "--tension-min"),
        (vec!["--tension-min", "abc"], "--tension-min"),
        (
            vec!["--tension-min", "9", "--tension-max", "8"],
            "--tension-max",
        ),
        (vec!["--tilt", "-0.1"], "--tilt"),
    ] {
        let mut a = vec!["rank", ex.as_str(), "--pose", "0,1,2"];
        a.extend(args);
        let o = cablerank(&a);
        assert_eq!(o.status.code(), Some(1), "{a:?}");
        assert!(stderr(&o).contains(flag), "{a:?}: {}", stderr(&o));
    }
}

#[test]
fn tilt_zero_is_the_index() {
    let ex = example();
    let r = json(&["rank", &ex, "--pose", "0,1,2", "--json"]);
    let t = json(&["rank", &ex, "--pose", "0,1,2", "--tilt", "0", "--json"]);
    for c in r["configurations"].as_array().unwrap() {
        let tc = t["tilt"]
            .as_array()
            .unwrap()
            .iter()
            .find(|x| x["cables"] == c["cables"])
            .unwrap();
        let (lo, hi) = (
            c["index"]["lo"].as_f64().unwrap(),
            c["index"]["hi"].as_f64().unwrap(),
        );
        let (tl, th) = (
            tc["index"]["lo"].as_f64().unwrap(),
            tc["index"]["hi"].as_f64().unwrap(),
        );
        assert!(tl <= hi && lo <= th && (th - hi).abs() < 1e-6, "{c} {tc}");
    }
}

/// Along a path: `segments`, `rank --path` and `plan` take the limits; 0 and none print
/// exactly the unlimited output, and with limits every interval end names its limit.
#[test]
fn limits_along_a_path() {
    let ex = example();
    let arc = ["--path", "cos(t), sin(t), 2", "--t", "0:pi/2"];
    let zero = ["--tension-min", "0", "--tension-max", "inf"];
    for cmd in ["segments", "rank"] {
        let mut plain = vec![cmd, &ex];
        plain.extend(arc);
        let mut explicit = plain.clone();
        explicit.extend(zero);
        assert_eq!(ok(&plain), ok(&explicit), "{cmd}");
    }
    let mut args = vec!["segments", &ex];
    args.extend(arc);
    args.extend(["--tension-min", "0.5", "--tension-max", "8", "--json"]);
    let s = json(&args);
    let maxes = s["configurations"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|c| c["intervals"].as_array().unwrap().clone())
        .flat_map(|i| [i["start"].clone(), i["end"].clone()])
        .flat_map(|e| e["conditions"].as_array().unwrap().clone())
        .inspect(|k| {
            // every tension condition names its limit and its value, as at a pose
            let v = k["limit_value"].as_f64();
            assert!(
                (k["limit"] == "min" && v == Some(0.5)) || (k["limit"] == "max" && v == Some(8.0)),
                "{k}"
            );
        })
        .filter(|k| k["limit"] == "max")
        .count();
    assert!(maxes >= 3, "{maxes}");
    let plan = ok(&[
        "plan",
        &ex,
        "--circle",
        "1,0,2,0.4",
        "--tension-min",
        "0.5",
        "--tension-max",
        "8",
    ]);
    assert!(plan.contains("3 4 5 6 7 8"), "{plan}");
}

/// With limits no CC meets at the pose (a 1 kg platform cannot load a cable to 100 N), the
/// tilt table still names the tilt asked and says that no CC is valid (it printed theta = 0,
/// read off the first CC, when there was none).
#[test]
fn tilt_with_no_valid_cc_names_the_tilt() {
    for tilt in ["0.02", "0.035"] {
        let out = common::ok_ex(
            "rank",
            &["--pose", "0,1,2", "--tension-min", "100", "--tilt", tilt],
        );
        assert!(out.contains(&format!("theta = {tilt} rad")), "{out}");
        assert!(out.contains("no configuration is proven valid"), "{out}");
        let j = json_ex(
            "rank",
            &[
                "--pose",
                "0,1,2",
                "--tension-min",
                "100",
                "--tilt",
                tilt,
                "--json",
            ],
        );
        assert_eq!(j["tilt"].as_array().map(Vec::len), Some(0), "{j}");
    }
    let out = common::ok_ex(
        "rank",
        &[
            "--pose",
            "0,1,2",
            "--tension-min",
            "100",
            "--rotation-index",
        ],
    );
    assert!(out.contains("no configuration is proven valid"), "{out}");
}

/// Criteria 2 and 3, the map and the report take `--tension-min` / `--tension-max`: limits 0
/// and none change no output of `subcc` and `uncertain`; a maximum below the largest tension
/// a model of the bounds reaches (read off the unlimited run, not a constant) makes the CC not
/// robust or undecided, never robust; the map and the report state the limits.
#[test]
fn criteria_2_and_3_the_map_and_the_report_take_limits() {
    let unc = common::PAPER_UNCERTAIN;
    let zero = ["--tension-min", "0", "--tension-max", "inf"];
    let strip = |mut j: serde_json::Value| {
        // timings differ between runs
        for c in j["configurations"].as_array_mut().unwrap() {
            c.as_object_mut().unwrap().remove("seconds");
        }
        j
    };
    let plain = strip(json_ex("uncertain", &unc));
    let with_zero = strip(json_ex("uncertain", &[&unc[..], &zero[..]].concat()));
    assert_eq!(plain, with_zero);
    let sub = ["--pose", "0,1,2", "--cc", "3,4,5,6,7,8", "--json"];
    let a = json_ex("subcc", &sub);
    let b = json_ex("subcc", &[&sub[..], &zero[..]].concat());
    let verdicts = |j: &serde_json::Value| -> Vec<String> {
        j["configurations"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["verdict"].to_string())
            .collect()
    };
    assert_eq!(verdicts(&a), verdicts(&b));
    // the largest tension enclosure's upper end, and the nominal tension of that cable
    let cc = &plain["configurations"][0];
    let tau = cc["tensions"].as_array().unwrap();
    let (k, hi) = tau
        .iter()
        .enumerate()
        .map(|(k, t)| (k, t["hi"].as_f64().unwrap()))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    let ccs = json_ex("ccs", &["--pose", "0,1,2", "--json"]);
    let nominal = ccs["configurations"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["cables"] == serde_json::json!([3, 4, 5, 6, 7, 8]))
        .unwrap()["tensions"][k]["hi"]
        .as_f64()
        .unwrap();
    assert!(nominal < hi);
    let max = format!("{}", 0.5 * (nominal + hi));
    let r = json_ex(
        "uncertain",
        &[&unc[..], &["--tension-max", &max][..]].concat(),
    );
    let c = &r["configurations"][0];
    assert_ne!(c["verdict"], "robust", "{c}");
    if c["verdict"] == "not_robust" {
        assert!(
            c["reason"].as_str().unwrap().contains("above its maximum"),
            "{c}"
        );
    }
    assert!(r["robot"]["tension_limits"][k + 2][1].as_f64().is_some());
    // subcc and the map print the limits
    let s = common::ok_ex(
        "subcc",
        &[
            "--pose",
            "0,1,2",
            "--cc",
            "3,4,5,6,7,8",
            "--tension-min",
            "0.5",
        ],
    );
    assert!(s.contains("tension limits (N): >= 0.5"), "{s}");
    let m = common::ok_ex(
        "map",
        &[
            "--x",
            "-1:1:3",
            "--y",
            "0:2:3",
            "--z",
            "2",
            "--tension-min",
            "0.5",
            "--tension-max",
            "8",
        ],
    );
    let m0 = common::ok_ex("map", &["--x", "-1:1:3", "--y", "0:2:3", "--z", "2"]);
    assert_ne!(m, m0, "the limits change the map");
    let dir = std::env::temp_dir().join(format!("cablerank-limits-report-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("r.html");
    common::ok_ex("report", &limited(&["-o", out.to_str().unwrap()]));
    let html = std::fs::read_to_string(&out).unwrap();
    assert!(html.contains("tension limits (N): [0.5, 8] for every cable"));
}
