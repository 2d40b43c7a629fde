//! The Hessians of the real model's rows in one cable's 13 local variables, and the bound of
//! the second-order terms built from them (module `direct`, issue 12).

use super::model::*;
use crate::interval::{cross3, dot3, pt, IVec3, Interval};

/// The second derivatives `E_mn` of `E(delta) = Rz Ry Rx` (see [`rotation_offset`]).
pub(super) fn rotation_second(d: &[Interval; 3]) -> [[Mat3; 3]; 3] {
    let (z, o) = (pt(0.0), pt(1.0));
    let (sa, ca) = (d[0].sin(), d[0].cos());
    let (sb, cb) = (d[1].sin(), d[1].cos());
    let (sc, cc) = (d[2].sin(), d[2].cos());
    let rx = [[o, z, z], [z, ca, -sa], [z, sa, ca]];
    let rx1 = [[z, z, z], [z, -sa, -ca], [z, ca, -sa]];
    let rx2 = [[z, z, z], [z, -ca, sa], [z, -sa, -ca]];
    let ry = [[cb, z, sb], [z, o, z], [-sb, z, cb]];
    let ry1 = [[-sb, z, cb], [z, z, z], [-cb, z, -sb]];
    let ry2 = [[-cb, z, -sb], [z, z, z], [sb, z, -cb]];
    let rz = [[cc, -sc, z], [sc, cc, z], [z, z, o]];
    let rz1 = [[-sc, -cc, z], [cc, -sc, z], [z, z, z]];
    let rz2 = [[-cc, sc, z], [-sc, -cc, z], [z, z, z]];
    // factor k of the product (z, y, x) differentiated `n_k` times
    let pick = |n: [usize; 3]| -> Mat3 {
        let x = [&rx, &rx1, &rx2][n[0]];
        let y = [&ry, &ry1, &ry2][n[1]];
        let w = [&rz, &rz1, &rz2][n[2]];
        mat_mul(w, &mat_mul(y, x))
    };
    std::array::from_fn(|m| {
        std::array::from_fn(|k| {
            let mut n = [0; 3];
            n[m] += 1;
            n[k] += 1;
            pick(n)
        })
    })
}

/// The Hessian of FK row `j`, `(|v_j|^2 - (rho_j + eps_j)^2) / 2`, in its 13 local
/// variables (see [`Derivatives`]; `g` and `der` enclosed over the same box).
pub(super) fn fk_hessian(g: &Geo, j: usize, der: &Derivatives) -> Vec<Vec<Interval>> {
    let mut h = vec![vec![pt(0.0); 13]; 13];
    for a in 0..13 {
        for c in a..13 {
            let mut x = dot3(&der.dv[a], &der.dv[c]) + dot3(&g.v[j], &der.d2r[a][c]);
            if a == 12 && c == 12 {
                x -= pt(1.0); // -(rho + eps)^2 / 2
            }
            h[a][c] = x;
            h[c][a] = x;
        }
    }
    h
}

/// The Hessians of cable `j`'s statics terms, the force `mu_j v_j` (rows 0..3) and the moment
/// `mu_j (R b_j) x (c - a_j)` (rows 3..6), in its 13 local variables (the last one `mu_j`, in
/// `mu`; see [`Derivatives`]).
pub(super) fn statics_hessians(
    g: &Geo,
    j: usize,
    der: &Derivatives,
    mu: Interval,
) -> Vec<Vec<Vec<Interval>>> {
    let rc: Vec<IVec3> = (0..13)
        .map(|a| add(&cross3(&der.dr[a], &g.ca[j]), &cross3(&g.r[j], &der.dca[a])))
        .collect();
    let mut h = vec![vec![vec![pt(0.0); 13]; 13]; 6];
    for a in 0..13 {
        for c in a..13 {
            let m2 = add(
                &add(
                    &cross3(&der.d2r[a][c], &g.ca[j]),
                    &cross3(&der.dr[a], &der.dca[c]),
                ),
                &cross3(&der.dr[c], &der.dca[a]),
            );
            for k in 0..3 {
                let mut fk = mu * der.d2r[a][c][k];
                let mut mk = mu * m2[k];
                if a == 12 {
                    fk += der.dv[c][k];
                    mk += rc[c][k];
                }
                if c == 12 {
                    fk += der.dv[a][k];
                    mk += rc[a][k];
                }
                h[k][a][c] = fk;
                h[k][c][a] = fk;
                h[3 + k][a][c] = mk;
                h[3 + k][c][a] = mk;
            }
        }
    }
    h
}

/// The first and second derivatives of one cable's vectors in its 13 local variables `w =
/// (c, delta, alpha, beta, last)` (`last`: `eps_j` for the FK, `mu_j` for the statics; no
/// vector depends on it): `r = R b`, `ca = c - a`, `v = r + ca`.
pub(super) struct Derivatives {
    pub(super) dr: Vec<IVec3>,
    pub(super) dca: Vec<IVec3>,
    pub(super) dv: Vec<IVec3>,
    /// Second derivatives of `r` (those of `ca` vanish).
    pub(super) d2r: Vec<Vec<IVec3>>,
}

impl Derivatives {
    pub(super) fn new(
        g: &Geo,
        j: usize,
        b: &IVec3,
        r0ek: &[Mat3; 3],
        e2: &[[Mat3; 3]; 3],
        r0: &Mat3,
    ) -> Self {
        let z = [pt(0.0); 3];
        let unit = |a: usize, s: f64| -> IVec3 {
            std::array::from_fn(|l| if l == a { pt(s) } else { pt(0.0) })
        };
        let col = |m: &Mat3, l: usize| -> IVec3 { [m[0][l], m[1][l], m[2][l]] };
        let dr: Vec<IVec3> = (0..13)
            .map(|a| match a {
                3..=5 => g.rk[j][a - 3],
                9..=11 => col(&g.rmat, a - 9),
                _ => z,
            })
            .collect();
        let dca: Vec<IVec3> = (0..13)
            .map(|a| match a {
                0..=2 => unit(a, 1.0),
                6..=8 => unit(a - 6, -1.0),
                _ => z,
            })
            .collect();
        let dv = (0..13).map(|a| add(&dr[a], &dca[a])).collect();
        let mut d2r = vec![vec![z; 13]; 13];
        for m in 0..3 {
            for n in 0..3 {
                d2r[3 + m][3 + n] = mat_vec(&mat_mul(r0, &e2[m][n]), b);
            }
            for l in 0..3 {
                let c = col(&r0ek[m], l);
                d2r[3 + m][9 + l] = c;
                d2r[9 + l][3 + m] = c;
            }
        }
        Derivatives { dr, dca, dv, d2r }
    }
}

/// One term of [`second_order`]: its Hessians per preconditioned row (intervals, `d x d`)
/// and the rows of `T` (its local variables in the box variables, `d x n`).
pub(super) type Term = (Vec<Vec<Vec<Interval>>>, Vec<Vec<f64>>);

/// `sum_r Y_ir H_r` for each row `i` of `y`: the Hessians of the rows `H_r` combined.
pub(super) fn combine(y: &[Vec<f64>], h: &[Vec<Vec<Interval>>]) -> Vec<Vec<Vec<Interval>>> {
    let d = h[0].len();
    (0..6)
        .map(|i| {
            (0..d)
                .map(|a| {
                    (0..d)
                        .map(|c| (0..6).fold(pt(0.0), |s, r| s + pt(y[i][r]) * h[r][a][c]))
                        .collect()
                })
                .collect()
        })
        .collect()
}

/// A bound of `sum_t w_t^T H_ti w_t / 2` for each row `i` over the box of variables `ranges`
/// (the Hessians enclosed by the caller over the segments from 0 to every point of it), where
/// term `t` has local variables `w_t = T_t v` and Hessians `H_ti` (intervals, already
/// combined with the preconditioner). Writing `H = mid + Delta`, the
/// midpoints of every term are summed into one quadratic form in `v` per row (symmetric: only
/// its upper triangle is formed), so that the second-order terms common to the terms cancel as
/// they do in the true remainder, bounded over the box, and the `Delta` parts are bounded term
/// by term (`sum_ab |Delta_ab| |w_a| |w_b|`).
pub(super) fn second_order(terms: &[Term], ranges: &[Interval]) -> [Interval; 6] {
    let n = ranges.len();
    let mut mq = vec![vec![pt(0.0); n * n]; 6];
    let mut extra = [pt(0.0); 6];
    for (hs, t) in terms {
        let d = t.len();
        let wmax: Vec<Interval> = (0..d)
            .map(|a| (0..n).fold(pt(0.0), |s, v| s + pt(t[a][v].abs()) * pt(ranges[v].mag())))
            .collect();
        let nz: Vec<Vec<(usize, f64)>> = (0..n)
            .map(|v| {
                (0..d)
                    .filter(|&a| t[a][v] != 0.0)
                    .map(|a| (a, t[a][v]))
                    .collect()
            })
            .collect();
        for i in 0..6 {
            let h = &hs[i];
            // a symmetric float matrix (any one would do: the rest is in Delta)
            let hm: Vec<Vec<f64>> = (0..d)
                .map(|a| (0..d).map(|c| h[a.min(c)][a.max(c)].mid()).collect())
                .collect();
            // G = mid(H) T (d x n)
            let gm: Vec<Vec<Interval>> = (0..d)
                .map(|a| {
                    (0..n)
                        .map(|v| {
                            nz[v].iter().fold(pt(0.0), |s, &(c, tc)| {
                                if hm[a][c] == 0.0 {
                                    s
                                } else {
                                    s + pt(hm[a][c]) * pt(tc)
                                }
                            })
                        })
                        .collect()
                })
                .collect();
            // K = T^T G is symmetric (mid(H) is): its upper triangle only
            for k in 0..n {
                for l in k..n {
                    let kk = nz[k]
                        .iter()
                        .fold(pt(0.0), |s, &(a, ta)| s + pt(ta) * gm[a][l]);
                    mq[i][k * n + l] += kk;
                }
            }
            let mut dj = pt(0.0);
            for a in 0..d {
                for c in 0..d {
                    dj += pt((h[a][c] - pt(hm[a][c])).mag()) * wmax[a] * wmax[c];
                }
            }
            extra[i] += dj;
        }
    }
    std::array::from_fn(|i| {
        let m = &mq[i];
        let mut s = pt(0.0);
        for k in 0..n {
            s += m[k * n + k] * ranges[k].sqr();
            for l in k + 1..n {
                s += pt(2.0) * m[k * n + l] * (ranges[k] * ranges[l]);
            }
        }
        let e = pt(extra[i].sup());
        (s + crate::interval::iv(-1.0, 1.0) * e) * pt(0.5)
    })
}
