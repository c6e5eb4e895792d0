//! `synthesize!` through trybuild: specs with no solution and bad input fail to compile
//! with the library's explanation spanned on the spec argument (each `.rs` under
//! `compile-fail/` with its `.stderr`), and the paper's examples compile without
//! warnings (`compile-pass/`).
//!
//! trybuild builds the cases in a copy of this crate under `target/tests/trybuild`, so
//! `CARGO_MANIFEST_DIR` points there; `BT_SYNTH_SPEC_DIR` tells the macro where the
//! real crate, and its `specs/`, are.

#[test]
fn compile_fail_and_pass() {
    // Safe here: set before trybuild starts its child processes, and read only by them.
    std::env::set_var("BT_SYNTH_SPEC_DIR", env!("CARGO_MANIFEST_DIR"));
    let t = trybuild::TestCases::new();
    t.compile_fail("compile-fail/*.rs");
    t.pass("compile-pass/*.rs");
}
