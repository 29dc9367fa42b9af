//! The ASan runtime that rustc links statically into fuzz-calls must be visible to the ASan-built
//! FMU library loaded with dlopen (its `__asan_*` references are undefined): export the runtime's
//! symbols, and only those, from the executable.
fn main() {
    for pat in ["__asan*", "__sanitizer*", "__lsan*"] {
        println!("cargo:rustc-link-arg-bins=-Wl,--export-dynamic-symbol={pat}");
    }
}
