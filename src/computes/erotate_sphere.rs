//! `compute ID group erotate/sphere` (compute_erotate_sphere.html): rotational kinetic
//! energy of spheres, sum of 1/2 I omega^2 with I = 0.4 m R^2 (energy units); see
//! [`crate::engine::particles::Particles::rotational_energy`].

use super::{Compute, ComputeHeader};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "compute ID group erotate/sphere";

/// Rotational energy of a group.
pub struct ErotateSphere {
    id: String,
    group_bit: u32,
}

/// Parses the compute.
pub fn new(_: &Simulation, h: &ComputeHeader, a: Args) -> DeckResult<Box<dyn Compute>> {
    a.expect_count(0, 0)?;
    Ok(Box::new(ErotateSphere {
        id: h.id.clone(),
        group_bit: h.group_bit,
    }))
}

impl Compute for ErotateSphere {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "erotate/sphere"
    }

    fn scalar(&self, sim: &Simulation) -> Option<f64> {
        Some(sim.particles.rotational_energy(self.group_bit))
    }
}
