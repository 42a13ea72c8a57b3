//! Surface model `default`: contact detection quantities and relative kinematics of two
//! spheres or a sphere and a primitive wall (docs/dev/liggghts-behaviour.md sections 0, 1.4;
//! manual gran_model_hertz "contactradius = particle radius - 0.5 * delta_n").
//!
//! Only `surface default` exists in wetdem; it is not a type parameter of the kernel.

use super::record::{dot3, Contact};
use crate::engine::particles::Vec3;

/// Fills the kinematic part of a touching pair record (doc 0, evaluated in this order):
/// `n = d (1/r)`; `v_r = v_i - v_j`; `v_n = v_r · n`; `v_t = v_r - v_n n`;
/// `δ = (R_i + R_j) - r`; `c_i = R_i - δ/2`, `c_j = R_j - δ/2`;
/// `w = (c_i ω_i + c_j ω_j) (1/r)`; `v_tr = v_t - (w × d)` (component form of doc 0).
/// Expects `delta`, `r`, `rinv`, `radi`, `radj`, `radsum`, `omega_i`, `omega_j` set.
#[inline(always)]
pub fn pair_kinematics(c: &mut Contact, v_i: &Vec3, v_j: &Vec3) {
    let rinv = c.rinv;
    c.en = Vec3::new(c.delta.x * rinv, c.delta.y * rinv, c.delta.z * rinv);
    let vr = Vec3::new(v_i.x - v_j.x, v_i.y - v_j.y, v_i.z - v_j.z);
    c.vr = vr;
    c.vn = dot3(&vr, &c.en);
    c.deltan = c.radsum - c.r;
    c.cri = c.radi - 0.5 * c.deltan;
    c.crj = c.radj - 0.5 * c.deltan;
    let wr = Vec3::new(
        (c.cri * c.omega_i.x + c.crj * c.omega_j.x) * rinv,
        (c.cri * c.omega_i.y + c.crj * c.omega_j.y) * rinv,
        (c.cri * c.omega_i.z + c.crj * c.omega_j.z) * rinv,
    );
    finish(c, &vr, wr);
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
/// (1/s): `v_t = v_r - v_n n`, then `v_tr,x = v_t,x - (d_z w_y - d_y w_z)` and cyclic
/// (doc 0), with `n`, `v_n` and `d` from the record (m/s).
#[inline(always)]
pub fn tangential_velocity(c: &Contact, vr: &Vec3, wr: &Vec3) -> Vec3 {
    let n = c.en;
    let vn = c.vn;
    let vt = Vec3::new(vr.x - vn * n.x, vr.y - vn * n.y, vr.z - vn * n.z);
    let d = c.delta;
    Vec3::new(
        vt.x - (d.z * wr.y - d.y * wr.z),
        vt.y - (d.x * wr.z - d.z * wr.x),
        vt.z - (d.y * wr.x - d.x * wr.y),
    )
}
