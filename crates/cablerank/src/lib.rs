//! # cablerank
//!
//! Certified analysis of the cable configurations (CCs) of suspended cable-driven parallel
//! robots: which 6-cable configurations hold the platform at a pose, with which tensions,
//! and how robust each one is. Every number is an enclosure computed with outward-rounded
//! interval arithmetic ([`inari`]); every answer is proven, or reported as undecided with
//! the reason.
//!
//! Layout (dependencies run downward only; no `use` goes up a layer):
//! - [`interval`]: boxes, interval vectors and small matrices;
//! - [`solve`]: the certified machinery, knowing nothing of robots (polynomial enclosures,
//!   Krawczyk, HC4, branch and bound, the general solver);
//! - [`robot`]: the fixed description of a robot and its file formats;
//! - [`statics`]: poses, wrench matrices, certified tensions, CC enumeration, the CC
//!   determinants as polynomials of the position;
//! - [`path`]: the carriers only: paths and surfaces, their expressions, enclosures and jets;
//! - [`criteria`]: every criterion at a pose, along a path and over a surface (reach,
//!   validity intervals, plan, sub-CCs, uncertainty, map).
//!
//! The core prints nothing and has no Python; the CLI and the bindings hold no mathematics.

/// An options struct with the default of each field written beside it (`field: T =
/// default`), and its `Default` from those defaults (Rust has no default field values).
macro_rules! options {
    (
        $(#[$attr:meta])*
        pub struct $name:ident {
            $( $(#[$fattr:meta])* pub $field:ident: $ty:ty = $default:expr, )*
        }
    ) => {
        $(#[$attr])*
        pub struct $name {
            $( $(#[$fattr])* pub $field: $ty, )*
        }

        impl Default for $name {
            fn default() -> Self {
                $name { $( $field: $default, )* }
            }
        }
    };
}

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
