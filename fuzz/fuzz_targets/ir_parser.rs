//! cargo-fuzz target: arbitrary bytes as an IR file through the whole code
//! generator. `cargo +nightly fuzz run ir_parser` (see fuzz/README.md).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    flightgen_fuzz::check_ir_bytes(data);
});
