//! Issue 11: every seed of the fuzz corpus (`fuzz/corpus/TARGET/`) and every input a fuzz
//! run ever crashed on (`fuzz/regressions/TARGET/`, kept as regression tests) goes through
//! the fuzz target's body (`fuzz/src/lib.rs`, included here), on the stable toolchain and in
//! the ordinary `cargo test`: no panic, no stack overflow (test threads have a 2 MB stack),
//! and the targets' own properties (round trip of robot files, enclosures of expressions).

#[path = "../../../fuzz/src/lib.rs"]
#[allow(dead_code)]
mod targets;

use std::path::PathBuf;

fn inputs(target: &str) -> Vec<PathBuf> {
    let fuzz = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fuzz");
    let mut out = Vec::new();
    for dir in ["corpus", "regressions"] {
        if let Ok(rd) = std::fs::read_dir(fuzz.join(dir).join(target)) {
            out.extend(rd.flatten().map(|e| e.path()).filter(|p| p.is_file()));
        }
    }
    out.sort();
    out
}

fn replay(target: &str, f: fn(&[u8])) {
    let files = inputs(target);
    assert!(!files.is_empty(), "no seeds for the fuzz target {target}");
    for p in files {
        let data = std::fs::read(&p).unwrap();
        let r = std::panic::catch_unwind(|| f(&data));
        assert!(r.is_ok(), "fuzz target {target} panics on {}", p.display());
    }
}

/// One test per fuzz target: `test` replays the seeds and regressions of `target`.
macro_rules! replay_tests {
    ($($target:ident => $test:ident),* $(,)?) => {
        $(
            #[test]
            fn $test() {
                replay(stringify!($target), targets::$target);
            }
        )*
    };
}

replay_tests! {
    robot_toml => robot_toml_seeds_and_regressions,
    wirex => wirex_seeds_and_regressions,
    caspr => caspr_seeds_and_regressions,
    expression => expression_seeds_and_regressions,
    options => options_seeds_and_regressions,
}
