//! `region ID union N id1 id2 ...`: the points in any of N regions.

use super::{bad, no_more_args, Region, RegionContext};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::particles::Vec3;

/// Expected form.
pub const USAGE: &str = "region ID union N ID1 ID2 ... [side in|out]";

/// Inside when inside at least one member. The members are copies of the regions named
/// when the union was defined (regions are static, so this is what LIGGGHTS computes; unlike
/// LIGGGHTS, deleting a member afterwards does not break the union). Bounding box: the box
/// around the members' boxes, `None` if any member is unbounded.
#[derive(Clone, Debug)]
pub struct Union {
    /// The member regions, N >= 2.
    pub members: Vec<Box<dyn Region>>,
}

impl Region for Union {
    fn contains(&self, x: &Vec3) -> bool {
        self.members.iter().any(|r| r.contains(x))
    }

    fn bounding_box(&self) -> Option<(Vec3, Vec3)> {
        let mut boxes = self.members.iter().map(|r| r.bounding_box());
        let first = boxes.next()??;
        boxes.try_fold(first, |(lo, hi), b| {
            let (l, h) = b?;
            Some((lo.inf(&l), hi.sup(&h)))
        })
    }

    fn style(&self) -> &'static str {
        "union"
    }

    fn clone_box(&self) -> Box<dyn Region> {
        Box::new(self.clone())
    }
}

/// Reads `N id1 ... idN` (N >= 2, every ID defined) into copies of the named regions.
pub(crate) fn members(a: &Args, ctx: &RegionContext) -> DeckResult<Vec<Box<dyn Region>>> {
    let n = a.count(0, "number of regions N")? as usize;
    if n < 2 {
        return Err(bad(
            a,
            0,
            format!("region {} needs N >= 2 regions, found {n}", a.command.text),
        ));
    }
    let mut members = Vec::with_capacity(n);
    for k in 0..n {
        let word = a.word(1 + k, &format!("region ID {} of {n}", k + 1))?;
        members.push(ctx.region(word)?.clone_box());
    }
    no_more_args(a, 1 + n)?;
    Ok(members)
}

/// Builds a union from `N id1 ... idN`.
pub fn parse(a: Args, ctx: &RegionContext) -> DeckResult<Box<dyn Region>> {
    Ok(Box::new(Union {
        members: members(&a, ctx)?,
    }))
}
