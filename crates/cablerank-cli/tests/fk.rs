//! `cablerank fk`: the JSON document of a complete restricted search of the paper's case
//! (the fields the issue asks for, the lengths from `--from-pose` checked against the
//! anchors and attachments), and bad input (exit code 1, the option named).

mod common;
use common::{cablerank, example, json_ex, stderr, stdout, u64s};
use serde_json::Value;

/// The paper's case searched within 0.05 m and 0.1 rad of the pose.
const NEAR_THE_POSE: [&str; 8] = [
    "--from-pose",
    "0,1,2",
    "--cc",
    "3,4,5,6,7,8",
    "--region",
    "-0.05:0.05,0.95:1.05,1.95:2.05",
    "--max-rotation",
    "0.1",
];

#[test]
fn json_of_the_paper_case_near_the_pose() {
    let v = json_ex("fk", &[&NEAR_THE_POSE[..], &["--json"]].concat());
    let ex = example();
    assert_eq!(v["complete"], Value::Bool(true), "{v}");
    let eqs = v["equilibria"].as_array().unwrap();
    assert_eq!(eqs.len(), 1);
    let e = &eqs[0];
    let taut = u64s(&e["taut"]);
    assert_eq!(taut, vec![3, 4, 5, 6, 7, 8]);
    assert_eq!(e["stability"], "stable");
    for (k, want) in [0.0, 1.0, 2.0].iter().enumerate() {
        let p = &e["position"][k];
        assert!(
            p["lo"].as_f64().unwrap() <= want + 1e-9 && p["hi"].as_f64().unwrap() >= want - 1e-9
        );
    }
    assert_eq!(e["rpy_deg"].as_array().unwrap().len(), 3);
    assert!(e["tensions"]
        .as_array()
        .unwrap()
        .iter()
        .all(|t| t["lo"].as_f64().unwrap() > 0.0));
    assert!(v["undecided"].as_array().unwrap().is_empty());
    // the lengths: cables 3..8 at the pose, 1 and 2 five centimetres longer (recomputed here)
    let robot = cablerank::Robot::load(&ex).unwrap();
    let lengths = v["lengths"].as_array().unwrap();
    for (i, c) in robot.cables().iter().enumerate() {
        let (a, b) = (c.anchor, c.attachment);
        let p = [0.0, 1.0, 2.0];
        let d: f64 = (0..3)
            .map(|k| (p[k] + b[k] - a[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        let want = if i < 2 { d + 0.05 } else { d };
        assert!(
            (lengths[i].as_f64().unwrap() - want).abs() < 1e-12,
            "cable {}",
            i + 1
        );
    }
}

#[test]
fn bad_input_names_the_flag() {
    let ex = example();
    for (args, flag) in [
        (vec!["fk", ex.as_str(), "--lengths", "1,2,3"], "--lengths"),
        (vec!["fk", ex.as_str(), "--from-pose", "0,1,2"], "--cc"),
        (
            vec![
                "fk",
                ex.as_str(),
                "--lengths",
                "9,9,9,9,9,9,9,9",
                "--region",
                "0:1,0:1",
            ],
            "--region",
        ),
        (
            vec![
                "fk",
                ex.as_str(),
                "--lengths",
                "9,9,9,9,9,9,9,9",
                "--time-limit",
                "-3",
            ],
            "--time-limit",
        ),
        (
            vec![
                "fk",
                ex.as_str(),
                "--lengths",
                "9,9,9,9,9,9,9,9",
                "--geometric",
            ],
            "--region",
        ),
    ] {
        let o = cablerank(&args);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stdout(&o));
        assert!(stderr(&o).contains(flag), "{args:?}: {}", stderr(&o));
    }
}

/// `fk --plot FILE.svg`: one view per equilibrium of the JSON, its taut cables drawn solid
/// and the others dashed, the title naming the taut set and the stability; refused with
/// `--geometric` and for a name that is neither .svg nor .png (before any work).
#[test]
fn plot_draws_each_equilibrium_with_its_taut_cables() {
    let ex = example();
    let file = common::tmp("fk-plot.svg");
    let f = file.to_str().unwrap();
    let args = [
        &["fk", ex.as_str()][..],
        &NEAR_THE_POSE[..],
        &["--json", "--plot", f],
    ]
    .concat();
    let o = cablerank(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let eqs = v["equilibria"].as_array().unwrap();
    let svg = std::fs::read_to_string(&file).unwrap();
    let taut: usize = eqs
        .iter()
        .map(|e| e["taut"].as_array().unwrap().len())
        .sum();
    assert_eq!(svg.matches("class=\"cable taut\"").count(), taut);
    assert_eq!(
        svg.matches("class=\"cable slack\"").count(),
        eqs.len() * 8 - taut
    );
    for e in eqs {
        let name: Vec<String> = u64s(&e["taut"]).iter().map(|c| c.to_string()).collect();
        let title = format!(
            "taut {}: {}",
            name.join(" "),
            e["stability"].as_str().unwrap()
        );
        assert!(svg.contains(&title), "{title}");
    }
    for (extra, needle) in [
        (vec!["--plot", "x.pdf"], "--plot"),
        (vec!["--geometric", "--plot", f], "--plot"),
    ] {
        let mut a = vec![
            "fk",
            ex.as_str(),
            "--lengths",
            "9,9,9,9,9,9,9,9",
            "--region",
            "-1:1,0:2,1:3",
        ];
        a.extend(extra);
        let o = cablerank(&a);
        assert_eq!(o.status.code(), Some(1));
        assert!(stderr(&o).contains(needle), "{}", stderr(&o));
    }
}
