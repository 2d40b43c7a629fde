//! The certified machinery, knowing nothing of robots: polynomial enclosures, the Krawczyk
//! operator (also parametric, with epsilon-inflation), the bisection on a monotone proven
//! verdict and of a stretch on proven signs, the depth-first paver every subdivision outside
//! the best-first driver runs on ([`paver`]), the best-first branch-and-bound driver, and the
//! general solver of systems of equations and inequalities (expression graphs, HC4
//! contraction, Krawczyk proofs, smear bisection), quaternion charts of SO(3), Farkas cone
//! exclusion, second-order jets, and the floating-point sign-change bisection the searches
//! are guided by ([`roots`]). Each result carries its certificate status. May depend
//! on: `interval`.

pub mod bnb;
pub mod cone;
pub mod expr;
pub mod field;
pub mod hc4;
pub mod jet2;
pub mod krawczyk;
pub mod monotone;
pub mod param_krawczyk;
pub mod paver;
pub mod poly;
pub mod roots;
pub mod so3;
pub mod solver;
pub mod stretch;

pub use bnb::{minimize, MinOptions, MinProblem, MinResult, Processed, RunStatus, Step};
pub use expr::{Builder, Expr, System};
pub use field::{Field3, LocalForm, NormWeighted, PolyField};
pub use hc4::{Contractor, Fixpoint, Hc4, Newton, Outcome, Sequence};
pub use krawczyk::{krawczyk_operator, krawczyk_step, Krawczyk};
pub use monotone::{threshold, MonotoneOptions, Proven, Threshold};
pub use paver::{halves, pave, Paving, Visit};
pub use poly::{det3, Expansion, FloatPoly, Monomials, Poly3, TaylorForm};
pub use solver::{
    Bisector, LargestFirst, Reason, Smear, Solution, SolveResult, SolveStatus, Solver,
    SolverOptions, Undecided,
};
pub use stretch::{narrow_sign_change, shrink_stretch, StretchTest};

/// A reproducible pseudo-random sequence for the tests: the states of Knuth's 64-bit linear
/// congruential generator from `seed`.
#[cfg(test)]
pub(crate) fn lcg(mut seed: u64) -> impl FnMut() -> u64 {
    move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        seed
    }
}
