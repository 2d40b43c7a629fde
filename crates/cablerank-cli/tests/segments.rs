//! Integration tests of `cablerank segments` (validity intervals along a path): the table,
//! the JSON document, the shapes, and bad input (exit code 1 with a message naming the
//! option and, for a syntax error, the column).

mod common;
use common::{cablerank, example, ok, ok_ex};
use serde_json::Value;

fn bad(args: &[&str]) -> String {
    common::stderr(&common::run_expect(args, 1))
}

#[test]
fn the_arc_table_lists_the_ccs_valid_somewhere() {
    let out = ok_ex(
        "segments",
        &["--path", "cos(t), sin(t), 2", "--t", "0:pi/2"],
    );
    assert!(
        out.contains("10 of 28 cable configurations valid somewhere, 18 valid nowhere"),
        "{out}"
    );
    assert!(out.contains("CC           valid from t      to t"), "{out}");
    // Valid on the whole arc.
    assert!(
        out.lines()
            .any(|l| l.starts_with("3 4 5 6 7 8  0 ") && l.ends_with("1.5707963267948966")),
        "{out}"
    );
    // A stretch ending where the tension of cable 3 vanishes.
    assert!(out.contains("0.6485649274 (3)"), "{out}");
}

#[test]
fn json_has_every_cc_with_enclosed_ends() {
    let r = example();
    let v: Value =
        serde_json::from_str(&ok(&["segments", &r, "--circle", "1,0,2,0.4", "--json"])).unwrap();
    let ccs = v["configurations"].as_array().unwrap();
    assert_eq!(ccs.len(), 28);
    assert_eq!(
        v["path"]["t"][1].as_f64().unwrap(),
        f64::from_bits((2.0 * std::f64::consts::PI).to_bits() + 1)
    );
    let mut valid = 0;
    for c in ccs {
        assert_eq!(c["cables"].as_array().unwrap().len(), 6);
        for i in c["intervals"].as_array().unwrap() {
            valid += 1;
            for end in ["start", "end"] {
                let (lo, hi) = (
                    i[end]["lo"].as_f64().unwrap(),
                    i[end]["hi"].as_f64().unwrap(),
                );
                assert!(lo <= hi && hi - lo <= 1e-10, "{i}");
            }
        }
        for x in c["crossings"].as_array().unwrap() {
            assert!(x["hi"].as_f64().unwrap() - x["lo"].as_f64().unwrap() <= 1e-10);
        }
    }
    assert!(valid > 0);
}

#[test]
fn shapes_are_accepted() {
    let r = example();
    ok(&["segments", &r, "--segment", "-1,-1,1.5; 1,1,2.5"]);
    ok(&["segments", &r, "--polyline", "-1,-1,1.5; 1,1,2.5; 2,0,2"]);
    ok(&[
        "segments",
        &r,
        "--spline",
        "-1,-1,1.5; 1,1,2.5; 2,0,2",
        "--tol",
        "1e-8",
    ]);
    ok(&[
        "segments",
        &r,
        "--circle",
        "1,0,2,0.4",
        "--t",
        "0:pi",
        "--rpy",
        "0,0,5",
    ]);
}

#[test]
fn bad_input_exits_with_1_and_names_the_problem() {
    let r = example();
    let e = bad(&["segments", &r, "--path", "cos(t), sin(t)*, 2", "--t", "0:1"]);
    assert_eq!(
        e.trim(),
        "cablerank: error: --path: column 16: expected an expression after '*', found ','"
    );
    let e = bad(&["segments", &r, "--path", "cos(t), sin(t), 2", "--t", "pi:0"]);
    assert!(e.contains("--t: the range \"pi:0\" is empty"), "{e}");
    let e = bad(&["segments", &r, "--path", "10*cos(t), 0, 2", "--t", "0:1"]);
    assert!(
        e.contains("the path leaves the robot's frame at t = "),
        "{e}"
    );
    let e = bad(&["segments", &r, "--segment", "0,-5,2; 4,-5,2"]);
    assert!(
        e.contains("no cable configuration is valid anywhere on this path"),
        "{e}"
    );
    let e = bad(&["segments", &r, "--circle", "1,0,2", "--json"]);
    assert!(e.contains("--circle: expected cx,cy,cz,r"), "{e}");
    let e = bad(&[
        "segments", &r, "--path", "t, 0, 2", "--t", "0:1", "--tol", "-1",
    ]);
    assert!(e.contains("--tol"), "{e}");
    // --path without --t is a usage error.
    assert_eq!(
        cablerank(&["segments", &r, "--path", "t, 0, 2"])
            .status
            .code(),
        Some(2)
    );
}
