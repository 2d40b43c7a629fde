//! Import of robots from other tools' files (`robot::import`), on the real files in
//! `<repo>/../shared/data/imports` (or `$CABLERANK_SHARED/data/imports`): WireX's CoGiRo,
//! IPAnema and Segesta `.wcrfx`, CASPR's CoGiRo model. Grouped by theme: WireX, CASPR,
//! refusal of robots that are not suspended, bad files, `Robot::load` and round trips.

mod common;

use cablerank::robot::{from_toml_str, import, import_with, to_toml_string, ImportOptions};
use cablerank::{configurations, Pose, Robot, Source, Status};
use common::{example_robot, shared_dir};
use std::path::PathBuf;

fn imports() -> PathBuf {
    shared_dir().join("data/imports")
}

fn path(rel: &str) -> String {
    let p = imports().join(rel);
    assert!(p.is_file(), "missing shared import file {}", p.display());
    p.to_string_lossy().into_owned()
}

fn wirex(name: &str) -> String {
    path(&format!("wirex/{name}.wcrfx"))
}

fn caspr_cables() -> String {
    path("caspr-CoGiRo/CoGiRo_cables.xml")
}

fn caspr_bodies() -> String {
    path("caspr-CoGiRo/CoGiRo_bodies.xml")
}

/// A directory for one test's files, unique to the process and the test.
struct TempDir(PathBuf);

impl TempDir {
    fn new(test: &str) -> TempDir {
        let p =
            std::env::temp_dir().join(format!("cablerank-import-{}-{test}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).unwrap();
        TempDir(p)
    }
    fn file(&self, name: &str, text: &str) -> String {
        let p = self.0.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_string_lossy().into_owned()
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn read(p: &str) -> String {
    std::fs::read_to_string(p).unwrap()
}

fn valid_ccs(robot: &Robot, pos: [f64; 3]) -> Vec<Vec<usize>> {
    configurations(robot, &Pose::new(pos).unwrap())
        .unwrap()
        .into_iter()
        .filter(|c| c.status == Status::Valid)
        .map(|c| c.cables)
        .collect()
}

fn close(a: [f64; 3], b: [f64; 3], tol: f64) -> bool {
    (0..3).all(|k| (a[k] - b[k]).abs() <= tol)
}

mod wirex {
    use super::*;

    #[test]
    fn cogiro_has_the_geometry_of_the_example_robot_within_1e_3() {
        let imp = import(&wirex("CoGiRo"), None).unwrap();
        let r = &imp.robot;
        let ex = example_robot();
        assert_eq!(imp.format, "WireX .wcrfx");
        assert_eq!(r.name(), "CoGiRo");
        assert_eq!(r.num_cables(), 8);
        for (i, (a, b)) in r.cables().iter().zip(ex.cables()).enumerate() {
            for (what, x, y) in [
                ("anchor", a.anchor, b.anchor),
                ("attachment", a.attachment, b.attachment),
            ] {
                assert!(close(x, y, 1e-3), "cable {}: {what} {x:?} vs {y:?}", i + 1);
            }
        }
        assert_eq!(r.cables()[0].anchor, [-7.175, -5.244, 5.462]);
        assert_eq!(r.cables()[0].name.as_deref(), Some("chain 1"));
        assert_eq!(imp.reference_pose, None);
    }

    #[test]
    fn cogiro_carries_the_placeholder_mass_and_centre_of_gravity_over_with_a_warning() {
        let imp = import(&wirex("CoGiRo"), None).unwrap();
        assert_eq!(imp.robot.mass(), 25.0);
        assert_eq!(imp.robot.center_of_mass(), [0.0, 1.0, 0.2]);
        let w = imp.warnings.join("\n");
        assert!(
            w.contains("placeholder") && w.contains("--mass") && w.contains("--center-of-mass"),
            "{w}"
        );
        assert!(w.contains("outside the platform"), "{w}");
        assert!(imp.notes.is_empty(), "{:?}", imp.notes);
    }

    #[test]
    fn cogiro_lists_what_is_not_carried_over() {
        let d = import(&wirex("CoGiRo"), None).unwrap().dropped.join("\n");
        for word in [
            "pulleys",
            "radius",
            "0.1 m for all 8",
            "a11..a33",
            "IPAnema-Winde",
            "inertia",
            "<cable \"defaultCable\">",
            "elasticity",
            "breaking_load",
            "<winch",
        ] {
            assert!(d.contains(word), "{word:?} not in the dropped list:\n{d}");
        }
    }

    /// The acceptance point of issue 7: with the placeholder centre of gravity replaced by
    /// the platform origin (`cablerank import CoGiRo.wcrfx --mass 1 --center-of-mass 0,0,0`),
    /// the valid CCs at (0, 1, 2) are the example robot's.
    #[test]
    fn cogiro_with_its_centre_of_mass_at_the_origin_has_the_valid_ccs_of_the_example_at_0_1_2() {
        let ex = valid_ccs(&example_robot(), [0.0, 1.0, 2.0]);
        assert_eq!(ex.len(), 4, "{ex:?}");
        let opts = ImportOptions {
            mass: Some(1.0),
            center_of_mass: Some([0.0; 3]),
            ..Default::default()
        };
        let imp = import_with(&wirex("CoGiRo"), &opts).unwrap();
        assert_eq!(imp.robot.mass(), 1.0);
        assert_eq!(valid_ccs(&imp.robot, [0.0, 1.0, 2.0]), ex);
        // The mass scales the tensions only: the file's 25 kg gives the same valid CCs.
        let opts = ImportOptions {
            center_of_mass: Some([0.0; 3]),
            ..Default::default()
        };
        let imp = import_with(&wirex("CoGiRo"), &opts).unwrap();
        assert_eq!(valid_ccs(&imp.robot, [0.0, 1.0, 2.0]), ex);
        let n = imp.notes.join("\n");
        assert!(
            n.contains("(0, 0, 0) m (--center-of-mass) instead of the file's (0, 1, 0.2) m"),
            "{n}"
        );
        let w = imp.warnings.join("\n");
        assert!(
            w.contains("mass (25 kg) is a placeholder") && !w.contains("centre of gravity ((0"),
            "{w}"
        );
    }

    /// What the placeholder does: G 1 m off the platform's centre (outside the platform)
    /// leaves no CC valid at (0, 1, 2).
    #[test]
    fn cogiro_with_the_placeholder_centre_of_gravity_has_other_valid_ccs() {
        let imp = import(&wirex("CoGiRo"), None).unwrap();
        let v = valid_ccs(&imp.robot, [0.0, 1.0, 2.0]);
        assert_ne!(v, valid_ccs(&example_robot(), [0.0, 1.0, 2.0]));
        assert!(v.is_empty(), "{v:?}");
    }

    #[test]
    fn the_options_are_checked() {
        let e = import_with(
            &wirex("CoGiRo"),
            &ImportOptions {
                mass: Some(-1.0),
                ..Default::default()
            },
        )
        .unwrap_err();
        assert!(
            e.to_string().starts_with("mass: ") && e.kind() == "invalid_argument",
            "{e}"
        );
        let e = import_with(
            &wirex("CoGiRo"),
            &ImportOptions {
                center_of_mass: Some([0.0, f64::NAN, 0.0]),
                ..Default::default()
            },
        )
        .unwrap_err();
        assert!(e.to_string().starts_with("center_of_mass: "), "{e}");
    }

    #[test]
    fn a_file_without_a_platform_needs_the_mass_option() {
        let t = TempDir::new("no-platform");
        let text = read(&wirex("CoGiRo"));
        let start = text.find("<platform name=").unwrap();
        let end = text.find("</platform>").unwrap() + "</platform>".len();
        let p = t.file(
            "NoPlatform.wcrfx",
            &format!("{}{}", &text[..start], &text[end..]),
        );
        let e = import(&p, None).unwrap_err();
        let msg = e.to_string();
        assert!(
            e.kind() == "field" && msg.contains("robot.platform@mass") && msg.contains("--mass"),
            "{msg}"
        );
        let opts = ImportOptions {
            mass: Some(1.0),
            center_of_mass: Some([0.0; 3]),
            ..Default::default()
        };
        assert_eq!(import_with(&p, &opts).unwrap().robot.mass(), 1.0);
    }
}

mod caspr {
    use super::*;

    const ANCHORS: [[f64; 3]; 8] = [
        [-7.1775, -5.4361, 5.3911],
        [-7.4594, -5.1504, 5.3999],
        [-7.3911, 5.1940, 5.3976],
        [-7.1026, 5.4753, 5.4094],
        [7.2398, 5.3759, 5.4093],
        [7.5208, 5.0851, 5.4200],
        [7.4461, -5.2539, 5.3874],
        [7.1608, -5.5342, 5.3973],
    ];
    const ATTACHMENTS: [[f64; 3]; 8] = [
        [0.5032, -0.4928, 0.0],
        [-0.5097, 0.3508, 0.9976],
        [-0.5032, -0.2700, 0.0],
        [0.4960, 0.3561, 0.9996],
        [-0.5032, 0.4928, 0.0],
        [0.4998, -0.3404, 0.9991],
        [0.5021, 0.2750, -0.0007],
        [-0.5045, -0.3463, 0.9976],
    ];

    #[test]
    fn cogiro_imports_with_its_mass_centre_of_mass_and_anchors() {
        let imp = import(&caspr_cables(), None).unwrap();
        let r = &imp.robot;
        assert_eq!(imp.format, "CASPR model XML");
        assert_eq!(imp.sources, vec![caspr_cables(), caspr_bodies()]);
        assert_eq!(r.name(), "CoGiRo");
        assert_eq!(r.mass(), 91.058);
        assert_eq!(r.center_of_mass(), [-0.034, -0.013, 0.264]);
        assert_eq!(r.gravity(), 9.81);
        assert_eq!(r.num_cables(), 8);
        for (i, c) in r.cables().iter().enumerate() {
            assert_eq!(c.anchor, ANCHORS[i], "cable {}", i + 1);
            assert_eq!(c.attachment, ATTACHMENTS[i], "cable {}", i + 1);
            assert_eq!(c.name.as_deref(), Some(format!("cable {}", i + 1).as_str()));
            // the cables' force limits are carried as tension limits (issue 15)
            assert_eq!((c.tau_min, c.tau_max), (100.0, 5000.0), "cable {}", i + 1);
        }
        assert_eq!(imp.reference_pose, Some([0.0, 0.0, 2.0]));
        let w = imp.warnings.join("\n");
        assert!(
            w.contains("force_min (100 N for all 8)") && w.contains("force_max (5000 N for all 8)"),
            "{w}"
        );
        let d = imp.dropped.join("\n");
        assert!(!d.contains("force_min"), "{d}");
        for word in ["inertia", "q_min", "end_location"] {
            assert!(d.contains(word), "{word:?} not in the dropped list:\n{d}");
        }
    }

    #[test]
    fn the_bodies_file_can_be_given() {
        let t = TempDir::new("bodies-given");
        let cables = t.file("robot.xml", &read(&caspr_cables()));
        let bodies = t.file("masses.xml", &read(&caspr_bodies()));
        let imp = import(&cables, Some(&bodies)).unwrap();
        assert_eq!(imp.robot.mass(), 91.058);
        assert_eq!(imp.sources, vec![cables.clone(), bodies]);
        // Without --bodies, a name not ending in `_cables.xml` says how to give it.
        let e = import(&cables, None).unwrap_err();
        assert!(
            e.to_string().contains("--bodies") && e.to_string().contains("_cables.xml"),
            "{e}"
        );
    }

    #[test]
    fn a_missing_bodies_file_is_named_unless_mass_and_centre_of_mass_are_given() {
        let t = TempDir::new("bodies-missing");
        let cables = t.file("Lone_cables.xml", &read(&caspr_cables()));
        let e = import(&cables, None).unwrap_err();
        let msg = e.to_string();
        assert_eq!(e.kind(), "io");
        assert!(
            msg.contains("Lone_bodies.xml")
                && msg.contains("--bodies")
                && msg.contains("bodies file"),
            "{msg}"
        );
        let opts = ImportOptions {
            mass: Some(91.0),
            center_of_mass: Some([0.0, 0.0, 0.3]),
            ..Default::default()
        };
        let imp = import_with(&cables, &opts).unwrap();
        assert_eq!(imp.robot.mass(), 91.0);
        assert_eq!(imp.robot.name(), "Lone");
        assert_eq!(imp.reference_pose, None);
        assert!(
            imp.warnings.join(" ").contains("no CASPR bodies file"),
            "{:?}",
            imp.warnings
        );
        // A given --bodies that does not exist is an error even with both options.
        let mut opts = opts;
        opts.bodies = Some(t.0.join("nope.xml").to_string_lossy().into_owned());
        assert_eq!(import_with(&cables, &opts).unwrap_err().kind(), "io");
    }

    #[test]
    fn attachments_relative_to_the_centre_of_mass_are_moved_to_the_joint_frame() {
        let t = TempDir::new("com-reference");
        let text = read(&caspr_cables()).replacen(
            "attachment_reference=\"joint\"",
            "attachment_reference=\"com\"",
            1,
        );
        let cables = t.file("M_cables.xml", &text);
        t.file("M_bodies.xml", &read(&caspr_bodies()));
        let imp = import(&cables, None).unwrap();
        let b = imp.robot.cables()[0].attachment;
        assert!(
            close(b, [0.5032 - 0.034, -0.4928 - 0.013, 0.264], 1e-15),
            "{b:?}"
        );
        assert_eq!(imp.robot.cables()[1].attachment, ATTACHMENTS[1]);
        assert!(imp
            .warnings
            .join(" ")
            .contains("attachment_reference=\"com\""));
    }

    #[test]
    fn the_bodies_file_alone_is_refused_with_a_pointer_to_the_cables_file() {
        let e = import(&caspr_bodies(), None).unwrap_err();
        assert!(
            e.kind() == "field" && e.to_string().contains("cables file"),
            "{e}"
        );
    }

    /// The bytes of the first `<tag ...>...</tag>` element of `text`.
    fn element_span(text: &str, tag: &str) -> std::ops::Range<usize> {
        let start = text.find(&format!("<{tag}")).unwrap();
        let close = format!("</{tag}>");
        start..text.find(&close).unwrap() + close.len()
    }

    #[test]
    fn a_model_of_several_links_is_refused() {
        let t = TempDir::new("two-links");
        let bodies = read(&caspr_bodies());
        let std::ops::Range { start, end } = element_span(&bodies, "link_rigid");
        let two = format!(
            "{}{}{}",
            &bodies[..end],
            &bodies[start..end].replace("num=\"1\"", "num=\"2\""),
            &bodies[end..]
        );
        let cables = t.file("Two_cables.xml", &read(&caspr_cables()));
        let b = t.file("Two_bodies.xml", &two);
        let e = import(&cables, None).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains(&b)
                && msg.contains("exactly one <link_rigid>")
                && msg.contains("2 elements"),
            "{msg}"
        );
    }

    #[test]
    fn the_default_cable_set_is_read() {
        let t = TempDir::new("cable-sets");
        let text = read(&caspr_cables());
        let std::ops::Range {
            start: body_start,
            end: body_end,
        } = element_span(&text, "cable_set");
        let other = text[body_start..body_end]
            .replace("id=\"original\"", "id=\"moved\"")
            .replace("-7.1775 -5.4361 5.3911", "-7 -5 5");
        let both = format!("{}{}{}", &text[..body_start], other, &text[body_start..]);
        t.file("S_bodies.xml", &read(&caspr_bodies()));
        let imp = import(&t.file("S_cables.xml", &both), None).unwrap();
        assert_eq!(imp.robot.cables()[0].anchor, ANCHORS[0]);
        assert!(
            imp.dropped.join(" ").contains("\"moved\""),
            "{:?}",
            imp.dropped
        );
        let e = import(
            &t.file(
                "S_cables.xml",
                &both.replace(
                    "default_cable_set=\"original\"",
                    "default_cable_set=\"nope\"",
                ),
            ),
            None,
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("cables@default_cable_set")
                && e.to_string().contains("\"moved\""),
            "{e}"
        );
    }
}

mod not_suspended {
    use super::*;

    #[test]
    fn ipanema_is_refused_naming_its_lower_anchors() {
        let e = import(&wirex("IPAnema"), None).unwrap_err();
        let msg = e.to_string();
        assert_eq!(e.kind(), "not_suspended_robot");
        for word in [
            wirex("IPAnema").as_str(),
            "not a suspended robot",
            "anchors 5-8 are at z = 0",
            "2 m below",
            "z = 2",
            "suspended CDPRs only",
            "--allow-not-suspended",
        ] {
            assert!(msg.contains(word), "{word:?} not in: {msg}");
        }
    }

    #[test]
    fn segesta_is_refused_naming_its_lower_anchors() {
        let e = import(&wirex("Segesta"), None).unwrap_err();
        let msg = e.to_string();
        assert_eq!(e.kind(), "not_suspended_robot");
        assert!(
            msg.contains("anchors 1, 3, 5, 7 are at z = 0") && msg.contains("1 m below"),
            "{msg}"
        );
    }

    #[test]
    fn both_import_with_the_override_and_a_warning() {
        for (name, n) in [("IPAnema", 8), ("Segesta", 8)] {
            let opts = ImportOptions {
                allow_not_suspended: true,
                ..Default::default()
            };
            let imp = import_with(&wirex(name), &opts).unwrap();
            assert_eq!(imp.robot.num_cables(), n);
            let w = imp.warnings.join("\n");
            assert!(
                w.contains("not a suspended robot") && w.contains("imported anyway"),
                "{name}: {w}"
            );
        }
        // Analyses then reject poses where a cable pulls down, as for any robot.
        let imp = import_with(
            &wirex("IPAnema"),
            &ImportOptions {
                allow_not_suspended: true,
                ..Default::default()
            },
        )
        .unwrap();
        let e = configurations(&imp.robot, &Pose::new([0.0, 0.0, 1.0]).unwrap()).unwrap_err();
        assert_eq!(e.kind(), "not_suspended");
    }

    #[test]
    fn robot_load_refuses_them_too() {
        assert_eq!(
            Robot::load(&wirex("IPAnema")).unwrap_err().kind(),
            "not_suspended_robot"
        );
    }

    #[test]
    fn the_cogiro_files_and_the_example_are_suspended() {
        let ex = example_robot();
        assert!(
            cablerank::robot::check_suspended(&ex, Some([0.0, 1.0, 2.0]), &Source::Memory).is_ok()
        );
        // A reference pose with the platform above some anchor is refused.
        let e = cablerank::robot::check_suspended(&ex, Some([0.0, 0.0, 5.0]), &Source::Memory)
            .unwrap_err();
        assert!(e.to_string().contains("reference pose (0, 0, 5)"), "{e}");
    }
}

mod bad_files {
    use super::*;

    #[test]
    fn truncated_xml_is_a_syntax_error_naming_the_file() {
        let t = TempDir::new("truncated");
        for (name, src) in [
            ("CoGiRo.wcrfx", wirex("CoGiRo")),
            ("T_cables.xml", caspr_cables()),
        ] {
            let text = read(&src);
            let p = t.file(name, &text[..text.len() / 2]);
            let e = import(&p, None).unwrap_err();
            assert_eq!(e.kind(), "syntax", "{e}");
            assert!(
                e.to_string().contains(&p) && e.to_string().contains("not a valid XML file"),
                "{e}"
            );
            assert_eq!(Robot::load(&p).unwrap_err().kind(), "syntax");
        }
        // A truncated bodies file is named too.
        let cables = t.file("B_cables.xml", &read(&caspr_cables()));
        let bodies = read(&caspr_bodies());
        let b = t.file("B_bodies.xml", &bodies[..bodies.len() - 40]);
        let e = import(&cables, None).unwrap_err();
        assert!(e.kind() == "syntax" && e.to_string().contains(&b), "{e}");
    }

    #[test]
    fn a_missing_attribute_is_a_field_error_naming_element_and_attribute() {
        let t = TempDir::new("missing-attribute");
        let text = read(&wirex("CoGiRo"));
        // chain 3's base: remove y="5.236000".
        let p = t.file("NoY.wcrfx", &text.replacen(" y=\"5.236000\"", "", 1));
        let e = import(&p, None).unwrap_err();
        let msg = e.to_string();
        assert_eq!(e.kind(), "field");
        common::assert_has_all(&msg, &[&p, "chain[3].base@y", "missing", "line 13"]);
        // Not a number.
        let p = t.file(
            "BadX.wcrfx",
            &text.replacen("x=\"0.503000\"", "x=\"0.5.03\"", 1),
        );
        let msg = import(&p, None).unwrap_err().to_string();
        common::assert_has_all(&msg, &["chain[1].platform@x", "\"0.5.03\"", "in metres"]);
        // NaN is not a finite number.
        let p = t.file(
            "Nan.wcrfx",
            &text.replacen("mass=\"25.000000\"", "mass=\"nan\"", 1),
        );
        assert!(import(&p, None)
            .unwrap_err()
            .to_string()
            .contains("robot.platform@mass"));
    }

    #[test]
    fn caspr_field_errors_name_the_element() {
        let t = TempDir::new("caspr-fields");
        t.file("F_bodies.xml", &read(&caspr_bodies()));
        let text = read(&caspr_cables());
        let no_ref = text.replacen(
            "<cable_ideal name=\"cable 2\" attachment_reference=\"joint\">",
            "<cable_ideal name=\"cable 2\">",
            1,
        );
        // The cables file `text` is refused, naming every needle.
        let refused = |text: &str, needles: &[&str]| {
            let e = import(&t.file("F_cables.xml", text), None).unwrap_err();
            common::assert_has_all(&e.to_string(), needles);
        };
        let field = "cable_set[original].cable_ideal[2]@attachment_reference";
        refused(&no_ref, &[field, "missing"]);
        let bad_loc = text.replacen("-7.4594 -5.1504 5.3999", "-7.4594 -5.1504", 1);
        let field = "cable_set[original].cable_ideal[2].attachments.attachment[1].location";
        refused(&bad_loc, &[field, "three numbers"]);
        let bad_link = text.replacen("<link>1</link>", "<link>2</link>", 1);
        refused(&bad_link, &["attachment[2].link", "\"2\""]);
        // The bodies file's fields are named in the bodies file.
        let b = t.file(
            "F_bodies.xml",
            &read(&caspr_bodies()).replace("<mass>91.058</mass>", "<mass>heavy</mass>"),
        );
        refused(&text, &[&b, "link_rigid[1].physical.mass"]);
    }

    #[test]
    fn another_xml_file_is_refused_by_its_root_element() {
        let t = TempDir::new("other-xml");
        let e = import(&t.file("x.xml", "<?xml version=\"1.0\"?><svg/>"), None).unwrap_err();
        assert!(
            e.kind() == "field"
                && e.to_string().contains("<svg>")
                && e.to_string().contains("WireX"),
            "{e}"
        );
    }

    #[test]
    fn a_missing_file_is_an_io_error() {
        let e = Robot::load("/nonexistent/robot.wcrfx").unwrap_err();
        assert!(
            e.kind() == "io" && e.to_string().contains("/nonexistent/robot.wcrfx"),
            "{e}"
        );
    }
}

mod load_and_round_trip {
    use super::*;

    #[test]
    fn robot_load_dispatches_on_the_extension() {
        assert_eq!(
            Robot::load(&wirex("CoGiRo")).unwrap(),
            import(&wirex("CoGiRo"), None).unwrap().robot
        );
        assert_eq!(
            Robot::load(&caspr_cables()).unwrap(),
            import(&caspr_cables(), None).unwrap().robot
        );
        let t = TempDir::new("upper-case");
        let p = t.file("COGIRO.WCRFX", &read(&wirex("CoGiRo")));
        assert_eq!(Robot::load(&p).unwrap().num_cables(), 8);
    }

    #[test]
    fn toml_still_loads() {
        let r = example_robot();
        assert_eq!(r.name(), "merlet2015-8cable");
        assert_eq!(r.num_cables(), 8);
        assert_eq!(r.cables()[0].name.as_deref(), Some("c1"));
    }

    #[test]
    fn import_then_toml_then_load_gives_the_same_robot() {
        let t = TempDir::new("round-trip");
        for (src, name) in [(wirex("CoGiRo"), "w.toml"), (caspr_cables(), "c.toml")] {
            let r = import(&src, None).unwrap().robot;
            let text = to_toml_string(&r);
            assert_eq!(from_toml_str(&text, Source::Memory).unwrap(), r);
            assert_eq!(Robot::load(&t.file(name, &text)).unwrap(), r);
        }
        let opts = ImportOptions {
            allow_not_suspended: true,
            ..Default::default()
        };
        let r = import_with(&wirex("Segesta"), &opts).unwrap().robot;
        assert_eq!(
            Robot::load(&t.file("s.toml", &to_toml_string(&r))).unwrap(),
            r
        );
    }
}
