//! `model hertz/stiffness`: Hertzian scaling of user-given stiffness and damping constants
//! (docs/dev/liggghts-behaviour.md 2.2; manual gran_model_hertz_stiffness).

use super::{damped_spring, NormalModel};
use crate::contact::materials::{Materials, PairTable};
use crate::contact::record::Contact;
use crate::contact::spec::ModelOptions;

/// Hertz/stiffness normal model (doc 2.2): with `p = sqrt(R* δ)`,
/// `kn = p k̂n`, `kt = p k̂t`, `gamman = (p m*) γ̂n`, `gammat = (p m*) γ̂t` (0 with
/// `tangential_damping off`), `Fn = -gamman v_n + kn δ`. Properties `kn`, `kt`, `gamman`,
/// `gammat` peratomtypepair (units such that the products are N/m and kg/s).
#[derive(Clone, Debug)]
pub struct HertzStiffness {
    /// `k̂n` per type pair.
    pub kn: PairTable,
    /// `k̂t` per type pair.
    pub kt: PairTable,
    /// `γ̂n` per type pair.
    pub gamman: PairTable,
    /// `γ̂t` per type pair.
    pub gammat: PairTable,
    /// `tangential_damping` (default on).
    pub tangential_damping: bool,
    /// `limitForce` (default off).
    pub limit_force: bool,
}

impl HertzStiffness {
    /// Reads `kn`, `kt`, `gamman`, `gammat` (peratomtypepair).
    pub fn new(options: &ModelOptions, m: &Materials) -> Result<Self, String> {
        let who = "model hertz/stiffness";
        Ok(HertzStiffness {
            kn: m.pair_property("kn", who)?,
            kt: m.pair_property("kt", who)?,
            gamman: m.pair_property("gamman", who)?,
            gammat: m.pair_property("gammat", who)?,
            tangential_damping: options.tangential_damping,
            limit_force: options.limit_force,
        })
    }
}

impl NormalModel for HertzStiffness {
    const NAME: &'static str = "hertz/stiffness";

    #[inline(always)]
    fn touching(&self, c: &mut Contact, _history: &mut [f64]) {
        let polyhertz = (c.reff * c.deltan).sqrt();
        let kn = polyhertz * self.kn.at(c.tp);
        let kt = polyhertz * self.kt.at(c.tp);
        let gamman = polyhertz * c.meff * self.gamman.at(c.tp);
        let gammat = if self.tangential_damping {
            polyhertz * c.meff * self.gammat.at(c.tp)
        } else {
            0.0
        };
        c.fn_ = damped_spring(gamman, c.vn, kn, c.deltan, self.limit_force);
        c.kn = kn;
        c.kt = kt;
        c.gamman = gamman;
        c.gammat = gammat;
    }

    fn stress_strain_exponent(&self) -> f64 {
        1.5
    }
}
