//! fix adapt atom diameter: radii follow the variable at every set-up and every N steps,
//! before the step's contact forces, mass following the density. Reference: LIGGGHTS 3.8 on
//! the same decks (`thermo_modify format float %.17g`). Radii are compared exactly (the same
//! `0.5 d`); masses within 1e-15 (the sphere-volume rounding); forces within 1e-9.
#![allow(clippy::excessive_precision)] // reference values are copied as LIGGGHTS printed them

mod common;
mod thermo_table;

use common::HERTZ_BOX;
use thermo_table::{close, tables, Table};

/// Two spheres of 10 mm on the z axis, 0.2 mm apart, in common::HERTZ_BOX.
const SPHERES: &str = "create_atoms 1 single 0.0 0.0 0.02 units box
create_atoms 1 single 0.0 0.0 0.0302 units box
set atom * diameter 0.01 density 2500
fix integr all nve/sphere
compute rad all property/atom radius
compute ms all property/atom mass
";

const OUTPUT: &str = "variable r1 equal c_rad[1]
variable m1 equal c_ms[1]
variable f1 equal fz[1]
variable z1 equal z[1]
thermo_style custom step v_r1 v_m1 v_f1 v_z1
thermo_modify format float %.17g
thermo 1
";

/// Runs HERTZ_BOX + SPHERES + `adapt` + OUTPUT + `runs`.
fn tables_of(adapt: &str, runs: &str) -> Vec<Table> {
    let run = common::deck(&format!("{HERTZ_BOX}{SPHERES}{adapt}{OUTPUT}{runs}"), &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    tables(&run.stdout)
}

/// (step, r1, m1, f1, z1) rows as LIGGGHTS printed them.
type Row = (i64, f64, f64, f64, f64);

fn compare(t: &Table, rows: &[Row]) {
    for &(step, r, m, f, z) in rows {
        assert_eq!(t.at(step, "r1"), r, "radius at step {step}");
        close(t.at(step, "m1"), m, 1e-15);
        if f == 0.0 {
            assert_eq!(t.at(step, "f1"), 0.0, "force at step {step}");
        } else {
            close(t.at(step, "f1"), f, 1e-9);
        }
        close(t.at(step, "z1"), z, 1e-12);
    }
}

#[test]
fn atom_style_variable_grows_the_radii_at_set_up_and_every_n_steps() {
    // The packing tutorial's form: each application multiplies the radius by 1.01.
    let t = tables_of(
        "variable d atom 1.01*2.*c_rad\nfix grow all adapt 3 atom diameter v_d\n",
        "run 7\nrun 3\n",
    );
    compare(
        &t[0],
        &[
            (0, 0.0050499999999999998, 0.0013486608552442571, 0.0, 0.02),
            (2, 0.0050499999999999998, 0.0013486608552442571, 0.0, 0.02),
            // Step 3: grown before the forces: the pair (gap 0.2 mm at 0.0101 diameter)
            // touches at once.
            (
                3,
                0.0051005,
                0.0013895266278190137,
                -0.00021107628004156468,
                0.02,
            ),
            (
                5,
                0.0051005,
                0.0013895266278190137,
                -0.00020992797810182289,
                0.01999999995446948,
            ),
            (
                6,
                0.0051515049999999998,
                0.0014316306741685573,
                -0.22177235225804698,
                0.019999999909021599,
            ),
            (
                7,
                0.0051515049999999998,
                0.0014316306741685573,
                -0.21981919329851271,
                0.019999984372682366,
            ),
        ],
    );
    // The second run's set-up applies it again at step 7, then step 9.
    compare(
        &t[1],
        &[
            (
                7,
                0.0052030200499999998,
                0.0014750105152265386,
                -0.62700134648232009,
                0.019999984372682366,
            ),
            (
                8,
                0.0052030200499999998,
                0.0014750105152265386,
                -0.62351745962442251,
                0.019999939904980533,
            ),
            (
                9,
                0.0052550502504999999,
                0.0015197048088484179,
                -1.1541619984133729,
                0.019999853165209913,
            ),
            (
                10,
                0.0052550502504999999,
                0.0015197048088484179,
                -1.1399416928989692,
                0.019999690478979711,
            ),
        ],
    );
}

#[test]
fn equal_style_variable_sets_every_diameter() {
    let t = tables_of(
        "variable d equal 0.0101+0.0001*step\nfix grow all adapt 3 atom diameter v_d reset yes\n",
        "run 7\nrun 3\n",
    );
    compare(
        &t[0],
        &[
            (0, 0.0050499999999999998, 0.0013486608552442571, 0.0, 0.02),
            (
                3,
                0.0051999999999999998,
                0.0014724435327865119,
                -0.60280899067317983,
                0.02,
            ),
            (
                6,
                0.0053499999999999997,
                0.0016035775371381668,
                -2.3903519811739744,
                0.019999756081067108,
            ),
        ],
    );
    // reset yes does not restore the diameters (LIGGGHTS 3.8): set-up of run 2 at step 7.
    compare(
        &t[1],
        &[
            (
                7,
                0.0053999999999999994,
                0.0016489591520162101,
                -3.1143358873187963,
                0.019999485492353954,
            ),
            (
                10,
                0.0054999999999999997,
                0.0017422749258033388,
                -4.7121938974680884,
                0.01999752031616548,
            ),
        ],
    );
}

#[test]
fn n_zero_adapts_only_at_set_up() {
    let t = tables_of(
        "variable d atom 1.01*2.*c_rad\nfix grow all adapt 0 atom diameter v_d\n",
        "run 7\nrun 3\n",
    );
    assert_eq!(t[0].at(7, "r1"), 0.0050499999999999998);
    assert_eq!(t[1].at(10, "r1"), 0.0051005);
}

#[test]
fn growth_in_a_packing_triggers_neighbour_rebuilds_and_keeps_contacts() {
    // Two particles at rest 3 mm apart (gap > the 2 mm skin is not listed at set-up)
    // grow by 1 % per application until they touch: the list must follow the growth.
    // HERTZ_BOX with a 1 mm skin.
    let head = HERTZ_BOX.replace("neighbor 0.002 bin", "neighbor 0.001 bin");
    let deck = &format!(
        "{head}create_atoms 1 single 0.0 0.0 0.02 units box
create_atoms 1 single 0.0 0.0 0.033 units box
set atom * diameter 0.01 density 2500
fix integr all nve/sphere
compute rad all property/atom radius
variable d atom 1.01*2.*c_rad
fix grow all adapt 10 atom diameter v_d
variable r1 equal c_rad[1]
variable v1 equal vz[1]
thermo_style custom step v_r1 v_v1
thermo_modify format float %.17g
thermo 300
run 300
"
    );
    let run = common::deck(deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let t = &tables(&run.stdout)[0];
    // 31 applications (set-up and steps 10..300): r = 0.005 * 1.01^31 = 6.8 mm > 6.5 mm.
    close(t.at(300, "r1"), 0.005 * 1.01f64.powi(31), 1e-12);
    assert!(
        t.at(300, "v1") < 0.0,
        "the grown particles push each other apart"
    );
}

#[test]
fn adapt_errors() {
    let run = common::deck(
        &format!("{HERTZ_BOX}{SPHERES}fix grow all adapt 1 atom diameter v_nope\nrun 1\n"),
        &[],
    );
    assert_ne!(run.status, 0);
    assert!(
        run.stderr
            .contains("fix grow (adapt): variable 'nope' is not defined"),
        "{}",
        run.stderr
    );
    let run = common::deck(
        &format!("{HERTZ_BOX}{SPHERES}variable d equal -1\nfix grow all adapt 1 atom diameter v_d\nrun 1\n"),
        &[],
    );
    assert!(
        run.stderr
            .contains("gives the diameter -1 to particle 1 at step 0"),
        "{}",
        run.stderr
    );
    let run = common::deck(
        &format!("{HERTZ_BOX}{SPHERES}fix grow all adapt 1 pair soft a * * v_d\n"),
        &[],
    );
    assert!(
        run.stderr.contains("not supported yet: fix adapt pair"),
        "{}",
        run.stderr
    );
}
