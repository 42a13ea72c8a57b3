//! `region ID intersect N id1 id2 ...`: the points in all of N regions.

use super::union::members;
use super::{Region, RegionContext};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::particles::Vec3;

/// Expected form.
pub const USAGE: &str = "region ID intersect N ID1 ID2 ... [side in|out]";

/// Inside when inside every member (copies of the named regions, as for [`super::Union`]).
/// Bounding box: the overlap of the bounded members' boxes (it may be empty, lo > hi);
/// `None` if no member is bounded.
#[derive(Clone, Debug)]
pub struct Intersect {
    /// The member regions, N >= 2.
    pub members: Vec<Box<dyn Region>>,
}

impl Region for Intersect {
    fn contains(&self, x: &Vec3) -> bool {
        self.members.iter().all(|r| r.contains(x))
    }

    fn bounding_box(&self) -> Option<(Vec3, Vec3)> {
        self.members
            .iter()
            .filter_map(|r| r.bounding_box())
            .reduce(|(lo, hi), (l, h)| (lo.sup(&l), hi.inf(&h)))
    }

    fn style(&self) -> &'static str {
        "intersect"
    }

    fn clone_box(&self) -> Box<dyn Region> {
        Box::new(self.clone())
    }
}

/// Builds an intersection from `N id1 ... idN`.
pub fn parse(a: Args, ctx: &RegionContext) -> DeckResult<Box<dyn Region>> {
    Ok(Box::new(Intersect {
        members: members(&a, ctx)?,
    }))
}
