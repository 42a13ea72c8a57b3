//! `cohesion easo/capillary/viscous`: a liquid bridge that forms on contact, pulls with
//! the capillary force of Soulie et al. (2006), damps with the viscous force of Nase et al.
//! (2001) and breaks at the rupture distance of Lian et al. (1993), handing its liquid back
//! to the two particles (docs/liquid-bridges.md; manual gran_cohesion_easo_capillary_viscous;
//! docs/dev/liggghts-behaviour.md section 15 for where LIGGGHTS 3.8 departs from the manual).

use super::liquid_bridge::{
    bridge_exists, bridge_state, film_volume, within_rupture_gap, BridgeParameters, BridgeScratch,
};
use super::CohesionModel;
use crate::contact::materials::Materials;
use crate::contact::record::{Contact, Forces};
use crate::contact::spec::ModelOptions;
use crate::contact::HistorySlot;
use crate::engine::particles::Particles;
use crate::liquid::LIQUID_CONTENT;
use std::sync::Arc;

/// The model's name in messages.
const MODEL: &str = "cohesion easo/capillary/viscous";

/// The Easo liquid bridge. History: one flag, 1 while a bridge exists.
#[derive(Clone, Debug)]
pub struct Easo {
    /// The shared liquid-bridge parameters.
    pub params: BridgeParameters,
}

impl Easo {
    /// Reads surfaceLiquidContentInitial, surfaceTension, fluidViscosity, contactAngle,
    /// minSeparationDistanceRatio and maxSeparationDistanceRatio (>= 1).
    pub fn new(options: &ModelOptions, m: &Materials) -> Result<Self, String> {
        Ok(Easo {
            params: BridgeParameters::new(options, m, MODEL)?,
        })
    }
}

/// The per-particle data of one easo force pass, read-only for its hooks (blocks of a
/// parallel pass share them), and the pass's ruptures.
#[derive(Debug, Default)]
pub struct EasoPass {
    /// Each particle's scaled film volume `film_volume(R, c)` (m³ × 1000): the same
    /// product for every contact of the particle, so computed once per pass.
    film: Arc<[f64]>,
    /// Each particle's `1 / R` (1/m), for the capillary force's `1 / R_2`.
    inv_radius: Arc<[f64]>,
    /// The ruptures of the pass (its contents are not used: easo reads `film`).
    bridges: BridgeScratch,
}

impl EasoPass {
    /// The films and inverse radii of `particles`, from their `surfaceLiquidContent`
    /// (zero if no liquid model created it).
    fn begin(particles: &Particles) -> Self {
        let content = particles.properties.get(LIQUID_CONTENT).map(|c| &c.values);
        let radius = particles.radius.iter();
        // Zipped, not indexed: the loop then has no bounds checks and runs four-wide.
        let film = match content {
            Some(c) => radius.zip(c).map(|(&r, &c)| film_volume(r, c)).collect(),
            None => radius.map(|&r| film_volume(r, 0.0)).collect(),
        };
        EasoPass {
            film,
            inv_radius: particles.radius.iter().map(|&r| 1.0 / r).collect(),
            bridges: BridgeScratch::default(),
        }
    }

    /// `(R_2, 1 / R_2)` of a contact, `R_2` the larger radius (m), as the capillary force
    /// takes them.
    #[inline(always)]
    pub fn larger_radius(&self, c: &Contact) -> (f64, f64) {
        if c.radi >= c.radj {
            (c.radi, self.inv_radius[c.i])
        } else {
            (c.radj, self.inv_radius[c.j])
        }
    }
}

/// The Easo bridge volume (LIGGGHTS 3.8; the manual's `0.05 (V_i + V_j)` is not what it
/// computes): each particle gives the part of its film `V_f` inside the cone towards the
/// other, `V_i,b = ½ V_f,i (1 - sqrt(1 - R_j²/(R_i+R_j)²))` and the same for j. Returns
/// `(V_i,b, V_j,b)` (m³ × 1000, see [`super::liquid_bridge`]).
#[inline(always)]
pub fn bridge_volumes(c: &Contact, s: &EasoPass) -> (f64, f64) {
    let (ri, rj) = (c.radi, c.radj);
    let (vi, vj) = (s.film[c.i], s.film[c.j]);
    let (cone_i, cone_j) = if ri == rj {
        // R²/(2R)² rounds to exactly 1/4 (2R and 4·fl(R²) are exact for any radius whose
        // square is a normal number): the same bits without the divisions and roots.
        let cone = 1.0 - (1.0 - 0.25_f64).sqrt();
        (cone, cone)
    } else {
        let rs2 = c.radsum * c.radsum;
        (
            1.0 - (1.0 - rj * rj / rs2).sqrt(),
            1.0 - (1.0 - ri * ri / rs2).sqrt(),
        )
    };
    (0.5 * vi * cone_i, 0.5 * vj * cone_j)
}

/// The Soulie et al. capillary force (N, negative = attractive) across the gap `s` (m),
/// manual: `F = -π γ sqrt(R_i R_j) (exp(A s/R_2 + B) + C)` with `R_2` the larger radius,
/// `V* = V_b/R_2³`, `A = -1.1 V*^-0.53`, `B = (-0.148 ln V* - 0.96) θ² - 0.0082 ln V* +
/// 0.48`, `C = 0.0018 ln V* + 0.078`. `gap = None` is contact (`s = 0`, the `A` term
/// dropped as LIGGGHTS does).
#[inline(always)]
pub fn capillary_force(
    p: &BridgeParameters,
    c: &Contact,
    (r2, r2inv): (f64, f64),
    bridge: f64,
    angle: f64,
    gap: Option<f64>,
) -> f64 {
    let scaled = bridge * r2inv * 0.001 * r2inv * r2inv;
    let ln = scaled.ln();
    let b = (-0.148 * ln - 0.96) * angle * angle - 0.0082 * ln + 0.48;
    let cc = 0.0018 * ln + 0.078;
    let exponent = match gap {
        None => b,
        Some(s) => -1.1 * scaled.powf(-0.53) * s / r2 + b,
    };
    // sqrt(fl(R²)) = R exactly in binary floating point (R² normal).
    let geometric_mean = if c.radi == c.radj {
        c.radi
    } else {
        (c.radi * c.radj).sqrt()
    };
    -std::f64::consts::PI * p.surface_tension * geometric_mean * (exponent.exp() + cc)
}

impl CohesionModel for Easo {
    const NAME: &'static str = "easo/capillary/viscous";
    const HISTORY: &'static [HistorySlot] = &[HistorySlot::Symmetric];
    type Scratch = EasoPass;

    fn range_factor(&self) -> f64 {
        self.params.range_factor()
    }

    fn begin(&self, particles: &Particles) -> EasoPass {
        EasoPass::begin(particles)
    }

    /// The hooks only read the films and record ruptures: blocks may run in parallel,
    /// sharing the pass's films.
    fn fork(&self, pass: &EasoPass) -> EasoPass {
        EasoPass {
            film: Arc::clone(&pass.film),
            inv_radius: Arc::clone(&pass.inv_radius),
            bridges: BridgeScratch::default(),
        }
    }

    fn join(&self, pass: &mut EasoPass, block: EasoPass) {
        pass.bridges.join(block.bridges);
    }

    /// Only a bridge formed on contact acts across the gap.
    #[inline(always)]
    fn acts_across_gap(&self, history: &[f64]) -> bool {
        bridge_exists(history[0])
    }

    /// Contact forms (or keeps) the bridge and applies the force at `s = 0`.
    #[inline(always)]
    fn touching(&self, c: &mut Contact, history: &mut [f64], s: &mut EasoPass, acc: &mut Forces) {
        let (vi, vj) = bridge_volumes(c, s);
        let bridge = vi + vj;
        let p = &self.params;
        let larger = s.larger_radius(c);
        p.touching(
            c,
            history,
            bridge,
            |c| capillary_force(p, c, larger, bridge, p.contact_angle(c), None),
            acc,
        );
    }

    /// A bridge formed on contact acts across the gap until it ruptures; then its liquid
    /// is redistributed ([`BridgeScratch::rupture`]). No bridge forms without contact
    /// (the pair loop only calls this for a pair with a bridge, see `acts_across_gap`).
    #[inline(always)]
    fn close(&self, c: &Contact, history: &mut [f64], s: &mut EasoPass, acc: &mut Forces) -> bool {
        let gap = c.r - (c.radi + c.radj);
        let (vi, vj) = bridge_volumes(c, s);
        let bridge = vi + vj;
        let p = &self.params;
        let angle = p.contact_angle(c);
        let larger = s.larger_radius(c);
        let state = bridge_state(
            true,
            gap,
            within_rupture_gap(gap, angle, bridge),
            p.max_gap(c),
        );
        p.across_gap(
            state,
            c,
            history,
            &mut s.bridges,
            bridge,
            (vi, vj),
            || capillary_force(p, c, larger, bridge, angle, Some(gap)),
            acc,
        )
    }

    fn end(&self, scratch: EasoPass, particles: &mut Particles) {
        scratch.bridges.end(particles);
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    proptest! {
        /// The equal-radius forms of `bridge_volumes` and `capillary_force` are those of
        /// the general formulas bit for bit, for radii from 1e-150 m to 1e150 m.
        #[test]
        fn equal_radii_give_the_general_formulas_bits(
            mantissa in 1.0f64..2.0,
            exponent in -498i32..498,
        ) {
            let r = mantissa * 2f64.powi(exponent);
            let radsum = r + r;
            let rs2 = radsum * radsum;
            let general = 1.0 - (1.0 - r * r / rs2).sqrt();
            let shortcut = 1.0 - (1.0 - 0.25_f64).sqrt();
            prop_assert_eq!(general.to_bits(), shortcut.to_bits());
            prop_assert_eq!((r * r).sqrt().to_bits(), r.to_bits());
        }
    }
}
