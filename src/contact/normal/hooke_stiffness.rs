//! `model hooke/stiffness`: constant user-given stiffness and damping
//! (docs/dev/liggghts-behaviour.md 2.3; manual gran_model_hooke_stiffness).

use super::{damped_spring, NormalModel};
use crate::contact::materials::{Materials, PairTable};
use crate::contact::record::Contact;
use crate::contact::spec::ModelOptions;

/// Hooke/stiffness normal model (doc 2.3): `kn = k̂n`, `kt = k̂t` (N/m); damping
/// `gamman = m* γ̂n`, `gammat = m* γ̂t` (properties `gamman`, `gammat`, 1/s) or with
/// `absolute_damping on` `gamman = γ̂n_abs`, `gammat = γ̂t_abs` (properties `gamman_abs`,
/// `gammat_abs`, kg/s); `gammat = 0` with `tangential_damping off`;
/// `Fn = -gamman v_n + kn δ`.
#[derive(Clone, Debug)]
pub struct HookeStiffness {
    /// `k̂n` per type pair (N/m).
    pub kn: PairTable,
    /// `k̂t` per type pair (N/m).
    pub kt: PairTable,
    /// `γ̂n` (1/s) or `γ̂n_abs` (kg/s) per type pair.
    pub gamman: PairTable,
    /// `γ̂t` (1/s) or `γ̂t_abs` (kg/s) per type pair.
    pub gammat: PairTable,
    /// `absolute_damping` (default off).
    pub absolute_damping: bool,
    /// `tangential_damping` (default on).
    pub tangential_damping: bool,
    /// `limitForce` (default off).
    pub limit_force: bool,
}

impl HookeStiffness {
    /// Reads `kn`, `kt` and `gamman`, `gammat` (or `gamman_abs`, `gammat_abs`).
    pub fn new(options: &ModelOptions, m: &Materials) -> Result<Self, String> {
        let who = "model hooke/stiffness";
        let (gn, gt) = if options.absolute_damping {
            ("gamman_abs", "gammat_abs")
        } else {
            ("gamman", "gammat")
        };
        Ok(HookeStiffness {
            kn: m.pair_property("kn", who)?,
            kt: m.pair_property("kt", who)?,
            gamman: m.pair_property(gn, who)?,
            gammat: m.pair_property(gt, who)?,
            absolute_damping: options.absolute_damping,
            tangential_damping: options.tangential_damping,
            limit_force: options.limit_force,
        })
    }
}

impl NormalModel for HookeStiffness {
    const NAME: &'static str = "hooke/stiffness";

    #[inline(always)]
    fn touching(&self, c: &mut Contact, _history: &mut [f64]) {
        let kn = self.kn.at(c.tp);
        let kt = self.kt.at(c.tp);
        let (gamman, mut gammat) = if self.absolute_damping {
            (self.gamman.at(c.tp), self.gammat.at(c.tp))
        } else {
            (c.meff * self.gamman.at(c.tp), c.meff * self.gammat.at(c.tp))
        };
        if !self.tangential_damping {
            gammat = 0.0;
        }
        c.fn_ = damped_spring(gamman, c.vn, kn, c.deltan, self.limit_force);
        c.kn = kn;
        c.kt = kt;
        c.gamman = gamman;
        c.gammat = gammat;
    }

    fn stress_strain_exponent(&self) -> f64 {
        1.0
    }
}
