//! The keywords of `fix ID group liquidtransport/evaporation keyword value ...`
//! (specification; docs/evaporation.md), parsed into [`EvaporationConfig`] with located
//! errors: unknown keywords get the closest name, and a keyword given to a model that does
//! not use it is an error naming the models that do.

use super::film::VariableProperties;
use super::saturation::SaturationLaw;
use super::species::{self, LiquidSpecies};
use super::stefan_fuchs::{Fluid, RateLaw, SurfaceModel};
use super::step::{Evaporator, Model};
use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::deck::suggest::did_you_mean;
use crate::deck::words::Word;
use crate::engine::{Simulation, Units};

/// The expected form of the fix's arguments.
pub const USAGE: &str = "fix ID group liquidtransport/evaporation [transport yes|no] \
[liquid_species_name NAME] [variable_properties {}|{mass}|{size}|{mass,size}] \
[evaporation_model simple|boil|Gunn] [coupling_interval N] [fluid_viscosity NU] \
[fluid_pressure P] [fluid_vapour_fraction X] [surface_fluid_density RHO] \
[fluid_temperature T] [liquid_molar_mass M] [liquid_density RHO (deprecated)]";

/// `evaporation_model`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelName {
    /// `simple` (the default).
    Simple,
    /// `boil`.
    Boil,
    /// `Gunn`.
    Gunn,
}

impl ModelName {
    /// The name as written in a deck.
    pub fn as_str(self) -> &'static str {
        match self {
            ModelName::Simple => "simple",
            ModelName::Boil => "boil",
            ModelName::Gunn => "Gunn",
        }
    }
}

const ALL: &[ModelName] = &[ModelName::Simple, ModelName::Boil, ModelName::Gunn];
const RATE: &[ModelName] = &[ModelName::Boil, ModelName::Gunn];

/// Every keyword and the models that use it.
const KEYWORDS: &[(&str, &[ModelName])] = &[
    ("transport", ALL),
    ("liquid_species_name", ALL),
    ("liquid_density", ALL),
    ("variable_properties", ALL),
    ("evaporation_model", ALL),
    ("coupling_interval", ALL),
    ("fluid_viscosity", RATE),
    ("fluid_pressure", RATE),
    ("fluid_vapour_fraction", RATE),
    ("surface_fluid_density", &[ModelName::Boil]),
    ("fluid_temperature", &[ModelName::Gunn]),
    ("liquid_molar_mass", &[ModelName::Gunn]),
];

/// The specification's defaults (SI).
pub const DEFAULT_VISCOSITY: f64 = 1.5e-5;
/// Default fluid_pressure (Pa).
pub const DEFAULT_PRESSURE: f64 = 101325.0;
/// Default surface_fluid_density (kg/m^3).
pub const DEFAULT_SURFACE_DENSITY: f64 = 1.0;
/// Default fluid_temperature (K).
pub const DEFAULT_FLUID_TEMPERATURE: f64 = 303.0;

/// The model and its parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ModelConfig {
    /// `simple`.
    Simple,
    /// `boil`.
    Boil {
        /// fluid_viscosity, fluid_pressure, fluid_vapour_fraction.
        fluid: Fluid,
        /// surface_fluid_density (kg/m^3).
        surface_density: f64,
    },
    /// `Gunn`.
    Gunn {
        /// fluid_viscosity, fluid_pressure, fluid_vapour_fraction.
        fluid: Fluid,
        /// fluid_temperature (K): the CFD side's; no effect without CFD (decision 7).
        fluid_temperature: f64,
        /// liquid_molar_mass (kg/mol).
        molar_mass: f64,
    },
}

/// The parsed fix.
#[derive(Clone, Debug, PartialEq)]
pub struct EvaporationConfig {
    /// `transport yes|no` (default yes).
    pub transport: bool,
    /// The evaporating liquid (`liquid_species_name`, default water; or the deprecated
    /// `liquid_density` with water's other constants).
    pub species: LiquidSpecies,
    /// `variable_properties` (default {}).
    pub variable: VariableProperties,
    /// `evaporation_model` (default simple) and its keywords.
    pub model: ModelConfig,
    /// `coupling_interval N`: evaporatedMassAccumulated resets every N steps (decision 19);
    /// `None`: it accumulates from the start of the run.
    pub coupling_interval: Option<u64>,
}

impl EvaporationConfig {
    /// The per-particle step this configuration describes.
    pub fn evaporator(&self) -> Evaporator {
        let saturation = self.species.saturation.unwrap_or(SaturationLaw::Water);
        let model = match self.model {
            ModelConfig::Simple => Model::Simple,
            ModelConfig::Boil {
                fluid,
                surface_density,
            } => Model::rate(RateLaw {
                surface: SurfaceModel::Boil { surface_density },
                fluid,
                saturation,
            }),
            ModelConfig::Gunn {
                fluid, molar_mass, ..
            } => Model::rate(RateLaw {
                surface: SurfaceModel::Gunn {
                    molar_mass,
                    void_fraction: 1.0,
                },
                fluid,
                saturation,
            }),
        };
        Evaporator {
            model,
            liquid_density: self.species.density,
            variable: self.variable,
        }
    }
}

/// Parses the fix's keywords (the words after the style name). Warnings (the deprecated
/// `liquid_density`, a keyword without effect) are returned for the caller to report.
pub fn parse(sim: &Simulation, a: Args) -> DeckResult<(EvaporationConfig, Vec<Diagnostic>)> {
    let given = collect(a)?;
    let find = |name: &str| given.iter().find(|g| g.name == name);
    let model = match find("evaporation_model") {
        None => ModelName::Simple,
        Some(g) => match a.choice(g.value, "evaporation_model", &["simple", "boil", "Gunn"])? {
            "simple" => ModelName::Simple,
            "boil" => ModelName::Boil,
            _ => ModelName::Gunn,
        },
    };
    for g in &given {
        if !g.models.contains(&model) {
            let users: Vec<&str> = g.models.iter().map(|m| m.as_str()).collect();
            return Err(a.words[g.keyword].error(format!(
                "{} is a keyword of evaporation_model {}, not of {} (the model this fix uses)",
                g.name,
                users.join(" and "),
                model.as_str()
            )));
        }
    }
    let mut warnings = Vec::new();
    let transport = match find("transport") {
        Some(g) => a.yes_no(g.value, "transport")?,
        None => true,
    };
    let variable = match find("variable_properties") {
        Some(g) => brace_list(&a.words[g.value..g.end])?,
        None => VariableProperties::default(),
    };
    let species = liquid(
        sim,
        a,
        find("liquid_species_name"),
        find("liquid_density"),
        &mut warnings,
    )?;
    let coupling_interval = match find("coupling_interval") {
        Some(g) => {
            let n = a.count(g.value, "coupling_interval")?;
            if n == 0 {
                return Err(a.words[g.value].error("coupling_interval must be at least 1 step"));
            }
            Some(n)
        }
        None => None,
    };
    let number = |name: &str, default: f64| -> DeckResult<f64> {
        find(name).map_or(Ok(default), |g| a.positive_f64(g.value, name))
    };
    let model = match model {
        ModelName::Simple => ModelConfig::Simple,
        rate => {
            let model_word = find("evaporation_model").map(|g| &a.words[g.value]);
            needs_si_and_saturation(sim.units, &species, rate, model_word)?;
            let vapour_fraction = match find("fluid_vapour_fraction") {
                None => 0.0,
                Some(g) => {
                    let x = a.f64(g.value, "fluid_vapour_fraction")?;
                    if !(0.0..1.0).contains(&x) {
                        return Err(a.words[g.value].error(format!(
                            "fluid_vapour_fraction is a mole fraction and must be in [0, 1), found {x}"
                        )));
                    }
                    x
                }
            };
            let fluid = Fluid {
                viscosity: number("fluid_viscosity", DEFAULT_VISCOSITY)?,
                pressure: number("fluid_pressure", DEFAULT_PRESSURE)?,
                vapour_fraction,
            };
            if rate == ModelName::Boil {
                ModelConfig::Boil {
                    fluid,
                    surface_density: number("surface_fluid_density", DEFAULT_SURFACE_DENSITY)?,
                }
            } else {
                if let Some(g) = find("fluid_temperature") {
                    warnings.push(a.words[g.keyword].warning(
                        "fluid_temperature has no effect in a run without CFD coupling: the \
                         surface vapour density is evaluated at the particle temperature \
                         (docs/evaporation.md, decision 7)",
                    ));
                }
                let molar_mass = number("liquid_molar_mass", species.molar_mass)?;
                if let (Some(g), Some(_)) = (find("liquid_molar_mass"), find("liquid_species_name"))
                {
                    if molar_mass != species.molar_mass {
                        warnings.push(a.words[g.keyword].warning(format!(
                            "liquid_molar_mass {molar_mass} replaces the molar mass {} of species '{}'",
                            species.molar_mass, species.name
                        )));
                    }
                }
                ModelConfig::Gunn {
                    fluid,
                    fluid_temperature: number("fluid_temperature", DEFAULT_FLUID_TEMPERATURE)?,
                    molar_mass,
                }
            }
        }
    };
    let config = EvaporationConfig {
        transport,
        species,
        variable,
        model,
        coupling_interval,
    };
    Ok((config, warnings))
}

/// One keyword as given: where it and its value stand.
struct Given {
    name: &'static str,
    models: &'static [ModelName],
    /// Index of the keyword word.
    keyword: usize,
    /// Index of its (first) value word.
    value: usize,
    /// One past its last value word.
    end: usize,
}

/// The keywords in the order given, each once, with their value words.
fn collect(a: Args) -> DeckResult<Vec<Given>> {
    let mut given: Vec<Given> = Vec::new();
    let mut i = 0;
    while i < a.len() {
        let w = &a.words[i];
        let Some(&(name, models)) = KEYWORDS.iter().find(|(n, _)| *n == w.as_str()) else {
            return Err(w.error(format!(
                "unknown liquidtransport/evaporation keyword '{}'{}",
                w.text,
                did_you_mean(w.as_str(), KEYWORDS.iter().map(|(n, _)| *n))
            )));
        };
        if let Some(first) = given.iter().find(|g| g.name == name) {
            let line = a.words[first.keyword].loc.col;
            return Err(w.error(format!(
                "keyword {name} is given twice (first at column {line})"
            )));
        }
        a.word(i + 1, &format!("value of {name}"))?;
        let end = if name == "variable_properties" {
            brace_end(a, i + 1)?
        } else {
            i + 2
        };
        given.push(Given {
            name,
            models,
            keyword: i,
            value: i + 1,
            end,
        });
        i = end;
    }
    Ok(given)
}

/// One past the word that closes the brace list opened at word `i`.
fn brace_end(a: Args, i: usize) -> DeckResult<usize> {
    let first = &a.words[i];
    if !first.text.starts_with('{') {
        return Err(first.error(format!(
            "expected a brace list for variable_properties ({{}}, {{mass}}, {{size}} or \
             {{mass,size}}), found '{}'",
            first.text
        )));
    }
    (i..a.len())
        .find(|&k| a.words[k].text.ends_with('}'))
        .map(|k| k + 1)
        .ok_or_else(|| first.error("the brace list of variable_properties is not closed with '}'"))
}

/// `{}`, `{mass}`, `{size}`, `{mass,size}` (also with spaces, in either order).
fn brace_list(words: &[Word]) -> DeckResult<VariableProperties> {
    let joined: String = words
        .iter()
        .map(|w| w.text.as_str())
        .collect::<Vec<_>>()
        .join(" ");
    let inner = joined.trim_start_matches('{').trim_end_matches('}');
    let mut v = VariableProperties::default();
    for item in inner.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let flag = match item {
            "mass" => &mut v.mass,
            "size" => &mut v.size,
            other => {
                return Err(words[0].error(format!(
                    "unknown variable property '{other}': expected mass or size{}",
                    did_you_mean(other, ["mass", "size"])
                )))
            }
        };
        if *flag {
            return Err(words[0].error(format!("variable property {item} is listed twice")));
        }
        *flag = true;
    }
    Ok(v)
}

/// The liquid from `liquid_species_name` or the deprecated `liquid_density`.
fn liquid(
    sim: &Simulation,
    a: Args,
    name: Option<&Given>,
    density: Option<&Given>,
    warnings: &mut Vec<Diagnostic>,
) -> DeckResult<LiquidSpecies> {
    match (name, density) {
        (Some(_), Some(d)) => Err(a.words[d.keyword].error(
            "liquid_density and liquid_species_name both set the liquid; give only \
             liquid_species_name (liquid_density is deprecated)",
        )),
        (Some(n), None) => {
            let word = &a.words[n.value];
            sim.liquid_species.get(word.as_str(), sim.units).ok_or_else(|| {
                word.error(format!(
                    "unknown liquid species '{}'{}",
                    word.text,
                    did_you_mean(word.as_str(), sim.liquid_species.names())
                ))
                .hint("define it first with: liquid_species NAME density RHO molar_mass M [antoine A B C]")
            })
        }
        (None, Some(d)) => {
            let rho = a.positive_f64(d.value, "liquid_density")?;
            warnings.push(a.words[d.keyword].warning(
                "liquid_density is deprecated: define the liquid with 'liquid_species NAME \
                 density RHO molar_mass M' and name it with liquid_species_name (this run uses \
                 water's other constants)",
            ));
            Ok(LiquidSpecies {
                density: rho,
                ..species::water(sim.units)
            })
        }
        (None, None) => Ok(sim
            .liquid_species
            .get("water", sim.units)
            .unwrap_or_else(|| species::water(sim.units))),
    }
}

/// The rate models' correlations are in SI units and need a saturation pressure law.
fn needs_si_and_saturation(
    units: Units,
    species: &LiquidSpecies,
    model: ModelName,
    at: Option<&Word>,
) -> DeckResult<()> {
    let place = |d: Diagnostic| match at {
        Some(w) => d.at(w.loc, w.width),
        None => d,
    };
    if units != Units::Si {
        return Err(place(Diagnostic::error(format!(
            "evaporation_model {} needs 'units si': its diffusion coefficient and saturation \
             pressures are SI correlations",
            model.as_str()
        ))));
    }
    if species.saturation.is_none() {
        return Err(place(Diagnostic::error(format!(
            "evaporation_model {} needs the saturation pressure of species '{}', which has none",
            model.as_str(),
            species.name
        )))
        .hint(format!(
            "give its Antoine coefficients: liquid_species {} density {} molar_mass {} antoine A B C",
            species.name, species.density, species.molar_mass
        )));
    }
    Ok(())
}
