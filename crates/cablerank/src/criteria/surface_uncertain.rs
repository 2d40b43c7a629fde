//! Criterion 3 over a surface: the CC is robust at every point of the surface `c(u, v)`,
//! with both surface parameters as uncertain variables (see
//! [`crate::criteria::uncertain()`]; the direct method covers the parameter box by cells,
//! and the nominal lengths are those of the nominal model at `c(u, v)`).

use super::surface_reach::{valid_on_whole_surface, SurfaceReachOptions};
use super::uncertain::{uncertain_over, CcUncertain, NominalJet, UncertainOptions};
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::path::Surface;
use crate::robot::Robot;
use crate::statics::{check_cc, Rotation};

/// Criterion 3 for one CC over `surface`. The CC must be proven valid on the whole surface
/// in the nominal model (as for `rank --surface`); the surface must stay in the frame.
/// Errors name `--surface`/`--cc`.
pub fn surface_uncertain(
    robot: &Robot,
    surface: &Surface,
    rotation: &Rotation,
    cables: &[usize],
    opt: &UncertainOptions,
) -> Result<CcUncertain> {
    let cc = check_cc(robot, cables, "cc")?;
    let boxes = SurfaceReachOptions::default().validity_boxes;
    if let Err(why) = valid_on_whole_surface(robot, surface, rotation, &cc, boxes)? {
        return Err(Error::argument(
            "cc",
            format!(
                "CC {cc:?} is not proven valid on the whole surface in the nominal model ({why}; see `cablerank rank --surface`): criterion 3 over a surface needs a CC valid everywhere on it"
            ),
        ));
    }
    let (u, v) = surface.ranges();
    let nominal = |u: Interval, v: Interval| -> Result<NominalJet> {
        let e = surface.enclose(u, v);
        if !e.domain.is_defined() {
            return Err(Error::argument(
                "surface",
                format!(
                    "the surface's expression is not proven defined on [{}, {}] x [{}, {}]",
                    u.inf(),
                    u.sup(),
                    v.inf(),
                    v.sup()
                ),
            ));
        }
        Ok((e.c, e.du, e.dv))
    };
    uncertain_over(robot, rotation, &cc, u, v, &nominal, opt)
}
