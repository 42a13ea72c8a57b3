//! How often a deck writes output does not change its trajectory. Between two steps without
//! output the run loop does nve/sphere's second half kick and the next step's first half
//! in one pass, and clears the forces in it when no fix acts before the next force pass
//! (`Fix::final_and_next_initial_integrate`); with output at every step it does neither.
//! Both must give the same numbers to the last bit, so the frames a deck writes every 50
//! steps are compared with those of the same deck writing every step (`%.17e`, exact
//! text equality: the operations are the same, in the same order). heat/gran's halves
//! commute with nve/sphere's (`Fix::commutes_with_integration`), so a deck with heat
//! conduction keeps the single pass; its temperatures are compared too.

mod common;

use std::collections::HashMap;

/// An overlapping bed of 3 mm spheres 2.8 mm apart, resting on a wall it overlaps, under
/// gravity: every particle has contacts, so its forces change at every step. `columns`
/// are dumped after the motion's, at `%.17e`.
fn deck(every: u64, extra: &str, columns: &[&str]) -> String {
    let names: String = columns.iter().map(|c| format!(" {c}")).collect();
    let formats = " %.17e".repeat(columns.len());
    format!(
        "{}
lattice sc 0.0028 origin 0.5 0.5 0.5
region fill block -0.007 0.007 -0.007 0.007 0.0 0.0168 units box
create_atoms 1 region fill
set group all diameter 0.003 density 2500
velocity all set 0.01 0 -0.02 units box
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix floor all wall/gran model hertz tangential history primitive type 1 zplane 0.0
{extra}
fix integr all nve/sphere
thermo {every}
dump d all custom {every} dump.bed id x y z vx vy vz fx fy fz omegax omegay omegaz{names}
dump_modify d sort id format \"%d %.17e %.17e %.17e %.17e %.17e %.17e %.17e %.17e %.17e %.17e %.17e %.17e{formats}\"
run 300
",
        common::HERTZ_BOX
    )
}

/// The frames of a dump file by step (each frame's text from its `ITEM: TIMESTEP` on).
fn frames(text: &str) -> HashMap<String, String> {
    text.split("ITEM: TIMESTEP\n")
        .filter(|f| !f.is_empty())
        .map(|f| (f.lines().next().unwrap_or("").to_string(), f.to_string()))
        .collect()
}

/// The dump of the deck writing every `every` steps.
fn dump(every: u64, extra: &str, columns: &[&str]) -> HashMap<String, String> {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("in.deck"), deck(every, extra, columns)).unwrap();
    let r = common::run_at(dir.path(), &["-in", "in.deck", "-log", "none"], None);
    assert_eq!(r.status, 0, "{}", r.stderr);
    frames(&std::fs::read_to_string(dir.path().join("dump.bed")).unwrap())
}

/// Frames every 50 steps equal the frames of those steps written every step.
fn same_frames(extra: &str, columns: &[&str]) {
    let sparse = dump(50, extra, columns);
    let dense = dump(1, extra, columns);
    assert_eq!(sparse.len(), 7, "steps 0, 50, ..., 300");
    assert_eq!(dense.len(), 301);
    for (step, frame) in &sparse {
        assert!(
            dense.get(step) == Some(frame),
            "step {step} differs ({extra:?})"
        );
    }
}

/// nve/sphere with post-force fixes only: one pass integrates and clears the forces.
#[test]
fn sparse_output_gives_the_frames_of_output_at_every_step() {
    same_frames("", &[]);
}

/// With a post-integrate fix (a reflecting wall the bed does not reach) the pass leaves the
/// clearing to the force pass.
#[test]
fn sparse_output_gives_the_same_frames_with_a_post_integrate_fix() {
    same_frames("fix top all wall/reflect zhi 0.05", &[]);
}

/// With heat conduction, whose halves commute with nve/sphere's, the single pass stays
/// (the test checks the outcome, not which path ran): positions and temperatures of the
/// sparse frames equal those written every step. Half of the bed starts hot, so every
/// contact across the middle conducts.
#[test]
fn sparse_output_gives_the_same_frames_and_temperatures_with_heat_conduction() {
    let heat = "fix k all property/global thermalConductivity peratomtype 5.0
fix c all property/global thermalCapacity peratomtype 800.0
fix heat all heat/gran/conduction initial_temperature 300.0
region hot block INF INF INF INF INF 0.008 units box
set region hot property/atom Temp 400.0";
    same_frames(heat, &["f_Temp[0]", "f_heatFlux[0]"]);
}

/// With liquid bridges, whose transport's halves commute with nve/sphere's too: positions
/// and liquid contents equal those written every step. Half of the bed starts wetter; the
/// overlapping bed springs apart, and the bridges that rupture pass liquid on.
#[test]
fn sparse_output_gives_the_same_frames_and_contents_with_liquid_bridges() {
    let liquid = format!(
        "fix lb1 all property/global surfaceLiquidContentInitial scalar 0.5
{}region wet block INF INF INF INF INF 0.008 units box
set region wet property/atom surfaceLiquidContent 2.0",
        common::EASO_WATER
    );
    let columns = ["f_surfaceLiquidContent[0]", "f_liquidFlux[0]"];
    same_frames(&liquid, &columns);
    // Liquid moved: some content in a frame is neither of the two initial ones.
    let moved = dump(50, &liquid, &columns).values().any(|frame| {
        frame.lines().filter_map(|l| l.split(' ').nth(13)).any(|c| {
            c.starts_with(|d: char| d.is_ascii_digit())
                && !["5.00000000000000000e-01", "2.00000000000000000e+00"].contains(&c)
        })
    });
    assert!(moved, "no liquid passed between particles");
}
