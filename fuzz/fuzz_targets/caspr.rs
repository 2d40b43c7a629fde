#![no_main]
//! Fuzz target `caspr`: see fuzz/src/lib.rs.
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| cablerank_fuzz::caspr(data));
