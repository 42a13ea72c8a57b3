//! `write_restart FILE`, `restart 0 | N FILE | N FILE1 FILE2` and `read_restart FILE`
//! (manual write_restart, restart, read_restart): HDF5 snapshots of the whole state
//! ([`crate::output::restart`]; docs/restart.md).

use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::deck::numfmt::format_g;
use crate::deck::words::Word;
use crate::engine::Simulation;
use crate::output::restart::resume::{fingerprint, Restored};
use crate::output::restart::snapshot::Snapshot;
use crate::output::restart::{file_for_step, reader, writer, Schedule};
use crate::session::{Mode, Session};

/// Refuses the multi-processor forms (`%` in the name), which wetdem, serial, does not write.
fn file_name(word: &Word) -> DeckResult<&str> {
    if word.text.contains('%') {
        return Err(word
            .error("not supported: '%' in a restart file name (one file per processor)")
            .hint("wetdem runs on one process and writes one file; drop the '%'"));
    }
    Ok(&word.text)
}

/// Writes the snapshot of the current state to `path`: the fixes' states, and the states
/// still waiting after a `read_restart` for their fix to be defined again.
pub fn write_snapshot(
    sim: &Simulation,
    sources: &crate::deck::source::SourceMap,
    restored: Option<&Restored>,
    path: &str,
) -> Result<(), String> {
    let deck = sources
        .files()
        .iter()
        .map(|f| (f.name.clone(), f.text.clone()))
        .collect();
    let mut snapshot = Snapshot::capture(sim, deck)?;
    if let Some(r) = restored {
        for data in &r.fixes {
            if !snapshot.fixes.iter().any(|f| f.id == data.id) {
                snapshot.fixes.push(data.clone());
            }
        }
        if let (Some(stored), Some(pair)) = (&r.pair, &snapshot.pair) {
            if stored.model == pair.model {
                snapshot.pair = Some(stored.clone());
            }
        }
    }
    writer::write(&snapshot, path)
}

/// `write_restart FILE`: a `*` in FILE becomes the step. Not written in `--check`.
pub fn write_restart(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 1)?;
    let word = &a.words[0];
    let name = file_name(word)?;
    if s.sim.domain.is_none() {
        return Err(word
            .error("write_restart needs the box")
            .hint("create it with create_box, read_data or read_restart"));
    }
    if s.mode == Mode::Check {
        return Ok(());
    }
    let path = file_for_step(name, s.sim.step);
    write_snapshot(&s.sim, &s.sources, s.restored.as_ref(), &path).map_err(|m| word.error(m))
}

/// `restart 0` | `restart N FILE` | `restart N FILE1 FILE2`.
pub fn restart(s: &mut Session, a: Args) -> DeckResult<()> {
    let every = a.count(0, "interval N")?;
    if every == 0 {
        a.expect_count(1, 1)?;
        s.restart = Schedule::default();
        return Ok(());
    }
    a.expect_count(2, 3)?;
    let files = a.words[1..]
        .iter()
        .map(|w| file_name(w).map(str::to_string))
        .collect::<DeckResult<Vec<_>>>()?;
    s.restart = Schedule::new(every, files);
    Ok(())
}

/// `read_restart FILE`: restores the state of a snapshot into a simulation without a box.
/// A `*` in FILE picks the file of that pattern with the largest step (as LIGGGHTS does).
pub fn read_restart(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 1)?;
    let word = &a.words[0];
    file_name(word)?;
    if s.sim.domain.is_some() {
        return Err(word
            .error("read_restart cannot be used after the box is defined")
            .hint("read_restart makes the box and the particles: put it before create_box, read_data and create_atoms"));
    }
    let path = if word.text.contains('*') {
        latest(word)?
    } else {
        s.resolve_path(word).display().to_string()
    };
    let snapshot = reader::read(&path).map_err(|m| word.error(m))?;
    let mut sim = Simulation::default();
    // Settings the deck gave before read_restart that the snapshot does not hold.
    sim.lost_policy = s.sim.lost_policy;
    snapshot
        .apply(&mut sim)
        .map_err(|m| word.error(format!("restart file '{path}' is inconsistent: {m}")))?;
    s.console.line(&format!("Reading restart file {path}"));
    s.console.line(&format!(
        "  restoring atom style {} from restart",
        snapshot.atom_style
    ));
    let d = sim.domain.as_ref().expect("applied");
    s.console.line(&format!(
        "  orthogonal box = ({} {} {}) to ({} {} {})",
        format_g(d.lo.x, 6),
        format_g(d.lo.y, 6),
        format_g(d.lo.z, 6),
        format_g(d.hi.x, 6),
        format_g(d.hi.y, 6),
        format_g(d.hi.z, 6)
    ));
    s.console.line(&format!(
        "  {} atoms (step {})",
        sim.particles.len(),
        sim.step
    ));
    s.restored = Some(Restored {
        file: path,
        fixes: snapshot.fixes,
        had_pair: snapshot.pair.is_some(),
        pair: snapshot.pair,
        pair_given: false,
        exact: true,
        particles: fingerprint(&sim.particles),
    });
    s.sim = sim;
    Ok(())
}

/// The file matching the pattern `word` (one `*`) with the largest step.
fn latest(word: &Word) -> DeckResult<String> {
    let path = std::path::Path::new(&word.text);
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    let pattern = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let Some((head, tail)) = pattern.split_once('*') else {
        return Err(word.error("a '*' is allowed in the file name only"));
    };
    let best = std::fs::read_dir(dir)
        .map_err(|e| word.error(format!("cannot list '{}': {e}", dir.display())))?
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            let middle = name.strip_prefix(head)?.strip_suffix(tail)?;
            middle.parse::<i64>().ok().map(|step| (step, name))
        })
        .max();
    match best {
        Some((_, name)) => Ok(dir.join(name).display().to_string()),
        None => Err(word.error(format!(
            "no file matches '{}' (the '*' stands for a step number)",
            word.text
        ))),
    }
}
