//! Helpers shared by the CLI's integration tests: where the repository, the example robot and
//! the shared test data are, and running the binary.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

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
/// The paper's criterion-3 case: CC [3..8] at (0,1,2), dA 5 mm, dB 1 mm, drho 5 mm, JSON.
#[allow(dead_code)]
pub const PAPER_UNCERTAIN: [&str; 13] = [
    "--pose",
    "0,1,2",
    "--cc",
    "3,4,5,6,7,8",
    "--dA",
    "0.005",
    "--dB",
    "0.001",
    "--drho",
    "0.005",
    "--json",
    "--slack-margin",
    "0.01",
];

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

/// Run it, assert the exit code `code`, return what it wrote.
pub fn run_expect(args: &[&str], code: i32) -> Output {
    let o = cablerank(args);
    assert!(
        o.status.code() == Some(code),
        "cablerank {args:?}: exit code {:?}, not {code}\nstdout: {}\nstderr: {}",
        o.status.code(),
        stdout(&o),
        stderr(&o)
    );
    o
}

/// Run it, assert exit code 0, return stdout.
pub fn ok(args: &[&str]) -> String {
    stdout(&run_expect(args, 0))
}

/// `cablerank cmd <example robot> rest...` exits with 1 and an error message naming `needle`.
#[track_caller]
pub fn refused_naming(cmd: &str, rest: &[&str], needle: &str) {
    let ex = example();
    let all = on_example(cmd, &ex, rest);
    let err = stderr(&run_expect(&all, 1));
    assert!(
        err.starts_with("cablerank: error:") && err.contains(needle),
        "{all:?}: {err}"
    );
}

/// Assert that `text` contains every needle.
#[track_caller]
pub fn assert_has_all(text: &str, needles: &[&str]) {
    for n in needles {
        assert!(text.contains(n), "no {n:?} in:\n{text}");
    }
}

/// Run it, assert exit code 0, parse stdout as JSON.
pub fn json(args: &[&str]) -> serde_json::Value {
    let out = ok(args);
    serde_json::from_str(&out)
        .unwrap_or_else(|e| panic!("cablerank {args:?}: stdout is not JSON: {e}\n{out}"))
}

/// `cmd`, then the example robot, then `rest`: the arguments of a command on the example.
pub fn on_example<'a>(cmd: &'a str, robot: &'a str, rest: &[&'a str]) -> Vec<&'a str> {
    let mut v = vec![cmd, robot];
    v.extend_from_slice(rest);
    v
}

/// Run `cablerank cmd <example robot> rest...`.
pub fn run_ex(cmd: &str, rest: &[&str]) -> Output {
    cablerank(&on_example(cmd, &example(), rest))
}

/// [`run_ex`], assert exit code 0, return stdout.
pub fn ok_ex(cmd: &str, rest: &[&str]) -> String {
    ok(&on_example(cmd, &example(), rest))
}

/// [`run_ex`], assert exit code 0, parse stdout as JSON.
pub fn json_ex(cmd: &str, rest: &[&str]) -> serde_json::Value {
    json(&on_example(cmd, &example(), rest))
}

/// The cables of a configuration of a JSON document (`{"cables": [1, 2, ...], ..}`).
pub fn cables_of(c: &serde_json::Value) -> Vec<u64> {
    u64s(&c["cables"])
}

/// The entries of `ccs` whose boolean `field` is `value`.
pub fn where_flag<'a>(
    ccs: &'a [serde_json::Value],
    field: &str,
    value: bool,
) -> Vec<&'a serde_json::Value> {
    ccs.iter().filter(|c| c[field] == value).collect()
}

/// The whole numbers of a JSON array.
pub fn u64s(v: &serde_json::Value) -> Vec<u64> {
    let a = v.as_array().unwrap_or_else(|| panic!("not an array: {v}"));
    a.iter()
        .map(|x| x.as_u64().expect("a whole number"))
        .collect()
}

/// The numbers of a JSON array.
pub fn f64s(v: &serde_json::Value) -> Vec<f64> {
    let a = v.as_array().unwrap_or_else(|| panic!("not an array: {v}"));
    a.iter().map(|x| x.as_f64().expect("a number")).collect()
}

/// A file `name` in a temporary folder of this test binary (and this process).
pub fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "cablerank-{}-test-{}",
        env!("CARGO_CRATE_NAME"),
        std::process::id()
    ));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

/// Start the binary, send it SIGINT (Ctrl-C) after `after`, and return what it wrote with the
/// time it took to stop after the signal.
pub fn interrupted(args: &[&str], after: Duration) -> (Output, Duration) {
    let child = Command::new(env!("CARGO_BIN_EXE_cablerank"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(after);
    assert!(Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap()
        .success());
    let t = Instant::now();
    let o = child.wait_with_output().unwrap();
    (o, t.elapsed())
}

/// Whether the bytes start with the PNG signature.
pub fn is_png(bytes: &[u8]) -> bool {
    bytes.starts_with(b"\x89PNG\r\n\x1a\n")
}

/// Whether the bytes are a zip archive (an NPZ file) that names `member` somewhere.
pub fn zip_names(bytes: &[u8], member: &str) -> bool {
    bytes.starts_with(b"PK\x03\x04") && bytes.windows(member.len()).any(|w| w == member.as_bytes())
}
