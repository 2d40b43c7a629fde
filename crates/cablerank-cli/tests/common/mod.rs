//! Helpers shared by the CLI's integration tests: where the repository, the example robot and
//! the shared test data are, and running the binary.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The repository's root.
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The example robot of the repository.
pub fn example() -> String {
    repo()
        .join("examples/merlet2015-8cable.toml")
        .to_string_lossy()
        .into_owned()
}

/// `../shared` beside the repository, or `$CABLERANK_SHARED`.
pub fn shared_dir() -> PathBuf {
    match std::env::var("CABLERANK_SHARED") {
        Ok(p) => PathBuf::from(p),
        Err(_) => repo().join("../shared"),
    }
}

/// Run the built `cablerank` binary.
pub fn cablerank(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cablerank"))
        .args(args)
        .output()
        .expect("the binary runs")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Run it, assert exit code 0, return stdout.
pub fn ok(args: &[&str]) -> String {
    let o = cablerank(args);
    assert_eq!(
        o.status.code(),
        Some(0),
        "cablerank {args:?}: {}",
        stderr(&o)
    );
    stdout(&o)
}
