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
use crate::contact::PairList;
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::neighbor::find_pairs;
use crate::engine::particles::{Particles, Vec3};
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
        let counts = match (list, domain.any_periodic()) {
            (Some(l), false) => count_rows(l, p, |a, b| a - b),
            (Some(l), true) => count_rows(l, p, |a, b| pair_delta(domain, a, b)),
            (None, _) => {
                let mut counts = vec![0u32; p.len()];
                for (i, j) in find_pairs(p, domain, &sim.neighbor, 1.0).pairs() {
                    let t = touches(p, pair_delta(domain, &p.x[i], &p.x[j]), i, j);
                    counts[i] += t;
                    counts[j] += t;
                }
                counts
            }
        };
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

/// 1 if particles `i` and `j`, `d = x_i - x_j` apart, touch (`|d| < R_i + R_j`), else 0.
#[inline(always)]
fn touches(p: &Particles, d: Vec3, i: usize, j: usize) -> u32 {
    let radsum = p.radius[i] + p.radius[j];
    u32::from(d.x * d.x + d.y * d.y + d.z * d.z < radsum * radsum)
}

/// The number of touching partners of each particle among the pairs of `list`, with `delta`
/// giving `x_i - x_j` (the minimum image in a periodic box), monomorphised for each so that
/// a fixed box pays no image test per pair. Counted in integers without branches: the
/// owner's in a register, the partners' in place. (A dense bed of 1M particles, 6M entries:
/// half the samples of a closure that tested the image and reloaded the columns per pair,
/// docs/performance.md, seventh round of 2026-12-24.)
fn count_rows(list: &PairList, p: &Particles, delta: impl Fn(&Vec3, &Vec3) -> Vec3) -> Vec<u32> {
    let mut counts = vec![0u32; p.len()];
    for i in 0..p.len() {
        let xi = p.x[i];
        let mut mine = 0;
        for &j in list.partners_of(i) {
            let j = j as usize;
            let t = touches(p, delta(&xi, &p.x[j]), i, j);
            mine += t;
            counts[j] += t;
        }
        counts[i] += mine;
    }
    counts
}
