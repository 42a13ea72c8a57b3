//! `cohesion sjkr`: simplified JKR cohesion with the lens cross-section as contact area
//! (docs/dev/liggghts-behaviour.md 5; manual gran_cohesion_sjkr).

use super::CohesionModel;
use crate::contact::materials::{Materials, PairTable};
use crate::contact::record::{Contact, Forces};
use crate::contact::spec::ModelOptions;

/// SJKR (doc 5), acting only in contact: `F_c = -k_c A` (N, negative = attractive) along
/// `n`, `k_c = cohesionEnergyDensity[itype][jtype]` (J/m³). Contact area (m²):
/// pair `A = -(π/4) ((r-R_i-R_j)(r+R_i-R_j)(r-R_i+R_j)(r+R_i+R_j)) / r²` (the
/// sphere-sphere intersection disc), wall `A = (R² - r_w²) π`.
/// With `tangential_reduce on`, `Fn += F_c` for the friction and rolling limits.
#[derive(Clone, Debug)]
pub struct Sjkr {
    /// `cohesionEnergyDensity` per type pair (J/m³).
    pub energy_density: PairTable,
    /// `tangential_reduce` (default off).
    pub tangential_reduce: bool,
}

impl Sjkr {
    /// Reads `cohesionEnergyDensity`.
    pub fn new(options: &ModelOptions, m: &Materials) -> Result<Self, String> {
        Ok(Sjkr {
            energy_density: m.cohesion_energy_density("cohesion sjkr")?,
            tangential_reduce: options.tangential_reduce,
        })
    }
}

/// The SJKR contact area (m²) of doc 5, in LIGGGHTS's evaluation order.
#[inline(always)]
pub fn sjkr_area(c: &Contact) -> f64 {
    let r = c.r;
    let ri = c.radi;
    if c.is_wall {
        (ri * ri - r * r) * std::f64::consts::PI
    } else {
        let rj = c.radj;
        -std::f64::consts::PI / 4.0
            * ((r - ri - rj) * (r + ri - rj) * (r - ri + rj) * (r + ri + rj))
            / (r * r)
    }
}

impl CohesionModel for Sjkr {
    const NAME: &'static str = "sjkr";
    type Scratch = ();

    #[inline(always)]
    fn touching(&self, c: &mut Contact, _history: &mut [f64], _s: &mut (), acc: &mut Forces) {
        let f = -self.energy_density.at(c.tp) * sjkr_area(c);
        if self.tangential_reduce {
            c.fn_ += f;
        }
        acc.add_normal(c, f);
    }
}
