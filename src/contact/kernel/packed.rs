//! The kernel's packed path: four contacts per instruction (`F4` lanes) for the combinations
//! `hertz` or `hooke` + `tangential history`, without rolling resistance or with
//! `rolling_friction epsd2`, without cohesion, pairs
//! ([`Kernel::packed`]) and primitive walls ([`Kernel::packed_wall`]). Each lane evaluates
//! the scalar models' formulas in their order, so its results are bitwise the scalar
//! path's (`physics_tests`: `selecting_and_row_loops_agree_bitwise` and its variants for
//! pairs, `packed_and_scalar_wall_contacts_agree_bitwise` for walls).

use super::{Kernel, Sink, Step, View, WallSink};
use crate::contact::cohesion::CohesionModel;
use crate::contact::geometry::PackedGeometry;
use crate::contact::materials::PairTable;
use crate::contact::normal::hertz::Coefficients;
use crate::contact::normal::{damped_spring, NormalModel, Packable};
use crate::contact::real::{per_component, per_lane, Mask4, Real, F4, LANES};
use crate::contact::rolling::epsd2::{epsd2_stiffness, rolling_spring, tangential_rate};
use crate::contact::rolling::RollingModel;
use crate::contact::surface::{self, Motion};
use crate::contact::tangential::history::shear_spring;
use crate::contact::tangential::TangentialModel;
use crate::contact::wall::PrimitiveWall;
use crate::engine::particles::Vec3;

/// The models of the kernel's packed path ([`Kernel::packed_models`]) and their type-pair
/// tables, each in every lane if the simulation has one atom type: the normal model's
/// (hertz: `Y*`, `G*`, `β`; hooke: `Y*`, `ln e`), `μ` of
/// [`crate::contact::tangential::History`] and, with EPSD2, its `μr`.
#[derive(Clone, Copy)]
pub(super) struct Packed<'a> {
    normal: Packable<'a>,
    tables: PackedTables<&'a PairTable>,
    uniform: Option<PackedTables<F4>>,
    /// The normal model's coefficients, if every contact of the pass has the same
    /// ([`Packed::for_pairs`]).
    constant: Option<Coefficients<F4>>,
}

impl Packed<'_> {
    /// These models for a pass over pairs whose `R*` and `m*` are `bodies` for every pair
    /// (one radius, one mass, no frozen partner; `None` otherwise): with one atom type,
    /// hooke's coefficients, which do not depend on the overlap, are then the same for
    /// every contact and are computed once (the same operations on the same values as
    /// per contact, so the same bits) instead of with a power per contact.
    pub(super) fn for_pairs(mut self, bodies: Option<(f64, f64)>) -> Self {
        if let (Packable::Hooke(h), Some(u), Some((reff, meff))) =
            (self.normal, self.uniform, bodies)
        {
            let value = |k: usize| u.normal[k].expect("a table of the model");
            self.constant =
                Some(h.coefficients(value(0), value(1), F4::splat(reff), F4::splat(meff)));
        }
        self
    }
}

/// The type-pair values a packed contact reads, as tables (`T = &PairTable`) or as the
/// lanes' values (`T = F4`): up to three of the normal model (hooke leaves the third
/// `None`), the friction coefficient and the rolling friction coefficient (EPSD2 only).
#[derive(Clone, Copy)]
struct PackedTables<T> {
    normal: [Option<T>; 3],
    friction: T,
    rolling: Option<T>,
}

impl PackedTables<&PairTable> {
    /// The values of every table for the lanes: `at(table)`.
    #[inline(always)]
    fn map(&self, at: impl Fn(&PairTable) -> F4) -> PackedTables<F4> {
        PackedTables {
            normal: self.normal.map(|t| t.map(&at)),
            friction: at(self.friction),
            rolling: self.rolling.map(&at),
        }
    }
}

/// What [`Kernel::packed`] gives for its four contacts: whether each touches and the force
/// and torque increments on i and j of those that do (components by lane).
pub(super) struct PackedOut {
    touch: [bool; LANES],
    fi: [[f64; LANES]; 3],
    ti: [[f64; LANES]; 3],
    fj: [[f64; LANES]; 3],
    tj: [[f64; LANES]; 3],
}

impl PackedOut {
    /// Adds the lanes' contributions to `sink` in lane order (i's through `owner`, then
    /// j's) and records whether each touches (if recorded); returns how many touch.
    #[inline(always)]
    pub(super) fn add_to<const SPAN: bool>(
        &self,
        sink: &mut Sink<SPAN>,
        lanes: &LanePairs,
        mut touching: Option<&mut [bool]>,
        owner: &mut OwnerSums,
    ) -> usize {
        let mut interacting = 0;
        for l in 0..LANES {
            if let Some(t) = touching.as_deref_mut() {
                t[lanes.es[l]] = self.touch[l];
            }
            if !self.touch[l] {
                continue;
            }
            interacting += 1;
            let lane = |v: &[[f64; LANES]; 3]| Vec3::new(v[0][l], v[1][l], v[2][l]);
            owner.add(sink, lanes.is[l], lane(&self.fi), lane(&self.ti));
            sink.add(lanes.js[l], lane(&self.fj), lane(&self.tj));
        }
        interacting
    }
}

/// The force and torque sums of the owner of the last packed lanes, held in registers
/// while consecutive lanes (of one group or the next) share their owner and stored when it
/// changes ([`OwnerSums::flush`] before anything else adds to the sink): each particle gets
/// the same additions in the same order as lane by lane (a lane's partner is never its
/// owner, so none of the partners' additions comes between), without a store and reload
/// per lane. Only for an owner the sink keeps in place; the others go through
/// [`Sink::add`].
#[derive(Default)]
pub(super) struct OwnerSums(Option<(usize, Vec3, Vec3)>);

impl OwnerSums {
    /// Adds one contribution to owner i.
    #[inline(always)]
    fn add<const SPAN: bool>(&mut self, sink: &mut Sink<SPAN>, i: usize, f: Vec3, torque: Vec3) {
        match &mut self.0 {
            Some((owner, sf, st)) if *owner == i => {
                *sf += f;
                *st += torque;
            }
            _ => {
                self.flush(sink);
                if sink.in_place(i) {
                    let (sf, st) = sink.get(i);
                    self.0 = Some((i, sf + f, st + torque));
                } else {
                    sink.add(i, f, torque);
                }
            }
        }
    }

    /// Stores the held sums.
    #[inline(always)]
    pub(super) fn flush<const SPAN: bool>(&mut self, sink: &mut Sink<SPAN>) {
        if let Some((owner, f, torque)) = self.0.take() {
            sink.set(owner, f, torque);
        }
    }
}

/// The pairs of the packed path's lanes: owners `is`, partners `js`, entries `es`.
pub(super) struct LanePairs {
    pub(super) is: [usize; LANES],
    pub(super) js: [usize; LANES],
    pub(super) es: [usize; LANES],
}

/// Up to [`LANES`] particles touching one primitive wall, gathered for
/// [`Kernel::packed_wall`]: the particle `i`, its row of the wall's history `row`, and
/// what the wall's resolver gave for it (`gap <= 0`, `to_wall` = Δ).
#[derive(Default)]
pub(super) struct WallLanes {
    pub(super) len: usize,
    pub(super) i: [usize; LANES],
    pub(super) row: [usize; LANES],
    pub(super) gap: [f64; LANES],
    pub(super) to_wall: [Vec3; LANES],
}

impl WallLanes {
    /// Takes one more touching particle; returns whether the lanes are full.
    #[inline(always)]
    pub(super) fn push(&mut self, i: usize, row: usize, gap: f64, to_wall: Vec3) -> bool {
        let l = self.len;
        self.i[l] = i;
        self.row[l] = row;
        self.gap[l] = gap;
        self.to_wall[l] = to_wall;
        self.len += 1;
        self.len == LANES
    }
}

/// The normal and tangential forces of four touching contacts, their new shear
/// displacements and, with EPSD2, their rolling torques `M` ([`Kernel::packed_forces`]).
struct PackedForces {
    fn_: F4,
    ft: [F4; 3],
    u: [F4; 3],
    m: Option<[F4; 3]>,
}

impl PackedForces {
    /// `τ = n × Ft` ([`crate::contact::record::Forces::add_tangential`]).
    #[inline(always)]
    fn torque_arm(&self, n: &[F4; 3]) -> [F4; 3] {
        let ft = &self.ft;
        [
            n[1] * ft[2] - n[2] * ft[1],
            n[2] * ft[0] - n[0] * ft[2],
            n[0] * ft[1] - n[1] * ft[0],
        ]
    }
}

/// The radii and masses of the lanes' pairs and what a contact takes from them: `R_i`,
/// `R_j`, `R_i + R_j`, `R* = R_i R_j / (R_i + R_j)` (m), `m_i`, `m_j` and `m* = m_i m_j /
/// (m_i + m_j)` (kg; as `effective_mass` gives it, before frozen partners).
struct LaneBodies {
    radi: F4,
    radj: F4,
    radsum: F4,
    reff: F4,
    mi: F4,
    mj: F4,
    meff: F4,
}

impl LaneBodies {
    /// The bodies of the pairs `(is[l], js[l])`: the view's [`super::Uniform`] values in
    /// every lane if it has them (the same bits), else gathered and combined per lane.
    #[inline(always)]
    fn of(p: &View, is: &[usize; LANES], js: &[usize; LANES]) -> Self {
        if let Some(u) = p.uniform {
            let (radius, mass) = (F4::splat(u.radius), F4::splat(u.mass));
            return LaneBodies {
                radi: radius,
                radj: radius,
                radsum: F4::splat(u.radsum),
                reff: F4::splat(u.reff),
                mi: mass,
                mj: mass,
                meff: F4::splat(u.meff),
            };
        }
        let at = |column: &[f64], xs: &[usize; LANES]| F4::from_fn(|l| column[xs[l]]);
        let (radi, mi) = (at(p.radius, is), at(p.mass, is));
        let (radj, mj) = (at(p.radius, js), at(p.mass, js));
        LaneBodies {
            radi,
            radj,
            radsum: radi + radj,
            reff: radi * radj / (radi + radj),
            mi,
            mj,
            meff: mi * mj / (mi + mj),
        }
    }
}

/// A lane's components of `v` (one array per component).
#[inline(always)]
fn lanes_of(v: &[F4; 3]) -> [[f64; LANES]; 3] {
    per_component(|c| v[c].lanes())
}

/// The x, y, z components of the lanes' vectors `v(l)`.
#[inline(always)]
fn xyz(v: impl Fn(usize) -> Vec3) -> [F4; 3] {
    [
        F4::from_fn(|l| v(l).x),
        F4::from_fn(|l| v(l).y),
        F4::from_fn(|l| v(l).z),
    ]
}

/// The three values at `offset` of the lanes' blocks of `hl` history values, the blocks of
/// entries (or rows) `es`; with `CONSECUTIVE`, `es` are consecutive (one bounds check).
#[inline(always)]
fn stored<const CONSECUTIVE: bool>(
    history: &[f64],
    es: &[usize; LANES],
    hl: usize,
    offset: usize,
) -> [F4; 3] {
    if CONSECUTIVE {
        let h = &history[es[0] * hl..(es[0] + LANES) * hl];
        per_component(|c| F4::from_fn(|l| h[hl * l + offset + c]))
    } else {
        per_component(|c| F4::from_fn(|l| history[es[l] * hl + offset + c]))
    }
}

/// The lanes' components of `new` where `touch` holds, of `old` elsewhere.
#[inline(always)]
fn kept(touch: Mask4, new: [F4; 3], old: [F4; 3]) -> [[f64; LANES]; 3] {
    lanes_of(&per_component(|c| F4::select(touch, new[c], old[c])))
}

/// The x, y, z components of `column` at the rows `xs`.
#[inline(always)]
fn gather3(column: &[Vec3], xs: &[usize; LANES]) -> [F4; 3] {
    xyz(|l| column[xs[l]])
}

impl<N, T, R, C> Kernel<N, T, R, C>
where
    N: NormalModel,
    T: TangentialModel,
    R: RollingModel,
    C: CohesionModel,
{
    /// The models of the packed path, if this kernel's combination is one it evaluates:
    /// `hertz` or `hooke` with `tangential history`, no rolling resistance or EPSD2's, no
    /// cohesion (then an entry's history block is the shear displacement, followed by
    /// EPSD2's torque, and nothing acts beyond contact).
    #[inline(always)]
    pub(super) fn packed_models(&self) -> Option<Packed<'_>> {
        let rolling = self.rolling.as_epsd2();
        if !((R::OFF || rolling.is_some())
            && C::OFF
            && T::HISTORY.len() == 3
            && Self::HISTORY_LEN == 3 + R::HISTORY.len())
        {
            return None;
        }
        if self.range_factor != 1.0 {
            return None;
        }
        let (normal, shear) = (self.normal.packable()?, self.tangential.as_history()?);
        let tables = PackedTables {
            normal: match normal {
                Packable::Hertz(h) => [Some(&h.yeff), Some(&h.geff), Some(&h.beta)],
                Packable::Hooke(h) => [Some(&h.yeff), Some(&h.log_e), None],
            },
            friction: &shear.friction,
            rolling: rolling.map(|e| &e.rolling_friction),
        };
        Some(Packed {
            normal,
            uniform: (self.ntypes == 1).then(|| tables.map(|t| F4::splat(t.at(0)))),
            tables,
            constant: None,
        })
    }

    /// The models' part of four touching contacts: the type pairs' table values (from `tp`
    /// unless the simulation has one type), the normal model's coefficients
    /// ([`crate::contact::normal::Hertz::coefficients`] for `R* = reff`, `m* = meff` and the
    /// overlap of `motion`, or [`crate::contact::normal::Hooke::coefficients`]), the normal
    /// force ([`damped_spring`]), the shear spring ([`shear_spring`]) from the stored
    /// displacements `u0` and, given `roll` = (the stored torques `M_old`, the rotation
    /// rates `w`), EPSD2's torque ([`rolling_spring`]).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn packed_forces(
        &self,
        packed: Packed,
        tp: impl FnOnce() -> [usize; LANES],
        (reff, meff): (F4, F4),
        motion: &Motion<F4>,
        u0: [F4; 3],
        roll: Option<([F4; 3], [F4; 3])>,
        step: Step,
    ) -> PackedForces {
        let PackedTables {
            normal,
            friction,
            rolling,
        } = packed.uniform.unwrap_or_else(|| {
            let tp = tp();
            packed.tables.map(|t| F4::from_fn(|l| t.at(tp[l])))
        });
        let value = |k: usize| normal[k].expect("a table of the model");
        let k = match (packed.constant, packed.normal) {
            (Some(k), _) => k,
            (None, Packable::Hertz(h)) => {
                h.coefficients(value(0), value(1), value(2), reff, meff, motion.deltan)
            }
            (None, Packable::Hooke(h)) => h.coefficients(value(0), value(1), reff, meff),
        };
        let limit_force = packed.normal.limit_force();
        let fn_ = damped_spring(k.gamman, motion.vn, k.kn, motion.deltan, limit_force);
        let dt = F4::splat(step.dt);
        let (ft, u) = shear_spring(
            u0,
            motion.en,
            motion.vtr,
            k.kt,
            k.gammat,
            friction,
            fn_,
            dt,
            step.update,
        );
        let m = roll.map(|(m_old, w)| {
            let epsd2 = self
                .rolling
                .as_epsd2()
                .expect("rolling histories are EPSD2's");
            let wt = tangential_rate(w, motion.en, epsd2.torsion_torque);
            let rmu = rolling.expect("EPSD2's table");
            rolling_spring(m_old, wt, epsd2_stiffness(k.kt, reff), dt, (fn_, reff, rmu)).0
        });
        PackedForces { fn_, ft, u, m }
    }

    /// [`LANES`] contacts at once, the packed path of [`Kernel::pair`] for the combination
    /// [`Kernel::packed_models`] accepts: the pairs `lanes` of geometries `geometry`; with
    /// `CONSECUTIVE`, the lanes' entries are consecutive (one bounds check for their
    /// histories, stored as one block). The same formulas as the scalar models'
    /// ([`surface::pair_motion`], [`Kernel::packed_forces`]), then the sums of
    /// [`crate::contact::record::Forces::add_normal`] and `add_tangential` from zero, for
    /// four contacts per instruction (and `add_rolling` with EPSD2): each lane's results
    /// are bitwise the scalar path's. Stores the touching lanes' new shear displacements
    /// (and rolling torques) when updating histories (a lane that does not touch keeps its
    /// history, as the scalar path leaves a pair apart) and returns which lanes touch and
    /// their forces.
    #[inline(always)]
    pub(super) fn packed<const CONSECUTIVE: bool>(
        &self,
        packed: Packed,
        p: &View,
        lanes: &LanePairs,
        geometry: &PackedGeometry,
        history: &mut [f64],
        step: Step,
    ) -> PackedOut {
        let LanePairs { is, js, es } = lanes;
        let LaneBodies {
            radi,
            radj,
            radsum,
            reff,
            mi,
            mj,
            mut meff,
        } = LaneBodies::of(p, is, js);
        let PackedGeometry { d, rsq, r, rinv } = *geometry;
        let touch = rsq.lt(radsum * radsum);
        // A frozen partner counts as infinitely heavy.
        if self.frozen_bit != 0 {
            let frozen = |x: usize| p.mask[x] & self.frozen_bit != 0;
            meff = F4::select(Mask4::from_fn(|l| frozen(is[l])), mj, meff);
            meff = F4::select(Mask4::from_fn(|l| frozen(js[l])), mi, meff);
        }
        let (omega_i, omega_j) = (gather3(p.omega, is), gather3(p.omega, js));
        let motion = surface::pair_motion(
            d,
            r,
            rinv,
            radi,
            radj,
            radsum,
            gather3(p.v, is),
            gather3(p.v, js),
            omega_i,
            omega_j,
        );
        let hl = Self::HISTORY_LEN;
        let u0 = stored::<CONSECUTIVE>(history, es, hl, 0);
        // EPSD2's stored torques follow the shear displacements.
        let roll = (!R::OFF).then(|| {
            let m_old = stored::<CONSECUTIVE>(history, es, hl, 3);
            (m_old, per_component(|c| omega_i[c] - omega_j[c]))
        });
        let kind = |x: usize| p.kind[x] as usize - 1;
        let tp = || per_lane(|l| kind(is[l]) * self.ntypes + kind(js[l]));
        let forces = self.packed_forces(packed, tp, (reff, meff), &motion, u0, roll, step);
        // Forces::add_normal, then Forces::add_tangential and add_rolling, into zeros.
        let n = motion.en;
        let zero = F4::splat(0.0);
        let fnn: [F4; 3] = per_component(|c| forces.fn_ * n[c]);
        let tor = forces.torque_arm(&n);
        let ft = forces.ft;
        let fi: [F4; 3] = per_component(|c| (zero + fnn[c]) + ft[c]);
        let fj: [F4; 3] = per_component(|c| (zero + -fnn[c]) + -ft[c]);
        let mut ti: [F4; 3] = per_component(|c| zero + -motion.cri * tor[c]);
        let mut tj: [F4; 3] = per_component(|c| zero + -motion.crj * tor[c]);
        if let Some(m) = forces.m {
            ti = per_component(|c| ti[c] - m[c]);
            tj = per_component(|c| tj[c] + m[c]);
        }
        let touching = touch.lanes();
        if step.update {
            // The touching lanes' new shear displacements (and rolling torques); the others
            // keep theirs.
            let u = kept(touch, forces.u, u0);
            let m = forces
                .m
                .zip(roll)
                .map(|(m, (m_old, _))| kept(touch, m, m_old));
            let rows = if CONSECUTIVE {
                // Consecutive entries: one bounds check, every lane's block stored.
                &mut history[es[0] * hl..(es[0] + LANES) * hl]
            } else {
                &mut history[..]
            };
            for l in 0..LANES {
                if !CONSECUTIVE && !touching[l] {
                    continue;
                }
                let at = if CONSECUTIVE { hl * l } else { es[l] * hl };
                for c in 0..3 {
                    rows[at + c] = u[c][l];
                    if let Some(m) = &m {
                        rows[at + 3 + c] = m[c][l];
                    }
                }
            }
        }
        PackedOut {
            touch: touching,
            fi: lanes_of(&fi),
            ti: lanes_of(&ti),
            fj: lanes_of(&fj),
            tj: lanes_of(&tj),
        }
    }

    /// [`LANES`] particles touching the primitive wall `wall` at once, the packed path of
    /// [`Kernel::wall`]: the record's `R* = R_i`, `m* = m_i`, the wall's material type and
    /// velocity at the particle, [`surface::wall_motion`] for `d = -Δ`, `δ_w = -gap`,
    /// `r_w = R_i - δ_w`, then [`Kernel::packed_forces`] and the sums of `add_normal` and
    /// `add_tangential` (and `add_rolling` with EPSD2, for the scaled spin `w_r`) from zero
    /// (i only), each lane bitwise the scalar path's. Stores the new shear displacements
    /// (and rolling torques) in the lanes' rows of `values` when updating histories and
    /// adds the forces and torques into `sink`.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn packed_wall(
        &self,
        packed: Packed,
        p: &View,
        wall: &PrimitiveWall,
        lanes: &WallLanes,
        values: &mut [f64],
        sink: &mut WallSink,
        step: Step,
    ) {
        let WallLanes {
            i, row, to_wall, ..
        } = lanes;
        let (radi, mi) = (
            F4::from_fn(|l| p.radius[i[l]]),
            F4::from_fn(|l| p.mass[i[l]]),
        );
        let deltan_wall = -F4::from_fn(|l| lanes.gap[l]);
        let r = radi - deltan_wall;
        let rinv = F4::splat(1.0) / r;
        let d = xyz(|l| -to_wall[l]);
        let v_wall = per_lane(|l| wall.velocity_at(&p.x[i[l]]));
        let motion = surface::wall_motion(
            d,
            r,
            rinv,
            radi,
            deltan_wall,
            gather3(p.v, i),
            xyz(|l| v_wall[l]),
            gather3(p.omega, i),
        );
        let hl = Self::HISTORY_LEN;
        let u0 = stored::<false>(values, row, hl, 0);
        let roll = (!R::OFF).then(|| (stored::<false>(values, row, hl, 3), motion.wr));
        let jtype = wall.wall_type as usize - 1;
        let tp = || per_lane(|l| (p.kind[i[l]] as usize - 1) * self.ntypes + jtype);
        let forces = self.packed_forces(packed, tp, (radi, mi), &motion, u0, roll, step);
        let n = motion.en;
        let zero = F4::splat(0.0);
        let tor = forces.torque_arm(&n);
        let fi = lanes_of(&per_component(|c| {
            (zero + forces.fn_ * n[c]) + forces.ft[c]
        }));
        let mut ti = per_component(|c| zero + -motion.cri * tor[c]);
        if let Some(m) = forces.m {
            ti = per_component(|c| ti[c] - m[c]);
        }
        let ti = lanes_of(&ti);
        if step.update {
            let u = lanes_of(&forces.u);
            let m = forces.m.map(|m| lanes_of(&m));
            for l in 0..LANES {
                let at = row[l] * hl;
                for c in 0..3 {
                    values[at + c] = u[c][l];
                    if let Some(m) = &m {
                        values[at + 3 + c] = m[c][l];
                    }
                }
            }
        }
        for l in 0..LANES {
            let x = i[l] - sink.first;
            sink.f[x] += Vec3::new(fi[0][l], fi[1][l], fi[2][l]);
            sink.torque[x] += Vec3::new(ti[0][l], ti[1][l], ti[2][l]);
        }
    }
}
