//! Cohesion models (`cohesion ...`), docs/dev/liggghts-behaviour.md section 5; manual
//! gran_cohesion_sjkr, gran_cohesion_sjkr2.
//!
//! # Adding a cohesion model (e.g. a liquid bridge)
//! One new file here implementing [`CohesionModel`], plus one registry line in
//! `spec.rs` (`CohesionKind` variant + name) and one match arm in `build` (`mod.rs`).
//! The trait covers what wet models need:
//! * per-contact history ([`CohesionModel::HISTORY`], with its sign rule when the pair's
//!   roles swap at a neighbour-list rebuild);
//! * an interaction range beyond contact ([`CohesionModel::range_factor`]): the kernel then
//!   calls [`CohesionModel::close`] for pairs with `(R_i+R_j)² <= r² < (f (R_i+R_j))²`
//!   (LIGGGHTS `rsq < cdf² radsum²`) and for walls with `0 < gap < (f - 1) R`; the pair list
//!   keeps histories of pairs within that range at rebuilds, and the neighbour code must list
//!   pairs up to `f (R_i+R_j) + skin`;
//! * per-particle data (liquid content, fluxes): [`CohesionModel::begin`] reads what it needs
//!   from the particles into its scratch before the loop, the hooks accumulate into the
//!   scratch, [`CohesionModel::end`] writes results back after the loop.

pub mod easo;
pub mod liquid_bridge;
pub mod off;
pub mod sjkr;
pub mod sjkr2;
pub mod washino;

pub use easo::Easo;
pub use off::CohesionOff;
pub use sjkr::Sjkr;
pub use sjkr2::Sjkr2;
pub use washino::Washino;

use super::record::{Contact, Forces};
use super::HistorySlot;
use crate::engine::particles::Particles;

/// A cohesion (adhesion) law; runs after the normal model and before the tangential one
/// (doc 0), so with `tangential_reduce on` it can change the `Fn` the friction sees.
pub trait CohesionModel: Send + Sync + 'static {
    /// The model's name as written after `cohesion`.
    const NAME: &'static str;
    /// Whether this is the `off` model, which adds nothing (the kernel's packed path
    /// evaluates only contacts without rolling resistance and cohesion).
    const OFF: bool = false;
    /// The per-contact history values this model keeps.
    const HISTORY: &'static [HistorySlot] = &[];
    /// Per-pass working data (per-particle snapshots, flux accumulators).
    type Scratch: Default + Send;

    /// Whether `touching`/`close` change scratch data that later contacts of the same pass
    /// read (washino's content limit): such models run the serial pair loop. The others
    /// may have their contacts evaluated in parallel blocks of entries, each block with the
    /// scratch [`Self::fork`] makes from the pass's, merged back in block order by
    /// [`Self::join`].
    const PER_PASS_STATE: bool = false;

    /// The interaction range as a multiple of the contact distance `R_i + R_j` (>= 1);
    /// 1 for dry models. LIGGGHTS's neighbour `contact_distance_factor`.
    #[inline(always)]
    fn range_factor(&self) -> f64 {
        1.0
    }

    /// Prepares the scratch data of one force pass.
    #[inline(always)]
    fn begin(&self, _particles: &Particles) -> Self::Scratch {
        Self::Scratch::default()
    }

    /// The scratch of one block of a parallel pass, from the pass's (see
    /// [`Self::PER_PASS_STATE`]).
    #[inline(always)]
    fn fork(&self, _pass: &Self::Scratch) -> Self::Scratch {
        Self::Scratch::default()
    }

    /// Merges the scratch of a block of a parallel pass into the pass's; called for the
    /// blocks in order.
    #[inline(always)]
    fn join(&self, _pass: &mut Self::Scratch, _block: Self::Scratch) {}

    /// Adds the cohesive force of a touching contact to `acc` (and, if the model's
    /// `tangential_reduce` is on, to `c.fn_`).
    fn touching(
        &self,
        c: &mut Contact,
        history: &mut [f64],
        scratch: &mut Self::Scratch,
        acc: &mut Forces,
    );

    /// Whether [`Self::close`] can act on a pair within range but not touching whose
    /// history is `history`; when false the pair loop skips the pair's kinematics and
    /// `close` (so `close` must then neither add a force nor change any state).
    #[inline(always)]
    fn acts_across_gap(&self, _history: &[f64]) -> bool {
        true
    }

    /// A contact within range but not touching (`δ < 0`; only called when
    /// `range_factor() > 1`). The record holds the geometry and kinematics of the surface
    /// model (`deltan` < 0 is minus the gap) but no normal-model values. Returns whether a
    /// force was added to `acc` (LIGGGHTS `has_force_update`).
    #[inline(always)]
    fn close(
        &self,
        _c: &Contact,
        _history: &mut [f64],
        _scratch: &mut Self::Scratch,
        _acc: &mut Forces,
    ) -> bool {
        false
    }

    /// Finishes the pass: writes per-particle results from the scratch.
    #[inline(always)]
    fn end(&self, _scratch: Self::Scratch, _particles: &mut Particles) {}

    /// Warnings about the model's settings, printed at run set-up.
    fn notes(&self) -> Vec<String> {
        Vec::new()
    }
}
