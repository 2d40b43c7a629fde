//! A small SVG writer for `--plot` (issue 4, "Pictures"). It draws numbers computed by the
//! core (validity intervals, certified path indices, sampled pose indices); the only
//! computation here is layout: floating-point points of the path ([`Path::point_f64`]) and
//! pixel offsets along its in-plane normal, for drawing.
//!
//! One SVG with up to three stacked panels:
//! 1. the path in a plane (Figure 2 of the paper): each CC valid somewhere drawn along its
//!    valid stretches, offset outwards by one lane per CC (concentric arcs for a circle);
//! 2. a timeline: t on the x axis, one row per CC, a bar per validity interval;
//! 3. (with `rank --path`) the sampled pose index along the path for each CC valid on the
//!    whole path, with its certified path index as a dashed line and the argmin marked.
//!
//! Every validity stretch is one `<path class="stretch">` in panel 1 and one
//! `<rect class="bar">` in panel 2, with `data-cc`, `data-t0`, `data-t1`; every legend entry
//! is a `<g class="legend-entry" data-cc=...>`. Stretches shorter than 3 px are drawn as a
//! dot (round cap) with a ring around it, bars narrower than 3 px are widened to 3 px.
//! [`rasterise`] turns the SVG into a PNG (resvg, system fonts).

use cablerank::path::Path;
use std::fmt::Write as _;

/// One CC valid somewhere: its cables and its validity intervals `[t0, t1]`.
#[derive(Debug, Clone)]
pub struct CcStretches {
    pub cables: Vec<usize>,
    pub intervals: Vec<(f64, f64)>,
}

/// The index along the path of one CC valid on the whole path (the core's samples).
pub use cablerank::criteria::IndexSeries;

/// What `--plot` draws.
pub struct Figure<'a> {
    pub title: String,
    pub path: &'a Path,
    pub ccs: Vec<CcStretches>,
    /// Empty: no third panel.
    pub index: Vec<IndexSeries>,
    /// Draw the third panel (even when no CC is valid on the whole path, to say so).
    pub index_panel: bool,
}

const W: f64 = 820.0;
const FONT: &str = "DejaVu Sans, Verdana, Arial, sans-serif";
const MONO: &str = "DejaVu Sans Mono, Menlo, Consolas, monospace";
/// Below this length (px) a stretch is drawn as a dot.
const MIN_PX: f64 = 3.0;

/// Colour of CC number `k` among `n`.
pub(crate) fn colour(k: usize, n: usize) -> String {
    // Twelve well-separated colours; beyond, 24 (the 12 and darker/lighter variants
    // interleaved so that neighbouring rows differ), beyond that spread hues.
    const P: [&str; 12] = [
        "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf",
        "#bcbd22", "#7f7f7f", "#393b79", "#e6550d",
    ];
    const Q: [&str; 12] = [
        "#bf812d", "#ff9896", "#98df8a", "#ffbb78", "#c5b0d5", "#c49c94", "#f7b6d2", "#9edae5",
        "#dbdb8d", "#252525", "#6b6ecf", "#843c39",
    ];
    if n <= P.len() {
        P[k].to_string()
    } else if n <= 24 {
        // Alternate the strong and the light palettes, shifted so that neighbours differ in hue.
        if k % 2 == 0 {
            P[(k / 2) % 12].to_string()
        } else {
            Q[(k / 2 + 6) % 12].to_string()
        }
    } else {
        let h = (k as f64 * 360.0 / n as f64).round();
        let l = if k % 2 == 0 { 38 } else { 55 };
        format!("hsl({h},70%,{l}%)")
    }
}

pub(crate) fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

pub(crate) fn cc_name(c: &[usize]) -> String {
    c.iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

/// The "nice" step (1, 2, 2.5 or 5 times a power of ten, the smallest at least `raw`) and
/// that power of ten.
pub(crate) fn nice_step(raw: f64) -> (f64, f64) {
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    (step, mag)
}

/// "Nice" ticks covering `[a, b]`.
fn ticks(a: f64, b: f64, target: usize) -> (Vec<f64>, usize) {
    let span = (b - a).abs().max(1e-12);
    let (step, mag) = nice_step(span / target.max(1) as f64);
    let decimals =
        (-(step.log10().floor())).max(0.0) as usize + usize::from((step / mag - 2.5).abs() < 1e-9);
    let mut v = Vec::new();
    let mut x = (a / step).ceil() * step;
    while x <= b + step * 1e-9 {
        v.push(if x.abs() < step * 1e-9 { 0.0 } else { x });
        x += step;
    }
    (v, decimals)
}

pub(crate) fn text(out: &mut String, x: f64, y: f64, anchor: &str, size: f64, s: &str) {
    let _ = writeln!(
        out,
        r#"<text x="{x:.2}" y="{y:.2}" text-anchor="{anchor}" font-size="{size}">{}</text>"#,
        esc(s)
    );
}

/// An axis-aligned plot frame with ticks: maps data to pixels.
struct Frame {
    x0: f64,
    y0: f64,
    w: f64,
    h: f64,
    xa: f64,
    xb: f64,
    ya: f64,
    yb: f64,
}

impl Frame {
    fn px(&self, x: f64) -> f64 {
        self.x0 + (x - self.xa) / (self.xb - self.xa) * self.w
    }
    fn py(&self, y: f64) -> f64 {
        self.y0 + self.h - (y - self.ya) / (self.yb - self.ya) * self.h
    }
    /// Frame, ticks and axis labels (`ylabel` rotated).
    fn axes(&self, out: &mut String, xlabel: &str, ylabel: &str, yticks: bool) {
        let _ = writeln!(
            out,
            r##"<rect x="{:.2}" y="{:.2}" width="{:.2}" height="{:.2}" fill="none" stroke="#444" stroke-width="1"/>"##,
            self.x0, self.y0, self.w, self.h
        );
        let (tx, dx) = ticks(self.xa, self.xb, 8);
        for x in tx {
            let p = self.px(x);
            let _ = writeln!(
                out,
                r##"<line x1="{p:.2}" y1="{:.2}" x2="{p:.2}" y2="{:.2}" stroke="#444"/>"##,
                self.y0 + self.h,
                self.y0 + self.h + 4.0
            );
            text(
                out,
                p,
                self.y0 + self.h + 16.0,
                "middle",
                11.0,
                &format!("{x:.dx$}"),
            );
        }
        text(
            out,
            self.x0 + self.w / 2.0,
            self.y0 + self.h + 34.0,
            "middle",
            12.0,
            xlabel,
        );
        if yticks {
            let (ty, dy) = ticks(self.ya, self.yb, 6);
            for y in ty {
                let p = self.py(y);
                let _ = writeln!(
                    out,
                    r##"<line x1="{:.2}" y1="{p:.2}" x2="{:.2}" y2="{p:.2}" stroke="#444"/>"##,
                    self.x0 - 4.0,
                    self.x0
                );
                text(
                    out,
                    self.x0 - 6.0,
                    p + 4.0,
                    "end",
                    11.0,
                    &format!("{y:.dy$}"),
                );
            }
        }
        if !ylabel.is_empty() {
            let (x, y) = (self.x0 - 50.0, self.y0 + self.h / 2.0);
            let _ = writeln!(
                out,
                r#"<text x="{x:.2}" y="{y:.2}" text-anchor="middle" font-size="12" transform="rotate(-90 {x:.2} {y:.2})">{}</text>"#,
                esc(ylabel)
            );
        }
    }
}

/// The two plotted coordinates: x, y unless z varies more than one of them (then the two
/// coordinates of largest extent, in their order).
fn plane(path: &Path) -> [usize; 2] {
    let (t0, t1) = path.range();
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for k in 0..=200 {
        let p = path.point_f64(t0 + (t1 - t0) * k as f64 / 200.0);
        for c in 0..3 {
            lo[c] = lo[c].min(p[c]);
            hi[c] = hi[c].max(p[c]);
        }
    }
    let e: Vec<f64> = (0..3).map(|c| hi[c] - lo[c]).collect();
    if e[2] > e[0] || e[2] > e[1] {
        if e[0] >= e[1] {
            [0, 2]
        } else {
            [1, 2]
        }
    } else {
        [0, 1]
    }
}

/// Write the SVG document.
pub fn figure_svg(f: &Figure) -> String {
    let (t0, t1) = f.path.range();
    let n = f.ccs.len();
    let mut body = String::new();
    let mut y = 10.0;
    text(&mut body, W / 2.0, y + 16.0, "middle", 14.0, &f.title);
    y += 30.0;

    // ---- Panel 1: the path in its plane, one offset lane per CC.
    let ax = plane(f.path);
    let names = ["x", "y", "z"];
    let samples = 720usize;
    let pts: Vec<[f64; 2]> = (0..=samples)
        .map(|k| {
            let p = f.path.point_f64(t0 + (t1 - t0) * k as f64 / samples as f64);
            [p[ax[0]], p[ax[1]]]
        })
        .collect();
    let (mut xa, mut xb, mut ya, mut yb) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for p in &pts {
        xa = xa.min(p[0]);
        xb = xb.max(p[0]);
        ya = ya.min(p[1]);
        yb = yb.max(p[1]);
    }
    let legend_w = 150.0;
    let plot_w = W - 90.0 - legend_w - 20.0;
    let lane = if n == 0 {
        0.0
    } else {
        (7.0f64).min(120.0 / n as f64).max(3.0)
    };
    let pad_px = lane * (n as f64 + 1.5) + 6.0;
    // Equal scale on both axes; pad by the lanes' width.
    let span = (xb - xa).max(yb - ya).max(1e-9);
    let inner = plot_w - 2.0 * pad_px;
    let scale = inner / span; // px per metre
    let cx = (xa + xb) / 2.0;
    let cy = (ya + yb) / 2.0;
    let half_w = plot_w / 2.0 / scale;
    let plot_h = ((yb - ya) * scale + 2.0 * pad_px).max(160.0).min(plot_w);
    let half_h = plot_h / 2.0 / scale;
    let fr = Frame {
        x0: 80.0,
        y0: y,
        w: plot_w,
        h: plot_h,
        xa: cx - half_w,
        xb: cx + half_w,
        ya: cy - half_h,
        yb: cy + half_h,
    };
    let _ = writeln!(body, r#"<g class="panel" id="plane">"#);
    fr.axes(
        &mut body,
        &format!("{} (m)", names[ax[0]]),
        &format!("{} (m)", names[ax[1]]),
        true,
    );
    // The path itself.
    let mut d = String::new();
    for (k, p) in pts.iter().enumerate() {
        let _ = write!(
            d,
            "{}{:.2},{:.2} ",
            if k == 0 { "M" } else { "L" },
            fr.px(p[0]),
            fr.py(p[1])
        );
    }
    let _ = writeln!(
        body,
        r##"<path class="route" d="{}" fill="none" stroke="#000" stroke-width="1.5"/>"##,
        d.trim_end()
    );
    // Pixel position and unit normal (pixel space) at t; the normal's sign is chosen once so
    // that it points away from the centre of the bounding box on average.
    let pix = |t: f64| -> [f64; 2] {
        let p = f.path.point_f64(t.clamp(t0, t1));
        [fr.px(p[ax[0]]), fr.py(p[ax[1]])]
    };
    let h = (t1 - t0) * 1e-5;
    let normal = |t: f64| -> [f64; 2] {
        let a = pix((t - h).max(t0));
        let b = pix((t + h).min(t1));
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let l = (dx * dx + dy * dy).sqrt();
        if l > 0.0 {
            [-dy / l, dx / l]
        } else {
            [0.0, -1.0]
        }
    };
    let (pcx, pcy) = (fr.px(cx), fr.py(cy));
    let mut s = 0.0;
    for k in 0..samples {
        let t = t0 + (t1 - t0) * (k as f64 + 0.5) / samples as f64;
        let p = pix(t);
        let nn = normal(t);
        s += nn[0] * (p[0] - pcx) + nn[1] * (p[1] - pcy);
    }
    let sign = if s < 0.0 { -1.0 } else { 1.0 };
    // Each stretch.
    for (k, c) in f.ccs.iter().enumerate() {
        let col = colour(k, n);
        let off = sign * lane * (k as f64 + 1.0);
        for &(a, b) in &c.intervals {
            let m = (((b - a) / (t1 - t0)) * samples as f64).ceil().max(1.0) as usize;
            let at = |t: f64| {
                let p = pix(t);
                let nn = normal(t);
                [p[0] + off * nn[0], p[1] + off * nn[1]]
            };
            let q: Vec<[f64; 2]> = (0..=m)
                .map(|i| at(a + (b - a) * i as f64 / m as f64))
                .collect();
            let len: f64 = q
                .windows(2)
                .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
                .sum();
            let meta = format!(
                r#"data-cc="{}" data-t0="{a:e}" data-t1="{b:e}""#,
                cc_name(&c.cables)
            );
            if len < MIN_PX {
                let p = at((a + b) / 2.0);
                let _ = writeln!(
                    body,
                    r#"<path class="stretch short" {meta} d="M{:.2},{:.2} l0.01,0" fill="none" stroke="{col}" stroke-width="{:.1}" stroke-linecap="round"/>"#,
                    p[0],
                    p[1],
                    (lane * 0.9).max(4.0)
                );
                let _ = writeln!(
                    body,
                    r#"<circle class="short-mark" cx="{:.2}" cy="{:.2}" r="{:.1}" fill="none" stroke="{col}" stroke-width="1"/>"#,
                    p[0],
                    p[1],
                    (lane * 0.9).max(4.0)
                );
            } else {
                let mut d = String::new();
                for (i, p) in q.iter().enumerate() {
                    let _ = write!(
                        d,
                        "{}{:.2},{:.2} ",
                        if i == 0 { "M" } else { "L" },
                        p[0],
                        p[1]
                    );
                }
                let _ = writeln!(
                    body,
                    r#"<path class="stretch" {meta} d="{}" fill="none" stroke="{col}" stroke-width="{:.1}" stroke-linecap="butt"/>"#,
                    d.trim_end(),
                    (lane * 0.6).max(2.0)
                );
            }
        }
    }
    // Start of the path (t = t0) and the direction of travel.
    let p0 = pix(t0);
    let _ = writeln!(
        body,
        r##"<circle cx="{:.2}" cy="{:.2}" r="3" fill="#000"/>"##,
        p0[0], p0[1]
    );
    // Label on the inner side (away from the lanes).
    let n0 = normal(t0);
    let lp = [p0[0] - sign * n0[0] * 10.0, p0[1] - sign * n0[1] * 10.0];
    let anchor = if -sign * n0[0] > 0.3 {
        "start"
    } else if -sign * n0[0] < -0.3 {
        "end"
    } else {
        "middle"
    };
    text(
        &mut body,
        lp[0],
        lp[1] + 4.0,
        anchor,
        11.0,
        &format!("t = {}", short(t0)),
    );
    // Legend.
    let lx = fr.x0 + fr.w + 16.0;
    let mut ly = fr.y0 + 8.0;
    text(
        &mut body,
        lx,
        ly + 4.0,
        "start",
        12.0,
        if n == 0 {
            "no CC valid"
        } else {
            "valid stretches"
        },
    );
    ly += 18.0;
    let row = if n > 0 {
        ((fr.h - 30.0) / n as f64).clamp(9.0, 16.0)
    } else {
        16.0
    };
    let fs = (row - 3.0).min(11.0);
    for (k, c) in f.ccs.iter().enumerate() {
        let col = colour(k, n);
        let _ = writeln!(
            body,
            r#"<g class="legend-entry" data-cc="{0}"><line x1="{1:.2}" y1="{2:.2}" x2="{3:.2}" y2="{2:.2}" stroke="{col}" stroke-width="4"/><text x="{4:.2}" y="{5:.2}" font-size="{fs:.1}" font-family="{MONO}">CC {0}</text></g>"#,
            cc_name(&c.cables),
            lx,
            ly,
            lx + 18.0,
            lx + 24.0,
            ly + fs * 0.35
        );
        ly += row;
    }
    text(
        &mut body,
        lx,
        (ly + 10.0).max(fr.y0 + fr.h - 4.0).min(fr.y0 + fr.h + 34.0),
        "start",
        10.0,
        "lane k: k-th CC, inner to outer",
    );
    let _ = writeln!(body, "</g>");
    y = fr.y0 + fr.h + 60.0;

    // ---- Panel 2: timeline.
    text(
        &mut body,
        W / 2.0,
        y,
        "middle",
        13.0,
        "validity intervals along the path",
    );
    y += 12.0;
    let rowh = 16.0;
    let label_w = 130.0;
    let tl = Frame {
        x0: label_w,
        y0: y,
        w: W - label_w - 30.0,
        h: rowh * n.max(1) as f64,
        xa: t0,
        xb: t1,
        ya: 0.0,
        yb: 1.0,
    };
    let _ = writeln!(body, r#"<g class="panel" id="timeline">"#);
    for (k, c) in f.ccs.iter().enumerate() {
        let col = colour(k, n);
        let ry = tl.y0 + rowh * k as f64;
        if k % 2 == 1 {
            let _ = writeln!(
                body,
                r##"<rect x="{:.2}" y="{ry:.2}" width="{:.2}" height="{rowh}" fill="#f2f2f2"/>"##,
                tl.x0, tl.w
            );
        }
        let _ = writeln!(
            body,
            r#"<text x="{:.2}" y="{:.2}" text-anchor="end" font-size="11" font-family="{MONO}">CC {}</text>"#,
            tl.x0 - 6.0,
            ry + rowh * 0.72,
            cc_name(&c.cables)
        );
        for &(a, b) in &c.intervals {
            let (pa, pb) = (tl.px(a), tl.px(b));
            let (x, w) = if pb - pa < MIN_PX {
                ((pa + pb) / 2.0 - MIN_PX / 2.0, MIN_PX)
            } else {
                (pa, pb - pa)
            };
            let _ = writeln!(
                body,
                r#"<rect class="bar" data-cc="{}" data-t0="{a:e}" data-t1="{b:e}" x="{x:.2}" y="{:.2}" width="{w:.2}" height="{:.2}" fill="{col}"/>"#,
                cc_name(&c.cables),
                ry + 3.0,
                rowh - 6.0
            );
        }
    }
    if n == 0 {
        text(
            &mut body,
            tl.x0 + tl.w / 2.0,
            tl.y0 + 12.0,
            "middle",
            11.0,
            "no CC is valid anywhere on the path",
        );
    }
    tl.axes(&mut body, "parameter t", "", false);
    let _ = writeln!(body, "</g>");
    y = tl.y0 + tl.h + 60.0;

    // ---- Panel 3: index along the path.
    if f.index_panel && f.index.is_empty() {
        text(
            &mut body,
            W / 2.0,
            y,
            "middle",
            13.0,
            "index along the path: no CC is valid on the whole path",
        );
        y += 20.0;
    } else if f.index_panel {
        text(
            &mut body,
            W / 2.0,
            y,
            "middle",
            13.0,
            "index along the path (CCs valid on the whole path)",
        );
        y += 12.0;
        let m = f.index.len();
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for s in &f.index {
            for &(_, v) in &s.samples {
                lo = lo.min(v);
                hi = hi.max(v);
            }
            lo = lo.min(s.index.0);
            hi = hi.max(s.index.1.unwrap_or(s.index.0));
        }
        if !lo.is_finite() {
            lo = 0.0;
            hi = 1.0;
        }
        let pad = ((hi - lo) * 0.08).max(1e-3);
        let ip = Frame {
            x0: 80.0,
            y0: y,
            w: W - 80.0 - 30.0,
            h: 260.0,
            xa: t0,
            xb: t1,
            ya: (lo - pad).max(0.0).min(lo),
            yb: hi + pad,
        };
        let _ = writeln!(body, r#"<g class="panel" id="index">"#);
        ip.axes(&mut body, "parameter t", "pose index (m)", true);
        let ncol = f.ccs.len();
        for (k, s) in f.index.iter().enumerate() {
            // The CC's colour in the other panels.
            let ci = f.ccs.iter().position(|c| c.cables == s.cables).unwrap_or(k);
            let col = colour(ci, ncol.max(m));
            let mut d = String::new();
            for (i, &(t, v)) in s.samples.iter().enumerate() {
                let _ = write!(
                    d,
                    "{}{:.2},{:.2} ",
                    if i == 0 { "M" } else { "L" },
                    ip.px(t),
                    ip.py(v)
                );
            }
            let _ = writeln!(
                body,
                r#"<path class="index-curve" data-cc="{}" d="{}" fill="none" stroke="{col}" stroke-width="1.5"/>"#,
                cc_name(&s.cables),
                d.trim_end()
            );
            let yl = ip.py(s.index.0);
            let _ = writeln!(
                body,
                r#"<line class="path-index" data-cc="{}" x1="{:.2}" y1="{yl:.2}" x2="{:.2}" y2="{yl:.2}" stroke="{col}" stroke-width="1" stroke-dasharray="5,3"/>"#,
                cc_name(&s.cables),
                ip.x0,
                ip.x0 + ip.w
            );
            if let Some(ta) = s.argmin_t {
                let _ = writeln!(
                    body,
                    r##"<circle class="argmin" data-cc="{}" cx="{:.2}" cy="{yl:.2}" r="4" fill="{col}" stroke="#000" stroke-width="0.8"/>"##,
                    cc_name(&s.cables),
                    ip.px(ta)
                );
            }
        }
        let _ = writeln!(body, "</g>");
        y = ip.y0 + ip.h + 50.0;
        // Legend under the panel.
        for (k, s) in f.index.iter().enumerate() {
            let ci = f.ccs.iter().position(|c| c.cables == s.cables).unwrap_or(k);
            let col = colour(ci, ncol.max(m));
            // Rounded outward: the printed interval holds the enclosure.
            let hi = s
                .index
                .1
                .map(|h| crate::text::sig_directed(h, 6, false))
                .unwrap_or_else(|| "?".into());
            let _ = writeln!(
                body,
                r#"<g class="index-legend" data-cc="{0}"><line x1="90" y1="{1:.2}" x2="110" y2="{1:.2}" stroke="{col}" stroke-width="2"/><text x="116" y="{2:.2}" font-size="11" font-family="{MONO}">CC {0}: path index in [{3}, {hi}] m{4}</text></g>"#,
                cc_name(&s.cables),
                y,
                y + 4.0,
                crate::text::sig_directed(s.index.0, 6, true),
                s.argmin_t
                    .map(|t| format!(", reached at t = {}", short(t)))
                    .unwrap_or_default()
            );
            y += 16.0;
        }
        if m == 0 {
            text(
                &mut body,
                W / 2.0,
                y,
                "middle",
                11.0,
                "no CC is valid on the whole path",
            );
            y += 16.0;
        }
        text(&mut body, 90.0, y + 6.0, "start", 10.0, "solid: pose index at sampled points; dashed: certified path index (lower bound); dot: its argmin");
        y += 20.0;
    }

    document(W, (y + 10.0).ceil(), &body)
}

/// A standalone SVG document of `w` x `h` pixels on a white background.
fn document(w: f64, h: f64, body: &str) -> String {
    let mut out = String::new();
    let _ = writeln!(out, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        out,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="{FONT}">"#
    );
    let _ = writeln!(out, r##"<rect width="100%" height="100%" fill="#fff"/>"##);
    out.push_str(body);
    out.push_str("</svg>\n");
    out
}

/// The `<svg>` element of a document of this module, for inlining in HTML (without the
/// XML declaration).
pub fn inline(svg: &str) -> &str {
    svg.strip_prefix(r#"<?xml version="1.0" encoding="UTF-8"?>"#)
        .unwrap_or(svg)
        .trim_start()
}

/// Convex hull of points in the plane (Andrew's monotone chain), counter-clockwise, for
/// drawing the platform's outline.
pub(crate) fn convex_hull(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut p: Vec<[f64; 2]> = points.to_vec();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(2 * p.len());
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(p.iter())
        } else {
            Box::new(p.iter().rev())
        };
        for &q in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0
            {
                hull.pop();
            }
            hull.push(q);
        }
        hull.pop();
    }
    hull
}

/// A top view (x right, y up, equal scale) of the robot at a pose: anchors (squares,
/// numbered), the platform (the convex hull of the attachment points in the world frame,
/// computed in floating point for drawing), the reference point C, and every cable from its
/// anchor to its attachment: solid in the cable's colour when it is in `taut` (the CC),
/// dashed grey otherwise (slack). Each cable is a `<line class="cable taut|slack"
/// data-cable=i>`, each anchor a `<rect class="anchor" data-cable=i>`.
pub fn robot_top_svg(
    robot: &cablerank::Robot,
    pose: &cablerank::Pose,
    taut: &[usize],
    title: &str,
) -> String {
    let (w, h, body) = robot_top_body(robot, pose, taut, title);
    document(w, h, &body)
}

/// Several [`robot_top_svg`] views stacked in one document, one under the other: `(pose,
/// taut cables, title)` each.
pub fn robot_top_stack(
    robot: &cablerank::Robot,
    views: &[(cablerank::Pose, Vec<usize>, String)],
) -> String {
    let (mut width, mut y, mut body) = (0.0f64, 0.0f64, String::new());
    for (pose, taut, title) in views {
        let (w, h, b) = robot_top_body(robot, pose, taut, title);
        let _ = writeln!(body, r#"<g transform="translate(0,{y:.2})">"#);
        body.push_str(&b);
        body.push_str("</g>\n");
        width = width.max(w);
        y += h;
    }
    document(width.max(1.0), y.max(1.0), &body)
}

/// The view of [`robot_top_svg`]: its width, height and body.
fn robot_top_body(
    robot: &cablerank::Robot,
    pose: &cablerank::Pose,
    taut: &[usize],
    title: &str,
) -> (f64, f64, String) {
    let m = robot.num_cables();
    let anchors: Vec<[f64; 3]> = robot.cables().iter().map(|c| c.anchor).collect();
    let b = pose.attachment_points_f64(robot);
    let (mut xa, mut xb, mut ya, mut yb) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for p in anchors.iter().chain(&b) {
        xa = xa.min(p[0]);
        xb = xb.max(p[0]);
        ya = ya.min(p[1]);
        yb = yb.max(p[1]);
    }
    let pad = 0.08 * (xb - xa).max(yb - ya).max(1e-6);
    let (xa, xb, ya, yb) = (xa - pad, xb + pad, ya - pad, yb + pad);
    let w = 640.0;
    let plot_w = w - 110.0;
    let scale = plot_w / (xb - xa);
    let plot_h = (yb - ya) * scale;
    let fr = Frame {
        x0: 80.0,
        y0: 40.0,
        w: plot_w,
        h: plot_h,
        xa,
        xb,
        ya,
        yb,
    };
    let mut body = String::new();
    text(&mut body, w / 2.0, 24.0, "middle", 14.0, title);
    fr.axes(&mut body, "x (m)", "y (m)", true);
    // Slack cables first, taut ones over them.
    for pass in [false, true] {
        for i in 0..m {
            let is_taut = taut.contains(&(i + 1));
            if is_taut != pass {
                continue;
            }
            let (a, p) = (anchors[i], b[i]);
            let style = if is_taut {
                format!(r#"stroke="{}" stroke-width="2.2""#, colour(i, m))
            } else {
                r##"stroke="#999" stroke-width="1.2" stroke-dasharray="6,4""##.to_string()
            };
            let _ = writeln!(
                body,
                r#"<line class="cable {}" data-cable="{}" x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" {style}/>"#,
                if is_taut { "taut" } else { "slack" },
                i + 1,
                fr.px(a[0]),
                fr.py(a[1]),
                fr.px(p[0]),
                fr.py(p[1])
            );
        }
    }
    // The platform: hull of the attachment points, the points, C.
    let hull = convex_hull(&b.iter().map(|p| [p[0], p[1]]).collect::<Vec<_>>());
    let pts: Vec<String> = hull
        .iter()
        .map(|p| format!("{:.2},{:.2}", fr.px(p[0]), fr.py(p[1])))
        .collect();
    let _ = writeln!(
        body,
        r##"<polygon class="platform" points="{}" fill="#e8e8e8" stroke="#333" stroke-width="1"/>"##,
        pts.join(" ")
    );
    for p in &b {
        let _ = writeln!(
            body,
            r##"<circle class="attachment" cx="{:.2}" cy="{:.2}" r="2.2" fill="#333"/>"##,
            fr.px(p[0]),
            fr.py(p[1])
        );
    }
    let (cx, cy) = (fr.px(pose.position[0]), fr.py(pose.position[1]));
    let _ = writeln!(
        body,
        r##"<path class="reference-point" d="M{:.2},{cy:.2} h8 M{cx:.2},{:.2} v8" stroke="#000" stroke-width="1.2"/>"##,
        cx - 4.0,
        cy - 4.0
    );
    // Anchors, numbered on the side away from the centre of the frame; anchors closer than
    // 12 px share one label ("3,4").
    let (mx, my) = ((xa + xb) / 2.0, (ya + yb) / 2.0);
    let pix: Vec<(f64, f64)> = anchors.iter().map(|a| (fr.px(a[0]), fr.py(a[1]))).collect();
    let mut labelled = vec![false; m];
    for (i, a) in anchors.iter().enumerate() {
        let (px, py) = pix[i];
        let _ = writeln!(
            body,
            r##"<rect class="anchor" data-cable="{}" x="{:.2}" y="{:.2}" width="8" height="8" fill="#222"/>"##,
            i + 1,
            px - 4.0,
            py - 4.0
        );
        if labelled[i] {
            continue;
        }
        let group: Vec<usize> = (i..m)
            .filter(|&j| !labelled[j] && (pix[j].0 - px).hypot(pix[j].1 - py) < 12.0)
            .collect();
        for &j in &group {
            labelled[j] = true;
        }
        let (dx, dy) = (a[0] - mx, a[1] - my);
        let l = (dx * dx + dy * dy).sqrt().max(1e-12);
        let (lx, ly) = (px + 16.0 * dx / l, py - 16.0 * dy / l);
        let label = group
            .iter()
            .map(|j| (j + 1).to_string())
            .collect::<Vec<_>>()
            .join(",");
        text(&mut body, lx, ly + 4.0, "middle", 11.0, &label);
    }
    // Legend under the frame.
    let mut y = fr.y0 + fr.h + 52.0;
    let cc = if taut.is_empty() {
        "no valid CC: every cable drawn slack".to_string()
    } else {
        format!("taut: the cables of CC {}", cc_name(taut))
    };
    let _ = writeln!(
        body,
        r##"<line x1="90" y1="{y:.2}" x2="120" y2="{y:.2}" stroke="{}" stroke-width="2.2"/>"##,
        colour(taut.first().map_or(0, |c| c - 1), m)
    );
    text(&mut body, 126.0, y + 4.0, "start", 11.0, &cc);
    y += 16.0;
    let _ = writeln!(
        body,
        r##"<line x1="90" y1="{y:.2}" x2="120" y2="{y:.2}" stroke="#999" stroke-width="1.2" stroke-dasharray="6,4"/>"##
    );
    text(
        &mut body,
        126.0,
        y + 4.0,
        "start",
        11.0,
        "slack cables; squares: anchors (numbered); grey: the platform; cross: C",
    );
    y += 16.0;
    (w, (y + 8.0).ceil(), body)
}

pub(crate) fn short(t: f64) -> String {
    let s = format!("{t:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.').to_string();
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

/// Rasterise an SVG of [`figure_svg`] to PNG bytes at `scale` times its size, with resvg and
/// the system's fonts (an error when no font is found: the labels would be missing).
pub fn rasterise(svg: &str, scale: f32) -> Result<Vec<u8>, String> {
    use resvg::{tiny_skia, usvg};
    let mut opt = usvg::Options::default();
    {
        let db = opt.fontdb_mut();
        db.load_system_fonts();
        if db.is_empty() {
            return Err("no font found in the system's font directories (e.g. /usr/share/fonts): \
the labels cannot be drawn in a PNG; write an .svg instead, or install a font (Debian: fonts-dejavu-core)"
                .to_string());
        }
        db.set_sans_serif_family("DejaVu Sans");
        db.set_monospace_family("DejaVu Sans Mono");
    }
    let tree = usvg::Tree::from_str(svg, &opt).map_err(|e| format!("cannot read the SVG: {e}"))?;
    let size = tree.size();
    let (w, h) = (
        (size.width() * scale).ceil() as u32,
        (size.height() * scale).ceil() as u32,
    );
    let mut pixmap =
        tiny_skia::Pixmap::new(w, h).ok_or_else(|| format!("cannot make a {w} x {h} image"))?;
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    pixmap
        .encode_png()
        .map_err(|e| format!("cannot encode the PNG: {e}"))
}
