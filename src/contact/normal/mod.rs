//! Normal contact models (`model ...` of `pair_style gran` and `fix wall/gran`),
//! docs/dev/liggghts-behaviour.md sections 1 and 2; manual pages gran_model_*.
//!
//! A normal model sets `Fn`, `kn`, `kt`, `gamman`, `gammat` in the shared [`Contact`] record;
//! the kernel then adds `Fn n` to the force accumulator (doc 1.3) before cohesion.

pub mod hertz;
pub mod hertz_stiffness;
pub mod hooke;
pub mod hooke_hysteresis;
pub mod hooke_stiffness;

pub use hertz::Hertz;
pub use hertz_stiffness::HertzStiffness;
pub use hooke::Hooke;
pub use hooke_hysteresis::HookeHysteresis;
pub use hooke_stiffness::HookeStiffness;

use super::real::Real;
use super::record::Contact;
use super::HistorySlot;

/// A normal contact law. Implementations are plain data (material tables and switches);
/// the kernel is generic over them, so the calls are inlined.
pub trait NormalModel: Send + Sync + 'static {
    /// The model's name as written after `model`.
    const NAME: &'static str;
    /// The per-contact history values this model keeps (doubles, at the start of the
    /// contact's history block).
    const HISTORY: &'static [HistorySlot] = &[];

    /// Evaluates a touching contact (`δ > 0`, pair `r² < (R_i+R_j)²`, wall `gap <= 0`):
    /// sets `c.fn_` (N), `c.kn`, `c.kt` (N/m), `c.gamman`, `c.gammat` (kg/s).
    fn touching(&self, c: &mut Contact, history: &mut [f64]);

    /// A pair that is close but not touching (only with a cohesion range factor > 1):
    /// LIGGGHTS's `surfacesClose` hook, e.g. hooke/hysteresis resets `δmax`.
    #[inline(always)]
    fn close(&self, _history: &mut [f64]) {}

    /// Exponent of the stress-strain law: 1.5 for Hertz-type, 1 for Hooke-type models
    /// (doc 1.6; used by heat conduction and similar features).
    fn stress_strain_exponent(&self) -> f64;

    /// The effective Young's modulus `Y*` (Pa) for a pair index, if this model uses one
    /// (hertz, hooke, hooke/hysteresis); used by `fix check/timestep/gran`.
    fn effective_youngs_modulus(&self, _tp: usize) -> Option<f64> {
        None
    }

    /// This model as one whose formulas the kernel also evaluates four contacts at a time;
    /// `None` for the others.
    fn packable(&self) -> Option<Packable<'_>> {
        None
    }
}

/// A normal model the kernel's packed path evaluates (four contacts at a time): its
/// coefficients are a function of the type pair's tables, `R*` and `m*` (and `δ` for Hertz),
/// and it keeps no history.
#[derive(Clone, Copy, Debug)]
pub enum Packable<'a> {
    /// `model hertz`.
    Hertz(&'a Hertz),
    /// `model hooke`.
    Hooke(&'a Hooke),
}

impl Packable<'_> {
    /// The model's `limitForce` switch.
    pub fn limit_force(&self) -> bool {
        match self {
            Packable::Hertz(h) => h.limit_force,
            Packable::Hooke(h) => h.limit_force,
        }
    }
}

/// `Fn = (-gamman v_n) + kn δ`, set to 0 when negative if `limit_force` (doc 1.3):
/// the damping term first, then the elastic term, then summed.
#[inline(always)]
pub fn damped_spring<R: Real>(gamman: R, vn: R, kn: R, deltan: R, limit_force: bool) -> R {
    let damping = -gamman * vn;
    let elastic = kn * deltan;
    let f = damping + elastic;
    if limit_force {
        R::select(f.lt(R::splat(0.0)), R::splat(0.0), f)
    } else {
        f
    }
}
