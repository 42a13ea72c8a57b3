//! `dump`, `dump_modify` and `undump` (dump.html, dump_modify.html, undump.html); the dumps
//! themselves are in `output::dump`.

use super::modify::check_id;
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::deck::suggest::did_you_mean;
use crate::output::dump::{self, Dump, DumpHeader};
use crate::session::Session;

/// `dump ID group STYLE N FILE ARGS...`. IDs must be new. A style that writes one file per
/// frame (custom/vtk) gets a `*` before the file's extension if its name has none (with a
/// warning: LIGGGHTS would overwrite one file at every frame).
pub fn dump(s: &mut Session, a: Args) -> DeckResult<()> {
    let id = a.word(0, "dump ID")?;
    check_id(id, "dump")?;
    if s.dumps.contains(&id.text) {
        return Err(id.error(format!(
            "dump ID '{}' is already in use; remove it first with 'undump {}'",
            id.text, id.text
        )));
    }
    let group = a.word(1, "group ID")?;
    let style = a.word(2, "dump style")?;
    let registry = dump::registry();
    let entry = registry.lookup(style)?;
    let group_bit = s.group_bit(group)?;
    let every = a.count(3, "dump interval N")?;
    if every == 0 {
        return Err(a.words[3].error("the dump interval N must be positive, found 0"));
    }
    let mut file = a.word(4, "file name")?.clone();
    let header = DumpHeader { file: &file };
    let made = (entry.make)(&header, a.rest(5), &s.sim).map_err(|d| d.or_expected(entry.usage))?;
    if made.file_per_frame() && !file.text.contains('*') {
        let name = &file.text;
        let stem_end = name
            .rfind('.')
            .filter(|&k| k > name.rfind('/').map_or(0, |s| s + 1))
            .unwrap_or(name.len());
        let starred = format!("{}*{}", &name[..stem_end], &name[stem_end..]);
        s.warn(file.warning(format!(
            "dump {} writes one file per frame and '{name}' has no '*' for the step: writing \
             '{starred}' (LIGGGHTS would overwrite '{name}' at every frame)",
            entry.name
        )));
        file.text = starred;
    }
    s.dumps
        .insert(Dump::new(&id.text, group_bit, every, file, made));
    Ok(())
}

/// `dump_modify ID KEYWORD VALUE...`.
pub fn dump_modify(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(2, usize::MAX)?;
    let id = &a.words[0];
    let ids: Vec<String> = s.dumps.ids().map(String::from).collect();
    let dump = s.dumps.get_mut(&id.text).ok_or_else(|| {
        id.error(format!(
            "dump ID '{}' does not exist{}",
            id.text,
            did_you_mean(&id.text, ids.iter().map(String::as_str))
        ))
    })?;
    let mut i = 1;
    while i < a.len() {
        i += dump.modify(&a, i)?;
    }
    Ok(())
}

/// `undump ID`: the dump stops and its file is closed.
pub fn undump(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 1)?;
    let id = &a.words[0];
    if !s.dumps.remove(&id.text) {
        return Err(id.error(format!(
            "dump ID '{}' does not exist{}",
            id.text,
            did_you_mean(&id.text, s.dumps.ids())
        )));
    }
    Ok(())
}
