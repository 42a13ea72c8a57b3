//! The granular-core commands added to close issue 3: create_atoms random, displace_atoms
//! random, velocity zero angular, fix property/atom with `f_ID[0]`, fix freeze's effective
//! mass, compute pair/gran/local with dump local.

mod common;
mod thermo_table;

use common::HERTZ_BOX;
use thermo_table::tables;

/// The numbers of the last thermo row.
fn last_row(stdout: &str) -> Vec<f64> {
    tables(stdout)
        .last()
        .expect("a thermo table")
        .rows
        .last()
        .expect("a row")
        .clone()
}

#[test]
fn create_atoms_random_fills_the_region_reproducibly() {
    let text = format!(
        "{HERTZ_BOX}region ball sphere 0 0 0.05 0.02 units box
create_atoms 1 random 200 15485863 ball
create_atoms 1 random 50 15485863 NULL
variable r atom sqrt(x*x+y*y+(z-0.05)^2)
compute rmax all reduce max v_r
compute n all reduce sum v_r
thermo_style custom step atoms c_rmax
run 0
"
    );
    let r = common::deck(&text, &[]);
    assert_eq!(r.status, 0, "{}", r.stderr);
    assert!(r.stdout.contains("Created 200 atoms") && r.stdout.contains("Created 50 atoms"));
    let row = last_row(&r.stdout);
    assert_eq!(row[1], 250.0);
    // The box points go anywhere in the box (up to 0.087 from the centre).
    assert!(row[2] > 0.02, "{}", row[2]);
    let again = common::deck(&text, &[]);
    assert_eq!(
        last_row(&again.stdout),
        row,
        "the same seed gives the same points"
    );
    let only_ball = text.replace("create_atoms 1 random 50 15485863 NULL\n", "");
    let inside = last_row(&common::deck(&only_ball, &[]).stdout);
    assert!(inside[2] <= 0.02, "every point in the ball: {}", inside[2]);
    let bad = common::deck(&text.replace("200 15485863", "200 1234"), &[]);
    assert_eq!(bad.status, 1);
    assert!(
        bad.stderr
            .contains("seed 1234 is not a prime number greater than 10000"),
        "{}",
        bad.stderr
    );
    // A region whose bounding box misses the box [-0.05, 0.05]^2 x [0, 0.1] has no point to
    // give: the error is located at the region's name, not a loop of vain tries.
    let far = common::deck(
        &text.replace("sphere 0 0 0.05 0.02", "sphere 0.2 0 0.05 0.02"),
        &[],
    );
    assert_eq!(far.status, 1, "{}", far.stderr);
    assert!(
        far.stderr.contains(
            "in.deck:19:36: error: region 'ball' lies outside the box: no point of it can be created\n"
        ),
        "{}",
        far.stderr
    );
}

/// LIGGGHTS 3.8 seeds `create_atoms random` with N and draws over the region's bounding box
/// cut to the box: with SEED = N wetdem creates its points bit for bit. The ball reaches
/// 1 cm below the floor of the box, so its box is cut. The expected positions (first and
/// last particle) are what LIGGGHTS 3.8 writes for this deck.
#[test]
fn create_atoms_random_with_seed_n_gives_liggghts_points() {
    let text = format!(
        "{HERTZ_BOX}region ball sphere 0 0 0.01 0.02 units box
create_atoms 1 random 10007 10007 ball
set atom * diameter 0.001 density 2500
variable x1 equal x[1]
variable y1 equal y[1]
variable z1 equal z[1]
variable xn equal x[10007]
variable yn equal y[10007]
variable zn equal z[10007]
thermo_style custom step v_x1 v_y1 v_z1 v_xn v_yn v_zn
thermo_modify format float %.17g
run 0
"
    );
    let r = common::deck(&text, &[]);
    assert_eq!(r.status, 0, "{}", r.stderr);
    let row = last_row(&r.stdout);
    let liggghts = [
        -0.016867260912837117,
        -0.008054162053416558,
        0.010273776170925132,
        -0.011904610596552775,
        -0.000790296262498151,
        0.013118037145174125,
    ];
    assert_eq!(row[1..], liggghts);
}

#[test]
fn displace_atoms_random_moves_each_coordinate_by_at_most_its_amplitude() {
    let text = format!(
        "{HERTZ_BOX}lattice sc 0.01
region fill block -0.04 0.04 -0.04 0.04 0.01 0.09 units box
create_atoms 1 region fill
variable x0 atom x
fix x0 all property/atom x0 scalar no no no 0
set group all property/atom x0 v_x0
displace_atoms all random 0.001 0.002 0.0 49979687 units box
variable dx atom x-f_x0[0]
compute dmax all reduce max v_dx
compute dmin all reduce min v_dx
compute dave all reduce ave v_dx
thermo_style custom step atoms c_dmax c_dmin c_dave
run 0
"
    );
    let r = common::deck(&text, &[]);
    assert_eq!(r.status, 0, "{}", r.stderr);
    let row = last_row(&r.stdout);
    let n = row[1];
    assert!(n > 500.0);
    // Uniform in [-1 mm, 1 mm]: the extremes come close to the bounds, the mean is 0 within
    // 4 standard errors (σ = 1 mm / sqrt(3 n)).
    assert!(row[2] <= 0.001 && row[2] > 0.00095, "max {}", row[2]);
    assert!(row[3] >= -0.001 && row[3] < -0.00095, "min {}", row[3]);
    assert!(
        row[4].abs() < 4.0 * 0.001 / (3.0 * n).sqrt(),
        "mean {}",
        row[4]
    );
}

#[test]
fn velocity_zero_angular_removes_the_rotation_of_the_group() {
    // Four beads spinning as a rigid body about z plus a drift: after `zero angular` the
    // orbital angular momentum about the centre of mass is zero and the drift remains.
    let text = format!(
        "{HERTZ_BOX}create_atoms 1 single 0.02 0 0.05 units box
create_atoms 1 single -0.02 0 0.05 units box
create_atoms 1 single 0 0.02 0.05 units box
create_atoms 1 single 0 -0.03 0.06 units box
set atom * diameter 0.01 density 2500
set atom 1 vx 0.1 vy 1.0
set atom 2 vx 0.1 vy -1.0
set atom 3 vx -0.9 vy 0
set atom 4 vx 1.6 vy 0 vz 0.3
velocity all zero angular
variable lz atom x*vy-(y+0.0025)*vx
variable lx atom (y+0.0025)*vz-(z-0.0525)*vy
compute l all reduce sum v_lz v_lx vx vy
thermo_style custom step c_l[1] c_l[2] c_l[3] c_l[4]
thermo_modify format float %.10g
run 0
"
    );
    let r = common::deck(&text, &[]);
    assert_eq!(r.status, 0, "{}", r.stderr);
    let row = last_row(&r.stdout);
    // The centre of mass is at (0, -0.0025, 0.0525); with equal masses the orbital angular
    // momentum about it is m times these sums of (r - r_cm) x v.
    assert!(
        row[1].abs() < 1e-12 && row[2].abs() < 1e-12,
        "L ∝ {} {}",
        row[1],
        row[2]
    );
    assert!(
        (row[3] - 0.9).abs() < 1e-12 && row[4].abs() < 1e-12,
        "momentum kept: {row:?}"
    );
}

#[test]
fn property_atom_defaults_reach_new_particles_and_read_alike_everywhere() {
    let text = format!(
        "{HERTZ_BOX}create_atoms 1 single 0 0 0.05 units box
fix Temp all property/atom Temp scalar yes no no 300
fix hf all property/atom heatFlux vector yes no no 1 2 3
create_atoms 1 single 0 0.02 0.05 units box
set atom 2 property/atom Temp 400
compute t all reduce sum f_Temp[0] f_Temp f_hf[3]
variable t0 atom f_Temp[0]
variable h1 atom f_hf[1]
compute v all reduce sum v_t0 v_h1
thermo_style custom step c_t[1] c_t[2] c_t[3] c_v[1] c_v[2]
dump d all custom 1 dump.t id f_Temp[0] f_hf[2]
run 0
"
    );
    let r = common::deck(&text, &[]);
    assert_eq!(r.status, 0, "{}", r.stderr);
    assert_eq!(last_row(&r.stdout)[1..], [700.0, 700.0, 6.0, 700.0, 2.0]);
    let vector_zero = common::deck(&text.replace("f_hf[3]", "f_hf[0]"), &[]);
    assert_eq!(vector_zero.status, 1);
    assert!(
        vector_zero
            .stderr
            .contains("f_hf has 3 components per particle"),
        "{}",
        vector_zero.stderr
    );
}

/// `fix property/atom ... none` (the ParScale tutorials' form) reserves the property without
/// defaults: LIGGGHTS leaves the memory uninitialised, wetdem starts every value at 0
/// (exactly: nothing else writes them) until `set` gives one.
#[test]
fn property_atom_default_none_starts_at_zero() {
    let text = format!(
        "{HERTZ_BOX}create_atoms 1 single 0 0 0.05 units box
create_atoms 1 single 0 0.02 0.05 units box
fix heatAv all property/atom heatAv scalar no yes no none
fix pair all property/atom pair vector no yes no none 0
set atom 2 property/atom heatAv 5
compute s all reduce sum f_heatAv f_pair[1] f_pair[2]
thermo_style custom step c_s[1] c_s[2] c_s[3]
run 0
"
    );
    let r = common::deck(&text, &[]);
    assert_eq!(r.status, 0, "{}", r.stderr);
    assert_eq!(last_row(&r.stdout)[1..], [5.0, 0.0, 0.0]);
}

/// A bead hitting a frozen bead head-on at 1 m/s (hertz, e = 0.5) leaves at 0.49998812 m/s in
/// LIGGGHTS 3.8 (the frozen partner counts as infinitely heavy, m* = m). With m* = m/2 it
/// would leave at about 0.6 m/s. Tolerance 1e-6: the run is the same arithmetic as
/// LIGGGHTS's up to the order of summation.
#[test]
fn a_frozen_partner_is_infinitely_heavy_in_the_contact() {
    let text = format!(
        "{}create_atoms 1 single 0 0 0.05 units box
create_atoms 1 single 0 0 0.0605 units box
set atom * diameter 0.01 density 2500
set atom 2 vz -1
group fr id 1
fix f fr freeze
fix integr all nve/sphere
variable v2 equal vz[2]
thermo_style custom step v_v2
thermo_modify format float %.10g
thermo 500
run 5000
",
        HERTZ_BOX.replace("timestep 1.0e-5", "timestep 1e-6")
    );
    let r = common::deck(&text, &[]);
    assert_eq!(r.status, 0, "{}", r.stderr);
    let v = last_row(&r.stdout)[1];
    assert!((v - 0.49998812).abs() < 1e-6, "rebound {v}");
}

/// tests/regression/pair_gran_local: two touching beads (radii 6 and 5 mm, the upper one
/// moving and spinning) with every keyword of compute pair/gran/local written by dump local;
/// liggghts.dump.pgl is LIGGGHTS 3.8's output of the same deck. Byte-equal headers, values
/// within 1e-5 relative (the files hold 6 significant digits; the physics agrees to the last
/// bit, so only a rounding at the 6th digit may differ) or 1e-12 absolute.
#[test]
fn pair_gran_local_matches_liggghts_through_dump_local() {
    assert_dump_local_matches("pair_gran_local", "in.pgl", "dump.pgl", "liggghts.dump.pgl");
}

/// tests/regression/pair_gran_local_heat: three beads at 400, 300 and 350 K, two contacts,
/// `fix heat/gran/conduction`, and `id delta heatFlux contactArea contactPoint` (LIGGGHTS
/// writes heatFlux last): the heat flow h_c (T_j - T_i) into i per contact, e.g. -0.553449 W
/// for beads 1-2 (h_c = 2k sqrt(A) = 10 sqrt(3.06305e-7) W/K, ΔT = -100 K). Same tolerances.
#[test]
fn pair_gran_local_heat_flux_matches_liggghts() {
    assert_dump_local_matches(
        "pair_gran_local_heat",
        "in.hf",
        "dump.local",
        "liggghts.dump.local",
    );
}

/// Runs tests/regression/CASE/DECK and compares its dump local OURS with LIGGGHTS's THEIRS
/// (see [`pair_gran_local_matches_liggghts_through_dump_local`] for the tolerances).
fn assert_dump_local_matches(case: &str, deck: &str, ours: &str, theirs: &str) {
    let root = env!("CARGO_MANIFEST_DIR");
    let case = format!("{root}/tests/regression/{case}");
    let text = std::fs::read_to_string(format!("{case}/{deck}")).unwrap();
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join(deck), &text).unwrap();
    let r = common::run_at(dir.path(), &["-in", deck, "-log", "none"], None);
    assert_eq!(r.status, 0, "{}", r.stderr);
    let ours = std::fs::read_to_string(dir.path().join(ours)).unwrap();
    let theirs = std::fs::read_to_string(format!("{case}/{theirs}")).unwrap();
    assert_eq!(ours.lines().count(), theirs.lines().count(), "{ours}");
    for (a, b) in ours.lines().zip(theirs.lines()) {
        if b.starts_with("ITEM") || !b.contains(' ') {
            assert_eq!(a, b);
            continue;
        }
        let (xs, ys): (Vec<&str>, Vec<&str>) = (a.split(' ').collect(), b.split(' ').collect());
        assert_eq!(xs.len(), ys.len(), "{a}\n{b}");
        for (x, y) in xs.iter().zip(&ys).filter(|(y, _)| !y.is_empty()) {
            let (x, y): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
            assert!(
                (x - y).abs() <= 1e-5 * y.abs() + 1e-12,
                "{x} vs {y}\n{a}\n{b}"
            );
        }
    }
}

/// LIGGGHTS 3.8 stops at the run when the pair model keeps a history per contact
/// (`tangential history`, `rolling_friction epsd`) and `newton` pair is on, its default
/// (measured: "Pair granular with shear history requires newton pair off", also with
/// `newton on off`; `tangential no_history` runs). wetdem runs such a deck and warns once,
/// when the model's pair list is made, so that a deck meant for both engines is mended.
#[test]
fn a_history_model_with_newton_pair_on_warns_once_that_liggghts_refuses_it() {
    const WARNING: &str = "LIGGGHTS 3.8 stops here";
    let two_runs = format!(
        "{}create_atoms 1 single 0 0 0.05 units box\nfix i all nve/sphere\nrun 10\nrun 10\n",
        HERTZ_BOX.replace("newton off\n", "")
    );
    let r = common::deck(&two_runs, &[]);
    assert_eq!(r.status, 0, "{}", r.stderr);
    assert_eq!(r.stderr.matches(WARNING).count(), 1, "{}", r.stderr);
    assert!(r.stderr.contains("add 'newton off'"), "{}", r.stderr);
    for (deck, why) in [
        (
            two_runs.replace(
                "atom_modify map array\n",
                "atom_modify map array\nnewton off on\n",
            ),
            "newton pair off",
        ),
        (
            two_runs.replace("tangential history", "tangential no_history"),
            "no history",
        ),
    ] {
        let r = common::deck(&deck, &[]);
        assert_eq!(r.status, 0, "{why}: {}", r.stderr);
        assert!(!r.stderr.contains(WARNING), "{why}: {}", r.stderr);
    }
}

/// `velocity set|ramp` and `create_atoms single` take box units unless told `units
/// lattice`, as in LIGGGHTS 3.8 and its manual, even with a lattice defined. The printed
/// values are LIGGGHTS 3.8's for this deck: the ramp from -2 to 2 m/s over z in [0, 10] m
/// gives -2 + 4 (0.05/10) = -1.98 m/s at z = 0.05 m; with `units lattice` (spacing 0.01 m)
/// the point (1, 2, 5) is (0.01, 0.02, 0.05) m and the ramp over [0, 0.1] m gives 0.
#[test]
fn velocity_and_create_atoms_single_default_to_box_units() {
    let deck = |units: &str, point: &str| {
        format!(
            "{HERTZ_BOX}lattice sc 0.01
create_atoms 1 single {point}{units}
velocity all ramp vx -2 2 z 0 10{units}
velocity all set NULL 3 NULL{units}
variable vx equal vx[1]
variable vy equal vy[1]
variable x equal x[1]
variable y equal y[1]
variable z equal z[1]
print \"V ${{vx}} ${{vy}} X ${{x}} ${{y}} ${{z}}\"
"
        )
    };
    for (units, point, printed) in [
        ("", "0.01 0.02 0.05", "V -1.98 3 X 0.01 0.02 0.05"),
        (" units lattice", "1 2 5", "V 0 0.03 X 0.01 0.02 0.05"),
    ] {
        let run = common::deck(&deck(units, point), &[]);
        assert_eq!(run.status, 0, "{}", run.stderr);
        assert!(
            common::printed(&run).contains(&printed),
            "{units}: {}",
            run.stdout
        );
    }
}

/// The default thermo style (`one`) prints step, atoms, ke and cpu, and the volume only when
/// the box can change: LIGGGHTS 3.8 prints "Step Atoms KinEng CPU" for `boundary f f f` and
/// `p p p`, and adds "Volume" (0.000125 at set-up: `m` keeps the initial box) for `m m m`,
/// for the same deck: one particle in a 5 cm cube.
#[test]
fn the_default_thermo_style_adds_the_volume_only_for_a_box_that_can_change() {
    for (boundary, header, volume) in [
        ("f f f", "Step Atoms KinEng CPU", None),
        ("p p p", "Step Atoms KinEng CPU", None),
        ("m m m", "Step Atoms KinEng CPU Volume", Some(0.000125)),
    ] {
        let deck = format!(
            "{}create_atoms 1 single 0.01 0.01 0.01
set atom * diameter 0.001 density 2500
run 0
",
            HERTZ_BOX
                .replace("boundary f f f", &format!("boundary {boundary}"))
                .replace("-0.05 0.05 -0.05 0.05 0.0 0.1", "0 0.05 0 0.05 0 0.05")
        );
        let run = common::deck(&deck, &[]);
        assert_eq!(run.status, 0, "{}", run.stderr);
        let table = tables(&run.stdout).pop().expect("a thermo table");
        assert_eq!(table.headers.join(" "), header, "{boundary}");
        if let Some(v) = volume {
            // Both print `%14.8g`: the same digits.
            assert_eq!(table.rows[0][4], v, "{:?}", table.rows);
        }
    }
}

/// `set` prints what LIGGGHTS 3.8 prints for it: "Setting atom values ..." once per command,
/// then one count per keyword (LIGGGHTS's screen output for the same two commands).
#[test]
fn set_reports_as_liggghts_does() {
    let deck = format!(
        "{HERTZ_BOX}create_atoms 1 single 0.01 0.01 0.01\n\
         set atom 1 diameter 0.01 density 2500\nset atom 1 vx 1\n"
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let printed = common::printed(&run);
    let from = printed
        .iter()
        .position(|l| *l == "Created 1 atoms")
        .unwrap();
    assert_eq!(
        printed[from + 1..],
        [
            "Setting atom values ...",
            "  1 settings made for diameter",
            "  1 settings made for density",
            "Setting atom values ...",
            "  1 settings made for vx",
        ]
    );
}
