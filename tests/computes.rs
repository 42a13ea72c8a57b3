//! compute property/atom, ke/atom, erotate/sphere/atom, com, reduce and contact/atom, and
//! their per-atom values in formulas, against hand sums and LIGGGHTS 3.8 runs of the same
//! decks.

mod common;
mod thermo_table;

use thermo_table::{close, tables, Table};

use common::HERTZ_BOX as HEAD;

/// Three particles: position, velocity, angular velocity, diameter, density.
type Particle = ([f64; 3], [f64; 3], [f64; 3], f64, f64);
const PARTICLES: [Particle; 3] = [
    (
        [0.01, 0.0, 0.02],
        [0.1, 0.2, 0.3],
        [1.0, 2.0, 3.0],
        0.01,
        2500.0,
    ),
    (
        [-0.02, 0.01, 0.03],
        [-0.5, 0.0, 0.1],
        [0.0, 0.0, 10.0],
        0.008,
        3000.0,
    ),
    (
        [0.03, -0.01, 0.05],
        [0.0, 0.0, -1.0],
        [5.0, 0.0, 0.0],
        0.012,
        2000.0,
    ),
];

fn mass(p: &Particle) -> f64 {
    let r = 0.5 * p.3;
    4.0 * std::f64::consts::PI / 3.0 * r * r * r * p.4
}

fn ke(p: &Particle) -> f64 {
    0.5 * mass(p) * p.1.iter().map(|v| v * v).sum::<f64>()
}

fn erot(p: &Particle) -> f64 {
    let r = 0.5 * p.3;
    0.2 * mass(p) * r * r * p.2.iter().map(|w| w * w).sum::<f64>()
}

/// The three particles, `extra` commands and a `run 0` printing `columns` at full precision.
fn three_particles(extra: &str, columns: &str) -> Table {
    let mut deck = HEAD.to_string();
    for (k, p) in PARTICLES.iter().enumerate() {
        let id = k + 1;
        deck += &format!(
            "create_atoms 1 single {} {} {} units box\n\
             set atom {id} diameter {} density {} vx {} vy {} vz {} omegax {} omegay {} omegaz {}\n",
            p.0[0], p.0[1], p.0[2], p.3, p.4, p.1[0], p.1[1], p.1[2], p.2[0], p.2[1], p.2[2]
        );
    }
    deck += "group g id 2 3\n";
    deck += extra;
    deck +=
        &format!("thermo_style custom step {columns}\nthermo_modify format float %.17g\nrun 0\n");
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    tables(&run.stdout).remove(0)
}

#[test]
fn per_atom_energies_and_their_sums_match_the_formulas() {
    let t = three_particles(
        "compute ka all ke/atom
compute ea g erotate/sphere/atom
compute ks all reduce sum c_ka
compute es all reduce sum c_ea
compute kg g reduce sum c_ka
compute ke all ke
variable k2 equal c_ka[2]
variable e1 equal c_ea[1]
variable e3 equal c_ea[3]
",
        "c_ks c_es c_kg c_ke v_k2 v_e1 v_e3",
    );
    let p = &PARTICLES;
    close(t.at(0, "ks"), ke(&p[0]) + ke(&p[1]) + ke(&p[2]), 1e-14);
    close(t.at(0, "ke"), t.at(0, "ks"), 1e-14);
    close(t.at(0, "kg"), ke(&p[1]) + ke(&p[2]), 1e-14);
    close(t.at(0, "es"), erot(&p[1]) + erot(&p[2]), 1e-14);
    close(t.at(0, "k2"), ke(&p[1]), 1e-15);
    assert_eq!(t.at(0, "e1"), 0.0, "particle 1 is not in group g");
    close(t.at(0, "e3"), erot(&p[2]), 1e-15);
}

#[test]
fn property_atom_columns_reduce_and_com() {
    let t = three_particles(
        "compute pa all property/atom mass x vz diameter
compute px g property/atom x
compute rmin all reduce min c_pa[2] c_pa[3] c_pa[4]
compute rmax all reduce max c_pa[2] c_pa[3] c_pa[1] replace 3 1
compute rave all reduce ave x vy fz c_px
compute cm all com
compute cmg g com
variable d3 equal c_pa[3][4]
variable x1 equal c_px[1]
",
        "c_rmin[1] c_rmin[2] c_rmin[3] c_rmax[1] c_rmax[2] c_rmax[3] c_rave[1] c_rave[2] \
         c_rave[4] c_cm[1] c_cm[2] c_cm[3] c_cmg[3] v_d3 v_x1",
    );
    let p = &PARTICLES;
    assert_eq!(t.at(0, "rmin[1]"), -0.02);
    assert_eq!(t.at(0, "rmin[2]"), -1.0);
    assert_eq!(t.at(0, "rmin[3]"), 0.008);
    assert_eq!(t.at(0, "rmax[1]"), 0.03);
    assert_eq!(t.at(0, "rmax[2]"), 0.3);
    // replace 3 1: the mass of the particle with the largest x (particle 3), not the
    // largest mass (particle 3 too: check with its value).
    close(t.at(0, "rmax[3]"), mass(&p[2]), 1e-15);
    close(t.at(0, "rave[1]"), (0.01 - 0.02 + 0.03) / 3.0, 1e-15);
    close(t.at(0, "rave[2]"), 0.2 / 3.0, 1e-15);
    // c_px is 0 outside group g, and the average runs over all particles.
    close(t.at(0, "rave[4]"), (-0.02 + 0.03) / 3.0, 1e-15);
    let m: Vec<f64> = p.iter().map(mass).collect();
    let total: f64 = m.iter().sum();
    for (d, column) in ["cm[1]", "cm[2]", "cm[3]"].iter().enumerate() {
        let moment: f64 = p.iter().zip(&m).map(|(q, m)| m * q.0[d]).sum();
        close(t.at(0, column), moment / total, 1e-14);
    }
    close(
        t.at(0, "cmg[3]"),
        (m[1] * 0.03 + m[2] * 0.05) / (m[1] + m[2]),
        1e-14,
    );
    assert_eq!(t.at(0, "d3"), 0.012);
    assert_eq!(t.at(0, "x1"), 0.0, "particle 1 is outside group g");
}

#[test]
fn reduce_of_an_atom_style_variable_that_reads_a_per_atom_compute() {
    let t = three_particles(
        "compute rad all property/atom radius
variable d atom 2.0*c_rad+x
variable five equal 5
compute rs all reduce sum v_d v_five
compute rm g reduce max v_d
",
        "c_rs[1] c_rs[2] c_rm",
    );
    let d: Vec<f64> = PARTICLES.iter().map(|p| p.3 + p.0[0]).collect();
    close(t.at(0, "rs[1]"), d.iter().sum(), 1e-14);
    assert_eq!(t.at(0, "rs[2]"), 15.0);
    close(t.at(0, "rm"), d[1].max(d[2]), 1e-15);
}

#[test]
fn reduce_of_an_empty_group_and_replace_as_liggghts_prints_them() {
    // LIGGGHTS 3.8, same deck: min 1e+20, ave 0, max -1e+20, sum 0; max z with replace
    // gives the x of the first particle at the largest z; ave z 0.044233333.
    let mut deck = HEAD.to_string();
    for (x, z) in [
        (0.0, 0.02),
        (0.0, 0.0299),
        (0.0, 0.04),
        (0.0, 0.0505),
        (0.0, 0.0625),
        (0.02, 0.0625),
    ] {
        deck += &format!("create_atoms 1 single {x} 0.0 {z} units box\n");
    }
    deck += "set atom * diameter 0.01 density 2500
group none id 100
compute r1 none reduce min x
compute r2 none reduce ave x
compute r3 none reduce max x
compute r4 none reduce sum x
compute r5 all reduce max z x replace 2 1
compute r6 all reduce ave z
thermo_style custom step atoms c_r1 c_r2 c_r3 c_r4 c_r5[1] c_r5[2] c_r6
run 0
";
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let row = run
        .stdout
        .lines()
        .skip_while(|l| !l.contains("Step"))
        .nth(1)
        .unwrap();
    assert_eq!(
        row,
        "       0        6          1e+20              0         -1e+20              0         \
         0.0625              0    0.044233333 "
    );
}

/// Runs `head` with 1 cm particles of 2500 kg/m^3 at `sites`, `compute ca all contact/atom`
/// and its sum `c_s` and maximum `c_m`, then `run 0` with the thermo columns `s`, `m` and
/// `c<k>` (particle k's count) for each k of `probes`, then `after`; the sum is also
/// printed before the first run ("before the first run: S"). Returns the run and its
/// thermo table.
fn contact_counts(
    head: &str,
    sites: &[[f64; 3]],
    probes: &[usize],
    after: &str,
) -> (common::Run, Table) {
    let mut deck = head.to_string();
    for [x, y, z] in sites {
        deck += &format!("create_atoms 1 single {x} {y} {z} units box\n");
    }
    deck += "set atom * diameter 0.01 density 2500
compute ca all contact/atom
compute s all reduce sum c_ca
compute m all reduce max c_ca
variable before equal c_s
print \"before the first run: ${before}\"
";
    let mut columns = String::from("step c_s c_m");
    for k in probes {
        deck += &format!("variable c{k} equal c_ca[{k}]\n");
        columns += &format!(" v_c{k}");
    }
    deck += &format!("thermo_style custom {columns}\nrun 0\n{after}");
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let table = tables(&run.stdout).swap_remove(0);
    (run, table)
}

#[test]
fn contact_atom_counts_touching_pairs_only_as_liggghts_does() {
    // LIGGGHTS 3.8: gaps of 0.1 mm (< skin) do not count; c_ca[1..3] = 1 2 1 for a chain
    // of three touching particles, and 2 / 1 for sum and max in the five-particle column.
    let z = [0.02, 0.0299, 0.0400, 0.0505, 0.0625];
    let mut sites: Vec<[f64; 3]> = z.iter().map(|&z| [0.0, 0.0, z]).collect();
    sites.extend([0.02, 0.03, 0.0399].map(|z| [0.0, 0.02, z]));
    let (run, t) = contact_counts(
        HEAD,
        &sites,
        &[6, 7, 8],
        "displace_atoms all move 0.0 0.0 0.0001 units box
print \"after displace_atoms: ${before}\"
",
    );
    for printed in ["before the first run: 6\n", "after displace_atoms: 6\n"] {
        assert!(run.stdout.contains(printed), "{}", run.stdout);
    }
    assert_eq!(t.at(0, "s"), 6.0);
    assert_eq!(t.at(0, "m"), 2.0);
    assert_eq!(
        [t.at(0, "c6"), t.at(0, "c7"), t.at(0, "c8")],
        [1.0, 2.0, 1.0]
    );
}

#[test]
fn contact_atom_counts_pairs_touching_across_a_periodic_boundary() {
    // Box x in [-0.05, 0.05], periodic in x; d = 1 cm. Particle 1 (x = -0.048) touches
    // particle 2 (x = 0.0425) through the boundary, 0.002 + 0.0075 = 0.0095 < 0.01 apart, and
    // particle 4 (x = -0.0385) 0.0095 apart; particle 3 (x = 0) touches none. LIGGGHTS 3.8
    // prints 4 2 1 0 1 for this deck. Counted before the first run (a fresh search) and after
    // `run 0` (the pair list).
    let sites = [-0.048, 0.0425, 0.0, -0.0385].map(|x| [x, 0.0, 0.05]);
    let head = HEAD.replace("boundary f f f", "boundary p f f");
    let (run, t) = contact_counts(&head, &sites, &[1, 2, 3, 4], "");
    assert!(
        run.stdout.contains("before the first run: 4\n"),
        "{}",
        run.stdout
    );
    let counts = ["s", "c1", "c2", "c3", "c4"].map(|c| t.at(0, c));
    assert_eq!(counts, [4.0, 2.0, 1.0, 0.0, 1.0]);
    assert_eq!(t.at(0, "m"), 2.0);
}

#[test]
fn reduce_checks_its_inputs_where_they_are_written() {
    let run = common::deck(
        &format!("{HEAD}compute ke all ke\ncompute r all reduce sum c_ke\n"),
        &[],
    );
    assert!(
        run.stderr.contains("in.deck:19:")
            && run
                .stderr
                .contains("compute ke (ke) has no per-atom values to reduce"),
        "{}",
        run.stderr
    );
    let run = common::deck(&format!("{HEAD}compute r all reduce sum c_nope\n"), &[]);
    assert!(
        run.stderr.contains("compute ID 'nope' does not exist"),
        "{}",
        run.stderr
    );
    let run = common::deck(
        &format!("{HEAD}compute p all property/atom x y\ncompute r all reduce sum c_p\n"),
        &[],
    );
    assert!(
        run.stderr.contains("write c_p[1] .. c_p[2]"),
        "{}",
        run.stderr
    );
    let run = common::deck(
        &format!("{HEAD}compute r all reduce sum x replace 1 2\n"),
        &[],
    );
    assert!(
        run.stderr.contains("replace needs mode min or max"),
        "{}",
        run.stderr
    );
}
