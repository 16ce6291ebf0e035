//! Compiles the C half of the FMI logger: a C-variadic function, which stable Rust cannot define.

fn main() {
    println!("cargo:rerun-if-changed=csrc/logger.c");
    cc::Build::new()
        .file("csrc/logger.c")
        .warnings(true)
        .extra_warnings(true)
        .compile("fmi_import_logger");
}
