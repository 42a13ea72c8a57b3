//! When a loop over the particles runs on several threads: in blocks of [`BLOCK`]
//! particles, for at least two blocks, and only in runs whose pair loop runs on the rayon
//! threads ([`crate::contact::ForceField::pairs_in_parallel`]). The per-particle loops are
//! short (tens of microseconds at 10k particles); they pay only while the pool's threads
//! are awake, which the pair loop keeps them every step. Waking sleeping threads for them
//! alone cost more than it saved: heat_liquid 10k (liquid bridges keep its pair loop
//! serial) ran 14 % slower on two threads. The loops that use it update each particle
//! independently of the others or reduce with an order-free operation (or of flags), so
//! their results do not depend on the thread count.

use super::fix::StepContext;
use crate::contact::{ForceField, PairList};

/// Particles per block.
pub const BLOCK: usize = 4096;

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
