//! dump hdf5: the file read back with the hdf5 crate (and, where installed, with Python's
//! h5py and VTK's XDMF reader, which ParaView uses) holds exactly what dump custom writes
//! for the same run; frames stay complete when a run stops, and per-frame files when it is
//! killed.

mod common;

use common::{HERTZ_BOX, TWELVE_FALLING};
use std::path::Path;
use std::process::Command;

/// Twelve spheres falling onto the floor wall and colliding, so that positions, velocities,
/// forces and spins all change; the same quantities dumped as text (17 significant digits,
/// which round-trip a double exactly) and as HDF5.
fn deck(run: &str) -> String {
    format!(
        "{HERTZ_BOX}{TWELVE_FALLING}set atom 3 omegaz 5.0
compute ke all ke/atom
variable e atom id*10+0.5
dump t all custom 2000 dump.txt id type x y z vx vy vz fx fy fz omegax omegay omegaz radius mass c_ke v_e
dump_modify t sort id format \"%d %d %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e %.16e\"
dump h all hdf5 2000 post/bed.h5 id type x y z vx vy vz fx fy fz omegax omegay omegaz radius mass c_ke v_e
dump_modify h sort id
{run}"
    )
}

/// Frames of a dump custom text file: step -> rows of numbers.
fn text_frames(path: &Path) -> Vec<(i64, Vec<Vec<f64>>)> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut frames = Vec::new();
    let mut lines = text.lines();
    while let Some(line) = lines.next() {
        assert_eq!(line, "ITEM: TIMESTEP");
        let step = lines.next().unwrap().parse().unwrap();
        lines.next();
        let n: usize = lines.next().unwrap().parse().unwrap();
        for _ in 0..5 {
            lines.next();
        }
        let rows = (0..n)
            .map(|_| {
                lines
                    .next()
                    .unwrap()
                    .split_whitespace()
                    .map(|w| w.parse().unwrap())
                    .collect()
            })
            .collect();
        frames.push((step, rows));
    }
    frames
}

fn read_f64(g: &hdf5::Group, name: &str) -> Vec<f64> {
    g.dataset(name).unwrap().read_raw::<f64>().unwrap()
}

fn units(g: &hdf5::Group, name: &str) -> String {
    let a = g.dataset(name).unwrap().attr("units").unwrap();
    a.read_scalar::<hdf5::types::VarLenUnicode>()
        .unwrap()
        .to_string()
}

#[test]
fn hdf5_frames_hold_what_dump_custom_writes() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("in.bed"), deck("run 10000\n")).unwrap();
    let r = common::run_at(dir.path(), &["-in", "in.bed"], None);
    assert_eq!(r.status, 0, "{}", r.stderr);
    let text = text_frames(&dir.path().join("dump.txt"));
    assert_eq!(text.len(), 6, "steps 0, 2000, ..., 10000");
    let file = hdf5::File::open(dir.path().join("post/bed.h5")).unwrap();
    let root_attr = |n: &str| {
        file.attr(n)
            .unwrap()
            .read_scalar::<hdf5::types::VarLenUnicode>()
            .unwrap()
            .to_string()
    };
    assert_eq!(root_attr("format"), "wetdem dump hdf5");
    assert_eq!(root_attr("units"), "si");
    let version: i64 = file.attr("format_version").unwrap().read_scalar().unwrap();
    assert_eq!(version, 1);
    let steps = file.group("steps").unwrap();
    let mut names = steps.member_names().unwrap();
    names.sort();
    assert_eq!(names.len(), text.len());
    for (name, (step, rows)) in names.iter().zip(&text) {
        let g = steps.group(name).unwrap();
        let s: i64 = g.attr("step").unwrap().read_scalar().unwrap();
        assert_eq!(s, *step);
        let t: f64 = g.attr("time").unwrap().read_scalar().unwrap();
        assert_eq!(t, *step as f64 * 1e-5, "time = step * dt (dt constant)");
        let n: u64 = g.attr("particles").unwrap().read_scalar().unwrap();
        assert_eq!(n as usize, rows.len());
        let lo = g.attr("box_lo").unwrap().read_raw::<f64>().unwrap();
        assert_eq!(lo, [-0.05, -0.05, 0.0]);
        // Every value equals the text dump's exactly: %.16e round-trips a double.
        let ids = g.dataset("id").unwrap().read_raw::<i64>().unwrap();
        let types = g.dataset("type").unwrap().read_raw::<i64>().unwrap();
        let pos = read_f64(&g, "position");
        let v = read_f64(&g, "v");
        let f = read_f64(&g, "f");
        let omega = read_f64(&g, "omega");
        let (radius, mass) = (read_f64(&g, "radius"), read_f64(&g, "mass"));
        let (ke, e) = (read_f64(&g, "c_ke"), read_f64(&g, "e"));
        for (k, row) in rows.iter().enumerate() {
            assert_eq!(ids[k] as f64, row[0]);
            assert_eq!(types[k] as f64, row[1]);
            for d in 0..3 {
                assert_eq!(pos[3 * k + d], row[2 + d], "step {step} x");
                assert_eq!(v[3 * k + d], row[5 + d], "step {step} v");
                assert_eq!(f[3 * k + d], row[8 + d], "step {step} f");
                assert_eq!(omega[3 * k + d], row[11 + d], "step {step} omega");
            }
            assert_eq!(radius[k], row[14]);
            assert_eq!(mass[k], row[15]);
            assert_eq!(ke[k], row[16]);
            assert_eq!(e[k], row[17]);
        }
        assert_eq!(units(&g, "position"), "m");
        assert_eq!(units(&g, "v"), "m/s");
        assert_eq!(units(&g, "f"), "N");
        assert_eq!(units(&g, "mass"), "kg");
        assert_eq!(units(&g, "e"), "unknown");
    }
    // The spheres moved and collided: the comparison is not of constant data.
    let last = &text.last().unwrap().1;
    assert!(
        last.iter().any(|row| row[10] > 0.0),
        "wall force on some sphere"
    );
    let sidecar = std::fs::read_to_string(dir.path().join("post/bed.xdmf")).unwrap();
    assert_eq!(sidecar.matches("GridType=\"Uniform\"").count(), 6);
    assert!(sidecar.contains("bed.h5:/steps/000000010000/position"));
    python_checks(dir.path());
}

/// Runs `script` with python3 if `module` imports; in CI (env CI set) a missing module is a
/// failure, elsewhere the check is skipped with a note.
fn python(dir: &Path, module: &str, script: &str) {
    let has = Command::new("python3")
        .args(["-c", &format!("import {module}")])
        .status()
        .is_ok_and(|s| s.success());
    if !has {
        assert!(
            std::env::var_os("CI").is_none(),
            "python3 module {module} missing in CI (scripts/setup installs it)"
        );
        eprintln!("skipping the {module} check: python3 cannot import {module}");
        return;
    }
    let out = Command::new("python3")
        .args(["-c", script])
        .current_dir(dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{module} check failed:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// h5py reads the layout the docs describe; VTK's XDMF reader (ParaView's) sees six time
/// steps of 12 points with the arrays.
fn python_checks(dir: &Path) {
    python(
        dir,
        "h5py",
        r#"
import h5py
with h5py.File("post/bed.h5", "r") as f:
    steps = sorted(f["steps"])
    assert len(steps) == 6, steps
    g = f["steps"][steps[-1]]
    assert g.attrs["step"] == 10000
    assert g["position"].shape == (12, 3)
    assert g["v"].shape == (12, 3)
    assert g["v"].attrs["units"] == "m/s"
    assert list(g["id"][:]) == list(range(1, 13))
    assert abs(g.attrs["time"] - 0.1) < 1e-15
"#,
    );
    python(
        dir,
        "vtk",
        r#"
import vtk
r = vtk.vtkXdmfReader()
r.SetFileName("post/bed.xdmf")
r.UpdateInformation()
info = r.GetOutputInformation(0)
times = info.Get(vtk.vtkStreamingDemandDrivenPipeline.TIME_STEPS())
assert len(times) == 6 and abs(times[-1] - 0.1) < 1e-12, times
r.UpdateTimeStep(times[-1])
out = r.GetOutputDataObject(0)
assert out.GetNumberOfPoints() == 12, out.GetNumberOfPoints()
pd = out.GetPointData()
names = sorted(pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays()))
assert "v" in names and "c_ke" in names and "id" in names, names
assert pd.GetArray("v").GetNumberOfComponents() == 3
"#,
    );
}

/// A run stopped by an error (a particle leaves the fixed box with `thermo_modify lost
/// error`) leaves a valid file holding every frame written before.
#[test]
fn a_failed_run_leaves_a_readable_file() {
    let run = "velocity all set 0 0 2.0 units box\nunfix g\nthermo_modify lost error\nrun 10000\n";
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("in.bed"), deck(run)).unwrap();
    let r = common::run_at(dir.path(), &["-in", "in.bed"], None);
    assert_eq!(
        r.status, 1,
        "the particles leave through the top: {}",
        r.stderr
    );
    let frames = text_frames(&dir.path().join("dump.txt")).len();
    assert!(frames >= 2, "{frames} frames before the error");
    let file = hdf5::File::open(dir.path().join("post/bed.h5")).unwrap();
    assert_eq!(
        file.group("steps").unwrap().member_names().unwrap().len(),
        frames
    );
}

/// A run killed with SIGKILL, writing one file per frame: every file the sidecar lists is
/// complete. (With a single file HDF5 cannot promise this; src/output/dump/hdf5.rs says why.
/// tests/stop_on_signal.rs checks the single file after SIGTERM.)
#[test]
fn a_killed_run_leaves_every_listed_frame_file_complete() {
    let dir = tempfile::tempdir().unwrap();
    let text = deck("run 100000000\n").replace("hdf5 2000 post/bed.h5", "hdf5 20 post/bed*.h5");
    std::fs::write(dir.path().join("in.bed"), text).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_wetdem"))
        .args(["-in", "in.bed", "-screen", "none"])
        .current_dir(dir.path())
        .spawn()
        .unwrap();
    let sidecar = dir.path().join("post/bed.xdmf");
    let listed = |s: &Path| {
        std::fs::read_to_string(s).map_or(0, |t| t.matches("GridType=\"Uniform\"").count())
    };
    let start = std::time::Instant::now();
    while listed(&sidecar) < 5 && start.elapsed().as_secs() < 120 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let text = std::fs::read_to_string(&sidecar).unwrap();
    // Each frame's position reference reads `bed<step>.h5:/steps/<step>/position`.
    let references: Vec<(&str, &str)> = text
        .split('>')
        .filter_map(|s| s.split('<').next())
        .map(str::trim)
        .filter(|r| r.ends_with("/position"))
        .filter_map(|r| r.split_once(':'))
        .collect();
    assert!(references.len() >= 5, "{text}");
    for (file, group) in references {
        let path = dir.path().join("post").join(file);
        let file = hdf5::File::open(&path).unwrap();
        let g = file.group(group.trim_end_matches("/position")).unwrap();
        let n: u64 = g.attr("particles").unwrap().read_scalar().unwrap();
        assert_eq!(n, 12);
        assert_eq!(read_f64(&g, "position").len(), 3 * n as usize);
        assert!(read_f64(&g, "position").iter().all(|x| x.is_finite()));
        assert_eq!(read_f64(&g, "c_ke").len(), n as usize);
    }
}

/// `dump_modify append yes` in a second run adds its frames to the file; the step both runs
/// write (the second run's set-up) is replaced, and the sidecar lists every frame once.
#[test]
fn append_adds_frames_to_an_existing_file() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("in.a"), deck("run 4000\n")).unwrap();
    let second = deck("dump_modify h append yes\nreset_timestep 4000\nrun 4000\n");
    std::fs::write(dir.path().join("in.b"), second).unwrap();
    for deck in ["in.a", "in.b"] {
        let r = common::run_at(dir.path(), &["-in", deck], None);
        assert_eq!(r.status, 0, "{}", r.stderr);
    }
    let file = hdf5::File::open(dir.path().join("post/bed.h5")).unwrap();
    let mut names = file.group("steps").unwrap().member_names().unwrap();
    names.sort();
    let steps: Vec<i64> = names.iter().map(|n| n.parse().unwrap()).collect();
    assert_eq!(steps, [0, 2000, 4000, 6000, 8000]);
    let sidecar = std::fs::read_to_string(dir.path().join("post/bed.xdmf")).unwrap();
    assert_eq!(sidecar.matches("GridType=\"Uniform\"").count(), 5);
}

#[test]
fn bad_hdf5_dump_lines_are_located() {
    let r = common::deck(
        &format!("{HERTZ_BOX}dump h all hdf5 10 d.h5 id velx\n"),
        &[],
    );
    assert_eq!(r.status, 1);
    assert!(
        r.stderr.contains("unknown dump attribute 'velx'"),
        "{}",
        r.stderr
    );
    assert!(r.stderr.contains(":18:"), "{}", r.stderr);
}
