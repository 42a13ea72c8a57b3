//! The texts a deck is read from (files, standard input, command-line strings) and the
//! locations inside them that every word and every diagnostic carries.

use std::path::{Path, PathBuf};

/// Index of a loaded text in a [`SourceMap`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FileId(pub u32);

/// A position in a loaded text: 1-based line and column (columns count characters).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Loc {
    /// Which text.
    pub file: FileId,
    /// 1-based line number.
    pub line: u32,
    /// 1-based column, in characters.
    pub col: u32,
}

/// One loaded text and its name as the user wrote it.
#[derive(Debug)]
pub struct SourceFile {
    /// The name shown in diagnostics (`in.deck`, `<stdin>`, `-var N`).
    pub name: String,
    /// The directory relative paths inside this text are resolved against.
    pub dir: PathBuf,
    /// The full text.
    pub text: String,
    /// Byte offsets of the start of each line.
    line_starts: Vec<usize>,
}

impl SourceFile {
    /// The text of 1-based line `line`, without its newline.
    pub fn line(&self, line: u32) -> &str {
        let i = (line as usize).saturating_sub(1);
        let Some(&start) = self.line_starts.get(i) else {
            return "";
        };
        let end = self
            .line_starts
            .get(i + 1)
            .copied()
            .unwrap_or(self.text.len());
        self.text[start..end].trim_end_matches(['\n', '\r'])
    }

    /// Number of lines in the text.
    pub fn line_count(&self) -> u32 {
        self.line_starts.len() as u32
    }
}

/// Every text the run has read, so that any location can be shown with its line.
#[derive(Debug, Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
}

impl SourceMap {
    /// Adds a text under a display name; `dir` resolves relative paths used inside it.
    pub fn add(&mut self, name: impl Into<String>, dir: &Path, text: String) -> FileId {
        let mut line_starts = vec![0];
        line_starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        if line_starts.len() > 1 && *line_starts.last().unwrap() == text.len() {
            line_starts.pop();
        }
        self.files.push(SourceFile {
            name: name.into(),
            dir: dir.to_path_buf(),
            text,
            line_starts,
        });
        FileId(self.files.len() as u32 - 1)
    }

    /// Every text read so far, in reading order.
    pub fn files(&self) -> &[SourceFile] {
        &self.files
    }

    /// The text behind an id.
    pub fn get(&self, id: FileId) -> &SourceFile {
        &self.files[id.0 as usize]
    }
}
