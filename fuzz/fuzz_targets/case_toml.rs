//! Case files (TOML) into `parse_case` and `Case::validate`: Ok or Err, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = gridfmu_fuzz::parse_case_text(text);
    }
});
