//! `fix ID group property/atom NAME scalar|vector RESTART GHOST REVERSE V1 [V2 ...]`
//! (fix_property.html): reserves the per-particle property NAME (a column of
//! [`crate::engine::particles::Properties`]) with one value per particle (`scalar`, exactly
//! one default) or as many as defaults are given (`vector`). Every particle, present or
//! inserted later, starts with the defaults; `set ... property/atom NAME V` changes them.
//! A first default `none` (the ParScale tutorial decks write `scalar no yes no none`) gives
//! no defaults: LIGGGHTS 3.8 then leaves the values uninitialised (a deck read 6.9e-310),
//! wetdem sets them to 0, as many as words were given.
//! The group is ignored: the property exists for all particles, as the manual says.
//!
//! RESTART, GHOST and REVERSE (`yes`/`no`) are checked and have no further effect: wetdem
//! runs on one process (no ghost communication), and restart files carry every property.
//!
//! The property is read as `f_ID` (a scalar property; `f_ID[0]` too, as LIGGGHTS's tutorials
//! write `f_Temp[0]`) or `f_ID[k]`, k = 1..width (a vector property), in dumps, compute
//! reduce and atom-style variables (see [`Simulation::per_atom_property`]).

use super::FixHeader;
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::fix::{Fix, Stages};
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str =
    "fix ID group property/atom NAME scalar|vector yes|no yes|no yes|no DEFAULT...|none";

/// The fix owning a per-particle property.
pub struct PropertyAtom {
    id: String,
    /// The property's name (its column).
    pub name: String,
}

/// Parses the fix and creates the column.
pub fn new(sim: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    let name = a.text(0, "property name")?.to_string();
    let style = a.choice(1, "property style", &["scalar", "vector"])?;
    for (i, what) in [
        (2, "restart"),
        (3, "ghost communication"),
        (4, "reverse communication"),
    ] {
        a.yes_no(i, what)?;
    }
    if style == "scalar" {
        a.expect_count(6, 6)?;
    } else {
        a.expect_count(6, usize::MAX)?;
    }
    let defaults = if a.text(5, "default value")? == "none" {
        vec![0.0; a.len() - 5]
    } else {
        (5..a.len())
            .map(|i| a.f64(i, "default value"))
            .collect::<DeckResult<Vec<f64>>>()?
    };
    if sim.particles.properties.get(&name).is_some() {
        return Err(a.words[0].error(format!("a per-particle property '{name}' exists already")));
    }
    sim.particles.add_property_with(&name, &defaults);
    Ok(Box::new(PropertyAtom {
        id: h.id.clone(),
        name,
    }))
}

impl Fix for PropertyAtom {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "property/atom"
    }

    fn stages(&self) -> Stages {
        Stages::NONE
    }

    fn as_any(&self) -> Option<&dyn std::any::Any> {
        Some(self)
    }
}
