//! Unit tests of the expression engine: sharing, evaluation modes, derivatives.

use super::*;
use crate::interval::{iv, pt};

#[test]
fn shared_subexpressions_and_evaluation() {
    let mut b = Builder::new(2);
    let x = b.var(0);
    let y = b.var(1);
    let xy = b.mul(x, y);
    assert_eq!(b.mul(y, x), xy);
    let s = b.sin(xy);
    let e = b.add(s, xy);
    let sys = b.system(vec![e], vec![]);
    let v = sys.eval_equations(&[iv(1.0, 2.0), iv(0.5, 0.5)]);
    for t in [1.0, 1.3, 2.0] {
        let f = (t * 0.5f64).sin() + t * 0.5;
        assert!(v[0].contains(f));
    }
    assert_eq!(sys.num_nodes(), 5);
}

#[test]
fn jacobian_encloses_derivatives() {
    // f = x^3 / (1 + y^2) + sqrt(x) cos(y)
    let mut b = Builder::new(2);
    let x = b.var(0);
    let y = b.var(1);
    let x3 = b.powi(x, 3);
    let y2 = b.sqr(y);
    let one = b.cst(1.0);
    let den = b.add(one, y2);
    let q = b.div(x3, den);
    let sx = b.sqrt(x);
    let cy = b.cos(y);
    let p = b.mul(sx, cy);
    let f = b.add(q, p);
    let sys = b.system(vec![f], vec![]);
    let bx = [iv(1.0, 1.5), iv(-0.5, 0.25)];
    let j = sys.jacobian(&bx, &[f]);
    for &xv in &[1.0f64, 1.2, 1.5] {
        for &yv in &[-0.5f64, 0.0, 0.25] {
            let dx = 3.0 * xv * xv / (1.0 + yv * yv) + 0.5 / xv.sqrt() * yv.cos();
            let dy = -xv.powi(3) * 2.0 * yv / (1.0 + yv * yv).powi(2) - xv.sqrt() * yv.sin();
            assert!(j[0][0].contains(dx) && j[0][1].contains(dy), "{:?}", j);
        }
    }
}

#[test]
fn modes_of_one_graph() {
    // f = log(x) + exp(y) * tan(x) + x^1.5 + x^y, over one graph in every mode.
    let mut b = Builder::new(2);
    let (x, y) = (b.var(0), b.var(1));
    let lx = b.log(x);
    let ey = b.exp(y);
    let tx = b.tan(x);
    let p = b.mul(ey, tx);
    let k = b.constant_slot(pt(1.5), 1.5);
    let r = b.exact(Op::PowConst(x, k));
    let q = b.pow(x, y);
    let s = b.sum(&[lx, p, r, q]);
    let sys = b.system(vec![s], vec![]);
    let f = |x: f64, y: f64| x.ln() + y.exp() * x.tan() + x.powf(1.5) + x.powf(y);
    let fx =
        |x: f64, y: f64| 1.0 / x + y.exp() / x.cos().powi(2) + 1.5 * x.sqrt() + y * x.powf(y - 1.0);
    let fy = |x: f64, y: f64| y.exp() * x.tan() + x.powf(y) * x.ln();
    let bx = [iv(0.5, 0.75), iv(-0.5, 0.5)];
    let mut vals = Vec::new();
    sys.forward(&bx, &mut vals);
    let j = sys.jacobian_with(&vals, &[s]);
    let jets = [Jet::<2>::variable(bx[0], 0), Jet::variable(bx[1], 1)];
    let (mut jv, mut st) = (Vec::new(), Vec::new());
    sys.forward_strict(&jets, &mut jv, &mut st);
    assert!(st[s.index()].is_defined());
    let mut fv = Vec::new();
    for xv in [0.5, 0.6, 0.75] {
        for yv in [-0.5, 0.0, 0.5] {
            assert!(vals[s.index()].contains(f(xv, yv)));
            assert!(jv[s.index()].v.contains(f(xv, yv)));
            for (dx, dy) in [(j[0][0], j[0][1]), (jv[s.index()].d[0], jv[s.index()].d[1])] {
                assert!(dx.contains(fx(xv, yv)) && dy.contains(fy(xv, yv)));
            }
            let v = sys.eval_equations_f64(&[xv, yv], &mut fv)[0];
            assert!((v - f(xv, yv)).abs() < 1e-12);
        }
    }
}

#[test]
fn solver_restricts_and_strict_refuses() {
    let mut b = Builder::new(1);
    let x = b.var(0);
    let r = b.sqrt(x);
    let one = b.cst(1.0);
    let q = b.div(one, x);
    let sys = b.system(vec![r, q], vec![]);
    // The solver's semantics: the part of the value on the domain.
    assert_eq!(sys.eval_equations(&[iv(-1.0, 4.0)])[0], iv(0.0, 2.0));
    // The strict semantics: ENTIRE where partly outside, EMPTY where wholly, and which node.
    let (mut v, mut st) = (Vec::new(), Vec::new());
    sys.forward_strict(&[iv(-1.0, 4.0)], &mut v, &mut st);
    assert!(v[r.index()].is_entire() && v[q.index()].is_entire());
    assert_eq!(
        st[r.index()],
        Status::Partly {
            node: r.index(),
            fault: Fault::SqrtOfNegative
        }
    );
    sys.forward_strict(&[iv(-2.0, -1.0)], &mut v, &mut st);
    assert!(v[r.index()].is_empty() && !st[r.index()].is_defined());
    assert!(st[q.index()].is_defined() && v[q.index()].contains(-0.75));
    sys.forward_strict(&[pt(0.0)], &mut v, &mut st);
    assert!(matches!(
        st[q.index()],
        Status::Undefined {
            fault: Fault::DivisionByZero,
            ..
        }
    ));
}
