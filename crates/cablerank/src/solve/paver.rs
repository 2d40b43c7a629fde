//! The depth-first paver: subdivide a box until each piece is decided, knowing nothing of
//! what is proven on a piece.
//!
//! A visit of a box (a parameter box, a pose box, a stretch with the functions still open
//! on it: any `B`) says what was decided there: nothing is left to do ([`Visit::Done`]: the
//! property is proven, or the caller recorded the box as undecided), split it in two
//! ([`Visit::Split`]: the halves must cover the box), or end the whole paving with an
//! answer ([`Visit::Stop`]: a counter-example, a budget). The boxes waiting are kept in a
//! stack, so the first half and everything below it is visited before the second half:
//! the pieces are visited left to right when the first half is the left one, and the first
//! piece where something is found is the leftmost.
//!
//! The paver only keeps the books: every point of the root box lies in a box that was
//! visited (its verdict is the caller's) or in one still waiting when the paving stopped
//! ([`Paving::waiting`]). Budgets are the caller's: the visit gets the number of boxes
//! waiting, so that a budget can count the work still queued. May depend on: nothing.

/// What the visit of one box decided.
#[derive(Debug, Clone, PartialEq)]
pub enum Visit<B, E> {
    /// Nothing more to do with this box.
    Done,
    /// Visit these boxes, which cover the one visited: the first (and every box it is
    /// split into) before the second.
    Split(B, B),
    /// End the paving with this answer.
    Stop(E),
}

/// The end of a paving.
#[derive(Debug, Clone, PartialEq)]
pub struct Paving<B, E> {
    /// The answer of the visit that stopped the paving, if one did.
    pub stopped: Option<E>,
    /// The boxes still waiting when it stopped (empty when it ran to the end), the next one
    /// to visit last.
    pub waiting: Vec<B>,
    /// The boxes visited.
    pub visits: usize,
}

/// Pave `root` depth first: `visit(b, waiting)` decides box `b` when `waiting` boxes are
/// still queued. Runs until no box is left or a visit stops it.
pub fn pave<B, E, F>(root: B, mut visit: F) -> Paving<B, E>
where
    F: FnMut(B, usize) -> Visit<B, E>,
{
    let mut stack = vec![root];
    let mut visits = 0usize;
    while let Some(b) = stack.pop() {
        visits += 1;
        match visit(b, stack.len()) {
            Visit::Done => {}
            Visit::Split(first, second) => {
                stack.push(second);
                stack.push(first);
            }
            Visit::Stop(e) => {
                return Paving {
                    stopped: Some(e),
                    waiting: stack,
                    visits,
                }
            }
        }
    }
    Paving {
        stopped: None,
        waiting: stack,
        visits,
    }
}

/// A box of `N` parameter ranges `(lo, hi)`.
pub type Ranges<const N: usize> = [(f64, f64); N];

/// The two halves of a box of `N` parameter ranges, split at `m` in coordinate `k`: the
/// lower half first.
pub fn halves<const N: usize>(b: Ranges<N>, k: usize, m: f64) -> (Ranges<N>, Ranges<N>) {
    let (mut lo, mut hi) = (b, b);
    lo[k].1 = m;
    hi[k].0 = m;
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The pieces of [0, 1] narrower than 1/8 that meet `x`, found left to right.
    fn pieces(x: &[f64]) -> Vec<(f64, f64)> {
        let mut out = vec![];
        let p: Paving<(f64, f64), ()> = pave((0.0, 1.0), |(a, b), _| {
            if !x.iter().any(|&v| a <= v && v <= b) {
                Visit::Done
            } else if b - a <= 0.125 {
                out.push((a, b));
                Visit::Done
            } else {
                let m = 0.5 * (a + b);
                Visit::Split((a, m), (m, b))
            }
        });
        assert!(p.stopped.is_none() && p.waiting.is_empty());
        out
    }

    #[test]
    fn pieces_come_left_to_right_and_cover_the_points() {
        let x = [0.9, 0.1, 0.55];
        let p = pieces(&x);
        assert!(p.windows(2).all(|w| w[0].1 <= w[1].0), "{p:?}");
        for v in x {
            assert!(p.iter().any(|&(a, b)| a <= v && v <= b), "{v}: {p:?}");
        }
    }

    #[test]
    fn a_stop_returns_the_boxes_still_waiting() {
        // Stop at the first box narrower than 1/4: the leftmost; its right neighbour and
        // the right half of the root wait.
        let p = pave((0.0, 1.0), |(a, b): (f64, f64), waiting| {
            if b - a < 0.3 {
                Visit::Stop((a, b, waiting))
            } else {
                let m = 0.5 * (a + b);
                Visit::Split((a, m), (m, b))
            }
        });
        assert_eq!(p.stopped, Some((0.0, 0.25, 2)));
        assert_eq!(p.waiting, vec![(0.5, 1.0), (0.25, 0.5)]);
        assert_eq!(p.visits, 3);
        assert_eq!(
            halves([(0.0, 1.0), (2.0, 4.0)], 1, 3.0).1,
            [(0.0, 1.0), (3.0, 4.0)]
        );
    }
}
