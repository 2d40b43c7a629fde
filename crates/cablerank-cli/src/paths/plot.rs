//! `--plot` of `segments` and `rank --path`: the file checks, and the pictures (the valid
//! stretches along the path, the timeline, the index along the path).

use cablerank::criteria::{CcPathReach, Segments};
use cablerank::path::Path;
use cablerank::{Error, Robot, Rotation};

/// `--help` of `--plot` (segments and rank), with the core's sampling of the index.
pub fn plot_help() -> String {
    format!(
        "Also write the pictures to FILE.svg (the table or JSON is still printed): one SVG with \
stacked panels. (1) The path in the plane of its first two coordinates x, y (or of the two \
coordinates of largest extent when z varies more than x or y), with each CC valid somewhere \
drawn along its valid stretches, offset outwards by one lane per CC along the path's in-plane \
normal (concentric arcs for a circle), one colour per CC, as in Figure 2 of the paper; \
stretches shorter than 3 pixels are drawn as a ringed dot. (2) A timeline: the parameter t on \
the x axis, one row per CC valid somewhere, a bar per validity interval (at least 3 pixels \
wide). (3) With `rank --path`: for each CC valid on the whole path, its pose index at {} \
sampled points of the path (criterion 1 at each point, computed by the core with the index \
only, tolerance {:e} m) as a curve against t, and its certified path index as a dashed line \
with the argmin marked. A name ending in .png writes the picture rasterised at twice the SVG's \
size (resvg, text in the system's fonts, e.g. DejaVu Sans in /usr/share/fonts; an error says \
so when none is found).",
        INDEX_SAMPLES + 1,
        cablerank::criteria::path_reach::INDEX_SAMPLE_TOL
    )
}

/// Check the `--plot` file before any work: a name ending in .svg or .png that can be
/// written.
pub fn check_plot(file: &str) -> Result<(), String> {
    crate::check_output_named("--plot", file, [".svg", ".png"])
}

/// Write `svg` to `file`: as it is for `.svg`, rasterised for `.png`.
pub fn write_plot(file: &str, svg: &str) -> Result<(), String> {
    let lower = file.to_ascii_lowercase();
    if lower.ends_with(".svg") {
        std::fs::write(file, svg).map_err(|e| format!("--plot: cannot write {file:?}: {e}"))
    } else if lower.ends_with(".png") {
        let png = crate::svg::rasterise(svg, 2.0).map_err(|e| format!("--plot {file:?}: {e}"))?;
        std::fs::write(file, png).map_err(|e| format!("--plot: cannot write {file:?}: {e}"))
    } else {
        Err(Error::argument(
            "--plot",
            format!("expected a file name ending in .svg or .png, found {file:?}"),
        )
        .to_string())
    }
}

/// The pictures of `segments --plot` (the path with the valid stretches, the timeline).
pub fn segments_svg(robot: &Robot, path: &Path, s: &Segments) -> String {
    let fig = crate::svg::Figure {
        title: plot_title(robot, path),
        path,
        ccs: s
            .configurations
            .iter()
            .filter(|c| c.valid_somewhere())
            .map(|c| stretches(&c.cables, &c.intervals))
            .collect(),
        index: Vec::new(),
        index_panel: false,
    };
    crate::svg::figure_svg(&fig)
}

fn stretches(
    cables: &[usize],
    intervals: &[cablerank::criteria::ValidInterval],
) -> crate::svg::CcStretches {
    crate::svg::CcStretches {
        cables: cables.to_vec(),
        intervals: intervals.iter().map(|i| (i.start.lo, i.end.hi)).collect(),
    }
}

fn plot_title(robot: &Robot, path: &Path) -> String {
    let (t0, t1) = path.range();
    format!(
        "{}: path {}, t in [{}, {}]",
        robot.name(),
        path.description(),
        short_t(t0),
        short_t(t1)
    )
}

fn short_t(t: f64) -> String {
    let s = format!("{t:.6}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// Steps of the index curve of `rank --path --plot` (the core's).
pub use cablerank::criteria::path_reach::INDEX_SAMPLES;

/// The pictures of `rank --path --plot`: the stretches, the timeline, and the index along
/// the path (the pose index at sampled points computed by the core's `criteria::reach`).
pub fn rank_path_svg(
    robot: &Robot,
    path: &Path,
    rotation: &Rotation,
    max_radius: f64,
    ccs: &[CcPathReach],
) -> Result<String, String> {
    let index =
        cablerank::criteria::index_series(robot, path, rotation, max_radius, ccs, INDEX_SAMPLES)
            .map_err(crate::cli_message)?;
    let fig = crate::svg::Figure {
        title: plot_title(robot, path),
        path,
        ccs: ccs
            .iter()
            .filter(|c| !c.intervals.is_empty())
            .map(|c| stretches(&c.cables, &c.intervals))
            .collect(),
        index,
        index_panel: true,
    };
    Ok(crate::svg::figure_svg(&fig))
}
