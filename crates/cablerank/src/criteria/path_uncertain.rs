//! Criterion 3 along a path (the paper left it unimplemented): the CC is robust at every
//! point of the path, with the path parameter `t` as one more uncertain variable (see
//! [`crate::criteria::uncertain()`]; the branch and bound bisects `t` like the other
//! parameters, and the nominal lengths are those of the nominal model at `c(t)`).

use super::segments::{segments, SegmentOptions};
use super::uncertain::{uncertain_along, CcUncertain, NominalJet, UncertainOptions};
use crate::error::{Error, Result};
use crate::interval::Interval;
use crate::path::Path;
use crate::robot::Robot;
use crate::statics::{check_cc, Rotation};

/// Criterion 3 for one CC along `path`. The CC must be valid on the whole path in the
/// nominal model (certified validity intervals, [`segments`]); the path must stay in the
/// frame. Errors name `--path`/`--cc`.
pub fn path_uncertain(
    robot: &Robot,
    path: &Path,
    rotation: &Rotation,
    cables: &[usize],
    opt: &UncertainOptions,
) -> Result<CcUncertain> {
    let cc = check_cc(robot, cables, "cc")?;
    let seg = segments(robot, path, rotation, &SegmentOptions::default())?;
    let (t0, t1) = path.range();
    let mine = seg.configurations.iter().find(|c| c.cables == cc);
    let whole = mine
        .map(|c| super::path_reach::covers_whole_path(&c.intervals, t0, t1))
        .unwrap_or(false);
    if !whole {
        return Err(Error::argument(
            "cc",
            format!(
                "CC {:?} is not proven valid on the whole path in the nominal model (see `cablerank segments`): criterion 3 along a path needs a CC valid everywhere on it",
                cc
            ),
        ));
    }
    let nominal = |t: Interval, _v: Interval| -> Result<NominalJet> {
        let e = path.enclose(t);
        if !e.domain.is_defined() {
            return Err(Error::argument(
                "path",
                format!(
                    "the path's expression is not proven defined on [{}, {}]",
                    t.inf(),
                    t.sup()
                ),
            ));
        }
        Ok((e.c, e.dc, [crate::interval::pt(0.0); 3]))
    };
    uncertain_along(robot, rotation, &cc, (t0, t1), &nominal, opt)
}
