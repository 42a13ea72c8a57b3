//! `read_data FILE` and `write_data FILE [pair ii|ij]` (read_data.html, write_data.html):
//! LIGGGHTS data files of atom style granular.
//!
//! Layout: a title line (skipped), then header lines (`N atoms`, `N atom types`,
//! `LO HI xlo xhi`, `... ylo yhi`, `... zlo zhi`; `#` starts a comment, blank lines are
//! skipped; the first other line starts the body), then sections: a keyword line, one
//! skipped line, and one line per atom:
//! * `Atoms`: `id type diameter density x y z [ix iy iz]` (length, mass/length^3; the mass
//!   is `density * 4/3 pi (diameter/2)^3`);
//! * `Velocities`: `id vx vy vz omegax omegay omegaz` (length/time, rad/time).
//!
//! read_data creates the box with the `boundary` set before (periodic coordinates are
//! wrapped into it, others must lie inside) and the particles in group `all`; it prints
//! `  orthogonal box = (...) to (...)`, `  N atoms`, `  N velocities`. Errors point at the
//! line and column in the data file.
//!
//! write_data writes the current state in that layout as LIGGGHTS 3.8 does: title
//! `LAMMPS data file via write_data, version ..., timestep = N`, reals `%-1.16e` (17
//! significant digits: reading the file back gives the same doubles), the box of the
//! moment (shrink-wrapped faces as they are), image flags after each atom, particles in
//! their current order; a `*` in FILE becomes the step. It prints
//! `System init for write_data ...`. `pair ii|ij` is accepted: granular pair styles write no
//! coefficients.

use crate::deck::args::{parse_f64, parse_i64, Args};
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::deck::numfmt::{format_e, format_g};
use crate::deck::source::{FileId, Loc};
use crate::engine::domain::Domain;
use crate::engine::particles::{NewParticle, Vec3};
use crate::session::Session;
use std::fmt::Write as _;

/// One whitespace-separated token of a data-file line and its column.
struct Token<'a> {
    text: &'a str,
    col: u32,
}

/// A data file being read: its lines with comments removed, and where errors point.
struct DataFile<'a> {
    file: FileId,
    lines: Vec<&'a str>,
    /// Index of the next line to read (0-based).
    next: usize,
}

impl<'a> DataFile<'a> {
    /// The tokens of line `k` (0-based), without a `#` comment.
    fn tokens(&self, k: usize) -> Vec<Token<'a>> {
        let line = self.lines[k];
        let line = line.split('#').next().unwrap_or("");
        let mut out = Vec::new();
        let mut start = None;
        for (i, c) in line
            .char_indices()
            .chain(std::iter::once((line.len(), ' ')))
        {
            match (c.is_whitespace(), start) {
                (false, None) => start = Some(i),
                (true, Some(s)) => {
                    out.push(Token {
                        text: &line[s..i],
                        col: line[..s].chars().count() as u32 + 1,
                    });
                    start = None;
                }
                _ => {}
            }
        }
        out
    }

    /// An error at token `t` of line `k` (the command itself was well formed: no usage).
    fn error(&self, k: usize, t: &Token, message: impl Into<String>) -> Diagnostic {
        let loc = Loc {
            file: self.file,
            line: k as u32 + 1,
            col: t.col,
        };
        Diagnostic::error(message)
            .at(loc, t.text.chars().count())
            .while_running()
    }

    /// An error at the start of line `k` (or just after the last line).
    fn line_error(&self, k: usize, message: impl Into<String>) -> Diagnostic {
        let loc = Loc {
            file: self.file,
            line: k.min(self.lines.len().saturating_sub(1)) as u32 + 1,
            col: 1,
        };
        Diagnostic::error(message).at(loc, 1).while_running()
    }

    /// Token `i` of line `k` as a real number.
    fn real(&self, k: usize, tokens: &[Token], i: usize, what: &str) -> DeckResult<f64> {
        let t = &tokens[i];
        parse_f64(t.text).ok_or_else(|| {
            self.error(
                k,
                t,
                format!("expected a number for {what}, found '{}'", t.text),
            )
        })
    }

    /// Token `i` of line `k` as an integer.
    fn integer(&self, k: usize, tokens: &[Token], i: usize, what: &str) -> DeckResult<i64> {
        let t = &tokens[i];
        parse_i64(t.text).ok_or_else(|| {
            self.error(
                k,
                t,
                format!("expected an integer for {what}, found '{}'", t.text),
            )
        })
    }
}

/// Header counts and box of a data file.
struct Header {
    atoms: i64,
    types: i64,
    lo: Vec3,
    hi: Vec3,
}

/// `read_data FILE`.
pub fn read_data(s: &mut Session, a: Args) -> DeckResult<()> {
    let word = a.word(0, "data file")?;
    if let Some(extra) = a.words.get(1) {
        return Err(extra.error("not supported yet: read_data keywords (fix ...)"));
    }
    if s.sim.atom_style.is_none() {
        return Err(word
            .error("read_data needs an atom style")
            .hint("put 'atom_style granular' before read_data"));
    }
    if s.sim.domain.is_some() {
        return Err(word.error("read_data cannot be used after the box is defined"));
    }
    if word.text.ends_with(".gz") {
        return Err(word.error("not supported yet: gzipped data files"));
    }
    let path = s.resolve_path(word);
    let text = std::fs::read_to_string(&path)
        .map_err(|e| word.error(format!("cannot read data file '{}': {e}", word.text)))?;
    let dir = path
        .parent()
        .map(std::path::Path::to_path_buf)
        .unwrap_or_default();
    let file = s.sources.add(word.text.clone(), &dir, text);
    let text = s.sources.get(file).text.clone();
    let mut data = DataFile {
        file,
        lines: text.lines().collect(),
        next: 1,
    };
    let header = read_header(&mut data)?;
    let domain = Domain::new(header.lo, header.hi, s.sim.boundary);
    let ntypes = header.types as usize;
    let mut atoms_read = false;
    let mut velocities = 0;
    let mut created = Vec::new();
    while data.next < data.lines.len() {
        let k = data.next;
        let tokens = data.tokens(k);
        data.next += 1;
        if tokens.is_empty() {
            continue;
        }
        let keyword: Vec<&str> = tokens.iter().map(|t| t.text).collect();
        let keyword = keyword.join(" ");
        data.next += 1;
        match keyword.as_str() {
            "Atoms" => {
                created = read_atoms(&mut data, &header, &domain, ntypes)?;
                atoms_read = true;
            }
            "Velocities" => {
                if !atoms_read {
                    return Err(data.line_error(k, "the Velocities section must follow the Atoms section"));
                }
                velocities = read_velocities(&mut data, &header, &mut created)?;
            }
            other => {
                return Err(data.error(
                    k,
                    &tokens[0],
                    format!("not supported yet: data file section '{other}' (granular data files have Atoms and Velocities)"),
                ))
            }
        }
    }
    if header.atoms > 0 && !atoms_read {
        return Err(data.line_error(
            data.lines.len(),
            format!(
                "the header announces {} atoms but there is no Atoms section",
                header.atoms
            ),
        ));
    }
    let g = |v: f64| format_g(v, 6);
    s.console.line(&format!(
        "  orthogonal box = ({} {} {}) to ({} {} {})",
        g(header.lo.x),
        g(header.lo.y),
        g(header.lo.z),
        g(header.hi.x),
        g(header.hi.y),
        g(header.hi.z)
    ));
    s.sim.ntypes = ntypes;
    s.sim.domain = Some(domain);
    for atom in created {
        let i = s.sim.particles.push(atom.particle);
        let p = &mut s.sim.particles;
        p.image[i] = atom.image;
        p.v[i] = atom.v;
        p.omega[i] = atom.omega;
    }
    s.sim.particles_added();
    s.console.line(&format!("  {} atoms", header.atoms));
    if velocities > 0 {
        s.console.line(&format!("  {velocities} velocities"));
    }
    Ok(())
}

/// Reads the header lines after the title; leaves `data.next` at the first body line.
fn read_header(data: &mut DataFile) -> DeckResult<Header> {
    let mut h = Header {
        atoms: 0,
        types: 0,
        lo: Vec3::repeat(-0.5),
        hi: Vec3::repeat(0.5),
    };
    while data.next < data.lines.len() {
        let k = data.next;
        let tokens = data.tokens(k);
        if tokens.is_empty() {
            data.next += 1;
            continue;
        }
        let words: Vec<&str> = tokens.iter().map(|t| t.text).collect();
        match words.as_slice() {
            [_, "atoms"] => h.atoms = data.integer(k, &tokens, 0, "the number of atoms")?,
            [_, "atom", "types"] => {
                h.types = data.integer(k, &tokens, 0, "the number of atom types")?
            }
            [_, _, lo @ ("xlo" | "ylo" | "zlo"), _] => {
                let d = ["xlo", "ylo", "zlo"]
                    .iter()
                    .position(|x| x == lo)
                    .unwrap_or(0);
                h.lo[d] = data.real(k, &tokens, 0, "the lower bound")?;
                h.hi[d] = data.real(k, &tokens, 1, "the upper bound")?;
                if h.hi[d] <= h.lo[d] {
                    return Err(data.error(
                        k,
                        &tokens[1],
                        "the upper bound must exceed the lower one",
                    ));
                }
            }
            [_, _, _, "xy", "xz", "yz"] => {
                return Err(data.error(
                    k,
                    &tokens[3],
                    "not supported yet: triclinic boxes (xy xz yz)",
                ))
            }
            [n, rest @ ..] if parse_i64(n).is_some() && !rest.is_empty() => {
                if parse_i64(n) != Some(0) {
                    return Err(data.error(
                        k,
                        &tokens[1],
                        format!(
                            "not supported yet: '{}' in a granular data file",
                            rest.join(" ")
                        ),
                    ));
                }
            }
            _ => break,
        }
        data.next += 1;
    }
    if h.atoms < 0 {
        return Err(data.line_error(1, "the number of atoms must not be negative"));
    }
    if h.types < 1 {
        return Err(data.line_error(1, "the header must give 'N atom types' with N >= 1"));
    }
    Ok(h)
}

/// A particle read from the Atoms section, with what `push` does not set.
struct ReadAtom {
    particle: NewParticle,
    image: [i32; 3],
    v: Vec3,
    omega: Vec3,
}

/// Reads `header.atoms` lines of the Atoms section.
fn read_atoms(
    data: &mut DataFile,
    header: &Header,
    domain: &Domain,
    ntypes: usize,
) -> DeckResult<Vec<ReadAtom>> {
    let mut atoms: Vec<ReadAtom> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for _ in 0..header.atoms {
        let k = data.next;
        if k >= data.lines.len() {
            return Err(data.line_error(
                k,
                format!(
                    "the Atoms section ends after {} of {} atoms",
                    atoms.len(),
                    header.atoms
                ),
            ));
        }
        data.next += 1;
        let t = data.tokens(k);
        if t.len() != 7 && t.len() != 10 {
            return Err(data.line_error(
                k,
                format!(
                "an atom line of atom style granular has 7 values (id type diameter density x y z) \
                 or 10 (with ix iy iz), found {}",
                t.len()
            ),
            ));
        }
        let id = data.integer(k, &t, 0, "the atom ID")?;
        if id < 1 || !seen.insert(id) {
            return Err(data.error(
                k,
                &t[0],
                format!("atom ID {id} is not positive or not unique"),
            ));
        }
        let kind = data.integer(k, &t, 1, "the atom type")?;
        if kind < 1 || kind as usize > ntypes {
            return Err(data.error(
                k,
                &t[1],
                format!("atom type {kind} is out of range: the header has {ntypes} type(s)"),
            ));
        }
        let diameter = data.real(k, &t, 2, "the diameter")?;
        if diameter <= 0.0 {
            return Err(data.error(
                k,
                &t[2],
                format!("the diameter must be positive, found {diameter}"),
            ));
        }
        let density = data.real(k, &t, 3, "the density")?;
        if density <= 0.0 {
            return Err(data.error(
                k,
                &t[3],
                format!("the density must be positive, found {density}"),
            ));
        }
        let mut x = Vec3::zeros();
        for d in 0..3 {
            x[d] = data.real(k, &t, 4 + d, "a coordinate")?;
        }
        let mut image = [0i32; 3];
        if t.len() == 10 {
            for d in 0..3 {
                let n = data.integer(k, &t, 7 + d, "an image flag")?;
                image[d] = i32::try_from(n)
                    .map_err(|_| data.error(k, &t[7 + d], "the image flag is too large"))?;
            }
        }
        domain.wrap(&mut x, &mut image);
        let inside = (0..3)
            .all(|d| domain.periodic(d) || (x[d] >= domain.lo[d] && x[d] <= domain.hi[d]))
            && domain.contains_fixed(&x);
        if !inside {
            return Err(data.error(
                k,
                &t[4],
                format!(
                    "atom {id} at ({}, {}, {}) lies outside the box",
                    x.x, x.y, x.z
                ),
            ));
        }
        atoms.push(ReadAtom {
            particle: NewParticle {
                id,
                kind: kind as u32,
                x,
                radius: 0.5 * diameter,
                density,
            },
            image,
            v: Vec3::zeros(),
            omega: Vec3::zeros(),
        });
    }
    Ok(atoms)
}

/// Reads `header.atoms` lines of the Velocities section into `atoms`; returns the count.
fn read_velocities(
    data: &mut DataFile,
    header: &Header,
    atoms: &mut [ReadAtom],
) -> DeckResult<usize> {
    let index: std::collections::HashMap<i64, usize> = atoms
        .iter()
        .enumerate()
        .map(|(i, a)| (a.particle.id, i))
        .collect();
    for n in 0..header.atoms as usize {
        let k = data.next;
        if k >= data.lines.len() {
            return Err(data.line_error(
                k,
                format!(
                    "the Velocities section ends after {n} of {} atoms",
                    header.atoms
                ),
            ));
        }
        data.next += 1;
        let t = data.tokens(k);
        if t.len() != 7 {
            return Err(data.line_error(
                k,
                format!(
                    "a velocity line has 7 values (id vx vy vz omegax omegay omegaz), found {}",
                    t.len()
                ),
            ));
        }
        let id = data.integer(k, &t, 0, "the atom ID")?;
        let &i = index.get(&id).ok_or_else(|| {
            data.error(
                k,
                &t[0],
                format!("atom ID {id} is not in the Atoms section"),
            )
        })?;
        for d in 0..3 {
            atoms[i].v[d] = data.real(k, &t, 1 + d, "a velocity")?;
            atoms[i].omega[d] = data.real(k, &t, 4 + d, "an angular velocity")?;
        }
    }
    Ok(header.atoms as usize)
}

/// `write_data FILE [pair ii|ij]`.
pub fn write_data(s: &mut Session, a: Args) -> DeckResult<()> {
    let word = a.word(0, "data file")?;
    if a.len() > 1 {
        a.expect_count(3, 3)?;
        a.choice(1, "keyword", &["pair"])?;
        a.choice(2, "pair coefficient style", &["ii", "ij"])?;
    }
    let Some(domain) = &s.sim.domain else {
        return Err(a
            .command
            .error("write_data needs the box")
            .hint("create it with create_box or read_data"));
    };
    let sim = &s.sim;
    let e = |v: f64| format_e(v, 16);
    let mut out = String::new();
    let _ = writeln!(
        out,
        "LAMMPS data file via write_data, version wetdem {}, timestep = {}",
        env!("CARGO_PKG_VERSION"),
        sim.step
    );
    let p = &sim.particles;
    let _ = write!(out, "\n{} atoms\n{} atom types\n\n", p.len(), sim.ntypes);
    for (d, name) in ["x", "y", "z"].iter().enumerate() {
        let _ = writeln!(
            out,
            "{} {} {name}lo {name}hi",
            e(domain.lo[d]),
            e(domain.hi[d])
        );
    }
    if !p.is_empty() {
        out.push_str("\nAtoms\n\n");
        for i in 0..p.len() {
            let (x, im) = (p.x[i], p.image[i]);
            let _ = writeln!(
                out,
                "{} {} {} {} {} {} {} {} {} {}",
                p.id[i],
                p.kind[i],
                e(2.0 * p.radius[i]),
                e(p.density[i]),
                e(x.x),
                e(x.y),
                e(x.z),
                im[0],
                im[1],
                im[2]
            );
        }
        out.push_str("\nVelocities\n\n");
        for i in 0..p.len() {
            let (v, w) = (p.v[i], p.omega[i]);
            let _ = writeln!(
                out,
                "{} {} {} {} {} {} {}",
                p.id[i],
                e(v.x),
                e(v.y),
                e(v.z),
                e(w.x),
                e(w.y),
                e(w.z)
            );
        }
    }
    let name = word.text.replace('*', &sim.step.to_string());
    s.console.line("System init for write_data ...");
    std::fs::write(&name, out)
        .map_err(|err| word.error(format!("cannot write data file '{name}': {err}")))
}
