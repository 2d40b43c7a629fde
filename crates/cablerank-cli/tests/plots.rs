//! Integration tests of `--plot` (issue 4, "Pictures"): the SVG is well-formed XML, has one
//! legend entry per CC valid somewhere and one stretch (and one timeline bar) per validity
//! interval of the JSON of `segments`, and very short intervals are in the picture.

mod common;
use common::{cablerank, example, ok, tmp};
use serde_json::Value;
use std::collections::BTreeMap;

/// CC name "3 4 5 6 7 8" -> number of validity intervals, from `segments --json`.
fn intervals_of(json: &str) -> BTreeMap<String, Vec<(f64, f64)>> {
    let v: Value = serde_json::from_str(json).unwrap();
    let mut m = BTreeMap::new();
    for c in v["configurations"].as_array().unwrap() {
        let iv = c["intervals"].as_array().unwrap();
        if iv.is_empty() {
            continue;
        }
        let name = c["cables"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap().to_string())
            .collect::<Vec<_>>()
            .join(" ");
        m.insert(
            name,
            iv.iter()
                .map(|i| {
                    (
                        i["start"]["lo"].as_f64().unwrap(),
                        i["end"]["hi"].as_f64().unwrap(),
                    )
                })
                .collect(),
        );
    }
    m
}

/// Check the SVG against the JSON; returns the stretches as (cc, t0, t1).
fn check(svg: &str, expected: &BTreeMap<String, Vec<(f64, f64)>>) -> Vec<(String, f64, f64)> {
    let doc = roxmltree::Document::parse(svg).expect("well-formed XML");
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    let class_has = |n: &roxmltree::Node, c: &str| {
        n.attribute("class")
            .map(|s| s.split_whitespace().any(|w| w == c))
            .unwrap_or(false)
    };
    let legend: Vec<String> = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "g" && class_has(n, "legend-entry"))
        .map(|n| n.attribute("data-cc").unwrap().to_string())
        .collect();
    assert_eq!(legend, expected.keys().cloned().collect::<Vec<_>>());
    // Each legend entry's text says "CC 3 4 5 6 7 8".
    for n in doc
        .descendants()
        .filter(|n| n.tag_name().name() == "g" && class_has(n, "legend-entry"))
    {
        let t: String = n
            .descendants()
            .filter(|d| d.is_text())
            .map(|d| d.text().unwrap())
            .collect();
        assert_eq!(t, format!("CC {}", n.attribute("data-cc").unwrap()));
    }
    let stretches: Vec<(String, f64, f64)> = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "path" && class_has(n, "stretch"))
        .map(|n| {
            (
                n.attribute("data-cc").unwrap().to_string(),
                n.attribute("data-t0").unwrap().parse().unwrap(),
                n.attribute("data-t1").unwrap().parse().unwrap(),
            )
        })
        .collect();
    let bars = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "rect" && class_has(n, "bar"))
        .count();
    let total: usize = expected.values().map(|v| v.len()).sum();
    assert_eq!(stretches.len(), total, "one path per validity stretch");
    assert_eq!(bars, total, "one timeline bar per validity stretch");
    for (cc, iv) in expected {
        let got: Vec<(f64, f64)> = stretches
            .iter()
            .filter(|s| &s.0 == cc)
            .map(|s| (s.1, s.2))
            .collect();
        assert_eq!(got.len(), iv.len(), "CC {cc}");
        for (g, e) in got.iter().zip(iv) {
            assert!(
                (g.0 - e.0).abs() <= 1e-12 * (1.0 + e.0.abs()),
                "CC {cc}: {g:?} vs {e:?}"
            );
            assert!(
                (g.1 - e.1).abs() <= 1e-12 * (1.0 + e.1.abs()),
                "CC {cc}: {g:?} vs {e:?}"
            );
        }
    }
    stretches
}

/// `segments` along the unit circle at z = 2 for `t` in `range`: the SVG of `--plot` (in a
/// file `name`) and the intervals of `--json`.
fn circle_plot_and_json(name: &str, range: &str) -> (String, BTreeMap<String, Vec<(f64, f64)>>) {
    let file = tmp(name);
    let f = file.to_str().unwrap();
    let r = example();
    let args = ["segments", &r, "--path", "cos(t), sin(t), 2", "--t", range];
    let json = ok(&[&args[..], &["--json"]].concat());
    ok(&[&args[..], &["--plot", f]].concat());
    (std::fs::read_to_string(&file).unwrap(), intervals_of(&json))
}

#[test]
fn arc_plot_matches_the_json() {
    let (svg, expected) = circle_plot_and_json("arc.svg", "0:pi/2");
    assert!(!expected.is_empty());
    check(&svg, &expected);
    assert!(svg.contains("x (m)") && svg.contains("y (m)"));
}

#[test]
fn full_circle_shows_the_very_short_stretch() {
    let (svg, expected) = circle_plot_and_json("circle.svg", "0:2*pi");
    let stretches = check(&svg, &expected);
    // CC 2 3 4 6 7 8 is valid on t in [2.465475318, 2.465589797] (about 0.1 mm of path).
    let is_short = |cc: Option<&str>, t0: Option<&str>| {
        cc == Some("2 3 4 6 7 8")
            && t0.map(|t| (t.parse::<f64>().unwrap() - 2.465475318).abs() < 1e-8) == Some(true)
    };
    let short: Vec<&(String, f64, f64)> = stretches
        .iter()
        .filter(|s| is_short(Some(&s.0), Some(&s.1.to_string())))
        .collect();
    assert_eq!(short.len(), 1, "{stretches:?}");
    assert!((short[0].2 - 2.465589797).abs() < 1e-8, "{short:?}");
    // Drawn as a visible dot (round cap of a zero-length stroke) with a ring.
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let n = doc
        .descendants()
        .find(|n| {
            n.tag_name().name() == "path"
                && is_short(n.attribute("data-cc"), n.attribute("data-t0"))
        })
        .unwrap();
    assert!(n.attribute("class").unwrap().contains("short"));
    assert_eq!(n.attribute("stroke-linecap"), Some("round"));
    let w: f64 = n.attribute("stroke-width").unwrap().parse().unwrap();
    assert!(w >= 3.0);
}

#[test]
fn rank_path_plot_has_the_index_panel() {
    let file = tmp("rank.svg");
    let f = file.to_str().unwrap();
    let r = example();
    let args = ["rank", &r, "--path", "cos(t), sin(t), 2", "--t", "0:pi/2"];
    let json = ok(&[&args[..], &["--json"]].concat());
    ok(&[&args[..], &["--plot", f]].concat());
    let svg = std::fs::read_to_string(&file).unwrap();
    let v: Value = serde_json::from_str(&json).unwrap();
    let whole: Vec<String> = v["configurations"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["valid_on_whole_path"] == true)
        .map(|c| {
            c["cables"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_u64().unwrap().to_string())
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect();
    let doc = roxmltree::Document::parse(&svg).expect("well-formed XML");
    let curves: Vec<&str> = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("index-curve"))
        .map(|n| n.attribute("data-cc").unwrap())
        .collect();
    assert_eq!(curves, whole);
    let lines = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("path-index"))
        .count();
    assert_eq!(lines, whole.len());
    let argmins = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("argmin"))
        .count();
    assert_eq!(argmins, whole.len());
}

#[test]
fn png_is_rasterised_and_pose_or_other_names_are_refused() {
    let r = example();
    let file = tmp("circle.png");
    let f = file.to_str().unwrap();
    ok(&["segments", &r, "--circle", "1,0,2,0.4", "--plot", f]);
    let png = std::fs::read(&file).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let o = cablerank(&["segments", &r, "--circle", "1,0,2,0.4", "--plot", "x.pdf"]);
    assert_eq!(o.status.code(), Some(1));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("--plot") && e.contains(".svg"), "{e}");
    let o = cablerank(&["rank", &r, "--pose", "1,0,2", "--plot", "x.svg"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("path"));
}
