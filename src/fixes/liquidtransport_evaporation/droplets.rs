//! droplet_solid materials (decision 18): spray droplets, liquid with a small solid content.
//! A material is a droplet material when its `dropletSolid` flag is 1:
//!
//! ```text
//! fix ID all property/global dropletSolid peratomtype 0 1   # type 2 is a spray droplet
//! ```
//!
//! (absent: no droplet materials). A droplet's mass and radius always follow its liquid, as
//! with `variable_properties {mass,size}`, and its thermal mass includes the liquid's,
//! m_s c_s + m_l liquidHeatCapacity (decision 12).
//!
//! * Spray -> particle: a droplet touching (r < R_d + R_p) a particle of a non-droplet
//!   material hands all its liquid to that particle's film,
//!   c_p += 100 m_l / (rho_l V_s,p); the first such contact in pair-list order takes it.
//! * A droplet whose liquid is gone is deleted at the start of the next step, and its
//!   solid volume V_s = 4/3 pi r_s^3 is added to its material's total, readable as
//!   `<fix_id>.total_deleted_solid_<material>` in thermo and as the fix's vector.

use crate::contact::geometry::pair_delta;
use crate::contact::PairList;
use crate::engine::domain::Domain;
use crate::engine::global_properties::{GlobalProperties, GlobalValue};
use crate::engine::particles::Particles;

/// The per-type flag property.
pub const DROPLET_SOLID: &str = "dropletSolid";

/// Which materials (index 0 = type 1) are droplet materials, from `dropletSolid`.
pub fn droplet_materials(
    properties: &GlobalProperties,
    ntypes: usize,
) -> Result<Vec<bool>, String> {
    let line = format!(
        "fix ID all property/global {DROPLET_SOLID} peratomtype{}",
        " 0".repeat(ntypes)
    );
    match properties.get(DROPLET_SOLID).map(|p| &p.value) {
        None => Ok(vec![false; ntypes]),
        Some(GlobalValue::PerType(v)) if v.len() >= ntypes => v[..ntypes]
            .iter()
            .enumerate()
            .map(|(k, &f)| match f {
                0.0 => Ok(false),
                1.0 => Ok(true),
                _ => Err(format!(
                    "{DROPLET_SOLID} of material {} must be 0 or 1, found {f}",
                    k + 1
                )),
            })
            .collect(),
        Some(_) => Err(format!(
            "{DROPLET_SOLID} needs one flag (0 or 1) per material; define it with: {line}"
        )),
    }
}

/// The films of all particles during the fix's step.
pub struct Films {
    /// surfaceLiquidContent (% of the solid volume).
    pub content: Vec<f64>,
    /// Liquid mass (mass units), rho_l V_s c / 100.
    pub liquid: Vec<f64>,
    /// Solid volume V_s (length^3).
    pub volume: Vec<f64>,
    /// Liquid density rho_l (mass/length^3).
    pub density: f64,
}

/// Spray -> particle transfer over the touching pairs of `pairs` (module doc): returns the
/// droplets that gave their liquid away.
pub fn spray_transfer(
    p: &Particles,
    pairs: &PairList,
    domain: &Domain,
    droplet: &[bool],
    films: &mut Films,
) -> Vec<usize> {
    let is_droplet = |i: usize| droplet[p.kind[i] as usize - 1];
    let mut gave = Vec::new();
    for i in 0..pairs.owners().min(p.len()) {
        for k in pairs.range_of(i) {
            let j = pairs.partner(k);
            let (d, q) = match (is_droplet(i), is_droplet(j)) {
                (true, false) => (i, j),
                (false, true) => (j, i),
                _ => continue,
            };
            if films.liquid[d] <= 0.0 {
                continue;
            }
            let del = pair_delta(domain, &p.x[i], &p.x[j]);
            let radsum = p.radius[i] + p.radius[j];
            if del.norm_squared() >= radsum * radsum {
                continue;
            }
            let given = films.liquid[d];
            films.content[q] += 100.0 * given / (films.density * films.volume[q]);
            films.liquid[q] += given;
            films.liquid[d] = 0.0;
            films.content[d] = 0.0;
            gave.push(d);
        }
    }
    gave
}
