//! Criterion 3 (SPEC section 5): is a cable configuration still valid when the anchors,
//! the attachments and the cable lengths are only known within bounds?
//!
//! ## The system
//! For a CC `S = {j_1..j_6}` the controller commands the nominal lengths `rho_j` of the
//! nominal model at the nominal pose `(c0, R0)`. The real robot has anchors `a_j = A_j +
//! alpha_j`, attachments `b_j = B_j + beta_j` (platform frame) and lengths `rho_j + eps_j`,
//! with `|alpha|, |beta|, |eps|` within `dA`, `dB`, `drho` per coordinate: **42 uncertain
//! parameters** `p` (7 per cable, laid out `alpha_j, beta_j, eps_j`), plus the path
//! parameter `t` along a path (slot 42, degenerate at a pose). It reaches a pose
//! `c = c0 + dc`, `R = R0 E(delta)` with `E = Rz(delta_3) Ry(delta_2) Rx(delta_1)`: **6 pose
//! unknowns** `x = (dc, delta)` near 0. Its tensions are `tau_j = mu_j rho_j^r` where `mu`
//! solves the statics with the unnormalised columns. Unknowns `z = (dc, delta, mu)`, 12
//! equations `h(z, p) = 0`:
//!
//! - forward kinematics `f_j = (|v_j|^2 - (rho_j + eps_j)^2) / 2`, `v_j = c + R b_j - a_j`;
//! - statics `sum_j mu_j v_j = F_f`, `sum_j mu_j (R b_j) x (c - a_j) = (R G) x F_f`.
//!
//! ## The proof
//! 1. **Uniqueness in the ball.** Over the ball box `X_B = [-ball, ball]^3 x [-rot, rot]^3`
//!    and the parameter box `P`, with `Y` a float inverse of the midpoint, `||I - Y J_x(X_B,
//!    P)||_inf < 1` proves every matrix in the interval FK Jacobian regular, so for each
//!    `p` the map `x -> f(x, p)` is injective on the convex `X_B`: at most one FK solution
//!    in the ball.
//! 2. **Parametric Krawczyk.** Around a float solution `z~` at the box centre `p~`,
//!    `K(Z, P) = z~ - Y [h(z~, p~) + J_p(z~, P)(P - p~)] + (I - Y J_z(Z, P))(Z - z~)`, with
//!    `Y J_p` formed as an interval matrix before it meets `P - p~` (first-order tight).
//!    `K(Z, P) ⊂ int Z` proves that for every `p` in `P` exactly one `z` lies in `Z`; with
//!    `Z_x ⊂ X_B` and step 1 it is the FK solution of the ball, and `Z_mu` encloses its
//!    statics.
//! 3. **Verdict.** All `mu > 0` on every box: *robust*. Otherwise the parameter box is
//!    bisected (on the parameter that contributes most to the undecided tension), and a
//!    witness is sought at the corner of the box that the linearisation says minimises the
//!    tension: its FK solution is certified by a Krawczyk step on a point parameter, and a
//!    tension proven `< 0` there makes the CC *not robust*. What remains undecided when the
//!    box budget is spent is said, with the reason.
//!
//! Floating point (Newton, the preconditioner, the choice of corners and of bisections)
//! only guides; every conclusion is an interval inclusion test.

use crate::error::{Error, Result};
use crate::interval::{cross3, dot3, float_inverse, norm3, pt, pt3, IVec3, Interval};
use crate::robot::Robot;
use crate::statics::{check_cc, pose_geometry, Pose, Rotation, Status};

/// Number of unknowns: position offset (3), rotation offset (3), scaled tensions (6).
const NZ: usize = 12;
/// Number of parameters: 7 per cable of the CC, then the path parameter.
const NP: usize = 43;
/// Slot of the path parameter `t` in the parameter vector.
const T: usize = 42;

/// Bounds on the errors of the model, in metres (per coordinate for anchors and
/// attachments, the attachments in the platform frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    /// `dA`: anchor coordinates, world frame, m.
    pub anchor: f64,
    /// `dB`: attachment coordinates, platform frame, m.
    pub attachment: f64,
    /// `drho`: cable lengths, m.
    pub length: f64,
}

impl Bounds {
    pub fn scaled(&self, s: f64) -> Bounds {
        Bounds {
            anchor: self.anchor * s,
            attachment: self.attachment * s,
            length: self.length * s,
        }
    }
}

/// Options of criterion 3.
#[derive(Debug, Clone, PartialEq)]
pub struct UncertainOptions {
    pub bounds: Bounds,
    /// Radius of the neighbourhood of the nominal position where the real pose is sought
    /// (each coordinate of `c - c0` within it), m.
    pub ball: f64,
    /// Bound on each angle of the rotation offset `delta`, radians. `None`: `ball` divided by
    /// the largest distance of an attachment of the CC from `C` (the rotation that moves no
    /// attachment by more than about `ball`).
    pub ball_rotation: Option<f64>,
    /// Extra length commanded to the cables outside the CC so that they stay slack, m.
    pub slack_margin: f64,
    /// Budget of parameter boxes for one verdict (each step of the margin search gets a
    /// twentieth).
    pub max_boxes: usize,
    /// Relative precision of the margin search (`max_scale`).
    pub scale_tol: f64,
    /// Largest scale the margin search tries.
    pub scale_cap: f64,
}

impl Default for UncertainOptions {
    fn default() -> Self {
        UncertainOptions {
            bounds: Bounds {
                anchor: 0.005,
                attachment: 0.001,
                length: 0.005,
            },
            ball: 0.05,
            ball_rotation: None,
            slack_margin: 0.01,
            max_boxes: 10_000,
            scale_tol: 0.01,
            scale_cap: 1000.0,
        }
    }
}

/// Answer of criterion 3 for one CC.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Proven: every tension of the CC stays positive for every model in the bounds.
    Robust,
    /// Proven by a witness: a model in the bounds whose FK pose in the ball has a tension
    /// `< 0`.
    NotRobust,
    /// Neither could be proven (the reason says why).
    Undecided,
}

impl Verdict {
    pub fn as_str(&self) -> &'static str {
        match self {
            Verdict::Robust => "robust",
            Verdict::NotRobust => "not_robust",
            Verdict::Undecided => "undecided",
        }
    }
}

/// A concrete model in the bounds, the certified FK pose it reaches and its tensions.
#[derive(Debug, Clone, PartialEq)]
pub struct UncertainWitness {
    /// The cable (numbered from 1) whose tension is proven negative.
    pub cable: usize,
    /// Real anchors of the CC's cables (CC order), world frame, m. Exact doubles, proven
    /// within `A +- dA`.
    pub anchors: Vec<[f64; 3]>,
    /// Real attachments (platform frame), exact doubles within `B +- dB`.
    pub attachments: Vec<[f64; 3]>,
    /// Real cable lengths, exact doubles within `rho +- drho`.
    pub lengths: Vec<f64>,
    /// Path parameter of the nominal pose (paths only).
    pub t: Option<f64>,
    /// Nominal position at `t` (the pose itself at a pose), m.
    pub nominal_position: [f64; 3],
    /// Certified enclosure of the real position of `C`, m.
    pub position: [Interval; 3],
    /// Certified enclosure of the rotation offset `delta` (radians): the real orientation is
    /// `R0 Rz(delta_3) Ry(delta_2) Rx(delta_1)`.
    pub rotation_offset: [Interval; 3],
    /// Certified tensions there, N (CC order).
    pub tensions: Vec<Interval>,
}

/// Is a cable outside the CC slack at every real pose?
#[derive(Debug, Clone, PartialEq)]
pub struct SlackCheck {
    pub cable: usize,
    /// Commanded length: nominal length plus the slack margin, m.
    pub commanded_length: f64,
    /// Upper bound of the distance from its real anchor to its real attachment over every
    /// model in the bounds and every real pose enclosed, m.
    pub max_distance: f64,
    /// A slack margin that is sufficient (upper bound of the least sufficient one), m.
    pub sufficient_margin: f64,
    /// Proven slack with the given margin (`false`: not proven, the cable may be taut).
    pub slack: bool,
}

/// The largest uniform scale `s` of the bounds for which the CC stays certified robust.
#[derive(Debug, Clone, PartialEq)]
pub struct ScaleMargin {
    /// Proven robust at `lo` (0 when not even at the smallest scale tried).
    pub lo: f64,
    /// Proven not robust at `hi` (a witness exists); `None`: not proven up to the cap, or
    /// only undecided above `lo`.
    pub hi: Option<f64>,
    /// The smallest scale at which the verdict was undecided, if any (the search treats it
    /// as not proven robust).
    pub undecided_at: Option<f64>,
    /// Number of verdicts computed.
    pub evaluations: usize,
}

/// Criterion 3 for one CC.
#[derive(Debug, Clone, PartialEq)]
pub struct CcUncertain {
    /// The cables, numbered from 1, increasing.
    pub cables: Vec<usize>,
    pub verdict: Verdict,
    /// Status of the CC in the nominal model at the nominal pose.
    pub nominal_status: Status,
    /// Certified enclosure of each tension over every model in the bounds (CC order), N;
    /// `None` when no enclosure over the whole box was proven.
    pub tensions: Option<Vec<Interval>>,
    /// Enclosure of the real position of `C`, m (over every model in the bounds).
    pub position: Option<[Interval; 3]>,
    /// Enclosure of the rotation offset, radians.
    pub rotation_offset: Option<[Interval; 3]>,
    /// Uniqueness of the FK solution in the ball proven for every model in the bounds.
    pub unique_in_ball: bool,
    /// The ball used: position radius (m) and rotation bound (radians).
    pub ball: f64,
    pub ball_rotation: f64,
    pub witness: Option<UncertainWitness>,
    /// For people: why undecided, or what the witness shows.
    pub reason: Option<String>,
    /// Parameter boxes examined.
    pub boxes: usize,
    /// Slackness of the cables outside the CC (when the whole box is enclosed).
    pub slack: Vec<SlackCheck>,
    pub max_scale: Option<ScaleMargin>,
}

/// The nominal position over a parameter interval: `c0(T)` and `c0'(T)`.
pub type NominalFn<'a> = dyn Fn(Interval) -> Result<([Interval; 3], [Interval; 3])> + Sync + 'a;

/// The system of one CC with its bounds (see the module documentation).
#[derive(Clone)]
struct Model<'a> {
    cables: Vec<usize>,
    anchors: [[f64; 3]; 6],
    attach: [[f64; 3]; 6],
    r0: [[Interval; 3]; 3],
    com: [f64; 3],
    /// `-m g`, the z component of the gravity force.
    fz: Interval,
    nominal: &'a NominalFn<'a>,
    root: [Interval; NP],
    ball: f64,
    rot: f64,
    /// The relaxed system (see [`decide`]): the parameters are the effective length errors
    /// `q_j` (slot `7j + 6`) and the column perturbations `Delta_j` (slots `7j..7j + 6`),
    /// and the geometry is the nominal one.
    relaxed: bool,
    /// `drho` (the real lengths' bound, for the tensions of the relaxed system).
    dlen: f64,
}

/// Quantities shared by the residual and the Jacobians at `(z, p)`.
struct Geo {
    /// `c - a_j`.
    ca: [IVec3; 6],
    /// `R b_j`.
    r: [IVec3; 6],
    /// `R0 E_k b_j`: derivative of `R b_j` in `delta_k`.
    rk: [[IVec3; 3]; 6],
    /// `v_j = c + R b_j - a_j`.
    v: [IVec3; 6],
    /// `rho_j + eps_j`.
    rho: [Interval; 6],
    /// `d rho_j / d t` (nominal length along the path).
    drho: [Interval; 6],
    /// `R` (columns used for the attachment derivatives).
    rmat: [[Interval; 3]; 3],
    /// `R G` and its derivatives.
    rg: IVec3,
    rgk: [IVec3; 3],
    /// `c0'(t)`.
    dc0: IVec3,
}

type Mat3 = [[Interval; 3]; 3];

fn mat_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j])
    })
}

fn mat_vec(a: &Mat3, v: &IVec3) -> IVec3 {
    std::array::from_fn(|i| a[i][0] * v[0] + a[i][1] * v[1] + a[i][2] * v[2])
}

fn add(a: &IVec3, b: &IVec3) -> IVec3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn sub(a: &IVec3, b: &IVec3) -> IVec3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `E(delta) = Rz Ry Rx` and its three partial derivatives.
fn rotation_offset(d: &[Interval; 3]) -> (Mat3, [Mat3; 3]) {
    let (z, o) = (pt(0.0), pt(1.0));
    let (sa, ca) = (d[0].sin(), d[0].cos());
    let (sb, cb) = (d[1].sin(), d[1].cos());
    let (sc, cc) = (d[2].sin(), d[2].cos());
    let rx = [[o, z, z], [z, ca, -sa], [z, sa, ca]];
    let rx_ = [[z, z, z], [z, -sa, -ca], [z, ca, -sa]];
    let ry = [[cb, z, sb], [z, o, z], [-sb, z, cb]];
    let ry_ = [[-sb, z, cb], [z, z, z], [-cb, z, -sb]];
    let rz = [[cc, -sc, z], [sc, cc, z], [z, z, o]];
    let rz_ = [[-sc, -cc, z], [cc, -sc, z], [z, z, z]];
    let e = mat_mul(&rz, &mat_mul(&ry, &rx));
    let e1 = mat_mul(&rz, &mat_mul(&ry, &rx_));
    let e2 = mat_mul(&rz, &mat_mul(&ry_, &rx));
    let e3 = mat_mul(&rz_, &mat_mul(&ry, &rx));
    (e, [e1, e2, e3])
}

/// `(Y A)_{i,c}` for the rows `b..b + 6` of `a` (zero entries skipped): the product of a
/// float preconditioner row with an interval column.
fn y_col(y: &[Vec<f64>], i: usize, a: &[[Interval; NP]], b: usize, c: usize) -> Interval {
    let mut s = pt(0.0);
    for l in 0..6 {
        let x = a[b + l][c];
        if x != pt(0.0) {
            s += pt(y[i][l]) * x;
        }
    }
    s
}

/// `(I - Y J)_{i,j}` for the 6x6 block of `jz` at rows `b..` and columns `c..`.
fn i_minus_yj(
    y: &[Vec<f64>],
    i: usize,
    j: usize,
    jz: &[[Interval; NZ]; NZ],
    b: usize,
    c: usize,
) -> Interval {
    let mut a = if i == j { pt(1.0) } else { pt(0.0) };
    for l in 0..6 {
        a -= pt(y[i][l]) * jz[b + l][c + j];
    }
    a
}

/// `zt` with its block of 6 unknowns at `b..` projected onto the box `x` (a point of `x`,
/// the centre of an expansion whose segments must stay in `x`).
fn centred(zt: &[f64; NZ], x: &[Interval; 6], b: usize) -> [f64; NZ] {
    let mut z = *zt;
    for k in 0..6 {
        z[b + k] = z[b + k].clamp(x[k].inf(), x[k].sup());
    }
    z
}

fn mids<const N: usize>(x: &[Interval; N]) -> [f64; N] {
    std::array::from_fn(|k| x[k].mid())
}

fn points<const N: usize>(x: &[f64; N]) -> [Interval; N] {
    std::array::from_fn(|k| pt(x[k]))
}

/// A proven enclosure of the unique solution over a parameter box.
struct Enclosure {
    z: [Interval; NZ],
    /// `Y J_p(z~, P)` midpoints: the float sensitivity `-dz/dp`.
    sens: Vec<[f64; NP]>,
    /// Float solution at the box centre.
    zt: [f64; NZ],
}

/// Why an enclosure failed.
enum EncloseFailure {
    /// Newton diverged or the Jacobian is singular in floating point.
    NoFloatSolution,
    /// The Krawczyk test did not pass (box too wide for the linearisation); the float
    /// sensitivities at the centre.
    NotContracted(Vec<[f64; NP]>),
    /// No real pose in the ball for these parameters.
    OutsideBall,
}

impl<'a> Model<'a> {
    fn geo(&self, z: &[Interval; NZ], p: &[Interval; NP]) -> Result<Geo> {
        let (c0, dc0) = (self.nominal)(p[T])?;
        let c = [c0[0] + z[0], c0[1] + z[1], c0[2] + z[2]];
        let (e, ek) = rotation_offset(&[z[3], z[4], z[5]]);
        let rmat = mat_mul(&self.r0, &e);
        let r0ek: [Mat3; 3] = std::array::from_fn(|k| mat_mul(&self.r0, &ek[k]));
        let g = pt3(self.com);
        let rg = mat_vec(&rmat, &g);
        let rgk = std::array::from_fn(|k| mat_vec(&r0ek[k], &g));
        let mut geo = Geo {
            ca: [[Interval::EMPTY; 3]; 6],
            r: [[Interval::EMPTY; 3]; 6],
            rk: [[[Interval::EMPTY; 3]; 3]; 6],
            v: [[Interval::EMPTY; 3]; 6],
            rho: [Interval::EMPTY; 6],
            drho: [Interval::EMPTY; 6],
            rmat,
            rg,
            rgk,
            dc0,
        };
        for j in 0..6 {
            let q = 7 * j;
            let (a, b, eps) = if self.relaxed {
                (pt3(self.anchors[j]), pt3(self.attach[j]), pt(0.0))
            } else {
                (
                    [
                        pt(self.anchors[j][0]) + p[q],
                        pt(self.anchors[j][1]) + p[q + 1],
                        pt(self.anchors[j][2]) + p[q + 2],
                    ],
                    [
                        pt(self.attach[j][0]) + p[q + 3],
                        pt(self.attach[j][1]) + p[q + 4],
                        pt(self.attach[j][2]) + p[q + 5],
                    ],
                    p[q + 6],
                )
            };
            // Nominal length along the path and its derivative in t.
            let dn = sub(
                &add(&c0, &mat_vec(&self.r0, &pt3(self.attach[j]))),
                &pt3(self.anchors[j]),
            );
            let rn = norm3(&dn);
            geo.rho[j] = rn + eps;
            geo.drho[j] = dot3(&dn, &dc0) / rn;
            geo.r[j] = mat_vec(&rmat, &b);
            geo.rk[j] = std::array::from_fn(|k| mat_vec(&r0ek[k], &b));
            geo.ca[j] = sub(&c, &a);
            geo.v[j] = add(&geo.ca[j], &geo.r[j]);
        }
        Ok(geo)
    }

    fn residual(&self, g: &Geo, z: &[Interval; NZ], p: &[Interval; NP]) -> [Interval; NZ] {
        let mut h = [pt(0.0); NZ];
        for j in 0..6 {
            h[j] = (dot3(&g.v[j], &g.v[j]) - g.rho[j].sqr()) * pt(0.5);
        }
        let mut m = [pt(0.0); 3];
        let mut f = [pt(0.0); 3];
        for j in 0..6 {
            let mu = z[6 + j];
            let mj = cross3(&g.r[j], &g.ca[j]);
            for k in 0..3 {
                f[k] += mu * g.v[j][k];
                m[k] += mu * mj[k];
            }
        }
        let fg = [pt(0.0), pt(0.0), self.fz];
        let mg = cross3(&g.rg, &fg);
        for k in 0..3 {
            h[6 + k] = f[k] - fg[k];
            h[9 + k] = m[k] - mg[k];
        }
        if self.relaxed {
            for j in 0..6 {
                let q = 7 * j;
                h[j] += p[q + 6] * pt(0.5);
                for k in 0..3 {
                    h[6 + k] += z[6 + j] * p[q + k];
                    h[9 + k] += z[6 + j] * p[q + 3 + k];
                }
            }
        }
        h
    }

    /// `dh / dz` (rows: 6 FK, 3 force, 3 moment; columns: dc, delta, mu).
    fn jac_z(&self, g: &Geo, z: &[Interval; NZ], p: &[Interval; NP]) -> [[Interval; NZ]; NZ] {
        let zero = pt(0.0);
        let mut jz = [[zero; NZ]; NZ];
        let fg = [zero, zero, self.fz];
        let musum = (0..6).fold(zero, |s, j| s + z[6 + j]);
        for j in 0..6 {
            for l in 0..3 {
                jz[j][l] = g.v[j][l];
            }
            for k in 0..3 {
                jz[j][3 + k] = dot3(&g.v[j], &g.rk[j][k]);
            }
        }
        for l in 0..3 {
            jz[6 + l][l] = musum;
        }
        // d/d(dc_l) of sum mu_j r_j x (c - a_j) = sum mu_j r_j x e_l.
        let mut sr = [zero; 3];
        for j in 0..6 {
            for k in 0..3 {
                sr[k] += z[6 + j] * g.r[j][k];
            }
        }
        // r x e_x = (0, r_z, -r_y), r x e_y = (-r_z, 0, r_x), r x e_z = (r_y, -r_x, 0)
        let rxe = |r: &IVec3| -> [IVec3; 3] {
            [
                [zero, r[2], -r[1]],
                [-r[2], zero, r[0]],
                [r[1], -r[0], zero],
            ]
        };
        let srx = rxe(&sr);
        for l in 0..3 {
            for k in 0..3 {
                jz[9 + k][l] = srx[l][k];
            }
        }
        for kk in 0..3 {
            let mut df = [zero; 3];
            let mut dm = [zero; 3];
            for j in 0..6 {
                let mu = z[6 + j];
                let cm = cross3(&g.rk[j][kk], &g.ca[j]);
                for k in 0..3 {
                    df[k] += mu * g.rk[j][kk][k];
                    dm[k] += mu * cm[k];
                }
            }
            let dg = cross3(&g.rgk[kk], &fg);
            for k in 0..3 {
                jz[6 + k][3 + kk] = df[k];
                jz[9 + k][3 + kk] = dm[k] - dg[k];
            }
        }
        for j in 0..6 {
            let mj = cross3(&g.r[j], &g.ca[j]);
            for k in 0..3 {
                jz[6 + k][6 + j] = g.v[j][k];
                jz[9 + k][6 + j] = mj[k];
                if self.relaxed {
                    jz[6 + k][6 + j] += p[7 * j + k];
                    jz[9 + k][6 + j] += p[7 * j + 3 + k];
                }
            }
        }
        jz
    }

    /// `dh / dp` (rows as `jac_z`; columns: 7 per cable, then t).
    fn jac_p(&self, g: &Geo, z: &[Interval; NZ]) -> Vec<[Interval; NP]> {
        let zero = pt(0.0);
        let mut jp = vec![[zero; NP]; NZ];
        for j in 0..6 {
            if self.relaxed {
                let q = 7 * j;
                jp[j][q + 6] = pt(0.5);
                for k in 0..6 {
                    jp[6 + k][q + k] = z[6 + j];
                }
                continue;
            }
            let q = 7 * j;
            let mu = z[6 + j];
            for l in 0..3 {
                // anchor coordinate l
                jp[j][q + l] = -g.v[j][l];
                jp[6 + l][q + l] = -mu;
                // d/da_l [r x (c - a)] = -(r x e_l)
                let mut e = [zero; 3];
                e[l] = pt(1.0);
                let rxe = cross3(&g.r[j], &e);
                for k in 0..3 {
                    jp[9 + k][q + l] = -(mu * rxe[k]);
                }
                // attachment coordinate l: d(R b)/d b_l = column l of R
                let col = [g.rmat[0][l], g.rmat[1][l], g.rmat[2][l]];
                jp[j][q + 3 + l] = dot3(&g.v[j], &col);
                let cm = cross3(&col, &g.ca[j]);
                for k in 0..3 {
                    jp[6 + k][q + 3 + l] = mu * col[k];
                    jp[9 + k][q + 3 + l] = mu * cm[k];
                }
            }
            jp[j][q + 6] = -g.rho[j];
        }
        // path parameter: c0'(t)
        let mut musum = zero;
        let mut m = [zero; 3];
        for j in 0..6 {
            let mu = z[6 + j];
            jp[j][T] = dot3(&g.v[j], &g.dc0) - g.rho[j] * g.drho[j];
            musum += mu;
            let rc = cross3(&g.r[j], &g.dc0);
            for k in 0..3 {
                m[k] += mu * rc[k];
            }
        }
        for k in 0..3 {
            jp[6 + k][T] = musum * g.dc0[k];
            jp[9 + k][T] = m[k];
        }
        jp
    }

    /// Float Newton on `h(., p) = 0` from `z0` (guides only).
    fn newton(&self, p: &[Interval; NP], z0: &[f64; NZ]) -> Option<[f64; NZ]> {
        let mut z = *z0;
        for it in 0..30 {
            let zi = points(&z);
            let g = self.geo(&zi, p).ok()?;
            let h = self.residual(&g, &zi, p);
            let jz = self.jac_z(&g, &zi, p);
            let m: Vec<Vec<f64>> = jz
                .iter()
                .map(|r| r.iter().map(|x| x.mid()).collect())
                .collect();
            let y = float_inverse(&m)?;
            let hm = mids(&h);
            let mut step = 0.0f64;
            let mut scale = 0.0f64;
            for i in 0..NZ {
                let d: f64 = (0..NZ).map(|k| y[i][k] * hm[k]).sum();
                z[i] -= d;
                step = step.max(d.abs());
                scale = scale.max(z[i].abs());
            }
            if !z.iter().all(|x| x.is_finite()) {
                return None;
            }
            if step <= 1e-15 * (1.0 + scale) && it > 0 {
                break;
            }
        }
        Some(z)
    }

    /// Parametric Krawczyk over `p` (see the module documentation), from a float guess, in
    /// two stages: the pose `x` from the FK equations alone (they do not involve `mu`), then
    /// `mu` from the statics with the pose box of the first stage as a parameter. (One
    /// 12-dimensional step wraps the coupling of the tensions and the rotation and needs
    /// far smaller parameter boxes.)
    ///
    /// With `from_ball`, the pose stage starts from the ball ([`Model::contract_ball`]) and
    /// the result holds every solution in the ball; without, it is an epsilon-inflation
    /// around the float solution and proves one solution (for witnesses).
    fn enclose(
        &self,
        p: &[Interval; NP],
        guess: &[f64; NZ],
        from_ball: bool,
    ) -> std::result::Result<Enclosure, EncloseFailure> {
        let pm: [Interval; NP] = points(&mids(p));
        let zt = self
            .newton(&pm, guess)
            .ok_or(EncloseFailure::NoFloatSolution)?;
        let sens = self
            .point_sensitivities(&pm, &zt)
            .ok_or(EncloseFailure::NoFloatSolution)?;
        let zti = points(&zt);
        // Fast path: a tight epsilon-inflation enclosure, which holds every solution of the
        // ball when the FK map is injective on the hull of the ball and the enclosure.
        let inflated = self.block(p, &pm, &zt, &zti, 0, None).ok().filter(|x| {
            let xb = self.ball_box();
            !from_ball
                || self.uniqueness_norm(&std::array::from_fn(|k| xb[k].convex_hull(x[k])), p) < 1.0
        });
        let x = if let Some(x) = inflated {
            x
        } else if from_ball {
            match self.contract_ball(p, &zt) {
                Ok(Some((x, _))) => x,
                Ok(None) => return Err(EncloseFailure::OutsideBall),
                Err(()) => return Err(EncloseFailure::NotContracted(sens)),
            }
        } else {
            return Err(EncloseFailure::NotContracted(sens));
        };
        let mut other = zti;
        other[..6].copy_from_slice(&x);
        let aff = self.affine(p, &pm, &zt, &x);
        // Both enclosures hold: the pose-box form is tighter on wide boxes, the affine one on
        // narrow boxes; intersect them.
        let plain = self.block(p, &pm, &zt, &other, 6, None);
        let lin = aff
            .as_ref()
            .map(|a| self.block(p, &pm, &zt, &other, 6, Some(a)));
        let mu: [Interval; 6] = match (plain, lin) {
            (Ok(a), Some(Ok(b))) => std::array::from_fn(|k| a[k].intersection(b[k])),
            (Ok(a), _) => a,
            (Err(_), Some(Ok(b))) => b,
            _ => return Err(EncloseFailure::NotContracted(sens)),
        };
        let z = std::array::from_fn(|k| if k < 6 { x[k] } else { mu[k - 6] });
        Ok(Enclosure { z, sens, zt })
    }

    /// Every FK solution in the ball, for every parameter in `p`: the parametric Krawczyk
    /// operator applied from the ball box `X_B` itself, `X <- X ∩ K(X, P)`, which keeps
    /// every zero of `X` (no uniqueness needed). `None`: the intersection is empty, no model
    /// of `p` has a real pose in the ball. The flag says whether `K(X) ⊂ int X` was reached
    /// (then the solution in the ball is unique).
    fn contract_ball(
        &self,
        p: &[Interval; NP],
        zt: &[f64; NZ],
    ) -> std::result::Result<Option<([Interval; 6], bool)>, ()> {
        let pm: [Interval; NP] = points(&mids(p));
        let mut x = self.ball_box();
        let mut unique = false;
        let mut extra = 0;
        for _ in 0..40 {
            let inside = (0..6).all(|k| x[k].contains(zt[k]));
            let y: [f64; 6] = std::array::from_fn(|k| if inside { zt[k] } else { x[k].mid() });
            let mut zy = points(zt);
            for k in 0..6 {
                zy[k] = pt(y[k]);
            }
            let mut zx = zy;
            zx[..6].copy_from_slice(&x);
            let gx = self.geo(&zx, p).map_err(|_| ())?;
            let jx = self.jac_z(&gx, &zx, p);
            let m: Vec<Vec<f64>> = (0..6)
                .map(|i| (0..6).map(|j| jx[i][j].mid()).collect())
                .collect();
            let yinv = float_inverse(&m).ok_or(())?;
            let g0 = self.geo(&zy, &pm).map_err(|_| ())?;
            let h0 = self.residual(&g0, &zy, &pm);
            let gp = self.geo(&zy, p).map_err(|_| ())?;
            let jp = self.jac_p(&gp, &zy);
            let k: [Interval; 6] = std::array::from_fn(|i| {
                let mut s = pt(y[i]);
                for l in 0..6 {
                    s -= pt(yinv[i][l]) * h0[l];
                }
                for c in 0..NP {
                    if p[c].wid() == 0.0 {
                        continue;
                    }
                    s -= y_col(&yinv, i, &jp, 0, c) * (p[c] - pm[c]);
                }
                for j in 0..6 {
                    s += i_minus_yj(&yinv, i, j, &jx, 0, 0) * (x[j] - pt(y[j]));
                }
                s
            });
            if !unique && (0..6).all(|i| k[i].interior(x[i])) {
                unique = true;
            }
            let next: [Interval; 6] = std::array::from_fn(|i| x[i].intersection(k[i]));
            if next.iter().any(|v| v.is_empty()) {
                return Ok(None);
            }
            let shrink = (0..6)
                .map(|i| next[i].wid() / x[i].wid().max(1e-300))
                .fold(0.0f64, f64::max);
            x = next;
            if unique {
                extra += 1;
                if extra >= 2 || shrink > 0.9 {
                    break;
                }
            } else if shrink > 0.9 {
                break;
            }
        }
        Ok(Some((x, unique)))
    }

    /// The affine enclosure of the pose over `p`: `x(p) - x~ ∈ S (p - p~) + r` for every zero
    /// `x(p)` in `x`, where `x~` is the float solution `zt` (which need not lie in `x`). The
    /// expansion is centred at `x^c`, the projection of `x~` onto `x`, so that the segment
    /// from the centre to every zero stays in `x` (the mean-value theorem needs the Jacobian
    /// on it): `S = -mid(Y J_p(x^c, P))` and `r = -Y h(x^c, p~) - (Y J_p - mid)(P - p~) + (I -
    /// Y J_x(X, P))(X - x^c) + (x^c - x~)` (the Krawczyk inclusion at each `p`).
    fn affine(
        &self,
        p: &[Interval; NP],
        pm: &[Interval; NP],
        zt: &[f64; NZ],
        x: &[Interval; 6],
    ) -> Option<(Vec<[f64; NP]>, [Interval; 6])> {
        let zc = centred(zt, x, 0);
        let zti = points(&zc);
        let g0 = self.geo(&zti, pm).ok()?;
        let h0 = self.residual(&g0, &zti, pm);
        let j0 = self.jac_z(&g0, &zti, pm);
        let m: Vec<Vec<f64>> = (0..6)
            .map(|i| (0..6).map(|j| j0[i][j].mid()).collect())
            .collect();
        let y = float_inverse(&m)?;
        let gp = self.geo(&zti, p).ok()?;
        let jp = self.jac_p(&gp, &zti);
        let mut zx = zti;
        zx[..6].copy_from_slice(x);
        let gx = self.geo(&zx, p).ok()?;
        let jx = self.jac_z(&gx, &zx, p);
        let mut s = vec![[0.0; NP]; 6];
        let mut r = [pt(0.0); 6];
        for i in 0..6 {
            let mut ri = pt(0.0);
            for l in 0..6 {
                ri -= pt(y[i][l]) * h0[l];
            }
            for c in 0..NP {
                if p[c].wid() == 0.0 {
                    continue;
                }
                let a = y_col(&y, i, &jp, 0, c);
                s[i][c] = -a.mid();
                ri -= (a - pt(a.mid())) * (p[c] - pm[c]);
            }
            for j in 0..6 {
                ri += i_minus_yj(&y, i, j, &jx, 0, 0) * (x[j] - zti[j]);
            }
            // back from the centre to x~
            r[i] = ri + (zti[i] - pt(zt[i]));
        }
        Some((s, r))
    }

    /// Krawczyk on one block of 6 unknowns (`b = 0`: pose from the FK rows; `b = 6`:
    /// tensions from the statics rows), the other block within `other` (its own block
    /// entries are ignored), parameters in `p`, around the float solution `zt` with its
    /// other block projected onto `other` (so that the expansion's segments stay in the boxes
    /// where the Jacobians are enclosed; written `z~` below):
    /// `K = z~_b - Y [h_b(z~, p~) + J_{b,p}(z~, P)(P - p~) + J_{b,o}(z~_b, O, P)(O - z~_o)] +
    /// (I - Y J_{b,b}(Z_b, O, P))(Z_b - z~_b)`, with every `Y J` formed before it meets its
    /// box. Returns the verified enclosure of the block.
    ///
    /// With `affine = (S, r)` (the other block is the pose, `x(p) - x~ ∈ S (p - p~) + r`,
    /// see [`Model::affine`]), the other-block term is `(Y J_{b,o} S)(P - p~) + (Y J_{b,o}) r`:
    /// the tensions' dependence on the parameters through the pose is then first-order
    /// tight instead of spread over the pose box.
    fn block(
        &self,
        p: &[Interval; NP],
        pm: &[Interval; NP],
        zt: &[f64; NZ],
        other: &[Interval; NZ],
        b: usize,
        affine: Option<&(Vec<[f64; NP]>, [Interval; 6])>,
    ) -> std::result::Result<[Interval; 6], ()> {
        let zt0 = zt;
        let o = 6 - b; // the other block's first index
        let zc = centred(zt, &std::array::from_fn(|k| other[o + k]), o);
        let zt = &zc;
        let zti = points(zt);
        let g0 = self.geo(&zti, pm).map_err(|_| ())?;
        let h0 = self.residual(&g0, &zti, pm);
        let jz0 = self.jac_z(&g0, &zti, pm);
        let m: Vec<Vec<f64>> = (0..6)
            .map(|i| (0..6).map(|j| jz0[b + i][b + j].mid()).collect())
            .collect();
        let y = float_inverse(&m).ok_or(())?;
        // parameter term at z~
        let gp = self.geo(&zti, p).map_err(|_| ())?;
        let jp = self.jac_p(&gp, &zti);
        // other-block term over (z~_b, O, P)
        let mut zo = zti;
        zo[o..o + 6].copy_from_slice(&other[o..o + 6]);
        let go = self.geo(&zo, p).map_err(|_| ())?;
        let jo = self.jac_z(&go, &zo, p);
        let mut base = [pt(0.0); 6];
        for i in 0..6 {
            let mut s = pt(0.0);
            for l in 0..6 {
                s += pt(y[i][l]) * h0[b + l];
            }
            // Y J_{b,o}, row i
            let yjo: [Interval; 6] = std::array::from_fn(|k| {
                (0..6).fold(pt(0.0), |acc, l| acc + pt(y[i][l]) * jo[b + l][o + k])
            });
            for k in 0..NP {
                if p[k].wid() == 0.0 {
                    continue;
                }
                let mut a = y_col(&y, i, &jp, b, k);
                if let Some((sx, _)) = affine {
                    for q in 0..6 {
                        if sx[q][k] != 0.0 {
                            a += yjo[q] * pt(sx[q][k]);
                        }
                    }
                }
                s += a * (p[k] - pm[k]);
            }
            if let Some((_, r)) = affine {
                // the affine form is relative to the float solution `zt0`, the
                // expansion to the centre: x - x^c = (x - x~) + (x~ - x^c)
                for k in 0..6 {
                    s += yjo[k] * (r[k] + (pt(zt0[o + k]) - zti[o + k]));
                }
                base[i] = s;
                continue;
            }
            for k in 0..6 {
                let d = other[o + k] - zti[o + k];
                if d.wid() == 0.0 && d == pt(0.0) {
                    continue;
                }
                let mut a = pt(0.0);
                for l in 0..6 {
                    a += pt(y[i][l]) * jo[b + l][o + k];
                }
                s += a * d;
            }
            base[i] = s;
        }
        // epsilon-inflation around z~_b
        let mut z: [Interval; 6] = std::array::from_fn(|i| {
            let r = 2.0 * base[i].mag() + 1e-14 * (1.0 + zt[b + i].abs());
            zti[b + i] + crate::interval::iv(-r, r)
        });
        for it in 0..10 {
            let mut zz = *other;
            zz[b..b + 6].copy_from_slice(&z);
            let g = self.geo(&zz, p).map_err(|_| ())?;
            let jz = self.jac_z(&g, &zz, p);
            let k: [Interval; 6] = std::array::from_fn(|i| {
                let mut s = pt(zt[b + i]) - base[i];
                for j in 0..6 {
                    s += i_minus_yj(&y, i, j, &jz, b, b) * (z[j] - zti[b + j]);
                }
                s
            });
            if (0..6).all(|i| k[i].interior(z[i])) {
                // tighten once more: K(Z) ∩ Z still holds every solution
                return Ok(if it < 9 {
                    std::array::from_fn(|i| k[i].intersection(z[i]))
                } else {
                    k
                });
            }
            z = std::array::from_fn(|i| {
                let lo = z[i].inf().min(k[i].inf());
                let hi = z[i].sup().max(k[i].sup());
                let w = hi - lo;
                crate::interval::iv(lo - 0.5 * w, hi + 0.5 * w)
            });
            if z.iter()
                .any(|x| !(x.inf().is_finite() && x.sup().is_finite()))
            {
                return Err(());
            }
        }
        Err(())
    }

    /// Step 1: `||I - Y J_x(U, P)||_inf`, below 1 proves at most one FK solution in the
    /// box `U` of `(dc, delta)` for every parameter in `p`.
    fn uniqueness_norm(&self, region: &[Interval; 6], p: &[Interval; NP]) -> f64 {
        let z: [Interval; NZ] = std::array::from_fn(|i| if i < 6 { region[i] } else { pt(0.0) });
        let g = match self.geo(&z, p) {
            Ok(g) => g,
            Err(_) => return f64::INFINITY,
        };
        let jz = self.jac_z(&g, &z, p);
        let m: Vec<Vec<f64>> = (0..6)
            .map(|i| (0..6).map(|j| jz[i][j].mid()).collect())
            .collect();
        let y = match float_inverse(&m) {
            Some(y) => y,
            None => return f64::INFINITY,
        };
        let mut norm = 0.0f64;
        for i in 0..6 {
            let mut s = pt(0.0);
            for j in 0..6 {
                s += pt(i_minus_yj(&y, i, j, &jz, 0, 0).mag());
            }
            norm = norm.max(s.sup());
        }
        norm
    }

    /// Uniqueness of the real FK solution in the ball for every model of `p`: the norm test
    /// on `X_B`, the path parameter bisected up to `depth` times where it fails.
    fn unique_in_ball(&self, p: &[Interval; NP], depth: usize) -> bool {
        if self.uniqueness_norm(&self.ball_box(), p) < 1.0 {
            return true;
        }
        if depth == 0 || p[T].wid() == 0.0 {
            return false;
        }
        let (lo, hi) = (p[T].inf(), p[T].sup());
        let mid = 0.5 * (lo + hi);
        let (mut a, mut b) = (*p, *p);
        a[T] = crate::interval::iv(lo, mid);
        b[T] = crate::interval::iv(mid, hi);
        self.unique_in_ball(&a, depth - 1) && self.unique_in_ball(&b, depth - 1)
    }

    /// The ball box `X_B` of `(dc, delta)`.
    fn ball_box(&self) -> [Interval; 6] {
        let b = crate::interval::iv(-self.ball, self.ball);
        let r = crate::interval::iv(-self.rot, self.rot);
        std::array::from_fn(|i| if i < 3 { b } else { r })
    }

    /// Tensions `tau_j = mu_j (rho_j + eps_j)` over an enclosure.
    fn tensions(&self, e: &[Interval; NZ], p: &[Interval; NP]) -> Result<[Interval; 6]> {
        let (c0, _) = (self.nominal)(p[T])?;
        Ok(std::array::from_fn(|j| {
            let q = 7 * j;
            let dn = sub(
                &add(&c0, &mat_vec(&self.r0, &pt3(self.attach[j]))),
                &pt3(self.anchors[j]),
            );
            let eps = if self.relaxed {
                crate::interval::iv(-self.dlen, self.dlen)
            } else {
                p[q + 6]
            };
            e[6 + j] * (norm3(&dn) + eps)
        }))
    }

    /// The boxes of the relaxed system's parameters over the ball and the real parameter
    /// box `p` (its path parameter included): for every real model in `p` and every pose in
    /// the ball, the FK equation of cable `j` is the nominal one plus `q_j / 2` and its
    /// statics column the nominal one plus `Delta_j`, with `q_j` and `Delta_j` in them.
    fn relaxation(&self, p: &[Interval; NP]) -> Result<[Interval; NP]> {
        let xb = self.ball_box();
        let (c0, _) = (self.nominal)(p[T])?;
        let c = [c0[0] + xb[0], c0[1] + xb[1], c0[2] + xb[2]];
        let (e, _) = rotation_offset(&[xb[3], xb[4], xb[5]]);
        let rmat = mat_mul(&self.r0, &e);
        let mut out = [pt(0.0); NP];
        out[T] = p[T];
        for j in 0..6 {
            let q = 7 * j;
            let alpha = [p[q], p[q + 1], p[q + 2]];
            let beta = [p[q + 3], p[q + 4], p[q + 5]];
            let eps = p[q + 6];
            let (an, bn) = (pt3(self.anchors[j]), pt3(self.attach[j]));
            let rb = mat_vec(&rmat, &bn);
            let v = sub(&add(&c, &rb), &an);
            let rbeta = mat_vec(&rmat, &beta);
            let d = sub(&rbeta, &alpha);
            let rho = norm3(&sub(&add(&c0, &mat_vec(&self.r0, &bn)), &an));
            // |v + d|^2 - (rho + eps)^2 = |v|^2 - rho^2 + q
            out[q + 6] = pt(2.0) * dot3(&v, &d) + (d[0].sqr() + d[1].sqr() + d[2].sqr())
                - pt(2.0) * rho * eps
                - eps.sqr();
            // (R b) x (c - a) - (R B) x (c - A) = (R beta) x (c - A - alpha) - (R B) x alpha
            let m1 = cross3(&rbeta, &sub(&sub(&c, &an), &alpha));
            let m2 = cross3(&rb, &alpha);
            for k in 0..3 {
                out[q + k] = d[k];
                out[q + 3 + k] = m1[k] - m2[k];
            }
        }
        Ok(out)
    }

    /// A witness for tension `i` in the real parameter box `p`: candidates chosen by the
    /// linearisation at the box centre (the corner minimising `mu_i`, then the greedy point
    /// that keeps the linearised pose in the ball), refined by re-linearising, each
    /// certified by a Krawczyk step on the point parameter.
    fn witness(&self, p: &[Interval; NP], i: usize, guess: &[f64; NZ]) -> Option<UncertainWitness> {
        let pm = points(&mids(p));
        let zt = self.newton(&pm, guess)?;
        let sens = self.point_sensitivities(&pm, &zt)?;
        for constrained in [false, true] {
            let mut point = self.descent_point(p, &mids(p), &zt, &sens, i, constrained);
            let mut g = zt;
            for _ in 0..3 {
                let pp = points(&point);
                let Some(zn) = self.newton(&pp, &g) else {
                    break;
                };
                g = zn;
                if let Some(w) = self.certify(&point, &g, i) {
                    return Some(w);
                }
                let Some(s2) = self.point_sensitivities(&pp, &g) else {
                    break;
                };
                let next = self.descent_point(p, &point, &g, &s2, i, constrained);
                if next == point {
                    break;
                }
                point = next;
            }
        }
        None
    }

    /// Float `Y J_p` at a point (so `dz/dp = -Y J_p`).
    fn point_sensitivities(&self, p: &[Interval; NP], zt: &[f64; NZ]) -> Option<Vec<[f64; NP]>> {
        let zti = points(zt);
        let g = self.geo(&zti, p).ok()?;
        let jz = self.jac_z(&g, &zti, p);
        let m: Vec<Vec<f64>> = jz
            .iter()
            .map(|r| r.iter().map(|x| x.mid()).collect())
            .collect();
        let y = float_inverse(&m)?;
        let jp = self.jac_p(&g, &zti);
        Some(
            (0..NZ)
                .map(|row| {
                    std::array::from_fn(|k| (0..NZ).map(|l| y[row][l] * jp[l][k].mid()).sum())
                })
                .collect(),
        )
    }

    /// The point of `p` that the linearisation at `(p0, z0)` says minimises `mu_i`: every
    /// parameter at the end that lowers it; with `constrained`, parameters are taken
    /// greedily (best ratio of tension decrease to pose displacement first) and only as far
    /// as the linearised pose stays within 90% of the ball.
    fn descent_point(
        &self,
        p: &[Interval; NP],
        p0: &[f64; NP],
        z0: &[f64; NZ],
        sens: &[[f64; NP]],
        i: usize,
        constrained: bool,
    ) -> [f64; NP] {
        // d mu_i / dp_k = -sens[6 + i][k]: lowering mu_i means moving p_k along sens.
        let target = |k: usize| {
            if sens[6 + i][k] > 0.0 {
                p[k].sup()
            } else {
                p[k].inf()
            }
        };
        if !constrained {
            return std::array::from_fn(|k| {
                if p[k].wid() == 0.0 || sens[6 + i][k] == 0.0 {
                    p0[k]
                } else {
                    target(k)
                }
            });
        }
        let lim: [f64; 6] = std::array::from_fn(|l| 0.9 * if l < 3 { self.ball } else { self.rot });
        let mut x: [f64; 6] = std::array::from_fn(|l| z0[l]);
        let mut out = *p0;
        let mut order: Vec<usize> = (0..NP)
            .filter(|&k| p[k].wid() > 0.0 && sens[6 + i][k] != 0.0)
            .collect();
        let score = |k: usize| {
            let dmu = sens[6 + i][k].abs();
            let dx: f64 = (0..6).map(|l| sens[l][k].abs() / lim[l]).sum();
            dmu / (dx + 1e-300)
        };
        order.sort_by(|&a, &b| score(b).total_cmp(&score(a)));
        for k in order {
            let step = target(k) - out[k];
            // largest fraction of the step keeping every linearised pose coordinate in lim
            let mut frac = 1.0f64;
            for l in 0..6 {
                let dx = -sens[l][k] * step;
                if dx > 0.0 {
                    frac = frac.min(((lim[l] - x[l]) / dx).max(0.0));
                } else if dx < 0.0 {
                    frac = frac.min(((-lim[l] - x[l]) / dx).max(0.0));
                }
            }
            if frac <= 0.0 {
                continue;
            }
            out[k] += frac * step;
            out[k] = out[k].clamp(p[k].inf(), p[k].sup());
            for l in 0..6 {
                x[l] -= sens[l][k] * frac * step;
            }
        }
        out
    }

    /// Turn a parameter point into exact model values within the bounds, certify its FK
    /// solution in the ball and check that tension `i` is proven negative.
    fn certify(&self, corner: &[f64; NP], guess: &[f64; NZ], i: usize) -> Option<UncertainWitness> {
        debug_assert!(!self.relaxed);
        let t = corner[T];
        let (c0, _) = (self.nominal)(pt(t)).ok()?;
        let mut anchors = Vec::with_capacity(6);
        let mut attachments = Vec::with_capacity(6);
        let mut lengths = Vec::with_capacity(6);
        let mut pp = [pt(0.0); NP];
        pp[T] = pt(t);
        for j in 0..6 {
            let q = 7 * j;
            let mut a = [0.0; 3];
            let mut b = [0.0; 3];
            for l in 0..3 {
                a[l] = inside(self.anchors[j][l], corner[q + l], self.root[q + l].sup());
                b[l] = inside(
                    self.attach[j][l],
                    corner[q + 3 + l],
                    self.root[q + 3 + l].sup(),
                );
                pp[q + l] = pt(a[l]) - pt(self.anchors[j][l]);
                pp[q + 3 + l] = pt(b[l]) - pt(self.attach[j][l]);
            }
            let dn = sub(
                &add(&c0, &mat_vec(&self.r0, &pt3(self.attach[j]))),
                &pt3(self.anchors[j]),
            );
            let rn = norm3(&dn);
            let drho = self.root[q + 6].sup();
            let mut len = rn.mid() + corner[q + 6];
            // exact double within rho +- drho (proven), moved inward if rounding put it out
            for _ in 0..64 {
                let e = pt(len) - rn;
                if e.inf() >= -drho && e.sup() <= drho {
                    break;
                }
                len = if e.sup() > drho {
                    next_down(len)
                } else {
                    next_up(len)
                };
            }
            let e = pt(len) - rn;
            if !(e.inf() >= -drho && e.sup() <= drho) {
                return None;
            }
            pp[q + 6] = e;
            anchors.push(a);
            attachments.push(b);
            lengths.push(len);
        }
        let e = self.enclose(&pp, guess, false).ok()?;
        let xb = self.ball_box();
        if !(0..6).all(|k| e.z[k].subset(xb[k])) {
            return None;
        }
        let tau = self.tensions(&e.z, &pp).ok()?;
        if !(tau[i].sup() < 0.0) {
            return None;
        }
        Some(UncertainWitness {
            cable: self.cables[i],
            anchors,
            attachments,
            lengths,
            t: if self.root[T].wid() > 0.0 {
                Some(t)
            } else {
                None
            },
            nominal_position: mids(&c0),
            position: [c0[0] + e.z[0], c0[1] + e.z[1], c0[2] + e.z[2]],
            rotation_offset: [e.z[3], e.z[4], e.z[5]],
            tensions: tau.to_vec(),
        })
    }
}

fn next_up(x: f64) -> f64 {
    let b = x.to_bits();
    f64::from_bits(if x >= 0.0 { b + 1 } else { b - 1 })
}

fn next_down(x: f64) -> f64 {
    -next_up(-x)
}

/// `centre + offset` as an exact double proven within `centre +- radius` (moved toward the
/// centre where rounding put it out).
fn inside(centre: f64, offset: f64, radius: f64) -> f64 {
    let mut x = centre + offset;
    for _ in 0..64 {
        let d = pt(x) - pt(centre);
        if d.inf() >= -radius && d.sup() <= radius {
            return x;
        }
        x = if x > centre { next_down(x) } else { next_up(x) };
    }
    centre
}

/// What one verdict found over the whole parameter box.
struct Outcome {
    verdict: Verdict,
    tensions: Option<[Interval; 6]>,
    z: Option<[Interval; NZ]>,
    unique: bool,
    witness: Option<UncertainWitness>,
    reason: Option<String>,
    boxes: usize,
    /// Some enclosure of real poses was not inside the ball.
    leaves_ball: bool,
}

fn check_bounds(b: &Bounds, opt: &UncertainOptions) -> Result<()> {
    for (name, v) in [
        ("--dA", b.anchor),
        ("--dB", b.attachment),
        ("--drho", b.length),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(Error::argument(
                name,
                format!("expected a bound in metres, finite and >= 0, found {v}"),
            ));
        }
    }
    if !(opt.ball.is_finite() && opt.ball > 0.0) {
        return Err(Error::argument(
            "--ball",
            format!(
                "expected a radius in metres, finite and > 0, found {}",
                opt.ball
            ),
        ));
    }
    if let Some(r) = opt.ball_rotation {
        if !(r.is_finite() && r > 0.0 && r < 0.5) {
            return Err(Error::argument(
                "--ball-rotation",
                format!("expected an angle bound in (0, 0.5) radians, found {r}"),
            ));
        }
    }
    if !(opt.slack_margin.is_finite() && opt.slack_margin >= 0.0) {
        return Err(Error::argument(
            "--slack-margin",
            format!(
                "expected a length in metres, finite and >= 0, found {}",
                opt.slack_margin
            ),
        ));
    }
    if opt.max_boxes == 0 {
        return Err(Error::argument("--max-boxes", "expected at least 1 box"));
    }
    if !(opt.scale_tol.is_finite() && opt.scale_tol > 0.0 && opt.scale_tol < 1.0) {
        return Err(Error::argument(
            "--scale-tol",
            format!(
                "expected a relative precision in (0, 1), found {}",
                opt.scale_tol
            ),
        ));
    }
    Ok(())
}

/// The model of a CC for given bounds; `t` is the path parameter range (`[0, 0]` at a pose).
fn model<'a>(
    robot: &Robot,
    rotation: &Rotation,
    cables: &[usize],
    b: &Bounds,
    opt: &UncertainOptions,
    t: Interval,
    nominal: &'a NominalFn<'a>,
) -> Result<Model<'a>> {
    let mut anchors = [[0.0; 3]; 6];
    let mut attach = [[0.0; 3]; 6];
    let mut rmax = 0.0f64;
    for (j, &c) in cables.iter().enumerate() {
        anchors[j] = robot.cables()[c - 1].anchor;
        attach[j] = robot.cables()[c - 1].attachment;
        rmax = rmax.max(attach[j].iter().map(|x| x * x).sum::<f64>().sqrt());
    }
    let rot = match opt.ball_rotation {
        Some(r) => r,
        None => {
            if !(rmax > 0.0) {
                return Err(Error::argument("--ball-rotation", "every attachment of the CC is at C, so the orientation is not determined by the lengths: give --ball-rotation"));
            }
            (opt.ball / rmax).min(0.49)
        }
    };
    let mut root = [pt(0.0); NP];
    for j in 0..6 {
        let q = 7 * j;
        for l in 0..3 {
            root[q + l] = crate::interval::iv(-b.anchor, b.anchor);
            root[q + 3 + l] = crate::interval::iv(-b.attachment, b.attachment);
        }
        root[q + 6] = crate::interval::iv(-b.length, b.length);
    }
    root[T] = t;
    Ok(Model {
        cables: cables.to_vec(),
        anchors,
        attach,
        r0: rotation.matrix(),
        com: robot.center_of_mass(),
        fz: -(pt(robot.mass()) * pt(robot.gravity())),
        nominal,
        root,
        ball: opt.ball,
        rot,
        relaxed: false,
        dlen: b.length,
    })
}

/// One verdict: branch and bound over the relaxed system.
///
/// The 42 parameters act on the FK equation of cable `j` only through the scalar `q_j`
/// (its value is `2 v_j.(R beta_j - alpha_j) + |R beta_j - alpha_j|^2 - 2 rho_j eps_j -
/// eps_j^2`), and on the statics through the column perturbations `Delta_j`; over the ball
/// both are enclosed ([`Model::relaxation`]). The **relaxed system** (nominal geometry plus
/// `q_j / 2` and `Delta_j`, with `q` and `Delta` free in their boxes) has every real
/// solution in the ball among its solutions, so positivity on it proves robustness; the
/// branch and bound needs to bisect only the 6 `q_j` (and `t` on a path) instead of 42
/// parameters. Each box gets the parametric Krawczyk enclosure `Z` of its solutions
/// (intersected with its parent's), and injectivity of the nominal FK map on `U =
/// hull(X_B, Z_x)` makes `Z` hold every real solution of the ball. Then: tensions positive
/// on `Z`: proven; `Z_x` disjoint from the ball: no real pose in the ball for these `q`;
/// otherwise a witness is sought in the real model, and failing that the box is bisected.
fn decide(real: &Model, max_boxes: usize) -> Result<Outcome> {
    struct Node {
        p: [Interval; NP],
        guess: [f64; NZ],
        parent: Option<[Interval; NZ]>,
    }
    let rm = Model {
        relaxed: true,
        root: real.relaxation(&real.root)?,
        ..real.clone()
    };
    let xb = real.ball_box();
    let mut out = Outcome {
        verdict: Verdict::Robust,
        tensions: None,
        z: None,
        unique: false,
        witness: None,
        reason: None,
        boxes: 0,
        leaves_ball: false,
    };
    let mut stack = vec![Node {
        p: rm.root,
        guess: [0.0; NZ],
        parent: None,
    }];
    let mut hull_tau: Option<[Interval; 6]> = None;
    let mut hull_z: Option<[Interval; NZ]> = None;
    let mut undecided: Option<String> = None;
    let mut attempts = 0usize;
    let is_path = real.root[T].wid() > 0.0;
    let split = |node: &Node,
                 k: usize,
                 guess: [f64; NZ],
                 parent: Option<[Interval; NZ]>,
                 stack: &mut Vec<Node>| {
        let (lo, hi) = (node.p[k].inf(), node.p[k].sup());
        let mid = 0.5 * (lo + hi);
        let mut a = node.p;
        let mut b = node.p;
        a[k] = crate::interval::iv(lo, mid);
        b[k] = crate::interval::iv(mid, hi);
        stack.push(Node {
            p: b,
            guess,
            parent,
        });
        stack.push(Node {
            p: a,
            guess,
            parent,
        });
    };
    // The real box with the node's path parameter (for witnesses and relaxations).
    let real_box = |t: Interval| -> [Interval; NP] {
        let mut p = real.root;
        p[T] = t;
        p
    };
    // A witness for the first tension that has one, in the real box at `t`.
    let try_witness = |t: Interval,
                       order: &[usize],
                       guess: &[f64; NZ],
                       attempts: &mut usize|
     -> Option<UncertainWitness> {
        *attempts += 1;
        let rb = real_box(t);
        order.iter().find_map(|&i| real.witness(&rb, i, guess))
    };
    // At the root, a witness is looked for first: a CC that is not robust is usually
    // shown so at once by the linearisation's worst model.
    let mut root_order: Vec<usize> = (0..6).collect();
    if let Some(z0) = real.newton(&points(&mids(&real.root)), &[0.0; NZ]) {
        let tau0 = real.tensions(&points(&z0), &points(&mids(&real.root)))?;
        root_order.sort_by(|&a, &b| tau0[a].mid().total_cmp(&tau0[b].mid()));
        if let Some(w) = try_witness(real.root[T], &root_order[..2], &z0, &mut attempts) {
            return Ok(not_robust(out, w, real));
        }
    }
    while let Some(mut node) = stack.pop() {
        out.boxes += 1;
        if is_path && out.boxes > 1 {
            // a narrower path interval: tighter relaxation
            let r = real.relaxation(&real_box(node.p[T]))?;
            for k in 0..NP {
                if k != T {
                    node.p[k] = node.p[k].intersection(r[k]);
                }
            }
        }
        let budget_left = out.boxes + stack.len() + 2 <= max_boxes;
        let e = match rm.enclose(&node.p, &node.guess, true) {
            Ok(mut e) => {
                if let Some(pz) = node.parent {
                    e.z = std::array::from_fn(|k| e.z[k].intersection(pz[k]));
                }
                e
            }
            Err(f) => {
                let (why, sens) = match f {
                    EncloseFailure::OutsideBall => continue,
                    EncloseFailure::NoFloatSolution => ("no forward-kinematics solution was found near the nominal pose (Newton failed)", None),
                    EncloseFailure::NotContracted(s) => ("the Krawczyk test did not verify the pose and tensions over a parameter box", Some(s)),
                };
                if budget_left {
                    let k = split_choice(&node.p, sens.as_deref(), None);
                    split(&node, k, node.guess, node.parent, &mut stack);
                } else {
                    undecided
                        .get_or_insert_with(|| format!("{why}; box budget of {max_boxes} spent"));
                }
                continue;
            }
        };
        if out.boxes == 1 {
            out.z = Some(e.z);
        }
        let zx: [Interval; 6] = std::array::from_fn(|k| e.z[k]);
        if !(0..6).all(|k| zx[k].interior(xb[k])) {
            out.leaves_ball = true;
        }
        // Z holds every real solution of the ball (injectivity, or contraction from the ball).
        let tau = rm.tensions(&e.z, &node.p)?;
        if out.boxes == 1 {
            out.tensions = Some(tau);
        }
        if (0..6).any(|k| zx[k].disjoint(xb[k])) {
            continue; // no real pose in the ball for these models
        }
        if tau.iter().all(|x| x.inf() > 0.0) {
            hull_tau = Some(match hull_tau {
                None => tau,
                Some(h) => std::array::from_fn(|k| h[k].convex_hull(tau[k])),
            });
            hull_z = Some(match hull_z {
                None => e.z,
                Some(h) => std::array::from_fn(|k| h[k].convex_hull(e.z[k])),
            });
            continue;
        }
        let mut order: Vec<usize> = (0..6).filter(|&k| !(tau[k].inf() > 0.0)).collect();
        order.sort_by(|&a, &b| {
            (tau[a].inf() / tau[a].wid().max(1e-300))
                .total_cmp(&(tau[b].inf() / tau[b].wid().max(1e-300)))
        });
        let negative = tau.iter().any(|x| x.sup() < 0.0);
        if (negative || !budget_left) && attempts < 64 {
            if let Some(w) = try_witness(
                node.p[T],
                &order,
                &real
                    .newton(&points(&mids(&real_box(node.p[T]))), &e.zt)
                    .unwrap_or(e.zt),
                &mut attempts,
            ) {
                return Ok(not_robust(out, w, real));
            }
        }
        let i = order[0];
        if !budget_left {
            undecided.get_or_insert_with(|| {
                format!(
                    "the tension of cable {} is neither proven positive nor proven negative over the bounds (enclosure {} on a box of the relaxed system{}; no witness found); box budget of {max_boxes} spent",
                    real.cables[i],
                    fmt_iv(tau[i]),
                    if is_path { format!(", t in [{}, {}]", node.p[T].inf(), node.p[T].sup()) } else { String::new() }
                )
            });
            continue;
        }
        let k = split_choice(&node.p, Some(&e.sens), Some(6 + i));
        split(&node, k, e.zt, Some(e.z), &mut stack);
    }
    out.unique = real.unique_in_ball(&real.root, 6);
    if let Some(r) = undecided {
        out.verdict = Verdict::Undecided;
        out.reason = Some(r);
        return Ok(out);
    }
    // Tighten the reported enclosures with the union over the proven boxes (boxes whose
    // poses all leave the ball carry nothing to prove and are not in the union).
    out.tensions = hull_tau.map(|h| match out.tensions {
        Some(r) => std::array::from_fn(|k| h[k].intersection(r[k])),
        None => h,
    });
    out.z = hull_z.map(|h| match out.z {
        Some(r) => std::array::from_fn(|k| h[k].intersection(r[k])),
        None => h,
    });
    if hull_tau.is_none() {
        out.reason = Some("no model within the bounds has its real pose in the ball: nothing to prove (enlarge --ball)".into());
    } else if out.leaves_ball {
        out.reason = Some("the enclosure of the real poses reaches the edge of the ball: models whose real pose lies beyond it are not covered (enlarge --ball to include them)".into());
    }
    Ok(out)
}

fn not_robust(mut out: Outcome, w: UncertainWitness, real: &Model) -> Outcome {
    let k = real.cables.iter().position(|&c| c == w.cable).unwrap_or(0);
    out.verdict = Verdict::NotRobust;
    out.reason = Some(format!(
        "the tension of cable {} is proven negative ({}) for a model within the bounds{}, with the real pose in the ball",
        w.cable,
        fmt_iv(w.tensions[k]),
        w.t.map(|t| format!(" at t = {t}")).unwrap_or_default()
    ));
    out.witness = Some(w);
    out.unique = real.unique_in_ball(&real.root, 6);
    out
}

/// The parameter of the relaxed system to bisect: among the `q_j` and `t`, the one with the
/// largest effect (from the float sensitivities `sens`) on row `row`, or on all rows
/// relative to their total when `row` is `None`; the widest when no sensitivity is known.
fn split_choice(p: &[Interval; NP], sens: Option<&[[f64; NP]]>, row: Option<usize>) -> usize {
    let cand: Vec<usize> = (0..6)
        .map(|j| 7 * j + 6)
        .chain(std::iter::once(T))
        .filter(|&k| p[k].wid() > 0.0)
        .collect();
    let Some(s) = sens else {
        return *cand
            .iter()
            .max_by(|&&a, &&b| p[a].wid().total_cmp(&p[b].wid()))
            .unwrap_or(&6);
    };
    let score = |k: usize| -> f64 {
        match row {
            Some(r) => s[r][k].abs() * p[k].wid(),
            None => (0..NZ)
                .map(|r| {
                    let tot: f64 = cand.iter().map(|&c| s[r][c].abs() * p[c].wid()).sum();
                    s[r][k].abs() * p[k].wid() / (tot + 1e-300)
                })
                .sum(),
        }
    };
    *cand
        .iter()
        .max_by(|&&a, &&b| score(a).total_cmp(&score(b)))
        .unwrap_or(&6)
}

fn fmt_iv(x: Interval) -> String {
    format!("[{:.6e}, {:.6e}] N", x.inf(), x.sup())
}

/// Slackness of the cables outside the CC over the enclosure of the real pose.
fn slack_checks(
    robot: &Robot,
    m: &Model,
    z: &[Interval; NZ],
    b: &Bounds,
    slack_margin: f64,
    c0: [Interval; 3],
) -> Vec<SlackCheck> {
    let (e, _) = rotation_offset(&[z[3], z[4], z[5]]);
    let rmat = mat_mul(&m.r0, &e);
    let c = [c0[0] + z[0], c0[1] + z[1], c0[2] + z[2]];
    let da = crate::interval::iv(-b.anchor, b.anchor);
    let db = crate::interval::iv(-b.attachment, b.attachment);
    let mut out = Vec::new();
    for (k, cable) in robot.cables().iter().enumerate() {
        if m.cables.contains(&(k + 1)) {
            continue;
        }
        let a = [
            pt(cable.anchor[0]) + da,
            pt(cable.anchor[1]) + da,
            pt(cable.anchor[2]) + da,
        ];
        let bb = [
            pt(cable.attachment[0]) + db,
            pt(cable.attachment[1]) + db,
            pt(cable.attachment[2]) + db,
        ];
        let d = norm3(&sub(&add(&c, &mat_vec(&rmat, &bb)), &a));
        let dn = norm3(&sub(
            &add(&c0, &mat_vec(&m.r0, &pt3(cable.attachment))),
            &pt3(cable.anchor),
        ));
        // commanded length L = rho_nom + margin; real length within L +- drho; slack iff
        // distance < real length, proven when sup(d) < inf(rho_nom + margin - drho).
        let commanded = dn + pt(slack_margin);
        let real_lo = commanded - pt(b.length);
        let suff = d - dn + pt(b.length);
        out.push(SlackCheck {
            cable: k + 1,
            commanded_length: commanded.mid(),
            max_distance: d.sup(),
            sufficient_margin: suff.sup().max(0.0),
            slack: d.sup() < real_lo.inf(),
        });
    }
    out
}

/// Criterion 3 for one CC at a pose.
pub fn uncertain(
    robot: &Robot,
    pose: &Pose,
    cables: &[usize],
    opt: &UncertainOptions,
) -> Result<CcUncertain> {
    let cc = check_cc(robot, cables, "--cc")?;
    check_bounds(&opt.bounds, opt)?;
    let g = pose_geometry(robot, pose)?;
    let nominal_status = crate::statics::cc_tensions(&g, &cc).status;
    for &c in &cc {
        if !(g.rho[c - 1].inf() > opt.bounds.length) {
            return Err(Error::argument(
                "--drho",
                format!(
                    "the length bound {} m is not smaller than the length of cable {c} ({} m)",
                    opt.bounds.length,
                    g.rho[c - 1].mid()
                ),
            ));
        }
    }
    let c0 = pt3(pose.position);
    let zero = [pt(0.0); 3];
    let nominal = move |_t: Interval| -> Result<([Interval; 3], [Interval; 3])> { Ok((c0, zero)) };
    let m = model(
        robot,
        &pose.rotation,
        &cc,
        &opt.bounds,
        opt,
        pt(0.0),
        &nominal,
    )?;
    let o = decide(&m, opt.max_boxes)?;
    Ok(report(robot, &m, o, nominal_status, &opt.bounds, opt, c0))
}

fn report(
    robot: &Robot,
    m: &Model,
    o: Outcome,
    nominal_status: Status,
    b: &Bounds,
    opt: &UncertainOptions,
    c0: [Interval; 3],
) -> CcUncertain {
    // Only the real poses in the ball are considered (SPEC section 5).
    let xb = m.ball_box();
    let z_ball: Option<[Interval; NZ]> = o.z.map(|z| {
        std::array::from_fn(|k| {
            if k < 6 {
                z[k].intersection(xb[k])
            } else {
                z[k]
            }
        })
    });
    let slack = match (&z_ball, o.verdict) {
        (Some(z), Verdict::Robust) => slack_checks(robot, m, z, b, opt.slack_margin, c0),
        _ => Vec::new(),
    };
    CcUncertain {
        cables: m.cables.clone(),
        verdict: o.verdict,
        nominal_status,
        tensions: o.tensions.map(|t| t.to_vec()),
        position: z_ball.map(|z| [c0[0] + z[0], c0[1] + z[1], c0[2] + z[2]]),
        rotation_offset: z_ball.map(|z| [z[3], z[4], z[5]]),
        unique_in_ball: o.unique,
        ball: m.ball,
        ball_rotation: m.rot,
        witness: o.witness,
        reason: o.reason,
        boxes: o.boxes,
        slack,
        max_scale: None,
    }
}

/// The margin: bisection on the uniform scale `s` of the bounds, on proven verdicts
/// (robustness is monotone in `s`: the parameter boxes are nested).
pub fn max_scale<F>(opt: &UncertainOptions, mut verdict_at: F) -> ScaleMargin
where
    F: FnMut(f64) -> Verdict,
{
    let mut lo = 0.0f64; // proven robust (0: nominal only)
    let mut hi: Option<f64> = None; // proven not robust
    let mut undecided_at: Option<f64> = None;
    let mut search_hi: Option<f64> = None; // smallest scale not proven robust
    let mut n = 0;
    let mut s = 1.0f64;
    // bracket
    loop {
        n += 1;
        match verdict_at(s) {
            Verdict::Robust => {
                lo = s;
                if s >= opt.scale_cap {
                    break;
                }
                s = (s * 2.0).min(opt.scale_cap);
            }
            v => {
                if v == Verdict::NotRobust {
                    hi = Some(s);
                } else {
                    undecided_at = Some(undecided_at.map_or(s, |u: f64| u.min(s)));
                }
                search_hi = Some(s);
                if lo > 0.0 || s < 1e-6 {
                    break;
                }
                s *= 0.5;
                if lo == 0.0 && n > 40 {
                    break;
                }
                // keep halving until proven robust
                continue;
            }
        }
        if search_hi.is_some() {
            break;
        }
    }
    // bisect between lo (robust) and search_hi (not proven robust)
    if let Some(mut up) = search_hi {
        while lo > 0.0 && up - lo > opt.scale_tol * lo && n < 60 {
            let s = 0.5 * (lo + up);
            n += 1;
            match verdict_at(s) {
                Verdict::Robust => lo = s,
                Verdict::NotRobust => {
                    hi = Some(hi.map_or(s, |h: f64| h.min(s)));
                    up = s;
                }
                Verdict::Undecided => {
                    undecided_at = Some(undecided_at.map_or(s, |u: f64| u.min(s)));
                    up = s;
                }
            }
        }
    }
    ScaleMargin {
        lo,
        hi,
        undecided_at,
        evaluations: n,
    }
}

/// Criterion 3 at a pose with the margin `max_scale` of the CC.
pub fn uncertain_with_margin(
    robot: &Robot,
    pose: &Pose,
    cables: &[usize],
    opt: &UncertainOptions,
) -> Result<CcUncertain> {
    let mut r = uncertain(robot, pose, cables, opt)?;
    // A scale whose bounds leave the domain (e.g. drho longer than a cable) counts as
    // undecided: the nominal bounds' errors were reported by the first call.
    // Scale 1 is the verdict just computed (with the full budget); the others get a
    // twentieth (an undecided step spends all of its budget).
    let first = r.verdict;
    let margin = max_scale(opt, |s| {
        if s == 1.0 {
            return first;
        }
        let o = UncertainOptions {
            bounds: opt.bounds.scaled(s),
            max_boxes: (opt.max_boxes / 20).max(1),
            ..opt.clone()
        };
        uncertain(robot, pose, cables, &o)
            .map(|r| r.verdict)
            .unwrap_or(Verdict::Undecided)
    });
    r.max_scale = Some(margin);
    Ok(r)
}

/// Criterion 3 for every CC valid at the pose (nominal model), with margins, best margin
/// first (by the proven lower bound). The CCs run in parallel on all cores (rayon).
pub fn uncertain_rank(
    robot: &Robot,
    pose: &Pose,
    opt: &UncertainOptions,
) -> Result<Vec<CcUncertain>> {
    use rayon::prelude::*;
    let ccs = crate::statics::configurations(robot, pose)?;
    // one CC per core (RAYON_NUM_THREADS limits them)
    let valid: Vec<&Vec<usize>> = ccs
        .iter()
        .filter(|c| c.status == Status::Valid)
        .map(|c| &c.cables)
        .collect();
    let mut out = valid
        .par_iter()
        .map(|cc| uncertain_with_margin(robot, pose, cc, opt))
        .collect::<Result<Vec<_>>>()?;
    out.sort_by(|a, b| {
        let ka = a.max_scale.as_ref().map_or(0.0, |m| m.lo);
        let kb = b.max_scale.as_ref().map_or(0.0, |m| m.lo);
        kb.total_cmp(&ka).then_with(|| a.cables.cmp(&b.cables))
    });
    Ok(out)
}

/// Criterion 3 along a path: the nominal position follows `nominal(t)` for `t` in `t`,
/// orientation `rotation`, nominal lengths those of the nominal model at `c0(t)`; `t` is
/// one more uncertain parameter. `path_check` validates the path (frame) beforehand.
pub fn uncertain_along(
    robot: &Robot,
    rotation: &Rotation,
    cables: &[usize],
    t: (f64, f64),
    nominal: &NominalFn,
    opt: &UncertainOptions,
) -> Result<CcUncertain> {
    let cc = check_cc(robot, cables, "--cc")?;
    check_bounds(&opt.bounds, opt)?;
    let m = model(
        robot,
        rotation,
        &cc,
        &opt.bounds,
        opt,
        crate::interval::iv(t.0, t.1),
        nominal,
    )?;
    let (c_all, _) = nominal(crate::interval::iv(t.0, t.1))?;
    for (j, &c) in cc.iter().enumerate() {
        let dn = sub(
            &add(&c_all, &mat_vec(&m.r0, &pt3(m.attach[j]))),
            &pt3(m.anchors[j]),
        );
        if !(norm3(&dn).inf() > opt.bounds.length) {
            return Err(Error::argument("--drho", format!("the length bound {} m is not proven smaller than the length of cable {c} along the path", opt.bounds.length)));
        }
    }
    let o = decide(&m, opt.max_boxes)?;
    // Validity on the whole path is checked by the caller (criteria::path_uncertain).
    let mut r = report(robot, &m, o, Status::Valid, &opt.bounds, opt, c_all);
    // The slack lengths along a path are per portion (`cablerank plan`); the position
    // enclosure is then over the whole path.
    r.slack.clear();
    Ok(r)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn example() -> Robot {
        let p = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../examples/merlet2015-8cable.toml"
        );
        Robot::load(p).unwrap()
    }

    /// The proof gap of issue 12: the expansions of `affine` and of the other-block term of
    /// `block` must hold for every zero in the pose box `X` even when the float solution
    /// `zt` at the box centre lies outside `X` (which happens when `contract_ball` returns
    /// `X ∩ K`). Here `X` is a tiny box around the pose of one corner model `p*` of a wide
    /// relaxed box, far from `zt`: the mean-value theorem needs the Jacobian on the segment
    /// from `zt` to `x(p*)`, which a Jacobian enclosed over `X` alone misses by a
    /// second-order term (about `|x(p*) - zt|^2 / |v|`, 1e-4 m here).
    #[test]
    fn expansions_hold_when_the_centre_is_outside_the_pose_box() {
        let robot = example();
        let c0 = pt3([0.0, 1.0, 2.0]);
        let zero = [pt(0.0); 3];
        let nominal = move |_t: Interval| -> Result<([Interval; 3], [Interval; 3])> {
            Ok((c0, zero))
        };
        let opt = UncertainOptions {
            bounds: Bounds {
                anchor: 0.02,
                attachment: 0.001,
                length: 0.005,
            },
            ball: 0.1,
            ..UncertainOptions::default()
        };
        let real = model(
            &robot,
            &Rotation::identity(),
            &[3, 4, 5, 6, 7, 8],
            &opt.bounds,
            &opt,
            pt(0.0),
            &nominal,
        )
        .unwrap();
        let rm = Model {
            relaxed: true,
            root: real.relaxation(&real.root).unwrap(),
            ..real.clone()
        };
        let p = rm.root;
        let pm = points(&mids(&p));
        let zt = rm.newton(&pm, &[0.0; NZ]).unwrap();
        // the corner model: every q_j at the end that moves the pose most (the position
        // coordinate most sensitive to them, by the float sensitivities), Delta at the centre
        let sens = rm.point_sensitivities(&pm, &zt).unwrap();
        let effect = |l: usize| -> f64 {
            (0..6)
                .map(|j| (sens[l][7 * j + 6] * p[7 * j + 6].wid()).abs())
                .sum()
        };
        let l = (0..3).max_by(|&a, &b| effect(a).total_cmp(&effect(b))).unwrap();
        let mut ps = mids(&p);
        for j in 0..6 {
            let q = 7 * j + 6;
            ps[q] = if sens[l][q] < 0.0 { p[q].sup() } else { p[q].inf() };
        }
        let zs = rm.newton(&points(&ps), &zt).unwrap();
        let d = (0..3).map(|k| (zs[k] - zt[k]).abs()).fold(0.0, f64::max);
        assert!(d > 0.01, "the corner pose is only {d} m from the centre");
        let x: [Interval; 6] =
            std::array::from_fn(|k| crate::interval::iv(zs[k] - 1e-9, zs[k] + 1e-9));
        // affine: x(p*) - zt in S (p* - p~) + r
        let (s, r) = rm.affine(&p, &pm, &zt, &x).unwrap();
        for i in 0..6 {
            let mut v = pt(zs[i]) - pt(zt[i]);
            for c in 0..NP {
                v -= pt(s[i][c]) * (pt(ps[c]) - pm[c]);
            }
            let v = v + crate::interval::iv(-1e-8, 1e-8);
            assert!(
                !v.disjoint(r[i]),
                "affine, row {i}: x(p*) - zt - S (p* - p~) = {v:?} not in r = {:?}",
                r[i]
            );
        }
        // block of the tensions with the pose box X: mu(p*) inside
        let mut other = points(&zt);
        other[..6].copy_from_slice(&x);
        let mu = rm.block(&p, &pm, &zt, &other, 6, None).unwrap();
        let aff = rm.affine(&p, &pm, &zt, &x).unwrap();
        let mu2 = rm.block(&p, &pm, &zt, &other, 6, Some(&aff)).unwrap();
        for k in 0..6 {
            let m = crate::interval::iv(zs[6 + k] - 1e-9, zs[6 + k] + 1e-9);
            assert!(!m.disjoint(mu[k]), "block, mu {k}: {} not in {:?}", zs[6 + k], mu[k]);
            assert!(!m.disjoint(mu2[k]), "block (affine), mu {k}: {} not in {:?}", zs[6 + k], mu2[k]);
        }
    }

    /// The hand-written Jacobians agree with central differences of the residual.
    #[test]
    fn jacobians_match_finite_differences() {
        let robot = example();
        let c0 = pt3([0.0, 1.0, 2.0]);
        let zero = [pt(0.0); 3];
        let dc = [pt(0.1), pt(-0.2), pt(0.05)];
        let nominal = move |t: Interval| -> Result<([Interval; 3], [Interval; 3])> {
            Ok((
                [c0[0] + t * dc[0], c0[1] + t * dc[1], c0[2] + t * dc[2]],
                dc,
            ))
        };
        let _ = zero;
        let opt = UncertainOptions::default();
        let rot = Rotation::from_rpy_deg([5.0, -3.0, 10.0]).unwrap();
        let m = model(
            &robot,
            &rot,
            &[3, 4, 5, 6, 7, 8],
            &opt.bounds,
            &opt,
            pt(0.0),
            &nominal,
        )
        .unwrap();
        let z0: [f64; NZ] = [
            0.01, -0.02, 0.005, 0.01, -0.02, 0.03, 1.0, 2.0, 0.5, 1.5, 0.7, 0.3,
        ];
        let mut p0 = [0.0; NP];
        for k in 0..NP {
            p0[k] = 0.001 * ((k as f64) * 0.7).sin();
        }
        p0[T] = 0.3;
        let h = |z: &[f64; NZ], p: &[f64; NP]| -> [f64; NZ] {
            let (zi, pi) = (points(z), points(p));
            mids(&m.residual(&m.geo(&zi, &pi).unwrap(), &zi, &pi))
        };
        let g = m.geo(&points(&z0), &points(&p0)).unwrap();
        let jz = m.jac_z(&g, &points(&z0), &points(&p0));
        let jp = m.jac_p(&g, &points(&z0));
        let eps = 1e-6;
        for k in 0..NZ {
            let (mut a, mut b) = (z0, z0);
            a[k] += eps;
            b[k] -= eps;
            let (ha, hb) = (h(&a, &p0), h(&b, &p0));
            for i in 0..NZ {
                let fd = (ha[i] - hb[i]) / (2.0 * eps);
                assert!(
                    (fd - jz[i][k].mid()).abs() < 1e-6 * (1.0 + fd.abs()),
                    "dz: row {i} col {k}: fd {fd} vs {}",
                    jz[i][k].mid()
                );
            }
        }
        for k in 0..NP {
            let (mut a, mut b) = (p0, p0);
            a[k] += eps;
            b[k] -= eps;
            let (ha, hb) = (h(&z0, &a), h(&z0, &b));
            for i in 0..NZ {
                let fd = (ha[i] - hb[i]) / (2.0 * eps);
                assert!(
                    (fd - jp[i][k].mid()).abs() < 1e-6 * (1.0 + fd.abs()),
                    "dp: row {i} col {k}: fd {fd} vs {}",
                    jp[i][k].mid()
                );
            }
        }
    }
}
