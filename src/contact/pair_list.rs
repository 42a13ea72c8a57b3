//! The granular half neighbour list with per-pair contact history
//! (docs/dev/liggghts-behaviour.md sections 3.1 and 8; LIGGGHTS `neigh_gran.cpp`,
//! `fix_contact_history.cpp`).
//!
//! Each candidate pair is stored once, under its owner `i` (CSR: the partners of `i` are
//! `partners[offsets[i]..offsets[i+1]]`, 32-bit indices), with `history_len` doubles. The
//! neighbour search (cell lists, skin) is not part of this module: [`PairList::rebuild`]
//! takes over the [`Candidates`] it found.
//!
//! # History carry-over at a rebuild
//! LIGGGHTS copies the history of a pair into the new list only if the pair was in the old
//! list (its contact flag set — flags are never cleared) **and** is currently within the
//! interaction range, `r² < ((R_i+R_j)·cdf)²` with `cdf` the contact distance factor (1 for
//! dry models, so: iff touching at rebuild time); every other pair starts from zero. Pairs
//! are matched by the two particle IDs, so particle re-ordering between builds is harmless:
//! the list keeps the ID of each row's owner at the last build (one per particle, not per
//! pair), which also names each partner, and the rebuild finds a pair's old entry by
//! scanning the old row of one of its particles (no table per pair).
//! Between rebuilds a pair that separates keeps its stale history in its slot and reuses it
//! if it touches again (doc 3.1).
//!
//! # Sign convention
//! The history is stored from the owner's point of view. Some values are antisymmetric
//! under exchanging i and j: the tangential shear displacement `u` (doc 3.1: the partner's
//! copy is `-u`, LIGGGHTS newton-sign flag 1) and the epsd/epsd2 rolling spring torque
//! `M_old` (`T_i -= M`, `T_j += M`). When a rebuilt list stores a pair as (j, i) that the old
//! list stored as (i, j), those values are negated ([`HistorySlot::Antisymmetric`]); symmetric
//! ones (hooke/hysteresis `δmax`) are copied as they are.
//!
//! [`HistorySlot::Antisymmetric`]: super::HistorySlot::Antisymmetric

use std::ops::Range;

use super::geometry::pair_delta;
use super::HistorySlot;
use crate::engine::domain::Domain;
use crate::engine::particles::{Particles, Vec3};

/// Marks a particle without a row in the last build.
const NO_ROW: u32 = u32::MAX;

/// Candidate pairs grouped by owner (CSR), as the neighbour search finds them: the partners
/// of owner `i` are `partners[offsets[i]..offsets[i+1]]`. [`PairList::rebuild`] takes the
/// arrays over as they are. Indices are 32-bit: at most `u32::MAX - 1` particles.
#[derive(Clone, Debug, PartialEq)]
pub struct Candidates {
    offsets: Vec<usize>,
    partners: Vec<u32>,
}

impl Candidates {
    /// No rows yet; add them in owner order with [`Candidates::push_row`].
    pub fn new() -> Self {
        Candidates {
            offsets: vec![0],
            partners: Vec::new(),
        }
    }

    /// `n` rows without partners.
    pub fn empty(n: usize) -> Self {
        Candidates {
            offsets: vec![0; n + 1],
            partners: Vec::new(),
        }
    }

    /// Appends the row of the next owner.
    pub fn push_row(&mut self, partners: impl IntoIterator<Item = usize>) {
        self.partners.extend(partners.into_iter().map(index32));
        self.offsets.push(self.partners.len());
    }

    /// Appends the rows of `next`, owners after this one's.
    pub fn append(&mut self, next: Candidates) {
        let base = self.partners.len();
        self.offsets
            .extend(next.offsets[1..].iter().map(|&o| o + base));
        self.partners.extend(next.partners);
    }

    /// The rows of `n` particles from pairs `(i, j)` (owner first, each unordered pair at
    /// most once), grouped by owner keeping their order.
    pub fn from_pairs(n: usize, pairs: &[(usize, usize)]) -> Self {
        let mut offsets = vec![0usize; n + 1];
        for &(i, j) in pairs {
            assert!(
                i < n && j < n && i != j,
                "invalid pair ({i}, {j}) for {n} particles"
            );
            offsets[i + 1] += 1;
        }
        for i in 0..n {
            offsets[i + 1] += offsets[i];
        }
        let mut next = offsets.clone();
        let mut partners = vec![0u32; pairs.len()];
        for &(i, j) in pairs {
            partners[next[i]] = index32(j);
            next[i] += 1;
        }
        Candidates { offsets, partners }
    }

    /// Number of owners (rows).
    pub fn owners(&self) -> usize {
        self.offsets.len() - 1
    }

    /// The pairs `(owner, partner)`, row by row.
    pub fn pairs(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.offsets.windows(2).enumerate().flat_map(|(i, w)| {
            self.partners[w[0]..w[1]]
                .iter()
                .map(move |&j| (i, j as usize))
        })
    }
}

impl Default for Candidates {
    fn default() -> Self {
        Candidates::new()
    }
}

/// A particle index as stored in the list.
fn index32(j: usize) -> u32 {
    u32::try_from(j)
        .ok()
        .filter(|&j| j != NO_ROW)
        .unwrap_or_else(|| panic!("particle index {j} beyond the pair list's 32-bit indices"))
}

/// The smallest history array (B) a rebuild keeps for the next one: glibc's largest mmap
/// threshold on 64-bit systems (the history of a dense bed of about 240k particles).
/// Above it a freed block is unmapped and its replacement mapped anew, each page zeroed by
/// the kernel at its first touch (0.27 s of a 0.83 s rebuild at 1M particles,
/// docs/performance.md, round of 2026-12-24 (fourth)); refilling a kept array is one
/// `memset`. Smaller blocks come back from glibc's heap without faults, and keeping them
/// would only raise the peak (settle 50k: +1.6 MB).
const SPARE_MIN_BYTES: usize = 32 << 20;

/// The granular pair list (CSR) with per-pair history.
#[derive(Clone, Debug)]
pub struct PairList {
    history_len: usize,
    slots: Vec<HistorySlot>,
    range_factor: f64,
    offsets: Vec<usize>,
    partners: Vec<u32>,
    /// The ID of each row's owner (particle index) at the last build.
    row_ids: Vec<i64>,
    history: Vec<f64>,
    /// The history array of the list before the last rebuild if it has at least
    /// [`SPARE_MIN_BYTES`], kept for its memory: the next rebuild writes the new histories
    /// into it (see [`SPARE_MIN_BYTES`]).
    spare: Vec<f64>,
    /// Each entry's owner (row), made on first use after each rebuild by a force pass
    /// that selects ([`PairList::parts_mut`]); a list never selected does not keep it.
    owners: Option<Vec<u32>>,
    /// The split of the rows among threads for the parallel force loop, made on first
    /// use after each rebuild (see [`ThreadSplit`]).
    split: Option<ThreadSplit>,
    /// The parallel force loop's per-block buffers, kept between steps so that they are
    /// not allocated and page-faulted in at every step.
    buffers: Vec<BlockBuffers>,
    /// The number of entries that produced forces at the last force pass, a statistic by
    /// which the kernel chooses its loop (`Kernel::selects`); kept across rebuilds.
    interacting: usize,
    /// Per entry, whether its pair touched (`r² < (R_i+R_j)²`) at the last force pass,
    /// kept only when a fix reads it (heat conduction, see [`PairList::record_touching`]).
    touching: Option<Vec<bool>>,
}

impl PairList {
    /// An empty list whose pairs carry one history value per entry of `slots`, for models
    /// interacting up to `range_factor (R_i + R_j)` (1 for dry models).
    pub fn new(slots: Vec<HistorySlot>, range_factor: f64) -> Self {
        PairList {
            history_len: slots.len(),
            slots,
            range_factor,
            offsets: vec![0],
            partners: Vec::new(),
            row_ids: Vec::new(),
            history: Vec::new(),
            spare: Vec::new(),
            owners: None,
            split: None,
            buffers: Vec::new(),
            interacting: 0,
            touching: None,
        }
    }

    /// The number of entries that produced forces at the last force pass (0 before the
    /// first).
    pub fn interacting(&self) -> usize {
        self.interacting
    }

    /// Records the number of entries that produced forces at a force pass.
    pub fn set_interacting(&mut self, n: usize) {
        self.interacting = n;
    }

    /// Whether the force passes record which entries touch ([`PairList::touching`]): a
    /// deck without a fix that reads it pays nothing for it.
    pub fn record_touching(&mut self, on: bool) {
        self.touching = on.then(|| vec![false; self.len()]);
    }

    /// Per entry, whether its pair touched (`r² < (R_i+R_j)²`) at the last force pass, if
    /// recorded ([`PairList::record_touching`]). Valid between a force pass and the next
    /// rebuild: fixes read it in post_force, after the step's pair forces.
    pub fn touching(&self) -> Option<&[bool]> {
        self.touching.as_deref()
    }

    /// History doubles per pair.
    pub fn history_len(&self) -> usize {
        self.history_len
    }

    /// The sign rule of each history value.
    pub fn slots(&self) -> &[HistorySlot] {
        &self.slots
    }

    /// The interaction range factor the carry-over rule uses.
    pub fn range_factor(&self) -> f64 {
        self.range_factor
    }

    /// Number of pairs (LIGGGHTS's "Total # of neighbors" for the granular list).
    pub fn len(&self) -> usize {
        self.partners.len()
    }

    /// Whether there are no pairs.
    pub fn is_empty(&self) -> bool {
        self.partners.is_empty()
    }

    /// Number of particles the list was built for.
    pub fn owners(&self) -> usize {
        self.offsets.len() - 1
    }

    /// The entry indices of owner `i`.
    pub fn range_of(&self, i: usize) -> Range<usize> {
        self.offsets[i]..self.offsets[i + 1]
    }

    /// The partners of owner `i`, in list order.
    pub fn partners_of(&self, i: usize) -> &[u32] {
        &self.partners[self.range_of(i)]
    }

    /// Each entry's owner, if a force pass made the column since the last rebuild (a
    /// selecting pass does, see `PairList::parts_mut`); the entries of the list whatever
    /// their rows, for readers that would otherwise loop over short rows.
    pub fn entry_owners(&self) -> Option<&[u32]> {
        self.owners.as_deref()
    }

    /// The split of the rows among the threads that the parallel force loop made since the
    /// last rebuild, if it ran; readers of the pass's results that add into both particles
    /// of a pair may cut their sums the same way ([`ThreadSplit`]).
    pub(crate) fn thread_split(&self) -> Option<&ThreadSplit> {
        self.split.as_ref()
    }

    /// The entries of the rows `rows`, which are consecutive.
    pub fn entries_of_rows(&self, rows: Range<usize>) -> Range<usize> {
        self.offsets[rows.start]..self.offsets[rows.end]
    }

    /// The partners of every entry, in list order (row after row).
    pub fn partners(&self) -> &[u32] {
        &self.partners
    }

    /// The partner index of entry `k`.
    pub fn partner(&self, k: usize) -> usize {
        self.partners[k] as usize
    }

    /// The history of entry `k` (owner's point of view).
    pub fn history(&self, k: usize) -> &[f64] {
        &self.history[k * self.history_len..(k + 1) * self.history_len]
    }

    /// The history of entry `k`, writable.
    pub fn history_mut(&mut self, k: usize) -> &mut [f64] {
        &mut self.history[k * self.history_len..(k + 1) * self.history_len]
    }

    /// The CSR arrays, the history and the touching record (if kept) for the serial force
    /// loop; entry k's history is `history[k*len..(k+1)*len]`. With `owners`, each entry's
    /// owner too (made on first use after a rebuild).
    pub(crate) fn parts_mut(&mut self, owners: bool) -> ListParts<'_> {
        self.make_owners(owners);
        ListParts {
            offsets: &self.offsets,
            partners: &self.partners,
            owners: self.owners.as_deref().filter(|_| owners),
            history: &mut self.history,
            history_len: self.history_len,
            touching: self.touching.as_deref_mut(),
        }
    }

    /// Installs a newly built list: the `candidates` of each particle of `particles` (its
    /// rows, in the order the neighbour search produced them) become the entries. Histories
    /// are carried over from the current list by the rule in the module documentation,
    /// using the current positions and radii; `domain` supplies periodic images (the same
    /// minimum-image convention as the force loop).
    pub fn rebuild(&mut self, candidates: Candidates, particles: &Particles, domain: &Domain) {
        self.rebuild_keeping(candidates, particles, domain, SPARE_MIN_BYTES);
    }

    /// [`PairList::rebuild`], keeping the replaced history array for the next rebuild if it
    /// has at least `spare_min` bytes.
    fn rebuild_keeping(
        &mut self,
        candidates: Candidates,
        particles: &Particles,
        domain: &Domain,
        spare_min: usize,
    ) {
        let n = particles.len();
        assert_eq!(
            candidates.owners(),
            n,
            "candidate rows for another number of particles"
        );
        let Candidates { offsets, partners } = candidates;
        let h = self.history_len;
        let mut history = std::mem::take(&mut self.spare);
        history.clear();
        history.resize(partners.len() * h, 0.0);
        if h > 0 && !self.history.is_empty() {
            let old_row = self.old_rows(particles);
            for i in 0..n {
                for k in offsets[i]..offsets[i + 1] {
                    let j = partners[k] as usize;
                    let d = pair_delta(domain, &particles.x[i], &particles.x[j]);
                    let rsq = d.x * d.x + d.y * d.y + d.z * d.z;
                    let range = (particles.radius[i] + particles.radius[j]) * self.range_factor;
                    if rsq >= range * range {
                        continue;
                    }
                    let (oi, oj) = (old_row[i], old_row[j]);
                    if oi == NO_ROW || oj == NO_ROW {
                        continue;
                    }
                    let (source, swapped) = match self.entry_between(oi, oj) {
                        Some(k_old) => (k_old, false),
                        None => match self.entry_between(oj, oi) {
                            Some(k_old) => (k_old, true),
                            None => continue,
                        },
                    };
                    let from = &self.history[source * h..(source + 1) * h];
                    let to = &mut history[k * h..(k + 1) * h];
                    for ((t, &f), slot) in to.iter_mut().zip(from).zip(&self.slots) {
                        *t = if swapped && *slot == HistorySlot::Antisymmetric {
                            -f
                        } else {
                            f
                        };
                    }
                }
            }
        }
        self.split = None;
        self.owners = None;
        self.offsets = offsets;
        self.partners = partners;
        self.row_ids.clone_from(&particles.id);
        let old = std::mem::replace(&mut self.history, history);
        self.spare = if old.capacity() * size_of::<f64>() >= spare_min {
            old
        } else {
            Vec::new()
        };
        if let Some(t) = self.touching.as_mut() {
            t.resize(self.partners.len(), false);
        }
    }

    /// [`PairList::rebuild`] from a list of pairs `(i, j)` (owner first, each unordered pair
    /// at most once), grouped by owner keeping their order.
    pub fn rebuild_from_pairs(
        &mut self,
        pairs: &[(usize, usize)],
        particles: &Particles,
        domain: &Domain,
    ) {
        self.rebuild(
            Candidates::from_pairs(particles.len(), pairs),
            particles,
            domain,
        );
    }

    /// For each current particle index, its row at the last build ([`NO_ROW`]: not there),
    /// matched by ID.
    fn old_rows(&self, particles: &Particles) -> Vec<u32> {
        let mut old_row = vec![NO_ROW; particles.len()];
        for (row, &id) in self.row_ids.iter().enumerate() {
            if let Some(now) = particles.index_of(id) {
                old_row[now] = row as u32;
            }
        }
        old_row
    }

    /// The entry of the current list whose owner row is `row` and whose partner is `other`
    /// (both indices at the last build).
    fn entry_between(&self, row: u32, other: u32) -> Option<usize> {
        let entries = self.range_of(row as usize);
        let start = entries.start;
        self.partners[entries]
            .iter()
            .position(|&j| j == other)
            .map(|k| start + k)
    }

    /// What the parallel force loop needs for `threads` threads: the row offsets, the
    /// partners, the histories, the history length and the split of the rows, made (on
    /// first use after each rebuild) for equal sums of `cost(owner, partner)` over the
    /// blocks' entries if given, else for equal numbers of entries.
    pub(crate) fn parallel_parts(
        &mut self,
        threads: usize,
        owners: bool,
        cost: Option<impl Fn(usize, u32) -> usize>,
    ) -> ParallelParts<'_> {
        let threads = threads.max(1);
        if self.split.as_ref().is_none_or(|s| s.threads() != threads) {
            let (offsets, partners) = (&self.offsets, &self.partners);
            let costs = cost.map(|cost| {
                let mut sums = Vec::with_capacity(offsets.len());
                sums.push(0);
                for (i, w) in offsets.windows(2).enumerate() {
                    let row: usize = partners[w[0]..w[1]].iter().map(|&j| cost(i, j)).sum();
                    sums.push(sums[i] + row);
                }
                sums
            });
            let before = costs.as_deref().unwrap_or(offsets);
            self.split = Some(ThreadSplit::new(offsets, partners, before, threads));
        }
        self.buffers.resize_with(threads, BlockBuffers::default);
        self.make_owners(owners);
        ParallelParts {
            list: ListParts {
                offsets: &self.offsets,
                partners: &self.partners,
                owners: self.owners.as_deref().filter(|_| owners),
                history: &mut self.history,
                history_len: self.history_len,
                touching: self.touching.as_deref_mut(),
            },
            split: self.split.as_ref().expect("made above"),
            buffers: &mut self.buffers,
        }
    }

    /// Makes each entry's owner column if `wanted` and not made since the last rebuild.
    fn make_owners(&mut self, wanted: bool) {
        if wanted && self.owners.is_none() {
            let mut of_entry = Vec::with_capacity(self.partners.len());
            for (i, w) in self.offsets.windows(2).enumerate() {
                of_entry.resize(w[1], index32(i));
            }
            self.owners = Some(of_entry);
        }
    }
}

/// One block's buffer in the parallel force loop: the contributions it leaves for after
/// the parallel part (particle, force, torque), to particles of earlier blocks' spans
/// ([`ThreadSplit::span`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct BlockBuffers {
    pub later: Vec<(usize, Vec3, Vec3)>,
}

/// Borrowed pieces of a [`PairList`] for the force loop.
pub(crate) struct ListParts<'a> {
    /// CSR row offsets (one row per owner).
    pub offsets: &'a [usize],
    /// Partner of each entry.
    pub partners: &'a [u32],
    /// Owner (row) of each entry, if asked for.
    pub owners: Option<&'a [u32]>,
    /// Histories, `history_len` per entry.
    pub history: &'a mut [f64],
    /// History values per entry.
    pub history_len: usize,
    /// Whether each entry touches, if recorded.
    pub touching: Option<&'a mut [bool]>,
}

/// Borrowed pieces of a [`PairList`] for the parallel force loop.
pub(crate) struct ParallelParts<'a> {
    /// The list's arrays.
    pub list: ListParts<'a>,
    /// The rows of each thread and the particles each keeps in place.
    pub split: &'a ThreadSplit,
    /// Each block's list of the contributions it keeps for after the parallel part.
    pub buffers: &'a mut [BlockBuffers],
}

/// The rows of the pair list cut into one contiguous block per thread (about equal costs,
/// see [`PairList::parallel_parts`]), and the particles cut into one contiguous *span* per
/// block: span t starts at the first particle after every particle the blocks before t
/// take part in (as owner or partner), so no earlier block touches a particle of span t.
///
/// In the serial loop a particle's force is the sum of its contributions in entry order.
/// Blocks are in entry order, so the contributions to a particle of span t from block t
/// come before those from later blocks, and no earlier block has any: block t adds them in
/// place, in order, into its own span's rows of the force columns (disjoint slices, no
/// copies); later blocks keep theirs in lists, which are applied after the parallel part,
/// block after block. Every particle thus sums the same numbers in the same order as in
/// the serial loop (bitwise equal results), and no two threads ever write the same
/// particle. Block t touches no particle beyond its span (its partners are at most its
/// last touched particle), so a block asks only whether a particle lies before its span.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct ThreadSplit {
    /// Row (owner) bounds: thread t has rows `rows[t]..rows[t + 1]`.
    rows: Vec<usize>,
    /// Span bounds: thread t keeps particles `spans[t]..spans[t + 1]` in place.
    spans: Vec<usize>,
}

impl ThreadSplit {
    /// The split of the rows `offsets` (CSR, `partners`) into `threads` blocks (at least
    /// one) of about equal costs, `before[i]` being the cost of the rows before row i
    /// (non-decreasing, one more than the rows; `offsets` itself for equal numbers of
    /// entries).
    fn new(offsets: &[usize], partners: &[u32], before: &[usize], threads: usize) -> Self {
        let n = offsets.len() - 1;
        let total = before[n];
        let mut rows = vec![0];
        for t in 1..threads {
            let target = total * t / threads;
            let start = *rows.last().expect("not empty");
            let row = start + before[start..n].partition_point(|&o| o < target);
            rows.push(row.min(n));
        }
        rows.push(n);
        // A row's partners come after its owner, so the last particle a block touches is
        // its largest partner.
        let mut spans = vec![0];
        for t in 0..threads - 1 {
            let entries = offsets[rows[t]]..offsets[rows[t + 1]];
            let beyond = partners[entries].iter().map(|&j| j as usize + 1).max();
            let start = *spans.last().expect("not empty");
            spans.push(beyond.unwrap_or(0).max(start));
        }
        spans.push(n.max(*spans.last().expect("not empty")));
        ThreadSplit { rows, spans }
    }

    /// Number of threads (blocks).
    pub fn threads(&self) -> usize {
        self.rows.len() - 1
    }

    /// The rows of block t.
    pub fn rows(&self, t: usize) -> Range<usize> {
        self.rows[t]..self.rows[t + 1]
    }

    /// The particles whose contributions from block t are added in place (block t's span).
    pub fn span(&self, t: usize) -> Range<usize> {
        self.spans[t]..self.spans[t + 1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::domain::Boundary;
    use crate::engine::particles::{NewParticle, Vec3};

    fn particles(xs: &[f64]) -> Particles {
        let mut p = Particles::default();
        for &x in xs {
            p.push(NewParticle {
                id: 0,
                kind: 1,
                x: Vec3::new(x, 0.0, 0.0),
                radius: 0.5,
                density: 1.0,
            });
        }
        p
    }

    fn domain() -> Domain {
        Domain::new(
            Vec3::new(-10.0, -10.0, -10.0),
            Vec3::new(10.0, 10.0, 10.0),
            [[Boundary::Fixed; 2]; 3],
        )
    }

    /// The entry of the pair with particle IDs `a`, `b` at the last build and whether it is
    /// stored as (b, a).
    fn find(list: &PairList, a: i64, b: i64) -> Option<(usize, bool)> {
        let row = |id| list.row_ids.iter().position(|&x| x == id);
        let (ra, rb) = (row(a)? as u32, row(b)? as u32);
        list.entry_between(ra, rb)
            .map(|k| (k, false))
            .or_else(|| list.entry_between(rb, ra).map(|k| (k, true)))
    }

    #[test]
    fn csr_groups_by_owner_in_given_order() {
        let p = particles(&[0.0, 0.9, 1.8, 5.0]);
        let mut list = PairList::new(vec![HistorySlot::Antisymmetric], 1.0);
        list.rebuild_from_pairs(&[(1, 2), (0, 2), (0, 1)], &p, &domain());
        assert_eq!(list.len(), 3);
        assert_eq!(list.partners_of(0), &[2, 1]);
        assert_eq!(list.partners_of(1), &[2]);
        assert!(list.partners_of(3).is_empty());
        let seen: Vec<(usize, usize)> = (0..list.owners())
            .flat_map(|i| list.range_of(i).map(move |k| (i, k)))
            .map(|(i, k)| (i, list.partner(k)))
            .collect();
        assert_eq!(seen, vec![(0, 2), (0, 1), (1, 2)]);
    }

    #[test]
    fn history_is_carried_only_for_touching_pairs_and_negated_on_swap() {
        let mut p = particles(&[0.0, 0.9, 3.0]);
        let slots = vec![
            HistorySlot::Antisymmetric,
            HistorySlot::Symmetric,
            HistorySlot::Antisymmetric,
        ];
        let mut list = PairList::new(slots, 1.0);
        let d = domain();
        list.rebuild_from_pairs(&[(0, 1), (1, 2)], &p, &d);
        list.history_mut(0).copy_from_slice(&[1.0, 2.0, -3.0]);
        list.history_mut(1).copy_from_slice(&[4.0, 5.0, 6.0]);
        // particle 1 (id 2) touches id 1; id 3 moved away from id 2; roles of (1,2) swap
        p.x[2].x = 3.5;
        list.rebuild_from_pairs(&[(1, 0), (2, 1)], &p, &d);
        let (k, swapped) = find(&list, 2, 1).unwrap();
        assert!(!swapped);
        assert_eq!(list.history(k), &[-1.0, 2.0, 3.0]);
        let (k, _) = find(&list, 3, 2).unwrap();
        assert_eq!(list.history(k), &[0.0, 0.0, 0.0], "not touching: dropped");
        // after re-ordering the particles the IDs still match
        p.reorder(&[1, 0, 2]);
        list.rebuild_from_pairs(&[(0, 1)], &p, &d);
        assert_eq!(find(&list, 2, 1), Some((0, false)));
        assert_eq!(list.history(0), &[-1.0, 2.0, 3.0]);
    }

    /// A rebuild that keeps arrays of any size writes into the array the list had before
    /// the previous rebuild, which still holds that list's values: every entry that
    /// carries nothing must come out zero. `rebuild` keeps none this small.
    #[test]
    fn a_rebuild_reuses_the_array_before_the_last_one_and_zeroes_it() {
        let mut p = particles(&[0.0, 0.9, 1.8]);
        let d = domain();
        let pairs = || Candidates::from_pairs(3, &[(0, 1), (1, 2)]);
        let mut list = PairList::new(vec![HistorySlot::Symmetric], 1.0);
        list.rebuild_keeping(pairs(), &p, &d, 0);
        list.history_mut(0)[0] = 1.0;
        list.history_mut(1)[0] = 2.0;
        let first = list.history.as_ptr();
        list.rebuild_keeping(pairs(), &p, &d, 0);
        assert_eq!((list.history(0), list.history(1)), (&[1.0][..], &[2.0][..]));
        assert_eq!(list.spare.as_ptr(), first, "the first array, kept");
        // all particles apart: nothing is carried into the first array, which held 1 and 2
        p.x[1].x = 5.0;
        p.x[2].x = 9.0;
        list.rebuild_keeping(pairs(), &p, &d, 0);
        assert_eq!(list.history.as_ptr(), first, "the first array, reused");
        assert_eq!((list.history(0), list.history(1)), (&[0.0][..], &[0.0][..]));
        list.rebuild(pairs(), &p, &d);
        assert_eq!(list.spare.capacity(), 0, "below SPARE_MIN_BYTES: not kept");
    }

    /// A pair with a deleted particle has no old entry, nor has a pair with a new one, even
    /// when the new particle takes the index the deleted one had.
    #[test]
    fn deleted_and_new_particles_carry_nothing() {
        let mut p = particles(&[0.0, 0.9, 1.8]);
        let mut list = PairList::new(vec![HistorySlot::Symmetric], 1.0);
        list.rebuild_from_pairs(&[(0, 1), (1, 2)], &p, &domain());
        list.history_mut(0)[0] = 1.0;
        list.history_mut(1)[0] = 2.0;
        p.retain(&[false, true, true]);
        p.push(NewParticle {
            id: 0,
            kind: 1,
            x: Vec3::new(0.0, 0.0, 0.0),
            radius: 0.5,
            density: 1.0,
        });
        list.rebuild_from_pairs(&[(0, 1), (2, 0)], &p, &domain());
        assert_eq!(find(&list, 2, 3), Some((0, false)));
        assert_eq!(list.history(0), &[2.0]);
        assert_eq!(list.history(1), &[0.0], "new particle {}", p.id[2]);
    }

    /// Rows 0..4 with 2, 1, 2, 1 entries split in two blocks of three entries: rows 0-1 and
    /// 2-3. Block 0 touches particles 0 to 3 (3 is a partner in row 0 although its own row
    /// is in block 1), so block 1's span starts at 4.
    #[test]
    fn thread_split_balances_entries_and_spans_start_after_earlier_blocks() {
        let offsets = [0, 2, 3, 5, 6, 6, 6];
        let partners = [1, 3, 2, 4, 3, 4];
        let split = ThreadSplit::new(&offsets, &partners, &offsets, 2);
        assert_eq!(split.threads(), 2);
        assert_eq!((split.rows(0), split.rows(1)), (0..2, 2..6));
        assert_eq!((split.span(0), split.span(1)), (0..4, 4..6));
        let one = ThreadSplit::new(&offsets, &partners, &offsets, 1);
        assert_eq!((one.rows(0), one.span(0)), (0..6, 0..6));
    }

    /// Blocks without entries get empty spans, and spans never go back: rows 0..3 with
    /// 1, 0, 0 entries in three blocks by cost (all of it in row 0): block 0 touches up
    /// to particle 2, block 1 has no rows.
    #[test]
    fn thread_split_spans_of_empty_blocks_are_empty() {
        let offsets = [0, 1, 1, 1];
        let partners = [2];
        let split = ThreadSplit::new(&offsets, &partners, &[0, 10, 10, 10], 3);
        assert_eq!(split.threads(), 3);
        let spans: Vec<_> = (0..3).map(|t| split.span(t)).collect();
        let rows: Vec<_> = (0..3).map(|t| split.rows(t)).collect();
        assert_eq!(rows, [0..1, 1..1, 1..3]);
        assert_eq!(spans, [0..3, 3..3, 3..3]);
    }

    /// The same rows with a cost of 9 for the entries of particles 0 and 1 and 1 for the
    /// others (costs 18, 9, 2, 1 by row, 30 in all): the cut comes after row 0, where half
    /// the cost lies before it, not after row 1 as by entries.
    #[test]
    fn thread_split_balances_costs_when_given() {
        let offsets = [0, 2, 3, 5, 6, 6, 6];
        let partners = [1, 3, 2, 4, 3, 4];
        let mut list = PairList::new(vec![HistorySlot::Symmetric], 1.0);
        list.offsets = offsets.to_vec();
        list.partners = partners.to_vec();
        let cost = |i: usize, _: u32| if i < 2 { 9 } else { 1 };
        let split = list.parallel_parts(2, false, Some(cost)).split;
        assert_eq!((split.rows(0), split.rows(1)), (0..1, 1..6));
        assert_eq!((split.span(0), split.span(1)), (0..4, 4..6));
    }

    #[test]
    fn range_factor_widens_the_carry_over() {
        let p = particles(&[0.0, 1.05]);
        let mut list = PairList::new(vec![HistorySlot::Symmetric], 1.1);
        list.rebuild_from_pairs(&[(0, 1)], &p, &domain());
        list.history_mut(0)[0] = 7.0;
        list.rebuild_from_pairs(&[(0, 1)], &p, &domain());
        assert_eq!(list.history(0), &[7.0]);
        let mut dry = PairList::new(vec![HistorySlot::Symmetric], 1.0);
        dry.rebuild_from_pairs(&[(0, 1)], &p, &domain());
        dry.history_mut(0)[0] = 7.0;
        dry.rebuild_from_pairs(&[(0, 1)], &p, &domain());
        assert_eq!(dry.history(0), &[0.0]);
    }
}
