//! The `synthesize!` macro: a behavior tree synthesized from a spec at compile time,
//! as a typed `no_std` module. Use it through `bt-synth-runtime` with its `macros` feature:
//!
//! ```toml
//! [dependencies]
//! bt-synth-runtime = { version = "0.1", features = ["macros"] }
//! ```
//!
//! # Syntax
//!
//! ```ignore
//! // From a spec file, relative to the crate's directory (where its Cargo.toml is):
//! bt_synth_runtime::synthesize!(pub mod mission from "specs/patrol.toml");
//!
//! // Inline, for small worlds and tests: the TOML spec as a string literal.
//! bt_synth_runtime::synthesize!(mod tiny = r#"
//!     task = "F goal"
//!     [world]
//!     kind = "explicit"
//!     states = ["home", "lab"]
//!     actions = ["go"]
//!     initial = "home"
//!     transitions = [{ from = "home", action = "go", to = "lab" }]
//!     [world.labels]
//!     lab = ["goal"]
//! "#);
//! ```
//!
//! Outer attributes (`#[allow(...)]`, doc comments) and any visibility may precede
//! `mod`. The expansion is exactly the module that
//! `bt_synth::build::Builder` writes for the same spec (both call
//! `bt_synth::codegen::generate_module`); the README's "The generated module" lists its
//! public items.
//! The generated code refers to `::bt_synth_runtime`, so the crate must depend on it.
//!
//! # Errors
//!
//! A spec with no solution, or bad input, is a `compile_error!` spanned on the spec
//! argument whose message is the library's rendering: the failing conjunct, the cause,
//! `file:line:col` in the spec (paths as written, never absolute) with the source line,
//! the secondary labels under their lines, the chain of reasons as `= note:` lines and a
//! `= help:` line. They are all text of the one error: a stable proc macro can span only
//! tokens of its input, never a place in the spec file or inside the string literal,
//! and several `compile_error!`s on the same literal would read as several errors.
//!
//! # Paths
//!
//! A relative path is looked up under `CARGO_MANIFEST_DIR`, then, if the file is not
//! there, under `BT_SYNTH_SPEC_DIR` when that variable is set. The second is for
//! harnesses that compile a copy of a crate elsewhere (trybuild builds tests in
//! `target/tests/trybuild/<crate>`, where `CARGO_MANIFEST_DIR` points): set it to the
//! real crate directory before running them. The expansion `include_str!`s the file it
//! read, so Cargo rebuilds the crate when the spec changes.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

use std::path::PathBuf;

use bt_synth::codegen::{self, Options, SpecInput};
use proc_macro::TokenStream;
use quote::ToTokens;
use syn::parse::{Parse, ParseStream};
use syn::{Attribute, Ident, LitStr, Token, Visibility};

/// The variable naming a second directory to resolve relative spec paths against.
const SPEC_DIR_VAR: &str = "BT_SYNTH_SPEC_DIR";

mod kw {
    syn::custom_keyword!(from);
}

/// `attrs vis mod name from "path"` or `attrs vis mod name = "toml"`, optional `;`.
struct Input {
    attrs: Vec<Attribute>,
    vis: Visibility,
    name: Ident,
    spec: LitStr,
    inline: bool,
}

impl Parse for Input {
    fn parse(input: ParseStream) -> syn::Result<Input> {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        input.parse::<Token![mod]>()?;
        let name: Ident = input.parse()?;
        let lookahead = input.lookahead1();
        let inline = if lookahead.peek(kw::from) {
            input.parse::<kw::from>()?;
            false
        } else if lookahead.peek(Token![=]) {
            input.parse::<Token![=]>()?;
            true
        } else {
            return Err(lookahead.error());
        };
        let spec: LitStr = input.parse()?;
        if input.peek(Token![;]) {
            input.parse::<Token![;]>()?;
        }
        if !input.is_empty() {
            if inline && input.peek(LitStr) {
                return Err(syn::Error::new(spec.span(), early_end(&spec)));
            }
            return Err(input.error(
                "expected the end of `synthesize!(mod NAME from \"spec.toml\")` or `synthesize!(mod NAME = \"...toml...\")`",
            ));
        }
        Ok(Input {
            attrs,
            vis,
            name,
            spec,
            inline,
        })
    }
}

/// The message for an inline spec whose literal ended early: a string literal follows
/// it, so the text went on past a `"` followed by as many `#` as the literal opened with
/// (in a grid spec, most often the legend line `"#" = ["obstacle"]` inside `r#"...."#`).
fn early_end(spec: &LitStr) -> String {
    let written = spec.token().to_string();
    let hashes = written
        .strip_prefix('r')
        .map(|rest| rest.len() - rest.trim_start_matches('#').len());
    let (ended, more) = match hashes {
        Some(n) => (format!("\"{}", "#".repeat(n)), "#".repeat(n + 1)),
        None => ("\"".to_string(), "#".to_string()),
    };
    format!(
        "the inline spec ends early, at the first `{ended}` in its text (a legend line such \
         as `\"#\" = [\"obstacle\"]`?)\n\
         help: open it with `r{more}\"` and close it with `\"{more}`: \
         `synthesize!(mod NAME = r{more}\"...\"{more})`"
    )
}

/// Synthesizes a behavior tree from a spec and expands to its module.
///
/// `synthesize!(pub mod mission from "specs/patrol.toml");` reads the file (relative to
/// the crate's directory), or `synthesize!(mod m = r#"...toml..."#);` takes the spec
/// inline. See the crate docs for the paths, the errors and the generated module.
#[proc_macro]
pub fn synthesize(input: TokenStream) -> TokenStream {
    let input = syn::parse_macro_input!(input as Input);
    match expand(&input) {
        Ok(tokens) => tokens.into(),
        Err(e) => syn::Error::new(input.spec.span(), e.to_string())
            .to_compile_error()
            .into(),
    }
}

// The error is built once, on the failure path, and turned into a `compile_error!`.
#[allow(clippy::result_large_err)]
fn expand(input: &Input) -> bt_synth::Result<proc_macro2::TokenStream> {
    let mut opts = Options::new(input.name.to_string());
    opts.visibility = input.vis.to_token_stream();
    opts.attributes = input.attrs.iter().map(ToTokens::to_token_stream).collect();
    let spec = if input.inline {
        SpecInput::Inline {
            text: input.spec.value(),
            name: "<inline>".to_string(),
        }
    } else {
        let written = input.spec.value();
        let bases: Vec<PathBuf> = ["CARGO_MANIFEST_DIR", SPEC_DIR_VAR]
            .iter()
            .filter_map(|v| std::env::var_os(v).map(PathBuf::from))
            .collect();
        SpecInput::File {
            path: codegen::resolve_spec_path(&written, &bases)?,
            display: written,
        }
    };
    codegen::generate_module(&spec, &opts)
}
