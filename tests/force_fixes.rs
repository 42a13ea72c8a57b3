//! fix setforce, addforce, viscous and freeze: deck runs against the analytic motion and
//! against LIGGGHTS 3.8 runs of the same decks (numbers printed by `liggghts` with
//! `thermo_modify format float %.17g`).
#![allow(clippy::excessive_precision)] // reference values are copied as LIGGGHTS printed them

mod common;
mod thermo_table;

use thermo_table::{close, tables};

use common::HERTZ_BOX as HEAD;

/// Velocity after `steps` velocity-Verlet steps of a particle of mass `m` under
/// `F = -gamma v + f_ext`, the drag evaluated with the half-step velocity as the run loop
/// does (forces of set-up from the initial velocity).
fn verlet_drag(v0: f64, gamma: f64, f_ext: f64, m: f64, steps: usize) -> f64 {
    let dtf = 0.5 * 1.0e-5;
    let (mut v, mut f) = (v0, -gamma * v0 + f_ext);
    for _ in 0..steps {
        v += dtf / m * f;
        f = -gamma * v + f_ext;
        v += dtf / m * f;
    }
    v
}

/// Mass of a sphere of diameter 1 cm and density 2500, as `set` computes it.
fn mass() -> f64 {
    4.0 * std::f64::consts::PI / 3.0 * 0.005 * 0.005 * 0.005 * 2500.0
}

const FORCES: &str = "
create_atoms 1 single 0.0 0.0 0.02 units box
create_atoms 1 single 0.02 0.0 0.02 units box
create_atoms 1 single -0.02 0.0 0.02 units box
set atom * diameter 0.01 density 2500
velocity all set 0.1 0.2 0.3 units box
group g1 id 1
group g2 id 2
group g3 id 3
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix sf g1 setforce NULL 0.0 0.001
fix af g2 addforce 0.001 -0.002 0.003
fix vi g3 viscous 0.01
fix integr all nve/sphere
variable x1 equal x[1]
variable y1 equal y[1]
variable z1 equal z[1]
variable vx1 equal vx[1]
variable vz1 equal vz[1]
variable x2 equal x[2]
variable z2 equal z[2]
variable vz2 equal vz[2]
variable x3 equal x[3]
variable vx3 equal vx[3]
variable vz3 equal vz[3]
thermo_style custom step f_sf[1] f_sf[2] f_sf[3] f_af f_af[1] f_af[3] v_x1 v_y1 v_z1 v_vx1 v_vz1 v_x2 v_z2 v_vz2 v_x3 v_vx3 v_vz3
thermo_modify format float %.17g
thermo 500
run 1000
";

#[test]
fn setforce_addforce_and_viscous_move_particles_as_the_forces_say() {
    let run = common::deck(&format!("{HEAD}{FORCES}"), &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let t = &tables(&run.stdout)[0];
    let m = mass();
    let g = 9.81;
    for step in [500, 1000] {
        let time = step as f64 * 1.0e-5;
        // setforce NULL 0 0.001 replaces gravity: x and y drift, z accelerates upwards.
        close(t.at(step, "x1"), 0.1 * time, 1e-12);
        close(t.at(step, "y1"), 0.2 * time, 1e-12);
        let az = 0.001 / m;
        close(
            t.at(step, "z1"),
            0.02 + 0.3 * time + 0.5 * az * time * time,
            1e-12,
        );
        close(t.at(step, "vz1"), 0.3 + az * time, 1e-12);
        // addforce: constant F + m g (velocity Verlet is exact for a constant force).
        let (ax, az) = (0.001 / m, (0.003 - m * g) / m);
        close(
            t.at(step, "x2"),
            0.02 + 0.1 * time + 0.5 * ax * time * time,
            1e-12,
        );
        close(
            t.at(step, "z2"),
            0.02 + 0.3 * time + 0.5 * az * time * time,
            1e-12,
        );
        close(t.at(step, "vz2"), 0.3 + az * time, 1e-12);
        // viscous: dv/dt = -(gamma/m) v (+ g in z); the drag uses the half-step velocity,
        // so the discrete motion lags the exponential at first order in gamma dt / m.
        let k = 0.01 / m;
        close(t.at(step, "vx3"), 0.1 * (-k * time).exp(), 1e-5);
        let vz = -g / k + (0.3 + g / k) * (-k * time).exp();
        close(t.at(step, "vz3"), vz, 1e-4);
        let steps = step as usize;
        close(
            t.at(step, "vx3"),
            verlet_drag(0.1, 0.01, 0.0, m, steps),
            1e-13,
        );
        close(
            t.at(step, "vz3"),
            verlet_drag(0.3, 0.01, -m * g, m, steps),
            1e-13,
        );
    }
    // The vectors: force before the fix acted (gravity only), addforce's energy -sum(x.F).
    close(t.at(0, "sf[3]"), -m * g, 1e-15);
    assert_eq!(t.at(0, "sf[1]"), 0.0);
    close(t.at(0, "af"), -(0.02 * 0.001 + 0.02 * 0.003), 1e-15);
    close(t.at(0, "af[3]"), -m * g, 1e-15);

    // LIGGGHTS 3.8 on the same deck.
    let liggghts = [
        (1000, "af", -8.5063260608789128e-05),
        (1000, "z1", 0.023038197186342237),
        (1000, "vz1", 0.30763943726844739),
        (1000, "x2", 0.021038197186342106),
        (1000, "z2", 0.02262409155902621),
        (1000, "vz2", 0.22481831180524131),
        (1000, "x3", -0.019037244186008485),
        (1000, "vx3", 0.092644806541695018),
        (1000, "vz3", 0.18348446828595821),
        (500, "vx3", 0.096252172275162681),
    ];
    for (step, column, value) in liggghts {
        close(t.at(step, column), value, 1e-13);
    }
}

#[test]
fn viscous_scale_changes_gamma_per_type() {
    let deck = HEAD
        .replace("create_box 1 reg", "create_box 2 reg")
        .replace("peratomtype 5.e6", "peratomtype 5.e6 5.e6")
        .replace("peratomtype 0.45", "peratomtype 0.45 0.45")
        .replace("peratomtypepair 1 0.5", "peratomtypepair 2 0.5 0.5 0.5 0.5")
        + "create_atoms 1 single 0.0 0.0 0.02 units box
create_atoms 2 single 0.02 0.0 0.02 units box
set atom * diameter 0.01 density 2500
velocity all set 0.1 0.0 0.0 units box
fix vi all viscous 0.01 scale 2 3.0
fix integr all nve/sphere
variable v1 equal vx[1]
variable v2 equal vx[2]
thermo_style custom step v_v1 v_v2
thermo 1000
run 1000
";
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let t = &tables(&run.stdout)[0];
    close(
        t.at(1000, "v1"),
        verlet_drag(0.1, 0.01, 0.0, mass(), 1000),
        1e-8,
    );
    close(
        t.at(1000, "v2"),
        verlet_drag(0.1, 0.03, 0.0, mass(), 1000),
        1e-8,
    );
}

#[test]
fn frozen_particles_stay_still_under_gravity_and_contacts() {
    // Particles 1 and 2 overlap by 0.1 mm and are frozen; particle 3 falls on particle 2.
    let deck = format!(
        "{HEAD}create_atoms 1 single 0.0 0.0 0.02 units box
create_atoms 1 single 0.0 0.0 0.0299 units box
create_atoms 1 single 0.0 0.0 0.045 units box
set atom * diameter 0.01 density 2500
set atom 3 vz -0.5
group fr id 1 2
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix fz fr freeze
fix integr all nve/sphere
variable z1 equal z[1]
variable z2 equal z[2]
variable vz2 equal vz[2]
variable vz3 equal vz[3]
thermo_style custom step f_fz[1] f_fz[3] v_z1 v_z2 v_vz2 v_vz3
thermo_modify format float %.17g
thermo 1000
run 4000
"
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let t = &tables(&run.stdout)[0];
    for step in [0, 1000, 2000, 3000, 4000] {
        assert_eq!(t.at(step, "z1"), 0.02);
        assert_eq!(t.at(step, "z2"), 0.0299);
        assert_eq!(t.at(step, "vz2"), 0.0);
    }
    // Before zeroing, the frozen pair's contact forces cancel: gravity remains.
    close(t.at(0, "fz[3]"), -2.0 * mass() * 9.81, 1e-12);
    assert_eq!(t.at(0, "fz[1]"), 0.0);
    // Particle 3 bounced off the frozen particle 2.
    assert!(
        t.last("vz3") > 0.0,
        "particle 3 should move up after the impact"
    );
}

#[test]
fn freeze_keeps_velocities_as_liggghts_does() {
    // LIGGGHTS 3.8: a frozen particle with a velocity keeps drifting (x[1] = 1e-4 after 100
    // steps at 0.1 m/s) and keeps its spin (omegax 3).
    let deck = format!(
        "{HEAD}create_atoms 1 single 0.0 0.0 0.02 units box
set atom * diameter 0.01 density 2500
velocity all set 0.1 0.0 -1.0 units box
set atom 1 omegax 3.0
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix fz all freeze
fix integr all nve/sphere
variable x1 equal x[1]
variable vz1 equal vz[1]
variable w1 equal omegax[1]
thermo_style custom step v_x1 v_vz1 v_w1
thermo 100
run 100
"
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let t = &tables(&run.stdout)[0];
    close(t.at(100, "x1"), 1e-4, 1e-12);
    assert_eq!(t.at(100, "vz1"), -1.0);
    assert_eq!(t.at(100, "w1"), 3.0);
}

#[test]
fn a_second_freeze_fix_is_an_error_at_its_line() {
    let run = common::deck(
        &format!("{HEAD}fix a all freeze\nfix a all freeze\nfix b all freeze\n"),
        &[],
    );
    assert_ne!(run.status, 0);
    assert!(
        run.stderr.contains("in.deck:20:")
            && run
                .stderr
                .contains("only one fix freeze may exist, and fix 'a' is one"),
        "{}",
        run.stderr
    );
}

#[test]
fn setforce_with_a_region_acts_only_inside_it() {
    let deck = format!(
        "{HEAD}create_atoms 1 single 0.0 0.0 0.02 units box
create_atoms 1 single 0.0 0.0 0.07 units box
set atom * diameter 0.01 density 2500
region low block INF INF INF INF 0.0 0.05 units box
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix sf all setforce 0.0 0.0 0.0 region low
fix integr all nve/sphere
variable z1 equal z[1]
variable z2 equal z[2]
thermo_style custom step v_z1 v_z2
thermo_modify format float %.17g
thermo 100
run 100
"
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let t = &tables(&run.stdout)[0];
    assert_eq!(t.at(100, "z1"), 0.02);
    close(t.at(100, "z2"), 0.07 - 0.5 * 9.81 * 1e-6, 1e-12);
}
