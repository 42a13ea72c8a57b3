//! Evaporation of the liquid film particles carry (`fix liquidtransport/evaporation`,
//! ../shared/spec/liquidtransport_evaporation.txt with the project's decisions in
//! ../shared/spec/evaporation_decisions.md; user documentation in docs/evaporation.md).
//!
//! Everything here is pure physics over plain numbers, so that the fix only gathers each
//! particle's state, calls [`step::Evaporator::step`] and writes the outcome back:
//!
//! * [`dimensionless`]: the diffusion coefficient D(T_p, p_f), Re and Sc;
//! * [`sherwood`]: the Frössling and Gunn Sherwood numbers (decisions 1-4);
//! * [`saturation`]: saturation pressure laws (IAPWS-IF97 for water, Antoine) and the
//!   saturated vapour density (decisions 6, 7);
//! * [`stefan_fuchs`]: the evaporation rate (decisions 5, 8-11);
//! * [`film`]: surface liquid content (volume % of the solid) <-> liquid mass, and the
//!   particle's mass and radius under `variable_properties` (decision 17);
//! * [`hold`]: the `simple` model, evaporation at a held temperature (decisions 13, 15);
//! * [`rate_step`]: the `boil` and `Gunn` update, m c dT/dt = Q - L mdot (decisions 14, 15);
//! * [`step`]: the per-particle step both models share;
//! * [`species`]: liquid species (name, density, molar mass, saturation law);
//! * [`materials`]: the per-material latentHeat, tempEvaporate, liquidHeatCapacity;
//! * [`config`]: the fix's keywords, parsed and validated.
//!
//! The correlations (D, the saturation laws) are in SI units: the rate-based models need
//! `units si`; the `simple` model works in any unit system.

pub mod config;
#[cfg(test)]
mod config_tests;
pub mod dimensionless;
pub mod film;
pub mod hold;
pub mod materials;
pub mod rate_step;
pub mod saturation;
pub mod sherwood;
pub mod solve;
pub mod species;
pub mod stefan_fuchs;
pub mod step;
#[cfg(test)]
mod step_tests;

/// `x^e` for x >= 0 with powers of zero (and of negative round-off) equal to zero
/// (decision 3), so that Re = 0 contributes exactly nothing.
pub fn power(x: f64, e: f64) -> f64 {
    if x > 0.0 {
        x.powf(e)
    } else {
        0.0
    }
}
