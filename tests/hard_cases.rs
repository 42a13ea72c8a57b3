//! Hard cases for numerical stability (issue 8): decks at or beyond the limits of the time
//! integration and the neighbour search, each with a stated expectation. Whether LIGGGHTS
//! 3.8 survives the same deck is recorded in docs/validation/hard-cases.md (the evaporation
//! hard cases are in tests/evaporation_fix.rs).

mod common;
mod thermo_table;

use std::collections::BTreeSet;
use std::f64::consts::PI;
use thermo_table::tables;

/// Runs a hard-case deck, first keeping a copy as `hard_cases/in.NAME` under cargo's
/// target temporary folder, from where docs/validation/hard-cases.md's LIGGGHTS column was
/// produced (`liggghts -in in.NAME` on each).
fn run_case(name: &str, deck: &str) -> common::Run {
    let keep = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("hard_cases");
    std::fs::create_dir_all(&keep).unwrap();
    std::fs::write(keep.join(format!("in.{name}")), deck).unwrap();
    common::deck(deck, &[])
}

/// A granular box (SI, one material: Y, nu, e, mu 0.5), hertz with tangential history,
/// `neighbor SKIN bin`, `neigh_modify delay 0`.
fn header(boundary: &str, block: &str, youngs: f64, e: f64, skin: f64) -> String {
    common::GranularBox {
        boundary,
        block,
        ntypes: 1,
        skin,
        youngs,
        poisson: 0.3,
        restitution: e,
        friction: 0.5,
        pair: "gran model hertz tangential history",
    }
    .deck()
}

/// The Hertz time of check/timestep/gran (src/engine/stability.rs) for a sphere of radius
/// `r`, density `rho` at impact speed `v` against its own material (Y, nu = 0.3):
/// t_H = 2.87 (m^2 / (R' Y*^2 v_rel))^0.2, m = 4/3 pi r^3 rho, R' = r/2,
/// Y* = Y / (2 (1 - nu^2)), v_rel = 2 v.
fn hertz_time(r: f64, rho: f64, youngs: f64, v: f64) -> f64 {
    let m = 4.0 / 3.0 * PI * r.powi(3) * rho;
    let y_star = youngs / (2.0 * (1.0 - 0.09));
    2.87 * (m * m / (0.5 * r * y_star * y_star * 2.0 * v)).powf(0.2)
}

/// A 2 mm sphere hits a wall at 50 m/s with the timestep at the limit the set-up check
/// allows (dt = 0.1 t_H, ten steps per impact; 0.16 of the Rayleigh time): no warning, no
/// energy gain, and the rebound is close to the nominal restitution 0.9 (within 3 %: the
/// impact is resolved by about ten steps).
#[test]
fn an_impact_at_50_m_s_at_the_stability_limit_gains_no_energy() {
    let dt = 0.1 * hertz_time(1e-3, 2500.0, 1e8, 50.0);
    let deck = format!(
        "{}timestep {dt:e}
fix w all wall/gran model hertz tangential history primitive type 1 zplane 0.0
create_atoms 1 single 0.01 0.01 0.005 units box
set atom 1 diameter 0.002 density 2500 vz -50
fix integr all nve/sphere
variable vz equal vz[1]
variable z equal z[1]
thermo_style custom step ke v_vz v_z
thermo_modify format float %.17g
thermo 50
run 300
",
        header("f f f", "0 0.02 0 0.02 0 0.3", 1e8, 0.9, 0.0004)
    );
    let run = run_case("impact50", &deck);
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert!(!run.stderr.contains("timestep too large"), "{}", run.stderr);
    let t = &tables(&run.stdout)[0];
    let (ke0, ke1) = (t.at(0, "KinEng"), t.last("KinEng"));
    assert!(ke1 <= ke0, "energy gained: {ke0} -> {ke1}");
    let cor = t.last("vz") / 50.0;
    assert!((cor - 0.9).abs() < 0.03 * 0.9, "restitution {cor}");
    assert!(
        t.rows.iter().all(|r| r[3] > 0.0),
        "the sphere passed the wall"
    );
}

/// A dense lattice with the timestep 5 times the Rayleigh time: a clear warning before the
/// run (at step 0, the set-up) names the particle and the fraction; the lattice explodes and
/// particles leave the
/// box through its fixed faces, which is reported once (naming the count, the step, the
/// first particle); the run ends normally, as LIGGGHTS's does. (Positions that become NaN
/// stop a run naming particle and step, src/engine/neighbor.rs tests; no deck input we
/// found produces them: `set` and read_data refuse NaN and zero densities, and this
/// exploding lattice stays finite.)
#[test]
fn a_timestep_far_above_the_limit_is_warned_about_and_its_losses_reported() {
    let deck = format!(
        "{}timestep 2e-4
lattice sc 0.00195
region lat block 0.001 0.019 0.001 0.019 0.001 0.019 units box
create_atoms 1 region lat
set atom * diameter 0.002 density 2500
fix integr all nve/sphere
thermo 100
run 500
",
        header("f f f", "0 0.02 0 0.02 0 0.02", 5e7, 0.9, 0.0005)
    );
    let run = run_case("unstable", &deck);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let text = format!("{}{}", run.stdout, run.stderr);
    assert!(
        text.contains("timestep too large for the contact stiffness at step 0")
            && text.contains("of the Rayleigh time"),
        "{text}"
    );
    assert!(
        text.contains("left the box through a fixed boundary at step"),
        "{text}"
    );
    assert_eq!(text.matches("left the box").count(), 1, "{text}");
}

/// Two spheres (r = 1 mm) start overlapping by 30 % of the radius: the set-up warns naming
/// the pair, and the spheres separate with at most the elastic energy stored in the
/// overlap, E = 8/15 Y* sqrt(R*) delta^(5/2) (Hertz, R* = r/2, Y* = Y / (2 (1 - nu^2))),
/// part of it damped (e = 0.9): bounded, finite, no energy gain.
#[test]
fn initial_overlaps_of_30_percent_are_warned_about_and_stay_bounded() {
    let deck = format!(
        "{}timestep 1e-7
create_atoms 1 single 0.010 0.01 0.01 units box
create_atoms 1 single 0.0117 0.01 0.01 units box
set atom * diameter 0.002 density 2500
fix integr all nve/sphere
thermo_style custom step ke
thermo_modify format float %.17g
thermo 1000
run 20000
",
        header("f f f", "0 0.02 0 0.02 0 0.02", 1e7, 0.9, 0.0005)
    );
    let run = run_case("overlap30", &deck);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let text = format!("{}{}", run.stdout, run.stderr);
    assert!(text.contains("overlap"), "{text}");
    let t = &tables(&run.stdout)[0];
    let y_star = 1e7 / (2.0 * (1.0 - 0.09));
    let stored = 8.0 / 15.0 * y_star * (0.5e-3f64).sqrt() * (0.3e-3f64).powf(2.5);
    let ke = t.last("KinEng");
    assert!(
        ke.is_finite() && ke > 0.5 * stored && ke <= stored,
        "{ke} vs {stored}"
    );
}

/// Radii 5 mm and 0.25 mm (ratio 20): 12 large spheres on a grid 9.8 mm apart (some touch)
/// and 10007 small ones placed at random in a 30 mm cube around them (`create_atoms random`
/// with SEED = N, which LIGGGHTS 3.8 also runs: it takes N for the seed and wants it a prime
/// above 10000). After `run 0` the contacts the pair style lists (compute pair/gran/local)
/// must be exactly the touching pairs of a brute-force search over all pairs
/// (|x_i - x_j| < r_i + r_j). LIGGGHTS 3.8 on this deck places every particle at the same
/// bits (checked here for the first and last random one) and lists the same 3702 pairs.
#[test]
fn a_size_ratio_of_1_to_20_finds_every_contact() {
    let dir = tempfile::tempdir().unwrap();
    let mut big = String::new();
    for x in ["0.0102", "0.02", "0.0298"] {
        for y in ["0.013", "0.027"] {
            for z in ["0.013", "0.027"] {
                big += &format!("create_atoms 1 single {x} {y} {z} units box\n");
            }
        }
    }
    let deck = format!(
        "{}timestep 1e-6
region big block 0.005 0.035 0.005 0.035 0.005 0.035 units box
{big}create_atoms 1 random 10007 10007 big
set atom 1*12 diameter 0.01 density 2500
set atom 13*10019 diameter 0.0005 density 2500
compute pgl all pair/gran/local id
dump pairs all local 1 dump.pairs c_pgl[1] c_pgl[2]
dump atoms all custom 1 dump.atoms id x y z radius
dump_modify atoms format \"%d %.17g %.17g %.17g %.17g\"
run 0
",
        header("f f f", "0 0.04 0 0.04 0 0.04", 5e7, 0.9, 0.0001)
    );
    std::fs::write(dir.path().join("in.ratio"), &deck).unwrap();
    let keep = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("hard_cases");
    std::fs::create_dir_all(&keep).unwrap();
    std::fs::write(keep.join("in.ratio"), &deck).unwrap();
    let run = common::run_at(dir.path(), &["-in", "in.ratio"], None);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let read = |f: &str| std::fs::read_to_string(dir.path().join(f)).unwrap();
    let atoms: Vec<Vec<f64>> = read("dump.atoms")
        .lines()
        .skip(9)
        .map(|l| l.split_whitespace().map(|w| w.parse().unwrap()).collect())
        .collect();
    assert_eq!(atoms.len(), 10019);
    // LIGGGHTS 3.8's positions of the first and the last random particle.
    let at = |id: f64| &atoms.iter().find(|a| a[0] == id).unwrap()[1..4];
    assert_eq!(
        at(13.0),
        [
            0.007349554315372163,
            0.013959378459937583,
            0.015273776170925134
        ]
    );
    assert_eq!(
        at(10019.0),
        [
            0.015615693405557282,
            0.01295906720122279,
            0.03304245095143209
        ]
    );
    let mut brute = BTreeSet::new();
    for (a, p) in atoms.iter().enumerate() {
        for q in &atoms[a + 1..] {
            let d2 = (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2) + (p[3] - q[3]).powi(2);
            if d2 < (p[4] + q[4]).powi(2) {
                brute.insert((p[0].min(q[0]) as i64, p[0].max(q[0]) as i64));
            }
        }
    }
    let listed: BTreeSet<(i64, i64)> = read("dump.pairs")
        .lines()
        .skip(9)
        .map(|l| {
            let ids: Vec<f64> = l.split_whitespace().map(|w| w.parse().unwrap()).collect();
            (ids[0].min(ids[1]) as i64, ids[0].max(ids[1]) as i64)
        })
        .collect();
    let big_small = brute.iter().filter(|(a, b)| *a <= 12 && *b > 12).count();
    assert!(big_small > 20, "only {big_small} large-small contacts");
    assert_eq!(listed, brute);
    assert_eq!(listed.len(), 3702, "LIGGGHTS 3.8 lists 3702 pairs");
}

/// Two spheres approach each other head-on across the periodic x boundary, each moving
/// 0.6 skin per step (more than the half skin a list build covers): the lists are rebuilt
/// every step, the collision happens through the boundary, and its outcome equals that of
/// the same collision in the middle of the box to 1e-9 relative (round-off of the shifted
/// positions).
#[test]
fn fast_particles_crossing_a_periodic_boundary_collide_as_in_the_interior() {
    let skin = 0.0004;
    let v = 0.6 * skin / 1e-5;
    let collide = |x1: f64, x2: f64| -> (f64, f64) {
        let deck = format!(
            "{}timestep 1e-5
create_atoms 1 single {x1} 0.01 0.01 units box
create_atoms 1 single {x2} 0.01 0.01 units box
set atom * diameter 0.002 density 2500
set atom 1 vx {v}
set atom 2 vx -{v}
fix integr all nve/sphere
variable v1 equal vx[1]
variable v2 equal vx[2]
thermo_style custom step atoms v_v1 v_v2
thermo_modify format float %.17g
thermo 400
run 400
",
            header("p p p", "0 0.02 0 0.02 0 0.02", 5e7, 0.9, skin)
        );
        let run = run_case(&format!("periodic_fast_{x1}"), &deck);
        assert_eq!(run.status, 0, "{}", run.stderr);
        let t = &tables(&run.stdout)[0];
        assert_eq!(t.last("Atoms"), 2.0);
        (t.last("v1"), t.last("v2"))
    };
    // 6 mm apart through the boundary (x = 0.017 and 0.003), or in the middle.
    let through = collide(0.017, 0.003);
    let inside = collide(0.007, 0.013);
    assert!(
        through.0 < 0.0 && through.1 > 0.0,
        "{through:?}: they bounced"
    );
    thermo_table::close(through.0, inside.0, 1e-9);
    thermo_table::close(through.1, inside.1, 1e-9);
}

/// A bed at rest (2000 spheres touching in a simple cubic stack 20 high on a floor,
/// periodic in x and y, gravity) settles under its weight: the column rings in its slow
/// vertical mode, and that ringing must only decay, never grow (no energy creep): the
/// largest kinetic energy of each quarter of the 2e4 steps is below that of the quarter
/// before it after the first (measured maxima 9.26e-7, 8.91e-8, 8.68e-8, 1.40e-8 J), and the
/// bed height swings less in the last quarter than in the second. (The 1e5
/// particles over 1e5 steps, scaled to the test's time budget; scripts/bed-at-rest runs the full
/// size, docs/validation/hard-cases.md.)
#[test]
fn a_bed_at_rest_does_not_creep() {
    let deck = format!(
        "{}timestep 1e-5
lattice sc 0.002
region stack block 0 0.02 0 0.02 0 0.0399 units box
create_atoms 1 region stack
set atom * diameter 0.002 density 2500
displace_atoms all move 0.001 0.001 0.001 units box
fix g all gravity 9.81 vector 0 0 -1
fix floor all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix integr all nve/sphere
compute zmax all reduce max z
compute zsum all reduce sum z
thermo_style custom step atoms ke c_zmax c_zsum
thermo_modify format float %.17g
thermo 1000
run 20000
",
        header("p p f", "0 0.02 0 0.02 0 0.05", 5e7, 0.5, 0.0004)
    );
    let run = run_case("bed_at_rest", &deck);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let t = &tables(&run.stdout)[0];
    assert_eq!(t.last("Atoms"), 2000.0);
    let quarter = |q: f64, col: usize| -> Vec<f64> {
        let range = (q * 5000.0)..=((q + 1.0) * 5000.0);
        t.rows
            .iter()
            .filter(|r| range.contains(&r[0]))
            .map(|r| r[col])
            .collect()
    };
    let max = |v: &[f64]| v.iter().copied().fold(f64::MIN, f64::max);
    let min = |v: &[f64]| v.iter().copied().fold(f64::MAX, f64::min);
    let ke: Vec<f64> = (0..4).map(|q| max(&quarter(q as f64, 2))).collect();
    assert!(
        ke[2] < ke[1] && ke[3] < ke[2],
        "kinetic energy maxima {ke:?}"
    );
    let swing = |q: f64| {
        let z = quarter(q, 4);
        max(&z) - min(&z)
    };
    assert!(swing(3.0) < swing(1.0), "{} vs {}", swing(3.0), swing(1.0));
}
