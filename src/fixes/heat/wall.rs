//! Heat exchange of particles with a primitive wall held at a temperature (`fix wall/gran
//! ... temperature T_w [contact_area overlap|projection|constant A]`, manual
//! fix_wall_gran): every particle of the wall's group that touches the wall (gap <= 0)
//! gains `Q = h_c (T_w - T_p)` (W) in its `heatFlux`, with `h_c` of
//! [`super::conduction`] from the particle's and the wall type's `thermalConductivity` and
//! the wall contact area. The wall's temperature stays fixed; a negative `T_w` switches the
//! exchange off, as in LIGGGHTS.
//!
//! LIGGGHTS switches a wall's heat exchange on at the end of the wall's first run set-up,
//! so the set-up force pass of the first run adds no wall heat, and that of every later run
//! does (visible only in the `heatFlux` of the set-up output; the flux is reset before the
//! temperatures use it). [`WallHeat::active`] keeps that state.

use super::conduction::{self, WALL_AREA_CORRECTION, WALL_MIN_CONDUCTIVITY};
use super::{HEAT_FLUX, TEMP, WALL_COEFFICIENT};
use crate::contact::wall::{ContactArea, PrimitiveWall};
use crate::engine::fix::StepContext;
use crate::engine::particles::Particles;

/// A wall's heat exchange, rebuilt at each run's set-up.
#[derive(Clone, Debug, Default)]
pub struct WallHeat {
    /// Wall temperature (K).
    temperature: f64,
    area: ContactArea,
    /// `thermalConductivity` per type (W/(m K)).
    conductivity: Vec<f64>,
    /// Area correction factors per type pair (row-major), if the heat fix asks for them.
    overlap_ratio: Vec<f64>,
    ntypes: usize,
    /// Whether the exchange is on (after the wall's first run set-up).
    pub active: bool,
}

impl WallHeat {
    /// Reads the materials for a wall at `temperature` (K) of atom type `wall_type` at run
    /// set-up; `active` carries over from the previous run. Errors if the particles have no
    /// temperature (no `fix heat/gran`) or a property is missing.
    pub fn init(
        &mut self,
        temperature: f64,
        area: ContactArea,
        ctx: &StepContext,
    ) -> Result<(), String> {
        let p = &ctx.particles.properties;
        if p.get(TEMP).is_none() || p.get(HEAT_FLUX).is_none() {
            return Err(
                "'temperature' needs particle temperatures: define fix ID all \
                 heat/gran/conduction initial_temperature T0 (LIGGGHTS: Could not locate a \
                 fix/property storing value(s) for Temp)"
                    .into(),
            );
        }
        let n = ctx.ntypes;
        let k = ctx
            .properties
            .per_type("thermalConductivity", n, "fix wall/gran temperature")
            .map_err(|e| e.to_string())?;
        self.conductivity = k[..n].to_vec();
        self.overlap_ratio = match (ctx.properties.get(WALL_AREA_CORRECTION), ctx.pair) {
            (Some(_), Some(pair)) => conduction::area_correction(
                ctx.properties,
                n,
                pair.stress_strain_exponent(),
                "fix wall/gran temperature with area_correction",
            )?,
            _ => Vec::new(),
        };
        self.temperature = temperature;
        self.area = area;
        self.ntypes = n;
        Ok(())
    }

    /// Adds the wall's heat flows to the particles of `group_bit` touching `wall`
    /// (particle order, after the wall's force pass; one contribution per particle, so the
    /// sums per particle follow LIGGGHTS's order of walls).
    pub fn exchange(&self, p: &mut Particles, wall: &PrimitiveWall, group_bit: u32) {
        if !self.active {
            return;
        }
        let wall_type = wall.wall_type as usize - 1;
        let kw = self.conductivity[wall_type];
        let mut flux = std::mem::take(
            &mut p
                .properties
                .get_mut(HEAT_FLUX)
                .expect("checked at init")
                .values,
        );
        let mut coefficient = p
            .properties
            .get_mut(WALL_COEFFICIENT)
            .map(|c| std::mem::take(&mut c.values));
        let temp = &p.properties.get(TEMP).expect("checked at init").values;
        for i in 0..p.len() {
            if p.mask[i] & group_bit == 0 {
                continue;
            }
            let (gap, _) = wall.resolve(&p.x[i], p.radius[i]);
            if gap > wall.cutneighmax || gap > 0.0 {
                continue;
            }
            let itype = p.kind[i] as usize - 1;
            let mut overlap = -gap;
            if !self.overlap_ratio.is_empty() {
                overlap *= self.overlap_ratio[itype * self.ntypes + wall_type];
            }
            let area = conduction::wall_area(self.area, p.radius[i], overlap);
            let kp = self.conductivity[itype];
            let hc = if kp.abs() < WALL_MIN_CONDUCTIVITY || kw.abs() < WALL_MIN_CONDUCTIVITY {
                0.0
            } else {
                conduction::transfer_coefficient(kp, kw, area)
            };
            flux[i] += (self.temperature - temp[i]) * hc;
            if let Some(c) = coefficient.as_mut() {
                c[i] = hc;
            }
        }
        p.properties.get_mut(HEAT_FLUX).expect("checked").values = flux;
        if let Some(c) = coefficient {
            p.properties
                .get_mut(WALL_COEFFICIENT)
                .expect("taken")
                .values = c;
        }
    }
}
