//! Test helpers: deck lines as located words, and a region store.

use super::{parse_region_command, Region, RegionCommand, RegionContext};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::deck::source::{FileId, Loc};
use crate::deck::words::Word;
use crate::engine::domain::{Boundary, Domain};
use crate::engine::particles::Vec3;
use indexmap::IndexMap;

/// One deck line split at whitespace, each word knowing its column on line 1.
pub(crate) struct Line {
    pub command: Word,
    pub words: Vec<Word>,
}

impl Line {
    /// Splits `text`; its first word is the command.
    pub fn new(text: &str) -> Line {
        let mut words = Vec::new();
        let mut start = None;
        let chars: Vec<char> = text.chars().collect();
        for i in 0..=chars.len() {
            let blank = i == chars.len() || chars[i].is_whitespace();
            match (start, blank) {
                (None, false) => start = Some(i),
                (Some(s), true) => {
                    words.push(Word {
                        text: chars[s..i].iter().collect(),
                        loc: Loc {
                            file: FileId(0),
                            line: 1,
                            col: s as u32 + 1,
                        },
                        width: i - s,
                        quoted: false,
                    });
                    start = None;
                }
                _ => {}
            }
        }
        let command = words.remove(0);
        Line { command, words }
    }

    /// The arguments after the command.
    pub fn args(&self) -> Args<'_> {
        Args {
            command: &self.command,
            words: &self.words,
        }
    }
}

/// Regions by ID, with the lattice spacing and box that `region` lines see.
pub(crate) struct Store {
    pub regions: IndexMap<String, Box<dyn Region>>,
    pub lattice: Option<Vec3>,
    pub domain: Option<Domain>,
}

impl Store {
    /// No regions, no lattice, no box.
    pub fn new() -> Store {
        Store {
            regions: IndexMap::new(),
            lattice: None,
            domain: None,
        }
    }

    /// Sets a fixed-boundary box.
    pub fn with_box(mut self, lo: [f64; 3], hi: [f64; 3]) -> Store {
        self.domain = Some(Domain::new(
            Vec3::from(lo),
            Vec3::from(hi),
            [[Boundary::Fixed; 2]; 3],
        ));
        self
    }

    /// Runs one `region ...` line against the store.
    pub fn run(&mut self, line: &str) -> DeckResult<()> {
        let line = Line::new(line);
        let command = {
            let ctx = RegionContext::new(self.lattice, self.domain.as_ref(), &self.regions);
            parse_region_command(line.args(), &ctx)?
        };
        match command {
            RegionCommand::Define(id, region) => {
                self.regions.insert(id, region);
            }
            RegionCommand::Delete(id) => {
                self.regions.shift_remove(&id);
            }
        }
        Ok(())
    }

    /// Runs a line that must succeed and returns the region it defined.
    pub fn define(&mut self, line: &str) -> &dyn Region {
        self.run(line)
            .unwrap_or_else(|e| panic!("{line}: {}", e.message));
        self.regions.last().unwrap().1.as_ref()
    }

    /// The error a line gives.
    pub fn error(&mut self, line: &str) -> crate::deck::diagnostic::Diagnostic {
        match self.run(line) {
            Ok(()) => panic!("{line}: expected an error"),
            Err(e) => e,
        }
    }
}

/// A point.
pub(crate) fn p(x: f64, y: f64, z: f64) -> Vec3 {
    Vec3::new(x, y, z)
}
