//! `pair_style gran ...` / `pair_style none` and `pair_coeff * *` (pair_gran.html).

use crate::contact::ModelSpec;
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::run::PairStyle;
use crate::registry::{liggghts_names, Registry};
use crate::session::Session;

/// `pair_style gran model M [tangential T] [cohesion C] [rolling_friction R] [keywords]` or
/// `pair_style none`. The model's force field is built at the next run's set-up, when every
/// material property it needs must be defined. A liquid-bridge cohesion model creates the
/// per-particle liquid columns and the liquid transport fix now ([`crate::liquid::attach`]).
pub fn pair_style(s: &mut Session, a: Args) -> DeckResult<()> {
    let style = a.word(0, "pair style")?;
    let mut styles: Registry<()> =
        Registry::new("pair style", "pair_style", liggghts_names::PAIR_STYLES);
    styles
        .add(
            "gran",
            "pair_style gran model M [tangential T] [cohesion C] [rolling_friction R] [keywords]",
            (),
        )
        .add("none", "pair_style none", ());
    let name = styles.lookup(style)?.name;
    if let Some(restored) = s.restored.as_mut() {
        restored.pair_given = true;
    }
    match name {
        "none" => {
            a.expect_count(1, 1)?;
            s.sim.pair = None;
        }
        _ => {
            let spec = ModelSpec::parse(a.rest(1))?;
            if spec.cohesion.is_liquid_bridge() {
                crate::liquid::attach(&mut s.sim);
            }
            s.sim.pair = Some(PairStyle {
                spec,
                field: None,
                list: None,
                coefficients_set: false,
            });
        }
    }
    Ok(())
}

/// `pair_coeff * *`: granular pair styles take their coefficients from the material
/// properties, so the only valid form names all type pairs.
pub fn pair_coeff(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(2, 2)?;
    let Some(pair) = s.sim.pair.as_mut() else {
        return Err(a
            .command
            .error("pair_coeff needs a pair style")
            .hint("define it first with pair_style gran ..."));
    };
    for w in a.words {
        if w.text != "*" {
            return Err(w.error(format!(
                "pair gran takes its coefficients from fix property/global; expected '*', found '{}'",
                w.text
            )));
        }
    }
    pair.coefficients_set = true;
    Ok(())
}
