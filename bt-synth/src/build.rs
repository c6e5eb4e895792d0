//! The build-script API (prost-build style): generate a spec's module into `OUT_DIR`
//! and `include!` it.
//!
//! ```no_run
//! // build.rs
//! fn main() -> Result<(), bt_synth::build::BuildError> {
//!     bt_synth::build::Builder::new()
//!         .spec("specs/patrol.toml")
//!         .module("patrol")
//!         .compile()?;
//!     Ok(())
//! }
//! ```
//!
//! ```ignore
//! // src/main.rs: the file holds the whole `pub mod patrol { ... }` item.
//! include!(concat!(env!("OUT_DIR"), "/patrol.rs"));
//! ```
//!
//! The module is exactly what `synthesize!(pub mod patrol from "specs/patrol.toml")`
//! expands to (both call [`codegen::generate_module`]), formatted with prettyplease
//! (the `format` feature, on by default; without it, the same tokens unformatted).
//! Errors are [`BuildError`] values wrapping the library's [`Error`]: their `Display`
//! is the macro's `compile_error!` message, and so is their `Debug`, so a build script
//! whose `main` returns one fails the build showing that message.

use std::path::PathBuf;

use quote::ToTokens;

use crate::codegen::{self, Options, SpecInput};
use crate::error::{Error, ErrorKind};

/// A failed build: the library's [`Error`], shown by `Display` *and* `Debug` as the
/// message `synthesize!` would give (`main` returning `Err` prints the `Debug` form).
#[derive(Clone, PartialEq, Eq)]
pub struct BuildError(pub Error);

impl BuildError {
    /// The library's error.
    #[must_use]
    pub fn error(&self) -> &Error {
        &self.0
    }
}

impl From<Error> for BuildError {
    fn from(e: Error) -> Self {
        BuildError(e)
    }
}

impl std::fmt::Display for BuildError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Display::fmt(&self.0, f)
    }
}

impl std::fmt::Debug for BuildError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Display::fmt(&self.0, f)
    }
}

impl std::error::Error for BuildError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.0)
    }
}

/// The builder's `Result`.
pub type Result<T> = std::result::Result<T, BuildError>;

/// Generates one module from one spec file.
#[derive(Clone, Debug)]
#[must_use = "a Builder does nothing until `compile` or `generate`"]
pub struct Builder {
    spec: Option<String>,
    module: Option<String>,
    visibility: String,
    runtime: Option<String>,
    out_dir: Option<PathBuf>,
    emit_rerun: bool,
}

impl Default for Builder {
    fn default() -> Self {
        Builder::new()
    }
}

impl Builder {
    /// A builder with no spec yet, for a `pub` module using the runtime crate's default
    /// path ([`codegen::Options::new`]'s, `::bt_synth_runtime`).
    pub fn new() -> Builder {
        Builder {
            spec: None,
            module: None,
            visibility: "pub".to_string(),
            runtime: None,
            out_dir: None,
            emit_rerun: true,
        }
    }

    /// The spec file: relative to the crate's directory (`CARGO_MANIFEST_DIR`), or
    /// absolute. Messages name it as given here.
    pub fn spec(mut self, path: impl Into<String>) -> Builder {
        self.spec = Some(path.into());
        self
    }

    /// The module's name, also the output file's (`<name>.rs`). Default: the spec
    /// file's stem in snake case.
    pub fn module(mut self, name: impl Into<String>) -> Builder {
        self.module = Some(name.into());
        self
    }

    /// The module's visibility as Rust source: `pub` (default), `pub(crate)`, or `""`.
    pub fn visibility(mut self, vis: impl Into<String>) -> Builder {
        self.visibility = vis.into();
        self
    }

    /// The runtime crate's path in generated code (default `::bt_synth_runtime`; for a
    /// crate depending on `bt-synth-runtime-core` directly, `::bt_synth_runtime_core`).
    pub fn runtime(mut self, path: impl Into<String>) -> Builder {
        self.runtime = Some(path.into());
        self
    }

    /// Where to write (default: the `OUT_DIR` Cargo gives build scripts).
    pub fn out_dir(mut self, dir: impl Into<PathBuf>) -> Builder {
        self.out_dir = Some(dir.into());
        self
    }

    /// Whether [`Builder::compile`] prints `cargo:rerun-if-changed` (default `true`;
    /// turn it off outside build scripts).
    pub fn emit_rerun_if_changed(mut self, on: bool) -> Builder {
        self.emit_rerun = on;
        self
    }

    fn written_spec(&self) -> Result<&str> {
        self.spec.as_deref().ok_or_else(|| {
            BuildError(
                Error::new(ErrorKind::Codegen, "no spec given")
                    .with_help("call .spec(\"specs/name.toml\") on the builder"),
            )
        })
    }

    /// The module name to use.
    fn module_name(&self, written: &str) -> String {
        self.module.clone().unwrap_or_else(|| {
            let stem = std::path::Path::new(written)
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            codegen::module_name(&stem)
        })
    }

    /// The resolved spec path and the module's formatted source, without writing.
    pub fn generate(&self) -> Result<(PathBuf, String)> {
        let written = self.written_spec()?;
        let base = std::env::var_os("CARGO_MANIFEST_DIR")
            .map(PathBuf::from)
            .or_else(|| std::env::current_dir().ok())
            .unwrap_or_default();
        let path = codegen::resolve_spec_path(written, &[base])?;
        let mut opts = Options::new(self.module_name(written));
        opts.visibility = parse::<syn::Visibility>(&self.visibility, "visibility")?;
        if let Some(runtime) = &self.runtime {
            opts.runtime = parse::<syn::Path>(runtime, "runtime path")?;
        }
        // The written file is tracked by `cargo:rerun-if-changed`, not `include_str!`.
        opts.include_spec = false;
        let input = SpecInput::File {
            path: path.clone(),
            display: written.to_string(),
        };
        let tokens = codegen::generate_module(&input, &opts)?;
        let body = codegen::format(tokens)?;
        Ok((
            path,
            format!("// @generated by bt-synth from `{written}`: do not edit.\n{body}"),
        ))
    }

    /// Generate, write `<out_dir>/<module>.rs` (only if its content changed, so an
    /// unchanged spec does not force a rebuild), print `cargo:rerun-if-changed` for the
    /// spec, and return the written path.
    pub fn compile(&self) -> Result<PathBuf> {
        let written = self.written_spec()?;
        if self.emit_rerun {
            if let Ok(path) = codegen::resolve_spec_path(
                written,
                &[std::env::var_os("CARGO_MANIFEST_DIR")
                    .map(PathBuf::from)
                    .unwrap_or_default()],
            ) {
                println!("cargo:rerun-if-changed={}", path.display());
            }
        }
        let (path, source) = self.generate()?;
        let dir = match &self.out_dir {
            Some(d) => d.clone(),
            None => std::env::var_os("OUT_DIR")
                .map(PathBuf::from)
                .ok_or_else(|| {
                    Error::new(ErrorKind::Codegen, "OUT_DIR is not set")
                        .with_help("call compile() from a build script, or set .out_dir(...)")
                })?,
        };
        let file = dir.join(format!("{}.rs", self.module_name(written)));
        if std::fs::read_to_string(&file).ok().as_deref() != Some(source.as_str()) {
            // OUT_DIR is the build's own: replacing the file there is expected.
            crate::files::write_file(&file, source.as_bytes(), true, &[&path]).map_err(|e| {
                BuildError(Error::new(
                    ErrorKind::Codegen,
                    format!(
                        "cannot write the module for `{written}` to OUT_DIR: {}",
                        e.message
                    ),
                ))
            })?;
        }
        Ok(file)
    }
}

fn parse<T: syn::parse::Parse + ToTokens>(
    text: &str,
    what: &str,
) -> Result<proc_macro2::TokenStream> {
    syn::parse_str::<T>(text)
        .map(|t| t.to_token_stream())
        .map_err(|e| {
            BuildError(Error::new(
                ErrorKind::Codegen,
                format!("invalid {what} `{text}`: {e}"),
            ))
        })
}
