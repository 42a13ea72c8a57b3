//! `fix ID group freeze` (fix_freeze.html): after the forces of the step (post_force, in
//! definition order, also in run set-up) the force and torque of every particle in the group
//! are set to zero, so particles at rest stay at rest whatever touches them.
//!
//! Velocities are left alone: a frozen particle that has a velocity keeps drifting at it
//! (LIGGGHTS 3.8, observed with `velocity ... set` on a frozen group). Forces added by fixes
//! defined after the freeze fix still act (definition order).
//!
//! Global vector `f_ID[1..3]`: the total force on the group just before it was zeroed
//! (force units, extensive), from the last step (zero before the first run).
//!
//! LIGGGHTS's granular pair styles also treat a frozen particle as infinitely heavy: for a
//! contact with a frozen particle `m*` is the mass of the other one (doc 1.2); the fix
//! announces its group through [`Fix::frozen_group`] and the pair kernel uses it. As in
//! LIGGGHTS only one freeze fix may exist.

use super::FixHeader;
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::fix::{Fix, Stages, StepContext};
use crate::engine::particles::{Particles, Vec3};
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "fix ID group freeze";

/// Zero force and torque on a group.
pub struct Freeze {
    id: String,
    group_bit: u32,
    /// Total force on the group before zeroing, last step.
    force_before: Vec3,
}

/// Parses the fix; a second freeze fix (another ID) is an error.
pub fn new(sim: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    a.expect_count(0, 0)?;
    if let Some(other) = sim
        .fixes
        .iter()
        .find(|f| f.style() == "freeze" && f.id() != h.id)
    {
        return Err(a.command.error(format!(
            "only one fix freeze may exist, and fix '{}' is one (LIGGGHTS: More than one fix \
             freeze)",
            other.id()
        )));
    }
    Ok(Box::new(Freeze {
        id: h.id.clone(),
        group_bit: h.group_bit,
        force_before: Vec3::zeros(),
    }))
}

impl Fix for Freeze {
    fn id(&self) -> &str {
        &self.id
    }

    fn frozen_group(&self) -> Option<u32> {
        Some(self.group_bit)
    }

    fn style(&self) -> &'static str {
        "freeze"
    }

    fn stages(&self) -> Stages {
        Stages::POST_FORCE
    }

    fn post_force(&mut self, ctx: &mut StepContext) {
        let p = &mut *ctx.particles;
        self.force_before = Vec3::zeros();
        for i in 0..p.len() {
            if p.mask[i] & self.group_bit != 0 {
                self.force_before += p.f[i];
                p.f[i] = Vec3::zeros();
                p.torque[i] = Vec3::zeros();
            }
        }
    }

    fn vector(&self, _particles: &Particles, index: usize) -> Option<f64> {
        (1..=3)
            .contains(&index)
            .then(|| self.force_before[index - 1])
    }
}
