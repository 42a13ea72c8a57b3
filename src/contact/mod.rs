//! Granular contact models of `pair_style gran` and `fix wall/gran`, reproducing
//! LIGGGHTS 3.8 bit for bit (docs/dev/liggghts-behaviour.md sections 0–6, 8).
//!
//! Structure: one file per sub-model under [`normal`], [`tangential`], [`rolling`],
//! [`cohesion`] (surface model `default` in [`surface`]), each implementing a small trait;
//! [`kernel::Kernel`] composes one of each generically, so a deck's combination is one
//! monomorphised contact loop. [`build`] picks the combination once from a parsed
//! [`spec::ModelSpec`] and returns it behind the [`ForceField`] trait object. Material
//! tables come from [`materials`]; pair histories live in [`pair_list::PairList`], wall
//! histories in [`wall::WallHistory`].
//!
//! Units: SI throughout (m, kg, s, N, Pa); the models themselves are unit-agnostic except
//! for LIGGGHTS's SI/CGS sanity limits on material values.
//!
//! Effective mass: `m* = m_i m_j/(m_i + m_j)`, walls `m_i`; a particle of the `fix freeze`
//! group counts as infinitely heavy (`m*` = the partner's mass, [`ForceField::set_frozen_group`]).
//! Not modelled: rigid bodies (multisphere), which LIGGGHTS also lets change `m*`.

pub mod cohesion;
pub mod geometry;
pub mod kernel;
pub mod materials;
pub mod normal;
pub mod pair_list;
pub mod real;
pub mod record;
pub mod rolling;
pub mod spec;
pub mod surface;
pub mod tangential;
pub mod wall;

#[cfg(test)]
mod physics_tests;
#[cfg(test)]
mod replay_tests;

pub use kernel::Kernel;
pub use materials::{MaterialChecks, Materials, PairTable};
pub use pair_list::PairList;
pub use spec::{
    CohesionKind, ModelOptions, ModelSpec, NormalKind, RollingKind, SurfaceKind, TangentialKind,
};
pub use wall::{PrimitiveWall, WallGranSpec, WallHistory, WallShape};

use crate::engine::domain::Domain;
use crate::engine::global_properties::GlobalProperties;
use crate::engine::particles::Particles;
use cohesion::{CohesionModel, CohesionOff, Easo, Sjkr, Sjkr2, Washino};
use normal::{Hertz, HertzStiffness, Hooke, HookeHysteresis, HookeStiffness, NormalModel};
use rolling::{Cdt, Epsd, Epsd2, RollingModel, RollingOff};
use tangential::{History, NoHistory, TangentialModel, TangentialOff};

/// How one per-contact history value transforms when the two partners of a pair swap
/// roles (owner i ↔ partner j) between neighbour-list builds (see [`pair_list`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HistorySlot {
    /// Same value from both sides (e.g. hooke/hysteresis `δmax`).
    Symmetric,
    /// Negated from the other side (tangential shear `u`, rolling spring torque `M_old`).
    Antisymmetric,
}

/// One touching pair as [`ForceField::pair_contacts`] reports it.
#[derive(Clone, Debug)]
pub struct PairContact {
    /// First particle (index).
    pub i: usize,
    /// Second particle (index).
    pub j: usize,
    /// `x_i - x_j` with the periodic minimum image (m).
    pub delta: crate::engine::particles::Vec3,
    /// Force and torque on i (and j) from this contact.
    pub forces: record::Forces,
    /// The stored contact history (the model's layout, [`ForceField::history_slots`]).
    pub history: Vec<f64>,
}

/// A contact model ready to compute forces: what the engine calls each step. Built once by
/// [`build`]; the pair style and every `fix wall/gran` have their own.
pub trait ForceField: Send + Sync {
    /// The model specification it was built from.
    fn spec(&self) -> &ModelSpec;

    /// Makes the particles in `group_bit` (0: none) infinitely heavy in pair contacts: their
    /// partner's mass becomes `m*` (the `fix freeze` group, found by the run set-up).
    fn set_frozen_group(&mut self, group_bit: u32);

    /// The sign rule of each per-contact history value; its length is the history length.
    fn history_slots(&self) -> &[HistorySlot];

    /// History doubles per contact (pair list entry or wall/particle).
    fn history_len(&self) -> usize {
        self.history_slots().len()
    }

    /// The interaction range as a multiple of `R_i + R_j` (1.0 for dry models): the
    /// neighbour search must list pairs up to `factor (R_i + R_j) + skin` (LIGGGHTS
    /// `contact_distance_factor`, doc 8).
    fn contact_range_factor(&self) -> f64;

    /// An empty pair list with this model's history layout and range.
    fn new_pair_list(&self) -> PairList {
        PairList::new(self.history_slots().to_vec(), self.contact_range_factor())
    }

    /// An empty wall history with this model's layout.
    fn new_wall_history(&self) -> WallHistory {
        WallHistory::new(self.history_len())
    }

    /// Whether [`ForceField::compute_pairs`] over `pairs` runs on the rayon threads (then
    /// the pool is awake in every step, and the per-particle loops use it too; see
    /// [`crate::engine::parallel`]).
    fn pairs_in_parallel(&self, pairs: &PairList) -> bool;

    /// The pair loop (LIGGGHTS `PairGran::compute`, newton off): for every listed pair in
    /// list order, evaluates the contact and adds `dF_i, dT_i` to particle i and
    /// `dF_j, dT_j` to particle j. `update_history = false` for the `run` setup force
    /// (doc 7.3). Forces and torques are added to `p.f`, `p.torque` (cleared by the caller).
    fn compute_pairs(
        &self,
        p: &mut Particles,
        pairs: &mut PairList,
        domain: &Domain,
        dt: f64,
        update_history: bool,
    );

    /// The touching listed pairs (`r < R_i + R_j`) with the force and torque each exerts on
    /// its first particle, evaluated from the current state as the `run` set-up evaluates
    /// them (histories read, not advanced), for `compute pair/gran/local`. In list order.
    fn pair_contacts(
        &self,
        p: &Particles,
        pairs: &PairList,
        domain: &Domain,
        dt: f64,
    ) -> Vec<PairContact>;

    /// One primitive wall (LIGGGHTS `FixWallGran::post_force`) for the particles of its
    /// neighbour list `near` (increasing indices, see [`PrimitiveWall::neighbours`]), with
    /// the rules of doc 1.4 (`gap > wall.cutneighmax`: skipped; `gap <= 0`: contact;
    /// otherwise the history is zeroed). With `threads` (see
    /// [`crate::engine::parallel`]) a wall with many near particles cuts them into blocks
    /// for the rayon threads; each particle's force is the same either way.
    fn compute_wall(
        &self,
        p: &mut Particles,
        wall: &PrimitiveWall,
        history: &mut WallHistory,
        dt: f64,
        update_history: bool,
        threads: bool,
    );

    /// `Y*[itype][jtype]` (Pa, 1-based types) if the normal model uses it (hertz, hooke,
    /// hooke/hysteresis); `fix check/timestep/gran` needs `Y*[t][t]`.
    fn effective_youngs_modulus(&self, itype: u32, jtype: u32) -> Option<f64>;

    /// 1.5 for Hertz-type normal models, 1 for Hooke-type (doc 1.6).
    fn stress_strain_exponent(&self) -> f64;

    /// Warnings the model has about its settings, printed at run set-up (washino's
    /// `maxSeparationDistanceRatio` override).
    fn notes(&self) -> Vec<String>;
}

/// Builds the force field of a parsed model line for `ntypes` atom types from the
/// `fix property/global` values, with LIGGGHTS's sanity checks for the unit system
/// (`units_si`: SI, else CGS limits). Errors name the missing or invalid property and the
/// line that would define it.
pub fn build(
    spec: &ModelSpec,
    props: &GlobalProperties,
    ntypes: usize,
    units_si: bool,
) -> Result<Box<dyn ForceField>, String> {
    build_for_radii(spec, props, ntypes, units_si, None)
}

/// [`build`] for a simulation whose particle radii lie in `radii = (min, max)` (m), which
/// washino's `limitLiquidContent` turns into the interaction range.
pub fn build_for_radii(
    spec: &ModelSpec,
    props: &GlobalProperties,
    ntypes: usize,
    units_si: bool,
    radii: Option<(f64, f64)>,
) -> Result<Box<dyn ForceField>, String> {
    build_with_checks(
        spec,
        props,
        ntypes,
        MaterialChecks::liggghts(units_si),
        radii,
    )
}

/// [`build`] with explicit sanity-check settings (`soft_particles` / `hard_particles`) and
/// particle radius range.
pub fn build_with_checks(
    spec: &ModelSpec,
    props: &GlobalProperties,
    ntypes: usize,
    checks: MaterialChecks,
    radii: Option<(f64, f64)>,
) -> Result<Box<dyn ForceField>, String> {
    if ntypes == 0 {
        return Err("the contact model needs at least one atom type".into());
    }
    let m = Materials::new(props, ntypes, checks).with_radii(radii);
    let o = &spec.options;
    match spec.normal {
        NormalKind::Hertz => with_normal(spec, &m, Hertz::new(o, &m)?),
        NormalKind::Hooke => with_normal(spec, &m, Hooke::new(o, &m)?),
        NormalKind::HertzStiffness => with_normal(spec, &m, HertzStiffness::new(o, &m)?),
        NormalKind::HookeStiffness => with_normal(spec, &m, HookeStiffness::new(o, &m)?),
        NormalKind::HookeHysteresis => with_normal(spec, &m, HookeHysteresis::new(o, &m)?),
    }
}

type Built = Result<Box<dyn ForceField>, String>;

fn with_normal<N: NormalModel>(spec: &ModelSpec, m: &Materials, n: N) -> Built {
    match spec.tangential {
        TangentialKind::Off => with_tangential(spec, m, n, TangentialOff),
        TangentialKind::History => with_tangential(spec, m, n, History::new(m)?),
        TangentialKind::NoHistory => with_tangential(spec, m, n, NoHistory::new(m)?),
    }
}

fn with_tangential<N: NormalModel, T: TangentialModel>(
    spec: &ModelSpec,
    m: &Materials,
    n: N,
    t: T,
) -> Built {
    let o = &spec.options;
    match spec.rolling {
        RollingKind::Off => with_rolling(spec, m, n, t, RollingOff),
        RollingKind::Cdt => with_rolling(spec, m, n, t, Cdt::new(o, m)?),
        RollingKind::Epsd => with_rolling(spec, m, n, t, Epsd::new(o, m)?),
        RollingKind::Epsd2 => with_rolling(spec, m, n, t, Epsd2::new(o, m)?),
    }
}

fn with_rolling<N: NormalModel, T: TangentialModel, R: RollingModel>(
    spec: &ModelSpec,
    m: &Materials,
    n: N,
    t: T,
    r: R,
) -> Built {
    let o = &spec.options;
    match spec.cohesion {
        CohesionKind::Off => finish(spec, m, n, t, r, CohesionOff),
        CohesionKind::Sjkr => finish(spec, m, n, t, r, Sjkr::new(o, m)?),
        CohesionKind::Sjkr2 => finish(spec, m, n, t, r, Sjkr2::new(o, m)?),
        CohesionKind::Easo => finish(spec, m, n, t, r, Easo::new(o, m)?),
        CohesionKind::Washino => finish(spec, m, n, t, r, Washino::new(o, m)?),
    }
}

fn finish<N: NormalModel, T: TangentialModel, R: RollingModel, C: CohesionModel>(
    spec: &ModelSpec,
    m: &Materials,
    n: N,
    t: T,
    r: R,
    c: C,
) -> Built {
    Ok(Box::new(Kernel::new(*spec, m.ntypes(), n, t, r, c)))
}
