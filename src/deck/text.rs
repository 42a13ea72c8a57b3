//! Text whose every character remembers where it came from, so that words built by line
//! continuation, comment removal and variable substitution still point at their source.

use super::source::{FileId, Loc, SourceFile};

/// A string with the source location of each of its characters.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LocatedText {
    /// The characters and where each came from.
    pub chars: Vec<(char, Loc)>,
}

impl LocatedText {
    /// Text all of whose characters point at one location (a command-line value, a substitution).
    pub fn uniform(text: &str, loc: Loc) -> Self {
        LocatedText {
            chars: text.chars().map(|c| (c, loc)).collect(),
        }
    }

    /// The plain string.
    pub fn as_string(&self) -> String {
        self.chars.iter().map(|(c, _)| c).collect()
    }

    /// Location of the first character (or `fallback` for empty text).
    pub fn first_loc(&self, fallback: Loc) -> Loc {
        self.chars.first().map(|&(_, l)| l).unwrap_or(fallback)
    }

    /// Appends one character.
    pub fn push(&mut self, c: char, loc: Loc) {
        self.chars.push((c, loc));
    }
}

/// One command line as read from a text: physical lines joined at a trailing `&`
/// (and across an open `"""`), with the first physical line's number for messages.
#[derive(Clone, Debug)]
pub struct LogicalLine {
    /// The joined text, `&` and newlines removed (kept inside triple quotes).
    pub text: LocatedText,
    /// First physical line, 1-based.
    pub line: u32,
}

/// Splits a text into logical lines following LIGGGHTS's parsing rule (1): a line whose last
/// printable character is `&` continues on the next line (LIGGGHTS 3.8 does this even inside
/// an open quote); a `"""` left open also continues it.
pub fn logical_lines(file_id: FileId, file: &SourceFile) -> Vec<LogicalLine> {
    let mut out = Vec::new();
    let mut current: Option<LogicalLine> = None;
    for number in 1..=file.line_count() {
        let raw = file.line(number);
        let piece: Vec<(char, Loc)> = raw
            .chars()
            .enumerate()
            .map(|(i, c)| {
                let loc = Loc {
                    file: file_id,
                    line: number,
                    col: i as u32 + 1,
                };
                (c, loc)
            })
            .collect();
        let logical = current.get_or_insert_with(|| LogicalLine {
            text: LocatedText::default(),
            line: number,
        });
        if !logical.text.chars.is_empty() && open_triple_quote(&logical.text) {
            let loc = Loc {
                file: file_id,
                line: number,
                col: 1,
            };
            logical.text.push('\n', loc);
        }
        logical.text.chars.extend(piece);
        let trimmed_end = logical
            .text
            .chars
            .iter()
            .rposition(|(c, _)| !c.is_whitespace());
        let continues = match trimmed_end {
            Some(i) if logical.text.chars[i].0 == '&' => {
                logical.text.chars.truncate(i);
                true
            }
            _ => open_triple_quote(&logical.text),
        };
        if !continues {
            out.push(current.take().unwrap());
        }
    }
    if let Some(last) = current {
        out.push(last);
    }
    out
}

/// Quote state of a scan over a line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quote {
    /// Outside quotes.
    None,
    /// Inside `'...'`.
    Single,
    /// Inside `"..."`.
    Double,
    /// Inside `"""..."""`.
    Triple,
}

/// Walks the characters of a text and reports, for each index, the quote state *before*
/// that character is consumed, together with how many characters the quote mark at that
/// position spans (0 if it is not a quote mark that opens or closes).
pub fn scan_quotes(chars: &[(char, Loc)], mut visit: impl FnMut(usize, Quote, usize) -> bool) {
    let mut state = Quote::None;
    let mut i = 0;
    let is_triple =
        |i: usize| chars.len() >= i + 3 && chars[i..i + 3].iter().all(|&(c, _)| c == '"');
    while i < chars.len() {
        let c = chars[i].0;
        let (next, mark) = match state {
            Quote::None if is_triple(i) => (Quote::Triple, 3),
            Quote::None if c == '"' => (Quote::Double, 1),
            Quote::None if c == '\'' => (Quote::Single, 1),
            Quote::Triple if is_triple(i) => (Quote::None, 3),
            Quote::Double if c == '"' => (Quote::None, 1),
            Quote::Single if c == '\'' => (Quote::None, 1),
            s => (s, 0),
        };
        if !visit(i, state, mark) {
            return;
        }
        state = next;
        i += mark.max(1);
    }
}

fn open_triple_quote(text: &LocatedText) -> bool {
    let mut open = false;
    scan_quotes(&text.chars, |_, state, mark| {
        if mark == 3 {
            open = state == Quote::None;
        }
        true
    });
    open
}
