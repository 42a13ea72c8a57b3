//! The separations of candidate pairs: the minimum-image difference LIGGGHTS computes, one
//! pair's [`Geometry`], four pairs' (`PackedGeometry`), and the blocks of geometries the
//! pair loop computes together (`ChunkGeometry`).

use super::real::{per_lane, Real, F4, LANES};
use crate::engine::domain::Domain;
use crate::engine::particles::Vec3;
use std::ops::Range;

/// `d = x_i - x_j` as LIGGGHTS computes it against a ghost image: in a periodic dimension
/// where the minimum image is another image of j, `d_k = x_i,k - (x_j,k ± L_k)` (the ghost
/// coordinate is `x_j + L` rounded first, as LAMMPS's border communication does); otherwise
/// the plain difference (m).
#[inline(always)]
pub fn pair_delta(domain: &Domain, xi: &Vec3, xj: &Vec3) -> Vec3 {
    let mut d = Vec3::new(xi.x - xj.x, xi.y - xj.y, xi.z - xj.z);
    if !domain.any_periodic() {
        return d;
    }
    let wrapped = domain.minimum_image(d);
    let l = domain.lengths();
    for k in 0..3 {
        if wrapped[k] != d[k] {
            let shift = if wrapped[k] < d[k] { l[k] } else { -l[k] };
            d[k] = xi[k] - (xj[k] + shift);
        }
    }
    d
}

/// Partners of a row whose [`Geometry`] is computed together, before their contacts are
/// evaluated: the square roots and divisions of a chunk are independent of each other (and
/// the loops vectorise), instead of heading every contact's chain of dependent operations
/// (dense bench deck, one thread: about 5 % less loop time, from few runs on a noisy machine).
pub(super) const ROW_CHUNK: usize = 16;

/// The separation of a pair: `d = x_i - x_j` (m, see [`pair_delta`]), `rsq = d_x² + d_y² +
/// d_z²` (m², summed in that order), `r = sqrt(rsq)` (m) and `rinv = 1 / r` (1/m). `r` and
/// `rinv` are computed for every candidate, touching or not; a pair that does not interact
/// never reads them.
#[derive(Clone, Copy, Debug, Default)]
pub struct Geometry {
    /// `d = x_i - x_j` (m).
    pub delta: Vec3,
    /// `|d|²` (m²).
    pub rsq: f64,
    /// `|d|` (m).
    pub r: f64,
    /// `1 / |d|` (1/m).
    pub rinv: f64,
}

impl Geometry {
    /// The geometry of one separation `delta`.
    #[inline(always)]
    pub fn new(delta: Vec3) -> Self {
        let rsq = delta.x * delta.x + delta.y * delta.y + delta.z * delta.z;
        let r = rsq.sqrt();
        Geometry {
            delta,
            rsq,
            r,
            rinv: 1.0 / r,
        }
    }
}

/// The [`Geometry`] of [`LANES`] pairs, one per lane, each lane bitwise that of
/// [`Geometry::new`] for the pair's [`pair_delta`].
#[derive(Clone, Copy)]
pub(super) struct PackedGeometry {
    /// `d = x_i - x_j` (m), by component.
    pub(super) d: [F4; 3],
    /// `|d|²` (m²).
    pub(super) rsq: F4,
    /// `|d|` (m).
    pub(super) r: F4,
    /// `1 / |d|` (1/m).
    pub(super) rinv: F4,
}

impl PackedGeometry {
    /// The geometries of the pairs `(is[l], js[l])`: the differences four at a time
    /// in a box without periodic dimensions, pair by pair ([`pair_delta`]) otherwise.
    #[inline(always)]
    pub(super) fn of(
        domain: &Domain,
        x: &[Vec3],
        is: &[usize; LANES],
        js: &[usize; LANES],
    ) -> Self {
        let d = if domain.any_periodic() {
            let d = per_lane(|l| pair_delta(domain, &x[is[l]], &x[js[l]]));
            [
                F4::from_fn(|l| d[l].x),
                F4::from_fn(|l| d[l].y),
                F4::from_fn(|l| d[l].z),
            ]
        } else {
            let at = |k: usize, xs: &[usize; LANES]| F4::from_fn(|l| x[xs[l]][k]);
            [
                at(0, is) - at(0, js),
                at(1, is) - at(1, js),
                at(2, is) - at(2, js),
            ]
        };
        let rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        let r = rsq.sqrt();
        PackedGeometry {
            d,
            rsq,
            r,
            rinv: F4::splat(1.0) / r,
        }
    }
}

/// Entries of the pair loop's selecting form (`Kernel::entries_selected`) whose
/// [`Geometry`] is computed together: the selection runs over the list's entries in blocks
/// of this many, whatever rows they belong to.
pub(super) const ENTRY_CHUNK: usize = 64;

/// The separations of up to `W` candidate pairs, computed together before their contacts
/// are evaluated, and (when selecting) the selection of those within the interaction range,
/// compacted in entry order (structure of arrays): the square roots and divisions of the
/// selected pairs compile to packed instructions (`sqrtpd`, `divpd`, which round as the
/// scalar ones do), and a candidate out of range costs none of them (the settle and
/// heat_liquid bench decks: most candidates of a falling bed are apart).
#[derive(Clone, Copy)]
pub(super) struct ChunkGeometry<const W: usize> {
    /// The number of selected pairs; selected pair s is candidate `k[s]` of the block
    /// (written only when selecting; otherwise every candidate is selected, s = k).
    pub(super) selected: usize,
    /// The number of candidates within range that are not evaluated (see
    /// [`ChunkGeometry::fill`]); reset candidate s is candidate `reset_k[s]` of the block.
    pub(super) resets: usize,
    pub(super) reset_k: [usize; W],
    pub(super) k: [usize; W],
    pub(super) dx: [f64; W],
    pub(super) dy: [f64; W],
    pub(super) dz: [f64; W],
    pub(super) rsq: [f64; W],
    pub(super) r: [f64; W],
    pub(super) rinv: [f64; W],
}

impl<const W: usize> Default for ChunkGeometry<W> {
    fn default() -> Self {
        let zero = [0.0; W];
        ChunkGeometry {
            selected: 0,
            resets: 0,
            reset_k: [0; W],
            k: [0; W],
            dx: zero,
            dy: zero,
            dz: zero,
            rsq: zero,
            r: zero,
            rinv: zero,
        }
    }
}

impl<const W: usize> ChunkGeometry<W> {
    /// The indices `0..selected`, bounded by `W` so that the compiler drops the bounds
    /// checks of [`ChunkGeometry::get`].
    #[inline(always)]
    pub(super) fn selection(&self) -> Range<usize> {
        0..self.selected.min(W)
    }

    /// The geometries of selected pairs `first..first + LANES`, one per lane.
    #[inline(always)]
    pub(super) fn packed(&self, first: usize) -> PackedGeometry {
        let lanes = |column: &[f64; W]| F4::from_fn(|l| column[first + l]);
        PackedGeometry {
            d: [lanes(&self.dx), lanes(&self.dy), lanes(&self.dz)],
            rsq: lanes(&self.rsq),
            r: lanes(&self.r),
            rinv: lanes(&self.rinv),
        }
    }

    /// The candidates `reset_k[..resets]` within range but not selected, bounded by `W`.
    #[inline(always)]
    pub(super) fn reset_candidates(&self) -> &[usize] {
        &self.reset_k[..self.resets.min(W)]
    }

    /// The geometry of selected pair s.
    #[inline(always)]
    pub(super) fn get(&self, s: usize) -> Geometry {
        Geometry {
            delta: Vec3::new(self.dx[s], self.dy[s], self.dz[s]),
            rsq: self.rsq[s],
            r: self.r[s],
            rinv: self.rinv[s],
        }
    }

    /// The geometries of the candidates `0..count` (at most `W`), candidate k being the
    /// pair `pair(k)` = (i, j): the separations of all, then (if `SELECT`) the selection
    /// of those within the interaction range, `r² < ff · radsum · radsum` with `ff = f²` of
    /// the range factor f ≥ 1 (for f = 1 the contact test, for f > 1
    /// the "near" test, whose bound is never below the touching one since rounding is
    /// monotonic), chosen without branches, then their square roots and divisions in
    /// passes of their own.
    ///
    /// With `across_gap = Some(a)` (f > 1 and a cohesion model whose bridges act across the
    /// gap), a near candidate k that does not touch (`r² ≥ radsum · radsum`) is selected
    /// only if `a(k)` (its bridge exists); the others of the near ones are listed in
    /// [`ChunkGeometry::reset_candidates`], whose only action is to reset their history
    /// (the pair loop's `close_without_cohesion`), and cost no square root.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn fill<const SELECT: bool>(
        &mut self,
        domain: &Domain,
        x: &[Vec3],
        radius: &[f64],
        ff: f64,
        count: usize,
        pair: impl Fn(usize) -> (usize, usize),
        across_gap: Option<impl Fn(usize) -> bool>,
    ) {
        const { assert!(W.is_power_of_two()) };
        // Equal lengths: the bounds check of x[j] covers radius[j].
        let radius = &radius[..x.len()];
        // Tested once: a box without periodic dimensions has no minimum-image test per
        // candidate (`pair_delta` gives the plain difference there).
        let periodic = domain.any_periodic();
        let mut n = 0;
        let mut m = 0;
        for k in 0..count.min(W) {
            let (i, j) = pair(k);
            let d = if periodic {
                pair_delta(domain, &x[i], &x[j])
            } else {
                x[i] - x[j]
            };
            let rsq = d.x * d.x + d.y * d.y + d.z * d.z;
            // Written at the next free place whether selected or not (no branch); only
            // a selected candidate advances n past it. n <= k < W, so `n & (W - 1)` is n
            // (the mask spares the bounds checks).
            let at = n & (W - 1);
            if SELECT {
                self.k[at] = k;
            }
            self.dx[at] = d.x;
            self.dy[at] = d.y;
            self.dz[at] = d.z;
            self.rsq[at] = rsq;
            n += if SELECT {
                let radsum = radius[i] + radius[j];
                let near = rsq < ff * radsum * radsum;
                match &across_gap {
                    None => near as usize,
                    Some(bridged) => {
                        // `&`, not `&&`: both sides are evaluated, no branch.
                        let touching = rsq < radsum * radsum;
                        let evaluated = touching | (near & bridged(k));
                        self.reset_k[m & (W - 1)] = k;
                        m += (near & !evaluated) as usize;
                        evaluated as usize
                    }
                }
            } else {
                1
            };
        }
        self.resets = m;
        self.selected = n;
        let n = n.min(W);
        for (r, &rsq) in self.r[..n].iter_mut().zip(&self.rsq[..n]) {
            *r = rsq.sqrt();
        }
        for (rinv, &r) in self.rinv[..n].iter_mut().zip(&self.r[..n]) {
            *rinv = 1.0 / r;
        }
    }
}
