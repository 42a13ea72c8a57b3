//! Top-level commands: one function per command, registered by name in [`registry`].

pub mod accepted;
pub mod script;
pub mod settings;

use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::registry::{liggghts_names, Registry};
use crate::session::Session;

/// What a top-level command does with its words.
pub type CommandFn = fn(&mut Session, Args) -> DeckResult<()>;

/// The table of top-level commands (name, expected form, function).
pub fn registry() -> Registry<CommandFn> {
    let mut r: Registry<CommandFn> = Registry::new("command", "", liggghts_names::COMMANDS);
    r.add("variable", "variable NAME STYLE ARGS...  (STYLE: index loop string getenv file equal atom format delete)", script::variable)
        .add("include", "include FILE", script::include)
        .add("label", "label ID", script::label)
        .add("jump", "jump FILE|SELF [LABEL]", script::jump)
        .add("next", "next VARIABLE...", script::next)
        .add("if", "if BOOLEAN then \"CMD\"... [elif BOOLEAN \"CMD\"...]... [else \"CMD\"...]", script::if_command)
        .add("print", "print \"TEXT\" [file F] [append F] [screen yes|no] [newline yes|no]", script::print)
        .add("echo", "echo none|screen|log|both", script::echo)
        .add("log", "log FILE|none [append]", script::log)
        .add("clear", "clear", script::clear)
        .add("quit", "quit", script::quit)
        .add("units", "units si|cgs", settings::units)
        .add("dimension", "dimension 3", settings::dimension)
        .add("timestep", "timestep DT", settings::timestep)
        .add("reset_timestep", "reset_timestep N", settings::reset_timestep)
        .add("atom_modify", "atom_modify map array|hash [sort N BINSIZE]", accepted::atom_modify)
        .add("newton", "newton on|off [on|off]", accepted::newton)
        .add("communicate", "communicate single|multi [vel yes|no] [cutoff X]", accepted::communicate)
        .add("processors", "processors Px|* Py|* Pz|*", accepted::processors);
    r
}
