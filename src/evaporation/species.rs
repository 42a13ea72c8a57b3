//! Liquid species: what `liquid_species_name` of `fix liquidtransport/evaporation` names
//! (the specification's composition_properties framework, reduced to what evaporation
//! needs). Defined with the `liquid_species` command (src/commands/liquid_species.rs,
//! docs/evaporation.md); `water` is always defined.

use super::saturation::SaturationLaw;
use crate::engine::Units;
use indexmap::IndexMap;

/// Molar mass of water (kg/mol), the specification's default liquid_molar_mass.
pub const WATER_MOLAR_MASS_SI: f64 = 0.01801528;
/// Density of liquid water (kg/m^3) of the built-in species: the conventional round value
/// (998.2 at 20 degC, 958.4 at 100 degC; define `water` for another value).
pub const WATER_DENSITY_SI: f64 = 1000.0;

/// One liquid that particles may carry and evaporate.
#[derive(Clone, Debug, PartialEq)]
pub struct LiquidSpecies {
    /// Its name in the deck.
    pub name: String,
    /// Density of the liquid (mass/length^3).
    pub density: f64,
    /// Molar mass (mass/mole).
    pub molar_mass: f64,
    /// Saturation pressure law; `None` if the deck gave none (then only `simple` can use it).
    pub saturation: Option<SaturationLaw>,
}

/// The built-in water in the deck's units (si: kg/m^3, kg/mol; cgs: g/cm^3, g/mol), with
/// the IAPWS-IF97 saturation pressure.
pub fn water(units: Units) -> LiquidSpecies {
    let (density, molar_mass) = match units {
        Units::Si => (WATER_DENSITY_SI, WATER_MOLAR_MASS_SI),
        Units::Cgs => (WATER_DENSITY_SI * 1e-3, WATER_MOLAR_MASS_SI * 1e3),
    };
    LiquidSpecies {
        name: "water".into(),
        density,
        molar_mass,
        saturation: Some(SaturationLaw::Water),
    }
}

/// The species a deck defined, by name.
#[derive(Clone, Debug, Default)]
pub struct SpeciesTable {
    defined: IndexMap<String, LiquidSpecies>,
}

impl SpeciesTable {
    /// Defines (or redefines) a species.
    pub fn define(&mut self, species: LiquidSpecies) {
        self.defined.insert(species.name.clone(), species);
    }

    /// The species `name`: a defined one, or the built-in water.
    pub fn get(&self, name: &str, units: Units) -> Option<LiquidSpecies> {
        match self.defined.get(name) {
            Some(s) => Some(s.clone()),
            None if name == "water" => Some(water(units)),
            None => None,
        }
    }

    /// Every name [`SpeciesTable::get`] resolves.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        std::iter::once("water").chain(
            self.defined
                .keys()
                .map(String::as_str)
                .filter(|n| *n != "water"),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn water_is_built_in_and_can_be_redefined() {
        let mut t = SpeciesTable::default();
        assert_eq!(t.get("water", Units::Si).unwrap().density, 1000.0);
        assert_eq!(t.get("water", Units::Cgs).unwrap().molar_mass, 18.01528);
        assert!(t.get("ethanol", Units::Si).is_none());
        t.define(LiquidSpecies {
            name: "water".into(),
            density: 998.2,
            molar_mass: WATER_MOLAR_MASS_SI,
            saturation: Some(SaturationLaw::Water),
        });
        assert_eq!(t.get("water", Units::Si).unwrap().density, 998.2);
        assert_eq!(t.names().collect::<Vec<_>>(), ["water"]);
    }
}
