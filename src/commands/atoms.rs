//! Commands that create particles and change their attributes: create_atoms, set, velocity.

use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::deck::evaluate::Evaluator;
use crate::deck::suggest::did_you_mean;
use crate::deck::words::Word;
use crate::engine::particles::{NewParticle, Vec3};
use crate::engine::random::{is_valid_seed, ParkMiller};
use crate::regions::RegionContext;
use crate::registry::Registry;
use crate::session::Session;

/// Radius and density a new particle gets in LIGGGHTS's granular atom style: diameter 1,
/// density 1 (set them with `set ... diameter D density RHO`).
const DEFAULT_RADIUS: f64 = 0.5;
/// See [`DEFAULT_RADIUS`].
const DEFAULT_DENSITY: f64 = 1.0;

/// Attempts per particle of `create_atoms random` before giving up (a region of almost no
/// volume inside the box would otherwise loop forever).
const RANDOM_TRIES: usize = 1_000_000;

/// `create_atoms TYPE single X Y Z | box | region ID | random N SEED REGION|NULL
/// [units box|lattice]` (create_atoms.html; `single`'s point is in length units by
/// default, `units box`, as the manual and LIGGGHTS 3.8 have it).
///
/// `random`: N points drawn one by one, `x_d = lo_d + u (hi_d - lo_d)` with `u` uniform in
/// (0, 1) from a Park–Miller stream seeded with SEED (a prime above 10000, as LIGGGHTS asks;
/// [`ParkMiller::uniform_scaled`]), over the region's bounding box cut to the box (NULL or an
/// unbounded region: the box), each redrawn until it lies in the region. These are
/// LIGGGHTS 3.8's points bit for bit when SEED equals N: LIGGGHTS seeds its stream with N
/// and ignores SEED (measured; docs/dev/liggghts-behaviour.md, "Granular core: remaining
/// commands of issue 3").
pub fn create_atoms(s: &mut Session, a: Args) -> DeckResult<()> {
    let domain = s.sim.domain.clone().ok_or_else(|| {
        a.command
            .error("create_atoms needs the box")
            .hint("create the box first with create_box")
    })?;
    let kind = atom_type(s, &a, 0)?;
    let style = a.choice(
        1,
        "create_atoms style",
        &["single", "box", "region", "random"],
    )?;
    let (points, keywords_at) = match style {
        "single" => {
            let p = Vec3::new(a.f64(2, "x")?, a.f64(3, "y")?, a.f64(4, "z")?);
            (vec![p], 5)
        }
        "box" | "region" => {
            if !s.sim.lattice.has_points() {
                return Err(a.words[1]
                    .error("create_atoms box/region needs a lattice with points")
                    .hint("define one first, e.g. 'lattice sc 0.004'"));
            }
            let region = if style == "region" {
                let ctx = RegionContext::new(None, None, &s.sim.regions);
                Some(ctx.region(a.word(2, "region ID")?)?)
            } else {
                None
            };
            let points = s
                .sim
                .lattice
                .create_atoms_points(domain.lo, domain.hi, region);
            (points, if style == "region" { 3 } else { 2 })
        }
        _ => (random_points(s, &a, &domain)?, 5),
    };
    let mut units_lattice = false;
    let mut i = keywords_at;
    while i < a.len() {
        match a.choice(
            i,
            "create_atoms keyword",
            &["units", "remap", "basis", "all_in"],
        )? {
            "units" => units_lattice = a.choice(i + 1, "units", &["box", "lattice"])? == "lattice",
            "remap" => {
                a.yes_no(i + 1, "remap")?;
                return Err(a.words[i].error("not supported yet: create_atoms remap"));
            }
            other => {
                return Err(a.words[i].error(format!("not supported yet: create_atoms {other}")))
            }
        }
        i += 2;
    }
    let scale = if style == "single" && units_lattice {
        s.sim.lattice.spacing()
    } else {
        Vec3::repeat(1.0)
    };
    let mut created = 0;
    for p in points {
        let mut x = p.component_mul(&scale);
        let mut image = [0; 3];
        domain.wrap(&mut x, &mut image);
        if style == "single" && !inside_box(&domain, &x) {
            return Err(a.words[2].error(format!(
                "the point ({} {} {}) is outside the box",
                x.x, x.y, x.z
            )));
        }
        s.sim.particles.push(NewParticle {
            id: 0,
            kind,
            x,
            radius: DEFAULT_RADIUS,
            density: DEFAULT_DENSITY,
        });
        created += 1;
    }
    s.sim.particles_added();
    s.console.line(&format!("Created {created} atoms"));
    Ok(())
}

/// The points of `create_atoms TYPE random N SEED REGION|NULL` (see [`create_atoms`]).
fn random_points(
    s: &Session,
    a: &Args,
    domain: &crate::engine::domain::Domain,
) -> DeckResult<Vec<Vec3>> {
    let n = a.i64(2, "number of particles")?;
    if n < 0 {
        return Err(a.words[2].error(format!("the number of particles must be >= 0, found {n}")));
    }
    let seed = a.i64(3, "seed")?;
    if !is_valid_seed(seed) {
        return Err(a.words[3]
            .error(format!(
                "seed {seed} is not a prime number greater than 10000"
            ))
            .hint("LIGGGHTS asks for a prime seed above 10000, e.g. 15485863"));
    }
    let region_word = a.word(4, "region ID or NULL")?;
    let ctx = RegionContext::new(None, None, &s.sim.regions);
    let region = if region_word.text == "NULL" {
        None
    } else {
        Some(ctx.region(region_word)?)
    };
    let (lo, hi) = match region.and_then(|r| r.bounding_box()) {
        Some((lo, hi)) => (lo.sup(&domain.lo), hi.inf(&domain.hi)),
        None => (domain.lo, domain.hi),
    };
    if n > 0 && (0..3).any(|d| hi[d] < lo[d]) {
        return Err(region_word.error(format!(
            "region '{}' lies outside the box: no point of it can be created",
            region_word.text
        )));
    }
    let mut random = ParkMiller::new(seed);
    let mut points = Vec::with_capacity(n as usize);
    for _ in 0..n {
        let point = (0..RANDOM_TRIES).find_map(|_| {
            let mut x = Vec3::zeros();
            for d in 0..3 {
                x[d] = lo[d] + random.uniform_scaled() * (hi[d] - lo[d]);
            }
            region.is_none_or(|r| r.contains(&x)).then_some(x)
        });
        let Some(x) = point else {
            return Err(region_word.error(format!(
                "no point of region '{}' found inside the box in {RANDOM_TRIES} random tries",
                region_word.text
            )));
        };
        points.push(x);
    }
    Ok(points)
}

/// Whether x lies in the box in every non-periodic dimension (shrink-wrapped faces count as
/// open: the box follows the particles).
fn inside_box(domain: &crate::engine::domain::Domain, x: &Vec3) -> bool {
    use crate::engine::domain::Boundary;
    (0..3).all(|d| {
        let lo_ok = matches!(domain.boundary[d][0], Boundary::Shrink) || x[d] >= domain.lo[d];
        let hi_ok = matches!(domain.boundary[d][1], Boundary::Shrink) || x[d] <= domain.hi[d];
        lo_ok && hi_ok
    })
}

/// Argument `i` as an atom type between 1 and the number of types.
fn atom_type(s: &Session, a: &Args, i: usize) -> DeckResult<u32> {
    let t = a.i64(i, "atom type")?;
    if t < 1 || t as usize > s.sim.ntypes {
        return Err(a.words[i].error(format!(
            "atom type {t} is out of range: the box has {} type(s)",
            s.sim.ntypes
        )));
    }
    Ok(t as u32)
}

/// Parses an ID range as LIGGGHTS writes it: `N`, `*`, `N*`, `*M`, `N*M`.
fn id_range(word: &Word) -> DeckResult<(i64, i64)> {
    let text = word.as_str();
    let bad = || {
        word.error(format!(
            "expected an ID or a range like 1*10, found '{text}'"
        ))
    };
    let parse = |t: &str, default: i64| -> DeckResult<i64> {
        if t.is_empty() {
            Ok(default)
        } else {
            t.parse().map_err(|_| bad())
        }
    };
    match text.split_once('*') {
        Some((lo, hi)) => Ok((parse(lo, i64::MIN)?, parse(hi, i64::MAX)?)),
        None => {
            let n = parse(text, 0)?;
            Ok((n, n))
        }
    }
}

/// The particle indices a `set` or `velocity` selection names.
fn select(s: &Session, style: &str, id: &Word) -> DeckResult<Vec<usize>> {
    let p = &s.sim.particles;
    let all = 0..p.len();
    Ok(match style {
        "atom" => {
            let (lo, hi) = id_range(id)?;
            all.filter(|&i| (lo..=hi).contains(&p.id[i])).collect()
        }
        "type" => {
            let (lo, hi) = id_range(id)?;
            all.filter(|&i| (lo..=hi).contains(&(p.kind[i] as i64)))
                .collect()
        }
        "group" => {
            let bit = s.group_bit(id)?;
            all.filter(|&i| p.mask[i] & bit != 0).collect()
        }
        _ => {
            let ctx = RegionContext::new(None, None, &s.sim.regions);
            let region = ctx.region(id)?;
            all.filter(|&i| region.contains(&p.x[i])).collect()
        }
    })
}

/// One value of a `set` keyword: a number, or an atom-style variable evaluated per particle.
fn values(s: &Session, word: &Word, what: &str, selected: &[usize]) -> DeckResult<Vec<f64>> {
    if let Some(name) = word.text.strip_prefix("v_") {
        let mut ev = Evaluator::new(&s.vars, &s.sim);
        return selected
            .iter()
            .map(|&i| ev.atom_value_of(name, i).map_err(|m| word.error(m)))
            .collect();
    }
    let args = Args {
        command: word,
        words: std::slice::from_ref(word),
    };
    let v = args.f64(0, what)?;
    Ok(vec![v; selected.len()])
}

/// The `set` keywords wetdem implements.
const SET_KEYWORDS: [&str; 14] = [
    "type",
    "diameter",
    "density",
    "mass",
    "x",
    "y",
    "z",
    "vx",
    "vy",
    "vz",
    "omegax",
    "omegay",
    "omegaz",
    "property/atom",
];

/// `set` keywords of LIGGGHTS (set.html) that wetdem does not implement yet.
const UNSUPPORTED_SET_KEYWORDS: &[&str] = &[
    "type/fraction",
    "mol",
    "charge",
    "quat",
    "quat/random",
    "quat_direct",
    "shape",
    "length",
    "tri",
    "theta",
    "angmom",
    "volume",
    "image",
    "bond",
    "angle",
    "dihedral",
    "improper",
    "meso_e",
    "meso_cv",
    "meso_rho",
    "sphkernel",
    "add",
    "until",
    "blockiness",
    "inertiax",
    "inertiay",
    "inertiaz",
];

/// `set atom|type|group|region ID KEYWORD VALUE ...` for type, diameter, density, mass,
/// x y z, vx vy vz, omegax omegay omegaz, image, property/atom NAME. Prints
/// `Setting atom values ...`, then `  N settings made for KEYWORD` per keyword, as LIGGGHTS
/// does.
pub fn set(s: &mut Session, a: Args) -> DeckResult<()> {
    let style = a.choice(0, "set style", &["atom", "type", "group", "region", "mol"])?;
    if style == "mol" {
        return Err(a.words[0].error("wetdem has no molecules: use atom, type, group or region"));
    }
    let selected = select(s, style, a.word(1, "ID")?)?;
    if a.len() < 4 {
        let (loc, width) = a.end_loc();
        return Err(Diagnostic::error("missing keyword and value").at(loc, width));
    }
    s.console.line("Setting atom values ...");
    let mut i = 2;
    while i < a.len() {
        let mut keywords: Registry<()> =
            Registry::new("set keyword", "set", UNSUPPORTED_SET_KEYWORDS);
        for k in SET_KEYWORDS {
            keywords.add(k, "set STYLE ID KEYWORD VALUE ...", ());
        }
        let keyword = keywords.lookup(a.word(i, "set keyword")?)?.name;
        let (name, value_word) = if keyword == "property/atom" {
            (
                Some(a.word(i + 1, "property name")?),
                a.word(i + 2, "value")?,
            )
        } else {
            (None, a.word(i + 1, "value")?)
        };
        if let Some(name) = name {
            let props = &s.sim.particles.properties;
            if props.get(&name.text).is_none() {
                return Err(name
                    .error(format!(
                        "no per-particle property '{}' exists{}",
                        name.text,
                        did_you_mean(&name.text, props.names())
                    ))
                    .hint("per-particle properties are created by the fix that uses them, e.g. heat/gran creates Temp"));
            }
        }
        let vals = values(s, value_word, keyword, &selected)?;
        let p = &mut s.sim.particles;
        for (&k, &v) in selected.iter().zip(&vals) {
            match keyword {
                "type" => {
                    if v < 1.0 || v as usize > s.sim.ntypes || v.fract() != 0.0 {
                        return Err(value_word.error(format!(
                            "atom type {v} is out of range: the box has {} type(s)",
                            s.sim.ntypes
                        )));
                    }
                    p.kind[k] = v as u32;
                }
                "diameter" => {
                    if v <= 0.0 {
                        return Err(
                            value_word.error(format!("diameter must be positive, found {v}"))
                        );
                    }
                    p.set_radius(k, 0.5 * v);
                }
                "density" | "mass" if v <= 0.0 => {
                    return Err(value_word.error(format!("{keyword} must be positive, found {v}")))
                }
                "density" => p.set_density(k, v),
                "mass" => p.set_mass(k, v),
                "x" => p.x[k].x = v,
                "y" => p.x[k].y = v,
                "z" => p.x[k].z = v,
                "vx" => p.v[k].x = v,
                "vy" => p.v[k].y = v,
                "vz" => p.v[k].z = v,
                "omegax" => p.omega[k].x = v,
                "omegay" => p.omega[k].y = v,
                "omegaz" => p.omega[k].z = v,
                _ => {
                    let name = name.expect("property/atom has a name");
                    if let Some(column) = p.properties.get_mut(&name.text) {
                        column.values[k * column.width] = v;
                    }
                }
            }
        }
        s.console
            .line(&format!("  {} settings made for {keyword}", selected.len()));
        i += if keyword == "property/atom" { 3 } else { 2 };
    }
    Ok(())
}

/// `velocity GROUP zero angular` (velocity.html): removes the group's rigid-body rotation
/// about its centre of mass, as LAMMPS/LIGGGHTS do. With `r_k = x_k - x_cm` (unwrapped
/// positions), the angular momentum `L = sum m_k r_k x v_k`, the inertia tensor
/// `I = sum m_k (|r_k|^2 1 - r_k r_k^T)` and `w = I^-1 L` (0 when `I` is singular, e.g. one
/// particle or a line of them), every velocity becomes `v_k - w x r_k`. Particle spins
/// (`omega`) are not changed: they are not part of the group's orbital angular momentum.
fn zero_angular_momentum(
    p: &mut crate::engine::particles::Particles,
    domain: &crate::engine::domain::Domain,
    members: &[usize],
) {
    let mass: f64 = members.iter().map(|&k| p.mass[k]).sum();
    if mass <= 0.0 {
        return;
    }
    let unwrapped: Vec<Vec3> = members
        .iter()
        .map(|&k| domain.unwrap(&p.x[k], &p.image[k]))
        .collect();
    let xcm: Vec3 = members
        .iter()
        .zip(&unwrapped)
        .map(|(&k, x)| x * p.mass[k])
        .sum::<Vec3>()
        / mass;
    let mut momentum = Vec3::zeros();
    let mut inertia = nalgebra::Matrix3::<f64>::zeros();
    for (&k, x) in members.iter().zip(&unwrapped) {
        let r = x - xcm;
        momentum += (r.cross(&p.v[k])) * p.mass[k];
        inertia +=
            (nalgebra::Matrix3::identity() * r.norm_squared() - r * r.transpose()) * p.mass[k];
    }
    let w = inertia
        .try_inverse()
        .filter(|_| inertia.determinant() > 0.0)
        .map_or(Vec3::zeros(), |inv| inv * momentum);
    for (&k, x) in members.iter().zip(&unwrapped) {
        p.v[k] -= w.cross(&(x - xcm));
    }
}

/// `velocity GROUP set VX VY VZ | zero linear|angular | ramp ...` with `units box|lattice`
/// (default box: LIGGGHTS's manual and LIGGGHTS 3.8, unlike LAMMPS) and `sum yes|no`.
pub fn velocity(s: &mut Session, a: Args) -> DeckResult<()> {
    let bit = s.group_bit(a.word(0, "group ID")?)?;
    let style = a.choice(1, "velocity style", &["set", "zero", "ramp", "create"])?;
    let n_args = match style {
        "set" => 3,
        "zero" => 1,
        "ramp" => 6,
        _ => return Err(a.words[1].error("not supported yet: velocity create (random velocities)")),
    };
    let mut units_lattice = false;
    let mut sum = false;
    let mut i = 2 + n_args;
    while i < a.len() {
        match a.choice(
            i,
            "velocity keyword",
            &["units", "sum", "mom", "rot", "dist", "loop"],
        )? {
            "units" => units_lattice = a.choice(i + 1, "units", &["box", "lattice"])? == "lattice",
            "sum" => sum = a.yes_no(i + 1, "sum")?,
            other => {
                return Err(a.words[i].error(format!(
                    "velocity {other} applies to 'velocity create', which is not supported yet"
                )))
            }
        }
        i += 2;
    }
    let scale = if units_lattice {
        s.sim.lattice.spacing()
    } else {
        Vec3::repeat(1.0)
    };
    let members: Vec<usize> = (0..s.sim.particles.len())
        .filter(|&k| s.sim.particles.mask[k] & bit != 0)
        .collect();
    match style {
        "set" => {
            let mut components = [None; 3];
            for (d, c) in components.iter_mut().enumerate() {
                let what = ["vx", "vy", "vz"][d];
                if a.word(2 + d, what)?.text != "NULL" {
                    *c = Some(a.f64(2 + d, what)? * scale[d]);
                }
            }
            let p = &mut s.sim.particles;
            for &k in &members {
                for (d, c) in components.iter().enumerate() {
                    if let Some(v) = c {
                        p.v[k][d] = if sum { p.v[k][d] + v } else { *v };
                    }
                }
            }
        }
        "zero" => {
            let mode = a.choice(2, "what to zero", &["linear", "angular"])?;
            if mode == "angular" {
                let domain = s.sim.domain.as_ref().ok_or_else(|| {
                    a.command
                        .error("velocity zero angular needs the box")
                        .hint("create it with create_box or read_data")
                })?;
                zero_angular_momentum(&mut s.sim.particles, domain, &members);
                return Ok(());
            }
            let p = &mut s.sim.particles;
            let mass: f64 = members.iter().map(|&k| p.mass[k]).sum();
            if mass > 0.0 {
                let momentum: Vec3 = members.iter().map(|&k| p.v[k] * p.mass[k]).sum();
                let vcm = momentum / mass;
                for &k in &members {
                    p.v[k] -= vcm;
                }
            }
        }
        _ => {
            let dims = ["x", "y", "z"];
            let vdim = a.choice(2, "velocity component", &["vx", "vy", "vz"])?;
            let vd = dims.iter().position(|d| vdim.ends_with(d)).unwrap_or(0);
            let (vlo, vhi) = (a.f64(3, "vlo")? * scale[vd], a.f64(4, "vhi")? * scale[vd]);
            let dim = a.choice(5, "coordinate", &dims)?;
            let cd = dims.iter().position(|d| *d == dim).unwrap_or(0);
            let (clo, chi) = (a.f64(6, "clo")? * scale[cd], a.f64(7, "chi")? * scale[cd]);
            if chi <= clo {
                return Err(a.words[7].error("the coordinate range must have chi > clo"));
            }
            let p = &mut s.sim.particles;
            for &k in &members {
                let frac = ((p.x[k][cd] - clo) / (chi - clo)).clamp(0.0, 1.0);
                let v = vlo + frac * (vhi - vlo);
                p.v[k][vd] = if sum { p.v[k][vd] + v } else { v };
            }
        }
    }
    Ok(())
}
