//! `global_scalar ID NAME value V`: the specification's way of defining a global scalar
//! (`global_scalar id surfaceLiquidContentInitial value 10`), the same as LIGGGHTS's
//! `fix ID all property/global NAME scalar V`: it creates that fix, so `f_ID` reads the value.

use super::modify::{check_id, existing_fix};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::global_properties::GlobalValue;
use crate::fixes::property_global;
use crate::session::Session;

/// The expected form.
pub const USAGE: &str = "global_scalar ID NAME value V";

/// Defines the scalar property and its fix.
pub fn global_scalar(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(4, 4)?;
    let id = &a.words[0];
    check_id(id, "fix")?;
    let name = a.text(1, "property name")?;
    a.choice(2, "keyword", &["value"])?;
    let value = a.f64(3, "value")?;
    let existing = existing_fix(s, id, "property/global")?;
    let made = property_global::define(&mut s.sim, &id.text, name, GlobalValue::Scalar(value));
    s.sim.define_fix(existing, made);
    Ok(())
}
