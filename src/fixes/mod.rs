//! Fix styles: one file per style, registered by name in [`registry`].

pub mod adapt;
pub mod addforce;
pub mod check_timestep_gran;
pub mod freeze;
pub mod gravity;
pub mod heat;
pub mod insert_pack;
pub mod insert_rate_region;
pub mod insertion;
pub mod liquidtransport_evaporation;
pub mod nve_limit;
pub mod nve_sphere;
pub mod particledistribution_discrete;
pub mod particletemplate_sphere;
pub mod property_atom;
pub mod property_global;
pub mod setforce;
pub mod viscous;
pub mod wall_gran;
pub mod wall_reflect;

use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::fix::Fix;
use crate::engine::Simulation;
use crate::regions::{Region, RegionContext};
use crate::registry::{liggghts_names, Registry};

/// The part of a `fix ID group style` line every fix shares.
#[derive(Clone, Debug)]
pub struct FixHeader {
    /// The fix ID.
    pub id: String,
    /// The group's name.
    pub group: String,
    /// The group's bit in the particles' masks.
    pub group_bit: u32,
}

/// Builds a fix from its header and the words after the style name. It may record data in
/// the simulation (a material property, a per-particle column) as it is defined.
pub type FixCtor = fn(&mut Simulation, &FixHeader, Args) -> DeckResult<Box<dyn Fix>>;

/// The table of fix styles.
pub fn registry() -> Registry<FixCtor> {
    let mut r: Registry<FixCtor> = Registry::new("fix style", "fix", liggghts_names::FIXES);
    r.add("adapt", adapt::USAGE, adapt::new)
        .add("addforce", addforce::USAGE, addforce::new)
        .add(
            "check/timestep/gran",
            check_timestep_gran::USAGE,
            check_timestep_gran::new,
        )
        .add("freeze", freeze::USAGE, freeze::new)
        .add("gravity", gravity::USAGE, gravity::new)
        .add("heat/gran", heat::USAGE, heat::new_alias)
        .add("heat/gran/conduction", heat::USAGE, heat::new_conduction)
        .add("insert/pack", insert_pack::USAGE, insert_pack::new)
        .add(
            "insert/rate/region",
            insert_rate_region::USAGE,
            insert_rate_region::new,
        )
        .add(
            "liquidtransport/evaporation",
            liquidtransport_evaporation::USAGE,
            liquidtransport_evaporation::new,
        )
        .add("nve/limit", nve_limit::USAGE, nve_limit::new)
        .add("nve/sphere", nve_sphere::USAGE, nve_sphere::new)
        .add(
            "particledistribution/discrete",
            particledistribution_discrete::USAGE,
            particledistribution_discrete::new_massbased,
        )
        .add(
            "particledistribution/discrete/massbased",
            particledistribution_discrete::USAGE,
            particledistribution_discrete::new_massbased,
        )
        .add(
            "particledistribution/discrete/numberbased",
            particledistribution_discrete::USAGE,
            particledistribution_discrete::new_numberbased,
        )
        .add(
            "particletemplate/sphere",
            particletemplate_sphere::USAGE,
            particletemplate_sphere::new,
        )
        .add("property/atom", property_atom::USAGE, property_atom::new)
        .add(
            "property/global",
            property_global::USAGE,
            property_global::new,
        )
        .add("setforce", setforce::USAGE, setforce::new)
        .add("viscous", viscous::USAGE, viscous::new)
        .add("wall/gran", wall_gran::USAGE, wall_gran::new)
        .add("wall/reflect", wall_reflect::USAGE, wall_reflect::new);
    r
}

/// The optional trailing `region REGION-ID` of a fix (words from `i` on): a copy of the
/// region as defined now, or `None` if the words end at `i`.
pub fn region_keyword(sim: &Simulation, a: Args, i: usize) -> DeckResult<Option<Box<dyn Region>>> {
    if i >= a.len() {
        return Ok(None);
    }
    a.choice(i, "keyword", &["region"])?;
    a.expect_count(i + 2, i + 2)?;
    let ctx = RegionContext::new(None, None, &sim.regions);
    Ok(Some(ctx.region(&a.words[i + 1])?.clone_box()))
}
