//! Poses: position of the platform reference point `C` (world frame, m) and a constant
//! orientation (roll, pitch, yaw in degrees: `R = Rz(yaw) Ry(pitch) Rx(roll)`).

use crate::error::{Error, Result, Source};
use crate::interval::{pt, Interval};
use crate::robot::Robot;
use std::fmt;

/// Orientation of the platform. The rotation matrix is enclosed with intervals (the
/// trigonometric functions are inari's, correctly rounded outward); the identity is exact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rotation {
    rpy_deg: [f64; 3],
}

impl Default for Rotation {
    fn default() -> Self {
        Rotation::identity()
    }
}

impl Rotation {
    pub fn identity() -> Rotation {
        Rotation { rpy_deg: [0.0; 3] }
    }

    /// Roll, pitch, yaw in degrees (`R = Rz(yaw) Ry(pitch) Rx(roll)`).
    pub fn from_rpy_deg(rpy: [f64; 3]) -> Result<Rotation> {
        if rpy.iter().any(|x| !x.is_finite()) {
            return Err(Error::InvalidPose {
                origin: Source::Argument("rpy".into()),
                problem: format!("expected three finite angles in degrees, found {rpy:?}"),
            });
        }
        Ok(Rotation { rpy_deg: rpy })
    }

    pub fn rpy_deg(&self) -> [f64; 3] {
        self.rpy_deg
    }

    pub fn is_identity(&self) -> bool {
        self.rpy_deg == [0.0; 3]
    }

    /// Enclosure of the rotation matrix (row-major).
    pub fn matrix(&self) -> [[Interval; 3]; 3] {
        let one = pt(1.0);
        let zero = pt(0.0);
        if self.is_identity() {
            return [[one, zero, zero], [zero, one, zero], [zero, zero, one]];
        }
        let rad = |d: f64| pt(d) * (Interval::PI / pt(180.0));
        let (r, p, y) = (
            rad(self.rpy_deg[0]),
            rad(self.rpy_deg[1]),
            rad(self.rpy_deg[2]),
        );
        let (cr, sr, cp, sp, cy, sy) = (r.cos(), r.sin(), p.cos(), p.sin(), y.cos(), y.sin());
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    }

    /// Floating-point rotation matrix (midpoints), to guide searches and to plot.
    pub fn matrix_f64(&self) -> [[f64; 3]; 3] {
        let m = self.matrix();
        let mut out = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                out[i][j] = m[i][j].mid();
            }
        }
        out
    }
}

/// A pose of the platform.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Position of `C`, world frame, m.
    pub position: [f64; 3],
    pub rotation: Rotation,
}

impl fmt::Display for Pose {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let p = self.position;
        write!(f, "({}, {}, {})", p[0], p[1], p[2])?;
        if !self.rotation.is_identity() {
            let r = self.rotation.rpy_deg();
            write!(f, " rpy ({}, {}, {}) deg", r[0], r[1], r[2])?;
        }
        Ok(())
    }
}

impl Pose {
    /// A pose with identity orientation. The position must be finite.
    pub fn new(position: [f64; 3]) -> Result<Pose> {
        Pose::with_rotation(position, Rotation::identity())
    }

    pub fn with_rotation(position: [f64; 3], rotation: Rotation) -> Result<Pose> {
        if position.iter().any(|x| !x.is_finite()) {
            return Err(Error::InvalidPose {
                origin: Source::Argument("position".into()),
                problem: format!(
                    "expected three finite coordinates x,y,z in metres, found {position:?}"
                ),
            });
        }
        Ok(Pose { position, rotation })
    }

    /// World coordinates `b_i = c + R B_i` (m) of every attachment, in floating point (the
    /// rotation's midpoint matrix): for drawing, not certified.
    pub fn attachment_points_f64(&self, robot: &Robot) -> Vec<[f64; 3]> {
        let r = self.rotation.matrix_f64();
        robot
            .cables()
            .iter()
            .map(|c| {
                std::array::from_fn(|i| {
                    self.position[i] + (0..3).map(|j| r[i][j] * c.attachment[j]).sum::<f64>()
                })
            })
            .collect()
    }

    /// Parse `x,y,z` (metres), as given on the command line. `option` names the option in
    /// error messages.
    pub fn parse_position(text: &str, option: &str) -> Result<[f64; 3]> {
        let err = |p: String| Error::InvalidPose {
            origin: Source::Argument(option.to_string()),
            problem: p,
        };
        let parts: Vec<&str> = text.split(',').map(|s| s.trim()).collect();
        if parts.len() != 3 {
            return Err(err(format!("expected three comma-separated numbers x,y,z in metres (e.g. 0,1,2), found {text:?}")));
        }
        let mut v = [0.0; 3];
        for (k, p) in parts.iter().enumerate() {
            v[k] = p.parse::<f64>().map_err(|_| {
                err(format!(
                    "coordinate {} of {text:?} is not a number: {p:?}",
                    ["x", "y", "z"][k]
                ))
            })?;
            if !v[k].is_finite() {
                return Err(err(format!(
                    "coordinate {} of {text:?} is not finite",
                    ["x", "y", "z"][k]
                )));
            }
        }
        Ok(v)
    }

    /// The pose must lie within the frame: the position of `C` within the horizontal
    /// bounding box of the anchors (outside it no suspended equilibrium is meaningful).
    pub fn check_within_frame(&self, robot: &Robot) -> Result<()> {
        let (lo, hi) = robot.anchor_bounds();
        let p = self.position;
        for k in 0..2 {
            if p[k] < lo[k] || p[k] > hi[k] {
                return Err(Error::InvalidPose {
                    origin: Source::Argument("pose".into()),
                    problem: format!(
                        "{self} is outside the frame: {} = {} is not within the anchors' range [{}, {}]",
                        ["x", "y"][k], p[k], lo[k], hi[k]
                    ),
                });
            }
        }
        if p[2] >= hi[2] {
            return Err(Error::InvalidPose {
                origin: Source::Argument("pose".into()),
                problem: format!(
                    "{self} is outside the frame: z = {} is not below the highest anchor (z = {})",
                    p[2], hi[2]
                ),
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_position_errors() {
        assert_eq!(
            Pose::parse_position("0, 1,2", "--pose").unwrap(),
            [0.0, 1.0, 2.0]
        );
        let e = Pose::parse_position("0,1", "--pose").unwrap_err();
        assert!(e.to_string().contains("--pose"));
        assert!(Pose::parse_position("0,x,2", "--pose")
            .unwrap_err()
            .to_string()
            .contains("coordinate y"));
        assert!(Pose::parse_position("0,nan,2", "--pose").is_err());
    }

    #[test]
    fn rotation_is_orthonormal() {
        let r = Rotation::from_rpy_deg([10.0, -20.0, 35.0])
            .unwrap()
            .matrix();
        for i in 0..3 {
            for j in 0..3 {
                let d = r[i][0] * r[j][0] + r[i][1] * r[j][1] + r[i][2] * r[j][2];
                assert!(d.contains(if i == j { 1.0 } else { 0.0 }));
                assert!(d.wid() < 1e-14);
            }
        }
    }
}
