//! Whole `.fmu` archives taken as gridfmu's importer takes them before it loads a binary
//! (`gridfmu_fuzz::open_archive`): refused or read, never a panic, and nothing written outside
//! the extraction folder.
#![no_main]

use std::path::PathBuf;
use std::sync::LazyLock;

use libfuzzer_sys::fuzz_target;

static SCRATCH: LazyLock<PathBuf> = LazyLock::new(|| {
    let d = std::env::temp_dir().join(format!("gridfmu-fuzz-archive-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("scratch folder");
    d
});

fuzz_target!(|data: &[u8]| {
    if let Err(e) = gridfmu_fuzz::open_archive(data, &SCRATCH) {
        panic!("{e}");
    }
});
