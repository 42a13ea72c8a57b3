//! `compute ID group com` (compute_com.html): the centre of mass of the group,
//! `x_cm = sum(m x_u) / sum(m)` with positions `x_u` unwrapped across periodic boundaries
//! (length units); a global vector `c_ID[1..3]` (0 for an empty group).

use super::{Compute, ComputeHeader};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::particles::Vec3;
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "compute ID group com";

/// Centre of mass of a group.
pub struct Com {
    id: String,
    group_bit: u32,
}

/// Parses the compute.
pub fn new(_: &Simulation, h: &ComputeHeader, a: Args) -> DeckResult<Box<dyn Compute>> {
    a.expect_count(0, 0)?;
    Ok(Box::new(Com {
        id: h.id.clone(),
        group_bit: h.group_bit,
    }))
}

impl Compute for Com {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "com"
    }

    fn vector(&self, sim: &Simulation, index: usize) -> Option<f64> {
        if !(1..=3).contains(&index) {
            return None;
        }
        let p = &sim.particles;
        let (mut moment, mut mass) = (Vec3::zeros(), 0.0);
        for i in 0..p.len() {
            if p.mask[i] & self.group_bit != 0 {
                let x = match &sim.domain {
                    Some(d) => d.unwrap(&p.x[i], &p.image[i]),
                    None => p.x[i],
                };
                moment += x * p.mass[i];
                mass += p.mass[i];
            }
        }
        Some(if mass > 0.0 {
            moment[index - 1] / mass
        } else {
            0.0
        })
    }
}
