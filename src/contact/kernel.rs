//! The per-contact evaluation and the pair and wall force loops
//! (docs/dev/liggghts-behaviour.md section 0; LIGGGHTS `pair_gran_base.h`,
//! `fix_wall_gran.cpp`, `fix_wall_gran_base.h`).
//!
//! [`Kernel<N, T, R, C>`] composes one normal, tangential, rolling and cohesion model; each
//! deck's combination is one monomorphised kernel, selected once by [`super::build`], so
//! the contact loop has no dynamic dispatch.

use super::cohesion::CohesionModel;
use super::geometry::{
    pair_delta, ChunkGeometry, Geometry, PackedGeometry, ENTRY_CHUNK, ROW_CHUNK,
};
use super::normal::NormalModel;
use super::pair_list::{ListParts, PairList, ParallelParts};
use super::real::{per_lane, LANES};
use super::record::{Contact, Forces, WALL};
use super::rolling::RollingModel;
use super::spec::ModelSpec;
use super::surface;
use super::tangential::TangentialModel;
use super::wall::{PrimitiveWall, WallHistory};
use super::{ForceField, HistorySlot, PairContact};
use crate::engine::domain::Domain;
use crate::engine::particles::{Particles, Vec3};
use packed::{LanePairs, OwnerSums, Packed, WallLanes};
use rayon::prelude::*;
use std::ops::Range;

mod packed;

/// Lists shorter than this run the serial loop: below it, spreading the work over threads
/// costs more than it saves.
const PARALLEL_MIN_PAIRS: usize = 2048;

/// The cost of an entry in range in a selecting pass, in units of that of an entry out of
/// range, for cutting the rows among the threads: an estimate (the contact's kinematics and
/// models against a candidate's distance test).
const SELECTED_ENTRY_COST: usize = 8;

/// Passes with fewer interacting entries than one per this many particles (at the last
/// pass) run the serial loop: the parallel loop hands work to the other threads at every
/// pass and, at each rebuild of a selecting list, weighs every entry's distance to cut the
/// rows; its gain is in proportion to the contacts.
const PARALLEL_MIN_INTERACTING_PER_PARTICLE: usize = 4;

/// Near particles per block of a wall pass on several threads, at least: a wall with
/// fewer runs serially. Each near particle costs about 40 ns (dense), handing a block to
/// the other thread a microsecond or two (the deck runs on a pool worker, see
/// `cli::on_pool_worker`), so a face of the dense deck at 10k (about 400 near) pays on
/// two threads.
const WALL_BLOCK: usize = 128;

/// The force and torque rows of particles `first..` that a block of a wall pass adds into.
struct WallSink<'a> {
    f: &'a mut [Vec3],
    torque: &'a mut [Vec3],
    first: usize,
}

/// Time step and history mode of one force pass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// Time step (s).
    pub dt: f64,
    /// Whether histories are updated: false for the `run` setup force (LIGGGHTS
    /// `shearupdate = 0`, doc 7.3), true inside a run.
    pub update: bool,
}

/// The particle columns the pair loop reads, each sliced to the number of particles, so
/// that the compiler sees equal lengths: one bounds check of a partner index then covers
/// every column (about 40 instructions per contact fewer than indexing the vectors).
#[derive(Clone, Copy)]
struct View<'a> {
    x: &'a [Vec3],
    v: &'a [Vec3],
    omega: &'a [Vec3],
    radius: &'a [f64],
    mass: &'a [f64],
    kind: &'a [u32],
    mask: &'a [u32],
    /// One radius and one mass for every particle, if so (set by the pair passes of the
    /// packed path, [`Uniform::of`]).
    uniform: Option<Uniform>,
}

/// The radius and mass every particle has (a monodisperse bed of one material) and what
/// the packed path computes from them for every pair: `R_i + R_j`, `R* = R_i R_j / (R_i +
/// R_j)`, `m* = m_i m_j / (m_i + m_j)` (m, kg). The same operations on the same values give
/// the same bits, so a pass that takes these instead of gathering and combining them per
/// pair gives the same results, reading two columns fewer per partner (dense bench deck,
/// one thread: 3–9 % faster at 100k particles, 7–14 % at 1M, where the partners' columns
/// come from L3 and memory; unchanged at 10k) and dividing twice fewer per four contacts.
#[derive(Clone, Copy)]
struct Uniform {
    radius: f64,
    mass: f64,
    radsum: f64,
    reff: f64,
    meff: f64,
}

impl Uniform {
    /// The common radius and mass of `radius` and `mass` (equal bit for bit), if any.
    /// Checked at every pair pass rather than kept: evaporation's dry solid, `set` and the
    /// insertion fixes change radii and masses between passes.
    fn of(radius: &[f64], mass: &[f64]) -> Option<Self> {
        let (r, m) = (*radius.first()?, *mass.first()?);
        // Without an early exit the scan is vectorised.
        let differs = |column: &[f64], first: f64| {
            let bits = first.to_bits();
            column.iter().fold(0, |acc, x| acc | (x.to_bits() ^ bits)) != 0
        };
        if differs(radius, r) || differs(mass, m) {
            return None;
        }
        Some(Uniform {
            radius: r,
            mass: m,
            radsum: r + r,
            reff: r * r / (r + r),
            meff: m * m / (m + m),
        })
    }
}

impl<'a> View<'a> {
    /// The columns of `p`, read-only.
    #[inline(always)]
    fn new(p: &'a Particles) -> Self {
        let n = p.len();
        View {
            x: &p.x[..n],
            v: &p.v[..n],
            omega: &p.omega[..n],
            radius: &p.radius[..n],
            mass: &p.mass[..n],
            kind: &p.kind[..n],
            mask: &p.mask[..n],
            uniform: None,
        }
    }

    /// This view with [`Uniform`] set if the particles have one radius and one mass.
    fn with_uniform(self) -> Self {
        View {
            uniform: Uniform::of(self.radius, self.mass),
            ..self
        }
    }

    /// The read-only columns of `p` and its force and torque columns (same length).
    #[inline(always)]
    fn split(p: &'a mut Particles) -> (Self, &'a mut [Vec3], &'a mut [Vec3]) {
        let n = p.len();
        let Particles {
            x,
            v,
            omega,
            radius,
            mass,
            kind,
            mask,
            f,
            torque,
            ..
        } = p;
        let view = View {
            x: &x[..n],
            v: &v[..n],
            omega: &omega[..n],
            radius: &radius[..n],
            mass: &mass[..n],
            kind: &kind[..n],
            mask: &mask[..n],
            uniform: None,
        };
        (view, &mut f[..n], &mut torque[..n])
    }
}

/// The per-entry state a block of rows updates: the histories (`HISTORY_LEN` values per
/// entry) and, if the pair list records it, whether each entry touches
/// ([`PairList::touching`]).
struct EntryState<'a> {
    history: &'a mut [f64],
    touching: Option<&'a mut [bool]>,
}

impl<'a> EntryState<'a> {
    /// This state split after its first `entries` entries.
    fn split_at(self, entries: usize, history_len: usize) -> (Self, Self) {
        let (h0, h1) = self.history.split_at_mut(entries * history_len);
        let (t0, t1) = match self.touching {
            Some(t) => {
                let (t0, t1) = t.split_at_mut(entries);
                (Some(t0), Some(t1))
            }
            None => (None, None),
        };
        (
            EntryState {
                history: h0,
                touching: t0,
            },
            EntryState {
                history: h1,
                touching: t1,
            },
        )
    }
}

/// The pair list's arrays a block of rows reads: the CSR row offsets and partners, and
/// each entry's owner (row) if made ([`PairList::parts_mut`]).
#[derive(Clone, Copy)]
struct RowLists<'a> {
    offsets: &'a [usize],
    partners: &'a [u32],
    owners: Option<&'a [u32]>,
}

/// The entries a force pass over the list's entries evaluates: each one's owner and
/// partner, cut to the entries (entry e of the pass is entry e of these slices).
#[derive(Clone, Copy)]
struct EntryPairs<'a> {
    owners: &'a [u32],
    partners: &'a [u32],
}

impl<'a> EntryPairs<'a> {
    /// The entries of the rows `rows` of `lists`, which must have their owners.
    fn of_rows(lists: &RowLists<'a>, rows: &Range<usize>) -> Self {
        let entries = lists.offsets[rows.start]..lists.offsets[rows.end];
        let owners = lists.owners.expect("entry owners are made for this pass");
        EntryPairs {
            owners: &owners[entries.clone()],
            partners: &lists.partners[entries],
        }
    }
}

/// Where a block of rows adds its force and torque contributions: in place into `f`,
/// `torque` for the particles it keeps, the others appended to `later` in order. The
/// serial loop's sink (`SPAN` false) keeps every particle, its columns are whole and it
/// asks nothing per contribution. A block of the parallel loop (`SPAN` true) keeps the
/// particles of its span of a [`ThreadSplit`](super::pair_list::ThreadSplit), whose rows
/// `f` and `torque` are (particles `first..first + f.len()`); it touches no particle
/// beyond its span, so the particles it does not keep are those before it.
struct Sink<'a, const SPAN: bool> {
    f: &'a mut [Vec3],
    torque: &'a mut [Vec3],
    first: usize,
    later: &'a mut Vec<(usize, Vec3, Vec3)>,
}

impl<'a> Sink<'a, false> {
    /// The serial loop's sink, into the whole columns `f` and `torque`.
    fn all(
        f: &'a mut [Vec3],
        torque: &'a mut [Vec3],
        later: &'a mut Vec<(usize, Vec3, Vec3)>,
    ) -> Self {
        Sink {
            f,
            torque,
            first: 0,
            later,
        }
    }
}

impl<'a> Sink<'a, true> {
    /// A block's sink keeping particles `first..first + f.len()` (`torque` as long).
    fn span(
        f: &'a mut [Vec3],
        torque: &'a mut [Vec3],
        first: usize,
        later: &'a mut Vec<(usize, Vec3, Vec3)>,
    ) -> Self {
        Sink {
            f,
            torque,
            first,
            later,
        }
    }
}

impl<const SPAN: bool> Sink<'_, SPAN> {
    /// Where particle x's sums are in the columns, if kept here.
    #[inline(always)]
    fn row(&self, x: usize) -> Option<usize> {
        if SPAN {
            let k = x.wrapping_sub(self.first);
            (k < self.f.len() && k < self.torque.len()).then_some(k)
        } else {
            Some(x)
        }
    }

    /// Whether particle x's sums are kept here.
    #[inline(always)]
    fn in_place(&self, x: usize) -> bool {
        self.row(x).is_some()
    }

    /// The current sums of particle x (kept here).
    #[inline(always)]
    fn get(&self, x: usize) -> (Vec3, Vec3) {
        let k = x - self.first;
        (self.f[k], self.torque[k])
    }

    /// Replaces the sums of particle x (kept here).
    #[inline(always)]
    fn set(&mut self, x: usize, f: Vec3, torque: Vec3) {
        let k = x - self.first;
        self.f[k] = f;
        self.torque[k] = torque;
    }

    /// Adds one contribution to particle x, in place or for later.
    #[inline(always)]
    fn add(&mut self, x: usize, f: Vec3, torque: Vec3) {
        match self.row(x) {
            Some(k) => {
                self.f[k] += f;
                self.torque[k] += torque;
            }
            None => self.later.push((x, f, torque)),
        }
    }
}

/// One combination of sub-models. The history block of a contact is laid out
/// `[normal | cohesion | tangential | rolling]`.
#[derive(Clone, Debug)]
pub struct Kernel<N, T, R, C> {
    /// The normal model.
    pub normal: N,
    /// The tangential model.
    pub tangential: T,
    /// The rolling-friction model.
    pub rolling: R,
    /// The cohesion model.
    pub cohesion: C,
    spec: ModelSpec,
    ntypes: usize,
    slots: Vec<HistorySlot>,
    range_factor: f64,
    /// Group bit of the `fix freeze` particles (0: none), see [`ForceField::set_frozen_group`].
    frozen_bit: u32,
}

impl<N, T, R, C> Kernel<N, T, R, C>
where
    N: NormalModel,
    T: TangentialModel,
    R: RollingModel,
    C: CohesionModel,
{
    /// The number of history values per contact, known at compile time for the
    /// combination (the history block's layout, see [`Kernel::split`]).
    const HISTORY_LEN: usize =
        N::HISTORY.len() + C::HISTORY.len() + T::HISTORY.len() + R::HISTORY.len();

    /// Where the cohesion model's values start in a contact's history block.
    const COHESION_AT: usize = N::HISTORY.len();

    /// Composes the models for a simulation with `ntypes` atom types.
    pub fn new(
        spec: ModelSpec,
        ntypes: usize,
        normal: N,
        tangential: T,
        rolling: R,
        cohesion: C,
    ) -> Self {
        let slots = [N::HISTORY, C::HISTORY, T::HISTORY, R::HISTORY].concat();
        let range_factor = cohesion.range_factor().max(1.0);
        Kernel {
            normal,
            tangential,
            rolling,
            cohesion,
            spec,
            ntypes,
            slots,
            range_factor,
            frozen_bit: 0,
        }
    }

    /// The pair loop on several threads, bitwise identical to the serial loop: the rows are
    /// cut into one block per thread
    /// ([`ThreadSplit`](super::pair_list::ThreadSplit)); each block runs [`Kernel::rows`] on
    /// its own histories, adding in place to the particles of its span (its own slice of
    /// the force columns) and keeping the rest in order, which is added once all blocks
    /// are done.
    fn compute_pairs_parallel(
        &self,
        p: &mut Particles,
        pairs: &mut PairList,
        domain: &Domain,
        step: Step,
    ) {
        let threads = rayon::current_num_threads();
        let select = Self::selects(pairs);
        // A selecting pass's work is in its entries in range, which a settling bed does not
        // spread like its entries (the settled bottom's touch, the falling top's do not).
        let ff = self.range_factor * self.range_factor;
        let cost = select.then_some(|i: usize, j: u32| {
            let j = j as usize;
            let radsum = p.radius[i] + p.radius[j];
            let near = pair_delta(domain, &p.x[i], &p.x[j]).norm_squared() < ff * radsum * radsum;
            1 + SELECTED_ENTRY_COST * usize::from(near)
        });
        let ParallelParts {
            list:
                ListParts {
                    offsets,
                    partners,
                    owners,
                    history,
                    history_len,
                    touching,
                },
            split,
            buffers,
        } = pairs.parallel_parts(threads, self.wants_owners(select), cost);
        let lists = RowLists {
            offsets,
            partners,
            owners,
        };
        let mut state = EntryState { history, touching };
        assert_eq!(history_len, Self::HISTORY_LEN);
        // Each block works in a fork of the pass's scratch, joined back in block order.
        let mut pass = self.cohesion.begin(p);
        let (view, mut f, mut torque) = View::split(p);
        let view = self.pair_view(view);
        let mut blocks = Vec::with_capacity(buffers.len());
        for (t, b) in buffers.iter_mut().enumerate() {
            let rows = split.rows(t);
            let entries = offsets[rows.end] - offsets[rows.start];
            let (mine, rest) = state.split_at(entries, history_len);
            state = rest;
            let span = split.span(t);
            let (fs, f_rest) = f.split_at_mut(span.len());
            let (ts, t_rest) = torque.split_at_mut(span.len());
            (f, torque) = (f_rest, t_rest);
            b.later.clear();
            let sink = Sink::span(fs, ts, span.start, &mut b.later);
            let scratch = self.cohesion.fork(&pass);
            blocks.push((rows, mine, sink, scratch));
        }
        let done: Vec<(usize, C::Scratch)> = blocks
            .into_par_iter()
            .map(|(rows, state, mut sink, mut scratch)| {
                let n = self.rows(
                    &view,
                    domain,
                    lists,
                    rows,
                    state,
                    &mut scratch,
                    step,
                    select,
                    &mut sink,
                );
                (n, scratch)
            })
            .collect();
        let mut interacting = 0;
        for (n, block) in done {
            interacting += n;
            self.cohesion.join(&mut pass, block);
        }
        let (_, f, torque) = View::split(p);
        for b in buffers.iter() {
            for &(x, df, dt) in &b.later {
                f[x] += df;
                torque[x] += dt;
            }
        }
        pairs.set_interacting(interacting);
        self.cohesion.end(pass, p);
    }

    /// The contacts of the rows `rows` (their entries' `state`, in entry order): those in
    /// the interaction range selected first if `select` ([`Kernel::selects`],
    /// [`Kernel::entries_selected`]), else every entry evaluated ([`Kernel::rows_all`]);
    /// every contribution goes to `sink` in entry order. `owners` gives each entry's row
    /// (needed when selecting). Returns the number of entries that produced forces.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn rows<const SPAN: bool>(
        &self,
        view: &View,
        domain: &Domain,
        lists: RowLists,
        rows: Range<usize>,
        state: EntryState,
        scratch: &mut C::Scratch,
        step: Step,
        select: bool,
        sink: &mut Sink<SPAN>,
    ) -> usize {
        if select {
            let pairs = EntryPairs::of_rows(&lists, &rows);
            self.entries_selected(view, domain, pairs, state, scratch, step, sink)
        } else if let Some(models) = self.packed_pair_models(view) {
            let pairs = EntryPairs::of_rows(&lists, &rows);
            self.entries_across_rows(models, view, domain, pairs, state, scratch, step, sink)
        } else {
            let RowLists {
                offsets, partners, ..
            } = lists;
            self.rows_all(
                view, domain, offsets, partners, rows, state, scratch, step, sink,
            )
        }
    }

    /// Every entry of the rows `rows`, each row in chunks of [`ROW_CHUNK`] partners whose
    /// [`Geometry`] is computed first (a combination without a packed path).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn rows_all<const SPAN: bool>(
        &self,
        view: &View,
        domain: &Domain,
        offsets: &[usize],
        partners: &[u32],
        rows: Range<usize>,
        state: EntryState,
        scratch: &mut C::Scratch,
        step: Step,
        sink: &mut Sink<SPAN>,
    ) -> usize {
        let EntryState {
            history,
            mut touching,
        } = state;
        let ff = self.range_factor * self.range_factor;
        let mut geometry = ChunkGeometry::<ROW_CHUNK>::default();
        let mut entry = 0;
        let mut interacting = 0;
        for i in rows {
            let row = &partners[offsets[i]..offsets[i + 1]];
            if row.is_empty() {
                continue;
            }
            // Particle i's sums stay in registers through its row when they are the sink's
            // to keep: only this row adds to them meanwhile (its partners are other
            // particles), so the additions and their order are the same as in place.
            let owned = sink.in_place(i);
            let (mut fi, mut ti) = sink.get(i);
            for chunk in row.chunks(ROW_CHUNK) {
                geometry.fill::<false>(
                    domain,
                    view.x,
                    view.radius,
                    ff,
                    chunk.len(),
                    |k| (i, chunk[k] as usize),
                    None::<fn(usize) -> bool>,
                );
                for (s, &j) in chunk.iter().enumerate() {
                    let j = j as usize;
                    let g = geometry.get(s);
                    let e = entry + s;
                    let t = touching.as_deref_mut();
                    if let Some(acc) = self.entry_pair(view, i, j, e, &g, history, t, scratch, step)
                    {
                        interacting += 1;
                        if owned {
                            fi += acc.fi;
                            ti += acc.ti;
                        } else {
                            sink.later.push((i, acc.fi, acc.ti));
                        }
                        sink.add(j, acc.fj, acc.tj);
                    }
                }
                entry += chunk.len();
            }
            if owned {
                sink.set(i, fi, ti);
            }
        }
        interacting
    }

    /// The entries `pairs` of the list in order (`state` their histories from the first),
    /// for a combination with a packed path (`models`): in groups of [`LANES`]
    /// consecutive entries whatever rows they belong to, their [`PackedGeometry`] and
    /// contacts four at a time ([`Kernel::packed`]), the last `len % LANES` entries of the
    /// block one by one ([`Kernel::entry_pair`]). Packing across rows leaves no row a scalar
    /// tail (a dense bed's rows hold about six partners, so a third of its contacts went
    /// through the scalar path, each costing 2.3 times the instructions of a packed one).
    /// Every contribution is added in place (or kept for later) in entry order, the
    /// owner's through [`OwnerSums`] across consecutive groups: every particle gets the
    /// same additions in the same order as in a loop over the rows that holds the owner's
    /// sums in registers. Returns the number of entries that produced forces.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn entries_across_rows<const SPAN: bool>(
        &self,
        models: Packed,
        view: &View,
        domain: &Domain,
        pairs: EntryPairs,
        state: EntryState,
        scratch: &mut C::Scratch,
        step: Step,
        sink: &mut Sink<SPAN>,
    ) -> usize {
        let EntryPairs { owners, partners } = pairs;
        let EntryState {
            history,
            mut touching,
        } = state;
        let owner = |e: usize| owners[e] as usize;
        let mut interacting = 0;
        let groups = partners.len() / LANES;
        let mut sums = OwnerSums::default();
        for g in 0..groups {
            let first = g * LANES;
            let lanes = LanePairs {
                is: per_lane(|l| owner(first + l)),
                js: per_lane(|l| partners[first + l] as usize),
                es: per_lane(|l| first + l),
            };
            let geometry = PackedGeometry::of(domain, view.x, &lanes.is, &lanes.js);
            let out = self.packed::<true>(models, view, &lanes, &geometry, history, step);
            interacting += out.add_to(sink, &lanes, touching.as_deref_mut(), &mut sums);
        }
        sums.flush(sink);
        for (e, &j) in partners.iter().enumerate().skip(groups * LANES) {
            let (i, j) = (owner(e), j as usize);
            let g = Geometry::new(pair_delta(domain, &view.x[i], &view.x[j]));
            let t = touching.as_deref_mut();
            if let Some(acc) = self.entry_pair(view, i, j, e, &g, history, t, scratch, step) {
                interacting += 1;
                sink.add(i, acc.fi, acc.ti);
                sink.add(j, acc.fj, acc.tj);
            }
        }
        interacting
    }

    /// The entries `pairs` of the list (`state` their histories from the first), in
    /// blocks of [`ENTRY_CHUNK`] whatever rows
    /// they belong to: the candidates in the interaction range are selected first and only
    /// those evaluated, adding to the sink in entry order (an owner's sums in place, as the
    /// row loop's registers hold them: the same additions in the same order). For a list
    /// whose candidates are mostly apart and whose rows are short (a falling bed) this
    /// spares the per-row branches a row loop mispredicts. Returns the number of entries
    /// that produced forces.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn entries_selected<const SPAN: bool>(
        &self,
        view: &View,
        domain: &Domain,
        pairs: EntryPairs,
        state: EntryState,
        scratch: &mut C::Scratch,
        step: Step,
        sink: &mut Sink<SPAN>,
    ) -> usize {
        let EntryPairs { owners, partners } = pairs;
        let EntryState {
            history,
            mut touching,
        } = state;
        // An entry out of range is not visited: it does not touch.
        if let Some(t) = touching.as_deref_mut() {
            t.fill(false);
        }
        let hl = Self::HISTORY_LEN;
        let ff = self.range_factor * self.range_factor;
        let mut geometry = ChunkGeometry::<ENTRY_CHUNK>::default();
        let packed = self.packed_pair_models(view);
        let mut interacting = 0;
        for (c, (is, js)) in owners
            .chunks(ENTRY_CHUNK)
            .zip(partners.chunks(ENTRY_CHUNK))
            .enumerate()
        {
            // A near pair that neither touches nor has a bridge only resets its history.
            let base = c * ENTRY_CHUNK;
            let bridged = |k: usize| {
                let at = (base + k) * Self::HISTORY_LEN + Self::COHESION_AT;
                self.cohesion
                    .acts_across_gap(&history[at..at + C::HISTORY.len()])
            };
            geometry.fill::<true>(
                domain,
                view.x,
                view.radius,
                ff,
                is.len(),
                |k| (is[k] as usize, js[k] as usize),
                (!C::OFF && self.range_factor > 1.0).then_some(bridged),
            );
            for &k in geometry.reset_candidates() {
                let e = base + k;
                self.close_without_cohesion(&mut history[e * hl..(e + 1) * hl]);
            }
            let selected = geometry.selection();
            let mut first = 0;
            if let Some(models) = packed {
                // Whole groups of LANES selected pairs at once, the rest below.
                let mut sums = OwnerSums::default();
                while first + LANES <= selected.end {
                    let lanes = LanePairs {
                        is: per_lane(|l| is[geometry.k[first + l]] as usize),
                        js: per_lane(|l| js[geometry.k[first + l]] as usize),
                        es: per_lane(|l| base + geometry.k[first + l]),
                    };
                    let g = geometry.packed(first);
                    let out = self.packed::<false>(models, view, &lanes, &g, history, step);
                    interacting += out.add_to(sink, &lanes, touching.as_deref_mut(), &mut sums);
                    first += LANES;
                }
                sums.flush(sink);
            }
            for s in selected.skip(first) {
                let k = geometry.k[s];
                let (i, j) = (is[k] as usize, js[k] as usize);
                let g = geometry.get(s);
                let e = base + k;
                let t = touching.as_deref_mut();
                if let Some(acc) = self.entry_pair(view, i, j, e, &g, history, t, scratch, step) {
                    interacting += 1;
                    sink.add(i, acc.fi, acc.ti);
                    sink.add(j, acc.fj, acc.tj);
                }
            }
        }
        interacting
    }

    /// Whether a force pass over `pairs` selects the partners in the interaction range
    /// before computing their square roots ([`ChunkGeometry`]): when fewer than 3/4 of the
    /// entries produced forces at the last pass. Either way the results are the same (a
    /// partner out of range contributes nothing and keeps its history). Selecting costs
    /// instructions per candidate, which a bed whose candidates all touch does not win back
    /// (dense bench deck, N = 1000: 7 % more instructions), and saves the square roots and
    /// the mispredicted touching tests of the candidates apart, which a falling bed does
    /// (settle, N = 10 000, 3000 steps: loop time 1.44 s -> 1.09 s).
    fn selects(pairs: &PairList) -> bool {
        4 * pairs.interacting() < 3 * pairs.len()
    }

    /// The packed path's models for a pair pass over `view` ([`Packed::for_pairs`]: with
    /// its [`Uniform`] bodies when no partner is frozen).
    #[inline(always)]
    fn packed_pair_models(&self, view: &View) -> Option<Packed<'_>> {
        let bodies = view.uniform.filter(|_| self.frozen_bit == 0);
        let models = self.packed_models()?;
        Some(models.for_pairs(bodies.map(|u| (u.reff, u.meff))))
    }

    /// `view` for a pair pass: with [`Uniform`] if this kernel has a packed path, whose
    /// groups then take the common radius and mass.
    fn pair_view<'a>(&self, view: View<'a>) -> View<'a> {
        if self.packed_models().is_some() {
            view.with_uniform()
        } else {
            view
        }
    }

    /// Whether a force pass needs each entry's owner ([`PairList::entry_owners`], made once
    /// per rebuild): a selecting pass, and the packed path's groups across rows.
    fn wants_owners(&self, select: bool) -> bool {
        select || self.packed_models().is_some()
    }

    #[inline(always)]
    fn split(history: &mut [f64]) -> (&mut [f64], &mut [f64], &mut [f64], &mut [f64]) {
        let (hn, rest) = history.split_at_mut(N::HISTORY.len());
        let (hc, rest) = rest.split_at_mut(C::HISTORY.len());
        let (ht, hr) = rest.split_at_mut(T::HISTORY.len());
        (hn, hc, ht, hr)
    }

    /// Evaluates a touching contact whose record holds the surface-model data, in the order
    /// of doc 0: normal (then `F_i += Fn n`), cohesion, tangential, rolling.
    #[inline(always)]
    pub fn touching(
        &self,
        c: &mut Contact,
        history: &mut [f64],
        scratch: &mut C::Scratch,
    ) -> Forces {
        let (hn, hc, ht, hr) = Self::split(history);
        let mut acc = Forces::default();
        self.normal.touching(c, hn);
        acc.add_normal(c, c.fn_);
        self.cohesion.touching(c, hc, scratch, &mut acc);
        self.tangential.touching(c, ht, &mut acc);
        self.rolling.touching(c, hr, &mut acc);
        acc
    }

    /// A contact within the interaction range but not touching: the `surfacesClose` hooks
    /// of the normal, tangential and rolling models (each resets its own history), then the
    /// cohesion model's if it can act across the gap. Returns the forces if the cohesion
    /// model produced any.
    #[inline(always)]
    pub fn close(
        &self,
        c: &mut Contact,
        history: &mut [f64],
        scratch: &mut C::Scratch,
    ) -> Option<Forces> {
        self.close_without_cohesion(history);
        let (_, hc, _, _) = Self::split(history);
        if !self.cohesion.acts_across_gap(hc) {
            return None;
        }
        let mut acc = Forces::default();
        let has_force = self.cohesion.close(c, hc, scratch, &mut acc);
        has_force.then_some(acc)
    }

    /// The `surfacesClose` hooks of the normal, tangential and rolling models.
    #[inline(always)]
    fn close_without_cohesion(&self, history: &mut [f64]) {
        let (hn, _, ht, hr) = Self::split(history);
        self.normal.close(hn);
        self.tangential.close(ht);
        self.rolling.close(hr);
    }

    /// `m* = m_i m_j / (m_i + m_j)`; a frozen partner counts as infinitely heavy, so
    /// `m* = m_j` if i is frozen and `m* = m_i` if j is (fix_freeze.html: the granular pair
    /// styles compute interactions with frozen particles "as if the frozen particle has
    /// infinite mass"; LIGGGHTS 3.8 checked with a ball hitting a frozen one, which rebounds
    /// with the requested restitution coefficient).
    #[inline(always)]
    fn effective_mass(&self, p: &View, i: usize, j: usize) -> f64 {
        let (mi, mj) = (p.mass[i], p.mass[j]);
        if p.mask[j] & self.frozen_bit != 0 {
            mi
        } else if p.mask[i] & self.frozen_bit != 0 {
            mj
        } else {
            mi * mj / (mi + mj)
        }
    }

    /// One pair (i, j) of the particle columns `p` with the separation `geometry` (see
    /// [`Geometry`]): contact iff `r² < (R_i+R_j)²` (strict, doc 1.4), near iff
    /// `r² < ((f² (R_i+R_j)) (R_i+R_j))` with the range factor f > 1. Returns the
    /// force/torque increments, `None` if none.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn pair(
        &self,
        p: &View,
        i: usize,
        j: usize,
        geometry: &Geometry,
        history: &mut [f64],
        scratch: &mut C::Scratch,
        step: Step,
    ) -> Option<Forces> {
        let Geometry {
            delta,
            rsq,
            r,
            rinv,
        } = *geometry;
        let radi = p.radius[i];
        let radj = p.radius[j];
        let radsum = radi + radj;
        let touching = rsq < radsum * radsum;
        if !touching {
            let f = self.range_factor;
            if !(f > 1.0 && rsq < f * f * radsum * radsum) {
                return None;
            }
            // Nothing acts across the gap (no bridge): no kinematics needed.
            let (_, hc, _, _) = Self::split(history);
            if !self.cohesion.acts_across_gap(hc) {
                self.close_without_cohesion(history);
                return None;
            }
        }
        let mi = p.mass[i];
        let mj = p.mass[j];
        let itype = p.kind[i] as usize - 1;
        let jtype = p.kind[j] as usize - 1;
        let mut c = Contact {
            i,
            j,
            is_wall: false,
            itype,
            jtype,
            tp: itype * self.ntypes + jtype,
            update: step.update,
            dt: step.dt,
            delta,
            rsq,
            r,
            rinv,
            radi,
            radj,
            radsum,
            reff: radi * radj / (radi + radj),
            meff: self.effective_mass(p, i, j),
            mi,
            mj,
            omega_i: p.omega[i],
            omega_j: p.omega[j],
            ..Contact::default()
        };
        surface::pair_kinematics(&mut c, &p.v[i], &p.v[j]);
        if touching {
            Some(self.touching(&mut c, history, scratch))
        } else {
            self.close(&mut c, history, scratch)
        }
    }

    /// The contact of entry `e` between i and j of geometry `g`, one at a time: records
    /// whether it touches (if `touching` is recorded) and evaluates it with the entry's
    /// history, the e-th chunk of `HISTORY_LEN` values ([`Kernel::pair`]).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn entry_pair(
        &self,
        view: &View,
        i: usize,
        j: usize,
        e: usize,
        g: &Geometry,
        history: &mut [f64],
        touching: Option<&mut [bool]>,
        scratch: &mut C::Scratch,
        step: Step,
    ) -> Option<Forces> {
        if let Some(t) = touching {
            // The contact test of `pair` (doc 1.4).
            let radsum = view.radius[i] + view.radius[j];
            t[e] = g.rsq < radsum * radsum;
        }
        let hl = Self::HISTORY_LEN;
        self.pair(
            view,
            i,
            j,
            g,
            &mut history[e * hl..(e + 1) * hl],
            scratch,
            step,
        )
    }

    /// One particle against a primitive wall whose resolver gave `gap` and Δ = `to_wall`
    /// (doc 1.4): the record gets `δ_w = -gap`, `d = -Δ`, `R* = R_i`, `m* = m_i`, the wall
    /// velocity at the particle and the wall's material type.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn wall(
        &self,
        p: &View,
        i: usize,
        wall: &PrimitiveWall,
        gap: f64,
        to_wall: Vec3,
        history: &mut [f64],
        scratch: &mut C::Scratch,
        step: Step,
    ) -> Option<Forces> {
        let radi = p.radius[i];
        let itype = p.kind[i] as usize - 1;
        let jtype = wall.wall_type as usize - 1;
        let mi = p.mass[i];
        let mut c = Contact {
            i,
            j: WALL,
            is_wall: true,
            itype,
            jtype,
            tp: itype * self.ntypes + jtype,
            update: step.update,
            dt: step.dt,
            delta: -to_wall,
            radi,
            radj: 0.0,
            radsum: radi,
            reff: radi,
            meff: mi,
            mi,
            mj: 0.0,
            omega_i: p.omega[i],
            omega_j: Vec3::zeros(),
            ..Contact::default()
        };
        let v_wall = wall.velocity_at(&p.x[i]);
        surface::wall_kinematics(&mut c, -gap, &p.v[i], &v_wall);
        if gap <= 0.0 {
            Some(self.touching(&mut c, history, scratch))
        } else {
            self.close(&mut c, history, scratch)
        }
    }

    /// The near particles `near` of a primitive wall with their history rows `values`
    /// (doc 1.4: `gap > wall.cutneighmax` skipped, `gap <= 0` contact, otherwise the
    /// history zeroed beyond the cohesion range), adding into `sink`. The packed
    /// combination takes the touching particles four at a time ([`Kernel::packed_wall`]),
    /// the last `touching % 4` one by one; each particle is near a wall once, so the order
    /// of its additions does not change.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn wall_rows(
        &self,
        view: &View,
        wall: &PrimitiveWall,
        near: &[usize],
        values: &mut [f64],
        sink: &mut WallSink,
        scratch: &mut C::Scratch,
        step: Step,
    ) {
        let range_gap = self.range_factor - 1.0;
        let hl = Self::HISTORY_LEN;
        let packed = self.packed_models();
        let mut lanes = WallLanes::default();
        for (r, &i) in near.iter().enumerate() {
            let radi = view.radius[i];
            let (gap, to_wall) = wall.resolve(&view.x[i], radi);
            if gap > wall.cutneighmax {
                continue;
            }
            if gap <= 0.0 || gap < range_gap * radi {
                if let Some(models) = packed {
                    // range factor 1: here gap <= 0.
                    if lanes.push(i, r, gap, to_wall) {
                        self.packed_wall(models, view, wall, &lanes, values, sink, step);
                        lanes.len = 0;
                    }
                    continue;
                }
                let hist = &mut values[r * hl..(r + 1) * hl];
                self.wall_contact(view, i, wall, gap, to_wall, hist, sink, scratch, step);
            } else {
                values[r * hl..(r + 1) * hl].fill(0.0);
            }
        }
        for l in 0..lanes.len {
            let (i, r) = (lanes.i[l], lanes.row[l]);
            let hist = &mut values[r * hl..(r + 1) * hl];
            let (gap, to_wall) = (lanes.gap[l], lanes.to_wall[l]);
            self.wall_contact(view, i, wall, gap, to_wall, hist, sink, scratch, step);
        }
    }

    /// [`Kernel::wall`] for particle i, its forces added into `sink`.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn wall_contact(
        &self,
        view: &View,
        i: usize,
        wall: &PrimitiveWall,
        gap: f64,
        to_wall: Vec3,
        hist: &mut [f64],
        sink: &mut WallSink,
        scratch: &mut C::Scratch,
        step: Step,
    ) {
        if let Some(acc) = self.wall(view, i, wall, gap, to_wall, hist, scratch, step) {
            sink.f[i - sink.first] += acc.fi;
            sink.torque[i - sink.first] += acc.ti;
        }
    }

    fn check_types(&self, p: &Particles) {
        if let Some(i) = p
            .kind
            .iter()
            .position(|&k| k == 0 || k as usize > self.ntypes)
        {
            self.check_types_failed(p, i);
        }
    }

    fn check_types_failed(&self, p: &Particles, i: usize) -> ! {
        panic!(
            "particle {} has atom type {} but the contact model was built for {} types",
            p.id[i], p.kind[i], self.ntypes
        );
    }
}

impl<N, T, R, C> ForceField for Kernel<N, T, R, C>
where
    N: NormalModel,
    T: TangentialModel,
    R: RollingModel,
    C: CohesionModel,
{
    fn spec(&self) -> &ModelSpec {
        &self.spec
    }

    fn set_frozen_group(&mut self, group_bit: u32) {
        self.frozen_bit = group_bit;
    }

    fn history_slots(&self) -> &[HistorySlot] {
        &self.slots
    }

    fn contact_range_factor(&self) -> f64 {
        self.range_factor
    }

    fn compute_pairs(
        &self,
        p: &mut Particles,
        pairs: &mut PairList,
        domain: &Domain,
        dt: f64,
        update_history: bool,
    ) {
        assert_eq!(
            pairs.history_len(),
            self.slots.len(),
            "the pair list was made for another contact model"
        );
        assert_eq!(
            pairs.owners(),
            p.len(),
            "the pair list is stale: rebuild it after particles are added, removed or sorted"
        );
        self.check_types(p);
        let step = Step {
            dt,
            update: update_history,
        };
        if self.pairs_in_parallel(pairs) {
            self.compute_pairs_parallel(p, pairs, domain, step);
            return;
        }
        let mut scratch = self.cohesion.begin(p);
        let select = Self::selects(pairs);
        let ListParts {
            offsets,
            partners,
            owners,
            history,
            history_len,
            touching,
        } = pairs.parts_mut(self.wants_owners(select));
        assert_eq!(history_len, Self::HISTORY_LEN);
        let (view, f, torque) = View::split(p);
        let view = self.pair_view(view);
        let mut later = Vec::new();
        let mut sink = Sink::all(f, torque, &mut later);
        let rows = 0..offsets.len() - 1;
        let lists = RowLists {
            offsets,
            partners,
            owners,
        };
        let interacting = self.rows(
            &view,
            domain,
            lists,
            rows,
            EntryState { history, touching },
            &mut scratch,
            step,
            select,
            &mut sink,
        );
        pairs.set_interacting(interacting);
        self.cohesion.end(scratch, p);
    }

    fn pair_contacts(
        &self,
        p: &Particles,
        pairs: &PairList,
        domain: &Domain,
        dt: f64,
    ) -> Vec<PairContact> {
        let step = Step { dt, update: false };
        let mut scratch = self.cohesion.begin(p);
        let view = View::new(p);
        let mut out = Vec::new();
        for i in 0..pairs.owners().min(p.len()) {
            for k in pairs.range_of(i) {
                let j = pairs.partner(k);
                let geometry = Geometry::new(pair_delta(domain, &p.x[i], &p.x[j]));
                let radsum = p.radius[i] + p.radius[j];
                if geometry.rsq >= radsum * radsum {
                    continue;
                }
                let mut history = pairs.history(k).to_vec();
                let stored = history.clone();
                if let Some(forces) =
                    self.pair(&view, i, j, &geometry, &mut history, &mut scratch, step)
                {
                    out.push(PairContact {
                        i,
                        j,
                        delta: geometry.delta,
                        forces,
                        history: stored,
                    });
                }
            }
        }
        out
    }

    fn pairs_in_parallel(&self, pairs: &PairList) -> bool {
        !C::PER_PASS_STATE
            && pairs.len() >= PARALLEL_MIN_PAIRS
            && PARALLEL_MIN_INTERACTING_PER_PARTICLE * pairs.interacting() >= pairs.owners()
            && rayon::current_num_threads() > 1
    }

    fn compute_wall(
        &self,
        p: &mut Particles,
        wall: &PrimitiveWall,
        history: &mut WallHistory,
        dt: f64,
        update_history: bool,
        threads: bool,
    ) {
        assert_eq!(
            history.width(),
            self.slots.len(),
            "the wall history was made for another contact model"
        );
        assert!(
            wall.wall_type >= 1 && wall.wall_type as usize <= self.ntypes,
            "wall type {} outside 1..={}",
            wall.wall_type,
            self.ntypes
        );
        let (near, values) = history.parts_mut();
        assert!(
            near.last().is_none_or(|&i| i < p.len()),
            "the wall history is not aligned with the particles"
        );
        if let Some(&i) = near
            .iter()
            .find(|&&i| p.kind[i] == 0 || p.kind[i] as usize > self.ntypes)
        {
            self.check_types_failed(p, i);
        }
        let step = Step {
            dt,
            update: update_history,
        };
        let mut pass = self.cohesion.begin(p);
        let hl = Self::HISTORY_LEN;
        let blocks = if threads && !C::PER_PASS_STATE {
            (near.len() / WALL_BLOCK).clamp(1, rayon::current_num_threads())
        } else {
            1
        };
        let (view, f, torque) = View::split(p);
        if blocks == 1 {
            let mut sink = WallSink {
                f,
                torque,
                first: 0,
            };
            self.wall_rows(&view, wall, near, values, &mut sink, &mut pass, step);
        } else {
            // Block b takes the near particles near[cut(b)..cut(b + 1)] and the force rows
            // from its first particle to the next block's: the blocks' particles are
            // disjoint (near ascends), so each adds only into its own rows, as the serial
            // loop does, and the ruptures are joined in block order.
            let cut = |b: usize| b * near.len() / blocks;
            let mut parts = Vec::with_capacity(blocks);
            let (mut f, mut torque, mut values) = (f, torque, values);
            let mut first = 0;
            for b in 0..blocks {
                let (lo, hi) = (cut(b), cut(b + 1));
                let end = if b + 1 == blocks {
                    first + f.len()
                } else {
                    near[hi]
                };
                let (fb, fr) = std::mem::take(&mut f).split_at_mut(end - first);
                let (tb, tr) = std::mem::take(&mut torque).split_at_mut(end - first);
                let (vb, vr) = std::mem::take(&mut values).split_at_mut((hi - lo) * hl);
                (f, torque, values) = (fr, tr, vr);
                let sink = WallSink {
                    f: fb,
                    torque: tb,
                    first,
                };
                parts.push((&near[lo..hi], vb, sink, self.cohesion.fork(&pass)));
                first = end;
            }
            let done: Vec<C::Scratch> = parts
                .into_par_iter()
                .map(|(near, values, mut sink, mut scratch)| {
                    self.wall_rows(&view, wall, near, values, &mut sink, &mut scratch, step);
                    scratch
                })
                .collect();
            for block in done {
                self.cohesion.join(&mut pass, block);
            }
        }
        self.cohesion.end(pass, p);
    }

    fn effective_youngs_modulus(&self, itype: u32, jtype: u32) -> Option<f64> {
        let (a, b) = (itype as usize, jtype as usize);
        if a == 0 || b == 0 || a > self.ntypes || b > self.ntypes {
            return None;
        }
        self.normal
            .effective_youngs_modulus((a - 1) * self.ntypes + (b - 1))
    }

    fn stress_strain_exponent(&self) -> f64 {
        self.normal.stress_strain_exponent()
    }

    fn notes(&self) -> Vec<String> {
        self.cohesion.notes()
    }
}

#[cfg(test)]
mod tests {
    use super::Uniform;

    /// One radius and one mass, bit for bit, give the pair values as a pair computes them;
    /// any particle that differs (by one ulp, or by the sign of a zero) gives none.
    #[test]
    fn uniform_needs_every_radius_and_mass_equal() {
        let (r, m) = (0.001, 1.0e-5);
        let u = Uniform::of(&[r; 5], &[m; 5]).expect("uniform");
        let bits = |x: f64| x.to_bits();
        assert_eq!(bits(u.radsum), bits(r + r));
        assert_eq!(bits(u.reff), bits(r * r / (r + r)));
        assert_eq!(bits(u.meff), bits(m * m / (m + m)));
        let mut radius = [r; 5];
        radius[4] = f64::from_bits(r.to_bits() + 1);
        assert!(Uniform::of(&radius, &[m; 5]).is_none());
        let mut mass = [m; 5];
        mass[0] = m * (1.0 + f64::EPSILON);
        assert!(Uniform::of(&[r; 5], &mass).is_none());
        assert!(Uniform::of(&[0.0, -0.0], &[m; 2]).is_none());
        assert!(Uniform::of(&[], &[]).is_none());
    }
}
