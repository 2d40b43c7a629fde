//! The certified workspace of each cable configuration (SPEC section 9): a region of
//! positions at a fixed orientation (a horizontal rectangle at height `z`, or a box) is
//! paved into cells, and each cell is certified, for each CC, **inside** (the CC is valid at
//! every point of the cell), **outside** (invalid at every point) or **boundary** (neither
//! proven; only cells no larger than the resolution stay boundary).
//!
//! Method.
//! 1. Each CC's determinants `det M_S` and `det M_S^(i)` are expanded once, exactly, around
//!    the centre of the region ([`cc_polynomials`](crate::statics::cc_polynomials); SPEC section 1: at constant orientation
//!    they are polynomials of the position). One expansion serves every cell: on a cell,
//!    the Taylor form at the cell's centre ([`TaylorForm`]) encloses each determinant.
//! 2. A position is *admissible* when the core accepts it as a pose: within the frame (the
//!    anchors' horizontal box, below the highest anchor) and suspended (every attachment
//!    below its anchor). These are linear in the position, decided exactly per cell; a CC
//!    is valid only at admissible positions.
//! 3. The cell test ([`cell_verdict`]) is a function of the CC's validity conditions only:
//!    valid at `c` means `det M_S(c) != 0` and every `det M_S^(i)(c)` of the sign of
//!    `det M_S(c)` (`tau_i = rho_i det M_S^(i) / det M_S`). *Inside*: every determinant
//!    proven of one common sign on the whole cell. *Outside*: two of the seven
//!    determinants proven of opposite signs on the whole cell (then at every point they
//!    cannot both share the sign of `det M_S`, even where `det M_S` changes sign inside the
//!    cell), or no admissible point in the cell. Otherwise the cell is bisected along its
//!    widest side until it is no larger than the resolution. A sign proven on a cell holds
//!    on its sub-cells: they evaluate only the determinants still open (`cell::Signs`),
//!    each first in floating point (a float range surely containing 0 means an interval
//!    range containing 0: no interval evaluation), and stop at the first opposite pair.
//!    With tension limits (SPEC section 1) valid also needs `tau_min,i <= tau_i <= tau_max,i`:
//!    on a cell where `det M_S` has a proven sign, `tau_i = rho_i det M_S^(i) / det M_S` is
//!    enclosed from the determinants' ranges and `rho_i = |c + R B_i - a_i|` over the cell.
//!    *Inside* needs every tension proven within its limits as well; one tension proven
//!    below its minimum (or above its maximum) on the whole cell makes it *outside*.
//! 4. Per cell, for each CC inside on it, a certified lower bound of the index over the
//!    cell (SPEC section 3, the minimum over the cell of the distance to the nearest zero
//!    set): a `delta` (the largest the method proves) such that no determinant vanishes within distance `delta` of the cell
//!    ([`TaylorForm::zero_free_neighbourhood`]), capped at `R_max`; with tension limits,
//!    also such that every tension is proven strictly within its limits on the cell grown by
//!    `delta` (the largest such `delta` by bisection on that proven verdict,
//!    [`crate::solve::threshold`]). The best CC of a cell is
//!    the one with the largest such bound. Cells where a CC is inside are split down to
//!    `max_cell` so that the index has a useful granularity; a bound is computed once on the
//!    first cell no wider than `max_cell` where its CC is inside and kept by the sub-cells
//!    (a lower bound of the minimum over a cell holds on each part of it). Only the best
//!    CC's bound is reported, so a CC with a zero proven nearer to the cell than another
//!    inside CC's bound gets the trivial bound 0 instead (`Prepared::index_bounds`): the
//!    best CC and its bound are those of computing every bound.
//! 5. Measures: every cell is a float box and the cells partition the region exactly (the
//!    bisection points are shared by both halves), so the inside area (volume) is enclosed
//!    by sums of the cells' areas with outward rounding: `inside <= true <= inside +
//!    boundary + not_computed`.
//!
//! Cells are processed in blocks (a coarse grid of the region), the blocks in parallel
//! (rayon), each block depth first, so the result is the same whatever the number of
//! threads or the split of the blocks between processes ([`workspace_blocks`]). A cancel
//! flag or the cell budget leaves the remaining cells `not_computed`, with the reason.
//! May depend on: `interval`, `solve`, `robot`, `statics`.

use super::tilt::{cayley_matrix, half_tan};
use crate::error::{Error, Result};
use crate::interval::{iv, pt, sign, IVec3, Interval};
use crate::robot::Robot;
use crate::solve::poly::{Fi, FloatExpansion, FloatMonomials, FloatTaylor};
use crate::solve::{
    halves, pave, threshold, Monomials, MonotoneOptions, Proven, TaylorForm, Visit,
};
use crate::statics::{
    cc_polynomials_matrix, cc_tensions, check_cc, combinations, geometry_over, rotated_attachments,
    rotated_attachments_matrix, Pose, PoseGeometry, Rotation, Status,
};
use rayon::prelude::*;
use std::convert::Infallible;
use std::ops::Range;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

mod cell;
use cell::{Admissible, FormSet, Local, Signs, Tilt};

/// Default resolution: boundary cells are at most this wide, m.
pub const DEFAULT_RESOLUTION: f64 = 0.01;
/// Default cell budget (cells examined, all blocks together).
pub const DEFAULT_MAX_CELLS: usize = 20_000_000;
/// Default number of `max_cell` per longest side of the region: a slice, a box (coarser:
/// the index bounds of a box are computed on as many cells as a slice's, not 128 times more).
pub const DEFAULT_CELLS_PER_SIDE: f64 = 128.0;
pub const DEFAULT_CELLS_PER_SIDE_3D: f64 = 48.0;
/// With a tilt, a cell no wider than this many resolutions that the whole box of
/// orientations leaves open is decided by splitting the orientations, in at most
/// `TILT_REFINE_BOXES` boxes per CC.
const TILT_REFINE_CELLS: f64 = 1.0;
const TILT_REFINE_BOXES: usize = 16;
/// Blocks per longest side of the region (the unit of parallel work and of progress).
const BLOCKS_PER_SIDE: f64 = 16.0;

/// A region of positions of `C` (world frame, m): the box `[lo, hi]`; `lo[2] = hi[2]` is a
/// horizontal rectangle (a slice).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Region {
    pub lo: [f64; 3],
    pub hi: [f64; 3],
}

impl Region {
    /// A region, checked: finite bounds, `lo < hi` in x and y, `lo <= hi` in z. Errors name
    /// the coordinate (`x`, `y`, `z`).
    pub fn new(lo: [f64; 3], hi: [f64; 3]) -> Result<Region> {
        for k in 0..3 {
            let name = ["x", "y", "z"][k];
            if !(lo[k].is_finite() && hi[k].is_finite()) {
                return Err(Error::argument(
                    name,
                    format!(
                        "expected finite bounds in metres, found {}:{}",
                        lo[k], hi[k]
                    ),
                ));
            }
            let ok = if k < 2 { lo[k] < hi[k] } else { lo[k] <= hi[k] };
            if !ok {
                return Err(Error::argument(
                    name,
                    format!(
                        "expected lo < hi{}, found {}:{}",
                        if k == 2 { " (or one value)" } else { "" },
                        lo[k],
                        hi[k]
                    ),
                ));
            }
        }
        Ok(Region { lo, hi })
    }

    /// 2 for a slice, 3 for a box.
    pub fn dims(&self) -> usize {
        if self.lo[2] == self.hi[2] {
            2
        } else {
            3
        }
    }

    /// The longest side, m.
    pub fn longest_side(&self) -> f64 {
        (0..self.dims())
            .map(|k| self.hi[k] - self.lo[k])
            .fold(0.0, f64::max)
    }

    /// Area (slice, m^2) or volume (box, m^3), enclosed.
    pub fn measure(&self) -> Interval {
        cell_measure(&Cell {
            lo: self.lo,
            hi: self.hi,
        })
    }
}

/// Options of the workspace paving.
#[derive(Debug, Clone, Copy)]
pub struct WorkspaceOptions {
    /// Boundary cells are at most this wide (every side), m. Default 0.01.
    pub resolution: f64,
    /// Cells where some CC is inside are split down to this width, for the index's
    /// granularity, m; `None`: the region's longest side / 128 (a slice) or / 48 (a box).
    pub max_cell: Option<f64>,
    /// Budget: cells examined in all. What it leaves open is `not_computed`, with the reason.
    pub max_cells: usize,
    /// Cap of the index's lower bound (`R_max`), m; `None` for the SPEC default.
    pub max_radius: Option<f64>,
    /// Tilt (SPEC section 7), rad: a cell is inside only where the CC is valid for every
    /// orientation within this angle of the nominal one, and the index bound is the
    /// tilt-tolerant one. `None` (or 0): the nominal orientation only.
    pub tilt: Option<f64>,
}

impl Default for WorkspaceOptions {
    fn default() -> Self {
        WorkspaceOptions {
            resolution: DEFAULT_RESOLUTION,
            max_cell: None,
            max_cells: DEFAULT_MAX_CELLS,
            max_radius: None,
            tilt: None,
        }
    }
}

impl WorkspaceOptions {
    /// Check the options; errors name the quantity (`resolution`, `max_cell`, `max_cells`,
    /// `max_radius`, `tilt`).
    pub fn check(&self) -> Result<()> {
        let pos = |v: f64, name: &str| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::argument(
                    name,
                    format!("expected a positive length in metres, found {v}"),
                ))
            }
        };
        pos(self.resolution, "resolution")?;
        if let Some(m) = self.max_cell {
            pos(m, "max_cell")?;
        }
        if let Some(r) = self.max_radius {
            pos(r, "max_radius")?;
        }
        if self.max_cells == 0 {
            return Err(Error::argument(
                "max_cells",
                "expected a positive number of cells, found 0",
            ));
        }
        if let Some(t) = self.tilt {
            super::tilt::check_theta(t)?;
        }
        Ok(())
    }
}

/// The certified status of a CC on a cell (the discriminant is the code of array outputs).
#[repr(u8)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CellStatus {
    /// Valid at every point of the cell (proven).
    Inside = 0,
    /// Invalid at every point of the cell (proven).
    Outside = 1,
    /// Neither proven; the cell is no larger than the resolution.
    Boundary = 2,
    /// Not examined: the run was cancelled or the cell budget ran out first.
    NotComputed = 3,
}

impl CellStatus {
    pub fn as_str(&self) -> &'static str {
        match self {
            CellStatus::Inside => "inside",
            CellStatus::Outside => "outside",
            CellStatus::Boundary => "boundary",
            CellStatus::NotComputed => "not_computed",
        }
    }

    /// One letter for tables: `i`, `o`, `b`, `n`.
    pub fn letter(&self) -> char {
        ['i', 'o', 'b', 'n'][*self as usize]
    }

    /// Code of array outputs: 0 inside, 1 outside, 2 boundary, 3 not_computed.
    pub fn code(&self) -> u8 {
        *self as u8
    }
}

/// A cell: the box `[lo, hi]` (m, world frame; `lo[2] = hi[2]` in a slice).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell {
    pub lo: [f64; 3],
    pub hi: [f64; 3],
}

impl Cell {
    /// The widest side, m.
    pub fn width(&self) -> f64 {
        (0..3).map(|k| self.hi[k] - self.lo[k]).fold(0.0, f64::max)
    }

    /// Whether the point lies in the (closed) cell.
    pub fn contains(&self, p: [f64; 3]) -> bool {
        (0..3).all(|k| self.lo[k] <= p[k] && p[k] <= self.hi[k])
    }
}

/// Area (or volume) of a cell, enclosed: the product of its non-zero sides.
fn cell_measure(c: &Cell) -> Interval {
    let mut m = pt(1.0);
    for k in 0..3 {
        if c.hi[k] > c.lo[k] {
            m *= pt(c.hi[k]) - pt(c.lo[k]);
        }
    }
    m
}

/// The area (volume) enclosure of one CC's workspace, m^2 (m^3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measure {
    /// Proven lower bound: the sum of the inside cells (rounded down).
    pub inside: f64,
    /// The sum of the boundary cells (rounded up).
    pub boundary: f64,
    /// The sum of the cells not computed (rounded up).
    pub not_computed: f64,
    /// Proven upper bound: inside + boundary + not computed (rounded up).
    pub upper: f64,
    /// The sum of the outside cells (rounded down).
    pub outside: f64,
}

/// The workspace of the CCs over a region.
#[derive(Debug, Clone)]
pub struct WorkspaceResult {
    pub region: Region,
    pub rotation: Rotation,
    pub resolution: f64,
    pub max_cell: f64,
    /// The index's cap `R_max`, m.
    pub max_radius: f64,
    /// The tilt, rad (0: the nominal orientation only).
    pub tilt: f64,
    /// The CCs, cables numbered from 1.
    pub ccs: Vec<Vec<usize>>,
    /// The cells, in block order, each block depth first.
    pub cells: Vec<Cell>,
    /// `status[k * ccs.len() + j]`: CC `j` on cell `k`.
    pub status: Vec<CellStatus>,
    /// Per cell, the CC (position in `ccs`) with the largest certified lower bound of the
    /// index over the cell, among the CCs inside on it.
    pub best: Vec<Option<usize>>,
    /// That lower bound, m (NaN where no CC is inside).
    pub index_lo: Vec<f64>,
    /// Per CC, its area (slice) or volume (box) enclosure.
    pub measures: Vec<Measure>,
    /// The region's area or volume (enclosure's upper bound).
    pub region_measure: f64,
    /// Cells examined.
    pub examined: usize,
    /// True when cancelled (some cells `not_computed`).
    pub cancelled: bool,
    /// Why some cells are `not_computed` (cancelled, budget), if any.
    pub incomplete: Option<String>,
}

impl WorkspaceResult {
    /// Status of CC `j` on cell `k`.
    pub fn cell_status(&self, k: usize, j: usize) -> CellStatus {
        self.status[k * self.ccs.len() + j]
    }

    /// Whether every cell is computed.
    pub fn complete(&self) -> bool {
        self.incomplete.is_none()
    }
}

/// The verdict of a CC on a cell, from enclosures of its determinants on the cell:
/// `Some(true)` valid everywhere on the cell (every determinant proven of the sign of
/// `det M_S`), `Some(false)` invalid everywhere (two determinants proven of opposite
/// signs), `None` when neither is proven. The admissibility of the cell is not part of it.
pub fn cell_verdict(singularity: Interval, tensions: &[Interval]) -> Option<bool> {
    let sd = sign(singularity);
    let signs: Vec<Option<i8>> = tensions.iter().map(|t| sign(*t)).collect();
    if let Some(s) = sd {
        if signs.iter().all(|t| *t == Some(s)) {
            return Some(true);
        }
    }
    // At every point, valid needs all seven signs equal; two proven opposite signs on the
    // whole cell make that impossible at every point of it.
    let all = signs.iter().copied().chain(std::iter::once(sd));
    let (mut pos, mut neg) = (false, false);
    for s in all.flatten() {
        pos |= s > 0;
        neg |= s < 0;
    }
    if pos && neg {
        Some(false)
    } else {
        None
    }
}

/// What the paving needs of a robot: the CCs' Taylor forms around the region's centre and
/// the admissibility data.
struct Prepared<'a> {
    robot: &'a Robot,
    ccs: &'a [Vec<usize>],
    /// The forms at the nominal orientation, around the region's centre.
    nominal: FormSet,
    /// With a tilt: the orientations' enclosure.
    tilt: Option<Tilt>,
    frame_lo: [f64; 2],
    frame_hi: [f64; 3],
    /// Per cable: `(R B_i)_z - a_z` enclosed (suspended iff `c_z + this < 0`).
    lift: Vec<Interval>,
    rmax: f64,
    resolution: f64,
    max_cell: f64,
    dims: usize,
}

impl Prepared<'_> {
    /// Certified lower bound of the index of CC `j` over the cell (the tilt-tolerant one with
    /// a tilt), for a CC inside on it; `local` is the cell in the nominal forms' coordinates.
    fn index_lower_bound(&self, j: usize, cell: &Cell, local: Option<&Local>) -> f64 {
        match &self.tilt {
            Some(t) => t.index_lower_bound(self.robot, &self.ccs[j], cell, self.rmax),
            None => {
                let l = match local {
                    Some(l) => l,
                    None => &self.nominal.local(cell),
                };
                self.nominal.index_lower_bound(j, l, self.rmax)
            }
        }
    }

    /// Admissibility of the cell with the attachments' heights `lift` (nominal, or enclosing
    /// every orientation of the tilt).
    fn admissible(&self, c: &Cell, lift: &[Interval]) -> Admissible {
        let mut all = true;
        for k in 0..2 {
            if c.hi[k] < self.frame_lo[k] || c.lo[k] > self.frame_hi[k] {
                return Admissible::None;
            }
            all &= c.lo[k] >= self.frame_lo[k] && c.hi[k] <= self.frame_hi[k];
        }
        if c.lo[2] >= self.frame_hi[2] {
            return Admissible::None;
        }
        all &= c.hi[2] < self.frame_hi[2];
        for l in lift {
            // Proof: d_z = c_z + (R B_i)_z - a_z, increasing in c_z.
            if (pt(c.lo[2]) + *l).inf() >= 0.0 {
                return Admissible::None;
            }
            all &= (pt(c.hi[2]) + *l).sup() < 0.0;
        }
        if all {
            Admissible::All
        } else {
            Admissible::Some
        }
    }
}

/// The leaves of one block.
#[derive(Default)]
struct Leaves {
    cells: Vec<Cell>,
    status: Vec<CellStatus>,
    best: Vec<Option<usize>>,
    index_lo: Vec<f64>,
}

/// Stop reasons shared by the blocks.
struct Stop<'a> {
    cancel: &'a AtomicBool,
    examined: AtomicUsize,
    max_cells: usize,
    budget_hit: AtomicBool,
}

impl Stop<'_> {
    fn stopped(&self) -> bool {
        self.cancel.load(Ordering::Relaxed) || self.budget_hit.load(Ordering::Relaxed)
    }
}

const UNKNOWN: u8 = 255;

fn pave_block(p: &Prepared, block: Cell, nccs: usize, stop: &Stop) -> Leaves {
    let mut out = Leaves::default();
    // Per cell: the statuses decided so far (UNKNOWN: open), the index bounds computed
    // so far (NaN: not yet; a bound over a cell holds on each of its sub-cells) and the
    // signs of the open CCs' determinants proven so far (they hold on the sub-cells too).
    type Item = (Cell, Vec<u8>, Vec<f64>, Vec<Signs>);
    let root: Item = (
        block,
        vec![UNKNOWN; nccs],
        vec![f64::NAN; nccs],
        vec![Signs::default(); nccs],
    );
    pave(
        root,
        |(cell, mut st, mut idx, mut signs), _| -> Visit<Item, Infallible> {
            if stop.stopped() {
                emit(p, &mut out, cell, &st, &mut idx, CellStatus::NotComputed);
                return Visit::Done;
            }
            if stop.examined.fetch_add(1, Ordering::Relaxed) >= stop.max_cells {
                stop.budget_hit.store(true, Ordering::Relaxed);
                emit(p, &mut out, cell, &st, &mut idx, CellStatus::NotComputed);
                return Visit::Done;
            }
            let adm = p.admissible(&cell, &p.lift);
            let local = p.nominal.local(&cell);
            // With a tilt: inside (and outside, when proven for every orientation) from the
            // statics over the cell and the orientations; outside also from the nominal
            // orientation (invalid there at every point, so for some orientation of the tilt).
            let tilted = p.tilt.as_ref().and_then(|t| {
                (p.admissible(&cell, &t.lift) == Admissible::All && st.contains(&UNKNOWN))
                    .then(|| t.geometry(p.robot, &cell, 0.0))
                    .flatten()
            });
            for (j, s) in st.iter_mut().enumerate() {
                if *s != UNKNOWN {
                    continue;
                }
                if adm == Admissible::None {
                    *s = CellStatus::Outside as u8;
                    continue;
                }
                let nominal = p.nominal.verdict_with(j, &local, &mut signs[j]);
                let verdict = match (&p.tilt, &tilted) {
                    (None, _) => nominal.filter(|&v| !v || adm == Admissible::All),
                    (Some(_), _) if nominal == Some(false) => nominal,
                    (Some(_), None) => None,
                    (Some(t), Some(g)) => match cc_tensions(g, &p.ccs[j]).status {
                        Status::Valid => Some(true),
                        Status::Invalid => Some(false),
                        // Near the band where the rotations decide, split the orientations.
                        Status::Undecided if cell.width() <= TILT_REFINE_CELLS * p.resolution => {
                            t.refine(p.robot, &p.ccs[j], &cell, TILT_REFINE_BOXES)
                        }
                        Status::Undecided => None,
                    },
                };
                match verdict {
                    Some(false) => *s = CellStatus::Outside as u8,
                    Some(true) => *s = CellStatus::Inside as u8,
                    None => {}
                }
            }
            let width = cell.width();
            if width <= p.max_cell {
                // The index bounds of the CCs inside, once per cell of the index's granularity.
                p.index_bounds(&cell, &local, &st, &mut idx, &signs);
            }
            let open = st.contains(&UNKNOWN);
            let inside = st.contains(&(CellStatus::Inside as u8));
            if (open && width > p.resolution) || (inside && width > p.max_cell) {
                let (a, b) = bisect(&cell, p.dims);
                // Depth first, the lower half first in the output.
                Visit::Split(
                    (a, st.clone(), idx.clone(), signs.clone()),
                    (b, st, idx, signs),
                )
            } else {
                emit(p, &mut out, cell, &st, &mut idx, CellStatus::Boundary);
                Visit::Done
            }
        },
    );
    out
}

/// Record a leaf: the open statuses become `open_as`; the best CC among the inside ones.
fn emit(
    p: &Prepared,
    out: &mut Leaves,
    cell: Cell,
    st: &[u8],
    idx: &mut [f64],
    open_as: CellStatus,
) {
    let mut best: Option<(usize, f64)> = None;
    let mut local = None;
    for j in 0..st.len() {
        if st[j] != CellStatus::Inside as u8 {
            continue;
        }
        if idx[j].is_nan() {
            let l = local.get_or_insert_with(|| p.nominal.local(&cell));
            idx[j] = p.index_lower_bound(j, &cell, Some(l));
        }
        if best.map(|b| idx[j] > b.1).unwrap_or(true) {
            best = Some((j, idx[j]));
        }
    }
    out.cells.push(cell);
    out.status.extend(st.iter().map(|&s| match s {
        0 => CellStatus::Inside,
        1 => CellStatus::Outside,
        _ => open_as,
    }));
    out.best.push(best.map(|b| b.0));
    out.index_lo.push(best.map(|b| b.1).unwrap_or(f64::NAN));
}

/// Halve the cell across its widest side (among the first `dims` coordinates).
fn bisect(c: &Cell, dims: usize) -> (Cell, Cell) {
    let k = (0..dims)
        .max_by(|&a, &b| (c.hi[a] - c.lo[a]).total_cmp(&(c.hi[b] - c.lo[b])))
        .expect("a dimension");
    let mid = 0.5 * (c.lo[k] + c.hi[k]);
    let (mut a, mut b) = (*c, *c);
    a.hi[k] = mid;
    b.lo[k] = mid;
    (a, b)
}

/// The blocks of a region (the coarse grid the paving starts from), in order: x fastest,
/// then y, then z. Each block is a unit of parallel work; split them between processes
/// with [`workspace_range`] and join with [`WorkspaceResult::join`].
pub fn workspace_blocks(region: &Region) -> Vec<Cell> {
    let dims = region.dims();
    let side = region.longest_side() / BLOCKS_PER_SIDE;
    let n: [usize; 3] = std::array::from_fn(|k| {
        if k < dims {
            (((region.hi[k] - region.lo[k]) / side).ceil() as usize).max(1)
        } else {
            1
        }
    });
    let at = |k: usize, i: usize| {
        if i == 0 {
            region.lo[k]
        } else if i == n[k] {
            region.hi[k]
        } else {
            region.lo[k] + (region.hi[k] - region.lo[k]) * (i as f64) / (n[k] as f64)
        }
    };
    let mut out = Vec::with_capacity(n[0] * n[1] * n[2]);
    for iz in 0..n[2] {
        for iy in 0..n[1] {
            for ix in 0..n[0] {
                let i = [ix, iy, iz];
                out.push(Cell {
                    lo: std::array::from_fn(|k| at(k, i[k])),
                    hi: std::array::from_fn(|k| at(k, i[k] + 1)),
                });
            }
        }
    }
    out
}

/// The CCs of a query: the given ones (checked, sorted) or every 6-cable configuration.
pub fn workspace_ccs(robot: &Robot, ccs: Option<&[Vec<usize>]>) -> Result<Vec<Vec<usize>>> {
    match ccs {
        Some(list) => {
            if list.is_empty() {
                return Err(Error::argument("ccs", "expected at least one CC"));
            }
            list.iter().map(|c| check_cc(robot, c, "ccs")).collect()
        }
        None => Ok(combinations(robot.num_cables(), 6)
            .into_iter()
            .map(|c| c.into_iter().map(|i| i + 1).collect())
            .collect()),
    }
}

/// The workspace of the CCs `ccs` (cables from 1; `None`: every CC) over `region` at
/// `rotation`; see [`workspace_range`].
pub fn workspace(
    robot: &Robot,
    region: &Region,
    rotation: &Rotation,
    ccs: Option<&[Vec<usize>]>,
    opts: &WorkspaceOptions,
    progress: &(dyn Fn(usize) + Sync),
    cancel: &AtomicBool,
) -> Result<WorkspaceResult> {
    let n = workspace_blocks(region).len();
    workspace_range(robot, region, rotation, ccs, opts, 0..n, progress, cancel)
}

/// The workspace over the blocks `range` of [`workspace_blocks`], blocks in parallel on
/// all cores (rayon's global pool). `progress(n)` is called each time `n` more blocks are
/// done. When `cancel` becomes true the cells not yet examined are `not_computed`, the
/// CCs already decided on them keep their status, and `cancelled` is set. Errors only for
/// bad options, region or CCs.
#[allow(clippy::too_many_arguments)]
pub fn workspace_range(
    robot: &Robot,
    region: &Region,
    rotation: &Rotation,
    ccs: Option<&[Vec<usize>]>,
    opts: &WorkspaceOptions,
    range: Range<usize>,
    progress: &(dyn Fn(usize) + Sync),
    cancel: &AtomicBool,
) -> Result<WorkspaceResult> {
    let region = Region::new(region.lo, region.hi)?;
    opts.check()?;
    let ccs = workspace_ccs(robot, ccs)?;
    let blocks = workspace_blocks(&region);
    if range.start > range.end || range.end > blocks.len() {
        return Err(Error::argument(
            "range",
            format!(
                "expected a range of blocks within 0..{}, found {range:?}",
                blocks.len()
            ),
        ));
    }
    let c0: [f64; 3] = std::array::from_fn(|k| 0.5 * (region.lo[k] + region.hi[k]));
    let nominal = FormSet::new(robot, &rotation.matrix(), c0, &ccs);
    let pose_for_messages = Pose::with_rotation(c0, *rotation)?;
    let tilt = opts.tilt.filter(|&t| t > 0.0).map(|theta| {
        let q = iv(-half_tan(theta).sup(), half_tan(theta).sup());
        let rot = cayley_matrix(&[q, q, q], &rotation.matrix());
        let lift = robot
            .cables()
            .iter()
            .zip(rotated_attachments_matrix(robot, &rot))
            .map(|(c, b)| b[2] - pt(c.anchor[2]))
            .collect();
        Tilt {
            rot,
            lift,
            pose: pose_for_messages,
            r0: rotation.matrix(),
            qmax: half_tan(theta).sup(),
            qmax2: half_tan(theta).sqr(),
        }
    });
    let (alo, ahi) = robot.anchor_bounds();
    let rb = rotated_attachments(robot, rotation);
    let lift = robot
        .cables()
        .iter()
        .zip(&rb)
        .map(|(c, b)| b[2] - pt(c.anchor[2]))
        .collect();
    let max_cell = opts
        .max_cell
        .unwrap_or(
            region.longest_side()
                / if region.dims() == 2 {
                    DEFAULT_CELLS_PER_SIDE
                } else {
                    DEFAULT_CELLS_PER_SIDE_3D
                },
        )
        .max(opts.resolution);
    let rmax = opts
        .max_radius
        .unwrap_or_else(|| robot.default_max_radius());
    let p = Prepared {
        robot,
        ccs: &ccs,
        nominal,
        tilt,
        frame_lo: [alo[0], alo[1]],
        frame_hi: ahi,
        lift,
        rmax,
        resolution: opts.resolution,
        max_cell,
        dims: region.dims(),
    };
    let stop = Stop {
        cancel,
        examined: AtomicUsize::new(0),
        max_cells: opts.max_cells,
        budget_hit: AtomicBool::new(false),
    };
    let nccs = ccs.len();
    let parts: Vec<Leaves> = blocks[range]
        .par_iter()
        .map(|b| {
            let l = pave_block(&p, *b, nccs, &stop);
            progress(1);
            l
        })
        .collect();
    let mut all = Leaves::default();
    for l in parts {
        all.cells.extend(l.cells);
        all.status.extend(l.status);
        all.best.extend(l.best);
        all.index_lo.extend(l.index_lo);
    }
    let cancelled = cancel.load(Ordering::Relaxed);
    let incomplete = if cancelled {
        Some("cancelled: the cells not yet examined are not_computed".to_string())
    } else if stop.budget_hit.load(Ordering::Relaxed) {
        Some(format!(
            "cell budget of {} exhausted: the cells not yet examined are not_computed",
            opts.max_cells
        ))
    } else {
        None
    };
    let mut r = WorkspaceResult {
        region,
        rotation: *rotation,
        resolution: opts.resolution,
        max_cell,
        max_radius: rmax,
        tilt: opts.tilt.unwrap_or(0.0),
        ccs,
        cells: all.cells,
        status: all.status,
        best: all.best,
        index_lo: all.index_lo,
        measures: vec![],
        region_measure: region.measure().sup(),
        examined: stop.examined.load(Ordering::Relaxed).min(opts.max_cells),
        cancelled,
        incomplete,
    };
    r.measures = measures(&r);
    Ok(r)
}

/// Per CC, the enclosure of its area (volume) from the cells, in cell order.
fn measures(r: &WorkspaceResult) -> Vec<Measure> {
    let n = r.ccs.len();
    let zero = pt(0.0);
    let mut acc = vec![[zero; 4]; n];
    for (k, c) in r.cells.iter().enumerate() {
        let a = cell_measure(c);
        for (j, s) in r.status[k * n..(k + 1) * n].iter().enumerate() {
            acc[j][*s as usize] += a;
        }
    }
    acc.iter()
        .map(|a| Measure {
            inside: a[0].inf().max(0.0),
            outside: a[1].inf().max(0.0),
            boundary: a[2].sup(),
            not_computed: a[3].sup(),
            upper: (a[0] + a[2] + a[3]).sup(),
        })
        .collect()
}

impl WorkspaceResult {
    /// Join the results of consecutive block ranges of one query (as split between
    /// processes), in order: the same result as one run over all the blocks.
    pub fn join(parts: Vec<WorkspaceResult>) -> Result<WorkspaceResult> {
        let mut it = parts.into_iter();
        let mut r = it
            .next()
            .ok_or_else(|| Error::argument("parts", "expected at least one part"))?;
        for p in it {
            if p.ccs != r.ccs || p.region != r.region {
                return Err(Error::argument(
                    "parts",
                    "the parts are of different queries (CCs or region differ)",
                ));
            }
            r.cells.extend(p.cells);
            r.status.extend(p.status);
            r.best.extend(p.best);
            r.index_lo.extend(p.index_lo);
            r.examined += p.examined;
            r.cancelled |= p.cancelled;
            if r.incomplete.is_none() {
                r.incomplete = p.incomplete;
            }
        }
        r.measures = measures(&r);
        Ok(r)
    }
}

/// The interval `[lo, hi]` of an enclosure, for callers that need one.
pub fn measure_interval(m: &Measure) -> Interval {
    iv(m.inside, m.upper)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn verdict_rules() {
        let p = iv(1.0, 2.0);
        let n = iv(-2.0, -1.0);
        let z = iv(-1.0, 1.0);
        assert_eq!(cell_verdict(p, &[p, p]), Some(true));
        assert_eq!(cell_verdict(n, &[n, n]), Some(true));
        assert_eq!(cell_verdict(p, &[p, n]), Some(false));
        // det M_S changes sign, but two tensions are of opposite signs: invalid everywhere.
        assert_eq!(cell_verdict(z, &[p, n]), Some(false));
        // det M_S changes sign, the tensions agree: valid on one side only.
        assert_eq!(cell_verdict(z, &[p, p]), None);
        assert_eq!(cell_verdict(p, &[p, z]), None);
    }

    #[test]
    fn inherited_signs_give_the_cell_verdict() {
        // Every combination of the seven signs (+, -, open): the verdict of the known signs
        // is cell_verdict's on ranges of those signs.
        let ranges = [iv(1.0, 2.0), iv(-2.0, -1.0), iv(-1.0, 1.0)];
        for code in 0..3usize.pow(7) {
            let mut signs = Signs::default();
            let mut r = [pt(0.0); 7];
            let mut c = code;
            for (k, rk) in r.iter_mut().enumerate() {
                *rk = ranges[c % 3];
                if let Some(s) = sign(*rk) {
                    signs.set(k, s);
                }
                assert_eq!(signs.of(k), sign(*rk));
                c /= 3;
            }
            assert_eq!(signs.verdict(), cell_verdict(r[6], &r[..6]), "{code}");
        }
    }

    #[test]
    fn bisection_partitions_exactly() {
        let c = Cell {
            lo: [0.1, -0.3, 2.0],
            hi: [0.7, 0.2, 2.0],
        };
        let (a, b) = bisect(&c, 2);
        assert_eq!(a.hi[0], b.lo[0]);
        assert_eq!((a.lo, b.hi), (c.lo, c.hi));
        let m = cell_measure(&a) + cell_measure(&b);
        assert!(m.contains(0.6 * 0.5));
    }
}
