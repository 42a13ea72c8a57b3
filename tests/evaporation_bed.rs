//! `fix liquidtransport/evaporation` in beds: liquid bridges, heat conduction from a hot
//! floor, evaporation and insertion acting together. What must hold whatever the dynamics:
//! no NaN, no negative liquid, and the liquid ledger closed to round-off
//! (on particles + evaporated + deleted = supplied, decision 16).

mod thermo_table;

use thermo_table::{close, tables, Table};

mod common;

/// A periodic 22 x 22 mm column of 2 mm wet spheres (easo bridges, conduction) on a floor at
/// `floor` K that shears at 0.3 m/s (so that bridges break and pass liquid on); the particles start at 325 K and evaporate with `fix_args` at 330 K.
/// `lattice` fills the lower 13 mm of the box with an sc lattice (600 particles); thermo
/// every `every` steps with the ledger (`liq`, `evap`, `sup`, `imb`) and the content range.
/// The pair style comes before surfaceLiquidContentInitial, as in many LIGGGHTS decks: the
/// evaporation fix then fills the contents the pair style created without it.
fn bed(fix_args: &str, floor: f64, steps: u64, every: u64) -> String {
    let header = common::GranularBox {
        boundary: "p p f",
        block: "0 0.022 0 0.022 0 0.04",
        skin: 0.0005,
        friction: 0.3,
        pair: "gran model hertz tangential history cohesion easo/capillary/viscous",
        ..common::SMALL_BOX
    }
    .deck();
    format!(
        "{header}fix lb1 all property/global surfaceLiquidContentInitial scalar 0.01
fix lb2 all property/global surfaceTension scalar 0.072
fix lb3 all property/global fluidViscosity scalar 0.001
fix lb4 all property/global contactAngle peratomtype 30
fix lb5 all property/global minSeparationDistanceRatio scalar 1.01
fix lb6 all property/global maxSeparationDistanceRatio scalar 1.1
timestep 1.0e-5
fix k all property/global thermalConductivity peratomtype 10.
fix c all property/global thermalCapacity peratomtype 100.
fix e1 all property/global latentHeat peratomtype 2.257e6
fix e2 all property/global tempEvaporate peratomtype 330
fix e3 all property/global liquidHeatCapacity peratomtype 4186
fix heat all heat/gran/conduction initial_temperature 325
fix evap all liquidtransport/evaporation {fix_args}
lattice sc 0.0022
region start block 0 0.022 0 0.022 0.0011 0.0132 units box
create_atoms 1 region start
set atom * diameter 0.002 density 2500
region low block INF INF INF INF INF 0.007 units box
set region low property/atom surfaceLiquidContent 0.04
fix g all gravity 9.81 vector 0 0 -1
fix floor all wall/gran model hertz tangential history primitive type 1 zplane 0.0 shear x 0.3 temperature {floor}
fix top all wall/gran model hertz tangential history primitive type 1 zplane 0.04
fix i all nve/sphere
compute cmax all reduce max f_surfaceLiquidContent[0]
compute cmin all reduce min f_surfaceLiquidContent[0]
compute tmax all reduce max f_Temp[0]
variable mid atom (f_surfaceLiquidContent[0]!=0.01)&&(f_surfaceLiquidContent[0]!=0.04)
compute nmid all reduce sum v_mid
variable liq equal f_evap[1]
variable evap equal f_evap[2]
variable sup equal f_evap[4]
variable imb equal f_evap[5]
thermo_style custom step atoms c_cmax c_cmin c_tmax c_nmid v_liq v_evap v_sup v_imb
thermo_modify format float %.17g
thermo {every}
run {steps}
"
    )
}

fn run(deck: &str) -> Table {
    let run = common::deck(deck, &[]);
    assert_eq!(run.status, 0, "{}\n{}", run.stdout, run.stderr);
    assert!(!run.stdout.contains("nan"), "{}", run.stdout);
    assert!(!run.stderr.contains("negative"), "{}", run.stderr);
    tables(&run.stdout).pop().expect("a thermo table")
}

/// The ledger closes at every output to 1e-12 of the liquid supplied (round-off of one
/// content <-> mass conversion per particle and step), and no content is negative.
fn check(t: &Table) {
    for row in &t.rows {
        let step = row[0] as i64;
        assert!(t.at(step, "cmin") >= 0.0, "{row:?}");
        assert!(
            t.at(step, "imb").abs() <= 1e-12 * t.at(step, "sup"),
            "ledger open at step {step}: {row:?}"
        );
    }
}

/// 600 wet particles settle onto a 400 K floor shearing at 0.3 m/s for 0.2 s: the bottom layer heats to the
/// evaporation temperature and dries while bridges pass liquid around; the ledger stays
/// closed, the hottest particle never passes the floor temperature.
#[test]
fn bridges_conduction_and_evaporation_together_keep_the_ledger() {
    let t = run(&bed("", 400.0, 20000, 2000));
    check(&t);
    assert_eq!(t.last("Atoms"), 600.0);
    assert!(t.last("evap") > 0.0, "nothing evaporated");
    assert!(t.last("tmax") <= 400.0 + 1e-9);
    close(t.last("sup"), t.at(0, "liq"), 1e-14);
}

/// Liquid moves between particles only with `transport yes` (the default): without
/// evaporation (floor and particles below 330 K) particles end with contents other than
/// the two initial ones with transport, and none does without it.
#[test]
fn transport_no_keeps_every_film_where_it_is() {
    let with = run(&bed("transport yes", 320.0, 20000, 20000));
    let without = run(&bed("transport no", 320.0, 20000, 20000));
    check(&with);
    check(&without);
    assert_eq!(without.last("nmid"), 0.0);
    assert!(with.last("nmid") > 0.0, "no liquid moved");
    assert_eq!(with.last("evap"), 0.0);
    close(with.last("liq"), with.at(0, "liq"), 1e-12);
}

/// Particles inserted wet (insert/pack, content surfaceLiquidContentInitial) are booked as
/// supplied liquid, and with `variable_properties {mass,size}` they grow to the radius of
/// their solid plus liquid volume, r_s (1 + c/100)^(1/3), after their first step.
#[test]
fn inserted_particles_bring_their_liquid_into_the_ledger() {
    let header = common::GranularBox {
        block: "-0.02 0.02 -0.02 0.02 0 0.04",
        skin: 0.0005,
        friction: 0.3,
        ..common::SMALL_BOX
    }
    .deck();
    let deck = header + "timestep 1.0e-5
fix k all property/global thermalConductivity peratomtype 10.
fix c all property/global thermalCapacity peratomtype 100.
fix e1 all property/global latentHeat peratomtype 2.257e6
fix e2 all property/global tempEvaporate peratomtype 373.15
fix e3 all property/global liquidHeatCapacity peratomtype 4186
global_scalar lq0 surfaceLiquidContentInitial value 20
fix heat all heat/gran/conduction initial_temperature 300
fix evap all liquidtransport/evaporation variable_properties {mass,size}
fix pts all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.001
fix pdd all particledistribution/discrete/numberbased 32452843 1 pts 1.0
region box block -0.015 0.015 -0.015 0.015 0.005 0.035 units box
fix ins all insert/pack seed 32452867 distributiontemplate pdd insert_every once overlapcheck yes all_in yes particles_in_region 50 region box
fix i all nve/sphere
compute rad all property/atom radius
compute rmax all reduce max c_rad
compute rmin all reduce min c_rad
variable liq equal f_evap[1]
variable sup equal f_evap[4]
variable imb equal f_evap[5]
thermo_style custom step atoms c_rmax c_rmin v_liq v_sup v_imb
thermo_modify format float %.17g
run 1
thermo 1
run 2
";
    let t = run(&deck);
    let v = 4.0 / 3.0 * std::f64::consts::PI * 1e-9;
    close(t.last("Atoms"), 50.0, 0.0);
    close(t.last("sup"), 50.0 * 1000.0 * v * 0.2, 1e-13);
    close(t.last("liq"), t.last("sup"), 1e-13);
    close(t.last("rmax"), 1e-3 * 1.2f64.cbrt(), 1e-14);
    close(t.last("rmin"), 1e-3 * 1.2f64.cbrt(), 1e-14);
    assert!(t.last("imb").abs() <= 1e-13 * t.last("sup"));
}
