//! The `synthesize!` macro (code generation lands with the code-generation issue).
#![forbid(unsafe_code)]
#![warn(missing_docs)]
