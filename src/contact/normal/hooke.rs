//! `model hooke`: linear spring with stiffness from a characteristic impact velocity
//! (docs/dev/liggghts-behaviour.md 2.1; manual gran_model_hooke).

use super::hertz::Coefficients;
use super::{NormalModel, Packable};
use crate::contact::materials::{Materials, PairTable};
use crate::contact::real::Real;
use crate::contact::record::Contact;
use crate::contact::spec::ModelOptions;

/// The `ktToKnUser` factor, the literal LIGGGHTS uses for 2/7 (doc 2.1).
pub const KT_TO_KN_USER: f64 = 0.285714286;

/// `kn = (16/15) s Y* (15 m* v_c² / (16 s Y*))^0.2` with `s = sqrt(R*)` (N/m), evaluated
/// `((16/15)·s)·Y*·pow((((15·m*)·v_c)·v_c) / ((16·s)·Y*), 0.2)` (doc 2.1). Independent of δ.
/// For one contact or several ([`Real`]).
#[inline(always)]
pub fn hooke_kn<R: Real>(reff: R, meff: R, yeff: R, char_vel: f64) -> R {
    let sqrtval = reff.sqrt();
    let v = R::splat(char_vel);
    R::splat(16.0 / 15.0)
        * sqrtval
        * yeff
        * (R::splat(15.0) * meff * v * v / (R::splat(16.0) * sqrtval * yeff)).powf(0.2)
}

/// Hooke normal model (doc 2.1, SI units): `kn` from [`hooke_kn`], `kt = kn`
/// (`ktToKnUser on`: `kt = 0.285714286 kn`), `L = ln e`,
/// `gamman = sqrt(4 m* kn L² / (L² + π²))`, `gammat = gamman` (0 with
/// `tangential_damping off`), `Fn = -gamman v_n + kn δ`.
#[derive(Clone, Debug)]
pub struct Hooke {
    /// `Y*` per type pair (Pa).
    pub yeff: PairTable,
    /// `ln e` per type pair.
    pub log_e: PairTable,
    /// `characteristicVelocity` (m/s).
    pub char_vel: f64,
    /// `ktToKnUser` (default off).
    pub kt_to_kn_user: bool,
    /// `tangential_damping` (default on).
    pub tangential_damping: bool,
    /// `limitForce` (default off).
    pub limit_force: bool,
}

impl Hooke {
    /// Builds the tables from `youngsModulus`, `poissonsRatio`, `coefficientRestitution`,
    /// `characteristicVelocity`.
    pub fn new(options: &ModelOptions, m: &Materials) -> Result<Self, String> {
        let who = "model hooke";
        Ok(Hooke {
            yeff: m.effective_youngs_modulus(who)?,
            char_vel: m.characteristic_velocity(who)?,
            log_e: m.log_restitution(who)?,
            kt_to_kn_user: options.kt_to_kn_user,
            tangential_damping: options.tangential_damping,
            limit_force: options.limit_force,
        })
    }
}

impl Hooke {
    /// The coefficients of doc 2.1 for `Y*` and `ln e` of the type pair, `R*` (m) and `m*`
    /// (kg), each product evaluated left to right as written on [`Hooke`]; for one contact
    /// or several ([`Real`]).
    #[inline(always)]
    pub fn coefficients<R: Real>(&self, yeff: R, log_e: R, reff: R, meff: R) -> Coefficients<R> {
        let kn = hooke_kn(reff, meff, yeff, self.char_vel);
        let kt = if self.kt_to_kn_user {
            kn * R::splat(KT_TO_KN_USER)
        } else {
            kn
        };
        let l2 = log_e * log_e;
        let pi = std::f64::consts::PI;
        let gamman = (R::splat(4.0) * meff * kn * l2 / (l2 + R::splat(pi * pi))).sqrt();
        Coefficients::new(kn, kt, gamman, self.tangential_damping.then_some(gamman))
    }
}

impl NormalModel for Hooke {
    const NAME: &'static str = "hooke";

    #[inline(always)]
    fn touching(&self, c: &mut Contact, _history: &mut [f64]) {
        let tp = c.tp;
        let k = self.coefficients(self.yeff.at(tp), self.log_e.at(tp), c.reff, c.meff);
        k.set_on(c, self.limit_force);
    }

    fn packable(&self) -> Option<Packable<'_>> {
        Some(Packable::Hooke(self))
    }

    fn stress_strain_exponent(&self) -> f64 {
        1.0
    }

    fn effective_youngs_modulus(&self, tp: usize) -> Option<f64> {
        Some(self.yeff.at(tp))
    }
}
