//! The content of a restart snapshot as plain data: taken from the simulation
//! ([`Snapshot::capture`]), written to and read from HDF5 ([`super::writer`],
//! [`super::reader`]), checked ([`Snapshot::checksum`]) and put back
//! ([`Snapshot::apply`]). Keeping this intermediate form makes the checksum one function of
//! the data, the same for the writer and the reader.

use super::checksum::Fnv1a64;
use crate::engine::domain::{parse_boundary, Domain};
use crate::engine::fix::{FixState, StateValue};
use crate::engine::global_properties::{GlobalProperty, GlobalValue};
use crate::engine::id_map::MapStyle;
use crate::engine::particles::{Column, Particles, Vec3};
use crate::engine::sort::{SortSettings, SortState};
use crate::engine::{Simulation, Units};

/// One per-particle property column.
#[derive(Clone, Debug, PartialEq)]
pub struct ColumnData {
    /// Its name (`Temp`, `surfaceLiquidContent`, ...).
    pub name: String,
    /// Values per particle.
    pub width: usize,
    /// `width * n` values.
    pub values: Vec<f64>,
    /// What a new particle starts with.
    pub defaults: Vec<f64>,
}

/// The particles, every array in particle order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ParticleData {
    pub id: Vec<i64>,
    pub kind: Vec<i64>,
    pub mask: Vec<i64>,
    /// `3n` values each: x, v, f, omega, torque.
    pub x: Vec<f64>,
    pub v: Vec<f64>,
    pub f: Vec<f64>,
    pub omega: Vec<f64>,
    pub torque: Vec<f64>,
    pub radius: Vec<f64>,
    pub density: Vec<f64>,
    pub mass: Vec<f64>,
    /// `3n` image counters.
    pub image: Vec<i64>,
    /// The largest ID ever given.
    pub max_id: i64,
    pub columns: Vec<ColumnData>,
}

/// `neighbor`/`neigh_modify` settings and the state between builds.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct NeighborData {
    pub skin: f64,
    pub delay: i64,
    pub every: i64,
    pub check: bool,
    pub once: bool,
    /// Type pairs, flattened.
    pub exclude_types: Vec<i64>,
    /// Group bit pairs, flattened.
    pub exclude_groups: Vec<i64>,
    /// `3n` positions at the last build.
    pub x_hold: Vec<f64>,
    pub r_hold: Vec<f64>,
    pub forced: bool,
    pub ago: i64,
    pub cut_neigh_max: f64,
    pub generation: i64,
    /// Sorting bins of the run (`lo`, `inv`: 3 each, empty without bins; `n`: 3 counts).
    pub sort_lo_inv: Vec<f64>,
    pub sort_n: Vec<i64>,
    pub sort_next: i64,
}

/// One `fix property/global` value.
#[derive(Clone, Debug, PartialEq)]
pub struct PropertyData {
    pub name: String,
    pub fix_id: String,
    /// `scalar`, `vector`, `peratomtype`, `peratomtypepair` or `matrix`.
    pub style: String,
    /// N of `peratomtypepair`, the column count of `matrix`, else 0.
    pub size: i64,
    pub values: Vec<f64>,
}

/// The pair style and its contact list.
#[derive(Clone, Debug, PartialEq)]
pub struct PairData {
    /// The canonical model line (`model hertz tangential history ...`).
    pub model: String,
    pub range_factor: f64,
    /// 0 symmetric, 1 antisymmetric, per history value.
    pub slots: Vec<i64>,
    /// Owner and partner particle indices of each entry, in list order.
    pub owner: Vec<i64>,
    pub partner: Vec<i64>,
    /// `slots.len()` values per entry.
    pub history: Vec<f64>,
}

/// A fix's saved state.
#[derive(Clone, Debug, PartialEq)]
pub struct FixData {
    pub id: String,
    pub style: String,
    pub state: FixState,
}

/// Everything a snapshot holds.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    pub units: Units,
    pub dimension: i64,
    pub atom_style: String,
    pub ntypes: i64,
    pub step: i64,
    pub dt: f64,
    pub time_origin: f64,
    pub time_origin_step: i64,
    /// lo, hi, initial lo, initial hi: 12 values.
    pub box_corners: Vec<f64>,
    /// `ff pp mm`.
    pub boundary: String,
    /// `array` or `hash`.
    pub map_style: String,
    pub sort_every: i64,
    pub sort_binsize: f64,
    pub neighbor: NeighborData,
    pub particles: ParticleData,
    /// The 32 group slots ("" = free).
    pub groups: Vec<String>,
    pub properties: Vec<PropertyData>,
    pub pair: Option<PairData>,
    pub fixes: Vec<FixData>,
    /// The deck files read so far: (name, text).
    pub deck: Vec<(String, String)>,
}

fn flat(v: &[Vec3]) -> Vec<f64> {
    v.iter().flat_map(|a| [a.x, a.y, a.z]).collect()
}

fn vectors(v: &[f64]) -> Vec<Vec3> {
    v.chunks_exact(3)
        .map(|c| Vec3::new(c[0], c[1], c[2]))
        .collect()
}

impl Snapshot {
    /// The simulation's state now; `deck` are the texts read so far.
    pub fn capture(sim: &Simulation, deck: Vec<(String, String)>) -> Result<Snapshot, String> {
        let domain = sim
            .domain
            .as_ref()
            .ok_or("write_restart needs the box (create it first)")?;
        let p = &sim.particles;
        let columns = p
            .properties
            .names()
            .map(|name| {
                let c = p.properties.get(name).expect("listed");
                ColumnData {
                    name: name.to_string(),
                    width: c.width,
                    values: c.values.clone(),
                    defaults: c.defaults.clone(),
                }
            })
            .collect();
        let particles = ParticleData {
            id: p.id.clone(),
            kind: p.kind.iter().map(|&k| i64::from(k)).collect(),
            mask: p.mask.iter().map(|&m| i64::from(m)).collect(),
            x: flat(&p.x),
            v: flat(&p.v),
            f: flat(&p.f),
            omega: flat(&p.omega),
            torque: flat(&p.torque),
            radius: p.radius.clone(),
            density: p.density.clone(),
            mass: p.mass.clone(),
            image: p.image.iter().flatten().map(|&i| i64::from(i)).collect(),
            max_id: p.max_id(),
            columns,
        };
        let ns = &sim.neighbor_state;
        let (x_hold, r_hold, forced) = ns.held();
        let sort = sim.sort.state();
        let (sort_lo_inv, sort_n) = match sort.bins {
            Some((lo, inv, n)) => (
                vec![lo.x, lo.y, lo.z, inv.x, inv.y, inv.z],
                n.iter().map(|&k| k as i64).collect(),
            ),
            None => (Vec::new(), Vec::new()),
        };
        let s = &sim.neighbor;
        let neighbor = NeighborData {
            skin: s.skin,
            delay: s.delay as i64,
            every: s.every as i64,
            check: s.check,
            once: s.once,
            exclude_types: s
                .exclude_types
                .iter()
                .flat_map(|&(a, b)| [i64::from(a), i64::from(b)])
                .collect(),
            exclude_groups: s
                .exclude_groups
                .iter()
                .flat_map(|&(a, b)| [i64::from(a), i64::from(b)])
                .collect(),
            x_hold: flat(x_hold),
            r_hold: r_hold.to_vec(),
            forced,
            ago: ns.ago as i64,
            cut_neigh_max: ns.cut_neigh_max,
            generation: ns.generation as i64,
            sort_lo_inv,
            sort_n,
            sort_next: sort.next,
        };
        let properties = sim
            .global_properties
            .iter()
            .map(|(name, prop)| {
                let (style, size, values) = match &prop.value {
                    GlobalValue::Scalar(v) => ("scalar", 0, vec![*v]),
                    GlobalValue::Vector(v) => ("vector", 0, v.clone()),
                    GlobalValue::PerType(v) => ("peratomtype", 0, v.clone()),
                    GlobalValue::PerTypePair { n, values } => {
                        ("peratomtypepair", *n as i64, values.clone())
                    }
                    GlobalValue::Matrix { cols, values } => {
                        ("matrix", *cols as i64, values.clone())
                    }
                };
                PropertyData {
                    name: name.to_string(),
                    fix_id: prop.fix_id.clone(),
                    style: style.to_string(),
                    size,
                    values,
                }
            })
            .collect();
        let pair = sim.pair.as_ref().map(|pair| {
            let mut data = PairData {
                model: pair.spec.to_string(),
                range_factor: 1.0,
                slots: Vec::new(),
                owner: Vec::new(),
                partner: Vec::new(),
                history: Vec::new(),
            };
            if let Some(list) = &pair.list {
                data.range_factor = list.range_factor();
                data.slots = list
                    .slots()
                    .iter()
                    .map(|s| i64::from(*s == crate::contact::HistorySlot::Antisymmetric))
                    .collect();
                for i in 0..list.owners() {
                    for k in list.range_of(i) {
                        data.owner.push(i as i64);
                        data.partner.push(list.partner(k) as i64);
                        data.history.extend_from_slice(list.history(k));
                    }
                }
            }
            data
        });
        let fixes = sim
            .fixes
            .iter()
            .filter_map(|f| {
                f.save_state().map(|state| FixData {
                    id: f.id().to_string(),
                    style: f.style().to_string(),
                    state,
                })
            })
            .collect();
        let corners = [domain.lo, domain.hi, domain.initial_lo, domain.initial_hi];
        let (time_origin, time_origin_step) = sim.time_origin();
        Ok(Snapshot {
            units: sim.units,
            dimension: i64::from(sim.dimension),
            atom_style: sim.atom_style.clone().unwrap_or_else(|| "granular".into()),
            ntypes: sim.ntypes as i64,
            step: sim.step,
            dt: sim.dt,
            time_origin,
            time_origin_step,
            box_corners: flat(&corners),
            boundary: boundary_text(domain),
            map_style: match p.map_style() {
                MapStyle::Array => "array",
                MapStyle::Hash => "hash",
            }
            .into(),
            sort_every: sim.sort.settings.every as i64,
            sort_binsize: sim.sort.settings.binsize,
            neighbor,
            particles,
            groups: sim
                .groups
                .slots()
                .iter()
                .map(|n| n.clone().unwrap_or_default())
                .collect(),
            properties,
            pair,
            fixes,
            deck,
        })
    }

    /// FNV-1a 64 over every value, in a fixed order (the writer stores it, the reader
    /// recomputes it from what it read).
    pub fn checksum(&self) -> u64 {
        let mut h = Fnv1a64::default();
        h.text(units_name(self.units));
        h.integers(&[
            self.dimension,
            self.ntypes,
            self.step,
            self.time_origin_step,
            self.sort_every,
        ]);
        h.text(&self.atom_style);
        h.reals(&[self.dt, self.time_origin, self.sort_binsize]);
        h.reals(&self.box_corners);
        h.text(&self.boundary);
        h.text(&self.map_style);
        let n = &self.neighbor;
        h.reals(&[n.skin, n.cut_neigh_max]);
        h.integers(&[
            n.delay,
            n.every,
            i64::from(n.check),
            i64::from(n.once),
            i64::from(n.forced),
            n.ago,
            n.generation,
            n.sort_next,
        ]);
        for v in [&n.exclude_types, &n.exclude_groups, &n.sort_n] {
            h.integers(v);
        }
        for v in [&n.x_hold, &n.r_hold, &n.sort_lo_inv] {
            h.reals(v);
        }
        let p = &self.particles;
        for v in [&p.id, &p.kind, &p.mask, &p.image] {
            h.integers(v);
        }
        h.integers(&[p.max_id]);
        for v in [
            &p.x, &p.v, &p.f, &p.omega, &p.torque, &p.radius, &p.density, &p.mass,
        ] {
            h.reals(v);
        }
        for c in &p.columns {
            h.text(&c.name);
            h.integers(&[c.width as i64]);
            h.reals(&c.values);
            h.reals(&c.defaults);
        }
        for g in &self.groups {
            h.text(g);
        }
        for q in &self.properties {
            h.text(&q.name);
            h.text(&q.fix_id);
            h.text(&q.style);
            h.integers(&[q.size]);
            h.reals(&q.values);
        }
        if let Some(pair) = &self.pair {
            h.text(&pair.model);
            h.reals(&[pair.range_factor]);
            h.integers(&pair.slots);
            h.integers(&pair.owner);
            h.integers(&pair.partner);
            h.reals(&pair.history);
        }
        for fix in &self.fixes {
            h.text(&fix.id);
            h.text(&fix.style);
            h.integers(&[i64::from(fix.state.per_particle())]);
            for (key, value) in fix.state.entries() {
                h.text(key);
                match value {
                    StateValue::Reals(v) => h.reals(v),
                    StateValue::Integers(v) => h.integers(v),
                    StateValue::Text(v) => h.text(v),
                }
            }
        }
        for (name, text) in &self.deck {
            h.text(name);
            h.text(text);
        }
        h.finish()
    }

    /// Checks that the arrays fit together (lengths, indices, types), so that a file that
    /// passed the checksum but was written by a faulty writer cannot panic the engine.
    pub fn validate(&self) -> Result<(), String> {
        let p = &self.particles;
        let n = p.id.len();
        let lengths = [
            ("type", p.kind.len(), n),
            ("mask", p.mask.len(), n),
            ("x", p.x.len(), 3 * n),
            ("v", p.v.len(), 3 * n),
            ("f", p.f.len(), 3 * n),
            ("omega", p.omega.len(), 3 * n),
            ("torque", p.torque.len(), 3 * n),
            ("radius", p.radius.len(), n),
            ("density", p.density.len(), n),
            ("mass", p.mass.len(), n),
            ("image", p.image.len(), 3 * n),
            (
                "neighbor/x_hold",
                self.neighbor.x_hold.len() / 3,
                self.neighbor.r_hold.len(),
            ),
            ("box corners", self.box_corners.len(), 12),
            (
                "groups",
                self.groups.len(),
                crate::engine::groups::MAX_GROUPS,
            ),
        ];
        for (what, got, want) in lengths {
            if got != want {
                return Err(format!("{what} holds {got} values, expected {want}"));
            }
        }
        if let Some(&k) = p.kind.iter().find(|&&k| k < 1 || k > self.ntypes) {
            return Err(format!(
                "a particle has type {k}, outside 1..{}",
                self.ntypes
            ));
        }
        if p.id.iter().any(|&id| id < 1) {
            return Err("a particle ID is below 1".into());
        }
        for c in &p.columns {
            if c.width == 0 || c.values.len() != c.width * n || c.defaults.len() != c.width {
                return Err(format!("property column '{}' has the wrong size", c.name));
            }
        }
        if let Some(pair) = &self.pair {
            let k = pair.owner.len();
            let bad_index = |v: &[i64]| v.iter().any(|&i| i < 0 || i as usize >= n);
            if pair.partner.len() != k
                || pair.history.len() != k * pair.slots.len()
                || bad_index(&pair.owner)
                || bad_index(&pair.partner)
                || pair.owner.windows(2).any(|w| w[1] < w[0])
                || pair.owner.iter().zip(&pair.partner).any(|(a, b)| a == b)
            {
                return Err("the pair list does not fit the particles".into());
            }
        }
        parse_boundaries(&self.boundary)?;
        Ok(())
    }

    /// Puts the state into `sim`, which has no box yet. Fix states, the pair style and
    /// its list are not installed here: the deck defines those again ([`super::Restored`]).
    pub fn apply(&self, sim: &mut Simulation) -> Result<(), String> {
        sim.units = self.units;
        sim.dimension = self.dimension as u8;
        sim.atom_style = Some(self.atom_style.clone());
        sim.ntypes = self.ntypes as usize;
        sim.restore_time(self.step, self.dt, self.time_origin, self.time_origin_step);
        let boundary = parse_boundaries(&self.boundary)?;
        let c = vectors(&self.box_corners);
        let mut domain = Domain::new(c[2], c[3], boundary);
        domain.lo = c[0];
        domain.hi = c[1];
        sim.boundary = boundary;
        sim.domain = Some(domain);
        let d = &self.particles;
        let mut p = Particles::default();
        p.id = d.id.clone();
        p.kind = d.kind.iter().map(|&k| k as u32).collect();
        p.mask = d.mask.iter().map(|&m| m as u32).collect();
        p.x = vectors(&d.x);
        p.v = vectors(&d.v);
        p.f = vectors(&d.f);
        p.omega = vectors(&d.omega);
        p.torque = vectors(&d.torque);
        p.radius = d.radius.clone();
        p.density = d.density.clone();
        p.mass = d.mass.clone();
        p.image = d
            .image
            .chunks_exact(3)
            .map(|c| [c[0] as i32, c[1] as i32, c[2] as i32])
            .collect();
        for c in &d.columns {
            p.restore_column(
                &c.name,
                Column {
                    width: c.width,
                    values: c.values.clone(),
                    defaults: c.defaults.clone(),
                },
            );
        }
        p.set_map_style(if self.map_style == "hash" {
            MapStyle::Hash
        } else {
            MapStyle::Array
        });
        p.restore_ids(d.max_id);
        sim.particles = p;
        sim.sort.settings = SortSettings {
            every: self.sort_every as u64,
            binsize: self.sort_binsize,
        };
        let n = &self.neighbor;
        sim.sort.restore(SortState {
            bins: (n.sort_lo_inv.len() == 6 && n.sort_n.len() == 3).then(|| {
                let v = vectors(&n.sort_lo_inv);
                (
                    v[0],
                    v[1],
                    [
                        n.sort_n[0] as usize,
                        n.sort_n[1] as usize,
                        n.sort_n[2] as usize,
                    ],
                )
            }),
            next: n.sort_next,
        });
        let s = &mut sim.neighbor;
        s.skin = n.skin;
        s.delay = n.delay as u64;
        s.every = n.every as u64;
        s.check = n.check;
        s.once = n.once;
        s.exclude_types = n
            .exclude_types
            .chunks_exact(2)
            .map(|c| (c[0] as u32, c[1] as u32))
            .collect();
        s.exclude_groups = n
            .exclude_groups
            .chunks_exact(2)
            .map(|c| (c[0] as u32, c[1] as u32))
            .collect();
        let ns = &mut sim.neighbor_state;
        ns.restore_held(vectors(&n.x_hold), n.r_hold.clone(), n.forced);
        ns.ago = n.ago as u64;
        ns.cut_neigh_max = n.cut_neigh_max;
        ns.generation = n.generation as u64;
        sim.groups.restore_slots(
            self.groups
                .iter()
                .map(|g| (!g.is_empty()).then(|| g.clone()))
                .collect(),
        );
        for q in &self.properties {
            let value = match q.style.as_str() {
                "scalar" => GlobalValue::Scalar(q.values.first().copied().unwrap_or(0.0)),
                "vector" => GlobalValue::Vector(q.values.clone()),
                "peratomtype" => GlobalValue::PerType(q.values.clone()),
                "peratomtypepair" => GlobalValue::PerTypePair {
                    n: q.size as usize,
                    values: q.values.clone(),
                },
                "matrix" => GlobalValue::Matrix {
                    cols: q.size as usize,
                    values: q.values.clone(),
                },
                other => return Err(format!("global property '{}' has style '{other}'", q.name)),
            };
            sim.global_properties.set(
                &q.name,
                GlobalProperty {
                    fix_id: q.fix_id.clone(),
                    value,
                },
            );
        }
        Ok(())
    }
}

/// `si` or `cgs`.
pub fn units_name(units: Units) -> &'static str {
    match units {
        Units::Si => "si",
        Units::Cgs => "cgs",
    }
}

fn boundary_text(domain: &Domain) -> String {
    domain
        .boundary
        .iter()
        .map(|[lo, hi]| format!("{}{}", lo.letter(), hi.letter()))
        .collect::<Vec<_>>()
        .join(" ")
}

fn parse_boundaries(text: &str) -> Result<crate::engine::domain::Boundaries, String> {
    let words: Vec<&str> = text.split(' ').collect();
    if words.len() != 3 {
        return Err(format!("boundary '{text}' does not name three dimensions"));
    }
    let mut b = [[crate::engine::domain::Boundary::Periodic; 2]; 3];
    for (d, w) in words.iter().enumerate() {
        b[d] = parse_boundary(w)?;
    }
    Ok(b)
}
