//! Top-level commands: one function per command, registered by name in [`registry`].

pub mod accepted;
pub mod atom_modify;
pub mod atoms;
pub mod data_file;
pub mod delete_atoms;
pub mod displace_atoms;
pub mod dump;
pub mod global_scalar;
pub mod group;
pub mod liquid_species;
pub mod modify;
pub mod neighbor;
pub mod output;
pub mod pair;
pub mod restart;
pub mod run;
pub mod script;
pub mod settings;
pub mod setup;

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
        .add("atom_modify", "atom_modify [map array|hash] [sort NFREQ BINSIZE] [first all]", atom_modify::atom_modify)
        .add("newton", "newton on|off [on|off]", accepted::newton)
        .add("communicate", "communicate single|multi [vel yes|no] [cutoff X]", accepted::communicate)
        .add("processors", "processors Px|* Py|* Pz|*", accepted::processors)
        .add("atom_style", "atom_style granular|sphere", setup::atom_style)
        .add("boundary", "boundary X Y Z  (each p, f, s, m or two of them)", setup::boundary)
        .add("region", "region ID STYLE ARGS... [side in|out] [units box|lattice]", setup::region)
        .add("lattice", "lattice STYLE SCALE [origin X Y Z] [orient D I J K] [spacing X Y Z] [a1|a2|a3 X Y Z] [basis X Y Z]", setup::lattice)
        .add("create_box", "create_box N REGION-ID", setup::create_box)
        .add("read_data", "read_data FILE", data_file::read_data)
        .add("write_data", "write_data FILE [pair ii|ij]", data_file::write_data)
        .add("create_atoms", "create_atoms TYPE single X Y Z | box | region REGION-ID | random N SEED REGION-ID|NULL [units box|lattice]", atoms::create_atoms)
        .add("set", "set atom|type|group|region ID KEYWORD VALUE ...", atoms::set)
        .add("velocity", "velocity GROUP set VX VY VZ | zero linear|angular | ramp VDIM VLO VHI DIM CLO CHI [units box|lattice] [sum yes|no]", atoms::velocity)
        .add("delete_atoms", "delete_atoms group G | region R | overlap CUTOFF G1 G2 [compress yes|no] [mol yes|no]", delete_atoms::delete_atoms)
        .add("displace_atoms", "displace_atoms GROUP move DX DY DZ | ramp DDIM DLO DHI DIM CLO CHI | random DX DY DZ SEED [units box|lattice]", displace_atoms::displace_atoms)
        .add("group", "group ID region R | type T... | id I... | subtract G1 G2... | union G... | intersect G... | delete | clear", group::group)
        .add("fix", "fix ID GROUP STYLE ARGS...", modify::fix)
        .add("unfix", "unfix ID", modify::unfix)
        .add("global_scalar", global_scalar::USAGE, global_scalar::global_scalar)
        .add("liquid_species", liquid_species::USAGE, liquid_species::liquid_species)
        .add("compute", "compute ID GROUP STYLE ARGS...", modify::compute)
        .add("uncompute", "uncompute ID", modify::uncompute)
        .add("neighbor", "neighbor SKIN bin", neighbor::neighbor)
        .add("neigh_modify", "neigh_modify [delay N] [every M] [check yes|no] [once yes|no] [exclude type M N | group G1 G2 | none]", neighbor::neigh_modify)
        .add("pair_style", "pair_style gran model M [tangential T] [cohesion C] [rolling_friction R] [keywords] | none", pair::pair_style)
        .add("pair_coeff", "pair_coeff * *", pair::pair_coeff)
        .add("thermo", "thermo N", output::thermo)
        .add("thermo_style", "thermo_style one | custom KEYWORD...", output::thermo_style)
        .add("thermo_modify", "thermo_modify [lost error|warn|ignore] [norm yes|no] [format int|float|N FORMAT] [flush yes|no]", output::thermo_modify)
        .add("dump", "dump ID GROUP STYLE N FILE ARGS...  (STYLE: custom custom/vtk local)", dump::dump)
        .add("dump_modify", "dump_modify ID KEYWORD VALUE...  (KEYWORD: every first sort pad append format binary label flush buffer)", dump::dump_modify)
        .add("undump", "undump ID", dump::undump)
        .add("run", "run N [upto] [pre yes|no] [post yes|no]", run::run)
        .add("write_restart", "write_restart FILE", restart::write_restart)
        .add("restart", "restart 0 | N FILE | N FILE1 FILE2", restart::restart)
        .add("read_restart", "read_restart FILE", restart::read_restart);
    r
}
