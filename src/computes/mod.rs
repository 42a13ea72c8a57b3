//! Compute styles: one file per style, registered by name in [`registry`]. A compute turns
//! the current state into numbers for thermo output, variables and dumps.

pub mod com;
pub mod contact_atom;
pub mod erotate_sphere;
pub mod erotate_sphere_atom;
pub mod ke;
pub mod ke_atom;
pub mod pair_gran_local;
pub mod property_atom;
pub mod reduce;

use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::Simulation;
use crate::registry::{liggghts_names, Registry};

/// A compute.
pub trait Compute: Send + Sync {
    /// The compute ID.
    fn id(&self) -> &str;
    /// Its style name.
    fn style(&self) -> &'static str;
    /// Its global scalar (`c_ID`), if it has one.
    fn scalar(&self, _sim: &Simulation) -> Option<f64> {
        None
    }
    /// Element `index` (1-based) of its global vector (`c_ID[i]`), if it has one.
    fn vector(&self, _sim: &Simulation, _index: usize) -> Option<f64> {
        None
    }
    /// Its per-particle values (`c_ID` or `c_ID[k]` in dumps and atom-style variables): one
    /// value per particle, in particle order, for column `k` (1-based; None for a compute
    /// with a single per-particle value), if it produces per-particle data.
    fn per_atom(&self, _sim: &Simulation, _column: Option<usize>) -> Option<Vec<f64>> {
        None
    }
    /// The shape of its per-particle output: `None` if it has none, `Some(0)` for one value
    /// per particle (`c_ID`), `Some(n)` for an array of n columns (`c_ID[1]` .. `c_ID[n]`).
    fn per_atom_columns(&self) -> Option<usize> {
        None
    }
    /// The number of columns of its local array (one row per entry, e.g. per contact;
    /// `c_ID[k]` in `dump local`), if it has one.
    fn local_columns(&self, _sim: &Simulation) -> Option<usize> {
        None
    }
    /// Its local array, row by row (`local_columns` values per entry); None when it cannot
    /// be computed now (e.g. before the first run has built the contact model).
    fn local(&self, _sim: &Simulation) -> Option<Vec<f64>> {
        None
    }
    /// The atom-style variables (names without `v_`) whose per-particle values its global
    /// values need (compute reduce's `v_NAME` inputs). Such a compute is evaluated through
    /// [`Compute::global_with`] by callers that can evaluate variables (formulas, thermo).
    fn variables(&self) -> Vec<String> {
        Vec::new()
    }
    /// Its global scalar (`index` None) or vector element given the per-particle values of
    /// [`Compute::variables`], in that order.
    fn global_with(
        &self,
        sim: &Simulation,
        index: Option<usize>,
        _values: &[Vec<f64>],
    ) -> Option<f64> {
        match index {
            None => self.scalar(sim),
            Some(i) => self.vector(sim, i),
        }
    }
}

/// What every `compute ID group style` line gives a compute.
#[derive(Clone, Debug)]
pub struct ComputeHeader {
    /// The compute ID.
    pub id: String,
    /// The group's bit.
    pub group_bit: u32,
}

/// Builds a compute from its header and the words after the style name; the simulation is
/// there to check what the compute refers to (other computes, per-particle properties).
pub type ComputeCtor = fn(&Simulation, &ComputeHeader, Args) -> DeckResult<Box<dyn Compute>>;

/// The table of compute styles.
pub fn registry() -> Registry<ComputeCtor> {
    let mut r: Registry<ComputeCtor> =
        Registry::new("compute style", "compute", liggghts_names::COMPUTES);
    r.add("com", com::USAGE, com::new)
        .add("contact/atom", contact_atom::USAGE, contact_atom::new)
        .add("erotate/sphere", erotate_sphere::USAGE, erotate_sphere::new)
        .add(
            "erotate/sphere/atom",
            erotate_sphere_atom::USAGE,
            erotate_sphere_atom::new,
        )
        .add("ke", ke::USAGE, ke::new)
        .add("ke/atom", ke_atom::USAGE, ke_atom::new)
        .add(
            "pair/gran/local",
            pair_gran_local::USAGE,
            pair_gran_local::new,
        )
        .add("property/atom", property_atom::USAGE, property_atom::new)
        .add("reduce", reduce::USAGE, reduce::new);
    r
}
