//! read_data and write_data: the restart_continuity data file round-trips exactly, and
//! write_data writes what LIGGGHTS 3.8 writes for the same deck
//! (tests/regression/write_data: the LIGGGHTS files `data.write_data.0` after read_data and
//! `data.write_data.100` after 100 steps). The title line names the program and differs;
//! at step 0 every other byte must agree; after 100 steps the header and box agree
//! byte for byte and each number within 1e-12 relative (1e-17 absolute for values that
//! cancel to ~0): the pair forces of several contacts are summed in another order than
//! LIGGGHTS's spatially sorted one (docs/dev/liggghts-behaviour.md 8), and atoms are listed
//! in wetdem's order, so atom lines are matched by ID.

mod common;

use std::collections::HashMap;
use std::path::Path;

const REGRESSION: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/regression");

fn read(path: impl AsRef<Path>) -> String {
    std::fs::read_to_string(path.as_ref())
        .unwrap_or_else(|e| panic!("{}: {e}", path.as_ref().display()))
}

/// The numbers of each line of section `name` (`Atoms`, `Velocities`), by atom ID.
fn section(text: &str, name: &str) -> HashMap<i64, Vec<f64>> {
    let mut lines = text.lines().skip_while(|l| l.trim() != name).skip(2);
    let mut out = HashMap::new();
    for line in lines.by_ref() {
        let values: Vec<f64> = line
            .split('#')
            .next()
            .unwrap()
            .split_whitespace()
            .map(|w| w.parse().unwrap())
            .collect();
        if values.is_empty() {
            break;
        }
        out.insert(values[0] as i64, values);
    }
    out
}

/// The text before the Atoms section, without the title line.
fn header(text: &str) -> String {
    text.lines()
        .skip(1)
        .take_while(|l| l.trim() != "Atoms")
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn read_data_then_write_data_round_trips_the_restart_continuity_file_exactly() {
    let data = read(format!(
        "{REGRESSION}/restart_continuity/data.restart_continuity"
    ));
    let deck = "atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
read_data data.original
write_data data.written
";
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("data.original"), &data).unwrap();
    std::fs::write(dir.path().join("in.deck"), deck).unwrap();
    let run = common::run_at(dir.path(), &["-in", "in.deck", "-log", "none"], None);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let printed = common::printed(&run);
    for line in [
        "  orthogonal box = (0 0 0) to (0.014 0.012 0.03)",
        "  12 atoms",
        "  12 velocities",
        "System init for write_data ...",
    ] {
        assert!(
            printed.contains(&line),
            "{line:?} missing in {}",
            run.stdout
        );
    }
    let written = read(dir.path().join("data.written"));
    for name in ["Atoms", "Velocities"] {
        let (a, b) = (section(&data, name), section(&written, name));
        assert_eq!(a.len(), 12);
        for (id, values) in &a {
            let mut expected = values.clone();
            if name == "Atoms" {
                expected.extend([0.0, 0.0, 0.0]);
            }
            assert_eq!(&expected, &b[id], "{name} of atom {id}");
        }
    }
    // Reading the written file back and writing it again changes nothing but the title.
    std::fs::write(
        dir.path().join("in.again"),
        deck.replace("data.original", "data.written")
            .replace("write_data data.written", "write_data data.again"),
    )
    .unwrap();
    let run = common::run_at(dir.path(), &["-in", "in.again", "-log", "none"], None);
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert_eq!(read(dir.path().join("data.again")), written);
}

/// Runs the write_data regression deck in a copy of its folders and returns the two files.
fn write_data_case() -> (String, String) {
    let dir = tempfile::tempdir().unwrap();
    for (case, files) in [
        ("write_data", &["in.write_data"][..]),
        (
            "restart_continuity",
            &["data.restart_continuity", "common_setup.restart"][..],
        ),
    ] {
        std::fs::create_dir(dir.path().join(case)).unwrap();
        for f in files {
            std::fs::copy(
                format!("{REGRESSION}/{case}/{f}"),
                dir.path().join(case).join(f),
            )
            .unwrap();
        }
    }
    let at = dir.path().join("write_data");
    let run = common::run_at(&at, &["-in", "in.write_data", "-log", "none"], None);
    assert_eq!(run.status, 0, "{}", run.stderr);
    (
        read(at.join("data.write_data.0")),
        read(at.join("data.write_data.100")),
    )
}

#[test]
fn write_data_writes_what_liggghts_writes() {
    let (zero, hundred) = write_data_case();
    let liggghts0 = read(format!("{REGRESSION}/write_data/data.write_data.0"));
    let liggghts100 = read(format!("{REGRESSION}/write_data/data.write_data.100"));
    assert!(zero.starts_with("LAMMPS data file via write_data, version wetdem "));
    assert!(zero.lines().next().unwrap().ends_with(", timestep = 0"));
    assert!(hundred
        .lines()
        .next()
        .unwrap()
        .ends_with(", timestep = 100"));
    let body = |t: &str| t.split_once('\n').unwrap().1.to_string();
    assert_eq!(body(&zero), body(&liggghts0));
    assert_eq!(header(&hundred), header(&liggghts100));
    for name in ["Atoms", "Velocities"] {
        let (ours, theirs) = (section(&hundred, name), section(&liggghts100, name));
        assert_eq!(ours.len(), theirs.len());
        for (id, expected) in &theirs {
            for (a, b) in ours[id].iter().zip(expected) {
                let scale = a.abs().max(b.abs());
                assert!(
                    (a - b).abs() <= 1e-12 * scale || (a - b).abs() <= 1e-17,
                    "{name} of atom {id}: {a} vs {b}"
                );
            }
        }
    }
}

#[test]
fn read_data_errors_point_into_the_data_file() {
    let data = "title\n\n2 atoms\n1 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms\n\n1 1 0.1 2500 0.5 0.5 0.5\n2 3 0.1 2500 0.5 0.5 0.7\n";
    let deck = "atom_style granular\nboundary f f f\nread_data data.bad\n";
    let run = common::run_in(
        &[("in.deck", deck), ("data.bad", data)],
        &["-in", "in.deck", "-log", "none"],
        None,
    );
    assert_ne!(run.status, 0);
    assert!(
        run.stderr.contains(
            "data.bad:12:3: error: atom type 3 is out of range: the header has 1 type(s)"
        ),
        "{}",
        run.stderr
    );
    let outside = data
        .replace("0.5 0.5 0.7", "0.5 0.5 1.5")
        .replace("2 3 0.1", "2 1 0.1");
    let run = common::run_in(
        &[("in.deck", deck), ("data.bad", &outside)],
        &["-in", "in.deck", "-log", "none"],
        None,
    );
    assert!(
        run.stderr.contains("data.bad:12:") && run.stderr.contains("lies outside the box"),
        "{}",
        run.stderr
    );
    let periodic = outside.clone();
    let run = common::run_in(
        &[
            (
                "in.deck",
                "atom_style granular\nboundary f f p\nread_data data.p\nwrite_data data.out\n",
            ),
            ("data.p", &periodic),
        ],
        &["-in", "in.deck", "-log", "none"],
        None,
    );
    assert_eq!(run.status, 0, "{}", run.stderr);
    let short = outside
        .replace("0.5 0.5 1.5", "0.5 0.5 0.7")
        .replace("2 atoms", "3 atoms");
    let run = common::run_in(
        &[("in.deck", deck), ("data.bad", &short)],
        &["-in", "in.deck", "-log", "none"],
        None,
    );
    assert!(
        run.stderr
            .contains("the Atoms section ends after 2 of 3 atoms"),
        "{}",
        run.stderr
    );
}
