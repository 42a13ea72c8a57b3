//! `compute ID group property/atom ATTRIBUTE...` (compute_property_atom.html): stores
//! per-particle attributes for other commands (compute reduce, atom-style variables, dumps):
//! one attribute gives a per-atom vector `c_ID`, several a per-atom array `c_ID[1..n]`.
//! Particles outside the group get 0.
//!
//! Attributes (units of the quantity): `id`, `type`, `mass`, `x y z` (positions), `xs ys zs`
//! (scaled: `(x - lo) / L`), `xu yu zu` (unwrapped across periodic boundaries), `ix iy iz`
//! (image counters), `vx vy vz`, `fx fy fz`, `omegax omegay omegaz`, `tqx tqy tqz`,
//! `radius`, `diameter` (LIGGGHTS 3.8 has no `density` attribute). Its attributes of
//! non-spherical or charged particles are `not supported yet`.

use super::{Compute, ComputeHeader};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::Simulation;
use crate::registry::Registry;

/// The expected form.
pub const USAGE: &str = "compute ID group property/atom ATTRIBUTE...  (id type mass x y z xs ys zs xu yu zu ix iy iz vx vy vz fx fy fz omegax omegay omegaz tqx tqy tqz radius diameter)";

/// The attributes wetdem's spheres have.
const ATTRIBUTES: &[&str] = &[
    "id", "type", "mass", "x", "y", "z", "xs", "ys", "zs", "xu", "yu", "zu", "ix", "iy", "iz",
    "vx", "vy", "vz", "fx", "fy", "fz", "omegax", "omegay", "omegaz", "tqx", "tqy", "tqz",
    "radius", "diameter",
];

/// LIGGGHTS attributes of other particle kinds.
const UNSUPPORTED: &[&str] = &[
    "mol", "q", "mux", "muy", "muz", "mu", "angmomx", "angmomy", "angmomz", "shapex", "shapey",
    "shapez", "quatw", "quati", "quatj", "quatk", "end1x", "end1y", "end1z", "end2x", "end2y",
    "end2z", "corner1x", "corner1y", "corner1z", "corner2x", "corner2y", "corner2z", "corner3x",
    "corner3y", "corner3z",
];

/// Per-particle attributes.
pub struct PropertyAtom {
    id: String,
    group_bit: u32,
    attributes: Vec<&'static str>,
}

/// Parses the compute.
pub fn new(_: &Simulation, h: &ComputeHeader, a: Args) -> DeckResult<Box<dyn Compute>> {
    a.expect_count(1, usize::MAX)?;
    let mut known: Registry<()> = Registry::new(
        "property/atom attribute",
        "compute property/atom",
        UNSUPPORTED,
    );
    for name in ATTRIBUTES {
        known.add(name, USAGE, ());
    }
    let mut attributes = Vec::new();
    for word in a.words {
        if word.text.starts_with("i_") || word.text.starts_with("d_") {
            return Err(word.error(format!(
                "not supported yet: compute property/atom {} (fix property/atom values)",
                word.text
            )));
        }
        attributes.push(known.lookup(word)?.name);
    }
    Ok(Box::new(PropertyAtom {
        id: h.id.clone(),
        group_bit: h.group_bit,
        attributes,
    }))
}

/// Particle i's value of `attribute`.
fn value(sim: &Simulation, attribute: &str, i: usize) -> f64 {
    let p = &sim.particles;
    let dim = |name: &str| match name.chars().last() {
        Some('x') => 0,
        Some('y') => 1,
        _ => 2,
    };
    match attribute {
        "id" => p.id[i] as f64,
        "type" => p.kind[i] as f64,
        "mass" => p.mass[i],
        "x" | "y" | "z" => p.x[i][dim(attribute)],
        "xs" | "ys" | "zs" => {
            let d = dim(&attribute[..1]);
            sim.domain
                .as_ref()
                .map_or(0.0, |b| (p.x[i][d] - b.lo[d]) / b.lengths()[d])
        }
        "xu" | "yu" | "zu" => {
            let d = dim(&attribute[..1]);
            sim.domain
                .as_ref()
                .map_or(p.x[i][d], |b| b.unwrap(&p.x[i], &p.image[i])[d])
        }
        "ix" | "iy" | "iz" => p.image[i][dim(attribute)] as f64,
        "vx" | "vy" | "vz" => p.v[i][dim(attribute)],
        "fx" | "fy" | "fz" => p.f[i][dim(attribute)],
        "omegax" | "omegay" | "omegaz" => p.omega[i][dim(attribute)],
        "tqx" | "tqy" | "tqz" => p.torque[i][dim(attribute)],
        "radius" => p.radius[i],
        _ => 2.0 * p.radius[i],
    }
}

impl Compute for PropertyAtom {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "property/atom"
    }

    fn per_atom(&self, sim: &Simulation, column: Option<usize>) -> Option<Vec<f64>> {
        let attribute = match (column, self.attributes.as_slice()) {
            (None, [only]) => *only,
            (Some(k), all) if all.len() > 1 && (1..=all.len()).contains(&k) => all[k - 1],
            _ => return None,
        };
        let p = &sim.particles;
        Some(
            (0..p.len())
                .map(|i| {
                    if p.mask[i] & self.group_bit == 0 {
                        0.0
                    } else {
                        value(sim, attribute, i)
                    }
                })
                .collect(),
        )
    }

    fn per_atom_columns(&self) -> Option<usize> {
        Some(if self.attributes.len() == 1 {
            0
        } else {
            self.attributes.len()
        })
    }
}
