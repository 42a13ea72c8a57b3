//! The liquid film: surface liquid content (volume % of the solid particle's volume, the
//! specification's `surfaceLiquidContent`) against liquid mass, and what `variable_properties`
//! makes of the particle's mass and radius (decision 17).

use crate::engine::particles::sphere_volume;

/// Which particle properties follow the liquid (`variable_properties {}`, `{mass}`,
/// `{size}`, `{mass,size}`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct VariableProperties {
    /// The particle's mass is solid mass + liquid mass.
    pub mass: bool,
    /// The particle's radius is that of a sphere of the solid volume plus the liquid volume.
    pub size: bool,
}

/// The dry solid of a particle, which evaporation never changes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solid {
    /// Mass of the solid (mass units).
    pub mass: f64,
    /// Radius of the solid sphere (length units).
    pub radius: f64,
}

impl Solid {
    /// The solid (core + pore) volume, 4/3 pi r^3.
    pub fn volume(&self) -> f64 {
        sphere_volume(self.radius)
    }

    /// Liquid mass (mass units) of a film of `content` volume % of the solid volume:
    /// m_l = rho_l V_s content / 100, liquid density rho_l (mass/volume).
    pub fn liquid_mass(&self, content: f64, liquid_density: f64) -> f64 {
        liquid_density * self.volume() * content / 100.0
    }

    /// The content (volume % of the solid volume) of a film of `liquid_mass`:
    /// 100 m_l / (rho_l V_s).
    pub fn content(&self, liquid_mass: f64, liquid_density: f64) -> f64 {
        100.0 * liquid_mass / (liquid_density * self.volume())
    }

    /// The particle's mass and radius carrying `liquid_mass` (decision 17): with `mass`,
    /// m = m_s + m_l, else m_s; with `size`, r = (r_s^3 + 3 V_l / (4 pi))^(1/3) (the sphere of
    /// V_s + V_l), else r_s.
    pub fn wet(
        &self,
        liquid_mass: f64,
        liquid_density: f64,
        variable: VariableProperties,
    ) -> (f64, f64) {
        let mass = if variable.mass {
            self.mass + liquid_mass
        } else {
            self.mass
        };
        let radius = if variable.size {
            let liquid_volume = liquid_mass / liquid_density;
            (self.radius.powi(3) + liquid_volume * 3.0 / (4.0 * std::f64::consts::PI)).cbrt()
        } else {
            self.radius
        };
        (mass, radius)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn content_and_mass_convert_both_ways() {
        // A 1 mm sphere (V_s = 4.18879e-9 m^3) with 10 % water at 1000 kg/m^3 carries
        // 4.18879e-7 kg; to the 6 digits given.
        let s = Solid {
            mass: 1e-5,
            radius: 1e-3,
        };
        let m = s.liquid_mass(10.0, 1000.0);
        assert!((m - 4.18879e-7).abs() < 1e-12, "{m}");
        assert!((s.content(m, 1000.0) - 10.0).abs() < 1e-12);
    }

    /// Decision 17: 100 % liquid doubles the volume, so the radius grows by 2^(1/3); the mass
    /// only with `mass`.
    #[test]
    fn variable_properties() {
        let s = Solid {
            mass: 1e-5,
            radius: 1e-3,
        };
        let m = s.liquid_mass(100.0, 1000.0);
        let none = VariableProperties::default();
        assert_eq!(s.wet(m, 1000.0, none), (1e-5, 1e-3));
        let both = VariableProperties {
            mass: true,
            size: true,
        };
        let (mass, radius) = s.wet(m, 1000.0, both);
        assert!((mass - (1e-5 + m)).abs() < 1e-20);
        assert!((radius / 1e-3 - 2f64.cbrt()).abs() < 1e-14);
    }
}
