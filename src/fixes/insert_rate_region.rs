//! `fix ID group insert/rate/region seed S distributiontemplate D nparticles N|INF | mass
//! M|INF particlerate R | massrate R insert_every N [general keywords] region R [ntry_mc N]`
//! (fix_insert_rate_region.html): inserts particles into region R at a rate.
//!
//! Per insertion (every `insert_every` steps, which is required and may not be `once`):
//! `n = R_p dt insert_every` particles, with `R_p` the particle rate (`particlerate`, or
//! `massrate / E[m]` with the distribution's expected mass), rounded up or down at random
//! so that the expectation is `n` (2.468 per insertion gave 3, 2, 2, 3 in LIGGGHTS 3.8),
//! and at most what is left of the total: `nparticles N`, or `floor(M / E[m])` for `mass M`
//! (`mass 0.0134` with `E[m]` = 6.702064e-4 kg: 19 particles). `INF` inserts forever.
//! Particles that do not fit are tried again at later insertions. An insertion that draws
//! 0 particles warns ("Inserting no particle - check particle insertion settings").
//!
//! The set-up lines, as LIGGGHTS prints them:
//! `INFO: Particle insertion ID: 4.000000 particles every 200 steps - particle rate
//! 2000.000000  (mass rate 1.340413e+00)` on the screen (`2000.000000, (mass` in the log)
//! and, for a finite total,
//! `      100 particles (mass 6.702064e-02) within 5000 steps`, where the step count is
//! `floor(N / n) * insert_every`, or 0 when `n >= N` (LIGGGHTS's numbers for N, n =
//! 1000, 1000 -> 0; 1001, 1000 -> 100; 1, 0.5 -> 200 with insert_every 100).

use super::insertion::{
    missing, parse_general, unknown_keyword, Amount, Inserter, Insertion, Place, Rate, Target,
    REGION_KEYWORDS,
};
use super::FixHeader;
use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::deck::numfmt::{format_e, format_f};
use crate::engine::fix::{Fix, Message};
use crate::engine::particles::Particles;
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "fix ID group insert/rate/region seed S distributiontemplate D nparticles N|INF | mass M|INF particlerate R | massrate R insert_every N [vel ...] [omega ...] [overlapcheck yes|no] [all_in yes|no] [maxattempt N] [start STEP] region R [ntry_mc N]";

/// The insert/rate/region style.
pub struct RateRegion {
    amount: Amount,
    rate: Rate,
    /// Particles per insertion (set at each run set-up from the timestep).
    pub per_insertion: f64,
    /// The total number of particles, `None` for INF (set at run set-up).
    pub total: Option<u64>,
}

/// Parses the fix.
pub fn new(sim: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    let general = parse_general(sim, &a)?;
    let mut place = Place::default();
    let mut i = general.end;
    while i < a.len() {
        match place.parse(sim, &a, i)? {
            Some(used) => i += used,
            None => {
                return Err(unknown_keyword(
                    &a.words[i],
                    "insert/rate/region",
                    REGION_KEYWORDS,
                ))
            }
        }
    }
    let (every, every_word) = general
        .insert_every
        .ok_or_else(|| missing(&a, "insert/rate/region needs 'insert_every N'"))?;
    if every == 0 {
        return Err(every_word
            .error("insert/rate/region inserts at a rate: insert_every must be a number of steps, not once or 0")
            .hint("to insert once, use insert/pack"));
    }
    let (amount, amount_word) = general.amount.ok_or_else(|| {
        missing(
            &a,
            "insert/rate/region needs 'nparticles N' or 'mass M' (or INF)",
        )
    })?;
    let positive = match amount {
        Amount::Count(n) => n > 0,
        Amount::Mass(m) => m > 0.0,
        Amount::Unlimited => true,
    };
    if !positive {
        return Err(amount_word.error(format!("{} must be > 0 (or INF)", amount_word.text)));
    }
    let (rate, rate_word) = general.rate.ok_or_else(|| {
        missing(
            &a,
            "insert/rate/region needs 'particlerate R' or 'massrate R'",
        )
    })?;
    let (Rate::Particles(r) | Rate::Mass(r)) = rate;
    if r <= 0.0 {
        return Err(rate_word.error(format!("{} must be > 0, found {r}", rate_word.text)));
    }
    let ins = Inserter::new(sim, h, &a, general.common, every, place)?;
    Ok(Box::new(Insertion::new(
        ins,
        RateRegion {
            amount,
            rate,
            per_insertion: 0.0,
            total: None,
        },
    )))
}

impl Target for RateRegion {
    const STYLE: &'static str = "insert/rate/region";

    fn init(&mut self, ins: &Inserter, dt: f64) -> Result<Vec<Message>, String> {
        let mass = ins.distribution.mass_expectancy();
        let particle_rate = match self.rate {
            Rate::Particles(r) => r,
            Rate::Mass(r) => r / mass,
        };
        self.per_insertion = particle_rate * dt * ins.insert_every as f64;
        self.total = match self.amount {
            Amount::Count(n) => Some(n),
            Amount::Mass(m) => Some((m / mass).floor() as u64),
            Amount::Unlimited => None,
        };
        let line = |separator: &str| {
            format!(
                "INFO: Particle insertion {}: {} particles every {} steps - particle rate {}{separator} (mass rate {})",
                ins.id,
                format_f(self.per_insertion, 6),
                ins.insert_every,
                format_f(particle_rate, 6),
                format_e(particle_rate * mass, 6)
            )
        };
        let mut lines = vec![Message {
            screen: Some(line(" ")),
            log: Some(line(",")),
        }];
        if let Some(n) = self.total {
            let steps = if self.per_insertion >= n as f64 {
                0
            } else {
                (n as f64 / self.per_insertion).floor() as u64 * ins.insert_every
            };
            lines.push(Message::both(format!(
                "      {n} particles (mass {}) within {steps} steps",
                format_e(n as f64 * mass, 6)
            )));
        }
        Ok(lines)
    }

    fn wanted(&mut self, ins: &mut Inserter, _p: &Particles) -> u64 {
        let n = ins.random.round(self.per_insertion);
        self.total
            .map_or(n, |t| n.min(t.saturating_sub(ins.inserted)))
    }

    fn nothing(&self, ins: &Inserter, step: i64) -> Option<Diagnostic> {
        Some(
            Diagnostic::warning(format!(
                "fix {}: inserting no particle at step {} ({} particles per insertion drawn as 0)",
                ins.id,
                step,
                format_f(self.per_insertion, 6)
            ))
            .hint("check the particle insertion settings (rate, insert_every, timestep)"),
        )
    }

    fn more(&self, ins: &Inserter) -> bool {
        self.total.is_none_or(|t| ins.inserted < t)
    }
}
