//! Global settings: units, dimension, timestep, reset_timestep.

use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::Units;
use crate::session::Session;

/// `units si|cgs`: the granular unit systems; LIGGGHTS's lj, real, metal, ... make no sense
/// for granular contact laws and are refused.
pub fn units(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 1)?;
    let choices = [
        "si", "cgs", "lj", "real", "metal", "electron", "micro", "nano",
    ];
    s.sim.units = match a.choice(0, "unit system", &choices)? {
        "si" => Units::Si,
        "cgs" => Units::Cgs,
        other => {
            return Err(a.words[0].error(format!(
                "units {other} is not supported: granular models need si or cgs"
            )))
        }
    };
    Ok(())
}

/// `dimension 3`: wetdem simulates spheres in three dimensions.
pub fn dimension(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 1)?;
    let d = a.i64(0, "dimension")?;
    if d != 3 {
        return Err(a.words[0].error(format!(
            "dimension {d} is not supported: wetdem simulates spheres in 3 dimensions"
        )));
    }
    s.sim.dimension = 3;
    Ok(())
}

/// `timestep DT` (time units), keeping simulated time continuous.
pub fn timestep(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 1)?;
    let dt = a.positive_f64(0, "timestep")?;
    s.sim.set_timestep(dt);
    Ok(())
}

/// `reset_timestep N`
pub fn reset_timestep(s: &mut Session, a: Args) -> DeckResult<()> {
    a.expect_count(1, 1)?;
    let step = a.count(0, "timestep number")?;
    s.sim.reset_step(step as i64);
    Ok(())
}
