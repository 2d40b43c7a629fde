//! Criterion 3: certified robustness under bounded uncertainty.
mod common;

use cablerank::criteria::{uncertain, uncertain_with_margin, Bounds, UncertainOptions, UncertainVerdict as Verdict};
use cablerank::Pose;

#[test]
fn scratch_paper_case() {
    let robot = common::example_robot();
    let pose = Pose::new([0.0, 1.0, 2.0]).unwrap();
    for (ball, scale) in [(0.05, 1.0), (0.1, 1.0), (0.05, 3.0), (0.05, 10.0)] {
        let t0 = std::time::Instant::now();
        let mut o = UncertainOptions::default();
        o.ball = ball;
        o.bounds = o.bounds.scaled(scale);
        let r = uncertain(&robot, &pose, &[3, 4, 5, 6, 7, 8], &o).unwrap();
        eprintln!("ball {ball} scale {scale}: {:?} {:?} boxes {} reason {:?} witness {:?} tau {:?}", t0.elapsed(), r.verdict, r.boxes, r.reason, r.witness.as_ref().map(|w| (w.cable, w.tensions.clone())), r.tensions.as_ref().map(|t| t.iter().map(|x| (x.inf(), x.sup())).collect::<Vec<_>>()));
    }
    let t0 = std::time::Instant::now();
    let r = uncertain_with_margin(&robot, &pose, &[3, 4, 5, 6, 7, 8], &UncertainOptions::default()).unwrap();
    eprintln!("margin {:?} {:?}", t0.elapsed(), r.max_scale);
    let _ = (Verdict::Robust, Bounds { anchor: 0.0, attachment: 0.0, length: 0.0 });
}
