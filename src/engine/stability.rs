//! Time scales of granular contacts and the set-up warnings built on them
//! (docs/dev/liggghts-behaviour.md section 11; fix_check_timestep_gran.html).
//!
//! * Rayleigh time of a particle (time units), the period of a surface wave across it:
//!   `G = Y / (2 (nu + 1))`, `t_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766)` with the
//!   Young's modulus `Y` and Poisson ratio `nu` of its type (`fix property/global
//!   youngsModulus / poissonsRatio peratomtype`).
//! * Hertz time of a particle, the duration of a Hertzian impact of the particle on itself at
//!   the relative speed `v_rel`: `m = 4/3 R^3 pi rho` (the whole particle's mass),
//!   `R' = R/2`, `t_H = 2.87 (m^2 / (R' Y*^2 v_rel))^0.2` with `Y* = Y*[t][t]` of the pair
//!   model; `v_rel = 2 max|v|`, and `t_H = 1e6` when nothing moves.
//!
//! `fix check/timestep/gran` reports `dt/t_R` and `dt/t_H` (minimum times over its group)
//! every N steps. Independently of that fix, every run set-up warns when
//! `dt > 0.2 t_R` ([`RAYLEIGH_LIMIT`]) or `dt > 0.1 t_H` ([`HERTZ_LIMIT`]) over all particles,
//! printing the same percentages check/timestep/gran prints, and when a particle pair
//! overlaps by more than 10 % of the smaller radius ([`OVERLAP_LIMIT`]).

use super::global_properties::GlobalProperties;
use super::particles::Particles;
use super::Simulation;
use crate::contact::geometry::pair_delta;
use crate::contact::ForceField;
use crate::deck::diagnostic::Diagnostic;
use crate::deck::numfmt::{format_f, format_g};

/// Set-up warning threshold for `dt / t_R` (20 %). Rayleigh-time rules of thumb for DEM
/// ask for 10-40 %; `fix check/timestep/gran 1000 0.2 0.1` reports the same comparison.
pub const RAYLEIGH_LIMIT: f64 = 0.2;
/// Set-up warning threshold for `dt / t_H` (10 %: fewer than ten steps per impact).
pub const HERTZ_LIMIT: f64 = 0.1;
/// Set-up warning threshold for an overlap as a fraction of the smaller radius (10 %).
pub const OVERLAP_LIMIT: f64 = 0.1;

/// The Hertz time when the relative speed is zero (LIGGGHTS's placeholder).
const NO_IMPACT_TIME: f64 = 1.0e6;

/// `t_R` of one particle (see the module documentation).
pub fn rayleigh_time(radius: f64, density: f64, youngs: f64, poisson: f64) -> f64 {
    let shear = youngs / (2.0 * (poisson + 1.0));
    std::f64::consts::PI * radius * (density / shear).sqrt() / (0.1631 * poisson + 0.8766)
}

/// `t_H` of one particle hitting itself at `v_rel` (see the module documentation).
pub fn hertz_time(radius: f64, density: f64, y_eff: f64, v_rel: f64) -> f64 {
    if v_rel == 0.0 {
        return NO_IMPACT_TIME;
    }
    let mass = 4.0 / 3.0 * radius * radius * radius * std::f64::consts::PI * density;
    let r_eff = 0.5 * radius;
    2.87 * (mass * mass / (r_eff * y_eff * y_eff * v_rel)).powf(0.2)
}

/// The smallest time scales over a set of particles, with the index of the particle that
/// sets each.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeScales {
    /// Minimum Rayleigh time and its particle.
    pub rayleigh: (f64, usize),
    /// Minimum Hertz time and its particle (`None` when nothing moves).
    pub hertz: (f64, Option<usize>),
    /// The relative speed the Hertz time assumes: `2 max(|v|, vmax_floor)`.
    pub v_rel: f64,
    /// The smallest radius.
    pub r_min: f64,
}

/// The time scales of the particles in `group_bit` (`None` if there are none), with speeds
/// of at least `vmax_floor` (`fix check/timestep/gran vmax`). Needs the pair model's `Y*`
/// and the per-type `youngsModulus` and `poissonsRatio`.
pub fn time_scales(
    p: &Particles,
    group_bit: u32,
    properties: &GlobalProperties,
    ntypes: usize,
    pair: &dyn ForceField,
    vmax_floor: f64,
) -> Result<Option<TimeScales>, String> {
    let needed_by = "the Rayleigh time of fix check/timestep/gran";
    let youngs = properties
        .per_type("youngsModulus", ntypes, needed_by)
        .map_err(|e| e.to_string())?;
    let poisson = properties
        .per_type("poissonsRatio", ntypes, needed_by)
        .map_err(|e| e.to_string())?;
    let members: Vec<usize> = (0..p.len())
        .filter(|&i| p.mask[i] & group_bit != 0)
        .collect();
    if members.is_empty() {
        return Ok(None);
    }
    let vmax = members
        .iter()
        .map(|&i| p.v[i].norm())
        .fold(vmax_floor, f64::max);
    let v_rel = 2.0 * vmax;
    let mut scales = TimeScales {
        rayleigh: (f64::INFINITY, members[0]),
        hertz: (NO_IMPACT_TIME, None),
        v_rel,
        r_min: f64::INFINITY,
    };
    for &i in &members {
        let t = p.kind[i] as usize - 1;
        let (r, rho) = (p.radius[i], p.density[i]);
        scales.r_min = scales.r_min.min(r);
        let t_r = rayleigh_time(r, rho, youngs[t], poisson[t]);
        if t_r < scales.rayleigh.0 {
            scales.rayleigh = (t_r, i);
        }
        if v_rel > 0.0 {
            let y_eff = pair.effective_youngs_modulus(p.kind[i], p.kind[i]).ok_or(
                "the pair model has no Young's modulus (use hertz, hooke or hooke/hysteresis)",
            )?;
            let t_h = hertz_time(r, rho, y_eff, v_rel);
            if scales.hertz.1.is_none() || t_h < scales.hertz.0 {
                scales.hertz = (t_h, Some(i));
            }
        }
    }
    Ok(Some(scales))
}

impl Simulation {
    /// The run set-up warnings: a timestep above [`RAYLEIGH_LIMIT`] of the Rayleigh time or
    /// [`HERTZ_LIMIT`] of the Hertz time (when the pair model has a Young's modulus, the
    /// materials are defined and some fix moves the particles: in a fixed bed, e.g. one
    /// drying with an evaporation timestep of seconds, no contact can go unstable), and
    /// pairs overlapping by more than [`OVERLAP_LIMIT`] of the smaller radius (from the pair
    /// list just built).
    pub(super) fn stability_warnings(&self) -> Vec<Diagnostic> {
        let mut warnings = Vec::new();
        let Some(pair) = &self.pair else {
            return warnings;
        };
        let moving = self.fixes.iter().any(|f| f.integrates_positions());
        if let Some(field) = pair.field.as_deref().filter(|_| moving) {
            let p = &self.particles;
            if let Ok(Some(s)) = time_scales(p, 1, &self.global_properties, self.ntypes, field, 0.0)
            {
                let mut parts = Vec::new();
                let (t_r, i) = s.rayleigh;
                if self.dt > RAYLEIGH_LIMIT * t_r {
                    parts.push(format!(
                        "{} % of the Rayleigh time {} of particle {} (limit {} %)",
                        format_f(100.0 * self.dt / t_r, 6),
                        format_g(t_r, 6),
                        p.id[i],
                        format_g(100.0 * RAYLEIGH_LIMIT, 6)
                    ));
                }
                if let (t_h, Some(i)) = s.hertz {
                    if self.dt > HERTZ_LIMIT * t_h {
                        parts.push(format!(
                            "{} % of the Hertz time {} of particle {} at the relative speed {} \
                             (limit {} %)",
                            format_f(100.0 * self.dt / t_h, 6),
                            format_g(t_h, 6),
                            p.id[i],
                            format_g(s.v_rel, 6),
                            format_g(100.0 * HERTZ_LIMIT, 6)
                        ));
                    }
                }
                if !parts.is_empty() {
                    warnings.push(
                        Diagnostic::warning(format!(
                            "timestep too large for the contact stiffness at step {}: dt = {} is {}",
                            self.step,
                            format_g(self.dt, 6),
                            parts.join(" and ")
                        ))
                        .hint("reduce the timestep; fix check/timestep/gran reports these fractions during a run"),
                    );
                }
            }
        }
        if let (Some(list), Some(domain)) = (&pair.list, &self.domain) {
            warnings.extend(self.overlap_warning(list, domain));
        }
        warnings
    }

    /// One warning for all listed pairs overlapping by more than [`OVERLAP_LIMIT`] of the
    /// smaller radius, naming the pair with the largest relative overlap.
    fn overlap_warning(
        &self,
        list: &crate::contact::PairList,
        domain: &super::domain::Domain,
    ) -> Option<Diagnostic> {
        let p = &self.particles;
        if list.owners() != p.len() {
            return None;
        }
        let mut count = 0;
        let mut worst: Option<(f64, f64, usize, usize)> = None;
        for i in 0..p.len() {
            for k in list.range_of(i) {
                let j = list.partner(k);
                let r = pair_delta(domain, &p.x[i], &p.x[j]).norm();
                let overlap = p.radius[i] + p.radius[j] - r;
                let fraction = overlap / p.radius[i].min(p.radius[j]);
                if fraction > OVERLAP_LIMIT {
                    count += 1;
                    if worst.is_none_or(|w| fraction > w.0) {
                        worst = Some((fraction, overlap, i, j));
                    }
                }
            }
        }
        let (fraction, overlap, i, j) = worst?;
        let (a, b) = (p.id[i].min(p.id[j]), p.id[i].max(p.id[j]));
        Some(
            Diagnostic::warning(format!(
                "{count} particle pair(s) overlap by more than {} % of the smaller radius at \
                 step {}; the largest: particles {a} and {b} overlap by {} ({} % of the smaller \
                 radius)",
                format_g(100.0 * OVERLAP_LIMIT, 6),
                self.step,
                format_g(overlap, 6),
                format_f(100.0 * fraction, 1)
            ))
            .hint("large initial overlaps give large repulsive forces; check the positions and diameters"),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_scales_reproduce_the_wall_drop_percentages_liggghts_prints() {
        // doc 11: Y 5e6, nu 0.45, rho 2500, R 5 mm, dt 1e-5, |v| = 1.0981 at step 1000:
        // LIGGGHTS prints 1.588245 % (rayleigh) and 0.694622 % (hertz).
        let t_r = rayleigh_time(0.005, 2500.0, 5.0e6, 0.45);
        assert_eq!(format_f(100.0 * 1.0e-5 / t_r, 6), "1.588245");
        let y_eff = 1.0 / (2.0 * (1.0 - 0.45f64.powi(2)) / 5.0e6);
        let t_h = hertz_time(0.005, 2500.0, y_eff, 2.0 * 1.0981);
        assert_eq!(format_f(100.0 * 1.0e-5 / t_h, 6), "0.694622");
        assert_eq!(hertz_time(0.005, 2500.0, y_eff, 0.0), 1.0e6);
    }
}
