//! The diffusion coefficient and the dimensionless numbers of the evaporation models
//! (specification, models boil and Gunn). SI units throughout.

use super::power;

/// Diffusion coefficient of the vapour in the surrounding gas (m^2/s), as the specification
/// gives it: D = 2.381065 / p_f * (T_p / 273.15)^1.81, with p_f the fluid pressure (Pa) and
/// T_p the particle temperature (K). At 273.15 K and 101325 Pa, D = 2.34993e-5 m^2/s (water
/// vapour in air). Zero for T_p <= 0.
pub fn diffusion_coefficient(temperature: f64, pressure: f64) -> f64 {
    2.381065 / pressure * power(temperature / 273.15, 1.81)
}

/// Particle Reynolds number Re = d_p u / nu: diameter d_p (m), speed relative to the fluid
/// u (m/s; decision 10: without CFD the fluid is at rest), kinematic viscosity nu (m^2/s).
pub fn reynolds(diameter: f64, speed: f64, viscosity: f64) -> f64 {
    diameter * speed / viscosity
}

/// Schmidt number Sc = nu / D: kinematic viscosity over diffusion coefficient.
pub fn schmidt(viscosity: f64, diffusion: f64) -> f64 {
    viscosity / diffusion
}

#[cfg(test)]
mod tests {
    use super::*;

    /// D at the reference state is the prefactor over the pressure: 2.381065/101325 =
    /// 2.3499284e-5 m^2/s (worked by hand); within the 8 digits given.
    #[test]
    fn diffusion_at_the_reference_state() {
        let d = diffusion_coefficient(273.15, 101325.0);
        assert!((d - 2.3499284e-5).abs() < 1e-12, "{d}");
        // (373.15/273.15)^1.81 = exp(1.81 ln 1.3660992) = 1.758826 (worked independently).
        let hot = diffusion_coefficient(373.15, 101325.0) / d;
        assert!((hot - 1.758826).abs() < 1e-6, "{hot}");
        assert_eq!(diffusion_coefficient(0.0, 101325.0), 0.0);
    }

    #[test]
    fn reynolds_and_schmidt() {
        assert_eq!(reynolds(1e-3, 0.0, 1.5e-5), 0.0);
        assert!((reynolds(1e-3, 1.5, 1.5e-5) - 100.0).abs() < 1e-12);
        assert!((schmidt(1.5e-5, 2.5e-5) - 0.6).abs() < 1e-15);
    }
}
