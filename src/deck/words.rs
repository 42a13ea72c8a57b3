//! Parsing rules (2), (4) and (6) of the LIGGGHTS manual: comments, words, and quotes.

use super::diagnostic::{DeckResult, Diagnostic};
use super::source::Loc;
use super::text::{scan_quotes, LocatedText, Quote};

/// One argument of a command, quotes removed, with the place it came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Word {
    /// The word as the command receives it.
    pub text: String,
    /// Where its first character came from.
    pub loc: Loc,
    /// How many source characters it spans (for the caret).
    pub width: usize,
    /// Whether it was written in quotes (then it was not substituted at line level).
    pub quoted: bool,
}

impl Word {
    /// The word's text.
    pub fn as_str(&self) -> &str {
        &self.text
    }

    /// A diagnostic pointing at this word.
    pub fn error(&self, message: impl Into<String>) -> Diagnostic {
        Diagnostic::error(message).at(self.loc, self.width)
    }

    /// A warning pointing at this word.
    pub fn warning(&self, message: impl Into<String>) -> Diagnostic {
        Diagnostic::warning(message).at(self.loc, self.width)
    }
}

/// Removes everything from the first `#` outside quotes onward (rule 2).
pub fn strip_comment(text: &mut LocatedText) {
    let mut cut = None;
    scan_quotes(&text.chars, |i, state, _| {
        if state == Quote::None && text.chars[i].0 == '#' {
            cut = Some(i);
            return false;
        }
        true
    });
    if let Some(i) = cut {
        text.chars.truncate(i);
    }
}

/// Splits a line into words at whitespace; a word that starts with `'`, `"` or `"""` runs to
/// the matching closing quote and may contain whitespace (rules 4 and 6).
pub fn split_words(text: &LocatedText) -> DeckResult<Vec<Word>> {
    let chars = &text.chars;
    let mut words = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        if chars[i].0.is_whitespace() {
            i += 1;
            continue;
        }
        let start = i;
        let quote = if chars[i..].iter().take(3).filter(|c| c.0 == '"').count() == 3 {
            "\"\"\""
        } else if chars[i].0 == '"' {
            "\""
        } else if chars[i].0 == '\'' {
            "'"
        } else {
            ""
        };
        let (body_start, body_end, next) = if quote.is_empty() {
            let end = (i..chars.len())
                .find(|&j| chars[j].0.is_whitespace())
                .unwrap_or(chars.len());
            (i, end, end)
        } else {
            let q: Vec<char> = quote.chars().collect();
            let open = i + q.len();
            let close = (open..chars.len()).find(|&j| {
                chars[j..]
                    .iter()
                    .take(q.len())
                    .map(|c| c.0)
                    .eq(q.iter().copied())
            });
            let Some(close) = close else {
                return Err(Diagnostic::error(format!(
                    "unbalanced quotes: {quote} is never closed"
                ))
                .at(chars[start].1, quote.len())
                .hint("close the quoted text on the same line, or continue the line with '&'"));
            };
            let after = close + q.len();
            if after < chars.len() && !chars[after].0.is_whitespace() {
                return Err(Diagnostic::error(format!(
                    "unexpected text right after the closing {quote}"
                ))
                .at(chars[after].1, 1)
                .hint("separate words with a space"));
            }
            (open, close, after)
        };
        let body = &chars[body_start..body_end];
        let mut distinct: Vec<Loc> = body.iter().map(|c| c.1).collect();
        distinct.dedup();
        words.push(Word {
            text: body.iter().map(|c| c.0).collect(),
            loc: chars[start].1,
            width: distinct.len() + 2 * quote.len(),
            quoted: !quote.is_empty(),
        });
        i = next;
    }
    Ok(words)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::deck::source::FileId;

    fn located(s: &str) -> LocatedText {
        let mut t = LocatedText::default();
        for (i, c) in s.chars().enumerate() {
            t.push(
                c,
                Loc {
                    file: FileId(0),
                    line: 1,
                    col: i as u32 + 1,
                },
            );
        }
        t
    }

    fn words(s: &str) -> Vec<String> {
        let mut t = located(s);
        strip_comment(&mut t);
        split_words(&t)
            .unwrap()
            .into_iter()
            .map(|w| w.text)
            .collect()
    }

    #[test]
    fn comments_end_the_line_outside_quotes_only() {
        assert_eq!(words("run 10 # steps"), ["run", "10"]);
        assert_eq!(words("print \"a # b\" # c"), ["print", "a # b"]);
        assert_eq!(words("# whole line"), Vec::<String>::new());
    }

    #[test]
    fn quotes_group_words_and_nest_one_level() {
        assert_eq!(
            words("if \"$a > 1\" then \"print 'big $a'\""),
            ["if", "$a > 1", "then", "print 'big $a'"]
        );
        assert_eq!(
            words("print \"\"\"say \"hi\" 'x'\"\"\""),
            ["print", "say \"hi\" 'x'"]
        );
        assert_eq!(words("a 'b c' d"), ["a", "b c", "d"]);
    }

    #[test]
    fn words_know_their_columns() {
        let w = split_words(&located("fix  w all wal/gran")).unwrap();
        assert_eq!(w[3].loc.col, 12);
        assert_eq!(w[3].width, 8);
    }

    #[test]
    fn an_unclosed_quote_is_located() {
        let err = split_words(&located("print \"abc")).unwrap_err();
        assert_eq!(err.loc.unwrap().col, 7);
        assert!(err.message.contains("never closed"));
    }
}
