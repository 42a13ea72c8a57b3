//! `fix ID group particledistribution/discrete[/massbased|/numberbased] SEED N T1 W1 ... TN WN`
//! (fix_particledistribution_discrete.html): a discrete particle distribution over N
//! `particletemplate/sphere` fixes, for the insertion fixes.
//!
//! The weights are mass fractions (`particledistribution/discrete` and `.../massbased`) or
//! number fractions (`.../numberbased`). With template masses `m_k`:
//!
//! * number fractions from mass fractions `w_k`: `p_k = (w_k / m_k) / sum_j (w_j / m_j)`;
//! * mass fractions from number fractions: `w_k = p_k m_k / sum_j p_j m_j`;
//! * expected particle volume `sum_k p_k V_k`, expected mass `sum_k p_k m_k`.
//!
//! As LIGGGHTS 3.8 does (checked with the binary): weights must be >= 0 ("invalid weight");
//! they are always normalised to sum 1, with the warning "sum of distribution weights != 1"
//! when `|sum - 1| > 1e-5` (0.3 + 0.70001 warns, 0.3 + 0.7000099 does not); a template may
//! appear once; the definition prints the mass% table (mass-based styles) and the number%
//! table on the screen (not in the log); a template whose volume is below its `volume_limit` is an error.

use super::insertion::parse_seed;
use super::particletemplate_sphere::ParticleTemplate;
use super::FixHeader;
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::deck::numfmt::{format_e, format_f};
use crate::deck::suggest::did_you_mean;
use crate::engine::fix::{Fix, Message, Stages};
use crate::engine::random::ParkMiller;
use crate::engine::{Report, Simulation};

/// The expected form.
pub const USAGE: &str =
    "fix ID group particledistribution/discrete SEED NTEMPLATES TEMPLATE-ID WEIGHT ...";

/// How many particles of each template a batch of insertions gets
/// (`random_distribute` of the insertion fixes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Split {
    /// `exact`: `floor(n p_k)` each, the remaining `n - sum` drawn at random with
    /// probabilities proportional to the remainders `n p_k - floor(n p_k)`, at most one
    /// each; the batch has exactly `n` particles.
    Exact,
    /// `uncorrelated`: each `n p_k` rounded up or down at random on its own; the batch has
    /// `n` particles on average.
    Uncorrelated,
}

/// A discrete distribution of particle templates.
#[derive(Clone, Debug, PartialEq)]
pub struct Distribution {
    /// The distribution fix's ID.
    pub id: String,
    /// The distribution fix's group: inserted particles join it.
    pub group_bit: u32,
    /// The templates, in deck order.
    pub templates: Vec<ParticleTemplate>,
    /// Number fraction of each template (sums to 1).
    pub number_fraction: Vec<f64>,
    /// Mass fraction of each template (sums to 1).
    pub mass_fraction: Vec<f64>,
    /// The distribution's seed (an insertion fix's seed must differ from it).
    pub seed: i64,
    /// Draws the templates of the remainders of a batch (state kept for restarts).
    pub random: ParkMiller,
}

impl Distribution {
    /// A distribution from raw weights, mass-based or number-based; the weights must be >= 0
    /// and not all zero (they are normalised here).
    pub fn new(
        id: &str,
        group_bit: u32,
        templates: Vec<ParticleTemplate>,
        weights: &[f64],
        mass_based: bool,
        seed: i64,
    ) -> Self {
        let sum: f64 = weights.iter().sum();
        let given: Vec<f64> = weights.iter().map(|w| w / sum).collect();
        let convert = |fractions: &[f64], to_number: bool| -> Vec<f64> {
            let raw: Vec<f64> = fractions
                .iter()
                .zip(&templates)
                .map(|(f, t)| {
                    if to_number {
                        f / t.mass()
                    } else {
                        f * t.mass()
                    }
                })
                .collect();
            let total: f64 = raw.iter().sum();
            raw.iter().map(|r| r / total).collect()
        };
        let (number_fraction, mass_fraction) = if mass_based {
            (convert(&given, true), given)
        } else {
            let mass = convert(&given, false);
            (given, mass)
        };
        Distribution {
            id: id.to_string(),
            group_bit,
            templates,
            number_fraction,
            mass_fraction,
            seed,
            random: ParkMiller::new(seed),
        }
    }

    /// Expected particle volume `sum p_k V_k` (length^3).
    pub fn volume_expectancy(&self) -> f64 {
        self.templates
            .iter()
            .zip(&self.number_fraction)
            .map(|(t, p)| p * t.volume())
            .sum()
    }

    /// Expected particle mass `sum p_k m_k` (mass).
    pub fn mass_expectancy(&self) -> f64 {
        self.templates
            .iter()
            .zip(&self.number_fraction)
            .map(|(t, p)| p * t.mass())
            .sum()
    }

    /// The largest template radius (length).
    pub fn max_radius(&self) -> f64 {
        self.templates.iter().map(|t| t.radius).fold(0.0, f64::max)
    }

    /// The templates (indices) of a batch of about `n` particles, largest radius first (so
    /// that the big ones find room: fix_particledistribution_discrete.html).
    pub fn batch(&mut self, n: u64, split: Split) -> Vec<usize> {
        let want: Vec<f64> = self.number_fraction.iter().map(|p| n as f64 * p).collect();
        let mut counts: Vec<u64> = match split {
            Split::Exact => want.iter().map(|w| w.floor() as u64).collect(),
            Split::Uncorrelated => want.iter().map(|&w| self.random.round(w)).collect(),
        };
        if split == Split::Exact {
            let mut rest: Vec<f64> = want
                .iter()
                .zip(&counts)
                .map(|(w, &c)| w - c as f64)
                .collect();
            let placed: u64 = counts.iter().sum();
            for _ in placed..n {
                let total: f64 = rest.iter().sum();
                if total <= 0.0 {
                    break;
                }
                let mut pick = self.random.uniform() * total;
                let mut k = rest.iter().rposition(|&r| r > 0.0).unwrap_or(0);
                for (j, &r) in rest.iter().enumerate() {
                    if pick < r {
                        k = j;
                        break;
                    }
                    pick -= r;
                }
                counts[k] += 1;
                rest[k] = 0.0;
            }
        }
        let mut order: Vec<usize> = (0..self.templates.len()).collect();
        order.sort_by(|&a, &b| {
            self.templates[b]
                .radius
                .total_cmp(&self.templates[a].radius)
        });
        order
            .into_iter()
            .flat_map(|k| std::iter::repeat_n(k, counts[k] as usize))
            .collect()
    }

    /// The tables LIGGGHTS prints when the distribution is defined.
    fn tables(&self, mass_based: bool) -> Vec<String> {
        let mut lines = Vec::new();
        let mut table = |name: &str, fractions: &[f64]| {
            lines.push(format!(
                "Fix particledistribution/discrete (id {}): distribution based on {name}%:",
                self.id
            ));
            for (t, f) in self.templates.iter().zip(fractions) {
                lines.push(format!(
                    "    {}: d={} (max. bounding sphere) {name}%={}%",
                    t.id,
                    format_e(2.0 * t.radius, 6),
                    format_f(100.0 * f, 6)
                ));
            }
        };
        if mass_based {
            table("mass", &self.mass_fraction);
        }
        table("number", &self.number_fraction);
        lines
    }
}

/// The fix: it holds the distribution the insertion fixes copy.
pub struct DistributionFix {
    distribution: Distribution,
}

/// `particledistribution/discrete` and `.../massbased`: mass fractions.
pub fn new_massbased(sim: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    parse(sim, h, a, true)
}

/// `particledistribution/discrete/numberbased`: number fractions.
pub fn new_numberbased(sim: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    parse(sim, h, a, false)
}

fn parse(
    sim: &mut Simulation,
    h: &FixHeader,
    a: Args,
    mass_based: bool,
) -> DeckResult<Box<dyn Fix>> {
    let seed = parse_seed(&a, 0)?;
    let n = a.count(1, "number of templates")? as usize;
    if n == 0 {
        return Err(a.words[1].error("a distribution needs at least one template"));
    }
    if a.len() != 2 + 2 * n {
        return Err(crate::regions::bad(
            &a,
            2 + 2 * n,
            format!(
                "{n} templates need {n} template-ID/weight pairs, found {} words after the count",
                a.len() - 2
            ),
        ));
    }
    let mut templates: Vec<ParticleTemplate> = Vec::with_capacity(n);
    let mut weights = Vec::with_capacity(n);
    for k in 0..n {
        let id = &a.words[2 + 2 * k];
        let fix = sim
            .fixes
            .iter()
            .find(|f| f.id() == id.text)
            .ok_or_else(|| {
                id.error(format!(
                    "fix ID '{}' does not exist{}",
                    id.text,
                    did_you_mean(&id.text, sim.fixes.iter().map(|f| f.id()))
                ))
                .hint("define the template first with fix ID group particletemplate/sphere ...")
            })?;
        let template = fix
            .as_any()
            .and_then(|any| any.downcast_ref::<ParticleTemplate>())
            .ok_or_else(|| {
                id.error(format!(
                    "fix '{}' is a {} fix, not a particletemplate/sphere",
                    id.text,
                    fix.style()
                ))
            })?;
        if templates.iter().any(|t| t.id == template.id) {
            return Err(id.error(format!("template '{}' is used twice", id.text)));
        }
        if template.volume() < template.volume_limit {
            return Err(id
                .error(format!(
                    "template '{}' has a particle volume of {} below its volume_limit {}",
                    id.text,
                    format_e(template.volume(), 6),
                    template.volume_limit
                ))
                .hint("lower 'volume_limit' of the template if the size is intended"));
        }
        let w = a.f64(3 + 2 * k, "weight")?;
        if w < 0.0 {
            return Err(a.words[3 + 2 * k].error(format!("weight must be >= 0, found {w}")));
        }
        templates.push(template.clone());
        weights.push(w);
    }
    let sum: f64 = weights.iter().sum();
    if sum <= 0.0 {
        return Err(a.words[3].error("the weights sum to zero"));
    }
    if (sum - 1.0).abs() > 1e-5 {
        sim.reports.push(Report::Warning(a.words[1].warning(format!(
            "sum of distribution weights is {sum}, not 1: normalizing distribution"
        ))));
    }
    let distribution = Distribution::new(&h.id, h.group_bit, templates, &weights, mass_based, seed);
    sim.reports.extend(
        distribution
            .tables(mass_based)
            .into_iter()
            .map(|line| Report::Line(Message::screen(line))),
    );
    Ok(Box::new(DistributionFix { distribution }))
}

impl Fix for DistributionFix {
    fn id(&self) -> &str {
        &self.distribution.id
    }

    fn style(&self) -> &'static str {
        "particledistribution/discrete"
    }

    fn stages(&self) -> Stages {
        Stages::NONE
    }

    fn as_any(&self) -> Option<&dyn std::any::Any> {
        Some(&self.distribution)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn template(id: &str, radius: f64, density: f64) -> ParticleTemplate {
        ParticleTemplate {
            id: id.to_string(),
            group_bit: 1,
            seed: 15485863,
            atom_type: 1,
            radius,
            density,
            volume_limit: 1e-12,
        }
    }

    /// The two templates of the LIGGGHTS check: r 4 mm / rho 2500 and r 2 mm / rho 1000
    /// (mass ratio 20).
    fn pair() -> Vec<ParticleTemplate> {
        vec![
            template("pts1", 0.004, 2500.0),
            template("pts2", 0.002, 1000.0),
        ]
    }

    #[test]
    fn mass_based_weights_become_number_fractions_as_liggghts_prints_them() {
        // LIGGGHTS: "pts1 ... mass%=30.000000%", "pts1 ... number%=2.097902%".
        let d = Distribution::new("pdd", 1, pair(), &[0.3, 0.7], true, 32452843);
        assert_eq!(format_f(100.0 * d.number_fraction[0], 6), "2.097902");
        assert_eq!(format_f(100.0 * d.number_fraction[1], 6), "97.902098");
        assert_eq!(d.mass_fraction, vec![0.3, 0.7]);
        // Unnormalised 0.3 / 0.6: mass% 33.333333 / 66.666667, number% 2.439024.
        let d = Distribution::new("pdd", 1, pair(), &[0.3, 0.6], true, 32452843);
        assert_eq!(format_f(100.0 * d.mass_fraction[0], 6), "33.333333");
        assert_eq!(format_f(100.0 * d.number_fraction[0], 6), "2.439024");
        let lines = d.tables(true);
        assert_eq!(
            lines[1],
            "    pts1: d=8.000000e-03 (max. bounding sphere) mass%=33.333333%"
        );
        assert_eq!(lines.len(), 6);
    }

    #[test]
    fn number_based_weights_are_the_number_fractions() {
        let d = Distribution::new("pdd", 1, pair(), &[0.3, 0.7], false, 32452843);
        assert_eq!(d.number_fraction, vec![0.3, 0.7]);
        let m1 = pair()[0].mass();
        let m2 = pair()[1].mass();
        let w1 = 0.3 * m1 / (0.3 * m1 + 0.7 * m2);
        assert!((d.mass_fraction[0] - w1).abs() < 1e-15);
        assert!((d.mass_expectancy() - (0.3 * m1 + 0.7 * m2)).abs() < 1e-18);
        // Number-based prints only the number% table.
        assert_eq!(d.tables(false).len(), 3);
    }

    #[test]
    fn exact_batches_have_n_particles_largest_first_in_the_right_proportions() {
        let mut d = Distribution::new("pdd", 1, pair(), &[0.3, 0.7], false, 32452843);
        let b = d.batch(10, Split::Exact);
        assert_eq!(b, vec![0, 0, 0, 1, 1, 1, 1, 1, 1, 1]);
        // 7 * 0.3 = 2.1: two or three large ones, 7 in all.
        let mut large = 0;
        let trials = 20_000;
        for _ in 0..trials {
            let b = d.batch(7, Split::Exact);
            assert_eq!(b.len(), 7);
            assert!(b.windows(2).all(|w| w[0] <= w[1]));
            large += b.iter().filter(|&&k| k == 0).count();
        }
        // Expected 2.1 per batch; the count per batch is 2 + Bernoulli(0.1): standard error
        // of the mean sqrt(0.09 / trials); 4 of them.
        let mean = large as f64 / trials as f64;
        assert!(
            (mean - 2.1).abs() < 4.0 * (0.09f64 / trials as f64).sqrt(),
            "{mean}"
        );
    }

    #[test]
    fn uncorrelated_batches_are_right_on_average() {
        let mut d = Distribution::new("pdd", 1, pair(), &[0.25, 0.75], false, 32452843);
        let trials = 20_000;
        let total: usize = (0..trials)
            .map(|_| d.batch(3, Split::Uncorrelated).len())
            .sum();
        // Each count is floor + Bernoulli: 0.75 -> var 0.1875, 2.25 -> var 0.1875.
        let mean = total as f64 / trials as f64;
        assert!(
            (mean - 3.0).abs() < 4.0 * (0.375f64 / trials as f64).sqrt(),
            "{mean}"
        );
    }
}
