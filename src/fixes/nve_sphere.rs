//! `fix ID group nve/sphere` (fix_nve_sphere.html): velocity-Verlet for spheres.
//!
//! With `dtf = dt/2` and I = 0.4 m R^2 (solid sphere):
//! first half: `v += (dtf/m) f`, `x += dt v`, `omega += (dtf/0.4)/(R^2 m) T`;
//! second half: `v += (dtf/m) f`, `omega += (dtf/0.4)/(R^2 m) T`.
//! The operation order is LIGGGHTS's (docs/dev/liggghts-behaviour.md, 7.1), so that results
//! agree bit for bit. When nothing acts between one step's second half and the next step's
//! first, the run loop has both done in one pass over the particles
//! ([`Fix::final_and_next_initial_integrate`]): the same operations on each number in the
//! same order, one stream over the columns instead of two.

use super::FixHeader;
use crate::contact::real::{per_component, Real, F4, LANES};
use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::engine::fix::{Fix, Stages, StepContext};
use crate::engine::parallel::block_len;
use crate::engine::particles::{Vec3, SPHERE_INERTIA};
use crate::engine::Simulation;
use rayon::prelude::*;

/// The expected form.
pub const USAGE: &str = "fix ID group nve/sphere";

/// The integrator.
pub struct NveSphere {
    id: String,
    group_bit: u32,
}

/// Parses the fix (LIGGGHTS's `update dipole` and `disc` options have no meaning here).
pub fn new(_: &mut Simulation, h: &FixHeader, a: Args) -> DeckResult<Box<dyn Fix>> {
    a.expect_count(0, 0)?;
    Ok(Box::new(NveSphere {
        id: h.id.clone(),
        group_bit: h.group_bit,
    }))
}

impl NveSphere {
    /// The half steps `half` of every particle of the group. Each particle's update is
    /// independent of the others, so the blocks may run on several threads
    /// ([`crate::engine::parallel`]) with the same results.
    fn kick(&self, ctx: &mut StepContext, half: Half) {
        let dtf = 0.5 * ctx.dt;
        let k = Kick {
            group_bit: self.group_bit,
            dtf,
            dtfrot: dtf / SPHERE_INERTIA,
            dt: ctx.dt,
            half,
        };
        let threads = ctx.particle_threads();
        let p = &mut *ctx.particles;
        let n = p.len();
        let whole = Block {
            mask: &p.mask[..n],
            mass: &p.mass[..n],
            radius: &p.radius[..n],
            f: &mut p.f[..n],
            torque: &mut p.torque[..n],
            x: &mut p.x[..n],
            v: &mut p.v[..n],
            omega: &mut p.omega[..n],
        };
        if threads {
            whole.par_blocks().for_each(|b| k.block(b));
        } else {
            k.block(whole);
        }
    }
}

/// The columns a half step reads and writes (the forces and torques only to zero them,
/// [`Half::FinalThenInitial`]), cut to one block of particles (all of one length).
struct Block<'a> {
    mask: &'a [u32],
    mass: &'a [f64],
    radius: &'a [f64],
    f: &'a mut [Vec3],
    torque: &'a mut [Vec3],
    x: &'a mut [Vec3],
    v: &'a mut [Vec3],
    omega: &'a mut [Vec3],
}

impl<'a> Block<'a> {
    /// The block cut into blocks of [`block_len`] particles, for the rayon threads.
    fn par_blocks(self) -> impl ParallelIterator<Item = Block<'a>> {
        let len = block_len(self.mass.len());
        (
            self.mask.par_chunks(len),
            self.mass.par_chunks(len),
            self.radius.par_chunks(len),
            self.f.par_chunks_mut(len),
            self.torque.par_chunks_mut(len),
            self.x.par_chunks_mut(len),
            self.v.par_chunks_mut(len),
            self.omega.par_chunks_mut(len),
        )
            .into_par_iter()
            .map(|(mask, mass, radius, f, torque, x, v, omega)| Block {
                mask,
                mass,
                radius,
                f,
                torque,
                x,
                v,
                omega,
            })
    }
}

/// Which half steps a pass does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Half {
    /// The first: `v += (dtf/m) f`, `x += dt v`, `omega += (dtf/0.4)/(R^2 m) T`.
    Initial,
    /// The second: `v += (dtf/m) f`, `omega += (dtf/0.4)/(R^2 m) T`.
    Final,
    /// The second half of one step and the first of the next, whose forces and torques are
    /// the same: each value gets the operations of [`Half::Final`] then those of
    /// [`Half::Initial`], in that order. With `clear`, every particle's force and torque
    /// (in the group or not) is zeroed after its last use, for the next step's force pass.
    FinalThenInitial { clear: bool },
}

impl Half {
    /// How many half kicks v and omega get.
    fn kicks(self) -> usize {
        match self {
            Half::FinalThenInitial { .. } => 2,
            Half::Initial | Half::Final => 1,
        }
    }

    /// Whether positions advance.
    fn drifts(self) -> bool {
        self != Half::Final
    }

    /// Whether forces and torques are zeroed.
    fn clears(self) -> bool {
        self == Half::FinalThenInitial { clear: true }
    }
}

/// The coefficients of a pass of half steps.
#[derive(Clone, Copy)]
struct Kick {
    group_bit: u32,
    /// dt/2 (s).
    dtf: f64,
    /// dtf / 0.4 (s).
    dtfrot: f64,
    /// dt (s).
    dt: f64,
    /// The half steps.
    half: Half,
}

impl Kick {
    /// The half steps of a block of particles: four particles at a time where all four are
    /// in the group ([`Kick::four`]), one at a time elsewhere ([`Kick::one`]); both give
    /// the same numbers. Forces are zeroed four at a time right after their use.
    #[inline(always)]
    fn block(self, mut b: Block) {
        let n = b.mask.len();
        let whole = n - n % LANES;
        for i in (0..whole).step_by(LANES) {
            let four = i..i + LANES;
            if b.mask[four.clone()]
                .iter()
                .all(|&m| m & self.group_bit != 0)
            {
                self.four(
                    (&b.mass[four.clone()], &b.radius[four.clone()]),
                    (&b.f[four.clone()], &b.torque[four.clone()]),
                    &mut b.x[four.clone()],
                    &mut b.v[four.clone()],
                    &mut b.omega[four.clone()],
                );
            } else {
                for k in four.clone() {
                    self.one(k, &mut b);
                }
            }
            self.clear(four, &mut b);
        }
        for k in whole..n {
            self.one(k, &mut b);
        }
        self.clear(whole..n, &mut b);
    }

    /// Zeroes the forces and torques of particles `range` if this pass clears them.
    #[inline(always)]
    fn clear(self, range: std::ops::Range<usize>, b: &mut Block) {
        if self.half.clears() {
            b.f[range.clone()].fill(Vec3::zeros());
            b.torque[range].fill(Vec3::zeros());
        }
    }

    /// The half steps of particle `i` of the block if it is in the group.
    #[inline(always)]
    fn one(self, i: usize, b: &mut Block) {
        if b.mask[i] & self.group_bit == 0 {
            return;
        }
        let m = b.mass[i];
        let dtfm = self.dtf / m;
        let fi = b.f[i];
        let vi = &mut b.v[i];
        for _ in 0..self.half.kicks() {
            vi.x += dtfm * fi.x;
            vi.y += dtfm * fi.y;
            vi.z += dtfm * fi.z;
        }
        if self.half.drifts() {
            let vi = b.v[i];
            let xi = &mut b.x[i];
            xi.x += self.dt * vi.x;
            xi.y += self.dt * vi.y;
            xi.z += self.dt * vi.z;
        }
        let r = b.radius[i];
        let dtirot = self.dtfrot / (r * r * m);
        let t = b.torque[i];
        let w = &mut b.omega[i];
        for _ in 0..self.half.kicks() {
            w.x += dtirot * t.x;
            w.y += dtirot * t.y;
            w.z += dtirot * t.z;
        }
    }

    /// The half steps of four consecutive particles of the group, [`Kick::one`]'s
    /// operations on each number in the same order, four at a time: the two divisions of
    /// the four particles in one packed division each, the updates of their 12 vector
    /// components in three packed registers (components in memory order, each particle's
    /// coefficient spread over its three; [`AosFour`]).
    #[inline(always)]
    fn four(
        self,
        (mass, radius): (&[f64], &[f64]),
        (f, torque): (&[Vec3], &[Vec3]),
        x: &mut [Vec3],
        v: &mut [Vec3],
        omega: &mut [Vec3],
    ) {
        let m = F4::from_fn(|l| mass[l]);
        let r = F4::from_fn(|l| radius[l]);
        let dtfm = AosFour::spread(F4::splat(self.dtf) / m);
        let dtirot = AosFour::spread(F4::splat(self.dtfrot) / (r * r * m));
        let kick = |w: &mut [Vec3], coefficient: [F4; 3], by: [F4; 3]| {
            let old = AosFour::load(w);
            AosFour::store(w, per_component(|c| old[c] + coefficient[c] * by[c]));
        };
        let (f, torque) = (AosFour::load(f), AosFour::load(torque));
        for _ in 0..self.half.kicks() {
            kick(v, dtfm, f);
        }
        if self.half.drifts() {
            kick(x, [F4::splat(self.dt); 3], AosFour::load(v));
        }
        for _ in 0..self.half.kicks() {
            kick(omega, dtirot, torque);
        }
    }
}

/// Four consecutive vectors as three packed registers: their 12 components in memory
/// order (`x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3`), so that loading and storing them
/// are whole-register moves.
struct AosFour;

impl AosFour {
    /// Component `k` (0..12) in memory order of four vectors: vector `k / 3`, axis `k % 3`.
    #[inline(always)]
    fn load(a: &[Vec3]) -> [F4; 3] {
        let a = &a[..LANES];
        per_component(|c| F4::from_fn(|l| a[(4 * c + l) / 3][(4 * c + l) % 3]))
    }

    #[inline(always)]
    fn store(a: &mut [Vec3], packed: [F4; 3]) {
        let a = &mut a[..LANES];
        for (c, p) in packed.iter().enumerate() {
            for (l, value) in p.lanes().into_iter().enumerate() {
                a[(4 * c + l) / 3][(4 * c + l) % 3] = value;
            }
        }
    }

    /// One value per vector, repeated for each of its three components.
    #[inline(always)]
    fn spread(per_vector: F4) -> [F4; 3] {
        let d = per_vector.lanes();
        per_component(|c| F4::from_fn(|l| d[(4 * c + l) / 3]))
    }
}

impl Fix for NveSphere {
    fn id(&self) -> &str {
        &self.id
    }

    fn style(&self) -> &'static str {
        "nve/sphere"
    }

    fn stages(&self) -> Stages {
        Stages::INITIAL_INTEGRATE | Stages::FINAL_INTEGRATE
    }

    fn integrates_positions(&self) -> bool {
        true
    }

    fn initial_integrate(&mut self, ctx: &mut StepContext) {
        self.kick(ctx, Half::Initial);
    }

    fn final_integrate(&mut self, ctx: &mut StepContext) {
        self.kick(ctx, Half::Final);
    }

    fn final_and_next_initial_integrate(&mut self, ctx: &mut StepContext, clear: bool) -> bool {
        self.kick(ctx, Half::FinalThenInitial { clear });
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The columns of `n` particles with varied masses, radii, forces and torques, particles 5,
    /// 6 and 21 outside group 2 (bit 2): blocks 0, 2, 3 and 4 are whole, block 1 is not.
    fn columns(n: usize) -> (Vec<u32>, Vec<f64>, Vec<f64>, [Vec<Vec3>; 5]) {
        let value = |k: usize| ((k * 7919 % 1009) as f64 - 504.5) * 1.37e-3;
        let vectors = |s: usize| {
            (0..n)
                .map(|i| Vec3::new(value(s + 3 * i), value(s + 3 * i + 1), value(s + 3 * i + 2)))
                .collect()
        };
        (
            (0..n)
                .map(|i| if [5, 6, 21].contains(&i) { 1 } else { 3 })
                .collect(),
            (0..n).map(|i| 1e-5 * (1.0 + value(i).abs())).collect(),
            (0..n).map(|i| 1e-3 * (1.0 + value(i + 5).abs())).collect(),
            [
                vectors(11),
                vectors(13),
                vectors(17),
                vectors(19),
                vectors(23),
            ],
        )
    }

    /// The columns x, v, omega, f and torque of particles.
    type State = [Vec<Vec3>; 5];

    /// The numbers of `columns`, as bits.
    fn bits(columns: &[Vec<Vec3>]) -> Vec<u64> {
        columns
            .iter()
            .flatten()
            .flat_map(|u| u.iter().map(|c| c.to_bits()))
            .collect()
    }

    /// `state` after a pass of `half` over the block: four at a time (`one_by_one`
    /// false, [`Kick::block`]) or one particle at a time ([`Kick::one`]).
    fn pass(half: Half, mut state: State, one_by_one: bool) -> State {
        let k = Kick {
            group_bit: 2,
            dtf: 0.5e-5,
            dtfrot: 0.5e-5 / SPHERE_INERTIA,
            dt: 1e-5,
            half,
        };
        let (mask, mass, radius, _) = columns(23);
        let [x, v, omega, f, torque] = &mut state;
        let mut b = Block {
            mask: &mask,
            mass: &mass,
            radius: &radius,
            f,
            torque,
            x,
            v,
            omega,
        };
        if one_by_one {
            for i in 0..mask.len() {
                k.one(i, &mut b);
            }
            k.clear(0..mask.len(), &mut b);
        } else {
            k.block(b);
        }
        state
    }

    const HALVES: [Half; 4] = [
        Half::Initial,
        Half::Final,
        Half::FinalThenInitial { clear: false },
        Half::FinalThenInitial { clear: true },
    ];

    /// Four at a time gives bit for bit what one at a time gives, for every pass, for
    /// blocks with members outside the group and a tail shorter than four.
    #[test]
    fn four_at_a_time_equals_one_at_a_time() {
        let (.., start) = columns(23);
        for half in HALVES {
            assert_eq!(
                bits(&pass(half, start.clone(), false)),
                bits(&pass(half, start.clone(), true)),
                "{half:?}"
            );
        }
    }

    /// One step's second half and the next one's first in one pass give bit for bit what
    /// the two passes give; with `clear`, every force and torque is zero afterwards, also
    /// those of the particles outside the group.
    #[test]
    fn fused_halves_equal_the_two_passes() {
        let (.., start) = columns(23);
        let two = pass(
            Half::Initial,
            pass(Half::Final, start.clone(), false),
            false,
        );
        let fused = pass(
            Half::FinalThenInitial { clear: false },
            start.clone(),
            false,
        );
        assert_eq!(bits(&fused), bits(&two));
        let cleared = pass(Half::FinalThenInitial { clear: true }, start, false);
        assert_eq!(bits(&cleared[..3]), bits(&fused[..3]));
        assert!(cleared[3..].iter().flatten().all(|u| *u == Vec3::zeros()));
        assert!(two[3..].iter().flatten().any(|u| *u != Vec3::zeros()));
    }
}
