//! Tangential (friction) models (`tangential ...`), docs/dev/liggghts-behaviour.md
//! section 3; manual gran_tangential_history, gran_tangential_no_history.

pub mod history;
pub mod no_history;
pub mod off;

pub use history::History;
pub use no_history::NoHistory;
pub use off::TangentialOff;

use super::record::{Contact, Forces};
use super::HistorySlot;

/// A tangential contact law. It runs after the normal and cohesion models and reads
/// `Fn`, `kt`, `gammat` from the record.
pub trait TangentialModel: Send + Sync + 'static {
    /// The model's name as written after `tangential`.
    const NAME: &'static str;
    /// The per-contact history values this model keeps.
    const HISTORY: &'static [HistorySlot] = &[];

    /// Adds the tangential force and its torques of a touching contact to `acc`.
    fn touching(&self, c: &Contact, history: &mut [f64], acc: &mut Forces);

    /// LIGGGHTS's `surfacesClose` hook for a near, non-touching contact.
    #[inline(always)]
    fn close(&self, _history: &mut [f64]) {}

    /// This model as the shear-history model, whose formulas the kernel also evaluates
    /// four contacts at a time; `None` for the others.
    fn as_history(&self) -> Option<&History> {
        None
    }
}
