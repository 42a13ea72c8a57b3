//! The physical units of dumped quantities, written beside the values by self-describing
//! formats (the `units` attribute of every HDF5 dataset). `units si` and `units cgs` are the
//! unit systems wetdem runs in; LIGGGHTS's manual pages give each quantity's dimension.

use super::columns::{Attribute, Source};
use crate::engine::Units;

/// The unit of a column's values, or `"unknown"` for computes, variables and properties
/// wetdem does not know the dimension of.
pub fn unit(source: &Source, units: Units) -> &'static str {
    match source {
        Source::Attribute(a) => attribute(*a, units),
        Source::Fix(name, _) => property(name, units),
        Source::Compute(..) | Source::Variable(_) => "unknown",
    }
}

/// The unit of a particle attribute.
fn attribute(a: Attribute, units: Units) -> &'static str {
    let si = units == Units::Si;
    match a {
        Attribute::Id | Attribute::Type | Attribute::Image(_) => "1",
        Attribute::X(_) | Attribute::Unwrapped(_) | Attribute::Radius | Attribute::Diameter => {
            pick(si, "m", "cm")
        }
        Attribute::V(_) => pick(si, "m/s", "cm/s"),
        Attribute::F(_) => pick(si, "N", "dyne"),
        Attribute::Omega(_) => "rad/s",
        Attribute::Torque(_) => pick(si, "N m", "dyne cm"),
        Attribute::Mass => pick(si, "kg", "g"),
        Attribute::Density => pick(si, "kg/m^3", "g/cm^3"),
    }
}

/// The unit of a per-particle property (`f_NAME`): heat (fix heat/gran: Temp, heatFlux,
/// heatSource, directionalHeatFlux) and liquid (surfaceLiquidContent in volume % of the solid
/// volume, its flux and source per time, evaporatedMassAccumulated).
fn property(name: &str, units: Units) -> &'static str {
    let si = units == Units::Si;
    match name {
        "Temp" => "K",
        "heatFlux" | "heatSource" | "directionalHeatFlux" => pick(si, "W", "erg/s"),
        "surfaceLiquidContent" => "% of solid volume",
        "liquidFlux" | "liquidSource" => "% of solid volume/s",
        "evaporatedMassAccumulated" => pick(si, "kg", "g"),
        _ => "unknown",
    }
}

fn pick(si: bool, si_unit: &'static str, cgs_unit: &'static str) -> &'static str {
    if si {
        si_unit
    } else {
        cgs_unit
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_follow_the_unit_system() {
        let v = Source::Attribute(Attribute::V(0));
        assert_eq!(unit(&v, Units::Si), "m/s");
        assert_eq!(unit(&v, Units::Cgs), "cm/s");
        let t = Source::Fix("Temp".into(), Some(0));
        assert_eq!(unit(&t, Units::Cgs), "K");
        assert_eq!(unit(&Source::Variable("e".into()), Units::Si), "unknown");
    }
}
