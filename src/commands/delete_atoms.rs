//! `delete_atoms group G | region R | overlap CUTOFF G1 G2 [compress yes|no] [mol yes|no]`
//! (delete_atoms.html): removes particles, keeping every fix's per-particle state aligned
//! ([`crate::engine::Simulation::remove_particles`]).
//!
//! * `group G`: the particles of group G; `region R`: those inside region R.
//! * `overlap CUTOFF G1 G2`: for each particle i of G1 in particle order that is still there,
//!   if some other remaining particle j of G2 is closer than CUTOFF (`r^2 < CUTOFF^2`,
//!   minimum image across periodic boundaries), i is deleted. With G1 = G2 this leaves no
//!   pair closer than CUTOFF. Prints `System init for delete_atoms ...` first, as LIGGGHTS.
//!
//! `compress yes` (the default) renumbers the remaining particles 1..N in their order; the
//! pair contact histories are then dropped, since they are keyed by particle ID. `mol` has
//! no effect (granular particles have no molecules). Prints
//! `Deleted N atoms, new total = M`.

use crate::contact::geometry::pair_delta;
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::neighbor::{find_pairs, NeighborSettings};
use crate::regions::RegionContext;
use crate::session::Session;

/// `delete_atoms STYLE ARGS [compress yes|no] [mol yes|no]`.
pub fn delete_atoms(s: &mut Session, a: Args) -> DeckResult<()> {
    let style = a.choice(0, "style", &["group", "region", "overlap", "porosity"])?;
    let n = s.sim.particles.len();
    let (doomed, keywords_at) = match style {
        "group" => {
            let bit = s.group_bit(a.word(1, "group ID")?)?;
            let p = &s.sim.particles;
            ((0..n).map(|i| p.mask[i] & bit != 0).collect::<Vec<_>>(), 2)
        }
        "region" => {
            let ctx = RegionContext::new(None, None, &s.sim.regions);
            let region = ctx.region(a.word(1, "region ID")?)?;
            let p = &s.sim.particles;
            ((0..n).map(|i| region.contains(&p.x[i])).collect(), 2)
        }
        "overlap" => {
            let cutoff = a.positive_f64(1, "cutoff")?;
            let g1 = s.group_bit(a.word(2, "first group ID")?)?;
            let g2 = s.group_bit(a.word(3, "second group ID")?)?;
            s.console.line("System init for delete_atoms ...");
            (overlapping(s, cutoff, g1, g2), 4)
        }
        _ => return Err(a.words[0].error("not supported yet: delete_atoms porosity")),
    };
    let mut compress = true;
    let mut i = keywords_at;
    while i < a.len() {
        match a.choice(i, "keyword", &["compress", "mol"])? {
            "compress" => compress = a.yes_no(i + 1, "compress")?,
            _ => {
                a.yes_no(i + 1, "mol")?;
            }
        }
        i += 2;
    }
    let keep: Vec<bool> = doomed.iter().map(|&d| !d).collect();
    let deleted = doomed.iter().filter(|&&d| d).count();
    s.sim.remove_particles(&keep);
    if compress {
        s.sim.particles.renumber();
        if let Some(pair) = s.sim.pair.as_mut() {
            pair.list = None;
        }
    }
    s.console.line(&format!(
        "Deleted {deleted} atoms, new total = {}",
        s.sim.particles.len()
    ));
    Ok(())
}

/// Which particles `overlap CUTOFF G1 G2` deletes (see the module documentation).
fn overlapping(s: &Session, cutoff: f64, g1: u32, g2: u32) -> Vec<bool> {
    let p = &s.sim.particles;
    let mut doomed = vec![false; p.len()];
    let Some(domain) = &s.sim.domain else {
        return doomed;
    };
    let search = NeighborSettings {
        skin: cutoff,
        exclude_types: Vec::new(),
        exclude_groups: Vec::new(),
        ..s.sim.neighbor.clone()
    };
    let mut partners = vec![Vec::new(); p.len()];
    for (i, j) in find_pairs(p, domain, &search, 0.0).pairs() {
        let d = pair_delta(domain, &p.x[i], &p.x[j]);
        if d.x * d.x + d.y * d.y + d.z * d.z < cutoff * cutoff {
            partners[i].push(j);
            partners[j].push(i);
        }
    }
    for i in 0..p.len() {
        if p.mask[i] & g1 == 0 {
            continue;
        }
        partners[i].sort_unstable();
        doomed[i] = partners[i]
            .iter()
            .any(|&j| !doomed[j] && p.mask[j] & g2 != 0);
    }
    doomed
}
