//! What `read_restart` leaves for the deck to take back, and how the runs after it use it.
//!
//! As in LIGGGHTS, the deck defines fixes, the pair style, walls and so on again after
//! `read_restart`. At each run while a [`Restored`] is pending, a fix whose ID and style
//! match a stored fix state takes it back ([`crate::engine::fix::Fix::restore_state`];
//! LIGGGHTS's line `Resetting global state of Fix ID Style STYLE from restart file info`),
//! and a pair style with the stored model takes back the stored contact list with its
//! histories, in list order. If nothing changed the particles since the file was read, the
//! run resumes exactly: its set-up keeps the stored forces and neighbour state
//! ([`crate::engine::run::RunOptions::resume`]). The first run with steps reports what
//! the deck left out (a fix state nobody took back) and ends the pending state.

use super::checksum::Fnv1a64;
use super::snapshot::{FixData, PairData};
use crate::contact::{HistorySlot, PairList};
use crate::deck::diagnostic::Diagnostic;
use crate::engine::fix::Message;
use crate::engine::particles::Particles;
use crate::engine::Simulation;

/// The parts of a read snapshot that wait for the deck's definitions.
#[derive(Debug)]
pub struct Restored {
    /// The file read.
    pub file: String,
    /// Fix states not yet taken back.
    pub fixes: Vec<FixData>,
    /// The pair model and contact list, until a run takes them.
    pub pair: Option<PairData>,
    /// Whether the snapshot had a pair style.
    pub had_pair: bool,
    /// Whether a `pair_style` command came after `read_restart`.
    pub pair_given: bool,
    /// Whether a run may still resume exactly (the stored pair list was taken back or
    /// there was none, and the particles are as read).
    pub exact: bool,
    /// [`fingerprint`] of the particles as read.
    pub particles: u64,
}

/// What the run after `read_restart` does, decided by [`Restored::adopt`].
pub struct Adopted {
    /// Keep the stored forces and neighbour state (no set-up force pass).
    pub resume: bool,
    /// Lines to print (`Resetting ... state of Fix ...`).
    pub messages: Vec<Message>,
    /// Warnings (a state that cannot be taken back).
    pub warnings: Vec<Diagnostic>,
}

/// FNV-1a 64 of the particle arrays and columns, to see whether the deck changed the
/// particles after `read_restart` (then the run set-up recomputes the forces).
pub fn fingerprint(p: &Particles) -> u64 {
    let mut h = Fnv1a64::default();
    h.integers(&p.id);
    for v in [&p.x, &p.v, &p.f, &p.omega, &p.torque] {
        h.reals(&v.iter().flat_map(|a| [a.x, a.y, a.z]).collect::<Vec<_>>());
    }
    for v in [&p.radius, &p.mass, &p.density] {
        h.reals(v);
    }
    h.integers(&p.kind.iter().map(|&k| i64::from(k)).collect::<Vec<_>>());
    h.integers(&p.mask.iter().map(|&k| i64::from(k)).collect::<Vec<_>>());
    for name in p.properties.names() {
        h.text(name);
        h.reals(&p.properties.get(name).expect("listed").values);
    }
    h.finish()
}

impl Restored {
    /// Before a run: fixes defined again take their state back, the pair style its
    /// contact list; decides whether the run resumes exactly. `explicit_pre`: the run
    /// command said `pre yes`, which recomputes the set-up forces as LIGGGHTS does.
    pub fn adopt(
        &mut self,
        sim: &mut Simulation,
        explicit_pre: bool,
    ) -> Result<Adopted, Diagnostic> {
        let mut messages = Vec::new();
        let mut warnings = Vec::new();
        for fix in &mut sim.fixes {
            let Some(k) = self.fixes.iter().position(|d| d.id == fix.id()) else {
                continue;
            };
            let data = self.fixes.remove(k);
            if data.style != fix.style() {
                warnings.push(Diagnostic::warning(format!(
                    "fix {} has style {} in the deck but {} in restart file '{}': its stored \
                     state is not used",
                    data.id,
                    fix.style(),
                    data.style,
                    self.file
                )));
                continue;
            }
            fix.restore_state(&data.state).map_err(|m| {
                Diagnostic::error(format!(
                    "fix {} ({}): cannot take back its state from restart file '{}': {m}",
                    data.id, data.style, self.file
                ))
            })?;
            let kind = if data.state.per_particle() {
                "per-atom"
            } else {
                "global"
            };
            messages.push(Message::both(format!(
                "Resetting {kind} state of Fix {} Style {} from restart file info",
                data.id, data.style
            )));
        }
        if let Some(data) = self.pair.take() {
            match sim.pair.as_mut() {
                Some(pair) if pair.spec.to_string() == data.model => {
                    let domain = sim.domain.as_ref().expect("read_restart made the box");
                    pair.list = Some(pair_list(&data, &sim.particles, domain));
                }
                Some(pair) => {
                    self.exact = false;
                    warnings.push(Diagnostic::warning(format!(
                        "pair_style gran {} differs from the model in restart file '{}' \
                         ({}): the stored contact histories are not used",
                        pair.spec, self.file, data.model
                    )));
                }
                None if !self.pair_given => {
                    return Err(Diagnostic::error(format!(
                        "restart file '{}' holds pair_style gran {} and its contacts, but the \
                         deck did not define a pair style after read_restart",
                        self.file, data.model
                    ))
                    .hint(format!(
                        "add 'pair_style gran {}' and 'pair_coeff * *' after read_restart (as \
                         in LIGGGHTS, read_restart does not define the pair style), or \
                         'pair_style none'",
                        data.model
                    )));
                }
                None => self.exact = false,
            }
        } else if self.had_pair && sim.pair.as_ref().is_some_and(|p| p.list.is_none()) {
            // Taken by an earlier `run 0`, and a pair_style given again since.
            self.exact = false;
        }
        if self.exact && fingerprint(&sim.particles) != self.particles {
            self.exact = false;
            messages.push(Message::both(format!(
                "INFO: the particles changed after read_restart of '{}': the run set-up \
                 recomputes the forces (the continuation is not the original run's)",
                self.file
            )));
        }
        Ok(Adopted {
            resume: self.exact && !explicit_pre,
            messages,
            warnings,
        })
    }

    /// At the first run with steps: the warnings for stored fix states that no fix took
    /// back (their physics is lost).
    pub fn leftovers(&self) -> Vec<Diagnostic> {
        self.fixes
            .iter()
            .map(|d| {
                let what = if d.state.per_particle() {
                    "per-particle state"
                } else {
                    "state"
                };
                Diagnostic::warning(format!(
                    "restart file '{}' holds the {what} of fix {} ({}), which the deck did \
                     not define again after read_restart: that state is lost",
                    self.file, d.id, d.style
                ))
                .hint(format!(
                    "define 'fix {} ... {} ...' again after read_restart, with the same ID \
                     and style",
                    d.id, d.style
                ))
            })
            .collect()
    }
}

/// The stored contact list, entries in the stored order with their histories.
fn pair_list(
    data: &PairData,
    particles: &Particles,
    domain: &crate::engine::domain::Domain,
) -> PairList {
    let slots = data
        .slots
        .iter()
        .map(|&s| {
            if s == 1 {
                HistorySlot::Antisymmetric
            } else {
                HistorySlot::Symmetric
            }
        })
        .collect();
    let mut list = PairList::new(slots, data.range_factor);
    let pairs: Vec<(usize, usize)> = data
        .owner
        .iter()
        .zip(&data.partner)
        .map(|(&i, &j)| (i as usize, j as usize))
        .collect();
    list.rebuild_from_pairs(&pairs, particles, domain);
    let h = data.slots.len();
    for k in 0..pairs.len() {
        list.history_mut(k)
            .copy_from_slice(&data.history[k * h..(k + 1) * h]);
    }
    list
}
