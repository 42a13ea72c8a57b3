//! Sherwood numbers of the evaporation models.
//!
//! The specification prints both correlations with typesetting errors; the project's
//! decisions 1-4 (../shared/spec/evaporation_decisions.md) restore the cited papers' forms.

use super::power;

/// Frössling (1938), used by `boil`: Sh = 2 + 0.6 Re^(1/2) Sc^(1/3).
///
/// Decision 2: the specification writes Sc^(2/3); the cited paper and every later use have
/// Sc^(1/3). Decision 3: at Re = 0 the result is exactly 2.
pub fn frossling(re: f64, sc: f64) -> f64 {
    if re > 0.0 {
        2.0 + 0.6 * re.sqrt() * cube_root(sc)
    } else {
        2.0
    }
}

/// Sc^(1/3) for Sc >= 0 (zero for round-off below zero).
fn cube_root(sc: f64) -> f64 {
    sc.max(0.0).cbrt()
}

/// Gunn (1978), used by `Gunn`, with phi the fluid volume fraction (1 without CFD):
/// Sh = (7 - 10 phi + 5 phi^2)(1 + 0.7 Re^0.2 Sc^(1/3)) + (1.33 - 2.4 phi + 1.2 phi^2) Re^0.7 Sc^(1/3).
///
/// Decision 1: the specification's bracket, read literally, gives Sh = 0.93 for a single
/// sphere in still gas; this is the paper's form, which gives 2. Decision 3: at Re = 0 the
/// result is exactly 7 - 10 phi + 5 phi^2.
pub fn gunn(re: f64, sc: f64, phi: f64) -> f64 {
    let still = 7.0 - 10.0 * phi + 5.0 * phi * phi;
    if re <= 0.0 {
        return still;
    }
    let sc3 = cube_root(sc);
    still * (1.0 + 0.7 * power(re, 0.2) * sc3)
        + (1.33 - 2.4 * phi + 1.2 * phi * phi) * power(re, 0.7) * sc3
}

/// Why a Gunn evaluation is outside the correlation's range (decision 4: 0.35 <= phi <= 1
/// and Re < 1e5), or `None` inside it.
pub fn gunn_out_of_range(re: f64, phi: f64) -> Option<String> {
    if !(0.35..=1.0).contains(&phi) {
        Some(format!(
            "the Gunn correlation is used at fluid volume fraction {phi}, outside its range 0.35..1"
        ))
    } else if re >= 1e5 {
        Some(format!(
            "the Gunn correlation is used at Re = {re:e}, outside its range Re < 1e5"
        ))
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Still gas: exactly 2 for a single sphere (both laws) and 7 - 10 phi + 5 phi^2 for Gunn.
    #[test]
    fn zero_reynolds_number() {
        assert_eq!(frossling(0.0, 0.64), 2.0);
        assert_eq!(gunn(0.0, 0.64, 1.0), 2.0);
        assert_eq!(gunn(0.0, 0.64, 0.5), 7.0 - 5.0 + 1.25);
    }

    /// Re = 100, Sc = 0.64: Frössling 2 + 0.6 * 10 * 0.861774 = 7.170644; Gunn at phi = 1:
    /// 2 (1 + 0.7 * 2.511886 * 0.861774) + 0.13 * 25.118864 * 0.861774 = 7.844631 (worked
    /// independently with Re^0.2 = 2.511886, Re^0.7 = 25.118864, Sc^(1/3) = 0.861774); to 1e-6.
    #[test]
    fn moving_sphere() {
        assert!((frossling(100.0, 0.64) - 7.170644).abs() < 1e-6);
        assert!((gunn(100.0, 0.64, 1.0) - 7.844631).abs() < 1e-6);
    }

    #[test]
    fn range_of_gunn() {
        assert!(gunn_out_of_range(10.0, 1.0).is_none());
        assert!(gunn_out_of_range(10.0, 0.3).unwrap().contains("0.35..1"));
        assert!(gunn_out_of_range(2e5, 0.5).unwrap().contains("Re < 1e5"));
    }
}
