//! Thermo output (thermo.html, thermo_style.html, thermo_modify.html): a table with one line
//! every N steps, in LIGGGHTS's layout: integer columns `%8d`, others `%14.8g`, each followed
//! by one space; headers `%8s` / `%14s`; `c_`, `f_` and `v_` columns headed by the ID cut to
//! 8 characters.

use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::deck::evaluate::Evaluator;
use crate::deck::numfmt::{Arg, Printf};
use crate::deck::references::check_variable;
use crate::deck::variables::Variables;
use crate::deck::words::Word;
use crate::engine::Simulation;

/// What a column shows.
#[derive(Clone, Debug, PartialEq)]
pub enum Source {
    /// A thermo keyword (`step`, `ke`, `vol`, ...).
    Keyword(String),
    /// `c_ID` or `c_ID[i]`.
    Compute(String, Option<usize>),
    /// `f_ID` or `f_ID[i]`.
    Fix(String, Option<usize>),
    /// `v_NAME` (equal-style).
    Variable(String),
    /// `ID.NAME`: a named value of fix ID (`evap.total_deleted_solid_2`).
    FixNamed(String, String),
}

/// One column.
#[derive(Clone, Debug)]
pub struct Column {
    /// The word as written in thermo_style.
    pub word: String,
    /// Where the value comes from.
    pub source: Source,
    /// The header text.
    pub header: String,
    /// Integer column (`%8d`) or real (`%14.8g`).
    pub integer: bool,
    /// A `thermo_modify format` override.
    pub format: Option<Printf>,
    /// Where `thermo_style custom` names it, for the errors of [`Thermo::check`].
    pub at: Option<Word>,
}

/// Keywords of thermo_style custom: (keyword, header, integer).
pub const KEYWORDS: &[(&str, &str, bool)] = &[
    ("step", "Step", true),
    ("elapsed", "Elapsed", true),
    ("elaplong", "Elaplong", true),
    ("dt", "Dt", false),
    ("time", "Time", false),
    ("cpu", "CPU", false),
    ("atoms", "Atoms", true),
    ("ke", "KinEng", false),
    ("erotate", "RotEng", false),
    ("vol", "Volume", false),
    ("lx", "Lx", false),
    ("ly", "Ly", false),
    ("lz", "Lz", false),
    ("xlo", "Xlo", false),
    ("xhi", "Xhi", false),
    ("ylo", "Ylo", false),
    ("yhi", "Yhi", false),
    ("zlo", "Zlo", false),
    ("zhi", "Zhi", false),
    ("xlat", "Xlat", false),
    ("ylat", "Ylat", false),
    ("zlat", "Zlat", false),
    ("fmax", "Fmax", false),
    ("fnorm", "Fnorm", false),
];

/// The thermo settings and the column list.
#[derive(Clone, Debug)]
pub struct Thermo {
    /// Output every this many steps (0: only the first and last step of a run).
    pub every: u64,
    /// The columns.
    pub columns: Vec<Column>,
    /// Normalise extensive quantities by the number of particles (`thermo_modify norm`).
    pub norm: bool,
    /// `thermo_style one`, whose columns depend on the box ([`Self::fit_box`]).
    pub one: bool,
}

/// The columns of `thermo_style one`, without the volume ([`Thermo::fit_box`]).
const ONE: [&str; 4] = ["step", "atoms", "ke", "cpu"];

impl Default for Thermo {
    /// LIGGGHTS's default: `thermo 0`, `thermo_style one`, norm no.
    fn default() -> Self {
        Thermo {
            every: 0,
            columns: parse_columns(&ONE.map(String::from)).expect("the default columns are valid"),
            norm: false,
            one: true,
        }
    }
}

/// Turns thermo_style words into columns, or says which word is unknown.
pub fn parse_columns(words: &[String]) -> Result<Vec<Column>, (usize, String)> {
    words
        .iter()
        .enumerate()
        .map(|(k, w)| column(w).map_err(|m| (k, m)))
        .collect()
}

fn column(word: &str) -> Result<Column, String> {
    let reference = |rest: &str| -> Result<(String, Option<usize>), String> {
        match rest.split_once('[') {
            Some((id, idx)) => {
                let idx = idx
                    .strip_suffix(']')
                    .and_then(|i| i.parse::<usize>().ok())
                    .filter(|&i| i >= 1)
                    .ok_or_else(|| {
                        format!("'{word}': the index must be a positive integer in brackets")
                    })?;
                Ok((id.to_string(), Some(idx)))
            }
            None => Ok((rest.to_string(), None)),
        }
    };
    let id_header = |rest: &str| rest.chars().take(8).collect::<String>();
    let (source, header, integer) = if let Some(rest) = word.strip_prefix("c_") {
        let (id, idx) = reference(rest)?;
        (Source::Compute(id, idx), id_header(rest), false)
    } else if let Some(rest) = word.strip_prefix("f_") {
        let (id, idx) = reference(rest)?;
        (Source::Fix(id, idx), id_header(rest), false)
    } else if let Some(rest) = word.strip_prefix("v_") {
        (Source::Variable(rest.to_string()), id_header(rest), false)
    } else if let Some((id, name)) = word
        .split_once('.')
        .filter(|(i, n)| !i.is_empty() && !n.is_empty())
    {
        let header = name.chars().take(14).collect();
        (
            Source::FixNamed(id.to_string(), name.to_string()),
            header,
            false,
        )
    } else {
        let (_, header, integer) =
            KEYWORDS
                .iter()
                .find(|(k, _, _)| *k == word)
                .ok_or_else(|| {
                    format!(
                        "unknown thermo keyword '{word}'{}",
                        crate::deck::suggest::did_you_mean(word, KEYWORDS.iter().map(|k| k.0))
                    )
                })?;
        (
            Source::Keyword(word.to_string()),
            header.to_string(),
            *integer,
        )
    };
    Ok(Column {
        word: word.to_string(),
        source,
        header,
        integer,
        format: None,
        at: None,
    })
}

impl Thermo {
    /// At a run's start: `thermo_style one` shows step, atoms, ke and cpu, and the volume
    /// too when the box can change (`can_change`, shrink-wrapped faces), as LIGGGHTS 3.8
    /// prints it (measured; its manual names only the four).
    pub fn fit_box(&mut self, can_change: bool) {
        if !self.one {
            return;
        }
        self.columns.truncate(ONE.len());
        if can_change {
            self.columns.push(column("vol").expect("a thermo keyword"));
        }
    }

    /// Checks, at a run's start, that what each column names exists: its compute or fix,
    /// or its variable and all that the variable's formula names ([`check_variable`]).
    /// The error stands at the column's word in `thermo_style`.
    pub fn check(&self, sim: &Simulation, vars: &Variables) -> DeckResult<()> {
        for c in &self.columns {
            let found = match &c.source {
                Source::Keyword(_) => Ok(()),
                Source::Compute(id, _) => sim.find_compute(id).map(|_| ()),
                Source::Fix(id, _) | Source::FixNamed(id, _) => sim.find_fix(id).map(|_| ()),
                Source::Variable(name) => check_variable(vars, sim, name),
            };
            if let Err(m) = found {
                return Err(match &c.at {
                    Some(word) => word.error(m),
                    None => Diagnostic::error(m),
                });
            }
        }
        Ok(())
    }

    /// The header line.
    pub fn header(&self) -> String {
        let mut out = String::new();
        for c in &self.columns {
            if c.integer {
                out.push_str(&format!("{:>8} ", c.header));
            } else {
                out.push_str(&format!("{:>14} ", c.header));
            }
        }
        out
    }

    /// The line for the current state.
    pub fn line(&self, sim: &Simulation, vars: &Variables) -> Result<String, String> {
        let mut out = String::new();
        let natoms = sim.particles.len().max(1) as f64;
        for c in &self.columns {
            let value = match &c.source {
                Source::Keyword(k) => sim
                    .thermo_keyword(k)
                    .unwrap_or_else(|| Err(format!("unknown thermo keyword '{k}'")))?,
                Source::Compute(id, i) => Evaluator::new(vars, sim).compute_global(id, *i)?,
                Source::Fix(id, i) => sim.fix_value(id, *i)?,
                Source::FixNamed(id, name) => sim.fix_named_value(id, name)?,
                Source::Variable(name) => Evaluator::new(vars, sim).variable_value(name)?,
            };
            let value = if self.norm
                && matches!(&c.source, Source::Keyword(k) if k == "ke" || k == "erotate")
            {
                value / natoms
            } else {
                value
            };
            let text = match &c.format {
                Some(p) => {
                    let arg = if c.integer {
                        Arg::Int(value as i64)
                    } else {
                        Arg::Float(value)
                    };
                    p.render(&[arg]).map_err(|e| e.message)?
                }
                None if c.integer => format!("{:>8}", value as i64),
                None => format!("{:>14}", crate::deck::numfmt::format_g(value, 8)),
            };
            out.push_str(&text);
            out.push(' ');
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headers_follow_liggghts_widths_and_truncate_ids() {
        let words = ["step", "atoms", "ke", "c_rke", "f_heattransfer", "v_ketot"].map(String::from);
        let t = Thermo {
            every: 1,
            columns: parse_columns(&words).unwrap(),
            norm: false,
            one: false,
        };
        // From the regression logs: "    Step    Atoms         KinEng            rke ..."
        assert_eq!(
            t.header(),
            "    Step    Atoms         KinEng            rke       heattran          ketot "
        );
        assert!(parse_columns(&["kee".to_string()])
            .unwrap_err()
            .1
            .contains("did you mean 'ke'"));
    }

    /// `thermo_style one` gains the volume for a run in a box that can change and loses it
    /// again for one that cannot; a custom style keeps its columns.
    #[test]
    fn style_one_shows_the_volume_only_when_the_box_can_change() {
        let mut t = Thermo::default();
        let four = "    Step    Atoms         KinEng            CPU ";
        assert_eq!(t.header(), four);
        t.fit_box(true);
        assert_eq!(t.header(), format!("{four}        Volume "));
        t.fit_box(true);
        assert_eq!(t.columns.len(), 5);
        t.fit_box(false);
        assert_eq!(t.header(), four);
        let mut custom = Thermo {
            columns: parse_columns(&["step".to_string()]).unwrap(),
            one: false,
            ..Thermo::default()
        };
        custom.fit_box(true);
        assert_eq!(custom.header(), "    Step ");
    }
}
