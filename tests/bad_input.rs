//! Bad input and numerical trouble found during a run: each gets a message naming the
//! particle and the step. (The other "bad input" checks of the granular core live next to
//! their features: a missing material property in tests/deck_errors.rs, a timestep too large
//! for the stiffness in tests/timestep_checks.rs, an insertion region too full for
//! `overlapcheck yes` in tests/insertion.rs.)

mod common;

use common::HERTZ_BOX;

/// Two beads 1 cm apart at rest; particle 2 gets the velocity `vz`.
fn beads(vz: &str, tail: &str) -> String {
    format!(
        "{HERTZ_BOX}create_atoms 1 single 0 0 0.05 units box
create_atoms 1 single 0 0.02 0.05 units box
set atom * diameter 0.01 density 2500
{vz}
fix integr all nve/sphere
thermo_style custom step atoms
thermo 100
{tail}"
    )
}

#[test]
fn a_nan_position_stops_the_run_naming_particle_and_step() {
    // inf - inf is NaN: particle 2's velocity, hence its position after the first step.
    let text = beads(
        "variable bad equal 1e300*1e300-1e300*1e300\nset atom 2 vz v_bad",
        "run 1000\n",
    );
    let r = common::deck(&text, &[]);
    assert_eq!(r.status, 1, "{}", r.stdout);
    assert!(
        r.stderr
            .contains("particle 2 has a non-finite position (0, 0.02, NaN) at step 1"),
        "{}",
        r.stderr
    );
}

/// LIGGGHTS 3.8 drops a particle that leaves through a fixed face without a word (observed
/// with a bead shot through the top); wetdem drops it too and by default warns once per
/// run; `lost ignore` is silent, `lost warn` names the first lost particle, where it was
/// and the step at every loss; `lost error` stops.
#[test]
fn particles_leaving_a_fixed_boundary_follow_thermo_modify_lost() {
    // 10 m/s upwards from z = 0.05: through z = 0.1 near step 500 (dt 1e-5).
    let shot = "set atom 2 vz 10";
    let default = common::deck(&beads(shot, "run 1000\n"), &[]);
    assert_eq!(default.status, 0, "{}", default.stderr);
    assert_eq!(
        default.stderr.matches("left the box").count(),
        1,
        "{}",
        default.stderr
    );
    let ignore = common::deck(&beads(shot, "thermo_modify lost ignore\nrun 1000\n"), &[]);
    assert_eq!(ignore.status, 0, "{}", ignore.stderr);
    assert!(!ignore.stderr.contains("left the box"), "{}", ignore.stderr);
    let atoms: Vec<&str> = ignore
        .stdout
        .lines()
        .filter(|l| l.trim().starts_with("1000 "))
        .collect();
    assert_eq!(atoms.len(), 1);
    assert_eq!(
        atoms[0].split_whitespace().nth(1),
        Some("1"),
        "{}",
        ignore.stdout
    );

    let warn = common::deck(&beads(shot, "thermo_modify lost warn\nrun 1000\n"), &[]);
    assert_eq!(warn.status, 0, "{}", warn.stderr);
    let line = warn
        .stderr
        .lines()
        .find(|l| l.contains("left the box"))
        .unwrap_or("");
    assert!(
        line.contains("1 particle(s) left the box through a fixed boundary at step 5")
            && line.contains("the first is particle 2 at (0, 0.02, 0.10"),
        "{}",
        warn.stderr
    );

    let error = common::deck(&beads(shot, "thermo_modify lost error\nrun 1000\n"), &[]);
    assert_eq!(error.status, 1);
    assert!(error.stderr.contains("particle 2"), "{}", error.stderr);
}
