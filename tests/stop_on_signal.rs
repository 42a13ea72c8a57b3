//! SIGTERM and SIGINT stop a run cleanly (src/stop.rs): the step in progress is finished,
//! its thermo line written, and every output closed with complete records, whatever the
//! moment the signal arrives; the exit status is 128 + the signal's number.

mod common;

use common::{HERTZ_BOX, TWELVE_FALLING};
use std::path::Path;
use std::process::{Command, Stdio};

/// Twelve spheres bouncing on the floor for ever, with thermo output, a text dump and an
/// HDF5 dump both every 20 steps, so that a signal lands in the middle of some write.
fn deck() -> String {
    format!(
        "{HERTZ_BOX}{TWELVE_FALLING}compute ke all ke/atom
thermo 1000
dump t all custom 20 dump.txt id x y z c_ke
dump h all hdf5 20 post/bed.h5 id x y z c_ke
run 100000000
"
    )
}

/// Runs the deck in a fresh folder, sends `signal` once the HDF5 dump lists five frames, and
/// returns the folder, the exit status and standard error.
fn stop_with(signal: &str) -> (tempfile::TempDir, Option<i32>, String) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("in.bed"), deck()).unwrap();
    let child = Command::new(env!("CARGO_BIN_EXE_wetdem"))
        .args(["-in", "in.bed", "-screen", "none"])
        .current_dir(dir.path())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let sidecar = dir.path().join("post/bed.xdmf");
    let start = std::time::Instant::now();
    while listed(&sidecar) < 5 && start.elapsed().as_secs() < 120 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let sent = Command::new("sh")
        .args(["-c", &format!("kill -{signal} {}", child.id())])
        .status()
        .unwrap();
    assert!(sent.success());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    (dir, out.status.code(), stderr)
}

/// The number of frames the XDMF sidecar lists.
fn listed(sidecar: &Path) -> usize {
    std::fs::read_to_string(sidecar).map_or(0, |t| t.matches("GridType=\"Uniform\"").count())
}

/// The step the error message names.
fn stop_step(stderr: &str, signal: &str) -> i64 {
    let marker = format!("run stopped by {signal} at step ");
    let rest = &stderr[stderr.find(&marker).expect(stderr) + marker.len()..];
    rest.split_whitespace().next().unwrap().parse().unwrap()
}

#[test]
fn sigterm_stops_the_run_with_every_output_complete() {
    let (dir, status, stderr) = stop_with("TERM");
    assert_eq!(status, Some(143), "{stderr}");
    let step = stop_step(&stderr, "SIGTERM");
    let run_line = deck().lines().position(|l| l.starts_with("run ")).unwrap() + 1;
    assert!(
        stderr.contains(&format!("in.bed:{run_line}:1:")),
        "{stderr}"
    );

    // The log ends with the thermo line of the stop step, then the error.
    let log = std::fs::read_to_string(dir.path().join("log.wetdem")).unwrap();
    let last_thermo = log
        .lines()
        .take_while(|l| !l.contains("error:"))
        .filter_map(|l| l.split_whitespace().next()?.parse::<i64>().ok())
        .last();
    assert_eq!(last_thermo, Some(step));
    assert!(log.contains("run stopped by SIGTERM"));

    // The text dump: every frame whole, one per 20 steps up to the stop.
    let text = std::fs::read_to_string(dir.path().join("dump.txt")).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let frame_len = 9 + 12;
    assert_eq!(lines.len() % frame_len, 0, "a partial frame");
    let frames = lines.len() / frame_len;
    assert_eq!(frames as i64, step / 20 + 1);
    for f in 0..frames {
        let rows = &lines[f * frame_len + 9..(f + 1) * frame_len];
        assert!(rows.iter().all(|r| r.split_whitespace().count() == 5));
    }

    // The HDF5 file was closed: every frame it holds opens whole, and the sidecar lists them
    // all, the last one included.
    let file = hdf5::File::open(dir.path().join("post/bed.h5")).unwrap();
    let steps = file.group("steps").unwrap();
    let names = steps.member_names().unwrap();
    assert_eq!(names.len(), frames);
    assert_eq!(listed(&dir.path().join("post/bed.xdmf")), frames);
    for name in names {
        let g = steps.group(&name).unwrap();
        let n: u64 = g.attr("particles").unwrap().read_scalar().unwrap();
        assert_eq!(n, 12);
        let position = g.dataset("position").unwrap().read_raw::<f64>().unwrap();
        assert_eq!(position.len(), 36);
        assert!(position.iter().all(|x| x.is_finite()));
        assert_eq!(
            g.dataset("c_ke").unwrap().read_raw::<f64>().unwrap().len(),
            12
        );
    }
}

#[test]
fn sigint_stops_the_run_with_status_130() {
    let (dir, status, stderr) = stop_with("INT");
    assert_eq!(status, Some(130), "{stderr}");
    let step = stop_step(&stderr, "SIGINT");
    let text = std::fs::read_to_string(dir.path().join("dump.txt")).unwrap();
    assert_eq!(text.lines().count() as i64, (step / 20 + 1) * 21);
}
