//! Integration tests of `cablerank report`: the page is self-contained (no script, no
//! external resource), has the sections of what was asked, shows the numbers of `ccs`,
//! `rank`, `subcc` and `rank --path` (their JSON documents are the reference), its pictures
//! are well-formed SVG with the best CC's cables taut, and bad input is refused with a
//! message naming the option or the file. (The page is rendered in headless Chromium by
//! python/tests/test_report.py.)

mod common;
use cablerank_cli::text::sig_directed;
use common::{cablerank, example, json, ok, stderr, tmp};
use serde_json::Value;

fn report(name: &str, extra: &[&str]) -> String {
    let out = tmp(name);
    let o = out.to_string_lossy().into_owned();
    let ex = example();
    let mut args = vec!["report", ex.as_str()];
    args.extend_from_slice(extra);
    args.extend_from_slice(&["-o", &o]);
    let printed = ok(&args);
    assert!(printed.starts_with("wrote "), "{printed}");
    std::fs::read_to_string(&out).unwrap()
}

fn cc_text(v: &Value) -> String {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_u64().unwrap().to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

/// Outward-rounded bounds as the report prints them.
/// The enclosure `e` of a JSON document (`{"lo": .., "hi": ..}`) as the page prints it.
fn bounds(e: &Value) -> String {
    let (lo, hi) = (e["lo"].as_f64().unwrap(), e["hi"].as_f64().unwrap());
    format!(
        "[{}, {}]",
        sig_directed(lo, 10, true),
        sig_directed(hi, 10, false)
    )
}

/// Every inline `<svg>...</svg>` of the page, parsed.
fn svgs(html: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = html;
    while let Some(a) = rest.find("<svg ") {
        let b = rest[a..].find("</svg>").expect("a closed svg") + a + "</svg>".len();
        out.push(rest[a..b].to_string());
        rest = &rest[b..];
    }
    out
}

/// The exact bounds `title="[lo, hi]"` of every certified number of the page.
fn tooltips(html: &str) -> Vec<(f64, f64)> {
    html.match_indices("title=\"[")
        .filter_map(|(k, _)| {
            let rest = &html[k + 8..];
            let (inner, _) = rest.split_once("]\"")?;
            let (a, b) = inner.split_once(", ")?;
            Some((a.parse().ok()?, b.parse().ok()?))
        })
        .collect()
}

fn self_contained(html: &str) {
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(html.trim_end().ends_with("</html>"));
    let lower = html.to_ascii_lowercase();
    for bad in [
        "<script", "<link", "<img", "<iframe", "src=", "@import", "url(",
    ] {
        assert!(!lower.contains(bad), "the page has {bad:?}");
    }
    // The only URL is the SVG namespace (a name, never fetched).
    let stripped = lower.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
    assert!(
        !stripped.contains("http://") && !stripped.contains("https://"),
        "an external URL"
    );
    // Internal links only.
    for (k, _) in lower.match_indices("href=\"") {
        assert_eq!(&lower[k + 6..k + 7], "#", "a link that leaves the page");
    }
}

#[test]
fn report_at_a_pose_has_the_tables_of_every_criterion() {
    let html = report("pose.html", &["--pose", "0,1,2", "--max-boxes", "500"]);
    self_contained(&html);
    for id in ["robot", "ccs", "criterion1", "criterion2", "criterion3"] {
        assert!(
            html.contains(&format!("<section id=\"{id}\">")),
            "section {id}"
        );
    }
    assert!(!html.contains("<section id=\"path\">"), "no path was given");
    let ex = example();
    // Enumeration: every valid CC's tension enclosures (exact bounds in the tooltips).
    let ccs = json(&["ccs", &ex, "--pose", "0,1,2", "--json"]);
    // (serde_json's default float parsing may be one ulp off: compare within 2 ulps.)
    let titles = tooltips(&html);
    let near = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * a.abs().max(b.abs());
    let mut valid = 0;
    for c in ccs["configurations"].as_array().unwrap() {
        if c["status"] == "valid" {
            valid += 1;
            for t in c["tensions"].as_array().unwrap() {
                let (lo, hi) = (t["lo"].as_f64().unwrap(), t["hi"].as_f64().unwrap());
                assert!(
                    titles.iter().any(|&(a, b)| near(a, lo) && near(b, hi)),
                    "tension [{lo}, {hi}] of {}",
                    cc_text(&c["cables"])
                );
            }
        }
    }
    assert!(valid > 0);
    assert!(html.contains(&format!("<b>{valid} valid</b>")));
    // Criterion 1: the index bounds and every distance, in the ranking's order.
    let rank = json(&["rank", &ex, "--pose", "0,1,2", "--json"]);
    let mut at = 0;
    let c1 = &html[html.find("<section id=\"criterion1\">").unwrap()..];
    for (n, c) in rank["configurations"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["status"] == "valid")
        .enumerate()
    {
        let row = format!("{}. {}", n + 1, cc_text(&c["cables"]));
        let k = c1[at..]
            .find(&row)
            .unwrap_or_else(|| panic!("row {row} in ranking order"))
            + at;
        at = k;
        let i = &c["index"];
        assert!(c1.contains(&bounds(i)), "index of {row}");
        for d in c["conditions"].as_array().unwrap() {
            let e = &d["distance"];
            assert!(c1.contains(&bounds(e)), "a distance of {row}");
        }
    }
    // Criterion 2: one verdict per valid CC, as `subcc` gives it.
    let sub = json(&["subcc", &ex, "--pose", "0,1,2", "--json"]);
    let c2 = &html[html.find("<section id=\"criterion2\">").unwrap()..];
    for c in sub["configurations"].as_array().unwrap() {
        let verdict = c["verdict"].as_str().unwrap();
        let row = format!(
            "<td class=\"num\">{}</td><td><span class=\"badge b-{verdict}\">{verdict}</span>",
            cc_text(&c["cables"])
        );
        assert!(c2.contains(&row), "{row}");
    }
    // Criterion 3: one verdict per valid CC, as `uncertain` gives it with the same budget.
    let c3 = &html[html.find("<section id=\"criterion3\">").unwrap()..];
    for c in sub["configurations"].as_array().unwrap() {
        let cc = cc_text(&c["cables"]).replace(' ', ",");
        let u = json(&[
            "uncertain",
            &ex,
            "--pose",
            "0,1,2",
            "--cc",
            &cc,
            "--max-boxes",
            "500",
            "--json",
        ]);
        let verdict = u["configurations"][0]["verdict"].as_str().unwrap();
        let row = format!(
            "<td class=\"num\">{}</td><td><span class=\"badge b-{verdict}\">{verdict}</span>",
            cc_text(&c["cables"])
        );
        assert!(c3.contains(&row), "{row}");
    }
    // The top view: every cable drawn, the best CC's taut, the others slack.
    let best = cc_text(&rank["configurations"][0]["cables"]);
    let pics = svgs(&html);
    assert_eq!(pics.len(), 1);
    let doc = roxmltree::Document::parse(&pics[0]).expect("well-formed SVG");
    let mut taut: Vec<String> = Vec::new();
    let mut slack = 0;
    for n in doc.descendants().filter(|n| {
        n.attribute("class")
            .is_some_and(|c| c.starts_with("cable "))
    }) {
        if n.attribute("class") == Some("cable taut") {
            taut.push(n.attribute("data-cable").unwrap().to_string());
        } else {
            slack += 1;
        }
    }
    taut.sort_by_key(|c| c.parse::<usize>().unwrap());
    assert_eq!(taut.join(" "), best);
    assert_eq!(slack, 8 - 6);
    assert_eq!(
        doc.descendants()
            .filter(|n| n.attribute("class") == Some("anchor"))
            .count(),
        8
    );
}

#[test]
fn report_along_a_path_has_the_pictures_and_the_schedule() {
    // A small criterion-3 budget (its verdicts are the pose test's business): the path part.
    let html = report(
        "path.html",
        &[
            "--pose",
            "1,0,2",
            "--circle",
            "1,0,2,0.4",
            "--max-boxes",
            "300",
        ],
    );
    self_contained(&html);
    let p = &html[html
        .find("<section id=\"path\">")
        .expect("the path section")..];
    let ex = example();
    let rk = json(&["rank", &ex, "--circle", "1,0,2,0.4", "--json"]);
    let pics = svgs(p);
    assert_eq!(pics.len(), 1, "the figure of rank --path --plot");
    let doc = roxmltree::Document::parse(&pics[0]).expect("well-formed SVG");
    let count = |class: &str| {
        doc.descendants()
            .filter(|n| {
                n.attribute("class")
                    .is_some_and(|c| c.split_whitespace().any(|w| w == class))
            })
            .count()
    };
    let ccs = rk["configurations"].as_array().unwrap();
    let intervals: usize = ccs
        .iter()
        .map(|c| c["intervals"].as_array().unwrap().len())
        .sum();
    assert!(intervals > 0);
    assert_eq!(count("stretch"), intervals);
    assert_eq!(count("bar"), intervals);
    let whole = common::where_flag(ccs, "valid_on_whole_path", true);
    assert_eq!(count("index-curve"), whole.len());
    for c in &whole {
        let i = bounds(&c["index"]);
        assert!(p.contains(&i), "path index of {}", cc_text(&c["cables"]));
    }
    let plan = json(&["plan", &ex, "--circle", "1,0,2,0.4", "--json"]);
    assert!(p.contains("<h3>CC schedule</h3>"));
    for q in plan["portions"].as_array().unwrap() {
        let i = bounds(&q["index"]);
        assert!(p.contains(&i), "portion {}", cc_text(&q["cables"]));
    }
}

#[test]
fn report_refuses_bad_input_with_a_message() {
    let ex = example();
    let out = tmp("bad.html").to_string_lossy().into_owned();
    // "arguments after `report` => exit code: words of the message", split at spaces; EX is
    // the example robot, OUT a writable output file.
    let cases = [
        "EX --pose 0,1,2 -o report.txt => 1: --output .html",
        "EX --pose 0,1 -o OUT => 1: --pose three",
        "EX --pose 100,0,2 -o OUT => 1: --pose merlet2015-8cable.toml",
        "EX --pose 0,1,2 --t 0:1 -o OUT => 1: --t --path",
        "EX --pose 0,1,2 --radius x -o OUT => 1: --radius",
        "EX --pose 0,1,2 --max-boxes 0 -o OUT => 1: --max-boxes positive",
        "EX --pose 0,1,2 --circle 0,0,2,40 -o OUT => 1: merlet2015-8cable.toml",
        "no-such-robot.toml --pose 0,1,2 -o OUT => 1: no-such-robot.toml",
        "EX --pose 0,1,2 -o /no-such-dir/r.html => 1: --output /no-such-dir/r.html",
        "EX --pose 0,1,2 => 2: --output",
    ];
    for case in cases {
        let (args, rest) = case.split_once(" => ").unwrap();
        let (code, words) = rest.split_once(": ").unwrap();
        let code: i32 = code.parse().unwrap();
        let mut args: Vec<&str> = args
            .split(' ')
            .map(|a| match a {
                "EX" => ex.as_str(),
                "OUT" => out.as_str(),
                a => a,
            })
            .collect();
        args.insert(0, "report");
        let o = cablerank(&args);
        assert_eq!(o.status.code(), Some(code), "{args:?}: {}", stderr(&o));
        let err = stderr(&o);
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        for w in words.split(' ') {
            assert!(err.contains(w), "{args:?}: {w:?} not in {err}");
        }
    }
    assert!(
        !std::path::Path::new(&out).exists(),
        "nothing is written on bad input"
    );
}

#[test]
fn report_is_listed_in_the_help() {
    let help = ok(&["--help"]);
    assert!(help.contains("report"), "{help}");
    let help = ok(&["report", "--help"]);
    for w in ["--pose", "--output", "--circle", "self-contained"] {
        assert!(help.contains(w), "{w} in {help}");
    }
}
