//! FMI 2.0 call sequences on gridfmu's FMI 2.0 FMUs (the plant, the controller, the baseline),
//! loaded once from `fmu_dir()/fmi2` (`gridfmu_fuzz::run_fmi`).
//! `GRIDFMU_FUZZ_ASAN_SELFTEST=1` instead runs the ASan self-test and must die in it.
#![no_main]

use std::sync::LazyLock;

use arbitrary::Unstructured;
use gridfmu_fuzz::{Target, asan_selftest, check, fmu_dir, load_targets, run_fmi};
use libfuzzer_sys::fuzz_target;

static TARGETS: LazyLock<Vec<Target>> = LazyLock::new(|| {
    load_targets(&fmu_dir().join("fmi2")).unwrap_or_else(|e| {
        panic!("fmi2_calls: {e} (run fuzz/run.sh, which exports and unpacks the FMUs)")
    })
});

fuzz_target!(
    init: {
        LazyLock::force(&TARGETS);
        if std::env::var_os("GRIDFMU_FUZZ_ASAN_SELFTEST").is_some() {
            eprintln!("fmi2_calls: {}", asan_selftest(&TARGETS[0]));
            std::process::exit(3);
        }
    },
    |data: &[u8]| {
        let mut calls = 0;
        check(run_fmi(&mut Unstructured::new(data), &TARGETS, &mut calls));
    }
);
