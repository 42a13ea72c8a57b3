//! `tangential off`: no tangential force. This is LIGGGHTS 3.8's default when a
//! `pair_style gran` or `fix wall/gran` line names no tangential model (checked by running
//! the installed `liggghts` on decks with and without `tangential history`: without it the
//! tangential force is exactly zero).

use super::TangentialModel;
use crate::contact::record::{Contact, Forces};

/// No tangential force and no torque from friction.
#[derive(Clone, Copy, Debug, Default)]
pub struct TangentialOff;

impl TangentialModel for TangentialOff {
    const NAME: &'static str = "off";

    #[inline(always)]
    fn touching(&self, _c: &Contact, _history: &mut [f64], _acc: &mut Forces) {}
}
