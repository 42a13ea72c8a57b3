//! Neighbour lists: which particle pairs can touch before the next rebuild.
//!
//! A pair is listed when `|x_i - x_j| <= (R_i + R_j) * range + skin` (neighbor.html; `range`
//! is 1 for dry contacts and larger for liquid bridges that act at a gap). Candidates come
//! from a cell list with cells at least as large as the largest listed distance, so only the
//! 27 surrounding cells are searched. The list is rebuilt when some particle has moved more
//! than half the skin since the last build (`neigh_modify check yes`), subject to `delay`
//! and `every`, as LIGGGHTS decides it.

use super::domain::Domain;
use super::parallel::{blocks, BLOCK};
use super::particles::{Particles, Vec3};
use crate::contact::pair_list::Candidates;
use rayon::prelude::*;
use std::ops::Range;

/// `neighbor` and `neigh_modify` settings.
#[derive(Clone, Debug, PartialEq)]
pub struct NeighborSettings {
    /// Skin distance (length).
    pub skin: f64,
    /// Steps after a build before the next may happen.
    pub delay: u64,
    /// Consider a rebuild only every this many steps.
    pub every: u64,
    /// Rebuild only if a particle moved more than half the skin.
    pub check: bool,
    /// Build once at the start of each run and never again.
    pub once: bool,
    /// Type pairs (1-based) never listed (`neigh_modify exclude type M N`).
    pub exclude_types: Vec<(u32, u32)>,
    /// Group bit pairs never listed (`neigh_modify exclude group A B`).
    pub exclude_groups: Vec<(u32, u32)>,
}

impl Default for NeighborSettings {
    /// LIGGGHTS's defaults: skin 0.001 (SI), delay 10, every 1, check yes (granular decks
    /// usually set `neigh_modify delay 0`).
    fn default() -> Self {
        NeighborSettings {
            skin: 0.001,
            delay: 10,
            every: 1,
            check: true,
            once: false,
            exclude_types: Vec::new(),
            exclude_groups: Vec::new(),
        }
    }
}

impl NeighborSettings {
    /// Whether the pair (i, j) is excluded from the list.
    fn excluded(&self, p: &Particles, i: usize, j: usize) -> bool {
        let (ti, tj) = (p.kind[i], p.kind[j]);
        let by_type = self
            .exclude_types
            .iter()
            .any(|&(a, b)| (ti, tj) == (a, b) || (ti, tj) == (b, a));
        let (mi, mj) = (p.mask[i], p.mask[j]);
        let by_group = self
            .exclude_groups
            .iter()
            .any(|&(a, b)| (mi & a != 0 && mj & b != 0) || (mi & b != 0 && mj & a != 0));
        by_type || by_group
    }
}

/// Bookkeeping between builds.
#[derive(Clone, Debug, Default)]
pub struct NeighborState {
    /// Positions at the last build.
    x_hold: Vec<Vec3>,
    /// Radii at the last build.
    r_hold: Vec<f64>,
    /// Steps since the last build.
    pub ago: u64,
    /// Builds during the current run (the set-up build is not counted, as in LIGGGHTS).
    pub builds: u64,
    /// Builds triggered at the first step they were allowed: the list may have been stale.
    pub dangerous: u64,
    /// The neighbour cutoff (largest listed distance, length) at the last build.
    pub cut_neigh_max: f64,
    /// A fix asked for a rebuild at this step (insertion).
    forced: bool,
    /// Counts every build (set-up builds included), so that holders of lists derived from
    /// the positions (wall neighbour lists) know when to rebuild theirs.
    pub generation: u64,
}

/// What the per-step neighbour check found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Check {
    /// The list is still valid.
    Keep,
    /// Rebuild now.
    Rebuild,
    /// Particle at this index has a non-finite position.
    NotFinite(usize),
}

impl NeighborState {
    /// Records a build at the current positions.
    pub fn built(&mut self, p: &Particles) {
        self.x_hold.clear();
        self.x_hold.extend_from_slice(&p.x);
        self.r_hold.clear();
        self.r_hold.extend_from_slice(&p.radius);
        self.ago = 0;
        self.forced = false;
        self.generation += 1;
    }

    /// The positions and radii at the last build and whether a rebuild is forced, for a
    /// restart snapshot.
    pub fn held(&self) -> (&[Vec3], &[f64], bool) {
        (&self.x_hold, &self.r_hold, self.forced)
    }

    /// Restores what [`Self::held`] gave (the public counters are set directly).
    pub fn restore_held(&mut self, x_hold: Vec<Vec3>, r_hold: Vec<f64>, forced: bool) {
        self.x_hold = x_hold;
        self.r_hold = r_hold;
        self.forced = forced;
    }

    /// Makes the next check rebuild, whatever `delay`, `every` and `once` say.
    pub fn force_rebuild(&mut self) {
        self.forced = true;
    }

    /// Whether the list was built for another set of particles (added or removed since).
    pub fn is_stale(&self, p: &Particles) -> bool {
        self.x_hold.len() != p.len()
    }

    /// Whether a list built at the last build still holds every pair that can touch now:
    /// the same particles, none moved more than half the skin since (`displace_atoms` and
    /// commands between runs may move them arbitrarily).
    pub fn covers(&self, settings: &NeighborSettings, p: &Particles) -> bool {
        !self.is_stale(p) && !self.displaced(settings, p, false).moved
    }

    /// Whether some particle moved too far since the last build ([`too_far`]) and whether
    /// every displacement is finite, in passes over blocks without early exits (they
    /// vectorise), on several threads if `threads` (the flags are or-ed and and-ed, in
    /// any order). The list must not be stale.
    fn displaced(&self, settings: &NeighborSettings, p: &Particles, threads: bool) -> Displaced {
        let n = p.len();
        let (x, hold) = (&p.x[..n], &self.x_hold[..n]);
        let (r, r_hold) = (&p.radius[..n], &self.r_hold[..n]);
        // A particle that did not grow moved too far iff `d2 > (skin/2)^2`: that test
        // for all, branch-free; the few decks whose particles grow (fix adapt) get the
        // exact test of `too_far` for their block afterwards.
        let quarter = 0.25 * settings.skin * settings.skin;
        let scan = |block: Range<usize>| {
            let (x, hold) = (&x[block.clone()], &hold[block.clone()]);
            let (r, r_hold) = (&r[block.clone()], &r_hold[block.clone()]);
            let mut moved = false;
            let mut grew = false;
            let mut finite = true;
            for i in 0..x.len() {
                let d2 = (x[i] - hold[i]).norm_squared();
                finite &= d2.is_finite();
                moved |= d2 > quarter;
                grew |= r[i] - r_hold[i] > 0.0;
            }
            if grew {
                moved = (0..x.len())
                    .any(|i| too_far(settings, (x[i] - hold[i]).norm_squared(), r[i] - r_hold[i]));
            }
            Displaced { moved, finite }
        };
        if threads {
            blocks(n).map(scan).reduce(Displaced::none, Displaced::or)
        } else {
            scan(0..n)
        }
    }

    /// Called once per step after the first half of integration: decides whether to rebuild
    /// (on the rayon threads if `threads`, see [`super::parallel`]).
    /// The displacement test also catches non-finite positions. A forced rebuild, or a list
    /// built for another number of particles (insertion added some), happens at once,
    /// whatever `delay`, `every` and `once` say.
    pub fn check(&mut self, settings: &NeighborSettings, p: &Particles, threads: bool) -> Check {
        self.ago += 1;
        if self.forced || self.is_stale(p) {
            self.builds += 1;
            return Check::Rebuild;
        }
        if settings.once || self.ago < settings.delay || !self.ago.is_multiple_of(settings.every) {
            return first_not_finite(p).map_or(Check::Keep, Check::NotFinite);
        }
        let decided = if !settings.check {
            Check::Rebuild
        } else {
            let Displaced { moved, finite } = self.displaced(settings, p, threads);
            // The rare non-finite particle is looked for afterwards.
            if !finite {
                let (x, hold) = (&p.x, &self.x_hold);
                let first = (0..p.len()).find(|&i| !(x[i] - hold[i]).norm_squared().is_finite());
                return Check::NotFinite(first.expect("a displacement is not finite"));
            }
            if moved {
                Check::Rebuild
            } else {
                Check::Keep
            }
        };
        if decided == Check::Rebuild {
            self.builds += 1;
            if self.ago == settings.every.max(settings.delay) && settings.check {
                self.dangerous += 1;
            }
        }
        decided
    }
}

/// What [`NeighborState::displaced`] found.
struct Displaced {
    /// Some particle moved too far for the list.
    moved: bool,
    /// Every displacement is finite.
    finite: bool,
}

impl Displaced {
    /// What an empty block gives.
    fn none() -> Self {
        Displaced {
            moved: false,
            finite: true,
        }
    }

    /// What two blocks give together.
    fn or(self, other: Self) -> Self {
        Displaced {
            moved: self.moved | other.moved,
            finite: self.finite & other.finite,
        }
    }
}

/// Whether a particle that moved by `sqrt(d2)` and grew by `growth` since the last build
/// needs a rebuild: `d2 > (skin/2)^2`, or with growth `sqrt(d2) + growth > skin/2`.
#[inline(always)]
fn too_far(settings: &NeighborSettings, d2: f64, growth: f64) -> bool {
    if growth > 0.0 {
        d2.sqrt() + growth > 0.5 * settings.skin
    } else {
        d2 > 0.25 * settings.skin * settings.skin
    }
}

fn first_not_finite(p: &Particles) -> Option<usize> {
    p.x.iter()
        .position(|x| !(x.x.is_finite() && x.y.is_finite() && x.z.is_finite()))
}

/// The flat index of cell `c` in a grid of `cells` cells, x fastest.
#[inline(always)]
fn flat_index(c: [usize; 3], cells: [usize; 3]) -> usize {
    (c[2] * cells[1] + c[1]) * cells[0] + c[0]
}

/// The members of cell `ci` and its neighbours (up to 27 cells; periodic dimensions of at
/// least 3 cells wrap around) as ranges of the cell-ordered member list, whose cell `c`
/// holds `start[c]..start[c + 1]`: the up to three x-adjacent cells of each of the nine
/// (y, z) rows of the stencil are consecutive in flat order, so a row is one range, or two
/// where it wraps around x. The cells are distinct, so every member appears once.
fn stencil_runs(
    ci: [usize; 3],
    cells: [usize; 3],
    domain: &Domain,
    start: &[usize],
    out: &mut Vec<Range<usize>>,
) {
    // A cell off the grid's faces (most of them): nine rows of three cells, none wrapped.
    if (0..3).all(|d| ci[d] >= 1 && ci[d] + 1 < cells[d]) {
        let (row, layer) = (cells[0], cells[0] * cells[1]);
        let low = flat_index(ci, cells) - layer - row;
        for dz in 0..3 {
            for dy in 0..3 {
                let centre = low + dz * layer + dy * row;
                out.push(start[centre - 1]..start[centre + 2]);
            }
        }
        return;
    }
    // The neighbour `off` (-1, 0, 1) of `ci` along `d`, wrapped or absent.
    let along = |d: usize, off: i64| -> Option<usize> {
        let (k, m) = (ci[d] as i64 + off, cells[d] as i64);
        if (0..m).contains(&k) {
            Some(k as usize)
        } else if domain.periodic(d) && m >= 3 {
            Some(k.rem_euclid(m) as usize)
        } else {
            None
        }
    };
    for dz in -1i64..=1 {
        for dy in -1i64..=1 {
            let (Some(cy), Some(cz)) = (along(1, dy), along(2, dz)) else {
                continue;
            };
            let mut run = |from: usize, to: usize| {
                out.push(
                    start[flat_index([from, cy, cz], cells)]
                        ..start[flat_index([to, cy, cz], cells) + 1],
                );
            };
            match (along(0, -1), along(0, 1)) {
                (Some(left), Some(right)) if left > ci[0] => {
                    run(0, right);
                    run(left, left);
                }
                (Some(left), Some(right)) if right < ci[0] => {
                    run(left, ci[0]);
                    run(right, right);
                }
                (left, right) => run(left.unwrap_or(ci[0]), right.unwrap_or(ci[0])),
            }
        }
    }
}

/// All pairs (i < j by index) whose centres are within `(R_i + R_j) * range + skin`, found
/// with a cell list; periodic dimensions use the minimum image (the box must be at least
/// twice the cutoff there, which [`cutoff_fits`] checks). From `2 BLOCK` particles the rows
/// are searched in [`blocks`] of owners on the rayon threads (a build is
/// milliseconds of work, worth waking the threads for; the rows are the same).
pub fn find_pairs(
    p: &Particles,
    domain: &Domain,
    settings: &NeighborSettings,
    range: f64,
) -> Candidates {
    let n = p.len();
    if n < 2 {
        return Candidates::empty(n);
    }
    let max_radius = p.radius.iter().copied().fold(0.0, f64::max);
    let cutoff = 2.0 * max_radius * range + settings.skin;
    // The cell grid spans the particles (shrink-wrapped and fixed boxes alike) or the box
    // in periodic dimensions.
    let mut lo = Vec3::repeat(f64::INFINITY);
    let mut hi = Vec3::repeat(f64::NEG_INFINITY);
    for x in &p.x {
        lo = lo.inf(x);
        hi = hi.sup(x);
    }
    let mut cells = [1usize; 3];
    for d in 0..3 {
        if domain.periodic(d) {
            lo[d] = domain.lo[d];
            hi[d] = domain.hi[d];
        }
        let extent = (hi[d] - lo[d]).max(0.0);
        // At most ~2 cells per particle per dimension keeps memory bounded for sparse scenes.
        let limit = (2.0 * (n as f64).cbrt()).ceil().max(1.0) as usize * 4;
        cells[d] = ((extent / cutoff).floor() as usize).clamp(1, limit.max(1));
        if domain.periodic(d) && cells[d] < 3 {
            cells[d] = 1;
        }
    }
    let size = Vec3::new(
        (hi.x - lo.x).max(cutoff) / cells[0] as f64,
        (hi.y - lo.y).max(cutoff) / cells[1] as f64,
        (hi.z - lo.z).max(cutoff) / cells[2] as f64,
    );
    let grid = CellGrid::new(p, lo, size, cells);
    let order = PartnerOrder::new(domain, cutoff);
    let bins = if domain.any_periodic() {
        Vec::new()
    } else {
        grid.xs.iter().map(|x| order.bin(x)).collect()
    };
    let search = Search {
        p,
        domain,
        settings,
        range,
        order,
        periodic: domain.any_periodic(),
        excluding: !(settings.exclude_types.is_empty() && settings.exclude_groups.is_empty()),
        grid,
        bins,
    };
    if n < 2 * BLOCK || rayon::current_num_threads() < 2 {
        return search.rows(0..n);
    }
    // Blocks of owners on the threads, joined in order: the same rows.
    let found: Vec<Candidates> = blocks(n).map(|b| search.rows(b)).collect();
    let mut pairs = Candidates::new();
    for block in found {
        pairs.append(block);
    }
    pairs
}

/// The particles sorted into the cells of the search (each cell's members in increasing
/// index order).
struct CellGrid {
    lo: Vec3,
    size: Vec3,
    cells: [usize; 3],
    /// Cell c's members are `members[start[c]..start[c + 1]]`.
    start: Vec<usize>,
    members: Vec<u32>,
    /// The members' positions and radii in cell order: the search reads them as streams.
    xs: Vec<Vec3>,
    rs: Vec<f64>,
}

impl CellGrid {
    /// The particles of `p` in `cells` cells of `size` from `lo` (counting sort).
    fn new(p: &Particles, lo: Vec3, size: Vec3, cells: [usize; 3]) -> Self {
        let mut grid = CellGrid {
            lo,
            size,
            cells,
            start: Vec::new(),
            members: Vec::new(),
            xs: Vec::new(),
            rs: Vec::new(),
        };
        let total = cells[0] * cells[1] * cells[2];
        let mut start = vec![0usize; total + 1];
        let home: Vec<usize> =
            p.x.iter()
                .map(|x| flat_index(grid.cell_of(x), cells))
                .collect();
        for &c in &home {
            start[c + 1] += 1;
        }
        for c in 0..total {
            start[c + 1] += start[c];
        }
        let mut fill = start.clone();
        let mut members = vec![0u32; p.len()];
        for (i, &c) in home.iter().enumerate() {
            members[fill[c]] = i as u32;
            fill[c] += 1;
        }
        grid.xs = members.iter().map(|&j| p.x[j as usize]).collect();
        grid.rs = members.iter().map(|&j| p.radius[j as usize]).collect();
        grid.start = start;
        grid.members = members;
        grid
    }

    /// The cell of position `x` (clamped to the grid).
    fn cell_of(&self, x: &Vec3) -> [usize; 3] {
        let mut c = [0usize; 3];
        for d in 0..3 {
            let k = ((x[d] - self.lo[d]) / self.size[d]).floor();
            c[d] = (k.max(0.0) as usize).min(self.cells[d] - 1);
        }
        c
    }
}

/// One neighbour search: the grid and what decides a pair.
struct Search<'a> {
    p: &'a Particles,
    domain: &'a Domain,
    settings: &'a NeighborSettings,
    range: f64,
    order: PartnerOrder,
    periodic: bool,
    excluding: bool,
    grid: CellGrid,
    /// Without periodic dimensions: each member's bin in LIGGGHTS's partner order, in cell
    /// order (a member is binned once per build rather than once per row it is listed in).
    bins: Vec<[i64; 3]>,
}

impl Search<'_> {
    /// The rows of the owners `owners`, in order.
    fn rows(&self, owners: Range<usize>) -> Candidates {
        if self.periodic {
            self.rows_of::<true>(owners)
        } else {
            self.rows_of::<false>(owners)
        }
    }

    /// [`Self::rows`] with (`PERIODIC`) or without minimum images: each owner's stencil is
    /// scanned for the members within reach ([`Self::within_reach`]), which are then ordered as
    /// LIGGGHTS lists them.
    fn rows_of<const PERIODIC: bool>(&self, owners: Range<usize>) -> Candidates {
        let Search {
            p,
            domain,
            settings,
            ref order,
            excluding,
            ref grid,
            ref bins,
            ..
        } = *self;
        let (members, xs) = (&grid.members[..], &grid.xs[..]);
        let mut pairs = Candidates::new();
        // Nine rows of the stencil, each one range or two.
        let mut runs = Vec::with_capacity(18);
        let mut stencil_of = None;
        let mut near = Vec::new();
        let mut mine = Vec::new();
        for i in owners {
            let ci = grid.cell_of(&p.x[i]);
            // The stencil of the previous particle's cell serves again (sorted particles
            // come cell by cell); the row is sorted below, so the order of the runs does
            // not matter.
            if stencil_of != Some(ci) {
                stencil_of = Some(ci);
                runs.clear();
                stencil_runs(ci, grid.cells, domain, &grid.start, &mut runs);
            }
            // Room for every member of the stencil, kept or not (written before it is read).
            let members_in_stencil: usize = runs.iter().map(|r| r.len()).sum();
            if near.len() < members_in_stencil {
                near.resize(members_in_stencil, 0);
            }
            let mut kept = 0;
            for run in &runs {
                kept = self.within_reach::<PERIODIC>(i, run.clone(), &mut near, kept);
            }
            mine.clear();
            let xi = p.x[i];
            for &k in &near[..kept] {
                let (k, j) = (k as usize, members[k as usize] as usize);
                if excluding && settings.excluded(p, i, j) {
                    continue;
                }
                if PERIODIC {
                    // A periodic partner is binned where the owner sees it, an image after
                    // the particles of its bin.
                    let seen = xi - domain.minimum_image(xi - xs[k]);
                    mine.push((order.bin(&seen), seen != xs[k], j));
                } else {
                    mine.push((bins[k], false, j));
                }
            }
            mine.sort_unstable();
            pairs.push_row(mine.iter().map(|&(_, _, j)| j));
        }
        pairs
    }

    /// Writes to `near[kept..]` the cell-order index of every member of `run` that owner `i`
    /// lists, and returns the new count of kept indices: `j > i` (each pair is kept once,
    /// by its lower index) within `(R_i + R_j) * range + skin`. Branch-free: every member's
    /// index is written, and only the kept ones are advanced past (what the test keeps is
    /// unpredictable). `near` must have room for all of `run` after `kept`.
    #[inline(always)]
    fn within_reach<const PERIODIC: bool>(
        &self,
        i: usize,
        run: Range<usize>,
        near: &mut [u32],
        mut kept: usize,
    ) -> usize {
        let grid = &self.grid;
        let (xi, ri) = (self.p.x[i], self.p.radius[i]);
        let (skin, range) = (self.settings.skin, self.range);
        let members = &grid.members[run.clone()];
        let xs = &grid.xs[run.clone()];
        let rs = &grid.rs[run.clone()];
        for (c, ((&j, x), &r)) in members.iter().zip(xs).zip(rs).enumerate() {
            let mut d = xi - x;
            if PERIODIC {
                d = self.domain.minimum_image(d);
            }
            let reach = (ri + r) * range + skin;
            near[kept] = (run.start + c) as u32;
            kept += usize::from((j as usize > i) & (d.norm_squared() <= reach * reach));
        }
        kept
    }
}

/// LIGGGHTS's neighbour bins (neighbor.cpp `setup_bins`, `coord2bin`): `n_d = floor(L_d /
/// (cutoff/2))` bins (at least 1) per box dimension, each `L_d / n_d` long, continued
/// beyond the box. LIGGGHTS lists the partners of a particle bin by bin in increasing
/// `(z, y, x)` order, in increasing index within a bin, periodic images after the particles
/// themselves; wetdem lists them in the same order, so that the forces on a particle are
/// summed in LIGGGHTS's order.
struct PartnerOrder {
    lo: Vec3,
    hi: Vec3,
    inv: Vec3,
    n: [i64; 3],
}

impl PartnerOrder {
    fn new(domain: &Domain, cutoff: f64) -> Self {
        let binsize_inv = 1.0 / (0.5 * cutoff);
        let mut n = [1i64; 3];
        let mut inv = Vec3::zeros();
        for d in 0..3 {
            let length = domain.hi[d] - domain.lo[d];
            n[d] = ((length * binsize_inv) as i64).max(1);
            inv[d] = 1.0 / (length / n[d] as f64);
        }
        PartnerOrder {
            lo: domain.lo,
            hi: domain.hi,
            inv,
            n,
        }
    }

    /// The bin of a position as `[z, y, x]` (compared lexicographically).
    fn bin(&self, x: &Vec3) -> [i64; 3] {
        let mut c = [0i64; 3];
        for d in 0..3 {
            let k = if x[d] >= self.hi[d] {
                ((x[d] - self.hi[d]) * self.inv[d]) as i64 + self.n[d]
            } else if x[d] >= self.lo[d] {
                (((x[d] - self.lo[d]) * self.inv[d]) as i64).min(self.n[d] - 1)
            } else {
                ((x[d] - self.lo[d]) * self.inv[d]) as i64 - 1
            };
            c[2 - d] = k;
        }
        c
    }
}

/// Whether periodic dimensions are long enough for the minimum-image search: each periodic
/// box length must exceed twice the largest neighbour distance.
pub fn cutoff_fits(domain: &Domain, cutoff: f64) -> Result<(), String> {
    for d in 0..3 {
        let length = domain.hi[d] - domain.lo[d];
        if domain.periodic(d) && length <= 2.0 * cutoff {
            return Err(format!(
                "the periodic box is {length} long in {} but must be longer than twice the \
                 neighbour cutoff ({cutoff}): wetdem does not yet use more than one periodic image",
                ["x", "y", "z"][d]
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::PairList;
    use crate::engine::domain::Boundary;
    use crate::engine::particles::NewParticle;

    /// `n` spheres of radius 1 mm, 1 cm apart along x.
    fn row_of(n: i64) -> Particles {
        let mut p = Particles::default();
        for k in 0..n {
            p.push(NewParticle {
                id: k + 1,
                kind: 1,
                x: Vec3::new(k as f64 * 0.01, 0.0, 0.0),
                radius: 0.001,
                density: 2500.0,
            });
        }
        p
    }

    /// A position that turned NaN or infinite is caught by the per-step check, in the
    /// displacement test and between allowed builds alike (the run loop then stops naming
    /// the particle and the step).
    #[test]
    fn the_check_reports_non_finite_positions() {
        let p = row_of(3);
        for (delay, threads) in [(0, false), (0, true), (10, false)] {
            let settings = NeighborSettings {
                delay,
                ..NeighborSettings::default()
            };
            let mut state = NeighborState::default();
            state.built(&p);
            let mut q = p.clone();
            q.x[1].y = f64::NAN;
            assert_eq!(state.check(&settings, &q, threads), Check::NotFinite(1));
            q.x[1].y = 0.0;
            q.x[2].z = f64::INFINITY;
            assert_eq!(state.check(&settings, &q, threads), Check::NotFinite(2));
        }
    }

    /// The displacement check: a particle that moved more than half the skin triggers a
    /// rebuild; one that moved less does only if its growth makes up the rest
    /// (`sqrt(d2) + growth > skin/2`), on one thread and several.
    #[test]
    fn the_check_counts_growth_towards_half_the_skin() {
        let p = row_of(9);
        let settings = NeighborSettings {
            delay: 0,
            ..NeighborSettings::default()
        };
        let half = 0.5 * settings.skin;
        for threads in [false, true] {
            let check = |moved: f64, grown: f64| {
                let mut state = NeighborState::default();
                state.built(&p);
                let mut q = p.clone();
                q.x[7].y += moved;
                q.radius[7] += grown;
                state.check(&settings, &q, threads)
            };
            assert_eq!(check(0.9 * half, 0.0), Check::Keep);
            assert_eq!(check(1.1 * half, 0.0), Check::Rebuild);
            assert_eq!(check(0.9 * half, 0.2 * half), Check::Rebuild);
            assert_eq!(check(0.7 * half, 0.2 * half), Check::Keep);
            // Shrinking does not count: the plain test.
            assert_eq!(check(0.9 * half, -0.5 * half), Check::Keep);
        }
    }

    /// A deterministic pseudo-random sequence in [0, 1) (xorshift), for test layouts.
    fn uniform(state: &mut u64) -> f64 {
        *state ^= *state << 13;
        *state ^= *state >> 7;
        *state ^= *state << 17;
        (*state >> 11) as f64 / (1u64 << 53) as f64
    }

    /// `n` particles scattered uniformly in the unit cube (seed `state`), particle k of
    /// radius `radius(k)`.
    fn scattered(n: usize, mut state: u64, radius: impl Fn(usize) -> f64) -> Particles {
        let mut p = Particles::default();
        for k in 0..n {
            let x = Vec3::new(
                uniform(&mut state),
                uniform(&mut state),
                uniform(&mut state),
            );
            p.push(NewParticle {
                id: 0,
                kind: 1,
                x,
                radius: radius(k),
                density: 1.0,
            });
        }
        p
    }

    fn brute_force(p: &Particles, domain: &Domain, skin: f64) -> Vec<(usize, usize)> {
        let mut pairs = Vec::new();
        for i in 0..p.len() {
            for j in i + 1..p.len() {
                let d = domain.minimum_image(p.x[i] - p.x[j]);
                let reach = p.radius[i] + p.radius[j] + skin;
                if d.norm_squared() <= reach * reach {
                    pairs.push((i, j));
                }
            }
        }
        pairs
    }

    #[test]
    fn cell_search_finds_exactly_the_brute_force_pairs_with_a_size_ratio_of_20() {
        for periodic in [false, true] {
            let b = if periodic {
                Boundary::Periodic
            } else {
                Boundary::Fixed
            };
            let domain = Domain::new(Vec3::zeros(), Vec3::repeat(1.0), [[b; 2]; 3]);
            let p = scattered(600, 0x9e3779b97f4a7c15, |k| {
                if k % 50 == 0 {
                    0.04
                } else {
                    0.002
                }
            });
            let settings = NeighborSettings {
                skin: 0.01,
                ..NeighborSettings::default()
            };
            let mut list = PairList::new(Vec::new(), 1.0);
            list.rebuild(find_pairs(&p, &domain, &settings, 1.0), &p, &domain);
            let mut found: Vec<(usize, usize)> = (0..list.owners())
                .flat_map(|i| list.partners_of(i).iter().map(move |&j| (i, j as usize)))
                .collect();
            found.sort_unstable();
            assert_eq!(
                found,
                brute_force(&p, &domain, 0.01),
                "periodic = {periodic}"
            );
        }
    }

    /// Periodic boxes of 2 to 4 search cells per dimension (cutoffs of 0.45 to 0.24 in a unit
    /// box): a stencil of 3 cells wraps onto distinct cells from 3 on and the box is one cell
    /// along a dimension below it; the brute-force pairs either way, each once.
    #[test]
    fn periodic_boxes_of_few_cells_list_each_pair_once() {
        let domain = Domain::new(
            Vec3::zeros(),
            Vec3::repeat(1.0),
            [[Boundary::Periodic; 2]; 3],
        );
        let p = scattered(400, 0x2545f4914f6cdd1d, |_| 0.01);
        for (cutoff, cells) in [(0.45f64, 2), (0.3, 3), (0.24, 4)] {
            let skin = cutoff - 0.02;
            assert_eq!((1.0 / cutoff).floor() as usize, cells);
            let settings = NeighborSettings {
                skin,
                ..NeighborSettings::default()
            };
            let mut found: Vec<(usize, usize)> =
                find_pairs(&p, &domain, &settings, 1.0).pairs().collect();
            found.sort_unstable();
            assert_eq!(found, brute_force(&p, &domain, skin), "cutoff {cutoff}");
        }
    }

    /// In a fixed box each row lists its partners as LIGGGHTS does: by the (z, y, x) bin of
    /// the partner's own position (bins of half the cutoff, [`PartnerOrder`]), then by index.
    #[test]
    fn a_row_lists_its_partners_in_liggghts_bin_order() {
        let domain = Domain::new(Vec3::zeros(), Vec3::repeat(1.0), [[Boundary::Fixed; 2]; 3]);
        let p = scattered(3000, 0x5851f42d4c957f2d, |k| 0.01 + 0.002 * (k % 5) as f64);
        let settings = NeighborSettings {
            skin: 0.02,
            ..NeighborSettings::default()
        };
        let found: Vec<(usize, usize)> = find_pairs(&p, &domain, &settings, 1.0).pairs().collect();
        assert!(found.len() > 1500, "only {} pairs", found.len());
        let cutoff = 2.0 * 0.018 + 0.02;
        let order = PartnerOrder::new(&domain, cutoff);
        for i in 0..p.len() {
            let row: Vec<usize> = found.iter().filter(|q| q.0 == i).map(|q| q.1).collect();
            let mut expected = row.clone();
            expected.sort_by_key(|&j| (order.bin(&p.x[j]), j));
            assert_eq!(row, expected, "row of particle {i}");
        }
    }

    /// From `2 BLOCK` particles the search runs in blocks on the threads: the rows, their
    /// order included, are those of one thread, and exactly the brute-force pairs.
    #[test]
    fn the_search_in_blocks_gives_the_rows_of_one_thread() {
        let domain = Domain::new(Vec3::zeros(), Vec3::repeat(1.0), [[Boundary::Fixed; 2]; 3]);
        let p = scattered(3 * BLOCK, 0x2545f4914f6cdd1d, |_| 0.01);
        let settings = NeighborSettings {
            skin: 0.005,
            ..NeighborSettings::default()
        };
        let on = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build();
            pool.unwrap()
                .install(|| find_pairs(&p, &domain, &settings, 1.0))
        };
        let (one, two) = (on(1), on(2));
        assert_eq!(one, two);
        let mut found: Vec<(usize, usize)> = two.pairs().collect();
        assert!(found.len() > 1000, "only {} pairs", found.len());
        found.sort_unstable();
        assert_eq!(found, brute_force(&p, &domain, 0.005));
    }
}
