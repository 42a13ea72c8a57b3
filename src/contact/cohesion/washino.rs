//! `cohesion washino/capillary/viscous`: a liquid bridge that forms within the rupture
//! distance, pulls with the capillary force of Rabinovich et al. (2005), damps with the
//! viscous force of Nase et al. (2001) and breaks at the rupture distance of Lian et al.
//! (1993), handing its liquid back to the two particles (docs/liquid-bridges.md; manual
//! gran_cohesion_washino_capillary_viscous; docs/dev/liggghts-behaviour.md section 15).
//! Keywords: `limitLiquidContent` (per-type `maxLiquidContent` cap), `modifyLbVolume`
//! (`lbVolumeFraction` instead of 0.05), `tangential_reduce`.

use super::liquid_bridge::{
    bridge_exists, bridge_state, film_volume, rupture_gap, within_rupture_gap, BridgeParameters,
    BridgeScratch,
};
use super::CohesionModel;
use crate::contact::materials::Materials;
use crate::contact::record::{Contact, Forces};
use crate::contact::spec::ModelOptions;
use crate::contact::HistorySlot;
use crate::deck::numfmt::format_e;
use crate::engine::particles::Particles;

/// The model's name in messages.
const MODEL: &str = "cohesion washino/capillary/viscous";

/// The bridge's share of the two films without `modifyLbVolume` (manual default).
pub const DEFAULT_VOLUME_FRACTION: f64 = 0.05;

/// The Washino liquid bridge. History: one flag, 1 while a bridge exists.
#[derive(Clone, Debug)]
pub struct Washino {
    /// The shared liquid-bridge parameters (with `maxSeparationDistanceRatio` replaced when
    /// `limitLiquidContent` is on, see [`Washino::new`]).
    pub params: BridgeParameters,
    /// `lbVolumeFraction` f: the bridge volume is `f (V_f,i + V_f,j)`.
    pub volume_fraction: f64,
    /// `maxLiquidContent` per type (%) with `limitLiquidContent on`.
    pub max_content: Option<Vec<f64>>,
    /// The `maxSeparationDistanceRatio` replaced by `limitLiquidContent`: (given, used).
    pub replaced_max_ratio: Option<(f64, f64)>,
}

impl Washino {
    /// Reads the shared bridge properties; with `modifyLbVolume on` also `lbVolumeFraction
    /// scalar` in [0, 1], with `limitLiquidContent on` also `maxLiquidContent peratomtype`
    /// in [0, 1]. With `limitLiquidContent on` (and particles present), LIGGGHTS replaces
    /// `maxSeparationDistanceRatio` by the ratio a full bridge of the largest particles
    /// reaches: `1 + max_t ½ s_rupture,t / R_min` with `s_rupture,t` the Lian gap of
    /// `V_b = f · 2 · FILM_FACTOR π R_max³ maxLiquidContent_t` and angle `½ θ_t²`.
    pub fn new(options: &ModelOptions, m: &Materials) -> Result<Self, String> {
        let mut params = BridgeParameters::new(options, m, MODEL)?;
        let volume_fraction = if options.modify_lb_volume {
            let f = m.scalar("lbVolumeFraction", MODEL)?;
            m.check_range("lbVolumeFraction", &[f], 0.0, 1.0)?;
            f
        } else {
            DEFAULT_VOLUME_FRACTION
        };
        let mut replaced_max_ratio = None;
        let max_content = if options.limit_liquid_content {
            let max = m.per_type("maxLiquidContent", MODEL)?;
            m.check_range("maxLiquidContent", &max, 0.0, 1.0)?;
            if let Some((rmin, rmax)) = m.radii() {
                let ratio = max
                    .iter()
                    .zip(&params.contact_angle)
                    .map(|(&cmax, &theta)| {
                        let bridge = 2.0 * film_volume(rmax, cmax) * volume_fraction;
                        0.5 * rupture_gap(0.5 * theta * theta, bridge) / rmin
                    })
                    .fold(0.0, f64::max);
                replaced_max_ratio = Some((params.max_separation_ratio, 1.0 + ratio));
                params.max_separation_ratio = 1.0 + ratio;
            }
            Some(max)
        } else {
            None
        };
        Ok(Washino {
            params,
            volume_fraction,
            max_content,
            replaced_max_ratio,
        })
    }

    /// `limitLiquidContent`: lowers the contents of i and j to their type's
    /// `maxLiquidContent` (LIGGGHTS changes the particle's content itself, at every contact
    /// evaluation).
    #[inline(always)]
    fn limit(&self, c: &Contact, s: &mut BridgeScratch) {
        let Some(max) = &self.max_content else { return };
        for (k, t) in [(c.i, c.itype), (c.j, c.jtype)] {
            if s.content[k] > max[t] {
                s.content[k] = max[t];
                s.content_changed = true;
            }
        }
    }

    /// The films `(V_f,i, V_f,j)` and the bridge volume `f (V_f,i + V_f,j)` (m³ × 1000).
    #[inline(always)]
    fn volumes(&self, c: &Contact, s: &BridgeScratch) -> (f64, f64, f64) {
        let vi = film_volume(c.radi, s.content[c.i]);
        let vj = film_volume(c.radj, s.content[c.j]);
        (vi, vj, (vi + vj) * self.volume_fraction)
    }
}

/// The Rabinovich capillary force (N, negative = attractive) of a bridge of scaled volume
/// `bridge` (m³ × 1000) across the gap `s` > 0 (m), manual: `F = -2π R* γ (cos θ /
/// (1 + s/(2 d_sp)) + sin α sin(α + θ))` with `p = -1 + sqrt(1 + 2 V_b/(π R* s²))`,
/// `d_sp = ½ s p`, `α = sqrt(s/R* p)`.
#[inline(always)]
pub fn capillary_force_gap(
    p: &BridgeParameters,
    c: &Contact,
    bridge: f64,
    angle: f64,
    gap: f64,
) -> f64 {
    let pi = std::f64::consts::PI;
    let prefactor = -1.0 + (1.0 + 2.0 * bridge / (pi * c.reff * 1000.0 * gap * gap)).sqrt();
    let half_separation = 0.5 * gap * prefactor;
    let alpha = (gap / c.reff * prefactor).sqrt();
    -2.0 * pi
        * c.reff
        * p.surface_tension
        * (angle.cos() / (1.0 + gap / (2.0 * half_separation))
            + alpha.sin() * (alpha + angle).sin())
}

/// The Rabinovich capillary force of a touching pair (LIGGGHTS, Rabinovich eq. A11 with the
/// signed gap `s = r - R_i - R_j` <= 0): `F = -2π R* γ cos θ (1 - s sqrt(π R*/(2 V_b)))`.
#[inline(always)]
pub fn capillary_force_touching(p: &BridgeParameters, c: &Contact, bridge: f64, angle: f64) -> f64 {
    let pi = std::f64::consts::PI;
    let gap = c.r - (c.radi + c.radj);
    -2.0 * pi
        * c.reff
        * p.surface_tension
        * angle.cos()
        * (1.0 - gap * (1000.0 * pi * c.reff / (2.0 * bridge)).sqrt())
}

impl CohesionModel for Washino {
    const NAME: &'static str = "washino/capillary/viscous";
    const HISTORY: &'static [HistorySlot] = &[HistorySlot::Symmetric];
    type Scratch = BridgeScratch;
    const PER_PASS_STATE: bool = true;

    fn range_factor(&self) -> f64 {
        self.params.range_factor()
    }

    fn begin(&self, particles: &Particles) -> BridgeScratch {
        BridgeScratch::begin(particles)
    }

    #[inline(always)]
    fn touching(
        &self,
        c: &mut Contact,
        history: &mut [f64],
        s: &mut BridgeScratch,
        acc: &mut Forces,
    ) {
        self.limit(c, s);
        let (_, _, bridge) = self.volumes(c, s);
        let p = &self.params;
        p.touching(
            c,
            history,
            bridge,
            |c| capillary_force_touching(p, c, bridge, p.contact_angle(c)),
            acc,
        );
    }

    /// A bridge forms, acts or breaks by [`bridge_state`]; at rupture each particle gets
    /// back its share of the bridge volume ([`BridgeScratch::rupture`]).
    #[inline(always)]
    fn close(
        &self,
        c: &Contact,
        history: &mut [f64],
        s: &mut BridgeScratch,
        acc: &mut Forces,
    ) -> bool {
        let gap = c.r - (c.radi + c.radj);
        self.limit(c, s);
        let (vi, vj, bridge) = self.volumes(c, s);
        let p = &self.params;
        let angle = p.contact_angle(c);
        let exists = bridge_exists(history[0]);
        let state = bridge_state(
            exists,
            gap,
            within_rupture_gap(gap, angle, bridge),
            p.max_gap(c),
        );
        let f = self.volume_fraction;
        p.across_gap(
            state,
            c,
            history,
            s,
            bridge,
            (f * vi, f * vj),
            || capillary_force_gap(p, c, bridge, angle, gap),
            acc,
        )
    }

    fn end(&self, scratch: BridgeScratch, particles: &mut Particles) {
        scratch.end(particles);
    }

    fn notes(&self) -> Vec<String> {
        self.replaced_max_ratio
            .map(|(given, used)| {
                format!(
                    "maxLiquidContent was specified, resulting in maxSeparationDistanceRatio \
                     being overwritten by {} (was {})",
                    format_e(used, 6),
                    format_e(given, 6)
                )
            })
            .into_iter()
            .collect()
    }
}
