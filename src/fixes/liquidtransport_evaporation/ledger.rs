//! The liquid ledger of `fix liquidtransport/evaporation` (decision 16): every liquid mass
//! that enters or leaves the particles is booked, so that
//!
//! ```text
//! supplied = on particles + evaporated + deleted
//! ```
//!
//! closes to round-off at every step. *Supplied* is the liquid the particles had at the
//! fix's first run plus what came later (inserted particles, `liquidSource`, contents changed
//! with `set` between runs, negative contents clamped to zero); *deleted* is the liquid of
//! particles removed (dried droplets, lost particles, `delete_atoms`).
//!
//! To see additions and removals the ledger keeps the liquid mass of every particle as it
//! was at the end of the last step ([`Ledger::held`]), aligned with the particles through
//! [`Ledger::reorder`] and [`Ledger::grow`]; a particle whose entry is NaN is new. Each step
//! the fix first books what changed outside it ([`Ledger::book`]), then books its own
//! sources and evaporation explicitly and records the result ([`Ledger::settle`]): the
//! exchange between particles (bridges, spray) is booked nowhere, so any liquid it failed
//! to conserve shows in [`Ledger::imbalance`].

/// The booked masses (mass units) and the per-particle liquid at the last booking.
#[derive(Clone, Debug, Default)]
pub struct Ledger {
    /// Liquid supplied to the particles since the fix's first run.
    pub supplied: f64,
    /// Liquid evaporated since the fix's first run.
    pub evaporated: f64,
    /// Liquid removed with deleted particles.
    pub deleted: f64,
    /// Latent heat of the evaporated liquid, Σ L dm (energy).
    pub latent_heat: f64,
    /// Liquid mass of each particle at the last booking; NaN for particles added since.
    pub held: Vec<f64>,
}

impl Ledger {
    /// Books the current liquid `now` of every particle: the change against the last
    /// booking of a particle that is new (NaN) or whose liquid changed outside the fix's
    /// step (a `set` between runs) is supplied liquid. `now` becomes the new booking.
    pub fn book(&mut self, now: Vec<f64>) {
        for (k, &m) in now.iter().enumerate() {
            let before = self.held.get(k).copied().unwrap_or(f64::NAN);
            self.supplied += if before.is_nan() { m } else { m - before };
        }
        self.held = now;
    }

    /// Records the liquid of every particle after the fix's step, without booking it.
    pub fn settle(&mut self, now: Vec<f64>) {
        self.held = now;
    }

    /// Particles were reordered or deleted: new index k holds old index `order[k]`; the
    /// liquid of the particles left out is booked as deleted.
    pub fn reorder(&mut self, order: &[usize]) {
        let mut kept = vec![false; self.held.len()];
        for &i in order {
            kept[i] = true;
        }
        for (m, kept) in self.held.iter().zip(kept) {
            if !kept && !m.is_nan() {
                self.deleted += m;
            }
        }
        self.held = order.iter().map(|&i| self.held[i]).collect();
    }

    /// Particles were added at the end (now `n` in all): they are new until booked.
    pub fn grow(&mut self, n: usize) {
        self.held.resize(n, f64::NAN);
    }

    /// Σ of the booked liquid on the particles.
    pub fn on_particles(&self) -> f64 {
        self.held
            .iter()
            .filter(|m| !m.is_nan())
            .fold(0.0, |a, b| a + b)
    }

    /// on particles + evaporated + deleted - supplied: zero up to round-off.
    pub fn imbalance(&self) -> f64 {
        self.on_particles() + self.evaporated + self.deleted - self.supplied
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Insertion, deletion and an outside change each keep the books closed (exact here:
    /// the numbers are binary fractions).
    #[test]
    fn additions_and_removals_are_booked() {
        let mut l = Ledger::default();
        l.book(vec![1.0, 2.0]);
        assert_eq!(l.supplied, 3.0);
        l.evaporated += 0.5;
        l.settle(vec![0.5, 2.0]);
        assert_eq!(l.imbalance(), 0.0);
        l.grow(3);
        l.book(vec![0.5, 2.0, 4.0]);
        assert_eq!(l.supplied, 7.0);
        l.reorder(&[2, 0]);
        assert_eq!(l.deleted, 2.0);
        assert_eq!(l.held, vec![4.0, 0.5]);
        l.book(vec![4.25, 0.5]);
        assert_eq!(l.supplied, 7.25);
        assert_eq!(l.imbalance(), 0.0);
    }
}
