//! The command line: LIGGGHTS's flags (`-in`, `-var`, `-log`, `-echo`, `-screen`, `-nocite`,
//! `-help`) and wetdem's own (`--check`, `--version`). See docs/command-line.md.

use crate::commands;
use crate::output::console::{Console, Echo};
use crate::session::{Mode, Outcome, Session};
use clap::{Arg, ArgAction, Command};
use std::ffi::OsString;
use std::io::{Read, Write};
use std::path::Path;

/// Exit status for a deck that ran (or checked) cleanly.
pub const EXIT_OK: i32 = 0;
/// Exit status for a deck error.
pub const EXIT_DECK_ERROR: i32 = 1;
/// Exit status for a command-line error.
pub const EXIT_USAGE: i32 = 2;

/// LIGGGHTS's single-dash flags and the long option each stands for.
const SINGLE_DASH: &[(&str, &str)] = &[
    ("-in", "--in"),
    ("-i", "--in"),
    ("-var", "--var"),
    ("-v", "--var"),
    ("-log", "--log"),
    ("-l", "--log"),
    ("-echo", "--echo"),
    ("-e", "--echo"),
    ("-screen", "--screen"),
    ("-sc", "--screen"),
    ("-nocite", "--nocite"),
    ("-nc", "--nocite"),
    ("-help", "--help"),
    ("-h", "--help"),
];

fn command() -> Command {
    Command::new("wetdem")
        .about("Discrete element simulator for wet granular matter; runs LIGGGHTS-style decks")
        .override_usage("wetdem [-in FILE] [-var NAME VALUE...] [-log FILE|none] [-echo none|screen|log|both] [-screen none|FILE] [-nocite] [--check] [--version] [-help]")
        .disable_help_flag(true)
        .disable_version_flag(true)
        .arg(Arg::new("in").long("in").value_name("FILE").help("read the deck from FILE (default: standard input)"))
        .arg(
            Arg::new("var")
                .long("var")
                .num_args(2..)
                .allow_negative_numbers(true)
                .value_names(["NAME", "VALUE"])
                .action(ArgAction::Append)
                .help("define an index-style variable (several values allowed)"),
        )
        .arg(Arg::new("log").long("log").value_name("FILE|none").help("log file (default log.wetdem)"))
        .arg(
            Arg::new("echo")
                .long("echo")
                .value_parser(["none", "screen", "log", "both"])
                .help("echo deck lines (default log)"),
        )
        .arg(Arg::new("screen").long("screen").value_name("none|FILE").help("screen output (default standard output)"))
        .arg(Arg::new("nocite").long("nocite").action(ArgAction::SetTrue).help("accepted; wetdem writes no citation file"))
        .arg(Arg::new("check").long("check").action(ArgAction::SetTrue).help("validate the whole deck without running it; report every error"))
        .arg(Arg::new("version").long("version").action(ArgAction::SetTrue).help("print the version"))
        .arg(Arg::new("help").long("help").action(ArgAction::SetTrue).help("print this help and every command and style"))
}

/// Rewrites LIGGGHTS's single-dash long flags (`-in`, `-var`, ...) as the long options clap
/// parses; anything else is left as it is.
pub fn normalise(args: Vec<OsString>) -> Vec<OsString> {
    args.into_iter()
        .enumerate()
        .map(|(i, arg)| {
            let text = arg.to_string_lossy();
            match SINGLE_DASH.iter().find(|(short, _)| *short == text) {
                Some((_, long)) if i > 0 => OsString::from(*long),
                _ => arg,
            }
        })
        .collect()
}

/// Runs wetdem with these arguments (including the program name); returns the exit status.
pub fn main(args: Vec<OsString>) -> i32 {
    on_pool_worker(|| main_in_pool(args))
}

/// The stack of the thread that runs the deck: that of a program's main thread on Linux
/// (8 MiB), which the deck parser's recursion may use.
const MAIN_STACK: usize = 8 << 20;

/// Runs `f` on a worker of a new rayon pool of the default size (`RAYON_NUM_THREADS`, else
/// one thread per core), or on this thread if no pool can be made. The run loop's parallel
/// passes then start from a worker, which takes a share of the work and waits for the
/// others without sleeping, instead of handing the pass to the pool and blocking until it
/// is woken up: on two cores a tenth of the context switches, and dense 10k on two
/// threads 16 % faster (docs/performance.md, round of 2026-12-23, third).
fn on_pool_worker<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    match rayon::ThreadPoolBuilder::new()
        .stack_size(MAIN_STACK)
        .build()
    {
        Ok(pool) => pool.install(f),
        Err(_) => f(),
    }
}

/// [`main`] on the thread that runs the deck.
fn main_in_pool(args: Vec<OsString>) -> i32 {
    let matches = match command().try_get_matches_from(normalise(args)) {
        Ok(m) => m,
        Err(e) => {
            let _ = e.print();
            return EXIT_USAGE;
        }
    };
    if matches.get_flag("version") {
        println!("wetdem {}", env!("CARGO_PKG_VERSION"));
        return EXIT_OK;
    }
    if matches.get_flag("help") {
        print!("{}", help_text());
        return EXIT_OK;
    }
    let mode = if matches.get_flag("check") {
        Mode::Check
    } else {
        Mode::Run
    };
    let screen: Option<Box<dyn Write>> =
        match matches.get_one::<String>("screen").map(String::as_str) {
            None => Some(Box::new(std::io::stdout())),
            Some("none") => None,
            Some(path) => match std::fs::File::create(path) {
                Ok(f) => Some(Box::new(f)),
                Err(e) => {
                    eprintln!("error: cannot open screen file '{path}': {e}");
                    return EXIT_USAGE;
                }
            },
        };
    let mut console = Console::new(screen);
    if let Some(style) = matches.get_one::<String>("echo") {
        console.echo = Echo::parse(style).expect("clap accepts only valid echo styles");
    }
    let log = matches.get_one::<String>("log").map(String::as_str);
    let log = match (log, mode) {
        (Some("none"), _) | (None, Mode::Check) => None,
        (Some(path), _) => Some(path),
        (None, Mode::Run) => Some("log.wetdem"),
    };
    if let Some(path) = log {
        if let Err(e) = console.open_log(Path::new(path), false) {
            eprintln!("error: cannot open log file '{path}': {e}");
            return EXIT_USAGE;
        }
    }
    if mode == Mode::Run {
        if let Err(e) = crate::stop::install() {
            eprintln!("warning: SIGINT and SIGTERM will end the run at once: {e}");
        }
    }
    let mut session = Session::new(mode, console);
    if let Some(mut vars) = matches.get_occurrences::<String>("var") {
        for occurrence in vars.by_ref() {
            let words: Vec<String> = occurrence.cloned().collect();
            session.define_command_line_variable(&words[0], &words[1..]);
        }
    }
    session
        .console
        .line(concat!("wetdem (Version ", env!("CARGO_PKG_VERSION"), ")"));
    let outcome = match matches.get_one::<String>("in") {
        Some(path) => session.run_file(Path::new(path)),
        None => {
            let mut text = String::new();
            match std::io::stdin().read_to_string(&mut text) {
                Ok(_) => session.run_text("<stdin>", text),
                Err(e) => {
                    eprintln!("error: cannot read the deck from standard input: {e}");
                    return EXIT_USAGE;
                }
            }
        }
    };
    if mode == Mode::Check {
        let plural = |n: usize| if n == 1 { "" } else { "s" };
        let mut verdict = format!(
            "check: {} error{}, {} warning{}",
            session.error_count,
            plural(session.error_count),
            session.warning_count,
            plural(session.warning_count)
        );
        if session.consequential_count > 0 {
            verdict.push_str(&format!(
                " ({} further error{} caused by these not shown)",
                session.consequential_count,
                plural(session.consequential_count)
            ));
        }
        eprintln!("{verdict}");
    }
    if let Some(signal) = crate::stop::requested() {
        return signal.exit_status();
    }
    match outcome {
        Outcome::Finished => EXIT_OK,
        Outcome::Failed => EXIT_DECK_ERROR,
    }
}

/// The `-help` text: usage, options, and every registered command and style by kind.
pub fn help_text() -> String {
    let mut out = command().render_help().to_string();
    out.push_str("\nRegistered names, by kind:\n");
    use crate::contact::spec;
    let kinds = [
        ("Commands", commands::registry().names().collect::<Vec<_>>()),
        ("Fix styles", crate::fixes::registry().names().collect()),
        (
            "Compute styles",
            crate::computes::registry().names().collect(),
        ),
        (
            "Region styles",
            crate::regions::registry().names().collect(),
        ),
        (
            "Normal models (pair gran, wall/gran)",
            spec::normal_registry().names().collect(),
        ),
        (
            "Tangential models",
            spec::tangential_registry().names().collect(),
        ),
        (
            "Cohesion models",
            spec::cohesion_registry().names().collect(),
        ),
        (
            "Rolling-friction models",
            spec::rolling_registry().names().collect(),
        ),
        ("Surface models", spec::surface_registry().names().collect()),
    ];
    for (kind, names) in kinds {
        out.push_str(&format!("\n{kind}:\n"));
        for row in names.chunks(6) {
            let cells: Vec<String> = row.iter().map(|n| format!("{n:<16}")).collect();
            out.push_str(&format!("  {}\n", cells.join(" ").trim_end()));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::on_pool_worker;

    /// The deck runs on a worker of a pool as large as the one it would otherwise hand its
    /// passes to, so the passes split the work the same way (and give the same bits).
    #[test]
    fn the_deck_runs_on_a_worker_of_a_pool_of_the_default_size() {
        let outside = rayon::current_num_threads();
        let (worker, threads) =
            on_pool_worker(|| (rayon::current_thread_index(), rayon::current_num_threads()));
        assert!(worker.is_some(), "the deck ran outside the pool");
        assert_eq!(threads, outside);
    }
}
