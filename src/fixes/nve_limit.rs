//! `fix ID group nve/limit absolute|radius_ratio XMAX` (fix_nve_limit.html): velocity
//! Verlet for the particles' translation with the displacement per step capped, for starting
//! from overlapping packings whose contact forces would blow particles apart.
//!
//! With `dtf = dt/2` and the speed limit `v_max = XMAX / dt` (`absolute`, XMAX in length
//! units) or `v_max = XMAX R / dt` (`radius_ratio`, XMAX in radii):
//! first half: `v += (dtf/m) f`, then if `|v|^2 > v_max^2`: `v *= sqrt(v_max^2 / |v|^2)`;
//! `x += dt v`; second half: `v += (dtf/m) f` and the same cap. So no particle moves more than
//! XMAX (or XMAX R) in one step.
//!
//! As in LIGGGHTS 3.8 (observed: the angular velocity stays constant under wall torques) the
//! rotation is not integrated: omega keeps its value. The form `nve/limit XMAX` without the
//! limit style is an error, as in LIGGGHTS.
//!
//! Global scalar `f_ID`: the number of capped velocity updates in the current run (two
//! chances per particle and step), reset at each run's start.

use super::FixHeader;
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::fix::{Fix, Stages, StepContext};
use crate::engine::particles::Particles;
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "fix ID group nve/limit absolute|radius_ratio XMAX";

/// How XMAX is measured.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Limit {
    /// A length.
    Absolute(f64),
    /// A multiple of each particle's radius.
    RadiusRatio(f64),
}

/// The capped integrator.
pub struct NveLimit {
    id: String,
    group_bit: u32,
    limit: Limit,
    /// Capped updates in this run.
    count: u64,
}

/// Parses the fix.
pub fn new(_: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    if a.len() == 1 && crate::deck::args::parse_f64(&a.words[0].text).is_some() {
        return Err(a.words[0]
            .error("fix nve/limit needs the limit style before XMAX")
            .hint("write 'nve/limit absolute XMAX' (length) or 'nve/limit radius_ratio XMAX'"));
    }
    a.expect_count(2, 2)?;
    let style = a.choice(0, "limit style", &["absolute", "radius_ratio"])?;
    let xmax = a.positive_f64(1, "XMAX")?;
    Ok(Box::new(NveLimit {
        id: h.id.clone(),
        group_bit: h.group_bit,
        limit: if style == "absolute" {
            Limit::Absolute(xmax)
        } else {
            Limit::RadiusRatio(xmax)
        },
        count: 0,
    }))
}

impl NveLimit {
    /// Half kick with the cap; with `drift`, also the position update after it.
    fn kick(&mut self, ctx: &mut StepContext, drift: bool) {
        let dt = ctx.dt;
        let dtf = 0.5 * dt;
        let p = &mut *ctx.particles;
        for i in 0..p.len() {
            if p.mask[i] & self.group_bit == 0 {
                continue;
            }
            let vlimit = match self.limit {
                Limit::Absolute(x) => x / dt,
                Limit::RadiusRatio(x) => x * p.radius[i] / dt,
            };
            let vlimitsq = vlimit * vlimit;
            let dtfm = dtf / p.mass[i];
            let f = p.f[i];
            let v = &mut p.v[i];
            v.x += dtfm * f.x;
            v.y += dtfm * f.y;
            v.z += dtfm * f.z;
            let vsq = v.x * v.x + v.y * v.y + v.z * v.z;
            if vsq > vlimitsq {
                self.count += 1;
                let scale = (vlimitsq / vsq).sqrt();
                v.x *= scale;
                v.y *= scale;
                v.z *= scale;
            }
            if drift {
                let v = p.v[i];
                let x = &mut p.x[i];
                x.x += dt * v.x;
                x.y += dt * v.y;
                x.z += dt * v.z;
            }
        }
    }
}

impl Fix for NveLimit {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "nve/limit"
    }

    fn stages(&self) -> Stages {
        Stages::INITIAL_INTEGRATE | Stages::FINAL_INTEGRATE
    }

    fn integrates_positions(&self) -> bool {
        true
    }

    fn init(&mut self, _ctx: &mut StepContext) -> Result<(), String> {
        self.count = 0;
        Ok(())
    }

    fn initial_integrate(&mut self, ctx: &mut StepContext) {
        self.kick(ctx, true);
    }

    fn final_integrate(&mut self, ctx: &mut StepContext) {
        self.kick(ctx, false);
    }

    fn scalar(&self, _particles: &Particles) -> Option<f64> {
        Some(self.count as f64)
    }
}
