//! `atom_modify map array|hash | first GROUP | sort Nfreq binsize` (manual atom_modify):
//! how particles are looked up by ID ([`crate::engine::id_map`]) and how often they are
//! sorted in space ([`crate::engine::sort`]).

use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::id_map::MapStyle;
use crate::engine::sort::SortSettings;
use crate::session::Session;

/// `atom_modify keyword value ...`, keywords in any order. `map` only before the box exists
/// (as LIGGGHTS requires); `first all` is LIGGGHTS's way of saying "no first group";
/// a first group other than `all` is not supported.
pub fn atom_modify(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, usize::MAX)?;
    let mut i = 0;
    while i < a.len() {
        match a.choice(i, "atom_modify keyword", &["map", "first", "sort"])? {
            "map" => {
                let style = match a.choice(i + 1, "map style", &["array", "hash"])? {
                    "array" => MapStyle::Array,
                    _ => MapStyle::Hash,
                };
                if s.sim.domain.is_some() {
                    return Err(a.words[i]
                        .error("atom_modify map must come before the box is created")
                        .hint("move it before create_box or read_data"));
                }
                s.sim.particles.set_map_style(style);
                i += 2;
            }
            "first" => {
                let group = a.text(i + 1, "group name")?;
                if group != "all" {
                    return Err(a.words[i + 1].error(
                        "not supported yet: atom_modify first with a group other than all",
                    ));
                }
                i += 2;
            }
            _ => {
                let every = a.count(i + 1, "sort frequency")?;
                let binsize = a.f64(i + 2, "sort bin size")?;
                if binsize < 0.0 {
                    return Err(a.words[i + 2].error(format!(
                        "the sort bin size must be >= 0 (0 = half the neighbour cutoff), found {binsize}"
                    )));
                }
                s.sim.sort.settings = SortSettings { every, binsize };
                i += 3;
            }
        }
    }
    Ok(())
}
