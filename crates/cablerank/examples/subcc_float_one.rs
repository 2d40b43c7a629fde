//! Development aid: float zeros of one subset. args: x,y,z cc kept radius rot
#[path = "../tests/common/subcc_float.rs"]
mod subcc_float;
use cablerank::Robot;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let v = |s: &str| -> Vec<f64> { s.split(',').map(|x| x.parse().unwrap()).collect() };
    let p = v(&a[1]);
    let cc: Vec<usize> = v(&a[2]).iter().map(|&x| x as usize).collect();
    let kept: Vec<usize> = v(&a[3]).iter().map(|&x| x as usize).collect();
    let robot = Robot::load(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/merlet2015-8cable.toml")).unwrap();
    let id = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let fp = subcc_float::FloatProblem::new(&robot, [p[0], p[1], p[2]], id, &cc, &kept);
    for z in fp.multistart(a[4].parse().unwrap(), a[5].parse().unwrap(), 300, 1) {
        let w = [z[3], z[4], z[5]];
        let th = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        let g: Vec<f64> = w.iter().map(|x| x / th * (th / 2.0).tan()).collect();
        let t: Vec<f64> = z[6..].iter().zip(&fp.kept).map(|(tau, &j)| tau / fp.rho[j]).collect();
        println!("d {:?} g {:?} t {:?}", &z[..3], g, t);
    }
}
