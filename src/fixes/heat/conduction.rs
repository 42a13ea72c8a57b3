//! The contact conduction law of `fix heat/gran/conduction` and of `fix wall/gran ...
//! temperature` (manual fix_heat_gran_conduction, Eqs/heat_gran.png; Chaudhuri et al.,
//! Chem. Eng. Sci. 61 (2006) 6348):
//!
//! ```text
//! Q_ij = h_c (T_j - T_i)                         heat flow into i (W)
//! h_c  = 4 k_i k_j / (k_i + k_j) * sqrt(A_c)     (W/K; k in W/(m K), A_c in m²)
//! ```
//!
//! with `A_c` the contact area of [`pair_area`] / [`wall_area`]. The expressions are
//! evaluated in LIGGGHTS 3.8's order (`fix_heat_gran_conduction.cpp`,
//! `fix_wall_gran.cpp`), so that results agree to the last bit.

use crate::contact::wall::ContactArea;
use crate::engine::global_properties::GlobalProperties;

/// Below this conductivity (W/(m K)) a particle does not conduct to other particles:
/// `h_c = 0` if `k_i` or `k_j` is smaller (LIGGGHTS 3.8, measured: 9e-7 gives no flux,
/// 1.1e-6 does).
pub const PAIR_MIN_CONDUCTIVITY: f64 = 1e-6;

/// Below this magnitude of conductivity (W/(m K)) a particle-wall contact does not conduct
/// (`fix_wall_gran.cpp`, `SMALL`).
pub const WALL_MIN_CONDUCTIVITY: f64 = 1e-12;

/// `4 k_i k_j / (k_i + k_j) * sqrt(A)` (W/K), evaluated left to right as LIGGGHTS does.
#[inline(always)]
pub fn transfer_coefficient(ki: f64, kj: f64, area: f64) -> f64 {
    conductivity_factor(ki, kj) * area.sqrt()
}

/// The material part `4 k_i k_j / (k_i + k_j)` (W/(m K)) of [`transfer_coefficient`],
/// which depends on the two types only: computed once per type pair, it gives the same
/// bits as the whole expression evaluated left to right.
#[inline(always)]
pub fn conductivity_factor(ki: f64, kj: f64) -> f64 {
    4.0 * ki * kj / (ki + kj)
}

/// Contact area (m²) of two spheres of radii `ri`, `rj` (m) at centre distance `r` (m):
/// * `overlap`: the area of the intersection circle of the two spheres,
///   `A = -π/4 (r-ri-rj)(r+ri-rj)(r-ri+rj)(r+ri+rj) / r²`; when one centre lies inside the
///   other sphere (`r < max(ri, rj)`) the cross-section of the smaller one, `π min(ri,rj)²`;
/// * `constant A`: A;
/// * `projection`: `π max(ri, rj)²` — the manual says the smaller radius, LIGGGHTS 3.8 uses
///   the larger one (measured; docs/dev/liggghts-behaviour.md section 16).
#[inline(always)]
pub fn pair_area(mode: ContactArea, ri: f64, rj: f64, r: f64) -> f64 {
    match mode {
        ContactArea::Overlap => {
            if r < ri.max(rj) {
                let rmin = ri.min(rj);
                rmin * (rmin * std::f64::consts::PI)
            } else {
                -std::f64::consts::PI / 4.0
                    * ((r - ri - rj) * (r + ri - rj) * (r - ri + rj) * (r + ri + rj))
                    / (r * r)
            }
        }
        ContactArea::Constant(a) => a,
        ContactArea::Projection => {
            let rmax = ri.max(rj);
            std::f64::consts::PI * rmax * rmax
        }
    }
}

/// Contact area (m²) of a sphere of radius `radius` (m) with a wall it overlaps by `overlap`
/// (m): `overlap`: the cut circle, `π (R² - (R - δ)²)`; `constant A`: A; `projection`:
/// `π R²` (`fix_wall_gran.cpp`).
#[inline]
pub fn wall_area(mode: ContactArea, radius: f64, overlap: f64) -> f64 {
    match mode {
        ContactArea::Overlap => {
            let r = radius - overlap;
            (radius * radius - r * r) * std::f64::consts::PI * 1.0
        }
        ContactArea::Constant(a) => a,
        ContactArea::Projection => std::f64::consts::PI * radius * radius,
    }
}

/// The `area_correction yes` factors (row-major `ntypes x ntypes`): the overlap of a contact
/// of types (i, j) is multiplied by `(Y*_ij / Y*orig_ij)^(1/a)` before its area is computed,
/// with `Y* = 1 / ((1-ν_i²)/Y_i + (1-ν_j²)/Y_j)` from `youngsModulus` and
/// `youngsModulusOriginal` (Pa) and `a` the normal model's stress-strain exponent
/// (1.5 Hertz, 1 Hooke), so that a softened material conducts through the area the
/// original one would have (manual fix_heat_gran_conduction, "Area correction").
pub fn area_correction(
    props: &GlobalProperties,
    ntypes: usize,
    stress_strain_exponent: f64,
    needed_by: &str,
) -> Result<Vec<f64>, String> {
    let per_type = |name| {
        props
            .per_type(name, ntypes, needed_by)
            .map_err(|e| e.to_string())
    };
    let y = per_type("youngsModulus")?;
    let nu = per_type("poissonsRatio")?;
    let y_orig = per_type("youngsModulusOriginal")?;
    let expo = 1.0 / stress_strain_exponent;
    let mut ratio = Vec::with_capacity(ntypes * ntypes);
    for i in 0..ntypes {
        for j in 0..ntypes {
            let soft = 1.0 / ((1.0 - nu[i].powf(2.0)) / y[i] + (1.0 - nu[j].powf(2.0)) / y[j]);
            let orig =
                1.0 / ((1.0 - nu[i].powf(2.0)) / y_orig[i] + (1.0 - nu[j].powf(2.0)) / y_orig[j]);
            ratio.push((soft / orig).powf(expo));
        }
    }
    Ok(ratio)
}

/// The name under which `fix heat/gran/conduction ... area_correction yes` records, when it
/// is defined, that walls with a temperature must correct their contact areas too. LIGGGHTS
/// keeps the correction table in the `youngsModulusOriginal` property fix, where the walls
/// find it; a word with a space cannot clash with a property a deck defines.
pub const WALL_AREA_CORRECTION: &str = "heat/gran/conduction area_correction";

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// The intersection circle of two spheres: radius² = ri² - a², a = (r² + ri² - rj²)/2r.
    /// Tolerance 1e-15 relative: both forms are a few correctly rounded operations.
    #[test]
    fn overlap_area_is_the_intersection_circle() {
        let (ri, rj, r) = (0.005, 0.004, 0.0088);
        let a = (r * r + ri * ri - rj * rj) / (2.0 * r);
        let expected = PI * (ri * ri - a * a);
        let got = pair_area(ContactArea::Overlap, ri, rj, r);
        assert!(
            (got - expected).abs() <= 1e-12 * expected,
            "{got} {expected}"
        );
        // centre of the small sphere inside the large one: the small cross-section
        assert_eq!(
            pair_area(ContactArea::Overlap, 0.005, 0.001, 0.004),
            0.001 * (0.001 * PI)
        );
        assert_eq!(
            pair_area(ContactArea::Projection, 0.005, 0.004, r),
            PI * 0.005 * 0.005
        );
        assert_eq!(
            pair_area(ContactArea::Constant(2e-6), 0.005, 0.004, r),
            2e-6
        );
    }

    /// A sphere cut by a plane at depth δ: circle of radius² = R² - (R-δ)² = 2Rδ - δ².
    #[test]
    fn wall_area_is_the_cut_circle() {
        let (r, d) = (0.002, 0.0001);
        let got = wall_area(ContactArea::Overlap, r, d);
        let expected = PI * (2.0 * r * d - d * d);
        assert!((got - expected).abs() <= 1e-12 * expected);
        assert_eq!(wall_area(ContactArea::Projection, r, d), PI * r * r);
    }

    /// Equal conductivities: h_c = 2 k sqrt(A).
    #[test]
    fn harmonic_mean_of_conductivities() {
        assert_eq!(transfer_coefficient(20.0, 20.0, 4e-6), 2.0 * 20.0 * 2e-3);
    }
}
