//! Typed access to a command's arguments, with located errors.

use super::diagnostic::{DeckResult, Diagnostic};
use super::source::Loc;
use super::suggest::did_you_mean;
use super::words::Word;

/// The words of one command: its name and arguments.
#[derive(Clone, Copy, Debug)]
pub struct Args<'a> {
    /// The command word (`fix`, `run`, ...).
    pub command: &'a Word,
    /// The arguments after it.
    pub words: &'a [Word],
}

impl<'a> Args<'a> {
    /// Number of arguments.
    pub fn len(&self) -> usize {
        self.words.len()
    }

    /// Whether there are no arguments.
    pub fn is_empty(&self) -> bool {
        self.words.is_empty()
    }

    /// Where text missing from the end of the line would have stood.
    pub fn end_loc(&self) -> (Loc, usize) {
        let last = self.words.last().unwrap_or(self.command);
        let mut loc = last.loc;
        loc.col += last.width as u32;
        (loc, 1)
    }

    /// Argument `i`, or an error saying that `what` is missing.
    pub fn word(&self, i: usize, what: &str) -> DeckResult<&'a Word> {
        self.words.get(i).ok_or_else(|| {
            let (loc, width) = self.end_loc();
            Diagnostic::error(format!("missing {what}")).at(loc, width)
        })
    }

    /// Argument `i` as text.
    pub fn text(&self, i: usize, what: &str) -> DeckResult<&'a str> {
        self.word(i, what).map(Word::as_str)
    }

    /// Argument `i` as a real number.
    pub fn f64(&self, i: usize, what: &str) -> DeckResult<f64> {
        let w = self.word(i, what)?;
        parse_f64(w.as_str())
            .ok_or_else(|| w.error(format!("expected a number for {what}, found '{}'", w.text)))
    }

    /// Argument `i` as a real number greater than zero.
    pub fn positive_f64(&self, i: usize, what: &str) -> DeckResult<f64> {
        let value = self.f64(i, what)?;
        if value > 0.0 {
            Ok(value)
        } else {
            Err(self.words[i].error(format!("{what} must be positive, found {value}")))
        }
    }

    /// Argument `i` as an integer.
    pub fn i64(&self, i: usize, what: &str) -> DeckResult<i64> {
        let w = self.word(i, what)?;
        parse_i64(w.as_str()).ok_or_else(|| {
            w.error(format!(
                "expected an integer for {what}, found '{}'",
                w.text
            ))
        })
    }

    /// Argument `i` as a non-negative integer.
    pub fn count(&self, i: usize, what: &str) -> DeckResult<u64> {
        let value = self.i64(i, what)?;
        u64::try_from(value)
            .map_err(|_| self.words[i].error(format!("{what} must not be negative, found {value}")))
    }

    /// Argument `i`, which must be one of `choices`.
    pub fn choice(
        &self,
        i: usize,
        what: &str,
        choices: &[&'static str],
    ) -> DeckResult<&'static str> {
        let w = self.word(i, &format!("{what} ({})", choices.join("|")))?;
        choices
            .iter()
            .copied()
            .find(|c| *c == w.as_str())
            .ok_or_else(|| {
                w.error(format!(
                    "expected {what} ({}), found '{}'{}",
                    choices.join("|"),
                    w.text,
                    did_you_mean(w.as_str(), choices.iter().copied())
                ))
            })
    }

    /// Argument `i` as `yes`/`no`.
    pub fn yes_no(&self, i: usize, what: &str) -> DeckResult<bool> {
        Ok(self.choice(i, what, &["yes", "no"])? == "yes")
    }

    /// Fails unless the command has between `min` and `max` arguments.
    pub fn expect_count(&self, min: usize, max: usize) -> DeckResult<()> {
        if self.words.len() < min {
            let (loc, width) = self.end_loc();
            let needed = if min == max {
                format!("{min}")
            } else {
                format!("at least {min}")
            };
            return Err(Diagnostic::error(format!(
                "'{}' needs {needed} argument{}, found {}",
                self.command.text,
                if min == 1 { "" } else { "s" },
                self.words.len()
            ))
            .at(loc, width));
        }
        if self.words.len() > max {
            return Err(self.words[max].error(format!(
                "unexpected argument '{}': '{}' takes at most {max}",
                self.words[max].text, self.command.text
            )));
        }
        Ok(())
    }

    /// The arguments from `i` on.
    pub fn rest(&self, i: usize) -> Args<'a> {
        Args {
            command: self.command,
            words: self.words.get(i..).unwrap_or(&[]),
        }
    }
}

/// Parses a real number as LIGGGHTS's numeric check accepts it: digits, sign, decimal point
/// and exponent only (no `inf`, `nan` or hexadecimal).
pub fn parse_f64(text: &str) -> Option<f64> {
    let plain = !text.is_empty()
        && text
            .chars()
            .all(|c| c.is_ascii_digit() || matches!(c, '+' | '-' | '.' | 'e' | 'E'))
        && text.chars().any(|c| c.is_ascii_digit());
    plain.then(|| text.parse().ok()).flatten()
}

/// Parses an integer (optional sign, digits).
pub fn parse_i64(text: &str) -> Option<i64> {
    text.parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_parse_as_liggghts_checks_them() {
        assert_eq!(parse_f64("1.0e-5"), Some(1.0e-5));
        assert_eq!(parse_f64("-3"), Some(-3.0));
        assert_eq!(parse_f64("inf"), None);
        assert_eq!(parse_f64("NaN"), None);
        assert_eq!(parse_f64("1.0.0"), None);
        assert_eq!(parse_f64("."), None);
        assert_eq!(parse_i64("12"), Some(12));
        assert_eq!(parse_i64("1.5"), None);
    }
}
