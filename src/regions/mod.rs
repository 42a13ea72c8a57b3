//! Geometric regions (LIGGGHTS `region` command, region.html): the shapes that
//! `create_atoms`, `create_box`, `group`, `delete_atoms`, `set` and walls ask "is this point
//! inside?".
//!
//! Conventions, as LIGGGHTS 3.8 behaves (checked by counting the lattice points
//! `create_atoms 1 region R` creates when the region's faces pass exactly through them):
//! - a point on the boundary is inside: every style compares with `<=` / `>=`
//!   (`block 0 2 0 2 0 2` on `lattice sc 1` holds 27 points, `sphere 0 0 0 2` 33);
//! - `side out` is the exact complement, so boundary points are *not* in a `side out`
//!   region (`sphere 0 0 0 2 side out` in a 6^3-point box holds 216 - 33 = 183);
//! - `units box` is the default; `units lattice` multiplies the distances by the lattice
//!   spacings (the rules per style are in each style's documentation);
//! - `INF` is ±1e20 and `EDGE` the current box face; neither may be used before the box
//!   exists.
//!
//! One file per style; a new style is one file and one line in [`registry`].

mod block;
mod cone;
mod cylinder;
mod intersect;
mod plane;
mod prism;
mod sphere;
mod union;

pub use block::Block;
pub use cone::Cone;
pub use cylinder::Cylinder;
pub use intersect::Intersect;
pub use plane::Plane;
pub use prism::Prism;
pub use sphere::Sphere;
pub use union::Union;

use crate::deck::args::{parse_f64, parse_i64, Args};
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::deck::suggest::did_you_mean;
use crate::deck::words::Word;
use crate::engine::domain::Domain;
use crate::engine::particles::Vec3;
use crate::registry::{liggghts_names, Registry};
use indexmap::IndexMap;
use std::collections::HashMap;
use std::hash::BuildHasher;
use std::sync::OnceLock;

/// The value LIGGGHTS substitutes for `INF` (distance units): bounds of ±1e20.
pub const INF: f64 = 1.0e20;

/// A region of space. Points on its boundary are inside (see the module documentation).
pub trait Region: Send + Sync + std::fmt::Debug {
    /// Whether the point `x` (distance units) is inside, boundary included.
    fn contains(&self, x: &Vec3) -> bool;

    /// An axis-aligned box (lower corner, upper corner) holding every inside point, or `None`
    /// when the inside is unbounded (`side out`, `plane`, a union with an unbounded member).
    /// `INF` bounds appear as ±1e20, as in LIGGGHTS.
    fn bounding_box(&self) -> Option<(Vec3, Vec3)>;

    /// Whether the whole sphere of `radius` around `x` is inside (`all_in yes` of the
    /// insertion fixes). The default tests the centre and the 26 points of the sphere in the
    /// axis, face-diagonal and body-diagonal directions: exact for blocks and planes, an
    /// approximation for curved faces; sphere and cylinder give the exact answer.
    fn contains_sphere(&self, x: &Vec3, radius: f64) -> bool {
        if !self.contains(x) {
            return false;
        }
        (-1i32..=1)
            .flat_map(|i| (-1i32..=1).flat_map(move |j| (-1i32..=1).map(move |k| (i, j, k))))
            .filter(|&d| d != (0, 0, 0))
            .all(|(i, j, k)| {
                let dir = Vec3::new(f64::from(i), f64::from(j), f64::from(k));
                self.contains(&(x + dir * (radius / dir.norm())))
            })
    }

    /// The style name as written in a deck (`block`, `sphere`, ...).
    fn style(&self) -> &'static str;

    /// A copy behind a new box (union and intersect keep copies of their members).
    fn clone_box(&self) -> Box<dyn Region>;
}

impl Clone for Box<dyn Region> {
    fn clone(&self) -> Self {
        self.clone_box()
    }
}

/// `side out`: the complement of a region. A boundary point of the inner region is inside
/// the inner region, so it is *outside* this one, as in LIGGGHTS.
#[derive(Clone, Debug)]
pub struct SideOut(pub Box<dyn Region>);

impl Region for SideOut {
    fn contains(&self, x: &Vec3) -> bool {
        !self.0.contains(x)
    }

    fn bounding_box(&self) -> Option<(Vec3, Vec3)> {
        None
    }

    fn style(&self) -> &'static str {
        self.0.style()
    }

    fn clone_box(&self) -> Box<dyn Region> {
        Box::new(self.clone())
    }
}

/// Where the regions already defined can be found by ID (for `union`, `intersect`,
/// `region ID delete` and the check against reusing an ID).
pub trait RegionLookup {
    /// The region with this ID, if defined.
    fn find_region(&self, id: &str) -> Option<&dyn Region>;

    /// All defined IDs (for "did you mean" suggestions).
    fn region_ids(&self) -> Vec<&str>;
}

impl RegionLookup for IndexMap<String, Box<dyn Region>> {
    fn find_region(&self, id: &str) -> Option<&dyn Region> {
        self.get(id).map(|r| r.as_ref())
    }

    fn region_ids(&self) -> Vec<&str> {
        self.keys().map(String::as_str).collect()
    }
}

impl<S: BuildHasher> RegionLookup for HashMap<String, Box<dyn Region>, S> {
    fn find_region(&self, id: &str) -> Option<&dyn Region> {
        self.get(id).map(|r| r.as_ref())
    }

    fn region_ids(&self) -> Vec<&str> {
        let mut ids: Vec<&str> = self.keys().map(String::as_str).collect();
        ids.sort_unstable();
        ids
    }
}

/// A lookup with no regions defined.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoRegions;

impl RegionLookup for NoRegions {
    fn find_region(&self, _id: &str) -> Option<&dyn Region> {
        None
    }

    fn region_ids(&self) -> Vec<&str> {
        Vec::new()
    }
}

/// What a region constructor may need from the simulation.
#[derive(Clone, Copy)]
pub struct RegionContext<'a> {
    /// Spacings of the current lattice (distance units), `None` if no lattice is defined.
    /// (LIGGGHTS starts with `lattice none 1.0`; a caller that wants that default passes
    /// `Some(Vec3::repeat(1.0))`.)
    pub lattice_spacing: Option<Vec3>,
    /// The simulation box, `None` before `create_box` / `read_data`.
    pub domain: Option<&'a Domain>,
    /// The regions defined so far.
    pub regions: &'a dyn RegionLookup,
    /// Factors applied to distances in x, y, z: ones for `units box`, the lattice spacings
    /// for `units lattice` (set by [`parse_region_command`]).
    pub scale: Vec3,
}

impl<'a> RegionContext<'a> {
    /// A context for `units box` (scale 1).
    pub fn new(
        lattice_spacing: Option<Vec3>,
        domain: Option<&'a Domain>,
        regions: &'a dyn RegionLookup,
    ) -> Self {
        RegionContext {
            lattice_spacing,
            domain,
            regions,
            scale: Vec3::repeat(1.0),
        }
    }

    /// The defined region a deck word names, or a located `unknown region ID` error with the
    /// closest defined IDs.
    pub fn region(&self, word: &Word) -> DeckResult<&'a dyn Region> {
        let regions: &'a dyn RegionLookup = self.regions;
        regions.find_region(word.as_str()).ok_or_else(|| {
            let ids = regions.region_ids();
            word.error(format!(
                "unknown region ID '{}'{}",
                word.text,
                did_you_mean(word.as_str(), ids.iter().copied())
            ))
            .hint("a region must be defined by an earlier 'region ID STYLE ...' command")
        })
    }

    /// Argument `i` as a distance along dimension `dim`, times the scale of that dimension.
    pub fn length(&self, a: &Args, i: usize, dim: usize, what: &str) -> DeckResult<f64> {
        Ok(a.f64(i, what)? * self.scale[dim])
    }

    /// Argument `i` as a lower (`upper` false) or upper bound along `dim`: a number (times
    /// the scale), `INF` (∓1e20, not scaled) or `EDGE` (the current box face, not scaled).
    /// INF and EDGE need the box to exist, as in LIGGGHTS.
    pub fn bound(
        &self,
        a: &Args,
        i: usize,
        dim: usize,
        upper: bool,
        what: &str,
    ) -> DeckResult<f64> {
        let w = a.word(i, what)?;
        match w.as_str() {
            "INF" | "EDGE" => {
                let Some(domain) = self.domain else {
                    return Err(w
                        .error(format!("{} needs the simulation box, which does not exist yet", w.text))
                        .hint("INF and EDGE can be used only after create_box or read_data; give a number instead"));
                };
                Ok(match (w.as_str(), upper) {
                    ("INF", false) => -INF,
                    ("INF", true) => INF,
                    (_, false) => domain.lo[dim],
                    (_, true) => domain.hi[dim],
                })
            }
            _ => self.length(a, i, dim, what),
        }
    }
}

/// Axis argument `x|y|z` of cylinder and cone, as a dimension index.
pub(crate) fn axis(a: &Args, i: usize) -> DeckResult<usize> {
    Ok(match a.choice(i, "axis", &["x", "y", "z"])? {
        "x" => 0,
        "y" => 1,
        _ => 2,
    })
}

/// The two dimensions across an axis, in the order of c1, c2 (x: y z; y: x z; z: x y).
pub(crate) fn across(axis: usize) -> (usize, usize) {
    match axis {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    }
}

/// Fails if a style got more than its `n` arguments.
pub(crate) fn no_more_args(a: &Args, n: usize) -> DeckResult<()> {
    match a.words.get(n) {
        None => Ok(()),
        Some(extra) => Err(extra
            .error(format!(
                "unexpected argument '{}': region {} takes {n} arguments",
                extra.text, a.command.text
            ))
            .hint("the keywords after the arguments are side, units, move and rotate")),
    }
}

/// Refuses a `v_name` radius (an equal-style variable, re-evaluated every step in LIGGGHTS).
pub(crate) fn no_variable(a: &Args, i: usize) -> DeckResult<()> {
    match a.words.get(i) {
        Some(w) if w.as_str().starts_with("v_") => Err(w
            .error(format!(
                "not supported yet: region {} with a variable radius",
                a.command.text
            ))
            .hint("give the radius as a number")),
        _ => Ok(()),
    }
}

/// Builds a region from the style's own arguments (keywords already removed), with
/// `ctx.scale` holding the units factors.
pub type RegionCtor = fn(Args, &RegionContext) -> DeckResult<Box<dyn Region>>;

/// The region styles, with LIGGGHTS's other region style names (`wedge`, `mesh/tet`) known
/// as not supported yet.
pub fn registry() -> Registry<RegionCtor> {
    let mut r = Registry::new("region style", "region", unsupported());
    add_styles(&mut r);
    r
}

/// One line per style.
fn add_styles(r: &mut Registry<RegionCtor>) {
    r.add("block", block::USAGE, block::parse)
        .add("cylinder", cylinder::USAGE, cylinder::parse)
        .add("sphere", sphere::USAGE, sphere::parse)
        .add("cone", cone::USAGE, cone::parse)
        .add("plane", plane::USAGE, plane::parse)
        .add("prism", prism::USAGE, prism::parse)
        .add("union", union::USAGE, union::parse)
        .add("intersect", intersect::USAGE, intersect::parse);
}

/// The LIGGGHTS region style names (`liggghts_names::REGIONS`) that are not registered.
fn unsupported() -> &'static [&'static str] {
    static NAMES: OnceLock<Vec<&'static str>> = OnceLock::new();
    NAMES.get_or_init(|| {
        let mut ours = Registry::new("region style", "region", &[]);
        add_styles(&mut ours);
        liggghts_names::REGIONS
            .iter()
            .copied()
            .filter(|n| ours.get(n).is_none())
            .collect()
    })
}

/// What one `region` line asks for.
#[derive(Debug)]
pub enum RegionCommand {
    /// `region ID STYLE ...`: define region ID.
    Define(String, Box<dyn Region>),
    /// `region ID delete`: forget region ID.
    Delete(String),
}

/// Keywords after a style's arguments.
const KEYWORDS: &[&str] = &["side", "units", "move", "rotate"];

/// Parses a whole `region ID STYLE ARGS... [side in|out] [units box|lattice]` line (`args`
/// are the words after `region`). Checks that the ID is new (or, for `delete`, defined),
/// builds the style with `units lattice` scaling, and wraps it for `side out`. The keywords
/// may come in any order; the last of a repeated keyword wins. `move` and `rotate` are not
/// supported yet.
pub fn parse_region_command(args: Args, ctx: &RegionContext) -> DeckResult<RegionCommand> {
    let id_word = args.word(0, "region ID")?;
    let id = id_word.as_str();
    if id.is_empty() || !id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return Err(id_word.error(format!(
            "region ID '{}' must consist of letters, digits and underscores",
            id_word.text
        )));
    }
    let style_word = args.word(1, "region style")?;
    if style_word.as_str() == "delete" {
        args.expect_count(2, 2)?;
        ctx.region(id_word)?;
        return Ok(RegionCommand::Delete(id.to_string()));
    }
    if ctx.regions.find_region(id).is_some() {
        return Err(id_word
            .error(format!("region ID '{id}' is already defined"))
            .hint(format!(
                "delete it first with 'region {id} delete', or choose another ID"
            )));
    }
    let registry = registry();
    let entry = registry.lookup(style_word)?;

    // The style's arguments run up to the first keyword; union and intersect list N region
    // IDs first, which are skipped so that a region called `side` cannot end them early.
    let rest = args.rest(2);
    let skip = match style_word.as_str() {
        "union" | "intersect" => rest
            .words
            .first()
            .and_then(|w| parse_i64(w.as_str()))
            .map_or(0, |n| usize::try_from(n).unwrap_or(0).saturating_add(1)),
        _ => 0,
    };
    let first_key = (skip.min(rest.len())..rest.len())
        .find(|&i| KEYWORDS.contains(&rest.words[i].as_str()))
        .unwrap_or(rest.len());

    let mut side_out = false;
    let mut lattice_units: Option<&Word> = None;
    let mut i = first_key;
    while i < rest.len() {
        let key = &rest.words[i];
        match key.as_str() {
            "side" => {
                side_out = rest.choice(i + 1, "side", &["in", "out"])? == "out";
                i += 2;
            }
            "units" => {
                let units = rest.choice(i + 1, "units", &["box", "lattice"])?;
                lattice_units = (units == "lattice").then(|| &rest.words[i + 1]);
                i += 2;
            }
            "move" | "rotate" => {
                return Err(key
                    .error(format!("not supported yet: region keyword {}", key.text))
                    .hint("wetdem regions are static; remove the keyword"));
            }
            other => {
                let numeric = parse_f64(other).is_some();
                return Err(key
                    .error(format!(
                        "unknown region keyword '{}'{}",
                        key.text,
                        did_you_mean(other, KEYWORDS.iter().copied())
                    ))
                    .expected("side in|out, units box|lattice")
                    .hint(if numeric {
                        "the style's arguments must come before the keywords"
                    } else {
                        "region keywords are side, units, move and rotate"
                    }));
            }
        }
    }

    let mut style_ctx = *ctx;
    if let Some(word) = lattice_units {
        if matches!(style_word.as_str(), "union" | "intersect") {
            return Err(word
                .error(format!(
                    "region {} does not accept 'units lattice'",
                    style_word.text
                ))
                .hint("give 'units lattice' to the member regions instead"));
        }
        style_ctx.scale = ctx.lattice_spacing.ok_or_else(|| {
            word.error("'units lattice' needs a lattice, and none is defined")
                .hint("define one first with 'lattice STYLE SCALE', or use 'units box'")
        })?;
    }
    let style_args = Args {
        command: style_word,
        words: &rest.words[..first_key],
    };
    let region = (entry.make)(style_args, &style_ctx).map_err(|e| e.or_expected(entry.usage))?;
    let region = if side_out {
        Box::new(SideOut(region))
    } else {
        region
    };
    Ok(RegionCommand::Define(id.to_string(), region))
}

/// An error for an argument with a value LIGGGHTS refuses.
pub(crate) fn bad(a: &Args, i: usize, message: impl Into<String>) -> Diagnostic {
    match a.words.get(i) {
        Some(w) => w.error(message),
        None => {
            let (loc, width) = a.end_loc();
            Diagnostic::error(message).at(loc, width)
        }
    }
}

#[cfg(test)]
pub(crate) mod testutil;

#[cfg(test)]
mod tests;
