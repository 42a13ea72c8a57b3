//! Parsing of the fix's keywords: defaults, every keyword, and the errors a user sees.

use super::config::{parse, EvaporationConfig, ModelConfig};
use super::film::VariableProperties;
use crate::contact::spec::tests::words;
use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::engine::{Simulation, Units};

fn parse_line(sim: &Simulation, line: &str) -> DeckResult<(EvaporationConfig, Vec<Diagnostic>)> {
    let (command, ws) = words(line);
    parse(
        sim,
        Args {
            command: &command,
            words: &ws,
        },
    )
}

fn error(line: &str) -> Diagnostic {
    parse_line(&Simulation::default(), line).unwrap_err()
}

#[test]
fn defaults_of_the_specification() {
    let (c, warnings) = parse_line(&Simulation::default(), "").unwrap();
    assert!(c.transport);
    assert_eq!(c.species.name, "water");
    assert_eq!(c.variable, VariableProperties::default());
    assert_eq!(c.model, ModelConfig::Simple);
    assert_eq!(c.coupling_interval, None);
    assert!(warnings.is_empty());
    let (c, _) = parse_line(&Simulation::default(), "evaporation_model Gunn").unwrap();
    let ModelConfig::Gunn {
        fluid,
        fluid_temperature,
        molar_mass,
    } = c.model
    else {
        panic!("{:?}", c.model)
    };
    assert_eq!(
        (fluid.viscosity, fluid.pressure, fluid.vapour_fraction),
        (1.5e-5, 101325.0, 0.0)
    );
    assert_eq!((fluid_temperature, molar_mass), (303.0, 0.01801528));
    let (c, _) = parse_line(&Simulation::default(), "evaporation_model boil").unwrap();
    assert!(matches!(c.model, ModelConfig::Boil { surface_density, .. } if surface_density == 1.0));
}

/// The specification's example line, and every keyword of each model.
#[test]
fn every_keyword() {
    let mut sim = Simulation::default();
    sim.liquid_species
        .define(crate::evaporation::species::LiquidSpecies {
            name: "liquid".into(),
            density: 800.0,
            molar_mass: 0.046,
            saturation: None,
        });
    let (c, _) = parse_line(
        &sim,
        "transport no liquid_species_name liquid variable_properties {mass,size}",
    )
    .unwrap();
    assert!(!c.transport);
    assert_eq!(c.species.density, 800.0);
    assert_eq!(
        c.variable,
        VariableProperties {
            mass: true,
            size: true
        }
    );
    let (c, w) = parse_line(
        &sim,
        "evaporation_model boil fluid_viscosity 1e-5 fluid_pressure 2e5 fluid_vapour_fraction 0.01 \
         surface_fluid_density 0.05 variable_properties { size } coupling_interval 100",
    )
    .unwrap();
    assert!(w.is_empty());
    assert_eq!(
        c.variable,
        VariableProperties {
            mass: false,
            size: true
        }
    );
    assert_eq!(c.coupling_interval, Some(100));
    let ModelConfig::Boil {
        fluid,
        surface_density,
    } = c.model
    else {
        panic!()
    };
    assert_eq!(
        (fluid.viscosity, fluid.pressure, fluid.vapour_fraction),
        (1e-5, 2e5, 0.01)
    );
    assert_eq!(surface_density, 0.05);
    let (c, w) = parse_line(
        &Simulation::default(),
        "evaporation_model Gunn fluid_temperature 350 liquid_molar_mass 0.02 variable_properties {}",
    )
    .unwrap();
    assert!(
        matches!(c.model, ModelConfig::Gunn { fluid_temperature, molar_mass, .. }
        if fluid_temperature == 350.0 && molar_mass == 0.02)
    );
    assert_eq!(w.len(), 1);
    assert!(w[0].message.contains("fluid_temperature has no effect"));
}

/// A keyword of another model names the models that use it, at the keyword.
#[test]
fn keyword_of_another_model() {
    let d = error("fluid_pressure 1e5");
    assert_eq!(
        d.message,
        "fluid_pressure is a keyword of evaporation_model boil and Gunn, not of simple (the model \
         this fix uses)"
    );
    assert_eq!(d.loc.unwrap().col, 1);
    let d = error("evaporation_model Gunn surface_fluid_density 0.1");
    assert!(d
        .message
        .starts_with("surface_fluid_density is a keyword of evaporation_model boil,"));
    assert_eq!(d.loc.unwrap().col, 24);
    let d = error("liquid_molar_mass 0.02 evaporation_model boil");
    assert!(
        d.message.contains("of evaporation_model Gunn, not of boil"),
        "{}",
        d.message
    );
}

#[test]
fn errors_are_located_and_suggest() {
    let d = error("evaporation_modle simple");
    assert!(
        d.message.contains("did you mean 'evaporation_model'"),
        "{}",
        d.message
    );
    let d = error("evaporation_model gunn");
    assert!(d.message.contains("did you mean 'Gunn'"), "{}", d.message);
    assert_eq!(d.loc.unwrap().col, 19);
    let d = error("liquid_species_name watr");
    assert!(d
        .message
        .contains("unknown liquid species 'watr' (did you mean 'water'?)"));
    assert!(d.hint.unwrap().contains("liquid_species NAME density"));
    assert!(error("variable_properties {mas}")
        .message
        .contains("did you mean 'mass'"));
    assert!(error("variable_properties mass")
        .message
        .contains("expected a brace list"));
    assert!(error("variable_properties {mass")
        .message
        .contains("not closed"));
    assert!(error("variable_properties {mass,mass}")
        .message
        .contains("listed twice"));
    assert!(error("transport no transport yes")
        .message
        .contains("given twice"));
    assert!(error("transport")
        .message
        .contains("missing value of transport"));
    assert!(error("coupling_interval 0").message.contains("at least 1"));
    let d = error("evaporation_model boil fluid_vapour_fraction 1");
    assert!(d.message.contains("[0, 1)"), "{}", d.message);
    assert!(error("evaporation_model Gunn fluid_pressure -1")
        .message
        .contains("must be positive"));
    let d = error("liquid_density 1000 liquid_species_name water");
    assert!(d.message.contains("both set the liquid"));
}

/// The deprecated liquid_density runs water's physics with that density, with a warning that
/// points to liquid_species_name.
#[test]
fn deprecated_liquid_density() {
    let (c, w) = parse_line(
        &Simulation::default(),
        "liquid_density 990 evaporation_model Gunn",
    )
    .unwrap();
    assert_eq!(c.species.density, 990.0);
    assert_eq!(c.species.molar_mass, 0.01801528);
    assert_eq!(w.len(), 1);
    assert!(w[0].message.contains("deprecated") && w[0].message.contains("liquid_species_name"));
    assert_eq!(w[0].loc.unwrap().col, 1);
}

/// The rate models need SI and a saturation law; simple does not.
#[test]
fn rate_models_need_si_and_a_saturation_law() {
    let mut sim = Simulation::default();
    sim.units = Units::Cgs;
    assert!(parse_line(&sim, "").is_ok());
    let d = parse_line(&sim, "evaporation_model boil").unwrap_err();
    assert!(d.message.contains("needs 'units si'"));
    let mut sim = Simulation::default();
    sim.liquid_species
        .define(crate::evaporation::species::LiquidSpecies {
            name: "oil".into(),
            density: 900.0,
            molar_mass: 0.3,
            saturation: None,
        });
    assert!(parse_line(&sim, "liquid_species_name oil").is_ok());
    let d = parse_line(&sim, "liquid_species_name oil evaporation_model Gunn").unwrap_err();
    assert!(d.message.contains("saturation pressure of species 'oil'"));
    assert!(d.hint.unwrap().contains("antoine A B C"));
}
