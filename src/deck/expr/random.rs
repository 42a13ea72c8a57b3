//! `random()` and `normal()`: their Park–Miller generator and its seeds.

/// The modulus of the Park–Miller minimal standard generator, 2^31 - 1.
const PARK_MILLER_MODULUS: u64 = 2_147_483_647;

/// The multiplier of the Park–Miller minimal standard generator, 7^5.
const PARK_MILLER_MULTIPLIER: u64 = 16_807;

/// The distribution of a random-number function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Distribution {
    /// `random(lo,hi,seed)` = lo + (hi-lo)·u, u uniform in (0, 1).
    Uniform,
    /// `normal(mu,sigma,seed)` = mu + sigma·g, g a standard Gaussian variate; sigma >= 0.
    Normal,
}

impl Distribution {
    /// The function's name in a formula.
    pub fn name(self) -> &'static str {
        match self {
            Distribution::Uniform => "random",
            Distribution::Normal => "normal",
        }
    }
}

/// The state of the random-number generator of one `random()`/`normal()` call site: a
/// Park–Miller minimal standard generator (x ← 16807·x mod (2^31 - 1)), seeded from the
/// seed argument the first time the call is evaluated, plus the spare Gaussian variate of
/// the polar Box–Muller method.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RandomState {
    /// Generator state in 1..2^31-1; 0 until seeded.
    state: u64,
    /// Second variate of the last polar Box–Muller pair, not yet returned.
    spare: Option<f64>,
}

impl RandomState {
    /// Seeds the generator on first use.
    pub(super) fn seed_once(&mut self, seed: u64) {
        if self.state == 0 {
            self.state = seed % PARK_MILLER_MODULUS;
            if self.state == 0 {
                self.state = 1;
            }
        }
    }

    /// A uniform variate in (0, 1).
    pub(super) fn uniform(&mut self) -> f64 {
        self.state = self.state * PARK_MILLER_MULTIPLIER % PARK_MILLER_MODULUS;
        self.state as f64 / PARK_MILLER_MODULUS as f64
    }

    /// A standard Gaussian variate (Marsaglia's polar method).
    pub(super) fn gaussian(&mut self) -> f64 {
        if let Some(spare) = self.spare.take() {
            return spare;
        }
        loop {
            let v1 = 2.0 * self.uniform() - 1.0;
            let v2 = 2.0 * self.uniform() - 1.0;
            let rsq = v1 * v1 + v2 * v2;
            if rsq < 1.0 && rsq != 0.0 {
                let factor = (-2.0 * rsq.ln() / rsq).sqrt();
                self.spare = Some(v1 * factor);
                return v2 * factor;
            }
        }
    }
}

/// Checks a random seed as LIGGGHTS 3.8 does: a positive integer (after truncation) that is
/// a prime greater than 10000.
pub(super) fn check_seed(seed: f64) -> Result<u64, String> {
    let whole = seed.trunc();
    if !(whole >= 1.0 && whole <= f64::from(i32::MAX)) {
        return Err(format!(
            "random seed must be a positive integer, got {seed}"
        ));
    }
    let whole = whole as u64;
    if whole <= 10000 || !is_prime(whole) {
        return Err(format!(
            "random seed must be a prime number greater than 10000 (as LIGGGHTS requires), \
             got {whole}; e.g. 15485863 or 32452843"
        ));
    }
    Ok(whole)
}

/// Trial-division primality test (n < 2^31, so at most ~46000 divisions).
pub(super) fn is_prime(n: u64) -> bool {
    if n < 2 {
        return false;
    }
    let mut d = 2;
    while d * d <= n {
        if n.is_multiple_of(d) {
            return false;
        }
        d += 1;
    }
    true
}
