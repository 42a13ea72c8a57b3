//! The `boil` and `Gunn` update over one time step (decisions 8, 14, 15):
//!
//! C dT/dt = Qdot - L mdot(T, d),  dm_l/dt = -mdot(T, d),
//!
//! with C the thermal mass, Qdot = Q / dt the heat the particle receives during the step
//! (conduction, walls, sources; constant over the step), L the latent heat and mdot the
//! Stefan–Fuchs rate ([`RateLaw::rate`]). The liquid's sensible heat leaves with the vapour,
//! so the same equation holds when the liquid counts in C.
//!
//! The system is stiff (small particles relax to their wet-bulb temperature in far less than
//! a DEM step) and the rate is unbounded at the boiling point, so it is integrated with
//! backward Euler in sub-steps: L-stable and monotone, so it never overshoots the boiling
//! point or the wet-bulb temperature for any step. A sub-step whose temperature changes by
//! more than [`MAX_TEMPERATURE_CHANGE`] or that evaporates more than
//! [`MAX_LIQUID_FRACTION`] of the step's liquid is halved; in a DEM step (far shorter
//! than the drying time) there is one sub-step, of first order in dt. Each sub-step closes
//! the energy balance exactly: C (T' - T) + L dm = Qdot h.
//!
//! The temperature never exceeds the boiling temperature T_b while the particle is wet: at
//! T_b either the rate is infinite (X_s = 1) and the particle settles just below it, or
//! (tempEvaporate below the saturation point) it is held there and the excess heat
//! evaporates liquid as in `simple`. A sub-step in which the liquid runs out finds the time
//! it dries and gives the rest of the sub-step's heat to the dry particle.

use super::hold::{Thermal, Wet};
use super::solve::{increasing_root, increasing_root_within};
use super::stefan_fuchs::RateLaw;

/// Largest temperature change of one sub-step (temperature units) before it is halved.
pub const MAX_TEMPERATURE_CHANGE: f64 = 1.0;
/// Largest fraction of the step's initial liquid one sub-step may evaporate before it is
/// halved.
pub const MAX_LIQUID_FRACTION: f64 = 0.2;
/// Sub-steps are not halved below this fraction of the step (then accepted as they are).
const MIN_SUBSTEP: f64 = 1e-12;
/// Relative tolerance of the implicit solves.
const TOLERANCE: f64 = 1e-13;
/// Tolerance of the implicit solve's energy residual, relative to the heat received plus
/// the latent heat of evaporation at the start temperature (the balance itself closes
/// exactly whatever the root's accuracy: the temperature follows from the evaporated mass).
const ENERGY_TOLERANCE: f64 = 1e-12;

/// One particle over one step, as the rate models see it.
pub struct RateProblem<'a, D: Fn(f64) -> f64> {
    /// The rate law.
    pub law: &'a RateLaw,
    /// The temperature the wet particle does not exceed: min(tempEvaporate, boiling point).
    pub t_boil: f64,
    /// Thermal mass and latent heat.
    pub thermal: &'a Thermal,
    /// Heat received per time, Qdot (energy/time).
    pub heat_rate: f64,
    /// Speed relative to the fluid (m/s).
    pub speed: f64,
    /// Diameter (m) of the particle carrying a given liquid mass.
    pub diameter: D,
}

/// The result of one sub-step.
struct SubStep {
    state: Wet,
    evaporated: f64,
    /// Temperature change while the particle was wet (what the step-size control limits).
    wet_change: f64,
    /// When the liquid ran out, as time into the sub-step.
    dried_after: Option<f64>,
}

impl<D: Fn(f64) -> f64> RateProblem<'_, D> {
    /// The state after `dt` from `state` (temperature below or at `t_boil` when wet), the
    /// evaporated mass, and the time into the step at which the liquid ran out, if it did.
    pub fn integrate(&self, mut state: Wet, dt: f64) -> (Wet, f64, Option<f64>) {
        let budget = MAX_LIQUID_FRACTION * state.liquid;
        let mut evaporated = 0.0;
        let mut elapsed = 0.0;
        let mut h = dt;
        let mut dried_at = None;
        while elapsed < dt && state.liquid > 0.0 {
            h = h.min(dt - elapsed);
            let sub = self.substep(state, h);
            let too_big = sub.wet_change.abs() > MAX_TEMPERATURE_CHANGE || sub.evaporated > budget;
            if too_big && h > MIN_SUBSTEP * dt {
                h *= 0.5;
                continue;
            }
            state = sub.state;
            evaporated += sub.evaporated;
            dried_at = sub.dried_after.map(|tau| elapsed + tau);
            elapsed += h;
            h *= 2.0;
        }
        if elapsed < dt {
            state.temperature += self.heat_rate * (dt - elapsed) / self.thermal.capacity(0.0);
        }
        (state, evaporated, dried_at)
    }

    /// Backward Euler over `h`: C (T' - T) = Qdot h - L h mdot(T'), with C and the diameter
    /// at the sub-step's start.
    fn substep(&self, state: Wet, h: f64) -> SubStep {
        let c = self.thermal.capacity(state.liquid);
        let d = (self.diameter)(state.liquid);
        let latent = self.thermal.latent_heat;
        let heat = self.heat_rate * h;
        // The last rate the residual evaluated, so that the root's rate is not recomputed.
        let last = std::cell::Cell::new((f64::NAN, 0.0));
        let residual = |t: f64| {
            let rate = if t <= self.t_boil {
                self.law.rate(t, d, self.speed)
            } else {
                f64::INFINITY
            };
            last.set((t, rate));
            c * (t - state.temperature) - heat + latent * h * rate
        };
        // Held at t_boil (heat-limited) if even the rate there does not use all the heat;
        // that needs the rate at t_boil only when the heat could take the particle there.
        let held_at_boil = || {
            let rate_at_boil = self.law.rate(self.t_boil, d, self.speed);
            c * (self.t_boil - state.temperature) - heat + latent * h * rate_at_boil <= 0.0
        };
        let r0 = residual(state.temperature);
        let bracket = if r0 <= 0.0 {
            let hi = state.temperature - r0 / c;
            if hi >= self.t_boil && held_at_boil() {
                None
            } else {
                Some((state.temperature, hi.min(self.t_boil)))
            }
        } else if r0.is_finite() {
            Some((state.temperature - r0 / c, state.temperature))
        } else if held_at_boil() {
            None
        } else {
            Some((0.0, state.temperature))
        };
        let wanted = match bracket {
            None => ((heat - c * (self.t_boil - state.temperature)) / latent).max(0.0),
            Some((lo, hi)) => {
                // The residual is an energy; heat and L h mdot(T) are its natural scale, and
                // it cannot resolve less than C times a few ulps of the temperature.
                let f_tol = ENERGY_TOLERANCE * (heat.abs() + (r0 + heat).abs())
                    + 8.0 * f64::EPSILON * c * state.temperature.abs();
                let root = increasing_root_within(residual, lo, hi, TOLERANCE, f_tol);
                let rate = match last.get() {
                    (t, rate) if t == root => rate,
                    _ => self.law.rate(root, d, self.speed),
                };
                h * rate
            }
        };
        if wanted < state.liquid {
            let temperature = (state.temperature + (heat - latent * wanted) / c).min(self.t_boil);
            return SubStep {
                state: Wet {
                    temperature,
                    liquid: state.liquid - wanted,
                },
                evaporated: wanted,
                wet_change: temperature - state.temperature,
                dried_after: None,
            };
        }
        self.dry_out(state, h, c, d)
    }

    /// The sub-step of length `h` in which all liquid evaporates: the drying time tau solves
    /// tau mdot(T(tau)) = m_l with T(tau) = T + (Qdot tau - L m_l) / C (backward Euler over
    /// tau, ending dry), where reaching t_boil counts as dry at once (heat-limited); the heat
    /// of the remaining h - tau warms the dry particle.
    fn dry_out(&self, state: Wet, h: f64, c: f64, d: f64) -> SubStep {
        let latent = self.thermal.latent_heat;
        let temperature_at =
            |tau: f64| state.temperature + (self.heat_rate * tau - latent * state.liquid) / c;
        let shortfall = |tau: f64| {
            let t = temperature_at(tau);
            if t >= self.t_boil {
                f64::INFINITY
            } else {
                tau * self.law.rate(t, d, self.speed) - state.liquid
            }
        };
        let tau = increasing_root(shortfall, 0.0, h, TOLERANCE);
        let dried = temperature_at(tau).min(self.t_boil);
        SubStep {
            state: Wet {
                temperature: dried + self.heat_rate * (h - tau) / self.thermal.capacity(0.0),
                liquid: 0.0,
            },
            evaporated: state.liquid,
            wet_change: dried - state.temperature,
            dried_after: Some(tau),
        }
    }
}
