//! Dumps (dump.html, dump_modify.html, undump.html): snapshots of per-particle quantities
//! written to files during runs. One file per style, registered by name in [`registry`];
//! what all styles share (the schedule, the file names, the particle selection and the
//! column values) lives here.
//!
//! Schedule, as LIGGGHTS 3.8 does it (docs/dev/liggghts-behaviour.md section 9): at the
//! set-up of every run a dump writes the current step if it is a multiple of N and was not
//! written already (or if it never wrote and `dump_modify first yes`); then at every step
//! that is a multiple of N — not necessarily the run's last step. With
//! `dump_modify every v_name` the equal-style variable, evaluated at set-up and after each
//! frame, gives the next step to write (so the set-up step is written only with
//! `first yes`).
//!
//! Files: a `*` in the name becomes the step (zero-padded to `dump_modify pad` digits), one
//! file per frame; otherwise all frames go to one file, opened at the first frame (emptied
//! unless `dump_modify append yes`). A `%` (LIGGGHTS's processor number) becomes `0`.
//! Missing folders are created. Every frame is flushed as soon as it is written, so a run
//! that stops leaves complete frames.
//!
//! Particle order: wetdem's storage order (creation order, minus removed particles) unless
//! `dump_modify sort id`. LIGGGHTS sorts its particles spatially, so its unsorted dumps list
//! them in another order: compare unsorted dumps by ID.

pub mod arrays;
pub mod columns;
pub mod custom;
pub mod custom_vtk;
pub mod hdf5;
pub mod local;
pub mod reader;
pub mod units;
pub mod xdmf;

use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::deck::evaluate::Evaluator;
use crate::deck::suggest::did_you_mean;
use crate::deck::variables::{Variable, Variables};
use crate::deck::words::Word;
use crate::engine::particles::Vec3;
use crate::engine::Simulation;
use crate::registry::{liggghts_names, Registry};
use columns::{Column, Values};
use indexmap::IndexMap;
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::Path;

/// One snapshot as the styles see it.
pub struct Frame<'a> {
    /// The step.
    pub step: i64,
    /// The simulated time (time units).
    pub time: f64,
    /// Lower corner of the current box (shrink-wrapped faces as last reset).
    pub lo: Vec3,
    /// Upper corner of the current box.
    pub hi: Vec3,
    /// Boundary letters per dimension (`pp`, `ff`, `mm`, ...).
    pub boundary: [String; 3],
    /// Positions of the dumped particles, in row order.
    pub positions: Vec<Vec3>,
    /// The columns.
    pub columns: &'a [Column],
    /// Their values, one entry per column, each in row order.
    pub values: Vec<Values>,
}

impl Frame<'_> {
    /// Number of dumped particles.
    pub fn rows(&self) -> usize {
        self.positions.len()
    }
}

/// The start of a frame of LIGGGHTS's text dumps (custom, local): `ITEM: TIMESTEP`, the
/// step, `ITEM: NUMBER OF <what>`, `n`, `ITEM: BOX BOUNDS` with the boundary letters and the
/// box (`%g %g` per dimension).
pub fn text_header(frame: &Frame, what: &str, n: usize) -> String {
    let mut out = format!(
        "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF {what}\n{n}\nITEM: BOX BOUNDS {} {} {}\n",
        frame.step, frame.boundary[0], frame.boundary[1], frame.boundary[2]
    );
    for d in 0..3 {
        out.push_str(&format!(
            "{} {}\n",
            crate::deck::numfmt::format_g(frame.lo[d], 6),
            crate::deck::numfmt::format_g(frame.hi[d], 6)
        ));
    }
    out
}

/// What a dump style does.
pub trait DumpStyle: Send {
    /// The style name.
    fn style(&self) -> &'static str;
    /// The columns it writes.
    fn columns(&self) -> &[Column];
    /// Applies the style's own `dump_modify` keyword at `a.words[i]` (`format`, `binary`,
    /// ...): the number of words it took, or None when the style has no such keyword.
    fn modify(&mut self, _a: &Args, _i: usize) -> Option<DeckResult<usize>> {
        None
    }
    /// Whether every frame must go to its own file (the name then needs a `*`).
    fn file_per_frame(&self) -> bool {
        false
    }
    /// The frame's values when its rows are not the group's particles but a compute's
    /// entries (dump local), one entry per value word; None for per-particle styles.
    fn entries(&self, _sim: &Simulation) -> Option<Result<Vec<Values>, String>> {
        None
    }
    /// Renders one frame for the file `target` names: its bytes, or, for a style that
    /// manages its own file (HDF5), the frame written and flushed.
    fn render(&mut self, frame: &Frame, target: &Target) -> Result<Rendered, String>;
    /// A second file written with each frame (custom/vtk's bounding box): the text that is
    /// put before the step in place of the `*`, and the file's bytes.
    fn companion(&self, _frame: &Frame) -> Option<(&'static str, Vec<u8>)> {
        None
    }
}

/// The file a frame goes to.
pub struct Target<'a> {
    /// Its path (`*` and `%` replaced).
    pub path: &'a str,
    /// `dump_modify append yes`: add to an existing file instead of emptying it.
    pub append: bool,
    /// One file per frame (a `*` in the dump's file name): no frame is written to this
    /// path after this one.
    pub per_frame: bool,
}

/// What rendering a frame produced.
pub enum Rendered {
    /// The frame's bytes, for the dump to write to its file.
    Bytes(Vec<u8>),
    /// The style wrote the frame to the target itself and flushed it.
    Written,
}

/// What every `dump ID group STYLE N FILE` line gives a style.
pub struct DumpHeader<'a> {
    /// The file-name word.
    pub file: &'a Word,
}

/// Builds a style from its header and the words after the file name.
pub type DumpCtor = fn(&DumpHeader, Args, &Simulation) -> DeckResult<Box<dyn DumpStyle>>;

/// The table of dump styles.
pub fn registry() -> Registry<DumpCtor> {
    let mut r: Registry<DumpCtor> = Registry::new("dump style", "dump", liggghts_names::DUMPS);
    r.add("custom", custom::USAGE, custom::new)
        .add("custom/vtk", custom_vtk::USAGE, custom_vtk::new)
        .add("hdf5", hdf5::USAGE, hdf5::new)
        .add("local", local::USAGE, local::new);
    r
}

/// When a dump writes.
#[derive(Clone, Debug)]
enum Every {
    /// Every N steps (multiples of N).
    Steps(u64),
    /// At the steps an equal-style variable gives (`dump_modify every v_name`); the word
    /// names it, for errors.
    Variable(Word),
}

/// `dump_modify` keywords of LIGGGHTS that wetdem does not implement yet.
const NOT_YET: &[&str] = &[
    "element",
    "fileper",
    "image",
    "nfile",
    "precision",
    "region",
    "scale",
    "thresh",
    "unwrap",
    "compressor",
    "acolor",
    "adiam",
    "amap",
    "backcolor",
    "bcolor",
    "bdiam",
    "bitrate",
    "boxcolor",
    "color",
    "framerate",
];

/// The widest step `dump_modify pad` may ask for (a step has at most 19 digits).
const MAX_PAD: u64 = 64;

/// Keywords only some styles take: `format` (custom), `binary` and `label` (custom/vtk).
const STYLE_SPECIFIC: &[&str] = &["format", "binary", "label"];

/// Keywords every style takes.
const COMMON: &[&str] = &["every", "first", "sort", "pad", "append", "flush", "buffer"];

/// One dump.
pub struct Dump {
    id: String,
    group_bit: u32,
    file: Word,
    every: Every,
    first: bool,
    sort_id: bool,
    pad: usize,
    append: bool,
    style: Box<dyn DumpStyle>,
    /// The next step to write, set at each run's set-up.
    next: Option<i64>,
    /// The last step written.
    last: Option<i64>,
    /// The open file of a single-file dump.
    stream: Option<File>,
}

impl Dump {
    /// A dump of the particles in `group_bit` every `every` steps (> 0) to `file`.
    pub fn new(
        id: &str,
        group_bit: u32,
        every: u64,
        file: Word,
        style: Box<dyn DumpStyle>,
    ) -> Dump {
        Dump {
            id: id.to_string(),
            group_bit,
            file,
            every: Every::Steps(every),
            first: false,
            sort_id: false,
            pad: 0,
            append: false,
            style,
            next: None,
            last: None,
            stream: None,
        }
    }

    /// Applies the `dump_modify` keyword at `a.words[i]` and its values; returns the number
    /// of words used.
    pub fn modify(&mut self, a: &Args, i: usize) -> DeckResult<usize> {
        let word = a.word(i, "dump_modify keyword")?;
        match word.as_str() {
            "every" => {
                let value = a.word(i + 1, "dump interval N or v_name")?;
                self.every = match value.as_str().strip_prefix("v_") {
                    Some(name) if !name.is_empty() => Every::Variable(value.clone()),
                    _ => Every::Steps(positive(a, i + 1, "dump interval")?),
                };
                Ok(2)
            }
            "first" => {
                self.first = a.yes_no(i + 1, "first")?;
                Ok(2)
            }
            "sort" => {
                let value = a.word(i + 1, "sort setting (off|id)")?;
                self.sort_id = match value.as_str() {
                    "id" => true,
                    "off" => false,
                    other if other.parse::<i64>().is_ok() => {
                        return Err(value.error(format!(
                            "not supported yet: dump_modify sort {other} (by column)"
                        )))
                    }
                    other => {
                        return Err(value
                            .error(format!("expected a sort setting (off|id), found '{other}'")))
                    }
                };
                Ok(2)
            }
            "pad" => {
                let pad = a.count(i + 1, "pad width")?;
                if pad > MAX_PAD {
                    return Err(
                        a.words[i + 1].error(format!("pad {pad}: at most {MAX_PAD} digits"))
                    );
                }
                self.pad = pad as usize;
                Ok(2)
            }
            "append" => {
                if self.style.file_per_frame() {
                    return Err(word.error(format!(
                        "dump_modify append does not apply to dump {}: every frame is its own file",
                        self.style.style()
                    )));
                }
                self.append = a.yes_no(i + 1, "append")?;
                Ok(2)
            }
            // wetdem flushes every frame and formats every line itself: these change nothing.
            "flush" | "buffer" => {
                a.yes_no(i + 1, word.as_str())?;
                Ok(2)
            }
            key => match self.style.modify(a, i) {
                Some(used) => used,
                None if STYLE_SPECIFIC.contains(&key) => Err(word.error(format!(
                    "dump_modify {key} does not apply to dump {}",
                    self.style.style()
                ))),
                None if NOT_YET.contains(&key) => {
                    Err(word.error(format!("not supported yet: dump_modify {key}")))
                }
                None => Err(word.error(format!(
                    "unknown dump_modify keyword '{key}'{}",
                    did_you_mean(
                        key,
                        COMMON.iter().chain(STYLE_SPECIFIC).chain(NOT_YET).copied()
                    )
                ))),
            },
        }
    }

    /// Checks what a run needs and LIGGGHTS checks at its start: the variables named by
    /// `v_` columns are atom-style, and an `every` variable is equal-style.
    pub fn check(&self, sim: &Simulation, vars: &Variables) -> DeckResult<()> {
        columns::check_variables(self.style.columns(), sim, vars)?;
        if let Every::Variable(word) = &self.every {
            let name = &word.text[2..];
            match vars.get(name) {
                Some(Variable::Equal(_)) => {}
                Some(other) => {
                    return Err(word.error(format!(
                        "dump_modify every: variable '{name}' is {}-style, not equal-style",
                        other.style()
                    )))
                }
                None => {
                    return Err(word.error(format!(
                        "variable '{name}' is not defined{}",
                        did_you_mean(name, vars.names())
                    )))
                }
            }
        }
        Ok(())
    }

    /// Run set-up: writes the current step if due, then schedules the next frame.
    pub fn setup(&mut self, sim: &Simulation, vars: &Variables) -> DeckResult<()> {
        self.check(sim, vars)?;
        let step = sim.step;
        let multiple = matches!(self.every, Every::Steps(n) if step.rem_euclid(n as i64) == 0);
        if (multiple && self.last != Some(step)) || (self.last.is_none() && self.first) {
            self.write(sim, vars)?;
        }
        self.schedule(sim, vars)
    }

    /// Whether a frame is due at `step`.
    pub fn due(&self, step: i64) -> bool {
        self.next == Some(step)
    }

    /// Writes the frame due at the current step and schedules the next.
    pub fn write_due(&mut self, sim: &Simulation, vars: &Variables) -> DeckResult<()> {
        self.write(sim, vars)?;
        self.schedule(sim, vars)
    }

    /// Sets the next step to write after the current one.
    fn schedule(&mut self, sim: &Simulation, vars: &Variables) -> DeckResult<()> {
        let step = sim.step;
        self.next = Some(match &self.every {
            Every::Steps(n) => {
                let n = *n as i64;
                (step.div_euclid(n) + 1) * n
            }
            Every::Variable(word) => {
                let value = Evaluator::new(vars, sim)
                    .variable_value(&word.text[2..])
                    .map_err(|m| word.error(m))?;
                let next = value as i64;
                if !value.is_finite() || next <= step {
                    return Err(word.error(format!(
                        "dump_modify every {}: the variable gave {value} at step {step}; \
                         it must give a later step",
                        word.text
                    )));
                }
                next
            }
        });
        Ok(())
    }

    /// The file name of the frame at `step` (`*` replaced with `prefix` and the step).
    fn path(&self, prefix: &str, step: i64) -> String {
        let name = self.file.text.replacen('%', "0", 1);
        match name.split_once('*') {
            Some((head, tail)) => {
                format!("{head}{prefix}{step:0width$}{tail}", width = self.pad)
            }
            None => name,
        }
    }

    /// Writes one frame of the current state.
    fn write(&mut self, sim: &Simulation, vars: &Variables) -> DeckResult<()> {
        let p = &sim.particles;
        let mut rows: Vec<usize> = (0..p.len())
            .filter(|&i| p.mask[i] & self.group_bit != 0)
            .collect();
        if self.sort_id {
            rows.sort_by_key(|&i| p.id[i]);
        }
        let domain = sim
            .domain
            .as_ref()
            .ok_or_else(|| self.file.error("a dump needs the box"))?;
        // A copy: the style is borrowed mutably to render (a few words per frame).
        let columns = self.style.columns().to_vec();
        let values = match self.style.entries(sim) {
            Some(entries) => {
                rows.clear();
                entries.map_err(|m| self.file.error(m))?
            }
            None => columns
                .iter()
                .map(|c| columns::evaluate(c, &rows, sim, vars))
                .collect::<Result<Vec<_>, _>>()?,
        };
        let frame = Frame {
            step: sim.step,
            time: sim.time(),
            lo: domain.lo,
            hi: domain.hi,
            boundary: [0, 1, 2].map(|d| domain.boundary_code(d)),
            positions: columns::positions(&rows, sim),
            columns: &columns,
            values,
        };
        let step = frame.step;
        let per_frame = self.file.text.contains('*');
        let path = self.path("", if per_frame { step } else { 0 });
        let target = Target {
            path: &path,
            append: self.append,
            per_frame,
        };
        let rendered = self
            .style
            .render(&frame, &target)
            .map_err(|m| self.file.error(format!("dump {}: {m}", self.id)))?;
        let companion = self.style.companion(&frame);
        match rendered {
            Rendered::Bytes(bytes) if per_frame => self.write_file(&path, &bytes, self.append)?,
            Rendered::Bytes(bytes) => self.write_stream(&bytes)?,
            Rendered::Written => {}
        }
        if let Some((prefix, bytes)) = companion {
            self.write_file(&self.path(&format!("{prefix}_"), step), &bytes, false)?;
        }
        self.last = Some(step);
        Ok(())
    }

    fn io_error(&self, path: &str, e: std::io::Error) -> Diagnostic {
        self.file
            .error(format!("dump {}: cannot write '{path}': {e}", self.id))
    }

    /// Writes one whole file.
    fn write_file(&self, path: &str, bytes: &[u8], append: bool) -> DeckResult<()> {
        let mut file = open(path, append).map_err(|e| self.io_error(path, e))?;
        file.write_all(bytes)
            .and_then(|()| file.flush())
            .map_err(|e| self.io_error(path, e))
    }

    /// Appends a frame to the single file, opening it at the first frame.
    fn write_stream(&mut self, bytes: &[u8]) -> DeckResult<()> {
        let path = self.path("", 0);
        if self.stream.is_none() {
            self.stream = Some(open(&path, self.append).map_err(|e| self.io_error(&path, e))?);
        }
        let result = match self.stream.as_mut() {
            Some(file) => file.write_all(bytes).and_then(|()| file.flush()),
            None => Ok(()),
        };
        result.map_err(|e| self.io_error(&path, e))
    }
}

/// Opens a dump file for writing (emptied, or appended to), creating missing folders.
fn open(path: &str, append: bool) -> std::io::Result<File> {
    if let Some(dir) = Path::new(path).parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir)?;
        }
    }
    let mut options = OpenOptions::new();
    options.create(true);
    if append {
        options.append(true);
    } else {
        options.write(true).truncate(true);
    }
    options.open(path)
}

/// Argument `i` as a positive integer.
fn positive(a: &Args, i: usize, what: &str) -> DeckResult<u64> {
    let n = a.count(i, what)?;
    if n == 0 {
        return Err(a.words[i].error(format!("{what} must be positive, found 0")));
    }
    Ok(n)
}

/// The session's dumps, in definition order (the order they write in).
#[derive(Default)]
pub struct Dumps {
    list: IndexMap<String, Dump>,
}

impl Dumps {
    /// The dump with this ID.
    pub fn get_mut(&mut self, id: &str) -> Option<&mut Dump> {
        self.list.get_mut(id)
    }

    /// Whether a dump has this ID.
    pub fn contains(&self, id: &str) -> bool {
        self.list.contains_key(id)
    }

    /// Adds a dump.
    pub fn insert(&mut self, dump: Dump) {
        self.list.insert(dump.id.clone(), dump);
    }

    /// Removes a dump (closing its file); false if there is none with this ID.
    pub fn remove(&mut self, id: &str) -> bool {
        self.list.shift_remove(id).is_some()
    }

    /// The dump IDs.
    pub fn ids(&self) -> impl Iterator<Item = &str> {
        self.list.keys().map(String::as_str)
    }

    /// Checks every dump as a run's start would ([`Dump::check`]).
    pub fn check(&self, sim: &Simulation, vars: &Variables) -> DeckResult<()> {
        self.list.values().try_for_each(|d| d.check(sim, vars))
    }

    /// Run set-up of every dump ([`Dump::setup`]).
    pub fn setup(&mut self, sim: &Simulation, vars: &Variables) -> DeckResult<()> {
        self.list.values_mut().try_for_each(|d| d.setup(sim, vars))
    }

    /// Whether any dump writes at `step`.
    pub fn due(&self, step: i64) -> bool {
        self.list.values().any(|d| d.due(step))
    }

    /// Writes the frames due at the current step.
    pub fn write_due(&mut self, sim: &Simulation, vars: &Variables) -> DeckResult<()> {
        for dump in self.list.values_mut() {
            if dump.due(sim.step) {
                dump.write_due(sim, vars)?;
            }
        }
        Ok(())
    }
}
