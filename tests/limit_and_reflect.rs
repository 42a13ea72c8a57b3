//! fix nve/limit and fix wall/reflect. nve/limit is compared with LIGGGHTS 3.8 runs of the
//! same decks (`thermo_modify format float %.17g`); wall/reflect, which Debian's LIGGGHTS
//! lacks, with the reflection rule of its manual.
#![allow(clippy::excessive_precision)] // reference values are copied as LIGGGHTS printed them

mod common;
mod thermo_table;

use thermo_table::{close, tables};

use common::HERTZ_BOX as HEAD;

#[test]
fn nve_limit_caps_the_displacement_per_step_as_liggghts_does() {
    // Particle 2 starts at 300 m/s: capped to 0.00002 m / 1e-5 s = 2 m/s.
    let deck = format!(
        "{HEAD}create_atoms 1 single 0.0 0.0 0.02 units box
create_atoms 1 single 0.02 0.0 0.02 units box
set atom * diameter 0.01 density 2500
velocity all set 0.0 0.0 -1.0 units box
set atom 1 omegax 3.0
set atom 2 vx 300
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix zwall all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix integr all nve/limit absolute 0.00002
variable z1 equal z[1]
variable vz1 equal vz[1]
variable w1 equal omegax[1]
variable x2 equal x[2]
variable vx2 equal vx[2]
variable speed2 equal sqrt(vx[2]^2+vy[2]^2+vz[2]^2)
thermo_style custom step f_integr v_z1 v_vz1 v_w1 v_x2 v_vx2 v_speed2
thermo_modify format float %.17g
thermo 1
run 400
"
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let t = &tables(&run.stdout)[0];
    for step in 1..=400 {
        let dx = t.at(step, "x2") - t.at(step - 1, "x2");
        assert!(dx <= 0.00002 * (1.0 + 1e-12), "step {step}: moved {dx}");
        close(t.at(step, "speed2"), 2.0, 1e-12);
    }
    // Two capped updates per step for particle 2, none for particle 1 (1 m/s).
    assert_eq!(t.at(200, "integr"), 400.0);
    // LIGGGHTS 3.8 on the same deck.
    close(t.at(200, "z1"), 0.017980379999999938, 1e-14);
    close(t.at(200, "vz1"), -1.0196200000000424, 1e-14);
    close(t.at(200, "x2"), 0.023999849029198342, 1e-14);
    close(t.at(200, "vx2"), 1.9998279051070857, 1e-14);
    close(t.at(400, "x2"), 0.027999183364775707, 1e-14);
    close(t.at(400, "vx2"), 1.9994743778203548, 1e-14);
    assert_eq!(t.at(400, "w1"), 3.0);
}

#[test]
fn nve_limit_radius_ratio_leaves_the_rotation_alone_like_liggghts() {
    // A sphere sliding on the floor: wall friction gives a torque, but nve/limit does not
    // integrate rotation (LIGGGHTS 3.8: omegay stays 0, vx 0.42483235874211805 at step 100,
    // where nve/sphere gives omegay 36.16 and vx 0.42700891595665).
    let deck = format!(
        "{HEAD}create_atoms 1 single 0.0 0.0 0.0049 units box
set atom * diameter 0.01 density 2500
velocity all set 0.5 0.0 0.0 units box
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix zwall all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix integr all nve/limit radius_ratio 0.1
variable z1 equal z[1]
variable vx1 equal vx[1]
variable wy1 equal omegay[1]
thermo_style custom step f_integr v_z1 v_vx1 v_wy1
thermo_modify format float %.17g
thermo 100
run 200
"
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let t = &tables(&run.stdout)[0];
    assert_eq!(t.at(200, "wy1"), 0.0);
    assert_eq!(t.at(200, "integr"), 0.0);
    close(t.at(100, "z1"), 0.0049681750596747955, 1e-12);
    close(t.at(100, "vx1"), 0.42483235874211805, 1e-12);
    close(t.at(200, "vx1"), 0.41950999682549417, 1e-12);
}

#[test]
fn nve_limit_without_a_limit_style_is_an_error_as_in_liggghts() {
    let run = common::deck(&format!("{HEAD}fix integr all nve/limit 0.1\n"), &[]);
    assert_ne!(run.status, 0);
    assert!(
        run.stderr.contains("in.deck:18:")
            && run.stderr.contains("needs the limit style before XMAX"),
        "{}",
        run.stderr
    );
}

#[test]
fn wall_reflect_puts_particles_back_and_reverses_their_velocity() {
    // Particle 1 moves at +3 m/s toward xhi = 0.001234; particle 2 at -1 m/s in z toward
    // zlo EDGE (z = 0). No gravity, no contacts: free flight and mirror images.
    let deck = format!(
        "{HEAD}create_atoms 1 single 0.0 0.0 0.02 units box
create_atoms 1 single 0.02 0.0 0.0003 units box
set atom * diameter 0.01 density 2500
set atom 1 vx 3.0
set atom 2 vz -1.0
fix integr all nve/sphere
fix wr all wall/reflect xhi 0.001234 zlo EDGE
variable x1 equal x[1]
variable vx1 equal vx[1]
variable z2 equal z[2]
variable vz2 equal vz[2]
thermo_style custom step v_x1 v_vx1 v_z2 v_vz2
thermo_modify format float %.17g
thermo 1
run 100
"
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let t = &tables(&run.stdout)[0];
    for step in 0..=100 {
        let free = 3.0e-5 * step as f64;
        let (x, vx) = if free > 0.001234 {
            (0.001234 - (free - 0.001234), -3.0)
        } else {
            (free, 3.0)
        };
        assert!((t.at(step, "x1") - x).abs() < 1e-15, "step {step}");
        assert_eq!(t.at(step, "vx1"), vx, "step {step}");
        let free = 0.0003 - 1.0e-5 * step as f64;
        let (z, vz) = if free < 0.0 {
            (-free, 1.0)
        } else {
            (free, -1.0)
        };
        assert!((t.at(step, "z2") - z).abs() < 1e-15, "step {step}");
        assert_eq!(t.at(step, "vz2"), vz, "step {step}");
    }
}

#[test]
fn wall_reflect_rejects_periodic_dimensions_and_repeated_faces() {
    let periodic =
        HEAD.replace("boundary f f f", "boundary p f f") + "fix wr all wall/reflect xlo EDGE\n";
    let run = common::deck(&periodic, &[]);
    assert!(
        run.stderr.contains("in.deck:18:") && run.stderr.contains("periodic dimension"),
        "{}",
        run.stderr
    );
    let twice = format!("{HEAD}fix wr all wall/reflect zlo EDGE zlo 0.0\n");
    let run = common::deck(&twice, &[]);
    assert!(
        run.stderr.contains("face zlo is given twice"),
        "{}",
        run.stderr
    );
}
