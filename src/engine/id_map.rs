//! The map from particle IDs to indices (`atom_modify map array|hash`, manual atom_modify).
//!
//! `array` keeps one entry per ID up to the largest ID (4 bytes each): the fastest lookup,
//! with memory proportional to the largest ID. `hash` keeps a hash table with memory
//! proportional to the number of particles (about 24 bytes each), for sparse IDs. LIGGGHTS
//! allocates no map for granular atom styles unless asked; wetdem needs one (commands look
//! particles up by ID, `set atom`, `group id`, the pair list's history carry-over) and uses
//! `array` when the deck does not choose.

use std::collections::HashMap;

/// How IDs are looked up.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MapStyle {
    /// A dense table indexed by ID.
    #[default]
    Array,
    /// A hash table.
    Hash,
}

/// Marks an ID without a particle in the array map.
const NONE: u32 = u32::MAX;

/// ID -> index.
#[derive(Clone, Debug)]
pub enum IdMap {
    /// `map array`: `table[id]` is the index or `NONE`.
    Array(Vec<u32>),
    /// `map hash`.
    Hash(HashMap<i64, u32>),
}

impl Default for IdMap {
    fn default() -> Self {
        IdMap::new(MapStyle::default())
    }
}

impl IdMap {
    /// An empty map of this style.
    pub fn new(style: MapStyle) -> Self {
        match style {
            MapStyle::Array => IdMap::Array(Vec::new()),
            MapStyle::Hash => IdMap::Hash(HashMap::new()),
        }
    }

    /// The style.
    pub fn style(&self) -> MapStyle {
        match self {
            IdMap::Array(_) => MapStyle::Array,
            IdMap::Hash(_) => MapStyle::Hash,
        }
    }

    /// Records that `id` (>= 1) is at `index`.
    pub fn insert(&mut self, id: i64, index: usize) {
        match self {
            IdMap::Array(table) => {
                let slot = id as usize;
                if slot >= table.len() {
                    table.resize(slot + 1, NONE);
                }
                table[slot] = index as u32;
            }
            IdMap::Hash(map) => {
                map.insert(id, index as u32);
            }
        }
    }

    /// The index of `id`.
    pub fn get(&self, id: i64) -> Option<usize> {
        match self {
            IdMap::Array(table) => {
                let slot = usize::try_from(id).ok()?;
                table
                    .get(slot)
                    .copied()
                    .filter(|&k| k != NONE)
                    .map(|k| k as usize)
            }
            IdMap::Hash(map) => map.get(&id).map(|&k| k as usize),
        }
    }

    /// Rebuilds the map for particles with these IDs, in index order.
    pub fn rebuild(&mut self, ids: &[i64]) {
        match self {
            IdMap::Array(table) => {
                table.clear();
                let max = ids.iter().copied().max().unwrap_or(0).max(0) as usize;
                table.resize(max + 1, NONE);
                for (k, &id) in ids.iter().enumerate() {
                    table[id as usize] = k as u32;
                }
            }
            IdMap::Hash(map) => {
                map.clear();
                map.extend(ids.iter().enumerate().map(|(k, &id)| (id, k as u32)));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_styles_find_the_same_indices() {
        for style in [MapStyle::Array, MapStyle::Hash] {
            let mut map = IdMap::new(style);
            map.rebuild(&[5, 2, 9]);
            assert_eq!(map.get(9), Some(2), "{style:?}");
            assert_eq!(map.get(3), None, "{style:?}");
            assert_eq!(map.get(100), None, "{style:?}");
            assert_eq!(map.get(-1), None, "{style:?}");
            map.insert(3, 3);
            assert_eq!(map.get(3), Some(3), "{style:?}");
            map.rebuild(&[9]);
            assert_eq!(map.get(5), None, "{style:?}");
            assert_eq!(map.get(9), Some(0), "{style:?}");
            assert_eq!(map.style(), style);
        }
    }
}
