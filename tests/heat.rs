//! Heat conduction (`fix heat/gran/conduction`, `fix wall/gran ... temperature`) against
//! the conduction law of the manual (fix_heat_gran_conduction, Eqs/heat_gran.png) solved
//! by hand, conservation of thermal energy, and the deck errors. The LIGGGHTS comparisons
//! are tests/regression_dumps.rs (heat_two_spheres, heat_bed) and scripts/regress
//! (heat_wall, heat_options).

mod common;

use std::f64::consts::PI;

/// Box, materials and pair style shared by the decks below (SI, 2 atom types, no
/// integrator unless a deck adds one).
const HEADER: &str = "\
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region reg block -0.02 0.02 -0.02 0.02 -0.02 0.02 units box
create_box 2 reg
neighbor 0.002 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5.e6 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.5 0.5 0.5 0.5
fix m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1.0e-5
fix ftco all property/global thermalConductivity peratomtype 50. 20.
fix ftca all property/global thermalCapacity peratomtype 500. 900.
";

/// The numbers a deck printed as `NAME = VALUE` lines, in order.
fn printed(run: &common::Run, name: &str) -> Vec<f64> {
    assert_eq!(run.status, 0, "wetdem failed:\n{}", run.stderr);
    let prefix = format!("{name} = ");
    run.stdout
        .lines()
        .filter_map(|l| l.strip_prefix(&prefix))
        .map(|v| v.trim().parse().expect("a number"))
        .collect()
}

/// The heat capacities `C = m c_p` (J/K) of the two spheres of
/// [`two_fixed_spheres_relax_exponentially`] and their relaxation rate `λ` (1/s).
struct TwoSpheres {
    c1: f64,
    c2: f64,
    lambda: f64,
}

impl TwoSpheres {
    fn new() -> Self {
        let (r1, r2, d) = (0.005_f64, 0.004_f64, 0.0088_f64);
        let c1 = 4.0 / 3.0 * PI * r1.powi(3) * 2500.0 * 500.0;
        let c2 = 4.0 / 3.0 * PI * r2.powi(3) * 4000.0 * 900.0;
        let a = (d * d + r1 * r1 - r2 * r2) / (2.0 * d);
        let area = PI * (r1 * r1 - a * a);
        let hc = 4.0 * 50.0 * 20.0 / 70.0 * area.sqrt();
        let lambda = hc * (1.0 / c1 + 1.0 / c2);
        TwoSpheres { c1, c2, lambda }
    }
}

/// A heat fix defined after a run, followed by `run N pre no`: LIGGGHTS's manual calls this
/// an error it does not check (run.html); wetdem warns and does the set-up the new fix
/// needs, so the spheres of [`two_fixed_spheres_relax_exponentially`] relax by explicit
/// Euler from the first step of the second run, `ΔT = ΔT0 (1 - λ dt)^n` (1e-9 relative, as
/// there).
#[test]
fn a_fix_defined_before_run_pre_no_gets_its_set_up() {
    let deck = format!(
        "{HEADER}
create_atoms 1 single -0.0044 0.0 0.0 units box
create_atoms 2 single  0.0044 0.0 0.0 units box
set atom 1 diameter 0.010 density 2500
set atom 2 diameter 0.008 density 4000
run 100
fix heat all heat/gran/conduction initial_temperature 300.
set atom 1 property/atom Temp 600.
compute tmax all reduce max f_Temp[0]
compute tmin all reduce min f_Temp[0]
thermo_style custom step c_tmax c_tmin
run 1000 pre no
print \"dT = $(c_tmax-c_tmin)\"
"
    );
    let run = common::deck(&deck, &[]);
    assert!(
        run.stderr
            .contains("run pre no: fixes were defined or removed since the last run"),
        "{}",
        run.stderr
    );
    let dt = printed(&run, "dT");
    let euler = 300.0 * (1.0 - TwoSpheres::new().lambda * 1e-5).powi(1000);
    assert_eq!(dt.len(), 1);
    assert!(
        (dt[0] - euler).abs() <= 1e-9 * euler,
        "dT {}, explicit Euler {euler}",
        dt[0]
    );
}

/// Two fixed spheres (r 5 and 4 mm, overlap 0.2 mm, types 1 and 2) relax towards the
/// capacity-weighted mean temperature: with `C = m c_p` the difference obeys
/// `d(ΔT)/dt = -λ ΔT`, `λ = h_c (1/C1 + 1/C2)`, `h_c = 4 k1 k2/(k1+k2) sqrt(A)` and `A` the
/// intersection circle of the spheres. The engine integrates by explicit Euler, so after
/// n steps `ΔT = ΔT0 (1 - λ dt)^n` (checked to 1e-9 relative: the closed form and the
/// step-by-step sum differ by round-off of ~1e5 steps), which differs from `exp(-λ t)` by
/// `n (λ dt)² / 2` to leading order (checked with that bound, plus 10 % margin).
#[test]
fn two_fixed_spheres_relax_exponentially() {
    let deck = format!(
        "{HEADER}
fix heat all heat/gran/conduction initial_temperature 300.
create_atoms 1 single -0.0044 0.0 0.0 units box
create_atoms 2 single  0.0044 0.0 0.0 units box
set atom 1 diameter 0.010 density 2500
set atom 2 diameter 0.008 density 4000
set atom 1 property/atom Temp 600.
compute tmax all reduce max f_Temp[0]
compute tmin all reduce min f_Temp[0]
thermo_style custom step c_tmax c_tmin f_heat
thermo 10000
variable k loop 10
label loop
run 10000
print \"dT = $(c_tmax-c_tmin)\"
print \"E = $(f_heat)\"
next k
jump SELF loop
"
    );
    let run = common::deck(&deck, &[]);
    let dts = printed(&run, "dT");
    let energies = printed(&run, "E");
    assert_eq!(dts.len(), 10);
    let TwoSpheres { c1, c2, lambda } = TwoSpheres::new();
    let dt = 1e-5;
    for (k, &got) in dts.iter().enumerate() {
        let n = 10000.0 * (k + 1) as f64;
        let euler = 300.0 * (1.0 - lambda * dt).powf(n);
        assert!(
            (got - euler).abs() <= 1e-9 * euler,
            "step {n}: dT {got}, explicit Euler {euler}"
        );
        let exact = 300.0 * (-lambda * dt * n).exp();
        let bound = 1.1 * n * (lambda * dt).powi(2) / 2.0 * exact;
        assert!(
            (got - exact).abs() <= bound,
            "step {n}: dT {got}, exp {exact}, allowed {bound}"
        );
    }
    // the final temperatures approach the capacity-weighted mean, and Σ C T is conserved
    // to round-off (1e-12 relative: ~1e5 updates of two temperatures, each rounded)
    let e0 = c1 * 600.0 + c2 * 300.0;
    for &e in &energies {
        assert!((e - e0).abs() <= 1e-12 * e0, "energy {e}, expected {e0}");
    }
}

/// A bed settling in a box of walls without a temperature (adiabatic) with a hot corner:
/// every flow is between two particles and cancels in the sum, so the thermal energy
/// `Σ m c_p T` stays constant to round-off (1e-12 relative over 5000 steps of 48 particles;
/// each step rounds every temperature once, ~1e-16 each).
#[test]
fn thermal_energy_is_conserved_with_adiabatic_walls() {
    let deck = format!(
        "{HEADER}
fix heat all heat/gran/conduction initial_temperature 300.
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix zw all wall/gran model hertz tangential history primitive type 1 zplane -0.008
fix xw1 all wall/gran model hertz tangential history primitive type 1 xplane -0.008
fix xw2 all wall/gran model hertz tangential history primitive type 1 xplane 0.008
lattice sc 0.004 origin 0.5 0.5 0.5
region bed block -0.006 0.006 -0.006 0.006 -0.006 0.002 units box
create_atoms 1 region bed
set atom * diameter 0.00404 density 3000
region hot block INF 0.0 INF INF INF INF units box
set region hot property/atom Temp 800.
fix integr all nve/sphere
thermo 1000
variable k loop 5
label loop
run 1000
print \"E = $(f_heat)\"
next k
jump SELF loop
"
    );
    let run = common::deck(&deck, &[]);
    let energies = printed(&run, "E");
    assert_eq!(energies.len(), 5);
    let before = energies[0];
    for &e in &energies {
        assert!((e - before).abs() <= 1e-12 * before, "{e} vs {before}");
    }
}

/// One fixed sphere (r 2 mm, type 1: k 50, c_p 500, ρ 2500) pressed 0.1 mm into a wall at
/// 400 K of type 2 (k 20): `dT/dt = h_c (T_w - T) / (m c_p)` with `h_c = 4 k1 k2/(k1+k2)
/// sqrt(π (R² - (R-δ)²))`, so `T_w - T` decays as `(1 - μ dt)^n`, `μ = h_c/(m c_p)`
/// (explicit Euler; 1e-9 relative as for the pair). The first run set-up adds no wall heat
/// (LIGGGHTS), which does not change the temperatures.
#[test]
fn a_hot_wall_heats_a_sphere() {
    let deck = format!(
        "{HEADER}
fix heat all heat/gran/conduction initial_temperature 300.
fix zw all wall/gran model hertz tangential history primitive type 2 zplane 0.0 temperature 400.
create_atoms 1 single 0.0 0.0 0.0019 units box
set atom 1 diameter 0.004 density 2500
compute t all reduce max f_Temp[0]
thermo_style custom step c_t
thermo 5000
run 20000
print \"T = $(c_t)\"
"
    );
    let run = common::deck(&deck, &[]);
    let t = printed(&run, "T")[0];
    let (r, delta) = (0.002_f64, 0.0001_f64);
    let area = PI * (r * r - (r - delta) * (r - delta));
    let hc = 4.0 * 50.0 * 20.0 / 70.0 * area.sqrt();
    let c = 4.0 / 3.0 * PI * r.powi(3) * 2500.0 * 500.0;
    let expected = 400.0 - 100.0 * (1.0 - hc / c * 1e-5).powf(20000.0);
    assert!(
        (t - expected).abs() <= 1e-9 * (400.0 - expected),
        "T {t}, expected {expected}"
    );
}

/// `set ... property/atom Temp` works right after the fix (wetdem) and after `run 0`
/// (what LIGGGHTS requires); both give the same run.
#[test]
fn temperatures_can_be_set_before_and_after_run_0() {
    let body = |set_early: bool| {
        let set = "set atom 1 property/atom Temp 600.\nset atom 2 property/atom heatSource 0.5\n";
        format!(
            "{HEADER}
create_atoms 1 single -0.0044 0.0 0.0 units box
create_atoms 2 single  0.0044 0.0 0.0 units box
fix heat all heat/gran/conduction initial_temperature 300.
{}run 0
{}compute t all reduce max f_Temp[0]
compute q all reduce sum f_heatSource[0]
thermo_style custom step c_t c_q
run 1000
print \"T = $(c_t)\"
print \"Q = $(c_q)\"
",
            if set_early { set } else { "" },
            if set_early { "" } else { set },
        )
    };
    let early = common::deck(&body(true), &[]);
    let late = common::deck(&body(false), &[]);
    assert_eq!(printed(&early, "T"), printed(&late, "T"));
    assert_eq!(printed(&early, "Q"), vec![0.5]);
    assert!(printed(&early, "T")[0] < 600.0);
}

/// A temperature that is not finite stops the run with the particle and the step.
#[test]
fn a_non_finite_temperature_names_particle_and_step() {
    let deck = format!(
        "{HEADER}
fix heat all heat/gran/conduction initial_temperature 300.
create_atoms 1 single 0.0 0.0 0.0 units box
set atom 1 diameter 1e-5 density 2500
set atom 1 property/atom heatSource 1e308
run 10
"
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 1);
    assert!(
        run.stderr
            .contains("particle 1 has a non-finite temperature")
            && run.stderr.contains("at step 1"),
        "{}",
        run.stderr
    );
}

/// Deck errors: each names what is wrong and what would fix it.
#[test]
fn heat_deck_errors() {
    let cases: [(&str, &str); 7] = [
        (
            "fix heat all heat/gran/conduction initial_temperature 300.\nrun 1",
            "needs the global property thermalCapacity, which is not defined; define it with: fix ID all property/global thermalCapacity peratomtype 1.0 1.0",
        ),
        (
            "fix heat all heat/gran/conduction 300.",
            "expected keyword 'initial_temperature', found '300.'",
        ),
        (
            "fix heat all heat/gran initial_temperature 300. contact_aera overlap",
            "did you mean 'contact_area'",
        ),
        (
            "fix heat all heat/gran/conduction initial_temperature 300. contact_area projection area_correction yes",
            "'area_correction yes' needs 'contact_area overlap'",
        ),
        (
            "fix heat all heat/gran/conduction initial_temperature 300. area_correction yes\nrun 1",
            "needs the global property youngsModulusOriginal",
        ),
        (
            "fix zw all wall/gran model hertz primitive type 1 zplane 0.0 temperature 400.\nrun 1",
            "'temperature' needs particle temperatures",
        ),
        (
            "set atom * property/atom Temp 300.",
            "no per-particle property 'Temp' exists",
        ),
    ];
    for (lines, expected) in cases {
        let header = if expected.contains("thermalCapacity") {
            HEADER.replace(
                "fix ftca all property/global thermalCapacity peratomtype 500. 900.\n",
                "",
            )
        } else {
            HEADER.to_string()
        };
        let deck = format!("{header}create_atoms 1 single 0.0 0.0 0.0 units box\n{lines}\n");
        let run = common::deck(&deck, &[]);
        assert_eq!(run.status, 1, "{lines}: {}", run.stderr);
        assert!(
            run.stderr.contains(expected),
            "{lines}: expected '{expected}' in\n{}",
            run.stderr
        );
        assert!(run.stderr.contains("in.deck:"), "located: {}", run.stderr);
    }
}

/// Without the fix a deck has no heat columns at all (the cost of unused physics is zero).
#[test]
fn no_heat_columns_without_the_fix() {
    let deck = format!(
        "{HEADER}create_atoms 1 single 0.0 0.0 0.0 units box
dump d all custom 1 dump.t id f_Temp[0]
run 1
"
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 1);
    assert!(
        run.stderr
            .contains("no per-particle property 'Temp' exists"),
        "{}",
        run.stderr
    );
}
