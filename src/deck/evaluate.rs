//! Equal-style evaluation against the variable table and the engine: the bridge between
//! the expression language (`expr`) and the simulation state.

use super::expr::{self, Context, TimestepInfo};
use super::numfmt::{format_g, Arg, Printf};
use super::variables::{Variable, Variables};
use crate::engine::Simulation;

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
}

impl<'a> Evaluator<'a> {
    /// An evaluator over these variables and this engine state.
    pub fn new(vars: &'a Variables, sim: &'a Simulation) -> Self {
        Evaluator {
            vars,
            sim,
            depth: 0,
        }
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
fn describe(formula: &str, e: &expr::ExprError) -> String {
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

    fn compute(&mut self, id: &str, _: Option<usize>, _: Option<usize>) -> Result<f64, String> {
        Err(format!("compute ID '{id}' does not exist"))
    }

    fn fix(&mut self, id: &str, _: Option<usize>, _: Option<usize>) -> Result<f64, String> {
        Err(format!("fix ID '{id}' does not exist"))
    }

    fn atom_value(&mut self, name: &str, atom_id: i64) -> Result<f64, String> {
        Err(format!(
            "{name}[{atom_id}]: there is no particle with ID {atom_id}"
        ))
    }

    fn atom_vector(&mut self, name: &str, _: usize) -> Result<f64, String> {
        Err(format!(
            "'{name}' is a per-particle value; there are no particles"
        ))
    }

    fn group_function(&mut self, name: &str, args: &[&str]) -> Result<f64, String> {
        let group = args.first().copied().unwrap_or("");
        Err(format!("{name}({group}): group '{group}' does not exist"))
    }

    fn timestep_info(&mut self) -> TimestepInfo {
        self.sim.timestep_info()
    }
}
