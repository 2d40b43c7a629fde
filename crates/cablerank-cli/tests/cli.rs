//! Integration tests of the `cablerank` binary, grouped by theme: `ccs`, `rank`, bad input
//! (exit codes and messages), help texts. Each test runs the built binary on the example
//! robot `examples/merlet2015-8cable.toml` and compares with the shared test vectors
//! (`<repo>/../shared/data`, or `$CABLERANK_SHARED/data`). Regression tests are named after
//! what broke.

mod common;
use common::{assert_has_all, cablerank, example, json, json_ex, ok, shared_dir, stderr, stdout};
use serde_json::Value;
use std::path::PathBuf;

fn vectors() -> Value {
    let p = shared_dir().join("data/merlet2015_8cable.json");
    let text = std::fs::read_to_string(&p)
        .unwrap_or_else(|e| panic!("cannot read the test vectors {}: {e}", p.display()));
    serde_json::from_str(&text).expect("test vectors are JSON")
}

fn cables_of(v: &Value) -> Vec<u64> {
    v.as_array()
        .expect("cables is an array")
        .iter()
        .map(|c| c.as_u64().expect("cable number"))
        .collect()
}

/// A directory of bad robot files for one test, unique to the process and the test.
struct TempDir(PathBuf);

impl TempDir {
    fn new(test: &str) -> TempDir {
        let p = std::env::temp_dir().join(format!("cablerank-cli-{}-{test}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).expect("create a temp dir");
        TempDir(p)
    }

    /// Write `text` to `name` and return its path.
    fn file(&self, name: &str, text: &str) -> String {
        let p = self.0.join(name);
        std::fs::write(&p, text).expect("write a temp robot file");
        p.to_string_lossy().into_owned()
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn example_text() -> String {
    std::fs::read_to_string(example()).expect("read the example robot")
}

mod ccs {
    use super::*;

    #[test]
    fn json_lists_all_28_configurations_and_the_valid_ones_of_the_vectors() {
        let v = json_ex("ccs", &["--pose", "0,1,2", "--json"]);
        assert_eq!(v["pose"]["position"], serde_json::json!([0.0, 1.0, 2.0]));
        assert_eq!(v["robot"]["name"], "merlet2015-8cable");
        let ccs = v["configurations"].as_array().expect("configurations");
        assert_eq!(ccs.len(), 28);
        let expected: Vec<Vec<u64>> = vectors()["valid_ccs"]
            .as_array()
            .unwrap()
            .iter()
            .map(cables_of)
            .collect();
        let valid: Vec<Vec<u64>> = ccs
            .iter()
            .filter(|c| c["status"] == "valid")
            .map(|c| cables_of(&c["cables"]))
            .collect();
        assert_eq!(valid, expected);
        for c in ccs {
            let status = c["status"].as_str().unwrap();
            assert!(["valid", "invalid", "undecided"].contains(&status), "{c}");
            assert_eq!(c["cables"].as_array().unwrap().len(), 6);
            if status == "valid" {
                assert!(c["reason"].is_null(), "{c}");
                let t = c["tensions"].as_array().expect("a valid CC has tensions");
                assert_eq!(t.len(), 6);
                for x in t {
                    let (lo, hi) = (x["lo"].as_f64().unwrap(), x["hi"].as_f64().unwrap());
                    assert!(lo <= hi && lo > 0.0, "tension enclosure {x} of {c}");
                }
            } else {
                assert!(
                    c["reason"].is_string(),
                    "an invalid or undecided CC says why: {c}"
                );
            }
        }
    }

    #[test]
    fn valid_only_keeps_the_valid_configurations() {
        let v = json_ex("ccs", &["--pose", "0,1,2", "--json", "--valid-only"]);
        let ccs = v["configurations"].as_array().unwrap();
        assert_eq!(ccs.len(), vectors()["valid_ccs"].as_array().unwrap().len());
        assert!(ccs.iter().all(|c| c["status"] == "valid"));
    }

    #[test]
    fn table_has_context_and_every_configuration() {
        let out = ok(&["ccs", &example(), "--pose", "0,1,2"]);
        let first = out.lines().next().unwrap();
        assert_has_all(first, &["merlet2015-8cable", "(0, 1, 2)", "28", "4 valid"]);
        assert_eq!(
            out.lines()
                .filter(|l| l.contains(" valid ") || l.contains(" invalid "))
                .count(),
            28,
            "{out}"
        );
        assert!(
            out.contains("would have to push"),
            "invalid CCs give their reason:\n{out}"
        );
    }

    #[test]
    fn rotation_is_accepted_and_reported() {
        let v = json_ex("ccs", &["--pose", "0,1,2", "--rpy", "0,0,5", "--json"]);
        assert_eq!(v["pose"]["rpy_deg"], serde_json::json!([0.0, 0.0, 5.0]));
        assert_eq!(v["configurations"].as_array().unwrap().len(), 28);
    }

    #[test]
    fn negative_first_coordinate_is_not_taken_for_an_option() {
        let o = cablerank(&["ccs", &example(), "--pose", "-1,0.5,2"]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    }
}

mod rank {
    use super::*;

    fn ranking() -> Value {
        json_ex("rank", &["--pose", "0,1,2", "--json"])
    }

    fn enclosure(v: &Value) -> (f64, Option<f64>) {
        (v["lo"].as_f64().expect("lo"), v["hi"].as_f64())
    }

    #[test]
    fn distances_match_the_vectors() {
        let v = ranking();
        assert_eq!(v["tol"].as_f64(), Some(1e-9));
        assert!(v["max_radius"].as_f64().unwrap() > 0.0);
        let ccs = v["configurations"].as_array().unwrap();
        let expected = vectors()["criterion1"].as_array().unwrap().clone();
        assert_eq!(ccs.len(), expected.len());
        for e in &expected {
            let cables = cables_of(&e["cables"]);
            let c = ccs
                .iter()
                .find(|c| cables_of(&c["cables"]) == cables)
                .unwrap_or_else(|| panic!("CC {cables:?} missing"));
            assert_eq!(c["status"], "valid");
            assert_eq!(c["certified"], true, "{c}");
            let close = |what: &str, got: &Value, want: f64| {
                let (lo, hi) = enclosure(got);
                let hi = hi.unwrap_or_else(|| panic!("{cables:?} {what}: no upper bound"));
                assert!(lo <= hi, "{cables:?} {what}: {got}");
                assert!(
                    (lo - want).abs() <= 1e-8 && (hi - want).abs() <= 1e-8,
                    "{cables:?} {what}: {got}, expected {want}"
                );
            };
            for (cable, want) in e["tension_zero_distance"].as_object().unwrap() {
                let cable: u64 = cable.parse().unwrap();
                let cond = c["conditions"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .find(|k| k["kind"] == "tension" && k["cable"].as_u64() == Some(cable))
                    .unwrap_or_else(|| panic!("{cables:?}: no condition for cable {cable}"));
                close(
                    &format!("r_{cable}"),
                    &cond["distance"],
                    want.as_f64().unwrap(),
                );
            }
            let sing = c["conditions"]
                .as_array()
                .unwrap()
                .iter()
                .find(|k| k["kind"] == "singularity")
                .expect("singularity condition");
            close(
                "r_d",
                &sing["distance"],
                e["singularity_distance"].as_f64().unwrap(),
            );
            close("index", &c["index"], e["index"].as_f64().unwrap());
        }
    }

    #[test]
    fn sorted_by_decreasing_index_lower_bound() {
        let v = ranking();
        let lo: Vec<f64> = v["configurations"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["index"]["lo"].as_f64().unwrap())
            .collect();
        assert!(lo.windows(2).all(|w| w[0] >= w[1]), "{lo:?}");
        assert!(v["order_certified"].is_boolean());
    }

    #[test]
    fn witness_present_exactly_when_an_upper_bound_is() {
        // The default radius and a small one (where most zero sets are beyond R_max).
        let robot = example();
        for extra in [&[][..], &["--max-radius", "1"][..]] {
            let mut args = vec!["rank", &*robot, "--pose", "0,1,2", "--json"];
            args.extend_from_slice(extra);
            let v = json(&args);
            let rmax = v["max_radius"].as_f64().unwrap();
            for c in v["configurations"].as_array().unwrap() {
                for k in c["conditions"].as_array().unwrap() {
                    let (lo, hi) = enclosure(&k["distance"]);
                    match hi {
                        Some(_) => {
                            let w = k["witness"]
                                .as_array()
                                .unwrap_or_else(|| panic!("upper bound without witness: {k}"));
                            assert_eq!(w.len(), 2, "{k}");
                            assert!(
                                w.iter().all(|p| p.as_array().map(|p| p.len()) == Some(3)),
                                "{k}"
                            );
                            assert!(
                                ["sign_change", "krawczyk"]
                                    .contains(&k["witness_kind"].as_str().unwrap()),
                                "{k}"
                            );
                        }
                        None => {
                            assert!(k["witness"].is_null(), "{k}");
                            assert_eq!(lo, rmax, "a one-sided enclosure is r >= R_max: {k}");
                        }
                    }
                }
                let lim = &c["limiting"];
                assert!(
                    lim["kind"] == "tension" || lim["kind"] == "singularity",
                    "{c}"
                );
            }
        }
    }

    #[test]
    fn limiting_condition_of_cc_2_to_7_is_cable_5_not_the_published_cable_4() {
        // SPEC section 6: the published table has 0.547094056 (4) for this CC.
        let v = ranking();
        let c = v["configurations"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| cables_of(&c["cables"]) == [2, 3, 4, 5, 6, 7])
            .unwrap();
        assert_eq!(
            c["limiting"],
            serde_json::json!({"kind": "tension", "cable": 5})
        );
    }

    #[test]
    fn table_has_context_and_ranks() {
        let out = ok(&["rank", &example(), "--pose", "0,1,2"]);
        let first = out.lines().next().unwrap();
        assert_has_all(first, &["merlet2015-8cable", "(0, 1, 2)", "4 valid"]);
        let row1 = out
            .lines()
            .find(|l| l.starts_with("1 "))
            .expect("a row of rank 1");
        assert!(
            row1.contains("2 3 4 5 6 7") && row1.contains("0.7600999"),
            "{row1}"
        );
        assert!(out.contains("order: certified"), "{out}");
    }

    #[test]
    fn small_max_radius_is_shown_as_one_sided() {
        let o = cablerank(&["rank", &example(), "--pose", "0,1,2", "--max-radius", "1"]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        assert!(stdout(&o).contains(">= R_max"), "{}", stdout(&o));
    }

    #[test]
    fn exhausted_box_budget_is_labelled_not_certified_and_exits_0() {
        let v = json_ex("rank", &["--pose", "0,1,2", "--json", "--max-boxes", "3"]);
        for c in v["configurations"].as_array().unwrap() {
            assert_eq!(c["certified"], false, "{c}");
            assert!(c["reason"].as_str().unwrap().contains("box budget"), "{c}");
        }
        let out = ok(&["rank", &example(), "--pose", "0,1,2", "--max-boxes", "3"]);
        assert_has_all(&out, &["not certified: box budget", "order: NOT certified"]);
    }

    #[test]
    fn wide_enclosure_is_printed_rounded_outward_not_to_nearest() {
        // With 3 boxes the index of CC 2..7 is [0, 0.76009994...]: rounding its upper end
        // to nearest at 4 digits gives 0.7601 (above, fine); its lower end must not rise.
        let o = cablerank(&["rank", &example(), "--pose", "0,1,2", "--max-boxes", "3"]);
        let row1 = stdout(&o)
            .lines()
            .find(|l| l.starts_with("1 "))
            .unwrap()
            .to_string();
        assert!(row1.contains("[0.000, 0.7601] (5)"), "{row1}");
    }

    #[test]
    fn coarse_tolerance_is_honoured() {
        let v = json_ex("rank", &["--pose", "0,1,2", "--json", "--tol", "1e-4"]);
        assert_eq!(v["tol"].as_f64(), Some(1e-4));
        for c in v["configurations"].as_array().unwrap() {
            let (lo, hi) = enclosure(&c["index"]);
            assert!(hi.unwrap() - lo <= 1e-4, "{c}");
        }
    }
}

mod undecided {
    use super::*;

    /// Every attachment at the platform origin: no wrench matrix has rank 6.
    fn point_platform(d: &TempDir) -> String {
        let mut text = String::new();
        for line in example_text().lines() {
            if line.starts_with("attachment") {
                text.push_str("attachment = [0.0, 0.0, 0.0]\n");
            } else {
                text.push_str(line);
                text.push('\n');
            }
        }
        d.file("point.toml", &text)
    }

    #[test]
    fn singular_configurations_are_undecided_with_a_reason_and_exit_0() {
        let d = TempDir::new("point_platform");
        let f = point_platform(&d);
        let v = json(&["ccs", &f, "--pose", "0,1,2", "--json"]);
        let ccs = v["configurations"].as_array().unwrap();
        assert_eq!(ccs.len(), 28);
        for c in ccs {
            assert_eq!(c["status"], "undecided", "{c}");
            assert!(c["tensions"].is_null(), "{c}");
            assert!(c["reason"].as_str().unwrap().contains("singular"), "{c}");
        }
        let o = cablerank(&["ccs", &f, "--pose", "0,1,2"]);
        assert_eq!(o.status.code(), Some(0));
        assert!(
            stdout(&o).contains("28 undecided")
                && stdout(&o).contains("no configuration is proven valid"),
            "{}",
            stdout(&o)
        );

        let v = json(&["rank", &f, "--pose", "0,1,2", "--json"]);
        let ccs = v["configurations"].as_array().unwrap();
        assert_eq!(ccs.len(), 28);
        assert!(ccs
            .iter()
            .all(|c| c["status"] == "undecided" && c["reason"].is_string()));
        let o = cablerank(&["rank", &f, "--pose", "0,1,2"]);
        assert_eq!(o.status.code(), Some(0));
        assert!(
            stdout(&o).contains("undecided configurations"),
            "{}",
            stdout(&o)
        );
    }
}

mod library {
    //! The functions the Python bindings call: the same documents as the binary. Compared
    //! as text: serde_json's default float parser may miss the last bit, the printer not.
    use super::*;

    fn pretty(v: &Value) -> String {
        serde_json::to_string_pretty(v).unwrap() + "\n"
    }
    use cablerank::criteria::{rank, ReachOptions};
    use cablerank::{configurations, Pose, Robot};

    #[test]
    fn ccs_json_is_what_the_binary_prints() {
        let robot = Robot::load(&example()).unwrap();
        let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
        let ccs = configurations(&robot, &pose).unwrap();
        let ours = cablerank_cli::json::ccs_json(&robot, &pose, &ccs);
        assert_eq!(
            pretty(&ours),
            ok(&["ccs", &example(), "--pose", "0,1,2", "--json"])
        );
    }

    #[test]
    fn ranking_json_is_what_the_binary_prints() {
        let robot = Robot::load(&example()).unwrap();
        let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
        let ranking = rank(&robot, &pose, &ReachOptions::default()).unwrap();
        let ours = cablerank_cli::json::ranking_json(&robot, &ranking);
        assert_eq!(
            pretty(&ours),
            ok(&["rank", &example(), "--pose", "0,1,2", "--json"])
        );
    }

    #[test]
    fn run_returns_the_exit_code() {
        assert_eq!(
            cablerank_cli::run([
                "cablerank",
                "ccs",
                "/nonexistent/robot.toml",
                "--pose",
                "0,1,2"
            ]),
            1
        );
        assert_eq!(
            cablerank_cli::run(["cablerank", "ccs", "--no-such-flag"]),
            2
        );
        assert_eq!(cablerank_cli::run(["cablerank", "--version"]), 0);
    }
}

mod bad_input {
    use super::*;

    /// Run, and check the failure: exit code 1, one `cablerank: error:` line naming every
    /// word of `mentions`, no panic.
    fn fails(args: &[&str], mentions: &[&str]) -> String {
        let o = cablerank(args);
        let err = stderr(&o);
        assert_eq!(
            o.status.code(),
            Some(1),
            "cablerank {args:?}: expected exit code 1; stderr: {err}"
        );
        assert!(
            !err.contains("panicked"),
            "cablerank {args:?} panicked: {err}"
        );
        assert!(
            err.starts_with("cablerank: error: "),
            "cablerank {args:?}: {err}"
        );
        for m in mentions {
            assert!(
                err.contains(m),
                "cablerank {args:?}: the message should mention {m:?}: {err}"
            );
        }
        assert!(
            o.stdout.is_empty(),
            "nothing on stdout when failing: {}",
            stdout(&o)
        );
        err
    }

    /// The robot file `name` with `text` in `d` makes `cmd` at (0, 1, 2) fail, naming the
    /// file and each of `mentions`.
    fn file_fails(d: &TempDir, name: &str, text: &str, cmd: &str, mentions: &[&str]) {
        let f = d.file(name, text);
        let mut all = vec![f.as_str()];
        all.extend_from_slice(mentions);
        fails(&[cmd, &f, "--pose", "0,1,2"], &all);
    }

    #[test]
    fn missing_platform_mass() {
        let d = TempDir::new("missing_mass");
        let text = example_text().replace("mass = 1.0", "");
        file_fails(
            &d,
            "robot.toml",
            &text,
            "ccs",
            &["platform.mass", "missing"],
        );
    }

    #[test]
    fn non_numeric_anchor_coordinate() {
        let d = TempDir::new("abc");
        let text = example_text().replacen("-7.17512", "\"abc\"", 1);
        let mentions = ["cable[1].anchor[0]", "a number", "abc"];
        file_fails(&d, "robot.toml", &text, "ccs", &mentions);
    }

    #[test]
    fn fewer_than_6_cables() {
        let d = TempDir::new("five");
        let text = example_text();
        let parts: Vec<&str> = text.split("[[cable]]").collect();
        let five = parts[..6].join("[[cable]]");
        file_fails(&d, "robot.toml", &five, "rank", &["at least 6 cables", "5"]);
    }

    #[test]
    fn nan_in_the_file() {
        let d = TempDir::new("nan");
        let text = example_text().replacen("0.50321", "nan", 1);
        let mentions = ["cable[1].attachment[0]", "finite"];
        file_fails(&d, "robot.toml", &text, "ccs", &mentions);
        let text = example_text().replace("mass = 1.0", "mass = nan");
        file_fails(&d, "mass.toml", &text, "ccs", &["platform.mass", "finite"]);
    }

    #[test]
    fn invalid_toml() {
        let d = TempDir::new("syntax");
        let f = d.file("robot.toml", "[platform\nmass = 1\n");
        fails(&["ccs", &f, "--pose", "0,1,2"], &[&f, "TOML"]);
    }

    #[test]
    fn nonexistent_file() {
        let d = TempDir::new("nofile");
        let f =
            d.0.join("no-such-robot.toml")
                .to_string_lossy()
                .into_owned();
        fails(&["ccs", &f, "--pose", "0,1,2"], &[&f, "cannot read"]);
        fails(&["rank", &f, "--pose", "0,1,2"], &[&f, "cannot read"]);
    }

    /// `cmd` on the example robot with `rest` fails, naming each of `mentions`.
    fn fails_on_example(cmds: &[&str], cases: &[(&[&str], &[&str])]) {
        let ex = example();
        for cmd in cmds {
            for (rest, mentions) in cases {
                let mut args = vec![*cmd, ex.as_str()];
                args.extend_from_slice(rest);
                fails(&args, mentions);
            }
        }
    }

    #[test]
    fn malformed_pose() {
        fails_on_example(
            &["ccs", "rank"],
            &[
                (&["--pose", "0,1"], &["--pose", "three", "\"0,1\""]),
                (
                    &["--pose", "0,a,2"],
                    &["--pose", "coordinate y", "not a number"],
                ),
                (&["--pose", "0,1,2,"], &["--pose"]),
                (&["--pose", "0,nan,2"], &["--pose", "finite"]),
                (&["--pose", ""], &["--pose"]),
            ],
        );
    }

    #[test]
    fn malformed_rpy() {
        fails_on_example(
            &["ccs"],
            &[
                (&["--pose", "0,1,2", "--rpy", "1,2"], &["--rpy", "degrees"]),
                (
                    &["--pose", "0,1,2", "--rpy", "0,x,0"],
                    &["--rpy", "pitch", "not a number"],
                ),
                (
                    &["--pose", "0,1,2", "--rpy", "0,inf,0"],
                    &["--rpy", "finite"],
                ),
            ],
        );
    }

    #[test]
    fn attachment_at_its_anchor() {
        // Anchor A_1 = pose + B_1 at pose (0, 1, 2): the cable has zero length.
        let d = TempDir::new("at_anchor");
        let text = example_text().replacen(
            "[-7.17512, -5.24398, 5.46246]",
            "[0.50321, 0.50717, 2.0]",
            1,
        );
        let f = d.file("robot.toml", &text);
        fails(
            &["ccs", &f, "--pose", "0,1,2"],
            &[&f, "--pose", "cable 1", "coincides with its anchor"],
        );
        fails(
            &["rank", &f, "--pose", "0,1,2"],
            &[&f, "--pose", "cable 1", "coincides with its anchor"],
        );
    }

    #[test]
    fn anchor_below_its_attachment() {
        // A_1 lowered to z = 1 while the platform is at z = 2: cable 1 would pull downward.
        let d = TempDir::new("not_suspended");
        let f = d.file(
            "robot.toml",
            &example_text().replacen(
                "[-7.17512, -5.24398, 5.46246]",
                "[-7.17512, -5.24398, 1.0]",
                1,
            ),
        );
        fails(
            &["ccs", &f, "--pose", "0,1,2"],
            &[&f, "--pose", "cable 1", "not suspended"],
        );
    }

    #[test]
    fn pose_outside_the_frame() {
        fails_on_example(
            &["ccs", "rank"],
            &[
                (
                    &["--pose", "100,1,2"],
                    &["--pose", "outside the frame", "x = 100"],
                ),
                (
                    &["--pose", "0,1,6"],
                    &["--pose", "outside the frame", "z = 6"],
                ),
            ],
        );
    }

    #[test]
    fn option_values_out_of_their_domain() {
        let at = |flag: &'static str, value: &'static str| ["--pose", "0,1,2", flag, value];
        let cases: Vec<([&str; 4], &[&str])> = vec![
            (at("--tol", "-1"), &["--tol", "positive", "-1"]),
            (at("--tol", "0"), &["--tol", "positive"]),
            (at("--tol", "abc"), &["--tol", "abc"]),
            (at("--tol", "nan"), &["--tol"]),
            (at("--max-radius", "-2"), &["--max-radius", "positive"]),
            (at("--max-boxes", "0"), &["--max-boxes", "positive integer"]),
            (
                at("--max-boxes", "-5"),
                &["--max-boxes", "positive integer"],
            ),
        ];
        let cases: Vec<(&[&str], &[&str])> = cases.iter().map(|(a, m)| (&a[..], *m)).collect();
        fails_on_example(&["rank"], &cases);
    }

    #[test]
    fn usage_errors_exit_with_2() {
        for args in [
            &["ccs", &*example()][..],
            &["frobnicate"][..],
            &["ccs", &*example(), "--pose", "0,1,2", "--bogus"][..],
            &[][..],
        ] {
            let o = common::run_expect(args, 2);
            assert!(!stderr(&o).contains("panicked"));
        }
    }
}

mod help {
    use super::*;

    #[test]
    fn each_subcommand_help_has_an_example() {
        for cmd in ["ccs", "rank"] {
            for flag in ["--help", "-h"] {
                let o = cablerank(&[cmd, flag]);
                assert_eq!(o.status.code(), Some(0));
                let out = stdout(&o);
                assert!(
                    out.contains("xample"),
                    "cablerank {cmd} {flag} shows no example:\n{out}"
                );
                assert!(
                    out.contains(&format!(
                        "cablerank {cmd} examples/merlet2015-8cable.toml --pose 0,1,2"
                    )),
                    "{out}"
                );
            }
        }
    }

    #[test]
    fn top_level_help_documents_the_exit_codes() {
        let o = cablerank(&["--help"]);
        assert_eq!(o.status.code(), Some(0));
        let out = stdout(&o);
        assert!(
            out.contains("EXIT STATUS") && out.contains("bad input") && out.contains("usage error"),
            "{out}"
        );
        assert!(out.contains("ccs") && out.contains("rank"), "{out}");
    }

    #[test]
    fn every_flag_has_a_long_help() {
        let o = cablerank(&["rank", "--help"]);
        let out = stdout(&o);
        let flags = [
            "--pose",
            "--rpy",
            "--json",
            "--tol",
            "--max-radius",
            "--max-boxes",
        ];
        assert_has_all(&out, &flags);
        let o = cablerank(&["ccs", "--help"]);
        assert!(stdout(&o).contains("--valid-only"));
    }

    #[test]
    fn version() {
        let o = cablerank(&["--version"]);
        assert_eq!(o.status.code(), Some(0));
        assert!(stdout(&o).starts_with("cablerank "), "{}", stdout(&o));
    }
}

// ---------------------------------------------------------------------------------------
// subcc (criterion 2)

#[test]
fn subcc_json_paper_case_every_valid_cc_is_safe() {
    let out = cablerank(&["subcc", &example(), "--pose", "0,1,2", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["radius"], 0.03);
    assert_eq!(v["max_rotation"], 0.1);
    let ccs = v["configurations"].as_array().unwrap();
    assert_eq!(ccs.len(), 4);
    for c in ccs {
        assert_eq!(c["verdict"], "safe");
        let subsets = c["subsets"].as_array().unwrap();
        assert_eq!(subsets.len(), 62);
        for s in subsets {
            assert_eq!(s["result"], "no_solution");
            assert!(s["solutions"].as_array().unwrap().is_empty());
            assert!(!s["cables"].as_array().unwrap().is_empty());
        }
        assert!(c["safe_radius"].is_null());
    }
}

#[test]
fn subcc_one_cc_with_safe_radius_table() {
    let out = cablerank(&[
        "subcc",
        &example(),
        "--pose",
        "1,0,2",
        "--cc",
        "3,4,5,6,7,8",
        "--safe-radius",
        "--safe-radius-cap",
        "0.05",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("3 4 5 6 7 8  safe"), "{text}");
    assert!(text.contains("safe radius >= 0.05 m (the cap)"), "{text}");
}

#[test]
fn subcc_bad_input_exits_1_with_the_option_named() {
    for (args, needle) in [
        (vec!["--cc", "3,4,5,6,7"], "--cc"),
        (vec!["--cc", "1,2,3,4,5,7"], "valid at the pose"),
        (vec!["--cc", "a,b"], "--cc"),
        (vec!["--radius", "-1"], "--radius"),
        (vec!["--max-rotation", "x"], "--max-rotation"),
        (vec!["--max-boxes", "0"], "--max-boxes"),
    ] {
        let mut all = vec!["subcc", &example_str(), "--pose", "0,1,2"];
        all.extend(args.iter().copied());
        let out = cablerank(&all);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains(needle) && err.starts_with("cablerank: error:"),
            "{args:?}: {err}"
        );
    }
}

fn example_str() -> &'static str {
    Box::leak(example().into_boxed_str())
}
