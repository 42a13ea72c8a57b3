//! `compute ID group reduce sum|min|max|ave INPUT... [replace I J]...`
//! (compute_reduce.html): reduces per-particle values of the group's particles to one number
//! per input: a global scalar `c_ID` for one input, a global vector `c_ID[1..n]` for n.
//!
//! Inputs: `x y z vx vy vz fx fy fz`; `c_ID` / `c_ID[N]` (a per-atom vector / column N of a
//! per-atom array of a compute); `f_NAME` / `f_NAME[K]` (a per-particle property created by
//! a fix: `f_NAME` or `f_NAME[0]` for one value per particle, components `f_NAME[1..]` of a
//! vector, as LIGGGHTS 3.8's compute reduce and dumps read them);
//! `v_NAME` (an atom-style variable).
//!
//! `sum` adds the values in particle order; `ave` divides the sum by the number of group
//! particles (0 for an empty group); `min` / `max` start from +1e20 / -1e20 (so an empty group
//! gives them, as in LIGGGHTS) and keep the first extremum. `replace I J` (min/max only):
//! value I is taken from the particle where input J has its extremum.

use super::{Compute, ComputeHeader};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::deck::suggest::did_you_mean;
use crate::deck::words::Word;
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str =
    "compute ID group reduce sum|min|max|ave x|y|z|vx|vy|vz|fx|fy|fz|c_ID|c_ID[N]|f_ID|f_ID[N]|v_NAME... [replace I J]...";

/// LIGGGHTS's start value of min and max.
const BIG: f64 = 1.0e20;

/// How the values are combined.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Mode {
    Sum,
    Min,
    Max,
    Ave,
}

/// One reduced quantity.
#[derive(Clone, Debug, PartialEq)]
enum Input {
    /// Component `dim` of position (0), velocity (1) or force (2).
    Attribute { quantity: usize, dim: usize },
    /// A compute's per-atom vector (column None) or array column.
    Compute { id: String, column: Option<usize> },
    /// Component `k` (0-based) of a per-particle property.
    Property { name: String, k: usize },
    /// The k-th atom-style variable of [`Compute::variables`].
    Variable(usize),
}

/// The reduction.
pub struct Reduce {
    id: String,
    group_bit: u32,
    mode: Mode,
    inputs: Vec<Input>,
    variables: Vec<String>,
    /// `(I, J)`, 0-based: input I is taken where input J is extreme.
    replace: Vec<(usize, usize)>,
}

/// Splits `c_ID[N]` into `ID` and `Some(N)`, N at least `first`.
fn reference(word: &Word, rest: &str, first: usize) -> DeckResult<(String, Option<usize>)> {
    match rest.split_once('[') {
        None => Ok((rest.to_string(), None)),
        Some((id, index)) => index
            .strip_suffix(']')
            .and_then(|n| n.parse::<usize>().ok())
            .filter(|&n| n >= first)
            .map(|n| (id.to_string(), Some(n)))
            .ok_or_else(|| {
                word.error(format!(
                    "the index must be an integer of at least {first} in brackets"
                ))
            }),
    }
}

/// Parses the compute, checking that the computes and properties it reads exist.
pub fn new(sim: &Simulation, h: &ComputeHeader, a: Args) -> DeckResult<Box<dyn Compute>> {
    let mode = match a.choice(0, "reduce mode", &["sum", "min", "max", "ave"])? {
        "sum" => Mode::Sum,
        "min" => Mode::Min,
        "max" => Mode::Max,
        _ => Mode::Ave,
    };
    let mut inputs = Vec::new();
    let mut variables = Vec::new();
    let mut replace = Vec::new();
    let mut i = 1;
    while i < a.len() {
        let word = &a.words[i];
        let text = word.text.as_str();
        if text == "replace" {
            if !matches!(mode, Mode::Min | Mode::Max) {
                return Err(word.error("replace needs mode min or max"));
            }
            let index = |k: usize| -> DeckResult<usize> {
                let n = a.i64(k, "input number")?;
                if n < 1 {
                    return Err(a.words[k].error(format!("input {n} does not exist")));
                }
                Ok(n as usize - 1)
            };
            replace.push((index(i + 1)?, index(i + 2)?));
            i += 3;
            continue;
        }
        let attributes = ["x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz"];
        let input = if let Some(k) = attributes.iter().position(|&n| n == text) {
            Input::Attribute {
                quantity: k / 3,
                dim: k % 3,
            }
        } else if let Some(rest) = text.strip_prefix("c_") {
            let (id, column) = reference(word, rest, 1)?;
            let compute = sim.computes.get(&id).ok_or_else(|| {
                word.error(format!(
                    "compute ID '{id}' does not exist{}",
                    did_you_mean(&id, sim.computes.keys().map(String::as_str))
                ))
            })?;
            match (compute.per_atom_columns(), column) {
                (None, _) => {
                    return Err(word.error(format!(
                        "compute {id} ({}) has no per-atom values to reduce",
                        compute.style()
                    )))
                }
                (Some(0), Some(_)) => {
                    return Err(word.error(format!(
                        "compute {id} gives one value per particle: write c_{id}"
                    )))
                }
                (Some(n), None) if n > 0 => {
                    return Err(word.error(format!(
                        "compute {id} gives {n} values per particle: write c_{id}[1] .. c_{id}[{n}]"
                    )))
                }
                (Some(n), Some(c)) if c > n => {
                    return Err(
                        word.error(format!("compute {id} has {n} per-atom columns, not {c}"))
                    )
                }
                _ => Input::Compute { id, column },
            }
        } else if let Some(rest) = text.strip_prefix("f_") {
            let (name, index) = reference(word, rest, 0)?;
            let (_, k) = sim
                .per_atom_property(&name, index)
                .map_err(|m| word.error(m))?;
            let name = sim.property_name(&name).to_string();
            Input::Property { name, k }
        } else if let Some(name) = text.strip_prefix("v_") {
            variables.push(name.to_string());
            Input::Variable(variables.len() - 1)
        } else {
            return Err(word.error(format!(
                "expected x, y, z, vx, vy, vz, fx, fy, fz, c_ID, f_ID or v_NAME, found '{text}'"
            )));
        };
        inputs.push(input);
        i += 1;
    }
    if inputs.is_empty() {
        let (loc, width) = a.end_loc();
        return Err(
            crate::deck::diagnostic::Diagnostic::error("compute reduce needs an input")
                .at(loc, width),
        );
    }
    if let Some(&(v1, v2)) = replace
        .iter()
        .find(|(v1, v2)| *v1 >= inputs.len() || *v2 >= inputs.len())
    {
        return Err(a.command.error(format!(
            "replace {} {}: there are {} inputs",
            v1 + 1,
            v2 + 1,
            inputs.len()
        )));
    }
    Ok(Box::new(Reduce {
        id: h.id.clone(),
        group_bit: h.group_bit,
        mode,
        inputs,
        variables,
        replace,
    }))
}

impl Reduce {
    /// The per-particle values of input k.
    fn values(&self, sim: &Simulation, k: usize, variables: &[Vec<f64>]) -> Option<Vec<f64>> {
        let p = &sim.particles;
        match &self.inputs[k] {
            Input::Attribute { quantity, dim } => {
                let v = [&p.x, &p.v, &p.f][*quantity];
                Some(v.iter().map(|x| x[*dim]).collect())
            }
            Input::Compute { id, column } => sim.computes.get(id)?.per_atom(sim, *column),
            Input::Property { name, k } => {
                let c = p.properties.get(name)?;
                Some(c.values.iter().skip(*k).step_by(c.width).copied().collect())
            }
            Input::Variable(v) => variables.get(*v).cloned(),
        }
    }

    /// The reduced value of input k and the index of the extremum (min/max).
    fn reduce(&self, values: &[f64], members: &[usize]) -> (f64, Option<usize>) {
        match self.mode {
            Mode::Sum | Mode::Ave => {
                // From +0.0 as LIGGGHTS does (an empty f64 `sum()` would give -0.0).
                let sum = members.iter().fold(0.0, |a, &i| a + values[i]);
                if self.mode == Mode::Ave && !members.is_empty() {
                    (sum / members.len() as f64, None)
                } else {
                    (sum, None)
                }
            }
            Mode::Min | Mode::Max => {
                let min = self.mode == Mode::Min;
                let mut best = (if min { BIG } else { -BIG }, None);
                for &i in members {
                    let v = values[i];
                    if (min && v < best.0) || (!min && v > best.0) {
                        best = (v, Some(i));
                    }
                }
                best
            }
        }
    }
}

impl Compute for Reduce {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "reduce"
    }

    fn scalar(&self, sim: &Simulation) -> Option<f64> {
        self.global_with(sim, None, &[])
    }

    fn vector(&self, sim: &Simulation, index: usize) -> Option<f64> {
        self.global_with(sim, Some(index), &[])
    }

    fn variables(&self) -> Vec<String> {
        self.variables.clone()
    }

    fn global_with(
        &self,
        sim: &Simulation,
        index: Option<usize>,
        variables: &[Vec<f64>],
    ) -> Option<f64> {
        let k = match (index, self.inputs.len()) {
            (None, 1) => 0,
            (Some(i), n) if n > 1 && (1..=n).contains(&i) => i - 1,
            _ => return None,
        };
        let p = &sim.particles;
        let members: Vec<usize> = (0..p.len())
            .filter(|&i| p.mask[i] & self.group_bit != 0)
            .collect();
        let values = self.values(sim, k, variables)?;
        match self.replace.iter().find(|(v1, _)| *v1 == k) {
            Some(&(_, by)) => {
                let (extreme, at) = self.reduce(&self.values(sim, by, variables)?, &members);
                Some(at.map_or(extreme, |i| values[i]))
            }
            None => Some(self.reduce(&values, &members).0),
        }
    }
}
