//! Spatial sorting of the particle arrays (`atom_modify sort Nfreq binsize`, manual
//! atom_modify; docs/dev/liggghts-behaviour.md sections 8 and 14), which keeps particles that
//! are close in space close in memory, so that the pair loop reads neighbours from cache.
//!
//! LIGGGHTS's order, reproduced exactly: at every run set-up and then at the first neighbour
//! rebuild at or after every `Nfreq` steps, particles are binned into cubes of `binsize`
//! (default half the neighbour cutoff) laid over the box, and ordered by bin index
//! `(iz * nby + iy) * nbx + ix`, keeping the previous order within a bin. The bins are laid
//! out once per run, at set-up, from the box and the cutoff of that moment.

use super::domain::Domain;
use super::particles::Vec3;

/// `atom_modify sort Nfreq binsize`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SortSettings {
    /// Sort every this many steps; 0 turns sorting off.
    pub every: u64,
    /// Bin edge (length); 0 means half the neighbour cutoff.
    pub binsize: f64,
}

impl Default for SortSettings {
    /// LIGGGHTS's default: `sort 1000 0.0`.
    fn default() -> Self {
        SortSettings {
            every: 1000,
            binsize: 0.0,
        }
    }
}

/// Up to this many bins per particle the sort counts the particles of every bin.
const MAX_BINS_PER_PARTICLE: usize = 16;

/// The sorting bins of one run.
#[derive(Clone, Debug, PartialEq)]
struct SortBins {
    lo: Vec3,
    /// Bins per length in each dimension, `n_d / L_d`.
    inv: Vec3,
    n: [usize; 3],
}

impl SortBins {
    /// `n_d = floor(L_d / binsize)` (at least 1) bins per dimension over the box, each of
    /// length `L_d / n_d`.
    fn new(domain: &Domain, binsize: f64) -> Self {
        let mut n = [1usize; 3];
        let mut inv = Vec3::zeros();
        for d in 0..3 {
            let length = domain.hi[d] - domain.lo[d];
            n[d] = ((length * (1.0 / binsize)) as usize).max(1);
            inv[d] = n[d] as f64 / length;
        }
        SortBins {
            lo: domain.lo,
            inv,
            n,
        }
    }

    /// The number of bins, if it fits a `usize`.
    fn count(&self) -> Option<usize> {
        self.n[0].checked_mul(self.n[1])?.checked_mul(self.n[2])
    }

    /// The bin of a position; positions outside the box go to the nearest boundary bin.
    fn bin(&self, x: &Vec3) -> usize {
        let mut c = [0usize; 3];
        for d in 0..3 {
            // Truncation toward zero, then clamping, as LIGGGHTS's integer cast and MIN/MAX.
            let k = ((x[d] - self.lo[d]) * self.inv[d]) as i64;
            c[d] = k.clamp(0, self.n[d] as i64 - 1) as usize;
        }
        (c[2] * self.n[1] + c[1]) * self.n[0] + c[0]
    }

    /// The permutation that orders `x` by bin, stably: new index k holds old index
    /// `order[k]`. A counting sort, or, where the bins far outnumber the particles (a
    /// large box holding few particles: a 1 m cube has 2.4e9 bins for 1 mm spheres), a
    /// stable comparison sort, which gives the same order without a count per bin.
    fn permutation(&self, x: &[Vec3], count: usize) -> Vec<usize> {
        let bins: Vec<usize> = x.iter().map(|x| self.bin(x)).collect();
        if count > MAX_BINS_PER_PARTICLE * x.len() + MAX_BINS_PER_PARTICLE {
            let mut order: Vec<usize> = (0..x.len()).collect();
            order.sort_by_key(|&i| bins[i]);
            return order;
        }
        let mut start = vec![0usize; count + 1];
        for &b in &bins {
            start[b + 1] += 1;
        }
        for b in 0..count {
            start[b + 1] += start[b];
        }
        let mut order = vec![0usize; x.len()];
        for (i, &b) in bins.iter().enumerate() {
            order[start[b]] = i;
            start[b] += 1;
        }
        order
    }
}

/// Sorting settings and the state of the current run.
#[derive(Clone, Debug, Default)]
pub struct AtomSort {
    /// The deck's settings.
    pub settings: SortSettings,
    bins: Option<SortBins>,
    /// First step at which the next sort may happen.
    next: i64,
}

/// The state of [`AtomSort`] within a run, for a restart snapshot: the bins laid out at
/// the run's set-up (lower corner, bins per length, bin counts) and the next sort step.
#[derive(Clone, Debug, PartialEq)]
pub struct SortState {
    /// `(lo, inv, n)` of the bins, if any.
    pub bins: Option<(Vec3, Vec3, [usize; 3])>,
    /// First step at which the next sort may happen.
    pub next: i64,
}

impl AtomSort {
    /// The run state, for a restart snapshot.
    pub fn state(&self) -> SortState {
        SortState {
            bins: self.bins.as_ref().map(|b| (b.lo, b.inv, b.n)),
            next: self.next,
        }
    }

    /// Restores what [`Self::state`] gave.
    pub fn restore(&mut self, state: SortState) {
        self.bins = state.bins.map(|(lo, inv, n)| SortBins { lo, inv, n });
        self.next = state.next;
    }

    /// Lays out the bins for a run (at set-up): over the box, of the deck's bin size or half
    /// the neighbour cutoff `cut_neigh_max`. With no bin size (no cutoff and no skin), a
    /// single bin, or more bins than a `usize` counts, nothing is sorted (LIGGGHTS 3.8
    /// stops with "Atom sorting has bin size = 0.0" and "Too many atom sorting bins",
    /// beyond 2^31 - 1 bins).
    pub fn setup(&mut self, domain: &Domain, cut_neigh_max: f64) {
        let binsize = if self.settings.binsize > 0.0 {
            self.settings.binsize
        } else {
            0.5 * cut_neigh_max
        };
        self.bins = (self.settings.every > 0 && binsize > 0.0)
            .then(|| SortBins::new(domain, binsize))
            .filter(|b| b.count().is_some_and(|n| n > 1));
    }

    /// At a neighbour rebuild of step `step` (`setup`: the run's set-up build): the order to
    /// put the particles in, if a sort is due and changes it. A sort schedules the next one
    /// at the next multiple of `Nfreq`.
    pub fn order(&mut self, step: i64, setup: bool, x: &[Vec3]) -> Option<Vec<usize>> {
        let every = self.settings.every as i64;
        if every == 0 || !(setup || step >= self.next) {
            return None;
        }
        self.next = (step / every) * every + every;
        let bins = self.bins.as_ref()?;
        let order = bins.permutation(x, bins.count()?);
        let identity = order.iter().enumerate().all(|(k, &i)| k == i);
        (!identity).then_some(order)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::domain::Boundary;

    fn domain() -> Domain {
        Domain::new(
            Vec3::zeros(),
            Vec3::new(4.0, 2.0, 1.0),
            [[Boundary::Fixed; 2]; 3],
        )
    }

    #[test]
    fn particles_are_ordered_by_bin_z_then_y_then_x_keeping_ties_in_order() {
        let mut sort = AtomSort::default();
        sort.setup(&domain(), 2.0); // bins of 1: 4 x 2 x 1
        let x = [
            Vec3::new(3.5, 1.5, 0.5),  // bin 7
            Vec3::new(0.5, 0.5, 0.5),  // bin 0
            Vec3::new(2.5, 0.5, 0.5),  // bin 2
            Vec3::new(0.2, 0.1, 0.9),  // bin 0
            Vec3::new(-1.0, 9.0, 0.5), // outside: clamped to bin 4
        ];
        assert_eq!(sort.order(0, true, &x), Some(vec![1, 3, 2, 4, 0]));
        // next sort at step 1000: not before, also not at a rebuild
        assert_eq!(sort.order(999, false, &x), None);
        assert_eq!(sort.order(1003, false, &x), Some(vec![1, 3, 2, 4, 0]));
        assert_eq!(sort.next, 2000);
    }

    #[test]
    fn no_sort_when_off_or_with_one_bin() {
        let mut sort = AtomSort {
            settings: SortSettings {
                every: 0,
                binsize: 0.0,
            },
            ..AtomSort::default()
        };
        sort.setup(&domain(), 2.0);
        let x = [Vec3::new(3.5, 0.5, 0.5), Vec3::new(0.5, 0.5, 0.5)];
        assert_eq!(sort.order(0, true, &x), None);
        sort.settings = SortSettings {
            every: 10,
            binsize: 100.0,
        };
        sort.setup(&domain(), 2.0);
        assert_eq!(sort.order(0, true, &x), None);
        sort.settings.binsize = 0.0;
        sort.setup(&domain(), 2.0);
        assert_eq!(sort.order(0, true, &x), Some(vec![1, 0]));
    }

    /// The comparison sort, where the bins far outnumber the particles, orders by bin as
    /// the counting sort does: the positions of the first test in bins of 1e-3 (4000 x 2000
    /// x 1000 bins for five particles, 64 GB of counts in a counting sort), and in bins of
    /// 0.5 (8 x 4 x 2 = 64 bins, counted). Bins too many for a `usize` turn the sort off.
    #[test]
    fn many_bins_per_particle_give_the_same_order_without_a_count_per_bin() {
        let x = [
            Vec3::new(3.5, 1.5, 0.5),
            Vec3::new(0.5, 0.5, 0.5),
            Vec3::new(2.5, 0.5, 0.5),
            Vec3::new(0.2, 0.1, 0.9),
            Vec3::new(-1.0, 9.0, 0.5),
        ];
        // by (iz, iy, ix): 1 (500, 500, 500), 2 (500, 500, 2500), 0 (500, 1500, 3500),
        // 4 (500, 1999, 0), 3 (900, 100, 200); in bins of 0.5 all have iz = 1: 3 (iy 0),
        // 1 and 2 (iy 1, ix 1 and 5), 4 and 0 (iy 3, ix 0 and 7).
        for (cut, order) in [(2e-3, [1, 2, 0, 4, 3]), (1.0, [3, 1, 2, 4, 0])] {
            let mut sort = AtomSort::default();
            sort.setup(&domain(), cut);
            assert_eq!(sort.order(0, true, &x), Some(order.to_vec()), "{cut}");
        }
        let mut sort = AtomSort::default();
        sort.setup(&domain(), 1e-7);
        assert_eq!(sort.order(0, true, &x), None);
    }
}
