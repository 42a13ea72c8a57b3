//! `tangential no_history`: velocity-proportional friction capped by Coulomb
//! (docs/dev/liggghts-behaviour.md 3.2; manual gran_tangential_no_history).

use super::TangentialModel;
use crate::contact::materials::{Materials, PairTable};
use crate::contact::record::{Contact, Forces};
use crate::engine::particles::Vec3;

/// Friction without a spring (doc 3.2): `|v_tr| = sqrt(v_tr·v_tr)`, `Ft_max = μ|Fn|`;
/// `γ = Ft_max/|v_tr|` if `Ft_max < gammat |v_tr|`, else `γ = gammat` (kg/s);
/// `Ft = -γ v_tr` (N); torques as for `history` with `c_i`, `c_j`.
#[derive(Clone, Debug)]
pub struct NoHistory {
    /// `coefficientFriction` per type pair.
    pub friction: PairTable,
}

impl NoHistory {
    /// Reads `coefficientFriction`.
    pub fn new(m: &Materials) -> Result<Self, String> {
        Ok(NoHistory {
            friction: m.friction("tangential no_history")?,
        })
    }
}

impl TangentialModel for NoHistory {
    const NAME: &'static str = "no_history";

    #[inline(always)]
    fn touching(&self, c: &Contact, _history: &mut [f64], acc: &mut Forces) {
        let v = c.vtr;
        let vrel = (v.x * v.x + v.y * v.y + v.z * v.z).sqrt();
        let ft_friction = self.friction.at(c.tp) * c.fn_.abs();
        let gamma = if ft_friction < c.gammat * vrel {
            ft_friction / vrel
        } else {
            c.gammat
        };
        let ft = Vec3::new(-gamma * v.x, -gamma * v.y, -gamma * v.z);
        acc.add_tangential(c, ft);
    }
}
