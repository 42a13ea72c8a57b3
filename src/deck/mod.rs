//! The deck language: source texts and locations, logical lines, comments and words,
//! `$` substitution, variables, expressions, number formats and diagnostics.

pub mod args;
pub mod diagnostic;
pub mod evaluate;
pub mod expr;
pub mod numfmt;
pub mod references;
pub mod source;
pub mod substitute;
pub mod suggest;
pub mod text;
pub mod variables;
pub mod words;
