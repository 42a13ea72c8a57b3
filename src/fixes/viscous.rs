//! `fix ID group viscous GAMMA [scale TYPE RATIO]...` (fix_viscous.html): a drag force
//! `F = -gamma v` on each particle of the group (gamma in force/velocity units, i.e. kg/s in
//! SI), added after the forces of the step (post_force, in definition order, also in run
//! set-up) with the velocity at that moment (the half-step velocity of velocity Verlet).
//! `scale TYPE RATIO` multiplies gamma by RATIO for particles of atom type TYPE.
//!
//! Alone, it gives `v(t) = v0 exp(-gamma t / m)`.

use super::FixHeader;
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::fix::{Fix, Stages, StepContext};
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "fix ID group viscous GAMMA [scale TYPE RATIO]...";

/// Viscous damping of a group.
pub struct Viscous {
    id: String,
    group_bit: u32,
    /// gamma per atom type (index 0 = type 1).
    gamma: Vec<f64>,
}

/// Parses the fix.
pub fn new(sim: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    let gamma = a.f64(0, "damping coefficient gamma")?;
    if sim.ntypes == 0 {
        return Err(a
            .command
            .error("fix viscous needs the box (its scale keyword refers to atom types)")
            .hint("create the box first with create_box"));
    }
    let mut per_type = vec![gamma; sim.ntypes];
    let mut i = 1;
    while i < a.len() {
        a.choice(i, "fix viscous keyword", &["scale"])?;
        let t = a.i64(i + 1, "atom type")?;
        if t < 1 || t as usize > sim.ntypes {
            return Err(a.words[i + 1].error(format!(
                "atom type {t} is out of range: the box has {} type(s)",
                sim.ntypes
            )));
        }
        per_type[t as usize - 1] = gamma * a.f64(i + 2, "scale ratio")?;
        i += 3;
    }
    Ok(Box::new(Viscous {
        id: h.id.clone(),
        group_bit: h.group_bit,
        gamma: per_type,
    }))
}

impl Fix for Viscous {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "viscous"
    }

    fn stages(&self) -> Stages {
        Stages::POST_FORCE
    }

    fn post_force(&mut self, ctx: &mut StepContext) {
        let p = &mut *ctx.particles;
        for i in 0..p.len() {
            if p.mask[i] & self.group_bit != 0 {
                let drag = self.gamma[p.kind[i] as usize - 1];
                let v = p.v[i];
                p.f[i].x -= drag * v.x;
                p.f[i].y -= drag * v.y;
                p.f[i].z -= drag * v.z;
            }
        }
    }
}
