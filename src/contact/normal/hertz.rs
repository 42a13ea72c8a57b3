//! `model hertz`: Hertz-Mindlin with damping from the restitution coefficient
//! (docs/dev/liggghts-behaviour.md 1.1–1.3; manual gran_model_hertz).

use super::{damped_spring, NormalModel, Packable};
use crate::contact::materials::{Materials, PairTable, SQRT_FIVE_OVER_SIX};
use crate::contact::real::Real;
use crate::contact::record::Contact;
use crate::contact::spec::ModelOptions;

/// Hertz normal model. Per contact (doc 1.2, SI units):
/// `s = sqrt(R* δ)`, `Sn = 2 Y* s`, `St = 8 G* s`, `kn = (4/3) Y* s`, `kt = St`,
/// `gamman = -2 sqrt(5/6) β sqrt(Sn m*)`, `gammat = -2 sqrt(5/6) β sqrt(St m*)` (0 with
/// `tangential_damping off`), `Fn = -gamman v_n + kn δ` (doc 1.3).
#[derive(Clone, Debug)]
pub struct Hertz {
    /// `Y*` per type pair (Pa).
    pub yeff: PairTable,
    /// `G*` per type pair (Pa).
    pub geff: PairTable,
    /// `β = ln e / sqrt(ln² e + π²)` per type pair (dimensionless, < 0).
    pub beta: PairTable,
    /// `tangential_damping` (default on).
    pub tangential_damping: bool,
    /// `limitForce` (default off): no attractive normal force.
    pub limit_force: bool,
}

impl Hertz {
    /// Builds the tables from `youngsModulus`, `poissonsRatio`, `coefficientRestitution`.
    pub fn new(options: &ModelOptions, m: &Materials) -> Result<Self, String> {
        let who = "model hertz";
        Ok(Hertz {
            yeff: m.effective_youngs_modulus(who)?,
            geff: m.effective_shear_modulus(who)?,
            beta: m.beta(who)?,
            tangential_damping: options.tangential_damping,
            limit_force: options.limit_force,
        })
    }
}

/// The stiffnesses (N/m) and damping coefficients (kg/s) of a contact (Hertz or Hooke).
#[derive(Clone, Copy, Debug)]
pub struct Coefficients<R> {
    /// `kn`.
    pub kn: R,
    /// `kt`.
    pub kt: R,
    /// `gamman`.
    pub gamman: R,
    /// `gammat`.
    pub gammat: R,
}

impl<R: Real> Coefficients<R> {
    /// `kn`, `kt`, `gamman` and `gammat`, which is 0 if `None` (`tangential_damping off`).
    #[inline(always)]
    pub fn new(kn: R, kt: R, gamman: R, gammat: Option<R>) -> Self {
        Coefficients {
            kn,
            kt,
            gamman,
            gammat: gammat.unwrap_or(R::splat(0.0)),
        }
    }
}

impl Coefficients<f64> {
    /// Sets the contact's normal force `Fn` ([`damped_spring`] of its `v_n` and `δ`) and
    /// these coefficients.
    #[inline(always)]
    pub fn set_on(self, c: &mut Contact, limit_force: bool) {
        c.fn_ = damped_spring(self.gamman, c.vn, self.kn, c.deltan, limit_force);
        c.kn = self.kn;
        c.kt = self.kt;
        c.gamman = self.gamman;
        c.gammat = self.gammat;
    }
}

impl Hertz {
    /// The coefficients of doc 1.2 for `Y*`, `G*`, `β` of the type pair, `R*` (m), `m*`
    /// (kg) and the overlap `δ` (m), each product evaluated left to right as written on
    /// [`Hertz`]; for one contact or several ([`Real`]).
    #[inline(always)]
    pub fn coefficients<R: Real>(
        &self,
        yeff: R,
        geff: R,
        beta: R,
        reff: R,
        meff: R,
        deltan: R,
    ) -> Coefficients<R> {
        let sqrtval = (reff * deltan).sqrt();
        let sn = R::splat(2.0) * yeff * sqrtval;
        let st = R::splat(8.0) * geff * sqrtval;
        let kn = R::splat(4.0 / 3.0) * yeff * sqrtval;
        let kt = st;
        let damping = R::splat(-2.0 * SQRT_FIVE_OVER_SIX) * beta;
        let gamman = damping * (sn * meff).sqrt();
        let gammat = self
            .tangential_damping
            .then(|| damping * (st * meff).sqrt());
        Coefficients::new(kn, kt, gamman, gammat)
    }
}

impl NormalModel for Hertz {
    const NAME: &'static str = "hertz";

    #[inline(always)]
    fn touching(&self, c: &mut Contact, _history: &mut [f64]) {
        let tp = c.tp;
        let k = self.coefficients(
            self.yeff.at(tp),
            self.geff.at(tp),
            self.beta.at(tp),
            c.reff,
            c.meff,
            c.deltan,
        );
        k.set_on(c, self.limit_force);
    }

    fn packable(&self) -> Option<Packable<'_>> {
        Some(Packable::Hertz(self))
    }

    fn stress_strain_exponent(&self) -> f64 {
        1.5
    }

    fn effective_youngs_modulus(&self, tp: usize) -> Option<f64> {
        Some(self.yeff.at(tp))
    }
}
