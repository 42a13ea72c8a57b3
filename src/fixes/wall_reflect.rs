//! `fix ID group wall/reflect FACE POS [FACE POS]... [units box|lattice]`
//! (fix_wall_reflect.html): flat walls that reflect particles. After the position update of
//! each step (post_integrate) a particle that crossed a face by `delta` is put back inside
//! by the same `delta` and the normal component of its velocity changes sign:
//! lo face at `c`: if `x < c` then `x = c + (c - x)`, `v = -v`; hi face: if `x > c` then
//! `x = c - (x - c)`, `v = -v`. Only the particle centre is tested (no radius), no force and
//! no torque act, and the reflection is elastic.
//!
//! FACE is xlo, xhi, ylo, yhi, zlo or zhi; POS is `EDGE` (the current box face) or a number
//! (length units; times the lattice spacing with `units lattice`; default `units box`, as
//! the manual says). The dimension of a face must not be periodic.
//!
//! Debian's LIGGGHTS 3.8 build does not include this style, so it follows the manual only.

use super::FixHeader;
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::fix::{Fix, Stages, StepContext};
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str =
    "fix ID group wall/reflect xlo|xhi|ylo|yhi|zlo|zhi EDGE|POS ... [units box|lattice]";

/// Where one face is.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Position {
    /// The current box face.
    Edge,
    /// A fixed coordinate (length, already scaled to box units).
    At(f64),
}

/// One reflecting face.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Face {
    /// Dimension 0, 1, 2.
    dim: usize,
    /// The upper face of the dimension.
    upper: bool,
    position: Position,
}

/// Reflecting walls.
pub struct WallReflect {
    id: String,
    group_bit: u32,
    faces: Vec<Face>,
}

const FACES: [&str; 6] = ["xlo", "xhi", "ylo", "yhi", "zlo", "zhi"];

/// Parses the fix.
pub fn new(sim: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    let Some(domain) = &sim.domain else {
        return Err(a
            .command
            .error("fix wall/reflect needs the box")
            .hint("create the box first with create_box"));
    };
    let mut lattice = false;
    let mut given: Vec<(Face, Option<f64>)> = Vec::new();
    let mut i = 0;
    while i < a.len() {
        if a.words[i].text == "units" {
            lattice = a.choice(i + 1, "units", &["box", "lattice"])? == "lattice";
            i += 2;
            continue;
        }
        let face = a.choice(i, "face (or units)", &FACES)?;
        let k = FACES.iter().position(|f| *f == face).unwrap_or(0);
        let (dim, upper) = (k / 2, k % 2 == 1);
        if given.iter().any(|(f, _)| f.dim == dim && f.upper == upper) {
            return Err(a.words[i].error(format!("face {face} is given twice")));
        }
        if domain.periodic(dim) {
            return Err(a.words[i].error(format!(
                "face {face} lies in a periodic dimension; wall/reflect needs a non-periodic one"
            )));
        }
        let pos = a.word(i + 1, "wall position (EDGE or a number)")?;
        if pos.text.starts_with("v_") {
            return Err(pos.error("not supported yet: fix wall/reflect with a variable position"));
        }
        let value = if pos.text == "EDGE" {
            None
        } else {
            Some(a.f64(i + 1, "wall position")?)
        };
        let face = Face {
            dim,
            upper,
            position: Position::Edge,
        };
        given.push((face, value));
        i += 2;
    }
    if given.is_empty() {
        let (loc, width) = a.end_loc();
        return Err(crate::deck::diagnostic::Diagnostic::error(
            "fix wall/reflect needs at least one face and position",
        )
        .at(loc, width));
    }
    let spacing = sim.lattice.spacing();
    let faces = given
        .into_iter()
        .map(|(mut face, value)| {
            if let Some(v) = value {
                let scale = if lattice { spacing[face.dim] } else { 1.0 };
                face.position = Position::At(v * scale);
            }
            face
        })
        .collect();
    Ok(Box::new(WallReflect {
        id: h.id.clone(),
        group_bit: h.group_bit,
        faces,
    }))
}

impl Fix for WallReflect {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "wall/reflect"
    }

    fn stages(&self) -> Stages {
        Stages::POST_INTEGRATE
    }

    fn post_integrate(&mut self, ctx: &mut StepContext) {
        let p = &mut *ctx.particles;
        for face in &self.faces {
            let d = face.dim;
            let c = match face.position {
                Position::At(c) => c,
                Position::Edge if face.upper => ctx.domain.hi[d],
                Position::Edge => ctx.domain.lo[d],
            };
            for i in 0..p.len() {
                if p.mask[i] & self.group_bit == 0 {
                    continue;
                }
                let x = p.x[i][d];
                if (face.upper && x > c) || (!face.upper && x < c) {
                    p.x[i][d] = c + (c - x);
                    p.v[i][d] = -p.v[i][d];
                }
            }
        }
    }
}
