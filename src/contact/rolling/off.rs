//! `rolling_friction off` (the default): no rolling torque.

use super::RollingModel;
use crate::contact::record::{Contact, Forces};

/// No rolling resistance.
#[derive(Clone, Copy, Debug, Default)]
pub struct RollingOff;

impl RollingModel for RollingOff {
    const NAME: &'static str = "off";
    const OFF: bool = true;

    #[inline(always)]
    fn touching(&self, _c: &Contact, _history: &mut [f64], _acc: &mut Forces) {}
}
