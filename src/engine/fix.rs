//! The interface every fix style implements (LIGGGHTS `fix`), and the view of the state a
//! fix works on. A fix says which stages of the step it takes part in ([`Stages`]); the run
//! loop calls only those, so a fix that does nothing at a stage costs nothing there.

use super::domain::Domain;
pub use super::fix_state::{FixState, StateValue};
use super::global_properties::GlobalProperties;
use super::particles::Particles;
use super::Simulation;
use crate::contact::{ForceField, PairList};
use crate::deck::diagnostic::Diagnostic;

/// The stages of a time step a fix can act in, as a bit set.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stages(u8);

impl Stages {
    /// No stage.
    pub const NONE: Stages = Stages(0);
    /// Before the neighbour check: first half of velocity Verlet.
    pub const INITIAL_INTEGRATE: Stages = Stages(1);
    /// After pair forces: external forces and walls.
    pub const POST_FORCE: Stages = Stages(2);
    /// Second half of velocity Verlet.
    pub const FINAL_INTEGRATE: Stages = Stages(4);
    /// After the step is complete: checks, transport, output-side bookkeeping.
    pub const END_OF_STEP: Stages = Stages(8);
    /// After the first half of integration, before the neighbour check (LIGGGHTS's
    /// pre_exchange): particle insertion. Particles added here are announced to every fix
    /// ([`Fix::grow`]); a fix may force a neighbour-list rebuild in the same step.
    pub const PRE_EXCHANGE: Stages = Stages(16);
    /// Right after the first half of velocity Verlet, before the neighbour check: fixes that
    /// move particles directly (reflecting walls).
    pub const POST_INTEGRATE: Stages = Stages(32);
    /// After the forces are cleared and before the pair forces: fixes that change the
    /// particles the forces are computed for (diameters). Also called in run set-up.
    pub const PRE_FORCE: Stages = Stages(64);

    /// Whether `other`'s stages are all included.
    pub fn contains(self, other: Stages) -> bool {
        self.0 & other.0 == other.0
    }
}

impl std::ops::BitOr for Stages {
    type Output = Stages;
    fn bitor(self, rhs: Stages) -> Stages {
        Stages(self.0 | rhs.0)
    }
}

/// A line a fix prints (LIGGGHTS's `INFO:` lines), which LIGGGHTS sometimes words
/// differently on the screen and in the log, or writes to one of them only.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Message {
    /// The screen's line, if any.
    pub screen: Option<String>,
    /// The log's line, if any.
    pub log: Option<String>,
}

impl Message {
    /// The same line on the screen and in the log.
    pub fn both(line: impl Into<String>) -> Self {
        let line = line.into();
        Message {
            screen: Some(line.clone()),
            log: Some(line),
        }
    }

    /// A line for the screen only.
    pub fn screen(line: impl Into<String>) -> Self {
        Message {
            screen: Some(line.into()),
            log: None,
        }
    }
}

/// What a fix sees of the simulation during a step.
pub struct StepContext<'a> {
    /// The particles (forces are being accumulated into them).
    pub particles: &'a mut Particles,
    /// The box.
    pub domain: &'a Domain,
    /// Material and model constants.
    pub properties: &'a GlobalProperties,
    /// Number of atom types.
    pub ntypes: usize,
    /// Timestep (time units).
    pub dt: f64,
    /// Current step number.
    pub step: i64,
    /// True during `run` set-up (forces computed once, contact histories not advanced).
    pub setup: bool,
    /// SI units (else cgs), for the material sanity checks of contact models.
    pub units_si: bool,
    /// The neighbour cutoff (largest contact distance plus skin, length): walls skip
    /// particles farther away than this.
    pub cut_neigh_max: f64,
    /// The neighbour skin (length).
    pub skin: f64,
    /// Changes at every neighbour-list build (set-up builds included): a fix that keeps a
    /// list of the particles near something (a wall) rebuilds it when this changes, as
    /// LIGGGHTS's fixes do in `pre_neighbor`.
    pub neighbor_generation: u64,
    /// The pair style's contact model, once a run has built it.
    pub pair: Option<&'a dyn ForceField>,
    /// The pair style's neighbour list (read-only), as the last pair force pass left it:
    /// fixes that act on contacts (heat conduction) loop over it after the pair forces,
    /// in list order, so that their sums follow LIGGGHTS's order. `None` without a pair
    /// style.
    pub pairs: Option<&'a PairList>,
    /// Diagnostics raised during the step, reported by the run loop after the stage: warnings
    /// are printed, an error stops the run.
    pub warnings: &'a mut Vec<Diagnostic>,
    /// Lines for the screen and the log (LIGGGHTS's `INFO:` lines), printed by the run loop
    /// after the stage, before the step's thermo output.
    pub messages: &'a mut Vec<Message>,
}

/// Evaluates the deck variables that fixes take as `v_NAME` arguments. The simulation does
/// not own the variables (the session does), so the session lends the run loop this view.
pub trait VariableSource {
    /// The value of variable `name` for every particle, in particle order: an atom-style
    /// formula evaluated per particle, any other style's value repeated.
    fn per_particle(&self, sim: &Simulation, name: &str) -> Result<Vec<f64>, String>;

    /// Whether `name` is defined and all its formula names exists in `sim` (what `--check`
    /// can verify without evaluating).
    fn check(&self, sim: &Simulation, name: &str) -> Result<(), String>;
}

/// A fix: something that acts on particles at stages of each step, or holds data.
pub trait Fix: Send {
    /// The fix's ID as given in the deck.
    fn id(&self) -> &str;

    /// The style name (`gravity`, `wall/gran`, ...).
    fn style(&self) -> &'static str;

    /// The stages it acts in.
    fn stages(&self) -> Stages;

    /// Called at the start of every run, before set-up forces; an error stops the run.
    fn init(&mut self, _ctx: &mut StepContext) -> Result<(), String> {
        Ok(())
    }

    /// Called in run set-up after the pair forces (fixes that add forces do so here too).
    fn setup(&mut self, ctx: &mut StepContext) {
        if self.stages().contains(Stages::POST_FORCE) {
            self.post_force(ctx);
        }
    }

    /// First half of the step (velocity Verlet: half kick and drift).
    fn initial_integrate(&mut self, _ctx: &mut StepContext) {}

    /// Before the neighbour check ([`Stages::PRE_EXCHANGE`]): may append particles. Returns
    /// whether the neighbour list must be rebuilt in this step.
    fn pre_exchange(&mut self, _ctx: &mut StepContext) -> bool {
        false
    }

    /// After every fix's `initial_integrate`, before the neighbour check.
    fn post_integrate(&mut self, _ctx: &mut StepContext) {}

    /// The deck variables (names without `v_`) the fix reads at this step (`setup`: in run
    /// set-up). The run loop evaluates them, after the forces are cleared, and passes their
    /// per-particle values to [`Fix::set_variables`] just before [`Fix::pre_force`]; only
    /// fixes with the [`Stages::PRE_FORCE`] stage are asked.
    fn variables_due(&self, _step: i64, _setup: bool) -> Vec<String> {
        Vec::new()
    }

    /// The per-particle values of the variables [`Fix::variables_due`] named, in that order.
    fn set_variables(&mut self, _values: Vec<Vec<f64>>) {}

    /// Before the pair forces, with the forces cleared (also in run set-up, `ctx.setup`).
    fn pre_force(&mut self, _ctx: &mut StepContext) {}

    /// After the pair forces.
    fn post_force(&mut self, _ctx: &mut StepContext) {}

    /// Second half of the step.
    fn final_integrate(&mut self, _ctx: &mut StepContext) {}

    /// This step's [`Fix::final_integrate`] and the next step's [`Fix::initial_integrate`]
    /// in one pass over the particles, with results bit for bit those of the two calls;
    /// with `clear`, the pass also zeroes every particle's force and torque after their
    /// last use, which the next step's force pass then skips. Returns whether it did (the
    /// default does nothing and returns false; the run loop then calls `final_integrate`).
    ///
    /// The run loop asks only a fix that is the only one to act in both stages, besides
    /// fixes whose halves commute with it ([`Fix::commutes_with_integration`]), when no
    /// other fix and no output acts in between (no end-of-step fixes, no output due, not
    /// the run's last step), and asks for `clear` only when no fix acts between the pass
    /// and the next force pass either (post-integrate or pre-exchange fixes).
    fn final_and_next_initial_integrate(&mut self, _ctx: &mut StepContext, _clear: bool) -> bool {
        false
    }

    /// After the step.
    fn end_of_step(&mut self, _ctx: &mut StepContext) {}

    /// Whether this fix's initial_integrate and final_integrate commute with a time
    /// integrator's: they write none of the columns an integrator reads or writes
    /// (positions, velocities, angular velocities, forces, torques) and read none it writes.
    /// The run loop then lets the integrator do its two halves in one pass
    /// ([`Fix::final_and_next_initial_integrate`]) and calls this fix's halves around it,
    /// with the same results. heat/gran's halves (fluxes zeroed, temperatures updated) and
    /// the liquid transport's (fluxes zeroed, contents advanced) do.
    fn commutes_with_integration(&self) -> bool {
        false
    }

    /// Whether this fix moves particles (a time integrator such as nve/sphere). Without one
    /// the contacts of a deck never change, and the set-up does not warn about a timestep
    /// too large for the contact stiffness.
    fn integrates_positions(&self) -> bool {
        false
    }

    /// Whether this fix reads, after the pair forces, which listed pairs touch
    /// (`PairList::touching`): the pair force passes of a run record it only if some fix
    /// does.
    fn reads_touching_pairs(&self) -> bool {
        false
    }

    /// The group (bit) whose particles the contact models treat as infinitely heavy
    /// (`fix freeze`), if this fix holds one.
    fn frozen_group(&self) -> Option<u32> {
        None
    }

    /// The fix's global scalar (`f_ID`), if it has one.
    fn scalar(&self, _particles: &Particles) -> Option<f64> {
        None
    }

    /// Element `index` (1-based) of the fix's global vector (`f_ID[i]`), if it has one.
    fn vector(&self, _particles: &Particles, _index: usize) -> Option<f64> {
        None
    }

    /// The heat flow into particle i (W) through its contact with j (separation
    /// `delta = x_i - x_j`, m) if this fix conducts heat between particles (0 when they do
    /// not touch or are outside its group); None for fixes that do not, or before the
    /// fix has read its material properties (`compute pair/gran/local heatFlux`).
    fn contact_heat_flow(
        &self,
        _particles: &Particles,
        _i: usize,
        _j: usize,
        _delta: &crate::engine::particles::Vec3,
    ) -> Option<f64> {
        None
    }

    /// A named global value of the fix (thermo's `ID.NAME`, e.g. the evaporation fix's
    /// `total_deleted_solid_2`), if it has one by that name.
    fn named_value(&self, _particles: &Particles, _name: &str) -> Option<f64> {
        None
    }

    /// The particles (indices) the fix wants deleted, asked after every `pre_exchange`
    /// stage: the run loop removes them (keeping every fix aligned through
    /// [`Fix::reorder`]) and rebuilds the neighbour list. A fix that marks particles at
    /// the end of step n thus sees them gone from step n + 1 on, as LIGGGHTS's deleting
    /// fixes do in pre_exchange.
    fn deletions(&mut self) -> Vec<usize> {
        Vec::new()
    }

    /// Keeps per-particle state aligned when particles are reordered or deleted: new index k
    /// holds old index `order[k]`.
    fn reorder(&mut self, _order: &[usize]) {}

    /// Called when particles are added at the end of the arrays (now `n` in all).
    fn grow(&mut self, _n: usize) {}

    /// The concrete fix, for a fix that reads another one's definition (a particle
    /// distribution reading its templates); `None` for fixes nobody reads.
    fn as_any(&self) -> Option<&dyn std::any::Any> {
        None
    }

    /// The state a restart snapshot must keep for the run to continue exactly, if the fix
    /// has any beyond its definition (counters, random-generator states, the next step it
    /// acts at, per-particle histories; not the per-particle property columns, which the
    /// snapshot stores with the particles). Written as the group `/fixes/<ID>` (attribute
    /// `style`), one dataset per key (docs/restart.md). A fix that derives everything from
    /// its deck line and the particles returns `None`, the default.
    ///
    /// To add restart support to a fix: put each mutable field under a key here
    /// (`FixState::put_integer("next_step", ..)`, `put_reals`, `put_text`; mark the state
    /// `with_per_particle(true)` if it holds arrays indexed by particle, which stay aligned
    /// because the snapshot keeps the particle order), and read the same keys back in
    /// [`Fix::restore_state`].
    fn save_state(&self) -> Option<FixState> {
        None
    }

    /// Takes back the state [`Fix::save_state`] wrote, after `read_restart`, when the deck
    /// defines a fix with the same ID and style again (before its first run: the restored
    /// fix then runs `init` as every fix does). An error (a missing key, an array of the
    /// wrong length) stops the run naming the fix. Called only for fixes whose
    /// `save_state` gave a state.
    fn restore_state(&mut self, _state: &FixState) -> Result<(), String> {
        Err("this fix style keeps no restart state".into())
    }
}
