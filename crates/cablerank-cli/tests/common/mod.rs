//! Helpers shared by the CLI's integration tests: the example robot and running the binary.
#![allow(dead_code)]

use std::path::Path;
use std::process::{Command, Output};

/// The example robot of the repository.
pub fn example() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/merlet2015-8cable.toml")
        .to_string_lossy()
        .into_owned()
}

/// Run the built `cablerank` binary.
pub fn cablerank(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cablerank"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// Run it, assert exit code 0, return stdout.
pub fn ok(args: &[&str]) -> String {
    let o = cablerank(args);
    assert_eq!(
        o.status.code(),
        Some(0),
        "cablerank {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}
