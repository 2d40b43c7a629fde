//! `cablerank import`: convert a robot described for CASPR or WireX into cablerank's TOML
//! robot file. The reading, the checks and the list of what is not carried over are the
//! core's ([`cablerank::robot::import_with`]); this file parses the options, lays out the
//! TOML header comment and prints the notes to stderr.

use cablerank::robot::{import_with, to_toml_string, ImportOptions, Imported};
use cablerank::{Error, Robot};
use clap::Args;

const LONG_ABOUT: &str =
    "Import a robot described for another tool and write cablerank's TOML robot file.\n\n\
Formats (recognised by the root element; both in metres and kilograms, like cablerank: nothing \
is converted):\n\
  - WireX / WireCenter `.wcrfx`: each <chain> is a cable, <base x y z> its anchor A (world frame) \
and <platform x y z> its attachment B (platform frame); the platform's `mass` and \
<centerofgravity>.\n\
  - CASPR model XML: the cables file `X_cables.xml` (the default cable set; link 0 = anchor, \
link 1 = attachment) and the bodies file `X_bodies.xml` beside it, or --bodies, for `mass`, \
`com_location` and the reference pose `q_initial`.\n\n\
What the file holds beyond that (pulleys, winches, cable properties and force limits, inertia, \
frame orientations) is not carried over: the list is printed to stderr and written in the \
header comment of the TOML. So are warnings, e.g. for WireX's placeholder mass 25 kg and centre \
of gravity (0, 1, 0.2): check them, and give the real values with --mass and --center-of-mass.\n\n\
cablerank analyses suspended robots only: a robot whose anchors are on two levels (an anchor \
more than a quarter of the frame's length below the highest one; a fully-constrained design \
such as WireX's IPAnema or Segesta) is refused, unless --allow-not-suspended.\n\n\
The TOML goes to stdout, or to the file given with -o. `cablerank ccs` and `cablerank rank` \
also read .wcrfx and CASPR .xml files directly (with the files' own mass and centre of mass).";

const AFTER_LONG_HELP: &str = "EXAMPLES:\n    \
cablerank import CoGiRo.wcrfx --mass 1 --center-of-mass 0,0,0 -o cogiro.toml\n    \
cablerank ccs cogiro.toml --pose 0,1,2 --valid-only\n    \
cablerank import caspr/CoGiRo_cables.xml -o cogiro-caspr.toml\n    \
cablerank import model_cables.xml --bodies other_bodies.xml\n    \
cablerank import IPAnema.wcrfx --allow-not-suspended -o ipanema.toml";

/// Options of `cablerank import`.
#[derive(Debug, Args)]
#[command(
    about = "Import a CASPR or WireX robot file and write cablerank's TOML robot file",
    long_about = LONG_ABOUT,
    after_help = "Example: cablerank import CoGiRo.wcrfx --center-of-mass 0,0,0 -o cogiro.toml",
    after_long_help = AFTER_LONG_HELP
)]
pub struct ImportArgs {
    /// The robot file: WireX .wcrfx, or a CASPR cables file X_cables.xml
    #[arg(
        value_name = "FILE",
        long_help = "The robot file to import: a WireX/WireCenter robot file (.wcrfx, root element \
<models>) or the cables file of a CASPR model (X_cables.xml, root element <cables>)."
    )]
    pub file: String,

    /// CASPR bodies file (default: X_bodies.xml beside X_cables.xml)
    #[arg(
        long,
        value_name = "FILE",
        long_help = "The CASPR bodies file, for the platform mass, centre of mass and reference pose. \
Default: beside the cables file, `X_cables.xml` -> `X_bodies.xml`. Not needed when both --mass and \
--center-of-mass are given (unless a cable is attached relative to the centre of mass). Ignored for WireX."
    )]
    pub bodies: Option<String>,

    /// Write the TOML to this file instead of stdout
    #[arg(
        short = 'o',
        long = "output",
        value_name = "ROBOT.toml",
        long_help = "Write the TOML robot file here (replacing it) instead of printing it on stdout. \
It may not be the file being imported."
    )]
    pub output: Option<String>,

    /// Platform mass in kg, instead of the file's
    #[arg(
        long,
        value_name = "M",
        allow_hyphen_values = true,
        value_parser = crate::values::positive("a positive mass in kg"),
        long_help = "The platform mass in kg (a positive number), instead of the file's. The mass scales \
every tension but changes no CC's validity."
    )]
    pub mass: Option<f64>,

    /// Centre of mass x,y,z in the platform frame (m), instead of the file's
    #[arg(
        long = "center-of-mass",
        value_name = "X,Y,Z",
        allow_hyphen_values = true,
        value_parser = crate::values::xyz,
        long_help = "The centre of mass G in the platform frame: three comma-separated numbers x,y,z in \
metres, instead of the file's. E.g. `--center-of-mass 0,0,0` puts G at the platform reference point C."
    )]
    pub center_of_mass: Option<[f64; 3]>,

    /// Import a robot that is not suspended instead of refusing it
    #[arg(
        long,
        long_help = "Import a robot that is not suspended (anchors on two levels) instead of refusing \
it, with a warning. `cablerank ccs` and `rank` then reject every pose where a cable would pull the \
platform down, as for any robot."
    )]
    pub allow_not_suspended: bool,
}

/// Lines of at most `width` characters (words are never split), each prefixed.
fn wrap(text: &str, first: &str, rest: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut cur = first.to_string();
    let mut empty = true;
    for w in text.split_whitespace() {
        if !empty && cur.len() + 1 + w.len() > width {
            lines.push(cur);
            cur = rest.to_string();
            empty = true;
        }
        if !empty {
            cur.push(' ');
        }
        cur.push_str(w);
        empty = false;
    }
    lines.push(cur);
    lines
}

/// The header comment of the TOML file: source, notes, warnings, what was not carried over.
pub fn header(imp: &Imported) -> String {
    let mut out = Vec::new();
    out.extend(wrap(
        &format!(
            "Imported by `cablerank import` (cablerank {}) from {} ({}).",
            env!("CARGO_PKG_VERSION"),
            imp.sources.join(" and "),
            imp.format
        ),
        "# ",
        "#   ",
        100,
    ));
    out.push("# Lengths in metres and mass in kg, as in the source: nothing was converted. Gravity: 9.81 m/s^2.".into());
    if let Some(p) = imp.reference_pose {
        out.extend(wrap(
            &format!("Reference pose of the file (CASPR q_initial, position of C, world frame): --pose {},{},{}", p[0], p[1], p[2]),
            "# ",
            "#   ",
            100,
        ));
    }
    for (title, items) in [
        ("Options:", &imp.notes),
        ("Warnings:", &imp.warnings),
        ("Not carried over:", &imp.dropped),
    ] {
        if items.is_empty() {
            continue;
        }
        out.push(format!("# {title}"));
        for it in items.iter() {
            out.extend(wrap(it, "#   - ", "#     ", 100));
        }
    }
    let mut s = out.join("\n");
    s.push_str("\n\n");
    s
}

/// Run `cablerank import`: the TOML text for stdout (empty with `-o`), notes on stderr.
pub fn run(a: &ImportArgs) -> Result<String, String> {
    let opts = ImportOptions {
        bodies: a.bodies.clone(),
        mass: a.mass,
        center_of_mass: a.center_of_mass,
        allow_not_suspended: a.allow_not_suspended,
    };
    if let Some(out) = &a.output {
        // Never overwrite what is being imported.
        let same = |other: &str| match (std::fs::canonicalize(out), std::fs::canonicalize(other)) {
            (Ok(x), Ok(y)) => x == y,
            _ => false,
        };
        let inputs = [
            Some(a.file.clone()),
            a.bodies.clone(),
            cablerank::robot::bodies_beside(&a.file),
        ];
        if inputs.iter().flatten().any(|s| same(s)) {
            return Err(Error::argument(
                "-o",
                format!("{out} is a file being imported; choose another output file"),
            )
            .to_string());
        }
    }
    if let Some(out) = &a.output {
        crate::check_output("-o", out)?;
    }
    let imp = import_with(&a.file, &opts).map_err(crate::cli_message)?;
    let r = &imp.robot;
    let text = format!("{}{}", header(&imp), to_toml_string(r));
    // Written before anything is said about the import: a failure to write is the only
    // message, never after an "imported" line.
    if let Some(out) = &a.output {
        std::fs::write(out, &text).map_err(|e| format!("{out}: cannot write the file: {e}"))?;
    }
    let g = r.center_of_mass();
    eprintln!(
        "cablerank: imported {} ({}): robot {:?}, {} cables, mass {} kg, centre of mass ({}, {}, {}) m{}",
        imp.sources.join(" and "),
        imp.format,
        r.name(),
        r.num_cables(),
        r.mass(),
        g[0],
        g[1],
        g[2],
        imp.reference_pose.map(|p| format!(", reference pose ({}, {}, {})", p[0], p[1], p[2])).unwrap_or_default()
    );
    for n in &imp.notes {
        eprintln!("cablerank: note: {n}");
    }
    for w in &imp.warnings {
        eprintln!("cablerank: warning: {w}");
    }
    if !imp.dropped.is_empty() {
        eprintln!("cablerank: not carried over:");
        for d in &imp.dropped {
            eprintln!("  - {d}");
        }
    }
    match &a.output {
        None => Ok(text),
        Some(out) => {
            eprintln!("cablerank: wrote {out}");
            Ok(String::new())
        }
    }
}

/// Load the robot of an analysis command: [`Robot::load`], except that for an imported file
/// (.wcrfx, .xml) the import's warnings (placeholder values...) are printed to stderr.
pub fn load_robot(path: &str) -> Result<Robot, cablerank::Error> {
    let ext = std::path::Path::new(path)
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    if !matches!(ext.as_deref(), Some("wcrfx") | Some("xml")) {
        return Robot::load(path);
    }
    let imp = cablerank::robot::import(path, None)?;
    for w in &imp.warnings {
        eprintln!("cablerank: warning: {path}: {w}");
    }
    Ok(imp.robot)
}
