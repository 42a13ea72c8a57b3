//! What the insertion fixes (`insert/pack`, `insert/rate/region`) share: the seed, the
//! general keywords, the region keywords, and the insertion of one batch of particles
//! (fix_insert_pack.html, fix_insert_rate_region.html).
//!
//! Behaviour of LIGGGHTS 3.8, checked with the Debian binary on small decks (tests/insertion.rs
//! holds the decks and the numbers):
//! * Words after the style: `seed S` first, then general keywords (`distributiontemplate`,
//!   `insert_every`, `vel`, ...), then the style's own keywords (`region`, `ntry_mc`,
//!   `particles_in_region`, ...). A general keyword after a style keyword is refused.
//! * Seeds are primes above 10000.
//! * Insertion happens in the pre_exchange stage of a step (after the first half of the
//!   integration, before the neighbour check): the first at `start` (which must be after the
//!   current step) or else at the step after the fix is defined, then every `insert_every`
//!   steps; `insert_every once` (or 0) inserts at that first step only. An inserted particle
//!   is not moved in its insertion step and gets the second half kick only: a particle
//!   inserted at rest under gravity has `|v| = g dt / 2` after that step.
//! * Inserted particles get the next free IDs and join group `all`, the insertion fix's
//!   group, the distribution's group and the template's group (checked with `count()`).
//! * `vel uniform MEAN... AMP...` draws each component from `[mean - amp, mean + amp]`,
//!   `vel gaussian MEAN... SIGMA...` from a normal distribution; `omega constant` sets the
//!   angular velocity.
//! * With `overlapcheck yes` a new particle may not overlap an existing one (any group) nor
//!   one of its own batch; a batch of n particles gets `n * maxattempt` random positions in
//!   all (default maxattempt 50). With `all_in yes` the whole sphere must be inside the
//!   region, else only its centre.
//! * Messages (`verbose yes`, the default): after a batch
//!   `INFO: Particle insertion ID: inserted N particle templates (mass M) at step S` and
//!   ` - a total of N particle templates (mass M) inserted so far.`; a warning when fewer
//!   than requested fit ("Less insertions than requested", printed whatever `verbose`
//!   says). At the first run: `INFO: Resetting random generator for region R` (screen
//!   only) and the style's line. With `overlapcheck yes` and `verbose yes`, a batch of
//!   n >= 10 also prints `insertion: proc 0 at P %` on the screen only before its particle
//!   k whenever k is a multiple of `n / 10` (integer division; P = 10 k / (n / 10), so a
//!   batch of 15 counts to 140 %).
//!
//! The random streams are wetdem's own ([`ParkMiller`] seeded with the fix's seed); results
//! agree with LIGGGHTS statistically, not particle by particle.

use super::particledistribution_discrete::{Distribution, Split};
use super::FixHeader;
use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::deck::numfmt::format_e;
use crate::deck::suggest::did_you_mean;
use crate::deck::words::Word;
use crate::engine::domain::{Boundary, Domain};
use crate::engine::fix::{Fix, FixState, Message, Stages, StepContext};
use crate::engine::particles::{NewParticle, Particles, Vec3};
use crate::engine::random::{is_valid_seed, ParkMiller};
use crate::engine::Simulation;
use crate::regions::Region;
use std::collections::HashMap;

/// The general keywords (before the style's own).
const GENERAL: &[&str] = &[
    "distributiontemplate",
    "verbose",
    "maxattempt",
    "insert_every",
    "start",
    "overlapcheck",
    "all_in",
    "random_distribute",
    "compress_tags",
    "vel",
    "omega",
    "orientation",
    "set_property",
    "nparticles",
    "mass",
    "particlerate",
    "massrate",
];

/// The region keywords every style has.
pub const REGION_KEYWORDS: &[&str] = &["region", "ntry_mc", "check_dist_from_subdomain_border"];

/// Random positions drawn to find one inside the region (the draws are from the region's
/// bounding box; a region filling less than 1/1000 of its box is not found). Counts as one
/// insertion attempt.
const INSIDE_DRAWS: usize = 1000;

/// Argument `i` as a seed: a prime above 10000 (LIGGGHTS: "It is required that the random
/// seed value is > 10000 and a prime number"), below 2^31 - 1.
pub fn parse_seed(a: &Args, i: usize) -> DeckResult<i64> {
    let seed = a.i64(i, "seed")?;
    if is_valid_seed(seed) {
        Ok(seed)
    } else {
        Err(a.words[i].error(format!(
            "seed must be a prime number greater than 10000 (as LIGGGHTS requires), got {seed}; e.g. 15485863 or 32452843"
        )))
    }
}

/// Initial velocity of inserted particles (velocity units).
#[derive(Clone, Debug, PartialEq)]
pub enum Velocity {
    /// `vel constant vx vy vz`.
    Constant(Vec3),
    /// `vel uniform vx vy vz ax ay az`: each component uniform in `[v - a, v + a]`.
    Uniform(Vec3, Vec3),
    /// `vel gaussian vx vy vz sx sy sz`: each component normal with mean v, deviation s.
    Gaussian(Vec3, Vec3),
}

impl Velocity {
    /// One velocity.
    fn sample(&self, r: &mut ParkMiller) -> Vec3 {
        match self {
            Velocity::Constant(v) => *v,
            Velocity::Uniform(v, a) => v + a.map(|a| a * (2.0 * r.uniform() - 1.0)),
            Velocity::Gaussian(v, s) => v + s.map(|s| s * r.gaussian()),
        }
    }
}

/// `nparticles N|INF` or `mass M|INF` (insert/rate/region).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Amount {
    /// A number of particles.
    Count(u64),
    /// A mass (converted to `floor(M / expected mass)` particles).
    Mass(f64),
    /// `INF`: no end.
    Unlimited,
}

/// `particlerate R` or `massrate R` (insert/rate/region), per time unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Rate {
    /// Particles per time.
    Particles(f64),
    /// Mass per time.
    Mass(f64),
}

/// The general keywords as given, for the style to check.
pub struct General<'a> {
    /// The settings every style uses.
    pub common: Common,
    /// `insert_every` (0 = once) and its word.
    pub insert_every: Option<(u64, &'a Word)>,
    /// `nparticles` / `mass` and the keyword.
    pub amount: Option<(Amount, &'a Word)>,
    /// `particlerate` / `massrate` and the keyword.
    pub rate: Option<(Rate, &'a Word)>,
    /// Index of the first word after the general keywords.
    pub end: usize,
}

/// Settings from the general keywords that the inserter keeps.
pub struct Common {
    seed: i64,
    seed_word: Word,
    distribution: Option<Distribution>,
    verbose: bool,
    maxattempt: u64,
    start: Option<i64>,
    overlapcheck: bool,
    all_in: bool,
    split: Split,
    velocity: Velocity,
    omega: Vec3,
}

/// Three numbers from argument `i` on.
fn vec3(a: &Args, i: usize, what: &str) -> DeckResult<Vec3> {
    Ok(Vec3::new(
        a.f64(i, what)?,
        a.f64(i + 1, what)?,
        a.f64(i + 2, what)?,
    ))
}

/// Parses `seed S` and the general keywords of `fix ID group STYLE ...` (`a` = the words
/// after the style), up to the first word that is not one.
pub fn parse_general<'a>(sim: &Simulation, a: &Args<'a>) -> DeckResult<General<'a>> {
    let first = a.word(0, "keyword 'seed'")?;
    if first.as_str() != "seed" {
        return Err(first
            .error(format!("expected keyword 'seed', found '{}'", first.text))
            .hint("insertion fixes start with 'seed PRIME', then 'distributiontemplate ID'"));
    }
    let mut c = Common {
        seed: parse_seed(a, 1)?,
        seed_word: a.words[1].clone(),
        distribution: None,
        verbose: true,
        maxattempt: 50,
        start: None,
        overlapcheck: true,
        all_in: false,
        split: Split::Exact,
        velocity: Velocity::Constant(Vec3::zeros()),
        omega: Vec3::zeros(),
    };
    let (mut insert_every, mut amount, mut rate) = (None, None, None);
    let mut i = 2;
    while let Some(key) = a.words.get(i) {
        let used = match key.as_str() {
            "distributiontemplate" => {
                c.distribution = Some(find_distribution(sim, a.word(i + 1, "distribution ID")?)?);
                2
            }
            "verbose" => {
                c.verbose = a.yes_no(i + 1, "verbose")?;
                2
            }
            "maxattempt" => {
                c.maxattempt = a.count(i + 1, "maxattempt")?;
                2
            }
            "insert_every" => {
                let w = a.word(i + 1, "insert_every (once or a number of steps)")?;
                let every = if w.as_str() == "once" {
                    0
                } else {
                    let n = a.i64(i + 1, "insert_every")?;
                    u64::try_from(n).map_err(|_| {
                        w.error(format!("insert_every must be >= 0 (or once), found {n}"))
                    })?
                };
                insert_every = Some((every, key));
                2
            }
            "start" => {
                let s = a.i64(i + 1, "start step")?;
                if s <= sim.step {
                    return Err(a.words[i + 1].error(format!(
                        "start step {s} is not after the current step {}",
                        sim.step
                    )));
                }
                c.start = Some(s);
                2
            }
            "overlapcheck" => {
                c.overlapcheck = a.yes_no(i + 1, "overlapcheck")?;
                2
            }
            "all_in" => {
                c.all_in = a.yes_no(i + 1, "all_in")?;
                2
            }
            "random_distribute" => {
                c.split = match a.choice(i + 1, "random_distribute", &["exact", "uncorrelated"])? {
                    "exact" => Split::Exact,
                    _ => Split::Uncorrelated,
                };
                2
            }
            "compress_tags" => {
                if a.yes_no(i + 1, "compress_tags")? {
                    return Err(a.words[i + 1].error("not supported yet: compress_tags yes"));
                }
                2
            }
            "vel" => match a.choice(i + 1, "vel style", &["constant", "uniform", "gaussian"])? {
                "constant" => {
                    c.velocity = Velocity::Constant(vec3(a, i + 2, "velocity")?);
                    5
                }
                style => {
                    let mean = vec3(a, i + 2, "mean velocity")?;
                    let spread = vec3(a, i + 5, "velocity spread")?;
                    c.velocity = if style == "uniform" {
                        Velocity::Uniform(mean, spread)
                    } else {
                        Velocity::Gaussian(mean, spread)
                    };
                    8
                }
            },
            "omega" => {
                a.choice(i + 1, "omega style", &["constant"])?;
                c.omega = vec3(a, i + 2, "angular velocity")?;
                5
            }
            // Spheres have no orientation: accepted without effect.
            "orientation" => {
                match a.choice(i + 1, "orientation", &["random", "template", "constant"])? {
                    "constant" => {
                        for k in 0..4 {
                            a.f64(i + 2 + k, "quaternion component")?;
                        }
                        6
                    }
                    _ => 2,
                }
            }
            "set_property" => {
                return Err(key
                    .error("not supported yet: set_property (needs fix property/atom)")
                    .hint("set the property after the insertion with 'set'"))
            }
            "nparticles" | "mass" => {
                let w = a.word(i + 1, &format!("{} (a value or INF)", key.text))?;
                let value = if w.as_str() == "INF" {
                    Amount::Unlimited
                } else if key.as_str() == "nparticles" {
                    Amount::Count(a.count(i + 1, "nparticles")?)
                } else {
                    Amount::Mass(a.f64(i + 1, "mass")?)
                };
                if amount.is_some() {
                    return Err(key.error("give either 'nparticles' or 'mass', not both"));
                }
                amount = Some((value, key));
                2
            }
            "particlerate" | "massrate" => {
                let value = a.f64(i + 1, &key.text)?;
                if rate.is_some() {
                    return Err(key.error("give either 'particlerate' or 'massrate', not both"));
                }
                let value = if key.as_str() == "particlerate" {
                    Rate::Particles(value)
                } else {
                    Rate::Mass(value)
                };
                rate = Some((value, key));
                2
            }
            _ => break,
        };
        i += used;
    }
    Ok(General {
        common: c,
        insert_every,
        amount,
        rate,
        end: i.min(a.len()),
    })
}

/// A copy of the distribution a `distributiontemplate` word names.
fn find_distribution(sim: &Simulation, word: &Word) -> DeckResult<Distribution> {
    let fix = sim
        .fixes
        .iter()
        .find(|f| f.id() == word.text)
        .ok_or_else(|| {
            word.error(format!(
                "fix ID '{}' does not exist{}",
                word.text,
                did_you_mean(&word.text, sim.fixes.iter().map(|f| f.id()))
            ))
            .hint("define it first with fix ID group particledistribution/discrete ...")
        })?;
    fix.as_any()
        .and_then(|any| any.downcast_ref::<Distribution>())
        .cloned()
        .ok_or_else(|| {
            word.error(format!(
                "fix '{}' is a {} fix, not a particledistribution/discrete",
                word.text,
                fix.style()
            ))
        })
}

/// The region keywords as given.
#[derive(Default)]
pub struct Place {
    region: Option<(String, Box<dyn Region>)>,
    ntry_mc: Option<u64>,
}

impl Place {
    /// Parses the region keyword at `i` if it is one; returns the number of words used.
    pub fn parse(&mut self, sim: &Simulation, a: &Args, i: usize) -> DeckResult<Option<usize>> {
        Ok(Some(match a.words[i].as_str() {
            "region" => {
                let w = a.word(i + 1, "region ID")?;
                let region = sim.regions.get(&w.text).ok_or_else(|| {
                    w.error(format!(
                        "unknown region ID '{}'{}",
                        w.text,
                        did_you_mean(&w.text, sim.regions.keys().map(String::as_str))
                    ))
                })?;
                self.region = Some((w.text.clone(), region.clone()));
                2
            }
            "ntry_mc" => {
                let n = a.count(i + 1, "ntry_mc")?;
                if n <= 1000 {
                    return Err(a.words[i + 1].error(format!("ntry_mc must be > 1000, found {n}")));
                }
                self.ntry_mc = Some(n);
                2
            }
            // One process: no sub-domain borders.
            "check_dist_from_subdomain_border" => {
                a.yes_no(i + 1, "check_dist_from_subdomain_border")?;
                2
            }
            _ => return Ok(None),
        }))
    }
}

/// The error for a word that is not a keyword of `style` after the general keywords.
pub fn unknown_keyword(word: &Word, style: &str, keywords: &[&str]) -> Diagnostic {
    if GENERAL.contains(&word.as_str()) {
        return word
            .error(format!(
                "'{}' must come before the region keywords of fix {style}",
                word.text
            ))
            .hint(format!(
                "LIGGGHTS reads 'seed', the general keywords, then {}",
                keywords.join(", ")
            ));
    }
    word.error(format!(
        "unknown fix {style} keyword '{}'{}",
        word.text,
        did_you_mean(word.as_str(), keywords.iter().chain(GENERAL).copied())
    ))
}

/// The location just past the last word, for "missing" errors.
pub fn missing(a: &Args, message: impl Into<String>) -> Diagnostic {
    let (loc, width) = a.end_loc();
    Diagnostic::error(message).at(loc, width)
}

/// The shared part of an insertion fix: settings, the region, the generator and the
/// counters. The plain `pub` fields after `insert_every` are the state a restart needs.
pub struct Inserter {
    /// Fix ID.
    pub id: String,
    /// The insertion fix's group bit plus the distribution's.
    group_bits: u32,
    /// The particles to insert (a copy of the distribution fix's, with its own generator).
    pub distribution: Distribution,
    /// The insertion region's ID.
    pub region_id: String,
    /// The insertion region.
    region: Box<dyn Region>,
    /// Monte Carlo points for the region's volume.
    ntry_mc: u64,
    verbose: bool,
    maxattempt: u64,
    overlapcheck: bool,
    all_in: bool,
    split: Split,
    velocity: Velocity,
    omega: Vec3,
    /// Steps between insertions; 0 = once.
    pub insert_every: u64,
    /// Positions, velocities and random rounding.
    pub random: ParkMiller,
    /// The next insertion step; `None` when no more are due.
    pub next_step: Option<i64>,
    /// Particles inserted so far.
    pub inserted: u64,
    /// Their mass.
    pub inserted_mass: f64,
    /// The region's volume inside the box (Monte Carlo, length^3), from the first run.
    pub region_volume: Option<f64>,
}

impl Inserter {
    /// The inserter of fix `h` from its general and region keywords; `a` are the words
    /// after the style (for "missing" errors).
    pub fn new(
        sim: &Simulation,
        h: &FixHeader,
        a: &Args,
        general: Common,
        insert_every: u64,
        place: Place,
    ) -> DeckResult<Inserter> {
        let distribution = general.distribution.ok_or_else(|| {
            missing(a, "an insertion fix needs 'distributiontemplate ID'")
                .hint("give the ID of a fix particledistribution/discrete")
        })?;
        let mut seeds: Vec<i64> = distribution.templates.iter().map(|t| t.seed).collect();
        seeds.extend([distribution.seed, general.seed]);
        seeds.sort_unstable();
        if seeds.windows(2).any(|w| w[0] == w[1]) {
            return Err(general
                .seed_word
                .error(format!(
                    "the seeds of fix {}, of distribution {} and of its templates must all differ (as LIGGGHTS requires)",
                    h.id, distribution.id
                ))
                .hint("e.g. 15485863, 15485867, 32452843, 32452867, 49979687, 49979693, 67867967"));
        }
        let (region_id, region) = place
            .region
            .ok_or_else(|| missing(a, "an insertion fix needs 'region ID'"))?;
        Ok(Inserter {
            id: h.id.clone(),
            group_bits: h.group_bit | distribution.group_bit,
            distribution,
            region_id,
            region,
            ntry_mc: place.ntry_mc.unwrap_or(100_000),
            verbose: general.verbose,
            maxattempt: general.maxattempt,
            overlapcheck: general.overlapcheck,
            all_in: general.all_in,
            split: general.split,
            velocity: general.velocity,
            omega: general.omega,
            insert_every,
            random: ParkMiller::new(general.seed),
            next_step: Some(general.start.unwrap_or(sim.step + 1)),
            inserted: 0,
            inserted_mass: 0.0,
            region_volume: None,
        })
    }

    /// The box random positions are drawn from: the region's bounding box, cut to the
    /// simulation box in fixed and periodic dimensions (shrink-wrapped ones follow the
    /// particles), shrunk by `radius` for `all_in`.
    fn sampling_box(&self, domain: &Domain, radius: f64) -> (Vec3, Vec3) {
        let (mut lo, mut hi) = self.region.bounding_box().unwrap_or((domain.lo, domain.hi));
        for d in 0..3 {
            if matches!(domain.boundary[d][0], Boundary::Fixed | Boundary::Periodic) {
                lo[d] = lo[d].max(domain.lo[d]);
            }
            if matches!(domain.boundary[d][1], Boundary::Fixed | Boundary::Periodic) {
                hi[d] = hi[d].min(domain.hi[d]);
            }
        }
        if self.all_in {
            lo.add_scalar_mut(radius);
            hi.add_scalar_mut(-radius);
        }
        (lo, hi)
    }

    /// A uniform point of the box.
    fn point_in(&mut self, lo: Vec3, hi: Vec3) -> Vec3 {
        let u = Vec3::new(
            self.random.uniform(),
            self.random.uniform(),
            self.random.uniform(),
        );
        lo + (hi - lo).component_mul(&u)
    }

    /// The region's volume inside the box: the sampling box's volume times the fraction of
    /// `ntry_mc` uniform points inside the region (exact for a block inside the box).
    fn measure_region(&mut self, domain: &Domain) -> f64 {
        let (lo, hi) = self.sampling_box(domain, 0.0);
        let size = (hi - lo).map(|l| l.max(0.0));
        let hits = (0..self.ntry_mc)
            .filter(|_| {
                let x = self.point_in(lo, hi);
                self.region.contains(&x)
            })
            .count();
        size.x * size.y * size.z * hits as f64 / self.ntry_mc as f64
    }

    /// Particles with their centre in the region: (count, volume, mass).
    pub fn in_region(&self, p: &Particles) -> (u64, f64, f64) {
        let mut found = (0, 0.0, 0.0);
        for i in 0..p.len() {
            if self.region.contains(&p.x[i]) {
                found.0 += 1;
                found.1 += crate::engine::particles::sphere_volume(p.radius[i]);
                found.2 += p.mass[i];
            }
        }
        found
    }

    /// Whether an insertion is due at `step`.
    fn due(&self, step: i64) -> bool {
        self.next_step.is_some_and(|s| step >= s)
    }

    /// Inserts about `wanted` particles (exactly `wanted` with `random_distribute exact`;
    /// fewer when they do not fit) and reports them.
    pub fn insert(&mut self, wanted: u64, ctx: &mut StepContext) {
        let kinds = self.distribution.batch(wanted, self.split);
        let domain = ctx.domain;
        let p = &mut *ctx.particles;
        let r_new = self.distribution.max_radius();
        let r_old = p.radius.iter().copied().fold(0.0, f64::max);
        let mut grid = OverlapGrid::new(domain, r_new + r_new.max(r_old));
        if self.overlapcheck {
            for i in 0..p.len() {
                grid.add(p.x[i], p.radius[i]);
            }
        }
        let budget = kinds.len() as u64 * self.maxattempt;
        let mut tries = 0;
        let mut next_id = p.max_id() + 1;
        let wanted = kinds.len() as u64;
        let (mut count, mut mass) = (0, 0.0);
        let tenth = kinds.len() / 10;
        'particles: for (n, k) in kinds.into_iter().enumerate() {
            if self.verbose && self.overlapcheck && tenth > 0 && n % tenth == 0 {
                ctx.messages.push(Message::screen(format!(
                    "insertion: proc 0 at {} %",
                    n / tenth * 10
                )));
            }
            let t = self.distribution.templates[k].clone();
            let (lo, hi) = self.sampling_box(domain, t.radius);
            let x = loop {
                if tries >= budget {
                    break 'particles;
                }
                tries += 1;
                let Some(x) = self.inside_point(lo, hi, t.radius) else {
                    continue;
                };
                if !(self.overlapcheck && grid.overlaps(&x, t.radius)) {
                    break x;
                }
            };
            if self.overlapcheck {
                grid.add(x, t.radius);
            }
            let i = p.push(NewParticle {
                id: next_id,
                kind: t.atom_type,
                x,
                radius: t.radius,
                density: t.density,
            });
            next_id += 1;
            p.mask[i] |= self.group_bits | t.group_bit;
            p.v[i] = self.velocity.sample(&mut self.random);
            p.omega[i] = self.omega;
            count += 1;
            mass += p.mass[i];
        }
        self.inserted += count;
        self.inserted_mass += mass;
        if self.verbose {
            ctx.messages.push(Message::both(format!(
                "INFO: Particle insertion {}: inserted {} particle templates (mass {}) at step {}",
                self.id,
                count,
                format_e(mass, 6),
                ctx.step
            )));
            ctx.messages.push(Message::both(format!(
                " - a total of {} particle templates (mass {}) inserted so far.",
                self.inserted,
                format_e(self.inserted_mass, 6)
            )));
        }
        if count < wanted {
            ctx.warnings.push(
                Diagnostic::warning(format!(
                    "fix {}: less insertions than requested at step {}: {} of {} particles fit in region {}",
                    self.id, ctx.step, count, wanted, self.region_id
                ))
                .hint("the region is too full for more non-overlapping particles; enlarge it, insert fewer, or raise maxattempt"),
            );
        }
    }

    /// A random point of the region (the whole sphere inside for `all_in`), or `None` if
    /// [`INSIDE_DRAWS`] draws from its box all missed it.
    fn inside_point(&mut self, lo: Vec3, hi: Vec3, radius: f64) -> Option<Vec3> {
        if (0..3).any(|d| lo[d] > hi[d]) {
            return None;
        }
        (0..INSIDE_DRAWS).find_map(|_| {
            let x = self.point_in(lo, hi);
            let inside = if self.all_in {
                self.region.contains_sphere(&x, radius)
            } else {
                self.region.contains(&x)
            };
            inside.then_some(x)
        })
    }
}

/// Spheres hashed into cells at least as large as the largest contact distance, for the
/// overlap test; periodic dimensions wrap (cells and distances by minimum image).
struct OverlapGrid<'d> {
    domain: &'d Domain,
    /// Cell size per dimension (length).
    size: Vec3,
    /// Cells across each periodic dimension.
    wrap: [Option<i64>; 3],
    cells: HashMap<[i64; 3], Vec<(Vec3, f64)>>,
}

impl<'d> OverlapGrid<'d> {
    /// A grid for spheres that touch at distances up to `reach`.
    fn new(domain: &'d Domain, reach: f64) -> Self {
        let reach = reach.max(f64::MIN_POSITIVE);
        let mut size = Vec3::repeat(reach);
        let mut wrap = [None; 3];
        let lengths = domain.lengths();
        for d in 0..3 {
            if domain.periodic(d) {
                let n = ((lengths[d] / reach).floor() as i64).max(1);
                size[d] = lengths[d] / n as f64;
                wrap[d] = Some(n);
            }
        }
        OverlapGrid {
            domain,
            size,
            wrap,
            cells: HashMap::new(),
        }
    }

    fn cell(&self, x: &Vec3) -> [i64; 3] {
        let mut c = [0; 3];
        for d in 0..3 {
            let k = ((x[d] - self.domain.lo[d]) / self.size[d]).floor() as i64;
            c[d] = self.wrap[d].map_or(k, |n| k.rem_euclid(n));
        }
        c
    }

    fn add(&mut self, x: Vec3, radius: f64) {
        let c = self.cell(&x);
        self.cells.entry(c).or_default().push((x, radius));
    }

    /// Whether a sphere at `x` would overlap one in the grid (`|d| < r_i + r_j`; touching
    /// is allowed).
    fn overlaps(&self, x: &Vec3, radius: f64) -> bool {
        let c = self.cell(x);
        let mut keys = Vec::with_capacity(27);
        for i in -1..=1 {
            for j in -1..=1 {
                for k in -1..=1 {
                    let mut key = [c[0] + i, c[1] + j, c[2] + k];
                    for (d, n) in self.wrap.iter().enumerate() {
                        if let Some(n) = n {
                            key[d] = key[d].rem_euclid(*n);
                        }
                    }
                    keys.push(key);
                }
            }
        }
        keys.sort_unstable();
        keys.dedup();
        keys.iter()
            .filter_map(|k| self.cells.get(k))
            .flatten()
            .any(|(y, r)| {
                let d = self.domain.minimum_image(x - y);
                let s = radius + r;
                d.norm_squared() < s * s
            })
    }
}

/// What an insertion style decides: how many particles, when to stop, what to print.
pub trait Target: Send + 'static {
    /// The style name.
    const STYLE: &'static str;

    /// Checks at every run set-up once the region volume is known; returns the style's
    /// set-up lines (printed at the first run only).
    fn init(&mut self, ins: &Inserter, dt: f64) -> Result<Vec<Message>, String>;

    /// The number of particles to insert at this insertion step.
    fn wanted(&mut self, ins: &mut Inserter, p: &Particles) -> u64;

    /// What an insertion step with nothing to insert reports, if anything.
    fn nothing(&self, ins: &Inserter, step: i64) -> Option<Diagnostic>;

    /// Whether insertions continue after the counters reached their current values.
    fn more(&self, ins: &Inserter) -> bool;
}

/// An insertion fix: the shared inserter driven by a style.
pub struct Insertion<T: Target> {
    /// The shared part.
    pub ins: Inserter,
    /// The style.
    pub target: T,
    /// Whether the set-up lines were printed (at the first run).
    announced: bool,
}

impl<T: Target> Insertion<T> {
    /// The fix.
    pub fn new(ins: Inserter, target: T) -> Self {
        Insertion {
            ins,
            target,
            announced: false,
        }
    }
}

impl<T: Target> Fix for Insertion<T> {
    fn id(&self) -> &str {
        &self.ins.id
    }

    fn style(&self) -> &'static str {
        T::STYLE
    }

    fn stages(&self) -> Stages {
        Stages::PRE_EXCHANGE
    }

    /// Checks the atom types against `create_box` (LIGGGHTS: "Please increase the number of
    /// atom types in the 'create_box' command"), measures the region at the first run, and
    /// prints the set-up lines once.
    fn init(&mut self, ctx: &mut StepContext) -> Result<(), String> {
        for t in &self.ins.distribution.templates {
            if t.atom_type as usize > ctx.ntypes {
                return Err(format!(
                    "template {} has atom type {}, but create_box made {} type(s)",
                    t.id, t.atom_type, ctx.ntypes
                ));
            }
        }
        if self.ins.region_volume.is_none() {
            let volume = self.ins.measure_region(ctx.domain);
            if volume <= 0.0 {
                return Err(format!(
                    "region {} has no volume inside the simulation box",
                    self.ins.region_id
                ));
            }
            self.ins.region_volume = Some(volume);
        }
        let lines = self.target.init(&self.ins, ctx.dt)?;
        if !std::mem::replace(&mut self.announced, true) {
            ctx.messages.push(Message::screen(format!(
                "INFO: Resetting random generator for region {}",
                self.ins.region_id
            )));
            ctx.messages.extend(lines);
        }
        Ok(())
    }

    /// At an insertion step: inserts and asks for a neighbour rebuild (LIGGGHTS rebuilds at
    /// every insertion step, also when nothing is inserted).
    fn pre_exchange(&mut self, ctx: &mut StepContext) -> bool {
        if !self.ins.due(ctx.step) {
            return false;
        }
        let wanted = self.target.wanted(&mut self.ins, ctx.particles);
        if wanted == 0 {
            ctx.warnings
                .extend(self.target.nothing(&self.ins, ctx.step));
        } else {
            self.ins.insert(wanted, ctx);
        }
        self.ins.next_step = (self.ins.insert_every > 0 && self.target.more(&self.ins))
            .then(|| ctx.step + self.ins.insert_every as i64);
        true
    }

    /// `f_ID[1]`: particles inserted so far; `f_ID[2]`: their mass.
    fn vector(&self, _particles: &Particles, index: usize) -> Option<f64> {
        match index {
            1 => Some(self.ins.inserted as f64),
            2 => Some(self.ins.inserted_mass),
            _ => None,
        }
    }

    /// The generators (positions and rounding; the distribution copy's template draws),
    /// the next insertion step (-1: none due), the counters and the measured region volume
    /// (-1: not measured yet).
    fn save_state(&self) -> Option<FixState> {
        let ins = &self.ins;
        let mut s = FixState::new();
        s.put_integer("random", ins.random.state);
        s.put_integer("distribution_random", ins.distribution.random.state);
        s.put_integer("next_step", ins.next_step.unwrap_or(-1));
        s.put_integer("inserted", ins.inserted as i64);
        s.put_real("inserted_mass", ins.inserted_mass);
        s.put_real("region_volume", ins.region_volume.unwrap_or(-1.0));
        Some(s)
    }

    fn restore_state(&mut self, s: &FixState) -> Result<(), String> {
        self.ins.random = ParkMiller::from_state(s.integer("random")?)?;
        self.ins.distribution.random = ParkMiller::from_state(s.integer("distribution_random")?)?;
        let next = s.integer("next_step")?;
        self.ins.next_step = (next >= 0).then_some(next);
        self.ins.inserted = s.integer("inserted")?.max(0) as u64;
        self.ins.inserted_mass = s.real("inserted_mass")?;
        let volume = s.real("region_volume")?;
        self.ins.region_volume = (volume >= 0.0).then_some(volume);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Mean and sample variance of the x components of `n` velocities.
    fn moments(v: &Velocity, n: usize) -> (f64, f64, f64, f64) {
        let mut r = ParkMiller::new(32_452_867);
        let xs: Vec<f64> = (0..n).map(|_| v.sample(&mut r).x).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        let lo = xs.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = xs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (mean, var, lo, hi)
    }

    /// `vel uniform 1 .. 0.5 ..` spans [0.5, 1.5] (variance a^2/3 = 1/12), `vel gaussian
    /// 1 .. 0.5 ..` has deviation 0.5; means and variances within 4 standard errors
    /// (`sd/sqrt(n)`; `var sqrt((kappa - 1)/n)` with kurtosis 1.8 resp. 3).
    #[test]
    fn velocities_have_the_mean_and_spread_asked_for() {
        let n = 100_000;
        let root = (n as f64).sqrt();
        let v = Velocity::Uniform(Vec3::new(1.0, 0.0, 0.0), Vec3::repeat(0.5));
        let (mean, var, lo, hi) = moments(&v, n);
        let var_u: f64 = 0.25 / 3.0;
        assert!((mean - 1.0).abs() < 4.0 * var_u.sqrt() / root, "{mean}");
        assert!(
            (var - var_u).abs() < 4.0 * var_u * 0.8f64.sqrt() / root,
            "{var}"
        );
        assert!(lo >= 0.5 && hi <= 1.5 && lo < 0.501 && hi > 1.499);
        let v = Velocity::Gaussian(Vec3::new(1.0, 0.0, 0.0), Vec3::repeat(0.5));
        let (mean, var, _, _) = moments(&v, n);
        assert!((mean - 1.0).abs() < 4.0 * 0.5 / root, "{mean}");
        assert!(
            (var - 0.25).abs() < 4.0 * 0.25 * 2.0f64.sqrt() / root,
            "{var}"
        );
        let v = Velocity::Constant(Vec3::new(1.0, 2.0, 3.0));
        assert_eq!(v.sample(&mut ParkMiller::new(1)), Vec3::new(1.0, 2.0, 3.0));
    }
}
