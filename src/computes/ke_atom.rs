//! `compute ID group ke/atom` (compute_ke_atom.html): per-particle translational kinetic
//! energy `1/2 m |v|^2` (energy units), evaluated as `0.5 m (vx^2 + vy^2 + vz^2)`; 0 for
//! particles outside the group.

use super::{Compute, ComputeHeader};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "compute ID group ke/atom";

/// Per-particle kinetic energy.
pub struct KeAtom {
    id: String,
    group_bit: u32,
}

/// Parses the compute.
pub fn new(_: &Simulation, h: &ComputeHeader, a: Args) -> DeckResult<Box<dyn Compute>> {
    a.expect_count(0, 0)?;
    Ok(Box::new(KeAtom {
        id: h.id.clone(),
        group_bit: h.group_bit,
    }))
}

impl Compute for KeAtom {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "ke/atom"
    }

    fn per_atom(&self, sim: &Simulation, column: Option<usize>) -> Option<Vec<f64>> {
        if column.is_some() {
            return None;
        }
        let p = &sim.particles;
        Some(
            (0..p.len())
                .map(|i| {
                    if p.mask[i] & self.group_bit == 0 {
                        return 0.0;
                    }
                    let v = p.v[i];
                    0.5 * p.mass[i] * (v.x * v.x + v.y * v.y + v.z * v.z)
                })
                .collect(),
        )
    }

    fn per_atom_columns(&self) -> Option<usize> {
        Some(0)
    }
}
