//! Bad input at the core level: every case returns an `Err` of the right kind whose message
//! names where the problem is (the file and field, the option, the pose and cable). No panics.

mod common;

use cablerank::criteria::{rank, reach, ReachOptions};
use cablerank::statics::{check_cc, pose_geometry, tensions};
use cablerank::{configurations, Pose, Robot, Rotation};
use std::fmt::Debug;
use std::path::PathBuf;

/// `r` must be an error of kind `kind` whose message contains every needle.
#[track_caller]
fn expect_err<T: Debug>(r: cablerank::Result<T>, kind: &str, needles: &[&str]) -> String {
    let e = match r {
        Ok(v) => panic!("expected a {kind} error, got Ok({v:?})"),
        Err(e) => e,
    };
    let msg = e.to_string();
    assert_eq!(e.kind(), kind, "{msg}");
    for n in needles {
        assert!(msg.contains(n), "message {msg:?} does not mention {n:?}");
    }
    assert!(!msg.contains('\n'), "one line: {msg:?}");
    msg
}

fn tmp_dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("cablerank-bad-input-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Write `text` to a file named `name` in a private temporary directory; its path.
fn write(name: &str, text: &str) -> String {
    let p = tmp_dir().join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

/// A valid 6-cable robot file; each cable is `anchor`, `attachment`.
fn robot_text(cables: &[(&str, &str)]) -> String {
    let mut s = String::from("name = \"six\"\ngravity = 9.81\n\n[platform]\nmass = 2.0\ncenter_of_mass = [0.0, 0.0, 0.1]\n");
    for (a, b) in cables {
        s.push_str(&format!("\n[[cable]]\nanchor = {a}\nattachment = {b}\n"));
    }
    s
}

const SIX: [(&str, &str); 6] = [
    ("[4.0, 0.0, 5.0]", "[0.3, 0.0, 0.0]"),
    ("[2.0, 3.5, 5.0]", "[0.1, 0.3, 0.5]"),
    ("[-2.0, 3.5, 5.0]", "[-0.1, 0.3, 0.0]"),
    ("[-4.0, 0.0, 5.0]", "[-0.3, 0.0, 0.5]"),
    ("[-2.0, -3.5, 5.0]", "[-0.1, -0.3, 0.0]"),
    ("[2.0, -3.5, 5.0]", "[0.1, -0.3, 0.5]"),
];

fn good_text() -> String {
    robot_text(&SIX)
}

#[test]
fn the_base_file_is_good() {
    let p = write("good.toml", &good_text());
    let r = Robot::load(&p).unwrap();
    assert_eq!(r.num_cables(), 6);
    configurations(&r, &Pose::new([0.0, 0.0, 2.0]).unwrap()).unwrap();
}

/// Each case `(file, from, to, needles)`: the good file with its first `from` replaced by
/// `to` is an error of kind `kind` naming the file and every needle.
#[track_caller]
fn expect_edit_errors(kind: &str, cases: &[(&str, &str, &str, &[&str])]) {
    let g = good_text();
    for &(name, from, to, needles) in cases {
        assert!(g.contains(from), "{name}: {from:?} is not in the good file");
        let p = write(name, &g.replacen(from, to, 1));
        let mut all = vec![p.as_str()];
        all.extend_from_slice(needles);
        expect_err(Robot::load(&p), kind, &all);
    }
}

#[test]
fn missing_fields_are_named() {
    let platform = "[platform]\nmass = 2.0\ncenter_of_mass = [0.0, 0.0, 0.1]\n";
    expect_edit_errors(
        "field",
        &[
            (
                "no-mass.toml",
                "mass = 2.0\n",
                "",
                &["platform.mass", "missing"],
            ),
            ("no-platform.toml", platform, "", &["`platform`", "missing"]),
            (
                "no-anchor.toml",
                "anchor = [-2.0, 3.5, 5.0]\n",
                "",
                &["cable[3].anchor", "missing"],
            ),
            (
                "no-attachment.toml",
                "attachment = [0.1, -0.3, 0.5]\n",
                "",
                &["cable[6].attachment", "missing"],
            ),
        ],
    );
    let p = write("no-cable.toml", "name = \"x\"\n[platform]\nmass = 1.0\n");
    expect_err(Robot::load(&p), "field", &[&p, "`cable`", "missing"]);
}

#[test]
fn non_numeric_fields_are_named() {
    let com = "center_of_mass = [0.0, 0.0, 0.1]";
    expect_edit_errors(
        "field",
        &[
            (
                "string-coord.toml",
                "[2.0, 3.5, 5.0]",
                "[2.0, \"three\", 5.0]",
                &["cable[2].anchor[1]", "a number", "three"],
            ),
            (
                "string-mass.toml",
                "mass = 2.0",
                "mass = \"heavy\"",
                &["platform.mass", "a number"],
            ),
            (
                "bool-gravity.toml",
                "gravity = 9.81",
                "gravity = true",
                &["gravity", "a number"],
            ),
            (
                "short-attachment.toml",
                "[-0.3, 0.0, 0.5]",
                "[-0.3, 0.0]",
                &["cable[4].attachment", "3 numbers"],
            ),
            (
                "scalar-com.toml",
                com,
                "center_of_mass = 0.1",
                &["platform.center_of_mass"],
            ),
            (
                "number-name.toml",
                "name = \"six\"",
                "name = 6",
                &["name", "a string"],
            ),
        ],
    );
    let p = write(
        "cable-not-table.toml",
        "cable = [1, 2]\n[platform]\nmass = 1.0\n",
    );
    expect_err(Robot::load(&p), "field", &[&p, "cable[1]"]);
}

#[test]
fn nan_and_infinite_values_are_rejected() {
    let g = good_text();
    for (what, from, to, field) in [
        ("mass", "mass = 2.0", "mass = nan", "platform.mass"),
        ("gravity", "gravity = 9.81", "gravity = inf", "gravity"),
        (
            "com",
            "center_of_mass = [0.0, 0.0, 0.1]",
            "center_of_mass = [0.0, -inf, 0.1]",
            "platform.center_of_mass[1]",
        ),
        (
            "anchor",
            "anchor = [4.0, 0.0, 5.0]",
            "anchor = [+inf, 0.0, 5.0]",
            "cable[1].anchor[0]",
        ),
        (
            "attachment",
            "attachment = [-0.1, -0.3, 0.0]",
            "attachment = [-0.1, -0.3, nan]",
            "cable[5].attachment[2]",
        ),
    ] {
        let p = write(&format!("nonfinite-{what}.toml"), &g.replacen(from, to, 1));
        expect_err(Robot::load(&p), "field", &[&p, field, "finite"]);
    }
    // in memory
    let mut anchors: Vec<[f64; 3]> = (0..6)
        .map(|i| [5.0 * (i as f64).cos(), 5.0 * (i as f64).sin(), 5.0])
        .collect();
    let attachments: Vec<[f64; 3]> = (0..6)
        .map(|i| [0.2 * (i as f64).cos(), 0.2 * (i as f64).sin(), 0.0])
        .collect();
    anchors[3][2] = f64::NAN;
    expect_err(
        Robot::from_arrays(&anchors, &attachments, 1.0, [0.0; 3], 9.81),
        "field",
        &["in memory", "cable[4].anchor[2]", "finite"],
    );
    anchors[3][2] = 5.0;
    expect_err(
        Robot::from_arrays(&anchors, &attachments, f64::INFINITY, [0.0; 3], 9.81),
        "field",
        &["platform.mass", "finite"],
    );
    expect_err(
        Robot::from_arrays(&anchors, &attachments, 1.0, [0.0, f64::NAN, 0.0], 9.81),
        "field",
        &["platform.center_of_mass[1]"],
    );
    expect_err(
        Robot::from_arrays(&anchors, &attachments[..5], 1.0, [0.0; 3], 9.81),
        "field",
        &["attachments", "6 rows"],
    );
    // poses and orientations
    expect_err(
        Pose::new([0.0, f64::NAN, 2.0]),
        "invalid_pose",
        &["position", "finite"],
    );
    expect_err(
        Pose::new([f64::INFINITY, 0.0, 2.0]),
        "invalid_pose",
        &["position", "finite"],
    );
    expect_err(
        Rotation::from_rpy_deg([0.0, 0.0, f64::NAN]),
        "invalid_pose",
        &["rpy", "finite"],
    );
    // a non-finite option
    let robot = Robot::from_arrays(&anchors, &attachments, 1.0, [0.0; 3], 9.81).unwrap();
    let pose = Pose::new([0.0, 0.0, 2.0]).unwrap();
    expect_err(
        rank(
            &robot,
            &pose,
            &ReachOptions {
                tol: f64::NAN,
                ..Default::default()
            },
        ),
        "invalid_argument",
        &["tol: "],
    );
    expect_err(
        rank(
            &robot,
            &pose,
            &ReachOptions {
                max_radius: Some(f64::INFINITY),
                ..Default::default()
            },
        ),
        "invalid_argument",
        &["max_radius: "],
    );
}

#[test]
fn forbidden_values_are_rejected() {
    let g = good_text();
    expect_edit_errors(
        "field",
        &[
            (
                "negative-mass.toml",
                "mass = 2.0",
                "mass = -2.0",
                &["platform.mass", "positive"],
            ),
            (
                "zero-gravity.toml",
                "gravity = 9.81",
                "gravity = 0",
                &["gravity", "positive"],
            ),
        ],
    );
    let robot = Robot::load(&write("good2.toml", &g)).unwrap();
    expect_err(robot.with_mass(-1.0), "field", &["mass", "platform.mass"]);
    expect_err(
        robot.with_mass(f64::NAN),
        "field",
        &["platform.mass", "finite"],
    );
    let mut dup = SIX.to_vec();
    dup.push(SIX[1]);
    let p = write("duplicate.toml", &robot_text(&dup));
    expect_err(Robot::load(&p), "duplicate_cable", &[&p, "cables 2 and 7"]);
}

#[test]
fn syntax_and_io_errors_name_the_file() {
    let p = write("syntax.toml", "[platform\nmass = 1\n");
    expect_err(Robot::load(&p), "syntax", &[&p, "TOML"]);
    let p = write(
        "syntax2.toml",
        &good_text().replace("mass = 2.0", "mass = = 2.0"),
    );
    expect_err(Robot::load(&p), "syntax", &[&p]);
    let p = tmp_dir().join("does-not-exist.toml");
    let p = p.to_str().unwrap();
    expect_err(Robot::load(p), "io", &[p, "cannot read"]);
}

#[test]
fn fewer_than_six_cables() {
    for n in [0usize, 1, 5] {
        let p = write(&format!("cables-{n}.toml"), &robot_text(&SIX[..n]));
        let r = Robot::load(&p);
        if n == 0 {
            // no [[cable]] table at all: the field is missing
            expect_err(r, "field", &[&p, "`cable`"]);
        } else {
            expect_err(
                r,
                "too_few_cables",
                &[&p, "`cable`", "at least 6", &format!("found {n}")],
            );
        }
    }
    let anchors = [[1.0, 0.0, 3.0]; 5]
        .iter()
        .enumerate()
        .map(|(i, a)| [a[0] + i as f64, a[1], a[2]])
        .collect::<Vec<_>>();
    expect_err(
        Robot::from_arrays(&anchors, &[[0.0; 3]; 5], 1.0, [0.0; 3], 9.81),
        "too_few_cables",
        &["in memory", "found 5"],
    );
}

/// Every pose-level entry point must give the same error at `pos`.
#[track_caller]
fn every_entry_point_fails(robot: &Robot, pos: [f64; 3], kind: &str, needles: &[&str]) {
    let pose = Pose::new(pos).unwrap();
    let all: Vec<usize> = (1..=6).collect();
    let opt = ReachOptions::default();
    let m1 = expect_err(pose_geometry(robot, &pose), kind, needles);
    let m2 = expect_err(configurations(robot, &pose), kind, needles);
    let m3 = expect_err(tensions(robot, &pose, &all), kind, needles);
    let m4 = expect_err(rank(robot, &pose, &opt), kind, needles);
    let m5 = expect_err(reach(robot, &pose, &all, &opt), kind, needles);
    assert!(m1 == m2 && m2 == m3 && m3 == m4 && m4 == m5);
}

#[test]
fn attachment_at_its_anchor() {
    // cable 2's attachment (0.1, 0.3, 0.5) at pose (1.9, 3.2, 4.5) is its anchor (2, 3.5, 5)
    let robot = Robot::load(&write("six.toml", &good_text())).unwrap();
    let pos = [1.9, 3.2, 4.5];
    let c = &robot.cables()[1];
    assert_eq!(
        [
            pos[0] + c.attachment[0],
            pos[1] + c.attachment[1],
            pos[2] + c.attachment[2]
        ],
        c.anchor
    );
    every_entry_point_fails(
        &robot,
        pos,
        "attachment_at_anchor",
        &["cable 2", "(1.9, 3.2, 4.5)", "coincides"],
    );
}

#[test]
fn poses_outside_the_frame() {
    let robot = Robot::load(&write("six-frame.toml", &good_text())).unwrap();
    for (pos, coordinate) in [
        ([4.5, 0.0, 2.0], "x = 4.5"),
        ([0.0, -3.6, 2.0], "y = -3.6"),
        ([0.0, 0.0, 5.0], "z = 5"),
        ([0.0, 0.0, 7.5], "z = 7.5"),
    ] {
        let needles = ["pose", "outside the frame", coordinate];
        every_entry_point_fails(&robot, pos, "invalid_pose", &needles);
    }
}

#[test]
fn pose_where_the_robot_is_not_suspended() {
    // all anchors at z = 5 but cable 4's: 2.0; attachments up to z = 0.5
    let mut cables = SIX.to_vec();
    cables[3].0 = "[-4.0, 0.0, 2.0]";
    let robot = Robot::load(&write("low-anchor.toml", &robot_text(&cables))).unwrap();
    // at z = 1.6 the attachment of cable 4 is at 2.1, above its anchor
    every_entry_point_fails(
        &robot,
        [0.0, 0.0, 1.6],
        "not_suspended",
        &["cable 4", "(0, 0, 1.6)", "not suspended"],
    );
    // also when the attachment is level with the anchor
    every_entry_point_fails(&robot, [0.0, 0.0, 1.5], "not_suspended", &["cable 4"]);
    // and it is fine below
    configurations(&robot, &Pose::new([0.0, 0.0, 1.0]).unwrap()).unwrap();
}

#[test]
fn malformed_pose_strings() {
    for s in ["0,1", "0,1,2,3", "", "0;1;2", "0 1 2"] {
        expect_err(
            Pose::parse_position(s, "--pose"),
            "invalid_pose",
            &["--pose", "three comma-separated numbers"],
        );
    }
    // (text, option, needles after the option)
    for (s, option, needles) in [
        ("0,one,2", "--pose", &["coordinate y", "one"][..]),
        ("(0,1,2)", "--pose", &["coordinate x", "(0"]),
        ("0,,2", "--pose", &["coordinate y"]),
        ("x,1,2", "--at", &["coordinate x"]),
        ("0,1,inf", "--pose", &["coordinate z", "finite"]),
        ("nan,1,2", "--pose", &["coordinate x"]),
    ] {
        let mut all = vec![option];
        all.extend_from_slice(needles);
        expect_err(Pose::parse_position(s, option), "invalid_pose", &all);
    }
    assert_eq!(
        Pose::parse_position(" 0.5 , -1e-3,2 ", "--pose").unwrap(),
        [0.5, -1e-3, 2.0]
    );
}

#[test]
fn bad_cable_configurations() {
    let robot = common::example_robot(); // 8 cables
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let opt = ReachOptions::default();
    let cases: [(&[usize], &str); 6] = [
        (&[1, 2, 3, 4, 5], "5 given"),
        (&[1, 2, 3, 4, 5, 6, 7], "7 given"),
        (&[], "0 given"),
        (&[1, 2, 3, 3, 5, 6], "cable 3 is listed twice"),
        (&[0, 1, 2, 3, 4, 5], "cable 0 does not exist"),
        (
            &[1, 2, 3, 4, 5, 9],
            "cable 9 does not exist: cables are numbered 1 to 8",
        ),
    ];
    for (cc, what) in cases {
        expect_err(
            tensions(&robot, &pose, cc),
            "invalid_configuration",
            &["cc", what],
        );
        expect_err(
            reach(&robot, &pose, cc, &opt),
            "invalid_configuration",
            &["cc", what],
        );
        expect_err(
            check_cc(&robot, cc, "--cc"),
            "invalid_configuration",
            &["--cc", what],
        );
    }
    // a bad CC is reported even at a pose that is itself bad (either error is fine, but an
    // error, not a panic)
    let outside = Pose::new([100.0, 0.0, 2.0]).unwrap();
    assert!(tensions(&robot, &outside, &[1, 2, 3, 4, 5, 99]).is_err());
    assert!(reach(&robot, &outside, &[1, 1, 1, 1, 1, 1], &opt).is_err());
}

#[test]
fn bad_reach_options() {
    let robot = common::example_robot();
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    let cc = [3, 4, 5, 6, 7, 8];
    // rank and reach refuse the options alike; rank says what is expected.
    let refused = |opt: &ReachOptions, name: &str, expected: &str| {
        expect_err(
            rank(&robot, &pose, opt),
            "invalid_argument",
            &[name, expected],
        );
        expect_err(reach(&robot, &pose, &cc, opt), "invalid_argument", &[name]);
    };
    for tol in [-1.0, 0.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let opt = ReachOptions {
            tol,
            ..Default::default()
        };
        refused(&opt, "tol: ", "positive tolerance");
    }
    for r in [-1.0, 0.0, f64::NAN] {
        let opt = ReachOptions {
            max_radius: Some(r),
            ..Default::default()
        };
        refused(&opt, "max_radius: ", "positive radius");
    }
    let e = expect_err(
        rank(
            &robot,
            &pose,
            &ReachOptions {
                tol: -1.0,
                ..Default::default()
            },
        ),
        "invalid_argument",
        &["-1"],
    );
    assert!(e.starts_with("tol:"), "{e}");
}
