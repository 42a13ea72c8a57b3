//! `fix ID group setforce FX FY FZ [region R]` (fix_setforce.html): after the forces of the
//! step (post_force, in definition order, also in run set-up) each given component of the
//! force on the group's particles (inside region R, if given) is replaced by the value
//! (force units); `NULL` leaves that component alone. Torques are not changed.
//!
//! Global vector `f_ID[1..3]`: the total force on those particles before it was replaced,
//! from the last step (force units, extensive).

use super::{region_keyword, FixHeader};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::fix::{Fix, Stages, StepContext};
use crate::engine::particles::{Particles, Vec3};
use crate::engine::Simulation;
use crate::regions::Region;

/// The expected form.
pub const USAGE: &str = "fix ID group setforce FX|NULL FY|NULL FZ|NULL [region REGION-ID]";

/// Prescribed force components on a group.
pub struct SetForce {
    id: String,
    group_bit: u32,
    /// The value of each component, `None` for NULL.
    force: [Option<f64>; 3],
    region: Option<Box<dyn Region>>,
    /// Total force before replacement, last step.
    force_before: Vec3,
}

/// Parses the fix.
pub fn new(sim: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    let mut force = [None; 3];
    for (d, f) in force.iter_mut().enumerate() {
        let what = ["fx", "fy", "fz"][d];
        let word = a.word(d, what)?;
        if word.text.starts_with("v_") {
            return Err(word.error("not supported yet: fix setforce with a variable component"));
        }
        if word.text != "NULL" {
            *f = Some(a.f64(d, what)?);
        }
    }
    let region = region_keyword(sim, a, 3)?;
    Ok(Box::new(SetForce {
        id: h.id.clone(),
        group_bit: h.group_bit,
        force,
        region,
        force_before: Vec3::zeros(),
    }))
}

impl Fix for SetForce {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "setforce"
    }

    fn stages(&self) -> Stages {
        Stages::POST_FORCE
    }

    fn post_force(&mut self, ctx: &mut StepContext) {
        let p = &mut *ctx.particles;
        self.force_before = Vec3::zeros();
        for i in 0..p.len() {
            if p.mask[i] & self.group_bit == 0
                || self.region.as_ref().is_some_and(|r| !r.contains(&p.x[i]))
            {
                continue;
            }
            self.force_before += p.f[i];
            for (d, f) in self.force.iter().enumerate() {
                if let Some(f) = f {
                    p.f[i][d] = *f;
                }
            }
        }
    }

    fn vector(&self, _particles: &Particles, index: usize) -> Option<f64> {
        (1..=3)
            .contains(&index)
            .then(|| self.force_before[index - 1])
    }
}
