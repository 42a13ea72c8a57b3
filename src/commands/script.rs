//! The script-control commands of the deck language: variable, include, label, jump, next,
//! if, print, echo, log, clear, quit (LIGGGHTS manual pages of the same names).

use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::deck::expr;
use crate::deck::numfmt::Printf;
use crate::deck::variables::Variable;
use crate::deck::words::Word;
use crate::engine::Simulation;
use crate::output::console::Echo;
use crate::session::{Mode, Session};
use std::io::Write;

/// `variable name style args...`
pub fn variable(s: &mut Session, a: Args) -> DeckResult<()> {
    let name = a.word(0, "variable name")?;
    if name.text.is_empty()
        || !name
            .text
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_')
    {
        return Err(name.error(format!(
            "variable name '{}' may contain only letters, digits and underscores",
            name.text
        )));
    }
    let style = a.choice(
        1,
        "variable style",
        &[
            "delete", "index", "loop", "world", "universe", "uloop", "string", "getenv", "file",
            "equal", "atom", "format",
        ],
    )?;
    let values = a.rest(2);
    let var = match style {
        "delete" => {
            values.expect_count(0, 0)?;
            s.vars.delete(&name.text);
            return Ok(());
        }
        "index" | "world" | "universe" => {
            values.expect_count(1, usize::MAX)?;
            Variable::Index {
                values: values.words.iter().map(|w| w.text.clone()).collect(),
                current: 0,
            }
        }
        "loop" | "uloop" => loop_variable(values)?,
        "string" | "getenv" => {
            values.expect_count(1, 1)?;
            let text = values.words[0].text.clone();
            if style == "string" {
                Variable::Str(text)
            } else {
                Variable::Getenv(text)
            }
        }
        "file" => {
            values.expect_count(1, 1)?;
            file_variable(s, &values.words[0])?
        }
        "equal" | "atom" => {
            values.expect_count(1, 1).map_err(|d| {
                d.hint("a formula with spaces must be quoted: variable x equal \"a + b\"")
            })?;
            let formula = &values.words[0];
            check_formula(formula)?;
            if style == "equal" {
                Variable::Equal(formula.text.clone())
            } else {
                Variable::Atom(formula.text.clone())
            }
        }
        _ => {
            values.expect_count(2, 2)?;
            let (source, format) = (&values.words[0], &values.words[1]);
            let printf = Printf::parse(&format.text).map_err(|e| {
                format.error(format!("invalid format '{}': {}", format.text, e.message))
            })?;
            if printf.conversions() != 1 {
                return Err(
                    format.error("a format variable needs exactly one conversion, e.g. %.3f")
                );
            }
            Variable::Format {
                variable: source.text.clone(),
                format: format.text.clone(),
            }
        }
    };
    s.vars.define(&name.text, var).map_err(|m| name.error(m))?;
    Ok(())
}

/// `loop N [pad]` or `loop N1 N2 [pad]`.
fn loop_variable(values: Args) -> DeckResult<Variable> {
    values.expect_count(1, 3)?;
    let pad = values.words.last().is_some_and(|w| w.text == "pad");
    let numbers = values.len() - usize::from(pad);
    if numbers == 0 || numbers > 2 {
        return Err(values.words[0].error("expected: loop N [pad] or loop N1 N2 [pad]"));
    }
    let (first, last) = if numbers == 1 {
        (1, values.i64(0, "loop size N")?)
    } else {
        (
            values.i64(0, "loop start N1")?,
            values.i64(1, "loop end N2")?,
        )
    };
    if numbers == 1 && last < 1 {
        return Err(values.words[0].error(format!("loop size must be at least 1, found {last}")));
    }
    if first > last || last < 0 {
        return Err(values.words[0].error(format!(
            "loop needs N1 <= N2 and N2 >= 0, found {first} {last}"
        )));
    }
    let width = if pad { last.to_string().len() } else { 0 };
    Ok(Variable::Loop {
        current: first,
        last,
        pad: width,
    })
}

/// `file FILENAME`: one value per line, skipping blank lines and `#` comments.
fn file_variable(s: &Session, word: &Word) -> DeckResult<Variable> {
    let path = s.resolve_path(word);
    let text = std::fs::read_to_string(&path)
        .map_err(|e| word.error(format!("cannot read file '{}': {e}", word.text)))?;
    let values: Vec<String> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(str::to_string)
        .collect();
    if values.is_empty() {
        return Err(word.error(format!("file '{}' holds no values", word.text)));
    }
    Ok(Variable::Index { values, current: 0 })
}

/// Parses a formula word, pointing an error at the offending character.
fn check_formula(word: &Word) -> DeckResult<()> {
    expr::parse(&word.text).map(|_| ()).map_err(|e| {
        let mut loc = word.loc;
        let before = word.text.get(..e.offset).map_or(0, |t| t.chars().count());
        if word.width >= word.text.chars().count() {
            loc.col += (before + usize::from(word.quoted)) as u32;
        }
        Diagnostic::error(format!("invalid formula: {}", e.message)).at(loc, 1)
    })
}

/// `include FILE`
pub fn include(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 1)?;
    s.include(&a.words[0])
}

/// `label ID`: a target for `jump`; does nothing when reached.
pub fn label(_: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 1)
}

/// `jump FILE|SELF [label]`
pub fn jump(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 2)?;
    s.jump(&a.words[0], a.words.get(1))
}

/// `next var1 var2 ...`
pub fn next(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, usize::MAX)?;
    s.next_variables(a.words)
}

/// `if boolean then "cmd" ... [elif boolean "cmd" ...]... [else "cmd" ...]`
pub fn if_command(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(3, usize::MAX)?;
    if a.words[1].text != "then" {
        return Err(a.words[1].error(format!("expected 'then', found '{}'", a.words[1].text)));
    }
    // Split into (condition, commands) branches; `else` has no condition.
    let mut branches: Vec<(Option<&Word>, Vec<&Word>)> = vec![(Some(&a.words[0]), Vec::new())];
    let mut i = 2;
    while i < a.len() {
        let w = &a.words[i];
        match w.text.as_str() {
            "elif" if !w.quoted => {
                let condition = a.word(i + 1, "condition after 'elif'")?;
                branches.push((Some(condition), Vec::new()));
                i += 2;
                continue;
            }
            "else" if !w.quoted => {
                if branches.iter().any(|b| b.0.is_none()) {
                    return Err(w.error("'else' may appear only once"));
                }
                branches.push((None, Vec::new()));
            }
            _ => branches.last_mut().unwrap().1.push(w),
        }
        i += 1;
    }
    if let Some((_, after_else)) = branches.iter().skip_while(|b| b.0.is_some()).nth(1) {
        return Err(after_else
            .first()
            .map(|w| w.error("'elif' after 'else'"))
            .unwrap_or_else(|| Diagnostic::error("'elif' after 'else'")));
    }
    if s.mode == Mode::Check {
        // Validate every branch's condition; run the branch that would run.
        for (condition, _) in &branches {
            if let Some(c) = condition {
                boolean(s, c)?;
            }
        }
    }
    for (condition, commands) in branches {
        let taken = match condition {
            Some(c) => boolean(s, c)?,
            None => true,
        };
        if taken {
            for command in commands {
                if command.text.split_whitespace().next() == Some("include") {
                    return Err(command.error("an 'if' command may not run 'include'"));
                }
                s.execute_quoted(command)?;
                if s.has_quit() {
                    break;
                }
            }
            break;
        }
    }
    Ok(())
}

/// Evaluates the Boolean of an `if`: `$` references substituted, then numbers, comparison and
/// logical operators (if.html: no variable references other than `$`).
fn boolean(s: &mut Session, word: &Word) -> DeckResult<bool> {
    let text = s.substitute_word(word)?;
    let value = expr::evaluate(&text, &mut NumbersOnly).map_err(|e| {
        word.error(format!(
            "invalid Boolean expression '{text}': {}",
            e.message
        ))
    })?;
    Ok(value != 0.0)
}

/// An expression context that refuses every reference: `if` Booleans hold numbers only.
struct NumbersOnly;

impl expr::Context for NumbersOnly {
    fn variable(&mut self, name: &str, _: Option<usize>) -> Result<f64, String> {
        Err(format!(
            "use ${{{name}}}, not v_{name}, in an 'if' condition"
        ))
    }
    fn thermo_keyword(&mut self, name: &str) -> Option<Result<f64, String>> {
        Some(Err(format!(
            "'{name}': an 'if' condition holds numbers only"
        )))
    }
    fn compute(&mut self, id: &str, _: Option<usize>, _: Option<usize>) -> Result<f64, String> {
        Err(format!("c_{id}: use a variable and $ in an 'if' condition"))
    }
    fn fix(&mut self, id: &str, _: Option<usize>, _: Option<usize>) -> Result<f64, String> {
        Err(format!("f_{id}: use a variable and $ in an 'if' condition"))
    }
    fn atom_value(&mut self, name: &str, _: i64) -> Result<f64, String> {
        Err(format!("'{name}': an 'if' condition holds numbers only"))
    }
    fn atom_vector(&mut self, name: &str, _: usize) -> Result<f64, String> {
        Err(format!("'{name}': an 'if' condition holds numbers only"))
    }
    fn group_function(&mut self, name: &str, _: &[&str]) -> Result<f64, String> {
        Err(format!("{name}(): an 'if' condition holds numbers only"))
    }
    fn timestep_info(&mut self) -> expr::TimestepInfo {
        expr::TimestepInfo::default()
    }
}

/// `print "text" [file F] [append F] [screen yes|no] [newline yes|no]`
pub fn print(s: &mut Session, a: Args) -> DeckResult<()> {
    let text_word = a.word(0, "text to print")?;
    let mut file: Option<(&Word, bool)> = None;
    let (mut screen, mut newline) = (true, true);
    let mut i = 1;
    while i < a.len() {
        match a.choice(i, "print keyword", &["file", "append", "screen", "newline"])? {
            "file" => file = Some((a.word(i + 1, "file name")?, false)),
            "append" => file = Some((a.word(i + 1, "file name")?, true)),
            "screen" => screen = a.yes_no(i + 1, "screen")?,
            _ => newline = a.yes_no(i + 1, "newline")?,
        }
        i += 2;
    }
    let text = s.substitute_word(text_word)?;
    let end = if newline { "\n" } else { "" };
    if screen {
        s.console.text(&format!("{text}{end}"));
    }
    if let (Some((name, append)), Mode::Run) = (file, s.mode) {
        let path = std::path::Path::new(&name.text);
        let written = std::fs::OpenOptions::new()
            .create(true)
            .write(true)
            .append(append)
            .truncate(!append)
            .open(path)
            .and_then(|mut f| write!(f, "{text}{end}"));
        written.map_err(|e| name.error(format!("cannot write '{}': {e}", name.text)))?;
    }
    Ok(())
}

/// `echo none|screen|log|both`
pub fn echo(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 1)?;
    let style = a.choice(0, "echo style", &["none", "screen", "log", "both"])?;
    s.console.echo = Echo::parse(style).expect("choice is a valid echo style");
    Ok(())
}

/// `log FILE|none [append]`
pub fn log(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 2)?;
    let append = match a.words.get(1) {
        Some(_) => a.choice(1, "log keyword", &["append"]).map(|_| true)?,
        None => false,
    };
    let file = &a.words[0];
    if file.text == "none" {
        s.console.close_log();
        return Ok(());
    }
    if s.mode == Mode::Check {
        return Ok(());
    }
    s.console
        .open_log(std::path::Path::new(&file.text), append)
        .map_err(|e| file.error(format!("cannot open log file '{}': {e}", file.text)))
}

/// `clear`: deletes the simulation; variables survive (clear.html).
pub fn clear(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(0, 0)?;
    s.sim = Simulation::default();
    s.thermo = crate::output::thermo::Thermo::default();
    s.dumps = crate::output::dump::Dumps::default();
    s.restart = Default::default();
    s.restored = None;
    Ok(())
}

/// `quit`: stops reading the deck (in `--check` too: what follows never runs); exit status 0.
pub fn quit(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(0, 0)?;
    s.quit();
    Ok(())
}
