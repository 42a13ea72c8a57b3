//! The simulation state a deck builds: settings, time, and (as the engine grows) the box,
//! particles, neighbour lists, fixes and the pair model.

pub mod domain;
pub mod fix;
pub mod fix_state;
pub mod global_properties;
pub mod groups;
pub mod id_map;
pub mod lattice;
pub mod neighbor;
pub mod parallel;
pub mod particles;
pub mod query;
pub mod random;
pub mod run;
pub mod sort;
pub mod stability;

use crate::computes::Compute;
use crate::deck::expr::TimestepInfo;
use crate::regions::Region;
use domain::{Boundaries, Boundary, Domain};
use fix::Fix;
use global_properties::GlobalProperties;
use groups::Groups;
use indexmap::IndexMap;
use lattice::Lattice;
use neighbor::{NeighborSettings, NeighborState};
use particles::Particles;
use std::time::Instant;

/// Unit systems LIGGGHTS offers for granular runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Units {
    /// SI: m, kg, s, N, K.
    Si,
    /// cgs: cm, g, s, dyne, K.
    Cgs,
}

/// Something a command reported while it defined things (a fix printing its settings, a
/// warning about a value), printed by the session once the command returns.
#[derive(Clone, Debug, PartialEq)]
pub enum Report {
    /// A line for the screen, the log or both.
    Line(fix::Message),
    /// A warning.
    Warning(crate::deck::diagnostic::Diagnostic),
}

/// The engine state.
pub struct Simulation {
    /// Unit system (`units`).
    pub units: Units,
    /// 2 or 3 (`dimension`).
    pub dimension: u8,
    /// Timestep size in time units (`timestep`); LIGGGHTS starts from 1e-8 in units si and
    /// cgs (observed: `print "${dt}"` without a timestep command).
    pub dt: f64,
    /// Current step number.
    pub step: i64,
    /// Simulated time at `time_origin_step` (LIGGGHTS keeps time continuous across
    /// `timestep` changes).
    time_origin: f64,
    /// The step at which `time_origin` was recorded.
    time_origin_step: i64,
    /// First step of the current (or last) run, for `elapsed`.
    pub run_first_step: i64,
    /// Last step of the current (or last) run.
    pub run_last_step: i64,
    /// Whether a run is in progress.
    pub in_run: bool,
    /// `atom_style` given (granular or sphere).
    pub atom_style: Option<String>,
    /// The pair flag of `newton` (on unless the deck says off). It changes nothing in
    /// wetdem, which computes each contact once; it is kept for the warning that LIGGGHTS
    /// refuses contact histories with it on.
    pub newton_pair: bool,
    /// Boundary conditions for the box `create_box` will make.
    pub boundary: Boundaries,
    /// The box, once created.
    pub domain: Option<Domain>,
    /// Number of atom types (materials), from `create_box`.
    pub ntypes: usize,
    /// The particles.
    pub particles: Particles,
    /// Named groups.
    pub groups: Groups,
    /// Named regions.
    pub regions: IndexMap<String, Box<dyn Region>>,
    /// The current lattice (`lattice`); LIGGGHTS starts with `lattice none 1.0`.
    pub lattice: Lattice,
    /// Material and model constants (`fix property/global`).
    pub global_properties: GlobalProperties,
    /// Liquid species (`liquid_species`), for `fix liquidtransport/evaporation`.
    pub liquid_species: crate::evaporation::species::SpeciesTable,
    /// `neighbor` / `neigh_modify` settings.
    pub neighbor: NeighborSettings,
    /// Neighbour-list bookkeeping.
    pub neighbor_state: NeighborState,
    /// Spatial sorting of the particles (`atom_modify sort`).
    pub sort: sort::AtomSort,
    /// Fixes in definition order (the order they act in within each stage).
    pub fixes: Vec<Box<dyn Fix>>,
    /// Fixes were defined, replaced or removed since the last run set-up (see
    /// [`Simulation::define_fix`]): a `run ... pre no` then does the set-up anyway.
    pub fixes_changed: bool,
    /// Computes by ID.
    pub computes: IndexMap<String, Box<dyn Compute>>,
    /// `pair_style gran ...`, if given.
    pub pair: Option<run::PairStyle>,
    /// What happens to particles that leave through a fixed boundary.
    pub lost_policy: run::LostPolicy,
    /// The default lost-particle warning was given in the current run.
    pub lost_reported: bool,
    /// What the current command reported, for the session to print after it.
    pub reports: Vec<Report>,
    /// When the session started, for `cpu`.
    started: Instant,
}

impl Default for Simulation {
    fn default() -> Self {
        Simulation {
            units: Units::Si,
            newton_pair: true,
            dimension: 3,
            dt: 1.0e-8,
            step: 0,
            time_origin: 0.0,
            time_origin_step: 0,
            run_first_step: 0,
            run_last_step: 0,
            in_run: false,
            atom_style: None,
            boundary: [[Boundary::Periodic; 2]; 3],
            domain: None,
            ntypes: 0,
            particles: Particles::default(),
            groups: Groups::default(),
            regions: IndexMap::new(),
            lattice: Lattice::default(),
            global_properties: GlobalProperties::default(),
            liquid_species: Default::default(),
            neighbor: NeighborSettings::default(),
            neighbor_state: NeighborState::default(),
            sort: sort::AtomSort::default(),
            fixes: Vec::new(),
            fixes_changed: false,
            computes: IndexMap::new(),
            pair: None,
            lost_policy: run::LostPolicy::Default,
            lost_reported: false,
            reports: Vec::new(),
            started: Instant::now(),
        }
    }
}

impl Simulation {
    /// Puts `fix` in place of fix `existing` (an index into [`Simulation::fixes`]) or after
    /// the others. The next run initialises it in its set-up, `pre no` or not.
    pub fn define_fix(&mut self, existing: Option<usize>, fix: Box<dyn Fix>) {
        match existing {
            Some(k) => self.fixes[k] = fix,
            None => self.fixes.push(fix),
        }
        self.fixes_changed = true;
    }

    /// Removes fix `k` (an index into [`Simulation::fixes`]).
    pub fn remove_fix(&mut self, k: usize) {
        self.fixes.remove(k);
        self.fixes_changed = true;
    }

    /// Simulated time (s in SI): time at the last dt change plus steps since times dt.
    pub fn time(&self) -> f64 {
        self.time_origin + (self.step - self.time_origin_step) as f64 * self.dt
    }

    /// Changes the timestep, keeping the simulated time continuous.
    pub fn set_timestep(&mut self, dt: f64) {
        // The same timestep again (a restarted deck's `timestep`) leaves the time origin,
        // so that the time continues bitwise as in the uninterrupted run.
        if dt == self.dt {
            return;
        }
        self.time_origin = self.time();
        self.time_origin_step = self.step;
        self.dt = dt;
    }

    /// The simulated time at the last timestep change and the step it was recorded at (the
    /// time is `origin + (step - origin_step) dt`), for a restart snapshot.
    pub fn time_origin(&self) -> (f64, i64) {
        (self.time_origin, self.time_origin_step)
    }

    /// Restores the step, the timestep and the time origin of a restart snapshot, so that
    /// the simulated time continues to the last bit.
    pub fn restore_time(&mut self, step: i64, dt: f64, origin: f64, origin_step: i64) {
        self.step = step;
        self.dt = dt;
        self.time_origin = origin;
        self.time_origin_step = origin_step;
    }

    /// Sets the step counter (`reset_timestep`); simulated time restarts from the new step.
    pub fn reset_step(&mut self, step: i64) {
        self.time_origin = self.time();
        self.step = step;
        self.time_origin_step = step;
    }

    /// The value of a thermo keyword usable in formulas, or `None` if `name` is none.
    pub fn thermo_keyword(&self, name: &str) -> Option<Result<f64, String>> {
        let value = match name {
            "step" => self.step as f64,
            "dt" => self.dt,
            "time" => self.time(),
            "atoms" => self.particles.len() as f64,
            "ke" => self.particles.translational_energy(1),
            "erotate" => self.particles.rotational_energy(1),
            "xlat" => self.lattice.spacing().x,
            "ylat" => self.lattice.spacing().y,
            "zlat" => self.lattice.spacing().z,
            "fmax" => self
                .particles
                .f
                .iter()
                .flat_map(|f| [f.x.abs(), f.y.abs(), f.z.abs()])
                .fold(0.0, f64::max),
            "fnorm" => self
                .particles
                .f
                .iter()
                .map(|f| f.norm_squared())
                .sum::<f64>()
                .sqrt(),
            "vol" | "lx" | "ly" | "lz" | "xlo" | "xhi" | "ylo" | "yhi" | "zlo" | "zhi" => {
                let Some(d) = &self.domain else {
                    return Some(Err(format!("'{name}' needs the box; create it first")));
                };
                match name {
                    "vol" => d.volume(),
                    "lx" => d.lengths().x,
                    "ly" => d.lengths().y,
                    "lz" => d.lengths().z,
                    "xlo" => d.lo.x,
                    "xhi" => d.hi.x,
                    "ylo" => d.lo.y,
                    "yhi" => d.hi.y,
                    "zlo" => d.lo.z,
                    _ => d.hi.z,
                }
            }
            "elapsed" | "elaplong" => (self.step - self.run_first_step) as f64,
            "cpu" => self.started.elapsed().as_secs_f64(),
            _ => return None,
        };
        Some(Ok(value))
    }

    /// Tells the fixes that particles were appended (their per-particle state grows).
    pub fn particles_added(&mut self) {
        let n = self.particles.len();
        for fix in &mut self.fixes {
            fix.grow(n);
        }
    }

    /// Step information for the time-dependent formula functions (ramp, stagger, ...).
    pub fn timestep_info(&self) -> TimestepInfo {
        TimestepInfo {
            step: self.step,
            start_step: self.run_first_step,
            stop_step: self.run_last_step,
            dt: self.dt,
            in_run: self.in_run,
        }
    }
}
