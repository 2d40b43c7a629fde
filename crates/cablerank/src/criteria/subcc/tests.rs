//! Unit tests of criterion 2.

use super::search::subsets;
use super::system::cgr_rotate;
use crate::interval::pt;

#[test]
fn cgr_rotation_is_a_rotation_of_the_right_angle() {
    let g = [pt(0.01), pt(-0.02), pt(0.03)];
    let v = [pt(1.0), pt(2.0), pt(-0.5)];
    let w = cgr_rotate(&g, &v);
    let n0 = (v[0].sqr() + v[1].sqr() + v[2].sqr()).sqrt();
    let n1 = (w[0].sqr() + w[1].sqr() + w[2].sqr()).sqrt();
    assert!(n1.contains(n0.mid()) && n1.wid() < 1e-12);
    // angle between v and R v for v perpendicular to the axis is 2 atan |g|
    let gf = [0.01f64, -0.02, 0.03];
    let gn = (gf[0] * gf[0] + gf[1] * gf[1] + gf[2] * gf[2]).sqrt();
    let perp = [gf[1], -gf[0], 0.0]; // perpendicular to g
    let rp = cgr_rotate(&g, &[pt(perp[0]), pt(perp[1]), pt(perp[2])]);
    let dot = rp[0] * pt(perp[0]) + rp[1] * pt(perp[1]) + rp[2] * pt(perp[2]);
    let nn = perp[0] * perp[0] + perp[1] * perp[1];
    let ang = (dot.mid() / nn).acos();
    assert!((ang - 2.0 * gn.atan()).abs() < 1e-9);
}

#[test]
fn sixty_two_subsets() {
    let s = subsets();
    assert_eq!(s.len(), 62);
    assert_eq!(s[0], 1);
    assert!(s.windows(2).all(|w| w[0].count_ones() <= w[1].count_ones()));
}
