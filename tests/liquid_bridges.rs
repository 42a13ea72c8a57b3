//! Liquid bridges (`cohesion easo/capillary/viscous`, `washino/capillary/viscous`) and the
//! liquid transport step, run through the binary: the rupture distance, the split of the
//! liquid at rupture and its conservation, the per-particle liquid outputs and `set`, and
//! the errors and warnings of docs/liquid-bridges.md. The trajectories themselves are
//! checked against LIGGGHTS by tests/regression/liquid_bridge_{easo,washino}.

mod common;

use std::f64::consts::PI;

/// Two spheres (r 1 mm and 0.8 mm) just touching (overlap 10 µm) and moving apart at
/// ±`speed` m/s. `fix setforce 0 0 0` after the integrator's force stage keeps the
/// velocities constant, so the gap at step k is known exactly: the bridge laws are tested
/// on a prescribed motion.
fn deck(model: &str, contents: (f64, f64), speed: f64, extra: &str) -> String {
    format!(
        "atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region reg block -0.01 0.01 -0.01 0.01 -0.01 0.01 units box
create_box 1 reg
neighbor 0.0005 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.9
fix m4 all property/global coefficientFriction peratomtypepair 1 0.3
fix lb1 all property/global surfaceLiquidContentInitial scalar {c1}
fix lb2 all property/global surfaceTension scalar 0.072
fix lb3 all property/global fluidViscosity scalar 0.001
fix lb4 all property/global contactAngle peratomtype 30
fix lb5 all property/global minSeparationDistanceRatio scalar 1.01
fix lb6 all property/global maxSeparationDistanceRatio scalar 1.1
pair_style gran model hertz tangential history cohesion {model}
pair_coeff * *
timestep 1.0e-6
create_atoms 1 single -0.000995 0.0 0.0 units box
create_atoms 1 single 0.000795 0.0 0.0 units box
set atom 1 diameter 0.0020 density 2500
set atom 2 diameter 0.0016 density 2500
set atom 2 property/atom surfaceLiquidContent {c2}
velocity all set 0.0 0.0 0.0 units box
set atom 1 vx -{speed}
set atom 2 vx {speed}
fix integr all nve/sphere
fix hold all setforce 0.0 0.0 0.0
{extra}
dump d all custom 1 dump.liquid id x radius f_surfaceLiquidContent[0] f_liquidFlux[0]
dump_modify d sort id format \"%d %.17e %.17e %.17e %.17e\"
run 2000
",
        c1 = contents.0,
        c2 = contents.1,
    )
}

/// One particle's row of a dump frame.
#[derive(Clone, Copy, Debug)]
struct Row {
    x: f64,
    radius: f64,
    content: f64,
    flux: f64,
}

/// Runs a deck and reads `dump.liquid` as (step, [particle 1, particle 2]).
fn run(text: &str) -> (common::Run, Vec<(i64, [Row; 2])>) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("in.deck"), text).unwrap();
    let out = common::run_at(dir.path(), &["-in", "in.deck", "-log", "none"], None);
    let dump = std::fs::read_to_string(dir.path().join("dump.liquid")).unwrap_or_default();
    let lines: Vec<&str> = dump.lines().collect();
    let mut frames = Vec::new();
    let mut i = 0;
    while i + 10 < lines.len() {
        let step: i64 = lines[i + 1].trim().parse().unwrap();
        let row = |k: usize| {
            let v: Vec<f64> = lines[i + 9 + k]
                .split_whitespace()
                .map(|w| w.parse().unwrap())
                .collect();
            Row {
                x: v[1],
                radius: v[2],
                content: v[3],
                flux: v[4],
            }
        };
        frames.push((step, [row(0), row(1)]));
        i += 11;
    }
    (out, frames)
}

fn gap(rows: &[Row; 2]) -> f64 {
    (rows[1].x - rows[0].x) - (rows[0].radius + rows[1].radius)
}

/// The step whose frame holds the non-zero fluxes, and the frames before and at it.
fn rupture(frames: &[(i64, [Row; 2])]) -> (usize, &[Row; 2], &[Row; 2]) {
    let k = frames
        .iter()
        .position(|(_, r)| r[0].flux != 0.0)
        .expect("the bridge ruptures within the run");
    assert!(
        frames.iter().filter(|(_, r)| r[0].flux != 0.0).count() == 1,
        "liquidFlux is non-zero in the rupture step's frame only"
    );
    (k, &frames[k - 1].1, &frames[k].1)
}

fn solid_volume(r: f64) -> f64 {
    4.0 / 3.0 * PI * r * r * r
}

/// Σ c_i V_i of a frame (% m³).
fn liquid(rows: &[Row; 2]) -> f64 {
    rows.iter()
        .map(|r| r.content * solid_volume(r.radius))
        .sum()
}

#[test]
fn easo_bridge_breaks_at_the_maximum_separation_distance() {
    // c = 1.0 / 0.2: the Lian distance (1 + θ/2) V_b^(1/3) is ~0.65 mm, beyond the cut-off
    // (maxSeparationDistanceRatio - 1)(R1 + R2) = 0.18 mm, which therefore decides.
    let (out, frames) = run(&deck("easo/capillary/viscous", (1.0, 0.2), 0.1, ""));
    assert_eq!(out.status, 0, "{}", out.stderr);
    let (_, before, at) = rupture(&frames);
    let max_gap = 0.1 * 1.8e-3;
    // the gap grows by 2e-7 m per step; the rule is `gap > max_gap` at the rupture step
    assert!(
        gap(before) <= max_gap && gap(at) > max_gap,
        "{} {}",
        gap(before),
        gap(at)
    );
}

#[test]
fn washino_bridge_breaks_at_the_lian_rupture_distance() {
    // Small films: s_rupture = (1 + θ_eff/2) V_b^(1/3) with V_b = 0.05 (c1 V1 + c2 V2)
    // (contents read as fractions of the solid volume, as LIGGGHTS's laws do) and
    // θ_eff = ½ θ1 θ2 in radians (LIGGGHTS 3.8's effective angle, contactAngle in degrees).
    let (c1, c2) = (0.001, 0.0005);
    let (out, frames) = run(&deck("washino/capillary/viscous", (c1, c2), 0.1, ""));
    assert_eq!(out.status, 0, "{}", out.stderr);
    let (_, before, at) = rupture(&frames);
    let theta = 30.0 * PI / 180.0;
    let theta_eff = 0.5 * theta * theta;
    let bridge = 0.05 * (c1 * solid_volume(1e-3) + c2 * solid_volume(8e-4));
    let lian = (1.0 + 0.5 * theta_eff) * bridge.cbrt();
    assert!(lian < 1.8e-4, "the Lian distance decides in this case");
    // consecutive frames bracket it (steps of 2e-7 m; LIGGGHTS's rounded 4/3 moves the
    // distance by 1e-10 relative, far inside a step)
    assert!(
        gap(before) < lian && gap(at) > lian,
        "{} {lian} {}",
        gap(before),
        gap(at)
    );
}

#[test]
fn rupture_splits_the_bridge_by_solid_volume_and_conserves_liquid() {
    for model in ["easo/capillary/viscous", "washino/capillary/viscous"] {
        let (out, frames) = run(&deck(model, (1.0, 0.2), 0.1, ""));
        assert_eq!(out.status, 0, "{model}: {}", out.stderr);
        let (_, before, at) = rupture(&frames);
        // Σ c V: tolerance 4 ulps of the sum (the fluxes are computed from the same film
        // volumes and applied as c += q Δt; conservation holds to round-off only)
        let (l0, l1) = (liquid(before), liquid(at));
        assert!(((l1 - l0) / l0).abs() < 1e-15, "{model}: {l0} -> {l1}");
        // φ1 = 1 / (1 + (R2/R1)³) of the bridge goes to particle 1
        let (r1, r2) = (1e-3f64, 8e-4f64);
        let phi = 1.0 / (1.0 + (r2 / r1).powi(3));
        let (v1, v2) = (solid_volume(r1), solid_volume(r2));
        let (given1, given2) = if model.starts_with("easo") {
            let s = r1 + r2;
            (
                0.5 * before[0].content * v1 * (1.0 - (1.0 - r2 * r2 / (s * s)).sqrt()),
                0.5 * before[1].content * v2 * (1.0 - (1.0 - r1 * r1 / (s * s)).sqrt()),
            )
        } else {
            (0.05 * before[0].content * v1, 0.05 * before[1].content * v2)
        };
        let bridge = given1 + given2;
        let expected = before[0].content + (phi * bridge - given1) / v1;
        // tolerance 1e-12: LIGGGHTS's 1333.333333 for 4000/3 cancels in the ratio
        assert!(
            ((at[0].content - expected) / expected).abs() < 1e-12,
            "{model}: {} vs {expected}",
            at[0].content
        );
    }
}

#[test]
fn the_liquid_outputs_exist_right_after_the_pair_style() {
    let text = deck("easo/capillary/viscous", (1.0, 0.2), 0.1, "").replace("run 2000", "run 0")
        + "compute total all reduce sum f_surfaceLiquidContent[0]
variable volume equal f_liquidtransfer[1]
thermo_style custom step c_total f_liquidtransfer
run 0
print \"liquid ${volume}\"
";
    let (out, frames) = run(&text);
    assert_eq!(out.status, 0, "{}", out.stderr);
    let (_, rows) = frames[0];
    assert_eq!((rows[0].content, rows[1].content), (1.0, 0.2));
    assert_eq!((rows[0].flux, rows[1].flux), (0.0, 0.0));
    assert!(out.stdout.contains("1.2"), "thermo sum c: {}", out.stdout);
    let volume = 1.0 * solid_volume(1e-3) + 0.2 * solid_volume(8e-4);
    let line = out
        .stdout
        .lines()
        .find_map(|l| l.strip_prefix("liquid "))
        .unwrap();
    // %.15g printing: 1e-14 relative
    let printed: f64 = line.trim().parse().unwrap();
    assert!(
        ((printed - volume) / volume).abs() < 1e-14,
        "{printed} vs {volume}"
    );
}

#[test]
fn dry_decks_have_no_liquid_properties() {
    let text = format!(
        "{}create_atoms 1 single 0.0 0.0 0.05 units box\nset atom 1 property/atom surfaceLiquidContent 1.0\n",
        common::HERTZ_BOX
    );
    let out = common::deck(&text, &[]);
    assert_eq!(out.status, 1);
    assert!(
        out.stderr
            .contains("no per-particle property 'surfaceLiquidContent' exists"),
        "{}",
        out.stderr
    );
}

#[test]
fn a_missing_property_names_it_and_the_line_that_defines_it() {
    let text = deck("easo/capillary/viscous", (1.0, 0.2), 0.1, "").replace(
        "fix lb3 all property/global fluidViscosity scalar 0.001\n",
        "",
    );
    let (out, _) = run(&text);
    assert_eq!(out.status, 1);
    assert!(out.stderr.contains("fluidViscosity"), "{}", out.stderr);
    assert!(
        out.stderr
            .contains("fix ID all property/global fluidViscosity scalar"),
        "{}",
        out.stderr
    );
    let text = deck("washino/capillary/viscous", (1.0, 0.2), 0.1, "").replace(
        "cohesion washino/capillary/viscous",
        "cohesion washino/capillary/viscous modifyLbVolume on",
    );
    let (out, _) = run(&text);
    assert_eq!(out.status, 1);
    assert!(
        out.stderr
            .contains("fix ID all property/global lbVolumeFraction scalar"),
        "{}",
        out.stderr
    );
}

#[test]
fn walls_are_refused() {
    let text = deck("easo/capillary/viscous", (1.0, 0.2), 0.1, "").replace(
        "fix integr all nve/sphere",
        "fix wall all wall/gran model hertz tangential history cohesion easo/capillary/viscous primitive type 1 zplane -0.005\nfix integr all nve/sphere",
    );
    let (out, _) = run(&text);
    assert_eq!(out.status, 1);
    assert!(
        out.stderr.contains(
            "cohesion easo/capillary/viscous can only be used in pair_style gran, not in fix wall/gran"
        ),
        "{}",
        out.stderr
    );
}

#[test]
fn negative_liquid_content_is_reported_with_particle_and_step() {
    // a sink of 1000 %/s empties 0.2 % in 200 steps of 1 µs: step 201 goes negative
    let (out, _) = run(&deck(
        "easo/capillary/viscous",
        (1.0, 0.2),
        0.1,
        "set atom 2 property/atom liquidSource -1000.0",
    ));
    assert_eq!(out.status, 0, "{}", out.stderr);
    let all = format!("{}{}", out.stdout, out.stderr);
    let warning = all
        .lines()
        .find(|l| l.contains("negative surfaceLiquidContent"))
        .unwrap_or_else(|| panic!("{all}"));
    assert!(warning.contains("particle 2"), "{warning}");
    assert!(warning.contains("at step 20"), "{warning}");
}

#[test]
fn washino_keywords_limit_the_content_and_scale_the_bridge() {
    // limitLiquidContent: c1 = 1.0 is cut to maxLiquidContent 0.5 at the first contact, and
    // maxSeparationDistanceRatio is replaced (with LIGGGHTS's warning).
    let text = deck("washino/capillary/viscous", (1.0, 0.2), 0.1, "").replace(
        "cohesion washino/capillary/viscous",
        "cohesion washino/capillary/viscous limitLiquidContent on",
    );
    let text = text.replace(
        "pair_style gran",
        "fix lb7 all property/global maxLiquidContent peratomtype 0.5\npair_style gran",
    );
    let (out, frames) = run(&text);
    assert_eq!(out.status, 0, "{}", out.stderr);
    assert_eq!(frames[1].1[0].content, 0.5);
    let all = format!("{}{}", out.stdout, out.stderr);
    assert!(
        all.contains("maxSeparationDistanceRatio being overwritten by"),
        "{all}"
    );
    // modifyLbVolume: the bridge takes lbVolumeFraction 0.2 of the films
    let text = deck("washino/capillary/viscous", (0.001, 0.0005), 0.1, "")
        .replace(
            "cohesion washino/capillary/viscous",
            "cohesion washino/capillary/viscous modifyLbVolume on",
        )
        .replace(
            "pair_style gran",
            "fix lb8 all property/global lbVolumeFraction scalar 0.2\npair_style gran",
        );
    let (out, frames) = run(&text);
    assert_eq!(out.status, 0, "{}", out.stderr);
    let (_, before, at) = rupture(&frames);
    let theta = 30.0 * PI / 180.0;
    let bridge = 0.2 * (0.001 * solid_volume(1e-3) + 0.0005 * solid_volume(8e-4));
    let lian = (1.0 + 0.25 * theta * theta) * bridge.cbrt();
    assert!(
        gap(before) < lian && gap(at) > lian,
        "{} {lian} {}",
        gap(before),
        gap(at)
    );
}
