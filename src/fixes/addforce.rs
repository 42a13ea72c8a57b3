//! `fix ID group addforce FX FY FZ [region R]` (fix_addforce.html): after the forces of the
//! step (post_force, in definition order, also in run set-up) `F = (FX, FY, FZ)` (force
//! units) is added to the force on each particle of the group (inside region R, if given).
//!
//! Global scalar `f_ID`: the potential energy of the constant force field,
//! `E = -sum(x_u . F)` over those particles with unwrapped positions `x_u` (energy units).
//! Global vector `f_ID[1..3]`: their total force before F was added (force units). Both
//! from the last step, extensive.

use super::{region_keyword, FixHeader};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::fix::{Fix, Stages, StepContext};
use crate::engine::particles::{Particles, Vec3};
use crate::engine::Simulation;
use crate::regions::Region;

/// The expected form.
pub const USAGE: &str = "fix ID group addforce FX FY FZ [region REGION-ID]";

/// A constant extra force on a group.
pub struct AddForce {
    id: String,
    group_bit: u32,
    force: Vec3,
    region: Option<Box<dyn Region>>,
    /// `-sum(x_u . F)`, last step.
    energy: f64,
    /// Total force before the addition, last step.
    force_before: Vec3,
}

/// Parses the fix.
pub fn new(sim: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    let mut force = Vec3::zeros();
    for d in 0..3 {
        let what = ["fx", "fy", "fz"][d];
        let word = a.word(d, what)?;
        if word.text.starts_with("v_") {
            return Err(word.error("not supported yet: fix addforce with a variable component"));
        }
        force[d] = a.f64(d, what)?;
    }
    if a.len() > 3 && a.words[3].text == "energy" {
        return Err(a.words[3].error("not supported yet: fix addforce energy"));
    }
    let region = region_keyword(sim, a, 3)?;
    Ok(Box::new(AddForce {
        id: h.id.clone(),
        group_bit: h.group_bit,
        force,
        region,
        energy: 0.0,
        force_before: Vec3::zeros(),
    }))
}

impl Fix for AddForce {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "addforce"
    }

    fn stages(&self) -> Stages {
        Stages::POST_FORCE
    }

    fn post_force(&mut self, ctx: &mut StepContext) {
        let p = &mut *ctx.particles;
        let f = self.force;
        self.energy = 0.0;
        self.force_before = Vec3::zeros();
        for i in 0..p.len() {
            if p.mask[i] & self.group_bit == 0
                || self.region.as_ref().is_some_and(|r| !r.contains(&p.x[i]))
            {
                continue;
            }
            let u = ctx.domain.unwrap(&p.x[i], &p.image[i]);
            self.energy -= f.x * u.x + f.y * u.y + f.z * u.z;
            self.force_before += p.f[i];
            p.f[i].x += f.x;
            p.f[i].y += f.y;
            p.f[i].z += f.z;
        }
    }

    fn scalar(&self, _particles: &Particles) -> Option<f64> {
        Some(self.energy)
    }

    fn vector(&self, _particles: &Particles, index: usize) -> Option<f64> {
        (1..=3)
            .contains(&index)
            .then(|| self.force_before[index - 1])
    }
}
