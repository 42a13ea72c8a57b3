//! Surface model `default`: contact detection quantities and relative kinematics of two
//! spheres or a sphere and a primitive wall (docs/dev/liggghts-behaviour.md sections 0, 1.4;
//! manual gran_model_hertz "contactradius = particle radius - 0.5 * delta_n").
//!
//! Only `surface default` exists in wetdem; it is not a type parameter of the kernel.

use super::real::{per_component, Real};
use super::record::Contact;
use crate::engine::particles::Vec3;

/// Fills the kinematic part of a touching pair record with [`pair_motion`]. Expects
/// `delta`, `r`, `rinv`, `radi`, `radj`, `radsum`, `omega_i`, `omega_j` set.
#[inline(always)]
pub fn pair_kinematics(c: &mut Contact, v_i: &Vec3, v_j: &Vec3) {
    pair_motion(
        a3(&c.delta),
        c.r,
        c.rinv,
        c.radi,
        c.radj,
        c.radsum,
        a3(v_i),
        a3(v_j),
        a3(&c.omega_i),
        a3(&c.omega_j),
    )
    .write_to(c);
}

/// Fills the kinematic part of a touching wall record with [`wall_motion`]: the wall
/// resolver's `δ_w = -gap` gives `r_w = R - δ_w` and `rinv = 1/r_w`. Expects `delta`,
/// `radi`, `radsum = radi`, `omega_i` set; sets `r`, `rinv`, `rsq`.
#[inline(always)]
pub fn wall_kinematics(c: &mut Contact, deltan_wall: f64, v_i: &Vec3, v_wall: &Vec3) {
    c.r = c.radi - deltan_wall;
    c.rinv = 1.0 / c.r;
    c.rsq = c.r * c.r;
    wall_motion(
        a3(&c.delta),
        c.r,
        c.rinv,
        c.radi,
        deltan_wall,
        a3(v_i),
        a3(v_wall),
        a3(&c.omega_i),
    )
    .write_to(c);
}

/// A vector's components as an array.
#[inline(always)]
fn a3(v: &Vec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// The relative motion of two spheres or a sphere and a wall (doc 0), for one contact or
/// several ([`Real`]).
#[derive(Clone, Copy, Debug)]
pub struct Motion<R> {
    /// Unit normal `n`.
    pub en: [R; 3],
    /// `v_r = v_i - v_j` (m/s).
    pub vr: [R; 3],
    /// `v_n = v_r · n` (m/s).
    pub vn: R,
    /// Overlap `δ` (m).
    pub deltan: R,
    /// Lever arm `c_i` (m).
    pub cri: R,
    /// Lever arm `c_j` (m).
    pub crj: R,
    /// Scaled relative spin `w` (1/s).
    pub wr: [R; 3],
    /// Tangential velocity at the contact point `v_tr` (m/s).
    pub vtr: [R; 3],
}

impl<R: Real> Motion<R> {
    /// The motion for the separation `d` (m) and `rinv = 1/r`, the relative velocity
    /// `v_r` (m/s), overlap `δ` (m), lever arms and scaled relative spin `w` (1/s):
    /// `n = d (1/r)`; `v_n = v_r · n`; `v_tr` from [`tangential_velocity_of`].
    #[inline(always)]
    pub fn new(d: [R; 3], rinv: R, vr: [R; 3], deltan: R, (cri, crj): (R, R), wr: [R; 3]) -> Self {
        let en = [d[0] * rinv, d[1] * rinv, d[2] * rinv];
        let vn = vr[0] * en[0] + vr[1] * en[1] + vr[2] * en[2];
        let vtr = tangential_velocity_of(en, vn, d, vr, wr);
        Motion {
            en,
            vr,
            vn,
            deltan,
            cri,
            crj,
            wr,
            vtr,
        }
    }
}

impl Motion<f64> {
    /// Stores the motion in the record's `en`, `vr`, `vn`, `deltan`, `cri`, `crj`, `wr`,
    /// `vtr`.
    #[inline(always)]
    fn write_to(self, c: &mut Contact) {
        let v = |a: [f64; 3]| Vec3::new(a[0], a[1], a[2]);
        c.en = v(self.en);
        c.vr = v(self.vr);
        c.vn = self.vn;
        c.deltan = self.deltan;
        c.cri = self.cri;
        c.crj = self.crj;
        c.wr = v(self.wr);
        c.vtr = v(self.vtr);
    }
}

/// The relative motion of spheres i and j with separation `d = x_i - x_j` (m), its length
/// `r` and `rinv = 1/r`, radii `R_i`, `R_j`, `radsum = R_i + R_j` (m), velocities and spins
/// (doc 0): `v_r = v_i - v_j`; `δ = radsum - r`; `c_i = R_i - δ/2`, `c_j = R_j - δ/2`;
/// `w = (c_i ω_i + c_j ω_j) (1/r)`; then [`Motion::new`].
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn pair_motion<R: Real>(
    d: [R; 3],
    r: R,
    rinv: R,
    radi: R,
    radj: R,
    radsum: R,
    v_i: [R; 3],
    v_j: [R; 3],
    omega_i: [R; 3],
    omega_j: [R; 3],
) -> Motion<R> {
    let vr = [v_i[0] - v_j[0], v_i[1] - v_j[1], v_i[2] - v_j[2]];
    let deltan = radsum - r;
    let half = R::splat(0.5);
    let cri = radi - half * deltan;
    let crj = radj - half * deltan;
    let wr: [R; 3] = per_component(|k| (cri * omega_i[k] + crj * omega_j[k]) * rinv);
    Motion::new(d, rinv, vr, deltan, (cri, crj), wr)
}

/// The relative motion of a sphere and a primitive wall (doc 0, 1.4), for one contact or
/// several ([`Real`]): `d = -Δ` (m) towards the particle, `r = r_w = R - δ_w` and
/// `rinv = 1/r_w`, the particle's radius `R` (m), the wall resolver's `δ_w = -gap` (m), the
/// particle's velocity and spin and the wall's velocity at the particle:
/// `v_r = v_i - v_wall`; `δ = R - r_w`; lever arm `c_i = R - δ_w/2`, `c_j = 0`;
/// `w = (c_i ω_i) rinv`; then [`Motion::new`].
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn wall_motion<R: Real>(
    d: [R; 3],
    r: R,
    rinv: R,
    radi: R,
    deltan_wall: R,
    v_i: [R; 3],
    v_wall: [R; 3],
    omega_i: [R; 3],
) -> Motion<R> {
    let vr = [v_i[0] - v_wall[0], v_i[1] - v_wall[1], v_i[2] - v_wall[2]];
    let deltan = radi - r;
    let cri = radi - R::splat(0.5) * deltan_wall;
    let wr: [R; 3] = per_component(|k| cri * omega_i[k] * rinv);
    Motion::new(d, rinv, vr, deltan, (cri, R::splat(0.0)), wr)
}

/// The relative tangential velocity at the contact point for a scaled relative spin `wr`
/// (1/s), with `n`, `v_n` and `d` from the record (m/s): see [`tangential_velocity_of`].
#[inline(always)]
pub fn tangential_velocity(c: &Contact, vr: &Vec3, wr: &Vec3) -> Vec3 {
    let a = |v: &Vec3| [v.x, v.y, v.z];
    let t = tangential_velocity_of(a(&c.en), c.vn, a(&c.delta), a(vr), a(wr));
    Vec3::new(t[0], t[1], t[2])
}

/// `v_t = v_r - v_n n`, then `v_tr,x = v_t,x - (d_z w_y - d_y w_z)` and cyclic (doc 0).
#[inline(always)]
pub fn tangential_velocity_of<R: Real>(
    n: [R; 3],
    vn: R,
    d: [R; 3],
    vr: [R; 3],
    wr: [R; 3],
) -> [R; 3] {
    let vt = [vr[0] - vn * n[0], vr[1] - vn * n[1], vr[2] - vn * n[2]];
    [
        vt[0] - (d[2] * wr[1] - d[1] * wr[2]),
        vt[1] - (d[0] * wr[2] - d[2] * wr[0]),
        vt[2] - (d[1] * wr[0] - d[0] * wr[1]),
    ]
}
