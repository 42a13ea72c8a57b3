//! Commands that add and remove fixes and computes: fix, unfix, compute, uncompute.

use crate::computes::{self, ComputeHeader};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::deck::suggest::did_you_mean;
use crate::deck::words::Word;
use crate::fixes::{self, FixHeader};
use crate::session::Session;

/// Checks that an ID holds only letters, digits and underscores.
pub(super) fn check_id(word: &Word, what: &str) -> DeckResult<()> {
    let ok = !word.text.is_empty()
        && word
            .text
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_');
    if ok {
        Ok(())
    } else {
        Err(word.error(format!(
            "{what} ID '{}' may contain only letters, digits and underscores",
            word.text
        )))
    }
}

/// `fix ID GROUP STYLE ARGS...`. Redefining an existing ID with the same style replaces the
/// fix in place (as LIGGGHTS does); with another style it is an error.
pub fn fix(s: &mut Session, a: Args) -> DeckResult<()> {
    let id = a.word(0, "fix ID")?;
    check_id(id, "fix")?;
    let group = a.word(1, "group ID")?;
    let style = a.word(2, "fix style")?;
    let registry = fixes::registry();
    let entry = registry.lookup(style)?;
    let group_bit = s.group_bit(group)?;
    let header = FixHeader {
        id: id.text.clone(),
        group: group.text.clone(),
        group_bit,
    };
    let existing = existing_fix(s, id, entry.name)?;
    let made =
        (entry.make)(&mut s.sim, &header, a.rest(3)).map_err(|d| d.or_expected(entry.usage))?;
    s.sim.define_fix(existing, made);
    Ok(())
}

/// The index of the fix with ID `id`, if there is one: it may be replaced by a fix of the
/// same `style` only.
pub(super) fn existing_fix(s: &Session, id: &Word, style: &str) -> DeckResult<Option<usize>> {
    let existing = s.sim.fixes.iter().position(|f| f.id() == id.text);
    if let Some(k) = existing {
        let old = s.sim.fixes[k].style();
        if old != style {
            return Err(id.error(format!(
                "fix ID '{}' is already used by a fix of style {old}; it cannot become {style}",
                id.text
            )));
        }
    }
    Ok(existing)
}

/// `unfix ID`
pub fn unfix(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 1)?;
    let id = &a.words[0];
    let k = s
        .sim
        .fixes
        .iter()
        .position(|f| f.id() == id.text)
        .ok_or_else(|| {
            id.error(format!(
                "fix ID '{}' does not exist{}",
                id.text,
                did_you_mean(&id.text, s.sim.fixes.iter().map(|f| f.id()))
            ))
        })?;
    s.sim.remove_fix(k);
    s.sim.global_properties.remove_fix(&id.text);
    Ok(())
}

/// `compute ID GROUP STYLE ARGS...`; IDs must be new.
pub fn compute(s: &mut Session, a: Args) -> DeckResult<()> {
    let id = a.word(0, "compute ID")?;
    check_id(id, "compute")?;
    let group = a.word(1, "group ID")?;
    let style = a.word(2, "compute style")?;
    let registry = computes::registry();
    let entry = registry.lookup(style)?;
    if s.sim.computes.contains_key(&id.text) {
        return Err(id.error(format!("compute ID '{}' is already defined", id.text)));
    }
    let header = ComputeHeader {
        id: id.text.clone(),
        group_bit: s.group_bit(group)?,
    };
    let made = (entry.make)(&s.sim, &header, a.rest(3)).map_err(|d| d.or_expected(entry.usage))?;
    s.sim.computes.insert(id.text.clone(), made);
    Ok(())
}

/// `uncompute ID`
pub fn uncompute(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 1)?;
    let id = &a.words[0];
    if s.sim.computes.shift_remove(&id.text).is_none() {
        return Err(id.error(format!(
            "compute ID '{}' does not exist{}",
            id.text,
            did_you_mean(&id.text, s.sim.computes.keys().map(String::as_str))
        )));
    }
    Ok(())
}
