//! The certified machinery, knowing nothing of robots: polynomial enclosures, the Krawczyk
//! operator, and the best-first branch-and-bound driver. Each result carries its
//! certificate status. May depend on: `interval`.

pub mod bnb;
pub mod krawczyk;
pub mod poly;

pub use bnb::{minimize, MinOptions, MinProblem, MinResult, Processed, RunStatus, Step};
pub use krawczyk::{krawczyk_step, Krawczyk};
pub use poly::{det3, Expansion, FloatPoly, Poly3, TaylorForm};
