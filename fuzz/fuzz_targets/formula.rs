//! The formula parser and fragment classifier on arbitrary text: never a panic, and an
//! error's span lies within the text.
#![no_main]

use bt_synth::ltl::{parse_assumptions, parse_task, Symbols};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let symbols = Symbols {
        agent: ["obstacle", "A", "B", "F", "G"].map(String::from).to_vec(),
        env: ["alarm", "e2"].map(String::from).to_vec(),
    };
    match parse_task(text, &symbols) {
        Ok(conjuncts) => {
            for c in conjuncts {
                assert!(c.span.end <= text.len(), "conjunct span out of the text");
            }
        }
        Err(e) => assert!(e.span.start <= text.len() + 1, "error span out of the text"),
    }
    let _ = parse_assumptions(text, &symbols);
});
