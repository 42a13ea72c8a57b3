//! The mechanical and heat LIGGGHTS regression decks (tests/regression/CASE, see its README), run end
//! to end by the wetdem binary in a temporary copy of the case folder; wetdem's dumps are
//! compared with LIGGGHTS 3.8's:
//!
//! * `dump.CASE.hp` (`%.16e` numbers): by particle ID, frame by frame, each quantity within
//!   the README's tolerance for the case (stated per case below). The relative error of a
//!   value is `|a - b| / max(|a|, |b|, 1e-12 * max |b| of the column)`, so that values
//!   which are zero in one output do not divide by zero.
//! * `dump.CASE` (default format): the same frames and steps; the header lines (item lines,
//!   step, count, `BOX BOUNDS` codes, `%g` bounds, column header with its trailing space)
//!   byte for byte; per ID the particle line byte for byte where the numbers agree (a token
//!   may differ only where the `%g` values differ within the case's largest tolerance).
//!   Particle order is not compared: LIGGGHTS sorts its particles spatially (README
//!   quirk 4).
//!
//! Each test prints the largest error per quantity (`cargo test -- --nocapture`).

mod common;

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use wetdem::output::dump::reader::{self, DumpFrame};

/// The allowed relative error of one column: `early` at steps <= `until`, `late` after.
struct Tol {
    column: &'static str,
    early: f64,
    until: i64,
    late: f64,
}

/// The same relative tolerance at every step.
const fn tol(column: &'static str, rel: f64) -> Tol {
    Tol {
        column,
        early: rel,
        until: i64::MAX,
        late: rel,
    }
}

/// A tolerance that loosens after step `until`.
const fn tol2(column: &'static str, early: f64, until: i64, late: f64) -> Tol {
    Tol {
        column,
        early,
        until,
        late,
    }
}

fn case_dir(case: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/regression")
        .join(case)
}

/// Runs `in.CASE` with wetdem in a temporary folder holding a copy of it; returns the folder.
fn run_case(case: &str) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("temporary directory");
    let deck = format!("in.{case}");
    std::fs::copy(case_dir(case).join(&deck), dir.path().join(&deck)).expect("deck copied");
    let run = common::run_at(
        dir.path(),
        &["-in", &deck, "-log", "none", "-screen", "none"],
        None,
    );
    assert_eq!(run.status, 0, "{case}: wetdem failed:\n{}", run.stderr);
    dir
}

fn frames(path: &Path) -> Vec<DumpFrame> {
    reader::read_file(path).unwrap_or_else(|e| panic!("{e}"))
}

/// Relative error with a floor (see the module comment).
fn rel_error(a: f64, b: f64, floor: f64) -> f64 {
    if a == b {
        0.0
    } else {
        (a - b).abs() / a.abs().max(b.abs()).max(floor)
    }
}

/// Compares wetdem's high-precision dump with LIGGGHTS's by ID; returns the frames (ours,
/// theirs) for case-specific checks.
fn compare_numbers(case: &str, dir: &Path, tols: &[Tol]) -> (Vec<DumpFrame>, Vec<DumpFrame>) {
    let name = format!("dump.{case}.hp");
    let ours = frames(&dir.join(&name));
    let theirs = frames(&case_dir(case).join(&name));
    let steps = |f: &[DumpFrame]| f.iter().map(|f| f.step).collect::<Vec<_>>();
    assert_eq!(steps(&ours), steps(&theirs), "{case}: dump steps differ");
    for tol in tols {
        let c = theirs[0]
            .column(tol.column)
            .unwrap_or_else(|| panic!("{case}: no column {}", tol.column));
        assert_eq!(ours[0].column(tol.column), Some(c), "{case}: column order");
        let floor = 1e-12
            * theirs
                .iter()
                .flat_map(|f| f.rows.iter().map(|r| r[c].abs()))
                .fold(0.0, f64::max);
        let (mut early, mut late) = ((0.0f64, 0), (0.0f64, 0));
        for (o, t) in ours.iter().zip(&theirs) {
            let o_rows = o.by_id().expect("id column");
            assert_eq!(
                o.rows.len(),
                t.rows.len(),
                "{case} step {}: particle count",
                t.step
            );
            for row in &t.rows {
                let id = row[0] as i64;
                let mine = o_rows
                    .get(&id)
                    .unwrap_or_else(|| panic!("{case} step {}: particle {id} missing", t.step));
                let e = rel_error(mine[c], row[c], floor);
                let (max, limit) = if t.step <= tol.until {
                    (&mut early, tol.early)
                } else {
                    (&mut late, tol.late)
                };
                if e > max.0 {
                    *max = (e, t.step);
                }
                assert!(
                    e <= limit,
                    "{case} step {} particle {id} {}: wetdem {:e}, LIGGGHTS {:e}, relative error {e:e} > {limit:e}",
                    t.step,
                    tol.column,
                    mine[c],
                    row[c]
                );
            }
        }
        let describe = |(e, step): (f64, i64), limit: f64| {
            if e == 0.0 {
                format!("exact (tolerance {limit:.0e})")
            } else {
                format!("max rel. error {e:.2e} at step {step} (tolerance {limit:.0e})")
            }
        };
        let late_text = if tol.until == i64::MAX {
            String::new()
        } else {
            format!("; after step {}: {}", tol.until, describe(late, tol.late))
        };
        println!(
            "{case} {:>7}: {}{late_text}",
            tol.column,
            describe(early, tol.early)
        );
    }
    (ours, theirs)
}

/// Splits a dump text into frames of lines.
fn text_frames(text: &str) -> Vec<Vec<&str>> {
    let mut out: Vec<Vec<&str>> = Vec::new();
    for line in text.split_inclusive('\n') {
        if line == "ITEM: TIMESTEP\n" {
            out.push(Vec::new());
        }
        out.last_mut()
            .expect("starts with ITEM: TIMESTEP")
            .push(line);
    }
    out
}

/// Checks the default-format dump against LIGGGHTS's text (see the module comment);
/// `rel` bounds the difference of a `%g` token that is not identical.
fn compare_layout(case: &str, dir: &Path, rel: f64) {
    let name = format!("dump.{case}");
    let ours = std::fs::read_to_string(dir.join(&name)).expect("wetdem's dump");
    let theirs = std::fs::read_to_string(case_dir(case).join(&name)).expect("LIGGGHTS's dump");
    let (ours, theirs) = (text_frames(&ours), text_frames(&theirs));
    assert_eq!(ours.len(), theirs.len(), "{case}: number of frames");
    let (mut identical, mut rows) = (0, 0);
    for (o, t) in ours.iter().zip(&theirs) {
        assert_eq!(o[..9], t[..9], "{case}: frame header");
        assert!(
            t[8].ends_with(" \n"),
            "column header keeps its trailing space"
        );
        let by_id = |lines: &[&str]| -> HashMap<String, String> {
            lines[9..]
                .iter()
                .map(|l| (l.split(' ').next().unwrap().to_string(), l.to_string()))
                .collect()
        };
        let (o_lines, t_lines) = (by_id(o), by_id(t));
        assert_eq!(
            o_lines.len(),
            t_lines.len(),
            "{case}: rows in frame {}",
            t[1]
        );
        for (id, t_line) in &t_lines {
            rows += 1;
            let o_line = &o_lines[id];
            if o_line == t_line {
                identical += 1;
                continue;
            }
            assert!(
                o_line.ends_with(" \n"),
                "{case}: trailing space in '{o_line}'"
            );
            let (ot, tt): (Vec<&str>, Vec<&str>) =
                (o_line.split(' ').collect(), t_line.split(' ').collect());
            assert_eq!(
                ot.len(),
                tt.len(),
                "{case}: fields of '{o_line}' vs '{t_line}'"
            );
            for (a, b) in ot.iter().zip(&tt) {
                if a != b {
                    let (x, y): (f64, f64) = (a.parse().unwrap(), b.parse().unwrap());
                    assert!(
                        rel_error(x, y, 0.0) <= rel.max(1e-5),
                        "{case} frame {}: '{a}' vs LIGGGHTS '{b}'",
                        t[1].trim()
                    );
                }
            }
        }
    }
    println!(
        "{case} dump.{case}: {} frames, headers identical, {identical}/{rows} particle lines byte-identical",
        ours.len()
    );
}

/// The frame at `step`.
fn at(frames: &[DumpFrame], step: i64) -> &DumpFrame {
    frames.iter().find(|f| f.step == step).expect("frame")
}

/// wall_drop: hertz + history wall, gravity, one sphere bouncing.
/// Tolerances (README): z, vz relative 1e-6 over the first bounce (contact ends before step
/// 1560), 1e-4 afterwards (README: "at last step"); fz has none in the README: the same as
/// vz. Rebound ratio of the first bounce: 1e-4 absolute.
#[test]
fn wall_drop_matches_liggghts() {
    let case = "wall_drop";
    let dir = run_case(case);
    let (ours, theirs) = compare_numbers(
        case,
        dir.path(),
        &[
            tol2("z", 1e-6, 1560, 1e-4),
            tol2("vz", 1e-6, 1560, 1e-4),
            tol2("fz", 1e-6, 1560, 1e-4),
        ],
    );
    let rebound = |f: &[DumpFrame]| {
        let r = 0.005;
        let z = |k: usize| f[k].value(1, "z").unwrap();
        let first = (0..f.len()).find(|&k| z(k) < r).expect("contact");
        let mut k = first;
        while z(k + 1) < r {
            k += 1;
        }
        -f[k + 1].value(1, "vz").unwrap() / f[first - 1].value(1, "vz").unwrap()
    };
    let (a, b) = (rebound(&ours), rebound(&theirs));
    println!(
        "{case} rebound ratio: wetdem {a:.6}, LIGGGHTS {b:.6}, |diff| {:.1e} (tolerance 1e-4)",
        (a - b).abs()
    );
    assert!((a - b).abs() <= 1e-4);
    compare_layout(case, dir.path(), 1e-4);
}

/// head_on_*: two spheres, no gravity. Tolerances (README): vx after the collision and x at
/// the last step relative 1e-9; applied here to x, vx and fx (README: none for fx) at every
/// dumped step.
fn head_on(case: &str) {
    let dir = run_case(case);
    compare_numbers(
        case,
        dir.path(),
        &[tol("x", 1e-9), tol("vx", 1e-9), tol("fx", 1e-9)],
    );
    compare_layout(case, dir.path(), 1e-9);
}

#[test]
fn head_on_hertz_matches_liggghts() {
    head_on("head_on_hertz");
}

#[test]
fn head_on_hooke_matches_liggghts() {
    head_on("head_on_hooke");
}

/// oblique_rolling_*: rolling friction on pair and wall. Tolerances (README): relative
/// 1e-8 up to the landing (step 24000), 1e-5 for the final velocities and spins; applied to
/// every dumped quantity.
fn oblique(case: &str) {
    let dir = run_case(case);
    let columns = [
        "x", "y", "z", "vx", "vy", "vz", "omegax", "omegay", "omegaz",
    ];
    let tols: Vec<Tol> = columns.iter().map(|c| tol2(c, 1e-8, 24000, 1e-5)).collect();
    compare_numbers(case, dir.path(), &tols);
    compare_layout(case, dir.path(), 1e-5);
}

#[test]
fn oblique_rolling_cdt_matches_liggghts() {
    oblique("oblique_rolling_cdt");
}

#[test]
fn oblique_rolling_epsd2_matches_liggghts() {
    oblique("oblique_rolling_epsd2");
}

/// cohesion_sjkr: pair A (ids 1, 2) sticks, pair B (3, 4) separates. Tolerances (README):
/// equilibrium overlap of A relative 1e-6, COR of B 1e-6 absolute; x, vx, fx (README: none)
/// relative 1e-6 at every dumped step.
#[test]
fn cohesion_sjkr_matches_liggghts() {
    let case = "cohesion_sjkr";
    let dir = run_case(case);
    let (ours, theirs) = compare_numbers(
        case,
        dir.path(),
        &[tol("x", 1e-6), tol("vx", 1e-6), tol("fx", 1e-6)],
    );
    let last = theirs.last().unwrap().step;
    let numbers = |f: &[DumpFrame]| {
        let f = at(f, last);
        let x = |id| f.value(id, "x").unwrap();
        let vx = |id| f.value(id, "vx").unwrap();
        (0.004 - (x(2) - x(1)), (vx(4) - vx(3)) / (0.5 - -0.5))
    };
    let ((overlap, cor), (overlap_l, cor_l)) = (numbers(&ours), numbers(&theirs));
    println!(
        "{case} overlap A {overlap:e} (LIGGGHTS {overlap_l:e}, rel. error {:.1e}, tolerance 1e-6); COR B {cor:.6} (LIGGGHTS {cor_l:.6}, |diff| {:.1e}, tolerance 1e-6)",
        rel_error(overlap, overlap_l, 0.0),
        (cor - cor_l).abs()
    );
    assert!(rel_error(overlap, overlap_l, 0.0) <= 1e-6);
    assert!((cor - cor_l).abs() <= 1e-6);
    compare_layout(case, dir.path(), 1e-6);
}

/// heat_two_spheres: two fixed spheres (no integrator) conducting through their contact.
/// Tolerances (README): temperature relative 1e-10 (a smooth ODE, only round-off differs);
/// the heat flux, h_c times the temperature difference, the same.
#[test]
fn heat_two_spheres_matches_liggghts() {
    let case = "heat_two_spheres";
    let dir = run_case(case);
    compare_numbers(
        case,
        dir.path(),
        &[tol("f_Temp[0]", 1e-10), tol("f_heatFlux[0]", 1e-10)],
    );
    compare_layout(case, dir.path(), 1e-10);
}

/// heat_bed: 32 spheres settling in a box of adiabatic walls, a hot corner conducting into
/// the rest. Tolerances (README): Temp relative 1e-6, z relative 1e-8 (summation order
/// separates symmetric particles at 1e-13); heatFlux (README: none) 1e-6 like Temp.
#[test]
fn heat_bed_matches_liggghts() {
    let case = "heat_bed";
    let dir = run_case(case);
    compare_numbers(
        case,
        dir.path(),
        &[
            tol("z", 1e-8),
            tol("f_Temp[0]", 1e-6),
            tol("f_heatFlux[0]", 1e-6),
        ],
    );
    compare_layout(case, dir.path(), 1e-6);
}

/// periodic_pbc: `boundary p p f`, wrapping and a collision across the x boundary.
/// Tolerances (README): positions (wrapped and unwrapped) relative 1e-10, image flags exact;
/// velocities and spin (README: none) relative 1e-10.
#[test]
fn periodic_pbc_matches_liggghts() {
    let case = "periodic_pbc";
    let dir = run_case(case);
    let mut tols: Vec<Tol> = ["x", "y", "z", "xu", "yu", "vx", "vy", "omegaz"]
        .iter()
        .map(|c| tol(c, 1e-10))
        .collect();
    tols.extend(["ix", "iy", "iz"].iter().map(|c| tol(c, 0.0)));
    compare_numbers(case, dir.path(), &tols);
    compare_layout(case, dir.path(), 1e-10);
}

/// Every file under `dir` (recursively), as paths relative to it, without decks and logs.
fn outputs(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut pending = vec![dir.to_path_buf()];
    while let Some(d) = pending.pop() {
        for entry in std::fs::read_dir(&d).expect("readable folder") {
            let path = entry.expect("folder entry").path();
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            if path.is_dir() {
                pending.push(path);
            } else if !name.starts_with("in.") && !name.starts_with("log.") {
                found.push(path.strip_prefix(dir).unwrap().to_path_buf());
            }
        }
    }
    found.sort();
    found
}

/// dump_formats: every output format and dump_modify setting wetdem has (custom default and
/// user formats, `*` files with padding, custom/vtk ASCII and binary with their bounding-box
/// files, `every v_name` with `first yes`, the schedule across two runs). Tolerance: none,
/// every file byte for byte (all dumps are sorted by ID).
#[test]
fn dump_formats_match_liggghts_byte_for_byte() {
    let case = "dump_formats";
    let dir = run_case(case);
    let expected = outputs(&case_dir(case));
    assert_eq!(outputs(dir.path()), expected, "{case}: the files written");
    for file in &expected {
        let ours = std::fs::read(dir.path().join(file)).unwrap();
        let theirs = std::fs::read(case_dir(case).join(file)).unwrap();
        assert!(
            ours == theirs,
            "{case}: {} differs from LIGGGHTS's",
            file.display()
        );
    }
    println!("{case}: {} files byte-identical", expected.len());
}
