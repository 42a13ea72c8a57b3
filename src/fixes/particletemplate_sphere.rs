//! `fix ID group particletemplate/sphere SEED atom_type T density constant RHO radius
//! constant R [volume_limit V] [relative yes|no]` (fix_particletemplate_sphere.html): one kind
//! of spherical particle for a `particledistribution/discrete`.
//!
//! LIGGGHTS 3.8 knows only the `constant` style for radius and density (other words fail
//! with "invalid radius random style"); a size distribution is several templates in one
//! distribution. Density and radius have no defaults in 3.8 ("have to define 'density'").
//! `atom_type` defaults to 1 and is checked against `create_box` only when a run inserts.
//! `volume_limit` (default 1e-12, volume units) is the smallest particle volume a
//! distribution accepts. `relative` is a flag for commands wetdem does not have; it is
//! accepted and has no effect. Repeated keywords: the last one counts. Inserted particles
//! join the template's group.

use super::insertion::{missing, parse_seed};
use super::FixHeader;
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::deck::suggest::did_you_mean;
use crate::engine::fix::{Fix, Stages};
use crate::engine::particles::{sphere_mass, sphere_volume};
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "fix ID group particletemplate/sphere SEED [atom_type T] density constant RHO radius constant R [volume_limit V] [relative yes|no]";

/// The keywords after the seed.
const KEYWORDS: &[&str] = &["atom_type", "density", "radius", "volume_limit", "relative"];

/// One kind of particle.
#[derive(Clone, Debug, PartialEq)]
pub struct ParticleTemplate {
    /// The template fix's ID (named in the distribution's messages).
    pub id: String,
    /// The template fix's group: inserted particles join it.
    pub group_bit: u32,
    /// The template's seed (an insertion fix's seed must differ from it).
    pub seed: i64,
    /// Atom type (material), >= 1.
    pub atom_type: u32,
    /// Radius (length), >= 0.
    pub radius: f64,
    /// Density (mass/length^3), >= 0.
    pub density: f64,
    /// The smallest volume a distribution accepts (length^3).
    pub volume_limit: f64,
}

impl ParticleTemplate {
    /// Particle volume, 4/3 pi R^3.
    pub fn volume(&self) -> f64 {
        sphere_volume(self.radius)
    }

    /// Particle mass, 4/3 pi R^3 rho.
    pub fn mass(&self) -> f64 {
        sphere_mass(self.radius, self.density)
    }
}

/// The fix: it only holds the template.
pub struct TemplateSphere {
    template: ParticleTemplate,
}

/// Parses the template.
pub fn new(_: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    let seed = parse_seed(&a, 0)?;
    let mut atom_type = 1;
    let mut density = None;
    let mut radius = None;
    let mut volume_limit = 1e-12;
    let mut i = 1;
    while i < a.len() {
        let key = &a.words[i];
        match key.as_str() {
            "atom_type" => {
                let t = a.i64(i + 1, "atom type")?;
                atom_type = u32::try_from(t).ok().filter(|&t| t >= 1).ok_or_else(|| {
                    a.words[i + 1].error(format!("atom type must be >= 1, found {t}"))
                })?;
                i += 2;
            }
            "density" | "radius" => {
                let what = key.as_str();
                let style = a.word(i + 1, &format!("{what} style (constant)"))?;
                if style.as_str() != "constant" {
                    return Err(style
                        .error(format!(
                            "invalid {what} random style '{}': LIGGGHTS 3.8 offers only 'constant'",
                            style.text
                        ))
                        .hint("for a size distribution, define one template per size and weight them in fix particledistribution/discrete"));
                }
                let value = a.f64(i + 2, what)?;
                if value < 0.0 {
                    return Err(a.words[i + 2].error(format!("{what} must be >= 0, found {value}")));
                }
                if what == "density" {
                    density = Some(value);
                } else {
                    radius = Some(value);
                }
                i += 3;
            }
            "volume_limit" => {
                volume_limit = a.f64(i + 1, "volume limit")?;
                i += 2;
            }
            "relative" => {
                a.yes_no(i + 1, "relative")?;
                i += 2;
            }
            other => {
                return Err(key
                    .error(format!(
                        "unknown particletemplate/sphere keyword '{other}'{}",
                        did_you_mean(other, KEYWORDS.iter().copied())
                    ))
                    .expected(USAGE))
            }
        }
    }
    let needs = |what: &str| {
        missing(
            &a,
            format!("particletemplate/sphere needs '{what} constant VALUE'"),
        )
    };
    let density = density.ok_or_else(|| needs("density"))?;
    let radius = radius.ok_or_else(|| needs("radius"))?;
    Ok(Box::new(TemplateSphere {
        template: ParticleTemplate {
            id: h.id.clone(),
            group_bit: h.group_bit,
            seed,
            atom_type,
            radius,
            density,
            volume_limit,
        },
    }))
}

impl Fix for TemplateSphere {
    fn id(&self) -> &str {
        &self.template.id
    }

    fn style(&self) -> &'static str {
        "particletemplate/sphere"
    }

    fn stages(&self) -> Stages {
        Stages::NONE
    }

    fn as_any(&self) -> Option<&dyn std::any::Any> {
        Some(&self.template)
    }
}
