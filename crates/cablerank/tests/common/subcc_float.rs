#![allow(clippy::needless_range_loop)]
//! A floating-point multi-start Newton solver of the sub-CC problem (SPEC section 4),
//! written independently of the core's expression graphs (rotation by Rodrigues' formula
//! from the rotation vector, finite-difference Jacobian), to cross-check the certified
//! solver. Nothing here is rigorous.

use cablerank::Robot;

/// The problem: CC `cables` (1-based) at nominal position `c` with rotation `r0`, kept
/// subset `kept` (1-based cable numbers, a subset of `cables`).
#[derive(Clone)]
pub struct FloatProblem {
    pub anchors: Vec<[f64; 3]>,
    /// `R0 B_j`
    pub rb: Vec<[f64; 3]>,
    pub rho: Vec<f64>,
    pub kept: Vec<usize>, // indices into 0..6
    pub c: [f64; 3],
    pub rg: [f64; 3],
    pub weight: f64,
}

pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// Rotation matrix of the rotation vector `w` (axis * angle), Rodrigues' formula.
pub fn rot_vec(w: [f64; 3]) -> [[f64; 3]; 3] {
    let th = norm(w);
    let (s, c) = (th.sin(), th.cos());
    let (a, b) = if th < 1e-8 {
        (1.0 - th * th / 6.0, 0.5 - th * th / 24.0)
    } else {
        (s / th, (1.0 - c) / (th * th))
    };
    let k = [[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]];
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let mut kk = 0.0;
            for l in 0..3 {
                kk += k[i][l] * k[l][j];
            }
            r[i][j] = if i == j { 1.0 } else { 0.0 } + a * k[i][j] + b * kk;
        }
    }
    r
}

pub fn mat_vec(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}

impl FloatProblem {
    pub fn new(
        robot: &Robot,
        c: [f64; 3],
        r0: [[f64; 3]; 3],
        cables: &[usize],
        kept: &[usize],
    ) -> FloatProblem {
        let anchors: Vec<[f64; 3]> = cables
            .iter()
            .map(|&j| robot.cables()[j - 1].anchor)
            .collect();
        let rb: Vec<[f64; 3]> = cables
            .iter()
            .map(|&j| mat_vec(&r0, robot.cables()[j - 1].attachment))
            .collect();
        let rho = (0..6)
            .map(|k| norm([0, 1, 2].map(|i| c[i] + rb[k][i] - anchors[k][i])))
            .collect();
        let kept = kept
            .iter()
            .map(|j| cables.iter().position(|c| c == j).unwrap())
            .collect();
        let rg = mat_vec(&r0, robot.center_of_mass());
        FloatProblem {
            anchors,
            rb,
            rho,
            kept,
            c,
            rg,
            weight: robot.mass() * robot.gravity(),
        }
    }

    pub fn n(&self) -> usize {
        6 + self.kept.len()
    }

    /// `p_j = c + d + R(w) rb_j - a_j` for every cable of the CC.
    pub fn vectors(&self, d: [f64; 3], w: [f64; 3]) -> (Vec<[f64; 3]>, Vec<[f64; 3]>) {
        let r = rot_vec(w);
        let q: Vec<[f64; 3]> = self.rb.iter().map(|v| mat_vec(&r, *v)).collect();
        let p = (0..6)
            .map(|j| [0, 1, 2].map(|i| self.c[i] + d[i] + q[j][i] - self.anchors[j][i]))
            .collect();
        (p, q)
    }

    /// Residuals: lengths (as `|p| - rho`), force, moment (tensions `tau_j`, unit vectors).
    pub fn residual(&self, x: &[f64]) -> Vec<f64> {
        let d = [x[0], x[1], x[2]];
        let w = [x[3], x[4], x[5]];
        let (p, q) = self.vectors(d, w);
        let mut out = vec![];
        for &j in &self.kept {
            out.push(norm(p[j]) - self.rho[j]);
        }
        let mut f = [0.0, 0.0, self.weight];
        let r = rot_vec(w);
        let rg = mat_vec(&r, self.rg);
        let mut m = cross(rg, [0.0, 0.0, self.weight]);
        for (i, &j) in self.kept.iter().enumerate() {
            let u = p[j].map(|v| v / norm(p[j]));
            let t = x[6 + i];
            let mj = cross(q[j], u);
            for k in 0..3 {
                f[k] += t * u[k];
                m[k] += t * mj[k];
            }
        }
        out.extend_from_slice(&f);
        out.extend_from_slice(&m);
        out
    }

    /// Newton from `x` (finite-difference Jacobian, step halving); the converged point.
    pub fn newton(&self, mut x: Vec<f64>) -> Option<Vec<f64>> {
        let n = self.n();
        for _ in 0..60 {
            let f = self.residual(&x);
            let nf: f64 = f.iter().map(|v| v * v).sum::<f64>().sqrt();
            if nf < 1e-12 {
                return Some(x);
            }
            let mut jac = vec![vec![0.0; n]; n];
            for k in 0..n {
                let h = 1e-7 * (1.0 + x[k].abs());
                let mut xp = x.clone();
                let mut xm = x.clone();
                xp[k] += h;
                xm[k] -= h;
                let (fp, fm) = (self.residual(&xp), self.residual(&xm));
                for i in 0..n {
                    jac[i][k] = (fp[i] - fm[i]) / (2.0 * h);
                }
            }
            let dx = solve(jac, f.clone())?;
            let mut lam = 1.0;
            loop {
                let xn: Vec<f64> = x.iter().zip(&dx).map(|(a, b)| a - lam * b).collect();
                let fnn: f64 = self.residual(&xn).iter().map(|v| v * v).sum::<f64>().sqrt();
                if fnn < nf || lam < 1e-4 {
                    x = xn;
                    break;
                }
                lam *= 0.5;
            }
            if x.iter().any(|v| !v.is_finite())
                || norm([x[0], x[1], x[2]]) > 1.0
                || norm([x[3], x[4], x[5]]) > 1.5
            {
                return None;
            }
        }
        let nf: f64 = self.residual(&x).iter().map(|v| v * v).sum::<f64>().sqrt();
        if nf < 1e-10 {
            Some(x)
        } else {
            None
        }
    }

    /// Least-squares tensions of the kept cables at a pose (starting guess).
    pub fn tensions_guess(&self, d: [f64; 3], w: [f64; 3]) -> Vec<f64> {
        let (p, q) = self.vectors(d, w);
        let k = self.kept.len();
        let mut a = vec![vec![0.0; k]; 6];
        for (i, &j) in self.kept.iter().enumerate() {
            let u = p[j].map(|v| v / norm(p[j]));
            let m = cross(q[j], u);
            for r in 0..3 {
                a[r][i] = u[r];
                a[r + 3][i] = m[r];
            }
        }
        let rg = mat_vec(&rot_vec(w), self.rg);
        let mf = cross(rg, [0.0, 0.0, -self.weight]);
        let b = [0.0, 0.0, -self.weight, mf[0], mf[1], mf[2]];
        // normal equations
        let mut ata = vec![vec![0.0; k]; k];
        let mut atb = vec![0.0; k];
        for i in 0..k {
            for j in 0..k {
                ata[i][j] = (0..6).map(|r| a[r][i] * a[r][j]).sum();
            }
            atb[i] = (0..6).map(|r| a[r][i] * b[r]).sum();
        }
        solve(ata, atb).unwrap_or(vec![1.0; k])
    }

    /// Is the converged point `x` a sub-CC solution with margin `eps` (tensions >= eps,
    /// slack cables shorter than rho by eps, inside radius/angle scaled by `inner`)?
    pub fn feasible(&self, x: &[f64], radius: f64, max_rot: f64, inner: f64, eps: f64) -> bool {
        let (p, _) = self.vectors([x[0], x[1], x[2]], [x[3], x[4], x[5]]);
        let slack = (0..6)
            .filter(|j| !self.kept.contains(j))
            .all(|j| norm(p[j]) <= self.rho[j] - eps);
        let tens = x[6..].iter().all(|&t| t >= eps);
        slack
            && tens
            && norm([x[0], x[1], x[2]]) <= inner * radius
            && norm([x[3], x[4], x[5]]) <= inner * max_rot
    }

    /// Multi-start: `starts` random points in the region (ball of `radius`, rotation
    /// vectors of norm <= `max_rot`), Newton from each; distinct converged points.
    pub fn multistart(&self, radius: f64, max_rot: f64, starts: usize, seed: u64) -> Vec<Vec<f64>> {
        let mut s = seed;
        let mut rnd = move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64) / ((1u64 << 53) as f64) * 2.0 - 1.0
        };
        let mut out: Vec<Vec<f64>> = vec![];
        for _ in 0..starts {
            let d = [rnd() * radius, rnd() * radius, rnd() * radius];
            let w = [rnd() * max_rot, rnd() * max_rot, rnd() * max_rot];
            let mut x = vec![d[0], d[1], d[2], w[0], w[1], w[2]];
            x.extend(self.tensions_guess(d, w));
            if let Some(z) = self.newton(x) {
                if !out.iter().any(|o| {
                    o.iter()
                        .zip(&z)
                        .all(|(a, b)| (a - b).abs() < 1e-7 * (1.0 + a.abs()))
                }) {
                    out.push(z);
                }
            }
        }
        out
    }
}

/// Gaussian elimination with partial pivoting.
pub fn solve(a: Vec<Vec<f64>>, b: Vec<f64>) -> Option<Vec<f64>> {
    solve_pivoted(a, b, 1e-300)
}

/// Gaussian elimination with partial pivoting; `None` when a pivot is below `min_pivot` in
/// magnitude.
pub fn solve_pivoted(mut a: Vec<Vec<f64>>, mut b: Vec<f64>, min_pivot: f64) -> Option<Vec<f64>> {
    let n = b.len();
    for k in 0..n {
        let p = (k..n).max_by(|&i, &j| a[i][k].abs().total_cmp(&a[j][k].abs()))?;
        if a[p][k].abs() < min_pivot {
            return None;
        }
        a.swap(p, k);
        b.swap(p, k);
        for r in k + 1..n {
            let f = a[r][k] / a[k][k];
            for c in k..n {
                a[r][c] -= f * a[k][c];
            }
            b[r] -= f * b[k];
        }
    }
    let mut x = vec![0.0; n];
    for k in (0..n).rev() {
        let s: f64 = (k + 1..n).map(|c| a[k][c] * x[c]).sum();
        x[k] = (b[k] - s) / a[k][k];
    }
    Some(x)
}
