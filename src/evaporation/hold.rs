//! Evaporation at a held temperature: the `simple` model (decision 13), and the boiling
//! regime of `boil` and `Gunn` (decision 8), exact for any heat input (decision 15).

/// What a particle's temperature and film are during the update (liquid as mass).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wet {
    /// Temperature (temperature units).
    pub temperature: f64,
    /// Liquid mass (mass units), >= 0.
    pub liquid: f64,
}

/// The thermal side of a particle: thermal mass and latent heat.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Thermal {
    /// Thermal mass of the solid, m_s c_s (energy/temperature) (decision 12).
    pub solid: f64,
    /// Heat capacity per liquid mass counted in the thermal mass (energy/(mass temperature)):
    /// the liquidHeatCapacity with `variable_properties` including mass, else 0 (decision 12).
    pub liquid_heat_capacity: f64,
    /// latentHeat L (energy/mass), > 0.
    pub latent_heat: f64,
}

impl Thermal {
    /// Thermal mass C = m_s c_s + m_l c_l of a particle carrying `liquid` (energy/temperature).
    pub fn capacity(&self, liquid: f64) -> f64 {
        self.solid + self.liquid_heat_capacity * liquid
    }
}

/// Gives a particle the heat `heat` (energy; negative: it loses heat) with its temperature
/// held at `t_hold` while it is wet and would otherwise exceed it (decision 13):
///
/// * the heat above `t_hold`, E = C (T - t_hold) + heat, is what evaporation may use; if it is
///   negative the particle only changes temperature, T + heat / C;
/// * otherwise min(E / L, m_l) evaporates; while liquid is left the temperature is `t_hold`;
///   if the liquid runs out, the remaining E - L m_l heats the dry particle (decision 15: only
///   the heat drying needs is spent).
///
/// The thermal mass is the one before the step (the sensible heat is released before the
/// liquid it includes evaporates). Energy closes: C (T' - T) + L dm = heat, with C taken at
/// the liquid present before and after drying. Returns the new state and the evaporated mass.
pub fn hold(t_hold: f64, thermal: &Thermal, state: Wet, heat: f64) -> (Wet, f64) {
    let c = thermal.capacity(state.liquid);
    let excess = c * (state.temperature - t_hold) + heat;
    if state.liquid <= 0.0 || excess < 0.0 {
        let wet = Wet {
            temperature: state.temperature + heat / c,
            liquid: state.liquid,
        };
        return (wet, 0.0);
    }
    let wanted = excess / thermal.latent_heat;
    if wanted < state.liquid {
        let wet = Wet {
            temperature: t_hold,
            liquid: state.liquid - wanted,
        };
        (wet, wanted)
    } else {
        let rest = excess - thermal.latent_heat * state.liquid;
        let wet = Wet {
            temperature: t_hold + rest / thermal.capacity(0.0),
            liquid: 0.0,
        };
        (wet, state.liquid)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const THERMAL: Thermal = Thermal {
        solid: 2.0,
        liquid_heat_capacity: 0.0,
        latent_heat: 10.0,
    };

    fn wet(t: f64, liquid: f64) -> Wet {
        Wet {
            temperature: t,
            liquid,
        }
    }

    /// Below the evaporation temperature heat only warms; reaching it, the rest evaporates;
    /// at it (inclusive) all heat evaporates; energy closes exactly in each case.
    #[test]
    fn heating_up_to_and_at_the_held_temperature() {
        assert_eq!(
            hold(373.0, &THERMAL, wet(300.0, 1.0), 10.0),
            (wet(305.0, 1.0), 0.0)
        );
        // 146 to reach 373, 4 left: 0.4 evaporates.
        let (w, dm) = hold(373.0, &THERMAL, wet(300.0, 1.0), 150.0);
        assert_eq!(w.temperature, 373.0);
        assert!((dm - 0.4).abs() < 1e-15 && (w.liquid - 0.6).abs() < 1e-15);
        let (w, dm) = hold(373.0, &THERMAL, wet(373.0, 1.0), 0.0);
        assert_eq!((w, dm), (wet(373.0, 1.0), 0.0));
        let (w, dm) = hold(373.0, &THERMAL, wet(373.0, 1.0), 5.0);
        assert_eq!((w.temperature, dm), (373.0, 0.5));
    }

    /// A particle that starts above the held temperature evaporates its excess at once; one
    /// that gets far more heat than drying needs dries and heats with the rest only.
    #[test]
    fn excess_and_drying_out() {
        let (w, dm) = hold(373.0, &THERMAL, wet(375.0, 1.0), 0.0);
        assert_eq!((w.temperature, dm), (373.0, 0.4));
        // 1e6 J: 10 J dry it, the rest warms 2 J/K by 499995 K from 373.
        let (w, dm) = hold(373.0, &THERMAL, wet(373.0, 1.0), 1e6);
        assert_eq!((w.liquid, dm), (0.0, 1.0));
        assert!((w.temperature - (373.0 + 499_995.0)).abs() < 1e-9);
        // Dry particles just change temperature, also cooling through the held one.
        assert_eq!(
            hold(373.0, &THERMAL, wet(380.0, 0.0), -20.0),
            (wet(370.0, 0.0), 0.0)
        );
        assert_eq!(
            hold(373.0, &THERMAL, wet(380.0, 1.0), -20.0),
            (wet(370.0, 1.0), 0.0)
        );
    }

    /// With the liquid in the thermal mass (variable mass) the excess uses the wet capacity
    /// and the rest after drying the dry one.
    #[test]
    fn liquid_in_the_thermal_mass() {
        let t = Thermal {
            liquid_heat_capacity: 4.0,
            ..THERMAL
        };
        // C = 2 + 4 = 6 J/K; 1 K excess = 6 J -> 0.6 evaporates.
        let (w, dm) = hold(373.0, &t, wet(374.0, 1.0), 0.0);
        assert_eq!(w.temperature, 373.0);
        assert!((dm - 0.6).abs() < 1e-15);
        // 6 + 20 = 26 J: 10 J dry it, 16 J warm 2 J/K by 8 K.
        let (w, _) = hold(373.0, &t, wet(374.0, 1.0), 20.0);
        assert!((w.temperature - 381.0).abs() < 1e-12);
    }
}
