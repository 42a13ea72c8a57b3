//! The interpreter: reads decks line by line as LIGGGHTS does (continuation, comments,
//! substitution, words), keeps the include stack and the label/jump/next state, and hands each
//! command's words to its entry in the command registry.

use crate::commands::{self, CommandFn};
use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic, Severity};
use crate::deck::evaluate::{format_immediate, format_substituted, Evaluator};
use crate::deck::source::{FileId, Loc, SourceMap};
use crate::deck::substitute::{substitute, Resolver};
use crate::deck::suggest::did_you_mean;
use crate::deck::text::{logical_lines, LocatedText, LogicalLine};
use crate::deck::variables::{Variable, Variables};
use crate::deck::words::{split_words, strip_comment, Word};
use crate::engine::{Report, Simulation};
use crate::output::console::Console;
use crate::output::dump::Dumps;
use crate::output::thermo::Thermo;
use crate::registry::Registry;
use std::path::{Path, PathBuf};

/// Whether commands act or are only validated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Run the deck.
    Run,
    /// `--check`: resolve and type every command, follow includes, loops and branches, but
    /// run no steps; collect every error instead of stopping at the first.
    Check,
}

/// Default for [`Session::check_command_limit`].
pub const CHECK_COMMAND_LIMIT: u64 = 1_000_000;

/// How a session ended.
#[derive(Debug, PartialEq, Eq)]
pub enum Outcome {
    /// The deck ran (or checked) to its end or to `quit`.
    Finished,
    /// One or more deck errors (already reported).
    Failed,
}

/// One text being read: a file, standard input, or an include.
struct Frame {
    file: FileId,
    lines: Vec<LogicalLine>,
    next: usize,
}

/// What failed commands would have defined, so that `--check` can leave out the errors that
/// follow from them (a missing group after a failed `group` line, ...).
#[derive(Default)]
struct Unresolved {
    /// IDs of fixes, computes, groups, regions, dumps and variables whose definition failed.
    ids: Vec<String>,
    /// The box (atom_style, create_box, read_data or read_restart failed).
    domain: bool,
    /// The pair style.
    pair: bool,
    /// Some fix failed: per-particle properties it would have created are missing (as are
    /// those of a failed pair style's model, e.g. liquid content).
    fix: bool,
    /// `soft_particles` / `hard_particles` failed: the material limits it lifts still apply.
    material_limits: bool,
    /// Errors already shown (place and message): a loop repeats them.
    shown: std::collections::HashSet<(Option<Loc>, String)>,
}

impl Unresolved {
    /// Records what the failed command `words` would have defined.
    fn record(&mut self, words: &[Word]) {
        let id = words.get(1).map(|w| w.text.clone());
        match words[0].text.as_str() {
            "fix" | "compute" | "group" | "region" | "dump" | "variable" => {
                self.fix |= words[0].text == "fix";
                self.ids.extend(id);
            }
            "atom_style" | "create_box" | "read_data" | "read_restart" => self.domain = true,
            "pair_style" => self.pair = true,
            "soft_particles" | "hard_particles" => self.material_limits = true,
            _ => {}
        }
    }

    /// Whether an error follows from an earlier failure, or repeats one already shown.
    fn explains(&mut self, d: &Diagnostic) -> bool {
        let m = &d.message;
        if !self.shown.insert((d.loc, m.clone())) {
            return true;
        }
        self.ids.iter().any(|id| m.contains(&format!("'{id}'")))
            || (self.domain && (m.contains("needs the box") || m.contains("needs an atom style")))
            || (self.pair && m.contains("needs a pair style"))
            || ((self.fix || self.pair) && m.contains("no per-particle property"))
            || (self.material_limits
                && (m.contains("'soft_particles yes'") || m.contains("'hard_particles yes'")))
    }
}

/// A label that `jump` is scanning for, and the jump that asked for it.
struct LabelSearch {
    label: String,
    from: Loc,
    width: usize,
}

/// The interpreter's state together with the engine it drives.
pub struct Session {
    /// Every text read so far, for diagnostics.
    pub sources: SourceMap,
    /// The deck's variables.
    pub vars: Variables,
    /// Screen and log.
    pub console: Console,
    /// The simulation the commands build and run.
    pub sim: Simulation,
    /// Thermo output settings.
    pub thermo: Thermo,
    /// The dumps.
    pub dumps: Dumps,
    /// `restart N FILE...`: snapshots written during runs.
    pub restart: crate::output::restart::Schedule,
    /// After `read_restart`: what waits for the deck's definitions (fix states, the pair
    /// list), until the first run with steps.
    pub restored: Option<crate::output::restart::Restored>,
    /// Run or check.
    pub mode: Mode,
    /// Number of errors reported.
    pub error_count: usize,
    /// Number of warnings reported.
    pub warning_count: usize,
    /// Commands a `--check` pass may execute before it calls a loop unbounded.
    pub check_command_limit: u64,
    /// Errors `--check` did not show because an earlier reported error caused them (or
    /// because a loop repeated them).
    pub consequential_count: usize,
    unresolved: Unresolved,
    commands: Registry<CommandFn>,
    stack: Vec<Frame>,
    skip_next_jump: bool,
    label_search: Option<LabelSearch>,
    quit: bool,
    executed: u64,
}

impl Session {
    /// A session in `mode` writing to `console`.
    pub fn new(mode: Mode, console: Console) -> Self {
        Session {
            sources: SourceMap::default(),
            vars: Variables::default(),
            console,
            sim: Simulation::default(),
            thermo: Thermo::default(),
            dumps: Dumps::default(),
            restart: Default::default(),
            restored: None,
            mode,
            error_count: 0,
            warning_count: 0,
            check_command_limit: CHECK_COMMAND_LIMIT,
            consequential_count: 0,
            unresolved: Unresolved::default(),
            commands: commands::registry(),
            stack: Vec::new(),
            skip_next_jump: false,
            label_search: None,
            quit: false,
            executed: 0,
        }
    }

    /// The command registry.
    pub fn commands(&self) -> &Registry<CommandFn> {
        &self.commands
    }

    /// Defines an index-style variable from the command line (`-var NAME VALUE...`).
    pub fn define_command_line_variable(&mut self, name: &str, values: &[String]) {
        let var = Variable::Index {
            values: values.to_vec(),
            current: 0,
        };
        // A fresh table cannot refuse a new index variable; a repeated -var keeps the first.
        let _ = self.vars.define(name, var);
    }

    /// Reads a deck file and runs (or checks) it.
    pub fn run_file(&mut self, path: &Path) -> Outcome {
        match std::fs::read_to_string(path) {
            Ok(text) => {
                let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
                let id = self.sources.add(path.display().to_string(), &dir, text);
                self.run_source(id)
            }
            Err(e) => {
                self.report(Diagnostic::error(format!(
                    "cannot read input file '{}': {e}",
                    path.display()
                )));
                Outcome::Failed
            }
        }
    }

    /// Runs a deck given as text (standard input, tests).
    pub fn run_text(&mut self, name: &str, text: String) -> Outcome {
        let id = self.sources.add(name, Path::new(""), text);
        self.run_source(id)
    }

    fn run_source(&mut self, id: FileId) -> Outcome {
        self.push_file(id);
        while let Some(line) = self.next_line() {
            if let Err(d) = self.process_line(&line) {
                self.report(d);
                if self.mode == Mode::Run {
                    break;
                }
            }
            if self.quit {
                break;
            }
        }
        if self.error_count > 0 {
            Outcome::Failed
        } else {
            Outcome::Finished
        }
    }

    /// Reports a diagnostic on standard error and in the log and counts it. In `--check`,
    /// an error caused by an earlier failed definition is counted but not shown.
    pub fn report(&mut self, d: Diagnostic) {
        if self.mode == Mode::Check && d.severity == Severity::Error && self.unresolved.explains(&d)
        {
            self.consequential_count += 1;
            return;
        }
        match d.severity {
            Severity::Error => self.error_count += 1,
            Severity::Warning => self.warning_count += 1,
        }
        let rendered = d.render(&self.sources);
        self.console.diagnostic(&rendered);
    }

    /// Reports a warning.
    pub fn warn(&mut self, d: Diagnostic) {
        let mut d = d;
        d.severity = Severity::Warning;
        self.report(d);
    }

    fn push_file(&mut self, file: FileId) {
        let lines = logical_lines(file, self.sources.get(file));
        self.stack.push(Frame {
            file,
            lines,
            next: 0,
        });
    }

    /// The next logical line, popping finished includes; reports a label that was never found.
    fn next_line(&mut self) -> Option<LogicalLine> {
        loop {
            let frame = self.stack.last_mut()?;
            if let Some(line) = frame.lines.get(frame.next) {
                frame.next += 1;
                return Some(line.clone());
            }
            let file = frame.file;
            self.stack.pop();
            if let Some(search) = self.label_search.take() {
                let name = self.sources.get(file).name.clone();
                self.report(
                    Diagnostic::error(format!("label '{}' not found in {name}", search.label))
                        .at(search.from, search.width),
                );
                if self.mode == Mode::Run {
                    self.stack.clear();
                    return None;
                }
            }
        }
    }

    fn process_line(&mut self, line: &LogicalLine) -> DeckResult<()> {
        if let Some(search) = &self.label_search {
            let mut text = line.text.clone();
            strip_comment(&mut text);
            if let Ok(words) = split_words(&text) {
                if words.len() >= 2 && words[0].text == "label" && words[1].text == search.label {
                    self.label_search = None;
                }
            }
            return Ok(());
        }
        self.console.echo_line(&line.text.as_string());
        self.execute_text(line.text.clone())
    }

    /// Runs one command line: comment removal, substitution (each step echoed), words, dispatch.
    fn execute_text(&mut self, mut text: LocatedText) -> DeckResult<()> {
        strip_comment(&mut text);
        let substituted = self.substitute_echoing(&text)?;
        let words = split_words(&substituted)?;
        if words.is_empty() {
            return Ok(());
        }
        self.executed += 1;
        if let Some(signal) = crate::stop::requested() {
            return Err(crate::stop::before_command(signal).at(words[0].loc, words[0].width));
        }
        if self.mode == Mode::Check && self.executed > self.check_command_limit {
            self.stack.clear();
            return Err(Diagnostic::error(format!(
                "the deck did not finish within {} commands: a label/jump loop does not end",
                self.check_command_limit
            ))
            .at(words[0].loc, words[0].width)
            .hint("make sure each loop variable reaches its end through 'next'"));
        }
        self.dispatch(&words)
    }

    /// Substitutes `$` references in `text`, echoing each intermediate line as LIGGGHTS does.
    fn substitute_echoing(&mut self, text: &LocatedText) -> DeckResult<LocatedText> {
        let mut steps = Vec::new();
        let result = substitute(text, self, &mut |t: &LocatedText| steps.push(t.as_string()));
        for step in steps {
            self.console.echo_line(&step);
        }
        result
    }

    /// Substitutes `$` references in the text of one argument (as `print` and `if` do).
    pub fn substitute_word(&mut self, word: &Word) -> DeckResult<String> {
        let text = located_word(word);
        substitute(&text, self, &mut |_| {}).map(|t| t.as_string())
    }

    fn dispatch(&mut self, words: &[Word]) -> DeckResult<()> {
        let name = &words[0];
        let entry = match self.commands.lookup(name) {
            Ok(entry) => entry,
            Err(d) => {
                if self.mode == Mode::Check {
                    self.unresolved.record(words);
                }
                return Err(d);
            }
        };
        let (run, usage) = (entry.make, entry.usage);
        let args = Args {
            command: name,
            words: &words[1..],
        };
        let result = run(self, args);
        for report in std::mem::take(&mut self.sim.reports) {
            match report {
                Report::Line(line) => {
                    if let Some(text) = line.screen {
                        self.console.screen_line(&text);
                    }
                    if let Some(text) = line.log {
                        self.console.log_line(&text);
                    }
                }
                Report::Warning(w) => self.warn(w),
            }
        }
        result.map_err(|d| {
            if self.mode == Mode::Check {
                self.unresolved.record(words);
            }
            d.or_at(name.loc, name.width).or_expected(usage)
        })
    }

    /// Executes one quoted command (from `if`), echoed as LIGGGHTS echoes it.
    pub fn execute_quoted(&mut self, word: &Word) -> DeckResult<()> {
        self.console.echo_line(&word.text);
        self.execute_text(located_word(word))
    }

    /// Evaluates an equal-style formula now.
    pub fn evaluate(&mut self, formula: &str) -> Result<f64, String> {
        Evaluator::new(&self.vars, &self.sim).evaluate(formula)
    }

    /// `include FILE`: reads FILE (relative to the working directory, then to the including
    /// file's folder) before the next line of the current text.
    pub fn include(&mut self, word: &Word) -> DeckResult<()> {
        let id = self.load(word)?;
        self.push_file(id);
        Ok(())
    }

    /// `jump FILE|SELF [label]`.
    pub fn jump(&mut self, file: &Word, label: Option<&Word>) -> DeckResult<()> {
        if std::mem::take(&mut self.skip_next_jump) {
            return Ok(());
        }
        if file.text == "SELF" {
            let frame = self
                .stack
                .last_mut()
                .ok_or_else(|| file.error("jump SELF outside of a deck"))?;
            frame.next = 0;
        } else {
            let id = self.load(file)?;
            self.stack.pop();
            self.push_file(id);
        }
        if let Some(label) = label {
            self.label_search = Some(LabelSearch {
                label: label.text.clone(),
                from: label.loc,
                width: label.width,
            });
        }
        Ok(())
    }

    /// `next v1 v2 ...`: advances the variables; if any ran out, the next `jump` is skipped.
    pub fn next_variables(&mut self, names: &[Word]) -> DeckResult<()> {
        let mut exhausted = false;
        for name in names {
            if self.vars.get(&name.text).is_none() {
                return Err(self.undefined_variable(name));
            }
            exhausted |= self.vars.advance(&name.text).map_err(|m| name.error(m))?;
        }
        if exhausted {
            for name in names {
                self.vars.delete(&name.text);
            }
            self.skip_next_jump = true;
        }
        Ok(())
    }

    /// Stops reading input (`quit`).
    pub fn quit(&mut self) {
        self.quit = true;
        self.stack.clear();
    }

    /// Whether the deck called `quit`.
    pub fn has_quit(&self) -> bool {
        self.quit
    }

    /// The message for an undefined variable, with the closest defined names.
    pub fn error_for_undefined(&self, name: &str) -> String {
        format!(
            "variable '{name}' is not defined{}",
            did_you_mean(name, self.vars.names())
        )
    }

    /// The bit of the group a deck word names, or a located error with the closest names.
    pub fn group_bit(&self, word: &Word) -> DeckResult<u32> {
        self.sim.groups.bit(&word.text).ok_or_else(|| {
            word.error(format!(
                "group '{}' does not exist{}",
                word.text,
                did_you_mean(&word.text, self.sim.groups.names())
            ))
        })
    }

    /// The located error for a variable name that is not defined.
    pub fn undefined_variable(&self, word: &Word) -> Diagnostic {
        word.error(self.error_for_undefined(&word.text))
    }

    /// Resolves a path named in a deck: as given (relative to the working directory, as
    /// LIGGGHTS does), else relative to the folder of the text that names it.
    pub fn resolve_path(&self, word: &Word) -> PathBuf {
        let given = PathBuf::from(&word.text);
        if given.is_absolute() || given.exists() {
            return given;
        }
        let beside = self.sources.get(word.loc.file).dir.join(&given);
        if beside.exists() {
            beside
        } else {
            given
        }
    }

    fn load(&mut self, word: &Word) -> DeckResult<FileId> {
        let path = self.resolve_path(word);
        let text = std::fs::read_to_string(&path)
            .map_err(|e| word.error(format!("cannot read file '{}': {e}", word.text)))?;
        let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        Ok(self.sources.add(word.text.clone(), &dir, text))
    }
}

impl Resolver for Session {
    fn variable_text(&mut self, name: &str) -> Result<String, String> {
        let Some(var) = self.vars.get(name) else {
            return Err(self.error_for_undefined(name));
        };
        if let Some(text) = var.current_text() {
            return Ok(text);
        }
        let var = var.clone();
        let mut evaluator = Evaluator::new(&self.vars, &self.sim);
        match var {
            Variable::Atom(_) => Err(format!(
                "atom-style variable '{name}' has one value per particle and cannot be \
                 substituted into a command"
            )),
            Variable::Format { variable, format } => evaluator.formatted(&variable, &format),
            _ => evaluator.variable_value(name).map(format_substituted),
        }
    }

    fn immediate(&mut self, formula: &str) -> Result<String, String> {
        self.evaluate(formula).map(format_immediate)
    }
}

/// The characters of a word as a located text, pointing into its source line where they
/// still stand there as written (a quoted word), else all at the word's start.
fn located_word(word: &Word) -> LocatedText {
    let chars = word.text.chars().count();
    let quote = word.width.saturating_sub(chars) / 2;
    if word.quoted && (quote == 1 || quote == 3) && word.width == chars + 2 * quote {
        let mut text = LocatedText::default();
        for (i, c) in word.text.chars().enumerate() {
            let mut loc = word.loc;
            loc.col += (quote + i) as u32;
            text.push(c, loc);
        }
        text
    } else {
        LocatedText::uniform(&word.text, word.loc)
    }
}
