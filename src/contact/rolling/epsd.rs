//! `rolling_friction epsd`: elastic-plastic spring-dashpot rolling resistance (Ai et al.
//! 2011) (docs/dev/liggghts-behaviour.md 4.3; manual gran_rolling_friction_epsd).

use super::epsd2::{rolling_rate, rolling_spring};
use super::RollingModel;
use crate::contact::materials::{Materials, PairTable};
use crate::contact::record::{Contact, Forces};
use crate::contact::spec::ModelOptions;
use crate::contact::HistorySlot;
use crate::engine::particles::Vec3;

/// EPSD rolling spring-dashpot (doc 4.3), 3D. As [`super::Epsd2`] but with
/// `kr = 2.25 kn μr² R*²` (evaluated left to right). If `|M| > M_max`: scale to `M_max`,
/// store, no dashpot; else store the spring torque `M`, then add the dashpot
/// `M += C_r w_t`, `C_r = η_r 2 sqrt(I_r kr)`, `I_r = 1.4 (m_i R_i²)(m_j R_j²)/(m_i R_i² + m_j R_j²)`
/// (pair) or `1.4 m_i R*²` (wall) (kg m²). `η_r = coefficientRollingViscousDamping`.
/// (LIGGGHTS uses 1.5 instead of 1.4 in 2D; wetdem's contact models are 3D.)
#[derive(Clone, Debug)]
pub struct Epsd {
    /// `coefficientRollingFriction` per type pair.
    pub rolling_friction: PairTable,
    /// `coefficientRollingViscousDamping` per type pair.
    pub viscous_damping: PairTable,
    /// `torsionTorque` (default off).
    pub torsion_torque: bool,
}

impl Epsd {
    /// Reads `coefficientRollingFriction` and `coefficientRollingViscousDamping`.
    pub fn new(options: &ModelOptions, m: &Materials) -> Result<Self, String> {
        let who = "rolling_friction epsd";
        Ok(Epsd {
            rolling_friction: m.rolling_friction(who)?,
            viscous_damping: m.rolling_viscous_damping(who)?,
            torsion_torque: options.torsion_torque,
        })
    }
}

impl RollingModel for Epsd {
    const NAME: &'static str = "epsd";
    const HISTORY: &'static [HistorySlot] = &[
        HistorySlot::Antisymmetric,
        HistorySlot::Antisymmetric,
        HistorySlot::Antisymmetric,
    ];

    #[inline(always)]
    fn touching(&self, c: &Contact, history: &mut [f64], acc: &mut Forces) {
        let rmu = self.rolling_friction.at(c.tp);
        let reff = c.reff;
        let r_inertia = if c.is_wall {
            1.4 * c.mi * reff * reff
        } else {
            let a = c.mi * c.radi * c.radi;
            let b = c.mj * c.radj * c.radj;
            1.4 * a * b / (a + b)
        };
        let wt = rolling_rate(c, self.torsion_torque);
        let kr = 2.25 * c.kn * rmu * rmu * reff * reff;
        let m_old = [history[0], history[1], history[2]];
        let (m, limited) = rolling_spring(m_old, [wt.x, wt.y, wt.z], kr, c.dt, (c.fn_, reff, rmu));
        if c.update {
            history[..3].copy_from_slice(&m);
        }
        let mut m = Vec3::from(m);
        if !limited {
            let r_coef = self.viscous_damping.at(c.tp) * 2.0 * (r_inertia * kr).sqrt();
            m.x += r_coef * wt.x;
            m.y += r_coef * wt.y;
            m.z += r_coef * wt.z;
        }
        acc.add_rolling(c, m);
    }

    #[inline(always)]
    fn close(&self, history: &mut [f64]) {
        history[..3].fill(0.0);
    }
}
