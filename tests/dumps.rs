//! `dump`, `dump_modify` and `undump` from decks: when frames are written, where, in which
//! order, and the errors. (The formats themselves are compared with LIGGGHTS's files in
//! tests/regression_dumps.rs.)

mod common;

use std::path::Path;
use wetdem::output::dump::reader;

/// Two free spheres (no contacts) moving along x in a box periodic in x.
const SETUP: &str = "\
atom_style granular
boundary p p f
region reg block 0 1 0 1 0 1 units box
create_box 2 reg
create_atoms 2 single 0.5 0.5 0.5 units box
create_atoms 1 single 0.2 0.5 0.6 units box
set atom * diameter 0.1 density 1000
velocity all set 1.0 0 0 units box
set atom 2 vz -0.5
timestep 1e-5
fix integr all nve/sphere
";

/// Runs SETUP plus `deck` in a temporary folder; returns it with the run.
fn run(deck: &str, extra: &[&str]) -> (tempfile::TempDir, common::Run) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("in.deck"), format!("{SETUP}{deck}")).unwrap();
    let mut args = vec!["-in", "in.deck", "-log", "none"];
    args.extend_from_slice(extra);
    let r = common::run_at(dir.path(), &args, None);
    (dir, r)
}

fn ok(deck: &str) -> tempfile::TempDir {
    let (dir, r) = run(deck, &[]);
    assert_eq!(r.status, 0, "{}", r.stderr);
    dir
}

/// The steps of the frames of a dump custom file.
fn steps(path: &Path) -> Vec<i64> {
    reader::read_file(path)
        .unwrap()
        .iter()
        .map(|f| f.step)
        .collect()
}

/// The error a deck stops with (stderr).
fn error(deck: &str) -> String {
    let (_, r) = run(deck, &[]);
    assert_eq!(r.status, 1, "the deck should fail:\n{}", r.stdout);
    r.stderr
}

#[test]
fn frames_at_setup_and_multiples_of_n_once_each() {
    // LIGGGHTS: set-up of each run if a multiple of N not yet written, then multiples of N
    // (not the last step of a run that is none).
    let dir = ok("dump d all custom 50 dump.a id x\nrun 75\nrun 75\nrun 50\nrun 0\n");
    assert_eq!(steps(&dir.path().join("dump.a")), [0, 50, 100, 150, 200]);
    let dir =
        ok("run 30\ndump d all custom 50 dump.b id x\nrun 40\ndump_modify d every 7\nrun 10\n");
    assert_eq!(steps(&dir.path().join("dump.b")), [50, 70, 77]);
}

#[test]
fn first_yes_writes_the_first_setup_step_only() {
    let dir =
        ok("run 17\ndump d all custom 50 dump.a id\ndump_modify d first yes\nrun 40\nrun 0\n");
    assert_eq!(steps(&dir.path().join("dump.a")), [17, 50]);
}

#[test]
fn every_variable_gives_the_next_step_and_skips_the_setup_step() {
    // Observed in LIGGGHTS (tests/regression/README.md quirk 6): 30 60 90, then the second
    // run's set-up evaluates the variable again (100+30).
    let deck = "variable nd equal step+30\ndump d all custom 50 dump.a id\n\
                dump_modify d every v_nd\nrun 100\nrun 100\n";
    let dir = ok(deck);
    assert_eq!(
        steps(&dir.path().join("dump.a")),
        [30, 60, 90, 130, 160, 190]
    );
    let stderr = error(
        "variable nd equal 5\ndump d all custom 50 dump.a id\ndump_modify d every v_nd\nrun 10\n",
    );
    assert!(stderr.contains("must give a later step"), "{stderr}");
    let stderr = error(
        "variable nd atom 5\ndump d all custom 50 dump.a id\ndump_modify d every v_nd\nrun 10\n",
    );
    assert!(stderr.contains("not equal-style"), "{stderr}");
}

#[test]
fn star_files_padding_sort_and_group() {
    let dir = ok("group two id 2\n\
                  dump d all custom 20 out/frame.*.txt id type x\n\
                  dump_modify d pad 4 sort id\n\
                  dump g two custom 20 two.dump id\n\
                  run 40\n");
    for step in ["0000", "0020", "0040"] {
        let frames = reader::read_file(&dir.path().join(format!("out/frame.{step}.txt"))).unwrap();
        let ids: Vec<f64> = frames[0].rows.iter().map(|r| r[0]).collect();
        assert_eq!(ids, [1.0, 2.0], "sorted by id");
    }
    let unsorted = reader::read_file(&dir.path().join("two.dump")).unwrap();
    assert!(unsorted
        .iter()
        .all(|f| f.rows.len() == 1 && f.rows[0][0] == 2.0));
}

#[test]
fn undump_closes_append_keeps_and_clear_forgets() {
    let dir = ok("dump d all custom 10 dump.a id\nrun 10\nundump d\n\
                  dump d all custom 10 dump.a id\nrun 10\n\
                  dump e all custom 10 dump.e id\nrun 0\nundump e\n\
                  dump e all custom 10 dump.e id\ndump_modify e append yes\nrun 10\n");
    assert_eq!(
        steps(&dir.path().join("dump.a")),
        [10, 20, 30],
        "a new dump empties the file"
    );
    assert_eq!(
        steps(&dir.path().join("dump.e")),
        [20, 20, 30],
        "append keeps"
    );
    let stderr = error("dump d all custom 10 dump.a id\nclear\ndump_modify d first yes\n");
    assert!(stderr.contains("dump ID 'd' does not exist"), "{stderr}");
}

#[test]
fn a_failed_run_leaves_complete_frames() {
    // Particle 2 leaves through the fixed z boundary near step 1100.
    let (dir, r) = run(
        "timestep 1e-3\nthermo_modify lost error\ndump d all custom 100 dump.a id z\nrun 5000\n",
        &[],
    );
    assert_eq!(r.status, 1);
    assert!(r.stderr.contains("left the box"), "{}", r.stderr);
    let frames = reader::read_file(&dir.path().join("dump.a")).expect("complete frames");
    assert!(frames.len() > 5 && frames.iter().all(|f| f.rows.len() == 2));
}

#[test]
fn columns_are_the_requested_quantities() {
    let dir = ok("timestep 1e-3\nvariable e atom 2*vx+id\n\
                  dump d all custom 10 dump.a id type x xu ix vx vz diameter mass density v_e\n\
                  dump_modify d sort id\nrun 700\n");
    let frames = reader::read_file(&dir.path().join("dump.a")).unwrap();
    let f = frames.last().unwrap();
    assert_eq!(
        f.columns,
        ["id", "type", "x", "xu", "ix", "vx", "vz", "diameter", "mass", "density", "v_e"]
    );
    // particle 1 started at x 0.5 moving at 1 m/s: 0.7 m later it has crossed x = 1 once
    let x = f.value(1, "x").unwrap();
    assert_eq!(f.value(1, "ix"), Some(1.0));
    assert!((f.value(1, "xu").unwrap() - (x + 1.0)).abs() < 1e-12);
    assert_eq!(f.value(2, "type"), Some(1.0));
    assert_eq!(f.value(2, "vz"), Some(-0.5));
    assert_eq!(f.value(1, "diameter"), Some(0.1));
    assert_eq!(f.value(1, "v_e"), Some(3.0));
    let mass = 4.0 * std::f64::consts::PI / 3.0 * 0.05 * 0.05 * 0.05 * 1000.0;
    assert!((f.value(1, "mass").unwrap() - mass).abs() < 1e-6 * mass);
}

#[test]
fn errors_are_located_with_suggestions() {
    for (deck, expected) in [
        (
            "dump d all custom 10 dump.a id vxx\n",
            "unknown dump attribute 'vxx' (did you mean 'vx'",
        ),
        (
            "dump d all custum 10 dump.a id\n",
            "unknown dump style 'custum' (did you mean 'custom'",
        ),
        (
            "dump d all atom 10 dump.a\n",
            "not supported yet: dump atom",
        ),
        (
            "dump d all custom 10 dump.a mol\n",
            "not supported yet: dump attribute 'mol'",
        ),
        ("dump d all custom 0 dump.a id\n", "must be positive"),
        (
            "dump d all custom 10 dump.a c_nope\n",
            "compute ID 'nope' does not exist",
        ),
        (
            "compute k all ke\ndump d all custom 10 dump.a c_k\n",
            "compute k (ke) has no per-particle values",
        ),
        (
            "dump d all custom 10 dump.a f_Temp\n",
            "no per-particle property 'Temp'",
        ),
        (
            "dump d all custom 10 dump.a id\ndump d all custom 10 dump.b id\n",
            "dump ID 'd' is already in use",
        ),
        (
            "dump d all custom 10 dump.a id x\ndump_modify d format \"%d\"\n",
            "1 conversions for 2 columns",
        ),
        (
            // Later LAMMPS's per-type form: the message says what LIGGGHTS 3.8 takes.
            "dump d all custom 10 dump.a id x\ndump_modify d format float %20.15g\n",
            "LIGGGHTS 3.8 takes one C-style string for the whole line",
        ),
        (
            "dump d all custom 10 dump.a id\ndump_modify d thresh x > 0\n",
            "not supported yet: dump_modify thresh",
        ),
        (
            "dump d all custom 10 dump.a id\ndump_modify d evry 5\n",
            "unknown dump_modify keyword 'evry' (did you mean 'every'",
        ),
        (
            "dump d all custom 10 dump.a id\ndump_modify d binary yes\n",
            "dump_modify binary does not apply to dump custom",
        ),
        (
            "dump d all custom/vtk 10 d*.vtk id\ndump_modify d format \"%d\"\n",
            "dump_modify format does not apply to dump custom/vtk",
        ),
        (
            "dump d all custom/vtk 10 d*.vtu id\n",
            "not supported yet: dump custom/vtk XML output (.vtu)",
        ),
        (
            "dump d all custom 10 dump.a id\nundump e\n",
            "dump ID 'e' does not exist (did you mean 'd'",
        ),
        (
            "variable e equal 1\ndump d all custom 10 dump.a v_e\nrun 1\n",
            "variable 'e' is equal-style; a dump needs an atom-style variable",
        ),
        (
            "dump d all custom 10 dump.a v_nope\nrun 1\n",
            "variable 'nope' is not defined",
        ),
    ] {
        let stderr = error(deck);
        assert!(stderr.contains(expected), "{deck}: {stderr}");
        assert!(stderr.contains("in.deck:"), "located: {stderr}");
    }
}

#[test]
fn check_mode_validates_dumps_and_writes_nothing() {
    let (dir, r) = run(
        "dump d all custom 10 dump.a id v_nope\ndump e all custom 10 dump.b idd\nrun 10\n",
        &["--check"],
    );
    assert_eq!(r.status, 1);
    assert!(
        r.stderr.contains("variable 'nope' is not defined"),
        "{}",
        r.stderr
    );
    assert!(
        r.stderr.contains("unknown dump attribute 'idd'"),
        "{}",
        r.stderr
    );
    assert!(!dir.path().join("dump.a").exists());
}

#[test]
fn run_pre_no_still_prints_the_setup_line_and_writes_due_dumps() {
    let dir = tempfile::tempdir().unwrap();
    let deck =
        format!("{SETUP}thermo 50\ndump d all custom 50 dump.a id\nrun 100\nrun 100 pre no\n");
    std::fs::write(dir.path().join("in.deck"), deck).unwrap();
    let r = common::run_at(dir.path(), &["-in", "in.deck", "-log", "none"], None);
    assert_eq!(r.status, 0, "{}", r.stderr);
    assert_eq!(r.stdout.matches("    Step ").count(), 2, "{}", r.stdout);
    assert_eq!(r.stdout.matches("\n     100 ").count(), 2, "{}", r.stdout);
    assert_eq!(steps(&dir.path().join("dump.a")), [0, 50, 100, 150, 200]);
}

/// A legacy VTK POLYDATA file read back: point count and arrays (name, components,
/// values), from the ASCII layout VTK documents.
struct Vtk {
    points: Vec<[f64; 3]>,
    arrays: Vec<(String, usize, Vec<f64>)>,
}

fn read_vtk(path: &Path) -> Vtk {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("# vtk DataFile Version 5.1"));
    assert_eq!(lines.next(), Some("Generated by LIGGGHTS"));
    assert_eq!(lines.next(), Some("ASCII"));
    assert_eq!(lines.next(), Some("DATASET POLYDATA"));
    let mut words = lines.flat_map(str::split_whitespace);
    let mut expect = |w: &str| assert_eq!(words.next(), Some(w));
    expect("POINTS");
    let n: usize = words.next().unwrap().parse().unwrap();
    assert_eq!(words.next(), Some("float"));
    let number =
        |words: &mut dyn Iterator<Item = &str>| -> f64 { words.next().unwrap().parse().unwrap() };
    let points = (0..n)
        .map(|_| [number(&mut words), number(&mut words), number(&mut words)])
        .collect();
    for (item, count) in [("VERTICES", 0), ("OFFSETS", n + 1), ("CONNECTIVITY", n)] {
        assert_eq!(words.next(), Some(item));
        if item == "VERTICES" {
            assert_eq!(words.next().map(String::from), Some((n + 1).to_string()));
            assert_eq!(words.next().map(String::from), Some(n.to_string()));
        } else {
            assert_eq!(words.next(), Some("vtktypeint64"));
            for k in 0..count {
                assert_eq!(number(&mut words), k as f64);
            }
        }
    }
    assert_eq!(words.next(), Some("POINT_DATA"));
    assert_eq!(number(&mut words), n as f64);
    assert_eq!(words.next(), Some("FIELD"));
    assert_eq!(words.next(), Some("FieldData"));
    let count = number(&mut words) as usize;
    let arrays = (0..count)
        .map(|_| {
            let name = words.next().unwrap().to_string();
            let components = number(&mut words) as usize;
            assert_eq!(number(&mut words), n as f64);
            assert!(matches!(words.next(), Some("int" | "double")));
            let values = (0..components * n).map(|_| number(&mut words)).collect();
            (name, components, values)
        })
        .collect();
    assert_eq!(words.next(), None);
    Vtk { points, arrays }
}

#[test]
fn custom_vtk_files_read_back() {
    let (dir, r) = run(
        "dump v all custom/vtk 50 post/particles.vtk id type x y z vx vy vz fx fy fz omegax omegay omegaz radius mass v_e\n\
         dump_modify v sort id\nvariable e atom id*10\nrun 100\n",
        &[],
    );
    assert_eq!(r.status, 0, "{}", r.stderr);
    assert!(
        r.stderr.contains("writing 'post/particles*.vtk'"),
        "{}",
        r.stderr
    );
    let path = dir.path().join("post/particles100.vtk");
    let vtk = read_vtk(&path);
    assert_eq!(vtk.points.len(), 2);
    let names: Vec<&str> = vtk.arrays.iter().map(|a| a.0.as_str()).collect();
    assert_eq!(
        names,
        ["id", "type", "mass", "v", "f", "radius", "omega", "e"]
    );
    let array = |name: &str| vtk.arrays.iter().find(|a| a.0 == name).unwrap();
    assert_eq!(array("id").2, [1.0, 2.0]);
    assert_eq!(array("v").1, 3);
    assert_eq!(array("v").2, [1.0, 0.0, 0.0, 1.0, 0.0, -0.5]);
    assert_eq!(array("e").2, [10.0, 20.0]);
    // points are 32-bit floats: x of particle 1 after 100 steps of 1e-5 s at 1 m/s
    assert!((vtk.points[0][0] - 0.501).abs() < 1e-6);
    assert!(dir
        .path()
        .join("post/particlesboundingBox_100.vtk")
        .exists());
    python_vtk_reads(&path);
}

/// Reads the file with the `vtk` Python package (VTK's own reader), when it is installed
/// (scripts/setup installs it).
fn python_vtk_reads(path: &Path) {
    let script = "import sys, vtk\n\
                  r = vtk.vtkPolyDataReader(); r.SetFileName(sys.argv[1]); r.Update()\n\
                  o = r.GetOutput(); d = o.GetPointData()\n\
                  print(o.GetNumberOfPoints(), o.GetNumberOfVerts(), \
                  ' '.join(d.GetArrayName(i) for i in range(d.GetNumberOfArrays())), \
                  d.GetArray('v').GetTuple(1), d.GetArray('e').GetValue(1))\n";
    let out = std::process::Command::new("python3")
        .args(["-c", script])
        .arg(path)
        .output();
    match out {
        Ok(out) if out.status.success() => {
            let text = String::from_utf8_lossy(&out.stdout);
            assert_eq!(
                text.trim(),
                "2 2 id type mass v f radius omega e (1.0, 0.0, -0.5) 20.0"
            );
        }
        Ok(out) if String::from_utf8_lossy(&out.stderr).contains("No module named 'vtk'") => {
            eprintln!("python3 has no vtk package: VTK's reader not tried (run scripts/setup)");
        }
        other => panic!("python3 with vtk failed: {other:?}"),
    }
}
