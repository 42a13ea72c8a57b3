//! Liquid is conserved by the liquid bridges (cohesion easo/capillary/viscous) in a bed of
//! 1210 wet particles (a 11 x 11 x 10 lattice, the lower half with 4 times the liquid of the
//! upper) that falls onto a floor shearing at 0.3 m/s and is sheared for 10^5 steps
//! (1 s): bridges form, break and pass liquid on, and the total liquid volume
//! sum(c_i 4/3 pi r_i^3) stays the same to round-off.

mod common;
mod thermo_table;

use thermo_table::tables;

/// The deck up to the liquid content, before the pair style.
const BOX: &str = "atom_style granular
atom_modify map array
boundary p p f
newton off
communicate single vel yes
units si
region reg block 0 0.021 0 0.021 0 0.04 units box
create_box 1 reg
neighbor 0.0005 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.3
fix lb1 all property/global surfaceLiquidContentInitial scalar 0.01
";

/// The deck after the pair style.
const BED: &str = "timestep 1.0e-5
lattice sc 0.0021
region start block 0 0.021 0 0.021 0.001 0.022 units box
create_atoms 1 region start
set atom * diameter 0.002 density 2500
region low block INF INF INF INF INF 0.011 units box
set region low property/atom surfaceLiquidContent 0.04
fix g all gravity 9.81 vector 0 0 -1
fix floor all wall/gran model hertz tangential history primitive type 1 zplane 0.0 shear x 0.3
fix top all wall/gran model hertz tangential history primitive type 1 zplane 0.04
fix i all nve/sphere
compute rad all property/atom radius
variable lv atom f_surfaceLiquidContent[0]*c_rad^3
compute lq all reduce sum v_lv
compute cmax all reduce max f_surfaceLiquidContent[0]
compute cmin all reduce min f_surfaceLiquidContent[0]
variable mid atom (f_surfaceLiquidContent[0]>0.0101)&&(f_surfaceLiquidContent[0]<0.0399)
compute nmid all reduce sum v_mid
thermo_style custom step atoms c_lq c_cmax c_cmin c_nmid
thermo_modify format float %.17g
thermo 10000
run 100000
";

#[test]
fn liquid_is_conserved_in_a_sheared_wet_bed() {
    let dir = tempfile::tempdir().unwrap();
    let deck = format!("{BOX}{}{BED}", common::EASO_WATER);
    std::fs::write(dir.path().join("in.wet_bed"), deck).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_wetdem"))
        .args(["-in", "in.wet_bed", "-log", "none"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let t = &tables(&stdout)[0];
    let initial = t.at(0, "lq");
    // 1210 * (0.04 + 0.01) / 2 * (1 mm)^3: the liquid volume over 4/3 pi.
    assert!((initial - 3.025e-8).abs() < 1e-20, "{initial}");
    for step in (0..=100_000).step_by(10_000) {
        assert_eq!(
            t.at(step, "Atoms"),
            1210.0,
            "no particle lost at step {step}"
        );
        // Each rupture conserves c_i V_i + c_j V_j to a few ulps; the reduce sums 1210
        // terms (relative round-off about 1210 * 1.1e-16 = 1.3e-13): 1e-12 is round-off.
        let lq = t.at(step, "lq");
        assert!(
            ((lq - initial) / initial).abs() < 1e-12,
            "step {step}: liquid {lq} against {initial}"
        );
        // Equal radii: a rupture averages the two contents, so none leaves [0.01, 0.04].
        assert!(t.at(step, "cmin") >= 0.01 && t.at(step, "cmax") <= 0.04);
    }
    // The test is not of a bed at rest: hundreds of particles carry mixed contents.
    let mixed = t.at(100_000, "nmid");
    assert!(mixed > 100.0, "{mixed} particles with exchanged liquid");
}
