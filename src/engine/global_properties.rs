//! Material and model constants defined by `fix ID group property/global NAME STYLE ...`
//! (fix_property.html): scalars, vectors, per-atom-type vectors and per-type-pair matrices.

use indexmap::IndexMap;

/// The value of one global property in the form the deck gave it.
#[derive(Clone, Debug, PartialEq)]
pub enum GlobalValue {
    /// `scalar v`.
    Scalar(f64),
    /// `vector v1 v2 ...`.
    Vector(Vec<f64>),
    /// `peratomtype v1 ... vN` (also `atomtype`): one value per atom type, index 0 = type 1.
    PerType(Vec<f64>),
    /// `peratomtypepair N v11 v12 ... vNN` (also `atomtypepair`): symmetric N x N, row-major.
    PerTypePair {
        /// N.
        n: usize,
        /// N*N values, row-major.
        values: Vec<f64>,
    },
    /// `matrix NCOLS v...`: row-major with the given number of columns.
    Matrix {
        /// Number of columns.
        cols: usize,
        /// The values.
        values: Vec<f64>,
    },
}

/// One defined property and the fix that defined it.
#[derive(Clone, Debug, PartialEq)]
pub struct GlobalProperty {
    /// The property/global fix's ID.
    pub fix_id: String,
    /// Its value.
    pub value: GlobalValue,
}

/// All global properties by name (`youngsModulus`, `coefficientRestitution`, ...).
#[derive(Clone, Debug, Default)]
pub struct GlobalProperties {
    table: IndexMap<String, GlobalProperty>,
}

/// Why a property needed by a model is missing or unusable; renders as a sentence that names
/// the property and the `fix property/global` line that would define it.
#[derive(Clone, Debug, PartialEq)]
pub struct PropertyError {
    /// What is wrong.
    pub message: String,
    /// A deck line that would fix it.
    pub example: String,
}

impl std::fmt::Display for PropertyError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}; define it with: {}", self.message, self.example)
    }
}

impl GlobalProperties {
    /// Defines (or redefines) a property.
    pub fn set(&mut self, name: &str, property: GlobalProperty) {
        self.table.insert(name.to_string(), property);
    }

    /// Every property with its name, in definition order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &GlobalProperty)> {
        self.table.iter().map(|(k, v)| (k.as_str(), v))
    }

    /// The property `name`, if defined.
    pub fn get(&self, name: &str) -> Option<&GlobalProperty> {
        self.table.get(name)
    }

    /// Removes every property defined by fix `fix_id` (on `unfix`).
    pub fn remove_fix(&mut self, fix_id: &str) {
        self.table.retain(|_, p| p.fix_id != fix_id);
    }

    /// A scalar property (`scalar` style; a one-value vector also counts).
    pub fn scalar(&self, name: &str, needed_by: &str) -> Result<f64, PropertyError> {
        match self.get(name).map(|p| &p.value) {
            Some(GlobalValue::Scalar(v)) => Ok(*v),
            Some(GlobalValue::Vector(v)) if v.len() == 1 => Ok(v[0]),
            Some(_) => Err(wrong_style(name, "scalar", needed_by, "scalar 1.0")),
            None => Err(missing(name, needed_by, "scalar 1.0")),
        }
    }

    /// A per-atom-type property with one value for each of `ntypes` types.
    pub fn per_type(
        &self,
        name: &str,
        ntypes: usize,
        needed_by: &str,
    ) -> Result<&[f64], PropertyError> {
        let example = format!("peratomtype{}", " 1.0".repeat(ntypes));
        match self.get(name).map(|p| &p.value) {
            Some(GlobalValue::PerType(v)) if v.len() >= ntypes => Ok(v),
            Some(GlobalValue::PerType(v)) => Err(PropertyError {
                message: format!(
                    "{name} has {} value(s) but the simulation has {ntypes} atom types ({needed_by})",
                    v.len()
                ),
                example: format!("fix ID all property/global {name} {example}"),
            }),
            Some(_) => Err(wrong_style(name, "peratomtype", needed_by, &example)),
            None => Err(missing(name, needed_by, &example)),
        }
    }

    /// A per-type-pair property as an `ntypes x ntypes` row-major matrix.
    pub fn per_type_pair(
        &self,
        name: &str,
        ntypes: usize,
        needed_by: &str,
    ) -> Result<&[f64], PropertyError> {
        let example = format!("peratomtypepair {ntypes}{}", " 1.0".repeat(ntypes * ntypes));
        match self.get(name).map(|p| &p.value) {
            Some(GlobalValue::PerTypePair { n, values }) if *n == ntypes => Ok(values),
            Some(GlobalValue::PerTypePair { n, .. }) => Err(PropertyError {
                message: format!(
                    "{name} is a {n}x{n} matrix but the simulation has {ntypes} atom types ({needed_by})"
                ),
                example: format!("fix ID all property/global {name} {example}"),
            }),
            Some(_) => Err(wrong_style(name, "peratomtypepair", needed_by, &example)),
            None => Err(missing(name, needed_by, &example)),
        }
    }
}

fn missing(name: &str, needed_by: &str, example: &str) -> PropertyError {
    PropertyError {
        message: format!("{needed_by} needs the global property {name}, which is not defined"),
        example: format!("fix ID all property/global {name} {example}"),
    }
}

fn wrong_style(name: &str, style: &str, needed_by: &str, example: &str) -> PropertyError {
    PropertyError {
        message: format!(
            "{needed_by} needs {name} as {style}, but it was defined in another style"
        ),
        example: format!("fix ID all property/global {name} {example}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn defined(name: &str, value: GlobalValue) -> GlobalProperties {
        let mut p = GlobalProperties::default();
        p.set(
            name,
            GlobalProperty {
                fix_id: "m1".into(),
                value,
            },
        );
        p
    }

    #[test]
    fn lookups_check_style_and_size() {
        let p = defined("youngsModulus", GlobalValue::PerType(vec![5e6, 2e7]));
        assert_eq!(p.per_type("youngsModulus", 2, "hertz").unwrap(), [5e6, 2e7]);
        assert!(p.per_type("youngsModulus", 3, "hertz").is_err());
        let err = p.scalar("youngsModulus", "hertz").unwrap_err();
        assert!(err.message.contains("as scalar"));
        let err = p
            .per_type_pair("coefficientFriction", 2, "tangential history")
            .unwrap_err();
        assert_eq!(
            err.to_string(),
            "tangential history needs the global property coefficientFriction, which is not \
             defined; define it with: fix ID all property/global coefficientFriction \
             peratomtypepair 2 1.0 1.0 1.0 1.0"
        );
    }
}
