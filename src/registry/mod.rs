//! One name -> constructor table per kind of thing a deck names: top-level commands, fix,
//! compute, region and dump styles, and the sub-models of `pair_style gran`.
//!
//! A new style is one file plus one line in its kind's table. Names that LIGGGHTS has but
//! wetdem does not implement yet are listed per kind, so that such a deck gets
//! `not supported yet: fix mesh/surface` instead of `unknown`.

pub mod liggghts_names;

use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::deck::suggest::did_you_mean;
use crate::deck::words::Word;
use indexmap::IndexMap;

/// One registered name.
pub struct Entry<T> {
    /// The name as written in a deck.
    pub name: &'static str,
    /// The expected form, shown in errors and `-help`.
    pub usage: &'static str,
    /// What the deck gets: the constructor or the command's function.
    pub make: T,
}

/// A name -> entry table for one kind of thing.
pub struct Registry<T> {
    /// What the entries are, for messages: "command", "fix style", ...
    pub kind: &'static str,
    /// The command a style kind belongs to, for `not supported yet: fix mesh/surface`;
    /// empty for top-level commands.
    pub prefix: &'static str,
    entries: IndexMap<&'static str, Entry<T>>,
    /// LIGGGHTS names of this kind that wetdem does not implement yet.
    unsupported: &'static [&'static str],
}

impl<T> Registry<T> {
    /// An empty table.
    pub fn new(
        kind: &'static str,
        prefix: &'static str,
        unsupported: &'static [&'static str],
    ) -> Self {
        Registry {
            kind,
            prefix,
            entries: IndexMap::new(),
            unsupported,
        }
    }

    /// Registers `name`; a later registration of the same name is a programming error.
    pub fn add(&mut self, name: &'static str, usage: &'static str, make: T) -> &mut Self {
        let previous = self.entries.insert(name, Entry { name, usage, make });
        assert!(
            previous.is_none(),
            "{} '{name}' registered twice",
            self.kind
        );
        self
    }

    /// The entry for a name, if registered.
    pub fn get(&self, name: &str) -> Option<&Entry<T>> {
        self.entries.get(name)
    }

    /// The entry a deck word names, or the located error a user should see: `not supported
    /// yet` for a LIGGGHTS name wetdem lacks, `unknown` with the closest names otherwise.
    pub fn lookup(&self, word: &Word) -> DeckResult<&Entry<T>> {
        let name = word.as_str();
        if let Some(entry) = self.entries.get(name) {
            return Ok(entry);
        }
        Err(self.missing(name).at(word.loc, word.width))
    }

    /// The error for a name that is not registered.
    pub fn missing(&self, name: &str) -> Diagnostic {
        if self.unsupported.contains(&name) {
            let what = if self.prefix.is_empty() {
                name.to_string()
            } else {
                format!("{} {name}", self.prefix)
            };
            return Diagnostic::error(format!("not supported yet: {what}"))
                .hint("this LIGGGHTS feature is not implemented in wetdem yet; see docs/tutorial-decks.md");
        }
        let known = self
            .entries
            .keys()
            .copied()
            .chain(self.unsupported.iter().copied());
        Diagnostic::error(format!(
            "unknown {} '{name}'{}",
            self.kind,
            did_you_mean(name, known)
        ))
    }

    /// Registered names in registration order.
    pub fn names(&self) -> impl Iterator<Item = &'static str> + '_ {
        self.entries.keys().copied()
    }

    /// The LIGGGHTS names of this kind that are not implemented yet.
    pub fn unsupported(&self) -> &'static [&'static str] {
        self.unsupported
    }

    /// Registered entries in registration order.
    pub fn entries(&self) -> impl Iterator<Item = &Entry<T>> {
        self.entries.values()
    }
}
