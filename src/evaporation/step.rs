//! The per-particle evaporation step: the particle's state and the heat it received in the
//! step in, its new temperature, liquid content, mass and radius out. The fix gathers the
//! inputs from the particle columns and writes the outcome back; nothing here touches them.

use super::dimensionless::reynolds;
use super::film::{Solid, VariableProperties};
use super::hold::{hold, Thermal, Wet};
use super::materials::Material;
use super::rate_step::RateProblem;
use super::sherwood::gunn_out_of_range;
use super::stefan_fuchs::{RateLaw, SurfaceModel};

/// The evaporation model of the fix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Model {
    /// `simple`: evaporation only at tempEvaporate, with all excess heat (decision 13).
    Simple,
    /// `boil` or `Gunn`: the Stefan–Fuchs rate (decision 14).
    Rate {
        /// The rate law.
        law: RateLaw,
        /// Its boiling temperature at the fluid pressure (K), computed once.
        boiling: f64,
    },
}

impl Model {
    /// A rate model for `law`.
    pub fn rate(law: RateLaw) -> Model {
        Model::Rate {
            law,
            boiling: law.boiling_temperature(),
        }
    }
}

/// One particle at the start of the step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParticleState {
    /// Its dry solid (mass, radius).
    pub solid: Solid,
    /// thermalCapacity of its material (energy/(mass temperature)).
    pub heat_capacity: f64,
    /// Temperature (temperature units).
    pub temperature: f64,
    /// surfaceLiquidContent (volume % of the solid volume), >= 0.
    pub liquid_content: f64,
    /// Heat the particle received during the step from conduction, walls and sources
    /// (energy; negative when it lost heat).
    pub heat: f64,
    /// Speed relative to the fluid (length/time; the fluid is at rest without CFD).
    pub speed: f64,
}

/// The particle after the step.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// New temperature.
    pub temperature: f64,
    /// New surfaceLiquidContent (volume % of the solid volume), >= 0.
    pub liquid_content: f64,
    /// Liquid mass evaporated in the step (mass units), >= 0.
    pub evaporated: f64,
    /// Particle mass under `variable_properties` (decision 17).
    pub mass: f64,
    /// Particle radius under `variable_properties` (decision 17).
    pub radius: f64,
    /// The time into the step at which the liquid ran out, if it did in this step (for the
    /// held-temperature models: with the step's heat spread evenly over it).
    pub dried_at: Option<f64>,
    /// Why a correlation was used outside its range (the fix warns once).
    pub warning: Option<String>,
}

/// The evaporation of one fix: model, liquid density and which properties follow the liquid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaporator {
    /// The model.
    pub model: Model,
    /// Density of the liquid (mass/length^3).
    pub liquid_density: f64,
    /// `variable_properties`.
    pub variable: VariableProperties,
}

impl Evaporator {
    /// Advances one particle of `material` by `dt` (> 0): the heat it received is spent on
    /// warming and evaporation as the model says. Energy closes to round-off:
    /// heat = sensible change + latentHeat * evaporated, and liquid never goes negative.
    pub fn step(&self, material: &Material, p: &ParticleState, dt: f64) -> Outcome {
        let rho = self.liquid_density;
        let liquid = p.solid.liquid_mass(p.liquid_content.max(0.0), rho);
        let thermal = Thermal {
            solid: p.solid.mass * p.heat_capacity,
            liquid_heat_capacity: if self.variable.mass {
                material.liquid_heat_capacity
            } else {
                0.0
            },
            latent_heat: material.latent_heat,
        };
        let start = Wet {
            temperature: p.temperature,
            liquid,
        };
        let mut warning = None;
        let (end, evaporated, dried_at) = match self.model {
            Model::Simple => {
                let (end, evaporated) = hold(material.temp_evaporate, &thermal, start, p.heat);
                let dried_at = (liquid > 0.0 && end.liquid == 0.0).then(|| {
                    let c = thermal.capacity(liquid);
                    let needed = thermal.latent_heat * liquid
                        - c * (start.temperature - material.temp_evaporate);
                    if needed <= 0.0 {
                        0.0
                    } else {
                        (dt * needed / p.heat).min(dt)
                    }
                });
                (end, evaporated, dried_at)
            }
            Model::Rate { law, boiling } => {
                let t_boil = boiling.min(material.temp_evaporate);
                let (flashed, first) = if start.temperature >= t_boil {
                    hold(t_boil, &thermal, start, 0.0)
                } else {
                    (start, 0.0)
                };
                let diameter = |liquid: f64| 2.0 * p.solid.wet(liquid, rho, self.variable).1;
                if let SurfaceModel::Gunn { void_fraction, .. } = law.surface {
                    let re = reynolds(diameter(liquid), p.speed, law.fluid.viscosity);
                    warning = gunn_out_of_range(re, void_fraction);
                }
                let problem = RateProblem {
                    law: &law,
                    t_boil,
                    thermal: &thermal,
                    heat_rate: p.heat / dt,
                    speed: p.speed,
                    diameter,
                };
                let (end, rest, dried_at) = problem.integrate(flashed, dt);
                let dried_at = if liquid > 0.0 && flashed.liquid == 0.0 {
                    Some(0.0)
                } else {
                    dried_at
                };
                (end, first + rest, dried_at)
            }
        };
        let liquid_content = if evaporated == 0.0 {
            p.liquid_content.max(0.0)
        } else if end.liquid > 0.0 {
            p.solid.content(end.liquid, rho)
        } else {
            0.0
        };
        let (mass, radius) = p.solid.wet(end.liquid, rho, self.variable);
        Outcome {
            temperature: end.temperature,
            liquid_content,
            evaporated,
            mass,
            radius,
            dried_at,
            warning,
        }
    }
}
