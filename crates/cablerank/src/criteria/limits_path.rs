//! Tension limits along a path (SPEC section 1, "valid" means "within the limits"; issue
//! 15): the scalar functions of one CC whose sign changes end its validity intervals.
//!
//! Without limits these are the 7 determinants of [`cc_polynomials`]: `det M_S^(i)` for each
//! cable (its tension reaches 0) and `det M_S` (the singularity). A cable with a minimum
//! `tau_min > 0` gets instead `g_min(d) = rho_i(d) det M_S^(i)(d) - tau_min det M_S(d)`, which is
//! `det M_S (tau_i - tau_min)` (Cramer, `tau_i = rho_i det M_S^(i) / det M_S`), and a cable
//! with a maximum also `g_max = rho_i det M_S^(i) - tau_max det M_S = det M_S (tau_i - tau_max)`,
//! both the [`NormWeighted`] fields used at a pose, with `rho_i = |d + e_i|`. Off the
//! singularity each vanishes exactly where the tension reaches its limit, so the CC is valid
//! at a point where `det M_S != 0` and every function has its *wanted* sign relative to
//! `det M_S`: the same for a minimum (`tau_i > tau_min`), the opposite for a maximum
//! (`tau_i < tau_max`). With limits 0 and none, the functions are exactly the 7 determinants
//! in the same order, so every result is unchanged.
//!
//! The direct sign of a limit function on a box of positions (next to its zero, where the
//! Taylor form's enclosure contains 0): interval Gaussian elimination on `M_S t = F` proves
//! `M_S` regular, with the sign of its determinant, and encloses `t`; then
//! `sign g = sign(det M_S) * sign(rho_i t_i - s)` (`tau_i = rho_i t_i`).
//! May depend on: `interval`, `solve`, `robot`, `statics`, `criteria`.

use super::reach::CondLocal;
use super::segments::DirectGeometry;
use crate::interval::{gauss_solve, pt, sign, Interval};
use crate::robot::Robot;
use crate::solve::{Expansion, LocalForm, NormWeighted, TaylorForm};
use crate::statics::{CcPolynomials, Condition, Status};

/// Something with rigorous enclosures on boxes `m + [-r, r]` of `d`: a determinant's Taylor
/// form, or a tension compared with its limit.
pub(crate) trait BoxForm {
    type Local: LocalForm;
    fn expand_on(&self, m: [f64; 3], r: [f64; 3]) -> Self::Local;
}

impl BoxForm for TaylorForm {
    type Local = Expansion;
    fn expand_on(&self, m: [f64; 3], r: [f64; 3]) -> Expansion {
        self.expand(m, r)
    }
}

/// The field of one function of a CC along a path.
// One per function, built once: the size difference does not matter.
#[allow(clippy::large_enum_variant)]
pub(crate) enum PathField<'a> {
    /// A determinant (`det M_S^(i)`, the tension reaching 0; `det M_S`).
    Det(TaylorForm),
    /// `rho_i det M_S^(i) - s det M_S` for a limit `s` other than 0.
    Limit(NormWeighted<'a>),
}

impl BoxForm for PathField<'_> {
    type Local = CondLocal;
    fn expand_on(&self, m: [f64; 3], r: [f64; 3]) -> CondLocal {
        use crate::solve::Field3;
        match self {
            PathField::Det(tf) => CondLocal::Poly(tf.expand(m, r)),
            PathField::Limit(f) => CondLocal::Weighted(f.expand(m, r)),
        }
    }
}

/// One function of a CC whose sign decides its validity.
pub(crate) struct CcFunction<'a> {
    pub condition: Condition,
    /// The position of the cable in the CC (`None`: `det M_S`).
    pub column: Option<usize>,
    /// The limit `s` compared with, for a [`PathField::Limit`].
    pub limit: Option<f64>,
    /// The sign relative to `det M_S` the CC needs: `1` for a minimum (and for `det M_S`
    /// itself), `-1` for a maximum.
    pub want: i8,
    pub field: PathField<'a>,
}

/// The functions of the CC `p.cables` in the order of its cables (minimum, then maximum when
/// the cable has one), then `det M_S` last. `limited` holds the same polynomials, borrowed
/// for the limit fields; it is needed (and used) only when a cable of the CC has a limit, so
/// the polynomials of an unlimited robot need not be kept.
pub(crate) fn cc_functions<'a>(
    robot: &Robot,
    p: &CcPolynomials,
    limited: Option<&'a CcPolynomials>,
) -> Vec<CcFunction<'a>> {
    let mut out = Vec::with_capacity(7);
    for (k, &c) in p.cables.iter().enumerate() {
        let cable = &robot.cables()[c - 1];
        let weighted = |lim: f64| {
            limited.map(|q| {
                PathField::Limit(NormWeighted::new(
                    &q.tension[k],
                    &q.singularity,
                    q.offsets[k],
                    pt(lim),
                ))
            })
        };
        let (field, limit) = match weighted(cable.tau_min) {
            Some(f) if cable.tau_min != 0.0 => (f, Some(cable.tau_min)),
            _ => (PathField::Det(TaylorForm::new(&p.tension[k])), None),
        };
        out.push(CcFunction {
            condition: Condition::Tension { cable: c },
            column: Some(k),
            limit,
            want: 1,
            field,
        });
        if cable.tau_max.is_finite() {
            if let Some(field) = weighted(cable.tau_max) {
                out.push(CcFunction {
                    condition: Condition::TensionMax { cable: c },
                    column: Some(k),
                    limit: Some(cable.tau_max),
                    want: -1,
                    field,
                });
            }
        }
    }
    out.push(CcFunction {
        condition: Condition::Singularity,
        column: None,
        limit: None,
        want: 1,
        field: PathField::Det(TaylorForm::new(&p.singularity)),
    });
    out
}

/// The certified status of a CC from the proven signs `s` of its functions (`det M_S` last)
/// and the sign each needs relative to `det M_S` (`want`, same order; the last is ignored):
/// valid when every one has its wanted sign, invalid when one has the other.
pub(crate) fn status_with_wants(s: &[Option<i8>], want: &[i8]) -> Status {
    let Some(&Some(det)) = s.last() else {
        return Status::Undecided;
    };
    let mut status = Status::Valid;
    for (x, w) in s[..s.len() - 1].iter().zip(want) {
        match x {
            Some(y) if *y == det * w => {}
            Some(_) => return Status::Invalid,
            None => status = Status::Undecided,
        }
    }
    status
}

/// Proven sign of the function `f` of the CC `cables` for every position in the box `c`
/// (world frame), computed directly from the 6x6 matrices (see the module documentation).
pub(crate) fn direct_sign(
    geometry: &DirectGeometry,
    cables: &[usize],
    f: &CcFunction,
    c: &[Interval; 3],
) -> Option<i8> {
    let (Some(s), Some(k)) = (f.limit, f.column) else {
        return geometry.sign(cables, f.column.unwrap_or(6), c);
    };
    let (t, det) = gauss_solve(geometry.matrix(cables, None, c), geometry.wrench()).ok()?;
    let rho = geometry.length(cables[k], c);
    // g = det M_S (rho_i t_i - s): both factors' signs are proven.
    sign(rho * t[k] - pt(s)).map(|x| x * det)
}
