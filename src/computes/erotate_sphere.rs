//! `compute ID group erotate/sphere` (compute_erotate_sphere.html): rotational kinetic
//! energy of spheres, `E = 0.2 * sum(|omega|^2 R^2 m)` = sum of 1/2 I omega^2 with
//! I = 0.4 m R^2 (energy units). Summed first and scaled last, as LIGGGHTS does.

use super::{Compute, ComputeHeader};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::particles::Particles;

/// The expected form.
pub const USAGE: &str = "compute ID group erotate/sphere";

/// Rotational energy of a group.
pub struct ErotateSphere {
    id: String,
    group_bit: u32,
}

/// Parses the compute.
pub fn new(h: &ComputeHeader, a: Args) -> DeckResult<Box<dyn Compute>> {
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

    fn scalar(&self, p: &Particles) -> Option<f64> {
        let sum: f64 = (0..p.len())
            .filter(|&i| p.mask[i] & self.group_bit != 0)
            .map(|i| {
                let w = p.omega[i];
                (w.x * w.x + w.y * w.y + w.z * w.z) * p.radius[i] * p.radius[i] * p.mass[i]
            })
            .sum();
        Some(0.5 * 0.4 * sum)
    }
}
