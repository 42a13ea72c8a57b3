//! `region ID plane px py pz nx ny nz`: a half-space.

use super::{bad, no_more_args, Region, RegionContext};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::particles::Vec3;

/// Expected form.
pub const USAGE: &str = "region ID plane PX PY PZ NX NY NZ [side in|out] [units box|lattice]";

/// The half-space on the side the normal points to: inside when (x - point) · n >= 0, with
/// n the given normal divided by its length (the plane itself included). With `units
/// lattice` the point and the normal are both scaled component-wise by the x, y, z
/// spacings (as LIGGGHTS's manual says). Unbounded: no bounding box.
#[derive(Clone, Debug, PartialEq)]
pub struct Plane {
    /// A point on the plane (distance units).
    pub point: Vec3,
    /// Unit normal, pointing into the region.
    pub normal: Vec3,
}

impl Region for Plane {
    fn contains(&self, x: &Vec3) -> bool {
        let d = x - self.point;
        d.x * self.normal.x + d.y * self.normal.y + d.z * self.normal.z >= 0.0
    }

    fn bounding_box(&self) -> Option<(Vec3, Vec3)> {
        None
    }

    fn style(&self) -> &'static str {
        "plane"
    }

    fn clone_box(&self) -> Box<dyn Region> {
        Box::new(self.clone())
    }
}

/// Builds a plane from `px py pz nx ny nz`.
pub fn parse(a: Args, ctx: &RegionContext) -> DeckResult<Box<dyn Region>> {
    let mut point = Vec3::zeros();
    let mut normal = Vec3::zeros();
    for (d, c) in ["x", "y", "z"].into_iter().enumerate() {
        point[d] = ctx.length(&a, d, d, &format!("p{c}"))?;
    }
    for (d, c) in ["x", "y", "z"].into_iter().enumerate() {
        normal[d] = ctx.length(&a, 3 + d, d, &format!("n{c}"))?;
    }
    no_more_args(&a, 6)?;
    let length = (normal.x * normal.x + normal.y * normal.y + normal.z * normal.z).sqrt();
    if length == 0.0 {
        return Err(bad(&a, 3, "plane normal must not be zero"));
    }
    Ok(Box::new(Plane {
        point,
        normal: normal / length,
    }))
}
