//! `model hooke/hysteresis`: Walton-Braun style elastic-plastic-adhesive loading and
//! unloading (docs/dev/liggghts-behaviour.md 2.4).

use super::hooke::hooke_kn;
use super::NormalModel;
use crate::contact::materials::{Materials, PairTable};
use crate::contact::record::Contact;
use crate::contact::spec::ModelOptions;
use crate::contact::HistorySlot;

/// Hooke/hysteresis normal model (doc 2.4, SI units). `kn` as hooke, `kt = kn` (LIGGGHTS
/// accepts but ignores `ktToKnUser` and `limitForce` here, so wetdem rejects them),
/// `gamman = sqrt(4 m* kn / (1 + (π/L)²))`, `L = ln e`; `k2Max = kn·coefficientMaxElasticStiffness`,
/// `kc = kn·coefficientAdhesionStiffness`, `δlim = (k2Max/(k2Max - kn)) φ_f 2 R*`.
/// History: `δmax`, raised to δ whenever δ exceeds it (even in the setup force).
/// If `δmax >= δlim`: `f = k2Max(δ - δlim) + kn δlim`, limited below by `-kc δ`;
/// else `k2 = kn + (k2Max - kn) δmax/δlim`, `f = k2(δ - δmax) + kn δmax`, at most `kn δ`,
/// at least `-kc δ`. On the adhesive branch (`f = -kc δ`) and when updating,
/// `δmax = ½(δ + sqrt(δ² + 4 (kn+kc) δ δlim/(k2Max - kn)))`. `Fn = f + (-gamman v_n)`.
#[derive(Clone, Debug)]
pub struct HookeHysteresis {
    /// `Y*` per type pair (Pa).
    pub yeff: PairTable,
    /// `ln e` per type pair.
    pub log_e: PairTable,
    /// `characteristicVelocity` (m/s).
    pub char_vel: f64,
    /// `coefficientMaxElasticStiffness` (k2Max/kn) per type pair.
    pub k2max_ratio: PairTable,
    /// `coefficientAdhesionStiffness` (kc/kn) per type pair.
    pub kc_ratio: PairTable,
    /// `coefficientPlasticityDepth` (φ_f) per type pair.
    pub phi_f: PairTable,
    /// `tangential_damping` (default on).
    pub tangential_damping: bool,
}

impl HookeHysteresis {
    /// Builds the hooke tables plus the three hysteresis coefficients.
    pub fn new(options: &ModelOptions, m: &Materials) -> Result<Self, String> {
        let who = "model hooke/hysteresis";
        Ok(HookeHysteresis {
            yeff: m.effective_youngs_modulus(who)?,
            char_vel: m.characteristic_velocity(who)?,
            log_e: m.log_restitution(who)?,
            k2max_ratio: m.pair_property("coefficientMaxElasticStiffness", who)?,
            kc_ratio: m.pair_property("coefficientAdhesionStiffness", who)?,
            phi_f: m.pair_property("coefficientPlasticityDepth", who)?,
            tangential_damping: options.tangential_damping,
        })
    }
}

impl NormalModel for HookeHysteresis {
    const NAME: &'static str = "hooke/hysteresis";
    const HISTORY: &'static [HistorySlot] = &[HistorySlot::Symmetric];

    #[inline(always)]
    fn touching(&self, c: &mut Contact, history: &mut [f64]) {
        let tp = c.tp;
        let deltan = c.deltan;
        let kn = hooke_kn(c.reff, c.meff, self.yeff.at(tp), self.char_vel);
        let kt = kn;
        let l = self.log_e.at(tp);
        let pi = std::f64::consts::PI;
        let gamman = (4.0 * c.meff * kn / (1.0 + (pi / l) * (pi / l))).sqrt();
        let gammat = if self.tangential_damping { gamman } else { 0.0 };
        let k2max = kn * self.k2max_ratio.at(tp);
        let kc = kn * self.kc_ratio.at(tp);
        if deltan > history[0] {
            history[0] = deltan;
        }
        let delta_max = history[0];
        let delta_lim = (k2max / (k2max - kn)) * self.phi_f.at(tp) * 2.0 * c.reff;
        let new_delta_max = || {
            0.5 * (deltan
                + (deltan * deltan + 4.0 * ((kn + kc) * deltan * delta_lim / (k2max - kn))).sqrt())
        };
        let f_hys;
        if delta_max >= delta_lim {
            let k2 = k2max;
            let f_tmp = k2 * (deltan - delta_lim) + kn * delta_lim;
            if f_tmp >= -kc * deltan {
                f_hys = f_tmp;
            } else {
                f_hys = -kc * deltan;
                if c.update {
                    history[0] = new_delta_max();
                }
            }
        } else {
            let k2 = kn + (k2max - kn) * delta_max / delta_lim;
            let f_tmp = k2 * (deltan - delta_max) + kn * delta_max;
            if f_tmp >= kn * deltan {
                f_hys = kn * deltan;
            } else if f_tmp > -kc * deltan {
                f_hys = f_tmp;
            } else {
                f_hys = -kc * deltan;
                if c.update {
                    history[0] = new_delta_max();
                }
            }
        }
        let damping = -gamman * c.vn;
        c.fn_ = f_hys + damping;
        c.kn = kn;
        c.kt = kt;
        c.gamman = gamman;
        c.gammat = gammat;
    }

    #[inline(always)]
    fn close(&self, history: &mut [f64]) {
        history[0] = 0.0;
    }

    fn stress_strain_exponent(&self) -> f64 {
        1.0
    }

    fn effective_youngs_modulus(&self, tp: usize) -> Option<f64> {
        Some(self.yeff.at(tp))
    }
}
