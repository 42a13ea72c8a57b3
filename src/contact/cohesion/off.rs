//! `cohesion off` (the default): no cohesive force.

use super::CohesionModel;
use crate::contact::record::{Contact, Forces};

/// No cohesion.
#[derive(Clone, Copy, Debug, Default)]
pub struct CohesionOff;

impl CohesionModel for CohesionOff {
    const NAME: &'static str = "off";
    const OFF: bool = true;
    type Scratch = ();

    #[inline(always)]
    fn touching(&self, _c: &mut Contact, _history: &mut [f64], _s: &mut (), _acc: &mut Forces) {}
}
