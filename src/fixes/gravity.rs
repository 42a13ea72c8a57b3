//! `fix ID group gravity g vector|chute|spherical ...` (fix_gravity.html): a uniform
//! acceleration `a = g * direction`, applied as the force `f += m a` on each particle.

use super::FixHeader;
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::fix::{Fix, Stages, StepContext};
use crate::engine::parallel::block_len;
use crate::engine::particles::Vec3;
use crate::engine::Simulation;
use rayon::prelude::*;

/// The expected form.
pub const USAGE: &str = "fix ID group gravity G vector X Y Z | chute ANGLE | spherical PHI THETA";

/// Gravity on a group.
pub struct Gravity {
    id: String,
    group_bit: u32,
    /// Acceleration vector (length/time^2).
    acceleration: Vec3,
}

/// Parses the fix. The direction: `vector x y z` normalised; `chute angle` tilts -z toward +x
/// by `angle` degrees (`(sin a, 0, -cos a)`); `spherical phi theta` is
/// `(sin t cos p, sin t sin p, cos t)` in degrees.
pub fn new(_: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    let word = a.word(0, "gravity magnitude")?;
    if word.text.starts_with("v_") {
        return Err(word.error("not supported yet: fix gravity with a variable magnitude"));
    }
    let g = a.f64(0, "gravity magnitude")?;
    let style = a.choice(
        1,
        "gravity style",
        &["vector", "chute", "spherical", "gradient"],
    )?;
    let deg = std::f64::consts::PI / 180.0;
    let direction = match style {
        "vector" => {
            a.expect_count(5, 5)?;
            let v = Vec3::new(a.f64(2, "x")?, a.f64(3, "y")?, a.f64(4, "z")?);
            let length = v.norm();
            if length == 0.0 {
                return Err(a.words[2].error("the gravity direction vector is zero"));
            }
            v / length
        }
        "chute" => {
            a.expect_count(3, 3)?;
            let angle = a.f64(2, "chute angle")? * deg;
            Vec3::new(angle.sin(), 0.0, -angle.cos())
        }
        "spherical" => {
            a.expect_count(4, 4)?;
            let (phi, theta) = (a.f64(2, "phi")? * deg, a.f64(3, "theta")? * deg);
            Vec3::new(
                theta.sin() * phi.cos(),
                theta.sin() * phi.sin(),
                theta.cos(),
            )
        }
        _ => return Err(a.words[1].error("not supported yet: fix gravity gradient")),
    };
    Ok(Box::new(Gravity {
        id: h.id.clone(),
        group_bit: h.group_bit,
        acceleration: direction * g,
    }))
}

impl Fix for Gravity {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "gravity"
    }

    fn stages(&self) -> Stages {
        Stages::POST_FORCE
    }

    fn post_force(&mut self, ctx: &mut StepContext) {
        let threads = ctx.particle_threads();
        let p = &mut *ctx.particles;
        let n = p.len();
        let (a, bit) = (self.acceleration, self.group_bit);
        let (mask, mass, f) = (&p.mask[..n], &p.mass[..n], &mut p.f[..n]);
        // Independent per particle: blocks on several threads give the same forces.
        let pull = |mask: &[u32], mass: &[f64], f: &mut [Vec3]| {
            for ((&bits, &m), f) in mask.iter().zip(mass).zip(f) {
                if bits & bit != 0 {
                    *f += Vec3::new(m * a.x, m * a.y, m * a.z);
                }
            }
        };
        if threads {
            let len = block_len(f.len());
            (
                mask.par_chunks(len),
                mass.par_chunks(len),
                f.par_chunks_mut(len),
            )
                .into_par_iter()
                .for_each(|(mask, mass, f)| pull(mask, mass, f));
        } else {
            pull(mask, mass, f);
        }
    }
}
