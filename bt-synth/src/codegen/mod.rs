//! Code generation: a synthesized tree as a typed, `no_std` Rust module.
//!
//! [`generate`] turns a spec and its [`Synthesis`] into the tokens of one module item;
//! [`generate_module`] also loads and synthesizes the spec, and is what both the
//! `synthesize!` macro and the build-script [`Builder`](crate::build::Builder) call, so
//! the two produce the same module. [`format()`] writes tokens as a source file
//! (pretty-printed with the `format` feature, on by default).
//!
//! The generated module (the README's "The generated module" lists its public items)
//! holds `State` (with `StateName` and `Display`), `Label`, `Action`,
//! `Env`, `tau`, the spec's conjuncts as text and as `CONJUNCTS`, and `Tree`, whose
//! memory is private and whose `tick` is one private function per control node of the
//! IR, each ticking its children in turn and calling `bt-runtime`'s node semantics
//! (`Control`, `start_index`, `resume_index`) on their statuses, as the interpreter and
//! [`Machine`](crate::tree::Machine) do. Every public
//! name comes from the spec, none from the tree's internal labels. The node functions
//! are generic over an observer: `()` for `tick`, a runtime `Trace` for `tick_traced`,
//! which exists only with the runtime's `trace` feature (the runtime's `__if_trace!`
//! decides, since a `cfg` in generated code would test the user's features). Per-state data
//! (labels, transitions, move choices, regions) lives in `static` tables, so the code
//! grows with the formula and only the tables with the map. Generated code names only
//! `core::` items and the runtime crate (default `::bt_synth_runtime`), never allocates,
//! has no `unsafe`, and is deterministic: the same spec gives byte-identical output.

mod model;
mod module;
mod names;
mod tables;
mod tick;
mod types;

use std::path::{Path, PathBuf};

use proc_macro2::TokenStream;
use quote::quote;

use crate::error::{Error, ErrorKind, Result};
use crate::source::Source;
use crate::spec::Spec;
use crate::synth::{synthesize, Synthesis};

/// How to generate a module.
#[derive(Clone, Debug)]
pub struct Options {
    /// The module's name (a Rust identifier).
    pub module: String,
    /// Its visibility as tokens: `pub`, `pub(crate)`, or empty for private.
    pub visibility: TokenStream,
    /// Outer attributes to put on the module, as tokens.
    pub attributes: TokenStream,
    /// The runtime crate's path in generated code.
    pub runtime: TokenStream,
    /// The spec file to `include_str!` so Cargo rebuilds when it changes: an absolute
    /// path (it appears only inside generated code, never in messages).
    pub track: Option<PathBuf>,
    /// The spec's name as the user wrote it, for the docs.
    pub spec_name: String,
    /// Whether [`generate_module`] sets `track` for a spec file (default `true`: the
    /// macro's only way to make Cargo rebuild). Off for output that is a file of its
    /// own (build scripts use `cargo:rerun-if-changed`; `bt-synth codegen` prints), so
    /// that no absolute path of the build machine lands in it.
    pub include_spec: bool,
}

impl Options {
    /// Options for a public module called `module`, using `::bt_synth_runtime`.
    #[must_use]
    pub fn new(module: impl Into<String>) -> Options {
        Options {
            module: module.into(),
            visibility: quote!(pub),
            attributes: TokenStream::new(),
            runtime: quote!(::bt_synth_runtime),
            track: None,
            spec_name: String::new(),
            include_spec: true,
        }
    }
}

/// Where a spec comes from.
#[derive(Clone, Debug)]
pub enum SpecInput {
    /// A file, read from `path`, named `display` in messages (the path as the user
    /// wrote it, relative to their crate).
    File {
        /// Where to read it.
        path: PathBuf,
        /// Its name in messages and docs.
        display: String,
    },
    /// Spec text given inline, named `name` in messages (e.g. `<inline>`).
    Inline {
        /// The TOML text.
        text: String,
        /// Its name in messages and docs.
        name: String,
    },
}

/// The tokens of the module for `spec` and its synthesis `syn`: one `mod` item.
///
/// Fails only if the tree is malformed (an internal error: synthesis never produces
/// one) or a name in `opts` is not an identifier.
pub fn generate(spec: &Spec, syn: &Synthesis, opts: &Options) -> Result<TokenStream> {
    let model = model::Model::new(spec, syn, opts)?;
    Ok(module::module(&model))
}

/// Load the spec from `input`, synthesize, and generate its module (what the macro and
/// the build-script API both do). Errors are the library's, with the spec's display
/// name and location; none contains an absolute path.
pub fn generate_module(input: &SpecInput, opts: &Options) -> Result<TokenStream> {
    let mut opts = opts.clone();
    let spec = match input {
        SpecInput::File { path, display } => {
            let spec = Spec::load_named(path, display)?;
            opts.track = opts.include_spec.then(|| absolute(path));
            // The docs are generated text: an absolute path (a spec given as one, outside
            // the current directory) would be this machine's, so only its file name.
            let shown = Path::new(display);
            opts.spec_name = if shown.is_absolute() {
                shown
                    .file_name()
                    .map_or_else(String::new, |n| n.to_string_lossy().into_owned())
            } else {
                display.clone()
            };
            spec
        }
        SpecInput::Inline { text, name } => {
            opts.track = None;
            opts.spec_name = name.clone();
            Spec::parse(Source::new(name.clone(), text.clone()))?
        }
    };
    let syn = synthesize(&spec)?;
    generate(&spec, &syn, &opts)
}

/// `tokens` (a module item, or any items) as a formatted Rust source file.
pub fn format(tokens: TokenStream) -> Result<String> {
    let file: syn::File = syn::parse2(tokens).map_err(|e| {
        Error::new(
            ErrorKind::Codegen,
            format!("internal error: generated code does not parse: {e}"),
        )
    })?;
    #[cfg(feature = "format")]
    let text = prettyplease::unparse(&file);
    // Without the `format` feature: the same tokens on one line (valid, not pretty).
    #[cfg(not(feature = "format"))]
    let text = format!("{}\n", quote::ToTokens::into_token_stream(file));
    Ok(text)
}

/// Resolve a spec path as the user wrote it against the first of `bases` (crate
/// directories) under which the file exists; an absolute path stands for itself. The
/// error names the path as written, never a base. The `synthesize!` macro and
/// [`Builder`](crate::build::Builder) resolve their spec paths with it, for a
/// [`SpecInput::File`].
pub fn resolve_spec_path(written: &str, bases: &[PathBuf]) -> Result<PathBuf> {
    let path = Path::new(written);
    if path.is_absolute() {
        return Ok(path.to_path_buf());
    }
    for base in bases {
        let candidate = base.join(path);
        if candidate.is_file() {
            return Ok(candidate);
        }
    }
    let what = if bases.iter().any(|b| b.join(path).exists()) {
        "is not a file"
    } else {
        "not found"
    };
    Err(Error::new(
        ErrorKind::Io,
        format!("cannot read spec `{written}`: {what}"),
    )
    .with_help("spec paths are relative to the crate's directory (where its Cargo.toml is)"))
}

/// `name` as a snake-case identifier: a spec file's stem as the module's name, as
/// [`Builder`](crate::build::Builder) and `bt-synth codegen` name it by default.
#[must_use]
pub fn module_name(name: &str) -> String {
    names::snake(name, "spec")
}

/// `path` made absolute and canonical where possible, for `include_str!`.
fn absolute(path: &Path) -> PathBuf {
    path.canonicalize().unwrap_or_else(|_| {
        std::env::current_dir()
            .map(|d| d.join(path))
            .unwrap_or_else(|_| path.to_path_buf())
    })
}

#[cfg(test)]
mod tests;
