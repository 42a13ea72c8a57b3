//! `group ID STYLE ARGS` (group.html): region, type, id, subtract, union, intersect, delete,
//! clear. A group is a bit in the particles' masks; a group line adds particles to it.

use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::deck::words::Word;
use crate::regions::RegionContext;
use crate::session::Session;

/// Whether `value` passes a `type`/`id` selection: a list of values and ranges (`1 3*5 7*`),
/// or one comparison (`< 10`, `<= 10`, `> 2`, `>= 2`, `== 4`, `!= 4`, `<> 2 6`).
fn selection(args: &[Word], what: &str) -> DeckResult<Box<dyn Fn(i64) -> bool>> {
    let number = |w: &Word| -> DeckResult<i64> {
        w.text
            .parse()
            .map_err(|_| w.error(format!("expected an integer {what}, found '{}'", w.text)))
    };
    let Some(first) = args.first() else {
        return Err(Diagnostic::error(format!("missing {what} list")));
    };
    let op = first.as_str();
    if matches!(op, "<" | "<=" | ">" | ">=" | "==" | "!=" | "<>") {
        let a = number(
            args.get(1)
                .ok_or_else(|| first.error("missing value after the comparison"))?,
        )?;
        if op == "<>" {
            let b = number(
                args.get(2)
                    .ok_or_else(|| first.error("'<>' needs two values"))?,
            )?;
            return Ok(Box::new(move |v| (a..=b).contains(&v)));
        }
        if let Some(extra) = args.get(2) {
            return Err(extra.error("unexpected argument after the comparison"));
        }
        return Ok(match op {
            "<" => Box::new(move |v| v < a),
            "<=" => Box::new(move |v| v <= a),
            ">" => Box::new(move |v| v > a),
            ">=" => Box::new(move |v| v >= a),
            "==" => Box::new(move |v| v == a),
            _ => Box::new(move |v| v != a),
        });
    }
    let mut ranges = Vec::new();
    for w in args {
        let range = match w.text.split_once('*') {
            Some((lo, hi)) => {
                let parse = |t: &str, default: i64| {
                    if t.is_empty() {
                        Ok(default)
                    } else {
                        t.parse().map_err(|_| {
                            w.error(format!(
                                "expected a {what} or range like 1*5, found '{}'",
                                w.text
                            ))
                        })
                    }
                };
                (parse(lo, i64::MIN)?, parse(hi, i64::MAX)?)
            }
            None => {
                let n = number(w)?;
                (n, n)
            }
        };
        ranges.push(range);
    }
    Ok(Box::new(move |v| {
        ranges.iter().any(|&(lo, hi)| (lo..=hi).contains(&v))
    }))
}

/// `group ID region R | type ... | id ... | subtract G1 G2... | union G... | intersect G... |
/// delete | clear`; prints `N atoms in group ID` as LIGGGHTS does.
pub fn group(s: &mut Session, a: Args) -> DeckResult<()> {
    let id = a.word(0, "group ID")?;
    let style = a.choice(
        1,
        "group style",
        &[
            "region",
            "type",
            "id",
            "subtract",
            "union",
            "intersect",
            "delete",
            "clear",
            "molecule",
            "variable",
            "dynamic",
            "static",
        ],
    )?;
    if style == "delete" {
        a.expect_count(2, 2)?;
        if id.text == "all" {
            return Err(id.error("group 'all' cannot be deleted"));
        }
        let bit = s.group_bit(id)?;
        s.sim.groups.delete(&id.text);
        for m in &mut s.sim.particles.mask {
            *m &= !bit;
        }
        return Ok(());
    }
    if matches!(style, "molecule" | "variable" | "dynamic" | "static") {
        return Err(a.words[1].error(format!("not supported yet: group {style}")));
    }
    if id.text == "all" && style != "clear" {
        return Err(id.error("group 'all' always holds every particle"));
    }
    let bit = s
        .sim
        .groups
        .find_or_create(&id.text)
        .map_err(|m| id.error(m))?;
    let n = s.sim.particles.len();
    let members: Vec<bool> = match style {
        "clear" => {
            a.expect_count(2, 2)?;
            if id.text == "all" {
                return Err(id.error("group 'all' cannot be cleared"));
            }
            for m in &mut s.sim.particles.mask {
                *m &= !bit;
            }
            return Ok(());
        }
        "region" => {
            a.expect_count(3, 3)?;
            let ctx = RegionContext::new(None, None, &s.sim.regions);
            let region = ctx.region(&a.words[2])?;
            let p = &s.sim.particles;
            (0..n).map(|i| region.contains(&p.x[i])).collect()
        }
        "type" | "id" => {
            let keep = selection(&a.words[2..], if style == "type" { "type" } else { "ID" })
                .map_err(|d| {
                    if d.loc.is_none() {
                        d.at(a.end_loc().0, 1)
                    } else {
                        d
                    }
                })?;
            let p = &s.sim.particles;
            (0..n)
                .map(|i| {
                    keep(if style == "type" {
                        p.kind[i] as i64
                    } else {
                        p.id[i]
                    })
                })
                .collect()
        }
        _ => {
            let others: Vec<u32> = a.words[2..]
                .iter()
                .map(|w| s.group_bit(w))
                .collect::<DeckResult<_>>()?;
            if others.is_empty() || (style == "subtract" && others.len() < 2) {
                let (loc, w) = a.end_loc();
                return Err(Diagnostic::error(format!(
                    "group {style} needs {} group(s)",
                    if style == "subtract" {
                        "at least two"
                    } else {
                        "at least one"
                    }
                ))
                .at(loc, w));
            }
            let masks = &s.sim.particles.mask;
            (0..n)
                .map(|i| {
                    let m = masks[i];
                    match style {
                        "subtract" => m & others[0] != 0 && others[1..].iter().all(|&g| m & g == 0),
                        "union" => others.iter().any(|&g| m & g != 0),
                        _ => others.iter().all(|&g| m & g != 0),
                    }
                })
                .collect()
        }
    };
    for (m, inside) in s.sim.particles.mask.iter_mut().zip(members) {
        if inside {
            *m |= bit;
        }
    }
    let count = s
        .sim
        .particles
        .mask
        .iter()
        .filter(|&&m| m & bit != 0)
        .count();
    s.console
        .line(&format!("{count} atoms in group {}", id.text));
    Ok(())
}
