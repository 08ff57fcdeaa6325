//! Compiles the master's FMI logger callback (`src/master/logger.c`): the FMI 2.0 logger is a
//! C-variadic function, which stable Rust cannot define.

fn main() {
    println!("cargo:rerun-if-changed=src/master/logger.c");
    cc::Build::new()
        .file("src/master/logger.c")
        .warnings(true)
        .compile("arcc_master_logger");
}
