//! The atom fields, group, reduction and mask functions a formula may name.

use super::*;

/// A per-particle property: an atom value `x[ID]` or an atom vector `x`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AtomField {
    /// `id`: atom ID.
    Id,
    /// `mass`.
    Mass,
    /// `type`: atom type.
    Type,
    /// `x`: position x.
    X,
    /// `y`: position y.
    Y,
    /// `z`: position z.
    Z,
    /// `vx`: velocity x.
    Vx,
    /// `vy`: velocity y.
    Vy,
    /// `vz`: velocity z.
    Vz,
    /// `fx`: force x.
    Fx,
    /// `fy`: force y.
    Fy,
    /// `fz`: force z.
    Fz,
    /// `omegax`: angular velocity x.
    Omegax,
    /// `omegay`: angular velocity y.
    Omegay,
    /// `omegaz`: angular velocity z.
    Omegaz,
    /// `tqx`: torque x.
    Tqx,
    /// `tqy`: torque y.
    Tqy,
    /// `tqz`: torque z.
    Tqz,
    /// `r` (also written `radius`): particle radius.
    R,
    /// `density`: particle density.
    Density,
}

impl AtomField {
    /// Every field, for lookup by name.
    pub(super) const ALL: [AtomField; 20] = [
        AtomField::Id,
        AtomField::Mass,
        AtomField::Type,
        AtomField::X,
        AtomField::Y,
        AtomField::Z,
        AtomField::Vx,
        AtomField::Vy,
        AtomField::Vz,
        AtomField::Fx,
        AtomField::Fy,
        AtomField::Fz,
        AtomField::Omegax,
        AtomField::Omegay,
        AtomField::Omegaz,
        AtomField::Tqx,
        AtomField::Tqy,
        AtomField::Tqz,
        AtomField::R,
        AtomField::Density,
    ];

    /// The canonical name, as passed to [`Context::atom_value`] and
    /// [`Context::atom_vector`] (`r` for `radius`).
    pub fn name(self) -> &'static str {
        match self {
            AtomField::Id => "id",
            AtomField::Mass => "mass",
            AtomField::Type => "type",
            AtomField::X => "x",
            AtomField::Y => "y",
            AtomField::Z => "z",
            AtomField::Vx => "vx",
            AtomField::Vy => "vy",
            AtomField::Vz => "vz",
            AtomField::Fx => "fx",
            AtomField::Fy => "fy",
            AtomField::Fz => "fz",
            AtomField::Omegax => "omegax",
            AtomField::Omegay => "omegay",
            AtomField::Omegaz => "omegaz",
            AtomField::Tqx => "tqx",
            AtomField::Tqy => "tqy",
            AtomField::Tqz => "tqz",
            AtomField::R => "r",
            AtomField::Density => "density",
        }
    }

    /// The field named `name` in a formula, if any.
    pub(super) fn from_name(name: &str) -> Option<AtomField> {
        if name == "radius" {
            return Some(AtomField::R);
        }
        AtomField::ALL.into_iter().find(|f| f.name() == name)
    }
}

/// A group function; each also has a region form with the region ID as last argument.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GroupFunc {
    /// `count(group)`: number of particles.
    Count,
    /// `mass(group)`: total mass.
    Mass,
    /// `charge(group)`: total charge.
    Charge,
    /// `xcm(group,dim)`: center of mass.
    Xcm,
    /// `vcm(group,dim)`: center-of-mass velocity.
    Vcm,
    /// `fcm(group,dim)`: total force.
    Fcm,
    /// `bound(group,dir)`: min/max coordinate, dir one of xmin xmax ymin ymax zmin zmax.
    Bound,
    /// `gyration(group)`: radius of gyration.
    Gyration,
    /// `ke(group)`: kinetic energy.
    Ke,
    /// `angmom(group,dim)`: angular momentum about the center of mass.
    Angmom,
    /// `torque(group,dim)`: torque about the center of mass.
    Torque,
    /// `inertia(group,dimdim)`: inertia tensor component xx yy zz xy yz xz.
    Inertia,
    /// `omega(group,dim)`: angular velocity about the center of mass.
    Omega,
}

impl GroupFunc {
    /// Every group function, for lookup by name.
    pub(super) const ALL: [GroupFunc; 13] = [
        GroupFunc::Count,
        GroupFunc::Mass,
        GroupFunc::Charge,
        GroupFunc::Xcm,
        GroupFunc::Vcm,
        GroupFunc::Fcm,
        GroupFunc::Bound,
        GroupFunc::Gyration,
        GroupFunc::Ke,
        GroupFunc::Angmom,
        GroupFunc::Torque,
        GroupFunc::Inertia,
        GroupFunc::Omega,
    ];

    /// The function's name in a formula.
    pub fn name(self) -> &'static str {
        match self {
            GroupFunc::Count => "count",
            GroupFunc::Mass => "mass",
            GroupFunc::Charge => "charge",
            GroupFunc::Xcm => "xcm",
            GroupFunc::Vcm => "vcm",
            GroupFunc::Fcm => "fcm",
            GroupFunc::Bound => "bound",
            GroupFunc::Gyration => "gyration",
            GroupFunc::Ke => "ke",
            GroupFunc::Angmom => "angmom",
            GroupFunc::Torque => "torque",
            GroupFunc::Inertia => "inertia",
            GroupFunc::Omega => "omega",
        }
    }

    /// The allowed values of the second argument (dim, dir or dimdim), or None if the
    /// function takes only a group (and optional region).
    pub fn components(self) -> Option<&'static [&'static str]> {
        match self {
            GroupFunc::Count
            | GroupFunc::Mass
            | GroupFunc::Charge
            | GroupFunc::Gyration
            | GroupFunc::Ke => None,
            GroupFunc::Bound => Some(&["xmin", "xmax", "ymin", "ymax", "zmin", "zmax"]),
            GroupFunc::Inertia => Some(&["xx", "yy", "zz", "xy", "yz", "xz"]),
            _ => Some(&["x", "y", "z"]),
        }
    }
}

/// A special function reducing a global vector to a number.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReduceFunc {
    /// `sum(c_ID)` = Σ vᵢ.
    Sum,
    /// `min(c_ID)` = min vᵢ.
    Min,
    /// `max(c_ID)` = max vᵢ.
    Max,
    /// `ave(c_ID)` = Σ vᵢ / N.
    Ave,
    /// `trap(c_ID)` = Σ vᵢ with the first and last weighted 1/2 (trapezoidal rule).
    Trap,
}

impl ReduceFunc {
    /// Every reduction, for lookup by name.
    pub(super) const ALL: [ReduceFunc; 5] = [
        ReduceFunc::Sum,
        ReduceFunc::Min,
        ReduceFunc::Max,
        ReduceFunc::Ave,
        ReduceFunc::Trap,
    ];

    /// The function's name in a formula.
    pub fn name(self) -> &'static str {
        match self {
            ReduceFunc::Sum => "sum",
            ReduceFunc::Min => "min",
            ReduceFunc::Max => "max",
            ReduceFunc::Ave => "ave",
            ReduceFunc::Trap => "trap",
        }
    }

    /// Reduces `values`; min, max and ave of an empty vector are errors.
    pub(super) fn apply(self, values: &[f64]) -> Result<f64, String> {
        let n = values.len();
        if n == 0 && matches!(self, ReduceFunc::Min | ReduceFunc::Max | ReduceFunc::Ave) {
            return Err(format!("{}() of an empty vector", self.name()));
        }
        Ok(match self {
            ReduceFunc::Sum => values.iter().fold(0.0, |sum, v| sum + v),
            ReduceFunc::Min => values.iter().copied().fold(f64::INFINITY, f64::min),
            ReduceFunc::Max => values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            ReduceFunc::Ave => values.iter().fold(0.0, |sum, v| sum + v) / n as f64,
            ReduceFunc::Trap => values.iter().enumerate().fold(0.0, |sum, (k, v)| {
                sum + if k == 0 || k + 1 == n { 0.5 * v } else { *v }
            }),
        })
    }
}

/// A mask function, 1 for particles in a group and/or region, 0 otherwise (atom-style
/// only).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MaskFunc {
    /// `gmask(group)`.
    Gmask,
    /// `rmask(region)`.
    Rmask,
    /// `grmask(group,region)`.
    Grmask,
}

impl MaskFunc {
    /// The function's name in a formula.
    pub fn name(self) -> &'static str {
        match self {
            MaskFunc::Gmask => "gmask",
            MaskFunc::Rmask => "rmask",
            MaskFunc::Grmask => "grmask",
        }
    }
}

/// The names of every function, for "did you mean" suggestions.
pub(super) fn function_names() -> impl Iterator<Item = &'static str> + Clone {
    MathFunc::ALL
        .into_iter()
        .map(MathFunc::name)
        .chain(["random", "normal"])
        .chain(GroupFunc::ALL.into_iter().map(GroupFunc::name))
        .chain(ReduceFunc::ALL.into_iter().map(ReduceFunc::name))
        .chain(["gmask", "rmask", "grmask", "next"])
}
