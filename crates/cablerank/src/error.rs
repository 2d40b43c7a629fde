//! Typed errors of the core. Every error names where the problem is (a file and field,
//! a command-line option, a cable) and what was expected. The binaries add context and
//! print the chain; the core never prints.

use std::fmt;

/// Where an input value came from: a file (with its path) or a named argument.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Source {
    /// A robot file on disk.
    File(String),
    /// Values given in memory (Python arrays, a test).
    Memory,
    /// A command-line option or function argument, by name (e.g. `--pose`).
    Argument(String),
}

impl fmt::Display for Source {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Source::File(p) => write!(f, "{p}"),
            Source::Memory => write!(f, "<robot given in memory>"),
            Source::Argument(a) => write!(f, "{a}"),
        }
    }
}

/// All errors of the core library.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The file could not be read.
    #[error("{path}: cannot read the file: {reason}")]
    Io { path: String, reason: String },
    /// The file is not syntactically valid (TOML, XML).
    #[error("{origin}: not a valid {format} file: {reason}")]
    Syntax {
        origin: Source,
        format: String,
        reason: String,
    },
    /// A field is missing, has the wrong type, or a forbidden value.
    #[error("{origin}: field `{field}`: expected {expected}, found {found}")]
    Field {
        origin: Source,
        field: String,
        expected: String,
        found: String,
    },
    /// The robot has fewer than 6 cables.
    #[error("{origin}: field `cable`: a robot needs at least 6 cables, found {count}")]
    TooFewCables { origin: Source, count: usize },
    /// Two cables have the same anchor and the same attachment.
    #[error("{origin}: cables {first} and {second} coincide (same anchor and same attachment)")]
    DuplicateCable {
        origin: Source,
        first: usize,
        second: usize,
    },
    /// A pose given by the user cannot be used (malformed, NaN, outside the frame).
    #[error("{origin}: {problem}")]
    InvalidPose { origin: Source, problem: String },
    /// At this pose the attachment of a cable coincides with its anchor.
    #[error("at pose {pose}: the attachment of cable {cable} coincides with its anchor (zero cable length)")]
    AttachmentAtAnchor { pose: String, cable: usize },
    /// At this pose some cable would pull the platform downward: the robot is not suspended.
    #[error("at pose {pose}: the robot is not suspended there: cable {cable} would pull downward or sideways (its anchor is not above its attachment point)")]
    NotSuspended { pose: String, cable: usize },
    /// An imported robot is not a suspended CDPR (e.g. anchors on two levels, as in a
    /// fully-constrained design): cablerank cannot analyse it.
    #[error("{origin}: not a suspended robot: {reason}; cablerank analyses suspended CDPRs only (`cablerank import --allow-not-suspended` imports it anyway, and the analyses then reject the poses where a cable pulls down)")]
    NotSuspendedRobot { origin: Source, reason: String },
    /// A cable configuration given by the user is not usable.
    #[error("{origin}: {problem}")]
    InvalidConfiguration { origin: Source, problem: String },
    /// Any other argument out of its domain (a tolerance, a radius).
    #[error("{origin}: {problem}")]
    InvalidArgument { origin: Source, problem: String },
}

impl Error {
    /// A short stable name of the kind of error, used for the Python exception classes
    /// and the JSON error output.
    pub fn kind(&self) -> &'static str {
        match self {
            Error::Io { .. } => "io",
            Error::Syntax { .. } => "syntax",
            Error::Field { .. } => "field",
            Error::TooFewCables { .. } => "too_few_cables",
            Error::DuplicateCable { .. } => "duplicate_cable",
            Error::InvalidPose { .. } => "invalid_pose",
            Error::AttachmentAtAnchor { .. } => "attachment_at_anchor",
            Error::NotSuspended { .. } => "not_suspended",
            Error::NotSuspendedRobot { .. } => "not_suspended_robot",
            Error::InvalidConfiguration { .. } => "invalid_configuration",
            Error::InvalidArgument { .. } => "invalid_argument",
        }
    }

    /// A field error: `field` of `origin` is not what was `expected`.
    pub fn field(
        origin: &Source,
        field: impl Into<String>,
        expected: impl Into<String>,
        found: impl Into<String>,
    ) -> Error {
        Error::Field {
            origin: origin.clone(),
            field: field.into(),
            expected: expected.into(),
            found: found.into(),
        }
    }

    /// Helper for argument errors.
    pub fn argument(name: &str, problem: impl Into<String>) -> Error {
        Error::InvalidArgument {
            origin: Source::Argument(name.to_string()),
            problem: problem.into(),
        }
    }
}

/// `Ok(())` when `ok`, otherwise the error `error` makes.
fn require(ok: bool, error: impl FnOnce() -> Error) -> Result<()> {
    if ok {
        Ok(())
    } else {
        Err(error())
    }
}

/// The usual check of an argument: `Ok(())` when `ok`, otherwise the argument error of
/// `name` saying "expected {expected}, found {found}".
pub(crate) fn check_argument(
    ok: bool,
    name: &str,
    expected: &str,
    found: impl fmt::Display,
) -> Result<()> {
    require(ok, || {
        Error::argument(name, format!("expected {expected}, found {found}"))
    })
}

/// The check of a field of a robot description: `Ok(())` when `ok`, otherwise the field
/// error of `field` of `origin`.
pub(crate) fn check_field(
    ok: bool,
    origin: &Source,
    field: impl Into<String>,
    expected: &str,
    found: impl fmt::Display,
) -> Result<()> {
    require(ok, || {
        Error::field(origin, field, expected, found.to_string())
    })
}

/// The check of a box budget: at least one box.
pub(crate) fn check_boxes(max_boxes: usize) -> Result<()> {
    check_argument(max_boxes > 0, "max_boxes", "a positive number of boxes", 0)
}

/// Result alias of the core.
pub type Result<T> = std::result::Result<T, Error>;
