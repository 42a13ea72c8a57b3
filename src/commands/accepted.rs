//! Commands LIGGGHTS decks carry that have no meaning in wetdem's shared-memory engine.
//! They are checked for the forms LIGGGHTS accepts and otherwise do nothing:
//! - `newton on|off`: wetdem computes each contact once and applies it to both particles;
//!   the pair flag is kept only to warn that LIGGGHTS refuses contact histories with it on.
//! - `communicate single|multi vel yes`: there are no MPI ghost exchanges; periodic images
//!   always carry velocities.
//! - `processors Px Py Pz`: wetdem runs in one process and uses threads.

use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::session::Session;

/// `newton on|off [on|off]`
pub fn newton(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 2)?;
    for i in 0..a.len() {
        a.choice(i, "newton flag", &["on", "off"])?;
    }
    s.sim.newton_pair = a.words[0].text == "on";
    Ok(())
}

/// `communicate single|multi [vel yes|no] [cutoff X]`
pub fn communicate(_: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 5)?;
    a.choice(0, "communication style", &["single", "multi"])?;
    let mut i = 1;
    while i < a.len() {
        match a.choice(i, "communicate keyword", &["vel", "cutoff"])? {
            "vel" => {
                a.yes_no(i + 1, "vel")?;
            }
            _ => {
                a.f64(i + 1, "cutoff")?;
            }
        }
        i += 2;
    }
    Ok(())
}

/// `processors Px Py Pz`: each an integer or `*`. The grid/map/part/file keywords place MPI
/// ranks and are refused, since wetdem has none to place.
pub fn processors(_: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(3, 3)?;
    for i in 0..3 {
        if a.words[i].text != "*" {
            a.count(i, "processor count (integer or *)")?;
        }
    }
    Ok(())
}
