//! The integration tests, one module per subject, in one binary, so that `cargo test`
//! links the library and its generated modules once, not once per subject. Filter by
//! module: `cargo test -p bt-tests --test integration spin::`.
//!
//! The trybuild test is a binary of its own (`compile_fail.rs`): it sets an environment
//! variable for the compilers it starts, which the tests here must not race with.
//!
//! Tests that need an external tool (SPIN, or a Python venv) are listed as ignored,
//! with the reason, when `build.rs` does not find it and `CI` is not set: see
//! `bt_tests::tools`.

mod btcpp;
mod cli;
mod codegen;
mod cortex_m_agent;
mod differential;
mod golden;
mod json;
mod mutations;
mod outside_crate;
mod paper_examples;
mod properties;
mod readme;
mod referee;
mod regressions;
mod spec_errors;
mod spin;
mod synthesis;
mod unsatisfiable;
mod verify;
