//! The implicit fix `liquidtransfer` (style `transportequation/scalar`) that a liquid-bridge
//! model creates, as LIGGGHTS does: it runs [`LiquidTransport`] on all particles with
//! LIGGGHTS's stages (fluxes cleared in `initial_integrate`, content updated in
//! `final_integrate`), fills the initial content, and reports negative
//! liquid content. `f_liquidtransfer` is `Σ c_i` (%, LIGGGHTS's scalar);
//! `f_liquidtransfer[1]` is `Σ c_i V_i` (% m³), the conserved liquid volume.

use super::transport::LiquidTransport;
use super::{fill_initial, LIQUID_CONTENT, TRANSFER_FIX_ID};
use crate::deck::diagnostic::Diagnostic;
use crate::engine::fix::{Fix, FixState, Stages, StepContext};
use crate::engine::particles::Particles;

/// The implicit liquid transport fix.
pub struct LiquidTransfer {
    transport: LiquidTransport,
    /// `surfaceLiquidContentInitial` (%), once known.
    initial: Option<f64>,
}

impl LiquidTransfer {
    /// The fix; the particles' content is `initial` if it was known at creation.
    pub fn new(initial: Option<f64>) -> Self {
        LiquidTransfer {
            transport: LiquidTransport { group_bit: 1 },
            initial,
        }
    }
}

impl Fix for LiquidTransfer {
    fn id(&self) -> &str {
        TRANSFER_FIX_ID
    }

    fn style(&self) -> &'static str {
        "transportequation/scalar"
    }

    fn stages(&self) -> Stages {
        Stages::INITIAL_INTEGRATE | Stages::FINAL_INTEGRATE
    }

    /// Its halves clear the liquid fluxes and advance the contents from them, reading the
    /// masks, which no integrator writes.
    fn commutes_with_integration(&self) -> bool {
        true
    }

    /// At the first run: the initial content (required by the bridge models) fills every
    /// particle if it was not known when the pair style was defined ([`fill_initial`]).
    fn init(&mut self, ctx: &mut StepContext) -> Result<(), String> {
        if self.initial.is_none() {
            self.initial = Some(fill_initial(ctx, "the liquid bridge model")?);
        }
        Ok(())
    }

    fn initial_integrate(&mut self, ctx: &mut StepContext) {
        self.transport.clear_fluxes(ctx.particles);
    }

    fn final_integrate(&mut self, ctx: &mut StepContext) {
        let negative = self.transport.advance(ctx.particles, ctx.dt);
        if let Some(&i) = negative.first() {
            let p = &ctx.particles;
            let c = p.properties.get(LIQUID_CONTENT).expect("advanced").values[i];
            let others = match negative.len() {
                1 => String::new(),
                n => format!(" (and {} other particle(s))", n - 1),
            };
            ctx.warnings.push(
                Diagnostic::warning(format!(
                    "particle {} has a negative surfaceLiquidContent {c} % at step {}{others}",
                    p.id[i], ctx.step
                ))
                .hint("more liquid left the particle than it carried: check liquidSource and the time step"),
            );
        }
    }

    fn scalar(&self, particles: &Particles) -> Option<f64> {
        Some(LiquidTransport::total_content(particles))
    }

    /// Whether (and with what) the initial content was filled in: a restarted run must not
    /// fill it again over the restored contents. (The contents, fluxes and sources are
    /// particle columns, stored with the particles.)
    fn save_state(&self) -> Option<FixState> {
        let mut s = FixState::new();
        s.put_reals("initial", self.initial.into_iter().collect());
        Some(s)
    }

    fn restore_state(&mut self, s: &FixState) -> Result<(), String> {
        self.initial = match s.reals("initial")? {
            [] => None,
            [c] => Some(*c),
            more => return Err(format!("'initial' holds {} values", more.len())),
        };
        Ok(())
    }

    fn vector(&self, particles: &Particles, index: usize) -> Option<f64> {
        (index == 1).then(|| LiquidTransport::total_volume(particles))
    }
}
