//! The dry solid of each particle, for the particles whose mass and radius follow their
//! liquid (`variable_properties {mass}`, `{size}`, and droplet_solid materials; decision 17):
//! their `mass` and `radius` are then those of solid + liquid, so the solid's own mass and
//! radius are kept in the per-particle columns `solidMass` and `solidRadius`. The columns
//! exist only in such a deck. A particle added later (insertion) has NaN there until the fix
//! adopts it: its mass and radius as inserted are its dry solid (the specification: "the
//! massflow rate of the insertion command only accounts for the mass of the dry material").

use crate::engine::particles::{sphere_volume, Particles};
use crate::evaporation::film::Solid;

/// The dry solid mass per particle (mass units).
pub const SOLID_MASS: &str = "solidMass";
/// The dry solid radius per particle (length units).
pub const SOLID_RADIUS: &str = "solidRadius";

/// Creates the two columns (NaN: not adopted yet) and adopts every particle.
pub fn create(p: &mut Particles) {
    p.add_property(SOLID_MASS, 1, f64::NAN);
    p.add_property(SOLID_RADIUS, 1, f64::NAN);
    adopt(p);
}

/// Gives every particle not adopted yet its current mass and radius as its dry solid.
/// Returns whether the columns exist.
pub fn adopt(p: &mut Particles) -> bool {
    if p.properties.get(SOLID_MASS).is_none() {
        return false;
    }
    let mut mass = p.properties.take(SOLID_MASS);
    let mut radius = p.properties.take(SOLID_RADIUS);
    for i in 0..p.len() {
        if mass[i].is_nan() || radius[i].is_nan() {
            mass[i] = p.mass[i];
            radius[i] = p.radius[i];
        }
    }
    p.properties.put(SOLID_MASS, mass);
    p.properties.put(SOLID_RADIUS, radius);
    true
}

/// The dry solids of all particles during the fix's step, moved out of the columns (empty
/// where the columns do not exist: then the particles' own mass and radius are the solid's,
/// and evaporation never changes them).
pub struct DrySolids {
    mass: Vec<f64>,
    radius: Vec<f64>,
}

impl DrySolids {
    /// Moves the columns out of `p`.
    pub fn take(p: &mut Particles) -> Self {
        DrySolids {
            mass: p.properties.take(SOLID_MASS),
            radius: p.properties.take(SOLID_RADIUS),
        }
    }

    /// Whether the particles carry a dry solid apart from their mass and radius.
    pub fn exist(&self) -> bool {
        !self.mass.is_empty()
    }

    /// The dry solid of particle `i`.
    pub fn get(&self, p: &Particles, i: usize) -> Solid {
        if self.exist() {
            Solid {
                mass: self.mass[i],
                radius: self.radius[i],
            }
        } else {
            Solid {
                mass: p.mass[i],
                radius: p.radius[i],
            }
        }
    }

    /// Puts the columns back.
    pub fn put_back(self, p: &mut Particles) {
        p.properties.put(SOLID_MASS, self.mass);
        p.properties.put(SOLID_RADIUS, self.radius);
    }
}

/// Sets particle `i`'s mass and radius to those of its solid with its liquid; the density
/// follows (mass / volume), so that commands reading it see the wet particle.
pub fn set_wet(p: &mut Particles, i: usize, mass: f64, radius: f64) {
    p.mass[i] = mass;
    p.radius[i] = radius;
    p.density[i] = mass / sphere_volume(radius);
}
