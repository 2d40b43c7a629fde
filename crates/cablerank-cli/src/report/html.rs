//! The style sheet of the report and its small HTML pieces: status badges, enclosures shown
//! by their shared digits with the exact bounds as a tooltip, points, tables, witnesses.

use super::Report;
use crate::svg::esc;
use crate::text::{shared_digits, sig_directed};
use cablerank::criteria::Witness;
use cablerank::{Rotation, Status};
use std::fmt::Write as _;

pub(super) const STYLE: &str = "body{font-family:'DejaVu Sans',Verdana,Arial,sans-serif;color:#222;max-width:1160px;margin:24px auto;padding:0 12px;line-height:1.4}
h1{font-size:1.6em;margin-bottom:4px}h2{border-bottom:2px solid #1f77b4;padding-bottom:2px;margin-top:32px}h3{margin-bottom:6px}
table{border-collapse:collapse;margin:8px 0 12px;font-size:13px}th,td{border:1px solid #ccc;padding:3px 5px;text-align:left;vertical-align:top}
th{background:#eef3f8}td.num{font-family:'DejaVu Sans Mono',Menlo,Consolas,monospace;font-size:12px;white-space:nowrap}
tr.valid td{background:#f1f9f1}.badge{display:inline-block;padding:0 6px;border-radius:3px;color:#fff;font-size:12px}
.b-valid,.b-safe,.b-ok,.b-robust{background:#2ca02c}.b-invalid{background:#888}.b-undecided{background:#e6550d}.b-unsafe,.b-not_robust{background:#d62728}
.note{color:#555;font-size:13px}.bounds{color:#555;font-size:11px}nav ol{columns:2}figure{margin:12px 0}svg{max-width:100%;height:auto}
dl.summary{display:grid;grid-template-columns:max-content auto;gap:2px 14px}dl.summary dt{font-weight:bold}dl.summary dd{margin:0}";

pub(super) fn badge(s: &str) -> String {
    format!(r#"<span class="badge b-{0}">{0}</span>"#, esc(s))
}

/// A certified number: the digits both ends share, the exact bounds as the tooltip.
pub(super) fn enc(lo: f64, hi: f64, digits: usize) -> String {
    format!(
        r#"<span title="[{lo:e}, {hi:e}]">{}</span>"#,
        esc(&shared_digits(lo, hi, digits))
    )
}

/// Explicit bounds, rounded outward to 10 significant digits (every point of the
/// enclosure lies between them).
pub(super) fn bounds(lo: f64, hi: Option<f64>) -> String {
    match hi {
        Some(h) => format!(
            "[{}, {}]",
            sig_directed(lo, 10, true),
            sig_directed(h, 10, false)
        ),
        None => format!("[{}, +inf)", sig_directed(lo, 10, true)),
    }
}

/// A point given as input or found in floating point (a witness), as Rust prints the f64
/// (the shortest decimal that reads back exactly).
pub(super) fn point(p: &[f64; 3]) -> String {
    format!("({}, {}, {})", p[0], p[1], p[2])
}

/// An HTML table; `cells` are HTML already (escape text with [`esc`]). Cells starting with
/// `\u{1}` get the class `num`.
pub(super) fn table(head: &[&str], rows: &[Vec<String>], row_class: &[&str]) -> String {
    let mut out = String::from("<table>\n<tr>");
    for h in head {
        let _ = write!(out, "<th>{}</th>", esc(h));
    }
    out.push_str("</tr>\n");
    for (k, r) in rows.iter().enumerate() {
        match row_class.get(k).filter(|c| !c.is_empty()) {
            Some(c) => {
                let _ = write!(out, r#"<tr class="{c}">"#);
            }
            None => out.push_str("<tr>"),
        }
        for c in r {
            match c.strip_prefix('\u{1}') {
                Some(c) => {
                    let _ = write!(out, r#"<td class="num">{c}</td>"#);
                }
                None => {
                    let _ = write!(out, "<td>{c}</td>");
                }
            }
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</table>\n");
    out
}

/// A numeric cell (monospace).
pub(super) fn num(s: String) -> String {
    format!("\u{1}{s}")
}

pub(super) fn rpy_text(rot: &Rotation) -> String {
    let r = rot.rpy_deg();
    format!("roll {}, pitch {}, yaw {} deg", r[0], r[1], r[2])
}

/// The best CC at the pose (criterion 1), when one is proven valid.
pub(super) fn best_cc(r: &Report) -> Option<Vec<usize>> {
    r.ranking
        .configurations
        .first()
        .filter(|c| c.status == Status::Valid)
        .map(|c| c.cables.clone())
}

pub(super) fn witness_text(w: &Option<Witness>) -> String {
    match w {
        Some(Witness::SignChange { ends }) => format!(
            "sign change between {} and {}",
            point(&ends[0]),
            point(&ends[1])
        ),
        Some(Witness::Krawczyk { lo, hi }) => {
            format!("Krawczyk box {} to {}", point(lo), point(hi))
        }
        #[allow(unreachable_patterns)]
        Some(_) => "a witness of another kind (see --json)".into(),
        None => "none (no upper bound)".into(),
    }
}
