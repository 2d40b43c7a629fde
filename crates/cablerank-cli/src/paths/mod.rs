//! The commands along a path: `cablerank segments` (the validity intervals of every cable
//! configuration), `cablerank rank --path` (criterion 1 along the path) and `cablerank plan`
//! (the CC schedule). The path comes from `--path` (three expressions in `t`) with `--t`, or
//! from a built-in shape (`--circle`, `--segment`, `--polyline`, `--spline`). Every number is
//! computed by the core ([`cablerank::criteria::segments()`], `path_reach`, `plan`); these files
//! parse the options and lay out the answer (a table, or `--json`).
//!
//! This file: the path the options build (the options, [`PathArgs`], are declared in `args`);
//! `validity` (`segments`: the command and its layout), `rank` (`rank --path`), `schedule`
//! (`plan`) and `plot` (the `--plot` pictures) hold the rest.

mod plot;
mod rank;
mod schedule;
mod validity;

pub use plot::*;
pub use rank::*;
pub use schedule::*;
pub use validity::*;

pub use crate::args::{PathArgs, PathQueryArgs};

use cablerank::path::{Path, Plane};
use cablerank::{Error, Robot, Rotation};

/// Digits shown for the parameter.
const T_DIGITS: usize = 10;

impl PathQueryArgs {
    /// The robot (with the tension limits of the options), the path and the orientation.
    pub fn load(&self) -> Result<(Robot, Path, Rotation), String> {
        let robot = crate::import::load_robot(&self.robot).map_err(crate::cli_message)?;
        let robot = crate::with_limits(robot, &self.tension)?;
        let rotation = crate::rotation_arg(self.rpy).map_err(crate::cli_message)?;
        let path = build_path(&self.shape).map_err(crate::cli_message)?;
        Ok((robot, path, rotation))
    }

    /// The message of an error of the core along the path: where the path meets the robot, it
    /// names the robot file.
    pub fn error(&self, e: Error) -> String {
        match e {
            Error::InvalidPose { .. } | Error::InvalidConfiguration { .. } => {
                format!("{}: {}", self.robot, crate::flag_names(e))
            }
            _ => crate::cli_message(e),
        }
    }
}

/// The path in a table's title: `path DESCRIPTION, t in [t0, t1]`.
pub(crate) fn path_title(path: &Path, (t0, t1): (f64, f64)) -> String {
    format!("path {}, t in [{t0}, {t1}]", path.description())
}

/// Check that `option` gave `n` points (`what` says which and `unit` what the count in the
/// error counts).
pub(crate) fn count_points(
    p: &[[f64; 3]],
    option: &str,
    n: usize,
    what: &str,
    unit: &str,
) -> Result<(), Error> {
    if p.len() != n {
        let found = format!("expected {what}, found {}{unit}", p.len());
        return Err(Error::argument(option, found));
    }
    Ok(())
}

/// The path of the options.
pub fn build_path(a: &PathArgs) -> Result<Path, Error> {
    let range = a.t;
    let path = if let Some(text) = &a.path {
        let (t0, t1) = range
            .ok_or_else(|| Error::argument("--t", "--path needs the parameter range --t a:b"))?;
        return Path::parse(text, t0, t1);
    } else if let Some(v) = a.circle {
        match range {
            Some((t0, t1)) => return Path::arc([v[0], v[1], v[2]], v[3], Plane::XY, t0, t1),
            None => Path::circle([v[0], v[1], v[2]], v[3], Plane::XY)?,
        }
    } else if let Some(p) = &a.segment {
        count_points(p, "--segment", 2, "two points 'x1,y1,z1; x2,y2,z2'", "")?;
        Path::segment(p[0], p[1])?
    } else if let Some(p) = &a.polyline {
        Path::polyline(p)?
    } else if let Some(p) = &a.spline {
        Path::catmull_rom(p)?
    } else {
        return Err(Error::argument(
            "--path",
            "give a path: --path with --t, --circle, --segment, --polyline or --spline",
        ));
    };
    match range {
        Some((t0, t1)) => path.with_range(t0, t1),
        None => Ok(path),
    }
}
