//! `region ID sphere x y z radius`: a ball.

use super::{bad, no_more_args, no_variable, Region, RegionContext};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::particles::Vec3;

/// Expected form.
pub const USAGE: &str = "region ID sphere X Y Z RADIUS [side in|out] [units box|lattice]";

/// A ball: inside when sqrt(dx^2 + dy^2 + dz^2) <= radius, d = x - centre (surface
/// included; the distance is compared, not its square, as LIGGGHTS does: the two differ by
/// rounding for points on the surface). With `units
/// lattice` the centre is scaled by the x, y, z spacings and the radius by the x spacing.
/// A radius of 0 is allowed (the single centre point), a negative one is not.
#[derive(Clone, Debug, PartialEq)]
pub struct Sphere {
    /// Centre (distance units).
    pub center: Vec3,
    /// Radius (distance units).
    pub radius: f64,
}

impl Region for Sphere {
    fn contains(&self, x: &Vec3) -> bool {
        let d = x - self.center;
        (d.x * d.x + d.y * d.y + d.z * d.z).sqrt() <= self.radius
    }

    /// Inside iff `|x - centre| + radius <= R`.
    fn contains_sphere(&self, x: &Vec3, radius: f64) -> bool {
        (x - self.center).norm() + radius <= self.radius
    }

    fn bounding_box(&self) -> Option<(Vec3, Vec3)> {
        let r = Vec3::repeat(self.radius);
        Some((self.center - r, self.center + r))
    }

    fn style(&self) -> &'static str {
        "sphere"
    }

    fn clone_box(&self) -> Box<dyn Region> {
        Box::new(self.clone())
    }
}

/// Builds a sphere from `x y z radius`.
pub fn parse(a: Args, ctx: &RegionContext) -> DeckResult<Box<dyn Region>> {
    let mut center = Vec3::zeros();
    for (d, what) in ["x", "y", "z"].into_iter().enumerate() {
        center[d] = ctx.length(&a, d, d, &format!("centre {what}"))?;
    }
    no_variable(&a, 3)?;
    let radius = ctx.length(&a, 3, 0, "radius")?;
    no_more_args(&a, 4)?;
    if radius < 0.0 {
        return Err(bad(
            &a,
            3,
            format!("sphere radius must not be negative, found {radius}"),
        ));
    }
    Ok(Box::new(Sphere { center, radius }))
}
