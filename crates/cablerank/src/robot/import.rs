//! Import of robots described for other tools: CASPR model XML (`caspr`) and
//! WireX/WireCenter `.wcrfx` (`wirex`). May depend on: `error`, the rest of `robot`,
//! roxmltree.
//!
//! What is read is the geometry a suspended CDPR needs: per cable the anchor `A_i` (world
//! frame) and the attachment `B_i` (platform frame), the platform mass and centre of mass.
//! Everything else in the file (pulleys, winches, cable properties and force limits,
//! inertia, frame orientations, display settings) is **not carried over**, and
//! [`Imported::dropped`] says so, item by item, for what the file actually contains.
//!
//! Units: both formats are in SI units (metres, kilograms), like cablerank; nothing is
//! converted. Gravity is not in either format: it is [`super::DEFAULT_GRAVITY`].
//!
//! An imported robot must be suspended ([`check_suspended`]): a robot with anchors on two
//! levels (a fully-constrained design, such as WireX's IPAnema and Segesta) is refused
//! with [`Error::NotSuspendedRobot`], unless [`ImportOptions::allow_not_suspended`] is set.

use super::{Cable, Robot, DEFAULT_GRAVITY};
use crate::error::{Error, Result, Source};
use roxmltree::{Document, Node};

/// A robot imported from another tool's file, with what was left behind.
#[derive(Debug, Clone, PartialEq)]
pub struct Imported {
    /// The robot (validated like any other).
    pub robot: Robot,
    /// The format that was read: `"WireX .wcrfx"` or `"CASPR model XML"`.
    pub format: String,
    /// The files read, in order (for CASPR: the cables file, then the bodies file if read).
    pub sources: Vec<String>,
    /// What the file contains that is not carried over, one plain sentence per item.
    pub dropped: Vec<String>,
    /// Values that look wrong or were assumed (placeholders, a centre of mass outside the
    /// platform, a robot that is not suspended but imported on request...).
    pub warnings: Vec<String>,
    /// What the options changed (mass or centre of mass given instead of the file's).
    pub notes: Vec<String>,
    /// The reference position of the platform in the file, world frame, m: CASPR's
    /// `q_initial` (its translation; the orientation is not kept). `None` for WireX.
    pub reference_pose: Option<[f64; 3]>,
}

/// Options of [`import_with`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ImportOptions {
    /// The CASPR bodies file. Default: beside the cables file, `X_cables.xml` ->
    /// `X_bodies.xml`. Ignored for WireX.
    pub bodies: Option<String>,
    /// Platform mass in kg, instead of the file's.
    pub mass: Option<f64>,
    /// Centre of mass in the platform frame (m), instead of the file's.
    pub center_of_mass: Option<[f64; 3]>,
    /// Import a robot that is not suspended (with a warning) instead of refusing it.
    pub allow_not_suspended: bool,
}

/// Import a CASPR model (the cables file, `bodies` or the `_bodies.xml` file beside it) or a
/// WireX `.wcrfx` file, refusing a robot that is not suspended. The format is recognised by
/// the root element (`<cables>`: CASPR, `<models>`: WireX).
///
/// Errors name the file, the element or attribute (`chain[3].base@x`,
/// `cable_set[original].cable_ideal[2].attachments.attachment[1].location`, with the line)
/// and what was expected: [`Error::Io`], [`Error::Syntax`] (not well-formed XML),
/// [`Error::Field`], [`Error::NotSuspendedRobot`], and those of [`Robot::new`].
pub fn import(path: &str, bodies: Option<&str>) -> Result<Imported> {
    import_with(
        path,
        &ImportOptions {
            bodies: bodies.map(str::to_string),
            ..ImportOptions::default()
        },
    )
}

/// [`import`] with options: overrides of the mass and centre of mass, and
/// [`ImportOptions::allow_not_suspended`].
pub fn import_with(path: &str, opts: &ImportOptions) -> Result<Imported> {
    if let Some(m) = opts.mass {
        if !(m.is_finite() && m > 0.0) {
            return Err(Error::argument(
                "mass",
                format!("expected a positive mass in kg, found {m}"),
            ));
        }
    }
    if let Some(g) = opts.center_of_mass {
        if g.iter().any(|x| !x.is_finite()) {
            return Err(Error::argument(
                "center_of_mass",
                format!("expected three finite coordinates x,y,z in metres, found {g:?}"),
            ));
        }
    }
    let text = read_text(path)?;
    let origin = Source::File(path.to_string());
    let doc = parse_xml(&text, &origin)?;
    let root = doc.root_element();
    let parsed = match root.tag_name().name() {
        "models" => super::wirex::read(&doc, &origin, path)?,
        "cables" => super::caspr::read(&doc, &origin, path, opts)?,
        "bodies_system" => {
            return Err(Error::Field {
                origin,
                field: "bodies_system".into(),
                expected: "the cables file of a CASPR model (root element <cables>): import `X_cables.xml`, \
                           whose bodies file `X_bodies.xml` is found beside it or given with --bodies"
                    .into(),
                found: "a CASPR bodies file (root element <bodies_system>)".into(),
            })
        }
        other => {
            return Err(Error::Field {
                origin,
                field: other.to_string(),
                expected: "a WireX robot file (root element <models>) or a CASPR cables file (root element <cables>)".into(),
                found: format!("the root element <{other}>"),
            })
        }
    };
    finish(parsed, opts, origin)
}

/// What a format reader found, before the options are applied.
pub(super) struct Parsed {
    pub name: String,
    pub format: &'static str,
    pub sources: Vec<String>,
    pub cables: Vec<Cable>,
    /// The file's mass, or the error to report if no `--mass` is given.
    pub mass: Result<f64>,
    /// The file's centre of mass, or the error to report if no `--center-of-mass` is given.
    pub center_of_mass: Result<[f64; 3]>,
    /// The file's values are known placeholders (WireX's example files).
    pub placeholder: bool,
    pub reference_pose: Option<[f64; 3]>,
    pub dropped: Vec<String>,
    pub warnings: Vec<String>,
}

fn finish(p: Parsed, opts: &ImportOptions, origin: Source) -> Result<Imported> {
    let mut notes = Vec::new();
    let mut warnings = p.warnings;
    let mass = match (opts.mass, &p.mass) {
        (Some(m), Ok(f)) => {
            notes.push(format!(
                "platform mass: {m} kg (--mass) instead of the file's {f} kg"
            ));
            m
        }
        (Some(m), Err(_)) => {
            notes.push(format!(
                "platform mass: {m} kg (--mass); the file's was not read"
            ));
            m
        }
        (None, Ok(f)) => *f,
        (None, Err(e)) => return Err(e.clone()),
    };
    let center_of_mass = match (opts.center_of_mass, &p.center_of_mass) {
        (Some(g), Ok(f)) => {
            notes.push(format!(
                "centre of mass: {} m (--center-of-mass) instead of the file's {} m",
                fmt_point(g),
                fmt_point(*f)
            ));
            g
        }
        (Some(g), Err(_)) => {
            notes.push(format!(
                "centre of mass: {} m (--center-of-mass); the file's was not read",
                fmt_point(g)
            ));
            g
        }
        (None, Ok(f)) => *f,
        (None, Err(e)) => return Err(e.clone()),
    };
    if p.placeholder {
        let mut kept = Vec::new();
        if opts.mass.is_none() {
            kept.push((format!("mass ({mass} kg)"), "--mass"));
        }
        if opts.center_of_mass.is_none() {
            kept.push((
                format!("centre of gravity ({} m)", fmt_point(center_of_mass)),
                "--center-of-mass",
            ));
        }
        if !kept.is_empty() {
            let what: Vec<&str> = kept.iter().map(|k| k.0.as_str()).collect();
            let how: Vec<&str> = kept.iter().map(|k| k.1).collect();
            warnings.push(format!(
                "the platform's {} {} of WireX: every one of its example robot files carries mass 25 kg and \
                 centre of gravity (0, 1, 0.2) m, not measured values; kept as they are: give the real values with {}",
                what.join(" and "),
                if kept.len() == 1 { "is a placeholder" } else { "are placeholders" },
                how.join(" and ")
            ));
        }
    }
    let robot = Robot::new(
        p.name,
        mass,
        center_of_mass,
        DEFAULT_GRAVITY,
        p.cables,
        origin.clone(),
    )?;
    if let Some(w) = com_outside_platform(&robot) {
        warnings.push(w);
    }
    match check_suspended(&robot, p.reference_pose, &origin) {
        Ok(()) => {}
        Err(Error::NotSuspendedRobot { reason, .. }) if opts.allow_not_suspended => warnings.push(format!(
            "not a suspended robot: {reason}; imported anyway (--allow-not-suspended): the analyses reject \
             every pose where a cable would pull the platform down"
        )),
        Err(e) => return Err(e),
    }
    Ok(Imported {
        robot,
        format: p.format.to_string(),
        sources: p.sources,
        dropped: p.dropped,
        warnings,
        notes,
        reference_pose: p.reference_pose,
    })
}

/// The drop, below the highest anchor, beyond which an anchor makes a robot "not
/// suspended", as a fraction of the frame's length (the longer side of the anchors'
/// horizontal bounding box): 1/4, a slope of about 14 degrees.
pub const MAX_ANCHOR_DROP: f64 = 0.25;

/// Check that a robot is a suspended CDPR, as cablerank requires.
///
/// Criterion (docs/decisions.md, "Import"): the anchors must lie on one level, the ceiling
/// of the frame. An anchor more than [`MAX_ANCHOR_DROP`] times the frame's length (the
/// longer side of the anchors' horizontal bounding box) below the highest anchor is on a
/// lower level: the platform works between the levels and the cables to the lower anchors
/// pull it down (a fully-constrained design). The CoGiRo files have a drop of 0.04 m over
/// 14.5 m (ratio 0.003); WireX's IPAnema 2 m over 4 m (0.5) and Segesta 1 m over 0.83 m (1.2).
/// When the file gives a reference pose (CASPR's `q_initial`), every anchor must also be
/// strictly above its attachment point there (platform frame parallel to the world frame).
///
/// Returns [`Error::NotSuspendedRobot`] naming the anchors and their heights.
pub fn check_suspended(
    robot: &Robot,
    reference_pose: Option<[f64; 3]>,
    origin: &Source,
) -> Result<()> {
    let (lo, hi) = robot.anchor_bounds();
    let length = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    let limit = MAX_ANCHOR_DROP * length;
    let low: Vec<usize> = robot
        .cables()
        .iter()
        .enumerate()
        .filter(|(_, c)| hi[2] - c.anchor[2] > limit)
        .map(|(i, _)| i + 1)
        .collect();
    if !low.is_empty() {
        let zs: Vec<f64> = low
            .iter()
            .map(|&i| robot.cables()[i - 1].anchor[2])
            .collect();
        let zmin = zs.iter().cloned().fold(f64::INFINITY, f64::min);
        let zmax = zs.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let (noun, verb) = if low.len() == 1 {
            ("anchor", "is")
        } else {
            ("anchors", "are")
        };
        let at = if zmin == zmax {
            format!("z = {zmin}")
        } else {
            format!("z = {zmin} to {zmax}")
        };
        let reason = format!(
            "{noun} {} {verb} at {at}, {} m below the highest anchor (z = {}), more than {} of the frame's \
             length ({} m, the longer side of the anchors' footprint): the anchors are on two levels, \
             as in a fully-constrained design, and the cables to the lower ones pull the platform down",
            number_list(&low),
            round6(hi[2] - zmax),
            hi[2],
            "a quarter",
            round6(length)
        );
        return Err(Error::NotSuspendedRobot {
            origin: origin.clone(),
            reason,
        });
    }
    if let Some(p) = reference_pose {
        for (i, c) in robot.cables().iter().enumerate() {
            let bz = p[2] + c.attachment[2];
            if !(c.anchor[2] > bz) {
                return Err(Error::NotSuspendedRobot {
                    origin: origin.clone(),
                    reason: format!(
                        "at the file's reference pose {} (q_initial), anchor {} (z = {}) is not above its \
                         attachment point (z = {}): its cable would pull the platform down",
                        fmt_point(p),
                        i + 1,
                        c.anchor[2],
                        bz
                    ),
                });
            }
        }
    }
    Ok(())
}

/// A warning when the centre of mass lies outside the bounding box of the attachment points
/// (enlarged by half its size): a likely placeholder or a unit mistake.
fn com_outside_platform(robot: &Robot) -> Option<String> {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for c in robot.cables() {
        for k in 0..3 {
            lo[k] = lo[k].min(c.attachment[k]);
            hi[k] = hi[k].max(c.attachment[k]);
        }
    }
    let g = robot.center_of_mass();
    let size = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max);
    let margin = 0.5 * size;
    let outside: Vec<&str> = (0..3)
        .filter(|&k| g[k] < lo[k] - margin || g[k] > hi[k] + margin)
        .map(|k| ["x", "y", "z"][k])
        .collect();
    if outside.is_empty() {
        return None;
    }
    Some(format!(
        "the centre of mass {} m lies well outside the platform (the attachment points span x {}..{}, y {}..{}, \
         z {}..{} m in the platform frame; off in {}): check it",
        fmt_point(g),
        lo[0],
        hi[0],
        lo[1],
        hi[1],
        lo[2],
        hi[2],
        outside.join(", ")
    ))
}

fn round6(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

/// `(x, y, z)` with the shortest representation of each coordinate.
pub(super) fn fmt_point(p: [f64; 3]) -> String {
    format!("({}, {}, {})", p[0], p[1], p[2])
}

/// `1-4, 7` for the sorted numbers `[1, 2, 3, 4, 7]`.
pub(super) fn number_list(v: &[usize]) -> String {
    let mut parts = Vec::new();
    let mut i = 0;
    while i < v.len() {
        let mut j = i;
        while j + 1 < v.len() && v[j + 1] == v[j] + 1 {
            j += 1;
        }
        parts.push(match j - i {
            0 => v[i].to_string(),
            1 => format!("{}, {}", v[i], v[j]),
            _ => format!("{}-{}", v[i], v[j]),
        });
        i = j + 1;
    }
    parts.join(", ")
}

// ---- XML helpers shared by the readers ------------------------------------------------

/// Read a file as text.
pub(super) fn read_text(path: &str) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| Error::Io {
        path: path.to_string(),
        reason: e.to_string(),
    })
}

/// Parse XML text. A DOCTYPE is allowed (CASPR files name a DTD that is not needed and is
/// never fetched).
pub(super) fn parse_xml<'i>(text: &'i str, origin: &Source) -> Result<Document<'i>> {
    let opt = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..roxmltree::ParsingOptions::default()
    };
    Document::parse_with_options(text, opt).map_err(|e| Error::Syntax {
        origin: origin.clone(),
        format: "XML".into(),
        reason: e.to_string(),
    })
}

/// Line of a node in its file, from 1.
pub(super) fn line(node: Node) -> u32 {
    node.document().text_pos_at(node.range().start).row
}

/// The element children of `node` named `name`.
pub(super) fn elements<'a, 'i>(
    node: Node<'a, 'i>,
    name: &'a str,
) -> impl Iterator<Item = Node<'a, 'i>> + 'a {
    node.children()
        .filter(move |c| c.is_element() && c.tag_name().name() == name)
}

/// The attributes among `names` that `node` has.
pub(super) fn attributes_present<'a>(node: Node, names: &[&'a str]) -> Vec<&'a str> {
    names
        .iter()
        .copied()
        .filter(|a| node.has_attribute(*a))
        .collect()
}

/// The element children of `node` not named in `read`: what an import does not read.
pub(super) fn unread<'a, 'i>(node: Node<'a, 'i>, read: &[&str]) -> Vec<Node<'a, 'i>> {
    node.children()
        .filter(|c| c.is_element() && !read.contains(&c.tag_name().name()))
        .collect()
}

/// The note of a child `e` of `node` that is not read.
pub(super) fn not_read(node: Node, e: Node) -> String {
    format!(
        "<{}> in <{}> (line {}): not read",
        e.tag_name().name(),
        node.tag_name().name(),
        line(e)
    )
}

/// Note in `dropped` each element child of `node` not named in `read`.
pub(super) fn drop_unread(node: Node, read: &[&str], dropped: &mut Vec<String>) {
    dropped.extend(unread(node, read).into_iter().map(|e| not_read(node, e)));
}

/// The first element child named `name`, required: a field error naming `field` otherwise.
pub(super) fn child<'a, 'i>(
    origin: &Source,
    node: Node<'a, 'i>,
    name: &'a str,
    field: &str,
    expected: &str,
) -> Result<Node<'a, 'i>> {
    elements(node, name).next().ok_or_else(|| Error::Field {
        origin: origin.clone(),
        field: field.to_string(),
        expected: expected.to_string(),
        found: format!(
            "nothing (no <{name}> element in <{}> at line {})",
            node.tag_name().name(),
            line(node)
        ),
    })
}

/// A finite number from text (`f64` syntax; `nan` and `inf` are refused).
fn number(s: &str) -> Option<f64> {
    s.trim().parse::<f64>().ok().filter(|x| x.is_finite())
}

/// A required numeric attribute; the field is `{field}@{name}`.
pub(super) fn attr_number(
    origin: &Source,
    node: Node,
    field: &str,
    name: &str,
    expected: &str,
) -> Result<f64> {
    let f = format!("{field}@{name}");
    match node.attribute(name) {
        None => Err(Error::Field {
            origin: origin.clone(),
            field: f,
            expected: expected.to_string(),
            found: format!(
                "nothing (the attribute is missing on <{}> at line {})",
                node.tag_name().name(),
                line(node)
            ),
        }),
        Some(s) => number(s).ok_or_else(|| Error::Field {
            origin: origin.clone(),
            field: f,
            expected: expected.to_string(),
            found: format!("{s:?} (line {})", line(node)),
        }),
    }
}

/// Three required numeric attributes `x`, `y`, `z` in metres.
pub(super) fn attr_point(origin: &Source, node: Node, field: &str) -> Result<[f64; 3]> {
    let mut p = [0.0; 3];
    for (k, a) in ["x", "y", "z"].iter().enumerate() {
        p[k] = attr_number(origin, node, field, a, "a finite number, in metres")?;
    }
    Ok(p)
}

/// The text of an element as `n` whitespace-separated finite numbers.
pub(super) fn text_numbers(
    origin: &Source,
    node: Node,
    field: &str,
    n: usize,
    expected: &str,
) -> Result<Vec<f64>> {
    let text = node.text().unwrap_or("");
    let v: Option<Vec<f64>> = text.split_whitespace().map(number).collect();
    match v {
        Some(v) if v.len() == n => Ok(v),
        _ => Err(Error::Field {
            origin: origin.clone(),
            field: field.to_string(),
            expected: expected.to_string(),
            found: if text.trim().is_empty() {
                format!("nothing (empty element, line {})", line(node))
            } else {
                format!("{:?} (line {})", text.trim(), line(node))
            },
        }),
    }
}

/// A numeric attribute's summary over several elements, e.g. `0.1 m for all 8` or
/// `0.025 to 0.1 m`, or `None` if no element has it.
pub(super) fn summary(values: &[f64], unit: &str, count: usize) -> Option<String> {
    if values.is_empty() {
        return None;
    }
    let lo = values.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = values.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    Some(if lo == hi {
        if values.len() == count && count > 1 {
            format!("{lo}{unit} for all {count}")
        } else {
            format!("{lo}{unit}")
        }
    } else {
        format!("{lo} to {hi}{unit}")
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn number_lists() {
        assert_eq!(number_list(&[5, 6, 7, 8]), "5-8");
        assert_eq!(number_list(&[1, 3, 5, 7]), "1, 3, 5, 7");
        assert_eq!(number_list(&[1, 2, 4]), "1, 2, 4");
        assert_eq!(number_list(&[2]), "2");
    }

    #[test]
    fn numbers_refuse_nan() {
        assert_eq!(number(" 1.5 "), Some(1.5));
        assert_eq!(number("nan"), None);
        assert_eq!(number("inf"), None);
        assert_eq!(number("1,5"), None);
    }
}
