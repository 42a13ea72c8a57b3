//! `compute ID group contact/atom` (compute_contact_atom.html): the number of particles each
//! particle of the group touches, `r < R_i + R_j` (LIGGGHTS 3.8, observed: a pair at a gap
//! smaller than the skin does not count); 0 for particles outside the group. Partners count
//! whatever their group.
//!
//! The candidates are the pair list of the last neighbour build while it still holds every
//! pair that can touch; before the first run, or after particles were added, deleted or
//! displaced, they come from a fresh neighbour search.

use super::{Compute, ComputeHeader};
use crate::contact::geometry::pair_delta;
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::neighbor::find_pairs;
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "compute ID group contact/atom";

/// Contact numbers.
pub struct ContactAtom {
    id: String,
    group_bit: u32,
}

/// Parses the compute.
pub fn new(_: &Simulation, h: &ComputeHeader, a: Args) -> DeckResult<Box<dyn Compute>> {
    a.expect_count(0, 0)?;
    Ok(Box::new(ContactAtom {
        id: h.id.clone(),
        group_bit: h.group_bit,
    }))
}

impl Compute for ContactAtom {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "contact/atom"
    }

    fn per_atom(&self, sim: &Simulation, column: Option<usize>) -> Option<Vec<f64>> {
        if column.is_some() {
            return None;
        }
        let p = &sim.particles;
        let Some(domain) = &sim.domain else {
            return Some(vec![0.0; p.len()]);
        };
        let list = sim
            .pair
            .as_ref()
            .and_then(|s| s.list.as_ref())
            .filter(|l| l.owners() == p.len() && sim.neighbor_state.covers(&sim.neighbor, p));
        // Each candidate pair is tested where the list holds it, without collecting the
        // pairs first (a dense bed of 1M particles has 6M entries: 96 MB of index pairs).
        // Counted in integers without branches: the owner's in a register, the partners'
        // in place.
        let touches = |i: usize, j: usize| {
            let d = pair_delta(domain, &p.x[i], &p.x[j]);
            let radsum = p.radius[i] + p.radius[j];
            u32::from(d.x * d.x + d.y * d.y + d.z * d.z < radsum * radsum)
        };
        let mut counts = vec![0u32; p.len()];
        match list {
            Some(l) => {
                for i in 0..p.len() {
                    let mut mine = 0;
                    for &j in l.partners_of(i) {
                        let t = touches(i, j as usize);
                        mine += t;
                        counts[j as usize] += t;
                    }
                    counts[i] += mine;
                }
            }
            None => find_pairs(p, domain, &sim.neighbor, 1.0)
                .pairs()
                .for_each(|(i, j)| {
                    let t = touches(i, j);
                    counts[i] += t;
                    counts[j] += t;
                }),
        }
        let in_group = |i: usize| p.mask[i] & self.group_bit != 0;
        let count = (0..p.len())
            .map(|i| {
                if in_group(i) {
                    f64::from(counts[i])
                } else {
                    0.0
                }
            })
            .collect();
        Some(count)
    }

    fn per_atom_columns(&self) -> Option<usize> {
        Some(0)
    }
}
