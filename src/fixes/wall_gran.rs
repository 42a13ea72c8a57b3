//! `fix ID group wall/gran MODEL... primitive type T STYLE ARGS [shear DIM VEL]`
//! (fix_wall_gran.html): a primitive wall (plane or cylinder) the particles collide with,
//! using its own contact model and the material of atom type T. The contact law is the
//! monomorphised kernel of [`crate::contact`]; the wall keeps the particles near it and
//! their contact histories ([`WallHistory`]). With `temperature T` (and `fix heat/gran`)
//! it also exchanges heat with the particles touching it ([`crate::fixes::heat::wall`]).

use super::heat::wall::WallHeat;
use super::FixHeader;
use crate::contact::wall::{ContactArea, WallGranSpec, WallHistory};
use crate::contact::{self, ForceField};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::deck::diagnostic::Diagnostic;
use crate::engine::fix::{Fix, FixState, Stages, StepContext};
use crate::engine::Simulation;

/// The expected form.
pub const USAGE: &str = "fix ID group wall/gran model M [tangential T] [cohesion C] [rolling_friction R] primitive type T xplane|yplane|zplane POS | xcylinder|ycylinder|zcylinder R C1 C2 [shear x|y|z V] [temperature T] [contact_area overlap|projection|constant A] [model keywords]";

/// A granular primitive wall.
pub struct WallGran {
    id: String,
    group_bit: u32,
    spec: WallGranSpec,
    /// Built at each run's set-up from the current material properties.
    field: Option<Box<dyn ForceField>>,
    /// The particles near the wall ([`crate::contact::wall::PrimitiveWall::neighbours`])
    /// and their contact histories.
    history: WallHistory,
    /// The neighbour-list build the near particles were found at (`None`: to be found).
    near_generation: Option<u64>,
    /// Heat exchange with the particles, with `temperature T >= 0`.
    heat: Option<WallHeat>,
}

/// Parses the fix.
pub fn new(sim: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    if sim.ntypes == 0 {
        return Err(a
            .command
            .error("fix wall/gran needs the box (its wall type refers to the atom types)")
            .hint("create the box first with create_box"));
    }
    let spec = WallGranSpec::parse(a, sim.ntypes)?;
    let heat = spec
        .temperature
        .is_some_and(|t| t >= 0.0)
        .then(WallHeat::default);
    Ok(Box::new(WallGran {
        id: h.id.clone(),
        group_bit: h.group_bit,
        spec,
        field: None,
        history: WallHistory::new(0),
        near_generation: None,
        heat,
    }))
}

impl Fix for WallGran {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "wall/gran"
    }

    fn stages(&self) -> Stages {
        Stages::POST_FORCE
    }

    fn init(&mut self, ctx: &mut StepContext) -> Result<(), String> {
        let field = contact::build(&self.spec.model, ctx.properties, ctx.ntypes, ctx.units_si)?;
        // reorder() keeps the history aligned with the particles; only a change of layout
        // (a first run) needs a fresh one.
        if self.history.width() != field.history_len() {
            self.history = field.new_wall_history();
            self.near_generation = None;
        }
        self.field = Some(field);
        if let (Some(heat), Some(t)) = (self.heat.as_mut(), self.spec.temperature) {
            heat.init(t, self.spec.contact_area, ctx)?;
        } else if self.spec.contact_area != ContactArea::Overlap {
            ctx.warnings.push(Diagnostic::warning(format!(
                "fix {} (wall/gran): contact_area has no effect without a wall temperature                  >= 0 (it is the area of wall heat conduction)",
                self.id
            )));
        }
        Ok(())
    }

    /// The set-up force pass; the heat exchange is switched on after it (see
    /// [`crate::fixes::heat::wall`]).
    fn setup(&mut self, ctx: &mut StepContext) {
        self.post_force(ctx);
        if let Some(heat) = self.heat.as_mut() {
            heat.active = true;
        }
    }

    fn post_force(&mut self, ctx: &mut StepContext) {
        let Some(field) = &self.field else { return };
        self.spec.wall.cutneighmax = ctx.cut_neigh_max;
        if self.near_generation != Some(ctx.neighbor_generation) {
            self.history.track(
                self.spec
                    .wall
                    .neighbours(ctx.particles, self.group_bit, ctx.skin),
            );
            self.near_generation = Some(ctx.neighbor_generation);
        }
        field.compute_wall(
            ctx.particles,
            &self.spec.wall,
            &mut self.history,
            ctx.dt,
            !ctx.setup,
            ctx.particle_threads(),
        );
        if let Some(heat) = &self.heat {
            heat.exchange(ctx.particles, &self.spec.wall, self.group_bit);
        }
    }

    /// The particles found near the wall at the last neighbour build, their contact
    /// histories with it (tangential spring, rolling torque, ...), and whether the heat
    /// exchange is switched on.
    fn save_state(&self) -> Option<FixState> {
        let mut s = FixState::new().with_per_particle(true);
        s.put_integer("history_width", self.history.width() as i64);
        s.put_reals("history", self.history.values().to_vec());
        s.put_integers(
            "near",
            self.history.near().iter().map(|&i| i as i64).collect(),
        );
        s.put_integer(
            "near_generation",
            self.near_generation.map_or(-1, |g| g as i64),
        );
        s.put_integer(
            "heat_active",
            i64::from(self.heat.as_ref().is_some_and(|h| h.active)),
        );
        Some(s)
    }

    fn restore_state(&mut self, s: &FixState) -> Result<(), String> {
        let width = s.integer("history_width")?.max(0) as usize;
        let values = s.reals("history")?.to_vec();
        let near: Vec<usize> = s.integers("near")?.iter().map(|&i| i as usize).collect();
        let (count, n) = (values.len(), near.len());
        self.history = WallHistory::from_parts(width, near, values).ok_or_else(|| {
            format!("history holds {count} values, which fit neither {n} near particles nor one row per particle of width {width}")
        })?;
        let generation = s.integer("near_generation")?;
        self.near_generation = (generation >= 0).then_some(generation as u64);
        if let Some(heat) = self.heat.as_mut() {
            heat.active = s.integer("heat_active")? != 0;
        }
        Ok(())
    }

    fn reorder(&mut self, order: &[usize]) {
        self.history.reorder(order);
        self.near_generation = None;
    }

    /// New particles have no history; they may be near the wall.
    fn grow(&mut self, _n: usize) {
        self.near_generation = None;
    }
}
