//! Integration tests of `cablerank rank` over a surface (criterion 1 on a surface): the table,
//! the JSON document (`index`, `valid_on_whole_surface`, `argmin`, `not_valid`), `--cc`, the
//! built-in shapes against the expression, and bad input (each message names the option).

mod common;
use common::{cablerank, cables_of, example, ok, stderr};
use serde_json::Value;

const DISK: [&str; 6] = [
    "--surface",
    "1+u*cos(v), u*sin(v), 2",
    "--u",
    "0:0.4",
    "--v",
    "0:2*pi",
];

#[test]
fn the_disk_json_has_the_index_of_the_ccs_valid_on_the_whole_disk() {
    let v = common::json_ex("rank", &[&DISK[..], &["--json"]].concat());
    assert_eq!(v["surface"]["u"][1].as_f64(), Some(0.4));
    let ccs = v["configurations"].as_array().unwrap();
    assert_eq!(ccs.len(), 28);
    let whole = common::where_flag(ccs, "valid_on_whole_surface", true);
    let cables: Vec<Vec<u64>> = whole.iter().map(|c| cables_of(c)).collect();
    // The four CCs valid on the whole circle of radius 0.4 (the disk's rim), best first.
    assert_eq!(
        cables,
        vec![
            vec![1, 2, 5, 6, 7, 8],
            vec![2, 3, 5, 6, 7, 8],
            vec![3, 4, 5, 6, 7, 8],
            vec![1, 4, 5, 6, 7, 8]
        ]
    );
    for c in &whole {
        let (lo, hi) = (
            c["index"]["lo"].as_f64().unwrap(),
            c["index"]["hi"].as_f64().unwrap(),
        );
        assert!(lo <= hi && hi - lo <= 1e-9, "{c}");
        assert_eq!(c["validity"], "valid");
        assert!(
            c["argmin"]["u"]["lo"].as_f64().unwrap() <= c["argmin"]["u"]["hi"].as_f64().unwrap()
        );
        assert!(c["argmin"]["condition"]["kind"].is_string());
        assert_eq!(c["witness"]["ends"].as_array().unwrap().len(), 2);
        assert_eq!(c["conditions"].as_array().unwrap().len(), 7);
    }
    for c in common::where_flag(ccs, "valid_on_whole_surface", false) {
        assert!(c["index"].is_null());
        assert_eq!(c["validity"], "not_valid");
        assert_eq!(c["not_valid"]["kind"], "invalid");
        assert!(c["not_valid"]["condition"]["cable"].is_u64());
    }
}

#[test]
fn the_table_the_shapes_and_one_cc() {
    let r = example();
    let out = common::ok_ex("rank", &DISK);
    common::assert_has_all(
        &out,
        &[
            "4 of 28 configurations valid on the whole surface",
            "reached at (u, v)",
            "not valid on the whole surface (certified; no index)",
        ],
    );
    // The built-in disk and the expression give overlapping enclosures.
    let one = |shape: &[&str]| -> (f64, f64) {
        let mut a = vec!["rank", &r];
        a.extend(shape);
        a.extend(["--cc", "8,7,6,5,4,3", "--json"]);
        let v: Value = serde_json::from_str(&ok(&a)).unwrap();
        let c = &v["configurations"][0];
        assert_eq!(c["cables"], serde_json::json!([3, 4, 5, 6, 7, 8]));
        (
            c["index"]["lo"].as_f64().unwrap(),
            c["index"]["hi"].as_f64().unwrap(),
        )
    };
    let (a, b) = (one(&DISK), one(&["--disk", "1,0,2,0.4"]));
    assert!(a.0 <= b.1 && b.0 <= a.1, "{a:?} {b:?}");
    // A sector of the disk: a subset, so an index at least as large.
    let c = one(&["--disk", "1,0,2,0.4", "--v", "0:pi/2"]);
    assert!(c.1 >= a.0);
    // A rectangle: a CC not valid on all of it gets a certificate.
    let mut args = vec![
        "rank",
        &r,
        "--rectangle",
        "0.6,-0.4,2; 1.4,-0.4,2; 0.6,0.4,2",
        "--cc",
        "3,4,5,6,7,8",
        "--json",
    ];
    let v: Value = serde_json::from_str(&ok(&args)).unwrap();
    let c = &v["configurations"][0];
    assert_eq!(c["valid_on_whole_surface"], Value::Bool(false));
    assert!(c["not_valid"]["kind"].is_string() && c["index"].is_null());
    args.pop();
    assert!(ok(&args).contains("not valid on the whole surface"));
}

#[test]
fn bad_surfaces_name_the_option() {
    let r = example();
    let err = |args: &[&str]| -> String {
        let mut a = vec!["rank", r.as_str()];
        a.extend(args);
        let o = cablerank(&a);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
        stderr(&o)
    };
    assert!(err(&[
        "--surface",
        "1+u*cos(v), u*sin(v)*, 2",
        "--u",
        "0:0.4",
        "--v",
        "0:2*pi"
    ])
    .contains("--surface: column 22: expected an expression after '*'"));
    assert!(err(&["--surface", "u, v, 2", "--u", "0.4:0", "--v", "0:1"])
        .contains("--u: the range \"0.4:0\" is reversed"));
    assert!(err(&["--surface", "u, v, 2", "--u", "0:nan", "--v", "0:1"])
        .contains("--u: column 3: unknown name 'nan'"));
    assert!(
        err(&["--disk", "1,0,2,20"]).contains("the surface leaves the robot's frame at (u, v) = (")
    );
    assert!(err(&["--disk", "1,0,2"]).contains("--disk: expected cx,cy,cz,r"));
    assert!(
        err(&["--disk", "1,0,2,0.4", "--u", "0:1"]).contains("--u: the range [0, 1] is not within")
    );
    assert!(err(&["--rectangle", "0,0,2; 1,0,2; 1,1,2"])
        .contains("--rectangle: the edges PQ and PR are not orthogonal"));
    assert!(err(&["--rectangle", "0,0,2; 1,0,2"]).contains("--rectangle: expected three corners"));
    assert!(err(&["--pose", "0,1,2", "--u", "0:1"])
        .contains("--u: the surface parameter ranges go with"));
    assert!(err(&["--disk", "1,0,2,0.4", "--plot", "x.svg"])
        .contains("--plot: pictures are drawn along a path"));
    assert!(err(&["--disk", "1,0,2,0.4", "--t", "0:1"])
        .contains("--t: the path parameter range goes with a path"));
    assert!(err(&["--disk", "1,0,2,0.4", "--cc", "1,2,3"]).contains("--cc"));
    // Usage errors: a surface without its ranges, two places at once.
    assert_eq!(
        cablerank(&["rank", &r, "--surface", "u, v, 2", "--u", "0:1"])
            .status
            .code(),
        Some(2)
    );
    assert_eq!(
        cablerank(&["rank", &r, "--disk", "1,0,2,0.4", "--pose", "0,1,2"])
            .status
            .code(),
        Some(2)
    );
}

#[test]
fn help_describes_the_surface_options() {
    let out = ok(&["rank", "--help"]);
    for s in [
        "--surface <X,Y,Z>",
        "--u <A:B>",
        "--v <A:B>",
        "--disk <CX,CY,CZ,R>",
        "--rectangle <P;Q;R>",
        "Over a surface",
    ] {
        assert!(out.contains(s), "{s} not in --help");
    }
}
