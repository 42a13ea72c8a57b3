//! What the two liquid-bridge models (`easo/capillary/viscous`, `washino/capillary/viscous`)
//! share: their material parameters, the per-pass liquid data, the viscous force, the
//! way their force is applied, the bridge state rule and the liquid split at rupture
//! (docs/liquid-bridges.md; manual gran_cohesion_easo_capillary_viscous,
//! gran_cohesion_washino_capillary_viscous; formulas and evaluation order as LIGGGHTS 3.8
//! computes them, docs/dev/liggghts-behaviour.md section 15).
//!
//! # Liquid volumes
//! The per-particle `surfaceLiquidContent` c is what the manual calls "volume % of the solid
//! volume". LIGGGHTS 3.8 evaluates the film volume as `1333.333333 π r³ c` and uses it as
//! 1000 × the liquid volume (`V_film = V_solid c` up to its rounded 4/3), i.e. its force
//! and rupture laws read c as a volume *fraction*; wetdem does the same so that its bridges
//! match LIGGGHTS's (the regression cases rupture at the distance this gives). The liquid
//! exchanged at rupture is a ratio of films, so the content bookkeeping is the same in
//! either reading. Below, `V` with the suffix 1000 is that scaled volume (m³ × 1000).

use crate::contact::materials::Materials;
use crate::contact::record::{Contact, Forces};
use crate::contact::spec::ModelOptions;
use crate::contact::surface;
use crate::engine::particles::{Particles, Vec3};
use crate::liquid::{LIQUID_CONTENT, LIQUID_FLUX};

/// LIGGGHTS's `4/3 · 1000`, written `1333.333333` in its source: the film volume of a
/// particle is `FILM_FACTOR π r³ c` (m³ × 1000, see the module doc).
pub const FILM_FACTOR: f64 = 1333.333333;

/// Bridges whose scaled volume is below this carry no force (LIGGGHTS `volBond1000 < 1e-14`,
/// m³ × 1000).
pub const MIN_BRIDGE_VOLUME: f64 = 1e-14;

/// The scaled film volume `FILM_FACTOR π r³ c` of a particle of radius `r` (m) with liquid
/// content `c` (m³ × 1000).
#[inline(always)]
pub fn film_volume(r: f64, content: f64) -> f64 {
    FILM_FACTOR * std::f64::consts::PI * r * r * r * content
}

/// Whether the bridge flag of a pair history says a bridge exists (LIGGGHTS
/// `compDouble(contflag, 1, 1e-6)`).
#[inline(always)]
pub fn bridge_exists(flag: f64) -> bool {
    (flag - 1.0).abs() < 1e-6
}

/// The material parameters of both liquid-bridge models (fix property/global).
#[derive(Clone, Debug)]
pub struct BridgeParameters {
    /// `surfaceTension` γ (N/m).
    pub surface_tension: f64,
    /// `fluidViscosity` η (Pa s).
    pub viscosity: f64,
    /// `contactAngle` θ per atom type (rad), index 0 = type 1. The deck gives degrees
    /// (0..180), converted as `θ = v π / 180` (LIGGGHTS `createContactAngle`).
    pub contact_angle: Vec<f64>,
    /// `minSeparationDistanceRatio`: the viscous force uses the gap `max(s, ratio R*)`.
    pub min_separation_ratio: f64,
    /// `maxSeparationDistanceRatio` m: bridges break beyond the gap `(m - 1)(R_i + R_j)`.
    pub max_separation_ratio: f64,
    /// `ln(1 / minSeparationDistanceRatio)`, precomputed as LIGGGHTS does.
    pub ln_inverse_min_ratio: f64,
    /// `tangential_reduce`: the touching capillary + normal viscous force is added to `Fn`.
    pub tangential_reduce: bool,
}

impl BridgeParameters {
    /// Reads the properties every liquid-bridge model needs; `model` names it in errors.
    /// `surfaceLiquidContentInitial` is required too (the transport step reads it).
    pub fn new(options: &ModelOptions, m: &Materials, model: &str) -> Result<Self, String> {
        m.scalar(crate::liquid::INITIAL_CONTENT, model)?;
        let surface_tension = m.scalar("surfaceTension", model)?;
        let viscosity = m.scalar("fluidViscosity", model)?;
        let degrees = m.per_type("contactAngle", model)?;
        m.check_range("contactAngle", &degrees, 0.0, 180.0)?;
        let contact_angle = degrees
            .iter()
            .map(|&d| d * std::f64::consts::PI / 180.0)
            .collect();
        let min_separation_ratio = m.scalar("minSeparationDistanceRatio", model)?;
        let max_separation_ratio = m.scalar("maxSeparationDistanceRatio", model)?;
        if max_separation_ratio < 1.0 {
            return Err(format!(
                "{model} requires maxSeparationDistanceRatio >= 1.0, but it is \
                 {max_separation_ratio}"
            ));
        }
        if min_separation_ratio <= 0.0 {
            return Err(format!(
                "{model} requires minSeparationDistanceRatio > 0, but it is \
                 {min_separation_ratio}"
            ));
        }
        Ok(BridgeParameters {
            surface_tension,
            viscosity,
            contact_angle,
            min_separation_ratio,
            max_separation_ratio,
            ln_inverse_min_ratio: (1.0 / min_separation_ratio).ln(),
            tangential_reduce: options.tangential_reduce,
        })
    }

    /// The effective contact angle of a pair (rad). LIGGGHTS 3.8 computes
    /// `0.5 θ_i θ_j` (a product, where the manuals write the mean `0.5 (θ_i + θ_j)`).
    #[inline(always)]
    pub fn contact_angle(&self, c: &Contact) -> f64 {
        0.5 * self.contact_angle[c.itype] * self.contact_angle[c.jtype]
    }

    /// The gap beyond which any bridge breaks: `(maxSeparationDistanceRatio - 1)(R_i + R_j)`
    /// (m).
    #[inline(always)]
    pub fn max_gap(&self, c: &Contact) -> f64 {
        (self.max_separation_ratio - 1.0) * (c.radi + c.radj)
    }

    /// The interaction range LIGGGHTS registers with the neighbour list:
    /// `1.1 maxSeparationDistanceRatio` times `R_i + R_j`.
    pub fn range_factor(&self) -> f64 {
        1.1 * self.max_separation_ratio
    }

    /// The viscous force of Nase et al. (manual; Shi & McCarthy 2008 eqs. 40, 41) for the
    /// dimensionless gap `s* = max(minSeparationDistanceRatio, s/R*)` given as its value and
    /// `ln(1/s*)`: returns `(F_n, F_t/v_t)` with the Stokes factor `k = -6 π η R*` (kg/s),
    /// `F_n = k v_n / s*` (N) and `F_t / v_t = (8/15 ln(1/s*) + 0.9588) k` (kg/s), 8/15
    /// written 0.5333333 as in LIGGGHTS.
    #[inline(always)]
    pub fn viscous(&self, c: &Contact, vn: f64, gap_ratio: f64, ln_inverse: f64) -> (f64, f64) {
        let stokes = -6.0 * std::f64::consts::PI * self.viscosity * c.reff;
        (
            stokes * vn / gap_ratio,
            (0.5333333 * ln_inverse + 0.9588) * stokes,
        )
    }

    /// The viscous force of a touching pair: `s* = minSeparationDistanceRatio`.
    #[inline(always)]
    pub fn viscous_touching(&self, c: &Contact) -> (f64, f64) {
        self.viscous(
            c,
            c.vn,
            self.min_separation_ratio,
            self.ln_inverse_min_ratio,
        )
    }

    /// The viscous force across a gap `s` (m): `s* = max(minSeparationDistanceRatio, s/R*)`.
    #[inline(always)]
    pub fn viscous_gap(&self, c: &Contact, gap: f64) -> (f64, f64) {
        let ratio = self.min_separation_ratio.max(gap / c.reff);
        // At the bound (most gaps of a bed), `ln(1/s*)` is the precomputed one: same bits.
        let ln_inverse = if ratio == self.min_separation_ratio {
            self.ln_inverse_min_ratio
        } else {
            (1.0 / ratio).ln()
        };
        self.viscous(c, c.vn, ratio, ln_inverse)
    }

    /// Applies a touching bridge's normal force `f_n` (capillary + viscous, N, negative =
    /// attractive) and tangential viscous coefficient `ft_over_vt` (kg/s) with the contact
    /// point velocity and lever arms of the record; `tangential_reduce` adds `f_n` to `Fn`.
    #[inline(always)]
    pub fn apply_touching(&self, c: &mut Contact, f_n: f64, ft_over_vt: f64, acc: &mut Forces) {
        if self.tangential_reduce {
            c.fn_ += f_n;
        }
        apply(c, acc, f_n, ft_over_vt, &c.vtr, c.cri, c.crj);
    }

    /// Applies the force of a bridge across a gap: LIGGGHTS evaluates the tangential
    /// velocity and the torques with the particle radii as lever arms, `w = (R_i ω_i + R_j
    /// ω_j)/r`, and never adds it to `Fn`.
    #[inline(always)]
    pub fn apply_close(c: &Contact, f_n: f64, ft_over_vt: f64, acc: &mut Forces) {
        let wr = Vec3::new(
            (c.radi * c.omega_i.x + c.radj * c.omega_j.x) * c.rinv,
            (c.radi * c.omega_i.y + c.radj * c.omega_j.y) * c.rinv,
            (c.radi * c.omega_i.z + c.radj * c.omega_j.z) * c.rinv,
        );
        let vtr = surface::tangential_velocity(c, &c.vr, &wr);
        apply(c, acc, f_n, ft_over_vt, &vtr, c.radi, c.radj);
    }
}

impl BridgeParameters {
    /// A touching pair: sets the bridge flag, and unless the bridge volume (m³ × 1000) is
    /// negligible applies `capillary` (N) plus the viscous force ([`Self::apply_touching`]).
    #[inline(always)]
    pub fn touching(
        &self,
        c: &mut Contact,
        history: &mut [f64],
        bridge: f64,
        capillary: impl FnOnce(&Contact) -> f64,
        acc: &mut Forces,
    ) {
        history[0] = 1.0;
        if bridge < MIN_BRIDGE_VOLUME {
            return;
        }
        let f_c = capillary(c);
        let (viscous, ft_over_vt) = self.viscous_touching(c);
        self.apply_touching(c, f_c + viscous, ft_over_vt, acc);
    }

    /// A pair across a gap in `state`: an active bridge keeps the flag and, unless
    /// negligible, applies `capillary` (N) plus the viscous force ([`Self::apply_close`]);
    /// a breaking one clears the flag and returns its liquid ([`BridgeScratch::rupture`],
    /// `given` = what each particle gave, m³ × 1000). Returns whether a force was added.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn across_gap(
        &self,
        state: BridgeState,
        c: &Contact,
        history: &mut [f64],
        s: &mut BridgeScratch,
        bridge: f64,
        given: (f64, f64),
        capillary: impl FnOnce() -> f64,
        acc: &mut Forces,
    ) -> bool {
        match state {
            BridgeState::Active => {
                history[0] = 1.0;
                if bridge < MIN_BRIDGE_VOLUME {
                    return false;
                }
                let gap = c.r - (c.radi + c.radj);
                let f_c = capillary();
                let (viscous, ft_over_vt) = self.viscous_gap(c, gap);
                Self::apply_close(c, f_c + viscous, ft_over_vt, acc);
                true
            }
            BridgeState::Breaks => {
                history[0] = 0.0;
                s.rupture(c, bridge, given.0, given.1);
                false
            }
            BridgeState::Absent => false,
        }
    }
}

/// Adds `F = f_n n + F_t` with `F_t = (F_t/v_t) v_tr` to i and `-F` to j, and the torques
/// `-c_i (n × F_t)` to i and `-c_j (n × F_t)` to j, each component summed as one term
/// (LIGGGHTS adds `fx = f_n n_x + F_t,x` in one go).
#[inline(always)]
fn apply(
    c: &Contact,
    acc: &mut Forces,
    f_n: f64,
    ft_over_vt: f64,
    vtr: &Vec3,
    lever_i: f64,
    lever_j: f64,
) {
    let n = c.en;
    let ft = Vec3::new(ft_over_vt * vtr.x, ft_over_vt * vtr.y, ft_over_vt * vtr.z);
    let tor = Vec3::new(
        n.y * ft.z - n.z * ft.y,
        n.z * ft.x - n.x * ft.z,
        n.x * ft.y - n.y * ft.x,
    );
    let f = Vec3::new(f_n * n.x + ft.x, f_n * n.y + ft.y, f_n * n.z + ft.z);
    acc.fi.x += f.x;
    acc.fi.y += f.y;
    acc.fi.z += f.z;
    acc.ti.x += -lever_i * tor.x;
    acc.ti.y += -lever_i * tor.y;
    acc.ti.z += -lever_i * tor.z;
    acc.fj.x -= f.x;
    acc.fj.y -= f.y;
    acc.fj.z -= f.z;
    acc.tj.x += -lever_j * tor.x;
    acc.tj.y += -lever_j * tor.y;
    acc.tj.z += -lever_j * tor.z;
}

/// What happens to a pair across a gap in one step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BridgeState {
    /// No bridge, none forms.
    Absent,
    /// A bridge exists (or forms) and acts.
    Active,
    /// The existing bridge breaks now; its liquid goes back to the particles.
    Breaks,
}

/// The rule of both models for a pair with a gap `s` (m): an existing bridge breaks when
/// `s > max_gap`; a bridge is (or becomes) active when `s < s_rupture` (`within_rupture`,
/// [`within_rupture_gap`]) and `s < max_gap`; otherwise an existing bridge breaks.
/// `s_rupture = (1 + θ/2) V_b^(1/3)` (Lian et al. 1993) with `V_b` the bridge volume (m³).
#[inline(always)]
pub fn bridge_state(exists: bool, gap: f64, within_rupture: bool, max_gap: f64) -> BridgeState {
    if gap > max_gap && exists {
        BridgeState::Breaks
    } else if within_rupture && gap < max_gap {
        BridgeState::Active
    } else if exists {
        BridgeState::Breaks
    } else {
        BridgeState::Absent
    }
}

/// The Lian rupture gap `(1 + θ/2) V_b^(1/3)` (m) of a bridge of scaled volume
/// `bridge_volume` (m³ × 1000): `(1 + 0.5 θ) cbrt(V_b,1000) 0.1`.
#[inline(always)]
pub fn rupture_gap(contact_angle: f64, bridge_volume: f64) -> f64 {
    (1.0 + 0.5 * contact_angle) * bridge_volume.cbrt() * 0.1
}

/// Relative margin of [`within_rupture_gap`]'s test on cubes, far above the rounding
/// errors of both sides (a few units of 2^-53 each) and far below any physical tolerance.
const CUBE_MARGIN: f64 = 1e-12;

/// Whether `gap < rupture_gap(contact_angle, bridge_volume)` (m), as that comparison
/// decides it, but without the cube root where the answer is certain: the rupture gap is
/// `a cbrt(V)` with `a = (1 + 0.5 θ) 0.1`, and since cubing is monotonic, `gap³` below
/// `a³ V` by more than `CUBE_MARGIN` (relative) means the gap is below it, above it by
/// more means above, whatever the last bits of either side. Only in between (a bridge within
/// 1e-12 of rupturing), for tiny or non-finite values, is the rupture gap computed.
#[inline(always)]
pub fn within_rupture_gap(gap: f64, contact_angle: f64, bridge_volume: f64) -> bool {
    let a = (1.0 + 0.5 * contact_angle) * 0.1;
    let cube = gap * gap * gap;
    let bound = a * a * a * bridge_volume;
    let margin = CUBE_MARGIN * bound.abs();
    if bound.abs() > 1e-200 && cube.abs() > 1e-200 || cube == 0.0 {
        if cube < bound - margin {
            return true;
        }
        if cube > bound + margin {
            return false;
        }
    }
    gap < rupture_gap(contact_angle, bridge_volume)
}

/// The liquid data of one force pass: the contents the bridges see (washino's
/// `limitLiquidContent` may lower them) and the liquid fluxes of the bridges that break.
#[derive(Clone, Debug, Default)]
pub struct BridgeScratch {
    /// `surfaceLiquidContent` per particle (%, see the module doc).
    pub content: Vec<f64>,
    /// The liquid-flux increments of the bridges that broke, `(particle, %/s)`, in the
    /// order of the pair loop (a few per step: recording them is cheaper than a flux per
    /// particle, and a parallel pass's blocks, joined in order, give the serial order).
    pub ruptures: Vec<(usize, f64)>,
    /// Whether `content` was changed and must be written back.
    pub content_changed: bool,
}

impl BridgeScratch {
    /// Snapshots the liquid contents (zero if no liquid model created them).
    pub fn begin(particles: &Particles) -> Self {
        let n = particles.len();
        let content = particles
            .properties
            .get(LIQUID_CONTENT)
            .map_or_else(|| vec![0.0; n], |c| c.values.clone());
        BridgeScratch {
            content,
            ruptures: Vec::new(),
            content_changed: false,
        }
    }

    /// Appends the ruptures of the next block of a parallel pass.
    pub fn join(&mut self, block: BridgeScratch) {
        self.ruptures.extend(block.ruptures);
    }

    /// Adds the pass's fluxes to `liquidFlux` (each particle's increments summed from zero
    /// in pair-loop order, then added) and writes back changed contents.
    pub fn end(self, particles: &mut Particles) {
        if let Some(column) = particles.properties.get_mut(LIQUID_FLUX) {
            if !self.ruptures.is_empty() {
                let mut flux = vec![0.0; column.values.len()];
                for &(i, df) in &self.ruptures {
                    flux[i] += df;
                }
                for (f, add) in column.values.iter_mut().zip(&flux) {
                    *f += add;
                }
            }
        }
        if self.content_changed {
            if let Some(column) = particles.properties.get_mut(LIQUID_CONTENT) {
                column.values = self.content;
            }
        }
    }

    /// The liquid redistribution at rupture: the bridge volume `bridge` is split between
    /// the particles in proportion to their solid volumes, `φ_i = 1/(1 + (R_j/R_i)³)`
    /// (LIGGGHTS 3.8; the manuals say "evenly"), each particle having given `given_i`,
    /// `given_j` to the bridge (all m³ × 1000). The change is recorded as a flux for this
    /// step, `Δc_i / Δt = (φ_i V_b - V_given,i) / (Δt FILM_FACTOR π R_i³)` (%/s), which the
    /// transport step applies (`crate::liquid::transport`). Conserves `Σ c_i R_i³` exactly
    /// up to round-off.
    pub fn rupture(&mut self, c: &Contact, bridge: f64, given_i: f64, given_j: f64) {
        let invdt = 1.0 / c.dt;
        let ratio = c.radj / c.radi;
        let split = 1.0 / (1.0 + ratio * ratio * ratio);
        let df_i = invdt * (split * bridge - given_i) / film_volume(c.radi, 1.0);
        let df_j = invdt * ((1.0 - split) * bridge - given_j) / film_volume(c.radj, 1.0);
        self.ruptures.push((c.i, df_i));
        self.ruptures.push((c.j, df_j));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The gap `k` units in the last place above (k > 0) or below the rupture gap.
    fn ulps_from(x: f64, k: i64) -> f64 {
        f64::from_bits((x.to_bits() as i64 + k) as u64)
    }

    #[test]
    fn the_rupture_test_decides_as_the_cube_root_at_the_boundary() {
        // Bridges of the bench decks and far beyond (m³ × 1000), angles 0..π.
        for &volume in &[1e-14, 3.3e-10, 2.1e-9, 1e-6, 0.7] {
            for &angle in &[0.0, 0.125, 0.5, 1.3, std::f64::consts::PI] {
                let rupture = rupture_gap(angle, volume);
                for k in -40..=40 {
                    let gap = ulps_from(rupture, k);
                    assert_eq!(
                        within_rupture_gap(gap, angle, volume),
                        gap < rupture,
                        "V {volume}, θ {angle}, gap {gap} ({k} ulps from {rupture})"
                    );
                }
            }
        }
    }

    #[test]
    fn the_rupture_test_handles_zero_negative_and_non_finite_values() {
        for (gap, volume) in [
            (0.0, 0.0),
            (0.0, 1e-12),
            (-1e-19, 1e-12),
            (1e-5, 0.0),
            (1e-5, -1e-9),
            (-1e-3, -1e-9),
            (1e-5, f64::NAN),
            (f64::NAN, 1e-9),
            (1e-5, f64::INFINITY),
            (1e-300, 1e-300),
        ] {
            assert_eq!(
                within_rupture_gap(gap, 0.5, volume),
                gap < rupture_gap(0.5, volume),
                "gap {gap}, V {volume}"
            );
        }
    }

    proptest! {
        /// Exactness: the same answer as `gap < rupture_gap` for any gap and bridge a bed
        /// can have, near the boundary (relative offsets down to 1e-16) and far from it.
        #[test]
        fn the_rupture_test_agrees_with_the_cube_root(
            volume in 1e-16f64..1e-3,
            angle in 0.0f64..std::f64::consts::PI,
            offset in -1e-3f64..1e-3,
            scale in -13i32..0,
        ) {
            let rupture = rupture_gap(angle, volume);
            let gap = rupture * (1.0 + offset * 10f64.powi(scale));
            prop_assert_eq!(within_rupture_gap(gap, angle, volume), gap < rupture);
        }
    }
}
