//! `fix ID group adapt N atom diameter v_NAME [reset yes|no]` (fix_adapt.html): sets the
//! diameter of every particle of the group to the value of variable NAME (an atom-style
//! variable: one value per particle, as in LIGGGHTS's packing tutorial
//! `variable dgrown atom ${Rgrowrate}*2.*c_rad`; or an equal-style one: the same for all),
//! keeping the density: `R = d/2`, `m = 4/3 pi R^3 rho`.
//!
//! When (LIGGGHTS 3.8, observed): at every run's set-up, then on each step that is a
//! multiple of N (never again with N = 0), after the forces are cleared and before the pair
//! forces, so that the step's contacts already see the new radii. The run loop evaluates the
//! variable just before ([`crate::engine::fix::Fix::variables_due`]).
//!
//! `reset yes` is accepted and, as in LIGGGHTS 3.8 (observed), does not restore the
//! diameters after the run. LIGGGHTS's `pair` attribute, `atom charge` and `scale yes` are
//! not supported yet. A growing particle makes the neighbour list rebuild earlier
//! ([`crate::engine::neighbor`]).

use super::FixHeader;
use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::engine::fix::{Fix, Stages, StepContext};
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "fix ID group adapt N atom diameter v_NAME [reset yes|no]";

/// Diameters from a variable.
pub struct Adapt {
    id: String,
    group_bit: u32,
    every: i64,
    variable: String,
    /// The diameters evaluated for this step, until applied.
    pending: Option<Vec<f64>>,
}

/// Parses the fix.
pub fn new(_: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    let every = a.i64(0, "interval N")?;
    if every < 0 {
        return Err(a.words[0].error(format!("N must not be negative, found {every}")));
    }
    let attribute = a.choice(1, "attribute", &["atom", "pair", "kspace"])?;
    if attribute != "atom" {
        return Err(a.words[1].error(format!("not supported yet: fix adapt {attribute}")));
    }
    let parameter = a.choice(2, "atom parameter", &["diameter", "charge"])?;
    if parameter == "charge" {
        return Err(a.words[2].error("granular particles have no charge: use atom diameter"));
    }
    let word = a.word(3, "variable v_NAME")?;
    let variable = word
        .text
        .strip_prefix("v_")
        .filter(|n| !n.is_empty())
        .ok_or_else(|| word.error(format!("expected a variable v_NAME, found '{}'", word.text)))?
        .to_string();
    let mut i = 4;
    while i < a.len() {
        match a.choice(i, "keyword", &["reset", "scale"])? {
            "reset" => {
                a.yes_no(i + 1, "reset")?;
            }
            _ => {
                if a.yes_no(i + 1, "scale")? {
                    return Err(a.words[i].error("not supported yet: fix adapt scale yes"));
                }
            }
        }
        i += 2;
    }
    Ok(Box::new(Adapt {
        id: h.id.clone(),
        group_bit: h.group_bit,
        every,
        variable,
        pending: None,
    }))
}

impl Fix for Adapt {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "adapt"
    }

    fn stages(&self) -> Stages {
        Stages::PRE_FORCE
    }

    fn variables_due(&self, step: i64, setup: bool) -> Vec<String> {
        if setup || (self.every > 0 && step % self.every == 0) {
            vec![self.variable.clone()]
        } else {
            Vec::new()
        }
    }

    fn set_variables(&mut self, values: Vec<Vec<f64>>) {
        self.pending = values.into_iter().next();
    }

    fn pre_force(&mut self, ctx: &mut StepContext) {
        let Some(diameters) = self.pending.take() else {
            return;
        };
        let p = &mut *ctx.particles;
        for (i, &d) in diameters.iter().enumerate() {
            if p.mask[i] & self.group_bit == 0 {
                continue;
            }
            if !(d > 0.0 && d.is_finite()) {
                ctx.warnings.push(Diagnostic::error(format!(
                    "fix {} (adapt): variable {} gives the diameter {d} to particle {} at step \
                     {}; diameters must be positive",
                    self.id, self.variable, p.id[i], ctx.step
                )));
                return;
            }
            p.set_radius(i, 0.5 * d);
        }
    }
}
