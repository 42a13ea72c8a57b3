//! `fix ID group nve/sphere` (fix_nve_sphere.html): velocity-Verlet for spheres.
//!
//! With `dtf = dt/2` and I = 0.4 m R^2 (solid sphere):
//! first half: `v += (dtf/m) f`, `x += dt v`, `omega += (dtf/0.4)/(R^2 m) T`;
//! second half: `v += (dtf/m) f`, `omega += (dtf/0.4)/(R^2 m) T`.
//! The operation order is LIGGGHTS's (docs/dev/liggghts-behaviour.md, 7.1), so that results
//! agree bit for bit.

use super::FixHeader;
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::fix::{Fix, Stages, StepContext};
use crate::engine::particles::SPHERE_INERTIA;
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "fix ID group nve/sphere";

/// The integrator.
pub struct NveSphere {
    id: String,
    group_bit: u32,
}

/// Parses the fix (LIGGGHTS's `update dipole` and `disc` options have no meaning here).
pub fn new(_: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    a.expect_count(0, 0)?;
    Ok(Box::new(NveSphere {
        id: h.id.clone(),
        group_bit: h.group_bit,
    }))
}

impl NveSphere {
    /// Half kick of v and omega; with `drift`, also the full position update in between.
    fn kick(&self, ctx: &mut StepContext, drift: bool) {
        let dtf = 0.5 * ctx.dt;
        let dtfrot = dtf / SPHERE_INERTIA;
        let dt = ctx.dt;
        let p = &mut *ctx.particles;
        for i in 0..p.len() {
            if p.mask[i] & self.group_bit == 0 {
                continue;
            }
            let m = p.mass[i];
            let dtfm = dtf / m;
            let f = p.f[i];
            let v = &mut p.v[i];
            v.x += dtfm * f.x;
            v.y += dtfm * f.y;
            v.z += dtfm * f.z;
            if drift {
                let v = p.v[i];
                let x = &mut p.x[i];
                x.x += dt * v.x;
                x.y += dt * v.y;
                x.z += dt * v.z;
            }
            let r = p.radius[i];
            let dtirot = dtfrot / (r * r * m);
            let t = p.torque[i];
            let w = &mut p.omega[i];
            w.x += dtirot * t.x;
            w.y += dtirot * t.y;
            w.z += dtirot * t.z;
        }
    }
}

impl Fix for NveSphere {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "nve/sphere"
    }

    fn stages(&self) -> Stages {
        Stages::INITIAL_INTEGRATE | Stages::FINAL_INTEGRATE
    }

    fn integrates_positions(&self) -> bool {
        true
    }

    fn initial_integrate(&mut self, ctx: &mut StepContext) {
        self.kick(ctx, true);
    }

    fn final_integrate(&mut self, ctx: &mut StepContext) {
        self.kick(ctx, false);
    }
}
