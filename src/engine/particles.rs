//! Particle storage: struct-of-arrays, one `Vec` per quantity, so that each loop touches only
//! the columns it needs. Quantities beyond the mechanical ones (temperature, liquid content,
//! ...) live in [`Properties`] and exist only when a command asks for them.

use super::id_map::{IdMap, MapStyle};
use nalgebra::Vector3;

/// A 3-vector of f64 (positions in m, velocities in m/s, ...).
pub type Vec3 = Vector3<f64>;

/// Moment of inertia factor of a solid sphere: I = 2/5 m r^2.
pub const SPHERE_INERTIA: f64 = 0.4;

/// An optional per-particle quantity: `width` values per particle, stored contiguously.
#[derive(Clone, Debug, PartialEq)]
pub struct Column {
    /// Values per particle (1 for a scalar, 3 for a vector).
    pub width: usize,
    /// `width * len` values.
    pub values: Vec<f64>,
    /// The `width` values a newly added particle starts with.
    pub defaults: Vec<f64>,
}

/// The optional per-particle quantities, by name (`Temp`, `surfaceLiquidContent`, ...).
#[derive(Clone, Debug, Default)]
pub struct Properties {
    columns: indexmap::IndexMap<String, Column>,
}

impl Properties {
    /// The column `name`, if some command created it.
    pub fn get(&self, name: &str) -> Option<&Column> {
        self.columns.get(name)
    }

    /// The column `name` for writing.
    pub fn get_mut(&mut self, name: &str) -> Option<&mut Column> {
        self.columns.get_mut(name)
    }

    /// Names of all columns, in creation order.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.columns.keys().map(String::as_str)
    }

    /// Moves the values of column `name` out (empty if it does not exist), so that they can
    /// be written while other columns are read; put them back with [`Properties::put`].
    pub fn take(&mut self, name: &str) -> Vec<f64> {
        self.columns
            .get_mut(name)
            .map_or_else(Vec::new, |c| std::mem::take(&mut c.values))
    }

    /// Puts back values moved out with [`Properties::take`] (ignored if the column does
    /// not exist).
    pub fn put(&mut self, name: &str, values: Vec<f64>) {
        if let Some(c) = self.columns.get_mut(name) {
            c.values = values;
        }
    }
}

/// All particles of the simulation.
#[derive(Clone, Debug, Default)]
pub struct Particles {
    /// Unique ID, >= 1.
    pub id: Vec<i64>,
    /// Atom type (material), 1-based.
    pub kind: Vec<u32>,
    /// Group membership bits (bit 0 = group `all`).
    pub mask: Vec<u32>,
    /// Position (length).
    pub x: Vec<Vec3>,
    /// Velocity (length/time).
    pub v: Vec<Vec3>,
    /// Force (force units), cleared every step.
    pub f: Vec<Vec3>,
    /// Angular velocity (rad/time).
    pub omega: Vec<Vec3>,
    /// Torque (force*length), cleared every step.
    pub torque: Vec<Vec3>,
    /// Radius (length).
    pub radius: Vec<f64>,
    /// Density (mass/length^3).
    pub density: Vec<f64>,
    /// Mass (mass).
    pub mass: Vec<f64>,
    /// Periodic image counters.
    pub image: Vec<[i32; 3]>,
    /// Optional quantities.
    pub properties: Properties,
    /// ID -> index (`atom_modify map`).
    index_of_id: IdMap,
    /// The largest ID ever given, so that new IDs never repeat a deleted one's.
    max_id: i64,
}

/// What a new particle starts with.
#[derive(Clone, Copy, Debug)]
pub struct NewParticle {
    /// ID; 0 lets the store pick the next free one.
    pub id: i64,
    /// Atom type.
    pub kind: u32,
    /// Position.
    pub x: Vec3,
    /// Radius.
    pub radius: f64,
    /// Density.
    pub density: f64,
}

impl Particles {
    /// Number of particles.
    pub fn len(&self) -> usize {
        self.id.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.id.is_empty()
    }

    /// The largest ID given so far (0 if none).
    pub fn max_id(&self) -> i64 {
        self.max_id
    }

    /// Adds a particle at rest in group `all`; returns its index. Mass from density and
    /// radius: m = 4/3 pi r^3 rho. Optional columns get their default values.
    pub fn push(&mut self, p: NewParticle) -> usize {
        let id = if p.id > 0 { p.id } else { self.max_id + 1 };
        self.max_id = self.max_id.max(id);
        let index = self.len();
        self.id.push(id);
        self.kind.push(p.kind);
        self.mask.push(1);
        self.x.push(p.x);
        self.v.push(Vec3::zeros());
        self.f.push(Vec3::zeros());
        self.omega.push(Vec3::zeros());
        self.torque.push(Vec3::zeros());
        self.radius.push(p.radius);
        self.density.push(p.density);
        self.mass.push(sphere_mass(p.radius, p.density));
        self.image.push([0; 3]);
        for column in self.properties.columns.values_mut() {
            column.values.extend_from_slice(&column.defaults);
        }
        self.index_of_id.insert(id, index);
        index
    }

    /// Index of the particle with this ID.
    pub fn index_of(&self, id: i64) -> Option<usize> {
        self.index_of_id.get(id)
    }

    /// Whether an ID is taken.
    pub fn has_id(&self, id: i64) -> bool {
        self.index_of_id.get(id).is_some()
    }

    /// How IDs are looked up (`atom_modify map`).
    pub fn map_style(&self) -> MapStyle {
        self.index_of_id.style()
    }

    /// Switches the ID lookup to `style` (`atom_modify map array|hash`).
    pub fn set_map_style(&mut self, style: MapStyle) {
        self.index_of_id = IdMap::new(style);
        self.index_of_id.rebuild(&self.id);
    }

    /// Sets radius and keeps the mass consistent with the density.
    pub fn set_radius(&mut self, i: usize, radius: f64) {
        self.radius[i] = radius;
        self.mass[i] = sphere_mass(radius, self.density[i]);
    }

    /// Sets density and keeps the mass consistent with the radius.
    pub fn set_density(&mut self, i: usize, density: f64) {
        self.density[i] = density;
        self.mass[i] = sphere_mass(self.radius[i], density);
    }

    /// Sets the mass directly; the density follows from the radius.
    pub fn set_mass(&mut self, i: usize, mass: f64) {
        self.mass[i] = mass;
        self.density[i] = mass / sphere_volume(self.radius[i]);
    }

    /// Moment of inertia of particle i: I = 0.4 m r^2.
    pub fn inertia(&self, i: usize) -> f64 {
        SPHERE_INERTIA * self.mass[i] * self.radius[i] * self.radius[i]
    }

    /// Creates (or returns) the optional column `name` with `width` values per particle,
    /// filled with `initial` (also the value new particles get).
    pub fn add_property(&mut self, name: &str, width: usize, initial: f64) -> &mut Column {
        self.add_property_with(name, &vec![initial; width])
    }

    /// Creates (or returns) the optional column `name` with one value per entry of
    /// `defaults` per particle; every particle, present or added later, starts with them.
    pub fn add_property_with(&mut self, name: &str, defaults: &[f64]) -> &mut Column {
        let n = self.len();
        self.properties
            .columns
            .entry(name.to_string())
            .or_insert_with(|| Column {
                width: defaults.len(),
                values: defaults.repeat(n),
                defaults: defaults.to_vec(),
            })
    }

    /// Installs a column as a restart snapshot stored it (replacing one of the same name).
    pub fn restore_column(&mut self, name: &str, column: Column) {
        self.properties.columns.insert(name.to_string(), column);
    }

    /// After the arrays were filled from a restart snapshot: rebuilds the ID lookup and sets
    /// the largest ID ever given (so that new IDs continue as in the original run).
    pub fn restore_ids(&mut self, max_id: i64) {
        self.index_of_id.rebuild(&self.id);
        self.max_id = max_id.max(self.id.iter().copied().max().unwrap_or(0));
    }

    /// Removes the particles whose `keep` is false, preserving the order of the rest.
    pub fn retain(&mut self, keep: &[bool]) {
        let order: Vec<usize> = (0..self.len()).filter(|&i| keep[i]).collect();
        self.reorder(&order);
    }

    /// Rearranges the particles so that new index k holds old index `order[k]` (used by the
    /// spatial sort and by deletion).
    pub fn reorder(&mut self, order: &[usize]) {
        fn pick<T: Copy>(v: &mut Vec<T>, order: &[usize]) {
            *v = order.iter().map(|&i| v[i]).collect();
        }
        pick(&mut self.id, order);
        pick(&mut self.kind, order);
        pick(&mut self.mask, order);
        pick(&mut self.x, order);
        pick(&mut self.v, order);
        pick(&mut self.f, order);
        pick(&mut self.omega, order);
        pick(&mut self.torque, order);
        pick(&mut self.radius, order);
        pick(&mut self.density, order);
        pick(&mut self.mass, order);
        pick(&mut self.image, order);
        for column in self.properties.columns.values_mut() {
            column.values = gather_rows(&column.values, column.width, order);
        }
        self.index_of_id.rebuild(&self.id);
    }

    /// Gives the particles the IDs 1..N in their current order (`delete_atoms compress`).
    pub fn renumber(&mut self) {
        for (k, id) in self.id.iter_mut().enumerate() {
            *id = k as i64 + 1;
        }
        self.index_of_id.rebuild(&self.id);
    }

    /// Kinetic energy of translation of the particles in `group_bit`:
    /// `1/2 * sum(m |v|^2)`, summed from +0.0 first and halved last as LIGGGHTS's compute ke
    /// does (so an empty group gives 0, not -0).
    pub fn translational_energy(&self, group_bit: u32) -> f64 {
        let sum: f64 = (0..self.len())
            .filter(|&i| self.mask[i] & group_bit != 0)
            .map(|i| self.mass[i] * self.v[i].norm_squared())
            .fold(0.0, |a, b| a + b);
        0.5 * sum
    }

    /// Kinetic energy of rotation of the particles in `group_bit`:
    /// `1/2 * 0.4 * sum(|omega|^2 R^2 m)` (I = 0.4 m R^2), summed first and scaled last as
    /// LIGGGHTS's compute erotate/sphere does.
    pub fn rotational_energy(&self, group_bit: u32) -> f64 {
        let sum: f64 = (0..self.len())
            .filter(|&i| self.mask[i] & group_bit != 0)
            .map(|i| {
                let w = self.omega[i];
                (w.x * w.x + w.y * w.y + w.z * w.z) * self.radius[i] * self.radius[i] * self.mass[i]
            })
            .fold(0.0, |a, b| a + b);
        0.5 * SPHERE_INERTIA * sum
    }
}

/// Volume of a sphere, 4/3 pi r^3, evaluated as LIGGGHTS does (`4.0*PI/3.0 * r*r*r`, left
/// to right), so that masses from `set density` agree to the last bit.
pub fn sphere_volume(radius: f64) -> f64 {
    4.0 * std::f64::consts::PI / 3.0 * radius * radius * radius
}

/// Mass of a sphere of uniform density, 4/3 pi r^3 rho.
pub fn sphere_mass(radius: f64, density: f64) -> f64 {
    sphere_volume(radius) * density
}

/// The rows `order[0], order[1], ...` of `values`, a table of rows of `width` values each,
/// as a new table allocated at its exact size (collecting a flattened iterator would grow
/// the vector by doubling and keep up to twice the memory: measured 12.6 MB instead of
/// 7.2 MB for the six wall histories of the 50k settle deck).
pub fn gather_rows(values: &[f64], width: usize, order: &[usize]) -> Vec<f64> {
    let mut out = Vec::with_capacity(order.len() * width);
    for &i in order {
        out.extend_from_slice(&values[i * width..(i + 1) * width]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn particle(id: i64, x: f64) -> NewParticle {
        NewParticle {
            id,
            kind: 1,
            x: Vec3::new(x, 0.0, 0.0),
            radius: 0.5,
            density: 1.0,
        }
    }

    #[test]
    fn mass_follows_radius_and_density() {
        let mut p = Particles::default();
        p.push(particle(0, 0.0));
        assert!((p.mass[0] - std::f64::consts::PI / 6.0).abs() < 1e-15);
        p.set_density(0, 2.0);
        assert!((p.mass[0] - std::f64::consts::PI / 3.0).abs() < 1e-15);
    }

    #[test]
    fn reorder_moves_every_column_and_the_id_map() {
        let mut p = Particles::default();
        for k in 0..3 {
            p.push(particle(0, k as f64));
        }
        p.add_property("Temp", 1, 300.0);
        p.properties.get_mut("Temp").unwrap().values[2] = 600.0;
        p.reorder(&[2, 0, 1]);
        assert_eq!(p.id, [3, 1, 2]);
        assert_eq!(p.x[0].x, 2.0);
        assert_eq!(
            p.properties.get("Temp").unwrap().values,
            [600.0, 300.0, 300.0]
        );
        assert_eq!(p.index_of(3), Some(0));
        p.retain(&[true, false, true]);
        assert_eq!(p.id, [3, 2]);
        assert_eq!(p.index_of(2), Some(1));
        assert_eq!(p.index_of(1), None);
    }
}
