//! Saturation pressure of the evaporating liquid and the saturated vapour density at the
//! particle surface (decisions 6 and 7). SI units: pressures in Pa, temperatures in K.

/// Universal gas constant (J/(mol K)), CODATA 2018 (exact).
pub const GAS_CONSTANT: f64 = 8.314462618;

/// Triple point of water (K), where IAPWS-IF97 region 4 begins.
const WATER_TRIPLE_T: f64 = 273.16;
/// Critical point of water (K), where region 4 ends; its pressure is held above it.
const WATER_CRITICAL_T: f64 = 647.096;

/// Coefficients n1..n10 of the IAPWS-IF97 saturation-pressure equation (region 4, table 34).
const N: [f64; 10] = [
    0.116_705_214_527_67e4,
    -0.724_213_167_032_06e6,
    -0.170_738_469_400_92e2,
    0.120_208_247_024_70e5,
    -0.323_255_503_223_33e7,
    0.149_151_086_135_30e2,
    -0.482_326_573_615_91e4,
    0.405_113_405_420_57e6,
    -0.238_555_575_678_49,
    0.650_175_348_447_98e3,
];

/// How the saturation pressure of a liquid depends on temperature.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SaturationLaw {
    /// Water: IAPWS-IF97 region 4 (eqs. 29a/30, valid 273.16 K .. 647.096 K); below the
    /// triple point the sublimation pressure over ice of IAPWS R14-08(2011), eq. 6 (valid
    /// from 50 K), which joins it continuously; above the critical point the critical
    /// pressure 22.064 MPa.
    Water,
    /// Antoine's equation in the form of the NIST Chemistry WebBook:
    /// log10(p / bar) = a - b / (T / K + c). Below T = -c the pressure is zero.
    Antoine {
        /// A (-).
        a: f64,
        /// B (K).
        b: f64,
        /// C (K).
        c: f64,
    },
}

impl SaturationLaw {
    /// Saturation pressure (Pa) at temperature `t` (K); zero for t <= 0, never NaN.
    pub fn pressure(&self, t: f64) -> f64 {
        if t.is_nan() || t <= 0.0 {
            return 0.0;
        }
        match *self {
            SaturationLaw::Water if t < WATER_TRIPLE_T => water_sublimation(t),
            SaturationLaw::Water => water_region4(t.min(WATER_CRITICAL_T)),
            SaturationLaw::Antoine { a, b, c } => {
                if t + c <= 0.0 {
                    0.0
                } else {
                    1e5 * 10f64.powf(a - b / (t + c))
                }
            }
        }
    }

    /// The temperature (K) at which the saturation pressure reaches `p` (Pa): the boiling
    /// point at pressure `p`. Infinite if the law never reaches `p` (water above the
    /// critical pressure).
    pub fn temperature(&self, p: f64) -> f64 {
        match *self {
            SaturationLaw::Water if p > water_region4(WATER_CRITICAL_T) => f64::INFINITY,
            SaturationLaw::Water if p >= water_region4(WATER_TRIPLE_T) => water_region4_inverse(p),
            SaturationLaw::Water => {
                // Over ice: p is increasing in t, so bisect on (0, triple point).
                let g = |t: f64| self.pressure(t) - p;
                super::solve::increasing_root(g, 0.0, WATER_TRIPLE_T, 1e-13)
            }
            SaturationLaw::Antoine { a, b, c } => b / (a - (p / 1e5).log10()) - c,
        }
    }
}

/// IAPWS-IF97 eq. 30: the saturation pressure (Pa) at 273.15 K <= t <= 647.096 K.
fn water_region4(t: f64) -> f64 {
    let theta = t + N[8] / (t - N[9]);
    let a = theta * theta + N[0] * theta + N[1];
    let b = N[2] * theta * theta + N[3] * theta + N[4];
    let c = N[5] * theta * theta + N[6] * theta + N[7];
    let root = 2.0 * c / (-b + (b * b - 4.0 * a * c).sqrt());
    1e6 * root.powi(4)
}

/// IAPWS-IF97 eq. 31: the saturation temperature (K) at 611.213 Pa <= p <= 22.064 MPa.
fn water_region4_inverse(p: f64) -> f64 {
    let beta = (p / 1e6).powf(0.25);
    let e = beta * beta + N[2] * beta + N[5];
    let f = N[0] * beta * beta + N[3] * beta + N[6];
    let g = N[1] * beta * beta + N[4] * beta + N[7];
    let d = 2.0 * g / (-f - (f * f - 4.0 * e * g).sqrt());
    let s = N[9] + d;
    (s - (s * s - 4.0 * (N[8] + N[9] * d)).sqrt()) / 2.0
}

/// IAPWS R14-08(2011) eq. 6: sublimation pressure of ice (Pa), 50 K <= t <= 273.16 K
/// (smaller t give values far below any evaporation that matters, and still no NaN).
fn water_sublimation(t: f64) -> f64 {
    const A: [f64; 3] = [-0.212_144_006e2, 0.273_203_819e2, -0.610_598_130e1];
    const B: [f64; 3] = [0.333_333_333e-2, 0.120_666_667e1, 0.170_333_333e1];
    let theta = t / WATER_TRIPLE_T;
    let sum: f64 = A.iter().zip(B).map(|(a, b)| a * theta.powf(b)).sum();
    611.657 * (sum / theta).exp()
}

/// Saturated vapour density (kg/m^3) at the surface, ideal gas: rho_s = M p_sat / (R T),
/// with molar mass M (kg/mol), saturation pressure p_sat (Pa) and temperature T (K).
/// Decision 7: T is the particle temperature, as the specification's formula has it (its
/// prose mentions T_f). Zero for T <= 0.
pub fn vapour_density(molar_mass: f64, pressure: f64, t: f64) -> f64 {
    if t > 0.0 {
        molar_mass * pressure / (GAS_CONSTANT * t)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// IAPWS-IF97 verification values (table 35: p_sat at 300, 500, 600 K; table 36: T_sat at
    /// 0.1, 1, 10 MPa), to the 9 digits published.
    #[test]
    fn iapws_if97_table_values() {
        let w = SaturationLaw::Water;
        for (t, p) in [
            (300.0, 0.353658941e-2),
            (500.0, 0.263889776e1),
            (600.0, 0.123443146e2),
        ] {
            let got = w.pressure(t) / 1e6;
            assert!(
                (got / p - 1.0).abs() < 5e-9,
                "p_sat({t}) = {got} MPa, table {p}"
            );
        }
        for (p, t) in [
            (0.1, 0.372755919e3),
            (1.0, 0.453035632e3),
            (10.0, 0.584149488e3),
        ] {
            let got = w.temperature(p * 1e6);
            assert!(
                (got / t - 1.0).abs() < 5e-9,
                "T_sat({p} MPa) = {got}, table {t}"
            );
        }
    }

    /// IAPWS R14-08 check value: sublimation pressure 8.94735274 Pa at 230 K; and the two
    /// equations meet at the triple point (611.657 Pa) to 1e-8.
    #[test]
    fn ice_and_triple_point() {
        let w = SaturationLaw::Water;
        assert!((w.pressure(230.0) / 8.94735274 - 1.0).abs() < 1e-8);
        let below = w.pressure(WATER_TRIPLE_T - 1e-9);
        let above = w.pressure(WATER_TRIPLE_T);
        assert!((below / 611.657 - 1.0).abs() < 1e-8 && (above / 611.657 - 1.0).abs() < 1e-8);
        assert!((w.temperature(100.0) - 253.0).abs() < 5.0);
        assert!((w.pressure(w.temperature(100.0)) / 100.0 - 1.0).abs() < 1e-9);
        assert_eq!(w.pressure(0.0), 0.0);
        assert_eq!(w.pressure(-5.0), 0.0);
        assert!(w.pressure(10.0) >= 0.0 && w.pressure(10.0) < 1e-100);
        assert_eq!(w.temperature(30e6), f64::INFINITY);
    }

    /// The specification's note: saturated water vapour density 0.005, 0.03 and 0.13 kg/m^3
    /// at 0, 30 and 60 degC, with rho = M p_sat / (R T); within half a unit of the last digit
    /// the specification gives.
    #[test]
    fn saturation_densities_of_the_specification() {
        let w = SaturationLaw::Water;
        for (celsius, rho, half_unit) in
            [(0.0, 0.005, 5e-4), (30.0, 0.03, 5e-3), (60.0, 0.13, 5e-3)]
        {
            let t = 273.15 + celsius;
            let got = vapour_density(0.01801528, w.pressure(t), t);
            assert!((got - rho).abs() <= half_unit, "{celsius} degC: {got}");
        }
    }

    /// Water boils at 373.124 K under one standard atmosphere (IF97 eq. 31).
    #[test]
    fn boiling_point_of_water() {
        let t = SaturationLaw::Water.temperature(101325.0);
        assert!((t - 373.1243).abs() < 1e-4, "{t}");
    }

    /// Ethanol with the NIST WebBook coefficients (A 5.37229, B 1670.409, C -40.191):
    /// about 1 bar at its normal boiling point 351.4 K; the inverse is exact.
    #[test]
    fn antoine() {
        let e = SaturationLaw::Antoine {
            a: 5.37229,
            b: 1670.409,
            c: -40.191,
        };
        assert!((e.pressure(351.44) / 101325.0 - 1.0).abs() < 0.01);
        let t = e.temperature(50_000.0);
        assert!((e.pressure(t) / 50_000.0 - 1.0).abs() < 1e-12);
        assert_eq!(e.pressure(30.0), 0.0);
    }
}
