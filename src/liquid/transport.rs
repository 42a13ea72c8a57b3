//! The liquid transport step (LIGGGHTS `fix transportequation/scalar` with quantity
//! `surfaceLiquidContent`, flux `liquidFlux`, source `liquidSource`, no capacity):
//! `dc_i/dt = q_i + s_i`, integrated explicitly once per step as `c_i += (q_i + s_i) Δt`
//! with c in % of the solid volume, q and s in %/s. The bridge models fill q during the
//! force pass; s is the user's (`set ... property/atom liquidSource`).
//!
//! Conservation: a bridge rupture gives `q_i V_i + q_j V_j = 0` up to round-off
//! (`crate::contact::cohesion::liquid_bridge`), so `Σ c_i V_i` (V the solid volume) is
//! unchanged by transport without sources; [`LiquidTransport::total_volume`] is that sum.

use super::{LIQUID_CONTENT, LIQUID_FLUX, LIQUID_SOURCE};
use crate::engine::particles::{sphere_volume, Particles};

/// The transport step for the particles of a group.
#[derive(Clone, Copy, Debug)]
pub struct LiquidTransport {
    /// The group's bit (LIGGGHTS's implicit fix acts on `all`).
    pub group_bit: u32,
}

impl LiquidTransport {
    /// Creates `surfaceLiquidContent` (filled with `initial`, %), `liquidFlux` and
    /// `liquidSource` (zero) unless they exist.
    pub fn create_columns(p: &mut Particles, initial: f64) {
        p.add_property(LIQUID_CONTENT, 1, initial);
        p.add_property(LIQUID_FLUX, 1, 0.0);
        p.add_property(LIQUID_SOURCE, 1, 0.0);
    }

    /// Start of a step: the fluxes of the group are cleared (sources are kept).
    pub fn clear_fluxes(&self, p: &mut Particles) {
        let Some(flux) = p.properties.get_mut(LIQUID_FLUX) else {
            return;
        };
        for (q, &mask) in flux.values.iter_mut().zip(&p.mask) {
            if mask & self.group_bit != 0 {
                *q = 0.0;
            }
        }
    }

    /// End of a step: `c_i += (q_i + s_i) Δt` for the group. Returns the indices of the
    /// particles whose content went from >= 0 to below zero in this update (more liquid
    /// left them than they carried), for the caller to report.
    pub fn advance(&self, p: &mut Particles, dt: f64) -> Vec<usize> {
        let columns = [LIQUID_FLUX, LIQUID_SOURCE, LIQUID_CONTENT];
        if columns.iter().any(|name| p.properties.get(name).is_none()) {
            return Vec::new();
        }
        let mut content = p.properties.take(LIQUID_CONTENT);
        let flux = &p.properties.get(LIQUID_FLUX).expect("checked").values;
        let source = &p.properties.get(LIQUID_SOURCE).expect("checked").values;
        let mut negative = Vec::new();
        let rates = flux.iter().zip(source).zip(&p.mask).enumerate();
        for (c, (i, ((&q, &s), &mask))) in content.iter_mut().zip(rates) {
            // Without a branch on the group, so that the loop streams.
            let before = *c;
            let after = before + (q + s) * dt;
            let member = mask & self.group_bit != 0;
            *c = if member { after } else { before };
            if member && after < 0.0 && before >= 0.0 {
                negative.push(i);
            }
        }
        p.properties.put(LIQUID_CONTENT, content);
        negative
    }

    /// `Σ c_i` over all particles (%): LIGGGHTS's scalar of the transport fix.
    pub fn total_content(p: &Particles) -> f64 {
        p.properties
            .get(LIQUID_CONTENT)
            .map_or(0.0, |c| c.values.iter().fold(0.0, |a, b| a + b))
    }

    /// `Σ c_i V_i` over all particles, V the solid volume (% m³; the liquid volume in m³
    /// under the manual's reading of c is this / 100): constant under transport without
    /// sources.
    pub fn total_volume(p: &Particles) -> f64 {
        p.properties.get(LIQUID_CONTENT).map_or(0.0, |c| {
            c.values
                .iter()
                .zip(&p.radius)
                .fold(0.0, |a, (c, &r)| a + c * sphere_volume(r))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::particles::{NewParticle, Vec3};

    fn particles(radii: &[f64]) -> Particles {
        let mut p = Particles::default();
        for (k, &radius) in radii.iter().enumerate() {
            p.push(NewParticle {
                id: 0,
                kind: 1,
                x: Vec3::new(k as f64, 0.0, 0.0),
                radius,
                density: 1000.0,
            });
        }
        LiquidTransport::create_columns(&mut p, 1.0);
        p
    }

    fn set(p: &mut Particles, name: &str, values: &[f64]) {
        p.properties.get_mut(name).unwrap().values = values.to_vec();
    }

    #[test]
    fn a_step_adds_flux_and_source_times_dt_and_clearing_keeps_sources() {
        let mut p = particles(&[1e-3, 8e-4]);
        set(&mut p, LIQUID_FLUX, &[-100.0, 50.0]);
        set(&mut p, LIQUID_SOURCE, &[0.0, 10.0]);
        let t = LiquidTransport { group_bit: 1 };
        assert!(t.advance(&mut p, 1e-3).is_empty());
        // exact in binary: 1 - 0.1 and 1 + 0.06 are what the formula gives, to round-off
        let c = &p.properties.get(LIQUID_CONTENT).unwrap().values;
        assert_eq!(c, &[1.0 + -100.0 * 1e-3, 1.0 + 60.0 * 1e-3]);
        t.clear_fluxes(&mut p);
        assert_eq!(p.properties.get(LIQUID_FLUX).unwrap().values, [0.0, 0.0]);
        assert_eq!(p.properties.get(LIQUID_SOURCE).unwrap().values, [0.0, 10.0]);
    }

    #[test]
    fn particles_outside_the_group_keep_their_content() {
        let mut p = particles(&[1e-3, 1e-3]);
        p.mask[1] = 0;
        set(&mut p, LIQUID_SOURCE, &[1.0, 1.0]);
        LiquidTransport { group_bit: 1 }.advance(&mut p, 1.0);
        assert_eq!(p.properties.get(LIQUID_CONTENT).unwrap().values, [2.0, 1.0]);
    }

    #[test]
    fn negative_content_is_reported_once_when_it_appears() {
        let mut p = particles(&[1e-3, 1e-3]);
        set(&mut p, LIQUID_FLUX, &[-2.0, 0.0]);
        let t = LiquidTransport { group_bit: 1 };
        assert_eq!(t.advance(&mut p, 1.0), vec![0]);
        assert!(
            t.advance(&mut p, 1.0).is_empty(),
            "already negative: reported before"
        );
    }

    #[test]
    fn volume_weighted_fluxes_conserve_the_total_liquid() {
        // q_i V_i + q_j V_j = 0: the bridge rupture's rule
        let mut p = particles(&[1e-3, 8e-4]);
        let ratio = (8e-4f64 / 1e-3).powi(3);
        set(&mut p, LIQUID_FLUX, &[-ratio * 1234.5, 1234.5]);
        let before = LiquidTransport::total_volume(&p);
        LiquidTransport { group_bit: 1 }.advance(&mut p, 1e-6);
        let after = LiquidTransport::total_volume(&p);
        // tolerance: a few ulps of the sum (two products and one addition)
        assert!(
            ((after - before) / before).abs() < 1e-15,
            "{before} -> {after}"
        );
    }
}
