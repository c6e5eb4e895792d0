//! Classification into the fragment (stub: the real one is being written).
use super::{AssumptionPart, Conjunct, FormulaError, Symbols, TaskPart};

/// Parse and classify a task formula.
pub fn parse_task(_text: &str, _symbols: &Symbols) -> Result<Vec<Conjunct<TaskPart>>, FormulaError> {
    Ok(Vec::new())
}

/// Parse and classify an assumption formula.
pub fn parse_assumptions(
    _text: &str,
    _symbols: &Symbols,
) -> Result<Vec<Conjunct<AssumptionPart>>, FormulaError> {
    Ok(Vec::new())
}
