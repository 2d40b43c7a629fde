//! The commands along a path: `cablerank segments` (the validity intervals of every cable
//! configuration), `cablerank rank --path` (criterion 1 along the path) and `cablerank plan`
//! (the CC schedule). The path comes from `--path` (three expressions in `t`) with `--t`, or
//! from a built-in shape (`--circle`, `--segment`, `--polyline`, `--spline`). Every number is
//! computed by the core ([`cablerank::criteria::segments()`], `path_reach`, `plan`); these files
//! parse the options and lay out the answer (a table, or `--json`).
//!
//! This file: the path options shared by the three commands and the path they build;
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

use crate::values;
use cablerank::path::{Path, Plane};
use cablerank::{Error, Robot, Rotation};
use clap::{ArgGroup, Args};

/// Digits shown for the parameter.
const T_DIGITS: usize = 10;

/// The path options, shared by `segments`, `rank` and `plan`: `--path` with `--t`, or a
/// built-in shape (exactly one; the command declares the group).
#[derive(Debug, Args)]
pub struct PathArgs {
    /// The path: three expressions x(t), y(t), z(t) in metres, e.g. 'cos(t), sin(t), 2'
    #[arg(
        long,
        value_name = "X,Y,Z",
        allow_hyphen_values = true,
        requires = "t",
        long_help = "The path of the platform reference point C: three comma-separated expressions \
in the parameter t giving x, y and z in metres, e.g. 'cos(t), sin(t), 2'. The language has \
numbers (2, 0.5, 1e-3), pi, t, + - * / ^ (integer and real powers), unary minus, parentheses \
and the functions sin cos tan exp log sqrt. Needs --t. A syntax error names its column."
    )]
    pub path: Option<String>,

    /// Parameter range a:b, e.g. 0:pi/2 (each end an expression)
    #[arg(
        long = "t",
        value_name = "A:B",
        allow_hyphen_values = true,
        value_parser = values::range,
        long_help = "The parameter range a:b, each end an expression without variables, e.g. \
0:pi/2 or -1:2*pi; a < b. Required with --path; with a shape it restricts the shape's own \
range (the angle in radians for --circle, the distance in metres along --segment and \
--polyline, 0 to n-1 through the n waypoints of --spline). The ends are the doubles nearest \
to their values."
    )]
    pub t: Option<(f64, f64)>,

    /// A horizontal circle: cx,cy,cz,r in metres (t is the angle, default 0:2*pi)
    #[arg(
        long,
        value_name = "CX,CY,CZ,R",
        allow_hyphen_values = true,
        value_parser = values::finite_numbers::<4>(values::CENTRE_RADIUS),
        long_help = "A horizontal circle of centre (cx, cy, cz) and radius r, in metres: \
c(t) = (cx + r cos t, cy + r sin t, cz), t the angle in radians, by default 0:2*pi (the full \
circle); with --t, an arc."
    )]
    pub circle: Option<[f64; 4]>,

    /// A segment: 'x1,y1,z1; x2,y2,z2' in metres (t is the distance from the first point)
    #[arg(
        long,
        value_name = "P;Q",
        allow_hyphen_values = true,
        value_parser = values::points,
        long_help = "A straight segment between two points 'x1,y1,z1; x2,y2,z2' (metres); t is the distance from the first point, in metres."
    )]
    pub segment: Option<::std::vec::Vec<[f64; 3]>>,

    /// A polyline: 'x,y,z; x,y,z; ...' in metres (t is the distance along it)
    #[arg(
        long,
        value_name = "POINTS",
        allow_hyphen_values = true,
        value_parser = values::points,
        long_help = "A polyline through points 'x,y,z; x,y,z; ...' (metres, at least two); t is the distance along it from the first point, in metres."
    )]
    pub polyline: Option<::std::vec::Vec<[f64; 3]>>,

    /// A Catmull-Rom spline through waypoints 'x,y,z; x,y,z; ...' (t from 0 to n-1)
    #[arg(
        long,
        value_name = "POINTS",
        allow_hyphen_values = true,
        value_parser = values::points,
        long_help = "A uniform Catmull-Rom cubic spline through the waypoints 'x,y,z; x,y,z; ...' \
(metres, at least two): C1, through every waypoint, tangent (P[k+1] - P[k-1]) / 2 at inner \
waypoints and one-sided differences at the ends; waypoint k at t = k."
    )]
    pub spline: Option<::std::vec::Vec<[f64; 3]>>,
}

/// The robot, the path and the orientation held along it, shared by `segments` and `plan`
/// (exactly one path option: the group `shape`).
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("shape").required(true).args(["path", "circle", "segment", "polyline", "spline"])))]
pub struct PathQueryArgs {
    /// Robot file (TOML, or a WireX .wcrfx / CASPR .xml file, imported)
    #[arg(
        value_name = "ROBOT",
        long_help = "The robot file (TOML), e.g. examples/merlet2015-8cable.toml."
    )]
    pub robot: String,

    #[command(flatten)]
    pub shape: PathArgs,

    /// Orientation: roll,pitch,yaw in degrees, held constant (default 0,0,0)
    #[arg(
        long,
        value_name = "R,P,Y",
        allow_hyphen_values = true,
        value_parser = values::rpy,
        long_help = "Orientation of the platform, held constant along the path: roll, pitch and yaw in degrees, with R = Rz(yaw) Ry(pitch) Rx(roll). Default: 0,0,0."
    )]
    pub rpy: Option<[f64; 3]>,

    #[command(flatten)]
    pub tension: crate::args::TensionArgs,
}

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
