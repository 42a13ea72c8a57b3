//! Thermo settings: thermo, thermo_style, thermo_modify.

use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::deck::numfmt::Printf;
use crate::engine::run::LostPolicy;
use crate::output::thermo::{parse_columns, Thermo};
use crate::session::Session;

/// `thermo N`: print a thermo line every N steps (0: first and last step of each run).
pub fn thermo(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 1)?;
    if a.words[0].text.starts_with("v_") {
        return Err(a.words[0].error("not supported yet: thermo with a variable interval"));
    }
    s.thermo.every = a.count(0, "thermo interval")?;
    Ok(())
}

/// `thermo_style one | custom KEYWORD...` (multi is LIGGGHTS's multi-line layout).
pub fn thermo_style(s: &mut Session, a: Args) -> DeckResult<()> {
    let style = a.choice(0, "thermo style", &["one", "custom", "multi"])?;
    let every = s.thermo.every;
    match style {
        "one" => {
            a.expect_count(1, 1)?;
            s.thermo = Thermo::default();
        }
        "custom" => {
            a.expect_count(2, usize::MAX)?;
            let words: Vec<String> = a.words[1..].iter().map(|w| w.text.clone()).collect();
            let mut columns = parse_columns(&words).map_err(|(k, m)| a.words[1 + k].error(m))?;
            for (c, word) in columns.iter_mut().zip(&a.words[1..]) {
                c.at = Some(word.clone());
            }
            s.thermo = Thermo {
                columns,
                one: false,
                ..Thermo::default()
            };
        }
        _ => return Err(a.words[0].error("not supported yet: thermo_style multi")),
    }
    s.thermo.every = every;
    Ok(())
}

/// `thermo_modify lost error|warn|ignore norm yes|no format int|float|N FORMAT flush yes|no`.
pub fn thermo_modify(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(2, usize::MAX)?;
    let mut i = 0;
    while i < a.len() {
        match a.choice(
            i,
            "thermo_modify keyword",
            &["lost", "norm", "format", "flush", "line"],
        )? {
            "lost" => {
                s.sim.lost_policy =
                    match a.choice(i + 1, "lost policy", &["error", "warn", "ignore"])? {
                        "error" => LostPolicy::Error,
                        "warn" => LostPolicy::Warn,
                        _ => LostPolicy::Ignore,
                    };
            }
            "norm" => s.thermo.norm = a.yes_no(i + 1, "norm")?,
            // Every thermo line is flushed as it is written anyway.
            "flush" => {
                a.yes_no(i + 1, "flush")?;
            }
            "line" => {
                if a.choice(i + 1, "line style", &["one", "multi"])? == "multi" {
                    return Err(a.words[i + 1].error("not supported yet: thermo_modify line multi"));
                }
            }
            _ => {
                let which = a.word(i + 1, "int, float or a column number")?;
                let fmt_word = a.word(i + 2, "format string")?;
                let format = Printf::parse(&fmt_word.text)
                    .map_err(|e| fmt_word.error(format!("invalid format: {}", e.message)))?;
                let n = s.thermo.columns.len();
                let targets: Vec<usize> = match which.as_str() {
                    "int" => (0..n).filter(|&k| s.thermo.columns[k].integer).collect(),
                    "float" => (0..n).filter(|&k| !s.thermo.columns[k].integer).collect(),
                    _ => {
                        let k = a.count(i + 1, "column number")? as usize;
                        if k == 0 || k > n {
                            return Err(
                                which.error(format!("column {k} does not exist: there are {n}"))
                            );
                        }
                        vec![k - 1]
                    }
                };
                for k in targets {
                    s.thermo.columns[k].format = Some(format.clone());
                }
                i += 3;
                continue;
            }
        }
        i += 2;
    }
    Ok(())
}
