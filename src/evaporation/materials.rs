//! The material properties evaporation needs for every atom type (specification: "the
//! following additional properties must be defined for all materials"), given as LIGGGHTS
//! gives every material property: `fix ID all property/global NAME peratomtype v1 v2 ...`.

use crate::engine::global_properties::{GlobalProperties, GlobalValue};
use crate::engine::Units;

/// The evaporation constants of one material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// `latentHeat` L: heat of evaporation (energy/mass), > 0.
    pub latent_heat: f64,
    /// `tempEvaporate`: the evaporation temperature of `simple`, the highest temperature of
    /// a wet particle in `boil` and `Gunn` (temperature), > 0.
    pub temp_evaporate: f64,
    /// `liquidHeatCapacity`: specific heat of the liquid (energy/(mass temperature)), > 0
    /// (decision 12).
    pub liquid_heat_capacity: f64,
}

/// The property names, with water's value in SI and cgs for the example line of an error.
const PROPERTIES: [(&str, f64, f64); 3] = [
    ("latentHeat", 2.257e6, 2.257e10),
    ("tempEvaporate", 373.15, 373.15),
    ("liquidHeatCapacity", 4186.0, 4.186e7),
];

/// The constants of materials 1..=ntypes, or an error naming the property, the material and
/// the line that would define it.
pub fn materials(
    properties: &GlobalProperties,
    ntypes: usize,
    units: Units,
) -> Result<Vec<Material>, String> {
    let mut columns = Vec::new();
    for (name, si, cgs) in PROPERTIES {
        let example = match units {
            Units::Si => si,
            Units::Cgs => cgs,
        };
        let line = format!(
            "fix ID all property/global {name} peratomtype{}",
            format!(" {example}").repeat(ntypes)
        );
        let values = match properties.get(name).map(|p| &p.value) {
            None => {
                return Err(format!(
                    "evaporation needs {name} for every material, but it is not defined \
                     (material 1 has none); define it with: {line}"
                ))
            }
            Some(GlobalValue::PerType(v)) => v,
            Some(_) => {
                return Err(format!(
                    "evaporation needs {name} as peratomtype (one value per material), but it \
                     was defined in another style; define it with: {line}"
                ))
            }
        };
        if values.len() < ntypes {
            return Err(format!(
                "evaporation needs {name} for every material, but material {} has none ({} \
                 value(s) for {ntypes} materials); define it with: {line}",
                values.len() + 1,
                values.len()
            ));
        }
        if let Some(k) = values[..ntypes]
            .iter()
            .position(|v| v.is_nan() || *v <= 0.0)
        {
            return Err(format!(
                "{name} of material {} must be positive, found {}",
                k + 1,
                values[k]
            ));
        }
        columns.push(values);
    }
    Ok((0..ntypes)
        .map(|k| Material {
            latent_heat: columns[0][k],
            temp_evaporate: columns[1][k],
            liquid_heat_capacity: columns[2][k],
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::global_properties::GlobalProperty;

    fn define(p: &mut GlobalProperties, name: &str, value: GlobalValue) {
        p.set(
            name,
            GlobalProperty {
                fix_id: "m".into(),
                value,
            },
        );
    }

    #[test]
    fn every_material_needs_all_three() {
        let mut p = GlobalProperties::default();
        let err = materials(&p, 2, Units::Si).unwrap_err();
        assert!(
            err.contains("latentHeat") && err.contains("material 1"),
            "{err}"
        );
        assert!(err.ends_with("fix ID all property/global latentHeat peratomtype 2257000 2257000"));
        define(
            &mut p,
            "latentHeat",
            GlobalValue::PerType(vec![2.257e6, 2.257e6]),
        );
        define(&mut p, "tempEvaporate", GlobalValue::PerType(vec![373.15]));
        let err = materials(&p, 2, Units::Si).unwrap_err();
        assert!(
            err.contains("tempEvaporate") && err.contains("material 2 has none"),
            "{err}"
        );
        define(&mut p, "tempEvaporate", GlobalValue::Scalar(373.15));
        let err = materials(&p, 2, Units::Si).unwrap_err();
        assert!(err.contains("as peratomtype"), "{err}");
        define(
            &mut p,
            "tempEvaporate",
            GlobalValue::PerType(vec![373.15, 350.0]),
        );
        define(
            &mut p,
            "liquidHeatCapacity",
            GlobalValue::PerType(vec![4186.0, 0.0]),
        );
        let err = materials(&p, 2, Units::Si).unwrap_err();
        assert!(
            err.contains("liquidHeatCapacity of material 2 must be positive"),
            "{err}"
        );
        define(
            &mut p,
            "liquidHeatCapacity",
            GlobalValue::PerType(vec![4186.0, 2400.0]),
        );
        let m = materials(&p, 2, Units::Si).unwrap();
        assert_eq!(m[1].temp_evaporate, 350.0);
        assert_eq!(m[1].liquid_heat_capacity, 2400.0);
    }
}
