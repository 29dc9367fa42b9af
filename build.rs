//! Builds the importer's C-variadic logger shim (src/fmi/import/logger.c).
fn main() {
    println!("cargo:rerun-if-changed=src/fmi/import/logger.c");
    cc::Build::new()
        .file("src/fmi/import/logger.c")
        .warnings(true)
        .compile("gridfmu_logger");
}
