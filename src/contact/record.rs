//! The per-contact record the sub-models share and the per-contact force accumulator
//! (docs/dev/liggghts-behaviour.md section 0).
//!
//! The kernel fills the geometric and kinematic part of a [`Contact`] (surface model
//! `default`), the normal model adds its stiffnesses and `Fn`, and the later models read
//! them. Every model *adds* into a [`Forces`] accumulator that starts at zero; the kernel then
//! adds the accumulator to the particle arrays (`f_i += dF_i`, ...), which fixes the
//! floating-point summation order LIGGGHTS uses.

use crate::engine::particles::Vec3;

/// The particle index stored in [`Contact::j`] for a particle-wall contact.
pub const WALL: usize = usize::MAX;

/// One contact (or near-contact) between particle `i` and partner `j` (a particle or a wall).
/// Notation of doc section 0: `d = x_i - x_j`, `n = d / r` points from j to i. Units SI.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Contact {
    /// Index of particle i.
    pub i: usize,
    /// Index of particle j, or [`WALL`].
    pub j: usize,
    /// Whether j is a wall (then `R_j`, `m_j` and the `j` outputs are unused).
    pub is_wall: bool,
    /// 0-based atom type of i.
    pub itype: usize,
    /// 0-based atom type of j (the wall's material type for walls).
    pub jtype: usize,
    /// Pair index into the per-type-pair tables: `itype * ntypes + jtype`.
    pub tp: usize,
    /// Whether histories may be updated (LIGGGHTS `computeflag && shearupdate`; false in the
    /// `run` setup force, doc 7.3).
    pub update: bool,
    /// Time step (s).
    pub dt: f64,
    /// `d = x_i - x_j` (m); for walls `d = -Δ`, Δ the vector from the centre to the wall.
    pub delta: Vec3,
    /// `|d|^2 = dx² + dy² + dz²` (m²), summed in that order.
    pub rsq: f64,
    /// Centre distance `r = sqrt(rsq)` (m); walls: `r_w = R_i - δ_w`.
    pub r: f64,
    /// `1 / r` (1/m).
    pub rinv: f64,
    /// Radius of i (m).
    pub radi: f64,
    /// Radius of j (m), 0 for walls.
    pub radj: f64,
    /// `R_i + R_j` (pairs) or `R_i` (walls) (m).
    pub radsum: f64,
    /// Overlap `δ = radsum - r` (m); negative for a gap (near contacts of wet models).
    pub deltan: f64,
    /// Unit normal `n = d · (1/r)` (component-wise product with `rinv`).
    pub en: Vec3,
    /// Relative velocity of the centres `v_r = v_i - v_j` (walls: `v_i - v_wall`) (m/s).
    pub vr: Vec3,
    /// Normal relative velocity `v_n = (v_i - v_j) · n` (m/s), negative when approaching.
    pub vn: f64,
    /// Relative tangential velocity at the contact point `v_tr = v_t + d × w` (m/s), doc 0.
    pub vtr: Vec3,
    /// Scaled relative spin `w = (c_i ω_i + c_j ω_j) / r` (pairs), `w = c_i ω_i / r_w`
    /// (walls) (1/s).
    pub wr: Vec3,
    /// Lever arm of i, `c_i = R_i - δ/2` (walls: `R_i - δ_w/2`) (m).
    pub cri: f64,
    /// Lever arm of j, `c_j = R_j - δ/2` (m), 0 for walls.
    pub crj: f64,
    /// Effective radius `R* = R_i R_j / (R_i + R_j)`, walls `R* = R_i` (m), doc 1.2.
    pub reff: f64,
    /// Effective mass `m* = m_i m_j / (m_i + m_j)`, walls `m* = m_i` (kg), doc 1.2.
    pub meff: f64,
    /// Mass of i (kg).
    pub mi: f64,
    /// Mass of j (kg), 0 for walls.
    pub mj: f64,
    /// Angular velocity of i (rad/s).
    pub omega_i: Vec3,
    /// Angular velocity of j (rad/s), zero for walls.
    pub omega_j: Vec3,
    /// Normal force `Fn` set by the normal model (N), incl. damping; cohesion with
    /// `tangential_reduce on` adds its force here (doc 5).
    pub fn_: f64,
    /// Normal stiffness set by the normal model (N/m).
    pub kn: f64,
    /// Tangential stiffness set by the normal model (N/m).
    pub kt: f64,
    /// Normal damping coefficient (kg/s).
    pub gamman: f64,
    /// Tangential damping coefficient (kg/s), 0 with `tangential_damping off`.
    pub gammat: f64,
}

/// Force and torque increments of one contact on i and j (LIGGGHTS `ForceData`): every model
/// adds into it in the order of doc section 0 and the kernel then adds it to the particles.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Forces {
    /// Force on i (N).
    pub fi: Vec3,
    /// Torque on i (N m).
    pub ti: Vec3,
    /// Force on j (N), unused for walls.
    pub fj: Vec3,
    /// Torque on j (N m), unused for walls.
    pub tj: Vec3,
}

impl Forces {
    /// Adds a force of magnitude `f` along the normal: `F_i += f n`, `F_j += -(f n)`
    /// (pairs); for primitive walls `F_i += (f · area_ratio) n` with `area_ratio = 1`
    /// (doc 1.3, 5). Positive `f` pushes the surfaces apart.
    #[inline(always)]
    pub fn add_normal(&mut self, c: &Contact, f: f64) {
        let fx = f * c.en.x;
        let fy = f * c.en.y;
        let fz = f * c.en.z;
        self.fi.x += fx;
        self.fi.y += fy;
        self.fi.z += fz;
        if !c.is_wall {
            self.fj.x += -fx;
            self.fj.y += -fy;
            self.fj.z += -fz;
        }
    }

    /// Adds a tangential force `Ft` at the contact point (doc 3.1 step 5):
    /// `F_i += Ft`, `F_j += -Ft`, `τ = n × Ft`, `T_i += -c_i τ`, `T_j += -c_j τ`
    /// (walls: i only, `area_ratio = 1`).
    #[inline(always)]
    pub fn add_tangential(&mut self, c: &Contact, ft: Vec3) {
        let n = c.en;
        let tor1 = n.y * ft.z - n.z * ft.y;
        let tor2 = n.z * ft.x - n.x * ft.z;
        let tor3 = n.x * ft.y - n.y * ft.x;
        self.fi.x += ft.x;
        self.fi.y += ft.y;
        self.fi.z += ft.z;
        self.ti.x += -c.cri * tor1;
        self.ti.y += -c.cri * tor2;
        self.ti.z += -c.cri * tor3;
        if !c.is_wall {
            self.fj.x += -ft.x;
            self.fj.y += -ft.y;
            self.fj.z += -ft.z;
            self.tj.x += -c.crj * tor1;
            self.tj.y += -c.crj * tor2;
            self.tj.z += -c.crj * tor3;
        }
    }

    /// Adds a rolling-resistance torque `M` (doc 4): `T_i -= M`, `T_j += M`.
    #[inline(always)]
    pub fn add_rolling(&mut self, c: &Contact, m: Vec3) {
        self.ti.x -= m.x;
        self.ti.y -= m.y;
        self.ti.z -= m.z;
        if !c.is_wall {
            self.tj.x += m.x;
            self.tj.y += m.y;
            self.tj.z += m.z;
        }
    }
}

/// `a · b` summed as `a_x b_x + a_y b_y + a_z b_z` (the order LIGGGHTS uses).
#[inline(always)]
pub fn dot3(a: &Vec3, b: &Vec3) -> f64 {
    a.x * b.x + a.y * b.y + a.z * b.z
}

/// `|a| = sqrt(a_x² + a_y² + a_z²)`.
#[inline(always)]
pub fn norm3(a: &Vec3) -> f64 {
    dot3(a, a).sqrt()
}

/// The tangential part `a - n (a · n)` of `a` (each component `a_k - n_k s`, `s = a · n`).
#[inline(always)]
pub fn remove_normal(a: &Vec3, n: &Vec3) -> Vec3 {
    let s = dot3(a, n);
    Vec3::new(a.x - n.x * s, a.y - n.y * s, a.z - n.z * s)
}
