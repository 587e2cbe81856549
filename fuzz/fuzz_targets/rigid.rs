#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| rotations_fuzz::rigid::run(data));
