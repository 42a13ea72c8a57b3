//! Per-type-pair material tables, built once per model from the `fix property/global`
//! values, with LIGGGHTS's combination formulas, operation order and sanity checks
//! (docs/dev/liggghts-behaviour.md sections 1.1, 2, 6; LIGGGHTS `global_properties.cpp`).
//!
//! Every table is an `ntypes x ntypes` row-major matrix indexed by 0-based atom types; a
//! contact looks values up by its pair index `itype * ntypes + jtype` (walls: `jtype` is the
//! wall's material type). All quantities are in the deck's unit system (SI: Pa, m/s, J/m^3).

use crate::engine::global_properties::{GlobalProperties, GlobalValue};

/// `sqrt(5/6)` as the literal LIGGGHTS uses (`sqrtFiveOverSix`), dimensionless
/// (doc section 1.2).
pub const SQRT_FIVE_OVER_SIX: f64 =
    0.912_870_929_175_276_855_761_616_304_668_003_556_587_907_824_996_638_75;

/// An `ntypes x ntypes` table of one per-type-pair quantity (row-major, 0-based types).
#[derive(Clone, Debug, PartialEq)]
pub struct PairTable {
    ntypes: usize,
    values: Vec<f64>,
}

impl PairTable {
    /// A table whose entry `(a, b)` (0-based types) is `f(a, b)`, evaluated row by row.
    pub fn from_fn(ntypes: usize, mut f: impl FnMut(usize, usize) -> f64) -> Self {
        let mut values = Vec::with_capacity(ntypes * ntypes);
        for a in 0..ntypes {
            for b in 0..ntypes {
                values.push(f(a, b));
            }
        }
        PairTable { ntypes, values }
    }

    /// A table with every entry equal to `value`.
    pub fn constant(ntypes: usize, value: f64) -> Self {
        PairTable::from_fn(ntypes, |_, _| value)
    }

    /// Number of atom types.
    pub fn ntypes(&self) -> usize {
        self.ntypes
    }

    /// The pair index of 0-based types `a`, `b`: `a * ntypes + b`.
    pub fn index(&self, a: usize, b: usize) -> usize {
        a * self.ntypes + b
    }

    /// The value at pair index `tp` (see [`PairTable::index`]).
    #[inline(always)]
    pub fn at(&self, tp: usize) -> f64 {
        self.values[tp]
    }

    /// The value for 0-based types `a`, `b`.
    pub fn get(&self, a: usize, b: usize) -> f64 {
        self.values[self.index(a, b)]
    }

    /// A new table with `f` applied to every entry.
    pub fn map(&self, f: impl Fn(f64) -> f64) -> PairTable {
        PairTable {
            ntypes: self.ntypes,
            values: self.values.iter().map(|&v| f(v)).collect(),
        }
    }
}

/// Which of LIGGGHTS's material sanity checks apply (`global_properties.cpp`): the limits of
/// Young's modulus depend on the unit system and can be lifted with the LIGGGHTS commands
/// `soft_particles yes` / `hard_particles yes`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MaterialChecks {
    /// SI units (`units si`); otherwise cgs limits apply.
    pub units_si: bool,
    /// `soft_particles yes`: no lower limit on Young's modulus.
    pub soft_particles: bool,
    /// `hard_particles yes`: no upper limit on Young's modulus.
    pub hard_particles: bool,
}

impl MaterialChecks {
    /// The LIGGGHTS defaults for a unit system: all checks on.
    pub fn liggghts(units_si: bool) -> Self {
        MaterialChecks {
            units_si,
            soft_particles: false,
            hard_particles: false,
        }
    }
}

/// Reads and combines material properties for the contact models. Each method names the
/// model that needs the property (`needed_by`, e.g. `"model hertz"`) so that a missing or
/// invalid property is reported with the model and the `fix property/global` line to add.
pub struct Materials<'a> {
    props: &'a GlobalProperties,
    ntypes: usize,
    checks: MaterialChecks,
    radii: Option<(f64, f64)>,
}

impl<'a> Materials<'a> {
    /// A reader over `props` for a simulation with `ntypes` atom types.
    pub fn new(props: &'a GlobalProperties, ntypes: usize, checks: MaterialChecks) -> Self {
        Materials {
            props,
            ntypes,
            checks,
            radii: None,
        }
    }

    /// The same reader, told the smallest and largest particle radius (m) of the simulation
    /// (LIGGGHTS's `min_radius()`/`max_radius()`), which washino's `limitLiquidContent` needs.
    pub fn with_radii(mut self, radii: Option<(f64, f64)>) -> Self {
        self.radii = radii;
        self
    }

    /// The smallest and largest particle radius (m), if known.
    pub fn radii(&self) -> Option<(f64, f64)> {
        self.radii
    }

    /// Number of atom types.
    pub fn ntypes(&self) -> usize {
        self.ntypes
    }

    fn fix_id(&self, name: &str) -> String {
        self.props
            .get(name)
            .map(|p| p.fix_id.clone())
            .unwrap_or_default()
    }

    /// `youngsModulus peratomtype` Y_t (Pa). Checks (SI): `5e6 <= Y <= 1e9`; cgs:
    /// `5e7 <= Y <= 1e10` [global_properties.cpp createYoungsModulus].
    pub fn youngs_modulus(&self, needed_by: &str) -> Result<Vec<f64>, String> {
        let name = "youngsModulus";
        let values = self
            .props
            .per_type(name, self.ntypes, needed_by)
            .map_err(|e| e.to_string())?;
        let (lo, hi, units) = if self.checks.units_si {
            (5e6, 1e9, "SI")
        } else {
            (5e7, 1e10, "CGS")
        };
        let mut out = Vec::with_capacity(self.ntypes);
        for (t, &y) in values.iter().take(self.ntypes).enumerate() {
            if !self.checks.soft_particles && y < lo {
                return Err(format!(
                    "youngsModulus >= {lo:e} required for {units} units, but type {} has {y} \
                     (fix {}); LIGGGHTS overrides this with 'soft_particles yes'",
                    t + 1,
                    self.fix_id(name)
                ));
            }
            if !self.checks.hard_particles && y > hi {
                return Err(format!(
                    "youngsModulus <= {hi:e} required for {units} units, but type {} has {y} \
                     (fix {}); LIGGGHTS overrides this with 'hard_particles yes'",
                    t + 1,
                    self.fix_id(name)
                ));
            }
            out.push(y);
        }
        Ok(out)
    }

    /// `poissonsRatio peratomtype` nu_t (dimensionless), checked `0 <= nu <= 0.5`
    /// [global_properties.cpp createPoissonsRatio].
    pub fn poissons_ratio(&self, needed_by: &str) -> Result<Vec<f64>, String> {
        let name = "poissonsRatio";
        let values = self
            .props
            .per_type(name, self.ntypes, needed_by)
            .map_err(|e| e.to_string())?;
        let mut out = Vec::with_capacity(self.ntypes);
        for (t, &nu) in values.iter().take(self.ntypes).enumerate() {
            if !(0.0..=0.5).contains(&nu) {
                return Err(format!(
                    "0 <= poissonsRatio <= 0.5 required, but type {} has {nu} (fix {})",
                    t + 1,
                    self.fix_id(name)
                ));
            }
            out.push(nu);
        }
        Ok(out)
    }

    /// Effective Young's modulus (Pa), doc 1.1:
    /// `Y*[a][b] = 1 / ((1 - nu_a^2)/Y_a + (1 - nu_b^2)/Y_b)`. The squares are `nu*nu`
    /// (what `pow(nu, 2.)` compiles to), evaluated in this order.
    pub fn effective_youngs_modulus(&self, needed_by: &str) -> Result<PairTable, String> {
        let y = self.youngs_modulus(needed_by)?;
        let nu = self.poissons_ratio(needed_by)?;
        Ok(PairTable::from_fn(self.ntypes, |a, b| {
            1.0 / ((1.0 - nu[a] * nu[a]) / y[a] + (1.0 - nu[b] * nu[b]) / y[b])
        }))
    }

    /// Effective shear modulus (Pa), doc 1.1:
    /// `G*[a][b] = 1 / (2(2 - nu_a)(1 + nu_a)/Y_a + 2(2 - nu_b)(1 + nu_b)/Y_b)`, each term
    /// evaluated as `2·(2-nu)·(1+nu) / Y` left to right.
    pub fn effective_shear_modulus(&self, needed_by: &str) -> Result<PairTable, String> {
        let y = self.youngs_modulus(needed_by)?;
        let nu = self.poissons_ratio(needed_by)?;
        Ok(PairTable::from_fn(self.ntypes, |a, b| {
            1.0 / (2.0 * (2.0 - nu[a]) * (1.0 + nu[a]) / y[a]
                + 2.0 * (2.0 - nu[b]) * (1.0 + nu[b]) / y[b])
        }))
    }

    /// `coefficientRestitution peratomtypepair` e (dimensionless), symmetric, checked
    /// `0.05 < e <= 1` [global_properties.cpp createCoeffRest].
    pub fn restitution(&self, needed_by: &str) -> Result<PairTable, String> {
        let name = "coefficientRestitution";
        let e = self.pair_property(name, needed_by)?;
        for a in 0..self.ntypes {
            for b in 0..self.ntypes {
                let v = e.get(a, b);
                if v <= 0.05 || v > 1.0 {
                    return Err(format!(
                        "0.05 < coefficientRestitution <= 1 required, but the value for types \
                         {} and {} is {v} (fix {})",
                        a + 1,
                        b + 1,
                        self.fix_id(name)
                    ));
                }
            }
        }
        Ok(e)
    }

    /// `ln e` per type pair (doc 1.1, 2.1; `log` of the C library).
    pub fn log_restitution(&self, needed_by: &str) -> Result<PairTable, String> {
        Ok(self.restitution(needed_by)?.map(f64::ln))
    }

    /// Hertz damping ratio (dimensionless, negative), doc 1.1:
    /// `beta = ln e / sqrt(ln e^2 + pi^2)` (squares as products).
    pub fn beta(&self, needed_by: &str) -> Result<PairTable, String> {
        let pi = std::f64::consts::PI;
        Ok(self
            .log_restitution(needed_by)?
            .map(|l| l / (l * l + pi * pi).sqrt()))
    }

    /// `coefficientFriction peratomtypepair` mu (dimensionless).
    pub fn friction(&self, needed_by: &str) -> Result<PairTable, String> {
        self.pair_property("coefficientFriction", needed_by)
    }

    /// `coefficientRollingFriction peratomtypepair` mu_r (dimensionless).
    pub fn rolling_friction(&self, needed_by: &str) -> Result<PairTable, String> {
        self.pair_property("coefficientRollingFriction", needed_by)
    }

    /// `coefficientRollingViscousDamping peratomtypepair` eta_r (dimensionless, epsd).
    pub fn rolling_viscous_damping(&self, needed_by: &str) -> Result<PairTable, String> {
        self.pair_property("coefficientRollingViscousDamping", needed_by)
    }

    /// `cohesionEnergyDensity peratomtypepair` k_c (J/m^3).
    pub fn cohesion_energy_density(&self, needed_by: &str) -> Result<PairTable, String> {
        self.pair_property("cohesionEnergyDensity", needed_by)
    }

    /// `characteristicVelocity scalar` v_c (m/s), checked `v_c >= 1e-2` in SI
    /// [global_properties.cpp createCharacteristicVelocity].
    pub fn characteristic_velocity(&self, needed_by: &str) -> Result<f64, String> {
        let name = "characteristicVelocity";
        let v = self
            .props
            .scalar(name, needed_by)
            .map_err(|e| e.to_string())?;
        if self.checks.units_si && v < 1e-2 {
            return Err(format!(
                "characteristicVelocity >= 1e-2 required for SI units, but it is {v} (fix {})",
                self.fix_id(name)
            ));
        }
        Ok(v)
    }

    /// Any `peratomtypepair` property as a table. The matrix must be symmetric (LIGGGHTS
    /// `fix_property_global.cpp`: "per-atomtype property matrix must be symmetric"), so the
    /// i/j roles of a contact never matter for look-ups (doc section 6).
    pub fn pair_property(&self, name: &str, needed_by: &str) -> Result<PairTable, String> {
        let n = self.ntypes;
        let values = self
            .props
            .per_type_pair(name, n, needed_by)
            .map_err(|e| e.to_string())?;
        if values.len() < n * n {
            return Err(format!(
                "{name} (fix {}) has {} values but a {n}x{n} matrix needs {}",
                self.fix_id(name),
                values.len(),
                n * n
            ));
        }
        for a in 0..n {
            for b in a + 1..n {
                let (ab, ba) = (values[a * n + b], values[b * n + a]);
                if ab != ba {
                    return Err(format!(
                        "{name} (fix {}): the per-type-pair matrix must be symmetric, but entry \
                         [{}][{}] is {ab} and entry [{}][{}] is {ba}",
                        self.fix_id(name),
                        a + 1,
                        b + 1,
                        b + 1,
                        a + 1
                    ));
                }
            }
        }
        Ok(PairTable::from_fn(n, |a, b| values[a * n + b]))
    }

    /// A `scalar` property, for models that read one without a sanity limit.
    pub fn scalar(&self, name: &str, needed_by: &str) -> Result<f64, String> {
        self.props
            .scalar(name, needed_by)
            .map_err(|e| e.to_string())
    }

    /// A `peratomtype` property: one value per atom type (index 0 = type 1).
    pub fn per_type(&self, name: &str, needed_by: &str) -> Result<Vec<f64>, String> {
        self.props
            .per_type(name, self.ntypes, needed_by)
            .map(|v| v[..self.ntypes].to_vec())
            .map_err(|e| e.to_string())
    }

    /// Checks that every value of property `name` lies in `[lo, hi]` (LIGGGHTS's
    /// `createScalarProperty` / `createPerTypeProperty` sanity limits).
    pub fn check_range(&self, name: &str, values: &[f64], lo: f64, hi: f64) -> Result<(), String> {
        match values.iter().find(|v| !(lo..=hi).contains(*v)) {
            Some(v) => Err(format!(
                "{name} (fix {}) must lie in [{lo}, {hi}], but it is {v}",
                self.fix_id(name)
            )),
            None => Ok(()),
        }
    }

    /// Whether a property is defined at all (any style).
    pub fn has(&self, name: &str) -> bool {
        self.props.get(name).is_some()
    }

    /// The raw value of a property, if defined.
    pub fn raw(&self, name: &str) -> Option<&GlobalValue> {
        self.props.get(name).map(|p| &p.value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::global_properties::GlobalProperty;

    fn props(entries: &[(&str, GlobalValue)]) -> GlobalProperties {
        let mut p = GlobalProperties::default();
        for (k, (name, value)) in entries.iter().enumerate() {
            p.set(
                name,
                GlobalProperty {
                    fix_id: format!("m{}", k + 1),
                    value: value.clone(),
                },
            );
        }
        p
    }

    fn two_materials() -> GlobalProperties {
        props(&[
            ("youngsModulus", GlobalValue::PerType(vec![5e6, 2e7])),
            ("poissonsRatio", GlobalValue::PerType(vec![0.45, 0.3])),
            (
                "coefficientRestitution",
                GlobalValue::PerTypePair {
                    n: 2,
                    values: vec![0.9, 0.7, 0.7, 0.5],
                },
            ),
        ])
    }

    /// Mixing rules against hand evaluation (head_on_hertz materials). Tolerance 1e-15
    /// relative: the hand values are exact decimal evaluations of the formulas, the table
    /// is one IEEE evaluation (a few roundings).
    #[test]
    fn effective_moduli_match_hand_values() {
        let p = two_materials();
        let m = Materials::new(&p, 2, MaterialChecks::liggghts(true));
        let y = m.effective_youngs_modulus("model hertz").unwrap();
        let g = m.effective_shear_modulus("model hertz").unwrap();
        // Y*11 = 1/(2 (1-0.2025)/5e6) = 5e6/1.595
        let close = |a: f64, b: f64| ((a - b) / b).abs() < 1e-15;
        assert!(close(y.get(0, 0), 5e6 / 1.595), "{}", y.get(0, 0));
        // Y*12 = 1/(0.7975/5e6 + 0.91/2e7) = 1/(1.595e-7 + 4.55e-8) = 1/2.05e-7
        assert!(close(y.get(0, 1), 1.0 / 2.05e-7), "{}", y.get(0, 1));
        assert_eq!(y.get(0, 1), y.get(1, 0));
        // G*12 = 1/(2*1.55*1.45/5e6 + 2*1.7*1.3/2e7) = 1/(8.99e-7 + 2.21e-7) = 1/1.12e-6
        assert!(close(g.get(0, 1), 1.0 / 1.12e-6), "{}", g.get(0, 1));
        // G*22 = 1/(2 * 2*1.7*1.3/2e7) = 2e7/8.84
        assert!(close(g.get(1, 1), 2e7 / 8.84), "{}", g.get(1, 1));
        let beta = m.beta("model hertz").unwrap();
        let l = 0.7f64.ln();
        assert!(close(
            beta.get(0, 1),
            l / (l * l + std::f64::consts::PI.powi(2)).sqrt()
        ));
        assert!(beta.get(0, 1) < 0.0);
    }

    #[test]
    fn sanity_checks_reject_bad_materials() {
        let mut p = two_materials();
        p.set(
            "youngsModulus",
            GlobalProperty {
                fix_id: "m1".into(),
                value: GlobalValue::PerType(vec![1e6, 2e7]),
            },
        );
        let m = Materials::new(&p, 2, MaterialChecks::liggghts(true));
        let err = m.effective_youngs_modulus("model hertz").unwrap_err();
        assert!(
            err.contains("youngsModulus >= 5e6 required for SI units"),
            "{err}"
        );
        assert!(err.contains("soft_particles yes"), "{err}");
        let soft = MaterialChecks {
            soft_particles: true,
            ..MaterialChecks::liggghts(true)
        };
        assert!(Materials::new(&p, 2, soft)
            .effective_youngs_modulus("model hertz")
            .is_ok());

        let p = props(&[
            ("poissonsRatio", GlobalValue::PerType(vec![0.6])),
            (
                "coefficientRestitution",
                GlobalValue::PerTypePair {
                    n: 1,
                    values: vec![0.05],
                },
            ),
        ]);
        let m = Materials::new(&p, 1, MaterialChecks::liggghts(true));
        let err = m.poissons_ratio("model hertz").unwrap_err();
        assert!(err.contains("0 <= poissonsRatio <= 0.5 required"), "{err}");
        let err = m.restitution("model hertz").unwrap_err();
        assert!(
            err.contains("0.05 < coefficientRestitution <= 1 required"),
            "{err}"
        );
    }

    #[test]
    fn asymmetric_and_missing_matrices_are_named() {
        let p = props(&[(
            "coefficientRestitution",
            GlobalValue::PerTypePair {
                n: 2,
                values: vec![0.9, 0.7, 0.3, 0.5],
            },
        )]);
        let m = Materials::new(&p, 2, MaterialChecks::liggghts(true));
        let err = m.restitution("model hertz").unwrap_err();
        assert!(err.contains("coefficientRestitution (fix m1)"), "{err}");
        assert!(err.contains("must be symmetric"), "{err}");
        let err = m.friction("tangential history").unwrap_err();
        assert!(err.contains("tangential history needs the global property coefficientFriction"));
        assert!(err.contains("fix ID all property/global coefficientFriction peratomtypepair 2"));
        let err = m.characteristic_velocity("model hooke").unwrap_err();
        assert!(err.contains("characteristicVelocity"), "{err}");
    }
}
