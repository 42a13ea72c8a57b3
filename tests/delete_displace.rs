//! delete_atoms and displace_atoms: counts, which particles go, IDs, positions, and that
//! fixes' per-particle state (wall contact histories) follows the deletion. Expected values
//! from the manual's rules; the overlap case and the printed lines are those of a LIGGGHTS 3.8
//! run of the same deck (`Deleted 2 atoms, new total = 4`, then `... = 2`, leaving the
//! particles at z = 0.04 and 0.0505: ave z 0.04525).

mod common;
mod thermo_table;

use thermo_table::{close, tables};

use common::HERTZ_BOX as HEAD;

/// Six particles on the z axis (and one beside the last).
const COLUMN: &str = "create_atoms 1 single 0.0 0.0 0.02 units box
create_atoms 1 single 0.0 0.0 0.0299 units box
create_atoms 1 single 0.0 0.0 0.0400 units box
create_atoms 1 single 0.0 0.0 0.0505 units box
create_atoms 1 single 0.0 0.0 0.0625 units box
create_atoms 1 single 0.02 0.0 0.0625 units box
set atom * diameter 0.01 density 2500
";

#[test]
fn delete_atoms_by_region_then_overlap_as_liggghts_does() {
    let deck = format!(
        "{HEAD}{COLUMN}region top block INF INF INF INF 0.06 INF units box
delete_atoms region top
delete_atoms overlap 0.0105 all all
compute az all reduce ave z
variable id1 equal id[1]
thermo_style custom step atoms c_az
run 0
"
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let lines: Vec<&str> = common::printed(&run)
        .into_iter()
        .filter(|l| l.starts_with("Deleted") || l.starts_with("System init"))
        .collect();
    assert_eq!(
        lines,
        [
            "Deleted 2 atoms, new total = 4",
            "System init for delete_atoms ...",
            "Deleted 2 atoms, new total = 2",
        ]
    );
    let t = &tables(&run.stdout)[0];
    assert_eq!(t.at(0, "Atoms"), 2.0);
    close(t.at(0, "az"), 0.04525, 1e-7);
}

#[test]
fn delete_atoms_group_compresses_ids_unless_told_not_to() {
    let deck = format!(
        "{HEAD}{COLUMN}group odd id 1 3 5
delete_atoms group odd
variable z1 equal z[1]
variable z3 equal z[3]
print \"compressed: ${{z1}} ${{z3}}\"
delete_atoms group all compress no
print \"left: $(atoms)\"
"
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    // IDs 2 4 6 became 1 2 3: particle 1 is the old 2 (z 0.0299), 3 the old 6 (z 0.0625).
    assert!(
        run.stdout.contains("compressed: 0.0299 0.0625\n"),
        "{}",
        run.stdout
    );
    assert!(
        run.stdout.contains("Deleted 3 atoms, new total = 0"),
        "{}",
        run.stdout
    );

    let keep_ids = format!(
        "{HEAD}{COLUMN}group odd id 1 3 5
delete_atoms group odd compress no
variable z4 equal z[4]
print \"kept: ${{z4}} $(count(all))\"
"
    );
    let run = common::deck(&keep_ids, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert!(run.stdout.contains("kept: 0.0505 3\n"), "{}", run.stdout);
}

#[test]
fn deleting_between_runs_keeps_wall_histories_aligned() {
    // Three spheres slide on a wall; the middle one is deleted between two runs. The others
    // must continue exactly as in a deck where it never existed (their wall histories moved
    // with them; the middle sphere never touched them).
    let body = "fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix zwall all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix integr all nve/sphere
variable vx1 equal vx[1]
variable wy1 equal omegay[1]
variable vx3 equal vx[3]
thermo_style custom step atoms v_vx1 v_wy1 v_vx3
thermo_modify format float %.17g
thermo 500
";
    let particles = "create_atoms 1 single -0.03 0.0 0.0049 units box
create_atoms 1 single 0.0 0.0 0.0049 units box
create_atoms 1 single 0.03 0.0 0.0049 units box
set atom * diameter 0.01 density 2500
velocity all set 0.5 0.0 0.0 units box
";
    let split = format!(
        "{HEAD}{particles}{body}run 500\ngroup middle id 2\ndelete_atoms group middle compress no\nrun 500\n"
    );
    let whole =
        format!("{HEAD}{particles}{body}run 500\nset atom 2 x -0.045 y 0.04 z 0.09\nrun 500\n");
    let a = common::deck(&split, &[]);
    let b = common::deck(&whole, &[]);
    assert_eq!(a.status, 0, "{}", a.stderr);
    assert_eq!(b.status, 0, "{}", b.stderr);
    let (ta, tb) = (&tables(&a.stdout)[1], &tables(&b.stdout)[1]);
    assert_eq!(ta.at(1000, "Atoms"), 2.0);
    for column in ["vx1", "wy1", "vx3"] {
        assert_eq!(ta.at(1000, column), tb.at(1000, column), "{column}");
    }
    assert!(ta.at(1000, "wy1") > 10.0, "the spheres roll");
}

#[test]
fn displace_atoms_move_and_ramp() {
    let deck = format!(
        "{HEAD}lattice sc 0.002
create_atoms 1 single 0.0 0.0 0.02 units box
create_atoms 1 single 0.01 0.0 0.05 units box
create_atoms 1 single 0.02 0.0 0.09 units box
set atom * diameter 0.004 density 2500
group first id 1
displace_atoms first move 0.001 0 0
displace_atoms first move 1 2 -1 units lattice
displace_atoms all ramp x 0.0 0.01 z 0.03 0.07 units box
variable x1 equal x[1]
variable y1 equal y[1]
variable z1 equal z[1]
variable x2 equal x[2]
variable x3 equal x[3]
print \"1: ${{x1}} ${{y1}} ${{z1}}\"
print \"2: ${{x2}}\"
print \"3: ${{x3}}\"
displace_atoms all move 0.0 0.0 -0.05 units box
"
    );
    let run = common::deck(&deck, &[]);
    let printed = common::printed(&run);
    assert_eq!(
        printed
            .iter()
            .filter(|l| **l == "Displacing atoms ...")
            .count(),
        4,
        "{}",
        run.stdout
    );
    // Particle 1: 0.001 (box units by default, as LIGGGHTS 3.8 moves, not lattice as its
    // manual says) + 1 lattice spacing in x, 2 in y, -1 in z; below z = 0.03 the
    // ramp moves it by 0. Particle 2 at z 0.05: half of 0.01; particle 3 above 0.07: 0.01.
    assert!(printed.contains(&"1: 0.003 0.004 0.018"), "{}", run.stdout);
    assert!(printed.contains(&"2: 0.015"), "{}", run.stdout);
    assert!(printed.contains(&"3: 0.03"), "{}", run.stdout);
    // The last move pushes particle 1 (z 0.018) below the fixed floor z = 0.
    assert_ne!(run.status, 0);
    assert!(
        run.stderr
            .contains("particle 1 was moved out of the box through a fixed boundary"),
        "{}",
        run.stderr
    );
}

#[test]
fn displace_atoms_wraps_periodic_positions() {
    let deck = HEAD.replace("boundary f f f", "boundary p f f")
        + "create_atoms 1 single 0.04 0.0 0.02 units box
set atom * diameter 0.004 density 2500
displace_atoms all move 0.02 0 0 units box
variable x1 equal x[1]
compute ix all property/atom ix
variable i1 equal c_ix[1]
print \"x ${x1} image ${i1}\"
";
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert!(run.stdout.contains("x -0.04 image 1\n"), "{}", run.stdout);
}
