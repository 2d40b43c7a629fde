//! Criterion 3 on a carrier (a path, a surface) by the direct method: a certified cover of
//! the carrier's parameter box (`t`, or `(u, v)`) by pieces, each proven by the pose-level
//! enclosure ([`enclose_piece`]) with the carrier's parameters as interval parameters of the
//! direct test ([`Model::direct`]: they enter by a mean-value term over the piece).
//!
//! The pieces are bisected adaptively (in the carrier parameter whose interval moves the
//! nominal position most); within a piece the pose-level paving splits the 42 model
//! parameters only where it needs to. Before any piece, the carrier is scanned for a witness
//! (module `scan`: a not-robust carrier is decided there). A piece whose tensions are not all
//! proven positive is first checked for a witness (a float estimate of its worst model below
//! 0, then a model certified by [`Model::witness`] or the scan's worst model with its pose in
//! the ball), then bisected. Once every piece is proven, the pieces
//! must follow one branch of the forward kinematics: for every two pieces that touch, the FK
//! map of every model of each is proven injective on the hull of their two pose enclosures,
//! so at their common carrier points both enclose the same real pose.

use super::direct::{nested, Direct, DirectPaving};
use super::model::*;
use super::scan::Scan;
use super::verdict::{fmt_iv, not_robust, Outcome};
use super::Verdict;
use crate::interval::{iv, norm3, Interval};

/// Direct enclosures each piece may spend (its first cover and its paving).
const PIECE_BOXES: usize = 16;

/// The pose-level enclosure, the one function through which the carrier proves a piece:
/// a paving of the piece's parameter box (its carrier parameters included) by direct
/// enclosures (at most `budget`), asking for positivity only. With `whole`, the piece's
/// whole box must be enclosed at once (else the carrier, not the model's parameters, is to
/// be split first). `Err`: the enclosures spent when it failed.
fn enclose_piece(
    m: &Model,
    budget: usize,
    whole: bool,
) -> Result<(DirectPaving, Option<Direct>), usize> {
    let root = m.direct(&m.root, &[0.0; NZ]);
    if whole && root.is_none() {
        return Err(1);
    }
    Ok((m.direct_pave(&[0.0; 6], 0.9, budget).ok_or(budget)?, root))
}

/// A proven piece of the carrier.
struct Piece {
    /// Its carrier parameters `(t, v)`.
    c: [Interval; 2],
    pv: DirectPaving,
    /// The enclosure of the piece's whole box, when it passed (the paving's leaves follow
    /// its FK branch).
    root: Option<Direct>,
}

/// What the direct cover of a carrier ended with.
pub(super) enum Cover {
    /// Decided (robust or not robust, in the outcome).
    Decided,
    /// Not decided: why (for the reason), and the direct enclosures spent.
    Undecided(String),
}

/// `real` with the carrier parameters `c`.
fn piece_model<'a>(real: &Model<'a>, c: &[Interval; 2]) -> Model<'a> {
    let mut root = real.root;
    root[T] = c[0];
    root[V] = c[1];
    Model {
        root,
        ..real.clone()
    }
}

/// The halves of the carrier box `c` in the parameter whose interval moves the nominal
/// position most (`None`: no parameter left to split).
fn split_carrier(real: &Model, c: &[Interval; 2]) -> Option<([Interval; 2], [Interval; 2])> {
    let (_, dt, dv) = (real.nominal)(c[0], c[1]).ok()?;
    let moves = [norm3(&dt).sup() * c[0].wid(), norm3(&dv).sup() * c[1].wid()];
    let k = (0..2)
        .filter(|&k| c[k].wid() > 0.0 && c[k].mid() > c[k].inf() && c[k].mid() < c[k].sup())
        .max_by(|&a, &b| moves[a].total_cmp(&moves[b]))?;
    let (mut a, mut b) = (*c, *c);
    a[k] = iv(c[k].inf(), c[k].mid());
    b[k] = iv(c[k].mid(), c[k].sup());
    Some((a, b))
}

/// The carrier box as text (`t in [a, b]`, or `u in .., v in ..`).
pub(super) fn where_text(c: &[Interval; 2], surface: bool) -> String {
    if surface {
        format!(
            "u in [{}, {}], v in [{}, {}]",
            c[0].inf(),
            c[0].sup(),
            c[1].inf(),
            c[1].sup()
        )
    } else {
        format!("t in [{}, {}]", c[0].inf(), c[0].sup())
    }
}

/// What one piece gave.
enum Trial {
    Proven(Box<Piece>),
    /// Not proven: the enclosure (when the paving succeeded), and for each tension not
    /// proven positive its float estimate of the worst case (the centre's value when
    /// lower).
    Failed(Option<[Interval; 6]>, Vec<(usize, f64)>),
    Witness(Box<super::UncertainWitness>),
}

/// One piece: the pose-level enclosure with `budget` enclosures; not proven, a witness is
/// sought (with `seek`, or where the enclosure is negative) for each tension whose float
/// worst case is negative. Returns the trial and the enclosures spent.
fn try_piece(real: &Model, c: [Interval; 2], budget: usize, seek: bool) -> (Trial, usize) {
    let m = piece_model(real, &c);
    let (pv, spent) = match enclose_piece(&m, budget, !seek) {
        Ok(pv) => {
            let n = pv.0.boxes;
            (Some(pv), n)
        }
        Err(n) => (None, n),
    };
    let enclosed = pv.as_ref().map(|p| p.0.tau);
    if let Some((pv, root)) = pv {
        if pv.tau.iter().all(proven_positive) {
            return (Trial::Proven(Box::new(Piece { c, pv, root })), spent);
        }
    }
    let pm = points(&mids(&m.root));
    let guess = m.newton(&pm, &[0.0; NZ]).unwrap_or([0.0; NZ]);
    let tau0 = m.tensions(&points(&guess), &pm).ok();
    let mut low = Vec::new();
    for i in 0..6 {
        if enclosed.is_some_and(|t| proven_positive(&t[i])) {
            continue;
        }
        let worst = if seek {
            m.float_worst(&m.root, i, &guess, false).unwrap_or(f64::NAN)
        } else {
            f64::NAN
        };
        if worst < 0.0 && (seek || enclosed.is_some_and(|t| t[i].sup() < 0.0)) {
            if let Some(w) = super::scan::witness_in_box(&m, &m.root, i, &guess) {
                return (Trial::Witness(Box::new(w)), spent);
            }
        }
        low.push((i, tau0.map_or(f64::NAN, |t| t[i].mid()).min(worst)));
    }
    (Trial::Failed(enclosed, low), spent)
}

/// How far the interval of the carrier box moves the nominal position (m, an upper bound
/// of the sum over the parameters).
fn movement(real: &Model, c: &[Interval; 2]) -> f64 {
    match (real.nominal)(c[0], c[1]) {
        Ok((_, dt, dv)) => norm3(&dt).sup() * c[0].wid() + norm3(&dv).sup() * c[1].wid(),
        Err(_) => f64::INFINITY,
    }
}

/// The direct cover of the carrier of `real` (its root's carrier parameters), with about
/// `budget` direct enclosures. The pieces of one generation are proven in parallel (rayon).
/// A piece gets a paving of [`PIECE_BOXES`] enclosures; one whose interval moves the
/// nominal position by less than a quarter of the largest bound gets four times as many (the
/// model's parameters, not the carrier, limit it then) and a witness search, and is not
/// split below a sixteenth of that. Robust: `out` gets the hulls over the
/// pieces (tensions, real poses), `every_model`, the enlarged ball and where each tension's
/// lowest bound lies; not robust: the witness.
pub(super) fn direct_cover(real: &Model, out: &mut Outcome, budget: usize) -> Cover {
    use rayon::prelude::*;
    let surface = real.root[V].wid() > 0.0;
    // a not-robust carrier is decided by the scan's witness, before any enclosure; one where
    // a model's real pose leaves the ball with a negative tension is not for this method
    match super::scan::scan_carrier(real) {
        Scan::Witness(w) => {
            *out = not_robust(std::mem::replace(out, Outcome::empty()), *w, real);
            return Cover::Decided;
        }
        Scan::OutsideBall { at, cable, worst } => {
            return Cover::Undecided(format!(
                "the direct method (every model) was not tried: at {} a model's real pose leaves the ball with the tension of cable {} at about {worst:.4e} N (floating point; no witness with its real pose in the ball was certified)",
                if surface {
                    format!("(u, v) = ({}, {})", at[0], at[1])
                } else {
                    format!("t = {}", at[0])
                },
                real.cables[cable]
            ));
        }
        Scan::Nothing => {}
    }
    let floor = 0.25 * (0..T).map(|k| real.root[k].mag()).fold(0.0f64, f64::max);
    let mut frontier = vec![[real.root[T], real.root[V]]];
    let mut pieces: Vec<Piece> = Vec::new();
    let mut spent = 0usize;
    // pieces left undecided: (where, enclosure, lowest float estimate, cable)
    let mut stuck: Vec<([Interval; 2], Option<Interval>, f64, usize)> = Vec::new();
    let mut unexamined: Vec<[Interval; 2]> = Vec::new();
    while !frontier.is_empty() {
        let room = budget.saturating_sub(spent);
        if frontier.len() > room {
            unexamined.extend(frontier.drain(room..));
        }
        if frontier.is_empty() {
            break;
        }
        let trials: Vec<(Trial, usize)> = frontier
            .par_iter()
            .map(|c| {
                let short = movement(real, c) < floor;
                try_piece(
                    real,
                    *c,
                    if short { 4 * PIECE_BOXES } else { PIECE_BOXES },
                    short,
                )
            })
            .collect();
        let mut next = Vec::new();
        for (c, (trial, n)) in frontier.iter().zip(trials) {
            spent += n;
            match trial {
                Trial::Proven(p) => pieces.push(*p),
                Trial::Witness(w) => {
                    *out = not_robust(std::mem::replace(out, Outcome::empty()), *w, real);
                    out.boxes += spent;
                    return Cover::Decided;
                }
                Trial::Failed(enc, low) => {
                    let split = if movement(real, c) >= floor / 16.0 {
                        split_carrier(real, c)
                    } else {
                        None
                    };
                    match split {
                        Some((a, b)) => {
                            next.push(a);
                            next.push(b);
                        }
                        None => {
                            let (i, lo) = low
                                .iter()
                                .copied()
                                .min_by(|a, b| a.1.total_cmp(&b.1))
                                .unwrap_or((0, f64::NAN));
                            stuck.push((*c, enc.map(|t| t[i]), lo, i));
                        }
                    }
                }
            }
        }
        frontier = next;
    }
    if !stuck.is_empty() || !unexamined.is_empty() {
        out.boxes += spent;
        let mut why = format!(
            "the direct method proved {} pieces of the {} ",
            pieces.len(),
            if surface { "surface" } else { "path" }
        );
        if let Some((at, enc, lo, i)) = stuck.iter().min_by(|a, b| a.2.total_cmp(&b.2)).copied() {
            why += &format!(
                "and left {} undecided, the lowest at {}: the tension of cable {} not proven positive ({}float estimate of its worst case there {:.4e} N)",
                stuck.len(),
                where_text(&at, surface),
                real.cables[i],
                enc.map(|e| format!("enclosure {}, ", fmt_iv(e))).unwrap_or_default(),
                lo
            );
        }
        if !unexamined.is_empty() {
            why += &format!(
                "{}{} pieces not examined (budget of {budget} direct enclosures spent)",
                if stuck.is_empty() { "and left " } else { "; " },
                unexamined.len()
            );
        }
        return Cover::Undecided(why);
    }
    out.boxes += spent;
    // one branch of the forward kinematics over the pieces that touch
    for (a, pa) in pieces.iter().enumerate() {
        for pb in &pieces[a + 1..] {
            let touch = (0..2).all(|k| !pa.c[k].disjoint(pb.c[k]));
            if !touch {
                continue;
            }
            if linked_on_face(real, pa, pb) {
                continue;
            }
            let u: [Interval; 6] = std::array::from_fn(|i| pa.pv.x[i].convex_hull(pb.pv.x[i]));
            for p in [pa, pb] {
                let pm = piece_model(real, &p.c);
                let norm = pm.uniqueness_norm(&u, &pm.root);
                if norm.is_nan() || norm >= 1.0 {
                    return Cover::Undecided(format!(
                        "the direct method's pieces at {} and {} are not proven to follow one branch of the forward kinematics",
                        where_text(&pa.c, surface),
                        where_text(&pb.c, surface)
                    ));
                }
            }
        }
    }
    let hull = |f: &dyn Fn(&Piece) -> [Interval; 6]| -> [Interval; 6] {
        pieces
            .iter()
            .map(f)
            .reduce(|a, b| std::array::from_fn(|i| a[i].convex_hull(b[i])))
            .expect("the cover has a piece")
    };
    let tau = hull(&|p| p.pv.tau);
    let x = hull(&|p| p.pv.x);
    let mu = hull(&|p| p.pv.mu);
    let lowest: Vec<[Interval; 2]> = (0..6)
        .map(|i| {
            pieces
                .iter()
                .min_by(|a, b| a.pv.tau[i].inf().total_cmp(&b.pv.tau[i].inf()))
                .expect("the cover has a piece")
                .c
        })
        .collect();
    let mag = |r: std::ops::Range<usize>| r.map(|k| x[k].mag()).fold(0.0f64, f64::max);
    let (ball, rot) = (real.ball.max(mag(0..3)), real.rot.max(mag(3..6)));
    out.verdict = Verdict::Robust;
    out.tensions = Some(tau);
    out.z = Some(std::array::from_fn(
        |k| if k < 6 { x[k] } else { mu[k - 6] },
    ));
    out.every_model = true;
    out.ball = Some((ball, rot));
    out.lowest_at = Some(lowest);
    out.pieces = pieces.len();
    out.unique = Model {
        ball,
        rot,
        ..real.clone()
    }
    .unique_in_ball(&real.root, 6);
    Cover::Decided
}

/// Two touching pieces follow one FK branch on their common face `F` (the intersection of
/// their carrier boxes): the direct enclosure of the models on `F` ([`Model::direct`] over
/// the face's box, every model parameter whole) is [`nested`] in the enclosure of each
/// piece's whole box, so its solution is the unique one of both there.
fn linked_on_face(real: &Model, a: &Piece, b: &Piece) -> bool {
    let (Some(da), Some(db)) = (&a.root, &b.root) else {
        return false;
    };
    let face = [a.c[0].intersection(b.c[0]), a.c[1].intersection(b.c[1])];
    let mf = piece_model(real, &face);
    let Some(df) = mf.direct(&mf.root, &da.zt) else {
        return false;
    };
    let (pa, pb) = (piece_model(real, &a.c).root, piece_model(real, &b.c).root);
    nested(&df, &mf.root, da, &pa) && nested(&df, &mf.root, db, &pb)
}
