//! [`Robot`]: the fixed description of a suspended cable-driven parallel robot, and its
//! file formats (TOML; imports of CASPR and WireX files). A `Robot` is immutable once built
//! and always valid: every constructor checks it. May depend on: `error`, roxmltree.

mod caspr;
pub mod import;
mod toml_file;
mod wirex;

use crate::error::{check_field, Error, Result, Source};

pub use caspr::bodies_beside;
pub use import::{check_suspended, import, import_with, ImportOptions, Imported};
pub use toml_file::{from_toml_str, load_toml, to_toml_string};

/// Default gravitational acceleration, m/s^2.
pub const DEFAULT_GRAVITY: f64 = 9.81;

/// One cable: anchor `A_i` (world frame, m) and attachment `B_i` (platform frame, m).
#[derive(Debug, Clone, PartialEq)]
pub struct Cable {
    /// `A_i`, where the cable leaves its winch, world frame, m.
    pub anchor: [f64; 3],
    /// `B_i`, where it is attached on the platform, platform frame, m.
    pub attachment: [f64; 3],
    /// Optional name (numbering is always 1..m in file order).
    pub name: Option<String>,
    /// Tension limits `tau_min <= tau_i <= tau_max`, N (SPEC section 1): default `0` and
    /// `+inf` (the paper's model: a cable only has to pull).
    pub tau_min: f64,
    pub tau_max: f64,
}

impl Cable {
    /// A cable without tension limits (`0` and `+inf`).
    pub fn new(anchor: [f64; 3], attachment: [f64; 3], name: Option<String>) -> Cable {
        Cable {
            anchor,
            attachment,
            name,
            tau_min: 0.0,
            tau_max: f64::INFINITY,
        }
    }

    /// True when the limits are the default ones (`0` and `+inf`).
    pub fn unlimited(&self) -> bool {
        self.tau_min == 0.0 && self.tau_max == f64::INFINITY
    }
}

/// Check tension limits: `min` finite and `>= 0`, `max` not NaN and `>= min` (`+inf` for
/// none). The errors name `fields` (`["cable[3].tension[0]", "cable[3].tension[1]"]`,
/// `["tension.min", "tension.max"]`).
pub fn check_tension_limits(origin: &Source, fields: [&str; 2], min: f64, max: f64) -> Result<()> {
    check_field(
        min.is_finite() && min >= 0.0,
        origin,
        fields[0],
        "a finite tension >= 0 in N",
        min,
    )?;
    check_field(
        !(max.is_nan() || max < min),
        origin,
        fields[1],
        &format!("a tension >= the minimum {min} N (or none for no upper limit)"),
        max,
    )
}

/// A suspended CDPR with `m >= 6` cables.
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    name: String,
    gravity: f64,
    mass: f64,
    center_of_mass: [f64; 3],
    cables: Vec<Cable>,
}

fn check_finite(origin: &Source, field: &str, v: &[f64]) -> Result<()> {
    for (k, x) in v.iter().enumerate() {
        let name = if v.len() > 1 {
            format!("{field}[{k}]")
        } else {
            field.to_string()
        };
        check_field(x.is_finite(), origin, name, "a finite number", x)?;
    }
    Ok(())
}

/// A finite positive number (the mass, gravity).
fn check_positive(origin: &Source, field: &str, x: f64, expected: &str) -> Result<()> {
    check_finite(origin, field, &[x])?;
    check_field(x > 0.0, origin, field, expected, x)
}

impl Robot {
    /// Build and validate a robot. `origin` is used in error messages.
    ///
    /// Checks: at least 6 cables; every number finite; mass and gravity positive; no two
    /// cables with the same anchor and the same attachment.
    pub fn new(
        name: impl Into<String>,
        mass: f64,
        center_of_mass: [f64; 3],
        gravity: f64,
        cables: Vec<Cable>,
        origin: Source,
    ) -> Result<Robot> {
        check_positive(&origin, "platform.mass", mass, "a positive mass in kg")?;
        check_positive(
            &origin,
            "gravity",
            gravity,
            "a positive acceleration in m/s^2",
        )?;
        check_finite(&origin, "platform.center_of_mass", &center_of_mass)?;
        if cables.len() < 6 {
            return Err(Error::TooFewCables {
                origin,
                count: cables.len(),
            });
        }
        for (i, c) in cables.iter().enumerate() {
            check_finite(&origin, &format!("cable[{}].anchor", i + 1), &c.anchor)?;
            check_finite(
                &origin,
                &format!("cable[{}].attachment", i + 1),
                &c.attachment,
            )?;
            check_tension_limits(
                &origin,
                [
                    &format!("cable[{}].tension[0]", i + 1),
                    &format!("cable[{}].tension[1]", i + 1),
                ],
                c.tau_min,
                c.tau_max,
            )?;
        }
        for i in 0..cables.len() {
            for j in (i + 1)..cables.len() {
                if cables[i].anchor == cables[j].anchor
                    && cables[i].attachment == cables[j].attachment
                {
                    return Err(Error::DuplicateCable {
                        origin,
                        first: i + 1,
                        second: j + 1,
                    });
                }
            }
        }
        Ok(Robot {
            name: name.into(),
            gravity,
            mass,
            center_of_mass,
            cables,
        })
    }

    /// Build from arrays (anchors and attachments, one row per cable), as the Python API does.
    pub fn from_arrays(
        anchors: &[[f64; 3]],
        attachments: &[[f64; 3]],
        mass: f64,
        center_of_mass: [f64; 3],
        gravity: f64,
    ) -> Result<Robot> {
        if anchors.len() != attachments.len() {
            return Err(Error::field(
                &Source::Memory,
                "attachments",
                format!("{} rows, one per anchor", anchors.len()),
                format!("{} rows", attachments.len()),
            ));
        }
        let cables = anchors
            .iter()
            .zip(attachments)
            .map(|(a, b)| Cable::new(*a, *b, None))
            .collect();
        Robot::new(
            "robot",
            mass,
            center_of_mass,
            gravity,
            cables,
            Source::Memory,
        )
    }

    /// Load a robot file; the format is chosen by the extension (case-insensitive):
    /// `.wcrfx` is a WireX robot file and `.xml` a CASPR model (the cables file, its bodies
    /// file `X_bodies.xml` beside `X_cables.xml`), both read by [`import()`] (which refuses a
    /// robot that is not suspended); anything else, `.toml` included, is the TOML robot file.
    /// Imported files are in metres like cablerank; nothing is converted.
    pub fn load(path: &str) -> Result<Robot> {
        let ext = std::path::Path::new(path)
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase());
        match ext.as_deref() {
            Some("wcrfx") | Some("xml") => import(path, None).map(|i| i.robot),
            _ => load_toml(path),
        }
    }

    pub fn name(&self) -> &str {
        &self.name
    }
    /// Number of cables `m`.
    pub fn num_cables(&self) -> usize {
        self.cables.len()
    }
    pub fn cables(&self) -> &[Cable] {
        &self.cables
    }
    /// Platform mass, kg.
    pub fn mass(&self) -> f64 {
        self.mass
    }
    /// Gravity, m/s^2.
    pub fn gravity(&self) -> f64 {
        self.gravity
    }
    /// Centre of mass `G`, platform frame, m.
    pub fn center_of_mass(&self) -> [f64; 3] {
        self.center_of_mass
    }

    /// The same robot with another mass (kg).
    pub fn with_mass(&self, mass: f64) -> Result<Robot> {
        Robot::new(
            self.name.clone(),
            mass,
            self.center_of_mass,
            self.gravity,
            self.cables.clone(),
            Source::Argument("mass".into()),
        )
    }

    /// The same robot with every cable's tension limits replaced: `min` (N) and `max` (N,
    /// `f64::INFINITY` for none) where given, the cable's own limits otherwise (the command
    /// line's `--tension-min` and `--tension-max`). Errors name `option_min`/`option_max`.
    pub fn with_tension_limits(
        &self,
        min: Option<f64>,
        max: Option<f64>,
        option_min: &str,
        option_max: &str,
    ) -> Result<Robot> {
        let mut cables = self.cables.clone();
        for (i, c) in cables.iter_mut().enumerate() {
            if let Some(m) = min {
                c.tau_min = m;
            }
            if let Some(m) = max {
                c.tau_max = m;
            }
            let which = match (min.is_some(), max.is_some()) {
                (true, false) => option_min,
                (false, true) => option_max,
                _ if !(c.tau_min.is_finite() && c.tau_min >= 0.0) => option_min,
                _ => option_max,
            };
            if !(c.tau_min.is_finite() && c.tau_min >= 0.0)
                || c.tau_max.is_nan()
                || c.tau_max < c.tau_min
            {
                return Err(Error::argument(
                    which,
                    format!(
                        "expected tension limits 0 <= min <= max (N), found min {} and max {} for cable {}",
                        c.tau_min, c.tau_max, i + 1
                    ),
                ));
            }
        }
        Ok(Robot {
            cables,
            ..self.clone()
        })
    }

    /// Tension limits `(tau_min, tau_max)` of every cable, N.
    pub fn tension_limits(&self) -> Vec<(f64, f64)> {
        self.cables.iter().map(|c| (c.tau_min, c.tau_max)).collect()
    }

    /// True when no cable has limits other than `0` and `+inf` (the paper's model).
    pub fn unlimited(&self) -> bool {
        self.cables.iter().all(Cable::unlimited)
    }

    /// The same robot with its cables in another order: cable `k` of the result is cable
    /// `order[k]` (0-based) of `self`. `order` must be a permutation of `0..m`.
    pub fn permuted(&self, order: &[usize]) -> Result<Robot> {
        let m = self.cables.len();
        let mut seen = vec![false; m];
        let ok = order.len() == m
            && order
                .iter()
                .all(|&i| i < m && !std::mem::replace(&mut seen[i], true));
        if !ok {
            return Err(Error::argument(
                "order",
                format!("expected a permutation of 0..{m}, found {order:?}"),
            ));
        }
        let cables = order.iter().map(|&i| self.cables[i].clone()).collect();
        Ok(Robot {
            cables,
            ..self.clone()
        })
    }

    /// Axis-aligned bounding box of the anchors, `(min, max)`.
    pub fn anchor_bounds(&self) -> ([f64; 3], [f64; 3]) {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for c in &self.cables {
            for k in 0..3 {
                lo[k] = lo[k].min(c.anchor[k]);
                hi[k] = hi[k].max(c.anchor[k]);
            }
        }
        (lo, hi)
    }

    /// Default search radius of criterion 1: the length of the diagonal of the anchors'
    /// bounding box (SPEC section 3).
    pub fn default_max_radius(&self) -> f64 {
        let (lo, hi) = self.anchor_bounds();
        ((hi[0] - lo[0]).powi(2) + (hi[1] - lo[1]).powi(2) + (hi[2] - lo[2]).powi(2)).sqrt()
    }
}

/// The error for an unknown key `key` of a table (`field` its prefix, `platform.`;
/// `shown` the table as the user sees it, `[platform]`), with the nearest of `known`.
pub(crate) fn unknown_key(
    origin: &Source,
    field: &str,
    shown: &str,
    key: &str,
    known: &[&str],
) -> Error {
    let list = known
        .iter()
        .map(|k| format!("`{k}`"))
        .collect::<Vec<_>>()
        .join(", ");
    let hint = nearest(key, known)
        .map(|k| format!("did you mean `{k}`? "))
        .unwrap_or_default();
    Error::field(
        origin,
        format!("{field}{key}"),
        format!("a known key of {shown} ({hint}the keys of {shown} are {list})"),
        format!("the unknown key `{key}`"),
    )
}

/// The known key nearest to `key` (edit distance, case-insensitive), if it is close
/// enough to be a likely misspelling (at most a third of its letters wrong, at least 1).
pub(crate) fn nearest<'a>(key: &str, known: &[&'a str]) -> Option<&'a str> {
    let key = key.to_lowercase();
    known
        .iter()
        .map(|k| (edit_distance(&key, &k.to_lowercase()), *k))
        .min()
        .filter(|(d, k)| *d <= (k.len().max(key.len()) / 3).max(1))
        .map(|(_, k)| k)
}

/// Levenshtein distance between two strings, by characters.
fn edit_distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            cur[j + 1] = (prev[j] + usize::from(ca != cb))
                .min(prev[j + 1] + 1)
                .min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// A parser's message on one line (the project's errors are one line): its header
/// (`TOML parse error at line 1, column 12`), its explanation, and the offending source line
/// clipped to `2 * CLIP` characters around the column (a TOML error quotes the whole line,
/// which may be 200 kB long), the character at the column marked `>>c<<` where the parser's
/// caret pointed.
pub(crate) fn clip_syntax_error(msg: &str) -> String {
    const CLIP: usize = 60;
    let lines: Vec<&str> = msg.trim().lines().collect();
    // A snippet line is `gutter | body`; the caret line's body is spaces then `^`s.
    let body_of = |l: &str| -> Option<Vec<char>> {
        let g = l.find('|')?;
        let rest = &l[g + 1..];
        Some(rest.strip_prefix(' ').unwrap_or(rest).chars().collect())
    };
    let is_caret = |b: &[char]| b.contains(&'^') && b.iter().all(|&c| c == ' ' || c == '^');
    let mut source: Option<Vec<char>> = None;
    let mut col: Option<usize> = None;
    let mut text: Vec<String> = Vec::new();
    for l in &lines {
        match body_of(l) {
            Some(b) if is_caret(&b) => col = b.iter().position(|&c| c == '^'),
            Some(b) => {
                if !b.iter().all(|c| c.is_whitespace()) {
                    source = Some(b);
                }
            }
            None => {
                let chars: Vec<char> = l.chars().collect();
                text.push(if chars.len() > 2 * CLIP {
                    format!("{}...", chars[..2 * CLIP].iter().collect::<String>())
                } else {
                    l.trim().to_string()
                });
            }
        }
    }
    let mut out = text.join(": ");
    if let Some(src) = source {
        let c = col.unwrap_or(0).min(src.len());
        let a = c.saturating_sub(CLIP);
        let b = (c + CLIP).min(src.len());
        let piece = |x: usize, y: usize| src[x..y].iter().collect::<String>();
        let at = if c < src.len() {
            format!(">>{}<<{}", src[c], piece(c + 1, b))
        } else {
            ">><<".to_string()
        };
        out.push_str(&format!(
            " (at: `{}{}{}{}`)",
            if a > 0 { "..." } else { "" },
            piece(a, c),
            at,
            if b < src.len() { "..." } else { "" }
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cables(n: usize) -> Vec<Cable> {
        (0..n)
            .map(|i| {
                let t = i as f64;
                Cable::new(
                    [t.cos() * 5.0, t.sin() * 5.0, 4.0],
                    [0.1 * t.cos(), 0.1 * t.sin(), 0.0],
                    None,
                )
            })
            .collect()
    }

    #[test]
    fn rejects_too_few_cables() {
        let e = Robot::new("r", 1.0, [0.0; 3], 9.81, cables(5), Source::Memory).unwrap_err();
        assert_eq!(e.kind(), "too_few_cables");
    }

    #[test]
    fn rejects_nan_and_negative_mass() {
        let mut c = cables(6);
        c[2].anchor[1] = f64::NAN;
        let e = Robot::new("r", 1.0, [0.0; 3], 9.81, c, Source::Memory).unwrap_err();
        assert!(e.to_string().contains("cable[3].anchor[1]"), "{e}");
        let e = Robot::new("r", -1.0, [0.0; 3], 9.81, cables(6), Source::Memory).unwrap_err();
        assert!(e.to_string().contains("platform.mass"), "{e}");
    }

    #[test]
    fn permutation_is_checked() {
        let r = Robot::new("r", 1.0, [0.0; 3], 9.81, cables(7), Source::Memory).unwrap();
        assert_eq!(
            r.permuted(&[6, 5, 4, 3, 2, 1, 0]).unwrap().cables()[0],
            r.cables()[6]
        );
        assert!(r.permuted(&[0, 1, 2, 3, 4, 5]).is_err());
        assert!(r.permuted(&[0, 0, 1, 2, 3, 4, 5]).is_err());
        assert!(r.permuted(&[0, 1, 2, 3, 4, 5, 7]).is_err());
    }

    #[test]
    fn tension_limits_are_checked() {
        let mut c = cables(6);
        c[1].tau_min = 2.0;
        c[1].tau_max = 1.0;
        let e = Robot::new("r", 1.0, [0.0; 3], 9.81, c, Source::Memory).unwrap_err();
        assert!(e.to_string().contains("cable[2].tension[1]"), "{e}");
        let mut c = cables(6);
        c[3].tau_min = -1.0;
        let e = Robot::new("r", 1.0, [0.0; 3], 9.81, c, Source::Memory).unwrap_err();
        assert!(e.to_string().contains("cable[4].tension[0]"), "{e}");
        let mut c = cables(6);
        c[0].tau_max = f64::NAN;
        assert!(Robot::new("r", 1.0, [0.0; 3], 9.81, c, Source::Memory).is_err());
        let r = Robot::new("r", 1.0, [0.0; 3], 9.81, cables(6), Source::Memory).unwrap();
        assert!(r.unlimited());
        let l = r
            .with_tension_limits(Some(0.5), Some(8.0), "--tension-min", "--tension-max")
            .unwrap();
        assert!(!l.unlimited());
        assert_eq!(l.tension_limits()[5], (0.5, 8.0));
        let e = r
            .with_tension_limits(Some(9.0), Some(8.0), "--tension-min", "--tension-max")
            .unwrap_err();
        assert!(e.to_string().contains("--tension-max"), "{e}");
        let e = r
            .with_tension_limits(Some(f64::NAN), None, "--tension-min", "--tension-max")
            .unwrap_err();
        assert!(e.to_string().contains("--tension-min"), "{e}");
    }

    #[test]
    fn rejects_duplicate_cables() {
        let mut c = cables(7);
        c[6] = c[1].clone();
        let e = Robot::new("r", 1.0, [0.0; 3], 9.81, c, Source::Memory).unwrap_err();
        assert_eq!(e.kind(), "duplicate_cable");
    }
}
