//! `liquid_species NAME density RHO molar_mass M [antoine A B C]`: defines a liquid that
//! particles carry, for `liquid_species_name` of `fix liquidtransport/evaporation`
//! (docs/evaporation.md). The built-in `water` (1000 kg/m^3, 0.01801528 kg/mol, IAPWS-IF97)
//! may be redefined; a `water` without Antoine coefficients keeps IAPWS-IF97.

use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::deck::suggest::did_you_mean;
use crate::evaporation::saturation::SaturationLaw;
use crate::evaporation::species::LiquidSpecies;
use crate::session::Session;

/// The expected form.
pub const USAGE: &str =
    "liquid_species NAME density RHO molar_mass M [antoine A B C]  (Antoine: log10(p/bar) = A - B/(T/K + C))";

const KEYWORDS: [&str; 3] = ["density", "molar_mass", "antoine"];

/// Parses and records the species.
pub fn liquid_species(s: &mut Session, a: Args) -> DeckResult<()> {
    let name = a.word(0, "species name")?;
    super::modify::check_id(name, "liquid species")?;
    let mut density = None;
    let mut molar_mass = None;
    let mut antoine = None;
    let mut i = 1;
    while i < a.len() {
        let w = &a.words[i];
        let Some(keyword) = KEYWORDS.iter().find(|k| **k == w.as_str()) else {
            return Err(w.error(format!(
                "unknown liquid_species keyword '{}'{}",
                w.text,
                did_you_mean(w.as_str(), KEYWORDS)
            )));
        };
        let seen = match *keyword {
            "density" => density.replace(a.positive_f64(i + 1, "density")?),
            "molar_mass" => molar_mass.replace(a.positive_f64(i + 1, "molar_mass")?),
            _ => {
                let coefficient_a = a.f64(i + 1, "Antoine A")?;
                let b = a.f64(i + 2, "Antoine B")?;
                let c = a.f64(i + 3, "Antoine C")?;
                if b <= 0.0 {
                    return Err(a.words[i + 2].error(format!(
                        "Antoine B must be positive (the pressure rises with temperature), found {b}"
                    )));
                }
                let law = SaturationLaw::Antoine {
                    a: coefficient_a,
                    b,
                    c,
                };
                antoine.replace(law).map(|_| 0.0)
            }
        };
        if seen.is_some() {
            return Err(w.error(format!("keyword {keyword} is given twice")));
        }
        i += if *keyword == "antoine" { 4 } else { 2 };
    }
    let missing = |what: &str| {
        let (loc, width) = a.end_loc();
        crate::deck::diagnostic::Diagnostic::error(format!(
            "liquid species '{}' needs its {what}",
            name.text
        ))
        .at(loc, width)
    };
    let density = density.ok_or_else(|| missing("density (density RHO, mass/length^3)"))?;
    let molar_mass = molar_mass.ok_or_else(|| missing("molar mass (molar_mass M, mass/mole)"))?;
    let saturation = antoine.or((name.text == "water").then_some(SaturationLaw::Water));
    s.sim.liquid_species.define(LiquidSpecies {
        name: name.text.clone(),
        density,
        molar_mass,
        saturation,
    });
    Ok(())
}
