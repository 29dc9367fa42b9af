//! The ASan runtime that rustc links statically into the targets, and libFuzzer's coverage
//! callbacks, must be visible to the instrumented FMU library loaded with dlopen (its `__asan_*`,
//! `__sanitizer_cov_*` and `__sancov_*` references are undefined): export those symbols, and only
//! those, from the executables.
fn main() {
    for pat in ["__asan*", "__sanitizer*", "__lsan*", "__sancov*"] {
        println!("cargo:rustc-link-arg-bins=-Wl,--export-dynamic-symbol={pat}");
    }
}
