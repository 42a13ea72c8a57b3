//! SIGTERM and SIGINT stop a run cleanly (src/stop.rs): the step in progress is finished,
//! its thermo line written, and every output closed with complete records, whatever the
//! moment the signal arrives; the exit status is 128 + the signal's number.
//! Between commands the deck stops before the next one; a second signal exits at once.

mod common;

use common::{HERTZ_BOX, TWELVE_FALLING};
use std::path::Path;
use std::process::{Child, Command, Stdio};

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

/// Writes `text` as `in.deck` in a fresh folder, runs it there and waits (two minutes at
/// most) until `ready` says the folder shows what the test waits for.
fn start(text: &str, ready: impl Fn(&Path) -> bool) -> (tempfile::TempDir, Child) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("in.deck"), text).unwrap();
    let child = Command::new(env!("CARGO_BIN_EXE_wetdem"))
        .args(["-in", "in.deck", "-screen", "none"])
        .current_dir(dir.path())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    while !ready(dir.path()) && started.elapsed().as_secs() < 120 {
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    (dir, child)
}

/// Sends `signal` (`TERM`, `INT`) to `child`.
fn send(signal: &str, child: &Child) {
    let kill = format!("kill -{signal} {}", child.id());
    assert!(Command::new("sh")
        .args(["-c", &kill])
        .status()
        .unwrap()
        .success());
}

/// Runs the deck, sends `signal` once the HDF5 dump lists five frames, and returns the
/// folder, the exit status and standard error.
fn stop_with(signal: &str) -> (tempfile::TempDir, Option<i32>, String) {
    let (dir, child) = start(&deck(), |d| listed(&d.join("post/bed.xdmf")) >= 5);
    send(signal, &child);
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
        stderr.contains(&format!("in.deck:{run_line}:1:")),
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

/// A deck whose `create_atoms` (about 2.9 million particles) takes a second or more, then a
/// `print`: a long command for signals to arrive in.
const LONG_COMMAND: &str = "atom_style granular
atom_modify map array
boundary f f f
units si
region reg block 0 1 0 1 0 1 units box
create_box 1 reg
lattice sc 0.007
create_atoms 1 region reg
print done
";

/// Runs [`LONG_COMMAND`], sends `signals` SIGTERMs 100 ms apart once the log shows that
/// `create_atoms` has started, and returns the exit status and the log.
fn interrupt_long_command(signals: usize) -> (Option<i32>, String) {
    let log = |d: &Path| std::fs::read_to_string(d.join("log.wetdem")).unwrap_or_default();
    let (dir, child) = start(LONG_COMMAND, |d| log(d).contains("create_atoms 1"));
    for k in 0..signals {
        if k > 0 {
            std::thread::sleep(std::time::Duration::from_millis(100));
        }
        send("TERM", &child);
    }
    let status = child.wait_with_output().unwrap().status.code();
    (status, log(dir.path()))
}

/// A signal during a command lets it finish and stops the deck before the next one, with
/// an error located at that command.
#[test]
fn a_signal_between_steps_stops_before_the_next_command() {
    let (status, log) = interrupt_long_command(1);
    assert_eq!(status, Some(143), "{log}");
    assert!(log.contains("Created 2924207 atoms"), "{log}");
    assert!(
        log.contains("in.deck:9:1: error: stopped by SIGTERM before this command"),
        "{log}"
    );
    assert!(!log.lines().any(|l| l == "done"), "{log}");
}

/// A second signal ends the process at once, in the middle of the long command.
#[test]
fn a_second_signal_ends_the_process_at_once() {
    let (status, log) = interrupt_long_command(2);
    assert_eq!(status, Some(143), "{log}");
    assert!(!log.contains("Created 2924207 atoms"), "{log}");
}

/// With `restart N FILE` on, a stopped run also writes a snapshot of its last step (N far
/// beyond it here), and the run continued from it in a new process (read_restart, the
/// definitions again, 200 more steps) gives the frames of the uninterrupted run to the same
/// step exactly (text equality at 17 digits: the continuation must be the same computation).
#[test]
fn a_stopped_run_writes_a_snapshot_of_its_last_step_to_continue_from() {
    let (create, define) = HERTZ_BOX.split_at(HERTZ_BOX.find("neighbor").unwrap());
    let (particles, fixes) = TWELVE_FALLING.split_at(TWELVE_FALLING.find("fix g").unwrap());
    let dump = |file: &str| {
        format!(
            "dump d all custom 10 {file} id x y z vx vy vz\n\
             dump_modify d sort id format \"%d{}\"\n",
            " %.17g".repeat(6)
        )
    };
    let stopping = format!(
        "{create}{define}{particles}{fixes}restart 100000000 snap.*\nthermo 500\nrun 100000000\n"
    );
    let log = |d: &Path| std::fs::read_to_string(d.join("log.wetdem")).unwrap_or_default();
    let (dir, child) = start(&stopping, |d| log(d).contains("\n    1000 "));
    send("TERM", &child);
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(143), "{stderr}");
    let step = stop_step(&stderr, "SIGTERM");
    let snapshot = format!("snap.{step}");
    assert!(dir.path().join(&snapshot).exists(), "{stderr}");
    let wrote = format!("Wrote restart file {snapshot} at step {step}");
    assert!(log(dir.path()).contains(&wrote), "{}", log(dir.path()));

    let write = |name: &str, text: String| std::fs::write(dir.path().join(name), text).unwrap();
    write(
        "in.continue",
        format!(
            "read_restart {snapshot}\n{define}{fixes}{}run 200\n",
            dump("dump.continue")
        ),
    );
    write(
        "in.full",
        format!(
            "{create}{define}{particles}{fixes}{}run {}\n",
            dump("dump.full"),
            step + 200
        ),
    );
    for deck in ["in.continue", "in.full"] {
        let r = common::run_at(dir.path(), &["-in", deck, "-log", "none"], None);
        assert_eq!(r.status, 0, "{deck}: {}", r.stderr);
    }
    let frames = |file: &str| {
        let text = std::fs::read_to_string(dir.path().join(file)).unwrap();
        let lines: Vec<String> = text.lines().map(String::from).collect();
        let mut by_step = std::collections::BTreeMap::new();
        for frame in lines.chunks(9 + 12) {
            by_step.insert(frame[1].parse::<i64>().unwrap(), frame[9..].join("\n"));
        }
        by_step
    };
    let (continued, full) = (frames("dump.continue"), frames("dump.full"));
    let after: Vec<i64> = continued.keys().copied().filter(|&s| s > step).collect();
    assert_eq!(after.len(), 20, "{:?}", continued.keys());
    for s in after {
        assert_eq!(continued[&s], full[&s], "step {s}");
    }
}
