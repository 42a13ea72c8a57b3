//! What a variable refers to, checked before it is evaluated: a run's set-up checks the
//! variables its thermo columns name, and `--check`, which never evaluates a formula, also
//! those of the dumps and fixes ([`check_variable`]).

use super::evaluate::describe;
use super::expr::{self, ExprError, Reference};
use super::suggest::did_you_mean;
use super::variables::{Variable, Variables};
use crate::engine::Simulation;

/// Checks that variable `name` is defined and that everything its formula refers to exists
/// now: the computes, fixes, groups and regions, and the variables it names, each checked
/// in turn (a variable is checked once, so a cycle ends). The message is the one evaluating
/// it would give, with the formula and the place in it ("in variable 'a': compute ID
/// 'missng' does not exist (in 'c_missng+1' at 'c_missng+1')"). What only evaluating finds
/// (an index out of range, a division by zero) is left to the evaluation.
pub fn check_variable(vars: &Variables, sim: &Simulation, name: &str) -> Result<(), String> {
    let mut pending = vec![name.to_string()];
    let mut seen: Vec<String> = Vec::new();
    while let Some(name) = pending.pop() {
        if seen.contains(&name) {
            continue;
        }
        let (formula, atom) = match vars.get(&name) {
            Some(Variable::Equal(f)) => (f.as_str(), false),
            Some(Variable::Atom(f)) => (f.as_str(), true),
            Some(Variable::Format { variable, .. }) => {
                pending.push(variable.clone());
                ("", false)
            }
            Some(_) => ("", false),
            None => return Err(undefined(vars, &name, "")),
        };
        if !formula.is_empty() {
            let in_formula =
                |e: ExprError| format!("in variable '{name}': {}", describe(formula, &e));
            for r in expr::parse(formula).map_err(in_formula)?.references() {
                if let Some((offset, message)) = missing(&r, (&name, atom), vars, sim) {
                    return Err(in_formula(ExprError::new(offset, message)));
                }
                if let Reference::Variable { name, .. } | Reference::FileVariable { name, .. } = r {
                    pending.push(name);
                }
            }
        }
        seen.push(name);
    }
    Ok(())
}

/// Where in the formula of variable `of` reference `r` is written and what of it does not
/// exist, if anything. In an atom-style formula (`atom`) `f_ID` is a per-particle property,
/// such as `f_Temp` of a heat fix, elsewhere a fix's global value.
fn missing(
    r: &Reference,
    (of, atom): (&str, bool),
    vars: &Variables,
    sim: &Simulation,
) -> Option<(usize, String)> {
    let absent = |what: &str, id: &str, known: Vec<&str>| {
        format!("{what} '{id}' does not exist{}", did_you_mean(id, known))
    };
    match r {
        Reference::Compute(c) => Some((c.offset, sim.find_compute(&c.id).err()?)),
        Reference::Fix(f) if atom => Some((f.offset, sim.per_atom_property(&f.id, f.index).err()?)),
        Reference::Fix(f) => Some((f.offset, sim.find_fix(&f.id).err()?)),
        Reference::Group { name, offset } => (sim.groups.bit(name).is_none())
            .then(|| (*offset, absent("group", name, sim.groups.names().collect()))),
        Reference::Region { name, offset } => (!sim.regions.contains_key(name)).then(|| {
            let known = sim.regions.keys().map(String::as_str).collect();
            (*offset, absent("region", name, known))
        }),
        Reference::Variable { name, offset, .. } | Reference::FileVariable { name, offset } => {
            (vars.get(name).is_none()).then(|| (*offset, undefined(vars, name, of)))
        }
        Reference::ThermoKeyword { .. } => None,
    }
}

/// The error for an undefined variable, with the closest defined name other than `of`, the
/// variable whose formula names it.
fn undefined(vars: &Variables, name: &str, of: &str) -> String {
    let others = vars.names().filter(|&n| n != of);
    format!(
        "variable '{name}' is not defined{}",
        did_you_mean(name, others)
    )
}
