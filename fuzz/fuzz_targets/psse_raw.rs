//! PSS/E `.raw` texts into `power::import::raw::parse` and `Case::validate_network`: Ok or Err, never a panic or a hang.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = gridfmu_fuzz::parse_psse_raw(text);
    }
});
