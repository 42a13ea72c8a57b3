//! `dump ID group local N file value...` (dump.html): one line per entry of computes with
//! local data (`compute pair/gran/local`: one entry per contact). Values: `c_ID[k]` (column
//! k, from 1, of the compute's local array), `c_ID` (a compute with one column), `index`
//! (the entry's number in the frame, from 1). All computes named must give the same number
//! of entries. LIGGGHTS's text layout (checked against its output):
//!
//! ```text
//! ITEM: TIMESTEP
//! <step>
//! ITEM: NUMBER OF ENTRIES
//! <n>
//! ITEM: BOX BOUNDS <xx> <yy> <zz>
//! <xlo> <xhi>                          %g %g
//! <ylo> <yhi>
//! <zlo> <zhi>
//! ITEM: ENTRIES <value> ... ␠          the words as written, each followed by a space
//! <v> ... ␠                            %g each (index %d), each followed by a space
//! ```
//!
//! The dump's group does not select entries; the compute's group does.

use super::columns::Values;
use super::{DumpHeader, DumpStyle, Frame, Rendered, Target};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::deck::numfmt::format_g;
use crate::deck::suggest::did_you_mean;
use crate::deck::words::Word;
use crate::engine::Simulation;
use std::fmt::Write;

/// The expected form.
pub const USAGE: &str = "dump ID group local N file c_ID[k]|c_ID|index...";

/// One written value.
enum Value {
    /// `c_ID[k]` (k from 1) or `c_ID` (k = 1 of a one-column compute).
    Compute { id: String, k: usize },
    /// `index`.
    Index,
}

/// A dump local.
pub struct Local {
    words: Vec<Word>,
    values: Vec<Value>,
}

/// Parses the value words; the computes must exist and have local data.
pub fn new(_h: &DumpHeader, a: Args, sim: &Simulation) -> DeckResult<Box<dyn DumpStyle>> {
    a.expect_count(1, usize::MAX)?;
    let mut values = Vec::new();
    for word in a.words {
        let text = word.as_str();
        if text == "index" {
            values.push(Value::Index);
            continue;
        }
        let Some(rest) = text.strip_prefix("c_") else {
            return Err(word
                .error(format!("expected c_ID[k], c_ID or index, found '{text}'"))
                .hint("dump local writes the local data of computes such as pair/gran/local"));
        };
        let (id, k) = match rest.split_once('[') {
            None => (rest, None),
            Some((id, tail)) => {
                let k = tail
                    .strip_suffix(']')
                    .and_then(|k| k.parse::<usize>().ok())
                    .filter(|&k| k >= 1)
                    .ok_or_else(|| {
                        word.error(format!(
                            "'{text}': the column must be an integer of at least 1 in brackets"
                        ))
                    })?;
                (id, Some(k))
            }
        };
        let compute = sim.computes.get(id).ok_or_else(|| {
            word.error(format!(
                "compute ID '{id}' does not exist{}",
                did_you_mean(id, sim.computes.keys().map(String::as_str))
            ))
        })?;
        let Some(columns) = compute.local_columns(sim) else {
            return Err(word.error(format!(
                "compute {id} ({}) has no local data for dump local",
                compute.style()
            )));
        };
        if k.is_none() && columns != 1 {
            return Err(word.error(format!(
                "compute {id} gives {columns} values per entry: write c_{id}[1] .. c_{id}[{columns}]"
            )));
        }
        values.push(Value::Compute {
            id: id.to_string(),
            k: k.unwrap_or(1),
        });
    }
    if values.iter().all(|v| matches!(v, Value::Index)) {
        return Err(a.words[0].error("dump local needs at least one c_ID value"));
    }
    Ok(Box::new(Local {
        words: a.words.to_vec(),
        values,
    }))
}

impl Local {
    /// The word of value `k`, for errors.
    fn fail(&self, k: usize, message: String) -> String {
        format!("dump local value '{}': {message}", self.words[k].text)
    }
}

impl DumpStyle for Local {
    fn style(&self) -> &'static str {
        "local"
    }

    fn columns(&self) -> &[super::columns::Column] {
        &[]
    }

    fn entries(&self, sim: &Simulation) -> Option<Result<Vec<Values>, String>> {
        Some((|| {
            // Each compute's array once per frame: (id, columns, values).
            let mut arrays: Vec<(&str, usize, Vec<f64>)> = Vec::new();
            for (k, v) in self.values.iter().enumerate() {
                if let Value::Compute { id, .. } = v {
                    if arrays.iter().any(|(a, _, _)| a == id) {
                        continue;
                    }
                    let compute = sim.computes.get(id).ok_or_else(|| {
                        self.fail(k, format!("compute ID '{id}' no longer exists"))
                    })?;
                    let (Some(n), Some(data)) = (compute.local_columns(sim), compute.local(sim))
                    else {
                        return Err(self.fail(k, format!("compute {id} has no local data now")));
                    };
                    arrays.push((id, n, data));
                }
            }
            let rows = arrays.first().map_or(0, |(_, n, d)| d.len() / n.max(&1));
            let mut out = Vec::new();
            for (k, v) in self.values.iter().enumerate() {
                out.push(match v {
                    Value::Index => Values::Int((1..=rows as i64).collect()),
                    Value::Compute { id, k: col } => {
                        let (_, n, data) = arrays
                            .iter()
                            .find(|(a, _, _)| a == id)
                            .expect("gathered above");
                        if *col > *n {
                            return Err(self.fail(k, format!("compute {id} has {n} columns")));
                        }
                        if data.len() / n != rows {
                            return Err(self
                                .fail(k, "the computes give different numbers of entries".into()));
                        }
                        Values::Real(data.iter().skip(col - 1).step_by(*n).copied().collect())
                    }
                });
            }
            Ok(out)
        })())
    }

    fn render(&mut self, frame: &Frame, _target: &Target) -> Result<Rendered, String> {
        let n = frame.values.first().map_or(0, Values::len);
        let mut out = super::text_header(frame, "ENTRIES", n);
        out.push_str("ITEM: ENTRIES ");
        for w in &self.words {
            out.push_str(&w.text);
            out.push(' ');
        }
        out.push('\n');
        for k in 0..n {
            for values in &frame.values {
                match values {
                    Values::Int(v) => {
                        let _ = write!(out, "{}", v[k]);
                    }
                    Values::Real(v) => out.push_str(&format_g(v[k], 6)),
                }
                out.push(' ');
            }
            out.push('\n');
        }
        Ok(Rendered::Bytes(out.into_bytes()))
    }
}
