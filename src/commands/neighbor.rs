//! `neighbor SKIN bin` and `neigh_modify ...` (neighbor.html, neigh_modify.html).

use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::session::Session;

/// `neighbor SKIN bin|nsq`: the skin distance; wetdem always searches with cell lists.
pub fn neighbor(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(2, 2)?;
    let skin = a.f64(0, "skin distance")?;
    if skin < 0.0 {
        return Err(a.words[0].error(format!("the skin must not be negative, found {skin}")));
    }
    a.choice(1, "neighbor style", &["bin", "nsq", "multi"])?;
    s.sim.neighbor.skin = skin;
    Ok(())
}

/// `neigh_modify delay N every M check yes|no once yes|no exclude type M N | group A B | none`.
pub fn neigh_modify(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, usize::MAX)?;
    let mut i = 0;
    while i < a.len() {
        let keyword = a.choice(
            i,
            "neigh_modify keyword",
            &[
                "delay",
                "every",
                "check",
                "once",
                "exclude",
                "include",
                "page",
                "one",
                "binsize",
                "contact_distance_factor",
            ],
        )?;
        let n = &mut s.sim.neighbor;
        match keyword {
            "delay" => n.delay = a.count(i + 1, "delay")?,
            "every" => {
                n.every = a.count(i + 1, "every")?;
                if n.every == 0 {
                    return Err(a.words[i + 1].error("every must be at least 1"));
                }
            }
            "check" => n.check = a.yes_no(i + 1, "check")?,
            "once" => n.once = a.yes_no(i + 1, "once")?,
            "page" | "one" => {
                // Sizes of LIGGGHTS's neighbour pages: wetdem's lists grow as needed.
                a.count(i + 1, keyword)?;
            }
            "exclude" => {
                match a.choice(i + 1, "exclude style", &["type", "group", "none"])? {
                    "type" => {
                        let t1 = a.count(i + 2, "type M")? as u32;
                        let t2 = a.count(i + 3, "type N")? as u32;
                        s.sim.neighbor.exclude_types.push((t1, t2));
                        i += 4;
                    }
                    "group" => {
                        let g1 = s.group_bit(a.word(i + 2, "group 1")?)?;
                        let g2 = s.group_bit(a.word(i + 3, "group 2")?)?;
                        s.sim.neighbor.exclude_groups.push((g1, g2));
                        i += 4;
                    }
                    _ => {
                        n.exclude_types.clear();
                        n.exclude_groups.clear();
                        i += 2;
                    }
                }
                continue;
            }
            other => {
                return Err(a.words[i].error(format!("not supported yet: neigh_modify {other}")))
            }
        }
        i += 2;
    }
    Ok(())
}
