//! Reader of CASPR model XML: the cables file (`X_cables.xml`) and the bodies file
//! (`X_bodies.xml`). May depend on: the rest of `robot`, `error`, roxmltree.
//!
//! Read from the cables file: `<cables default_cable_set="id">`, the `<cable_set id="id">`
//! it names (or the only set), and in it every cable element (`<cable_ideal>`, or another
//! `<cable_*>` model, taken as ideal) in file order. A cable must have exactly two point
//! attachments: `<link>0</link>` (the base: its `<location>` is the anchor `A_i` in the
//! world frame) and `<link>1</link>` (the platform: `B_i` in the link frame).
//! `attachment_reference="joint"` means `B_i` is relative to the link's joint point, which
//! cablerank takes as the platform reference point `C`; `"com"` means relative to the
//! centre of mass, and `com_location` is added (CASPR's own rule, `r_PA = r_PG + r_GA`).
//!
//! Read from the bodies file: the single `<link_rigid>`: `<physical><mass>` (kg) and
//! `<com_location>` (link frame, m); `<joint q_initial>`, whose translation (plus the
//! `<parent><location>`, normally 0) is the reference pose. A model of several links cannot
//! be imported (cablerank analyses one rigid platform). Lengths in metres, nothing is
//! converted.
//!
//! The bodies file is `--bodies FILE`, or beside the cables file (`X_cables.xml` ->
//! `X_bodies.xml`). Without it the import fails naming the missing file, unless both the
//! mass and the centre of mass are given as options (and no cable is attached relative to
//! the centre of mass): then it is not needed, and there is no reference pose.

use super::import::{
    attributes_present, child, drop_unread, elements, fmt_point, line, not_read, parse_xml,
    read_text, summary, text_numbers, unread, ImportOptions, Parsed,
};
use super::Cable;
use crate::error::{Error, Result, Source};
use roxmltree::{Document, Node};
use std::path::Path;

/// The default bodies file of a cables file: `X_cables.xml` -> `X_bodies.xml`.
pub fn bodies_beside(cables_path: &str) -> Option<String> {
    cables_path
        .strip_suffix("_cables.xml")
        .map(|stem| format!("{stem}_bodies.xml"))
}

/// What the bodies file gives.
struct Bodies {
    name: String,
    mass: Result<f64>,
    center_of_mass: Result<[f64; 3]>,
    reference_pose: Option<[f64; 3]>,
    dropped: Vec<String>,
    notes: Vec<String>,
}

/// A cable as read, before the bodies are known.
struct RawCable {
    name: Option<String>,
    anchor: [f64; 3],
    attachment: [f64; 3],
    relative_to_com: bool,
    /// `force_min`, `force_max` of the cable's `<properties>`, N (tension limits).
    limits: (Option<f64>, Option<f64>),
}

pub(super) fn read(
    doc: &Document,
    origin: &Source,
    path: &str,
    opts: &ImportOptions,
) -> Result<Parsed> {
    let root = doc.root_element();
    let mut dropped = Vec::new();
    let mut warnings = Vec::new();

    // The cable set.
    let sets: Vec<Node> = elements(root, "cable_set").collect();
    let ids: Vec<&str> = sets
        .iter()
        .map(|s| s.attribute("id").unwrap_or(""))
        .collect();
    let set = match root.attribute("default_cable_set") {
        Some(id) => *sets
            .iter()
            .find(|s| s.attribute("id") == Some(id))
            .ok_or_else(|| {
                Error::field(
                    origin,
                    "cables@default_cable_set",
                    format!(
                        "the id of one of the <cable_set> elements ({})",
                        ids.iter()
                            .map(|i| format!("{i:?}"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                    format!("{id:?} (line {})", line(root)),
                )
            })?,
        None if sets.len() == 1 => sets[0],
        None => {
            return Err(Error::field(
                origin,
                "cables@default_cable_set",
                "the id of the cable set to read (the file has several <cable_set>)",
                format!(
                    "nothing (the attribute is missing on <cables> at line {})",
                    line(root)
                ),
            ))
        }
    };
    let set_id = set.attribute("id").unwrap_or("").to_string();
    let others: Vec<String> = ids
        .iter()
        .filter(|i| **i != set_id)
        .map(|i| format!("{i:?}"))
        .collect();
    if !others.is_empty() {
        dropped.push(format!(
            "cable sets other than the default {set_id:?}: {}",
            others.join(", ")
        ));
    }

    // The cables.
    let mut raw = Vec::new();
    let mut force_min = Vec::new();
    let mut force_max = Vec::new();
    let mut other_properties: Vec<String> = Vec::new();
    let mut non_ideal: Vec<String> = Vec::new();
    for (k, c) in set.children().filter(|c| c.is_element()).enumerate() {
        let tag = c.tag_name().name();
        let f = format!("cable_set[{set_id}].{tag}[{}]", k + 1);
        if !tag.starts_with("cable") {
            return Err(Error::field(
                origin,
                f,
                "a cable element such as <cable_ideal>",
                format!("<{tag}> (line {})", line(c)),
            ));
        }
        if tag != "cable_ideal" {
            non_ideal.push(format!("cable {} is <{tag}>", k + 1));
        }
        let relative_to_com =
            match c.attribute("attachment_reference") {
                Some("joint") => false,
                Some("com") => true,
                Some(other) => {
                    return Err(Error::field(
                        origin,
                        format!("{f}@attachment_reference"),
                        "\"joint\" or \"com\"",
                        format!("{other:?} (line {})", line(c)),
                    ))
                }
                None => return Err(Error::field(
                    origin,
                    format!("{f}@attachment_reference"),
                    "\"joint\" or \"com\" (what the platform attachment locations are relative to)",
                    format!(
                        "nothing (the attribute is missing on <{tag}> at line {})",
                        line(c)
                    ),
                )),
            };
        let mut limits = (None, None);
        if let Some(props) = elements(c, "properties").next() {
            for p in props.children().filter(|p| p.is_element()) {
                let v = p.text().and_then(|t| t.trim().parse::<f64>().ok());
                match (p.tag_name().name(), v) {
                    ("force_min", Some(v)) => {
                        force_min.push(v);
                        limits.0 = Some(v);
                    }
                    ("force_max", Some(v)) => {
                        force_max.push(v);
                        limits.1 = Some(v);
                    }
                    (name, _) => {
                        if !other_properties.iter().any(|n| n == name) {
                            other_properties.push(name.to_string());
                        }
                    }
                }
            }
        }
        let atts = child(
            origin,
            c,
            "attachments",
            &format!("{f}.attachments"),
            "an <attachments> element with two <attachment>: link 0 (base) and link 1 (platform)",
        )?;
        let list: Vec<Node> = atts.children().filter(|a| a.is_element()).collect();
        if list.len() != 2 || list.iter().any(|a| a.tag_name().name() != "attachment") {
            return Err(Error::field(
                origin,
                format!("{f}.attachments"),
                "exactly two <attachment> elements, on link 0 (the base) and link 1 (the platform): cablerank models \
                 a straight cable from an anchor to one rigid platform",
                format!(
                    "{} ({}; line {})",
                    list.len(),
                    list.iter().map(|a| format!("<{}>", a.tag_name().name())).collect::<Vec<_>>().join(", "),
                    line(atts)
                ),
            ));
        }
        let mut anchor = None;
        let mut attachment = None;
        for (j, a) in list.iter().enumerate() {
            let fa = format!("{f}.attachments.attachment[{}]", j + 1);
            let link_node = child(
                origin,
                *a,
                "link",
                &format!("{fa}.link"),
                "the link number: 0 (the base) or 1 (the platform)",
            )?;
            let link_text = link_node.text().unwrap_or("").trim();
            let loc_node = child(
                origin,
                *a,
                "location",
                &format!("{fa}.location"),
                "the location \"x y z\" in metres",
            )?;
            let loc = text_numbers(
                origin,
                loc_node,
                &format!("{fa}.location"),
                3,
                "three numbers \"x y z\", in metres",
            )?;
            let loc = [loc[0], loc[1], loc[2]];
            match link_text {
                "0" if anchor.is_none() => anchor = Some(loc),
                "1" if attachment.is_none() => attachment = Some(loc),
                other => {
                    return Err(Error::field(
                        origin,
                        format!("{fa}.link"),
                        "0 (the base) for one attachment and 1 (the platform) for the other",
                        format!("{other:?} (line {})", line(link_node)),
                    ))
                }
            }
        }
        let (Some(anchor), Some(attachment)) = (anchor, attachment) else {
            unreachable!("two attachments, links 0 and 1")
        };
        raw.push(RawCable {
            name: c.attribute("name").map(str::to_string),
            anchor,
            attachment,
            relative_to_com,
            limits,
        });
    }
    let n = raw.len();
    let mut limits = Vec::new();
    if let Some(s) = summary(&force_min, " N", n) {
        limits.push(format!("force_min ({s})"));
    }
    if let Some(s) = summary(&force_max, " N", n) {
        limits.push(format!("force_max ({s})"));
    }
    if !limits.is_empty() {
        warnings.push(format!(
            "cable force limits {} read as the tension limits of the cables",
            limits.join(" and ")
        ));
    }
    if !other_properties.is_empty() {
        dropped.push(format!(
            "other cable <properties>: {}",
            other_properties.join(", ")
        ));
    }
    if !non_ideal.is_empty() {
        dropped.push(format!(
            "cable models ({}): taken as ideal cables (massless, inextensible); their stiffness and other parameters are not kept",
            non_ideal.join(", ")
        ));
    }

    // The bodies file.
    let any_com = raw.iter().any(|c| c.relative_to_com);
    let bodies_path = opts.bodies.clone().or_else(|| bodies_beside(path));
    let overridden = opts.mass.is_some() && opts.center_of_mass.is_some();
    let mut sources = vec![path.to_string()];
    let bodies = match &bodies_path {
        Some(b) if opts.bodies.is_some() || Path::new(b).exists() || !overridden || any_com => {
            let text = read_text(b).map_err(|e| match e {
                Error::Io { path: p, reason } if opts.bodies.is_none() => Error::Io {
                    path: p,
                    reason: format!(
                        "{reason}: this is the CASPR bodies file expected beside {path} (it gives the platform mass and \
                         centre of mass); name it with `cablerank import {path} --bodies FILE`{}",
                        if any_com { "" } else { " (or give both --mass and --center-of-mass)" }
                    ),
                },
                other => other,
            })?;
            sources.push(b.clone());
            Some(read_bodies(&text, &Source::File(b.clone()))?)
        }
        Some(_) => None,
        None if overridden && !any_com => None,
        None => {
            return Err(Error::argument(
                "bodies",
                format!(
                    "cannot find the CASPR bodies file of {path} (its name does not end in `_cables.xml`, so the \
                     bodies file `X_bodies.xml` cannot be guessed): name it with `cablerank import {path} --bodies FILE`{}",
                    if any_com { "" } else { " (or give both --mass and --center-of-mass)" }
                ),
            ))
        }
    };
    let (name, mass, center_of_mass, reference_pose) = match bodies {
        Some(b) => {
            dropped.extend(b.dropped);
            warnings.extend(b.notes);
            (b.name, b.mass, b.center_of_mass, b.reference_pose)
        }
        None => {
            warnings.push(format!(
                "no CASPR bodies file read{}: the mass and centre of mass are the options', and there is no reference pose",
                bodies_path.map(|b| format!(" ({b} does not exist)")).unwrap_or_default()
            ));
            let stem = Path::new(path)
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            let name = stem.strip_suffix("_cables").unwrap_or(&stem).to_string();
            let unread = || Error::field(origin, "bodies", "a CASPR bodies file", "nothing");
            (
                if name.is_empty() {
                    "robot".into()
                } else {
                    name
                },
                Err(unread()),
                Err(unread()),
                None,
            )
        }
    };
    // Attachments given relative to the centre of mass: B = com_location + location
    // (CASPR: r_PA = r_PG + r_GA), with the file's centre of mass, never an option's.
    let mut cables = Vec::with_capacity(n);
    for c in raw {
        let mut b = c.attachment;
        if c.relative_to_com {
            let g = center_of_mass.as_ref().map_err(Clone::clone)?;
            for k in 0..3 {
                b[k] += g[k];
            }
        }
        let mut cable = Cable::new(c.anchor, b, c.name);
        cable.tau_min = c.limits.0.unwrap_or(0.0);
        cable.tau_max = c.limits.1.unwrap_or(f64::INFINITY);
        cables.push(cable);
    }
    if any_com {
        warnings.push(
            "some platform attachments are given relative to the centre of mass (attachment_reference=\"com\"): \
             com_location was added to them, so that they are relative to the joint point, the platform reference point"
                .into(),
        );
    }
    Ok(Parsed {
        name,
        format: "CASPR model XML",
        sources,
        cables,
        mass,
        center_of_mass,
        placeholder: false,
        reference_pose,
        dropped,
        warnings,
    })
}

fn read_bodies(text: &str, origin: &Source) -> Result<Bodies> {
    let doc = parse_xml(text, origin)?;
    let root = doc.root_element();
    if root.tag_name().name() != "bodies_system" {
        return Err(Error::field(
            origin,
            root.tag_name().name(),
            "a CASPR bodies file (root element <bodies_system>)",
            format!("the root element <{}>", root.tag_name().name()),
        ));
    }
    let mut dropped = Vec::new();
    let mut notes = Vec::new();
    let links = child(
        origin,
        root,
        "links",
        "links",
        "a <links> element with one <link_rigid>",
    )?;
    let display = attributes_present(links, &["display_range", "view_angle"]);
    if !display.is_empty() {
        dropped.push(format!(
            "display settings of <links> ({})",
            display.join(", ")
        ));
    }
    let list: Vec<Node> = links.children().filter(|c| c.is_element()).collect();
    if list.len() != 1 || list[0].tag_name().name() != "link_rigid" {
        return Err(Error::field(
            origin,
            "links",
            "exactly one <link_rigid>, the platform: cablerank analyses single-link CDPRs",
            format!(
                "{} elements ({}; line {})",
                list.len(),
                list.iter()
                    .map(|l| format!("<{}>", l.tag_name().name()))
                    .collect::<Vec<_>>()
                    .join(", "),
                line(links)
            ),
        ));
    }
    let link = list[0];
    let f = "link_rigid[1]";
    let name = link
        .attribute("name")
        .filter(|s| !s.trim().is_empty())
        .unwrap_or("robot")
        .to_string();

    // Mass and centre of mass (kept as results: options may replace them).
    let physical = child(
        origin,
        link,
        "physical",
        &format!("{f}.physical"),
        "a <physical> element with <mass> and <com_location>",
    );
    // The numbers of the child `name` of <physical> (required), and its line.
    let physical_numbers = |name: &'static str, count: usize, missing: &str, expected: &str| {
        let field = format!("{f}.physical.{name}");
        let e = child(origin, physical.clone()?, name, &field, missing)?;
        Ok::<_, Error>((text_numbers(origin, e, &field, count, expected)?, line(e)))
    };
    let mass_expected = "the platform mass in kg, a positive number";
    let mass = physical_numbers(
        "mass",
        1,
        "the platform mass in kg (or give --mass)",
        mass_expected,
    )
    .and_then(|(v, at)| match v[0] {
        m if m > 0.0 => Ok(m),
        m => Err(Error::field(
            origin,
            format!("{f}.physical.mass"),
            mass_expected,
            format!("{m} (line {at})"),
        )),
    });
    let center_of_mass = physical_numbers(
        "com_location",
        3,
        "the centre of mass \"x y z\" in the link frame, m (or give --center-of-mass)",
        "three numbers \"x y z\", in metres",
    )
    .map(|(v, _)| [v[0], v[1], v[2]]);
    if let Ok(p) = &physical {
        for e in unread(*p, &["mass", "com_location"]) {
            dropped.push(match e.tag_name().name() {
                "inertia" => format!("platform inertia (<inertia>, line {}): statics needs only the mass and centre of mass", line(e)),
                "end_location" => format!(
                    "end-effector point <end_location> ({}, line {})",
                    e.text().map(|t| t.trim().to_string()).unwrap_or_default(),
                    line(e)
                ),
                _ => not_read(*p, e),
            });
        }
    }

    // Parent: the base, at some location (normally the origin).
    let mut offset = [0.0; 3];
    if let Some(parent) = elements(link, "parent").next() {
        if let Some(num) = elements(parent, "num").next() {
            let t = num.text().unwrap_or("").trim();
            if t != "0" {
                return Err(Error::field(
                    origin,
                    format!("{f}.parent.num"),
                    "0: the platform hangs from the base",
                    format!("{t:?} (line {})", line(num)),
                ));
            }
        }
        if let Some(loc) = elements(parent, "location").next() {
            let v = text_numbers(
                origin,
                loc,
                &format!("{f}.parent.location"),
                3,
                "three numbers \"x y z\", in metres",
            )?;
            offset = [v[0], v[1], v[2]];
            if offset != [0.0; 3] {
                notes.push(format!(
                    "the platform's joint is at {} in the base frame (<parent><location>): the reference pose includes it",
                    fmt_point(offset)
                ));
            }
        }
    }

    // Joint: the reference pose (translation of q_initial), limits dropped.
    let mut reference_pose = None;
    if let Some(joint) = elements(link, "joint").next() {
        let ty = joint.attribute("type").unwrap_or("");
        let spatial = ty.starts_with("SPATIAL") || ty.starts_with("TRANSLATIONAL");
        if !spatial {
            notes.push(format!(
                "the platform joint is {ty:?} in the file; cablerank analyses the platform as a free rigid body (6 DoF)"
            ));
        }
        if let Some(q) = joint.attribute("q_initial") {
            let v: Option<Vec<f64>> = q
                .split_whitespace()
                .map(|s| s.parse::<f64>().ok().filter(|x| x.is_finite()))
                .collect();
            match v {
                Some(v) if spatial && v.len() >= 3 => {
                    reference_pose = Some([offset[0] + v[0], offset[1] + v[1], offset[2] + v[2]]);
                    let rot = &v[3..];
                    let identity = rot.iter().all(|x| *x == 0.0)
                        || (ty == "SPATIAL_QUATERNION" && rot == [1.0, 0.0, 0.0, 0.0]);
                    if !identity {
                        dropped.push(format!(
                            "the orientation part of q_initial ({}) of the {ty} joint: the reference pose keeps the position only",
                            rot.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(" ")
                        ));
                    }
                }
                Some(_) if !spatial => {}
                _ => return Err(Error::field(
                    origin,
                    format!("{f}.joint@q_initial"),
                    "whitespace-separated finite numbers, the first three the position in metres",
                    format!("{q:?} (line {})", line(joint)),
                )),
            }
        }
        let lim = attributes_present(
            joint,
            &["q_min", "q_max", "q_dot_initial", "q_ddot_initial"],
        );
        if !lim.is_empty() {
            dropped.push(format!(
                "joint limits and initial rates of <joint> ({}, line {})",
                lim.join(", "),
                line(joint)
            ));
        }
    }
    drop_unread(link, &["joint", "physical", "parent"], &mut dropped);
    drop_unread(root, &["links"], &mut dropped);
    Ok(Bodies {
        name,
        mass,
        center_of_mass,
        reference_pose,
        dropped,
        notes,
    })
}
