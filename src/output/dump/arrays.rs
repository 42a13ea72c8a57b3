//! The arrays of a point-data dump (custom/vtk, hdf5): dump columns grouped into named
//! scalars and 3-vectors, in LIGGGHTS's custom/vtk order: `id`, `type`, `mass`, the
//! unwrapped position (`xu yu zu` together form the 3-vector LIGGGHTS calls `unknown`), the
//! image counts (`ix iy iz`: int 3-vector `i`), `v` (`vx vy vz`), `f`, `radius`, `diameter`,
//! `omega`, `tq`, `density`, then the `c_`, `f_` and `v_` columns in the order given (named
//! as written, but `v_NAME` as `NAME`; duplicates dropped). A vector whose three components
//! are not all named is written as scalars (`vx`, `fz`, ...). `x`, `y`, `z` give no array
//! (they are the points).

use super::columns::{Attribute, Column, Source};

/// One array: its name, number type and the columns of its components.
#[derive(Clone, Debug, PartialEq)]
pub struct Array {
    /// The name (`id`, `v`, `f_Temp[0]`, a variable's name).
    pub name: String,
    /// Whether the values are integers.
    pub integer: bool,
    /// The columns of its components, in x, y, z order for vectors.
    pub components: Vec<usize>,
}

/// The vector attributes in LIGGGHTS's array order: the constructor of the component
/// attribute, the vector's name, its scalar names, whether it is integer.
type VectorGroup = (
    fn(usize) -> Attribute,
    &'static str,
    [&'static str; 3],
    bool,
);

const VECTORS_BEFORE_RADIUS: &[VectorGroup] = &[
    (Attribute::Unwrapped, "unknown", ["xu", "yu", "zu"], false),
    (Attribute::Image, "i", ["ix", "iy", "iz"], true),
    (Attribute::V, "v", ["vx", "vy", "vz"], false),
    (Attribute::F, "f", ["fx", "fy", "fz"], false),
];

const VECTORS_AFTER_RADIUS: &[VectorGroup] = &[
    (
        Attribute::Omega,
        "omega",
        ["omegax", "omegay", "omegaz"],
        false,
    ),
    (Attribute::Torque, "tq", ["tqx", "tqy", "tqz"], false),
];

/// Groups the columns into arrays in LIGGGHTS's order.
pub fn plan(columns: &[Column]) -> Vec<Array> {
    let find = |a: Attribute| {
        columns
            .iter()
            .position(|c| c.source == Source::Attribute(a))
    };
    let mut arrays = Vec::new();
    let scalar = |arrays: &mut Vec<Array>, a: Attribute, name: &str, integer: bool| {
        if let Some(k) = find(a) {
            arrays.push(Array {
                name: name.to_string(),
                integer,
                components: vec![k],
            });
        }
    };
    let vectors = |arrays: &mut Vec<Array>, groups: &[VectorGroup]| {
        for (make, name, scalars, integer) in groups {
            let found: Vec<Option<usize>> = (0..3).map(|d| find(make(d))).collect();
            if found.iter().all(Option::is_some) {
                arrays.push(Array {
                    name: name.to_string(),
                    integer: *integer,
                    components: found.into_iter().flatten().collect(),
                });
            } else {
                for (d, k) in found.into_iter().enumerate() {
                    if let Some(k) = k {
                        arrays.push(Array {
                            name: scalars[d].to_string(),
                            integer: *integer,
                            components: vec![k],
                        });
                    }
                }
            }
        }
    };
    scalar(&mut arrays, Attribute::Id, "id", true);
    scalar(&mut arrays, Attribute::Type, "type", true);
    scalar(&mut arrays, Attribute::Mass, "mass", false);
    vectors(&mut arrays, VECTORS_BEFORE_RADIUS);
    scalar(&mut arrays, Attribute::Radius, "radius", false);
    scalar(&mut arrays, Attribute::Diameter, "diameter", false);
    vectors(&mut arrays, VECTORS_AFTER_RADIUS);
    scalar(&mut arrays, Attribute::Density, "density", false);
    for (k, c) in columns.iter().enumerate() {
        let name = match &c.source {
            Source::Attribute(_) => continue,
            Source::Variable(v) => v.clone(),
            Source::Compute(..) | Source::Fix(..) => c.name().to_string(),
        };
        if columns[..k].iter().all(|p| p.name() != c.name()) {
            arrays.push(Array {
                name,
                integer: false,
                components: vec![k],
            });
        }
    }
    arrays
}
