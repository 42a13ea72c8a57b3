//! Parsing rule (3): `$x`, `${name}` and `$(formula)` replaced by text, outside quotes.

use super::diagnostic::{DeckResult, Diagnostic};
use super::text::{scan_quotes, LocatedText, Quote};

/// What substitution needs from the variable table and the expression evaluator.
pub trait Resolver {
    /// The text a variable stands for (`$x`, `${name}`).
    fn variable_text(&mut self, name: &str) -> Result<String, String>;
    /// The text of an immediate formula `$(...)`, evaluated now.
    fn immediate(&mut self, formula: &str) -> Result<String, String>;
}

/// Substitutes every `$` reference outside quotes, in one left-to-right pass (substituted text
/// is not searched again). The replaced characters point at the `$` they came from.
/// `on_step` sees the line after each substitution (LIGGGHTS echoes each of them).
pub fn substitute(
    text: &LocatedText,
    resolver: &mut dyn Resolver,
    on_step: &mut dyn FnMut(&LocatedText),
) -> DeckResult<LocatedText> {
    let chars = &text.chars;
    let mut quoted = vec![false; chars.len()];
    scan_quotes(chars, |i, state, mark| {
        let inside = state != Quote::None || mark > 0;
        for q in quoted.iter_mut().skip(i).take(mark.max(1)) {
            *q = inside;
        }
        true
    });
    let mut out = LocatedText::default();
    let mut i = 0;
    while i < chars.len() {
        let (c, loc) = chars[i];
        if c != '$' || quoted[i] {
            out.push(c, loc);
            i += 1;
            continue;
        }
        let (replacement, consumed) = reference(chars, i, resolver)?;
        for ch in replacement.chars() {
            out.push(ch, loc);
        }
        i += consumed;
        let mut preview = out.clone();
        preview.chars.extend_from_slice(&chars[i..]);
        on_step(&preview);
    }
    Ok(out)
}

/// Resolves the reference starting at the `$` at `start`; returns its text and the number of
/// characters it occupied.
fn reference(
    chars: &[(char, super::source::Loc)],
    start: usize,
    resolver: &mut dyn Resolver,
) -> DeckResult<(String, usize)> {
    let loc = chars[start].1;
    let next = chars.get(start + 1).map(|c| c.0);
    let closing = |open: char, close: char| -> DeckResult<(String, usize)> {
        let mut depth = 0;
        for (k, &(ch, _)) in chars.iter().enumerate().skip(start + 1) {
            if ch == open {
                depth += 1;
            } else if ch == close {
                depth -= 1;
                if depth == 0 {
                    let inner: String = chars[start + 2..k].iter().map(|c| c.0).collect();
                    return Ok((inner, k + 1 - start));
                }
            }
        }
        Err(Diagnostic::error(format!("'${open}' is never closed by '{close}'")).at(loc, 2))
    };
    let (result, consumed) = match next {
        Some('{') => {
            let (name, consumed) = closing('{', '}')?;
            if name.contains('$') {
                return Err(Diagnostic::error(
                    "a variable name cannot contain another '$' reference",
                )
                .at(loc, consumed));
            }
            (resolver.variable_text(&name), consumed)
        }
        Some('(') => {
            let (formula, consumed) = closing('(', ')')?;
            if formula.contains('$') {
                return Err(Diagnostic::error(
                    "an immediate formula $(...) cannot contain another '$' reference",
                )
                .at(loc, consumed)
                .hint("refer to variables inside the formula as v_name"));
            }
            (resolver.immediate(&formula), consumed)
        }
        Some(ch) if !ch.is_whitespace() => (resolver.variable_text(&ch.to_string()), 2),
        _ => {
            return Err(Diagnostic::error("'$' must be followed by a variable name")
                .at(loc, 1)
                .expected("$x, ${name} or $(formula)"))
        }
    };
    result
        .map(|text| (text, consumed))
        .map_err(|message| Diagnostic::error(message).at(loc, consumed))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::deck::source::{FileId, Loc};

    struct Table;
    impl Resolver for Table {
        fn variable_text(&mut self, name: &str) -> Result<String, String> {
            match name {
                "x" => Ok("1.5".into()),
                "name" => Ok("$x".into()),
                _ => Err(format!("variable '{name}' is not defined")),
            }
        }
        fn immediate(&mut self, formula: &str) -> Result<String, String> {
            Ok(format!("<{formula}>"))
        }
    }

    fn located(s: &str) -> LocatedText {
        let mut t = LocatedText::default();
        for (i, c) in s.chars().enumerate() {
            let loc = Loc {
                file: FileId(0),
                line: 3,
                col: i as u32 + 1,
            };
            t.push(c, loc);
        }
        t
    }

    fn run(s: &str) -> DeckResult<String> {
        substitute(&located(s), &mut Table, &mut |_| {}).map(|t| t.as_string())
    }

    #[test]
    fn substitutes_all_three_forms_once() {
        assert_eq!(run("a $x ${x} $(1+2)").unwrap(), "a 1.5 1.5 <1+2>");
        // Substituted text is not searched again.
        assert_eq!(run("${name}").unwrap(), "$x");
    }

    #[test]
    fn leaves_quoted_text_alone() {
        assert_eq!(
            run("print \"$x\" '$x' $x").unwrap(),
            "print \"$x\" '$x' 1.5"
        );
    }

    #[test]
    fn locates_an_undefined_variable_at_its_dollar() {
        let err = run("run ${steps}").unwrap_err();
        assert_eq!(err.loc.unwrap().col, 5);
        assert_eq!(err.width, 8);
        assert_eq!(err.message, "variable 'steps' is not defined");
    }

    #[test]
    fn reports_each_step_for_the_echo() {
        let mut steps = Vec::new();
        substitute(&located("a $x $x"), &mut Table, &mut |t| {
            steps.push(t.as_string())
        })
        .unwrap();
        assert_eq!(steps, ["a 1.5 $x", "a 1.5 1.5"]);
    }
}
