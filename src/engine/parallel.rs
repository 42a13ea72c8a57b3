//! When a loop over the particles runs on several threads: in blocks of [`BLOCK`]
//! particles, and only for at least two blocks with more than one rayon thread (below that,
//! waking a second thread costs more than it saves). The loops that use it update each
//! particle independently of the others or reduce with an order-free operation (or of
//! flags), so their results do not depend on the thread count.

/// Particles per block.
pub const BLOCK: usize = 4096;

/// Whether a loop over `n` particles is worth running on several threads.
pub fn worth_threads(n: usize) -> bool {
    n >= 2 * BLOCK && rayon::current_num_threads() > 1
}
