//! Liquid carried by the particles: the per-particle film (`surfaceLiquidContent`), the
//! fluxes the liquid bridges report (`liquidFlux`) and user sources (`liquidSource`), and
//! the transport step that updates the film from them (docs/liquid-bridges.md).
//!
//! * [`transport::LiquidTransport`] is the step itself: `c_i += (flux_i + source_i) Δt`,
//!   with the conservation sums and the negative-content check. It knows nothing of fixes
//!   or bridges, so `fix liquidtransport/evaporation` can run it inside its own step.
//! * [`transfer_fix::LiquidTransfer`] is the fix `liquidtransfer` a liquid-bridge model
//!   creates implicitly (LIGGGHTS's `fix liquidtransfer all transportequation/scalar`):
//!   it clears the fluxes in `initial_integrate` and applies the step in
//!   `final_integrate`, the stages LIGGGHTS uses (so `f_liquidFlux` is non-zero only in the
//!   output of the step a bridge breaks).
//! * [`attach`] is what `pair_style gran ... cohesion easo|washino/...` calls: it creates
//!   the three columns (so `set ... property/atom` works right after the pair style) and
//!   the implicit fix, unless a fix with the ID `liquidtransfer` already exists. A fix that
//!   owns the liquid itself (evaporation) should take that ID or remove the implicit fix and
//!   run [`transport::LiquidTransport`] in its own stages.

pub mod transfer_fix;
pub mod transport;

use crate::deck::diagnostic::Diagnostic;
use crate::engine::fix::StepContext;
use crate::engine::Simulation;

/// The style name of `fix liquidtransport/evaporation`: a fix of this style owns the liquid
/// (runs the transport itself), so no implicit transport fix is created beside it.
pub const EVAPORATION_STYLE: &str = "liquidtransport/evaporation";

/// Liquid content per particle, volume % of the solid volume (see
/// `crate::contact::cohesion::liquid_bridge` for how the bridge laws read it).
pub const LIQUID_CONTENT: &str = "surfaceLiquidContent";
/// Liquid flux per particle from the bridges (%/s), cleared every step.
pub const LIQUID_FLUX: &str = "liquidFlux";
/// Liquid source per particle (%/s), set by the user (`set ... property/atom`), kept.
pub const LIQUID_SOURCE: &str = "liquidSource";
/// The `fix property/global` scalar holding the initial content (%).
pub const INITIAL_CONTENT: &str = "surfaceLiquidContentInitial";
/// The ID of the implicit transport fix (LIGGGHTS's `equation_id liquidtransfer`).
pub const TRANSFER_FIX_ID: &str = "liquidtransfer";

/// Creates the liquid columns and the implicit `liquidtransfer` fix if no fix with that ID
/// exists yet. The columns start at `surfaceLiquidContentInitial` if it is defined now,
/// otherwise the fix fills them at the first run's set-up.
pub fn attach(sim: &mut Simulation) {
    if sim
        .fixes
        .iter()
        .any(|f| f.id() == TRANSFER_FIX_ID || f.style() == EVAPORATION_STYLE)
    {
        return;
    }
    let initial = sim
        .global_properties
        .scalar(INITIAL_CONTENT, "the liquid transport")
        .ok();
    transport::LiquidTransport::create_columns(&mut sim.particles, initial.unwrap_or(0.0));
    sim.fixes
        .push(Box::new(transfer_fix::LiquidTransfer::new(initial)));
}

/// At a fix's first run, when `surfaceLiquidContentInitial` was not defined at its creation:
/// fills every particle's content (and the content new particles get) with it, warning if
/// contents set before would be replaced. An error names the property and the line that
/// defines it if it is still missing.
pub fn fill_initial(ctx: &mut StepContext, needed_by: &str) -> Result<f64, String> {
    let initial = ctx
        .properties
        .scalar(INITIAL_CONTENT, needed_by)
        .map_err(|e| e.to_string())?;
    let p = &mut *ctx.particles;
    transport::LiquidTransport::create_columns(p, initial);
    let column = p.properties.get_mut(LIQUID_CONTENT).expect("created above");
    if column.values.iter().any(|&c| c != 0.0) {
        ctx.warnings.push(Diagnostic::warning(format!(
            "surfaceLiquidContent values set before {INITIAL_CONTENT} was defined are \
             replaced by {INITIAL_CONTENT} = {initial}"
        )).hint(format!(
            "define fix ... property/global {INITIAL_CONTENT} before the pair style, or set the contents after 'run 0'"
        )));
    }
    column.values.fill(initial);
    column.defaults.fill(initial);
    Ok(initial)
}
