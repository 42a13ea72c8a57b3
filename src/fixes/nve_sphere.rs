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
use crate::engine::parallel::BLOCK;
use crate::engine::particles::{Vec3, SPHERE_INERTIA};
use crate::engine::Simulation;
use rayon::prelude::*;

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
    /// Each particle's update is independent of the others, so the blocks may run on
    /// several threads ([`crate::engine::parallel`]) with the same results.
    fn kick(&self, ctx: &mut StepContext, drift: bool) {
        let dtf = 0.5 * ctx.dt;
        let k = Kick {
            group_bit: self.group_bit,
            dtf,
            dtfrot: dtf / SPHERE_INERTIA,
            dt: ctx.dt,
            drift,
        };
        let threads = ctx.particle_threads();
        let p = &mut *ctx.particles;
        let n = p.len();
        let (mask, mass, radius) = (&p.mask[..n], &p.mass[..n], &p.radius[..n]);
        let (f, torque) = (&p.f[..n], &p.torque[..n]);
        let (x, v, omega) = (&mut p.x[..n], &mut p.v[..n], &mut p.omega[..n]);
        if threads {
            (
                mask.par_chunks(BLOCK),
                mass.par_chunks(BLOCK),
                radius.par_chunks(BLOCK),
                f.par_chunks(BLOCK),
                torque.par_chunks(BLOCK),
                x.par_chunks_mut(BLOCK),
                v.par_chunks_mut(BLOCK),
                omega.par_chunks_mut(BLOCK),
            )
                .into_par_iter()
                .for_each(|(mask, mass, radius, f, torque, x, v, omega)| {
                    k.block(mask, mass, radius, f, torque, x, v, omega)
                });
        } else {
            k.block(mask, mass, radius, f, torque, x, v, omega);
        }
    }
}

/// The coefficients of one half step.
#[derive(Clone, Copy)]
struct Kick {
    group_bit: u32,
    /// dt/2 (s).
    dtf: f64,
    /// dtf / 0.4 (s).
    dtfrot: f64,
    /// dt (s).
    dt: f64,
    /// Whether positions advance too (first half).
    drift: bool,
}

impl Kick {
    /// The half step of a block of particles (the columns cut to the block, all of one
    /// length: one bounds check per particle).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn block(
        self,
        mask: &[u32],
        mass: &[f64],
        radius: &[f64],
        f: &[Vec3],
        torque: &[Vec3],
        x: &mut [Vec3],
        v: &mut [Vec3],
        omega: &mut [Vec3],
    ) {
        let n = mask.len();
        let (mass, radius, f, torque) = (&mass[..n], &radius[..n], &f[..n], &torque[..n]);
        let (x, v, omega) = (&mut x[..n], &mut v[..n], &mut omega[..n]);
        for i in 0..n {
            if mask[i] & self.group_bit == 0 {
                continue;
            }
            let m = mass[i];
            let dtfm = self.dtf / m;
            let fi = f[i];
            let vi = &mut v[i];
            vi.x += dtfm * fi.x;
            vi.y += dtfm * fi.y;
            vi.z += dtfm * fi.z;
            if self.drift {
                let vi = v[i];
                let xi = &mut x[i];
                xi.x += self.dt * vi.x;
                xi.y += self.dt * vi.y;
                xi.z += self.dt * vi.z;
            }
            let r = radius[i];
            let dtirot = self.dtfrot / (r * r * m);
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
