//! `fix ID group property/global NAME STYLE ...` (fix_property.html): a named global value
//! (material property or model constant) that contact models and fixes look up by name.

use super::FixHeader;
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::fix::{Fix, Stages};
use crate::engine::global_properties::{GlobalProperty, GlobalValue};
use crate::engine::particles::Particles;
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "fix ID group property/global NAME scalar V | vector V... | peratomtype V1..VN | peratomtypepair N V11..VNN | matrix NCOLS V...";

/// The fix that holds the property. Its global scalar (`f_ID`) is the value of a scalar
/// property; its global vector (`f_ID[k]`) is the k-th value of any other style.
pub struct PropertyGlobal {
    id: String,
    value: GlobalValue,
}

/// Parses the property and records it in the simulation's global properties.
pub fn new(sim: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    let name = a.text(0, "property name")?;
    let style = a.choice(
        1,
        "property style",
        &[
            "scalar",
            "vector",
            "peratomtype",
            "atomtype",
            "peratomtypepair",
            "atomtypepair",
            "matrix",
        ],
    )?;
    let numbers = |from: usize| -> DeckResult<Vec<f64>> {
        (from..a.len())
            .map(|i| a.f64(i, "property value"))
            .collect()
    };
    let value = match style {
        "scalar" => {
            a.expect_count(3, 3)?;
            GlobalValue::Scalar(a.f64(2, "value")?)
        }
        "vector" => {
            a.expect_count(3, usize::MAX)?;
            GlobalValue::Vector(numbers(2)?)
        }
        "peratomtype" | "atomtype" => {
            a.expect_count(3, usize::MAX)?;
            GlobalValue::PerType(numbers(2)?)
        }
        "peratomtypepair" | "atomtypepair" => {
            let n = a.count(2, "number of atom types N")? as usize;
            if n == 0 {
                return Err(a.words[2].error("N must be at least 1"));
            }
            a.expect_count(3 + n * n, 3 + n * n)
                .map_err(|d| d.hint(format!("a {n}x{n} matrix needs {} values after N", n * n)))?;
            let values = numbers(3)?;
            for r in 0..n {
                for c in r + 1..n {
                    if values[r * n + c] != values[c * n + r] {
                        return Err(a.words[3 + r * n + c].error(format!(
                            "{name} must be symmetric: entry ({},{}) is {} but ({},{}) is {}",
                            r + 1,
                            c + 1,
                            values[r * n + c],
                            c + 1,
                            r + 1,
                            values[c * n + r]
                        )));
                    }
                }
            }
            GlobalValue::PerTypePair { n, values }
        }
        _ => {
            let cols = a.count(2, "number of columns")? as usize;
            let values = numbers(3)?;
            if cols == 0 || values.is_empty() || values.len() % cols != 0 {
                return Err(a.words[2].error(format!(
                    "a matrix with {cols} columns needs a positive multiple of {cols} values, found {}",
                    values.len()
                )));
            }
            GlobalValue::Matrix { cols, values }
        }
    };
    Ok(define(sim, &h.id, name, value))
}

/// Records property `name` = `value` in the simulation's global properties and returns the
/// fix `fix_id` that holds it (also what `global_scalar` makes).
pub fn define(sim: &mut Simulation, fix_id: &str, name: &str, value: GlobalValue) -> Box<dyn Fix> {
    sim.global_properties.set(
        name,
        GlobalProperty {
            fix_id: fix_id.to_string(),
            value: value.clone(),
        },
    );
    Box::new(PropertyGlobal {
        id: fix_id.to_string(),
        value,
    })
}

impl Fix for PropertyGlobal {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "property/global"
    }

    fn stages(&self) -> Stages {
        Stages::NONE
    }

    fn scalar(&self, _: &Particles) -> Option<f64> {
        match &self.value {
            GlobalValue::Scalar(v) => Some(*v),
            _ => None,
        }
    }

    fn vector(&self, _: &Particles, index: usize) -> Option<f64> {
        let values = match &self.value {
            GlobalValue::Scalar(_) => return None,
            GlobalValue::Vector(v) | GlobalValue::PerType(v) => v,
            GlobalValue::PerTypePair { values, .. } | GlobalValue::Matrix { values, .. } => values,
        };
        index.checked_sub(1).and_then(|k| values.get(k)).copied()
    }
}
