//! Equal-style evaluation against the variable table and the engine: the bridge between
//! the expression language (`expr`) and the simulation state.

use super::expr::{self, Context, Provider, TimestepInfo};
use super::numfmt::{format_g, Arg, Printf};
use super::variables::{Variable, Variables};
use crate::engine::fix::VariableSource;
use crate::engine::Simulation;
use std::collections::HashMap;

/// How deep `v_a` may refer to `v_b` refers to ... before it is called circular.
const MAX_DEPTH: usize = 64;

/// Text of an equal-style variable substituted as `${name}`: C's `%.15g`, as LIGGGHTS prints it.
pub fn format_substituted(value: f64) -> String {
    format_g(value, 15)
}

/// Text of an immediate formula `$(...)`: C's `%.20g`, as LIGGGHTS 3.8 prints it.
pub fn format_immediate(value: f64) -> String {
    format_g(value, 20)
}

/// Evaluates formulas with access to the variables and the engine.
pub struct Evaluator<'a> {
    vars: &'a Variables,
    sim: &'a Simulation,
    depth: usize,
    /// Per-particle values of computes (`None`: the compute has no such values) by ID and
    /// column, computed once per evaluator: an atom-style formula asks for them once per
    /// particle.
    per_atom: HashMap<(String, Option<usize>), Option<Vec<f64>>>,
}

impl<'a> Evaluator<'a> {
    /// An evaluator over these variables and this engine state.
    pub fn new(vars: &'a Variables, sim: &'a Simulation) -> Self {
        Evaluator {
            vars,
            sim,
            depth: 0,
            per_atom: HashMap::new(),
        }
    }

    /// The value of variable `name` for every particle: an atom-style formula parsed once
    /// and evaluated per particle, any other style evaluated once and repeated.
    pub fn per_particle(&mut self, name: &str) -> Result<Vec<f64>, String> {
        let n = self.sim.particles.len();
        let Some(Variable::Atom(formula)) = self.vars.get(name) else {
            if self.vars.get(name).is_none() {
                return Err(format!("variable '{name}' is not defined"));
            }
            return Ok(vec![self.variable_value(name)?; n]);
        };
        let e = expr::parse(formula).map_err(|e| describe(formula, &e))?;
        (0..n)
            .map(|i| {
                e.eval_atom(self, i)
                    .map_err(|e| format!("in variable '{name}': {}", describe(formula, &e)))
            })
            .collect()
    }

    /// A compute's global value (`c_ID`, `c_ID[i]`), evaluating first the atom-style
    /// variables it reads (compute reduce's `v_NAME` inputs).
    pub fn compute_global(&mut self, id: &str, index: Option<usize>) -> Result<f64, String> {
        let names = match self.sim.computes.get(id) {
            Some(c) => c.variables(),
            None => Vec::new(),
        };
        if names.is_empty() {
            return self.sim.compute_value(id, index);
        }
        let values = names
            .iter()
            .map(|name| self.per_particle(name))
            .collect::<Result<Vec<_>, _>>()?;
        self.sim.compute_value_with(id, index, &values)
    }

    /// Particle i's value of compute `id`'s per-atom vector (`column` None) or array column
    /// (1-based), or `None` if the compute has no per-atom values.
    fn compute_per_atom(&mut self, id: &str, column: Option<usize>, i: usize) -> Option<f64> {
        let sim = self.sim;
        let values = self
            .per_atom
            .entry((id.to_string(), column))
            .or_insert_with(|| sim.computes.get(id).and_then(|c| c.per_atom(sim, column)));
        values.as_ref().map(|v| v[i])
    }

    /// Parses and evaluates an equal-style formula.
    pub fn evaluate(&mut self, formula: &str) -> Result<f64, String> {
        expr::evaluate(formula, self).map_err(|e| describe(formula, &e))
    }

    /// The numeric value of a variable (`v_name`): an equal-style formula evaluated, or the
    /// current string of a list or string variable evaluated as a formula.
    pub fn variable_value(&mut self, name: &str) -> Result<f64, String> {
        let var = self
            .vars
            .get(name)
            .ok_or_else(|| format!("variable '{name}' is not defined"))?;
        if self.depth >= MAX_DEPTH {
            return Err(format!(
                "variable '{name}' refers to itself through a chain of {MAX_DEPTH} variables"
            ));
        }
        self.depth += 1;
        let value = match var {
            Variable::Equal(formula) => self.evaluate(formula),
            Variable::Atom(_) => Err(format!(
                "atom-style variable '{name}' has one value per particle; use it where a \
                 per-particle value is expected"
            )),
            Variable::Format { variable, .. } => self.variable_value(variable),
            other => {
                let text = other.current_text().unwrap_or_default();
                self.evaluate(&text)
            }
        };
        self.depth -= 1;
        value.map_err(|m| {
            if m.starts_with("variable '") {
                m
            } else {
                format!("in variable '{name}': {m}")
            }
        })
    }

    /// Particle i's value of variable `name`: an atom-style formula evaluated for particle i,
    /// or the value of any other style.
    pub fn atom_value_of(&mut self, name: &str, i: usize) -> Result<f64, String> {
        let formula = match self.vars.get(name) {
            Some(Variable::Atom(formula)) => formula,
            Some(_) => return self.variable_value(name),
            None => return Err(format!("variable '{name}' is not defined")),
        };
        if self.depth >= MAX_DEPTH {
            return Err(format!(
                "variable '{name}' refers to itself through a chain of variables"
            ));
        }
        self.depth += 1;
        let value = expr::parse(formula)
            .and_then(|e| e.eval_atom(self, i))
            .map_err(|e| describe(formula, &e));
        self.depth -= 1;
        value.map_err(|m| format!("in variable '{name}': {m}"))
    }

    /// The text of a `format`-style variable: `variable` evaluated and printed with `format`.
    pub fn formatted(&mut self, variable: &str, format: &str) -> Result<String, String> {
        let printf =
            Printf::parse(format).map_err(|e| format!("format '{format}': {}", e.message))?;
        let value = self.variable_value(variable)?;
        printf
            .render(&[Arg::Float(value)])
            .map_err(|e| format!("format '{format}': {}", e.message))
    }
}

/// A formula error as one line: the message and where in the formula it happened.
pub(crate) fn describe(formula: &str, e: &expr::ExprError) -> String {
    if formula.len() <= 1 {
        return e.message.clone();
    }
    let at = formula.get(e.offset..).unwrap_or("");
    if at.is_empty() {
        format!("{} (at the end of '{formula}')", e.message)
    } else {
        format!("{} (in '{formula}' at '{at}')", e.message)
    }
}

impl Context for Evaluator<'_> {
    fn variable(&mut self, name: &str, index: Option<usize>) -> Result<f64, String> {
        match index {
            None => self.variable_value(name),
            Some(_) => Err(format!(
                "v_{name}[i] needs a vector- or atom-style variable; not supported yet"
            )),
        }
    }

    fn thermo_keyword(&mut self, name: &str) -> Option<Result<f64, String>> {
        self.sim.thermo_keyword(name)
    }

    fn compute(
        &mut self,
        id: &str,
        index: Option<usize>,
        atom: Option<usize>,
    ) -> Result<f64, String> {
        match atom {
            None => self.compute_global(id, index),
            Some(i) => match self.compute_per_atom(id, index, i) {
                Some(v) => Ok(v),
                None => self.compute_global(id, index),
            },
        }
    }

    fn array_element(
        &mut self,
        provider: Provider,
        id: &str,
        i: usize,
        j: usize,
    ) -> Option<Result<f64, String>> {
        if provider != Provider::Compute {
            return None;
        }
        Some(self.sim.compute_atom_value(id, Some(j), i as i64))
    }

    fn fix(&mut self, id: &str, index: Option<usize>, atom: Option<usize>) -> Result<f64, String> {
        match atom {
            None => self.sim.fix_value(id, index),
            Some(i) => self.sim.fix_per_atom(id, index, i),
        }
    }

    fn atom_value(&mut self, name: &str, atom_id: i64) -> Result<f64, String> {
        self.sim.atom_value(name, atom_id)
    }

    fn atom_vector(&mut self, name: &str, i: usize) -> Result<f64, String> {
        self.sim.atom_vector(name, i)
    }

    fn group_function(&mut self, name: &str, args: &[&str]) -> Result<f64, String> {
        self.sim.group_function(name, args)
    }

    fn atom_variable(&mut self, name: &str, i: usize) -> Result<f64, String> {
        self.atom_value_of(name, i)
    }

    fn timestep_info(&mut self) -> TimestepInfo {
        self.sim.timestep_info()
    }
}

impl VariableSource for Variables {
    fn per_particle(&self, sim: &Simulation, name: &str) -> Result<Vec<f64>, String> {
        Evaluator::new(self, sim).per_particle(name)
    }

    fn check(&self, sim: &Simulation, name: &str) -> Result<(), String> {
        super::references::check_variable(self, sim, name)
    }
}
