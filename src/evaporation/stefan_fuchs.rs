//! The evaporation rate of the `boil` and `Gunn` models: the Stefan–Fuchs equation
//! (specification), mdot = rho_s A (Sh D / d_p) ln(1 + (X_s - X_inf) / (1 - X_s)), SI units.
//!
//! Decisions (../shared/spec/evaporation_decisions.md):
//! * 5: X are vapour mole fractions; X_s = p_sat(T_p) / p_f, X_inf = 0 unless the
//!   `fluid_vapour_fraction` keyword sets it;
//! * 8: the log term is written ln((1 - X_inf) / (1 - X_s)), which equals the
//!   specification's; at X_s >= 1 the particle boils and the rate is limited by heat, which
//!   the step update handles ([`RateLaw::boiling_temperature`]);
//! * 9: A is the cross-section pi d_p^2 / 4, as the specification states (a factor 4 below
//!   the particle's surface);
//! * 10: u is the particle's speed (the fluid is at rest without CFD);
//! * 11: no condensation: a far field wetter than the surface gives rate 0.

use super::dimensionless::{diffusion_coefficient, reynolds, schmidt};
use super::saturation::{vapour_density, SaturationLaw};
use super::sherwood::{frossling, gunn};

/// Which Sherwood correlation and surface vapour density a model uses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SurfaceModel {
    /// `boil`: Frössling's Sherwood number and a fixed surface vapour density
    /// (`surface_fluid_density`, kg/m^3).
    Boil {
        /// rho_s (kg/m^3).
        surface_density: f64,
    },
    /// `Gunn`: Gunn's Sherwood number at fluid volume fraction `void_fraction` (1 without
    /// CFD), and rho_s = M p_sat(T_p) / (R T_p) with the liquid's molar mass.
    Gunn {
        /// M (kg/mol).
        molar_mass: f64,
        /// phi (-).
        void_fraction: f64,
    },
}

/// The surrounding fluid (without CFD: global values from the fix's keywords).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fluid {
    /// Kinematic viscosity nu (m^2/s).
    pub viscosity: f64,
    /// Pressure p_f (Pa).
    pub pressure: f64,
    /// Far-field vapour mole fraction X_inf (-), 0 <= X_inf < 1.
    pub vapour_fraction: f64,
}

/// Everything the Stefan–Fuchs rate of one liquid in one fluid depends on besides the
/// particle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RateLaw {
    /// Sherwood correlation and surface density.
    pub surface: SurfaceModel,
    /// The fluid.
    pub fluid: Fluid,
    /// The liquid's saturation pressure.
    pub saturation: SaturationLaw,
}

impl RateLaw {
    /// The particle temperature (K) at which X_s = p_sat(T) / p_f reaches 1: the boiling
    /// point at the fluid pressure. At and above it [`RateLaw::rate`] is infinite.
    pub fn boiling_temperature(&self) -> f64 {
        self.saturation.temperature(self.fluid.pressure)
    }

    /// The Sherwood number of a particle of diameter `d` (m) moving at `speed` (m/s) at
    /// temperature `t` (K).
    pub fn sherwood(&self, t: f64, d: f64, speed: f64) -> f64 {
        self.sherwood_with(diffusion_coefficient(t, self.fluid.pressure), d, speed)
    }

    /// The Sherwood number for the diffusion coefficient `diffusion` (m^2/s).
    fn sherwood_with(&self, diffusion: f64, d: f64, speed: f64) -> f64 {
        let re = reynolds(d, speed, self.fluid.viscosity);
        let sc = schmidt(self.fluid.viscosity, diffusion);
        match self.surface {
            SurfaceModel::Boil { .. } => frossling(re, sc),
            SurfaceModel::Gunn { void_fraction, .. } => gunn(re, sc, void_fraction),
        }
    }

    /// The evaporation rate (kg/s) of a particle of diameter `d` (m) moving at `speed` (m/s)
    /// at temperature `t` (K): rho_s (pi d^2 / 4) (Sh D / d) ln((1 - X_inf) / (1 - X_s)).
    /// Zero at t <= 0 and where X_s <= X_inf (decision 11); +infinity where X_s >= 1 (the
    /// particle boils, decision 8: callers hold the temperature below the boiling point).
    pub fn rate(&self, t: f64, d: f64, speed: f64) -> f64 {
        if t.is_nan() || t <= 0.0 || d.is_nan() || d <= 0.0 {
            return 0.0;
        }
        let p_sat = self.saturation.pressure(t);
        let x_s = p_sat / self.fluid.pressure;
        if x_s >= 1.0 {
            return f64::INFINITY;
        }
        if x_s <= self.fluid.vapour_fraction {
            return 0.0;
        }
        let rho_s = match self.surface {
            SurfaceModel::Boil { surface_density } => surface_density,
            SurfaceModel::Gunn { molar_mass, .. } => vapour_density(molar_mass, p_sat, t),
        };
        let log_term = ((1.0 - self.fluid.vapour_fraction) / (1.0 - x_s)).ln();
        let diffusion = diffusion_coefficient(t, self.fluid.pressure);
        let area = std::f64::consts::PI * d * d / 4.0;
        rho_s * area * self.sherwood_with(diffusion, d, speed) * diffusion / d * log_term
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Air at rest at one atmosphere around water, with the `Gunn` surface model.
    pub(crate) fn gunn_in_air() -> RateLaw {
        RateLaw {
            surface: SurfaceModel::Gunn {
                molar_mass: 0.01801528,
                void_fraction: 1.0,
            },
            fluid: Fluid {
                viscosity: 1.5e-5,
                pressure: 101325.0,
                vapour_fraction: 0.0,
            },
            saturation: SaturationLaw::Water,
        }
    }

    /// A 1 mm water-wet particle at rest at 303.15 K in dry air (Gunn, Sh = 2), worked
    /// independently (Python, docs/dev/verify/evaporation.py): p_sat = 4246.69 Pa,
    /// X_s = 0.0419116, ln(1/(1-X_s)) = 0.0428152, rho_s = 0.0303529 kg/m^3,
    /// D = 2.381065/101325 (303.15/273.15)^1.81 = 2.83771e-5 m^2/s,
    /// mdot = rho_s (pi d / 4) Sh D ln = 5.79277e-11 kg/s; to 1e-5 relative (digits kept).
    #[test]
    fn rate_of_a_particle_at_rest() {
        let law = gunn_in_air();
        let mdot = law.rate(303.15, 1e-3, 0.0);
        assert!((mdot / 5.79277e-11 - 1.0).abs() < 1e-5, "{mdot}");
        // Frössling (boil) at Re = 0 is also Sh = 2: the same rate with rho_s given.
        let boil = RateLaw {
            surface: SurfaceModel::Boil {
                surface_density: 0.030352862,
            },
            ..law
        };
        assert!((boil.rate(303.15, 1e-3, 0.0) / mdot - 1.0).abs() < 1e-8);
    }

    /// Boiling (X_s >= 1) is infinite, not NaN; a wet far field stops evaporation; the cold
    /// and degenerate cases are zero.
    #[test]
    fn limits() {
        let law = gunn_in_air();
        let tb = law.boiling_temperature();
        assert!((tb - 373.1243).abs() < 1e-4);
        assert_eq!(law.rate(tb + 1e-6, 1e-3, 0.0), f64::INFINITY);
        assert_eq!(law.rate(500.0, 1e-3, 1.0), f64::INFINITY);
        assert!(law.rate(tb - 1e-3, 1e-3, 0.0).is_finite());
        let humid = RateLaw {
            fluid: Fluid {
                vapour_fraction: 0.05,
                ..law.fluid
            },
            ..law
        };
        assert_eq!(humid.rate(303.15, 1e-3, 0.0), 0.0);
        assert!(humid.rate(320.0, 1e-3, 0.0) > 0.0);
        assert_eq!(law.rate(0.0, 1e-3, 0.0), 0.0);
        assert_eq!(law.rate(300.0, 0.0, 0.0), 0.0);
    }
}
