//! Commands that set up the box and its geometry: atom_style, boundary, region, lattice,
//! create_box.

use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::deck::numfmt::format_g;
use crate::engine::domain::{parse_boundary, Domain};
use crate::engine::lattice::Lattice;
use crate::regions::{parse_region_command, RegionCommand, RegionContext};
use crate::registry::{liggghts_names, Registry};
use crate::session::Session;

/// `atom_style granular|sphere`: spheres with radius, density, angular velocity and torque.
pub fn atom_style(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 1)?;
    let mut styles: Registry<()> =
        Registry::new("atom style", "atom_style", liggghts_names::ATOM_STYLES);
    styles
        .add("granular", "atom_style granular", ())
        .add("sphere", "atom_style sphere", ());
    let style = styles.lookup(&a.words[0])?.name;
    if s.sim.domain.is_some() {
        return Err(a.words[0].error("atom_style must come before the box is created"));
    }
    s.sim.atom_style = Some(style.to_string());
    Ok(())
}

/// `boundary x y z`, each `p`, `f`, `s`, `m` or two of them (lower, upper face).
pub fn boundary(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(3, 3)?;
    if s.sim.domain.is_some() {
        return Err(a.words[0].error("boundary must come before the box is created"));
    }
    for d in 0..3 {
        s.sim.boundary[d] = parse_boundary(&a.words[d].text).map_err(|m| a.words[d].error(m))?;
    }
    Ok(())
}

/// `region ID STYLE ARGS... [side in|out] [units box|lattice]` and `region ID delete`.
pub fn region(s: &mut Session, a: Args) -> DeckResult<()> {
    let spacing = Some(s.sim.lattice.spacing());
    let ctx = RegionContext::new(spacing, s.sim.domain.as_ref(), &s.sim.regions);
    match parse_region_command(a, &ctx)? {
        RegionCommand::Define(id, region) => {
            s.sim.regions.insert(id, region);
        }
        RegionCommand::Delete(id) => {
            s.sim.regions.shift_remove(&id);
        }
    }
    Ok(())
}

/// `lattice STYLE SCALE [keywords]`; prints the spacings as LIGGGHTS does.
pub fn lattice(s: &mut Session, a: Args) -> DeckResult<()> {
    let lattice = Lattice::parse(a)?;
    let sp = lattice.spacing();
    s.console.line(&format!(
        "Lattice spacing in x,y,z = {} {} {}",
        format_g(sp.x, 6),
        format_g(sp.y, 6),
        format_g(sp.z, 6)
    ));
    s.sim.lattice = lattice;
    Ok(())
}

/// `create_box N REGION-ID`: N atom types, the box is the region's bounding box.
pub fn create_box(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(2, 2)?;
    if s.sim.domain.is_some() {
        return Err(a.words[0].error("the box already exists"));
    }
    if s.sim.atom_style.is_none() {
        return Err(a.words[0]
            .error("create_box needs an atom style")
            .hint("put 'atom_style granular' before create_box"));
    }
    let ntypes = a.count(0, "number of atom types")?;
    if ntypes == 0 {
        return Err(a.words[0].error("the number of atom types must be at least 1"));
    }
    let ctx = RegionContext::new(None, None, &s.sim.regions);
    let region = ctx.region(&a.words[1])?;
    let (lo, hi) = region.bounding_box().ok_or_else(|| {
        a.words[1].error(format!(
            "region '{}' is unbounded and cannot define the box",
            a.words[1].text
        ))
    })?;
    if (0..3).any(|d| hi[d] <= lo[d]) {
        return Err(a.words[1].error(format!(
            "region '{}' has no volume and cannot define the box",
            a.words[1].text
        )));
    }
    s.console.line(&format!(
        "Created orthogonal box = ({} {} {}) to ({} {} {})",
        format_g(lo.x, 6),
        format_g(lo.y, 6),
        format_g(lo.z, 6),
        format_g(hi.x, 6),
        format_g(hi.y, 6),
        format_g(hi.z, 6)
    ));
    s.sim.ntypes = ntypes as usize;
    s.sim.domain = Some(Domain::new(lo, hi, s.sim.boundary));
    Ok(())
}
