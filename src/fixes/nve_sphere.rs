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
        let n = p.len();
        // Columns cut to the same length: one bounds check per particle.
        let (mask, mass, radius) = (&p.mask[..n], &p.mass[..n], &p.radius[..n]);
        let (f, torque) = (&p.f[..n], &p.torque[..n]);
        let (x, v, omega) = (&mut p.x[..n], &mut p.v[..n], &mut p.omega[..n]);
        for i in 0..n {
            if mask[i] & self.group_bit == 0 {
                continue;
            }
            let m = mass[i];
            let dtfm = dtf / m;
            let fi = f[i];
            let vi = &mut v[i];
            vi.x += dtfm * fi.x;
            vi.y += dtfm * fi.y;
            vi.z += dtfm * fi.z;
            if drift {
                let vi = v[i];
                let xi = &mut x[i];
                xi.x += dt * vi.x;
                xi.y += dt * vi.y;
                xi.z += dt * vi.z;
            }
            let r = radius[i];
            let dtirot = dtfrot / (r * r * m);
            let t = torque[i];
            let w = &mut omega[i];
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
