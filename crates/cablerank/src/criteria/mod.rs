//! The paper's ranking indices, each as free functions over `(&Robot, query)`:
//! [`reach`] is criterion 1 (how far the platform can move and keep its CC).
//! May depend on: `interval`, `solve`, `robot`, `statics`.

pub mod reach;

pub use reach::{cc_polynomials, rank, reach, CcPolynomials, CcReach, Condition, ConditionReach, Enclosure, Ranking, ReachOptions, Witness};
