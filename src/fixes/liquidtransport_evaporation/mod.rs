//! `fix ID group liquidtransport/evaporation keyword value ...`: the liquid film of each
//! particle, moved between particles by the liquid bridges and evaporated by the particle's
//! heat (../shared/spec/liquidtransport_evaporation.txt with the decisions of
//! ../shared/spec/evaporation_decisions.md; docs/evaporation.md). The physics is in
//! `crate::evaporation` (pure functions); this fix gathers each particle's state, applies
//! it, and writes the outcome back.
//!
//! Per-particle columns, created when the fix is defined (the specification allows access
//! only after `run 0`; here they exist at once): surfaceLiquidContent (% of the solid
//! volume), liquidFlux and liquidSource (%/time), evaporatedMassAccumulated (mass).
//!
//! Each step:
//! 1. initial_integrate: liquidFlux cleared (the bridges fill it during the pair forces);
//! 2. end_of_step, after every fix's final_integrate (so after `fix heat/gran` has advanced
//!    the temperatures):
//!    * liquid transport: c += (q + s) dt, q the bridge flux (only with `transport yes`),
//!      s liquidSource; under variable size q is rescaled from the wet to the solid volume,
//!      q V(r) / V_s, so that the bridges' liquid volume is conserved;
//!    * spray -> particle transfer from droplet_solid particles ([`droplets`]);
//!    * evaporation of every particle of the group: the heat it received in the step,
//!      Q = (heatFlux + heatSource) dt, and its temperature before the heat fix's update,
//!      T_0 = T - Q / (m c_p) (undoing that explicit Euler step), go into
//!      `crate::evaporation::step::Evaporator::step`, whose temperature replaces T (energy
//!      closes: C (T' - T_0) + L dm = Q); under `variable_properties` mass and radius follow
//!      the liquid ([`dry_solid`]);
//!    * the liquid ledger ([`ledger`]), evaporatedMassAccumulated (reset every
//!      `coupling_interval` steps, decision 19), dried droplets marked for deletion.
//!
//! The fix group should lie within the heat fix's group: a particle outside it keeps its
//! temperature in the heat fix, and T_0 above would not undo an update that did not happen.
//!
//! Outputs: `f_ID` is the liquid mass on the particles; `f_ID[1..6]` the ledger (on
//! particles, evaporated, deleted, supplied, imbalance = `[1] + [2] + [3] - [4]`, latent heat
//! spent Σ L dm); `f_ID[6 + k]` the deleted solid volume of material k, also readable as
//! `ID.total_deleted_solid_k` in thermo.

pub mod droplets;
pub mod dry_solid;
pub mod ledger;

use self::droplets::Films;
use self::dry_solid::DrySolids;
use self::ledger::Ledger;
use super::heat::{HEAT_FLUX, HEAT_SOURCE, TEMP};
use super::FixHeader;
use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::engine::fix::{Fix, Stages, StepContext};
use crate::engine::fix_state::FixState;
use crate::engine::particles::{sphere_volume, Particles};
use crate::engine::{Report, Simulation, Units};
use crate::evaporation::config::{self, EvaporationConfig};
use crate::evaporation::film::VariableProperties;
use crate::evaporation::materials::{materials, Material};
use crate::evaporation::step::{Evaporator, ParticleState};
use crate::liquid::transport::LiquidTransport;
use crate::liquid::{
    fill_initial, EVAPORATION_STYLE, INITIAL_CONTENT, LIQUID_CONTENT, LIQUID_FLUX, LIQUID_SOURCE,
    TRANSFER_FIX_ID,
};

/// The expected form.
pub const USAGE: &str = config::USAGE;

/// Liquid mass evaporated per particle since the start of the run or of the current
/// coupling interval (mass units).
pub const EVAPORATED: &str = "evaporatedMassAccumulated";

/// The ledger's named values, in the order of the fix's vector.
const LEDGER_NAMES: [&str; 6] = [
    "liquid_on_particles",
    "liquid_evaporated",
    "liquid_deleted",
    "liquid_supplied",
    "liquid_imbalance",
    "latent_heat",
];

/// The fix.
pub struct LiquidEvaporation {
    id: String,
    group_bit: u32,
    config: EvaporationConfig,
    /// The step for particles of ordinary materials.
    evaporator: Evaporator,
    /// The step for droplet_solid particles (mass and size follow the liquid).
    droplet_evaporator: Evaporator,
    /// surfaceLiquidContentInitial, once known.
    initial: Option<f64>,
    /// Read at each run's set-up, index 0 = type 1.
    materials: Vec<Material>,
    /// thermalCapacity per type.
    capacity: Vec<f64>,
    /// droplet_solid flag per type.
    droplet: Vec<bool>,
    ledger: Ledger,
    /// Deleted solid volume per material (length^3).
    deleted_solid: Vec<f64>,
    /// Dried droplets to delete at the next pre_exchange.
    doomed: Vec<usize>,
    /// Particles were added since the last step.
    fresh: bool,
    /// Whether the first run has booked the initial liquid.
    started: bool,
    /// The Gunn range warning was given.
    warned_gunn: bool,
}

/// Parses the fix, creates its columns and takes over the liquid transport from the
/// implicit `liquidtransfer` fix of a liquid-bridge model.
pub fn new(sim: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    if let Some(other) = sim
        .fixes
        .iter()
        .find(|f| f.style() == EVAPORATION_STYLE && f.id() != h.id)
    {
        return Err(a
            .words
            .first()
            .map_or_else(
                || Diagnostic::error("only one fix liquidtransport/evaporation may be defined"),
                |w| w.error("only one fix liquidtransport/evaporation may be defined"),
            )
            .hint(format!(
                "fix {} already owns the liquid; remove it with 'unfix {}'",
                other.id(),
                other.id()
            )));
    }
    let (config, warnings) = config::parse(sim, a)?;
    sim.reports
        .extend(warnings.into_iter().map(Report::Warning));
    let initial = sim
        .global_properties
        .scalar(INITIAL_CONTENT, "fix liquidtransport/evaporation")
        .ok();
    let existed = sim.particles.properties.get(LIQUID_CONTENT).is_some();
    LiquidTransport::create_columns(&mut sim.particles, initial.unwrap_or(0.0));
    if let (true, Some(c0)) = (existed, initial) {
        // A liquid-bridge pair style defined before surfaceLiquidContentInitial created the
        // column without it; its implicit transport fix (replaced below) would have filled
        // it at the first run.
        let column = sim
            .particles
            .properties
            .get_mut(LIQUID_CONTENT)
            .expect("created");
        if column.defaults != [c0] {
            if column.values.iter().any(|&c| c != 0.0) {
                sim.reports
                    .push(Report::Warning(Diagnostic::warning(format!(
                        "surfaceLiquidContent values set before {INITIAL_CONTENT} was known are \
                     replaced by {INITIAL_CONTENT} = {c0}"
                    ))));
            }
            column.values.fill(c0);
            column.defaults.fill(c0);
        }
    }
    sim.particles.add_property(EVAPORATED, 1, 0.0);
    sim.fixes
        .retain(|f| !(f.id() == TRANSFER_FIX_ID && f.style() == "transportequation/scalar"));
    let evaporator = config.evaporator();
    let droplet_evaporator = Evaporator {
        variable: VariableProperties {
            mass: true,
            size: true,
        },
        ..evaporator
    };
    Ok(Box::new(LiquidEvaporation {
        id: h.id.clone(),
        group_bit: h.group_bit,
        config,
        evaporator,
        droplet_evaporator,
        initial,
        materials: Vec::new(),
        capacity: Vec::new(),
        droplet: Vec::new(),
        ledger: Ledger::default(),
        deleted_solid: Vec::new(),
        doomed: Vec::new(),
        fresh: false,
        started: false,
        warned_gunn: false,
    }))
}

/// The liquid mass on each particle, rho_l V_s c / 100, V_s its dry solid volume.
fn liquid_masses(p: &Particles, density: f64) -> Vec<f64> {
    let Some(content) = p.properties.get(LIQUID_CONTENT) else {
        return vec![0.0; p.len()];
    };
    let solid_radius = p.properties.get(dry_solid::SOLID_RADIUS);
    (0..p.len())
        .map(|i| {
            let r = solid_radius
                .map(|c| c.values[i])
                .filter(|r| !r.is_nan())
                .unwrap_or(p.radius[i]);
            density * sphere_volume(r) * content.values[i] / 100.0
        })
        .collect()
}

impl LiquidEvaporation {
    /// Whether mass or radius follow the liquid for some particles.
    fn variable(&self) -> bool {
        let v = self.config.variable;
        v.mass || v.size || self.droplet.iter().any(|&d| d)
    }

    /// The evaporator of a particle of type index `t`.
    fn evaporator_of(&self, t: usize) -> &Evaporator {
        if self.droplet[t] {
            &self.droplet_evaporator
        } else {
            &self.evaporator
        }
    }

    /// Sets the mass and radius of every particle that follows its liquid.
    fn wet_all(&self, p: &mut Particles) {
        let solids = DrySolids::take(p);
        if solids.exist() {
            let content = &p.properties.get(LIQUID_CONTENT).expect("created").values;
            let wet: Vec<(f64, f64)> = (0..p.len())
                .map(|i| {
                    let e = self.evaporator_of(p.kind[i] as usize - 1);
                    let s = solids.get(p, i);
                    s.wet(
                        s.liquid_mass(content[i], e.liquid_density),
                        e.liquid_density,
                        e.variable,
                    )
                })
                .collect();
            for (i, (m, r)) in wet.into_iter().enumerate() {
                dry_solid::set_wet(p, i, m, r);
            }
        }
        solids.put_back(p);
    }

    /// Liquid transport, c += (q + s) dt (module doc), with sources and clamped negative
    /// contents booked as supplied liquid. Returns the particles whose content went
    /// negative (clamped to zero).
    fn transport(&mut self, p: &mut Particles, films: &mut Films, dt: f64) -> Vec<usize> {
        let flux = &p.properties.get(LIQUID_FLUX).expect("created").values;
        let source = &p.properties.get(LIQUID_SOURCE).expect("created").values;
        let rescale = p.properties.get(dry_solid::SOLID_RADIUS).is_some();
        let mut negative = Vec::new();
        for i in 0..p.len() {
            let q = match (self.config.transport, rescale) {
                (false, _) => 0.0,
                (true, false) => flux[i],
                (true, true) => flux[i] * sphere_volume(p.radius[i]) / films.volume[i],
            };
            let c = &mut films.content[i];
            *c += (q + source[i]) * dt;
            let per_content = films.density * films.volume[i] / 100.0;
            self.ledger.supplied += source[i] * dt * per_content;
            if *c < 0.0 {
                self.ledger.supplied -= *c * per_content;
                *c = 0.0;
                negative.push(i);
            }
            films.liquid[i] = *c * per_content;
        }
        negative
    }

    /// Evaporation of the group's particles (module doc). Returns the first particle with a
    /// non-finite temperature, if any.
    fn evaporate(
        &mut self,
        ctx: &mut StepContext,
        films: &mut Films,
        solids: &DrySolids,
    ) -> Option<usize> {
        let p = &mut *ctx.particles;
        let dt = ctx.dt;
        let mut temp = p.properties.take(TEMP);
        let mut accumulated = p.properties.take(EVAPORATED);
        if let Some(n) = self.config.coupling_interval {
            if (ctx.step - 1).rem_euclid(n as i64) == 0 {
                accumulated.fill(0.0);
            }
        }
        let flux = &p.properties.get(HEAT_FLUX).expect("checked at init").values;
        let source = &p
            .properties
            .get(HEAT_SOURCE)
            .expect("checked at init")
            .values;
        let mut wet = Vec::new();
        let mut trouble = None;
        for i in 0..p.len() {
            if p.mask[i] & self.group_bit == 0 {
                continue;
            }
            let t = p.kind[i] as usize - 1;
            let cp = self.capacity[t];
            let heat = (flux[i] + source[i]) * dt;
            let state = ParticleState {
                solid: solids.get(p, i),
                heat_capacity: cp,
                temperature: temp[i] - heat / (p.mass[i] * cp),
                liquid_content: films.content[i],
                heat,
                speed: p.v[i].norm(),
            };
            let material = &self.materials[t];
            let out = self.evaporator_of(t).step(material, &state, dt);
            if let (Some(w), false) = (&out.warning, self.warned_gunn) {
                self.warned_gunn = true;
                ctx.warnings.push(Diagnostic::warning(format!(
                    "fix {} (liquidtransport/evaporation): particle {} at step {}: {w}",
                    self.id, p.id[i], ctx.step
                )));
            }
            temp[i] = out.temperature;
            if !out.temperature.is_finite() && trouble.is_none() {
                trouble = Some(i);
            }
            films.content[i] = out.liquid_content;
            films.liquid[i] = out.liquid_content * films.density * films.volume[i] / 100.0;
            if out.evaporated > 0.0 {
                accumulated[i] += out.evaporated;
                self.ledger.evaporated += out.evaporated;
                self.ledger.latent_heat += material.latent_heat * out.evaporated;
            }
            if solids.exist() {
                wet.push((i, out.mass, out.radius));
            }
        }
        p.properties.put(TEMP, temp);
        p.properties.put(EVAPORATED, accumulated);
        for (i, m, r) in wet {
            dry_solid::set_wet(p, i, m, r);
        }
        trouble
    }

    /// Marks the droplets without liquid for deletion and books their solid volume.
    fn mark_dry_droplets(&mut self, p: &Particles, films: &Films) {
        if !self.droplet.contains(&true) {
            return;
        }
        for i in 0..p.len() {
            let t = p.kind[i] as usize - 1;
            if self.droplet[t] && films.content[i] <= 0.0 && !self.doomed.contains(&i) {
                self.doomed.push(i);
                self.deleted_solid[t] += films.volume[i];
            }
        }
    }

    fn negative_warning(&self, p: &Particles, negative: &[usize], step: i64) -> Diagnostic {
        let i = negative[0];
        let others = match negative.len() {
            1 => String::new(),
            n => format!(" (and {} other particle(s))", n - 1),
        };
        Diagnostic::warning(format!(
            "fix {}: particle {} would have a negative surfaceLiquidContent at step {step}{others}; \
             it is set to zero and the missing liquid is booked as supplied",
            self.id, p.id[i]
        ))
        .hint("more liquid left the particle than it carried: check liquidSource and the time step")
    }
}

impl Fix for LiquidEvaporation {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        EVAPORATION_STYLE
    }

    fn stages(&self) -> Stages {
        Stages::INITIAL_INTEGRATE | Stages::END_OF_STEP
    }

    /// Reads the materials and heat capacities, fills the initial content if it was not
    /// known at definition, creates the dry-solid columns where mass or size follow the
    /// liquid, and books the initial liquid at the first run.
    fn init(&mut self, ctx: &mut StepContext) -> Result<(), String> {
        let p = &ctx.particles.properties;
        if p.get(TEMP).is_none() || p.get(HEAT_FLUX).is_none() || p.get(HEAT_SOURCE).is_none() {
            return Err(
                "needs particle temperatures and heat flows: define fix heat/gran/conduction \
                 (or heat/gran) before the first run"
                    .into(),
            );
        }
        let n = ctx.ntypes;
        let units = if ctx.units_si { Units::Si } else { Units::Cgs };
        self.materials = materials(ctx.properties, n, units)?;
        let capacity = ctx
            .properties
            .per_type("thermalCapacity", n, "fix liquidtransport/evaporation")
            .map_err(|e| e.to_string())?;
        if let Some(t) = capacity[..n].iter().position(|&c| c.is_nan() || c <= 0.0) {
            return Err(format!(
                "evaporation needs a positive thermalCapacity for every material, found {} for material {}",
                capacity[t],
                t + 1
            ));
        }
        self.capacity = capacity[..n].to_vec();
        self.droplet = droplets::droplet_materials(ctx.properties, n)?;
        self.deleted_solid.resize(n, 0.0);
        if self.initial.is_none() {
            self.initial = Some(fill_initial(ctx, "fix liquidtransport/evaporation")?);
        }
        if self.variable() {
            dry_solid::create(ctx.particles);
        }
        if !self.started {
            // Later runs leave mass and radius as the last step set them (a `set` of the
            // content between runs reaches them at the next step), so that a run continued
            // from a restart file sees exactly the uninterrupted run's particles.
            if self.variable() {
                self.wet_all(ctx.particles);
            }
            self.ledger
                .book(liquid_masses(ctx.particles, self.evaporator.liquid_density));
            self.started = true;
        }
        Ok(())
    }

    fn initial_integrate(&mut self, ctx: &mut StepContext) {
        if let Some(c) = ctx.particles.properties.get_mut(LIQUID_FLUX) {
            c.values.fill(0.0);
        }
    }

    fn end_of_step(&mut self, ctx: &mut StepContext) {
        if self.fresh {
            dry_solid::adopt(ctx.particles);
            self.fresh = false;
        }
        let density = self.evaporator.liquid_density;
        self.ledger.book(liquid_masses(ctx.particles, density));
        let p = &mut *ctx.particles;
        let solids = DrySolids::take(p);
        let mut films = Films {
            content: p.properties.take(LIQUID_CONTENT),
            liquid: vec![0.0; p.len()],
            volume: (0..p.len()).map(|i| solids.get(p, i).volume()).collect(),
            density,
        };
        let negative = self.transport(p, &mut films, ctx.dt);
        if !negative.is_empty() {
            ctx.warnings
                .push(self.negative_warning(p, &negative, ctx.step));
        }
        if let Some(pairs) = ctx.pairs.filter(|_| self.droplet.contains(&true)) {
            droplets::spray_transfer(p, pairs, ctx.domain, &self.droplet, &mut films);
        }
        let trouble = self.evaporate(ctx, &mut films, &solids);
        let p = &mut *ctx.particles;
        solids.put_back(p);
        self.mark_dry_droplets(p, &films);
        self.ledger.settle(films.liquid);
        p.properties.put(LIQUID_CONTENT, films.content);
        if let Some(i) = trouble {
            ctx.warnings.push(
                Diagnostic::error(format!(
                    "fix {} (liquidtransport/evaporation): particle {} has a non-finite \
                     temperature at step {}",
                    self.id, p.id[i], ctx.step
                ))
                .hint("check the heat sources, thermalCapacity and the time step"),
            );
        }
    }

    fn deletions(&mut self) -> Vec<usize> {
        std::mem::take(&mut self.doomed)
    }

    fn scalar(&self, particles: &Particles) -> Option<f64> {
        Some(
            liquid_masses(particles, self.evaporator.liquid_density)
                .iter()
                .fold(0.0, |a, b| a + b),
        )
    }

    fn vector(&self, particles: &Particles, index: usize) -> Option<f64> {
        let on = || {
            liquid_masses(particles, self.evaporator.liquid_density)
                .iter()
                .fold(0.0, |a, b| a + b)
        };
        let l = &self.ledger;
        let supplied = if self.started { l.supplied } else { on() };
        match index {
            1 => Some(on()),
            2 => Some(l.evaporated),
            3 => Some(l.deleted),
            4 => Some(supplied),
            5 => Some(on() + l.evaporated + l.deleted - supplied),
            6 => Some(l.latent_heat),
            k => self.deleted_solid.get(k.checked_sub(7)?).copied(),
        }
    }

    fn named_value(&self, particles: &Particles, name: &str) -> Option<f64> {
        if let Some(k) = name.strip_prefix("total_deleted_solid_") {
            let k: usize = k.parse().ok()?;
            return self.deleted_solid.get(k.checked_sub(1)?).copied();
        }
        let k = LEDGER_NAMES.iter().position(|&n| n == name)?;
        self.vector(particles, k + 1)
    }

    /// The ledger (with each particle's booked liquid), the deleted solids, the droplets
    /// waiting for deletion and the flags; the per-particle columns (content, fluxes,
    /// evaporatedMassAccumulated, solidMass, solidRadius) are stored with the particles.
    fn save_state(&self) -> Option<FixState> {
        let mut s = FixState::new().with_per_particle(true);
        s.put_reals("initial", self.initial.into_iter().collect());
        let l = &self.ledger;
        s.put_reals(
            "ledger",
            vec![l.supplied, l.evaporated, l.deleted, l.latent_heat],
        );
        s.put_reals("held", l.held.clone());
        s.put_reals("deleted_solid", self.deleted_solid.clone());
        s.put_integers("doomed", self.doomed.iter().map(|&i| i as i64).collect());
        s.put_integers(
            "flags",
            vec![
                i64::from(self.fresh),
                i64::from(self.started),
                i64::from(self.warned_gunn),
            ],
        );
        Some(s)
    }

    fn restore_state(&mut self, s: &FixState) -> Result<(), String> {
        self.initial = s.reals("initial")?.first().copied();
        let [supplied, evaporated, deleted, latent_heat] = *s.reals("ledger")? else {
            return Err("state entry 'ledger' must hold 4 values".into());
        };
        self.ledger = Ledger {
            supplied,
            evaporated,
            deleted,
            latent_heat,
            held: s.reals("held")?.to_vec(),
        };
        self.deleted_solid = s.reals("deleted_solid")?.to_vec();
        self.doomed = s.integers("doomed")?.iter().map(|&i| i as usize).collect();
        let [fresh, started, warned] = *s.integers("flags")? else {
            return Err("state entry 'flags' must hold 3 values".into());
        };
        (self.fresh, self.started, self.warned_gunn) = (fresh != 0, started != 0, warned != 0);
        Ok(())
    }

    fn reorder(&mut self, order: &[usize]) {
        self.ledger.reorder(order);
        if !self.doomed.is_empty() {
            self.doomed = (0..order.len())
                .filter(|&k| self.doomed.contains(&order[k]))
                .collect();
        }
    }

    fn grow(&mut self, n: usize) {
        self.ledger.grow(n);
        self.fresh = true;
    }
}
