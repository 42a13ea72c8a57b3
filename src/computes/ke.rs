//! `compute ID group ke` (compute_ke.html): translational kinetic energy,
//! `E = 1/2 sum(m |v|^2)` (energy units).

use super::{Compute, ComputeHeader};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "compute ID group ke";

/// Translational energy of a group.
pub struct Ke {
    id: String,
    group_bit: u32,
}

/// Parses the compute.
pub fn new(_: &Simulation, h: &ComputeHeader, a: Args) -> DeckResult<Box<dyn Compute>> {
    a.expect_count(0, 0)?;
    Ok(Box::new(Ke {
        id: h.id.clone(),
        group_bit: h.group_bit,
    }))
}

impl Compute for Ke {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "ke"
    }

    fn scalar(&self, sim: &Simulation) -> Option<f64> {
        Some(sim.particles.translational_energy(self.group_bit))
    }
}
