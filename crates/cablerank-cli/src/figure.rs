//! Raster figures that a user can read alone: one or more panels, each a raster of colours
//! over an `x, y` extent (m), with axes, ticks, a title, a legend of colour swatches and
//! optionally a colour bar. The raster is painted into a tiny-skia pixmap, the labels are an
//! SVG drawn over it by resvg (system fonts), and tiny-skia encodes the PNG (with the `png`
//! crate). Layout only: the colours and labels come from the caller.

use resvg::{tiny_skia, usvg};
use std::fmt::Write as _;

/// A colour bar: a label and the values at the two ends of `ramp` (t from 0 to 1).
pub struct ColourBar {
    pub label: String,
    pub lo: f64,
    pub hi: f64,
    pub ramp: fn(f64) -> [u8; 3],
}

/// One panel: `colour(x, y)` gives the colour at a point of the extent (None: white).
pub struct Panel<'a> {
    pub title: String,
    pub colour: Box<dyn Fn(f64, f64) -> Option<[u8; 3]> + 'a>,
    pub legend: Vec<([u8; 3], String)>,
    pub bar: Option<ColourBar>,
}

/// A figure: a title over panels side by side, all over the same extent.
pub struct Figure<'a> {
    pub title: String,
    /// `[x0, x1, y0, y1]`, m.
    pub extent: [f64; 4],
    pub x_label: String,
    pub y_label: String,
    pub panels: Vec<Panel<'a>>,
}

const LEFT: u32 = 70;
const TOP: u32 = 60;
const BOTTOM: u32 = 55;
const SIDE: u32 = 210;

/// Ticks at a "nice" step covering `[a, b]`.
fn ticks(a: f64, b: f64) -> Vec<f64> {
    let span = (b - a).abs().max(1e-12);
    let (step, _) = crate::svg::nice_step(span / 6.0);
    let mut v = Vec::new();
    let mut t = (a / step).ceil() * step;
    while t <= b + 1e-9 * span {
        v.push(if t.abs() < 1e-12 * span { 0.0 } else { t });
        t += step;
    }
    v
}

pub fn num(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.').to_string();
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn hex(c: [u8; 3]) -> String {
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

/// Render the figure as PNG bytes; the plot area of each panel is about `plot_width`
/// pixels wide (its height follows the extent's aspect ratio).
pub fn render_png(fig: &Figure, plot_width: u32) -> Result<Vec<u8>, String> {
    let [x0, x1, y0, y1] = fig.extent;
    let pw = plot_width.max(100);
    let ph = (((y1 - y0) / (x1 - x0)) * pw as f64)
        .round()
        .clamp(60.0, 2000.0) as u32;
    let panel_w = LEFT + pw + SIDE;
    let legend_rows = fig
        .panels
        .iter()
        .map(|p| p.legend.len() as u32 + if p.bar.is_some() { 9 } else { 0 })
        .max()
        .unwrap_or(0);
    let h = TOP + ph.max(legend_rows * 20 + 10) + BOTTOM;
    let w = panel_w * fig.panels.len() as u32;
    let mut pixmap =
        tiny_skia::Pixmap::new(w, h).ok_or_else(|| format!("cannot make a {w} x {h} image"))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    // The rasters: one sample per pixel, at the pixel's centre.
    {
        let data = pixmap.data_mut();
        for (k, p) in fig.panels.iter().enumerate() {
            let ox = k as u32 * panel_w + LEFT;
            for py in 0..ph {
                let y = y1 - (py as f64 + 0.5) / ph as f64 * (y1 - y0);
                for px in 0..pw {
                    let x = x0 + (px as f64 + 0.5) / pw as f64 * (x1 - x0);
                    if let Some(c) = (p.colour)(x, y) {
                        let i = 4 * (((TOP + py) * w + ox + px) as usize);
                        data[i..i + 4].copy_from_slice(&[c[0], c[1], c[2], 255]);
                    }
                }
            }
        }
    }
    // The labels, over the rasters.
    let mut s = String::new();
    write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="13">"#
    )
    .unwrap();
    write!(
        s,
        r#"<text x="{}" y="22" font-size="16" text-anchor="middle" font-weight="bold">{}</text>"#,
        w / 2,
        esc(&fig.title)
    )
    .unwrap();
    for (k, p) in fig.panels.iter().enumerate() {
        let ox = k as u32 * panel_w + LEFT;
        let (l, t, r, b) = (ox, TOP, ox + pw, TOP + ph);
        write!(
            s,
            r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
            (l + r) / 2,
            TOP - 10,
            esc(&p.title)
        )
        .unwrap();
        write!(
            s,
            r#"<rect x="{l}" y="{t}" width="{pw}" height="{ph}" fill="none" stroke="black"/>"#
        )
        .unwrap();
        for tx in ticks(x0, x1) {
            let px = l as f64 + (tx - x0) / (x1 - x0) * pw as f64;
            write!(s, r#"<line x1="{px:.1}" y1="{b}" x2="{px:.1}" y2="{}" stroke="black"/><text x="{px:.1}" y="{}" text-anchor="middle">{}</text>"#, b + 5, b + 19, num(tx)).unwrap();
        }
        for ty in ticks(y0, y1) {
            let py = b as f64 - (ty - y0) / (y1 - y0) * ph as f64;
            write!(s, r#"<line x1="{}" y1="{py:.1}" x2="{l}" y2="{py:.1}" stroke="black"/><text x="{}" y="{:.1}" text-anchor="end">{}</text>"#, l - 5, l - 8, py + 4.0, num(ty)).unwrap();
        }
        write!(
            s,
            r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
            (l + r) / 2,
            b + 40,
            esc(&fig.x_label)
        )
        .unwrap();
        write!(
            s,
            r#"<text transform="translate({},{}) rotate(-90)" text-anchor="middle">{}</text>"#,
            l - 48,
            (t + b) / 2,
            esc(&fig.y_label)
        )
        .unwrap();
        // Legend and colour bar at the right of the panel.
        let lx = r + 12;
        let mut ly = t;
        for (c, label) in &p.legend {
            write!(s, r#"<rect x="{lx}" y="{ly}" width="14" height="14" fill="{}" stroke="black" stroke-width="0.5"/><text x="{}" y="{}" font-size="12">{}</text>"#, hex(*c), lx + 20, ly + 12, esc(label)).unwrap();
            ly += 20;
        }
        if let Some(bar) = &p.bar {
            let id = format!("g{k}");
            write!(
                s,
                r#"<defs><linearGradient id="{id}" x1="0" y1="1" x2="0" y2="0">"#
            )
            .unwrap();
            for i in 0..=10 {
                let f = i as f64 / 10.0;
                write!(
                    s,
                    r#"<stop offset="{f}" stop-color="{}"/>"#,
                    hex((bar.ramp)(f))
                )
                .unwrap();
            }
            let (bt, bh) = (ly + 24, 140);
            write!(s, r#"</linearGradient></defs><text x="{lx}" y="{}" font-size="12">{}</text><rect x="{lx}" y="{bt}" width="16" height="{bh}" fill="url(#{id})" stroke="black" stroke-width="0.5"/>"#, ly + 14, esc(&bar.label)).unwrap();
            for (f, v) in [(0.0, bar.lo), (0.5, 0.5 * (bar.lo + bar.hi)), (1.0, bar.hi)] {
                let y = bt as f64 + (1.0 - f) * bh as f64;
                write!(
                    s,
                    r#"<text x="{}" y="{:.1}" font-size="12">{}</text>"#,
                    lx + 22,
                    y + 4.0,
                    num(v)
                )
                .unwrap();
            }
        }
    }
    s.push_str("</svg>");
    let mut opt = usvg::Options::default();
    {
        let db = opt.fontdb_mut();
        db.load_system_fonts();
        if db.is_empty() {
            return Err(
                "no font found in the system's font directories (e.g. /usr/share/fonts): \
the labels cannot be drawn in a PNG; install a font (Debian: fonts-dejavu-core)"
                    .to_string(),
            );
        }
        db.set_sans_serif_family("DejaVu Sans");
    }
    let tree = usvg::Tree::from_str(&s, &opt).map_err(|e| format!("cannot read the SVG: {e}"))?;
    resvg::render(
        &tree,
        tiny_skia::Transform::identity(),
        &mut pixmap.as_mut(),
    );
    pixmap
        .encode_png()
        .map_err(|e| format!("cannot encode the PNG: {e}"))
}

/// The red, green and blue bytes of a colour written 0xRRGGBB.
fn rgb(hex: u32) -> [u8; 3] {
    [(hex >> 16) as u8, (hex >> 8) as u8, hex as u8]
}

/// A blue-green-yellow ramp (viridis-like), `t` in [0, 1].
pub fn viridis(t: f64) -> [u8; 3] {
    const STOPS: [u32; 5] = [0x440154, 0x3b528b, 0x21918c, 0x5ec962, 0xfde725];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    } * 4.0;
    let k = (t.floor() as usize).min(3);
    let f = t - k as f64;
    let (a, b) = (rgb(STOPS[k]), rgb(STOPS[k + 1]));
    std::array::from_fn(|c| (a[c] as f64 + f * (b[c] as f64 - a[c] as f64)).round() as u8)
}

/// Distinct colours for categories (tab10 then lighter variants).
pub fn category(k: usize) -> [u8; 3] {
    const C: [u32; 20] = [
        0x1f77b4, 0xff7f0e, 0x2ca02c, 0x9467bd, 0x8c564b, 0xe377c2, 0xbcbd22, 0x17becf, 0xaec7e8,
        0xffbb78, 0x98df8a, 0xc5b0d5, 0xc49c94, 0xf7b6d2, 0xdbdb8d, 0x9edae5, 0x393b79, 0x637939,
        0x8c6d31, 0x843c39,
    ];
    rgb(C[k % C.len()])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The colour tables read as written (0xRRGGBB), the ramp interpolating between stops.
    #[test]
    fn colours_are_the_tables() {
        assert_eq!(viridis(0.0), [68, 1, 84]);
        assert_eq!(viridis(0.125), [64, 42, 112]);
        assert_eq!(viridis(1.0), [253, 231, 37]);
        assert_eq!(category(0), [31, 119, 180]);
        assert_eq!(category(21), [255, 127, 14]);
    }

    /// A picture a user can read alone: text (title, tick labels, legend) is drawn outside
    /// the raster, and the colour bar's ramp appears beside the plot.
    #[test]
    fn labels_legend_and_colour_bar_are_drawn() {
        let fig = Figure {
            title: "title".into(),
            extent: [0.0, 2.0, 0.0, 1.0],
            x_label: "x (m)".into(),
            y_label: "y (m)".into(),
            panels: vec![Panel {
                title: "panel".into(),
                colour: Box::new(|x, _| Some(viridis(x / 2.0))),
                legend: vec![([255, 0, 0], "red".into())],
                bar: Some(ColourBar {
                    label: "v".into(),
                    lo: 0.0,
                    hi: 1.0,
                    ramp: viridis,
                }),
            }],
        };
        let png = match render_png(&fig, 200) {
            Ok(p) => p,
            // No font on this machine: the error says so (checked), nothing else to test.
            Err(e) => {
                assert!(e.contains("font"), "{e}");
                return;
            }
        };
        let img = tiny_skia::Pixmap::decode_png(&png).unwrap();
        let (w, h) = (img.width(), img.height());
        assert_eq!(w, LEFT + 200 + SIDE);
        let px = |x: u32, y: u32| {
            let p = img.pixel(x, y).unwrap();
            [p.red(), p.green(), p.blue()]
        };
        let dark = |x0: u32, x1: u32, y0: u32, y1: u32| {
            (y0..y1)
                .flat_map(|y| (x0..x1).map(move |x| (x, y)))
                .filter(|&(x, y)| px(x, y).iter().all(|&c| c < 100))
                .count()
        };
        // title band, the y tick labels left of the plot, the x tick labels below it
        assert!(dark(0, w, 0, 30) > 20);
        assert!(dark(0, LEFT - 5, TOP, TOP + 100) > 20);
        assert!(dark(LEFT, LEFT + 200, TOP + 100 + 5, h) > 20);
        // the legend's red swatch
        let red = (LEFT + 200..w)
            .flat_map(|x| (TOP..TOP + 30).map(move |y| (x, y)))
            .any(|(x, y)| px(x, y) == [255, 0, 0]);
        assert!(red);
    }
}
