//! Contact mechanics against closed-form results: decks run through the binary, one sphere
//! (radius R = 5 mm, density 2500 kg/m³, so m = 4/3 π R³ ρ = 1.309e-3 kg) against a
//! `fix wall/gran ... zplane 0` of the same material (Y = 5e7 Pa, ν = 0.3).
//!
//! Effective properties for a sphere on a wall (gran_model_hertz.html, doc 1.2 of
//! docs/dev/liggghts-behaviour.md): `R* = R`, `m* = m`,
//! `1/E* = (1-ν²)/Y + (1-ν²)/Y`, so `E* = Y / (2 (1-ν²)) = 2.7473e7 Pa`.

mod common;
mod thermo_table;

use thermo_table::tables;

const RADIUS: f64 = 0.005;
const DENSITY: f64 = 2500.0;
const YOUNG: f64 = 5.0e7;
const POISSON: f64 = 0.3;

/// A deck with one sphere at height `z0` moving at (vx0, 0, vz0), the wall model `model`,
/// restitution `e`, friction `mu`, timestep `dt`; `extra` lines before `run steps`. Thermo
/// every `every` steps: step, z, vx, vz, omegay of the particle.
#[allow(clippy::too_many_arguments)]
fn deck(
    model: &str,
    e: f64,
    mu: f64,
    z0: f64,
    v0: (f64, f64),
    dt: f64,
    every: u64,
    steps: u64,
    extra: &str,
) -> String {
    format!(
        "atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region reg block -0.5 0.5 -0.05 0.05 -0.01 0.05 units box
create_box 1 reg
neighbor 0.002 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype {YOUNG}
fix m2 all property/global poissonsRatio peratomtype {POISSON}
fix m3 all property/global coefficientRestitution peratomtypepair 1 {e}
fix m4 all property/global coefficientFriction peratomtypepair 1 {mu}
fix m5 all property/global characteristicVelocity scalar 1.0
pair_style gran model {model} tangential history
pair_coeff * *
timestep {dt}
create_atoms 1 single 0 0 {z0} units box
set atom 1 diameter {d} density {DENSITY} vx {vx} vz {vz}
fix wall all wall/gran model {model} tangential history primitive type 1 zplane 0.0
fix integr all nve/sphere
{extra}
variable z equal z[1]
variable vx equal vx[1]
variable vz equal vz[1]
variable wy equal omegay[1]
thermo_style custom step v_z v_vx v_vz v_wy
thermo_modify format float %.15g
thermo {every}
run {steps}
",
        d = 2.0 * RADIUS,
        vx = v0.0,
        vz = v0.1,
    )
}

/// Rows (step, z, vx, vz, omegay) of the deck's run.
fn rows(text: &str) -> Vec<Vec<f64>> {
    let run = common::deck(text, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let mut t = tables(&run.stdout);
    assert_eq!(t.len(), 1, "one thermo table");
    t.remove(0).rows
}

/// Speed after a head-on impact at 1 m/s without gravity, divided by the impact speed.
fn rebound_ratio(model: &str, e: f64) -> f64 {
    // Start 0.1 mm above contact; the contact lasts ~0.6 ms (see the contact-time test), so
    // 2 ms at dt = 1e-7 s (~6000 steps per contact) covers approach, contact and flight.
    let rows = rows(&deck(
        model,
        e,
        0.0,
        RADIUS + 1.0e-4,
        (0.0, -1.0),
        1.0e-7,
        1000,
        20000,
        "",
    ));
    let last = rows.last().unwrap();
    assert!(
        last[1] > RADIUS,
        "the sphere has left the wall: z = {}",
        last[1]
    );
    last[3] / 1.0
}

/// Hooke (`model hooke`): the linear spring-dashpot `F = kn δ - γn v_n` with
/// `γn = sqrt(4 m* kn / (1 + (π / ln e)²))` (gran_model_hooke.html) is a damped oscillator of
/// damping ratio `ζ = -ln e / sqrt(ln² e + π²)`; it leaves the wall (δ = 0) after half a
/// damped period with `v_out / v_in = exp(-π ζ / sqrt(1 - ζ²)) = e` exactly (the force may
/// turn attractive before δ = 0, which LIGGGHTS allows without `limitForce`). Tolerance 1%
/// (the figure); the time discretisation with ~6000 steps per contact errs by < 1e-3.
#[test]
fn hooke_rebound_gives_the_requested_restitution() {
    for e in [0.3, 0.5, 0.9] {
        let ratio = rebound_ratio("hooke", e);
        assert!(
            (ratio - e).abs() < 0.01 * e,
            "hooke e = {e}: rebound ratio {ratio}"
        );
    }
}

/// Hertz (`model hertz`): `F = kn δ - γn v_n` with `kn = 4/3 E* sqrt(R* δ)` and
/// `γn = -2 sqrt(5/6) β sqrt(Sn m*)`, `Sn = 2 E* sqrt(R* δ)`, `β = ln e / sqrt(ln² e + π²)`
/// (gran_model_hertz.html). The damping grows as δ^(1/4) (Tsuji et al., Powder Technol. 71
/// (1992) 239), so the restitution coefficient does not depend on the impact speed; the
/// sqrt(5/6) factor maps the requested e onto it (Antypov & Elliott, EPL 94 (2011) 50004,
/// show the mapping is close, not exact). Tolerance 1% (the figure); the runs give
/// 0.29998, 0.49999 and 0.90000, bit for bit what LIGGGHTS 3.8 prints for this deck.
#[test]
fn hertz_rebound_gives_the_requested_restitution() {
    for e in [0.3, 0.5, 0.9] {
        let ratio = rebound_ratio("hertz", e);
        assert!(
            (ratio - e).abs() < 0.01 * e,
            "hertz e = {e}: rebound ratio {ratio}"
        );
    }
}

/// Elastic Hertz contact time (Johnson, Contact Mechanics (1985) §11.1): for
/// `F = 4/3 E* sqrt(R*) δ^(3/2)` and impact speed v, energy conservation gives the maximum
/// overlap `δmax = (15 m* v² / (16 E* sqrt(R*)))^(2/5)` and the duration
/// `tc = 2.9432 δmax / v = 2.868 (m*² / (R* E*² v))^(1/5)`, quoted as 2.87 (...)^(1/5).
/// With m* = 1.309e-3 kg, R* = 5e-3 m, E* = 2.7473e7 Pa, v = 1 m/s: tc = 6.1e-4 s.
///
/// Measured with `coefficientRestitution 1` (no damping) as the time between the last
/// sample before contact and the first after, sampled every step at dt = 1e-7 s
/// (~6000 samples per contact, resolution 2e-4 relative). Tolerance 0.5%: 2.87 rounds
/// 2.868 (0.07%), plus the sampling.
#[test]
fn hertz_contact_time_matches_the_analytic_value() {
    let rows = rows(&deck(
        "hertz",
        1.0,
        0.0,
        RADIUS + 1.0e-5,
        (0.0, -1.0),
        1.0e-7,
        1,
        8000,
        "",
    ));
    let touching: Vec<f64> = rows
        .iter()
        .filter(|r| r[1] < RADIUS)
        .map(|r| r[0])
        .collect();
    let (first, last) = (touching[0], *touching.last().unwrap());
    assert!(
        rows.last().unwrap()[1] > RADIUS,
        "the contact ended within the run"
    );
    let measured = (last - first + 1.0) * 1.0e-7;
    let m = 4.0 / 3.0 * std::f64::consts::PI * RADIUS.powi(3) * DENSITY;
    let e_star = YOUNG / (2.0 * (1.0 - POISSON * POISSON));
    let analytic = 2.87 * (m * m / (RADIUS * e_star * e_star * 1.0)).powf(0.2);
    assert!(
        (measured - analytic).abs() < 5.0e-3 * analytic,
        "contact time {measured} s, analytic {analytic} s"
    );
    // Elastic: the sphere leaves at the impact speed (energy conserved to 0.1%).
    assert!((rows.last().unwrap()[3] - 1.0).abs() < 1.0e-3);
}

/// A sphere put on the plane sliding at v0 = 1 m/s without spin, under gravity g = 9.81 and
/// Coulomb friction μ = 0.3: friction `μ m g` decelerates the centre (`dv/dt = -μ g`) and
/// spins the sphere up (`I dω/dt = μ m g R`, I = 2/5 m R²) until the contact point is at
/// rest, `v = ω R`. Angular momentum about the contact point, `m v R + I ω`, is conserved
/// throughout (the contact force acts there), so `m v0 R = m v R + 2/5 m R v` and
/// `v = 5/7 v0 = 0.714286 m/s`, reached after `t = 2 v0 / (7 μ g) = 0.097 s`.
///
/// The sphere starts at the equilibrium overlap of the Hertz wall (δ = (3 m g / (4 E*
/// sqrt(R)))^(2/3) = 1.28e-6 m) with e = 0.1, so it does not bounce. Averaged over the last
/// 0.05 s of a 0.2 s run. Tolerance 0.5%: the tangential spring stores a little elastic
/// displacement while sticking (`Ft / kt ~ 1e-7 m` against the 0.1 m slid), which shifts
/// the speed by far less; no rolling friction is modelled.
#[test]
fn a_sliding_sphere_ends_rolling_at_five_sevenths_of_its_speed() {
    let m = 4.0 / 3.0 * std::f64::consts::PI * RADIUS.powi(3) * DENSITY;
    let e_star = YOUNG / (2.0 * (1.0 - POISSON * POISSON));
    let overlap = (3.0 * m * 9.81 / (4.0 * e_star * RADIUS.sqrt())).powf(2.0 / 3.0);
    let gravity = "fix gravi all gravity 9.81 vector 0.0 0.0 -1.0";
    let text = deck(
        "hertz",
        0.1,
        0.3,
        RADIUS - overlap,
        (1.0, 0.0),
        2.0e-6,
        1000,
        100000,
        gravity,
    );
    let rows = rows(&text);
    let tail: Vec<&Vec<f64>> = rows.iter().filter(|r| r[0] >= 75000.0).collect();
    let v = tail.iter().map(|r| r[2]).sum::<f64>() / tail.len() as f64;
    let w = tail.iter().map(|r| r[4]).sum::<f64>() / tail.len() as f64;
    assert!(
        (v - 5.0 / 7.0).abs() < 5.0e-3 * 5.0 / 7.0,
        "final speed {v}"
    );
    // Rolling without slipping: v = ω_y R (positive ω_y rolls towards +x).
    assert!(
        (w * RADIUS - v).abs() < 5.0e-3 * v,
        "ω R = {} vs v = {v}",
        w * RADIUS
    );
}
