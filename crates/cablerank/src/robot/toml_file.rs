//! The robot file (TOML). The schema is fixed (issue 2):
//!
//! ```toml
//! name = "merlet2015-8cable"
//! gravity = 9.81                         # optional, m/s^2
//! [platform]
//! mass = 1.0                             # kg
//! center_of_mass = [0.0, 0.0, 0.0]       # optional, platform frame, m
//! [[cable]]
//! anchor = [-7.175120, -5.243980, 5.462460]   # A_i, world frame, m
//! attachment = [0.503210, -0.492830, 0.0]     # B_i, platform frame, m
//! name = "c1"                                 # optional
//! tension = [0.5, 800.0]                      # optional limits [min, max] in N (SPEC 1)
//! ```
//!
//! Tension limits (SPEC section 1; default `0` and no maximum): a top-level table
//! `[tension]` with `min` and `max` (either may be omitted) applies to every cable, and
//! `tension = [min, max]` (or `[min]`, or `[min, inf]`: no maximum) on a `[[cable]]`
//! overrides it for that cable.
//!
//! Unknown keys are errors (a misspelt `centre_of_mass` or `gravty` would otherwise fall
//! back to a default and change the answer): the error names the key, its table and the
//! nearest known key. The known keys of each table are listed once, in [`KEYS`]. Every
//! error names the file, the field (`cable[3].anchor[1]`, numbered from 1 like the cables)
//! and what was expected.

use super::{check_tension_limits, Cable, Robot, DEFAULT_GRAVITY};
use crate::error::{Error, Result, Source};
use toml::Value;

/// The known keys of each table of the robot file: `""` is the top level, `platform` the
/// `[platform]` table, `cable` each `[[cable]]` table. Adding a key to the schema is one
/// entry here (and its reading below).
pub(crate) const KEYS: &[(&str, &[&str])] = &[
    ("", &["name", "gravity", "platform", "cable", "tension"]),
    ("platform", &["mass", "center_of_mass"]),
    ("cable", &["anchor", "attachment", "name", "tension"]),
    ("tension", &["min", "max"]),
];

fn known_keys(table: &str) -> &'static [&'static str] {
    KEYS.iter()
        .find(|(t, _)| *t == table)
        .map(|(_, k)| *k)
        .unwrap_or(&[])
}

/// Refuse a key of `t` (the table `table` of [`KEYS`], shown as `shown` in errors: `the
/// top level`, `[platform]`, `[[cable]] 3`) that the schema does not know.
fn check_keys(
    origin: &Source,
    table: &str,
    field: &str,
    shown: &str,
    t: &toml::Table,
) -> Result<()> {
    let known = known_keys(table);
    match t.keys().find(|k| !known.contains(&k.as_str())) {
        None => Ok(()),
        Some(k) => Err(super::unknown_key(origin, field, shown, k, known)),
    }
}

fn type_name(v: &Value) -> String {
    match v {
        Value::String(s) => format!("the string {s:?}"),
        Value::Integer(i) => format!("the integer {i}"),
        Value::Float(f) => format!("the number {f}"),
        Value::Boolean(b) => format!("the boolean {b}"),
        Value::Datetime(d) => format!("the date {d}"),
        Value::Array(a) => format!("an array of {} elements", a.len()),
        Value::Table(_) => "a table".to_string(),
    }
}

fn number(origin: &Source, field: &str, v: &Value) -> Result<f64> {
    let x = match v {
        Value::Float(f) => *f,
        Value::Integer(i) => *i as f64,
        other => return Err(wrong(origin, field, "a number", other)),
    };
    if !x.is_finite() {
        return Err(Error::field(
            origin,
            field,
            "a finite number",
            format!("{x}"),
        ));
    }
    Ok(x)
}

fn vec3(origin: &Source, field: &str, v: &Value) -> Result<[f64; 3]> {
    match v {
        Value::Array(a) if a.len() == 3 => {
            let mut out = [0.0; 3];
            for (k, x) in a.iter().enumerate() {
                out[k] = number(origin, &format!("{field}[{k}]"), x)?;
            }
            Ok(out)
        }
        other => Err(wrong(
            origin,
            field,
            "an array of 3 numbers [x, y, z] in metres",
            other,
        )),
    }
}

/// A string (the robot's or a cable's name).
fn string(origin: &Source, field: &str, v: &Value) -> Result<String> {
    match v {
        Value::String(s) => Ok(s.clone()),
        other => Err(wrong(origin, field, "a string", other)),
    }
}

/// The error of a value of the wrong type.
fn wrong(origin: &Source, field: impl Into<String>, expected: &str, v: &Value) -> Error {
    Error::field(origin, field, expected, type_name(v))
}

fn missing(origin: &Source, field: &str, expected: &str) -> Error {
    Error::field(origin, field, expected, "nothing (the field is missing)")
}

/// The entry `key` of `t`, which must be there (`field` and `expected` name it in the
/// error).
fn required<'a>(
    origin: &Source,
    t: &'a toml::Table,
    key: &str,
    field: &str,
    expected: &str,
) -> Result<&'a Value> {
    t.get(key).ok_or_else(|| missing(origin, field, expected))
}

/// A tension limit in N: a number, `inf` allowed (no maximum) where `allow_inf`.
fn limit(origin: &Source, field: &str, v: &Value, allow_inf: bool) -> Result<f64> {
    match v {
        Value::Float(f) if allow_inf && *f == f64::INFINITY => Ok(*f),
        _ => number(origin, field, v),
    }
}

/// The top-level `[tension]` table: `(min, max)`, defaults `0` and `+inf`.
fn tension_table(origin: &Source, table: &toml::Table) -> Result<(f64, f64)> {
    let t = match table.get("tension") {
        None => return Ok((0.0, f64::INFINITY)),
        Some(Value::Table(t)) => t,
        Some(other) => {
            return Err(wrong(
                origin,
                "tension",
                "a table [tension] with `min` and optional `max` (N)",
                other,
            ))
        }
    };
    check_keys(origin, "tension", "tension.", "[tension]", t)?;
    let min = match t.get("min") {
        Some(v) => limit(origin, "tension.min", v, false)?,
        None => 0.0,
    };
    let max = match t.get("max") {
        Some(v) => limit(origin, "tension.max", v, true)?,
        None => f64::INFINITY,
    };
    check_tension_limits(origin, ["tension.min", "tension.max"], min, max)?;
    Ok((min, max))
}

/// A cable's `tension = [min, max]` (or `[min]`), over the defaults.
fn cable_tension(origin: &Source, f: &str, v: &Value) -> Result<(f64, f64)> {
    let fields = [format!("{f}.tension[0]"), format!("{f}.tension[1]")];
    match v {
        Value::Array(a) if a.len() == 1 || a.len() == 2 => {
            let min = limit(origin, &fields[0], &a[0], false)?;
            let max = match a.get(1) {
                Some(x) => limit(origin, &fields[1], x, true)?,
                None => f64::INFINITY,
            };
            check_tension_limits(origin, [&fields[0], &fields[1]], min, max)?;
            Ok((min, max))
        }
        other => Err(wrong(
            origin,
            format!("{f}.tension"),
            "an array [min, max] of tensions in N (max may be omitted or inf)",
            other,
        )),
    }
}

/// Parse a robot from TOML text. `origin` names the file in errors.
pub fn from_toml_str(text: &str, origin: Source) -> Result<Robot> {
    let table: toml::Table = text.parse().map_err(|e: toml::de::Error| Error::Syntax {
        origin: origin.clone(),
        format: "TOML".into(),
        reason: super::clip_syntax_error(&e.to_string()),
    })?;
    check_keys(&origin, "", "", "the top level", &table)?;
    let name = match table.get("name") {
        None => "robot".to_string(),
        Some(v) => string(&origin, "name", v)?,
    };
    let gravity = match table.get("gravity") {
        None => DEFAULT_GRAVITY,
        Some(v) => number(&origin, "gravity", v)?,
    };
    let platform = match required(
        &origin,
        &table,
        "platform",
        "platform",
        "a table [platform] with `mass` (kg)",
    )? {
        Value::Table(t) => t,
        other => {
            return Err(wrong(
                &origin,
                "platform",
                "a table [platform] with `mass`",
                other,
            ))
        }
    };
    check_keys(&origin, "platform", "platform.", "[platform]", platform)?;
    let mass = required(
        &origin,
        platform,
        "mass",
        "platform.mass",
        "the platform mass in kg",
    )?;
    let mass = number(&origin, "platform.mass", mass)?;
    let center_of_mass = match platform.get("center_of_mass") {
        Some(v) => vec3(&origin, "platform.center_of_mass", v)?,
        None => [0.0; 3],
    };
    let list = match required(
        &origin,
        &table,
        "cable",
        "cable",
        "[[cable]] tables with `anchor` and `attachment`",
    )? {
        Value::Array(a) => a,
        other => {
            return Err(wrong(
                &origin,
                "cable",
                "an array of tables [[cable]]",
                other,
            ))
        }
    };
    let default_tension = tension_table(&origin, &table)?;
    let mut cables = Vec::with_capacity(list.len());
    for (i, c) in list.iter().enumerate() {
        let f = format!("cable[{}]", i + 1);
        let t = match c {
            Value::Table(t) => t,
            other => return Err(wrong(&origin, f, "a table", other)),
        };
        check_keys(
            &origin,
            "cable",
            &format!("{f}."),
            &format!("[[cable]] {}", i + 1),
            t,
        )?;
        let point = |key: &str, expected: &str| -> Result<[f64; 3]> {
            let field = format!("{f}.{key}");
            vec3(
                &origin,
                &field,
                required(&origin, t, key, &field, expected)?,
            )
        };
        let anchor = point("anchor", "the anchor A_i [x, y, z], world frame, m")?;
        let attachment = point(
            "attachment",
            "the attachment B_i [x, y, z], platform frame, m",
        )?;
        let name = match t.get("name") {
            None => None,
            Some(v) => Some(string(&origin, &format!("{f}.name"), v)?),
        };
        let (tau_min, tau_max) = match t.get("tension") {
            Some(v) => cable_tension(&origin, &f, v)?,
            None => default_tension,
        };
        cables.push(Cable {
            anchor,
            attachment,
            name,
            tau_min,
            tau_max,
        });
    }
    Robot::new(name, mass, center_of_mass, gravity, cables, origin)
}

/// Load a TOML robot file.
pub fn load_toml(path: &str) -> Result<Robot> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::Io {
        path: path.to_string(),
        reason: e.to_string(),
    })?;
    from_toml_str(&text, Source::File(path.to_string()))
}

fn fmt3(v: [f64; 3]) -> String {
    // `{:?}` prints the shortest representation that reads back exactly.
    format!("[{:?}, {:?}, {:?}]", v[0], v[1], v[2])
}

/// Write a robot in the TOML schema (round-trips exactly).
pub fn to_toml_string(robot: &Robot) -> String {
    let mut s = String::new();
    s.push_str(&format!(
        "name = {:?}\ngravity = {:?}                         # m/s^2\n\n",
        robot.name(),
        robot.gravity()
    ));
    s.push_str(&format!("[platform]\nmass = {:?}                             # kg\ncenter_of_mass = {}       # platform frame, m\n", robot.mass(), fmt3(robot.center_of_mass())));
    for c in robot.cables() {
        s.push_str("\n[[cable]]\n");
        s.push_str(&format!(
            "anchor = {}       # A_i, world frame, m\n",
            fmt3(c.anchor)
        ));
        s.push_str(&format!(
            "attachment = {}   # B_i, platform frame, m\n",
            fmt3(c.attachment)
        ));
        if let Some(n) = &c.name {
            s.push_str(&format!("name = {n:?}\n"));
        }
        if !c.unlimited() {
            // `{:?}` of +inf is `inf`, which TOML reads back as +inf.
            s.push_str(&format!(
                "tension = [{:?}, {:?}]          # [min, max], N\n",
                c.tau_min, c.tau_max
            ));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"
name = "six"
[platform]
mass = 2
[[cable]]
anchor = [1, 0, 3]
attachment = [0.1, 0, 0]
[[cable]]
anchor = [0, 1, 3]
attachment = [0, 0.1, 0]
[[cable]]
anchor = [-1, 0, 3]
attachment = [-0.1, 0, 0]
[[cable]]
anchor = [0, -1, 3]
attachment = [0, -0.1, 0]
[[cable]]
anchor = [1, 1, 3]
attachment = [0.1, 0.1, 0.1]
[[cable]]
anchor = [-1, -1, 3]
attachment = [-0.1, -0.1, 0.1]
name = "last"
"#;

    #[test]
    fn parses_and_round_trips() {
        let r = from_toml_str(GOOD, Source::Memory).unwrap();
        assert_eq!(r.num_cables(), 6);
        assert_eq!(r.mass(), 2.0);
        assert_eq!(r.gravity(), DEFAULT_GRAVITY);
        assert_eq!(r.cables()[5].name.as_deref(), Some("last"));
        let back = from_toml_str(&to_toml_string(&r), Source::Memory).unwrap();
        assert_eq!(back, r);
    }

    #[test]
    fn tension_limits_parse_and_round_trip() {
        let text = GOOD
            .replace(
                "name = \"six\"",
                "name = \"six\"\n[tension]\nmin = 0.5\nmax = 8",
            )
            .replace("name = \"last\"", "name = \"last\"\ntension = [1, inf]");
        let r = from_toml_str(&text, Source::Memory).unwrap();
        assert_eq!(r.cables()[0].tau_min, 0.5);
        assert_eq!(r.cables()[0].tau_max, 8.0);
        assert_eq!(r.cables()[5].tau_min, 1.0);
        assert_eq!(r.cables()[5].tau_max, f64::INFINITY);
        let back = from_toml_str(&to_toml_string(&r), Source::Memory).unwrap();
        assert_eq!(back, r);
        let plain = from_toml_str(GOOD, Source::Memory).unwrap();
        assert!(plain.unlimited());
        assert!(!to_toml_string(&plain).contains("tension"));

        let bad = GOOD.replace("name = \"last\"", "tension = [3, 2]");
        let e = from_toml_str(&bad, Source::File("r.toml".into())).unwrap_err();
        assert!(
            e.to_string().contains("r.toml") && e.to_string().contains("cable[6].tension[1]"),
            "{e}"
        );
        let bad = GOOD.replace("name = \"last\"", "tension = [-1, 2]");
        let e = from_toml_str(&bad, Source::Memory).unwrap_err();
        assert!(e.to_string().contains("cable[6].tension[0]"), "{e}");
        let bad = GOOD.replace("name = \"six\"", "name = \"six\"\n[tension]\nmin = nan");
        let e = from_toml_str(&bad, Source::Memory).unwrap_err();
        assert!(e.to_string().contains("tension.min"), "{e}");
        let bad = GOOD.replace("name = \"six\"", "tension = 3");
        let e = from_toml_str(&bad, Source::Memory).unwrap_err();
        assert!(e.to_string().contains("tension"), "{e}");
    }

    #[test]
    fn errors_name_the_field() {
        let bad = GOOD.replace("anchor = [0, 1, 3]", "anchor = [0, \"one\", 3]");
        let e = from_toml_str(&bad, Source::File("r.toml".into())).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("r.toml")
                && msg.contains("cable[2].anchor[1]")
                && msg.contains("a number"),
            "{msg}"
        );

        let bad = GOOD.replace("mass = 2", "");
        let e = from_toml_str(&bad, Source::Memory).unwrap_err();
        assert!(e.to_string().contains("platform.mass"), "{e}");

        let bad = GOOD.replace("attachment = [0, 0.1, 0]", "attachment = [0, 0.1]");
        assert!(from_toml_str(&bad, Source::Memory)
            .unwrap_err()
            .to_string()
            .contains("cable[2].attachment"));

        let bad = GOOD.replace("mass = 2", "mass = nan");
        assert!(from_toml_str(&bad, Source::Memory)
            .unwrap_err()
            .to_string()
            .contains("finite"));

        let e = from_toml_str("[platform\n", Source::Memory).unwrap_err();
        assert_eq!(e.kind(), "syntax");
    }

    /// Issue 11: a misspelt key used to be ignored (the default taking its place).
    #[test]
    fn unknown_keys_are_errors_naming_the_key_the_table_and_the_nearest_key() {
        let cases = [
            (
                "mass = 2",
                "mass = 2\ncentre_of_mass = [0.3, 0, 0]",
                "platform.centre_of_mass",
                "[platform]",
                "center_of_mass",
            ),
            (
                "name = \"six\"",
                "name = \"six\"\ngravty = 3.0",
                "gravty",
                "the top level",
                "gravity",
            ),
            (
                "mass = 2",
                "masss = 2",
                "platform.masss",
                "[platform]",
                "mass",
            ),
            (
                "attachment = [0, 0.1, 0]",
                "attachmnt = [0, 0.1, 0]",
                "cable[2].attachmnt",
                "[[cable]] 2",
                "attachment",
            ),
        ];
        for (from, to, field, table, near) in cases {
            let bad = GOOD.replacen(from, to, 1);
            let msg = from_toml_str(&bad, Source::File("r.toml".into()))
                .unwrap_err()
                .to_string();
            assert!(
                msg.starts_with("r.toml: field `")
                    && msg.contains(&format!("`{field}`"))
                    && msg.contains(table)
                    && msg.contains(&format!("did you mean `{near}`?")),
                "{msg}"
            );
        }
        // A key far from every known one gets no suggestion, but still the list.
        let msg = from_toml_str(
            &GOOD.replace("mass = 2", "mass = 2\nzzzzzzzz = 1"),
            Source::Memory,
        )
        .unwrap_err()
        .to_string();
        assert!(
            msg.contains("platform.zzzzzzzz")
                && !msg.contains("did you mean")
                && msg.contains("`mass`, `center_of_mass`"),
            "{msg}"
        );
        // Every known key of KEYS is accepted (the file written by to_toml_string uses them).
        let r = from_toml_str(GOOD, Source::Memory).unwrap();
        assert!(from_toml_str(&to_toml_string(&r), Source::Memory).is_ok());
    }

    /// Issue 11: a parse error on a 200 kB line used to quote the whole line. One line,
    /// clipped around the column, the character at the column marked.
    #[test]
    fn a_syntax_error_on_a_long_line_is_clipped_around_the_column() {
        let long = format!("name = \"{}\" @", "x".repeat(200_000));
        let msg = from_toml_str(&long, Source::Memory)
            .unwrap_err()
            .to_string();
        assert!(
            msg.len() < 1_000 && !msg.contains('\n'),
            "{} characters: {}",
            msg.len(),
            &msg[..msg.len().min(300)]
        );
        assert!(
            msg.contains("line 1") && msg.contains(">>@<<") && msg.contains("...x"),
            "{msg}"
        );
        let msg = from_toml_str("name = \"six\" @", Source::Memory)
            .unwrap_err()
            .to_string();
        assert!(
            !msg.contains('\n') && msg.contains("`name = \"six\" >>@<<`"),
            "{msg}"
        );
    }
}
