//! bt-runtime (stub).
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]
