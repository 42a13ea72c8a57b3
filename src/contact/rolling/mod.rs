//! Rolling-resistance models (`rolling_friction ...`), docs/dev/liggghts-behaviour.md
//! section 4; manual gran_rolling_friction_cdt, _epsd, _epsd2.
//!
//! The torque `M` a model computes is applied as `T_i -= M`, `T_j += M` after the
//! tangential torques ([`Forces::add_rolling`]).

pub mod cdt;
pub mod epsd;
pub mod epsd2;
pub mod off;

pub use cdt::Cdt;
pub use epsd::Epsd;
pub use epsd2::Epsd2;
pub use off::RollingOff;

use super::record::{Contact, Forces};
use super::HistorySlot;

/// A rolling-resistance law; runs last in the contact pipeline.
pub trait RollingModel: Send + Sync + 'static {
    /// The model's name as written after `rolling_friction`.
    const NAME: &'static str;
    /// Whether this is the `off` model, which adds nothing (the kernel's packed path
    /// evaluates contacts without rolling resistance or with EPSD2's).
    const OFF: bool = false;
    /// The per-contact history values this model keeps.
    const HISTORY: &'static [HistorySlot] = &[];

    /// Adds the rolling torque of a touching contact to `acc`.
    fn touching(&self, c: &Contact, history: &mut [f64], acc: &mut Forces);

    /// LIGGGHTS's `surfacesClose` hook for a near, non-touching contact.
    #[inline(always)]
    fn close(&self, _history: &mut [f64]) {}

    /// This model as EPSD2, whose law the kernel also evaluates four contacts at a time;
    /// `None` for the others.
    fn as_epsd2(&self) -> Option<&Epsd2> {
        None
    }
}
