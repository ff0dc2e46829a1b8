//! Links the system Tcl 8.6 library (the front end's interpreter, declared by hand in
//! `src/tcl/ffi.rs`): found through pkg-config (`tcl8.6.pc` or `tcl.pc` of `tcl8.6-dev`),
//! or, without pkg-config, `-ltcl8.6` on the linker's default path. Nothing is generated.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    for name in ["tcl8.6", "tcl"] {
        let Ok(lib) = pkg_config::Config::new()
            .range_version("8.6".."8.7")
            .cargo_metadata(false)
            .probe(name)
        else {
            continue;
        };
        for dir in &lib.link_paths {
            println!("cargo:rustc-link-search=native={}", dir.display());
        }
        // the stub library (`-ltclstub8.6`) is for Tcl extensions, not for embedding
        for l in lib.libs.iter().filter(|l| !l.contains("stub")) {
            println!("cargo:rustc-link-lib={l}");
        }
        return;
    }
    println!(
        "cargo:warning=pkg-config found no Tcl 8.6 (install tcl8.6-dev); linking -ltcl8.6 from the default library path"
    );
    println!("cargo:rustc-link-lib=tcl8.6");
}
