//! `fix ID group insert/pack seed S distributiontemplate D [general keywords] insert_every
//! once|N region R particles_in_region N | volumefraction_region F | mass_in_region M
//! [ntry_mc N]` (fix_insert_pack.html): at each insertion step, fills region R up to a
//! target with particles of distribution D.
//!
//! The region's content counts every particle whose centre is inside, whatever its group
//! (LIGGGHTS 3.8: 2 particles already in the region and `particles_in_region 10` insert 8).
//! Particles to insert at an insertion step:
//!
//! * `particles_in_region N`: `N - n_in`;
//! * `volumefraction_region F` (0 < F < 1): `(F V_region - V_in) / E[V]`, with the region's
//!   volume from `ntry_mc` Monte Carlo points (default 100000, must be > 1000) and the
//!   distribution's expected particle volume `E[V]`;
//! * `mass_in_region M`: `(M - m_in) / E[m]`;
//!
//! a fractional number rounded up or down at random so that its expectation is right (so
//! the reached fraction is within one particle of the target), nothing when the target is
//! reached (silently). `insert_every` is required; `nparticles`, `mass`, `particlerate`
//! and `massrate` belong to insert/rate/region.

use super::insertion::{
    missing, parse_general, unknown_keyword, Inserter, Insertion, Place, Target, REGION_KEYWORDS,
};
use super::FixHeader;
use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::engine::fix::{Fix, Message};
use crate::engine::particles::Particles;
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "fix ID group insert/pack seed S distributiontemplate D [vel ...] [omega ...] [overlapcheck yes|no] [all_in yes|no] [maxattempt N] [start STEP] insert_every once|N region R particles_in_region N | volumefraction_region F | mass_in_region M [ntry_mc N]";

/// The keywords after the general ones.
const GOALS: &[&str] = &[
    "volumefraction_region",
    "particles_in_region",
    "mass_in_region",
];

/// What the region is filled to.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Goal {
    /// `particles_in_region N`.
    Count(u64),
    /// `volumefraction_region F`.
    VolumeFraction(f64),
    /// `mass_in_region M` (mass).
    Mass(f64),
}

/// The insert/pack style.
pub struct Pack {
    goal: Goal,
}

/// Parses the fix.
pub fn new(sim: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    let general = parse_general(sim, &a)?;
    let rate_keyword = general
        .amount
        .map(|(_, w)| w)
        .or(general.rate.map(|(_, w)| w));
    if let Some(w) = rate_keyword {
        return Err(w
            .error(format!("insert/pack does not take '{}'", w.text))
            .hint("insert/pack fills a region to a target (particles_in_region, volumefraction_region, mass_in_region); for a rate use insert/rate/region"));
    }
    let keywords: Vec<&str> = REGION_KEYWORDS.iter().chain(GOALS).copied().collect();
    let mut place = Place::default();
    let mut goal = None;
    let mut i = general.end;
    while i < a.len() {
        if let Some(used) = place.parse(sim, &a, i)? {
            i += used;
            continue;
        }
        let key = &a.words[i];
        let this = match key.as_str() {
            "volumefraction_region" => {
                let f = a.f64(i + 1, "volume fraction")?;
                if !(f > 0.0 && f < 1.0) {
                    return Err(a.words[i + 1].error(format!(
                        "volumefraction_region must be between 0 and 1, found {f}"
                    )));
                }
                Goal::VolumeFraction(f)
            }
            "particles_in_region" => {
                let n = a.count(i + 1, "number of particles")?;
                if n == 0 {
                    return Err(a.words[i + 1].error("particles_in_region must be > 0"));
                }
                Goal::Count(n)
            }
            "mass_in_region" => {
                let m = a.f64(i + 1, "mass")?;
                if m <= 0.0 {
                    return Err(
                        a.words[i + 1].error(format!("mass_in_region must be > 0, found {m}"))
                    );
                }
                Goal::Mass(m)
            }
            _ => return Err(unknown_keyword(key, "insert/pack", &keywords)),
        };
        if goal.is_some() {
            return Err(key.error(
                "give exactly one of volumefraction_region, particles_in_region and mass_in_region",
            ));
        }
        goal = Some(this);
        i += 2;
    }
    let (every, _) = general
        .insert_every
        .ok_or_else(|| missing(&a, "insert/pack needs 'insert_every once|N'"))?;
    let goal = goal.ok_or_else(|| {
        missing(
            &a,
            "insert/pack needs one of volumefraction_region, particles_in_region and mass_in_region",
        )
    })?;
    let ins = Inserter::new(sim, h, &a, general.common, every, place)?;
    Ok(Box::new(Insertion::new(ins, Pack { goal })))
}

impl Target for Pack {
    const STYLE: &'static str = "insert/pack";

    /// `INFO: Particle insertion ID: inserting every N steps` (0 for once).
    fn init(&mut self, ins: &Inserter, _dt: f64) -> Result<Vec<Message>, String> {
        Ok(vec![Message::both(format!(
            "INFO: Particle insertion {}: inserting every {} steps",
            ins.id, ins.insert_every
        ))])
    }

    fn wanted(&mut self, ins: &mut Inserter, p: &Particles) -> u64 {
        let (count, volume, mass) = ins.in_region(p);
        let missing = match self.goal {
            Goal::Count(n) => return n.saturating_sub(count),
            Goal::VolumeFraction(f) => {
                let region = ins.region_volume.unwrap_or(0.0);
                (f * region - volume) / ins.distribution.volume_expectancy()
            }
            Goal::Mass(m) => (m - mass) / ins.distribution.mass_expectancy(),
        };
        if missing > 0.0 {
            ins.random.round(missing)
        } else {
            0
        }
    }

    fn nothing(&self, _ins: &Inserter, _step: i64) -> Option<Diagnostic> {
        None
    }

    fn more(&self, _ins: &Inserter) -> bool {
        true
    }
}
