//! Serialized FMU states into `SavedState::from_bytes` (the parser behind
//! fmi2DeSerializeFMUstate and fmi3DeserializeFMUState): Ok or Err, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = gridfmu_fuzz::parse_state(data);
});
