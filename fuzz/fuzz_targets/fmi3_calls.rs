//! FMI 3.0 call sequences on gridfmu's FMI 3.0 FMUs, loaded once from `fmu_dir()/fmi3`
//! (`gridfmu_fuzz::fmi3::run_fmi3`).
#![no_main]

use std::sync::LazyLock;

use arbitrary::Unstructured;
use gridfmu_fuzz::fmi3::{Target3, load_targets3, run_fmi3};
use gridfmu_fuzz::{check, fmu_dir};
use libfuzzer_sys::fuzz_target;

static TARGETS: LazyLock<Vec<Target3>> = LazyLock::new(|| {
    let t = load_targets3(&fmu_dir().join("fmi3")).unwrap_or_else(|e| panic!("fmi3_calls: {e}"));
    assert!(
        !t.is_empty(),
        "fmi3_calls: no FMI 3.0 FMUs (run fuzz/run.sh, which exports and unpacks them)"
    );
    t
});

fuzz_target!(
    init: {
        LazyLock::force(&TARGETS);
    },
    |data: &[u8]| {
        let mut calls = 0;
        check(run_fmi3(&mut Unstructured::new(data), &TARGETS, &mut calls));
    }
);
