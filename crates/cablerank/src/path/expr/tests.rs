//! Unit tests of the expression language: syntax errors and their columns, enclosures
//! against float evaluation, jets against finite differences, domain statuses, ranges.

use super::*;
use crate::interval::{iv, pt, Interval};

fn err(text: &str) -> String {
    Expr::parse_list(text, &["t"], 3, "--path")
        .unwrap_err()
        .to_string()
}

#[test]
fn syntax_errors_name_the_column() {
    assert_eq!(
        err("cos(t), sin(t)*, 2"),
        "--path: column 16: expected an expression after '*', found ','"
    );
    assert_eq!(
        Expr::parse("t*", &["t"], "--path").unwrap_err().to_string(),
        "--path: column 3: expected an expression after '*'"
    );
    assert_eq!(
        err("cos(t, sin(t), 2"),
        "--path: column 6: expected ')' to close the '(' at column 4, found ','"
    );
    assert!(err("cos(t), sin(t)")
        .contains("expected 3 comma-separated expressions (x, y and z in metres), found 2"));
    assert!(err("cos(x), sin(t), 2")
        .starts_with("--path: column 5: unknown name 'x' (the variable is t"));
    assert!(err("cos t, sin(t), 2")
        .starts_with("--path: column 5: expected '(' after the function 'cos'"));
    assert!(
        err("2t, 0, 1").starts_with("--path: column 2: expected an operator"),
        "{}",
        err("2t, 0, 1")
    );
    assert!(err("1, 2, 3)").starts_with("--path: column 8: expected an operator"));
    assert!(err("1, 2 $ 3, 4").starts_with("--path: column 6: unexpected character '$'"));
    assert_eq!(
        err("1, , 3"),
        "--path: column 4: expected an expression after ',', found ','"
    );
    assert_eq!(err(""), "--path: column 1: expected an expression");
    assert!(
        err("(1, 2, 3").starts_with("--path: column 3: expected ')' to close the '(' at column 1")
    );
    assert!(err("1, 2^, 3").starts_with("--path: column 6: expected an expression after '^'"));
    assert!(err("1, 0^(log(0-1)), 3").contains("the exponent is undefined"));
    // found by the fuzzer (a timeout): a huge decimal exponent is refused at once
    assert!(err("1e10, 1/5, 01e00000800000000^t^").contains("out of range"));
    assert!(err("1, 2, 3e-123456").contains("out of range"));
    assert!(Expr::parse_list("1e-400 + t, 2e300, 0.5e+0009", &["t"], 3, "--path").is_ok());
}

#[test]
fn ranges() {
    assert_eq!(
        parse_range("0:2*pi", "--t").unwrap(),
        (0.0, 2.0 * std::f64::consts::PI)
    );
    assert_eq!(parse_range(" -1e-3 : 0.5 ", "--t").unwrap(), (-1e-3, 0.5));
    let range_err = |text: &str| parse_range(text, "--t").unwrap_err().to_string();
    assert!(range_err("1:0").contains("is empty"));
    assert!(range_err("1:1").contains("is empty"));
    assert!(range_err("0:t")
        .starts_with("--t: column 3: unknown name 't' (no variable is allowed here"));
    assert!(range_err("0").contains("expected a range a:b"));
    assert!(range_err("0:log(0)").contains("undefined"));
    assert!(parse_range("0:1:2", "--t").is_err());
}

#[test]
fn precedence_and_numbers() {
    let e = Expr::parse_list("-t^2, 2^3^2, 1e-3 + .5 - 2/4*3", &["t"], 3, "x").unwrap();
    assert_eq!(e.eval_f64(&[3.0]), vec![-9.0, 512.0, 1e-3 + 0.5 - 1.5]);
    // 0.1 is enclosed by the tightest interval around one tenth, not the double 0.1.
    let one_tenth = Expr::parse("0.1", &[], "x").unwrap().eval(&[]).values[0];
    assert!(one_tenth.inf() < one_tenth.sup() && one_tenth.contains(0.1));
    let three = Expr::parse("0.1*30", &[], "x").unwrap().eval(&[]).values[0];
    assert!(three.contains(3.0));
}

/// Pseudo-random expressions' interval values enclose the f64 values at sample points,
/// and the derivatives enclose central finite differences.
#[test]
fn evaluation_encloses_floats_and_finite_differences() {
    let texts = [
        "cos(t), sin(t), 2",
        "1+0.4*cos(t), 0.4*sin(t), 2",
        "exp(-t^2)*sin(3*t), log(2+t)/sqrt(1+t^2), tan(t/2)^3",
        "t^0.5 + (1+t)^(t/3), -t^-2 + 2^t, sqrt(t)*sqrt(t) - t",
        "(t-1)*(t+2)/(t^2+1), sin(cos(t))^2 + cos(sin(t))^2, pi*t - t^3/6",
    ];
    for text in texts {
        let e = Expr::parse_list(text, &["t"], 3, "x").unwrap();
        for k in 0..60 {
            let t0 = 0.05 + 1.3 * k as f64 / 60.0;
            for w in [0.0, 1e-9, 1e-4, 0.03] {
                let b = iv(t0, t0 + w);
                let ev = e.eval_jet::<1>(&[b]);
                assert!(ev.domain.is_defined(), "{text} at {t0}: {}", ev.domain);
                let plain = e.eval(&[b]);
                for s in [0.0, 0.3, 1.0] {
                    let t = t0 + s * w;
                    let f = e.eval_f64(&[t]);
                    let h = 1e-6;
                    let fp = e.eval_f64(&[t + h]);
                    let fm = e.eval_f64(&[t - h]);
                    for o in 0..3 {
                        let tolv = 1e-12 * (1.0 + f[o].abs());
                        let j = ev.values[o];
                        assert!(
                            j.v.inf() - tolv <= f[o] && f[o] <= j.v.sup() + tolv,
                            "{text}[{o}] at {t}: {:?} vs {}",
                            j.v,
                            f[o]
                        );
                        assert!(
                            plain.values[o].inf() - tolv <= f[o]
                                && f[o] <= plain.values[o].sup() + tolv
                        );
                        let fd = (fp[o] - fm[o]) / (2.0 * h);
                        let told = 1e-5 * (1.0 + fd.abs());
                        assert!(
                            j.d[0].inf() - told <= fd && fd <= j.d[0].sup() + told,
                            "{text}[{o}]' at {t}: {:?} vs {fd}",
                            j.d[0]
                        );
                    }
                }
                if w == 0.0 {
                    // A point: the enclosures are tight.
                    for o in 0..3 {
                        assert!(
                            ev.values[o].v.wid() <= 1e-13 * (1.0 + ev.values[o].v.mag()),
                            "{text}: {:?}",
                            ev.values[o].v
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn domain_errors_never_give_wrong_answers() {
    let e = Expr::parse("log(t) + sqrt(t - 1)", &["t"], "x").unwrap();
    let inside = e.eval(&[iv(2.0, 3.0)]);
    assert!(inside.domain.is_defined());
    let partly = e.eval(&[iv(0.5, 3.0)]);
    assert_eq!(
        partly.domain,
        Domain::Partly {
            column: 10,
            problem: "the square root of a negative number"
        }
    );
    assert!(partly.values[0].is_entire());
    let outside = e.eval(&[iv(-2.0, -1.0)]);
    assert_eq!(
        outside.domain,
        Domain::Undefined {
            column: 1,
            problem: "the logarithm of a number <= 0"
        }
    );
    assert!(outside.values[0].is_empty());
    let j = e.eval_jet::<1>(&[iv(-2.0, 0.5)]);
    assert!(!j.domain.is_defined() && (j.values[0].v.is_empty() || j.values[0].v.is_entire()));
    let d = Expr::parse("1/t", &["t"], "x").unwrap();
    assert!(matches!(
        d.eval(&[iv(-1.0, 1.0)]).domain,
        Domain::Partly { .. }
    ));
    assert!(matches!(
        d.eval(&[iv(0.0, 0.0)]).domain,
        Domain::Undefined { .. }
    ));
    let tan = Expr::parse("tan(t)", &["t"], "x").unwrap();
    assert!(tan.eval(&[iv(0.0, 1.5)]).domain.is_defined());
    assert!(!tan.eval(&[iv(1.5, 1.6)]).domain.is_defined());
    assert!(tan.eval(&[iv(1.6, 4.6)]).domain.is_defined());
    let neg = Expr::parse("t^-1 + t^(1/3)", &["t"], "x").unwrap();
    assert!(matches!(
        neg.eval(&[iv(-2.0, -1.0)]).domain,
        Domain::Undefined { .. }
    ));
    // sqrt at 0: value defined, derivative unbounded (ENTIRE, not wrong).
    let s = Expr::parse("sqrt(t)", &["t"], "x")
        .unwrap()
        .eval_jet::<1>(&[iv(0.0, 1.0)]);
    assert!(s.domain.is_defined() && s.values[0].v.contains(0.0) && s.values[0].d[0].is_entire());
}

#[test]
fn common_subexpressions_are_shared() {
    let e = Expr::parse_list("cos(t), sin(t), cos(t)*sin(t)", &["t"], 3, "x").unwrap();
    // t, cos t, sin t, product
    assert_eq!(e.graph.num_nodes(), 4);
    let two = Expr::parse_list("t, 2*t, 2", &["u", "t"], 3, "x");
    assert!(two.is_ok());
}

#[test]
fn two_variables() {
    let e = Expr::parse_list("1+u*cos(v), u*sin(v), 2", &["u", "v"], 3, "--surface").unwrap();
    let ev = e.eval_jet::<2>(&[pt(0.2), pt(0.5)]);
    assert!(
        ev.values[0].d[0].contains(0.5f64.cos()) && ev.values[0].d[1].contains(-0.2 * 0.5f64.sin())
    );
    assert!(ev.values[2].d[0].contains(0.0) && ev.values[2].d[1].inf() == 0.0);
}

/// Issue 11: deep nesting used to overflow the stack (a segfault of the CLI and of the
/// Python interpreter). Run on a test thread (2 MB stack), smaller than the main one.
#[test]
fn deep_nesting_is_a_clear_error_not_a_stack_overflow() {
    let chain = |op: &str, n: usize| vec!["t"; n].join(op);
    let cases = [
        format!("{}t{}", "(".repeat(10_000), ")".repeat(10_000)),
        format!("{}t", "-".repeat(100_000)),
        format!("{}t{}", "sin(".repeat(20_000), ")".repeat(20_000)),
        chain("^", 5_000),
        chain("+", 100_000),
        chain("*", 100_000),
    ];
    for c in &cases {
        let msg = Expr::parse(c, &["t"], "--path").unwrap_err().to_string();
        assert!(
            msg.starts_with("--path: column") && msg.contains("deep"),
            "{}",
            &msg[..msg.len().min(200)]
        );
        let three = format!("{c}, 0, 0");
        assert!(Expr::parse_list(&three, &["t"], 3, "--path").is_err());
        let msg = parse_range(&format!("0:{c}").replace('t', "1"), "--t")
            .unwrap_err()
            .to_string();
        assert!(msg.contains("deep"), "{}", &msg[..msg.len().min(200)]);
    }
    // Within the limits the same shapes parse and evaluate like their float value.
    let ok = [
        format!("{}t{}", "(".repeat(200), ")".repeat(200)),
        format!("{}t", "-".repeat(200)),
        format!("{}t{}", "sin(".repeat(200), ")".repeat(200)),
        chain("+", 1_500),
    ];
    for c in &ok {
        let e = Expr::parse(c, &["t"], "--path").unwrap();
        let f = e.eval_f64(&[0.5])[0];
        assert!(e.eval(&[Interval::try_from((0.5, 0.5)).unwrap()]).values[0].contains(f));
    }
}
