//! Issue 11, through the binary: no wrong answer under a budget, no crash or runaway on any
//! input, errors before the work. Each test here failed on the code before the issue (a
//! lost CC, a segfault, an ignored key, a computation done before a bad output path was
//! noticed, a misleading "tangential zero", a runaway), and passes after.

mod common;

use common::{cablerank, example, json, stderr, stdout, tmp};
use serde_json::Value;
use std::process::{Command, Output};

/// Exit code 1, one error naming `flag`, no panic, no signal.
fn refused(o: &Output, flag: &str) -> String {
    let e = stderr(o);
    assert_eq!(
        o.status.code(),
        Some(1),
        "stderr: {}",
        &e[..e.len().min(500)]
    );
    assert!(e.contains(flag), "{}", &e[..e.len().min(500)]);
    assert!(!e.contains("panicked"), "{e}");
    e
}

const ARC: [&str; 4] = ["--path", "cos(t), sin(t), 2", "--t", "0:pi/2"];

fn segments_json(extra: &[&str]) -> Value {
    let r = example();
    let mut args = vec!["segments", r.as_str()];
    args.extend(ARC);
    args.extend(extra);
    args.push("--json");
    json(&args)
}

/// The first case: with 50 boxes, CC [1,2,5,6,7,8] (valid at t = 0, proven by
/// `ccs`) was reported neither valid nor undecided. Now every CC valid somewhere with the
/// full budget is, with any budget, valid somewhere or undecided, and the text says so.
#[test]
fn a_budget_never_turns_a_valid_cc_into_valid_nowhere() {
    let full = segments_json(&[]);
    let valid_full: Vec<Value> = full["configurations"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["valid_somewhere"] == true)
        .map(|c| c["cables"].clone())
        .collect();
    assert!(valid_full.contains(&serde_json::json!([1, 2, 5, 6, 7, 8])));
    for budget in ["1", "7", "50", "100"] {
        let s = segments_json(&["--max-boxes", budget]);
        for c in s["configurations"].as_array().unwrap() {
            if valid_full.contains(&c["cables"]) {
                assert!(
                    c["valid_somewhere"] == true || !c["undecided"].as_array().unwrap().is_empty(),
                    "budget {budget}: {c}"
                );
            }
        }
    }
    let r = example();
    let mut args = vec!["segments", r.as_str()];
    args.extend(ARC);
    args.extend(["--max-boxes", "50"]);
    let out = stdout(&cablerank(&args));
    assert!(out.contains("undecided"), "{out}");
}

/// `--t 0:1000` used to take as long as the 2,000,000-box budget allowed; the time budget
/// ends it with the rest undecided (the reason says which budget).
#[test]
fn the_time_budget_ends_a_long_path_with_an_honest_undecided() {
    let s = common::json_ex(
        "segments",
        &[
            "--path",
            "cos(t), sin(t), 2",
            "--t",
            "0:1000",
            "--tol",
            "1e-8",
            "--time-limit",
            "0.3",
            "--json",
        ],
    );
    let r = example();
    let reasons: Vec<String> = s["configurations"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|c| c["undecided"].as_array().unwrap().clone())
        .map(|u| u["reason"].as_str().unwrap().to_string())
        .collect();
    assert!(
        reasons.iter().any(|r| r.contains("budget ran out")),
        "{reasons:?}"
    );
    let o = cablerank(&[
        "segments",
        &r,
        "--path",
        "t, 0, 2",
        "--t",
        "0:1",
        "--time-limit",
        "0",
    ]);
    refused(&o, "--time-limit");
}

/// Deep nesting used to overflow the stack (a segfault).
#[test]
fn deep_nesting_is_refused_with_a_clear_error() {
    let r = example();
    let parens = format!("{}t{}", "(".repeat(10_000), ")".repeat(10_000));
    let minus = format!("{}t", "-".repeat(100_000));
    let sines = format!("{}t{}", "sin(".repeat(20_000), ")".repeat(20_000));
    let powers = vec!["t"; 5_000].join("^");
    for e in [&parens, &minus, &sines, &powers] {
        let path = format!("{e}, 0, 2");
        let o = cablerank(&["segments", &r, "--path", &path, "--t", "0:1"]);
        let msg = refused(&o, "--path");
        assert!(msg.contains("deep"), "{}", &msg[..msg.len().min(300)]);
        let range = format!("0:{}", e.replace('t', "1"));
        let o = cablerank(&["segments", &r, "--path", "t, 0, 2", "--t", &range]);
        refused(&o, "--t");
        let surface = format!("u, {}, 2", e.replace('t', "v"));
        let o = cablerank(&[
            "rank",
            &r,
            "--surface",
            &surface,
            "--u",
            "0:1",
            "--v",
            "0:1",
        ]);
        refused(&o, "--surface");
    }
}

/// Unknown keys used to be ignored, their defaults taking their place.
#[test]
fn unknown_keys_in_the_robot_file_are_errors() {
    let text = std::fs::read_to_string(example()).unwrap();
    for (from, to, key, near) in [
        (
            "[platform]\n",
            "[platform]\ncentre_of_mass = [0.3, 0, 0]\n",
            "platform.centre_of_mass",
            "center_of_mass",
        ),
        ("mass = 1.0", "masss = 1.0", "platform.masss", "mass"),
        ("[platform]", "gravty = 3\n[platform]", "gravty", "gravity"),
    ] {
        assert!(text.contains(from), "{from}");
        let f = tmp(&format!("{}.toml", key.replace('.', "_")));
        std::fs::write(&f, text.replacen(from, to, 1)).unwrap();
        let o = cablerank(&["ccs", f.to_str().unwrap(), "--pose", "0,1,2"]);
        let e = refused(&o, key);
        assert!(e.contains(&format!("did you mean `{near}`")), "{e}");
    }
}

/// Output paths are checked before the work: a missing directory used to lose it, and
/// `import -o` printed "imported" before failing.
#[test]
fn output_paths_are_checked_before_computing() {
    let r = example();
    let missing = tmp("no/such/dir");
    let html = missing.join("r.html");
    let report_to = |out: &str| cablerank(&["report", &r, "--pose", "0,1,2", "-o", out]);
    let o = report_to(html.to_str().unwrap());
    let e = refused(&o, "--output");
    assert!(e.contains("does not exist"), "{e}");
    let svg = missing.join("p.svg");
    for command in ["rank", "segments"] {
        let mut args = vec![command, r.as_str()];
        args.extend(ARC);
        args.extend(["--plot", svg.to_str().unwrap()]);
        refused(&cablerank(&args), "--plot");
    }
    // import -o: no "imported" line before the error.
    let w = common::shared_dir().join("data/imports/wirex/CoGiRo.wcrfx");
    let wcrfx = w.exists().then_some(w);
    if let Some(w) = wcrfx {
        let toml = missing.join("x.toml");
        let o = cablerank(&["import", w.to_str().unwrap(), "-o", toml.to_str().unwrap()]);
        let e = refused(&o, "-o");
        assert!(!e.contains("imported"), "{e}");
    }
    // A directory as the output file.
    let dir = std::env::temp_dir();
    let o = report_to(dir.join(".").join("").to_str().unwrap());
    assert_eq!(o.status.code(), Some(1));
}

/// `--tol 1e300` and `1e-300` used to end in a "tangential zero" message.
#[test]
fn the_tolerance_range_is_checked_first() {
    let r = example();
    for tol in ["1e300", "1e-300"] {
        let e = refused(
            &cablerank(&["rank", &r, "--pose", "0,1,2", "--tol", tol]),
            "--tol",
        );
        assert!(!e.contains("tangential"), "{e}");
        let mut args = vec!["segments", r.as_str()];
        args.extend(ARC);
        args.extend(["--tol", tol]);
        let e = refused(&cablerank(&args), "--tol");
        assert!(!e.contains("tangential"), "{e}");
        let mut args = vec!["rank", r.as_str()];
        args.extend(ARC);
        args.extend(["--tol", tol]);
        refused(&cablerank(&args), "--tol");
    }
}

/// `--segment` with two equal points used to blame `--polyline`.
#[test]
fn a_segment_with_equal_points_blames_segment() {
    let r = example();
    let o = cablerank(&["segments", &r, "--segment", "0,1,2; 0,1,2"]);
    let e = refused(&o, "--segment");
    assert!(!e.contains("--polyline"), "{e}");
}

/// A robot file with `m` cables on a circle of anchors (a suspended robot).
fn many_cables(m: usize) -> String {
    let mut s = String::from("name = \"many\"\n[platform]\nmass = 1\n");
    for i in 0..m {
        let a = 2.0 * std::f64::consts::PI * i as f64 / m as f64;
        let b = a + 0.1;
        s.push_str(&format!(
            "[[cable]]\nanchor = [{}, {}, {}]\nattachment = [{}, {}, {}]\n",
            5.0 * a.cos(),
            5.0 * a.sin(),
            5.0 + 0.01 * i as f64,
            0.3 * b.cos(),
            0.3 * b.sin(),
            if i % 2 == 0 { 0.0 } else { 0.1 },
        ));
    }
    s
}

/// A robot of 1,000 cables used to grow by 400 MB/s, one of 40 to run past a minute: the
/// number of CCs is checked before the enumeration, and the error says the cap.
#[test]
fn too_many_cables_are_refused_before_the_enumeration() {
    for m in [21, 40, 1000] {
        let f = tmp(&format!("many{m}.toml"));
        std::fs::write(&f, many_cables(m)).unwrap();
        let f = f.to_str().unwrap();
        for args in [
            vec!["ccs", f, "--pose", "0,0,2"],
            vec!["rank", f, "--pose", "0,0,2"],
            vec!["segments", f, "--path", "0.1*t, 0, 2", "--t", "0:1"],
        ] {
            let e = refused(&cablerank(&args), "cables");
            assert!(e.contains("38760"), "{e}");
        }
    }
    // 20 cables are still enumerated (C(20, 6) = 38760 CCs).
    let f = tmp("many20.toml");
    std::fs::write(&f, many_cables(20)).unwrap();
    let o = cablerank(&["ccs", f.to_str().unwrap(), "--pose", "0,0,2", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

/// A TOML parse error on a 200 kB line used to quote the whole line.
#[test]
fn a_syntax_error_on_a_huge_line_is_clipped() {
    let f = tmp("long.toml");
    std::fs::write(&f, format!("name = \"{}\" @\n", "x".repeat(200_000))).unwrap();
    let o = cablerank(&["ccs", f.to_str().unwrap(), "--pose", "0,1,2"]);
    let e = refused(&o, "TOML");
    assert!(e.len() < 2_000, "{} bytes", e.len());
}

/// Under an address-space limit of 4 GB, no command crashes on big inputs: it refuses or
/// finishes (the shell's `ulimit -v`, in kB).
#[test]
fn under_a_4_gb_address_space_limit_nothing_crashes() {
    let bin = env!("CARGO_BIN_EXE_cablerank");
    let r = example();
    let big = tmp("big1000.toml");
    std::fs::write(&big, many_cables(1000)).unwrap();
    let long = tmp("biglong.toml");
    std::fs::write(&long, format!("name = \"{}\" @\n", "x".repeat(200_000))).unwrap();
    let deep = format!("{}t{}, 0, 2", "(".repeat(30_000), ")".repeat(30_000));
    let (big, long) = (big.to_str().unwrap(), long.to_str().unwrap());
    let arc = ["--path", "cos(t), sin(t), 2", "--t"];
    let cases: Vec<Vec<&str>> = vec![
        vec!["ccs", big, "--pose", "0,0,2"],
        vec!["rank", big, "--pose", "0,0,2"],
        vec!["ccs", long, "--pose", "0,1,2"],
        vec!["segments", &r, "--path", &deep, "--t", "0:1"],
        [&["segments", &r][..], &arc, &["0:1e300"]].concat(),
        [&["plan", &r][..], &arc, &["0:1e300"]].concat(),
        [
            &["segments", &r][..],
            &arc,
            &["0:pi/2", "--max-boxes", "50"],
        ]
        .concat(),
    ];
    for args in cases {
        let o = Command::new("sh")
            .arg("-c")
            .arg("ulimit -v 4000000 && exec \"$0\" \"$@\"")
            .arg(bin)
            .args(&args)
            .output()
            .unwrap();
        let code = o.status.code();
        assert!(
            code == Some(0) || code == Some(1),
            "{:?}: {:?} {}",
            &args[..2],
            o.status,
            &stderr(&o)[..stderr(&o).len().min(300)]
        );
        assert!(!stderr(&o).contains("panicked"), "{}", stderr(&o));
    }
}

/// Options accepted but ignored in some combination (the audit after `rank --circle --tilt`):
/// each is refused, naming the option, before any work; the combination where the option
/// does apply is still accepted.
#[test]
fn options_that_would_be_ignored_are_refused() {
    let r = example();
    let lengths = ["--lengths", "1,1,1,1,1,1,1,1", "--max-boxes", "100"];
    let fk = |extra: &[&str]| {
        let mut a = vec!["fk", r.as_str()];
        a.extend(lengths);
        a.extend(extra);
        cablerank(&a)
    };
    for (extra, flag) in [
        (vec!["--cc", "1,2,3,4,5,6"], "--cc"),
        (vec!["--slack", "0.1"], "--slack"),
        (vec!["--rpy", "10,0,0"], "--rpy"),
    ] {
        refused(&fk(&extra), flag);
    }
    // --rpy centres --max-rotation: accepted with it. (Without --cc, `uncertain` computes
    // every valid CC's margin: --max-scale and --scale-tol apply there, not tested here.)
    let o = fk(&["--rpy", "10,0,0", "--max-rotation", "0.1"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let at = ["--pose", "0,1,2"];
    for (cmd, extra, flag) in [
        (
            "subcc",
            vec!["--safe-radius-cap", "0.05"],
            "--safe-radius-cap",
        ),
        (
            "subcc",
            vec!["--safe-radius-tol", "1e-2"],
            "--safe-radius-tol",
        ),
        (
            "uncertain",
            vec!["--scale-tol", "0.1", "--cc", "3,4,5,6,7,8"],
            "--scale-tol",
        ),
        (
            "uncertain",
            vec!["--scale-tol", "0.1", "--circle", "0,1,2,0.1"],
            "--scale-tol",
        ),
        (
            "rank",
            vec!["--tilt", "0.035", "--index-only"],
            "--index-only",
        ),
        (
            "rank",
            vec!["--rotation-index", "--index-only"],
            "--index-only",
        ),
        ("rank", vec!["--rotation-index", "--tol", "1e-3"], "--tol"),
        (
            "rank",
            vec!["--rotation-index", "--max-radius", "0.5"],
            "--max-radius",
        ),
    ] {
        let mut a = vec![cmd, r.as_str()];
        if !extra.contains(&"--circle") {
            a.extend(at);
        }
        a.extend(&extra);
        let t = std::time::Instant::now();
        refused(&cablerank(&a), flag);
        assert!(
            t.elapsed().as_secs_f64() < 5.0,
            "{cmd} {extra:?}: refused late"
        );
    }
}
