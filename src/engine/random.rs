//! Seeded, deterministic pseudo-random numbers for particle insertion.
//!
//! The generator is the "minimal standard" multiplicative linear congruential generator of
//! S. K. Park and K. W. Miller, "Random number generators: good ones are hard to find",
//! Communications of the ACM 31 (1988) 1192-1201:
//!
//! `x_{k+1} = 16807 x_k mod (2^31 - 1)`, `u_k = x_k / (2^31 - 1)` in (0, 1).
//!
//! Its published check: starting from `x_0 = 1`, `x_10000 = 1043618065`. LIGGGHTS asks for
//! seeds that are primes above 10000 (fix_insert_pack.html "seed"); [`is_valid_seed`] tests
//! that. The insertion fixes' streams are not LIGGGHTS's (their results are compared
//! statistically); `create_atoms random` and `displace_atoms random` draw LIGGGHTS's numbers
//! ([`ParkMiller::uniform_scaled`]).
//!
//! The whole state is the current `x` ([`ParkMiller::state`]), so a restart needs only that
//! one integer.

/// The modulus `2^31 - 1` (a Mersenne prime).
pub const MODULUS: i64 = 2_147_483_647;

/// The multiplier `7^5`.
pub const MULTIPLIER: i64 = 16_807;

/// The smallest seed LIGGGHTS accepts is the first prime above this.
pub const SEED_MINIMUM: i64 = 10_000;

/// A Park–Miller minimal standard generator.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParkMiller {
    /// The current `x_k`, in `1 ..= MODULUS - 1` (the restart state).
    pub state: i64,
}

impl ParkMiller {
    /// The generator in a state saved from [`Self::state`] (a restart snapshot); an error
    /// for a value no generator can be in.
    pub fn from_state(state: i64) -> Result<Self, String> {
        if (1..MODULUS).contains(&state) {
            Ok(ParkMiller { state })
        } else {
            Err(format!("{state} is not a Park-Miller generator state"))
        }
    }

    /// A generator started at `seed`, which must lie in `1 ..= MODULUS - 1` (values outside
    /// are folded into that range, so any seed gives a working generator).
    pub fn new(seed: i64) -> Self {
        let state = if (1..MODULUS).contains(&seed) {
            seed
        } else {
            seed.rem_euclid(MODULUS - 1) + 1
        };
        ParkMiller { state }
    }

    /// Advances and returns the new `x_k` (`1 ..= MODULUS - 1`). The product fits in 64 bits
    /// (`16807 * (2^31 - 2) < 2^46`), so no Schrage decomposition is needed.
    pub fn next_raw(&mut self) -> i64 {
        self.state = self.state * MULTIPLIER % MODULUS;
        self.state
    }

    /// A uniform number in the open interval (0, 1): `x_k / (2^31 - 1)`.
    pub fn uniform(&mut self) -> f64 {
        self.next_raw() as f64 / MODULUS as f64
    }

    /// A generator reseeded from a particle's position, so that the numbers a particle gets
    /// do not depend on the particle order (LIGGGHTS `RanPark::reset(seed, x)`, used by
    /// `displace_atoms random`): Jenkins's one-at-a-time hash of the seed's 4 bytes and the
    /// position's 24 bytes (native little-endian, each byte sign-extended as a C `char`),
    /// masked to 27 bits (LIGGGHTS keeps `hash & 0x7ffffff`), 0 replaced by 1, then five
    /// numbers drawn and discarded.
    pub fn at_position(seed: i32, x: &[f64; 3]) -> Self {
        let mut hash: u32 = 0;
        let bytes = seed
            .to_le_bytes()
            .into_iter()
            .chain(x.iter().flat_map(|c| c.to_le_bytes()));
        for b in bytes {
            hash = hash.wrapping_add(b as i8 as i32 as u32);
            hash = hash.wrapping_add(hash << 10);
            hash ^= hash >> 6;
        }
        hash = hash.wrapping_add(hash << 3);
        hash ^= hash >> 11;
        hash = hash.wrapping_add(hash << 15);
        let state = i64::from(hash & 0x7ff_ffff).max(1);
        let mut g = ParkMiller { state };
        for _ in 0..5 {
            g.next_raw();
        }
        g
    }

    /// A uniform number in (0, 1) as LIGGGHTS's `RanPark::uniform` rounds it: `x_k` times
    /// the precomputed `1 / (2^31 - 1)` (not the quotient [`Self::uniform`] gives).
    pub fn uniform_scaled(&mut self) -> f64 {
        const SCALE: f64 = 1.0 / MODULUS as f64;
        SCALE * self.next_raw() as f64
    }

    /// A standard normal number (mean 0, variance 1) by Marsaglia's polar method: draw
    /// `v1, v2` uniform in (-1, 1) until `0 < s = v1² + v2² < 1`, return
    /// `v1 · sqrt(-2 ln s / s)`. The second normal of the pair is discarded, so the state
    /// stays one integer.
    pub fn gaussian(&mut self) -> f64 {
        loop {
            let v1 = 2.0 * self.uniform() - 1.0;
            let v2 = 2.0 * self.uniform() - 1.0;
            let s = v1 * v1 + v2 * v2;
            if s > 0.0 && s < 1.0 {
                return v1 * (-2.0 * s.ln() / s).sqrt();
            }
        }
    }

    /// `x` rounded down or up at random so that the expectation is `x` (`x >= 0`):
    /// `floor(x) + 1` with probability `x - floor(x)`, else `floor(x)`. LIGGGHTS rounds a
    /// fractional number of particles to insert this way (fix_insert_pack.html, "vary by 1").
    pub fn round(&mut self, x: f64) -> u64 {
        let whole = x.floor();
        let extra = u64::from(self.uniform() < x - whole);
        whole as u64 + extra
    }
}

/// Whether `seed` is what LIGGGHTS accepts: a prime above 10000 (and, for this generator,
/// below the modulus).
pub fn is_valid_seed(seed: i64) -> bool {
    if seed <= SEED_MINIMUM || seed >= MODULUS {
        return false;
    }
    let mut d = 2;
    while d * d <= seed {
        if seed % d == 0 {
            return false;
        }
        d += 1;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_published_check_value_after_10000_draws_from_seed_1() {
        let mut r = ParkMiller::new(1);
        for _ in 0..10_000 {
            r.next_raw();
        }
        assert_eq!(r.state, 1_043_618_065);
    }

    #[test]
    fn seeds_must_be_primes_above_10000() {
        assert!(is_valid_seed(10_007));
        assert!(is_valid_seed(15_485_863));
        assert!(is_valid_seed(32_452_843));
        assert!(!is_valid_seed(10_000));
        assert!(!is_valid_seed(9_973)); // prime, too small
        assert!(!is_valid_seed(15_485_864));
        assert!(!is_valid_seed(-5));
        assert!(!is_valid_seed(MODULUS));
    }

    /// Sample mean and variance of `n` draws.
    fn moments(n: usize, mut draw: impl FnMut() -> f64) -> (f64, f64) {
        let xs: Vec<f64> = (0..n).map(|_| draw()).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        (mean, var)
    }

    /// Tolerances are 4 standard errors of the estimators: for the mean `sigma/sqrt(n)`, for
    /// the variance `sigma^2 sqrt((kappa - 1)/n)` with the distribution's kurtosis `kappa`
    /// (1.8 uniform, 3 normal).
    #[test]
    fn uniform_and_gaussian_have_the_right_mean_and_variance() {
        let n = 200_000;
        let mut r = ParkMiller::new(15_485_863);
        let (mean, var) = moments(n, || r.uniform());
        let sd_mean = (1.0f64 / 12.0).sqrt() / (n as f64).sqrt();
        let sd_var = (1.0 / 12.0) * (0.8f64 / n as f64).sqrt();
        assert!((mean - 0.5).abs() < 4.0 * sd_mean, "uniform mean {mean}");
        assert!(
            (var - 1.0 / 12.0).abs() < 4.0 * sd_var,
            "uniform variance {var}"
        );

        let (mean, var) = moments(n, || r.gaussian());
        let sd_mean = 1.0 / (n as f64).sqrt();
        let sd_var = (2.0f64 / n as f64).sqrt();
        assert!(mean.abs() < 4.0 * sd_mean, "gaussian mean {mean}");
        assert!((var - 1.0).abs() < 4.0 * sd_var, "gaussian variance {var}");
    }

    /// Random rounding keeps the expectation: the mean of 100000 roundings of 2.468 is
    /// within 4 standard errors (`sqrt(0.468 * 0.532 / n)`) of 2.468.
    #[test]
    fn random_rounding_is_unbiased() {
        let n = 100_000;
        let mut r = ParkMiller::new(32_452_867);
        let total: u64 = (0..n).map(|_| r.round(2.468)).sum();
        let mean = total as f64 / n as f64;
        let sd = (0.468f64 * 0.532 / n as f64).sqrt();
        assert!((mean - 2.468).abs() < 4.0 * sd, "mean {mean}");
        assert_eq!(r.round(3.0), 3);
    }
}
