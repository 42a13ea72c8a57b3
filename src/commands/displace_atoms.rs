//! `displace_atoms GROUP move DX DY DZ | ramp DDIM DLO DHI DIM CLO CHI | random DX DY DZ SEED [units box|lattice]`
//! (displace_atoms.html): moves the group's particles.
//!
//! * `move`: `x += (DX, DY, DZ)`.
//! * `ramp`: `x[DDIM] += DLO + f (DHI - DLO)` with `f = (x[DIM] - CLO) / (CHI - CLO)` clamped
//!   to 0..1, so particles below CLO move by DLO, above CHI by DHI.
//! * `random DX DY DZ SEED`: `x_d += D_d · 2 (u - 0.5)` with three uniform numbers `u` of a
//!   generator reseeded from the particle's position ([`ParkMiller::at_position`]), as
//!   LIGGGHTS does it, so the positions agree with LIGGGHTS's to the bit. SEED must be a
//!   prime above 10000, as LIGGGHTS requires.
//!
//! Distances are in length units by default (`units box`), in lattice spacings with `units
//! lattice`. LIGGGHTS's manual gives lattice as the default, but LIGGGHTS 3.8 moves by box
//! units (measured: `move 1 2 -1` after `lattice sc 0.002` moves by 1, 2, -1 m), and wetdem
//! follows the engine its users' decks are compared against. Afterwards periodic positions are wrapped into the box (counting
//! image crossings) and shrink-wrapped faces follow the particles; a particle moved out
//! through a fixed face is an error. Prints `Displacing atoms ...` as LIGGGHTS does.

use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::domain::Boundary;
use crate::engine::particles::Vec3;
use crate::engine::random::{is_valid_seed, ParkMiller};
use crate::session::Session;

/// `displace_atoms GROUP STYLE ARGS [units box|lattice]`.
pub fn displace_atoms(s: &mut Session, a: Args) -> DeckResult<()> {
    let bit = s.group_bit(a.word(0, "group ID")?)?;
    let style = a.choice(
        1,
        "displacement style",
        &["move", "ramp", "random", "rotate"],
    )?;
    let n_args = match style {
        "move" => 3,
        "ramp" => 6,
        "random" => 4,
        other => return Err(a.words[1].error(format!("not supported yet: displace_atoms {other}"))),
    };
    let mut lattice = false;
    let mut i = 2 + n_args;
    while i < a.len() {
        a.choice(i, "keyword", &["units"])?;
        lattice = a.choice(i + 1, "units", &["box", "lattice"])? == "lattice";
        i += 2;
    }
    if s.sim.domain.is_none() {
        return Err(a
            .command
            .error("displace_atoms needs the box")
            .hint("create it with create_box or read_data"));
    }
    let scale = if lattice {
        s.sim.lattice.spacing()
    } else {
        Vec3::repeat(1.0)
    };
    let dims = ["x", "y", "z"];
    let p = &mut s.sim.particles;
    let members: Vec<usize> = (0..p.len()).filter(|&k| p.mask[k] & bit != 0).collect();
    if style == "move" {
        let d = Vec3::new(
            a.f64(2, "dx")? * scale.x,
            a.f64(3, "dy")? * scale.y,
            a.f64(4, "dz")? * scale.z,
        );
        for &k in &members {
            p.x[k] += d;
        }
    } else if style == "random" {
        let d = Vec3::new(
            a.f64(2, "dx")? * scale.x,
            a.f64(3, "dy")? * scale.y,
            a.f64(4, "dz")? * scale.z,
        );
        let seed = a.i64(5, "seed")?;
        if !is_valid_seed(seed) || seed > i64::from(i32::MAX) {
            return Err(a.words[5]
                .error(format!(
                    "the seed must be a prime number above 10000, found {seed}"
                ))
                .hint("LIGGGHTS suggests 15485863, 15485867, 32452843, 32452867, 49979687"));
        }
        for &k in &members {
            let mut g = ParkMiller::at_position(seed as i32, &[p.x[k].x, p.x[k].y, p.x[k].z]);
            for dim in 0..3 {
                p.x[k][dim] += d[dim] * 2.0 * (g.uniform_scaled() - 0.5);
            }
        }
    } else {
        let dim = |k: usize, what: &str| -> DeckResult<usize> {
            let d = a.choice(k, what, &dims)?;
            Ok(dims.iter().position(|&x| x == d).unwrap_or(0))
        };
        let dd = dim(2, "displaced dimension")?;
        let (dlo, dhi) = (a.f64(3, "dlo")? * scale[dd], a.f64(4, "dhi")? * scale[dd]);
        let cd = dim(5, "coordinate dimension")?;
        let (clo, chi) = (a.f64(6, "clo")? * scale[cd], a.f64(7, "chi")? * scale[cd]);
        if chi <= clo {
            return Err(a.words[7].error("the coordinate range must have CHI > CLO"));
        }
        for &k in &members {
            let fraction = ((p.x[k][cd] - clo) / (chi - clo)).clamp(0.0, 1.0);
            p.x[k][dd] += dlo + fraction * (dhi - dlo);
        }
    }
    s.console.line("Displacing atoms ...");
    let domain = s.sim.domain.as_mut().expect("checked above");
    for k in 0..p.len() {
        domain.wrap(&mut p.x[k], &mut p.image[k]);
    }
    if let Some(k) = (0..p.len()).find(|&k| !domain.contains_fixed(&p.x[k])) {
        return Err(a.command.error(format!(
            "particle {} was moved out of the box through a fixed boundary, to ({}, {}, {})",
            p.id[k], p.x[k].x, p.x[k].y, p.x[k].z
        )));
    }
    let shrink = domain
        .boundary
        .iter()
        .flatten()
        .any(|b| matches!(b, Boundary::Shrink | Boundary::ShrinkMin));
    if shrink {
        domain.shrink_wrap(&p.x);
    }
    Ok(())
}
