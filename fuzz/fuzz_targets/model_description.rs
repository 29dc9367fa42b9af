//! modelDescription.xml of FMI 2.0 and 3.0 read as gridfmu's importer reads it
//! (`gridfmu_host::import::Description::read`): Ok or Err, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(xml) = std::str::from_utf8(data) {
        let _ = gridfmu_fuzz::read_description(xml);
    }
});
