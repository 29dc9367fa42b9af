//! PSS/E `.dyr` texts into `power::import::dyr::parse`: Ok or Err, never a panic or a hang.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = gridfmu_fuzz::parse_psse_dyr(text);
    }
});
