//! `region ID prism xlo xhi ylo yhi zlo zhi xy xz yz`: a parallelepiped.

use super::{bad, no_more_args, Region, RegionContext, INF};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::particles::Vec3;

/// Expected form.
pub const USAGE: &str =
    "region ID prism XLO XHI YLO YHI ZLO ZHI XY XZ YZ [side in|out] [units box|lattice]";

/// A parallelepiped with corner lo = (xlo, ylo, zlo) and edges A = (xhi - xlo, 0, 0),
/// B = (xy, yhi - ylo, 0), C = (xz, yz, zhi - zlo). A point x = lo + a A + b B + c C is
/// inside when 0 <= a, b, c <= 1 (faces included), with
///
/// ```text
///     c = dz / lz
///     b = dy / ly - yz dz / (ly lz)
///     a = dx / lx - xy dy / (lx ly) + (xy yz - ly xz) dz / (lx ly lz)
/// ```
///
/// (d = x - lo, l = hi - lo). Bounds may be INF or EDGE; lo < hi in every dimension (no
/// zero thickness); a non-zero tilt may not pair with a dimension whose both bounds are INF.
/// With `units lattice` the bounds are scaled by their dimension's spacing, xy and xz by
/// the x spacing and yz by the y spacing.
#[derive(Clone, Debug, PartialEq)]
pub struct Prism {
    /// Corner (xlo, ylo, zlo) (distance units).
    pub lo: Vec3,
    /// (xhi, yhi, zhi) of the untilted box (distance units).
    pub hi: Vec3,
    /// Tilt factors xy, xz, yz (distance units).
    pub tilt: [f64; 3],
    /// Coefficients of the map to (a, b, c): 1/lx, 1/ly, 1/lz, then the b-from-dz,
    /// a-from-dz and a-from-dy terms.
    inverse: [f64; 6],
}

impl Prism {
    /// A prism from its corner, untilted upper bounds and tilts (lo < hi assumed).
    pub fn new(lo: Vec3, hi: Vec3, tilt: [f64; 3]) -> Self {
        let l = hi - lo;
        let [xy, xz, yz] = tilt;
        let inverse = [
            1.0 / l.x,
            1.0 / l.y,
            1.0 / l.z,
            -yz / (l.y * l.z),
            (yz * xy - l.y * xz) / (l.x * l.y * l.z),
            -xy / (l.x * l.y),
        ];
        Prism {
            lo,
            hi,
            tilt,
            inverse,
        }
    }

    /// The fractional coordinates (a, b, c) of x along the edges A, B, C.
    pub fn fractions(&self, x: &Vec3) -> Vec3 {
        let h = &self.inverse;
        let d = x - self.lo;
        Vec3::new(
            h[0] * d.x + h[5] * d.y + h[4] * d.z,
            h[1] * d.y + h[3] * d.z,
            h[2] * d.z,
        )
    }
}

impl Region for Prism {
    fn contains(&self, x: &Vec3) -> bool {
        let f = self.fractions(x);
        (0..3).all(|d| 0.0 <= f[d] && f[d] <= 1.0)
    }

    fn bounding_box(&self) -> Option<(Vec3, Vec3)> {
        let [xy, xz, yz] = self.tilt;
        let lo = Vec3::new(
            self.lo.x + 0.0f64.min(xy).min(xz).min(xy + xz),
            self.lo.y + 0.0f64.min(yz),
            self.lo.z,
        );
        let hi = Vec3::new(
            self.hi.x + 0.0f64.max(xy).max(xz).max(xy + xz),
            self.hi.y + 0.0f64.max(yz),
            self.hi.z,
        );
        Some((lo, hi))
    }

    fn style(&self) -> &'static str {
        "prism"
    }

    fn clone_box(&self) -> Box<dyn Region> {
        Box::new(self.clone())
    }
}

/// Builds a prism from `xlo xhi ylo yhi zlo zhi xy xz yz`.
pub fn parse(a: Args, ctx: &RegionContext) -> DeckResult<Box<dyn Region>> {
    const NAMES: [[&str; 2]; 3] = [["xlo", "xhi"], ["ylo", "yhi"], ["zlo", "zhi"]];
    let mut lo = Vec3::zeros();
    let mut hi = Vec3::zeros();
    for d in 0..3 {
        lo[d] = ctx.bound(&a, 2 * d, d, false, NAMES[d][0])?;
        hi[d] = ctx.bound(&a, 2 * d + 1, d, true, NAMES[d][1])?;
    }
    let xy = ctx.length(&a, 6, 0, "xy tilt")?;
    let xz = ctx.length(&a, 7, 0, "xz tilt")?;
    let yz = ctx.length(&a, 8, 1, "yz tilt")?;
    no_more_args(&a, 9)?;
    for d in 0..3 {
        if lo[d] >= hi[d] {
            return Err(bad(
                &a,
                2 * d,
                format!(
                    "prism {} = {} must be below {} = {} (a prism cannot be of zero thickness)",
                    NAMES[d][0], lo[d], NAMES[d][1], hi[d]
                ),
            ));
        }
    }
    let infinite = |d: usize| lo[d] == -INF && hi[d] == INF;
    for (i, tilt, d1, d2) in [(6, xy, 0, 1), (7, xz, 0, 2), (8, yz, 1, 2)] {
        if tilt != 0.0 && (infinite(d1) || infinite(d2)) {
            return Err(bad(
                &a,
                i,
                "a non-zero prism tilt needs finite bounds in both of its dimensions",
            ));
        }
    }
    Ok(Box::new(Prism::new(lo, hi, [xy, xz, yz])))
}
