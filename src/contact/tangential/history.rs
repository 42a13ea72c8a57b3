//! `tangential history`: incrementally integrated shear spring with Coulomb limit
//! (docs/dev/liggghts-behaviour.md 3.1; manual gran_tangential_history).

use super::TangentialModel;
use crate::contact::materials::{Materials, PairTable};
use crate::contact::record::{Contact, Forces};
use crate::contact::HistorySlot;
use crate::engine::particles::Vec3;

/// Shear-history friction (doc 3.1). History: the shear displacement `u` (m, 3 values,
/// antisymmetric: the partner sees `-u`). Per touching step:
/// 1. if updating: `u += v_tr dt`, then `u -= (u·n) n` (no rescaling of the magnitude);
/// 2. `Ft = -kt u` (N);
/// 3. if `kt |u| > μ |Fn|`: `Ft ← Ft (μ|Fn| / (kt|u|))` and, if updating, `u ← -Ft/kt`
///    (no damping while sliding; `Ft = 0` if `|u| = 0`); else `Ft ← Ft - gammat v_tr`;
/// 4. `F_i += Ft`, `T_i += -c_i (n × Ft)`, `F_j += -Ft`, `T_j += -c_j (n × Ft)`.
///
/// `μ = coefficientFriction[itype][jtype]`; `Fn` is the record's normal force (normal
/// model, plus cohesion with `tangential_reduce on`). The history is zeroed by the
/// `surfacesClose` hook (near, non-touching contacts) and by the wall rule of doc 1.4.
#[derive(Clone, Debug)]
pub struct History {
    /// `coefficientFriction` per type pair.
    pub friction: PairTable,
}

impl History {
    /// Reads `coefficientFriction`.
    pub fn new(m: &Materials) -> Result<Self, String> {
        Ok(History {
            friction: m.friction("tangential history")?,
        })
    }
}

impl TangentialModel for History {
    const NAME: &'static str = "history";
    const HISTORY: &'static [HistorySlot] = &[
        HistorySlot::Antisymmetric,
        HistorySlot::Antisymmetric,
        HistorySlot::Antisymmetric,
    ];

    #[inline(always)]
    fn touching(&self, c: &Contact, history: &mut [f64], acc: &mut Forces) {
        let n = c.en;
        let mut u = [history[0], history[1], history[2]];
        if c.update {
            u[0] += c.vtr.x * c.dt;
            u[1] += c.vtr.y * c.dt;
            u[2] += c.vtr.z * c.dt;
            let rsht = u[0] * n.x + u[1] * n.y + u[2] * n.z;
            u[0] -= rsht * n.x;
            u[1] -= rsht * n.y;
            u[2] -= rsht * n.z;
        }
        let shrmag = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
        let kt = c.kt;
        let mut ft = [-(kt * u[0]), -(kt * u[1]), -(kt * u[2])];
        let xmu = self.friction.at(c.tp);
        let fn_abs = c.fn_.abs();
        if kt * shrmag > xmu * fn_abs {
            if shrmag != 0.0 {
                let ratio = xmu * fn_abs / (kt * shrmag);
                ft[0] *= ratio;
                ft[1] *= ratio;
                ft[2] *= ratio;
                if c.update {
                    u[0] = -ft[0] / kt;
                    u[1] = -ft[1] / kt;
                    u[2] = -ft[2] / kt;
                }
            } else {
                ft = [0.0; 3];
            }
        } else {
            ft[0] -= c.gammat * c.vtr.x;
            ft[1] -= c.gammat * c.vtr.y;
            ft[2] -= c.gammat * c.vtr.z;
        }
        if c.update {
            history[..3].copy_from_slice(&u);
        }
        acc.add_tangential(c, Vec3::new(ft[0], ft[1], ft[2]));
    }

    #[inline(always)]
    fn close(&self, history: &mut [f64]) {
        history[..3].fill(0.0);
    }
}
