//! The robustness map: criterion 1 over a grid of positions at constant orientation. At
//! every grid point, what [`rank`](crate::criteria::rank) with `index_only: true` computes
//! there: how many CCs are valid, which one has the best certified index, and that index's
//! enclosure `[lo, hi]`. The CCs' determinants are expanded once, around the grid's centre,
//! and shifted to each point ([`SharedExpansions`]): the same polynomials (SPEC section 1),
//! so each point's enclosures are certified like `rank`'s and agree with them to the
//! tolerance (their last bits may differ: the coefficients are enclosed along another route).
//!
//! Each point carries its status: `ok` (the best CC's index is certified and no CC is
//! undecided), `undecided` (with the reason: an undecided CC, an index not certified),
//! `no_valid_cc`, `outside` (the core rejects the pose: outside the frame, a cable that
//! would not be suspended; part of a map, not an error) or `not_computed` (the run was
//! cancelled first). The best CC is the one with the largest proven lower bound (the first
//! of `rank`'s order); when its enclosure overlaps another valid CC's, `best_certified`
//! is false: the choice is then not proven.
//!
//! Points are computed in parallel (rayon's global pool, `RAYON_NUM_THREADS`), results in
//! grid order. The CSV layout of a map is here too (written and read back), as the robot's
//! TOML is in `robot`. May depend on: `robot`, `statics`, `solve`, `criteria::reach`.

use crate::criteria::reach::{
    by_decreasing_index, check_rmax, condition_fields, index_distances, polish_kkt, reach_from,
    reach_items, reach_known, CcReach, CondItem, Enclosure, ReachOptions, SharedPolynomials,
    ZeroSetDistance,
};
use crate::error::{Error, Result, Source};
use crate::robot::Robot;
use crate::solve::Field3;
use crate::statics::{
    cc_polynomials, combinations, configurations, CcPolynomials, CcTensions, Pose, Rotation, Status,
};
use rayon::prelude::*;
use std::ops::Range;
use std::sync::atomic::{AtomicBool, Ordering};

/// One axis of a grid: `(lo, hi, n)`, `n` equally spaced values from `lo` to `hi` (m);
/// `n = 1` is the single value `lo` (then `hi` must equal `lo`).
pub type Axis = (f64, f64, usize);

/// A grid of positions of the platform reference point (world frame, m): the product of
/// three axes. `z = (z0, z0, 1)` is a horizontal slice.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub x: Axis,
    pub y: Axis,
    pub z: Axis,
}

fn check_axis(a: Axis, name: &str) -> Result<()> {
    let (lo, hi, n) = a;
    let option = format!("--{name}");
    if !(lo.is_finite() && hi.is_finite()) {
        return Err(Error::argument(
            &option,
            format!("expected finite bounds in metres, found {lo}:{hi}"),
        ));
    }
    if n == 0 {
        return Err(Error::argument(
            &option,
            "expected at least one point, found n = 0",
        ));
    }
    if n == 1 && lo != hi {
        return Err(Error::argument(
            &option,
            format!("one point needs lo = hi, found {lo}:{hi}:1"),
        ));
    }
    if n > 1 && !(lo < hi) {
        return Err(Error::argument(
            &option,
            format!("expected lo < hi, found {lo}:{hi}:{n}"),
        ));
    }
    Ok(())
}

/// Value `i` of an axis: `lo + (hi - lo) * i / (n - 1)`, the ends exactly `lo` and `hi`.
fn axis_value(a: Axis, i: usize) -> f64 {
    let (lo, hi, n) = a;
    if n == 1 || i == 0 {
        lo
    } else if i == n - 1 {
        hi
    } else {
        lo + (hi - lo) * (i as f64) / ((n - 1) as f64)
    }
}

/// Parse an axis from the command line: `lo:hi:n` or a single value `v` (`v:v:1`).
pub fn parse_axis(text: &str, option: &str) -> Result<Axis> {
    let parts: Vec<&str> = text.split(':').map(str::trim).collect();
    let num = |s: &str| s.parse::<f64>().ok().filter(|x| x.is_finite());
    let bad = || {
        Error::argument(option, format!("expected lo:hi:n (metres, metres, number of points, e.g. -6:6:121) or one value, found {text:?}"))
    };
    let a = match parts.as_slice() {
        [v] => {
            let v = num(v).ok_or_else(bad)?;
            (v, v, 1)
        }
        [lo, hi, n] => (
            num(lo).ok_or_else(bad)?,
            num(hi).ok_or_else(bad)?,
            n.parse::<usize>().map_err(|_| bad())?,
        ),
        _ => return Err(bad()),
    };
    check_axis(a, option.trim_start_matches('-'))?;
    Ok(a)
}

impl Grid {
    /// A grid, checked: finite bounds, `lo < hi` for `n > 1`, `lo = hi` for `n = 1`.
    pub fn new(x: Axis, y: Axis, z: Axis) -> Result<Grid> {
        check_axis(x, "x")?;
        check_axis(y, "y")?;
        check_axis(z, "z")?;
        if x.2
            .checked_mul(y.2)
            .and_then(|n| n.checked_mul(z.2))
            .is_none()
        {
            return Err(Error::argument(
                "grid",
                format!(
                    "a grid of {} x {} x {} points is more than this machine can count",
                    x.2, y.2, z.2
                ),
            ));
        }
        Ok(Grid { x, y, z })
    }

    /// `(nz, ny, nx)`, the shape of the map's arrays.
    pub fn shape(&self) -> [usize; 3] {
        [self.z.2, self.y.2, self.x.2]
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.x.2 * self.y.2 * self.z.2
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The values along each axis.
    pub fn values(&self) -> [Vec<f64>; 3] {
        [self.x, self.y, self.z].map(|a| (0..a.2).map(|i| axis_value(a, i)).collect())
    }

    /// Point `k` in grid order: x varies fastest, then y, then z
    /// (`k = (iz * ny + iy) * nx + ix`).
    pub fn point(&self, k: usize) -> [f64; 3] {
        let (nx, ny) = (self.x.2, self.y.2);
        let (ix, iy, iz) = (k % nx, (k / nx) % ny, k / (nx * ny));
        [
            axis_value(self.x, ix),
            axis_value(self.y, iy),
            axis_value(self.z, iz),
        ]
    }
}

/// The status of a map point (the discriminant is the code of array outputs).
#[repr(u8)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PointStatus {
    /// The best CC's index is certified and every CC's status is decided.
    Ok = 0,
    /// Something is not proven (an undecided CC, an index not certified): see the reason.
    Undecided = 1,
    /// Every CC is proven invalid.
    NoValidCc = 2,
    /// The core rejects the pose (outside the frame, not suspended, zero cable length).
    Outside = 3,
    /// Not computed: the run was cancelled first.
    NotComputed = 4,
}

impl PointStatus {
    pub fn as_str(&self) -> &'static str {
        match self {
            PointStatus::Ok => "ok",
            PointStatus::Undecided => "undecided",
            PointStatus::NoValidCc => "no_valid_cc",
            PointStatus::Outside => "outside",
            PointStatus::NotComputed => "not_computed",
        }
    }

    pub fn parse(s: &str) -> Option<PointStatus> {
        Some(match s {
            "ok" => PointStatus::Ok,
            "undecided" => PointStatus::Undecided,
            "no_valid_cc" => PointStatus::NoValidCc,
            "outside" => PointStatus::Outside,
            "not_computed" => PointStatus::NotComputed,
            _ => return None,
        })
    }

    /// Numeric code used in array outputs (NPZ, numpy): 0 ok, 1 undecided, 2 no_valid_cc,
    /// 3 outside, 4 not_computed.
    pub fn code(&self) -> u8 {
        *self as u8
    }
}

/// The answer at one grid point.
#[derive(Debug, Clone, PartialEq)]
pub struct MapPoint {
    /// Position of `C`, world frame, m.
    pub position: [f64; 3],
    pub status: PointStatus,
    /// Number of CCs proven valid.
    pub valid_ccs: usize,
    /// Number of CCs whose status is undecided.
    pub undecided_ccs: usize,
    /// The CC with the largest proven lower bound of the index (cables from 1), if any CC
    /// is valid.
    pub best: Option<Vec<usize>>,
    /// Its index enclosure, m (`hi = None`: only `index >= lo = R_max` is proven).
    pub index: Option<Enclosure>,
    /// True when the best CC is proven best: its index is certified, its enclosure is
    /// disjoint from (above) every other valid CC's, and no CC is undecided.
    pub best_certified: bool,
    /// Why the point is not `ok`, for people.
    pub reason: Option<String>,
}

impl MapPoint {
    fn empty(position: [f64; 3], status: PointStatus, reason: Option<String>) -> MapPoint {
        MapPoint {
            position,
            status,
            valid_ccs: 0,
            undecided_ccs: 0,
            best: None,
            index: None,
            best_certified: false,
            reason,
        }
    }
}

/// A robustness map.
#[derive(Debug, Clone)]
pub struct MapResult {
    pub grid: Grid,
    pub rotation: Rotation,
    pub tol: f64,
    /// Search radius `R_max` of criterion 1, m.
    pub max_radius: f64,
    /// Points in grid order ([`Grid::point`]), or of the range asked for by [`map_range`].
    pub points: Vec<MapPoint>,
    /// Flat index of `points[0]` in the grid.
    pub start: usize,
    /// True when the run was cancelled: some points are `not_computed`.
    pub cancelled: bool,
}

impl MapResult {
    /// Number of points computed (all but `not_computed`).
    pub fn computed(&self) -> usize {
        self.points
            .iter()
            .filter(|p| p.status != PointStatus::NotComputed)
            .count()
    }
}

/// The map at one point: [`rank`](crate::criteria::rank) in index-only mode, summarised.
pub fn map_point(
    robot: &Robot,
    position: [f64; 3],
    rotation: &Rotation,
    opts: &ReachOptions,
) -> Result<MapPoint> {
    map_point_with(robot, position, rotation, opts, None)
}

/// The CCs' determinants expanded once around one centre, shared by every point of a map:
/// at constant orientation they are the same polynomials of the position (SPEC section 1),
/// so each point shifts them ([`CcPolynomials::shifted`]) instead of expanding them anew.
pub struct SharedExpansions {
    ccs: Vec<Vec<usize>>,
    polys: Vec<CcPolynomials>,
}

impl SharedExpansions {
    /// Every 6-cable CC of the robot expanded around `centre` at `rotation`.
    pub fn new(robot: &Robot, rotation: &Rotation, centre: [f64; 3]) -> SharedExpansions {
        let ccs: Vec<Vec<usize>> = combinations(robot.num_cables(), 6)
            .into_iter()
            .map(|c| c.into_iter().map(|i| i + 1).collect())
            .collect();
        let polys = ccs
            .iter()
            .map(|c| cc_polynomials(robot, rotation, centre, c))
            .collect();
        SharedExpansions { ccs, polys }
    }

    /// The determinants of `cables` expanded around `position`.
    pub fn at(&self, cables: &[usize], position: [f64; 3]) -> CcPolynomials {
        let k = self
            .ccs
            .binary_search_by(|c| c.as_slice().cmp(cables))
            .expect("a CC of the robot");
        self.polys[k].shifted(position)
    }
}

/// [`map_point`] with the CCs' expansions shared among the points of a map.
pub fn map_point_shared(
    robot: &Robot,
    position: [f64; 3],
    rotation: &Rotation,
    opts: &ReachOptions,
    shared: &SharedExpansions,
) -> Result<MapPoint> {
    let f = |c: &[usize]| shared.at(c, position);
    map_point_with(robot, position, rotation, opts, Some(&f))
}

fn map_point_with(
    robot: &Robot,
    position: [f64; 3],
    rotation: &Rotation,
    opts: &ReachOptions,
    shared: Option<&SharedPolynomials>,
) -> Result<MapPoint> {
    let pose = Pose::with_rotation(position, *rotation)?;
    let opt = ReachOptions {
        index_only: true,
        ..*opts
    };
    let rmax = check_rmax(robot, &opt)?;
    let all = match configurations(robot, &pose) {
        Ok(all) => all,
        // The pose is rejected by the core: a map point outside the workspace.
        Err(
            e @ (Error::InvalidPose { .. }
            | Error::NotSuspended { .. }
            | Error::AttachmentAtAnchor { .. }),
        ) => {
            return Ok(MapPoint::empty(
                position,
                PointStatus::Outside,
                Some(e.to_string()),
            ));
        }
        Err(e) => return Err(e),
    };
    let (valid_ccs, valid) = best_candidates(robot, &pose, &all, rmax, &opt, shared);
    let undecided: Vec<CcReach> = all
        .into_iter()
        .filter(|t| t.status == Status::Undecided)
        .map(|t| reach_known(robot, &pose, t, rmax, &opt, shared))
        .collect();
    let mut p = MapPoint::empty(position, PointStatus::Ok, None);
    p.valid_ccs = valid_ccs;
    p.undecided_ccs = undecided.len();
    let Some(best) = valid.first() else {
        if undecided.is_empty() {
            p.status = PointStatus::NoValidCc;
        } else {
            p.status = PointStatus::Undecided;
            p.reason = Some(format!(
                "no CC proven valid, {} undecided (first: {:?}: {})",
                undecided.len(),
                undecided[0].cables,
                undecided[0].reason.as_deref().unwrap_or("status undecided")
            ));
        }
        return Ok(p);
    };
    // `rank` sorts the valid CCs by decreasing lower bound: the first is the best by the
    // largest proven lower bound; it is proven best only if it is above every other.
    p.best = Some(best.cables.clone());
    p.index = Some(best.index);
    let disjoint = valid[1..]
        .iter()
        .all(|c| c.index.hi.map(|h| h < best.index.lo).unwrap_or(false));
    p.best_certified = best.certified && disjoint && undecided.is_empty();
    if let Some(u) = undecided.first() {
        p.status = PointStatus::Undecided;
        p.reason = Some(format!(
            "{} CC(s) undecided (first: {:?}: {})",
            undecided.len(),
            u.cables,
            u.reason.as_deref().unwrap_or("status undecided")
        ));
    } else if !best.certified {
        p.status = PointStatus::Undecided;
        p.reason = Some(format!(
            "index of CC {:?} not certified: {}",
            best.cables,
            best.reason.as_deref().unwrap_or("not certified")
        ));
    } else if !disjoint {
        p.reason = Some(
            "the best CC's index enclosure overlaps another valid CC's: the choice is not proven"
                .into(),
        );
    }
    Ok(p)
}

/// The valid CCs at the pose that can be the best one, with their index as `rank`
/// computes it (index-only mode), in `rank`'s order; and the number of valid CCs.
///
/// Only the best CC's enclosure, and whether every other valid CC's upper bound is below
/// its lower bound, reach the map. So the CCs are taken by decreasing estimate of their
/// index (floating point, guidance only), and a CC is left out, unsearched, when a zero of
/// one of its conditions is proven within `lo - tol` of the pose, `lo` the largest lower
/// bound computed so far ([`ZeroSetDistance::zero_within`]): its index is then below
/// `lo - tol`, so it is not the best, and its upper bound, if computed and certified, would
/// be below `lo` (that of a certified enclosure is within `tol` of the index). The index of
/// a CC that is searched is `rank`'s, bit for bit ([`index_distances`], or `rank`'s own
/// computation), so the best CC and its enclosure are `rank`'s. (An uncertified CC left out
/// would have counted as overlapping the best; it is now proven below it.)
fn best_candidates(
    robot: &Robot,
    pose: &Pose,
    all: &[CcTensions],
    rmax: f64,
    opt: &ReachOptions,
    shared: Option<&SharedPolynomials>,
) -> (usize, Vec<CcReach>) {
    let c0 = pose.position;
    let valid: Vec<&CcTensions> = all.iter().filter(|t| t.status == Status::Valid).collect();
    let polys: Vec<CcPolynomials> = valid
        .iter()
        .map(|t| match shared {
            Some(f) => f(&t.cables),
            None => cc_polynomials(robot, &pose.rotation, c0, &t.cables),
        })
        .collect();
    let items: Vec<Vec<CondItem>> = polys.iter().map(|p| condition_fields(robot, p)).collect();
    // Distance estimates per condition (floating point, guidance only): the first-order
    // point -p grad p / |grad p|^2 at the pose, polished to the nearest Lagrange point for
    // the conditions whose first-order distance is within 1.5 times the CC's smallest.
    let estimates: Vec<Vec<f64>> = items
        .iter()
        .map(|cc| {
            let first: Vec<([f64; 3], f64)> = cc
                .iter()
                .map(|it| {
                    let (v, g, _) = it.field.eval_float([0.0; 3]);
                    let gg = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
                    let x = [-v * g[0] / gg, -v * g[1] / gg, -v * g[2] / gg];
                    let e = norm(x);
                    (x, if e.is_nan() { 0.0 } else { e })
                })
                .collect();
            let least = first.iter().map(|f| f.1).fold(f64::INFINITY, f64::min);
            cc.iter()
                .zip(&first)
                .map(|(it, &(x, e))| {
                    if e > 0.0 && e.is_finite() && e <= 3.0 * least {
                        polish_kkt(&it.field, x).map(norm).unwrap_or(e)
                    } else {
                        e
                    }
                })
                .collect()
        })
        .collect();
    let estimate = |k: usize| estimates[k].iter().copied().fold(f64::INFINITY, f64::min);
    let mut order: Vec<usize> = (0..valid.len()).collect();
    order.sort_by(|&a, &b| estimate(b).total_cmp(&estimate(a)));
    let mut searched: Vec<Option<CcReach>> = (0..valid.len()).map(|_| None).collect();
    let mut best_lo = f64::NEG_INFINITY;
    for k in order {
        let below = best_lo - opt.tol;
        if below > 0.0 {
            let mut conds: Vec<usize> = (0..items[k].len()).collect();
            conds.sort_by(|&a, &b| estimates[k][a].total_cmp(&estimates[k][b]));
            let proven_below = conds.iter().any(|&i| {
                ZeroSetDistance {
                    p: &items[k][i].field,
                    c0,
                    final_width: opt.tol * 0.05,
                }
                .zero_within(below, opt.tol)
                .is_some()
            });
            if proven_below {
                continue;
            }
        }
        // Only the index of a CC reaches the map: ray searches for the conditions
        // estimated nearest only (`rank`'s own computation when that shortcut does not
        // hold).
        let least = estimates[k].iter().copied().fold(f64::INFINITY, f64::min);
        let mut guess: Vec<usize> = (0..items[k].len())
            .filter(|&i| estimates[k][i] <= 1.5 * least)
            .collect();
        let mut results = None;
        for _ in 0..3 {
            match index_distances(&items[k], c0, rmax, opt, &guess) {
                Ok(r) => {
                    results = Some(r);
                    break;
                }
                // Another condition is nearer: guess it.
                Err(Some(nearer)) => guess = vec![nearer],
                Err(None) => break,
            }
        }
        let r = match results {
            Some(results) => reach_from(valid[k].clone(), results),
            None => reach_items(c0, valid[k].clone(), &items[k], rmax, opt),
        };
        best_lo = best_lo.max(r.index.lo);
        searched[k] = Some(r);
    }
    let mut out: Vec<CcReach> = searched.into_iter().flatten().collect();
    out.sort_by(by_decreasing_index);
    (valid.len(), out)
}

fn norm(x: [f64; 3]) -> f64 {
    (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt()
}

/// The map over the whole grid; see [`map_range`].
pub fn map(
    robot: &Robot,
    grid: &Grid,
    rotation: &Rotation,
    opts: &ReachOptions,
    progress: &(dyn Fn(usize) + Sync),
    cancel: &AtomicBool,
) -> Result<MapResult> {
    map_range(robot, grid, rotation, opts, 0..grid.len(), progress, cancel)
}

/// The map over the points `range` of the grid (flat indices in grid order), all cores in
/// parallel. `progress(n)` is called (from any thread) each time `n` more points are done.
/// When `cancel` becomes true, the points not started are returned `not_computed` and
/// `cancelled` is set. Errors only for bad options or grid (a rejected pose is `outside`).
pub fn map_range(
    robot: &Robot,
    grid: &Grid,
    rotation: &Rotation,
    opts: &ReachOptions,
    range: Range<usize>,
    progress: &(dyn Fn(usize) + Sync),
    cancel: &AtomicBool,
) -> Result<MapResult> {
    let grid = Grid::new(grid.x, grid.y, grid.z)?;
    opts.check()?;
    if range.start > range.end || range.end > grid.len() {
        return Err(Error::argument(
            "range",
            format!(
                "expected a range of points within 0..{}, found {range:?}",
                grid.len()
            ),
        ));
    }
    let max_radius = opts
        .max_radius
        .unwrap_or_else(|| robot.default_max_radius());
    let start = range.start;
    // One expansion per CC, around the grid's centre, shared by every point.
    let [xs, ys, zs] = [grid.x, grid.y, grid.z].map(|a| 0.5 * (a.0 + a.1));
    let shared = SharedExpansions::new(robot, rotation, [xs, ys, zs]);
    let points: Vec<Result<MapPoint>> = range
        .into_par_iter()
        .map(|k| {
            let position = grid.point(k);
            if cancel.load(Ordering::Relaxed) {
                return Ok(MapPoint::empty(
                    position,
                    PointStatus::NotComputed,
                    Some("not computed: the run was cancelled".into()),
                ));
            }
            let p = map_point_shared(robot, position, rotation, opts, &shared);
            progress(1);
            p
        })
        .collect();
    let points = points.into_iter().collect::<Result<Vec<_>>>()?;
    let cancelled = points.iter().any(|p| p.status == PointStatus::NotComputed);
    Ok(MapResult {
        grid,
        rotation: *rotation,
        tol: opts.tol,
        max_radius,
        points,
        start,
        cancelled,
    })
}

// ---------------------------------------------------------------------------------------
// CSV: one line per point, in grid order.

/// The CSV header.
pub const CSV_HEADER: &str = "x,y,z,valid_ccs,best_cc,index_lo,index_hi,status";

/// The map as CSV: `x,y,z,valid_ccs,best_cc,index_lo,index_hi,status`, one line per point
/// in grid order. `best_cc` is the cables separated by spaces (`2 3 4 5 6 7`), empty when
/// there is none; `index_hi` is `inf` when only `index >= lo` is proven; numbers are
/// written with the shortest text that reads back to the same f64.
pub fn to_csv(points: &[MapPoint]) -> String {
    let mut s = String::with_capacity(64 * (points.len() + 1));
    s.push_str(CSV_HEADER);
    s.push('\n');
    for p in points {
        let cc = p
            .best
            .as_ref()
            .map(|c| {
                c.iter()
                    .map(|i| i.to_string())
                    .collect::<Vec<_>>()
                    .join(" ")
            })
            .unwrap_or_default();
        let (lo, hi) = match p.index {
            Some(e) => (
                format!("{:?}", e.lo),
                e.hi.map(|h| format!("{h:?}"))
                    .unwrap_or_else(|| "inf".into()),
            ),
            None => (String::new(), String::new()),
        };
        let [x, y, z] = p.position;
        s.push_str(&format!(
            "{x:?},{y:?},{z:?},{},{cc},{lo},{hi},{}\n",
            p.valid_ccs,
            p.status.as_str()
        ));
    }
    s
}

/// One row of a map's CSV, as read back.
#[derive(Debug, Clone, PartialEq)]
pub struct CsvRow {
    pub position: [f64; 3],
    pub valid_ccs: usize,
    pub best: Option<Vec<usize>>,
    pub index: Option<Enclosure>,
    pub status: PointStatus,
}

/// Read a map's CSV (as written by [`to_csv`]).
pub fn from_csv(text: &str) -> Result<Vec<CsvRow>> {
    let bad = |line: usize, what: &str| Error::Syntax {
        origin: Source::Memory,
        format: "map CSV".into(),
        reason: format!("line {line}: {what}"),
    };
    let mut lines = text.lines().enumerate();
    match lines.next() {
        Some((_, h)) if h.trim() == CSV_HEADER => {}
        _ => return Err(bad(1, &format!("expected the header {CSV_HEADER:?}"))),
    }
    let mut rows = Vec::new();
    for (i, line) in lines {
        let n = i + 1;
        if line.trim().is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != 8 {
            return Err(bad(n, "expected 8 fields"));
        }
        let num = |s: &str| {
            s.parse::<f64>()
                .map_err(|_| bad(n, &format!("not a number: {s:?}")))
        };
        let position = [num(f[0])?, num(f[1])?, num(f[2])?];
        let valid_ccs = f[3]
            .parse()
            .map_err(|_| bad(n, "valid_ccs is not an integer"))?;
        let best = if f[4].is_empty() {
            None
        } else {
            Some(
                f[4].split(' ')
                    .map(|c| {
                        c.parse::<usize>()
                            .map_err(|_| bad(n, "best_cc is not cables"))
                    })
                    .collect::<Result<Vec<_>>>()?,
            )
        };
        let index = if f[5].is_empty() {
            None
        } else {
            let hi = num(f[6])?;
            Some(Enclosure {
                lo: num(f[5])?,
                hi: if hi == f64::INFINITY { None } else { Some(hi) },
            })
        };
        let status = PointStatus::parse(f[7].trim())
            .ok_or_else(|| bad(n, &format!("unknown status {:?}", f[7])))?;
        rows.push(CsvRow {
            position,
            valid_ccs,
            best,
            index,
            status,
        });
    }
    Ok(rows)
}
