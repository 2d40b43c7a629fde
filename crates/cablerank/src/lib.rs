//! # cablerank
//!
//! Certified analysis of the cable configurations (CCs) of suspended cable-driven parallel
//! robots: which 6-cable configurations hold the platform at a pose, with which tensions,
//! and how robust each one is. Every number is an enclosure computed with outward-rounded
//! interval arithmetic ([`inari`]); every answer is proven, or reported as undecided with
//! the reason.
//!
//! Layout (dependencies run downward only):
//! - [`interval`]: boxes, interval vectors and small matrices;
//! - [`solve`]: the certified machinery, knowing nothing of robots (polynomial enclosures,
//!   Krawczyk, branch and bound);
//! - [`robot`]: the fixed description of a robot and its file formats;
//! - [`statics`]: poses, wrench matrices, certified tensions, CC enumeration;
//! - [`criteria`]: the ranking indices (criterion 1: reach).
//!
//! The core prints nothing and has no Python; the CLI and the bindings hold no mathematics.

// Index loops mirror the mathematics (rows, columns, monomials); NaN-aware comparisons
// (`!(x > 0.0)`) are deliberate: a NaN must fail the test.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]

pub mod criteria;
pub mod error;
pub mod interval;
pub mod path;
pub mod robot;
pub mod solve;
pub mod statics;

pub use error::{Error, Result, Source};
pub use robot::{Cable, Robot};
pub use statics::{configurations, Pose, Rotation, Status};
