//! Integration tests of `cablerank import` (and of the analysis commands reading imported
//! files directly), on the real files in `<repo>/../shared/data/imports` (or
//! `$CABLERANK_SHARED/data/imports`). Includes the acceptance point of issue 7: WireX's
//! CoGiRo, imported with `--mass 1 --center-of-mass 0,0,0`, has at (0, 1, 2) the valid CCs
//! of the example robot.

mod common;
use common::{cablerank, cables_of, example, shared_dir, stderr, stdout};
use serde_json::Value;
use std::path::PathBuf;
use std::process::Output;

fn import_file(rel: &str) -> String {
    let p = shared_dir().join("data/imports").join(rel);
    assert!(p.is_file(), "missing shared import file {}", p.display());
    p.to_string_lossy().into_owned()
}

fn cogiro_wcrfx() -> String {
    import_file("wirex/CoGiRo.wcrfx")
}

fn caspr_cables() -> String {
    import_file("caspr-CoGiRo/CoGiRo_cables.xml")
}

fn ok(args: &[&str]) -> Output {
    common::run_expect(args, 0)
}

fn valid_ccs(robot: &str) -> Vec<Vec<u64>> {
    let o = ok(&["ccs", robot, "--pose", "0,1,2", "--valid-only", "--json"]);
    let v: Value = serde_json::from_slice(&o.stdout).expect("JSON");
    v["configurations"]
        .as_array()
        .unwrap()
        .iter()
        .map(cables_of)
        .collect()
}

struct TempDir(PathBuf);

impl TempDir {
    fn new(test: &str) -> TempDir {
        let p = std::env::temp_dir().join(format!(
            "cablerank-cli-import-{}-{test}",
            std::process::id()
        ));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).unwrap();
        TempDir(p)
    }
    fn path(&self, name: &str) -> String {
        self.0.join(name).to_string_lossy().into_owned()
    }
    fn file(&self, name: &str, text: &str) -> String {
        std::fs::write(self.0.join(name), text).unwrap();
        self.path(name)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Issue 7, acceptance: `cablerank import CoGiRo.wcrfx --mass 1 --center-of-mass 0,0,0 -o
/// cogiro.toml`, then `cablerank ccs cogiro.toml --pose 0,1,2` gives the example's valid CCs.
#[test]
fn acceptance_wirex_cogiro_gives_the_valid_ccs_of_the_example_at_0_1_2() {
    let t = TempDir::new("acceptance");
    let out = t.path("cogiro.toml");
    let o = ok(&[
        "import",
        &cogiro_wcrfx(),
        "--mass",
        "1",
        "--center-of-mass",
        "0,0,0",
        "-o",
        &out,
    ]);
    assert!(
        stdout(&o).is_empty(),
        "with -o nothing goes to stdout: {}",
        stdout(&o)
    );
    let err = stderr(&o);
    assert!(
        err.contains("8 cables")
            && err.contains("not carried over")
            && err.contains(&format!("wrote {out}")),
        "{err}"
    );
    let expected = valid_ccs(&example());
    assert_eq!(expected.len(), 4);
    assert_eq!(valid_ccs(&out), expected);
}

#[test]
fn the_toml_has_a_header_naming_the_source_and_what_was_dropped() {
    let o = ok(&["import", &cogiro_wcrfx()]);
    let text = stdout(&o);
    assert!(
        text.starts_with("# Imported by `cablerank import`"),
        "{text}"
    );
    let header: String = text
        .lines()
        .take_while(|l| l.starts_with('#'))
        .collect::<Vec<_>>()
        .join("\n");
    assert!(
        header.contains("\n# Warnings:\n")
            && header.contains("\n# Not carried over:\n#   - pulleys"),
        "{header}"
    );
    // Words, with the comment marks and the wrapping removed.
    let words = header
        .split_whitespace()
        .filter(|w| *w != "#")
        .collect::<Vec<_>>()
        .join(" ");
    for word in [
        "CoGiRo.wcrfx (WireX .wcrfx)",
        "nothing was converted",
        "placeholder",
        "elasticity",
    ] {
        assert!(
            words.contains(word),
            "{word:?} not in the header:\n{header}"
        );
    }
    assert!(
        text.lines().all(|l| l.len() <= 110 || !l.starts_with('#')),
        "header lines are wrapped"
    );
    // The file's values are kept by default, and the warning is on stderr too.
    assert!(
        text.contains("mass = 25.0") && text.contains("center_of_mass = [0.0, 1.0, 0.2]"),
        "{text}"
    );
    let err = stderr(&o);
    assert!(
        err.contains("cablerank: warning:")
            && err.contains("placeholder")
            && err.contains("--center-of-mass"),
        "{err}"
    );
    assert!(
        err.contains("cablerank: not carried over:\n  - pulleys"),
        "{err}"
    );
    // The TOML on stdout is a robot file.
    let t = TempDir::new("stdout");
    let p = t.file("r.toml", &text);
    assert_eq!(valid_ccs(&p), valid_ccs(&cogiro_wcrfx()));
}

#[test]
fn caspr_cogiro_imports_with_its_mass_centre_of_mass_and_reference_pose() {
    let o = ok(&["import", &caspr_cables()]);
    let text = stdout(&o);
    assert!(
        text.contains("mass = 91.058") && text.contains("center_of_mass = [-0.034, -0.013, 0.264]"),
        "{text}"
    );
    assert!(
        text.contains("anchor = [-7.1775, -5.4361, 5.3911]"),
        "{text}"
    );
    assert!(
        text.contains("CoGiRo_bodies.xml")
            && text.contains("--pose 0,0,2")
            && text.contains("force_min"),
        "{text}"
    );
    assert_eq!(text.matches("[[cable]]").count(), 8);
    let err = stderr(&o);
    assert!(
        err.contains("mass 91.058 kg") && err.contains("reference pose (0, 0, 2)"),
        "{err}"
    );
    // --bodies names it explicitly.
    let t = TempDir::new("caspr-bodies");
    let cables = t.file(
        "model.xml",
        &std::fs::read_to_string(caspr_cables()).unwrap(),
    );
    let o = cablerank(&["import", &cables]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("--bodies"), "{}", stderr(&o));
    let bodies = import_file("caspr-CoGiRo/CoGiRo_bodies.xml");
    assert_eq!(
        stdout(&ok(&["import", &cables, "--bodies", &bodies]))
            .matches("[[cable]]")
            .count(),
        8
    );
}

#[test]
fn ipanema_and_segesta_are_refused_and_imported_with_the_override() {
    for (name, anchors) in [
        ("IPAnema", "anchors 5-8 are at z = 0"),
        ("Segesta", "anchors 1, 3, 5, 7 are at z = 0"),
    ] {
        let f = import_file(&format!("wirex/{name}.wcrfx"));
        let o = cablerank(&["import", &f]);
        assert_eq!(o.status.code(), Some(1), "{name}");
        let err = stderr(&o);
        assert!(
            err.starts_with("cablerank: error: ") && err.contains(&f),
            "{err}"
        );
        for word in [
            "not a suspended robot",
            anchors,
            "suspended CDPRs only",
            "--allow-not-suspended",
        ] {
            assert!(err.contains(word), "{word:?} not in: {err}");
        }
        assert!(stdout(&o).is_empty());
        let o = ok(&["import", &f, "--allow-not-suspended"]);
        assert!(
            stderr(&o).contains("warning: not a suspended robot")
                && stdout(&o).contains("[[cable]]"),
            "{}",
            stderr(&o)
        );
    }
}

#[test]
fn ccs_reads_imported_files_directly_and_warns_about_placeholders() {
    let o = ok(&["ccs", &cogiro_wcrfx(), "--pose", "0,1,2"]);
    assert!(
        stderr(&o).contains("warning:") && stderr(&o).contains("placeholder"),
        "{}",
        stderr(&o)
    );
    let o = ok(&["ccs", &caspr_cables(), "--pose", "0,0,2", "--valid-only"]);
    assert!(
        stdout(&o).contains("robot CoGiRo (8 cables)"),
        "{}",
        stdout(&o)
    );
    let o = cablerank(&[
        "ccs",
        &import_file("wirex/IPAnema.wcrfx"),
        "--pose",
        "0,0,1",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("not a suspended robot"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn bad_files_and_options_exit_with_1_and_a_message() {
    let t = TempDir::new("bad");
    let text = std::fs::read_to_string(cogiro_wcrfx()).unwrap();
    let cases: Vec<(Vec<String>, Vec<&str>)> = vec![
        (
            vec![t.file("cut.wcrfx", &text[..1000])],
            vec!["cut.wcrfx", "not a valid XML file"],
        ),
        (
            vec![t.file("noy.wcrfx", &text.replacen(" y=\"5.236000\"", "", 1))],
            vec!["noy.wcrfx", "chain[3].base@y", "missing"],
        ),
        (
            vec![cogiro_wcrfx(), "--mass".into(), "-1".into()],
            vec!["--mass", "positive mass"],
        ),
        (
            vec![cogiro_wcrfx(), "--mass".into(), "heavy".into()],
            vec!["--mass"],
        ),
        (
            vec![cogiro_wcrfx(), "--center-of-mass".into(), "0,0".into()],
            vec!["--center-of-mass"],
        ),
        (
            vec![t.path("missing.wcrfx")],
            vec!["missing.wcrfx", "cannot read the file"],
        ),
        (
            vec![cogiro_wcrfx(), "-o".into(), cogiro_wcrfx()],
            vec!["-o", "a file being imported"],
        ),
        (
            vec![cogiro_wcrfx(), "-o".into(), t.path("no/such/dir/r.toml")],
            vec!["r.toml", "cannot write the file"],
        ),
    ];
    for (args, words) in cases {
        let mut all = vec!["import".to_string()];
        all.extend(args);
        let all: Vec<&str> = all.iter().map(String::as_str).collect();
        let o = cablerank(&all);
        assert_eq!(o.status.code(), Some(1), "{all:?}: {}", stderr(&o));
        let err = stderr(&o);
        assert!(err.contains("cablerank: error: "), "{all:?}: {err}");
        for w in words {
            assert!(err.contains(w), "{w:?} not in the error of {all:?}: {err}");
        }
    }
}

#[test]
fn round_trip_import_toml_load_gives_the_same_robot() {
    let t = TempDir::new("round-trip");
    let a = t.path("a.toml");
    let b = t.path("b.toml");
    ok(&["import", &caspr_cables(), "-o", &a]);
    let rank_a = stdout(&ok(&[
        "rank",
        &a,
        "--pose",
        "0,0,2",
        "--json",
        "--index-only",
    ]));
    let rank_x = stdout(&ok(&[
        "rank",
        &caspr_cables(),
        "--pose",
        "0,0,2",
        "--json",
        "--index-only",
    ]));
    let strip = |s: &str| {
        let mut v: Value = serde_json::from_str(s).unwrap();
        v.as_object_mut().unwrap().remove("robot");
        v
    };
    assert_eq!(strip(&rank_a), strip(&rank_x));
    // Importing is idempotent on the robot: the TOML written twice is identical but for the header.
    ok(&["import", &caspr_cables(), "-o", &b]);
    let body = |p: &str| {
        std::fs::read_to_string(p)
            .unwrap()
            .lines()
            .filter(|l| !l.starts_with('#'))
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(body(&a), body(&b));
}

#[test]
fn help_has_an_example() {
    let o = ok(&["import", "--help"]);
    let h = stdout(&o);
    let example = "cablerank import CoGiRo.wcrfx --mass 1 --center-of-mass 0,0,0 -o cogiro.toml";
    let words = ["EXAMPLES:", example, "--allow-not-suspended", "--bodies"];
    common::assert_has_all(&h, &words);
    common::assert_has_all(&h, &["not carried over", "placeholder"]);
    assert!(stdout(&ok(&["--help"])).contains("import"));
}
