//! `region ID block xlo xhi ylo yhi zlo zhi`: an axis-aligned box.

use super::{no_more_args, Region, RegionContext};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::particles::Vec3;

/// Expected form.
pub const USAGE: &str = "region ID block XLO XHI YLO YHI ZLO ZHI [side in|out] [units box|lattice]";

/// An axis-aligned box: inside when `lo[d] <= x[d] <= hi[d]` in every dimension d (faces
/// included). Bounds may be `INF` (±1e20) or `EDGE` (the box face); with `units lattice`
/// the numbers in dimension d are multiplied by the lattice spacing in d. lo == hi is
/// allowed (a flat block), lo > hi is not.
#[derive(Clone, Debug, PartialEq)]
pub struct Block {
    /// Lower corner (distance units).
    pub lo: Vec3,
    /// Upper corner (distance units).
    pub hi: Vec3,
}

impl Region for Block {
    fn contains(&self, x: &Vec3) -> bool {
        (0..3).all(|d| self.lo[d] <= x[d] && x[d] <= self.hi[d])
    }

    fn bounding_box(&self) -> Option<(Vec3, Vec3)> {
        Some((self.lo, self.hi))
    }

    fn style(&self) -> &'static str {
        "block"
    }

    fn clone_box(&self) -> Box<dyn Region> {
        Box::new(self.clone())
    }
}

/// Builds a block from `xlo xhi ylo yhi zlo zhi`.
pub fn parse(a: Args, ctx: &RegionContext) -> DeckResult<Box<dyn Region>> {
    const NAMES: [[&str; 2]; 3] = [["xlo", "xhi"], ["ylo", "yhi"], ["zlo", "zhi"]];
    let mut lo = Vec3::zeros();
    let mut hi = Vec3::zeros();
    for d in 0..3 {
        lo[d] = ctx.bound(&a, 2 * d, d, false, NAMES[d][0])?;
        hi[d] = ctx.bound(&a, 2 * d + 1, d, true, NAMES[d][1])?;
    }
    no_more_args(&a, 6)?;
    for d in 0..3 {
        if lo[d] > hi[d] {
            return Err(a.words[2 * d].error(format!(
                "block {} = {} is above {} = {}",
                NAMES[d][0], lo[d], NAMES[d][1], hi[d]
            )));
        }
    }
    Ok(Box::new(Block { lo, hi }))
}
