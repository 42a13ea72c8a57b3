//! `cohesion sjkr2`: simplified JKR cohesion with area `2π δ (2R*)`
//! (docs/dev/liggghts-behaviour.md 5; manual gran_cohesion_sjkr2).

use super::CohesionModel;
use crate::contact::materials::{Materials, PairTable};
use crate::contact::record::{Contact, Forces};
use crate::contact::spec::ModelOptions;

/// SJKR2 (doc 5), acting only in contact: `F_c = -k_c A` (N) along `n` with
/// pair `A = 2π (2 R_i R_j/(R_i+R_j)) (R_i + R_j - r)`, wall `A = 2π R (R - r_w)` (m²),
/// evaluated `((π·2)·(...))·(...)`. `tangential_reduce` as for sjkr.
#[derive(Clone, Debug)]
pub struct Sjkr2 {
    /// `cohesionEnergyDensity` per type pair (J/m³).
    pub energy_density: PairTable,
    /// `tangential_reduce` (default off).
    pub tangential_reduce: bool,
}

impl Sjkr2 {
    /// Reads `cohesionEnergyDensity`.
    pub fn new(options: &ModelOptions, m: &Materials) -> Result<Self, String> {
        Ok(Sjkr2 {
            energy_density: m.cohesion_energy_density("cohesion sjkr2")?,
            tangential_reduce: options.tangential_reduce,
        })
    }
}

impl CohesionModel for Sjkr2 {
    const NAME: &'static str = "sjkr2";
    type Scratch = ();

    #[inline(always)]
    fn touching(&self, c: &mut Contact, _history: &mut [f64], _s: &mut (), acc: &mut Forces) {
        let pi = std::f64::consts::PI;
        let r = c.r;
        let ri = c.radi;
        let area = if c.is_wall {
            pi * 2.0 * ri * (ri - r)
        } else {
            let rj = c.radj;
            pi * 2.0 * (2.0 * ri * rj / (ri + rj)) * (ri + rj - r)
        };
        let f = -self.energy_density.at(c.tp) * area;
        if self.tangential_reduce {
            c.fn_ += f;
        }
        acc.add_normal(c, f);
    }
}
