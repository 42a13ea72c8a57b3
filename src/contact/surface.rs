//! Surface model `default`: contact detection quantities and relative kinematics of two
//! spheres or a sphere and a primitive wall (docs/dev/liggghts-behaviour.md sections 0, 1.4;
//! manual gran_model_hertz "contactradius = particle radius - 0.5 * delta_n").
//!
//! Only `surface default` exists in wetdem; it is not a type parameter of the kernel.

use super::real::{per_component, Real};
use super::record::{dot3, Contact};
use crate::engine::particles::Vec3;

/// Fills the kinematic part of a touching pair record with [`pair_motion`]. Expects
/// `delta`, `r`, `rinv`, `radi`, `radj`, `radsum`, `omega_i`, `omega_j` set.
#[inline(always)]
pub fn pair_kinematics(c: &mut Contact, v_i: &Vec3, v_j: &Vec3) {
    let a = |v: &Vec3| [v.x, v.y, v.z];
    let m = pair_motion(
        a(&c.delta),
        c.r,
        c.rinv,
        c.radi,
        c.radj,
        c.radsum,
        a(v_i),
        a(v_j),
        a(&c.omega_i),
        a(&c.omega_j),
    );
    let v = |a: [f64; 3]| Vec3::new(a[0], a[1], a[2]);
    c.en = v(m.en);
    c.vr = v(m.vr);
    c.vn = m.vn;
    c.deltan = m.deltan;
    c.cri = m.cri;
    c.crj = m.crj;
    c.wr = v(m.wr);
    c.vtr = v(m.vtr);
}

/// The relative motion of two spheres (doc 0), for one contact or several ([`Real`]).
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

/// The relative motion of spheres i and j with separation `d = x_i - x_j` (m), its length
/// `r` and `rinv = 1/r`, radii `R_i`, `R_j`, `radsum = R_i + R_j` (m), velocities and spins
/// (doc 0, evaluated in this order): `n = d (1/r)`; `v_r = v_i - v_j`; `v_n = v_r · n`;
/// `δ = radsum - r`; `c_i = R_i - δ/2`, `c_j = R_j - δ/2`;
/// `w = (c_i ω_i + c_j ω_j) (1/r)`; `v_tr` from [`tangential_velocity_of`].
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
    let en = [d[0] * rinv, d[1] * rinv, d[2] * rinv];
    let vr = [v_i[0] - v_j[0], v_i[1] - v_j[1], v_i[2] - v_j[2]];
    let vn = vr[0] * en[0] + vr[1] * en[1] + vr[2] * en[2];
    let deltan = radsum - r;
    let half = R::splat(0.5);
    let cri = radi - half * deltan;
    let crj = radj - half * deltan;
    let wr: [R; 3] = per_component(|k| (cri * omega_i[k] + crj * omega_j[k]) * rinv);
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

/// Fills the kinematic part of a touching wall record (doc 0, 1.4): the wall resolver's
/// `δ_w = -gap` gives `r_w = R - δ_w`, `rinv = 1/r_w`, `n = d rinv` with `d = -Δ`;
/// `v_r = v_i - v_wall`; `δ = R - r_w`; lever arm `c = R - δ_w/2`; `w = (c ω_i) rinv`.
/// Expects `delta`, `radi`, `radsum = radi`, `omega_i` set; sets `r`, `rinv`, `rsq`.
#[inline(always)]
pub fn wall_kinematics(c: &mut Contact, deltan_wall: f64, v_i: &Vec3, v_wall: &Vec3) {
    c.r = c.radi - deltan_wall;
    c.rinv = 1.0 / c.r;
    c.rsq = c.r * c.r;
    let rinv = c.rinv;
    c.en = Vec3::new(c.delta.x * rinv, c.delta.y * rinv, c.delta.z * rinv);
    let vr = Vec3::new(v_i.x - v_wall.x, v_i.y - v_wall.y, v_i.z - v_wall.z);
    c.vr = vr;
    c.vn = dot3(&vr, &c.en);
    c.deltan = c.radsum - c.r;
    c.cri = c.radi - 0.5 * deltan_wall;
    c.crj = 0.0;
    let wr = Vec3::new(
        c.cri * c.omega_i.x * rinv,
        c.cri * c.omega_i.y * rinv,
        c.cri * c.omega_i.z * rinv,
    );
    finish(c, &vr, wr);
}

/// Sets `v_tr` from the record's `n`, `v_n`, `d` and the scaled spin `wr` (see
/// [`tangential_velocity`]).
#[inline(always)]
fn finish(c: &mut Contact, vr: &Vec3, wr: Vec3) {
    c.vtr = tangential_velocity(c, vr, &wr);
    c.wr = wr;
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
