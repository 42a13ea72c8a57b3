//! `region ID cylinder dim c1 c2 radius lo hi`: an axis-aligned circular cylinder.

use super::{across, axis, bad, no_more_args, no_variable, Region, RegionContext};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::particles::Vec3;

/// Expected form.
pub const USAGE: &str =
    "region ID cylinder x|y|z C1 C2 RADIUS LO HI [side in|out] [units box|lattice]";

/// A circular cylinder along axis `axis` (0, 1, 2 for x, y, z) through (c1, c2) in the two
/// other dimensions (x: y z; y: x z; z: x y): inside when `lo <= x[axis] <= hi` and
/// `sqrt((x[d1] - c1)^2 + (x[d2] - c2)^2) <= radius` (surface included; the distance is
/// compared, not its square, as LIGGGHTS does). lo and hi may be `INF`
/// or `EDGE`. With `units lattice`, lo/hi are scaled by the spacing along the axis, c1 and
/// c2 by the spacings of their dimensions, and the radius by the spacing of c1's dimension.
/// LIGGGHTS accepts lo > hi (an empty region), and so does wetdem.
#[derive(Clone, Debug, PartialEq)]
pub struct Cylinder {
    /// Axis dimension: 0, 1 or 2.
    pub axis: usize,
    /// Axis position in the first and second dimension across the axis (distance units).
    pub center: [f64; 2],
    /// Radius (distance units), > 0.
    pub radius: f64,
    /// Extent along the axis (distance units).
    pub lo: f64,
    /// See `lo`.
    pub hi: f64,
}

impl Region for Cylinder {
    fn contains(&self, x: &Vec3) -> bool {
        let (d1, d2) = across(self.axis);
        let a = x[self.axis];
        let del1 = x[d1] - self.center[0];
        let del2 = x[d2] - self.center[1];
        self.lo <= a && a <= self.hi && (del1 * del1 + del2 * del2).sqrt() <= self.radius
    }

    /// Inside iff `lo + r <= a <= hi - r` along the axis and the distance from the axis
    /// plus `r` is at most the cylinder's radius.
    fn contains_sphere(&self, x: &Vec3, radius: f64) -> bool {
        let (d1, d2) = across(self.axis);
        let a = x[self.axis];
        let off = (x[d1] - self.center[0]).hypot(x[d2] - self.center[1]);
        self.lo + radius <= a && a <= self.hi - radius && off + radius <= self.radius
    }

    fn bounding_box(&self) -> Option<(Vec3, Vec3)> {
        let (d1, d2) = across(self.axis);
        let mut lo = Vec3::zeros();
        let mut hi = Vec3::zeros();
        lo[self.axis] = self.lo;
        hi[self.axis] = self.hi;
        lo[d1] = self.center[0] - self.radius;
        hi[d1] = self.center[0] + self.radius;
        lo[d2] = self.center[1] - self.radius;
        hi[d2] = self.center[1] + self.radius;
        Some((lo, hi))
    }

    fn style(&self) -> &'static str {
        "cylinder"
    }

    fn clone_box(&self) -> Box<dyn Region> {
        Box::new(self.clone())
    }
}

/// Builds a cylinder from `dim c1 c2 radius lo hi`.
pub fn parse(a: Args, ctx: &RegionContext) -> DeckResult<Box<dyn Region>> {
    let axis = axis(&a, 0)?;
    let (d1, d2) = across(axis);
    let c1 = ctx.length(&a, 1, d1, "c1")?;
    let c2 = ctx.length(&a, 2, d2, "c2")?;
    no_variable(&a, 3)?;
    let radius = ctx.length(&a, 3, d1, "radius")?;
    let lo = ctx.bound(&a, 4, axis, false, "lo")?;
    let hi = ctx.bound(&a, 5, axis, true, "hi")?;
    no_more_args(&a, 6)?;
    if radius <= 0.0 {
        return Err(bad(
            &a,
            3,
            format!("cylinder radius must be positive, found {radius}"),
        ));
    }
    Ok(Box::new(Cylinder {
        axis,
        center: [c1, c2],
        radius,
        lo,
        hi,
    }))
}
