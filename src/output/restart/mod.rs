//! Restart snapshots (`write_restart`, `restart N`, `read_restart`; docs/restart.md): one
//! HDF5 file holding everything a run needs to continue exactly where it stopped.
//!
//! Layout (format version 1; vectors are N x 3, per-particle arrays in particle order):
//!
//! ```text
//! /  attributes: format = "wetdem restart", format_version = 1, creator, units,
//!               dimension, atom_style, ntypes, step, dt, time_origin, time_origin_step,
//!               checksum (FNV-1a 64 of the whole content, written last)
//! /box          attributes lo[3], hi[3], initial_lo[3], initial_hi[3], boundary ("ff ff ff")
//! /atom_modify  attributes map, sort_every, sort_binsize
//! /neighbor     attributes skin, delay, every, check, once, forced, ago, cut_neigh_max,
//!               generation, sort_next; datasets exclude_types (K x 2), exclude_groups
//!               (K x 2 group bits), x_hold (N x 3, positions at the last list build),
//!               r_hold (N), sort_bins_lo_inv (6 or 0), sort_bins_n (3 or 0)
//! /particles    attributes count, max_id; datasets id, type, mask, x, v, f, omega,
//!               torque, radius, density, mass, image (N x 3 int64)
//! /particles/properties/<name>   N or N x width; attributes width, defaults
//!               (group attribute `order`: the columns' creation order)
//! /groups       32 strings, the group of each mask bit ("" = free)
//! /global_properties/<name>      values; attributes fix_id, style, size (attribute `order`)
//! /pair         attributes model (the canonical model line), range_factor; datasets
//!               slots (0 symmetric / 1 antisymmetric per history value), owner, partner
//!               (particle indices of each list entry, in list order), history (K x slots)
//! /fixes/<ID>   attributes style, per_particle, keys; one dataset per key of the fix's
//!               [`crate::engine::fix::FixState`] (float64, int64 or a string)
//! /deck/<k>     the text of each deck file read so far (attribute name)
//! ```
//!
//! Regions, computes, variables, dumps and thermo settings are not stored: the deck defines
//! them again, as LIGGGHTS requires. Neither are fixes themselves: the deck defines them
//! again and a fix with the ID and style of a stored one takes its state back
//! ([`resume`]).

pub mod checksum;
pub mod reader;
pub mod resume;
pub mod snapshot;
pub mod writer;

/// The `format` attribute of the root group.
pub const FORMAT: &str = "wetdem restart";

/// The layout version this build writes and reads.
pub const FORMAT_VERSION: i64 = 1;

/// `restart N FILE` / `restart N FILE1 FILE2`: snapshots written during runs.
#[derive(Clone, Debug, Default)]
pub struct Schedule {
    /// Steps between snapshots; 0 = off.
    every: u64,
    /// One file name (with `*` replaced by the step) or two used in turn.
    files: Vec<String>,
    /// Which of the two files comes next.
    next: usize,
}

impl Schedule {
    /// Snapshots every `every` steps into `files` (one or two names); 0 turns them off.
    pub fn new(every: u64, files: Vec<String>) -> Self {
        Schedule {
            every,
            files,
            next: 0,
        }
    }

    /// Whether a snapshot is due at `step` (a multiple of N, as in LIGGGHTS).
    pub fn due(&self, step: i64) -> bool {
        self.on() && step % self.every as i64 == 0
    }

    /// Whether snapshots are written (`restart N` with N > 0).
    pub fn on(&self) -> bool {
        self.every > 0
    }

    /// The file for the snapshot of `step`: the single name with `*` replaced by the step,
    /// or the two names in turn, starting with the first.
    pub fn take_file(&mut self, step: i64) -> String {
        match self.files.as_slice() {
            [one] => file_for_step(one, step),
            files => {
                let name = files[self.next % files.len()].clone();
                self.next = (self.next + 1) % files.len();
                name
            }
        }
    }
}

/// A file name with `*` replaced by the step, as LIGGGHTS names restart files.
pub fn file_for_step(name: &str, step: i64) -> String {
    name.replace('*', &step.to_string())
}

pub use resume::Restored;
