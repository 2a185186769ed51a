//! The FMU's binary without debug information: the dev profile's debug
//! info of every dependency would make it ~200 MB; stripped it is a few MB.
//! Applies to the cdylib only (the rlib `awd fmu` links is untouched).

fn main() {
    println!("cargo::rustc-cdylib-link-arg=-Wl,--strip-debug");
}
