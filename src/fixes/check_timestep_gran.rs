//! `fix ID group check/timestep/gran NEVERY FR FH [warn yes|no] [error yes|no] [vmax V]`
//! (fix_check_timestep_gran.html; docs/dev/liggghts-behaviour.md section 11): every NEVERY
//! steps (end of step; not at set-up) compares the timestep with the smallest Rayleigh time
//! `t_R` and Hertz time `t_H` of the group's particles ([`crate::engine::stability`] gives
//! the formulas; `Y*` from the pair model, speeds at least V), and the distance particles
//! may travel relative to each other in one step, `v_rel dt` with `v_rel = 2 max|v|`, with
//! the neighbour skin and the smallest radius.
//!
//! With `warn yes` (default) it prints LIGGGHTS's warnings, `%f`-formatted:
//! `time-step is P % of rayleigh time` if `dt/t_R > FR`, `time-step is P % of hertz time` if
//! `dt/t_H > FH`, and the two travel-distance warnings; with `error yes` (default no) the
//! same texts stop the run instead.
//!
//! Global vector `f_ID[1..3]`: `dt/t_R`, `dt/t_H`, `v_rel dt / skin` (dimensionless) of the
//! last check, zero before it.

use super::FixHeader;
use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::deck::numfmt::format_f;
use crate::engine::fix::{Fix, FixState, Stages, StepContext};
use crate::engine::particles::Particles;
use crate::engine::stability::time_scales;
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str =
    "fix ID group check/timestep/gran NEVERY FRACTION_R FRACTION_H [warn yes|no] [error yes|no] [vmax V]";

/// The periodic timestep check.
pub struct CheckTimestepGran {
    id: String,
    group_bit: u32,
    every: i64,
    fraction_rayleigh: f64,
    fraction_hertz: f64,
    warn: bool,
    error: bool,
    vmax: f64,
    /// `dt/t_R`, `dt/t_H`, `v_rel dt / skin` of the last check.
    ratios: [f64; 3],
}

/// Parses the fix.
pub fn new(_: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    let every = a.i64(0, "check interval NEVERY")?;
    if every < 1 {
        return Err(a.words[0].error(format!("NEVERY must be at least 1, found {every}")));
    }
    let fraction_rayleigh = a.positive_f64(1, "Rayleigh-time fraction")?;
    let fraction_hertz = a.positive_f64(2, "Hertz-time fraction")?;
    let (mut warn, mut error, mut vmax) = (true, false, 0.0);
    let mut i = 3;
    while i < a.len() {
        match a.choice(i, "keyword", &["warn", "error", "vmax"])? {
            "warn" => warn = a.yes_no(i + 1, "warn")?,
            "error" => error = a.yes_no(i + 1, "error")?,
            _ => vmax = a.f64(i + 1, "vmax")?,
        }
        i += 2;
    }
    Ok(Box::new(CheckTimestepGran {
        id: h.id.clone(),
        group_bit: h.group_bit,
        every,
        fraction_rayleigh,
        fraction_hertz,
        warn,
        error,
        vmax,
        ratios: [0.0; 3],
    }))
}

impl CheckTimestepGran {
    /// Reports a violated criterion as a warning or an error, as configured.
    fn report(&self, ctx: &mut StepContext, text: String) {
        if self.error {
            ctx.warnings.push(Diagnostic::error(text));
        } else if self.warn {
            ctx.warnings.push(Diagnostic::warning(text));
        }
    }
}

impl Fix for CheckTimestepGran {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "check/timestep/gran"
    }

    fn stages(&self) -> Stages {
        Stages::END_OF_STEP
    }

    fn init(&mut self, ctx: &mut StepContext) -> Result<(), String> {
        let pair = ctx
            .pair
            .ok_or("needs a granular pair style (pair_style gran ...)")?;
        // Checks the materials now rather than at the first check; the speed floor of 1
        // makes the Hertz time (and so the pair model's Young's modulus) part of the check
        // even when nothing moves yet.
        time_scales(
            ctx.particles,
            self.group_bit,
            ctx.properties,
            ctx.ntypes,
            pair,
            self.vmax.max(1.0),
        )
        .map(|_| ())
    }

    fn end_of_step(&mut self, ctx: &mut StepContext) {
        if ctx.step % self.every != 0 {
            return;
        }
        let Some(pair) = ctx.pair else { return };
        let scales = time_scales(
            ctx.particles,
            self.group_bit,
            ctx.properties,
            ctx.ntypes,
            pair,
            self.vmax,
        );
        let Ok(Some(s)) = scales else { return };
        let dt = ctx.dt;
        let travel = s.v_rel * dt;
        self.ratios = [dt / s.rayleigh.0, dt / s.hertz.0, travel / ctx.skin];
        if self.ratios[0] > self.fraction_rayleigh {
            let text = format!(
                "time-step is {} % of rayleigh time",
                format_f(100.0 * self.ratios[0], 6)
            );
            self.report(ctx, text);
        }
        if self.ratios[1] > self.fraction_hertz {
            let text = format!(
                "time-step is {} % of hertz time",
                format_f(100.0 * self.ratios[1], 6)
            );
            self.report(ctx, text);
        }
        if travel > ctx.skin {
            let text = format!(
                "time step too large or skin too small - particles may relatively travel a \
                 distance of {} per time-step, but skin is {}",
                format_f(travel, 6),
                format_f(ctx.skin, 6)
            );
            self.report(ctx, text);
        }
        if travel > s.r_min {
            self.report(
                ctx,
                "time step way too large - particles relativley move further than the minimum \
                 radius in one step"
                    .to_string(),
            );
        }
    }

    fn vector(&self, _particles: &Particles, index: usize) -> Option<f64> {
        (1..=3).contains(&index).then(|| self.ratios[index - 1])
    }

    /// The ratios of the last check, which `f_ID[1..3]` report until the next one.
    fn save_state(&self) -> Option<FixState> {
        let mut s = FixState::new();
        s.put_reals("ratios", self.ratios.to_vec());
        Some(s)
    }

    fn restore_state(&mut self, s: &FixState) -> Result<(), String> {
        self.ratios = s
            .reals("ratios")?
            .try_into()
            .map_err(|_| "'ratios' must hold 3 values".to_string())?;
        Ok(())
    }
}
