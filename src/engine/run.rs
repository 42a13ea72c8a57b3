//! The run loop (LIGGGHTS `run` with the Verlet integrator, docs/dev/liggghts-behaviour.md
//! section 7): set-up, then per step
//! 1. step += 1, fixes' initial_integrate (half kick + drift), then post_integrate
//!    (reflecting walls);
//! 2. fixes' pre_exchange (insertion); particles added there are announced to the fixes
//!    ([`Simulation::particles_added`]) and make the neighbour list stale; particles fixes
//!    ask to delete ([`super::fix::Fix::deletions`]) are removed and force a rebuild;
//! 3. neighbour check (a stale list is always rebuilt); on rebuild: periodic wrap, lost
//!    particles, shrink-wrap, new pair list;
//! 4. forces cleared, fixes' pre_force (each fix's deck variables evaluated just before it,
//!    see [`VariableSource`]), pair forces, fixes' post_force (gravity, walls) in definition
//!    order;
//! 5. fixes' final_integrate (half kick), end_of_step;
//! 6. output when due.
//!
//! A SIGINT or SIGTERM makes the step it arrives in the run's last: its output is written
//! and the run stops with an error ([`crate::stop`]).
//!
//! When one fix is the only one to integrate and nothing acts between its two halves (no
//! end-of-step fix, no output due, not the run's last step), step 5's final_integrate and
//! the next step's initial_integrate are one pass of that fix, bitwise the same
//! ([`super::fix::Fix::final_and_next_initial_integrate`]; nve/sphere), which may also do
//! step 4's clearing of the forces when no fix acts before the next force pass. Fixes
//! whose halves commute with the integrator's (heat/gran, the liquid transport) run theirs
//! as before.
//!
//! Set-up does the same force sequence (clear, pre_force, pair, every fix's `setup`) with the
//! current velocities and no history update, and warns about a timestep that is large for
//! the contact stiffness and about large initial overlaps ([`super::stability`]).
//! The first run after `read_restart` skips it ([`RunOptions::resume`]): the snapshot's
//! forces and neighbour state are those the next step needs (docs/restart.md).
//!
//! Output goes through [`RunOutput`], so the loop knows nothing of thermo or dump formats;
//! variables go through [`VariableSource`], so it knows nothing of the deck language.

use super::domain::Boundary;
use super::fix::{Message, Stages, StepContext, VariableSource};
use super::neighbor::{cutoff_fits, find_pairs, Check};
use super::parallel::{block_len, worth_threads};
use super::particles::Vec3;
use super::Simulation;
use crate::contact::{self, ForceField, ModelSpec, PairList};
use crate::deck::diagnostic::{Diagnostic, Severity};
use rayon::prelude::*;
use std::time::{Duration, Instant};

/// `pair_style gran ...`: the model line, and once a run has set it up, its force field and
/// pair list.
pub struct PairStyle {
    /// The parsed model.
    pub spec: ModelSpec,
    /// Built at run set-up from the current material properties.
    pub field: Option<Box<dyn ForceField>>,
    /// The contact list with its histories (kept between runs).
    pub list: Option<PairList>,
    /// Whether `pair_coeff * *` was given (LIGGGHTS requires it).
    pub coefficients_set: bool,
}

/// What the run loop reports to whoever prints.
pub trait RunOutput {
    /// Whether anything is written at this step (thermo or a dump).
    fn due(&self, sim: &Simulation, last: bool) -> bool;
    /// Writes the outputs due at the current step (`first`: the run's set-up output, also
    /// given by `run ... pre no`).
    fn write(&mut self, sim: &Simulation, first: bool, last: bool) -> Result<(), Diagnostic>;
    /// Reports a warning.
    fn warn(&mut self, warning: Diagnostic);
    /// Prints a fix's message (an `INFO:` line) on the screen and in the log now.
    fn message(&mut self, message: &Message);
}

/// What LIGGGHTS lost particles do (`thermo_modify lost`). LIGGGHTS 3.8 drops them without
/// a message by default (observed; the manual's "error" default is LAMMPS's); wetdem drops
/// them too, as the physics must match, but says so once per run ([`LostPolicy::Default`])
/// unless the deck asks for `thermo_modify lost ignore`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LostPolicy {
    /// Stop the run with an error naming the first particle, its position and the step.
    Error,
    /// Remove them with a warning naming the first particle, its position and the step.
    Warn,
    /// Remove them silently (`thermo_modify lost ignore`).
    Ignore,
    /// No `thermo_modify lost`: remove them, with a warning at the first loss of each run.
    Default,
}

/// `run N` options.
#[derive(Clone, Copy, Debug)]
pub struct RunOptions {
    /// Number of steps.
    pub steps: u64,
    /// `pre yes|no`: redo the set-up (forces from the current velocities, output) first.
    pub pre: bool,
    /// The first run after `read_restart`, with the state exactly as the snapshot stored
    /// it: the set-up keeps the stored forces, pair list, histories and neighbour state
    /// (no neighbour build, no force pass, no fix `setup`), so that the steps continue
    /// those of the uninterrupted run bitwise (docs/restart.md). Overrides `pre`.
    pub resume: bool,
}

/// Wall-clock time of the parts of a run, for the summary.
#[derive(Clone, Copy, Debug, Default)]
pub struct Timings {
    /// The timed steps (the set-up left out, as in LIGGGHTS's "Loop time").
    pub total: Duration,
    /// Pair forces.
    pub pair: Duration,
    /// Neighbour lists.
    pub neigh: Duration,
    /// Output.
    pub output: Duration,
}

/// What a run reports at its end.
#[derive(Clone, Copy, Debug, Default)]
pub struct RunSummary {
    /// Steps done.
    pub steps: u64,
    /// Timings.
    pub timings: Timings,
    /// Neighbour-list builds during the run.
    pub builds: u64,
    /// Dangerous builds.
    pub dangerous: u64,
    /// Entries in the pair list at the end.
    pub neighbors: usize,
}

impl Simulation {
    /// Runs `options.steps` steps, reporting output through `out`; fixes with `v_NAME`
    /// arguments get their values from `vars`.
    pub fn run(
        &mut self,
        options: RunOptions,
        out: &mut dyn RunOutput,
        vars: &dyn VariableSource,
    ) -> Result<RunSummary, Diagnostic> {
        let mut timings = Timings::default();
        self.run_first_step = self.step;
        self.run_last_step = self.step + options.steps as i64;
        self.in_run = true;
        self.lost_reported = false;
        let result = self.run_inner(options, out, vars, &mut timings);
        self.in_run = false;
        result?;
        Ok(RunSummary {
            steps: options.steps,
            timings,
            builds: self.neighbor_state.builds,
            dangerous: self.neighbor_state.dangerous,
            neighbors: self
                .pair
                .as_ref()
                .and_then(|p| p.list.as_ref())
                .map_or(0, PairList::len),
        })
    }

    fn run_inner(
        &mut self,
        options: RunOptions,
        out: &mut dyn RunOutput,
        vars: &dyn VariableSource,
        timings: &mut Timings,
    ) -> Result<(), Diagnostic> {
        if self.domain.is_none() {
            return Err(Diagnostic::error("run needs the box").hint("create it with create_box"));
        }
        if options.resume && !self.neighbor_state.is_stale(&self.particles) {
            // Restarted: the fields and fixes are initialised, the forces are those stored.
            self.prepare(out)?;
            out.write(self, true, false)?;
        } else if options.pre
            || self.pair_field_missing()
            || self.neighbor_state.is_stale(&self.particles)
            || self.fixes_changed
        {
            if !options.pre && self.fixes_changed {
                out.warn(Diagnostic::warning(
                    "run pre no: fixes were defined or removed since the last run; doing the \
                     set-up they need",
                ));
            }
            self.setup(out, vars)?;
        } else {
            // `pre no` skips the force set-up but not the output set-up (thermo header and
            // line, dumps due), as in LIGGGHTS.
            out.write(self, true, false)?;
        }
        self.neighbor_state.builds = 0;
        self.neighbor_state.dangerous = 0;
        // The loop time leaves out the set-up above, as LIGGGHTS's does: its neighbour
        // build, set-up forces and first output are not timed steps (a dense deck of 1M
        // particles spends over a second there).
        let loop_started = Instant::now();
        let ahead = self.integrator_ahead();
        // What the last step's pass did of this one: its initial integration, and whether
        // it cleared the forces too.
        let mut done_ahead: Option<bool> = None;
        for k in 0..options.steps {
            self.step += 1;
            // The integrator's half done by the last step's pass is skipped, not the halves
            // of fixes that commute with it.
            let skip = done_ahead.and(ahead.map(|(fix, _)| fix));
            self.stage_without(Stages::INITIAL_INTEGRATE, false, skip, out, vars)?;
            self.stage(Stages::POST_INTEGRATE, false, out, vars)?;
            self.pre_exchange(out, vars)?;
            let t = Instant::now();
            let threads = self.particle_threads();
            match self
                .neighbor_state
                .check(&self.neighbor, &self.particles, threads)
            {
                Check::Keep => {}
                Check::Rebuild => self.reneighbor(out, false)?,
                Check::NotFinite(i) => {
                    let p = &self.particles;
                    return Err(Diagnostic::error(format!(
                        "particle {} has a non-finite position ({}, {}, {}) at step {}",
                        p.id[i], p.x[i].x, p.x[i].y, p.x[i].z, self.step
                    ))
                    .hint("the timestep is probably too large for the contact stiffness; check it with fix check/timestep/gran"));
                }
            }
            timings.neigh += t.elapsed();
            let cleared = done_ahead == Some(true);
            self.forces(false, !cleared, out, vars, timings)?;
            self.stage(Stages::POST_FORCE, false, out, vars)?;
            // A stop asked for by a signal makes this step the run's last (crate::stop).
            let stop = crate::stop::requested();
            let last = k + 1 == options.steps || stop.is_some();
            done_ahead = None;
            let mut skip = None;
            if let Some((fix, clear)) = ahead.filter(|_| !last && !out.due(self, last)) {
                if self.integrate_ahead(fix, clear, out)? {
                    done_ahead = Some(clear);
                    skip = Some(fix);
                }
            }
            self.stage_without(Stages::FINAL_INTEGRATE, false, skip, out, vars)?;
            self.stage(Stages::END_OF_STEP, false, out, vars)?;
            if out.due(self, last) {
                let t = Instant::now();
                out.write(self, false, last)?;
                timings.output += t.elapsed();
            }
            if let Some(signal) = stop {
                return Err(crate::stop::stopped(
                    signal,
                    self.step,
                    k + 1,
                    options.steps,
                ));
            }
        }
        timings.total = loop_started.elapsed();
        Ok(())
    }

    fn pair_field_missing(&self) -> bool {
        self.pair.as_ref().is_some_and(|p| p.field.is_none())
    }

    /// What `--check` does for `run`: everything the set-up would check (the box, the pair
    /// model and its material properties, every fix's initialisation, that the variables
    /// fixes read are defined), without stepping.
    pub fn check_run(
        &mut self,
        out: &mut dyn RunOutput,
        vars: &dyn VariableSource,
    ) -> Result<(), Diagnostic> {
        if self.domain.is_none() {
            return Err(Diagnostic::error("run needs the box").hint("create it with create_box"));
        }
        self.prepare(out)?;
        for fix in &self.fixes {
            for name in fix.variables_due(self.step, true) {
                vars.check(self, &name)
                    .map_err(|m| fix_error(fix.as_ref(), &m))?;
            }
        }
        Ok(())
    }

    /// Run set-up: [`Self::prepare`], neighbour build, the stability warnings, forces with
    /// the current velocities and no history update, set-up output.
    fn setup(
        &mut self,
        out: &mut dyn RunOutput,
        vars: &dyn VariableSource,
    ) -> Result<(), Diagnostic> {
        self.prepare(out)?;
        let cut = self.cut_neigh_max();
        self.sort
            .setup(self.domain.as_ref().expect("checked by run"), cut);
        self.reneighbor(out, true)?;
        for warning in self.stability_warnings() {
            out.warn(warning);
        }
        // Set-up time is not reported (see `run_inner`).
        self.forces(true, true, out, vars, &mut Timings::default())?;
        self.stage(Stages::NONE, true, out, vars)?;
        out.write(self, true, false)?;
        Ok(())
    }

    /// Builds the force fields from the current material properties and initialises the
    /// fixes.
    fn prepare(&mut self, out: &mut dyn RunOutput) -> Result<(), Diagnostic> {
        self.fixes_changed = false;
        let si = self.units == super::Units::Si;
        if let Some(pair) = self.pair.as_mut() {
            if !pair.coefficients_set {
                return Err(Diagnostic::error(
                    "pair_style gran needs 'pair_coeff * *' before a run",
                ));
            }
            let radii = self.particles.radius.iter().fold(None, |r, &x| match r {
                None => Some((x, x)),
                Some((lo, hi)) => Some((f64::min(lo, x), f64::max(hi, x))),
            });
            let mut field = contact::build_for_radii(
                &pair.spec,
                &self.global_properties,
                self.ntypes,
                si,
                radii,
            )
            .map_err(|m| Diagnostic::error(format!("pair_style gran: {m}")))?;
            for note in field.notes() {
                out.warn(Diagnostic::warning(note));
            }
            field.set_frozen_group(
                self.fixes
                    .iter()
                    .find_map(|f| f.frozen_group())
                    .unwrap_or(0),
            );
            if pair
                .list
                .as_ref()
                .is_none_or(|l| l.slots() != field.history_slots())
            {
                if self.newton_pair && !field.history_slots().is_empty() {
                    out.warn(
                        Diagnostic::warning(
                            "this contact model keeps a history per contact and 'newton' \
                             pair is on: LIGGGHTS 3.8 stops here (\"Pair granular with shear \
                             history requires newton pair off\"); wetdem computes each \
                             contact once either way",
                        )
                        .hint(
                            "add 'newton off' before the run for the deck to run in LIGGGHTS too",
                        ),
                    );
                }
                pair.list = Some(field.new_pair_list());
            }
            if let Some(list) = pair.list.as_mut() {
                list.record_touching(self.fixes.iter().any(|f| f.reads_touching_pairs()));
            }
            pair.field = Some(field);
        }
        let cut = self.cut_neigh_max();
        let mut warnings = Vec::new();
        let mut messages = Vec::new();
        let mut failure = None;
        {
            let domain = self.domain.as_ref().expect("checked by run");
            let pair = self.pair.as_ref().and_then(|p| p.field.as_deref());
            let pairs = self.pair.as_ref().and_then(|p| p.list.as_ref());
            for fix in &mut self.fixes {
                let mut ctx = StepContext {
                    particles: &mut self.particles,
                    domain,
                    properties: &self.global_properties,
                    ntypes: self.ntypes,
                    dt: self.dt,
                    step: self.step,
                    setup: true,
                    units_si: si,
                    cut_neigh_max: cut,
                    skin: self.neighbor.skin,
                    neighbor_generation: self.neighbor_state.generation,
                    pair,
                    pairs,
                    warnings: &mut warnings,
                    messages: &mut messages,
                };
                if let Err(m) = fix.init(&mut ctx) {
                    failure = Some(fix_error(fix.as_ref(), &m));
                    break;
                }
            }
        }
        for m in messages {
            out.message(&m);
        }
        for w in warnings.drain(..) {
            out.warn(w);
        }
        match failure {
            Some(f) => Err(f),
            None => Ok(()),
        }
    }

    /// The largest distance at which pairs are listed: `max(R_i + R_j) * range + skin`.
    pub fn cut_neigh_max(&self) -> f64 {
        let max_r = self.particles.radius.iter().copied().fold(0.0, f64::max);
        let range = self
            .pair
            .as_ref()
            .and_then(|p| p.field.as_ref())
            .map_or(1.0, |f| f.contact_range_factor());
        2.0 * max_r * range + self.neighbor.skin
    }

    /// Rebuilds the neighbour list: wraps periodic positions, removes (or reports) particles
    /// that left the box, shrink-wraps, sorts the particles spatially when due (always in
    /// `setup`, see [`super::sort`]), and installs the new pair list.
    fn reneighbor(&mut self, out: &mut dyn RunOutput, setup: bool) -> Result<(), Diagnostic> {
        let domain = self.domain.as_mut().expect("checked by run");
        let p = &mut self.particles;
        for i in 0..p.len() {
            domain.wrap(&mut p.x[i], &mut p.image[i]);
        }
        let lost: Vec<usize> = (0..p.len())
            .filter(|&i| !domain.contains_fixed(&p.x[i]))
            .collect();
        if !lost.is_empty() {
            let i = lost[0];
            let message = format!(
                "{} particle(s) left the box through a fixed boundary at step {}; the first is \
                 particle {} at ({}, {}, {})",
                lost.len(),
                self.step,
                p.id[i],
                p.x[i].x,
                p.x[i].y,
                p.x[i].z
            );
            match self.lost_policy {
                LostPolicy::Error => {
                    return Err(Diagnostic::error(message)
                        .hint("enlarge the box, add walls, or set 'thermo_modify lost ignore'"))
                }
                LostPolicy::Warn => out.warn(Diagnostic::warning(message)),
                LostPolicy::Default if !self.lost_reported => {
                    self.lost_reported = true;
                    out.warn(Diagnostic::warning(message).hint(
                        "later losses in this run are not reported; 'thermo_modify lost warn' reports each, 'lost ignore' none, 'lost error' stops the run",
                    ));
                }
                LostPolicy::Default | LostPolicy::Ignore => {}
            }
            let keep: Vec<bool> = (0..p.len()).map(|i| !lost.contains(&i)).collect();
            self.remove_particles(&keep);
        }
        let domain = self.domain.as_mut().expect("checked by run");
        let has_shrink = domain
            .boundary
            .iter()
            .flatten()
            .any(|b| matches!(b, Boundary::Shrink | Boundary::ShrinkMin));
        if has_shrink {
            domain.shrink_wrap(&self.particles.x);
        }
        if let Some(order) = self.sort.order(self.step, setup, &self.particles.x) {
            self.reorder_particles(&order);
        }
        let cut = self.cut_neigh_max();
        self.neighbor_state.cut_neigh_max = cut;
        let domain = self.domain.as_ref().expect("checked by run");
        if let Some(pair) = self.pair.as_mut() {
            let range = pair
                .field
                .as_ref()
                .map_or(1.0, |f| f.contact_range_factor());
            cutoff_fits(domain, cut).map_err(Diagnostic::error)?;
            let pairs = find_pairs(&self.particles, domain, &self.neighbor, range);
            if let Some(list) = pair.list.as_mut() {
                list.rebuild(pairs, &self.particles, domain);
            }
        }
        self.neighbor_state.built(&self.particles);
        Ok(())
    }

    /// Clears forces and torques with `clear` (in blocks on the threads when
    /// [`worth_threads`] says so; the integration pass of the step before may have done it),
    /// lets the pre-force fixes act, and adds the pair forces.
    fn forces(
        &mut self,
        setup: bool,
        clear: bool,
        out: &mut dyn RunOutput,
        vars: &dyn VariableSource,
        timings: &mut Timings,
    ) -> Result<(), Diagnostic> {
        let threads = self.particle_threads();
        let p = &mut self.particles;
        let zero = |f: &mut [Vec3], torque: &mut [Vec3]| {
            f.fill(Vec3::zeros());
            torque.fill(Vec3::zeros());
        };
        if !clear {
            // The integration pass of the step before zeroed them.
        } else if threads {
            let len = block_len(p.len());
            (p.f.par_chunks_mut(len), p.torque.par_chunks_mut(len))
                .into_par_iter()
                .for_each(|(f, torque)| zero(f, torque));
        } else {
            zero(&mut p.f, &mut p.torque);
        }
        self.stage(Stages::PRE_FORCE, setup, out, vars)?;
        let t = Instant::now();
        let domain = self.domain.as_ref().expect("checked by run");
        if let Some(PairStyle {
            field: Some(field),
            list: Some(list),
            ..
        }) = self.pair.as_mut()
        {
            field.compute_pairs(&mut self.particles, list, domain, self.dt, !setup);
        }
        timings.pair += t.elapsed();
        Ok(())
    }

    /// [`worth_threads`] for this step's particles and pair list.
    fn particle_threads(&self) -> bool {
        worth_threads(
            self.particles.len(),
            self.pair.as_ref().and_then(|p| p.field.as_deref()),
            self.pair.as_ref().and_then(|p| p.list.as_ref()),
        )
    }

    /// Calls every fix that acts in `stage`, in definition order; `Stages::NONE` in set-up
    /// calls every fix's `setup` instead. Before a fix's `pre_force` the variables it reads
    /// are evaluated. Warnings the fixes raise are reported; an error stops the run.
    /// Returns whether a pre_exchange fix asked for a neighbour rebuild.
    fn stage(
        &mut self,
        stage: Stages,
        setup: bool,
        out: &mut dyn RunOutput,
        vars: &dyn VariableSource,
    ) -> Result<bool, Diagnostic> {
        self.stage_without(stage, setup, None, out, vars)
    }

    /// [`Self::stage`] without fix `skip`, whose part of a step the integration pass of
    /// [`Self::integrate_ahead`] did.
    fn stage_without(
        &mut self,
        stage: Stages,
        setup: bool,
        skip: Option<usize>,
        out: &mut dyn RunOutput,
        vars: &dyn VariableSource,
    ) -> Result<bool, Diagnostic> {
        let all = setup && stage == Stages::NONE;
        let acts = |k: usize, f: &dyn super::fix::Fix| {
            Some(k) != skip && (all || f.stages().contains(stage))
        };
        if !self
            .fixes
            .iter()
            .enumerate()
            .any(|(k, f)| acts(k, f.as_ref()))
        {
            return Ok(false);
        }
        let mut said = Said::default();
        let mut reneighbor = false;
        for k in 0..self.fixes.len() {
            if !acts(k, self.fixes[k].as_ref()) {
                continue;
            }
            if stage == Stages::PRE_FORCE {
                self.evaluate_variables(k, setup, vars)?;
            }
            reneighbor |= self.call_fix(k, setup, &mut said, |fix, ctx| {
                if all {
                    fix.setup(ctx);
                } else if stage == Stages::INITIAL_INTEGRATE {
                    fix.initial_integrate(ctx);
                } else if stage == Stages::POST_INTEGRATE {
                    fix.post_integrate(ctx);
                } else if stage == Stages::PRE_FORCE {
                    fix.pre_force(ctx);
                } else if stage == Stages::PRE_EXCHANGE {
                    return fix.pre_exchange(ctx);
                } else if stage == Stages::POST_FORCE {
                    fix.post_force(ctx);
                } else if stage == Stages::FINAL_INTEGRATE {
                    fix.final_integrate(ctx);
                } else {
                    fix.end_of_step(ctx);
                }
                false
            });
        }
        said.report(out)?;
        Ok(reneighbor)
    }

    /// The fix that may do one step's final_integrate and the next one's
    /// initial_integrate in one pass ([`super::fix::Fix::final_and_next_initial_integrate`]),
    /// and whether that pass may also clear the forces: the only fix acting in both stages
    /// besides fixes whose halves commute with it
    /// ([`super::fix::Fix::commutes_with_integration`]), when no fix acts at the end of a
    /// step (nor, for clearing, between the integration and the force pass: post-integrate
    /// and pre-exchange fixes).
    fn integrator_ahead(&self) -> Option<(usize, bool)> {
        // The fixes acting in `stage`; with `integrating`, those that do not commute with
        // an integrator.
        let acting = |stage, integrating: bool| {
            self.fixes
                .iter()
                .filter(|f| f.stages().contains(stage))
                .filter(|f| !(integrating && f.commutes_with_integration()))
                .count()
        };
        if acting(Stages::INITIAL_INTEGRATE, true) != 1
            || acting(Stages::FINAL_INTEGRATE, true) != 1
            || acting(Stages::END_OF_STEP, false) > 0
        {
            return None;
        }
        let both = Stages::INITIAL_INTEGRATE | Stages::FINAL_INTEGRATE;
        let k = self
            .fixes
            .iter()
            .position(|f| f.stages().contains(both) && !f.commutes_with_integration())?;
        let clear =
            acting(Stages::POST_INTEGRATE, false) + acting(Stages::PRE_EXCHANGE, false) == 0;
        Some((k, clear))
    }

    /// Fix `k`'s final_integrate of this step and initial_integrate of the next in one
    /// pass, forces cleared with `clear`; returns whether the fix did it.
    fn integrate_ahead(
        &mut self,
        k: usize,
        clear: bool,
        out: &mut dyn RunOutput,
    ) -> Result<bool, Diagnostic> {
        let mut said = Said::default();
        let done = self.call_fix(k, false, &mut said, |fix, ctx| {
            fix.final_and_next_initial_integrate(ctx, clear)
        });
        said.report(out)?;
        Ok(done)
    }

    /// Calls `call` with fix `k` and a context of this step, collecting what it says.
    fn call_fix(
        &mut self,
        k: usize,
        setup: bool,
        said: &mut Said,
        call: impl FnOnce(&mut dyn super::fix::Fix, &mut StepContext) -> bool,
    ) -> bool {
        let mut ctx = StepContext {
            particles: &mut self.particles,
            domain: self.domain.as_ref().expect("checked by run"),
            properties: &self.global_properties,
            ntypes: self.ntypes,
            dt: self.dt,
            step: self.step,
            setup,
            units_si: self.units == super::Units::Si,
            // The cutoff of the last neighbour build: walls use it until the next one, as
            // in LIGGGHTS, and it is not rescanned from the radii at every stage.
            cut_neigh_max: self.neighbor_state.cut_neigh_max,
            skin: self.neighbor.skin,
            neighbor_generation: self.neighbor_state.generation,
            pair: self.pair.as_ref().and_then(|p| p.field.as_deref()),
            pairs: self.pair.as_ref().and_then(|p| p.list.as_ref()),
            warnings: &mut said.warnings,
            messages: &mut said.messages,
        };
        call(self.fixes[k].as_mut(), &mut ctx)
    }

    /// Evaluates the variables fix `k` reads at this step and hands it their values.
    fn evaluate_variables(
        &mut self,
        k: usize,
        setup: bool,
        vars: &dyn VariableSource,
    ) -> Result<(), Diagnostic> {
        let names = self.fixes[k].variables_due(self.step, setup);
        if names.is_empty() {
            return Ok(());
        }
        let values = names
            .iter()
            .map(|name| vars.per_particle(self, name))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|m| fix_error(self.fixes[k].as_ref(), &m))?;
        self.fixes[k].set_variables(values);
        Ok(())
    }

    /// The pre_exchange stage (insertion). Particles appended there are announced to the
    /// fixes. A fix that asks for it (an insertion step, inserting or not, as LIGGGHTS's
    /// `next_reneighbor`) forces a neighbour rebuild in the check that follows, whatever
    /// `delay`, `every` and `once` say; so does a list built for fewer particles
    /// ([`super::neighbor::NeighborState::is_stale`]).
    fn pre_exchange(
        &mut self,
        out: &mut dyn RunOutput,
        vars: &dyn VariableSource,
    ) -> Result<(), Diagnostic> {
        let before = self.particles.len();
        if self.stage(Stages::PRE_EXCHANGE, false, out, vars)? {
            self.neighbor_state.force_rebuild();
        }
        if self.particles.len() != before {
            self.particles_added();
        }
        let doomed: Vec<usize> = self.fixes.iter_mut().flat_map(|f| f.deletions()).collect();
        if !doomed.is_empty() {
            let mut keep = vec![true; self.particles.len()];
            for i in doomed {
                keep[i] = false;
            }
            self.remove_particles(&keep);
            self.neighbor_state.force_rebuild();
        }
        Ok(())
    }

    /// Removes particles (`keep[i]` false), keeping fixes' per-particle state aligned; the pair
    /// list must be rebuilt afterwards.
    pub fn remove_particles(&mut self, keep: &[bool]) {
        let order: Vec<usize> = (0..keep.len()).filter(|&i| keep[i]).collect();
        self.reorder_particles(&order);
    }

    /// Rearranges the particles so that new index k holds old index `order[k]`, and every
    /// fix's per-particle state with them ([`super::fix::Fix::reorder`]); the pair list must
    /// be rebuilt afterwards (it matches histories by ID, so they survive).
    pub fn reorder_particles(&mut self, order: &[usize]) {
        self.particles.reorder(order);
        for fix in &mut self.fixes {
            fix.reorder(order);
        }
    }
}

/// What fixes said during a stage, reported after it.
#[derive(Default)]
struct Said {
    warnings: Vec<Diagnostic>,
    messages: Vec<Message>,
}

impl Said {
    /// Prints the messages and warnings; an error among them stops the run.
    fn report(self, out: &mut dyn RunOutput) -> Result<(), Diagnostic> {
        for m in self.messages {
            out.message(&m);
        }
        for w in self.warnings {
            if w.severity == Severity::Error {
                return Err(w);
            }
            out.warn(w);
        }
        Ok(())
    }
}

/// An error a fix reported, naming the fix.
fn fix_error(fix: &dyn super::fix::Fix, message: &str) -> Diagnostic {
    Diagnostic::error(format!("fix {} ({}): {message}", fix.id(), fix.style()))
}
