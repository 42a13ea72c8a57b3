//! The per-contact evaluation and the pair and wall force loops
//! (docs/dev/liggghts-behaviour.md section 0; LIGGGHTS `pair_gran_base.h`,
//! `fix_wall_gran.cpp`, `fix_wall_gran_base.h`).
//!
//! [`Kernel<N, T, R, C>`] composes one normal, tangential, rolling and cohesion model; each
//! deck's combination is one monomorphised kernel, selected once by [`super::build`], so
//! the contact loop has no dynamic dispatch.

use super::cohesion::CohesionModel;
use super::normal::NormalModel;
use super::pair_list::PairList;
use super::record::{Contact, Forces, WALL};
use super::rolling::RollingModel;
use super::spec::ModelSpec;
use super::surface;
use super::tangential::TangentialModel;
use super::wall::{PrimitiveWall, WallHistory};
use super::{ForceField, HistorySlot, PairContact};
use rayon::prelude::*;

/// Lists shorter than this run the serial loop: below it, spreading the work over threads
/// costs more than it saves.
const PARALLEL_MIN_PAIRS: usize = 2048;
use crate::engine::domain::Domain;
use crate::engine::particles::{Particles, Vec3};

/// Time step and history mode of one force pass.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// Time step (s).
    pub dt: f64,
    /// Whether histories are updated: false for the `run` setup force (LIGGGHTS
    /// `shearupdate = 0`, doc 7.3), true inside a run.
    pub update: bool,
}

/// `d = x_i - x_j` as LIGGGHTS computes it against a ghost image: in a periodic dimension
/// where the minimum image is another image of j, `d_k = x_i,k - (x_j,k ± L_k)` (the ghost
/// coordinate is `x_j + L` rounded first, as LAMMPS's border communication does); otherwise
/// the plain difference (m).
#[inline]
pub fn pair_delta(domain: &Domain, xi: &Vec3, xj: &Vec3) -> Vec3 {
    let mut d = Vec3::new(xi.x - xj.x, xi.y - xj.y, xi.z - xj.z);
    if !(domain.periodic(0) || domain.periodic(1) || domain.periodic(2)) {
        return d;
    }
    let wrapped = domain.minimum_image(d);
    let l = domain.lengths();
    for k in 0..3 {
        if wrapped[k] != d[k] {
            let shift = if wrapped[k] < d[k] { l[k] } else { -l[k] };
            d[k] = xi[k] - (xj[k] + shift);
        }
    }
    d
}

/// One combination of sub-models. The history block of a contact is laid out
/// `[normal | cohesion | tangential | rolling]`.
#[derive(Clone, Debug)]
pub struct Kernel<N, T, R, C> {
    /// The normal model.
    pub normal: N,
    /// The tangential model.
    pub tangential: T,
    /// The rolling-friction model.
    pub rolling: R,
    /// The cohesion model.
    pub cohesion: C,
    spec: ModelSpec,
    ntypes: usize,
    slots: Vec<HistorySlot>,
    range_factor: f64,
    /// Group bit of the `fix freeze` particles (0: none), see [`ForceField::set_frozen_group`].
    frozen_bit: u32,
}

impl<N, T, R, C> Kernel<N, T, R, C>
where
    N: NormalModel,
    T: TangentialModel,
    R: RollingModel,
    C: CohesionModel,
{
    /// Composes the models for a simulation with `ntypes` atom types.
    pub fn new(
        spec: ModelSpec,
        ntypes: usize,
        normal: N,
        tangential: T,
        rolling: R,
        cohesion: C,
    ) -> Self {
        let slots = [N::HISTORY, C::HISTORY, T::HISTORY, R::HISTORY].concat();
        let range_factor = cohesion.range_factor().max(1.0);
        Kernel {
            normal,
            tangential,
            rolling,
            cohesion,
            spec,
            ntypes,
            slots,
            range_factor,
            frozen_bit: 0,
        }
    }

    /// The pair loop on several threads, bitwise identical to the serial loop: every entry's
    /// contact is evaluated independently (each owns its history slice), then each
    /// particle sums its contributions in increasing entry order, the order in which the
    /// serial loop adds them.
    fn compute_pairs_parallel(
        &self,
        p: &mut Particles,
        pairs: &mut PairList,
        domain: &Domain,
        step: Step,
    ) {
        let parts = pairs.parallel_parts();
        let (owner, partners) = (parts.owner, parts.partners);
        let h = parts.history_len;
        let particles: &Particles = p;
        let evaluate = |k: usize, hist: &mut [f64]| {
            let (i, j) = (owner[k], partners[k]);
            let delta = pair_delta(domain, &particles.x[i], &particles.x[j]);
            let mut scratch = C::Scratch::default();
            self.pair(particles, i, j, delta, hist, &mut scratch, step)
        };
        let forces = parts.forces;
        if h > 0 {
            parts
                .history
                .par_chunks_mut(h)
                .enumerate()
                .map(|(k, hist)| evaluate(k, hist))
                .collect_into_vec(forces);
        } else {
            (0..owner.len())
                .into_par_iter()
                .map(|k| evaluate(k, &mut []))
                .collect_into_vec(forces);
        }
        let forces = &*forces;
        let (offsets, incidence) = (parts.incidence_offsets, parts.incidence);
        p.f.par_iter_mut()
            .zip(p.torque.par_iter_mut())
            .enumerate()
            .for_each(|(a, (f, t))| {
                for &e in &incidence[offsets[a]..offsets[a + 1]] {
                    if let Some(acc) = &forces[e / 2] {
                        if e % 2 == 0 {
                            *f += acc.fi;
                            *t += acc.ti;
                        } else {
                            *f += acc.fj;
                            *t += acc.tj;
                        }
                    }
                }
            });
    }

    #[inline]
    fn split(history: &mut [f64]) -> (&mut [f64], &mut [f64], &mut [f64], &mut [f64]) {
        let (hn, rest) = history.split_at_mut(N::HISTORY.len());
        let (hc, rest) = rest.split_at_mut(C::HISTORY.len());
        let (ht, hr) = rest.split_at_mut(T::HISTORY.len());
        (hn, hc, ht, hr)
    }

    /// Evaluates a touching contact whose record holds the surface-model data, in the order
    /// of doc 0: normal (then `F_i += Fn n`), cohesion, tangential, rolling.
    #[inline]
    pub fn touching(
        &self,
        c: &mut Contact,
        history: &mut [f64],
        scratch: &mut C::Scratch,
    ) -> Forces {
        let (hn, hc, ht, hr) = Self::split(history);
        let mut acc = Forces::default();
        self.normal.touching(c, hn);
        acc.add_normal(c, c.fn_);
        self.cohesion.touching(c, hc, scratch, &mut acc);
        self.tangential.touching(c, ht, &mut acc);
        self.rolling.touching(c, hr, &mut acc);
        acc
    }

    /// A contact within the interaction range but not touching: the `surfacesClose` hooks
    /// (normal, cohesion, tangential, rolling). Returns the forces if the cohesion model
    /// produced any.
    #[inline]
    pub fn close(
        &self,
        c: &mut Contact,
        history: &mut [f64],
        scratch: &mut C::Scratch,
    ) -> Option<Forces> {
        let (hn, hc, ht, hr) = Self::split(history);
        self.normal.close(hn);
        let mut acc = Forces::default();
        let has_force = self.cohesion.close(c, hc, scratch, &mut acc);
        self.tangential.close(ht);
        self.rolling.close(hr);
        has_force.then_some(acc)
    }

    /// `m* = m_i m_j / (m_i + m_j)`; a frozen partner counts as infinitely heavy, so
    /// `m* = m_j` if i is frozen and `m* = m_i` if j is (fix_freeze.html: the granular pair
    /// styles compute interactions with frozen particles "as if the frozen particle has
    /// infinite mass"; LIGGGHTS 3.8 checked with a ball hitting a frozen one, which rebounds
    /// with the requested restitution coefficient).
    #[inline]
    fn effective_mass(&self, p: &Particles, i: usize, j: usize) -> f64 {
        let (mi, mj) = (p.mass[i], p.mass[j]);
        if p.mask[j] & self.frozen_bit != 0 {
            mi
        } else if p.mask[i] & self.frozen_bit != 0 {
            mj
        } else {
            mi * mj / (mi + mj)
        }
    }

    /// One pair (i, j) with separation `delta = x_i - x_j` (see [`pair_delta`]): contact iff
    /// `r² < (R_i+R_j)²` (strict, doc 1.4), near iff `r² < ((f² (R_i+R_j)) (R_i+R_j))` with
    /// the range factor f > 1. Returns the force/torque increments, `None` if none.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn pair(
        &self,
        p: &Particles,
        i: usize,
        j: usize,
        delta: Vec3,
        history: &mut [f64],
        scratch: &mut C::Scratch,
        step: Step,
    ) -> Option<Forces> {
        let rsq = delta.x * delta.x + delta.y * delta.y + delta.z * delta.z;
        let radi = p.radius[i];
        let radj = p.radius[j];
        let radsum = radi + radj;
        let touching = rsq < radsum * radsum;
        if !touching {
            let f = self.range_factor;
            if !(f > 1.0 && rsq < f * f * radsum * radsum) {
                return None;
            }
        }
        let r = rsq.sqrt();
        let rinv = 1.0 / r;
        let mi = p.mass[i];
        let mj = p.mass[j];
        let itype = p.kind[i] as usize - 1;
        let jtype = p.kind[j] as usize - 1;
        let mut c = Contact {
            i,
            j,
            is_wall: false,
            itype,
            jtype,
            tp: itype * self.ntypes + jtype,
            update: step.update,
            dt: step.dt,
            delta,
            rsq,
            r,
            rinv,
            radi,
            radj,
            radsum,
            reff: radi * radj / (radi + radj),
            meff: self.effective_mass(p, i, j),
            mi,
            mj,
            omega_i: p.omega[i],
            omega_j: p.omega[j],
            ..Contact::default()
        };
        surface::pair_kinematics(&mut c, &p.v[i], &p.v[j]);
        if touching {
            Some(self.touching(&mut c, history, scratch))
        } else {
            self.close(&mut c, history, scratch)
        }
    }

    /// One particle against a primitive wall whose resolver gave `gap` and Δ = `to_wall`
    /// (doc 1.4): the record gets `δ_w = -gap`, `d = -Δ`, `R* = R_i`, `m* = m_i`, the wall
    /// velocity at the particle and the wall's material type.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn wall(
        &self,
        p: &Particles,
        i: usize,
        wall: &PrimitiveWall,
        gap: f64,
        to_wall: Vec3,
        history: &mut [f64],
        scratch: &mut C::Scratch,
        step: Step,
    ) -> Option<Forces> {
        let radi = p.radius[i];
        let itype = p.kind[i] as usize - 1;
        let jtype = wall.wall_type as usize - 1;
        let mi = p.mass[i];
        let mut c = Contact {
            i,
            j: WALL,
            is_wall: true,
            itype,
            jtype,
            tp: itype * self.ntypes + jtype,
            update: step.update,
            dt: step.dt,
            delta: -to_wall,
            radi,
            radj: 0.0,
            radsum: radi,
            reff: radi,
            meff: mi,
            mi,
            mj: 0.0,
            omega_i: p.omega[i],
            omega_j: Vec3::zeros(),
            ..Contact::default()
        };
        let v_wall = wall.velocity_at(&p.x[i]);
        surface::wall_kinematics(&mut c, -gap, &p.v[i], &v_wall);
        if gap <= 0.0 {
            Some(self.touching(&mut c, history, scratch))
        } else {
            self.close(&mut c, history, scratch)
        }
    }

    fn check_types(&self, p: &Particles) {
        if let Some(i) = p
            .kind
            .iter()
            .position(|&k| k == 0 || k as usize > self.ntypes)
        {
            self.check_types_failed(p, i);
        }
    }

    fn check_types_failed(&self, p: &Particles, i: usize) -> ! {
        panic!(
            "particle {} has atom type {} but the contact model was built for {} types",
            p.id[i], p.kind[i], self.ntypes
        );
    }
}

impl<N, T, R, C> ForceField for Kernel<N, T, R, C>
where
    N: NormalModel,
    T: TangentialModel,
    R: RollingModel,
    C: CohesionModel,
{
    fn spec(&self) -> &ModelSpec {
        &self.spec
    }

    fn set_frozen_group(&mut self, group_bit: u32) {
        self.frozen_bit = group_bit;
    }

    fn history_slots(&self) -> &[HistorySlot] {
        &self.slots
    }

    fn contact_range_factor(&self) -> f64 {
        self.range_factor
    }

    fn compute_pairs(
        &self,
        p: &mut Particles,
        pairs: &mut PairList,
        domain: &Domain,
        dt: f64,
        update_history: bool,
    ) {
        assert_eq!(
            pairs.history_len(),
            self.slots.len(),
            "the pair list was made for another contact model"
        );
        assert_eq!(
            pairs.owners(),
            p.len(),
            "the pair list is stale: rebuild it after particles are added, removed or sorted"
        );
        self.check_types(p);
        let step = Step {
            dt,
            update: update_history,
        };
        if !C::PER_PASS_STATE
            && pairs.len() >= PARALLEL_MIN_PAIRS
            && rayon::current_num_threads() > 1
        {
            self.compute_pairs_parallel(p, pairs, domain, step);
            return;
        }
        let mut scratch = self.cohesion.begin(p);
        let (offsets, partners, history, h) = pairs.parts_mut();
        // Entry k's history is the k-th chunk of h values (h = 0: none).
        let mut histories = history.chunks_exact_mut(h.max(1));
        for i in 0..offsets.len() - 1 {
            let row = &partners[offsets[i]..offsets[i + 1]];
            if row.is_empty() {
                continue;
            }
            // Particle i's sums stay in registers through its row: only this row adds to
            // them (its partners j > i get theirs in place), so the additions and their
            // order are the same as adding into the arrays.
            let (mut fi, mut ti) = (p.f[i], p.torque[i]);
            for &j in row {
                let hist: &mut [f64] = if h == 0 {
                    &mut []
                } else {
                    histories.next().expect("one history per entry")
                };
                let delta = pair_delta(domain, &p.x[i], &p.x[j]);
                if let Some(acc) = self.pair(p, i, j, delta, hist, &mut scratch, step) {
                    fi += acc.fi;
                    ti += acc.ti;
                    p.f[j] += acc.fj;
                    p.torque[j] += acc.tj;
                }
            }
            p.f[i] = fi;
            p.torque[i] = ti;
        }
        self.cohesion.end(scratch, p);
    }

    fn pair_contacts(
        &self,
        p: &Particles,
        pairs: &PairList,
        domain: &Domain,
        dt: f64,
    ) -> Vec<PairContact> {
        let step = Step { dt, update: false };
        let mut scratch = self.cohesion.begin(p);
        let mut out = Vec::new();
        for i in 0..pairs.owners().min(p.len()) {
            for k in pairs.range_of(i) {
                let j = pairs.partner(k);
                let delta = pair_delta(domain, &p.x[i], &p.x[j]);
                let radsum = p.radius[i] + p.radius[j];
                if delta.norm_squared() >= radsum * radsum {
                    continue;
                }
                let mut history = pairs.history(k).to_vec();
                let stored = history.clone();
                if let Some(forces) = self.pair(p, i, j, delta, &mut history, &mut scratch, step) {
                    out.push(PairContact {
                        i,
                        j,
                        delta,
                        forces,
                        history: stored,
                    });
                }
            }
        }
        out
    }

    fn compute_wall(
        &self,
        p: &mut Particles,
        wall: &PrimitiveWall,
        history: &mut WallHistory,
        near: &[usize],
        dt: f64,
        update_history: bool,
    ) {
        assert_eq!(
            history.width(),
            self.slots.len(),
            "the wall history was made for another contact model"
        );
        if history.width() > 0 {
            assert_eq!(
                history.len(),
                p.len(),
                "the wall history is not aligned with the particles"
            );
        }
        assert!(
            wall.wall_type >= 1 && wall.wall_type as usize <= self.ntypes,
            "wall type {} outside 1..={}",
            wall.wall_type,
            self.ntypes
        );
        if let Some(&i) = near
            .iter()
            .find(|&&i| p.kind[i] == 0 || p.kind[i] as usize > self.ntypes)
        {
            self.check_types_failed(p, i);
        }
        let step = Step {
            dt,
            update: update_history,
        };
        let range_gap = self.range_factor - 1.0;
        let mut scratch = self.cohesion.begin(p);
        for &i in near {
            let radi = p.radius[i];
            let (gap, to_wall) = wall.resolve(&p.x[i], radi);
            if gap > wall.cutneighmax {
                continue;
            }
            let hist = history.row_mut(i);
            if gap <= 0.0 || gap < range_gap * radi {
                if let Some(acc) = self.wall(p, i, wall, gap, to_wall, hist, &mut scratch, step) {
                    p.f[i] += acc.fi;
                    p.torque[i] += acc.ti;
                }
            } else {
                hist.fill(0.0);
            }
        }
        self.cohesion.end(scratch, p);
    }

    fn effective_youngs_modulus(&self, itype: u32, jtype: u32) -> Option<f64> {
        let (a, b) = (itype as usize, jtype as usize);
        if a == 0 || b == 0 || a > self.ntypes || b > self.ntypes {
            return None;
        }
        self.normal
            .effective_youngs_modulus((a - 1) * self.ntypes + (b - 1))
    }

    fn stress_strain_exponent(&self) -> f64 {
        self.normal.stress_strain_exponent()
    }

    fn notes(&self) -> Vec<String> {
        self.cohesion.notes()
    }
}
