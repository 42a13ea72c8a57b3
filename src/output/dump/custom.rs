//! `dump ID group custom N file attribute...` (dump.html): LIGGGHTS's text format, byte for
//! byte (tests/regression/README.md quirk 5). Per frame:
//!
//! ```text
//! ITEM: TIMESTEP
//! <step>
//! ITEM: NUMBER OF ATOMS
//! <n>
//! ITEM: BOX BOUNDS <xx> <yy> <zz>      boundary letters, e.g. pp pp ff
//! <xlo> <xhi>                          %g %g, the current box
//! <ylo> <yhi>
//! <zlo> <zhi>
//! ITEM: ATOMS <attribute> ... ␠        the attributes as written, each followed by a space
//! <value> ... ␠                        one line per particle
//! ```
//!
//! Values: integers (`id type ix iy iz`) `%d`, all others `%g`, each followed by one space.
//! `dump_modify format "..."` replaces these with the user's C format string, split at
//! spaces into one conversion per column (extra ones are ignored), each still followed by a
//! space.

use super::columns::{self, Column, Values};
use super::{DumpHeader, DumpStyle, Frame, Rendered, Target};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::deck::numfmt::{format_g, Arg, Printf};
use crate::engine::Simulation;
use std::fmt::Write;

/// The expected form.
pub const USAGE: &str = "dump ID group custom N file attribute...";

/// A dump custom.
pub struct Custom {
    columns: Vec<Column>,
    /// `dump_modify format`: one conversion per column.
    format: Option<Vec<Printf>>,
}

/// Parses the attribute list.
pub fn new(_h: &DumpHeader, a: Args, sim: &Simulation) -> DeckResult<Box<dyn DumpStyle>> {
    a.expect_count(1, usize::MAX)?;
    Ok(Box::new(Custom {
        columns: columns::parse(a.words, sim)?,
        format: None,
    }))
}

impl DumpStyle for Custom {
    fn style(&self) -> &'static str {
        "custom"
    }

    fn columns(&self) -> &[Column] {
        &self.columns
    }

    fn modify(&mut self, a: &Args, i: usize) -> Option<DeckResult<usize>> {
        (a.words[i].as_str() == "format").then(|| {
            let word = a.word(i + 1, "format string")?;
            let mut formats = Vec::new();
            for token in word.as_str().split(' ').filter(|t| !t.is_empty()) {
                let printf = Printf::parse(token)
                    .map_err(|e| word.error(format!("format '{token}': {}", e.message)))?;
                let sample = if self.columns.get(formats.len()).is_some_and(Column::integer) {
                    Arg::Int(0)
                } else {
                    Arg::Float(0.0)
                };
                if printf.conversions() != 1 || printf.render(&[sample]).is_err() {
                    let error = word.error(format!(
                        "format '{token}' must hold exactly one numeric conversion (%d, %g, %e, %f)"
                    ));
                    return Err(if ["line", "int", "float"].contains(&token) {
                        error.hint(format!(
                            "`format {token} ...` is a form of later LAMMPS versions; LIGGGHTS 3.8 \
                             takes one C-style string for the whole line, one conversion per \
                             column, e.g. dump_modify ID format \"%d %g %g %g\""
                        ))
                    } else {
                        error
                    });
                }
                formats.push(printf);
            }
            if formats.len() < self.columns.len() {
                return Err(word.error(format!(
                    "the format string has {} conversions for {} columns",
                    formats.len(),
                    self.columns.len()
                )));
            }
            self.format = Some(formats);
            Ok(2)
        })
    }

    fn render(&mut self, frame: &Frame, _target: &Target) -> Result<Rendered, String> {
        let n = frame.rows();
        let mut out = super::text_header(frame, "ATOMS", n);
        out.push_str("ITEM: ATOMS ");
        for c in frame.columns {
            out.push_str(c.name());
            out.push(' ');
        }
        out.push('\n');
        for k in 0..n {
            for (j, values) in frame.values.iter().enumerate() {
                match (&self.format, values) {
                    (Some(formats), v) => {
                        let arg = match v {
                            Values::Int(v) => Arg::Int(v[k]),
                            Values::Real(v) => Arg::Float(v[k]),
                        };
                        let text = formats[j].render(&[arg]).map_err(|e| e.message)?;
                        out.push_str(&text);
                    }
                    (None, Values::Int(v)) => {
                        let _ = write!(out, "{}", v[k]);
                    }
                    (None, Values::Real(v)) => out.push_str(&format_g(v[k], 6)),
                }
                out.push(' ');
            }
            out.push('\n');
        }
        Ok(Rendered::Bytes(out.into_bytes()))
    }
}
