//! `tangential history`: incrementally integrated shear spring with Coulomb limit
//! (docs/dev/liggghts-behaviour.md 3.1; manual gran_tangential_history).

use super::TangentialModel;
use crate::contact::materials::{Materials, PairTable};
use crate::contact::real::{per_component, Real};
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
        let v = |a: &Vec3| [a.x, a.y, a.z];
        let (ft, u) = shear_spring(
            [history[0], history[1], history[2]],
            v(&c.en),
            v(&c.vtr),
            c.kt,
            c.gammat,
            self.friction.at(c.tp),
            c.fn_,
            c.dt,
            c.update,
        );
        if c.update {
            history[..3].copy_from_slice(&u);
        }
        acc.add_tangential(c, Vec3::new(ft[0], ft[1], ft[2]));
    }

    fn as_history(&self) -> Option<&History> {
        Some(self)
    }

    #[inline(always)]
    fn close(&self, history: &mut [f64]) {
        history[..3].fill(0.0);
    }
}

/// Steps 1–3 of [`History`] for the stored shear displacement `u` (m), the unit normal `n`,
/// the tangential velocity `v_tr` (m/s), `kt` (N/m), `gammat` (kg/s), `μ`, `Fn` (N) and
/// the time step `dt` (s), for one contact or several ([`Real`]): returns `Ft` (N) and
/// the new `u`, which the caller stores if `update`. One contact computes the outcome of
/// the Coulomb test it takes; four compute both and select ([`Real::select3`]).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn shear_spring<R: Real>(
    u: [R; 3],
    n: [R; 3],
    vtr: [R; 3],
    kt: R,
    gammat: R,
    xmu: R,
    fn_: R,
    dt: R,
    update: bool,
) -> ([R; 3], [R; 3]) {
    let mut u = u;
    if update {
        for k in 0..3 {
            u[k] = u[k] + vtr[k] * dt;
        }
        let rsht = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
        for k in 0..3 {
            u[k] = u[k] - rsht * n[k];
        }
    }
    let shrmag = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
    let fn_abs = fn_.abs();
    let sliding = (kt * shrmag).gt(xmu * fn_abs);
    let moving = shrmag.ne(R::splat(0.0));
    let ft = R::select3(
        sliding,
        || {
            let ratio = xmu * fn_abs / (kt * shrmag);
            per_component(|k| R::select(moving, -(kt * u[k]) * ratio, R::splat(0.0)))
        },
        || per_component(|k| -(kt * u[k]) - gammat * vtr[k]),
    );
    if update {
        u = R::select3(sliding & moving, || per_component(|k| -ft[k] / kt), || u);
    }
    (ft, u)
}
