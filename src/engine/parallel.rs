//! When a loop over the particles runs on several threads: in blocks of [`block_len`]
//! particles (at most [`BLOCK`]), from `2 BLOCK` particles on, and only in runs whose pair loop runs on the rayon
//! threads ([`crate::contact::ForceField::pairs_in_parallel`]). The per-particle loops are
//! short (tens of microseconds at 10k particles); they pay only while the pool's threads
//! are awake, which the pair loop keeps them every step. Waking sleeping threads for them
//! alone cost more than it saved: heat_liquid 10k (liquid bridges keep its pair loop
//! serial) ran 14 % slower on two threads. The loops that use it update each particle
//! independently of the others or reduce with an order-free operation (or of flags), so
//! their results do not depend on the thread count.

use super::fix::StepContext;
use crate::contact::{ForceField, PairList};
use rayon::prelude::*;
use std::ops::Range;

/// Particles per block, at most.
pub const BLOCK: usize = 4096;

/// The length of the blocks a loop over `n` particles is cut into on the rayon threads:
/// at most [`BLOCK`], as many blocks as a multiple of the threads, all of one length (a
/// multiple of 8, a cache line of doubles, the last block shorter). 10 192 particles on two
/// threads are four blocks of 2552, not 4096, 4096 and 2000, of which one thread would
/// take two and the other wait.
pub fn block_len(n: usize) -> usize {
    let threads = rayon::current_num_threads().max(1);
    let rounds = n.div_ceil(threads * BLOCK).max(1);
    n.div_ceil(threads * rounds)
        .next_multiple_of(8)
        .clamp(8, BLOCK)
}

/// The particle ranges of the blocks of [`block_len`] of a loop over `n` particles, in
/// order, for the rayon threads.
pub fn blocks(n: usize) -> impl IndexedParallelIterator<Item = Range<usize>> {
    let len = block_len(n);
    (0..n.div_ceil(len))
        .into_par_iter()
        .map(move |b| b * len..((b + 1) * len).min(n))
}

/// Whether a loop over `n` particles runs on several threads, with the pair model `field`
/// and its list `pairs`.
pub fn worth_threads(n: usize, field: Option<&dyn ForceField>, pairs: Option<&PairList>) -> bool {
    n >= 2 * BLOCK
        && field
            .zip(pairs)
            .is_some_and(|(f, l)| f.pairs_in_parallel(l))
}

impl StepContext<'_> {
    /// [`worth_threads`] for the particles of this step.
    pub fn particle_threads(&self) -> bool {
        worth_threads(self.particles.len(), self.pair, self.pairs)
    }
}

#[cfg(test)]
mod tests {
    use super::{block_len, BLOCK};
    use rayon::prelude::*;

    /// On t threads the blocks are at most `BLOCK` long and, dealt round by round, give
    /// no thread more than `n / t` particles and the rounding of its blocks to 8 (blocks
    /// of 4096 whatever the count gave one of two threads 6096 of 10 192 particles);
    /// 10 192 particles on two threads are blocks of 2552. [`blocks`] covers the
    /// particles in order.
    #[test]
    fn blocks_share_the_particles_evenly() {
        for threads in [1, 2, 3, 4] {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build();
            let pool = pool.expect("a pool");
            for n in [1, 7, 2 * BLOCK, 10_192, 100_920, 1_000_188] {
                let len = pool.install(|| block_len(n));
                assert!(len <= BLOCK && len % 8 == 0, "{n} on {threads}: {len}");
                let blocks = n.div_ceil(len);
                let mut share = vec![0; threads];
                for b in 0..blocks {
                    share[b % threads] += len.min(n - b * len);
                }
                let most = share.iter().max().expect("threads");
                let bound = n.div_ceil(threads) + 8 * blocks.div_ceil(threads);
                assert!(*most <= bound, "{n} on {threads}: {share:?}");
                let ranges: Vec<_> = pool.install(|| super::blocks(n).collect());
                let ends: Vec<usize> = ranges.iter().map(|r| r.end).collect();
                let starts: Vec<usize> = ranges.iter().map(|r| r.start).collect();
                assert_eq!((starts[0], *ends.last().expect("a block")), (0, n));
                assert_eq!(starts[1..], ends[..ends.len() - 1]);
            }
        }
        let two = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .expect("a pool");
        assert_eq!(two.install(|| block_len(10_192)), 2552);
    }
}
