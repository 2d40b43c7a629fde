#![no_main]
//! Fuzz target `options`: see fuzz/src/lib.rs.
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| cablerank_fuzz::options(data));
