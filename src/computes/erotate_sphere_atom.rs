//! `compute ID group erotate/sphere/atom` (compute_erotate_sphere_atom.html): per-particle
//! rotational kinetic energy `1/2 I |omega|^2` with `I = 0.4 m R^2` (energy units),
//! evaluated as `(wx^2 + wy^2 + wz^2) R R m * 0.2` like compute erotate/sphere's sum
//! (docs/dev/liggghts-behaviour.md 9); 0 for particles outside the group.

use super::{Compute, ComputeHeader};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::particles::SPHERE_INERTIA;
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "compute ID group erotate/sphere/atom";

/// Per-particle rotational energy.
pub struct ErotateSphereAtom {
    id: String,
    group_bit: u32,
}

/// Parses the compute.
pub fn new(_: &Simulation, h: &ComputeHeader, a: Args) -> DeckResult<Box<dyn Compute>> {
    a.expect_count(0, 0)?;
    Ok(Box::new(ErotateSphereAtom {
        id: h.id.clone(),
        group_bit: h.group_bit,
    }))
}

impl Compute for ErotateSphereAtom {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "erotate/sphere/atom"
    }

    fn per_atom(&self, sim: &Simulation, column: Option<usize>) -> Option<Vec<f64>> {
        if column.is_some() {
            return None;
        }
        let p = &sim.particles;
        let factor = 0.5 * SPHERE_INERTIA;
        Some(
            (0..p.len())
                .map(|i| {
                    if p.mask[i] & self.group_bit == 0 {
                        return 0.0;
                    }
                    let (w, r) = (p.omega[i], p.radius[i]);
                    (w.x * w.x + w.y * w.y + w.z * w.z) * r * r * p.mass[i] * factor
                })
                .collect(),
        )
    }

    fn per_atom_columns(&self) -> Option<usize> {
        Some(0)
    }
}
