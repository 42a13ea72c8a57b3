//! `rolling_friction epsd2`: elastic-plastic spring rolling resistance with `kr = kt R*²`
//! (docs/dev/liggghts-behaviour.md 4.2; manual gran_rolling_friction_epsd2).

use super::RollingModel;
use crate::contact::materials::{Materials, PairTable};
use crate::contact::record::{norm3, remove_normal, Contact, Forces};
use crate::contact::spec::ModelOptions;
use crate::contact::HistorySlot;
use crate::engine::particles::Vec3;

/// EPSD2 rolling spring (doc 4.2). History: the previous spring torque `M_old` (N m,
/// 3 values, antisymmetric: the partner sees `-M_old`). Relative rotation rate: pair
/// `ω_i - ω_j`, wall the scaled `w = c ω_i / r_w`; `w_t = w - n (w·n)` (`torsionTorque off`);
/// `kr = (kt R*) R*` (N m); `M = M_old + w_t (dt kr)`; `M_max = (|Fn| R*) μr`; if `|M| > M_max`:
/// `M ← M (M_max/|M|)`. If updating: `M_old ← M`. No dashpot. `T_i -= M`, `T_j += M`.
#[derive(Clone, Debug)]
pub struct Epsd2 {
    /// `coefficientRollingFriction` per type pair.
    pub rolling_friction: PairTable,
    /// `torsionTorque` (default off).
    pub torsion_torque: bool,
}

impl Epsd2 {
    /// Reads `coefficientRollingFriction`.
    pub fn new(options: &ModelOptions, m: &Materials) -> Result<Self, String> {
        Ok(Epsd2 {
            rolling_friction: m.rolling_friction("rolling_friction epsd2")?,
            torsion_torque: options.torsion_torque,
        })
    }
}

/// The relative rotation rate rolling springs integrate: pair `ω_i - ω_j`, wall the scaled
/// spin `c ω_i / r_w`; without `torsionTorque` its normal part is removed (doc 4.2, 4.3).
#[inline(always)]
pub fn rolling_rate(c: &Contact, torsion_torque: bool) -> Vec3 {
    let w = if c.is_wall {
        c.wr
    } else {
        c.omega_i - c.omega_j
    };
    if torsion_torque {
        w
    } else {
        remove_normal(&w, &c.en)
    }
}

impl RollingModel for Epsd2 {
    const NAME: &'static str = "epsd2";
    const HISTORY: &'static [HistorySlot] = &[
        HistorySlot::Antisymmetric,
        HistorySlot::Antisymmetric,
        HistorySlot::Antisymmetric,
    ];

    #[inline(always)]
    fn touching(&self, c: &Contact, history: &mut [f64], acc: &mut Forces) {
        let rmu = self.rolling_friction.at(c.tp);
        let wt = rolling_rate(c, self.torsion_torque);
        let kr = c.kt * c.reff * c.reff;
        let step = c.dt * kr;
        let mut m = Vec3::new(
            history[0] + wt.x * step,
            history[1] + wt.y * step,
            history[2] + wt.z * step,
        );
        let mag = norm3(&m);
        let max = c.fn_.abs() * c.reff * rmu;
        if mag > max {
            let factor = max / mag;
            m = Vec3::new(m.x * factor, m.y * factor, m.z * factor);
        }
        if c.update {
            history[0] = m.x;
            history[1] = m.y;
            history[2] = m.z;
        }
        acc.add_rolling(c, m);
    }

    #[inline(always)]
    fn close(&self, history: &mut [f64]) {
        history[..3].fill(0.0);
    }
}
