#![no_main]
//! Fuzz target `robot_toml`: see fuzz/src/lib.rs.
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| cablerank_fuzz::robot_toml(data));
