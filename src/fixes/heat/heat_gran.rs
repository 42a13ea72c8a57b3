//! `fix ID group heat/gran/conduction initial_temperature T0 [contact_area overlap|
//! constant A|projection] [area_correction yes|no] [store_contact_data yes|no]`, alias
//! `heat/gran` (manual fix_heat_gran_conduction).
//!
//! Each particle has one uniform temperature `T` (K). Per step, as LIGGGHTS 3.8 does it
//! (its fix plus the `transportequation/scalar` fix it creates):
//! 1. initial_integrate: `heatFlux = 0` and `directionalHeatFlux = 0` for every particle;
//! 2. post_force (definition order among the fixes, after the pair forces): for every
//!    touching pair of the pair neighbour list (`r² < (R_i+R_j)²`) with at least one
//!    partner in the group, `Q = h_c (T_j - T_i)` ([`super::conduction`]) is added to
//!    `heatFlux_i` and subtracted from `heatFlux_j`, and `Q (x_i - x_j) / 2` is added to
//!    the `directionalHeatFlux` of both (W m); walls with a temperature add their flows in
//!    their own post_force;
//! 3. final_integrate, for the group: `T += (heatFlux + heatSource) dt / (m c_p)`
//!    (explicit Euler of `m c_p dT/dt = ΣQ + Q_source`), skipped where `|c_p| <= 1e-8`.
//!
//! Particles outside the group are adiabatic in LIGGGHTS's sense: their temperature never
//! changes, but they still exchange heat with group particles they touch (the manual's
//! wording). Run set-up computes no flux: `heatFlux` in the set-up output is what the last
//! step left (0 before the first run).
//!
//! The global scalar `f_ID` is `Σ c_p m T` (J) over **all** particles, as LIGGGHTS sums it
//! (the manual says "of the fix group").

use super::conduction::{self, PAIR_MIN_CONDUCTIVITY, WALL_AREA_CORRECTION};
use super::{
    CONTACT_AREA, CONTACT_COUNT, DIRECTIONAL_HEAT_FLUX, HEAT_FLUX, HEAT_SOURCE, TEMP,
    WALL_COEFFICIENT, WALL_TEMP,
};
use crate::contact::geometry::pair_delta;
use crate::contact::pair_list::PairList;
use crate::contact::wall::ContactArea;
use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::engine::domain::Domain;
use crate::engine::fix::{Fix, Stages, StepContext};
use crate::engine::global_properties::{GlobalProperty, GlobalValue};
use crate::engine::parallel::block_len;
use crate::engine::particles::{Particles, Vec3};
use crate::engine::Simulation;
use crate::fixes::FixHeader;
use rayon::prelude::*;
use std::ops::Range;

/// The expected form.
pub const USAGE: &str = "fix ID group heat/gran/conduction initial_temperature T0 [contact_area overlap|projection|constant A] [area_correction yes|no] [store_contact_data yes|no]";

/// Heat capacities at or below this (J/(kg K)) leave the temperature unchanged
/// (`fix_scalar_transport_equation.cpp`, `SMALL`).
const MIN_CAPACITY: f64 = 1e-8;

/// The fix.
pub struct HeatGran {
    id: String,
    style: &'static str,
    group_bit: u32,
    area: ContactArea,
    area_correction: bool,
    store_contact_data: bool,
    /// Per type pair (row-major), the material part of the transfer coefficient,
    /// [`conduction::conductivity_factor`] of the two `thermalConductivity` values
    /// (W/(m K)), or 0 if either is below [`PAIR_MIN_CONDUCTIVITY`]; made at each run's
    /// set-up.
    conductivity_factor: Vec<f64>,
    /// `thermalCapacity` per type (J/(kg K)), read at each run's set-up.
    capacity: Vec<f64>,
    /// `area_correction yes`: overlap factors per type pair (row-major).
    overlap_ratio: Vec<f64>,
    ntypes: usize,
    /// The conduction pass's buffers, one per block (reused from step to step).
    blocks: Vec<BlockScratch>,
}

/// What one touching pair (i, j) adds to particle i in the conduction pass: `Q` to
/// `heatFlux_i` (W), `Q (x_i - x_j) / 2` to `directionalHeatFlux_i` (W m), its contact
/// area to i's area (m²).
#[derive(Clone, Copy, Debug, Default)]
struct PairFlow {
    q: f64,
    half: [f64; 3],
    area: f64,
}

impl PairFlow {
    /// What the pair adds to particle j: `-Q`, the same directional flow and area
    /// (`x - Q` and `x + (-Q)` are the same floating-point operation).
    #[inline(always)]
    fn for_partner(&self) -> Self {
        PairFlow {
            q: -self.q,
            ..*self
        }
    }
}

/// `heat/gran/conduction`.
pub fn new_conduction(sim: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    new(sim, h, a, "heat/gran/conduction")
}

/// `heat/gran`, the alias (same fix). Unlike LIGGGHTS, which ignores unknown keywords
/// under this name, wetdem reports them.
pub fn new_alias(sim: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    new(sim, h, a, "heat/gran")
}

/// Parses the fix and creates the per-particle columns, so that `set ... property/atom
/// Temp` works right after it (LIGGGHTS needs a `run 0` first).
fn new(
    sim: &mut Simulation,
    h: &FixHeader,
    a: Args,
    style: &'static str,
) -> DeckResult<Box<dyn Fix>> {
    if let Some(other) = sim
        .fixes
        .iter()
        .find(|f| f.style().starts_with("heat/gran") && f.id() != h.id)
    {
        return Err(a.command.error(format!(
            "only one heat conduction fix may exist, and fix '{}' ({}) is one",
            other.id(),
            other.style()
        )));
    }
    let first = a.word(0, "keyword 'initial_temperature'")?;
    if first.as_str() != "initial_temperature" {
        return Err(first
            .error(format!(
                "expected keyword 'initial_temperature', found '{}'",
                first.text
            ))
            .expected(USAGE));
    }
    let t0 = liggghts_default_value(a.f64(1, "initial temperature T0")?);
    let mut area = ContactArea::Overlap;
    let mut area_correction = false;
    let mut store_contact_data = false;
    let mut i = 2;
    while i < a.len() {
        let keyword = a.choice(
            i,
            "keyword",
            &["contact_area", "area_correction", "store_contact_data"],
        )?;
        match keyword {
            "contact_area" => {
                let (mode, words) = ContactArea::parse(a, i)?;
                area = mode;
                i += words;
            }
            "area_correction" => {
                area_correction = a.yes_no(i + 1, "value of 'area_correction'")?;
                i += 2;
            }
            _ => {
                store_contact_data = a.yes_no(i + 1, "value of 'store_contact_data'")?;
                i += 2;
            }
        }
    }
    if area_correction && area != ContactArea::Overlap {
        let at = a
            .words
            .iter()
            .find(|w| w.as_str() == "area_correction")
            .expect("parsed above");
        return Err(at.error(
            "'area_correction yes' needs 'contact_area overlap' (it corrects the overlap)",
        ));
    }
    let p = &mut sim.particles;
    p.add_property(TEMP, 1, t0);
    p.add_property(HEAT_FLUX, 1, 0.0);
    p.add_property(HEAT_SOURCE, 1, 0.0);
    p.add_property(DIRECTIONAL_HEAT_FLUX, 3, 0.0);
    if store_contact_data {
        for name in [CONTACT_AREA, CONTACT_COUNT, WALL_COEFFICIENT, WALL_TEMP] {
            p.add_property(name, 1, 0.0);
        }
    }
    if area_correction && style == "heat/gran/conduction" {
        // Walls look for LIGGGHTS's correction table only when a fix of the full style
        // name exists (its `n_fixes_style("heat/gran/conduction")`).
        sim.global_properties.set(
            WALL_AREA_CORRECTION,
            GlobalProperty {
                fix_id: h.id.clone(),
                value: GlobalValue::Scalar(1.0),
            },
        );
    }
    Ok(Box::new(HeatGran {
        id: h.id.clone(),
        style,
        group_bit: h.group_bit,
        area,
        area_correction,
        store_contact_data,
        conductivity_factor: Vec::new(),
        capacity: Vec::new(),
        overlap_ratio: Vec::new(),
        ntypes: 0,
        blocks: Vec::new(),
    }))
}

/// The value LIGGGHTS actually starts particles with: it passes `T0` on as text twice,
/// first printed with `%f`, then with `%e`, so `T0` is rounded to 7 significant digits
/// (`300.123456789` starts as `300.1235`; measured).
fn liggghts_default_value(t0: f64) -> f64 {
    let fixed: f64 = format!("{t0:.6}").parse().unwrap_or(t0);
    format!("{fixed:.6e}").parse().unwrap_or(fixed)
}

/// The particle columns the conduction pass reads, each cut to the particle count, so that
/// the bounds check of a particle index covers all of them.
struct Columns<'a> {
    x: &'a [Vec3],
    radius: &'a [f64],
    kind: &'a [u32],
    mask: &'a [u32],
    temp: &'a [f64],
}

impl<'a> Columns<'a> {
    /// The columns of `p` (which has the fix's temperature column).
    fn new(p: &'a Particles) -> Self {
        let n = p.len();
        Columns {
            x: &p.x[..n],
            radius: &p.radius[..n],
            kind: &p.kind[..n],
            mask: &p.mask[..n],
            temp: &values(p, TEMP)[..n],
        }
    }
}

fn values<'p>(p: &'p Particles, name: &str) -> &'p [f64] {
    &p.properties.get(name).expect("created by the fix").values
}

impl HeatGran {
    /// The heat flow `Q = h_c (T_j - T_i)` into i (W) of the pair (i, j) with separation
    /// `del = x_i - x_j` (m) and its contact area (m²); None unless the pair touches
    /// (`r² < (R_i+R_j)²`) and one of them is in the group (step 2 of the module
    /// documentation).
    #[inline(always)]
    fn pair_flow(&self, c: &Columns, i: usize, j: usize, del: &Vec3) -> Option<(f64, f64)> {
        if c.mask[i] & self.group_bit == 0 && c.mask[j] & self.group_bit == 0 {
            return None;
        }
        let rsq = del.x * del.x + del.y * del.y + del.z * del.z;
        let radsum = c.radius[i] + c.radius[j];
        if rsq >= radsum * radsum {
            return None;
        }
        Some(self.touching_flow(c, i, j, rsq))
    }

    /// [`Self::pair_flow`] of a pair known to touch with one partner in the group, at
    /// `rsq = |x_i - x_j|²` (m²).
    #[inline(always)]
    fn touching_flow(&self, c: &Columns, i: usize, j: usize, rsq: f64) -> (f64, f64) {
        let (ri, rj) = (c.radius[i], c.radius[j]);
        let radsum = ri + rj;
        let tp = (c.kind[i] as usize - 1) * self.ntypes + (c.kind[j] as usize - 1);
        let mut r = rsq.sqrt();
        if self.area_correction {
            let overlap = (radsum - r) * self.overlap_ratio[tp];
            r = radsum - overlap;
        }
        let area = conduction::pair_area(self.area, ri, rj, r);
        // A factor of 0 (a poor conductor) gives h_c = 0 whatever the area.
        let factor = self.conductivity_factor[tp];
        let hc = if factor == 0.0 {
            0.0
        } else {
            factor * area.sqrt()
        };
        ((c.temp[j] - c.temp[i]) * hc, area)
    }

    /// What the touching pair (i, j) adds in the conduction pass (listed as touching by
    /// this step's pair pass, so the test of [`Self::pair_flow`] holds).
    #[inline(always)]
    fn flow(&self, domain: &Domain, c: &Columns, i: usize, j: usize) -> PairFlow {
        let del = pair_delta(domain, &c.x[i], &c.x[j]);
        let rsq = del.x * del.x + del.y * del.y + del.z * del.z;
        debug_assert!(rsq < (c.radius[i] + c.radius[j]).powi(2));
        let (q, area) = self.touching_flow(c, i, j, rsq);
        PairFlow {
            q,
            half: [del.x, del.y, del.z].map(|x| 0.5 * (q * x)),
            area,
        }
    }

    /// The touching pairs of the rows `rows` of the list in which one particle is in the
    /// group, in list order, into the front of `found`, as the step's pair force pass
    /// recorded them (the same test as [`Self::pair_flow`]); returns their number. The
    /// buffer only grows: it is not refilled with zeros each step. Branch-free: in a bed
    /// where most listed pairs are apart, a branch per pair would mostly be mispredicted.
    /// Flat over the entries when the list has its owner column (a falling bed's rows are
    /// a few entries long), else row by row.
    fn find_touching(
        &self,
        pairs: &PairList,
        mask: &[u32],
        rows: Range<usize>,
        found: &mut Vec<(u32, u32)>,
    ) -> usize {
        let touches = pairs
            .touching()
            .expect("recorded, since this fix reads touching pairs");
        let bit = self.group_bit;
        let in_group = |i: usize| mask[i] & bit != 0;
        let entries = pairs.entries_of_rows(rows.clone());
        if found.len() < entries.len() {
            found.resize(entries.len(), (0, 0));
        }
        let mut n = 0;
        let mut record = |i: u32, in_i: bool, j: u32, touch: bool| {
            // Short-circuit: when the owner is in the group (every pair for group all)
            // the partner's mask is not read.
            let take = touch & (in_i || in_group(j as usize));
            found[n] = (i, j);
            n += take as usize;
        };
        if let Some(owners) = pairs.entry_owners() {
            let flat = owners[entries.clone()]
                .iter()
                .zip(&pairs.partners()[entries.clone()])
                .zip(&touches[entries]);
            for ((&i, &j), &touch) in flat {
                record(i, in_group(i as usize), j, touch);
            }
        } else {
            for i in rows {
                let in_i = in_group(i);
                let row = pairs.partners_of(i).iter().zip(&touches[pairs.range_of(i)]);
                for (&j, &touch) in row {
                    record(i as u32, in_i, j, touch);
                }
            }
        }
        n
    }

    /// The conduction pass over the pair list (step 2 of the module documentation). When
    /// the step's pair force pass ran on several threads, its blocks of rows run here on
    /// the threads too, each adding into the particles of its span in place and keeping
    /// its contributions to earlier spans for after them ([`FluxRows`]): every particle
    /// sums the same flows in the same order as in one pass over the list, so the
    /// results do not depend on the thread count.
    fn conduct(&mut self, ctx: &mut StepContext) {
        let Some(pairs) = ctx.pairs else { return };
        let split = ctx
            .particle_threads()
            .then(|| pairs.thread_split())
            .flatten()
            .filter(|s| s.threads() > 1);
        let domain = ctx.domain;
        let p = &mut *ctx.particles;
        let mut flux = p.properties.take(HEAT_FLUX);
        let mut directional = p.properties.take(DIRECTIONAL_HEAT_FLUX);
        let mut contact = self.store_contact_data.then(|| {
            (
                p.properties.take(CONTACT_AREA),
                p.properties.take(CONTACT_COUNT),
            )
        });
        if let Some((area, count)) = contact.as_mut() {
            area.fill(0.0);
            count.fill(0.0);
        }
        let c = Columns::new(p);
        let n = p.len();
        let blocks = split.map_or(1, |s| s.threads());
        let mut scratch = std::mem::take(&mut self.blocks);
        scratch.resize_with(blocks, BlockScratch::default);
        // Cut to the particle count, as the columns of `c`, then into the blocks' spans
        // (the last block takes the rest).
        let (per_particle, _) = directional.as_chunks_mut::<3>();
        let mut rest = ColumnsMut {
            flux: &mut flux[..n],
            directed: &mut per_particle[..n],
            contact: contact.as_mut().map(|(a, k)| (&mut a[..n], &mut k[..n])),
        };
        let mut work = Vec::with_capacity(blocks);
        let mut first = 0;
        for (t, s) in scratch.iter_mut().enumerate() {
            let (rows, span) = match split {
                Some(split) => (split.rows(t), split.span(t)),
                None => (0..pairs.owners(), 0..n),
            };
            let len = if t + 1 == blocks {
                rest.flux.len()
            } else {
                span.len().min(rest.flux.len())
            };
            let (mine, others) = rest.split_at(len);
            rest = others;
            s.later.clear();
            // The spans follow each other from particle 0: `first` is `span.start`.
            let sink = FluxRows {
                first,
                columns: mine,
                later: &mut s.later,
            };
            first += len;
            work.push((rows, sink, &mut s.touching));
        }
        let block = |(rows, mut sink, found): (Range<usize>, FluxRows, &mut Vec<(u32, u32)>)| {
            let count = self.find_touching(pairs, c.mask, rows, found);
            for &(i, j) in &found[..count] {
                let flow = self.flow(domain, &c, i as usize, j as usize);
                sink.add(i as usize, &flow);
                sink.add(j as usize, &flow.for_partner());
            }
        };
        if blocks > 1 {
            work.into_par_iter().for_each(block);
        } else {
            work.into_iter().for_each(block);
        }
        let mut all = ColumnsMut {
            flux: &mut flux[..n],
            directed: &mut directional.as_chunks_mut::<3>().0[..n],
            contact: contact.as_mut().map(|(a, k)| (&mut a[..n], &mut k[..n])),
        };
        for s in &scratch {
            for (x, flow) in &s.later {
                all.add(*x as usize, flow);
            }
        }
        self.blocks = scratch;
        p.properties.put(HEAT_FLUX, flux);
        p.properties.put(DIRECTIONAL_HEAT_FLUX, directional);
        if let Some((mut areas, counts)) = contact {
            for (a, &n) in areas.iter_mut().zip(&counts) {
                if n > 0.5 {
                    *a /= n;
                }
            }
            p.properties.put(CONTACT_AREA, areas);
            p.properties.put(CONTACT_COUNT, counts);
        }
    }
}

/// One block of the temperature update: the temperatures (K) and the masks, types, masses
/// (kg), heat fluxes and sources (W) of its particles.
type HeatBlock<'a> = (
    &'a mut [f64],
    &'a [u32],
    &'a [u32],
    &'a [f64],
    &'a [f64],
    &'a [f64],
);

/// One block's buffers in the conduction pass, reused from step to step: its touching
/// pairs and the flows it leaves for particles of earlier blocks' spans.
#[derive(Debug, Default)]
struct BlockScratch {
    touching: Vec<(u32, u32)>,
    later: Vec<(u32, PairFlow)>,
}

/// The columns the conduction pass adds into, cut to some particles: the heat fluxes
/// (W), the directional fluxes (W m) and, if stored, the contact areas (m²) and counts.
struct ColumnsMut<'a> {
    flux: &'a mut [f64],
    directed: &'a mut [[f64; 3]],
    contact: Option<(&'a mut [f64], &'a mut [f64])>,
}

impl<'a> ColumnsMut<'a> {
    /// The first `len` particles and the rest.
    fn split_at(self, len: usize) -> (Self, Self) {
        let (flux, flux_rest) = self.flux.split_at_mut(len);
        let (directed, directed_rest) = self.directed.split_at_mut(len);
        let (contact, contact_rest) = match self.contact {
            Some((a, k)) => {
                let (a, a_rest) = a.split_at_mut(len);
                let (k, k_rest) = k.split_at_mut(len);
                (Some((a, k)), Some((a_rest, k_rest)))
            }
            None => (None, None),
        };
        let mine = ColumnsMut {
            flux,
            directed,
            contact,
        };
        let rest = ColumnsMut {
            flux: flux_rest,
            directed: directed_rest,
            contact: contact_rest,
        };
        (mine, rest)
    }

    /// Adds what one pair gives the particle at row `x` of these columns.
    #[inline(always)]
    fn add(&mut self, x: usize, flow: &PairFlow) {
        self.flux[x] += flow.q;
        for (d, &half) in self.directed[x].iter_mut().zip(&flow.half) {
            *d += half;
        }
        if let Some((areas, counts)) = self.contact.as_mut() {
            areas[x] += flow.area;
            counts[x] += 1.0;
        }
    }
}

/// Where a block of the conduction pass adds: in place for the particles from `first`
/// on (its span and, for the last block, those after), into `later` for the particles
/// before it, which earlier blocks add into (none in the one block of a serial pass).
struct FluxRows<'a> {
    first: usize,
    columns: ColumnsMut<'a>,
    later: &'a mut Vec<(u32, PairFlow)>,
}

impl FluxRows<'_> {
    /// Adds what one pair gives particle `x`.
    #[inline(always)]
    fn add(&mut self, x: usize, flow: &PairFlow) {
        if x >= self.first {
            self.columns.add(x - self.first, flow);
        } else {
            self.later.push((x as u32, *flow));
        }
    }
}

impl Fix for HeatGran {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        self.style
    }

    fn stages(&self) -> Stages {
        let stages = Stages::INITIAL_INTEGRATE | Stages::POST_FORCE | Stages::FINAL_INTEGRATE;
        if self.store_contact_data {
            stages | Stages::PRE_FORCE
        } else {
            stages
        }
    }

    fn init(&mut self, ctx: &mut StepContext) -> Result<(), String> {
        let Some(pair) = ctx.pair else {
            return Err("needs a granular pair style (pair_style gran ...)".into());
        };
        let needed_by = format!("fix {}", self.style);
        let props = ctx.properties;
        let n = ctx.ntypes;
        let k = props
            .per_type("thermalConductivity", n, &needed_by)
            .map_err(|e| e.to_string())?;
        if let Some(t) = k.iter().position(|&v| v < 0.0) {
            return Err(format!(
                "thermalConductivity must not be negative, found {} for type {}",
                k[t],
                t + 1
            ));
        }
        self.conductivity_factor = (0..n * n)
            .map(|tp| {
                let (ki, kj) = (k[tp / n], k[tp % n]);
                if ki < PAIR_MIN_CONDUCTIVITY || kj < PAIR_MIN_CONDUCTIVITY {
                    0.0
                } else {
                    conduction::conductivity_factor(ki, kj)
                }
            })
            .collect();
        self.capacity = props
            .per_type("thermalCapacity", n, &needed_by)
            .map_err(|e| e.to_string())?[..n]
            .to_vec();
        self.overlap_ratio = if self.area_correction {
            conduction::area_correction(props, n, pair.stress_strain_exponent(), &needed_by)?
        } else {
            Vec::new()
        };
        self.ntypes = n;
        Ok(())
    }

    fn reads_touching_pairs(&self) -> bool {
        true
    }

    /// Its halves zero the fluxes and update the temperatures from them, reading the
    /// masks, types and masses, which no integrator writes.
    fn commutes_with_integration(&self) -> bool {
        true
    }

    /// LIGGGHTS's heat fixes have no set-up action: no flux is computed before the first
    /// step of a run.
    fn setup(&mut self, _ctx: &mut StepContext) {}

    /// Both fluxes are reset for every particle, in the group or not (LIGGGHTS 3.8,
    /// measured: an adiabatic particle's directionalHeatFlux is that of the last step);
    /// in blocks on the threads when the step's per-particle loops run there.
    fn initial_integrate(&mut self, ctx: &mut StepContext) {
        let threads = ctx.particle_threads();
        let len = block_len(ctx.particles.len());
        for (name, width) in [(HEAT_FLUX, 1), (DIRECTIONAL_HEAT_FLUX, 3)] {
            let column = ctx.particles.properties.get_mut(name);
            let values = &mut column.expect("created by the fix").values;
            if threads {
                values
                    .par_chunks_mut(len * width)
                    .for_each(|block| block.fill(0.0));
            } else {
                values.fill(0.0);
            }
        }
    }

    fn pre_force(&mut self, ctx: &mut StepContext) {
        for name in [WALL_COEFFICIENT, WALL_TEMP] {
            if let Some(c) = ctx.particles.properties.get_mut(name) {
                c.values.fill(0.0);
            }
        }
    }

    fn post_force(&mut self, ctx: &mut StepContext) {
        self.conduct(ctx);
    }

    /// Step 3 of the module documentation; each particle's update is independent of the
    /// others, so it runs in blocks on the threads when the step's per-particle loops do.
    fn final_integrate(&mut self, ctx: &mut StepContext) {
        let threads = ctx.particle_threads();
        let p = &mut *ctx.particles;
        let n = p.len();
        let mut temp = p.properties.take(TEMP);
        let flux = &values(p, HEAT_FLUX)[..n];
        let source = &values(p, HEAT_SOURCE)[..n];
        let dt = ctx.dt;
        // Whether a particle's temperature is updated: in the group, with a capacity.
        let heats = |mask: u32, cp: f64| mask & self.group_bit != 0 && cp.abs() > MIN_CAPACITY;
        // Branch-free, so that the divisions of successive particles overlap; a particle
        // outside the group or without capacity keeps its temperature. Returns whether
        // some temperature of the block is not finite.
        let heat = |(temp, mask, kind, mass, flux, source): HeatBlock| {
            let columns = mask.iter().zip(kind).zip(mass).zip(flux).zip(source);
            for (t, ((((&mask, &kind), &m), &f), &s)) in temp.iter_mut().zip(columns) {
                let cp = self.capacity[kind as usize - 1];
                let heated = *t + (f + s) * dt / (m * cp);
                *t = if heats(mask, cp) { heated } else { *t };
            }
            temp.iter().any(|t| !t.is_finite())
        };
        let (mask, kind, mass) = (&p.mask[..n], &p.kind[..n], &p.mass[..n]);
        let not_finite = if threads {
            let len = block_len(n);
            (
                temp[..n].par_chunks_mut(len),
                mask.par_chunks(len),
                kind.par_chunks(len),
                mass.par_chunks(len),
                flux.par_chunks(len),
                source.par_chunks(len),
            )
                .into_par_iter()
                .map(heat)
                .reduce(|| false, |a, b| a | b)
        } else {
            heat((&mut temp[..n], mask, kind, mass, flux, source))
        };
        // Reported: the first updated temperature that is not finite (a particle outside
        // the group may hold any value the deck set).
        let trouble = not_finite.then(|| {
            (0..n).find(|&i| {
                heats(p.mask[i], self.capacity[p.kind[i] as usize - 1]) && !temp[i].is_finite()
            })
        });
        if let Some(i) = trouble.flatten() {
            ctx.warnings.push(Diagnostic::error(format!(
                "fix {} ({}): particle {} has a non-finite temperature {} at step {} \
                 (heatFlux {}, heatSource {})",
                self.id, self.style, p.id[i], temp[i], ctx.step, flux[i], source[i]
            )).hint("the timestep is too large for the conduction (explicit Euler needs dt << m c_p / h_c), or a heat source is not finite"));
        }
        p.properties.put(TEMP, temp);
    }

    fn contact_heat_flow(&self, p: &Particles, i: usize, j: usize, delta: &Vec3) -> Option<f64> {
        if self.conductivity_factor.is_empty() {
            return None;
        }
        p.properties.get(TEMP)?;
        let c = Columns::new(p);
        Some(self.pair_flow(&c, i, j, delta).map_or(0.0, |(q, _)| q))
    }

    /// `Σ c_p m T` (J) over every particle, in particle order; `None` before the first run
    /// has read the capacities.
    fn scalar(&self, particles: &Particles) -> Option<f64> {
        if self.capacity.is_empty() {
            return None;
        }
        let temp = values(particles, TEMP);
        let mut sum = 0.0;
        for ((&kind, &m), &t) in particles.kind.iter().zip(&particles.mass).zip(temp) {
            sum += self.capacity[kind as usize - 1] * m * t;
        }
        Some(sum)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn initial_temperature_is_rounded_as_liggghts_does() {
        assert_eq!(liggghts_default_value(300.0), 300.0);
        assert_eq!(liggghts_default_value(300.123456789), 300.1235);
        assert_eq!(liggghts_default_value(273.15), 273.15);
    }
}
