//! `rolling_friction epsd2`: elastic-plastic spring rolling resistance with `kr = kt R*²`
//! (docs/dev/liggghts-behaviour.md 4.2; manual gran_rolling_friction_epsd2).

use super::RollingModel;
use crate::contact::materials::{Materials, PairTable};
use crate::contact::real::{per_component, Real};
use crate::contact::record::{Contact, Forces};
use crate::contact::spec::ModelOptions;
use crate::contact::HistorySlot;
use crate::engine::particles::Vec3;

/// EPSD2 rolling spring (doc 4.2). History: the previous spring torque `M_old` (N m,
/// 3 values, antisymmetric: the partner sees `-M_old`). Relative rotation rate: pair
/// `ω_i - ω_j`, wall the scaled `w = c ω_i / r_w` ([`rolling_rate`]); the torque
/// [`rolling_spring`] with [`epsd2_stiffness`]; if updating: `M_old ← M`. No dashpot.
/// `T_i -= M`, `T_j += M`. The kernel's packed path evaluates it four contacts at a time
/// ([`RollingModel::as_epsd2`]).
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
/// spin `c ω_i / r_w` (doc 4.2, 4.3), through [`tangential_rate`].
#[inline(always)]
pub fn rolling_rate(c: &Contact, torsion_torque: bool) -> Vec3 {
    let w = if c.is_wall {
        c.wr
    } else {
        c.omega_i - c.omega_j
    };
    let a = |v: &Vec3| [v.x, v.y, v.z];
    Vec3::from(tangential_rate(a(&w), a(&c.en), torsion_torque))
}

/// The rotation rate `w` (1/s) a rolling spring integrates about the unit normal `n`: `w`
/// itself with `torsionTorque`, else its tangential part `w - n (w·n)` (as
/// [`crate::contact::record::remove_normal`] computes it), for one contact or several.
#[inline(always)]
pub fn tangential_rate<R: Real>(w: [R; 3], n: [R; 3], torsion_torque: bool) -> [R; 3] {
    if torsion_torque {
        return w;
    }
    let s = w[0] * n[0] + w[1] * n[1] + w[2] * n[2];
    per_component(|k| w[k] - n[k] * s)
}

/// The elastic-plastic rolling spring of EPSD2 and EPSD, for one contact or several
/// ([`Real`]): `M = M_old + w_t (dt kr)` for the stored torque `M_old` (N m), the rate `w_t`
/// ([`tangential_rate`], 1/s), the rolling stiffness `kr` (N m) and the time step `dt` (s);
/// then, with `M_max = (|Fn| R*) μr` for the normal force `Fn` (N), `R*` (m) and `μr`
/// (`coefficientRollingFriction`), `M ← M (M_max/|M|)` if `|M| > M_max` (doc 4.2, 4.3).
/// Returns `M` and whether it was limited; the caller stores `M` as the new `M_old` when
/// updating histories and applies `T_i -= M`, `T_j += M`.
#[inline(always)]
pub fn rolling_spring<R: Real>(
    m_old: [R; 3],
    wt: [R; 3],
    kr: R,
    dt: R,
    (fn_, reff, rmu): (R, R, R),
) -> ([R; 3], R::Mask) {
    let step = dt * kr;
    let m = per_component(|k| m_old[k] + wt[k] * step);
    let mag = (m[0] * m[0] + m[1] * m[1] + m[2] * m[2]).sqrt();
    let max = fn_.abs() * reff * rmu;
    let limited = mag.gt(max);
    let m = R::select3(
        limited,
        || {
            let factor = max / mag;
            per_component(|k| m[k] * factor)
        },
        || m,
    );
    (m, limited)
}

/// EPSD2's rolling stiffness `kr = (kt R*) R*` (N m) from the tangential stiffness `kt`
/// (N/m) and `R*` (m) (doc 4.2).
#[inline(always)]
pub fn epsd2_stiffness<R: Real>(kt: R, reff: R) -> R {
    kt * reff * reff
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
        let wt = rolling_rate(c, self.torsion_torque);
        let m_old = [history[0], history[1], history[2]];
        let rmu = self.rolling_friction.at(c.tp);
        let kr = epsd2_stiffness(c.kt, c.reff);
        let (m, _) = rolling_spring(m_old, [wt.x, wt.y, wt.z], kr, c.dt, (c.fn_, c.reff, rmu));
        if c.update {
            history[..3].copy_from_slice(&m);
        }
        acc.add_rolling(c, Vec3::from(m));
    }

    fn as_epsd2(&self) -> Option<&Epsd2> {
        Some(self)
    }

    #[inline(always)]
    fn close(&self, history: &mut [f64]) {
        history[..3].fill(0.0);
    }
}
