//! `rolling_friction cdt`: constant directional torque (docs/dev/liggghts-behaviour.md 4.1;
//! manual gran_rolling_friction_cdt).

use super::RollingModel;
use crate::contact::materials::{Materials, PairTable};
use crate::contact::record::{norm3, remove_normal, Contact, Forces};
use crate::contact::spec::ModelOptions;
use crate::engine::particles::Vec3;

/// Constant directional torque (doc 4.1), no history. With `μr =
/// coefficientRollingFriction[itype][jtype]` and the elastic normal force `kn δ` only:
/// pair: `ω_rel = ω_i - ω_j`; if `|ω_rel| > 0`: `M = ω_rel (μr kn δ R* / |ω_rel|)` (N m);
/// wall: the scaled spin `w = c ω_i / r_w` of the surface model: `M_k = ((μr (δ kn)) w_k) / |w| R*`.
/// Then (`torsionTorque off`, default) `M ← M - n (M·n)`. Applied `T_i -= M`, `T_j += M`.
#[derive(Clone, Debug)]
pub struct Cdt {
    /// `coefficientRollingFriction` per type pair.
    pub rolling_friction: PairTable,
    /// `torsionTorque` (default off): keep the normal (torsion) component.
    pub torsion_torque: bool,
}

impl Cdt {
    /// Reads `coefficientRollingFriction`.
    pub fn new(options: &ModelOptions, m: &Materials) -> Result<Self, String> {
        Ok(Cdt {
            rolling_friction: m.rolling_friction("rolling_friction cdt")?,
            torsion_torque: options.torsion_torque,
        })
    }
}

impl RollingModel for Cdt {
    const NAME: &'static str = "cdt";

    #[inline(always)]
    fn touching(&self, c: &Contact, _history: &mut [f64], acc: &mut Forces) {
        let rmu = self.rolling_friction.at(c.tp);
        let mut torque = Vec3::zeros();
        if c.is_wall {
            let w = c.wr;
            let wrmag = norm3(&w);
            if wrmag > 0.0 {
                let f = c.deltan * c.kn;
                torque = Vec3::new(
                    rmu * f * w.x / wrmag * c.reff,
                    rmu * f * w.y / wrmag * c.reff,
                    rmu * f * w.z / wrmag * c.reff,
                );
                if !self.torsion_torque {
                    torque = remove_normal(&torque, &c.en);
                }
            }
        } else {
            let w = c.omega_i - c.omega_j;
            let wrmag = norm3(&w);
            if wrmag > 0.0 {
                let s = rmu * c.kn * c.deltan * c.reff / wrmag;
                torque = Vec3::new(w.x * s, w.y * s, w.z * s);
                if !self.torsion_torque {
                    torque = remove_normal(&torque, &c.en);
                }
            }
        }
        acc.add_rolling(c, torque);
    }
}
