//! Deck errors and warnings as the user sees them:
//! `in.deck:42:17: error: ...`, the line with a caret under the word, what was expected, a hint.

use super::source::{Loc, SourceMap};
use std::fmt::Write;

/// How bad a diagnostic is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// The deck cannot run as written.
    Error,
    /// The deck runs, but probably not as intended.
    Warning,
}

/// One located message about a deck.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic {
    /// Error or warning.
    pub severity: Severity,
    /// Where the offending text came from; `None` for problems with no place in a deck.
    pub loc: Option<Loc>,
    /// Length in characters of the offending text (the caret's width), at least 1.
    pub width: usize,
    /// What is wrong, in one sentence.
    pub message: String,
    /// The form the command or value should have had.
    pub expected: Option<String>,
    /// How to fix it, where that is known.
    pub hint: Option<String>,
    /// The command was well formed and failed while acting (a run that stopped): its
    /// expected form would not help, so none is added.
    pub while_running: bool,
}

impl Diagnostic {
    /// An error at no particular place.
    pub fn error(message: impl Into<String>) -> Self {
        Diagnostic {
            severity: Severity::Error,
            loc: None,
            width: 1,
            message: message.into(),
            expected: None,
            hint: None,
            while_running: false,
        }
    }

    /// A warning at no particular place.
    pub fn warning(message: impl Into<String>) -> Self {
        Diagnostic {
            severity: Severity::Warning,
            ..Diagnostic::error(message)
        }
    }

    /// Places the diagnostic at `loc`, underlining `width` characters.
    pub fn at(mut self, loc: Loc, width: usize) -> Self {
        self.loc = Some(loc);
        self.width = width.max(1);
        self
    }

    /// Places the diagnostic unless it already has a place.
    pub fn or_at(self, loc: Loc, width: usize) -> Self {
        if self.loc.is_some() {
            self
        } else {
            self.at(loc, width)
        }
    }

    /// Adds the expected form.
    pub fn expected(mut self, expected: impl Into<String>) -> Self {
        self.expected = Some(expected.into());
        self
    }

    /// Marks an error that happened while a well-formed command acted.
    pub fn while_running(mut self) -> Self {
        self.while_running = true;
        self
    }

    /// Adds the expected form unless one is already there (or the command was well formed).
    pub fn or_expected(self, expected: &str) -> Self {
        if self.expected.is_some() || self.while_running {
            self
        } else {
            self.expected(expected)
        }
    }

    /// Adds a hint.
    pub fn hint(mut self, hint: impl Into<String>) -> Self {
        self.hint = Some(hint.into());
        self
    }

    /// Renders the diagnostic in the compiler-like form documented in docs/deck-language.md.
    pub fn render(&self, sources: &SourceMap) -> String {
        let kind = match self.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        let mut out = String::new();
        match self.loc {
            Some(loc) => {
                let file = sources.get(loc.file);
                let _ = writeln!(
                    out,
                    "{}:{}:{}: {kind}: {}",
                    file.name, loc.line, loc.col, self.message
                );
                let text = file.line(loc.line).replace('\t', " ");
                let number = loc.line.to_string();
                let pad = " ".repeat(number.len());
                let _ = writeln!(out, " {number} | {text}");
                let _ = writeln!(
                    out,
                    " {pad} | {}{}",
                    " ".repeat(loc.col.saturating_sub(1) as usize),
                    "^".repeat(self.width)
                );
            }
            None => {
                let _ = writeln!(out, "{kind}: {}", self.message);
            }
        }
        if let Some(expected) = &self.expected {
            let _ = writeln!(out, "  expected: {expected}");
        }
        if let Some(hint) = &self.hint {
            let _ = writeln!(out, "  hint: {hint}");
        }
        out
    }
}

/// Result of anything that reads a deck.
pub type DeckResult<T> = Result<T, Diagnostic>;
