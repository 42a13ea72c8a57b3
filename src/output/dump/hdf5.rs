//! `dump ID group hdf5 N file.h5 quantity...`: per-particle output in one HDF5 file, with an
//! XDMF sidecar ([`super::xdmf`]) so that ParaView opens it as a time series.
//!
//! The quantities are those of dump custom (id, type, x y z, v, omega, f, radius, mass,
//! `f_NAME[k]`, `c_ID`, `v_NAME`, ...), grouped into arrays as custom/vtk groups them
//! ([`super::arrays`]). Layout (format version 1):
//!
//! ```text
//! /                           attributes: format = "wetdem dump hdf5", format_version = 1,
//!                             units = "si" | "cgs", creator = "wetdem <version>"
//! /steps/<step, 12 digits>/   one group per written frame; attributes: step, time,
//!                             box_lo[3], box_hi[3], boundary ("pp pp ff"), particles
//!     position                N x 3 float64, always (the points)
//!     id, type, v, f, ...     N (scalar) or N x 3 (vector) datasets, int64 or float64,
//!                             each with a `units` attribute ([`super::units`])
//! ```
//!
//! A group per frame (rather than extensible datasets) keeps frames with different particle
//! counts (insertion, deletion) independent and readable on their own.
//!
//! Robustness: the file is flushed after every frame and the sidecar rewritten (atomically:
//! temporary file, then rename) only after the flush. A run that stops with an error, or on
//! SIGINT or SIGTERM ([`crate::stop`]), closes the file: every frame is complete and listed.
//! SIGKILL (or a power cut) gives no chance to close. One file per frame (`*`) is then safe:
//! each file is closed before the sidecar lists it and never opened again. A single file is
//! not: HDF5 (without SWMR, which this does not use) rewrites its group index in place at
//! every flush, and a kill landing inside that rewrite can leave the whole file unreadable;
//! measured, about 1 in 100 random kills of a run writing a frame every 20 steps.
//!
//! Files: a `*` in the name gives one HDF5 file per frame; the sidecar is named as the dump
//! file with the `*` dropped and the extension `.xdmf` (`post/d*.h5` -> `post/d.xdmf`,
//! `bed.h5` -> `bed.xdmf`). `dump_modify append yes` adds frames to an existing file (a frame
//! of a step already in the file replaces it, as after a restart) and keeps its frames in the
//! sidecar.

use super::arrays::{plan, Array};
use super::columns::{self, Column, Values};
use super::xdmf::{self, Dataset, FrameEntry};
use super::{units, DumpHeader, DumpStyle, Frame, Rendered, Target};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::{Simulation, Units};
use hdf5::types::VarLenUnicode;
use std::path::Path;

/// The expected form.
pub const USAGE: &str = "dump ID group hdf5 N file.h5 quantity...";

/// The layout version written in every file.
pub const FORMAT_VERSION: i64 = 1;

/// A dump hdf5.
pub struct Hdf5 {
    columns: Vec<Column>,
    arrays: Vec<Array>,
    units: Units,
    /// The sidecar's path.
    sidecar: String,
    /// The file being written.
    open: Option<(String, hdf5::File)>,
    /// Every frame the sidecar lists.
    frames: Vec<FrameEntry>,
}

/// Parses the quantity list.
pub fn new(h: &DumpHeader, a: Args, sim: &Simulation) -> DeckResult<Box<dyn DumpStyle>> {
    a.expect_count(1, usize::MAX)?;
    let columns = columns::parse(a.words, sim)?;
    let arrays = plan(&columns);
    Ok(Box::new(Hdf5 {
        columns,
        arrays,
        units: sim.units,
        sidecar: sidecar_path(&h.file.text),
        open: None,
        frames: Vec::new(),
    }))
}

/// `dir/name*.h5` -> `dir/name.xdmf`.
fn sidecar_path(pattern: &str) -> String {
    let name = pattern.replacen('%', "0", 1).replace('*', "");
    let stem = [".h5", ".hdf5", ".hdf"]
        .iter()
        .find_map(|ext| name.strip_suffix(ext))
        .unwrap_or(&name);
    format!("{stem}.xdmf")
}

/// The name of a path relative to the sidecar's folder (both are in the same folder).
fn file_name(path: &str) -> String {
    Path::new(path)
        .file_name()
        .map_or_else(|| path.to_string(), |n| n.to_string_lossy().into_owned())
}

fn text(value: &str) -> Result<VarLenUnicode, String> {
    value
        .parse::<VarLenUnicode>()
        .map_err(|e| format!("cannot store '{value}': {e}"))
}

impl Hdf5 {
    /// The open file for `target`, creating (or, with append, opening) it if needed.
    fn file(&mut self, target: &Target) -> Result<&hdf5::File, String> {
        if self.open.as_ref().map(|(p, _)| p.as_str()) != Some(target.path) {
            self.open = None;
            if let Some(dir) = Path::new(target.path).parent() {
                if !dir.as_os_str().is_empty() {
                    std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
                }
            }
            let existing = target.append && Path::new(target.path).exists();
            let file = if existing {
                let file = hdf5::File::open_rw(target.path).map_err(|e| e.to_string())?;
                self.frames
                    .extend(read_frames(&file, &file_name(target.path))?);
                file
            } else {
                let file = hdf5::File::create(target.path).map_err(|e| e.to_string())?;
                write_root_attributes(&file, self.units).map_err(|e| e.to_string())?;
                file
            };
            self.open = Some((target.path.to_string(), file));
        }
        Ok(&self.open.as_ref().expect("opened above").1)
    }

    /// Writes frame `frame` into `file` as group `/steps/<step>`; returns its datasets.
    fn write_frame(&self, file: &hdf5::File, frame: &Frame) -> hdf5::Result<Vec<Dataset>> {
        let steps = match file.group("steps") {
            Ok(g) => g,
            Err(_) => file.create_group("steps")?,
        };
        let name = group_name(frame.step);
        if steps.link_exists(&name) {
            steps.unlink(&name)?;
        }
        let g = steps.create_group(&name)?;
        g.new_attr::<i64>()
            .create("step")?
            .write_scalar(&frame.step)?;
        g.new_attr::<f64>()
            .create("time")?
            .write_scalar(&frame.time)?;
        g.new_attr::<f64>()
            .shape([3])
            .create("box_lo")?
            .write_raw(frame.lo.as_slice())?;
        g.new_attr::<f64>()
            .shape([3])
            .create("box_hi")?
            .write_raw(frame.hi.as_slice())?;
        let boundary = frame.boundary.join(" ");
        g.new_attr::<VarLenUnicode>()
            .create("boundary")?
            .write_scalar(&text(&boundary).map_err(hdf5::Error::from)?)?;
        g.new_attr::<u64>()
            .create("particles")?
            .write_scalar(&(frame.rows() as u64))?;
        let n = frame.rows();
        let position: Vec<f64> = frame
            .positions
            .iter()
            .flat_map(|p| [p.x, p.y, p.z])
            .collect();
        let unit = units::unit(
            &columns::Source::Attribute(columns::Attribute::X(0)),
            self.units,
        );
        let ds = g.new_dataset::<f64>().shape([n, 3]).create("position")?;
        ds.write_raw(&position)?;
        set_units(&ds, unit)?;
        let mut datasets = Vec::with_capacity(self.arrays.len());
        for array in &self.arrays {
            let name = dataset_name(array);
            let comps = array.components.len();
            let shape: Vec<usize> = if comps == 1 { vec![n] } else { vec![n, comps] };
            let ds = if array.integer {
                let values: Vec<i64> = (0..n)
                    .flat_map(|k| array.components.iter().map(move |&c| (k, c)))
                    .map(|(k, c)| match &frame.values[c] {
                        Values::Int(v) => v[k],
                        Values::Real(v) => v[k] as i64,
                    })
                    .collect();
                let ds = g.new_dataset::<i64>().shape(shape).create(name.as_str())?;
                ds.write_raw(&values)?;
                ds
            } else {
                let values: Vec<f64> = (0..n)
                    .flat_map(|k| {
                        array
                            .components
                            .iter()
                            .map(move |&c| frame.values[c].real(k))
                    })
                    .collect();
                let ds = g.new_dataset::<f64>().shape(shape).create(name.as_str())?;
                ds.write_raw(&values)?;
                ds
            };
            set_units(
                &ds,
                units::unit(&self.columns[array.components[0]].source, self.units),
            )?;
            datasets.push(Dataset {
                name,
                components: comps,
                integer: array.integer,
            });
        }
        file.flush()?;
        Ok(datasets)
    }

    /// Rewrites the sidecar (temporary file, then rename).
    fn write_sidecar(&self) -> Result<(), String> {
        let title = file_name(&self.sidecar);
        let body = xdmf::render(&title, &self.frames);
        let tmp = format!("{}.tmp", self.sidecar);
        std::fs::write(&tmp, body)
            .and_then(|()| std::fs::rename(&tmp, &self.sidecar))
            .map_err(|e| format!("cannot write '{}': {e}", self.sidecar))
    }
}

/// `/steps/` group name of a step: 12 digits, so that names sort as steps do.
fn group_name(step: i64) -> String {
    format!("{step:012}")
}

/// A dataset's name: the array's, but LIGGGHTS's VTK name `unknown` for the unwrapped
/// position `xu yu zu` becomes `xu`.
fn dataset_name(array: &Array) -> String {
    if array.name == "unknown" {
        "xu".to_string()
    } else {
        array.name.clone()
    }
}

fn set_units(ds: &hdf5::Dataset, unit: &str) -> hdf5::Result<()> {
    ds.new_attr::<VarLenUnicode>()
        .create("units")?
        .write_scalar(&text(unit).map_err(hdf5::Error::from)?)
}

fn write_root_attributes(file: &hdf5::File, units: Units) -> hdf5::Result<()> {
    let put = |name: &str, value: &str| -> hdf5::Result<()> {
        file.new_attr::<VarLenUnicode>()
            .create(name)?
            .write_scalar(&text(value).map_err(hdf5::Error::from)?)
    };
    put("format", "wetdem dump hdf5")?;
    put("units", if units == Units::Si { "si" } else { "cgs" })?;
    put("creator", concat!("wetdem ", env!("CARGO_PKG_VERSION")))?;
    file.new_attr::<i64>()
        .create("format_version")?
        .write_scalar(&FORMAT_VERSION)
}

/// The frames already in a file opened for appending, in step order.
fn read_frames(file: &hdf5::File, name: &str) -> Result<Vec<FrameEntry>, String> {
    let read = || -> hdf5::Result<Vec<FrameEntry>> {
        let Ok(steps) = file.group("steps") else {
            return Ok(Vec::new());
        };
        let mut names = steps.member_names()?;
        names.sort();
        let mut frames = Vec::with_capacity(names.len());
        for group in names {
            let g = steps.group(&group)?;
            let mut datasets = Vec::new();
            for d in g.member_names()? {
                if d == "position" {
                    continue;
                }
                let ds = g.dataset(&d)?;
                datasets.push(Dataset {
                    components: if ds.ndim() == 2 { ds.shape()[1] } else { 1 },
                    integer: ds.dtype()?.is::<i64>(),
                    name: d,
                });
            }
            frames.push(FrameEntry {
                file: name.to_string(),
                group: format!("/steps/{group}"),
                step: g.attr("step")?.read_scalar()?,
                time: g.attr("time")?.read_scalar()?,
                rows: g.attr("particles")?.read_scalar::<u64>()? as usize,
                datasets,
            });
        }
        Ok(frames)
    };
    read().map_err(|e| format!("cannot read the frames of '{name}' to append to them: {e}"))
}

impl DumpStyle for Hdf5 {
    fn style(&self) -> &'static str {
        "hdf5"
    }

    fn columns(&self) -> &[Column] {
        &self.columns
    }

    fn render(&mut self, frame: &Frame, target: &Target) -> Result<Rendered, String> {
        let file = self.file(target)?.clone();
        let datasets = self
            .write_frame(&file, frame)
            .map_err(|e| format!("cannot write '{}': {e}", target.path))?;
        if target.per_frame {
            // Closed before the sidecar lists it: nothing writes to a listed file again.
            drop(file);
            self.open = None;
        }
        let entry = FrameEntry {
            file: file_name(target.path),
            group: format!("/steps/{}", group_name(frame.step)),
            step: frame.step,
            time: frame.time,
            rows: frame.rows(),
            datasets,
        };
        self.frames
            .retain(|f| !(f.file == entry.file && f.step == entry.step));
        self.frames.push(entry);
        self.write_sidecar()?;
        Ok(Rendered::Written)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sidecar_names() {
        assert_eq!(sidecar_path("post/bed*.h5"), "post/bed.xdmf");
        assert_eq!(sidecar_path("bed.hdf5"), "bed.xdmf");
        assert_eq!(sidecar_path("bed"), "bed.xdmf");
        assert_eq!(group_name(100), "000000000100");
    }
}
