//! `region ID cone dim c1 c2 radlo radhi lo hi`: an axis-aligned truncated cone.

use super::{across, axis, bad, no_more_args, Region, RegionContext};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::particles::Vec3;

/// Expected form.
pub const USAGE: &str =
    "region ID cone x|y|z C1 C2 RADLO RADHI LO HI [side in|out] [units box|lattice]";

/// A truncated circular cone along `axis` through (c1, c2) (the other two dimensions as for
/// the cylinder), radius `radlo` at `x[axis] = lo` and `radhi` at `x[axis] = hi`. Inside when
/// `lo <= x[axis] <= hi` and `sqrt((x[d1] - c1)^2 + (x[d2] - c2)^2) <= r(x[axis])` with
/// `r(a) = radlo + (a - lo) (radhi - radlo) / (hi - lo)` (surface included). Radii >= 0, not
/// both 0; lo < hi. With `units lattice`, lo/hi are scaled by the axis spacing, c1, c2 by
/// their dimensions' spacings and both radii by the spacing of c1's dimension. LIGGGHTS 3.8
/// does not accept INF or EDGE here (although its manual says so), nor does wetdem.
#[derive(Clone, Debug, PartialEq)]
pub struct Cone {
    /// Axis dimension: 0, 1 or 2.
    pub axis: usize,
    /// Axis position in the two dimensions across the axis (distance units).
    pub center: [f64; 2],
    /// Radius at `lo` (distance units).
    pub radius_lo: f64,
    /// Radius at `hi` (distance units).
    pub radius_hi: f64,
    /// Extent along the axis (distance units), lo < hi.
    pub lo: f64,
    /// See `lo`.
    pub hi: f64,
}

impl Region for Cone {
    fn contains(&self, x: &Vec3) -> bool {
        let (d1, d2) = across(self.axis);
        let a = x[self.axis];
        if !(self.lo <= a && a <= self.hi) {
            return false;
        }
        let del1 = x[d1] - self.center[0];
        let del2 = x[d2] - self.center[1];
        let dist = (del1 * del1 + del2 * del2).sqrt();
        let radius = self.radius_lo
            + (a - self.lo) * (self.radius_hi - self.radius_lo) / (self.hi - self.lo);
        dist <= radius
    }

    fn bounding_box(&self) -> Option<(Vec3, Vec3)> {
        let (d1, d2) = across(self.axis);
        let r = self.radius_lo.max(self.radius_hi);
        let mut lo = Vec3::zeros();
        let mut hi = Vec3::zeros();
        lo[self.axis] = self.lo;
        hi[self.axis] = self.hi;
        lo[d1] = self.center[0] - r;
        hi[d1] = self.center[0] + r;
        lo[d2] = self.center[1] - r;
        hi[d2] = self.center[1] + r;
        Some((lo, hi))
    }

    fn style(&self) -> &'static str {
        "cone"
    }

    fn clone_box(&self) -> Box<dyn Region> {
        Box::new(self.clone())
    }
}

/// Builds a cone from `dim c1 c2 radlo radhi lo hi`.
pub fn parse(a: Args, ctx: &RegionContext) -> DeckResult<Box<dyn Region>> {
    let axis = axis(&a, 0)?;
    let (d1, d2) = across(axis);
    let c1 = ctx.length(&a, 1, d1, "c1")?;
    let c2 = ctx.length(&a, 2, d2, "c2")?;
    let radius_lo = ctx.length(&a, 3, d1, "radlo")?;
    let radius_hi = ctx.length(&a, 4, d1, "radhi")?;
    for i in [5, 6] {
        if let Some(w) = a.words.get(i) {
            if matches!(w.as_str(), "INF" | "EDGE") {
                return Err(w
                    .error(format!(
                        "region cone does not accept {} for lo or hi",
                        w.text
                    ))
                    .hint("LIGGGHTS 3.8 refuses it too; give a number"));
            }
        }
    }
    let lo = ctx.length(&a, 5, axis, "lo")?;
    let hi = ctx.length(&a, 6, axis, "hi")?;
    no_more_args(&a, 7)?;
    for (i, r) in [(3, radius_lo), (4, radius_hi)] {
        if r < 0.0 {
            return Err(bad(
                &a,
                i,
                format!("cone radius must not be negative, found {r}"),
            ));
        }
    }
    if radius_lo == 0.0 && radius_hi == 0.0 {
        return Err(bad(&a, 3, "cone radii must not both be 0"));
    }
    if lo >= hi {
        return Err(bad(
            &a,
            5,
            format!("cone lo = {lo} must be below hi = {hi}"),
        ));
    }
    Ok(Box::new(Cone {
        axis,
        center: [c1, c2],
        radius_lo,
        radius_hi,
        lo,
        hi,
    }))
}
