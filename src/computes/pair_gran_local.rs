//! `compute ID group pair/gran/local [KEYWORD...]` (compute_pair_gran_local.html): one row per
//! touching particle pair (`r < R_i + R_j`, both particles in the group) of the pair style's
//! contact list, read by `dump local` as `c_ID[k]`.
//!
//! Columns, in this order whatever the order of the keywords (LIGGGHTS 3.8, observed):
//!
//! | keyword            | values | meaning                                                   |
//! |--------------------|--------|-----------------------------------------------------------|
//! | `pos`              | 6      | `x_i`, `x_j` (m); `x_j` is the image touching i           |
//! | `vel`              | 6      | `v_i`, `v_j` (m/s)                                        |
//! | `id`               | 3      | IDs of i and j, 1 if the contact crosses a periodic face  |
//! | `force`            | 3      | contact force on i (N)                                    |
//! | `force_normal`     | 3      | its normal part `(F·n) n`, `n = (x_i - x_j)/r`            |
//! | `force_tangential` | 3      | the rest, `F - (F·n) n`                                   |
//! | `torque`           | 3      | contact torque on i (N m)                                 |
//! | `history`          | h      | the stored contact history (the pair style's layout)      |
//! | `contactArea`      | 1      | `π a²`, `a² = (r² - (R_i-R_j)²)((R_i+R_j)² - r²) / (4r²)` |
//! | `delta`            | 1      | overlap `R_i + R_j - r` (m)                               |
//! | `contactPoint`     | 3      | `x_i - (R_i / (R_i + R_j)) (x_i - x_j)` (m)               |
//! | `heatFlux`         | 1      | conductive heat flow into i, `h_c (T_j - T_i)` (W)        |
//!
//! `a` is the radius of the circle where the two spheres' surfaces intersect, `contactPoint`
//! divides the centre line in the ratio of the radii (both checked against LIGGGHTS's
//! output). Without keywords: pos, vel, id, force, torque, history, contactArea (25 values
//! with tangential history), as in LIGGGHTS.
//!
//! `heatFlux` is the flow `fix heat/gran/conduction` computes for the contact
//! ([`crate::fixes::heat::conduction`]) from the current temperatures, so its sign says
//! which way the heat goes (negative: out of i); LIGGGHTS 3.8 puts it last, after
//! `contactPoint` (checked on a three-particle deck, values to all 6 printed digits). It
//! needs the heat fix: LIGGGHTS refuses it at the run's set-up, wetdem when the compute is
//! defined (the fix must come first).
//!
//! Forces are evaluated at output time from the current positions and velocities with the
//! histories read but not advanced, as LIGGGHTS does (and as the `run` set-up evaluates
//! them). Which particle of a pair is i follows wetdem's pair list; LIGGGHTS's neighbour
//! list may order a pair the other way (then the signs of force and torque swap with it).

use super::{Compute, ComputeHeader};
use crate::contact::PairContact;
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "compute ID group pair/gran/local [pos] [vel] [id] [force] [force_normal] [force_tangential] [torque] [history] [contactArea] [delta] [contactPoint] [heatFlux]";

/// The keywords in output order.
const KEYWORDS: [&str; 12] = [
    "pos",
    "vel",
    "id",
    "force",
    "force_normal",
    "force_tangential",
    "torque",
    "history",
    "contactArea",
    "delta",
    "contactPoint",
    "heatFlux",
];

/// What LIGGGHTS documents and wetdem does not compute: multisphere clump IDs (there are no
/// multisphere bodies in wetdem).
const NOT_YET: [&str; 1] = ["ms_id"];

/// Pair contact data.
pub struct PairGranLocal {
    id: String,
    group_bit: u32,
    /// Which of [`KEYWORDS`] are output.
    on: [bool; 12],
}

/// Parses the keywords.
pub fn new(sim: &Simulation, h: &ComputeHeader, a: Args) -> DeckResult<Box<dyn Compute>> {
    if sim.pair.is_none() {
        return Err(a
            .command
            .error("compute pair/gran/local needs a granular pair style")
            .hint("define 'pair_style gran ...' first"));
    }
    let mut on = [false; 12];
    for (i, word) in a.words.iter().enumerate() {
        if let Some(name) = NOT_YET.iter().find(|&&n| n == word.as_str()) {
            return Err(word.error(format!("not supported yet: compute pair/gran/local {name}")));
        }
        let keyword = a.choice(i, "compute pair/gran/local keyword", &KEYWORDS)?;
        if keyword == "heatFlux" && !sim.fixes.iter().any(|f| f.style().starts_with("heat/gran")) {
            return Err(word
                .error("compute pair/gran/local heatFlux needs the heat flows of a fix heat/gran/conduction")
                .hint("define 'fix ID group heat/gran/conduction ...' before this compute"));
        }
        on[KEYWORDS.iter().position(|&k| k == keyword).unwrap_or(0)] = true;
    }
    if a.is_empty() {
        for k in [
            "pos",
            "vel",
            "id",
            "force",
            "torque",
            "history",
            "contactArea",
        ] {
            on[KEYWORDS.iter().position(|&w| w == k).unwrap_or(0)] = true;
        }
    }
    Ok(Box::new(PairGranLocal {
        id: h.id.clone(),
        group_bit: h.group_bit,
        on,
    }))
}

impl PairGranLocal {
    /// The values of one contact, in column order; None if a requested value cannot be
    /// computed now (`heatFlux` after its fix was removed).
    fn row(&self, sim: &Simulation, c: &PairContact, out: &mut Vec<f64>) -> Option<()> {
        let p = &sim.particles;
        let (i, j) = (c.i, c.j);
        let xj = p.x[i] - c.delta;
        let r = c.delta.norm();
        let n = c.delta / r;
        let f = c.forces.fi;
        let f_normal = n * f.dot(&n);
        let (ri, rj) = (p.radius[i], p.radius[j]);
        let periodic = (p.x[i] - p.x[j] - c.delta).norm() > 0.0;
        for k in (0..KEYWORDS.len()).filter(|&k| self.on[k]) {
            match KEYWORDS[k] {
                "pos" => out.extend(p.x[i].iter().chain(xj.iter())),
                "vel" => out.extend(p.v[i].iter().chain(p.v[j].iter())),
                "id" => out.extend([
                    p.id[i] as f64,
                    p.id[j] as f64,
                    f64::from(u8::from(periodic)),
                ]),
                "force" => out.extend(f.iter()),
                "force_normal" => out.extend(f_normal.iter()),
                "force_tangential" => out.extend((f - f_normal).iter()),
                "torque" => out.extend(c.forces.ti.iter()),
                "history" => out.extend(&c.history),
                "contactArea" => {
                    let a2 = (r * r - (ri - rj) * (ri - rj)) * ((ri + rj) * (ri + rj) - r * r)
                        / (4.0 * r * r);
                    out.push(std::f64::consts::PI * a2);
                }
                "delta" => out.push(ri + rj - r),
                "contactPoint" => out.extend((p.x[i] - c.delta * (ri / (ri + rj))).iter()),
                _ => out.push(heat_flow(sim, c)?),
            }
        }
        Some(())
    }
}

/// The heat flow into i through contact `c`, from the first fix that conducts heat.
fn heat_flow(sim: &Simulation, c: &PairContact) -> Option<f64> {
    sim.fixes
        .iter()
        .find_map(|f| f.contact_heat_flow(&sim.particles, c.i, c.j, &c.delta))
}

impl Compute for PairGranLocal {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "pair/gran/local"
    }

    fn local_columns(&self, sim: &Simulation) -> Option<usize> {
        let history = sim
            .pair
            .as_ref()
            .and_then(|s| s.field.as_ref())
            .map_or(0, |f| f.history_len());
        let widths = [6, 6, 3, 3, 3, 3, 3, history, 1, 1, 3, 1];
        Some(
            (0..KEYWORDS.len())
                .filter(|&k| self.on[k])
                .map(|k| widths[k])
                .sum(),
        )
    }

    fn local(&self, sim: &Simulation) -> Option<Vec<f64>> {
        let style = sim.pair.as_ref()?;
        let (field, list) = (style.field.as_ref()?, style.list.as_ref()?);
        let domain = sim.domain.as_ref()?;
        let p = &sim.particles;
        if list.owners() != p.len() {
            return None;
        }
        let mut out = Vec::new();
        for c in field.pair_contacts(p, list, domain, sim.dt) {
            if p.mask[c.i] & p.mask[c.j] & self.group_bit != 0 {
                self.row(sim, &c, &mut out)?;
            }
        }
        Some(out)
    }
}
