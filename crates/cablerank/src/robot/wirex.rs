//! Reader of WireX / WireCenter robot files (`.wcrfx`, WireLib's XML). May depend on: the
//! rest of `robot`, `error`, roxmltree.
//!
//! Read: `<models><robot name>`; in `<geometry>`, each `<chain>` in file order is a cable,
//! `<base x y z>` its anchor `A_i` (world frame) and `<platform x y z>` its attachment `B_i`
//! (platform frame); `<robot><platform mass>` (kg) and its `<centerofgravity x y z>`
//! (platform frame; absent: the platform origin, with a warning). Lengths in metres, as in
//! cablerank: nothing is converted.
//!
//! Not carried over (listed in [`super::import::Imported::dropped`] when present): the
//! pulley radius and the orientation matrices `a11..a33` of `<base>` and `<platform>`, the
//! winch type and `<winch>` definitions, `<cable>` properties, the platform's inertia and
//! swing angle, `<controller>`, `<application>`, robots after the first.

use super::import::{
    attr_number, attr_point, child, drop_unread, elements, line, not_read, number_list, summary,
    unread, Parsed,
};
use super::Cable;
use crate::error::{Error, Result, Source};
use roxmltree::{Document, Node};

/// WireX's example robot files all carry this mass and centre of gravity.
const PLACEHOLDER_MASS: f64 = 25.0;
const PLACEHOLDER_COG: [f64; 3] = [0.0, 1.0, 0.2];

const ORIENTATION: [&str; 9] = [
    "a11", "a21", "a31", "a12", "a22", "a32", "a13", "a23", "a33",
];

/// Whether the `a11..a33` attributes of `node` are absent or the identity.
fn identity_orientation(node: Node) -> bool {
    ORIENTATION.iter().enumerate().all(|(k, a)| {
        match node
            .attribute(*a)
            .and_then(|s| s.trim().parse::<f64>().ok())
        {
            None => true,
            Some(v) => v == if k % 4 == 0 { 1.0 } else { 0.0 },
        }
    })
}

fn has_orientation(node: Node) -> bool {
    ORIENTATION.iter().any(|a| node.attribute(*a).is_some())
}

/// Attribute names of an element, for the "not carried over" list.
fn attribute_list(node: Node, skip: &[&str]) -> String {
    node.attributes()
        .map(|a| a.name())
        .filter(|n| !skip.contains(n))
        .collect::<Vec<_>>()
        .join(", ")
}

pub(super) fn read(doc: &Document, origin: &Source, path: &str) -> Result<Parsed> {
    let models = doc.root_element();
    let robots: Vec<Node> = elements(models, "robot").collect();
    let robot = *robots.first().ok_or_else(|| Error::Field {
        origin: origin.clone(),
        field: "robot".into(),
        expected: "a <robot> element in <models>".into(),
        found: format!("nothing (no <robot> in <models> at line {})", line(models)),
    })?;
    let mut dropped = Vec::new();
    let mut warnings = Vec::new();
    if robots.len() > 1 {
        dropped.push(format!(
            "the {} robots after the first in the file (only the first, line {}, is read)",
            robots.len() - 1,
            line(robot)
        ));
    }
    let name = robot
        .attribute("name")
        .filter(|s| !s.trim().is_empty())
        .map(str::to_string)
        .unwrap_or_else(|| {
            std::path::Path::new(path)
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "robot".into())
        });

    let geometry = child(
        origin,
        robot,
        "geometry",
        "robot.geometry",
        "a <geometry> element with one <chain> per cable",
    )?;
    let mut cables = Vec::new();
    let mut radii = Vec::new();
    let mut winch_types: Vec<String> = Vec::new();
    let mut rotated_base = Vec::new();
    let mut rotated_platform = Vec::new();
    let mut orientation_given = false;
    for (k, chain) in elements(geometry, "chain").enumerate() {
        let f = format!("chain[{}]", k + 1);
        let base = child(
            origin,
            chain,
            "base",
            &format!("{f}.base"),
            "a <base x y z> element: the anchor A (world frame, m)",
        )?;
        let platform = child(
            origin,
            chain,
            "platform",
            &format!("{f}.platform"),
            "a <platform x y z> element: the attachment B (platform frame, m)",
        )?;
        let anchor = attr_point(origin, base, &format!("{f}.base"))?;
        let attachment = attr_point(origin, platform, &format!("{f}.platform"))?;
        if base.attribute("radius").is_some() {
            radii.push(attr_number(
                origin,
                base,
                &format!("{f}.base"),
                "radius",
                "the pulley radius, a finite number in metres",
            )?);
        }
        if let Some(w) = chain.attribute("winchtype") {
            if !winch_types.iter().any(|t| t == w) {
                winch_types.push(w.to_string());
            }
        }
        orientation_given |= has_orientation(base) || has_orientation(platform);
        if !identity_orientation(base) {
            rotated_base.push(k + 1);
        }
        if !identity_orientation(platform) {
            rotated_platform.push(k + 1);
        }
        let name = chain.attribute("id").map(|id| format!("chain {id}"));
        cables.push(Cable::new(anchor, attachment, name));
    }
    let n = cables.len();
    if let Some(s) = summary(&radii, " m", n) {
        dropped.push(format!(
            "pulleys: the radius of each chain's <base> ({s}); the anchor A is taken as the point (x, y, z) of \
             <base>, without pulley geometry"
        ));
    }
    if orientation_given {
        let which = if rotated_base.is_empty() && rotated_platform.is_empty() {
            "the identity in this file".to_string()
        } else {
            format!(
                "not the identity for chains {}",
                number_list(&{
                    let mut v: Vec<usize> = rotated_base
                        .iter()
                        .chain(&rotated_platform)
                        .cloned()
                        .collect();
                    v.sort_unstable();
                    v.dedup();
                    v
                })
            )
        };
        dropped.push(format!(
            "orientations of the base and platform frames of each chain (a11..a33 of <base> and <platform>, {which}): \
             only the points are used"
        ));
    }
    if !winch_types.is_empty() {
        dropped.push(format!(
            "winch type of the chains ({})",
            winch_types
                .iter()
                .map(|w| format!("{w:?}"))
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    drop_unread(geometry, &["chain"], &mut dropped);

    // The platform: mass and centre of gravity.
    let (mass, center_of_mass, placeholder) = match elements(robot, "platform").next() {
        None => {
            let missing = |field: &str, expected: &str| Error::Field {
                origin: origin.clone(),
                field: field.into(),
                expected: expected.into(),
                found: format!("nothing (no <platform> in <robot> at line {})", line(robot)),
            };
            (
                Err(missing("robot.platform@mass", "a <platform mass=...> element with the platform mass in kg (or give --mass)")),
                Err(missing(
                    "robot.platform.centerofgravity",
                    "a <platform> element with a <centerofgravity x y z> (or give --center-of-mass)",
                )),
                false,
            )
        }
        Some(p) => {
            let mass = attr_number(
                origin,
                p,
                "robot.platform",
                "mass",
                "the platform mass in kg, a positive number (or give --mass)",
            );
            let com = match elements(p, "centerofgravity").next() {
                Some(g) => attr_point(origin, g, "robot.platform.centerofgravity"),
                None => {
                    warnings.push(format!(
                        "no <centerofgravity> in <platform> (line {}): the centre of mass is taken at the platform origin (0, 0, 0)",
                        line(p)
                    ));
                    Ok([0.0; 3])
                }
            };
            let mut extra = Vec::new();
            if p.has_attribute("swing_angle") {
                extra.push("swing_angle".to_string());
            }
            for e in p
                .children()
                .filter(|c| c.is_element() && c.tag_name().name() != "centerofgravity")
            {
                extra.push(match e.tag_name().name() {
                    "inertiatensor" => "the inertia tensor (<inertiatensor>)".to_string(),
                    other => format!("<{other}>"),
                });
            }
            if !extra.is_empty() {
                dropped.push(format!(
                    "platform {} (line {}): statics needs only the mass and centre of mass",
                    extra.join(" and "),
                    line(p)
                ));
            }
            let placeholder = matches!((&mass, &com), (Ok(m), Ok(g)) if *m == PLACEHOLDER_MASS && *g == PLACEHOLDER_COG);
            (mass, com, placeholder)
        }
    };

    for e in unread(robot, &["geometry", "platform"]) {
        dropped.push(match e.tag_name().name() {
            "controller" => format!("<controller> ({}; line {})", attribute_list(e, &[]), line(e)),
            "application" => format!(
                "<application> ({}; line {}): cablerank proves tensions positive and applies no cable force limits",
                attribute_list(e, &["name", "id", "description"]),
                line(e)
            ),
            _ => not_read(robot, e),
        });
    }
    for e in unread(models, &["robot"]) {
        let what = e
            .attribute("name")
            .map(|n| format!(" {n:?}"))
            .unwrap_or_default();
        dropped.push(match e.tag_name().name() {
            "cable" => format!(
                "cable properties <cable{what}> ({}; line {}): cablerank takes cables as ideal (massless, inextensible) \
                 with no force limits",
                attribute_list(e, &["name"]),
                line(e)
            ),
            "winch" => format!(
                "winch <winch{what}> ({}; line {}): drums and motors are not modelled",
                e.children().filter(|c| c.is_element()).map(|c| c.tag_name().name().to_string()).collect::<Vec<_>>().join(", "),
                line(e)
            ),
            other => format!("<{other}{what}> (line {}): not read", line(e)),
        });
    }
    // Tension limits: `f_min` / `f_max` on a winch's `<cable>` (every chain uses the winch).
    let winch_cables: Vec<Node> = elements(models, "winch")
        .flat_map(|w| elements(w, "cable").collect::<Vec<_>>())
        .collect();
    for (attr, is_min) in [("f_min", true), ("f_max", false)] {
        let Some(node) = winch_cables.iter().find(|c| c.attribute(attr).is_some()) else {
            continue;
        };
        let v = attr_number(
            origin,
            *node,
            "winch.cable",
            attr,
            "a tension limit in N, a finite number",
        )?;
        if !is_min && v <= 0.0 {
            warnings.push(format!(
                "winch <cable {attr}=\"{v}\"> (line {}): not a usable maximum tension, no upper limit applied",
                line(*node)
            ));
            continue;
        }
        for c in cables.iter_mut() {
            if is_min {
                c.tau_min = v;
            } else {
                c.tau_max = v;
            }
        }
        warnings.push(format!(
            "winch <cable {attr}=\"{v}\"> (line {}) read as the {} tension of every cable, N",
            line(*node),
            if is_min { "minimum" } else { "maximum" }
        ));
    }
    Ok(Parsed {
        name,
        format: "WireX .wcrfx",
        sources: vec![path.to_string()],
        cables,
        mass,
        center_of_mass,
        placeholder,
        reference_pose: None,
        dropped,
        warnings,
    })
}
